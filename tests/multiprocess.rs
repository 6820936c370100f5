//! The network as separate processes: `v2x-emu channel` and groups of nodes in
//! `v2x-emu nodes` processes, in one network namespace or in several joined by a veth
//! pair. Every layout gives the direct transport's results; membership refusals name
//! the node; a killed node process is named and never hangs a run; signals end runs
//! cleanly.
//!
//! Every process of a test must share one network namespace that holds only loopback:
//! a test not already inside `../shared/tools/lo-netns` runs itself again inside one.

mod common;

use common::{bin, finish, inside_lo_netns, science, spawn, stderr, summary, v2x_on};
use std::path::{Path, PathBuf};
use std::process::{Child, Command};
use std::time::{Duration, Instant};

const SCENARIO: [&str; 6] = ["--vehicles", "10", "--duration", "6", "--seed", "3"];

/// The direct transport's outputs for `SCENARIO`.
fn direct(dir: &Path) {
    let mut args = vec!["run", "--transport", "direct", "--quiet", "--record", "--out", dir.to_str().unwrap()];
    args.extend(SCENARIO);
    let out = Command::new(bin()).args(&args).output().unwrap();
    assert!(out.status.success(), "{}", stderr(&out));
}

fn assert_same_as_direct(dir: &Path, reference: &Path, layout: &str) {
    assert_eq!(science(summary(dir)), science(summary(reference)), "summary.json differs for {layout}");
    for f in ["delay_cdf.csv", "prr_distance.csv", "nodes.csv", "timeseries.csv"] {
        assert_eq!(
            std::fs::read(dir.join(f)).unwrap(),
            std::fs::read(reference.join(f)).unwrap(),
            "{f} differs for {layout}"
        );
    }
    // A channel run with --record records the same bytes as the direct transport.
    if dir.join("bag").exists() {
        let (a, b) = (
            std::fs::read(dir.join("bag/v2x_0.mcap")).unwrap(),
            std::fs::read(reference.join("bag/v2x_0.mcap")).unwrap(),
        );
        assert!(a.len() > 1000 && a == b, "the recording differs for {layout}");
    }
}

fn channel_cmd(domain: u16, out: &Path, extra: &[&str]) -> Command {
    let mut args = vec!["channel", "--quiet", "--start-timeout", "30", "--out", out.to_str().unwrap()];
    args.extend(SCENARIO);
    args.extend(extra);
    v2x_on(domain, &args)
}

/// The channel and node processes hosting `groups`; returns the channel's output dir.
fn split_run(domain: u16, groups: &[&str], tmp: &Path, name: &str) -> PathBuf {
    let out = tmp.join(name);
    let ch = spawn(channel_cmd(domain, &out, &["--record"]));
    let nodes: Vec<Child> = groups.iter().map(|g| spawn(v2x_on(domain, &["nodes", "--ids", g]))).collect();
    let o = finish(ch, Duration::from_secs(90));
    assert!(o.status.success(), "channel failed: {}", stderr(&o));
    for n in nodes {
        let o = finish(n, Duration::from_secs(30));
        assert!(o.status.success(), "node process failed: {}", stderr(&o));
        assert!(stderr(&o).contains("over;"), "the node process saw the end of the run: {}", stderr(&o));
    }
    out
}

#[test]
fn channel_and_node_processes_give_the_direct_results() {
    if !inside_lo_netns("channel_and_node_processes_give_the_direct_results") {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let reference = d.path().join("direct");
    direct(&reference);
    // Channel + one node process with every node.
    let one = split_run(21, &["all"], d.path(), "one");
    assert_same_as_direct(&one, &reference, "channel + one node process");
    let t: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(one.join("transport.json")).unwrap()).unwrap();
    assert_eq!(t["node_processes"], 1);
    // Channel + three node processes, the ids split unevenly and out of order.
    let three = split_run(22, &["veh_0-1", "veh_2-8,rsu_3", "veh_9,rsu_0-2"], d.path(), "three");
    assert_same_as_direct(&three, &reference, "channel + three node processes");
    let t: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(three.join("transport.json")).unwrap()).unwrap();
    assert_eq!(t["node_processes"], 3);
    assert_eq!(t["foreign_writer"], 0);
}

#[test]
fn split_runs_with_lte_v2x_and_dcc_give_the_direct_results() {
    if !inside_lo_netns("split_runs_with_lte_v2x_and_dcc_give_the_direct_results") {
        return;
    }
    // The channel and two node processes: LTE-V2X grants and sensing reports, and DCC's
    // CBR reports, cross process boundaries like every other item of a step.
    let d = tempfile::tempdir().unwrap();
    let cfg = d.path().join("dcc.toml");
    std::fs::write(&cfg, "duration_s = 5.0\n[vehicles]\ncount = 12\n[phy]\nbeacon_bytes = 4000\n").unwrap();
    let cfg = cfg.to_str().unwrap();
    let cases: [(u16, &str, Vec<&str>); 2] = [
        (170, "cv2x-sps", vec!["--preset", "cv2x-sps", "--vehicles", "12", "--duration", "5", "--seed", "31"]),
        (171, "dcc-reactive", vec!["--config", cfg, "--seed", "21", "--rate-policy", "dcc-reactive"]),
    ];
    for (domain, name, scenario) in cases {
        let reference = d.path().join(format!("{name}-direct"));
        let mut args = vec!["run", "--transport", "direct", "--quiet", "--out", reference.to_str().unwrap()];
        args.extend(&scenario);
        let o = Command::new(bin()).args(&args).output().unwrap();
        assert!(o.status.success(), "{}", stderr(&o));
        let out = d.path().join(format!("{name}-split"));
        let mut args = vec!["channel", "--quiet", "--start-timeout", "30", "--out", out.to_str().unwrap()];
        args.extend(&scenario);
        let ch = spawn(v2x_on(domain, &args));
        let nodes: Vec<Child> = ["veh_0-5,rsu_0-1", "veh_6-11,rsu_2-3"]
            .iter()
            .map(|g| spawn(v2x_on(domain, &["nodes", "--ids", g])))
            .collect();
        let o = finish(ch, Duration::from_secs(90));
        assert!(o.status.success(), "channel failed: {}", stderr(&o));
        for n in nodes {
            let o = finish(n, Duration::from_secs(30));
            assert!(o.status.success(), "node process failed: {}", stderr(&o));
        }
        assert_same_as_direct(&out, &reference, &format!("{name}: channel + two node processes"));
    }
}

#[test]
fn processes_in_separate_network_namespaces_give_the_direct_results() {
    if !inside_lo_netns("processes_in_separate_network_namespaces_give_the_direct_results") {
        return;
    }
    // Two more namespaces, the channel in one and two node processes in the other,
    // joined by a veth pair with no route anywhere else; DDS discovers over the subnet.
    let d = tempfile::tempdir().unwrap();
    let reference = d.path().join("direct");
    direct(&reference);
    let out = d.path().join("netns");
    let setup = |ifname: &str, addr: &str| {
        format!(
            "while ! ip link show {ifname} >/dev/null 2>&1; do sleep 0.05; done; ip link set lo up; \
             ip addr add {addr}/24 dev {ifname}; ip link set {ifname} up; ip route add 224.0.0.0/4 dev {ifname}; "
        )
    };
    let scenario = SCENARIO.join(" ");
    let ch_cmd = format!(
        "{}exec {} channel {scenario} --discovery subnet --quiet --start-timeout 30 --out {}",
        setup("vch", "10.213.7.1"),
        bin(),
        out.display()
    );
    let nodes_cmd = format!(
        "{}{b} nodes --ids veh_0-6 --discovery subnet & {b} nodes --ids veh_7-9,rsu_0-3 --discovery subnet; wait",
        setup("vnd", "10.213.7.2"),
        b = bin()
    );
    let mk = |script: String| {
        let mut c = Command::new("unshare");
        c.args(["--net", "--", "sh", "-c", &script]).env("ROS_DOMAIN_ID", "23");
        c.env("V2X_RUN_SECRET", common::test_secret(23));
        spawn(c)
    };
    let ch = mk(ch_cmd);
    let nodes = mk(nodes_cmd);
    let ip = |args: &[&str]| {
        let s = Command::new("ip").args(args).status().unwrap();
        assert!(s.success(), "ip {args:?}");
    };
    ip(&["link", "add", "vch", "type", "veth", "peer", "name", "vnd"]);
    ip(&["link", "set", "vch", "netns", &ch.id().to_string()]);
    ip(&["link", "set", "vnd", "netns", &nodes.id().to_string()]);
    let o = finish(ch, Duration::from_secs(90));
    assert!(o.status.success(), "channel failed: {}", stderr(&o));
    let n = finish(nodes, Duration::from_secs(30));
    assert!(n.status.success(), "node processes failed: {}", stderr(&n));
    assert_same_as_direct(&out, &reference, "processes in two network namespaces");
    let t: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("transport.json")).unwrap()).unwrap();
    assert_eq!(t["node_processes"], 2);
}

#[test]
fn membership_refuses_and_names_what_is_wrong() {
    if !inside_lo_netns("membership_refuses_and_names_what_is_wrong") {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    // Nodes missing at the start timeout are named, as ranges.
    let part = spawn(v2x_on(24, &["nodes", "--ids", "veh_0-1,rsu_0", "--quiet"]));
    let mut args = vec!["channel", "--quiet", "--start-timeout", "3"];
    args.extend(SCENARIO);
    let o = finish(spawn(v2x_on(24, &args)), Duration::from_secs(30));
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("did not announce themselves within 3 s: veh_2-9, rsu_1-3"), "{}", stderr(&o));
    let _ = finish(part, Duration::from_secs(30));

    // A second process that holds the secret claiming a node already hosted is a
    // conflict, not first come first served: it is refused, saying so, and the run
    // ends tainted (exit 4), naming both writers.
    let out = d.path().join("dup");
    let ch = spawn(channel_cmd(25, &out, &["--pace", "2"]));
    let all = spawn(v2x_on(25, &["nodes", "--ids", "all"]));
    std::thread::sleep(Duration::from_millis(1500));
    let o = finish(spawn(v2x_on(25, &["nodes", "--ids", "veh_2"])), Duration::from_secs(30));
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains(
            "the channel refused veh_2: veh_2 is already hosted by another process that holds the run secret"
        ),
        "{}",
        stderr(&o)
    );
    let o = finish(ch, Duration::from_secs(60));
    assert_eq!(o.status.code(), Some(4), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("veh_2 was claimed by two processes that hold the run secret (writers "),
        "{}",
        stderr(&o)
    );
    let _ = finish(all, Duration::from_secs(30));
    let t: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("transport.json")).unwrap()).unwrap();
    assert_eq!(t["membership_conflicts"], 1);
    assert_eq!(t["tainted"], true);
    assert_eq!(summary(&out)["tainted"], true);

    // An id outside the scenario is refused before any announcement.
    let ch = spawn(channel_cmd(26, &d.path().join("outside"), &[]));
    let o = finish(spawn(v2x_on(26, &["nodes", "--ids", "veh_0-9,rsu_0-3,veh_12"])), Duration::from_secs(30));
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("veh_12 not in the scenario (10 vehicles"), "{}", stderr(&o));
    let all = spawn(v2x_on(26, &["nodes", "--ids", "all"]));
    assert!(finish(ch, Duration::from_secs(60)).status.success());
    let _ = finish(all, Duration::from_secs(30));

    // Two runs on one domain: a node process must say which; with --run-id each run
    // gets its own nodes, and neither takes the other's messages.
    let (a, b) = (d.path().join("runA"), d.path().join("runB"));
    let cha = spawn(channel_cmd(27, &a, &["--run-id", "runA"]));
    let mut args_b = vec!["channel", "--quiet", "--run-id", "runB", "--out", b.to_str().unwrap()];
    args_b.extend(["--vehicles", "6", "--duration", "4", "--seed", "4"]);
    let chb = spawn(v2x_on(27, &args_b));
    std::thread::sleep(Duration::from_secs(1));
    let o = finish(spawn(v2x_on(27, &["nodes", "--ids", "all"])), Duration::from_secs(30));
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("several runs on this domain (runA, runB): pass --run-id"), "{}", stderr(&o));
    let na = spawn(v2x_on(27, &["nodes", "--ids", "all", "--run-id", "runA"]));
    let nb = spawn(v2x_on(27, &["nodes", "--ids", "all", "--run-id", "runB"]));
    for c in [cha, chb, na, nb] {
        let o = finish(c, Duration::from_secs(60));
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let reference = d.path().join("direct");
    direct(&reference);
    assert_same_as_direct(&a, &reference, "run A beside run B on one domain");
    assert_eq!(summary(&b)["vehicles"], 6);
    let t: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(a.join("transport.json")).unwrap()).unwrap();
    assert!(t["other_run"].as_u64().unwrap() > 0, "run B's messages reached run A's channel and were ignored");
}

/// `nodes` on `domain` holding `secret` instead of the test's.
fn nodes_with_secret(domain: u16, secret: &str, args: &[&str]) -> Command {
    let mut all = vec!["nodes"];
    all.extend(args);
    let mut c = v2x_on(domain, &all);
    c.env("V2X_RUN_SECRET", secret);
    c
}

fn transport(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("transport.json")).unwrap()).unwrap()
}

#[test]
fn an_impostor_without_the_run_secret_cannot_take_nodes() {
    if !inside_lo_netns("an_impostor_without_the_run_secret_cannot_take_nodes") {
        return;
    }
    // The attack: a peer that read the run id from /v2x/scenario announces
    // nodes before the real process and answers their steps. Without the secret its
    // hellos and answers do not verify: the channel drops and counts them, the real
    // process gets every node, and the results are the direct transport's.
    let d = tempfile::tempdir().unwrap();
    let reference = d.path().join("direct");
    direct(&reference);
    let out = d.path().join("impostor");
    let ch = spawn(channel_cmd(180, &out, &["--record"]));
    let impostor = spawn(nodes_with_secret(
        180,
        "not-the-run-secret-0001",
        &["--ids", "veh_0-9,rsu_0-3", "--fault-impostor", "--channel-timeout", "3"],
    ));
    std::thread::sleep(Duration::from_millis(1500));
    let real = spawn(v2x_on(180, &["nodes", "--ids", "all"]));
    let o = finish(ch, Duration::from_secs(90));
    assert!(o.status.success(), "channel failed: {}", stderr(&o));
    let r = finish(real, Duration::from_secs(30));
    assert!(r.status.success() && stderr(&r).contains("over;"), "{}", stderr(&r));
    let i = finish(impostor, Duration::from_secs(30));
    assert!(!i.status.success(), "the impostor never saw the run end: {}", stderr(&i));
    assert_same_as_direct(&out, &reference, "channel + an impostor + the real node process");
    let t = transport(&out);
    assert!(t["unauthenticated"].as_u64().unwrap() > 0, "the impostor's messages were counted: {t}");
    assert_eq!(t["membership_conflicts"], 0);
    assert_eq!(t["tainted"], false);
    assert_eq!(t["node_processes"], 1);
    assert!(stderr(&o).contains("not tagged with this run's secret") || t["unauthenticated"].as_u64().unwrap() > 0);
}

#[test]
fn a_forged_scenario_or_a_replayed_step_changes_nothing() {
    if !inside_lo_netns("a_forged_scenario_or_a_replayed_step_changes_nothing") {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let reference = d.path().join("direct");
    direct(&reference);
    // A forger publishes a scenario with the real run id first (another scenario, its
    // own secret). The node process drops it, naming it, and joins the real channel.
    let mut forger_args = vec!["channel", "--quiet", "--run-id", "real", "--start-timeout", "20"];
    forger_args.extend(["--vehicles", "10", "--duration", "6", "--seed", "99"]);
    let mut forger = v2x_on(181, &forger_args);
    forger.env("V2X_RUN_SECRET", "the-forgers-own-secret");
    let forger = spawn(forger);
    // The node process comes first and sees only the forger's scenario for a while.
    let nodes = spawn(v2x_on(181, &["nodes", "--ids", "all", "--run-id", "real"]));
    std::thread::sleep(Duration::from_secs(2));
    let out = d.path().join("real");
    let ch = spawn(channel_cmd(181, &out, &["--record", "--run-id", "real", "--fault-replay", "veh_3@2.0"]));
    let o = finish(ch, Duration::from_secs(90));
    assert!(o.status.success(), "channel failed: {}", stderr(&o));
    let n = finish(nodes, Duration::from_secs(30));
    assert!(n.status.success(), "{}", stderr(&n));
    assert!(stderr(&n).contains("scenario of run real from writer"), "{}", stderr(&n));
    assert!(stderr(&n).contains("dropped: not tagged with this process's run secret"), "{}", stderr(&n));
    // The replayed step (a captured copy, its tag intact) was dropped by veh_3 as out
    // of order, counted, and changed nothing.
    assert!(stderr(&n).contains("out of order"), "{}", stderr(&n));
    assert_same_as_direct(&out, &reference, "a forged scenario and a replayed step");
    let t = transport(&out);
    assert!(t["forged_downlinks"].as_u64().unwrap() >= 1, "{t}");
    assert_eq!(t["tainted"], false);
    let _ = finish(forger, Duration::from_secs(60));

    // A node process with the wrong secret finds no run it may join, and says why.
    let ch = spawn(channel_cmd(182, &d.path().join("wrong"), &[]));
    std::thread::sleep(Duration::from_millis(1500));
    let o = finish(
        spawn(nodes_with_secret(182, "a-wrong-secret-for-182", &["--ids", "all", "--start-timeout", "4"])),
        Duration::from_secs(30),
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("none tagged with this process's run secret (fingerprint "), "{}", stderr(&o));
    let _ = finish(ch, Duration::from_secs(30));
    // And without any secret it says what it needs before it touches DDS.
    let mut c = v2x_on(182, &["nodes", "--ids", "all"]);
    c.env_remove("V2X_RUN_SECRET");
    let o = finish(spawn(c), Duration::from_secs(30));
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("needs its run's secret: --run-secret SECRET or V2X_RUN_SECRET"), "{}", stderr(&o));
}

#[test]
fn a_killed_node_process_is_named_and_ends_the_run() {
    if !inside_lo_netns("a_killed_node_process_is_named_and_ends_the_run") {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("lost");
    let mut args = vec!["channel", "--quiet", "--out", out.to_str().unwrap(), "--vehicles", "20", "--duration", "600"];
    args.extend(["--seed", "3"]);
    let ch = spawn(v2x_on(28, &args));
    let keep = spawn(v2x_on(28, &["nodes", "--ids", "veh_0-9,rsu_0-3", "--quiet"]));
    let mut victim = spawn(v2x_on(28, &["nodes", "--ids", "veh_10-19", "--quiet"]));
    std::thread::sleep(Duration::from_secs(3));
    victim.kill().unwrap();
    let t0 = Instant::now();
    let o = finish(ch, Duration::from_secs(60));
    assert!(t0.elapsed() < Duration::from_secs(15), "the loss ended the run promptly: {:?}", t0.elapsed());
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("nodes lost at t = ") && stderr(&o).contains(": veh_10-19 (their process"),
        "{}",
        stderr(&o)
    );
    let s = summary(&out);
    assert_eq!(s["partial"], true);
    let lost: Vec<&str> = s["lost_nodes"].as_array().unwrap().iter().map(|l| l["node"].as_str().unwrap()).collect();
    assert_eq!(lost, (10..20).map(|i| format!("veh_{i}")).collect::<Vec<_>>());
    let _ = victim.wait();
    let o = finish(keep, Duration::from_secs(30));
    assert!(o.status.success() || o.status.code() == Some(130), "the other node process left: {}", stderr(&o));
}

#[test]
fn paced_runs_can_go_on_without_lost_nodes() {
    if !inside_lo_netns("paced_runs_can_go_on_without_lost_nodes") {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("continue");
    let mut args = vec!["channel", "--quiet", "--out", out.to_str().unwrap(), "--pace", "2"];
    args.extend(["--on-node-loss", "continue", "--vehicles", "20", "--duration", "10", "--seed", "3"]);
    let ch = spawn(v2x_on(29, &args));
    let keep = spawn(v2x_on(29, &["nodes", "--ids", "veh_0-9,rsu_0-3", "--quiet"]));
    let mut victim = spawn(v2x_on(29, &["nodes", "--ids", "veh_10-14", "--quiet"]));
    let rest = spawn(v2x_on(29, &["nodes", "--ids", "veh_15-19", "--quiet"]));
    std::thread::sleep(Duration::from_millis(2500));
    victim.kill().unwrap();
    let o = finish(ch, Duration::from_secs(60));
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("veh_10-14; marked down, the run goes on"), "{}", stderr(&o));
    let s = summary(&out);
    assert_eq!(s["partial"], false);
    assert_eq!(s["simulated_s"], 10.0);
    let lost = s["lost_nodes"].as_array().unwrap();
    assert_eq!(lost.len(), 5);
    let t = lost[0]["t_s"].as_f64().unwrap();
    assert!(t > 1.0 && t < 9.0, "lost mid-run: {t}");
    let _ = victim.wait();
    for c in [keep, rest] {
        assert!(finish(c, Duration::from_secs(30)).status.success());
    }
    // At --pace max, continue is refused with a reason.
    let o = v2x_on(29, &["channel", "--on-node-loss", "continue"]).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("needs a paced run"), "{}", stderr(&o));
}

#[test]
fn sigterm_and_sighup_end_runs_like_ctrl_c() {
    if !inside_lo_netns("sigterm_and_sighup_end_runs_like_ctrl_c") {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    // The all-in-one run and the channel alone, each with SIGTERM and SIGHUP.
    for (sig, role) in [("-TERM", "run"), ("-HUP", "run"), ("-TERM", "channel")] {
        let out = d.path().join(format!("{role}{sig}"));
        let mut args = vec![role, "--quiet", "--out", out.to_str().unwrap(), "--pace", "realtime"];
        args.extend(["--vehicles", "5", "--duration", "60"]);
        let domain = 30 + u16::from(sig == "-HUP") + 2 * u16::from(role == "channel");
        let ch = spawn(v2x_on(domain, &args));
        let nodes = (role == "channel").then(|| spawn(v2x_on(domain, &["nodes", "--ids", "all", "--quiet"])));
        std::thread::sleep(Duration::from_millis(2500));
        Command::new("kill").args([sig, &ch.id().to_string()]).status().unwrap();
        let o = finish(ch, Duration::from_secs(30));
        assert_eq!(o.status.code(), Some(130), "{role} {sig}: {}", stderr(&o));
        let s = summary(&out);
        assert_eq!(s["partial"], true, "{role} {sig}");
        let reached = s["simulated_s"].as_f64().unwrap();
        assert!(reached > 0.3 && reached < 10.0, "{role} {sig}: stopped early at {reached}");
        assert!(out.join("timeseries.csv").exists());
        if let Some(n) = nodes {
            let o = finish(n, Duration::from_secs(30));
            assert!(o.status.success(), "the node process left cleanly: {}", stderr(&o));
        }
    }
}
