//! `v2x-emu echo`: a user-facing topic read as `ros2 topic echo` would, each message as
//! a JSON line.

use crate::dds::{self, Discovery};
use crate::process::runtime;
use crate::{setup, Ros2Error};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Duration;

/// What `v2x-emu echo` reads: a user-facing topic and its type.
fn echo_type(topic: &str) -> Option<&'static str> {
    match topic {
        "/clock" => Some("rosgraph_msgs/Clock"),
        "/v2x/channel/stats" => Some(msgs_name::CHANNEL_STATS),
        t if t.starts_with("/v2x/") && t.ends_with("/rx") => Some(msgs_name::RX_FRAMES),
        t if t.starts_with("/v2x/") && t.ends_with("/state") => Some(msgs_name::NODE_STATE),
        _ => None,
    }
}

mod msgs_name {
    pub(super) const CHANNEL_STATS: &str = "v2x_msgs/ChannelStats";
    pub(super) const RX_FRAMES: &str = "v2x_msgs/RxFrames";
    pub(super) const NODE_STATE: &str = "v2x_msgs/NodeState";
}

/// `v2x-emu echo`: subscribe a user-facing topic (`/clock`, `/v2x/<node>/rx`,
/// `/v2x/<node>/state`, `/v2x/channel/stats`) with a best-effort reader, as `ros2 topic
/// echo` would, and hand each message to `print` as JSON, until `count` messages or
/// `timeout`. Returns the number of messages.
pub fn echo(
    topic: &str,
    count: u64,
    timeout: Duration,
    domain_id: u16,
    discovery: Discovery,
    stop: Arc<AtomicBool>,
    mut print: impl FnMut(String),
) -> Result<u64, Ros2Error> {
    use futures::StreamExt;
    use ros2_client::qos::{Durability, History};
    let ty = echo_type(topic).ok_or_else(|| {
        Ros2Error::Setup(format!(
            "topic {topic}: echo reads /clock, /v2x/<node>/rx, /v2x/<node>/state and /v2x/channel/stats"
        ))
    })?;
    runtime()?.block_on(async {
        let ctx = dds::context(domain_id, discovery).map_err(setup("DDS participant"))?;
        let mut node = dds::lean_node(&ctx, &format!("echo_{}", std::process::id())).map_err(setup("echo node"))?;
        let qos = ros2_client::QosProfile::default()
            .reliability_best_effort()
            .durability(Durability::Volatile)
            .history(History::KeepLast { depth: 100 });
        let t = match ty {
            "rosgraph_msgs/Clock" => dds::clock_topic(&node),
            _ => dds::topic(&node, topic, ty.trim_start_matches("v2x_msgs/"), &qos),
        }
        .map_err(|e| Ros2Error::Setup(format!("topic {topic}: {e}")))?;
        let deadline = tokio::time::Instant::now() + timeout;
        let mut n = 0u64;
        macro_rules! drain {
            ($t:ty) => {{
                let sub = node.create_subscription::<$t>(&t, Some(qos.clone())).map_err(setup("subscription"))?;
                let stream = sub.async_stream();
                futures::pin_mut!(stream);
                while n < count && !stop.load(std::sync::atomic::Ordering::Relaxed) {
                    let left = deadline.saturating_duration_since(tokio::time::Instant::now());
                    if left.is_zero() {
                        break;
                    }
                    match tokio::time::timeout(left.min(Duration::from_millis(200)), stream.next()).await {
                        Ok(Some(Ok((m, _)))) => {
                            n += 1;
                            print(serde_json::to_string(&m).unwrap_or_default());
                        }
                        Ok(Some(Err(e))) => tracing::warn!("undecodable sample on {topic}: {e:?}"),
                        Ok(None) => break,
                        Err(_) => {}
                    }
                }
            }};
        }
        match ty {
            "rosgraph_msgs/Clock" => drain!(v2x_msgs::Clock),
            msgs_name::CHANNEL_STATS => drain!(v2x_msgs::ChannelStats),
            msgs_name::RX_FRAMES => drain!(v2x_msgs::RxFrames),
            _ => drain!(v2x_msgs::NodeState),
        }
        Ok(n)
    })
}
