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
//!
//! [`Metrics`] takes the channel's events here; what it reports (the summary's figures,
//! the CSVs' rows) is in [`report`], the record types in [`counts`], and the delay
//! histograms in [`histogram`].

mod counts;
pub mod denm;
mod histogram;
mod report;

pub use counts::{DelayStats, DropCauses, ExternalCounts, FrameCounts, PairCounts, ReceptionCounts, RefusedCounts};
pub use histogram::Histogram;
pub use report::{AoiRow, NodeRow, PrrRow, StateRow};

use crate::protocol::{ExternalInput, Frame, FrameKind, NodeId, NodeState, Refusal};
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
            LastInfo::Sparse(vec![std::collections::HashMap::default(); v])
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
    /// Inter-packet gaps whose later reception was within the awareness range.
    aw_ipg: Histogram,
    aoi_bin_m: f64,
    /// Peak age of information by the distance of the update, bins of `aoi_bin_m`
    /// (the last bin takes every farther update).
    aoi_by_distance: Vec<Histogram>,
    state_interval: SimDuration,
    states: Vec<(NodeId, NodeState, (f64, f64))>,
    generated_in_window: u64,
    anomalies: u64,
    down: Vec<bool>,
    /// The trace whose vehicles come and go (None: every node is always present).
    trace: Option<std::sync::Arc<crate::trace::Trace>>,
    emulated: u32,
    stale_after: SimDuration,
    external: Vec<ExternalCounts>,
    /// The reach of each scripted event's DENMs.
    pub denm: Vec<denm::EventReach>,
}

/// Bins of the peak age of information by distance: the last takes every farther
/// update (40 KB each, at most 4 MB).
pub const AOI_BINS: usize = 100;

/// One distance bin's peak-AoI histogram: 1 ms steps to 5 s (beyond: overflow).
fn aoi_histogram() -> Histogram {
    Histogram::new(SimDuration::from_millis(1), SimDuration::from_secs_f64(5.0))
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
            aw_ipg: Histogram::new(SimDuration::from_micros(100), SimDuration::from_secs_f64(60.0)),
            aoi_bin_m: sc.aoi_bin_m,
            aoi_by_distance: Vec::new(),
            state_interval: sc.state_interval,
            // Exactly the samples a complete run delivers (one per node per interval), so
            // the vector never doubles past what the time series needs.
            states: Vec::with_capacity(
                n.saturating_mul((sc.end.as_nanos() / sc.state_interval.as_nanos().max(1)) as usize + 1).min(1 << 28),
            ),
            generated_in_window: 0,
            anomalies: 0,
            down: vec![false; v],
            trace: sc.trace.clone(),
            emulated: sc.emulated,
            stale_after: sc.external.stale_after,
            external: vec![ExternalCounts::default(); (sc.vehicles - sc.emulated) as usize],
            denm: vec![denm::EventReach::default(); sc.events.len()],
        }
    }

    /// When node `j` exists: [first, last] for a trace vehicle, always otherwise.
    /// (As known now: after [`Metrics::finish`], final up to the end.)
    pub(crate) fn presence_of(&self, j: NodeId) -> (SimTime, SimTime) {
        self.presence_at(j, SimTime::ZERO)
    }

    /// When node `j` exists, final up to `through` at least (a live trace reads on).
    fn presence_at(&self, j: NodeId, through: SimTime) -> (SimTime, SimTime) {
        self.trace.as_ref().and_then(|t| t.span(j, through)).unwrap_or((SimTime::ZERO, SimTime::MAX))
    }

    /// Trace vehicles (ids `0..traced()`; 0 without a trace) [vehicles].
    pub(crate) fn traced(&self) -> usize {
        self.trace.as_ref().map_or(0, |t| t.slots())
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
                e.payloads_dropped += u64::from(dropped);
            }
            ExternalInput::Refused { reason, samples } => *e.refused.get_mut(*reason) += u64::from(*samples),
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
        if u64::from(msg_id) != u64::from(log.base) + log.open.len() as u64 {
            self.anomalies += 1;
            return;
        }
        // A trace vehicle's beacon is evaluated if it stays over the whole deadline.
        let through = g + self.deadline;
        let trace = self.trace.clone();
        let stays = move |j: usize| {
            trace.as_ref().is_none_or(|t| t.span(j as NodeId, through).is_none_or(|(a, b)| a <= g && through <= b))
        };
        let evaluated = g >= self.warmup && g + self.deadline <= self.end && stays(s as usize);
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
            // Trace vehicles absent at any instant of [g, g + deadline] are no intended
            // receivers.
            for j in (0..self.traced()).filter(|&j| !stays(j)) {
                pairs[j] = 0;
            }
            if let Some(range) = self.awareness_m {
                let (xs, ys) = positions[s as usize];
                let range2 = range * range;
                for (j, &(x, y)) in positions.iter().take(v).enumerate() {
                    let (dx, dy) = (x - xs, y - ys);
                    if pairs[j] != 0 && dx * dx + dy * dy <= range2 {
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
        self.never_sent += u64::from(!r.sent);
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
            self.awareness.intended += u64::from(p & IN_RANGE != 0);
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
            self.pairs.delivered_in_budget += u64::from(in_budget);
            if r.pairs[j as usize] & IN_RANGE != 0 {
                self.awareness.delivered += 1;
                self.awareness.delivered_in_budget += u64::from(in_budget);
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
            (FrameKind::Denm, hops) => {
                self.frames.denms += 1;
                if let Some(r) = self.denm.get_mut((f.msg_id >> 16) as usize) {
                    r.sent += 1;
                    r.forwarded += u64::from(hops > 0);
                }
            }
        }
        if f.kind == FrameKind::Beacon && tx < self.vehicles {
            self.cw_sum += u64::from(cw);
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
        // Payloads and DENMs are not beacons: they settle no pair and refresh no link.
        let payload = matches!(f.kind, FrameKind::Payload | FrameKind::Denm);
        let app_payload = f.kind == FrameKind::Payload;
        let reach = (f.kind == FrameKind::Denm).then_some((f.msg_id >> 16) as usize);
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
            aw_ipg,
            aoi_bin_m,
            aoi_by_distance,
            awareness_m,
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
            payload_receptions += u64::from(app_payload && decoded);
            if let Some(r) = reach.and_then(|e| self.denm.get_mut(e)).filter(|_| decoded) {
                if let Some(first @ None) = r.first_rx.get_mut(&(j as NodeId)) {
                    *first = Some(t);
                }
            }
            if j >= v as usize {
                continue;
            }
            if prr_counted {
                let b = (distance_m / *prr_bin_m) as usize;
                if prr.len() <= b {
                    prr.resize(b + 1, [0, 0]);
                }
                prr[b][0] += 1;
                prr[b][1] += u64::from(decoded);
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
                    if awareness_m.is_none_or(|r| distance_m <= r) {
                        aw_ipg.add(t - last.0);
                    }
                    let b = ((distance_m / *aoi_bin_m) as usize).min(AOI_BINS - 1);
                    if aoi_by_distance.len() <= b {
                        aoi_by_distance.resize_with(b + 1, aoi_histogram);
                    }
                    aoi_by_distance[b].add(t - last.1);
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
        // A trace vehicle's radio counts only while it is present.
        let (a, b) = self.presence_at(j, t);
        let m = &mut self.busy[j as usize];
        if busy {
            m.since = Some(t);
        } else if let Some(s) = m.since.take() {
            add_busy(m, s.max(a), t.min(b).max(s.max(a)), self.warmup, self.end, self.cbr_window);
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
        let presence: Vec<(SimTime, SimTime)> =
            (0..self.busy.len() as NodeId).map(|j| self.presence_at(j, end)).collect();
        for (m, &(a, b)) in self.busy.iter_mut().zip(&presence) {
            if let Some(s) = m.since.take() {
                add_busy(m, s.max(a), end.min(b).max(s.max(a)), self.warmup, self.end, self.cbr_window);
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
