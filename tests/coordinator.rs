//! The step coordinator, on the direct transport where it costs no DDS: stepping later
//! instants in the same round (the lookahead of the ros2 transport at `--pace max`)
//! changes nothing a node or a user sees, and saves round trips.

mod common;

use common::scenario;
use v2x_core::direct::DirectNetwork;
use v2x_core::protocol::{Downlink, NodeId};

/// Every downlink in engine order, the summary's numbers, and the coordinator's counts.
fn run(text: &str, lookahead: bool) -> (Vec<(NodeId, Downlink)>, String, v2x_core::step::StepStats) {
    run_as(text, lookahead, false)
}

/// `run`, with the direct transport's extra steps of full mailboxes or without them.
fn run_as(text: &str, lookahead: bool, flush: bool) -> (Vec<(NodeId, Downlink)>, String, v2x_core::step::StepStats) {
    let sc = scenario(text);
    let mut net = DirectNetwork::new(sc).trace();
    if !flush {
        // Only the steps the protocol requires, as a networked run takes them.
        net = net.without_flush();
    }
    if lookahead {
        net = net.with_lookahead();
    }
    net.run_until_end(|_| true);
    let stats = net.step_stats().clone();
    let m = &net.channel.metrics;
    let numbers = format!(
        "{:?} {:?} {:?} {:?} {:?}",
        m.blr(),
        m.frames,
        m.delay_stats(),
        m.drop_causes(),
        m.cbr_mean().to_bits()
    );
    (net.log.take().expect("traced"), numbers, stats)
}

#[test]
fn lookahead_changes_no_delivery_and_saves_round_trips() {
    for (what, text) in [
        ("paper, 250 m", "duration_s = 4.0\nseed = 3\n"),
        ("paper, 1000 m", "duration_s = 4.0\nseed = 4\n[area]\nradius_m = 1000.0\n"),
        ("reactive DCC", "duration_s = 4.0\nseed = 5\nrate_policy = \"dcc-reactive\"\n"),
        (
            "LTE-V2X",
            "duration_s = 3.0\nseed = 6\n[rate_game]\ninitial_rate_hz = 10.0\n[mechanisms]\nadaptive_cw = false\nretransmissions = false\nrsu_relaying = false\nrate_game = false\npower_game = false\n[mac]\nkind = \"cv2x-sps\"\n",
        ),
    ] {
        let (plain, plain_numbers, plain_stats) = run(text, false);
        let (ahead, ahead_numbers, ahead_stats) = run(text, true);
        assert!(plain.len() > 10_000, "{what}: the run carries traffic ({} downlinks)", plain.len());
        assert!(plain == ahead, "{what}: the downlinks differ with lookahead");
        assert_eq!(plain_numbers, ahead_numbers, "{what}: the metrics differ with lookahead");
        // The same steps, at the same instants, in fewer round trips.
        assert_eq!(plain_stats.steps, ahead_stats.steps, "{what}: steps");
        assert_eq!(plain_stats.answer_instants, ahead_stats.answer_instants, "{what}: answer instants");
        assert_eq!(plain_stats.round_trips, plain_stats.answer_instants, "{what}: one round trip per instant without");
        if what == "LTE-V2X" {
            // An SPS radio never reports a busy medium (carrier sense is CSMA's), so the
            // window never opens: nothing is stepped ahead.
            assert_eq!(ahead_stats.round_trips, plain_stats.round_trips, "{what}");
            continue;
        }
        assert!(ahead_stats.steps_ahead > 0, "{what}: some instants were stepped ahead");
        assert!(ahead_stats.round_trips < plain_stats.round_trips, "{what}: {ahead_stats:?} vs {plain_stats:?}");
        assert!(ahead_stats.round_trips >= ahead_stats.bound_groups, "{what}: at least the upper bound's groups");
    }
}

#[test]
fn vehicles_are_stepped_at_their_timers_not_at_every_reception() {
    // 80 vehicles in 250 m decode nearly every frame: a transport that stepped each
    // receiver at each frame would step about 80 nodes per frame; the coordinator steps
    // a vehicle only when its own timer is due or it acts on its transmission's end.
    let (log, _, stats) = run("duration_s = 5.0\nseed = 9\n", false);
    let frames = log.iter().filter(|(_, d)| matches!(d, Downlink::TxEnded { .. })).count() as u64;
    let decoded = log.iter().filter(|(_, d)| matches!(d, Downlink::Rx(_))).count() as u64;
    assert!(decoded > 40 * frames, "{decoded} receptions of {frames} frames");
    assert!(stats.steps < decoded / 10, "{} steps for {decoded} receptions", stats.steps);
    assert_eq!(stats.answers, stats.steps + 84, "every step answered, and the end of the run for every node");
}

#[test]
fn extra_steps_of_full_mailboxes_change_nothing() {
    // The direct transport also steps a node whose mailbox holds FLUSH_AT deliveries
    // (a short mailbox stays in the cache): a node may be stepped at any instant.
    for (what, text) in [
        ("paper, 250 m", "duration_s = 4.0\nseed = 3\n"),
        (
            "paper, 500 m, 150 vehicles",
            "duration_s = 3.0\nseed = 8\n[vehicles]\ncount = 150\n[area]\nradius_m = 500.0\n",
        ),
        ("reactive DCC", "duration_s = 4.0\nseed = 5\nrate_policy = \"dcc-reactive\"\n"),
    ] {
        let (exact, exact_numbers, exact_stats) = run_as(text, false, false);
        let (flushed, flushed_numbers, flushed_stats) = run_as(text, false, true);
        assert!(flushed_stats.steps_flush > 0, "{what}: some mailboxes were flushed");
        assert_eq!(exact_stats.steps_flush, 0, "{what}");
        assert!(exact == flushed, "{what}: the downlinks differ with extra steps");
        assert_eq!(exact_numbers, flushed_numbers, "{what}: the metrics differ with extra steps");
    }
}
