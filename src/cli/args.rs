//! Arguments several subcommands share: the scenario, the transport, the ROS 2
//! options, the recording and live view.

use super::secs;
use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use std::path::PathBuf;
use std::sync::Arc;
use v2x_core::config::Config;
use v2x_core::scenario::Scenario;
use v2x_ros2::dds::Discovery;
use v2x_ros2::{self as ros2, OnNodeLoss, Pace, Ros2Options};

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum TransportArg {
    Direct,
    Ros2,
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum DiscoveryArg {
    Localhost,
    Subnet,
}

#[derive(Args)]
pub(crate) struct ScenarioArgs {
    /// Scenario file (TOML); without it, the built-in default (Table I, 250 m, 80 vehicles).
    #[arg(long)]
    pub(crate) config: Option<PathBuf>,
    /// A shipped preset instead of a file: paper-250m, paper-500m, paper-1000m,
    /// paper-eval-250m/500m/1000m, realistic-80211p, etsi-highway, hidden-terminal-stress, baseline,
    /// first-version (`v2x-emu config --list` describes them).
    #[arg(long, conflicts_with = "config")]
    pub(crate) preset: Option<String>,
    /// Override vehicles.count.
    #[arg(long)]
    pub(crate) vehicles: Option<u32>,
    /// Override area.radius_m [m].
    #[arg(long)]
    pub(crate) radius: Option<f64>,
    /// Override duration_s [s].
    #[arg(long)]
    pub(crate) duration: Option<f64>,
    /// Override the master seed.
    #[arg(long)]
    pub(crate) seed: Option<u64>,
    /// Override the vehicles' beacon-rate policy: game, dcc-reactive, dcc-adaptive or
    /// fixed (sets `rate_policy`, and `mechanisms.rate_game` to match).
    #[arg(long, value_name = "POLICY", value_parser = ["game", "dcc-reactive", "dcc-adaptive", "fixed"])]
    pub(crate) rate_policy: Option<String>,
    /// The memory a run may use [GB]; default 80 % of what the host has available. A
    /// run whose estimate is larger is refused before it starts.
    #[arg(long)]
    pub(crate) max_memory_gb: Option<f64>,
}

/// Refuse a run that cannot fit before it starts, and bound the allocator for it.
pub(crate) fn check_memory(sc: &Scenario, hosting: v2x_core::budget::Hosting, max_gb: Option<f64>) -> Result<()> {
    let max = match max_gb {
        None => None,
        Some(g) if g.is_finite() && g > 0.0 && g <= 1e6 => Some((g * (1u64 << 30) as f64) as u64),
        Some(g) => bail!("--max-memory-gb {g}: allowed range is (0, 1e6]"),
    };
    crate::sys::admit_run(&v2x_core::budget::estimate(sc, hosting), max)?;
    Ok(())
}

impl ScenarioArgs {
    pub(crate) fn load(&self) -> Result<Config> {
        let mut c = match (&self.config, &self.preset) {
            (Some(p), _) => v2x_record::files::config_from_file(p)?,
            (None, Some(name)) => {
                let mut c = Config::preset(name).with_context(|| {
                    let names: Vec<&str> = v2x_core::config::PRESETS.iter().map(|(n, _)| *n).collect();
                    format!("unknown preset `{name}`; known presets: {}", names.join(", "))
                })?;
                v2x_record::files::locate_trace(&mut c, std::path::Path::new(v2x_core::config::PRESET_DIR))?;
                c
            }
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
pub(crate) enum NodeLossArg {
    Fail,
    Continue,
}

/// Options of the channel side of the ros2 transport.
#[derive(Args)]
pub(crate) struct Ros2Args {
    /// Pacing of the ros2 transport: max, realtime, or a factor of real time.
    #[arg(long, default_value = "max")]
    pub(crate) pace: String,
    /// ros2: a live node that does not answer a step within this many wall seconds
    /// ends the run.
    #[arg(long, default_value_t = 10.0)]
    pub(crate) node_timeout: f64,
    /// ros2: DDS discovery range; default from ROS_AUTOMATIC_DISCOVERY_RANGE, else localhost.
    #[arg(long, value_enum)]
    pub(crate) discovery: Option<DiscoveryArg>,
    /// ros2: how long the channel waits for every node to announce itself [s].
    #[arg(long, default_value_t = 30.0)]
    pub(crate) start_timeout: f64,
    /// ros2, paced runs: wait this long once every node is here before t = 0, so that
    /// subscribers already waiting (echo, a viewer, a logger) are matched and miss
    /// nothing [s].
    #[arg(long, default_value_t = 0.0)]
    pub(crate) start_delay: f64,
    /// ros2: a node whose process sent no heartbeat for this long is lost [s].
    #[arg(long, default_value_t = 2.0)]
    pub(crate) loss_timeout: f64,
    /// ros2: what a lost node does: end the run naming it (fail), or, in paced runs,
    /// mark it down and go on (continue).
    #[arg(long, value_enum, default_value = "fail")]
    pub(crate) on_node_loss: NodeLossArg,
    /// ros2: the run id node processes join with `--run-id` (default: a fresh one).
    #[arg(long)]
    pub(crate) run_id: Option<String>,
    /// ros2: the run secret every node process must hold (at least 16 printable
    /// characters); default V2X_RUN_SECRET, else a fresh one (`channel` prints it).
    /// Every protocol message is tagged with it (docs/security.md). Prefer the
    /// environment variable: a command line is visible to every local user.
    #[arg(long)]
    pub(crate) run_secret: Option<String>,
    /// Fault injection (tests): NODE@SECONDS makes that node stop answering at that
    /// simulated time, e.g. veh_3@2.5.
    #[arg(long, hide = true)]
    pub(crate) fault_stall: Option<String>,
    /// Fault injection (tests): every node loses the first copy of every N-th answer.
    #[arg(long, hide = true)]
    pub(crate) fault_drop_every: Option<u64>,
    /// ros2: DDS Security enclave (with ROS_SECURITY_ENABLE=true and
    /// ROS_SECURITY_KEYSTORE); default ROS_SECURITY_ENCLAVE_OVERRIDE, else /v2x_emu.
    #[arg(long)]
    pub(crate) enclave: Option<String>,
    /// Fault injection (tests): NODE@SECONDS sends that node a forged step (as a
    /// spoofing DDS peer would) at its first step from then on.
    #[arg(long, hide = true)]
    pub(crate) fault_forge: Option<String>,
    /// Fault injection (tests): NODE@SECONDS replays that node's previous step after
    /// its first step from then on (a captured step sent again, its tag intact).
    #[arg(long, hide = true)]
    pub(crate) fault_replay: Option<String>,
    /// ros2: run the channel, the nodes and the DDS threads on one CPU: `auto` (the
    /// default) pins `run` (the whole network in one process) to the CPU it starts on
    /// and leaves `channel` unpinned; `off`; or a CPU number. One CPU is faster than
    /// two for the DDS round trips (docs/performance.md).
    #[arg(long, default_value = "auto")]
    pub(crate) pin_cpu: String,
}

/// A fault injection's NODE@SECONDS.
fn node_at(
    sc: &Scenario,
    flag: &str,
    spec: Option<&str>,
) -> Result<Option<(v2x_core::protocol::NodeId, v2x_core::time::SimTime)>> {
    let Some(spec) = spec else { return Ok(None) };
    let (name, at) = spec.split_once('@').with_context(|| format!("{flag} expects NODE@SECONDS"))?;
    let id = sc.node_id(name).with_context(|| format!("{flag}: unknown node `{name}`"))?;
    let at: f64 = at.parse().with_context(|| format!("{flag}: SECONDS is not a number"))?;
    Ok(Some((id, v2x_core::time::SimTime::from_secs_f64(at))))
}

/// The run secret from `--run-secret`, else `V2X_RUN_SECRET`, else None.
pub(crate) fn run_secret(flag: Option<&str>) -> Result<Option<ros2::RunSecret>> {
    let (text, from) = match flag {
        Some(t) => (t.to_string(), "--run-secret".to_string()),
        None => match std::env::var(ros2::auth::SECRET_ENV) {
            Ok(t) => (t, ros2::auth::SECRET_ENV.to_string()),
            Err(_) => return Ok(None),
        },
    };
    ros2::RunSecret::parse(&text).map(Some).map_err(|e| anyhow::anyhow!("{from}: {e}"))
}

impl Ros2Args {
    pub(crate) fn options(&self, sc: &Scenario) -> Result<Ros2Options> {
        let pace: Pace = self.pace.parse()?;
        let (domain_id, env_discovery) = v2x_ros2::dds::from_env()?;
        let mut o = Ros2Options::new(pace, domain_id, discovery_from(self.discovery, env_discovery));
        o.node_timeout = secs("--node-timeout", self.node_timeout, 3600.0)?;
        o.start_timeout = secs("--start-timeout", self.start_timeout, 3600.0)?;
        if self.start_delay != 0.0 {
            o.start_delay = secs("--start-delay", self.start_delay, 3600.0)?;
            if pace == Pace::Max {
                bail!(
                    "--start-delay needs a paced run (--pace realtime or a factor): at --pace max nobody watches live"
                );
            }
        }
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
        o.run_id.clone_from(&self.run_id);
        o.secret = run_secret(self.run_secret.as_deref())?;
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
        o.forge = node_at(sc, "--fault-forge", self.fault_forge.as_deref())?;
        o.replay = node_at(sc, "--fault-replay", self.fault_replay.as_deref())?;
        Ok(o)
    }
}

pub(crate) fn discovery_from(arg: Option<DiscoveryArg>, env: Discovery) -> Discovery {
    match arg {
        Some(DiscoveryArg::Localhost) => Discovery::Localhost,
        Some(DiscoveryArg::Subnet) => Discovery::Subnet,
        None => env,
    }
}

/// What to do with the user-facing topics besides DDS.
#[derive(Args)]
pub(crate) struct SurfaceArgs {
    /// Record the user-facing topics as a rosbag2 folder (MCAP + metadata.yaml) in DIR,
    /// default OUT/bag (docs/recording.md).
    #[arg(long, value_name = "DIR", num_args = 0..=1)]
    pub(crate) record: Option<Option<PathBuf>>,
    /// Serve the run live over the Foxglove WebSocket protocol on ADDR (default
    /// 127.0.0.1:8765, this host only): the user-facing topics and a 3D scene; best with
    /// --pace realtime (docs/recording.md).
    #[arg(long, value_name = "ADDR", num_args = 0..=1, default_missing_value = v2x_record::live::DEFAULT_ADDR)]
    pub(crate) foxglove: Option<String>,
    /// Allow --foxglove on an address other than loopback: the view has no access
    /// control, anyone who reaches the port sees the run.
    #[arg(long, requires = "foxglove")]
    pub(crate) foxglove_public: bool,
    /// Viewers of the live view at once; more are refused [clients].
    #[arg(long, value_name = "N", default_value_t = 8, value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub(crate) foxglove_max_clients: u32,
    /// A viewer that reads nothing for this long while messages wait is disconnected [s].
    #[arg(long, value_name = "S", default_value_t = 10.0)]
    pub(crate) foxglove_idle_timeout: f64,
    /// Capture every frame put on air into FILE, a pcap of 802.11 frames with radiotap
    /// headers that Wireshark dissects (GeoNetworking, BTP, CAM with beacons.format =
    /// "cam"); stamped with simulated time (docs/messages.md).
    #[arg(long, value_name = "FILE")]
    pub(crate) pcap: Option<PathBuf>,
    /// Capture what each node decoded into DIR/<node>.pcap, with the received power and
    /// the SINR in the radiotap header (docs/messages.md).
    #[arg(long, value_name = "DIR")]
    pub(crate) pcap_rx: Option<PathBuf>,
}

impl SurfaceArgs {
    /// The sinks asked for, created (a bad directory fails before the run).
    pub(crate) fn sinks(&self, sc: &Arc<Scenario>, out: Option<&PathBuf>) -> Result<v2x_core::stream::Sinks> {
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
            if !v2x_record::live::is_loopback(&host) && !self.foxglove_public {
                bail!(
                    "--foxglove {addr}: not a loopback address; the live view has no access control, so serving it beyond this host needs --foxglove-public"
                );
            }
            let t = self.foxglove_idle_timeout;
            if !(t.is_finite() && (0.1..=3600.0).contains(&t)) {
                bail!("--foxglove-idle-timeout {t}: allowed range is [0.1, 3600] s");
            }
            let limits = v2x_record::door::DoorLimits {
                max_clients: self.foxglove_max_clients as usize,
                idle_timeout: std::time::Duration::from_secs_f64(t),
                ..v2x_record::door::DoorLimits::default()
            };
            let view = v2x_record::live::LiveView::start(&host, port, sc.clone(), limits)?;
            let url = v2x_record::live::ws_url(&host, view.port());
            eprintln!("live view: {url} (Foxglove: Open connection, Foxglove WebSocket)");
            if !v2x_record::live::is_loopback(&host) {
                eprintln!("live view: WARNING: served beyond this host (--foxglove-public): anyone who reaches {url} sees the run");
            }
            sinks.0.push(Box::new(view));
        }
        if self.pcap.is_some() || self.pcap_rx.is_some() {
            let w = v2x_record::pcap::PcapWriter::create(sc.clone(), self.pcap.as_deref(), self.pcap_rx.as_deref())
                .map_err(|e| anyhow::anyhow!("--pcap: {e}"))?;
            sinks.0.push(Box::new(w));
        }
        Ok(sinks)
    }
}
