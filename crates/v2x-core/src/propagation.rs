//! Channel propagation: log-distance path loss with LOS/NLOS states and shadowing,
//! either drawn afresh for every frame (`iid`) or evolving with the distance the two
//! ends of a link have moved (`correlated`, see [`LinkMemory`]), and fast fading
//! (Rayleigh or Nakagami-m, [`Propagation::fade`]) drawn per frame on top.

use crate::config::{Fading, LosModel, PropagationConfig, Shadowing};
use rand::Rng;
use rand_distr::{Distribution, Exp1, Gamma, StandardNormal};

/// Parameters of one propagation state.
#[derive(Debug, Clone, Copy)]
struct StateParams {
    exponent: f64,
    sigma_db: f64,
    /// Hoisted for the linear gain: −PL(d0)·ln10/10 + n·ln(d0), so that
    /// ln gain = `ln_gain_d0` − n·ln(d) − σ·z·ln10/10.
    ln_gain_d0: f64,
    /// σ·ln10/10 [neper per standard deviation].
    sigma_np: f64,
}

/// ln(10)/10: dB to neper of power.
const DB_NP: f64 = std::f64::consts::LN_10 / 10.0;

impl StateParams {
    fn new(exponent: f64, sigma_db: f64, pl_d0_db: f64, d0_m: f64) -> StateParams {
        StateParams {
            exponent,
            sigma_db,
            ln_gain_d0: -pl_d0_db * DB_NP + exponent * d0_m.ln(),
            sigma_np: sigma_db * DB_NP,
        }
    }
}

/// The propagation model of a scenario.
#[derive(Debug, Clone)]
pub struct Propagation {
    pl_d0_db: f64,
    d0_m: f64,
    los: StateParams,
    nlos: StateParams,
    model: LosModel,
    a: f64,
    /// ln(a), hoisted: below ln(a)/b the TR 37.885 curve is capped at 1.
    ln_a: f64,
    b_per_m: f64,
    shadowing: Shadowing,
    decorrelation_m: f64,
    fading: FadingParams,
}

/// The fast-fading model with its distributions built once.
#[derive(Debug, Clone)]
enum FadingParams {
    None,
    Rayleigh,
    /// (d1 [m], d2 [m], and the Gamma(m, 1/m) power gains of the three distance steps).
    Nakagami {
        d1_m: f64,
        d2_m: f64,
        m: [f64; 3],
        gain: [Gamma<f64>; 3],
    },
}

/// What a link remembers between frames in the `correlated` mode: the LOS state and
/// the standardised shadowing of its last frame, and where its two ends were then
/// (as the sum of their odometers). 16 bytes per unordered node pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkMemory {
    /// Sum of the odometers of the two ends at the last frame [m]; NaN: never drawn.
    pub odo_m: f64,
    /// Standardised shadowing of the last frame (zero mean, unit variance).
    pub z: f32,
    /// LOS state of the last frame.
    pub los: bool,
}

impl LinkMemory {
    /// A link that has carried no frame yet.
    pub const FRESH: LinkMemory = LinkMemory { odo_m: f64::NAN, z: 0.0, los: false };
}

/// The distance step of the Nakagami shape: 0 below `d1_m`, 1 below `d2_m`, else 2
/// (ns-3's `NakagamiPropagationLossModel` steps).
#[inline]
fn nakagami_step(distance_m: f64, d1_m: f64, d2_m: f64) -> usize {
    if distance_m < d1_m {
        0
    } else if distance_m < d2_m {
        1
    } else {
        2
    }
}

/// One realised link: its state and loss.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkDraw {
    /// Line of sight.
    pub los: bool,
    /// Path loss including shadowing [dB].
    pub path_loss_db: f64,
}

impl Propagation {
    /// Build from the config.
    pub fn new(c: &PropagationConfig) -> Propagation {
        Propagation {
            pl_d0_db: c.pl_d0_db,
            d0_m: c.d0_m,
            los: StateParams::new(c.los_exponent, c.los_sigma_db, c.pl_d0_db, c.d0_m),
            nlos: StateParams::new(c.nlos_exponent, c.nlos_sigma_db, c.pl_d0_db, c.d0_m),
            model: c.los_model,
            a: c.tr37885_a,
            ln_a: c.tr37885_a.ln(),
            b_per_m: c.tr37885_b_per_m,
            shadowing: c.shadowing,
            decorrelation_m: c.decorrelation_m,
            fading: match c.fading {
                Fading::None => FadingParams::None,
                Fading::Rayleigh => FadingParams::Rayleigh,
                Fading::Nakagami => {
                    let m = [c.nakagami_m0, c.nakagami_m1, c.nakagami_m2];
                    // The config allows m in [0.5, 100]: a valid shape and scale.
                    let gain = m.map(|m| Gamma::new(m, 1.0 / m).expect("nakagami_m validated to [0.5, 100]"));
                    FadingParams::Nakagami { d1_m: c.nakagami_d1_m, d2_m: c.nakagami_d2_m, m, gain }
                }
            },
        }
    }

    /// The Nakagami shape m at `distance_m` (1 for Rayleigh, None without fading).
    pub fn fading_m(&self, distance_m: f64) -> Option<f64> {
        match &self.fading {
            FadingParams::None => None,
            FadingParams::Rayleigh => Some(1.0),
            FadingParams::Nakagami { d1_m, d2_m, m, .. } => Some(m[nakagami_step(distance_m, *d1_m, *d2_m)]),
        }
    }

    /// The fast-fading power gain of one frame on one link (mean 1): 1 without a draw
    /// when fading is off, so the paper's runs use their streams as before; otherwise
    /// drawn after the LOS and shadowing draws from the link's own stream.
    #[inline]
    pub fn fade<R: Rng>(&self, distance_m: f64, rng: &mut R) -> f64 {
        match &self.fading {
            FadingParams::None => 1.0,
            FadingParams::Rayleigh => Exp1.sample(rng),
            FadingParams::Nakagami { d1_m, d2_m, gain, .. } => {
                gain[nakagami_step(distance_m, *d1_m, *d2_m)].sample(rng)
            }
        }
    }

    /// The shadowing mode.
    pub fn shadowing(&self) -> Shadowing {
        self.shadowing
    }

    /// The LOS model in use.
    pub fn model(&self) -> LosModel {
        self.model
    }

    /// P_LOS(d) of the model (for `same-street`, the caller decides; this returns 1).
    pub fn p_los(&self, distance_m: f64) -> f64 {
        match self.model {
            LosModel::Tr37885 => (self.a * (-self.b_per_m * distance_m).exp()).min(1.0),
            LosModel::AlwaysLos | LosModel::SameStreet => 1.0,
            LosModel::AlwaysNlos => 0.0,
        }
    }

    /// The LOS state of one link: one uniform draw for the TR 37.885 curve (skipping
    /// the `exp` where the curve is capped at 1), none for the fixed models.
    #[inline]
    fn draw_los<R: Rng>(&self, distance_m: f64, same_street: bool, rng: &mut R) -> bool {
        match self.model {
            LosModel::Tr37885 => {
                let p = if distance_m * self.b_per_m <= self.ln_a { 1.0 } else { self.p_los(distance_m) };
                let u: f64 = rng.random();
                u < p
            }
            LosModel::AlwaysLos => true,
            LosModel::AlwaysNlos => false,
            LosModel::SameStreet => same_street,
        }
    }

    /// Mean path loss without shadowing [dB]; distances below d0 are clamped to d0.
    pub fn mean_path_loss_db(&self, distance_m: f64, los: bool) -> f64 {
        let s = if los { self.los } else { self.nlos };
        let d = distance_m.max(self.d0_m);
        self.pl_d0_db + 10.0 * s.exponent * (d / self.d0_m).log10()
    }

    /// Distance at which the mean path loss equals `loss_db` [m].
    pub fn range_for_loss_m(&self, loss_db: f64, los: bool) -> f64 {
        let s = if los { self.los } else { self.nlos };
        self.d0_m * 10f64.powf((loss_db - self.pl_d0_db) / (10.0 * s.exponent))
    }

    /// Draw the state and loss of one link. `same_street` is only used by that model.
    /// The draws are taken in a fixed order (LOS uniform, then shadowing normal) so
    /// that a link's outcome depends only on its own stream.
    #[inline]
    pub fn draw<R: Rng>(&self, distance_m: f64, same_street: bool, rng: &mut R) -> LinkDraw {
        let los = self.draw_los(distance_m, same_street, rng);
        let s = if los { self.los } else { self.nlos };
        let mut pl = self.mean_path_loss_db(distance_m, los);
        if s.sigma_db > 0.0 {
            let z: f64 = rng.sample(StandardNormal);
            pl += s.sigma_db * z;
        }
        LinkDraw { los, path_loss_db: pl }
    }
}

impl Propagation {
    /// The same draw as [`Propagation::draw`] (same stream use, same result up to
    /// rounding), returned as a linear gain 10^(−PL/10): one `ln` and one `exp`,
    /// for the channel's hot path.
    #[inline]
    pub fn draw_gain<R: Rng>(&self, distance_m: f64, same_street: bool, rng: &mut R) -> (bool, f64) {
        let los = self.draw_los(distance_m, same_street, rng);
        let s = if los { self.los } else { self.nlos };
        let mut exponent = s.ln_gain_d0 - s.exponent * distance_m.max(self.d0_m).ln();
        if s.sigma_db > 0.0 {
            let z: f64 = rng.sample(StandardNormal);
            exponent -= s.sigma_np * z;
        }
        (los, exponent.exp())
    }

    /// The `correlated` draw of one link, updating its memory: `odo_m` is the sum of the
    /// two ends' odometers now. With Δd the distance moved since the link's last frame
    /// and ρ = exp(−Δd/d_corr), the LOS state is redrawn from P_LOS(d) with probability
    /// 1 − ρ (the fixed LOS models are recomputed every frame), and the standardised
    /// shadowing follows the first-order autoregression z' = ρ·z + √(1 − ρ²)·w with w
    /// standard normal (Gudmundson's model), so z stays N(0, 1) and corr(z, z') = ρ. A
    /// link whose ends have not moved keeps its state without any draw. The first frame
    /// of a link draws both afresh, as the `iid` mode does. Returns (LOS, linear gain).
    #[inline]
    pub fn draw_gain_correlated<R: Rng>(
        &self,
        mem: &mut LinkMemory,
        odo_m: f64,
        distance_m: f64,
        same_street: bool,
        rng: &mut R,
    ) -> (bool, f64) {
        if mem.odo_m.is_nan() {
            let los = self.draw_los(distance_m, same_street, rng);
            let z: f64 = rng.sample(StandardNormal);
            *mem = LinkMemory { odo_m, z: z as f32, los };
        } else {
            let moved = (odo_m - mem.odo_m).max(0.0);
            if moved > 0.0 {
                let rho = (-moved / self.decorrelation_m).exp();
                if self.model == LosModel::Tr37885 {
                    let u: f64 = rng.random();
                    if u >= rho {
                        mem.los = self.draw_los(distance_m, same_street, rng);
                    }
                }
                let w: f64 = rng.sample(StandardNormal);
                mem.z = (rho * f64::from(mem.z) + (1.0 - rho * rho).sqrt() * w) as f32;
                mem.odo_m = odo_m;
            }
            if self.model != LosModel::Tr37885 {
                mem.los = self.draw_los(distance_m, same_street, rng);
            }
        }
        let s = if mem.los { self.los } else { self.nlos };
        let exponent = s.ln_gain_d0 - s.exponent * distance_m.max(self.d0_m).ln() - s.sigma_np * f64::from(mem.z);
        (mem.los, exponent.exp())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::PhyConfig;
    use crate::phy::Phy;

    fn prop() -> Propagation {
        Propagation::new(&PropagationConfig::default())
    }

    #[test]
    fn range_facts() {
        let p = prop();
        let phy = Phy::new(&PhyConfig::default());
        // SNR threshold at 20 dBm, no shadowing: ~12.0 km LOS, ~1.26 km NLOS.
        let budget = 20.0 - phy.min_rx_dbm;
        let los = p.range_for_loss_m(budget, true);
        let nlos = p.range_for_loss_m(budget, false);
        assert!((los - 12_000.0).abs() < 150.0, "LOS SNR range {los}");
        assert!((nlos - 1_260.0).abs() < 15.0, "NLOS SNR range {nlos}");
        // CCA (-85 dBm) range: ~1.0 km LOS, ~193 m NLOS.
        let cca_los = p.range_for_loss_m(20.0 + 85.0, true);
        let cca_nlos = p.range_for_loss_m(20.0 + 85.0, false);
        assert!((cca_los - 1_000.0).abs() < 20.0, "LOS CCA range {cca_los}");
        assert!((cca_nlos - 193.0).abs() < 2.0, "NLOS CCA range {cca_nlos}");
    }

    #[test]
    fn gain_matches_path_loss() {
        let p = prop();
        for (i, d) in [0.5, 3.0, 10.0, 77.0, 250.0, 999.0].into_iter().enumerate() {
            let a = p.draw(d, false, &mut rand_pcg::Pcg64Mcg::new(i as u128 + 1));
            let (los, g) = p.draw_gain(d, false, &mut rand_pcg::Pcg64Mcg::new(i as u128 + 1));
            assert_eq!(a.los, los);
            assert!((-10.0 * g.log10() - a.path_loss_db).abs() < 1e-9, "{d}");
        }
    }

    #[test]
    fn correlated_shadowing_is_an_ar1_process_in_distance() {
        // Two ends moving 5 m between frames: corr(z, z') = exp(-5/10) = 0.607, the
        // marginal stays N(0, 1), and the LOS state persists with probability >= ρ.
        let p = Propagation::new(&PropagationConfig { shadowing: Shadowing::Correlated, ..Default::default() });
        let mut mem = LinkMemory::FRESH;
        let n = 40_000;
        let (mut zs, mut keep, mut los_n) = (Vec::with_capacity(n), 0usize, 0usize);
        let mut prev_los = None;
        for k in 0..n {
            let mut rng = rand_pcg::Pcg64Mcg::new(k as u128 * 2 + 1);
            let (los, _) = p.draw_gain_correlated(&mut mem, k as f64 * 5.0, 120.0, false, &mut rng);
            zs.push(f64::from(mem.z));
            if prev_los == Some(los) {
                keep += 1;
            }
            los_n += usize::from(los);
            prev_los = Some(los);
        }
        let mean = zs.iter().sum::<f64>() / n as f64;
        let var = zs.iter().map(|z| (z - mean).powi(2)).sum::<f64>() / n as f64;
        let cov = zs.windows(2).map(|w| (w[0] - mean) * (w[1] - mean)).sum::<f64>() / (n - 1) as f64;
        let rho = (-0.5f64).exp();
        // Standard errors: ~1/sqrt(n) for the mean and ~sqrt(2/n) for the variance
        // (inflated by the autocorrelation, (1 + ρ²)/(1 − ρ²) ≈ 2.2): 5σ bounds.
        assert!(mean.abs() < 5.0 * (2.2 / n as f64).sqrt(), "mean {mean}");
        assert!((var - 1.0).abs() < 5.0 * (2.0 * 2.2 / n as f64).sqrt(), "variance {var}");
        assert!((cov / var - rho).abs() < 0.03, "lag-1 correlation {} vs {rho}", cov / var);
        // The LOS state: kept with probability ρ + (1 − ρ)·(p² + (1 − p)²), and its
        // marginal is P_LOS(120 m).
        let pl = p.p_los(120.0);
        let expect_keep = rho + (1.0 - rho) * (pl * pl + (1.0 - pl) * (1.0 - pl));
        assert!((keep as f64 / (n - 1) as f64 - expect_keep).abs() < 0.02, "{keep} vs {expect_keep}");
        assert!((los_n as f64 / n as f64 - pl).abs() < 0.03, "LOS fraction");
        // Ends that do not move: the link keeps its state exactly.
        let before = mem;
        let mut rng = rand_pcg::Pcg64Mcg::new(99);
        let g1 = p.draw_gain_correlated(&mut mem, before.odo_m, 120.0, false, &mut rng);
        let g2 = p.draw_gain_correlated(&mut mem, before.odo_m, 120.0, false, &mut rng);
        assert_eq!(mem, before);
        assert_eq!(g1, g2);
    }

    #[test]
    fn path_loss_formula() {
        let p = prop();
        assert!((p.mean_path_loss_db(1.0, true) - 47.85).abs() < 1e-12);
        assert!((p.mean_path_loss_db(0.2, true) - 47.85).abs() < 1e-12, "clamped to d0");
        assert!((p.mean_path_loss_db(100.0, true) - (47.85 + 38.0)).abs() < 1e-9);
        assert!((p.mean_path_loss_db(100.0, false) - (47.85 + 50.0)).abs() < 1e-9);
        assert_eq!(p.p_los(0.0), 1.0);
        assert!((p.p_los(100.0) - 1.05 * (-1.14f64).exp()).abs() < 1e-12);
    }

    #[test]
    fn zero_sigma_is_deterministic_and_shadowing_has_its_sigma() {
        let mut c = PropagationConfig { los_model: LosModel::AlwaysNlos, ..Default::default() };
        c.nlos_sigma_db = 0.0;
        let p = Propagation::new(&c);
        let mut rng = rand_pcg::Pcg64Mcg::new(5);
        let d = p.draw(150.0, false, &mut rng);
        assert_eq!(d.path_loss_db, p.mean_path_loss_db(150.0, false));
        let p = prop();
        let n = 20_000;
        let (mut s, mut s2, mut nl) = (0.0, 0.0, 0);
        for _ in 0..n {
            let d = p.draw(300.0, false, &mut rng);
            if !d.los {
                let x = d.path_loss_db - p.mean_path_loss_db(300.0, false);
                s += x;
                s2 += x * x;
                nl += 1;
            }
        }
        let mean = s / f64::from(nl);
        let sd = (s2 / f64::from(nl) - mean * mean).sqrt();
        assert!((sd - 4.0).abs() < 0.15, "sd {sd}");
        let frac_nlos = f64::from(nl) / f64::from(n);
        let expect = 1.0 - p.p_los(300.0);
        assert!((frac_nlos - expect).abs() < 0.02, "{frac_nlos} vs {expect}");
    }
}
