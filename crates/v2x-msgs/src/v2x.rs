//! The `v2x_msgs` types, field for field the `.msg` files of `msg/msg/` (a test checks
//! them): the user-facing topics and the node/channel protocol.

use crate::ros_msg;
use crate::standard::{Point, Time, Vector3};

ros_msg! {
    /// An application payload a stack sends through its vehicle (`/v2x/<id>/tx`).
    Payload = "v2x_msgs" / "Payload" {
        /// The bytes.
        data: Vec<u8>,
        /// Size on air if it differs from the data (headers, padding) [bytes]; 0: the data's.
        size_on_air_bytes: u32,
    }
}

ros_msg! {
    /// An external input the node applied at the step it answers (for the record).
    ExternalInput = "v2x_msgs" / "ExternalInput" {
        /// 0 pose, 1 payload, 2 samples refused.
        kind: u8,
        /// Pose: position in area coordinates [m].
        position: Point,
        /// Pose: velocity in area coordinates [m/s].
        velocity: Vector3,
        /// Payload: the bytes.
        payload: Vec<u8>,
        /// Payload: size on air [bytes].
        air_bytes: u32,
        /// Payload: dropped by the node (its queue was full).
        dropped: bool,
        /// Refused: why (`v2x_core::protocol::Refusal`, its wire code).
        reason: u8,
        /// Refused: how many samples [samples].
        samples: u32,
    }
}

ros_msg! {
    /// A frame on air.
    Frame = "v2x_msgs" / "Frame" {
        /// Transmitter node id.
        sender: u32,
        /// 0 beacon, 1 relay.
        kind: u8,
        /// Vehicle whose beacon this is.
        origin: u32,
        /// Beacon sequence number.
        msg_id: u32,
        /// Generation instant.
        gen_time: Time,
        /// Retransmission count.
        attempt: u8,
        /// Size on air [bytes].
        air_bytes: u32,
        /// Origin position at generation [m].
        position: Point,
        /// Origin speed at generation [m/s].
        speed_mps: f64,
        /// Origin heading at generation [rad].
        heading_rad: f64,
    }
}

ros_msg! {
    /// A decoded frame at one receiver.
    RxFrame = "v2x_msgs" / "RxFrame" {
        /// Per-receiver delivery index (shared with `TxEvent.index`), from 0.
        index: u64,
        /// Decode instant (end of the frame).
        stamp: Time,
        /// Receiver node id.
        receiver: u32,
        /// The frame.
        frame: Frame,
        /// Received power [dBm].
        rx_power_dbm: f64,
        /// Minimum SINR over the frame [dB].
        sinr_db: f64,
        /// Distance at the start of the frame [m].
        distance_m: f64,
        /// Line of sight.
        los: bool,
        /// The bytes of a payload frame; of a beacon or relay, its CAM's GeoNetworking packet
        /// with `beacons.format = "cam"` (empty with fixed beacons).
        payload: Vec<u8>,
    }
}

ros_msg! {
    /// The frames a node decoded since the previous message (`/v2x/<node>/rx`).
    RxFrames = "v2x_msgs" / "RxFrames" {
        /// Instant of the latest frame.
        stamp: Time,
        /// Receiver node id.
        receiver: u32,
        /// Frames in decode order.
        frames: Vec<RxFrame>,
    }
}

ros_msg! {
    /// A transmission of the node went on air or ended.
    TxEvent = "v2x_msgs" / "TxEvent" {
        /// Per-receiver delivery index (shared with `RxFrame.index`).
        index: u64,
        /// Instant.
        stamp: Time,
        /// The node's request id.
        req_id: u64,
        /// 0 started, 1 ended.
        event: u8,
    }
}

ros_msg! {
    /// Channel → node: one step of the time protocol (`/v2x/<node>/downlink`).
    Downlink = "v2x_msgs" / "Downlink" {
        /// The run this step belongs to (steps of other runs are ignored).
        run_id: String,
        /// Addressee node id.
        node: u32,
        /// Step sequence number of this node, from 1.
        seq: u64,
        /// 0 start, 1 step, 2 end of run.
        kind: u8,
        /// The instant of this step.
        stamp: Time,
        /// Transmission events since the last step.
        tx_events: Vec<TxEvent>,
        /// Decoded frames since the last step.
        rx: Vec<RxFrame>,
        /// CBR measurements since the last step (DCC rate policies only).
        cbr: Vec<CbrSample>,
        /// LTE-V2X transmissions sensed since the last step (SPS only).
        sensed: Vec<SensedTx>,
        /// Its tag: HMAC-SHA256 over the type, the writer's GID and this message with
        /// an empty tag, keyed per run from the run secret (`v2x_ros2::auth`) [16 bytes].
        auth: Vec<u8>,
    }
}

ros_msg! {
    /// A vehicle's CBR over one DCC window, delivered at the window's end.
    CbrSample = "v2x_msgs" / "CbrSample" {
        /// Per-receiver delivery index (shared with `TxEvent.index`, `RxFrame.index`).
        index: u64,
        /// End of the window.
        stamp: Time,
        /// Busy fraction of the window, in [0, 1].
        cbr: f64,
    }
}

ros_msg! {
    /// Position and velocity from an instant on.
    Kinematics = "v2x_msgs" / "Kinematics" {
        /// From when.
        stamp: Time,
        /// Position [m].
        position: Point,
        /// Velocity [m/s].
        velocity: Vector3,
    }
}

ros_msg! {
    /// A transmit request.
    TxRequest = "v2x_msgs" / "TxRequest" {
        /// Node-chosen id.
        req_id: u64,
        /// The frame.
        frame: Frame,
        /// Transmit power [dBm].
        tx_power_dbm: f64,
        /// AIFS [ns].
        aifs_ns: u64,
        /// Backoff [slots].
        backoff_slots: u32,
        /// Contention window the backoff was drawn from [slots].
        cw: u32,
        /// The bytes of a payload frame, or of a CAM beacon or relay (empty otherwise).
        payload: Vec<u8>,
        /// LTE-V2X: exactly one grant (empty for CSMA access).
        sps: Vec<SpsGrant>,
    }
}

ros_msg! {
    /// An LTE-V2X sidelink resource and the reservation its SCI announces.
    SpsGrant = "v2x_msgs" / "SpsGrant" {
        /// Subframe index ([subframe, subframe + 1) ms).
        subframe: u64,
        /// First subchannel.
        subchannel: u16,
        /// Adjacent subchannels.
        subchannels: u16,
        /// Announced reservation interval [ms].
        rri_ms: u16,
    }
}

ros_msg! {
    /// An LTE-V2X transmission a vehicle's radio sensed.
    SensedTx = "v2x_msgs" / "SensedTx" {
        /// Per-receiver delivery index.
        index: u64,
        /// End of the subframe.
        stamp: Time,
        /// The transmitter.
        sender: u32,
        /// Its resource and reservation.
        grant: SpsGrant,
        /// Received power [dBm].
        rx_power_dbm: f64,
        /// Whether the SCI was decoded.
        sci_decoded: bool,
    }
}

ros_msg! {
    /// A beacon was generated (ground truth).
    Generated = "v2x_msgs" / "Generated" {
        /// Sequence number.
        msg_id: u32,
        /// Generation instant.
        gen_time: Time,
    }
}

ros_msg! {
    /// State of a node (`/v2x/<node>/state`, and in uplinks).
    NodeState = "v2x_msgs" / "NodeState" {
        /// Sample instant.
        stamp: Time,
        /// Node id.
        node: u32,
        /// Position [m].
        position: Point,
        /// Velocity [m/s].
        velocity: Vector3,
        /// Density estimate [nodes].
        n_est: u32,
        /// Minimum CW [slots].
        cw: u32,
        /// Beacon rate [Hz].
        beacon_rate_hz: f64,
        /// Transmit power [dBm].
        tx_power_dbm: f64,
        /// Queue length [frames].
        queue_len: u32,
        /// Frames dropped so far [frames].
        dropped: u32,
    }
}

ros_msg! {
    /// Node → channel: the answer closing a step (`/v2x/uplink`).
    Uplink = "v2x_msgs" / "Uplink" {
        /// The run the sender belongs to (uplinks of other runs are ignored).
        run_id: String,
        /// Sender node id.
        node: u32,
        /// The downlink step answered (0 for hello).
        seq: u64,
        /// 0 hello, 1 answer.
        kind: u8,
        /// The instant answered.
        stamp: Time,
        /// Whether `next_event` is set.
        has_next_event: bool,
        /// The node's next active event (passive ones it runs itself before its next step).
        next_event: Time,
        /// Which receptions need the node's answer at once: 0 none, 1 relays, 2 any, 3 beacons.
        reactivity: u8,
        /// When its current transmission ends: 0 step it, 1 it starts a timer, 2 nothing,
        /// 3 step it only if it has undelivered receptions.
        on_tx_end: u8,
        /// With `on_tx_end` = 1: the timer's length after the end [ns].
        on_tx_end_timer_ns: u64,
        /// Reactivity once the transmission has ended, if not stepped then.
        reactivity_after_tx_end: u8,
        /// With `on_tx_end` = 1: the timer is void if a relay of `timer_msg_id` arrives first.
        timer_unless_relayed: bool,
        /// The node's own message id whose relay is its implicit ACK.
        timer_msg_id: u32,
        /// Downlinks the node dropped so far: foreign writer, another node's, out of
        /// order, a gap in delivery indices, undecodable [messages].
        forged_downlinks: u32,
        /// Anomalies that may have changed what the node did: a step with the seq of
        /// one it acted on but other content (one of them was forged) [anomalies].
        anomalies: u32,
        /// External inputs applied at this step, recorded first.
        inputs: Vec<ExternalInput>,
        /// Kinematics updates, applied first.
        kinematics: Vec<Kinematics>,
        /// Requests withdrawn, applied second.
        cancel_tx: Vec<u64>,
        /// Transmit requests, applied third.
        tx: Vec<TxRequest>,
        /// Beacons generated, applied fourth.
        generated: Vec<Generated>,
        /// State samples, applied last.
        states: Vec<NodeState>,
        /// Its tag: HMAC-SHA256 over the type, the writer's GID and this message with
        /// an empty tag, keyed per run from the run secret (`v2x_ros2::auth`) [16 bytes].
        auth: Vec<u8>,
    }
}

ros_msg! {
    /// The scenario of a run, from its channel (`/v2x/scenario`, transient local): node
    /// processes take it from here, so every process runs the same scenario.
    Scenario = "v2x_msgs" / "Scenario" {
        /// The run's id.
        run_id: String,
        /// The emulator version of the channel (node processes must match it).
        version: String,
        /// The complete, validated scenario as JSON (`v2x-emu config` keys).
        config_json: String,
        /// Vehicles in the scenario (`veh_0` … `veh_<vehicles-1>`).
        vehicles: u32,
        /// RSUs in the scenario (`rsu_0` … `rsu_<rsus-1>`).
        rsus: u32,
        /// On a SUMO trace: each trace vehicle's SUMO id, in node-id order.
        sumo_ids: Vec<String>,
        /// Each trace vehicle's first trace instant (simulated time) [s].
        present_from_s: Vec<f64>,
        /// Each trace vehicle's last trace instant (simulated time) [s].
        present_to_s: Vec<f64>,
        /// Its tag: HMAC-SHA256 over the type, the writer's GID and this message with
        /// an empty tag, keyed per run from the run secret (`v2x_ros2::auth`) [16 bytes].
        auth: Vec<u8>,
    }
}

ros_msg! {
    /// The channel refuses a node's announcement (`/v2x/membership`).
    Membership = "v2x_msgs" / "Membership" {
        /// The run of the channel refusing.
        run_id: String,
        /// The node id announced.
        node: u32,
        /// The GID of the writer whose announcement is refused (16 bytes).
        writer: Vec<u8>,
        /// Why, in words (unknown id, already hosted elsewhere, run started).
        reason: String,
        /// Its tag: HMAC-SHA256 over the type, the writer's GID and this message with
        /// an empty tag, keyed per run from the run secret (`v2x_ros2::auth`) [16 bytes].
        auth: Vec<u8>,
    }
}

ros_msg! {
    /// A process of a run is alive (`/v2x/heartbeat`, every 200 ms wall time).
    Heartbeat = "v2x_msgs" / "Heartbeat" {
        /// The run.
        run_id: String,
        /// 0 the channel, 1 a node process.
        role: u8,
        /// The node ids the process hosts (empty for the channel).
        nodes: Vec<u32>,
        /// The channel: the run is over (node processes leave).
        finished: bool,
        /// Its tag: HMAC-SHA256 over the type, the writer's GID and this message with
        /// an empty tag, keyed per run from the run secret (`v2x_ros2::auth`) [16 bytes].
        auth: Vec<u8>,
    }
}

ros_msg! {
    /// Running channel statistics (`/v2x/channel/stats`).
    ChannelStats = "v2x_msgs" / "ChannelStats" {
        /// Simulated instant.
        stamp: Time,
        /// Frames put on air.
        frames_transmitted: u64,
        /// (frame, receiver) pairs decoded.
        frames_decoded: u64,
        /// (frame, receiver) pairs lost to SINR.
        collisions: u64,
        /// Mean CBR over vehicles so far.
        cbr: f64,
        /// BLR of the beacons evaluated so far.
        blr: f64,
        /// How far the run is behind its pace [s] (0 when on time or unpaced).
        lag_s: f64,
    }
}
