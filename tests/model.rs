//! Whole-model checks on the direct transport: determinism at the library level,
//! black-box scenarios from config alone, mobility properties.

use proptest::prelude::*;
use std::sync::Arc;
use v2x_core::config::Config;
use v2x_core::direct;
use v2x_core::mobility::{Grid, Manhattan, ManhattanParams};
use v2x_core::rng::{node_rng, Stream};
use v2x_core::scenario::Scenario;
use v2x_core::time::SimTime;
use v2x_emu::lab::output::Summary;

fn run(c: &Config) -> Summary {
    let r = direct::run(Arc::new(Scenario::new(c).unwrap()), |_| true);
    Summary::of(&r)
}

fn json_without_wall(s: &Summary) -> serde_json::Value {
    let mut v = serde_json::to_value(s).unwrap();
    v.as_object_mut().unwrap().remove("wall_time_s");
    v
}

#[test]
fn every_mechanism_on_is_deterministic_at_every_radius() {
    for r in [250.0, 1000.0] {
        let mut c = Config::default();
        c.vehicles.count = 25;
        c.duration_s = 5.0;
        c.area.radius_m = r;
        assert_eq!(json_without_wall(&run(&c)), json_without_wall(&run(&c)), "radius {r}");
    }
}

#[test]
fn dense_static_cluster_drives_the_rate_game_to_2_hz() {
    // 50 vehicles within 40 m, deterministic LOS: everyone hears everyone, N_est ≈ 49.
    let ps: Vec<String> =
        (0..50).map(|i| format!("[{}, {}]", f64::from(i % 10) * 4.0, f64::from(i / 10) * 4.0)).collect();
    let text = format!(
        "duration_s = 6.0\n[vehicles]\ncount = 50\nmobility = \"static\"\npositions = [{}]\n[rsus]\ncount = 0\n\
         [propagation]\nlos_model = \"always-los\"\nlos_sigma_db = 0.0\n",
        ps.join(", ")
    );
    let s = run(&Config::from_toml_str(&text, "t").unwrap());
    // 10 Hz until each vehicle's first game at 1 s + φ (φ uniform in [0, 1 s) on its
    // own clock), 2 Hz after: E[10·(1 + φ) + 2·(5 − φ)] / 6 = (15 + 9) / 6 = 4.0 Hz.
    assert!((s.mean_beacon_rate_hz - 4.0).abs() < 0.2, "{}", s.mean_beacon_rate_hz);
    assert!(s.mean_n_est.unwrap() > 40.0, "{:?}", s.mean_n_est);
    assert!(s.blr.unwrap() < 0.02, "in carrier-sense range of each other, losses are rare: {:?}", s.blr);
}

#[test]
fn baseline_sends_every_beacon_once_at_10_hz() {
    let mut c = Config::preset("baseline").unwrap();
    c.vehicles.count = 20;
    c.duration_s = 5.0;
    let s = run(&c);
    assert_eq!(s.frames.retransmissions, 0);
    assert_eq!(s.frames.relays, 0);
    assert!((s.mean_beacon_rate_hz - 10.0).abs() < 0.05);
    assert_eq!(s.mean_cw, Some(15.0), "no doubling without retransmissions");
    assert_eq!(s.mean_rsu_power_dbm, Some(23.0));
}

#[test]
fn two_isolated_vehicles_in_range_lose_nothing() {
    let text =
        "duration_s = 10.0\n[vehicles]\ncount = 2\nmobility = \"static\"\npositions = [[0.0, 0.0], [100.0, 0.0]]\n\
                [rsus]\ncount = 0\n[propagation]\nlos_model = \"always-nlos\"\nnlos_sigma_db = 0.0\n\
                [mechanisms]\nrate_game = false\nretransmissions = false\n";
    let s = run(&Config::from_toml_str(text, "t").unwrap());
    assert_eq!(s.blr, Some(0.0));
    assert!(s.delay_s.p99 < 0.002, "one access delay, no queueing: {:?}", s.delay_s);
    assert!((s.delay_s.p50 - 0.000420).abs() < 0.0006);
    // Out of range (1500 m NLOS): everything lost, all below SNR.
    let far = text.replace("[100.0, 0.0]", "[1500.0, 0.0]").replace("duration_s", "[area]\nradius_m = 1600.0\n#");
    let far = format!("duration_s = 10.0\n{far}");
    let s = run(&Config::from_toml_str(&far, "t").unwrap());
    assert_eq!(s.blr, Some(1.0));
    assert_eq!(s.drop_causes.sinr_collision, 0);
    assert_eq!(s.drop_causes.below_snr, s.pairs.lost, "every lost pair is below SNR");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn vehicles_stay_on_streets_inside_the_circle(seed in any::<u64>(), radius in 70.0f64..1500.0, redraw in any::<bool>()) {
        let mut v = Config::default().vehicles;
        if redraw {
            v.boundary = v2x_core::config::BoundaryRule::Redraw;
            v.redraw_speed_at_intersection = true;
        }
        let p = ManhattanParams::new(Grid { radius_m: radius, spacing_m: 60.0 }, &v);
        let mut m = Manhattan::place(&p, node_rng(seed, Stream::Mobility, 0));
        let mut k = m.kinematics();
        let inside = |x: f64, y: f64| x.hypot(y) <= radius + 1e-6;
        prop_assert!(p.grid.on_street(k.x_m, k.y_m) && inside(k.x_m, k.y_m));
        for _ in 0..300 {
            let t_next = m.next_event();
            prop_assert!(t_next > k.t);
            // Anywhere along the segment, not only at its ends.
            for f in [0.25, 0.5, 0.75] {
                let t = SimTime(k.t.0 + ((t_next.0 - k.t.0) as f64 * f) as u64);
                let (x, y) = k.position_at(t);
                prop_assert!(p.grid.on_street(x, y), "off street at ({}, {})", x, y);
                prop_assert!(inside(x, y), "outside at ({}, {})", x, y);
            }
            let speed = k.speed_mps();
            prop_assert!((5.0 - 1e-9..=25.0 + 1e-9).contains(&speed));
            prop_assert!(k.vx_mps == 0.0 || k.vy_mps == 0.0, "moves along one axis");
            k = m.advance(&p);
            prop_assert!(p.grid.on_street(k.x_m, k.y_m) && inside(k.x_m, k.y_m));
        }
    }
}

#[test]
fn turn_probabilities_are_respected() {
    // Far from the boundary, the fractions of straight/left/right follow 0.70/0.15/0.15.
    let p = ManhattanParams::new(Grid { radius_m: 100_000.0, spacing_m: 60.0 }, &Config::default().vehicles);
    let (mut st, mut turns) = (0, 0);
    for seed in 0..40 {
        let mut m = Manhattan::place(&p, node_rng(seed, Stream::Mobility, 0));
        let mut k = m.advance(&p); // now at an intersection (or the first waypoint)
        for _ in 0..200 {
            let before = ((k.vx_mps / k.speed_mps()).round() as i8, (k.vy_mps / k.speed_mps()).round() as i8);
            k = m.advance(&p);
            let after = ((k.vx_mps / k.speed_mps()).round() as i8, (k.vy_mps / k.speed_mps()).round() as i8);
            if before == after {
                st += 1;
            } else {
                turns += 1;
            }
        }
    }
    let frac = f64::from(st) / f64::from(st + turns);
    assert!((frac - 0.70).abs() < 0.02, "straight fraction {frac}");
}
