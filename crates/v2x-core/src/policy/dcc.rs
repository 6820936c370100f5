//! ETSI decentralized congestion control (TS 102 687 V1.2.1) as beacon-rate policies:
//! the reactive state machine (§ 5.3, Annex A) and the adaptive approach, LIMERIC
//! (§ 5.4). Both are driven by the channel busy ratio the vehicle's own radio measured
//! over each T_CBR window ([`crate::protocol::Downlink::Cbr`]).
//!
//! Pure and deterministic: measurements in, a permitted beacon rate out.

use crate::config::{DccAdaptiveConfig, DccReactiveConfig};
use crate::time::SimDuration;

/// The last two CBR measurements, newest first.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct LastTwo([Option<f64>; 2]);

impl LastTwo {
    fn push(&mut self, cbr: f64) {
        self.0 = [Some(cbr), self.0[0]];
    }

    /// The mean of the measurements held (None before the first).
    fn mean(&self) -> Option<f64> {
        match self.0 {
            [Some(a), Some(b)] => Some(0.5 * (a + b)),
            [Some(a), None] => Some(a),
            _ => None,
        }
    }
}

/// Clamp a rate to the application's bounds [Hz].
fn bounded(rate_hz: f64, min_rate_hz: f64, max_rate_hz: f64) -> f64 {
    rate_hz.clamp(min_rate_hz, max_rate_hz)
}

/// Reactive DCC: states Relaxed (0), Active 1 … and Restrictive (the last), each with
/// the CBR at which it begins and its packet interval T_off. At each evaluation the
/// CBR (the mean of the last two measurements) moves the machine at most one state:
/// down if it is below the current state's lower limit, up if it reaches the next
/// state's (V1.2.1: transitions only between neighbouring states).
#[derive(Debug, Clone, PartialEq)]
pub struct ReactiveDcc {
    /// Lower CBR limit of each state (0 for Relaxed).
    lower: Vec<f64>,
    /// T_off of each state [s].
    interval_s: Vec<f64>,
    state: usize,
    cbr: LastTwo,
    min_rate_hz: f64,
    max_rate_hz: f64,
}

impl ReactiveDcc {
    /// From the config (validated), in Relaxed; the rate is bounded to
    /// [`min_rate_hz`, `max_rate_hz`].
    pub fn new(c: &DccReactiveConfig, min_rate_hz: f64, max_rate_hz: f64) -> ReactiveDcc {
        let mut lower = vec![0.0];
        lower.extend(&c.cbr_thresholds);
        ReactiveDcc {
            lower,
            interval_s: c.packet_interval_ms.iter().map(|ms| ms / 1e3).collect(),
            state: 0,
            cbr: LastTwo::default(),
            min_rate_hz,
            max_rate_hz,
        }
    }

    /// A CBR measurement of the vehicle's radio, in [0, 1].
    pub fn observe(&mut self, cbr: f64) {
        self.cbr.push(cbr);
    }

    /// Evaluate: move at most one state on the CBR held; returns the new state. Without
    /// a measurement yet, nothing changes.
    pub fn update(&mut self) -> usize {
        let Some(cbr) = self.cbr.mean() else { return self.state };
        if cbr < self.lower[self.state] {
            self.state = self.state.saturating_sub(1);
        } else if self.lower.get(self.state + 1).is_some_and(|&next| cbr >= next) {
            self.state += 1;
        }
        self.state
    }

    /// The current state: 0 Relaxed, then Active 1 …, the last Restrictive.
    pub fn state(&self) -> usize {
        self.state
    }

    /// Number of states.
    pub fn states(&self) -> usize {
        self.lower.len()
    }

    /// The state's name as the standard gives it.
    pub fn state_name(&self) -> String {
        match self.state {
            0 => "Relaxed".into(),
            s if s + 1 == self.lower.len() => "Restrictive".into(),
            s => format!("Active {s}"),
        }
    }

    /// The permitted beacon rate of the current state [Hz].
    pub fn rate_hz(&self) -> f64 {
        bounded(1.0 / self.interval_s[self.state], self.min_rate_hz, self.max_rate_hz)
    }
}

/// LIMERIC as TS 102 687 V1.2.1 § 5.4 adapts it: every update,
/// `δ ← (1 − α)·δ + clamp(β·(CBR_target − CBR), G⁻_max, G⁺_max)`, then δ is clamped to
/// `[δ_min, δ_max]`; `CBR = ½·CBR_prev + ½·(mean of the last two measurements)`. The
/// permitted rate is δ / T_on.
///
/// With N stations that all hear each other, the loop settles where
/// `α·δ = β·(CBR_target − N·δ)` (no clamp active): `CBR* = CBR_target·N·β / (α + N·β)`,
/// below the target by the factor LIMERIC is known for ([`Limeric::equilibrium_cbr`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Limeric {
    p: DccAdaptiveConfig,
    delta: f64,
    smoothed: Option<f64>,
    cbr: LastTwo,
    t_on_s: f64,
    min_rate_hz: f64,
    max_rate_hz: f64,
}

impl Limeric {
    /// From the config (validated) and the beacon's airtime T_on, starting at
    /// δ = (δ_min + δ_max) / 2; the rate is bounded to [`min_rate_hz`, `max_rate_hz`].
    pub fn new(c: &DccAdaptiveConfig, t_on: SimDuration, min_rate_hz: f64, max_rate_hz: f64) -> Limeric {
        Limeric {
            delta: 0.5 * (c.delta_min + c.delta_max),
            p: c.clone(),
            smoothed: None,
            cbr: LastTwo::default(),
            t_on_s: t_on.as_secs_f64().max(1e-9),
            min_rate_hz,
            max_rate_hz,
        }
    }

    /// A CBR measurement of the vehicle's radio, in [0, 1].
    pub fn observe(&mut self, cbr: f64) {
        self.cbr.push(cbr);
    }

    /// One update of δ; returns it. Without a measurement yet, δ stays.
    pub fn update(&mut self) -> f64 {
        let Some(recent) = self.cbr.mean() else { return self.delta };
        let cbr = match self.smoothed {
            Some(prev) => 0.5 * prev + 0.5 * recent,
            None => recent,
        };
        self.smoothed = Some(cbr);
        let step = self.p.beta * (self.p.cbr_target - cbr);
        let step = step.clamp(self.p.g_minus_max, self.p.g_plus_max);
        self.delta = ((1.0 - self.p.alpha) * self.delta + step).clamp(self.p.delta_min, self.p.delta_max);
        self.delta
    }

    /// The permitted duty cycle δ.
    pub fn delta(&self) -> f64 {
        self.delta
    }

    /// The smoothed CBR of the last update (None before it).
    pub fn smoothed_cbr(&self) -> Option<f64> {
        self.smoothed
    }

    /// The permitted beacon rate δ / T_on [Hz], bounded.
    pub fn rate_hz(&self) -> f64 {
        bounded(self.delta / self.t_on_s, self.min_rate_hz, self.max_rate_hz)
    }

    /// The CBR LIMERIC settles at with `n` stations that all sense each other, when no
    /// clamp is active: `CBR_target·n·β / (α + n·β)`.
    pub fn equilibrium_cbr(c: &DccAdaptiveConfig, n: f64) -> f64 {
        c.cbr_target * n * c.beta / (c.alpha + n * c.beta)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reactive_walks_one_state_at_a_time_up_and_down() {
        let c = DccReactiveConfig::default();
        let mut m = ReactiveDcc::new(&c, 1.0, 10.0);
        assert_eq!((m.state(), m.rate_hz(), m.state_name().as_str()), (0, 10.0, "Relaxed"));
        assert_eq!(m.update(), 0, "no measurement yet: nothing changes");
        // A sudden load of 0.9: one state per evaluation, to Restrictive.
        let mut walked = vec![];
        for _ in 0..6 {
            m.observe(0.9);
            walked.push(m.update());
        }
        assert_eq!(walked, [1, 2, 3, 4, 4, 4]);
        assert_eq!(m.state_name(), "Restrictive");
        assert_eq!(m.rate_hz(), 1.0);
        // Down again, one state per evaluation.
        let mut walked = vec![];
        for _ in 0..6 {
            m.observe(0.1);
            walked.push(m.update());
        }
        // The first evaluation averages 0.9 and 0.1: 0.5 is still Active 3's range.
        assert_eq!(walked, [3, 2, 1, 0, 0, 0]);
    }

    #[test]
    fn reactive_holds_each_state_inside_its_cbr_range() {
        let c = DccReactiveConfig::default();
        // Each state's range [lower, next lower): the machine settles in that state.
        let cases = [(0.1, 0), (0.35, 1), (0.45, 2), (0.55, 3), (0.7, 4), (0.30, 1), (0.65, 4), (0.6499, 3)];
        for (cbr, want) in cases {
            let mut m = ReactiveDcc::new(&c, 1.0, 10.0);
            for _ in 0..10 {
                m.observe(cbr);
                m.update();
            }
            assert_eq!(m.state(), want, "CBR {cbr}");
        }
        // Table A.2's intervals, bounded by the CAM limits [1, 10] Hz.
        let rates: Vec<f64> = (0..5)
            .map(|s| {
                let mut m = ReactiveDcc::new(&c, 1.0, 10.0);
                m.state = s;
                m.rate_hz()
            })
            .collect();
        assert_eq!(rates, [10.0, 10.0, 5.0, 4.0, 1.0]);
    }

    #[test]
    fn limeric_follows_the_update_rule_and_clamps() {
        let c = DccAdaptiveConfig::default();
        let t_on = SimDuration::from_micros(420);
        let mut l = Limeric::new(&c, t_on, 1.0, 10.0);
        assert!((l.delta() - 0.0153).abs() < 1e-12);
        l.observe(0.2);
        let d1 = l.update();
        // δ = 0.984·0.0153 + min(0.0012·0.48, 0.0005).
        assert!((d1 - (0.984 * 0.0153 + 0.0005)).abs() < 1e-12, "{d1}");
        // An idle channel drives δ to δ_max, a saturated one to δ_min.
        for _ in 0..2000 {
            l.observe(0.0);
            l.update();
        }
        assert_eq!(l.delta(), c.delta_max);
        assert_eq!(l.rate_hz(), 10.0, "δ_max / T_on = 71 Hz, bounded to 10 Hz");
        for _ in 0..5000 {
            l.observe(1.0);
            l.update();
        }
        assert_eq!(l.delta(), c.delta_min);
        assert!((l.rate_hz() - 0.0006 / 420e-6).abs() < 1e-9);
    }

    /// N stations in one collision domain: each measures CBR = Σ δ. The loop converges to
    /// the equilibrium the closed form gives, for any N.
    #[test]
    fn limeric_converges_to_its_equilibrium_in_a_closed_loop() {
        let c = DccAdaptiveConfig::default();
        for n in [10usize, 40, 100, 400] {
            let mut ls: Vec<Limeric> =
                (0..n).map(|_| Limeric::new(&c, SimDuration::from_millis(1), 0.001, 1000.0)).collect();
            let mut cbr = 0.0;
            for _ in 0..3000 {
                cbr = ls.iter().map(super::Limeric::delta).sum::<f64>().min(1.0);
                for l in &mut ls {
                    l.observe(cbr);
                    l.update();
                }
            }
            let want = Limeric::equilibrium_cbr(&c, n as f64);
            let delta_clamped = want / n as f64 > c.delta_max;
            if !delta_clamped {
                assert!((cbr - want).abs() < 1e-6, "N = {n}: CBR {cbr}, equilibrium {want}");
            }
            assert!(cbr < c.cbr_target + 1e-9);
        }
    }
}
