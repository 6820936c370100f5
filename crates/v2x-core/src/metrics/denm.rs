//! How far each scripted event's DENMs reached: for every vehicle inside the event's
//! destination area when it was detected, when it first decoded one of the event's
//! DENMs (from the originator or a forwarder), and the fractions reached within 100 ms,
//! 300 ms and 1 s of the detection.

use crate::protocol::NodeId;
use crate::scenario::Scenario;
use crate::time::{SimDuration, SimTime};
use serde::Serialize;
use std::collections::BTreeMap;

/// The latencies the reach is reported at [ms].
pub const REACH_WITHIN_MS: [u64; 3] = [100, 300, 1000];

/// One event's reach while the run goes on.
#[derive(Debug, Clone, Default)]
pub struct EventReach {
    /// Detection instant (None until the originator sent its first DENM).
    pub t0: Option<SimTime>,
    /// The vehicles inside the area at detection (the originator excluded), and when
    /// each first decoded a DENM of the event.
    pub first_rx: BTreeMap<NodeId, Option<SimTime>>,
    /// DENM frames of the event put on air: the originator's, then forwarded copies.
    pub sent: u64,
    /// Of those, forwarded copies.
    pub forwarded: u64,
}

/// What `summary.json` says of one event.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EventSummary {
    /// Index in `[[events]]`.
    pub event: usize,
    /// The originating node.
    pub origin: String,
    /// Detection instant [s].
    pub t_s: f64,
    /// ETSI cause code.
    pub cause_code: u8,
    /// Radius of the destination area [m].
    pub radius_m: f64,
    /// DENM frames put on air [frames].
    pub frames: u64,
    /// Of them, forwarded copies [frames].
    pub forwarded: u64,
    /// Vehicles inside the area at detection, the originator excluded [vehicles].
    pub vehicles_in_area: usize,
    /// Of them, reached by the end of the run [vehicles].
    pub reached: usize,
    /// Fraction of them reached within 100 ms of the detection (null without any).
    pub reached_within_100ms: Option<f64>,
    /// Within 300 ms.
    pub reached_within_300ms: Option<f64>,
    /// Within 1 s.
    pub reached_within_1s: Option<f64>,
    /// Mean latency of the vehicles reached [s] (null without any).
    pub mean_latency_s: Option<f64>,
}

/// One row of `denm_reach.csv`: a vehicle inside an event's area.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReachRow {
    /// Event index.
    pub event: usize,
    /// The vehicle.
    pub node: String,
    /// When it first decoded one of the event's DENMs [s] (empty: never).
    pub first_rx_s: Option<f64>,
    /// That instant less the detection [s].
    pub latency_s: Option<f64>,
}

impl EventReach {
    fn within(&self, d: SimDuration) -> Option<f64> {
        let t0 = self.t0?;
        let n = self.first_rx.len();
        (n > 0).then(|| self.first_rx.values().filter(|t| t.is_some_and(|t| t <= t0 + d)).count() as f64 / n as f64)
    }

    /// The event's summary.
    pub fn summary(&self, i: usize, sc: &Scenario) -> EventSummary {
        let e = &sc.events[i];
        let t0 = self.t0.unwrap_or(e.t);
        let lat: Vec<f64> = self.first_rx.values().flatten().map(|t| t.saturating_since(t0).as_secs_f64()).collect();
        EventSummary {
            event: i,
            origin: sc.node_name(e.origin),
            t_s: e.t.as_secs_f64(),
            cause_code: e.cause_code,
            radius_m: e.radius_m,
            frames: self.sent,
            forwarded: self.forwarded,
            vehicles_in_area: self.first_rx.len(),
            reached: lat.len(),
            reached_within_100ms: self.within(SimDuration::from_millis(REACH_WITHIN_MS[0])),
            reached_within_300ms: self.within(SimDuration::from_millis(REACH_WITHIN_MS[1])),
            reached_within_1s: self.within(SimDuration::from_millis(REACH_WITHIN_MS[2])),
            mean_latency_s: (!lat.is_empty()).then(|| lat.iter().sum::<f64>() / lat.len() as f64),
        }
    }

    /// Its rows of `denm_reach.csv`.
    pub fn rows(&self, i: usize, sc: &Scenario) -> Vec<ReachRow> {
        let t0 = self.t0.unwrap_or(sc.events[i].t);
        self.first_rx
            .iter()
            .map(|(&j, t)| ReachRow {
                event: i,
                node: sc.node_name(j),
                first_rx_s: t.map(SimTime::as_secs_f64),
                latency_s: t.map(|t| t.saturating_since(t0).as_secs_f64()),
            })
            .collect()
    }
}
