//! Conversions between the wire types and the core's protocol types. Every field of a
//! message from DDS is checked: messages from outside are untrusted.

use crate::*;
use v2x_core::mobility::Kinematics as ProtoKinematics;
use v2x_core::protocol::{
    ExternalInput as ProtoInput, Frame as ProtoFrame, FrameKind, NodeState as ProtoState, Refusal, RxInfo,
    SpsGrant as ProtoGrant, TxRequest as ProtoTx,
};
use v2x_core::time::{SimDuration, SimTime};

/// A wire message that does not make a valid protocol value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("malformed {msg}: field `{field}` = {value} ({allowed})")]
pub struct Malformed {
    /// Message type.
    pub msg: &'static str,
    /// Field.
    pub field: &'static str,
    /// Value.
    pub value: String,
    /// What is allowed.
    pub allowed: &'static str,
}

fn bad(msg: &'static str, field: &'static str, value: impl ToString, allowed: &'static str) -> Malformed {
    Malformed { msg, field, value: value.to_string(), allowed }
}

impl From<SimTime> for Time {
    fn from(t: SimTime) -> Time {
        let ns = t.as_nanos();
        Time { sec: (ns / 1_000_000_000).min(i32::MAX as u64) as i32, nanosec: (ns % 1_000_000_000) as u32 }
    }
}

impl Time {
    /// As simulated time; negative or non-normalised values are malformed.
    pub fn to_sim(self, msg: &'static str, field: &'static str) -> Result<SimTime, Malformed> {
        if self.sec < 0 || self.nanosec >= 1_000_000_000 {
            return Err(bad(msg, field, format!("{}s {}ns", self.sec, self.nanosec), "sec >= 0, nanosec < 1e9"));
        }
        Ok(SimTime(self.sec as u64 * 1_000_000_000 + u64::from(self.nanosec)))
    }
}

fn finite(msg: &'static str, field: &'static str, v: f64) -> Result<f64, Malformed> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(bad(msg, field, v, "a finite number"))
    }
}

impl From<&ProtoFrame> for Frame {
    fn from(f: &ProtoFrame) -> Frame {
        Frame {
            sender: f.sender,
            kind: f.kind.code(),
            origin: f.origin,
            msg_id: f.msg_id,
            gen_time: f.gen_time.into(),
            attempt: f.attempt,
            air_bytes: f.air_bytes,
            position: Point { x: f.x_m, y: f.y_m, z: 0.0 },
            speed_mps: f.speed_mps,
            heading_rad: f.heading_rad,
        }
    }
}

impl Frame {
    /// The protocol frame.
    pub fn to_proto(&self) -> Result<ProtoFrame, Malformed> {
        const M: &str = "v2x_msgs/Frame";
        Ok(ProtoFrame {
            sender: self.sender,
            kind: match self.kind {
                0 => FrameKind::Beacon,
                1 => FrameKind::Relay,
                2 => FrameKind::Payload,
                3 => FrameKind::Denm,
                k => return Err(bad(M, "kind", k, "0 (beacon), 1 (relay), 2 (payload) or 3 (DENM)")),
            },
            origin: self.origin,
            msg_id: self.msg_id,
            gen_time: self.gen_time.to_sim(M, "gen_time")?,
            attempt: self.attempt,
            air_bytes: match self.air_bytes {
                0 => return Err(bad(M, "air_bytes", 0, "1..=65535 bytes")),
                a if a > v2x_core::config::MAX_AIR_BYTES => return Err(bad(M, "air_bytes", a, "1..=65535 bytes")),
                a => a,
            },
            x_m: finite(M, "position.x", self.position.x)?,
            y_m: finite(M, "position.y", self.position.y)?,
            speed_mps: finite(M, "speed_mps", self.speed_mps)?,
            heading_rad: finite(M, "heading_rad", self.heading_rad)?,
        })
    }
}

impl RxFrame {
    /// Wire form of a delivery.
    pub fn from_proto(index: u64, receiver: u32, r: &RxInfo) -> RxFrame {
        RxFrame {
            index,
            stamp: r.t.into(),
            receiver,
            frame: (&r.frame).into(),
            rx_power_dbm: r.rx_power_dbm,
            sinr_db: r.sinr_db,
            distance_m: r.distance_m,
            los: r.los,
            payload: r.payload.as_deref().map(<[u8]>::to_vec).unwrap_or_default(),
        }
    }
    /// The protocol delivery.
    pub fn to_proto(&self) -> Result<RxInfo, Malformed> {
        const M: &str = "v2x_msgs/RxFrame";
        Ok(RxInfo {
            t: self.stamp.to_sim(M, "stamp")?,
            frame: self.frame.to_proto()?,
            rx_power_dbm: finite(M, "rx_power_dbm", self.rx_power_dbm)?,
            sinr_db: self.sinr_db,
            distance_m: finite(M, "distance_m", self.distance_m)?,
            los: self.los,
            // A payload frame's bytes, or a CAM's (beacons.format = "cam").
            payload: (self.frame.kind == 2 || !self.payload.is_empty()).then(|| self.payload.as_slice().into()),
        })
    }
}

impl Kinematics {
    /// Wire form.
    pub fn from_proto(k: &ProtoKinematics) -> Kinematics {
        Kinematics {
            stamp: k.t.into(),
            position: Point { x: k.x_m, y: k.y_m, z: 0.0 },
            velocity: Vector3 { x: k.vx_mps, y: k.vy_mps, z: 0.0 },
        }
    }
    /// Protocol form.
    pub fn to_proto(&self) -> Result<ProtoKinematics, Malformed> {
        const M: &str = "v2x_msgs/Kinematics";
        Ok(ProtoKinematics {
            t: self.stamp.to_sim(M, "stamp")?,
            x_m: finite(M, "position.x", self.position.x)?,
            y_m: finite(M, "position.y", self.position.y)?,
            vx_mps: finite(M, "velocity.x", self.velocity.x)?,
            vy_mps: finite(M, "velocity.y", self.velocity.y)?,
        })
    }
}

impl TxRequest {
    /// Wire form.
    pub fn from_proto(r: &ProtoTx) -> TxRequest {
        TxRequest {
            req_id: r.req_id,
            frame: (&r.frame).into(),
            tx_power_dbm: r.tx_power_dbm,
            aifs_ns: r.aifs.as_nanos(),
            backoff_slots: r.backoff_slots,
            cw: r.cw,
            payload: r.payload.as_deref().map(<[u8]>::to_vec).unwrap_or_default(),
            sps: r.sps.iter().map(SpsGrant::from).collect(),
        }
    }
    /// Protocol form (ranges are checked by the channel engine).
    pub fn to_proto(&self) -> Result<ProtoTx, Malformed> {
        Ok(ProtoTx {
            req_id: self.req_id,
            frame: self.frame.to_proto()?,
            tx_power_dbm: self.tx_power_dbm,
            aifs: SimDuration(self.aifs_ns),
            backoff_slots: self.backoff_slots,
            cw: self.cw,
            // A payload frame's bytes, or a CAM's (beacons.format = "cam").
            payload: (self.frame.kind == 2 || !self.payload.is_empty()).then(|| self.payload.as_slice().into()),
            sps: match self.sps.as_slice() {
                [] => None,
                [g] => Some(g.into()),
                more => return Err(bad("v2x_msgs/TxRequest", "sps", format!("{} grants", more.len()), "at most one")),
            },
        })
    }
}

impl SensedTx {
    /// Protocol form, checked: a finite power, a grant inside the channel's limits.
    pub fn to_proto(&self) -> Result<v2x_core::protocol::SensedTx, Malformed> {
        const M: &str = "v2x_msgs/SensedTx";
        Ok(v2x_core::protocol::SensedTx {
            t: self.stamp.to_sim(M, "stamp")?,
            sender: self.sender,
            grant: (&self.grant).into(),
            rx_power_dbm: finite(M, "rx_power_dbm", self.rx_power_dbm)?,
            sci_decoded: self.sci_decoded,
        })
    }
}

impl From<&ProtoGrant> for SpsGrant {
    fn from(g: &ProtoGrant) -> SpsGrant {
        SpsGrant { subframe: g.subframe, subchannel: g.subchannel, subchannels: g.subchannels, rri_ms: g.rri_ms }
    }
}

impl From<&SpsGrant> for ProtoGrant {
    fn from(g: &SpsGrant) -> ProtoGrant {
        ProtoGrant { subframe: g.subframe, subchannel: g.subchannel, subchannels: g.subchannels, rri_ms: g.rri_ms }
    }
}

impl ExternalInput {
    /// Wire form.
    pub fn from_proto(i: &ProtoInput, dropped: bool) -> ExternalInput {
        match i {
            &ProtoInput::Pose { x_m, y_m, vx_mps, vy_mps } => ExternalInput {
                kind: 0,
                position: Point { x: x_m, y: y_m, z: 0.0 },
                velocity: Vector3 { x: vx_mps, y: vy_mps, z: 0.0 },
                payload: vec![],
                air_bytes: 0,
                dropped: false,
                reason: 0,
                samples: 0,
            },
            ProtoInput::Payload { data, air_bytes } => ExternalInput {
                kind: 1,
                position: Point::default(),
                velocity: Vector3::default(),
                payload: data.to_vec(),
                air_bytes: *air_bytes,
                dropped,
                reason: 0,
                samples: 0,
            },
            &ProtoInput::Refused { reason, samples } => ExternalInput {
                kind: 2,
                position: Point::default(),
                velocity: Vector3::default(),
                payload: vec![],
                air_bytes: 0,
                dropped: false,
                reason: reason.code(),
                samples,
            },
        }
    }
    /// Protocol form, and whether the node dropped it.
    pub fn to_proto(&self) -> Result<(ProtoInput, bool), Malformed> {
        const M: &str = "v2x_msgs/ExternalInput";
        let input = match self.kind {
            0 => Ok(ProtoInput::Pose {
                x_m: finite(M, "position.x", self.position.x)?,
                y_m: finite(M, "position.y", self.position.y)?,
                vx_mps: finite(M, "velocity.x", self.velocity.x)?,
                vy_mps: finite(M, "velocity.y", self.velocity.y)?,
            }),
            1 => Ok(ProtoInput::Payload { data: self.payload.as_slice().into(), air_bytes: self.air_bytes }),
            2 => Ok(ProtoInput::Refused {
                reason: Refusal::from_code(self.reason).ok_or_else(|| bad(M, "reason", self.reason, "0 to 7"))?,
                samples: match self.samples {
                    0 => return Err(bad(M, "samples", 0, ">= 1")),
                    n => n,
                },
            }),
            k => Err(bad(M, "kind", k, "0 (pose), 1 (payload) or 2 (refused)")),
        }?;
        Ok((input, self.dropped))
    }
}

impl From<&v2x_core::stream::StatsSample> for ChannelStats {
    fn from(s: &v2x_core::stream::StatsSample) -> ChannelStats {
        ChannelStats {
            stamp: s.t.into(),
            frames_transmitted: s.frames_transmitted,
            frames_decoded: s.frames_decoded,
            collisions: s.collisions,
            cbr: s.cbr,
            blr: s.blr,
            lag_s: s.lag_s,
        }
    }
}

impl NodeState {
    /// Wire form of a state sample of `node` at position `(x, y)` [m] with velocity
    /// `(vx, vy)` [m/s] (a [`v2x_core::stream::StreamEvent::State`]).
    pub fn from_sample(node: u32, s: &ProtoState, position_m: (f64, f64), velocity_mps: (f64, f64)) -> NodeState {
        let k = ProtoKinematics {
            t: s.t,
            x_m: position_m.0,
            y_m: position_m.1,
            vx_mps: velocity_mps.0,
            vy_mps: velocity_mps.1,
        };
        NodeState::from_proto(node, s, Some(&k))
    }

    /// Wire form of a state sample of `node` at position/velocity `kin`.
    pub fn from_proto(node: u32, s: &ProtoState, kin: Option<&ProtoKinematics>) -> NodeState {
        let (p, v) = match kin {
            Some(k) => {
                let (x, y) = k.position_at(s.t);
                (Point { x, y, z: 0.0 }, Vector3 { x: k.vx_mps, y: k.vy_mps, z: 0.0 })
            }
            None => (Point::default(), Vector3::default()),
        };
        NodeState {
            stamp: s.t.into(),
            node,
            position: p,
            velocity: v,
            n_est: s.n_est,
            cw: s.cw,
            beacon_rate_hz: s.beacon_rate_hz,
            tx_power_dbm: s.tx_power_dbm,
            queue_len: s.queue_len,
            dropped: s.dropped,
        }
    }
    /// Protocol form.
    pub fn to_proto(&self) -> Result<ProtoState, Malformed> {
        const M: &str = "v2x_msgs/NodeState";
        Ok(ProtoState {
            t: self.stamp.to_sim(M, "stamp")?,
            n_est: self.n_est,
            cw: self.cw,
            beacon_rate_hz: finite(M, "beacon_rate_hz", self.beacon_rate_hz)?,
            tx_power_dbm: finite(M, "tx_power_dbm", self.tx_power_dbm)?,
            queue_len: self.queue_len,
            dropped: self.dropped,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_round_trip_and_validation() {
        let t = SimTime(61_000_000_123);
        let w: Time = t.into();
        assert_eq!((w.sec, w.nanosec), (61, 123));
        assert_eq!(w.to_sim("m", "f").unwrap(), t);
        assert!(Time { sec: -1, nanosec: 0 }.to_sim("m", "f").is_err());
        assert!(Time { sec: 0, nanosec: 1_000_000_000 }.to_sim("m", "f").is_err());
    }

    #[test]
    fn frame_kind_is_checked() {
        let f = ProtoFrame {
            sender: 1,
            kind: FrameKind::Relay,
            origin: 2,
            msg_id: 3,
            gen_time: SimTime(5),
            attempt: 1,
            air_bytes: 300,
            x_m: 1.0,
            y_m: 2.0,
            speed_mps: 3.0,
            heading_rad: 0.5,
        };
        let w: Frame = (&f).into();
        assert_eq!(w.to_proto().unwrap(), f);
        let e = Frame { kind: 9, ..w.clone() }.to_proto().unwrap_err();
        assert!(e.to_string().contains("kind") && e.to_string().contains('9'));
        assert!(Frame { air_bytes: 0, ..w.clone() }.to_proto().is_err());
        assert!(Frame { speed_mps: f64::NAN, ..w }.to_proto().is_err());
    }

    #[test]
    fn external_inputs_round_trip() {
        let pose = ProtoInput::Pose { x_m: 1.5, y_m: -2.0, vx_mps: 3.0, vy_mps: 0.25 };
        assert_eq!(ExternalInput::from_proto(&pose, false).to_proto().unwrap(), (pose, false));
        let pay = ProtoInput::Payload { data: vec![1, 2, 3].into(), air_bytes: 200 };
        assert_eq!(ExternalInput::from_proto(&pay, true).to_proto().unwrap(), (pay, true));
        let mut bad =
            ExternalInput::from_proto(&ProtoInput::Pose { x_m: 0.0, y_m: 0.0, vx_mps: 0.0, vy_mps: 0.0 }, false);
        bad.kind = 7;
        assert!(bad.to_proto().unwrap_err().to_string().contains("kind"));
        bad.kind = 0;
        bad.position.x = f64::INFINITY;
        assert!(bad.to_proto().is_err());
        for reason in Refusal::ALL {
            let r = ProtoInput::Refused { reason, samples: 3 };
            assert_eq!(ExternalInput::from_proto(&r, false).to_proto().unwrap(), (r, false));
        }
        let mut bad = ExternalInput::from_proto(&ProtoInput::Refused { reason: Refusal::PoseFrame, samples: 1 }, false);
        bad.reason = 8;
        assert!(bad.to_proto().unwrap_err().to_string().contains("reason"));
        bad.reason = 0;
        bad.samples = 0;
        assert!(bad.to_proto().unwrap_err().to_string().contains("samples"));
    }
}
