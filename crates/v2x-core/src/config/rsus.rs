//! `[rsus]`: the roadside units, where they stand and how they contend.

use super::error::{check_positions, range_err, within_u, ConfigError};
use serde::{Deserialize, Serialize};

/// Roadside units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RsuConfig {
    /// Number of RSUs (placed at the intersections nearest (±R/2, ±R/2) when 4 and no
    /// explicit positions are given).
    pub count: u32,
    /// Explicit positions, one `[x_m, y_m]` per RSU [m]; empty means the default placement.
    #[serde(deserialize_with = "super::area::xy_list")]
    pub positions: Vec<[f64; 2]>,
    /// How an RSU picks the contention window of its relays: `adaptive` (the
    /// density-aware rule of vehicles, from the RSU's own N_est; revised decision) or
    /// `fixed` (`rsus.cw`).
    pub cw_mode: RsuCwMode,
    /// Contention window of RSU relays with `cw_mode = "fixed"` [slots].
    pub cw: u32,
}

impl Default for RsuConfig {
    fn default() -> Self {
        RsuConfig { count: 4, positions: Vec::new(), cw_mode: RsuCwMode::Adaptive, cw: 15 }
    }
}

impl RsuConfig {
    /// RSUs inside the circle of `radius_m`, their fixed window at most `cw_max`.
    pub(super) fn validate(&self, radius_m: f64, cw_max: u32) -> Result<(), ConfigError> {
        let r = self;
        within_u("rsus.count", r.count, 0, 10_000)?;
        if !r.positions.is_empty() {
            if r.positions.len() != r.count as usize {
                return Err(range_err(
                    "rsus.positions",
                    format!("{} entries", r.positions.len()),
                    format!("needs exactly rsus.count = {} positions, or none", r.count),
                ));
            }
            check_positions("rsus.positions", &r.positions, radius_m)?;
        } else if r.count != 4 && r.count != 0 {
            return Err(range_err(
                "rsus.positions",
                "none",
                format!("the default placement is for 4 RSUs; give {} explicit positions", r.count),
            ));
        }
        within_u("rsus.cw", r.cw, 0, cw_max)?;

        Ok(())
    }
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
