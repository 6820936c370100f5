//! Record and replay without DDS: a scripted record of an external vehicle's inputs
//! (poses along a street, a pause, payloads, one more than its queue holds) replayed
//! on the direct transport; the replay of the replay is exact; a tampered record is
//! found out; bad records and refused combinations name what is wrong.

mod common;

use common::{command, json};
use std::path::Path;
use std::process::Output;

fn text(o: &Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr))
}

const SCENARIO: &str = r#"
seed = 3
duration_s = 6.0
warmup_s = 0.5
[vehicles]
count = 5
[[vehicles.external]]
id = "ego"
[external]
stale_after_s = 0.5
max_queued_payloads = 4
"#;

/// A scripted record: ego drives along y = 0 at 10 m/s with a pose every 50 ms, but
/// none from 2.0 s to 3.0 s; at 1.0 s it hands over six 200-byte payloads at once (its
/// queue holds four waiting, besides the one the MAC is sending).
fn scripted(dir: &Path) -> (usize, usize) {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(dir.join("scenario.toml"), SCENARIO).unwrap();
    let mut lines = Vec::new();
    let mut n = 0;
    for k in 0..120u64 {
        let t_ns = k * 50_000_000;
        if (2_000_000_000..3_000_000_000).contains(&t_ns) {
            continue;
        }
        let x = -30.0 + 10.0 * t_ns as f64 * 1e-9;
        lines.push(format!(
            r#"{{"t_ns":{t_ns},"node":"ego","pose":{{"x_m":{x:?},"y_m":0.0,"vx_mps":10.0,"vy_mps":0.0}}}}"#
        ));
        n += 1;
        if t_ns == 1_000_000_000 {
            for p in 0..6u8 {
                let hex: String = std::iter::repeat_n(format!("{p:02x}"), 200).collect();
                lines.push(format!(r#"{{"t_ns":{t_ns},"node":"ego","payload":{{"hex":"{hex}","air_bytes":250}}}}"#));
                n += 1;
            }
        }
    }
    lines.push(format!(r#"{{"end":{{"t_ns":6000000000,"partial":false,"inputs":{n}}}}}"#));
    std::fs::write(dir.join("external_inputs.jsonl"), lines.join("\n") + "\n").unwrap();
    (n, 6)
}

fn replay(dir: &Path, out: &Path) -> Output {
    command().args(["run", "--transport", "direct", "-q", "--replay"]).arg(dir).arg("--out").arg(out).output().unwrap()
}

#[test]
fn a_scripted_record_replays_and_its_replay_is_exact() {
    let d = tempfile::tempdir().unwrap();
    let rec = d.path().join("rec");
    let (inputs, payloads) = scripted(&rec);
    let a = d.path().join("a");
    let o = replay(&rec, &a);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("no recorded outputs there to compare with"), "{}", text(&o));
    let s = json(&a.join("summary.json"));
    let e = &s["external"][0];
    assert_eq!(e["id"], "ego");
    assert_eq!(e["poses"].as_u64().unwrap() as usize, inputs - payloads);
    // The pause (last pose at 1.95 s, the next at 3.0 s) went stale once, for
    // 1.05 − 0.5 s.
    assert_eq!(e["stale_episodes"], 1, "{e}");
    assert!((e["stale_s"].as_f64().unwrap() - 0.55).abs() < 1e-9, "{e}");
    assert!((e["max_pose_gap_s"].as_f64().unwrap() - 1.05).abs() < 1e-9, "{e}");
    // Six payloads at once: one goes to the MAC, four wait, one is dropped.
    assert_eq!(e["payloads_received"], 6, "{e}");
    assert_eq!(e["payloads_dropped"], 1, "{e}");
    assert_eq!(e["payloads_sent"], 5, "{e}");
    assert_eq!(s["frames"]["payloads"], 5);
    assert!(e["payload_receptions"].as_u64().unwrap() >= 5 * 4, "every vehicle in range decodes them: {e}");
    // ego is a vehicle like the others: it beacons, and the BLR counts its pairs.
    assert!(s["pairs"]["intended"].as_u64().unwrap() > 0);
    let ts = std::fs::read_to_string(a.join("timeseries.csv")).unwrap();
    assert!(ts.lines().any(|l| l.contains(",ego,")), "ego in the time series");

    // The replay of the replay (a directory with outputs) compares and is exact.
    let b = d.path().join("b");
    let o = replay(&a, &b);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("is exact"), "{}", text(&o));

    // A tampered record (longer payloads on air) is found out, naming each field of
    // summary.json and each file that differs.
    let rec_a = std::fs::read_to_string(a.join("external_inputs.jsonl")).unwrap();
    let tampered = rec_a.replace("\"air_bytes\":250", "\"air_bytes\":1500");
    std::fs::write(a.join("external_inputs.jsonl"), tampered).unwrap();
    let o = replay(&a, &d.path().join("c"));
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("summary.json: `cbr_mean`"), "{}", text(&o));
    assert!(text(&o).contains("timeseries.csv: differs from line"), "{}", text(&o));
    assert!(text(&o).contains("differs from the recorded run"), "{}", text(&o));
}

#[test]
fn bad_records_and_refused_runs_name_what_is_wrong() {
    let d = tempfile::tempdir().unwrap();
    let rec = d.path().join("rec");
    scripted(&rec);
    let body = std::fs::read_to_string(rec.join("external_inputs.jsonl")).unwrap();
    let case = |edit: &dyn Fn(&str) -> String, want: &str| {
        std::fs::write(rec.join("external_inputs.jsonl"), edit(&body)).unwrap();
        let o = replay(&rec, &d.path().join("x"));
        assert_eq!(o.status.code(), Some(2), "{}", text(&o));
        assert!(text(&o).contains(want), "want `{want}` in: {}", text(&o));
    };
    case(&|b| b.replacen("\"node\":\"ego\"", "\"node\":\"veh_9\"", 1), "line 1: node = \"veh_9\": no such node");
    case(
        &|b| b.replacen("\"t_ns\":50000000", "\"t_ns\":55000000", 1),
        "line 2: t_ns = 55000000: inputs take effect at multiples",
    );
    case(&|b| b.lines().filter(|l| !l.contains("\"end\"")).collect::<Vec<_>>().join("\n"), "no end line");
    case(&|b| b.replacen("\"hex\":\"00", "\"hex\":\"zz", 1), "payload.hex");
    // Padded past what a record of this scenario can hold: refused before it is read.
    case(&|b| format!("{}{b}", "\n".repeat(20_000_000)), "more than a record of this scenario can hold");
    std::fs::write(rec.join("external_inputs.jsonl"), &body).unwrap();
    // Not a run directory.
    let o = replay(&d.path().join("nowhere"), &d.path().join("y"));
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o).contains("scenario.toml: no such file"), "{}", text(&o));
    // A replay is direct, unpaced, and never overwrites what it replays.
    let o = command().args(["run", "--replay"]).arg(&rec).output().unwrap();
    assert!(text(&o).contains("--replay runs on the direct transport"), "{}", text(&o));
    let o =
        command().args(["run", "--transport", "direct", "--replay"]).arg(&rec).arg("--out").arg(&rec).output().unwrap();
    assert!(text(&o).contains("must not overwrite"), "{}", text(&o));
    let o = command().args(["run", "--transport", "direct", "--seed", "3", "--replay"]).arg(&rec).output().unwrap();
    assert!(!o.status.success() && text(&o).contains("cannot be used with"), "{}", text(&o));
    // External vehicles need a paced ros2 run; the direct transport only replays them.
    let cfg = d.path().join("ext.toml");
    std::fs::write(&cfg, SCENARIO).unwrap();
    let o = command().args(["run", "--transport", "direct", "--config"]).arg(&cfg).output().unwrap();
    assert!(text(&o).contains("external vehicles (ego)") && text(&o).contains("--replay DIR"), "{}", text(&o));
    let o = command()
        .args(["sweep", "--quiet", "--out"])
        .arg(d.path().join("sw"))
        .arg("--config")
        .arg(&cfg)
        .output()
        .unwrap();
    assert!(!o.status.success(), "{}", text(&o));
    // Bad external vehicles in the config.
    for (bad, want) in [
        ("id = \"veh_3\"", "vehicles.external[0].id"),
        ("id = \"ego\"\npose_topic = \"no/slash\"", "vehicles.external[0].pose_topic"),
        ("id = \"ego\"\npose_type = \"sensor_msgs/Imu\"", "pose_type"),
    ] {
        let c = SCENARIO.replace("id = \"ego\"", bad);
        std::fs::write(&cfg, c).unwrap();
        let o = command().args(["config", "--check"]).arg(&cfg).output().unwrap();
        assert_eq!(o.status.code(), Some(2), "{bad}: {}", text(&o));
        assert!(text(&o).contains(want), "{bad}: want {want} in {}", text(&o));
    }
}
