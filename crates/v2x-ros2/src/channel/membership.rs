//! Membership: every node announces itself (a hello on `/v2x/uplink`) from its own
//! writer, for this run; the channel binds each node to the writer of its first hello
//! and refuses, on `/v2x/membership`, an id outside the scenario, a second process for
//! a bound node, and an announcement after the start. Uplinks are then accepted only
//! from a node's own writer.

use super::liveness::Liveness;
use super::{ChannelSide, UplinkStream};
use crate::wire;
use crate::{Ros2Error, TransportStats};
use futures::StreamExt;
use ros2_client::Gid;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};
use v2x_core::config::PoseType;
use v2x_core::protocol::NodeId;
use v2x_msgs as msgs;

impl ChannelSide {
    /// Wait until every node of the scenario is bound and its process beats. Emulated
    /// nodes have `--start-timeout`; an external vehicle announces itself once its first
    /// pose is there and has `external.first_pose_timeout_s` for it, whichever is the
    /// shorter: the run fails when the first of the two expires with nodes missing.
    pub(super) async fn await_members(
        &mut self,
        up_stream: &mut UplinkStream<'_>,
        live: &Liveness,
        stop: &AtomicBool,
        stats: &mut TransportStats,
    ) -> Result<(), Ros2Error> {
        let n = self.sc.nodes();
        let t0 = Instant::now();
        let first_pose = Duration::from_secs_f64(self.sc.external.first_pose_timeout_s);
        let (emulated_by, external_by) = (t0 + self.opts.start_timeout, t0 + first_pose);
        loop {
            if let Some(e) = self.conflict.take() {
                return Err(e);
            }
            let missing: Vec<NodeId> =
                (0..n).filter(|&i| self.peers[i as usize].gid.is_none() || !self.node_alive(live, i)).collect();
            if missing.is_empty() {
                return Ok(());
            }
            let now = Instant::now();
            let stopped = stop.load(Ordering::Relaxed);
            let externals: Vec<NodeId> = missing.iter().copied().filter(|&i| self.sc.is_external(i)).collect();
            if !stopped && !externals.is_empty() && now >= external_by {
                return Err(self.no_first_pose(&externals));
            }
            if stopped || (externals.len() < missing.len() && now >= emulated_by) {
                return Err(Ros2Error::Startup {
                    run_id: self.run_id.clone(),
                    missing: wire::name_list(&self.sc, missing),
                    timeout_s: now.duration_since(t0).as_secs_f64().min(self.opts.start_timeout.as_secs_f64()),
                });
            }
            let next = if externals.is_empty() { emulated_by } else { emulated_by.min(external_by) };
            let left = next.saturating_duration_since(now).min(Duration::from_millis(100));
            match tokio::time::timeout(left, up_stream.next()).await {
                Ok(Some(Ok((mut m, info)))) => self.hello(&mut m, info.publisher_gid(), false, stats).await,
                Ok(Some(Err(_))) => stats.malformed += 1,
                Ok(None) => return Ok(()),
                Err(_) => {}
            }
        }
    }

    /// Every node missing is an external vehicle: their stacks sent no first pose.
    fn no_first_pose(&self, missing: &[NodeId]) -> Ros2Error {
        let vehicles: Vec<String> = missing
            .iter()
            .map(|&i| {
                let e = &self.sc.external.vehicles[(i - self.sc.emulated) as usize];
                let ty = match e.pose_type {
                    PoseType::Odometry => "nav_msgs/msg/Odometry",
                    PoseType::PoseStamped => "geometry_msgs/msg/PoseStamped",
                };
                format!("{} (on {}, {ty})", e.id, e.pose_topic())
            })
            .collect();
        Ros2Error::NoFirstPose {
            run_id: self.run_id.clone(),
            vehicles: vehicles.join(", "),
            timeout_s: self.sc.external.first_pose_timeout_s,
        }
    }

    /// A hello (or a late one, once running): bind the node to the hello's writer, or
    /// refuse it on `/v2x/membership` saying why. A hello without this run's tag is
    /// dropped and counted (its sender could not read a refusal it cannot verify); two
    /// tagged hellos for one node from different writers are a conflict that ends the
    /// run, tainted, naming both (`self.conflict`).
    pub(super) async fn hello(&mut self, m: &mut msgs::Uplink, gid: Gid, running: bool, stats: &mut TransportStats) {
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
        if !self.key.verify(m, &gid) {
            stats.unauthenticated += 1;
            if wire::noisy(stats.unauthenticated) {
                tracing::warn!(
                    run = %self.run_id,
                    "announcement of node {} from writer {} dropped: not tagged with this run's secret ({} unauthenticated messages so far)",
                    m.node,
                    wire::gid_hex(&gid),
                    stats.unauthenticated
                );
            }
            return;
        }
        let n = self.sc.nodes();
        let reason = match self.peers.get(m.node as usize) {
            None => Some(format!(
                "node id {} is not in this scenario ({} vehicles, {} RSUs: ids 0..{})",
                m.node,
                self.sc.vehicles,
                self.sc.rsus,
                n.saturating_sub(1)
            )),
            Some(p) if p.expected.is_some_and(|e| e != gid) => {
                stats.foreign_writer += 1;
                None
            }
            Some(p) => match p.gid {
                Some(g) if g == gid => None,
                Some(g) => {
                    // Both hold the run's secret: no first come, first served.
                    stats.membership_conflicts += 1;
                    let e = Ros2Error::Conflict {
                        run_id: self.run_id.clone(),
                        node: p.name.clone(),
                        first: wire::gid_hex(&g),
                        second: wire::gid_hex(&gid),
                    };
                    tracing::error!("{e}");
                    self.conflict.get_or_insert(e);
                    Some(format!(
                        "{} is already hosted by another process that holds the run secret (writer {}): a conflict, the run ends tainted",
                        p.name,
                        wire::gid_hex(&g)
                    ))
                }
                None if running => Some(format!("{} announced itself after the run started", p.name)),
                None => None,
            },
        };
        match reason {
            Some(reason) => {
                stats.refused += 1;
                tracing::warn!(run = %self.run_id, "announcement refused: {reason}");
                let mut msg = msgs::Membership {
                    run_id: self.run_id.clone(),
                    node: m.node,
                    writer: gid.as_bytes()[..16].to_vec(),
                    reason,
                    auth: vec![],
                };
                self.key.seal(&mut msg, &self.ends.membership_pub.gid());
                let _ = self.ends.membership_pub.async_publish(msg).await;
            }
            None => {
                if let Some(p) = self.peers.get_mut(m.node as usize) {
                    if p.gid.is_none() && p.expected.is_none_or(|e| e == gid) {
                        p.gid = Some(gid);
                    }
                }
            }
        }
    }

    /// The node id of an uplink if it comes from that node's own writer, for this run.
    pub(super) fn accept_writer(&self, m: &mut msgs::Uplink, gid: Gid, stats: &mut TransportStats) -> Option<NodeId> {
        let Some(p) = self.peers.get(m.node as usize) else {
            stats.unknown_node += 1;
            if wire::noisy(stats.unknown_node) {
                tracing::warn!("uplink from unknown node id {} dropped ({} so far)", m.node, stats.unknown_node);
            }
            return None;
        };
        if p.gid != Some(gid) {
            if m.run_id != self.run_id {
                stats.other_run += 1;
                return None;
            }
            stats.foreign_writer += 1;
            if wire::noisy(stats.foreign_writer) {
                tracing::warn!(
                    "uplink claiming to be {} from a foreign writer dropped ({} so far)",
                    p.name,
                    stats.foreign_writer
                );
            }
            return None;
        }
        if m.run_id != self.run_id {
            stats.other_run += 1;
            return None;
        }
        if !self.key.verify(m, &gid) {
            // The node's own writer, without the tag: a forger spoofing its GID.
            stats.unauthenticated += 1;
            if wire::noisy(stats.unauthenticated) {
                tracing::warn!(
                    "uplink claiming to be {} without this run's tag dropped ({} unauthenticated messages so far)",
                    p.name,
                    stats.unauthenticated
                );
            }
            return None;
        }
        Some(m.node)
    }
}
