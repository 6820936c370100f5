//! Node machines: the vehicle's upper MAC and rate game, the RSU's relay queue and
//! power game, driven by hand with explicit times; and whole networks on the direct
//! transport for the implicit-ACK rules.

mod common;

use common::scenario;
use v2x_core::direct;
use v2x_core::node::{Rsu, Vehicle};
use v2x_core::protocol::{Downlink, Frame, FrameKind, NodeMachine, RxInfo, Uplink};
use v2x_core::time::SimTime;

fn s(x: f64) -> SimTime {
    SimTime::from_secs_f64(x)
}

fn beacon_from(sender: u32, msg_id: u32, t: SimTime) -> Frame {
    Frame {
        sender,
        kind: FrameKind::Beacon,
        origin: sender,
        msg_id,
        gen_time: t,
        attempt: 0,
        air_bytes: 300,
        x_m: 0.0,
        y_m: 0.0,
        speed_mps: 0.0,
        heading_rad: 0.0,
    }
}

fn rx(frame: Frame, t: SimTime) -> Downlink {
    Downlink::Rx(RxInfo { t, frame, rx_power_dbm: -70.0, sinr_db: 20.0, distance_m: 50.0, los: true, payload: None })
}

fn drain(n: &mut impl NodeMachine) -> Vec<Uplink> {
    std::iter::from_fn(|| n.poll_uplink()).collect()
}

/// Step a node through its own timers up to `until`.
fn run_timers(n: &mut impl NodeMachine, until: SimTime) -> Vec<Uplink> {
    let mut out = Vec::new();
    while let Some(t) = n.ready().next_any() {
        if t > until {
            break;
        }
        n.handle_step(t);
        out.extend(drain(n));
    }
    out
}

const MANY: &str = r"
    [area]
    radius_m = 250.0
    [vehicles]
    count = 60
    [mechanisms]
    rsu_relaying = false
";

#[test]
fn rate_game_drops_to_2_hz_above_44_and_returns_below() {
    // The game's threshold, with every game at t = 1, 2, ... s (aligned clocks).
    let sc = scenario(&format!("{MANY}\n[rate_game]\nclock = \"aligned\"\n"));
    for (senders, expect_hz) in [(43u32, 10.0), (44, 2.0)] {
        let mut v = Vehicle::new(0, sc.clone());
        v.start(SimTime::ZERO);
        drain(&mut v);
        for k in 1..=senders {
            v.handle_downlink(&rx(beacon_from(k, 0, s(0.5)), s(0.5)));
        }
        v.handle_step(s(0.5));
        run_timers(&mut v, s(1.0));
        assert_eq!(v.n_est(s(1.0)), senders);
        assert_eq!(v.rate_hz(), expect_hz, "N_est {senders}");
        if expect_hz == 2.0 {
            // Nothing heard for a while: N_est falls to 0 and the game returns to 10 Hz.
            run_timers(&mut v, s(2.0));
            assert_eq!(v.n_est(s(2.0)), 0);
            assert_eq!(v.rate_hz(), 10.0);
        }
    }
}

/// The instants at which a vehicle generated beacons, with 50 senders heard at 10 Hz
/// all along (so N_est = 50 > 43.86 and its game switches it to 2 Hz).
fn beacons_in_a_crowd(id: u32, text: &str, until: f64) -> (Vec<SimTime>, Vehicle) {
    let sc = scenario(text);
    let mut v = Vehicle::new(id, sc.clone());
    v.start(SimTime::ZERO);
    drain(&mut v);
    let mut gens = Vec::new();
    let mut t = 0.0;
    while t < until {
        t += 0.01;
        for k in 1..=50 {
            if ((t * 100.0).round() as u32 + k) % 10 == 0 {
                v.handle_downlink(&rx(beacon_from(k, 0, s(t)), s(t)));
            }
        }
        v.handle_step(s(t));
        let mut ups = drain(&mut v);
        ups.extend(run_timers(&mut v, s(t)));
        for u in ups {
            if let Uplink::Generated { gen_time, .. } = u {
                gens.push(gen_time);
            }
        }
    }
    (gens, v)
}

#[test]
fn each_vehicle_runs_its_game_on_its_own_clock_and_redraws_its_phase() {
    // Per-vehicle clocks: the switch to 2 Hz happens at 1 s + φ, φ uniform in [0, 1 s)
    // and different per vehicle; the next beacon is drawn within the new interval.
    let text = MANY.replace("count = 60", "count = 60\n[rsus]\ncount = 0");
    let mut switches = Vec::new();
    for id in 0..20 {
        let (gens, v) = beacons_in_a_crowd(id, &text, 4.0);
        assert_eq!(v.rate_hz(), 2.0);
        // The switch: the first gap longer than 100 ms.
        let k = gens.windows(2).position(|w| w[1] - w[0] > v2x_core::time::SimDuration::from_millis(101)).unwrap();
        let (before, after) = (gens[k], gens[k + 1]);
        assert!(before >= s(0.9) && before < s(2.0), "vehicle {id}: switched at {before}");
        assert!(
            after - before <= v2x_core::time::SimDuration::from_millis(600),
            "the next beacon within the new interval"
        );
        assert!(gens[k + 1..].windows(2).all(|w| w[1] - w[0] == v2x_core::time::SimDuration::from_millis(500)));
        switches.push(before.as_secs_f64());
    }
    switches.sort_by(f64::total_cmp);
    let spread = switches.last().unwrap() - switches.first().unwrap();
    assert!(spread > 0.6, "switch instants spread over [1, 2) s: {switches:?}");
    // Aligned clocks and the old phase: every vehicle's switch at t = 1 s, the next
    // beacon one 500 ms interval after its last 10 Hz beacon.
    let aligned = format!("{text}\n[rate_game]\nclock = \"aligned\"\non_rate_change = \"keep-phase\"\n");
    for id in 0..5 {
        let (gens, _) = beacons_in_a_crowd(id, &aligned, 3.0);
        let k = gens.windows(2).position(|w| w[1] - w[0] > v2x_core::time::SimDuration::from_millis(101)).unwrap();
        assert!(gens[k] > s(0.9) && gens[k] <= s(1.0), "vehicle {id}: last 10 Hz beacon in (0.9, 1.0] s");
        assert_eq!(gens[k + 1] - gens[k], v2x_core::time::SimDuration::from_millis(500));
    }
}

#[test]
fn beacons_follow_the_rate_and_cw_follows_the_density() {
    let sc = scenario(MANY);
    let mut v = Vehicle::new(3, sc.clone());
    v.start(SimTime::ZERO);
    drain(&mut v);
    for k in 10..30 {
        v.handle_downlink(&rx(beacon_from(k, 0, s(0.01)), s(0.01)));
    }
    v.handle_step(s(0.01));
    let ups = run_timers(&mut v, s(0.999));
    let gens: Vec<SimTime> = ups
        .iter()
        .filter_map(|u| if let Uplink::Generated { gen_time, .. } = u { Some(*gen_time) } else { None })
        .collect();
    assert_eq!(gens.len(), 10, "10 Hz for the first second");
    assert!(gens.windows(2).all(|w| w[1] - w[0] == v2x_core::time::SimDuration::from_millis(100)));
    assert!(gens[0] < s(0.1), "first beacon within the first interval");
    // The first beacon after the density arrived draws from CW_min' = 15 + 8·3 = 39.
    let backoffs: Vec<u32> =
        ups.iter().filter_map(|u| if let Uplink::Tx(r) = u { Some(r.backoff_slots) } else { None }).collect();
    assert!(!backoffs.is_empty() && backoffs.iter().all(|&b| b <= 39));
    let states: Vec<_> = ups.iter().filter_map(|u| if let Uplink::State(s) = u { Some(*s) } else { None }).collect();
    assert!(states.iter().any(|st| st.n_est == 20 && st.cw == 39), "{states:?}");
}

#[test]
fn a_new_beacon_supersedes_a_pending_one() {
    let sc = scenario(MANY);
    let mut v = Vehicle::new(0, sc.clone());
    v.start(SimTime::ZERO);
    drain(&mut v);
    let ups = run_timers(&mut v, s(0.25));
    // The channel never started any request: each new beacon replaced the last.
    let txs: Vec<_> = ups.iter().filter_map(|u| if let Uplink::Tx(r) = u { Some(r.clone()) } else { None }).collect();
    assert!(txs.len() >= 2);
    let ids: Vec<u32> = txs.iter().map(|r| r.frame.msg_id).collect();
    assert!(ids.windows(2).all(|w| w[1] == w[0] + 1), "each request carries the newest beacon: {ids:?}");
}

#[test]
fn implicit_ack_cancels_the_retransmission() {
    let sc = scenario(MANY);
    let mut v = Vehicle::new(0, sc.clone());
    v.start(SimTime::ZERO);
    drain(&mut v);
    let ups = run_timers(&mut v, s(0.1));
    let req = ups.iter().find_map(|u| if let Uplink::Tx(r) = u { Some(r.clone()) } else { None }).unwrap();
    let t0 = s(0.101);
    v.handle_downlink(&Downlink::TxStarted { req_id: req.req_id, t: t0 });
    let t1 = s(0.1014);
    v.handle_downlink(&Downlink::TxEnded { req_id: req.req_id, t: t1 });
    v.handle_step(t1);
    drain(&mut v);
    // An RSU relays it 10 ms later.
    let relay = Frame { sender: 60, kind: FrameKind::Relay, ..req.frame };
    v.handle_downlink(&rx(relay, s(0.111)));
    v.handle_step(s(0.111));
    let ups = run_timers(&mut v, s(0.18));
    assert!(
        !ups.iter().any(|u| matches!(u, Uplink::Tx(r) if r.frame.msg_id == req.frame.msg_id)),
        "no retransmission after the implicit ACK"
    );
    // Without the relay, the retransmission comes 50 ms after the end, with a doubled CW.
    let mut v = Vehicle::new(0, sc.clone());
    v.start(SimTime::ZERO);
    drain(&mut v);
    let ups = run_timers(&mut v, s(0.1));
    let req = ups.iter().find_map(|u| if let Uplink::Tx(r) = u { Some(r.clone()) } else { None }).unwrap();
    v.handle_downlink(&Downlink::TxStarted { req_id: req.req_id, t: t0 });
    v.handle_downlink(&Downlink::TxEnded { req_id: req.req_id, t: t1 });
    v.handle_step(t1);
    drain(&mut v);
    assert_eq!(v.ready().next_event.map(|t| t <= t1 + v2x_core::time::SimDuration::from_millis(50)), Some(true));
    let ups = run_timers(&mut v, t1 + v2x_core::time::SimDuration::from_millis(50));
    let retx = ups.iter().find_map(|u| if let Uplink::Tx(r) = u { Some(r.clone()) } else { None }).unwrap();
    assert_eq!((retx.frame.msg_id, retx.frame.attempt), (req.frame.msg_id, 1));
}

fn network(rsus: &str, rate_hz: f64) -> String {
    format!(
        r#"
        duration_s = 10.0
        [area]
        radius_m = 300.0
        [vehicles]
        count = 2
        mobility = "static"
        positions = [[0.0, 0.0], [60.0, 0.0]]
        {rsus}
        [propagation]
        los_model = "always-los"
        los_sigma_db = 0.0
        [rate_game]
        initial_rate_hz = {rate_hz}
        [mechanisms]
        rate_game = false
        "#
    )
}

#[test]
fn with_an_rsu_in_range_no_beacon_is_retransmitted() {
    let text = network("[rsus]\ncount = 1\npositions = [[30.0, 0.0]]", 2.0);
    let r = direct::run(scenario(&text), |_| true);
    let f = r.metrics.frames;
    assert!(f.beacons >= 38, "{f:?}");
    assert_eq!(f.retransmissions, 0, "{f:?}");
    assert_eq!(f.relays, f.beacons, "one relay per beacon: {f:?}");
    assert_eq!(r.metrics.blr(), Some(0.0));
}

#[test]
fn without_an_rsu_every_beacon_is_retransmitted_three_times() {
    let text = network("[rsus]\ncount = 0", 2.0);
    let r = direct::run(scenario(&text), |_| true);
    let f = r.metrics.frames;
    // Every beacon but possibly the last of each vehicle (cut by the end of the run).
    assert!(f.retransmissions >= 3 * (f.beacons - 2) && f.retransmissions <= 3 * f.beacons, "{f:?}");
    assert_eq!(f.relays, 0);
    // Retransmissions off: none at all.
    let text =
        network("[rsus]\ncount = 0", 2.0).replace("rate_game = false", "rate_game = false\nretransmissions = false");
    let r = direct::run(scenario(&text), |_| true);
    assert_eq!(r.metrics.frames.retransmissions, 0);
}

const RSU: &str = r"
    [area]
    radius_m = 250.0
    [vehicles]
    count = 10
";

#[test]
fn rsu_relays_once_suppresses_duplicates_and_ages_out() {
    let sc = scenario(RSU);
    let mut r = Rsu::new(10, sc.clone());
    r.start(SimTime::ZERO);
    drain(&mut r);
    let b = beacon_from(2, 7, s(0.001));
    r.handle_downlink(&rx(b, s(0.0014)));
    r.handle_downlink(&rx(Frame { attempt: 1, ..b }, s(0.0020)));
    r.handle_step(s(0.0020));
    let ups = drain(&mut r);
    let txs: Vec<_> = ups.iter().filter_map(|u| if let Uplink::Tx(t) = u { Some(t.clone()) } else { None }).collect();
    assert_eq!(txs.len(), 1, "relayed once per (origin, msg id)");
    assert_eq!((txs[0].frame.kind, txs[0].frame.origin, txs[0].frame.sender), (FrameKind::Relay, 2, 10));
    // Queue two more; another RSU relays the one that is pending: cancel it.
    r.handle_downlink(&rx(beacon_from(3, 1, s(0.002)), s(0.0025)));
    r.handle_downlink(&rx(beacon_from(4, 1, s(0.002)), s(0.0026)));
    r.handle_step(s(0.0026));
    assert_eq!(r.queue_len(), 3);
    r.handle_downlink(&rx(Frame { sender: 11, kind: FrameKind::Relay, ..b }, s(0.003)));
    r.handle_step(s(0.003));
    let ups = drain(&mut r);
    assert!(ups.iter().any(|u| matches!(u, Uplink::CancelTx { req_id } if *req_id == txs[0].req_id)), "{ups:?}");
    let next = ups.iter().find_map(|u| if let Uplink::Tx(t) = u { Some(t.clone()) } else { None }).unwrap();
    assert_eq!(next.frame.origin, 3, "FIFO");
    // The last one ages out: it is never sent once it is older than 500 ms.
    r.handle_downlink(&Downlink::TxStarted { req_id: next.req_id, t: s(0.004) });
    r.handle_downlink(&Downlink::TxEnded { req_id: next.req_id, t: s(0.6) });
    r.handle_step(s(0.6));
    let ups = drain(&mut r);
    assert!(!ups.iter().any(|u| matches!(u, Uplink::Tx(_))), "aged relay dropped: {ups:?}");
    assert_eq!(r.queue_len(), 0);
}

#[test]
fn rsu_power_follows_its_queue() {
    let sc = scenario(RSU);
    let mut r = Rsu::new(10, sc.clone());
    r.start(SimTime::ZERO);
    drain(&mut r);
    assert_eq!(r.power_dbm(), 23.0);
    run_timers(&mut r, s(0.5));
    assert_eq!(r.power_dbm(), 18.0, "empty queue");
    for k in 0..3 {
        r.handle_downlink(&rx(beacon_from(k, 0, s(0.6)), s(0.6)));
    }
    r.handle_step(s(0.6));
    drain(&mut r);
    assert_eq!(r.queue_len(), 3);
    run_timers(&mut r, s(1.0));
    assert_eq!(r.power_dbm(), 27.0, "queue of 3");
}
