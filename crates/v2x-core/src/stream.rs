//! The user-facing stream of a run, independent of the transport.
//!
//! What a user sees on `/v2x/<node>/rx`, `/v2x/<node>/state`, `/v2x/channel/stats` and
//! the external inputs is produced by the channel engine itself, in the engine's call
//! order, so the direct and the ros2 transports produce the same stream (the
//! identical-results invariant carries over). Consumers: the recording (`v2x-record`'s
//! bag) and the live views. The engine only collects events while a tap
//! is enabled ([`crate::channel::ChannelEngine::enable_stream`]); a run without one
//! pays nothing.
//!
//! Order: deliveries come out of each `advance(t)` as the engine makes them, with the
//! per-receiver delivery index the ros2 transport puts on the wire (`RxFrame.index`);
//! state samples come when their node reports them, which on the ros2 transport may
//! be later than their instant (a node runs its passive timers before its next step),
//! so a consumer that needs time order sorts (the recording does).

use crate::mobility::Kinematics;
use crate::protocol::{ExternalInput, Frame, NodeId, NodeState, Payload, RxInfo};
use crate::time::{SimDuration, SimTime};

/// The period of `/v2x/channel/stats` in simulated time.
pub const STATS_PERIOD: SimDuration = SimDuration(100_000_000);
/// The period of `/clock` in simulated time.
pub const CLOCK_PERIOD: SimDuration = SimDuration(10_000_000);

/// Running channel statistics at an instant (`/v2x/channel/stats`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StatsSample {
    /// The instant (a multiple of [`STATS_PERIOD`]).
    pub t: SimTime,
    /// Frames put on air so far [frames].
    pub frames_transmitted: u64,
    /// (frame, receiver) pairs decoded so far.
    pub frames_decoded: u64,
    /// (frame, receiver) pairs lost to overlapping frames so far.
    pub collisions: u64,
    /// Mean channel busy ratio over vehicles so far (a ratio in [0, 1]).
    pub cbr: f64,
    /// Area-wide beacon loss rate so far (NaN before the first evaluated pair).
    pub blr: f64,
    /// Wall time behind simulated time in paced runs [s] (0 unpaced, and always 0 on
    /// the direct transport: the one field that may differ between transports).
    pub lag_s: f64,
}

/// A frame as it went on air (for captures: `--pcap`).
#[derive(Debug, Clone, PartialEq)]
pub struct AirFrame {
    /// Start of the frame on air.
    pub t: SimTime,
    /// End of the frame on air.
    pub end: SimTime,
    /// The transmitter.
    pub sender: NodeId,
    /// The transmitter's frame count before this one (its 802.11 sequence number,
    /// modulo 4096, in a capture).
    pub tx_seq: u64,
    /// The frame.
    pub frame: Frame,
    /// Transmit power [dBm].
    pub tx_power_dbm: f64,
    /// Its bytes: a payload's, or a CAM's GeoNetworking packet (None for the paper's
    /// fixed beacons).
    pub payload: Option<Payload>,
}

/// One event of the user-facing stream.
#[derive(Debug, Clone, PartialEq)]
pub enum StreamEvent {
    /// A frame went on air (every transmission, in the engine's start order).
    OnAir(Box<AirFrame>),
    /// Node `node` decoded a frame; `index` is its per-receiver delivery index.
    Rx {
        /// Receiver.
        node: NodeId,
        /// Per-receiver delivery index (shared with the node's own tx events).
        index: u64,
        /// The delivery.
        info: RxInfo,
    },
    /// A state sample with the node's position and velocity at its instant.
    State {
        /// The node.
        node: NodeId,
        /// The sample.
        state: NodeState,
        /// Position at `state.t` [m].
        x_m: f64,
        /// Position at `state.t` [m].
        y_m: f64,
        /// Velocity [m/s].
        vx_mps: f64,
        /// Velocity [m/s].
        vy_mps: f64,
    },
    /// Running statistics at a multiple of [`STATS_PERIOD`].
    Stats(StatsSample),
    /// An external vehicle's input applied at `t`.
    Input {
        /// The vehicle.
        node: NodeId,
        /// When it took effect.
        t: SimTime,
        /// What its stack gave.
        input: ExternalInput,
    },
    /// The node's process was lost at `t`: it reports nothing more.
    Down {
        /// The node.
        node: NodeId,
        /// When.
        t: SimTime,
    },
}

impl StreamEvent {
    /// The simulated instant the event belongs to (the log time of a recording).
    pub fn time(&self) -> SimTime {
        match self {
            StreamEvent::OnAir(f) => f.t,
            StreamEvent::Rx { info, .. } => info.t,
            StreamEvent::State { state, .. } => state.t,
            StreamEvent::Stats(s) => s.t,
            StreamEvent::Input { t, .. } | StreamEvent::Down { t, .. } => *t,
        }
    }
}

/// The engine's side of the stream: what it collected since the last take, the
/// delivery counters, and when the next statistics sample is due.
#[derive(Debug)]
pub struct Tap {
    /// Events since the last [`crate::channel::ChannelEngine::take_stream`].
    pub events: Vec<StreamEvent>,
    /// Downlinks delivered so far, per node (the next delivery index).
    pub index: Vec<u64>,
    /// The next statistics instant.
    pub next_stats: SimTime,
    /// The transport's current lag behind the wall clock [s].
    pub lag_s: f64,
}

impl Tap {
    /// A tap for `nodes` nodes.
    pub fn new(nodes: usize) -> Tap {
        Tap { events: Vec::new(), index: vec![0; nodes], next_stats: SimTime::ZERO + STATS_PERIOD, lag_s: 0.0 }
    }
}

/// The segment of piecewise-linear motion valid at `t`: the current one, or the one
/// before it when `t` precedes the current one's start (a state sample reported
/// after a turn that followed it).
pub fn segment_at(cur: &Kinematics, prev: &Kinematics, t: SimTime) -> Kinematics {
    if t >= cur.t || prev.t > t {
        *cur
    } else {
        *prev
    }
}

/// Why a consumer of the stream failed (the recording's disk filled up, say): what it
/// was doing and what went wrong, as one message.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct SinkError(pub String);

/// A consumer of the stream (a recording, a live view).
pub trait Sink: Send {
    /// Events in engine order; `now` is the instant the engine has reached: every
    /// delivery before it has been given.
    fn events(&mut self, now: SimTime, events: &[StreamEvent]);
    /// The run ended at `end` (after the last events).
    fn finish(&mut self, end: SimTime) -> Result<String, SinkError>;
}

/// Several sinks fed the same stream.
#[derive(Default)]
pub struct Sinks(pub Vec<Box<dyn Sink>>);

impl Sinks {
    /// Whether there is no sink.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
    /// Give every sink the events.
    pub fn events(&mut self, now: SimTime, events: &[StreamEvent]) {
        for s in &mut self.0 {
            s.events(now, events);
        }
    }
    /// Finish every sink; their reports, one per line, or the first error.
    pub fn finish(&mut self, end: SimTime) -> Result<Vec<String>, SinkError> {
        let mut reports = Vec::new();
        let mut first_err = None;
        for s in &mut self.0 {
            match s.finish(end) {
                Ok(r) => reports.push(r),
                Err(e) => {
                    first_err.get_or_insert(e);
                }
            }
        }
        match first_err {
            Some(e) => Err(e),
            None => Ok(reports),
        }
    }
}
