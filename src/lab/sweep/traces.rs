//! A sweep over SUMO traces (`traces = [...]` in a sweep file): the grid is trace ×
//! variant × seed instead of radius × vehicles × variant × seed. Each trace gives the
//! area (its extent) and the vehicles (who is present when); a point's `vehicles` is the
//! mean number of vehicles present over the run (the x axis of the figures) and its
//! radius is 0, which marks a trace point in the CSVs.
//!
//! A trace is identified by its content: the point holds its label and SHA-256, and the
//! file where it lies only while the sweep runs.

use serde::{Deserialize, Serialize};
use std::path::Path;
use v2x_core::config::ConfigError;

/// One trace of the axis, as read before the sweep.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TraceAxis {
    /// Its label: the file name without `.fcd.xml` / `.xml` / `.gz`.
    pub label: String,
    /// The file, absolute.
    pub file: String,
    /// Its SHA-256.
    pub sha256: String,
    /// Vehicles in the run [vehicles].
    pub vehicles: usize,
    /// Mean number of vehicles present over the run, rounded [vehicles].
    pub mean_present: u32,
    /// The most present at once [vehicles].
    pub max_present: u32,
}

/// The trace of a sweep point.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TracePoint {
    /// The trace's label.
    pub label: String,
    /// The trace's SHA-256.
    pub sha256: String,
    /// The file (set while the sweep runs; not part of the point's identity).
    #[serde(skip)]
    pub file: String,
}

impl PartialEq for TracePoint {
    fn eq(&self, o: &TracePoint) -> bool {
        self.label == o.label && self.sha256 == o.sha256
    }
}

fn label_of(path: &Path) -> String {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let name = name.strip_suffix(".gz").unwrap_or(&name);
    let name = name.strip_suffix(".xml").unwrap_or(name);
    name.strip_suffix(".fcd").unwrap_or(name).to_string()
}

/// Read the traces of a sweep (paths relative to `dir`, the sweep file's directory):
/// each indexed over `duration_s`, its label, digest and how many vehicles it holds.
pub fn read_traces(traces: &[String], dir: &Path, duration_s: f64) -> Result<Vec<TraceAxis>, ConfigError> {
    let err = |i: usize, v: &str, what: String| ConfigError::Range {
        key: format!("traces[{i}]"),
        value: format!("{v:?}"),
        allowed: what,
    };
    let mut out: Vec<TraceAxis> = Vec::new();
    for (i, t) in traces.iter().enumerate() {
        let file = std::fs::canonicalize(dir.join(t)).unwrap_or_else(|_| dir.join(t));
        let req = v2x_core::trace::TraceRequest {
            file: file.display().to_string(),
            sha256: String::new(),
            begin_s: None,
            duration_s,
        };
        let trace = v2x_core::trace::open(&req).map_err(|e| err(i, t, format!("a readable SUMO FCD trace: {e}")))?;
        let ix = &trace.info;
        let roster = trace.roster();
        let end = v2x_core::time::SimTime::from_secs_f64(duration_s);
        let present_s: f64 = (0..roster.slots() as v2x_core::protocol::NodeId)
            .filter_map(|j| roster.span(j))
            .map(|(first, last)| last.min(end).saturating_since(first).as_secs_f64())
            .sum();
        let axis = TraceAxis {
            label: label_of(&file),
            file: file.display().to_string(),
            sha256: ix.sha256.clone(),
            vehicles: roster.slots(),
            mean_present: (present_s / duration_s).round() as u32,
            max_present: ix.max_per_step,
        };
        if let Some(j) = out.iter().position(|a| a.label == axis.label || a.mean_present == axis.mean_present) {
            return Err(err(
                i,
                t,
                format!(
                    "traces told apart by label and by mean vehicles present: it repeats traces[{j}] ({}, {} vehicles present on average)",
                    out[j].label, out[j].mean_present
                ),
            ));
        }
        out.push(axis);
    }
    Ok(out)
}

/// With traces, the grid's radii and vehicle counts come from them: a sweep file that
/// sets `radii_m` or `vehicles` as well is refused.
pub(super) fn check_keys(text: &str, origin: &str) -> Result<(), ConfigError> {
    let Ok(table) = text.parse::<toml::Table>() else { return Ok(()) };
    if table.get("traces").and_then(toml::Value::as_array).is_some_and(|a| !a.is_empty()) {
        for key in ["radii_m", "vehicles"] {
            if table.contains_key(key) {
                return Err(ConfigError::Range {
                    key: key.to_string(),
                    value: format!("set in {origin}"),
                    allowed: "left out with traces: each trace gives the area and the vehicles".into(),
                });
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_drop_the_fcd_suffixes() {
        assert_eq!(label_of(Path::new("a/highway-20.6.fcd.xml.gz")), "highway-20.6");
        assert_eq!(label_of(Path::new("spider.fcd.xml")), "spider");
        assert_eq!(label_of(Path::new("t.xml")), "t");
    }

    #[test]
    fn radii_or_vehicles_with_traces_are_refused() {
        let e = check_keys("traces = [\"a.xml\"]\nvehicles = [20]\n", "s.toml").unwrap_err();
        assert!(e.to_string().contains("vehicles") && e.to_string().contains("each trace gives"), "{e}");
        assert!(check_keys("vehicles = [20]\n", "s.toml").is_ok());
    }
}
