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

use crate::mobility::Kinematics;
use crate::protocol::NodeId;
use crate::time::SimTime;
use std::collections::{BTreeMap, BTreeSet, VecDeque};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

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
    /// The run is over: release what the source holds (a live source stops SUMO,
    /// completes its file, and says what it holds).
    fn close(&mut self) -> Result<Option<Tally>, String> {
        Ok(None)
    }
}

/// What a trace holds in all: read from a file's index, or counted by a live source
/// by its end.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Tally {
    /// SHA-256 of the file, lower-case hex.
    pub sha256: String,
    /// Steps in the run [steps].
    pub steps: u64,
    /// The most vehicles in one step of the run [vehicles].
    pub max_per_step: u32,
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

/// Open a trace with the installed reader, with node ids for its vehicles only.
pub fn open(req: &TraceRequest) -> Result<Trace, String> {
    let (index, source) = open_index(req)?;
    let n = index.vehicles.len();
    Ok(Trace::new(index, source, n))
}

fn open_index(req: &TraceRequest) -> Result<(TraceIndex, Box<dyn StepSource>), String> {
    let o =
        OPENER.get().ok_or_else(|| "no trace reader in this program (the v2x-emu binary installs one)".to_string())?;
    o.open(req)
}

/// A node's presence not known (yet): it has not entered, or its leave is not known.
const UNKNOWN: u64 = u64::MAX;

/// When each vehicle of a trace is present, as far as it is known: filled whole when a
/// trace file is opened, or step by step by a live source (SUMO stepped over TraCI as
/// the run goes), which assigns node ids in the order the file reader would (by first
/// instant, then by order in the step).
///
/// Presence at an instant up to [`Roster::known_until`] is final; a vehicle whose leave
/// is not known yet is present at least until then. Node ids `entered()..slots()` have
/// not entered (on a complete roster: they never do).
#[derive(Debug)]
pub struct Roster {
    first_ns: Vec<AtomicU64>,
    last_ns: Vec<AtomicU64>,
    first_step: Vec<AtomicU64>,
    names: Mutex<Vec<String>>,
    known_until_ns: AtomicU64,
    /// External vehicles whose pose a live source pushes into SUMO, with their latest
    /// kinematics.
    egos: Mutex<Vec<(NodeId, Option<Kinematics>)>>,
    has_egos: AtomicBool,
    failed: AtomicBool,
}

impl Roster {
    /// `slots` node ids of which nothing is known yet (a live source fills them).
    pub fn new(slots: usize) -> Roster {
        let unknown = || (0..slots).map(|_| AtomicU64::new(UNKNOWN)).collect::<Vec<_>>();
        Roster {
            first_ns: unknown(),
            last_ns: unknown(),
            first_step: unknown(),
            names: Mutex::new(Vec::new()),
            known_until_ns: AtomicU64::new(0),
            egos: Mutex::new(Vec::new()),
            has_egos: AtomicBool::new(false),
            failed: AtomicBool::new(false),
        }
    }

    /// The complete roster of an indexed trace, with `slots` ≥ its vehicles (the ids
    /// beyond them never enter).
    pub fn complete(vehicles: &[TraceVehicle], slots: usize) -> Roster {
        let r = Roster::new(slots.max(vehicles.len()));
        for (j, v) in vehicles.iter().enumerate() {
            r.first_ns[j].store(v.first.as_nanos(), Ordering::Relaxed);
            r.last_ns[j].store(v.last.as_nanos(), Ordering::Relaxed);
            r.first_step[j].store(v.first_step, Ordering::Relaxed);
        }
        *lock(&r.names) = vehicles.iter().map(|v| v.name.clone()).collect();
        r.known_until_ns.store(UNKNOWN, Ordering::Release);
        r
    }

    /// Node ids [ids].
    pub fn slots(&self) -> usize {
        self.first_ns.len()
    }

    /// Vehicles that have entered so far (ids `0..entered()`) [vehicles].
    pub fn entered(&self) -> usize {
        lock(&self.names).len()
    }

    /// Vehicle `name` enters at `first`, trace step `first_step`: its node id, or None
    /// when every slot is taken.
    pub fn enter(&self, name: &str, first: SimTime, first_step: u64) -> Option<NodeId> {
        let mut names = lock(&self.names);
        let j = names.len();
        if j >= self.slots() {
            return None;
        }
        self.first_ns[j].store(first.as_nanos(), Ordering::Relaxed);
        self.first_step[j].store(first_step, Ordering::Relaxed);
        names.push(name.to_string());
        Some(j as NodeId)
    }

    /// Vehicle `j`'s last instant is `last`.
    pub fn set_last(&self, j: NodeId, last: SimTime) {
        if let Some(a) = self.last_ns.get(j as usize) {
            a.store(last.as_nanos(), Ordering::Relaxed);
        }
    }

    /// Presence is final up to `t` (`SimTime::MAX`: the roster is complete).
    pub fn set_known_until(&self, t: SimTime) {
        self.known_until_ns.store(t.as_nanos(), Ordering::Release);
    }

    /// The instant up to which presence is final.
    #[inline]
    pub fn known_until(&self) -> SimTime {
        SimTime(self.known_until_ns.load(Ordering::Acquire))
    }

    /// Whether every vehicle's presence is known (a file, or a live source at its end).
    pub fn is_complete(&self) -> bool {
        self.known_until_ns.load(Ordering::Acquire) == UNKNOWN
    }

    /// Vehicle `j`'s first and last instants as known now (`SimTime::MAX`: not yet).
    #[inline]
    pub fn span(&self, j: NodeId) -> Option<(SimTime, SimTime)> {
        let j = j as usize;
        Some((
            SimTime(self.first_ns.get(j)?.load(Ordering::Relaxed)),
            SimTime(self.last_ns.get(j)?.load(Ordering::Relaxed)),
        ))
    }

    /// Vehicle `j`'s first trace step (None: it has not entered).
    pub fn first_step(&self, j: NodeId) -> Option<u64> {
        self.first_step.get(j as usize).map(|a| a.load(Ordering::Relaxed)).filter(|&k| k != UNKNOWN)
    }

    /// Vehicle `j`'s id in the trace (None: it has not entered).
    pub fn name(&self, j: NodeId) -> Option<String> {
        lock(&self.names).get(j as usize).cloned()
    }

    /// Every entered vehicle's id in the trace, by node id.
    pub fn names(&self) -> Vec<String> {
        lock(&self.names).clone()
    }

    /// Whether reading the trace failed (the run cannot go on: [`Trace::error`] says why).
    pub fn failed(&self) -> bool {
        self.failed.load(Ordering::Acquire)
    }

    /// Node `node` (an external vehicle) is an ego whose pose a live source reads.
    pub fn watch_pose(&self, node: NodeId) {
        lock(&self.egos).push((node, None));
        self.has_egos.store(true, Ordering::Release);
    }

    /// Node `node` reported `kin` (kept if it is an ego).
    #[inline]
    pub fn note_pose(&self, node: NodeId, kin: &Kinematics) {
        if !self.has_egos.load(Ordering::Acquire) {
            return;
        }
        for (n, k) in lock(&self.egos).iter_mut() {
            if *n == node {
                *k = Some(*kin);
            }
        }
    }

    /// The latest kinematics ego `node` reported.
    pub fn pose(&self, node: NodeId) -> Option<Kinematics> {
        lock(&self.egos).iter().find(|(n, _)| *n == node).and_then(|(_, k)| *k)
    }
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// A trace being read: what is known of it, its roster and the window of steps still
/// needed.
#[derive(Debug)]
pub struct Trace {
    /// What the reader learnt of the whole trace (its `vehicles` moved to the roster;
    /// a live trace knows only its frame and begin).
    pub info: TraceIndex,
    roster: Arc<Roster>,
    window: Mutex<Window>,
    /// A live source's tally, given when it closed.
    tally: Mutex<Option<Tally>>,
}

#[derive(Debug)]
struct Window {
    source: Box<dyn StepSource>,
    roster: Arc<Roster>,
    /// Steps `base..base + steps.len()`.
    steps: VecDeque<TraceStep>,
    base: u64,
    /// Steps read so far.
    read: u64,
    /// The stream has ended (or failed).
    ended: bool,
    /// Per step index, the vehicles that still need it (present vehicles' current step).
    cursors: BTreeMap<u64, u32>,
    /// The first steps of the vehicles that have not entered yet (step → count).
    pending: BTreeMap<u64, u32>,
    /// Hosted vehicles whose first step is not known yet (a live roster).
    awaiting: BTreeSet<NodeId>,
    /// The first error met while streaming.
    error: Option<String>,
    /// The most steps held at once [steps].
    peak: usize,
}

impl Trace {
    /// A trace from its index and its steps, with `slots` node ids (at least its
    /// vehicles; the others never enter).
    /// A process registers the vehicles it hosts with [`Trace::expect`].
    pub fn new(mut index: TraceIndex, source: Box<dyn StepSource>, slots: usize) -> Trace {
        let roster = Arc::new(Roster::complete(&index.vehicles, slots));
        index.vehicles = Vec::new();
        Trace::with_roster(index, source, roster)
    }

    /// A trace whose roster its source fills as it streams (a live source).
    pub fn with_roster(info: TraceIndex, source: Box<dyn StepSource>, roster: Arc<Roster>) -> Trace {
        let window = Window {
            source,
            roster: Arc::clone(&roster),
            steps: VecDeque::new(),
            base: 0,
            read: 0,
            ended: false,
            cursors: BTreeMap::new(),
            pending: BTreeMap::new(),
            awaiting: BTreeSet::new(),
            error: None,
            peak: 0,
        };
        Trace { info, roster, window: Mutex::new(window), tally: Mutex::new(None) }
    }

    /// Its roster.
    pub fn roster(&self) -> &Arc<Roster> {
        &self.roster
    }

    /// Node ids of trace vehicles [ids].
    pub fn slots(&self) -> usize {
        self.roster.slots()
    }

    /// Read the trace until presence is final at `t` (a live source steps SUMO; a file's
    /// roster is complete, so this costs one atomic load).
    #[inline]
    pub fn ensure(&self, t: SimTime) {
        if self.roster.known_until() < t {
            lock(&self.window).read_until(t);
        }
    }

    /// Vehicle `j`'s first and last instants, final up to `through` at least
    /// (`SimTime::MAX`: not before then).
    #[inline]
    pub fn span(&self, j: NodeId, through: SimTime) -> Option<(SimTime, SimTime)> {
        self.ensure(through);
        self.roster.span(j)
    }

    /// When dormant vehicle `j`, last stepped at `after`, wakes: its first instant if it
    /// is known, None if it never enters, else the latest instant up to which the trace is
    /// known (a step after `after`, where it looks again).
    pub fn wake(&self, j: NodeId, after: SimTime) -> Option<SimTime> {
        let t = SimTime(after.as_nanos().saturating_add(1));
        self.ensure(t);
        match self.roster.span(j) {
            Some((a, _)) if a.as_nanos() != UNKNOWN => Some(a),
            Some(_) if !self.roster.is_complete() => {
                let k = self.roster.known_until();
                (k > after).then_some(k)
            }
            _ => None,
        }
    }

    /// Vehicle `node` is hosted here and will enter: the window keeps its first step
    /// until it does. (A process reads only for the vehicles it hosts: a split run's
    /// node process does not hold steps for another process's vehicles.)
    pub fn expect(&self, node: NodeId) {
        let mut w = lock(&self.window);
        match self.roster.first_step(node) {
            Some(k) => *w.pending.entry(k).or_insert(0) += 1,
            None if !self.roster.is_complete() => {
                w.awaiting.insert(node);
            }
            None => {}
        }
    }

    /// Vehicle `node`'s entry: its first sample and the next one (None if it is in one
    /// step only), with their instants.
    pub fn enter(&self, node: NodeId) -> Option<(Timed, Option<Timed>)> {
        let first_step = self.roster.first_step(node)?;
        let mut w = lock(&self.window);
        if let Some(c) = w.pending.get_mut(&first_step) {
            *c -= 1;
            if *c == 0 {
                w.pending.remove(&first_step);
            }
        }
        *w.cursors.entry(first_step).or_insert(0) += 1;
        let first = w.sample(first_step, node)?;
        let next = w.sample(first_step + 1, node);
        w.trim();
        Some((first, next))
    }

    /// Vehicle `node` moves on from step `k` to `k + 1`: the sample of step `k + 2`, if
    /// the vehicle is in it.
    pub fn advance(&self, node: NodeId, k: u64) -> Option<(SimTime, TraceSample)> {
        let mut w = lock(&self.window);
        w.release(k);
        *w.cursors.entry(k + 1).or_insert(0) += 1;
        let s = w.sample(k + 2, node);
        w.trim();
        s
    }

    /// Vehicle `node` leaves, at step `k`: it needs no step any more.
    pub fn leave(&self, k: u64) {
        let mut w = lock(&self.window);
        w.release(k);
        w.trim();
    }

    /// The first error met while streaming the trace (a run with one is not valid).
    pub fn error(&self) -> Option<String> {
        lock(&self.window).error.clone()
    }

    /// The most steps held at once so far [steps].
    pub fn peak_window(&self) -> usize {
        lock(&self.window).peak
    }

    /// End the stream: a live source stops SUMO and completes its file (what it wrote
    /// is a valid trace of the run so far). Its error, if any, is the run's.
    pub fn close(&self) -> Result<(), String> {
        let mut w = lock(&self.window);
        w.ended = true;
        match w.source.close() {
            Ok(t) => {
                if t.is_some() {
                    *lock(&self.tally) = t;
                }
                Ok(())
            }
            Err(e) => {
                w.error.get_or_insert_with(|| e.clone());
                Err(e)
            }
        }
    }

    /// What the trace holds in all (a live trace: once its source has closed).
    pub fn tally(&self) -> Tally {
        lock(&self.tally).clone().unwrap_or_else(|| Tally {
            sha256: self.info.sha256.clone(),
            steps: self.info.steps,
            max_per_step: self.info.max_per_step,
        })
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

    /// Read one more step (false: the stream has ended or failed).
    fn pull(&mut self) -> bool {
        if self.ended || self.error.is_some() {
            return false;
        }
        match self.source.next_step() {
            Ok(Some(s)) => {
                self.steps.push_back(s);
                let k = self.read;
                self.read += 1;
                self.peak = self.peak.max(self.steps.len());
                if !self.awaiting.is_empty() {
                    // Hosted vehicles that enter at this step: keep it until they do.
                    let roster = Arc::clone(&self.roster);
                    let entering: Vec<NodeId> =
                        self.awaiting.iter().copied().filter(|&n| roster.first_step(n) == Some(k)).collect();
                    for n in entering {
                        self.awaiting.remove(&n);
                        *self.pending.entry(k).or_insert(0) += 1;
                    }
                }
                true
            }
            Ok(None) => {
                self.ended = true;
                false
            }
            Err(e) => {
                self.error = Some(e);
                self.roster.failed.store(true, Ordering::Release);
                false
            }
        }
    }

    /// Read until presence is final at `t`.
    fn read_until(&mut self, t: SimTime) {
        while self.roster.known_until() < t && self.pull() {}
        self.trim();
    }

    /// The sample of `node` at step `k`, reading forward as needed.
    fn sample(&mut self, k: u64, node: NodeId) -> Option<(SimTime, TraceSample)> {
        while self.read <= k && self.pull() {}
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
/// digest is not the one given, a `vehicles.count` below the trace's vehicles (more
/// are slots that never enter: a live run's, replayed), and RSU or event positions
/// outside the trace's extent (`vehicles.trace.extent_m` if given).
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
    let (index, source) = open_index(&req).map_err(|why| ConfigError::Io { path: tc.file.clone(), why })?;
    let n = index.vehicles.len() as u32;
    if config.vehicles.count != 0 && config.vehicles.count < n {
        return Err(ConfigError::Range {
            key: "vehicles.count".into(),
            value: config.vehicles.count.to_string(),
            allowed: format!("0 (the trace decides) or at least the trace's {n} vehicles in the run"),
        });
    }
    if n == 0 {
        return Err(ConfigError::Io {
            path: tc.file.clone(),
            why: format!("no vehicle in the run's {} s (from trace time {} s)", config.duration_s, index.begin_s),
        });
    }
    let sha = index.sha256.clone();
    let trace = Trace::new(index, source, config.vehicles.count.max(n) as usize);
    let mut c = adopt(config, trace)?;
    c.1.vehicles.trace.sha256 = sha;
    Ok(c)
}

/// Take `trace` (a file's, or a live source's) as the trace of `config`: checks the
/// positions of RSUs and events against its extent (`vehicles.trace.extent_m` replaces
/// it if given) and fills `vehicles.count` (its slots).
pub fn adopt(
    config: &crate::config::Config,
    mut trace: Trace,
) -> Result<(std::sync::Arc<Trace>, crate::config::Config), crate::config::ConfigError> {
    use crate::config::ConfigError;
    if let Some(e) = config.vehicles.trace.extent_m {
        trace.info.extent_m = e;
    }
    let range = |key: &str, value: String, allowed: String| ConfigError::Range { key: key.into(), value, allowed };
    let [x0, y0, x1, y1] = trace.info.extent_m;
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
    c.vehicles.count = trace.slots() as u32;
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
        let t = Trace::new(index, Box::new(Mem(steps)), 2);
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
        let t = Trace::new(index, Box::new(Mem(steps)), 2);
        t.expect(0);
        t.enter(0).unwrap();
        for k in 0..97 {
            t.advance(0, k).unwrap();
        }
        assert!(t.peak_window() <= 4, "peak {}", t.peak_window());
    }
}
