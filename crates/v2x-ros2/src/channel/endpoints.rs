//! The channel node `/v2x/channel` and every endpoint it holds: the protocol topics
//! (each node's downlink, the shared uplink, scenario, membership, heartbeat) and the
//! user-facing ones (`/clock`, `/v2x/<node>/rx`, `/v2x/<id>/udp/rx` of external
//! vehicles, `/v2x/channel/stats`, `/v2x/markers`).

use crate::dds;
use crate::wire;
use crate::{setup, Pace, Ros2Error, Ros2Options};
use ros2_client::{Context, Publisher, Subscription};
use v2x_core::scenario::Scenario;
use v2x_msgs as msgs;

/// The channel's endpoints. The uplink and heartbeat ends are taken once by the run.
pub(super) struct Endpoints {
    pub(super) up_sub: Option<Subscription<msgs::Uplink>>,
    pub(super) clock_pub: Publisher<msgs::Clock>,
    pub(super) stats_pub: Publisher<msgs::ChannelStats>,
    /// The RViz scene, in paced runs only (at `--pace max` nobody could watch it).
    pub(super) markers_pub: Option<Publisher<msgs::MarkerArray>>,
    /// Each node's steps, by node id.
    pub(super) down_pubs: Vec<Publisher<msgs::Downlink>>,
    /// Each node's decoded frames for users, by node id.
    pub(super) rx_pubs: Vec<Publisher<msgs::RxFrames>>,
    /// Each external vehicle's decoded ETSI messages as `udp_msgs/UdpPacket`
    /// (`/v2x/<id>/udp/rx`), by node id (None for the other nodes).
    pub(super) udp_pubs: Vec<Option<Publisher<msgs::UdpPacket>>>,
    pub(super) scenario_pub: Publisher<msgs::Scenario>,
    pub(super) membership_pub: Publisher<msgs::Membership>,
    pub(super) heartbeat_pub: Option<Publisher<msgs::Heartbeat>>,
    pub(super) heartbeat_sub: Option<Subscription<msgs::Heartbeat>>,
    // Declared last: dropped after its endpoints.
    _node: ros2_client::Node,
}

impl Endpoints {
    /// The channel node and every endpoint of a run of `sc`.
    pub(super) fn new(ctx: &Context, sc: &Scenario, opts: &Ros2Options) -> Result<Endpoints, Ros2Error> {
        let mut node = dds::lean_node(ctx, "channel").map_err(setup("node /v2x/channel"))?;
        let t = |node: &ros2_client::Node, name: &str, ty: &str, qos: &ros2_client::QosProfile| {
            dds::topic(node, name, ty, qos).map_err(|e| Ros2Error::Setup(format!("topic {name}: {e}")))
        };
        let up_topic = t(&node, wire::UPLINK, msgs::Uplink::NAME, &dds::qos_protocol(wire::UPLINK_DEPTH))?;
        let up_sub =
            node.create_subscription::<msgs::Uplink>(&up_topic, None).map_err(setup("subscription /v2x/uplink"))?;
        let clock_topic = dds::clock_topic(&node).map_err(setup("topic /clock"))?;
        let clock_pub = node.create_publisher::<msgs::Clock>(&clock_topic, None).map_err(setup("publisher /clock"))?;
        let stats_topic = t(&node, "/v2x/channel/stats", msgs::ChannelStats::NAME, &dds::qos_user(10))?;
        let stats_pub = node.create_publisher(&stats_topic, None).map_err(setup("publisher stats"))?;
        let markers_pub = if opts.pace == Pace::Max {
            None
        } else {
            let mt = dds::markers_topic(&node).map_err(setup("topic /v2x/markers"))?;
            Some(node.create_publisher::<msgs::MarkerArray>(&mt, None).map_err(setup("publisher /v2x/markers"))?)
        };
        let sc_topic = t(&node, wire::SCENARIO, msgs::Scenario::NAME, &dds::qos_latched(1))?;
        let scenario_pub = node.create_publisher(&sc_topic, None).map_err(setup("publisher /v2x/scenario"))?;
        let mb_topic = t(&node, wire::MEMBERSHIP, msgs::Membership::NAME, &dds::qos_latched(64))?;
        let membership_pub = node.create_publisher(&mb_topic, None).map_err(setup("publisher /v2x/membership"))?;
        let hb_topic = t(&node, wire::HEARTBEAT, msgs::Heartbeat::NAME, &dds::qos_protocol(256))?;
        let heartbeat_pub = node.create_publisher(&hb_topic, None).map_err(setup("publisher /v2x/heartbeat"))?;
        let heartbeat_sub = node.create_subscription(&hb_topic, None).map_err(setup("subscription /v2x/heartbeat"))?;
        let mut down_pubs = Vec::new();
        let mut rx_pubs = Vec::new();
        let mut udp_pubs = Vec::new();
        for id in 0..sc.nodes() {
            let name = sc.node_name(id);
            let d =
                t(&node, &wire::downlink_topic(&name), msgs::Downlink::NAME, &dds::qos_protocol(wire::DOWNLINK_DEPTH))?;
            down_pubs.push(node.create_publisher(&d, None).map_err(setup("downlink publisher"))?);
            let r = t(&node, &format!("/v2x/{name}/rx"), msgs::RxFrames::NAME, &dds::qos_user(100))?;
            rx_pubs.push(node.create_publisher(&r, None).map_err(setup("rx publisher"))?);
            let udp = if sc.is_external(id) {
                let name = wire::udp_rx_topic(&name);
                let u =
                    dds::topic_of(&node, &name, msgs::UdpPacket::PACKAGE, msgs::UdpPacket::NAME, &dds::qos_user(100))
                        .map_err(|e| Ros2Error::Setup(format!("topic {name}: {e}")))?;
                Some(node.create_publisher(&u, None).map_err(setup("udp publisher"))?)
            } else {
                None
            };
            udp_pubs.push(udp);
        }
        Ok(Endpoints {
            up_sub: Some(up_sub),
            clock_pub,
            stats_pub,
            markers_pub,
            down_pubs,
            rx_pubs,
            udp_pubs,
            scenario_pub,
            membership_pub,
            heartbeat_pub: Some(heartbeat_pub),
            heartbeat_sub: Some(heartbeat_sub),
            _node: node,
        })
    }
}
