//! How vehicles set their beacon rate: the paper's game (`[rate_game]`), ETSI DCC
//! (`[dcc]`, reactive or adaptive), or a fixed rate (`rate_policy`).

use super::error::{pos, range_err, within, ConfigError};
use serde::{Deserialize, Serialize};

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

impl RateGameConfig {
    /// Its ranges; with the game on (`mechanisms.rate_game`), the initial rate must be
    /// one of its strategies.
    pub(super) fn validate(&self, game_on: bool) -> Result<(), ConfigError> {
        let rg = self;
        if rg.rates_hz.is_empty() {
            return Err(range_err("rate_game.rates_hz", "[]", "needs at least one rate"));
        }
        for (i, &hz) in rg.rates_hz.iter().enumerate() {
            within(&format!("rate_game.rates_hz[{i}]"), hz, 0.01, 1000.0)?;
        }
        within("rate_game.initial_rate_hz", rg.initial_rate_hz, 0.01, 1000.0)?;
        if game_on && !rg.rates_hz.contains(&rg.initial_rate_hz) {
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
        Ok(())
    }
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

impl DccConfig {
    pub(super) fn validate(&self) -> Result<(), ConfigError> {
        let d = self;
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

impl Default for DccReactiveConfig {
    fn default() -> Self {
        DccReactiveConfig {
            cbr_thresholds: vec![0.30, 0.40, 0.50, 0.65],
            packet_interval_ms: vec![50.0, 100.0, 200.0, 250.0, 1000.0],
        }
    }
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
