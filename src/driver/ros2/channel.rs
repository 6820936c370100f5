//! The channel side of the ROS 2 transport: the channel node, the scenario and run id
//! it publishes, membership, liveness, and the conservative time protocol around the
//! sans-IO [`ChannelEngine`].

use super::wire::{self, kind, role};
use super::{setup, Failure, OnNodeLoss, Pace, Ros2Error, Ros2Options, TransportStats};
use crate::channel::ChannelEngine;
use crate::driver::{RunResult, Transport};
use crate::protocol::{Downlink, FrameKind, NodeId, Reactivity, TxEndReaction, Uplink};
use crate::ros2::msgs;
use crate::ros2::{self as surface};
use crate::scenario::Scenario;
use crate::surface::Sinks;
use crate::time::{SimDuration, SimTime};
use futures::StreamExt;
use ros2_client::{Context, Gid, Publisher, Subscription};
use std::cmp::Reverse;
use std::collections::{BTreeMap, BinaryHeap};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// An unanswered step is sent again after this long.
const RESEND_AFTER: Duration = Duration::from_millis(100);

/// What the channel knows of one node.
struct Slot {
    name: String,
    /// The node's uplink writer, bound at its hello (or known in advance in one process).
    gid: Option<Gid>,
    /// In one process: the only writer that may bind this node.
    expected: Option<Gid>,
    /// Marked down after its process was lost (paced runs, `OnNodeLoss::Continue`).
    down: bool,
    next_event: Option<SimTime>,
    reactive: Reactivity,
    on_tx_end: TxEndReaction,
    reactive_after_tx_end: Reactivity,
    /// A wake the node will need after a transmission ended (its implicit-ACK timer),
    /// void if the relay of that message id reaches it first.
    ack_wake: Option<(SimTime, Option<u32>)>,
    seq: u64,
    next_index: u64,
    tx_events: Vec<msgs::TxEvent>,
    rx: Vec<msgs::RxFrame>,
    cbr: Vec<msgs::CbrSample>,
    sensed: Vec<msgs::SensedTx>,
    answer: Option<msgs::Uplink>,
    /// Delivery index from which frames have not been shown on `/v2x/<node>/rx`.
    shown_from: u64,
    /// The last step sent, kept to send again if it goes unanswered.
    last_downlink: Option<msgs::Downlink>,
    /// What the node reported in its latest answer: downlinks it dropped, anomalies.
    forged_reported: u32,
    anomalies_reported: u32,
}

/// Heartbeats seen, by participant (GUID prefix): when, and which nodes it hosts.
type Beats = Arc<Mutex<BTreeMap<[u8; 12], Instant>>>;

/// The channel node and its endpoints.
pub(super) struct ChannelSide {
    /// Consumers of the user-facing stream.
    sinks: Sinks,
    sc: Arc<Scenario>,
    run_id: String,
    opts: Ros2Options,
    slots: Vec<Slot>,
    up_sub: Option<Subscription<msgs::Uplink>>,
    clock_pub: Publisher<msgs::Clock>,
    stats_pub: Publisher<msgs::ChannelStats>,
    markers_pub: Option<Publisher<msgs::MarkerArray>>,
    down_pubs: Vec<Publisher<msgs::Downlink>>,
    rx_pubs: Vec<Publisher<msgs::RxFrames>>,
    scenario_pub: Publisher<msgs::Scenario>,
    membership_pub: Publisher<msgs::Membership>,
    heartbeat_pub: Option<Publisher<msgs::Heartbeat>>,
    heartbeat_sub: Option<Subscription<msgs::Heartbeat>>,
    // Declared last: dropped after its endpoints.
    _node: ros2_client::Node,
}

impl ChannelSide {
    /// The channel node `/v2x/channel` and every endpoint it uses.
    pub(super) fn new(
        ctx: &Context,
        sc: Arc<Scenario>,
        run_id: String,
        opts: &Ros2Options,
    ) -> Result<ChannelSide, Ros2Error> {
        let mut node = surface::lean_node(ctx, "channel").map_err(setup("node /v2x/channel"))?;
        let t = |node: &ros2_client::Node, name: &str, ty: &str, qos: &ros2_client::QosProfile| {
            surface::topic(node, name, ty, qos).map_err(|e| Ros2Error::Setup(format!("topic {name}: {e}")))
        };
        let up_topic = t(&node, wire::UPLINK, msgs::Uplink::NAME, &surface::qos_protocol(wire::UPLINK_DEPTH))?;
        let up_sub =
            node.create_subscription::<msgs::Uplink>(&up_topic, None).map_err(setup("subscription /v2x/uplink"))?;
        let clock_topic = surface::clock_topic(&node).map_err(setup("topic /clock"))?;
        let clock_pub = node.create_publisher::<msgs::Clock>(&clock_topic, None).map_err(setup("publisher /clock"))?;
        let stats_topic = t(&node, "/v2x/channel/stats", msgs::ChannelStats::NAME, &surface::qos_user(10))?;
        let stats_pub = node.create_publisher(&stats_topic, None).map_err(setup("publisher stats"))?;
        // The RViz scene, in paced runs only (at --pace max nobody could watch it).
        let markers_pub = if opts.pace == Pace::Max {
            None
        } else {
            let mt = surface::markers_topic(&node).map_err(setup("topic /v2x/markers"))?;
            Some(node.create_publisher::<msgs::MarkerArray>(&mt, None).map_err(setup("publisher /v2x/markers"))?)
        };
        let sc_topic = t(&node, wire::SCENARIO, msgs::Scenario::NAME, &surface::qos_latched(1))?;
        let scenario_pub = node.create_publisher(&sc_topic, None).map_err(setup("publisher /v2x/scenario"))?;
        let mb_topic = t(&node, wire::MEMBERSHIP, msgs::Membership::NAME, &surface::qos_latched(64))?;
        let membership_pub = node.create_publisher(&mb_topic, None).map_err(setup("publisher /v2x/membership"))?;
        let hb_topic = t(&node, wire::HEARTBEAT, msgs::Heartbeat::NAME, &surface::qos_protocol(256))?;
        let heartbeat_pub = node.create_publisher(&hb_topic, None).map_err(setup("publisher /v2x/heartbeat"))?;
        let heartbeat_sub = node.create_subscription(&hb_topic, None).map_err(setup("subscription /v2x/heartbeat"))?;
        let mut down_pubs = Vec::new();
        let mut rx_pubs = Vec::new();
        let mut slots = Vec::new();
        for id in 0..sc.nodes() {
            let name = sc.node_name(id);
            let d = t(
                &node,
                &wire::downlink_topic(&name),
                msgs::Downlink::NAME,
                &surface::qos_protocol(wire::DOWNLINK_DEPTH),
            )?;
            down_pubs.push(node.create_publisher(&d, None).map_err(setup("downlink publisher"))?);
            let r = t(&node, &format!("/v2x/{name}/rx"), msgs::RxFrames::NAME, &surface::qos_user(100))?;
            rx_pubs.push(node.create_publisher(&r, None).map_err(setup("rx publisher"))?);
            slots.push(Slot {
                name,
                gid: None,
                expected: None,
                down: false,
                next_event: None,
                reactive: Reactivity::None,
                on_tx_end: TxEndReaction::Step,
                reactive_after_tx_end: Reactivity::None,
                ack_wake: None,
                seq: 0,
                next_index: 0,
                tx_events: Vec::new(),
                cbr: Vec::new(),
                sensed: Vec::new(),
                rx: Vec::new(),
                answer: None,
                shown_from: 0,
                last_downlink: None,
                forged_reported: 0,
                anomalies_reported: 0,
            });
        }
        Ok(ChannelSide {
            sc,
            run_id,
            opts: opts.clone(),
            slots,
            up_sub: Some(up_sub),
            clock_pub,
            stats_pub,
            markers_pub,
            down_pubs,
            rx_pubs,
            scenario_pub,
            membership_pub,
            heartbeat_pub: Some(heartbeat_pub),
            heartbeat_sub: Some(heartbeat_sub),
            _node: node,
            sinks: Sinks::default(),
        })
    }

    /// Feed the run's user-facing stream to `sinks` (a recording, a live view).
    pub(super) fn set_sinks(&mut self, sinks: Sinks) {
        self.sinks = sinks;
    }

    /// The writers of each node's steps: node processes accept steps only from them.
    pub(super) fn downlink_gids(&self) -> Vec<Gid> {
        self.down_pubs.iter().map(|p| p.gid()).collect()
    }

    /// In one process: each node may only be bound to its own, known writer.
    pub(super) fn expect_writers(&mut self, gids: Vec<Gid>) {
        for (s, g) in self.slots.iter_mut().zip(gids) {
            s.expected = Some(g);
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
        let sc = self.sc.clone();
        let opts = self.opts.clone();
        let n = sc.nodes();
        let mut stats = TransportStats { run_id: self.run_id.clone(), ..Default::default() };

        let (Some(up_sub), Some(hb_pub), Some(hb_sub)) =
            (self.up_sub.take(), self.heartbeat_pub.take(), self.heartbeat_sub.take())
        else {
            return Err(Ros2Error::Setup("the channel side runs once".into()).into());
        };
        // Liveness: our heartbeat, and every node process's.
        let (finished_tx, finished_rx) = tokio::sync::watch::channel(false);
        let beat_task = tokio::spawn(beat(hb_pub, self.run_id.clone(), finished_rx));
        let beats: Beats = Arc::default();
        let watch_task = tokio::spawn(watch_beats(hb_sub, self.run_id.clone(), beats.clone()));

        let config_json = serde_json::to_string(&sc.config).map_err(|e| Ros2Error::Setup(format!("scenario: {e}")))?;
        let announce = msgs::Scenario {
            run_id: self.run_id.clone(),
            version: env!("CARGO_PKG_VERSION").to_string(),
            config_json,
            vehicles: sc.vehicles,
            rsus: sc.rsus,
        };
        let _ = self.scenario_pub.async_publish(announce).await;
        tracing::info!(run = %self.run_id, nodes = n, "scenario published; waiting for the nodes");

        let up_stream = up_sub.async_stream();
        futures::pin_mut!(up_stream);

        // Membership: every node announces itself from its own writer, for this run. An
        // external vehicle announces itself once its first pose is there: it may take
        // up to external.first_pose_timeout_s.
        let externals = sc.vehicles > sc.emulated;
        let first_pose = Duration::from_secs_f64(sc.external.first_pose_timeout_s);
        let wait = if externals { opts.start_timeout.max(first_pose) } else { opts.start_timeout };
        let deadline = Instant::now() + wait;
        loop {
            let bound = self.slots.iter().all(|s| s.gid.is_some());
            let beating = bound && self.slots.iter().all(|s| alive(&beats, s, opts.loss_timeout));
            if beating {
                break;
            }
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() || stop.load(Ordering::Relaxed) {
                let missing: Vec<NodeId> = (0..n)
                    .filter(|&i| {
                        let s = &self.slots[i as usize];
                        s.gid.is_none() || !alive(&beats, s, opts.loss_timeout)
                    })
                    .collect();
                finish_beats(finished_tx, beat_task, watch_task).await;
                if !missing.is_empty() && missing.iter().all(|&i| sc.is_external(i)) && !stop.load(Ordering::Relaxed) {
                    let vehicles: Vec<String> = missing
                        .iter()
                        .map(|&i| {
                            let e = &sc.external.vehicles[(i - sc.emulated) as usize];
                            let ty = match e.pose_type {
                                crate::config::PoseType::Odometry => "nav_msgs/msg/Odometry",
                                crate::config::PoseType::PoseStamped => "geometry_msgs/msg/PoseStamped",
                            };
                            format!("{} (on {}, {ty})", e.id, e.pose_topic())
                        })
                        .collect();
                    return Err(Ros2Error::NoFirstPose {
                        run_id: self.run_id.clone(),
                        vehicles: vehicles.join(", "),
                        timeout_s: sc.external.first_pose_timeout_s,
                    }
                    .into());
                }
                return Err(Ros2Error::Startup {
                    run_id: self.run_id.clone(),
                    missing: wire::name_list(&sc, missing),
                    timeout_s: wait.as_secs_f64(),
                }
                .into());
            }
            match tokio::time::timeout(left.min(Duration::from_millis(100)), up_stream.next()).await {
                Ok(Some(Ok((m, info)))) => self.hello(&m, info.publisher_gid(), false, &mut stats).await,
                Ok(Some(Err(_))) => stats.malformed += 1,
                Ok(None) => break,
                Err(_) => {}
            }
        }
        let processes: std::collections::BTreeSet<[u8; 12]> =
            self.slots.iter().filter_map(|s| s.gid.map(wire::participant)).collect();
        stats.node_processes = processes.len() as u64;
        tracing::info!(run = %self.run_id, processes = processes.len(), "every node is here; starting");
        crate::ros2::mark_started();

        let mut engine = ChannelEngine::new(sc.clone());
        let mut sinks = std::mem::take(&mut self.sinks);
        let mut scene = self.markers_pub.as_ref().map(|_| crate::live::SceneState::new(&sc));
        let mut next_area = SimTime::ZERO;
        if !sinks.is_empty() || scene.is_some() {
            engine.enable_surface();
        }
        let mut heap: BinaryHeap<Reverse<(SimTime, NodeId)>> = BinaryHeap::new();
        let mut lost: Vec<(NodeId, SimTime)> = Vec::new();
        let mut result: Result<(), Ros2Error> = Ok(());
        let mut partial = false;
        let mut tainted_stop = false;
        let mut reached = SimTime::ZERO;

        // Start: step 1 at t = 0 for everyone, resent until answered (early samples
        // after a match can be lost).
        let all: Vec<NodeId> = (0..n).collect();
        for s in self.slots.iter_mut() {
            s.seq = 1;
        }
        let start_deadline = Instant::now() + opts.start_timeout;
        loop {
            let waiting: Vec<NodeId> =
                all.iter().copied().filter(|&i| self.slots[i as usize].answer.is_none()).collect();
            for id in waiting {
                let msg = self.downlink(id, kind::START, SimTime::ZERO);
                let _ = self.down_pubs[id as usize].async_publish(msg).await;
            }
            let until = (Instant::now() + Duration::from_millis(300)).min(start_deadline);
            if let Some(gone) = self.collect(&mut up_stream, &all, until, &beats, &mut stats).await {
                result = Err(self.lost_error(&gone, SimTime::ZERO));
                partial = true;
                break;
            }
            if self.slots.iter().all(|s| s.answer.is_some()) {
                break;
            }
            if Instant::now() >= start_deadline {
                let missing = all.iter().copied().filter(|&i| self.slots[i as usize].answer.is_none());
                result = Err(Ros2Error::Startup {
                    run_id: self.run_id.clone(),
                    missing: wire::name_list(&sc, missing),
                    timeout_s: opts.start_timeout.as_secs_f64(),
                });
                partial = true;
                break;
            }
        }
        if result.is_ok() {
            stats.steps_sent += n as u64;
            self.apply_answers(&mut engine, &all, &mut heap, &mut stats);
        }

        // The run.
        let end = sc.end;
        let wall0 = Instant::now();
        let clock_period = SimDuration::from_millis(10);
        let stats_period = SimDuration::from_millis(100);
        let mut next_clock = SimTime::ZERO;
        let mut next_stats = SimTime::ZERO + stats_period;
        let mut next_progress = SimTime::ZERO;
        let mut last_lag_warn: Option<Instant> = None;
        let mut lag_s = 0.0;
        let mut rx_listeners = RxListeners::new(&self.slots);
        let mut forge = opts.forge;
        let mut stepped: Vec<NodeId> = Vec::new();
        let mut is_stepped = vec![false; n as usize];
        // Lookahead (pace max, no external vehicles): instants stepped ahead in an earlier
        // round trip whose answers still wait to be applied, in time order.
        let lookahead = opts.pace == Pace::Max && sc.vehicles == sc.emulated;
        let mut held: std::collections::VecDeque<(SimTime, Vec<NodeId>)> = Default::default();
        while result.is_ok() {
            let tn = loop {
                match heap.peek() {
                    Some(&Reverse((t, id)))
                        if self.slots[id as usize].down
                            || (self.slots[id as usize].next_event != Some(t)
                                && self.slots[id as usize].ack_wake.is_none_or(|(w, _)| w != t)) =>
                    {
                        heap.pop();
                    }
                    Some(&Reverse((t, _))) => break Some(t),
                    None => break None,
                }
            };
            let th = held.front().map(|h| h.0);
            let t = match [engine.next_event_time(), tn, th].into_iter().flatten().min() {
                Some(t) => t,
                None => break,
            };
            if t >= end {
                break;
            }
            if stop.load(Ordering::Relaxed) {
                // Interrupted: the run ends at the first instant not processed, exactly as
                // a run of that duration would (so a replay can end there too).
                partial = true;
                reached = t;
                break;
            }
            // Pacing and the clock.
            if let Pace::Factor(f) = opts.pace {
                loop {
                    let target = wall0 + Duration::from_secs_f64(t.as_secs_f64() / f);
                    let now = Instant::now();
                    if now >= target {
                        let lag = (now - target).as_secs_f64();
                        lag_s = lag;
                        if lag > 0.010 {
                            stats.late_steps += 1;
                            stats.max_lag_s = stats.max_lag_s.max(lag);
                            if last_lag_warn.is_none_or(|w| w.elapsed() > Duration::from_secs(1)) {
                                tracing::warn!(sim_t = %t, lag_s = lag, "falling behind the requested pace");
                                last_lag_warn = Some(Instant::now());
                            }
                        }
                        break;
                    }
                    let sim_now = SimTime::from_secs_f64((now - wall0).as_secs_f64() * f).min(t);
                    let _ = self.clock_pub.async_publish(msgs::Clock { clock: sim_now.into() }).await;
                    tokio::time::sleep((target - now).min(Duration::from_millis(10))).await;
                    // A node lost while the run waits for its pace is noticed here too.
                    if let Some(gone) = self.lost_now(&beats, None) {
                        if let Err(e) = self.on_loss(&mut engine, &gone, t, &mut lost) {
                            result = Err(e);
                            partial = true;
                            break;
                        }
                    }
                }
                if result.is_err() {
                    break;
                }
            }
            if t >= next_clock {
                let _ = self.clock_pub.async_publish(msgs::Clock { clock: t.into() }).await;
                next_clock = SimTime(t.0 - t.0 % clock_period.0) + clock_period;
            }
            if t >= next_stats {
                let m = &engine.metrics;
                let st = msgs::ChannelStats {
                    stamp: t.into(),
                    frames_transmitted: m.frames.transmitted,
                    frames_decoded: m.frames.decoded,
                    collisions: m.frames.collisions,
                    cbr: m.cbr_mean(),
                    // NaN until a pair has been evaluated.
                    blr: m.blr().unwrap_or(f64::NAN),
                    lag_s,
                };
                let _ = self.stats_pub.async_publish(st).await;
                if let (Some(p), Some(s)) = (&self.markers_pub, &mut scene) {
                    let with_area = t >= next_area;
                    if with_area {
                        next_area = t + SimDuration::from_millis(1000);
                    }
                    let _ = p.async_publish(crate::live::marker_array(&sc, s, t, with_area)).await;
                }
                next_stats = SimTime(t.0 - t.0 % stats_period.0) + stats_period;
            }
            if t >= next_progress {
                progress(t);
                next_progress = t + SimDuration::from_millis(1000);
            }

            // Channel events at t, and who must answer.
            let downs = engine.advance(t);
            for (id, d) in &downs {
                let s = &mut self.slots[*id as usize];
                if s.down {
                    continue;
                }
                let index = s.next_index;
                s.next_index += 1;
                let must = match d {
                    Downlink::TxStarted { req_id, t } => {
                        s.tx_events.push(msgs::TxEvent { index, stamp: (*t).into(), req_id: *req_id, event: 0 });
                        false
                    }
                    Downlink::TxEnded { req_id, t } => {
                        s.tx_events.push(msgs::TxEvent { index, stamp: (*t).into(), req_id: *req_id, event: 1 });
                        let step = match s.on_tx_end {
                            TxEndReaction::Step => true,
                            TxEndReaction::StepIfDeliveries => !s.rx.is_empty(),
                            TxEndReaction::Timer { after, unless_relay_of } => {
                                // The node will start this timer when it learns of the end,
                                // unless the implicit ACK is already among its deliveries.
                                let acked = unless_relay_of.is_some_and(|m| {
                                    s.rx.iter()
                                        .any(|r| r.frame.kind == 1 && r.frame.origin == *id && r.frame.msg_id == m)
                                });
                                if !acked {
                                    let w = *t + after;
                                    s.ack_wake = Some((w, unless_relay_of));
                                    heap.push(Reverse((w, *id)));
                                }
                                false
                            }
                            TxEndReaction::Nothing => false,
                        };
                        if step {
                            stats.steps_tx_end += !is_stepped[*id as usize] as u64;
                        } else {
                            s.reactive = s.reactive_after_tx_end;
                            s.on_tx_end = TxEndReaction::Nothing;
                        }
                        step
                    }
                    // A DCC vehicle acts on its CBR at its own (active) update timer.
                    Downlink::Cbr { t, cbr } => {
                        s.cbr.push(msgs::CbrSample { index, stamp: (*t).into(), cbr: *cbr });
                        false
                    }
                    // An SPS vehicle uses what it sensed when it next selects a resource.
                    Downlink::Sensed(x) => {
                        s.sensed.push(msgs::SensedTx {
                            index,
                            stamp: x.t.into(),
                            sender: x.sender,
                            grant: (&x.grant).into(),
                            rx_power_dbm: x.rx_power_dbm,
                            sci_decoded: x.sci_decoded,
                        });
                        false
                    }
                    Downlink::Rx(r) => {
                        let f = &r.frame;
                        if f.kind == FrameKind::Relay && f.origin == *id {
                            if let Some((_, Some(m))) = s.ack_wake {
                                if m == f.msg_id {
                                    s.ack_wake = None; // the implicit ACK voids the wake
                                }
                            }
                        }
                        s.rx.push(msgs::RxFrame::from_proto(index, *id, r));
                        let react = s.reactive.reacts_to(r.frame.kind);
                        stats.steps_rx += (react && !is_stepped[*id as usize]) as u64;
                        react
                    }
                };
                if must && !is_stepped[*id as usize] {
                    is_stepped[*id as usize] = true;
                    stepped.push(*id);
                }
            }
            while let Some(&Reverse((nt, id))) = heap.peek() {
                if nt > t {
                    break;
                }
                heap.pop();
                let s = &self.slots[id as usize];
                let due = s.next_event == Some(nt) || s.ack_wake.is_some_and(|(w, _)| w == nt);
                if due && !s.down && !is_stepped[id as usize] {
                    is_stepped[id as usize] = true;
                    stepped.push(id);
                    stats.steps_timer += 1;
                }
            }
            stepped.sort_unstable();
            // Answers held for this instant: applied now with the new steps' answers.
            let held_now: Vec<NodeId> =
                if th == Some(t) { held.pop_front().map(|h| h.1).unwrap_or_default() } else { vec![] };
            // Lookahead: step later instants in this round trip while no channel event
            // can fall between them. A node whose medium is busy cannot go on air before
            // the next channel event (its countdown is frozen until then), so while every
            // node stepped so far is busy, the timers due before that event are stepped
            // too; the first instant with an idle node is the last (it may go on air from
            // the next slot boundary on). A node already in the round ends it.
            let mut ahead: Vec<(SimTime, Vec<NodeId>)> = Vec::new();
            if lookahead && held.is_empty() && held_now.is_empty() && !stepped.is_empty() {
                let horizon = engine.next_event_time().unwrap_or(SimTime::MAX).min(end);
                let mut open = stepped.iter().all(|&id| engine.is_busy(id));
                while open {
                    let Some(&Reverse((t2, _))) = heap.peek() else { break };
                    if t2 >= horizon {
                        break;
                    }
                    let mut due: Vec<NodeId> = Vec::new();
                    let mut popped: Vec<NodeId> = Vec::new();
                    while let Some(&Reverse((nt, id))) = heap.peek() {
                        if nt != t2 {
                            break;
                        }
                        heap.pop();
                        let s = &self.slots[id as usize];
                        if s.down || !(s.next_event == Some(nt) || s.ack_wake.is_some_and(|(w, _)| w == nt)) {
                            continue; // stale
                        }
                        popped.push(id);
                        if !due.contains(&id) {
                            due.push(id);
                        }
                    }
                    if due.is_empty() {
                        continue;
                    }
                    if due.iter().any(|&id| is_stepped[id as usize]) {
                        // A node of this round is due again: it must answer first.
                        for id in popped {
                            heap.push(Reverse((t2, id)));
                        }
                        break;
                    }
                    due.sort_unstable();
                    open = due.iter().all(|&id| engine.is_busy(id));
                    for &id in &due {
                        is_stepped[id as usize] = true;
                    }
                    stats.steps_timer += due.len() as u64;
                    stats.steps_ahead += due.len() as u64;
                    ahead.push((t2, due));
                }
            }
            rx_listeners.refresh(ctx);
            let round: Vec<(SimTime, NodeId)> = stepped
                .iter()
                .map(|&id| (t, id))
                .chain(ahead.iter().flat_map(|(t2, ids)| ids.iter().map(move |&id| (*t2, id))))
                .collect();
            for &(t, id) in &round {
                let msg = self.downlink(id, kind::STEP, t);
                rx_listeners.show(id as usize, &mut self.slots[id as usize], &msg.rx, &self.rx_pubs).await;
                let forged = match forge {
                    Some((n, at)) if n == id && t >= at => {
                        forge = None;
                        Some(msgs::Downlink {
                            seq: msg.seq + 1,
                            tx_events: vec![],
                            rx: vec![],
                            cbr: vec![],
                            sensed: vec![],
                            ..msg.clone()
                        })
                    }
                    _ => None,
                };
                let _ = self.down_pubs[id as usize].publish(msg);
                if let Some(f) = forged {
                    tracing::warn!(node = id, "fault injection: a forged step {} sent", f.seq);
                    let _ = self.down_pubs[id as usize].publish(f);
                }
            }
            stats.steps_sent += round.len() as u64;
            stats.round_trips += !round.is_empty() as u64;
            // Every node of the round trip, sorted (the instant's own first).
            let mut sent: Vec<NodeId> = round.iter().map(|&(_, id)| id).collect();
            sent.sort_unstable();
            let until = Instant::now() + opts.node_timeout;
            loop {
                let gone = self.collect(&mut up_stream, &sent, until, &beats, &mut stats).await;
                match gone {
                    Some(gone) => {
                        if let Err(e) = self.on_loss(&mut engine, &gone, t, &mut lost) {
                            result = Err(e);
                            partial = true;
                            break;
                        }
                        stepped.retain(|&id| !self.slots[id as usize].down);
                        sent.retain(|&id| !self.slots[id as usize].down);
                        for (_, ids) in ahead.iter_mut() {
                            ids.retain(|&id| !self.slots[id as usize].down);
                        }
                    }
                    None => break,
                }
            }
            if result.is_err() {
                reached = t;
                break;
            }
            if stats.answers_to_unsent_steps > 0 || self.slots.iter().any(|s| s.anomalies_reported > 0) {
                // A node acted on a forged step: nothing after this instant can be
                // trusted. End here, tainted (exit 4), with the outputs so far.
                tracing::error!(run = %self.run_id, "a node acted on a forged step: ending the run at t = {t}, tainted");
                tainted_stop = true;
                partial = true;
                reached = t;
                break;
            }
            if let Some(&id) = sent.iter().find(|&&id| self.slots[id as usize].answer.is_none()) {
                result = Err(Ros2Error::NodeTimeout {
                    node: self.slots[id as usize].name.clone(),
                    seq: self.slots[id as usize].seq,
                    t,
                    timeout_s: opts.node_timeout.as_secs_f64(),
                });
                partial = true;
                reached = t;
                break;
            }
            let mut now_ids = stepped.clone();
            now_ids.extend(&held_now);
            now_ids.sort_unstable();
            self.apply_answers(&mut engine, &now_ids, &mut heap, &mut stats);
            for &id in &now_ids {
                is_stepped[id as usize] = false;
            }
            stepped.clear();
            reached = t;
            // The instants stepped ahead, in time order. If a node answered with an event
            // before the next of them, that instant and the rest are held: the main loop
            // steps that node first, then applies them.
            // Only the nodes applied so far can have a new event before t2: every other
            // live timer before the window's end was taken into the round.
            let mut applied = now_ids;
            let mut rest = ahead.into_iter();
            for (t2, ids) in rest.by_ref() {
                let due_first = applied.iter().any(|&id| {
                    let s = &self.slots[id as usize];
                    !s.down && s.next_event.is_some_and(|nt| nt <= t2)
                });
                if due_first {
                    held.push_back((t2, ids));
                    stats.held_instants += 1;
                    break;
                }
                if engine.next_event_time().is_some_and(|e| e <= t2) || !engine.advance(t2).is_empty() {
                    result = Err(Ros2Error::Setup(format!(
                        "internal: a channel event fell inside the lookahead window at t = {t2}; please report this"
                    )));
                    partial = true;
                    break;
                }
                self.apply_answers(&mut engine, &ids, &mut heap, &mut stats);
                for &id in &ids {
                    is_stepped[id as usize] = false;
                }
                applied.extend(ids);
                reached = t2;
            }
            held.extend(rest);
            if result.is_err() {
                break;
            }
            if !sinks.is_empty() || scene.is_some() {
                engine.set_lag_s(lag_s);
                let ev = engine.take_surface();
                if let Some(s) = &mut scene {
                    for e in &ev {
                        s.observe(e);
                    }
                }
                sinks.events(reached, &ev);
            }
            // Frames decoded by nodes that were not stepped: shown to listeners promptly.
            for id in 0..self.slots.len() {
                if rx_listeners.listening[id] && !self.slots[id].rx.is_empty() {
                    let frames = std::mem::take(&mut self.slots[id].rx);
                    rx_listeners.show(id, &mut self.slots[id], &frames, &self.rx_pubs).await;
                    self.slots[id].rx = frames;
                }
            }
        }
        let final_t = if partial { reached } else { end };

        // End of run: every node still up runs its passive timers before the end and
        // answers; then the node processes are told the run is over.
        let up: Vec<NodeId> = (0..n).filter(|&i| !self.slots[i as usize].down).collect();
        let can_end =
            !tainted_stop && !matches!(result, Err(Ros2Error::NodeTimeout { .. } | Ros2Error::NodesLost { .. }));
        for &id in &up {
            let msg = self.downlink(id, kind::END, final_t);
            let _ = self.down_pubs[id as usize].async_publish(msg).await;
        }
        if can_end {
            let until = Instant::now() + opts.node_timeout;
            if let Some(gone) = self.collect(&mut up_stream, &up, until, &beats, &mut stats).await {
                if result.is_ok() {
                    result = Err(self.lost_error(&gone, final_t));
                    partial = true;
                }
            } else if let Some(s) = up.iter().map(|&i| &self.slots[i as usize]).find(|s| s.answer.is_none()) {
                if result.is_ok() {
                    result = Err(Ros2Error::NodeTimeout {
                        node: s.name.clone(),
                        seq: s.seq,
                        t: final_t,
                        timeout_s: opts.node_timeout.as_secs_f64(),
                    });
                    partial = true;
                }
            }
            self.apply_answers(&mut engine, &up, &mut heap, &mut stats);
        }
        engine.finish(final_t);
        let (sink_reports, sink_error) = if sinks.is_empty() {
            (Vec::new(), None)
        } else {
            let ev = engine.take_surface();
            sinks.events(final_t, &ev);
            match sinks.finish(final_t) {
                Ok(r) => (r, None),
                Err(e) => (Vec::new(), Some(format!("{e:#}"))),
            }
        };
        stats.forged_downlinks = self.slots.iter().map(|s| s.forged_reported as u64).sum();
        stats.node_anomalies = self.slots.iter().map(|s| s.anomalies_reported as u64).sum();
        stats.tainted = stats.node_anomalies > 0 || stats.answers_to_unsent_steps > 0;
        let _ = self.clock_pub.async_publish(msgs::Clock { clock: final_t.into() }).await;
        finish_beats(finished_tx, beat_task, watch_task).await;
        for &(id, at) in &lost {
            tracing::warn!(run = %self.run_id, node = %self.slots[id as usize].name, "node lost at t = {at}");
        }
        let run = RunResult {
            scenario: sc,
            stats: engine.stats.clone(),
            metrics: engine.metrics,
            transport: Transport::Ros2,
            wall_time_s: started.elapsed().as_secs_f64(),
            simulated_s: final_t.as_secs_f64(),
            partial,
            lost_nodes: lost,
            inputs: std::mem::take(&mut engine.inputs),
            tainted: stats.tainted,
            sink_reports,
            sink_error,
        };
        match result {
            Ok(()) => Ok((run, stats)),
            Err(e) => {
                tracing::error!("{e}");
                Err(Failure { error: e, partial: Some(Box::new((run, stats))) })
            }
        }
    }

    /// A hello (or a late one, once running): bind the node to the hello's writer, or
    /// refuse it on `/v2x/membership` saying why.
    async fn hello(&mut self, m: &msgs::Uplink, gid: Gid, running: bool, stats: &mut TransportStats) {
        if m.kind != 0 {
            return;
        }
        if m.run_id != self.run_id {
            stats.other_run += 1;
            if wire::noisy(stats.other_run) {
                tracing::info!(
                    "announcement of node {} for run {:?} ignored (this run is {})",
                    m.node,
                    m.run_id,
                    self.run_id
                );
            }
            return;
        }
        let n = self.sc.nodes();
        let reason = match self.slots.get(m.node as usize) {
            None => Some(format!(
                "node id {} is not in this scenario ({} vehicles, {} RSUs: ids 0..{})",
                m.node,
                self.sc.vehicles,
                self.sc.rsus,
                n.saturating_sub(1)
            )),
            Some(s) if s.expected.is_some_and(|e| e != gid) => {
                stats.foreign_writer += 1;
                None
            }
            Some(s) => match s.gid {
                Some(g) if g == gid => None,
                Some(_) => Some(format!("{} is already hosted by another process", s.name)),
                None if running => Some(format!("{} announced itself after the run started", s.name)),
                None => None,
            },
        };
        match reason {
            Some(reason) => {
                stats.refused += 1;
                tracing::warn!(run = %self.run_id, "announcement refused: {reason}");
                let msg = msgs::Membership {
                    run_id: self.run_id.clone(),
                    node: m.node,
                    writer: gid.as_bytes()[..16].to_vec(),
                    reason,
                };
                let _ = self.membership_pub.async_publish(msg).await;
            }
            None => {
                if let Some(s) = self.slots.get_mut(m.node as usize) {
                    if s.gid.is_none() && s.expected.is_none_or(|e| e == gid) {
                        s.gid = Some(gid);
                    }
                }
            }
        }
    }

    fn downlink(&mut self, id: NodeId, k: u8, t: SimTime) -> msgs::Downlink {
        let s = &mut self.slots[id as usize];
        if k != kind::START {
            s.seq += 1;
        }
        s.answer = None;
        let m = msgs::Downlink {
            run_id: self.run_id.clone(),
            node: id,
            seq: s.seq,
            kind: k,
            stamp: t.into(),
            tx_events: std::mem::take(&mut s.tx_events),
            rx: std::mem::take(&mut s.rx),
            cbr: std::mem::take(&mut s.cbr),
            sensed: std::mem::take(&mut s.sensed),
        };
        s.last_downlink = Some(m.clone());
        m
    }

    /// The node id of an uplink if it comes from that node's own writer, for this run.
    fn accept_writer(&self, m: &msgs::Uplink, gid: Gid, stats: &mut TransportStats) -> Option<NodeId> {
        let Some(s) = self.slots.get(m.node as usize) else {
            stats.unknown_node += 1;
            if wire::noisy(stats.unknown_node) {
                tracing::warn!("uplink from unknown node id {} dropped ({} so far)", m.node, stats.unknown_node);
            }
            return None;
        };
        if s.gid != Some(gid) {
            if m.run_id != self.run_id {
                stats.other_run += 1;
                return None;
            }
            stats.foreign_writer += 1;
            if wire::noisy(stats.foreign_writer) {
                tracing::warn!(
                    "uplink claiming to be {} from a foreign writer dropped ({} so far)",
                    s.name,
                    stats.foreign_writer
                );
            }
            return None;
        }
        if m.run_id != self.run_id {
            stats.other_run += 1;
            return None;
        }
        Some(m.node)
    }

    /// Nodes not down whose process has been silent for the loss timeout; `None` if
    /// every node is alive, or if `wanted` is given and all of those are.
    fn lost_now(&self, beats: &Beats, wanted: Option<&[NodeId]>) -> Option<Vec<NodeId>> {
        let lt = self.opts.loss_timeout;
        let trigger = match wanted {
            Some(w) => w.iter().any(|&id| {
                let s = &self.slots[id as usize];
                !s.down && s.answer.is_none() && !alive(beats, s, lt)
            }),
            None => self.slots.iter().any(|s| !s.down && !alive(beats, s, lt)),
        };
        trigger.then(|| {
            (0..self.slots.len() as NodeId)
                .filter(|&i| {
                    let s = &self.slots[i as usize];
                    !s.down && !alive(beats, s, lt)
                })
                .collect()
        })
    }

    fn lost_error(&self, gone: &[NodeId], t: SimTime) -> Ros2Error {
        Ros2Error::NodesLost {
            nodes: wire::name_list(&self.sc, gone.iter().copied()),
            t,
            after_s: self.opts.loss_timeout.as_secs_f64(),
        }
    }

    /// Nodes were lost at `t`: end the run naming them, or (paced runs, `Continue`)
    /// mark them down and go on.
    fn on_loss(
        &mut self,
        engine: &mut ChannelEngine,
        gone: &[NodeId],
        t: SimTime,
        lost: &mut Vec<(NodeId, SimTime)>,
    ) -> Result<(), Ros2Error> {
        if self.opts.on_node_loss == OnNodeLoss::Fail || self.opts.pace == Pace::Max {
            lost.extend(gone.iter().map(|&id| (id, t)));
            return Err(self.lost_error(gone, t));
        }
        tracing::warn!(
            run = %self.run_id,
            "nodes lost at t = {t}: {}; marked down, the run goes on",
            wire::name_list(&self.sc, gone.iter().copied())
        );
        for &id in gone {
            let s = &mut self.slots[id as usize];
            s.down = true;
            s.answer = None;
            s.rx.clear();
            s.tx_events.clear();
            engine.mark_down(id);
            lost.push((id, t));
        }
        Ok(())
    }

    /// Read uplinks until every node in `wanted` has answered its current step or
    /// `until`. Returns the lost nodes if a node awaited is found lost.
    async fn collect<S>(
        &mut self,
        stream: &mut std::pin::Pin<&mut S>,
        wanted: &[NodeId],
        until: Instant,
        beats: &Beats,
        stats: &mut TransportStats,
    ) -> Option<Vec<NodeId>>
    where
        S: futures::Stream<Item = ros2_client::ReadResult<(msgs::Uplink, ros2_client::MessageInfo)>>,
    {
        let mut missing = wanted.iter().filter(|&&id| self.slots[id as usize].answer.is_none()).count();
        let mut resend_at = Instant::now() + RESEND_AFTER;
        while missing > 0 {
            let now = Instant::now();
            let left = until.saturating_duration_since(now);
            if left.is_zero() {
                return None;
            }
            if now >= resend_at {
                if let Some(gone) = self.lost_now(beats, Some(wanted)) {
                    return Some(gone);
                }
                // Best-effort transport: a step or its answer may be lost; steps are idempotent.
                for &id in wanted {
                    let s = &self.slots[id as usize];
                    if let (None, Some(m)) = (&s.answer, &s.last_downlink) {
                        let _ = self.down_pubs[id as usize].publish(m.clone());
                        stats.resent_steps += 1;
                    }
                }
                resend_at = now + RESEND_AFTER;
            }
            let wait = left.min(resend_at.saturating_duration_since(now));
            let item = match tokio::time::timeout(wait, stream.next()).await {
                Ok(Some(item)) => item,
                Ok(None) => return None,
                Err(_) => continue,
            };
            let (m, info) = match item {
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
                self.hello(&m, info.publisher_gid(), true, stats).await;
                continue;
            }
            let Some(id) = self.accept_writer(&m, info.publisher_gid(), stats) else { continue };
            let s = &mut self.slots[id as usize];
            if m.seq > s.seq {
                // The node answered a step this channel never sent: it acted on a
                // forged one. The results may have changed: the run is tainted.
                stats.answers_to_unsent_steps += 1;
                if wire::noisy(stats.answers_to_unsent_steps) {
                    tracing::error!(node = %s.name, "answer to step {} that the channel never sent (it sent up to {}): the node acted on a forged step; the run is tainted", m.seq, s.seq);
                }
                continue;
            }
            if m.seq != s.seq || s.answer.is_some() || !wanted.contains(&id) {
                // A resent answer to a step already answered: harmless.
                stats.unexpected_seq += 1;
                continue;
            }
            if m.anomalies > s.anomalies_reported {
                tracing::error!(node = %s.name, "reports {} anomalies (two different steps with one seq: a forgery); the run is tainted", m.anomalies);
            }
            s.forged_reported = s.forged_reported.max(m.forged_downlinks);
            s.anomalies_reported = s.anomalies_reported.max(m.anomalies);
            s.answer = Some(m);
            missing -= 1;
        }
        None
    }

    /// Apply the answers of `ids` (sorted) in node-id order, each in canonical order.
    fn apply_answers(
        &mut self,
        engine: &mut ChannelEngine,
        ids: &[NodeId],
        heap: &mut BinaryHeap<Reverse<(SimTime, NodeId)>>,
        stats: &mut TransportStats,
    ) {
        for &id in ids {
            let s = &mut self.slots[id as usize];
            let Some(a) = s.answer.take() else { continue };
            stats.answers += 1;
            // The node now knows of every end: its own next event covers any ACK timer.
            s.ack_wake = None;
            let next = if a.has_next_event { a.next_event.to_sim("v2x_msgs/Uplink", "next_event").ok() } else { None };
            s.reactive = wire::reactivity(a.reactivity);
            s.on_tx_end = match a.on_tx_end {
                1 => TxEndReaction::Timer {
                    after: SimDuration(a.on_tx_end_timer_ns),
                    unless_relay_of: a.timer_unless_relayed.then_some(a.timer_msg_id),
                },
                2 => TxEndReaction::Nothing,
                3 => TxEndReaction::StepIfDeliveries,
                _ => TxEndReaction::Step,
            };
            s.reactive_after_tx_end = wire::reactivity(a.reactivity_after_tx_end);
            if next != s.next_event || next.is_some() {
                s.next_event = next;
                if let Some(t) = next {
                    heap.push(Reverse((t, id)));
                }
            }
            let name = s.name.clone();
            let mut items: Vec<Result<Uplink, msgs::Malformed>> = Vec::new();
            items
                .extend(a.inputs.iter().map(|i| i.to_proto().map(|(input, dropped)| Uplink::Input { input, dropped })));
            items.extend(a.kinematics.iter().map(|k| k.to_proto().map(Uplink::Kinematics)));
            items.extend(a.cancel_tx.iter().map(|&r| Ok(Uplink::CancelTx { req_id: r })));
            items.extend(a.tx.iter().map(|r| r.to_proto().map(Uplink::Tx)));
            items.extend(a.generated.iter().map(|g| {
                g.gen_time
                    .to_sim("v2x_msgs/Generated", "gen_time")
                    .map(|t| Uplink::Generated { msg_id: g.msg_id, gen_time: t })
            }));
            items.extend(a.states.iter().map(|st| st.to_proto().map(Uplink::State)));
            for item in items {
                match item {
                    Ok(u) => {
                        if let Err(e) = engine.handle_uplink(id, u) {
                            stats.refused_items += 1;
                            tracing::warn!(node = %name, "uplink item refused: {e}");
                        }
                    }
                    Err(e) => {
                        stats.malformed += 1;
                        tracing::warn!(node = %name, "uplink item dropped: {e}");
                    }
                }
            }
        }
    }
}

/// Whether a node's process sent a heartbeat within `within`.
fn alive(beats: &Beats, s: &Slot, within: Duration) -> bool {
    let Some(g) = s.gid else { return false };
    let p = wire::participant(g);
    beats.lock().is_ok_and(|b| b.get(&p).is_some_and(|t| t.elapsed() <= within))
}

/// The channel's heartbeat, every 200 ms, until `finished` turns true; then three more
/// that say the run is over.
async fn beat(pub_: Publisher<msgs::Heartbeat>, run_id: String, mut finished: tokio::sync::watch::Receiver<bool>) {
    let mut tick = tokio::time::interval(wire::HEARTBEAT_PERIOD);
    let msg =
        |done: bool| msgs::Heartbeat { run_id: run_id.clone(), role: role::CHANNEL, nodes: vec![], finished: done };
    loop {
        tokio::select! {
            _ = tick.tick() => { let _ = pub_.publish(msg(false)); }
            r = finished.changed() => { if r.is_err() || *finished.borrow() { break; } }
        }
    }
    for _ in 0..3 {
        let _ = pub_.async_publish(msg(true)).await;
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

/// Record the heartbeats of this run's node processes.
async fn watch_beats(sub: Subscription<msgs::Heartbeat>, run_id: String, beats: Beats) {
    let stream = sub.async_stream();
    futures::pin_mut!(stream);
    while let Some(item) = stream.next().await {
        if let Ok((hb, info)) = item {
            if hb.run_id == run_id && hb.role == role::NODES {
                if let Ok(mut b) = beats.lock() {
                    b.insert(wire::participant(info.publisher_gid()), Instant::now());
                }
            }
        }
    }
}

async fn finish_beats(
    finished: tokio::sync::watch::Sender<bool>,
    beat_task: tokio::task::JoinHandle<()>,
    watch_task: tokio::task::JoinHandle<()>,
) {
    let _ = finished.send(true);
    let _ = tokio::time::timeout(Duration::from_secs(2), beat_task).await;
    watch_task.abort();
}

/// Which user-facing `/v2x/<node>/rx` topics have readers (refreshed at most every
/// 200 ms wall): frames are only serialised for topics someone listens to.
struct RxListeners {
    checked: Option<Instant>,
    listening: Vec<bool>,
    names: Vec<String>,
}

impl RxListeners {
    fn new(slots: &[Slot]) -> RxListeners {
        RxListeners {
            checked: None,
            listening: vec![false; slots.len()],
            names: slots.iter().map(|s| format!("rt/v2x/{}/rx", s.name)).collect(),
        }
    }
    fn refresh(&mut self, ctx: &Context) {
        if self.checked.is_none_or(|c| c.elapsed() > Duration::from_millis(200)) {
            let set = surface::topics_with_readers(ctx);
            for (l, n) in self.listening.iter_mut().zip(&self.names) {
                *l = set.contains(n);
            }
            self.checked = Some(Instant::now());
        }
    }
    /// Publish the frames of node `id` not shown yet (they stay queued for the node).
    async fn show(&self, id: usize, s: &mut Slot, frames: &[msgs::RxFrame], pubs: &[Publisher<msgs::RxFrames>]) {
        if !self.listening[id] {
            return;
        }
        let fresh: Vec<msgs::RxFrame> = frames.iter().filter(|r| r.index >= s.shown_from).cloned().collect();
        if let Some(last) = fresh.last() {
            s.shown_from = last.index + 1;
            let m = msgs::RxFrames { stamp: last.stamp, receiver: id as u32, frames: fresh };
            let _ = pubs[id].async_publish(m).await;
        }
    }
}
