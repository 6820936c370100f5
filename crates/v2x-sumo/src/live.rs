//! SUMO in lock step with the run (`run --sumo SUMOCFG`): the emulation is the master
//! clock and SUMO simulates a step only when the run needs it.
//!
//! [`Live`] is the run's trace source. Whoever needs presence or a position at an
//! instant the trace does not know yet (a vehicle moving on, the channel deciding who
//! hears a frame, the metrics deciding who is an intended receiver over a beacon's
//! deadline) reads on, and reading on steps SUMO over TraCI. SUMO is therefore never
//! more than what the run needs ahead of it (a beacon's deadline and two steps), and
//! with pacing the run, and so SUMO, keeps to the wall clock.
//!
//! Each step's vehicles are written to the run's `sumo.fcd.xml` as they come, in the
//! same form as a recorded trace, and they take node ids in the order the trace reader
//! gives them (by first instant, then by order in the step), so the run's replay on
//! that file (`run --replay DIR`) is exact and needs no SUMO.
//!
//! An ego (an external vehicle with `sumo_id`) is the one vehicle SUMO does not drive:
//! before each step its latest pose, extrapolated to the step's instant, is pushed into
//! SUMO (`vehicle.moveToXY`), so SUMO's traffic reacts to it. It is not written to the
//! trace (it is the external node itself; its poses are the run's recorded inputs).

use crate::launch::{begin_s, sumo_binary, version, FcdWriter, SumoError};
use crate::traci::{Traci, TraciError, VehicleState};
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;
use v2x_core::protocol::NodeId;
use v2x_core::time::SimTime;
use v2x_core::trace::{Roster, StepSource, Tally, TraceIndex, TraceSample, TraceStep};

/// What a live run asks of SUMO.
#[derive(Debug, Clone)]
pub struct LiveOptions {
    /// The SUMO configuration.
    pub cfg: PathBuf,
    /// The trace written as SUMO runs (the run's `sumo.fcd.xml`).
    pub fcd: PathBuf,
    /// The SUMO instant that is simulated time 0 (None: the configuration's begin; the
    /// time before it is SUMO's warm-up) [s].
    pub from_s: Option<f64>,
    /// The run's length [s].
    pub duration_s: f64,
    /// SUMO's step [s].
    pub step_s: f64,
    /// External vehicles that are egos: their node id and their vehicle id in SUMO.
    pub egos: Vec<(NodeId, String)>,
}

/// SUMO stepped as the run reads on.
pub struct Live {
    traci: Option<Traci>,
    writer: Option<FcdWriter>,
    roster: Arc<Roster>,
    fcd: PathBuf,
    log: PathBuf,
    ids: HashMap<String, NodeId>,
    /// Node ids present in the last step, and its instant.
    present: Vec<NodeId>,
    prev_t: SimTime,
    /// The next run step, and the last one (steps `0..=last_k`).
    k: u64,
    last_k: u64,
    /// SUMO's instant of run step 0, and the step [ns].
    from_ns: i128,
    step_ns: i128,
    /// The run's end [ns of simulated time]: vehicles entering later take no node id.
    end_ns: i128,
    egos: Vec<(NodeId, String)>,
    tally: Tally,
    stats: Arc<std::sync::Mutex<LiveStats>>,
}

impl std::fmt::Debug for Live {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Live").field("fcd", &self.fcd).field("k", &self.k).finish_non_exhaustive()
    }
}

/// What a live run measured of SUMO.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LiveStats {
    /// Steps done in the run [steps].
    pub steps: u64,
    /// SUMO's CPU time, user and system, at its end [s].
    pub sumo_cpu_s: f64,
    /// Wall time spent in SUMO's steps and in TraCI [s].
    pub sumo_wall_s: f64,
}

impl Live {
    /// Start SUMO on `o.cfg`, simulate the warm-up, and be ready for run step 0: the
    /// source, and what is known of the trace (SUMO's network boundary is its extent).
    pub fn start(o: &LiveOptions, roster: Arc<Roster>) -> Result<(Live, TraceIndex), SumoError> {
        let cfg = &o.cfg;
        let sumo = sumo_binary();
        version(&sumo)?;
        let begin = begin_s(cfg)?;
        let from = o.from_s.unwrap_or(begin);
        if !(from.is_finite() && from >= begin) {
            return Err(SumoError::Config(
                cfg.display().to_string(),
                format!("the run's start {from} s is before the configuration's <begin> {begin} s"),
            ));
        }
        let warmup = ((from - begin) / o.step_s).round() as u64;
        // As a recording: the run's steps and one more (a vehicle's position between the
        // last two is interpolated).
        let last_k = (o.duration_s / o.step_s).ceil() as u64 + 1;
        let end = begin + (warmup + last_k + 3) as f64 * o.step_s;
        let log = o.fcd.with_file_name("sumo.log");
        let mut traci = match Traci::start(&sumo, cfg, (begin, end), o.step_s, &log) {
            Ok(t) => t,
            Err(TraciError::Died { status, stderr, .. }) => {
                return Err(SumoError::Failed { cfg: cfg.display().to_string(), status, stderr })
            }
            Err(e) => return Err(e.into()),
        };
        let bound = traci.net_boundary()?;
        for _ in 0..warmup {
            traci.step()?;
        }
        let writer = FcdWriter::create(&o.fcd)?;
        let step_ns = (o.step_s * 1e9).round() as i128;
        let from_ns = (begin * 1e9).round() as i128 + i128::from(warmup) * step_ns;
        let info = TraceIndex {
            vehicles: Vec::new(),
            extent_m: bound,
            steps: 0,
            max_per_step: 0,
            sha256: String::new(),
            begin_s: from_ns as f64 * 1e-9,
        };
        for (node, _) in &o.egos {
            roster.watch_pose(*node);
        }
        let live = Live {
            traci: Some(traci),
            writer: Some(writer),
            roster,
            fcd: o.fcd.clone(),
            log,
            ids: HashMap::new(),
            present: Vec::new(),
            prev_t: SimTime::ZERO,
            k: 0,
            last_k,
            from_ns,
            step_ns,
            end_ns: (o.duration_s * 1e9).round() as i128,
            egos: o.egos.clone(),
            tally: Tally::default(),
            stats: Arc::new(std::sync::Mutex::new(LiveStats { sumo_cpu_s: f64::NAN, ..LiveStats::default() })),
        };
        Ok((live, info))
    }

    /// What it measures, as it goes (SUMO's CPU time once it has closed).
    pub fn stats(&self) -> Arc<std::sync::Mutex<LiveStats>> {
        Arc::clone(&self.stats)
    }

    fn tell(&self, f: impl FnOnce(&mut LiveStats)) {
        f(&mut self.stats.lock().unwrap_or_else(std::sync::PoisonError::into_inner));
    }

    /// Push each ego's pose, extrapolated to `t`, into SUMO (an ego not on the roads
    /// yet, or with no pose yet, is left to SUMO).
    fn push_egos(&mut self, t: SimTime, on_road: &[String]) -> Result<(), SumoError> {
        let Some(traci) = self.traci.as_mut() else { return Ok(()) };
        for (node, sumo_id) in &self.egos {
            let Some(kin) = self.roster.pose(*node) else { continue };
            if !on_road.contains(sumo_id) {
                continue;
            }
            let (x, y) = kin.position_at(t.max(kin.t));
            // SUMO's angle: degrees clockwise from north; at rest, keep SUMO's own.
            let angle = if kin.speed_mps() > 0.01 { 90.0 - kin.heading_rad().to_degrees() } else { f64::NAN };
            traci.move_to_xy(sumo_id, x, y, if angle.is_finite() { angle.rem_euclid(360.0) } else { -1073741824.0 })?;
        }
        Ok(())
    }

    fn step(&mut self) -> Result<Option<TraceStep>, SumoError> {
        if self.k > self.last_k {
            return Ok(None);
        }
        let t = SimTime((i128::from(self.k) * self.step_ns) as u64);
        let on_road: Vec<String> = self.traci.as_ref().map(|tr| tr.vehicles().to_vec()).unwrap_or_default();
        if !self.egos.is_empty() {
            self.push_egos(t, &on_road)?;
        }
        let Some(traci) = self.traci.as_mut() else { return Ok(None) };
        let t0 = std::time::Instant::now();
        let mut vs = traci.step()?;
        let wall = t0.elapsed().as_secs_f64();
        self.tell(|s| {
            s.steps += 1;
            s.sumo_wall_s += wall;
        });
        vs.retain(|v| !self.egos.iter().any(|(_, e)| *e == v.id));
        let sumo_ns = self.from_ns + i128::from(self.k) * self.step_ns;
        if let Some(w) = self.writer.as_mut() {
            w.step(sumo_ns, &vs)?;
        }
        let sim_ns = i128::from(self.k) * self.step_ns;
        let samples = self.samples(t, sim_ns, &vs)?;
        self.tally.steps += 1;
        if sim_ns <= self.end_ns {
            self.tally.max_per_step = self.tally.max_per_step.max(vs.len() as u32);
        }
        // Who left: present in the last step, not in this one.
        let now: Vec<NodeId> = samples.iter().map(|s| s.node).collect();
        for &n in &self.present {
            if now.binary_search(&n).is_err() {
                self.roster.set_last(n, self.prev_t);
            }
        }
        self.present = now;
        self.prev_t = t;
        if self.k == self.last_k {
            for &n in &self.present {
                self.roster.set_last(n, t);
            }
            self.roster.set_known_until(SimTime::MAX);
        } else {
            self.roster.set_known_until(t);
        }
        self.k += 1;
        Ok(Some(TraceStep { t, samples }))
    }

    /// The samples of a step, by node id; vehicles new in the run take the next ids.
    fn samples(&mut self, t: SimTime, sim_ns: i128, vs: &[VehicleState]) -> Result<Vec<TraceSample>, SumoError> {
        let mut samples = Vec::with_capacity(vs.len());
        for v in vs {
            let node = match self.ids.get(&v.id) {
                Some(&n) => Some(n),
                None if sim_ns <= self.end_ns => {
                    let Some(n) = self.roster.enter(&v.id, t, self.k) else {
                        return Err(SumoError::Slots {
                            slots: self.roster.slots(),
                            id: v.id.clone(),
                            at_s: t.as_secs_f64(),
                        });
                    };
                    self.ids.insert(v.id.clone(), n);
                    Some(n)
                }
                None => None,
            };
            if let Some(node) = node {
                samples.push(TraceSample {
                    node,
                    x_m: v.x_m,
                    y_m: v.y_m,
                    speed_mps: if v.speed_mps.is_finite() { v.speed_mps } else { 0.0 },
                    heading_rad: crate::fcd::heading_from_sumo_angle(v.angle_deg),
                });
            }
        }
        samples.sort_by_key(|s| s.node);
        Ok(samples)
    }

    /// Stop SUMO and complete the trace file: what it holds, or why not.
    fn finish(&mut self) -> Result<Tally, SumoError> {
        if !self.roster.is_complete() {
            // The run ended before the stream: the trace ends at the last step written,
            // and so do the vehicles on the roads then (as its replay reads the file).
            for &n in &self.present {
                self.roster.set_last(n, self.prev_t);
            }
            self.roster.set_known_until(SimTime::MAX);
        }
        if let Some(w) = self.writer.take() {
            w.finish()?;
        }
        if let Some(t) = self.traci.take() {
            let cpu = t.sumo_cpu_s().unwrap_or(f64::NAN);
            self.tell(|s| s.sumo_cpu_s = cpu);
            t.close()?;
            let _ = std::fs::remove_file(&self.log);
        }
        let sha = crate::fcd::file_sha256(&self.fcd)
            .map_err(|e| SumoError::Write(self.fcd.display().to_string(), e.to_string()))?;
        self.tally.sha256 = sha;
        Ok(self.tally.clone())
    }
}

impl StepSource for Live {
    fn next_step(&mut self) -> Result<Option<TraceStep>, String> {
        match self.step() {
            Ok(s) => Ok(s),
            Err(e) => {
                // The steps so far stay a valid trace; SUMO's log is kept.
                if let Some(w) = self.writer.take() {
                    let _ = w.finish();
                }
                self.traci = None;
                Err(format!("SUMO at simulated time {} s: {e}", self.prev_t.as_secs_f64()))
            }
        }
    }

    fn close(&mut self) -> Result<Option<Tally>, String> {
        self.finish().map(Some).map_err(|e| e.to_string())
    }
}
