//! The scenario file: every parameter of the model, with the paper's defaults.
//!
//! A TOML file is read into [`Config`] (unknown keys and wrong types are rejected by
//! serde, with the key's path), then [`Config::validate`] checks every range and names
//! the field and its allowed range. Defaults are the paper's Table I; where the paper
//! is silent the default is a decision documented in `README.md` ("Model decisions").

use serde::{Deserialize, Serialize};

/// An error in a scenario: the key (as a dotted path) and what is wrong with it.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The file could not be read.
    #[error("cannot read config {path}: {why}")]
    Io {
        /// The file.
        path: String,
        /// Why.
        why: String,
    },
    /// Not TOML, an unknown key, or a value of the wrong type.
    #[error("config {origin}: key `{key}`: {message}")]
    Parse {
        /// The file or "built-in".
        origin: String,
        /// The dotted key path serde reached.
        key: String,
        /// The parser's message.
        message: String,
    },
    /// Not TOML or a value that fits no type, where the parser knows the line but not
    /// the key.
    #[error("config {origin}, line {line} (`{source_line}`): {message}")]
    ParseAt {
        /// The file or "built-in".
        origin: String,
        /// The line [1-based].
        line: usize,
        /// That line's text (trimmed, at most 80 characters).
        source_line: String,
        /// The parser's message.
        message: String,
    },
    /// A value outside its allowed range or inconsistent with another one.
    #[error("config key `{key}` = {value}: {allowed}")]
    Range {
        /// The dotted key path.
        key: String,
        /// The offending value.
        value: String,
        /// What is allowed.
        allowed: String,
    },
}

fn range_err(key: &str, value: impl std::fmt::Display, allowed: impl Into<String>) -> ConfigError {
    ConfigError::Range { key: key.to_string(), value: value.to_string(), allowed: allowed.into() }
}

fn pos(key: &str, v: f64) -> Result<(), ConfigError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(range_err(key, v, "must be a finite number > 0"))
    }
}
fn within(key: &str, v: f64, lo: f64, hi: f64) -> Result<(), ConfigError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(range_err(key, v, format!("allowed range is [{lo}, {hi}]")))
    }
}
fn within_u(key: &str, v: u32, lo: u32, hi: u32) -> Result<(), ConfigError> {
    if v >= lo && v <= hi {
        Ok(())
    } else {
        Err(range_err(key, v, format!("allowed range is [{lo}, {hi}]")))
    }
}

/// The whole scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Config {
    /// Master seed: every random stream of the run is derived from it.
    pub seed: u64,
    /// Simulated duration [s].
    pub duration_s: f64,
    /// Beacons generated before this time are not evaluated [s].
    pub warmup_s: f64,
    /// Area and street grid.
    pub area: AreaConfig,
    /// Vehicles, their mobility and radio.
    pub vehicles: VehicleConfig,
    /// Roadside units.
    pub rsus: RsuConfig,
    /// Switches for each mechanism of the adaptive MAC.
    pub mechanisms: Mechanisms,
    /// Physical layer.
    pub phy: PhyConfig,
    /// Path loss, LOS state and shadowing.
    pub propagation: PropagationConfig,
    /// CSMA/CA and the adaptive MAC.
    pub mac: MacConfig,
    /// RSU relaying.
    pub relay: RelayConfig,
    /// How vehicles set their beacon rate: `game` (the paper's), `dcc-reactive` or
    /// `dcc-adaptive` (ETSI TS 102 687), `fixed`. Unset: `game`, or `fixed` with
    /// `mechanisms.rate_game = false`.
    pub rate_policy: Option<RatePolicyName>,
    /// Vehicle beacon-rate game.
    pub rate_game: RateGameConfig,
    /// ETSI decentralized congestion control (the `dcc-*` rate policies).
    pub dcc: DccConfig,
    /// RSU transmit-power game.
    pub power_game: PowerGameConfig,
    /// What is measured and how.
    pub metrics: MetricsConfig,
    /// External vehicles' settings.
    pub external: ExternalConfig,
}

/// Circle and Manhattan grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AreaConfig {
    /// Radius of the circular area, centred on the origin [m].
    pub radius_m: f64,
    /// Spacing of the street grid: streets at x = k·g and y = k·g [m].
    pub grid_spacing_m: f64,
}

/// How vehicles move.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum MobilityModel {
    /// Manhattan grid inside the circle, random turns, boundary reflection.
    Manhattan,
    /// Fixed explicit positions (`vehicles.positions`), zero velocity.
    Static,
    /// Not a model of the emulated vehicles: external vehicles are listed in
    /// `[[vehicles.external]]` (refused with a pointer there).
    External,
}

/// A list of `[x_m, y_m]` points: exactly two numbers each (a third, say a height,
/// is refused rather than dropped).
fn xy_list<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<[f64; 2]>, D::Error> {
    let raw: Vec<Vec<f64>> = Deserialize::deserialize(d)?;
    raw.into_iter()
        .enumerate()
        .map(|(i, p)| match p[..] {
            [x, y] => Ok([x, y]),
            _ => Err(serde::de::Error::custom(format!(
                "position {i} has {} numbers: each position is [x_m, y_m]",
                p.len()
            ))),
        })
        .collect()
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
    #[serde(deserialize_with = "xy_list")]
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
}

/// Upper bound of a frame's size on air [bytes].
pub const MAX_AIR_BYTES: u32 = 65_535;

/// The message type of an external vehicle's pose topic.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum PoseType {
    /// `nav_msgs/msg/Odometry` (Autoware's `/localization/kinematic_state`, Nav2's
    /// `/odom`): pose and twist.
    #[serde(rename = "nav_msgs/Odometry")]
    Odometry,
    /// `geometry_msgs/msg/PoseStamped`: the velocity is taken from successive poses.
    #[serde(rename = "geometry_msgs/PoseStamped")]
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
}

fn default_pose_type() -> PoseType {
    PoseType::Odometry
}

impl ExternalVehicle {
    /// The pose topic: the configured one, or `/v2x/<id>/odom`.
    pub fn pose_topic(&self) -> String {
        self.pose_topic.clone().unwrap_or_else(|| format!("/v2x/{}/odom", self.id))
    }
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
}

impl Default for ExternalConfig {
    fn default() -> Self {
        ExternalConfig {
            first_pose_timeout_s: 30.0,
            stale_after_s: 1.0,
            poll_interval_ms: 10.0,
            max_payload_bytes: 1500,
            max_queued_payloads: 16,
        }
    }
}

/// Roadside units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RsuConfig {
    /// Number of RSUs (placed at the intersections nearest (±R/2, ±R/2) when 4 and no
    /// explicit positions are given).
    pub count: u32,
    /// Explicit positions, one `[x_m, y_m]` per RSU [m]; empty means the default placement.
    #[serde(deserialize_with = "xy_list")]
    pub positions: Vec<[f64; 2]>,
    /// How an RSU picks the contention window of its relays: `adaptive` (the
    /// density-aware rule of vehicles, from the RSU's own N_est; revised decision) or
    /// `fixed` (`rsus.cw`).
    pub cw_mode: RsuCwMode,
    /// Contention window of RSU relays with `cw_mode = "fixed"` [slots].
    pub cw: u32,
}

/// How RSUs choose the contention window of their relays.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RsuCwMode {
    /// CW_min' from the RSU's own N_est, the same rule as vehicles (model.md § 4, revised).
    Adaptive,
    /// A fixed CW (`rsus.cw`); with 15 the RSUs relay a beacon in lock-step.
    Fixed,
}

/// The carrier-sense (CCA) rule of every node's radio.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CarrierSense {
    /// Busy while the receiver is locked on a frame (it detected the preamble: received
    /// power at or above N_f + SNR_th) or while the summed power is at or above
    /// `phy.ed_threshold_dbm` (energy detect), as 802.11 radios, ns-3 and Veins do.
    ReceiverBusy,
    /// Busy only while the summed received power is at or above `phy.cca_threshold_dbm`
    /// (the first version's rule; a hidden-terminal stress case).
    Energy,
}

/// How the shadowing and LOS state of a link evolve between frames.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Shadowing {
    /// A fresh LOS draw and shadowing draw per link and frame (the paper's literal reading).
    Iid,
    /// Per link, shadowing is a first-order autoregressive process in the distance its
    /// two ends have moved (correlation exp(−Δd/d_corr)), and the LOS state is redrawn
    /// with probability 1 − exp(−Δd/d_corr).
    Correlated,
}

/// When vehicles run the beacon-rate game.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum GameClock {
    /// Each vehicle on its own clock, offset by a uniform phase in [0, interval)
    /// (revised decision).
    PerVehicle,
    /// Every vehicle at t = k·interval (the first version; phases collapse on a switch).
    Aligned,
}

/// Where the next beacon goes after the rate game changes the rate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RateChange {
    /// At a uniformly random instant within the new interval after the decision
    /// (revised decision).
    Redraw,
    /// One new interval after the last beacon (the first version).
    KeepPhase,
    /// The time left to the next beacon scaled by new interval / old interval: each
    /// vehicle keeps its phase as a fraction of its interval (for policies that change
    /// the rate often and by small steps, such as LIMERIC).
    Rescale,
}

/// Switches for each mechanism; all on is the paper's adaptive MAC.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Mechanisms {
    /// Density-aware CW (off: CW = `mac.cw_min_base`).
    pub adaptive_cw: bool,
    /// Implicit ACK and retransmission (off: each beacon is sent once).
    pub retransmissions: bool,
    /// RSUs relay vehicle beacons.
    pub rsu_relaying: bool,
    /// Beacon-rate game (off: fixed `rate_game.initial_rate_hz`).
    pub rate_game: bool,
    /// RSU power game (off: fixed `power_game.default_power_dbm`).
    pub power_game: bool,
}

/// Physical layer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PhyConfig {
    /// Beacon size [bytes].
    pub beacon_bytes: u32,
    /// Data rate [bit/s].
    pub data_rate_bps: f64,
    /// PHY header overhead [µs].
    pub phy_overhead_us: f64,
    /// Noise bandwidth [Hz].
    pub bandwidth_hz: f64,
    /// Thermal noise density [dBm/Hz].
    pub noise_density_dbm_hz: f64,
    /// Receiver noise figure [dB].
    pub noise_figure_db: f64,
    /// SNR threshold [dB].
    pub snr_threshold_db: f64,
    /// SINR threshold [dB] (the paper's comparison runs use 3.8).
    pub sinr_threshold_db: f64,
    /// Carrier-sense rule: `receiver-busy` (preamble detection or energy detect) or
    /// `energy` (summed power only, at `cca_threshold_dbm`).
    pub carrier_sense: CarrierSense,
    /// Energy-detect threshold of the `receiver-busy` rule [dBm].
    pub ed_threshold_dbm: f64,
    /// Threshold of the `energy` rule on the summed received power [dBm].
    pub cca_threshold_dbm: f64,
    /// Frame capture: a frame that starts within `capture_window_us` of the frame the
    /// receiver is locked on, and is stronger by `capture_margin_db`, takes the receiver.
    pub capture: bool,
    /// Capture window after the start of the locked frame (the preamble time) [µs].
    pub capture_window_us: f64,
    /// How much stronger the later frame must be to capture the receiver [dB].
    pub capture_margin_db: f64,
}

/// How the LOS state of a link is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum LosModel {
    /// 3GPP TR 37.885 urban V2V: P_LOS(d) = min(1, a·exp(−b·d)).
    Tr37885,
    /// Every link LOS.
    AlwaysLos,
    /// Every link NLOS.
    AlwaysNlos,
    /// LOS iff both ends are on the same street line.
    SameStreet,
}

/// Log-distance path loss with LOS/NLOS states.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PropagationConfig {
    /// Path loss at the reference distance [dB].
    pub pl_d0_db: f64,
    /// Reference distance; shorter distances are clamped to it [m].
    pub d0_m: f64,
    /// LOS path-loss exponent.
    pub los_exponent: f64,
    /// LOS shadowing standard deviation [dB] (0 = deterministic).
    pub los_sigma_db: f64,
    /// NLOS path-loss exponent.
    pub nlos_exponent: f64,
    /// NLOS shadowing standard deviation [dB] (0 = deterministic).
    pub nlos_sigma_db: f64,
    /// LOS model.
    pub los_model: LosModel,
    /// `a` of the TR 37.885 curve.
    pub tr37885_a: f64,
    /// `b` of the TR 37.885 curve [1/m].
    pub tr37885_b_per_m: f64,
    /// `iid` (fresh LOS and shadowing draws per link and frame) or `correlated`.
    pub shadowing: Shadowing,
    /// Decorrelation distance of the `correlated` mode (TR 37.885 urban: 10 m) [m].
    pub decorrelation_m: f64,
}

/// Which MAC the vehicles use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum MacKind {
    /// CSMA/CA (802.11p), with the paper's adaptive mechanisms.
    Csma,
    /// LTE-V2X sidelink mode 4: sensing-based semi-persistent scheduling (`[mac.sps]`).
    Cv2xSps,
}

/// LTE-V2X mode 4, sensing-based semi-persistent scheduling (TS 36.213 § 14.1.1.6,
/// TS 36.321 § 5.14.1.1). Time in 1 ms subframes; a 10 MHz channel of 50 resource blocks
/// (RB) in subchannels. Defaults: TR 37.885's 10 MHz configuration and the values of
/// LTEV2Vsim/WiLabV2Xsim (Bazzi et al.) where 3GPP leaves a range.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SpsConfig {
    /// Subchannels in the channel.
    pub subchannels: u32,
    /// RBs per subchannel (180 kHz each).
    pub rbs_per_subchannel: u32,
    /// RBs of the first subchannel of a transmission taken by its SCI (control).
    pub sci_rbs: u32,
    /// Payload bits one RB carries in a subframe at the MCS used (144: QPSK at a code
    /// rate of about 2/3 on the 108 data resource elements of an RB) [bits].
    pub bits_per_rb: u32,
    /// Selection window start T1 after the packet's subframe [ms].
    pub t1_ms: u32,
    /// Selection window end T2; at most the reservation interval minus 1 ms (a resource
    /// where the next beacon arrives would carry that one instead) [ms].
    pub t2_ms: u32,
    /// Sensing window [ms].
    pub sensing_window_ms: u32,
    /// Initial PSSCH-RSRP threshold for excluding resources others reserved (per
    /// resource element, TS 36.214) [dBm].
    pub rsrp_threshold_dbm: f64,
    /// Threshold increase while fewer than `min_candidate_fraction` remain [dB].
    pub rsrp_step_db: f64,
    /// Share of the candidates that must remain after exclusion, and the share of the
    /// lowest-RSSI candidates the choice is made among.
    pub min_candidate_fraction: f64,
    /// Probability of keeping the resource when the reselection counter expires.
    pub p_keep: f64,
    /// Reselection counter range for a 100 ms (or longer) reservation interval,
    /// uniform in [min, max]; shorter intervals scale it by 100 ms / interval.
    pub reselection_min: u32,
    /// See `reselection_min`.
    pub reselection_max: u32,
    /// SINR at which a transmission's SCI (2 RBs, QPSK, low rate) is decoded [dB].
    pub sci_sinr_threshold_db: f64,
}

/// CSMA/CA parameters, and the MAC choice.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MacConfig {
    /// `csma` (802.11p with the paper's mechanisms) or `cv2x-sps` (LTE-V2X mode 4).
    pub kind: MacKind,
    /// LTE-V2X SPS parameters (with `kind = "cv2x-sps"`).
    pub sps: SpsConfig,
    /// Slot time [µs].
    pub slot_us: f64,
    /// Arbitration inter-frame space: SIFS 32 µs + AIFSN 2 × slot [µs].
    pub aifs_us: f64,
    /// Base minimum contention window [slots].
    pub cw_min_base: u32,
    /// Maximum contention window [slots].
    pub cw_max: u32,
    /// Retransmissions of a beacon without implicit ACK.
    pub max_retransmissions: u32,
    /// Density divisor k_N1 of the CW rule.
    pub k_n1: f64,
    /// CW step k_N2 of the CW rule [slots].
    pub k_n2: u32,
    /// Window of the density estimate N_est [s].
    pub n_est_window_s: f64,
    /// Time after the end of a transmission to wait for an implicit ACK [ms].
    pub implicit_ack_timeout_ms: f64,
    /// Allow access without backoff after AIFS idle (802.11); default: always draw.
    pub immediate_access: bool,
}

/// RSU relaying.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RelayConfig {
    /// Capacity of the forwarding queue (oldest dropped first) [frames].
    pub queue_capacity: u32,
    /// A queued relay older than this is dropped [ms].
    pub max_age_ms: f64,
    /// Cancel a queued relay when another RSU is overheard relaying the same beacon.
    pub suppress_duplicates: bool,
    /// Relay a retransmission of a beacon already relayed again (once per
    /// retransmission), as 802.11 receivers re-acknowledge duplicates (revised decision).
    pub reack_duplicates: bool,
}

/// The beacon-rate game (paper Algorithm 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RateGameConfig {
    /// Candidate rates [Hz].
    pub rates_hz: Vec<f64>,
    /// Starting rate, and the fixed rate when the game is off [Hz].
    pub initial_rate_hz: f64,
    /// Freshness weight w_f.
    pub w_f: f64,
    /// Congestion weight w_c.
    pub w_c: f64,
    /// Reference density N_scale [nodes].
    pub n_scale: f64,
    /// Exponent of the density factor.
    pub exponent: f64,
    /// Update interval [s].
    pub update_interval_s: f64,
    /// `per-vehicle` game clocks with a random phase, or `aligned` (t = k·interval).
    pub clock: GameClock,
    /// After a rate change, `redraw` the next beacon within the new interval, or
    /// `keep-phase` (one new interval after the last beacon).
    pub on_rate_change: RateChange,
}

/// A vehicle beacon-rate policy.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RatePolicyName {
    /// The paper's beacon-rate game (`[rate_game]`).
    Game,
    /// ETSI TS 102 687 reactive DCC: a state machine over the measured CBR (`[dcc.reactive]`).
    DccReactive,
    /// ETSI TS 102 687 adaptive DCC, LIMERIC (`[dcc.adaptive]`).
    DccAdaptive,
    /// A fixed rate, `rate_game.initial_rate_hz`.
    Fixed,
}

impl RatePolicyName {
    /// Every policy.
    pub const ALL: [RatePolicyName; 4] =
        [RatePolicyName::Game, RatePolicyName::DccReactive, RatePolicyName::DccAdaptive, RatePolicyName::Fixed];

    /// The policy of a name in the scenario file.
    pub fn parse(name: &str) -> Option<RatePolicyName> {
        RatePolicyName::ALL.into_iter().find(|p| p.as_str() == name)
    }

    /// The name in the scenario file.
    pub fn as_str(self) -> &'static str {
        match self {
            RatePolicyName::Game => "game",
            RatePolicyName::DccReactive => "dcc-reactive",
            RatePolicyName::DccAdaptive => "dcc-adaptive",
            RatePolicyName::Fixed => "fixed",
        }
    }

    /// Whether the policy needs the CBR each vehicle measures (the channel then sends it).
    pub fn needs_cbr(self) -> bool {
        matches!(self, RatePolicyName::DccReactive | RatePolicyName::DccAdaptive)
    }
}

/// ETSI decentralized congestion control (TS 102 687 V1.2.1) as beacon-rate policies.
/// The CBR is each vehicle's own, measured by its radio front-end in the channel with the
/// ETSI meter (own transmissions, or summed power ≥ `metrics.cbr_threshold_dbm`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DccConfig {
    /// CBR measurement period T_CBR: the channel reports each vehicle's CBR of every
    /// such window at its end [ms].
    pub cbr_interval_ms: f64,
    /// Lowest beacon rate, whatever DCC permits (CAM generation, EN 302 637-2:
    /// T_GenCamMax = 1 s) [Hz].
    pub min_rate_hz: f64,
    /// Highest beacon rate, whatever DCC permits (CAM generation: T_GenCamMin =
    /// 100 ms) [Hz].
    pub max_rate_hz: f64,
    /// Where the next beacon goes when DCC changes the rate: `rescale` (the time left
    /// to it scaled by new/old interval, so each vehicle keeps its phase), `redraw`,
    /// or `keep-phase`.
    pub on_rate_change: RateChange,
    /// The reactive state machine.
    pub reactive: DccReactiveConfig,
    /// LIMERIC.
    pub adaptive: DccAdaptiveConfig,
}

/// Reactive DCC (TS 102 687 V1.2.1 § 5.3, Annex A Table A.2, T_on ≤ 0.5 ms: a default
/// beacon is 0.42 ms on air). States Relaxed, Active 1…, Restrictive; evaluated every
/// T_CBR on the mean of the last two CBR measurements; one state up or down at a time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DccReactiveConfig {
    /// CBR at which each state above Relaxed begins, increasing, in (0, 1): one fewer
    /// than `packet_interval_ms`.
    pub cbr_thresholds: Vec<f64>,
    /// T_off of each state, Relaxed first: the beacon interval, bounded by
    /// `dcc.min_rate_hz` and `dcc.max_rate_hz` [ms].
    pub packet_interval_ms: Vec<f64>,
}

/// Adaptive DCC, LIMERIC (TS 102 687 V1.2.1 § 5.4, Table 3): every `update_interval_ms`,
/// δ ← (1 − α)·δ + clamp(β·(CBR_target − CBR), g_minus_max, g_plus_max), δ clamped to
/// [δ_min, δ_max]; CBR = ½·(previous CBR) + ½·(mean of the last two measurements). The
/// beacon rate is δ / T_on (T_on the beacon's airtime).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DccAdaptiveConfig {
    /// α.
    pub alpha: f64,
    /// β.
    pub beta: f64,
    /// CBR_target.
    pub cbr_target: f64,
    /// δ_min, the lowest permitted duty cycle.
    pub delta_min: f64,
    /// δ_max, the highest permitted duty cycle.
    pub delta_max: f64,
    /// G⁺_max, the largest step up of δ.
    pub g_plus_max: f64,
    /// G⁻_max, the largest step down of δ (negative).
    pub g_minus_max: f64,
    /// Update interval (2·T_CBR in the standard) [ms].
    pub update_interval_ms: f64,
}

/// The RSU power game.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PowerGameConfig {
    /// Candidate powers [dBm].
    pub levels_dbm: Vec<f64>,
    /// Initial RSU power [dBm].
    pub initial_power_dbm: f64,
    /// Reference power P_def, and the fixed power when the game is off [dBm].
    pub default_power_dbm: f64,
    /// Queue weight w_q.
    pub w_q: f64,
    /// Power cost weight w_p.
    pub w_p: f64,
    /// Update interval [s].
    pub update_interval_s: f64,
}

/// Metrics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MetricsConfig {
    /// A pair (beacon, receiver) counts as delivered if decoded within this time [s].
    pub deadline_s: f64,
    /// The awareness-range BLR counts only receivers within this distance of the sender
    /// at generation; 0 = unlimited (then it equals the area-wide BLR) [m].
    pub awareness_range_m: f64,
    /// PRR within a latency budget: pairs delivered within this delay [ms].
    pub latency_budget_ms: f64,
    /// Channel busy ratio window [ms].
    pub cbr_window_ms: f64,
    /// CBR threshold on the summed received power, whatever the MAC's carrier-sense
    /// rule (ETSI: −85 dBm) [dBm].
    pub cbr_threshold_dbm: f64,
    /// PRR distance bin [m].
    pub prr_bin_m: f64,
    /// Interval of the per-node state reports (time series) [ms].
    pub state_interval_ms: f64,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            seed: 1,
            duration_s: 60.0,
            warmup_s: 0.0,
            area: AreaConfig::default(),
            vehicles: VehicleConfig::default(),
            rsus: RsuConfig::default(),
            mechanisms: Mechanisms::default(),
            phy: PhyConfig::default(),
            propagation: PropagationConfig::default(),
            mac: MacConfig::default(),
            relay: RelayConfig::default(),
            rate_policy: None,
            rate_game: RateGameConfig::default(),
            dcc: DccConfig::default(),
            power_game: PowerGameConfig::default(),
            metrics: MetricsConfig::default(),
            external: ExternalConfig::default(),
        }
    }
}

impl Default for AreaConfig {
    fn default() -> Self {
        AreaConfig { radius_m: 250.0, grid_spacing_m: 60.0 }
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
        }
    }
}

impl Default for RsuConfig {
    fn default() -> Self {
        RsuConfig { count: 4, positions: Vec::new(), cw_mode: RsuCwMode::Adaptive, cw: 15 }
    }
}

impl Default for Mechanisms {
    fn default() -> Self {
        Mechanisms { adaptive_cw: true, retransmissions: true, rsu_relaying: true, rate_game: true, power_game: true }
    }
}

impl Mechanisms {
    /// Every mechanism off: plain 802.11p broadcast.
    pub const NONE: Mechanisms = Mechanisms {
        adaptive_cw: false,
        retransmissions: false,
        rsu_relaying: false,
        rate_game: false,
        power_game: false,
    };
}

impl Default for PhyConfig {
    fn default() -> Self {
        PhyConfig {
            beacon_bytes: 300,
            data_rate_bps: 6e6,
            phy_overhead_us: 20.0,
            bandwidth_hz: 1.08e6,
            noise_density_dbm_hz: -174.0,
            noise_figure_db: 5.0,
            snr_threshold_db: 3.3,
            sinr_threshold_db: 5.0,
            carrier_sense: CarrierSense::ReceiverBusy,
            ed_threshold_dbm: -65.0,
            cca_threshold_dbm: -85.0,
            capture: false,
            capture_window_us: 32.0,
            capture_margin_db: 5.0,
        }
    }
}

impl Default for PropagationConfig {
    fn default() -> Self {
        PropagationConfig {
            pl_d0_db: 47.85,
            d0_m: 1.0,
            los_exponent: 1.9,
            los_sigma_db: 2.0,
            nlos_exponent: 2.5,
            nlos_sigma_db: 4.0,
            los_model: LosModel::Tr37885,
            tr37885_a: 1.05,
            tr37885_b_per_m: 0.0114,
            shadowing: Shadowing::Iid,
            decorrelation_m: 10.0,
        }
    }
}

impl SpsConfig {
    /// Subchannels a transmission of `bytes` needs: its bits and a 24-bit CRC on the
    /// data RBs of `L` adjacent subchannels (the SCI takes `sci_rbs` of the first).
    pub fn subchannels_for(&self, bytes: u32) -> u32 {
        let bits = bytes as u64 * 8 + 24;
        let per = self.bits_per_rb.max(1) as u64;
        let rbs = bits.div_ceil(per) + self.sci_rbs as u64;
        rbs.div_ceil(self.rbs_per_subchannel.max(1) as u64).max(1) as u32
    }

    /// The resource reservation interval of a beacon rate, if the rate has one: 20 ms,
    /// 50 ms, or k·100 ms for k in 1..=10 (TS 36.331 `sl-RestrictResourceReservationPeriod`) [ms].
    pub fn rri_ms(rate_hz: f64) -> Option<u32> {
        let ms = 1000.0 / rate_hz;
        let r = ms.round();
        let ok =
            (ms - r).abs() < 1e-9 && (r == 20.0 || r == 50.0 || ((100.0..=1000.0).contains(&r) && r % 100.0 == 0.0));
        ok.then_some(r as u32)
    }

    /// The reselection counter range for a reservation interval: [min, max] for 100 ms
    /// and longer, scaled by 100 ms / interval below (TS 36.321 § 5.14.1.1).
    pub fn counter_range(&self, rri_ms: u32) -> (u32, u32) {
        let k = (100 / rri_ms.max(1)).max(1);
        (self.reselection_min * k, self.reselection_max * k)
    }
}

impl Default for SpsConfig {
    fn default() -> Self {
        SpsConfig {
            subchannels: 5,
            rbs_per_subchannel: 10,
            sci_rbs: 2,
            bits_per_rb: 144,
            t1_ms: 1,
            t2_ms: 100,
            sensing_window_ms: 1000,
            rsrp_threshold_dbm: -110.0,
            rsrp_step_db: 3.0,
            min_candidate_fraction: 0.2,
            p_keep: 0.8,
            reselection_min: 5,
            reselection_max: 15,
            sci_sinr_threshold_db: 0.0,
        }
    }
}

impl Default for MacConfig {
    fn default() -> Self {
        MacConfig {
            kind: MacKind::Csma,
            sps: SpsConfig::default(),
            slot_us: 10.0,
            aifs_us: 52.0,
            cw_min_base: 15,
            cw_max: 1023,
            max_retransmissions: 3,
            k_n1: 2.5,
            k_n2: 3,
            n_est_window_s: 1.0,
            implicit_ack_timeout_ms: 50.0,
            immediate_access: false,
        }
    }
}

impl Default for RelayConfig {
    fn default() -> Self {
        RelayConfig { queue_capacity: 100, max_age_ms: 500.0, suppress_duplicates: true, reack_duplicates: true }
    }
}

impl Default for RateGameConfig {
    fn default() -> Self {
        RateGameConfig {
            rates_hz: vec![2.0, 5.0, 10.0],
            initial_rate_hz: 10.0,
            w_f: 1.0,
            w_c: 0.2,
            n_scale: 15.0,
            exponent: 1.5,
            update_interval_s: 1.0,
            clock: GameClock::PerVehicle,
            on_rate_change: RateChange::Redraw,
        }
    }
}

impl Default for DccConfig {
    fn default() -> Self {
        DccConfig {
            cbr_interval_ms: 100.0,
            min_rate_hz: 1.0,
            max_rate_hz: 10.0,
            on_rate_change: RateChange::Rescale,
            reactive: DccReactiveConfig::default(),
            adaptive: DccAdaptiveConfig::default(),
        }
    }
}

impl Default for DccReactiveConfig {
    fn default() -> Self {
        DccReactiveConfig {
            cbr_thresholds: vec![0.30, 0.40, 0.50, 0.65],
            packet_interval_ms: vec![50.0, 100.0, 200.0, 250.0, 1000.0],
        }
    }
}

impl Default for DccAdaptiveConfig {
    fn default() -> Self {
        DccAdaptiveConfig {
            alpha: 0.016,
            beta: 0.0012,
            cbr_target: 0.68,
            delta_min: 0.0006,
            delta_max: 0.03,
            g_plus_max: 0.0005,
            g_minus_max: -0.00025,
            update_interval_ms: 200.0,
        }
    }
}

impl Default for PowerGameConfig {
    fn default() -> Self {
        PowerGameConfig {
            levels_dbm: vec![18.0, 21.0, 23.0, 25.0, 27.0],
            initial_power_dbm: 23.0,
            default_power_dbm: 23.0,
            w_q: 1.0,
            w_p: 0.5,
            update_interval_s: 0.5,
        }
    }
}

impl Default for MetricsConfig {
    fn default() -> Self {
        MetricsConfig {
            deadline_s: 1.0,
            awareness_range_m: 250.0,
            latency_budget_ms: 100.0,
            cbr_window_ms: 100.0,
            cbr_threshold_dbm: -85.0,
            prr_bin_m: 10.0,
            state_interval_ms: 100.0,
        }
    }
}

/// Largest scenario with `propagation.shadowing = "correlated"`: its link memory takes
/// 16 bytes per node pair (8 192 nodes: 537 MB).
pub const MAX_CORRELATED_NODES: u32 = 8192;

/// The shipped presets, by name.
pub const PRESETS: &[(&str, &str)] = &[
    ("paper-250m", include_str!("../../../../config/paper-250m.toml")),
    ("paper-500m", include_str!("../../../../config/paper-500m.toml")),
    ("paper-1000m", include_str!("../../../../config/paper-1000m.toml")),
    ("paper-eval-250m", include_str!("../../../../config/paper-eval-250m.toml")),
    ("paper-eval-500m", include_str!("../../../../config/paper-eval-500m.toml")),
    ("paper-eval-1000m", include_str!("../../../../config/paper-eval-1000m.toml")),
    ("realistic-80211p", include_str!("../../../../config/realistic-80211p.toml")),
    ("hidden-terminal-stress", include_str!("../../../../config/hidden-terminal-stress.toml")),
    ("baseline", include_str!("../../../../config/baseline.toml")),
    ("cv2x-sps", include_str!("../../../../config/cv2x-sps.toml")),
    ("first-version", include_str!("../../../../config/first-version.toml")),
    ("external-demo", include_str!("../../../../config/external-demo.toml")),
];

/// The serde path of a TOML error, or, when the parser failed before reaching a key
/// (a malformed value such as an integer too large), the line and its text.
pub fn toml_error(origin: &str, text: &str, e: serde_path_to_error::Error<toml::de::Error>) -> ConfigError {
    let key = e.path().to_string();
    let inner = e.into_inner();
    if key.is_empty() || key == "." {
        if let Some(span) = inner.span() {
            let start = span.start.min(text.len());
            let line = text.as_bytes()[..start].iter().filter(|&&b| b == b'\n').count() + 1;
            let src = text.lines().nth(line - 1).unwrap_or("").trim();
            return ConfigError::ParseAt {
                origin: origin.to_string(),
                line,
                source_line: src.chars().take(80).collect(),
                message: inner.message().trim().to_string(),
            };
        }
    }
    ConfigError::Parse { origin: origin.to_string(), key, message: inner.message().trim().to_string() }
}

impl Config {
    /// Parse TOML text; `origin` names the source in errors.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Config, ConfigError> {
        let de = toml::Deserializer::new(text);
        serde_path_to_error::deserialize(de).map_err(|e| toml_error(origin, text, e))
    }

    /// A shipped preset by name (see [`PRESETS`]).
    pub fn preset(name: &str) -> Option<Config> {
        PRESETS
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(n, text)| Config::from_toml_str(text, n).expect("shipped presets parse"))
    }

    /// Why a valid config would measure no (beacon, receiver) pair at all, if it would:
    /// fewer than 2 vehicles, or no beacon generated after the warm-up with its deadline
    /// inside the run. Such runs are allowed (a 1-vehicle relay study reads the frame
    /// counters), but `config --check` warns and `run` exits 3 with `blr` null.
    pub fn measures_nothing(&self) -> Option<String> {
        let vehicles = self.vehicles.count + self.vehicles.external.len() as u32;
        if vehicles < 2 {
            return Some(format!(
                "the beacon loss rate needs at least 2 vehicles (vehicles.count + external = {vehicles}): there is no (beacon, receiver) pair to measure"
            ));
        }
        if self.duration_s <= self.warmup_s + self.metrics.deadline_s {
            return Some(format!(
                "duration_s = {} does not exceed warmup_s + metrics.deadline_s = {} s: only beacons generated after the warm-up whose deadline falls inside the run are evaluated",
                self.duration_s,
                self.warmup_s + self.metrics.deadline_s
            ));
        }
        None
    }

    /// The vehicles' beacon-rate policy: `rate_policy`, else the game, or a fixed rate
    /// with `mechanisms.rate_game = false`.
    pub fn rate_policy(&self) -> RatePolicyName {
        match self.rate_policy {
            Some(p) => p,
            None if self.mechanisms.rate_game => RatePolicyName::Game,
            None => RatePolicyName::Fixed,
        }
    }

    fn validate_sps(&self) -> Result<(), ConfigError> {
        let s = &self.mac.sps;
        within_u("mac.sps.subchannels", s.subchannels, 1, 100)?;
        within_u("mac.sps.rbs_per_subchannel", s.rbs_per_subchannel, 1, 100)?;
        within_u("mac.sps.sci_rbs", s.sci_rbs, 0, s.rbs_per_subchannel - 1)?;
        within_u("mac.sps.bits_per_rb", s.bits_per_rb, 1, 10_000)?;
        within_u("mac.sps.t1_ms", s.t1_ms, 1, 4)?;
        within_u("mac.sps.t2_ms", s.t2_ms, s.t1_ms.max(20), 100)?;
        within_u("mac.sps.sensing_window_ms", s.sensing_window_ms, 100, 10_000)?;
        within("mac.sps.rsrp_threshold_dbm", s.rsrp_threshold_dbm, -150.0, 0.0)?;
        within("mac.sps.rsrp_step_db", s.rsrp_step_db, 0.1, 30.0)?;
        within("mac.sps.min_candidate_fraction", s.min_candidate_fraction, 0.01, 1.0)?;
        within("mac.sps.p_keep", s.p_keep, 0.0, 1.0)?;
        within_u("mac.sps.reselection_min", s.reselection_min, 1, 1000)?;
        within_u("mac.sps.reselection_max", s.reselection_max, s.reselection_min, 1000)?;
        within("mac.sps.sci_sinr_threshold_db", s.sci_sinr_threshold_db, -20.0, 60.0)?;
        if self.mac.kind != MacKind::Cv2xSps {
            return Ok(());
        }
        let need = s.subchannels_for(self.phy.beacon_bytes);
        if need > s.subchannels {
            return Err(range_err(
                "phy.beacon_bytes",
                self.phy.beacon_bytes,
                format!(
                    "needs {need} subchannels at mac.sps.bits_per_rb = {}, more than mac.sps.subchannels = {}",
                    s.bits_per_rb, s.subchannels
                ),
            ));
        }
        let m = &self.mechanisms;
        for (on, key) in [
            (m.adaptive_cw, "mechanisms.adaptive_cw"),
            (m.retransmissions, "mechanisms.retransmissions"),
            (m.rsu_relaying, "mechanisms.rsu_relaying"),
            (m.power_game, "mechanisms.power_game"),
        ] {
            if on {
                return Err(range_err(
                    key,
                    true,
                    "a mechanism of the paper's CSMA MAC (contention window, implicit ACKs, RSU relays and their power); with mac.kind = \"cv2x-sps\" set it to false",
                ));
            }
        }
        if !self.vehicles.external.is_empty() {
            return Err(range_err(
                "vehicles.external",
                format!("{} vehicles", self.vehicles.external.len()),
                "external stacks' payloads use CSMA access; mac.kind = \"cv2x-sps\" takes emulated vehicles only",
            ));
        }
        let policy = self.rate_policy();
        if policy.needs_cbr() {
            return Err(range_err(
                "rate_policy",
                format!("{:?}", policy.as_str()),
                "ETSI DCC gates ITS-G5 (CSMA) access; LTE-V2X's own congestion control is not modelled: use \"game\" or \"fixed\" with mac.kind = \"cv2x-sps\"",
            ));
        }
        let rg = &self.rate_game;
        let mut rates = vec![("rate_game.initial_rate_hz".to_string(), rg.initial_rate_hz)];
        if policy == RatePolicyName::Game {
            rates.extend(rg.rates_hz.iter().enumerate().map(|(i, &r)| (format!("rate_game.rates_hz[{i}]"), r)));
        }
        for (key, hz) in rates {
            if SpsConfig::rri_ms(hz).is_none() {
                return Err(range_err(
                    &key,
                    hz,
                    "with mac.kind = \"cv2x-sps\" a rate's interval must be a reservation interval: 20 ms, 50 ms or k·100 ms (50, 20, 10, 5, 2.5, 2, …, 1 Hz)",
                ));
            }
        }
        Ok(())
    }

    fn validate_dcc(&self) -> Result<(), ConfigError> {
        let d = &self.dcc;
        within("dcc.cbr_interval_ms", d.cbr_interval_ms, 1.0, 10_000.0)?;
        within("dcc.min_rate_hz", d.min_rate_hz, 0.01, 1000.0)?;
        within("dcc.max_rate_hz", d.max_rate_hz, d.min_rate_hz, 1000.0)?;
        let r = &d.reactive;
        if r.packet_interval_ms.is_empty() || r.packet_interval_ms.len() > 32 {
            return Err(range_err(
                "dcc.reactive.packet_interval_ms",
                format!("{} entries", r.packet_interval_ms.len()),
                "1 to 32 states, Relaxed first",
            ));
        }
        for (i, &ms) in r.packet_interval_ms.iter().enumerate() {
            within(&format!("dcc.reactive.packet_interval_ms[{i}]"), ms, 1.0, 100_000.0)?;
        }
        if r.cbr_thresholds.len() + 1 != r.packet_interval_ms.len() {
            return Err(range_err(
                "dcc.reactive.cbr_thresholds",
                format!("{} entries", r.cbr_thresholds.len()),
                format!(
                    "one fewer than dcc.reactive.packet_interval_ms ({} states): the CBR at which each state after Relaxed begins",
                    r.packet_interval_ms.len()
                ),
            ));
        }
        let mut prev = 0.0;
        for (i, &c) in r.cbr_thresholds.iter().enumerate() {
            let key = format!("dcc.reactive.cbr_thresholds[{i}]");
            within(&key, c, 0.0, 1.0)?;
            if c <= prev {
                return Err(range_err(&key, c, "thresholds increase strictly, each in (0, 1]"));
            }
            prev = c;
        }
        let a = &d.adaptive;
        within("dcc.adaptive.alpha", a.alpha, 0.0, 1.0)?;
        within("dcc.adaptive.beta", a.beta, 0.0, 1.0)?;
        within("dcc.adaptive.cbr_target", a.cbr_target, 0.0, 1.0)?;
        within("dcc.adaptive.delta_min", a.delta_min, 1e-6, 1.0)?;
        within("dcc.adaptive.delta_max", a.delta_max, a.delta_min, 1.0)?;
        within("dcc.adaptive.g_plus_max", a.g_plus_max, 0.0, 1.0)?;
        within("dcc.adaptive.g_minus_max", a.g_minus_max, -1.0, 0.0)?;
        within("dcc.adaptive.update_interval_ms", a.update_interval_ms, d.cbr_interval_ms, 100_000.0)?;
        Ok(())
    }

    /// Check every value against its allowed range; the first error names the key.
    pub fn validate(&self) -> Result<(), ConfigError> {
        within("duration_s", self.duration_s, 0.001, 1e6)?;
        within("warmup_s", self.warmup_s, 0.0, self.duration_s)?;
        within("metrics.deadline_s", self.metrics.deadline_s, 0.001, 3600.0)?;

        let a = &self.area;
        within("area.radius_m", a.radius_m, 1.0, 100_000.0)?;
        within("area.grid_spacing_m", a.grid_spacing_m, 1.0, 10_000.0)?;
        if a.grid_spacing_m > a.radius_m {
            return Err(range_err(
                "area.grid_spacing_m",
                a.grid_spacing_m,
                format!("must not exceed area.radius_m = {}", a.radius_m),
            ));
        }

        let v = &self.vehicles;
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
                check_positions("vehicles.positions", &v.positions, a.radius_m)?;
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
                    "the emulated vehicles move by \"manhattan\" or \"static\"; vehicles driven by a ROS 2 stack are listed in [[vehicles.external]], beside them",
                ))
            }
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
            within(&key("offset_x_m"), e.offset_x_m, -1e6, 1e6)?;
            within(&key("offset_y_m"), e.offset_y_m, -1e6, 1e6)?;
            within(&key("yaw_rad"), e.yaw_rad, -std::f64::consts::TAU, std::f64::consts::TAU)?;
        }
        within_u("vehicles.count + external", v.count + v.external.len() as u32, 0, 100_000)?;
        let x = &self.external;
        within("external.first_pose_timeout_s", x.first_pose_timeout_s, 0.1, 3600.0)?;
        within("external.stale_after_s", x.stale_after_s, 0.01, 3600.0)?;
        within("external.poll_interval_ms", x.poll_interval_ms, 1.0, 1000.0)?;
        within_u("external.max_payload_bytes", x.max_payload_bytes, 1, MAX_AIR_BYTES)?;
        within_u("external.max_queued_payloads", x.max_queued_payloads, 1, 10_000)?;

        // The MAC's windows first: the RSUs' fixed window is checked against cw_max.
        within_u("mac.cw_max", self.mac.cw_max, 1, 65_535)?;
        within_u("mac.cw_min_base", self.mac.cw_min_base, 0, self.mac.cw_max)?;

        let r = &self.rsus;
        within_u("rsus.count", r.count, 0, 10_000)?;
        if !r.positions.is_empty() {
            if r.positions.len() != r.count as usize {
                return Err(range_err(
                    "rsus.positions",
                    format!("{} entries", r.positions.len()),
                    format!("needs exactly rsus.count = {} positions, or none", r.count),
                ));
            }
            check_positions("rsus.positions", &r.positions, a.radius_m)?;
        } else if r.count != 4 && r.count != 0 {
            return Err(range_err(
                "rsus.positions",
                "none",
                format!("the default placement is for 4 RSUs; give {} explicit positions", r.count),
            ));
        }
        within_u("rsus.cw", r.cw, 0, self.mac.cw_max)?;

        let p = &self.phy;
        within_u("phy.beacon_bytes", p.beacon_bytes, 1, 65_535)?;
        within("phy.data_rate_bps", p.data_rate_bps, 1e3, 1e10)?;
        within("phy.phy_overhead_us", p.phy_overhead_us, 0.0, 10_000.0)?;
        within("phy.bandwidth_hz", p.bandwidth_hz, 1e3, 1e10)?;
        within("phy.noise_density_dbm_hz", p.noise_density_dbm_hz, -220.0, -100.0)?;
        within("phy.noise_figure_db", p.noise_figure_db, 0.0, 30.0)?;
        within("phy.snr_threshold_db", p.snr_threshold_db, -20.0, 60.0)?;
        within("phy.sinr_threshold_db", p.sinr_threshold_db, -20.0, 60.0)?;
        within("phy.ed_threshold_dbm", p.ed_threshold_dbm, -150.0, 0.0)?;
        within("phy.cca_threshold_dbm", p.cca_threshold_dbm, -150.0, 0.0)?;
        within("phy.capture_window_us", p.capture_window_us, 0.0, 10_000.0)?;
        within("phy.capture_margin_db", p.capture_margin_db, 0.0, 60.0)?;

        let g = &self.propagation;
        within("propagation.pl_d0_db", g.pl_d0_db, 0.0, 200.0)?;
        within("propagation.d0_m", g.d0_m, 0.001, 1000.0)?;
        within("propagation.los_exponent", g.los_exponent, 1.0, 8.0)?;
        within("propagation.nlos_exponent", g.nlos_exponent, 1.0, 8.0)?;
        within("propagation.los_sigma_db", g.los_sigma_db, 0.0, 30.0)?;
        within("propagation.nlos_sigma_db", g.nlos_sigma_db, 0.0, 30.0)?;
        within("propagation.tr37885_a", g.tr37885_a, 0.0, 10.0)?;
        within("propagation.tr37885_b_per_m", g.tr37885_b_per_m, 0.0, 1.0)?;
        within("propagation.decorrelation_m", g.decorrelation_m, 0.01, 100_000.0)?;

        let m = &self.mac;
        within("mac.slot_us", m.slot_us, 1.0, 1000.0)?;
        within("mac.aifs_us", m.aifs_us, 0.0, 10_000.0)?;
        within_u("mac.cw_max", m.cw_max, 1, 65_535)?;
        within_u("mac.cw_min_base", m.cw_min_base, 0, m.cw_max)?;
        within_u("mac.max_retransmissions", m.max_retransmissions, 0, 16)?;
        within("mac.k_n1", m.k_n1, 1e-6, 1e6)?;
        within_u("mac.k_n2", m.k_n2, 0, 65_535)?;
        within("mac.n_est_window_s", m.n_est_window_s, 0.001, 3600.0)?;
        within("mac.implicit_ack_timeout_ms", m.implicit_ack_timeout_ms, 0.01, 60_000.0)?;

        let rl = &self.relay;
        within_u("relay.queue_capacity", rl.queue_capacity, 1, 1_000_000)?;
        within("relay.max_age_ms", rl.max_age_ms, 0.01, 3_600_000.0)?;

        let rg = &self.rate_game;
        if rg.rates_hz.is_empty() {
            return Err(range_err("rate_game.rates_hz", "[]", "needs at least one rate"));
        }
        for (i, &hz) in rg.rates_hz.iter().enumerate() {
            within(&format!("rate_game.rates_hz[{i}]"), hz, 0.01, 1000.0)?;
        }
        within("rate_game.initial_rate_hz", rg.initial_rate_hz, 0.01, 1000.0)?;
        if self.mechanisms.rate_game && !rg.rates_hz.contains(&rg.initial_rate_hz) {
            return Err(range_err(
                "rate_game.initial_rate_hz",
                rg.initial_rate_hz,
                format!("must be one of rate_game.rates_hz = {:?} (the game's strategies)", rg.rates_hz),
            ));
        }
        within("rate_game.w_f", rg.w_f, -1e6, 1e6)?;
        within("rate_game.w_c", rg.w_c, -1e6, 1e6)?;
        pos("rate_game.n_scale", rg.n_scale)?;
        within("rate_game.exponent", rg.exponent, 0.0, 10.0)?;
        within("rate_game.update_interval_s", rg.update_interval_s, 0.001, 3600.0)?;
        if !self.mechanisms.rate_game && self.rate_policy.is_some_and(|p| p != RatePolicyName::Fixed) {
            return Err(range_err(
                "rate_policy",
                format!("{:?}", self.rate_policy.map_or("", |p| p.as_str())),
                "mechanisms.rate_game = false means a fixed rate: drop one of the two, or set rate_policy = \"fixed\"",
            ));
        }
        self.validate_dcc()?;
        self.validate_sps()?;

        let pg = &self.power_game;
        if pg.levels_dbm.is_empty() {
            return Err(range_err("power_game.levels_dbm", "[]", "needs at least one level"));
        }
        for (i, &dbm) in pg.levels_dbm.iter().enumerate() {
            within(&format!("power_game.levels_dbm[{i}]"), dbm, -30.0, 40.0)?;
        }
        within("power_game.initial_power_dbm", pg.initial_power_dbm, -30.0, 40.0)?;
        within("power_game.default_power_dbm", pg.default_power_dbm, -30.0, 40.0)?;
        within("power_game.w_q", pg.w_q, -1e6, 1e6)?;
        within("power_game.w_p", pg.w_p, -1e6, 1e6)?;
        within("power_game.update_interval_s", pg.update_interval_s, 0.001, 3600.0)?;

        let mt = &self.metrics;
        within("metrics.deadline_s", mt.deadline_s, 0.001, 3600.0)?;
        within("metrics.awareness_range_m", mt.awareness_range_m, 0.0, 1e6)?;
        within("metrics.latency_budget_ms", mt.latency_budget_ms, 0.001, mt.deadline_s * 1e3)?;
        within("metrics.cbr_window_ms", mt.cbr_window_ms, 1.0, 60_000.0)?;
        within("metrics.cbr_threshold_dbm", mt.cbr_threshold_dbm, -150.0, 0.0)?;
        within("metrics.prr_bin_m", mt.prr_bin_m, 0.1, 10_000.0)?;
        within("metrics.state_interval_ms", mt.state_interval_ms, 1.0, 3_600_000.0)?;

        let nodes = self.vehicles.count + self.rsus.count;
        if self.propagation.shadowing == Shadowing::Correlated && nodes > MAX_CORRELATED_NODES {
            return Err(range_err(
                "propagation.shadowing",
                "\"correlated\"",
                format!(
                    "the correlated channel keeps 16 bytes per node pair: at most {MAX_CORRELATED_NODES} nodes (vehicles.count + rsus.count = {nodes}); use \"iid\""
                ),
            ));
        }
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

/// Names the emulator gives its own nodes.
fn reserved_name(s: &str) -> bool {
    let numbered =
        |prefix: &str| s.strip_prefix(prefix).is_some_and(|n| !n.is_empty() && n.chars().all(|c| c.is_ascii_digit()));
    s == "channel" || numbered("veh_") || numbered("rsu_") || numbered("nodes_")
}

fn check_positions(key: &str, ps: &[[f64; 2]], radius_m: f64) -> Result<(), ConfigError> {
    for (i, p) in ps.iter().enumerate() {
        let r = (p[0] * p[0] + p[1] * p[1]).sqrt();
        if !p[0].is_finite() || !p[1].is_finite() || r > radius_m + 1e-9 {
            return Err(range_err(
                &format!("{key}[{i}]"),
                format!("[{}, {}]", p[0], p[1]),
                format!("must lie inside the circle of area.radius_m = {radius_m}"),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_presets_parse() {
        Config::default().validate().unwrap();
        for (name, _) in PRESETS {
            Config::preset(name).unwrap().validate().unwrap();
        }
        assert_eq!(Config::preset("paper-250m").unwrap(), Config::default());
        let b = Config::preset("baseline").unwrap();
        assert_eq!(b.mechanisms, Mechanisms::NONE);
        assert_eq!(b.mac.cw_min_base, 15);
        assert_eq!(b.rate_game.initial_rate_hz, 10.0);
    }

    #[test]
    fn unknown_key_is_named() {
        let e = Config::from_toml_str("[mac]\nslot_uss = 3\n", "t").unwrap_err().to_string();
        assert!(e.contains("slot_uss"), "{e}");
    }

    #[test]
    fn wrong_type_names_key() {
        let e = Config::from_toml_str("[area]\nradius_m = \"big\"\n", "t").unwrap_err().to_string();
        assert!(e.contains("area.radius_m"), "{e}");
    }

    #[test]
    fn out_of_range_names_key_and_range() {
        let c = Config::from_toml_str("[vehicles]\np_straight = 1.5\n", "t").unwrap();
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains("vehicles.p_straight") && e.contains("[0, 1]"), "{e}");
        let c = Config::from_toml_str("[mac]\ncw_min_base = 2000\n", "t").unwrap();
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains("mac.cw_min_base") && e.contains("1023"), "{e}");
    }
}
