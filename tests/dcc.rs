//! ETSI DCC as beacon-rate policies, black box on static scenarios (direct transport):
//! the CBR each vehicle is told is its own radio's, the reactive state machine walks
//! its states exactly as TS 102 687 says when the CBR crosses the thresholds, and
//! LIMERIC settles at its equilibrium CBR. (The ros2 transport's identical results with
//! DCC are in `tests/ros2_transport.rs`.)

use std::sync::Arc;
use v2x_core::config::{Config, DccAdaptiveConfig, DccReactiveConfig};
use v2x_core::direct::DirectNetwork;
use v2x_core::policy::dcc::{Limeric, ReactiveDcc};
use v2x_core::protocol::{Downlink, NodeId};
use v2x_core::scenario::Scenario;
use v2x_core::time::{SimDuration, SimTime};

/// `n` static vehicles 2 m apart on a square grid (everyone senses everyone far above
/// −85 dBm), no RSUs, plain CSMA (fixed CW 15, no retransmissions), the given policy and
/// beacon size.
fn cluster(n: u32, beacon_bytes: u32, policy: &str, duration_s: f64, seed: u64) -> Arc<Scenario> {
    let side = f64::from(n).sqrt().ceil() as u32;
    let ps: Vec<String> =
        (0..n).map(|i| format!("[{}, {}]", f64::from(i % side) * 2.0, f64::from(i / side) * 2.0)).collect();
    let text = format!(
        "seed = {seed}\nduration_s = {duration_s}\nrate_policy = \"{policy}\"\n\
         [vehicles]\ncount = {n}\nmobility = \"static\"\npositions = [{}]\n[rsus]\ncount = 0\n\
         [phy]\nbeacon_bytes = {beacon_bytes}\n\
         [propagation]\nlos_model = \"always-los\"\nlos_sigma_db = 0.0\n\
         [mechanisms]\nadaptive_cw = false\nretransmissions = false\nrsu_relaying = false\npower_game = false\n",
        ps.join(", ")
    );
    let c = Config::from_toml_str(&text, "test").unwrap();
    Arc::new(Scenario::new(&c).unwrap())
}

/// Run to the end, calling `at_window(net, t, cbrs)` after each instant that ends a DCC
/// window, with every vehicle's CBR of that window (by vehicle id).
fn run_windows(sc: Arc<Scenario>, mut at_window: impl FnMut(&mut DirectNetwork, SimTime, &[f64])) -> DirectNetwork {
    let end = sc.end;
    let v = sc.vehicles as usize;
    let mut net = DirectNetwork::new(sc).trace();
    let mut seen = 0;
    while let Some(t) = net.next_time() {
        if t >= end {
            break;
        }
        net.step(t);
        let log = net.log.as_ref().unwrap();
        let mut cbrs = vec![f64::NAN; v];
        let mut any = false;
        for (id, d) in &log[seen..] {
            if let Downlink::Cbr { t: wt, cbr } = d {
                assert_eq!(*wt, t, "a window's CBR is delivered at its end");
                assert!((*id as usize) < v, "CBR goes to vehicles only: node {id}");
                cbrs[*id as usize] = *cbr;
                any = true;
            }
        }
        seen = log.len();
        if any {
            assert!(cbrs.iter().all(|c| (0.0..=1.0).contains(c)), "every vehicle's CBR at {t}: {cbrs:?}");
            at_window(&mut net, t, &cbrs);
        }
    }
    net.channel.finish(end);
    net
}

fn rate_of(net: &mut DirectNetwork, id: NodeId) -> f64 {
    net.nodes[id as usize].vehicle_mut().unwrap().rate_hz()
}

#[test]
fn reactive_dcc_walks_its_states_as_the_cbr_crosses_the_thresholds() {
    // 100 vehicles sending 1000-byte beacons (1.35 ms on air): at 10 Hz the channel
    // saturates, so the machine climbs; fewer beacons lower the CBR, and it settles where
    // its own load keeps the CBR inside a state's range.
    let sc = cluster(100, 1000, "dcc-reactive", 12.0, 3);
    let c = DccReactiveConfig::default();
    let v = sc.vehicles;
    let mut replay: Vec<ReactiveDcc> = (0..v).map(|_| ReactiveDcc::new(&c, 1.0, 10.0)).collect();
    let mut walk: Vec<usize> = vec![0];
    let mut told: Vec<f64> = vec![];
    let net = run_windows(sc.clone(), |net, t, cbrs| {
        told.push(cbrs.iter().sum::<f64>() / f64::from(v));
        for j in 0..v {
            let m = &mut replay[j as usize];
            let before = m.state();
            m.observe(cbrs[j as usize]);
            let after = m.update();
            assert!(before.abs_diff(after) <= 1, "vehicle {j} at {t}: state {before} -> {after}, not a neighbour");
            // The vehicle's rate is the standard's machine fed its own measurements.
            assert_eq!(rate_of(net, j), m.rate_hz(), "vehicle {j} at {t} (state {after})");
        }
        if walk.last() != Some(&replay[0].state()) {
            walk.push(replay[0].state());
        }
    });
    // A report at the end of every window but the last (the run ends with it).
    assert_eq!(told.len(), 119);
    // What the vehicles were told is the channel's CBR meter, window by window.
    let meter = net.channel.metrics.cbr_by_window();
    for (k, (a, b)) in told.iter().zip(&meter).enumerate() {
        assert!((a - b).abs() < 1e-9, "window {k}: vehicles told {a}, meter {b}");
    }
    eprintln!("vehicle 0's walk: {walk:?}; CBR by window: {:?}", &meter[..20]);
    // It climbed from Relaxed through the Active states, one at a time.
    assert!(walk.starts_with(&[0, 1, 2, 3]), "vehicle 0's walk: {walk:?}");
}

#[test]
fn limeric_settles_at_its_equilibrium_cbr() {
    // 40 vehicles, 1500-byte beacons (2.02 ms on air). LIMERIC's fixed point with N
    // stations that all sense each other is CBR* = CBR_target·Nβ/(α + Nβ) = 0.51, at
    // δ* = CBR*/N = 0.01275, i.e. δ*/T_on = 6.3 Hz (inside the CAM bounds, no clamp).
    let sc = cluster(40, 1500, "dcc-adaptive", 40.0, 5);
    let p = DccAdaptiveConfig::default();
    let n = sc.vehicles;
    let want = Limeric::equilibrium_cbr(&p, f64::from(n));
    assert!((want - 0.51).abs() < 1e-9, "{want}");
    let t_on = sc.phy.airtime.as_secs_f64();
    let want_rate = want / f64::from(n) / t_on;
    let from = SimTime::ZERO + SimDuration::from_secs_f64(20.0);
    let (mut sum, mut count) = (0.0, 0);
    let mut rates = vec![];
    let mut net = run_windows(sc.clone(), |net, t, cbrs| {
        if t >= from {
            sum += cbrs.iter().sum::<f64>() / f64::from(n);
            count += 1;
        }
        if t.as_secs_f64() > 39.9 {
            rates = (0..n).map(|j| rate_of(net, j)).collect();
        }
    });
    let mean = sum / f64::from(count);
    // Tolerance: frames that overlap (same-slot starts) count once in the busy time,
    // which the closed form ignores; and the CBR fluctuates by a beacon or two per
    // window. Measured: 0.507 (seed 5).
    assert!((mean - want).abs() < 0.03, "mean CBR over 20..40 s: {mean}, equilibrium {want}");
    for (j, r) in rates.iter().enumerate() {
        assert!((r / want_rate - 1.0).abs() < 0.1, "vehicle {j}: {r} Hz, equilibrium {want_rate} Hz");
    }
    // Every vehicle runs its own loop on its own measurements, and they agree.
    let spread = rates.iter().copied().fold(f64::MIN, f64::max) - rates.iter().copied().fold(f64::MAX, f64::min);
    assert!(spread < 0.1 * want_rate, "rates {rates:?}");
    assert!(rate_of(&mut net, 0) > 1.0);
}

#[test]
fn dcc_needs_a_rate_policy_and_names_bad_tables() {
    let bad = |text: &str, key: &str| {
        let c = Config::from_toml_str(text, "test").unwrap();
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains(key), "{text}: {e}");
    };
    bad("rate_policy = \"dcc-reactive\"\n[mechanisms]\nrate_game = false\n", "rate_policy");
    bad("[dcc.reactive]\ncbr_thresholds = [0.3, 0.2, 0.5, 0.6]\n", "dcc.reactive.cbr_thresholds[1]");
    bad("[dcc.reactive]\ncbr_thresholds = [0.3]\n", "dcc.reactive.cbr_thresholds");
    bad("[dcc.adaptive]\ndelta_max = 0.0001\n", "dcc.adaptive.delta_max");
    bad("[dcc]\nmax_rate_hz = 0.5\n", "dcc.max_rate_hz");
    let e = Config::from_toml_str("rate_policy = \"dcc\"\n", "test").unwrap_err().to_string();
    assert!(e.contains("rate_policy") && e.contains("dcc-reactive"), "{e}");
    // The default rate policy follows mechanisms.rate_game.
    let c = Config::from_toml_str("[mechanisms]\nrate_game = false\n", "test").unwrap();
    assert_eq!(c.rate_policy().as_str(), "fixed");
    assert_eq!(Config::default().rate_policy().as_str(), "game");
}
