//! `v2x-emu bench`: the real-time factor of the standard cases on both transports,
//! side by side with the floors under them and the targets they are held to
//! ([`targets`]). The direct tables are in [`direct`], the ros2 ones in [`ros2`].

mod direct;
mod ros2;
mod targets;

use anyhow::{bail, Result};
use clap::{Args, ValueEnum};
use std::sync::Arc;
use std::time::Instant;
use targets::Measured;
use v2x_core::config::Config;
use v2x_core::scenario::Scenario;

#[derive(Args)]
pub(crate) struct BenchArgs {
    /// Repetitions per case (the best is reported).
    #[arg(long, default_value_t = 3)]
    pub(crate) repeat: u32,
    /// Simulated duration per case [s].
    #[arg(long, default_value_t = 60.0)]
    pub(crate) duration: f64,
    /// Seed.
    #[arg(long, default_value_t = 1)]
    pub(crate) seed: u64,
    /// Which transports to measure (ros2 speaks DDS: run it inside lo-netns here).
    #[arg(long, value_enum, default_value = "both")]
    pub(crate) transport: BenchTransport,
    /// Add the scale cases: 10 000 vehicles on the direct transport (2 s simulated),
    /// 200 / 500 / 1 000 / 2 000 vehicles on ros2 in one process (long: minutes per
    /// case; a case that cannot start, such as 2 000 nodes above the descriptor limit,
    /// is reported), and 2 000 vehicles as three processes (5 s simulated).
    #[arg(long)]
    pub(crate) scale: bool,
    /// Measure reading this SUMO FCD trace instead: the index pass and streaming every
    /// step, in CPU time (what a trace run adds to the model's own cost).
    #[arg(long, value_name = "FCD")]
    pub(crate) trace: Option<std::path::PathBuf>,
    /// Measure the live coupling instead: SUMO on this .sumocfg stepped every 100 ms
    /// over TraCI for --duration, every vehicle's state read and written as a trace;
    /// the CPU time of this client and of SUMO, per step.
    #[arg(long, value_name = "SUMOCFG", conflicts_with = "trace")]
    pub(crate) sumo: Option<std::path::PathBuf>,
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum BenchTransport {
    Direct,
    Ros2,
    Both,
}

/// Every table of the transports asked for, then the targets.
pub(crate) fn cmd_bench(a: BenchArgs) -> Result<()> {
    if a.repeat == 0 || a.repeat > 1000 {
        bail!("--repeat {}: allowed range is [1, 1000]", a.repeat);
    }
    if !(a.duration.is_finite() && a.duration > 1.0 && a.duration <= 3600.0) {
        bail!("--duration {}: allowed range is (1, 3600] s", a.duration);
    }
    if let Some(t) = &a.trace {
        return bench_trace(t, a.repeat);
    }
    if let Some(cfg) = &a.sumo {
        return bench_sumo(cfg, a.duration, a.repeat);
    }
    let mut m = Measured::default();
    if a.transport != BenchTransport::Ros2 {
        direct::run(&a, &mut m)?;
    }
    if a.transport != BenchTransport::Direct {
        ros2::run(&a, &mut m)?;
    }
    m.print(a.scale, a.transport);
    Ok(())
}

/// CPU time of this process so far [s].
fn cpu_s() -> f64 {
    let u = rusage();
    let tv = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    tv(u.ru_utime) + tv(u.ru_stime)
}

/// The resource usage of this process so far (zeros if it cannot be read).
fn rusage() -> libc::rusage {
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    // SAFETY: getrusage writes the struct passed.
    if unsafe { libc::getrusage(libc::RUSAGE_SELF, &raw mut u) } != 0 {
        return unsafe { std::mem::zeroed() };
    }
    u
}

/// The cost of reading a trace: the index pass, then every step streamed (best of
/// `repeat`, CPU seconds), per step and per vehicle sample.
fn bench_trace(path: &std::path::Path, repeat: u32) -> Result<()> {
    use v2x_core::trace::StepSource;
    let req = v2x_core::trace::TraceRequest {
        file: path.display().to_string(),
        sha256: String::new(),
        begin_s: None,
        duration_s: 1e9,
    };
    let (mut best_index, mut best_stream) = (f64::INFINITY, f64::INFINITY);
    let (mut steps, mut samples, mut vehicles) = (0u64, 0u64, 0usize);
    for _ in 0..repeat {
        let c0 = cpu_s();
        let (ix, names) = v2x_sumo::fcd::index(&req)?;
        let c1 = cpu_s();
        let mut s = v2x_sumo::fcd::Steps::open(&req, &ix, names)?;
        (steps, samples, vehicles) = (0, 0, ix.vehicles.len());
        while let Some(st) = s.next_step().map_err(anyhow::Error::msg)? {
            steps += 1;
            samples += st.samples.len() as u64;
        }
        let c2 = cpu_s();
        best_index = best_index.min(c1 - c0);
        best_stream = best_stream.min(c2 - c1);
    }
    let bytes = std::fs::metadata(path)?.len();
    println!("trace {}: {} bytes, {vehicles} vehicles, {steps} steps, {samples} samples", path.display(), bytes);
    println!(
        "  index pass {:.3} s CPU, stream {:.3} s CPU ({:.1} µs per step, {:.2} µs per sample; best of {repeat})",
        best_index,
        best_stream,
        best_stream * 1e6 / steps.max(1) as f64,
        best_stream * 1e6 / samples.max(1) as f64
    );
    Ok(())
}

/// The cost of the live coupling: SUMO stepped over TraCI every 100 ms, every vehicle's
/// position, speed and angle read and written (best of `repeat`, CPU seconds of this
/// client and of SUMO, per step).
fn bench_sumo(cfg: &std::path::Path, duration_s: f64, repeat: u32) -> Result<()> {
    let dir = std::env::temp_dir().join(format!("v2x-bench-sumo-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    let fcd = dir.join("bench.fcd.xml");
    let measured = measure_sumo(cfg, &fcd, duration_s, repeat);
    let _ = std::fs::remove_dir_all(&dir);
    measured
}

fn measure_sumo(cfg: &std::path::Path, fcd: &std::path::Path, duration_s: f64, repeat: u32) -> Result<()> {
    let (mut best_client, mut best_sumo, mut best_wall) = (f64::INFINITY, f64::INFINITY, f64::INFINITY);
    let mut rec = v2x_sumo::launch::Recorded::default();
    for _ in 0..repeat {
        let (c0, w0) = (cpu_s(), std::time::Instant::now());
        rec = v2x_sumo::launch::record_trace(cfg, fcd, (None, duration_s), 0.1, &|_, _| {})?;
        best_client = best_client.min(cpu_s() - c0);
        best_wall = best_wall.min(w0.elapsed().as_secs_f64());
        best_sumo = best_sumo.min(rec.sumo_cpu_s);
    }
    let per = |s: f64| s * 1e3 / rec.steps.max(1) as f64;
    println!(
        "SUMO over TraCI, {}: {duration_s} s in {} steps, {} samples, at most {} vehicles at once",
        cfg.display(),
        rec.steps,
        rec.samples,
        rec.max_vehicles
    );
    println!(
        "  client {:.3} s CPU ({:.3} ms per step, {:.2} µs per sample), SUMO {:.3} s CPU ({:.3} ms per step), wall {:.3} s (best of {repeat})",
        best_client,
        per(best_client),
        best_client * 1e6 / rec.samples.max(1) as f64,
        best_sumo,
        per(best_sumo),
        best_wall
    );
    Ok(())
}

/// The default scenario (Table I) with `vehicles` in a circle of `radius_m`, for the
/// bench's duration and seed.
fn scenario(a: &BenchArgs, vehicles: u32, radius_m: f64) -> Result<Arc<Scenario>> {
    let mut c = Config::default();
    c.vehicles.count = vehicles;
    c.area.radius_m = radius_m;
    c.duration_s = a.duration;
    c.seed = a.seed;
    Ok(Arc::new(Scenario::new(&c)?))
}

/// The best wall time [s] of `repeat` direct runs of a scenario, and the last run.
fn best_direct_run(sc: &Arc<Scenario>, repeat: u32) -> (f64, v2x_core::direct::DirectNetwork) {
    let once = || {
        let t0 = Instant::now();
        let mut net = v2x_core::direct::DirectNetwork::new(sc.clone());
        net.run_until_end(|_| true);
        (t0.elapsed().as_secs_f64(), net)
    };
    let (mut best, mut last) = once();
    for _ in 1..repeat {
        let (w, net) = once();
        best = best.min(w);
        last = net;
    }
    (best, last)
}

/// A direct run with its wall time (the core has no clock).
fn timed_direct(sc: Arc<Scenario>) -> v2x_core::run::RunResult {
    let t0 = Instant::now();
    let mut r = v2x_core::direct::run(sc, |_| true);
    r.wall_time_s = t0.elapsed().as_secs_f64();
    r
}

/// The arithmetic floor of a run with `links` link evaluations: the time one thread
/// takes for the link arithmetic alone (distance, the link's counter-based draws, the
/// LOS state, path loss and linear gain, summed so that nothing is optimised away),
/// measured on up to 20 M links spread over the scenario's area and scaled [s].
fn link_floor_s(sc: &Scenario, links: f64) -> f64 {
    let n = sc.nodes().max(2) as usize;
    let r = sc.grid.radius_m;
    // Node positions on a sunflower spiral filling the area (uniform density).
    let (xs, ys): (Vec<f64>, Vec<f64>) = (0..n)
        .map(|i| {
            let (rho, phi) = (r * ((i as f64 + 0.5) / n as f64).sqrt(), i as f64 * 2.399_963);
            (rho * phi.cos(), rho * phi.sin())
        })
        .unzip();
    let frames = (links.clamp(1.0, 2e7) / (n - 1) as f64).ceil().max(1.0) as usize;
    let key = v2x_core::rng::link_key(sc.seed);
    let prop = &sc.propagation;
    let t0 = Instant::now();
    let mut acc = 0.0f64;
    for f in 0..frames {
        let i = f % n;
        let fk = v2x_core::rng::frame_key(key, i as u32, (f / n) as u64);
        let (xi, yi) = (xs[i], ys[i]);
        for j in (0..n).filter(|&j| j != i) {
            let (dx, dy) = (xs[j] - xi, ys[j] - yi);
            let d = (dx * dx + dy * dy).sqrt();
            let (los, g) = prop.draw_gain(d, false, &mut v2x_core::rng::LinkRng::new(fk, j as u32));
            acc += g + f64::from(u8::from(los));
        }
    }
    let sample = (frames * (n - 1)) as f64;
    std::hint::black_box(acc);
    t0.elapsed().as_secs_f64() * links / sample
}

/// Peak resident memory of this process so far [MB].
fn peak_rss_mb() -> f64 {
    match rusage().ru_maxrss {
        0 => f64::NAN,
        kb => kb as f64 / 1024.0,
    }
}
