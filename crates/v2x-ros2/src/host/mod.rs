//! The node-host side of the ROS 2 transport: a group of node machines in one process,
//! each a tokio task behind its own lean ROS 2 node, answering the channel's steps;
//! and, for `v2x-emu nodes`, how a host finds its run and leaves it.

mod remote;
mod task;

pub(crate) use remote::run_remote;
use task::{node_task, ExternalEnds, NodeEnds};

use crate::auth::RunKey;
use crate::dds;
use crate::external::{self, FeedStats, SharedFeed};
use crate::wire::{self, role};
use crate::{setup, Ros2Error};
use ros2_client::{Context, Gid, Publisher};
use std::collections::BTreeSet;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, RwLock};
use std::time::Duration;
use v2x_core::node::Node;
use v2x_core::protocol::NodeId;
use v2x_core::scenario::Scenario;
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
        key: &RunKey,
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
            let feed = if sc.is_external(id) {
                let k = (id - sc.emulated) as usize;
                let ev = &sc.external.vehicles[k];
                let (feed, task) = external::start_feed(&mut rn, &sc, k, shutdown_rx.clone())
                    .map_err(|e| Ros2Error::Setup(e.to_string()))?;
                feeds.push(feed.clone());
                feed_tasks.push(task);
                Some(ExternalEnds {
                    feed,
                    topic: ev.pose_topic(),
                    pose_type: ev.pose_type,
                    stale_after: sc.external.stale_after,
                    first_pose_timeout: Duration::from_secs_f64(sc.external.first_pose_timeout_s),
                    last_pose: SimTime::ZERO,
                    stale_logged: false,
                })
            } else {
                None
            };
            let ends = NodeEnds {
                run_id: run_id.clone(),
                key: key.clone(),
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
                _rn: rn,
            };
            tasks.push(tokio::spawn(node_task(id, Node::new(id, &sc), sub, ends)));
        }
        let Some(beat_pub) = beat_pub else {
            return Err(Ros2Error::Setup("a node host needs at least one node".into()));
        };
        let beat_task = tokio::spawn(beat(beat_pub, run_id, key.clone(), ids.to_vec(), shutdown_rx.clone()));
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
    key: RunKey,
    nodes: Vec<NodeId>,
    mut shutdown: tokio::sync::watch::Receiver<bool>,
) {
    let mut tick = tokio::time::interval(wire::HEARTBEAT_PERIOD);
    let mut msg = msgs::Heartbeat { run_id, role: role::NODES, nodes, finished: false, auth: vec![] };
    key.seal(&mut msg, &pub_.gid());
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
