//! Trace mobility (`vehicles.mobility = "sumo-trace"`): vehicles driven by a recorded
//! trace (SUMO floating car data), each present from its first trace instant to its
//! last.
//!
//! The core reads no file. A reader (the `v2x-sumo` crate, installed by the binary with
//! [`install_opener`]) indexes the trace once (who is in it, when, the extent, the
//! digest) and then streams its steps: [`Trace`] keeps only the window of steps that a
//! present vehicle, or one about to enter, still needs.
//!
//! Positions are linearly interpolated between trace steps: a vehicle's kinematics at
//! step k move it in a straight line to its position at step k+1. The speed and heading
//! its beacons carry are the trace's own at the latest step.

use crate::protocol::NodeId;
use crate::time::SimTime;
use std::collections::{BTreeMap, VecDeque};
use std::sync::{Mutex, OnceLock};

/// One vehicle of the trace.
#[derive(Debug, Clone, PartialEq)]
pub struct TraceVehicle {
    /// Its id in the trace (SUMO's vehicle id).
    pub name: String,
    /// Its first trace instant in the run (simulated time).
    pub first: SimTime,
    /// Its last trace instant in the run (simulated time).
    pub last: SimTime,
    /// Index of the step of `first` (0 = the first step at or after simulated time 0).
    pub first_step: u64,
}

impl TraceVehicle {
    /// Whether the vehicle exists at `t`: `first ≤ t ≤ last`.
    #[inline]
    pub fn present(&self, t: SimTime) -> bool {
        self.first <= t && t <= self.last
    }
}

/// What a reader learnt from a whole pass over the trace.
#[derive(Debug, Clone, PartialEq)]
pub struct TraceIndex {
    /// The vehicles present at some instant of the run, in node-id order: by first
    /// instant, then by order of appearance in the file.
    pub vehicles: Vec<TraceVehicle>,
    /// The extent of every position in the run: min x, min y, max x, max y [m].
    pub extent_m: [f64; 4],
    /// Steps in the run [steps].
    pub steps: u64,
    /// The most vehicles in one step [vehicles].
    pub max_per_step: u32,
    /// SHA-256 of the file, lower-case hex.
    pub sha256: String,
    /// The trace instant that is simulated time 0 [s].
    pub begin_s: f64,
}

/// A vehicle's sample at one trace step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceSample {
    /// The vehicle.
    pub node: NodeId,
    /// x [m].
    pub x_m: f64,
    /// y [m].
    pub y_m: f64,
    /// Speed [m/s].
    pub speed_mps: f64,
    /// Heading, counter-clockwise from +x [rad] (SUMO's angle is degrees clockwise from
    /// north: heading = 90° − angle).
    pub heading_rad: f64,
}

/// A sample and its instant.
pub type Timed = (SimTime, TraceSample);

/// One trace step.
#[derive(Debug, Clone, PartialEq)]
pub struct TraceStep {
    /// Its instant (simulated time).
    pub t: SimTime,
    /// The vehicles' samples, by node id.
    pub samples: Vec<TraceSample>,
}

/// The steps of a trace, in time order, from simulated time 0 on (a reader maps trace
/// ids to the node ids of its [`TraceIndex`]).
pub trait StepSource: Send + std::fmt::Debug {
    /// The next step, None after the last; an error names the file and what is wrong.
    fn next_step(&mut self) -> Result<Option<TraceStep>, String>;
}

/// What the scenario asks of a reader.
#[derive(Debug, Clone, PartialEq)]
pub struct TraceRequest {
    /// The trace file.
    pub file: String,
    /// Its expected SHA-256 (empty: any).
    pub sha256: String,
    /// The trace instant that is simulated time 0 (None: the trace's first instant) [s].
    pub begin_s: Option<f64>,
    /// The run's length [s]: vehicles that enter later are left out.
    pub duration_s: f64,
}

/// Opens traces: installed once per process by the binary.
pub trait TraceOpener: Send + Sync {
    /// Index the trace and open its steps.
    fn open(&self, req: &TraceRequest) -> Result<(TraceIndex, Box<dyn StepSource>), String>;
}

static OPENER: OnceLock<Box<dyn TraceOpener>> = OnceLock::new();

/// Install the process's trace reader (the first call wins; later ones are ignored).
pub fn install_opener(o: Box<dyn TraceOpener>) {
    let _ = OPENER.set(o);
}

/// Open a trace with the installed reader.
pub fn open(req: &TraceRequest) -> Result<Trace, String> {
    let o =
        OPENER.get().ok_or_else(|| "no trace reader in this program (the v2x-emu binary installs one)".to_string())?;
    let (index, source) = o.open(req)?;
    Ok(Trace::new(index, source))
}

/// A trace being read: its index and the window of steps still needed.
#[derive(Debug)]
pub struct Trace {
    /// What the reader learnt of the whole trace.
    pub index: TraceIndex,
    window: Mutex<Window>,
}

#[derive(Debug)]
struct Window {
    source: Box<dyn StepSource>,
    /// Steps `base..base + steps.len()`.
    steps: VecDeque<TraceStep>,
    base: u64,
    /// Steps read so far.
    read: u64,
    /// Per step index, the vehicles that still need it (present vehicles' current step).
    cursors: BTreeMap<u64, u32>,
    /// The first steps of the vehicles that have not entered yet (step → count).
    pending: BTreeMap<u64, u32>,
    /// The first error met while streaming.
    error: Option<String>,
    /// The most steps held at once [steps].
    peak: usize,
}

impl Trace {
    /// A trace from its index and its steps.
    /// A process registers the vehicles it hosts with [`Trace::expect`].
    pub fn new(index: TraceIndex, source: Box<dyn StepSource>) -> Trace {
        let window = Window {
            source,
            steps: VecDeque::new(),
            base: 0,
            read: 0,
            cursors: BTreeMap::new(),
            pending: BTreeMap::new(),
            error: None,
            peak: 0,
        };
        Trace { index, window: Mutex::new(window) }
    }

    /// Vehicle `node` is hosted here and will enter: the window keeps its first step
    /// until it does. (A process reads only for the vehicles it hosts: a split run's
    /// node process does not hold steps for another process's vehicles.)
    pub fn expect(&self, node: NodeId) {
        let Some(v) = self.index.vehicles.get(node as usize) else { return };
        let mut w = self.window.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        *w.pending.entry(v.first_step).or_insert(0) += 1;
    }

    /// Vehicle `node`'s entry: its first sample and the next one (None if it is in one
    /// step only), with their instants.
    pub fn enter(&self, node: NodeId) -> Option<(Timed, Option<Timed>)> {
        let v = self.index.vehicles.get(node as usize)?;
        let mut w = self.window.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some(c) = w.pending.get_mut(&v.first_step) {
            *c -= 1;
            if *c == 0 {
                w.pending.remove(&v.first_step);
            }
        }
        *w.cursors.entry(v.first_step).or_insert(0) += 1;
        let first = w.sample(v.first_step, node)?;
        let next = w.sample(v.first_step + 1, node);
        w.trim();
        Some((first, next))
    }

    /// Vehicle `node` moves on from step `k` to `k + 1`: the sample of step `k + 2`, if
    /// the vehicle is in it.
    pub fn advance(&self, node: NodeId, k: u64) -> Option<(SimTime, TraceSample)> {
        let mut w = self.window.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        w.release(k);
        *w.cursors.entry(k + 1).or_insert(0) += 1;
        let s = w.sample(k + 2, node);
        w.trim();
        s
    }

    /// Vehicle `node` leaves, at step `k`: it needs no step any more.
    pub fn leave(&self, k: u64) {
        let mut w = self.window.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        w.release(k);
        w.trim();
    }

    /// The first error met while streaming the trace (a run with one is not valid).
    pub fn error(&self) -> Option<String> {
        self.window.lock().unwrap_or_else(std::sync::PoisonError::into_inner).error.clone()
    }

    /// The most steps held at once so far [steps].
    pub fn peak_window(&self) -> usize {
        self.window.lock().unwrap_or_else(std::sync::PoisonError::into_inner).peak
    }
}

impl Window {
    fn release(&mut self, k: u64) {
        if let Some(c) = self.cursors.get_mut(&k) {
            *c -= 1;
            if *c == 0 {
                self.cursors.remove(&k);
            }
        }
    }

    /// Drop the steps no vehicle needs any more.
    fn trim(&mut self) {
        let keep = [self.cursors.keys().next(), self.pending.keys().next()].into_iter().flatten().min().copied();
        let keep = keep.unwrap_or(self.read);
        while self.base < keep && !self.steps.is_empty() {
            self.steps.pop_front();
            self.base += 1;
        }
    }

    /// The sample of `node` at step `k`, reading forward as needed.
    fn sample(&mut self, k: u64, node: NodeId) -> Option<(SimTime, TraceSample)> {
        while self.read <= k && self.error.is_none() {
            match self.source.next_step() {
                Ok(Some(s)) => {
                    self.steps.push_back(s);
                    self.read += 1;
                    self.peak = self.peak.max(self.steps.len());
                }
                Ok(None) => break,
                Err(e) => self.error = Some(e),
            }
        }
        if k < self.base {
            self.error.get_or_insert_with(|| format!("trace step {k} was needed after it was dropped"));
            return None;
        }
        let step = self.steps.get((k - self.base) as usize)?;
        let i = step.samples.binary_search_by_key(&node, |s| s.node).ok()?;
        Some((step.t, step.samples[i]))
    }
}

/// Open the trace of a validated config: the trace and the config with what the trace
/// decides filled in (`vehicles.count`, `vehicles.trace.sha256`). Refuses a trace whose
/// digest is not the one given, a `vehicles.count` that is neither 0 nor the trace's,
/// and RSU or event positions outside the trace's extent.
pub fn load(
    config: &crate::config::Config,
) -> Result<(std::sync::Arc<Trace>, crate::config::Config), crate::config::ConfigError> {
    use crate::config::ConfigError;
    let tc = &config.vehicles.trace;
    let req = TraceRequest {
        file: tc.file.clone(),
        sha256: tc.sha256.clone(),
        begin_s: tc.begin_s,
        duration_s: config.duration_s,
    };
    let trace = open(&req).map_err(|why| ConfigError::Io { path: tc.file.clone(), why })?;
    let ix = &trace.index;
    let n = ix.vehicles.len() as u32;
    let range = |key: &str, value: String, allowed: String| ConfigError::Range { key: key.into(), value, allowed };
    if config.vehicles.count != 0 && config.vehicles.count != n {
        return Err(range(
            "vehicles.count",
            config.vehicles.count.to_string(),
            format!("0 (the trace decides) or the trace's {n} vehicles in the run"),
        ));
    }
    if n == 0 {
        return Err(ConfigError::Io {
            path: tc.file.clone(),
            why: format!("no vehicle in the run's {} s (from trace time {} s)", config.duration_s, ix.begin_s),
        });
    }
    let [x0, y0, x1, y1] = ix.extent_m;
    let margin = 0.1 * (x1 - x0).max(y1 - y0) + 10.0;
    let inside = |x: f64, y: f64| x >= x0 - margin && x <= x1 + margin && y >= y0 - margin && y <= y1 + margin;
    let allowed = || format!("inside the trace's extent x [{x0:.1}, {x1:.1}], y [{y0:.1}, {y1:.1}] m, ±{margin:.0} m");
    for (i, p) in config.rsus.positions.iter().enumerate() {
        if !inside(p[0], p[1]) {
            return Err(range(&format!("rsus.positions[{i}]"), format!("[{}, {}]", p[0], p[1]), allowed()));
        }
    }
    for (i, e) in config.events.iter().enumerate() {
        if !inside(e.x_m, e.y_m) {
            return Err(range(&format!("events[{i}].x_m, y_m"), format!("[{}, {}]", e.x_m, e.y_m), allowed()));
        }
    }
    let mut c = config.clone();
    c.vehicles.count = n;
    c.vehicles.trace.sha256.clone_from(&ix.sha256);
    Ok((std::sync::Arc::new(trace), c))
}

/// The default sites of 4 RSUs on a trace: the centres of the extent's quarters.
pub fn default_rsu_sites(ix: &TraceIndex) -> Vec<(f64, f64)> {
    let [x0, y0, x1, y1] = ix.extent_m;
    let (w, h) = (x1 - x0, y1 - y0);
    [(0.75, 0.75), (0.25, 0.75), (0.25, 0.25), (0.75, 0.25)].iter().map(|&(a, b)| (x0 + a * w, y0 + b * h)).collect()
}

/// How far from the frame's origin a node on a trace may be [m]: the extent's farthest
/// corner, with a margin.
pub fn position_limit_m(ix: &TraceIndex) -> f64 {
    let [x0, y0, x1, y1] = ix.extent_m;
    let far = [(x0, y0), (x0, y1), (x1, y0), (x1, y1)].iter().map(|&(x, y)| x.hypot(y)).fold(0.0, f64::max);
    let margin = 0.1 * (x1 - x0).max(y1 - y0) + 10.0;
    far + 2.0 * margin
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug)]
    struct Mem(VecDeque<TraceStep>);
    impl StepSource for Mem {
        fn next_step(&mut self) -> Result<Option<TraceStep>, String> {
            Ok(self.0.pop_front())
        }
    }

    fn s(node: NodeId, x: f64) -> TraceSample {
        TraceSample { node, x_m: x, y_m: 0.0, speed_mps: 1.0, heading_rad: 0.0 }
    }

    #[test]
    fn window_holds_only_what_is_needed() {
        // Vehicle 0 in steps 0..100, vehicle 1 in steps 50..60.
        let steps: VecDeque<TraceStep> = (0..100u64)
            .map(|k| {
                let mut samples = vec![s(0, k as f64)];
                if (50..60).contains(&k) {
                    samples.push(s(1, 2.0 * k as f64));
                }
                TraceStep { t: SimTime(100_000_000 * k), samples }
            })
            .collect();
        let v = |name: &str, a: u64, b: u64| TraceVehicle {
            name: name.into(),
            first: SimTime(100_000_000 * a),
            last: SimTime(100_000_000 * b),
            first_step: a,
        };
        let index = TraceIndex {
            vehicles: vec![v("a", 0, 99), v("b", 50, 59)],
            extent_m: [0.0, 0.0, 200.0, 0.0],
            steps: 100,
            max_per_step: 2,
            sha256: String::new(),
            begin_s: 0.0,
        };
        let t = Trace::new(index, Box::new(Mem(steps)));
        t.expect(0);
        t.expect(1);
        let (first, next) = t.enter(0).unwrap();
        assert_eq!(first.1.x_m, 0.0);
        assert_eq!(next.unwrap().1.x_m, 1.0);
        let mut entered = false;
        for k in 0..98 {
            if k == 50 {
                let (f, n) = t.enter(1).unwrap();
                assert_eq!((f.1.x_m, n.unwrap().1.x_m), (100.0, 102.0));
                entered = true;
            }
            let n = t.advance(0, k).unwrap();
            assert_eq!(n.1.x_m, (k + 2) as f64);
            if entered && (50..59).contains(&k) {
                let n = t.advance(1, k);
                assert_eq!(n.map(|x| x.1.x_m), (k + 2 < 60).then(|| 2.0 * (k + 2) as f64));
                if k == 58 {
                    t.leave(59);
                }
            }
        }
        assert!(t.advance(0, 98).is_none(), "no step 100");
        assert!(t.peak_window() <= 4, "peak {}", t.peak_window());
        assert!(t.error().is_none());
    }

    #[test]
    fn a_process_holds_no_steps_for_vehicles_it_does_not_host() {
        // Vehicle 1 (steps 10..100) is hosted by another process: this one expects
        // vehicle 0 only, and its window stays small.
        let steps: VecDeque<TraceStep> = (0..100u64)
            .map(|k| TraceStep { t: SimTime(100_000_000 * k), samples: vec![s(0, k as f64), s(1, 0.0)] })
            .collect();
        let v = |name: &str, a: u64| TraceVehicle {
            name: name.into(),
            first: SimTime(100_000_000 * a),
            last: SimTime(100_000_000 * 99),
            first_step: a,
        };
        let index = TraceIndex {
            vehicles: vec![v("a", 0), v("b", 10)],
            extent_m: [0.0; 4],
            steps: 100,
            max_per_step: 2,
            sha256: String::new(),
            begin_s: 0.0,
        };
        let t = Trace::new(index, Box::new(Mem(steps)));
        t.expect(0);
        t.enter(0).unwrap();
        for k in 0..97 {
            t.advance(0, k).unwrap();
        }
        assert!(t.peak_window() <= 4, "peak {}", t.peak_window());
    }
}
