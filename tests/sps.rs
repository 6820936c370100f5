//! LTE-V2X mode 4 (sensing-based SPS), black box on static scenarios (direct transport):
//! UEs that sense each other never share a resource, hidden UEs collide at the rate the
//! selection rule predicts, the reselection counter expires and keeps the resource with
//! probability p_keep, and the combinations SPS does not take are refused by name. (The
//! ros2 transport's identical results with SPS are in `tests/ros2_transport.rs`.)

use std::collections::BTreeMap;
use std::sync::Arc;
use v2x_core::config::Config;
use v2x_core::direct::{self, DirectNetwork};
use v2x_core::protocol::Downlink;
use v2x_core::scenario::Scenario;

fn scenario(positions: &[(f64, f64)], extra: &str, duration_s: f64, seed: u64) -> Arc<Scenario> {
    let ps: Vec<String> = positions.iter().map(|(x, y)| format!("[{x}, {y}]")).collect();
    let text = format!(
        "seed = {seed}\nduration_s = {duration_s}\n\
         [vehicles]\ncount = {}\nmobility = \"static\"\npositions = [{}]\n[rsus]\ncount = 0\n\
         [propagation]\nlos_model = \"always-nlos\"\nnlos_sigma_db = 0.0\n\
         [mechanisms]\nadaptive_cw = false\nretransmissions = false\nrsu_relaying = false\nrate_game = false\npower_game = false\n\
         {extra}\n",
        positions.len(),
        ps.join(", ")
    );
    let c = Config::from_toml_str(&text, "test").unwrap();
    Arc::new(Scenario::new(&c).unwrap())
}

/// Each vehicle's resources as the others sensed them: (subframe, first subchannel) of
/// every transmission, by sender, in order (deduplicated over the receivers).
fn resources(net: &DirectNetwork) -> BTreeMap<u32, Vec<(u64, u16)>> {
    let mut by: BTreeMap<u32, Vec<(u64, u16)>> = BTreeMap::new();
    for (_, d) in net.log.as_ref().unwrap() {
        if let Downlink::Sensed(s) = d {
            let v = by.entry(s.sender).or_default();
            let r = (s.grant.subframe, s.grant.subchannel);
            if v.last() != Some(&r) {
                v.push(r);
            }
        }
    }
    by
}

/// How often a sender's resource changed (its phase in the 100 ms period or its
/// subchannel), per transmission.
fn changes(rs: &[(u64, u16)]) -> usize {
    rs.windows(2).filter(|w| (w[0].0 % 100, w[0].1) != (w[1].0 % 100, w[1].1)).count()
}

#[test]
fn ues_that_sense_each_other_never_share_a_resource() {
    // Two UEs 20 m apart, reselecting whenever their counters expire (p_keep = 0): in
    // 300 s each selects ~300 times, each time excluding the other's announced resource.
    let sc = scenario(&[(0.0, 0.0), (20.0, 0.0)], "[mac]\nkind = \"cv2x-sps\"\n[mac.sps]\np_keep = 0.0\n", 300.0, 4);
    let mut net = DirectNetwork::new(sc).trace();
    net.run_until_end(|_| true);
    let rs = resources(&net);
    let (a, b) = (&rs[&0], &rs[&1]);
    assert!(changes(a) > 200 && changes(b) > 200, "reselections: {} and {}", changes(a), changes(b));
    assert_eq!(net.channel.stats.resource_overlaps, 0, "no resource shared");
    // The same subframe on other subchannels is allowed by the standard (R_x,y is
    // excluded only where it overlaps an announced resource): the two then miss each
    // other (half duplex). It is rare.
    let m = &net.channel.metrics;
    let causes = m.drop_causes();
    assert!(causes.half_duplex < m.frames.transmitted / 20, "{causes:?}");
    // With sensing off in effect (an RSRP threshold no UE exceeds, and a choice among
    // every candidate), the same two UEs do collide.
    let blind = scenario(
        &[(0.0, 0.0), (20.0, 0.0)],
        "[mac]\nkind = \"cv2x-sps\"\n[mac.sps]\np_keep = 0.0\nrsrp_threshold_dbm = 0.0\nmin_candidate_fraction = 1.0\n",
        300.0,
        4,
    );
    let r = direct::run(blind, |_| true);
    assert!(r.stats.resource_overlaps > 0, "blind selection shares resources");
}

#[test]
fn hidden_ues_collide_at_the_rate_the_selection_rule_predicts() {
    // A and C 12 m apart with path-loss exponent 8 cannot sense each other (−114.2 dBm,
    // under the −113.4 dBm floor); B between them decodes both (−90 dBm, 13 dB SNR). A and
    // C each avoid B's resource (its energy ranks it out of the lowest-RSSI fifth) and
    // their own subframe, and pick at random among the rest, so their reservations overlap with probability P(same subframe phase) ×
    // P(their 2-subchannel windows among 4 positions overlap) = 1/100 × 10/16 = 1/160.
    // Each overlap loses both beacons at B (0 dB SINR).
    let extra = "[mac]\nkind = \"cv2x-sps\"\n[mac.sps]\np_keep = 0.0\n";
    let sc = scenario(&[(-6.0, 0.0), (0.0, 0.0), (6.0, 0.0)], extra, 20_000.0, 8);
    let mut c = sc.config().clone();
    c.propagation.nlos_exponent = 8.0;
    let sc = Arc::new(Scenario::new(&c).unwrap());
    let r = direct::run(sc, |_| true);
    let causes = r.metrics.drop_causes();
    let beacons = r.metrics.frames.beacons as f64;
    // A's and C's beacons at B: 2/3 of all beacons.
    let rate = causes.sinr_collision as f64 / (beacons * 2.0 / 3.0);
    let want = 1.0 / 160.0;
    eprintln!("collision rate at B {rate:.5} (predicted {want:.5}), causes {causes:?}");
    assert!((rate / want - 1.0).abs() < 0.25, "collision rate at B {rate}, predicted {want}");
    // Every such loss comes from a shared resource (an overlap of A's and C's loses two
    // pairs at B; B's own overlaps with A or C are half-duplex losses instead).
    assert!(causes.sinr_collision <= 2 * r.stats.resource_overlaps, "{causes:?}");
    // Nothing else is lost between A or C and B, and A and C never hear each other.
    assert!(causes.below_snr as f64 >= 2.0 * beacons / 3.0 * 0.99, "{causes:?}");
}

#[test]
fn the_counter_expires_and_the_resource_is_kept_with_probability_p_keep() {
    // A counter uniform in [5, 15] expires every 10 transmissions on average; each
    // expiry reselects with probability 1 − p_keep, and a reselection always moves the
    // resource (its own subframe is excluded). So the resource changes (1 − p_keep)/10
    // times per transmission.
    for (p_keep, seed) in [(0.8, 1), (0.0, 2)] {
        let extra = format!("[mac]\nkind = \"cv2x-sps\"\n[mac.sps]\np_keep = {p_keep}\n");
        let sc = scenario(&[(0.0, 0.0), (20.0, 0.0)], &extra, 600.0, seed);
        let mut net = DirectNetwork::new(sc).trace();
        net.run_until_end(|_| true);
        let rs = resources(&net);
        let a = &rs[&0];
        let per_tx = changes(a) as f64 / a.len() as f64;
        let want = (1.0 - p_keep) / 10.0;
        let sd = (want / a.len() as f64).sqrt();
        assert!((per_tx - want).abs() < 4.0 * sd, "p_keep {p_keep}: {per_tx} changes per tx, want {want}");
    }
}

#[test]
fn sps_refuses_what_it_does_not_combine_with() {
    let bad = |extra: &str, key: &str| {
        let text = format!("{extra}\n[mac]\nkind = \"cv2x-sps\"\n");
        let e = Config::from_toml_str(&text, "test").unwrap().validate().unwrap_err().to_string();
        assert!(e.contains(key), "{extra}: {e}");
    };
    let off = "[mechanisms]\nadaptive_cw = false\nretransmissions = false\nrsu_relaying = false\npower_game = false\n";
    // The paper's defaults turn the CSMA mechanisms on: each one is named.
    bad("", "mechanisms.adaptive_cw");
    bad("[mechanisms]\nadaptive_cw = false\n", "mechanisms.retransmissions");
    bad(&format!("rate_policy = \"dcc-reactive\"\n{off}"), "rate_policy");
    bad(&format!("{off}[rate_game]\nrates_hz = [4.0, 10.0]\n"), "rate_game.rates_hz[0]");
    bad(&format!("{off}[phy]\nbeacon_bytes = 2000\n"), "phy.beacon_bytes");
    bad(&format!("{off}[mac.sps]\nt2_ms = 10\n"), "mac.sps.t2_ms");
    // The rate game with reservation intervals of 500, 200 and 100 ms is fine.
    let ok = format!("[mac]\nkind = \"cv2x-sps\"\n{off}");
    Config::from_toml_str(&ok, "test").unwrap().validate().unwrap();
}
