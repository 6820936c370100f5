//! `[metrics]`: what is measured and how (deadline, awareness range, latency budget,
//! CBR meter, PRR and age-of-information bins, state samples).

use super::error::{within, ConfigError};
use serde::{Deserialize, Serialize};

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
    /// Distance bin of the peak age of information by distance [m].
    pub aoi_bin_m: f64,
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
            aoi_bin_m: 50.0,
        }
    }
}

impl MetricsConfig {
    pub(super) fn validate(&self) -> Result<(), ConfigError> {
        let mt = self;
        within("metrics.deadline_s", mt.deadline_s, 0.001, 3600.0)?;
        within("metrics.awareness_range_m", mt.awareness_range_m, 0.0, 1e6)?;
        within("metrics.latency_budget_ms", mt.latency_budget_ms, 0.001, mt.deadline_s * 1e3)?;
        within("metrics.cbr_window_ms", mt.cbr_window_ms, 1.0, 60_000.0)?;
        within("metrics.cbr_threshold_dbm", mt.cbr_threshold_dbm, -150.0, 0.0)?;
        within("metrics.prr_bin_m", mt.prr_bin_m, 0.1, 10_000.0)?;
        within("metrics.state_interval_ms", mt.state_interval_ms, 1.0, 3_600_000.0)?;
        within("metrics.aoi_bin_m", mt.aoi_bin_m, 1.0, 100_000.0)?;
        Ok(())
    }
}
