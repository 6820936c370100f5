//! The TraCI client (crates/v2x-sumo/src/traci.rs) against the real `sumo` of the pinned
//! wheel (`.ci/run` installs it): the trace it records equals SUMO's own FCD output, a
//! vehicle moved with `moveToXY` stays where it is put and SUMO's traffic reacts to it,
//! SUMO killed mid-run is named with a valid partial trace, and a server that speaks
//! another TraCI version is refused.

mod common;

use common::{bin, require_sumo, root, stderr};
use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;
use v2x_sumo::traci::{Traci, TraciError, VehicleState};

/// An FCD trace: time [ms] → SUMO id → (x, y, angle, speed).
type Fcd = BTreeMap<i64, BTreeMap<String, [f64; 4]>>;

/// An FCD file read with a parser of its own.
fn fcd(path: &Path) -> Fcd {
    let text = std::fs::read_to_string(path).unwrap();
    let attr = |l: &str, k: &str| -> Option<String> {
        let i = l.find(&format!(" {k}=\""))? + k.len() + 3;
        Some(l[i..i + l[i..].find('"')?].to_string())
    };
    let mut out: Fcd = BTreeMap::new();
    let mut t = 0;
    for l in text.lines() {
        if l.contains("<timestep ") {
            t = (attr(l, "time").unwrap().parse::<f64>().unwrap() * 1000.0).round() as i64;
            out.entry(t).or_default();
        } else if l.trim_start().starts_with("<vehicle ") {
            let f = |k| attr(l, k).unwrap().parse::<f64>().unwrap();
            out.entry(t).or_default().insert(attr(l, "id").unwrap(), [f("x"), f("y"), f("angle"), f("speed")]);
        }
    }
    out
}

/// Every step of `ours` holds the vehicles of the same step of `theirs`, each within
/// SUMO's two decimals (ours has the values exactly); the samples compared.
fn same_fcd(ours: &Fcd, theirs: &Fcd) -> usize {
    let mut samples = 0;
    for (t, vs) in ours {
        let them = theirs.get(t).unwrap_or_else(|| panic!("no step at {t} ms in the reference"));
        assert_eq!(vs.keys().collect::<Vec<_>>(), them.keys().collect::<Vec<_>>(), "the vehicles at {t} ms");
        for (id, a) in vs {
            let b = them[id];
            for k in 0..4 {
                assert!((a[k] - b[k]).abs() <= 0.005 + 1e-9, "{id} at {t} ms: {a:?} against {b:?}");
            }
            samples += 1;
        }
    }
    samples
}

#[test]
fn the_trace_recorded_over_traci_equals_sumos_own_fcd_output() {
    require_sumo();
    let d = tempfile::tempdir().unwrap();
    let cfg = root().join("config/sumo/spider-250/spider.sumocfg");
    let out = d.path().join("run");
    let o = Command::new(bin())
        .args(["run", "--transport", "direct", "--duration", "20", "--out"])
        .arg(&out)
        .arg("--sumo")
        .arg(&cfg)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("SUMO: 201 steps in lock step"), "{}", stderr(&o));
    // SUMO on the same configuration, alone, writing its own FCD.
    let own = d.path().join("own.fcd.xml");
    let s = Command::new("sumo")
        .arg("-c")
        .arg(&cfg)
        .args(["--end", "20.2", "--fcd-output"])
        .arg(&own)
        .args(["--fcd-output.attributes", "x,y,angle,speed", "--no-step-log", "true"])
        .output()
        .unwrap();
    assert!(s.status.success(), "{}", String::from_utf8_lossy(&s.stderr));
    let (ours, theirs) = (fcd(&out.join("sumo.fcd.xml")), fcd(&own));
    assert_eq!(ours.len(), 201, "0.0 s to 20.0 s: the steps the run needed");
    let samples = same_fcd(&ours, &theirs);
    assert!(samples > 3000, "{samples} samples compared");
}

#[test]
fn a_warm_up_before_sumo_begin_reproduces_the_shipped_highway_trace() {
    require_sumo();
    let d = tempfile::tempdir().unwrap();
    let cfg = root().join("config/sumo/highway/highway-20.6.sumocfg");
    let out = d.path().join("run");
    let o = Command::new(bin())
        .args(["run", "--transport", "direct", "--quiet", "--duration", "2", "--sumo-begin", "150", "--out"])
        .arg(&out)
        .arg("--sumo")
        .arg(&cfg)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    // The shipped trace: make.sh ran SUMO alone from 0 with --device.fcd.begin 150.
    let z = Command::new("gzip")
        .arg("-dc")
        .arg(root().join("config/sumo/highway/highway-20.6.fcd.xml.gz"))
        .output()
        .unwrap();
    let shipped = d.path().join("shipped.fcd.xml");
    std::fs::write(&shipped, z.stdout).unwrap();
    let (ours, theirs) = (fcd(&out.join("sumo.fcd.xml")), fcd(&shipped));
    assert_eq!(ours.keys().next(), Some(&150_000), "the recording starts at 150 s");
    assert_eq!(ours.len(), 21, "150.0 s to 152.0 s: the steps the run needed");
    let samples = same_fcd(&ours, &theirs);
    assert!(samples > 21 * 200, "{samples} samples compared");
    // A start before the configuration's begin is refused, naming both.
    let o = Command::new(bin())
        .args(["run", "--transport", "direct", "--quiet", "--duration", "2", "--sumo-begin=-5", "--out"])
        .arg(d.path().join("early"))
        .arg("--sumo")
        .arg(&cfg)
        .output()
        .unwrap();
    let e = stderr(&o);
    assert!(!o.status.success() && e.contains("-5 s is before the configuration's <begin> 0 s"), "{e}");
}

fn ego_run(pin: bool) -> (Vec<VehicleState>, f64, f64, usize) {
    let d = tempfile::tempdir().unwrap();
    let cfg = root().join("config/sumo/highway/highway-20.6.sumocfg");
    let mut t = Traci::start("sumo", &cfg, (0.0, 250.0), 0.1, &d.path().join("sumo.log")).unwrap();
    let mut ego = None;
    let mut pinned: Option<(f64, f64, f64)> = None;
    let mut slow = 0;
    let mut last = Vec::new();
    for k in 0..400 {
        let vs = t.step().unwrap();
        if ego.is_none() {
            ego = vs.iter().find(|v| v.id.starts_with("we1")).map(|v| v.id.clone());
        }
        let e = ego.as_deref().and_then(|id| vs.iter().find(|v| v.id == id));
        if let (Some(e), true) = (e, k >= 100) {
            let (x, y, a) = *pinned.get_or_insert((e.x_m, e.y_m, e.angle_deg));
            if pin {
                assert!((e.x_m - x).hypot(e.y_m - y) < 0.5 || k == 100, "the ego stays where it is put: {e:?}");
                t.move_to_xy(&e.id, x, y, a).unwrap();
            }
            // Traffic within 150 m behind the ego, in its lane, crawling.
            if k >= 300 {
                slow += vs
                    .iter()
                    .filter(|v| v.id != e.id && v.id.starts_with("we"))
                    .filter(|v| (v.y_m - y).abs() < 1.0 && v.x_m < x && x - v.x_m < 150.0 && v.speed_mps < 2.0)
                    .count();
            }
        }
        last = vs;
    }
    let (x, y, _) = pinned.expect("the ego drove 10 s in");
    t.close().unwrap();
    (last, x, y, slow)
}

#[test]
fn a_vehicle_moved_with_move_to_xy_stays_where_it_is_put_and_sumos_traffic_reacts() {
    require_sumo();
    // The ego (the first vehicle of the middle lane's flow) is held at its position of
    // 10 s for the next 30 s: the traffic behind it in its lane queues.
    let (_, _, _, slow_free) = ego_run(false);
    let (_, _, _, slow_pinned) = ego_run(true);
    assert_eq!(slow_free, 0, "on a free highway nobody crawls");
    assert!(slow_pinned > 50, "behind a stopped ego traffic queues: {slow_pinned} crawling samples");
}

#[test]
fn sumo_killed_mid_run_is_named_and_the_trace_so_far_stays_valid() {
    require_sumo();
    let d = tempfile::tempdir().unwrap();
    // A `sumo` that says where it is, killed (signal 9) once it has given 200 kB of
    // trace: an hour of highway takes SUMO far longer than that.
    let pid = d.path().join("sumo.pid");
    let wrapper = d.path().join("sumo-wrapper");
    std::fs::write(
        &wrapper,
        format!(
            "#!/bin/sh\nif [ \"$1\" = --version ]; then exec sumo --version; fi\necho $$ > {}\nexec sumo \"$@\"\n",
            pid.display()
        ),
    )
    .unwrap();
    std::fs::set_permissions(&wrapper, std::os::unix::fs::PermissionsExt::from_mode(0o755)).unwrap();
    let cfg = root().join("config/sumo/highway/highway-20.6.sumocfg");
    let out = d.path().join("out");
    let run = Command::new(bin())
        .args(["run", "--transport", "direct", "--quiet", "--duration", "3600", "--sumo-slots", "2000", "--out"])
        .arg(&out)
        .arg("--sumo")
        .arg(&cfg)
        .env("SUMO_BINARY", &wrapper)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let trace = out.join("sumo.fcd.xml");
    let t0 = std::time::Instant::now();
    while std::fs::metadata(&trace).map_or(0, |m| m.len()) < 200_000 {
        assert!(t0.elapsed().as_secs() < 60, "no trace from SUMO");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    let sumo_pid = std::fs::read_to_string(&pid).unwrap();
    assert!(Command::new("kill").args(["-9", sumo_pid.trim()]).status().unwrap().success());
    let o = common::finish(run, std::time::Duration::from_secs(60));
    let e = stderr(&o);
    assert!(!o.status.success(), "{e}");
    assert!(e.contains("SUMO ended during the run, at trace time") && e.contains("killed by signal 9"), "{e}");
    // What SUMO gave is a valid trace: the run's reader indexes it.
    let text = std::fs::read_to_string(&trace).unwrap();
    assert!(text.trim_end().ends_with("</fcd-export>"), "closed");
    let steps = fcd(&trace).len();
    assert!(steps > 10, "{steps} steps before SUMO died");
    let cfg = common::write(
        d.path(),
        "partial.toml",
        &format!(
            "duration_s = 1.0\n[vehicles]\ncount = 0\nmobility = \"sumo-trace\"\n[vehicles.trace]\nfile = {:?}\n",
            trace.display().to_string()
        ),
    );
    let o = Command::new(bin()).args(["config", "--check", &cfg]).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn a_server_speaking_another_traci_version_is_refused_naming_both() {
    let d = tempfile::tempdir().unwrap();
    // A TraCI server that answers getVersion with API 99.
    let fake = d.path().join("fake-sumo");
    std::fs::write(
        &fake,
        r#"#!/usr/bin/env python3
import socket, struct, sys
if sys.argv[1:2] == ["--version"]:
    print("Eclipse SUMO sumo 1.28.0"); sys.exit(0)
port = int(sys.argv[sys.argv.index("--remote-port") + 1])
s = socket.socket(); s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
s.bind(("127.0.0.1", port)); s.listen(1)
c, _ = s.accept()
n = struct.unpack("!i", c.recv(4))[0]; c.recv(n - 4)
ident = b"SUMO 9.99"
status = struct.pack("!BBBi", 7, 0, 0, 0)
ver = struct.pack("!BBi", 2 + 4 + 4 + len(ident), 0, 99) + struct.pack("!i", len(ident)) + ident
c.sendall(struct.pack("!i", 4 + len(status) + len(ver)) + status + ver)
c.recv(1)
"#,
    )
    .unwrap();
    std::fs::set_permissions(&fake, std::os::unix::fs::PermissionsExt::from_mode(0o755)).unwrap();
    let cfg = root().join("config/sumo/spider-250/spider.sumocfg");
    let e = Traci::start(fake.to_str().unwrap(), &cfg, (0.0, 10.0), 0.1, &d.path().join("log")).unwrap_err();
    assert!(matches!(e, TraciError::Version { got: 99, .. }), "{e}");
    let m = e.to_string();
    assert!(m.contains("API version 99 (SUMO 9.99)") && m.contains("this client speaks 22"), "{m}");
}
