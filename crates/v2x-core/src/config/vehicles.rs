//! `[vehicles]`: the emulated vehicles (count, mobility, radio) and the external ones
//! (`[[vehicles.external]]`, driven by a ROS 2 stack), and `[external]`: how their
//! stacks' inputs are taken.

use super::error::{check_positions, range_err, within, within_u, ConfigError};
use serde::{Deserialize, Serialize};

/// How vehicles move.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum MobilityModel {
    /// Manhattan grid inside the circle, random turns, boundary reflection.
    Manhattan,
    /// Fixed explicit positions (`vehicles.positions`), zero velocity.
    Static,
    /// Driven by a SUMO floating-car-data trace (`[vehicles.trace]`): the trace gives
    /// the vehicles, each present from its first instant to its last.
    SumoTrace,
    /// Not a model of the emulated vehicles: external vehicles are listed in
    /// `[[vehicles.external]]` (refused with a pointer there).
    External,
}

/// What a vehicle does when the street it chose leaves the circle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BoundaryRule {
    /// U-turn (the paper's "boundary reflection").
    Reflect,
    /// Draw again among the directions that stay inside; U-turn if none does.
    Redraw,
}

/// Vehicles.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VehicleConfig {
    /// Number of vehicles.
    pub count: u32,
    /// Mobility model.
    pub mobility: MobilityModel,
    /// Explicit positions for `static` mobility, one `[x_m, y_m]` per vehicle [m].
    #[serde(deserialize_with = "super::area::xy_list")]
    pub positions: Vec<[f64; 2]>,
    /// Lowest speed [m/s].
    pub speed_min_mps: f64,
    /// Highest speed [m/s].
    pub speed_max_mps: f64,
    /// Redraw the speed at every intersection instead of once per vehicle.
    pub redraw_speed_at_intersection: bool,
    /// Probability of going straight at an intersection.
    pub p_straight: f64,
    /// Probability of turning left.
    pub p_left: f64,
    /// Probability of turning right.
    pub p_right: f64,
    /// Boundary rule.
    pub boundary: BoundaryRule,
    /// Vehicle transmit power, constant [dBm].
    pub tx_power_dbm: f64,
    /// Vehicles driven by a real ROS 2 stack, after the `count` emulated ones: their
    /// kinematics come from a pose topic, their MAC and games run in the emulator.
    pub external: Vec<ExternalVehicle>,
    /// The trace of `mobility = "sumo-trace"` (left out of written scenarios otherwise).
    #[serde(skip_serializing_if = "TraceConfig::is_unset")]
    pub trace: TraceConfig,
}

/// `[vehicles.trace]`: a SUMO floating-car-data trace (`sumo --fcd-output`) as the
/// vehicles' mobility. Positions are SUMO's x/y in metres (the front bumper, unless SUMO
/// was told otherwise), linearly interpolated between steps.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TraceConfig {
    /// The FCD file, relative to the scenario file (written scenarios hold it relative
    /// to the directory the run started in, or absolute).
    pub file: String,
    /// The file's SHA-256, lower-case hex: filled in when the scenario is read, so a
    /// changed trace is a changed scenario (and a replay with another file is refused).
    #[serde(skip_serializing_if = "String::is_empty")]
    pub sha256: String,
    /// The trace instant that is simulated time 0 [s] (absent: the trace's first).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub begin_s: Option<f64>,
    /// The area, `[min x, min y, max x, max y]` in the trace's frame [m] (absent: the
    /// extent of the trace's positions). A live SUMO run sets its network's boundary, so
    /// its replay has the same area.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub extent_m: Option<[f64; 4]>,
}

impl TraceConfig {
    /// No trace configured.
    pub fn is_unset(&self) -> bool {
        *self == TraceConfig::default()
    }
}

impl Default for VehicleConfig {
    fn default() -> Self {
        VehicleConfig {
            count: 80,
            mobility: MobilityModel::Manhattan,
            positions: Vec::new(),
            speed_min_mps: 5.0,
            speed_max_mps: 25.0,
            redraw_speed_at_intersection: false,
            p_straight: 0.70,
            p_left: 0.15,
            p_right: 0.15,
            boundary: BoundaryRule::Reflect,
            tx_power_dbm: 20.0,
            external: Vec::new(),
            trace: TraceConfig::default(),
        }
    }
}

impl VehicleConfig {
    /// The emulated vehicles inside the circle of `radius_m`, and the external ones.
    pub(super) fn validate(&self, radius_m: f64) -> Result<(), ConfigError> {
        let v = self;
        within_u("vehicles.count", v.count, 0, 100_000)?;
        within("vehicles.speed_min_mps", v.speed_min_mps, 0.01, 100.0)?;
        within("vehicles.speed_max_mps", v.speed_max_mps, v.speed_min_mps, 100.0)?;
        for (k, p) in [("p_straight", v.p_straight), ("p_left", v.p_left), ("p_right", v.p_right)] {
            within(&format!("vehicles.{k}"), p, 0.0, 1.0)?;
        }
        let psum = v.p_straight + v.p_left + v.p_right;
        if (psum - 1.0).abs() > 1e-9 {
            return Err(range_err(
                "vehicles.p_straight + p_left + p_right",
                psum,
                "the three turn probabilities must sum to 1",
            ));
        }
        within("vehicles.tx_power_dbm", v.tx_power_dbm, -30.0, 40.0)?;
        match v.mobility {
            MobilityModel::Static => {
                if v.positions.len() != v.count as usize {
                    return Err(range_err(
                        "vehicles.positions",
                        format!("{} entries", v.positions.len()),
                        format!("static mobility needs exactly vehicles.count = {} positions", v.count),
                    ));
                }
                check_positions("vehicles.positions", &v.positions, radius_m)?;
            }
            MobilityModel::SumoTrace => {
                if v.trace.file.is_empty() {
                    return Err(range_err(
                        "vehicles.trace.file",
                        "\"\"",
                        "mobility = \"sumo-trace\" needs a SUMO FCD file (sumo --fcd-output)",
                    ));
                }
                if !v.positions.is_empty() {
                    return Err(range_err(
                        "vehicles.positions",
                        format!("{} entries", v.positions.len()),
                        "positions are only allowed with vehicles.mobility = \"static\"",
                    ));
                }
                if let Some([x0, y0, x1, y1]) = v.trace.extent_m {
                    let ok = [x0, y0, x1, y1].iter().all(|c| c.is_finite() && c.abs() <= 1e7) && x0 <= x1 && y0 <= y1;
                    if !ok {
                        return Err(range_err(
                            "vehicles.trace.extent_m",
                            format!("[{x0}, {y0}, {x1}, {y1}]"),
                            "[min x, min y, max x, max y] in metres, finite, |value| <= 1e7, min <= max",
                        ));
                    }
                }
                if let Some(b) = v.trace.begin_s {
                    within("vehicles.trace.begin_s", b, -1e9, 1e9)?;
                }
                if !v.trace.sha256.is_empty()
                    && (v.trace.sha256.len() != 64 || !v.trace.sha256.bytes().all(|b| b.is_ascii_hexdigit()))
                {
                    return Err(range_err("vehicles.trace.sha256", &v.trace.sha256, "64 hexadecimal digits"));
                }
            }
            MobilityModel::Manhattan => {
                if !v.positions.is_empty() {
                    return Err(range_err(
                        "vehicles.positions",
                        format!("{} entries", v.positions.len()),
                        "positions are only allowed with vehicles.mobility = \"static\"",
                    ));
                }
            }
            MobilityModel::External => {
                return Err(range_err(
                    "vehicles.mobility",
                    "\"external\"",
                    "the emulated vehicles move by \"manhattan\", \"static\" or \"sumo-trace\"; vehicles driven by a ROS 2 stack are listed in [[vehicles.external]], beside them",
                ))
            }
        }
        if v.mobility != MobilityModel::SumoTrace && !v.trace.is_unset() {
            return Err(range_err(
                "vehicles.trace",
                format!("{:?}", v.trace.file),
                "a trace is only read with vehicles.mobility = \"sumo-trace\"",
            ));
        }
        let mut names = std::collections::BTreeSet::new();
        for (i, e) in v.external.iter().enumerate() {
            let key = |f: &str| format!("vehicles.external[{i}].{f}");
            if !valid_ros_name(&e.id) || reserved_name(&e.id) {
                return Err(range_err(
                    &key("id"),
                    format!("{:?}", e.id),
                    "a ROS name segment (a letter, then letters, digits or single '_'), not channel, veh_<i>, rsu_<k> or nodes_<pid>",
                ));
            }
            if !names.insert(e.id.clone()) {
                return Err(range_err(&key("id"), format!("{:?}", e.id), "each external vehicle needs its own id"));
            }
            let topic = e.pose_topic();
            if !topic.starts_with('/') || !topic[1..].split('/').all(valid_ros_name) {
                return Err(range_err(
                    &key("pose_topic"),
                    format!("{topic:?}"),
                    "an absolute ROS topic name, e.g. /localization/kinematic_state",
                ));
            }
            if let Some(why) = protocol_topic(&topic, &e.id) {
                return Err(range_err(&key("pose_topic"), format!("{topic:?}"), why));
            }
            if let Some(j) = v.external[..i].iter().position(|o| o.pose_topic() == topic) {
                return Err(range_err(
                    &key("pose_topic"),
                    format!("{topic:?}"),
                    format!("each external vehicle needs its own pose topic; vehicles.external[{j}] has it too"),
                ));
            }
            if let Some(f) = &e.frame_id {
                if f.is_empty() || f.len() > 256 || f.chars().any(char::is_control) {
                    return Err(range_err(&key("frame_id"), format!("{f:?}"), "1 to 256 printable characters"));
                }
            }
            if let Some(f) = &e.sumo_id {
                if f.is_empty() || f.len() > 256 || f.chars().any(char::is_control) {
                    return Err(range_err(
                        &key("sumo_id"),
                        format!("{f:?}"),
                        "a SUMO vehicle id: 1 to 256 printable characters",
                    ));
                }
            }
            within(&key("offset_x_m"), e.offset_x_m, -1e6, 1e6)?;
            within(&key("offset_y_m"), e.offset_y_m, -1e6, 1e6)?;
            within(&key("yaw_rad"), e.yaw_rad, -std::f64::consts::TAU, std::f64::consts::TAU)?;
        }
        within_u("vehicles.count + external", v.count + v.external.len() as u32, 0, 100_000)?;
        Ok(())
    }
}

/// Upper bound of a frame's size on air [bytes].
pub const MAX_AIR_BYTES: u32 = 65_535;

/// The message type of an external vehicle's pose topic: `nav_msgs/Odometry` or
/// `geometry_msgs/PoseStamped`, also as ROS 2 prints them (`nav_msgs/msg/Odometry`);
/// written back in the short form.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum PoseType {
    /// `nav_msgs/msg/Odometry` (Autoware's `/localization/kinematic_state`, Nav2's
    /// `/odom`): pose and twist.
    #[serde(rename = "nav_msgs/Odometry", alias = "nav_msgs/msg/Odometry")]
    Odometry,
    /// `geometry_msgs/msg/PoseStamped`: the velocity is taken from successive poses.
    #[serde(rename = "geometry_msgs/PoseStamped", alias = "geometry_msgs/msg/PoseStamped")]
    PoseStamped,
}

/// A vehicle driven by a real ROS 2 stack (node `/v2x/<id>`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExternalVehicle {
    /// Its name, a ROS name segment (letters, digits, `_`; not `veh_<i>`, `rsu_<k>`).
    pub id: String,
    /// The pose topic the stack publishes (default `/v2x/<id>/odom`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pose_topic: Option<String>,
    /// Its message type.
    #[serde(default = "default_pose_type")]
    pub pose_type: PoseType,
    /// Map-to-area transform: area = R(yaw)·map + offset; x offset [m].
    #[serde(default)]
    pub offset_x_m: f64,
    /// y offset [m].
    #[serde(default)]
    pub offset_y_m: f64,
    /// Rotation from the stack's map frame to the area frame [rad].
    #[serde(default)]
    pub yaw_rad: f64,
    /// The `header.frame_id` its poses must carry; poses in any other frame are
    /// refused and counted. Unset: the frame of the first pose accepted, kept for the
    /// run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frame_id: Option<String>,
    /// Its vehicle in SUMO's demand (`run --sumo`): SUMO does not drive it; its pose is
    /// pushed into SUMO each step (`vehicle.moveToXY`), so SUMO's traffic reacts to it.
    /// Its pose is in the SUMO network's frame after the offset and yaw above. Unset:
    /// SUMO does not know it. Ignored by runs that do not start SUMO (a replay).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sumo_id: Option<String>,
}

impl ExternalVehicle {
    /// The pose topic: the configured one, or `/v2x/<id>/odom`.
    pub fn pose_topic(&self) -> String {
        self.pose_topic.clone().unwrap_or_else(|| format!("/v2x/{}/odom", self.id))
    }
}

fn default_pose_type() -> PoseType {
    PoseType::Odometry
}

/// Settings of the external vehicles.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ExternalConfig {
    /// Wait this long for each external vehicle's first pose before the run starts,
    /// then end with an error naming it [s].
    pub first_pose_timeout_s: f64,
    /// A pose older than this is stale: logged and counted [s].
    pub stale_after_s: f64,
    /// External inputs (poses, payloads) take effect at multiples of this simulated
    /// interval (the instants are recorded, so a run replays exactly) [ms].
    pub poll_interval_ms: f64,
    /// Largest payload accepted on `/v2x/<id>/tx` [bytes].
    pub max_payload_bytes: u32,
    /// Payloads waiting for the MAC per vehicle, besides the one it is sending; more are
    /// dropped and counted [frames].
    pub max_queued_payloads: u32,
    /// A pose whose velocity (an Odometry's twist) is faster than this is implausible:
    /// dropped and counted [m/s].
    pub max_speed_mps: f64,
    /// A pose further from the last pose accepted than `max_speed_mps` times the
    /// difference of their stamps plus this is implausible: dropped and counted. It is
    /// the allowance for a localisation correction [m].
    pub max_jump_m: f64,
    /// `udp_msgs/UdpPacket` on `/v2x/<id>/udp/rx` and `/udp/tx` carries the BTP header
    /// before the message (etsi_its_messages' conversion node: `has_btp_destination_port`),
    /// or the UPER message alone. Left out of a written scenario when true.
    #[serde(skip_serializing_if = "is_true")]
    pub udp_btp_header: bool,
}

impl Default for ExternalConfig {
    fn default() -> Self {
        ExternalConfig {
            first_pose_timeout_s: 30.0,
            stale_after_s: 1.0,
            poll_interval_ms: 10.0,
            max_payload_bytes: 1500,
            max_queued_payloads: 16,
            max_speed_mps: 70.0,
            max_jump_m: 10.0,
            udp_btp_header: true,
        }
    }
}

impl ExternalConfig {
    pub(super) fn validate(&self) -> Result<(), ConfigError> {
        let x = self;
        within("external.first_pose_timeout_s", x.first_pose_timeout_s, 0.1, 3600.0)?;
        within("external.stale_after_s", x.stale_after_s, 0.01, 3600.0)?;
        within("external.poll_interval_ms", x.poll_interval_ms, 1.0, 1000.0)?;
        within_u("external.max_payload_bytes", x.max_payload_bytes, 1, MAX_AIR_BYTES)?;
        within_u("external.max_queued_payloads", x.max_queued_payloads, 1, 10_000)?;
        // The channel refuses a velocity over 200 m/s.
        within("external.max_speed_mps", x.max_speed_mps, 1.0, 200.0)?;
        within("external.max_jump_m", x.max_jump_m, 0.0, 10_000.0)?;

        Ok(())
    }
}

/// A ROS name segment: a letter, then letters, digits and single underscores.
pub fn valid_ros_name(s: &str) -> bool {
    let mut chars = s.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic())
        && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !s.contains("__")
        && !s.ends_with('_')
        && s.len() <= 64
}

/// Why `topic` cannot be vehicle `id`'s pose topic: a topic of the emulator's own
/// protocol or of ROS 2 itself. Under `/v2x/` only `/v2x/<id>/odom` is a pose topic.
fn protocol_topic(topic: &str, id: &str) -> Option<&'static str> {
    const ROS: [&str; 5] = ["/clock", "/rosout", "/parameter_events", "/tf", "/tf_static"];
    if ROS.contains(&topic) {
        return Some("a topic of ROS 2 itself (/clock, /rosout, /parameter_events, /tf, /tf_static)");
    }
    if (topic == "/v2x" || topic.starts_with("/v2x/")) && topic != format!("/v2x/{id}/odom") {
        return Some(
            "a topic under /v2x/ belongs to the emulator's protocol; the only pose topic there is /v2x/<id>/odom (the default)",
        );
    }
    None
}

/// Names the emulator gives its own nodes.
fn reserved_name(s: &str) -> bool {
    let numbered =
        |prefix: &str| s.strip_prefix(prefix).is_some_and(|n| !n.is_empty() && n.chars().all(|c| c.is_ascii_digit()));
    s == "channel" || numbered("veh_") || numbered("rsu_") || numbered("nodes_")
}

#[allow(clippy::trivially_copy_pass_by_ref)] // serde's skip_serializing_if passes a reference
fn is_true(b: &bool) -> bool {
    *b
}
