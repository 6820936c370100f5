//! The node/channel protocol: what a vehicle or RSU and the channel exchange.
//!
//! The semantics are binding for every transport (docs/protocol.md):
//!
//! * Time belongs to the channel. At each instant `t` the channel first processes its
//!   own events at `t` (frame ends, then every transmission whose backoff expires at
//!   `t`, as one batch), then hands each node its [`Downlink`]s for `t` in order and
//!   lets it run its own timers due at `t` (downlinks first, then timers).
//! * The node then answers with its [`Uplink`]s and a [`Ready`]. The channel applies
//!   the uplinks of instant `t` in ascending node-id order, each node's in
//!   [`Uplink::canonical_rank`] order, and never advances past a time at which some
//!   node might still submit something.
//! * A transmit request made at `t` goes on air no earlier than the first slot
//!   boundary after `t`, so nothing a node says at `t` can change what happened at `t`.
//! * In its [`Ready`] a node declares when it must be stepped: its next active timer;
//!   which receptions make it act at once ([`Reactivity`]); what it does when its
//!   transmission ends ([`TxEndReaction`]). Everything else may be delivered late, in
//!   order, at its next step, and its passive timers (state samples, the power game)
//!   may run late, just before that step, after the deliveries up to their instant.
//!   Machines act on the instants carried by the deliveries, so late delivery gives
//!   the same results. A transport may step a node at any other instant too (the
//!   direct transport does when a node's mailbox fills: [`crate::step::Coordinator::set_flush`]).

use crate::mobility::Kinematics;
use crate::time::{SimDuration, SimTime};

/// Dense node id: vehicles are `0..V`, RSUs `V..V+K`.
pub type NodeId = u32;

/// What kind of node.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum NodeKind {
    /// A vehicle (`/v2x/veh_<i>`).
    Vehicle,
    /// A roadside unit (`/v2x/rsu_<k>`).
    Rsu,
}

/// What a frame on air is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum FrameKind {
    /// A vehicle's own beacon (first transmission or a retransmission).
    Beacon,
    /// An RSU relay of a vehicle's beacon.
    Relay,
    /// An application payload of an external vehicle's stack (`/v2x/<id>/tx`), sent
    /// once, not relayed, not a beacon (it does not count in the BLR).
    Payload,
    /// A DENM of a scripted event (`[[events]]`) in a GeoBroadcast, from its originator
    /// or a forwarder: `msg_id` is the event index times 65 536 plus the originator's
    /// GeoNetworking sequence number, `attempt` the hops it has taken. Not a beacon.
    Denm,
}

impl FrameKind {
    /// Its code in `v2x_msgs/Frame.kind` and in captures: 0 beacon, 1 relay, 2 payload,
    /// 3 DENM.
    pub fn code(self) -> u8 {
        match self {
            FrameKind::Beacon => 0,
            FrameKind::Relay => 1,
            FrameKind::Payload => 2,
            FrameKind::Denm => 3,
        }
    }
}

/// Application payload bytes, shared (not copied) between the machines.
pub type Payload = std::sync::Arc<[u8]>;

/// An input from outside the emulator that takes effect at an instant: what an
/// external vehicle's stack said. Recorded with the instant, so a run can be replayed.
#[derive(Debug, Clone, PartialEq)]
pub enum ExternalInput {
    /// The vehicle's pose, in area coordinates.
    Pose {
        /// x [m].
        x_m: f64,
        /// y [m].
        y_m: f64,
        /// x velocity [m/s].
        vx_mps: f64,
        /// y velocity [m/s].
        vy_mps: f64,
    },
    /// A payload to send.
    Payload {
        /// The bytes.
        data: Payload,
        /// Its size on air [bytes] (airtime follows from it).
        air_bytes: u32,
    },
    /// Samples of the stack the emulator refused since the previous poll instant, for
    /// one reason: recorded, so a replay reports what the live run refused. Changes
    /// nothing but the counts.
    Refused {
        /// Why.
        reason: Refusal,
        /// How many samples [samples], at least 1.
        samples: u32,
    },
}

/// Why a sample of an external vehicle's stack was refused (`summary.json`
/// `external[].refused`, counted per reason).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Refusal {
    /// A pose from a second writer on the pose topic (the first writer owns it).
    PoseWriter,
    /// A pose whose `header.frame_id` is not the vehicle's frame.
    PoseFrame,
    /// A pose stamped before the last pose accepted.
    PoseStamp,
    /// A pose outside the area, faster than `external.max_speed_mps`, or further from
    /// the last pose accepted than the speed and `external.max_jump_m` allow.
    PoseImplausible,
    /// A pose sample that does not decode, or holds a non-finite or huge number.
    PoseMalformed,
    /// A payload from a second writer on `/v2x/<id>/tx`.
    PayloadWriter,
    /// A payload that does not decode, is empty, over `external.max_payload_bytes`, or
    /// has a size on air out of range.
    PayloadRefused,
    /// A payload over `external.max_queued_payloads` between two poll instants.
    PayloadOverflow,
}

impl Refusal {
    /// Every reason, in wire-code order.
    pub const ALL: [Refusal; 8] = [
        Refusal::PoseWriter,
        Refusal::PoseFrame,
        Refusal::PoseStamp,
        Refusal::PoseImplausible,
        Refusal::PoseMalformed,
        Refusal::PayloadWriter,
        Refusal::PayloadRefused,
        Refusal::PayloadOverflow,
    ];

    /// Its name in the record and in `summary.json`.
    pub fn name(self) -> &'static str {
        match self {
            Refusal::PoseWriter => "pose_writer",
            Refusal::PoseFrame => "pose_frame",
            Refusal::PoseStamp => "pose_stamp",
            Refusal::PoseImplausible => "pose_implausible",
            Refusal::PoseMalformed => "pose_malformed",
            Refusal::PayloadWriter => "payload_writer",
            Refusal::PayloadRefused => "payload_refused",
            Refusal::PayloadOverflow => "payload_overflow",
        }
    }

    /// The reason of a name.
    pub fn from_name(name: &str) -> Option<Refusal> {
        Refusal::ALL.into_iter().find(|r| r.name() == name)
    }

    /// Its wire code (its index in [`Refusal::ALL`]).
    pub fn code(self) -> u8 {
        Refusal::ALL.iter().position(|r| *r == self).unwrap_or(0) as u8
    }

    /// The reason of a wire code.
    pub fn from_code(code: u8) -> Option<Refusal> {
        Refusal::ALL.get(code as usize).copied()
    }

    /// Whether it refused a pose (else a payload).
    pub fn is_pose(self) -> bool {
        self.code() < Refusal::PayloadWriter.code()
    }
}

/// A frame as it goes on air: the beacon content and who it is from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// The node transmitting this frame.
    pub sender: NodeId,
    /// Beacon or relay.
    pub kind: FrameKind,
    /// The vehicle whose beacon this is.
    pub origin: NodeId,
    /// The origin's beacon sequence number.
    pub msg_id: u32,
    /// When the origin generated the beacon.
    pub gen_time: SimTime,
    /// 0 for a first transmission, k for the k-th retransmission.
    pub attempt: u8,
    /// Size on air [bytes]: the airtime is air_bytes·8/rate + PHY overhead.
    pub air_bytes: u32,
    /// Origin position at generation, x [m].
    pub x_m: f64,
    /// Origin position at generation, y [m].
    pub y_m: f64,
    /// Origin speed at generation [m/s].
    pub speed_mps: f64,
    /// Origin heading at generation, counter-clockwise from +x [rad].
    pub heading_rad: f64,
}

/// A transmit request: the frame and how to access the medium.
#[derive(Debug, Clone, PartialEq)]
pub struct TxRequest {
    /// Node-chosen id, echoed in `TxStarted`/`TxEnded`.
    pub req_id: u64,
    /// The frame.
    pub frame: Frame,
    /// Transmit power [dBm].
    pub tx_power_dbm: f64,
    /// Arbitration inter-frame space of this node.
    pub aifs: SimDuration,
    /// Backoff drawn by the node, counted down by the channel while idle [slots].
    pub backoff_slots: u32,
    /// The contention window the backoff was drawn from, uniform in [0, cw]: CW_min'
    /// for a first transmission, doubled for each retransmission [slots].
    pub cw: u32,
    /// The bytes of a `Payload` frame (None for beacons and relays).
    pub payload: Option<Payload>,
    /// LTE-V2X SPS: the resource to transmit on (then `aifs`, `backoff_slots` and `cw`
    /// are 0 and unused); None for CSMA access.
    pub sps: Option<SpsGrant>,
}

/// An LTE-V2X sidelink resource: one subframe, adjacent subchannels, and the
/// reservation the transmission's SCI announces.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SpsGrant {
    /// Subframe index: the transmission occupies [subframe, subframe + 1) ms.
    pub subframe: u64,
    /// First subchannel.
    pub subchannel: u16,
    /// Number of adjacent subchannels.
    pub subchannels: u16,
    /// Reservation interval the SCI announces (the same resource again after it) [ms].
    pub rri_ms: u16,
}

/// An LTE-V2X transmission of another node as this node's radio sensed it (sent to
/// vehicles with `mac.kind = "cv2x-sps"`, for every transmission received at or above
/// the sensing floor, decoded or not).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensedTx {
    /// End of the subframe.
    pub t: SimTime,
    /// The transmitter.
    pub sender: NodeId,
    /// Its resource and announced reservation, as its SCI gives them (known to the
    /// receiver only if `sci_decoded`; the energy is measured either way).
    pub grant: SpsGrant,
    /// Received power over the transmission's subchannels [dBm].
    pub rx_power_dbm: f64,
    /// Whether the SCI was decoded (its SINR on the first subchannel ≥ the SCI threshold).
    pub sci_decoded: bool,
}

/// The node's reported state, for `/v2x/<node>/state` and the time series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeState {
    /// When sampled.
    pub t: SimTime,
    /// Density estimate [nodes].
    pub n_est: u32,
    /// Current minimum contention window [slots].
    pub cw: u32,
    /// Beacon rate [Hz] (0 for RSUs).
    pub beacon_rate_hz: f64,
    /// Transmit power [dBm].
    pub tx_power_dbm: f64,
    /// Frames waiting for the channel [frames].
    pub queue_len: u32,
    /// Frames the node dropped so far (superseded, overflow, aged, suppressed) [frames].
    pub dropped: u32,
}

/// Node → channel.
#[derive(Debug, Clone, PartialEq)]
pub enum Uplink {
    /// Position and velocity from `t` on.
    Kinematics(Kinematics),
    /// Queue a frame; replaces a request of this node not yet on air.
    Tx(TxRequest),
    /// Withdraw a request not yet on air (ignored if it already started).
    CancelTx {
        /// The request.
        req_id: u64,
    },
    /// A new beacon was generated (ground truth for the loss rate).
    Generated {
        /// Sequence number.
        msg_id: u32,
        /// Generation instant.
        gen_time: SimTime,
    },
    /// A state sample.
    State(NodeState),
    /// An external input the node applied at the current instant (for the record and
    /// its counts; a replay feeds the input alone, the node decides `dropped` again).
    Input {
        /// What the stack said.
        input: ExternalInput,
        /// A payload the node dropped: its queue (`external.max_queued_payloads`) was full.
        dropped: bool,
    },
}

/// Channel → node.
#[derive(Debug, Clone, PartialEq)]
pub enum Downlink {
    /// The request went on air at `t`.
    TxStarted {
        /// The request.
        req_id: u64,
        /// Instant.
        t: SimTime,
    },
    /// The frame ended at `t`.
    TxEnded {
        /// The request.
        req_id: u64,
        /// Instant.
        t: SimTime,
    },
    /// A frame was decoded; only decoded frames are delivered.
    Rx(RxInfo),
    /// The channel busy ratio this node's radio measured over the CBR window that ends
    /// at `t` (ETSI meter: own transmission, or summed power ≥ the CBR threshold); sent
    /// to vehicles only, and only when their rate policy is a DCC one.
    Cbr {
        /// End of the window.
        t: SimTime,
        /// Busy fraction of the window, in [0, 1].
        cbr: f64,
    },
    /// An LTE-V2X transmission this node's radio sensed (SPS vehicles only).
    Sensed(SensedTx),
}

impl Downlink {
    /// The instant the downlink carries.
    pub fn time(&self) -> SimTime {
        match self {
            Downlink::TxStarted { t, .. } | Downlink::TxEnded { t, .. } | Downlink::Cbr { t, .. } => *t,
            Downlink::Rx(r) => r.t,
            Downlink::Sensed(s) => s.t,
        }
    }
}

/// A decoded frame at a receiver.
#[derive(Debug, Clone, PartialEq)]
pub struct RxInfo {
    /// End of the frame (decode instant).
    pub t: SimTime,
    /// The frame.
    pub frame: Frame,
    /// Received power [dBm].
    pub rx_power_dbm: f64,
    /// Minimum SINR over the frame [dB].
    pub sinr_db: f64,
    /// Distance at the start of the frame [m].
    pub distance_m: f64,
    /// Line of sight.
    pub los: bool,
    /// The bytes of a `Payload` frame.
    pub payload: Option<Payload>,
}

impl Uplink {
    /// Rank in the canonical order in which the channel applies one node's uplinks of
    /// one instant: inputs, kinematics, cancels, transmit requests, generated beacons,
    /// states. Both transports apply them in this order (stable within a rank).
    pub fn canonical_rank(&self) -> u8 {
        match self {
            Uplink::Input { .. } => 0,
            Uplink::Kinematics(_) => 1,
            Uplink::CancelTx { .. } => 2,
            Uplink::Tx(_) => 3,
            Uplink::Generated { .. } => 4,
            Uplink::State(_) => 5,
        }
    }
}

/// Which receptions can make a node submit (or cancel) at once.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reactivity {
    /// None: receptions may be batched until the node's next step (vehicles).
    None,
    /// Only relay frames (an RSU with a relay pending: another RSU's relay may cancel it).
    RelaysOnly,
    /// Only vehicle beacons (an idle relaying RSU: a new beacon makes it relay).
    BeaconsOnly,
    /// Any decoded frame.
    Any,
    /// Only DENMs (a vehicle of a scenario with events: it forwards them at once).
    Denms,
    /// Vehicle beacons and DENMs (an idle relaying RSU of a scenario with events).
    BeaconsAndDenms,
    /// Relay frames and DENMs (an RSU with a relay pending, in a scenario with events).
    RelaysAndDenms,
}

impl Reactivity {
    /// The same, also reacting to DENMs (a node of a scenario with events forwards them
    /// at once).
    pub fn with_denms(self) -> Reactivity {
        match self {
            Reactivity::None | Reactivity::Denms => Reactivity::Denms,
            Reactivity::RelaysOnly | Reactivity::RelaysAndDenms => Reactivity::RelaysAndDenms,
            Reactivity::BeaconsOnly | Reactivity::BeaconsAndDenms => Reactivity::BeaconsAndDenms,
            Reactivity::Any => Reactivity::Any,
        }
    }

    /// Whether a decoded frame of this kind needs the node's answer at once.
    pub fn reacts_to(self, kind: FrameKind) -> bool {
        match self {
            Reactivity::None => false,
            Reactivity::RelaysOnly => kind == FrameKind::Relay,
            Reactivity::BeaconsOnly => kind == FrameKind::Beacon,
            Reactivity::Any => true,
            Reactivity::Denms => kind == FrameKind::Denm,
            Reactivity::BeaconsAndDenms => matches!(kind, FrameKind::Beacon | FrameKind::Denm),
            Reactivity::RelaysAndDenms => matches!(kind, FrameKind::Relay | FrameKind::Denm),
        }
    }
}

/// What the node will do when its transmission (pending or on air) ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TxEndReaction {
    /// It may submit at once: step it at the end.
    Step,
    /// It will only start a timer this long after the end (an implicit-ACK wait);
    /// with `unless_relay_of`, the timer is void if the node decodes an RSU relay of
    /// its own beacon with that message id by then (the implicit ACK).
    Timer {
        /// Timer length after the end.
        after: SimDuration,
        /// Message id whose relay voids the timer.
        unless_relay_of: Option<u32>,
    },
    /// It acts only on receptions it has not been given yet: step it at the end if the
    /// channel holds any for it, else nothing happens.
    StepIfDeliveries,
    /// Nothing.
    Nothing,
}

/// A node's answer that closes its part of a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ready {
    /// Its next active event: a timer that may submit something or move another
    /// active timer (beacon, retransmission, turn, rate game). None: none scheduled.
    pub next_event: Option<SimTime>,
    /// Its next passive event: a timer that only samples or updates internal state
    /// (state reports, the power game, housekeeping). A driver may run passive timers
    /// late, in order, just before the node's next step, after the deliveries up to
    /// their instant: the result is the same.
    pub next_passive: Option<SimTime>,
    /// Which receptions need its answer at once.
    pub reactive: Reactivity,
    /// What it does when its current transmission ends.
    pub on_tx_end: TxEndReaction,
    /// Its reactivity once that transmission has ended, if it is not stepped then.
    pub reactive_after_tx_end: Reactivity,
}

impl Ready {
    /// The earliest of its active and passive events.
    pub fn next_any(&self) -> Option<SimTime> {
        match (self.next_event, self.next_passive) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }
}

/// A node state machine (sans-IO): `handle_*` inputs, `poll_*` outputs.
pub trait NodeMachine {
    /// The node's id.
    fn id(&self) -> NodeId;
    /// Start at time zero; queues the first uplinks.
    fn start(&mut self, now: SimTime);
    /// One downlink of the current instant (call in the channel's order).
    fn handle_downlink(&mut self, d: &Downlink);
    /// Run timers due at or before `now`, then act on everything handled this instant.
    fn handle_step(&mut self, now: SimTime);
    /// The next uplink, if any.
    fn poll_uplink(&mut self) -> Option<Uplink>;
    /// The answer closing this instant.
    fn ready(&self) -> Ready;
}
