//! The scenario file: every parameter of the model, with the paper's defaults.
//!
//! A TOML file is read into [`Config`] (unknown keys and wrong types are rejected by
//! serde, with the key's path), then [`Config::validate`] checks every range and names
//! the field and its allowed range. Defaults are the paper's Table I; where the paper
//! is silent the default is a decision documented in `docs/model.md`.
//!
//! Each section lives in its own module with its fields, its defaults (and why they are
//! what they are) and its checks; [`Config::validate`] runs the checks in a fixed order
//! and adds the few that span sections.

mod area;
mod beacons;
mod error;
mod events;
mod mac;
mod mechanisms;
mod metrics;
mod phy;
mod power;
mod propagation;
mod rate;
mod relay;
mod rsus;
mod vehicles;

pub use area::AreaConfig;
pub use beacons::{BeaconFormat, BeaconsConfig, CamConfig, GeoConfig};
pub use error::{toml_error, ConfigError};
pub use events::EventConfig;
pub use mac::{MacConfig, MacKind, SpsConfig};
pub use mechanisms::Mechanisms;
pub use metrics::MetricsConfig;
pub use phy::{CarrierSense, ErrorModel, PhyConfig};
pub use power::PowerGameConfig;
pub use propagation::{Fading, LosModel, PropagationConfig, Shadowing};
pub use rate::{
    DccAdaptiveConfig, DccConfig, DccReactiveConfig, GameClock, RateChange, RateGameConfig, RatePolicyName,
};
pub use relay::RelayConfig;
pub use rsus::{RsuConfig, RsuCwMode};
pub use vehicles::{
    valid_ros_name, BoundaryRule, ExternalConfig, ExternalVehicle, MobilityModel, PoseType, TraceConfig, VehicleConfig,
    MAX_AIR_BYTES,
};

use error::{range_err, within};
use serde::{Deserialize, Serialize};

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
    /// What a beacon is on air: the paper's record or an ETSI CAM.
    #[serde(skip_serializing_if = "BeaconsConfig::is_default")]
    pub beacons: BeaconsConfig,
    /// Where the area lies on the Earth (for CAM positions and captures).
    #[serde(skip_serializing_if = "GeoConfig::is_default")]
    pub geo: GeoConfig,
    /// Scripted events, each announced by DENMs.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub events: Vec<EventConfig>,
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
            beacons: BeaconsConfig::default(),
            geo: GeoConfig::default(),
            events: Vec::new(),
        }
    }
}

/// Largest scenario with `propagation.shadowing = "correlated"`: its link memory takes
/// 16 bytes per node pair (8 192 nodes: 537 MB).
pub const MAX_CORRELATED_NODES: u32 = 8192;

/// On a trace, config positions (RSUs, events) are checked against this distance from
/// the trace frame's origin; the scenario then checks them against the trace's extent [m].
pub const TRACE_FRAME_LIMIT_M: f64 = 1e7;

/// The shipped presets, by name.
pub const PRESETS: &[(&str, &str)] = &[
    ("paper-250m", include_str!("../../../../config/paper-250m.toml")),
    ("paper-500m", include_str!("../../../../config/paper-500m.toml")),
    ("paper-1000m", include_str!("../../../../config/paper-1000m.toml")),
    ("paper-eval-250m", include_str!("../../../../config/paper-eval-250m.toml")),
    ("paper-eval-500m", include_str!("../../../../config/paper-eval-500m.toml")),
    ("paper-eval-1000m", include_str!("../../../../config/paper-eval-1000m.toml")),
    ("realistic-80211p", include_str!("../../../../config/realistic-80211p.toml")),
    ("etsi-highway", include_str!("../../../../config/etsi-highway.toml")),
    ("hidden-terminal-stress", include_str!("../../../../config/hidden-terminal-stress.toml")),
    ("baseline", include_str!("../../../../config/baseline.toml")),
    ("cv2x-sps", include_str!("../../../../config/cv2x-sps.toml")),
    ("first-version", include_str!("../../../../config/first-version.toml")),
    ("external-demo", include_str!("../../../../config/external-demo.toml")),
    ("sumo-spider-250", include_str!("../../../../config/sumo-spider-250.toml")),
    ("sumo-highway", include_str!("../../../../config/sumo-highway.toml")),
];

/// The directory of the shipped presets in the source tree: a preset's trace file is
/// relative to it.
pub const PRESET_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../config");

impl Config {
    /// Parse TOML text; `origin` names the source in errors.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Config, ConfigError> {
        let de = toml::Deserializer::new(text);
        serde_path_to_error::deserialize(de).map_err(|e| toml_error(origin, text, e))
    }

    /// A shipped preset by name (see [`PRESETS`]).
    /// A preset's trace file is relative to [`PRESET_DIR`].
    pub fn preset(name: &str) -> Option<Config> {
        let mut c = PRESETS
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(n, text)| Config::from_toml_str(text, n).expect("shipped presets parse"))?;
        let f = &mut c.vehicles.trace.file;
        if !f.is_empty() && !f.starts_with('/') {
            *f = format!("{PRESET_DIR}/{f}");
        }
        Some(c)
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

    /// Every node's name, in node-id order: `veh_<i>`, the external vehicles' ids,
    /// `rsu_<k>`.
    pub fn node_names(&self) -> Vec<String> {
        let v = self.vehicles.count;
        (0..v)
            .map(|i| format!("veh_{i}"))
            .chain(self.vehicles.external.iter().map(|e| e.id.clone()))
            .chain((0..self.rsus.count).map(|k| format!("rsu_{k}")))
            .collect()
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

    /// Check every value against its allowed range; the first error names the key.
    /// Sections are checked in a fixed order (the first error of a file is always the
    /// same one), then what spans sections.
    pub fn validate(&self) -> Result<(), ConfigError> {
        if i64::try_from(self.seed).is_err() {
            // The scenario is written as TOML (scenario.toml, sweeps), whose integers are
            // signed 64-bit: a larger seed could not be written back.
            return Err(range_err("seed", self.seed, format!("0 to {} (TOML integers are signed 64-bit)", i64::MAX)));
        }
        within("duration_s", self.duration_s, 0.001, 1e6)?;
        within("warmup_s", self.warmup_s, 0.0, self.duration_s)?;
        within("metrics.deadline_s", self.metrics.deadline_s, 0.001, 3600.0)?;

        self.area.validate()?;
        // On a trace, positions are in the trace's frame: the scenario checks them
        // against its extent.
        let trace = self.vehicles.mobility == MobilityModel::SumoTrace;
        let radius_m = if trace { TRACE_FRAME_LIMIT_M } else { self.area.radius_m };
        self.vehicles.validate(radius_m)?;
        self.external.validate()?;
        // The MAC's windows first: the RSUs' fixed window is checked against cw_max.
        self.mac.validate_windows()?;
        self.rsus.validate(radius_m, self.mac.cw_max)?;
        self.phy.validate()?;
        self.propagation.validate()?;
        if trace && self.propagation.los_model == LosModel::SameStreet {
            return Err(range_err(
                "propagation.los_model",
                "\"same-street\"",
                "the same-street rule needs the Manhattan grid; on a trace use \"tr37885\" (distance-based), \"always-los\" or \"always-nlos\"",
            ));
        }
        self.mac.validate()?;
        self.relay.validate()?;
        self.rate_game.validate(self.mechanisms.rate_game)?;
        if !self.mechanisms.rate_game && self.rate_policy.is_some_and(|p| p != RatePolicyName::Fixed) {
            return Err(range_err(
                "rate_policy",
                format!("{:?}", self.rate_policy.map_or("", |p| p.as_str())),
                "mechanisms.rate_game = false means a fixed rate: drop one of the two, or set rate_policy = \"fixed\"",
            ));
        }
        self.dcc.validate()?;
        self.mac.sps.validate()?;
        self.validate_sps_use()?;
        self.power_game.validate()?;
        self.metrics.validate()?;
        self.beacons.validate()?;
        self.geo.validate()?;
        beacons::check_format_with_sps(self.beacons.format, self.mac.kind == MacKind::Cv2xSps)?;
        if !self.events.is_empty() {
            if self.mac.kind == MacKind::Cv2xSps {
                return Err(range_err(
                    "events",
                    format!("{} events", self.events.len()),
                    "DENMs use CSMA access: with mac.kind = \"cv2x-sps\" there are no events",
                ));
            }
            let names = self.node_names();
            for (i, e) in self.events.iter().enumerate() {
                e.validate(i, self.duration_s, radius_m, &names)?;
            }
        }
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

    /// LTE-V2X with the rest of the scenario: the beacon fits its subchannels, the CSMA
    /// mechanisms are off, no external vehicle, no DCC, and every rate a reservation
    /// interval.
    fn validate_sps_use(&self) -> Result<(), ConfigError> {
        let s = &self.mac.sps;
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
        if self.phy.error_model == ErrorModel::Curve {
            return Err(range_err(
                "phy.error_model",
                "\"curve\"",
                "the curve is 802.11p's coded OFDM; LTE-V2X (mac.kind = \"cv2x-sps\") decides by its own SINR threshold (mac.sps): use \"threshold\"",
            ));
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
    fn the_radio_options_name_their_key_and_range() {
        let err = |text: &str| Config::from_toml_str(text, "t").and_then(|c| c.validate()).unwrap_err().to_string();
        let e = err("[phy]\nerror_model = \"curve\"\ndata_rate_bps = 5e6\n");
        assert!(e.contains("phy.data_rate_bps") && e.contains("4.5e6") && e.contains("27e6"), "{e}");
        let e = err("[phy]\nerror_model = \"curve\"\n[mac]\nkind = \"cv2x-sps\"\n[mechanisms]\nadaptive_cw = false\nretransmissions = false\nrsu_relaying = false\npower_game = false\n");
        assert!(e.contains("phy.error_model") && e.contains("threshold"), "{e}");
        let e = err("[propagation]\nfading = \"nakagami\"\nnakagami_m1 = 0.3\n");
        assert!(e.contains("propagation.nakagami_m1") && e.contains("[0.5, 100]"), "{e}");
        let e = err("[propagation]\nnakagami_d1_m = 300.0\nnakagami_d2_m = 200.0\n");
        assert!(e.contains("propagation.nakagami_d2_m") && e.contains("300"), "{e}");
        let e = err("[propagation]\nfading = \"rician\"\n");
        assert!(e.contains("propagation.fading") && e.contains("nakagami"), "{e}");
        for rate in [3e6, 4.5e6, 6e6, 9e6, 12e6, 18e6, 24e6, 27e6] {
            let c = Config::from_toml_str(&format!("[phy]\nerror_model = \"curve\"\ndata_rate_bps = {rate:e}\n"), "t")
                .unwrap();
            c.validate().unwrap();
        }
    }

    #[test]
    fn pose_types_are_read_in_both_spellings_and_written_short() {
        for (ty, want) in [
            ("nav_msgs/Odometry", PoseType::Odometry),
            ("nav_msgs/msg/Odometry", PoseType::Odometry),
            ("geometry_msgs/PoseStamped", PoseType::PoseStamped),
            ("geometry_msgs/msg/PoseStamped", PoseType::PoseStamped),
        ] {
            let text = format!("[[vehicles.external]]\nid = \"ego\"\npose_type = \"{ty}\"\n");
            let c = Config::from_toml_str(&text, "t").unwrap();
            assert_eq!(c.vehicles.external[0].pose_type, want, "{ty}");
            let back = toml::to_string(&c).unwrap();
            assert!(!back.contains("/msg/"), "written in the short form: {back}");
        }
        assert!(
            Config::from_toml_str("[[vehicles.external]]\nid = \"e\"\npose_type = \"nav_msgs/Pose\"\n", "t").is_err()
        );
    }

    #[test]
    fn a_pose_topic_may_not_be_a_protocol_topic_or_shared() {
        let cfg = |topic: &str| {
            let text = format!("[[vehicles.external]]\nid = \"ego\"\npose_topic = \"{topic}\"\n");
            Config::from_toml_str(&text, "t").and_then(|c| c.validate()).map_err(|e| e.to_string())
        };
        for t in ["/v2x/uplink", "/v2x/downlink/veh_0", "/clock", "/v2x/ego/tx", "/v2x/channel/stats", "/tf", "/rosout"]
        {
            let e = cfg(t).unwrap_err();
            assert!(e.contains("vehicles.external[0].pose_topic"), "{t}: {e}");
        }
        assert!(cfg("/v2x/ego/odom").is_ok());
        assert!(cfg("/localization/kinematic_state").is_ok());
        let two = "[[vehicles.external]]\nid = \"a\"\npose_topic = \"/odom\"\n[[vehicles.external]]\nid = \"b\"\npose_topic = \"/odom\"\n";
        let e = Config::from_toml_str(two, "t").unwrap().validate().unwrap_err().to_string();
        assert!(e.contains("vehicles.external[1].pose_topic") && e.contains("its own pose topic"), "{e}");
        let e = Config::from_toml_str("[external]\nmax_speed_mps = 500.0\n", "t")
            .unwrap()
            .validate()
            .unwrap_err()
            .to_string();
        assert!(e.contains("external.max_speed_mps"), "{e}");
        let e = Config::from_toml_str("[[vehicles.external]]\nid = \"a\"\nframe_id = \"\"\n", "t")
            .unwrap()
            .validate()
            .unwrap_err()
            .to_string();
        assert!(e.contains("frame_id"), "{e}");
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
