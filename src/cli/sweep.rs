//! `v2x-emu sweep`: a grid of runs on the direct transport, with its CSVs and figures.

use anyhow::{bail, Context, Result};
use clap::Args;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;
use v2x_core::config::Config;

#[derive(Args)]
pub(crate) struct SweepArgs {
    /// Sweep file; default config/sweeps/paper.toml (built in).
    #[arg(long)]
    pub(crate) config: Option<PathBuf>,
    /// Output directory (points/, runs.csv, summary.csv, figures/).
    #[arg(long, default_value = "sweep-out")]
    pub(crate) out: PathBuf,
    /// Parallel runs; default: the number of cores.
    #[arg(long)]
    pub(crate) jobs: Option<usize>,
    /// No progress bar.
    #[arg(long, short)]
    pub(crate) quiet: bool,
}

pub(crate) fn cmd_sweep(a: SweepArgs) -> Result<()> {
    use v2x_emu::lab::sweep::{self, SweepConfig};
    let jobs = a.jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, std::num::NonZero::get));
    if jobs == 0 || jobs > 1024 {
        bail!("--jobs {jobs}: allowed range is [1, 1024]");
    }
    let (mut sw, origin_dir) = match &a.config {
        Some(p) => {
            let text = v2x_record::files::read_text_file(p)?;
            (SweepConfig::from_toml_str(&text, &p.display().to_string())?, p.parent().map(std::path::Path::to_path_buf))
        }
        None => (
            SweepConfig::from_toml_str(include_str!("../../config/sweeps/paper.toml"), "config/sweeps/paper.toml")?,
            None,
        ),
    };
    sw.read_traces(origin_dir.as_deref().unwrap_or(std::path::Path::new(".")))?;
    sw.validate()?;
    let base = match (&sw.base, &sw.base_preset) {
        (Some(b), _) => {
            let p = origin_dir.clone().unwrap_or_default().join(b);
            v2x_record::files::config_from_file(&p)?
        }
        (None, Some(name)) => {
            let mut c = Config::preset(name).with_context(|| format!("unknown preset `{name}`"))?;
            // The trace's digest is part of every point's identity.
            v2x_record::files::locate_trace(&mut c, std::path::Path::new(v2x_core::config::PRESET_DIR))?;
            c
        }
        (None, None) => Config::default(),
    };
    let stop = Arc::new(AtomicBool::new(false));
    {
        let stop = stop.clone();
        let _ = ctrlc::set_handler(move || {
            if stop.swap(true, Ordering::SeqCst) {
                std::process::exit(130);
            }
            eprintln!("\ninterrupted: finishing the running points; restart the same command to resume");
        });
    }
    let total = sw.points().len();
    let bar = (!a.quiet && std::io::stderr().is_terminal()).then(|| {
        let b = indicatif::ProgressBar::new(total as u64);
        b.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} runs  [{elapsed_precise}, eta {eta}]")
                .expect("valid template"),
        );
        b
    });
    let t0 = Instant::now();
    let on_done = |n: usize, _total: usize| {
        if let Some(b) = &bar {
            b.set_position(n as u64);
        }
    };
    let (report, results) =
        sweep::run_sweep(&sw, &base, &a.out, jobs, &|e| crate::sys::admit_run(e, None), &stop, &on_done)?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let mut w = csv::Writer::from_path(a.out.join("runs.csv"))?;
    for r in sweep::run_rows(&results) {
        w.serialize(r)?;
    }
    w.flush()?;
    let mut w = csv::Writer::from_path(a.out.join("summary.csv"))?;
    for r in sweep::aggregate(&results) {
        w.serialize(r)?;
    }
    w.flush()?;
    if !sw.trace_axis.is_empty() {
        // Which trace each row's `vehicles` (the mean present; radius_m 0) stands for.
        let mut w = csv::Writer::from_path(a.out.join("traces.csv"))?;
        w.write_record(["label", "vehicles_present_mean", "vehicles_present_max", "vehicles", "sha256", "file"])?;
        for t in &sw.trace_axis {
            let (mean, max, n) = (t.mean_present.to_string(), t.max_present.to_string(), t.vehicles.to_string());
            w.write_record([t.label.as_str(), &mean, &max, &n, &t.sha256, &t.file])?;
        }
        w.flush()?;
    }
    if report.interrupted {
        println!(
            "sweep interrupted: {} of {} runs done ({} now, {} reused); run the same command again to resume",
            report.computed + report.reused,
            report.total,
            report.computed,
            report.reused
        );
        std::process::exit(130);
    }
    let figs = sweep::figures(&results, &sw, &a.out.join("figures"))?;
    println!(
        "sweep: {} runs ({} computed, {} reused, {} stale recomputed, {} edited recomputed) on {} threads in {:.1} s; {} figures (PNG and SVG) in {}",
        report.total,
        report.computed,
        report.reused,
        report.stale,
        report.edited,
        jobs,
        t0.elapsed().as_secs_f64(),
        figs.len(),
        a.out.join("figures").display()
    );
    println!("  tidy CSVs: {} and {}", a.out.join("runs.csv").display(), a.out.join("summary.csv").display());
    println!("  rerun a point alone: v2x-emu run --transport direct --config {}/points/<key>.toml", a.out.display());
    Ok(())
}
