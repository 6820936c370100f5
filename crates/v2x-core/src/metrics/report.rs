//! What the metrics report, once the run is over: the summary's figures and the rows
//! of `nodes.csv`, `prr_distance.csv`, `delay_cdf.csv` and `timeseries.csv`.

use super::*;

/// One row of `nodes.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NodeRow {
    /// Node name.
    pub node: String,
    /// `vehicle` or `rsu`.
    pub kind: &'static str,
    /// Frames it put on air [frames].
    pub transmitted: u64,
    /// Frames it decoded [frames].
    pub decoded: u64,
    /// Frames too weak to decode even alone [frames].
    pub below_snr: u64,
    /// Frames missed while it was transmitting [frames].
    pub half_duplex: u64,
    /// Frames missed while locked on another [frames].
    pub receiver_busy: u64,
    /// Frames lost to SINR below the threshold [frames].
    pub sinr_collision: u64,
    /// Its channel busy ratio over [warmup, end) (empty for an empty span).
    pub cbr: Option<f64>,
}

/// The peak age of information of one distance bin.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AoiRow {
    /// Bin start [m].
    pub distance_from_m: f64,
    /// Bin end (None: the last bin, every farther update) [m].
    pub distance_to_m: Option<f64>,
    /// Updates (fresh receptions after the warm-up) in the bin.
    pub updates: u64,
    /// Their peak age of information [s] (1 ms steps; over 5 s: the largest).
    pub peak_aoi_s: DelayStats,
}

/// Unordered pairs of `points` within `range` of each other [m]: sorted by x, each
/// point scans forward while the x gap is within the range (the points are reordered).
fn pairs_within(points: &mut [(f64, f64)], range: f64) -> u64 {
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    let r2 = range * range;
    let mut n = 0;
    for (i, &(x, y)) in points.iter().enumerate() {
        for &(x2, y2) in &points[i + 1..] {
            if x2 - x > range {
                break;
            }
            n += u64::from((x2 - x).powi(2) + (y2 - y).powi(2) <= r2);
        }
    }
    n
}

/// One row of `prr_distance.csv`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PrrRow {
    /// Bin start [m].
    pub distance_from_m: f64,
    /// Bin end [m].
    pub distance_to_m: f64,
    /// Receptions attempted (vehicle beacon transmissions × vehicle receivers).
    pub attempts: u64,
    /// Decoded.
    pub received: u64,
    /// received / attempts.
    pub prr: f64,
}

/// One row of `timeseries.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StateRow {
    /// Sample instant [s].
    pub t_s: f64,
    /// Node name.
    pub node: String,
    /// `vehicle` or `rsu`.
    pub kind: &'static str,
    /// N_est [nodes].
    pub n_est: u32,
    /// Contention window [slots].
    pub cw: u32,
    /// Beacon rate [Hz].
    pub beacon_rate_hz: f64,
    /// Transmit power [dBm].
    pub tx_power_dbm: f64,
    /// Queue length [frames].
    pub queue_len: u32,
    /// Cumulative frames dropped by the node [frames].
    pub dropped: u32,
    /// Channel busy ratio at the node over the preceding window (empty at t < window).
    pub cbr: Option<f64>,
    /// Position at the sample instant [m].
    pub x_m: f64,
    /// Position at the sample instant [m].
    pub y_m: f64,
}

impl Metrics {
    /// Counts behind the area-wide BLR (every other vehicle an intended receiver).
    pub fn pairs(&self) -> PairCounts {
        PairCounts { lost: self.pairs.intended - self.pairs.delivered, ..self.pairs }
    }

    /// Counts behind the awareness-range BLR.
    pub fn awareness_pairs(&self) -> PairCounts {
        PairCounts { lost: self.awareness.intended - self.awareness.delivered, ..self.awareness }
    }

    /// The awareness range [m] (None: unlimited).
    pub fn awareness_range_m(&self) -> Option<f64> {
        self.awareness_m
    }

    /// Area-wide BLR = lost / intended; `None` if no pair was intended.
    pub fn blr(&self) -> Option<f64> {
        self.pairs().blr()
    }

    /// Delay statistics of delivered pairs.
    pub fn delay_stats(&self) -> DelayStats {
        DelayStats::of(&self.delay)
    }

    /// Inter-packet gap statistics.
    pub fn ipg_stats(&self) -> DelayStats {
        DelayStats::of(&self.ipg)
    }

    /// Peak age-of-information statistics.
    pub fn peak_aoi_stats(&self) -> DelayStats {
        DelayStats::of(&self.peak_aoi)
    }

    /// Inter-packet gaps whose later reception was within the awareness range (all of
    /// them without a range).
    pub fn awareness_ipg_stats(&self) -> DelayStats {
        DelayStats::of(&self.aw_ipg)
    }

    /// The fraction of the awareness-range inter-packet gaps over `limit` (None
    /// without any gap).
    pub fn awareness_gaps_over(&self, limit: SimDuration) -> Option<f64> {
        self.aw_ipg.fraction_over(limit)
    }

    /// Vehicle neighbour-time within the awareness range [s]: over the state instants
    /// t of the span whose beacons are evaluated (warm-up ≤ t < end − deadline), the
    /// ordered pairs of vehicles within the range at t, times the state interval. The
    /// denominator of [`Metrics::delivered_per_neighbour_hz`].
    pub fn neighbour_seconds(&self) -> f64 {
        let dt = self.state_interval.as_secs_f64();
        let until = SimTime(self.end.0.saturating_sub(self.deadline.as_nanos()));
        let range = self.awareness_m.unwrap_or(f64::INFINITY);
        let rows = self.sorted_states();
        let mut total = 0u64;
        let mut xs: Vec<(f64, f64)> = Vec::new();
        let mut k = 0;
        while k < rows.len() {
            let t = rows[k].1.t;
            let same = rows[k..].iter().take_while(|r| r.1.t == t).count();
            if t >= self.warmup && t < until {
                xs.clear();
                xs.extend(rows[k..k + same].iter().filter(|r| r.0 < self.vehicles).map(|r| r.2));
                total += pairs_within(&mut xs, range);
            }
            k += same;
        }
        2.0 * total as f64 * dt
    }

    /// Beacons delivered within the awareness range per neighbour per second [Hz]: the
    /// awareness-range pairs delivered over `neighbour_s` ([`Metrics::neighbour_seconds`]). What a
    /// vehicle learns of each neighbour per second, so a system that sends less is not
    /// rewarded for it as the BLR rewards it. None without neighbour time.
    pub fn delivered_per_neighbour_hz(&self, neighbour_s: f64) -> Option<f64> {
        (neighbour_s > 0.0).then(|| self.awareness.delivered as f64 / neighbour_s)
    }

    /// The peak age of information by the distance of the update, one row per bin of
    /// `metrics.aoi_bin_m` that holds an update (the last bin takes every farther one).
    pub fn aoi_distance_rows(&self) -> Vec<AoiRow> {
        self.aoi_by_distance
            .iter()
            .enumerate()
            .filter(|(_, h)| h.count() > 0)
            .map(|(b, h)| AoiRow {
                distance_from_m: b as f64 * self.aoi_bin_m,
                distance_to_m: if b + 1 == AOI_BINS { None } else { Some((b + 1) as f64 * self.aoi_bin_m) },
                updates: h.count(),
                peak_aoi_s: DelayStats::of(h),
            })
            .collect()
    }

    /// Beacons generated but never put on air (all, not only evaluated), among those
    /// closed (all of them after [`Metrics::finish`]).
    pub fn never_sent(&self) -> u64 {
        self.never_sent
    }

    /// The cause of every lost area-wide pair whose deadline has passed (all of them
    /// after [`Metrics::finish`]); they add up to `pairs().lost`.
    pub fn drop_causes(&self) -> DropCauses {
        self.causes
    }

    /// Per node: frames put on air and reception outcomes, for `nodes.csv`.
    pub fn node_rows<'a>(&'a self, name: impl Fn(NodeId) -> String + 'a) -> impl Iterator<Item = NodeRow> + 'a {
        (0..self.rx_by_node.len() as NodeId).map(move |j| {
            let r = self.rx_by_node[j as usize];
            NodeRow {
                node: name(j),
                kind: if j < self.vehicles { "vehicle" } else { "rsu" },
                transmitted: self.tx_by_node[j as usize],
                decoded: r.decoded,
                below_snr: r.below_snr,
                half_duplex: r.half_duplex,
                receiver_busy: r.receiver_busy,
                sinr_collision: r.sinr_collision,
                cbr: self.cbr_at(j),
            }
        })
    }

    /// Reception outcomes at one node (None for an unknown id).
    pub fn receptions_at(&self, node: NodeId) -> Option<ReceptionCounts> {
        self.rx_by_node.get(node as usize).copied()
    }

    /// Mean contention window of the vehicles' transmissions, retransmissions (with
    /// their doubled window) included [slots]; `None` without any.
    pub fn mean_cw(&self) -> Option<f64> {
        (self.cw_n > 0).then(|| self.cw_sum as f64 / self.cw_n as f64)
    }

    /// Mean CBR over vehicles, over [warmup, end).
    pub fn cbr_mean(&self) -> f64 {
        let v = self.vehicles as usize;
        let span = self.end.saturating_since(self.warmup).as_nanos();
        if v == 0 || span == 0 {
            return 0.0;
        }
        let busy: u64 = self.busy.iter().take(v).map(|m| m.total_ns).sum();
        busy as f64 / (v as f64 * span as f64)
    }

    /// CBR of one node over [warmup, end) (None for an unknown id or an empty span).
    pub fn cbr_at(&self, node: NodeId) -> Option<f64> {
        // A trace vehicle: over the part of [warmup, end] it is present.
        let (a, b) = self.presence_of(node);
        let span = self.end.min(b).saturating_since(self.warmup.max(a)).as_nanos();
        let m = self.busy.get(node as usize)?;
        (span > 0).then(|| m.total_ns as f64 / span as f64)
    }

    /// Indices of the CBR windows that lie wholly in [warmup, end).
    pub(super) fn full_windows(&self) -> std::ops::Range<usize> {
        let w = self.cbr_window.as_nanos().max(1);
        let first = self.warmup.as_nanos().div_ceil(w) as usize;
        let last = (self.end.as_nanos() / w) as usize;
        first..last.max(first)
    }

    /// CBR of every (vehicle, window) over the full windows in [warmup, end): its 95th
    /// percentile and maximum; `None` without a full window.
    pub fn cbr_window_stats(&self) -> Option<(f64, f64)> {
        let w = self.cbr_window.as_nanos().max(1) as f64;
        let range = self.full_windows();
        let wn = self.cbr_window.as_nanos().max(1);
        // A trace vehicle's windows while it is present throughout.
        let whole = |j: usize, k: usize| {
            let (a, b) = self.presence_of(j as NodeId);
            a.as_nanos() <= k as u64 * wn && (k as u64 + 1) * wn <= b.as_nanos()
        };
        let mut xs: Vec<u64> = self
            .busy
            .iter()
            .take(self.vehicles as usize)
            .enumerate()
            .flat_map(|(j, m)| {
                range.clone().filter(move |&k| whole(j, k)).map(|k| m.windows.get(k).copied().unwrap_or(0))
            })
            .collect();
        if xs.is_empty() {
            return None;
        }
        xs.sort_unstable();
        let k = ((0.95 * xs.len() as f64).ceil() as usize).clamp(1, xs.len()) - 1;
        Some((xs[k] as f64 / w, xs[xs.len() - 1] as f64 / w))
    }

    /// The CBR of each window from t = 0 (index k covers [k·w, (k+1)·w)), averaged over
    /// vehicles; windows past the end are left out.
    pub fn cbr_by_window(&self) -> Vec<f64> {
        let v = self.vehicles as usize;
        let w = self.cbr_window.as_nanos().max(1) as f64;
        let n = (self.end.as_nanos() / self.cbr_window.as_nanos().max(1)) as usize;
        let wn = self.cbr_window.as_nanos().max(1);
        (0..n)
            .map(|k| {
                if self.traced() == 0 {
                    return self
                        .busy
                        .iter()
                        .take(v)
                        .map(|m| m.windows.get(k).copied().unwrap_or(0) as f64 / w)
                        .sum::<f64>()
                        / v.max(1) as f64;
                }
                // On a trace: the vehicles present over the whole window.
                let (mut sum, mut count) = (0.0, 0usize);
                for (j, m) in self.busy.iter().take(v).enumerate() {
                    let (a, b) = self.presence_of(j as NodeId);
                    if a.as_nanos() <= k as u64 * wn && (k as u64 + 1) * wn <= b.as_nanos() {
                        sum += m.windows.get(k).copied().unwrap_or(0) as f64 / w;
                        count += 1;
                    }
                }
                sum / count.max(1) as f64
            })
            .collect()
    }

    /// Beacons generated per vehicle per second over [warmup, end) [Hz] (on a trace, per
    /// vehicle-second present).
    pub fn mean_beacon_rate_hz(&self) -> f64 {
        let span = self.end.saturating_since(self.warmup).as_secs_f64();
        if self.vehicles == 0 || span <= 0.0 {
            return 0.0;
        }
        if self.traced() == 0 {
            return self.generated_in_window as f64 / (f64::from(self.vehicles) * span);
        }
        // On a trace: per vehicle-second present.
        let traced = self.traced();
        let present: f64 = (0..traced as NodeId)
            .map(|j| self.presence_of(j))
            .map(|(a, b)| b.min(self.end).saturating_since(a.max(self.warmup)).as_secs_f64())
            .sum::<f64>()
            + (self.vehicles as usize - traced) as f64 * span;
        if present <= 0.0 {
            return 0.0;
        }
        self.generated_in_window as f64 / present
    }

    /// Mean of the RSU power samples taken at or after warmup [dBm] (None without RSUs).
    pub fn mean_rsu_power_dbm(&self) -> Option<f64> {
        let xs: Vec<f64> = self
            .sorted_states()
            .into_iter()
            .filter(|(j, s, _)| *j >= self.vehicles && s.t >= self.warmup)
            .map(|(_, s, _)| s.tx_power_dbm)
            .collect();
        (!xs.is_empty()).then(|| xs.iter().sum::<f64>() / xs.len() as f64)
    }

    /// Mean N_est over vehicle state samples at or after warmup [nodes] (None without any).
    pub fn mean_vehicle_n_est(&self) -> Option<f64> {
        let xs: Vec<f64> = self
            .sorted_states()
            .into_iter()
            .filter(|(j, s, _)| *j < self.vehicles && s.t >= self.warmup)
            .map(|(_, s, _)| f64::from(s.n_est))
            .collect();
        (!xs.is_empty()).then(|| xs.iter().sum::<f64>() / xs.len() as f64)
    }

    /// Messages that did not fit the ground truth (e.g. out-of-order beacon ids).
    pub fn anomalies(&self) -> u64 {
        self.anomalies
    }

    /// PRR by distance bin.
    pub fn prr_rows(&self) -> Vec<PrrRow> {
        self.prr
            .iter()
            .enumerate()
            .map(|(i, &[a, r])| PrrRow {
                distance_from_m: i as f64 * self.prr_bin_m,
                distance_to_m: (i + 1) as f64 * self.prr_bin_m,
                attempts: a,
                received: r,
                prr: if a == 0 { 0.0 } else { r as f64 / a as f64 },
            })
            .collect()
    }

    /// The delay CDF at `step` resolution up to the deadline: (delay [s], CDF).
    pub fn delay_cdf(&self, step: SimDuration) -> Vec<(f64, f64)> {
        let step = step.as_nanos().max(1);
        self.delay
            .cdf_steps(step, self.deadline.as_nanos() / step + 1)
            .into_iter()
            .enumerate()
            .map(|(k, c)| (SimDuration(k as u64 * step).as_secs_f64(), c))
            .collect()
    }

    /// The time series, in (time, node) order, with the CBR of the preceding window.
    pub fn state_rows<'a>(&'a self, name: impl Fn(NodeId) -> String + 'a) -> impl Iterator<Item = StateRow> + 'a {
        let rows = self.sorted_states();
        let w = self.cbr_window.as_nanos().max(1);
        rows.into_iter().map(move |&(j, s, (x_m, y_m))| {
            let k = s.t.as_nanos() / w;
            let cbr = (k >= 1 && s.t.as_nanos() % w == 0 && s.t <= self.end)
                .then(|| self.busy[j as usize].windows.get(k as usize - 1).copied().unwrap_or(0))
                .map(|b| b as f64 / w as f64);
            StateRow {
                t_s: s.t.as_secs_f64(),
                node: name(j),
                kind: if j < self.vehicles { "vehicle" } else { "rsu" },
                n_est: s.n_est,
                cw: s.cw,
                beacon_rate_hz: s.beacon_rate_hz,
                tx_power_dbm: s.tx_power_dbm,
                queue_len: s.queue_len,
                dropped: s.dropped,
                cbr,
                x_m,
                y_m,
            }
        })
    }
}
