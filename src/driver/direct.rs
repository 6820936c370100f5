//! The direct transport: every node machine called in one thread over the channel
//! engine's event queue, following the protocol's step semantics exactly.

use super::{RunResult, Transport};
use crate::channel::ChannelEngine;
use crate::node::Node;
use crate::protocol::{Downlink, ExternalInput, NodeId, NodeMachine, Ready, TxEndReaction, Uplink};
use crate::queue::IndexedHeap;
use crate::scenario::Scenario;
use crate::surface::Sinks;
use crate::time::SimTime;
use std::collections::VecDeque;
use std::sync::Arc;
use std::time::Instant;

/// A network of node machines and the channel, stepped in one thread.
pub struct DirectNetwork {
    /// The channel engine.
    pub channel: ChannelEngine,
    /// The nodes, by id.
    pub nodes: Vec<Node>,
    wake: Vec<Option<SimTime>>,
    ready: Vec<Ready>,
    /// Pending wake-ups, one per node (none stale).
    heap: IndexedHeap,
    touched: Vec<bool>,
    touched_list: Vec<NodeId>,
    scratch: Vec<Uplink>,
    /// Instants stepped.
    pub steps: u64,
    /// Downlinks handed to the nodes.
    pub downlinks: u64,
    /// Instants at which some node had to answer (a timer, a `TxEnded`, or a
    /// reception at a reactive node): the round trips a networked transport needs.
    pub answer_steps: u64,
    /// What a lookahead in the conservative protocol could save at most: the answer
    /// instants grouped while no channel event happens after the group's first instant
    /// (each group would be one round trip). An upper bound: it ignores that a node
    /// stepped in a group may put a frame on air within the window.
    pub lookahead_groups: u64,
    /// The same grouping with the exact window of this model: a node stepped at t whose
    /// medium is idle may have a frame on air from the first slot boundary after t (its
    /// backoff may be 0 slots), so it ends the group's window one slot after t at the
    /// latest; a node whose medium is busy cannot transmit before the next channel
    /// event, which ends every group anyway.
    pub lookahead_slot_groups: u64,
    group_open: Option<SimTime>,
    /// The window end of the exact grouping, while a group is open.
    slot_group_end: Option<SimTime>,
    /// Every downlink of the run in order, when enabled with [`DirectNetwork::trace`]
    /// (for tests and analysis of small scenarios: it grows with frames × receivers).
    pub log: Option<Vec<(NodeId, Downlink)>>,
    /// Recorded external inputs still to apply, per node, in order.
    inputs: Vec<VecDeque<(SimTime, ExternalInput)>>,
    /// Consumers of the user-facing stream (none by default).
    pub sinks: Sinks,
}

impl DirectNetwork {
    /// Build every node of the scenario and start them at time zero.
    pub fn new(sc: Arc<Scenario>) -> DirectNetwork {
        DirectNetwork::with_inputs(sc, Vec::new())
    }

    /// Like [`DirectNetwork::new`], feeding recorded external inputs (a replay): each is
    /// applied to its vehicle at its instant, before that vehicle's step, as the ROS 2
    /// host applied it (the poses at t = 0 before the start).
    pub fn with_inputs(sc: Arc<Scenario>, recorded: Vec<(NodeId, SimTime, ExternalInput)>) -> DirectNetwork {
        let channel = ChannelEngine::new(sc.clone());
        let nodes: Vec<Node> = (0..sc.nodes()).map(|id| Node::new(id, &sc)).collect();
        let n = nodes.len();
        let mut net = DirectNetwork {
            channel,
            nodes,
            wake: vec![None; n],
            ready: vec![
                Ready {
                    next_event: None,
                    next_passive: None,
                    reactive: crate::protocol::Reactivity::None,
                    on_tx_end: TxEndReaction::Nothing,
                    reactive_after_tx_end: crate::protocol::Reactivity::None,
                };
                n
            ],
            heap: IndexedHeap::new(n),
            touched: vec![false; n],
            touched_list: Vec::new(),
            scratch: Vec::new(),
            steps: 0,
            downlinks: 0,
            answer_steps: 0,
            lookahead_groups: 0,
            lookahead_slot_groups: 0,
            group_open: None,
            slot_group_end: None,
            log: None,
            inputs: vec![VecDeque::new(); n],
            sinks: Sinks::default(),
        };
        for (id, t, input) in recorded {
            if let Some(q) = net.inputs.get_mut(id as usize) {
                q.push_back((t, input));
            }
        }
        for id in 0..n as NodeId {
            net.apply_inputs(id, SimTime::ZERO);
            net.nodes[id as usize].start(SimTime::ZERO);
            net.flush(id);
        }
        net
    }

    /// Apply node `id`'s recorded inputs of instant `t`.
    fn apply_inputs(&mut self, id: NodeId, t: SimTime) {
        let q = &mut self.inputs[id as usize];
        while q.front().is_some_and(|(at, _)| *at <= t) {
            let Some((_, input)) = q.pop_front() else { break };
            if let Some(v) = self.nodes[id as usize].vehicle_mut() {
                v.apply_input(t, input);
            }
        }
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
            self.channel.enable_surface();
        }
        self.sinks = sinks;
        self
    }

    fn feed_sinks(&mut self, now: SimTime) {
        if !self.sinks.is_empty() {
            let ev = self.channel.take_surface();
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
            Err(e) => (Vec::new(), Some(format!("{e:#}"))),
        }
    }

    /// Record every downlink from now on in [`DirectNetwork::log`].
    pub fn trace(mut self) -> DirectNetwork {
        self.log = Some(Vec::new());
        self
    }

    fn flush(&mut self, id: NodeId) {
        let node = &mut self.nodes[id as usize];
        self.scratch.clear();
        while let Some(u) = node.poll_uplink() {
            self.scratch.push(u);
        }
        self.scratch.sort_by_key(Uplink::canonical_rank);
        for u in self.scratch.drain(..) {
            // Our own machines only send valid uplinks; a refusal is counted by the engine.
            let _ = self.channel.handle_uplink(id, u);
        }
        let ready = node.ready();
        self.ready[id as usize] = ready;
        let next = ready.next_any();
        if next != self.wake[id as usize] {
            self.wake[id as usize] = next;
            match next {
                Some(t) => self.heap.set(id, t),
                None => {
                    self.heap.remove(id);
                }
            }
        }
    }

    fn next_node_time(&mut self) -> Option<SimTime> {
        self.heap.peek().map(|(t, _)| t)
    }

    /// The next instant at which anything happens.
    pub fn next_time(&mut self) -> Option<SimTime> {
        match (self.channel.next_event_time(), self.next_node_time()) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// Run one instant `t` (the value of [`DirectNetwork::next_time`]).
    pub fn step(&mut self, t: SimTime) {
        let downs = self.channel.advance(t);
        self.steps += 1;
        self.downlinks += downs.len() as u64;
        if let Some(log) = &mut self.log {
            log.extend(downs.iter().cloned());
        }
        // Would a networked transport need an answer at this instant? (From each node's
        // answer at its last step, as a networked channel knows it.)
        let mut idle_answer = false;
        let mut answer = false;
        for (id, d) in &downs {
            let r = &self.ready[*id as usize];
            let a = match d {
                Downlink::TxEnded { .. } => {
                    matches!(r.on_tx_end, TxEndReaction::Step | TxEndReaction::StepIfDeliveries)
                }
                Downlink::Rx(rx) => r.reactive.reacts_to(rx.frame.kind),
                Downlink::TxStarted { .. } | Downlink::Cbr { .. } | Downlink::Sensed(_) => false,
            };
            answer |= a;
            idle_answer |= a && !self.channel.is_busy(*id);
        }
        for (id, d) in &downs {
            self.nodes[*id as usize].handle_downlink(d);
            self.touch(*id);
        }
        while let Some((nt, id)) = self.heap.peek() {
            if nt > t {
                break;
            }
            self.heap.pop();
            self.touch(id);
            let a = self.ready[id as usize].next_event == Some(nt);
            answer |= a;
            idle_answer |= a && !self.channel.is_busy(id);
        }
        self.answer_steps += answer as u64;
        if !downs.is_empty() {
            self.group_open = None;
            self.slot_group_end = None;
        }
        if answer {
            if self.group_open.is_none() {
                self.lookahead_groups += 1;
                self.group_open = Some(t);
            }
            if self.slot_group_end.is_none_or(|end| t >= end) {
                self.lookahead_slot_groups += 1;
                self.slot_group_end = Some(SimTime(u64::MAX));
            }
            if idle_answer {
                let end = t + self.channel.scenario().slot;
                self.slot_group_end = self.slot_group_end.map(|e| e.min(end));
            }
        }
        let mut list = std::mem::take(&mut self.touched_list);
        list.sort_unstable();
        for &id in &list {
            self.touched[id as usize] = false;
            if !self.inputs[id as usize].is_empty() {
                self.apply_inputs(id, t);
            }
            self.nodes[id as usize].handle_step(t);
            self.flush(id);
        }
        list.clear();
        self.touched_list = list;
    }

    fn touch(&mut self, id: NodeId) {
        if !self.touched[id as usize] {
            self.touched[id as usize] = true;
            self.touched_list.push(id);
        }
    }

    /// Run until the scenario's end; `progress` is called with the simulated time
    /// about once per simulated second, and may return false to stop early.
    pub fn run_until_end(&mut self, progress: impl FnMut(SimTime) -> bool) -> (SimTime, bool) {
        let end = self.channel.scenario().end;
        self.run_until(end, progress)
    }

    /// Run every instant before `end` (at most the scenario's end), then finish there;
    /// `progress` as in [`DirectNetwork::run_until_end`]. Returns where it finished and
    /// whether `progress` stopped it.
    pub fn run_until(&mut self, end: SimTime, mut progress: impl FnMut(SimTime) -> bool) -> (SimTime, bool) {
        let end = end.min(self.channel.scenario().end);
        let mut next_report = SimTime::ZERO;
        while let Some(t) = self.next_time() {
            if t >= end {
                break;
            }
            if t >= next_report {
                if !progress(t) {
                    self.channel.finish(t);
                    self.feed_sinks(t);
                    return (t, true);
                }
                next_report = t + crate::time::SimDuration::from_millis(1000);
            }
            self.step(t);
            self.feed_sinks(t);
        }
        self.channel.finish(end);
        self.feed_sinks(end);
        (end, false)
    }
}

/// Run a scenario on the direct transport.
pub fn run(sc: Arc<Scenario>, progress: impl FnMut(SimTime) -> bool) -> RunResult {
    run_with(sc, Sinks::default(), progress)
}

/// Run a scenario on the direct transport, feeding its user-facing stream to `sinks`.
pub fn run_with(sc: Arc<Scenario>, sinks: Sinks, progress: impl FnMut(SimTime) -> bool) -> RunResult {
    let started = Instant::now();
    let mut net = DirectNetwork::new(sc.clone()).with_sinks(sinks);
    let (reached, partial) = net.run_until_end(progress);
    let (sink_reports, sink_error) = net.finish_sinks(reached);
    let wall_time_s = started.elapsed().as_secs_f64();
    RunResult {
        scenario: sc,
        metrics: net.channel.metrics,
        stats: net.channel.stats,
        transport: Transport::Direct,
        wall_time_s,
        simulated_s: reached.as_secs_f64(),
        partial,
        lost_nodes: Vec::new(),
        inputs: std::mem::take(&mut net.channel.inputs),
        tainted: false,
        sink_reports,
        sink_error,
    }
}

/// Why a replay failed.
#[derive(Debug, thiserror::Error)]
#[error("replay: {0} recorded inputs were never applied (their vehicle was not stepped at their instant): the record does not belong to this scenario")]
pub struct UnappliedInputs(pub usize);

/// Replay a recorded run on the direct transport: the same machines, fed the recorded
/// inputs at their instants, ended where the recorded run ended.
pub fn replay(
    sc: Arc<Scenario>,
    r: crate::record::Replay,
    mut progress: impl FnMut(SimTime) -> bool,
) -> Result<RunResult, UnappliedInputs> {
    let started = Instant::now();
    let mut net = DirectNetwork::with_inputs(sc.clone(), r.inputs);
    let (reached, stopped) = net.run_until(r.end, &mut progress);
    if !stopped && net.unapplied_inputs() > 0 {
        return Err(UnappliedInputs(net.unapplied_inputs()));
    }
    Ok(RunResult {
        scenario: sc,
        wall_time_s: started.elapsed().as_secs_f64(),
        simulated_s: reached.as_secs_f64(),
        partial: r.partial || stopped,
        inputs: std::mem::take(&mut net.channel.inputs),
        metrics: net.channel.metrics,
        stats: net.channel.stats,
        transport: Transport::Direct,
        lost_nodes: Vec::new(),
        tainted: false,
        sink_reports: Vec::new(),
        sink_error: None,
    })
}
