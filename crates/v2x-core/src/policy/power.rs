//! The RSU transmit-power game: a best response to the relay queue over a discrete
//! set of power levels.

use crate::config::PowerGameConfig;
use crate::phy::dbm_to_mw;

/// The RSU power game: U(P) = w_q·Q·(P/P_def) − w_p·(P/P_def)², powers in mW.
#[derive(Debug, Clone)]
pub struct PowerGame {
    /// Candidate levels [dBm].
    pub levels_dbm: Vec<f64>,
    /// P_def [dBm].
    pub default_dbm: f64,
    /// w_q.
    pub w_q: f64,
    /// w_p.
    pub w_p: f64,
}

impl PowerGame {
    /// From the config.
    pub fn new(c: &PowerGameConfig) -> PowerGame {
        PowerGame { levels_dbm: c.levels_dbm.clone(), default_dbm: c.default_power_dbm, w_q: c.w_q, w_p: c.w_p }
    }
    /// U(P) for queue length `q_len`.
    pub fn utility(&self, power_dbm: f64, q_len: usize) -> f64 {
        let x = dbm_to_mw(power_dbm) / dbm_to_mw(self.default_dbm);
        self.w_q * q_len as f64 * x - self.w_p * x * x
    }
    /// Best response to the queue length; ties keep the current power [dBm].
    pub fn choose(&self, q_len: usize, current_dbm: f64) -> f64 {
        let mut best = current_dbm;
        let mut best_u = self.utility(current_dbm, q_len);
        for &p in &self.levels_dbm {
            let u = self.utility(p, q_len);
            if u > best_u {
                best_u = u;
                best = p;
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn power_game_worked_values() {
        let g = PowerGame::new(&PowerGameConfig::default());
        assert_eq!(g.choose(0, 23.0), 18.0);
        assert_eq!(g.choose(1, 18.0), 23.0);
        assert_eq!(g.choose(2, 23.0), 25.0);
        assert_eq!(g.choose(3, 23.0), 27.0);
        assert_eq!(g.choose(50, 18.0), 27.0);
    }
}
