//! `[area]`: the circle and the Manhattan street grid inside it.

use super::error::{range_err, within, ConfigError};
use serde::{Deserialize, Serialize};

/// Circle and Manhattan grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AreaConfig {
    /// Radius of the circular area, centred on the origin [m].
    pub radius_m: f64,
    /// Spacing of the street grid: streets at x = k·g and y = k·g [m].
    pub grid_spacing_m: f64,
}

impl Default for AreaConfig {
    fn default() -> Self {
        AreaConfig { radius_m: 250.0, grid_spacing_m: 60.0 }
    }
}

impl AreaConfig {
    pub(super) fn validate(&self) -> Result<(), ConfigError> {
        let a = self;
        within("area.radius_m", a.radius_m, 1.0, 100_000.0)?;
        within("area.grid_spacing_m", a.grid_spacing_m, 1.0, 10_000.0)?;
        if a.grid_spacing_m > a.radius_m {
            return Err(range_err(
                "area.grid_spacing_m",
                a.grid_spacing_m,
                format!("must not exceed area.radius_m = {}", a.radius_m),
            ));
        }
        Ok(())
    }
}

/// A list of `[x_m, y_m]` points: exactly two numbers each (a third, say a height,
/// is refused rather than dropped).
pub(super) fn xy_list<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<[f64; 2]>, D::Error> {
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
