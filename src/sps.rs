//! LTE-V2X sidelink mode 4: sensing-based semi-persistent scheduling, the UE's side
//! (TS 36.213 § 14.1.1.6 resource selection, TS 36.321 § 5.14.1.1 reselection counter
//! and keep probability).
//!
//! Pure and deterministic: what the vehicle's radio sensed comes in as
//! [`SensedTx`] (from the channel's radio front-end), grants go out. The channel places
//! the transmission in its subframe and decides receptions.

use crate::config::SpsConfig;
use crate::protocol::{NodeId, SensedTx, SpsGrant};
use crate::time::{SimDuration, SimTime};
use rand::Rng;
use std::collections::{BTreeMap, VecDeque};

/// One subframe [ms → SimDuration].
pub const SUBFRAME: SimDuration = SimDuration(1_000_000);

/// The subframe index in which a packet generated at `t` can first be handled: the
/// subframe that starts at or after `t`.
pub fn subframe_at_or_after(t: SimTime) -> u64 {
    t.as_nanos().div_ceil(SUBFRAME.as_nanos())
}

/// The start of subframe `k`.
pub fn subframe_start(k: u64) -> SimTime {
    SimTime(k * SUBFRAME.as_nanos())
}

/// Resource-element count of `subchannels` subchannels (12 subcarriers per RB), to turn a
/// received power into PSSCH-RSRP (power per resource element).
fn resource_elements(c: &SpsConfig, subchannels: u16) -> f64 {
    (12 * c.rbs_per_subchannel * subchannels as u32).max(1) as f64
}

/// Whether subchannel ranges `[a, a + la)` and `[b, b + lb)` overlap.
pub fn overlap(a: u16, la: u16, b: u16, lb: u16) -> u16 {
    let lo = a.max(b);
    let hi = (a + la).min(b + lb);
    hi.saturating_sub(lo)
}

/// A reservation another UE announced, as last heard in its SCI.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Heard {
    /// Subframe of the SCI.
    subframe: u64,
    /// PSSCH-RSRP [dBm].
    rsrp_dbm: f64,
}

/// The current reservation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Reservation {
    /// The next reserved subframe.
    pub next: u64,
    /// First subchannel.
    pub subchannel: u16,
    /// Reservation interval [ms = subframes].
    pub rri: u64,
    /// Transmissions left before the counter expires.
    pub counter: u32,
}

/// What one resource selection saw: for tests and analysis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Selection {
    /// Candidates in the selection window.
    pub total: usize,
    /// Candidates left after exclusion.
    pub remaining: usize,
    /// The RSRP threshold that left enough of them [dBm].
    pub threshold_dbm: f64,
    /// The chosen subframe and first subchannel.
    pub chosen: (u64, u16),
}

/// A UE's SPS state: its sensing history, its reservation, and the selection procedure.
#[derive(Debug, Clone)]
pub struct SpsMac {
    c: SpsConfig,
    /// Subchannels of a beacon.
    len: u16,
    /// Reservation interval [ms].
    rri: u64,
    resv: Option<Reservation>,
    /// Announced reservations by (sender, first subchannel, subchannels, interval, phase).
    heard: BTreeMap<(NodeId, u16, u16, u64, u64), Heard>,
    /// Sensed power per (subframe, subchannel) over the sensing window, a ring indexed
    /// by subframe modulo the window [mW].
    rssi: Vec<f64>,
    /// The subframe each ring row holds.
    rssi_tag: Vec<u64>,
    /// Subframes this UE transmitted in (it could not sense them), oldest first.
    own: VecDeque<u64>,
    /// Reselections so far, and counter expiries so far.
    pub reselections: u64,
    /// Counter expiries so far (each a keep-or-reselect draw).
    pub expiries: u64,
    /// The last selection.
    pub last: Option<Selection>,
}

impl SpsMac {
    /// A UE sending beacons of `beacon_bytes` at `rate_hz` (validated: the rate has a
    /// reservation interval).
    pub fn new(c: &SpsConfig, beacon_bytes: u32, rate_hz: f64) -> SpsMac {
        let w = c.sensing_window_ms as usize;
        SpsMac {
            len: c.subchannels_for(beacon_bytes) as u16,
            rri: SpsConfig::rri_ms(rate_hz).unwrap_or(100) as u64,
            c: c.clone(),
            resv: None,
            heard: BTreeMap::new(),
            rssi: vec![0.0; w * c.subchannels as usize],
            rssi_tag: vec![u64::MAX; w],
            own: VecDeque::new(),
            reselections: 0,
            expiries: 0,
            last: None,
        }
    }

    /// Subchannels a beacon takes.
    pub fn subchannels(&self) -> u16 {
        self.len
    }

    /// The current reservation.
    pub fn reservation(&self) -> Option<Reservation> {
        self.resv
    }

    /// A new beacon rate: a new reservation interval, so the next packet reselects.
    pub fn set_rate(&mut self, rate_hz: f64) {
        let rri = SpsConfig::rri_ms(rate_hz).unwrap_or(100) as u64;
        if rri != self.rri {
            self.rri = rri;
            self.resv = None;
        }
    }

    /// What the radio sensed of another UE's transmission.
    pub fn observe(&mut self, s: &SensedTx) {
        let w = self.c.sensing_window_ms as u64;
        let n = self.c.subchannels as usize;
        let sf = s.grant.subframe;
        let row = (sf % w) as usize;
        if self.rssi_tag[row] != sf {
            self.rssi_tag[row] = sf;
            self.rssi[row * n..(row + 1) * n].iter_mut().for_each(|x| *x = 0.0);
        }
        let g = s.grant;
        let per = crate::phy::dbm_to_mw(s.rx_power_dbm) / g.subchannels.max(1) as f64;
        let end = (g.subchannel as usize + g.subchannels as usize).min(n);
        for x in (g.subchannel as usize)..end {
            self.rssi[row * n + x] += per;
        }
        if s.sci_decoded && g.rri_ms > 0 {
            let p = g.rri_ms as u64;
            let rsrp_dbm = s.rx_power_dbm - 10.0 * resource_elements(&self.c, g.subchannels).log10();
            self.heard.insert((s.sender, g.subchannel, g.subchannels, p, sf % p), Heard { subframe: sf, rsrp_dbm });
        }
    }

    /// This UE transmitted in subframe `sf` (half duplex: it sensed nothing there).
    pub fn on_own_tx(&mut self, sf: u64) {
        if self.own.back() != Some(&sf) {
            self.own.push_back(sf);
        }
    }

    fn prune(&mut self, n: u64) {
        let w = self.c.sensing_window_ms as u64;
        let from = n.saturating_sub(w);
        while self.own.front().is_some_and(|&z| z < from) {
            self.own.pop_front();
        }
        self.heard.retain(|_, h| h.subframe >= from);
    }

    fn draw_counter(&self, rng: &mut impl Rng) -> u32 {
        let (lo, hi) = self.c.counter_range(self.rri as u32);
        rng.random_range(lo..=hi)
    }

    /// The grant for a beacon generated at `now`: the next reserved subframe, after a
    /// keep-or-reselect draw if the counter expired, or a new selection.
    pub fn grant(&mut self, now: SimTime, rng: &mut impl Rng) -> SpsGrant {
        let n = subframe_at_or_after(now);
        let earliest = n + self.c.t1_ms as u64;
        if let Some(r) = self.resv.as_mut() {
            while r.next < earliest {
                r.next += r.rri;
            }
        }
        if self.resv.is_some_and(|r| r.counter == 0) {
            self.expiries += 1;
            let keep = rng.random::<f64>() < self.c.p_keep;
            if keep {
                let c = self.draw_counter(rng);
                if let Some(r) = self.resv.as_mut() {
                    r.counter = c;
                }
            } else {
                self.resv = None;
            }
        }
        let r = match self.resv {
            Some(r) => r,
            None => {
                self.reselections += 1;
                let r = self.select(n, rng);
                self.resv = Some(r);
                r
            }
        };
        let grant =
            SpsGrant { subframe: r.next, subchannel: r.subchannel, subchannels: self.len, rri_ms: self.rri as u16 };
        if let Some(r) = self.resv.as_mut() {
            r.counter = r.counter.saturating_sub(1);
            r.next += r.rri;
        }
        grant
    }

    /// The selection procedure of TS 36.213 § 14.1.1.6 for a packet of subframe `n`.
    fn select(&mut self, n: u64, rng: &mut impl Rng) -> Reservation {
        self.prune(n);
        let c = &self.c;
        let p = self.rri;
        let t2 = (c.t2_ms as u64).min(p).max(c.t1_ms as u64);
        let positions = (c.subchannels as u16).saturating_sub(self.len) + 1;
        let counter = self.draw_counter(rng);
        // Step 1: every single-subframe candidate in [n + T1, n + T2].
        let mut cands: Vec<(u64, u16)> = Vec::new();
        for y in (n + c.t1_ms as u64)..=(n + t2) {
            for x in 0..positions {
                cands.push((y, x));
            }
        }
        let total = cands.len();
        // Step 3 (half duplex): subframes it did not monitor, repeated at P_step.
        let step = p.min(100);
        let own: Vec<u64> = self.own.iter().copied().collect();
        cands.retain(|&(y, _)| !own.iter().any(|&z| y > z && (y - z) % step == 0));
        let after_own = cands.clone();
        // Step 4, raising the threshold while too few remain (step 5).
        let want = ((c.min_candidate_fraction * total as f64).ceil() as usize).max(1);
        let mut th = c.rsrp_threshold_dbm;
        let len = self.len;
        let heard: Vec<((u16, u16, u64), Heard)> = self.heard.iter().map(|(k, h)| ((k.1, k.2, k.3), *h)).collect();
        let mut remaining;
        let mut rounds = 0;
        loop {
            remaining = after_own.clone();
            remaining.retain(|&(y, x)| {
                !heard.iter().any(|&((hx, hl, hp), h)| {
                    h.rsrp_dbm > th
                        && overlap(x, len, hx, hl) > 0
                        && (0..counter as u64).any(|j| {
                            let target = y + j * p;
                            target > h.subframe && (target - h.subframe) % hp == 0
                        })
                })
            });
            rounds += 1;
            if remaining.len() >= want || rounds > 100 {
                break;
            }
            th += c.rsrp_step_db;
        }
        if remaining.is_empty() {
            remaining = after_own;
        }
        if remaining.is_empty() {
            remaining = (0..positions).map(|x| (n + c.t1_ms as u64, x)).collect();
        }
        let left = remaining.len();
        // Steps 6-7: rank by the average sensed power at the candidate's subframes one,
        // two, … periods back within the window, keep the lowest share, choose at random.
        // A random order first, so equal averages are broken at random.
        for i in (1..remaining.len()).rev() {
            let k = rng.random_range(0..=i);
            remaining.swap(i, k);
        }
        let mut ranked: Vec<(f64, (u64, u16))> =
            remaining.into_iter().map(|cand| (self.avg_rssi(cand, n), cand)).collect();
        ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
        let pool = want.min(ranked.len()).max(1);
        let (_, (y, x)) = ranked[rng.random_range(0..pool)];
        self.last = Some(Selection { total, remaining: left, threshold_dbm: th, chosen: (y, x) });
        Reservation { next: y, subchannel: x, rri: p, counter }
    }

    /// The linear mean of the sensed power over a candidate's subchannels at its
    /// subframe minus k·100 ms (k ≥ 1) within the sensing window [mW].
    fn avg_rssi(&self, (y, x): (u64, u16), n: u64) -> f64 {
        let w = self.c.sensing_window_ms as u64;
        let nsub = self.c.subchannels as usize;
        let step = self.rri.min(100);
        let (mut sum, mut count) = (0.0, 0u32);
        let mut s = y;
        while s >= step {
            s -= step;
            if s + w < n {
                break;
            }
            if s >= n {
                continue;
            }
            let row = (s % w) as usize;
            for k in x as usize..(x as usize + self.len as usize).min(nsub) {
                if self.rssi_tag[row] == s {
                    sum += self.rssi[row * nsub + k];
                }
                count += 1;
            }
        }
        if count == 0 {
            0.0
        } else {
            sum / count as f64
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn sensed(sender: NodeId, sf: u64, x: u16, len: u16, dbm: f64) -> SensedTx {
        SensedTx {
            t: subframe_start(sf + 1),
            sender,
            grant: SpsGrant { subframe: sf, subchannel: x, subchannels: len, rri_ms: 100 },
            rx_power_dbm: dbm,
            sci_decoded: true,
        }
    }

    #[test]
    fn a_beacon_of_300_bytes_takes_two_subchannels_and_rates_map_to_intervals() {
        let c = SpsConfig::default();
        // 2 424 bits / 144 = 17 RBs, + 2 for the SCI = 19 of 20.
        assert_eq!(c.subchannels_for(300), 2);
        assert_eq!(c.subchannels_for(190), 2);
        assert_eq!(c.subchannels_for(100), 1);
        assert_eq!(SpsConfig::rri_ms(10.0), Some(100));
        assert_eq!(SpsConfig::rri_ms(2.0), Some(500));
        assert_eq!(SpsConfig::rri_ms(20.0), Some(50));
        assert_eq!(SpsConfig::rri_ms(4.0), None, "250 ms is no reservation interval");
        assert_eq!(c.counter_range(100), (5, 15));
        assert_eq!(c.counter_range(500), (5, 15));
        assert_eq!(c.counter_range(50), (10, 30));
        assert_eq!(c.counter_range(20), (25, 75));
    }

    #[test]
    fn a_resource_announced_above_the_threshold_is_never_chosen() {
        let c = SpsConfig { p_keep: 0.0, ..SpsConfig::default() };
        for seed in 0..300 {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let mut m = SpsMac::new(&c, 300, 10.0);
            // Another UE on subchannels 1-2 at phase 37, heard for a second at -70 dBm.
            for k in 0..10 {
                m.observe(&sensed(7, 1000 + 37 + 100 * k, 1, 2, -70.0));
            }
            let g = m.grant(subframe_start(2000), &mut rng);
            let sel = m.last.unwrap();
            assert_eq!(sel.total, 400, "100 subframes x 4 positions");
            // The other's next reservations are subframes 2037, 2137, …: none overlaps.
            let same_phase = g.subframe % 100 == 37;
            assert!(!(same_phase && overlap(g.subchannel, 2, 1, 2) > 0), "seed {seed}: chose {g:?}");
            assert_eq!(sel.remaining, 400 - 3, "three positions at phase 37 overlap subchannels 1-2");
            assert_eq!(sel.threshold_dbm, c.rsrp_threshold_dbm);
        }
    }

    #[test]
    fn the_threshold_rises_until_a_fifth_of_the_candidates_remain() {
        let c = SpsConfig::default();
        let mut m = SpsMac::new(&c, 300, 10.0);
        // Every candidate announced by someone: two UEs on each phase 0..99 (subchannels
        // 0-1 and 2-3 overlap every position), RSRP from -60 dBm down in 0.5 dB steps,
        // all above the initial -110 dBm.
        let re = 10.0 * (12.0 * 10.0 * 2.0f64).log10();
        for ph in 0..100u64 {
            for (k, x) in [(0u32, 0u16), (1, 2)] {
                let rsrp = -60.0 - 0.5 * ph as f64;
                m.observe(&sensed(ph as u32 * 2 + k, 1000 + ph, x, 2, rsrp + re));
            }
        }
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        m.grant(subframe_start(1100), &mut rng);
        let sel = m.last.unwrap();
        // -110, -107, -104, -101 free 0, 0, 12, 18 phases; -98 frees phases 76..99: 24
        // phases x 4 positions = 96 >= 20 % of 400.
        assert_eq!(sel.threshold_dbm, -98.0, "{sel:?}");
        assert_eq!(sel.remaining, 96, "{sel:?}");
        assert!((76..100).contains(&(sel.chosen.0 % 100)), "{sel:?}");
    }

    #[test]
    fn the_counter_expires_and_reselects_with_probability_one_minus_p_keep() {
        for p_keep in [0.0, 0.5, 0.8] {
            let c = SpsConfig { p_keep, ..SpsConfig::default() };
            let mut m = SpsMac::new(&c, 300, 10.0);
            let mut rng = ChaCha8Rng::seed_from_u64(9);
            let mut t = SimTime::ZERO;
            let mut changes = 0;
            let mut last: Option<(u64, u16)> = None;
            let mut txs = 0u64;
            while m.expiries < 20_000 {
                let g = m.grant(t, &mut rng);
                m.on_own_tx(g.subframe);
                txs += 1;
                let key = (g.subframe % 100, g.subchannel);
                if last.is_some_and(|l| l != key) {
                    changes += 1;
                }
                last = Some(key);
                t = subframe_start(g.subframe) + SimDuration::from_micros(10);
            }
            // Every reselection after the first is an expiry that did not keep; its own
            // subframe is excluded (half duplex), so every reselection moves the phase.
            let frac = (m.reselections - 1) as f64 / m.expiries as f64;
            let sd = (p_keep * (1.0 - p_keep) / m.expiries as f64).sqrt();
            assert!((frac - (1.0 - p_keep)).abs() <= 4.0 * sd + 1e-12, "p_keep {p_keep}: {frac}");
            assert_eq!(changes, m.reselections - 1, "each reselection moved the resource");
            // Counter uniform in [5, 15]: 10 transmissions per expiry on average.
            let per = txs as f64 / m.expiries as f64;
            assert!((per - 10.0).abs() < 0.1, "{per}");
        }
    }
}
