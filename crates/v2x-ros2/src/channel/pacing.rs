//! Pacing and the clock: how simulated time keeps to the wall clock in paced runs, and
//! the periodic user-facing publications (`/clock` every 10 ms of simulated time,
//! `/v2x/channel/stats` and the RViz scene every 100 ms).

use super::endpoints::Endpoints;
use crate::Pace;
use crate::TransportStats;
use std::time::{Duration, Instant};
use v2x_core::channel::ChannelEngine;
use v2x_core::scenario::Scenario;
use v2x_core::stream::{CLOCK_PERIOD, STATS_PERIOD};
use v2x_core::time::{SimDuration, SimTime};
use v2x_msgs as msgs;
use v2x_msgs::scene::SceneState;

/// Lag behind the pace that counts as a late step [s].
const LATE_S: f64 = 0.010;

/// One wait toward an instant's wall-clock target.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Wait {
    /// The instant is due: step it.
    Due,
    /// Slept toward it (at most 10 ms): check the nodes, then wait again.
    Slept,
}

/// The run's pace and its periodic publications.
pub(super) struct Pacer {
    pace: Pace,
    /// Wall time of simulated t = 0.
    wall0: Instant,
    next_clock: SimTime,
    next_stats: SimTime,
    next_progress: SimTime,
    /// The next scene with the streets and the circle.
    next_area: SimTime,
    last_lag_warn: Option<Instant>,
    /// The current lag behind the pace [s].
    pub(super) lag_s: f64,
}

/// `/v2x/channel/stats` at `t`: the counters so far, and the lag behind the pace [s].
pub(super) fn stats_msg(t: SimTime, engine: &ChannelEngine, lag_s: f64) -> msgs::ChannelStats {
    let m = &engine.metrics;
    msgs::ChannelStats {
        stamp: t.into(),
        frames_transmitted: m.frames.transmitted,
        frames_decoded: m.frames.decoded,
        collisions: m.frames.collisions,
        cbr: m.cbr_mean(),
        // NaN until a pair has been evaluated.
        blr: m.blr().unwrap_or(f64::NAN),
        lag_s,
    }
}

impl Pacer {
    /// Simulated time starts now.
    pub(super) fn new(pace: Pace) -> Pacer {
        Pacer {
            pace,
            wall0: Instant::now(),
            next_clock: SimTime::ZERO,
            next_stats: SimTime::ZERO + STATS_PERIOD,
            next_progress: SimTime::ZERO,
            next_area: SimTime::ZERO,
            last_lag_warn: None,
            lag_s: 0.0,
        }
    }

    /// Paced runs: wait toward instant `t`'s wall-clock target, publishing `/clock`
    /// meanwhile; `Due` once it is reached (then the lag is recorded). Unpaced: `Due`.
    pub(super) async fn wait(&mut self, t: SimTime, ends: &Endpoints, stats: &mut TransportStats) -> Wait {
        let Pace::Factor(f) = self.pace else { return Wait::Due };
        let target = self.wall0 + Duration::from_secs_f64(t.as_secs_f64() / f);
        let now = Instant::now();
        if now >= target {
            let lag = (now - target).as_secs_f64();
            self.lag_s = lag;
            if lag > LATE_S {
                stats.late_steps += 1;
                stats.max_lag_s = stats.max_lag_s.max(lag);
                if self.last_lag_warn.is_none_or(|w| w.elapsed() > Duration::from_secs(1)) {
                    tracing::warn!(sim_t = %t, lag_s = lag, "falling behind the requested pace");
                    self.last_lag_warn = Some(Instant::now());
                }
            }
            return Wait::Due;
        }
        let sim_now = SimTime::from_secs_f64((now - self.wall0).as_secs_f64() * f).min(t);
        let _ = ends.clock_pub.async_publish(msgs::Clock { clock: sim_now.into() }).await;
        tokio::time::sleep((target - now).min(Duration::from_millis(10))).await;
        Wait::Slept
    }

    /// The publications due at `t`: `/clock`, and `/v2x/channel/stats` with the scene.
    pub(super) async fn publish(
        &mut self,
        t: SimTime,
        sc: &Scenario,
        engine: &ChannelEngine,
        ends: &Endpoints,
        scene: Option<&mut SceneState>,
    ) {
        if t >= self.next_clock {
            let _ = ends.clock_pub.async_publish(msgs::Clock { clock: t.into() }).await;
            self.next_clock = SimTime(t.0 - t.0 % CLOCK_PERIOD.0) + CLOCK_PERIOD;
        }
        if t < self.next_stats {
            return;
        }
        let _ = ends.stats_pub.async_publish(stats_msg(t, engine, self.lag_s)).await;
        if let (Some(p), Some(s)) = (&ends.markers_pub, scene) {
            let with_area = t >= self.next_area;
            if with_area {
                self.next_area = t + SimDuration::from_millis(1000);
            }
            let _ = p.async_publish(v2x_msgs::scene::marker_array(sc, s, t, with_area)).await;
        }
        self.next_stats = SimTime(t.0 - t.0 % STATS_PERIOD.0) + STATS_PERIOD;
    }

    /// Whether a progress report is due at `t` (about once per simulated second).
    pub(super) fn progress_due(&mut self, t: SimTime) -> bool {
        if t < self.next_progress {
            return false;
        }
        self.next_progress = t + SimDuration::from_millis(1000);
        true
    }
}
