//! Liveness: the channel's heartbeat, the heartbeats of the node processes, and what a
//! lost node does to the run (it ends naming every lost node, or, in paced runs with
//! `OnNodeLoss::Continue`, the node is marked down and the run goes on).

use super::{ChannelSide, Sim};
use crate::auth::RunKey;
use crate::wire::{self, role};
use crate::{OnNodeLoss, Pace, Ros2Error};
use futures::StreamExt;
use ros2_client::{Gid, Publisher, Subscription};
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use v2x_core::protocol::NodeId;
use v2x_core::step::Coordinator;
use v2x_core::time::SimTime;
use v2x_msgs as msgs;

/// Heartbeats seen, by participant (GUID prefix): when the last one came.
type Beats = Arc<Mutex<BTreeMap<[u8; 12], Instant>>>;

/// The heartbeat tasks of a run and what they saw.
pub(super) struct Liveness {
    beats: Beats,
    /// Heartbeats of this run without a valid tag (dropped).
    unauthenticated: Arc<AtomicU64>,
    finished: tokio::sync::watch::Sender<bool>,
    beat_task: tokio::task::JoinHandle<()>,
    watch_task: tokio::task::JoinHandle<()>,
}

impl Liveness {
    /// Start beating for `run_id`, and watching the node processes' beats.
    pub(super) fn start(
        hb_pub: Publisher<msgs::Heartbeat>,
        hb_sub: Subscription<msgs::Heartbeat>,
        run_id: &str,
        key: &RunKey,
    ) -> Liveness {
        let (finished, finished_rx) = tokio::sync::watch::channel(false);
        let beat_task = tokio::spawn(beat(hb_pub, run_id.to_string(), key.clone(), finished_rx));
        let beats: Beats = Arc::default();
        let unauthenticated = Arc::new(AtomicU64::new(0));
        let watch_task =
            tokio::spawn(watch_beats(hb_sub, run_id.to_string(), key.clone(), beats.clone(), unauthenticated.clone()));
        Liveness { beats, unauthenticated, finished, beat_task, watch_task }
    }

    /// Whether the process of the writer `gid` sent a heartbeat within `within`.
    pub(super) fn alive(&self, gid: Option<Gid>, within: Duration) -> bool {
        let Some(g) = gid else { return false };
        let p = wire::participant(g);
        self.beats.lock().is_ok_and(|b| b.get(&p).is_some_and(|t| t.elapsed() <= within))
    }

    /// Heartbeats of this run dropped so far for want of a valid tag.
    pub(super) fn unauthenticated(&self) -> u64 {
        self.unauthenticated.load(Ordering::Relaxed)
    }

    /// Say the run is over (three heartbeats that say so) and stop watching.
    pub(super) async fn finish(self) {
        let _ = self.finished.send(true);
        let _ = tokio::time::timeout(Duration::from_secs(2), self.beat_task).await;
        self.watch_task.abort();
    }
}

/// The channel's heartbeat, every 200 ms, until `finished` turns true; then three more
/// that say the run is over.
async fn beat(
    pub_: Publisher<msgs::Heartbeat>,
    run_id: String,
    key: RunKey,
    mut finished: tokio::sync::watch::Receiver<bool>,
) {
    let mut tick = tokio::time::interval(wire::HEARTBEAT_PERIOD);
    let gid = pub_.gid();
    let msg = |done: bool| {
        let mut m = msgs::Heartbeat {
            run_id: run_id.clone(),
            role: role::CHANNEL,
            nodes: vec![],
            finished: done,
            auth: vec![],
        };
        key.seal(&mut m, &gid);
        m
    };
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
async fn watch_beats(
    sub: Subscription<msgs::Heartbeat>,
    run_id: String,
    key: RunKey,
    beats: Beats,
    unauthenticated: Arc<AtomicU64>,
) {
    let stream = sub.async_stream();
    futures::pin_mut!(stream);
    while let Some(item) = stream.next().await {
        if let Ok((mut hb, info)) = item {
            if hb.run_id == run_id && hb.role == role::NODES {
                if !key.verify(&mut hb, &info.publisher_gid()) {
                    let n = unauthenticated.fetch_add(1, Ordering::Relaxed) + 1;
                    if wire::noisy(n) {
                        tracing::warn!(run = %run_id, writer = ?info.publisher_gid(), "heartbeat without this run's tag dropped ({n} so far): a process without the run secret");
                    }
                    continue;
                }
                if let Ok(mut b) = beats.lock() {
                    b.insert(wire::participant(info.publisher_gid()), Instant::now());
                }
            }
        }
    }
}

impl ChannelSide {
    /// Whether node `id`'s process is alive.
    pub(super) fn node_alive(&self, live: &Liveness, id: NodeId) -> bool {
        live.alive(self.peers[id as usize].gid, self.opts.loss_timeout)
    }

    /// Nodes not down whose process has been silent for the loss timeout; `None` if
    /// every node is alive, or if `wanted` is given and all of those that have not
    /// answered yet are.
    pub(super) fn lost_now(
        &self,
        coord: &Coordinator,
        live: &Liveness,
        wanted: Option<&[NodeId]>,
    ) -> Option<Vec<NodeId>> {
        let up_and_silent = |id: NodeId| !self.peers[id as usize].down && !self.node_alive(live, id);
        let trigger = match wanted {
            Some(w) => w.iter().any(|&id| !coord.has_answered(id) && up_and_silent(id)),
            None => (0..self.peers.len() as NodeId).any(up_and_silent),
        };
        trigger.then(|| (0..self.peers.len() as NodeId).filter(|&id| up_and_silent(id)).collect())
    }

    /// The error that ends a run when nodes are lost at `t`.
    pub(super) fn lost_error(&self, gone: &[NodeId], t: SimTime) -> Ros2Error {
        Ros2Error::NodesLost {
            nodes: wire::name_list(&self.sc, gone.iter().copied()),
            t,
            after_s: self.opts.loss_timeout.as_secs_f64(),
        }
    }

    /// Nodes were lost at `t`: end the run naming them, or (paced runs, `Continue`)
    /// mark them down and go on.
    pub(super) fn on_loss(
        &mut self,
        sim: &mut Sim,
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
            self.peers[id as usize].down = true;
            sim.coord.mark_down(&mut sim.engine, id);
            lost.push((id, t));
        }
        Ok(())
    }
}
