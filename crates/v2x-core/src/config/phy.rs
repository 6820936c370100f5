//! `[phy]`: the physical layer (beacon size, rate, noise, thresholds, carrier sense,
//! capture).

use super::error::{within, within_u, ConfigError};
use serde::{Deserialize, Serialize};

/// Physical layer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PhyConfig {
    /// Beacon size [bytes].
    pub beacon_bytes: u32,
    /// Data rate [bit/s].
    pub data_rate_bps: f64,
    /// PHY header overhead [µs].
    pub phy_overhead_us: f64,
    /// Noise bandwidth [Hz].
    pub bandwidth_hz: f64,
    /// Thermal noise density [dBm/Hz].
    pub noise_density_dbm_hz: f64,
    /// Receiver noise figure [dB].
    pub noise_figure_db: f64,
    /// SNR threshold [dB].
    pub snr_threshold_db: f64,
    /// SINR threshold [dB] (the paper's comparison runs use 3.8).
    pub sinr_threshold_db: f64,
    /// Carrier-sense rule: `receiver-busy` (preamble detection or energy detect) or
    /// `energy` (summed power only, at `cca_threshold_dbm`).
    pub carrier_sense: CarrierSense,
    /// Energy-detect threshold of the `receiver-busy` rule [dBm].
    pub ed_threshold_dbm: f64,
    /// Threshold of the `energy` rule on the summed received power [dBm].
    pub cca_threshold_dbm: f64,
    /// Frame capture: a frame that starts within `capture_window_us` of the frame the
    /// receiver is locked on, and is stronger by `capture_margin_db`, takes the receiver.
    pub capture: bool,
    /// Capture window after the start of the locked frame (the preamble time) [µs].
    pub capture_window_us: f64,
    /// How much stronger the later frame must be to capture the receiver [dB].
    pub capture_margin_db: f64,
    /// How a locked frame is decided at its end: `threshold` (decoded iff its minimum
    /// SINR ≥ `sinr_threshold_db`, the paper) or `curve` (decoded with the probability
    /// NIST's coded-OFDM model gives at its minimum SINR for the 802.11p MCS of
    /// `data_rate_bps`).
    pub error_model: ErrorModel,
}

impl Default for PhyConfig {
    fn default() -> Self {
        PhyConfig {
            beacon_bytes: 300,
            data_rate_bps: 6e6,
            phy_overhead_us: 20.0,
            bandwidth_hz: 1.08e6,
            noise_density_dbm_hz: -174.0,
            noise_figure_db: 5.0,
            snr_threshold_db: 3.3,
            sinr_threshold_db: 5.0,
            carrier_sense: CarrierSense::ReceiverBusy,
            ed_threshold_dbm: -65.0,
            cca_threshold_dbm: -85.0,
            capture: false,
            capture_window_us: 32.0,
            capture_margin_db: 5.0,
            error_model: ErrorModel::Threshold,
        }
    }
}

impl PhyConfig {
    pub(super) fn validate(&self) -> Result<(), ConfigError> {
        let p = self;
        within_u("phy.beacon_bytes", p.beacon_bytes, 1, 65_535)?;
        within("phy.data_rate_bps", p.data_rate_bps, 1e3, 1e10)?;
        within("phy.phy_overhead_us", p.phy_overhead_us, 0.0, 10_000.0)?;
        within("phy.bandwidth_hz", p.bandwidth_hz, 1e3, 1e10)?;
        within("phy.noise_density_dbm_hz", p.noise_density_dbm_hz, -220.0, -100.0)?;
        within("phy.noise_figure_db", p.noise_figure_db, 0.0, 30.0)?;
        within("phy.snr_threshold_db", p.snr_threshold_db, -20.0, 60.0)?;
        within("phy.sinr_threshold_db", p.sinr_threshold_db, -20.0, 60.0)?;
        within("phy.ed_threshold_dbm", p.ed_threshold_dbm, -150.0, 0.0)?;
        within("phy.cca_threshold_dbm", p.cca_threshold_dbm, -150.0, 0.0)?;
        within("phy.capture_window_us", p.capture_window_us, 0.0, 10_000.0)?;
        within("phy.capture_margin_db", p.capture_margin_db, 0.0, 60.0)?;
        if p.error_model == ErrorModel::Curve && crate::phy::error_rate::Mcs::of_rate(p.data_rate_bps).is_none() {
            return Err(ConfigError::Range {
                key: "phy.data_rate_bps".into(),
                value: p.data_rate_bps.to_string(),
                allowed: "error_model = \"curve\" needs an 802.11p rate at 10 MHz: 3e6, 4.5e6, 6e6, 9e6, 12e6, 18e6, 24e6 or 27e6".into(),
            });
        }

        Ok(())
    }
}

/// The carrier-sense (CCA) rule of every node's radio.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CarrierSense {
    /// Busy while the receiver is locked on a frame (it detected the preamble: received
    /// power at or above N_f + SNR_th) or while the summed power is at or above
    /// `phy.ed_threshold_dbm` (energy detect), as 802.11 radios, ns-3 and Veins do.
    ReceiverBusy,
    /// Busy only while the summed received power is at or above `phy.cca_threshold_dbm`
    /// (the first version's rule; a hidden-terminal stress case).
    Energy,
}

/// How a receiver decides a frame it is locked on, at the frame's end.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ErrorModel {
    /// Decoded iff the frame's minimum SINR ≥ `phy.sinr_threshold_db` (the paper).
    Threshold,
    /// Decoded with the probability of NIST's coded-OFDM model (ns-3's
    /// `NistErrorRateModel`) at the frame's minimum SINR, for the 802.11p MCS of
    /// `phy.data_rate_bps`: one uniform draw per (frame, receiver).
    Curve,
}
