//! Golden outputs: seven shipped scenarios, each 15 s, give the same bytes as the build
//! they were recorded with, on both transports. This is the proof that a change which
//! must not alter the model did not: `summary.json` (but `wall_time_s` and `transport`),
//! the four CSVs and `scenario.toml` byte for byte, and one recording's MCAP.
//!
//! The digests live in `tests/golden/digests.txt`. A change that alters the model on
//! purpose re-records them with `V2X_GOLDEN_UPDATE=1 cargo test --release --test golden`
//! and says in its note which presets moved.

mod common;

use common::dds;
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The scenarios: a name and the `run` arguments that select it.
const SCENARIOS: &[(&str, &[&str])] = &[
    ("paper-250m", &["--preset", "paper-250m"]),
    ("paper-1000m", &["--preset", "paper-1000m"]),
    ("baseline", &["--preset", "baseline"]),
    ("cv2x-sps", &["--preset", "cv2x-sps"]),
    ("hidden-terminal-stress", &["--preset", "hidden-terminal-stress"]),
    ("first-version", &["--preset", "first-version"]),
    ("paper-500m-dcc-reactive", &["--preset", "paper-500m", "--rate-policy", "dcc-reactive"]),
];

/// The scenario whose recording is pinned too.
const RECORDED: &str = "paper-250m";

const FILES: &[&str] = &["delay_cdf.csv", "prr_distance.csv", "nodes.csv", "timeseries.csv", "scenario.toml"];

fn digests_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/digests.txt")
}

fn sha256(bytes: &[u8]) -> String {
    Sha256::digest(bytes).iter().map(|b| format!("{b:02x}")).collect()
}

/// Run every scenario on `transport` and return "scenario/file" → digest.
fn digests(transport: &str, domain0: u16) -> BTreeMap<String, String> {
    let bin = env!("CARGO_BIN_EXE_v2x-emu");
    let dir = tempfile::tempdir().unwrap();
    let mut out = BTreeMap::new();
    for (k, (name, args)) in SCENARIOS.iter().enumerate() {
        let d = dir.path().join(name);
        let mut c = if transport == "ros2" { dds(bin) } else { Command::new(bin) };
        c.env("ROS_DOMAIN_ID", (domain0 + k as u16).to_string());
        c.args(["run", "--transport", transport, "--seed", "1", "--duration", "15", "--quiet"]).args(*args);
        c.arg("--out").arg(&d);
        if *name == RECORDED {
            c.arg("--record");
        }
        let o = c.output().unwrap();
        assert!(o.status.success(), "{name} on {transport}: {}", String::from_utf8_lossy(&o.stderr));
        for f in FILES {
            let bytes = std::fs::read(d.join(f)).unwrap_or_else(|e| panic!("{name}/{f}: {e}"));
            out.insert(format!("{name}/{f}"), sha256(&bytes));
        }
        let summary = std::fs::read_to_string(d.join("summary.json")).unwrap();
        let kept: String = summary
            .lines()
            .filter(|l| !l.contains("\"wall_time_s\"") && !l.contains("\"transport\""))
            .map(|l| format!("{l}\n"))
            .collect();
        out.insert(format!("{name}/summary.json"), sha256(kept.as_bytes()));
        if *name == RECORDED {
            let mcap = std::fs::read(d.join("bag/v2x_0.mcap")).unwrap();
            out.insert(format!("{name}/bag/v2x_0.mcap"), sha256(&mcap));
        }
    }
    out
}

fn stored() -> BTreeMap<String, String> {
    let text = std::fs::read_to_string(digests_path()).unwrap();
    text.lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| {
            let (k, v) = l.split_once(' ').expect("`scenario/file digest` per line");
            (k.to_string(), v.trim().to_string())
        })
        .collect()
}

fn check(transport: &str, domain0: u16) {
    let got = digests(transport, domain0);
    if std::env::var("V2X_GOLDEN_UPDATE").as_deref() == Ok("1") && transport == "direct" {
        let mut text = String::from("# sha256 of each output: run --seed 1 --duration 15 (tests/golden.rs)\n");
        for (k, v) in &got {
            text.push_str(&format!("{k} {v}\n"));
        }
        std::fs::write(digests_path(), text).unwrap();
        return;
    }
    let want = stored();
    let differ: Vec<String> = want
        .iter()
        .filter(|(k, v)| got.get(*k) != Some(v))
        .map(|(k, v)| format!("{k}: stored {v}, now {}", got.get(k).map_or("missing", String::as_str)))
        .collect();
    assert!(differ.is_empty(), "{transport}: outputs changed:\n{}", differ.join("\n"));
    assert_eq!(got.len(), want.len(), "{transport}: the set of outputs changed");
}

#[test]
fn direct_outputs_are_the_recorded_bytes() {
    check("direct", 180);
}

#[test]
fn ros2_outputs_are_the_recorded_bytes() {
    check("ros2", 180);
}
