//! The revised model decisions of model.md, black box: static scenarios built from the
//! config alone, run on the direct transport, checked against what model.md says
//! (beacon phases after a rate switch, RSU relay timing, re-acknowledgement) and the
//! corrected metrics (causes adding up to the BLR, CW doubling, latency budget,
//! awareness range, no BLR without pairs).

mod common;

use common::scenario;
use std::collections::BTreeMap;
use std::sync::Arc;
use v2x_core::config::Config;
use v2x_core::direct::{self, DirectNetwork};
use v2x_core::protocol::{Downlink, FrameKind, NodeId};
use v2x_core::scenario::Scenario;
use v2x_core::time::{SimDuration, SimTime};
use v2x_emu::lab::output::Summary;

fn traced(sc: Arc<Scenario>) -> DirectNetwork {
    let mut net = DirectNetwork::new(sc).trace();
    net.run_until_end(|_| true);
    net
}

fn positions(ps: &[(f64, f64)]) -> String {
    ps.iter().map(|(x, y)| format!("[{x}, {y}]")).collect::<Vec<_>>().join(", ")
}

/// 40 static vehicles within 21 m × 12 m (everyone hears everyone), no RSUs and no
/// retransmissions (one frame per beacon), and a rate game that switches everyone to
/// 2 Hz at its first update (N_scale = 1, so N_est = 39 gives U(2 Hz) > U(10 Hz)).
/// Returns the per-window CBR of t >= 2.5 s (every vehicle has switched by 2 s and
/// sent its first 2 Hz beacon by 2.5 s).
fn cbr_after_switch(seed: u64, timing: &str) -> Vec<f64> {
    let ps: Vec<(f64, f64)> = (0..40).map(|i| (f64::from(i % 8) * 3.0, f64::from(i / 8) * 3.0)).collect();
    let text = format!(
        "seed = {seed}\nduration_s = 10.0\n[vehicles]\ncount = 40\nmobility = \"static\"\npositions = [{}]\n\
         [rsus]\ncount = 0\n[propagation]\nlos_model = \"always-los\"\nlos_sigma_db = 0.0\n\
         [mechanisms]\nretransmissions = false\n[rate_game]\nn_scale = 1.0\n{timing}\n",
        positions(&ps)
    );
    let r = direct::run(scenario(&text), |_| true);
    // 10 Hz until the switch in [1, 2) s, 2 Hz after: (10·1.5 + 2·8.5) / 10 = 3.2 Hz on
    // per-vehicle clocks, (10 + 2·9) / 10 = 2.8 Hz with aligned ones.
    let rate = r.metrics.mean_beacon_rate_hz();
    assert!((2.7..3.4).contains(&rate), "switched to 2 Hz: {rate}");
    r.metrics.cbr_by_window()[25..].to_vec()
}

#[test]
fn beacon_phases_stay_spread_after_a_rate_switch() {
    // After the switch each vehicle's beacon phase within the 500 ms period is uniform
    // and independent (its game runs at 1 s + φ on its own clock and the next beacon is
    // drawn uniformly within the new interval). So the number of beacons in one 100 ms
    // window is X ~ Binomial(40, 1/5), mean 8; P(X >= 20) = 2.17e-5, and over the 5
    // windows of a period P(max >= 20) <= 5 · 2.17e-5 = 1.1e-4 (union bound). Every
    // vehicle hears every frame, so the per-window CBR is the airtime of the frames in
    // it: with at most 19 beacons generated in the window plus one spilling over from
    // the previous one, CBR <= 20 · 420 µs / 100 ms = 0.084. Three seeds: a correct
    // model fails with probability < 3.3e-4.
    let bound = 20.0 * 420e-6 / 0.1;
    for seed in [1, 2, 3] {
        let w = cbr_after_switch(seed, "");
        let max = w.iter().copied().fold(0.0, f64::max);
        let mean = w.iter().sum::<f64>() / w.len() as f64;
        assert!((mean - 8.0 * 420e-6 / 0.1).abs() < 0.004, "seed {seed}: mean CBR {mean}");
        assert!(max <= bound, "seed {seed}: a window reaches CBR {max} > {bound}: phases collapsed");
    }
}

#[test]
fn the_first_versions_game_timing_collapses_the_phases() {
    // The same check fails on the first version's timing (every game at t = 1 s, the old
    // phase kept): every vehicle's last 10 Hz beacon fell in (0.9, 1.0] s, so all 40
    // beacons of each 500 ms period land in one window (CBR 40 · 0.0042 = 0.168) and
    // the four others are empty.
    let w = cbr_after_switch(1, "clock = \"aligned\"\non_rate_change = \"keep-phase\"");
    let max = w.iter().copied().fold(0.0, f64::max);
    assert!(max > 20.0 * 420e-6 / 0.1, "max {max}");
    assert!(max > 0.9 * 40.0 * 420e-6 / 0.1, "all beacons in one window: {max}");
    let empty = w.iter().filter(|&&c| c == 0.0).count();
    assert!(empty >= w.len() * 3 / 5, "most windows empty: {empty} of {}", w.len());
}

const ONE_VEHICLE_FOUR_RSUS: &str = r#"
    duration_s = 10.0
    [vehicles]
    count = 1
    mobility = "static"
    positions = [[0.0, 0.0]]
    [propagation]
    los_model = "always-nlos"
    nlos_sigma_db = 0.0
    [mechanisms]
    rate_game = false
"#;

/// The RSU transmissions that follow each transmission of the vehicle (node 0), as
/// (start, RSU) lists, and the number of relays the vehicle decoded.
fn relay_epochs(net: &DirectNetwork) -> (Vec<Vec<(SimTime, NodeId)>>, u64) {
    let mut epochs: Vec<Vec<(SimTime, NodeId)>> = Vec::new();
    let mut at_vehicle = 0;
    for (node, d) in net.log.as_ref().unwrap() {
        match d {
            Downlink::TxStarted { t, .. } if *node == 0 => epochs.push(Vec::new()),
            Downlink::TxStarted { t, .. } => {
                if let Some(e) = epochs.last_mut() {
                    e.push((*t, *node));
                }
            }
            Downlink::Rx(i) if *node == 0 && i.frame.kind == FrameKind::Relay => at_vehicle += 1,
            _ => {}
        }
    }
    (epochs, at_vehicle)
}

#[test]
fn four_rsus_no_longer_relay_in_lock_step() {
    // One static vehicle at the origin and the 4 RSUs 170 m away (NLOS, 10 Hz). The
    // RSUs decode each beacon at the same instant. With density-aware RSU contention and
    // receiver-busy carrier sense, the first RSU to fire is heard by the others
    // (-89 dBm at 240 m: above the -105 dBm sensitivity, below -85 dBm), which freeze
    // and then cancel their copy (duplicate suppression): about one relay per beacon,
    // the vehicle is acknowledged, and it does not retransmit.
    let net = traced(scenario(ONE_VEHICLE_FOUR_RSUS));
    let f = net.channel.metrics.frames;
    let (epochs, at_vehicle) = relay_epochs(&net);
    assert_eq!(f.beacons, 100, "{f:?}");
    assert!(f.relays <= f.beacons * 3 / 2, "at most ~1.5 relays per beacon: {f:?}");
    assert!(f.retransmissions <= 5, "the implicit ACK works: {f:?}");
    assert!(at_vehicle >= 95, "the vehicle decodes a relay of (nearly) every beacon: {at_vehicle}");
    // Relays of the same transmission that do go out do not overlap in time, but for
    // starts in the same slot (equal counters: they cannot sense each other).
    let airtime = net.channel.scenario().phy.airtime;
    let overlapping =
        epochs.iter().filter(|v| v.windows(2).any(|w| w[1].0 != w[0].0 && w[1].0 - w[0].0 < airtime)).count();
    assert_eq!(overlapping, 0, "relays of one beacon overlap in {overlapping} beacons");
}

#[test]
fn the_first_versions_rsu_access_relays_in_lock_step() {
    // The same scenario with the first version's decisions (fixed RSU CW 15, energy-only
    // carrier sense at -85 dBm, no re-acknowledgement): the RSUs do not sense each
    // other, all four relay every beacon within 150 µs, their relays collide at the
    // vehicle, which never hears its implicit ACK and retransmits every beacon.
    let text = format!(
        "{ONE_VEHICLE_FOUR_RSUS}\n[rsus]\ncw_mode = \"fixed\"\ncw = 15\n[phy]\ncarrier_sense = \"energy\"\n\
         [relay]\nreack_duplicates = false\n"
    )
    .replace("[rsus]\ncw_mode", "[rsus]\ncount = 4\ncw_mode");
    let net = traced(scenario(&text));
    let f = net.channel.metrics.frames;
    let (epochs, at_vehicle) = relay_epochs(&net);
    assert!(f.relays >= 4 * f.beacons - 5, "every RSU relays every beacon: {f:?}");
    assert!(f.retransmissions >= f.beacons - 5, "a retransmission per beacon: {f:?}");
    assert!(at_vehicle <= 5, "the vehicle decodes (almost) none of the relays: {at_vehicle}");
    // The four relays of a beacon start within CW 15 × 10 µs = 150 µs of each other.
    let spread =
        |v: &Vec<(SimTime, NodeId)>| v.iter().map(|s| s.0).max().unwrap() - v.iter().map(|s| s.0).min().unwrap();
    let lock_step = epochs.iter().filter(|v| v.len() == 4 && spread(v) <= SimDuration::from_micros(150)).count();
    assert!(lock_step >= 95, "relayed in lock-step after {lock_step} of {} transmissions", epochs.len());
}

/// One vehicle at the origin and one RSU 270 m away (NLOS, σ = 4 dB i.i.d.). The
/// vehicle's 20 dBm reaches the RSU with a 15 dB margin (lost with probability 1e-4);
/// the RSU relays at a fixed 5 dBm, received at the decode threshold on average, so
/// each relay is lost at the vehicle with probability q ≈ 0.5, independently.
fn reack_case(reack: bool) -> (DirectNetwork, BTreeMap<u32, (u8, Option<u8>)>) {
    let text = format!(
        r#"
        duration_s = 120.0
        [area]
        radius_m = 300.0
        [vehicles]
        count = 1
        mobility = "static"
        positions = [[0.0, 0.0]]
        [rsus]
        count = 1
        positions = [[270.0, 0.0]]
        [propagation]
        los_model = "always-nlos"
        [mechanisms]
        rate_game = false
        power_game = false
        [power_game]
        default_power_dbm = 5.0
        [rate_game]
        initial_rate_hz = 2.0
        [relay]
        reack_duplicates = {reack}
        "#
    );
    let net = traced(scenario(&text));
    // Per beacon: the highest attempt the vehicle sent, and the attempt of the first
    // relay the vehicle decoded.
    let mut per: BTreeMap<u32, (u8, Option<u8>)> = BTreeMap::new();
    for (rx, d) in net.log.as_ref().unwrap() {
        if let Downlink::Rx(i) = d {
            let e = per.entry(i.frame.msg_id).or_insert((0, None));
            match (i.frame.kind, *rx) {
                (FrameKind::Beacon, 1) => e.0 = e.0.max(i.frame.attempt),
                (FrameKind::Relay, 0) => {
                    e.1.get_or_insert(i.frame.attempt);
                }
                _ => {}
            }
        }
    }
    (net, per)
}

#[test]
fn a_vehicle_whose_relay_was_lost_is_acknowledged_by_the_next_one() {
    let (net, per) = reack_case(true);
    let f = net.channel.metrics.frames;
    // The RSU relays every retransmission it decodes: one relay per transmission.
    assert!(f.relays + 3 >= f.beacons + f.retransmissions, "{f:?}");
    // The vehicle stops at the first relay it decodes: the last attempt it sent is the
    // one whose relay it decoded.
    let mut acked_after_retx = 0;
    for (msg, &(last, first_ack)) in &per {
        if let Some(a) = first_ack {
            assert_eq!(last, a, "beacon {msg}: retransmitted after the implicit ACK of attempt {a}");
            acked_after_retx += u32::from(a > 0);
        }
    }
    assert!(acked_after_retx > 20, "retransmissions were acknowledged: {acked_after_retx}");
    // Retransmissions per beacon: one per lost relay until one gets through, at most 3,
    // so E = q + q² + q³ with q the relay loss at the vehicle (every frame the vehicle
    // decodes is a relay of the RSU). For q = 0.5 the count has standard deviation 1.05:
    // over 240 beacons the mean has a standard error of 0.07; the bound is ~3.5 of them.
    let q = 1.0 - net.channel.metrics.receptions_at(0).unwrap().decoded as f64 / f.relays as f64;
    assert!((0.3..0.7).contains(&q), "setup: relay loss {q}");
    let expect = q + q.powi(2) + q.powi(3);
    let got = f.retransmissions as f64 / f.beacons as f64;
    assert!((got - expect).abs() < 0.25, "retransmissions per beacon {got} vs q + q² + q³ = {expect} (q = {q})");
}

#[test]
fn without_reacknowledgement_a_lost_relay_costs_every_retransmission() {
    // With reack_duplicates = false the RSU never relays a retransmission: a beacon
    // whose first relay was lost is retransmitted the maximum 3 times, all for nothing.
    let (net, per) = reack_case(false);
    let f = net.channel.metrics.frames;
    assert_eq!(f.relays, f.beacons, "one relay per beacon, never for a retransmission: {f:?}");
    let last_msg = *per.keys().last().unwrap();
    for (msg, &(last, first_ack)) in per.iter().filter(|(m, _)| **m < last_msg) {
        match first_ack {
            Some(a) => assert_eq!(a, 0, "beacon {msg}"),
            None => assert_eq!(last, 3, "beacon {msg}: its first relay lost, retransmitted 3 times"),
        }
    }
    let (net_reack, _) = reack_case(true);
    assert!(
        f.retransmissions > net_reack.channel.metrics.frames.retransmissions * 3 / 2,
        "{} vs {} with re-acknowledgement",
        f.retransmissions,
        net_reack.channel.metrics.frames.retransmissions
    );
}

fn run(text: &str) -> Summary {
    Summary::of(&direct::run(scenario(text), |_| true))
}

#[test]
fn drop_causes_add_up_to_the_lost_pairs() {
    for preset in
        ["paper-250m", "hidden-terminal-stress", "realistic-80211p", "etsi-highway", "baseline", "paper-1000m"]
    {
        // The default channel loses very little at 30 vehicles: a few seeds, so that the
        // causes are checked on runs that lost something.
        let mut lost_any = false;
        for seed in 1..=4 {
            let mut c = Config::preset(preset).unwrap();
            c.vehicles.count = 30;
            c.duration_s = 6.0;
            c.seed = seed;
            let s = Summary::of(&direct::run(Arc::new(Scenario::new(&c).unwrap()), |_| true));
            assert_eq!(s.drop_causes.total(), s.pairs.lost, "{preset}: {:?} vs {:?}", s.drop_causes, s.pairs);
            lost_any |= s.pairs.lost > 0;
            let blr = s.blr.unwrap();
            assert!((blr - s.pairs.lost as f64 / s.pairs.intended as f64).abs() < 1e-15);
        }
        assert!(lost_any, "{preset}: something was lost in one of the seeds");
    }
}

#[test]
fn mean_cw_counts_the_doubling_of_retransmissions() {
    // Two static vehicles, no RSU: no implicit ACK, so every beacon is sent 4 times
    // with CW 15, 31, 63, 127 (N_est = 1): mean 59 over the transmissions.
    let text =
        "duration_s = 20.0\n[vehicles]\ncount = 2\nmobility = \"static\"\npositions = [[0.0, 0.0], [50.0, 0.0]]\n\
                [rsus]\ncount = 0\n[rate_game]\ninitial_rate_hz = 2.0\n[mechanisms]\nrate_game = false\n";
    let s = run(text);
    assert!(s.frames.retransmissions >= 3 * (s.frames.beacons - 2), "{:?}", s.frames);
    assert!((s.mean_cw.unwrap() - 59.0).abs() < 1.0, "{:?}", s.mean_cw);
}

#[test]
fn prr_within_a_latency_budget_and_the_awareness_range() {
    // Vehicles at 0, 100 m and 400 m (deterministic LOS: all decodable, no RSUs, one
    // transmission each). Every pair is delivered in one access (< 2 ms), so the PRR
    // within 100 ms is 1, and within 0.1 ms (less than the 420 µs airtime) is 0.
    let base = "duration_s = 10.0\n[vehicles]\ncount = 3\nmobility = \"static\"\n\
                positions = [[0.0, 0.0], [100.0, 0.0], [400.0, 0.0]]\n[area]\nradius_m = 500.0\n[rsus]\ncount = 0\n\
                [propagation]\nlos_model = \"always-los\"\nlos_sigma_db = 0.0\n[mechanisms]\nrate_game = false\nretransmissions = false\n";
    let s = run(&format!("{base}[metrics]\nawareness_range_m = 250.0\n"));
    assert_eq!(s.blr, Some(0.0));
    assert_eq!(s.prr_within_budget, Some(1.0));
    // Within 250 m only the 0–100 m pair counts, both ways: 2 of the 6 directed pairs.
    let aw = s.awareness.pairs;
    assert_eq!(aw.intended * 3, s.pairs.intended, "{aw:?} vs {:?}", s.pairs);
    assert_eq!(s.awareness.blr, Some(0.0));
    let s = run(&format!("{base}[metrics]\nlatency_budget_ms = 0.1\n"));
    assert_eq!(s.prr_within_budget, Some(0.0));
    assert_eq!(s.blr, Some(0.0), "late for the budget is not lost");
}

#[test]
fn no_pair_evaluated_means_no_blr() {
    // One vehicle has no receiver; a run shorter than the deadline evaluates no beacon.
    let s = run("duration_s = 5.0\n[vehicles]\ncount = 1\nmobility = \"static\"\npositions = [[0.0, 0.0]]\n");
    assert_eq!((s.blr, s.pairs.intended), (None, 0));
    let s = run("duration_s = 0.9\n[vehicles]\ncount = 10\n");
    assert_eq!(s.blr, None);
    assert_eq!(s.prr_within_budget, None);
    let json = serde_json::to_value(&s).unwrap();
    assert!(json["blr"].is_null(), "null in summary.json, never 0");
}
