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

use crate::config::{CarrierSense, Shadowing};
use crate::metrics::{Metrics, RxOutcome};
use crate::mobility::Kinematics;
use crate::phy::mw_to_dbm;
use crate::propagation::LinkMemory;
use crate::protocol::{Downlink, ExternalInput, FrameKind, NodeId, RxInfo, SensedTx, SpsGrant, TxRequest, Uplink};
use crate::queue::IndexedHeap;
use crate::rng::{frame_key, link_key, LinkRng};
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
    req: TxRequest,
    start: SimTime,
    links: Links,
}

/// With a link pool set ([`set_link_pool`]), frames of scenarios with at least this
/// many nodes have their links evaluated in one piece per worker of the pool; smaller
/// ones in the calling thread. The results do not depend on it: every link draws from
/// its own counter-based stream.
pub const PARALLEL_MIN_NODES: usize = 384;

/// A contiguous piece of one frame's links, receivers `first..first + mw.len()`: what
/// one worker of a [`LinkPool`] evaluates.
#[derive(Debug)]
pub struct LinkPiece<'a> {
    /// The first receiver of the piece.
    pub first: usize,
    /// Received power per receiver [mW] (written).
    pub mw: &'a mut [f64],
    /// Line of sight per receiver (written).
    pub los: &'a mut [bool],
    /// Distance per receiver [m] (read).
    pub distance_m: &'a [f64],
}

/// Workers that evaluate the pieces of a frame's links side by side. The core has no
/// threads of its own: the binary provides a pool (on rayon) when `--link-threads` asks
/// for more than one. Every piece draws from its own links' streams, so the results
/// are the same for any pool.
pub trait LinkPool: Send + Sync {
    /// Workers (a frame is cut into this many pieces).
    fn workers(&self) -> usize;
    /// Call `f` on every piece, each once, in any order, on any worker; return when
    /// all are done.
    fn for_each(&self, pieces: &mut [LinkPiece<'_>], f: &(dyn Fn(&mut LinkPiece<'_>) + Sync));
}

static LINK_POOL: std::sync::RwLock<Option<Arc<dyn LinkPool>>> = std::sync::RwLock::new(None);

/// The pool that engines built from now on evaluate links on (None, the default: the
/// calling thread). Measured on a 2-core VM, handing out the links of every frame costs
/// more than it saves (docs/performance.md), so this is opt-in (`run --link-threads`).
pub fn set_link_pool(pool: Option<Arc<dyn LinkPool>>) {
    if let Ok(mut p) = LINK_POOL.write() {
        *p = pool;
    }
}
/// Fewest links per parallel work item (each thread gets one piece of a frame).
const LINK_CHUNK_MIN: usize = 64;

/// The summed received powers are maintained by adding each frame's powers when it
/// starts and subtracting them when it ends; every this many frame ends they are
/// recomputed exactly from the frames on air, which bounds the rounding drift (see
/// [`ChannelEngine::interference_drift`]).
pub const RESYNC_EVERY_ENDS: u32 = 64;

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

/// The LTE-V2X sidelink front-end: subframes, subchannels, and their noise.
#[derive(Debug, Clone, Copy)]
struct SpsRadio {
    subchannels: u16,
    /// Noise power in one subchannel [mW].
    sub_noise_mw: f64,
    /// SINR thresholds of the data and of the SCI (linear).
    th: f64,
    sci_th: f64,
}

impl SpsRadio {
    fn new(sc: &Scenario) -> Option<SpsRadio> {
        sc.sps.as_ref().map(|c| {
            let bw_hz = c.rbs_per_subchannel as f64 * 180e3;
            let noise_dbm = sc.noise_density_dbm_hz + sc.noise_figure_db + 10.0 * bw_hz.log10();
            SpsRadio {
                subchannels: c.subchannels as u16,
                sub_noise_mw: crate::phy::dbm_to_mw(noise_dbm),
                th: sc.phy.sinr_threshold_lin,
                sci_th: crate::phy::dbm_to_mw(c.sci_sinr_threshold_db),
            }
        })
    }
}

/// Each vehicle's CBR over the DCC windows [k·T_CBR, (k+1)·T_CBR): the same meter as
/// the CBR metric (`cbr_busy`), reported to the vehicle at each window's end.
#[derive(Debug)]
struct DccMeter {
    interval: SimDuration,
    /// End of the current window.
    next: SimTime,
    /// Busy time in the current window before `since` [ns], per vehicle.
    acc_ns: Vec<u64>,
    /// Start of the current busy stretch (clipped to the window), per vehicle.
    since: Vec<SimTime>,
}

impl DccMeter {
    fn new(vehicles: usize, interval: SimDuration) -> DccMeter {
        DccMeter {
            interval,
            next: SimTime::ZERO + interval,
            acc_ns: vec![0; vehicles],
            since: vec![SimTime::ZERO; vehicles],
        }
    }

    /// The meter of node `j` changed to `busy` at `now` (within the current window).
    fn on_busy(&mut self, j: usize, now: SimTime, busy: bool) {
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

    /// Apply one uplink of node `from` at the current instant.
    pub fn handle_uplink(&mut self, from: NodeId, up: Uplink) -> Result<(), UplinkError> {
        let r = self.check_uplink(from, &up);
        if r.is_err() {
            self.stats.rejected_uplinks += 1;
            return r;
        }
        let now = self.now;
        match up {
            Uplink::Kinematics(k) => {
                let r = &mut self.radios[from as usize];
                let o = &mut self.odo[from as usize];
                let (xo, yo) = r.kin.position_at(k.t);
                o.base_m = o.at(k.t) + (k.x_m - xo).hypot(k.y_m - yo);
                o.since = k.t.max(o.since);
                o.speed_mps = k.speed_mps();
                r.prev_kin = r.kin;
                r.kin = k;
                self.positions_at = None;
            }
            Uplink::Tx(req) => {
                let radio = &mut self.radios[from as usize];
                if radio.pending.take().is_some() {
                    self.stats.replaced_requests += 1;
                    self.fires.remove(from);
                }
                if let Some(g) = req.sps {
                    // On air at its subframe, whatever the medium.
                    let at = crate::mac::sps::subframe_start(g.subframe);
                    radio.pending = Some(PendingTx { req, remaining: 0, count_start: Some(at), fire_at: Some(at) });
                    self.fires.set(from, at);
                } else {
                    let remaining = req.backoff_slots;
                    radio.pending = Some(PendingTx { req, remaining, count_start: None, fire_at: None });
                    self.schedule(from, now, true);
                }
            }
            Uplink::Input { input, dropped } => {
                self.metrics.on_input(from, now, &input, dropped);
                if let Some(tap) = &mut self.tap {
                    tap.events.push(StreamEvent::Input { node: from, t: now, input: input.clone() });
                }
                self.inputs.push((from, now, input));
            }
            Uplink::CancelTx { req_id } => {
                let radio = &mut self.radios[from as usize];
                if radio.pending.as_ref().is_some_and(|p| p.req.req_id == req_id) {
                    radio.pending = None;
                    self.fires.remove(from);
                    self.stats.cancelled_requests += 1;
                }
            }
            Uplink::Generated { msg_id, gen_time } => {
                self.ensure_positions(now);
                self.metrics.on_generated(from, msg_id, gen_time, &self.positions);
            }
            Uplink::State(s) => {
                let r = &self.radios[from as usize];
                let k = crate::stream::segment_at(&r.kin, &r.prev_kin, s.t);
                let (x_m, y_m) = k.position_at(s.t);
                self.metrics.on_state(from, s, (x_m, y_m));
                if let Some(tap) = &mut self.tap {
                    tap.events.push(StreamEvent::State {
                        node: from,
                        state: s,
                        x_m,
                        y_m,
                        vx_mps: k.vx_mps,
                        vy_mps: k.vy_mps,
                    });
                }
            }
        }
        Ok(())
    }

    /// Mark a node down at the current instant (its process was lost): a request it
    /// had pending is dropped, it transmits nothing more, its later uplinks are refused,
    /// and from now on it is no intended receiver and decodes nothing. A frame it has on
    /// air ends normally.
    pub fn mark_down(&mut self, node: NodeId) {
        let Some(r) = self.radios.get_mut(node as usize) else { return };
        if r.pending.take().is_some() {
            self.stats.cancelled_requests += 1;
            self.fires.remove(node);
        }
        self.down[node as usize] = true;
        self.metrics.mark_down(node, self.now);
        if let Some(tap) = &mut self.tap {
            tap.events.push(StreamEvent::Down { node, t: self.now });
        }
    }

    fn check_uplink(&self, from: NodeId, up: &Uplink) -> Result<(), UplinkError> {
        let n = self.sc.nodes();
        if from >= n {
            return Err(UplinkError::UnknownNode(from));
        }
        if self.down[from as usize] {
            return Err(UplinkError::Down(from));
        }
        let bad = |field: &'static str, value: String, allowed: &'static str| {
            Err(UplinkError::OutOfRange { node: from, field, value, allowed })
        };
        match up {
            Uplink::Kinematics(k) => {
                let lim = self.sc.grid.radius_m * 1.001 + 1.0;
                if !(k.x_m.is_finite() && k.y_m.is_finite()) || k.x_m.hypot(k.y_m) > lim {
                    return bad("position", format!("({}, {})", k.x_m, k.y_m), "inside the area");
                }
                if !(k.vx_mps.is_finite() && k.vy_mps.is_finite()) || k.vx_mps.hypot(k.vy_mps) > 200.0 {
                    return bad("velocity", format!("({}, {})", k.vx_mps, k.vy_mps), "|v| <= 200 m/s");
                }
            }
            Uplink::Tx(req) => {
                if !(req.tx_power_dbm.is_finite() && (-30.0..=40.0).contains(&req.tx_power_dbm)) {
                    return bad("tx_power_dbm", req.tx_power_dbm.to_string(), "[-30, 40] dBm");
                }
                if req.cw > self.sc.cw.cw_max {
                    return bad("cw", req.cw.to_string(), "[0, cw_max]");
                }
                if req.backoff_slots > req.cw {
                    return bad("backoff_slots", req.backoff_slots.to_string(), "[0, cw]");
                }
                if req.frame.sender != from {
                    return bad("frame.sender", req.frame.sender.to_string(), "the sending node's id");
                }
                if req.frame.origin >= self.sc.vehicles {
                    return bad("frame.origin", req.frame.origin.to_string(), "a vehicle id");
                }
                if req.aifs.as_nanos() > 1_000_000_000 {
                    return bad("aifs", req.aifs.as_nanos().to_string(), "<= 1 s");
                }
                if req.frame.air_bytes == 0 || req.frame.air_bytes > crate::config::MAX_AIR_BYTES {
                    return bad("frame.air_bytes", req.frame.air_bytes.to_string(), "[1, 65535] bytes");
                }
                let payload_frame = req.frame.kind == FrameKind::Payload;
                if payload_frame != req.payload.is_some() {
                    return bad(
                        "payload",
                        format!("{:?}", req.payload.as_ref().map(|p| p.len())),
                        "bytes with a payload frame only",
                    );
                }
                if payload_frame && !self.sc.is_external(from) {
                    return bad("frame.kind", "payload".into(), "payload frames from external vehicles only");
                }
                match (&self.sps, req.sps) {
                    (None, Some(_)) => return bad("sps", "a grant".into(), "none: the MAC is CSMA"),
                    (Some(_), None) => return bad("sps", "none".into(), "a subframe grant: mac.kind = \"cv2x-sps\""),
                    (Some(r), Some(g)) => {
                        if crate::mac::sps::subframe_start(g.subframe) <= self.now {
                            return bad("sps.subframe", g.subframe.to_string(), "a subframe after the current instant");
                        }
                        if g.subchannels == 0 || g.subchannel as u32 + g.subchannels as u32 > r.subchannels as u32 {
                            return bad(
                                "sps.subchannel",
                                format!("{}+{}", g.subchannel, g.subchannels),
                                "adjacent subchannels inside mac.sps.subchannels",
                            );
                        }
                        if crate::config::SpsConfig::rri_ms(1000.0 / g.rri_ms.max(1) as f64).is_none() {
                            return bad("sps.rri_ms", g.rri_ms.to_string(), "20, 50 or k·100 ms (k = 1..10)");
                        }
                    }
                    (None, None) => {}
                }
                if req.payload.as_ref().is_some_and(|p| p.len() > self.sc.external.max_payload_bytes as usize) {
                    return bad(
                        "payload",
                        format!("{} bytes", req.payload.as_ref().map_or(0, |p| p.len())),
                        "at most external.max_payload_bytes",
                    );
                }
            }
            Uplink::Input { .. } => {
                if !self.sc.is_external(from) {
                    return bad("input", self.sc.node_name(from), "inputs from external vehicles only");
                }
            }
            Uplink::Generated { gen_time, .. } => {
                if from >= self.sc.vehicles {
                    return bad("node", from.to_string(), "only vehicles generate beacons");
                }
                if *gen_time != self.now {
                    return bad("gen_time", gen_time.to_string(), "the current instant");
                }
            }
            Uplink::CancelTx { .. } | Uplink::State(_) => {}
        }
        Ok(())
    }

    /// Start (or restart) the countdown of a node's pending request if its medium is idle.
    fn schedule(&mut self, node: NodeId, now: SimTime, fresh: bool) {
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
        let fire = SimTime(start.0 + remaining as u64 * slot);
        p.count_start = Some(start);
        p.fire_at = Some(fire);
        self.fires.set(node, fire);
    }

    /// Freeze a node's countdown because its medium went busy at `now`.
    fn freeze(&mut self, node: NodeId, now: SimTime) {
        let slot = self.sc.slot.as_nanos().max(1);
        let r = &mut self.radios[node as usize];
        let Some(p) = r.pending.as_mut() else { return };
        if p.req.sps.is_some() {
            return; // a grant is not a countdown
        }
        if let (Some(start), Some(_)) = (p.count_start, p.fire_at) {
            if now > start {
                let passed = ((now.0 - start.0) / slot).min(p.remaining as u64) as u32;
                p.remaining -= passed;
            }
            p.count_start = None;
            p.fire_at = None;
            self.fires.remove(node);
        }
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

    /// Re-evaluate carrier sense and the CBR meter at every node after the air changed
    /// (the summed powers `total_mw` and the locks are kept up to date by the caller).
    fn update_sensing(&mut self, now: SimTime) {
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
            let cbr = on_air[j] | (energy >= cbr_mw);
            let busy = on_air[j] | (energy >= busy_mw) | (locks_busy & locks[j].is_some());
            if (cbr != cbr_busy[j]) | (busy != sensed[j]) {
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

    /// Each vehicle's CBR of every DCC window ending at or before `t`, as downlinks of
    /// the window's end (before anything at `t`: a window holds only what precedes it).
    fn dcc_reports(&mut self, t: SimTime) {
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
                if !self.down[j] {
                    let cbr = (busy as f64 / w as f64).min(1.0);
                    self.out.push((j as NodeId, Downlink::Cbr { t: end, cbr }));
                }
            }
            d.next = end + d.interval;
        }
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

    /// Statistics samples due at or before `t` (taken before anything at `t` happens:
    /// they hold everything before `t`, which is everything before their instant).
    fn stream_stats(&mut self, t: SimTime) {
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

    /// Evaluate the links of a frame from node `i` (its `tx_seq`-th transmission) at
    /// `tx_mw` to every node: distance, LOS state and received power.
    fn eval_links(&mut self, i: NodeId, tx_seq: u64, tx_mw: f64, t: SimTime, links: &mut Links) {
        let n = self.radios.len();
        let iu = i as usize;
        let (xi, yi) = (self.xs[iu], self.ys[iu]);
        links.mw.resize(n, 0.0);
        links.distance_m.resize(n, 0.0);
        links.los.resize(n, true);
        links.outcome.clear();
        links.outcome.resize(n, RxOutcome::BelowSnr);
        // Distances: a loop the compiler vectorises.
        for ((d, &x), &y) in links.distance_m.iter_mut().zip(&self.xs).zip(&self.ys) {
            let (dx, dy) = (x - xi, y - yi);
            *d = (dx * dx + dy * dy).sqrt();
        }
        let fk = frame_key(self.link_key, i, tx_seq);
        let prop = &self.sc.propagation;
        let same_street = prop.model() == crate::config::LosModel::SameStreet;
        if !self.link_mem.is_empty() {
            // Correlated channel: each link updates its pair's memory (serial).
            let odo_i = self.odo[iu].at(t);
            for j in 0..n {
                if j == iu {
                    continue;
                }
                let d = links.distance_m[j];
                let same = same_street && self.sc.grid.same_street((xi, yi), (self.xs[j], self.ys[j]));
                let mut rng = LinkRng::new(fk, j as u32);
                let mem = &mut self.link_mem[pair_index(iu, j)];
                let (los, gain) = prop.draw_gain_correlated(mem, odo_i + self.odo[j].at(t), d, same, &mut rng);
                links.los[j] = los;
                links.mw[j] = tx_mw * gain;
            }
        } else {
            let grid = &self.sc.grid;
            let (xs, ys) = (&self.xs, &self.ys);
            let chunk = |j0: usize, mw: &mut [f64], los: &mut [bool], dist: &[f64]| {
                for (k, ((m, l), &d)) in mw.iter_mut().zip(los.iter_mut()).zip(dist).enumerate() {
                    let j = j0 + k;
                    let same = same_street && grid.same_street((xi, yi), (xs[j], ys[j]));
                    let (los, gain) = prop.draw_gain(d, same, &mut LinkRng::new(fk, j as u32));
                    *l = los;
                    *m = tx_mw * gain;
                }
            };
            match self.parallel.as_ref().filter(|(pool, m)| n >= *m && pool.workers() > 1) {
                Some((pool, _)) => {
                    // One piece per worker: the fewer hand-offs per frame, the better.
                    let size = n.div_ceil(pool.workers()).max(LINK_CHUNK_MIN);
                    let mut pieces: Vec<LinkPiece<'_>> = links
                        .mw
                        .chunks_mut(size)
                        .zip(links.los.chunks_mut(size))
                        .zip(links.distance_m.chunks(size))
                        .enumerate()
                        .map(|(c, ((mw, los), distance_m))| LinkPiece { first: c * size, mw, los, distance_m })
                        .collect();
                    pool.for_each(&mut pieces, &|p: &mut LinkPiece<'_>| chunk(p.first, p.mw, p.los, p.distance_m));
                }
                None => chunk(0, &mut links.mw, &mut links.los, &links.distance_m),
            }
        }
        links.mw[iu] = 0.0;
        links.distance_m[iu] = 0.0;
        links.los[iu] = true;
        links.outcome[iu] = RxOutcome::Own;
    }

    /// Put node `i`'s pending request on air at `t`: its links, the summed powers, the
    /// metrics, `TxStarted`, and its end (its airtime; one subframe for an SPS grant).
    fn put_on_air(&mut self, i: NodeId, t: SimTime) {
        let p = self.radios[i as usize].pending.take().expect("a queued start has a request");
        let id = self.next_frame_id;
        self.next_frame_id += 1;
        let r = &mut self.radios[i as usize];
        let tx_seq = r.tx_seq;
        r.tx_seq += 1;
        let tx_mw = crate::phy::dbm_to_mw(p.req.tx_power_dbm);
        let mut links = self.link_pool.pop().unwrap_or_default();
        self.eval_links(i, tx_seq, tx_mw, t, &mut links);
        for ((tot, ops), &m) in self.total_mw.iter_mut().zip(self.ops_mw.iter_mut()).zip(&links.mw) {
            *tot += m;
            *ops += m;
        }
        self.ops_since_resync += 1;
        let airtime = if p.req.sps.is_some() {
            crate::mac::sps::SUBFRAME
        } else if p.req.frame.air_bytes == self.sc.beacon_bytes {
            self.sc.phy.airtime
        } else {
            self.sc.phy.airtime_for(p.req.frame.air_bytes)
        };
        let end = t + airtime.max(crate::time::SimDuration(1));
        self.metrics.on_tx_start(i, &p.req.frame, p.req.cw, t);
        self.out.push((i, Downlink::TxStarted { req_id: p.req.req_id, t }));
        self.air.push(OnAir { id, tx: i, req: p.req, start: t, links });
        self.radios[i as usize].transmitting = Some(id);
        self.on_air[i as usize] = true;
        self.ends.push(Reverse((end, id)));
    }

    fn start_frames(&mut self, batch: &[NodeId], t: SimTime) {
        self.ensure_positions(t);
        if batch.len() >= 2 {
            self.stats.same_slot_starts += batch.len() as u64;
        }
        let n = self.radios.len();
        let first_new = self.air.len();
        for &i in batch {
            self.put_on_air(i, t);
        }
        let min_rx = crate::phy::dbm_to_mw(self.sc.phy.min_rx_dbm);
        let phy = self.sc.phy;
        for &i in batch {
            self.starting[i as usize] = true;
        }
        // The receivers with something to decide: with one new frame, those starting,
        // locked, or able to detect it (the common case, an idle receiver that cannot,
        // keeps the outcome "below SNR" and has no SINR to update), found in a tight loop
        // first and then handled in node order.
        let mut work = std::mem::take(&mut self.changed);
        work.clear();
        if first_new + 1 == self.air.len() {
            let (starting, locks, mw) = (&self.starting[..n], &self.locks[..n], &self.air[first_new].links.mw[..n]);
            for j in 0..n {
                if starting[j] | locks[j].is_some() | (mw[j] >= min_rx) {
                    work.push(j as u32);
                }
            }
        } else {
            work.extend(0..n as u32);
        }
        for &j in &work {
            let j = j as usize;
            if self.starting[j] {
                // Half duplex: whatever it was receiving is lost, and so are the new frames.
                if let Some(lock) = self.locks[j].take() {
                    if let Some(f) = self.air.iter_mut().find(|f| f.id == lock.frame) {
                        f.links.outcome[j] = RxOutcome::HalfDuplex;
                    }
                }
                for f in &mut self.air[first_new..] {
                    if f.tx as usize != j {
                        f.links.outcome[j] =
                            if f.links.mw[j] < min_rx { RxOutcome::BelowSnr } else { RxOutcome::HalfDuplex };
                    }
                }
                continue;
            }
            let lock = &mut self.locks[j];
            // Not starting now: transmitting means an older frame.
            let already_tx = self.on_air[j];
            // Candidates to lock on: the strongest new frame that clears the SNR threshold;
            // a receiver already locked is busy (unless a new frame captures it).
            let mut best: Option<(usize, f64)> = None;
            let mut capture: Option<(usize, f64)> = None;
            let capture_floor = match *lock {
                Some(l) if phy.capture && t.saturating_since(l.start) < phy.capture_window => {
                    Some(l.mw * phy.capture_margin_lin)
                }
                _ => None,
            };
            for (k, f) in self.air[first_new..].iter_mut().enumerate() {
                let mw = f.links.mw[j];
                let o = &mut f.links.outcome[j];
                if mw < min_rx {
                    *o = RxOutcome::BelowSnr;
                } else if already_tx {
                    *o = RxOutcome::HalfDuplex;
                } else if lock.is_some() {
                    *o = RxOutcome::ReceiverBusy;
                    if capture_floor.is_some_and(|c| mw >= c) && capture.is_none_or(|(_, b)| mw > b) {
                        capture = Some((k, mw));
                    }
                } else {
                    *o = RxOutcome::SinrCollision;
                    if best.is_none_or(|(_, b)| mw > b) {
                        best = Some((k, mw));
                    }
                }
            }
            if let Some((k, _)) = capture {
                // The stronger frame takes the receiver; the one it was on is lost.
                if let Some(old) = lock.take() {
                    if let Some(f) = self.air.iter_mut().find(|f| f.id == old.frame) {
                        f.links.outcome[j] = RxOutcome::SinrCollision;
                    }
                }
                best = Some((k, 0.0));
            }
            if let Some((k, _)) = best {
                let f = &mut self.air[first_new + k];
                f.links.outcome[j] = RxOutcome::Locked;
                *lock = Some(Lock { frame: f.id, max_interference_mw: 0.0, start: t, mw: f.links.mw[j] });
            }
            // Minimum SINR of the locked frame: the interference is everything on air at
            // this receiver but the locked frame, from the maintained total (O(1)).
            if let Some(l) = lock.as_mut() {
                let interference = (self.total_mw[j] - l.mw).max(0.0);
                l.max_interference_mw = l.max_interference_mw.max(interference);
            }
        }
        self.changed = work;
        for &i in batch {
            self.starting[i as usize] = false;
        }
        self.update_sensing(t);
    }

    /// Put every LTE-V2X transmission of the subframe starting at `t` on air, and decide
    /// each reception at once: all of them start and end together. The SINR of a
    /// transmission over its subchannels counts the others' power on the subchannels they
    /// share (each spread evenly over its own), plus the noise of its band; a receiver
    /// transmitting in the subframe receives nothing (half duplex).
    fn start_subframe(&mut self, batch: &[NodeId], t: SimTime) {
        let Some(r) = self.sps else { return };
        self.ensure_positions(t);
        if batch.len() >= 2 {
            self.stats.same_slot_starts += batch.len() as u64;
        }
        let first_new = self.air.len();
        for &i in batch {
            self.put_on_air(i, t);
        }
        let n = self.radios.len();
        let grants: Vec<SpsGrant> = self.air[first_new..].iter().map(|f| f.req.sps.expect("an SPS frame")).collect();
        let k = grants.len();
        for a in 0..k {
            for gb in &grants[a + 1..] {
                let ga = grants[a];
                if crate::mac::sps::overlap(ga.subchannel, ga.subchannels, gb.subchannel, gb.subchannels) > 0 {
                    self.stats.resource_overlaps += 1;
                }
            }
        }
        let mut p = vec![0.0; k];
        for f in &mut self.air[first_new..] {
            f.links.sinr.clear();
            f.links.sinr.resize(n, 0.0);
            f.links.sci.clear();
            f.links.sci.resize(n, false);
        }
        for j in 0..n {
            for (m, f) in self.air[first_new..].iter().enumerate() {
                p[m] = f.links.mw[j];
            }
            let transmitting = self.on_air[j];
            for a in 0..k {
                let f = &mut self.air[first_new + a];
                if f.tx as usize == j {
                    continue;
                }
                let ga = grants[a];
                let la = ga.subchannels.max(1) as f64;
                let noise = la * r.sub_noise_mw;
                let (mut i_band, mut i_sci) = (0.0, 0.0);
                for (b, gb) in grants.iter().enumerate() {
                    if b != a {
                        let per = p[b] / gb.subchannels.max(1) as f64;
                        i_band += per
                            * crate::mac::sps::overlap(ga.subchannel, ga.subchannels, gb.subchannel, gb.subchannels)
                                as f64;
                        i_sci += per * crate::mac::sps::overlap(ga.subchannel, 1, gb.subchannel, gb.subchannels) as f64;
                    }
                }
                let sinr = p[a] / (noise + i_band);
                let alone = p[a] / noise < r.th;
                // A transmitting receiver senses nothing in the subframe: marked -1.
                f.links.sinr[j] = if transmitting { -1.0 } else { sinr };
                f.links.sci[j] = !transmitting && (p[a] / la) / (r.sub_noise_mw + i_sci) >= r.sci_th;
                f.links.outcome[j] = if alone {
                    RxOutcome::BelowSnr
                } else if transmitting {
                    RxOutcome::HalfDuplex
                } else if sinr >= r.th {
                    RxOutcome::Decoded
                } else {
                    RxOutcome::SinrCollision
                };
            }
        }
        self.update_sensing(t);
    }

    /// Recompute the summed powers exactly from the frames on air (in air order), and
    /// restart the drift accounting.
    fn resync_totals(&mut self) {
        self.total_mw.iter_mut().for_each(|x| *x = 0.0);
        for f in &self.air {
            for (tot, &m) in self.total_mw.iter_mut().zip(&f.links.mw) {
                *tot += m;
            }
        }
        self.ops_mw.copy_from_slice(&self.total_mw);
        self.ops_since_resync = 0;
        self.ends_since_resync = 0;
    }

    /// The rounding drift of the maintained summed powers: (the largest difference
    /// between a node's maintained total and its exact recomputation from the frames
    /// on air [mW], the bound it must stay within [mW]). The bound is the classical
    /// one for recursive summation, γ_k·Σ|x| with γ_k = k·u/(1 − k·u), u = 2⁻⁵³, k the
    /// additions since the last recomputation plus the frames on air, and Σ|x| the
    /// magnitudes added and subtracted since then plus those of the recomputation.
    /// Recomputations happen every [`RESYNC_EVERY_ENDS`] frame ends and whenever the
    /// air empties, so k stays bounded; the largest relative error the drift can cause
    /// in an SINR is the bound over the noise floor.
    pub fn interference_drift(&self) -> (f64, f64) {
        let k = (self.ops_since_resync + self.air.len() as u64 + 1) as f64;
        let u = f64::EPSILON / 2.0;
        let gamma = k * u / (1.0 - k * u);
        let (mut worst, mut bound) = (0.0f64, 0.0f64);
        for j in 0..self.total_mw.len() {
            let exact: f64 = self.air.iter().map(|f| f.links.mw[j]).sum();
            let scale: f64 = self.ops_mw[j] + exact;
            let err = (self.total_mw[j] - exact).abs();
            if err - gamma * scale > worst - bound {
                worst = err;
                bound = gamma * scale;
            }
        }
        (worst, bound)
    }

    fn end_frame(&mut self, id: u64, t: SimTime) {
        let Some(pos) = self.air.iter().position(|f| f.id == id) else { return };
        let mut f = self.air.remove(pos);
        self.ends_since_resync += 1;
        if self.air.is_empty() {
            // Exact zero when nothing is on air: no rounding residue survives.
            self.total_mw.iter_mut().for_each(|x| *x = 0.0);
            self.ops_mw.iter_mut().for_each(|x| *x = 0.0);
            self.ops_since_resync = 0;
            self.ends_since_resync = 0;
        } else if self.ends_since_resync >= RESYNC_EVERY_ENDS {
            self.resync_totals();
        } else {
            for ((tot, ops), &m) in self.total_mw.iter_mut().zip(self.ops_mw.iter_mut()).zip(&f.links.mw) {
                *tot -= m;
                *ops += m;
            }
            self.ops_since_resync += 1;
        }
        let tx = f.tx as usize;
        self.radios[tx].transmitting = None;
        self.on_air[tx] = false;
        self.out.push((f.tx, Downlink::TxEnded { req_id: f.req.req_id, t }));
        let th = self.sc.phy.sinr_threshold_lin;
        let noise = self.sc.phy.noise_mw;
        // A frame weaker than this could not be decoded even alone: whatever else
        // happened at the receiver, its loss is "below SNR".
        let alone_mw = (th * noise).max(crate::phy::dbm_to_mw(self.sc.phy.min_rx_dbm));
        let grant = f.req.sps;
        let vehicles = self.sc.vehicles as usize;
        let Links { mw, distance_m, los, outcome, sinr, sci } = &mut f.links;
        let sps = grant.zip(self.sps);
        for j in 0..mw.len() {
            if j == tx || self.down[j] {
                continue;
            }
            if sps.is_none() && outcome[j] == RxOutcome::BelowSnr {
                // The common case (not detected): nothing to decide or deliver.
                continue;
            }
            if let Some((g, r)) = sps {
                // Decided when the subframe began. What the radio sensed goes to every
                // vehicle that could measure it (at most 10 dB under its band's noise).
                if j < vehicles && sinr[j] >= 0.0 && mw[j] >= 0.1 * g.subchannels as f64 * r.sub_noise_mw {
                    self.out.push((
                        j as NodeId,
                        Downlink::Sensed(SensedTx {
                            t,
                            sender: f.tx,
                            grant: g,
                            rx_power_dbm: mw_to_dbm(mw[j]),
                            sci_decoded: sci[j],
                        }),
                    ));
                }
                if outcome[j] == RxOutcome::Decoded {
                    self.out.push((
                        j as NodeId,
                        Downlink::Rx(RxInfo {
                            t,
                            frame: f.req.frame,
                            rx_power_dbm: mw_to_dbm(mw[j]),
                            sinr_db: mw_to_dbm(sinr[j]),
                            distance_m: distance_m[j],
                            los: los[j],
                            payload: None,
                        }),
                    ));
                }
                continue;
            }
            let mut o = outcome[j];
            let mut sinr_lin = 0.0;
            if o == RxOutcome::Locked {
                let lock = &mut self.locks[j];
                match *lock {
                    Some(l) if l.frame == id => {
                        *lock = None;
                        sinr_lin = l.mw / (noise + l.max_interference_mw);
                        o = if sinr_lin >= th { RxOutcome::Decoded } else { RxOutcome::SinrCollision };
                    }
                    _ => o = RxOutcome::HalfDuplex,
                }
            }
            if o != RxOutcome::Decoded && mw[j] < alone_mw {
                o = RxOutcome::BelowSnr;
            }
            outcome[j] = o;
            if o == RxOutcome::Decoded {
                self.out.push((
                    j as NodeId,
                    Downlink::Rx(RxInfo {
                        t,
                        frame: f.req.frame,
                        rx_power_dbm: mw_to_dbm(mw[j]),
                        sinr_db: mw_to_dbm(sinr_lin),
                        distance_m: distance_m[j],
                        los: los[j],
                        payload: f.req.payload.clone(),
                    }),
                ));
            }
        }
        self.metrics.on_frame_end(&f.req.frame, f.tx, distance_m, outcome, &self.down, f.start, t);
        self.link_pool.push(f.links);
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

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    proptest! {
        /// A lock keeps the largest interference instead of the smallest SINR: the two
        /// give the same bits, because rounded addition and division are monotone.
        #[test]
        fn min_sinr_from_the_largest_interference_is_exact(
            mw in 1e-15f64..1e-3,
            noise in 1e-14f64..1e-9,
            interference in proptest::collection::vec(0f64..1e-3, 1..20),
        ) {
            let min_sinr = interference.iter().map(|&i| mw / (noise + i)).fold(f64::INFINITY, f64::min);
            let max_i = interference.iter().fold(0.0f64, |a, &i| a.max(i));
            prop_assert_eq!(min_sinr.to_bits(), (mw / (noise + max_i)).to_bits());
        }
    }
}
