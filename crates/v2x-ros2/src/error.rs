//! How a run of the ros2 transport fails, what it gathered before, and the counters of
//! what came from DDS.

use crate::external;
use crate::process::{FDS_BASE, FDS_PER_NODE};
use v2x_core::run::RunResult;
use v2x_core::time::SimTime;

/// Why a ROS 2 run failed.
#[derive(Debug, thiserror::Error)]
pub enum Ros2Error {
    /// DDS or ros2-client refused to create an entity.
    #[error("ROS 2 setup failed: {0}")]
    Setup(String),
    /// `echo` was given a topic it does not read.
    #[error("echo reads the user-facing topics /clock, /v2x/<node>/rx, /v2x/<node>/state, /v2x/channel/stats and /v2x/markers; {0} is none of them")]
    EchoTopic(String),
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
    /// The allocation guard refused a DDS thread an allocation over the run's memory
    /// bound, and holds that thread: this process's DDS is stopped.
    #[error("{}a DDS thread of this process asked for {bytes} bytes, over the run's memory bound (a forged DATA_FRAG claiming a huge sample?); the thread is held and the run stopped", .t.map(|t| format!("at t = {t}: ")).unwrap_or_default())]
    MemoryRefused {
        /// The allocation refused [bytes].
        bytes: u64,
        /// Simulated instant the run stopped at (the channel's).
        t: Option<v2x_core::time::SimTime>,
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
    /// Two processes that hold the run's secret claimed one node: the run ends, tainted.
    #[error("run {run_id}: {node} was claimed by two processes that hold the run secret (writers {first} and {second}); the run is tainted: start each node in one process only, and keep the secret to the run's own processes")]
    Conflict {
        /// The run.
        run_id: String,
        /// Node name.
        node: String,
        /// The writer bound first (GID, hex).
        first: String,
        /// The writer that claimed it too (GID, hex).
        second: String,
    },
    /// A node host: no scenario on the domain carried this run secret's tag.
    #[error("{count} scenario(s) seen on ROS_DOMAIN_ID {domain} ({runs}), none tagged with this process's run secret (fingerprint {fingerprint}): give every process of the run the channel's secret (--run-secret or V2X_RUN_SECRET)")]
    Unauthenticated {
        /// Scenarios seen.
        count: u64,
        /// Their run ids.
        runs: String,
        /// Domain.
        domain: u16,
        /// The fingerprint of the secret held.
        fingerprint: String,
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
    /// Announcements refused (id outside the scenario, run started).
    pub refused: u64,
    /// Protocol messages of this run without a valid tag of the run secret: hellos,
    /// answers and heartbeats of processes that do not hold it (dropped).
    pub unauthenticated: u64,
    /// Participants of other DDS domains that reached this run (their locators are ports
    /// of another domain's range): they could read the user-facing topics
    /// (`crate::neighbours`) [participants].
    pub foreign_domain_participants: u64,
    /// Nodes claimed by two processes that both hold the secret (ends the run, tainted).
    pub membership_conflicts: u64,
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
