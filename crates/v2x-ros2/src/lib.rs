//! The ROS 2 transport: every vehicle and RSU a tokio task holding its own ROS 2 node,
//! the channel another node, exchanging the protocol over real DDS (ros2-client on
//! RustDDS). Two roles, in one process or many:
//!
//! * the **channel** ([`channel`]): owns the scenario and the run id and publishes both
//!   on `/v2x/scenario`; waits until every node of the scenario has announced itself
//!   for this run; then drives the conservative time protocol and writes the results;
//! * a **node host** ([`host`]): a group of node machines in one process (one DDS
//!   participant), each behind its own ROS 2 node, answering the channel's steps.
//!
//! `v2x-emu run` composes both in one process ([`run`]); `v2x-emu channel`
//! ([`run_channel`]) and `v2x-emu nodes` ([`run_nodes`]) run them apart, on one host or
//! several (discovery `subnet`). Every layout gives the same results: the protocol is
//! per node and does not care which process hosts which node.
//!
//! Time protocol (conservative, owned by the channel):
//! 1. At instant `t` the channel processes its own events, then sends a `Downlink` step
//!    to every node that must act at `t`: its timer is due, one of its transmissions
//!    ended, or it is reactive and decoded a frame. Other deliveries (frames decoded by
//!    a vehicle, `TxStarted`) are batched into the node's next step: exact, because a
//!    vehicle never acts on a reception by itself.
//! 2. A step carries everything since the node's previous step, each item with a
//!    per-node delivery index, so the node checks completeness and order itself.
//! 3. The channel waits for the `Uplink` answer (same `seq`) of every node it stepped,
//!    from that node's own writer only, then applies the answers in node-id order.
//!
//! Membership and liveness: every protocol message carries the run id, and messages of
//! other runs are ignored, so runs on one domain do not mix. A node is bound to the
//! writer of its first hello; a second process announcing the same id, an id outside
//! the scenario, or an announcement after the start is refused on `/v2x/membership`.
//! Every process publishes a heartbeat every 200 ms; a node whose process falls silent
//! is lost (the run ends naming every lost node, or, in paced runs with
//! `OnNodeLoss::Continue`, the node is marked down and the run goes on).

mod channel;
pub mod dds;
pub mod external;
mod host;
pub mod pingpong;
pub mod wire;

use crate::dds::Discovery;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Duration;
use v2x_core::protocol::NodeId;
use v2x_core::run::RunResult;
use v2x_core::scenario::Scenario;
use v2x_core::time::SimTime;

pub use wire::IdSpec;

/// How fast simulated time runs against wall time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Pace {
    /// As fast as the protocol allows.
    Max,
    /// `f` simulated seconds per wall second (1 = real time).
    Factor(f64),
}

impl std::str::FromStr for Pace {
    type Err = String;
    fn from_str(s: &str) -> Result<Pace, String> {
        match s {
            "max" => Ok(Pace::Max),
            "realtime" => Ok(Pace::Factor(1.0)),
            f => match f.parse::<f64>() {
                Ok(x) if x.is_finite() && x > 0.0 && x <= 1e6 => Ok(Pace::Factor(x)),
                _ => Err(format!("--pace {f}: expected max, realtime, or a factor in (0, 1e6]")),
            },
        }
    }
}

/// What the channel does when a node's process stops (its heartbeat falls silent).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OnNodeLoss {
    /// End the run naming every lost node; outputs so far are written, partial.
    Fail,
    /// Paced runs only: mark the lost nodes down (their radios go silent), record who
    /// was lost and when, and go on.
    Continue,
}

/// Options of the channel side.
#[derive(Debug, Clone)]
pub struct Ros2Options {
    /// Pacing.
    pub pace: Pace,
    /// A live node that does not answer a step within this wall time ends the run.
    pub node_timeout: Duration,
    /// How long the channel waits for every node to announce itself.
    pub start_timeout: Duration,
    /// A node whose process sent no heartbeat for this long is lost.
    pub loss_timeout: Duration,
    /// What a lost node does to the run.
    pub on_node_loss: OnNodeLoss,
    /// DDS domain (`ROS_DOMAIN_ID`).
    pub domain_id: u16,
    /// Discovery range.
    pub discovery: Discovery,
    /// The run id; None: a fresh one.
    pub run_id: Option<String>,
    /// Fault injection for tests: this node stops answering from this instant on.
    pub stall: Option<(NodeId, SimTime)>,
    /// Fault injection for tests: every node loses the first copy of every n-th answer
    /// (as a lossy transport would); the protocol's resend must recover it.
    pub drop_every: Option<u64>,
    /// Fault injection for tests: at its first step from this instant on, this node
    /// also gets a forged step (the next seq, from the channel's own writer, as a
    /// spoofing peer would send it); the run must end tainted or failed.
    pub forge: Option<(NodeId, SimTime)>,
    /// Run the channel, the nodes and the DDS threads on this one CPU (the process's
    /// threads started by the run inherit it; the caller's mask is restored after).
    /// Measured: every DDS round trip hands a message between threads 4 times, and
    /// wake-ups across CPUs cost more than sharing one (README, "Scale").
    pub pin_cpu: Option<usize>,
}

/// A thread's CPU affinity, restored when dropped.
struct Pinned(Option<libc::cpu_set_t>);

impl Pinned {
    /// Pin the calling thread (and the threads it starts from now on) to `cpu`.
    fn to(cpu: Option<usize>) -> Result<Pinned, Ros2Error> {
        let Some(cpu) = cpu else { return Ok(Pinned(None)) };
        // SAFETY: cpu_set_t is plain data; sched_{get,set}affinity read or write the
        // set passed, of the size passed, for the calling thread (pid 0).
        unsafe {
            let mut old: libc::cpu_set_t = std::mem::zeroed();
            if libc::sched_getaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), &mut old) != 0 {
                return Err(Ros2Error::Setup(format!("pin to CPU {cpu}: {}", std::io::Error::last_os_error())));
            }
            if cpu >= libc::CPU_SETSIZE as usize || !libc::CPU_ISSET(cpu, &old) {
                return Err(Ros2Error::Setup(format!("pin to CPU {cpu}: not a CPU this process may use")));
            }
            let mut one: libc::cpu_set_t = std::mem::zeroed();
            libc::CPU_SET(cpu, &mut one);
            if libc::sched_setaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), &one) != 0 {
                return Err(Ros2Error::Setup(format!("pin to CPU {cpu}: {}", std::io::Error::last_os_error())));
            }
            Ok(Pinned(Some(old)))
        }
    }
}

impl Drop for Pinned {
    fn drop(&mut self) {
        if let Some(old) = &self.0 {
            // SAFETY: as above.
            unsafe {
                libc::sched_setaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), old);
            }
        }
    }
}

/// The CPU the calling thread runs on now (for `pin_cpu`).
pub fn current_cpu() -> Option<usize> {
    // SAFETY: no arguments; returns -1 on failure.
    let c = unsafe { libc::sched_getcpu() };
    (c >= 0).then_some(c as usize)
}

impl Ros2Options {
    /// Defaults for a run at `pace` on `domain_id` with `discovery`.
    pub fn new(pace: Pace, domain_id: u16, discovery: Discovery) -> Ros2Options {
        Ros2Options {
            pace,
            node_timeout: Duration::from_secs(10),
            start_timeout: Duration::from_secs(30),
            loss_timeout: Duration::from_secs(2),
            on_node_loss: OnNodeLoss::Fail,
            domain_id,
            discovery,
            run_id: None,
            stall: None,
            drop_every: None,
            forge: None,
            pin_cpu: None,
        }
    }
}

/// Options of a node host (`v2x-emu nodes`).
#[derive(Clone)]
pub struct NodesOptions {
    /// DDS domain.
    pub domain_id: u16,
    /// Discovery range.
    pub discovery: Discovery,
    /// Join this run; None: the only run on the domain.
    pub run_id: Option<String>,
    /// How long to wait for the channel's scenario.
    pub start_timeout: Duration,
    /// Leave when the channel sent no heartbeat for this long.
    pub channel_timeout: Duration,
    /// How this process admits the run once it knows the scenario (the memory its
    /// nodes need against what it may use); None: no check.
    pub admit: Option<v2x_core::budget::Admit>,
}

impl std::fmt::Debug for NodesOptions {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NodesOptions")
            .field("domain_id", &self.domain_id)
            .field("discovery", &self.discovery)
            .field("run_id", &self.run_id)
            .field("start_timeout", &self.start_timeout)
            .field("channel_timeout", &self.channel_timeout)
            .field("admit", &self.admit.as_ref().map(|_| "checked"))
            .finish()
    }
}

/// Why a ROS 2 run failed.
#[derive(Debug, thiserror::Error)]
pub enum Ros2Error {
    /// DDS or ros2-client refused to create an entity.
    #[error("ROS 2 setup failed: {0}")]
    Setup(String),
    /// Nodes never announced themselves.
    #[error("run {run_id}: nodes did not announce themselves within {timeout_s} s: {missing}")]
    Startup {
        /// The run.
        run_id: String,
        /// Names of the missing nodes.
        missing: String,
        /// Timeout [s].
        timeout_s: f64,
    },
    /// A live node did not answer a step in time.
    #[error("node {node} did not answer step {seq} (t = {t}) within {timeout_s} s")]
    NodeTimeout {
        /// Node name.
        node: String,
        /// Step.
        seq: u64,
        /// Instant.
        t: SimTime,
        /// Timeout [s].
        timeout_s: f64,
    },
    /// Node processes stopped.
    #[error("nodes lost at t = {t}: {nodes} (their process sent no heartbeat for {after_s} s)")]
    NodesLost {
        /// Names of every lost node.
        nodes: String,
        /// Simulated instant.
        t: SimTime,
        /// Heartbeat silence that counts as loss [s].
        after_s: f64,
    },
    /// A node host: no channel published a scenario.
    #[error("no channel published a scenario{} within {timeout_s} s (is `v2x-emu channel` running on ROS_DOMAIN_ID {domain}?)", .run_id.as_ref().map(|r| format!(" for run {r}")).unwrap_or_default())]
    NoScenario {
        /// The run looked for.
        run_id: Option<String>,
        /// Domain.
        domain: u16,
        /// Timeout [s].
        timeout_s: f64,
    },
    /// A node host: several runs on the domain and no `--run-id`.
    #[error("several runs on this domain ({runs}): pass --run-id")]
    ManyRuns {
        /// Their ids.
        runs: String,
    },
    /// A node host: the channel's scenario cannot be used.
    #[error("the scenario of run {run_id} cannot be used: {why}")]
    BadScenario {
        /// The run.
        run_id: String,
        /// Why.
        why: String,
    },
    /// A node host: the channel refused one of its nodes.
    #[error("run {run_id}: the channel refused {node}: {reason}")]
    Refused {
        /// The run.
        run_id: String,
        /// Node name.
        node: String,
        /// The channel's reason.
        reason: String,
    },
    /// The process may not open enough file descriptors for the nodes it hosts.
    #[error("{hosted} ROS 2 nodes in this process need about {needed} file descriptors ({FDS_BASE} + {FDS_PER_NODE} per node, measured), but the open-files limit is {soft} (hard limit {hard}) even after raising it: raise the hard limit (ulimit -Hn, LimitNOFILE=, docker --ulimit nofile=) or host fewer nodes per process (`v2x-emu nodes --ids`)")]
    FdLimit {
        /// Nodes hosted.
        hosted: u64,
        /// Descriptors needed.
        needed: u64,
        /// Soft limit after raising.
        soft: u64,
        /// Hard limit.
        hard: u64,
    },
    /// External vehicles in an unpaced run.
    #[error("external vehicles ({vehicles}) need a paced run (--pace realtime or a factor such as 0.5): at --pace max simulated time would race ahead of the stacks, which publish their poses on the wall clock")]
    Unpaced {
        /// Their names.
        vehicles: String,
    },
    /// External vehicles whose stacks never published a pose.
    #[error("run {run_id}: no first pose within {timeout_s} s (external.first_pose_timeout_s) from: {vehicles} (an external vehicle announces itself once its stack's first pose arrived; is the stack publishing on that topic and domain?)")]
    NoFirstPose {
        /// The run.
        run_id: String,
        /// Each vehicle with its pose topic and type.
        vehicles: String,
        /// Timeout [s].
        timeout_s: f64,
    },
    /// A node host: the channel stopped.
    #[error("run {run_id}: the channel sent no heartbeat for {after_s} s; leaving")]
    ChannelLost {
        /// The run.
        run_id: String,
        /// Silence [s].
        after_s: f64,
    },
}

/// A failed run: the error, and what was gathered before it (if the run had started).
#[derive(Debug)]
pub struct Failure {
    /// What went wrong.
    pub error: Ros2Error,
    /// The partial result, when the failure came after the start.
    pub partial: Option<Box<(RunResult, TransportStats)>>,
}

impl From<Ros2Error> for Failure {
    fn from(error: Ros2Error) -> Failure {
        Failure { error, partial: None }
    }
}

/// Counters of the transport: what came from DDS that was not accepted.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct TransportStats {
    /// The run id.
    pub run_id: String,
    /// Downlink steps sent.
    pub steps_sent: u64,
    /// Instants at which at least one node was stepped (round trips).
    pub round_trips: u64,
    /// Steps sent because a node's timer was due.
    pub steps_timer: u64,
    /// Steps sent because a node's transmission ended.
    pub steps_tx_end: u64,
    /// Steps sent because a reactive node decoded a frame.
    pub steps_rx: u64,
    /// Steps sent ahead, in the round trip of an earlier instant (lookahead).
    pub steps_ahead: u64,
    /// Instants whose answers were held because a node stepped before them in the same
    /// round trip had to be stepped again first.
    pub held_instants: u64,
    /// Uplink answers accepted.
    pub answers: u64,
    /// Uplinks from a writer that is not the claimed node's own (dropped).
    pub foreign_writer: u64,
    /// Uplinks naming a node id that does not exist (dropped).
    pub unknown_node: u64,
    /// Uplinks of another run on the same domain (dropped).
    pub other_run: u64,
    /// Announcements refused (id outside the scenario, already hosted, run started).
    pub refused: u64,
    /// Answers to a step already answered (resends; dropped, harmless).
    pub unexpected_seq: u64,
    /// Answers to a step the channel never sent: a node acted on a forged step
    /// (taints the run).
    pub answers_to_unsent_steps: u64,
    /// Downlinks the nodes dropped: from a foreign writer, for another node, out of
    /// order, with a gap in delivery indices, undecodable (as the nodes reported).
    pub forged_downlinks: u64,
    /// Anomalies the nodes reported: two different steps with one seq (taints the run).
    pub node_anomalies: u64,
    /// A protocol anomaly may have changed the results: the run ends with an error.
    pub tainted: bool,
    /// Uplinks that failed to decode or had malformed fields (dropped).
    pub malformed: u64,
    /// Steps sent again because their answer had not come within 100 ms.
    pub resent_steps: u64,
    /// Uplink items refused by the channel engine (out of range).
    pub refused_items: u64,
    /// Paced runs: steps processed later than their wall-clock target by > 10 ms.
    pub late_steps: u64,
    /// Paced runs: the largest lag behind the pace [s].
    pub max_lag_s: f64,
    /// Node processes that took part (distinct DDS participants, the channel's own
    /// included when it hosts nodes).
    pub node_processes: u64,
    /// External vehicles hosted in this process: what their stacks' topics carried.
    pub external_feeds: Vec<external::FeedStats>,
}

fn runtime() -> Result<tokio::runtime::Runtime, Ros2Error> {
    tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .enable_all()
        .build()
        .map_err(|e| Ros2Error::Setup(e.to_string()))
}

fn setup<E: std::fmt::Debug>(what: &str) -> impl FnOnce(E) -> Ros2Error + '_ {
    move |e| Ros2Error::Setup(format!("{what}: {e:?}"))
}

/// The whole network in one process: the channel and every node, one DDS participant.
/// `stop` ends the run early (outputs are marked partial); `progress` gets the
/// simulated time about once per simulated second.
pub fn run(
    sc: Arc<Scenario>,
    opts: Ros2Options,
    sinks: v2x_core::stream::Sinks,
    stop: Arc<AtomicBool>,
    progress: impl FnMut(SimTime) + Send,
) -> Result<(RunResult, TransportStats), Failure> {
    check_paced(&sc, opts.pace)?;
    ensure_fd_limit(sc.nodes() as u64)?;
    let _pinned = Pinned::to(opts.pin_cpu)?;
    runtime()?.block_on(async {
        let ctx = dds::context(opts.domain_id, opts.discovery).map_err(setup("DDS participant"))?;
        let run_id = opts.run_id.clone().unwrap_or_else(wire::new_run_id);
        let mut chan = channel::ChannelSide::new(&ctx, sc.clone(), run_id.clone(), &opts)?;
        chan.set_sinks(sinks);
        let ids: Vec<NodeId> = (0..sc.nodes()).collect();
        let faults = host::Faults { stall: opts.stall, drop_every: opts.drop_every };
        let hosted = host::NodeHost::start(
            &ctx,
            sc.clone(),
            run_id,
            &ids,
            host::ChannelWriters::Exact(chan.downlink_gids()),
            faults,
        )?;
        // In one process the channel knows each node's writer before its hello.
        chan.expect_writers(hosted.uplink_gids());
        let mut result = chan.run(&ctx, stop, progress).await;
        let feeds = hosted.feed_stats();
        hosted.shutdown().await;
        match &mut result {
            Ok((_, ts)) => ts.external_feeds = feeds,
            Err(Failure { partial: Some(p), .. }) => p.1.external_feeds = feeds,
            Err(_) => {}
        }
        result
    })
}

/// File descriptors a process holds before any node (the DDS participant, its sockets
/// and the runtime), measured: 407 with 24 nodes, 1 247 with 84.
pub const FDS_BASE: u64 = 72;
/// File descriptors per hosted ROS 2 node with its endpoints and the channel's
/// endpoints for it, measured (RustDDS opens a socket pair per reader and writer).
pub const FDS_PER_NODE: u64 = 14;

/// Raise the soft open-files limit to the hard limit (and the hard limit too where the
/// process is allowed to), and fail early, naming both
/// limits, if that is still below what `hosted` nodes need.
pub fn ensure_fd_limit(hosted: u64) -> Result<(), Ros2Error> {
    let needed = FDS_BASE + FDS_PER_NODE * hosted;
    let mut lim = libc::rlimit { rlim_cur: 0, rlim_max: 0 };
    // SAFETY: getrlimit/setrlimit only read or write the struct passed.
    if unsafe { libc::getrlimit(libc::RLIMIT_NOFILE, &mut lim) } != 0 {
        return Ok(()); // Nothing known: let the OS say it when it happens.
    }
    if lim.rlim_max < needed {
        // A privileged process (CAP_SYS_RESOURCE) may raise the hard limit too.
        let want = needed.saturating_mul(2) as libc::rlim_t;
        let raised = libc::rlimit { rlim_cur: want, rlim_max: want };
        // SAFETY: as above.
        if unsafe { libc::setrlimit(libc::RLIMIT_NOFILE, &raised) } == 0 {
            lim = raised;
        }
    }
    if lim.rlim_cur < lim.rlim_max {
        let raised = libc::rlimit { rlim_cur: lim.rlim_max, rlim_max: lim.rlim_max };
        // SAFETY: as above.
        if unsafe { libc::setrlimit(libc::RLIMIT_NOFILE, &raised) } == 0 {
            lim.rlim_cur = lim.rlim_max;
        }
    }
    if lim.rlim_cur < needed {
        return Err(Ros2Error::FdLimit { hosted, needed, soft: lim.rlim_cur, hard: lim.rlim_max });
    }
    Ok(())
}

/// External vehicles need a paced run.
fn check_paced(sc: &Scenario, pace: Pace) -> Result<(), Ros2Error> {
    if pace == Pace::Max && sc.vehicles > sc.emulated {
        return Err(Ros2Error::Unpaced { vehicles: wire::name_list(sc, sc.emulated..sc.vehicles) });
    }
    Ok(())
}

/// The channel alone (`v2x-emu channel`): publishes the scenario, waits for the node
/// processes, runs, and returns the results.
pub fn run_channel(
    sc: Arc<Scenario>,
    opts: Ros2Options,
    sinks: v2x_core::stream::Sinks,
    stop: Arc<AtomicBool>,
    progress: impl FnMut(SimTime) + Send,
) -> Result<(RunResult, TransportStats), Failure> {
    check_paced(&sc, opts.pace)?;
    let _pinned = Pinned::to(opts.pin_cpu)?;
    runtime()?.block_on(async {
        let ctx = dds::context(opts.domain_id, opts.discovery).map_err(setup("DDS participant"))?;
        let run_id = opts.run_id.clone().unwrap_or_else(wire::new_run_id);
        let mut chan = channel::ChannelSide::new(&ctx, sc.clone(), run_id, &opts)?;
        chan.set_sinks(sinks);
        chan.run(&ctx, stop, progress).await
    })
}

/// What a node host did.
#[derive(Debug, Clone)]
pub struct NodesReport {
    /// The run joined.
    pub run_id: String,
    /// The nodes hosted, by name.
    pub nodes: String,
    /// The run ended normally (every node answered its END step).
    pub finished: bool,
}

/// A group of nodes in one process (`v2x-emu nodes --ids ...`): takes the scenario from
/// the channel, hosts the nodes until the channel ends the run, and leaves. `stop`
/// (SIGTERM, Ctrl-C) makes it leave at once.
pub fn run_nodes(ids: IdSpec, opts: NodesOptions, stop: Arc<AtomicBool>) -> Result<NodesReport, Ros2Error> {
    runtime()?.block_on(host::run_remote(ids, opts, stop))
}

/// What `v2x-emu echo` reads: a user-facing topic and its type.
fn echo_type(topic: &str) -> Option<&'static str> {
    match topic {
        "/clock" => Some("rosgraph_msgs/Clock"),
        "/v2x/channel/stats" => Some(msgs_name::CHANNEL_STATS),
        t if t.starts_with("/v2x/") && t.ends_with("/rx") => Some(msgs_name::RX_FRAMES),
        t if t.starts_with("/v2x/") && t.ends_with("/state") => Some(msgs_name::NODE_STATE),
        _ => None,
    }
}

mod msgs_name {
    pub const CHANNEL_STATS: &str = "v2x_msgs/ChannelStats";
    pub const RX_FRAMES: &str = "v2x_msgs/RxFrames";
    pub const NODE_STATE: &str = "v2x_msgs/NodeState";
}

/// `v2x-emu echo`: subscribe a user-facing topic (`/clock`, `/v2x/<node>/rx`,
/// `/v2x/<node>/state`, `/v2x/channel/stats`) with a best-effort reader, as `ros2 topic
/// echo` would, and hand each message to `print` as JSON, until `count` messages or
/// `timeout`. Returns the number of messages.
pub fn echo(
    topic: &str,
    count: u64,
    timeout: Duration,
    domain_id: u16,
    discovery: Discovery,
    stop: Arc<AtomicBool>,
    mut print: impl FnMut(String),
) -> Result<u64, Ros2Error> {
    use futures::StreamExt;
    use ros2_client::qos::{Durability, History};
    let ty = echo_type(topic).ok_or_else(|| {
        Ros2Error::Setup(format!(
            "topic {topic}: echo reads /clock, /v2x/<node>/rx, /v2x/<node>/state and /v2x/channel/stats"
        ))
    })?;
    runtime()?.block_on(async {
        let ctx = dds::context(domain_id, discovery).map_err(setup("DDS participant"))?;
        let mut node = dds::lean_node(&ctx, &format!("echo_{}", std::process::id())).map_err(setup("echo node"))?;
        let qos = ros2_client::QosProfile::default()
            .reliability_best_effort()
            .durability(Durability::Volatile)
            .history(History::KeepLast { depth: 100 });
        let t = match ty {
            "rosgraph_msgs/Clock" => dds::clock_topic(&node),
            _ => dds::topic(&node, topic, ty.trim_start_matches("v2x_msgs/"), &qos),
        }
        .map_err(|e| Ros2Error::Setup(format!("topic {topic}: {e}")))?;
        let deadline = tokio::time::Instant::now() + timeout;
        let mut n = 0u64;
        macro_rules! drain {
            ($t:ty) => {{
                let sub = node.create_subscription::<$t>(&t, Some(qos.clone())).map_err(setup("subscription"))?;
                let stream = sub.async_stream();
                futures::pin_mut!(stream);
                while n < count && !stop.load(std::sync::atomic::Ordering::Relaxed) {
                    let left = deadline.saturating_duration_since(tokio::time::Instant::now());
                    if left.is_zero() {
                        break;
                    }
                    match tokio::time::timeout(left.min(Duration::from_millis(200)), stream.next()).await {
                        Ok(Some(Ok((m, _)))) => {
                            n += 1;
                            print(serde_json::to_string(&m).unwrap_or_default());
                        }
                        Ok(Some(Err(e))) => tracing::warn!("undecodable sample on {topic}: {e:?}"),
                        Ok(None) => break,
                        Err(_) => {}
                    }
                }
            }};
        }
        match ty {
            "rosgraph_msgs/Clock" => drain!(v2x_msgs::Clock),
            msgs_name::CHANNEL_STATS => drain!(v2x_msgs::ChannelStats),
            msgs_name::RX_FRAMES => drain!(v2x_msgs::RxFrames),
            _ => drain!(v2x_msgs::NodeState),
        }
        Ok(n)
    })
}
