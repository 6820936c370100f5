//! The step coordinator: the one place that decides, for every transport, which nodes
//! must answer at each instant and in which order their answers take effect.
//!
//! The channel owns time (see [`crate::protocol`]). At each instant `t` a transport
//!
//! 1. asks [`Coordinator::next_instant`] for `t` and calls the engine's `advance(t)`;
//! 2. hands the downlinks to [`Coordinator::round`], which files them in each node's
//!    mailbox and returns the [`Round`]: the nodes that must answer at `t` (a timer of
//!    theirs is due, one of their transmissions ended and they act on its end, or they
//!    react to a frame they decoded), and, with lookahead, later instants that can be
//!    stepped in the same round trip;
//! 3. steps each node of the round with what [`Coordinator::swap_deliveries`] gives it
//!    (in one thread on the direct transport, as DDS messages on ros2; the node side is
//!    [`node::step_node`]), and hands each answer to [`Coordinator::answer`];
//! 4. calls [`Coordinator::finish_round`], which applies the answers to the engine in
//!    time order, node-id order within an instant, and holds back a later instant when
//!    a node's answer must be stepped first.
//!
//! Everything else a node is owed (frames a vehicle decoded, `TxStarted`, CBR reports,
//! sensing reports) waits in its mailbox until its next step: exact, because a node only
//! acts on a delivery at its own next event or when its [`crate::protocol::Ready`] said
//! it reacts to it. The implicit-ACK wake lives here too: a vehicle whose frame ended
//! starts a timer, unless the relay that acknowledges it is already in its mailbox, and
//! a relay arriving later voids the wake.
//!
//! Lookahead (a round trip saved per instant stepped ahead, for the ros2 transport at
//! `--pace max`): a node whose medium is busy cannot go on air before the next channel
//! event (its countdown is frozen until then), so while every node stepped so far is
//! busy, the timers due before that event are stepped in the same round; the first
//! instant with an idle node is the last (it may go on air from the next slot boundary
//! on), and a node already in the round ends it. Results do not depend on it.

pub mod node;

use crate::channel::{ChannelEngine, UplinkError};
use crate::protocol::{Downlink, FrameKind, NodeId, Reactivity, Ready, TxEndReaction, Uplink};
use crate::time::SimTime;
use std::cmp::Reverse;
use std::collections::{BinaryHeap, VecDeque};

/// A node's answer that closes its step: its uplinks, in canonical order, and its
/// [`Ready`] (only `next_event` and the reactions are used here; passive timers are the
/// node's own business, run late at its next step).
#[derive(Debug, Clone, PartialEq)]
pub struct Answer {
    /// What it tells the channel, in [`Uplink::canonical_rank`] order.
    pub uplinks: Vec<Uplink>,
    /// When it must be stepped again, and what makes it act at once.
    pub ready: Ready,
}

/// One round trip: the nodes to step at an instant, and the instants stepped ahead.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Round {
    /// The instant.
    pub t: SimTime,
    /// The nodes that must answer at `t`, sorted.
    pub now: Vec<NodeId>,
    /// Later instants stepped in the same round trip (lookahead), in time order, each
    /// with its nodes, sorted.
    pub ahead: Vec<(SimTime, Vec<NodeId>)>,
    /// Nodes stepped ahead in an earlier round whose answers take effect at `t`, with
    /// those of `now`.
    held: Vec<NodeId>,
}

impl Round {
    /// Every step of the round, `(instant, node)`: those at `t` first, then the ones
    /// ahead, in time order.
    pub fn steps(&self) -> impl Iterator<Item = (SimTime, NodeId)> + '_ {
        self.now
            .iter()
            .map(|&id| (self.t, id))
            .chain(self.ahead.iter().flat_map(|(t2, ids)| ids.iter().map(move |&id| (*t2, id))))
    }

    /// Steps in the round.
    pub fn len(&self) -> usize {
        self.now.len() + self.ahead.iter().map(|(_, ids)| ids.len()).sum::<usize>()
    }

    /// Whether no node is stepped in this round.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Every node stepped in the round, sorted (a node steps at most once per round).
    pub fn nodes(&self) -> Vec<NodeId> {
        let mut v: Vec<NodeId> = self.steps().map(|(_, id)| id).collect();
        v.sort_unstable();
        v
    }

    /// Drop the nodes `keep` refuses (a node lost while the round was under way).
    pub fn retain(&mut self, mut keep: impl FnMut(NodeId) -> bool) {
        self.now.retain(|&id| keep(id));
        for (_, ids) in &mut self.ahead {
            ids.retain(|&id| keep(id));
        }
    }
}

/// Why a round could not be finished. A bug, never an input: the transport ends the run
/// with it.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum StepError {
    /// A channel event fell inside a lookahead window.
    #[error("internal: a channel event fell inside the lookahead window at t = {0}; please report this")]
    EventInWindow(SimTime),
}

/// What applying a round did.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Applied {
    /// The last instant whose answers were applied.
    pub reached: SimTime,
    /// Uplinks the engine refused (out of range), with their node.
    pub refused: Vec<(NodeId, UplinkError)>,
}

/// Counters of the coordinator: how many steps, and why.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct StepStats {
    /// Steps (a message to one node and its answer, on ros2).
    pub steps: u64,
    /// Rounds with at least one step (round trips, on ros2).
    pub round_trips: u64,
    /// Instants at which some node was stepped (what round trips would be without
    /// lookahead).
    pub answer_instants: u64,
    /// An upper bound of what a lookahead could save: answer instants grouped while
    /// no channel event happens after the group's first instant.
    pub bound_groups: u64,
    /// Steps because a node's timer was due.
    pub steps_timer: u64,
    /// Steps because a node acts on the end of its transmission.
    pub steps_tx_end: u64,
    /// Steps because a reactive node decoded a frame.
    pub steps_rx: u64,
    /// Steps taken ahead, in the round of an earlier instant.
    pub steps_ahead: u64,
    /// Instants whose answers were held because a node of the round had to be stepped
    /// again first.
    pub held_instants: u64,
    /// Answers applied.
    pub answers: u64,
    /// Extra steps of nodes whose mailbox reached the flush bound (the direct
    /// transport); not in `steps`, `round_trips` or `answer_instants`, which count what
    /// the protocol requires.
    pub steps_flush: u64,
}

/// What the coordinator knows of one node: its answer's promises and its mailbox.
#[derive(Debug, Clone)]
struct Slot {
    /// Lost: it is never stepped again and gets nothing.
    down: bool,
    /// Its next active event, as its last answer gave it.
    next_event: Option<SimTime>,
    /// Which receptions make it act at once.
    reactive: Reactivity,
    /// What it does when its transmission ends.
    on_tx_end: TxEndReaction,
    /// Its reactivity once that transmission has ended, if not stepped then.
    reactive_after_tx_end: Reactivity,
    /// The wake it will need after a transmission ended (its implicit-ACK timer), void
    /// if the relay of that message id reaches it first.
    ack_wake: Option<(SimTime, Option<u32>)>,
    /// Deliveries not yet handed to the node, in delivery order.
    mailbox: Vec<Downlink>,
    /// Decoded frames among them.
    rx_waiting: u32,
    /// The delivery index of the next downlink to this node (each node's deliveries are
    /// numbered from 0, without gaps).
    next_index: u64,
    /// Its answer to the current step, until applied.
    answer: Option<Answer>,
    /// Stepped in the current round (or held), answer not yet applied.
    stepped: bool,
}

impl Slot {
    fn new() -> Slot {
        Slot {
            down: false,
            next_event: None,
            reactive: Reactivity::None,
            on_tx_end: TxEndReaction::Step,
            reactive_after_tx_end: Reactivity::None,
            ack_wake: None,
            mailbox: Vec::new(),
            rx_waiting: 0,
            next_index: 0,
            answer: None,
            stepped: false,
        }
    }

    /// Whether a wake of this node at `t` is still live.
    fn due_at(&self, t: SimTime) -> bool {
        !self.down && (self.next_event == Some(t) || self.ack_wake.is_some_and(|(w, _)| w == t))
    }

    /// Whether the relay acknowledging beacon `msg_id` of node `id` waits in the mailbox.
    fn acked_in_mailbox(&self, id: NodeId, msg_id: u32) -> bool {
        self.mailbox.iter().any(|d| {
            matches!(d, Downlink::Rx(r) if r.frame.kind == FrameKind::Relay && r.frame.origin == id && r.frame.msg_id == msg_id)
        })
    }
}

/// The step coordinator of one run (see the module docs).
#[derive(Debug, Clone)]
pub struct Coordinator {
    slots: Vec<Slot>,
    /// Node wakes (instant, node); entries whose wake moved are skipped when they come up.
    wakes: BinaryHeap<Reverse<(SimTime, NodeId)>>,
    /// Instants stepped ahead whose answers wait to be applied, in time order.
    held: VecDeque<(SimTime, Vec<NodeId>)>,
    /// Step later instants in the same round trip.
    lookahead: bool,
    /// The run's end: no instant at or after it is stepped ahead.
    end: SimTime,
    /// An upper-bound group is open (no channel event since its first instant).
    group_open: bool,
    /// Step a node whose mailbox holds this many deliveries (without lookahead).
    flush_at: Option<usize>,
    stats: StepStats,
}

impl Coordinator {
    /// A coordinator for `nodes` nodes of a run ending at `end`, stepping ahead with
    /// `lookahead`.
    pub fn new(nodes: usize, end: SimTime, lookahead: bool) -> Coordinator {
        Coordinator {
            slots: (0..nodes).map(|_| Slot::new()).collect(),
            wakes: BinaryHeap::new(),
            held: VecDeque::new(),
            lookahead,
            end,
            group_open: false,
            flush_at: None,
            stats: StepStats::default(),
        }
    }

    /// Also step a node at the instant its mailbox reaches `at` deliveries (None: only
    /// when the protocol requires it). Extra steps are exact (a node may be stepped at
    /// any instant: deliveries and passive timers run in order either way) and keep
    /// each mailbox short: the direct transport uses it, since a step there costs a
    /// call, not a round trip, and a short mailbox stays in the cache (measured: a
    /// mailbox of a beacon interval made 200 vehicles 1.24x slower). Ignored with
    /// lookahead.
    pub fn set_flush(&mut self, at: Option<usize>) {
        self.flush_at = at.map(|k| k.max(1));
    }

    /// Step later instants in the same round trip from now on (or not).
    pub fn set_lookahead(&mut self, on: bool) {
        self.lookahead = on;
    }

    /// Its counters so far.
    pub fn stats(&self) -> &StepStats {
        &self.stats
    }

    /// Nodes coordinated.
    pub fn len(&self) -> usize {
        self.slots.len()
    }

    /// Whether it coordinates no node.
    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }

    /// Whether node `id` was marked down.
    pub fn is_down(&self, id: NodeId) -> bool {
        self.slots.get(id as usize).is_none_or(|s| s.down)
    }

    /// The first round: every node starts at t = 0.
    pub fn start(&mut self) -> Round {
        let now: Vec<NodeId> = (0..self.slots.len() as NodeId).collect();
        for s in &mut self.slots {
            s.stepped = true;
        }
        self.stats.steps += now.len() as u64;
        Round { t: SimTime::ZERO, now, ahead: Vec::new(), held: Vec::new() }
    }

    /// The last round at `end`: every node still up runs its passive timers before the
    /// end and takes its deliveries (it is not stepped at `end` itself).
    pub fn end_round(&mut self, end: SimTime) -> Round {
        let now: Vec<NodeId> = (0..self.slots.len() as NodeId).filter(|&i| !self.slots[i as usize].down).collect();
        for &id in &now {
            self.slots[id as usize].stepped = true;
        }
        Round { t: end, now, ahead: Vec::new(), held: Vec::new() }
    }

    /// The next instant at which anything happens: a channel event, a node's wake, or
    /// answers held for their instant. None: nothing is left.
    pub fn next_instant(&mut self, engine: &mut ChannelEngine) -> Option<SimTime> {
        let wake = loop {
            match self.wakes.peek() {
                Some(&Reverse((t, id))) if !self.slots[id as usize].due_at(t) => {
                    self.wakes.pop();
                }
                Some(&Reverse((t, _))) => break Some(t),
                None => break None,
            }
        };
        let held = self.held.front().map(|h| h.0);
        [engine.next_event_time(), wake, held].into_iter().flatten().min()
    }

    /// File the downlinks of instant `t` (what the engine's `advance(t)` returned) and
    /// decide the round at `t`.
    pub fn round(&mut self, engine: &mut ChannelEngine, t: SimTime, downs: Vec<(NodeId, Downlink)>) -> Round {
        let channel_event = !downs.is_empty();
        let mut now: Vec<NodeId> = Vec::new();
        let mut full: Vec<NodeId> = Vec::new();
        let flush_at = if self.lookahead { None } else { self.flush_at };
        for (id, d) in downs {
            if self.file(id, d) {
                self.mark(id, &mut now);
            } else if flush_at.is_some_and(|k| self.slots[id as usize].mailbox.len() >= k) {
                full.push(id);
            }
        }
        while let Some(&Reverse((nt, id))) = self.wakes.peek() {
            if nt > t {
                break;
            }
            self.wakes.pop();
            let s = &self.slots[id as usize];
            if s.due_at(nt) && !s.stepped {
                self.stats.steps_timer += 1;
                self.mark(id, &mut now);
            }
        }
        let required = now.len();
        for id in full {
            if !self.slots[id as usize].stepped {
                self.stats.steps_flush += 1;
                self.mark(id, &mut now);
            }
        }
        now.sort_unstable();
        let held = if self.held.front().is_some_and(|h| h.0 == t) {
            self.held.pop_front().map(|h| h.1).unwrap_or_default()
        } else {
            Vec::new()
        };
        let ahead = if self.lookahead && self.held.is_empty() && held.is_empty() && !now.is_empty() {
            self.look_ahead(engine, &now)
        } else {
            Vec::new()
        };
        let round = Round { t, now, ahead, held };
        if channel_event {
            self.group_open = false;
        }
        let instants = u64::from(required > 0) + round.ahead.len() as u64;
        if instants > 0 {
            self.stats.answer_instants += instants;
            if !self.group_open {
                self.stats.bound_groups += 1;
                self.group_open = true;
            }
            self.stats.round_trips += 1;
            self.stats.steps += (round.len() - (round.now.len() - required)) as u64;
        }
        round
    }

    /// Mark node `id` stepped in the round being built.
    fn mark(&mut self, id: NodeId, now: &mut Vec<NodeId>) {
        let s = &mut self.slots[id as usize];
        if !s.stepped {
            s.stepped = true;
            now.push(id);
        }
    }

    /// File one downlink in its node's mailbox; whether the node must answer at once.
    fn file(&mut self, id: NodeId, d: Downlink) -> bool {
        let Some(s) = self.slots.get_mut(id as usize) else { return false };
        if s.down {
            return false;
        }
        s.next_index += 1;
        let must = match &d {
            Downlink::TxEnded { t, .. } => {
                let step = match s.on_tx_end {
                    TxEndReaction::Step => true,
                    TxEndReaction::StepIfDeliveries => s.rx_waiting > 0,
                    TxEndReaction::Timer { after, unless_relay_of } => {
                        // The node will start this timer when it learns of the end,
                        // unless the implicit ACK is already among its deliveries.
                        let acked = unless_relay_of.is_some_and(|m| s.acked_in_mailbox(id, m));
                        if !acked {
                            let w = *t + after;
                            s.ack_wake = Some((w, unless_relay_of));
                            self.wakes.push(Reverse((w, id)));
                        }
                        false
                    }
                    TxEndReaction::Nothing => false,
                };
                if step {
                    self.stats.steps_tx_end += u64::from(!s.stepped);
                } else {
                    s.reactive = s.reactive_after_tx_end;
                    s.on_tx_end = TxEndReaction::Nothing;
                }
                step
            }
            Downlink::Rx(r) => {
                let f = &r.frame;
                if f.kind == FrameKind::Relay && f.origin == id {
                    if let Some((_, Some(m))) = s.ack_wake {
                        if m == f.msg_id {
                            s.ack_wake = None; // the implicit ACK voids the wake
                        }
                    }
                }
                s.rx_waiting += 1;
                let react = s.reactive.reacts_to(f.kind);
                self.stats.steps_rx += u64::from(react && !s.stepped);
                react
            }
            // A DCC vehicle acts on its CBR at its own (active) update timer; an SPS
            // vehicle uses what it sensed when it next selects a resource.
            Downlink::TxStarted { .. } | Downlink::Cbr { .. } | Downlink::Sensed(_) => false,
        };
        s.mailbox.push(d);
        must
    }

    /// The instants after `now`'s that can be stepped in the same round trip.
    fn look_ahead(&mut self, engine: &mut ChannelEngine, now: &[NodeId]) -> Vec<(SimTime, Vec<NodeId>)> {
        let mut ahead = Vec::new();
        let horizon = engine.next_event_time().unwrap_or(SimTime::MAX).min(self.end);
        let mut open = now.iter().all(|&id| engine.is_busy(id));
        while open {
            let Some(&Reverse((t2, _))) = self.wakes.peek() else { break };
            if t2 >= horizon {
                break;
            }
            let mut due: Vec<NodeId> = Vec::new();
            let mut popped: Vec<NodeId> = Vec::new();
            while let Some(&Reverse((nt, id))) = self.wakes.peek() {
                if nt != t2 {
                    break;
                }
                self.wakes.pop();
                if !self.slots[id as usize].due_at(nt) {
                    continue; // moved
                }
                popped.push(id);
                if !due.contains(&id) {
                    due.push(id);
                }
            }
            if due.is_empty() {
                continue;
            }
            if due.iter().any(|&id| self.slots[id as usize].stepped) {
                // A node of this round is due again: it must answer first.
                for id in popped {
                    self.wakes.push(Reverse((t2, id)));
                }
                break;
            }
            due.sort_unstable();
            open = due.iter().all(|&id| engine.is_busy(id));
            for &id in &due {
                self.slots[id as usize].stepped = true;
            }
            self.stats.steps_timer += due.len() as u64;
            self.stats.steps_ahead += due.len() as u64;
            ahead.push((t2, due));
        }
        ahead
    }

    /// Move the deliveries node `id` is owed for its step into `buf` (emptied first), in
    /// delivery order; the node's mailbox keeps `buf`'s memory for its next deliveries,
    /// so a step allocates nothing. Returns the delivery index of the first (the indices
    /// run on without gaps).
    pub fn swap_deliveries(&mut self, id: NodeId, buf: &mut Vec<Downlink>) -> u64 {
        buf.clear();
        let Some(s) = self.slots.get_mut(id as usize) else { return 0 };
        s.rx_waiting = 0;
        let first = s.next_index - s.mailbox.len() as u64;
        std::mem::swap(&mut s.mailbox, buf);
        first
    }

    /// The deliveries node `id` is owed, without taking them (to show them to a
    /// user-facing topic before the node's next step), with the index of the first.
    pub fn pending(&self, id: NodeId) -> (u64, &[Downlink]) {
        match self.slots.get(id as usize) {
            Some(s) => (s.next_index - s.mailbox.len() as u64, &s.mailbox),
            None => (0, &[]),
        }
    }

    /// Node `id`'s answer to its step of the current round. An answer for a node not in
    /// the round, or a second one, is ignored (the transport filters those first).
    pub fn answer(&mut self, id: NodeId, a: Answer) {
        if let Some(s) = self.slots.get_mut(id as usize) {
            if s.stepped && !s.down {
                s.answer = Some(a);
            }
        }
    }

    /// Whether node `id` has answered its current step.
    pub fn has_answered(&self, id: NodeId) -> bool {
        self.slots.get(id as usize).is_some_and(|s| s.answer.is_some())
    }

    /// Node `id` was lost: it is never stepped again, its mailbox is dropped, and its
    /// radio goes silent.
    pub fn mark_down(&mut self, engine: &mut ChannelEngine, id: NodeId) {
        if let Some(s) = self.slots.get_mut(id as usize) {
            s.down = true;
            s.answer = None;
            s.stepped = false;
            s.mailbox.clear();
            s.rx_waiting = 0;
            engine.mark_down(id);
        }
    }

    /// Apply the round's answers: those at `t` (with any held for `t`), then each
    /// instant stepped ahead in time order, unless a node answered with an event before
    /// it: that instant and the rest are held until the node has been stepped.
    pub fn finish_round(&mut self, engine: &mut ChannelEngine, round: Round) -> Result<Applied, StepError> {
        let mut out = Applied { reached: round.t, refused: Vec::new() };
        let mut now = round.now;
        now.extend(round.held);
        now.sort_unstable();
        self.apply(engine, &now, &mut out.refused);
        // Only the nodes applied so far can have a new event before an instant ahead:
        // every other live timer before the window's end was taken into the round.
        let mut applied = now;
        let mut rest = round.ahead.into_iter();
        for (t2, ids) in rest.by_ref() {
            let due_first = applied.iter().any(|&id| {
                let s = &self.slots[id as usize];
                !s.down && s.next_event.is_some_and(|nt| nt <= t2)
            });
            if due_first {
                self.held.push_back((t2, ids));
                self.stats.held_instants += 1;
                break;
            }
            if engine.next_event_time().is_some_and(|e| e <= t2) || !engine.advance(t2).is_empty() {
                return Err(StepError::EventInWindow(t2));
            }
            self.apply(engine, &ids, &mut out.refused);
            applied.extend(ids);
            out.reached = t2;
        }
        self.held.extend(rest);
        Ok(out)
    }

    /// Apply the answers of `ids` (sorted) in node-id order, each in canonical order.
    fn apply(&mut self, engine: &mut ChannelEngine, ids: &[NodeId], refused: &mut Vec<(NodeId, UplinkError)>) {
        for &id in ids {
            let s = &mut self.slots[id as usize];
            s.stepped = false;
            let Some(a) = s.answer.take() else { continue };
            self.stats.answers += 1;
            // The node now knows of every end: its own next event covers any ACK timer.
            s.ack_wake = None;
            let r = a.ready;
            s.reactive = r.reactive;
            s.on_tx_end = r.on_tx_end;
            s.reactive_after_tx_end = r.reactive_after_tx_end;
            if r.next_event != s.next_event || r.next_event.is_some() {
                s.next_event = r.next_event;
                if let Some(t) = r.next_event {
                    self.wakes.push(Reverse((t, id)));
                }
            }
            for u in a.uplinks {
                if let Err(e) = engine.handle_uplink(id, u) {
                    refused.push((id, e));
                }
            }
        }
    }
}
