//! External vehicles driven by a real ROS 2 client stack: rclpy on rcl 9.2.8 and Fast
//! DDS 2.14.5 (the pinned community wheels of tests/rcl/setup.sh), with the v2x_msgs
//! types colcon built from msg/.
//!
//! * An rclpy "stack" (examples/external_vehicle.py) drives an external vehicle along a
//!   circle on the emulator's /clock, publishing nav_msgs/Odometry on
//!   /localization/kinematic_state (once reliable, once best effort, in one process and
//!   split over channel and node processes), sends payloads and listens on its /rx:
//!   its /state follows the path through the map-to-area transform, its beacons and
//!   payloads reach a vehicle in range byte for byte, it decodes its neighbours, and
//!   the replay of the run on the direct transport gives identical outputs.
//! * The same stack is an ego on SUMO's roads (`run --sumo`, `sumo_id`): its pose is
//!   pushed into SUMO each step, SUMO's traffic queues behind it where it stops, and
//!   the live run replays exactly without SUMO.
//! * An rclpy observer decodes every user-facing topic and finds every node and topic
//!   type through the graph API (`ros2 node list`, `ros2 topic list -t`).
//!
//! The stack comes from `tests/rcl/setup.sh` (default target/rcl/venv and
//! target/rcl/ws; `V2X_RCL_VENV`, `V2X_RCL_WS` override). Without it these tests say
//! so and pass, unless `V2X_REQUIRE_RCL` is set (CI sets it): then they fail. Every
//! process runs inside ../shared/tools/lo-netns.

mod common;

use common::{bin, finish, inside_lo_netns, json, ok, root, spawn, v2x_on};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::Duration;

/// The rclpy venv and the colcon workspace, if set up.
fn stack() -> Option<(PathBuf, PathBuf)> {
    let venv = std::env::var_os("V2X_RCL_VENV").map_or_else(|| root().join("target/rcl/venv"), PathBuf::from);
    let ws = std::env::var_os("V2X_RCL_WS").map_or_else(|| root().join("target/rcl/ws"), PathBuf::from);
    let ok = venv.join("bin/python").exists() && ws.join("install/setup.sh").exists();
    if !ok {
        assert!(
            std::env::var_os("V2X_REQUIRE_RCL").is_none(),
            "V2X_REQUIRE_RCL is set but the rclpy stack is missing ({} or {}): run tests/rcl/setup.sh",
            venv.display(),
            ws.display()
        );
        eprintln!("SKIPPED: no rclpy stack at {} / {} (run tests/rcl/setup.sh)", venv.display(), ws.display());
        return None;
    }
    Some((venv, ws))
}

/// A Python script of the project under rclpy with the colcon workspace sourced.
fn python(st: &(PathBuf, PathBuf), domain: u16, script: &str, args: &[String]) -> Command {
    let mut c = Command::new("bash");
    let cmd =
        format!("set +u; source '{}/install/setup.sh'; exec '{}/bin/python' \"$@\"", st.1.display(), st.0.display());
    c.args(["-c", &cmd, "python"]).arg(root().join(script)).args(args);
    c.env("ROS_DOMAIN_ID", domain.to_string()).env("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp");
    c
}

const YAW: f64 = 0.5;
const OFFSET: (f64, f64) = (10.0, -20.0);
const SPEED: f64 = 8.0;
const RADIUS: f64 = 60.0;

/// The test scenario: `emulated` vehicles and 4 RSUs in a 250 m circle, and `ego`
/// driven from /localization/kinematic_state (or /v2x/ego/odom as PoseStamped),
/// through a rotation and an offset.
fn scenario(dir: &Path, emulated: u32, duration_s: f64, pose_stamped: bool) -> PathBuf {
    let (topic, ty) = if pose_stamped {
        ("/v2x/ego/odom", "geometry_msgs/PoseStamped")
    } else {
        ("/localization/kinematic_state", "nav_msgs/Odometry")
    };
    let text = format!(
        r#"
seed = 7
duration_s = {duration_s}
warmup_s = 0.5
[area]
radius_m = 250.0
[vehicles]
count = {emulated}
[[vehicles.external]]
id = "ego"
pose_topic = "{topic}"
pose_type = "{ty}"
offset_x_m = {}
offset_y_m = {}
yaw_rad = {YAW}
[external]
first_pose_timeout_s = 30.0
"#,
        OFFSET.0, OFFSET.1
    );
    let p = dir.join("scenario-in.toml");
    std::fs::write(&p, text).unwrap();
    p
}

/// The stack's path at simulated time t, in area coordinates.
fn expected(t: f64) -> (f64, f64) {
    let a = SPEED / RADIUS * t;
    let (x, y) = (RADIUS * a.cos(), RADIUS * a.sin());
    let (s, c) = YAW.sin_cos();
    (c * x - s * y + OFFSET.0, s * x + c * y + OFFSET.1)
}

fn stack_args(report: &Path, qos: &str, kind: &str, topic: &str) -> Vec<String> {
    [
        "--id",
        "ego",
        "--topic",
        topic,
        "--type",
        kind,
        "--qos",
        qos,
        "--speed",
        &SPEED.to_string(),
        "--radius",
        &RADIUS.to_string(),
        "--payload-every",
        "0.2",
        "--payload-bytes",
        "120",
        "--size-on-air",
        "400",
        "--watch",
        "veh_0",
        "--timeout",
        "90",
        "--report",
    ]
    .iter()
    .map(std::string::ToString::to_string)
    .chain([report.display().to_string()])
    .collect()
}

/// What every stack run must show, and the exact replay.
fn check_run(out: &Path, report: &Path, emulated: u32) {
    let r = json(report);
    let s = json(&out.join("summary.json"));
    // The vehicle's state follows the path through the transform (the pose takes
    // effect at the poll instant after it arrives, then the twist carries it on).
    let states = r["states"].as_array().unwrap();
    assert!(states.len() >= 30, "too few /v2x/ego/state samples: {}", states.len());
    let mut worst: f64 = 0.0;
    for st in states {
        let (t, x, y) = (st[0].as_f64().unwrap(), st[1].as_f64().unwrap(), st[2].as_f64().unwrap());
        let (ex, ey) = expected(t);
        worst = worst.max((x - ex).hypot(y - ey));
    }
    assert!(worst < 1.5, "/v2x/ego/state is {worst:.3} m off the stack's path");
    // Its payloads reach veh_0 byte for byte; its beacons too.
    let sent: Vec<&str> = r["payloads"].as_array().unwrap().iter().map(|v| v.as_str().unwrap()).collect();
    let at0: Vec<&str> = r["watch_payloads"].as_array().unwrap().iter().map(|v| v.as_str().unwrap()).collect();
    assert!(at0.len() >= 10, "only {} payloads seen at veh_0 (of {} sent)", at0.len(), sent.len());
    for p in &at0 {
        assert!(sent.contains(p), "payload {p} at veh_0 is not one the stack sent");
        assert_eq!(p.len(), 240, "120 bytes each");
    }
    assert!(
        r["watch_beacons_from_us"].as_u64().unwrap() > 20,
        "ego's beacons at veh_0: {}",
        r["watch_beacons_from_us"]
    );
    // It decodes its neighbours: every emulated vehicle and some RSU.
    let senders: Vec<u32> = r["rx_senders"].as_object().unwrap().keys().map(|k| k.parse().unwrap()).collect();
    for v in 0..emulated {
        assert!(senders.contains(&v), "ego decoded nothing from veh_{v}: {senders:?}");
    }
    assert!(senders.iter().any(|&k| k > emulated), "ego decoded no RSU: {senders:?}");
    // The summary counts them, and the record holds every input.
    let e = &s["external"][0];
    assert_eq!(e["id"], "ego");
    assert!(e["poses"].as_u64().unwrap() > 60, "{e}");
    assert_eq!(e["stale_episodes"], 0, "{e}");
    let received = e["payloads_received"].as_u64().unwrap();
    assert!(received >= 10 && received <= sent.len() as u64, "{e}");
    assert_eq!(e["payloads_sent"].as_u64().unwrap() + e["payloads_dropped"].as_u64().unwrap(), received, "{e}");
    assert!(e["payload_receptions"].as_u64().unwrap() >= at0.len() as u64, "{e}");
    assert_eq!(s["frames"]["payloads"], e["payloads_sent"]);
    let record = std::fs::read_to_string(out.join("external_inputs.jsonl")).unwrap();
    assert_eq!(record.lines().filter(|l| l.contains("\"payload\"")).count() as u64, received);
    assert!(record.lines().next().unwrap().starts_with(r#"{"t_ns":0,"node":"ego","pose""#), "the first pose at t = 0");
    // The replay on the direct transport gives identical outputs.
    let replay = out.with_extension("replay");
    let o = Command::new(bin())
        .args(["run", "--transport", "direct", "--replay"])
        .arg(out)
        .arg("--out")
        .arg(&replay)
        .output()
        .unwrap();
    ok(&o, "the replay");
    assert!(String::from_utf8_lossy(&o.stdout).contains("is exact"), "{}", String::from_utf8_lossy(&o.stdout));
    for f in ["delay_cdf.csv", "prr_distance.csv", "timeseries.csv", "external_inputs.jsonl", "scenario.toml"] {
        assert_eq!(std::fs::read(out.join(f)).unwrap(), std::fs::read(replay.join(f)).unwrap(), "{f} differs");
    }
    let strip = |mut v: serde_json::Value| {
        v.as_object_mut().unwrap().remove("wall_time_s");
        v.as_object_mut().unwrap().remove("transport");
        v
    };
    assert_eq!(strip(s), strip(json(&replay.join("summary.json"))));
}

#[test]
fn rclpy_stack_drives_an_external_vehicle_reliable() {
    if !inside_lo_netns("rclpy_stack_drives_an_external_vehicle_reliable") {
        return;
    }
    let Some(st) = stack() else { return };
    let d = tempfile::tempdir().unwrap();
    let cfg = scenario(d.path(), 6, 8.0, false);
    let out = d.path().join("run");
    let emu = spawn(v2x_on(
        41,
        &[
            "run",
            "--config",
            cfg.to_str().unwrap(),
            "--pace",
            "realtime",
            "-q",
            "--out",
            out.to_str().unwrap(),
            "--record",
        ],
    ));
    let report = d.path().join("report.json");
    let py = spawn(python(
        &st,
        41,
        "examples/external_vehicle.py",
        &stack_args(&report, "reliable", "odometry", "/localization/kinematic_state"),
    ));
    let e = finish(emu, Duration::from_secs(90));
    let p = finish(py, Duration::from_secs(90));
    ok(&e, "v2x-emu run");
    ok(&p, "the rclpy stack");
    check_run(&out, &report, 6);
    // The recording has every pose and payload the stack gave, on their topics, and
    // the independent readers agree with the CSVs on a paced run too.
    let meta = std::fs::read_to_string(out.join("bag/metadata.yaml")).unwrap();
    let count = |topic: &str| -> usize {
        let at = meta.find(&format!("name: {topic}\n")).unwrap_or_else(|| panic!("{topic} not in metadata.yaml"));
        let rest = &meta[at..];
        let c = rest.find("message_count: ").unwrap() + "message_count: ".len();
        rest[c..].lines().next().unwrap().trim().parse().unwrap()
    };
    let rec = std::fs::read_to_string(out.join("external_inputs.jsonl")).unwrap();
    let poses = rec.lines().filter(|l| l.contains("\"pose\"")).count();
    let payloads = rec.lines().filter(|l| l.contains("\"payload\"")).count();
    assert!(poses > 20, "{poses} poses");
    assert_eq!(count("/localization/kinematic_state"), poses, "poses recorded");
    assert_eq!(count("/v2x/ego/tx"), payloads, "payloads recorded");
    let o = Command::new("python3").arg(root().join("tests/bag/check_bag.py")).arg(&out).output().unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    if std::env::var_os("V2X_REQUIRE_INTEROP").is_some() || o.status.success() {
        assert!(
            o.status.success(),
            "readers disagree on the paced recording:\n{text}\n{}",
            String::from_utf8_lossy(&o.stderr)
        );
    } else {
        eprintln!("readers not checked (tests/setup.sh installs rosbags, mcap-ros2-support, pymcap-cli): {text}");
    }
}

#[test]
fn rclpy_stack_best_effort_with_channel_and_node_processes() {
    if !inside_lo_netns("rclpy_stack_best_effort_with_channel_and_node_processes") {
        return;
    }
    let Some(st) = stack() else { return };
    let d = tempfile::tempdir().unwrap();
    let cfg = scenario(d.path(), 4, 8.0, false);
    let out = d.path().join("run");
    let (cfg, out_s) = (cfg.to_str().unwrap(), out.to_str().unwrap());
    let args = ["channel", "--config", cfg, "--pace", "realtime", "-q", "--run-id", "rcl-split", "--out", out_s];
    let chan = spawn(v2x_on(42, &args));
    // The external vehicle in a node process of its own, the rest in another.
    let ego = spawn(v2x_on(42, &["nodes", "--ids", "ego", "--run-id", "rcl-split", "-q"]));
    let rest = spawn(v2x_on(42, &["nodes", "--ids", "veh_0-3,rsu_0-3", "--run-id", "rcl-split", "-q"]));
    let report = d.path().join("report.json");
    let py = spawn(python(
        &st,
        42,
        "examples/external_vehicle.py",
        &stack_args(&report, "best_effort", "odometry", "/localization/kinematic_state"),
    ));
    let c = finish(chan, Duration::from_secs(90));
    let e = finish(ego, Duration::from_secs(30));
    let r = finish(rest, Duration::from_secs(30));
    let p = finish(py, Duration::from_secs(90));
    ok(&c, "v2x-emu channel");
    ok(&e, "v2x-emu nodes --ids ego");
    ok(&r, "v2x-emu nodes --ids veh_0-3,rsu_0-3");
    ok(&p, "the rclpy stack");
    assert_eq!(json(&out.join("transport.json"))["node_processes"], 2);
    check_run(&out, &report, 4);
}

#[test]
fn rclpy_observer_decodes_every_topic_and_sees_the_graph() {
    if !inside_lo_netns("rclpy_observer_decodes_every_topic_and_sees_the_graph") {
        return;
    }
    let Some(st) = stack() else { return };
    let d = tempfile::tempdir().unwrap();
    // A PoseStamped stack this time (velocity from successive poses).
    let cfg = scenario(d.path(), 3, 7.0, true);
    let out = d.path().join("run");
    let emu = spawn(v2x_on(
        43,
        &["run", "--config", cfg.to_str().unwrap(), "--pace", "realtime", "-q", "--out", out.to_str().unwrap()],
    ));
    let report = d.path().join("report.json");
    let py = spawn(python(
        &st,
        43,
        "examples/external_vehicle.py",
        &stack_args(&report, "reliable", "pose_stamped", "/v2x/ego/odom"),
    ));
    let obs = spawn(python(
        &st,
        43,
        "tests/rcl/observer.py",
        &[
            "--nodes",
            "veh_0,veh_1,veh_2,ego,rsu_0,rsu_1,rsu_2,rsu_3",
            "--external",
            "ego",
            "--pose-topic",
            "/v2x/ego/odom=geometry_msgs/msg/PoseStamped",
            "--seconds",
            "6",
        ]
        .map(String::from),
    ));
    let o = finish(obs, Duration::from_secs(90));
    let e = finish(emu, Duration::from_secs(90));
    let p = finish(py, Duration::from_secs(90));
    println!("{}", String::from_utf8_lossy(&o.stdout));
    ok(&o, "the rclpy observer");
    ok(&e, "v2x-emu run");
    ok(&p, "the rclpy stack");
    let s = json(&out.join("summary.json"));
    assert!(s["external"][0]["poses"].as_u64().unwrap() > 50);
    // PoseStamped carries no twist: the velocity comes from successive stamped poses.
    let rec = std::fs::read_to_string(out.join("external_inputs.jsonl")).unwrap();
    let moving =
        rec.lines().skip(5).filter(|l| l.contains("\"pose\"") && !l.contains("\"vx_mps\":0.0,\"vy_mps\":0.0")).count();
    assert!(moving > 20, "poses with a velocity from the stamps: {moving}");
}

/// Lines of `text` (a process's stderr) that contain `what`.
fn lines_with(text: &[u8], what: &str) -> usize {
    String::from_utf8_lossy(text).lines().filter(|l| l.contains(what)).count()
}

/// A real-time run of `cfg` into `out` on `domain`, beside rclpy stacks of
/// examples/external_vehicle.py with `stacks` arguments: every process must succeed;
/// the run's output.
fn run_with_stacks(st: &(PathBuf, PathBuf), domain: u16, cfg: &Path, out: &Path, stacks: &[Vec<String>]) -> Output {
    let emu = spawn(v2x_on(
        domain,
        &["run", "--config", cfg.to_str().unwrap(), "--pace", "realtime", "--out", out.to_str().unwrap()],
    ));
    let pys: Vec<_> = stacks.iter().map(|a| spawn(python(st, domain, "examples/external_vehicle.py", a))).collect();
    let e = finish(emu, Duration::from_secs(90));
    ok(&e, "v2x-emu run");
    for (k, p) in pys.into_iter().enumerate() {
        ok(&finish(p, Duration::from_secs(90)), &format!("rclpy stack {k}"));
    }
    e
}

#[test]
fn a_second_stack_on_the_pose_topic_is_refused_named_and_replayed() {
    if !inside_lo_netns("a_second_stack_on_the_pose_topic_is_refused_named_and_replayed") {
        return;
    }
    let Some(st) = stack() else { return };
    let d = tempfile::tempdir().unwrap();
    let cfg = scenario(d.path(), 6, 8.0, false);
    let out = d.path().join("run");
    let report = d.path().join("report.json");
    let topic = "/localization/kinematic_state";
    // A second stack joins at 1.5 s: another path (a line 130 m away), its own payloads.
    let intruder = ["--id", "ego", "--name", "intruder", "--topic", topic, "--path", "line", "--begin-at", "1.5"]
        .iter()
        .chain(&["--payload-every", "0.1"])
        .map(std::string::ToString::to_string)
        .collect();
    let first = stack_args(&report, "reliable", "odometry", topic);
    let e = run_with_stacks(&st, 45, &cfg, &out, &[first, intruder]);
    // The first stack's vehicle follows its path, as the replay does.
    check_run(&out, &report, 6);
    let s = json(&out.join("summary.json"));
    let refused = &s["external"][0]["refused"];
    assert!(refused["pose_writer"].as_u64().unwrap() > 20, "{refused}");
    assert!(refused["payload_writer"].as_u64().unwrap() > 10, "{refused}");
    // Named once per writer (its pose and its payload writer), in the log and in transport.json.
    let feed = &json(&out.join("transport.json"))["external_feeds"][0];
    let named = feed["foreign_writers"].as_array().unwrap();
    assert_eq!(named.len(), 2, "{feed}");
    assert_eq!(lines_with(&e.stderr, "a second writer"), 2, "{}", String::from_utf8_lossy(&e.stderr));
    for w in named {
        assert!(String::from_utf8_lossy(&e.stderr).contains(w.as_str().unwrap()), "{w} is not named in the log");
    }
    assert_ne!(feed["pose_writer"], serde_json::Value::Null);
    // The record says what was refused, and the replay counts it again (check_run
    // compared the summaries).
    let rec = std::fs::read_to_string(out.join("external_inputs.jsonl")).unwrap();
    assert!(rec.lines().any(|l| l.contains(r#""refused":{"reason":"pose_writer""#)), "no refused line in the record");
}

#[test]
fn implausible_poses_are_dropped_counted_and_logged_once_per_episode() {
    if !inside_lo_netns("implausible_poses_are_dropped_counted_and_logged_once_per_episode") {
        return;
    }
    let Some(st) = stack() else { return };
    let d = tempfile::tempdir().unwrap();
    let cfg = scenario(d.path(), 6, 8.0, false);
    let out = d.path().join("run");
    let report = d.path().join("report.json");
    let mut args = stack_args(&report, "reliable", "odometry", "/localization/kinematic_state");
    for f in ["teleport@2.0-2.5", "frame@3.0-3.3", "stamp_back@4.0-4.3", "fast@5.0-5.3"] {
        args.extend(["--fault".to_string(), f.to_string()]);
    }
    let e = run_with_stacks(&st, 46, &cfg, &out, &[args]);
    let r = json(&report);
    for k in ["teleport", "frame", "stamp_back", "fast"] {
        assert!(r["faulty_poses"][k].as_u64().unwrap_or(0) >= 3, "the stack sent few {k} poses: {}", r["faulty_poses"]);
    }
    // None of them moved the vehicle: its /state follows the path, and the replay is exact.
    check_run(&out, &report, 6);
    let s = json(&out.join("summary.json"));
    let refused = &s["external"][0]["refused"];
    let n = |k: &str| refused[k].as_u64().unwrap();
    let sent = |k: &str| r["faulty_poses"][k].as_u64().unwrap();
    // Every faulty pose that arrived is refused (a few may be superseded at the window's edges).
    assert!(n("pose_implausible") + 2 >= sent("teleport") + sent("fast"), "{refused} {}", r["faulty_poses"]);
    assert!(n("pose_frame") + 1 >= sent("frame") && n("pose_frame") > 0, "{refused}");
    assert!(n("pose_stamp") + 1 >= sent("stamp_back") && n("pose_stamp") > 0, "{refused}");
    // Four episodes, four WARN lines, where the old feed logged one per pose.
    let feed = &json(&out.join("transport.json"))["external_feeds"][0];
    assert_eq!(feed["refusal_episodes"], 4, "{feed}");
    assert_eq!(lines_with(&e.stderr, "refused (pose_"), 4, "{}", String::from_utf8_lossy(&e.stderr));
}

#[test]
fn colcon_generated_types_import() {
    let Some(st) = stack() else { return };
    let o = python(&st, 44, "tests/rcl/observer.py", &["--help".to_string()]).output().unwrap();
    ok(&o, "importing rclpy and v2x_msgs");
    let code = "import v2x_msgs.msg as m, nav_msgs.msg as n\n\
                for t in ['Frame','RxFrame','RxFrames','TxEvent','CbrSample','Downlink','Kinematics','TxRequest','Generated','NodeState','Uplink','Scenario','Membership','Heartbeat','ChannelStats','Payload','ExternalInput']:\n\
                \x20   getattr(m, t)()\n\
                assert m.Frame.KIND_PAYLOAD == 2 and hasattr(m.RxFrame(), 'payload')\n\
                n.Odometry(); print('ok')";
    let mut c = Command::new("bash");
    c.args([
        "-c",
        &format!(
            "set +u; source '{}/install/setup.sh'; exec '{}/bin/python' -c \"$0\"",
            st.1.display(),
            st.0.display()
        ),
        code,
    ]);
    let o = c.output().unwrap();
    ok(&o, "the generated v2x_msgs types");
    assert_eq!(String::from_utf8_lossy(&o.stdout).trim(), "ok");
}

/// The RIHS01 type hashes we compute (put in recordings) are the ones rosidl generates:
/// every type we declare, against ROS 2 Jazzy's packages and colcon's v2x_msgs.
#[test]
fn our_type_hashes_are_rosidls() {
    let Some(st) = stack() else { return };
    let mut checked = 0;
    for spec in v2x_msgs::all_specs() {
        // Ours (v2x_msgs, and udp_msgs built from msg/udp_msgs) from colcon's workspace.
        let share = if matches!(spec.package, "v2x_msgs" | "udp_msgs") {
            st.1.join(format!("install/{}/share", spec.package))
        } else {
            st.0.join("share")
        };
        let path = share.join(spec.package).join("msg").join(format!("{}.json", spec.name));
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let j: serde_json::Value = serde_json::from_str(&text).unwrap();
        let full = format!("{}/msg/{}", spec.package, spec.name);
        let theirs = j["type_hashes"]
            .as_array()
            .unwrap()
            .iter()
            .find(|h| h["type_name"] == full.as_str())
            .and_then(|h| h["hash_string"].as_str())
            .unwrap_or_else(|| panic!("no hash for {full} in {}", path.display()))
            .to_string();
        assert_eq!(v2x_msgs::typedesc::rihs01(&full).unwrap(), theirs, "{full}");
        checked += 1;
    }
    assert!(checked >= 28, "{checked} types checked");
}

/// The `udp_msgs` interface etsi_its_messages' conversion node plugs into: one rclpy
/// stack sends a DENM (BTP header and UPER, as `udp_msgs/UdpPacket`) from external
/// vehicle `ego_a`; the channel decodes it at `ego_b`, whose stack receives the same
/// bytes on `/v2x/ego_b/udp/rx`. The packet is on air in a GeoNetworking single-hop
/// broadcast, and the run replays exactly.
#[test]
fn an_etsi_stack_sends_a_denm_over_udp_msgs_and_another_receives_the_same_bytes() {
    if !inside_lo_netns("an_etsi_stack_sends_a_denm_over_udp_msgs_and_another_receives_the_same_bytes") {
        return;
    }
    let Some(st) = stack() else { return };
    let d = tempfile::tempdir().unwrap();
    let cfg = d.path().join("udp.toml");
    std::fs::write(
        &cfg,
        "seed = 3\nduration_s = 6.0\n[vehicles]\ncount = 2\n[rsus]\ncount = 0\n\
         [[vehicles.external]]\nid = \"ego_a\"\n[[vehicles.external]]\nid = \"ego_b\"\n\
         [external]\nfirst_pose_timeout_s = 30.0\n",
    )
    .unwrap();
    // A DENM (EN 302 637-3 v1.3.1) of station 2, cause 94, after its BTP-B header.
    let geo = v2x_etsi::geo::GeoOrigin::new(43.6163, 7.0663);
    let denm = v2x_etsi::denm::encode_denm(
        &geo,
        &v2x_etsi::denm::DenmFields {
            station_id: 2,
            rsu: false,
            sequence_number: 7,
            detection_ms: 1000,
            reference_ms: 1000,
            x_m: 0.0,
            y_m: 0.0,
            validity_s: 10,
            transmission_interval_ms: None,
            cause_code: 94,
            sub_cause_code: 0,
        },
    )
    .unwrap();
    let mut data = vec![0x07, 0xd2, 0, 0];
    data.extend_from_slice(&denm);
    let hex: String = data.iter().map(|b| format!("{b:02x}")).collect();
    let out = d.path().join("run");
    let pcap = d.path().join("air.pcap");
    let emu = spawn(v2x_on(
        212,
        &[
            "run",
            "--config",
            cfg.to_str().unwrap(),
            "--pace",
            "realtime",
            "-q",
            "--out",
            out.to_str().unwrap(),
            "--pcap",
            pcap.to_str().unwrap(),
        ],
    ));
    let report = d.path().join("report.json");
    let py = spawn(python(
        &st,
        212,
        "tests/rcl/udp_stack.py",
        &["--hex".into(), hex, "--report".into(), report.display().to_string()],
    ));
    let e = finish(emu, Duration::from_secs(90));
    let p = finish(py, Duration::from_secs(90));
    ok(&e, "v2x-emu run");
    ok(&p, "the rclpy udp stacks");
    let r = json(&report);
    assert!(r["sent"].as_u64().unwrap() >= 5, "{r}");
    assert_eq!(r["matched"], true, "ego_b's stack received the DENM's bytes: {r}");
    // From ego_a's address (node 2), on the DENM's port.
    let i = r["received"].as_array().unwrap().iter().position(|x| x.as_str() == Some(&*data_hex(&data))).unwrap();
    assert_eq!(r["addresses"][i], "02:00:00:00:00:02");
    assert_eq!(r["ports"][i], 2002);
    // On air as a GeoNetworking packet (the payloads of summary.json), and the run
    // replays exactly without the stacks.
    let s = json(&out.join("summary.json"));
    assert!(s["frames"]["payloads"].as_u64().unwrap() >= 5, "{}", s["frames"]);
    let o = Command::new(bin()).args(["run", "--transport", "direct", "-q", "--replay"]).arg(&out).output().unwrap();
    ok(&o, "the replay");
}

fn data_hex(d: &[u8]) -> String {
    d.iter().map(|b| format!("{b:02x}")).collect()
}

#[test]
fn an_rclpy_ego_on_sumos_roads_holds_sumos_traffic_up_and_the_run_replays_without_sumo() {
    if !inside_lo_netns("an_rclpy_ego_on_sumos_roads_holds_sumos_traffic_up_and_the_run_replays_without_sumo") {
        return;
    }
    let Some(st) = stack() else { return };
    common::require_sumo();
    let d = tempfile::tempdir().unwrap();
    // The stack stands still at (-100, 0) in its map; the transform puts it at
    // x = 200 m on the middle eastbound lane (y = -4.8 m) of the highway, where SUMO's
    // vehicle we1.0 (the first of that lane's flow) is the ego.
    let cfg = common::write(
        d.path(),
        "ego.toml",
        "seed = 7\nduration_s = 30.0\nwarmup_s = 0.5\n[[vehicles.external]]\nid = \"ego\"\nsumo_id = \"we1.0\"\noffset_x_m = 300.0\noffset_y_m = -4.8\n[external]\nfirst_pose_timeout_s = 30.0\n",
    );
    let out = d.path().join("run");
    let sumocfg = root().join("config/sumo/highway/highway-20.6.sumocfg");
    let mut c = v2x_on(216, &["run", "--config", &cfg, "--pace", "realtime", "-q", "--out", out.to_str().unwrap()]);
    c.arg("--sumo").arg(&sumocfg);
    let emu = spawn(c);
    let args: Vec<String> =
        ["--id", "ego", "--path", "line", "--speed", "0", "--payload-every", "0", "--timeout", "90"]
            .map(String::from)
            .into();
    let py = spawn(python(&st, 216, "examples/external_vehicle.py", &args));
    // A ROS 2 user watching /v2x/scenario sees SUMO's vehicles as they enter and leave.
    let watch_report = d.path().join("scenario.json");
    let watch_args = vec!["--seconds".to_string(), "40".into(), "--report".into(), watch_report.display().to_string()];
    let watch = spawn(python(&st, 216, "tests/rcl/scenario_watch.py", &watch_args));
    let e = finish(emu, Duration::from_secs(120));
    let p = finish(py, Duration::from_secs(60));
    let w = finish(watch, Duration::from_secs(60));
    ok(&e, "v2x-emu run --sumo");
    ok(&p, "the rclpy stack");
    ok(&w, "the rclpy /v2x/scenario watcher");
    let seen = json(&watch_report);
    let seen = seen.as_array().unwrap();
    let ids = |i: usize| seen[i]["ids"].as_array().unwrap().len();
    assert!(seen.len() >= 5, "{} announcements of /v2x/scenario", seen.len());
    assert!(ids(seen.len() - 1) > ids(0) + 10, "the announced vehicles grow as SUMO's enter: {seen:?}");
    assert!(
        seen.iter().all(|a| !a["ids"].as_array().unwrap().iter().any(|i| i == "we1.0")),
        "the ego is no trace vehicle"
    );
    // SUMO drove everything but the ego (not in the trace: its poses are the inputs).
    let fcd = std::fs::read_to_string(out.join("sumo.fcd.xml")).unwrap();
    assert!(!fcd.contains("id=\"we1.0\""), "the ego is the external node, not a trace vehicle");
    let attr = |l: &str, k: &str| -> f64 {
        let i = l.find(&format!(" {k}=\"")).unwrap() + k.len() + 3;
        l[i..i + l[i..].find('"').unwrap()].parse().unwrap()
    };
    let (mut t, mut crawling) = (0.0, 0);
    for l in fcd.lines() {
        if l.contains("<timestep ") {
            t = attr(l, "time");
        } else if l.contains("<vehicle ") && t >= 20.0 {
            let (x, y, v) = (attr(l, "x"), attr(l, "y"), attr(l, "speed"));
            crawling += usize::from((y + 4.8).abs() < 1.0 && (50.0..200.0).contains(&x) && v < 2.0);
        }
    }
    // (SUMO alone, this lane flows freely: tests/traci.rs.)
    assert!(crawling > 50, "SUMO's traffic queues behind the ego: {crawling} crawling samples");
    let rec = std::fs::read_to_string(out.join("external_inputs.jsonl")).unwrap();
    assert!(rec.lines().filter(|l| l.contains("\"pose\"")).count() > 100, "the ego's poses are recorded");
    let o = common::replay_without_sumo(&out, &d.path().join("replay"));
    ok(&o, "the replay");
    assert!(String::from_utf8_lossy(&o.stdout).contains("is exact"), "{}", String::from_utf8_lossy(&o.stdout));
}
