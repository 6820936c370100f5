//! The `v2x-emu` binary, black box: outputs, determinism, config errors.

mod common;

use common::{command, science};
use std::path::Path;

fn run_to(dir: &Path, args: &[&str]) -> serde_json::Value {
    let out = command().arg("run").args(args).arg("--out").arg(dir).arg("--quiet").output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

#[test]
fn same_seed_same_summary_byte_for_byte_and_other_seeds_differ() {
    let d = tempfile::tempdir().unwrap();
    let args = ["--transport", "direct", "--vehicles", "30", "--duration", "8", "--seed", "7"];
    let a = run_to(&d.path().join("a"), &args);
    let b = run_to(&d.path().join("b"), &args);
    let strip = |p: &Path| {
        std::fs::read_to_string(p.join("summary.json"))
            .unwrap()
            .lines()
            .filter(|l| !l.contains("\"wall_time_s\""))
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(strip(&d.path().join("a")), strip(&d.path().join("b")), "byte-identical but wall time");
    for f in ["delay_cdf.csv", "prr_distance.csv", "timeseries.csv"] {
        assert_eq!(
            std::fs::read(d.path().join("a").join(f)).unwrap(),
            std::fs::read(d.path().join("b").join(f)).unwrap(),
            "{f}"
        );
    }
    assert_eq!(science(a.clone()), science(b));
    let c =
        run_to(&d.path().join("c"), &["--transport", "direct", "--vehicles", "30", "--duration", "8", "--seed", "8"]);
    assert_ne!(a["delay_s"], c["delay_s"]);
    assert_ne!(a["frames"], c["frames"]);
}

#[test]
fn default_run_writes_every_summary_field_and_the_csvs() {
    let d = tempfile::tempdir().unwrap();
    let s = run_to(d.path(), &["--transport", "direct", "--vehicles", "80", "--seed", "1", "--duration", "5"]);
    for k in [
        "vehicles",
        "rsus",
        "radius_m",
        "duration_s",
        "seed",
        "transport",
        "blr",
        "delay_s",
        "frames",
        "cbr_mean",
        "mean_beacon_rate_hz",
        "wall_time_s",
        "drop_causes",
        "pairs",
    ] {
        assert!(s.get(k).is_some(), "summary.json lacks {k}");
    }
    for k in ["mean", "p50", "p85", "p95", "p99"] {
        assert!(s["delay_s"][k].as_f64().unwrap() > 0.0, "delay {k}");
    }
    for k in ["transmitted", "decoded", "collisions"] {
        assert!(s["frames"][k].as_u64().is_some(), "frames.{k}");
    }
    assert_eq!(s["vehicles"], 80);
    assert_eq!(s["rsus"], 4);
    assert_eq!(s["radius_m"], 250.0);
    assert_eq!(s["transport"], "direct");
    let blr = s["blr"].as_f64().unwrap();
    assert!((0.0..=1.0).contains(&blr));
    let p = &s["pairs"];
    assert_eq!(p["intended"].as_u64().unwrap(), p["delivered"].as_u64().unwrap() + p["lost"].as_u64().unwrap());
    assert!((blr - p["lost"].as_f64().unwrap() / p["intended"].as_f64().unwrap()).abs() < 1e-12);

    let head = |f: &str| std::fs::read_to_string(d.path().join(f)).unwrap().lines().next().unwrap().to_string();
    assert_eq!(head("delay_cdf.csv"), "delay_s,cdf");
    assert_eq!(head("prr_distance.csv"), "distance_from_m,distance_to_m,attempts,received,prr");
    assert_eq!(
        head("timeseries.csv"),
        "t_s,node,kind,n_est,cw,beacon_rate_hz,tx_power_dbm,queue_len,dropped,cbr,x_m,y_m"
    );
    let ts = std::fs::read_to_string(d.path().join("timeseries.csv")).unwrap();
    // 84 nodes, every 100 ms over 5 s.
    assert_eq!(ts.lines().count() - 1, 84 * 50);
    assert!(ts.contains(",veh_79,vehicle,") && ts.contains(",rsu_3,rsu,"));
    let cdf = std::fs::read_to_string(d.path().join("delay_cdf.csv")).unwrap();
    let last: f64 = cdf.lines().last().unwrap().split(',').nth(1).unwrap().parse().unwrap();
    assert!((last - 1.0).abs() < 1e-12, "CDF reaches 1 at the deadline");
}

fn run_err(args: &[&str]) -> String {
    let out = command().args(["run", "--transport", "direct"]).args(args).arg("--quiet").output().unwrap();
    assert!(!out.status.success(), "should fail: {args:?}");
    let e = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(!e.contains("panicked"), "no panic: {e}");
    e
}

#[test]
fn bad_configs_are_rejected_with_the_key_and_range() {
    let d = tempfile::tempdir().unwrap();
    let write = |name: &str, text: &str| {
        let p = d.path().join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let e = run_err(&["--config", &write("a.toml", "[mac]\nslot_time_us = 9\n")]);
    assert!(e.contains("slot_time_us") && e.contains("slot_us"), "{e}");
    let e = run_err(&["--config", &write("b.toml", "[vehicles]\ncount = \"many\"\n")]);
    assert!(e.contains("vehicles.count"), "{e}");
    let e = run_err(&["--config", &write("c.toml", "[propagation]\nnlos_sigma_db = -1\n")]);
    assert!(e.contains("propagation.nlos_sigma_db") && e.contains("[0, 30]"), "{e}");
    let e = run_err(&["--config", &write("d.toml", "[propagation]\nlos_model = \"sometimes\"\n")]);
    assert!(e.contains("propagation.los_model") && e.contains("tr37885"), "{e}");
    let e = run_err(&["--config", &write("e.toml", "duration_s = 60\n[area\n")]);
    assert!(e.contains("e.toml"), "{e}");
    let e = run_err(&["--config", &d.path().join("missing.toml").to_string_lossy()]);
    assert!(e.contains("missing.toml"), "{e}");
    let e = run_err(&["--radius=-5"]);
    assert!(e.contains("area.radius_m"), "{e}");
    let e = run_err(&["--preset", "nope"]);
    assert!(e.contains("paper-250m"), "{e}");
    // The largest u64 parses, but a scenario file cannot hold it: named before the run.
    let e = run_err(&["--seed", "18446744073709551615"]);
    assert!(e.contains("seed") && e.contains("0 to 9223372036854775807"), "{e}");
}

#[test]
fn config_subcommand_prints_a_complete_file_that_round_trips() {
    let out = command().args(["config", "--preset", "baseline"]).output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let c = v2x_core::config::Config::from_toml_str(&text, "printed").unwrap();
    assert_eq!(c, v2x_core::config::Config::preset("baseline").unwrap());
    for key in [
        "[mechanisms]",
        "adaptive_cw = false",
        "sinr_threshold_db",
        "implicit_ack_timeout_ms",
        "[beacons]",
        "format = \"fixed\"",
        "[beacons.cam]",
        "n_gen_cam = 3",
        "[geo]",
        "origin_lat_deg",
        "udp_btp_header = true",
    ] {
        assert!(text.contains(key), "{key}");
    }
}

#[test]
fn echo_names_the_topics_it_reads_when_given_another() {
    let out = command().args(["echo", "/v2x/veh_0/downlink", "--count", "1", "--timeout", "1"]).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("/v2x/veh_0/downlink is none of them") && err.contains("/v2x/markers"), "{err}");
    assert!(!err.contains("setup failed"), "not a setup failure: {err}");
}

#[test]
fn outputs_that_cannot_be_written_leave_no_temporary_files() {
    // summary.json cannot take its place (a directory is in the way): the run fails
    // naming it, and none of its temporary files (.NAME.tmp-PID) stays behind.
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("out");
    std::fs::create_dir_all(out.join("summary.json").join("in-the-way")).unwrap();
    let o = command()
        .args(["run", "--transport", "direct", "--quiet", "--duration", "3", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && e.contains("summary.json"), "{e}");
    let left: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".tmp-"))
        .collect();
    assert!(left.is_empty(), "temporary files left: {left:?}");
}

/// A long recorded run into `out`, 1.5 s after its start (under way, recording), and
/// its pid.
fn long_recorded_run(out: &std::path::Path) -> (std::process::Child, String) {
    let child = command()
        .args(["run", "--transport", "direct", "--quiet", "--vehicles", "500", "--radius", "500"])
        .args(["--duration", "600", "--seed", "8", "--record", "--out"])
        .arg(out)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let pid = child.id().to_string();
    (child, pid)
}

#[test]
fn a_second_signal_aborts_with_its_own_code_and_the_folder_says_so() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("out");
    // An earlier run's outputs in the folder.
    let o = command()
        .args(["run", "--transport", "direct", "--quiet", "--duration", "3", "--seed", "7", "--record", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(!out.join("INCOMPLETE").exists(), "a finished run leaves no marker");
    let (child, pid) = long_recorded_run(&out);
    std::process::Command::new("kill").args(["-INT", &pid]).status().unwrap();
    std::thread::sleep(std::time::Duration::from_millis(50));
    std::process::Command::new("kill").args(["-INT", &pid]).status().unwrap();
    let o = child.wait_with_output().unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(131), "{e}");
    assert!(e.contains("aborted by a second signal: outputs not written"), "{e}");
    let note = std::fs::read_to_string(out.join("INCOMPLETE")).unwrap();
    assert!(note.contains("aborted by a second signal") && note.contains("none is this run's result"), "{note}");
    // The recording under way is never left under its final name.
    assert!(!out.join("bag/v2x_0.mcap").exists() && !out.join("bag/metadata.yaml").exists());
    // Nor one finished after the first signal, while the other outputs were written.
    let (child, pid) = long_recorded_run(&out);
    std::process::Command::new("kill").args(["-INT", &pid]).status().unwrap();
    let t0 = std::time::Instant::now();
    while !out.join("bag/v2x_0.mcap").exists() && t0.elapsed() < std::time::Duration::from_secs(60) {
        std::thread::sleep(std::time::Duration::from_micros(200));
    }
    std::process::Command::new("kill").args(["-INT", &pid]).status().unwrap();
    let o = child.wait_with_output().unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    match o.status.code() {
        // The second signal came while the outputs were written: the recording withdrawn.
        Some(131) => {
            assert!(e.contains("is left as v2x_0.mcap.part"), "{e}");
            assert!(out.join("bag/v2x_0.mcap.part").exists() && !out.join("bag/v2x_0.mcap").exists(), "{e}");
            assert!(!out.join("bag/metadata.yaml").exists() && out.join("INCOMPLETE").exists(), "{e}");
        }
        // It came after they were all in place: a clean interrupt, everything finished.
        Some(130) => {
            assert!(out.join("bag/metadata.yaml").exists() && !out.join("INCOMPLETE").exists(), "{e}");
            assert!(std::fs::read_to_string(out.join("summary.json")).unwrap().contains("\"partial\": true"));
        }
        c => panic!("exit {c:?}: {e}"),
    }
    // A later run that finishes removes the marker.
    let o = command()
        .args(["run", "--transport", "direct", "--quiet", "--duration", "3", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(!out.join("INCOMPLETE").exists());
}
