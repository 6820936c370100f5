//! The record of a run's external inputs and its exact replay.
//!
//! Every run writes `scenario.toml` (the complete configuration it ran) and
//! `external_inputs.jsonl`: one JSON object per line for every input an external
//! vehicle's stack gave (each pose sample applied and each payload), with the node and
//! the simulated instant at which it took effect, then an end line with the instant
//! the run ended at. Feeding those inputs to the same machines at the same instants on
//! the direct transport (`v2x-emu run --transport direct --replay DIR`) reproduces the
//! run: every CSV byte for byte, and `summary.json` in every field but `transport` and
//! `wall_time_s` (architecture.md: the two fields that differ between transports).
//!
//! ```text
//! {"t_ns":0,"node":"ego","pose":{"x_m":-120.0,"y_m":2.5,"vx_mps":8.0,"vy_mps":0.0}}
//! {"t_ns":40000000,"node":"ego","payload":{"hex":"68656c6c6f","air_bytes":5}}
//! {"t_ns":50000000,"node":"ego","refused":{"reason":"pose_writer","samples":3}}
//! {"end":{"t_ns":20000000000,"partial":false,"inputs":3}}
//! ```
//!
//! A `refused` line says how many samples of the stack the emulator refused since the
//! previous poll instant, for one reason (`v2x_core::protocol::Refusal`): a second
//! writer, another frame, a stamp going back, an implausible or malformed pose, a bad
//! payload, a full queue. A replay counts them again, so its `summary.json` says what
//! the live run refused.
//!
//! A record is untrusted input: every line is checked (node, instant, numbers, sizes)
//! and an error names the line and the field.

use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::Path;
use v2x_core::config::Config;
use v2x_core::direct::Recorded;
use v2x_core::protocol::{ExternalInput, NodeId, Refusal};
use v2x_core::scenario::Scenario;
use v2x_core::time::SimTime;

/// The record file in a run's output directory.
pub const RECORD_FILE: &str = "external_inputs.jsonl";
/// The complete configuration in a run's output directory.
pub const SCENARIO_FILE: &str = "scenario.toml";
/// The outputs a replay must reproduce exactly, besides `summary.json`.
pub const EXACT_FILES: [&str; 5] = ["delay_cdf.csv", "prr_distance.csv", "nodes.csv", "timeseries.csv", RECORD_FILE];
/// The `summary.json` fields that differ between transports by definition.
pub const TRANSPORT_FIELDS: [&str; 2] = ["transport", "wall_time_s"];

/// Why a record cannot be replayed.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// A file is missing or unreadable.
    #[error("{path}: {why}")]
    Io {
        /// The file.
        path: String,
        /// Why.
        why: String,
    },
    /// The scenario file is not a valid scenario.
    #[error("{path}: {why}")]
    Scenario {
        /// The file.
        path: String,
        /// Why.
        why: String,
    },
    /// A line of the record is wrong.
    #[error("{path} line {line}: {why}")]
    Line {
        /// The file.
        path: String,
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        why: String,
    },
    /// The record cannot be replayed as a whole.
    #[error("{path}: {why}")]
    Record {
        /// The file.
        path: String,
        /// Why.
        why: String,
    },
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PoseRec {
    x_m: f64,
    y_m: f64,
    vx_mps: f64,
    vy_mps: f64,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PayloadRec {
    hex: String,
    air_bytes: u32,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RefusedRec {
    reason: String,
    samples: u32,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct EndRec {
    t_ns: u64,
    partial: bool,
    inputs: u64,
}

#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Line {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    t_ns: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    node: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pose: Option<PoseRec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    payload: Option<PayloadRec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    refused: Option<RefusedRec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    end: Option<EndRec>,
}

/// Lower-case hex of bytes.
pub fn to_hex(bytes: &[u8]) -> String {
    let mut s = String::with_capacity(bytes.len() * 2);
    for b in bytes {
        let _ = write!(s, "{b:02x}");
    }
    s
}

/// Bytes of a hex string (even length, 0-9a-fA-F).
pub fn from_hex(s: &str) -> Option<Vec<u8>> {
    if s.len() % 2 != 0 {
        return None;
    }
    let digit = |c: u8| (c as char).to_digit(16).map(|d| d as u8);
    s.as_bytes().chunks(2).map(|p| Some(digit(p[0])? << 4 | digit(p[1])?)).collect()
}

/// The text of `external_inputs.jsonl` for a run's inputs that ended at `end`.
pub fn render(sc: &Scenario, inputs: &[(NodeId, SimTime, ExternalInput)], end: SimTime, partial: bool) -> String {
    let mut out = String::new();
    for (node, t, input) in inputs {
        let mut l = Line { t_ns: Some(t.as_nanos()), node: Some(sc.node_name(*node)), ..Line::default() };
        match input {
            &ExternalInput::Pose { x_m, y_m, vx_mps, vy_mps } => l.pose = Some(PoseRec { x_m, y_m, vx_mps, vy_mps }),
            ExternalInput::Payload { data, air_bytes } => {
                l.payload = Some(PayloadRec { hex: to_hex(data), air_bytes: *air_bytes });
            }
            &ExternalInput::Refused { reason, samples } => {
                l.refused = Some(RefusedRec { reason: reason.name().into(), samples });
            }
        }
        out += &serde_json::to_string(&l).expect("a record line serialises");
        out.push('\n');
    }
    let end =
        Line { end: Some(EndRec { t_ns: end.as_nanos(), partial, inputs: inputs.len() as u64 }), ..Line::default() };
    out += &serde_json::to_string(&end).expect("a record line serialises");
    out.push('\n');
    out
}

/// The texts of `scenario.toml` and `external_inputs.jsonl`.
pub fn render_files(
    sc: &Scenario,
    inputs: &[(NodeId, SimTime, ExternalInput)],
    end: SimTime,
    partial: bool,
) -> Result<(String, String), RecordError> {
    let mut config = sc.config().clone();
    if let Some(t) = sc.trace.as_ref().filter(|_| config.vehicles.trace.sha256.is_empty()) {
        // A live trace's digest is known once its source has closed.
        config.vehicles.trace.sha256 = t.tally().sha256;
    }
    let toml = toml::to_string_pretty(&config).map_err(|e| RecordError::Scenario {
        path: SCENARIO_FILE.into(),
        why: format!("serialising the scenario: {e}"),
    })?;
    let head = format!(
        "# The complete scenario of this run (v2x-emu {}); `v2x-emu run --transport direct --replay DIR`\n# replays it with the inputs in {RECORD_FILE}.\n",
        env!("CARGO_PKG_VERSION")
    );
    Ok((head + &toml, render(sc, inputs, end, partial)))
}

/// A recorded run, ready to replay.
#[derive(Debug, Clone)]
pub struct Replay {
    /// The scenario it ran.
    pub config: Config,
    /// Its inputs, and where it ended.
    pub run: Recorded,
}

/// Load `DIR/scenario.toml` and `DIR/external_inputs.jsonl`, checking every line.
pub fn load(dir: &Path) -> Result<Replay, RecordError> {
    let sc_path = dir.join(SCENARIO_FILE);
    let p = sc_path.display().to_string();
    if !sc_path.exists() {
        return Err(RecordError::Io {
            path: p,
            why: "no such file: DIR must be the --out directory of a run (it writes scenario.toml and external_inputs.jsonl)".into(),
        });
    }
    let config = crate::files::config_from_file(&sc_path)
        .map_err(|e| RecordError::Scenario { path: p.clone(), why: e.to_string() })?;
    let sc = Scenario::new(&config).map_err(|e| RecordError::Scenario { path: p, why: e.to_string() })?;
    let rec_path = dir.join(RECORD_FILE);
    let path = rec_path.display().to_string();
    // Nothing larger than a faithful record of this scenario can be one: refused before
    // it is read, so a padded file costs no memory.
    let bound = max_record_bytes(&sc);
    let size =
        std::fs::metadata(&rec_path).map_err(|e| RecordError::Io { path: path.clone(), why: e.to_string() })?.len();
    if size > bound {
        return Err(RecordError::Record {
            path,
            why: format!(
                "{size} bytes, more than a record of this scenario can hold ({bound} bytes: a pose per poll instant and external.max_queued_payloads payloads of external.max_payload_bytes per vehicle)"
            ),
        });
    }
    let text =
        std::fs::read_to_string(&rec_path).map_err(|e| RecordError::Io { path: path.clone(), why: e.to_string() })?;
    let (inputs, end, partial) = parse(&sc, &text).map_err(|(line, why)| match line {
        Some(line) => RecordError::Line { path: path.clone(), line, why },
        None => RecordError::Record { path: path.clone(), why },
    })?;
    Ok(Replay { config, run: Recorded { inputs, end, partial } })
}

type Parsed = (Vec<(NodeId, SimTime, ExternalInput)>, SimTime, bool);

/// The largest record a run of `sc` can write [bytes]: per external vehicle and poll
/// instant, a pose line, `max_queued_payloads` payload lines of `max_payload_bytes`
/// (hex) and a refused line per reason, each with room for its keys and numbers, plus
/// the end line.
pub fn max_record_bytes(sc: &Scenario) -> u64 {
    const LINE_BYTES: u64 = 512;
    let externals = u64::from(sc.vehicles - sc.emulated);
    let polls = sc.end.as_nanos() / sc.external.poll.as_nanos().max(1) + 2;
    let payload_line = LINE_BYTES + 2 * u64::from(sc.external.max_payload_bytes);
    let refused_lines = Refusal::ALL.len() as u64 * LINE_BYTES;
    let per_poll = LINE_BYTES + refused_lines + sc.external.max_queued_payloads as u64 * payload_line;
    externals.saturating_mul(polls).saturating_mul(per_poll).saturating_add(4 * LINE_BYTES)
}

/// Parse a record against its scenario; errors carry the 1-based line (None: the
/// record as a whole).
pub fn parse(sc: &Scenario, text: &str) -> Result<Parsed, (Option<usize>, String)> {
    let mut inputs = Vec::new();
    let mut end: Option<(SimTime, bool)> = None;
    let mut last = SimTime::ZERO;
    let poll = sc.external.poll.as_nanos().max(1);
    let mut posed = vec![false; (sc.vehicles - sc.emulated) as usize];
    for (i, raw) in text.lines().enumerate() {
        let n = i + 1;
        let err = |why: String| (Some(n), why);
        if raw.trim().is_empty() {
            continue;
        }
        if end.is_some() {
            return Err(err("a line after the end line".into()));
        }
        let l: Line = serde_json::from_str(raw).map_err(|e| err(format!("not a record line: {e}")))?;
        if let Some(e) = l.end {
            if l.t_ns.is_some() || l.node.is_some() || l.pose.is_some() || l.payload.is_some() || l.refused.is_some() {
                return Err(err("the end line holds `end` alone".into()));
            }
            if e.inputs != inputs.len() as u64 {
                return Err(err(format!(
                    "end.inputs = {} but the record holds {} inputs (truncated?)",
                    e.inputs,
                    inputs.len()
                )));
            }
            let t = SimTime(e.t_ns);
            if t > sc.end || t < last {
                return Err(err(format!(
                    "end.t_ns = {}: allowed range is [{}, {}] (the last input's instant to the scenario's end)",
                    e.t_ns,
                    last.as_nanos(),
                    sc.end.as_nanos()
                )));
            }
            if !e.partial && t != sc.end {
                return Err(err(format!(
                    "end.t_ns = {} of a complete run must be the scenario's end, {}",
                    e.t_ns,
                    sc.end.as_nanos()
                )));
            }
            end = Some((t, e.partial));
            continue;
        }
        let t_ns = l.t_ns.ok_or_else(|| err("missing field `t_ns`".into()))?;
        let name = l.node.ok_or_else(|| err("missing field `node`".into()))?;
        let node = sc.node_id(&name).ok_or_else(|| err(format!("node = {name:?}: no such node in the scenario")))?;
        if !sc.is_external(node) {
            return Err(err(format!("node = {name:?}: not an external vehicle ([[vehicles.external]])")));
        }
        let t = SimTime(t_ns);
        if t < last {
            return Err(err(format!(
                "t_ns = {t_ns}: before the previous line's {} (the record is in time order)",
                last.as_nanos()
            )));
        }
        if t >= sc.end {
            return Err(err(format!("t_ns = {t_ns}: at or after the scenario's end, {}", sc.end.as_nanos())));
        }
        if t_ns % poll != 0 {
            return Err(err(format!(
                "t_ns = {t_ns}: inputs take effect at multiples of external.poll_interval_ms ({poll} ns)"
            )));
        }
        let k = (node - sc.emulated) as usize;
        let input = match (l.pose, l.payload, l.refused) {
            (None, None, Some(r)) => {
                if t_ns == 0 {
                    return Err(err(
                        "refused samples at t_ns = 0: they are counted from the first poll instant on".into()
                    ));
                }
                let reason = Refusal::from_name(&r.reason).ok_or_else(|| {
                    let names: Vec<&str> = Refusal::ALL.iter().map(|r| r.name()).collect();
                    err(format!("refused.reason = {:?}: one of {}", r.reason, names.join(", ")))
                })?;
                if r.samples == 0 {
                    return Err(err("refused.samples = 0: allowed range is [1, 4294967295]".into()));
                }
                ExternalInput::Refused { reason, samples: r.samples }
            }
            (Some(p), None, None) => {
                for (f, v) in
                    [("pose.x_m", p.x_m), ("pose.y_m", p.y_m), ("pose.vx_mps", p.vx_mps), ("pose.vy_mps", p.vy_mps)]
                {
                    if !v.is_finite() || v.abs() > 1e7 {
                        return Err(err(format!("{f} = {v}: allowed range is [-1e7, 1e7]")));
                    }
                }
                posed[k] = true;
                ExternalInput::Pose { x_m: p.x_m, y_m: p.y_m, vx_mps: p.vx_mps, vy_mps: p.vy_mps }
            }
            (None, Some(p), None) => {
                if t_ns == 0 {
                    return Err(err(
                        "a payload at t_ns = 0: payloads take effect from the first poll instant on".into()
                    ));
                }
                let data = from_hex(&p.hex).ok_or_else(|| err("payload.hex: not an even-length hex string".into()))?;
                if data.is_empty() || data.len() > sc.external.max_payload_bytes as usize {
                    return Err(err(format!(
                        "payload of {} bytes: allowed range is [1, {}] (external.max_payload_bytes)",
                        data.len(),
                        sc.external.max_payload_bytes
                    )));
                }
                if (p.air_bytes as usize) < data.len() || p.air_bytes > v2x_core::config::MAX_AIR_BYTES {
                    return Err(err(format!(
                        "payload.air_bytes = {}: allowed range is [{}, 65535] (at least the data's size)",
                        p.air_bytes,
                        data.len()
                    )));
                }
                ExternalInput::Payload { data: data.into(), air_bytes: p.air_bytes }
            }
            _ => return Err(err("an input line holds exactly one of `pose`, `payload` and `refused`".into())),
        };
        if !posed[k] {
            return Err(err(format!("node = {name:?}: an input before its first pose (at t_ns = 0)")));
        }
        if t_ns == 0 && inputs.iter().any(|(m, t0, _): &(NodeId, SimTime, _)| *m == node && t0.as_nanos() == 0) {
            return Err(err(format!("node = {name:?}: a second pose at t_ns = 0")));
        }
        if !inputs.iter().any(|(m, _, _): &(NodeId, SimTime, _)| *m == node) && t_ns != 0 {
            return Err(err(format!("node = {name:?}: its first pose must be at t_ns = 0")));
        }
        last = t;
        inputs.push((node, t, input));
    }
    let (end, partial) = end.ok_or((None, "no end line: the record is incomplete".to_string()))?;
    for (k, p) in posed.iter().enumerate() {
        if !p {
            let name = sc.node_name(sc.emulated + k as NodeId);
            return Err((None, format!("external vehicle {name} has no pose at t_ns = 0")));
        }
    }
    Ok((inputs, end, partial))
}

/// Compare a replay's outputs in `new` with the recorded run's in `old`: the
/// differences, each naming the file (and the field of `summary.json`); empty when the
/// replay is exact.
pub fn compare(old: &Path, new: &Path) -> Vec<String> {
    let mut diffs = Vec::new();
    let strip = |p: &Path| -> Result<serde_json::Value, String> {
        let text = std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))?;
        let mut v: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", p.display()))?;
        if let Some(o) = v.as_object_mut() {
            for f in TRANSPORT_FIELDS {
                o.remove(f);
            }
        }
        Ok(v)
    };
    match (strip(&old.join("summary.json")), strip(&new.join("summary.json"))) {
        (Ok(a), Ok(b)) => {
            if let (Some(a), Some(b)) = (a.as_object(), b.as_object()) {
                for (k, va) in a {
                    if b.get(k) != Some(va) {
                        diffs.push(format!(
                            "summary.json: `{k}` is {} in the record, {} in the replay",
                            va,
                            b.get(k).map_or("absent".into(), std::string::ToString::to_string)
                        ));
                    }
                }
                for k in b.keys().filter(|k| !a.contains_key(*k)) {
                    diffs.push(format!("summary.json: `{k}` only in the replay"));
                }
            }
        }
        (Err(e), _) | (_, Err(e)) => diffs.push(e),
    }
    for f in EXACT_FILES {
        match (std::fs::read(old.join(f)), std::fs::read(new.join(f))) {
            (Ok(a), Ok(b)) if a == b => {}
            (Ok(a), Ok(b)) => {
                let line = a.split(|&c| c == b'\n').zip(b.split(|&c| c == b'\n')).position(|(x, y)| x != y);
                diffs.push(format!(
                    "{f}: differs{}",
                    line.map_or_else(|| " in length".into(), |l| format!(" from line {}", l + 1))
                ));
            }
            (Err(e), _) => diffs.push(format!("{}: {e}", old.join(f).display())),
            (_, Err(e)) => diffs.push(format!("{}: {e}", new.join(f).display())),
        }
    }
    diffs
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scenario() -> Scenario {
        let text = r#"
duration_s = 2.0
[vehicles]
count = 2
[[vehicles.external]]
id = "ego"
"#;
        let c = Config::from_toml_str(text, "test").unwrap();
        Scenario::new(&c).unwrap()
    }

    #[test]
    fn hex_round_trip() {
        let b = [0u8, 1, 0xab, 0xff];
        assert_eq!(to_hex(&b), "0001abff");
        assert_eq!(from_hex("0001ABff").unwrap(), b);
        assert!(from_hex("abc").is_none());
        assert!(from_hex("zz").is_none());
    }

    #[test]
    fn render_parse_round_trip() {
        let sc = scenario();
        let ego = sc.node_id("ego").unwrap();
        let inputs = vec![
            (ego, SimTime::ZERO, ExternalInput::Pose { x_m: 0.1 + 0.2, y_m: -3.0, vx_mps: 1e-9, vy_mps: 7.25 }),
            (ego, SimTime(10_000_000), ExternalInput::Payload { data: vec![1, 2, 3].into(), air_bytes: 300 }),
            (ego, SimTime(20_000_000), ExternalInput::Refused { reason: Refusal::PoseWriter, samples: 12 }),
            (ego, SimTime(20_000_000), ExternalInput::Refused { reason: Refusal::PayloadOverflow, samples: 1 }),
        ];
        let text = render(&sc, &inputs, sc.end, false);
        let (back, end, partial) = parse(&sc, &text).unwrap();
        assert_eq!(back, inputs);
        assert_eq!((end, partial), (sc.end, false));
    }

    #[test]
    fn bad_lines_are_named() {
        let sc = scenario();
        let pose = r#"{"t_ns":0,"node":"ego","pose":{"x_m":0.0,"y_m":0.0,"vx_mps":0.0,"vy_mps":0.0}}"#;
        let end = r#"{"end":{"t_ns":2000000000,"partial":false,"inputs":1}}"#;
        let case = |lines: &[&str]| parse(&sc, &lines.join("\n")).unwrap_err();
        assert!(case(&[pose]).1.contains("no end line"));
        let e = case(&[r#"{"t_ns":0,"node":"veh_0","pose":{"x_m":0.0,"y_m":0.0,"vx_mps":0.0,"vy_mps":0.0}}"#, end]);
        assert_eq!(e.0, Some(1));
        assert!(e.1.contains("not an external vehicle"), "{}", e.1);
        let e = case(&[r#"{"t_ns":0,"node":"nobody","pose":{"x_m":0.0,"y_m":0.0,"vx_mps":0.0,"vy_mps":0.0}}"#, end]);
        assert!(e.1.contains("no such node"), "{}", e.1);
        let e = case(&[pose, r#"{"t_ns":10000000,"node":"ego","refused":{"reason":"too_late","samples":1}}"#, end]);
        assert!(e.1.contains("refused.reason") && e.1.contains("pose_writer"), "{}", e.1);
        let e = case(&[pose, r#"{"t_ns":10000000,"node":"ego","refused":{"reason":"pose_frame","samples":0}}"#, end]);
        assert!(e.1.contains("refused.samples"), "{}", e.1);
        let e = case(&[pose, r#"{"t_ns":0,"node":"ego","refused":{"reason":"pose_frame","samples":2}}"#, end]);
        assert!(e.1.contains("t_ns = 0"), "{}", e.1);
        let e = case(&[pose, r#"{"t_ns":15000000,"node":"ego","payload":{"hex":"00","air_bytes":1}}"#, end]);
        assert_eq!(e.0, Some(2));
        assert!(e.1.contains("multiples of external.poll_interval_ms"), "{}", e.1);
        let e = case(&[pose, r#"{"t_ns":10000000,"node":"ego","payload":{"hex":"0","air_bytes":1}}"#, end]);
        assert!(e.1.contains("payload.hex"), "{}", e.1);
        let e = case(&[
            pose,
            r#"{"t_ns":10000000,"node":"ego","pose":{"x_m":1e400,"y_m":0.0,"vx_mps":0.0,"vy_mps":0.0}}"#,
            end,
        ]);
        assert!(e.1.contains("not a record line") || e.1.contains("x_m"), "{}", e.1);
        let e = case(&[pose, r#"{"end":{"t_ns":2000000000,"partial":false,"inputs":5}}"#]);
        assert!(e.1.contains("truncated"), "{}", e.1);
        let e =
            case(&[r#"{"t_ns":10000000,"node":"ego","pose":{"x_m":0.0,"y_m":0.0,"vx_mps":0.0,"vy_mps":0.0}}"#, end]);
        assert!(e.1.contains("first pose"), "{}", e.1);
        let e = case(&[r#"{"end":{"t_ns":2000000000,"partial":false,"inputs":0}}"#]);
        assert!(e.1.contains("no pose at t_ns = 0"), "{}", e.1);
        let e = case(&[pose, r#"{"t_ns":10000000,"node":"ego","bogus":1}"#, end]);
        assert!(e.1.contains("unknown field"), "{}", e.1);
    }
}
