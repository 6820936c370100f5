//! Medium access, the lower MAC a radio front-end runs: each node's carrier sense (the
//! rule of `phy.carrier_sense`), and the slot countdown of its pending transmission,
//! frozen while the medium is busy and resumed after AIFS idle.

use super::*;

impl ChannelEngine {
    /// Start (or restart) the countdown of a node's pending request if its medium is idle.
    pub(super) fn schedule(&mut self, node: NodeId, now: SimTime, fresh: bool) {
        let slot = self.sc.slot.as_nanos().max(1);
        let immediate = self.sc.immediate_access;
        let r = &mut self.radios[node as usize];
        if r.busy {
            return;
        }
        let idle_since = r.idle_since;
        let Some(p) = r.pending.as_mut() else { return };
        if p.fire_at.is_some() {
            return;
        }
        let base = idle_since + p.req.aifs;
        // A request made at `now` starts counting at the first slot boundary after `now`.
        let (start, remaining) = if base > now {
            (base, p.remaining)
        } else {
            let k = (now.0 - base.0) / slot + 1;
            let b = SimTime(base.0 + k * slot);
            (b, if immediate && fresh { 0 } else { p.remaining })
        };
        p.remaining = remaining;
        let fire = SimTime(start.0 + u64::from(remaining) * slot);
        p.count_start = Some(start);
        p.fire_at = Some(fire);
        self.fires.set(node, fire);
    }

    /// Freeze a node's countdown because its medium went busy at `now`.
    pub(super) fn freeze(&mut self, node: NodeId, now: SimTime) {
        let slot = self.sc.slot.as_nanos().max(1);
        let r = &mut self.radios[node as usize];
        let Some(p) = r.pending.as_mut() else { return };
        if p.req.sps.is_some() {
            return; // a grant is not a countdown
        }
        if let (Some(start), Some(_)) = (p.count_start, p.fire_at) {
            if now > start {
                let passed = ((now.0 - start.0) / slot).min(u64::from(p.remaining)) as u32;
                p.remaining -= passed;
            }
            p.count_start = None;
            p.fire_at = None;
            self.fires.remove(node);
        }
    }

    /// Re-evaluate carrier sense and the CBR meter at every node after the air changed
    /// (the summed powers `total_mw` and the locks are kept up to date by the caller).
    pub(super) fn update_sensing(&mut self, now: SimTime) {
        let busy_mw = self.sc.phy.busy_mw;
        let cbr_mw = self.sc.cbr_mw;
        let locks_busy = self.sc.phy.carrier_sense == CarrierSense::ReceiverBusy;
        // First the nodes whose state changed, in a tight loop over the hot arrays (the
        // common case is none), then their changes in node order.
        let mut changed = std::mem::take(&mut self.changed);
        changed.clear();
        let n = self.radios.len();
        let (total, on_air, locks) = (&self.total_mw[..n], &self.on_air[..n], &self.locks[..n]);
        let (cbr_busy, sensed) = (&self.cbr_busy[..n], &self.sensed[..n]);
        for j in 0..n {
            // Without short-circuits: no branch but the rare push.
            let energy = total[j];
            let cbr = on_air[j] || (energy >= cbr_mw);
            let busy = on_air[j] || (energy >= busy_mw) | (locks_busy & locks[j].is_some());
            if (cbr != cbr_busy[j]) || (busy != sensed[j]) {
                changed.push(j as u32);
            }
        }
        for &j in &changed {
            let j = j as usize;
            let energy = self.total_mw[j];
            let cbr = self.on_air[j] || energy >= cbr_mw;
            let busy = self.on_air[j] || energy >= busy_mw || (locks_busy && self.locks[j].is_some());
            if cbr != self.cbr_busy[j] {
                self.cbr_busy[j] = cbr;
                self.metrics.on_busy(j as NodeId, now, cbr);
                if let Some(d) = &mut self.dcc {
                    d.on_busy(j, now, cbr);
                }
            }
            if busy != self.sensed[j] {
                self.sensed[j] = busy;
                let r = &mut self.radios[j];
                r.busy = busy;
                if busy {
                    self.freeze(j as NodeId, now);
                } else {
                    self.radios[j].idle_since = now;
                    self.schedule(j as NodeId, now, false);
                }
            }
        }
        self.changed = changed;
    }
}
