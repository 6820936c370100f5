//! The channel side of the ROS 2 transport: an I/O loop around the core's
//! [`Coordinator`] and [`ChannelEngine`]. The coordinator decides who is stepped at each
//! instant and applies the answers; this side only carries steps and answers over DDS,
//! and owns what DDS adds: the endpoints ([`endpoints`]), membership ([`membership`]),
//! liveness ([`liveness`]), pacing and `/clock` ([`pacing`]) and the user-facing
//! `/v2x/<node>/rx` listeners ([`listeners`]).

mod endpoints;
mod listeners;
mod liveness;
mod membership;
mod pacing;

use crate::auth::{RunKey, RunSecret};
use crate::wire::{self, kind};
use crate::{Failure, Pace, Ros2Error, Ros2Options, TransportStats};
use endpoints::Endpoints;
use futures::StreamExt;
use listeners::RxListeners;
use liveness::Liveness;
use pacing::{Pacer, Wait};
use ros2_client::{Context, Gid};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};
use v2x_core::channel::ChannelEngine;
use v2x_core::protocol::{Downlink, NodeId};
use v2x_core::run::{RunResult, Transport};
use v2x_core::scenario::Scenario;
use v2x_core::step::{Coordinator, Round};
use v2x_core::stream::Sinks;
use v2x_core::time::SimTime;
use v2x_msgs as msgs;
use v2x_msgs::scene::SceneState;

/// An unanswered step is sent again after this long.
const RESEND_AFTER: Duration = Duration::from_millis(100);

/// The stream of `/v2x/uplink` samples the channel reads.
type UplinkStream<'a> = std::pin::Pin<
    &'a mut dyn futures::Stream<Item = ros2_client::ReadResult<(msgs::Uplink, ros2_client::MessageInfo)>>,
>;

/// What the channel's transport knows of one node (the coordinator knows the rest).
struct Peer {
    name: String,
    /// The node's uplink writer, bound at its hello (or known in advance in one process).
    gid: Option<Gid>,
    /// In one process: the only writer that may bind this node.
    expected: Option<Gid>,
    /// Marked down after its process was lost (paced runs, `OnNodeLoss::Continue`).
    down: bool,
    /// The seq of the last step sent.
    seq: u64,
    /// The last step sent, kept to send again if it goes unanswered.
    last_downlink: Option<msgs::Downlink>,
    /// What the node reported in its latest answer: downlinks it dropped, anomalies.
    forged_reported: u32,
    anomalies_reported: u32,
}

/// The model side of a run: the engine, the coordinator, and the stream's consumers.
pub(super) struct Sim {
    engine: ChannelEngine,
    coord: Coordinator,
    sinks: Sinks,
    /// The RViz scene (paced runs).
    scene: Option<SceneState>,
}

/// How the run is going.
struct Outcome {
    result: Result<(), Ros2Error>,
    partial: bool,
    /// A node acted on a forged step: the run ended early, tainted.
    tainted_stop: bool,
    /// The last instant whose answers were applied.
    reached: SimTime,
    /// Nodes lost, and when.
    lost: Vec<(NodeId, SimTime)>,
    /// How far the run was behind its pace at its last instant [s].
    lag_s: f64,
}

impl Outcome {
    fn fail(&mut self, e: Ros2Error) {
        self.result = Err(e);
        self.partial = true;
    }
}

/// The channel node and its endpoints.
pub(super) struct ChannelSide {
    sc: Arc<Scenario>,
    run_id: String,
    opts: Ros2Options,
    peers: Vec<Peer>,
    listeners: RxListeners,
    /// Consumers of the user-facing stream.
    sinks: Sinks,
    ends: Endpoints,
    /// The deliveries of the step message being built (its memory reused).
    deliveries: Vec<v2x_core::protocol::Downlink>,
    /// Tags and checks every protocol message of this run.
    key: RunKey,
    /// Two processes holding the run's secret claimed one node: the run ends, tainted.
    conflict: Option<Ros2Error>,
    /// The trace's presence as last announced on `/v2x/scenario` (a live trace's grows):
    /// vehicles entered, and of them, those whose leave is known.
    announced: (usize, usize),
}

impl ChannelSide {
    /// The channel node `/v2x/channel` and every endpoint it uses.
    pub(super) fn new(
        ctx: &Context,
        sc: Arc<Scenario>,
        run_id: String,
        opts: &Ros2Options,
    ) -> Result<ChannelSide, Ros2Error> {
        let ends = Endpoints::new(ctx, &sc, opts)?;
        let key = match &opts.secret {
            Some(s) => s.key(&run_id),
            None => RunSecret::generate().map_err(|e| Ros2Error::Setup(e.to_string()))?.key(&run_id),
        };
        let peers: Vec<Peer> = (0..sc.nodes())
            .map(|id| Peer {
                name: sc.node_name(id),
                gid: None,
                expected: None,
                down: false,
                seq: 0,
                last_downlink: None,
                forged_reported: 0,
                anomalies_reported: 0,
            })
            .collect();
        let listeners = RxListeners::new(peers.iter().map(|p| p.name.clone()), sc.external.udp_btp_header);
        Ok(ChannelSide {
            sc,
            run_id,
            opts: opts.clone(),
            peers,
            listeners,
            sinks: Sinks::default(),
            ends,
            deliveries: Vec::new(),
            key,
            conflict: None,
            announced: (0, 0),
        })
    }

    /// The trace vehicles known so far: SUMO id, first and last instant [s] (a last not
    /// known yet is +inf).
    fn trace_presence(&self) -> Vec<(String, f64, f64)> {
        let secs = |t: SimTime| if t == SimTime::MAX { f64::INFINITY } else { t.as_secs_f64() };
        self.sc.trace.as_ref().map_or_else(Vec::new, |t| {
            let r = t.roster();
            (0..r.entered() as NodeId)
                .filter_map(|j| Some((r.name(j)?, r.span(j)?)))
                .map(|(n, (a, b))| (n, secs(a), secs(b)))
                .collect()
        })
    }

    /// Publish `/v2x/scenario` with the trace's presence as known now.
    async fn announce(&mut self, config_json: String) {
        let trace = self.trace_presence();
        let mut announce = msgs::Scenario {
            run_id: self.run_id.clone(),
            version: env!("CARGO_PKG_VERSION").to_string(),
            config_json,
            vehicles: self.sc.vehicles,
            rsus: self.sc.rsus,
            sumo_ids: trace.iter().map(|v| v.0.clone()).collect(),
            present_from_s: trace.iter().map(|v| v.1).collect(),
            present_to_s: trace.iter().map(|v| v.2).collect(),
            auth: vec![],
        };
        self.announced = self.presence_key();
        self.key.seal(&mut announce, &self.ends.scenario_pub.gid());
        let _ = self.ends.scenario_pub.async_publish(announce).await;
    }

    /// Vehicles entered, and of them, those whose leave is known.
    fn presence_key(&self) -> (usize, usize) {
        self.sc.trace.as_ref().map_or((0, 0), |t| {
            let r = t.roster();
            let n = r.entered();
            (n, (0..n as NodeId).filter(|&j| r.span(j).is_some_and(|s| s.1 != SimTime::MAX)).count())
        })
    }

    /// On a live trace (SUMO in lock step), announce again when a vehicle has entered
    /// or left since the last announcement.
    async fn announce_presence(&mut self) {
        if self.sc.trace.as_ref().is_none_or(|t| t.roster().is_complete() && self.announced.0 > 0) {
            return;
        }
        if self.presence_key() != self.announced {
            if let Ok(json) = serde_json::to_string(self.sc.config()) {
                self.announce(json).await;
            }
        }
    }

    /// Feed the run's user-facing stream to `sinks` (a recording, a live view).
    pub(super) fn set_sinks(&mut self, sinks: Sinks) {
        self.sinks = sinks;
    }

    /// The writers of each node's steps: node processes accept steps only from them.
    pub(super) fn downlink_gids(&self) -> Vec<Gid> {
        self.ends.down_pubs.iter().map(ros2_client::Publisher::gid).collect()
    }

    /// In one process: each node may only be bound to its own, known writer.
    pub(super) fn expect_writers(&mut self, gids: Vec<Gid>) {
        for (p, g) in self.peers.iter_mut().zip(gids) {
            p.expected = Some(g);
        }
    }

    /// Publish the scenario, wait for every node, run, and return the results.
    pub(super) async fn run(
        mut self,
        ctx: &Context,
        stop: Arc<AtomicBool>,
        mut progress: impl FnMut(SimTime) + Send,
    ) -> Result<(RunResult, TransportStats), Failure> {
        let started = Instant::now();
        let mut stats = TransportStats { run_id: self.run_id.clone(), ..Default::default() };
        let (Some(up_sub), Some(hb_pub), Some(hb_sub)) =
            (self.ends.up_sub.take(), self.ends.heartbeat_pub.take(), self.ends.heartbeat_sub.take())
        else {
            return Err(Ros2Error::Setup("the channel side runs once".into()).into());
        };
        let live = Liveness::start(hb_pub, hb_sub, &self.run_id, &self.key);
        let neighbours = crate::neighbours::NeighbourWatch::start(ctx, self.opts.domain_id);
        let config_json =
            serde_json::to_string(self.sc.config()).map_err(|e| Ros2Error::Setup(format!("scenario: {e}")))?;
        // (A live trace's vehicles enter as SUMO runs: it is announced again as they do.)
        self.announce(config_json).await;
        tracing::info!(run = %self.run_id, nodes = self.sc.nodes(), "scenario published; waiting for the nodes");
        let up_stream = up_sub.async_stream();
        futures::pin_mut!(up_stream);
        let mut up_stream: UplinkStream<'_> = up_stream;
        if let Err(e) = self.await_members(&mut up_stream, &live, &stop, &mut stats).await {
            live.finish().await;
            return Err(e.into());
        }
        let processes: std::collections::BTreeSet<[u8; 12]> =
            self.peers.iter().filter_map(|p| p.gid.map(wire::participant)).collect();
        stats.node_processes = processes.len() as u64;
        tracing::info!(run = %self.run_id, processes = processes.len(), "every node is here; starting");
        crate::dds::mark_started();

        // Lookahead (pace max, no external vehicles): later instants stepped in one round trip.
        let lookahead = self.opts.pace == Pace::Max && self.sc.vehicles == self.sc.emulated;
        let mut sim = Sim {
            engine: ChannelEngine::new(self.sc.clone()),
            coord: Coordinator::new(self.sc.nodes() as usize, self.sc.end, lookahead),
            sinks: std::mem::take(&mut self.sinks),
            scene: self.ends.markers_pub.as_ref().map(|_| SceneState::new(&self.sc)),
        };
        if !sim.sinks.is_empty() || sim.scene.is_some() {
            sim.engine.enable_stream();
        }
        let mut out = Outcome {
            result: Ok(()),
            partial: false,
            tainted_stop: false,
            reached: SimTime::ZERO,
            lost: vec![],
            lag_s: 0.0,
        };
        if !self.opts.start_delay.is_zero() && self.opts.pace != Pace::Max {
            // Subscribers already waiting are matched before t = 0.
            tracing::info!(run = %self.run_id, "starting in {:.1} s (--start-delay)", self.opts.start_delay.as_secs_f64());
            tokio::time::sleep(self.opts.start_delay).await;
        }
        self.start_nodes(&mut sim, &mut up_stream, &live, &mut stats, &mut out).await;
        let mut pacer = Pacer::new(self.opts.pace);
        while out.result.is_ok() {
            if !self
                .instant(ctx, &mut sim, &mut up_stream, &live, &stop, &mut pacer, &mut progress, &mut stats, &mut out)
                .await
            {
                break;
            }
        }
        out.lag_s = pacer.lag_s;
        let final_t = if out.partial { out.reached } else { self.sc.end };
        self.end_nodes(&mut sim, &mut up_stream, &live, &mut stats, &mut out, final_t).await;
        stats.foreign_domain_participants = neighbours.count();
        self.finish(sim, live, stats, out, final_t, started).await
    }

    /// Step 1 at t = 0 for everyone, resent until answered (early samples after a
    /// match can be lost).
    async fn start_nodes(
        &mut self,
        sim: &mut Sim,
        up_stream: &mut UplinkStream<'_>,
        live: &Liveness,
        stats: &mut TransportStats,
        out: &mut Outcome,
    ) {
        let round = sim.coord.start();
        let all = round.nodes();
        for p in &mut self.peers {
            p.seq = 1;
        }
        let start_deadline = Instant::now() + self.opts.start_timeout;
        loop {
            for &id in &all {
                if !sim.coord.has_answered(id) {
                    let msg = self.step_message(&mut sim.coord, id, kind::START, SimTime::ZERO);
                    let _ = self.ends.down_pubs[id as usize].async_publish(msg).await;
                }
            }
            let until = (Instant::now() + Duration::from_millis(300)).min(start_deadline);
            if let Some(gone) = self.collect(&mut sim.coord, up_stream, &all, until, live, stats).await {
                out.fail(self.lost_error(&gone, SimTime::ZERO));
                return;
            }
            if all.iter().all(|&id| sim.coord.has_answered(id)) {
                break;
            }
            if Instant::now() >= start_deadline {
                let missing = all.iter().copied().filter(|&i| !sim.coord.has_answered(i));
                out.fail(Ros2Error::Startup {
                    run_id: self.run_id.clone(),
                    missing: wire::name_list(&self.sc, missing),
                    timeout_s: self.opts.start_timeout.as_secs_f64(),
                });
                return;
            }
        }
        self.apply(sim, round, stats, out);
    }

    /// One instant of the run: pace, publish, step who must answer, apply the answers.
    /// False when the run is over (its end, a stop, or a failure in `out`).
    #[allow(clippy::too_many_arguments)] // The loop's state, passed apart to borrow apart.
    async fn instant(
        &mut self,
        ctx: &Context,
        sim: &mut Sim,
        up_stream: &mut UplinkStream<'_>,
        live: &Liveness,
        stop: &AtomicBool,
        pacer: &mut Pacer,
        progress: &mut (impl FnMut(SimTime) + Send),
        stats: &mut TransportStats,
        out: &mut Outcome,
    ) -> bool {
        let Some(t) = sim.coord.next_instant(&mut sim.engine) else { return false };
        if t >= self.sc.end {
            return false;
        }
        if stop.load(Ordering::Relaxed) {
            // Interrupted: the run ends at the first instant not processed, exactly as a
            // run of that duration would (so a replay can end there too).
            out.partial = true;
            out.reached = t;
            return false;
        }
        if memory_stop(t, out) {
            return false;
        }
        while pacer.wait(t, &self.ends, stats).await == Wait::Slept {
            // A node lost while the run waits for its pace is noticed here too.
            if let Some(gone) = self.lost_now(&sim.coord, live, None) {
                if let Err(e) = self.on_loss(sim, &gone, t, &mut out.lost) {
                    out.fail(e);
                    return false;
                }
            }
        }
        pacer.publish(t, &self.sc, &sim.engine, &self.ends, sim.scene.as_mut()).await;
        self.announce_presence().await;
        if pacer.progress_due(t) {
            progress(t);
        }
        let downs = sim.engine.advance(t);
        let mut round = sim.coord.round(&mut sim.engine, t, downs);
        self.listeners.refresh(ctx);
        self.send_round(sim, &round).await;
        let until = Instant::now() + self.opts.node_timeout;
        let mut sent = round.nodes();
        while let Some(gone) = self.collect(&mut sim.coord, up_stream, &sent, until, live, stats).await {
            if let Err(e) = self.on_loss(sim, &gone, t, &mut out.lost) {
                out.fail(e);
                out.reached = t;
                return false;
            }
            let peers = &self.peers;
            round.retain(|id| !peers[id as usize].down);
            sent.retain(|&id| !peers[id as usize].down);
        }
        if let Some(e) = self.conflict.take() {
            out.fail(e);
            out.tainted_stop = true;
            out.reached = t;
            return false;
        }
        if stats.answers_to_unsent_steps > 0 || self.peers.iter().any(|p| p.anomalies_reported > 0) {
            // A node acted on a forged step: nothing after this instant can be trusted.
            // End here, tainted (exit 4), with the outputs so far.
            tracing::error!(run = %self.run_id, "a node acted on a forged step: ending the run at t = {t}, tainted");
            out.tainted_stop = true;
            out.partial = true;
            out.reached = t;
            return false;
        }
        if memory_stop(t, out) {
            return false;
        }
        if let Some(&id) = sent.iter().find(|&&id| !sim.coord.has_answered(id)) {
            let p = &self.peers[id as usize];
            out.fail(Ros2Error::NodeTimeout {
                node: p.name.clone(),
                seq: p.seq,
                t,
                timeout_s: self.opts.node_timeout.as_secs_f64(),
            });
            out.reached = t;
            return false;
        }
        if !self.apply(sim, round, stats, out) {
            return false;
        }
        if !sim.sinks.is_empty() || sim.scene.is_some() {
            sim.engine.set_lag_s(pacer.lag_s);
            let ev = sim.engine.take_stream();
            if let Some(s) = &mut sim.scene {
                for e in &ev {
                    s.observe(e);
                }
            }
            sim.sinks.events(out.reached, &ev);
        }
        self.show_waiting(sim).await;
        true
    }

    /// Send the steps of a round, showing the frames they carry to `/rx` listeners.
    async fn send_round(&mut self, sim: &mut Sim, round: &Round) {
        for (t, id) in round.steps().collect::<Vec<_>>() {
            let replayed = match self.opts.replay {
                Some((n, at)) if n == id && t >= at => {
                    self.opts.replay = None;
                    self.peers[id as usize].last_downlink.clone()
                }
                _ => None,
            };
            let msg = self.step_message(&mut sim.coord, id, kind::STEP, t);
            self.listeners.show(id as usize, &msg.rx, &self.ends.rx_pubs, &self.ends.udp_pubs).await;
            let forged = match self.opts.forge {
                Some((n, at)) if n == id && t >= at => {
                    self.opts.forge = None;
                    // Tagged: the forger of this fault holds the run's key, as a
                    // compromised node process would; the protocol must still catch it.
                    let mut f = msgs::Downlink {
                        seq: msg.seq + 1,
                        tx_events: vec![],
                        rx: vec![],
                        cbr: vec![],
                        sensed: vec![],
                        ..msg.clone()
                    };
                    self.key.seal(&mut f, &self.ends.down_pubs[id as usize].gid());
                    Some(f)
                }
                _ => None,
            };
            let _ = self.ends.down_pubs[id as usize].publish(msg);
            if let Some(f) = forged {
                tracing::warn!(node = id, "fault injection: a forged step {} sent", f.seq);
                let _ = self.ends.down_pubs[id as usize].publish(f);
            }
            if let Some(old) = replayed {
                tracing::warn!(node = id, "fault injection: step {} replayed", old.seq);
                let _ = self.ends.down_pubs[id as usize].publish(old);
            }
        }
    }

    /// Frames decoded by nodes that were not stepped: shown to listeners promptly.
    async fn show_waiting(&mut self, sim: &Sim) {
        for id in 0..self.peers.len() {
            if !self.listeners.listening(id) {
                continue;
            }
            let (first, pending) = sim.coord.pending(id as NodeId);
            let frames: Vec<msgs::RxFrame> = (first..)
                .zip(pending)
                .filter_map(|(index, d)| match d {
                    Downlink::Rx(r) => Some(msgs::RxFrame::from_proto(index, id as u32, r)),
                    _ => None,
                })
                .collect();
            if !frames.is_empty() {
                self.listeners.show(id, &frames, &self.ends.rx_pubs, &self.ends.udp_pubs).await;
            }
        }
    }

    /// Apply a round's answers (the coordinator's order); false, with the failure in
    /// `out`, if the round could not be applied.
    fn apply(&mut self, sim: &mut Sim, round: Round, stats: &mut TransportStats, out: &mut Outcome) -> bool {
        match sim.coord.finish_round(&mut sim.engine, round) {
            Ok(applied) => {
                for (id, e) in applied.refused {
                    stats.refused_items += 1;
                    // A flood of one refusal must not become a flood of log lines.
                    if wire::noisy(stats.refused_items) {
                        tracing::warn!(node = %self.peers[id as usize].name, "uplink item refused ({} so far): {e}", stats.refused_items);
                    }
                }
                out.reached = applied.reached;
                true
            }
            Err(e) => {
                out.fail(Ros2Error::Setup(e.to_string()));
                false
            }
        }
    }

    /// The step message of node `id` with everything it is owed, kept to send again.
    fn step_message(&mut self, coord: &mut Coordinator, id: NodeId, k: u8, t: SimTime) -> msgs::Downlink {
        let p = &mut self.peers[id as usize];
        if k != kind::START {
            p.seq += 1;
        }
        let first = coord.swap_deliveries(id, &mut self.deliveries);
        let mut m = wire::step_message(&self.run_id, id, p.seq, k, t, first, &self.deliveries);
        self.key.seal(&mut m, &self.ends.down_pubs[id as usize].gid());
        p.last_downlink = Some(m.clone());
        m
    }

    /// End of run: every node still up runs its passive timers before the end and
    /// answers; then the node processes are told the run is over.
    async fn end_nodes(
        &mut self,
        sim: &mut Sim,
        up_stream: &mut UplinkStream<'_>,
        live: &Liveness,
        stats: &mut TransportStats,
        out: &mut Outcome,
        final_t: SimTime,
    ) {
        let round = sim.coord.end_round(final_t);
        let up = round.nodes();
        let can_end = !out.tainted_stop
            && !matches!(out.result, Err(Ros2Error::NodeTimeout { .. } | Ros2Error::NodesLost { .. }));
        for &id in &up {
            let msg = self.step_message(&mut sim.coord, id, kind::END, final_t);
            let _ = self.ends.down_pubs[id as usize].async_publish(msg).await;
        }
        if !can_end {
            return;
        }
        let until = Instant::now() + self.opts.node_timeout;
        if let Some(gone) = self.collect(&mut sim.coord, up_stream, &up, until, live, stats).await {
            if out.result.is_ok() {
                out.fail(self.lost_error(&gone, final_t));
            }
        } else if let Some(&id) = up.iter().find(|&&i| !sim.coord.has_answered(i)) {
            if out.result.is_ok() {
                let p = &self.peers[id as usize];
                out.fail(Ros2Error::NodeTimeout {
                    node: p.name.clone(),
                    seq: p.seq,
                    t: final_t,
                    timeout_s: self.opts.node_timeout.as_secs_f64(),
                });
            }
        }
        let reached = out.reached;
        self.apply(sim, round, stats, out);
        out.reached = reached;
    }

    /// Close the run: the engine's metrics, the sinks, the counters, the last `/clock`
    /// and heartbeats, and the result.
    async fn finish(
        self,
        mut sim: Sim,
        live: Liveness,
        mut stats: TransportStats,
        out: Outcome,
        final_t: SimTime,
        started: Instant,
    ) -> Result<(RunResult, TransportStats), Failure> {
        sim.engine.finish(final_t);
        let (sink_reports, sink_error) = if sim.sinks.is_empty() {
            (Vec::new(), None)
        } else {
            let ev = sim.engine.take_stream();
            sim.sinks.events(final_t, &ev);
            match sim.sinks.finish(final_t) {
                Ok(r) => (r, None),
                Err(e) => (Vec::new(), Some(e.to_string())),
            }
        };
        let st = sim.coord.stats();
        stats.steps_sent = st.steps;
        stats.round_trips = st.round_trips;
        stats.steps_timer = st.steps_timer;
        stats.steps_tx_end = st.steps_tx_end;
        stats.steps_rx = st.steps_rx;
        stats.steps_ahead = st.steps_ahead;
        stats.held_instants = st.held_instants;
        stats.answers = st.answers;
        stats.forged_downlinks = self.peers.iter().map(|p| u64::from(p.forged_reported)).sum();
        stats.node_anomalies = self.peers.iter().map(|p| u64::from(p.anomalies_reported)).sum();
        stats.unauthenticated += live.unauthenticated();
        stats.tainted = stats.node_anomalies > 0 || stats.answers_to_unsent_steps > 0 || stats.membership_conflicts > 0;
        // With a DDS thread held, nothing more goes through DDS (it could wait for good).
        if v2x_core::budget::refused().is_none() {
            let _ = self.ends.clock_pub.async_publish(msgs::Clock { clock: final_t.into() }).await;
            // The final statistics, live as in the recording.
            let _ = self.ends.stats_pub.async_publish(pacing::stats_msg(final_t, &sim.engine, out.lag_s)).await;
            live.finish().await;
        } else {
            // Endpoints dropped now would each wait for the held thread, and log it.
            std::mem::forget(live);
        }
        for &(id, at) in &out.lost {
            tracing::warn!(run = %self.run_id, node = %self.peers[id as usize].name, "node lost at t = {at}");
        }
        let run = RunResult {
            scenario: self.sc.clone(),
            stats: sim.engine.stats.clone(),
            inputs: std::mem::take(&mut sim.engine.inputs),
            metrics: sim.engine.metrics,
            transport: Transport::Ros2,
            wall_time_s: started.elapsed().as_secs_f64(),
            simulated_s: final_t.as_secs_f64(),
            partial: out.partial,
            lost_nodes: out.lost,
            tainted: stats.tainted,
            sink_reports,
            sink_error,
        };
        if v2x_core::budget::refused().is_some() {
            std::mem::forget(self);
        }
        match out.result {
            Ok(()) => Ok((run, stats)),
            Err(e) => {
                tracing::error!("{e}");
                Err(Failure { error: e, partial: Some(Box::new((run, stats))) })
            }
        }
    }

    /// Read uplinks until every node in `wanted` has answered its current step or
    /// `until`. Returns the lost nodes if a node awaited is found lost.
    async fn collect(
        &mut self,
        coord: &mut Coordinator,
        stream: &mut UplinkStream<'_>,
        wanted: &[NodeId],
        until: Instant,
        live: &Liveness,
        stats: &mut TransportStats,
    ) -> Option<Vec<NodeId>> {
        let mut missing = wanted.iter().filter(|&&id| !coord.has_answered(id)).count();
        let mut resend_at = Instant::now() + RESEND_AFTER;
        while missing > 0 {
            let now = Instant::now();
            let left = until.saturating_duration_since(now);
            // A held DDS thread answers nothing: the caller ends the run.
            if left.is_zero() || v2x_core::budget::refused().is_some() {
                return None;
            }
            if now >= resend_at {
                if let Some(gone) = self.lost_now(coord, live, Some(wanted)) {
                    return Some(gone);
                }
                // Best-effort transport: a step or its answer may be lost; steps are idempotent.
                for &id in wanted {
                    if let (false, Some(m)) = (coord.has_answered(id), &self.peers[id as usize].last_downlink) {
                        let _ = self.ends.down_pubs[id as usize].publish(m.clone());
                        stats.resent_steps += 1;
                    }
                }
                resend_at = now + RESEND_AFTER;
            }
            let wait = left.min(resend_at.saturating_duration_since(now)).min(RESEND_AFTER);
            let item = match tokio::time::timeout(wait, stream.next()).await {
                Ok(Some(item)) => item,
                Ok(None) => return None,
                Err(_) => continue,
            };
            let (mut m, info) = match item {
                Ok(x) => x,
                Err(e) => {
                    stats.malformed += 1;
                    if wire::noisy(stats.malformed) {
                        tracing::warn!("undecodable uplink dropped ({} so far): {e:?}", stats.malformed);
                    }
                    continue;
                }
            };
            if m.kind == 0 {
                // A hello: a late one from a node of ours, or a process trying to join.
                self.hello(&mut m, info.publisher_gid(), true, stats).await;
                continue;
            }
            let Some(id) = self.accept_writer(&mut m, info.publisher_gid(), stats) else { continue };
            if self.take_answer(coord, id, &m, wanted, stats) {
                missing -= 1;
            }
        }
        None
    }

    /// An answer from node `id`'s own writer: hand it to the coordinator if it answers
    /// the step awaited. Whether it did.
    fn take_answer(
        &mut self,
        coord: &mut Coordinator,
        id: NodeId,
        m: &msgs::Uplink,
        wanted: &[NodeId],
        stats: &mut TransportStats,
    ) -> bool {
        let p = &mut self.peers[id as usize];
        if m.seq > p.seq {
            // The node answered a step this channel never sent: it acted on a forged
            // one. The results may have changed: the run is tainted.
            stats.answers_to_unsent_steps += 1;
            if wire::noisy(stats.answers_to_unsent_steps) {
                tracing::error!(node = %p.name, "answer to step {} that the channel never sent (it sent up to {}): the node acted on a forged step; the run is tainted", m.seq, p.seq);
            }
            return false;
        }
        if m.seq != p.seq || coord.has_answered(id) || !wanted.contains(&id) {
            // A resent answer to a step already answered: harmless.
            stats.unexpected_seq += 1;
            return false;
        }
        if m.anomalies > p.anomalies_reported {
            tracing::error!(node = %p.name, "reports {} anomalies (two different steps with one seq: a forgery); the run is tainted", m.anomalies);
        }
        p.forged_reported = p.forged_reported.max(m.forged_downlinks);
        p.anomalies_reported = p.anomalies_reported.max(m.anomalies);
        let (answer, bad) = wire::answer_of(m);
        for e in bad {
            stats.malformed += 1;
            tracing::warn!(node = %p.name, "uplink item dropped: {e}");
        }
        coord.answer(id, answer);
        true
    }
}

/// Whether the allocation guard holds a DDS thread of this process: then the run ends at
/// `t` (not processed), its outputs so far marked partial, the cause in `out`.
fn memory_stop(t: SimTime, out: &mut Outcome) -> bool {
    let Some(bytes) = v2x_core::budget::refused() else { return false };
    out.fail(Ros2Error::MemoryRefused { bytes, t: Some(t) });
    out.partial = true;
    out.reached = t;
    true
}
