//! SUMO in lock step with the run (`run --sumo SUMOCFG`), black box: on either transport
//! the same trace and the same results, the replay exact without SUMO, SUMO never far
//! ahead of a paced run, and too few node ids for SUMO's vehicles named. (The ego on
//! SUMO's roads, driven by an rclpy stack, is in tests/rcl.rs.)
//!
//! DDS domains: 215, 217.

mod common;

use common::{bin, finish, require_sumo, root, science, spawn, stderr, summary, v2x_on};
use std::path::Path;
use std::process::Command;
use std::time::Duration;

fn spider() -> String {
    root().join("config/sumo/spider-250/spider.sumocfg").display().to_string()
}

/// The last timestep of an FCD file [s].
fn last_step_s(fcd: &Path) -> f64 {
    let text = std::fs::read_to_string(fcd).unwrap();
    let l = text.lines().rev().find(|l| l.contains("<timestep ")).expect("a timestep");
    let i = l.find("time=\"").unwrap() + 6;
    l[i..i + l[i..].find('"').unwrap()].parse().unwrap()
}

/// `nodes.csv`'s trace columns: (SUMO id, present from [s], present to [s]) per vehicle
/// node, empty for a node id no vehicle took.
fn presence(dir: &Path) -> Vec<(String, String, String)> {
    let text = std::fs::read_to_string(dir.join("nodes.csv")).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| head.iter().position(|h| *h == n).unwrap();
    let (kind, id, from, to) = (col("kind"), col("sumo_id"), col("present_from_s"), col("present_to_s"));
    lines
        .map(|l| l.split(',').map(str::to_string).collect::<Vec<_>>())
        .filter(|v| v[kind] == "vehicle")
        .map(|v| (v[id].clone(), v[from].clone(), v[to].clone()))
        .collect()
}

#[test]
fn a_live_run_gives_the_same_trace_and_results_on_either_transport_and_replays_exactly_without_sumo() {
    if !common::inside_lo_netns(
        "a_live_run_gives_the_same_trace_and_results_on_either_transport_and_replays_exactly_without_sumo",
    ) {
        return;
    }
    require_sumo();
    let d = tempfile::tempdir().unwrap();
    let a = d.path().join("direct");
    let o = Command::new(bin())
        .args(["run", "--transport", "direct", "--duration", "20", "--sumo", &spider(), "--out"])
        .arg(&a)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("SUMO in lock step") && e.contains("steps in lock step"), "{e}");
    // Vehicles come and go; the node ids beyond those SUMO's vehicles took stay unused.
    let p = presence(&a);
    let taken: Vec<_> = p.iter().filter(|v| !v.0.is_empty()).collect();
    assert!(taken.len() >= 20 && taken.len() < p.len(), "{} of {} node ids taken", taken.len(), p.len());
    assert!(taken.iter().any(|v| v.1 != "0"), "a vehicle enters during the run");
    assert!(taken.iter().any(|v| v.2.parse::<f64>().unwrap() < 19.0), "a vehicle leaves during the run");
    assert!(p.iter().filter(|v| v.0.is_empty()).all(|v| v.1.is_empty()), "an unused id is never present");
    let s = summary(&a);
    assert_eq!(s["trace"]["vehicles"].as_u64(), Some(taken.len() as u64));
    assert!(s["trace"]["sha256"].as_str().unwrap().len() == 64, "{}", s["trace"]);
    // ros2, in one process: the same trace from SUMO and the same results.
    let r = d.path().join("ros2");
    let o = v2x_on(215, &["run", "--transport", "ros2", "--quiet", "--duration", "20", "--sumo", &spider(), "--out"])
        .arg(&r)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    for f in ["sumo.fcd.xml", "nodes.csv", "timeseries.csv", "delay_cdf.csv", "prr_distance.csv"] {
        assert_eq!(std::fs::read(a.join(f)).unwrap(), std::fs::read(r.join(f)).unwrap(), "{f}: ros2 = direct");
    }
    let strip = |mut v: serde_json::Value| {
        v["trace"]["file"] = serde_json::Value::Null;
        science(v)
    };
    assert_eq!(strip(summary(&r)), strip(summary(&a)), "summary.json: ros2 = direct");
    // The replay needs no SUMO, and is exact.
    let o = common::replay_without_sumo(&a, &d.path().join("replay"));
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("is exact"), "{}", String::from_utf8_lossy(&o.stdout));
}

#[test]
fn sumo_is_stepped_with_a_paced_run_not_ahead_of_it() {
    if !common::inside_lo_netns("sumo_is_stepped_with_a_paced_run_not_ahead_of_it") {
        return;
    }
    require_sumo();
    let d = tempfile::tempdir().unwrap();
    let mut c = v2x_on(
        217,
        &["run", "--transport", "ros2", "--pace", "realtime", "--quiet", "--duration", "60", "--sumo", &spider()],
    );
    c.arg("--sumo-slots").arg("200").arg("--out").arg(d.path());
    let child = spawn(c);
    std::thread::sleep(Duration::from_secs(6));
    assert!(Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap().success());
    let o = finish(child, Duration::from_secs(60));
    assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
    let s = summary(d.path());
    let reached = s["simulated_s"].as_f64().unwrap();
    assert!(s["partial"] == true && reached > 0.5 && reached < 10.0, "paced, stopped early: {reached} s");
    // SUMO simulated what the run needed: who is an intended receiver of a beacon is
    // decided over its deadline (metrics.deadline_s, 1 s), so SUMO is at most that and
    // two steps ahead, never the 60 s of the run.
    let last = last_step_s(&d.path().join("sumo.fcd.xml"));
    assert!(last >= reached - 0.1 && last <= reached + 1.0 + 0.25, "SUMO at {last} s, the run at {reached} s");
}

#[test]
fn too_few_node_ids_for_sumos_vehicles_is_named_and_the_outputs_so_far_are_kept() {
    require_sumo();
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("out");
    let o = Command::new(bin())
        .args(["run", "--transport", "direct", "--quiet", "--duration", "20", "--sumo", &spider()])
        .args(["--sumo-slots", "5", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let e = stderr(&o);
    assert!(!o.status.success(), "{e}");
    assert!(
        e.contains("all 5 node ids") && e.contains("--sumo-slots") && e.contains("entered at simulated time"),
        "{e}"
    );
    assert_eq!(summary(&out)["partial"], true, "the outputs so far, marked partial");
    let text = std::fs::read_to_string(out.join("sumo.fcd.xml")).unwrap();
    assert!(text.trim_end().ends_with("</fcd-export>"), "what SUMO gave is a complete file");
}
