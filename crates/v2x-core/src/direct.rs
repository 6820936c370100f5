//! The direct transport: every node machine called in one thread, around the same
//! [`Coordinator`] the ros2 transport uses. A step is a function call instead of a DDS
//! round trip; what is stepped, when, and in which order answers take effect are the
//! coordinator's, so both transports give the same results by construction.

use crate::channel::ChannelEngine;
use crate::node::Node;
use crate::protocol::{Downlink, ExternalInput, NodeId};
use crate::run::{RunResult, Transport};
use crate::scenario::Scenario;
use crate::step::node::{step_node, StepKind};
use crate::step::{Coordinator, Round, StepStats};
use crate::stream::Sinks;
use crate::time::{SimDuration, SimTime};
use std::collections::VecDeque;
use std::sync::Arc;

/// A network of node machines and the channel, stepped in one thread.
pub struct DirectNetwork {
    /// The channel engine.
    pub channel: ChannelEngine,
    /// The nodes, by id.
    pub nodes: Vec<Node>,
    coord: Coordinator,
    /// Instants stepped (channel events or node wakes).
    pub steps: u64,
    /// Downlinks the channel handed out (each a DDS item on the ros2 transport).
    pub downlinks: u64,
    /// Every downlink of the run in engine order, when enabled with
    /// [`DirectNetwork::trace`] (for tests and analysis of small scenarios: it grows with
    /// frames × receivers).
    pub log: Option<Vec<(NodeId, Downlink)>>,
    /// Recorded external inputs still to apply, per node, in order.
    inputs: Vec<VecDeque<(SimTime, ExternalInput)>>,
    /// The deliveries of the node being stepped (its memory reused from step to step).
    deliveries: Vec<Downlink>,
    /// Consumers of the user-facing stream (none by default).
    pub sinks: Sinks,
}

/// The direct transport steps a node once this many deliveries wait for it (a short
/// mailbox stays in the cache; the results do not depend on it).
pub const FLUSH_AT: usize = 16;

impl DirectNetwork {
    /// Build every node of the scenario and start them at time zero.
    pub fn new(sc: Arc<Scenario>) -> DirectNetwork {
        DirectNetwork::with_inputs(sc, Vec::new())
    }

    /// Like [`DirectNetwork::new`], feeding recorded external inputs (a replay): each is
    /// applied to its vehicle at its instant, before that vehicle acts, as the ros2 node
    /// host applied it (the poses at t = 0 before the start).
    pub fn with_inputs(sc: Arc<Scenario>, recorded: Vec<(NodeId, SimTime, ExternalInput)>) -> DirectNetwork {
        let n = sc.nodes() as usize;
        let mut net = DirectNetwork {
            channel: ChannelEngine::new(sc.clone()),
            nodes: (0..sc.nodes()).map(|id| Node::new(id, &sc)).collect(),
            coord: Coordinator::new(n, sc.end, false),
            steps: 0,
            downlinks: 0,
            log: None,
            inputs: vec![VecDeque::new(); n],
            deliveries: Vec::new(),
            sinks: Sinks::default(),
        };
        net.coord.set_flush(Some(FLUSH_AT));
        for (id, t, input) in recorded {
            if let Some(q) = net.inputs.get_mut(id as usize) {
                q.push_back((t, input));
            }
        }
        let start = net.coord.start();
        net.play(&start, StepKind::Start);
        net.finish(start);
        net
    }

    /// Step later instants in the same round while no channel event can fall between
    /// them, as the ros2 transport does at `--pace max` (the results are the same; the
    /// coordinator's counters then show the round trips a networked run needs).
    pub fn with_lookahead(mut self) -> DirectNetwork {
        self.coord.set_lookahead(true);
        self
    }

    /// Step a node only when the protocol requires it (no extra steps of full
    /// mailboxes): the coordinator's counters are then those of a networked run
    /// without lookahead. The results are the same.
    pub fn without_flush(mut self) -> DirectNetwork {
        self.coord.set_flush(None);
        self
    }

    /// The coordinator's counters: steps, round trips and why.
    pub fn step_stats(&self) -> &StepStats {
        self.coord.stats()
    }

    /// Step every node of `round` with its deliveries.
    fn play(&mut self, round: &Round, kind: StepKind) {
        for (t, id) in round.steps() {
            self.coord.swap_deliveries(id, &mut self.deliveries);
            let queue = &mut self.inputs[id as usize];
            let answer = step_node(&mut self.nodes[id as usize], kind, t, self.deliveries.drain(..), |node, _, at| {
                // Recorded inputs take effect at their instant, before the node acts.
                while queue.front().is_some_and(|(when, _)| *when <= at) {
                    let Some((_, input)) = queue.pop_front() else { break };
                    if let Some(v) = node.vehicle_mut() {
                        v.apply_input(at, input);
                    }
                }
            });
            self.coord.answer(id, answer);
        }
    }

    /// Apply a round's answers.
    fn finish(&mut self, round: Round) {
        // Our own machines only answer valid steps: a refusal is counted by the engine,
        // and an event inside a lookahead window is a bug the ros2 transport reports.
        let applied = self.coord.finish_round(&mut self.channel, round);
        debug_assert!(applied.is_ok(), "{applied:?}");
    }

    /// Recorded inputs never applied (their vehicle was not stepped at their instant):
    /// zero for a faithful record.
    pub fn unapplied_inputs(&self) -> usize {
        self.inputs.iter().map(VecDeque::len).sum()
    }

    /// Feed the user-facing stream to `sinks` from now on (finish them with
    /// [`DirectNetwork::finish_sinks`] after the run).
    pub fn with_sinks(mut self, sinks: Sinks) -> DirectNetwork {
        if !sinks.is_empty() {
            self.channel.enable_stream();
        }
        self.sinks = sinks;
        self
    }

    fn feed_sinks(&mut self, now: SimTime) {
        if !self.sinks.is_empty() {
            let ev = self.channel.take_stream();
            self.sinks.events(now, &ev);
        }
    }

    /// Finish the sinks at `end`: their reports, or the first error.
    pub fn finish_sinks(&mut self, end: SimTime) -> (Vec<String>, Option<String>) {
        if self.sinks.is_empty() {
            return (Vec::new(), None);
        }
        self.feed_sinks(end);
        match self.sinks.finish(end) {
            Ok(r) => (r, None),
            Err(e) => (Vec::new(), Some(e.to_string())),
        }
    }

    /// Record every downlink from now on in [`DirectNetwork::log`].
    pub fn trace(mut self) -> DirectNetwork {
        self.log = Some(Vec::new());
        self
    }

    /// The next instant at which anything happens.
    pub fn next_time(&mut self) -> Option<SimTime> {
        self.coord.next_instant(&mut self.channel)
    }

    /// Run one instant `t` (the value of [`DirectNetwork::next_time`]): the channel's
    /// events, then the nodes that must answer, then their answers.
    pub fn step(&mut self, t: SimTime) {
        let downs = self.channel.advance(t);
        self.steps += 1;
        self.downlinks += downs.len() as u64;
        if let Some(log) = &mut self.log {
            log.extend(downs.iter().cloned());
        }
        let round = self.coord.round(&mut self.channel, t, downs);
        self.play(&round, StepKind::Step);
        self.finish(round);
    }

    /// Run until the scenario's end; `progress` is called with the simulated time
    /// about once per simulated second, and may return false to stop early.
    pub fn run_until_end(&mut self, progress: impl FnMut(SimTime) -> bool) -> (SimTime, bool) {
        let end = self.channel.scenario().end;
        self.run_until(end, progress)
    }

    /// Run every instant before `end` (at most the scenario's end), then end the run
    /// there: every node runs its passive timers before it and takes its deliveries,
    /// and the channel closes its metrics. `progress` as in
    /// [`DirectNetwork::run_until_end`]. Returns where it ended and whether `progress`
    /// stopped it (then it ended at the first instant not run).
    pub fn run_until(&mut self, end: SimTime, mut progress: impl FnMut(SimTime) -> bool) -> (SimTime, bool) {
        let end = end.min(self.channel.scenario().end);
        let mut next_report = SimTime::ZERO;
        let mut stopped = None;
        while let Some(t) = self.next_time() {
            if t >= end {
                break;
            }
            if t >= next_report {
                if !progress(t) {
                    stopped = Some(t);
                    break;
                }
                next_report = t + SimDuration::from_millis(1000);
            }
            self.step(t);
            self.feed_sinks(t);
        }
        let at = stopped.unwrap_or(end);
        let last = self.coord.end_round(at);
        self.play(&last, StepKind::End);
        self.finish(last);
        self.channel.finish(at);
        self.feed_sinks(at);
        (at, stopped.is_some())
    }
}

/// Run a scenario on the direct transport.
pub fn run(sc: Arc<Scenario>, progress: impl FnMut(SimTime) -> bool) -> RunResult {
    run_with(sc, Sinks::default(), progress)
}

/// Run a scenario on the direct transport, feeding its user-facing stream to `sinks`.
///
/// The core has no clock: `wall_time_s` is 0 in the result, for the caller to set.
pub fn run_with(sc: Arc<Scenario>, sinks: Sinks, progress: impl FnMut(SimTime) -> bool) -> RunResult {
    let mut net = DirectNetwork::new(sc.clone()).with_sinks(sinks);
    let (reached, partial) = net.run_until_end(progress);
    let (sink_reports, sink_error) = net.finish_sinks(reached);
    net.into_result(sc, reached, partial, sink_reports, sink_error)
}

impl DirectNetwork {
    fn into_result(
        mut self,
        sc: Arc<Scenario>,
        reached: SimTime,
        partial: bool,
        sink_reports: Vec<String>,
        sink_error: Option<String>,
    ) -> RunResult {
        RunResult {
            scenario: sc,
            inputs: std::mem::take(&mut self.channel.inputs),
            metrics: self.channel.metrics,
            stats: self.channel.stats,
            transport: Transport::Direct,
            wall_time_s: 0.0,
            simulated_s: reached.as_secs_f64(),
            partial,
            lost_nodes: Vec::new(),
            tainted: false,
            sink_reports,
            sink_error,
        }
    }
}

/// What a replay feeds back: the inputs of a recorded run and where it ended.
#[derive(Debug, Clone, Default)]
pub struct Recorded {
    /// Every external input, with its node and instant, in the order applied.
    pub inputs: Vec<(NodeId, SimTime, ExternalInput)>,
    /// Where the recorded run ended (its duration, or where it was interrupted).
    pub end: SimTime,
    /// The recorded run was interrupted there.
    pub partial: bool,
}

/// Why a replay failed.
#[derive(Debug, thiserror::Error)]
#[error("replay: {0} recorded inputs were never applied (their vehicle was not stepped at their instant): the record does not belong to this scenario")]
pub struct UnappliedInputs(pub usize);

/// Replay a recorded run on the direct transport: the same machines, fed the recorded
/// inputs at their instants, ended where the recorded run ended.
pub fn replay(
    sc: Arc<Scenario>,
    r: Recorded,
    progress: impl FnMut(SimTime) -> bool,
) -> Result<RunResult, UnappliedInputs> {
    let mut net = DirectNetwork::with_inputs(sc.clone(), r.inputs);
    let (reached, stopped) = net.run_until(r.end, progress);
    if !stopped && net.unapplied_inputs() > 0 {
        return Err(UnappliedInputs(net.unapplied_inputs()));
    }
    Ok(net.into_result(sc, reached, r.partial || stopped, Vec::new(), None))
}
