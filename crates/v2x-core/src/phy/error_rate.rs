//! The `curve` error model: the probability that an 802.11p frame is decoded at a given
//! SINR, from NIST's model of convolutionally coded OFDM (G. Pei and T. R. Henderson,
//! "Validation of OFDM error rate model in ns-3", Boeing, 2010; the model of ns-3's
//! `NistErrorRateModel`).
//!
//! - The uncoded bit error rate of each constellation at SINR γ (linear) is the
//!   Gray-coded bound: BPSK ½·erfc(√γ), QPSK ½·erfc(√(γ/2)), 16-QAM ¾·½·erfc(√(γ/10)),
//!   64-QAM (7/12)·½·erfc(√(γ/42)).
//! - The coded bit error rate of the K = 7 industry-standard convolutional code under
//!   hard-decision Viterbi decoding is the union bound P_b ≤ (1/b)·Σ_d c_d·P_d with
//!   P_d ≈ ½·D^d and D = √(4p(1 − p)) (the Bhattacharyya bound), b the puncturing
//!   period, and c_d the code's distance spectrum: rate ½ from Frenger et al. (the
//!   free distance 10), rates ⅔ and ¾ from Haccoun and Bégin, "High-rate punctured
//!   convolutional codes for Viterbi and sequential decoding", IEEE Trans. Commun. 37
//!   (1989). The first ten terms are used, as in the validation report.
//! - A chunk of n bits succeeds with probability (1 − P_b)^n.
//!
//! A frame is its PLCP SIGNAL field (24 bits, BPSK ½, the channel's lowest rate) and its
//! DATA field (16 SERVICE bits, the PSDU, 6 tail bits) at the frame's MCS; both at the
//! frame's minimum SINR. The preamble is the receiver's lock, decided separately (at the
//! decode sensitivity).

/// A constellation of 802.11 OFDM.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Modulation {
    /// 1 bit per subcarrier.
    Bpsk,
    /// 2 bits per subcarrier.
    Qpsk,
    /// 4 bits per subcarrier.
    Qam16,
    /// 6 bits per subcarrier.
    Qam64,
}

/// A code rate of the punctured K = 7 convolutional code.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CodeRate {
    /// ½ (the mother code).
    Half,
    /// ⅔ (puncturing period 2).
    TwoThirds,
    /// ¾ (puncturing period 3).
    ThreeQuarters,
}

/// A modulation and coding scheme of 802.11p (10 MHz channels).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mcs {
    /// The constellation.
    pub modulation: Modulation,
    /// The code rate.
    pub code_rate: CodeRate,
    /// The data rate at 10 MHz [bit/s].
    pub rate_bps: u32,
}

/// The eight MCS of 802.11p at 10 MHz, by data rate.
pub const MCS_10MHZ: [Mcs; 8] = [
    Mcs { modulation: Modulation::Bpsk, code_rate: CodeRate::Half, rate_bps: 3_000_000 },
    Mcs { modulation: Modulation::Bpsk, code_rate: CodeRate::ThreeQuarters, rate_bps: 4_500_000 },
    Mcs { modulation: Modulation::Qpsk, code_rate: CodeRate::Half, rate_bps: 6_000_000 },
    Mcs { modulation: Modulation::Qpsk, code_rate: CodeRate::ThreeQuarters, rate_bps: 9_000_000 },
    Mcs { modulation: Modulation::Qam16, code_rate: CodeRate::Half, rate_bps: 12_000_000 },
    Mcs { modulation: Modulation::Qam16, code_rate: CodeRate::ThreeQuarters, rate_bps: 18_000_000 },
    Mcs { modulation: Modulation::Qam64, code_rate: CodeRate::TwoThirds, rate_bps: 24_000_000 },
    Mcs { modulation: Modulation::Qam64, code_rate: CodeRate::ThreeQuarters, rate_bps: 27_000_000 },
];

/// Bits of the PLCP SIGNAL field, sent at BPSK ½.
pub const SIGNAL_BITS: u32 = 24;
/// SERVICE and tail bits of the DATA field around the PSDU.
pub const DATA_OVERHEAD_BITS: u32 = 16 + 6;

impl Mcs {
    /// The MCS of an 802.11p data rate at 10 MHz (3, 4.5, 6, 9, 12, 18, 24 or 27 Mb/s).
    pub fn of_rate(rate_bps: f64) -> Option<Mcs> {
        MCS_10MHZ.into_iter().find(|m| (f64::from(m.rate_bps) - rate_bps).abs() < 0.5)
    }

    /// The uncoded bit error rate at SINR `sinr_lin` (linear).
    pub fn uncoded_ber(&self, sinr_lin: f64) -> f64 {
        let g = sinr_lin.max(0.0);
        match self.modulation {
            Modulation::Bpsk => 0.5 * libm::erfc(g.sqrt()),
            Modulation::Qpsk => 0.5 * libm::erfc((g / 2.0).sqrt()),
            Modulation::Qam16 => 0.75 * 0.5 * libm::erfc((g / 10.0).sqrt()),
            Modulation::Qam64 => 7.0 / 12.0 * 0.5 * libm::erfc((g / 42.0).sqrt()),
        }
    }

    /// The decoded bit error rate at SINR `sinr_lin`: the union bound over the code's
    /// distance spectrum, at most 1.
    pub fn coded_ber(&self, sinr_lin: f64) -> f64 {
        coded_ber(self.code_rate, self.uncoded_ber(sinr_lin))
    }

    /// The probability that `bits` bits at this MCS are all decoded at SINR `sinr_lin`.
    pub fn chunk_success(&self, sinr_lin: f64, bits: u32) -> f64 {
        let pe = self.coded_ber(sinr_lin);
        if pe <= 0.0 {
            return 1.0;
        }
        // (1 − pe)^n through ln1p: exact for the tiny pe of a good link.
        (f64::from(bits) * (-pe).ln_1p()).exp()
    }

    /// The probability that a frame of `psdu_bytes` at this MCS is decoded at SINR
    /// `sinr_lin`: its SIGNAL field at BPSK ½ and its DATA field at this MCS.
    pub fn frame_success(&self, sinr_lin: f64, psdu_bytes: u32) -> f64 {
        MCS_10MHZ[0].chunk_success(sinr_lin, SIGNAL_BITS)
            * self.chunk_success(sinr_lin, psdu_bytes.saturating_mul(8).saturating_add(DATA_OVERHEAD_BITS))
    }
}

/// Distance spectrum of the rate-½ code from its free distance 10, every second
/// distance (the odd terms are zero): c_10, c_12, …, c_26.
const SPECTRUM_HALF: [f64; 9] = [36.0, 211.0, 1404.0, 11633.0, 77433.0, 502690.0, 3322763.0, 21292910.0, 134365911.0];
/// Distance spectrum of the rate-⅔ code from its free distance 6: c_6 … c_15.
const SPECTRUM_TWO_THIRDS: [f64; 10] =
    [3.0, 70.0, 285.0, 1276.0, 6160.0, 27128.0, 117019.0, 498860.0, 2103891.0, 8784123.0];
/// Distance spectrum of the rate-¾ code from its free distance 5: c_5 … c_14.
const SPECTRUM_THREE_QUARTERS: [f64; 10] =
    [42.0, 201.0, 1492.0, 10469.0, 62935.0, 379644.0, 2253373.0, 13073811.0, 75152755.0, 428005675.0];

/// The union bound on the decoded bit error rate of `rate` for a channel bit error
/// rate `p`: (1/(2b))·Σ c_d·D^d with D = √(4p(1 − p)), at most 1.
pub fn coded_ber(rate: CodeRate, p: f64) -> f64 {
    if p <= 0.0 {
        return 0.0;
    }
    let d = (4.0 * p * (1.0 - p)).max(0.0).sqrt();
    let (spectrum, free, step, b): (&[f64], i32, i32, f64) = match rate {
        CodeRate::Half => (&SPECTRUM_HALF, 10, 2, 1.0),
        CodeRate::TwoThirds => (&SPECTRUM_TWO_THIRDS, 6, 1, 2.0),
        CodeRate::ThreeQuarters => (&SPECTRUM_THREE_QUARTERS, 5, 1, 3.0),
    };
    // D^d term by term: one multiplication per distance.
    let ratio = d.powi(step);
    let mut x = d.powi(free);
    let mut sum = 0.0;
    for c in spectrum {
        sum += c * x;
        x *= ratio;
    }
    (sum / (2.0 * b)).min(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Anchor values computed independently (Python's `math.erfc`, the report's
    /// formulas written out term by term).
    #[test]
    fn anchor_points_of_the_source() {
        let db = |x: f64| 10f64.powf(x / 10.0);
        let close =
            |a: f64, b: f64, what: &str| assert!((a - b).abs() <= 1e-9 * b.abs().max(1e-300), "{what}: {a} vs {b}");
        // Uncoded BER at 0 dB and at 10 dB.
        let m = |r: f64| Mcs::of_rate(r).unwrap();
        close(m(3e6).uncoded_ber(1.0), 0.078_649_603_525_142_57, "BPSK 0 dB");
        close(m(6e6).uncoded_ber(1.0), 0.158_655_253_931_457_02, "QPSK 0 dB");
        close(m(12e6).uncoded_ber(db(10.0)), 0.058_987_202_643_856_93, "16-QAM 10 dB");
        close(m(24e6).uncoded_ber(db(10.0)), 0.142_961_280_121_282_29, "64-QAM 10 dB");
        // Coded BER: the union bounds at a channel BER of 1e-2.
        close(coded_ber(CodeRate::Half, 1e-2), 2.314_557_929_061_011_4e-6, "rate 1/2 at p = 1e-2");
        close(coded_ber(CodeRate::TwoThirds, 1e-2), 1.231_120_355_420_398_2e-3, "rate 2/3 at p = 1e-2");
        close(coded_ber(CodeRate::ThreeQuarters, 1e-2), 5.910_915_507_725_392e-2, "rate 3/4 at p = 1e-2");
        // A 300-byte frame at 6 Mb/s (QPSK 1/2) around its waterfall.
        let f = |x: f64| m(6e6).frame_success(db(x), 300);
        close(f(5.5), 0.030_075_231_033_266_474, "QPSK 1/2, 300 B, 5.5 dB");
        close(f(6.0), 0.541_745_928_422_841_5, "QPSK 1/2, 300 B, 6 dB");
        close(f(6.5), 0.894_997_920_730_812_6, "QPSK 1/2, 300 B, 6.5 dB");
        close(f(7.0), 0.981_027_510_636_197_3, "QPSK 1/2, 300 B, 7 dB");
    }

    #[test]
    fn every_rate_has_its_mcs_and_higher_rates_need_more_sinr() {
        assert_eq!(Mcs::of_rate(6e6).unwrap().modulation, Modulation::Qpsk);
        assert!(Mcs::of_rate(5e6).is_none() && Mcs::of_rate(54e6).is_none());
        // The SINR of 50 % success for a 300-byte frame rises with the rate.
        let mut last = f64::NEG_INFINITY;
        for m in MCS_10MHZ {
            let (mut lo, mut hi) = (-10.0f64, 40.0f64);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if m.frame_success(10f64.powf(mid / 10.0), 300) < 0.5 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            assert!(lo > last, "{m:?}: {lo} dB after {last} dB");
            last = lo;
        }
        // Success is monotone in SINR and in (0, 1].
        let m = Mcs::of_rate(6e6).unwrap();
        let mut prev = 0.0;
        for k in -40..80 {
            let p = m.frame_success(10f64.powf(f64::from(k) / 10.0), 300);
            assert!((0.0..=1.0).contains(&p) && p >= prev, "{k} dB: {p}");
            prev = p;
        }
        assert_eq!(m.frame_success(1e6, 300), 1.0);
    }
}
