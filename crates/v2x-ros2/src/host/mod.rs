//! The node-host side of the ROS 2 transport: a group of node machines in one process,
//! each a tokio task behind its own lean ROS 2 node, answering the channel's steps;
//! and, for `v2x-emu nodes`, how a host finds its run and leaves it.

use crate::dds;
use crate::external::{self, FeedStats, SharedFeed};
use crate::wire::{self, kind, role};
use crate::{setup, IdSpec, NodesOptions, NodesReport, Ros2Error};
use futures::StreamExt;
use ros2_client::{Context, Gid, Publisher};
use std::collections::{BTreeMap, BTreeSet};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, RwLock};
use std::time::{Duration, Instant};
use v2x_core::config::Config;
use v2x_core::node::Node;
use v2x_core::protocol::{ExternalInput, NodeId};
use v2x_core::scenario::Scenario;
use v2x_core::step::node::{step_node, StepKind};
use v2x_core::time::SimTime;
use v2x_msgs as msgs;

/// Which writers' steps a node accepts.
#[derive(Debug, Clone)]
pub(super) enum ChannelWriters {
    /// In one process: exactly the channel's writer of each node's downlink, by id.
    Exact(Vec<Gid>),
    /// In another process: any writer of the channel's participant (the one that
    /// published the scenario).
    Participant([u8; 12]),
}

impl ChannelWriters {
    fn accepts(&self, id: NodeId, gid: Gid) -> bool {
        match self {
            ChannelWriters::Exact(g) => g.get(id as usize) == Some(&gid),
            ChannelWriters::Participant(p) => wire::participant(gid) == *p,
        }
    }
}

/// Fault injection for tests.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Faults {
    /// This node stops answering from this instant on.
    pub stall: Option<(NodeId, SimTime)>,
    /// Every node loses the first copy of every n-th answer.
    pub drop_every: Option<u64>,
}

/// Topics with readers (DDS names), refreshed every 200 ms: state samples are only
/// published on `/v2x/<node>/state` when someone listens.
type Listeners = Arc<RwLock<BTreeSet<String>>>;

/// A group of nodes running in this process.
pub(super) struct NodeHost {
    tasks: Vec<tokio::task::JoinHandle<()>>,
    shutdown: tokio::sync::watch::Sender<bool>,
    uplink_gids: Vec<Gid>,
    /// Nodes that answered their END step.
    ended: tokio::sync::mpsc::UnboundedReceiver<NodeId>,
    count: usize,
    /// Set when any node of this host got its START step.
    started: Arc<AtomicBool>,
    beat_task: tokio::task::JoinHandle<()>,
    listen_task: tokio::task::JoinHandle<()>,
    /// External vehicles' feeds, and their reader tasks.
    feeds: Vec<SharedFeed>,
    feed_tasks: Vec<tokio::task::JoinHandle<()>>,
}

impl NodeHost {
    /// Create a ROS 2 node and a task for each of `ids`, announcing themselves for
    /// `run_id` and accepting steps only from `chan`.
    pub(super) fn start(
        ctx: &Context,
        sc: Arc<Scenario>,
        run_id: String,
        ids: &[NodeId],
        chan: ChannelWriters,
        faults: Faults,
    ) -> Result<NodeHost, Ros2Error> {
        crate::ensure_fd_limit(ids.len() as u64)?;
        let (shutdown_tx, shutdown_rx) = tokio::sync::watch::channel(false);
        let (ended_tx, ended_rx) = tokio::sync::mpsc::unbounded_channel();
        let listeners: Listeners = Arc::default();
        let started = Arc::new(AtomicBool::new(false));
        let mut tasks = Vec::new();
        let mut uplink_gids = Vec::new();
        let mut feeds = Vec::new();
        let mut feed_tasks = Vec::new();
        let mut beat_pub = None;
        for &id in ids {
            let name = sc.node_name(id);
            let mut rn = dds::lean_node(ctx, &name).map_err(setup("vehicle/RSU node"))?;
            let t = |rn: &ros2_client::Node, topic: &str, ty: &str, qos: &ros2_client::QosProfile| {
                dds::topic(rn, topic, ty, qos).map_err(|e| Ros2Error::Setup(format!("topic {topic}: {e}")))
            };
            let down =
                t(&rn, &wire::downlink_topic(&name), msgs::Downlink::NAME, &dds::qos_protocol(wire::DOWNLINK_DEPTH))?;
            let sub = rn.create_subscription::<msgs::Downlink>(&down, None).map_err(setup("downlink subscription"))?;
            let up_topic = t(&rn, wire::UPLINK, msgs::Uplink::NAME, &dds::qos_protocol(wire::UPLINK_DEPTH))?;
            let up = rn.create_publisher::<msgs::Uplink>(&up_topic, None).map_err(setup("uplink publisher"))?;
            let st_topic = t(&rn, &format!("/v2x/{name}/state"), msgs::NodeState::NAME, &dds::qos_user(10))?;
            let state_pub =
                rn.create_publisher::<msgs::NodeState>(&st_topic, None).map_err(setup("state publisher"))?;
            if beat_pub.is_none() {
                let hb = t(&rn, wire::HEARTBEAT, msgs::Heartbeat::NAME, &dds::qos_protocol(256))?;
                beat_pub =
                    Some(rn.create_publisher::<msgs::Heartbeat>(&hb, None).map_err(setup("heartbeat publisher"))?);
            }
            uplink_gids.push(up.gid());
            let feed = match sc.is_external(id) {
                false => None,
                true => {
                    let ev = &sc.external.vehicles[(id - sc.emulated) as usize];
                    let (feed, task) = external::start_feed(
                        &mut rn,
                        ev,
                        sc.external.max_payload_bytes,
                        sc.external.max_queued_payloads,
                        shutdown_rx.clone(),
                    )
                    .map_err(Ros2Error::Setup)?;
                    feeds.push(feed.clone());
                    feed_tasks.push(task);
                    Some(ExternalEnds {
                        feed,
                        topic: ev.pose_topic(),
                        pose_type: ev.pose_type,
                        stale_after: sc.external.stale_after,
                        first_pose_timeout: Duration::from_secs_f64(sc.external.first_pose_timeout_s),
                    })
                }
            };
            let ends = NodeEnds {
                run_id: run_id.clone(),
                rn,
                sub,
                up,
                state_pub,
                chan: chan.clone(),
                state_topic: (listeners.clone(), format!("rt/v2x/{name}/state")),
                shutdown: shutdown_rx.clone(),
                ended: ended_tx.clone(),
                started: started.clone(),
                stall_at: faults.stall.filter(|(n, _)| *n == id).map(|(_, t)| t),
                drop_every: faults.drop_every,
                external: feed,
            };
            tasks.push(tokio::spawn(node_task(id, Node::new(id, &sc), ends)));
        }
        let Some(beat_pub) = beat_pub else {
            return Err(Ros2Error::Setup("a node host needs at least one node".into()));
        };
        let beat_task = tokio::spawn(beat(beat_pub, run_id, ids.to_vec(), shutdown_rx.clone()));
        let listen_task = tokio::spawn(refresh_listeners(ctx.clone(), listeners, shutdown_rx));
        Ok(NodeHost {
            tasks,
            shutdown: shutdown_tx,
            uplink_gids,
            ended: ended_rx,
            count: ids.len(),
            started,
            beat_task,
            listen_task,
            feeds,
            feed_tasks,
        })
    }

    /// The counters of this host's external vehicles' feeds.
    pub(super) fn feed_stats(&self) -> Vec<FeedStats> {
        self.feeds.iter().filter_map(|f| f.lock().ok().map(|f| f.stats.clone())).collect()
    }

    /// Whether the channel started this host's nodes.
    pub(super) fn started(&self) -> bool {
        self.started.load(Ordering::Relaxed)
    }

    /// Each node's uplink writer, in the order of the ids given.
    pub(super) fn uplink_gids(&self) -> Vec<Gid> {
        self.uplink_gids.clone()
    }

    /// Stop every node task (after its END answer it stays until now, so that a
    /// resent END is answered again) and drop its endpoints, then its node.
    pub(super) async fn shutdown(self) {
        let _ = self.shutdown.send(true);
        for task in self.tasks {
            let _ = tokio::time::timeout(Duration::from_secs(2), task).await;
        }
        let _ = tokio::time::timeout(Duration::from_secs(1), self.beat_task).await;
        let _ = tokio::time::timeout(Duration::from_secs(1), self.listen_task).await;
        for task in self.feed_tasks {
            let _ = tokio::time::timeout(Duration::from_secs(1), task).await;
        }
    }
}

/// This host's heartbeat, every 200 ms of wall time until shutdown.
async fn beat(
    pub_: Publisher<msgs::Heartbeat>,
    run_id: String,
    nodes: Vec<NodeId>,
    mut shutdown: tokio::sync::watch::Receiver<bool>,
) {
    let mut tick = tokio::time::interval(wire::HEARTBEAT_PERIOD);
    let msg = msgs::Heartbeat { run_id, role: role::NODES, nodes, finished: false };
    loop {
        tokio::select! {
            _ = tick.tick() => { let _ = pub_.publish(msg.clone()); }
            _ = shutdown.changed() => break,
        }
    }
}

async fn refresh_listeners(ctx: Context, listeners: Listeners, mut shutdown: tokio::sync::watch::Receiver<bool>) {
    let mut tick = tokio::time::interval(Duration::from_millis(200));
    loop {
        tokio::select! {
            _ = tick.tick() => {
                let set = dds::topics_with_readers(&ctx);
                if let Ok(mut w) = listeners.write() {
                    *w = set;
                }
            }
            _ = shutdown.changed() => break,
        }
    }
}

/// What a node task holds: its ROS 2 node and endpoints, and its links to the run.
struct NodeEnds {
    run_id: String,
    rn: ros2_client::Node,
    sub: ros2_client::Subscription<msgs::Downlink>,
    up: Publisher<msgs::Uplink>,
    state_pub: Publisher<msgs::NodeState>,
    /// Whose steps it accepts.
    chan: ChannelWriters,
    /// Topics with readers, and this node's state topic (DDS name).
    state_topic: (Listeners, String),
    shutdown: tokio::sync::watch::Receiver<bool>,
    /// Told when this node answered its END step.
    ended: tokio::sync::mpsc::UnboundedSender<NodeId>,
    /// Set at its START step.
    started: Arc<AtomicBool>,
    /// Fault injection: stop answering from this instant.
    stall_at: Option<SimTime>,
    /// Fault injection: lose the first copy of every n-th answer.
    drop_every: Option<u64>,
    /// An external vehicle's feed.
    external: Option<ExternalEnds>,
}

/// An external vehicle's link to its stack.
struct ExternalEnds {
    feed: SharedFeed,
    topic: String,
    pose_type: v2x_core::config::PoseType,
    stale_after: v2x_core::time::SimDuration,
    first_pose_timeout: Duration,
}

impl ExternalEnds {
    /// Whether the first pose has arrived.
    fn posed(&self) -> bool {
        self.feed.lock().is_ok_and(|f| f.posed)
    }

    /// Take the newest pose not yet applied, leaving the payloads.
    fn take_pose(&self) -> Option<ExternalInput> {
        self.feed.lock().ok().and_then(|mut f| f.fresh.take())
    }

    /// Take the newest pose not yet applied, and every payload waiting.
    fn take(&self) -> (Option<ExternalInput>, Vec<ExternalInput>) {
        match self.feed.lock() {
            Ok(mut f) => (f.fresh.take(), f.payloads.drain(..).collect()),
            Err(_) => (None, Vec::new()),
        }
    }
}

/// A vehicle or RSU: its machine behind its own ROS 2 node.
async fn node_task(id: NodeId, mut machine: Node, ends: NodeEnds) {
    let NodeEnds {
        run_id,
        rn,
        sub,
        up,
        state_pub,
        chan,
        state_topic,
        shutdown,
        ended,
        started,
        stall_at,
        drop_every,
        external,
    } = ends;
    let waiting_since = Instant::now();
    let mut last_wait_log: Option<Instant> = None;
    // Simulated instant of the last pose applied, and whether its staleness was logged.
    let mut last_pose = SimTime::ZERO;
    let mut stale_logged = false;
    let stream = sub.async_stream();
    futures::pin_mut!(stream);
    let mut last_seq = 0u64;
    let mut last_answer: Option<msgs::Uplink> = None;
    let mut hello = tokio::time::interval(Duration::from_millis(50));
    let mut shutdown = shutdown;
    let mut kin: Option<v2x_core::mobility::Kinematics> = None;
    // Downlinks dropped (forged or stray), and anomalies that may have changed what
    // this node did; both go up in every answer, so the channel can taint the run.
    let mut forged = 0u64;
    let mut anomalies = 0u64;
    let mut other_runs = 0u64;
    // The step acted on last, to tell a resend from a forgery with the same seq.
    let mut last_step: Option<msgs::Downlink> = None;
    // The delivery index the next item must carry.
    let mut next_index = 0u64;
    let forged_log = |forged: u64, what: std::fmt::Arguments| {
        if wire::noisy(forged) {
            tracing::warn!(node = id, "{what}: dropped ({forged} downlinks dropped so far)");
        }
    };
    loop {
        let d = tokio::select! {
            _ = shutdown.changed() => break,
            _ = hello.tick(), if last_seq == 0 => {
                // An external vehicle announces itself once its stack's first pose is here.
                if let Some(x) = external.as_ref().filter(|x| !x.posed()) {
                    let waited = waiting_since.elapsed();
                    if waited > x.first_pose_timeout {
                        if last_wait_log.is_none_or(|w| w.elapsed() > Duration::from_secs(5)) {
                            tracing::error!(node = id, "no pose on {} ({:?}) within {:.0} s (external.first_pose_timeout_s)", x.topic, x.pose_type, x.first_pose_timeout.as_secs_f64());
                            last_wait_log = Some(Instant::now());
                        }
                    } else if last_wait_log.is_none_or(|w| w.elapsed() > Duration::from_secs(5)) {
                        tracing::info!(node = id, "waiting for the first pose on {} ({:?})", x.topic, x.pose_type);
                        last_wait_log = Some(Instant::now());
                    }
                    continue;
                }
                let _ = up.async_publish(wire::hello(&run_id, id)).await;
                continue;
            }
            item = stream.next() => match item {
                Some(Ok((d, info))) => {
                    if d.run_id != run_id {
                        // A step of another run on this domain.
                        other_runs += 1;
                        if other_runs == 1 {
                            tracing::warn!(node = id, "another run ({:?}) is on this ROS_DOMAIN_ID: its messages are ignored; give each run its own domain to keep /clock and /v2x/*/rx apart", d.run_id);
                        }
                        continue;
                    }
                    if !chan.accepts(id, info.publisher_gid()) {
                        forged += 1;
                        forged_log(forged, format_args!("downlink from a writer that is not the channel's"));
                        continue;
                    }
                    if d.node != id {
                        forged += 1;
                        forged_log(forged, format_args!("downlink for node {} on this node's topic", d.node));
                        continue;
                    }
                    d
                }
                Some(Err(e)) => {
                    forged += 1;
                    forged_log(forged, format_args!("undecodable downlink ({e:?})"));
                    continue;
                }
                None => break,
            },
        };
        if d.seq == last_seq {
            // A repeated step: answer again. Other content under the same seq means one
            // of the two was forged, and this node may have acted on the forgery.
            if last_step.as_ref().is_some_and(|l| *l != d) {
                anomalies += 1;
                if wire::noisy(anomalies) {
                    tracing::error!(node = id, "two different steps with seq {}: one of them was forged; the run is tainted ({anomalies} anomalies)", d.seq);
                }
            }
            if let Some(a) = &mut last_answer {
                a.forged_downlinks = forged.min(u32::MAX as u64) as u32;
                a.anomalies = anomalies.min(u32::MAX as u64) as u32;
                let _ = up.async_publish(a.clone()).await;
            }
            continue;
        }
        if d.seq != last_seq + 1 {
            forged += 1;
            forged_log(forged, format_args!("downlink step {} out of order (expected {})", d.seq, last_seq + 1));
            continue;
        }
        // Every item carries the next delivery index, without a gap: a step that does
        // not continue the node's deliveries exactly is not the channel's.
        let idx = wire::delivery_indices(&d);
        if idx.iter().enumerate().any(|(k, &i)| i != next_index + k as u64) {
            forged += 1;
            forged_log(
                forged,
                format_args!("step {} with delivery indices {:?}.. (expected from {next_index})", d.seq, idx.first()),
            );
            continue;
        }
        let Ok(t) = d.stamp.to_sim("v2x_msgs/Downlink", "stamp") else {
            forged += 1;
            forged_log(forged, format_args!("step {} with a malformed stamp", d.seq));
            continue;
        };
        if stall_at.is_some_and(|s| t >= s) {
            continue; // injected fault: this node has stopped answering
        }
        next_index += idx.len() as u64;
        last_step = Some(d.clone());
        let items = wire::deliveries(&d, |why| tracing::warn!(node = id, "{why}"));
        let step_kind = match d.kind {
            kind::START => StepKind::Start,
            kind::END => StepKind::End,
            _ => StepKind::Step,
        };
        if step_kind == StepKind::Start {
            started.store(true, Ordering::Relaxed);
        }
        let answer = step_node(&mut machine, step_kind, t, items, |node, k, at| {
            let (Some(x), Some(v)) = (&external, node.vehicle_mut()) else { return };
            match k {
                // The first pose takes effect at t = 0, before the start; payloads that
                // came before the start wait for the first poll instant.
                StepKind::Start => {
                    if let Some(pose) = x.take_pose() {
                        v.apply_input(SimTime::ZERO, pose);
                    }
                }
                // The stack's inputs take effect at this poll instant, before the step.
                StepKind::Step if v.poll_due(at) => {
                    let (pose, payloads) = x.take();
                    match pose {
                        Some(p) => {
                            if stale_logged {
                                tracing::info!(
                                    node = id,
                                    "pose on {} fresh again after {:.3} s (simulated)",
                                    x.topic,
                                    at.saturating_since(last_pose).as_secs_f64()
                                );
                            }
                            stale_logged = false;
                            last_pose = at;
                            v.apply_input(at, p);
                        }
                        None if !stale_logged && at.saturating_since(last_pose) > x.stale_after => {
                            tracing::warn!(node = id, "pose stale: none on {} for {:.3} s (simulated; external.stale_after_s), dead-reckoning on the last twist", x.topic, at.saturating_since(last_pose).as_secs_f64());
                            stale_logged = true;
                        }
                        None => {}
                    }
                    for p in payloads {
                        v.apply_input(at, p);
                    }
                }
                StepKind::Step | StepKind::End => {}
            }
        });
        // The answer.
        let (mut a, user_states) = wire::answer(&run_id, id, d.seq, t, answer.uplinks, answer.ready, &mut kin);
        a.forged_downlinks = forged.min(u32::MAX as u64) as u32;
        a.anomalies = anomalies.min(u32::MAX as u64) as u32;
        if d.kind == kind::END {
            // Told before the answer goes out: the channel can end the run (and say so
            // in its heartbeat) as soon as it has every answer.
            let _ = ended.send(id);
        }
        if !drop_every.is_some_and(|n| n > 0 && d.seq % n == 0) {
            let _ = up.publish(a.clone());
        }
        last_seq = d.seq;
        last_answer = Some(a);
        if !user_states.is_empty() {
            let listening = state_topic.0.read().is_ok_and(|s| s.contains(&state_topic.1));
            if listening {
                for m in user_states {
                    let _ = state_pub.async_publish(m).await;
                }
            }
        }
        // After the END answer, stay until the channel has it (dropping a writer right
        // after a write can lose the write), i.e. until shutdown.
    }
    if forged > 0 || anomalies > 0 {
        tracing::warn!(node = id, "{forged} downlinks dropped, {anomalies} anomalies in this run");
    }
    drop(up);
    drop(state_pub);
    drop(rn);
}

/// A scenario seen on `/v2x/scenario`, with its writer.
struct Seen {
    msg: msgs::Scenario,
    writer: Gid,
}

/// `v2x-emu nodes`: find the run, host the nodes, leave when the channel says the run
/// is over (or stops, or refuses one of ours).
pub(super) async fn run_remote(
    spec: IdSpec,
    opts: NodesOptions,
    stop: Arc<AtomicBool>,
) -> Result<NodesReport, Ros2Error> {
    let ctx = dds::context(opts.domain_id, opts.discovery).map_err(setup("DDS participant"))?;
    // The host's own endpoints live on a node of its own, /v2x/nodes_<pid>.
    let mut hn = dds::lean_node(&ctx, &format!("nodes_{}", std::process::id())).map_err(setup("host node"))?;
    let t = |node: &ros2_client::Node, topic: &str, ty: &str, qos: &ros2_client::QosProfile| {
        dds::topic(node, topic, ty, qos).map_err(|e| Ros2Error::Setup(format!("topic {topic}: {e}")))
    };
    let sc_topic = t(&hn, wire::SCENARIO, msgs::Scenario::NAME, &dds::qos_latched(16))?;
    let sc_sub = hn.create_subscription::<msgs::Scenario>(&sc_topic, None).map_err(setup("scenario subscription"))?;
    let mb_topic = t(&hn, wire::MEMBERSHIP, msgs::Membership::NAME, &dds::qos_latched(64))?;
    let mb_sub =
        hn.create_subscription::<msgs::Membership>(&mb_topic, None).map_err(setup("membership subscription"))?;
    let hb_topic = t(&hn, wire::HEARTBEAT, msgs::Heartbeat::NAME, &dds::qos_protocol(256))?;
    let hb_sub = hn.create_subscription::<msgs::Heartbeat>(&hb_topic, None).map_err(setup("heartbeat subscription"))?;

    // 1. The scenario: the one of --run-id, or the only run on the domain.
    let seen = {
        let stream = sc_sub.async_stream();
        futures::pin_mut!(stream);
        let deadline = Instant::now() + opts.start_timeout;
        let mut runs: BTreeMap<String, Seen> = BTreeMap::new();
        let mut settle: Option<Instant> = None;
        loop {
            if stop.load(Ordering::Relaxed) {
                return Ok(NodesReport { run_id: String::new(), nodes: String::new(), finished: false });
            }
            if let Some(s) = settle.filter(|s| Instant::now() >= *s) {
                let _ = s;
                break;
            }
            let until = settle.unwrap_or(deadline).min(Instant::now() + Duration::from_millis(100));
            if Instant::now() >= deadline && settle.is_none() {
                return Err(Ros2Error::NoScenario {
                    run_id: opts.run_id.clone(),
                    domain: opts.domain_id,
                    timeout_s: opts.start_timeout.as_secs_f64(),
                });
            }
            match tokio::time::timeout(until.saturating_duration_since(Instant::now()), stream.next()).await {
                Ok(Some(Ok((m, info)))) => {
                    if opts.run_id.as_ref().is_some_and(|r| *r != m.run_id) {
                        continue;
                    }
                    let found = m.run_id.clone();
                    runs.insert(found, Seen { msg: m, writer: info.publisher_gid() });
                    if opts.run_id.is_some() {
                        break;
                    }
                    // Let the scenarios of other runs on this domain arrive too.
                    settle.get_or_insert(Instant::now() + Duration::from_millis(500));
                }
                Ok(Some(Err(e))) => tracing::warn!("undecodable scenario dropped: {e:?}"),
                Ok(None) => break,
                Err(_) => {}
            }
        }
        if runs.len() > 1 {
            return Err(Ros2Error::ManyRuns { runs: runs.keys().cloned().collect::<Vec<_>>().join(", ") });
        }
        match runs.into_values().next() {
            Some(s) => s,
            None => {
                return Err(Ros2Error::NoScenario {
                    run_id: opts.run_id.clone(),
                    domain: opts.domain_id,
                    timeout_s: opts.start_timeout.as_secs_f64(),
                })
            }
        }
    };
    let run_id = seen.msg.run_id.clone();
    let bad = |why: String| Ros2Error::BadScenario { run_id: run_id.clone(), why };
    if seen.msg.version != env!("CARGO_PKG_VERSION") {
        return Err(bad(format!(
            "the channel is v2x-emu {}, this node process is {}",
            seen.msg.version,
            env!("CARGO_PKG_VERSION")
        )));
    }
    let config: Config =
        serde_json::from_str(&seen.msg.config_json).map_err(|e| bad(format!("not a scenario: {e}")))?;
    let sc = Arc::new(Scenario::new(&config).map_err(|e| bad(e.to_string()))?);
    let ids = spec.resolve(&sc).map_err(bad)?;
    if let Some(admit) = &opts.admit {
        admit(&v2x_core::budget::estimate(&sc, v2x_core::budget::Hosting::Ros2 { hosted: ids.len() as u32 }))
            .map_err(|e| bad(e.to_string()))?;
    }
    let names = wire::name_list(&sc, ids.iter().copied());
    tracing::info!(run = %run_id, "joining with {names}");
    let chan = ChannelWriters::Participant(wire::participant(seen.writer));
    let mut host = NodeHost::start(&ctx, sc.clone(), run_id.clone(), &ids, chan.clone(), Faults::default())?;

    // 2. Serve until the run is over, the channel stops, refuses us, or we are told to go.
    let writers: BTreeSet<Vec<u8>> = host.uplink_gids().iter().map(|g| g.as_bytes()[..16].to_vec()).collect();
    let mb_stream = mb_sub.async_stream();
    futures::pin_mut!(mb_stream);
    let hb_stream = hb_sub.async_stream();
    futures::pin_mut!(hb_stream);
    let mut last_beat = Instant::now();
    let mut ended = 0usize;
    let mut tick = tokio::time::interval(Duration::from_millis(100));
    let outcome: Result<bool, Ros2Error> = loop {
        tokio::select! {
            _ = tick.tick() => {
                if stop.load(Ordering::Relaxed) {
                    tracing::warn!(run = %run_id, "leaving on a signal");
                    break Ok(false);
                }
                let silent = last_beat.elapsed();
                if silent > opts.channel_timeout {
                    break Err(Ros2Error::ChannelLost { run_id: run_id.clone(), after_s: opts.channel_timeout.as_secs_f64() });
                }
            }
            Some(id) = host.ended.recv() => {
                ended += 1;
                let _ = id;
                if ended == host.count {
                    tracing::info!(run = %run_id, "every node answered the end of the run");
                }
            }
            Some(item) = mb_stream.next() => {
                if let Ok((m, info)) = item {
                    if m.run_id == run_id && writers.contains(&m.writer) && chan.accepts(0, info.publisher_gid()) {
                        break Err(Ros2Error::Refused { run_id: run_id.clone(), node: sc.node_name(m.node), reason: m.reason });
                    }
                }
            }
            Some(item) = hb_stream.next() => {
                if let Ok((hb, info)) = item {
                    if hb.run_id == run_id && hb.role == role::CHANNEL && chan.accepts(0, info.publisher_gid()) {
                        last_beat = Instant::now();
                        if hb.finished {
                            if !host.started() {
                                break Err(Ros2Error::Refused {
                                    run_id: run_id.clone(),
                                    node: names.clone(),
                                    reason: "the run was over before this process joined".into(),
                                });
                            }
                            // END answers already given but not yet counted here.
                            while host.ended.try_recv().is_ok() {
                                ended += 1;
                            }
                            break Ok(ended == host.count);
                        }
                    }
                }
            }
        }
    };
    host.shutdown().await;
    // The streams, then the subscriptions, then the host node drop, in that order.
    outcome.map(|finished| NodesReport { run_id, nodes: names, finished })
}
