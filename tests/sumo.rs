//! SUMO traces as mobility, black box: the shipped spider network's trace (vehicles
//! depart and arrive during the run), read back against the trace itself with a parser
//! of its own (SUMO writes one element per line), the capture of the air, the ros2
//! transport in one process and split, replays, and the errors of bad traces.

mod common;

use common::{bin, finish, require_sumo, science, spawn, stderr, summary, v2x_on};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

fn spider_trace() -> PathBuf {
    root().join("config/sumo/spider-250/spider.fcd.xml")
}

/// The trace, read independently: sim time [ms] (trace time − the first step's) →
/// SUMO id → (x, y).
fn read_trace(path: &Path) -> BTreeMap<u64, BTreeMap<String, (f64, f64)>> {
    let text = std::fs::read_to_string(path).unwrap();
    let attr = |l: &str, k: &str| -> Option<String> {
        let i = l.find(&format!(" {k}=\""))? + k.len() + 3;
        Some(l[i..i + l[i..].find('"')?].to_string())
    };
    let mut out: BTreeMap<u64, BTreeMap<String, (f64, f64)>> = BTreeMap::new();
    let (mut t0, mut t) = (None, 0u64);
    for l in text.lines() {
        if l.contains("<timestep ") {
            let ms = (attr(l, "time").unwrap().parse::<f64>().unwrap() * 1000.0).round() as u64;
            let first = *t0.get_or_insert(ms);
            t = ms - first;
            out.entry(t).or_default();
        } else if l.trim_start().starts_with("<vehicle ") {
            let (x, y) = (attr(l, "x").unwrap().parse().unwrap(), attr(l, "y").unwrap().parse().unwrap());
            out.entry(t).or_default().insert(attr(l, "id").unwrap(), (x, y));
        }
    }
    out
}

/// `nodes.csv`: node name → (SUMO id, present from [ms], present to [ms]).
fn trace_nodes(dir: &Path) -> BTreeMap<String, (String, u64, u64)> {
    let text = std::fs::read_to_string(dir.join("nodes.csv")).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| head.iter().position(|h| *h == n).unwrap_or_else(|| panic!("nodes.csv has no {n}"));
    let (node, id, from, to) = (col("node"), col("sumo_id"), col("present_from_s"), col("present_to_s"));
    let ms = |s: &str| (s.parse::<f64>().unwrap() * 1000.0).round() as u64;
    lines
        .map(|l| l.split(',').collect::<Vec<_>>())
        .filter(|v| !v[id].is_empty())
        .map(|v| (v[node].to_string(), (v[id].to_string(), ms(v[from]), ms(v[to]))))
        .collect()
}

fn run_direct(dir: &Path, args: &[&str]) -> std::process::Output {
    Command::new(bin()).args(["run", "--transport", "direct", "--quiet", "--out"]).arg(dir).args(args).output().unwrap()
}

/// The frames put on air in a capture: (start [ns], transmitter node id).
fn air_frames(pcap: &Path) -> Vec<(u64, u32)> {
    let b = std::fs::read(pcap).unwrap();
    let u32le = |i: usize| u32::from_le_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]]);
    assert_eq!(u32le(0), 0xa1b2_3c4d, "a nanosecond pcap");
    let mut out = Vec::new();
    let mut i = 24;
    while i + 16 <= b.len() {
        let t = u64::from(u32le(i)) * 1_000_000_000 + u64::from(u32le(i + 4));
        let len = u32le(i + 8) as usize;
        let p = &b[i + 16..i + 16 + len];
        let rt = u16::from_le_bytes([p[2], p[3]]) as usize;
        let a2 = &p[rt + 10..rt + 16];
        out.push((t, u32::from_be_bytes([a2[2], a2[3], a2[4], a2[5]])));
        i += 16 + len;
    }
    out
}

#[test]
fn a_spider_run_holds_exactly_the_vehicles_present_at_their_trace_positions_and_each_sends_only_while_present() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("out");
    let pcap = d.path().join("air.pcap");
    let o = run_direct(&out, &["--preset", "sumo-spider-250", "--pcap", pcap.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let trace = read_trace(&spider_trace());
    let nodes = trace_nodes(&out);
    // Every trace vehicle with a step in [0, 20] s is a node, with its own interval.
    let in_run: BTreeSet<&String> = trace.iter().filter(|(t, _)| **t <= 20_000).flat_map(|(_, vs)| vs.keys()).collect();
    let ids: BTreeSet<&String> = nodes.values().map(|n| &n.0).collect();
    assert_eq!(ids, in_run, "nodes.csv maps a node to each trace vehicle of the run");
    let entering = nodes.values().filter(|n| n.1 > 0).count();
    let leaving = nodes.values().filter(|n| n.2 < 19_900).count();
    assert!(entering >= 30 && leaving >= 8, "churn: {entering} enter, {leaving} leave");
    let sumo_of: BTreeMap<&String, &String> = nodes.iter().map(|(k, v)| (k, &v.0)).collect();
    // The time series: at every 100 ms sample, exactly the trace's vehicles of that
    // instant, each within 0.5 m of its trace position.
    let text = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| head.iter().position(|h| *h == n).unwrap();
    let (tc, node, kind, x, y) = (col("t_s"), col("node"), col("kind"), col("x_m"), col("y_m"));
    let mut rows: BTreeMap<u64, BTreeMap<String, (f64, f64)>> = BTreeMap::new();
    for l in lines {
        let v: Vec<&str> = l.split(',').collect();
        if v[kind] == "vehicle" {
            let t = (v[tc].parse::<f64>().unwrap() * 1000.0).round() as u64;
            let id = sumo_of[&v[node].to_string()].clone();
            rows.entry(t).or_default().insert(id, (v[x].parse().unwrap(), v[y].parse().unwrap()));
        }
    }
    assert_eq!(rows.len(), 200, "a sample every 100 ms over 20 s");
    let mut worst: f64 = 0.0;
    for (t, got) in &rows {
        let want = &trace[t];
        let (a, b): (BTreeSet<&String>, BTreeSet<&String>) = (got.keys().collect(), want.keys().collect());
        assert_eq!(a, b, "at {t} ms: the time series' vehicles are the trace's");
        for (id, p) in got {
            worst = worst.max((p.0 - want[id].0).hypot(p.1 - want[id].1));
        }
    }
    assert!(worst <= 0.5, "a sample {worst} m from its trace position");
    // The air: each vehicle transmits only after it entered and before it left.
    let by_name: BTreeMap<u32, &(String, u64, u64)> =
        nodes.iter().map(|(k, v)| (k.trim_start_matches("veh_").parse().unwrap(), v)).collect();
    let mut sent = BTreeSet::new();
    for (t, tx) in air_frames(&pcap) {
        if let Some((id, first, last)) = by_name.get(&tx) {
            assert!(
                t > first * 1_000_000 && t <= last * 1_000_000,
                "{id} on air at {t} ns, present [{first}, {last}] ms"
            );
            sent.insert(tx);
        }
    }
    assert!(sent.len() >= nodes.len() - 2, "almost every vehicle sent: {} of {}", sent.len(), nodes.len());
    let s = summary(&out);
    assert_eq!(s["trace"]["vehicles"].as_u64(), Some(nodes.len() as u64), "{}", s["trace"]);
    assert!(s["blr"].as_f64().is_some());
}

#[test]
fn ros2_equals_direct_on_a_trace_with_churn_in_one_process_and_split() {
    if !common::inside_lo_netns("ros2_equals_direct_on_a_trace_with_churn_in_one_process_and_split") {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    // 8 s from trace time 26 s: vehicles enter and leave inside it.
    let cfg = common::write(
        d.path(),
        "spider.toml",
        &format!(
            "seed = 3\nduration_s = 8.0\n[vehicles]\ncount = 0\nmobility = \"sumo-trace\"\n[vehicles.trace]\nfile = {:?}\nbegin_s = 26.0\n[rsus]\ncount = 4\n",
            spider_trace().display().to_string()
        ),
    );
    let reference = d.path().join("direct");
    let o = run_direct(&reference, &["--config", &cfg]);
    assert!(o.status.success(), "{}", stderr(&o));
    let nodes = trace_nodes(&reference);
    assert!(nodes.values().any(|n| n.1 > 0) && nodes.values().any(|n| n.2 < 8000), "vehicles come and go");
    let same = |dir: &Path, layout: &str| {
        assert_eq!(science(summary(dir)), science(summary(&reference)), "summary.json differs: {layout}");
        for f in ["delay_cdf.csv", "prr_distance.csv", "nodes.csv", "timeseries.csv"] {
            assert_eq!(std::fs::read(dir.join(f)).unwrap(), std::fs::read(reference.join(f)).unwrap(), "{f}: {layout}");
        }
    };
    let r = d.path().join("ros2");
    let o = v2x_on(213, &["run", "--transport", "ros2", "--quiet", "--config", &cfg])
        .arg("--out")
        .arg(&r)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    same(&r, "ros2, one process");
    let s = d.path().join("split");
    let n = nodes.len();
    let mut ch = v2x_on(214, &["channel", "--quiet", "--start-timeout", "30", "--config", &cfg]);
    ch.arg("--out").arg(&s);
    let ch = spawn(ch);
    let groups = [format!("veh_0-{}", n / 2), format!("veh_{}-{},rsu_0-3", n / 2 + 1, n - 1)];
    let procs: Vec<_> = groups.iter().map(|g| spawn(v2x_on(214, &["nodes", "--ids", g]))).collect();
    let o = finish(ch, Duration::from_secs(120));
    assert!(o.status.success(), "channel failed: {}", stderr(&o));
    for p in procs {
        let o = finish(p, Duration::from_secs(30));
        assert!(o.status.success(), "node process failed: {}", stderr(&o));
    }
    same(&s, "a channel and two node processes");
}

#[test]
fn a_trace_run_replays_exactly_and_a_changed_trace_is_refused() {
    let d = tempfile::tempdir().unwrap();
    let fcd = d.path().join("t.fcd.xml");
    std::fs::copy(spider_trace(), &fcd).unwrap();
    let cfg = common::write(
        d.path(),
        "t.toml",
        "seed = 2\nduration_s = 5.0\n[vehicles]\ncount = 0\nmobility = \"sumo-trace\"\n[vehicles.trace]\nfile = \"t.fcd.xml\"\n",
    );
    let a = d.path().join("a");
    let o = run_direct(&a, &["--config", &cfg]);
    assert!(o.status.success(), "{}", stderr(&o));
    let written = std::fs::read_to_string(a.join("scenario.toml")).unwrap();
    assert!(written.contains("sha256 = \"") && written.contains("mobility = \"sumo-trace\""), "{written}");
    let b = d.path().join("b");
    let o = Command::new(bin())
        .args(["run", "--transport", "direct", "--quiet", "--replay"])
        .arg(&a)
        .arg("--out")
        .arg(&b)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    for f in ["timeseries.csv", "nodes.csv", "delay_cdf.csv"] {
        assert_eq!(std::fs::read(a.join(f)).unwrap(), std::fs::read(b.join(f)).unwrap(), "{f} replays");
    }
    // The trace changes: the replay names the file and the digest.
    let text = std::fs::read_to_string(&fcd).unwrap().replacen("x=\"", "x=\"1", 1);
    std::fs::write(&fcd, text).unwrap();
    let o = Command::new(bin())
        .args(["run", "--transport", "direct", "--quiet", "--replay"])
        .arg(&a)
        .arg("--out")
        .arg(d.path().join("c"))
        .output()
        .unwrap();
    let e = stderr(&o);
    assert!(!o.status.success() && e.contains("t.fcd.xml") && e.contains("the trace changed"), "{e}");
}

#[test]
fn bad_traces_are_refused_with_what_is_wrong() {
    let d = tempfile::tempdir().unwrap();
    let run = |name: &str, fcd: Option<&str>, extra: &str| {
        if let Some(text) = fcd {
            std::fs::write(d.path().join(format!("{name}.xml")), text).unwrap();
        }
        let cfg = common::write(
            d.path(),
            &format!("{name}.toml"),
            &format!(
                "duration_s = 5.0\n{extra}[vehicles]\ncount = 0\nmobility = \"sumo-trace\"\n[vehicles.trace]\nfile = \"{name}.xml\"\n"
            ),
        );
        let o = run_direct(&d.path().join(format!("{name}-out")), &["--config", &cfg]);
        assert!(!o.status.success(), "{name} should fail");
        assert!(!stderr(&o).contains("panicked"), "{}", stderr(&o));
        stderr(&o)
    };
    let step = |t: f64, vs: &[(&str, f64)]| {
        let mut s = format!("<timestep time=\"{t:.2}\">\n");
        for (id, x) in vs {
            s += &format!("<vehicle id=\"{id}\" x=\"{x}\" y=\"5\" angle=\"90\" speed=\"10\"/>\n");
        }
        s + "</timestep>\n"
    };
    let fcd = |steps: &[String]| format!("<fcd-export>\n{}</fcd-export>\n", steps.concat());
    let e = run("missing", None, "");
    assert!(e.contains("missing.xml") && e.contains("vehicles.trace.file"), "{e}");
    let e = run("truncated", Some(&fcd(&[step(0.0, &[("a", 1.0)])])[..60]), "");
    assert!(e.contains("truncated.xml") && (e.contains("ends early") || e.contains("malformed")), "{e}");
    let e =
        run("noxy", Some("<fcd-export><timestep time=\"0\"><vehicle id=\"a\" y=\"1\"/></timestep></fcd-export>"), "");
    assert!(e.contains("vehicle \"a\" has no x"), "{e}");
    let e = run("notfcd", Some("<routes><vehicle id=\"a\"/></routes>"), "");
    assert!(e.contains("<routes>") && e.contains("fcd-export"), "{e}");
    let reused =
        fcd(&[step(0.0, &[("a", 1.0), ("b", 2.0)]), step(0.1, &[("b", 3.0)]), step(0.2, &[("a", 4.0), ("b", 4.0)])]);
    let e = run("reused", Some(&reused), "");
    assert!(e.contains("vehicle id \"a\" is reused") && e.contains("0.2"), "{e}");
    let back = fcd(&[step(1.0, &[("a", 1.0)]), step(0.5, &[("a", 2.0)])]);
    let e = run("backwards", Some(&back), "");
    assert!(e.contains("does not come after"), "{e}");
    let ok = fcd(&[step(0.0, &[("a", 1.0), ("b", 2.0)]), step(0.1, &[("a", 2.0), ("b", 3.0)])]);
    let e = run("los", Some(&ok), "[propagation]\nlos_model = \"same-street\"\n");
    assert!(e.contains("propagation.los_model") && e.contains("Manhattan grid"), "{e}");
    std::fs::write(d.path().join("count.xml"), &ok).unwrap();
    let cfg = common::write(
        d.path(),
        "count.toml",
        "[vehicles]\ncount = 1\nmobility = \"sumo-trace\"\n[vehicles.trace]\nfile = \"count.xml\"\n",
    );
    let o = run_direct(&d.path().join("count-out"), &["--config", &cfg]);
    let e = stderr(&o);
    assert!(!o.status.success() && e.contains("vehicles.count") && e.contains("at least the trace's 2"), "{e}");
}

#[test]
fn run_sumo_records_the_trace_so_the_replay_needs_no_sumo_and_sumo_failures_are_named() {
    require_sumo();
    let d = tempfile::tempdir().unwrap();
    let cfg = root().join("config/sumo/spider-250/spider.sumocfg");
    let a = d.path().join("a");
    let o = run_direct(&a, &["--duration", "4", "--sumo", cfg.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let fcd = a.join("sumo.fcd.xml");
    assert!(std::fs::metadata(&fcd).unwrap().len() > 10_000, "the trace is in the outputs");
    let trace = read_trace(&fcd);
    let nodes = trace_nodes(&a);
    assert!(nodes.len() >= 5, "{} vehicles", nodes.len());
    assert!(trace.keys().any(|&t| t == 4000), "the trace covers the run");
    // The replay runs without SUMO: a `sumo` that does not exist.
    let b = d.path().join("b");
    let o = common::replay_without_sumo(&a, &b);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in ["timeseries.csv", "nodes.csv", "delay_cdf.csv"] {
        assert_eq!(std::fs::read(a.join(f)).unwrap(), std::fs::read(b.join(f)).unwrap(), "{f} replays");
    }
    // SUMO missing, a configuration SUMO refuses, SUMO killed.
    let fail = |env: (&str, &str), cfg: &Path, out: &str| {
        let o = Command::new(bin())
            .args(["run", "--transport", "direct", "--quiet", "--duration", "2", "--sumo"])
            .arg(cfg)
            .arg("--out")
            .arg(d.path().join(out))
            .env(env.0, env.1)
            .output()
            .unwrap();
        assert!(!o.status.success(), "{out} should fail");
        stderr(&o)
    };
    let e = fail(("SUMO_BINARY", "/nonexistent/sumo"), &cfg, "missing");
    assert!(e.contains("SUMO is not installed") && e.contains("eclipse-sumo==1.28.0"), "{e}");
    let bad = d.path().join("bad.sumocfg");
    std::fs::write(&bad, "<configuration><input><net-file value=\"nowhere.net.xml\"/></input></configuration>\n")
        .unwrap();
    let e = fail(("V2X_UNUSED", ""), &bad, "bad");
    assert!(e.contains("SUMO failed on") && e.contains("bad.sumocfg") && e.contains("exit status"), "{e}");
    let killer = d.path().join("killed-sumo");
    std::fs::write(&killer, "#!/bin/sh\nif [ \"$1\" = --version ]; then exec sumo --version; fi\nkill -9 $$\n")
        .unwrap();
    std::fs::set_permissions(&killer, std::os::unix::fs::PermissionsExt::from_mode(0o755)).unwrap();
    let e = fail(("SUMO_BINARY", killer.to_str().unwrap()), &cfg, "killed");
    assert!(e.contains("killed by signal 9"), "{e}");
}
