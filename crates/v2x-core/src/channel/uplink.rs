//! What the nodes say: every uplink checked (a refusal names the node, the field and
//! its range, and is counted), then applied at the engine's current instant.

use super::*;

impl ChannelEngine {
    /// Apply one uplink of node `from` at the current instant.
    pub fn handle_uplink(&mut self, from: NodeId, up: Uplink) -> Result<(), UplinkError> {
        let r = self.check_uplink(from, &up);
        if r.is_err() {
            self.stats.rejected_uplinks += 1;
            return r;
        }
        let now = self.now;
        match up {
            Uplink::Kinematics(k) => {
                let r = &mut self.radios[from as usize];
                let o = &mut self.odo[from as usize];
                let (xo, yo) = r.kin.position_at(k.t);
                o.base_m = o.at(k.t) + (k.x_m - xo).hypot(k.y_m - yo);
                o.since = k.t.max(o.since);
                o.speed_mps = k.speed_mps();
                r.prev_kin = r.kin;
                r.kin = k;
                self.positions_at = None;
                if let Some(t) = &self.sc.trace {
                    // An ego on SUMO's roads: a live source pushes this pose into SUMO.
                    t.roster().note_pose(from, &k);
                }
            }
            Uplink::Tx(req) => {
                if req.frame.kind == FrameKind::Denm && req.frame.origin == from && req.frame.attempt == 0 {
                    self.denm_detected((req.frame.msg_id >> 16) as usize, from, now);
                }
                let radio = &mut self.radios[from as usize];
                if radio.pending.take().is_some() {
                    self.stats.replaced_requests += 1;
                    self.fires.remove(from);
                }
                if let Some(g) = req.sps {
                    // On air at its subframe, whatever the medium.
                    let at = crate::mac::sps::subframe_start(g.subframe);
                    radio.pending = Some(PendingTx { req, remaining: 0, count_start: Some(at), fire_at: Some(at) });
                    self.fires.set(from, at);
                } else {
                    let remaining = req.backoff_slots;
                    radio.pending = Some(PendingTx { req, remaining, count_start: None, fire_at: None });
                    self.schedule(from, now, true);
                }
            }
            Uplink::Input { input, dropped } => {
                self.metrics.on_input(from, now, &input, dropped);
                if let Some(tap) = &mut self.tap {
                    tap.events.push(StreamEvent::Input { node: from, t: now, input: input.clone() });
                }
                self.inputs.push((from, now, input));
            }
            Uplink::CancelTx { req_id } => {
                let radio = &mut self.radios[from as usize];
                if radio.pending.as_ref().is_some_and(|p| p.req.req_id == req_id) {
                    radio.pending = None;
                    self.fires.remove(from);
                    self.stats.cancelled_requests += 1;
                }
            }
            Uplink::Generated { msg_id, gen_time } => {
                self.ensure_positions(now);
                self.metrics.on_generated(from, msg_id, gen_time, &self.positions);
            }
            Uplink::State(s) => {
                let r = &self.radios[from as usize];
                let k = crate::stream::segment_at(&r.kin, &r.prev_kin, s.t);
                let (x_m, y_m) = k.position_at(s.t);
                self.metrics.on_state(from, s, (x_m, y_m));
                if let Some(tap) = &mut self.tap {
                    tap.events.push(StreamEvent::State {
                        node: from,
                        state: s,
                        x_m,
                        y_m,
                        vx_mps: k.vx_mps,
                        vy_mps: k.vy_mps,
                    });
                }
            }
        }
        Ok(())
    }

    pub(super) fn check_uplink(&self, from: NodeId, up: &Uplink) -> Result<(), UplinkError> {
        let n = self.sc.nodes();
        if from >= n {
            return Err(UplinkError::UnknownNode(from));
        }
        if self.down[from as usize] {
            return Err(UplinkError::Down(from));
        }
        let now = self.now;
        if let Some((first, last)) = self.sc.trace_span(from, now).filter(|&(a, b)| !(a <= now && now <= b)) {
            return Err(UplinkError::Absent { node: from, first, last });
        }
        let bad = |field: &'static str, value: String, allowed: &'static str| {
            Err(UplinkError::OutOfRange { node: from, field, value, allowed })
        };
        match up {
            Uplink::Kinematics(k) => {
                let lim = self.sc.position_limit_m();
                if !(k.x_m.is_finite() && k.y_m.is_finite()) || k.x_m.hypot(k.y_m) > lim {
                    return bad("position", format!("({}, {})", k.x_m, k.y_m), "inside the area");
                }
                if !(k.vx_mps.is_finite() && k.vy_mps.is_finite()) || k.vx_mps.hypot(k.vy_mps) > 200.0 {
                    return bad("velocity", format!("({}, {})", k.vx_mps, k.vy_mps), "|v| <= 200 m/s");
                }
            }
            Uplink::Tx(req) => {
                if !(req.tx_power_dbm.is_finite() && (-30.0..=40.0).contains(&req.tx_power_dbm)) {
                    return bad("tx_power_dbm", req.tx_power_dbm.to_string(), "[-30, 40] dBm");
                }
                if req.cw > self.sc.cw.cw_max {
                    return bad("cw", req.cw.to_string(), "[0, cw_max]");
                }
                if req.backoff_slots > req.cw {
                    return bad("backoff_slots", req.backoff_slots.to_string(), "[0, cw]");
                }
                if req.frame.sender != from {
                    return bad("frame.sender", req.frame.sender.to_string(), "the sending node's id");
                }
                if req.frame.kind == FrameKind::Denm {
                    if req.frame.origin >= self.sc.nodes() {
                        return bad("frame.origin", req.frame.origin.to_string(), "a node id");
                    }
                } else if req.frame.origin >= self.sc.vehicles {
                    return bad("frame.origin", req.frame.origin.to_string(), "a vehicle id");
                }
                if req.aifs.as_nanos() > 1_000_000_000 {
                    return bad("aifs", req.aifs.as_nanos().to_string(), "<= 1 s");
                }
                if req.frame.air_bytes == 0 || req.frame.air_bytes > crate::config::MAX_AIR_BYTES {
                    return bad("frame.air_bytes", req.frame.air_bytes.to_string(), "[1, 65535] bytes");
                }
                let payload_frame = req.frame.kind == FrameKind::Payload;
                let denm = req.frame.kind == FrameKind::Denm;
                if denm && (req.frame.msg_id >> 16) as usize >= self.sc.events.len() {
                    return bad(
                        "frame.msg_id",
                        req.frame.msg_id.to_string(),
                        "a DENM of a scripted event: event index (< the number of [[events]]) times 65536 plus a sequence number",
                    );
                }
                // Payloads and DENMs carry their bytes; beacons and relays theirs with CAMs only.
                let cams = self.sc.cam.is_some();
                if (payload_frame || denm || cams) != req.payload.is_some() {
                    return bad(
                        "payload",
                        format!("{:?}", req.payload.as_ref().map(|p| p.len())),
                        if cams {
                            "bytes with every frame: beacons.format = \"cam\""
                        } else {
                            "bytes with a payload frame only"
                        },
                    );
                }
                if let Some(p) = req.payload.as_ref().filter(|_| (cams || denm) && !payload_frame) {
                    if p.len() as u32 + v2x_etsi::air::MAC_OVERHEAD_BYTES != req.frame.air_bytes {
                        return bad(
                            "frame.air_bytes",
                            req.frame.air_bytes.to_string(),
                            "the packet's length plus 802.11's headers (38 bytes)",
                        );
                    }
                }
                if payload_frame && !self.sc.is_external(from) {
                    return bad("frame.kind", "payload".into(), "payload frames from external vehicles only");
                }
                match (&self.sps, req.sps) {
                    (None, Some(_)) => return bad("sps", "a grant".into(), "none: the MAC is CSMA"),
                    (Some(_), None) => return bad("sps", "none".into(), "a subframe grant: mac.kind = \"cv2x-sps\""),
                    (Some(r), Some(g)) => {
                        if crate::mac::sps::subframe_start(g.subframe) <= self.now {
                            return bad("sps.subframe", g.subframe.to_string(), "a subframe after the current instant");
                        }
                        if g.subchannels == 0
                            || u32::from(g.subchannel) + u32::from(g.subchannels) > u32::from(r.subchannels)
                        {
                            return bad(
                                "sps.subchannel",
                                format!("{}+{}", g.subchannel, g.subchannels),
                                "adjacent subchannels inside mac.sps.subchannels",
                            );
                        }
                        if crate::config::SpsConfig::rri_ms(1000.0 / f64::from(g.rri_ms.max(1))).is_none() {
                            return bad("sps.rri_ms", g.rri_ms.to_string(), "20, 50 or k·100 ms (k = 1..10)");
                        }
                    }
                    (None, None) => {}
                }
                if payload_frame
                    && req.payload.as_ref().is_some_and(|p| p.len() > self.sc.external.max_payload_bytes as usize)
                {
                    return bad(
                        "payload",
                        format!("{} bytes", req.payload.as_ref().map_or(0, |p| p.len())),
                        "at most external.max_payload_bytes",
                    );
                }
            }
            Uplink::Input { .. } => {
                if !self.sc.is_external(from) {
                    return bad("input", self.sc.node_name(from), "inputs from external vehicles only");
                }
            }
            Uplink::Generated { gen_time, .. } => {
                if from >= self.sc.vehicles {
                    return bad("node", from.to_string(), "only vehicles generate beacons");
                }
                if *gen_time != self.now {
                    return bad("gen_time", gen_time.to_string(), "the current instant");
                }
            }
            Uplink::CancelTx { .. } | Uplink::State(_) => {}
        }
        Ok(())
    }

    /// The first DENM of event `e`, from its origin at `now`: the vehicles inside the
    /// area now are the ones its reach is measured on.
    fn denm_detected(&mut self, e: usize, origin: NodeId, now: SimTime) {
        let sc = Arc::clone(&self.sc);
        let Some(ev) = sc.events.get(e) else { return };
        if self.metrics.denm[e].t0.is_some() || ev.origin != origin {
            return;
        }
        self.ensure_positions(now);
        let inside = (0..sc.vehicles)
            .filter(|&j| j != origin && !self.down[j as usize] && sc.present_over(j, now, now))
            .filter(|&j| ev.covers(self.positions[j as usize].0, self.positions[j as usize].1));
        let r = &mut self.metrics.denm[e];
        r.t0 = Some(now);
        r.first_rx = inside.map(|j| (j, None)).collect();
    }

    /// Mark a node down at the current instant (its process was lost): a request it
    /// had pending is dropped, it transmits nothing more, its later uplinks are refused,
    /// and from now on it is no intended receiver and decodes nothing. A frame it has on
    /// air ends normally.
    pub fn mark_down(&mut self, node: NodeId) {
        let Some(r) = self.radios.get_mut(node as usize) else { return };
        if r.pending.take().is_some() {
            self.stats.cancelled_requests += 1;
            self.fires.remove(node);
        }
        self.down[node as usize] = true;
        self.metrics.mark_down(node, self.now);
        if let Some(tap) = &mut self.tap {
            tap.events.push(StreamEvent::Down { node, t: self.now });
        }
    }
}
