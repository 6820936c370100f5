//! `[[events]]`: scripted road hazards, each announced by a node as a DENM (EN 302
//! 637-3) in a GeoBroadcast to a circle around it, repeated, and flooded by the nodes
//! inside the circle (docs/messages.md).

use super::error::{range_err, within, ConfigError};
use serde::{Deserialize, Serialize};

/// One scripted event.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EventConfig {
    /// When the event is detected, and its first DENM sent [s].
    pub t_s: f64,
    /// Event position, x [m].
    pub x_m: f64,
    /// Event position, y [m].
    pub y_m: f64,
    /// The node that detects it and originates its DENMs: `veh_<i>`, `rsu_<k>` or an
    /// external vehicle's id.
    pub origin: String,
    /// ETSI cause code (TS 102 894-2): 94 stationary vehicle, 2 accident, 3 roadworks, …
    pub cause_code: u8,
    /// ETSI sub-cause code.
    pub sub_cause_code: u8,
    /// Radius of the destination area, a circle centred on the event [m].
    pub radius_m: f64,
    /// How long the event is valid: its DENMs repeat until then [s].
    pub validity_s: f64,
    /// Interval between repetitions [ms] (0: sent once).
    pub repetition_ms: u32,
    /// The GeoNetworking hop limit of each DENM [hops].
    pub max_hops: u8,
}

impl Default for EventConfig {
    fn default() -> Self {
        EventConfig {
            t_s: 1.0,
            x_m: 0.0,
            y_m: 0.0,
            origin: String::new(),
            cause_code: 94,
            sub_cause_code: 0,
            radius_m: 500.0,
            validity_s: 10.0,
            repetition_ms: 1000,
            max_hops: 10,
        }
    }
}

impl EventConfig {
    /// Check event `i` against the run's duration [s], the area's radius [m] and the
    /// names of its nodes.
    pub(super) fn validate(
        &self,
        i: usize,
        duration_s: f64,
        radius_m: f64,
        names: &[String],
    ) -> Result<(), ConfigError> {
        let key = |k: &str| format!("events[{i}].{k}");
        within(&key("t_s"), self.t_s, 0.0, duration_s)?;
        for (k, v) in [("x_m", self.x_m), ("y_m", self.y_m)] {
            within(&key(k), v, -radius_m, radius_m)?;
        }
        within(&key("radius_m"), self.radius_m, 1.0, 65_535.0)?;
        within(&key("validity_s"), self.validity_s, 0.001, 86_400.0)?;
        if self.repetition_ms > 10_000 {
            return Err(range_err(&key("repetition_ms"), self.repetition_ms, "0 (once) to 10000 ms"));
        }
        if self.max_hops == 0 {
            return Err(range_err(&key("max_hops"), 0, "1 to 255 hops"));
        }
        if !names.contains(&self.origin) {
            let some = match names {
                [] => String::new(),
                [a] => a.clone(),
                [a, .., z] => format!("{a} … {z}"),
            };
            return Err(range_err(
                &key("origin"),
                format!("{:?}", self.origin),
                format!("a node of the scenario ({some}): veh_<i>, rsu_<k> or an external vehicle's id"),
            ));
        }
        Ok(())
    }
}
