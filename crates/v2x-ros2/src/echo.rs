//! `v2x-emu echo`: a user-facing topic read as `ros2 topic echo` would, each message as
//! a JSON line.

use crate::dds::{self, Discovery};
use crate::process::runtime;
use crate::{setup, Ros2Error};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Duration;

/// The user-facing topics `echo` reads, and their types.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Topic {
    /// `/clock`: `rosgraph_msgs/msg/Clock`.
    Clock,
    /// `/v2x/channel/stats`: `v2x_msgs/msg/ChannelStats`.
    Stats,
    /// `/v2x/<node>/rx`: `v2x_msgs/msg/RxFrames`.
    Rx,
    /// `/v2x/<node>/state`: `v2x_msgs/msg/NodeState`.
    State,
    /// `/v2x/markers`: `visualization_msgs/msg/MarkerArray` (paced runs).
    Markers,
}

impl Topic {
    fn of(name: &str) -> Option<Topic> {
        match name {
            "/clock" => Some(Topic::Clock),
            "/v2x/channel/stats" => Some(Topic::Stats),
            "/v2x/markers" => Some(Topic::Markers),
            t if t.starts_with("/v2x/") && t.ends_with("/rx") => Some(Topic::Rx),
            t if t.starts_with("/v2x/") && t.ends_with("/state") => Some(Topic::State),
            _ => None,
        }
    }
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
    let ty = Topic::of(topic).ok_or_else(|| Ros2Error::EchoTopic(topic.to_string()))?;
    runtime()?.block_on(async {
        let ctx = dds::context(domain_id, discovery).map_err(setup("DDS participant"))?;
        let mut node = dds::lean_node(&ctx, &format!("echo_{}", std::process::id())).map_err(setup("echo node"))?;
        let qos = ros2_client::QosProfile::default()
            .reliability_best_effort()
            .durability(Durability::Volatile)
            .history(History::KeepLast { depth: 100 });
        let t = match ty {
            Topic::Clock => dds::clock_topic(&node),
            Topic::Markers => dds::markers_topic(&node),
            Topic::Stats => dds::topic(&node, topic, v2x_msgs::ChannelStats::NAME, &qos),
            Topic::Rx => dds::topic(&node, topic, v2x_msgs::RxFrames::NAME, &qos),
            Topic::State => dds::topic(&node, topic, v2x_msgs::NodeState::NAME, &qos),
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
            Topic::Clock => drain!(v2x_msgs::Clock),
            Topic::Stats => drain!(v2x_msgs::ChannelStats),
            Topic::Rx => drain!(v2x_msgs::RxFrames),
            Topic::State => drain!(v2x_msgs::NodeState),
            Topic::Markers => drain!(v2x_msgs::MarkerArray),
        }
        Ok(n)
    })
}
