//! The channel engine's uplink handling: a stream of uplinks from any node with any
//! values (NaN, huge, out of range, wrong kinds), interleaved with time advancing. Bad
//! uplinks must be refused with an error; the engine must never panic.
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::sync::Arc;
use v2x_core::channel::ChannelEngine;
use v2x_core::mobility::Kinematics;
use v2x_core::protocol::{ExternalInput, Frame, FrameKind, NodeState, SpsGrant, TxRequest, Uplink};
use v2x_core::time::{SimDuration, SimTime};

struct Bytes<'a>(&'a [u8]);
impl Bytes<'_> {
    fn take<const N: usize>(&mut self) -> Option<[u8; N]> {
        let (a, b) = self.0.split_at_checked(N)?;
        self.0 = b;
        a.try_into().ok()
    }
    fn u8(&mut self) -> Option<u8> {
        self.take::<1>().map(|b| b[0])
    }
    fn u16(&mut self) -> Option<u16> {
        self.take::<2>().map(u16::from_le_bytes)
    }
    fn u32(&mut self) -> Option<u32> {
        self.take::<4>().map(u32::from_le_bytes)
    }
    fn u64(&mut self) -> Option<u64> {
        self.take::<8>().map(u64::from_le_bytes)
    }
    fn f64(&mut self) -> Option<f64> {
        self.take::<8>().map(f64::from_le_bytes)
    }
}

fn frame(b: &mut Bytes) -> Option<Frame> {
    Some(Frame {
        sender: b.u8()? as u32 % 12,
        kind: [FrameKind::Beacon, FrameKind::Relay, FrameKind::Payload][b.u8()? as usize % 3],
        origin: b.u8()? as u32 % 12,
        msg_id: b.u8()? as u32,
        gen_time: SimTime(b.u32()? as u64 * 1000),
        attempt: b.u8()?,
        air_bytes: b.u32()? % 70_000,
        x_m: b.f64()?,
        y_m: b.f64()?,
        speed_mps: b.f64()?,
        heading_rad: b.f64()?,
    })
}

fuzz_target!(|data: &[u8]| {
    let text = "duration_s = 5.0\n[vehicles]\ncount = 6\n[[vehicles.external]]\nid = \"ego\"\n";
    let c = v2x_core::config::Config::from_toml_str(text, "fuzz").expect("valid");
    let sc = Arc::new(v2x_core::scenario::Scenario::new(&c).expect("valid"));
    let mut ch = ChannelEngine::new(sc.clone());
    let mut b = Bytes(data);
    let mut now = SimTime::ZERO;
    for _ in 0..64 {
        let Some(op) = b.u8() else { break };
        let node = b.u8().unwrap_or(0) as u32 % 14; // some ids beyond the scenario's 11
        let u = match op % 8 {
            0 => {
                let (Some(x), Some(y), Some(vx), Some(vy)) = (b.f64(), b.f64(), b.f64(), b.f64()) else { break };
                Uplink::Kinematics(Kinematics { t: now, x_m: x, y_m: y, vx_mps: vx, vy_mps: vy })
            }
            1 | 2 => {
                let Some(frame) = frame(&mut b) else { break };
                let payload = (b.u8().unwrap_or(0) % 2 == 0).then(|| vec![7u8; b.u8().unwrap_or(0) as usize * 8].into());
                Uplink::Tx(TxRequest {
                    req_id: b.u64().unwrap_or(0),
                    frame,
                    tx_power_dbm: b.f64().unwrap_or(20.0),
                    aifs: SimDuration(b.u32().unwrap_or(0) as u64),
                    backoff_slots: b.u32().unwrap_or(0),
                    cw: b.u32().unwrap_or(0),
                    payload,
                    // Grants on a CSMA channel are refused; the engine must say so.
                    sps: (b.u8().unwrap_or(1) % 4 == 0).then(|| SpsGrant {
                        subframe: b.u64().unwrap_or(0),
                        subchannel: b.u16().unwrap_or(0),
                        subchannels: b.u16().unwrap_or(0),
                        rri_ms: b.u16().unwrap_or(0),
                    }),
                })
            }
            3 => Uplink::CancelTx { req_id: b.u64().unwrap_or(0) },
            4 => Uplink::Generated { msg_id: b.u32().unwrap_or(0), gen_time: SimTime(b.u64().unwrap_or(0)) },
            5 => Uplink::State(NodeState {
                t: SimTime(b.u64().unwrap_or(0)),
                n_est: b.u32().unwrap_or(0),
                cw: b.u32().unwrap_or(0),
                beacon_rate_hz: b.f64().unwrap_or(0.0),
                tx_power_dbm: b.f64().unwrap_or(0.0),
                queue_len: b.u32().unwrap_or(0),
                dropped: b.u32().unwrap_or(0),
            }),
            6 => Uplink::Input {
                input: ExternalInput::Pose {
                    x_m: b.f64().unwrap_or(0.0),
                    y_m: b.f64().unwrap_or(0.0),
                    vx_mps: b.f64().unwrap_or(0.0),
                    vy_mps: b.f64().unwrap_or(0.0),
                },
                dropped: false,
            },
            _ => {
                // Time moves on.
                let step = b.u32().unwrap_or(0) as u64 * 1000;
                now = SimTime(now.0.saturating_add(step)).min(sc.end);
                while let Some(t) = ch.next_event_time() {
                    if t > now {
                        break;
                    }
                    let _ = ch.advance(t);
                }
                continue;
            }
        };
        let _ = ch.handle_uplink(node, u);
    }
    ch.finish(now);
    let m = &ch.metrics;
    let _ = (m.blr(), m.delay_stats(), m.cbr_window_stats(), m.prr_rows(), m.delay_cdf(SimDuration::from_millis(1)));
});
