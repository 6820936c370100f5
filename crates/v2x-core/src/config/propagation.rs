//! `[propagation]`: log-distance path loss with LOS/NLOS states and shadowing, i.i.d.
//! per frame or correlated over the distance moved, and optional fast fading.

use super::error::{within, ConfigError};
use serde::{Deserialize, Serialize};

/// Log-distance path loss with LOS/NLOS states.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PropagationConfig {
    /// Path loss at the reference distance [dB].
    pub pl_d0_db: f64,
    /// Reference distance; shorter distances are clamped to it [m].
    pub d0_m: f64,
    /// LOS path-loss exponent.
    pub los_exponent: f64,
    /// LOS shadowing standard deviation [dB] (0 = deterministic).
    pub los_sigma_db: f64,
    /// NLOS path-loss exponent.
    pub nlos_exponent: f64,
    /// NLOS shadowing standard deviation [dB] (0 = deterministic).
    pub nlos_sigma_db: f64,
    /// LOS model.
    pub los_model: LosModel,
    /// `a` of the TR 37.885 curve.
    pub tr37885_a: f64,
    /// `b` of the TR 37.885 curve [1/m].
    pub tr37885_b_per_m: f64,
    /// `iid` (fresh LOS and shadowing draws per link and frame) or `correlated`.
    pub shadowing: Shadowing,
    /// Decorrelation distance of the `correlated` mode (TR 37.885 urban: 10 m) [m].
    pub decorrelation_m: f64,
    /// Fast fading on top of path loss and shadowing, drawn per frame and link:
    /// `none` (the paper), `rayleigh` or `nakagami`.
    pub fading: Fading,
    /// Nakagami: below this distance the shape is `nakagami_m0` [m] (ns-3 and Veins: 80).
    pub nakagami_d1_m: f64,
    /// Nakagami: from `nakagami_d1_m` to this distance the shape is `nakagami_m1`, beyond
    /// it `nakagami_m2` [m] (ns-3: 200).
    pub nakagami_d2_m: f64,
    /// Nakagami shape m below `nakagami_d1_m` (ns-3 and Veins: 1.5).
    pub nakagami_m0: f64,
    /// Nakagami shape m from `nakagami_d1_m` to `nakagami_d2_m` (ns-3 and Veins: 0.75).
    pub nakagami_m1: f64,
    /// Nakagami shape m from `nakagami_d2_m` on (ns-3 and Veins: 0.75).
    pub nakagami_m2: f64,
}

impl Default for PropagationConfig {
    fn default() -> Self {
        PropagationConfig {
            pl_d0_db: 47.85,
            d0_m: 1.0,
            los_exponent: 1.9,
            los_sigma_db: 2.0,
            nlos_exponent: 2.5,
            nlos_sigma_db: 4.0,
            los_model: LosModel::Tr37885,
            tr37885_a: 1.05,
            tr37885_b_per_m: 0.0114,
            shadowing: Shadowing::Iid,
            decorrelation_m: 10.0,
            fading: Fading::None,
            nakagami_d1_m: 80.0,
            nakagami_d2_m: 200.0,
            nakagami_m0: 1.5,
            nakagami_m1: 0.75,
            nakagami_m2: 0.75,
        }
    }
}

impl PropagationConfig {
    pub(super) fn validate(&self) -> Result<(), ConfigError> {
        let g = self;
        within("propagation.pl_d0_db", g.pl_d0_db, 0.0, 200.0)?;
        within("propagation.d0_m", g.d0_m, 0.001, 1000.0)?;
        within("propagation.los_exponent", g.los_exponent, 1.0, 8.0)?;
        within("propagation.nlos_exponent", g.nlos_exponent, 1.0, 8.0)?;
        within("propagation.los_sigma_db", g.los_sigma_db, 0.0, 30.0)?;
        within("propagation.nlos_sigma_db", g.nlos_sigma_db, 0.0, 30.0)?;
        within("propagation.tr37885_a", g.tr37885_a, 0.0, 10.0)?;
        within("propagation.tr37885_b_per_m", g.tr37885_b_per_m, 0.0, 1.0)?;
        within("propagation.decorrelation_m", g.decorrelation_m, 0.01, 100_000.0)?;
        within("propagation.nakagami_d1_m", g.nakagami_d1_m, 0.0, 100_000.0)?;
        within("propagation.nakagami_d2_m", g.nakagami_d2_m, g.nakagami_d1_m, 100_000.0)?;
        // m ≥ 1/2 is the Nakagami family's own bound (m = 1/2: one-sided Gaussian).
        within("propagation.nakagami_m0", g.nakagami_m0, 0.5, 100.0)?;
        within("propagation.nakagami_m1", g.nakagami_m1, 0.5, 100.0)?;
        within("propagation.nakagami_m2", g.nakagami_m2, 0.5, 100.0)?;

        Ok(())
    }
}

/// How the LOS state of a link is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum LosModel {
    /// 3GPP TR 37.885 urban V2V: P_LOS(d) = min(1, a·exp(−b·d)).
    Tr37885,
    /// Every link LOS.
    AlwaysLos,
    /// Every link NLOS.
    AlwaysNlos,
    /// LOS iff both ends are on the same street line.
    SameStreet,
}

/// How the shadowing and LOS state of a link evolve between frames.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Shadowing {
    /// A fresh LOS draw and shadowing draw per link and frame (the paper's literal reading).
    Iid,
    /// Per link, shadowing is a first-order autoregressive process in the distance its
    /// two ends have moved (correlation exp(−Δd/d_corr)), and the LOS state is redrawn
    /// with probability 1 − exp(−Δd/d_corr).
    Correlated,
}

/// Fast fading: a power gain G with E[G] = 1 that multiplies the received power of one
/// frame on one link, drawn afresh for every frame (at 5.9 GHz and 5 to 25 m/s the
/// coherence time is 1 to 5 ms, far below the 50 ms between a beacon and its
/// retransmission, so frames fade independently, also in the `correlated` mode).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Fading {
    /// No fast fading (the paper).
    None,
    /// Rayleigh: G exponential with mean 1 (Nakagami with m = 1).
    Rayleigh,
    /// Nakagami-m: G Gamma-distributed with shape m and mean 1, m by distance in three
    /// steps (`nakagami_m0` below `nakagami_d1_m`, `nakagami_m1` below `nakagami_d2_m`,
    /// `nakagami_m2` beyond), as ns-3's `NakagamiPropagationLossModel` and Veins'
    /// `NakagamiFading` use it, with their defaults (80 m, 200 m; 1.5, 0.75, 0.75).
    Nakagami,
}
