//! External vehicles on the ROS 2 transport: a real stack's pose topic and its
//! `/v2x/<id>/tx` payloads, read into a bounded feed that the vehicle's node task
//! applies at its poll instants.
//!
//! Readers are best effort (they match reliable and best-effort writers alike) and
//! volatile. Everything read is untrusted: a sample with a non-finite or out-of-range
//! number, or a payload over `external.max_payload_bytes`, is dropped, counted and
//! logged (rate-limited), never applied.

use crate::dds::DdsError;
use futures::StreamExt;
use ros2_client::qos::{Durability, History};
use ros2_client::{MessageTypeName, Name, QosProfile};
use serde::Serialize;
use std::collections::VecDeque;
use std::sync::{Arc, Mutex};
use std::time::Instant;
use v2x_core::config::{ExternalVehicle, PoseType, MAX_AIR_BYTES};
use v2x_core::protocol::{ExternalInput, Payload};
use v2x_msgs as msgs;

/// Largest magnitude accepted for a position [m] or a velocity [m/s] after the
/// transform (as the record accepts).
pub const MAX_ABS: f64 = 1e7;

/// Counters of one external vehicle's feed (in `transport.json`).
#[derive(Debug, Clone, Default, Serialize)]
pub struct FeedStats {
    /// The vehicle.
    pub vehicle: String,
    /// Its pose topic.
    pub pose_topic: String,
    /// Pose samples read [samples].
    pub poses_read: u64,
    /// Pose samples dropped: a non-finite or out-of-range number [samples].
    pub poses_malformed: u64,
    /// Pose samples superseded by a newer one before a poll instant [samples].
    pub poses_superseded: u64,
    /// Payloads read from `/v2x/<id>/tx` [payloads].
    pub payloads_read: u64,
    /// Payloads refused: empty, over `external.max_payload_bytes`, or a size on air
    /// out of range [payloads].
    pub payloads_refused: u64,
    /// Payloads dropped because more than `external.max_queued_payloads` arrived
    /// between two poll instants [payloads].
    pub payloads_overflow: u64,
    /// Samples that failed to decode [samples].
    pub undecodable: u64,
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
    /// Counters.
    pub stats: FeedStats,
    /// PoseStamped: the previous sample's stamp [s] and area position, for velocity.
    prev: Option<(f64, f64, f64)>,
    last_warn: Option<Instant>,
}

/// A feed shared by the reader task and the node task.
pub(super) type SharedFeed = Arc<Mutex<Feed>>;

impl Feed {
    fn new(v: &ExternalVehicle) -> Feed {
        Feed {
            fresh: None,
            posed: false,
            payloads: VecDeque::new(),
            stats: FeedStats { vehicle: v.id.clone(), pose_topic: v.pose_topic(), ..FeedStats::default() },
            prev: None,
            last_warn: None,
        }
    }

    fn warn(&mut self, what: std::fmt::Arguments) {
        if self.last_warn.is_none_or(|w| w.elapsed().as_secs_f64() > 2.0) {
            tracing::warn!(vehicle = %self.stats.vehicle, "{what}");
            self.last_warn = Some(Instant::now());
        }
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

/// An Odometry sample as a pose input: position through the transform, the twist (in
/// the body frame, REP 105) rotated by the body's yaw, then by the transform's.
pub fn odometry_input(v: &ExternalVehicle, m: &msgs::Odometry) -> Option<ExternalInput> {
    let p = &m.pose.pose;
    let lin = &m.twist.twist.linear;
    let (x_m, y_m) = to_area(v, p.position.x, p.position.y);
    let (mx, my) = rotate(yaw_of(&p.orientation), lin.x, lin.y);
    let (vx_mps, vy_mps) = rotate(v.yaw_rad, mx, my);
    checked(ExternalInput::Pose { x_m, y_m, vx_mps, vy_mps })
}

/// A PoseStamped sample as a pose input: the velocity from the previous sample (by the
/// header stamps; zero for the first sample or a stamp that did not advance).
pub fn pose_stamped_input(
    v: &ExternalVehicle,
    m: &msgs::PoseStamped,
    prev: Option<(f64, f64, f64)>,
) -> Option<(ExternalInput, (f64, f64, f64))> {
    let (x_m, y_m) = to_area(v, m.pose.position.x, m.pose.position.y);
    let stamp = f64::from(m.header.stamp.sec) + f64::from(m.header.stamp.nanosec) * 1e-9;
    let (vx_mps, vy_mps) = match prev {
        Some((t0, x0, y0)) if stamp > t0 && stamp - t0 < 10.0 => ((x_m - x0) / (stamp - t0), (y_m - y0) / (stamp - t0)),
        _ => (0.0, 0.0),
    };
    Some((checked(ExternalInput::Pose { x_m, y_m, vx_mps, vy_mps })?, (stamp, x_m, y_m)))
}

fn checked(p: ExternalInput) -> Option<ExternalInput> {
    match p {
        ExternalInput::Pose { x_m, y_m, vx_mps, vy_mps } => {
            [x_m, y_m, vx_mps, vy_mps].iter().all(|v| v.is_finite() && v.abs() <= MAX_ABS).then_some(p)
        }
        ExternalInput::Payload { .. } => Some(p),
    }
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

/// Subscribe the vehicle's pose topic and `/v2x/<id>/tx` on its own node, and spawn the
/// task that fills its feed until `shutdown`.
pub(super) fn start_feed(
    node: &mut ros2_client::Node,
    v: &ExternalVehicle,
    max_payload_bytes: u32,
    max_queued: usize,
    shutdown: tokio::sync::watch::Receiver<bool>,
) -> Result<(SharedFeed, tokio::task::JoinHandle<()>), DdsError> {
    let feed: SharedFeed = Arc::new(Mutex::new(Feed::new(v)));
    let pose_topic = v.pose_topic();
    let (pkg, ty) = match v.pose_type {
        PoseType::Odometry => (msgs::Odometry::PACKAGE, msgs::Odometry::NAME),
        PoseType::PoseStamped => (msgs::PoseStamped::PACKAGE, msgs::PoseStamped::NAME),
    };
    let pt = topic(node, &pose_topic, pkg, ty, &qos_reader(16))?;
    let tx_name = format!("/v2x/{}/tx", v.id);
    let tt = topic(node, &tx_name, msgs::Payload::PACKAGE, msgs::Payload::NAME, &qos_reader(max_queued.max(16) * 2))?;
    let tx_sub = node
        .create_subscription::<msgs::Payload>(&tt, None)
        .map_err(|e| DdsError::Entity(format!("{tx_name}: {e:?}")))?;
    let task = match v.pose_type {
        PoseType::Odometry => {
            let sub = node
                .create_subscription::<msgs::Odometry>(&pt, None)
                .map_err(|e| DdsError::Entity(format!("{pose_topic}: {e:?}")))?;
            let v = v.clone();
            tokio::spawn(feed_task(feed.clone(), sub, tx_sub, max_payload_bytes, max_queued, shutdown, move |_, m| {
                odometry_input(&v, &m).map(|p| (p, None))
            }))
        }
        PoseType::PoseStamped => {
            let sub = node
                .create_subscription::<msgs::PoseStamped>(&pt, None)
                .map_err(|e| DdsError::Entity(format!("{pose_topic}: {e:?}")))?;
            let v = v.clone();
            tokio::spawn(feed_task(
                feed.clone(),
                sub,
                tx_sub,
                max_payload_bytes,
                max_queued,
                shutdown,
                move |prev, m| pose_stamped_input(&v, &m, prev).map(|(p, s)| (p, Some(s))),
            ))
        }
    };
    Ok((feed, task))
}

type Convert<M> = dyn FnMut(Option<(f64, f64, f64)>, M) -> Option<(ExternalInput, Option<(f64, f64, f64)>)> + Send;

async fn feed_task<M>(
    feed: SharedFeed,
    pose_sub: ros2_client::Subscription<M>,
    tx_sub: ros2_client::Subscription<msgs::Payload>,
    max_payload_bytes: u32,
    max_queued: usize,
    mut shutdown: tokio::sync::watch::Receiver<bool>,
    convert: impl FnMut(Option<(f64, f64, f64)>, M) -> Option<(ExternalInput, Option<(f64, f64, f64)>)> + Send + 'static,
) where
    M: 'static + serde::de::DeserializeOwned + Send,
{
    let mut convert: Box<Convert<M>> = Box::new(convert);
    let poses = pose_sub.async_stream();
    futures::pin_mut!(poses);
    let payloads = tx_sub.async_stream();
    futures::pin_mut!(payloads);
    loop {
        tokio::select! {
            _ = shutdown.changed() => break,
            item = poses.next() => {
                let Some(item) = item else { break };
                let Ok(mut f) = feed.lock() else { break };
                f.stats.poses_read += 1;
                match item {
                    Ok((m, _)) => if let Some((p, prev)) = convert(f.prev, m) {
                        if prev.is_some() {
                            f.prev = prev;
                        }
                        if f.fresh.replace(p).is_some() {
                            f.stats.poses_superseded += 1;
                        }
                        f.posed = true;
                    } else {
                        f.stats.poses_malformed += 1;
                        let topic = f.stats.pose_topic.clone();
                        f.warn(format_args!("pose on {topic} dropped: a non-finite number, or beyond ±{MAX_ABS} m (m/s) in the area frame"));
                    },
                    Err(e) => {
                        f.stats.undecodable += 1;
                        f.warn(format_args!("undecodable pose sample dropped: {e:?}"));
                    }
                }
            }
            item = payloads.next() => {
                let Some(item) = item else { break };
                let Ok(mut f) = feed.lock() else { break };
                f.stats.payloads_read += 1;
                match item
                    .map_err(|e| PayloadRefused(format!("undecodable: {e:?}")))
                    .and_then(|(m, _)| payload_input(&m, max_payload_bytes))
                {
                    Ok(p) if f.payloads.len() < max_queued => f.payloads.push_back(p),
                    Ok(_) => {
                        f.stats.payloads_overflow += 1;
                        f.warn(format_args!("payload dropped: more than {max_queued} arrived between two poll instants (external.max_queued_payloads)"));
                    }
                    Err(why) => {
                        f.stats.payloads_refused += 1;
                        f.warn(format_args!("payload refused: {why}"));
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vehicle(yaw: f64, ox: f64, oy: f64) -> ExternalVehicle {
        ExternalVehicle {
            id: "ego".into(),
            pose_topic: None,
            pose_type: PoseType::Odometry,
            offset_x_m: ox,
            offset_y_m: oy,
            yaw_rad: yaw,
        }
    }

    fn quat(yaw: f64) -> msgs::Quaternion {
        msgs::Quaternion { x: 0.0, y: 0.0, z: (yaw / 2.0).sin(), w: (yaw / 2.0).cos() }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-9
    }

    #[test]
    fn odometry_twist_is_rotated_by_body_then_map_yaw() {
        let v = vehicle(std::f64::consts::FRAC_PI_2, 10.0, -5.0);
        let mut m = msgs::Odometry::default();
        m.pose.pose.position.x = 1.0;
        m.pose.pose.position.y = 2.0;
        // Body heading +y in the map frame, driving forward at 3 m/s.
        m.pose.pose.orientation = quat(std::f64::consts::FRAC_PI_2);
        m.twist.twist.linear.x = 3.0;
        let Some(ExternalInput::Pose { x_m, y_m, vx_mps, vy_mps }) = odometry_input(&v, &m) else { panic!() };
        // Map (1, 2) rotated by +90°: (-2, 1), then offset.
        assert!(close(x_m, 8.0) && close(y_m, -4.0), "{x_m} {y_m}");
        // Forward along map +y, then +90°: area −x.
        assert!(close(vx_mps, -3.0) && close(vy_mps, 0.0), "{vx_mps} {vy_mps}");
    }

    #[test]
    fn identity_transform_and_yaw() {
        assert!(close(yaw_of(&quat(0.7)), 0.7));
        assert!(close(yaw_of(&quat(-2.5)), -2.5));
        let v = vehicle(0.0, 0.0, 0.0);
        assert_eq!(to_area(&v, 3.5, -1.25), (3.5, -1.25));
    }

    #[test]
    fn pose_stamped_velocity_from_stamps() {
        let v = vehicle(0.0, 0.0, 0.0);
        let mut m = msgs::PoseStamped::default();
        m.pose.position.x = 10.0;
        m.header.stamp = msgs::Time { sec: 1, nanosec: 0 };
        let (p0, s0) = pose_stamped_input(&v, &m, None).unwrap();
        assert_eq!(p0, ExternalInput::Pose { x_m: 10.0, y_m: 0.0, vx_mps: 0.0, vy_mps: 0.0 });
        m.pose.position.x = 12.0;
        m.header.stamp = msgs::Time { sec: 1, nanosec: 500_000_000 };
        let (p1, _) = pose_stamped_input(&v, &m, Some(s0)).unwrap();
        let ExternalInput::Pose { vx_mps, .. } = p1 else { panic!() };
        assert!(close(vx_mps, 4.0));
    }

    #[test]
    fn bad_samples_are_refused() {
        let v = vehicle(0.0, 0.0, 0.0);
        let mut m = msgs::Odometry::default();
        m.pose.pose.position.x = f64::NAN;
        assert!(odometry_input(&v, &m).is_none());
        m.pose.pose.position.x = 2e7;
        assert!(odometry_input(&v, &m).is_none());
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
