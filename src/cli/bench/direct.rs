//! The direct transport's tables: the standard cases against the arithmetic floor,
//! the cost of recording, and the compared systems.

use super::targets::Measured;
use super::{best_direct_run, link_floor_s, peak_rss_mb, scenario, BenchArgs};
use anyhow::{bail, Result};
use std::sync::Arc;
use std::time::Instant;
use v2x_core::direct;
use v2x_core::scenario::Scenario;

/// Cases whose plain run takes less than this get one more run with lookahead, for the
/// round trips a networked transport needs [s].
const LOOKAHEAD_RUN_MAX_S: f64 = 10.0;

/// Every direct table.
pub(super) fn run(a: &BenchArgs, m: &mut Measured) -> Result<()> {
    cases(a, m)?;
    recording(a)?;
    systems(a)
}

/// The protocol's counts from a run with the coordinator's lookahead (which steps only
/// the nodes the protocol requires, as ros2 does): answer instants, the upper bound's
/// groups, round trips.
fn protocol_counts(sc: &Arc<Scenario>) -> (u64, u64, u64) {
    let mut net = direct::DirectNetwork::new(sc.clone()).with_lookahead();
    net.run_until_end(|_| true);
    let st = net.step_stats();
    (st.answer_instants, st.bound_groups, st.round_trips)
}

/// The standard cases, single thread, against the arithmetic floor.
fn cases(a: &BenchArgs, m: &mut Measured) -> Result<()> {
    println!(
        "direct transport, single thread, {} s simulated per case (10 000 vehicles: 2 s), best of {}",
        a.duration, a.repeat
    );
    println!(
        "{:>8} {:>8} {:>6} {:>9} {:>9} {:>8} {:>10} {:>8} {:>8} {:>7} {:>9} {:>9} {:>9}",
        "vehicles",
        "radius_m",
        "sim_s",
        "wall_s",
        "RTF",
        "frames",
        "links/s",
        "floor_s",
        "x_floor",
        "rss_mb",
        "answers",
        "la_bound",
        "round_trips"
    );
    let mut cases = vec![(20u32, 250.0, a.duration), (80, 250.0, a.duration), (80, 1000.0, a.duration)];
    cases.extend([(200, 500.0, a.duration), (500, 500.0, a.duration), (1000, 1000.0, a.duration)]);
    if a.scale {
        cases.push((10_000, 3162.0, 2.0));
    }
    for (v, r, dur) in cases {
        let mut sc = scenario(a, v, r)?;
        if dur != a.duration {
            let mut c = sc.config().clone();
            c.duration_s = dur;
            sc = Arc::new(Scenario::new(&c)?);
        }
        let (best, net) = best_direct_run(&sc, a.repeat);
        let frames = net.channel.metrics.frames.transmitted;
        // What the ros2 transport needs: one more run, where cheap (the timed run also
        // steps nodes whose mailbox is full, which the protocol does not require).
        let rounds = if best < LOOKAHEAD_RUN_MAX_S {
            let (a, b, c) = protocol_counts(&sc);
            (a.to_string(), b.to_string(), c.to_string())
        } else {
            ("-".to_string(), "-".to_string(), "-".to_string())
        };
        let links = frames as f64 * (f64::from(sc.nodes()) - 1.0);
        let floor = link_floor_s(&sc, links);
        println!(
            "{:>8} {:>8} {:>6} {:>9.3} {:>9.2} {:>8} {:>10.3e} {:>8.3} {:>8.2} {:>7.0} {:>9} {:>9} {:>9}",
            v,
            r,
            dur,
            best,
            dur / best,
            frames,
            links / best,
            floor,
            best / floor,
            peak_rss_mb(),
            rounds.0,
            rounds.1,
            rounds.2
        );
        match v {
            80 if r == 250.0 => m.direct_80 = Some((best, floor)),
            1000 => m.direct_1000 = Some((best, floor, dur)),
            10_000 => m.direct_10k = Some((best, floor, dur, peak_rss_mb())),
            _ => {}
        }
    }
    println!("floor_s: the link arithmetic alone for the same links (distance, the link's draws, path loss and gain) in one thread; x_floor = wall_s / floor_s; rss_mb: the bench process's peak so far");
    println!("answers: instants at which a node must answer (the ros2 round trips without lookahead, as the step coordinator decides them); la_bound: those instants grouped while no channel event happens (an upper bound of what a lookahead saves); round_trips: with the coordinator's lookahead, what ros2 at --pace max needs (all three from one more run that steps only what the protocol requires, cases under {LOOKAHEAD_RUN_MAX_S} s only)");
    Ok(())
}

/// The cost of recording (run --record), side by side with the same run without.
fn recording(a: &BenchArgs) -> Result<()> {
    println!(
        "recording (run --record: MCAP, zstd chunks), direct transport, {} s simulated, best of {}",
        a.duration, a.repeat
    );
    println!(
        "{:>8} {:>8} {:>9} {:>11} {:>9} {:>10} {:>8} {:>11}",
        "vehicles", "radius_m", "wall_s", "wall_rec_s", "overhead", "messages", "mcap_mb", "us_per_msg"
    );
    for (v, r) in [(20u32, 250.0), (80, 250.0)] {
        let sc = scenario(a, v, r)?;
        let (mut plain, mut rec) = (f64::INFINITY, f64::INFINITY);
        let mut info = (0u64, 0.0);
        let dir = std::env::temp_dir().join(format!("v2x-emu-bench-bag-{}", std::process::id()));
        for _ in 0..a.repeat.max(1) {
            let t0 = Instant::now();
            let _ = direct::run(sc.clone(), |_| true);
            plain = plain.min(t0.elapsed().as_secs_f64());
            let t0 = Instant::now();
            let mut sinks = v2x_core::stream::Sinks::default();
            sinks.0.push(Box::new(v2x_record::bag::BagWriter::create(&dir, sc.clone())?));
            let res = direct::run_with(sc.clone(), sinks, |_| true);
            rec = rec.min(t0.elapsed().as_secs_f64());
            if let Some(e) = res.sink_error {
                bail!("bench recording: {e}");
            }
            let meta = std::fs::read_to_string(dir.join(v2x_record::bag::METADATA_FILE))?;
            let messages = meta
                .lines()
                .find_map(|l| l.trim().strip_prefix("message_count: "))
                .and_then(|n| n.parse().ok())
                .unwrap_or(0);
            let mb = std::fs::metadata(dir.join(v2x_record::bag::MCAP_FILE))?.len() as f64 / 1e6;
            info = (messages, mb);
        }
        let _ = std::fs::remove_dir_all(&dir);
        println!(
            "{:>8} {:>8} {:>9.3} {:>11.3} {:>8.1}x {:>10} {:>8.1} {:>11.2}",
            v,
            r,
            plain,
            rec,
            rec / plain,
            info.0,
            info.1,
            (rec - plain) * 1e6 / info.0.max(1) as f64
        );
    }
    Ok(())
}

/// The compared systems (sweep variants) on the same 80-vehicle scenario.
fn systems(a: &BenchArgs) -> Result<()> {
    println!(
        "systems (sweep variants), 80 vehicles, 250 m, direct transport, {} s simulated, best of {}",
        a.duration, a.repeat
    );
    println!("{:>14} {:>9} {:>9} {:>8} {:>10}", "variant", "wall_s", "RTF", "frames", "downlinks");
    for variant in ["adaptive", "baseline", "dcc-reactive", "dcc-adaptive", "cv2x-sps"] {
        let mut c = scenario(a, 80, 250.0)?.config().clone();
        v2x_emu::lab::sweep::apply_variant(&mut c, variant);
        let sc = Arc::new(Scenario::new(&c)?);
        let (best, net) = best_direct_run(&sc, a.repeat);
        let (frames, downs) = (net.channel.metrics.frames.transmitted, net.downlinks);
        println!("{:>14} {:>9.3} {:>9.1} {:>8} {:>10}", variant, best, a.duration / best, frames, downs);
    }
    println!("downlinks: what the channel handed the nodes (frames decoded, transmission events, CBR reports, SPS sensing reports): each a DDS item on the ros2 transport");
    Ok(())
}
