//! Hostile peers on the DDS domain (issue 10): a forged step makes a run tainted
//! (exit 4), one forged DATA_FRAG packet cannot take the host's memory, and with DDS
//! Security (SROS2 keystore) a peer without credentials reads nothing and changes
//! nothing while an enrolled one reads `/v2x/*/rx`. Run inside `lo-netns`, like every
//! DDS test.

mod common;

use common::{bin, finish, root, science, summary};
#[cfg(feature = "security")]
use std::path::{Path, PathBuf};
#[cfg(feature = "security")]
use std::process::Child;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A command on its own DDS domain (tests run in parallel).
fn on_domain(program: &str, domain: u16) -> Command {
    let mut c = Command::new(program);
    c.env("ROS_DOMAIN_ID", domain.to_string());
    for k in ["ROS_SECURITY_ENABLE", "ROS_SECURITY_KEYSTORE", "ROS_SECURITY_STRATEGY", "ROS_SECURITY_ENCLAVE_OVERRIDE"]
    {
        c.env_remove(k);
    }
    c
}

#[cfg(feature = "security")]
fn secured<'a>(c: &'a mut Command, keystore: &Path) -> &'a mut Command {
    c.env("ROS_SECURITY_ENABLE", "true").env("ROS_SECURITY_KEYSTORE", keystore).env("ROS_SECURITY_STRATEGY", "Enforce")
}

/// Without the `security` feature the security tests do not exist: say so loudly when
/// CI asked for them.
#[cfg(not(feature = "security"))]
#[test]
fn security_tests_need_the_security_feature() {
    assert!(
        std::env::var("V2X_REQUIRE_INTEROP").is_err(),
        "V2X_REQUIRE_INTEROP is set but the tests were built without `--features security`: the DDS Security tests did not run"
    );
    eprintln!("skipped: DDS Security tests (build with --features security)");
}

#[cfg(feature = "security")]
fn direct(dir: &Path, args: &[&str]) -> serde_json::Value {
    let o = Command::new(bin())
        .args(["run", "--transport", "direct", "--quiet"])
        .args(args)
        .arg("--out")
        .arg(dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    science(summary(dir))
}

/// An insider forging the channel's steps (`--fault-forge`, a step `seq + 1` sent right
/// after the real one): the node counts it and drops the step, and the run ends
/// tainted with exit 4, never exit 0 with changed numbers.
#[test]
fn a_forged_step_taints_the_run_and_exits_4() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("forged");
    let o = on_domain(bin(), 63)
        .args(["run", "--transport", "ros2", "--vehicles", "10", "--duration", "4", "--pace", "max", "--quiet"])
        .args(["--fault-forge", "veh_3@2", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(4), "{e}");
    assert!(e.contains("tainted"), "{e}");
    let s = science(summary(&out));
    assert_eq!(s["tainted"], serde_json::json!(true), "{s}");
    let t: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("transport.json")).unwrap()).unwrap();
    assert!(t["answers_to_unsent_steps"].as_u64().unwrap() + t["node_anomalies"].as_u64().unwrap() >= 1, "{t}");
    assert_eq!(t["tainted"], serde_json::json!(true), "{t}");
    // Forged traffic is logged rate-limited, not once per message.
    assert!(e.lines().count() < 50, "{} lines of stderr", e.lines().count());
}

fn rss_kb(pid: u32) -> Option<u64> {
    let s = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    s.lines().find(|l| l.starts_with("VmRSS:"))?.split_whitespace().nth(1)?.parse().ok()
}

/// Forged DATA_FRAG packets (72 bytes each, from no participant, to the discovery port)
/// claiming `sample_bytes` each, `count` of them, against a 4-vehicle run: the run ends
/// at once with exit 2, its outputs so far written and marked partial, and a message
/// that names the cause; the peak RSS seen (kB) is returned.
fn datafrag_bombed(domain: u16, sample_bytes: u64, count: u32) -> u64 {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("bombed");
    let mut run = on_domain(bin(), domain);
    run.args(["run", "--transport", "ros2", "--vehicles", "4", "--duration", "60", "--pace", "1", "--quiet", "--out"])
        .arg(&out)
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(d.path().join("bomb.log")).unwrap());
    let child = run.spawn().unwrap();
    let pid = child.id();
    std::thread::sleep(Duration::from_secs(2));
    let bomb = root().join("tests/attacks/datafrag_bomb.py");
    let st = Command::new("python3")
        .arg(bomb)
        .args(["--domain", &domain.to_string(), "--sample-bytes", &sample_bytes.to_string()])
        .args(["--count", &count.to_string()])
        .status()
        .unwrap();
    assert!(st.success());
    let mut peak = 0;
    let t0 = Instant::now();
    while let Some(kb) = rss_kb(pid) {
        peak = peak.max(kb);
        if t0.elapsed() > Duration::from_secs(10) {
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let o = finish(child, std::time::Duration::from_secs(30));
    let e = std::fs::read_to_string(d.path().join("bomb.log")).unwrap();
    let head = &e[..e.len().min(3000)];
    assert_eq!(o.status.code(), Some(2), "not a clean stop: {head}");
    assert!(e.contains("a DDS thread of this process asked for") && e.contains("forged DATA_FRAG"), "{head}");
    assert!(e.contains("outputs gathered so far written, marked partial"), "{head}");
    assert!(e.lines().count() < 20, "{head}");
    let s = summary(&out);
    assert_eq!(s["partial"], serde_json::json!(true), "{s}");
    assert!(s["simulated_s"].as_f64().unwrap() > 0.5, "{s}");
    for f in ["timeseries.csv", "nodes.csv", "transport.json", "external_inputs.jsonl"] {
        assert!(out.join(f).exists(), "{f} missing");
    }
    peak
}

/// One DATA_FRAG claiming a 3.75 GB sample: refused (over the run's bound), and the run
/// stops cleanly without ever holding more than a few hundred MB.
#[test]
fn one_forged_data_frag_packet_ends_the_run_cleanly_with_its_outputs() {
    let peak = datafrag_bombed(120, 3_750_000_000, 1);
    assert!(peak < 512 * 1024, "peak RSS {peak} kB");
}

/// Ten claiming 200 MB each (under the run's bound one by one, 2 GB together): the first
/// is over the largest sample a DDS thread gets (64 MB), and nothing adds up.
#[test]
fn forged_data_frag_claims_do_not_add_up() {
    let peak = datafrag_bombed(121, 200_000_000, 10);
    assert!(peak < 256 * 1024, "peak RSS {peak} kB");
}

/// A keystore of examples/sros2-keystore.sh in `dir` with `enclaves` (ENCLAVE[=ROLE]).
#[cfg(feature = "security")]
fn keystore_with(dir: &Path, enclaves: &[&str]) -> PathBuf {
    let ks = dir.join("keystore");
    let o =
        Command::new("bash").arg(root().join("examples/sros2-keystore.sh")).arg(&ks).args(enclaves).output().unwrap();
    assert!(o.status.success(), "keystore: {}", String::from_utf8_lossy(&o.stderr));
    ks
}

#[cfg(feature = "security")]
fn keystore(dir: &Path) -> PathBuf {
    keystore_with(dir, &["/v2x_emu", "/observer"])
}

#[cfg(feature = "security")]
fn echo(domain: u16, keystore: Option<&Path>, args: &[&str]) -> Child {
    let mut c = on_domain(bin(), domain);
    if let Some(ks) = keystore {
        secured(&mut c, ks);
    }
    c.args(["echo", "/v2x/veh_0/rx"]).args(args).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap()
}

/// With DDS Security on (the keystore of examples/sros2-keystore.sh, Enforce): the run
/// gives the direct transport's results, an enrolled `v2x-emu echo` reads
/// `/v2x/veh_0/rx`, and one without credentials reads nothing.
#[cfg(feature = "security")]
#[test]
fn with_security_only_enrolled_peers_read_and_results_are_unchanged() {
    let d = tempfile::tempdir().unwrap();
    let ks = keystore(d.path());
    let domain = 60;
    let args = ["--vehicles", "10", "--duration", "10", "--seed", "3"];
    let mut run = on_domain(bin(), domain);
    let log = d.path().join("run.log");
    secured(&mut run, &ks)
        .args(["run", "--transport", "ros2", "--pace", "1.5", "--quiet"])
        .args(args)
        .arg("--out")
        .arg(d.path().join("secure"))
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(&log).unwrap());
    let run = run.spawn().unwrap();
    std::thread::sleep(Duration::from_millis(500));
    let enrolled = echo(domain, Some(&ks), &["--count", "3", "--timeout", "15", "--enclave", "/observer"]);
    let outsider = echo(domain, None, &["--timeout", "6"]);
    let (enrolled, outsider) =
        (finish(enrolled, std::time::Duration::from_secs(30)), finish(outsider, std::time::Duration::from_secs(30)));
    let r = finish(run, std::time::Duration::from_secs(60));
    let re = std::fs::read_to_string(&log).unwrap();
    assert!(r.status.success(), "{re}");
    // The outsider's packets are not logged one line each (RustDDS's message receiver
    // is off by default).
    let per_packet = re.lines().filter(|l| l.contains("message_receiver")).count();
    assert_eq!(per_packet, 0, "{re}");
    assert!(re.contains("DDS Security on: enclave /v2x_emu"), "{re}");
    let ee = String::from_utf8_lossy(&enrolled.stderr);
    assert!(ee.contains("echo: 3 messages on /v2x/veh_0/rx"), "enrolled: {ee}");
    let eo = String::from_utf8_lossy(&enrolled.stdout);
    assert!(eo.contains("rx_power_dbm") || eo.contains("sinr_db"), "enrolled stdout: {}", &eo[..eo.len().min(500)]);
    let oe = String::from_utf8_lossy(&outsider.stderr);
    assert!(oe.contains("echo: 0 messages on /v2x/veh_0/rx"), "outsider: {oe}");
    assert_eq!(science(summary(&d.path().join("secure"))), direct(&d.path().join("direct"), &args));
}

/// An independent DDS (Cyclone, no credentials) against a secured run: it reads no
/// topic, learns no node, and its forged uplinks never reach the channel; the results
/// equal the direct transport's.
#[cfg(feature = "security")]
#[test]
fn with_security_an_unenrolled_cyclone_peer_reads_nothing_and_changes_nothing() {
    if !common::python_peer("cyclonedds") {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let ks = keystore(d.path());
    let o = on_domain("python3", 61)
        .arg(root().join("tests/interop/cyclone_peer.py"))
        // 10 vehicles and 4 RSUs, as the enrolled test: at 24 nodes on one secured
        // participant RustDDS 0.15.1 deadlocked in its start-up in CI (docs/security.md).
        .args(["--bin", bin(), "--attack", "--vehicles", "10", "--duration", "6", "--secured-run"])
        .arg(&ks)
        .arg("--out")
        .arg(d.path().join("peer"))
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success() && text.contains(" 0 failed"), "{text}\n{}", String::from_utf8_lossy(&o.stderr));
}

/// With DDS Security and an enclave per role (examples/sros2-keystore.sh
/// ENCLAVE=ROLE): a split run with the channel's and the nodes' enclaves gives the
/// direct transport's results, and a process holding only the nodes' credentials
/// cannot pass for the channel: DDS Security refuses it the channel's writers.
#[cfg(feature = "security")]
#[test]
fn with_security_only_the_channel_enclave_may_write_the_channel_topics() {
    let d = tempfile::tempdir().unwrap();
    let ks = keystore_with(d.path(), &["/v2x_channel=channel", "/v2x_nodes=nodes"]);
    let domain = 62;
    let args = ["--vehicles", "6", "--duration", "4", "--seed", "2"];
    let proc = |role_args: &[&str]| {
        let mut c = on_domain(bin(), domain);
        secured(&mut c, &ks).env("V2X_RUN_SECRET", "hostile-test-secret-62");
        c.args(role_args).stdout(Stdio::null()).stderr(Stdio::piped());
        c.spawn().unwrap()
    };
    let out = d.path().join("split");
    let mut ch_args = vec!["channel", "--enclave", "/v2x_channel", "--quiet", "--out", out.to_str().unwrap()];
    ch_args.extend(args);
    let forger_args = ["channel", "--enclave", "/v2x_nodes", "--quiet", "--vehicles", "6", "--start-timeout", "5"];
    let forger = proc(&forger_args);
    let ch = proc(&ch_args);
    std::thread::sleep(Duration::from_millis(500));
    let nodes = proc(&["nodes", "--enclave", "/v2x_nodes", "--ids", "all"]);
    let f = finish(forger, std::time::Duration::from_secs(60));
    let fe = String::from_utf8_lossy(&f.stderr);
    assert_eq!(f.status.code(), Some(2), "{fe}");
    assert!(fe.contains("not allowed by security"), "{fe}");
    let c = finish(ch, std::time::Duration::from_secs(90));
    assert!(c.status.success(), "{}", String::from_utf8_lossy(&c.stderr));
    let n = finish(nodes, std::time::Duration::from_secs(30));
    assert!(n.status.success(), "{}", String::from_utf8_lossy(&n.stderr));
    assert_eq!(science(summary(&out)), direct(&d.path().join("direct"), &args));
}
