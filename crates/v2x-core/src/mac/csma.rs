//! Upper-MAC building blocks of a vehicle: the density estimate N_est, the
//! density-aware contention window and the retransmission CW rule.

use crate::config::MacConfig;
use crate::time::{SimDuration, SimTime};

/// CW_min' = min(CW_max, CW_min_base + floor(N_est / k_N1) · k_N2) [slots].
pub fn adaptive_cw(n_est: u32, cw_min_base: u32, k_n1: f64, k_n2: u32, cw_max: u32) -> u32 {
    let steps = (f64::from(n_est) / k_n1 + 1e-9).floor() as u64;
    let cw = u64::from(cw_min_base) + steps * u64::from(k_n2);
    cw.min(u64::from(cw_max)) as u32
}

/// The CW of the next retransmission: doubled as in 802.11, 2·(CW+1) − 1, capped [slots].
pub fn doubled_cw(cw: u32, cw_max: u32) -> u32 {
    (2 * (u64::from(cw) + 1) - 1).min(u64::from(cw_max)) as u32
}

/// The parameters of the CW rule.
#[derive(Debug, Clone, Copy)]
pub struct CwRule {
    /// Density-aware CW on.
    pub adaptive: bool,
    /// CW_min_base [slots].
    pub cw_min_base: u32,
    /// CW_max [slots].
    pub cw_max: u32,
    /// k_N1.
    pub k_n1: f64,
    /// k_N2 [slots].
    pub k_n2: u32,
}

impl CwRule {
    /// From the config.
    pub fn new(m: &MacConfig, adaptive: bool) -> CwRule {
        CwRule { adaptive, cw_min_base: m.cw_min_base, cw_max: m.cw_max, k_n1: m.k_n1, k_n2: m.k_n2 }
    }
    /// The CW for a first transmission at density `n_est` [slots].
    pub fn cw_min(&self, n_est: u32) -> u32 {
        if self.adaptive {
            adaptive_cw(n_est, self.cw_min_base, self.k_n1, self.k_n2, self.cw_max)
        } else {
            self.cw_min_base
        }
    }
}

/// N_est: the number of distinct senders decoded within the last window.
///
/// Rolling and sparse: it holds the senders heard within the window only (the last
/// instant each was heard), so its size follows the neighbourhood, not the scenario.
/// Senders whose last frame left the window of the latest observation are dropped
/// once they make up half of what it holds (amortised O(1) per observation), so
/// observations must come in non-decreasing time, as a node's receptions do.
#[derive(Debug, Clone)]
pub struct DensityEstimator {
    window: SimDuration,
    nodes: u32,
    heard: crate::rng::IdHashMap<u32, SimTime>,
    prune_at: usize,
}

impl DensityEstimator {
    /// An estimator for senders with ids below `nodes`.
    pub fn new(window: SimDuration, nodes: usize) -> DensityEstimator {
        DensityEstimator {
            window,
            nodes: nodes.min(u32::MAX as usize) as u32,
            heard: std::collections::HashMap::default(),
            prune_at: 16,
        }
    }
    /// A frame from `sender` was decoded at `t`.
    pub fn observe(&mut self, sender: u32, t: SimTime) {
        if sender < self.nodes {
            let h = self.heard.entry(sender).or_insert(t);
            *h = (*h).max(t);
            if self.heard.len() >= self.prune_at {
                let w = self.window.0;
                self.heard.retain(|_, h| *h > t || t.0 - h.0 < w);
                self.prune_at = 2 * self.heard.len() + 16;
            }
        }
    }
    /// N_est at `t`: senders heard in (t − window, t].
    pub fn count(&self, t: SimTime) -> u32 {
        let w = self.window.0;
        self.heard.values().filter(|h| **h <= t && t.0 - h.0 < w).count() as u32
    }
    /// Senders held now (the estimator's memory).
    pub fn held(&self) -> usize {
        self.heard.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cw_table() {
        let r = CwRule::new(&MacConfig::default(), true);
        assert_eq!(r.cw_min(0), 15);
        assert_eq!(r.cw_min(2), 15);
        assert_eq!(r.cw_min(3), 18);
        assert_eq!(r.cw_min(5), 21);
        assert_eq!(r.cw_min(20), 39);
        assert_eq!(r.cw_min(80), 111);
        assert_eq!(r.cw_min(1_000), 1023);
        assert_eq!(CwRule::new(&MacConfig::default(), false).cw_min(80), 15);
        assert_eq!(doubled_cw(15, 1023), 31);
        assert_eq!(doubled_cw(39, 1023), 79);
        assert_eq!(doubled_cw(600, 1023), 1023);
    }

    #[test]
    fn density_window() {
        let mut d = DensityEstimator::new(SimDuration::from_millis(1000), 5);
        d.observe(1, SimTime::from_secs_f64(0.2));
        d.observe(2, SimTime::from_secs_f64(0.9));
        d.observe(2, SimTime::from_secs_f64(0.5));
        d.observe(9, SimTime::from_secs_f64(0.5)); // unknown id: ignored
        assert_eq!(d.count(SimTime::from_secs_f64(1.0)), 2);
        assert_eq!(d.count(SimTime::from_secs_f64(1.2)), 1);
        assert_eq!(d.count(SimTime::from_secs_f64(1.9)), 0);
    }
}
