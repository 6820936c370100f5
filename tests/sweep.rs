//! `v2x-emu sweep` and `v2x-emu layout`, black box.

mod common;

use common::command;
use std::path::Path;

const SMALL: &str = r#"
seed = 9
seeds = 2
duration_s = 3.0
radii_m = [250.0]
vehicles = [10, 20]
variants = ["adaptive"]
"#;

fn sweep(file: &Path, out: &Path) -> String {
    let o = command()
        .args(["sweep", "--quiet", "--jobs", "2", "--config"])
        .arg(file)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).unwrap()
}

#[test]
fn small_sweep_end_to_end_resumes_and_reruns_a_point_alone() {
    let d = tempfile::tempdir().unwrap();
    let file = d.path().join("small.toml");
    std::fs::write(&file, SMALL).unwrap();
    let out = d.path().join("out");
    let first = sweep(&file, &out);
    assert!(first.contains("4 runs (4 computed, 0 reused, 0 stale recomputed, 0 edited recomputed)"), "{first}");

    let runs = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    assert_eq!(
        runs.lines().next().unwrap(),
        "radius_m,vehicles,variant,seed_index,seed,blr,blr_awareness,delay_mean_s,delay_p85_s,cbr_mean,mean_beacon_rate_hz,frames_transmitted"
    );
    assert_eq!(runs.lines().count(), 1 + 4);
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert_eq!(summary.lines().next().unwrap(), "radius_m,vehicles,variant,metric,n,mean,ci95");
    assert!(summary.lines().any(|l| l.starts_with("250.0,20,adaptive,blr,2,")), "{summary}");
    for fig in [
        "blr_vs_vehicles_250m",
        "delay_cdf_250m",
        "blr_vs_radius",
        "prr_vs_distance_250m",
        "cbr_vs_vehicles",
        "beacon_rate_vs_vehicles",
        "rsu_power_vs_vehicles",
        "delay_p85_vs_vehicles",
        "blr_causes_250m",
        "awareness_vs_vehicles_250m",
        "peak_aoi_vs_distance_250m",
    ] {
        for ext in ["png", "svg"] {
            let p = out.join("figures").join(format!("{fig}.{ext}"));
            assert!(std::fs::metadata(&p).is_ok_and(|m| m.len() > 1000), "{} missing", p.display());
        }
    }
    let svg = std::fs::read_to_string(out.join("figures/blr_vs_vehicles_250m.svg")).unwrap();
    assert!(svg.contains("BLR [%]") && svg.contains("vehicles") && svg.contains("adaptive"), "axis labels and legend");

    // Restart: nothing is recomputed, the outputs are the same.
    let point_file = out.join("points/r250_v20_adaptive_s1.json");
    let mtime = std::fs::metadata(&point_file).unwrap().modified().unwrap();
    let again = sweep(&file, &out);
    assert!(again.contains("(0 computed, 4 reused, 0 stale recomputed, 0 edited recomputed)"), "{again}");
    assert_eq!(std::fs::metadata(&point_file).unwrap().modified().unwrap(), mtime);
    assert_eq!(std::fs::read_to_string(out.join("runs.csv")).unwrap(), runs);

    // A changed scenario makes every finished point stale: a shorter duration, then a
    // base preset, are recomputed, never reused with old numbers.
    let shorter = d.path().join("shorter.toml");
    std::fs::write(&shorter, SMALL.replace("duration_s = 3.0", "duration_s = 2.0")).unwrap();
    let o = sweep(&shorter, &out);
    assert!(o.contains("(4 computed, 0 reused, 4 stale recomputed, 0 edited recomputed)"), "{o}");
    let based = d.path().join("based.toml");
    std::fs::write(&based, format!("base_preset = \"paper-eval-250m\"\n{SMALL}")).unwrap();
    let o = sweep(&based, &out);
    assert!(o.contains("(4 computed, 0 reused, 4 stale recomputed, 0 edited recomputed)"), "{o}");
    let o = sweep(&based, &out);
    assert!(o.contains("(0 computed, 4 reused, 0 stale recomputed, 0 edited recomputed)"), "{o}");
    // Back to the original scenario: recomputed once more, with the original numbers.
    assert!(sweep(&file, &out).contains("4 stale recomputed"));
    assert_eq!(std::fs::read_to_string(out.join("runs.csv")).unwrap(), runs);
    // An edited point result (its numbers no longer match its digest) is recomputed and
    // named, never reused.
    let text = std::fs::read_to_string(&point_file).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["summary"]["blr"] = serde_json::json!(0.5);
    std::fs::write(&point_file, serde_json::to_string(&v).unwrap()).unwrap();
    let o = sweep(&file, &out);
    assert!(o.contains("(1 computed, 3 reused, 0 stale recomputed, 1 edited recomputed)"), "{o}");
    assert_eq!(std::fs::read_to_string(out.join("runs.csv")).unwrap(), runs);

    // A point rerun alone with `v2x-emu run` reproduces its row.
    let alone = d.path().join("alone");
    let o = command()
        .args(["run", "--transport", "direct", "--quiet", "--config"])
        .arg(out.join("points/r250_v20_adaptive_s1.toml"))
        .arg("--out")
        .arg(&alone)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(alone.join("summary.json")).unwrap()).unwrap();
    let p: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&point_file).unwrap()).unwrap();
    let mut s2 = s.clone();
    s2.as_object_mut().unwrap().remove("wall_time_s");
    assert_eq!(s2, p["summary"], "the point's summary is reproduced by a lone run");
    let row = runs.lines().find(|l| l.starts_with("250.0,20,adaptive,1,")).unwrap();
    assert!(row.contains(&format!(",{},", s["seed"])), "{row}");
    assert!(row.contains(&format!(",{},", s["blr"])), "{row} vs {}", s["blr"]);
}

#[test]
fn the_rate_matched_baseline_runs_at_its_adaptive_points_mean_rate() {
    let d = tempfile::tempdir().unwrap();
    let file = d.path().join("matched.toml");
    let text = "seed = 4\nseeds = 2\nduration_s = 4.0\nradii_m = [250.0]\nvehicles = [60]\n\
                variants = [\"adaptive\", \"baseline\", \"baseline-rate-matched\"]\n";
    std::fs::write(&file, text).unwrap();
    let out = d.path().join("out");
    let first = sweep(&file, &out);
    assert!(first.contains("6 runs (6 computed, 0 reused"), "{first}");
    let point = |variant: &str, k: u32| -> serde_json::Value {
        let p = out.join("points").join(format!("r250_v60_{variant}_s{k}.json"));
        serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap()
    };
    for k in 0..2 {
        let (a, m, b) = (point("adaptive", k), point("baseline-rate-matched", k), point("baseline", k));
        let rate = a["summary"]["mean_beacon_rate_hz"].as_f64().unwrap();
        assert!(rate < 9.0, "the game lowered the rate at 60 vehicles: {rate}");
        assert_eq!(m["point"]["rate_hz"].as_f64(), Some(rate), "seed {k}");
        assert_eq!(m["config"]["rate_game"]["initial_rate_hz"].as_f64(), Some(rate));
        assert_eq!(m["config"]["seed"], a["config"]["seed"], "the same trajectories");
        assert_eq!(m["config"]["mechanisms"], b["config"]["mechanisms"], "the baseline's mechanisms");
        // It sends at that rate (within the beacons of the first interval).
        let sent = m["summary"]["mean_beacon_rate_hz"].as_f64().unwrap();
        assert!((sent - rate).abs() < 0.05 * rate + 0.3, "seed {k}: {sent} Hz sent at {rate} Hz");
    }
    // Reused on a second run, rate and all.
    let again = sweep(&file, &out);
    assert!(again.contains("6 runs (0 computed, 6 reused"), "{again}");
    // Without the adaptive variant there is no rate to match.
    std::fs::write(&file, text.replace("\"adaptive\", ", "")).unwrap();
    let o = command().args(["sweep", "--quiet", "--config"]).arg(&file).arg("--out").arg(&out).output().unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && e.contains("variants") && e.contains("add \"adaptive\""), "{e}");
}

#[test]
fn bad_sweep_files_are_rejected() {
    let d = tempfile::tempdir().unwrap();
    for (text, want) in [
        ("variants = [\"adaptive\", \"turbo\"]\n", "variants[1]"),
        ("vehicles = []\n", "empty"),
        ("radii_m = []\n", "empty"),
        ("seeds = 0\n", "seeds"),
        ("radius = [250.0]\n", "radius"),
        ("radii_m = [-5.0]\nvehicles = [10]\nvariants = [\"adaptive\"]\nseeds = 1\n", "area.radius_m"),
    ] {
        let file = d.path().join("bad.toml");
        std::fs::write(&file, text).unwrap();
        let o = command()
            .args(["sweep", "--quiet", "--config"])
            .arg(&file)
            .arg("--out")
            .arg(d.path().join("o"))
            .output()
            .unwrap();
        assert!(!o.status.success(), "{text}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains(want) && !e.contains("panicked"), "{text}: {e}");
    }
}

#[test]
fn layout_draws_svg_and_png() {
    let d = tempfile::tempdir().unwrap();
    for ext in ["svg", "png"] {
        let p = d.path().join(format!("layout.{ext}"));
        let o = command().args(["layout", "--vehicles", "30", "--out"]).arg(&p).output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert!(std::fs::metadata(&p).unwrap().len() > 1000);
    }
    let svg = std::fs::read_to_string(d.path().join("layout.svg")).unwrap();
    assert!(svg.contains("RSUs (4)") && svg.contains("vehicles at t = 0 (30)"));
    let o = command().args(["layout", "--out"]).arg(d.path().join("layout.pdf")).output().unwrap();
    assert!(!o.status.success());
}
