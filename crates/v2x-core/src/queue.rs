//! An indexed binary min-heap of per-node instants: at most one entry per node, which
//! can be moved or removed in O(log n). Event queues built on it hold no stale
//! entries: a rescheduled or cancelled event is changed in place instead of being left
//! behind for the consumer to skip.

use crate::time::SimTime;

const ABSENT: u32 = u32::MAX;

/// At most one instant per id in `0..len`, ordered by (instant, id).
#[derive(Debug, Clone)]
pub struct IndexedHeap {
    heap: Vec<(SimTime, u32)>,
    pos: Vec<u32>,
}

impl IndexedHeap {
    /// An empty heap for ids below `len`.
    pub fn new(len: usize) -> IndexedHeap {
        IndexedHeap { heap: Vec::with_capacity(len), pos: vec![ABSENT; len] }
    }

    /// Entries held.
    pub fn len(&self) -> usize {
        self.heap.len()
    }

    /// Whether it holds nothing.
    pub fn is_empty(&self) -> bool {
        self.heap.is_empty()
    }

    /// The earliest entry: (instant, id), the lowest id first among equal instants.
    #[inline]
    pub fn peek(&self) -> Option<(SimTime, u32)> {
        self.heap.first().copied()
    }

    /// The instant of `id`, if it has one.
    pub fn get(&self, id: u32) -> Option<SimTime> {
        match self.pos.get(id as usize) {
            Some(&p) if p != ABSENT => Some(self.heap[p as usize].0),
            _ => None,
        }
    }

    /// Set (insert or move) the instant of `id`.
    pub fn set(&mut self, id: u32, t: SimTime) {
        let p = self.pos[id as usize];
        if p == ABSENT {
            self.heap.push((t, id));
            let i = self.heap.len() - 1;
            self.pos[id as usize] = i as u32;
            self.up(i);
        } else {
            let i = p as usize;
            let old = self.heap[i];
            self.heap[i].0 = t;
            if (t, id) < old {
                self.up(i);
            } else {
                self.down(i);
            }
        }
    }

    /// Remove the entry of `id`, returning its instant.
    pub fn remove(&mut self, id: u32) -> Option<SimTime> {
        let p = *self.pos.get(id as usize)?;
        if p == ABSENT {
            return None;
        }
        let i = p as usize;
        let t = self.heap[i].0;
        let last = self.heap.len() - 1;
        self.swap(i, last);
        self.heap.pop();
        self.pos[id as usize] = ABSENT;
        if i < self.heap.len() {
            self.down(i);
            self.up(i);
        }
        Some(t)
    }

    /// Remove and return the earliest entry.
    pub fn pop(&mut self) -> Option<(SimTime, u32)> {
        let top = self.peek()?;
        self.remove(top.1);
        Some(top)
    }

    #[inline]
    fn swap(&mut self, a: usize, b: usize) {
        self.heap.swap(a, b);
        self.pos[self.heap[a].1 as usize] = a as u32;
        self.pos[self.heap[b].1 as usize] = b as u32;
    }

    fn up(&mut self, mut i: usize) {
        while i > 0 {
            let parent = (i - 1) / 2;
            if self.heap[i] < self.heap[parent] {
                self.swap(i, parent);
                i = parent;
            } else {
                break;
            }
        }
    }

    fn down(&mut self, mut i: usize) {
        let n = self.heap.len();
        loop {
            let (l, r) = (2 * i + 1, 2 * i + 2);
            let mut m = i;
            if l < n && self.heap[l] < self.heap[m] {
                m = l;
            }
            if r < n && self.heap[r] < self.heap[m] {
                m = r;
            }
            if m == i {
                break;
            }
            self.swap(i, m);
            i = m;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::collections::BTreeMap;

    proptest! {
        /// Against a BTreeMap model: every operation sequence gives the same entries and
        /// the same order of pops.
        #[test]
        fn matches_a_sorted_model(ops in proptest::collection::vec((0u8..4, 0u32..16, 0u64..50), 0..300)) {
            let mut h = IndexedHeap::new(16);
            let mut model: BTreeMap<u32, u64> = BTreeMap::new();
            for (op, id, t) in ops {
                match op {
                    0 | 1 => { h.set(id, SimTime(t)); model.insert(id, t); }
                    2 => { prop_assert_eq!(h.remove(id).map(|t| t.0), model.remove(&id)); }
                    _ => {
                        let want = model.iter().map(|(&i, &t)| (t, i)).min();
                        let got = h.pop().map(|(t, i)| (t.0, i));
                        prop_assert_eq!(got, want);
                        if let Some((_, i)) = want { model.remove(&i); }
                    }
                }
                prop_assert_eq!(h.len(), model.len());
                for (&i, &t) in &model {
                    prop_assert_eq!(h.get(i), Some(SimTime(t)));
                }
            }
        }
    }
}
