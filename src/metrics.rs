//! Ground-truth metrics, computed once, from what the channel sees.
//!
//! * BLR as a ratio of sums: intended (beacon, receiver) pairs not delivered by the
//!   deadline over all intended pairs; beacons never sent count as lost.
//! * Delay of delivered pairs (first decode − generation): mean and percentiles.
//! * PRR by distance, CBR (−85 dBm, windows), inter-packet gap, peak age of
//!   information, and the cause of every failed reception.

use crate::protocol::{Frame, FrameKind, NodeId, NodeState};
use crate::scenario::Scenario;
use crate::time::{SimDuration, SimTime};
use serde::Serialize;

/// The fate of one frame at one receiver.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RxOutcome {
    /// The transmitter itself.
    Own,
    /// Too weak: below the SNR threshold, or below the SINR threshold even without
    /// interference.
    BelowSnr,
    /// The receiver was transmitting during part of the frame.
    HalfDuplex,
    /// Cleared the SNR threshold but not the SINR threshold (overlap with other frames,
    /// or arrived while the receiver was locked on another frame).
    SinrCollision,
    /// In reception (transient state while on air).
    Locked,
    /// Decoded.
    Decoded,
}

/// A fixed-resolution histogram of durations with exact count and sum.
#[derive(Debug, Clone)]
pub struct Histogram {
    res_ns: u64,
    bins: Vec<u64>,
    overflow: u64,
    count: u64,
    sum_ns: u128,
    max_ns: u64,
}

impl Histogram {
    /// Bins of `res` up to `max` (longer values go to an overflow bin).
    pub fn new(res: SimDuration, max: SimDuration) -> Histogram {
        let res_ns = res.as_nanos().max(1);
        let n = (max.as_nanos() / res_ns + 1) as usize;
        Histogram { res_ns, bins: vec![0; n], overflow: 0, count: 0, sum_ns: 0, max_ns: 0 }
    }
    /// Add one value.
    pub fn add(&mut self, d: SimDuration) {
        let ns = d.as_nanos();
        let b = (ns / self.res_ns) as usize;
        match self.bins.get_mut(b) {
            Some(c) => *c += 1,
            None => self.overflow += 1,
        }
        self.count += 1;
        self.sum_ns += ns as u128;
        self.max_ns = self.max_ns.max(ns);
    }
    /// Values added.
    pub fn count(&self) -> u64 {
        self.count
    }
    /// Exact mean [s] (0 if empty).
    pub fn mean_s(&self) -> f64 {
        if self.count == 0 {
            0.0
        } else {
            (self.sum_ns as f64 / self.count as f64) * 1e-9
        }
    }
    /// The `q` quantile as the upper edge of its bin [s] (0 if empty).
    pub fn quantile_s(&self, q: f64) -> f64 {
        if self.count == 0 {
            return 0.0;
        }
        let target = ((q * self.count as f64).ceil() as u64).clamp(1, self.count);
        let mut acc = 0;
        for (i, &c) in self.bins.iter().enumerate() {
            acc += c;
            if acc >= target {
                return ((i as u64 + 1) * self.res_ns).min(self.max_ns) as f64 / 1e9;
            }
        }
        self.max_ns as f64 / 1e9
    }
    /// Fraction of values at or below `d`.
    pub fn cdf_at(&self, d: SimDuration) -> f64 {
        if self.count == 0 {
            return 0.0;
        }
        let last = (d.as_nanos() / self.res_ns) as usize;
        let below: u64 = self.bins.iter().take(last.saturating_add(1).min(self.bins.len())).sum();
        below as f64 / self.count as f64
    }
}

#[derive(Debug, Clone)]
struct BeaconRec {
    gen: SimTime,
    sent: bool,
    evaluated: bool,
    /// Bitset of intended receivers; None = every other vehicle.
    intended: Option<Vec<u64>>,
    delivered: Vec<u64>,
    n_intended: u32,
    n_delivered: u32,
}

#[inline]
fn bit(v: &[u64], i: usize) -> bool {
    v[i / 64] >> (i % 64) & 1 == 1
}

#[derive(Debug, Clone)]
struct BusyMeter {
    since: Option<SimTime>,
    total_ns: u64,
    windows: Vec<u64>,
}

/// Reception outcomes over all (frame, receiver) pairs.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct DropCauses {
    /// Too weak: below the SNR threshold, or below the SINR threshold on noise alone.
    pub below_snr: u64,
    /// SINR below threshold (collision).
    pub sinr_collision: u64,
    /// Receiver transmitting.
    pub half_duplex: u64,
    /// Beacons generated but never put on air (superseded) [beacons].
    pub never_sent: u64,
}

/// Frame counts.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct FrameCounts {
    /// Frames put on air (all kinds).
    pub transmitted: u64,
    /// (frame, receiver) pairs decoded.
    pub decoded: u64,
    /// (frame, receiver) pairs lost to SINR (collisions).
    pub collisions: u64,
    /// First transmissions of beacons.
    pub beacons: u64,
    /// Retransmissions.
    pub retransmissions: u64,
    /// RSU relays.
    pub relays: u64,
}

/// The metrics of a run.
#[derive(Debug, Clone)]
pub struct Metrics {
    vehicles: u32,
    words: usize,
    warmup: SimTime,
    end: SimTime,
    deadline: SimDuration,
    awareness_m: Option<f64>,
    beacons: Vec<Vec<BeaconRec>>,
    /// Delay of delivered pairs.
    pub delay: Histogram,
    prr_bin_m: f64,
    prr: Vec<[u64; 2]>,
    /// Failed receptions by cause.
    pub causes: DropCauses,
    /// Frame counts.
    pub frames: FrameCounts,
    busy: Vec<BusyMeter>,
    cbr_window: SimDuration,
    last_info: Vec<Option<(SimTime, SimTime)>>,
    /// Inter-packet gap between successive receptions of fresh information.
    pub ipg: Histogram,
    /// Peak age of information just before each update.
    pub peak_aoi: Histogram,
    states: Vec<(NodeId, NodeState)>,
    generated_in_window: u64,
    anomalies: u64,
}

/// Mean and percentiles of a delay [s].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DelayStats {
    /// Mean [s].
    pub mean: f64,
    /// Median [s].
    pub p50: f64,
    /// 85th percentile [s].
    pub p85: f64,
    /// 95th percentile [s].
    pub p95: f64,
    /// 99th percentile [s].
    pub p99: f64,
}

impl DelayStats {
    fn of(h: &Histogram) -> DelayStats {
        DelayStats {
            mean: h.mean_s(),
            p50: h.quantile_s(0.50),
            p85: h.quantile_s(0.85),
            p95: h.quantile_s(0.95),
            p99: h.quantile_s(0.99),
        }
    }
}

/// Pair counts behind the BLR.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct PairCounts {
    /// Beacons evaluated (generated in [warmup, end − deadline]).
    pub beacons_evaluated: u64,
    /// Intended (beacon, receiver) pairs.
    pub intended: u64,
    /// Delivered by the deadline.
    pub delivered: u64,
    /// Lost.
    pub lost: u64,
    /// Lost because the beacon never went on air.
    pub lost_never_sent: u64,
}

/// One row of `prr_distance.csv`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PrrRow {
    /// Bin start [m].
    pub distance_from_m: f64,
    /// Bin end [m].
    pub distance_to_m: f64,
    /// Receptions attempted (vehicle beacon transmissions × vehicle receivers).
    pub attempts: u64,
    /// Decoded.
    pub received: u64,
    /// received / attempts.
    pub prr: f64,
}

/// One row of `timeseries.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StateRow {
    /// Sample instant [s].
    pub t_s: f64,
    /// Node name.
    pub node: String,
    /// `vehicle` or `rsu`.
    pub kind: &'static str,
    /// N_est [nodes].
    pub n_est: u32,
    /// Contention window [slots].
    pub cw: u32,
    /// Beacon rate [Hz].
    pub beacon_rate_hz: f64,
    /// Transmit power [dBm].
    pub tx_power_dbm: f64,
    /// Queue length [frames].
    pub queue_len: u32,
    /// Cumulative frames dropped by the node [frames].
    pub dropped: u32,
    /// Channel busy ratio at the node over the preceding window (empty at t < window).
    pub cbr: Option<f64>,
}

impl Metrics {
    /// Empty metrics for the scenario.
    pub fn new(sc: &Scenario) -> Metrics {
        let v = sc.vehicles as usize;
        let n = sc.nodes() as usize;
        let windows = (sc.end.as_nanos() / sc.cbr_window.as_nanos().max(1) + 1) as usize;
        Metrics {
            vehicles: sc.vehicles,
            words: v.div_ceil(64).max(1),
            warmup: sc.warmup,
            end: sc.end,
            deadline: sc.deadline,
            awareness_m: sc.awareness_range_m,
            beacons: vec![Vec::new(); v],
            delay: Histogram::new(SimDuration::from_micros(1), sc.deadline),
            prr_bin_m: sc.prr_bin_m,
            prr: Vec::new(),
            causes: DropCauses::default(),
            frames: FrameCounts::default(),
            busy: vec![BusyMeter { since: None, total_ns: 0, windows: vec![0; windows] }; n],
            cbr_window: sc.cbr_window,
            last_info: vec![None; v * v],
            ipg: Histogram::new(SimDuration::from_micros(100), SimDuration::from_secs_f64(60.0)),
            peak_aoi: Histogram::new(SimDuration::from_micros(100), SimDuration::from_secs_f64(60.0)),
            states: Vec::new(),
            generated_in_window: 0,
            anomalies: 0,
        }
    }

    /// A vehicle generated beacon `msg_id` at `g`; `positions` of every node at `g`.
    pub fn on_generated(&mut self, s: NodeId, msg_id: u32, g: SimTime, positions: &[(f64, f64)]) {
        let v = self.vehicles as usize;
        let Some(list) = self.beacons.get_mut(s as usize) else { return };
        if msg_id as usize != list.len() {
            self.anomalies += 1;
            return;
        }
        let evaluated = g >= self.warmup && g + self.deadline <= self.end;
        if g >= self.warmup && g < self.end {
            self.generated_in_window += 1;
        }
        let (intended, n_intended) = match self.awareness_m {
            None => (None, v.saturating_sub(1) as u32),
            Some(range) => {
                let mut bits = vec![0u64; self.words];
                let (xs, ys) = positions[s as usize];
                let mut n = 0;
                for (j, &(x, y)) in positions.iter().take(v).enumerate() {
                    if j != s as usize && (x - xs).hypot(y - ys) <= range {
                        bits[j / 64] |= 1 << (j % 64);
                        n += 1;
                    }
                }
                (Some(bits), n)
            }
        };
        list.push(BeaconRec {
            gen: g,
            sent: false,
            evaluated,
            intended,
            delivered: vec![0; self.words],
            n_intended,
            n_delivered: 0,
        });
    }

    /// A frame went on air.
    pub fn on_tx_start(&mut self, _tx: NodeId, f: &Frame, _t: SimTime) {
        self.frames.transmitted += 1;
        match (f.kind, f.attempt) {
            (FrameKind::Relay, _) => self.frames.relays += 1,
            (FrameKind::Beacon, 0) => self.frames.beacons += 1,
            (FrameKind::Beacon, _) => self.frames.retransmissions += 1,
        }
        if f.kind == FrameKind::Beacon {
            if let Some(r) = self.beacons.get_mut(f.origin as usize).and_then(|l| l.get_mut(f.msg_id as usize)) {
                r.sent = true;
            }
        }
    }

    /// The outcome of frame `f` (from `tx`, started at `start`) at receiver `j`, at its end `t`.
    #[allow(clippy::too_many_arguments)]
    pub fn on_reception(
        &mut self,
        f: &Frame,
        tx: NodeId,
        j: NodeId,
        distance_m: f64,
        start: SimTime,
        t: SimTime,
        outcome: RxOutcome,
    ) {
        match outcome {
            RxOutcome::Decoded => self.frames.decoded += 1,
            RxOutcome::BelowSnr => self.causes.below_snr += 1,
            RxOutcome::SinrCollision => {
                self.causes.sinr_collision += 1;
                self.frames.collisions += 1;
            }
            RxOutcome::HalfDuplex => self.causes.half_duplex += 1,
            RxOutcome::Own | RxOutcome::Locked => {}
        }
        let v = self.vehicles;
        if j >= v {
            return;
        }
        let decoded = outcome == RxOutcome::Decoded;
        if f.kind == FrameKind::Beacon && tx < v && start >= self.warmup {
            let b = (distance_m / self.prr_bin_m) as usize;
            if self.prr.len() <= b {
                self.prr.resize(b + 1, [0, 0]);
            }
            self.prr[b][0] += 1;
            self.prr[b][1] += decoded as u64;
        }
        if !decoded || f.origin == j || f.origin >= v {
            return;
        }
        let ju = j as usize;
        if let Some(r) = self.beacons[f.origin as usize].get_mut(f.msg_id as usize) {
            let intended = r.intended.as_ref().is_none_or(|b| bit(b, ju));
            if r.evaluated && intended && !bit(&r.delivered, ju) && t <= r.gen + self.deadline {
                r.delivered[ju / 64] |= 1 << (ju % 64);
                r.n_delivered += 1;
                self.delay.add(t - r.gen);
            }
        }
        let idx = ju * v as usize + f.origin as usize;
        let fresh = self.last_info[idx].is_none_or(|(_, g)| f.gen_time > g);
        if fresh {
            if let Some((rx_prev, g_prev)) = self.last_info[idx] {
                if t >= self.warmup {
                    self.ipg.add(t - rx_prev);
                    self.peak_aoi.add(t - g_prev);
                }
            }
            self.last_info[idx] = Some((t, f.gen_time));
        }
    }

    /// Carrier sense at node `j` changed at `t`.
    pub fn on_busy(&mut self, j: NodeId, t: SimTime, busy: bool) {
        let m = &mut self.busy[j as usize];
        if busy {
            m.since = Some(t);
        } else if let Some(s) = m.since.take() {
            add_busy(m, s, t, self.warmup, self.end, self.cbr_window);
        }
    }

    /// A state sample from node `j`. Transports may deliver samples late; every use
    /// sorts them by (time, node) first, so the order of arrival never matters.
    pub fn on_state(&mut self, j: NodeId, s: NodeState) {
        self.states.push((j, s));
    }

    fn sorted_states(&self) -> Vec<&(NodeId, NodeState)> {
        let mut v: Vec<&(NodeId, NodeState)> = self.states.iter().collect();
        v.sort_by_key(|(j, s)| (s.t, *j));
        v
    }

    /// Close open intervals at the end of the run.
    pub fn finish(&mut self, end: SimTime) {
        for m in &mut self.busy {
            if let Some(s) = m.since.take() {
                add_busy(m, s, end, self.warmup, self.end, self.cbr_window);
                m.since = Some(end);
            }
        }
    }

    /// Counts behind the BLR.
    pub fn pairs(&self) -> PairCounts {
        let mut p = PairCounts::default();
        for r in self.beacons.iter().flatten().filter(|r| r.evaluated) {
            p.beacons_evaluated += 1;
            p.intended += r.n_intended as u64;
            p.delivered += r.n_delivered as u64;
            if !r.sent {
                p.lost_never_sent += r.n_intended as u64;
            }
        }
        p.lost = p.intended - p.delivered;
        p
    }

    /// BLR = lost / intended (0 if nothing was intended).
    pub fn blr(&self) -> f64 {
        let p = self.pairs();
        if p.intended == 0 {
            0.0
        } else {
            p.lost as f64 / p.intended as f64
        }
    }

    /// Delay statistics of delivered pairs.
    pub fn delay_stats(&self) -> DelayStats {
        DelayStats::of(&self.delay)
    }

    /// Inter-packet gap statistics.
    pub fn ipg_stats(&self) -> DelayStats {
        DelayStats::of(&self.ipg)
    }

    /// Peak age-of-information statistics.
    pub fn peak_aoi_stats(&self) -> DelayStats {
        DelayStats::of(&self.peak_aoi)
    }

    /// Beacons generated but never put on air (all, not only evaluated).
    pub fn never_sent(&self) -> u64 {
        self.beacons.iter().flatten().filter(|r| !r.sent).count() as u64
    }

    /// Failed receptions by cause, with never-sent beacons.
    pub fn drop_causes(&self) -> DropCauses {
        DropCauses { never_sent: self.never_sent(), ..self.causes }
    }

    /// Mean CBR over vehicles, over [warmup, end).
    pub fn cbr_mean(&self) -> f64 {
        let v = self.vehicles as usize;
        let span = self.end.saturating_since(self.warmup).as_nanos();
        if v == 0 || span == 0 {
            return 0.0;
        }
        let busy: u64 = self.busy.iter().take(v).map(|m| m.total_ns).sum();
        busy as f64 / (v as f64 * span as f64)
    }

    /// Beacons generated per vehicle per second over [warmup, end) [Hz].
    pub fn mean_beacon_rate_hz(&self) -> f64 {
        let span = self.end.saturating_since(self.warmup).as_secs_f64();
        if self.vehicles == 0 || span <= 0.0 {
            return 0.0;
        }
        self.generated_in_window as f64 / (self.vehicles as f64 * span)
    }

    /// Mean of the RSU power samples taken at or after warmup [dBm] (None without RSUs).
    pub fn mean_rsu_power_dbm(&self) -> Option<f64> {
        let xs: Vec<f64> = self
            .sorted_states()
            .into_iter()
            .filter(|(j, s)| *j >= self.vehicles && s.t >= self.warmup)
            .map(|(_, s)| s.tx_power_dbm)
            .collect();
        (!xs.is_empty()).then(|| xs.iter().sum::<f64>() / xs.len() as f64)
    }

    /// Mean N_est and CW over vehicle samples at or after warmup.
    pub fn mean_vehicle_n_est_cw(&self) -> (f64, f64) {
        let xs: Vec<&NodeState> = self
            .sorted_states()
            .into_iter()
            .filter(|(j, s)| *j < self.vehicles && s.t >= self.warmup)
            .map(|(_, s)| s)
            .collect();
        if xs.is_empty() {
            return (0.0, 0.0);
        }
        let n = xs.len() as f64;
        (xs.iter().map(|s| s.n_est as f64).sum::<f64>() / n, xs.iter().map(|s| s.cw as f64).sum::<f64>() / n)
    }

    /// Messages that did not fit the ground truth (e.g. out-of-order beacon ids).
    pub fn anomalies(&self) -> u64 {
        self.anomalies
    }

    /// PRR by distance bin.
    pub fn prr_rows(&self) -> Vec<PrrRow> {
        self.prr
            .iter()
            .enumerate()
            .map(|(i, &[a, r])| PrrRow {
                distance_from_m: i as f64 * self.prr_bin_m,
                distance_to_m: (i + 1) as f64 * self.prr_bin_m,
                attempts: a,
                received: r,
                prr: if a == 0 { 0.0 } else { r as f64 / a as f64 },
            })
            .collect()
    }

    /// The delay CDF at `step` resolution up to the deadline: (delay [s], CDF).
    pub fn delay_cdf(&self, step: SimDuration) -> Vec<(f64, f64)> {
        let step = step.as_nanos().max(1);
        (0..=self.deadline.as_nanos() / step)
            .map(|k| {
                let d = SimDuration(k * step);
                (d.as_secs_f64(), self.delay.cdf_at(d))
            })
            .collect()
    }

    /// The time series, in (time, node) order, with the CBR of the preceding window.
    pub fn state_rows(&self, name: impl Fn(NodeId) -> String) -> Vec<StateRow> {
        let rows = self.sorted_states();
        let w = self.cbr_window.as_nanos().max(1);
        rows.into_iter()
            .map(|&(j, s)| {
                let k = s.t.as_nanos() / w;
                let cbr = (k >= 1 && s.t.as_nanos() % w == 0)
                    .then(|| self.busy[j as usize].windows.get(k as usize - 1))
                    .flatten()
                    .map(|&b| b as f64 / w as f64);
                StateRow {
                    t_s: s.t.as_secs_f64(),
                    node: name(j),
                    kind: if j < self.vehicles { "vehicle" } else { "rsu" },
                    n_est: s.n_est,
                    cw: s.cw,
                    beacon_rate_hz: s.beacon_rate_hz,
                    tx_power_dbm: s.tx_power_dbm,
                    queue_len: s.queue_len,
                    dropped: s.dropped,
                    cbr,
                }
            })
            .collect()
    }
}

fn add_busy(m: &mut BusyMeter, s: SimTime, e: SimTime, warmup: SimTime, end: SimTime, window: SimDuration) {
    let (a, b) = (s.max(warmup), e.min(end));
    if b > a {
        m.total_ns += (b - a).as_nanos();
    }
    let w = window.as_nanos().max(1);
    let (mut t, e) = (s.as_nanos(), e.min(end).as_nanos());
    while t < e {
        let k = (t / w) as usize;
        let next = ((k as u64 + 1) * w).min(e);
        if let Some(slot) = m.windows.get_mut(k) {
            *slot += next - t;
        }
        t = next;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn histogram_quantiles() {
        let mut h = Histogram::new(SimDuration::from_micros(1), SimDuration::from_secs_f64(1.0));
        for us in 1..=100u64 {
            h.add(SimDuration::from_micros(us) + SimDuration(500));
        }
        assert_eq!(h.count(), 100);
        assert!((h.mean_s() - 50.5e-6 - 0.5e-6).abs() < 1e-12);
        assert!((h.quantile_s(0.5) - 51e-6).abs() < 1e-12, "{}", h.quantile_s(0.5));
        assert!((h.quantile_s(0.99) - 100e-6).abs() < 1e-12);
        assert!((h.cdf_at(SimDuration::from_micros(10)) - 0.10).abs() < 1e-12);
    }
}
