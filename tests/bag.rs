//! Recordings (`run --record`): the same MCAP bytes on both transports, results
//! unchanged by recording, independent readers (rosbags, mcap-ros2-support,
//! pymcap-cli doctor) decode every message with the numbers the CSVs give, and bad
//! directories fail before the run.
//!
//! The readers come from PyPI (`tests/setup.sh`). Without them the reader test says so
//! and passes, unless `V2X_REQUIRE_INTEROP` is set (CI sets it): then it fails.

mod common;

use common::{bin, lo_netns, ok, science, summary};
use std::path::Path;
use std::process::{Command, Output};

fn run(transport: &str, out: &Path, extra: &[&str], domain_id: u16) -> Output {
    let mut c = match (transport, lo_netns()) {
        ("ros2", Some(w)) => {
            let mut c = Command::new(w);
            c.arg(bin());
            c
        }
        _ => Command::new(bin()),
    };
    c.env("ROS_DOMAIN_ID", domain_id.to_string());
    c.args(["run", "--transport", transport, "--quiet", "--out"]).arg(out).args(extra);
    c.output().unwrap()
}

const ARGS: [&str; 8] = ["--vehicles", "20", "--duration", "5", "--seed", "3", "--radius", "250"];

#[test]
fn both_transports_record_the_same_bytes_and_recording_changes_no_result() {
    let d = tempfile::tempdir().unwrap();
    let (direct, ros2, plain) = (d.path().join("direct"), d.path().join("ros2"), d.path().join("plain"));
    let rec = |a: &[&str]| -> Vec<String> {
        a.iter().map(std::string::ToString::to_string).chain(["--record".to_string()]).collect()
    };
    let args: Vec<String> = rec(&ARGS);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    ok(&run("direct", &direct, &args, 150), "direct run with --record");
    ok(&run("ros2", &ros2, &args, 150), "ros2 run with --record");
    ok(&run("direct", &plain, &ARGS, 150), "direct run");
    // The recording changes nothing the run measures, and neither does the transport.
    assert_eq!(science(summary(&direct)), science(summary(&plain)), "recording changed summary.json");
    assert_eq!(science(summary(&direct)), science(summary(&ros2)), "transports differ");
    for f in ["timeseries.csv", "nodes.csv", "delay_cdf.csv"] {
        assert_eq!(std::fs::read(direct.join(f)).unwrap(), std::fs::read(plain.join(f)).unwrap(), "{f}");
    }
    // ChannelStats.lag_s is the one field that may differ (a paced run's wall-clock
    // lag); at --pace max it is 0 on both, so the files are the same bytes.
    for f in ["v2x_0.mcap", "metadata.yaml"] {
        let (a, b) =
            (std::fs::read(direct.join("bag").join(f)).unwrap(), std::fs::read(ros2.join("bag").join(f)).unwrap());
        assert!(a.len() > 1000, "{f} has {} bytes", a.len());
        assert!(a == b, "bag/{f} differs between the direct and the ros2 transport");
    }
    let meta = std::fs::read_to_string(direct.join("bag/metadata.yaml")).unwrap();
    for needle in ["storage_identifier: mcap", "name: /v2x/veh_0/rx", "type: v2x_msgs/msg/RxFrames", "RIHS01_"] {
        assert!(meta.contains(needle), "metadata.yaml lacks {needle:?}");
    }
}

#[test]
fn independent_readers_decode_every_message_with_the_csv_numbers() {
    let have = Command::new("python3")
        .args([
            "-c",
            "import rosbags, mcap_ros2, ruamel.yaml; import shutil, sys; sys.exit(shutil.which('pymcap-cli') is None)",
        ])
        .status()
        .is_ok_and(|s| s.success());
    if !have {
        assert!(
            std::env::var("V2X_REQUIRE_INTEROP").is_err(),
            "V2X_REQUIRE_INTEROP is set but rosbags, mcap-ros2-support or pymcap-cli is missing (tests/setup.sh)"
        );
        eprintln!("skipped: rosbags, mcap-ros2-support and pymcap-cli not installed (tests/setup.sh)");
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("run");
    let mut args: Vec<&str> = ARGS.to_vec();
    args.push("--record");
    ok(&run("direct", &out, &args, 151), "direct run with --record");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bag/check_bag.py");
    let o = Command::new("python3").arg(script).arg(&out).output().unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success() && text.contains("\n0 failed"),
        "readers disagree:\n{text}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn a_recording_directory_that_cannot_be_used_fails_before_the_run() {
    let d = tempfile::tempdir().unwrap();
    let o = Command::new(bin()).args(["run", "--transport", "direct", "--quiet", "--record"]).output().unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && e.contains("--record") && e.contains("--out"), "{e}");
    let file = d.path().join("a-file");
    std::fs::write(&file, b"x").unwrap();
    let o = Command::new(bin())
        .args(["run", "--transport", "direct", "--quiet", "--duration", "1", "--record"])
        .arg(&file)
        .output()
        .unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && e.contains("--record") && e.contains("not a directory"), "{e}");
}

#[test]
fn a_recording_replaces_only_its_own_and_is_never_left_half_written() {
    let d = tempfile::tempdir().unwrap();
    let bag = d.path().join("bag");
    let rec = |seed: &str| {
        Command::new(bin())
            .args(["run", "--transport", "direct", "--quiet", "--duration", "3", "--seed", seed, "--record"])
            .arg(&bag)
            .output()
            .unwrap()
    };
    // Twice into one folder: the second replaces the first, whole.
    assert!(rec("1").status.success());
    let first = std::fs::read(bag.join("v2x_0.mcap")).unwrap();
    assert!(rec("2").status.success());
    let second = std::fs::read(bag.join("v2x_0.mcap")).unwrap();
    assert_ne!(first, second, "the second recording replaced the first");
    let mut names: Vec<String> =
        std::fs::read_dir(&bag).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    assert_eq!(names, ["metadata.yaml", "v2x_0.mcap"], "no part file is left once complete");
    // A folder holding anything else (another bag's split file) is refused, naming it,
    // and left as it was.
    std::fs::write(bag.join("v2x_1.mcap"), b"someone else's").unwrap();
    let o = rec("3");
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && e.contains("holds files that are not a v2x-emu recording (v2x_1.mcap)"), "{e}");
    assert_eq!(std::fs::read(bag.join("v2x_0.mcap")).unwrap(), second, "the folder is untouched");
}
