//! What the integration tests share: the binary, DDS commands kept inside the
//! loopback-only network namespace (`../shared/tools/lo-netns`), children that may not
//! hang a test, and a run's outputs.
//!
//! DDS domains: every test that speaks DDS takes a domain of its own (`ROS_DOMAIN_ID`,
//! [`v2x_on`]), so tests running in parallel in one namespace never see each other's
//! traffic; look for the ids in use (`grep -n "ROS_DOMAIN_ID\|v2x_on(\|domain" tests/`)
//! before picking one.

// Each test crate uses a subset of these.
#![allow(dead_code, unreachable_pub)]

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::sync::Arc;
use std::time::{Duration, Instant};
use v2x_core::config::Config;
use v2x_core::scenario::Scenario;

/// The `v2x-emu` binary under test.
pub fn bin() -> &'static str {
    env!("CARGO_BIN_EXE_v2x-emu")
}

/// A command of the binary.
pub fn command() -> Command {
    Command::new(bin())
}

/// The binary on DDS domain `domain` with `args`.
pub fn v2x_on(domain: u16, args: &[&str]) -> Command {
    let mut c = command();
    c.env("ROS_DOMAIN_ID", domain.to_string()).args(args);
    // Every process of a test's run holds the same run secret (one per domain).
    c.env("V2X_RUN_SECRET", test_secret(domain));
    c
}

/// The run secret the processes of a test on `domain` share.
pub fn test_secret(domain: u16) -> String {
    format!("v2x-test-run-secret-{domain}")
}

/// Whether python3 imports `modules` (a test's independent peer, from tests/setup.sh).
/// Without them a test says so and passes, unless `V2X_REQUIRE_INTEROP` is set (CI sets
/// it): then it fails, naming them.
pub fn python_peer(modules: &str) -> bool {
    let have = Command::new("python3").args(["-c", &format!("import {modules}")]).status().is_ok_and(|s| s.success());
    if !have {
        assert!(
            std::env::var("V2X_REQUIRE_INTEROP").is_err(),
            "V2X_REQUIRE_INTEROP is set but python3 cannot import {modules} (tests/setup.sh)"
        );
        eprintln!("skipped: python3 cannot import {modules} (tests/setup.sh installs it)");
    }
    have
}

/// A shell script in one network namespace holding only loopback (this one, inside
/// lo-netns).
pub fn netns_bash(script: &str) -> Command {
    let mut c = dds("bash");
    c.args(["-c", script]);
    c
}

/// The project's root.
pub fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The namespace wrapper, when this process is not inside one already.
pub fn lo_netns() -> Option<PathBuf> {
    if std::env::var("V2X_IN_LO_NETNS").as_deref() == Ok("1") {
        return None;
    }
    let p = root().join("../shared/tools/lo-netns");
    p.exists().then_some(p)
}

/// A command that speaks DDS: wrapped in lo-netns when we are not inside one.
pub fn dds(program: &str) -> Command {
    match lo_netns() {
        Some(wrapper) => {
            let mut c = Command::new(wrapper);
            c.arg(program);
            c
        }
        None => Command::new(program),
    }
}

/// True when this process may go on (it is inside lo-netns); otherwise it runs test
/// `name` again inside lo-netns, asserts that it passed, and returns false.
pub fn inside_lo_netns(name: &str) -> bool {
    if std::env::var("V2X_IN_LO_NETNS").as_deref() == Ok("1") {
        return true;
    }
    let wrapper = root().join("../shared/tools/lo-netns");
    assert!(
        wrapper.exists(),
        "{} is missing: DDS tests must not run outside a loopback-only namespace",
        wrapper.display()
    );
    let exe = std::env::current_exe().unwrap();
    let out =
        Command::new(wrapper).arg(exe).args([name, "--exact", "--nocapture", "--test-threads", "1"]).output().unwrap();
    assert!(
        out.status.success(),
        "{name} inside lo-netns failed:\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    print!("{}", String::from_utf8_lossy(&out.stdout));
    false
}

/// Start a child with its output captured.
pub fn spawn(mut c: Command) -> Child {
    c.stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap()
}

/// Wait for a child at most `limit`, then kill it: no test may hang.
pub fn finish(mut child: Child, limit: Duration) -> Output {
    let t0 = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if t0.elapsed() > limit {
            let _ = child.kill();
            let out = child.wait_with_output().unwrap();
            panic!(
                "process hung for {limit:?}; stdout: {}\nstderr: {}",
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            );
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().unwrap()
}

/// Assert that a process succeeded, showing what it printed if not.
pub fn ok(o: &Output, what: &str) {
    assert!(
        o.status.success(),
        "{what} failed ({}):\nstdout: {}\nstderr: {}",
        o.status,
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

/// What a process printed on stderr.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

/// A JSON file.
pub fn json(p: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))).unwrap()
}

/// A run's `summary.json`.
pub fn summary(dir: &Path) -> serde_json::Value {
    json(&dir.join("summary.json"))
}

/// A summary without what may differ between transports and runs: `wall_time_s` and
/// `transport`.
pub fn science(mut v: serde_json::Value) -> serde_json::Value {
    let o = v.as_object_mut().unwrap();
    o.remove("wall_time_s");
    o.remove("transport");
    v
}

/// A validated scenario from TOML text.
pub fn scenario(text: &str) -> Arc<Scenario> {
    Arc::new(Scenario::new(&Config::from_toml_str(text, "test").unwrap()).unwrap())
}

/// Write `text` to `dir/name`; its path.
pub fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

/// `sumo` 1.28.0 from the pinned wheel on the PATH (`.ci/run` installs it): without it a
/// test fails, naming it.
pub fn require_sumo() {
    let o = Command::new("sumo").arg("--version").output();
    let v = o.map(|o| String::from_utf8_lossy(&o.stdout).into_owned()).unwrap_or_default();
    assert!(
        v.contains("Eclipse SUMO sumo 1.28.0"),
        "SUMO 1.28.0 is needed (pip install eclipse-sumo==1.28.0; .ci/run installs it): `sumo --version` said {v:?}"
    );
}

/// `run --replay rec --out out` on the direct transport with no SUMO to be found (a
/// `sumo` that does not exist, and no PATH): a replay of a SUMO run must not need it.
/// Its stdout says whether the replay is exact.
pub fn replay_without_sumo(rec: &Path, out: &Path) -> Output {
    Command::new(bin())
        .args(["run", "--transport", "direct", "--replay"])
        .arg(rec)
        .arg("--out")
        .arg(out)
        .env("PATH", "/nonexistent")
        .env("SUMO_BINARY", "/nonexistent/sumo")
        .output()
        .unwrap()
}
