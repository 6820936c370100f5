//! `v2x-emu run`: one emulation, all in one process (both transports), and its replay.

use super::args::*;
use super::{progress_bar, stop_on_signals};
use anyhow::{bail, Context, Result};
use clap::Args;
use std::path::PathBuf;
use std::sync::atomic::Ordering;
use std::sync::Arc;
use std::time::Instant;
use v2x_core::direct;
use v2x_core::scenario::Scenario;
use v2x_emu::lab::output::{write_outputs, Summary};
use v2x_ros2::{self as ros2};

/// A run driven by SUMO in lock step (`--sumo SUMOCFG`): the scenario on SUMO's
/// network, and its live trace, which steps SUMO as the run reads on and writes what
/// SUMO gives into the outputs (`sumo.fcd.xml`).
struct WithSumo {
    config: v2x_core::config::Config,
    trace: v2x_core::trace::Trace,
    stats: Arc<std::sync::Mutex<v2x_sumo::live::LiveStats>>,
}

fn with_sumo(
    mut config: v2x_core::config::Config,
    cfg: &std::path::Path,
    (from_s, slots): (Option<f64>, Option<u32>),
    out: Option<&std::path::Path>,
    quiet: bool,
) -> Result<WithSumo> {
    let Some(out) = out else {
        bail!("--sumo records what SUMO gives into the run's outputs, for its replay: give --out DIR");
    };
    v2x_emu::lab::output::prepare_dir(out)?;
    let out = std::path::absolute(out).with_context(|| format!("--out {}", out.display()))?;
    let fcd = out.join("sumo.fcd.xml");
    let step_s = 0.1;
    let slots = if let Some(n) = slots {
        n as usize
    } else {
        // A dry run (SUMO alone) counts the vehicles that enter; an ego may hold traffic
        // back, rarely forward: a margin.
        if !quiet {
            eprintln!("counting the vehicles SUMO lets enter in {} s (a dry run) ...", config.duration_s);
        }
        let dry = out.join(".sumo-dry.fcd.xml");
        let rec = v2x_sumo::launch::record_trace(cfg, &dry, (from_s, config.duration_s), step_s, &|_, _| {});
        let _ = std::fs::remove_file(&dry);
        let n = rec?.entered;
        n + (n / 4).max(4)
    };
    let egos: Vec<(v2x_core::protocol::NodeId, String)> = config
        .vehicles
        .external
        .iter()
        .enumerate()
        .filter_map(|(i, e)| e.sumo_id.clone().map(|s| ((slots + i) as v2x_core::protocol::NodeId, s)))
        .collect();
    let roster = Arc::new(v2x_core::trace::Roster::new(slots));
    let opts = v2x_sumo::live::LiveOptions {
        cfg: cfg.to_path_buf(),
        fcd: fcd.clone(),
        from_s,
        duration_s: config.duration_s,
        step_s,
        egos,
    };
    let (live, info) = v2x_sumo::live::Live::start(&opts, Arc::clone(&roster))?;
    let stats = live.stats();
    if !quiet {
        eprintln!(
            "SUMO in lock step: {} node ids for its vehicles, network x [{:.1}, {:.1}] m, y [{:.1}, {:.1}] m",
            slots, info.extent_m[0], info.extent_m[2], info.extent_m[1], info.extent_m[3]
        );
    }
    config.vehicles.mobility = v2x_core::config::MobilityModel::SumoTrace;
    config.vehicles.count = slots as u32;
    config.vehicles.positions.clear();
    config.vehicles.trace = v2x_core::config::TraceConfig {
        file: fcd.display().to_string(),
        extent_m: Some(info.extent_m),
        ..Default::default()
    };
    let trace = v2x_core::trace::Trace::with_roster(info, Box::new(live), roster);
    Ok(WithSumo { config, trace, stats })
}

#[derive(Args)]
pub(crate) struct RunArgs {
    #[command(flatten)]
    pub(crate) scenario: ScenarioArgs,
    /// Transport carrying the node/channel protocol: every node a ROS 2 node on DDS
    /// (ros2), or all machines in one thread (direct).
    #[arg(long, value_enum, default_value = "ros2")]
    pub(crate) transport: TransportArg,
    /// Threads that evaluate each frame's links (scenarios of 384 nodes or more; the
    /// results are identical for any count). 1 by default: on 2 cores, waking a pool
    /// for every frame costs more than it saves (docs/performance.md)
    #[arg(long, default_value_t = 1)]
    pub(crate) link_threads: usize,
    #[command(flatten)]
    pub(crate) ros2: Ros2Args,
    /// Output directory for summary.json, the CSVs, scenario.toml and
    /// external_inputs.jsonl (with --replay, default DIR/replay).
    #[arg(long)]
    pub(crate) out: Option<PathBuf>,
    /// Drive the vehicles with SUMO in lock step: run the pinned `sumo` on this
    /// .sumocfg over TraCI on 127.0.0.1, stepped every 100 ms as the run reaches each
    /// step (the run is the clock; --pace applies), with each SUMO vehicle a node while
    /// it is on the roads. What SUMO gives is written into the outputs as a trace
    /// (sumo.fcd.xml), so --replay needs no SUMO. An external vehicle with `sumo_id`
    /// is an ego: its pose is pushed into SUMO each step.
    #[arg(long, value_name = "SUMOCFG", conflicts_with = "replay")]
    pub(crate) sumo: Option<PathBuf>,
    /// With --sumo: node ids for SUMO's vehicles, the most that may enter during the run
    /// (default: counted by a dry run of SUMO alone, plus a quarter, at least 4).
    #[arg(long, value_name = "N", requires = "sumo")]
    pub(crate) sumo_slots: Option<u32>,
    /// With --sumo: the SUMO instant where the recording and the emulation start [s]
    /// (default the .sumocfg's <begin>); SUMO simulates the time before it as warm-up.
    #[arg(long, value_name = "S", requires = "sumo")]
    pub(crate) sumo_begin: Option<f64>,
    /// Replay a recorded run (the --out directory of a run: its scenario.toml and
    /// external_inputs.jsonl) on the direct transport, and check that the outputs are
    /// the recorded ones.
    #[arg(long, value_name = "DIR", conflicts_with_all = ["config", "preset", "vehicles", "radius", "duration", "seed", "rate_policy"])]
    pub(crate) replay: Option<PathBuf>,
    /// No progress bar and no human summary.
    #[arg(long, short)]
    pub(crate) quiet: bool,
    #[command(flatten)]
    pub(crate) surface: SurfaceArgs,
}

pub(crate) fn cmd_run(a: RunArgs) -> Result<()> {
    if a.link_threads == 0 || a.link_threads > 256 {
        bail!("--link-threads {}: allowed range is [1, 256]", a.link_threads);
    }
    if a.link_threads > 1 {
        // The run itself on a worker of the pool: a frame's pieces are then shared by
        // work stealing, without waking the main thread for every frame.
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(a.link_threads)
            .build()
            .context("--link-threads: building the thread pool")?;
        v2x_core::channel::set_link_pool(Some(Arc::new(v2x_emu::links::RayonLinks { threads: a.link_threads })));
        return pool.install(move || cmd_run(RunArgs { link_threads: 1, ..a }));
    }
    if let Some(dir) = &a.replay {
        return cmd_replay(dir, &a);
    }
    let config = a.scenario.load()?;
    let (sc, sumo) = match &a.sumo {
        Some(cfg) => {
            let w = with_sumo(config, cfg, (a.sumo_begin, a.sumo_slots), a.out.as_deref(), a.quiet)?;
            (Arc::new(Scenario::with_trace(&w.config, w.trace)?), Some(w.stats))
        }
        None => (Arc::new(Scenario::new(&config)?), None),
    };
    let config = sc.config().clone();
    let hosting = match a.transport {
        TransportArg::Direct => v2x_core::budget::Hosting::Direct,
        TransportArg::Ros2 => v2x_core::budget::Hosting::Ros2 { hosted: sc.nodes() },
    };
    check_memory(&sc, hosting, a.scenario.max_memory_gb)?;
    if let Some(why) = sc.config().measures_nothing() {
        eprintln!("warning: this run will measure nothing ({why}); it will exit 3 with blr null");
    }
    if let Some(dir) = &a.out {
        v2x_emu::lab::output::prepare_dir(dir)?;
    }
    if a.transport == TransportArg::Direct && sc.vehicles > sc.emulated {
        bail!(
            "the scenario has external vehicles ({}): they are driven by ROS 2 stacks, so they need --transport ros2 with a paced run (--pace realtime); the direct transport runs them only as the replay of a recorded run (--replay DIR)",
            ros2::wire::name_list(&sc, sc.emulated..sc.vehicles)
        );
    }
    let sinks = a.surface.sinks(&sc, a.out.as_ref())?;
    let stop = stop_on_signals("finishing the run and writing partial outputs");
    let bar = progress_bar(a.quiet, config.duration_s);
    let live = sumo.as_ref().and(sc.trace.clone());
    let show = |t: v2x_core::time::SimTime| {
        if let Some(b) = &bar {
            b.set_position((t.as_secs_f64() * 1000.0) as u64);
        }
        if live.as_ref().is_some_and(|t| t.roster().failed()) {
            // SUMO failed: the run ends here, its outputs partial.
            stop.store(true, Ordering::Relaxed);
        }
    };
    let (result, transport_stats, failure) = match a.transport {
        TransportArg::Direct => {
            if a.ros2.pace != "max" {
                bail!(
                    "--pace {}: the direct transport runs as fast as it can; pacing needs --transport ros2",
                    a.ros2.pace
                );
            }
            let stop = stop.clone();
            let t0 = Instant::now();
            let mut r = direct::run_with(sc, sinks, |t| {
                show(t);
                !stop.load(Ordering::Relaxed)
            });
            r.wall_time_s = t0.elapsed().as_secs_f64();
            (r, None, None)
        }
        TransportArg::Ros2 => {
            let mut opts = a.ros2.options(&sc)?;
            if a.ros2.pin_cpu == "auto" {
                opts.pin_cpu = ros2::current_cpu();
            }
            announce_externals(&sc, a.quiet);
            ros2_outcome(ros2::run(sc, opts, sinks, stop.clone(), show))?
        }
    };
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    if let (Some(trace), Some(stats)) = (&live, &sumo) {
        let closed = trace.close();
        if let Some(e) = trace.error() {
            if let Some(dir) = &a.out {
                write_outputs(dir, &result, Vec::new())?;
            }
            bail!("{e} (the outputs so far are written, marked partial; sumo.fcd.xml holds the steps SUMO gave, and sumo.log what it said)");
        }
        closed.map_err(|e| anyhow::anyhow!(e))?;
        if !a.quiet {
            let s = *stats.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
            eprintln!(
                "SUMO: {} steps in lock step, {} vehicles entered, {:.3} s in its steps over TraCI, its CPU {:.2} s",
                s.steps,
                trace.roster().entered(),
                s.sumo_wall_s,
                s.sumo_cpu_s
            );
        }
    }
    finish_run(result, transport_stats, failure, a.out.as_ref(), a.quiet)
}

/// `v2x-emu run --transport direct --replay DIR`: run the recorded inputs again, write
/// the outputs, and compare them with the recorded run's.
pub(crate) fn cmd_replay(dir: &std::path::Path, a: &RunArgs) -> Result<()> {
    if a.transport != TransportArg::Direct {
        bail!("--replay runs on the direct transport: pass --transport direct");
    }
    if a.surface.record.is_some() {
        bail!("--record is not available with --replay: record the original run (its recording is the same on either transport)");
    }
    if a.ros2.pace != "max" {
        bail!("--pace {}: a replay runs as fast as it can (the inputs carry their instants)", a.ros2.pace);
    }
    let rec = v2x_record::inputs::load(dir)?;
    let sc = Arc::new(Scenario::new(&rec.config)?);
    check_memory(&sc, v2x_core::budget::Hosting::Direct, None)?;
    let out = a.out.clone().unwrap_or_else(|| dir.join("replay"));
    if out.canonicalize().ok() == dir.canonicalize().ok() {
        bail!("--out {}: a replay must not overwrite the run it replays", out.display());
    }
    v2x_emu::lab::output::prepare_dir(&out)?;
    let stop = stop_on_signals("stopping the replay");
    let bar = progress_bar(a.quiet, rec.run.end.as_secs_f64());
    let inputs = rec.run.inputs.len();
    let t0 = Instant::now();
    let mut result = direct::replay(sc, rec.run, |t| {
        if let Some(b) = &bar {
            b.set_position((t.as_secs_f64() * 1000.0) as u64);
        }
        !stop.load(Ordering::Relaxed)
    })?;
    result.wall_time_s = t0.elapsed().as_secs_f64();
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    if stop.load(Ordering::Relaxed) {
        bail!("replay interrupted: nothing written");
    }
    let summary = write_outputs(&out, &result, Vec::new())?;
    if !a.quiet {
        println!("{}", summary.human());
        println!("  outputs in {}", out.display());
    }
    if !dir.join("summary.json").exists() {
        // A scripted record (inputs written by hand or by a tool): nothing to compare.
        println!("replayed {} ({inputs} external inputs); no recorded outputs there to compare with", dir.display());
        return Ok(());
    }
    let diffs = v2x_record::inputs::compare(dir, &out);
    if diffs.is_empty() {
        println!(
            "replay of {} ({inputs} external inputs) is exact: summary.json (all but {}) and {} identical",
            dir.display(),
            v2x_record::inputs::TRANSPORT_FIELDS.join(", "),
            v2x_record::inputs::EXACT_FILES.join(", ")
        );
        Ok(())
    } else {
        for d in &diffs {
            eprintln!("  {d}");
        }
        bail!("the replay of {} differs from the recorded run in {} places (above)", dir.display(), diffs.len())
    }
}

/// Write the outputs of a finished or failed run, print the summary, and exit as
/// the run ended: 0, 2 on failure, 130 when interrupted.
pub(crate) fn finish_run(
    result: v2x_core::run::RunResult,
    transport_stats: Option<ros2::TransportStats>,
    failure: Option<ros2::Ros2Error>,
    out: Option<&PathBuf>,
    quiet: bool,
) -> Result<()> {
    let summary = match out {
        Some(dir) => {
            let mut extra = Vec::new();
            if let Some(ts) = &transport_stats {
                extra.push(("transport.json", (serde_json::to_string_pretty(ts)? + "\n").into_bytes()));
            }
            write_outputs(dir, &result, extra)?
        }
        None => Summary::of(&result),
    };
    if !quiet {
        println!("{}", summary.human());
        if let Some(dir) = out {
            println!("  outputs in {}", dir.display());
        }
        for r in &result.sink_reports {
            println!("  {r}");
        }
    }
    if let Some(e) = &result.sink_error {
        bail!("{e} (the other outputs are written)");
    }
    if let Some(e) = failure.as_ref().filter(|_| !result.tainted) {
        bail!("{e} (outputs gathered so far written, marked partial)");
    }
    if result.tainted {
        if let Some(e) = &failure {
            eprintln!("error: {e}");
        }
        let ts = transport_stats.as_ref();
        eprintln!(
            "error: the run is tainted: nodes acted on forged steps or a node was claimed twice ({} answers to steps never sent, {} steps conflicting with one acted on, {} nodes claimed by two processes; {} forged downlinks dropped); its outputs are written, marked \"tainted\": true, and must not be used",
            ts.map_or(0, |t| t.answers_to_unsent_steps),
            ts.map_or(0, |t| t.node_anomalies),
            ts.map_or(0, |t| t.membership_conflicts),
            ts.map_or(0, |t| t.forged_downlinks)
        );
        super::exit_after_outputs(4);
    }
    if result.partial {
        eprintln!("run interrupted at {:.3} s simulated; outputs marked partial", result.simulated_s);
        super::exit_after_outputs(130);
    }
    nothing_measured(&summary)?;
    Ok(())
}

/// A run in which no (beacon, receiver) pair was evaluated measured nothing: say why and
/// exit 3 (the outputs are written, with `blr` null), never report success.
pub(crate) fn nothing_measured(s: &Summary) -> Result<()> {
    if s.pairs.intended == 0 {
        eprintln!(
            "error: nothing was measured: no (beacon, receiver) pair was evaluated ({} beacons generated after the warm-up with their deadline inside the run, {} vehicles); blr is null",
            s.pairs.beacons_evaluated, s.vehicles
        );
        std::process::exit(3);
    }
    if s.awareness.pairs.intended == 0 {
        eprintln!(
            "warning: no pair within the awareness range ({} m): awareness.blr is null; the area-wide BLR is measured",
            s.awareness.range_m.unwrap_or(0.0)
        );
    }
    Ok(())
}

/// Tell the user what an external vehicle waits for before the run starts.
pub(crate) fn announce_externals(sc: &Scenario, quiet: bool) {
    if quiet {
        return;
    }
    for e in &sc.external.vehicles {
        let ty = match e.pose_type {
            v2x_core::config::PoseType::Odometry => "nav_msgs/msg/Odometry",
            v2x_core::config::PoseType::PoseStamped => "geometry_msgs/msg/PoseStamped",
        };
        eprintln!(
            "external vehicle {}: waiting up to {} s for its first pose on {} ({ty}); payloads on /v2x/{}/tx, frames on /v2x/{}/rx",
            e.id,
            sc.external.first_pose_timeout_s,
            e.pose_topic(),
            e.id,
            e.id
        );
    }
}

pub(crate) type Ros2Outcome = (v2x_core::run::RunResult, Option<ros2::TransportStats>, Option<ros2::Ros2Error>);

pub(crate) fn ros2_outcome(
    r: Result<(v2x_core::run::RunResult, ros2::TransportStats), ros2::Failure>,
) -> Result<Ros2Outcome> {
    match r {
        Ok((r, ts)) => Ok((r, Some(ts), None)),
        Err(ros2::Failure { error, partial }) => match partial {
            Some(p) => {
                let (r, ts) = *p;
                Ok((r, Some(ts), Some(error)))
            }
            None => Err(error.into()),
        },
    }
}
