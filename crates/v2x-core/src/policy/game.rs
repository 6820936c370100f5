//! The vehicle beacon-rate game (paper Algorithm 1), a non-cooperative best response
//! over a discrete set of rates.

use crate::config::RateGameConfig;

/// The paper's utility U(R) = w_f·R − w_c·R·(N_est/N_scale)^e, best response over the
/// candidate set; ties keep the current rate.
#[derive(Debug, Clone)]
pub struct PaperRateGame {
    /// Candidate rates [Hz].
    pub rates_hz: Vec<f64>,
    /// w_f.
    pub w_f: f64,
    /// w_c.
    pub w_c: f64,
    /// N_scale.
    pub n_scale: f64,
    /// Exponent (1.5 in the paper).
    pub exponent: f64,
}

impl PaperRateGame {
    /// From the config.
    pub fn new(c: &RateGameConfig) -> PaperRateGame {
        PaperRateGame { rates_hz: c.rates_hz.clone(), w_f: c.w_f, w_c: c.w_c, n_scale: c.n_scale, exponent: c.exponent }
    }
    /// U(R) at density `n_est`.
    pub fn utility(&self, rate_hz: f64, n_est: u32) -> f64 {
        let density = f64::from(n_est) / self.n_scale;
        self.w_f * rate_hz - self.w_c * rate_hz * density.powf(self.exponent)
    }
    /// The best response to density `n_est`: the rate to use from now on [Hz];
    /// ties keep `current_hz`.
    pub fn choose(&self, n_est: u32, current_hz: f64) -> f64 {
        let mut best = current_hz;
        let mut best_u = self.utility(current_hz, n_est);
        for &r in &self.rates_hz {
            let u = self.utility(r, n_est);
            if u > best_u {
                best_u = u;
                best = r;
            }
        }
        best
    }
    /// The density at which every rate has the same utility: N_scale·(w_f/w_c)^(1/e).
    pub fn switch_density(&self) -> f64 {
        self.n_scale * (self.w_f / self.w_c).powf(1.0 / self.exponent)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rate_game_is_bang_bang_at_43_86() {
        let g = PaperRateGame::new(&RateGameConfig::default());
        assert!((g.switch_density() - 43.86).abs() < 0.01, "{}", g.switch_density());
        for n in 0..=43 {
            assert_eq!(g.choose(n, 10.0), 10.0, "N_est {n}");
            assert_eq!(g.choose(n, 2.0), 10.0, "N_est {n}");
            assert_eq!(g.choose(n, 5.0), 10.0, "N_est {n}");
        }
        for n in 44..=200 {
            assert_eq!(g.choose(n, 10.0), 2.0, "N_est {n}");
            assert_eq!(g.choose(n, 2.0), 2.0, "N_est {n}");
        }
        // 5 Hz is never a best response.
        assert!((0..500).all(|n| g.choose(n, 10.0) != 5.0 && g.choose(n, 2.0) != 5.0));
    }
}
