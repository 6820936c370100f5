//! `[power_game]`: the RSU transmit-power game.

use super::error::{range_err, within, ConfigError};
use serde::{Deserialize, Serialize};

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

impl PowerGameConfig {
    pub(super) fn validate(&self) -> Result<(), ConfigError> {
        let pg = self;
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

        Ok(())
    }
}
