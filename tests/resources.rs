//! Bad and careless input (issue 10): runs that cannot fit are refused with their
//! estimate before they start, nothing-measured runs fail, interrupted runs are
//! unbiased, outputs are whole, and the small input checks name what is wrong.

mod common;

use common::{command, write};
use std::process::{Command, Output};
use std::sync::Arc;
use v2x_core::config::Config;
use v2x_core::direct::{self, DirectNetwork};
use v2x_core::scenario::Scenario;
use v2x_core::time::SimTime;
use v2x_emu::lab::output::Summary;

fn v2x(args: &[&str]) -> Output {
    command().args(args).output().unwrap()
}

fn stderr(o: &Output) -> String {
    let e = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(!e.contains("panicked"), "no panic: {e}");
    e
}

#[test]
fn runs_that_cannot_fit_are_refused_with_their_estimate_before_they_start() {
    let d = tempfile::tempdir().unwrap();
    let o = v2x(&["run", "--transport", "direct", "--vehicles", "100000", "--quiet"]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("this run needs about") && e.contains("GB") && e.contains("100000 vehicles"), "{e}");
    assert!(e.contains("--max-memory-gb"), "{e}");

    let long = write(d.path(), "long.toml", "duration_s = 1e6\n");
    let o = v2x(&["config", "--check", &long]);
    let e = stderr(&o);
    assert!(!o.status.success() && e.contains("timeseries.csv") && e.contains("long.toml"), "{e}");
    let o = v2x(&["run", "--transport", "direct", "--config", &long, "--quiet"]);
    assert!(!o.status.success() && stderr(&o).contains("this run needs about"));

    // An explicit bound is obeyed.
    let o = v2x(&["run", "--transport", "direct", "--max-memory-gb", "0.001", "--quiet"]);
    let e = stderr(&o);
    assert!(!o.status.success() && e.contains("--max-memory-gb"), "{e}");

    // The 3 600 s deadline fits: its delay histogram is bounded.
    let dl = write(d.path(), "dl.toml", "duration_s = 0.04\n[metrics]\ndeadline_s = 3600.0\n");
    let o = v2x(&["config", "--check", &dl]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success() && out.contains("ok; a run needs about"), "{out}{}", stderr(&o));
    assert!(stderr(&o).contains("would measure nothing"), "{}", stderr(&o));
    let dir = d.path().join("dl");
    let o = command()
        .args(["run", "--transport", "direct", "--quiet", "--config", &dl, "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    let cdf = std::fs::read_to_string(dir.join("delay_cdf.csv")).unwrap();
    assert!(cdf.lines().count() <= 1002, "about 1 001 rows, not one per ms: {}", cdf.lines().count());
    assert!(cdf.lines().nth(2).unwrap().starts_with("3.6,"), "3.6 s steps: {:?}", cdf.lines().nth(2));
}

#[test]
fn a_run_that_measures_nothing_fails_and_says_why() {
    let d = tempfile::tempdir().unwrap();
    let cases: [(&str, &[&str]); 3] = [
        ("dur1", &["--duration", "1"]),
        ("one", &["--vehicles", "1", "--duration", "3"]),
        ("none", &["--vehicles", "0", "--duration", "3"]),
    ];
    for (name, args) in cases {
        let dir = d.path().join(name);
        let o = command()
            .args(["run", "--transport", "direct", "--quiet"])
            .args(args)
            .arg("--out")
            .arg(&dir)
            .output()
            .unwrap();
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(3), "{name}: {e}");
        assert!(e.contains("nothing was measured") && e.contains("blr is null"), "{name}: {e}");
        let s: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
        assert!(s["blr"].is_null(), "{name}: {}", s["blr"]);
    }
    let warm = write(d.path(), "warm.toml", "duration_s = 5.0\nwarmup_s = 5.0\n");
    let o = v2x(&["run", "--transport", "direct", "--quiet", "--config", &warm]);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    // An awareness range that holds no receiver: the area-wide BLR stands, the
    // awareness BLR is null and said so.
    let aw = write(d.path(), "aw.toml", "duration_s = 3.0\n[metrics]\nawareness_range_m = 0.0001\n");
    let dir = d.path().join("aw");
    let o = command()
        .args(["run", "--transport", "direct", "--quiet", "--config", &aw, "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(o.status.success() && stderr(&o).contains("no pair within the awareness range"), "{}", stderr(&o));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert!(s["awareness"]["blr"].is_null() && s["blr"].is_number(), "{s}");
}

/// A run interrupted at t has the metrics of a complete run of duration t: the time
/// averages cover what was simulated, and beacons whose deadline lies beyond t are
/// left out, not counted lost.
#[test]
fn an_interrupted_run_has_the_metrics_of_a_shorter_complete_run() {
    let text = |d: f64| format!("seed = 5\nduration_s = {d}\n[vehicles]\ncount = 30\n");
    let sc = |d: f64| Arc::new(Scenario::new(&Config::from_toml_str(&text(d), "t").unwrap()).unwrap());
    let mut net = DirectNetwork::new(sc(12.0));
    let (reached, _) = net.run_until(SimTime::from_secs_f64(7.0), |_| true);
    assert_eq!(reached, SimTime::from_secs_f64(7.0));
    let channel = net.channel;
    let (metrics, stats) = (channel.metrics, channel.stats);
    let cut = v2x_core::run::RunResult {
        scenario: sc(12.0),
        metrics,
        stats,
        transport: v2x_core::run::Transport::Direct,
        wall_time_s: 0.0,
        simulated_s: 7.0,
        partial: true,
        lost_nodes: Vec::new(),
        inputs: Vec::new(),
        tainted: false,
        sink_reports: Vec::new(),
        sink_error: None,
    };
    let whole = direct::run(sc(7.0), |_| true);
    let (a, b) = (serde_json::to_value(Summary::of(&cut)).unwrap(), serde_json::to_value(Summary::of(&whole)).unwrap());
    let differing: Vec<&String> = a.as_object().unwrap().keys().filter(|k| a[k.as_str()] != b[k.as_str()]).collect();
    assert_eq!(differing, ["duration_s", "partial"], "{a:#}\n{b:#}");
    assert!(b["pairs"]["intended"].as_u64().unwrap() > 1000);
}

#[test]
fn outputs_are_whole_and_a_bad_out_fails_before_the_run() {
    let d = tempfile::tempdir().unwrap();
    let file = write(d.path(), "afile", "");
    let started = std::time::Instant::now();
    let o = v2x(&["run", "--transport", "direct", "--quiet", "--duration", "600", "--out", &file]);
    let e = stderr(&o);
    assert!(!o.status.success() && e.contains("--out") && e.contains("not a directory"), "{e}");
    assert!(started.elapsed().as_secs_f64() < 2.0, "refused before a 600 s run, not after it");

    // A transport.json of an earlier (ros2) run does not stay beside direct outputs; no
    // temporary file is left behind.
    let dir = d.path().join("out");
    std::fs::create_dir(&dir).unwrap();
    std::fs::write(dir.join("transport.json"), "{}").unwrap();
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    let o = command()
        .args(["run", "--transport", "direct", "--quiet", "--duration", "3", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let mut names: Vec<String> =
        std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().to_string()).collect();
    names.sort();
    assert_eq!(
        names,
        [
            "delay_cdf.csv",
            "external_inputs.jsonl",
            "nodes.csv",
            "notes.txt",
            "prr_distance.csv",
            "scenario.toml",
            "summary.json",
            "timeseries.csv"
        ]
    );
}

#[test]
fn small_input_errors_name_what_is_wrong() {
    let d = tempfile::tempdir().unwrap();
    let err = |text: &str| {
        let f = write(d.path(), "c.toml", text);
        let o = v2x(&["config", "--check", &f]);
        assert!(!o.status.success(), "should fail: {text}");
        stderr(&o)
    };
    let e = err("[rate_game]\ninitial_rate_hz = 7.0\n");
    assert!(e.contains("rate_game.initial_rate_hz") && e.contains("rates_hz"), "{e}");
    let e = err("[vehicles]\ncount = 2\nmobility = \"static\"\npositions = [[0.0, 0.0, 5.0], [1.0, 1.0]]\n");
    assert!(e.contains("vehicles.positions") && e.contains("[x_m, y_m]"), "{e}");
    let e = err("[rsus]\ncount = 1\npositions = [[0.0]]\n");
    assert!(e.contains("rsus.positions"), "{e}");
    let e = err("duration_s = 10.0\nseed = 99999999999999999999999\n");
    assert!(e.contains("line 2") && e.contains("seed = 9999") && !e.contains("`.`"), "{e}");
    let e = err("[mac]\ncw_max = 3\ncw_min_base = 15\n");
    assert!(e.contains("mac.cw_min_base") && !e.contains("rsus.cw"), "{e}");
    let o = v2x(&["config", "--check", d.path().to_str().unwrap()]);
    let e = stderr(&o);
    assert!(!o.status.success() && e.contains("directory") && !e.contains("os error 21): Is a"), "{e}");
    let o = v2x(&["config", "--check", "/dev/zero"]);
    let e = stderr(&o);
    assert!(!o.status.success() && e.contains("not a regular file"), "{e}");
    let fifo = d.path().join("fifo");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let o = v2x(&["config", "--check", fifo.to_str().unwrap()]);
    assert!(!o.status.success() && stderr(&o).contains("not a regular file"), "a FIFO is refused, not read");
    let big = d.path().join("big.toml");
    std::fs::write(&big, format!("# {}\n", "x".repeat(5 << 20))).unwrap();
    let o = v2x(&["config", "--check", big.to_str().unwrap()]);
    let e = stderr(&o);
    assert!(!o.status.success() && e.contains("MiB"), "{e}");

    let o = v2x(&["sweep", "--jobs", "0"]);
    assert!(!o.status.success() && stderr(&o).contains("--jobs 0: allowed range is [1, 1024]"));
    let o = v2x(&["bench", "--repeat", "0"]);
    assert!(!o.status.success() && stderr(&o).contains("--repeat 0: allowed range is [1, 1000]"));
}

#[test]
fn duplicated_sweep_grid_values_are_refused() {
    let d = tempfile::tempdir().unwrap();
    for (key, text) in [
        ("radii_m", "radii_m = [250.0, 250.0]\nvehicles = [20]\n"),
        ("vehicles", "radii_m = [250.0]\nvehicles = [20, 40, 20]\n"),
        ("variants", "radii_m = [250.0]\nvehicles = [20]\nvariants = [\"adaptive\", \"adaptive\"]\n"),
    ] {
        let f = write(d.path(), "s.toml", &format!("seeds = 1\n{text}"));
        let o = v2x(&["sweep", "--quiet", "--config", &f, "--out", d.path().join("o").to_str().unwrap()]);
        let e = stderr(&o);
        assert!(!o.status.success() && e.contains(key) && e.contains("repeats an earlier one"), "{key}: {e}");
    }
}
