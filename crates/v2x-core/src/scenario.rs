//! A validated scenario: the config turned into the typed parameters the model uses.

use crate::config::{
    BeaconFormat, Config, ConfigError, DccConfig, GameClock, MacKind, Mechanisms, MobilityModel, RateChange,
    RatePolicyName, RsuCwMode, SpsConfig,
};
use crate::mac::csma::CwRule;
use crate::mobility::{Grid, ManhattanParams};
use crate::phy::Phy;
use crate::policy::game::PaperRateGame;
use crate::policy::power::PowerGame;
use crate::propagation::Propagation;
use crate::protocol::{NodeId, NodeKind};
use crate::time::{SimDuration, SimTime};

/// External vehicles (ids `emulated..vehicles`) and their shared settings.
#[derive(Debug, Clone)]
pub struct ExternalSettings {
    /// One per external vehicle, in id order.
    pub vehicles: Vec<crate::config::ExternalVehicle>,
    /// Inputs take effect at multiples of this.
    pub poll: SimDuration,
    /// A pose older than this is stale.
    pub stale_after: SimDuration,
    /// Wait for the first pose [s].
    pub first_pose_timeout_s: f64,
    /// Largest payload [bytes].
    pub max_payload_bytes: u32,
    /// Payloads waiting per vehicle [frames].
    pub max_queued_payloads: usize,
    /// A pose faster than this is implausible [m/s].
    pub max_speed_mps: f64,
    /// Allowance for a localisation correction between two poses [m].
    pub max_jump_m: f64,
    /// `udp_msgs` packets carry the BTP header (`external.udp_btp_header`).
    pub udp_btp_header: bool,
}

/// Everything the node and channel machines need, derived once from a [`Config`].
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The config it came from: for outputs and the wire only (the model reads the
    /// derived fields below, never the raw config).
    config: Config,
    /// Master seed.
    pub seed: u64,
    /// End of the run.
    pub end: SimTime,
    /// Beacons generated before this are not evaluated.
    pub warmup: SimTime,
    /// Number of vehicles, external ones included.
    pub vehicles: u32,
    /// Number of emulated vehicles (ids `0..emulated`; the external ones follow).
    pub emulated: u32,
    /// External vehicles and their settings.
    pub external: ExternalSettings,
    /// Number of RSUs.
    pub rsus: u32,
    /// The grid.
    pub grid: Grid,
    /// Mechanism switches.
    pub mech: Mechanisms,
    /// PHY constants.
    pub phy: Phy,
    /// Propagation model.
    pub propagation: Propagation,
    /// Slot time.
    pub slot: SimDuration,
    /// AIFS.
    pub aifs: SimDuration,
    /// Access after AIFS idle without backoff.
    pub immediate_access: bool,
    /// CW rule of vehicles.
    pub cw: CwRule,
    /// Retransmissions allowed per beacon.
    pub max_retransmissions: u32,
    /// Wait for an implicit ACK after a transmission ends.
    pub ack_timeout: SimDuration,
    /// N_est window.
    pub n_est_window: SimDuration,
    /// Vehicle transmit power [dBm].
    pub vehicle_tx_power_dbm: f64,
    /// Manhattan parameters.
    pub manhattan: ManhattanParams,
    /// Static vehicle positions [m], when the mobility is static.
    pub static_positions: Option<Vec<(f64, f64)>>,
    /// RSU positions [m].
    pub rsu_positions: Vec<(f64, f64)>,
    /// How RSUs choose their relays' CW.
    pub rsu_cw_mode: RsuCwMode,
    /// RSU CW with the fixed mode [slots].
    pub rsu_cw: u32,
    /// Relay queue capacity [frames].
    pub relay_capacity: usize,
    /// Relay maximum age.
    pub relay_max_age: SimDuration,
    /// Duplicate suppression.
    pub suppress_duplicates: bool,
    /// Re-acknowledgement: relay each retransmission of a beacon already relayed.
    pub reack_duplicates: bool,
    /// Initial (and fixed) beacon rate [Hz].
    pub initial_rate_hz: f64,
    /// Rate game update interval.
    pub rate_interval: SimDuration,
    /// When the rate game runs.
    pub game_clock: GameClock,
    /// Where the next beacon goes after a rate change.
    pub on_rate_change: RateChange,
    /// The vehicles' beacon-rate policy.
    pub rate_policy: RatePolicyName,
    /// The DCC CBR window T_CBR: the channel reports each vehicle's CBR at every
    /// multiple of it when the policy is a DCC one.
    pub dcc_cbr_interval: SimDuration,
    /// LIMERIC's update interval.
    pub dcc_adaptive_interval: SimDuration,
    /// Where the next beacon goes after DCC changes the rate.
    pub dcc_on_rate_change: RateChange,
    /// Power game.
    pub power_game: PowerGame,
    /// Initial RSU power [dBm].
    pub rsu_initial_power_dbm: f64,
    /// Power game update interval.
    pub power_interval: SimDuration,
    /// State sample interval.
    pub state_interval: SimDuration,
    /// Delivery deadline.
    pub deadline: SimDuration,
    /// Awareness range of the awareness-range BLR [m], None for unlimited.
    pub awareness_range_m: Option<f64>,
    /// Latency budget of the PRR-within-budget metric.
    pub latency_budget: SimDuration,
    /// CBR window.
    pub cbr_window: SimDuration,
    /// CBR threshold on the summed received power [mW].
    pub cbr_mw: f64,
    /// PRR bin [m].
    pub prr_bin_m: f64,
    /// Distance bin of the peak age of information by distance [m].
    pub aoi_bin_m: f64,
    /// Beacon size on air [bytes].
    pub beacon_bytes: u32,
    /// The paper's beacon-rate game: its strategies and weights.
    pub rate_game: PaperRateGame,
    /// The highest beacon rate any policy may choose [Hz] (the game's largest strategy
    /// or the initial rate).
    pub max_rate_hz: f64,
    /// ETSI DCC's parameters (the `dcc-*` rate policies).
    pub dcc: DccConfig,
    /// LTE-V2X sidelink mode 4: its parameters when `mac.kind = "cv2x-sps"`, None for
    /// CSMA/CA.
    pub sps: Option<SpsConfig>,
    /// Thermal noise density [dBm/Hz] and receiver noise figure [dB] (the SPS radio's
    /// noise per subchannel follows from them).
    pub noise_density_dbm_hz: f64,
    /// Receiver noise figure [dB].
    pub noise_figure_db: f64,
    /// CAM beacons (`beacons.format = "cam"`): their generation rules; None for the
    /// paper's fixed beacons.
    pub cam: Option<CamRules>,
    /// The area's centre on the Earth (CAM positions, captures).
    pub geo: v2x_etsi::geo::GeoOrigin,
    /// Scripted events (`[[events]]`), announced by DENMs; their index is the event id.
    pub events: Vec<DenmEvent>,
    /// The trace of `vehicles.mobility = "sumo-trace"`: its vehicles are ids
    /// `0..emulated`, each present from its first trace instant to its last.
    pub trace: Option<std::sync::Arc<crate::trace::Trace>>,
    /// How far from the frame's origin a node may be [m] (the channel refuses further).
    position_limit_m: f64,
}

/// A scripted event: who detects it, when, where, and how its DENMs go out.
#[derive(Debug, Clone, PartialEq)]
pub struct DenmEvent {
    /// Detection instant: the first DENM.
    pub t: SimTime,
    /// Event position x [m].
    pub x_m: f64,
    /// Event position y [m].
    pub y_m: f64,
    /// The originating node.
    pub origin: NodeId,
    /// ETSI cause code.
    pub cause_code: u8,
    /// ETSI sub-cause code.
    pub sub_cause_code: u8,
    /// Destination area: the circle of this radius around the event [m].
    pub radius_m: f64,
    /// Validity: repetitions stop at `t + validity`.
    pub validity: SimDuration,
    /// Repetition interval (None: once).
    pub repetition: Option<SimDuration>,
    /// GeoNetworking hop limit [hops].
    pub max_hops: u8,
}

impl DenmEvent {
    /// Whether (`x_m`, `y_m`) [m] lies in the destination area.
    pub fn covers(&self, x_m: f64, y_m: f64) -> bool {
        (x_m - self.x_m).hypot(y_m - self.y_m) <= self.radius_m
    }
}

/// The CAM generation rules of a scenario (EN 302 637-2 § 6.1.3), in simulated time.
#[derive(Debug, Clone, PartialEq)]
pub struct CamRules {
    /// T_CheckCamGen.
    pub check: SimDuration,
    /// T_GenCamMin.
    pub gen_min: SimDuration,
    /// T_GenCamMax.
    pub gen_max: SimDuration,
    /// N_GenCam [CAMs].
    pub n_gen_cam: u32,
    /// Heading change that triggers a CAM [rad].
    pub heading_threshold_rad: f64,
    /// Position change that triggers a CAM [m].
    pub position_threshold_m: f64,
    /// Speed change that triggers a CAM [m/s].
    pub speed_threshold_mps: f64,
    /// Interval of the low-frequency container.
    pub low_frequency: SimDuration,
    /// Path history length [points].
    pub path_history_points: usize,
    /// Vehicle length [m].
    pub vehicle_length_m: f64,
    /// Vehicle width [m].
    pub vehicle_width_m: f64,
}

impl CamRules {
    fn new(c: &crate::config::CamConfig) -> CamRules {
        let ms = |v: u32| SimDuration::from_millis(u64::from(v));
        CamRules {
            check: ms(c.check_interval_ms),
            gen_min: ms(c.gen_min_ms),
            gen_max: ms(c.gen_max_ms),
            n_gen_cam: c.n_gen_cam,
            heading_threshold_rad: c.heading_threshold_deg.to_radians(),
            position_threshold_m: c.position_threshold_m,
            speed_threshold_mps: c.speed_threshold_mps,
            low_frequency: ms(c.low_frequency_interval_ms),
            path_history_points: c.path_history_points as usize,
            vehicle_length_m: c.vehicle_length_m,
            vehicle_width_m: c.vehicle_width_m,
        }
    }
}

impl Scenario {
    /// The config this scenario was derived from, as the user gave it (for outputs:
    /// `scenario.toml`, `/v2x/scenario`, sweep digests). The model never reads it.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// Validate and derive (a trace is opened with the reader the program installed:
    /// [`crate::trace::install_opener`]).
    pub fn new(config: &Config) -> Result<Scenario, ConfigError> {
        Scenario::build(config, None)
    }

    /// Validate and derive, on a trace given (a live source's: SUMO stepped over TraCI
    /// as the run goes) rather than opened from `vehicles.trace.file`.
    pub fn with_trace(config: &Config, trace: crate::trace::Trace) -> Result<Scenario, ConfigError> {
        Scenario::build(config, Some(trace))
    }

    fn build(config: &Config, live: Option<crate::trace::Trace>) -> Result<Scenario, ConfigError> {
        config.validate()?;
        let (trace, filled) = match (config.vehicles.mobility, live) {
            (MobilityModel::SumoTrace, Some(t)) => {
                let (t, c) = crate::trace::adopt(config, t)?;
                (Some(t), Some(c))
            }
            (MobilityModel::SumoTrace, None) => {
                let (t, c) = crate::trace::load(config)?;
                (Some(t), Some(c))
            }
            (_, Some(_)) => {
                return Err(ConfigError::Range {
                    key: "vehicles.mobility".into(),
                    value: format!("{:?}", config.vehicles.mobility),
                    allowed: "\"sumo-trace\" for a run driven by SUMO".into(),
                })
            }
            _ => (None, None),
        };
        let c = filled.as_ref().unwrap_or(config);
        let grid = Grid { radius_m: c.area.radius_m, spacing_m: c.area.grid_spacing_m };
        let rsu_positions = if c.rsus.positions.is_empty() {
            match (&trace, c.rsus.count) {
                (_, 0) => Vec::new(),
                (Some(t), _) => crate::trace::default_rsu_sites(&t.info),
                (None, _) => grid.default_rsu_sites(),
            }
        } else {
            c.rsus.positions.iter().map(|p| (p[0], p[1])).collect()
        };
        let position_limit_m = match &trace {
            Some(t) => crate::trace::position_limit_m(&t.info),
            None => grid.radius_m * 1.001 + 1.0,
        };
        let static_positions = match c.vehicles.mobility {
            MobilityModel::Static => Some(c.vehicles.positions.iter().map(|p| (p[0], p[1])).collect()),
            _ => None,
        };
        let us = |v: f64| SimDuration::from_secs_f64(v * 1e-6);
        let ms = |v: f64| SimDuration::from_secs_f64(v * 1e-3);
        Ok(Scenario {
            config: c.clone(),
            seed: c.seed,
            end: SimTime::from_secs_f64(c.duration_s),
            warmup: SimTime::from_secs_f64(c.warmup_s),
            vehicles: c.vehicles.count + c.vehicles.external.len() as u32,
            emulated: c.vehicles.count,
            external: ExternalSettings {
                vehicles: c.vehicles.external.clone(),
                poll: ms(c.external.poll_interval_ms),
                stale_after: SimDuration::from_secs_f64(c.external.stale_after_s),
                first_pose_timeout_s: c.external.first_pose_timeout_s,
                max_payload_bytes: c.external.max_payload_bytes,
                max_speed_mps: c.external.max_speed_mps,
                max_jump_m: c.external.max_jump_m,
                max_queued_payloads: c.external.max_queued_payloads as usize,
                udp_btp_header: c.external.udp_btp_header,
            },
            rsus: c.rsus.count,
            grid,
            mech: c.mechanisms,
            phy: Phy::new(&c.phy),
            propagation: Propagation::new(&c.propagation),
            slot: us(c.mac.slot_us),
            aifs: us(c.mac.aifs_us),
            immediate_access: c.mac.immediate_access,
            cw: CwRule::new(&c.mac, c.mechanisms.adaptive_cw),
            max_retransmissions: if c.mechanisms.retransmissions { c.mac.max_retransmissions } else { 0 },
            ack_timeout: ms(c.mac.implicit_ack_timeout_ms),
            n_est_window: SimDuration::from_secs_f64(c.mac.n_est_window_s),
            vehicle_tx_power_dbm: c.vehicles.tx_power_dbm,
            manhattan: ManhattanParams::new(grid, &c.vehicles),
            static_positions,
            rsu_positions,
            rsu_cw_mode: c.rsus.cw_mode,
            rsu_cw: c.rsus.cw,
            relay_capacity: c.relay.queue_capacity as usize,
            relay_max_age: ms(c.relay.max_age_ms),
            suppress_duplicates: c.relay.suppress_duplicates,
            reack_duplicates: c.relay.reack_duplicates,
            initial_rate_hz: c.rate_game.initial_rate_hz,
            rate_interval: SimDuration::from_secs_f64(c.rate_game.update_interval_s),
            game_clock: c.rate_game.clock,
            on_rate_change: c.rate_game.on_rate_change,
            rate_policy: c.rate_policy(),
            dcc_cbr_interval: ms(c.dcc.cbr_interval_ms),
            dcc_adaptive_interval: ms(c.dcc.adaptive.update_interval_ms),
            dcc_on_rate_change: c.dcc.on_rate_change,
            power_game: PowerGame::new(&c.power_game),
            rsu_initial_power_dbm: if c.mechanisms.power_game {
                c.power_game.initial_power_dbm
            } else {
                c.power_game.default_power_dbm
            },
            power_interval: SimDuration::from_secs_f64(c.power_game.update_interval_s),
            state_interval: ms(c.metrics.state_interval_ms),
            deadline: SimDuration::from_secs_f64(c.metrics.deadline_s),
            awareness_range_m: if c.metrics.awareness_range_m > 0.0 { Some(c.metrics.awareness_range_m) } else { None },
            latency_budget: ms(c.metrics.latency_budget_ms),
            cbr_window: ms(c.metrics.cbr_window_ms),
            cbr_mw: crate::phy::dbm_to_mw(c.metrics.cbr_threshold_dbm),
            prr_bin_m: c.metrics.prr_bin_m,
            aoi_bin_m: c.metrics.aoi_bin_m,
            beacon_bytes: c.phy.beacon_bytes,
            rate_game: PaperRateGame::new(&c.rate_game),
            max_rate_hz: c.rate_game.rates_hz.iter().copied().fold(c.rate_game.initial_rate_hz, f64::max),
            dcc: c.dcc.clone(),
            sps: (c.mac.kind == MacKind::Cv2xSps).then(|| c.mac.sps.clone()),
            noise_density_dbm_hz: c.phy.noise_density_dbm_hz,
            noise_figure_db: c.phy.noise_figure_db,
            cam: (c.beacons.format == BeaconFormat::Cam).then(|| CamRules::new(&c.beacons.cam)),
            geo: v2x_etsi::geo::GeoOrigin::new(c.geo.origin_lat_deg, c.geo.origin_lon_deg),
            events: {
                let names = c.node_names();
                c.events
                    .iter()
                    .map(|e| DenmEvent {
                        t: SimTime::from_secs_f64(e.t_s),
                        x_m: e.x_m,
                        y_m: e.y_m,
                        origin: names.iter().position(|n| *n == e.origin).unwrap_or(0) as NodeId,
                        cause_code: e.cause_code,
                        sub_cause_code: e.sub_cause_code,
                        radius_m: e.radius_m,
                        validity: SimDuration::from_secs_f64(e.validity_s),
                        repetition: (e.repetition_ms > 0).then(|| SimDuration::from_millis(u64::from(e.repetition_ms))),
                        max_hops: e.max_hops,
                    })
                    .collect()
            },
            trace,
            position_limit_m,
        })
    }

    /// Total number of nodes (vehicles then RSUs).
    pub fn nodes(&self) -> u32 {
        self.vehicles + self.rsus
    }

    /// The CW of an RSU's next relay at density `n_est` [slots].
    pub fn rsu_cw_for(&self, n_est: u32) -> u32 {
        match self.rsu_cw_mode {
            RsuCwMode::Adaptive => {
                crate::mac::csma::adaptive_cw(n_est, self.cw.cw_min_base, self.cw.k_n1, self.cw.k_n2, self.cw.cw_max)
            }
            RsuCwMode::Fixed => self.rsu_cw,
        }
    }

    /// Kind of a node id.
    pub fn kind(&self, id: NodeId) -> NodeKind {
        if id < self.vehicles {
            NodeKind::Vehicle
        } else {
            NodeKind::Rsu
        }
    }

    /// ROS 2-style node name: `veh_<i>`, an external vehicle's own id, or `rsu_<k>`.
    pub fn node_name(&self, id: NodeId) -> String {
        match self.kind(id) {
            NodeKind::Vehicle if id >= self.emulated => {
                self.external.vehicles[(id - self.emulated) as usize].id.clone()
            }
            NodeKind::Vehicle => format!("veh_{id}"),
            NodeKind::Rsu => format!("rsu_{}", id - self.vehicles),
        }
    }

    /// How far from the area's centre a node may report itself [m]: the radius, with a
    /// margin for rounding (on a trace: the farthest corner of its extent from the
    /// frame's origin, with a margin). The channel refuses a position beyond it.
    pub fn position_limit_m(&self) -> f64 {
        self.position_limit_m
    }

    /// Whether node `id` is a trace vehicle (a slot of the trace's roster).
    pub fn is_trace_vehicle(&self, id: NodeId) -> bool {
        self.trace.as_ref().is_some_and(|t| (id as usize) < t.slots())
    }

    /// A trace vehicle's first and last instants, final up to `through` at least
    /// (`SimTime::MAX`: not entered, or not left, by then); None for any other node.
    #[inline]
    pub fn trace_span(&self, id: NodeId, through: SimTime) -> Option<(SimTime, SimTime)> {
        self.trace.as_ref().and_then(|t| t.span(id, through))
    }

    /// Whether node `id` exists at `t`: a trace vehicle from its first trace instant to
    /// its last, every other node always.
    #[inline]
    pub fn present(&self, id: NodeId, t: SimTime) -> bool {
        self.trace_span(id, t).is_none_or(|(a, b)| a <= t && t <= b)
    }

    /// Whether node `id` exists over [`from`, `to`] (a frame's receiver; an intended
    /// receiver over a beacon's deadline): a trace vehicle entered strictly before `from`
    /// (its position is known) and leaves at or after `to`.
    #[inline]
    pub fn present_over(&self, id: NodeId, from: SimTime, to: SimTime) -> bool {
        self.trace_span(id, to).is_none_or(|(a, b)| a < from && to <= b)
    }

    /// Whether a node is an external vehicle.
    pub fn is_external(&self, id: NodeId) -> bool {
        id >= self.emulated && id < self.vehicles
    }

    /// The node id of a name (`veh_3`, `rsu_1`, an external vehicle's id).
    pub fn node_id(&self, name: &str) -> Option<NodeId> {
        (0..self.nodes()).find(|&i| self.node_name(i) == name)
    }
}
