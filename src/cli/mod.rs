//! The `v2x-emu` command line.

use anyhow::{bail, Context, Result};
use clap::{Args, Parser, Subcommand, ValueEnum};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;
use v2x_core::config::Config;
use v2x_core::direct;
use v2x_core::scenario::Scenario;
use v2x_emu::lab::output::{write_outputs, Summary};
use v2x_ros2::dds::Discovery;
use v2x_ros2::{self as ros2, IdSpec, NodesOptions, OnNodeLoss, Pace, Ros2Options};

#[derive(Parser)]
#[command(
    name = "v2x-emu",
    version,
    about = "V2X network emulator: adaptive CSMA/CA beacon MAC with games, over a shared 5.9 GHz channel"
)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Run one emulation and write summary.json and CSVs (all in one process).
    Run(RunArgs),
    /// Run the channel alone: it publishes the scenario, waits for the node processes
    /// (`v2x-emu nodes`), runs, and writes summary.json and CSVs.
    Channel(ChannelArgs),
    /// Host a group of vehicles and RSUs in one process, for the channel's run.
    Nodes(NodesArgs),
    /// Measure the real-time factor (simulated s per wall s) on the standard cases.
    Bench(BenchArgs),
    /// Print a complete scenario file (every key, with its value) or check one.
    Config(ConfigArgs),
    /// Run a grid of radius × vehicles × variant × seed (direct transport, in parallel,
    /// resumable) and write tidy CSVs and plots.
    Sweep(SweepArgs),
    /// Draw the scenario: circle, streets, RSUs and vehicles at t = 0.
    Layout(LayoutArgs),
    /// Print a user-facing topic as JSON lines (/clock, /v2x/<node>/rx,
    /// /v2x/<node>/state, /v2x/channel/stats), as `ros2 topic echo` would.
    Echo(EchoArgs),
}

#[derive(Args)]
struct EchoArgs {
    /// The topic, e.g. /v2x/veh_0/rx.
    topic: String,
    /// Stop after this many messages.
    #[arg(long, default_value_t = u64::MAX)]
    count: u64,
    /// Stop after this long [s].
    #[arg(long, default_value_t = 3600.0)]
    timeout: f64,
    /// DDS discovery range; default from ROS_AUTOMATIC_DISCOVERY_RANGE, else localhost.
    #[arg(long, value_enum)]
    discovery: Option<DiscoveryArg>,
    /// DDS Security enclave (with ROS_SECURITY_ENABLE=true); default
    /// ROS_SECURITY_ENCLAVE_OVERRIDE, else /v2x_emu.
    #[arg(long)]
    enclave: Option<String>,
}

#[derive(Args)]
struct SweepArgs {
    /// Sweep file; default config/sweeps/paper.toml (built in).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Output directory (points/, runs.csv, summary.csv, figures/).
    #[arg(long, default_value = "sweep-out")]
    out: PathBuf,
    /// Parallel runs; default: the number of cores.
    #[arg(long)]
    jobs: Option<usize>,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

#[derive(Args)]
struct LayoutArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Output file, .svg or .png.
    #[arg(long)]
    out: PathBuf,
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum TransportArg {
    Direct,
    Ros2,
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum DiscoveryArg {
    Localhost,
    Subnet,
}

#[derive(Args)]
struct ScenarioArgs {
    /// Scenario file (TOML); without it, the built-in default (Table I, 250 m, 80 vehicles).
    #[arg(long)]
    config: Option<PathBuf>,
    /// A shipped preset instead of a file: paper-250m, paper-500m, paper-1000m,
    /// paper-eval-250m/500m/1000m, realistic-80211p, hidden-terminal-stress, baseline,
    /// first-version (`v2x-emu config --list` describes them).
    #[arg(long, conflicts_with = "config")]
    preset: Option<String>,
    /// Override vehicles.count.
    #[arg(long)]
    vehicles: Option<u32>,
    /// Override area.radius_m [m].
    #[arg(long)]
    radius: Option<f64>,
    /// Override duration_s [s].
    #[arg(long)]
    duration: Option<f64>,
    /// Override the master seed.
    #[arg(long)]
    seed: Option<u64>,
    /// Override the vehicles' beacon-rate policy: game, dcc-reactive, dcc-adaptive or
    /// fixed (sets `rate_policy`, and `mechanisms.rate_game` to match).
    #[arg(long, value_name = "POLICY", value_parser = ["game", "dcc-reactive", "dcc-adaptive", "fixed"])]
    rate_policy: Option<String>,
    /// The memory a run may use [GB]; default 80 % of what the host has available. A
    /// run whose estimate is larger is refused before it starts.
    #[arg(long)]
    max_memory_gb: Option<f64>,
}

/// Refuse a run that cannot fit before it starts, and bound the allocator for it.
fn check_memory(sc: &Scenario, hosting: v2x_core::budget::Hosting, max_gb: Option<f64>) -> Result<()> {
    let max = match max_gb {
        None => None,
        Some(g) if g.is_finite() && g > 0.0 && g <= 1e6 => Some((g * (1u64 << 30) as f64) as u64),
        Some(g) => bail!("--max-memory-gb {g}: allowed range is (0, 1e6]"),
    };
    crate::sys::admit_run(&v2x_core::budget::estimate(sc, hosting), max)?;
    Ok(())
}

impl ScenarioArgs {
    fn load(&self) -> Result<Config> {
        let mut c = match (&self.config, &self.preset) {
            (Some(p), _) => v2x_record::files::config_from_file(p)?,
            (None, Some(name)) => Config::preset(name).with_context(|| {
                let names: Vec<&str> = v2x_core::config::PRESETS.iter().map(|(n, _)| *n).collect();
                format!("unknown preset `{name}`; known presets: {}", names.join(", "))
            })?,
            (None, None) => Config::default(),
        };
        if let Some(v) = self.vehicles {
            c.vehicles.count = v;
        }
        if let Some(r) = self.radius {
            c.area.radius_m = r;
        }
        if let Some(d) = self.duration {
            c.duration_s = d;
        }
        if let Some(s) = self.seed {
            c.seed = s;
        }
        if let Some(p) = &self.rate_policy {
            let p = v2x_core::config::RatePolicyName::parse(p).with_context(|| format!("unknown rate policy `{p}`"))?;
            c.rate_policy = Some(p);
            c.mechanisms.rate_game = p != v2x_core::config::RatePolicyName::Fixed;
        }
        Ok(c)
    }
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum NodeLossArg {
    Fail,
    Continue,
}

/// Options of the channel side of the ros2 transport.
#[derive(Args)]
struct Ros2Args {
    /// Pacing of the ros2 transport: max, realtime, or a factor of real time.
    #[arg(long, default_value = "max")]
    pace: String,
    /// ros2: a live node that does not answer a step within this many wall seconds
    /// ends the run.
    #[arg(long, default_value_t = 10.0)]
    node_timeout: f64,
    /// ros2: DDS discovery range; default from ROS_AUTOMATIC_DISCOVERY_RANGE, else localhost.
    #[arg(long, value_enum)]
    discovery: Option<DiscoveryArg>,
    /// ros2: how long the channel waits for every node to announce itself [s].
    #[arg(long, default_value_t = 30.0)]
    start_timeout: f64,
    /// ros2: a node whose process sent no heartbeat for this long is lost [s].
    #[arg(long, default_value_t = 2.0)]
    loss_timeout: f64,
    /// ros2: what a lost node does: end the run naming it (fail), or, in paced runs,
    /// mark it down and go on (continue).
    #[arg(long, value_enum, default_value = "fail")]
    on_node_loss: NodeLossArg,
    /// ros2: the run id node processes join with `--run-id` (default: a fresh one).
    #[arg(long)]
    run_id: Option<String>,
    /// Fault injection (tests): NODE@SECONDS makes that node stop answering at that
    /// simulated time, e.g. veh_3@2.5.
    #[arg(long, hide = true)]
    fault_stall: Option<String>,
    /// Fault injection (tests): every node loses the first copy of every N-th answer.
    #[arg(long, hide = true)]
    fault_drop_every: Option<u64>,
    /// ros2: DDS Security enclave (with ROS_SECURITY_ENABLE=true and
    /// ROS_SECURITY_KEYSTORE); default ROS_SECURITY_ENCLAVE_OVERRIDE, else /v2x_emu.
    #[arg(long)]
    enclave: Option<String>,
    /// Fault injection (tests): NODE@SECONDS sends that node a forged step (as a
    /// spoofing DDS peer would) at its first step from then on.
    #[arg(long, hide = true)]
    fault_forge: Option<String>,
    /// ros2: run the channel, the nodes and the DDS threads on one CPU: `auto` (the
    /// default) pins `run` (the whole network in one process) to the CPU it starts on
    /// and leaves `channel` unpinned; `off`; or a CPU number. One CPU is faster than
    /// two for the DDS round trips (README, "Scale").
    #[arg(long, default_value = "auto")]
    pin_cpu: String,
}

#[derive(Args)]
struct RunArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Transport carrying the node/channel protocol: every node a ROS 2 node on DDS
    /// (ros2), or all machines in one thread (direct).
    #[arg(long, value_enum, default_value = "ros2")]
    transport: TransportArg,
    /// Threads that evaluate each frame's links (scenarios of 384 nodes or more; the
    /// results are identical for any count). 1 by default: on 2 cores, waking a pool
    /// for every frame costs more than it saves (README, "Scale")
    #[arg(long, default_value_t = 1)]
    link_threads: usize,
    #[command(flatten)]
    ros2: Ros2Args,
    /// Output directory for summary.json, the CSVs, scenario.toml and
    /// external_inputs.jsonl (with --replay, default DIR/replay).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Replay a recorded run (the --out directory of a run: its scenario.toml and
    /// external_inputs.jsonl) on the direct transport, and check that the outputs are
    /// the recorded ones.
    #[arg(long, value_name = "DIR", conflicts_with_all = ["config", "preset", "vehicles", "radius", "duration", "seed", "rate_policy"])]
    replay: Option<PathBuf>,
    /// No progress bar and no human summary.
    #[arg(long, short)]
    quiet: bool,
    #[command(flatten)]
    surface: SurfaceArgs,
}

/// What to do with the user-facing topics besides DDS.
#[derive(Args)]
struct SurfaceArgs {
    /// Record the user-facing topics as a rosbag2 folder (MCAP + metadata.yaml) in DIR,
    /// default OUT/bag (README, "Recordings").
    #[arg(long, value_name = "DIR", num_args = 0..=1)]
    record: Option<Option<PathBuf>>,
    /// Serve the run live over the Foxglove WebSocket protocol on ADDR (default
    /// 127.0.0.1:8765, this host only): the user-facing topics and a 3D scene; best with
    /// --pace realtime (README, "Live view").
    #[arg(long, value_name = "ADDR", num_args = 0..=1, default_missing_value = v2x_record::live::DEFAULT_ADDR)]
    foxglove: Option<String>,
}

impl SurfaceArgs {
    /// The sinks asked for, created (a bad directory fails before the run).
    fn sinks(&self, sc: &Arc<Scenario>, out: &Option<PathBuf>) -> Result<v2x_core::stream::Sinks> {
        let mut sinks = v2x_core::stream::Sinks::default();
        if let Some(dir) = &self.record {
            let dir = match (dir, out) {
                (Some(d), _) => d.clone(),
                (None, Some(o)) => o.join("bag"),
                (None, None) => bail!("--record without a directory needs --out (it records into OUT/bag)"),
            };
            sinks.0.push(Box::new(v2x_record::bag::BagWriter::create(&dir, sc.clone())?));
        }
        if let Some(addr) = &self.foxglove {
            let (host, port) = v2x_record::live::parse_addr(addr)?;
            let view = v2x_record::live::LiveView::start(&host, port, sc.clone())?;
            eprintln!("live view: ws://{host}:{} (Foxglove: Open connection, Foxglove WebSocket)", view.port());
            sinks.0.push(Box::new(view));
        }
        Ok(sinks)
    }
}

#[derive(Args)]
struct ChannelArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    ros2: Ros2Args,
    #[command(flatten)]
    surface: SurfaceArgs,
    /// Output directory for summary.json and the CSVs.
    #[arg(long)]
    out: Option<PathBuf>,
    /// No progress bar and no human summary.
    #[arg(long, short)]
    quiet: bool,
}

#[derive(Args)]
struct NodesArgs {
    /// The nodes to host: veh_<i>, veh_<i>-<j>, rsu_<k>, rsu_<k>-<l>, or all,
    /// comma-separated, e.g. veh_0-39,rsu_0-1.
    #[arg(long)]
    ids: String,
    /// Join this run (as printed by the channel); default: the only run on the domain.
    #[arg(long)]
    run_id: Option<String>,
    /// How long to wait for the channel's scenario [s].
    #[arg(long, default_value_t = 60.0)]
    start_timeout: f64,
    /// Leave when the channel sent no heartbeat for this long [s].
    #[arg(long, default_value_t = 10.0)]
    channel_timeout: f64,
    /// DDS discovery range; default from ROS_AUTOMATIC_DISCOVERY_RANGE, else localhost.
    #[arg(long, value_enum)]
    discovery: Option<DiscoveryArg>,
    /// DDS Security enclave (with ROS_SECURITY_ENABLE=true and ROS_SECURITY_KEYSTORE);
    /// default ROS_SECURITY_ENCLAVE_OVERRIDE, else /v2x_emu.
    #[arg(long)]
    enclave: Option<String>,
    /// Only errors.
    #[arg(long, short)]
    quiet: bool,
}

#[derive(Args)]
struct BenchArgs {
    /// Repetitions per case (the best is reported).
    #[arg(long, default_value_t = 3)]
    repeat: u32,
    /// Simulated duration per case [s].
    #[arg(long, default_value_t = 60.0)]
    duration: f64,
    /// Seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Which transports to measure (ros2 speaks DDS: run it inside lo-netns here).
    #[arg(long, value_enum, default_value = "both")]
    transport: BenchTransport,
    /// Add the scale cases: 10 000 vehicles on the direct transport (2 s simulated),
    /// 200 / 500 / 1 000 / 2 000 vehicles on ros2 in one process (long: minutes per
    /// case; a case that cannot start, such as 2 000 nodes above the descriptor limit,
    /// is reported), and 2 000 vehicles as three processes (5 s simulated).
    #[arg(long)]
    scale: bool,
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum BenchTransport {
    Direct,
    Ros2,
    Both,
}

#[derive(Args)]
struct ConfigArgs {
    /// Print this preset instead of the built-in default.
    #[arg(long)]
    preset: Option<String>,
    /// Check a scenario file and report the first error.
    #[arg(long)]
    check: Option<PathBuf>,
    /// List the shipped presets with what each one is.
    #[arg(long)]
    list: bool,
}

pub(crate) fn main() {
    // Until a run's estimate says otherwise, no single allocation over 1 GiB: nothing
    // before a run needs one, and a forged DDS sample must not get one.
    crate::sys::set_bounds(1 << 30, u64::MAX);
    let filter = tracing_subscriber::EnvFilter::try_from_default_env()
        // RustDDS logs harmless errors when it leaves multicast groups of interfaces that
        // are already gone (containers, namespaces at teardown): udp_listener is off. Its
        // message receiver logs one line per bad packet, at whatever rate a foreign peer
        // sends them (unprotected messages in a secured domain, undecodable
        // submessages): off too; v2x-emu counts and logs what reaches its protocol,
        // rate-limited. RUST_LOG brings them back.
        .unwrap_or_else(|_| {
            tracing_subscriber::EnvFilter::new(
                "warn,rustdds=error,rustdds::network::udp_listener=off,rustdds::rtps::message_receiver=off,ros2_client=error",
            )
        });
    tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .with_ansi(std::io::stderr().is_terminal())
        .init();
    let cli = Cli::parse();
    // DDS Security, SROS2-style, for every command that speaks DDS.
    let enclave = match &cli.cmd {
        Cmd::Run(a) if a.transport == TransportArg::Ros2 => Some(a.ros2.enclave.as_deref()),
        Cmd::Channel(a) => Some(a.ros2.enclave.as_deref()),
        Cmd::Nodes(a) => Some(a.enclave.as_deref()),
        Cmd::Echo(a) => Some(a.enclave.as_deref()),
        Cmd::Bench(a) if a.transport != BenchTransport::Direct => Some(None),
        _ => None,
    };
    if let Some(enclave) = enclave {
        match v2x_ros2::dds::security_from_env(enclave) {
            Ok(sec) => {
                if let Some(s) = &sec {
                    eprintln!("DDS Security on: enclave {} of keystore {}", s.enclave, s.keystore.display());
                }
                v2x_ros2::dds::set_security(sec);
            }
            Err(e) => {
                eprintln!("error: {e}");
                std::process::exit(2);
            }
        }
    }
    let r = match cli.cmd {
        Cmd::Run(a) => cmd_run(a),
        Cmd::Channel(a) => cmd_channel(a),
        Cmd::Nodes(a) => cmd_nodes(a),
        Cmd::Bench(a) => cmd_bench(a),
        Cmd::Config(a) => cmd_config(a),
        Cmd::Sweep(a) => cmd_sweep(a),
        Cmd::Layout(a) => cmd_layout(a),
        Cmd::Echo(a) => cmd_echo(a),
    };
    if let Err(e) = r {
        eprintln!("error: {e:#}");
        std::process::exit(2);
    }
}

/// SIGINT, SIGTERM and SIGHUP end a run cleanly (outputs so far, marked partial); a
/// second signal aborts.
fn stop_on_signals(what: &'static str) -> Arc<AtomicBool> {
    let stop = Arc::new(AtomicBool::new(false));
    let s = stop.clone();
    let _ = ctrlc::set_handler(move || {
        if s.swap(true, Ordering::SeqCst) {
            std::process::exit(130);
        }
        eprintln!("\ninterrupted: {what} (signal again to abort)");
    });
    stop
}

fn secs(flag: &str, v: f64, max: f64) -> Result<std::time::Duration> {
    if !(v.is_finite() && v > 0.0 && v <= max) {
        bail!("{flag} {v}: allowed range is (0, {max}] s");
    }
    Ok(std::time::Duration::from_secs_f64(v))
}

fn discovery_from(arg: Option<DiscoveryArg>, env: Discovery) -> Discovery {
    match arg {
        Some(DiscoveryArg::Localhost) => Discovery::Localhost,
        Some(DiscoveryArg::Subnet) => Discovery::Subnet,
        None => env,
    }
}

impl Ros2Args {
    fn options(&self, sc: &Scenario) -> Result<Ros2Options> {
        let pace: Pace = self.pace.parse().map_err(anyhow::Error::msg)?;
        let (domain_id, env_discovery) = v2x_ros2::dds::from_env().map_err(anyhow::Error::msg)?;
        let mut o = Ros2Options::new(pace, domain_id, discovery_from(self.discovery, env_discovery));
        o.node_timeout = secs("--node-timeout", self.node_timeout, 3600.0)?;
        o.start_timeout = secs("--start-timeout", self.start_timeout, 3600.0)?;
        // The channel's own start timeout covers waiting for nodes; this covers a hang
        // inside DDS before it can run.
        let first_pose = if sc.vehicles > sc.emulated { sc.external.first_pose_timeout_s } else { 0.0 };
        v2x_ros2::dds::start_watchdog(o.start_timeout + std::time::Duration::from_secs_f64(60.0 + first_pose));
        o.loss_timeout = secs("--loss-timeout", self.loss_timeout, 3600.0)?;
        if self.loss_timeout < 0.5 {
            bail!("--loss-timeout {}: allowed range is [0.5, 3600] s (heartbeats come every 0.2 s)", self.loss_timeout);
        }
        o.on_node_loss = match self.on_node_loss {
            NodeLossArg::Fail => OnNodeLoss::Fail,
            NodeLossArg::Continue => {
                if pace == Pace::Max {
                    bail!("--on-node-loss continue needs a paced run (--pace realtime or a factor): at --pace max a lost node ends the run");
                }
                OnNodeLoss::Continue
            }
        };
        if let Some(id) = &self.run_id {
            if !ros2::wire::valid_run_id(id) {
                bail!("--run-id {id:?}: 1 to 64 letters, digits, '-' or '_'");
            }
        }
        o.run_id = self.run_id.clone();
        o.stall = match &self.fault_stall {
            None => None,
            Some(spec) => {
                let (name, at) = spec.split_once('@').context("--fault-stall expects NODE@SECONDS")?;
                let id = (0..sc.nodes())
                    .find(|&i| sc.node_name(i) == name)
                    .with_context(|| format!("--fault-stall: unknown node `{name}`"))?;
                let at: f64 = at.parse().context("--fault-stall: SECONDS is not a number")?;
                Some((id, v2x_core::time::SimTime::from_secs_f64(at)))
            }
        };
        o.drop_every = self.fault_drop_every;
        o.pin_cpu = match self.pin_cpu.as_str() {
            "auto" | "off" => None,
            n => Some(n.parse::<usize>().ok().with_context(|| format!("--pin-cpu {n:?}: auto, off or a CPU number"))?),
        };
        o.forge = match &self.fault_forge {
            None => None,
            Some(spec) => {
                let (name, at) = spec.split_once('@').context("--fault-forge expects NODE@SECONDS")?;
                let id = sc.node_id(name).with_context(|| format!("--fault-forge: unknown node `{name}`"))?;
                let at: f64 = at.parse().context("--fault-forge: SECONDS is not a number")?;
                Some((id, v2x_core::time::SimTime::from_secs_f64(at)))
            }
        };
        Ok(o)
    }
}

fn progress_bar(quiet: bool, duration_s: f64) -> Option<indicatif::ProgressBar> {
    (!quiet && std::io::stderr().is_terminal()).then(|| {
        let b = indicatif::ProgressBar::new((duration_s * 1000.0) as u64);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{bar:40} {pos}/{len} ms simulated  [{elapsed_precise}, eta {eta}]",
            )
            .expect("valid template"),
        );
        b
    })
}

/// Write the outputs of a finished or failed run, print the summary, and exit as
/// the run ended: 0, 2 on failure, 130 when interrupted.
fn finish_run(
    result: v2x_core::run::RunResult,
    transport_stats: Option<ros2::TransportStats>,
    failure: Option<ros2::Ros2Error>,
    out: &Option<PathBuf>,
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
    if let Some(e) = failure {
        bail!("{e} (outputs gathered so far written, marked partial)");
    }
    if result.tainted {
        let ts = transport_stats.as_ref();
        eprintln!(
            "error: the run is tainted: nodes acted on forged steps ({} answers to steps never sent, {} steps conflicting with one acted on; {} forged downlinks dropped); its outputs are written, marked \"tainted\": true, and must not be used",
            ts.map_or(0, |t| t.answers_to_unsent_steps),
            ts.map_or(0, |t| t.node_anomalies),
            ts.map_or(0, |t| t.forged_downlinks)
        );
        std::process::exit(4);
    }
    if result.partial {
        eprintln!("run interrupted at {:.3} s simulated; outputs marked partial", result.simulated_s);
        std::process::exit(130);
    }
    nothing_measured(&summary)?;
    Ok(())
}

/// A run in which no (beacon, receiver) pair was evaluated measured nothing: say why and
/// exit 3 (the outputs are written, with `blr` null), never report success.
fn nothing_measured(s: &Summary) -> Result<()> {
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
fn announce_externals(sc: &Scenario, quiet: bool) {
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

type Ros2Outcome = (v2x_core::run::RunResult, Option<ros2::TransportStats>, Option<ros2::Ros2Error>);

fn ros2_outcome(r: Result<(v2x_core::run::RunResult, ros2::TransportStats), ros2::Failure>) -> Result<Ros2Outcome> {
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

fn cmd_run(a: RunArgs) -> Result<()> {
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
    let sc = Arc::new(Scenario::new(&config)?);
    let hosting = match a.transport {
        TransportArg::Direct => v2x_core::budget::Hosting::Direct,
        TransportArg::Ros2 => v2x_core::budget::Hosting::Ros2 { hosted: sc.nodes() },
    };
    check_memory(&sc, hosting, a.scenario.max_memory_gb)?;
    if let Some(why) = config.measures_nothing() {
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
    let sinks = a.surface.sinks(&sc, &a.out)?;
    let stop = stop_on_signals("finishing the run and writing partial outputs");
    let bar = progress_bar(a.quiet, config.duration_s);
    let show = |t: v2x_core::time::SimTime| {
        if let Some(b) = &bar {
            b.set_position((t.as_secs_f64() * 1000.0) as u64);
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
    finish_run(result, transport_stats, failure, &a.out, a.quiet)
}

/// `v2x-emu run --transport direct --replay DIR`: run the recorded inputs again, write
/// the outputs, and compare them with the recorded run's.
fn cmd_replay(dir: &std::path::Path, a: &RunArgs) -> Result<()> {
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

fn cmd_channel(a: ChannelArgs) -> Result<()> {
    let config = a.scenario.load()?;
    let sc = Arc::new(Scenario::new(&config)?);
    check_memory(&sc, v2x_core::budget::Hosting::Ros2 { hosted: 0 }, a.scenario.max_memory_gb)?;
    if let Some(dir) = &a.out {
        v2x_emu::lab::output::prepare_dir(dir)?;
    }
    let mut opts = a.ros2.options(&sc)?;
    let run_id = opts.run_id.clone().unwrap_or_else(ros2::wire::new_run_id);
    opts.run_id = Some(run_id.clone());
    // Node processes join with this id; print it where a script can read it.
    eprintln!("v2x-emu channel: run {run_id}, {} nodes, waiting for `v2x-emu nodes`", sc.nodes());
    let stop = stop_on_signals("finishing the run and writing partial outputs");
    let bar = progress_bar(a.quiet, config.duration_s);
    let show = |t: v2x_core::time::SimTime| {
        if let Some(b) = &bar {
            b.set_position((t.as_secs_f64() * 1000.0) as u64);
        }
    };
    announce_externals(&sc, a.quiet);
    let sinks = a.surface.sinks(&sc, &a.out)?;
    let (result, transport_stats, failure) = ros2_outcome(ros2::run_channel(sc, opts, sinks, stop, show))?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    finish_run(result, transport_stats, failure, &a.out, a.quiet)
}

fn cmd_nodes(a: NodesArgs) -> Result<()> {
    let ids: IdSpec = a.ids.parse().map_err(anyhow::Error::msg)?;
    let (domain_id, env_discovery) = v2x_ros2::dds::from_env().map_err(anyhow::Error::msg)?;
    if let Some(id) = &a.run_id {
        if !ros2::wire::valid_run_id(id) {
            bail!("--run-id {id:?}: 1 to 64 letters, digits, '-' or '_'");
        }
    }
    let opts = NodesOptions {
        domain_id,
        discovery: discovery_from(a.discovery, env_discovery),
        run_id: a.run_id,
        start_timeout: secs("--start-timeout", a.start_timeout, 3600.0)?,
        channel_timeout: secs("--channel-timeout", a.channel_timeout, 3600.0)?,
        admit: Some(crate::sys::admit_default()),
    };
    let stop = stop_on_signals("leaving the run");
    let report = ros2::run_nodes(ids, opts, stop)?;
    if !a.quiet {
        if report.finished {
            eprintln!("v2x-emu nodes: run {} over; {} done", report.run_id, report.nodes);
        } else {
            eprintln!("v2x-emu nodes: left run {} before its end ({})", report.run_id, report.nodes);
        }
    }
    if !report.finished {
        std::process::exit(130);
    }
    Ok(())
}

/// The best wall time [s] of `repeat` direct runs of a scenario, and the last run.
fn best_direct_run(sc: &Arc<Scenario>, repeat: u32) -> (f64, direct::DirectNetwork) {
    let once = || {
        let t0 = Instant::now();
        let mut net = direct::DirectNetwork::new(sc.clone()).with_lookahead();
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
    let mut r = direct::run(sc, |_| true);
    r.wall_time_s = t0.elapsed().as_secs_f64();
    r
}

fn cmd_bench(a: BenchArgs) -> Result<()> {
    if a.repeat == 0 || a.repeat > 1000 {
        bail!("--repeat {}: allowed range is [1, 1000]", a.repeat);
    }
    if !(a.duration.is_finite() && a.duration > 1.0 && a.duration <= 3600.0) {
        bail!("--duration {}: allowed range is (1, 3600] s", a.duration);
    }
    let scenario = |v: u32, r: f64| -> Result<Arc<Scenario>> {
        let mut c = Config::default();
        c.vehicles.count = v;
        c.area.radius_m = r;
        c.duration_s = a.duration;
        c.seed = a.seed;
        Ok(Arc::new(Scenario::new(&c)?))
    };
    let mut m = Measured::default();
    if a.transport != BenchTransport::Ros2 {
        println!(
            "direct transport, single thread, {} s simulated per case (10 000 vehicles: 2 s), best of {}",
            a.duration, a.repeat
        );
        println!(
            "{:>8} {:>8} {:>6} {:>9} {:>9} {:>8} {:>10} {:>8} {:>8} {:>7} {:>9} {:>9} {:>9}",
            "vehicles",
            "radius_m",
            "sim_s",
            "wall_s",
            "RTF",
            "frames",
            "links/s",
            "floor_s",
            "x_floor",
            "rss_mb",
            "answers",
            "la_bound",
            "la_busy"
        );
        let mut cases = vec![(20u32, 250.0, a.duration), (80, 250.0, a.duration), (80, 1000.0, a.duration)];
        cases.extend([(200, 500.0, a.duration), (500, 500.0, a.duration), (1000, 1000.0, a.duration)]);
        if a.scale {
            cases.push((10_000, 3162.0, 2.0));
        }
        for (v, r, dur) in cases {
            let mut sc = scenario(v, r)?;
            if dur != a.duration {
                let mut c = sc.config().clone();
                c.duration_s = dur;
                sc = Arc::new(Scenario::new(&c)?);
            }
            let (best, net) = best_direct_run(&sc, a.repeat);
            let frames = net.channel.metrics.frames.transmitted;
            let st = net.step_stats();
            let rounds = (st.answer_instants, st.bound_groups, st.round_trips);
            let links = frames as f64 * (sc.nodes() as f64 - 1.0);
            let floor = link_floor_s(&sc, links);
            println!(
                "{:>8} {:>8} {:>6} {:>9.3} {:>9.2} {:>8} {:>10.3e} {:>8.3} {:>8.2} {:>7.0} {:>9} {:>9} {:>9}",
                v,
                r,
                dur,
                best,
                dur / best,
                frames,
                links / best,
                floor,
                best / floor,
                peak_rss_mb(),
                rounds.0,
                rounds.1,
                rounds.2
            );
            match v {
                80 if r == 250.0 => m.direct_80 = Some((best, floor)),
                1000 => m.direct_1000 = Some((best, floor, dur)),
                10_000 => m.direct_10k = Some((best, floor, dur, peak_rss_mb())),
                _ => {}
            }
        }
        println!("floor_s: the link arithmetic alone for the same links (distance, the link's draws, path loss and gain) in one thread; x_floor = wall_s / floor_s; rss_mb: the bench process's peak so far");
        println!("answers: instants at which a node must answer (ros2 round trips); la_bound: round trips with a lookahead up to the next channel event (an upper bound of what lookahead saves); la_busy: with the window of this model (to the next channel event, or one slot after the step of a node whose medium is idle)");
        // The cost of recording (run --record), side by side with the same run without.
        println!(
            "recording (run --record: MCAP, zstd chunks), direct transport, {} s simulated, best of {}",
            a.duration, a.repeat
        );
        println!(
            "{:>8} {:>8} {:>9} {:>11} {:>9} {:>10} {:>8} {:>11}",
            "vehicles", "radius_m", "wall_s", "wall_rec_s", "overhead", "messages", "mcap_mb", "us_per_msg"
        );
        for (v, r) in [(20u32, 250.0), (80, 250.0)] {
            let sc = scenario(v, r)?;
            let (mut plain, mut rec) = (f64::INFINITY, f64::INFINITY);
            let mut info = (0u64, 0.0);
            let dir = std::env::temp_dir().join(format!("v2x-emu-bench-bag-{}", std::process::id()));
            for _ in 0..a.repeat.max(1) {
                let t0 = Instant::now();
                let _ = direct::run(sc.clone(), |_| true);
                plain = plain.min(t0.elapsed().as_secs_f64());
                let t0 = Instant::now();
                let mut sinks = v2x_core::stream::Sinks::default();
                sinks.0.push(Box::new(v2x_record::bag::BagWriter::create(&dir, sc.clone())?));
                let res = direct::run_with(sc.clone(), sinks, |_| true);
                rec = rec.min(t0.elapsed().as_secs_f64());
                if let Some(e) = res.sink_error {
                    bail!("bench recording: {e}");
                }
                let meta = std::fs::read_to_string(dir.join(v2x_record::bag::METADATA_FILE))?;
                let messages = meta
                    .lines()
                    .find_map(|l| l.trim().strip_prefix("message_count: "))
                    .and_then(|n| n.parse().ok())
                    .unwrap_or(0);
                let mb = std::fs::metadata(dir.join(v2x_record::bag::MCAP_FILE))?.len() as f64 / 1e6;
                info = (messages, mb);
            }
            let _ = std::fs::remove_dir_all(&dir);
            println!(
                "{:>8} {:>8} {:>9.3} {:>11.3} {:>8.1}x {:>10} {:>8.1} {:>11.2}",
                v,
                r,
                plain,
                rec,
                rec / plain,
                info.0,
                info.1,
                (rec - plain) * 1e6 / info.0.max(1) as f64
            );
        }
        // The compared systems (sweep variants) on the same 80-vehicle scenario.
        println!(
            "systems (sweep variants), 80 vehicles, 250 m, direct transport, {} s simulated, best of {}",
            a.duration, a.repeat
        );
        println!("{:>14} {:>9} {:>9} {:>8} {:>10}", "variant", "wall_s", "RTF", "frames", "downlinks");
        for variant in ["adaptive", "baseline", "dcc-reactive", "dcc-adaptive", "cv2x-sps"] {
            let mut c = scenario(80, 250.0)?.config().clone();
            v2x_emu::lab::sweep::apply_variant(&mut c, variant);
            let sc = Arc::new(Scenario::new(&c)?);
            let (best, net) = best_direct_run(&sc, a.repeat);
            let (frames, downs) = (net.channel.metrics.frames.transmitted, net.downlinks);
            println!("{:>14} {:>9.3} {:>9.1} {:>8} {:>10}", variant, best, a.duration / best, frames, downs);
        }
        println!("downlinks: what the channel handed the nodes (frames decoded, transmission events, CBR reports, SPS sensing reports): each a DDS item on the ros2 transport");
    }
    if a.transport != BenchTransport::Direct {
        let (domain_id, discovery) = v2x_ros2::dds::from_env().map_err(anyhow::Error::msg)?;
        // The floor under every case: a bare DDS round trip, laid out and pinned as a
        // run, on a participant holding as many endpoints as the case's run.
        let pin = ros2::current_cpu();
        let bare = |case: u16, nodes: u32| {
            let idle = nodes as usize * 5 / 2;
            ros2::pingpong::round_trip_us((domain_id + 60 + case) % 233, discovery, pin, 2000, 3, idle)
        };
        let rt0 = bare(0, 0)?;
        println!(
            "bare DDS round trip (ros2-client on RustDDS, two nodes of one participant, pinned, a small message each way; best of 3 x 2000): {rt0:.1} us alone"
        );
        println!(
            "ros2 transport (one DDS participant, a ROS 2 node per vehicle and RSU, pinned to one CPU), pace max, {} s simulated, best of {}",
            a.duration, a.repeat
        );
        println!(
            "{:>8} {:>8} {:>10} {:>12} {:>12} {:>12} {:>12} {:>12} {:>10} {:>8} {:>9} {:>8}",
            "vehicles",
            "radius_m",
            "wall_s",
            "RTF",
            "direct_wall",
            "round_trips",
            "node_steps",
            "identical",
            "startup_s",
            "rtt_us",
            "floor_s",
            "x_floor"
        );
        let mut cases = vec![(20u32, 250.0), (80, 250.0)];
        if a.scale {
            cases.extend([(200, 500.0), (500, 500.0), (1000, 1000.0), (2000, 1000.0)]);
        }
        for (case, (v, r)) in cases.into_iter().enumerate() {
            let sc = scenario(v, r)?;
            let mut best = f64::INFINITY;
            let mut last = None;
            // With ~5 endpoints per node (2.5 matched pairs) on the participant.
            // (2 000 nodes do not fit this machine's descriptor limit: see below.)
            let rt_us = if v >= 2000 { f64::NAN } else { bare(case as u16 + 1, sc.nodes())? };
            for rep in 0..a.repeat.max(1) {
                // A fresh domain per run: the participant of an earlier run in this
                // process must not be discovered (and matched) by the next one.
                let mut opts = Ros2Options::new(
                    Pace::Max,
                    (domain_id + 1 + rep as u16 + if v == 20 { 0 } else { 100 }) % 233,
                    discovery,
                );
                opts.node_timeout = std::time::Duration::from_secs(30);
                opts.start_timeout = std::time::Duration::from_secs(120);
                opts.pin_cpu = ros2::current_cpu();
                let t0 = Instant::now();
                // Start-up: from the call to the first step (the first progress report).
                let first = std::sync::Mutex::new(None::<f64>);
                let out = ros2::run(sc.clone(), opts, Default::default(), Arc::new(AtomicBool::new(false)), |_| {
                    let mut f = first.lock().expect("not poisoned");
                    f.get_or_insert_with(|| t0.elapsed().as_secs_f64());
                });
                let (res, ts) = match out {
                    Ok(x) => x,
                    Err(f) if v > 80 => {
                        println!("{:>8} {:>8} failed: {}", v, r, f.error);
                        if v == 2000 {
                            m.ros2_2000 = Some(Err(match f.error {
                                ros2::Ros2Error::FdLimit { needed, hard, .. } => {
                                    format!("needs ~{needed} file descriptors, hard limit {hard}")
                                }
                                e => e.to_string(),
                            }));
                        }
                        last = None;
                        break;
                    }
                    Err(f) => return Err(f.error.into()),
                };
                best = best.min(t0.elapsed().as_secs_f64());
                let startup = first.lock().expect("not poisoned").unwrap_or(f64::NAN);
                last = Some((res, ts, startup));
            }
            let Some((res, ts, startup)) = last else { continue };
            let reference = timed_direct(sc.clone());
            let strip = |s: &Summary| {
                let mut v = serde_json::to_value(s).expect("summary serialises");
                let o = v.as_object_mut().expect("object");
                o.remove("wall_time_s");
                o.remove("transport");
                v
            };
            let same = strip(&Summary::of(&res)) == strip(&Summary::of(&reference));
            // The floor: the model (the direct transport's wall), a bare DDS round trip
            // for each step (a message to one node and its answer), and the start-up.
            let floor = reference.wall_time_s + ts.steps_sent as f64 * rt_us * 1e-6 + startup;
            println!(
                "{:>8} {:>8} {:>10.3} {:>12.2} {:>12.3} {:>12} {:>12} {:>12} {:>10.2} {:>8.1} {:>9.2} {:>8.2}",
                v,
                r,
                best,
                a.duration / best,
                reference.wall_time_s,
                ts.round_trips,
                ts.steps_sent,
                if same { "yes" } else { "NO" },
                startup,
                rt_us,
                floor,
                best / floor
            );
            match v {
                500 => m.ros2_500 = Some((best, a.duration, floor, rt_us)),
                1000 => m.ros2_1000 = Some((best, a.duration, floor, startup, rt_us)),
                2000 => m.ros2_2000 = Some(Ok(best)),
                _ => {}
            }
            if !same {
                bail!("ros2 and direct summaries differ for {v} vehicles at {r} m");
            }
        }
        println!("rtt_us: a bare DDS round trip on a participant holding as many endpoints as the run (2.5 matched writer/reader pairs per node); floor_s: an estimate of the run without our glue, the direct transport's wall (the model) + node_steps x rtt_us (each step is a message to one node and its answer) + startup_s; the steps of one round trip overlap in part and rtt_us is itself measured, so it can come out above wall_s; x_floor = wall_s / floor_s");
        // The cost of recording on this transport: 80 vehicles with and without --record.
        {
            let sc = scenario(80, 250.0)?;
            let dir = std::env::temp_dir().join(format!("v2x-emu-bench-bag-ros2-{}", std::process::id()));
            let mut walls = [f64::INFINITY; 2];
            for rep in 0..a.repeat.max(1) {
                for (k, record) in [false, true].into_iter().enumerate() {
                    let mut opts =
                        Ros2Options::new(Pace::Max, (domain_id + 150 + 2 * rep as u16 + k as u16) % 233, discovery);
                    opts.pin_cpu = ros2::current_cpu();
                    let mut sinks = v2x_core::stream::Sinks::default();
                    if record {
                        sinks.0.push(Box::new(v2x_record::bag::BagWriter::create(&dir, sc.clone())?));
                    }
                    let t0 = Instant::now();
                    let (res, _) = ros2::run(sc.clone(), opts, sinks, Arc::new(AtomicBool::new(false)), |_| {})
                        .map_err(|f| f.error)?;
                    walls[k] = walls[k].min(t0.elapsed().as_secs_f64());
                    if let Some(e) = res.sink_error {
                        bail!("bench recording: {e}");
                    }
                }
            }
            let _ = std::fs::remove_dir_all(&dir);
            println!(
                "recording on ros2, 80 vehicles / 250 m: {:.3} s without, {:.3} s with --record ({:.2}x)",
                walls[0],
                walls[1],
                walls[1] / walls[0]
            );
        }
        // The same network as three processes: the channel and two node processes (with
        // --scale also 2 000 vehicles, which one process cannot hold here: descriptors).
        println!(
            "ros2 transport, 3 processes (the channel + 2 node processes, each half the vehicles and 2 RSUs), pace max, best of {}",
            a.repeat
        );
        println!(
            "{:>8} {:>8} {:>6} {:>10} {:>12} {:>12} {:>12} {:>12} {:>12}",
            "vehicles", "radius_m", "sim_s", "wall_s", "RTF", "direct_wall", "round_trips", "node_steps", "identical"
        );
        let mut cases = vec![(80u32, 250.0, a.duration)];
        if a.scale {
            cases.push((2000, 1000.0, 5.0));
        }
        for (v, r, dur) in cases {
            let mut c = scenario(v, r)?.config().clone();
            c.duration_s = dur;
            let reference = timed_direct(Arc::new(Scenario::new(&c)?));
            let mut best = f64::INFINITY;
            let mut last = None;
            for rep in 0..a.repeat.max(1) {
                let domain = (domain_id + 200 + rep as u16 + if v == 80 { 0 } else { 10 }) % 233;
                let (wall, s, t) = bench_processes(domain, discovery, v, r, dur, a.seed)?;
                best = best.min(wall);
                last = Some((s, t));
            }
            let (s, t) = last.expect("at least one repetition");
            let strip = |mut v: serde_json::Value| {
                let o = v.as_object_mut().expect("object");
                o.remove("wall_time_s");
                o.remove("transport");
                v
            };
            let same = strip(s) == strip(serde_json::to_value(Summary::of(&reference))?);
            println!(
                "{:>8} {:>8} {:>6} {:>10.3} {:>12.2} {:>12.3} {:>12} {:>12} {:>12}",
                v,
                r,
                dur,
                best,
                dur / best,
                reference.wall_time_s,
                t["round_trips"].as_u64().unwrap_or(0),
                t["steps_sent"].as_u64().unwrap_or(0),
                if same { "yes" } else { "NO" }
            );
            if !same {
                bail!("the three-process run of {v} vehicles differs from the direct transport");
            }
            if v == 2000 {
                m.ros2_2000_split = Some((best, dur));
            }
        }
    }
    m.print(a.scale, a.transport);
    Ok(())
}

/// What one `bench` run measured of the targets of issue 11 (README, "Scale").
#[derive(Default)]
struct Measured {
    /// 80 vehicles, 250 m: (wall [s], arithmetic floor [s]).
    direct_80: Option<(f64, f64)>,
    /// 1 000 vehicles: (wall [s], floor [s], simulated [s]).
    direct_1000: Option<(f64, f64, f64)>,
    /// 10 000 vehicles: (wall [s], floor [s], simulated [s], peak RSS [MB]).
    direct_10k: Option<(f64, f64, f64, f64)>,
    /// ros2, 500 vehicles: (wall [s], simulated [s], floor [s], bare round trip [µs]).
    ros2_500: Option<(f64, f64, f64, f64)>,
    /// ros2, 1 000 vehicles: (wall [s], simulated [s], floor [s], start-up [s], bare
    /// round trip [µs]).
    ros2_1000: Option<(f64, f64, f64, f64, f64)>,
    /// ros2, 2 000 vehicles: the wall time [s], or why it could not run.
    ros2_2000: Option<Result<f64, String>>,
    /// ros2, 2 000 vehicles as three processes: (wall [s], simulated [s]).
    ros2_2000_split: Option<(f64, f64)>,
}

impl Measured {
    /// The targets side by side with what this run measured and the floor under each.
    fn print(&self, scale: bool, transport: BenchTransport) {
        let not_run = |direct: bool, big: bool| -> String {
            let wanted = if direct { BenchTransport::Ros2 } else { BenchTransport::Direct };
            match (transport == wanted, big && !scale) {
                (true, _) => format!("not run (--transport {})", if direct { "direct" } else { "ros2" }),
                (false, true) => "not run (--scale)".into(),
                (false, false) => "not run".into(),
            }
        };
        let yes = |ok: bool| if ok { "yes" } else { "NO" };
        let mut rows: Vec<[String; 5]> = Vec::new();
        let mut row = |what: &str, target: &str, got: Option<(String, String, bool)>, missing: String| {
            let (measured, floor, met) = got.unwrap_or((missing, String::new(), false));
            let met = if floor.is_empty() && measured.starts_with("not run") { "-" } else { yes(met) };
            rows.push([what.into(), target.into(), measured, floor, met.into()]);
        };
        row(
            "direct, 1 000 vehicles, 1000 m",
            ">= 10x real time (60 s in <= 6 s)",
            self.direct_1000.map(|(w, f, d)| {
                (
                    format!("{:.2}x ({w:.1} s)", d / w),
                    format!("link arithmetic alone: {:.1}x in 1 thread, {:.1}x in 2", d / f, 2.0 * d / f),
                    d / w >= 10.0,
                )
            }),
            not_run(true, false),
        );
        row(
            "direct, 80 vehicles, 250 m",
            "<= 2.5x the arithmetic floor",
            self.direct_80.map(|(w, f)| (format!("{:.1}x ({w:.3} s)", w / f), format!("floor {f:.3} s"), w / f <= 2.5)),
            not_run(true, false),
        );
        row(
            "direct, 10 000 vehicles, 3162 m",
            "peak memory <= 2 GB",
            self.direct_10k.map(|(.., rss)| (format!("{rss:.0} MB"), String::new(), rss <= 2048.0)),
            not_run(true, true),
        );
        row(
            "direct, 10 000 vehicles, 3162 m",
            ">= 0.05x real time",
            self.direct_10k.map(|(w, f, d, _)| {
                (
                    format!("{:.3}x ({w:.0} s per {d} s)", d / w),
                    format!("link arithmetic alone: {:.3}x in 1 thread", d / f),
                    d / w >= 0.05,
                )
            }),
            not_run(true, true),
        );
        let dds = |f: f64, d: f64, rt: f64| {
            format!("model + a bare DDS round trip ({rt:.0} us) per step + start-up: {:.2}x", d / f)
        };
        row(
            "ros2, one process, 500 vehicles",
            ">= 2x real time",
            self.ros2_500.map(|(w, d, f, rt)| (format!("{:.2}x ({w:.1} s)", d / w), dds(f, d, rt), d / w >= 2.0)),
            not_run(false, true),
        );
        row(
            "ros2, one process, 1 000 vehicles",
            ">= 1x real time",
            self.ros2_1000.map(|(w, d, f, _, rt)| (format!("{:.2}x ({w:.1} s)", d / w), dds(f, d, rt), d / w >= 1.0)),
            not_run(false, true),
        );
        row(
            "ros2, one process, 1 000 vehicles",
            "start-up <= 3 s",
            self.ros2_1000.map(|(_, _, _, s, _)| (format!("{s:.2} s"), String::new(), s <= 3.0)),
            not_run(false, true),
        );
        row(
            "ros2, one process, 2 000 vehicles",
            "starts and runs",
            self.ros2_2000.as_ref().map(|r| match r {
                Ok(w) => (format!("ran ({w:.1} s)"), String::new(), true),
                Err(e) => (format!("failed: {e}"), String::new(), false),
            }),
            not_run(false, true),
        );
        row(
            "ros2, 3 processes, 2 000 vehicles",
            "starts and runs (not a target; one process cannot here)",
            self.ros2_2000_split.map(|(w, d)| (format!("ran, identical ({w:.0} s per {d} s)"), String::new(), true)),
            not_run(false, true),
        );
        println!("targets (issue 11), measured in this run, side by side with the floor under each");
        let w: Vec<usize> = (0..4).map(|k| rows.iter().map(|r| r[k].chars().count()).max().unwrap_or(0)).collect();
        for r in &rows {
            println!(
                "  {:<w0$}  {:<w1$}  {:<w2$}  {:<w3$}  met: {}",
                r[0],
                r[1],
                r[2],
                r[3],
                r[4],
                w0 = w[0],
                w1 = w[1],
                w2 = w[2],
                w3 = w[3]
            );
        }
        println!(
            "  the paper sweep (< 10 min, aim < 2 min) is timed by `v2x-emu sweep --config config/sweeps/paper.toml`"
        );
    }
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
            acc += g + los as u8 as f64;
        }
    }
    let sample = (frames * (n - 1)) as f64;
    std::hint::black_box(acc);
    t0.elapsed().as_secs_f64() * links / sample
}

/// Peak resident memory of this process so far [MB].
fn peak_rss_mb() -> f64 {
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    // SAFETY: getrusage writes the struct passed.
    if unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut u) } != 0 {
        return f64::NAN;
    }
    u.ru_maxrss as f64 / 1024.0
}

/// One run as three processes of this binary: `channel` and two `nodes`. Returns the
/// wall time from the start of the processes to the channel's exit, and its
/// summary.json and transport.json.
fn bench_processes(
    domain: u16,
    discovery: Discovery,
    vehicles: u32,
    radius_m: f64,
    duration: f64,
    seed: u64,
) -> Result<(f64, serde_json::Value, serde_json::Value)> {
    use std::process::{Command, Stdio};
    let exe = std::env::current_exe()?;
    let dir = std::env::temp_dir().join(format!("v2x-bench-{}-{domain}", std::process::id()));
    let disc = if discovery == Discovery::Subnet { "subnet" } else { "localhost" };
    let cmd = |args: &[String]| {
        let mut c = Command::new(&exe);
        c.args(args).arg("--discovery").arg(disc).env("ROS_DOMAIN_ID", domain.to_string());
        c.stdout(Stdio::null()).stderr(Stdio::piped());
        c
    };
    let half = vehicles / 2;
    let t0 = Instant::now();
    let channel = cmd(&[
        "channel".into(),
        "--vehicles".into(),
        vehicles.to_string(),
        "--radius".into(),
        radius_m.to_string(),
        "--start-timeout".into(),
        "300".into(),
        "--duration".into(),
        duration.to_string(),
        "--seed".into(),
        seed.to_string(),
        "--node-timeout".into(),
        "30".into(),
        "--out".into(),
        dir.display().to_string(),
        "--quiet".into(),
    ])
    .spawn()?;
    let groups = [format!("veh_0-{},rsu_0-1", half - 1), format!("veh_{half}-{},rsu_2-3", vehicles - 1)];
    let mut nodes = Vec::new();
    for g in &groups {
        nodes.push(cmd(&["nodes".into(), "--ids".into(), g.clone(), "--quiet".into()]).spawn()?);
    }
    let out = channel.wait_with_output()?;
    let wall = t0.elapsed().as_secs_f64();
    for n in nodes {
        let _ = n.wait_with_output();
    }
    if !out.status.success() {
        bail!("bench: the channel process failed: {}", String::from_utf8_lossy(&out.stderr));
    }
    let read = |f: &str| -> Result<serde_json::Value> {
        Ok(serde_json::from_str(&std::fs::read_to_string(dir.join(f)).with_context(|| format!("bench: {f}"))?)?)
    };
    let (s, t) = (read("summary.json")?, read("transport.json")?);
    let _ = std::fs::remove_dir_all(&dir);
    Ok((wall, s, t))
}

fn cmd_sweep(a: SweepArgs) -> Result<()> {
    use v2x_emu::lab::sweep::{self, SweepConfig};
    let jobs = a.jobs.unwrap_or_else(|| std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1));
    if jobs == 0 || jobs > 1024 {
        bail!("--jobs {jobs}: allowed range is [1, 1024]");
    }
    let (sw, origin_dir) = match &a.config {
        Some(p) => {
            let text = v2x_record::files::read_text_file(p)?;
            (SweepConfig::from_toml_str(&text, &p.display().to_string())?, p.parent().map(|d| d.to_path_buf()))
        }
        None => (
            SweepConfig::from_toml_str(include_str!("../../config/sweeps/paper.toml"), "config/sweeps/paper.toml")?,
            None,
        ),
    };
    sw.validate()?;
    let base = match (&sw.base, &sw.base_preset) {
        (Some(b), _) => {
            let p = origin_dir.unwrap_or_default().join(b);
            v2x_record::files::config_from_file(&p)?
        }
        (None, Some(name)) => Config::preset(name).with_context(|| format!("unknown preset `{name}`"))?,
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

fn cmd_echo(a: EchoArgs) -> Result<()> {
    let (domain_id, env_discovery) = v2x_ros2::dds::from_env().map_err(anyhow::Error::msg)?;
    let timeout = secs("--timeout", a.timeout, 1e6)?;
    let stop = stop_on_signals("stopping");
    let n =
        ros2::echo(&a.topic, a.count, timeout, domain_id, discovery_from(a.discovery, env_discovery), stop, |line| {
            println!("{line}")
        })?;
    eprintln!("echo: {n} messages on {}", a.topic);
    Ok(())
}

fn cmd_layout(a: LayoutArgs) -> Result<()> {
    use v2x_core::node::Vehicle;
    let config = a.scenario.load()?;
    let sc = Arc::new(Scenario::new(&config)?);
    let vehicles = (0..sc.vehicles)
        .map(|id| {
            let k = Vehicle::new(id, sc.clone()).kinematics();
            ((k.x_m, k.y_m), (k.vx_mps, k.vy_mps))
        })
        .collect();
    let layout = v2x_emu::lab::plot::Layout {
        radius_m: sc.grid.radius_m,
        spacing_m: sc.grid.spacing_m,
        rsus: sc.rsu_positions.clone(),
        vehicles,
        title: format!(
            "{} vehicles, {} RSUs, R = {} m, streets every {} m (seed {})",
            sc.vehicles, sc.rsus, sc.grid.radius_m, sc.grid.spacing_m, sc.seed
        ),
    };
    v2x_emu::lab::plot::render_layout(&layout, &a.out)?;
    println!("layout written to {}", a.out.display());
    Ok(())
}

fn cmd_config(a: ConfigArgs) -> Result<()> {
    if a.list {
        for (name, text) in v2x_core::config::PRESETS {
            // A preset's leading comment says what it is.
            let about: Vec<&str> =
                text.lines().take_while(|l| l.starts_with('#')).map(|l| l.trim_start_matches('#').trim()).collect();
            println!("{name}\n    {}\n", about.join("\n    "));
        }
        return Ok(());
    }
    if let Some(path) = a.check {
        let c = v2x_record::files::config_from_file(&path)?;
        let sc = Scenario::new(&c)?;
        let direct = v2x_core::budget::estimate(&sc, v2x_core::budget::Hosting::Direct);
        let ros2 = v2x_core::budget::estimate(&sc, v2x_core::budget::Hosting::Ros2 { hosted: sc.nodes() });
        let limit = crate::sys::limit(None);
        v2x_core::budget::check(&ros2, limit.as_ref())
            .or_else(|_| v2x_core::budget::check(&direct, limit.as_ref()))
            .with_context(|| format!("{}", path.display()))?;
        println!(
            "{}: ok; a run needs about {} on the direct transport, {} on ros2 in one process",
            path.display(),
            v2x_core::budget::human(direct.total()),
            v2x_core::budget::human(ros2.total())
        );
        if let Some(why) = c.measures_nothing() {
            eprintln!("warning: this run would measure nothing ({why}); `run` would exit 3 with blr null");
        }
        return Ok(());
    }
    let c = match a.preset {
        Some(name) => Config::preset(&name).with_context(|| format!("unknown preset `{name}`"))?,
        None => Config::default(),
    };
    print!("{}", toml::to_string_pretty(&c)?);
    Ok(())
}
