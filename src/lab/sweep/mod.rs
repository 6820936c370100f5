//! Parameter sweeps: a grid of radius × vehicles × variant × seed (or, over SUMO
//! traces, trace × variant × seed), run in parallel on the direct transport, resumable,
//! aggregated into tidy CSVs and plots.
//!
//! Each point's seed is derived from the sweep seed, the radius, the vehicle count and
//! the seed index, but not the variant: every variant of a comparison sees the same
//! trajectories and beacon offsets (common random numbers). Each point's complete
//! scenario is written next to its result, so `v2x-emu run --config` reruns it alone.

mod figures;
mod traces;

pub use figures::figures;
pub use traces::{read_traces, TraceAxis, TracePoint};

use crate::lab::output::Summary;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use v2x_core::config::{Config, ConfigError, Mechanisms};
use v2x_core::direct;
use v2x_core::rng::mix64;
use v2x_core::scenario::Scenario;
use v2x_core::time::SimDuration;

/// The variants a sweep can compare: the paper's adaptive MAC, the 802.11p baseline
/// (at 10 Hz, and at the mean rate the adaptive MAC measured on the same seed:
/// `baseline-rate-matched`, which needs `adaptive` in the grid), each mechanism switched off in turn, the adaptive MAC with ETSI DCC (reactive or
/// adaptive) setting the beacon rate instead of the game, LTE-V2X mode 4 (`cv2x-sps`), and each revised model decision put back to
/// the first version's (one at a time, and all four: `first-version`), plus the
/// correlated channel; and the adaptive MAC and the baseline with ETSI CAMs as beacons
/// (`cam`, `baseline-cam`: `beacons.format = "cam"`, docs/messages.md).
pub const VARIANTS: &[&str] = &[
    "adaptive",
    "baseline",
    "baseline-rate-matched",
    "no-adaptive-cw",
    "no-retransmissions",
    "no-rsu-relaying",
    "no-rate-game",
    "no-power-game",
    "dcc-reactive",
    "dcc-adaptive",
    "cv2x-sps",
    "energy-cs",
    "fixed-rsu-cw",
    "no-reack",
    "aligned-game",
    "first-version",
    "correlated-channel",
    "cam",
    "baseline-cam",
];

/// A sweep file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SweepConfig {
    /// Sweep seed: every point's seed is derived from it.
    pub seed: u64,
    /// Seeds per point.
    pub seeds: u32,
    /// Simulated duration of each run [s].
    pub duration_s: f64,
    /// Radii [m].
    pub radii_m: Vec<f64>,
    /// Vehicle counts.
    pub vehicles: Vec<u32>,
    /// Variants (see [`VARIANTS`]).
    pub variants: Vec<String>,
    /// Optional base scenario file (relative to the sweep file); default: built-in.
    pub base: Option<String>,
    /// Optional shipped preset as the base scenario (instead of `base`), e.g.
    /// `realistic-80211p`; the grid sets radius, vehicles, duration and seed.
    pub base_preset: Option<String>,
    /// SUMO FCD traces (relative to the sweep file) as the grid's first axis, instead
    /// of `radii_m` × `vehicles` ([`traces`]): each point runs on its trace.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub traces: Vec<String>,
    /// The traces as read ([`SweepConfig::read_traces`]); empty before.
    #[serde(skip)]
    pub trace_axis: Vec<TraceAxis>,
}

impl Default for SweepConfig {
    fn default() -> Self {
        SweepConfig {
            seed: 2025,
            seeds: 5,
            duration_s: 60.0,
            radii_m: vec![250.0, 500.0, 1000.0],
            vehicles: vec![20, 30, 40, 50, 60, 70, 80],
            variants: VARIANTS.iter().map(std::string::ToString::to_string).collect(),
            base: None,
            base_preset: None,
            traces: Vec::new(),
            trace_axis: Vec::new(),
        }
    }
}

fn err(key: &str, value: impl std::fmt::Display, allowed: impl Into<String>) -> ConfigError {
    ConfigError::Range { key: key.to_string(), value: value.to_string(), allowed: allowed.into() }
}

impl SweepConfig {
    /// Parse a sweep file.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<SweepConfig, ConfigError> {
        let de = toml::Deserializer::new(text);
        let sw = serde_path_to_error::deserialize(de).map_err(|e| v2x_core::config::toml_error(origin, text, e))?;
        traces::check_keys(text, origin)?;
        Ok(sw)
    }

    /// Read the sweep's traces (relative to `dir`, the sweep file's directory) into
    /// `trace_axis`; nothing without traces.
    pub fn read_traces(&mut self, dir: &Path) -> Result<(), ConfigError> {
        self.trace_axis = read_traces(&self.traces, dir, self.duration_s)?;
        Ok(())
    }

    /// Check the grid.
    pub fn validate(&self) -> Result<(), ConfigError> {
        if self.seeds == 0 || self.seeds > 1000 {
            return Err(err("seeds", self.seeds, "allowed range is [1, 1000]"));
        }
        if self.trace_axis.len() != self.traces.len() {
            return Err(err("traces", format!("{:?}", self.traces), "traces read before the sweep (read_traces)"));
        }
        if self.radii_m.is_empty() {
            return Err(err("radii_m", "[]", "the grid is empty: give at least one radius"));
        }
        if self.vehicles.is_empty() {
            return Err(err("vehicles", "[]", "the grid is empty: give at least one vehicle count"));
        }
        if self.variants.is_empty() {
            return Err(err("variants", "[]", "the grid is empty: give at least one variant"));
        }
        if self.base.is_some() && self.base_preset.is_some() {
            return Err(err("base_preset", "set with base", "give either base (a file) or base_preset, not both"));
        }
        if let Some(name) = &self.base_preset {
            if Config::preset(name).is_none() {
                let names: Vec<&str> = v2x_core::config::PRESETS.iter().map(|(n, _)| *n).collect();
                return Err(err("base_preset", format!("\"{name}\""), format!("known presets: {}", names.join(", "))));
            }
        }
        // A value twice would count its runs twice (and race on their files).
        fn unique<T: PartialEq + std::fmt::Debug>(key: &str, xs: &[T]) -> Result<(), ConfigError> {
            for (i, x) in xs.iter().enumerate() {
                if xs[..i].contains(x) {
                    return Err(err(
                        &format!("{key}[{i}]"),
                        format!("{x:?}"),
                        "each grid value once: it repeats an earlier one",
                    ));
                }
            }
            Ok(())
        }
        unique("radii_m", &self.radii_m)?;
        unique("vehicles", &self.vehicles)?;
        unique("variants", &self.variants)?;
        if self.variants.iter().any(|v| v == RATE_MATCHED) && !self.variants.iter().any(|v| v == "adaptive") {
            return Err(err(
                "variants",
                format!("{:?}", self.variants),
                "baseline-rate-matched runs at the mean rate of the adaptive point with the same seed: add \"adaptive\"",
            ));
        }
        for (i, v) in self.variants.iter().enumerate() {
            if !VARIANTS.contains(&v.as_str()) {
                return Err(err(
                    &format!("variants[{i}]"),
                    format!("\"{v}\""),
                    format!("known variants: {}", VARIANTS.join(", ")),
                ));
            }
        }
        Ok(())
    }

    /// Every point of the grid, in a fixed order.
    pub fn points(&self) -> Vec<Point> {
        let mut out = Vec::new();
        for t in &self.trace_axis {
            let label = t.label.bytes().fold(0u64, |h, b| mix64(h ^ u64::from(b)));
            for variant in &self.variants {
                for k in 0..self.seeds {
                    let seed = mix64(mix64(mix64(self.seed ^ label) ^ u64::from(t.mean_present)) ^ u64::from(k)) >> 1;
                    out.push(Point {
                        radius_m: 0.0,
                        vehicles: t.mean_present,
                        variant: variant.clone(),
                        seed_index: k,
                        seed,
                        rate_hz: None,
                        trace: Some(TracePoint {
                            label: t.label.clone(),
                            sha256: t.sha256.clone(),
                            file: t.file.clone(),
                        }),
                    });
                }
            }
        }
        if !self.trace_axis.is_empty() {
            return out;
        }
        for &r in &self.radii_m {
            for &v in &self.vehicles {
                for variant in &self.variants {
                    for k in 0..self.seeds {
                        // 63 bits: a TOML integer holds it, so the point's file can be rerun.
                        let seed = mix64(mix64(mix64(self.seed ^ r.to_bits()) ^ u64::from(v)) ^ u64::from(k)) >> 1;
                        out.push(Point {
                            radius_m: r,
                            vehicles: v,
                            variant: variant.clone(),
                            seed_index: k,
                            seed,
                            rate_hz: None,
                            trace: None,
                        });
                    }
                }
            }
        }
        out
    }
}

/// One run of the grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Point {
    /// Radius [m].
    pub radius_m: f64,
    /// Vehicles.
    pub vehicles: u32,
    /// Variant.
    pub variant: String,
    /// Seed index within the point.
    pub seed_index: u32,
    /// The run's seed.
    pub seed: u64,
    /// `baseline-rate-matched`: the fixed beacon rate, the mean rate its adaptive point
    /// measured (set once that point is done) [Hz].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rate_hz: Option<f64>,
    /// On a trace sweep, the point's trace (then `radius_m` is 0 and `vehicles` the
    /// mean number present).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trace: Option<TracePoint>,
}

impl Point {
    /// A file-name-safe key.
    pub fn key(&self) -> String {
        match &self.trace {
            Some(t) => format!("{}_{}_s{}", t.label, self.variant, self.seed_index),
            None => format!("r{}_v{}_{}_s{}", self.radius_m, self.vehicles, self.variant, self.seed_index),
        }
    }

    /// The complete scenario of this point.
    pub fn config(&self, base: &Config, duration_s: f64) -> Config {
        let mut c = base.clone();
        if let Some(t) = &self.trace {
            c.vehicles.mobility = v2x_core::config::MobilityModel::SumoTrace;
            c.vehicles.count = 0;
            c.vehicles.positions.clear();
            c.vehicles.trace = v2x_core::config::TraceConfig {
                file: t.file.clone(),
                sha256: t.sha256.clone(),
                begin_s: None,
                extent_m: None,
            };
        } else {
            c.area.radius_m = self.radius_m;
            c.vehicles.count = self.vehicles;
        }
        c.duration_s = duration_s;
        c.seed = self.seed;
        apply_variant(&mut c, &self.variant);
        if let Some(rate) = self.rate_hz.filter(|_| self.variant == RATE_MATCHED) {
            c.rate_game.initial_rate_hz = rate;
        }
        c
    }
}

/// Set the mechanisms (and for the baseline, CW and rate; for the decision variants,
/// the decision) of a variant on top of the base scenario.
pub fn apply_variant(c: &mut Config, variant: &str) {
    use v2x_core::config::{CarrierSense, GameClock, MacKind, RateChange, RatePolicyName, RsuCwMode, Shadowing};
    let all = Mechanisms::default();
    let energy_cs = |c: &mut Config| c.phy.carrier_sense = CarrierSense::Energy;
    let fixed_rsu_cw = |c: &mut Config| {
        c.rsus.cw_mode = RsuCwMode::Fixed;
        c.rsus.cw = 15;
    };
    let no_reack = |c: &mut Config| c.relay.reack_duplicates = false;
    let aligned = |c: &mut Config| {
        c.rate_game.clock = GameClock::Aligned;
        c.rate_game.on_rate_change = RateChange::KeepPhase;
    };
    match variant {
        "energy-cs" => energy_cs(c),
        "fixed-rsu-cw" => fixed_rsu_cw(c),
        "no-reack" => no_reack(c),
        "aligned-game" => aligned(c),
        "first-version" => {
            energy_cs(c);
            fixed_rsu_cw(c);
            no_reack(c);
            aligned(c);
        }
        "correlated-channel" => c.propagation.shadowing = Shadowing::Correlated,
        "cam" | "baseline-cam" => c.beacons.format = v2x_core::config::BeaconFormat::Cam,
        _ => {}
    }
    c.rate_policy = match variant {
        "dcc-reactive" => Some(RatePolicyName::DccReactive),
        "dcc-adaptive" => Some(RatePolicyName::DccAdaptive),
        // A fixed rate, whatever the base scenario's policy.
        "baseline" | "baseline-rate-matched" | "baseline-cam" | "no-rate-game" | "cv2x-sps" => None,
        // Every other variant keeps the base scenario's policy.
        _ => c.rate_policy,
    };
    c.mechanisms = match variant {
        "baseline" | "baseline-rate-matched" | "baseline-cam" => {
            c.mac.cw_min_base = 15;
            c.rate_game.initial_rate_hz = 10.0;
            Mechanisms::NONE
        }
        "no-adaptive-cw" => Mechanisms { adaptive_cw: false, ..all },
        "no-retransmissions" => Mechanisms { retransmissions: false, ..all },
        "no-rsu-relaying" => Mechanisms { rsu_relaying: false, ..all },
        "no-rate-game" => Mechanisms { rate_game: false, ..all },
        "no-power-game" => Mechanisms { power_game: false, ..all },
        // LTE-V2X mode 4 at the baseline's fixed 10 Hz: none of the CSMA mechanisms.
        "cv2x-sps" => {
            c.mac.kind = MacKind::Cv2xSps;
            // LTE-V2X decides by its own SINR threshold; the error curve is 802.11p's.
            c.phy.error_model = v2x_core::config::ErrorModel::Threshold;
            c.rate_game.initial_rate_hz = 10.0;
            Mechanisms::NONE
        }
        _ => all,
    };
    if variant != "cv2x-sps" {
        c.mac.kind = MacKind::Csma;
    }
}

/// The digest of a point's complete scenario and the model version that ran it: two
/// points with the same digest are the same experiment.
pub fn scenario_digest(c: &Config) -> String {
    use sha2::Digest;
    // A trace is identified by its content (`vehicles.trace.sha256`), not where it lies.
    let mut c = c.clone();
    c.vehicles.trace.file.clear();
    let text = toml::to_string(&c).expect("a scenario serialises");
    let mut h = sha2::Sha256::new();
    h.update(concat!("v2x-emu ", env!("CARGO_PKG_VERSION"), "\n").as_bytes());
    h.update(text.as_bytes());
    v2x_record::inputs::to_hex(&h.finalize())
}

/// The digest of a point's results (summary, delay CDF, PRR rows): an edited point
/// file no longer matches it.
pub fn result_digest(r: &PointResult) -> String {
    use sha2::Digest;
    let mut h = sha2::Sha256::new();
    h.update(
        serde_json::to_string(&(&r.point, &r.summary, &r.delay_cdf, &r.prr)).expect("a point serialises").as_bytes(),
    );
    v2x_record::inputs::to_hex(&h.finalize())
}

/// What a finished point keeps.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PointResult {
    /// [`scenario_digest`] of `config` (and the version that ran it).
    #[serde(default)]
    pub scenario_digest: String,
    /// [`result_digest`] of the results below.
    #[serde(default)]
    pub result_digest: String,
    /// The point.
    pub point: Point,
    /// Its complete scenario: a finished point is reused only if this is exactly the
    /// scenario the sweep would run now (same base, duration, every key).
    pub config: Config,
    /// Its summary (as in `summary.json`).
    pub summary: serde_json::Value,
    /// Delay CDF at 1 ms steps from 0 to the deadline.
    pub delay_cdf: Vec<f64>,
    /// PRR by distance: (bin start [m], attempts, received).
    pub prr: Vec<(f64, u64, u64)>,
}

/// Run one point (direct transport).
pub fn run_point(p: &Point, base: &Config, duration_s: f64) -> Result<PointResult, ConfigError> {
    let c = p.config(base, duration_s);
    let sc = Arc::new(Scenario::new(&c)?);
    let r = direct::run(sc, |_| true);
    let mut summary = serde_json::to_value(Summary::of(&r)).expect("summary serialises");
    summary.as_object_mut().expect("object").remove("wall_time_s");
    let mut out = PointResult {
        scenario_digest: scenario_digest(&c),
        result_digest: String::new(),
        point: p.clone(),
        config: c,
        summary,
        delay_cdf: r.metrics.delay_cdf(SimDuration::from_millis(1)).into_iter().map(|(_, c)| c).collect(),
        prr: r.metrics.prr_rows().into_iter().map(|x| (x.distance_from_m, x.attempts, x.received)).collect(),
    };
    out.result_digest = result_digest(&out);
    Ok(out)
}

/// How a sweep went.
#[derive(Debug, Clone, Default)]
pub struct SweepReport {
    /// Points in the grid.
    pub total: usize,
    /// Points computed now.
    pub computed: usize,
    /// Points found finished from an earlier run, with the same scenario.
    pub reused: usize,
    /// Points found from an earlier run whose scenario differs, or that an earlier
    /// version ran (recomputed).
    pub stale: usize,
    /// Points whose file does not match its digests: edited, truncated, or written
    /// before digests (recomputed).
    pub edited: usize,
    /// Stopped before the end (the rest is computed on restart).
    pub interrupted: bool,
}

/// Where a point's files go.
pub fn point_paths(out: &Path, p: &Point) -> (PathBuf, PathBuf) {
    let dir = out.join("points");
    (dir.join(format!("{}.json", p.key())), dir.join(format!("{}.toml", p.key())))
}

/// Run every point not finished yet, in parallel over `jobs` threads, once `admit`
/// (the process's memory check) accepts `jobs` of the largest point at once.
pub fn run_sweep(
    sw: &SweepConfig,
    base: &Config,
    out: &Path,
    jobs: usize,
    admit: &dyn Fn(&v2x_core::budget::MemoryEstimate) -> Result<(), v2x_core::budget::TooBig>,
    stop: &AtomicBool,
    on_done: &(dyn Fn(usize, usize) + Sync),
) -> anyhow::Result<(SweepReport, Vec<PointResult>)> {
    use anyhow::Context;
    sw.validate()?;
    std::fs::create_dir_all(out.join("points")).with_context(|| format!("creating {}", out.display()))?;
    let points = sw.points();
    // Validate every point's scenario up front: a bad grid fails before any work.
    for p in &points {
        let sc = Scenario::new(&p.config(base, sw.duration_s)).with_context(|| format!("sweep point {}", p.key()))?;
        if sc.vehicles > sc.emulated {
            anyhow::bail!(
                "sweep point {}: the base scenario has external vehicles ([[vehicles.external]]): a sweep runs emulated vehicles only (external ones need a paced ros2 run)",
                p.key()
            );
        }
    }
    // `jobs` points run at once: the largest of them, `jobs` times, must fit.
    let largest = points
        .iter()
        .filter_map(|p| Scenario::new(&p.config(base, sw.duration_s)).ok())
        .map(|sc| v2x_core::budget::estimate(&sc, v2x_core::budget::Hosting::Direct))
        .max_by_key(v2x_core::budget::MemoryEstimate::total);
    if let Some(e) = largest {
        let parallel = v2x_core::budget::MemoryEstimate {
            parts: vec![(
                format!("{} points at once, the largest {}", jobs.max(1), e.describe()),
                e.total() * jobs.max(1) as u64,
            )],
        };
        admit(&parallel).context("the sweep does not fit: use fewer --jobs")?;
    }
    let mut points = points;
    let mut results: Vec<Option<PointResult>> = vec![None; points.len()];
    let mut report = SweepReport { total: points.len(), ..SweepReport::default() };
    let batch = Batch { sw, base, out, jobs, stop, on_done, done: std::sync::atomic::AtomicUsize::new(0) };
    // First every point that depends on no other, then the rate-matched baseline at the
    // mean rate its adaptive point (same radius, vehicles and seed) measured.
    let (matched, first): (Vec<usize>, Vec<usize>) =
        (0..points.len()).partition(|&i| points[i].variant == RATE_MATCHED);
    batch.run(&points, &first, &mut results, &mut report)?;
    let mut ready = Vec::new();
    for &i in &matched {
        let p = &points[i];
        let reference = points.iter().zip(&results).find_map(|(q, r)| {
            (q.variant == "adaptive"
                && q.radius_m == p.radius_m
                && q.vehicles == p.vehicles
                && q.trace == p.trace
                && q.seed_index == p.seed_index)
                .then_some(r.as_ref())
                .flatten()
        });
        let rate =
            reference.and_then(|r| r.summary.pointer("/mean_beacon_rate_hz").and_then(serde_json::Value::as_f64));
        if let Some(rate) = rate {
            // The fixed rate's allowed range ([0.01, 1000] Hz).
            points[i].rate_hz = Some(rate.clamp(0.01, 1000.0));
            ready.push(i);
        }
    }
    batch.run(&points, &ready, &mut results, &mut report)?;
    report.interrupted = results.iter().any(std::option::Option::is_none);
    Ok((report, results.into_iter().flatten().collect()))
}

/// The variant that runs the baseline at its adaptive point's mean beacon rate.
pub const RATE_MATCHED: &str = "baseline-rate-matched";

/// What running a batch of points needs.
struct Batch<'a> {
    sw: &'a SweepConfig,
    base: &'a Config,
    out: &'a Path,
    jobs: usize,
    stop: &'a AtomicBool,
    on_done: &'a (dyn Fn(usize, usize) + Sync),
    /// Points finished so far (reused or computed), for `on_done`.
    done: std::sync::atomic::AtomicUsize,
}

impl Batch<'_> {
    /// Reuse or compute the points `which` of `points` into `results`, counting them in
    /// `report`.
    fn run(
        &self,
        points: &[Point],
        which: &[usize],
        results: &mut [Option<PointResult>],
        report: &mut SweepReport,
    ) -> anyhow::Result<()> {
        use anyhow::Context;
        use rayon::prelude::*;
        let (sw, base, out) = (self.sw, self.base, self.out);
        let mut todo = Vec::new();
        let (mut stale, mut edited) = (0, 0);
        for &i in which {
            let p = &points[i];
            let (json, _) = point_paths(out, p);
            let Ok(text) = std::fs::read_to_string(&json) else {
                todo.push(i);
                continue;
            };
            let want = scenario_digest(&p.config(base, sw.duration_s));
            match serde_json::from_str::<PointResult>(&text) {
                Ok(r) if r.result_digest != result_digest(&r) || r.scenario_digest != scenario_digest(&r.config) => {
                    tracing::warn!(
                        "sweep point {}: {} does not match its digests (edited?): recomputing it",
                        p.key(),
                        json.display()
                    );
                    edited += 1;
                    todo.push(i);
                }
                Ok(r) if r.point == *p && r.scenario_digest == want => results[i] = Some(r),
                Ok(_) => {
                    stale += 1;
                    todo.push(i);
                }
                Err(e) => {
                    tracing::warn!("sweep point {}: {} is unreadable ({e}): recomputing it", p.key(), json.display());
                    edited += 1;
                    todo.push(i);
                }
            }
        }
        let reused = which.len() - todo.len();
        if stale > 0 {
            tracing::warn!(
                "{stale} finished points in {} were run with another scenario or version: recomputing them",
                out.display()
            );
        }
        self.done.fetch_add(reused, Ordering::Relaxed);
        let pool = rayon::ThreadPoolBuilder::new().num_threads(self.jobs.max(1)).build()?;
        let computed: Vec<(usize, anyhow::Result<PointResult>)> = pool.install(|| {
            todo.par_iter()
                .filter_map(|&i| {
                    if self.stop.load(Ordering::Relaxed) {
                        return None;
                    }
                    let p = &points[i];
                    let r = (|| -> anyhow::Result<PointResult> {
                        let (json, toml_path) = point_paths(out, p);
                        let c = p.config(base, sw.duration_s);
                        std::fs::write(&toml_path, toml::to_string_pretty(&c)?)?;
                        let r = run_point(p, base, sw.duration_s)?;
                        let tmp = json.with_extension("json.tmp");
                        std::fs::write(&tmp, serde_json::to_string(&r)?)?;
                        std::fs::rename(&tmp, &json)?;
                        Ok(r)
                    })();
                    let n = self.done.fetch_add(1, Ordering::Relaxed) + 1;
                    (self.on_done)(n, points.len());
                    Some((i, r))
                })
                .collect()
        });
        report.computed += computed.len();
        report.reused += reused;
        report.stale += stale;
        report.edited += edited;
        for (i, r) in computed {
            results[i] = Some(r.with_context(|| format!("sweep point {}", points[i].key()))?);
        }
        Ok(())
    }
}

/// The metrics aggregated over seeds, with the summary.json path of each.
pub const METRICS: &[(&str, &str)] = &[
    ("blr", "/blr"),
    ("blr_awareness", "/awareness/blr"),
    ("prr_within_budget", "/prr_within_budget"),
    ("lost_sinr_collision", "/drop_causes/sinr_collision"),
    ("lost_receiver_busy", "/drop_causes/receiver_busy"),
    ("lost_half_duplex", "/drop_causes/half_duplex"),
    ("lost_below_snr", "/drop_causes/below_snr"),
    ("lost_late", "/drop_causes/late"),
    ("lost_never_sent", "/drop_causes/never_sent"),
    ("pairs_intended", "/pairs/intended"),
    ("delay_mean_s", "/delay_s/mean"),
    ("delay_p50_s", "/delay_s/p50"),
    ("delay_p85_s", "/delay_s/p85"),
    ("delay_p95_s", "/delay_s/p95"),
    ("delay_p99_s", "/delay_s/p99"),
    ("cbr_mean", "/cbr_mean"),
    ("cbr_p95", "/cbr_p95"),
    ("cbr_max", "/cbr_max"),
    ("mean_beacon_rate_hz", "/mean_beacon_rate_hz"),
    ("mean_rsu_power_dbm", "/mean_rsu_power_dbm"),
    ("mean_n_est", "/mean_n_est"),
    ("mean_cw", "/mean_cw"),
    ("frames_transmitted", "/frames/transmitted"),
    ("collisions", "/frames/collisions"),
    ("retransmissions", "/frames/retransmissions"),
    ("relays", "/frames/relays"),
    ("inter_packet_gap_mean_s", "/inter_packet_gap_s/mean"),
    ("peak_aoi_mean_s", "/peak_aoi_s/mean"),
    ("delivered_per_neighbour_hz", "/awareness/delivered_per_neighbour_hz"),
    ("awareness_pir_mean_s", "/awareness/inter_packet_gap_s/mean"),
    ("awareness_pir_p95_s", "/awareness/inter_packet_gap_s/p95"),
    ("awareness_pir_p99_s", "/awareness/inter_packet_gap_s/p99"),
    ("awareness_gaps_over_1s", "/awareness/gaps_over_1s"),
    ("peak_aoi_p99_s", "/peak_aoi_s/p99"),
];

/// Mean and half-width of the 95 % confidence interval (Student t) of a sample.
pub fn mean_ci95(xs: &[f64]) -> (f64, f64) {
    let n = xs.len();
    if n == 0 {
        return (f64::NAN, f64::NAN);
    }
    let mean = xs.iter().sum::<f64>() / n as f64;
    if n == 1 {
        return (mean, 0.0);
    }
    let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    // t(0.975, n − 1)
    const T: [f64; 30] = [
        12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
        2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042,
    ];
    let t = if n - 1 <= 30 { T[n - 2] } else { 1.96 };
    (mean, t * (var / n as f64).sqrt())
}

/// A group of the grid: (radius bits, vehicles, variant).
pub type GroupKey = (u64, u32, String);

/// One aggregated row of `summary.csv`.
#[derive(Debug, Clone, Serialize)]
pub struct AggRow {
    /// Radius [m].
    pub radius_m: f64,
    /// Vehicles.
    pub vehicles: u32,
    /// Variant.
    pub variant: String,
    /// Metric name.
    pub metric: String,
    /// Seeds.
    pub n: usize,
    /// Mean over seeds.
    pub mean: f64,
    /// Half-width of the 95 % confidence interval.
    pub ci95: f64,
}

/// Group results by (radius, vehicles, variant), in grid order.
pub fn group(results: &[PointResult]) -> BTreeMap<GroupKey, Vec<&PointResult>> {
    let mut g: BTreeMap<GroupKey, Vec<&PointResult>> = BTreeMap::new();
    for r in results {
        let p = &r.point;
        g.entry((p.radius_m.to_bits(), p.vehicles, p.variant.clone())).or_default().push(r);
    }
    g
}

/// Aggregate every metric over seeds.
pub fn aggregate(results: &[PointResult]) -> Vec<AggRow> {
    let mut rows = Vec::new();
    for ((r, v, variant), rs) in group(results) {
        for (name, path) in METRICS {
            let xs: Vec<f64> =
                rs.iter().filter_map(|x| x.summary.pointer(path).and_then(serde_json::Value::as_f64)).collect();
            let (mean, ci95) = mean_ci95(&xs);
            rows.push(AggRow {
                radius_m: f64::from_bits(r),
                vehicles: v,
                variant: variant.clone(),
                metric: name.to_string(),
                n: xs.len(),
                mean,
                ci95,
            });
        }
    }
    rows
}

/// One row of `runs.csv`: every point with its main metrics.
#[derive(Debug, Clone, Serialize)]
pub struct RunRow {
    /// Radius [m].
    pub radius_m: f64,
    /// Vehicles.
    pub vehicles: u32,
    /// Variant.
    pub variant: String,
    /// Seed index.
    pub seed_index: u32,
    /// Seed (pass to `v2x-emu run --seed`, or use the point's TOML).
    pub seed: u64,
    /// Area-wide BLR (NaN if no pair was evaluated).
    pub blr: f64,
    /// BLR within the awareness range (NaN if no pair was evaluated).
    pub blr_awareness: f64,
    /// Mean delay [s].
    pub delay_mean_s: f64,
    /// p85 delay [s].
    pub delay_p85_s: f64,
    /// Mean CBR.
    pub cbr_mean: f64,
    /// Beacon rate [Hz].
    pub mean_beacon_rate_hz: f64,
    /// Frames on air.
    pub frames_transmitted: u64,
}

/// `runs.csv` rows.
pub fn run_rows(results: &[PointResult]) -> Vec<RunRow> {
    results
        .iter()
        .map(|r| {
            let f = |p: &str| r.summary.pointer(p).and_then(serde_json::Value::as_f64).unwrap_or(f64::NAN);
            RunRow {
                radius_m: r.point.radius_m,
                vehicles: r.point.vehicles,
                variant: r.point.variant.clone(),
                seed_index: r.point.seed_index,
                seed: r.point.seed,
                blr: f("/blr"),
                blr_awareness: f("/awareness/blr"),
                delay_mean_s: f("/delay_s/mean"),
                delay_p85_s: f("/delay_s/p85"),
                cbr_mean: f("/cbr_mean"),
                mean_beacon_rate_hz: f("/mean_beacon_rate_hz"),
                frames_transmitted: r
                    .summary
                    .pointer("/frames/transmitted")
                    .and_then(serde_json::Value::as_u64)
                    .unwrap_or(0),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ci_of_known_sample() {
        let (m, h) = mean_ci95(&[1.0, 2.0, 3.0, 4.0, 5.0]);
        assert!((m - 3.0).abs() < 1e-12);
        // sd = sqrt(2.5), t(0.975, 4) = 2.776
        assert!((h - 2.776 * (2.5f64 / 5.0).sqrt()).abs() < 1e-9);
        assert_eq!(mean_ci95(&[7.0]), (7.0, 0.0));
    }

    #[test]
    fn seeds_do_not_depend_on_the_variant() {
        let sw = SweepConfig { variants: vec!["adaptive".into(), "baseline".into()], seeds: 2, ..Default::default() };
        let pts = sw.points();
        assert_eq!(pts.len(), 3 * 7 * 2 * 2);
        let a: Vec<u64> = pts.iter().filter(|p| p.variant == "adaptive").map(|p| p.seed).collect();
        let b: Vec<u64> = pts.iter().filter(|p| p.variant == "baseline").map(|p| p.seed).collect();
        assert_eq!(a, b);
        let mut uniq = a.clone();
        uniq.sort_unstable();
        uniq.dedup();
        assert_eq!(uniq.len(), a.len(), "every (radius, vehicles, seed index) has its own seed");
    }

    #[test]
    fn every_shipped_sweep_is_valid_and_docs_figures_sh_runs_it() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let figures = std::fs::read_to_string(root.join("docs/figures.sh")).unwrap();
        let mut n = 0;
        for entry in std::fs::read_dir(root.join("config/sweeps")).unwrap() {
            let path = entry.unwrap().path();
            let name = path.file_stem().unwrap().to_string_lossy().into_owned();
            let text = std::fs::read_to_string(&path).unwrap();
            let mut sw = SweepConfig::from_toml_str(&text, &path.display().to_string()).unwrap();
            v2x_sumo::install();
            sw.read_traces(path.parent().unwrap()).unwrap_or_else(|e| panic!("{name}: {e}"));
            sw.validate().unwrap_or_else(|e| panic!("{name}: {e}"));
            let base = match &sw.base_preset {
                Some(p) => Config::preset(p).unwrap(),
                None => Config::default(),
            };
            for p in sw.points() {
                p.config(&base, sw.duration_s).validate().unwrap_or_else(|e| panic!("{name} {}: {e}", p.key()));
            }
            assert!(figures.contains(&format!(" {name}")), "docs/figures.sh does not run {name}");
            n += 1;
        }
        assert!(n >= 9, "{n} sweep files");
    }

    #[test]
    fn bad_sweeps_are_rejected() {
        let e = SweepConfig::from_toml_str("variants = [\"adaptive\", \"fast\"]", "t").unwrap().validate().unwrap_err();
        assert!(e.to_string().contains("variants[1]") && e.to_string().contains("baseline"), "{e}");
        let e = SweepConfig::from_toml_str("vehicles = []", "t").unwrap().validate().unwrap_err();
        assert!(e.to_string().contains("empty"), "{e}");
        let e = SweepConfig::from_toml_str("radius = [1]", "t").unwrap_err();
        assert!(e.to_string().contains("radius"), "{e}");
    }
}
