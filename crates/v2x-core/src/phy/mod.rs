//! Physical layer: airtime, noise floor, power units, the decoding thresholds and the
//! error models ([`error_rate`]).

pub mod error_rate;

use crate::config::{CarrierSense, ErrorModel, PhyConfig};
use crate::time::SimDuration;
use error_rate::Mcs;

/// Convert a power from dBm to mW.
#[inline]
pub fn dbm_to_mw(dbm: f64) -> f64 {
    10f64.powf(dbm / 10.0)
}

/// Convert a power from mW to dBm.
#[inline]
pub fn mw_to_dbm(mw: f64) -> f64 {
    10.0 * mw.log10()
}

/// Derived PHY constants of a scenario.
#[derive(Debug, Clone, Copy)]
pub struct Phy {
    /// Airtime of one beacon, T_tx = bytes·8/rate + overhead.
    pub airtime: SimDuration,
    /// Receiver noise floor N_f [dBm].
    pub noise_floor_dbm: f64,
    /// Noise floor [mW].
    pub noise_mw: f64,
    /// SNR threshold [dB].
    pub snr_threshold_db: f64,
    /// SINR threshold [dB].
    pub sinr_threshold_db: f64,
    /// SINR threshold as a linear ratio.
    pub sinr_threshold_lin: f64,
    /// Minimum received power that meets the SNR threshold: the decode sensitivity, at
    /// which a receiver detects a preamble and locks on a frame [dBm].
    pub min_rx_dbm: f64,
    /// Carrier-sense rule.
    pub carrier_sense: CarrierSense,
    /// Busy threshold on the summed received power of the carrier-sense rule in use:
    /// energy detect (`receiver-busy`) or the CCA threshold (`energy`) [mW].
    pub busy_mw: f64,
    /// Frame capture on.
    pub capture: bool,
    /// Capture window after the start of the locked frame.
    pub capture_window: SimDuration,
    /// Capture margin as a linear power ratio.
    pub capture_margin_lin: f64,
    /// Data rate [bit/s].
    pub data_rate_bps: f64,
    /// PHY overhead [µs].
    pub overhead_us: f64,
    /// The `curve` error model's MCS (None: the `threshold` model).
    pub curve: Option<Mcs>,
}

impl Phy {
    /// Derive the constants from the config.
    pub fn new(c: &PhyConfig) -> Phy {
        let noise_floor_dbm = noise_floor_dbm(c.noise_density_dbm_hz, c.bandwidth_hz, c.noise_figure_db);
        Phy {
            airtime: airtime(c.beacon_bytes, c.data_rate_bps, c.phy_overhead_us),
            noise_floor_dbm,
            noise_mw: dbm_to_mw(noise_floor_dbm),
            snr_threshold_db: c.snr_threshold_db,
            sinr_threshold_db: c.sinr_threshold_db,
            sinr_threshold_lin: 10f64.powf(c.sinr_threshold_db / 10.0),
            min_rx_dbm: noise_floor_dbm + c.snr_threshold_db,
            carrier_sense: c.carrier_sense,
            busy_mw: dbm_to_mw(match c.carrier_sense {
                CarrierSense::ReceiverBusy => c.ed_threshold_dbm,
                CarrierSense::Energy => c.cca_threshold_dbm,
            }),
            capture: c.capture,
            capture_window: SimDuration::from_secs_f64(c.capture_window_us * 1e-6),
            capture_margin_lin: 10f64.powf(c.capture_margin_db / 10.0),
            data_rate_bps: c.data_rate_bps,
            overhead_us: c.phy_overhead_us,
            // The config checks that a curve has an 802.11p rate.
            curve: match c.error_model {
                ErrorModel::Threshold => None,
                ErrorModel::Curve => Mcs::of_rate(c.data_rate_bps),
            },
        }
    }

    /// The airtime of a frame of `bytes` on air (a beacon: `airtime`).
    pub fn airtime_for(&self, bytes: u32) -> SimDuration {
        airtime(bytes, self.data_rate_bps, self.overhead_us)
    }
}

/// N_f = N_0 + 10·log10(BW) + NF [dBm].
pub fn noise_floor_dbm(noise_density_dbm_hz: f64, bandwidth_hz: f64, noise_figure_db: f64) -> f64 {
    noise_density_dbm_hz + 10.0 * bandwidth_hz.log10() + noise_figure_db
}

/// T_tx = bytes·8 / rate + overhead, rounded to the ns.
pub fn airtime(bytes: u32, data_rate_bps: f64, overhead_us: f64) -> SimDuration {
    SimDuration::from_secs_f64(f64::from(bytes) * 8.0 / data_rate_bps + overhead_us * 1e-6)
}

/// SINR of a signal over noise plus interference, all in mW, as dB.
#[inline]
pub fn sinr_db(signal_mw: f64, noise_mw: f64, interference_mw: f64) -> f64 {
    mw_to_dbm(signal_mw / (noise_mw + interference_mw))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn realistic_radio_sensitivity() {
        // A 10 MHz channel: N_f = -174 + 70 + 5 = -99 dBm; sensitivity -95.7 dBm.
        let p = Phy::new(&PhyConfig { bandwidth_hz: 10e6, ..PhyConfig::default() });
        assert!((p.noise_floor_dbm - (-99.0)).abs() < 1e-9);
        assert!((p.min_rx_dbm - (-95.7)).abs() < 1e-9);
        assert!((mw_to_dbm(p.busy_mw) - (-65.0)).abs() < 1e-9, "energy detect");
        let e = Phy::new(&PhyConfig { carrier_sense: CarrierSense::Energy, ..PhyConfig::default() });
        assert!((mw_to_dbm(e.busy_mw) - (-85.0)).abs() < 1e-9, "energy-only CCA");
    }

    #[test]
    fn worked_values() {
        let p = Phy::new(&PhyConfig::default());
        assert!((p.noise_floor_dbm - (-108.67)).abs() < 0.005, "{}", p.noise_floor_dbm);
        assert_eq!(p.airtime, SimDuration::from_micros(420));
        assert!((dbm_to_mw(20.0) - 100.0).abs() < 1e-9);
        assert!((mw_to_dbm(1.0)).abs() < 1e-12);
        assert!((sinr_db(10.0, 1.0, 9.0) - 0.0).abs() < 1e-12);
    }
}
