//! The air: frames put on air with every link's distance, LOS state and received power
//! (path loss, shadowing and fast fading; evaluated in the calling thread or on a [`LinkPool`]), the summed powers kept with
//! bounded drift, and each reception decided at the frame's end: half duplex, lock,
//! capture, SNR and the minimum SINR over the frame.

use super::*;
use rand::Rng;

/// With a link pool set ([`set_link_pool`]), frames of scenarios with at least this
/// many nodes have their links evaluated in one piece per worker of the pool; smaller
/// ones in the calling thread. The results do not depend on it: every link draws from
/// its own counter-based stream.
pub const PARALLEL_MIN_NODES: usize = 384;

/// A contiguous piece of one frame's links, receivers `first..first + mw.len()`: what
/// one worker of a [`LinkPool`] evaluates.
#[derive(Debug)]
pub struct LinkPiece<'a> {
    /// The first receiver of the piece.
    pub first: usize,
    /// Received power per receiver [mW] (written).
    pub mw: &'a mut [f64],
    /// Line of sight per receiver (written).
    pub los: &'a mut [bool],
    /// Distance per receiver [m] (read).
    pub distance_m: &'a [f64],
}

/// Workers that evaluate the pieces of a frame's links side by side. The core has no
/// threads of its own: the binary provides a pool (on rayon) when `--link-threads` asks
/// for more than one. Every piece draws from its own links' streams, so the results
/// are the same for any pool.
pub trait LinkPool: Send + Sync {
    /// Workers (a frame is cut into this many pieces).
    fn workers(&self) -> usize;
    /// Call `f` on every piece, each once, in any order, on any worker; return when
    /// all are done.
    fn for_each(&self, pieces: &mut [LinkPiece<'_>], f: &(dyn Fn(&mut LinkPiece<'_>) + Sync));
}

pub(super) static LINK_POOL: std::sync::RwLock<Option<Arc<dyn LinkPool>>> = std::sync::RwLock::new(None);

/// The pool that engines built from now on evaluate links on (None, the default: the
/// calling thread). Measured on a 2-core VM, handing out the links of every frame costs
/// more than it saves (docs/performance.md), so this is opt-in (`run --link-threads`).
pub fn set_link_pool(pool: Option<Arc<dyn LinkPool>>) {
    if let Ok(mut p) = LINK_POOL.write() {
        *p = pool;
    }
}

/// Fewest links per parallel work item (each thread gets one piece of a frame).
const LINK_CHUNK_MIN: usize = 64;

/// The summed received powers are maintained by adding each frame's powers when it
/// starts and subtracting them when it ends; every this many frame ends they are
/// recomputed exactly from the frames on air, which bounds the rounding drift (see
/// [`ChannelEngine::interference_drift`]).
pub const RESYNC_EVERY_ENDS: u32 = 64;

impl ChannelEngine {
    /// Evaluate the links of a frame from node `i` (its `tx_seq`-th transmission) at
    /// `tx_mw` to every node: distance, LOS state and received power.
    pub(super) fn eval_links(&mut self, i: NodeId, tx_seq: u64, tx_mw: f64, t: SimTime, links: &mut Links) {
        let n = self.radios.len();
        let iu = i as usize;
        let (xi, yi) = (self.xs[iu], self.ys[iu]);
        links.mw.resize(n, 0.0);
        links.distance_m.resize(n, 0.0);
        links.los.resize(n, true);
        links.outcome.clear();
        links.outcome.resize(n, RxOutcome::BelowSnr);
        // Distances: a loop the compiler vectorises.
        for ((d, &x), &y) in links.distance_m.iter_mut().zip(&self.xs).zip(&self.ys) {
            let (dx, dy) = (x - xi, y - yi);
            *d = (dx * dx + dy * dy).sqrt();
        }
        let fk = frame_key(self.link_key, i, tx_seq);
        let prop = &self.sc.propagation;
        let same_street = prop.model() == crate::config::LosModel::SameStreet;
        if self.link_mem.is_empty() {
            let grid = &self.sc.grid;
            let (xs, ys) = (&self.xs, &self.ys);
            let chunk = |j0: usize, mw: &mut [f64], los: &mut [bool], dist: &[f64]| {
                for (k, ((m, l), &d)) in mw.iter_mut().zip(los.iter_mut()).zip(dist).enumerate() {
                    let j = j0 + k;
                    let same = same_street && grid.same_street((xi, yi), (xs[j], ys[j]));
                    let mut rng = LinkRng::new(fk, j as u32);
                    let (los, gain) = prop.draw_gain(d, same, &mut rng);
                    *l = los;
                    *m = tx_mw * gain * prop.fade(d, &mut rng);
                }
            };
            match self.parallel.as_ref().filter(|(pool, m)| n >= *m && pool.workers() > 1) {
                Some((pool, _)) => {
                    // One piece per worker: the fewer hand-offs per frame, the better.
                    let size = n.div_ceil(pool.workers()).max(LINK_CHUNK_MIN);
                    let mut pieces: Vec<LinkPiece<'_>> = links
                        .mw
                        .chunks_mut(size)
                        .zip(links.los.chunks_mut(size))
                        .zip(links.distance_m.chunks(size))
                        .enumerate()
                        .map(|(c, ((mw, los), distance_m))| LinkPiece { first: c * size, mw, los, distance_m })
                        .collect();
                    pool.for_each(&mut pieces, &|p: &mut LinkPiece<'_>| chunk(p.first, p.mw, p.los, p.distance_m));
                }
                None => chunk(0, &mut links.mw, &mut links.los, &links.distance_m),
            }
        } else {
            // Correlated channel: each link updates its pair's memory (serial).
            let odo_i = self.odo[iu].at(t);
            for j in 0..n {
                if j == iu {
                    continue;
                }
                let d = links.distance_m[j];
                let same = same_street && self.sc.grid.same_street((xi, yi), (self.xs[j], self.ys[j]));
                let mut rng = LinkRng::new(fk, j as u32);
                let mem = &mut self.link_mem[pair_index(iu, j)];
                let (los, gain) = prop.draw_gain_correlated(mem, odo_i + self.odo[j].at(t), d, same, &mut rng);
                links.los[j] = los;
                links.mw[j] = tx_mw * gain * prop.fade(d, &mut rng);
            }
        }
        if let Some(trace) = &self.sc.trace {
            // A trace vehicle hears a frame only if it entered before it starts.
            trace.ensure(t);
            let roster = trace.roster();
            for (j, m) in links.mw.iter_mut().enumerate().take(trace.slots()) {
                if !roster.span(j as NodeId).is_some_and(|(a, b)| a < t && t <= b) {
                    *m = 0.0;
                }
            }
        }
        links.mw[iu] = 0.0;
        links.distance_m[iu] = 0.0;
        links.los[iu] = true;
        links.outcome[iu] = RxOutcome::Own;
    }

    /// Put node `i`'s pending request on air at `t`: its links, the summed powers, the
    /// metrics, `TxStarted`, and its end (its airtime; one subframe for an SPS grant).
    pub(super) fn put_on_air(&mut self, i: NodeId, t: SimTime) {
        let p = self.radios[i as usize].pending.take().expect("a queued start has a request");
        let id = self.next_frame_id;
        self.next_frame_id += 1;
        let r = &mut self.radios[i as usize];
        let tx_seq = r.tx_seq;
        r.tx_seq += 1;
        let tx_mw = crate::phy::dbm_to_mw(p.req.tx_power_dbm);
        let mut links = self.link_pool.pop().unwrap_or_default();
        self.eval_links(i, tx_seq, tx_mw, t, &mut links);
        for ((tot, ops), &m) in self.total_mw.iter_mut().zip(self.ops_mw.iter_mut()).zip(&links.mw) {
            *tot += m;
            *ops += m;
        }
        self.ops_since_resync += 1;
        let airtime = if p.req.sps.is_some() {
            crate::mac::sps::SUBFRAME
        } else if p.req.frame.air_bytes == self.sc.beacon_bytes {
            self.sc.phy.airtime
        } else {
            self.sc.phy.airtime_for(p.req.frame.air_bytes)
        };
        let end = t + airtime.max(crate::time::SimDuration(1));
        if let Some(tap) = &mut self.tap {
            tap.events.push(crate::stream::StreamEvent::OnAir(Box::new(crate::stream::AirFrame {
                t,
                end,
                sender: i,
                tx_seq,
                frame: p.req.frame,
                tx_power_dbm: p.req.tx_power_dbm,
                payload: p.req.payload.clone(),
            })));
        }
        self.metrics.on_tx_start(i, &p.req.frame, p.req.cw, t);
        self.out.push((i, Downlink::TxStarted { req_id: p.req.req_id, t }));
        self.air.push(OnAir { id, tx: i, tx_seq, req: p.req, start: t, links });
        self.radios[i as usize].transmitting = Some(id);
        self.on_air[i as usize] = true;
        self.ends.push(Reverse((end, id)));
    }

    pub(super) fn start_frames(&mut self, batch: &[NodeId], t: SimTime) {
        self.ensure_positions(t);
        if batch.len() >= 2 {
            self.stats.same_slot_starts += batch.len() as u64;
        }
        let n = self.radios.len();
        let first_new = self.air.len();
        for &i in batch {
            self.put_on_air(i, t);
        }
        let min_rx = crate::phy::dbm_to_mw(self.sc.phy.min_rx_dbm);
        let phy = self.sc.phy;
        for &i in batch {
            self.starting[i as usize] = true;
        }
        // The receivers with something to decide: with one new frame, those starting,
        // locked, or able to detect it (the common case, an idle receiver that cannot,
        // keeps the outcome "below SNR" and has no SINR to update), found in a tight loop
        // first and then handled in node order.
        let mut work = std::mem::take(&mut self.changed);
        work.clear();
        if first_new + 1 == self.air.len() {
            let (starting, locks, mw) = (&self.starting[..n], &self.locks[..n], &self.air[first_new].links.mw[..n]);
            for j in 0..n {
                if starting[j] | locks[j].is_some() || (mw[j] >= min_rx) {
                    work.push(j as u32);
                }
            }
        } else {
            work.extend(0..n as u32);
        }
        for &j in &work {
            let j = j as usize;
            if self.starting[j] {
                // Half duplex: whatever it was receiving is lost, and so are the new frames.
                if let Some(lock) = self.locks[j].take() {
                    if let Some(f) = self.air.iter_mut().find(|f| f.id == lock.frame) {
                        f.links.outcome[j] = RxOutcome::HalfDuplex;
                    }
                }
                for f in &mut self.air[first_new..] {
                    if f.tx as usize != j {
                        f.links.outcome[j] =
                            if f.links.mw[j] < min_rx { RxOutcome::BelowSnr } else { RxOutcome::HalfDuplex };
                    }
                }
                continue;
            }
            let lock = &mut self.locks[j];
            // Not starting now: transmitting means an older frame.
            let already_tx = self.on_air[j];
            // Candidates to lock on: the strongest new frame that clears the SNR threshold;
            // a receiver already locked is busy (unless a new frame captures it).
            let mut best: Option<(usize, f64)> = None;
            let mut capture: Option<(usize, f64)> = None;
            let capture_floor = match *lock {
                Some(l) if phy.capture && t.saturating_since(l.start) < phy.capture_window => {
                    Some(l.mw * phy.capture_margin_lin)
                }
                _ => None,
            };
            for (k, f) in self.air[first_new..].iter_mut().enumerate() {
                let mw = f.links.mw[j];
                let o = &mut f.links.outcome[j];
                if mw < min_rx {
                    *o = RxOutcome::BelowSnr;
                } else if already_tx {
                    *o = RxOutcome::HalfDuplex;
                } else if lock.is_some() {
                    *o = RxOutcome::ReceiverBusy;
                    if capture_floor.is_some_and(|c| mw >= c) && capture.is_none_or(|(_, b)| mw > b) {
                        capture = Some((k, mw));
                    }
                } else {
                    *o = RxOutcome::SinrCollision;
                    if best.is_none_or(|(_, b)| mw > b) {
                        best = Some((k, mw));
                    }
                }
            }
            if let Some((k, _)) = capture {
                // The stronger frame takes the receiver; the one it was on is lost.
                if let Some(old) = lock.take() {
                    if let Some(f) = self.air.iter_mut().find(|f| f.id == old.frame) {
                        f.links.outcome[j] = RxOutcome::SinrCollision;
                    }
                }
                best = Some((k, 0.0));
            }
            if let Some((k, _)) = best {
                let f = &mut self.air[first_new + k];
                f.links.outcome[j] = RxOutcome::Locked;
                *lock = Some(Lock { frame: f.id, max_interference_mw: 0.0, start: t, mw: f.links.mw[j] });
            }
            // Minimum SINR of the locked frame: the interference is everything on air at
            // this receiver but the locked frame, from the maintained total (O(1)).
            if let Some(l) = lock.as_mut() {
                let interference = (self.total_mw[j] - l.mw).max(0.0);
                l.max_interference_mw = l.max_interference_mw.max(interference);
            }
        }
        self.changed = work;
        for &i in batch {
            self.starting[i as usize] = false;
        }
        self.update_sensing(t);
    }

    pub(super) fn end_frame(&mut self, id: u64, t: SimTime) {
        let Some(pos) = self.air.iter().position(|f| f.id == id) else { return };
        let mut f = self.air.remove(pos);
        self.ends_since_resync += 1;
        if self.air.is_empty() {
            // Exact zero when nothing is on air: no rounding residue survives.
            self.total_mw.iter_mut().for_each(|x| *x = 0.0);
            self.ops_mw.iter_mut().for_each(|x| *x = 0.0);
            self.ops_since_resync = 0;
            self.ends_since_resync = 0;
        } else if self.ends_since_resync >= RESYNC_EVERY_ENDS {
            self.resync_totals();
        } else {
            for ((tot, ops), &m) in self.total_mw.iter_mut().zip(self.ops_mw.iter_mut()).zip(&f.links.mw) {
                *tot -= m;
                *ops += m;
            }
            self.ops_since_resync += 1;
        }
        let tx = f.tx as usize;
        self.radios[tx].transmitting = None;
        self.on_air[tx] = false;
        self.out.push((f.tx, Downlink::TxEnded { req_id: f.req.req_id, t }));
        let th = self.sc.phy.sinr_threshold_lin;
        let noise = self.sc.phy.noise_mw;
        let curve = self.sc.phy.curve;
        // A frame weaker than this could not be decoded even alone: whatever else
        // happened at the receiver, its loss is "below SNR". (With the error curve, a
        // locked frame's loss is "below SNR" when its draw would have failed alone.)
        let min_rx = crate::phy::dbm_to_mw(self.sc.phy.min_rx_dbm);
        let alone_mw = if curve.is_some() { min_rx } else { (th * noise).max(min_rx) };
        let decode_fk = frame_key(self.decode_key, f.tx, f.tx_seq);
        let grant = f.req.sps;
        let vehicles = self.sc.vehicles as usize;
        let Links { mw, distance_m, los, outcome, sinr, sci } = &mut f.links;
        let sps = grant.zip(self.sps);
        let gone = |j: usize| self.sc.trace_span(j as NodeId, t).is_some_and(|(_, last)| t > last);
        for j in 0..mw.len() {
            if j == tx || self.down[j] || gone(j) {
                continue;
            }
            if sps.is_none() && outcome[j] == RxOutcome::BelowSnr {
                // The common case (not detected): nothing to decide or deliver.
                continue;
            }
            if let Some((g, r)) = sps {
                // Decided when the subframe began. What the radio sensed goes to every
                // vehicle that could measure it (at most 10 dB under its band's noise).
                if j < vehicles && sinr[j] >= 0.0 && mw[j] >= 0.1 * f64::from(g.subchannels) * r.sub_noise_mw {
                    self.out.push((
                        j as NodeId,
                        Downlink::Sensed(SensedTx {
                            t,
                            sender: f.tx,
                            grant: g,
                            rx_power_dbm: mw_to_dbm(mw[j]),
                            sci_decoded: sci[j],
                        }),
                    ));
                }
                if outcome[j] == RxOutcome::Decoded {
                    self.out.push((
                        j as NodeId,
                        Downlink::Rx(RxInfo {
                            t,
                            frame: f.req.frame,
                            rx_power_dbm: mw_to_dbm(mw[j]),
                            sinr_db: mw_to_dbm(sinr[j]),
                            distance_m: distance_m[j],
                            los: los[j],
                            payload: None,
                        }),
                    ));
                }
                continue;
            }
            let mut o = outcome[j];
            let mut sinr_lin = 0.0;
            if o == RxOutcome::Locked {
                let lock = &mut self.locks[j];
                match *lock {
                    Some(l) if l.frame == id => {
                        *lock = None;
                        sinr_lin = l.mw / (noise + l.max_interference_mw);
                        o = match curve {
                            None if sinr_lin >= th => RxOutcome::Decoded,
                            None => RxOutcome::SinrCollision,
                            Some(mcs) => {
                                // One uniform draw decides at the minimum SINR and says
                                // whether the frame would have been lost alone (at its SNR).
                                let u: f64 = LinkRng::new(decode_fk, j as u32).random();
                                let bytes = f.req.frame.air_bytes;
                                if u < mcs.frame_success(sinr_lin, bytes) {
                                    RxOutcome::Decoded
                                } else if u >= mcs.frame_success(l.mw / noise, bytes) {
                                    RxOutcome::BelowSnr
                                } else {
                                    RxOutcome::SinrCollision
                                }
                            }
                        };
                    }
                    _ => o = RxOutcome::HalfDuplex,
                }
            }
            if o != RxOutcome::Decoded && mw[j] < alone_mw {
                o = RxOutcome::BelowSnr;
            }
            outcome[j] = o;
            if o == RxOutcome::Decoded {
                self.out.push((
                    j as NodeId,
                    Downlink::Rx(RxInfo {
                        t,
                        frame: f.req.frame,
                        rx_power_dbm: mw_to_dbm(mw[j]),
                        sinr_db: mw_to_dbm(sinr_lin),
                        distance_m: distance_m[j],
                        los: los[j],
                        payload: f.req.payload.clone(),
                    }),
                ));
            }
        }
        match &self.sc.trace {
            Some(trace) => {
                // Trace vehicles absent over the frame are no receivers of it.
                let mut skip = std::mem::take(&mut self.skip);
                skip.clear();
                skip.extend_from_slice(&self.down);
                trace.ensure(t);
                let roster = trace.roster();
                for (j, s) in skip.iter_mut().enumerate().take(trace.slots()) {
                    *s |= !roster.span(j as NodeId).is_some_and(|(a, b)| a < f.start && t <= b);
                }
                self.metrics.on_frame_end(&f.req.frame, f.tx, distance_m, outcome, &skip, f.start, t);
                self.skip = skip;
            }
            None => self.metrics.on_frame_end(&f.req.frame, f.tx, distance_m, outcome, &self.down, f.start, t),
        }
        self.link_pool.push(f.links);
    }

    /// Recompute the summed powers exactly from the frames on air (in air order), and
    /// restart the drift accounting.
    pub(super) fn resync_totals(&mut self) {
        self.total_mw.iter_mut().for_each(|x| *x = 0.0);
        for f in &self.air {
            for (tot, &m) in self.total_mw.iter_mut().zip(&f.links.mw) {
                *tot += m;
            }
        }
        self.ops_mw.copy_from_slice(&self.total_mw);
        self.ops_since_resync = 0;
        self.ends_since_resync = 0;
    }

    /// The rounding drift of the maintained summed powers: (the largest difference
    /// between a node's maintained total and its exact recomputation from the frames
    /// on air [mW], the bound it must stay within [mW]). The bound is the classical
    /// one for recursive summation, γ_k·Σ|x| with γ_k = k·u/(1 − k·u), u = 2⁻⁵³, k the
    /// additions since the last recomputation plus the frames on air, and Σ|x| the
    /// magnitudes added and subtracted since then plus those of the recomputation.
    /// Recomputations happen every [`RESYNC_EVERY_ENDS`] frame ends and whenever the
    /// air empties, so k stays bounded; the largest relative error the drift can cause
    /// in an SINR is the bound over the noise floor.
    pub fn interference_drift(&self) -> (f64, f64) {
        let k = (self.ops_since_resync + self.air.len() as u64 + 1) as f64;
        let u = f64::EPSILON / 2.0;
        let gamma = k * u / (1.0 - k * u);
        let (mut worst, mut bound) = (0.0f64, 0.0f64);
        for j in 0..self.total_mw.len() {
            let exact: f64 = self.air.iter().map(|f| f.links.mw[j]).sum();
            let scale: f64 = self.ops_mw[j] + exact;
            let err = (self.total_mw[j] - exact).abs();
            if err - gamma * scale > worst - bound {
                worst = err;
                bound = gamma * scale;
            }
        }
        (worst, bound)
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    proptest! {
        /// A lock keeps the largest interference instead of the smallest SINR: the two
        /// give the same bits, because rounded addition and division are monotone.
        #[test]
        fn min_sinr_from_the_largest_interference_is_exact(
            mw in 1e-15f64..1e-3,
            noise in 1e-14f64..1e-9,
            interference in proptest::collection::vec(0f64..1e-3, 1..20),
        ) {
            let min_sinr = interference.iter().map(|&i| mw / (noise + i)).fold(f64::INFINITY, f64::min);
            let max_i = interference.iter().fold(0.0f64, |a, &i| a.max(i));
            prop_assert_eq!(min_sinr.to_bits(), (mw / (noise + max_i)).to_bits());
        }
    }
}
