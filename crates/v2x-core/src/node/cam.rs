//! When a vehicle generates a CAM: the rules of EN 302 637-2 v1.4.1 § 6.1.3, checked
//! every T_CheckCamGen.
//!
//! 1. A CAM is generated when at least T_GenCam_DCC has passed since the last one and
//!    the heading changed by more than `heading_threshold` (4°), the position by
//!    `position_threshold` (4 m) or more, or the speed by more than
//!    `speed_threshold` (0.5 m/s). T_GenCam becomes the time since the last CAM.
//! 2. Otherwise a CAM is generated when T_GenCam (and T_GenCam_DCC) has passed. After
//!    N_GenCam such CAMs in a row, T_GenCam returns to T_GenCamMax.
//!
//! T_GenCam_DCC is the vehicle's rate policy's interval (the paper's game, DCC, or the
//! fixed rate), clamped to [T_GenCamMin, T_GenCamMax]. The position rule counts 4 m as
//! met (to 1 µm): at 20 m/s a CAM every 200 ms, as the standard's own example has it,
//! rather than one every 300 ms from a floating-point rounding.

use crate::scenario::CamRules;
use crate::time::{SimDuration, SimTime};
use std::collections::VecDeque;

/// Why a CAM was generated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CamTrigger {
    /// The vehicle's first CAM.
    First,
    /// Condition 1: heading, position or speed changed.
    Dynamics,
    /// Condition 2: T_GenCam passed.
    Time,
}

/// The vehicle's motion at a check: where it is, how fast, which way.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CamMotion {
    /// x [m].
    pub x_m: f64,
    /// y [m].
    pub y_m: f64,
    /// Speed [m/s].
    pub speed_mps: f64,
    /// Heading, counter-clockwise from +x [rad] (the last heading while standing).
    pub heading_rad: f64,
}

/// A past CAM's reference position: (x [m], y [m], generation instant).
pub type HistoryPoint = (f64, f64, SimTime);

/// The CAM generation state of one vehicle.
#[derive(Debug, Clone)]
pub struct CamGenerator {
    last: Option<(SimTime, CamMotion)>,
    t_gen_cam: SimDuration,
    /// Condition-2 CAMs since the last condition-1 one.
    time_triggered: u32,
    last_low_frequency: Option<SimTime>,
    history: VecDeque<HistoryPoint>,
}

/// The smallest angle between two headings [rad], in [0, π].
fn angle_between(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}

impl CamGenerator {
    /// A vehicle that has sent no CAM yet.
    pub fn new(rules: &CamRules) -> CamGenerator {
        CamGenerator {
            last: None,
            t_gen_cam: rules.gen_max,
            time_triggered: 0,
            last_low_frequency: None,
            history: VecDeque::new(),
        }
    }

    /// T_GenCam_DCC of a rate policy's rate [Hz].
    pub fn dcc_interval(rules: &CamRules, rate_hz: f64) -> SimDuration {
        SimDuration::from_secs_f64(1.0 / rate_hz).clamp(rules.gen_min, rules.gen_max)
    }

    /// The check at `now`: whether to generate a CAM, and why. Updates T_GenCam.
    pub fn check(
        &mut self,
        rules: &CamRules,
        now: SimTime,
        m: &CamMotion,
        t_gen_dcc: SimDuration,
    ) -> Option<CamTrigger> {
        let Some((t, last)) = self.last else { return Some(CamTrigger::First) };
        let elapsed = now.saturating_since(t);
        if elapsed < t_gen_dcc.max(rules.gen_min) {
            return None;
        }
        let moved = (m.x_m - last.x_m).hypot(m.y_m - last.y_m);
        if angle_between(m.heading_rad, last.heading_rad) > rules.heading_threshold_rad
            || moved >= rules.position_threshold_m - 1e-6
            || (m.speed_mps - last.speed_mps).abs() > rules.speed_threshold_mps
        {
            self.t_gen_cam = elapsed.clamp(rules.gen_min, rules.gen_max);
            self.time_triggered = 0;
            return Some(CamTrigger::Dynamics);
        }
        if elapsed >= self.t_gen_cam {
            self.time_triggered += 1;
            if self.time_triggered >= rules.n_gen_cam {
                self.t_gen_cam = rules.gen_max;
            }
            return Some(CamTrigger::Time);
        }
        None
    }

    /// A CAM was generated at `now` with motion `m`: remember it, and say whether it
    /// holds the low-frequency container, with the path history (earlier CAMs'
    /// positions, newest first) if it does.
    pub fn generated(&mut self, rules: &CamRules, now: SimTime, m: &CamMotion) -> Option<Vec<HistoryPoint>> {
        self.last = Some((now, *m));
        let lf_due = self.last_low_frequency.is_none_or(|t| now.saturating_since(t) >= rules.low_frequency);
        let lf = lf_due.then(|| {
            self.last_low_frequency = Some(now);
            self.history.iter().copied().collect()
        });
        if rules.path_history_points > 0 {
            self.history.push_front((m.x_m, m.y_m, now));
            self.history.truncate(rules.path_history_points);
        }
        lf
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;
    use crate::scenario::Scenario;

    fn rules() -> CamRules {
        let mut c = Config::default();
        c.beacons.format = crate::config::BeaconFormat::Cam;
        Scenario::new(&c).unwrap().cam.unwrap()
    }

    /// The instants of the CAMs a vehicle moving along `path` sends over `secs`, checked
    /// every 100 ms, with T_GenCam_DCC at 100 ms (10 Hz).
    fn run(path: impl Fn(f64) -> CamMotion, secs: f64) -> Vec<(f64, CamTrigger)> {
        let r = rules();
        let mut g = CamGenerator::new(&r);
        let mut out = Vec::new();
        let mut t = SimTime::ZERO;
        while t.as_secs_f64() <= secs {
            let m = path(t.as_secs_f64());
            if let Some(why) = g.check(&r, t, &m, CamGenerator::dcc_interval(&r, 10.0)) {
                g.generated(&r, t, &m);
                out.push((t.as_secs_f64(), why));
            }
            t += r.check;
        }
        out
    }

    fn intervals(cams: &[(f64, CamTrigger)]) -> Vec<f64> {
        cams.windows(2).map(|w| ((w[1].0 - w[0].0) * 1000.0).round() / 1000.0).collect()
    }

    #[test]
    fn at_a_constant_20_mps_a_straight_driving_vehicle_sends_every_200_ms_on_the_4_m_rule() {
        let cams = run(|t| CamMotion { x_m: 20.0 * t, y_m: 0.0, speed_mps: 20.0, heading_rad: 0.0 }, 10.0);
        assert_eq!(cams[0].1, CamTrigger::First);
        assert!(cams[1..].iter().all(|c| c.1 == CamTrigger::Dynamics), "{cams:?}");
        assert!(intervals(&cams).iter().all(|&d| d == 0.2), "{:?}", intervals(&cams));
        assert_eq!(cams.len(), 51);
    }

    #[test]
    fn a_vehicle_standing_still_sends_every_second() {
        let cams = run(|_| CamMotion { x_m: 5.0, y_m: -3.0, speed_mps: 0.0, heading_rad: 1.0 }, 10.0);
        assert!(cams[1..].iter().all(|c| c.1 == CamTrigger::Time), "{cams:?}");
        assert!(intervals(&cams).iter().all(|&d| d == 1.0), "{:?}", intervals(&cams));
        assert_eq!(cams.len(), 11);
    }

    #[test]
    fn a_turning_vehicle_sends_on_the_heading_rule() {
        // 5 m/s on a 10 m circle: 28.6°/s, so 4° takes 140 ms while 4 m takes 800 ms:
        // the heading rule fires at every second check (5.7° after 200 ms).
        let (v, r) = (5.0, 10.0);
        let cams = run(
            |t| {
                let a = v / r * t;
                CamMotion { x_m: r * a.sin(), y_m: r * (1.0 - a.cos()), speed_mps: v, heading_rad: a }
            },
            5.0,
        );
        assert!(cams[1..].iter().all(|c| c.1 == CamTrigger::Dynamics), "{cams:?}");
        assert!(intervals(&cams).iter().all(|&d| d == 0.2), "{:?}", intervals(&cams));
        // The same circle walked at the same speed with the heading frozen sends on the
        // 4 m rule only: a 4 m chord takes 0.81 s, so every 900 ms. The heading is what
        // triggered.
        let slow = run(
            |t| {
                let a = v / r * t;
                CamMotion { x_m: r * a.sin(), y_m: r * (1.0 - a.cos()), speed_mps: v, heading_rad: 0.0 }
            },
            5.0,
        );
        assert!(intervals(&slow).iter().all(|&d| d == 0.9), "{:?}", intervals(&slow));
    }

    #[test]
    fn after_a_stop_n_gen_cam_cams_keep_the_dynamic_interval_then_t_gen_cam_max() {
        // 20 m/s for 1 s, then standing: three CAMs 200 ms apart, then 1 s apart.
        let cams = run(
            |t| {
                let x = 20.0 * t.min(1.0);
                CamMotion { x_m: x, y_m: 0.0, speed_mps: if t < 1.0 { 20.0 } else { 0.0 }, heading_rad: 0.0 }
            },
            6.0,
        );
        let d = intervals(&cams);
        // 0..1 s: 200 ms (the position rule; at 1.0 s the speed drop). Then N_GenCam = 3
        // CAMs at T_GenCam = 200 ms, then T_GenCamMax.
        assert_eq!(&d[..5], &[0.2; 5], "{d:?}");
        assert_eq!(&d[5..8], &[0.2; 3], "{d:?}");
        assert!(d[8..].iter().all(|&x| x == 1.0), "{d:?}");
    }

    #[test]
    fn the_low_frequency_container_comes_first_then_every_500_ms_with_the_path_history() {
        let r = rules();
        let mut g = CamGenerator::new(&r);
        let m = |x: f64| CamMotion { x_m: x, y_m: 0.0, speed_mps: 20.0, heading_rad: 0.0 };
        let mut lf = Vec::new();
        for k in 0..8u64 {
            let t = SimTime::ZERO + SimDuration::from_millis(200 * k);
            lf.push(g.generated(&r, t, &m(4.0 * k as f64)).map(|h| h.len()));
        }
        // CAMs at 0, 200, …, 1400 ms: the container at 0, 600 and 1200 ms.
        assert_eq!(lf, vec![Some(0), None, None, Some(3), None, None, Some(6), None]);
    }
}
