//! The recording's time-order buffer: messages wait here until nothing earlier can
//! still arrive, then leave in key order.
//!
//! Almost every message arrives in key order (deliveries and statistics come at the
//! instant the channel reaches; clock ticks are made in order), and only a few arrive
//! late (a node's state samples reach the channel when the node is next stepped). So
//! the buffer is a queue for the keys that arrive in order and an ordered map for the
//! rest, merged when they leave: each in-order message costs O(1), where one ordered map
//! for all costs a search and, at tens of thousands of waiting messages, the moves and
//! cache misses of a deep tree. The order out is the same as one map's: keys are
//! unique, and each structure is sorted.

use std::collections::{BTreeMap, VecDeque};

/// Messages by a unique key `K`, taken out in key order.
pub(crate) struct TimeOrder<K, V> {
    /// Keys in strictly increasing order, each larger than every key before it.
    run: VecDeque<(K, V)>,
    /// Keys that arrived below the queue's last one.
    late: BTreeMap<K, V>,
}

impl<K: Ord + Copy, V> TimeOrder<K, V> {
    /// An empty buffer.
    pub(crate) fn new() -> TimeOrder<K, V> {
        TimeOrder { run: VecDeque::new(), late: BTreeMap::new() }
    }

    /// Add `v` under `key`, which no message in the buffer has.
    pub(crate) fn push(&mut self, key: K, v: V) {
        match self.run.back() {
            Some((last, _)) if key <= *last => {
                self.late.insert(key, v);
            }
            _ => self.run.push_back((key, v)),
        }
    }

    /// The smallest key's message, if its key is below `limit` (by `below`).
    pub(crate) fn pop_if(&mut self, below: impl Fn(&K) -> bool) -> Option<(K, V)> {
        let from_run = match (self.run.front(), self.late.first_key_value()) {
            (Some((a, _)), Some((b, _))) => a < b,
            (Some(_), None) => true,
            (None, Some(_)) => false,
            (None, None) => return None,
        };
        if from_run {
            let (k, _) = self.run.front()?;
            if !below(k) {
                return None;
            }
            self.run.pop_front()
        } else {
            let entry = self.late.first_entry()?;
            if !below(entry.key()) {
                return None;
            }
            Some(entry.remove_entry())
        }
    }

    /// Messages waiting.
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.run.len() + self.late.len()
    }
}

#[cfg(test)]
mod tests {
    use super::TimeOrder;
    use std::collections::BTreeMap;

    /// A small deterministic generator (SplitMix64) for the sequences below.
    fn next(s: &mut u64) -> u64 {
        *s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = *s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1330_11EB);
        z ^ (z >> 31)
    }

    /// Keys mostly in order with some late ones, taken out below rising limits: the
    /// same messages in the same order as one ordered map gives.
    #[test]
    fn leaves_in_the_order_of_one_ordered_map() {
        for seed in 0..50 {
            let mut s = seed;
            let mut ours = TimeOrder::new();
            let mut map = BTreeMap::new();
            let (mut now, mut arrival) = (0u64, 0u64);
            let (mut out_ours, mut out_map) = (Vec::new(), Vec::new());
            for _ in 0..2000 {
                now += next(&mut s) % 5;
                let late = next(&mut s) % 4 == 0;
                let t = if late { now.saturating_sub(next(&mut s) % 40) } else { now };
                arrival += 1;
                let key = (t, next(&mut s) % 3, arrival);
                ours.push(key, arrival);
                map.insert(key, arrival);
                if next(&mut s) % 8 == 0 {
                    let limit = now.saturating_sub(next(&mut s) % 30);
                    while let Some(m) = ours.pop_if(|k| k.0 < limit) {
                        out_ours.push(m);
                    }
                    while let Some(e) = map.first_entry() {
                        if e.key().0 >= limit {
                            break;
                        }
                        out_map.push(e.remove_entry());
                    }
                }
            }
            while let Some(m) = ours.pop_if(|_| true) {
                out_ours.push(m);
            }
            out_map.extend(map);
            assert_eq!(out_ours, out_map, "seed {seed}");
            assert_eq!(ours.len(), 0);
        }
    }

    #[test]
    fn nothing_at_or_above_the_limit_leaves() {
        let mut b = TimeOrder::new();
        b.push(5, 'a');
        b.push(3, 'b');
        assert_eq!(b.pop_if(|k| *k < 3), None);
        assert_eq!(b.pop_if(|k| *k < 4), Some((3, 'b')));
        assert_eq!(b.pop_if(|k| *k < 5), None);
        assert_eq!(b.len(), 1);
    }
}
