//! What a run of the ros2 transport is told: its pace, what a lost node does, the
//! channel side's options and a node host's.

use crate::dds::Discovery;
use std::time::Duration;
use v2x_core::protocol::NodeId;
use v2x_core::time::SimTime;

/// How fast simulated time runs against wall time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Pace {
    /// As fast as the protocol allows.
    Max,
    /// `f` simulated seconds per wall second (1 = real time).
    Factor(f64),
}

/// A `--pace` that is none of max, realtime or a factor in (0, 1e6].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("--pace {0}: expected max, realtime, or a factor in (0, 1e6]")]
pub struct PaceError(pub String);

impl std::str::FromStr for Pace {
    type Err = PaceError;
    fn from_str(s: &str) -> Result<Pace, PaceError> {
        match s {
            "max" => Ok(Pace::Max),
            "realtime" => Ok(Pace::Factor(1.0)),
            f => match f.parse::<f64>() {
                Ok(x) if x.is_finite() && x > 0.0 && x <= 1e6 => Ok(Pace::Factor(x)),
                _ => Err(PaceError(f.to_string())),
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
    /// Paced runs: wall time between every node being here and t = 0, so that
    /// subscribers already waiting are matched and miss nothing.
    pub start_delay: Duration,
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
    /// The run secret every node process must hold (`--run-secret`,
    /// `V2X_RUN_SECRET`); None: a fresh one (in one process it never leaves it).
    pub secret: Option<crate::RunSecret>,
    /// Fault injection for tests: this node stops answering from this instant on.
    pub stall: Option<(NodeId, SimTime)>,
    /// Fault injection for tests: every node loses the first copy of every n-th answer
    /// (as a lossy transport would); the protocol's resend must recover it.
    pub drop_every: Option<u64>,
    /// Fault injection for tests: at its first step from this instant on, this node
    /// also gets a forged step (the next seq, from the channel's own writer, as a
    /// spoofing peer would send it); the run must end tainted or failed.
    pub forge: Option<(NodeId, SimTime)>,
    /// Fault injection for tests: at its first step from this instant on, this node
    /// also gets its previous step again after the new one (a captured step replayed,
    /// its tag intact); the node must drop it and the results stay exact.
    pub replay: Option<(NodeId, SimTime)>,
    /// Run the channel, the nodes and the DDS threads on this one CPU (the process's
    /// threads started by the run inherit it; the caller's mask is restored after).
    /// Measured: every DDS round trip hands a message between threads 4 times, and
    /// wake-ups across CPUs cost more than sharing one (docs/performance.md).
    pub pin_cpu: Option<usize>,
}

impl Ros2Options {
    /// Defaults for a run at `pace` on `domain_id` with `discovery`.
    pub fn new(pace: Pace, domain_id: u16, discovery: Discovery) -> Ros2Options {
        Ros2Options {
            pace,
            node_timeout: Duration::from_secs(10),
            start_timeout: Duration::from_secs(30),
            start_delay: Duration::ZERO,
            loss_timeout: Duration::from_secs(2),
            on_node_loss: OnNodeLoss::Fail,
            domain_id,
            discovery,
            run_id: None,
            secret: None,
            stall: None,
            drop_every: None,
            forge: None,
            replay: None,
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
    /// The run's secret: only a scenario, steps and heartbeats tagged with it are
    /// taken, and this process's own messages are tagged with it.
    pub secret: crate::RunSecret,
    /// How long to wait for the channel's scenario.
    pub start_timeout: Duration,
    /// Leave when the channel sent no heartbeat for this long.
    pub channel_timeout: Duration,
    /// How this process admits the run once it knows the scenario (the memory its
    /// nodes need against what it may use); None: no check.
    pub admit: Option<v2x_core::budget::Admit>,
    /// Fault injection for tests: an impostor that does not hold the run's secret
    /// joins anyway (it takes any scenario and tags its messages with its own
    /// secret), as a plain DDS peer that read the run id would.
    pub impostor: bool,
}

impl std::fmt::Debug for NodesOptions {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NodesOptions")
            .field("domain_id", &self.domain_id)
            .field("discovery", &self.discovery)
            .field("run_id", &self.run_id)
            .field("secret", &self.secret)
            .field("start_timeout", &self.start_timeout)
            .field("channel_timeout", &self.channel_timeout)
            .field("admit", &self.admit.as_ref().map(|_| "checked"))
            .field("impostor", &self.impostor)
            .finish()
    }
}
