//! The scene of a run, kept from the user-facing stream: every node's last state and
//! the frames decoded since the last look. It is drawn as a
//! `visualization_msgs/MarkerArray` for RViz (`/v2x/markers`, published by the ros2
//! transport in paced runs) and as Foxglove scene entities by the live view.

use v2x_core::protocol::NodeId;
use v2x_core::scenario::Scenario;
use v2x_core::stream::StreamEvent;
use v2x_core::time::SimTime;

/// The frame every scene is drawn in (the area's x/y plane, metres).
pub const FRAME_ID: &str = "map";

/// What a scene shows of one node: its last state sample.
#[derive(Debug, Clone, Copy, Default)]
pub struct NodeView {
    /// A sample (or the RSU's fixed position) is known.
    pub known: bool,
    /// Position [m].
    pub x_m: f64,
    /// Position [m].
    pub y_m: f64,
    /// Velocity [m/s].
    pub vx_mps: f64,
    /// Velocity [m/s].
    pub vy_mps: f64,
    /// Transmit power [dBm].
    pub tx_power_dbm: f64,
}

/// The scene's state, kept from the user-facing stream: every node's last sample, and
/// the frames decoded since the last scene (transmitter, receiver, SINR [dB]).
#[derive(Debug, Clone)]
pub struct SceneState {
    /// Per node id.
    pub nodes: Vec<NodeView>,
    /// Decoded frames since the last [`SceneState::take_links`].
    pub links: Vec<(NodeId, NodeId, f64)>,
}

impl SceneState {
    /// RSUs at their positions, vehicles unknown until their first sample.
    pub fn new(sc: &Scenario) -> SceneState {
        let mut nodes = vec![NodeView::default(); sc.nodes() as usize];
        for (k, &(x, y)) in sc.rsu_positions.iter().enumerate() {
            nodes[sc.vehicles as usize + k] =
                NodeView { known: true, x_m: x, y_m: y, tx_power_dbm: sc.rsu_initial_power_dbm, ..Default::default() };
        }
        SceneState { nodes, links: Vec::new() }
    }

    /// Take one event into account.
    pub fn observe(&mut self, e: &StreamEvent) {
        match e {
            StreamEvent::Rx { node, info, .. } => self.links.push((info.frame.sender, *node, info.sinr_db)),
            StreamEvent::State { node, state, x_m, y_m, vx_mps, vy_mps } => {
                if let Some(v) = self.nodes.get_mut(*node as usize) {
                    *v = NodeView {
                        known: true,
                        x_m: *x_m,
                        y_m: *y_m,
                        vx_mps: *vx_mps,
                        vy_mps: *vy_mps,
                        tx_power_dbm: state.tx_power_dbm,
                    };
                }
            }
            StreamEvent::Down { node, .. } => {
                if let Some(v) = self.nodes.get_mut(*node as usize) {
                    v.known = false;
                }
            }
            _ => {}
        }
    }

    /// The decoded frames since the last call.
    pub fn take_links(&mut self) -> Vec<(NodeId, NodeId, f64)> {
        std::mem::take(&mut self.links)
    }
}

/// A point of the area (x, y) [m].
pub type XY = (f64, f64);

/// The street lines (pairs of points) and the circle (a closed polygon of 180 points)
/// of the area [m].
///
/// On a SUMO trace: no streets, and the trace's extent as the outline.
pub fn area_lines(sc: &Scenario) -> (Vec<XY>, Vec<XY>) {
    if let Some(t) = &sc.trace {
        let [x0, y0, x1, y1] = t.info.extent_m;
        return (Vec::new(), vec![(x0, y0), (x1, y0), (x1, y1), (x0, y1)]);
    }
    let g = &sc.grid;
    let mut streets = Vec::new();
    for k in g.line_indices() {
        let c = k as f64 * g.spacing_m;
        let h = g.half_chord(c);
        streets.extend([(-h, c), (h, c), (c, -h), (c, h)]);
    }
    let circle = (0..180)
        .map(|i| {
            let a = f64::from(i) * std::f64::consts::TAU / 180.0;
            (g.radius_m * a.cos(), g.radius_m * a.sin())
        })
        .collect();
    (streets, circle)
}

/// Red at the decode threshold, through yellow, to green 20 dB above it: (r, g, b).
pub fn sinr_rgb(sinr_db: f64, threshold_db: f64) -> (f64, f64, f64) {
    let u = ((sinr_db - threshold_db) / 20.0).clamp(0.0, 1.0);
    ((2.0 * (1.0 - u)).min(1.0), (2.0 * u).min(1.0), 0.0)
}

/// The scene as a `visualization_msgs/MarkerArray` for RViz (`/v2x/markers`), in frame
/// [`FRAME_ID`] at simulated time `t`: namespaces `area` (streets, circle; with
/// `with_area`), `vehicles` (arrows along the heading), `rsus` (cylinders), `labels`
/// (node names) and `frames` (the decoded frames since the last call, one line each,
/// coloured by SINR).
pub fn marker_array(sc: &Scenario, st: &mut SceneState, t: SimTime, with_area: bool) -> crate::MarkerArray {
    use crate::{ColorRGBA, Header, Marker, Point, RosDuration};
    let header = Header { stamp: t.into(), frame_id: FRAME_ID.into() };
    let life = |ms: i32| RosDuration { sec: 0, nanosec: (ms as u32) * 1_000_000 };
    let rgba = |r: f64, g: f64, b: f64, a: f64| ColorRGBA { r: r as f32, g: g as f32, b: b as f32, a: a as f32 };
    let quat = |yaw: f64| crate::Quaternion { x: 0.0, y: 0.0, z: (yaw / 2.0).sin(), w: (yaw / 2.0).cos() };
    let at = |x: f64, y: f64, z: f64, yaw: f64| crate::Pose { position: Point { x, y, z }, orientation: quat(yaw) };
    let pt = |(x, y): (f64, f64)| Point { x, y, z: 0.0 };
    let mut markers = Vec::new();
    if with_area {
        let (streets, circle) = area_lines(sc);
        for (id, (ty, pts)) in
            [(5, streets), (4, circle.iter().copied().chain(circle.first().copied()).collect())].into_iter().enumerate()
        {
            markers.push(Marker {
                header: header.clone(),
                ns: "area".into(),
                id: id as i32,
                r#type: ty,
                pose: at(0.0, 0.0, 0.0, 0.0),
                scale: crate::Vector3 { x: 2.0, y: 0.0, z: 0.0 },
                color: if id == 0 { rgba(0.6, 0.6, 0.6, 1.0) } else { rgba(0.2, 0.4, 1.0, 1.0) },
                points: pts.into_iter().map(pt).collect(),
                ..Default::default()
            });
        }
    }
    for (id, n) in st.nodes.iter().enumerate() {
        // A trace vehicle is shown only while it is present.
        if !n.known || !sc.present(id as NodeId, t) {
            continue;
        }
        let vehicle = id < sc.vehicles as usize;
        let m = if vehicle {
            Marker {
                ns: "vehicles".into(),
                r#type: 0,
                pose: at(n.x_m, n.y_m, 0.5, n.vy_mps.atan2(n.vx_mps)),
                scale: crate::Vector3 { x: 10.0, y: 3.0, z: 3.0 },
                color: if id < sc.emulated as usize { rgba(1.0, 0.9, 0.1, 1.0) } else { rgba(1.0, 0.3, 1.0, 1.0) },
                ..Default::default()
            }
        } else {
            Marker {
                ns: "rsus".into(),
                r#type: 3,
                pose: at(n.x_m, n.y_m, 5.0, 0.0),
                scale: crate::Vector3 { x: 8.0, y: 8.0, z: 10.0 },
                color: rgba(0.1, 0.8, 1.0, 1.0),
                ..Default::default()
            }
        };
        markers.push(Marker { header: header.clone(), id: id as i32, lifetime: life(200), ..m });
        markers.push(Marker {
            header: header.clone(),
            ns: "labels".into(),
            id: id as i32,
            r#type: 9,
            pose: at(n.x_m, n.y_m, 12.0, 0.0),
            scale: crate::Vector3 { x: 0.0, y: 0.0, z: 6.0 },
            color: rgba(1.0, 1.0, 1.0, 1.0),
            lifetime: life(200),
            text: sc.node_name(id as NodeId),
            ..Default::default()
        });
    }
    let links = st.take_links();
    if !links.is_empty() {
        let th = sc.phy.sinr_threshold_db;
        let mut points = Vec::with_capacity(2 * links.len());
        let mut colors = Vec::with_capacity(2 * links.len());
        for (tx, rx, sinr) in links {
            let (a, b) = (st.nodes[tx as usize], st.nodes[rx as usize]);
            let (r, g, bl) = sinr_rgb(sinr, th);
            points.extend([pt((a.x_m, a.y_m)), pt((b.x_m, b.y_m))]);
            colors.extend([rgba(r, g, bl, 0.8), rgba(r, g, bl, 0.8)]);
        }
        markers.push(Marker {
            header: header.clone(),
            ns: "frames".into(),
            id: 0,
            r#type: 5,
            pose: at(0.0, 0.0, 0.0, 0.0),
            scale: crate::Vector3 { x: 0.5, y: 0.0, z: 0.0 },
            color: rgba(1.0, 1.0, 1.0, 0.8),
            lifetime: life(100),
            points,
            colors,
            ..Default::default()
        });
    }
    crate::MarkerArray { markers }
}
