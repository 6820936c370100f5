//! The `v2x_msgs` ROS 2 interface types, and the standard ones we use, as Rust types.
//!
//! Each type is declared once with [`ros_msg!`], which also records its field names
//! and ROS types, derived from the Rust types themselves; a test compares them with
//! `msg/msg/*.msg` and fails on any drift. The CDR layout follows from the field order.
//!
//! Conversions from wire types to protocol types validate every field: messages from
//! DDS are untrusted.

use crate::mobility::Kinematics as ProtoKinematics;
use crate::protocol::{
    ExternalInput as ProtoInput, Frame as ProtoFrame, FrameKind, NodeState as ProtoState, RxInfo,
    SpsGrant as ProtoGrant, TxRequest as ProtoTx,
};
use crate::time::{SimDuration, SimTime};
use ros2_client::Message;
use serde::{Deserialize, Serialize};

/// The ROS 2 type of a Rust field type, as written in a `.msg` file.
pub trait RosType {
    /// E.g. `uint32`, `builtin_interfaces/Time`, `v2x_msgs/Frame[]`.
    fn ros_type() -> String;
}

macro_rules! prim {
    ($($t:ty => $n:literal),*) => { $(impl RosType for $t { fn ros_type() -> String { $n.to_string() } })* };
}
prim!(u8 => "uint8", u16 => "uint16", u32 => "uint32", u64 => "uint64", i32 => "int32", i64 => "int64",
      f32 => "float32", f64 => "float64", bool => "bool", String => "string");

impl<T: RosType> RosType for Vec<T> {
    fn ros_type() -> String {
        format!("{}[]", T::ros_type())
    }
}

/// A fixed-size `float64[36]` (a 6×6 covariance, row major), as ROS lays it out: no
/// length on the wire.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Covariance(pub [f64; 36]);

impl Default for Covariance {
    fn default() -> Self {
        Covariance([0.0; 36])
    }
}

impl RosType for Covariance {
    fn ros_type() -> String {
        "float64[36]".to_string()
    }
}

impl Serialize for Covariance {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeTuple;
        let mut t = s.serialize_tuple(36)?;
        for v in &self.0 {
            t.serialize_element(v)?;
        }
        t.end()
    }
}

impl<'de> Deserialize<'de> for Covariance {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Covariance, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = Covariance;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("36 float64 values")
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Covariance, A::Error> {
                let mut c = [0.0; 36];
                for (i, v) in c.iter_mut().enumerate() {
                    *v = seq.next_element()?.ok_or_else(|| serde::de::Error::invalid_length(i, &self))?;
                }
                Ok(Covariance(c))
            }
        }
        d.deserialize_tuple(36, V)
    }
}

/// Name and fields of a message type.
#[derive(Debug, Clone)]
pub struct MsgSpec {
    /// Package, e.g. `v2x_msgs`.
    pub package: &'static str,
    /// Type name, e.g. `Frame`.
    pub name: &'static str,
    /// (field name, ROS type) in wire order.
    pub fields: Vec<(&'static str, String)>,
}

/// Declare a message struct and its [`MsgSpec`].
macro_rules! ros_msg {
    ($(#[$m:meta])* $name:ident = $pkg:literal / $msg:literal { $( $(#[$fm:meta])* $field:ident : $ty:ty ),* $(,)? }) => {
        $(#[$m])*
        #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
        pub struct $name { $( $(#[$fm])* pub $field: $ty ),* }
        impl Message for $name {}
        impl RosType for $name {
            fn ros_type() -> String { concat!($pkg, "/", $msg).to_string() }
        }
        impl $name {
            /// The ROS package of this type.
            pub const PACKAGE: &'static str = $pkg;
            /// The ROS name of this type.
            pub const NAME: &'static str = $msg;
            /// Its name and fields.
            pub fn spec() -> MsgSpec {
                MsgSpec { package: $pkg, name: $msg, fields: vec![ $( (stringify!($field).trim_start_matches("r#"), <$ty as RosType>::ros_type()) ),* ] }
            }
        }
    };
}

ros_msg! {
    /// `builtin_interfaces/Time`: simulated time since the start of the run.
    #[derive(Copy, Default, Eq, PartialOrd, Ord)]
    Time = "builtin_interfaces" / "Time" {
        /// Seconds.
        sec: i32,
        /// Nanoseconds within the second, < 1e9.
        nanosec: u32,
    }
}

ros_msg! {
    /// `geometry_msgs/Point` [m].
    #[derive(Copy, Default)]
    Point = "geometry_msgs" / "Point" {
        /// x [m].
        x: f64,
        /// y [m].
        y: f64,
        /// z [m].
        z: f64,
    }
}

ros_msg! {
    /// `geometry_msgs/Vector3` (here a velocity [m/s]).
    #[derive(Copy, Default)]
    Vector3 = "geometry_msgs" / "Vector3" {
        /// x.
        x: f64,
        /// y.
        y: f64,
        /// z.
        z: f64,
    }
}

ros_msg! {
    /// `rosgraph_msgs/Clock`, published on `/clock`.
    #[derive(Copy)]
    Clock = "rosgraph_msgs" / "Clock" {
        /// Simulated time.
        clock: Time,
    }
}

ros_msg! {
    /// `geometry_msgs/Quaternion`.
    #[derive(Copy, Default)]
    Quaternion = "geometry_msgs" / "Quaternion" {
        /// x.
        x: f64,
        /// y.
        y: f64,
        /// z.
        z: f64,
        /// w.
        w: f64,
    }
}

ros_msg! {
    /// `std_msgs/Header`.
    #[derive(Default)]
    Header = "std_msgs" / "Header" {
        /// Stamp of the data.
        stamp: Time,
        /// Frame of the data.
        frame_id: String,
    }
}

ros_msg! {
    /// `geometry_msgs/Pose` [m].
    #[derive(Copy, Default)]
    Pose = "geometry_msgs" / "Pose" {
        /// Position [m].
        position: Point,
        /// Orientation.
        orientation: Quaternion,
    }
}

ros_msg! {
    /// `geometry_msgs/PoseWithCovariance`.
    #[derive(Copy, Default)]
    PoseWithCovariance = "geometry_msgs" / "PoseWithCovariance" {
        /// The pose.
        pose: Pose,
        /// Its covariance.
        covariance: Covariance,
    }
}

ros_msg! {
    /// `geometry_msgs/Twist` [m/s, rad/s].
    #[derive(Copy, Default)]
    Twist = "geometry_msgs" / "Twist" {
        /// Linear velocity [m/s].
        linear: Vector3,
        /// Angular velocity [rad/s].
        angular: Vector3,
    }
}

ros_msg! {
    /// `geometry_msgs/TwistWithCovariance`.
    #[derive(Copy, Default)]
    TwistWithCovariance = "geometry_msgs" / "TwistWithCovariance" {
        /// The twist.
        twist: Twist,
        /// Its covariance.
        covariance: Covariance,
    }
}

ros_msg! {
    /// `nav_msgs/Odometry`: an external vehicle's pose and twist (Autoware's
    /// `/localization/kinematic_state`, Nav2's `/odom`). The twist is in the child
    /// (body) frame.
    #[derive(Default)]
    Odometry = "nav_msgs" / "Odometry" {
        /// Stamp and frame (the map frame).
        header: Header,
        /// The body frame.
        child_frame_id: String,
        /// Pose in the header's frame.
        pose: PoseWithCovariance,
        /// Twist in the child frame.
        twist: TwistWithCovariance,
    }
}

ros_msg! {
    /// `geometry_msgs/PoseStamped`: an external vehicle's pose alone.
    #[derive(Default)]
    PoseStamped = "geometry_msgs" / "PoseStamped" {
        /// Stamp and frame (the map frame).
        header: Header,
        /// The pose.
        pose: Pose,
    }
}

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
        /// 0 pose, 1 payload.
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
        /// The bytes of a payload frame (empty for beacons and relays).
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
        /// The bytes of a payload frame (empty otherwise).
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

ros_msg! {
    /// `builtin_interfaces/Duration`.
    #[derive(Copy, Default)]
    RosDuration = "builtin_interfaces" / "Duration" {
        /// Seconds.
        sec: i32,
        /// Nanoseconds within the second, < 1e9.
        nanosec: u32,
    }
}

ros_msg! {
    /// `std_msgs/ColorRGBA`: components in [0, 1].
    #[derive(Copy, Default)]
    ColorRGBA = "std_msgs" / "ColorRGBA" {
        /// Red.
        r: f32,
        /// Green.
        g: f32,
        /// Blue.
        b: f32,
        /// Opacity.
        a: f32,
    }
}

ros_msg! {
    /// `sensor_msgs/CompressedImage` (a marker's texture; we send none).
    #[derive(Default)]
    CompressedImage = "sensor_msgs" / "CompressedImage" {
        /// Header.
        header: Header,
        /// Image format.
        format: String,
        /// The image.
        data: Vec<u8>,
    }
}

ros_msg! {
    /// `visualization_msgs/UVCoordinate`.
    #[derive(Copy, Default)]
    UVCoordinate = "visualization_msgs" / "UVCoordinate" {
        /// u.
        u: f32,
        /// v.
        v: f32,
    }
}

ros_msg! {
    /// `visualization_msgs/MeshFile` (we send none).
    #[derive(Default)]
    MeshFile = "visualization_msgs" / "MeshFile" {
        /// File name.
        filename: String,
        /// File contents.
        data: Vec<u8>,
    }
}

ros_msg! {
    /// `visualization_msgs/Marker` (ROS 2 Jazzy layout), for RViz on `/v2x/markers`.
    #[derive(Default)]
    Marker = "visualization_msgs" / "Marker" {
        /// Frame and stamp.
        header: Header,
        /// Namespace.
        ns: String,
        /// Id within the namespace.
        id: i32,
        /// ARROW 0, CYLINDER 3, LINE_STRIP 4, LINE_LIST 5, TEXT_VIEW_FACING 9.
        r#type: i32,
        /// ADD 0, DELETE 2, DELETEALL 3.
        action: i32,
        /// Pose [m].
        pose: Pose,
        /// Scale [m].
        scale: Vector3,
        /// Colour.
        color: ColorRGBA,
        /// How long the marker lives (0: forever).
        lifetime: RosDuration,
        /// Re-transformed every frame.
        frame_locked: bool,
        /// Points of lines [m].
        points: Vec<Point>,
        /// Per-point colours.
        colors: Vec<ColorRGBA>,
        /// Texture resource (unused).
        texture_resource: String,
        /// Texture (unused).
        texture: CompressedImage,
        /// Texture coordinates (unused).
        uv_coordinates: Vec<UVCoordinate>,
        /// Text of a TEXT_VIEW_FACING marker.
        text: String,
        /// Mesh resource (unused).
        mesh_resource: String,
        /// Mesh file (unused).
        mesh_file: MeshFile,
        /// Mesh materials (unused).
        mesh_use_embedded_materials: bool,
    }
}

ros_msg! {
    /// `visualization_msgs/MarkerArray`, published on `/v2x/markers`.
    #[derive(Default)]
    MarkerArray = "visualization_msgs" / "MarkerArray" {
        /// The markers.
        markers: Vec<Marker>,
    }
}

/// Every message type declared here.
pub fn all_specs() -> Vec<MsgSpec> {
    vec![
        Time::spec(),
        Point::spec(),
        Vector3::spec(),
        Clock::spec(),
        Quaternion::spec(),
        Header::spec(),
        Pose::spec(),
        PoseWithCovariance::spec(),
        Twist::spec(),
        TwistWithCovariance::spec(),
        Odometry::spec(),
        PoseStamped::spec(),
        RosDuration::spec(),
        ColorRGBA::spec(),
        CompressedImage::spec(),
        UVCoordinate::spec(),
        MeshFile::spec(),
        Marker::spec(),
        MarkerArray::spec(),
        Payload::spec(),
        ExternalInput::spec(),
        Frame::spec(),
        RxFrame::spec(),
        RxFrames::spec(),
        TxEvent::spec(),
        CbrSample::spec(),
        SpsGrant::spec(),
        SensedTx::spec(),
        Downlink::spec(),
        Kinematics::spec(),
        TxRequest::spec(),
        Generated::spec(),
        NodeState::spec(),
        Uplink::spec(),
        Scenario::spec(),
        Membership::spec(),
        Heartbeat::spec(),
        ChannelStats::spec(),
    ]
}

/// A wire message that does not make a valid protocol value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("malformed {msg}: field `{field}` = {value} ({allowed})")]
pub struct Malformed {
    /// Message type.
    pub msg: &'static str,
    /// Field.
    pub field: &'static str,
    /// Value.
    pub value: String,
    /// What is allowed.
    pub allowed: &'static str,
}

fn bad(msg: &'static str, field: &'static str, value: impl ToString, allowed: &'static str) -> Malformed {
    Malformed { msg, field, value: value.to_string(), allowed }
}

impl From<SimTime> for Time {
    fn from(t: SimTime) -> Time {
        let ns = t.as_nanos();
        Time { sec: (ns / 1_000_000_000).min(i32::MAX as u64) as i32, nanosec: (ns % 1_000_000_000) as u32 }
    }
}

impl Time {
    /// As simulated time; negative or non-normalised values are malformed.
    pub fn to_sim(self, msg: &'static str, field: &'static str) -> Result<SimTime, Malformed> {
        if self.sec < 0 || self.nanosec >= 1_000_000_000 {
            return Err(bad(msg, field, format!("{}s {}ns", self.sec, self.nanosec), "sec >= 0, nanosec < 1e9"));
        }
        Ok(SimTime(self.sec as u64 * 1_000_000_000 + self.nanosec as u64))
    }
}

fn finite(msg: &'static str, field: &'static str, v: f64) -> Result<f64, Malformed> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(bad(msg, field, v, "a finite number"))
    }
}

impl From<&ProtoFrame> for Frame {
    fn from(f: &ProtoFrame) -> Frame {
        Frame {
            sender: f.sender,
            kind: match f.kind {
                FrameKind::Beacon => 0,
                FrameKind::Relay => 1,
                FrameKind::Payload => 2,
            },
            origin: f.origin,
            msg_id: f.msg_id,
            gen_time: f.gen_time.into(),
            attempt: f.attempt,
            air_bytes: f.air_bytes,
            position: Point { x: f.x_m, y: f.y_m, z: 0.0 },
            speed_mps: f.speed_mps,
            heading_rad: f.heading_rad,
        }
    }
}

impl Frame {
    /// The protocol frame.
    pub fn to_proto(&self) -> Result<ProtoFrame, Malformed> {
        const M: &str = "v2x_msgs/Frame";
        Ok(ProtoFrame {
            sender: self.sender,
            kind: match self.kind {
                0 => FrameKind::Beacon,
                1 => FrameKind::Relay,
                2 => FrameKind::Payload,
                k => return Err(bad(M, "kind", k, "0 (beacon), 1 (relay) or 2 (payload)")),
            },
            origin: self.origin,
            msg_id: self.msg_id,
            gen_time: self.gen_time.to_sim(M, "gen_time")?,
            attempt: self.attempt,
            air_bytes: match self.air_bytes {
                0 => return Err(bad(M, "air_bytes", 0, "1..=65535 bytes")),
                a if a > crate::config::MAX_AIR_BYTES => return Err(bad(M, "air_bytes", a, "1..=65535 bytes")),
                a => a,
            },
            x_m: finite(M, "position.x", self.position.x)?,
            y_m: finite(M, "position.y", self.position.y)?,
            speed_mps: finite(M, "speed_mps", self.speed_mps)?,
            heading_rad: finite(M, "heading_rad", self.heading_rad)?,
        })
    }
}

impl RxFrame {
    /// Wire form of a delivery.
    pub fn from_proto(index: u64, receiver: u32, r: &RxInfo) -> RxFrame {
        RxFrame {
            index,
            stamp: r.t.into(),
            receiver,
            frame: (&r.frame).into(),
            rx_power_dbm: r.rx_power_dbm,
            sinr_db: r.sinr_db,
            distance_m: r.distance_m,
            los: r.los,
            payload: r.payload.as_deref().map(<[u8]>::to_vec).unwrap_or_default(),
        }
    }
    /// The protocol delivery.
    pub fn to_proto(&self) -> Result<RxInfo, Malformed> {
        const M: &str = "v2x_msgs/RxFrame";
        Ok(RxInfo {
            t: self.stamp.to_sim(M, "stamp")?,
            frame: self.frame.to_proto()?,
            rx_power_dbm: finite(M, "rx_power_dbm", self.rx_power_dbm)?,
            sinr_db: self.sinr_db,
            distance_m: finite(M, "distance_m", self.distance_m)?,
            los: self.los,
            payload: (self.frame.kind == 2).then(|| self.payload.as_slice().into()),
        })
    }
}

impl Kinematics {
    /// Wire form.
    pub fn from_proto(k: &ProtoKinematics) -> Kinematics {
        Kinematics {
            stamp: k.t.into(),
            position: Point { x: k.x_m, y: k.y_m, z: 0.0 },
            velocity: Vector3 { x: k.vx_mps, y: k.vy_mps, z: 0.0 },
        }
    }
    /// Protocol form.
    pub fn to_proto(&self) -> Result<ProtoKinematics, Malformed> {
        const M: &str = "v2x_msgs/Kinematics";
        Ok(ProtoKinematics {
            t: self.stamp.to_sim(M, "stamp")?,
            x_m: finite(M, "position.x", self.position.x)?,
            y_m: finite(M, "position.y", self.position.y)?,
            vx_mps: finite(M, "velocity.x", self.velocity.x)?,
            vy_mps: finite(M, "velocity.y", self.velocity.y)?,
        })
    }
}

impl TxRequest {
    /// Wire form.
    pub fn from_proto(r: &ProtoTx) -> TxRequest {
        TxRequest {
            req_id: r.req_id,
            frame: (&r.frame).into(),
            tx_power_dbm: r.tx_power_dbm,
            aifs_ns: r.aifs.as_nanos(),
            backoff_slots: r.backoff_slots,
            cw: r.cw,
            payload: r.payload.as_deref().map(<[u8]>::to_vec).unwrap_or_default(),
            sps: r.sps.iter().map(SpsGrant::from).collect(),
        }
    }
    /// Protocol form (ranges are checked by the channel engine).
    pub fn to_proto(&self) -> Result<ProtoTx, Malformed> {
        Ok(ProtoTx {
            req_id: self.req_id,
            frame: self.frame.to_proto()?,
            tx_power_dbm: self.tx_power_dbm,
            aifs: SimDuration(self.aifs_ns),
            backoff_slots: self.backoff_slots,
            cw: self.cw,
            payload: (self.frame.kind == 2).then(|| self.payload.as_slice().into()),
            sps: match self.sps.as_slice() {
                [] => None,
                [g] => Some(g.into()),
                more => return Err(bad("v2x_msgs/TxRequest", "sps", format!("{} grants", more.len()), "at most one")),
            },
        })
    }
}

impl SensedTx {
    /// Protocol form, checked: a finite power, a grant inside the channel's limits.
    pub fn to_proto(&self) -> Result<crate::protocol::SensedTx, Malformed> {
        const M: &str = "v2x_msgs/SensedTx";
        Ok(crate::protocol::SensedTx {
            t: self.stamp.to_sim(M, "stamp")?,
            sender: self.sender,
            grant: (&self.grant).into(),
            rx_power_dbm: finite(M, "rx_power_dbm", self.rx_power_dbm)?,
            sci_decoded: self.sci_decoded,
        })
    }
}

impl From<&ProtoGrant> for SpsGrant {
    fn from(g: &ProtoGrant) -> SpsGrant {
        SpsGrant { subframe: g.subframe, subchannel: g.subchannel, subchannels: g.subchannels, rri_ms: g.rri_ms }
    }
}

impl From<&SpsGrant> for ProtoGrant {
    fn from(g: &SpsGrant) -> ProtoGrant {
        ProtoGrant { subframe: g.subframe, subchannel: g.subchannel, subchannels: g.subchannels, rri_ms: g.rri_ms }
    }
}

impl ExternalInput {
    /// Wire form.
    pub fn from_proto(i: &ProtoInput, dropped: bool) -> ExternalInput {
        match i {
            &ProtoInput::Pose { x_m, y_m, vx_mps, vy_mps } => ExternalInput {
                kind: 0,
                position: Point { x: x_m, y: y_m, z: 0.0 },
                velocity: Vector3 { x: vx_mps, y: vy_mps, z: 0.0 },
                payload: vec![],
                air_bytes: 0,
                dropped: false,
            },
            ProtoInput::Payload { data, air_bytes } => ExternalInput {
                kind: 1,
                position: Point::default(),
                velocity: Vector3::default(),
                payload: data.to_vec(),
                air_bytes: *air_bytes,
                dropped,
            },
        }
    }
    /// Protocol form, and whether the node dropped it.
    pub fn to_proto(&self) -> Result<(ProtoInput, bool), Malformed> {
        const M: &str = "v2x_msgs/ExternalInput";
        let input = match self.kind {
            0 => Ok(ProtoInput::Pose {
                x_m: finite(M, "position.x", self.position.x)?,
                y_m: finite(M, "position.y", self.position.y)?,
                vx_mps: finite(M, "velocity.x", self.velocity.x)?,
                vy_mps: finite(M, "velocity.y", self.velocity.y)?,
            }),
            1 => Ok(ProtoInput::Payload { data: self.payload.as_slice().into(), air_bytes: self.air_bytes }),
            k => Err(bad(M, "kind", k, "0 (pose) or 1 (payload)")),
        }?;
        Ok((input, self.dropped))
    }
}

impl From<&crate::surface::StatsSample> for ChannelStats {
    fn from(s: &crate::surface::StatsSample) -> ChannelStats {
        ChannelStats {
            stamp: s.t.into(),
            frames_transmitted: s.frames_transmitted,
            frames_decoded: s.frames_decoded,
            collisions: s.collisions,
            cbr: s.cbr,
            blr: s.blr,
            lag_s: s.lag_s,
        }
    }
}

impl NodeState {
    /// Wire form of a state sample of `node` at position `(x, y)` [m] with velocity
    /// `(vx, vy)` [m/s] (a [`crate::surface::SurfaceEvent::State`]).
    pub fn from_sample(node: u32, s: &ProtoState, position_m: (f64, f64), velocity_mps: (f64, f64)) -> NodeState {
        let k = ProtoKinematics {
            t: s.t,
            x_m: position_m.0,
            y_m: position_m.1,
            vx_mps: velocity_mps.0,
            vy_mps: velocity_mps.1,
        };
        NodeState::from_proto(node, s, Some(&k))
    }

    /// Wire form of a state sample of `node` at position/velocity `kin`.
    pub fn from_proto(node: u32, s: &ProtoState, kin: Option<&ProtoKinematics>) -> NodeState {
        let (p, v) = match kin {
            Some(k) => {
                let (x, y) = k.position_at(s.t);
                (Point { x, y, z: 0.0 }, Vector3 { x: k.vx_mps, y: k.vy_mps, z: 0.0 })
            }
            None => (Point::default(), Vector3::default()),
        };
        NodeState {
            stamp: s.t.into(),
            node,
            position: p,
            velocity: v,
            n_est: s.n_est,
            cw: s.cw,
            beacon_rate_hz: s.beacon_rate_hz,
            tx_power_dbm: s.tx_power_dbm,
            queue_len: s.queue_len,
            dropped: s.dropped,
        }
    }
    /// Protocol form.
    pub fn to_proto(&self) -> Result<ProtoState, Malformed> {
        const M: &str = "v2x_msgs/NodeState";
        Ok(ProtoState {
            t: self.stamp.to_sim(M, "stamp")?,
            n_est: self.n_est,
            cw: self.cw,
            beacon_rate_hz: finite(M, "beacon_rate_hz", self.beacon_rate_hz)?,
            tx_power_dbm: finite(M, "tx_power_dbm", self.tx_power_dbm)?,
            queue_len: self.queue_len,
            dropped: self.dropped,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_round_trip_and_validation() {
        let t = SimTime(61_000_000_123);
        let w: Time = t.into();
        assert_eq!((w.sec, w.nanosec), (61, 123));
        assert_eq!(w.to_sim("m", "f").unwrap(), t);
        assert!(Time { sec: -1, nanosec: 0 }.to_sim("m", "f").is_err());
        assert!(Time { sec: 0, nanosec: 1_000_000_000 }.to_sim("m", "f").is_err());
    }

    #[test]
    fn frame_kind_is_checked() {
        let f = ProtoFrame {
            sender: 1,
            kind: FrameKind::Relay,
            origin: 2,
            msg_id: 3,
            gen_time: SimTime(5),
            attempt: 1,
            air_bytes: 300,
            x_m: 1.0,
            y_m: 2.0,
            speed_mps: 3.0,
            heading_rad: 0.5,
        };
        let w: Frame = (&f).into();
        assert_eq!(w.to_proto().unwrap(), f);
        let e = Frame { kind: 9, ..w.clone() }.to_proto().unwrap_err();
        assert!(e.to_string().contains("kind") && e.to_string().contains("9"));
        assert!(Frame { air_bytes: 0, ..w.clone() }.to_proto().is_err());
        assert!(Frame { speed_mps: f64::NAN, ..w }.to_proto().is_err());
    }

    #[test]
    fn external_inputs_round_trip() {
        let pose = ProtoInput::Pose { x_m: 1.5, y_m: -2.0, vx_mps: 3.0, vy_mps: 0.25 };
        assert_eq!(ExternalInput::from_proto(&pose, false).to_proto().unwrap(), (pose, false));
        let pay = ProtoInput::Payload { data: vec![1, 2, 3].into(), air_bytes: 200 };
        assert_eq!(ExternalInput::from_proto(&pay, true).to_proto().unwrap(), (pay, true));
        let mut bad =
            ExternalInput::from_proto(&ProtoInput::Pose { x_m: 0.0, y_m: 0.0, vx_mps: 0.0, vy_mps: 0.0 }, false);
        bad.kind = 7;
        assert!(bad.to_proto().unwrap_err().to_string().contains("kind"));
        bad.kind = 0;
        bad.position.x = f64::INFINITY;
        assert!(bad.to_proto().is_err());
    }
}
