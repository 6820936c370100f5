//! Metrics that separate rate from loss, against what a clear channel must give: the
//! beacons delivered per neighbour per second within the awareness range, the
//! inter-reception gaps there, and the peak age of information by distance.

mod common;

use common::scenario;
use v2x_core::direct;
use v2x_emu::lab::output::Summary;

/// Static vehicles on a deterministic LOS channel at a fixed rate, no RSUs, no
/// mechanisms: nothing is lost between vehicles within a few hundred metres.
fn clear(positions: &[(f64, f64)], rate_hz: f64, duration_s: f64) -> Summary {
    let ps: Vec<String> = positions.iter().map(|(x, y)| format!("[{x}, {y}]")).collect();
    let text = format!(
        "seed = 3\nduration_s = {duration_s}\nwarmup_s = 2.0\n[area]\nradius_m = 1000.0\n[vehicles]\ncount = {}\n\
         mobility = \"static\"\npositions = [{}]\n[rsus]\ncount = 0\n[rate_game]\ninitial_rate_hz = {rate_hz}\n\
         [propagation]\nlos_model = \"always-los\"\nlos_sigma_db = 0.0\n[mechanisms]\nadaptive_cw = false\n\
         retransmissions = false\nrsu_relaying = false\nrate_game = false\npower_game = false\n",
        positions.len(),
        ps.join(", ")
    );
    Summary::of(&direct::run(scenario(&text), |_| true))
}

#[test]
fn on_a_clear_channel_each_neighbour_is_heard_at_the_beacon_rate() {
    // Three vehicles within 250 m of each other, one 600 m away (out of the range, but
    // heard: LOS). Evaluated span: [2 s, 20 s − 1 s deadline) = 17 s; neighbour time
    // 3·2 ordered pairs · 17 s = 102 s.
    for rate in [10.0, 2.0] {
        let s = clear(&[(0.0, 0.0), (100.0, 0.0), (0.0, 120.0), (600.0, 0.0)], rate, 20.0);
        let a = &s.awareness;
        assert!((a.neighbour_s - 102.0).abs() < 1e-9, "neighbour time {}", a.neighbour_s);
        assert_eq!(a.pairs.lost, 0, "a clear channel");
        let per = a.delivered_per_neighbour_hz.unwrap();
        // Every beacon of the span delivered: rate per neighbour, to a beacon or so.
        assert!((per - rate).abs() <= rate / 17.0 + 1e-9, "{rate} Hz: {per} per neighbour per second");
        // Gaps of one beacon interval, none over 1 s.
        let gap = &a.inter_packet_gap_s;
        assert!((gap.mean - 1.0 / rate).abs() < 1e-3 && gap.p99 <= 1.0 / rate + 1e-3, "{rate} Hz: {gap:?}");
        assert_eq!(a.gaps_over_1s, Some(0.0));
        // Peak AoI by distance: the 100 m and 120 m links (bins from 100 m) are one
        // interval plus the airtime old at each update, and the 600 m link too.
        let bins: Vec<f64> = s.peak_aoi_by_distance.iter().map(|r| r.distance_from_m).collect();
        assert_eq!(bins, vec![100.0, 150.0, 500.0, 600.0], "{:?}", s.peak_aoi_by_distance);
        for r in &s.peak_aoi_by_distance {
            assert!((r.peak_aoi_s.mean - 1.0 / rate).abs() < 2e-3, "{rate} Hz, {} m: {:?}", r.distance_from_m, r);
        }
    }
}

#[test]
fn a_system_that_sends_less_loses_fewer_pairs_but_tells_its_neighbours_less() {
    // 2 Hz and 10 Hz on the same clear channel: the BLR is 0 for both, and only the
    // delivered rate tells them apart.
    let ps = [(0.0, 0.0), (50.0, 0.0), (100.0, 0.0)];
    let (slow, fast) = (clear(&ps, 2.0, 12.0), clear(&ps, 10.0, 12.0));
    assert_eq!((slow.blr, fast.blr), (Some(0.0), Some(0.0)));
    let (a, b) =
        (slow.awareness.delivered_per_neighbour_hz.unwrap(), fast.awareness.delivered_per_neighbour_hz.unwrap());
    assert!(b > 4.0 * a, "{b} vs {a}");
}
