//! External vehicles on the ROS 2 transport: a real stack's pose topic and its
//! `/v2x/<id>/tx` payloads, read into a bounded feed that the vehicle's node task
//! applies at its poll instants.
//!
//! Readers are best effort (they match reliable and best-effort writers alike) and
//! volatile. Everything read is untrusted, and checked when it arrives:
//! - each topic has one writer, the first whose sample decodes; a second writer's
//!   samples are refused, counted, and the writer is named once;
//! - a pose must carry the vehicle's `frame_id` (the configured one, or the first pose's),
//!   a stamp not before the last pose accepted, finite numbers, a position inside the
//!   area, a speed within `external.max_speed_mps`, and lie within
//!   `max_speed_mps`·Δstamp + `external.max_jump_m` of the last pose accepted;
//! - a payload must decode, fit `external.max_payload_bytes` and the queue.
//!
//! What is refused is counted per [`Refusal`] and handed to the vehicle at its next
//! poll instant as an [`ExternalInput::Refused`]: it goes into the run's record and
//! `summary.json`, and a replay counts it again. Each episode of refusals (a run of
//! them for one reason, ended by a sample accepted) is logged once.

use crate::dds::DdsError;
use futures::StreamExt;
use ros2_client::qos::{Durability, History};
use ros2_client::{Gid, MessageTypeName, Name, QosProfile};
use serde::Serialize;
use std::collections::VecDeque;
use std::sync::{Arc, Mutex};
use v2x_core::config::{ExternalVehicle, PoseType, MAX_AIR_BYTES};
use v2x_core::metrics::RefusedCounts;
use v2x_core::protocol::{ExternalInput, Payload, Refusal};
use v2x_core::scenario::Scenario;
use v2x_msgs as msgs;

/// Largest magnitude accepted for a position [m] or a velocity [m/s] after the
/// transform (as the record accepts).
pub const MAX_ABS: f64 = 1e7;

/// Foreign writers named per feed, at most [writers].
const MAX_NAMED: usize = 16;

/// Counters of one external vehicle's feed (in `transport.json`): every sample read,
/// where `summary.json` counts what reached a poll instant.
#[derive(Debug, Clone, Default, Serialize)]
pub struct FeedStats {
    /// The vehicle.
    pub vehicle: String,
    /// Its pose topic.
    pub pose_topic: String,
    /// Pose samples read [samples].
    pub poses_read: u64,
    /// Pose samples superseded by a newer one before a poll instant [samples].
    pub poses_superseded: u64,
    /// Payloads read from `/v2x/<id>/tx` [payloads].
    pub payloads_read: u64,
    /// Samples refused, per reason [samples].
    pub refused: RefusedCounts,
    /// Episodes of refusals: runs of refused samples of one reason, each logged once
    /// [episodes].
    pub refusal_episodes: u64,
    /// The writer that owns the pose topic (GID, hex), once one has published.
    pub pose_writer: Option<String>,
    /// The writer that owns `/v2x/<id>/tx`.
    pub payload_writer: Option<String>,
    /// Other writers whose samples were refused (GIDs, hex; the first 16).
    pub foreign_writers: Vec<String>,
}

/// One pose sample as read, in area coordinates, before the checks.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// Its `header.frame_id`.
    pub frame_id: String,
    /// Its `header.stamp` [s].
    pub stamp_s: f64,
    /// Position [m].
    pub x_m: f64,
    /// Position [m].
    pub y_m: f64,
    /// Velocity [m/s], if the message carries one (Odometry).
    pub v_mps: Option<(f64, f64)>,
}

/// The checks of a vehicle's poses, and what they remember of the last pose accepted.
#[derive(Debug, Clone)]
pub struct PoseGate {
    limit_m: f64,
    max_speed_mps: f64,
    max_jump_m: f64,
    frame: Option<String>,
    /// Stamp [s] and position [m] of the last pose accepted.
    last: Option<(f64, f64, f64)>,
}

impl PoseGate {
    /// The checks of external vehicle `v` in `sc`.
    pub fn new(sc: &Scenario, v: &ExternalVehicle) -> PoseGate {
        PoseGate {
            limit_m: sc.position_limit_m(),
            max_speed_mps: sc.external.max_speed_mps,
            max_jump_m: sc.external.max_jump_m,
            frame: v.frame_id.clone(),
            last: None,
        }
    }

    /// The pose input of a sample, or why it is refused. Accepted, it becomes the
    /// reference of the next sample's checks (and a PoseStamped's velocity).
    pub fn admit(&mut self, s: &Sample) -> Result<ExternalInput, (Refusal, String)> {
        let (vx, vy) = s.v_mps.unwrap_or((0.0, 0.0));
        if ![s.x_m, s.y_m, vx, vy].iter().all(|v| v.is_finite() && v.abs() <= MAX_ABS) || !s.stamp_s.is_finite() {
            let why = format!("a non-finite number, or beyond ±{MAX_ABS} m (m/s) in the area frame");
            return Err((Refusal::PoseMalformed, why));
        }
        if let Some(f) = self.frame.as_ref().filter(|f| **f != s.frame_id) {
            let why = format!(
                "frame_id {:?}, where the vehicle's frame is {f:?} (vehicles.external[].frame_id, or the first pose's)",
                s.frame_id
            );
            return Err((Refusal::PoseFrame, why));
        }
        if let Some((t0, ..)) = self.last.filter(|l| s.stamp_s < l.0) {
            let why = format!("stamped {:.9} s, before the last pose accepted ({t0:.9} s)", s.stamp_s);
            return Err((Refusal::PoseStamp, why));
        }
        let r = s.x_m.hypot(s.y_m);
        if r > self.limit_m {
            let why = format!("at ({:.1}, {:.1}) m, {r:.1} m from the centre: outside the area", s.x_m, s.y_m);
            return Err((Refusal::PoseImplausible, why));
        }
        let speed = vx.hypot(vy);
        if speed > self.max_speed_mps {
            let why = format!("speed {speed:.1} m/s over external.max_speed_mps = {}", self.max_speed_mps);
            return Err((Refusal::PoseImplausible, why));
        }
        let mut v = (vx, vy);
        if let Some((t0, x0, y0)) = self.last {
            let (dt, d) = (s.stamp_s - t0, (s.x_m - x0).hypot(s.y_m - y0));
            let allowed = self.max_speed_mps * dt + self.max_jump_m;
            if d > allowed {
                let why = format!(
                    "{d:.1} m from the last pose accepted in {dt:.3} s of stamps: more than external.max_speed_mps·Δt + external.max_jump_m = {allowed:.1} m"
                );
                return Err((Refusal::PoseImplausible, why));
            }
            // A PoseStamped's velocity from the previous pose; a correction is not a
            // speed: capped at max_speed_mps.
            if s.v_mps.is_none() && dt > 0.0 && dt < 10.0 {
                let scale = (self.max_speed_mps * dt / d.max(f64::MIN_POSITIVE)).min(1.0);
                v = ((s.x_m - x0) / dt * scale, (s.y_m - y0) / dt * scale);
            }
        }
        self.frame.get_or_insert_with(|| s.frame_id.clone());
        self.last = Some((s.stamp_s, s.x_m, s.y_m));
        Ok(ExternalInput::Pose { x_m: s.x_m, y_m: s.y_m, vx_mps: v.0, vy_mps: v.1 })
    }
}

/// What the stack has said since the node last looked.
#[derive(Debug)]
pub(super) struct Feed {
    /// The newest pose in area coordinates, not yet applied.
    pub fresh: Option<ExternalInput>,
    /// Whether any pose has arrived.
    pub posed: bool,
    /// Payloads not yet applied (bounded).
    pub payloads: VecDeque<ExternalInput>,
    /// Samples refused since the node last looked, per reason (wire-code order).
    pub refused: [u32; Refusal::ALL.len()],
    /// Counters.
    pub stats: FeedStats,
    gate: PoseGate,
    pose_owner: Option<Gid>,
    payload_owner: Option<Gid>,
    /// The writer that owns `/v2x/<id>/udp/tx`.
    udp_owner: Option<Gid>,
    /// The vehicle's node id and the last pose accepted (x, y, vx, vy) [m, m/s], for the
    /// GeoNetworking header of what its stack sends on `/udp/tx`.
    node: u32,
    last_pose: Option<(f64, f64, f64, f64)>,
    /// `udp_msgs` packets carry the BTP header.
    btp_header: bool,
    /// The WGS84 projection of the area.
    geo: v2x_etsi::geo::GeoOrigin,
    /// Reasons whose episode is under way (logged at its start).
    episode: [bool; Refusal::ALL.len()],
}

/// A feed shared by the reader task and the node task.
pub(super) type SharedFeed = Arc<Mutex<Feed>>;

impl Feed {
    fn new(sc: &Scenario, v: &ExternalVehicle) -> Feed {
        Feed {
            fresh: None,
            posed: false,
            payloads: VecDeque::new(),
            refused: [0; Refusal::ALL.len()],
            stats: FeedStats { vehicle: v.id.clone(), pose_topic: v.pose_topic(), ..FeedStats::default() },
            gate: PoseGate::new(sc, v),
            pose_owner: None,
            payload_owner: None,
            udp_owner: None,
            node: sc.emulated + sc.external.vehicles.iter().position(|e| e.id == v.id).unwrap_or(0) as u32,
            last_pose: None,
            btp_header: sc.external.udp_btp_header,
            geo: sc.geo,
            episode: [false; Refusal::ALL.len()],
        }
    }

    /// Count a refused sample; the first of an episode is logged.
    fn refuse(&mut self, reason: Refusal, why: &str) {
        let k = reason.code() as usize;
        self.refused[k] = self.refused[k].saturating_add(1);
        *self.stats.refused.get_mut(reason) += 1;
        if !self.episode[k] {
            self.episode[k] = true;
            self.stats.refusal_episodes += 1;
            let what = if reason.is_pose() { format!("pose on {}", self.stats.pose_topic) } else { "payload".into() };
            tracing::warn!(
                vehicle = %self.stats.vehicle,
                "{what} refused ({}): {why}; more of this kind are counted, not logged, until one is accepted",
                reason.name()
            );
        }
    }

    /// A sample was accepted: the episodes of its kind end.
    fn accepted(&mut self, pose: bool) {
        for r in Refusal::ALL.into_iter().filter(|r| r.is_pose() == pose) {
            self.episode[r.code() as usize] = false;
        }
    }

    /// Whether `gid` may write the pose topic (`pose`) or the payload topic: the first
    /// writer owns it; another is refused, and named the first time.
    fn owns(&mut self, gid: Gid, pose: bool) -> bool {
        let owner = if pose { &mut self.pose_owner } else { &mut self.payload_owner };
        let first = *owner.get_or_insert(gid);
        if first == gid {
            let named = if pose { &mut self.stats.pose_writer } else { &mut self.stats.payload_writer };
            named.get_or_insert_with(|| crate::wire::gid_hex(&gid));
            return true;
        }
        let hex = crate::wire::gid_hex(&gid);
        let topic = if pose { self.stats.pose_topic.clone() } else { format!("/v2x/{}/tx", self.stats.vehicle) };
        let reason = if pose { Refusal::PoseWriter } else { Refusal::PayloadWriter };
        if !self.stats.foreign_writers.contains(&hex) && self.stats.foreign_writers.len() < MAX_NAMED {
            tracing::warn!(
                vehicle = %self.stats.vehicle,
                "a second writer {hex} on {topic} refused: the topic's writer is {} (the first to publish); its samples are counted in refused.{}",
                crate::wire::gid_hex(&first),
                reason.name()
            );
            self.stats.foreign_writers.push(hex);
        }
        *self.stats.refused.get_mut(reason) += 1;
        let k = reason.code() as usize;
        self.refused[k] = self.refused[k].saturating_add(1);
        false
    }

    /// A pose sample from writer `gid`.
    fn pose(&mut self, gid: Gid, sample: Option<Sample>) {
        self.stats.poses_read += 1;
        if !self.owns(gid, true) {
            return;
        }
        let Some(sample) = sample else {
            return self.refuse(Refusal::PoseMalformed, "the sample does not decode");
        };
        match self.gate.admit(&sample) {
            Ok(p) => {
                if let ExternalInput::Pose { x_m, y_m, vx_mps, vy_mps } = p {
                    self.last_pose = Some((x_m, y_m, vx_mps, vy_mps));
                }
                if self.fresh.replace(p).is_some() {
                    self.stats.poses_superseded += 1;
                }
                self.posed = true;
                self.accepted(true);
            }
            Err((reason, why)) => self.refuse(reason, &why),
        }
    }

    /// A payload sample from writer `gid` (or why it does not decode).
    fn payload(&mut self, gid: Gid, m: Result<msgs::Payload, String>, max_payload_bytes: u32, max_queued: usize) {
        self.stats.payloads_read += 1;
        if !self.owns(gid, false) {
            return;
        }
        self.enqueue(m, max_payload_bytes, max_queued);
    }

    /// Queue a payload for the next poll instant, or refuse it.
    fn enqueue(&mut self, m: Result<msgs::Payload, String>, max_payload_bytes: u32, max_queued: usize) {
        match m.and_then(|m| payload_input(&m, max_payload_bytes).map_err(|e| e.0)) {
            Ok(p) if self.payloads.len() < max_queued => {
                self.payloads.push_back(p);
                self.accepted(false);
            }
            Ok(_) => self.refuse(
                Refusal::PayloadOverflow,
                &format!("more than {max_queued} arrived between two poll instants (external.max_queued_payloads)"),
            ),
            Err(why) => self.refuse(Refusal::PayloadRefused, &why),
        }
    }

    /// A `udp_msgs/UdpPacket` from writer `gid` on `/v2x/<id>/udp/tx`: its ETSI message
    /// (with or without its BTP header, `external.udp_btp_header`) goes out as a payload
    /// in a GeoNetworking single-hop broadcast from the vehicle's last pose.
    fn udp(&mut self, gid: Gid, m: Result<msgs::UdpPacket, String>, max_payload_bytes: u32, max_queued: usize) {
        let owner = *self.udp_owner.get_or_insert(gid);
        if owner != gid {
            self.stats.payloads_read += 1;
            return self.refuse(
                Refusal::PayloadWriter,
                &format!("a second writer {} on /v2x/{}/udp/tx", crate::wire::gid_hex(&gid), self.stats.vehicle),
            );
        }
        let packet = m.and_then(|m| self.gn_packet(&m.data, m.header.stamp));
        match packet {
            Ok(bytes) => {
                let size_on_air_bytes = bytes.len() as u32 + v2x_etsi::air::MAC_OVERHEAD_BYTES;
                // Counted and bounded as the payloads of /tx, in the same queue.
                self.stats.payloads_read += 1;
                self.enqueue(Ok(msgs::Payload { data: bytes, size_on_air_bytes }), max_payload_bytes, max_queued);
            }
            Err(why) => {
                self.stats.payloads_read += 1;
                self.refuse(Refusal::PayloadRefused, &why);
            }
        }
    }

    /// The GeoNetworking packet of a stack's ETSI message.
    fn gn_packet(&self, data: &[u8], stamp: msgs::Time) -> Result<Vec<u8>, String> {
        let (port, pdu) = if self.btp_header {
            if data.len() < 5 {
                return Err(format!("a udp_msgs packet of {} bytes: a BTP header and a message expected (external.udp_btp_header = true)", data.len()));
            }
            (u16::from_be_bytes([data[0], data[1]]), &data[4..])
        } else {
            let port = v2x_etsi::gn::port_of(data).ok_or_else(|| {
                format!(
                    "message id {:?}: not a CAM (2), DENM (1) or CPM (14), so no BTP port (send the BTP header: external.udp_btp_header = true)",
                    data.get(1)
                )
            })?;
            (port, data)
        };
        let Some((x, y, vx, vy)) = self.last_pose else {
            return Err(
                "a udp_msgs packet before the vehicle's first pose: no position for its GeoNetworking header".into()
            );
        };
        let (lat_deg, lon_deg) = self.geo.to_wgs84(x, y);
        let t_ms = u64::from(stamp.sec.max(0) as u32) * 1000 + u64::from(stamp.nanosec / 1_000_000);
        let source = v2x_etsi::gn::Position {
            node: self.node,
            rsu: false,
            t_ms,
            lat_deg,
            lon_deg,
            speed_mps: vx.hypot(vy),
            heading_deg: v2x_etsi::geo::heading_from_north_deg(vy.atan2(vx)),
        };
        v2x_etsi::gn::packet(&source, v2x_etsi::gn::Routing::SingleHop, port, pdu).map_err(|e| e.to_string())
    }

    /// The refusals since the node last looked, as inputs (in reason order).
    pub(super) fn take_refused(&mut self) -> Vec<ExternalInput> {
        let out = Refusal::ALL
            .into_iter()
            .zip(self.refused)
            .filter(|(_, n)| *n > 0)
            .map(|(reason, samples)| ExternalInput::Refused { reason, samples })
            .collect();
        self.refused = [0; Refusal::ALL.len()];
        out
    }
}

/// Yaw [rad] of a quaternion (rotation about z), counter-clockwise from +x.
pub fn yaw_of(q: &msgs::Quaternion) -> f64 {
    (2.0 * (q.w * q.z + q.x * q.y)).atan2(1.0 - 2.0 * (q.y * q.y + q.z * q.z))
}

fn rotate(yaw: f64, x: f64, y: f64) -> (f64, f64) {
    let (s, c) = yaw.sin_cos();
    (c * x - s * y, s * x + c * y)
}

/// A position in the stack's map frame, in area coordinates: area = R(yaw)·map + offset.
pub fn to_area(v: &ExternalVehicle, x: f64, y: f64) -> (f64, f64) {
    let (ax, ay) = rotate(v.yaw_rad, x, y);
    (ax + v.offset_x_m, ay + v.offset_y_m)
}

/// An Odometry sample, before the checks: position through the transform, the twist
/// (in the body frame, REP 105) rotated by the body's yaw, then by the transform's.
pub fn odometry_sample(v: &ExternalVehicle, m: &msgs::Odometry) -> Sample {
    let p = &m.pose.pose;
    let lin = &m.twist.twist.linear;
    let (x_m, y_m) = to_area(v, p.position.x, p.position.y);
    let (mx, my) = rotate(yaw_of(&p.orientation), lin.x, lin.y);
    Sample {
        frame_id: m.header.frame_id.clone(),
        stamp_s: stamp_s(m.header.stamp),
        x_m,
        y_m,
        v_mps: Some(rotate(v.yaw_rad, mx, my)),
    }
}

/// A PoseStamped sample, before the checks (its velocity comes from the previous pose
/// accepted: [`PoseGate::admit`]).
pub fn pose_stamped_sample(v: &ExternalVehicle, m: &msgs::PoseStamped) -> Sample {
    let (x_m, y_m) = to_area(v, m.pose.position.x, m.pose.position.y);
    Sample { frame_id: m.header.frame_id.clone(), stamp_s: stamp_s(m.header.stamp), x_m, y_m, v_mps: None }
}

fn stamp_s(t: msgs::Time) -> f64 {
    f64::from(t.sec) + f64::from(t.nanosec) * 1e-9
}

/// Why a payload sample on `/v2x/<id>/tx` is refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct PayloadRefused(pub String);

/// A payload sample as an input, or why it is refused.
pub fn payload_input(m: &msgs::Payload, max_payload_bytes: u32) -> Result<ExternalInput, PayloadRefused> {
    let n = m.data.len();
    if n == 0 || n > max_payload_bytes as usize {
        return Err(PayloadRefused(format!(
            "payload of {n} bytes: allowed range is [1, {max_payload_bytes}] (external.max_payload_bytes)"
        )));
    }
    let air = if m.size_on_air_bytes == 0 { n as u32 } else { m.size_on_air_bytes };
    if (air as usize) < n || air > MAX_AIR_BYTES {
        return Err(PayloadRefused(format!(
            "size_on_air_bytes = {}: allowed range is 0 (the data's size) or [{n}, {MAX_AIR_BYTES}]",
            m.size_on_air_bytes
        )));
    }
    let data: Payload = m.data.as_slice().into();
    Ok(ExternalInput::Payload { data, air_bytes: air })
}

/// Best-effort, volatile reader QoS: matches reliable and best-effort writers.
fn qos_reader(depth: usize) -> QosProfile {
    QosProfile::default()
        .reliability_best_effort()
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth })
}

fn topic(
    node: &ros2_client::Node,
    full: &str,
    pkg: &str,
    ty: &str,
    qos: &QosProfile,
) -> Result<rustdds::Topic, DdsError> {
    let (ns, base) = full.rsplit_once('/').ok_or_else(|| DdsError::Entity(format!("bad topic name {full}")))?;
    let ns = if ns.is_empty() { "/" } else { ns };
    let name = Name::new(ns, base).map_err(|e| DdsError::Entity(format!("topic {full}: {e:?}")))?;
    node.create_topic(&name, MessageTypeName::new(pkg, ty), qos)
        .map_err(|e| DdsError::Entity(format!("topic {full}: {e:?}")))
}

/// Subscribe external vehicle `k`'s pose topic, `/v2x/<id>/tx` and `/v2x/<id>/udp/tx`
/// on its own node, and
/// spawn the task that fills its feed until `shutdown`.
pub(super) fn start_feed(
    node: &mut ros2_client::Node,
    sc: &Scenario,
    k: usize,
    shutdown: tokio::sync::watch::Receiver<bool>,
) -> Result<(SharedFeed, tokio::task::JoinHandle<()>), DdsError> {
    let v = &sc.external.vehicles[k];
    let feed: SharedFeed = Arc::new(Mutex::new(Feed::new(sc, v)));
    let limits = (sc.external.max_payload_bytes, sc.external.max_queued_payloads);
    let pose_topic = v.pose_topic();
    let (pkg, ty) = match v.pose_type {
        PoseType::Odometry => (msgs::Odometry::PACKAGE, msgs::Odometry::NAME),
        PoseType::PoseStamped => (msgs::PoseStamped::PACKAGE, msgs::PoseStamped::NAME),
    };
    let pt = topic(node, &pose_topic, pkg, ty, &qos_reader(16))?;
    let tx_name = format!("/v2x/{}/tx", v.id);
    let tt = topic(node, &tx_name, msgs::Payload::PACKAGE, msgs::Payload::NAME, &qos_reader(limits.1.max(16) * 2))?;
    let tx_sub = node
        .create_subscription::<msgs::Payload>(&tt, None)
        .map_err(|e| DdsError::Entity(format!("{tx_name}: {e:?}")))?;
    let udp_name = crate::wire::udp_tx_topic(&v.id);
    let ut =
        topic(node, &udp_name, msgs::UdpPacket::PACKAGE, msgs::UdpPacket::NAME, &qos_reader(limits.1.max(16) * 2))?;
    let udp_sub = node
        .create_subscription::<msgs::UdpPacket>(&ut, None)
        .map_err(|e| DdsError::Entity(format!("{udp_name}: {e:?}")))?;
    let subs = (tx_sub, udp_sub);
    let sub_err = |e| DdsError::Entity(format!("{pose_topic}: {e:?}"));
    let v = v.clone();
    let task = match v.pose_type {
        PoseType::Odometry => {
            let sub = node.create_subscription::<msgs::Odometry>(&pt, None).map_err(sub_err)?;
            tokio::spawn(feed_task(feed.clone(), sub, subs, limits, shutdown, move |m| odometry_sample(&v, &m)))
        }
        PoseType::PoseStamped => {
            let sub = node.create_subscription::<msgs::PoseStamped>(&pt, None).map_err(sub_err)?;
            tokio::spawn(feed_task(feed.clone(), sub, subs, limits, shutdown, move |m| pose_stamped_sample(&v, &m)))
        }
    };
    Ok((feed, task))
}

async fn feed_task<M>(
    feed: SharedFeed,
    pose_sub: ros2_client::Subscription<M>,
    (tx_sub, udp_sub): (ros2_client::Subscription<msgs::Payload>, ros2_client::Subscription<msgs::UdpPacket>),
    (max_payload_bytes, max_queued): (u32, usize),
    mut shutdown: tokio::sync::watch::Receiver<bool>,
    convert: impl Fn(M) -> Sample + Send + 'static,
) where
    M: 'static + serde::de::DeserializeOwned + Send,
{
    let poses = pose_sub.async_stream();
    futures::pin_mut!(poses);
    let payloads = tx_sub.async_stream();
    futures::pin_mut!(payloads);
    let udp = udp_sub.async_stream();
    futures::pin_mut!(udp);
    loop {
        tokio::select! {
            _ = shutdown.changed() => break,
            item = poses.next() => {
                let Some(item) = item else { break };
                let Ok(mut f) = feed.lock() else { break };
                match item {
                    Ok((m, info)) => f.pose(info.publisher_gid(), Some(convert(m))),
                    // Which writer sent an undecodable sample is not known: counted as
                    // the owner's (the feed's only writer, when there is one).
                    Err(_) => {
                        if let Some(owner) = f.pose_owner {
                            f.pose(owner, None);
                        } else {
                            f.stats.poses_read += 1;
                            f.refuse(Refusal::PoseMalformed, "the sample does not decode");
                        }
                    }
                }
            }
            item = payloads.next() => {
                let Some(item) = item else { break };
                let Ok(mut f) = feed.lock() else { break };
                match item {
                    Ok((m, info)) => f.payload(info.publisher_gid(), Ok(m), max_payload_bytes, max_queued),
                    Err(e) => {
                        f.stats.payloads_read += 1;
                        f.refuse(Refusal::PayloadRefused, &format!("undecodable: {e:?}"));
                    }
                }
            }
            item = udp.next() => {
                let Some(item) = item else { break };
                let Ok(mut f) = feed.lock() else { break };
                match item {
                    Ok((m, info)) => f.udp(info.publisher_gid(), Ok(m), max_payload_bytes, max_queued),
                    Err(e) => {
                        f.stats.payloads_read += 1;
                        f.refuse(Refusal::PayloadRefused, &format!("undecodable udp_msgs packet: {e:?}"));
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use v2x_core::config::Config;

    fn vehicle(yaw: f64, ox: f64, oy: f64) -> ExternalVehicle {
        ExternalVehicle {
            id: "ego".into(),
            pose_topic: None,
            pose_type: PoseType::Odometry,
            offset_x_m: ox,
            offset_y_m: oy,
            yaw_rad: yaw,
            frame_id: None,
            sumo_id: None,
        }
    }

    fn scenario(frame: Option<&str>) -> Scenario {
        let frame = frame.map_or(String::new(), |f| format!("frame_id = \"{f}\"\n"));
        let text = format!("[area]\nradius_m = 250.0\n[[vehicles.external]]\nid = \"ego\"\n{frame}");
        Scenario::new(&Config::from_toml_str(&text, "t").unwrap()).unwrap()
    }

    fn quat(yaw: f64) -> msgs::Quaternion {
        msgs::Quaternion { x: 0.0, y: 0.0, z: (yaw / 2.0).sin(), w: (yaw / 2.0).cos() }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-9
    }

    fn sample(frame: &str, stamp_s: f64, x_m: f64, v_mps: Option<(f64, f64)>) -> Sample {
        Sample { frame_id: frame.into(), stamp_s, x_m, y_m: 0.0, v_mps }
    }

    #[test]
    fn odometry_twist_is_rotated_by_body_then_map_yaw() {
        let v = vehicle(std::f64::consts::FRAC_PI_2, 10.0, -5.0);
        let mut m = msgs::Odometry::default();
        m.header.frame_id = "map".into();
        m.header.stamp = msgs::Time { sec: 3, nanosec: 250_000_000 };
        m.pose.pose.position.x = 1.0;
        m.pose.pose.position.y = 2.0;
        // Body heading +y in the map frame, driving forward at 3 m/s.
        m.pose.pose.orientation = quat(std::f64::consts::FRAC_PI_2);
        m.twist.twist.linear.x = 3.0;
        let s = odometry_sample(&v, &m);
        // Map (1, 2) rotated by +90°: (-2, 1), then offset.
        assert!(close(s.x_m, 8.0) && close(s.y_m, -4.0), "{s:?}");
        // Forward along map +y, then +90°: area −x.
        let (vx, vy) = s.v_mps.unwrap();
        assert!(close(vx, -3.0) && close(vy, 0.0), "{vx} {vy}");
        assert!(close(s.stamp_s, 3.25) && s.frame_id == "map");
    }

    #[test]
    fn identity_transform_and_yaw() {
        assert!(close(yaw_of(&quat(0.7)), 0.7));
        assert!(close(yaw_of(&quat(-2.5)), -2.5));
        let v = vehicle(0.0, 0.0, 0.0);
        assert_eq!(to_area(&v, 3.5, -1.25), (3.5, -1.25));
    }

    #[test]
    fn pose_stamped_velocity_from_stamps_capped_at_the_speed_limit() {
        let sc = scenario(None);
        let mut g = PoseGate::new(&sc, &sc.external.vehicles[0]);
        let p0 = g.admit(&sample("map", 1.0, 10.0, None)).unwrap();
        assert_eq!(p0, ExternalInput::Pose { x_m: 10.0, y_m: 0.0, vx_mps: 0.0, vy_mps: 0.0 });
        let Ok(ExternalInput::Pose { vx_mps, .. }) = g.admit(&sample("map", 1.5, 12.0, None)) else { panic!() };
        assert!(close(vx_mps, 4.0));
        // A 5 m correction in 10 ms is within max_jump_m, but not a speed of 500 m/s.
        let Ok(ExternalInput::Pose { vx_mps, .. }) = g.admit(&sample("map", 1.51, 17.0, None)) else { panic!() };
        assert!(close(vx_mps, 70.0), "{vx_mps}");
    }

    #[test]
    fn frames_stamps_area_speed_and_jumps_are_checked() {
        let sc = scenario(Some("map"));
        let mut g = PoseGate::new(&sc, &sc.external.vehicles[0]);
        let why = |r: Result<ExternalInput, (Refusal, String)>| r.unwrap_err();
        assert_eq!(why(g.admit(&sample("odom", 1.0, 0.0, None))).0, Refusal::PoseFrame);
        g.admit(&sample("map", 1.0, 0.0, Some((10.0, 0.0)))).unwrap();
        assert_eq!(why(g.admit(&sample("map", 0.9, 1.0, None))).0, Refusal::PoseStamp);
        let (r, msg) = why(g.admit(&sample("map", 2.0, 10_000.0, None)));
        assert!(r == Refusal::PoseImplausible && msg.contains("outside the area"), "{msg}");
        let (r, msg) = why(g.admit(&sample("map", 2.0, 1.0, Some((71.0, 0.0)))));
        assert!(r == Refusal::PoseImplausible && msg.contains("max_speed_mps"), "{msg}");
        // 1 s of stamps allows 70 m + 10 m.
        let (r, msg) = why(g.admit(&sample("map", 2.0, 81.0, None)));
        assert!(r == Refusal::PoseImplausible && msg.contains("max_jump_m"), "{msg}");
        g.admit(&sample("map", 2.0, 79.0, None)).unwrap();
        assert_eq!(why(g.admit(&sample("map", 3.0, f64::NAN, None))).0, Refusal::PoseMalformed);
        assert_eq!(why(g.admit(&sample("map", 3.0, 2e7, None))).0, Refusal::PoseMalformed);
    }

    #[test]
    fn without_a_configured_frame_the_first_pose_sets_it() {
        let sc = scenario(None);
        let mut g = PoseGate::new(&sc, &sc.external.vehicles[0]);
        g.admit(&sample("odom", 1.0, 0.0, None)).unwrap();
        assert_eq!(g.admit(&sample("map", 1.1, 0.0, None)).unwrap_err().0, Refusal::PoseFrame);
    }

    fn gid(b: u8) -> Gid {
        let mut bytes = [0u8; 16];
        bytes[0] = b;
        Gid::from(bytes)
    }

    #[test]
    fn a_second_writer_is_refused_counted_and_named_once() {
        let sc = scenario(None);
        let mut f = Feed::new(&sc, &sc.external.vehicles[0]);
        f.pose(gid(1), Some(sample("map", 1.0, 0.0, None)));
        for k in 0..5 {
            f.pose(gid(2), Some(sample("map", 1.0 + f64::from(k), 100.0, None)));
        }
        f.pose(gid(1), Some(sample("map", 1.1, 1.0, None)));
        assert_eq!(f.stats.refused.pose_writer, 5);
        assert_eq!(f.stats.foreign_writers.len(), 1);
        assert_eq!(f.stats.poses_read, 7);
        assert_eq!(f.take_refused(), vec![ExternalInput::Refused { reason: Refusal::PoseWriter, samples: 5 }]);
        assert!(f.take_refused().is_empty());
        let Some(ExternalInput::Pose { x_m, vx_mps, .. }) = f.fresh else { panic!("{:?}", f.fresh) };
        assert!(close(x_m, 1.0) && (vx_mps - 10.0).abs() < 1e-6, "{x_m} {vx_mps}");
        f.payload(gid(3), Ok(msgs::Payload { data: vec![1], size_on_air_bytes: 0 }), 100, 2);
        f.payload(gid(4), Ok(msgs::Payload { data: vec![1], size_on_air_bytes: 0 }), 100, 2);
        assert_eq!(f.stats.refused.payload_writer, 1);
        assert_eq!(f.stats.foreign_writers.len(), 2);
    }

    #[test]
    fn an_episode_is_one_count_of_episodes_and_many_of_samples() {
        let sc = scenario(None);
        let mut f = Feed::new(&sc, &sc.external.vehicles[0]);
        f.pose(gid(1), Some(sample("map", 1.0, 0.0, None)));
        for _ in 0..92 {
            f.pose(gid(1), Some(sample("map", 1.1, 10_000.0, None)));
        }
        assert_eq!((f.stats.refused.pose_implausible, f.stats.refusal_episodes), (92, 1));
        f.pose(gid(1), Some(sample("map", 1.2, 1.0, None)));
        f.pose(gid(1), Some(sample("map", 1.3, 10_000.0, None)));
        assert_eq!((f.stats.refused.pose_implausible, f.stats.refusal_episodes), (93, 2));
        for _ in 0..3 {
            f.payload(gid(1), Ok(msgs::Payload { data: vec![1], size_on_air_bytes: 0 }), 100, 2);
        }
        f.payload(gid(1), Ok(msgs::Payload { data: vec![], size_on_air_bytes: 0 }), 100, 2);
        assert_eq!((f.stats.refused.payload_overflow, f.stats.refused.payload_refused), (1, 1));
        let refused = f.take_refused();
        assert_eq!(refused.len(), 3, "{refused:?}");
    }

    #[test]
    fn bad_payloads_are_refused() {
        let p = |data: Vec<u8>, size_on_air_bytes| msgs::Payload { data, size_on_air_bytes };
        assert!(payload_input(&p(vec![], 0), 100).is_err());
        assert!(payload_input(&p(vec![0; 101], 0), 100).unwrap_err().0.contains("max_payload_bytes"));
        assert!(payload_input(&p(vec![0; 10], 5), 100).unwrap_err().0.contains("size_on_air_bytes"));
        assert_eq!(
            payload_input(&p(vec![7; 10], 0), 100).unwrap(),
            ExternalInput::Payload { data: vec![7; 10].into(), air_bytes: 10 }
        );
        assert_eq!(
            payload_input(&p(vec![7; 10], 400), 100).unwrap(),
            ExternalInput::Payload { data: vec![7; 10].into(), air_bytes: 400 }
        );
    }
}
