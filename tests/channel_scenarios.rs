//! Scenario tests of the channel engine on a deterministic channel: static positions,
//! no shadowing, a fixed LOS state. Frames are injected with chosen backoffs, as a
//! node's upper MAC would, and the outcome is checked against the model's rules.

use std::sync::Arc;
use v2x_core::channel::ChannelEngine;
use v2x_core::config::Config;
use v2x_core::mobility::Kinematics;
use v2x_core::phy::{dbm_to_mw, mw_to_dbm};
use v2x_core::propagation::Propagation;
use v2x_core::protocol::{Downlink, Frame, FrameKind, NodeId, TxRequest, Uplink};
use v2x_core::scenario::Scenario;
use v2x_core::time::{SimDuration, SimTime};

/// A deterministic NLOS channel with static vehicles at the given positions.
fn scenario(positions: &[(f64, f64)], los: &str) -> Arc<Scenario> {
    scenario_with(positions, los, "")
}

fn scenario_with(positions: &[(f64, f64)], los: &str, extra: &str) -> Arc<Scenario> {
    let ps: Vec<String> = positions.iter().map(|(x, y)| format!("[{x}, {y}]")).collect();
    let text = format!(
        r#"
        [area]
        radius_m = 2000.0
        [vehicles]
        count = {}
        mobility = "static"
        positions = [{}]
        [rsus]
        count = 0
        [propagation]
        los_model = "{los}"
        los_sigma_db = 0.0
        nlos_sigma_db = 0.0
        {extra}
        "#,
        positions.len(),
        ps.join(", ")
    );
    let c = Config::from_toml_str(&text, "test").unwrap();
    Arc::new(Scenario::new(&c).unwrap())
}

struct Harness {
    ch: ChannelEngine,
    log: Vec<(NodeId, Downlink)>,
    next_req: u64,
}

impl Harness {
    fn new(sc: Arc<Scenario>) -> Harness {
        let mut ch = ChannelEngine::new(sc.clone());
        for id in 0..sc.nodes() {
            let (x, y) = sc.static_positions.as_ref().unwrap()[id as usize];
            ch.handle_uplink(id, Uplink::Kinematics(Kinematics::fixed(x, y))).unwrap();
        }
        Harness { ch, log: Vec::new(), next_req: 0 }
    }

    /// Advance to `t` (processing every event before it) and submit a frame from `node`.
    fn submit_at(&mut self, t: SimTime, node: NodeId, backoff_slots: u32) -> u64 {
        self.submit_with(t, node, backoff_slots, 20.0)
    }

    /// As `submit_at`, at a chosen transmit power [dBm].
    fn submit_with(&mut self, t: SimTime, node: NodeId, backoff_slots: u32, tx_power_dbm: f64) -> u64 {
        self.run_until(t);
        self.log.extend(self.ch.advance(t));
        let req_id = self.next_req;
        self.next_req += 1;
        let frame = Frame {
            sender: node,
            kind: FrameKind::Beacon,
            origin: node,
            msg_id: req_id as u32,
            gen_time: t,
            attempt: 0,
            air_bytes: 300,
            x_m: 0.0,
            y_m: 0.0,
            speed_mps: 0.0,
            heading_rad: 0.0,
        };
        let req = TxRequest {
            req_id,
            frame,
            tx_power_dbm,
            aifs: SimDuration::from_micros(52),
            backoff_slots,
            cw: backoff_slots.max(15),
            payload: None,
            sps: None,
        };
        self.ch.handle_uplink(node, Uplink::Tx(req)).unwrap();
        req_id
    }

    fn run_until(&mut self, t: SimTime) {
        while let Some(next) = self.ch.next_event_time() {
            if next >= t {
                break;
            }
            self.log.extend(self.ch.advance(next));
        }
    }

    fn run_all(&mut self) {
        self.run_until(SimTime::MAX);
    }

    fn started(&self, req: u64) -> Option<SimTime> {
        self.log.iter().find_map(|(_, d)| match d {
            Downlink::TxStarted { req_id, t } if *req_id == req => Some(*t),
            _ => None,
        })
    }

    /// Whether `rx` decoded the frame of request `req` (msg_id = req id here).
    fn decoded(&self, rx: NodeId, req: u64) -> bool {
        self.log.iter().any(|(n, d)| matches!(d, Downlink::Rx(i) if *n == rx && i.frame.msg_id == req as u32))
    }
}

fn t_us(us: u64) -> SimTime {
    SimTime(us * 1000)
}

fn prop() -> Propagation {
    Propagation::new(&Config::default().propagation)
}

#[test]
fn snr_threshold_decides_an_isolated_link() {
    // NLOS, 20 dBm: SNR = 3.3 dB at ~1260.8 m. With the SINR threshold below the SNR
    // threshold, the SNR decides an isolated link.
    for (d, expect) in [(1255.0, true), (1266.0, false)] {
        let sc = scenario_with(&[(-d / 2.0, 0.0), (d / 2.0, 0.0)], "always-nlos", "[phy]\nsinr_threshold_db = 3.0");
        let min_rx = sc.phy.min_rx_dbm;
        let p_rx = 20.0 - prop().mean_path_loss_db(d, false);
        assert_eq!(p_rx >= min_rx, expect, "setup: {p_rx} vs {min_rx}");
        let mut h = Harness::new(sc);
        let r = h.submit_at(t_us(1000), 0, 3);
        h.run_all();
        assert_eq!(h.decoded(1, r), expect, "distance {d} m");
        let m = &h.ch.metrics;
        assert_eq!(m.frames.decoded, u64::from(expect));
        assert_eq!(m.receptions.below_snr, u64::from(!expect));
        // Reported values at the receiver.
        if expect {
            let rx =
                h.log.iter().find_map(|(_, d)| if let Downlink::Rx(i) = d { Some(i.clone()) } else { None }).unwrap();
            assert!((rx.rx_power_dbm - p_rx).abs() < 1e-9);
            assert!((rx.distance_m - d).abs() < 1e-9);
            assert!(!rx.los);
            assert!((rx.sinr_db - (p_rx - sc_noise())).abs() < 1e-9, "SINR without interference is the SNR");
        }
    }
}

#[test]
fn without_interference_the_sinr_is_the_snr_and_the_higher_threshold_decides() {
    // Default thresholds: SNR 3.3 dB, SINR 5.0 dB. An isolated NLOS link therefore
    // decodes up to SNR 5.0 dB (~1078 m), not 3.3 dB (~1261 m).
    let p = prop();
    let d5 = p.range_for_loss_m(20.0 - (sc_noise() + 5.0), false);
    assert!((d5 - 1078.0).abs() < 2.0, "{d5}");
    for (d, expect) in [(d5 - 3.0, true), (d5 + 3.0, false), (1200.0, false)] {
        let sc = scenario(&[(-d / 2.0, 0.0), (d / 2.0, 0.0)], "always-nlos");
        let mut h = Harness::new(sc);
        let r = h.submit_at(t_us(1000), 0, 3);
        h.run_all();
        assert_eq!(h.decoded(1, r), expect, "distance {d} m");
        // Too weak even without interference is not a collision.
        assert_eq!(h.ch.metrics.receptions.below_snr, u64::from(!expect));
        assert_eq!(h.ch.metrics.receptions.sinr_collision, 0);
    }
}

fn sc_noise() -> f64 {
    v2x_core::phy::Phy::new(&Config::default().phy).noise_floor_dbm
}

/// Receiver B at the origin, wanted sender A at 100 m, interferer C placed so that the
/// SINR of A at B is `target_db`; C starts 100 µs after A. The energy-only carrier
/// sense makes C hidden from A (NLOS, > 193 m): this checks the SINR decider alone.
fn sinr_case(target_db: f64) -> (bool, f64) {
    let p = prop();
    let pa = 20.0 - p.mean_path_loss_db(100.0, false);
    let noise = dbm_to_mw(sc_noise());
    // P_C = P_A / 10^(target/10) − N  [mW]
    let pc_mw = dbm_to_mw(pa) / 10f64.powf(target_db / 10.0) - noise;
    let pc = mw_to_dbm(pc_mw);
    let dc = p.range_for_loss_m(20.0 - pc, false);
    let sc = scenario_with(&[(-100.0, 0.0), (0.0, 0.0), (dc, 0.0)], "always-nlos", "[phy]\ncarrier_sense = \"energy\"");
    let mut h = Harness::new(sc);
    let a = h.submit_at(t_us(1000), 0, 0);
    let ta = h.ch.next_event_time().unwrap();
    // C submits so that it starts ~100 µs into A's frame.
    let c = h.submit_at(ta + SimDuration::from_micros(40), 2, 0);
    h.run_all();
    let tc = h.started(c).unwrap();
    assert!(tc > h.started(a).unwrap() && tc < h.started(a).unwrap() + SimDuration::from_micros(420), "overlap");
    let sinr = h.log.iter().find_map(|(n, d)| match d {
        Downlink::Rx(i) if *n == 1 && i.frame.sender == 0 => Some(i.sinr_db),
        _ => None,
    });
    (h.decoded(1, a), sinr.unwrap_or(f64::NAN))
}

#[test]
fn sinr_threshold_decides_under_interference_minimum_over_the_frame() {
    let (ok, sinr) = sinr_case(5.05);
    assert!(ok, "SINR 5.05 dB clears 5.0 dB");
    assert!((sinr - 5.05).abs() < 1e-6, "reported minimum SINR {sinr}");
    let (ok, _) = sinr_case(4.95);
    assert!(!ok, "SINR 4.95 dB does not clear 5.0 dB");
}

#[test]
fn the_error_curve_decides_at_the_minimum_sinr_over_the_frame() {
    // As `sinr_case` at 6 dB, 2 000 times with the curve: A's frames reach B with an SNR
    // of 30.8 dB and, once C overlaps them, a minimum SINR of 6 dB. B decodes each with
    // probability P_frame(6 dB) = 0.5417 (300 bytes, QPSK ½; at the SNR it would be 1),
    // each by its own draw, and the frames it loses are SINR losses (alone, they would
    // have been decoded).
    let target_db = 6.0;
    let p = prop();
    let pa = 20.0 - p.mean_path_loss_db(100.0, false);
    let noise = dbm_to_mw(sc_noise());
    let pc = mw_to_dbm(dbm_to_mw(pa) / 10f64.powf(target_db / 10.0) - noise);
    let dc = p.range_for_loss_m(20.0 - pc, false);
    let extra = "[phy]\ncarrier_sense = \"energy\"\nerror_model = \"curve\"";
    let sc = scenario_with(&[(-100.0, 0.0), (0.0, 0.0), (dc, 0.0)], "always-nlos", extra);
    let mut h = Harness::new(sc.clone());
    let n = 2000u64;
    let mut ours = Vec::new();
    for k in 0..n {
        let a = h.submit_at(t_us(1000 + 10_000 * k), 0, 0);
        let ta = h.ch.next_event_time().unwrap();
        h.submit_at(ta + SimDuration::from_micros(40), 2, 0);
        ours.push(a);
    }
    h.run_all();
    let decoded = ours.iter().filter(|&&a| h.decoded(1, a)).count() as f64;
    let expect = v2x_core::phy::error_rate::Mcs::of_rate(6e6).unwrap().frame_success(10f64.powf(0.6), 300);
    assert!((expect - 0.5417).abs() < 1e-4, "{expect}");
    let se = (expect * (1.0 - expect) / n as f64).sqrt();
    assert!(
        (decoded / n as f64 - expect).abs() < 3.0 * se,
        "decoded {decoded} of {n}: {} vs {expect} (σ {se:.4})",
        decoded / n as f64
    );
    let sinr: Vec<f64> = h
        .log
        .iter()
        .filter_map(|(r, d)| match d {
            Downlink::Rx(i) if *r == 1 && i.frame.sender == 0 => Some(i.sinr_db),
            _ => None,
        })
        .collect();
    assert!(sinr.iter().all(|s| (s - target_db).abs() < 1e-6), "the reported SINR is the minimum");
    let rx = h.ch.metrics.receptions_at(1).unwrap();
    assert_eq!(rx.below_snr, 0, "nothing B lost would have been lost alone");
    assert!(rx.sinr_collision as f64 >= n as f64 - decoded, "A's losses are SINR losses");
}

#[test]
fn two_frames_starting_in_the_same_slot_collide() {
    // A and C 40 m apart (they sense each other), B between them.
    let sc = scenario(&[(-20.0, 0.0), (0.0, 0.0), (20.0, 0.0)], "always-los");
    let mut h = Harness::new(sc.clone());
    let a = h.submit_at(t_us(1000), 0, 4);
    let c = h.ch.handle_uplink(2, {
        let mut req = TxRequest {
            req_id: 99,
            frame: Frame {
                sender: 2,
                kind: FrameKind::Beacon,
                origin: 2,
                msg_id: 99,
                gen_time: t_us(1000),
                attempt: 0,
                air_bytes: 300,
                x_m: 0.0,
                y_m: 0.0,
                speed_mps: 0.0,
                heading_rad: 0.0,
            },
            tx_power_dbm: 20.0,
            aifs: sc.aifs,
            backoff_slots: 4,
            cw: 15,
            payload: None,
            sps: None,
        };
        req.frame.sender = 2;
        Uplink::Tx(req)
    });
    c.unwrap();
    h.run_all();
    assert_eq!(h.started(a), h.started(99), "same slot, same start");
    assert!(!h.decoded(1, a) && !h.decoded(1, 99), "both lost at the middle receiver");
    assert!(!h.decoded(2, a) && !h.decoded(0, 99), "half duplex at the senders");
    assert_eq!(h.ch.metrics.receptions.sinr_collision, 2);
    assert_eq!(h.ch.metrics.receptions.half_duplex, 2);
}

#[test]
fn carrier_sense_defers_a_second_sender() {
    let sc = scenario(&[(-20.0, 0.0), (0.0, 0.0), (20.0, 0.0)], "always-los");
    let mut h = Harness::new(sc.clone());
    let a = h.submit_at(t_us(1000), 0, 2);
    let c = h.submit_at(t_us(1000), 2, 7);
    h.run_all();
    let (ta, tc) = (h.started(a).unwrap(), h.started(c).unwrap());
    let slot = sc.slot;
    // Both count from the same boundary; A fires after 2 slots, C froze with 5 left,
    // and resumes AIFS after A's frame ends.
    let a_end = ta + sc.phy.airtime;
    assert_eq!(tc, a_end + sc.aifs + SimDuration(5 * slot.as_nanos()), "deferred by carrier sense");
    assert!(h.decoded(1, a) && h.decoded(1, c), "no collision");
    assert!(h.decoded(2, a) && h.decoded(0, c));
}

#[test]
fn hidden_terminal_collides() {
    // A and C 1400 m apart, NLOS: each below the decode sensitivity at the other
    // (-106.5 < -105.4 dBm), so neither locks on the other's preamble, but both far
    // above it at B in the middle (-99.0 dBm, SNR 9.7 dB).
    let sc = scenario(&[(-700.0, 0.0), (0.0, 0.0), (700.0, 0.0)], "always-nlos");
    let p_at_other = 20.0 - prop().mean_path_loss_db(1400.0, false);
    assert!(p_at_other < sc.phy.min_rx_dbm, "hidden: {p_at_other}");
    let mut h = Harness::new(sc);
    let a = h.submit_at(t_us(1000), 0, 0);
    let ta = h.ch.next_event_time().unwrap();
    let c = h.submit_at(ta + SimDuration::from_micros(100), 2, 0);
    h.run_all();
    assert!(h.started(c).unwrap() < h.started(a).unwrap() + SimDuration::from_micros(420), "C did not defer");
    assert!(!h.decoded(1, a) && !h.decoded(1, c), "collision at B");
    // B was locked on A when C began: A is lost to SINR, C to the busy receiver.
    assert_eq!(h.ch.metrics.receptions.sinr_collision, 1);
    assert_eq!(h.ch.metrics.receptions.receiver_busy, 1);
    // Alone, B decodes A.
    let sc = scenario(&[(-700.0, 0.0), (0.0, 0.0), (700.0, 0.0)], "always-nlos");
    let mut h = Harness::new(sc);
    let a = h.submit_at(t_us(1000), 0, 0);
    h.run_all();
    assert!(h.decoded(1, a));
}

/// A at the origin transmits; C, 400 m away in NLOS, receives it at -92.9 dBm: above
/// the decode sensitivity (-105.4 dBm), below the -85 dBm energy threshold. C asks to
/// transmit 100 µs into A's frame. Returns when C started, and A's frame end.
fn locked_but_weak(carrier_sense: &str) -> (SimTime, SimTime, Arc<Scenario>) {
    let extra = format!("[phy]\ncarrier_sense = \"{carrier_sense}\"");
    let sc = scenario_with(&[(0.0, 0.0), (400.0, 0.0)], "always-nlos", &extra);
    let p = 20.0 - prop().mean_path_loss_db(400.0, false);
    assert!(p > sc.phy.min_rx_dbm && p < -85.0, "setup: {p} dBm");
    let mut h = Harness::new(sc.clone());
    let a = h.submit_at(t_us(1000), 0, 0);
    let ta = h.ch.next_event_time().unwrap();
    let c = h.submit_at(ta + SimDuration::from_micros(100), 1, 3);
    h.run_all();
    (h.started(c).unwrap(), h.started(a).unwrap() + sc.phy.airtime, sc)
}

#[test]
fn a_receiver_locked_on_a_frame_senses_the_medium_busy() {
    // receiver-busy (the default): C locked on A's preamble, so it defers until A ends,
    // then AIFS, then its 3 slots.
    let (tc, a_end, sc) = locked_but_weak("receiver-busy");
    assert_eq!(tc, a_end + sc.aifs + SimDuration(3 * sc.slot.as_nanos()), "deferred while locked");
    // The first version's energy-only rule: -92.9 dBm is idle, C transmits over A.
    let (tc, a_end, _) = locked_but_weak("energy");
    assert!(tc < a_end, "energy-only carrier sense does not see the locked frame");
}

#[test]
fn energy_detect_makes_the_medium_busy_without_a_lock() {
    // C (at 80 m, LOS) transmits first at -30 dBm: A does not hear it (-115 dBm) and
    // starts 100 µs later. C cannot lock on A's frame (it is transmitting), so after its
    // own frame ends only energy detect can make it defer. At 20 dBm A arrives at
    // -64.0 dBm (>= -65: busy); at 14 dBm, -70.0 dBm (idle: C's next frame goes on air
    // during A's).
    for (a_dbm, busy) in [(20.0, true), (14.0, false)] {
        let sc = scenario(&[(0.0, 0.0), (80.0, 0.0)], "always-los");
        let at_c = a_dbm - prop().mean_path_loss_db(80.0, true);
        assert_eq!(at_c >= -65.0, busy, "setup: {at_c} dBm");
        let mut h = Harness::new(sc.clone());
        let c1 = h.submit_with(t_us(1000), 1, 0, -30.0);
        let tc1 = h.ch.next_event_time().unwrap();
        let a = h.submit_with(tc1 + SimDuration::from_micros(90), 0, 0, a_dbm);
        h.run_until(h.started(c1).unwrap() + sc.phy.airtime);
        let ta = h.started(a).unwrap();
        assert!(ta < h.started(c1).unwrap() + sc.phy.airtime, "A did not hear C");
        // C asks again right when its frame ends (A still on air).
        let c1_end = h.started(c1).unwrap() + sc.phy.airtime;
        let c2 = h.submit_with(c1_end, 1, 0, -30.0);
        h.run_all();
        let tc2 = h.started(c2).unwrap();
        let a_end = ta + sc.phy.airtime;
        assert_eq!(tc2 >= a_end, busy, "A at {at_c:.1} dBm at C: C started at {tc2}, A ends at {a_end}");
    }
}

#[test]
fn cbr_is_the_minus_85_dbm_figure_whatever_the_mac_rule() {
    // One frame from A every 10 ms for 1 s, LOS. B at 150 m receives it at -69.2 dBm
    // (>= -85: busy for the CBR); C at 1500 m at -88.2 dBm: locked on it (busy for the
    // receiver-busy MAC rule) but below -85 dBm, so idle for the CBR. The CBR is the
    // same under both carrier-sense rules.
    let p = prop();
    let (at_b, at_c) = (20.0 - p.mean_path_loss_db(150.0, true), 20.0 - p.mean_path_loss_db(1500.0, true));
    assert!((-85.0..-65.0).contains(&at_b) && at_c < -85.0 && at_c > sc_noise() + 3.3, "setup {at_b} {at_c}");
    for cs in ["receiver-busy", "energy"] {
        let extra = format!("[phy]\ncarrier_sense = \"{cs}\"");
        let sc = scenario_with(&[(0.0, 0.0), (150.0, 0.0), (1500.0, 0.0)], "always-los", &extra);
        let mut h = Harness::new(sc.clone());
        for k in 0..100 {
            h.submit_at(t_us(1000 + 10_000 * k), 0, 0);
        }
        h.run_all();
        assert!(!h.ch.is_busy(2), "idle once the air is empty");
        h.ch.finish(sc.end);
        let busy = 100.0 * sc.phy.airtime.as_secs_f64() / sc.end.as_secs_f64();
        let cbr = |n| h.ch.metrics.cbr_at(n).unwrap();
        assert!((cbr(0) - busy).abs() < 1e-12, "{cs}: own transmissions count: {}", cbr(0));
        assert!((cbr(1) - busy).abs() < 1e-12, "{cs}: B at {at_b:.1} dBm: {}", cbr(1));
        assert_eq!(cbr(2), 0.0, "{cs}: C at {at_c:.1} dBm");
        assert_eq!(h.ch.metrics.receptions.decoded, 200, "both decode every frame");
    }
}

#[test]
fn cbr_is_busy_on_the_summed_power_of_frames_each_below_the_threshold() {
    // ETSI's busy criterion is the received signal strength, the summed power: A and B,
    // each received at -86.5 dBm at C (below -85), send at the same instant 100 times;
    // together they are -83.5 dBm, so C's channel is busy for every frame's airtime.
    // Alone, one of them leaves C idle. A per-frame meter would give 0 in both cases.
    let p = prop();
    let d = p.range_for_loss_m(20.0 + 86.5, true);
    let sc = scenario_with(&[(-d, 0.0), (d, 0.0), (0.0, 0.0)], "always-los", "");
    let at_c = 20.0 - p.mean_path_loss_db(d, true);
    assert!((at_c + 86.5).abs() < 1e-9, "setup: {at_c} dBm");
    for senders in [&[0u32, 1][..], &[0][..]] {
        let mut h = Harness::new(sc.clone());
        for k in 0..100 {
            for &s in senders {
                h.submit_at(t_us(1000 + 10_000 * k), s, 0);
            }
        }
        h.run_all();
        h.ch.finish(sc.end);
        let busy = 100.0 * sc.phy.airtime.as_secs_f64() / sc.end.as_secs_f64();
        let cbr = h.ch.metrics.cbr_at(2).unwrap();
        if senders.len() == 2 {
            assert_eq!(h.ch.stats.same_slot_starts, 200, "the two frames overlap exactly");
            assert!((cbr - busy).abs() < 1e-12, "two frames at -86.5 dBm sum to -83.5 dBm: CBR {cbr} vs {busy}");
        } else {
            assert_eq!(cbr, 0.0, "one frame at -86.5 dBm is idle");
        }
    }
}

#[test]
fn capture_lets_a_stronger_frame_take_the_receiver_within_the_preamble() {
    // B at the origin locked on A (1000 m NLOS, -102.9 dBm). C (300 m NLOS, -89.8 dBm,
    // 13 dB stronger; hidden from A at 1300 m) starts 20 µs (inside the 32 µs window)
    // or 100 µs after A.
    for (capture, delay_us, b_gets_c) in [(false, 20, false), (true, 20, true), (true, 100, false)] {
        let extra = format!("[phy]\ncapture = {capture}");
        let sc = scenario_with(&[(-1000.0, 0.0), (0.0, 0.0), (300.0, 0.0)], "always-nlos", &extra);
        let mut h = Harness::new(sc.clone());
        let a = h.submit_at(t_us(1000), 0, 0);
        let ta = h.ch.next_event_time().unwrap();
        // C's request at ta + delay - 10 µs starts at the next slot boundary: ta + delay.
        let c = h.submit_at(ta + SimDuration::from_micros(delay_us - 10), 2, 0);
        h.run_all();
        assert_eq!(h.started(c).unwrap() - h.started(a).unwrap(), SimDuration::from_micros(delay_us));
        assert!(!h.decoded(1, a), "A is lost either way");
        assert_eq!(h.decoded(1, c), b_gets_c, "capture {capture}, {delay_us} µs");
        let r = h.ch.metrics.receptions;
        assert_eq!(r.receiver_busy, u64::from(!b_gets_c), "{r:?}");
    }
}

#[test]
fn a_transmitting_node_misses_what_it_would_decode() {
    // Energy-only carrier sense: B is 500 m from A (NLOS): decodable (SNR ~13 dB) but
    // below -85 dBm, so B's own countdown goes on while A is on air.
    let sc = scenario_with(&[(-500.0, 0.0), (0.0, 0.0)], "always-nlos", "[phy]\ncarrier_sense = \"energy\"");
    let mut h = Harness::new(sc.clone());
    let a = h.submit_at(t_us(1000), 0, 0);
    let ta = h.ch.next_event_time().unwrap();
    let b = h.submit_at(ta + SimDuration::from_micros(100), 1, 0);
    h.run_all();
    assert!(h.started(b).unwrap() < h.started(a).unwrap() + sc.phy.airtime);
    assert!(!h.decoded(1, a), "half duplex");
    assert!(!h.decoded(0, b), "and A was transmitting when B started");
    assert_eq!(h.ch.metrics.receptions.half_duplex, 2);
    // Without B's transmission, B decodes A.
    let mut h = Harness::new(sc);
    let a = h.submit_at(t_us(1000), 0, 0);
    h.run_all();
    assert!(h.decoded(1, a));
}

#[test]
fn request_starts_on_a_slot_boundary_after_aifs() {
    let sc = scenario(&[(0.0, 0.0), (10.0, 0.0)], "always-los");
    let mut h = Harness::new(sc.clone());
    // Idle since 0: boundaries at 52 µs + k·10 µs. A request at 1000 µs with 3 slots
    // starts counting at the first boundary after 1000 µs (1002 µs) and fires 30 µs later.
    let a = h.submit_at(t_us(1000), 0, 3);
    h.run_all();
    assert_eq!(h.started(a), Some(t_us(1032)));
}

#[test]
fn unknown_node_and_out_of_range_fields_are_refused() {
    let sc = scenario(&[(0.0, 0.0), (10.0, 0.0)], "always-los");
    let mut ch = ChannelEngine::new(sc);
    let e = ch.handle_uplink(7, Uplink::Kinematics(Kinematics::fixed(0.0, 0.0))).unwrap_err();
    assert!(e.to_string().contains("unknown node id 7"), "{e}");
    let e = ch.handle_uplink(0, Uplink::Kinematics(Kinematics::fixed(1e9, 0.0))).unwrap_err();
    assert!(e.to_string().contains("position"), "{e}");
    let frame = Frame {
        sender: 1,
        kind: FrameKind::Beacon,
        origin: 1,
        msg_id: 0,
        gen_time: SimTime::ZERO,
        attempt: 0,
        air_bytes: 300,
        x_m: 0.0,
        y_m: 0.0,
        speed_mps: 0.0,
        heading_rad: 0.0,
    };
    let req = TxRequest {
        req_id: 0,
        frame,
        tx_power_dbm: 20.0,
        aifs: SimDuration::from_micros(52),
        backoff_slots: 3,
        cw: 15,
        payload: None,
        sps: None,
    };
    let e = ch.handle_uplink(0, Uplink::Tx(req.clone())).unwrap_err();
    assert!(e.to_string().contains("frame.sender"), "{e}");
    let e = ch.handle_uplink(1, Uplink::Tx(TxRequest { tx_power_dbm: f64::NAN, ..req.clone() })).unwrap_err();
    assert!(e.to_string().contains("tx_power_dbm"), "{e}");
    assert_eq!(ch.stats.rejected_uplinks, 4);
    assert_eq!(ch.next_event_time(), None, "nothing was scheduled");
}

#[test]
fn a_cancelled_countdown_never_fires_after_a_new_request() {
    // C counts down 47 slots, freezes under A's frame, then (while the medium is busy)
    // cancels and submits a new request of 46 slots. The first countdown's expiry must
    // not fire the new request: the first engine reused the countdown's version after a
    // cancel, and C went on air at the stale instant, in the middle of its countdown.
    let sc = scenario(&[(-20.0, 0.0), (0.0, 0.0), (20.0, 0.0)], "always-los");
    let mut h = Harness::new(sc.clone());
    let a = h.submit_at(t_us(1000), 0, 2);
    let c_old = h.submit_at(t_us(1000), 2, 47);
    let mid = t_us(1300);
    h.run_until(mid);
    let downs = h.ch.advance(mid);
    h.log.extend(downs);
    assert!(h.ch.is_busy(2), "A is on air at C");
    h.ch.handle_uplink(2, Uplink::CancelTx { req_id: c_old }).unwrap();
    let c_new = h.submit_at(mid, 2, 46);
    h.run_all();
    let ta = h.started(a).unwrap();
    assert_eq!(h.started(c_old), None, "the cancelled request never goes on air");
    let slot = sc.slot;
    let expect = ta + sc.phy.airtime + sc.aifs + SimDuration(46 * slot.as_nanos());
    assert_eq!(h.started(c_new), Some(expect), "the new request counts its own 46 slots after A's frame");
    assert_eq!(h.ch.queued_events(), 0, "nothing left in the queues");
}
