//! SUMO floating car data (`sumo --fcd-output`): `<fcd-export>` holding one
//! `<timestep time="…">` per step, each holding one `<vehicle id x y angle speed …/>` per
//! vehicle on the roads (other attributes and elements are ignored; persons and
//! containers too).
//!
//! Read twice, as a stream: the first pass indexes the trace (its vehicles and when they
//! are present, the extent, the SHA-256 of the file) and checks it whole, so a malformed
//! file fails before the run; the second streams the steps as the run needs them. Memory
//! is the index (one entry per vehicle) and the steps the run holds, never the file.

use quick_xml::events::{BytesStart, Event};
use sha2::{Digest, Sha256};
use std::collections::HashMap;
use std::io::{BufRead, BufReader, Read};
use std::path::Path;
use v2x_core::protocol::NodeId;
use v2x_core::time::SimTime;
use v2x_core::trace::{StepSource, TraceIndex, TraceRequest, TraceSample, TraceStep, TraceVehicle};

/// Largest trace read [bytes] (64 GiB: a day of a city's traffic).
pub const MAX_TRACE_BYTES: u64 = 64 << 30;

/// What is wrong with a trace: the file, where, and what.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}: {what}")]
pub struct FcdError {
    /// The file.
    pub file: String,
    /// What is wrong, and where (byte offset or trace instant).
    pub what: String,
}

/// One `<vehicle>` of a step.
struct Raw {
    id: String,
    x_m: f64,
    y_m: f64,
    angle_deg: f64,
    speed_mps: f64,
}

/// The XML events of an FCD file: steps with their vehicles.
struct Parser {
    file: String,
    xml: quick_xml::Reader<BufReader<Box<dyn Read + Send>>>,
    buf: Vec<u8>,
    /// Inside `<fcd-export>`.
    root: bool,
    done: bool,
}

/// A decimal time in seconds ("20.10", "3", "1e2") as nanoseconds, exactly for up to 9
/// decimals.
pub fn parse_time_ns(s: &str) -> Option<i128> {
    let s = s.trim();
    if s.contains(['e', 'E']) {
        let v: f64 = s.parse().ok()?;
        return v.is_finite().then(|| (v * 1e9).round() as i128);
    }
    let (neg, body) = match s.strip_prefix('-') {
        Some(b) => (true, b),
        None => (false, s),
    };
    let (int, frac) = body.split_once('.').unwrap_or((body, ""));
    if int.is_empty() && frac.is_empty() || !int.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    if !frac.bytes().all(|b| b.is_ascii_digit()) || int.len() > 15 {
        return None;
    }
    let mut ns: i128 = if int.is_empty() { 0 } else { int.parse::<i128>().ok()? * 1_000_000_000 };
    let mut scale = 100_000_000i128;
    for b in frac.bytes().take(9) {
        ns += i128::from(b - b'0') * scale;
        scale /= 10;
    }
    Some(if neg { -ns } else { ns })
}

impl Parser {
    fn open(path: &str) -> Result<Parser, FcdError> {
        let err = |what: String| FcdError { file: path.to_string(), what };
        let meta = std::fs::metadata(path).map_err(|e| err(format!("cannot read the trace: {e}")))?;
        if !meta.is_file() {
            return Err(err("not a regular file: give a SUMO FCD file (sumo --fcd-output)".into()));
        }
        if meta.len() > MAX_TRACE_BYTES {
            return Err(err(format!("{} bytes: a trace is at most {} GiB", meta.len(), MAX_TRACE_BYTES >> 30)));
        }
        let f = std::fs::File::open(path).map_err(|e| err(format!("cannot read the trace: {e}")))?;
        // SUMO writes a gzipped trace when its name ends in .gz.
        let raw: Box<dyn Read + Send> = if Path::new(path).extension().is_some_and(|e| e.eq_ignore_ascii_case("gz")) {
            Box::new(flate2::read::MultiGzDecoder::new(f))
        } else {
            Box::new(f)
        };
        let mut xml = quick_xml::Reader::from_reader(BufReader::with_capacity(1 << 16, raw));
        xml.config_mut().trim_text(true);
        Ok(Parser { file: path.to_string(), xml, buf: Vec::new(), root: false, done: false })
    }

    fn err(&self, what: impl Into<String>) -> FcdError {
        FcdError { file: self.file.clone(), what: format!("{} (at byte {})", what.into(), self.xml.buffer_position()) }
    }

    /// The next XML event, owned (so errors can borrow the parser).
    fn next_item(&mut self) -> Result<Item, FcdError> {
        let mut buf = std::mem::take(&mut self.buf);
        buf.clear();
        let item = match self.xml.read_event_into(&mut buf) {
            Ok(Event::Start(e)) => Item::open(&e, false),
            Ok(Event::Empty(e)) => Item::open(&e, true),
            Ok(Event::End(e)) => Item::End(e.name().as_ref().to_vec()),
            Ok(Event::Eof) => Item::Eof,
            Ok(_) => Item::Other,
            Err(e) => Item::Bad(e.to_string()),
        };
        self.buf = buf;
        if let Item::Bad(e) = &item {
            return Err(FcdError {
                file: self.file.clone(),
                what: format!("malformed XML at byte {}: {e}", self.xml.error_position()),
            });
        }
        Ok(item)
    }

    /// The next step: its trace time [ns] and vehicles; None at the end of the file.
    fn next_step(&mut self) -> Result<Option<(i128, Vec<Raw>)>, FcdError> {
        let mut step: Option<(i128, Vec<Raw>)> = None;
        loop {
            if self.done {
                return Ok(None);
            }
            match self.next_item()? {
                Item::Open { name, .. } if !self.root => {
                    if name != b"fcd-export" {
                        let name = String::from_utf8_lossy(&name).into_owned();
                        return Err(self
                            .err(format!("the root element is <{name}>, not <fcd-export>: give SUMO's --fcd-output")));
                    }
                    self.root = true;
                }
                Item::Open { name, attrs, empty } if name == b"timestep" => {
                    if step.is_some() {
                        return Err(self.err("a <timestep> inside a <timestep>"));
                    }
                    let t = get(&attrs, b"time").ok_or_else(|| self.err("a <timestep> without a time"))?;
                    let ns =
                        parse_time_ns(t).ok_or_else(|| self.err(format!("timestep time {t:?} is not a number")))?;
                    if empty {
                        return Ok(Some((ns, Vec::new())));
                    }
                    step = Some((ns, Vec::new()));
                }
                Item::Open { name, attrs, .. } if name == b"vehicle" => {
                    if step.is_none() {
                        return Err(self.err("a <vehicle> outside a <timestep>"));
                    }
                    let raw = self.vehicle(&attrs)?;
                    if let Some((_, vs)) = step.as_mut() {
                        vs.push(raw);
                    }
                }
                Item::End(name) if name == b"timestep" => return Ok(step.take()),
                Item::End(name) if name == b"fcd-export" => self.done = true,
                Item::Eof => {
                    if step.is_some() || !self.root {
                        return Err(
                            self.err("the file ends early: no </timestep> or </fcd-export> (was SUMO stopped?)")
                        );
                    }
                    self.done = true;
                }
                _ => {}
            }
        }
    }

    /// A `<vehicle>`'s sample.
    fn vehicle(&self, attrs: &[(Vec<u8>, String)]) -> Result<Raw, FcdError> {
        let id = get(attrs, b"id").ok_or_else(|| self.err("a <vehicle> without an id"))?.to_string();
        let num = |k: &[u8], name: &str, need: bool| -> Result<f64, FcdError> {
            match get(attrs, k) {
                Some(v) => match v.trim().parse::<f64>() {
                    Ok(x) if x.is_finite() && x.abs() < 1e9 => Ok(x),
                    _ => Err(self.err(format!("vehicle {id:?}: {name} = {v:?} is not a finite number"))),
                },
                None if need => Err(self.err(format!(
                    "vehicle {id:?} has no {name}: the trace needs x and y (sumo --fcd-output.attributes x,y,angle,speed)"
                ))),
                None => Ok(f64::NAN),
            }
        };
        let (x_m, y_m) = (num(b"x", "x", true)?, num(b"y", "y", true)?);
        let (angle_deg, speed_mps) = (num(b"angle", "angle", false)?, num(b"speed", "speed", false)?);
        if speed_mps.is_finite() && !(0.0..=200.0).contains(&speed_mps) {
            return Err(self.err(format!("vehicle {id:?}: speed {speed_mps} m/s is outside [0, 200]")));
        }
        Ok(Raw { id, x_m, y_m, angle_deg, speed_mps })
    }

    /// The file's SHA-256 (of its bytes as stored, compressed or not).
    fn sha256(&self) -> Result<String, FcdError> {
        file_sha256(Path::new(&self.file))
            .map_err(|e| FcdError { file: self.file.clone(), what: format!("cannot read the trace: {e}") })
    }

    /// Read the rest of the file (after `</fcd-export>`: comments, white space): a
    /// gzipped trace is checked to its end.
    fn finish(&mut self) -> Result<(), FcdError> {
        let file = self.file.clone();
        let r = self.xml.get_mut();
        loop {
            let n = r
                .fill_buf()
                .map_err(|e| FcdError { file: file.clone(), what: format!("cannot read the trace: {e}") })?
                .len();
            if n == 0 {
                return Ok(());
            }
            r.consume(n);
        }
    }
}

/// An XML event, owned.
enum Item {
    /// An element opens (`empty`: and closes at once), with the attributes of the
    /// elements an FCD file is read for.
    Open {
        name: Vec<u8>,
        attrs: Vec<(Vec<u8>, String)>,
        empty: bool,
    },
    End(Vec<u8>),
    Eof,
    Other,
    Bad(String),
}

impl Item {
    fn open(e: &BytesStart<'_>, empty: bool) -> Item {
        let name = e.name().as_ref().to_vec();
        let wanted = matches!(name.as_slice(), b"timestep" | b"vehicle");
        let attrs = if wanted {
            e.attributes()
                .flatten()
                .filter_map(|a| a.unescape_value().ok().map(|v| (a.key.as_ref().to_vec(), v.into_owned())))
                .collect()
        } else {
            Vec::new()
        };
        Item::Open { name, attrs, empty }
    }
}

fn get<'a>(attrs: &'a [(Vec<u8>, String)], key: &[u8]) -> Option<&'a str> {
    attrs.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
}

fn to_hex(b: &[u8]) -> String {
    b.iter().map(|x| format!("{x:02x}")).collect()
}

/// SUMO's angle (degrees clockwise from north) as a heading counter-clockwise from +x
/// [rad], in (−π, π]; a missing angle is 0.
pub fn heading_from_sumo_angle(angle_deg: f64) -> f64 {
    if !angle_deg.is_finite() {
        return 0.0;
    }
    let h = (90.0 - angle_deg).to_radians();
    let h = h.rem_euclid(std::f64::consts::TAU);
    if h > std::f64::consts::PI {
        h - std::f64::consts::TAU
    } else {
        h
    }
}

/// A vehicle met by the index.
struct Seen {
    node: Option<NodeId>,
    /// Global step index of its last sample.
    last_step: u64,
    last_t: i128,
}

/// Index a trace: check it whole, and learn who is present when (first pass).
pub fn index(req: &TraceRequest) -> Result<(TraceIndex, HashMap<String, NodeId>), FcdError> {
    let mut p = Parser::open(&req.file)?;
    let end_ns = (req.duration_s * 1e9).round() as i128;
    let mut begin: Option<i128> = req.begin_s.map(|b| (b * 1e9).round() as i128);
    let mut seen: HashMap<String, Seen> = HashMap::new();
    let mut vehicles: Vec<TraceVehicle> = Vec::new();
    let mut last_time: Option<i128> = None;
    let (mut step, mut run_steps) = (0u64, 0u64);
    let mut extent = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
    let mut max_per_step = 0u32;
    let mut first_run_step: Option<u64> = None;
    while let Some((t, vs)) = p.next_step()? {
        if last_time.is_some_and(|l| t <= l) {
            return Err(p.err(format!(
                "timestep {} s does not come after {} s: steps must be in increasing time",
                fmt_s(t),
                fmt_s(last_time.unwrap_or(0))
            )));
        }
        last_time = Some(t);
        let b = *begin.get_or_insert(t);
        let sim = t - b;
        let in_run = sim >= 0;
        if in_run && first_run_step.is_none() {
            first_run_step = Some(step);
        }
        let mut in_step = std::collections::HashSet::with_capacity(vs.len());
        for v in &vs {
            if !in_step.insert(v.id.as_str()) {
                return Err(p.err(format!("vehicle {:?} appears twice in the timestep at {} s", v.id, fmt_s(t))));
            }
            match seen.get_mut(&v.id) {
                Some(s) if s.last_step + 1 != step => {
                    return Err(p.err(format!(
                        "vehicle id {:?} is reused: it left after {} s and is back at {} s (a trace vehicle exists from its first instant to its last; give each trip its own id)",
                        v.id,
                        fmt_s(s.last_t),
                        fmt_s(t)
                    )));
                }
                Some(s) => {
                    s.last_step = step;
                    s.last_t = t;
                }
                None => {
                    seen.insert(v.id.clone(), Seen { node: None, last_step: step, last_t: t });
                }
            }
            let s = seen.get_mut(&v.id).expect("just inserted");
            if in_run && sim <= end_ns && s.node.is_none() {
                {
                    s.node = Some(vehicles.len() as NodeId);
                    vehicles.push(TraceVehicle {
                        name: v.id.clone(),
                        first: SimTime(sim as u64),
                        last: SimTime(sim as u64),
                        first_step: step - first_run_step.unwrap_or(0),
                    });
                }
            }
            if let Some(n) = s.node {
                if in_run {
                    vehicles[n as usize].last = SimTime(sim as u64);
                }
            }
            if in_run && sim <= end_ns {
                extent[0] = extent[0].min(v.x_m);
                extent[1] = extent[1].min(v.y_m);
                extent[2] = extent[2].max(v.x_m);
                extent[3] = extent[3].max(v.y_m);
            }
        }
        if in_run {
            run_steps += 1;
            if sim <= end_ns {
                max_per_step = max_per_step.max(vs.len() as u32);
            }
        }
        step += 1;
    }
    p.finish()?;
    if step == 0 {
        return Err(p.err("no <timestep> in the file"));
    }
    if !extent[0].is_finite() {
        extent = [0.0; 4];
    }
    let sha256 = p.sha256()?;
    if !req.sha256.is_empty() && !req.sha256.eq_ignore_ascii_case(&sha256) {
        return Err(FcdError {
            file: req.file.clone(),
            what: format!(
                "the trace changed: its SHA-256 is {sha256}, the scenario says {} (vehicles.trace.sha256)",
                req.sha256
            ),
        });
    }
    let names = seen.into_iter().filter_map(|(k, s)| s.node.map(|n| (k, n))).collect();
    let index = TraceIndex {
        vehicles,
        extent_m: extent,
        steps: run_steps,
        max_per_step,
        sha256,
        begin_s: begin.unwrap_or(0) as f64 * 1e-9,
    };
    Ok((index, names))
}

fn fmt_s(ns: i128) -> String {
    format!("{}", ns as f64 * 1e-9)
}

/// The steps of a trace from simulated time 0 on (the second pass).
pub struct Steps {
    p: Parser,
    names: HashMap<String, NodeId>,
    begin_ns: i128,
    sha256: String,
}

impl std::fmt::Debug for Steps {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Steps").field("file", &self.p.file).field("vehicles", &self.names.len()).finish_non_exhaustive()
    }
}

impl Steps {
    /// Stream the steps of an indexed trace.
    pub fn open(req: &TraceRequest, ix: &TraceIndex, names: HashMap<String, NodeId>) -> Result<Steps, FcdError> {
        Ok(Steps {
            p: Parser::open(&req.file)?,
            names,
            begin_ns: (ix.begin_s * 1e9).round() as i128,
            sha256: ix.sha256.clone(),
        })
    }
}

impl StepSource for Steps {
    fn next_step(&mut self) -> Result<Option<TraceStep>, String> {
        loop {
            let Some((t, vs)) = self.p.next_step().map_err(|e| e.to_string())? else {
                self.p.finish().map_err(|e| e.to_string())?;
                let now = self.p.sha256().map_err(|e| e.to_string())?;
                if now != self.sha256 {
                    return Err(format!("{}: the trace changed during the run (SHA-256 {now})", self.p.file));
                }
                return Ok(None);
            };
            let sim = t - self.begin_ns;
            if sim < 0 {
                continue;
            }
            let mut samples: Vec<TraceSample> = vs
                .iter()
                .filter_map(|v| {
                    self.names.get(&v.id).map(|&node| TraceSample {
                        node,
                        x_m: v.x_m,
                        y_m: v.y_m,
                        speed_mps: if v.speed_mps.is_finite() { v.speed_mps } else { 0.0 },
                        heading_rad: heading_from_sumo_angle(v.angle_deg),
                    })
                })
                .collect();
            samples.sort_by_key(|s| s.node);
            return Ok(Some(TraceStep { t: SimTime(sim as u64), samples }));
        }
    }
}

/// The SHA-256 of a file, lower-case hex (for `vehicles.trace.sha256`).
pub fn file_sha256(path: &Path) -> std::io::Result<String> {
    let mut f = std::fs::File::open(path)?;
    let mut h = Sha256::new();
    std::io::copy(&mut f, &mut h)?;
    Ok(to_hex(&h.finalize()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_are_exact() {
        assert_eq!(parse_time_ns("20.10"), Some(20_100_000_000));
        assert_eq!(parse_time_ns("0.1"), Some(100_000_000));
        assert_eq!(parse_time_ns("3"), Some(3_000_000_000));
        assert_eq!(parse_time_ns("-1.5"), Some(-1_500_000_000));
        assert_eq!(parse_time_ns("1e2"), Some(100_000_000_000));
        assert_eq!(parse_time_ns("x"), None);
        assert_eq!(parse_time_ns("."), None);
    }

    #[test]
    fn sumo_angles() {
        let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
        assert!(close(heading_from_sumo_angle(0.0), std::f64::consts::FRAC_PI_2), "north is +y");
        assert!(close(heading_from_sumo_angle(90.0), 0.0), "east is +x");
        assert!(close(heading_from_sumo_angle(180.0), -std::f64::consts::FRAC_PI_2), "south");
        assert!(close(heading_from_sumo_angle(270.0), std::f64::consts::PI), "west");
    }
}
