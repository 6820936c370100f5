//! The ROS 2 transport, black box: identical science to the direct transport, a
//! stalled node ends the run with an error naming it, Ctrl-C writes partial outputs,
//! pacing, and the independent-DDS interop peer.
//!
//! Every process that speaks DDS runs inside `../shared/tools/lo-netns` (a network
//! namespace holding only loopback) unless the tests already run inside one.

mod common;

use common::{bin, dds, python_peer, science, summary};
use std::path::Path;
use std::process::{Command, Output};
use std::time::{Duration, Instant};

/// A DDS domain of its own for each test, so tests running in parallel in one network
/// namespace never see each other's traffic.
fn domain(c: &mut Command, id: u16) -> &mut Command {
    c.env("ROS_DOMAIN_ID", id.to_string())
}

fn run(transport: &str, dir: &Path, extra: &[&str], domain_id: u16) -> Output {
    let mut c = if transport == "ros2" { dds(bin()) } else { Command::new(bin()) };
    domain(&mut c, domain_id);
    c.args(["run", "--transport", transport, "--quiet", "--out"]).arg(dir).args(extra);
    c.output().unwrap()
}

fn assert_identical(args: &[&str], domain_id: u16) {
    let d = tempfile::tempdir().unwrap();
    let (r, x) = (d.path().join("ros2"), d.path().join("direct"));
    let out = run("ros2", &r, args, domain_id);
    assert!(out.status.success(), "ros2 run failed: {}", String::from_utf8_lossy(&out.stderr));
    let out = run("direct", &x, args, domain_id);
    assert!(out.status.success(), "direct run failed: {}", String::from_utf8_lossy(&out.stderr));
    let (sr, sx) = (summary(&r), summary(&x));
    assert_eq!(sr["transport"], "ros2");
    assert_eq!(sx["transport"], "direct");
    assert_eq!(science(sr), science(sx), "summary.json differs between transports for {args:?}");
    for f in ["delay_cdf.csv", "prr_distance.csv", "timeseries.csv"] {
        assert_eq!(std::fs::read(r.join(f)).unwrap(), std::fs::read(x.join(f)).unwrap(), "{f} differs for {args:?}");
    }
    let t: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(r.join("transport.json")).unwrap()).unwrap();
    assert!(t["steps_sent"].as_u64().unwrap() > 100, "the run went over DDS: {t}");
    assert_eq!(t["foreign_writer"], 0);
}

#[test]
fn ros2_equals_direct_with_every_mechanism_on() {
    // 10 vehicles, 4 RSUs, 10 s, the paper's adaptive MAC (all mechanisms on), 250 m.
    assert_identical(&["--vehicles", "10", "--duration", "10", "--seed", "11"], 11);
}

#[test]
fn ros2_equals_direct_with_hidden_terminals_and_the_baseline() {
    assert_identical(&["--vehicles", "12", "--duration", "6", "--radius", "1000", "--seed", "5"], 12);
    assert_identical(&["--preset", "baseline", "--vehicles", "10", "--duration", "4", "--seed", "2"], 12);
}

#[test]
fn ros2_equals_direct_for_the_realistic_radio_and_the_stress_preset() {
    // Correlated channel memory (odometers from the kinematics each node reports),
    // frame capture, Nakagami fading, the error curve and the 10 MHz radio; then energy-only carrier sense with fixed RSU CW.
    assert_identical(&["--preset", "realistic-80211p", "--vehicles", "12", "--duration", "6", "--seed", "3"], 18);
    assert_identical(&["--preset", "hidden-terminal-stress", "--vehicles", "12", "--duration", "5", "--seed", "8"], 18);
}

#[test]
fn ros2_equals_direct_with_etsi_dcc_rate_policies() {
    // The channel sends each vehicle its CBR at every window's end (v2x_msgs/CbrSample
    // in the step); the vehicles' DCC updates act on it at the same instants. 4000-byte
    // beacons (5.4 ms on air) load the channel enough for both policies to change rates
    // often: the reactive machine between Active 1 and 2, LIMERIC towards 5 Hz.
    let d = tempfile::tempdir().unwrap();
    let cfg = d.path().join("dcc.toml");
    std::fs::write(&cfg, "duration_s = 5.0\n[vehicles]\ncount = 12\n[phy]\nbeacon_bytes = 4000\n").unwrap();
    let cfg = cfg.to_str().unwrap();
    for (policy, seed) in [("dcc-reactive", "21"), ("dcc-adaptive", "22")] {
        assert_identical(&["--config", cfg, "--seed", seed, "--rate-policy", policy], 160);
        let x = d.path().join(policy);
        assert!(run("direct", &x, &["--config", cfg, "--seed", seed, "--rate-policy", policy], 160).status.success());
        let rate = summary(&x)["mean_beacon_rate_hz"].as_f64().unwrap();
        assert!(rate < 9.0, "{policy} lowered the rate: {rate} Hz");
        assert_eq!(summary(&x)["model"]["rate_policy"], policy);
    }
}

#[test]
fn ros2_equals_direct_with_lte_v2x_sps() {
    // Grants in TxRequest.sps, sensing reports (v2x_msgs/SensedTx) in the steps, and the
    // subframe receptions in the channel: the same science on both transports, with the
    // game switching the reservation interval too.
    assert_identical(&["--preset", "cv2x-sps", "--vehicles", "12", "--duration", "5", "--seed", "31"], 161);
    let d = tempfile::tempdir().unwrap();
    let cfg = d.path().join("sps-game.toml");
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("config/cv2x-sps.toml")).unwrap();
    let text = text.replace("rate_game = false", "rate_game = true");
    std::fs::write(&cfg, text.replace("initial_rate_hz = 10.0", "initial_rate_hz = 10.0\nn_scale = 2.0")).unwrap();
    assert_identical(&["--config", cfg.to_str().unwrap(), "--vehicles", "12", "--duration", "5", "--seed", "32"], 161);
}

#[test]
fn lost_answers_are_recovered_and_change_nothing() {
    // Every node loses the first copy of every 50th answer; the channel sends the step
    // again and the node answers again. Same science, and the resends are counted.
    let d = tempfile::tempdir().unwrap();
    let (r, x) = (d.path().join("ros2"), d.path().join("direct"));
    let args = ["--vehicles", "8", "--duration", "4", "--seed", "4"];
    let mut lossy = args.to_vec();
    lossy.extend(["--fault-drop-every", "50"]);
    let out = run("ros2", &r, &lossy, 17);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(run("direct", &x, &args, 17).status.success());
    assert_eq!(science(summary(&r)), science(summary(&x)));
    let t: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(r.join("transport.json")).unwrap()).unwrap();
    let resent = t["resent_steps"].as_u64().unwrap();
    let steps = t["steps_sent"].as_u64().unwrap();
    // Node i loses floor(s_i / 50) of its s_i answers, each resent once: over the 12
    // nodes, at least (steps - 49·12) / 50.
    assert!(resent >= (steps - 49 * 12) / 50 && resent > 0, "one in fifty steps resent: {resent} of {steps}");
}

#[test]
fn a_node_that_stops_answering_ends_the_run_with_its_name() {
    let d = tempfile::tempdir().unwrap();
    let t0 = Instant::now();
    let out = run(
        "ros2",
        d.path(),
        &["--vehicles", "6", "--duration", "10", "--fault-stall", "veh_3@1.5", "--node-timeout", "1"],
        13,
    );
    assert!(!out.status.success());
    assert!(t0.elapsed() < Duration::from_secs(60), "no hang");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("node veh_3 did not answer"), "{err}");
    let s = summary(d.path());
    assert_eq!(s["partial"], true);
    let reached = s["simulated_s"].as_f64().unwrap();
    assert!((1.5..2.0).contains(&reached), "stopped near the stall: {reached}");
}

#[test]
fn ctrl_c_writes_partial_outputs() {
    let d = tempfile::tempdir().unwrap();
    let mut c = dds(bin());
    domain(&mut c, 14);
    c.args([
        "run",
        "--transport",
        "ros2",
        "--vehicles",
        "5",
        "--duration",
        "60",
        "--pace",
        "realtime",
        "--quiet",
        "--out",
    ])
    .arg(d.path());
    let child = c.spawn().unwrap();
    std::thread::sleep(Duration::from_millis(2500));
    // Signal the emulator itself (the wrapper execs into it, keeping the pid).
    Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(130), "{}", String::from_utf8_lossy(&out.stderr));
    let s = summary(d.path());
    assert_eq!(s["partial"], true);
    let reached = s["simulated_s"].as_f64().unwrap();
    assert!(reached > 0.5 && reached < 10.0, "paced at real time, stopped early: {reached}");
    assert!(d.path().join("timeseries.csv").exists());
}

#[test]
fn realtime_pace_follows_the_wall_clock() {
    let d = tempfile::tempdir().unwrap();
    let t0 = Instant::now();
    let out = run("ros2", d.path(), &["--vehicles", "4", "--duration", "3", "--pace", "realtime"], 15);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let wall = t0.elapsed().as_secs_f64();
    assert!(wall >= 3.0, "3 s simulated at real time took {wall} s");
    let out = run("ros2", d.path(), &["--vehicles", "4", "--duration", "3", "--pace", "fast"], 15);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--pace fast"));
}

#[test]
fn independent_dds_reader_decodes_our_topics_and_attacks_change_nothing() {
    if !python_peer("cyclonedds") {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/interop/cyclone_peer.py");
    let mut c = dds("python3");
    domain(&mut c, 16);
    c.arg(script).args(["--bin", bin(), "--attack", "--out"]).arg(d.path());
    let out = c.output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "interop peer failed:\n{text}\n{}", String::from_utf8_lossy(&out.stderr));
    assert!(text.contains(" 0 failed"), "{text}");
}

#[test]
fn the_lookahead_steps_ahead_and_changes_nothing() {
    // 200 vehicles at 500 m keep many media busy: the channel steps later timers in the
    // round trip of an earlier instant, and holds instants when a node must answer first.
    // Every output stays the direct transport's.
    let args = ["--vehicles", "200", "--radius", "500", "--duration", "5", "--seed", "4"];
    assert_identical(&args, 140);
    let d = tempfile::tempdir().unwrap();
    let out = run("ros2", d.path(), &args, 140);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let t: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.path().join("transport.json")).unwrap()).unwrap();
    let ahead = t["steps_ahead"].as_u64().unwrap();
    assert!(ahead > 500, "steps sent ahead: {t}");
    assert!(t["round_trips"].as_u64().unwrap() < t["steps_sent"].as_u64().unwrap() - ahead / 2, "{t}");
}

#[test]
fn too_low_a_descriptor_limit_fails_at_once_naming_it() {
    // 84 nodes need about 1 248 descriptors; with a hard limit of 300 the run must stop
    // before creating anything, naming both figures (not `Too many open files` later).
    let mut c = dds("bash");
    domain(&mut c, 141);
    c.arg("-c")
        .arg(format!("ulimit -n 300 && exec {} run --transport ros2 --quiet --duration 2 --out \"$0\"", bin()))
        .arg(tempfile::tempdir().unwrap().path().join("o"));
    let t0 = Instant::now();
    let out = c.output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("84 ROS 2 nodes in this process need about 1248 file descriptors"), "{err}");
    assert!(err.contains("the open-files limit is 300 (hard limit 300)"), "{err}");
    assert!(t0.elapsed() < Duration::from_secs(20), "failed early");
}

#[test]
fn a_missing_first_pose_fails_at_its_own_timeout_not_the_start_timeout() {
    // An external vehicle whose stack never publishes: the run must give up after
    // external.first_pose_timeout_s (2 s), not after --start-timeout (30 s), and say 2 s.
    let d = tempfile::tempdir().unwrap();
    let cfg = d.path().join("ext.toml");
    std::fs::write(
        &cfg,
        "duration_s = 5.0\n[vehicles]\ncount = 3\n[[vehicles.external]]\nid = \"ego\"\n[rsus]\ncount = 0\n[external]\nfirst_pose_timeout_s = 2.0\n",
    )
    .unwrap();
    let t0 = Instant::now();
    let cfg = cfg.to_str().unwrap();
    let out = run("ros2", d.path(), &["--config", cfg, "--pace", "realtime", "--start-timeout", "30"], 19);
    let wall = t0.elapsed().as_secs_f64();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{err}");
    assert!(
        err.contains("no first pose within 2 s") && err.contains("ego (on /v2x/ego/odom, nav_msgs/msg/Odometry)"),
        "{err}"
    );
    assert!(wall < 15.0, "gave up after {wall:.1} s, not at the 2 s first-pose timeout");
}

#[test]
fn echo_reads_the_rviz_markers_of_a_paced_run() {
    if !common::inside_lo_netns("echo_reads_the_rviz_markers_of_a_paced_run") {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let args = ["run", "--vehicles", "4", "--duration", "4", "--pace", "2", "--quiet", "--out"];
    let mut run = common::v2x_on(13, &args);
    run.arg(d.path());
    let run = common::spawn(run);
    let echo = common::spawn(common::v2x_on(13, &["echo", "/v2x/markers", "--count", "2", "--timeout", "20"]));
    let e = common::finish(echo, Duration::from_secs(40));
    let r = common::finish(run, Duration::from_secs(40));
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let lines: Vec<serde_json::Value> =
        String::from_utf8_lossy(&e.stdout).lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(lines.len(), 2, "{}", String::from_utf8_lossy(&e.stderr));
    let markers = lines[1]["markers"].as_array().unwrap();
    assert!(markers.iter().any(|m| m["ns"] == "vehicles"), "vehicle markers: {}", lines[1]);
}

#[test]
fn a_scenario_without_nodes_exits_as_on_the_direct_transport() {
    // Nothing to measure: both transports write their outputs and exit 3, saying so
    // (the ros2 transport used to refuse with "a node host needs at least one node").
    let d = tempfile::tempdir().unwrap();
    let cfg = d.path().join("empty.toml");
    std::fs::write(&cfg, "duration_s = 2.0\n[vehicles]\ncount = 0\n[rsus]\ncount = 0\n").unwrap();
    let cfg = cfg.to_str().unwrap();
    let (r, x) = (d.path().join("ros2"), d.path().join("direct"));
    let ro = run("ros2", &r, &["--config", cfg], 190);
    let xo = run("direct", &x, &["--config", cfg], 190);
    assert_eq!(xo.status.code(), Some(3), "{}", String::from_utf8_lossy(&xo.stderr));
    assert_eq!(ro.status.code(), Some(3), "{}", String::from_utf8_lossy(&ro.stderr));
    assert!(String::from_utf8_lossy(&ro.stderr).contains("nothing was measured"));
    assert_eq!(science(summary(&r)), science(summary(&x)));
}

#[test]
fn a_waiting_observer_sees_every_statistic_from_the_first_to_the_final() {
    if !common::inside_lo_netns("a_waiting_observer_sees_every_statistic_from_the_first_to_the_final") {
        return;
    }
    // The observer subscribes first; --start-delay gives DDS time to match it before
    // t = 0, and the final statistics at the end go out live too (as in a recording).
    let d = tempfile::tempdir().unwrap();
    let echo =
        common::spawn(common::v2x_on(191, &["echo", "/v2x/channel/stats", "--count", "1000", "--timeout", "20"]));
    std::thread::sleep(Duration::from_millis(500));
    let args = ["run", "--vehicles", "4", "--duration", "3", "--pace", "2", "--start-delay", "2", "--quiet", "--out"];
    let mut run = common::v2x_on(191, &args);
    run.arg(d.path());
    let r = common::finish(common::spawn(run), Duration::from_secs(60));
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let e = common::finish(echo, Duration::from_secs(40));
    let stamps: Vec<f64> = String::from_utf8_lossy(&e.stdout)
        .lines()
        .map(|l| {
            let v: serde_json::Value = serde_json::from_str(l).unwrap();
            v["stamp"]["sec"].as_f64().unwrap() + v["stamp"]["nanosec"].as_f64().unwrap() * 1e-9
        })
        .collect();
    assert!(stamps.len() >= 30, "{stamps:?} {}", String::from_utf8_lossy(&e.stderr));
    // One at the first instant of each 100 ms from 0.1 s on, then the end.
    assert!((0.1..0.2).contains(&stamps[0]), "the first statistics arrived: {stamps:?}");
    assert!((stamps[stamps.len() - 1] - 3.0).abs() < 1e-9, "the final statistics (3 s) arrived: {stamps:?}");
    assert_eq!(stamps.len(), 30, "every 100 ms and the end, once: {stamps:?}");
}

/// Domains that cannot reach each other, and a neighbour that can: a run on domain 197
/// with Cyclone DDS readers of /clock beside it. The tests' peers (unicast probes up to
/// participant index 100) on domain 196 read nothing of it; a reader on 197 reads it,
/// and /clock never goes back; a reader on 196 probing up to index 120 reaches 197's
/// discovery port (RustDDS cannot refuse it): the run finds it, names it, counts it.
#[test]
fn test_domains_cannot_reach_each_other_and_a_neighbour_that_can_is_counted() {
    if !python_peer("cyclonedds") {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("run");
    let reader = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/interop/neighbour_reader.py");
    let script = format!(
        "ROS_DOMAIN_ID=197 '{bin}' run --transport ros2 --vehicles 10 --duration 8 --pace 1 --quiet --out '{out}' 2> '{out}.log' & \
         sleep 0.5; r='{reader}'; python3 \"$r\" 196 100 7 > '{out}.a' & python3 \"$r\" 197 100 7 > '{out}.b' & \
         python3 \"$r\" 196 120 7 > '{out}.c'; wait; cat '{out}.a' '{out}.b' '{out}.c'",
        bin = bin(),
        out = out.display(),
        reader = reader.display()
    );
    let o = dds("bash").args(["-c", &script]).output().unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{text}\n{}", String::from_utf8_lossy(&o.stderr));
    let lines: Vec<serde_json::Value> = text.lines().filter_map(|l| serde_json::from_str(l).ok()).collect();
    assert_eq!(lines.len(), 3, "{text}");
    let log = std::fs::read_to_string(format!("{}.log", out.display())).unwrap();
    let t: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("transport.json")).unwrap_or_else(|e| panic!("{e}: {log}")),
    )
    .unwrap();
    let own: Vec<&serde_json::Value> = lines.iter().filter(|l| l["domain"] == 197).collect();
    assert!(own[0]["samples"].as_u64().unwrap() > 100, "{text}");
    assert_eq!(own[0]["clock_went_back"], 0, "{text}");
    let near: Vec<&serde_json::Value> = lines.iter().filter(|l| l["domain"] == 196).collect();
    // One of the two readers on 196 reads nothing (index 100); the other (index 120)
    // reaches the run, and the run says so.
    let reads: Vec<u64> = near.iter().map(|l| l["samples"].as_u64().unwrap()).collect();
    assert!(reads.contains(&0), "a reader of domain 196 with the tests' peers read the run on 197: {text}");
    assert_eq!(t["foreign_domain_participants"], 1, "{t}\n{log}");
    assert_eq!(log.lines().filter(|l| l.contains("a participant of DDS domain 196")).count(), 1, "{log}");
    let s = summary(&out);
    assert_eq!(s["partial"], false);
}
