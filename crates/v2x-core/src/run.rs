//! What a run produced, whichever transport carried it.

use crate::channel::EngineStats;
use crate::metrics::Metrics;
use crate::scenario::Scenario;
use std::sync::Arc;

/// Which transport carried the protocol.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Transport {
    /// Node machines called in one thread over the channel's event queue.
    Direct,
    /// Every node a ROS 2 node on DDS.
    Ros2,
}

impl Transport {
    /// The name used on the command line and in `summary.json`.
    pub fn name(self) -> &'static str {
        match self {
            Transport::Direct => "direct",
            Transport::Ros2 => "ros2",
        }
    }
}

/// What a run produced.
#[derive(Debug)]
pub struct RunResult {
    /// The scenario.
    pub scenario: Arc<Scenario>,
    /// Ground-truth metrics.
    pub metrics: Metrics,
    /// Channel engine counters.
    pub stats: EngineStats,
    /// The transport.
    pub transport: Transport,
    /// Wall-clock time of the run [s].
    pub wall_time_s: f64,
    /// Simulated time actually reached [s] (less than the duration if interrupted).
    pub simulated_s: f64,
    /// The run stopped before its end.
    pub partial: bool,
    /// Nodes lost during the run (their process stopped) and when; always empty on the
    /// direct transport.
    pub lost_nodes: Vec<(crate::protocol::NodeId, crate::time::SimTime)>,
    /// Every external input applied, with its node and instant, in the order applied
    /// (the record a replay feeds back).
    pub inputs: Vec<(crate::protocol::NodeId, crate::time::SimTime, crate::protocol::ExternalInput)>,
    /// A protocol anomaly (a forged step acted on) may have changed the results; always
    /// false on the direct transport.
    pub tainted: bool,
    /// What the consumers of the user-facing stream (a recording, a live view) report
    /// at the end, one line each.
    pub sink_reports: Vec<String>,
    /// The first consumer that failed (e.g. the recording's disk filled up).
    pub sink_error: Option<String>,
}

impl RunResult {
    /// The instant the run ended at (its end, or where it was interrupted).
    pub fn end(&self) -> crate::time::SimTime {
        if self.partial {
            crate::time::SimTime::from_secs_f64(self.simulated_s)
        } else {
            self.scenario.end
        }
    }
}
