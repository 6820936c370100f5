//! Ground-truth metrics, computed once, from what the channel sees.
//!
//! * BLR as a ratio of sums: intended (beacon, receiver) pairs not delivered by the
//!   deadline over all intended pairs; beacons never sent count as lost. Area-wide
//!   (every other vehicle is an intended receiver) and within the awareness range,
//!   side by side; `None` when no pair could be evaluated.
//! * The cause of every lost pair, one per pair, so that the causes add up to the
//!   lost pairs: among the copies of the beacon (its transmissions and the RSU relays)
//!   that reached the receiver by the deadline, the one that came closest to being
//!   decoded decides (SINR collision > receiver busy > half duplex > below SNR); with
//!   no copy by the deadline the pair was never sent, or late.
//! * Delay of delivered pairs (first decode − generation): mean and percentiles; PRR
//!   within a latency budget.
//! * PRR by distance, CBR (−85 dBm, per window: mean, p95, max), inter-packet gap, peak
//!   age of information, and the outcome of every (frame, receiver) reception.

use crate::protocol::{ExternalInput, Frame, FrameKind, NodeId, NodeState};
use crate::scenario::Scenario;
use crate::time::{SimDuration, SimTime};
use serde::Serialize;

/// The fate of one frame at one receiver.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RxOutcome {
    /// The transmitter itself.
    Own,
    /// Too weak: below the SNR threshold, or below the SINR threshold even without
    /// interference (whatever else happened at the receiver).
    BelowSnr,
    /// The receiver was transmitting during part of the frame.
    HalfDuplex,
    /// The receiver was already locked on another frame when this one began (no
    /// capture): it never synchronised to it.
    ReceiverBusy,
    /// The receiver locked on it (or it started in the same instant as a stronger
    /// frame), but its minimum SINR stayed below the threshold: a collision.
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
    /// At most this many bins: a longer range gets a coarser resolution.
    pub const MAX_BINS: u64 = 1 << 20;

    /// Bins of `res` up to `max` (longer values go to an overflow bin); the resolution
    /// is coarsened to keep at most [`Histogram::MAX_BINS`] bins (8 MiB).
    pub fn new(res: SimDuration, max: SimDuration) -> Histogram {
        let res_ns = res.as_nanos().max(1).max(max.as_nanos().div_ceil(Self::MAX_BINS - 1));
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
    /// Its resolution [ns].
    pub fn resolution_ns(&self) -> u64 {
        self.res_ns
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
    /// The CDF at 0, step, 2·step, … (`points` values) in one pass over the bins.
    pub fn cdf_steps(&self, step_ns: u64, points: u64) -> Vec<f64> {
        let mut out = Vec::with_capacity(points as usize);
        let (mut acc, mut bin) = (0u64, 0usize);
        for k in 0..points {
            let last = ((k * step_ns) / self.res_ns) as usize;
            while bin <= last && bin < self.bins.len() {
                acc += self.bins[bin];
                bin += 1;
            }
            out.push(if self.count == 0 { 0.0 } else { acc as f64 / self.count as f64 });
        }
        out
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

/// Pair states: 0 = not intended (the origin itself); the rest in order of precedence.
const P_NONE: u8 = 1;
const P_BELOW_SNR: u8 = 2;
const P_HALF_DUPLEX: u8 = 3;
const P_RECEIVER_BUSY: u8 = 4;
const P_SINR: u8 = 5;
const P_DELIVERED: u8 = 6;
/// Flag: the receiver was within the awareness range of the sender at generation.
const IN_RANGE: u8 = 0x80;

#[derive(Debug, Clone)]
struct BeaconRec {
    gen: SimTime,
    sent: bool,
    /// The state of each (this beacon, vehicle) pair while its cause can still change;
    /// empty if the beacon is not evaluated.
    pairs: Vec<u8>,
    /// Delay of each pair delivered so far (receiver, delay): counted when the beacon
    /// closes at its deadline, so that an interrupted run can leave out (censor) the
    /// beacons whose deadline it did not reach.
    delivered: Vec<(u32, SimDuration)>,
}

/// A vehicle's beacons whose deadline has not passed: msg ids `base..base + open.len()`.
/// Closed beacons are counted and dropped, so memory does not grow with time.
#[derive(Debug, Clone, Default)]
struct BeaconLog {
    base: u32,
    open: std::collections::VecDeque<BeaconRec>,
}

impl BeaconLog {
    fn get_mut(&mut self, msg_id: u32) -> Option<&mut BeaconRec> {
        msg_id.checked_sub(self.base).and_then(|k| self.open.get_mut(k as usize))
    }
}

#[derive(Debug, Clone)]
struct BusyMeter {
    since: Option<SimTime>,
    total_ns: u64,
    windows: Vec<u64>,
}

/// Why (beacon, receiver) pairs were lost: one cause per lost pair, so the causes add
/// up to `pairs.lost` [pairs].
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct DropCauses {
    /// No copy reaching the receiver was strong enough to be decoded even alone.
    pub below_snr: u64,
    /// The best copy found the receiver transmitting.
    pub half_duplex: u64,
    /// The best copy found the receiver locked on another frame.
    pub receiver_busy: u64,
    /// The best copy was received but interference kept its SINR below the threshold.
    pub sinr_collision: u64,
    /// The beacon went on air but no copy reached the receiver by the deadline.
    pub late: u64,
    /// The beacon never went on air (superseded by a newer one).
    pub never_sent: u64,
}

impl DropCauses {
    /// Sum of every cause [pairs].
    pub fn total(&self) -> u64 {
        self.below_snr + self.half_duplex + self.receiver_busy + self.sinr_collision + self.late + self.never_sent
    }
}

/// Outcomes of (frame, receiver) receptions, every frame at every other node.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct ReceptionCounts {
    /// Decoded.
    pub decoded: u64,
    /// Too weak to be decoded even alone.
    pub below_snr: u64,
    /// Receiver transmitting.
    pub half_duplex: u64,
    /// Receiver locked on another frame.
    pub receiver_busy: u64,
    /// SINR below the threshold.
    pub sinr_collision: u64,
}

impl ReceptionCounts {
    fn add(&mut self, o: RxOutcome) {
        match o {
            RxOutcome::Decoded => self.decoded += 1,
            RxOutcome::BelowSnr => self.below_snr += 1,
            RxOutcome::HalfDuplex => self.half_duplex += 1,
            RxOutcome::ReceiverBusy => self.receiver_busy += 1,
            RxOutcome::SinrCollision => self.sinr_collision += 1,
            RxOutcome::Own | RxOutcome::Locked => {}
        }
    }
    /// Receptions counted [receptions].
    pub fn total(&self) -> u64 {
        self.decoded + self.below_snr + self.half_duplex + self.receiver_busy + self.sinr_collision
    }
}

/// One row of `nodes.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NodeRow {
    /// Node name.
    pub node: String,
    /// `vehicle` or `rsu`.
    pub kind: &'static str,
    /// Frames it put on air [frames].
    pub transmitted: u64,
    /// Frames it decoded [frames].
    pub decoded: u64,
    /// Frames too weak to decode even alone [frames].
    pub below_snr: u64,
    /// Frames missed while it was transmitting [frames].
    pub half_duplex: u64,
    /// Frames missed while locked on another [frames].
    pub receiver_busy: u64,
    /// Frames lost to SINR below the threshold [frames].
    pub sinr_collision: u64,
    /// Its channel busy ratio over [warmup, end) (empty for an empty span).
    pub cbr: Option<f64>,
}

/// Frame counts.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct FrameCounts {
    /// Frames put on air (all kinds).
    pub transmitted: u64,
    /// (frame, receiver) pairs decoded.
    pub decoded: u64,
    /// (frame, receiver) pairs lost to overlapping frames: SINR collisions and
    /// receivers busy on another frame.
    pub collisions: u64,
    /// First transmissions of beacons.
    pub beacons: u64,
    /// Retransmissions.
    pub retransmissions: u64,
    /// RSU relays.
    pub relays: u64,
    /// Application payloads of external vehicles (not beacons: outside the BLR).
    pub payloads: u64,
}

/// The last fresh information of every (receiver, origin) pair: (reception instant,
/// generation instant), the reception `NEVER` until the first. Dense (16 bytes per
/// vehicle pair, direct indexing) up to [`LastInfo::DENSE_MAX_VEHICLES`] vehicles, sparse
/// beyond (only the pairs that ever decoded, so that 10 000 vehicles do not need 1.6 GB).
#[derive(Debug, Clone)]
enum LastInfo {
    Dense {
        v: usize,
        cells: Vec<(SimTime, SimTime)>,
    },
    /// Per origin, by receiver.
    Sparse(Vec<crate::rng::IdHashMap<NodeId, (SimTime, SimTime)>>),
}

const NEVER: SimTime = SimTime(u64::MAX);

impl LastInfo {
    /// Largest vehicle count kept dense (2 048² × 16 B = 64 MiB).
    const DENSE_MAX_VEHICLES: usize = 2048;

    fn new(v: usize) -> LastInfo {
        if v <= Self::DENSE_MAX_VEHICLES {
            LastInfo::Dense { v, cells: vec![(NEVER, SimTime::ZERO); v * v] }
        } else {
            LastInfo::Sparse(vec![Default::default(); v])
        }
    }

    #[inline]
    fn get(&mut self, rx: usize, origin: NodeId) -> &mut (SimTime, SimTime) {
        match self {
            // Origin-major: the receivers of one frame are adjacent in memory.
            LastInfo::Dense { v, cells } => &mut cells[origin as usize * *v + rx],
            LastInfo::Sparse(maps) => maps[origin as usize].entry(rx as NodeId).or_insert((NEVER, SimTime::ZERO)),
        }
    }
}

/// The metrics of a run.
#[derive(Debug, Clone)]
pub struct Metrics {
    vehicles: u32,
    warmup: SimTime,
    end: SimTime,
    deadline: SimDuration,
    budget: SimDuration,
    awareness_m: Option<f64>,
    beacons: Vec<BeaconLog>,
    /// Beacons generated but never put on air, among those closed.
    never_sent: u64,
    /// Delay of delivered pairs.
    pub delay: Histogram,
    prr_bin_m: f64,
    prr: Vec<[u64; 2]>,
    /// Every (frame, receiver) reception by outcome.
    pub receptions: ReceptionCounts,
    rx_by_node: Vec<ReceptionCounts>,
    /// Frames put on air, per node.
    tx_by_node: Vec<u64>,
    pairs: PairCounts,
    awareness: PairCounts,
    causes: DropCauses,
    /// Frame counts.
    pub frames: FrameCounts,
    cw_sum: u64,
    cw_n: u64,
    busy: Vec<BusyMeter>,
    cbr_window: SimDuration,
    /// Per (receiver, origin): (last reception, its generation time) of fresh information.
    last_info: LastInfo,
    /// Inter-packet gap between successive receptions of fresh information.
    pub ipg: Histogram,
    /// Peak age of information just before each update.
    pub peak_aoi: Histogram,
    states: Vec<(NodeId, NodeState, (f64, f64))>,
    generated_in_window: u64,
    anomalies: u64,
    down: Vec<bool>,
    emulated: u32,
    stale_after: SimDuration,
    external: Vec<ExternalCounts>,
}

/// What one external vehicle's stack did in a run, from the inputs applied.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct ExternalCounts {
    /// Poses applied [poses].
    pub poses: u64,
    /// Largest gap between successive poses, the end of the run included [s].
    pub max_pose_gap_s: f64,
    /// Gaps longer than `external.stale_after_s` (the pose went stale) [gaps].
    pub stale_episodes: u64,
    /// Time spent stale: the excess of those gaps over `stale_after_s` [s].
    pub stale_s: f64,
    /// Payloads the stack handed to the vehicle [payloads].
    pub payloads_received: u64,
    /// Payloads dropped because the vehicle's queue was full [payloads].
    pub payloads_dropped: u64,
    /// Payload frames put on air [frames].
    pub payloads_sent: u64,
    /// Decodes of its payload frames, over every receiver [receptions].
    pub payload_receptions: u64,
    #[serde(skip)]
    last_pose: Option<SimTime>,
}

impl ExternalCounts {
    fn gap(&mut self, gap: SimDuration, stale_after: SimDuration) {
        self.max_pose_gap_s = self.max_pose_gap_s.max(gap.as_secs_f64());
        if gap > stale_after {
            self.stale_episodes += 1;
            self.stale_s += SimDuration(gap.0 - stale_after.0).as_secs_f64();
        }
    }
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

/// Pair counts behind a BLR.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct PairCounts {
    /// Beacons evaluated (generated in [warmup, end − deadline]).
    pub beacons_evaluated: u64,
    /// Intended (beacon, receiver) pairs.
    pub intended: u64,
    /// Delivered by the deadline.
    pub delivered: u64,
    /// Delivered within the latency budget.
    pub delivered_in_budget: u64,
    /// Lost.
    pub lost: u64,
}

impl PairCounts {
    /// lost / intended, `None` when no pair was intended.
    pub fn blr(&self) -> Option<f64> {
        (self.intended > 0).then(|| self.lost as f64 / self.intended as f64)
    }
    /// delivered within the latency budget / intended, `None` when no pair was intended.
    pub fn prr_within_budget(&self) -> Option<f64> {
        (self.intended > 0).then(|| self.delivered_in_budget as f64 / self.intended as f64)
    }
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
    /// Position at the sample instant [m].
    pub x_m: f64,
    /// Position at the sample instant [m].
    pub y_m: f64,
}

impl Metrics {
    /// Empty metrics for the scenario.
    pub fn new(sc: &Scenario) -> Metrics {
        let v = sc.vehicles as usize;
        let n = sc.nodes() as usize;
        Metrics {
            vehicles: sc.vehicles,
            warmup: sc.warmup,
            end: sc.end,
            deadline: sc.deadline,
            budget: sc.latency_budget,
            awareness_m: sc.awareness_range_m,
            beacons: vec![BeaconLog::default(); v],
            never_sent: 0,
            delay: Histogram::new(SimDuration::from_micros(1), sc.deadline),
            prr_bin_m: sc.prr_bin_m,
            prr: Vec::new(),
            receptions: ReceptionCounts::default(),
            rx_by_node: vec![ReceptionCounts::default(); n],
            tx_by_node: vec![0; n],
            pairs: PairCounts::default(),
            awareness: PairCounts::default(),
            causes: DropCauses::default(),
            frames: FrameCounts::default(),
            cw_sum: 0,
            cw_n: 0,
            busy: vec![BusyMeter { since: None, total_ns: 0, windows: Vec::new() }; n],
            cbr_window: sc.cbr_window,
            last_info: LastInfo::new(v),
            ipg: Histogram::new(SimDuration::from_micros(100), SimDuration::from_secs_f64(60.0)),
            peak_aoi: Histogram::new(SimDuration::from_micros(100), SimDuration::from_secs_f64(60.0)),
            // Exactly the samples a complete run delivers (one per node per interval), so
            // the vector never doubles past what the time series needs.
            states: Vec::with_capacity(
                n.saturating_mul((sc.end.as_nanos() / sc.state_interval.as_nanos().max(1)) as usize + 1).min(1 << 28),
            ),
            generated_in_window: 0,
            anomalies: 0,
            down: vec![false; v],
            emulated: sc.emulated,
            stale_after: sc.external.stale_after,
            external: vec![ExternalCounts::default(); (sc.vehicles - sc.emulated) as usize],
        }
    }

    fn external_of(&mut self, node: NodeId) -> Option<&mut ExternalCounts> {
        node.checked_sub(self.emulated).and_then(|i| self.external.get_mut(i as usize))
    }

    /// An external vehicle applied an input at `t` (`dropped`: a payload its full queue
    /// refused).
    pub fn on_input(&mut self, node: NodeId, t: SimTime, input: &ExternalInput, dropped: bool) {
        let stale_after = self.stale_after;
        let Some(e) = self.external_of(node) else { return };
        match input {
            ExternalInput::Pose { .. } => {
                if let Some(last) = e.last_pose {
                    e.gap(t.saturating_since(last), stale_after);
                }
                e.last_pose = Some(t);
                e.poses += 1;
            }
            ExternalInput::Payload { .. } => {
                e.payloads_received += 1;
                e.payloads_dropped += dropped as u64;
            }
        }
    }

    /// Per external vehicle (in id order), what its stack did.
    pub fn external(&self) -> &[ExternalCounts] {
        &self.external
    }

    /// Vehicle `node` is down from `t` on (its process was lost): it is no intended
    /// receiver of beacons generated from now on.
    pub fn mark_down(&mut self, node: NodeId, _t: SimTime) {
        if let Some(d) = self.down.get_mut(node as usize) {
            *d = true;
        }
    }

    /// A vehicle generated beacon `msg_id` at `g`; `positions` of every node at `g`.
    pub fn on_generated(&mut self, s: NodeId, msg_id: u32, g: SimTime, positions: &[(f64, f64)]) {
        let v = self.vehicles as usize;
        if s as usize >= v {
            return;
        }
        self.close_past_deadline(s as usize, g);
        let log = &self.beacons[s as usize];
        if msg_id as u64 != log.base as u64 + log.open.len() as u64 {
            self.anomalies += 1;
            return;
        }
        let evaluated = g >= self.warmup && g + self.deadline <= self.end;
        if g >= self.warmup && g < self.end {
            self.generated_in_window += 1;
        }
        let mut pairs = Vec::new();
        if evaluated {
            pairs = vec![P_NONE; v];
            pairs[s as usize] = 0;
            for (j, _) in self.down.iter().enumerate().filter(|(j, d)| **d && *j != s as usize) {
                pairs[j] = 0;
            }
            if let Some(range) = self.awareness_m {
                let (xs, ys) = positions[s as usize];
                let range2 = range * range;
                for (j, &(x, y)) in positions.iter().take(v).enumerate() {
                    let (dx, dy) = (x - xs, y - ys);
                    if j != s as usize && !self.down[j] && dx * dx + dy * dy <= range2 {
                        pairs[j] |= IN_RANGE;
                    }
                }
            } else {
                pairs.iter_mut().filter(|p| **p != 0).for_each(|p| *p |= IN_RANGE);
            }
        }
        self.beacons[s as usize].open.push_back(BeaconRec { gen: g, sent: false, pairs, delivered: Vec::new() });
    }

    /// Close vehicle `s`'s beacons whose deadline passed before `now` (receptions up
    /// to the deadline have all been seen): count their pairs, delays and causes, and
    /// drop them.
    fn close_past_deadline(&mut self, s: usize, now: SimTime) {
        while self.beacons[s].open.front().is_some_and(|r| r.gen + self.deadline < now) {
            let log = &mut self.beacons[s];
            let Some(r) = log.open.pop_front() else { break };
            log.base += 1;
            self.close(r);
        }
    }

    fn close(&mut self, r: BeaconRec) {
        self.never_sent += !r.sent as u64;
        if r.pairs.is_empty() {
            return;
        }
        self.pairs.beacons_evaluated += 1;
        self.awareness.beacons_evaluated += 1;
        for &p in &r.pairs {
            let state = p & !IN_RANGE;
            if state == 0 {
                continue;
            }
            self.pairs.intended += 1;
            self.awareness.intended += (p & IN_RANGE != 0) as u64;
            let cause = match state {
                P_DELIVERED => continue,
                P_NONE if !r.sent => &mut self.causes.never_sent,
                P_NONE => &mut self.causes.late,
                P_BELOW_SNR => &mut self.causes.below_snr,
                P_HALF_DUPLEX => &mut self.causes.half_duplex,
                P_RECEIVER_BUSY => &mut self.causes.receiver_busy,
                _ => &mut self.causes.sinr_collision,
            };
            *cause += 1;
        }
        for &(j, delay) in &r.delivered {
            let in_budget = delay <= self.budget;
            self.delay.add(delay);
            self.pairs.delivered += 1;
            self.pairs.delivered_in_budget += in_budget as u64;
            if r.pairs[j as usize] & IN_RANGE != 0 {
                self.awareness.delivered += 1;
                self.awareness.delivered_in_budget += in_budget as u64;
            }
        }
    }

    /// A frame went on air; `cw` is the window its backoff was drawn from [slots].
    pub fn on_tx_start(&mut self, tx: NodeId, f: &Frame, cw: u32, _t: SimTime) {
        self.frames.transmitted += 1;
        if let Some(c) = self.tx_by_node.get_mut(tx as usize) {
            *c += 1;
        }
        match (f.kind, f.attempt) {
            (FrameKind::Relay, _) => self.frames.relays += 1,
            (FrameKind::Beacon, 0) => self.frames.beacons += 1,
            (FrameKind::Beacon, _) => self.frames.retransmissions += 1,
            (FrameKind::Payload, _) => {
                self.frames.payloads += 1;
                if let Some(e) = self.external_of(tx) {
                    e.payloads_sent += 1;
                }
            }
        }
        if f.kind == FrameKind::Beacon && tx < self.vehicles {
            self.cw_sum += cw as u64;
            self.cw_n += 1;
            if let Some(r) = self.beacons.get_mut(f.origin as usize).and_then(|l| l.get_mut(f.msg_id)) {
                r.sent = true;
            }
        }
    }

    /// The outcomes of frame `f` (from `tx`, started at `start`, ended at `t`) at every
    /// receiver: `outcomes[j]` and `distances_m[j]` for node j; the transmitter itself
    /// and the nodes with `skip[j]` (down) are not receivers. One call per frame, so
    /// that what depends only on the frame (its beacon record, whether it counts for
    /// PRR) is looked up once.
    #[allow(clippy::too_many_arguments)]
    pub fn on_frame_end(
        &mut self,
        f: &Frame,
        tx: NodeId,
        distances_m: &[f64],
        outcomes: &[RxOutcome],
        skip: &[bool],
        start: SimTime,
        t: SimTime,
    ) {
        let v = self.vehicles;
        let emulated = self.emulated;
        let payload = f.kind == FrameKind::Payload;
        let prr_counted = f.kind == FrameKind::Beacon && tx < v && start >= self.warmup;
        let Metrics {
            receptions,
            rx_by_node,
            frames,
            external,
            prr,
            prr_bin_m,
            beacons,
            deadline,
            last_info,
            warmup,
            ipg,
            peak_aoi,
            ..
        } = self;
        // The beacon whose pairs this frame may settle (none for payloads, or once closed).
        let mut rec = if f.origin >= v || payload {
            None
        } else {
            beacons[f.origin as usize].get_mut(f.msg_id).filter(|r| t <= r.gen + *deadline)
        };
        let mut payload_receptions = 0u64;
        for (j, (&outcome, &distance_m)) in outcomes.iter().zip(distances_m).enumerate() {
            if j == tx as usize || skip[j] {
                continue;
            }
            receptions.add(outcome);
            rx_by_node[j].add(outcome);
            let decoded = outcome == RxOutcome::Decoded;
            match outcome {
                RxOutcome::Decoded => frames.decoded += 1,
                RxOutcome::SinrCollision | RxOutcome::ReceiverBusy => frames.collisions += 1,
                _ => {}
            }
            payload_receptions += (payload && decoded) as u64;
            if j >= v as usize {
                continue;
            }
            if prr_counted {
                let b = (distance_m / *prr_bin_m) as usize;
                if prr.len() <= b {
                    prr.resize(b + 1, [0, 0]);
                }
                prr[b][0] += 1;
                prr[b][1] += decoded as u64;
            }
            if f.origin as usize == j || f.origin >= v || payload {
                continue;
            }
            if let Some(r) = rec.as_deref_mut() {
                if let Some(p) = r.pairs.get_mut(j) {
                    let state = *p & !IN_RANGE;
                    if state != 0 && state != P_DELIVERED {
                        let new = match outcome {
                            RxOutcome::Decoded => P_DELIVERED,
                            RxOutcome::BelowSnr => P_BELOW_SNR,
                            RxOutcome::HalfDuplex => P_HALF_DUPLEX,
                            RxOutcome::ReceiverBusy => P_RECEIVER_BUSY,
                            RxOutcome::SinrCollision => P_SINR,
                            RxOutcome::Own | RxOutcome::Locked => state,
                        };
                        *p = (*p & IN_RANGE) | new.max(state);
                        if new == P_DELIVERED {
                            r.delivered.push((j as NodeId, t - r.gen));
                        }
                    }
                }
            }
            if !decoded {
                continue;
            }
            // Fresh information from the origin at receiver j: inter-packet gap and peak AoI.
            let last = last_info.get(j, f.origin);
            if last.0 == NEVER {
                *last = (t, f.gen_time);
            } else if f.gen_time > last.1 {
                if t >= *warmup {
                    ipg.add(t - last.0);
                    peak_aoi.add(t - last.1);
                }
                *last = (t, f.gen_time);
            }
        }
        if payload_receptions > 0 {
            if let Some(e) = tx.checked_sub(emulated).and_then(|i| external.get_mut(i as usize)) {
                e.payload_receptions += payload_receptions;
            }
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
    pub fn on_state(&mut self, j: NodeId, s: NodeState, position_m: (f64, f64)) {
        self.states.push((j, s, position_m));
    }

    fn sorted_states(&self) -> Vec<&(NodeId, NodeState, (f64, f64))> {
        let mut v: Vec<&(NodeId, NodeState, (f64, f64))> = self.states.iter().collect();
        v.sort_by_key(|(j, s, _)| (s.t, *j));
        v
    }

    /// Close open intervals at the end of the run, and attribute the causes of every
    /// pair still open.
    ///
    /// `end` is where the run ended: the scenario's end, or earlier when it was
    /// interrupted. Every time-based metric (CBR, beacon rate, the windows) then covers
    /// [warmup, end), and the beacons whose deadline lies beyond `end` are left out
    /// (censored) rather than counted lost. Call it once.
    pub fn finish(&mut self, end: SimTime) {
        self.end = self.end.min(end);
        let end = self.end;
        for m in &mut self.busy {
            if let Some(s) = m.since.take() {
                add_busy(m, s, end, self.warmup, self.end, self.cbr_window);
                m.since = Some(end);
            }
        }
        for s in 0..self.beacons.len() {
            // Deadline within the run: every reception up to it was seen.
            while self.beacons[s].open.front().is_some_and(|r| r.gen + self.deadline <= end) {
                let log = &mut self.beacons[s];
                let Some(r) = log.open.pop_front() else { break };
                log.base += 1;
                self.close(r);
            }
            // Past the end (not evaluated), or censored: open when an interrupted run
            // stopped. Only whether they went on air is counted.
            let log = &mut self.beacons[s];
            self.never_sent += log.open.iter().filter(|r| !r.sent).count() as u64;
            log.open.clear();
        }
        let stale_after = self.stale_after;
        for e in &mut self.external {
            if let Some(last) = e.last_pose.take() {
                e.gap(end.saturating_since(last), stale_after);
            }
        }
    }

    /// Counts behind the area-wide BLR (every other vehicle an intended receiver).
    pub fn pairs(&self) -> PairCounts {
        PairCounts { lost: self.pairs.intended - self.pairs.delivered, ..self.pairs }
    }

    /// Counts behind the awareness-range BLR.
    pub fn awareness_pairs(&self) -> PairCounts {
        PairCounts { lost: self.awareness.intended - self.awareness.delivered, ..self.awareness }
    }

    /// The awareness range [m] (None: unlimited).
    pub fn awareness_range_m(&self) -> Option<f64> {
        self.awareness_m
    }

    /// Area-wide BLR = lost / intended; `None` if no pair was intended.
    pub fn blr(&self) -> Option<f64> {
        self.pairs().blr()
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

    /// Beacons generated but never put on air (all, not only evaluated), among those
    /// closed (all of them after [`Metrics::finish`]).
    pub fn never_sent(&self) -> u64 {
        self.never_sent
    }

    /// The cause of every lost area-wide pair whose deadline has passed (all of them
    /// after [`Metrics::finish`]); they add up to `pairs().lost`.
    pub fn drop_causes(&self) -> DropCauses {
        self.causes
    }

    /// Per node: frames put on air and reception outcomes, for `nodes.csv`.
    pub fn node_rows<'a>(&'a self, name: impl Fn(NodeId) -> String + 'a) -> impl Iterator<Item = NodeRow> + 'a {
        (0..self.rx_by_node.len() as NodeId).map(move |j| {
            let r = self.rx_by_node[j as usize];
            NodeRow {
                node: name(j),
                kind: if j < self.vehicles { "vehicle" } else { "rsu" },
                transmitted: self.tx_by_node[j as usize],
                decoded: r.decoded,
                below_snr: r.below_snr,
                half_duplex: r.half_duplex,
                receiver_busy: r.receiver_busy,
                sinr_collision: r.sinr_collision,
                cbr: self.cbr_at(j),
            }
        })
    }

    /// Reception outcomes at one node (None for an unknown id).
    pub fn receptions_at(&self, node: NodeId) -> Option<ReceptionCounts> {
        self.rx_by_node.get(node as usize).copied()
    }

    /// Mean contention window of the vehicles' transmissions, retransmissions (with
    /// their doubled window) included [slots]; `None` without any.
    pub fn mean_cw(&self) -> Option<f64> {
        (self.cw_n > 0).then(|| self.cw_sum as f64 / self.cw_n as f64)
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

    /// CBR of one node over [warmup, end) (None for an unknown id or an empty span).
    pub fn cbr_at(&self, node: NodeId) -> Option<f64> {
        let span = self.end.saturating_since(self.warmup).as_nanos();
        let m = self.busy.get(node as usize)?;
        (span > 0).then(|| m.total_ns as f64 / span as f64)
    }

    /// Indices of the CBR windows that lie wholly in [warmup, end).
    fn full_windows(&self) -> std::ops::Range<usize> {
        let w = self.cbr_window.as_nanos().max(1);
        let first = self.warmup.as_nanos().div_ceil(w) as usize;
        let last = (self.end.as_nanos() / w) as usize;
        first..last.max(first)
    }

    /// CBR of every (vehicle, window) over the full windows in [warmup, end): its 95th
    /// percentile and maximum; `None` without a full window.
    pub fn cbr_window_stats(&self) -> Option<(f64, f64)> {
        let w = self.cbr_window.as_nanos().max(1) as f64;
        let range = self.full_windows();
        let mut xs: Vec<u64> = self
            .busy
            .iter()
            .take(self.vehicles as usize)
            .flat_map(|m| range.clone().map(|k| m.windows.get(k).copied().unwrap_or(0)))
            .collect();
        if xs.is_empty() {
            return None;
        }
        xs.sort_unstable();
        let k = ((0.95 * xs.len() as f64).ceil() as usize).clamp(1, xs.len()) - 1;
        Some((xs[k] as f64 / w, xs[xs.len() - 1] as f64 / w))
    }

    /// The CBR of each window from t = 0 (index k covers [k·w, (k+1)·w)), averaged over
    /// vehicles; windows past the end are left out.
    pub fn cbr_by_window(&self) -> Vec<f64> {
        let v = self.vehicles as usize;
        let w = self.cbr_window.as_nanos().max(1) as f64;
        let n = (self.end.as_nanos() / self.cbr_window.as_nanos().max(1)) as usize;
        (0..n)
            .map(|k| {
                self.busy.iter().take(v).map(|m| m.windows.get(k).copied().unwrap_or(0) as f64 / w).sum::<f64>()
                    / v.max(1) as f64
            })
            .collect()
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
            .filter(|(j, s, _)| *j >= self.vehicles && s.t >= self.warmup)
            .map(|(_, s, _)| s.tx_power_dbm)
            .collect();
        (!xs.is_empty()).then(|| xs.iter().sum::<f64>() / xs.len() as f64)
    }

    /// Mean N_est over vehicle state samples at or after warmup [nodes] (None without any).
    pub fn mean_vehicle_n_est(&self) -> Option<f64> {
        let xs: Vec<f64> = self
            .sorted_states()
            .into_iter()
            .filter(|(j, s, _)| *j < self.vehicles && s.t >= self.warmup)
            .map(|(_, s, _)| s.n_est as f64)
            .collect();
        (!xs.is_empty()).then(|| xs.iter().sum::<f64>() / xs.len() as f64)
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
        self.delay
            .cdf_steps(step, self.deadline.as_nanos() / step + 1)
            .into_iter()
            .enumerate()
            .map(|(k, c)| (SimDuration(k as u64 * step).as_secs_f64(), c))
            .collect()
    }

    /// The time series, in (time, node) order, with the CBR of the preceding window.
    pub fn state_rows<'a>(&'a self, name: impl Fn(NodeId) -> String + 'a) -> impl Iterator<Item = StateRow> + 'a {
        let rows = self.sorted_states();
        let w = self.cbr_window.as_nanos().max(1);
        rows.into_iter().map(move |&(j, s, (x_m, y_m))| {
            let k = s.t.as_nanos() / w;
            let cbr = (k >= 1 && s.t.as_nanos() % w == 0 && s.t <= self.end)
                .then(|| self.busy[j as usize].windows.get(k as usize - 1).copied().unwrap_or(0))
                .map(|b| b as f64 / w as f64);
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
                x_m,
                y_m,
            }
        })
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
        if m.windows.len() <= k {
            m.windows.resize(k + 1, 0);
        }
        m.windows[k] += next - t;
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
