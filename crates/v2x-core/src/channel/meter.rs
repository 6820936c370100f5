//! Meters: each vehicle's CBR over the DCC windows (the same ETSI meter as the CBR
//! metric), reported to it at each window's end, and the running statistics of the
//! user-facing stream.

use super::*;

/// Each vehicle's CBR over the DCC windows [k·T_CBR, (k+1)·T_CBR): the same meter as
/// the CBR metric (`cbr_busy`), reported to the vehicle at each window's end.
#[derive(Debug)]
pub(super) struct DccMeter {
    pub(super) interval: SimDuration,
    /// End of the current window.
    pub(super) next: SimTime,
    /// Busy time in the current window before `since` [ns], per vehicle.
    pub(super) acc_ns: Vec<u64>,
    /// Start of the current busy stretch (clipped to the window), per vehicle.
    pub(super) since: Vec<SimTime>,
}

impl DccMeter {
    pub(super) fn new(vehicles: usize, interval: SimDuration) -> DccMeter {
        DccMeter {
            interval,
            next: SimTime::ZERO + interval,
            acc_ns: vec![0; vehicles],
            since: vec![SimTime::ZERO; vehicles],
        }
    }

    /// The meter of node `j` changed to `busy` at `now` (within the current window).
    pub(super) fn on_busy(&mut self, j: usize, now: SimTime, busy: bool) {
        if j >= self.acc_ns.len() {
            return;
        }
        if busy {
            self.since[j] = now;
        } else {
            self.acc_ns[j] += now.saturating_since(self.since[j]).as_nanos();
        }
    }
}

impl ChannelEngine {
    /// Each vehicle's CBR of every DCC window ending at or before `t`, as downlinks of
    /// the window's end (before anything at `t`: a window holds only what precedes it).
    pub(super) fn dcc_reports(&mut self, t: SimTime) {
        let Some(d) = &mut self.dcc else { return };
        let w = d.interval.as_nanos().max(1);
        while d.next <= t && d.next <= self.sc.end {
            let end = d.next;
            for j in 0..d.acc_ns.len() {
                let mut busy = std::mem::take(&mut d.acc_ns[j]);
                if self.cbr_busy[j] {
                    busy += end.saturating_since(d.since[j]).as_nanos();
                    d.since[j] = end;
                }
                if !self.down[j] && self.sc.present(j as NodeId, end) {
                    let cbr = (busy as f64 / w as f64).min(1.0);
                    self.out.push((j as NodeId, Downlink::Cbr { t: end, cbr }));
                }
            }
            d.next = end + d.interval;
        }
    }

    /// Statistics samples due at or before `t` (taken before anything at `t` happens:
    /// they hold everything before `t`, which is everything before their instant).
    pub(super) fn stream_stats(&mut self, t: SimTime) {
        let Some(tap) = &mut self.tap else { return };
        while tap.next_stats <= t && tap.next_stats <= self.sc.end {
            let m = &self.metrics;
            tap.events.push(StreamEvent::Stats(StatsSample {
                t: tap.next_stats,
                frames_transmitted: m.frames.transmitted,
                frames_decoded: m.frames.decoded,
                collisions: m.frames.collisions,
                cbr: m.cbr_mean(),
                blr: m.blr().unwrap_or(f64::NAN),
                lag_s: tap.lag_s,
            }));
            tap.next_stats += crate::stream::STATS_PERIOD;
        }
    }
}
