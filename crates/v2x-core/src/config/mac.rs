//! `[mac]`: the MAC the vehicles use, CSMA/CA (802.11p with the paper's density-aware
//! window, implicit ACKs and retransmissions) or LTE-V2X sidelink mode 4
//! (`[mac.sps]`, sensing-based semi-persistent scheduling).

use super::error::{within, within_u, ConfigError};
use serde::{Deserialize, Serialize};

/// Which MAC the vehicles use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum MacKind {
    /// CSMA/CA (802.11p), with the paper's adaptive mechanisms.
    Csma,
    /// LTE-V2X sidelink mode 4: sensing-based semi-persistent scheduling (`[mac.sps]`).
    Cv2xSps,
}

/// LTE-V2X mode 4, sensing-based semi-persistent scheduling (TS 36.213 § 14.1.1.6,
/// TS 36.321 § 5.14.1.1). Time in 1 ms subframes; a 10 MHz channel of 50 resource blocks
/// (RB) in subchannels. Defaults: TR 37.885's 10 MHz configuration and the values of
/// LTEV2Vsim/WiLabV2Xsim (Bazzi et al.) where 3GPP leaves a range.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SpsConfig {
    /// Subchannels in the channel.
    pub subchannels: u32,
    /// RBs per subchannel (180 kHz each).
    pub rbs_per_subchannel: u32,
    /// RBs of the first subchannel of a transmission taken by its SCI (control).
    pub sci_rbs: u32,
    /// Payload bits one RB carries in a subframe at the MCS used (144: QPSK at a code
    /// rate of about 2/3 on the 108 data resource elements of an RB) [bits].
    pub bits_per_rb: u32,
    /// Selection window start T1 after the packet's subframe [ms].
    pub t1_ms: u32,
    /// Selection window end T2; at most the reservation interval minus 1 ms (a resource
    /// where the next beacon arrives would carry that one instead) [ms].
    pub t2_ms: u32,
    /// Sensing window [ms].
    pub sensing_window_ms: u32,
    /// Initial PSSCH-RSRP threshold for excluding resources others reserved (per
    /// resource element, TS 36.214) [dBm].
    pub rsrp_threshold_dbm: f64,
    /// Threshold increase while fewer than `min_candidate_fraction` remain [dB].
    pub rsrp_step_db: f64,
    /// Share of the candidates that must remain after exclusion, and the share of the
    /// lowest-RSSI candidates the choice is made among.
    pub min_candidate_fraction: f64,
    /// Probability of keeping the resource when the reselection counter expires.
    pub p_keep: f64,
    /// Reselection counter range for a 100 ms (or longer) reservation interval,
    /// uniform in [min, max]; shorter intervals scale it by 100 ms / interval.
    pub reselection_min: u32,
    /// See `reselection_min`.
    pub reselection_max: u32,
    /// SINR at which a transmission's SCI (2 RBs, QPSK, low rate) is decoded [dB].
    pub sci_sinr_threshold_db: f64,
}

impl SpsConfig {
    /// Subchannels a transmission of `bytes` needs: its bits and a 24-bit CRC on the
    /// data RBs of `L` adjacent subchannels (the SCI takes `sci_rbs` of the first).
    pub fn subchannels_for(&self, bytes: u32) -> u32 {
        let bits = u64::from(bytes) * 8 + 24;
        let per = u64::from(self.bits_per_rb.max(1));
        let rbs = bits.div_ceil(per) + u64::from(self.sci_rbs);
        rbs.div_ceil(u64::from(self.rbs_per_subchannel.max(1))).max(1) as u32
    }

    /// The resource reservation interval of a beacon rate, if the rate has one: 20 ms,
    /// 50 ms, or k·100 ms for k in 1..=10 (TS 36.331 `sl-RestrictResourceReservationPeriod`) [ms].
    pub fn rri_ms(rate_hz: f64) -> Option<u32> {
        let ms = 1000.0 / rate_hz;
        let r = ms.round();
        let ok =
            (ms - r).abs() < 1e-9 && (r == 20.0 || r == 50.0 || ((100.0..=1000.0).contains(&r) && r % 100.0 == 0.0));
        ok.then_some(r as u32)
    }

    /// The reselection counter range for a reservation interval: [min, max] for 100 ms
    /// and longer, scaled by 100 ms / interval below (TS 36.321 § 5.14.1.1).
    pub fn counter_range(&self, rri_ms: u32) -> (u32, u32) {
        let k = (100 / rri_ms.max(1)).max(1);
        (self.reselection_min * k, self.reselection_max * k)
    }
}

impl Default for SpsConfig {
    fn default() -> Self {
        SpsConfig {
            subchannels: 5,
            rbs_per_subchannel: 10,
            sci_rbs: 2,
            bits_per_rb: 144,
            t1_ms: 1,
            t2_ms: 100,
            sensing_window_ms: 1000,
            rsrp_threshold_dbm: -110.0,
            rsrp_step_db: 3.0,
            min_candidate_fraction: 0.2,
            p_keep: 0.8,
            reselection_min: 5,
            reselection_max: 15,
            sci_sinr_threshold_db: 0.0,
        }
    }
}

impl SpsConfig {
    /// Its own ranges (how it combines with the rest: [`super::Config::validate`]).
    pub(super) fn validate(&self) -> Result<(), ConfigError> {
        let s = self;
        within_u("mac.sps.subchannels", s.subchannels, 1, 100)?;
        within_u("mac.sps.rbs_per_subchannel", s.rbs_per_subchannel, 1, 100)?;
        within_u("mac.sps.sci_rbs", s.sci_rbs, 0, s.rbs_per_subchannel - 1)?;
        within_u("mac.sps.bits_per_rb", s.bits_per_rb, 1, 10_000)?;
        within_u("mac.sps.t1_ms", s.t1_ms, 1, 4)?;
        within_u("mac.sps.t2_ms", s.t2_ms, s.t1_ms.max(20), 100)?;
        within_u("mac.sps.sensing_window_ms", s.sensing_window_ms, 100, 10_000)?;
        within("mac.sps.rsrp_threshold_dbm", s.rsrp_threshold_dbm, -150.0, 0.0)?;
        within("mac.sps.rsrp_step_db", s.rsrp_step_db, 0.1, 30.0)?;
        within("mac.sps.min_candidate_fraction", s.min_candidate_fraction, 0.01, 1.0)?;
        within("mac.sps.p_keep", s.p_keep, 0.0, 1.0)?;
        within_u("mac.sps.reselection_min", s.reselection_min, 1, 1000)?;
        within_u("mac.sps.reselection_max", s.reselection_max, s.reselection_min, 1000)?;
        within("mac.sps.sci_sinr_threshold_db", s.sci_sinr_threshold_db, -20.0, 60.0)?;
        Ok(())
    }
}

/// CSMA/CA parameters, and the MAC choice.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MacConfig {
    /// `csma` (802.11p with the paper's mechanisms) or `cv2x-sps` (LTE-V2X mode 4).
    pub kind: MacKind,
    /// LTE-V2X SPS parameters (with `kind = "cv2x-sps"`).
    pub sps: SpsConfig,
    /// Slot time [µs].
    pub slot_us: f64,
    /// Arbitration inter-frame space: SIFS 32 µs + AIFSN 2 × slot [µs].
    pub aifs_us: f64,
    /// Base minimum contention window [slots].
    pub cw_min_base: u32,
    /// Maximum contention window [slots].
    pub cw_max: u32,
    /// Retransmissions of a beacon without implicit ACK.
    pub max_retransmissions: u32,
    /// Density divisor k_N1 of the CW rule.
    pub k_n1: f64,
    /// CW step k_N2 of the CW rule [slots].
    pub k_n2: u32,
    /// Window of the density estimate N_est [s].
    pub n_est_window_s: f64,
    /// Time after the end of a transmission to wait for an implicit ACK [ms].
    pub implicit_ack_timeout_ms: f64,
    /// Allow access without backoff after AIFS idle (802.11); default: always draw.
    pub immediate_access: bool,
}

impl Default for MacConfig {
    fn default() -> Self {
        MacConfig {
            kind: MacKind::Csma,
            sps: SpsConfig::default(),
            slot_us: 10.0,
            aifs_us: 52.0,
            cw_min_base: 15,
            cw_max: 1023,
            max_retransmissions: 3,
            k_n1: 2.5,
            k_n2: 3,
            n_est_window_s: 1.0,
            implicit_ack_timeout_ms: 50.0,
            immediate_access: false,
        }
    }
}

impl MacConfig {
    /// The contention windows alone (the RSUs' fixed window is checked against them
    /// before the rest of the MAC).
    pub(super) fn validate_windows(&self) -> Result<(), ConfigError> {
        within_u("mac.cw_max", self.cw_max, 1, 65_535)?;
        within_u("mac.cw_min_base", self.cw_min_base, 0, self.cw_max)?;
        Ok(())
    }

    pub(super) fn validate(&self) -> Result<(), ConfigError> {
        let m = self;
        within("mac.slot_us", m.slot_us, 1.0, 1000.0)?;
        within("mac.aifs_us", m.aifs_us, 0.0, 10_000.0)?;
        within_u("mac.cw_max", m.cw_max, 1, 65_535)?;
        within_u("mac.cw_min_base", m.cw_min_base, 0, m.cw_max)?;
        within_u("mac.max_retransmissions", m.max_retransmissions, 0, 16)?;
        within("mac.k_n1", m.k_n1, 1e-6, 1e6)?;
        within_u("mac.k_n2", m.k_n2, 0, 65_535)?;
        within("mac.n_est_window_s", m.n_est_window_s, 0.001, 3600.0)?;
        within("mac.implicit_ack_timeout_ms", m.implicit_ack_timeout_ms, 0.01, 60_000.0)?;

        Ok(())
    }
}
