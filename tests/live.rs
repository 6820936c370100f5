//! The live view (`run --foxglove`): a plain WebSocket client (Python `websockets`)
//! connects to a paced ros2 run, subscribes, and decodes messages of every kind of
//! channel (CDR topics with mcap-ros2-support's decoder from the advertised schema,
//! the scenes with protobuf from the advertised descriptors); a bad address fails
//! before the run, naming the flag.
//!
//! The client's modules come from PyPI (`tests/setup.sh`). Without them the client test
//! says so and passes, unless `V2X_REQUIRE_INTEROP` is set (CI sets it): then it fails.

mod common;

use common::{bin, netns_bash, python_peer};
use std::path::Path;
use std::process::Command;

#[test]
fn a_websocket_client_receives_and_decodes_the_live_scene() {
    if !python_peer("websockets, google.protobuf, mcap_ros2") {
        return;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let client = root.join("tests/live/fox_client.py");
    // The run and the client share one network namespace holding only loopback.
    let script = format!(
        "'{bin}' run --transport ros2 --pace realtime --vehicles 10 --duration 8 --seed 2 -q --foxglove 127.0.0.1:18765 & \
         python3 '{client}' ws://127.0.0.1:18765 4; rc=$?; wait $! || rc=1; exit $rc",
        bin = bin(),
        client = client.display()
    );
    let o = netns_bash(&script).env("ROS_DOMAIN_ID", "152").output().unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success() && text.contains("\n0 failed"),
        "live view client failed:\n{text}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// Viewers that subscribe and never read, more of them than allowed, and one that
/// floods a channel it never advertised: the run keeps its pace, the extra viewers are
/// refused, the stalled ones disconnected, their dropped frames counted, and the flood
/// is a handful of log lines.
#[test]
fn stalled_and_extra_viewers_cost_the_run_nothing() {
    if !python_peer("websockets") {
        return;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let client = root.join("tests/live/stalled_clients.py");
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("run");
    let script = format!(
        "'{bin}' run --transport ros2 --pace realtime --vehicles 80 --duration 8 --seed 2 --out '{out}' \
           --foxglove 127.0.0.1:18767 --foxglove-max-clients 8 --foxglove-idle-timeout 1.5 > '{out}.stdout' & \
         python3 '{client}' 127.0.0.1 18767 12 5; rc=$?; wait $! || rc=1; exit $rc",
        bin = bin(),
        out = out.display(),
        client = client.display()
    );
    let o = netns_bash(&script).env("ROS_DOMAIN_ID", "153").output().unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "the run or the viewers failed:\n{text}\n{err}");
    let r: serde_json::Value = serde_json::from_str(text.lines().last().unwrap()).unwrap();
    // The flooding viewer holds one of the 8 places while it is connected.
    let (admitted, refused) = (r["in"].as_u64().unwrap(), r["refused"].as_u64().unwrap());
    assert!(admitted + refused == 12 && (7..=8).contains(&admitted), "{r}");
    assert!(r["channels"].as_u64().unwrap() >= 100, "{r}");
    assert_eq!(r["closed"].as_u64(), Some(admitted), "every stalled viewer is disconnected: {r}");
    let spam = r["spam_sent"].as_u64().unwrap();
    assert!(spam >= 100, "{r}");
    let stdout = std::fs::read_to_string(format!("{}.stdout", out.display())).unwrap();
    let line = stdout.lines().find(|l| l.contains("live view on port")).unwrap_or_else(|| panic!("{stdout}"));
    // Admitted: the script's probe, the flooder and the stalled viewers. Each stalled
    // viewer is closed (above): by the door when a write waits out the idle timeout, or
    // by the server first when the viewer stops answering it.
    let want = format!("{} viewers admitted ({refused} refused over --foxglove-max-clients, ", admitted + 2);
    assert!(line.contains(&want), "{line}\nwanted: {want}");
    let by_door: u64 = line.split(", ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
    assert!((1..=admitted).contains(&by_door), "{line}");
    let dropped: u64 = line.split(", ").last().unwrap().split(' ').next().unwrap().parse().unwrap();
    assert!(dropped > 0, "{line}");
    // The flood of one log line per message is a few lines: the first five, then one per thousand.
    let unknown = err.lines().filter(|l| l.contains("Received message for unknown channel")).count() as u64;
    assert!(unknown >= 1 && unknown <= 5 + spam / 1000, "{unknown} lines about the unknown channel:\n{err}");
    // The run kept real time: 8 s simulated in well under 8 s + the viewers' cost.
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let wall = s["wall_time_s"].as_f64().unwrap();
    assert!(wall < 10.0, "the paced run took {wall} s of wall time for 8 s");
    assert_eq!(s["partial"], false);
}

#[test]
fn a_bad_live_view_address_fails_before_the_run() {
    for (addr, needle) in [
        ("nonsense", "HOST:PORT"),
        ("127.0.0.1:99999", "port"),
        (":8765", "empty host"),
        ("0.0.0.0:8765", "--foxglove-public"),
        ("[::]:8765", "--foxglove-public"),
    ] {
        let o = Command::new(bin())
            .args(["run", "--transport", "direct", "--quiet", "--duration", "1", "--foxglove", addr])
            .output()
            .unwrap();
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && e.contains("--foxglove") && e.contains(needle), "{addr}: {e}");
    }
}
