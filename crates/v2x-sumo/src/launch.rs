//! Running SUMO itself (`run --sumo SUMOCFG`): the pinned wheel's `sumo` (PyPI
//! `eclipse-sumo==1.28.0`) simulates the traffic of a `.sumocfg` over the run's span and
//! writes its floating car data, which the run then follows as a trace. Its output is
//! one of the run's outputs, so a replay needs no SUMO.
//!
//! SUMO is driven over TraCI ([`crate::traci`]): it simulates one step each time it is
//! told to, and every vehicle's state after the step is written to the trace.
//! [`record_trace`] runs SUMO alone, before any emulation (`run --sumo` counts the
//! vehicles that enter with it, `bench --sumo` times it); a run steps SUMO in lock step
//! with itself through [`crate::live`].

use std::path::Path;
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
    /// TraCI failed: SUMO died, refused a command, or speaks another version.
    #[error("{0}")]
    Traci(#[from] crate::traci::TraciError),
    /// The trace could not be written.
    #[error("{0}: {1}")]
    Write(String, String),
    /// More vehicles entered than the run has node ids for.
    #[error("SUMO's vehicle {id:?} entered at simulated time {at_s} s, but all {slots} node ids for SUMO's vehicles are taken: give `run --sumo-slots` the most vehicles that may enter during the run")]
    Slots {
        /// The node ids [ids].
        slots: usize,
        /// The vehicle that found none.
        id: String,
        /// When [s].
        at_s: f64,
    },
}

/// What a recording measured.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Recorded {
    /// Steps written (the warm-up's are simulated, not written) [steps].
    pub steps: u64,
    /// Vehicle samples written [samples].
    pub samples: u64,
    /// The most vehicles in one step [vehicles].
    pub max_vehicles: usize,
    /// Vehicles that entered within the run's duration (from `from_s`) [vehicles].
    pub entered: usize,
    /// SUMO's CPU time, user and system, read just before it closed [s].
    pub sumo_cpu_s: f64,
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

/// Run SUMO on `cfg` over TraCI from its begin time, stepping it every `step_s`, and
/// write every vehicle's state after each step from `from_s` (None: the begin; the time
/// before it is SUMO's warm-up, simulated but not written) for `duration_s` to `fcd` as
/// SUMO floating car data (the front bumper's x and y, SUMO's angle, the speed; the
/// values exactly, in Rust's shortest round-trip form). If SUMO dies, the steps so far
/// stay in `fcd` as a valid trace and the error names how SUMO ended and when.
/// `progress` is told each step done, and how many there are (warm-up included).
pub fn record_trace(
    cfg: &Path,
    fcd: &Path,
    (from_s, duration_s): (Option<f64>, f64),
    step_s: f64,
    progress: &dyn Fn(u64, u64),
) -> Result<Recorded, SumoError> {
    let sumo = sumo_binary();
    version(&sumo)?;
    let begin = begin_s(cfg)?;
    let from = from_s.unwrap_or(begin);
    if !(from.is_finite() && from >= begin) {
        return Err(SumoError::Config(
            cfg.display().to_string(),
            format!("the recording's start {from} s is before the configuration's <begin> {begin} s"),
        ));
    }
    let warmup = ((from - begin) / step_s).round() as u64;
    let log = fcd.with_file_name("sumo.log");
    let steps = warmup + (duration_s / step_s).ceil() as u64 + 1;
    let end = begin + (steps + 2) as f64 * step_s;
    let mut traci = match crate::traci::Traci::start(&sumo, cfg, (begin, end), step_s, &log) {
        Ok(t) => t,
        Err(crate::traci::TraciError::Died { status, stderr, .. }) => {
            return Err(SumoError::Failed { cfg: cfg.display().to_string(), status, stderr })
        }
        Err(e) => return Err(e.into()),
    };
    let mut w = FcdWriter::create(fcd)?;
    let step_ns = (step_s * 1e9).round() as i128;
    let begin_ns = (begin * 1e9).round() as i128;
    let mut rec = Recorded::default();
    let mut outcome = Ok(());
    let mut seen = std::collections::HashSet::new();
    for k in 0..=steps {
        let done = traci.step();
        progress(k + 1, steps + 1);
        match done {
            Ok(_) if k < warmup => {}
            Ok(vs) => {
                w.step(begin_ns + i128::from(k) * step_ns, &vs)?;
                rec.steps += 1;
                rec.samples += vs.len() as u64;
                rec.max_vehicles = rec.max_vehicles.max(vs.len());
                if ((k - warmup) as f64) * step_s <= duration_s + 1e-9 {
                    seen.extend(vs.iter().map(|v| v.id.clone()));
                }
            }
            Err(e) => {
                outcome = Err(e);
                break;
            }
        }
    }
    w.finish()?;
    rec.entered = seen.len();
    rec.sumo_cpu_s = traci.sumo_cpu_s().unwrap_or(f64::NAN);
    outcome?;
    traci.close()?;
    let _ = std::fs::remove_file(&log);
    Ok(rec)
}

/// Writes SUMO floating car data, step by step.
pub(crate) struct FcdWriter {
    path: String,
    w: std::io::BufWriter<std::fs::File>,
}

impl FcdWriter {
    pub(crate) fn create(path: &Path) -> Result<FcdWriter, SumoError> {
        let f = std::fs::File::create(path).map_err(|e| SumoError::Write(path.display().to_string(), e.to_string()))?;
        let mut w = FcdWriter { path: path.display().to_string(), w: std::io::BufWriter::new(f) };
        w.put(format_args!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- written by v2x-emu from SUMO over TraCI -->\n<fcd-export>\n"))?;
        Ok(w)
    }

    fn put(&mut self, a: std::fmt::Arguments) -> Result<(), SumoError> {
        use std::io::Write;
        self.w.write_fmt(a).map_err(|e| SumoError::Write(self.path.clone(), e.to_string()))
    }

    /// One step at `t_ns` (nanoseconds of SUMO time).
    pub(crate) fn step(&mut self, t_ns: i128, vs: &[crate::traci::VehicleState]) -> Result<(), SumoError> {
        let (s, ns) = (t_ns.div_euclid(1_000_000_000), t_ns.rem_euclid(1_000_000_000));
        let frac = format!("{ns:09}");
        let frac = frac.trim_end_matches('0');
        let frac = if frac.len() < 2 { format!("{frac:0<2}") } else { frac.to_string() };
        self.put(format_args!("    <timestep time=\"{s}.{frac}\">\n"))?;
        for v in vs {
            self.put(format_args!(
                "        <vehicle id=\"{}\" x=\"{}\" y=\"{}\" angle=\"{}\" speed=\"{}\"/>\n",
                escape(&v.id),
                v.x_m,
                v.y_m,
                v.angle_deg,
                v.speed_mps
            ))?;
        }
        self.put(format_args!("    </timestep>\n"))
    }

    pub(crate) fn finish(mut self) -> Result<(), SumoError> {
        use std::io::Write;
        self.put(format_args!("</fcd-export>\n"))?;
        self.w.flush().map_err(|e| SumoError::Write(self.path.clone(), e.to_string()))
    }
}

/// `s` as XML attribute text.
fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            c => o.push(c),
        }
    }
    o
}
