//! A node's DENM service and GeoNetworking forwarding (docs/messages.md):
//!
//! * **Origination.** The event's origin sends a DENM at the detection instant, then
//!   every `repetition_ms` until the validity ends. Each copy is a new GeoBroadcast
//!   packet (a new sequence number of its source) to the event's circle, with the
//!   event's action id.
//! * **Forwarding: simple flooding inside the area** (EN 302 636-4-1 Annex E.2, the
//!   area-internal part). A node that decodes a GeoBroadcast it has not seen before
//!   (duplicate detection by source and sequence number) and is inside the destination
//!   area rebroadcasts it once, at once, with its remaining hop limit one less (none at
//!   the last hop). Nodes outside the area drop it: there is no greedy line forwarding
//!   towards the area, nor contention-based forwarding.
//!
//! DENMs go through the node's own CSMA access with its AIFS (no separate access
//! category for DENMs).

use crate::protocol::{Frame, FrameKind, NodeId, Payload, RxInfo};
use crate::scenario::Scenario;
use crate::time::SimTime;
use std::collections::BTreeSet;
use v2x_etsi::gn::{Circle, Position};

/// The DENM side of one node.
#[derive(Debug, Clone)]
pub struct DenmAgent {
    id: NodeId,
    /// The events this node originates: (event index, next repetition instant, copies
    /// sent), in event order.
    own: Vec<(usize, SimTime, u32)>,
    /// This node's next GeoNetworking sequence number.
    sn: u16,
    /// GeoBroadcasts seen: (source, sequence number).
    seen: BTreeSet<(NodeId, u16)>,
}

/// Where a node is and how it moves when it sends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Here {
    /// x [m].
    pub x_m: f64,
    /// y [m].
    pub y_m: f64,
    /// Speed [m/s].
    pub speed_mps: f64,
    /// Heading, counter-clockwise from +x [rad].
    pub heading_rad: f64,
}

impl DenmAgent {
    /// Node `id`'s agent, or None in a scenario without events.
    pub fn new(id: NodeId, sc: &Scenario) -> Option<DenmAgent> {
        if sc.events.is_empty() {
            return None;
        }
        let own = sc.events.iter().enumerate().filter(|(_, e)| e.origin == id).map(|(i, e)| (i, e.t, 0)).collect();
        Some(DenmAgent { id, own, sn: 0, seen: BTreeSet::new() })
    }

    /// The next instant this node originates a DENM.
    pub fn next_event(&self) -> Option<SimTime> {
        self.own.iter().map(|o| o.1).min()
    }

    /// The DENMs this node originates at `now`, as frames with their bytes.
    pub fn originate(&mut self, sc: &Scenario, now: SimTime, here: Here) -> Vec<(Frame, Payload)> {
        let mut out = Vec::new();
        for k in 0..self.own.len() {
            let (i, due, copies) = self.own[k];
            if due > now {
                continue;
            }
            let e = &sc.events[i];
            let next = e.repetition.map(|r| due + r).filter(|&t| t < e.t + e.validity && t < SimTime::MAX);
            self.own[k] = (i, next.unwrap_or(SimTime::MAX), copies + 1);
            let sn = self.sn;
            self.sn = self.sn.wrapping_add(1);
            self.seen.insert((self.id, sn));
            out.push(self.packet(sc, i, sn, now, here));
        }
        self.own.retain(|o| o.1 < SimTime::MAX);
        out
    }

    fn packet(&self, sc: &Scenario, i: usize, sn: u16, now: SimTime, here: Here) -> (Frame, Payload) {
        let e = &sc.events[i];
        let ms = |t: SimTime| t.as_nanos() / 1_000_000;
        let rsu = self.id >= sc.vehicles;
        let (lat_deg, lon_deg) = sc.geo.to_wgs84(here.x_m, here.y_m);
        let (clat, clon) = sc.geo.to_wgs84(e.x_m, e.y_m);
        let fields = v2x_etsi::denm::DenmFields {
            station_id: self.id,
            rsu,
            // One action per event: its index is the action's sequence number.
            sequence_number: i as u16,
            detection_ms: ms(e.t),
            reference_ms: ms(now),
            x_m: e.x_m,
            y_m: e.y_m,
            validity_s: e.validity.as_secs_f64().ceil() as u32,
            transmission_interval_ms: e.repetition.map(|r| (r.as_nanos() / 1_000_000) as u16),
            cause_code: e.cause_code,
            sub_cause_code: e.sub_cause_code,
        };
        let source = Position {
            node: self.id,
            rsu,
            t_ms: ms(now),
            lat_deg,
            lon_deg,
            speed_mps: here.speed_mps,
            heading_deg: v2x_etsi::geo::heading_from_north_deg(here.heading_rad),
        };
        let area = Circle { lat_deg: clat, lon_deg: clon, radius_m: e.radius_m };
        let bytes = v2x_etsi::denm::denm_packet(&sc.geo, &fields, &source, area, sn, e.max_hops)
            .expect("a DENM within its ranges encodes");
        let frame = Frame {
            sender: self.id,
            kind: FrameKind::Denm,
            origin: self.id,
            msg_id: ((i as u32) << 16) | u32::from(sn),
            gen_time: now,
            attempt: 0,
            air_bytes: bytes.len() as u32 + v2x_etsi::air::MAC_OVERHEAD_BYTES,
            x_m: here.x_m,
            y_m: here.y_m,
            speed_mps: here.speed_mps,
            heading_rad: here.heading_rad,
        };
        (frame, bytes.into())
    }

    /// A decoded frame at (`x_m`, `y_m`) [m]: the copy to forward, for a DENM not seen
    /// before, decoded inside its area, with a hop left.
    pub fn on_rx(&mut self, sc: &Scenario, rx: &RxInfo, x_m: f64, y_m: f64) -> Option<(Frame, Payload)> {
        let f = &rx.frame;
        if f.kind != FrameKind::Denm {
            return None;
        }
        let key = (f.origin, (f.msg_id & 0xffff) as u16);
        if !self.seen.insert(key) {
            return None;
        }
        let e = sc.events.get((f.msg_id >> 16) as usize)?;
        if !e.covers(x_m, y_m) {
            return None;
        }
        let bytes = v2x_etsi::denm::forwarded(rx.payload.as_deref()?)?;
        let frame = Frame { sender: self.id, attempt: f.attempt.saturating_add(1), ..*f };
        Some((frame, bytes.into()))
    }
}
