//! One vehicle or RSU of a node host: its machine behind its own ROS 2 node. It
//! announces itself, accepts steps only from the channel's writer and only in order
//! (each item with the next delivery index, without a gap), steps its machine with the
//! core's [`step_node`], and answers; a repeated step is answered again, and two
//! different steps with one seq are reported as an anomaly (a forgery).

use super::{ChannelWriters, Listeners};
use crate::auth::RunKey;
use crate::external::SharedFeed;
use crate::wire::{self, kind};
use futures::StreamExt;
use ros2_client::Publisher;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};
use v2x_core::config::PoseType;
use v2x_core::mobility::Kinematics;
use v2x_core::node::{Node, Vehicle};
use v2x_core::protocol::{ExternalInput, NodeId};
use v2x_core::step::node::{step_node, StepKind};
use v2x_core::time::{SimDuration, SimTime};
use v2x_msgs as msgs;

/// What a node task holds: its ROS 2 node and endpoints, and its links to the run.
/// Fields drop in order: the endpoints before the node that holds them (as RustDDS
/// wants for a clean shutdown).
pub(super) struct NodeEnds {
    pub(super) run_id: String,
    /// Tags this node's hellos and answers, checks its steps.
    pub(super) key: RunKey,
    pub(super) up: Publisher<msgs::Uplink>,
    pub(super) state_pub: Publisher<msgs::NodeState>,
    /// Whose steps it accepts.
    pub(super) chan: ChannelWriters,
    /// Topics with readers, and this node's state topic (DDS name).
    pub(super) state_topic: (Listeners, String),
    pub(super) shutdown: tokio::sync::watch::Receiver<bool>,
    /// Told when this node answered its END step.
    pub(super) ended: tokio::sync::mpsc::UnboundedSender<NodeId>,
    /// Set at its START step.
    pub(super) started: Arc<AtomicBool>,
    /// Fault injection: stop answering from this instant.
    pub(super) stall_at: Option<SimTime>,
    /// Fault injection: lose the first copy of every n-th answer.
    pub(super) drop_every: Option<u64>,
    /// An external vehicle's feed.
    pub(super) external: Option<ExternalEnds>,
    /// Its ROS 2 node, declared last: dropped after its endpoints (held, never read).
    pub(super) _rn: ros2_client::Node,
}

/// An external vehicle's link to its stack, and how fresh its poses are.
pub(super) struct ExternalEnds {
    pub(super) feed: SharedFeed,
    pub(super) topic: String,
    pub(super) pose_type: PoseType,
    pub(super) stale_after: SimDuration,
    pub(super) first_pose_timeout: Duration,
    /// Simulated instant of the last pose applied.
    pub(super) last_pose: SimTime,
    /// Whether the staleness since then was logged.
    pub(super) stale_logged: bool,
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

    /// Take the newest pose not yet applied, and every payload and refusal waiting.
    fn take(&self) -> (Option<ExternalInput>, Vec<ExternalInput>) {
        match self.feed.lock() {
            Ok(mut f) => {
                let mut rest = f.take_refused();
                rest.extend(f.payloads.drain(..));
                (f.fresh.take(), rest)
            }
            Err(_) => (None, Vec::new()),
        }
    }

    /// The stack's inputs before vehicle `v` acts: at the start, its first pose (at
    /// t = 0; payloads that came before the start wait for the first poll instant); at
    /// a poll instant, the newest pose, what was refused since the last, and every
    /// payload (stale poses logged once).
    fn feed(&mut self, id: NodeId, v: &mut Vehicle, kind: StepKind, at: SimTime) {
        match kind {
            StepKind::Start => {
                if let Some(pose) = self.take_pose() {
                    v.apply_input(SimTime::ZERO, pose);
                }
            }
            StepKind::Step if v.poll_due(at) => {
                let (pose, rest) = self.take();
                let since = at.saturating_since(self.last_pose).as_secs_f64();
                match pose {
                    Some(p) => {
                        if self.stale_logged {
                            tracing::info!(
                                node = id,
                                "pose on {} fresh again after {since:.3} s (simulated)",
                                self.topic
                            );
                        }
                        self.stale_logged = false;
                        self.last_pose = at;
                        v.apply_input(at, p);
                    }
                    None if !self.stale_logged && at.saturating_since(self.last_pose) > self.stale_after => {
                        tracing::warn!(node = id, "pose stale: none on {} for {since:.3} s (simulated; external.stale_after_s), dead-reckoning on the last twist", self.topic);
                        self.stale_logged = true;
                    }
                    None => {}
                }
                for p in rest {
                    v.apply_input(at, p);
                }
            }
            StepKind::Step | StepKind::End => {}
        }
    }
}

/// A node task's state between steps.
struct Task {
    id: NodeId,
    machine: Node,
    ends: NodeEnds,
    /// The seq of the last step acted on (0: none yet).
    last_seq: u64,
    /// Its answer, sent again when the step is repeated.
    last_answer: Option<msgs::Uplink>,
    /// The step acted on last, to tell a resend from a forgery with the same seq.
    last_step: Option<msgs::Downlink>,
    /// The delivery index the next item must carry.
    next_index: u64,
    /// The motion last reported (state samples are placed on its segment).
    kin: Option<Kinematics>,
    /// Downlinks dropped (forged or stray), and anomalies that may have changed what
    /// this node did; both go up in every answer, so the channel can taint the run.
    forged: u64,
    anomalies: u64,
    other_runs: u64,
    /// An external vehicle waits for its first pose before it announces itself.
    waiting_since: Instant,
    last_wait_log: Option<Instant>,
}

/// A vehicle or RSU: its machine behind its own ROS 2 node, reading its steps on `sub`,
/// until shutdown.
pub(super) async fn node_task(
    id: NodeId,
    machine: Node,
    sub: ros2_client::Subscription<msgs::Downlink>,
    ends: NodeEnds,
) {
    let mut task = Task {
        id,
        machine,
        ends,
        last_seq: 0,
        last_answer: None,
        last_step: None,
        next_index: 0,
        kin: None,
        forged: 0,
        anomalies: 0,
        other_runs: 0,
        waiting_since: Instant::now(),
        last_wait_log: None,
    };
    task.serve(&sub).await;
    // The subscription, then the publishers, then the node.
    drop(sub);
    drop(task);
}

impl Task {
    /// Announce, then answer steps until shutdown (after its END answer a node stays
    /// until then: dropping a writer right after a write can lose the write).
    async fn serve(&mut self, sub: &ros2_client::Subscription<msgs::Downlink>) {
        let stream = sub.async_stream();
        futures::pin_mut!(stream);
        let mut hello = tokio::time::interval(Duration::from_millis(50));
        let mut shutdown = self.ends.shutdown.clone();
        loop {
            let d = tokio::select! {
                _ = shutdown.changed() => break,
                _ = hello.tick(), if self.last_seq == 0 => {
                    if self.may_announce() {
                        let mut h = wire::hello(&self.ends.run_id, self.id);
                        self.ends.key.seal(&mut h, &self.ends.up.gid());
                        let _ = self.ends.up.async_publish(h).await;
                    }
                    continue;
                }
                item = stream.next() => match item {
                    Some(Ok((d, info))) => match self.accept(d, info.publisher_gid()) {
                        Some(d) => d,
                        None => continue,
                    },
                    Some(Err(e)) => {
                        self.dropped(format_args!("undecodable downlink ({e:?})"));
                        continue;
                    }
                    None => break,
                },
            };
            self.on_step(d).await;
        }
        if self.forged > 0 || self.anomalies > 0 {
            tracing::warn!(
                node = self.id,
                "{} downlinks dropped, {} anomalies in this run",
                self.forged,
                self.anomalies
            );
        }
    }

    /// A downlink dropped: counted, and logged when not too many.
    fn dropped(&mut self, what: std::fmt::Arguments) {
        self.forged += 1;
        if wire::noisy(self.forged) {
            tracing::warn!(node = self.id, "{what}: dropped ({} downlinks dropped so far)", self.forged);
        }
    }

    /// Whether this node may announce itself: an external vehicle only once its
    /// stack's first pose is here (it says what it waits for, every 5 s).
    fn may_announce(&mut self) -> bool {
        let Some(x) = self.ends.external.as_ref().filter(|x| !x.posed()) else { return true };
        if self.last_wait_log.is_none_or(|w| w.elapsed() > Duration::from_secs(5)) {
            if self.waiting_since.elapsed() > x.first_pose_timeout {
                tracing::error!(
                    node = self.id,
                    "no pose on {} ({:?}) within {:.0} s (external.first_pose_timeout_s)",
                    x.topic,
                    x.pose_type,
                    x.first_pose_timeout.as_secs_f64()
                );
            } else {
                tracing::info!(node = self.id, "waiting for the first pose on {} ({:?})", x.topic, x.pose_type);
            }
            self.last_wait_log = Some(Instant::now());
        }
        false
    }

    /// A downlink for this run, from the channel's writer, for this node; else None.
    fn accept(&mut self, mut d: msgs::Downlink, writer: ros2_client::Gid) -> Option<msgs::Downlink> {
        if d.run_id != self.ends.run_id {
            // A step of another run on this domain.
            self.other_runs += 1;
            if self.other_runs == 1 {
                tracing::warn!(node = self.id, "another run ({:?}) is on this ROS_DOMAIN_ID: its messages are ignored; give each run its own domain to keep /clock and /v2x/*/rx apart", d.run_id);
            }
            return None;
        }
        if !self.ends.chan.accepts(self.id, writer) {
            self.dropped(format_args!("downlink from a writer that is not the channel's"));
            return None;
        }
        if d.node != self.id {
            self.dropped(format_args!("downlink for node {} on this node's topic", d.node));
            return None;
        }
        if !self.ends.key.verify(&mut d, &writer) {
            self.dropped(format_args!(
                "downlink step {} without this run's tag (a forger spoofing the channel's writer)",
                d.seq
            ));
            return None;
        }
        Some(d)
    }

    /// A step: answered again if repeated, acted on if it is the next one and whole.
    async fn on_step(&mut self, d: msgs::Downlink) {
        if d.seq == self.last_seq {
            // A repeated step: answer again. Other content under the same seq means one
            // of the two was forged, and this node may have acted on the forgery.
            if self.last_step.as_ref().is_some_and(|l| *l != d) {
                self.anomalies += 1;
                if wire::noisy(self.anomalies) {
                    tracing::error!(
                        node = self.id,
                        "two different steps with seq {}: one of them was forged; the run is tainted ({} anomalies)",
                        d.seq,
                        self.anomalies
                    );
                }
            }
            let counts = self.counts();
            if let Some(a) = &mut self.last_answer {
                (a.forged_downlinks, a.anomalies) = counts;
                self.ends.key.seal(a, &self.ends.up.gid());
                let _ = self.ends.up.async_publish(a.clone()).await;
            }
            return;
        }
        if d.seq != self.last_seq + 1 {
            self.dropped(format_args!("downlink step {} out of order (expected {})", d.seq, self.last_seq + 1));
            return;
        }
        // Every item carries the next delivery index, without a gap: a step that does
        // not continue the node's deliveries exactly is not the channel's.
        let idx = wire::delivery_indices(&d);
        let next = self.next_index;
        if idx.iter().enumerate().any(|(k, &i)| i != next + k as u64) {
            self.dropped(format_args!(
                "step {} with delivery indices {:?}.. (expected from {next})",
                d.seq,
                idx.first()
            ));
            return;
        }
        let Ok(t) = d.stamp.to_sim("v2x_msgs/Downlink", "stamp") else {
            self.dropped(format_args!("step {} with a malformed stamp", d.seq));
            return;
        };
        if self.ends.stall_at.is_some_and(|s| t >= s) {
            return; // injected fault: this node has stopped answering
        }
        self.next_index += idx.len() as u64;
        self.act(&d, t).await;
        self.last_step = Some(d);
    }

    /// The downlinks dropped and the anomalies so far, as an answer carries them.
    fn counts(&self) -> (u32, u32) {
        (self.forged.min(u64::from(u32::MAX)) as u32, self.anomalies.min(u64::from(u32::MAX)) as u32)
    }

    /// Step the machine at `t` with the step's deliveries, answer, and publish its state
    /// samples to `/v2x/<node>/state` if someone listens.
    async fn act(&mut self, d: &msgs::Downlink, t: SimTime) {
        let id = self.id;
        let items = wire::deliveries(d, |why| tracing::warn!(node = id, "{why}"));
        let step_kind = match d.kind {
            kind::START => StepKind::Start,
            kind::END => StepKind::End,
            _ => StepKind::Step,
        };
        if step_kind == StepKind::Start {
            self.ends.started.store(true, Ordering::Relaxed);
        }
        let external = &mut self.ends.external;
        let answer = step_node(&mut self.machine, step_kind, t, items, |node, k, at| {
            if let (Some(x), Some(v)) = (external.as_mut(), node.vehicle_mut()) {
                x.feed(id, v, k, at);
            }
        });
        let (mut a, user_states) =
            wire::answer(&self.ends.run_id, id, d.seq, t, answer.uplinks, answer.ready, &mut self.kin);
        (a.forged_downlinks, a.anomalies) = self.counts();
        self.ends.key.seal(&mut a, &self.ends.up.gid());
        if d.kind == kind::END {
            // Told before the answer goes out: the channel can end the run (and say so
            // in its heartbeat) as soon as it has every answer.
            let _ = self.ends.ended.send(id);
        }
        if !self.ends.drop_every.is_some_and(|n| n > 0 && d.seq % n == 0) {
            let _ = self.ends.up.publish(a.clone());
        }
        self.last_seq = d.seq;
        self.last_answer = Some(a);
        if !user_states.is_empty() {
            let (listeners, topic) = &self.ends.state_topic;
            if listeners.read().is_ok_and(|s| s.contains(topic)) {
                for m in user_states {
                    let _ = self.ends.state_pub.async_publish(m).await;
                }
            }
        }
    }
}
