//! Running SUMO itself (`run --sumo SUMOCFG`): the pinned wheel's `sumo` (PyPI
//! `eclipse-sumo==1.28.0`) simulates the traffic of a `.sumocfg` over the run's span and
//! writes its floating car data, which the run then follows as a trace. Its output is
//! one of the run's outputs, so a replay needs no SUMO.
//!
//! SUMO runs before the emulator, not in lock step with it: its traffic does not react
//! to anything in the emulation (an external ego included).

use std::path::{Path, PathBuf};
use std::process::Command;

/// SUMO's version that the project pins (`pip install eclipse-sumo==1.28.0`).
pub const PINNED_VERSION: &str = "1.28.0";

/// Why SUMO did not give a trace.
#[derive(Debug, thiserror::Error)]
pub enum SumoError {
    /// No `sumo` program.
    #[error(
        "SUMO is not installed: no `{0}` program (pip install eclipse-sumo=={PINNED_VERSION}, or set SUMO_BINARY)"
    )]
    Missing(String),
    /// SUMO refused the configuration, or failed.
    #[error("SUMO failed on {cfg} ({status}): {stderr}")]
    Failed {
        /// The configuration.
        cfg: String,
        /// Its exit status, or the signal that killed it.
        status: String,
        /// What SUMO said (its last lines).
        stderr: String,
    },
    /// The configuration could not be read.
    #[error("{0}: {1}")]
    Config(String, String),
}

/// The `sumo` program: `$SUMO_BINARY`, else `sumo` on the PATH.
pub fn sumo_binary() -> String {
    std::env::var("SUMO_BINARY").unwrap_or_else(|_| "sumo".to_string())
}

/// The version `sumo` reports ("1.28.0"), or why it cannot run.
pub fn version(sumo: &str) -> Result<String, SumoError> {
    let o = Command::new(sumo).arg("--version").output().map_err(|_| SumoError::Missing(sumo.to_string()))?;
    let text = String::from_utf8_lossy(&o.stdout);
    let v = text.lines().find_map(|l| l.strip_prefix("Eclipse SUMO sumo ")).map(|v| v.trim().to_string());
    v.ok_or_else(|| SumoError::Missing(sumo.to_string()))
}

/// The begin time a `.sumocfg` sets (`<time><begin value=…/>`), 0 without one [s].
pub fn begin_s(cfg: &Path) -> Result<f64, SumoError> {
    let text = std::fs::read_to_string(cfg).map_err(|e| SumoError::Config(cfg.display().to_string(), e.to_string()))?;
    let Some(i) = text.find("<begin ") else { return Ok(0.0) };
    let rest = &text[i..];
    let v = rest
        .find("value=\"")
        .map(|j| &rest[j + 7..])
        .and_then(|r| r.find('"').map(|k| &r[..k]))
        .and_then(|v| v.trim().parse::<f64>().ok());
    v.ok_or_else(|| SumoError::Config(cfg.display().to_string(), "its <begin> has no numeric value".into()))
}

/// Run SUMO on `cfg` from its begin time for `duration_s`, every `step_s`, writing the
/// floating car data (x, y, angle, speed of every vehicle) to `fcd`.
pub fn record_trace(cfg: &Path, fcd: &Path, duration_s: f64, step_s: f64) -> Result<PathBuf, SumoError> {
    let sumo = sumo_binary();
    version(&sumo)?;
    let begin = begin_s(cfg)?;
    let o = Command::new(&sumo)
        .arg("-c")
        .arg(cfg)
        .arg("--end")
        .arg(format!("{}", begin + duration_s + step_s))
        .arg("--step-length")
        .arg(format!("{step_s}"))
        .arg("--fcd-output")
        .arg(fcd)
        .args(["--fcd-output.attributes", "x,y,angle,speed", "--no-step-log", "true", "--duration-log.disable", "true"])
        .output()
        .map_err(|_| SumoError::Missing(sumo.clone()))?;
    if !o.status.success() {
        let status = if let Some(c) = o.status.code() {
            format!("exit status {c}")
        } else {
            use std::os::unix::process::ExitStatusExt;
            format!("killed by signal {}", o.status.signal().unwrap_or(0))
        };
        let err = String::from_utf8_lossy(&o.stderr);
        let tail: Vec<&str> = err.lines().filter(|l| !l.trim().is_empty()).collect();
        let stderr = tail[tail.len().saturating_sub(4)..].join(" | ");
        return Err(SumoError::Failed { cfg: cfg.display().to_string(), status, stderr });
    }
    Ok(fcd.to_path_buf())
}
