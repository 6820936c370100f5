//! A trace vehicle's life: dormant before its first trace instant (it sends and hears
//! nothing, runs no timer), present until its last, then gone. It enters with a fresh
//! MAC and fresh games (nothing ran before), moves in straight lines between its trace
//! samples, and leaves at its last instant, after that instant's timers: its request not
//! on air yet is withdrawn, and it says nothing more.

use super::{Motion, Vehicle};
use crate::mobility::Kinematics;
use crate::protocol::{Reactivity, Ready, TxEndReaction, Uplink};
use crate::scenario::Scenario;
use crate::time::SimTime;
use crate::trace::TraceSample;
use std::sync::Arc;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Life {
    Dormant,
    Present,
    Gone,
}

/// Where a trace vehicle is in its trace.
#[derive(Debug, Clone)]
pub(super) struct TraceMotion {
    life: Life,
    /// When it enters (a live trace: where a dormant vehicle looks again).
    wake: Option<SimTime>,
    /// Its last instant (`SimTime::MAX` until it is in its last step).
    last: SimTime,
    /// The step of the current sample.
    step: u64,
    /// The current sample (its speed and heading are what beacons carry).
    sample: Option<TraceSample>,
    /// The next sample and its instant (None: the current one is the last).
    next: Option<(SimTime, TraceSample)>,
}

impl TraceMotion {
    pub(super) fn new(sc: &Scenario, id: crate::protocol::NodeId) -> TraceMotion {
        let trace = sc.trace.as_ref().expect("a trace vehicle");
        trace.expect(id);
        let wake = trace.wake(id, SimTime::ZERO);
        TraceMotion { life: Life::Dormant, wake, last: SimTime::MAX, step: 0, sample: None, next: None }
    }

    /// Its next motion event: entering, or reaching the next sample.
    pub(super) fn next_event(&self) -> Option<SimTime> {
        match self.life {
            Life::Dormant => self.wake,
            Life::Present => self.next.map(|n| n.0),
            Life::Gone => None,
        }
    }
}

/// Straight-line kinematics from `a` at `ta` to `b` at `tb` (at rest without `b`).
fn segment(ta: SimTime, a: &TraceSample, b: Option<&(SimTime, TraceSample)>) -> Kinematics {
    let (vx_mps, vy_mps) = match b {
        Some((tb, b)) if *tb > ta => {
            let dt = (tb.as_nanos() - ta.as_nanos()) as f64 * 1e-9;
            ((b.x_m - a.x_m) / dt, (b.y_m - a.y_m) / dt)
        }
        _ => (0.0, 0.0),
    };
    Kinematics { t: ta, x_m: a.x_m, y_m: a.y_m, vx_mps, vy_mps }
}

impl Vehicle {
    fn trace_state(&self) -> Option<&TraceMotion> {
        match &self.motion {
            Motion::Trace(m) => Some(m),
            _ => None,
        }
    }

    /// Speed its beacons carry [m/s]: the trace's, else its motion's.
    pub(super) fn speed_mps(&self) -> f64 {
        match self.trace_state().and_then(|m| m.sample) {
            Some(s) => s.speed_mps,
            None => self.kin.speed_mps(),
        }
    }

    /// Heading its beacons carry, counter-clockwise from +x [rad].
    pub(super) fn heading_rad(&self) -> f64 {
        match self.trace_state().and_then(|m| m.sample) {
            Some(s) => s.heading_rad,
            None => self.kin.heading_rad(),
        }
    }

    /// Start a trace vehicle at `now` (time zero): it enters now if its first instant
    /// has come, else it stays dormant. False for any other vehicle (it starts now).
    pub(super) fn trace_start(&mut self, now: SimTime) -> bool {
        let Some(m) = self.trace_state() else { return false };
        if m.life == Life::Dormant && self.entered_by(now) {
            self.trace_motion(now);
        }
        true
    }

    /// Whether the trace has this vehicle enter at or before `now`.
    fn entered_by(&self, now: SimTime) -> bool {
        self.sc.trace_span(self.id, now).is_some_and(|(first, _)| first <= now)
    }

    /// A trace vehicle that has not entered and does not enter at `now`: a step does
    /// nothing (no timer of its runs before it enters).
    pub(super) fn trace_dormant_at(&self, now: SimTime) -> bool {
        self.trace_state().is_some_and(|m| m.life == Life::Dormant) && !self.entered_by(now)
    }

    /// A dormant trace vehicle was stepped at `now` and did not enter: on a live trace it
    /// looks again at the next instant the trace is known to (a file's trace knows
    /// its first instant from the start).
    pub(super) fn trace_poll(&mut self, now: SimTime) {
        let sc = Arc::clone(&self.sc);
        let id = self.id;
        if let (Motion::Trace(m), Some(t)) = (&mut self.motion, sc.trace.as_ref()) {
            if m.life == Life::Dormant && !t.roster().is_complete() {
                m.wake = t.wake(id, now);
            }
        }
    }

    /// A trace vehicle that has left.
    pub(super) fn is_gone(&self) -> bool {
        self.trace_state().is_some_and(|m| m.life == Life::Gone)
    }

    /// Whether a present trace vehicle's last instant has come.
    pub(super) fn trace_leave_due(&self, now: SimTime) -> bool {
        self.trace_state().is_some_and(|m| m.life == Life::Present && m.next.is_none() && now >= m.last)
    }

    /// The motion event of a trace vehicle at `now`: enter, or move to the next sample.
    pub(super) fn trace_motion(&mut self, now: SimTime) {
        let sc = Arc::clone(&self.sc);
        let Some(trace) = sc.trace.as_ref() else { return };
        let Motion::Trace(m) = &mut self.motion else { return };
        match m.life {
            Life::Dormant => {
                let Some(((t0, first), next)) = trace.enter(self.id) else {
                    // The trace ended early (its error is the run's): the vehicle never enters.
                    m.life = Life::Gone;
                    return;
                };
                m.life = Life::Present;
                m.wake = None;
                m.sample = Some(first);
                m.step = trace.roster().first_step(self.id).unwrap_or(0);
                m.next = next;
                if m.next.is_none() {
                    m.last = t0;
                }
                self.kin = segment(t0, &first, m.next.as_ref());
                self.begin(now);
            }
            Life::Present => {
                let Some((t1, s1)) = m.next.take() else { return };
                let k = m.step;
                m.step += 1;
                m.sample = Some(s1);
                m.next = trace.advance(self.id, k);
                if m.next.is_none() {
                    // Its last sample: it leaves at this instant.
                    m.last = t1;
                }
                self.kin = segment(t1, &s1, m.next.as_ref());
                self.out.push_back(Uplink::Kinematics(self.kin));
            }
            Life::Gone => {}
        }
    }

    /// Leave at `now`, after this instant's timers: withdraw what is not on air yet, drop
    /// everything queued, run no timer again.
    pub(super) fn trace_leave(&mut self, now: SimTime) {
        let _ = now;
        let mut withdraw = Vec::new();
        if let Some(s) = self.service.take() {
            if s.phase == super::Phase::Pending {
                withdraw.push(s.req_id);
            }
        }
        if let Some(p) = self.payload_tx.take() {
            if !p.on_air {
                withdraw.push(p.req_id);
            }
        }
        if let Some((req_id, _)) = self.sps_pending.take() {
            withdraw.push(req_id);
        }
        for req_id in withdraw {
            self.out.push_back(Uplink::CancelTx { req_id });
        }
        self.queued = None;
        self.payloads.clear();
        self.denm_out.clear();
        self.denm = None;
        self.retx_due = false;
        self.next_gen = SimTime::MAX;
        self.next_state = SimTime::MAX;
        self.next_rate_update = None;
        if let Some(trace) = self.sc.trace.as_ref() {
            if let Motion::Trace(m) = &self.motion {
                trace.leave(m.step);
            }
        }
        if let Motion::Trace(m) = &mut self.motion {
            m.life = Life::Gone;
        }
    }

    /// The answer of a dormant or gone trace vehicle (None: it is active).
    pub(super) fn presence_ready(&self) -> Option<Ready> {
        let m = self.trace_state()?;
        let idle = |next_event| Ready {
            next_event,
            next_passive: None,
            reactive: Reactivity::None,
            on_tx_end: TxEndReaction::Nothing,
            reactive_after_tx_end: Reactivity::None,
        };
        match m.life {
            Life::Dormant => Some(idle(m.wake)),
            Life::Gone => Some(idle(None)),
            Life::Present if m.next.is_none() => {
                // Its leave is an active event: it is stepped at its last instant.
                let mut r = self.active_ready();
                r.next_event = Some(r.next_event.map_or(m.last, |t| t.min(m.last)));
                Some(r)
            }
            Life::Present => None,
        }
    }
}
