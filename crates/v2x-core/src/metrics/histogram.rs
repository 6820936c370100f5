//! A delay histogram with exact percentiles at 1 µs up to a bound, coarser above.

use super::*;

/// A fixed-resolution histogram of durations with exact count and sum.
#[derive(Debug, Clone)]
pub struct Histogram {
    pub(super) res_ns: u64,
    pub(super) bins: Vec<u64>,
    pub(super) overflow: u64,
    pub(super) count: u64,
    pub(super) sum_ns: u128,
    pub(super) max_ns: u64,
}

impl Histogram {
    /// At most this many bins: a longer range gets a coarser resolution.
    pub const MAX_BINS: u64 = 1 << 20;

    /// The fraction of samples over `limit` (None without samples), to the bin: a
    /// sample counts if its whole bin is over `limit` (a sample within one resolution
    /// step of `limit` does not).
    pub fn fraction_over(&self, limit: SimDuration) -> Option<f64> {
        if self.count == 0 {
            return None;
        }
        let first = (limit.as_nanos() / self.res_ns + 1) as usize;
        let over: u64 = self.bins.iter().skip(first).sum::<u64>() + self.overflow;
        Some(over as f64 / self.count as f64)
    }

    /// Bins of `res` up to `max` (longer values go to an overflow bin); the resolution
    /// is coarsened to keep at most [`Histogram::MAX_BINS`] bins (8 MiB).
    pub fn new(res: SimDuration, max: SimDuration) -> Histogram {
        let res_ns = res.as_nanos().max(1).max(max.as_nanos().div_ceil(Self::MAX_BINS - 1));
        let n = (max.as_nanos() / res_ns + 1) as usize;
        Histogram { res_ns, bins: vec![0; n], overflow: 0, count: 0, sum_ns: 0, max_ns: 0 }
    }
    /// Add one value.
    pub fn add(&mut self, d: SimDuration) {
        let ns = d.as_nanos();
        let b = (ns / self.res_ns) as usize;
        match self.bins.get_mut(b) {
            Some(c) => *c += 1,
            None => self.overflow += 1,
        }
        self.count += 1;
        self.sum_ns += u128::from(ns);
        self.max_ns = self.max_ns.max(ns);
    }
    /// Its resolution [ns].
    pub fn resolution_ns(&self) -> u64 {
        self.res_ns
    }
    /// Values added.
    pub fn count(&self) -> u64 {
        self.count
    }
    /// Exact mean [s] (0 if empty).
    pub fn mean_s(&self) -> f64 {
        if self.count == 0 {
            0.0
        } else {
            (self.sum_ns as f64 / self.count as f64) * 1e-9
        }
    }
    /// The `q` quantile as the upper edge of its bin [s] (0 if empty).
    pub fn quantile_s(&self, q: f64) -> f64 {
        if self.count == 0 {
            return 0.0;
        }
        let target = ((q * self.count as f64).ceil() as u64).clamp(1, self.count);
        let mut acc = 0;
        for (i, &c) in self.bins.iter().enumerate() {
            acc += c;
            if acc >= target {
                return ((i as u64 + 1) * self.res_ns).min(self.max_ns) as f64 / 1e9;
            }
        }
        self.max_ns as f64 / 1e9
    }
    /// The CDF at 0, step, 2·step, … (`points` values) in one pass over the bins.
    pub fn cdf_steps(&self, step_ns: u64, points: u64) -> Vec<f64> {
        let mut out = Vec::with_capacity(points as usize);
        let (mut acc, mut bin) = (0u64, 0usize);
        for k in 0..points {
            let last = ((k * step_ns) / self.res_ns) as usize;
            while bin <= last && bin < self.bins.len() {
                acc += self.bins[bin];
                bin += 1;
            }
            out.push(if self.count == 0 { 0.0 } else { acc as f64 / self.count as f64 });
        }
        out
    }

    /// Fraction of values at or below `d`.
    pub fn cdf_at(&self, d: SimDuration) -> f64 {
        if self.count == 0 {
            return 0.0;
        }
        let last = (d.as_nanos() / self.res_ns) as usize;
        let below: u64 = self.bins.iter().take(last.saturating_add(1).min(self.bins.len())).sum();
        below as f64 / self.count as f64
    }
}
