//! The live view: a Foxglove WebSocket server (`run --foxglove [ADDR]`) serving the
//! run's user-facing topics and a 3D scene.
//!
//! Topics: the recording's ([`crate::bag`]: `/clock`, `/v2x/<node>/rx`,
//! `/v2x/<node>/state`, `/v2x/channel/stats`, external inputs) with the same `ros2msg`
//! schemas and CDR bytes, and three `foxglove.SceneUpdate` topics (protobuf) in frame
//! `map` ([`FRAME_ID`]):
//!
//! * `/v2x/scene`: the streets and the circle (every second of simulated time), the RSUs
//!   (cylinders) and the vehicles (arrows along their heading, labelled), updated
//!   every 100 ms of simulated time; and each decoded frame of the last 100 ms as a
//!   line from transmitter to receiver coloured by its SINR (red at the decode
//!   threshold, green 20 dB above), living 100 ms;
//! * `/v2x/scene/ranges`: each node's mean decode and carrier-sense ranges at its
//!   current transmit power (LOS path loss), as circles, every second. A separate
//!   topic so a viewer shows them on demand (toggle it in the 3D panel).
//!
//! Time is simulated time (the server has the `time` capability and broadcasts it),
//! so the viewer's clock follows the run; at `--pace realtime` that is the wall clock
//! from the start. The viewer only receives; nothing it sends changes the run.
//!
//! Viewers connect through [`crate::door`]: at most `max_clients`, each with a bounded
//! queue that drops its oldest messages (counted), and disconnected when it reads
//! nothing for `idle_timeout`; the server itself listens on loopback only. Binding an
//! address other than loopback needs `--foxglove-public` (the view has no access
//! control: anyone who reaches the port sees the run).

use foxglove::schemas::{
    ArrowPrimitive, Color, CylinderPrimitive, Duration as FgDuration, LinePrimitive, Point3, Pose, Quaternion,
    SceneEntity, SceneUpdate, TextPrimitive, Timestamp, Vector3,
};
use foxglove::{Channel, ChannelBuilder, Context, PartialMetadata, RawChannel, Schema, WebSocketServer};
use std::sync::Arc;
use v2x_core::phy::mw_to_dbm;
use v2x_core::protocol::NodeId;
use v2x_core::scenario::Scenario;
use v2x_core::stream::{Sink, SinkError, StreamEvent, CLOCK_PERIOD, STATS_PERIOD};
use v2x_core::time::{SimDuration, SimTime};
use v2x_msgs as msgs;
use v2x_msgs::cdr::to_bytes as cdr_bytes;
use v2x_msgs::scene::{area_lines, sinr_rgb, SceneState, FRAME_ID};
use v2x_msgs::typedesc;

/// Where the live view listens by default: this host only.
pub const DEFAULT_ADDR: &str = "127.0.0.1:8765";

/// Whether `host` (an address or `localhost`) is this host only.
pub fn is_loopback(host: &str) -> bool {
    host == "localhost" || host.parse::<std::net::IpAddr>().is_ok_and(|a| a.is_loopback())
}

/// `ws://HOST:PORT`, with an IPv6 host in brackets.
pub fn ws_url(host: &str, port: u16) -> String {
    if host.contains(':') {
        format!("ws://[{host}]:{port}")
    } else {
        format!("ws://{host}:{port}")
    }
}

/// Parse `HOST:PORT` for `--foxglove` (`[V6]:PORT` for IPv6).
pub fn parse_addr(s: &str) -> Result<(String, u16), LiveError> {
    let (host, port) = s
        .rsplit_once(':')
        .ok_or_else(|| LiveError::Addr(format!("--foxglove {s:?}: expected HOST:PORT, e.g. {DEFAULT_ADDR}")))?;
    let port: u16 = port.parse().map_err(|_| LiveError::Addr(format!("--foxglove {s:?}: port must be 0..=65535")))?;
    if host.is_empty() {
        return Err(LiveError::Addr(format!("--foxglove {s:?}: empty host (use 127.0.0.1 for this host only)")));
    }
    Ok((host.trim_matches(['[', ']']).to_string(), port))
}

/// Why the live view could not start.
#[derive(Debug, thiserror::Error)]
pub enum LiveError {
    /// `--foxglove ADDR` is not HOST:PORT.
    #[error("{0}")]
    Addr(String),
    /// The server or one of its channels could not be made.
    #[error("{0}")]
    Server(String),
    /// A type the view serves has no description (a bug: every type is known).
    #[error("live view: {0}")]
    Type(#[from] v2x_msgs::typedesc::TypeError),
}

/// A live Foxglove view of a run ([`Sink`] of the user-facing stream).
pub struct LiveView {
    sc: Arc<Scenario>,
    _ctx: Arc<Context>,
    server: Option<foxglove::WebSocketServerHandle>,
    door: Option<crate::door::Door>,
    port: u16,
    clock: Arc<RawChannel>,
    stats: Arc<RawChannel>,
    rx: Vec<Arc<RawChannel>>,
    state: Vec<Arc<RawChannel>>,
    scene: Channel<SceneUpdate>,
    ranges: Channel<SceneUpdate>,
    st: SceneState,
    next_scene: SimTime,
    next_ranges: SimTime,
    next_clock: SimTime,
    next_static: SimTime,
    messages: u64,
}

fn ts(t: SimTime) -> Timestamp {
    let ns = t.as_nanos();
    Timestamp::new((ns / 1_000_000_000) as u32, (ns % 1_000_000_000) as u32)
}

fn p3(x: f64, y: f64) -> Point3 {
    Point3 { x, y, z: 0.0 }
}

fn pose(x: f64, y: f64, z: f64, yaw: f64) -> Option<Pose> {
    Some(Pose {
        position: Some(Vector3 { x, y, z }),
        orientation: Some(Quaternion { x: 0.0, y: 0.0, z: (yaw / 2.0).sin(), w: (yaw / 2.0).cos() }),
    })
}

fn color(r: f64, g: f64, b: f64, a: f64) -> Option<Color> {
    Some(Color { r, g, b, a })
}

fn sinr_color(sinr_db: f64, threshold_db: f64) -> Color {
    let (r, g, b) = sinr_rgb(sinr_db, threshold_db);
    Color { r, g, b, a: 0.8 }
}

fn entity(id: &str, t: SimTime, lifetime: Option<SimDuration>) -> SceneEntity {
    SceneEntity {
        timestamp: Some(ts(t)),
        frame_id: FRAME_ID.into(),
        id: id.into(),
        lifetime: lifetime.map(|l| {
            let ns = l.as_nanos();
            FgDuration::new((ns / 1_000_000_000) as i32, (ns % 1_000_000_000) as u32)
        }),
        ..Default::default()
    }
}

impl LiveView {
    /// Start the server, and its front door on `host:port` (port 0: any free port, see
    /// [`LiveView::port`]).
    pub fn start(
        host: &str,
        port: u16,
        sc: Arc<Scenario>,
        limits: crate::door::DoorLimits,
    ) -> Result<LiveView, LiveError> {
        let ctx = Context::new();
        let raw = |topic: &str, type_name: &str| -> Result<Arc<RawChannel>, LiveError> {
            let def = typedesc::definition(type_name)?;
            ChannelBuilder::new(topic)
                .context(&ctx)
                .message_encoding("cdr")
                .schema(Schema::new(type_name, "ros2msg", def.into_bytes()))
                .build_raw()
                .map_err(|e| LiveError::Server(format!("channel {topic}: {e}")))
        };
        let clock = raw("/clock", "rosgraph_msgs/msg/Clock")?;
        let stats = raw("/v2x/channel/stats", "v2x_msgs/msg/ChannelStats")?;
        let mut rx = Vec::new();
        let mut state = Vec::new();
        for id in 0..sc.nodes() {
            let name = sc.node_name(id);
            rx.push(raw(&format!("/v2x/{name}/rx"), "v2x_msgs/msg/RxFrames")?);
            state.push(raw(&format!("/v2x/{name}/state"), "v2x_msgs/msg/NodeState")?);
        }
        let scene = ChannelBuilder::new("/v2x/scene").context(&ctx).build::<SceneUpdate>();
        let ranges = ChannelBuilder::new("/v2x/scene/ranges").context(&ctx).build::<SceneUpdate>();
        let server = WebSocketServer::new()
            .name(format!("v2x-emu {}", env!("CARGO_PKG_VERSION")))
            .bind("127.0.0.1", 0)
            .capabilities([foxglove::websocket::Capability::Time])
            .context(&ctx);
        let handle = match tokio::runtime::Handle::try_current() {
            // Inside a runtime (never from the CLI): block_on would panic there.
            Ok(_) => return Err(LiveError::Server("the live view must be started outside an async runtime".into())),
            Err(_) => {
                server.start_blocking().map_err(|e| LiveError::Server(format!("--foxglove {host}:{port}: {e}")))?
            }
        };
        let door = crate::door::Door::open(host, port, handle.port(), limits)
            .map_err(|e| LiveError::Server(format!("--foxglove {host}:{port}: {e}")))?;
        let port = door.addr().port();
        let st = SceneState::new(&sc);
        Ok(LiveView {
            sc,
            _ctx: ctx,
            server: Some(handle),
            door: Some(door),
            port,
            clock,
            stats,
            rx,
            state,
            scene,
            ranges,
            st,
            next_scene: SimTime::ZERO,
            next_ranges: SimTime::ZERO,
            next_clock: SimTime::ZERO,
            next_static: SimTime::ZERO,
            messages: 0,
        })
    }

    /// The port the server listens on.
    pub fn port(&self) -> u16 {
        self.port
    }

    fn log(&mut self, ch: usize, t: SimTime, bytes: &[u8]) {
        let c = match ch {
            0 => &self.clock,
            1 => &self.stats,
            _ => return,
        };
        c.log_with_meta(bytes, PartialMetadata::with_log_time(t.as_nanos()));
        self.messages += 1;
    }

    fn static_scene(&self, t: SimTime) -> SceneEntity {
        let (s, c) = area_lines(&self.sc);
        let mut e = entity("area", t, None);
        let streets = LinePrimitive {
            r#type: foxglove::schemas::line_primitive::Type::LineList as i32,
            thickness: 2.0,
            color: color(0.6, 0.6, 0.6, 1.0),
            points: s.into_iter().map(|(x, y)| p3(x, y)).collect(),
            ..Default::default()
        };
        let circle = LinePrimitive {
            r#type: foxglove::schemas::line_primitive::Type::LineLoop as i32,
            thickness: 2.0,
            color: color(0.2, 0.4, 1.0, 1.0),
            points: c.into_iter().map(|(x, y)| p3(x, y)).collect(),
            ..Default::default()
        };
        e.lines = vec![streets, circle];
        e
    }

    fn scene_update(&mut self, t: SimTime) {
        let mut entities = Vec::new();
        // The streets and the circle, again every second for viewers that join late.
        if self.next_static <= t {
            entities.push(self.static_scene(t));
            self.next_static = t + SimDuration::from_millis(1000);
        }
        let life = Some(SimDuration(STATS_PERIOD.0 * 2));
        for (id, n) in self.st.nodes.iter().enumerate() {
            // A trace vehicle is shown only while it is present.
            if !n.known || !self.sc.present(id as NodeId, t) {
                continue;
            }
            let name = self.sc.node_name(id as NodeId);
            let mut e = entity(&name, t, life);
            if id < self.sc.vehicles as usize {
                let yaw = n.vy_mps.atan2(n.vx_mps);
                e.arrows.push(ArrowPrimitive {
                    pose: pose(n.x_m, n.y_m, 0.5, yaw),
                    shaft_length: 6.0,
                    shaft_diameter: 2.0,
                    head_length: 4.0,
                    head_diameter: 4.0,
                    color: if id < self.sc.emulated as usize {
                        color(1.0, 0.9, 0.1, 1.0)
                    } else {
                        color(1.0, 0.3, 1.0, 1.0)
                    },
                });
            } else {
                e.cylinders.push(CylinderPrimitive {
                    pose: pose(n.x_m, n.y_m, 5.0, 0.0),
                    size: Some(Vector3 { x: 8.0, y: 8.0, z: 10.0 }),
                    bottom_scale: 1.0,
                    top_scale: 1.0,
                    color: color(0.1, 0.8, 1.0, 1.0),
                });
            }
            e.texts.push(TextPrimitive {
                pose: pose(n.x_m, n.y_m, 12.0, 0.0),
                billboard: true,
                font_size: 12.0,
                scale_invariant: true,
                color: color(1.0, 1.0, 1.0, 1.0),
                text: name,
            });
            entities.push(e);
        }
        let links = self.st.take_links();
        if !links.is_empty() {
            let th = self.sc.phy.sinr_threshold_db;
            let mut lines = LinePrimitive {
                r#type: foxglove::schemas::line_primitive::Type::LineList as i32,
                thickness: 1.0,
                ..Default::default()
            };
            for &(tx, rx, sinr) in &links {
                let (a, b) = (self.st.nodes[tx as usize], self.st.nodes[rx as usize]);
                let c = sinr_color(sinr, th);
                lines.points.extend([p3(a.x_m, a.y_m), p3(b.x_m, b.y_m)]);
                lines.colors.extend([c, c]);
            }
            let mut e = entity("frames", t, Some(STATS_PERIOD));
            e.lines.push(lines);
            entities.push(e);
        }
        self.scene.log_with_time(&SceneUpdate { deletions: vec![], entities }, t.as_nanos());
        self.messages += 1;
    }

    fn ranges_update(&mut self, t: SimTime) {
        let phy = &self.sc.phy;
        let decode_dbm = phy.min_rx_dbm.max(phy.noise_floor_dbm + phy.snr_threshold_db);
        let cs_dbm = mw_to_dbm(phy.busy_mw);
        let mut entities = Vec::new();
        for (id, n) in self.st.nodes.iter().enumerate() {
            if !n.known || !self.sc.present(id as NodeId, t) {
                continue;
            }
            let mut e =
                entity(&format!("{}/ranges", self.sc.node_name(id as NodeId)), t, Some(SimDuration::from_millis(2000)));
            for (level, c) in [(decode_dbm, color(0.2, 1.0, 0.2, 0.6)), (cs_dbm, color(1.0, 0.6, 0.1, 0.4))] {
                let r = self.sc.propagation.range_for_loss_m(n.tx_power_dbm - level, true);
                e.lines.push(LinePrimitive {
                    r#type: foxglove::schemas::line_primitive::Type::LineLoop as i32,
                    thickness: 1.0,
                    color: c,
                    points: (0..72)
                        .map(|i| {
                            let a = f64::from(i) * std::f64::consts::TAU / 72.0;
                            p3(n.x_m + r * a.cos(), n.y_m + r * a.sin())
                        })
                        .collect(),
                    ..Default::default()
                });
            }
            entities.push(e);
        }
        self.ranges.log_with_time(&SceneUpdate { deletions: vec![], entities }, t.as_nanos());
        self.messages += 1;
    }
}

impl Sink for LiveView {
    fn events(&mut self, now: SimTime, events: &[StreamEvent]) {
        for e in events {
            self.st.observe(e);
            match e {
                StreamEvent::Rx { node, index, info } => {
                    let m = msgs::RxFrames {
                        stamp: info.t.into(),
                        receiver: *node,
                        frames: vec![msgs::RxFrame::from_proto(*index, *node, info)],
                    };
                    if let Some(c) = self.rx.get(*node as usize) {
                        if c.has_sinks() {
                            c.log_with_meta(&cdr_bytes(&m), PartialMetadata::with_log_time(info.t.as_nanos()));
                            self.messages += 1;
                        }
                    }
                }
                StreamEvent::State { node, state, x_m, y_m, vx_mps, vy_mps } => {
                    let m = msgs::NodeState::from_sample(*node, state, (*x_m, *y_m), (*vx_mps, *vy_mps));
                    if let Some(c) = self.state.get(*node as usize) {
                        c.log_with_meta(&cdr_bytes(&m), PartialMetadata::with_log_time(state.t.as_nanos()));
                        self.messages += 1;
                    }
                }
                StreamEvent::Stats(s) => {
                    let m = msgs::ChannelStats::from(s);
                    self.log(1, s.t, &cdr_bytes(&m));
                }
                StreamEvent::Input { .. } | StreamEvent::Down { .. } | StreamEvent::OnAir(_) => {}
            }
        }
        while self.next_clock <= now {
            let c = self.next_clock;
            self.log(0, c, &cdr_bytes(&msgs::Clock { clock: c.into() }));
            if let Some(s) = &self.server {
                s.broadcast_time(c.as_nanos());
            }
            self.next_clock = c + CLOCK_PERIOD;
        }
        if now >= self.next_scene {
            self.scene_update(now);
            self.next_scene = now + STATS_PERIOD;
        }
        if now >= self.next_ranges {
            self.ranges_update(now);
            self.next_ranges = now + SimDuration::from_millis(1000);
        }
    }

    fn finish(&mut self, end: SimTime) -> Result<String, SinkError> {
        self.scene_update(end);
        if let Some(s) = self.server.take() {
            s.stop().detach_all();
        }
        let mut line = format!("live view on port {}: {} messages served", self.port, self.messages);
        if let Some(d) = self.door.take() {
            let s = d.stats();
            let n = |c: &std::sync::atomic::AtomicU64| c.load(std::sync::atomic::Ordering::Relaxed);
            line += &format!(
                "; {} viewers admitted ({} refused over --foxglove-max-clients, {} disconnected for not reading), {} frames dropped from full viewer queues",
                n(&s.clients),
                n(&s.refused),
                n(&s.disconnected),
                n(&s.dropped_frames)
            );
        }
        Ok(line)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn addresses_parse_and_print_with_ipv6_in_brackets() {
        assert_eq!(parse_addr("[::]:8765").unwrap(), ("::".to_string(), 8765));
        assert_eq!(ws_url("::", 8765), "ws://[::]:8765");
        assert_eq!(ws_url("::1", 1), "ws://[::1]:1");
        assert_eq!(ws_url("127.0.0.1", 8765), "ws://127.0.0.1:8765");
        assert!(is_loopback("127.0.0.1") && is_loopback("::1") && is_loopback("localhost"));
        assert!(!is_loopback("0.0.0.0") && !is_loopback("::") && !is_loopback("192.168.1.2"));
    }
}
