//! The live view (`run --foxglove`): a plain WebSocket client (Python `websockets`)
//! connects to a paced ros2 run, subscribes, and decodes messages of every kind of
//! channel (CDR topics with mcap-ros2-support's decoder from the advertised schema,
//! the scenes with protobuf from the advertised descriptors); a bad address fails
//! before the run, naming the flag.
//!
//! The client's modules come from PyPI (`tests/setup.sh`). Without them the client test
//! says so and passes, unless `V2X_REQUIRE_INTEROP` is set (CI sets it): then it fails.

mod common;

use common::bin;
use std::path::Path;
use std::process::Command;

#[test]
fn a_websocket_client_receives_and_decodes_the_live_scene() {
    let have = Command::new("python3")
        .args(["-c", "import websockets, google.protobuf, mcap_ros2"])
        .status()
        .is_ok_and(|s| s.success());
    if !have {
        assert!(
            std::env::var("V2X_REQUIRE_INTEROP").is_err(),
            "V2X_REQUIRE_INTEROP is set but websockets, protobuf or mcap-ros2-support is missing (tests/setup.sh)"
        );
        eprintln!("skipped: python3 websockets, protobuf and mcap-ros2-support not installed (tests/setup.sh)");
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
    let mut c = if std::env::var("V2X_IN_LO_NETNS").as_deref() == Ok("1") {
        Command::new("bash")
    } else {
        let mut c = Command::new(root.join("../shared/tools/lo-netns"));
        c.arg("bash");
        c
    };
    c.env("ROS_DOMAIN_ID", "152").args(["-c", &script]);
    let o = c.output().unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success() && text.contains("\n0 failed"),
        "live view client failed:\n{text}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn a_bad_live_view_address_fails_before_the_run() {
    for (addr, needle) in [("nonsense", "HOST:PORT"), ("127.0.0.1:99999", "port"), (":8765", "empty host")] {
        let o = Command::new(bin())
            .args(["run", "--transport", "direct", "--quiet", "--duration", "1", "--foxglove", addr])
            .output()
            .unwrap();
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && e.contains("--foxglove") && e.contains(needle), "{addr}: {e}");
    }
}
