//! LTE-V2X sidelink mode 4: sensing-based semi-persistent scheduling, the UE's side
//! (TS 36.213 § 14.1.1.6 resource selection, TS 36.321 § 5.14.1.1 reselection counter
//! and keep probability).
//!
//! Pure and deterministic: what the vehicle's radio sensed comes in as
//! [`SensedTx`] (from the channel's radio front-end), grants go out. The channel places
//! the transmission in its subframe and decides receptions.

use crate::config::SpsConfig;
use crate::protocol::{SensedTx, SpsGrant};
use crate::time::{SimDuration, SimTime};
use rand::Rng;
use std::collections::VecDeque;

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
    f64::from((12 * c.rbs_per_subchannel * u32::from(subchannels)).max(1))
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
    /// First subchannel and subchannels of the resource.
    subchannel: u16,
    subchannels: u16,
    /// Announced interval [ms].
    rri: u64,
    /// Subframe of the SCI (its phase modulo `rri` identifies the resource).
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
    /// Announced reservations, per sender: the latest SCI of each resource it used in
    /// the sensing window (a resource is its subchannels, interval and phase).
    heard: Vec<Vec<Heard>>,
    /// Sensed power per (subframe, subchannel) over the sensing window, a ring indexed
    /// by subframe modulo the window [mW].
    rssi: Vec<f64>,
    /// The subframe each ring row holds.
    rssi_tag: Vec<u64>,
    /// Subframes this UE transmitted in (it could not sense them), oldest first.
    own: VecDeque<u64>,
    /// 10·log10 of the resource elements of 0, 1, … subchannels (power → RSRP) [dB].
    re_db: Vec<f64>,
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
            rri: u64::from(SpsConfig::rri_ms(rate_hz).unwrap_or(100)),
            c: c.clone(),
            resv: None,
            heard: Vec::new(),
            rssi: vec![0.0; w * c.subchannels as usize],
            rssi_tag: vec![u64::MAX; w],
            own: VecDeque::new(),
            re_db: (0..=c.subchannels as u16).map(|l| 10.0 * resource_elements(c, l).log10()).collect(),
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
        let rri = u64::from(SpsConfig::rri_ms(rate_hz).unwrap_or(100));
        if rri != self.rri {
            self.rri = rri;
            self.resv = None;
        }
    }

    /// What the radio sensed of another UE's transmission.
    pub fn observe(&mut self, s: &SensedTx) {
        let w = u64::from(self.c.sensing_window_ms);
        let n = self.c.subchannels as usize;
        let sf = s.grant.subframe;
        let row = (sf % w) as usize;
        if self.rssi_tag[row] != sf {
            self.rssi_tag[row] = sf;
            self.rssi[row * n..(row + 1) * n].iter_mut().for_each(|x| *x = 0.0);
        }
        let g = s.grant;
        let per = crate::phy::dbm_to_mw(s.rx_power_dbm) / f64::from(g.subchannels.max(1));
        let end = (g.subchannel as usize + g.subchannels as usize).min(n);
        for x in (g.subchannel as usize)..end {
            self.rssi[row * n + x] += per;
        }
        if s.sci_decoded && g.rri_ms > 0 {
            let p = u64::from(g.rri_ms);
            let re_db = match self.re_db.get(g.subchannels as usize) {
                Some(&db) => db,
                None => 10.0 * resource_elements(&self.c, g.subchannels).log10(),
            };
            let rsrp_dbm = s.rx_power_dbm - re_db;
            let h = Heard { subchannel: g.subchannel, subchannels: g.subchannels, rri: p, subframe: sf, rsrp_dbm };
            let i = s.sender as usize;
            if self.heard.len() <= i {
                self.heard.resize(i + 1, Vec::new());
            }
            let mine = &mut self.heard[i];
            let same = |o: &Heard| {
                o.subchannel == h.subchannel && o.subchannels == h.subchannels && o.rri == p && o.subframe % p == sf % p
            };
            match mine.iter_mut().find(|o| same(o)) {
                Some(o) => *o = h,
                None => mine.push(h),
            }
        }
    }

    /// This UE transmitted in subframe `sf` (half duplex: it sensed nothing there).
    pub fn on_own_tx(&mut self, sf: u64) {
        if self.own.back() != Some(&sf) {
            self.own.push_back(sf);
        }
    }

    fn prune(&mut self, n: u64) {
        let w = u64::from(self.c.sensing_window_ms);
        let from = n.saturating_sub(w);
        while self.own.front().is_some_and(|&z| z < from) {
            self.own.pop_front();
        }
        for v in &mut self.heard {
            v.retain(|h| h.subframe >= from);
        }
    }

    fn draw_counter(&self, rng: &mut impl Rng) -> u32 {
        let (lo, hi) = self.c.counter_range(self.rri as u32);
        rng.random_range(lo..=hi)
    }

    /// The grant for a beacon generated at `now`: the next reserved subframe, after a
    /// keep-or-reselect draw if the counter expired, or a new selection.
    pub fn grant(&mut self, now: SimTime, rng: &mut impl Rng) -> SpsGrant {
        let n = subframe_at_or_after(now);
        let earliest = n + u64::from(self.c.t1_ms);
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
        let r = if let Some(r) = self.resv {
            r
        } else {
            self.reselections += 1;
            let r = self.select(n, rng);
            self.resv = Some(r);
            r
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
        // A resource in the subframe where the next beacon arrives (n + P) would carry
        // that beacon instead, every other period: the window ends at n + P - 1.
        let t2 = u64::from(c.t2_ms).min(p - 1).max(u64::from(c.t1_ms));
        let positions = (c.subchannels as u16).saturating_sub(self.len) + 1;
        let counter = self.draw_counter(rng);
        // Step 1: every single-subframe candidate in [n + T1, n + T2], index
        // (y - y0)·positions + x.
        let (y0, y1) = (n + u64::from(c.t1_ms), n + t2);
        let pos = positions as usize;
        let total = (y1 - y0 + 1) as usize * pos;
        let at = |i: usize| (y0 + (i / pos) as u64, (i % pos) as u16);
        // Step 3 (half duplex): subframes it did not monitor, repeated at P_step.
        let step = p.min(100);
        let mut own_out = vec![false; total];
        for &z in &self.own {
            for (i, o) in own_out.iter_mut().enumerate() {
                let y = at(i).0;
                *o |= y > z && (y - z) % step == 0;
            }
        }
        // Step 4's exclusions, per announced resource: the candidates whose next
        // `counter` occurrences meet one of its next occurrences on a shared subchannel.
        let len = self.len;
        let mut blocks: Vec<(f64, Vec<usize>)> = Vec::new();
        for h in self.heard.iter().flatten() {
            let xs: Vec<u16> = (0..positions).filter(|&x| overlap(x, len, h.subchannel, h.subchannels) > 0).collect();
            let mut hit = Vec::new();
            for y in y0..=y1 {
                let meets = if h.rri == p {
                    // Same interval: every occurrence of the candidate has its phase.
                    y > h.subframe && (y - h.subframe) % p == 0
                } else {
                    (0..u64::from(counter)).any(|j| {
                        let target = y + j * p;
                        target > h.subframe && (target - h.subframe) % h.rri == 0
                    })
                };
                if meets {
                    hit.extend(xs.iter().map(|&x| (y - y0) as usize * pos + x as usize));
                }
            }
            if !hit.is_empty() {
                blocks.push((h.rsrp_dbm, hit));
            }
        }
        // Raising the threshold while too few remain (step 5).
        let want = ((c.min_candidate_fraction * total as f64).ceil() as usize).max(1);
        let mut th = c.rsrp_threshold_dbm;
        let mut out = vec![false; total];
        let mut rounds = 0;
        let mut remaining: Vec<(u64, u16)>;
        loop {
            out.copy_from_slice(&own_out);
            for (rsrp, hit) in &blocks {
                if *rsrp > th {
                    for &i in hit {
                        out[i] = true;
                    }
                }
            }
            remaining = (0..total).filter(|&i| !out[i]).map(at).collect();
            rounds += 1;
            if remaining.len() >= want || rounds > 100 {
                break;
            }
            th += c.rsrp_step_db;
        }
        if remaining.is_empty() {
            remaining = (0..total).filter(|&i| !own_out[i]).map(at).collect();
        }
        if remaining.is_empty() {
            remaining = (0..positions).map(|x| (n + u64::from(c.t1_ms), x)).collect();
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
        let w = u64::from(self.c.sensing_window_ms);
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
            sum / f64::from(count)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::protocol::NodeId;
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
            assert_eq!(sel.total, 396, "99 subframes x 4 positions");
            // The other's next reservations are subframes 2037, 2137, …: none overlaps.
            let same_phase = g.subframe % 100 == 37;
            assert!(!(same_phase && overlap(g.subchannel, 2, 1, 2) > 0), "seed {seed}: chose {g:?}");
            assert_eq!(sel.remaining, 396 - 3, "three positions at phase 37 overlap subchannels 1-2");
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
        // phases x 4 positions = 96 >= 20 % of 396.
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
