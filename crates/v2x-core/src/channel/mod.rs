//! The channel engine: the air, per-node carrier sense, the lower-MAC slot countdown
//! of every pending transmission, propagation, SINR decoding, and delivery of decoded
//! frames only. Sans-IO: the driver calls [`ChannelEngine::advance`] with the next
//! instant and feeds uplinks with [`ChannelEngine::handle_uplink`].
//!
//! Carrier sense (model.md § 2): with `receiver-busy` the medium is busy at a node
//! while it transmits, while its receiver is locked on a frame (it detected the
//! preamble: received power at or above the decode sensitivity), or while the summed
//! received power is at or above the energy-detect threshold; with `energy` only the
//! summed power counts. The channel busy ratio is measured apart from the MAC's rule,
//! always at the ETSI figure (summed power ≥ −85 dBm, or transmitting).
//!
//! The engine is split by concern: [`uplink`] checks and applies what the nodes say,
//! [`access`] runs each node's carrier sense and the slot countdown of its pending
//! transmission, [`air`] puts frames on air, evaluates their links and decides each
//! reception at the frame's end (the minimum-SINR decider), [`sps`] does the same for
//! the LTE-V2X sidelink's subframes, and [`meter`] measures each vehicle's CBR for DCC
//! and samples the user-facing statistics.

mod access;
mod air;
mod meter;
mod sps;
mod uplink;

use air::LINK_POOL;
pub use air::{set_link_pool, LinkPiece, LinkPool, PARALLEL_MIN_NODES, RESYNC_EVERY_ENDS};
use meter::DccMeter;
use sps::SpsRadio;

use crate::config::{CarrierSense, Shadowing};
use crate::metrics::{Metrics, RxOutcome};
use crate::mobility::Kinematics;
use crate::phy::mw_to_dbm;
use crate::propagation::LinkMemory;
use crate::protocol::{Downlink, ExternalInput, FrameKind, NodeId, RxInfo, SensedTx, SpsGrant, TxRequest, Uplink};
use crate::queue::IndexedHeap;
use crate::rng::{decode_key, frame_key, link_key, LinkRng};
use crate::scenario::Scenario;
use crate::stream::{StatsSample, StreamEvent, Tap};
use crate::time::{SimDuration, SimTime};
use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::sync::Arc;

/// Why an uplink was refused. The run goes on; the message is counted and dropped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UplinkError {
    /// The sender id is not a node of this scenario.
    #[error("unknown node id {0}")]
    UnknownNode(NodeId),
    /// The sender was marked down (lost) earlier in the run.
    #[error("node {0} is down")]
    Down(NodeId),
    /// A trace vehicle spoke while it is not in the trace.
    #[error("node {node} is absent now: it is in the trace from {first} to {last}")]
    Absent {
        /// Sender.
        node: NodeId,
        /// Its first trace instant.
        first: SimTime,
        /// Its last trace instant.
        last: SimTime,
    },
    /// A field is outside its allowed range.
    #[error("node {node}: field `{field}` = {value} is out of range ({allowed})")]
    OutOfRange {
        /// Sender.
        node: NodeId,
        /// Field name.
        field: &'static str,
        /// Value.
        value: String,
        /// What is allowed.
        allowed: &'static str,
    },
}

/// A transmission waiting for the medium at its node.
#[derive(Debug, Clone)]
struct PendingTx {
    req: TxRequest,
    /// Backoff slots still to count down.
    remaining: u32,
    /// Start of the countdown (first slot boundary), while counting.
    count_start: Option<SimTime>,
    /// Scheduled fire instant, while counting (also held in the engine's fire queue).
    fire_at: Option<SimTime>,
}

#[derive(Debug, Clone)]
struct Radio {
    kin: Kinematics,
    /// The motion segment before `kin` (for state samples reported after a turn).
    prev_kin: Kinematics,
    /// Transmissions so far (keys this node's link draws).
    tx_seq: u64,
    /// Index into `air` of the frame this node is transmitting.
    transmitting: Option<u64>,
    busy: bool,
    idle_since: SimTime,
    pending: Option<PendingTx>,
}

/// A receiver locked on a frame.
#[derive(Debug, Clone, Copy)]
struct Lock {
    /// Frame id.
    frame: u64,
    /// Largest interference over the frame so far [mW]: the minimum SINR is
    /// `mw / (noise + max_interference_mw)`, the same number as the minimum of the
    /// per-start SINRs (rounded addition and division are monotone), one division
    /// per reception instead of one per frame start.
    max_interference_mw: f64,
    /// When the frame started.
    start: SimTime,
    /// Its received power [mW].
    mw: f64,
}

/// Distance travelled by a node, for the correlated channel: exact for piecewise
/// linear motion, plus any jump between a report and the extrapolation of the last.
#[derive(Debug, Clone, Copy, Default)]
struct Odometer {
    base_m: f64,
    since: SimTime,
    speed_mps: f64,
}

impl Odometer {
    fn at(&self, t: SimTime) -> f64 {
        self.base_m + self.speed_mps * t.saturating_since(self.since).as_secs_f64()
    }
}

/// Index of the unordered pair {a, b} (a ≠ b) in a triangular array.
#[inline]
fn pair_index(a: usize, b: usize) -> usize {
    let (lo, hi) = if a < b { (a, b) } else { (b, a) };
    hi * (hi - 1) / 2 + lo
}

/// The links of one frame to every node, as a structure of arrays (index: receiver).
#[derive(Debug, Clone, Default)]
struct Links {
    /// Received power [mW].
    mw: Vec<f64>,
    /// Distance [m].
    distance_m: Vec<f64>,
    /// Line of sight.
    los: Vec<bool>,
    /// The reception's state, then its outcome.
    outcome: Vec<RxOutcome>,
    /// LTE-V2X only: the SINR over the transmission's subchannels (linear; -1 at a
    /// receiver transmitting in the same subframe), and whether its SCI was decoded, per
    /// receiver (empty for CSMA frames).
    sinr: Vec<f64>,
    sci: Vec<bool>,
}

#[derive(Debug, Clone)]
struct OnAir {
    id: u64,
    tx: NodeId,
    /// The transmitter's transmission number (the key of its links' and decode draws).
    tx_seq: u64,
    req: TxRequest,
    start: SimTime,
    links: Links,
}

/// Counters of the engine itself.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct EngineStats {
    /// Uplinks refused (unknown node, out-of-range field).
    pub rejected_uplinks: u64,
    /// Requests replaced before going on air.
    pub replaced_requests: u64,
    /// Requests cancelled before going on air.
    pub cancelled_requests: u64,
    /// Frames that went on air in the same instant (slot) as another frame: nodes that
    /// cannot sense each other's start, the collisions carrier sense cannot prevent.
    pub same_slot_starts: u64,
    /// LTE-V2X: pairs of transmissions in the same subframe on overlapping subchannels
    /// (what sensing-based selection exists to avoid).
    pub resource_overlaps: u64,
}

/// The air and everything on it.
pub struct ChannelEngine {
    sc: Arc<Scenario>,
    radios: Vec<Radio>,
    air: Vec<OnAir>,
    /// Countdown expiries of pending transmissions, one per node (none stale).
    fires: IndexedHeap,
    /// Frame ends: (instant, frame id).
    ends: BinaryHeap<Reverse<(SimTime, u64)>>,
    next_frame_id: u64,
    link_key: u64,
    decode_key: u64,
    now: SimTime,
    positions: Vec<(f64, f64)>,
    /// The same positions as two arrays, for the link loop [m].
    xs: Vec<f64>,
    ys: Vec<f64>,
    positions_at: Option<SimTime>,
    out: Vec<(NodeId, Downlink)>,
    link_pool: Vec<Links>,
    /// Summed received power of the frames on air, per node [mW] (hot, kept apart).
    total_mw: Vec<f64>,
    /// Sum of the magnitudes added to and subtracted from `total_mw` since the last
    /// exact recomputation, per node [mW]: the scale of its rounding error.
    ops_mw: Vec<f64>,
    /// Additions and subtractions since the last exact recomputation.
    ops_since_resync: u64,
    ends_since_resync: u32,
    /// The MAC's carrier sense, per node (the rule of `phy.carrier_sense`).
    sensed: Vec<bool>,
    /// The CBR meter's state, per node: transmitting or summed power ≥ the CBR threshold.
    cbr_busy: Vec<bool>,
    /// Link memory of the correlated channel, one per node pair (empty with `iid`).
    link_mem: Vec<LinkMemory>,
    /// Odometers of the correlated channel, per node.
    odo: Vec<Odometer>,
    /// Whether the node is transmitting (hot copy of `Radio::transmitting`).
    on_air: Vec<bool>,
    /// The frame each receiver is locked on.
    locks: Vec<Option<Lock>>,
    /// Scratch: the nodes starting a frame in this instant.
    starting: Vec<bool>,
    /// Scratch: the nodes whose carrier sense or CBR state changed.
    changed: Vec<u32>,
    /// Nodes marked down: their radio is silent and they receive nothing.
    down: Vec<bool>,
    /// Scratch: the receivers a frame's metrics skip (down, or absent from the trace).
    skip: Vec<bool>,
    /// Evaluate links on this pool from this many nodes on (None: in the calling thread).
    parallel: Option<(Arc<dyn LinkPool>, usize)>,
    /// Ground-truth metrics.
    pub metrics: Metrics,
    /// Engine counters.
    pub stats: EngineStats,
    /// Every external input applied, with its node and instant, in the order applied.
    pub inputs: Vec<(NodeId, SimTime, ExternalInput)>,
    /// The user-facing stream, when enabled.
    tap: Option<Tap>,
    /// Each vehicle's own CBR meter, for DCC rate policies (None for other policies).
    dcc: Option<DccMeter>,
    /// The LTE-V2X sidelink radio (None: CSMA).
    sps: Option<SpsRadio>,
}

impl ChannelEngine {
    /// A channel for the scenario, every node at the origin until it reports.
    pub fn new(sc: Arc<Scenario>) -> ChannelEngine {
        let n = sc.nodes() as usize;
        let radios = (0..sc.nodes())
            .map(|_| Radio {
                kin: Kinematics::fixed(0.0, 0.0),
                prev_kin: Kinematics::fixed(0.0, 0.0),
                tx_seq: 0,
                transmitting: None,
                busy: false,
                idle_since: SimTime::ZERO,
                pending: None,
            })
            .collect();
        ChannelEngine {
            link_key: link_key(sc.seed),
            decode_key: decode_key(sc.seed),
            metrics: Metrics::new(&sc),
            radios,
            air: Vec::new(),
            fires: IndexedHeap::new(n),
            ends: BinaryHeap::new(),
            next_frame_id: 0,
            now: SimTime::ZERO,
            positions: vec![(0.0, 0.0); n],
            xs: vec![0.0; n],
            ys: vec![0.0; n],
            positions_at: None,
            out: Vec::new(),
            link_pool: Vec::new(),
            total_mw: vec![0.0; n],
            ops_mw: vec![0.0; n],
            ops_since_resync: 0,
            ends_since_resync: 0,
            sensed: vec![false; n],
            cbr_busy: vec![false; n],
            link_mem: match sc.propagation.shadowing() {
                Shadowing::Correlated => vec![LinkMemory::FRESH; n * n.saturating_sub(1) / 2],
                Shadowing::Iid => Vec::new(),
            },
            odo: vec![Odometer::default(); n],
            on_air: vec![false; n],
            locks: vec![None; n],
            starting: vec![false; n],
            changed: Vec::new(),
            down: vec![false; n],
            skip: Vec::new(),
            parallel: LINK_POOL.read().ok().and_then(|p| p.clone()).map(|p| (p, PARALLEL_MIN_NODES)),
            stats: EngineStats::default(),
            inputs: Vec::new(),
            tap: None,
            sps: SpsRadio::new(&sc),
            dcc: sc.rate_policy.needs_cbr().then(|| DccMeter::new(sc.vehicles as usize, sc.dcc_cbr_interval)),
            sc,
        }
    }

    /// Evaluate links on `pool` for scenarios of at least `min_nodes` nodes (None:
    /// always in the calling thread). Results are the same either way.
    pub fn set_parallel_links(&mut self, pool: Option<(Arc<dyn LinkPool>, usize)>) {
        self.parallel = pool;
    }

    /// The scenario.
    pub fn scenario(&self) -> &Arc<Scenario> {
        &self.sc
    }

    /// The current instant.
    pub fn now(&self) -> SimTime {
        self.now
    }

    /// Number of frames on air now.
    pub fn frames_on_air(&self) -> usize {
        self.air.len()
    }

    /// Whether the medium is busy at a node (carrier sense, own transmission included),
    /// so that it cannot go on air before the next channel event. Never with LTE-V2X,
    /// which senses nothing before a transmission: a grant may fall anywhere after it.
    pub fn is_busy(&self, node: NodeId) -> bool {
        self.sps.is_none() && self.radios.get(node as usize).is_some_and(|r| r.busy)
    }

    /// The instant of the next channel event, if any.
    pub fn next_event_time(&mut self) -> Option<SimTime> {
        let end = self.ends.peek().map(|Reverse((t, _))| *t);
        let fire = self.fires.peek().map(|(t, _)| t);
        // With DCC, the end of each CBR window is a channel event (its reports).
        let window = self.dcc.as_ref().map(|d| d.next).filter(|&t| t <= self.sc.end);
        [end, fire, window].into_iter().flatten().min()
    }

    /// Events held in the engine's queues (frame ends and countdowns): every one live.
    pub fn queued_events(&self) -> usize {
        self.ends.len() + self.fires.len()
    }

    fn ensure_positions(&mut self, t: SimTime) {
        if self.positions_at != Some(t) {
            for (j, r) in self.radios.iter().enumerate() {
                let p = r.kin.position_at(t);
                self.positions[j] = p;
                self.xs[j] = p.0;
                self.ys[j] = p.1;
            }
            self.positions_at = Some(t);
        }
    }

    /// Process every channel event at `t` (frame ends, then the batch of starts) and
    /// return the downlinks of this instant in order. `t` must not precede `now`.
    pub fn advance(&mut self, t: SimTime) -> Vec<(NodeId, Downlink)> {
        debug_assert!(t >= self.now);
        self.now = t;
        if self.tap.is_some() {
            self.stream_stats(t);
        }
        if self.dcc.is_some() {
            self.dcc_reports(t);
        }
        // Every frame end at `t` precedes every start, in frame-id order.
        let mut ended = false;
        while let Some(&Reverse((et, id))) = self.ends.peek() {
            if et != t {
                break;
            }
            self.ends.pop();
            self.end_frame(id, t);
            ended = true;
        }
        if ended {
            // May resume countdowns; with zero AIFS and backoff one can expire at `t`.
            self.update_sensing(t);
        }
        let mut batch: Vec<NodeId> = Vec::new();
        while let Some((ft, n)) = self.fires.peek() {
            if ft != t {
                break;
            }
            self.fires.pop();
            batch.push(n);
        }
        if !batch.is_empty() {
            // Popped in (instant, node) order: already sorted and distinct.
            if self.sps.is_some() {
                self.start_subframe(&batch, t);
            } else {
                self.start_frames(&batch, t);
            }
        }
        if let Some(tap) = &mut self.tap {
            for (id, d) in &self.out {
                let index = tap.index[*id as usize];
                tap.index[*id as usize] += 1;
                if let Downlink::Rx(info) = d {
                    tap.events.push(StreamEvent::Rx { node: *id, index, info: info.clone() });
                }
            }
        }
        std::mem::take(&mut self.out)
    }

    /// Collect the user-facing stream ([`crate::stream`]) from now on: deliveries,
    /// state samples, statistics and external inputs, for [`ChannelEngine::take_stream`].
    pub fn enable_stream(&mut self) {
        if self.tap.is_none() {
            self.tap = Some(Tap::new(self.radios.len()));
        }
    }

    /// The stream's events since the last call (empty without [`ChannelEngine::enable_stream`]).
    pub fn take_stream(&mut self) -> Vec<StreamEvent> {
        self.tap.as_mut().map(|t| std::mem::take(&mut t.events)).unwrap_or_default()
    }

    /// Put the transport's lag behind the wall clock [s] into the next statistics.
    pub fn set_lag_s(&mut self, lag_s: f64) {
        if let Some(tap) = &mut self.tap {
            tap.lag_s = lag_s;
        }
    }

    /// Close the run at `end`: frames still on air are not counted as receptions.
    pub fn finish(&mut self, end: SimTime) {
        if self.tap.is_some() {
            self.stream_stats(end);
        }
        self.now = self.now.max(end);
        self.metrics.finish(end);
    }
}
