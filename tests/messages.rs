//! ETSI messages on the air, black box: CAM beacons, the capture of the air and of the
//! receivers (`--pcap`, `--pcap-rx`) read by an independent decoder (tshark, whose ITS
//! dissectors decode GeoNetworking, BTP and the CAM), and the same captures and results
//! on the ros2 transport, in one process and split.
//!
//! tshark comes from Debian (`.ci/run` installs it); without it these tests fail, naming it.

mod common;

use common::{bin, finish, science, spawn, stderr, summary, v2x_on};
use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;
use std::time::Duration;

const CAM_12: &str = "duration_s = 10.0\nseed = 4\n[vehicles]\ncount = 12\n[beacons]\nformat = \"cam\"\n";

/// A DENM flooded from a vehicle and one from an RSU, on top of `CAM_12`.
const EVENTS: &str =
    "[[events]]\nt_s = 2.0\norigin = \"veh_3\"\nx_m = 30.0\nradius_m = 200.0\nvalidity_s = 3.0\nrepetition_ms = 500\n\
                      [[events]]\nt_s = 4.5\norigin = \"rsu_1\"\nradius_m = 400.0\nrepetition_ms = 0\n";

fn tshark(pcap: &Path, fields: &[&str]) -> Vec<Vec<String>> {
    let mut c = Command::new("tshark");
    c.arg("-r").arg(pcap).args(["-T", "fields", "-E", "separator=,", "-E", "occurrence=f"]);
    for f in fields {
        c.args(["-e", f]);
    }
    let o = c.output().unwrap_or_else(|e| {
        panic!("tshark is needed to read the captures (Debian: apt-get install tshark; .ci/run installs it): {e}")
    });
    assert!(o.status.success(), "tshark failed on {}: {}", pcap.display(), String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).unwrap().lines().map(|l| l.split(',').map(str::to_string).collect()).collect()
}

fn cam_run(dir: &Path, text: &str, extra: &[&str]) {
    let cfg = common::write(dir, "cam12.toml", text);
    let out = Command::new(bin())
        .args(["run", "--transport", "direct", "--quiet", "--config", &cfg, "--out"])
        .arg(dir.join("out"))
        .arg("--pcap")
        .arg(dir.join("air.pcap"))
        .args(extra)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", stderr(&out));
}

/// Positions of each vehicle at the 100 ms samples of `timeseries.csv`: node → [(t, x, y)].
fn trajectories(dir: &Path) -> BTreeMap<String, Vec<(f64, f64, f64)>> {
    let mut out: BTreeMap<String, Vec<(f64, f64, f64)>> = BTreeMap::new();
    let text = std::fs::read_to_string(dir.join("timeseries.csv")).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| head.iter().position(|h| *h == n).unwrap();
    let (t, node, kind, x, y) = (col("t_s"), col("node"), col("kind"), col("x_m"), col("y_m"));
    for l in lines {
        let v: Vec<&str> = l.split(',').collect();
        if v[kind] == "vehicle" {
            out.entry(v[node].to_string()).or_default().push((
                v[t].parse().unwrap(),
                v[x].parse().unwrap(),
                v[y].parse().unwrap(),
            ));
        }
    }
    out
}

/// The position at `t` [s] interpolated between the samples around it.
fn at(track: &[(f64, f64, f64)], t: f64) -> (f64, f64) {
    let i = track.partition_point(|s| s.0 <= t).clamp(1, track.len() - 1);
    let (a, b) = (track[i - 1], track[i]);
    let u = (t - a.0) / (b.0 - a.0);
    (a.1 + u * (b.1 - a.1), a.2 + u * (b.2 - a.2))
}

#[test]
fn tshark_reads_every_frame_of_a_12_vehicle_cam_run_and_the_cams_say_where_the_vehicles_were() {
    let d = tempfile::tempdir().unwrap();
    cam_run(d.path(), CAM_12, &["--pcap-rx", d.path().join("rx").to_str().unwrap()]);
    let out = d.path().join("out");
    let s = summary(&out);
    let frames = &s["frames"];
    let rows = tshark(
        &d.path().join("air.pcap"),
        &[
            "frame.time_epoch",
            "wlan.ta",
            "llc.type",
            "btpb.dstport",
            "its.messageID",
            "its.stationID",
            "cam.generationDeltaTime",
            "its.latitude",
            "its.longitude",
            "geonw.src_pos.lat",
            "geonw.src_pos.long",
        ],
    );
    // Every frame on air is in the capture, in time order.
    assert_eq!(rows.len() as u64, frames["transmitted"].as_u64().unwrap(), "frames in the capture");
    let times: Vec<f64> = rows.iter().map(|r| r[0].parse().unwrap()).collect();
    assert!(times.windows(2).all(|w| w[0] <= w[1]), "stamped with the simulated start, in order");
    assert!(times[times.len() - 1] < 10.0);
    // The vehicles' own frames (beacons and retransmissions) are CAMs of their station.
    let mac = |id: u64| format!("02:00:00:00:00:{id:02x}");
    let own: Vec<&Vec<String>> = rows.iter().filter(|r| r[5].parse::<u64>().is_ok_and(|id| r[1] == mac(id))).collect();
    let beacons = frames["beacons"].as_u64().unwrap() + frames["retransmissions"].as_u64().unwrap();
    assert!(beacons > 300, "{frames}");
    assert!(own.len() as u64 * 100 >= beacons * 99, "CAMs dissected: {} of {beacons} beacons", own.len());
    assert!(own.iter().all(|r| r[2] == "0x8947" && r[3] == "2001" && r[4] == "2"), "GN, BTP-B 2001, CAM");
    // The GeoNetworking source position is the CAM's reference position.
    assert!(own.iter().all(|r| r[7] == r[9] && r[8] == r[10]), "{:?}", own.iter().find(|r| r[7] != r[9]));
    // Relays carry the same CAM from an RSU's address.
    let relays = rows.iter().filter(|r| r[4] == "2" && r[5].parse::<u64>().is_ok_and(|id| r[1] != mac(id))).count();
    assert_eq!(relays as u64, frames["relays"].as_u64().unwrap());
    // Every station, CAMs 0.1 to 1 s apart, at the positions of the run.
    let geo = common::scenario(CAM_12).geo;
    let tracks = trajectories(&out);
    let mut gens: BTreeMap<u64, Vec<u64>> = BTreeMap::new();
    let (mut close, mut all) = (0, 0);
    for r in &own {
        let id: u64 = r[5].parse().unwrap();
        let g: u64 = r[6].parse().unwrap();
        let v = gens.entry(id).or_default();
        if v.last() == Some(&g) {
            continue; // a retransmission of the same CAM
        }
        v.push(g);
        let (lat, lon) = (r[7].parse::<f64>().unwrap() / 1e7, r[8].parse::<f64>().unwrap() / 1e7);
        let (x, y) = geo.to_area(lat, lon);
        let (tx, ty) = at(&tracks[&format!("veh_{id}")], g as f64 / 1000.0);
        let err = (x - tx).hypot(y - ty);
        assert!(err < 5.0, "station {id} at {g} ms: CAM ({x:.2}, {y:.2}), run ({tx:.2}, {ty:.2})");
        all += 1;
        // Exact but for the millisecond of the generation time, the 1e-7° quantum and a
        // turn between two samples.
        close += usize::from(err < 0.06);
    }
    assert_eq!(gens.keys().copied().collect::<Vec<_>>(), (0..12).collect::<Vec<_>>(), "every station id");
    for (id, g) in &gens {
        for w in g.windows(2) {
            let dt = (w[1] + 65_536 - w[0]) % 65_536;
            assert!((100..=1000).contains(&dt), "station {id}: CAMs {dt} ms apart ({} then {})", w[0], w[1]);
        }
    }
    assert!(close * 10 >= all * 9, "{close} of {all} CAM positions within 6 cm of the run's");
    // Each receiver's capture holds what it decoded.
    let decoded: usize = (0..16)
        .map(|i| {
            let name = if i < 12 { format!("veh_{i}") } else { format!("rsu_{}", i - 12) };
            tshark(&d.path().join("rx").join(format!("{name}.pcap")), &["radiotap.dbm_antsignal"]).len()
        })
        .sum();
    assert_eq!(decoded as u64, frames["decoded"].as_u64().unwrap());
    let rx = tshark(
        &d.path().join("rx/veh_0.pcap"),
        &["radiotap.dbm_antsignal", "radiotap.dbm_antnoise", "radiotap.db_antsignal", "its.stationID"],
    );
    assert!(rx.iter().all(|r| r[0].parse::<i32>().unwrap() > r[1].parse::<i32>().unwrap() && !r[3].is_empty()));
}

#[test]
fn fixed_beacons_are_captured_at_their_size_with_the_local_ethertype() {
    let d = tempfile::tempdir().unwrap();
    let out = Command::new(bin())
        .args(["run", "--transport", "direct", "--quiet", "--vehicles", "6", "--duration", "3", "--out"])
        .arg(d.path().join("out"))
        .arg("--pcap")
        .arg(d.path().join("air.pcap"))
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", stderr(&out));
    let rows = tshark(&d.path().join("air.pcap"), &["frame.len", "llc.type", "radiotap.txpower"]);
    assert_eq!(rows.len() as u64, summary(&d.path().join("out"))["frames"]["transmitted"].as_u64().unwrap());
    // 300 bytes on air less the FCS, plus the 15-byte radiotap header.
    assert!(rows.iter().all(|r| r[0] == "311" && r[1] == "0x88b5"), "{:?}", &rows[..3]);
    assert!(rows.iter().any(|r| r[2] == "20"));
}

#[test]
fn an_unwritable_capture_is_refused_before_the_run() {
    let d = tempfile::tempdir().unwrap();
    let out = Command::new(bin())
        .args(["run", "--transport", "direct", "--quiet", "--duration", "1", "--pcap"])
        .arg(d.path().join("no/such/dir/air.pcap"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(stderr(&out).contains("--pcap") && stderr(&out).contains("air.pcap.part"), "{}", stderr(&out));
}

#[test]
fn ros2_equals_direct_with_cams_and_the_captures_are_identical_in_every_layout() {
    if !common::inside_lo_netns("ros2_equals_direct_with_cams_and_the_captures_are_identical_in_every_layout") {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    cam_run(d.path(), &format!("{CAM_12}{EVENTS}"), &[]);
    assert!(summary(&d.path().join("out"))["frames"]["denms"].as_u64().unwrap() > 20, "the events flooded");
    let cfg = d.path().join("cam12.toml");
    let reference = d.path().join("out");
    let same = |dir: &Path, pcap: &Path, layout: &str| {
        assert_eq!(science(summary(dir)), science(summary(&reference)), "summary.json differs: {layout}");
        for f in ["delay_cdf.csv", "prr_distance.csv", "nodes.csv", "timeseries.csv", "denm_reach.csv"] {
            assert_eq!(std::fs::read(dir.join(f)).unwrap(), std::fs::read(reference.join(f)).unwrap(), "{f}: {layout}");
        }
        let (a, b) = (std::fs::read(pcap).unwrap(), std::fs::read(d.path().join("air.pcap")).unwrap());
        assert!(a.len() > 10_000 && a == b, "the capture differs: {layout}");
    };
    // One process.
    let (r, rp) = (d.path().join("ros2"), d.path().join("ros2.pcap"));
    let mut c = v2x_on(210, &["run", "--transport", "ros2", "--quiet", "--config", cfg.to_str().unwrap()]);
    let o = c.arg("--out").arg(&r).arg("--pcap").arg(&rp).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    same(&r, &rp, "ros2, one process");
    // A channel process and two node processes.
    let (s, sp) = (d.path().join("split"), d.path().join("split.pcap"));
    let args = ["channel", "--quiet", "--start-timeout", "30", "--config", cfg.to_str().unwrap()];
    let mut ch = v2x_on(211, &args);
    ch.arg("--out").arg(&s).arg("--pcap").arg(&sp);
    let ch = spawn(ch);
    let nodes: Vec<_> =
        ["veh_0-7", "veh_8-11,rsu_0-3"].iter().map(|g| spawn(v2x_on(211, &["nodes", "--ids", g]))).collect();
    let o = finish(ch, Duration::from_secs(90));
    assert!(o.status.success(), "channel failed: {}", stderr(&o));
    for n in nodes {
        let o = finish(n, Duration::from_secs(30));
        assert!(o.status.success(), "node process failed: {}", stderr(&o));
    }
    same(&s, &sp, "a channel and two node processes");
}

/// A chain of static vehicles 300 m apart on one street, always in line of sight and
/// without shadowing, at −5 dBm: a frame reaches 300 m and never 600 m, so a DENM
/// goes one hop per vehicle.
const CHAIN: &str = "duration_s = 4.0\nseed = 9\nrate_policy = \"fixed\"\n\
    [area]\nradius_m = 1000.0\n[rsus]\ncount = 0\n\
    [vehicles]\ncount = 6\nmobility = \"static\"\ntx_power_dbm = -5.0\n\
    positions = [[-900.0, 0.0], [-600.0, 0.0], [-300.0, 0.0], [0.0, 0.0], [300.0, 0.0], [600.0, 0.0]]\n\
    [rate_game]\ninitial_rate_hz = 2.0\n\
    [propagation]\nlos_model = \"always-los\"\nlos_sigma_db = 0.0\nnlos_sigma_db = 0.0\n\
    [[events]]\nt_s = 1.0\norigin = \"veh_0\"\nx_m = -900.0\nradius_m = 1000.0\nvalidity_s = 2.0\nrepetition_ms = 500\n\
    [[events]]\nt_s = 3.0\norigin = \"veh_5\"\nx_m = 600.0\nradius_m = 350.0\nrepetition_ms = 0\n";

#[test]
fn a_denm_floods_a_static_chain_hop_by_hop_inside_its_area_and_the_reach_matches_the_captures() {
    let d = tempfile::tempdir().unwrap();
    cam_run(d.path(), CHAIN, &["--pcap-rx", d.path().join("rx").to_str().unwrap()]);
    let out = d.path().join("out");
    let s = summary(&out);
    let ev = s["denm"].as_array().unwrap();
    // Event 0 from veh_0: veh_1..3 (300, 600, 900 m) are inside, veh_4 and veh_5 not.
    // Four copies (1.0, 1.5, 2.0, 2.5 s), each forwarded once by veh_1, veh_2, veh_3:
    // veh_4 hears veh_3 but is outside, so it does not forward and veh_5 hears nothing.
    assert_eq!(ev[0]["vehicles_in_area"], 3, "{}", ev[0]);
    assert_eq!(ev[0]["reached"], 3);
    assert_eq!((ev[0]["frames"].as_u64(), ev[0]["forwarded"].as_u64()), (Some(16), Some(12)), "{}", ev[0]);
    assert_eq!(ev[0]["reached_within_100ms"], 1.0);
    // Event 1 from veh_5: veh_4 (300 m) alone is inside; it forwards once, veh_3 hears it
    // outside the area and stops it.
    assert_eq!((ev[1]["vehicles_in_area"].as_u64(), ev[1]["reached"].as_u64()), (Some(1), Some(1)), "{}", ev[1]);
    assert_eq!((ev[1]["frames"].as_u64(), ev[1]["forwarded"].as_u64()), (Some(2), Some(1)), "{}", ev[1]);
    assert_eq!(s["frames"]["denms"], 18);
    // The hand count, from what each receiver decoded (tshark on its capture): the first
    // DENM of each event at each vehicle.
    let first = |node: &str, station: &str| -> Option<f64> {
        let rows = tshark(
            &d.path().join("rx").join(format!("{node}.pcap")),
            &["frame.time_epoch", "its.messageID", "its.stationID"],
        );
        rows.iter().find(|r| r[1] == "1" && r[2] == station).map(|r| r[0].parse().unwrap())
    };
    let reach = std::fs::read_to_string(out.join("denm_reach.csv")).unwrap();
    let rows: Vec<Vec<&str>> = reach.lines().skip(1).map(|l| l.split(',').collect()).collect();
    let listed: Vec<(&str, &str)> = rows.iter().map(|r| (r[0], r[1])).collect();
    assert_eq!(listed, [("0", "veh_1"), ("0", "veh_2"), ("0", "veh_3"), ("1", "veh_4")]);
    let mut hops = Vec::new();
    for r in &rows {
        let station = if r[0] == "0" { "0" } else { "5" };
        let want = first(r[1], station).unwrap_or_else(|| panic!("{} decoded no DENM of event {}", r[1], r[0]));
        let got: f64 = r[2].parse().unwrap();
        assert!((got - want).abs() < 1e-6, "{}: first DENM at {got} s, its capture says {want} s", r[1]);
        let latency: f64 = r[3].parse().unwrap();
        if r[0] == "0" {
            hops.push(latency);
        }
    }
    // One hop each: every hop takes at least a frame's airtime (0.2 ms at 6 Mbit/s).
    assert!(hops.windows(2).all(|w| w[1] > w[0] + 2e-4), "{hops:?}");
    assert!(hops[0] < 0.01, "{hops:?}");
    // Outside the areas: veh_4 decoded event 0's DENM (from veh_3) and veh_5 none.
    assert!(first("veh_4", "0").is_some() && first("veh_5", "0").is_none());
}

#[test]
fn events_name_a_wrong_origin_and_their_ranges() {
    let d = tempfile::tempdir().unwrap();
    for (event, want) in [
        ("origin = \"veh_99\"", "events[0].origin"),
        ("origin = \"veh_1\"\nt_s = 99.0", "events[0].t_s"),
        ("origin = \"veh_1\"\nradius_m = 0.0", "events[0].radius_m"),
        ("origin = \"veh_1\"\nmax_hops = 0", "events[0].max_hops"),
    ] {
        let cfg = common::write(d.path(), "bad.toml", &format!("duration_s = 5.0\n[[events]]\n{event}\n"));
        let o =
            Command::new(bin()).args(["run", "--transport", "direct", "--quiet", "--config", &cfg]).output().unwrap();
        assert!(!o.status.success() && stderr(&o).contains(want), "{event}: {}", stderr(&o));
    }
}

/// Generation instants [ms] of each station's own CAMs in a capture (retransmissions
/// of a CAM counted once).
fn cam_instants(pcap: &Path) -> BTreeMap<u64, Vec<u64>> {
    let rows = tshark(pcap, &["wlan.ta", "its.messageID", "its.stationID", "cam.generationDeltaTime"]);
    let mut out: BTreeMap<u64, Vec<u64>> = BTreeMap::new();
    for r in rows.iter().filter(|r| r[1] == "2") {
        let id: u64 = r[2].parse().unwrap();
        if r[0] != format!("02:00:00:00:00:{id:02x}") {
            continue; // a relay
        }
        let g: u64 = r[3].parse().unwrap();
        let v = out.entry(id).or_default();
        if v.last() != Some(&g) {
            v.push(g);
        }
    }
    out
}

#[test]
fn in_a_run_standing_vehicles_send_a_cam_a_second_and_straight_driving_ones_every_4_m() {
    let d = tempfile::tempdir().unwrap();
    // Standing: T_GenCamMax.
    let standing = "duration_s = 8.0\nrate_policy = \"fixed\"\n[vehicles]\ncount = 4\nmobility = \"static\"\n\
                    positions = [[0.0, 0.0], [30.0, 0.0], [0.0, 60.0], [-90.0, 0.0]]\n[beacons]\nformat = \"cam\"\n";
    cam_run(d.path(), standing, &[]);
    let cams = cam_instants(&d.path().join("air.pcap"));
    assert_eq!(cams.len(), 4);
    for (id, g) in &cams {
        assert!(g.len() >= 7, "station {id}: {g:?}");
        assert!(g.windows(2).all(|w| w[1] - w[0] == 1000), "station {id}: {g:?}");
    }
    // 20 m/s on straight streets (turning only at the boundary): the 4 m rule, every
    // 200 ms, with the fixed 10 Hz policy's T_GenCam_DCC of 100 ms not binding.
    let d = tempfile::tempdir().unwrap();
    let straight = "duration_s = 8.0\nrate_policy = \"fixed\"\n[vehicles]\ncount = 8\nspeed_min_mps = 20.0\n\
                    speed_max_mps = 20.0\np_straight = 1.0\np_left = 0.0\np_right = 0.0\n[beacons]\nformat = \"cam\"\n";
    cam_run(d.path(), straight, &[]);
    let cams = cam_instants(&d.path().join("air.pcap"));
    assert_eq!(cams.len(), 8);
    let gaps: Vec<u64> = cams.values().flat_map(|g| g.windows(2).map(|w| w[1] - w[0]).collect::<Vec<_>>()).collect();
    let at_200 = gaps.iter().filter(|&&g| (199..=201).contains(&g)).count();
    assert!(at_200 * 100 >= gaps.len() * 90, "{at_200} of {} gaps are 200 ms: {gaps:?}", gaps.len());
    assert!(gaps.iter().all(|&g| (99..=201).contains(&g)), "{gaps:?}");
}
