//! The scale work keeps results exact: link evaluation on any number of threads gives
//! the same bytes, the maintained interference totals stay within their stated
//! rounding bound, and the engine's queues hold no stale events.

use std::path::Path;
use std::process::Command;
use std::sync::Arc;
use v2x_core::config::Config;
use v2x_core::direct::DirectNetwork;
use v2x_core::scenario::Scenario;

fn scenario(vehicles: u32, radius_m: f64, duration_s: f64) -> Arc<Scenario> {
    let mut c = Config::default();
    c.vehicles.count = vehicles;
    c.area.radius_m = radius_m;
    c.duration_s = duration_s;
    Arc::new(Scenario::new(&c).expect("valid scenario"))
}

/// Every downlink of a run, in order, as text (bit-exact floats via Debug).
fn trace(net: DirectNetwork) -> (String, u64) {
    let frames = net.channel.metrics.frames.transmitted;
    (format!("{:?}", net.log.expect("traced")), frames)
}

#[test]
fn one_and_two_link_threads_give_the_same_downlinks() {
    let sc = scenario(120, 500.0, 4.0);
    let serial = {
        let mut net = DirectNetwork::new(sc.clone()).trace();
        net.channel.set_parallel_links(None);
        net.run_until_end(|_| true);
        trace(net)
    };
    let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().expect("pool");
    let parallel = pool.install(|| {
        let mut net = DirectNetwork::new(sc.clone()).trace();
        // Every frame's links in chunks on the two threads.
        let links: std::sync::Arc<dyn v2x_core::channel::LinkPool> =
            std::sync::Arc::new(v2x_emu::links::RayonLinks { threads: 2 });
        net.channel.set_parallel_links(Some((links, 1)));
        net.run_until_end(|_| true);
        trace(net)
    });
    assert!(serial.1 > 1000, "the run carries traffic: {} frames", serial.1);
    assert_eq!(serial.0.len(), parallel.0.len());
    assert!(serial.0 == parallel.0, "the downlinks differ between 1 and 2 link threads");
}

fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .expect("output dir")
        .map(|e| {
            let p = e.expect("entry").path();
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            let mut bytes = std::fs::read(&p).expect("read");
            if name == "summary.json" {
                let mut j: serde_json::Value = serde_json::from_slice(&bytes).expect("json");
                j.as_object_mut().unwrap().remove("wall_time_s");
                bytes = serde_json::to_vec(&j).unwrap();
            }
            (name, bytes)
        })
        .collect();
    v.sort();
    v
}

#[test]
fn run_with_one_and_two_link_threads_writes_the_same_bytes() {
    // 404 nodes: above the parallel threshold, so `--link-threads 2` splits the links.
    const { assert!(404 >= v2x_core::channel::PARALLEL_MIN_NODES) };
    let tmp = tempfile::tempdir().expect("tmp");
    let mut outs = Vec::new();
    for threads in [1, 2] {
        let out = tmp.path().join(format!("t{threads}"));
        let st = Command::new(env!("CARGO_BIN_EXE_v2x-emu"))
            .args(["run", "--transport", "direct", "--vehicles", "400", "--radius", "500", "--duration", "2.5"])
            .args(["--link-threads", &threads.to_string(), "-q", "--out"])
            .arg(&out)
            .status()
            .expect("run");
        assert!(st.success(), "run with {threads} link threads: {st}");
        outs.push(files(&out));
    }
    assert!(outs[0].len() >= 5, "outputs: {:?}", outs[0].iter().map(|f| &f.0).collect::<Vec<_>>());
    for ((a, x), (b, y)) in outs[0].iter().zip(&outs[1]) {
        assert_eq!(a, b);
        assert!(x == y, "{a} differs between 1 and 2 link threads");
    }
}

#[test]
fn link_threads_out_of_range_are_refused() {
    let out = Command::new(env!("CARGO_BIN_EXE_v2x-emu"))
        .args(["run", "--transport", "direct", "--link-threads", "0", "-q"])
        .output()
        .expect("run");
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--link-threads 0: allowed range is [1, 256]"));
}

#[test]
fn interference_drift_stays_within_its_bound_and_queues_hold_no_stale_events() {
    // A loaded channel: 200 vehicles in 250 m, many frames overlapping.
    let sc = scenario(200, 250.0, 3.0);
    let noise = sc.phy.noise_mw;
    let n = sc.nodes() as usize;
    let mut net = DirectNetwork::new(sc.clone());
    let (mut steps, mut worst_rel, mut max_air) = (0u64, 0.0f64, 0usize);
    while let Some(t) = net.next_time() {
        if t >= sc.end {
            break;
        }
        net.step(t);
        steps += 1;
        let (err, bound) = net.channel.interference_drift();
        assert!(err <= bound, "step {steps}: drift {err:e} mW above its bound {bound:e} mW");
        worst_rel = worst_rel.max(err / noise);
        max_air = max_air.max(net.channel.frames_on_air());
        // Live events only: at most one countdown per node and one end per frame on air.
        assert!(net.channel.queued_events() <= n + net.channel.frames_on_air());
    }
    assert!(steps > 10_000, "{steps} steps");
    assert!(max_air >= 3, "frames overlapped: at most {max_air} on air at once");
    // The stated bound: the drift never moves an SINR by more than 1e-6 of itself.
    assert!(worst_rel < 1e-6, "largest drift {worst_rel:e} of the noise floor");
}

#[test]
fn ten_thousand_vehicles_are_estimated_to_fit_and_run() {
    // The N² arrays are gone (dense fresh-information pairs only up to 2 048 vehicles,
    // rolling density estimates): the estimate no longer refuses 10 000 vehicles, and
    // the first 20 ms run. (Peak memory is measured by `bench --scale`.)
    let sc = scenario(10_000, 3162.0, 2.0);
    let est = v2x_core::budget::estimate(&sc, v2x_core::budget::Hosting::Direct);
    // Conservative (every pair of an open beacon delivered), yet below the 18 GB a 24 GB host allows.
    assert!(est.total() < 16_000_000_000, "{}", est.describe());
    let mut net = DirectNetwork::new(sc.clone());
    net.run_until(v2x_core::time::SimTime::from_secs_f64(0.02), |_| true);
    assert!(net.channel.metrics.frames.transmitted > 100);
}
