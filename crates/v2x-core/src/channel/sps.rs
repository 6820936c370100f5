//! The LTE-V2X sidelink radio: subframes and subchannels, each transmission's SINR
//! over its subchannels and its SCI, and the sensing reports SPS vehicles select from.

use super::*;

/// The LTE-V2X sidelink front-end: subframes, subchannels, and their noise.
#[derive(Debug, Clone, Copy)]
pub(super) struct SpsRadio {
    pub(super) subchannels: u16,
    /// Noise power in one subchannel [mW].
    pub(super) sub_noise_mw: f64,
    /// SINR thresholds of the data and of the SCI (linear).
    pub(super) th: f64,
    pub(super) sci_th: f64,
}

impl SpsRadio {
    pub(super) fn new(sc: &Scenario) -> Option<SpsRadio> {
        sc.sps.as_ref().map(|c| {
            let bw_hz = f64::from(c.rbs_per_subchannel) * 180e3;
            let noise_dbm = sc.noise_density_dbm_hz + sc.noise_figure_db + 10.0 * bw_hz.log10();
            SpsRadio {
                subchannels: c.subchannels as u16,
                sub_noise_mw: crate::phy::dbm_to_mw(noise_dbm),
                th: sc.phy.sinr_threshold_lin,
                sci_th: crate::phy::dbm_to_mw(c.sci_sinr_threshold_db),
            }
        })
    }
}

impl ChannelEngine {
    /// Put every LTE-V2X transmission of the subframe starting at `t` on air, and decide
    /// each reception at once: all of them start and end together. The SINR of a
    /// transmission over its subchannels counts the others' power on the subchannels they
    /// share (each spread evenly over its own), plus the noise of its band; a receiver
    /// transmitting in the subframe receives nothing (half duplex).
    pub(super) fn start_subframe(&mut self, batch: &[NodeId], t: SimTime) {
        let Some(r) = self.sps else { return };
        self.ensure_positions(t);
        if batch.len() >= 2 {
            self.stats.same_slot_starts += batch.len() as u64;
        }
        let first_new = self.air.len();
        for &i in batch {
            self.put_on_air(i, t);
        }
        let n = self.radios.len();
        let grants: Vec<SpsGrant> = self.air[first_new..].iter().map(|f| f.req.sps.expect("an SPS frame")).collect();
        let k = grants.len();
        for a in 0..k {
            for gb in &grants[a + 1..] {
                let ga = grants[a];
                if crate::mac::sps::overlap(ga.subchannel, ga.subchannels, gb.subchannel, gb.subchannels) > 0 {
                    self.stats.resource_overlaps += 1;
                }
            }
        }
        let mut p = vec![0.0; k];
        for f in &mut self.air[first_new..] {
            f.links.sinr.clear();
            f.links.sinr.resize(n, 0.0);
            f.links.sci.clear();
            f.links.sci.resize(n, false);
        }
        for j in 0..n {
            for (m, f) in self.air[first_new..].iter().enumerate() {
                p[m] = f.links.mw[j];
            }
            let transmitting = self.on_air[j];
            for a in 0..k {
                let f = &mut self.air[first_new + a];
                if f.tx as usize == j {
                    continue;
                }
                let ga = grants[a];
                let la = f64::from(ga.subchannels.max(1));
                let noise = la * r.sub_noise_mw;
                let (mut i_band, mut i_sci) = (0.0, 0.0);
                for (b, gb) in grants.iter().enumerate() {
                    if b != a {
                        let per = p[b] / f64::from(gb.subchannels.max(1));
                        i_band += per
                            * f64::from(crate::mac::sps::overlap(
                                ga.subchannel,
                                ga.subchannels,
                                gb.subchannel,
                                gb.subchannels,
                            ));
                        i_sci +=
                            per * f64::from(crate::mac::sps::overlap(ga.subchannel, 1, gb.subchannel, gb.subchannels));
                    }
                }
                let sinr = p[a] / (noise + i_band);
                let alone = p[a] / noise < r.th;
                // A transmitting receiver senses nothing in the subframe: marked -1.
                f.links.sinr[j] = if transmitting { -1.0 } else { sinr };
                f.links.sci[j] = !transmitting && (p[a] / la) / (r.sub_noise_mw + i_sci) >= r.sci_th;
                f.links.outcome[j] = if alone {
                    RxOutcome::BelowSnr
                } else if transmitting {
                    RxOutcome::HalfDuplex
                } else if sinr >= r.th {
                    RxOutcome::Decoded
                } else {
                    RxOutcome::SinrCollision
                };
            }
        }
        self.update_sensing(t);
    }
}
