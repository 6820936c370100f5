//! The ros2 transport's tables: one process against the bare DDS round trip, the cost
//! of recording, and three processes.

use super::targets::Measured;
use super::{scenario, timed_direct, BenchArgs};
use anyhow::{bail, Context, Result};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Instant;
use v2x_core::scenario::Scenario;
use v2x_emu::lab::output::Summary;
use v2x_ros2::dds::Discovery;
use v2x_ros2::{self as ros2, Pace, Ros2Options};

/// Every ros2 table.
pub(super) fn run(a: &BenchArgs, m: &mut Measured) -> Result<()> {
    let (domain_id, discovery) = v2x_ros2::dds::from_env()?;
    // The floor under every case: a bare DDS round trip, laid out and pinned as a
    // run, on a participant holding as many endpoints as the case's run.
    let pin = ros2::current_cpu();
    let bare = |case: u16, nodes: u32| {
        let idle = nodes as usize * 5 / 2;
        ros2::pingpong::round_trip_us((domain_id + 60 + case) % 233, discovery, pin, 2000, 3, idle)
    };
    one_process(a, m, &bare, domain_id, discovery)?;
    recording(a, domain_id, discovery)?;
    processes(a, m, domain_id, discovery)
}

/// One process: the channel and every node on one participant, pinned.
fn one_process(
    a: &BenchArgs,
    m: &mut Measured,
    bare: &dyn Fn(u16, u32) -> Result<f64, ros2::Ros2Error>,
    domain_id: u16,
    discovery: Discovery,
) -> Result<()> {
    let rt0 = bare(0, 0)?;
    println!(
        "bare DDS round trip (ros2-client on RustDDS, two nodes of one participant, pinned, a small message each way; best of 3 x 2000): {rt0:.1} us alone"
    );
    println!(
        "ros2 transport (one DDS participant, a ROS 2 node per vehicle and RSU, pinned to one CPU), pace max, {} s simulated, best of {}",
        a.duration, a.repeat
    );
    println!(
        "{:>8} {:>8} {:>10} {:>12} {:>12} {:>12} {:>12} {:>12} {:>10} {:>8} {:>9} {:>8}",
        "vehicles",
        "radius_m",
        "wall_s",
        "RTF",
        "direct_wall",
        "round_trips",
        "node_steps",
        "identical",
        "startup_s",
        "rtt_us",
        "floor_s",
        "x_floor"
    );
    let mut cases = vec![(20u32, 250.0), (80, 250.0)];
    if a.scale {
        cases.extend([(200, 500.0), (500, 500.0), (1000, 1000.0), (2000, 1000.0)]);
    }
    for (case, (v, r)) in cases.into_iter().enumerate() {
        one_process_case(a, m, &bare, domain_id, discovery, case, v, r)?;
    }
    println!("rtt_us: a bare DDS round trip on a participant holding as many endpoints as the run (2.5 matched writer/reader pairs per node); floor_s: an estimate of the run without our glue, the direct transport's wall (the model) + node_steps x rtt_us (each step is a message to one node and its answer) + startup_s; the steps of one round trip overlap in part and rtt_us is itself measured, so it can come out above wall_s; x_floor = wall_s / floor_s");
    Ok(())
}

/// One case of the one-process table: the best of the repetitions, its floor, and
/// whether the summary equals the direct transport's.
#[allow(clippy::too_many_arguments)] // The table's context, spelled out.
fn one_process_case(
    a: &BenchArgs,
    m: &mut Measured,
    bare: &dyn Fn(u16, u32) -> Result<f64, ros2::Ros2Error>,
    domain_id: u16,
    discovery: Discovery,
    case: usize,
    v: u32,
    r: f64,
) -> Result<()> {
    let sc = scenario(a, v, r)?;
    let mut best = f64::INFINITY;
    let mut last = None;
    // With ~5 endpoints per node (2.5 matched pairs) on the participant.
    // (2 000 nodes do not fit this machine's descriptor limit: see below.)
    let rt_us = if v >= 2000 { f64::NAN } else { bare(case as u16 + 1, sc.nodes())? };
    for rep in 0..a.repeat.max(1) {
        // A fresh domain per run: the participant of an earlier run in this
        // process must not be discovered (and matched) by the next one.
        let mut opts =
            Ros2Options::new(Pace::Max, (domain_id + 1 + rep as u16 + if v == 20 { 0 } else { 100 }) % 233, discovery);
        opts.node_timeout = std::time::Duration::from_secs(30);
        opts.start_timeout = std::time::Duration::from_secs(120);
        opts.pin_cpu = ros2::current_cpu();
        let t0 = Instant::now();
        // Start-up: from the call to the first step (the first progress report).
        let first = std::sync::Mutex::new(None::<f64>);
        let out =
            ros2::run(sc.clone(), opts, v2x_core::stream::Sinks::default(), Arc::new(AtomicBool::new(false)), |_| {
                let mut f = first.lock().expect("not poisoned");
                f.get_or_insert_with(|| t0.elapsed().as_secs_f64());
            });
        let (res, ts) = match out {
            Ok(x) => x,
            Err(f) if v > 80 => {
                println!("{:>8} {:>8} failed: {}", v, r, f.error);
                if v == 2000 {
                    m.ros2_2000 = Some(Err(match f.error {
                        ros2::Ros2Error::FdLimit { needed, hard, .. } => {
                            format!("needs ~{needed} file descriptors, hard limit {hard}")
                        }
                        e => e.to_string(),
                    }));
                }
                last = None;
                break;
            }
            Err(f) => return Err(f.error.into()),
        };
        best = best.min(t0.elapsed().as_secs_f64());
        let startup = first.lock().expect("not poisoned").unwrap_or(f64::NAN);
        last = Some((res, ts, startup));
    }
    let Some((res, ts, startup)) = last else { return Ok(()) };
    let reference = timed_direct(sc.clone());
    let strip = |s: &Summary| {
        let mut v = serde_json::to_value(s).expect("summary serialises");
        let o = v.as_object_mut().expect("object");
        o.remove("wall_time_s");
        o.remove("transport");
        v
    };
    let same = strip(&Summary::of(&res)) == strip(&Summary::of(&reference));
    // The floor: the model (the direct transport's wall), a bare DDS round trip
    // for each step (a message to one node and its answer), and the start-up.
    let floor = reference.wall_time_s + ts.steps_sent as f64 * rt_us * 1e-6 + startup;
    println!(
        "{:>8} {:>8} {:>10.3} {:>12.2} {:>12.3} {:>12} {:>12} {:>12} {:>10.2} {:>8.1} {:>9.2} {:>8.2}",
        v,
        r,
        best,
        a.duration / best,
        reference.wall_time_s,
        ts.round_trips,
        ts.steps_sent,
        if same { "yes" } else { "NO" },
        startup,
        rt_us,
        floor,
        best / floor
    );
    match v {
        500 => m.ros2_500 = Some((best, a.duration, floor, rt_us)),
        1000 => m.ros2_1000 = Some((best, a.duration, floor, startup, rt_us)),
        2000 => m.ros2_2000 = Some(Ok(best)),
        _ => {}
    }
    if !same {
        bail!("ros2 and direct summaries differ for {v} vehicles at {r} m");
    }
    Ok(())
}

/// The cost of recording on this transport: 80 vehicles with and without --record.
fn recording(a: &BenchArgs, domain_id: u16, discovery: Discovery) -> Result<()> {
    {
        let sc = scenario(a, 80, 250.0)?;
        let dir = std::env::temp_dir().join(format!("v2x-emu-bench-bag-ros2-{}", std::process::id()));
        let mut walls = [f64::INFINITY; 2];
        for rep in 0..a.repeat.max(1) {
            for (k, record) in [false, true].into_iter().enumerate() {
                let mut opts =
                    Ros2Options::new(Pace::Max, (domain_id + 150 + 2 * rep as u16 + k as u16) % 233, discovery);
                opts.pin_cpu = ros2::current_cpu();
                let mut sinks = v2x_core::stream::Sinks::default();
                if record {
                    sinks.0.push(Box::new(v2x_record::bag::BagWriter::create(&dir, sc.clone())?));
                }
                let t0 = Instant::now();
                let (res, _) = ros2::run(sc.clone(), opts, sinks, Arc::new(AtomicBool::new(false)), |_| {})
                    .map_err(|f| f.error)?;
                walls[k] = walls[k].min(t0.elapsed().as_secs_f64());
                if let Some(e) = res.sink_error {
                    bail!("bench recording: {e}");
                }
            }
        }
        let _ = std::fs::remove_dir_all(&dir);
        println!(
            "recording on ros2, 80 vehicles / 250 m: {:.3} s without, {:.3} s with --record ({:.2}x)",
            walls[0],
            walls[1],
            walls[1] / walls[0]
        );
    }
    Ok(())
}

/// The same network as three processes: the channel and two node processes (with
/// --scale also 2 000 vehicles, which one process cannot hold here: descriptors).
fn processes(a: &BenchArgs, m: &mut Measured, domain_id: u16, discovery: Discovery) -> Result<()> {
    println!(
        "ros2 transport, 3 processes (the channel + 2 node processes, each half the vehicles and 2 RSUs), pace max, best of {}",
        a.repeat
    );
    println!(
        "{:>8} {:>8} {:>6} {:>10} {:>12} {:>12} {:>12} {:>12} {:>12}",
        "vehicles", "radius_m", "sim_s", "wall_s", "RTF", "direct_wall", "round_trips", "node_steps", "identical"
    );
    let mut cases = vec![(80u32, 250.0, a.duration)];
    if a.scale {
        cases.push((2000, 1000.0, 5.0));
    }
    for (v, r, dur) in cases {
        let mut c = scenario(a, v, r)?.config().clone();
        c.duration_s = dur;
        let reference = timed_direct(Arc::new(Scenario::new(&c)?));
        let mut best = f64::INFINITY;
        let mut last = None;
        for rep in 0..a.repeat.max(1) {
            let domain = (domain_id + 200 + rep as u16 + if v == 80 { 0 } else { 10 }) % 233;
            let (wall, s, t) = bench_processes(domain, discovery, v, r, dur, a.seed)?;
            best = best.min(wall);
            last = Some((s, t));
        }
        let (s, t) = last.expect("at least one repetition");
        let strip = |mut v: serde_json::Value| {
            let o = v.as_object_mut().expect("object");
            o.remove("wall_time_s");
            o.remove("transport");
            v
        };
        let same = strip(s) == strip(serde_json::to_value(Summary::of(&reference))?);
        println!(
            "{:>8} {:>8} {:>6} {:>10.3} {:>12.2} {:>12.3} {:>12} {:>12} {:>12}",
            v,
            r,
            dur,
            best,
            dur / best,
            reference.wall_time_s,
            t["round_trips"].as_u64().unwrap_or(0),
            t["steps_sent"].as_u64().unwrap_or(0),
            if same { "yes" } else { "NO" }
        );
        if !same {
            bail!("the three-process run of {v} vehicles differs from the direct transport");
        }
        if v == 2000 {
            m.ros2_2000_split = Some((best, dur));
        }
    }
    Ok(())
}

/// One run as three processes of this binary: `channel` and two `nodes`. Returns the
/// wall time from the start of the processes to the channel's exit, and its
/// summary.json and transport.json.
fn bench_processes(
    domain: u16,
    discovery: Discovery,
    vehicles: u32,
    radius_m: f64,
    duration: f64,
    seed: u64,
) -> Result<(f64, serde_json::Value, serde_json::Value)> {
    use std::process::{Command, Stdio};
    let exe = std::env::current_exe()?;
    let dir = std::env::temp_dir().join(format!("v2x-bench-{}-{domain}", std::process::id()));
    let disc = if discovery == Discovery::Subnet { "subnet" } else { "localhost" };
    let secret = v2x_ros2::RunSecret::generate()?.to_text();
    let cmd = |args: &[String]| {
        let mut c = Command::new(&exe);
        c.args(args).arg("--discovery").arg(disc).env("ROS_DOMAIN_ID", domain.to_string());
        c.env(v2x_ros2::auth::SECRET_ENV, &secret);
        c.stdout(Stdio::null()).stderr(Stdio::piped());
        c
    };
    let half = vehicles / 2;
    let t0 = Instant::now();
    let channel = cmd(&[
        "channel".into(),
        "--vehicles".into(),
        vehicles.to_string(),
        "--radius".into(),
        radius_m.to_string(),
        "--start-timeout".into(),
        "300".into(),
        "--duration".into(),
        duration.to_string(),
        "--seed".into(),
        seed.to_string(),
        "--node-timeout".into(),
        "30".into(),
        "--out".into(),
        dir.display().to_string(),
        "--quiet".into(),
    ])
    .spawn()?;
    let groups = [format!("veh_0-{},rsu_0-1", half - 1), format!("veh_{half}-{},rsu_2-3", vehicles - 1)];
    let mut nodes = Vec::new();
    for g in &groups {
        nodes.push(cmd(&["nodes".into(), "--ids".into(), g.clone(), "--quiet".into()]).spawn()?);
    }
    let out = channel.wait_with_output()?;
    let wall = t0.elapsed().as_secs_f64();
    for n in nodes {
        let _ = n.wait_with_output();
    }
    if !out.status.success() {
        bail!("bench: the channel process failed: {}", String::from_utf8_lossy(&out.stderr));
    }
    let read = |f: &str| -> Result<serde_json::Value> {
        Ok(serde_json::from_str(&std::fs::read_to_string(dir.join(f)).with_context(|| format!("bench: {f}"))?)?)
    };
    let (s, t) = (read("summary.json")?, read("transport.json")?);
    let _ = std::fs::remove_dir_all(&dir);
    Ok((wall, s, t))
}
