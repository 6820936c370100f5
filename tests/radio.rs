//! The realistic radio against closed forms: fast fading (Rayleigh, Nakagami-m with a
//! distance-dependent m) and the error curve, on an isolated link run as a black box
//! from the config alone.
//!
//! One vehicle at the origin beacons at 50 Hz for 60 s (3 000 frames) to passive RSUs
//! every 40 m along a ray; path loss is deterministic (no shadowing, every link NLOS),
//! so the mean SNR at distance d is γ̄(d) = 20 dBm − PL_NLOS(d) − N_f. Without
//! interference a frame is decoded iff its faded SNR γ̄·G clears γ_th = max(SNR_th,
//! SINR_th) = 5 dB (the lock needs 3.3 dB, the decision 5 dB). Every frame fades
//! independently, so each RSU's count is Binomial(3 000, PRR(d)):
//!
//! - Rayleigh, G ~ Exp(1): PRR(d) = exp(−γ_th/γ̄(d)).
//! - Nakagami-m, G ~ Gamma(m, 1/m): PRR(d) = Q(m, m·γ_th/γ̄(d)), the regularised upper
//!   incomplete gamma function, with m = m(d) by the configured distance steps.
//!
//! Each distance must agree within 3 binomial standard errors (plus 0.002 for the
//! numerics); over the 30 distances of a test a correct model fails one with probability
//! about 8 %, so the seeds are fixed, and a wrong model (m fixed at 1, fading applied
//! to the wrong power) misses by tens of standard errors.

mod common;

use common::scenario;
use v2x_core::direct;
use v2x_core::phy::error_rate::Mcs;

const FRAMES: f64 = 3000.0;
const PLAIN: &str = "[mechanisms]\nadaptive_cw = false\nretransmissions = false\nrsu_relaying = false\n\
                     rate_game = false\npower_game = false\n";

/// Distances of the RSUs [m]: 40 m steps across the waterfall of the NLOS link.
fn distances() -> Vec<f64> {
    (0..30).map(|k| 400.0 + 40.0 * f64::from(k)).collect()
}

/// Mean SNR of the NLOS link at `d` (linear): 20 dBm − 47.85 − 25·log10(d) − N_f.
fn mean_snr(d: f64) -> f64 {
    let nf = -174.0 + 10.0 * 1.08e6f64.log10() + 5.0;
    10f64.powf((20.0 - (47.85 + 25.0 * d.log10()) - nf) / 10.0)
}

/// Per RSU, its distance and the fraction of the vehicle's frames it decoded.
fn isolated_link(seed: u64, extra: &str) -> Vec<(f64, f64)> {
    let ds = distances();
    let ps: Vec<String> = ds.iter().map(|d| format!("[{}, {}]", d * 0.6, d * 0.8)).collect();
    let text = format!(
        "seed = {seed}\nduration_s = 60.0\n[area]\nradius_m = 1800.0\n[vehicles]\ncount = 1\nmobility = \"static\"\n\
         positions = [[0.0, 0.0]]\n[rsus]\ncount = {}\npositions = [{}]\n[rate_game]\ninitial_rate_hz = 50.0\n\
         [propagation]\nlos_model = \"always-nlos\"\nnlos_sigma_db = 0.0\nlos_sigma_db = 0.0\n{extra}\n{PLAIN}",
        ds.len(),
        ps.join(", ")
    );
    let r = direct::run(scenario(&text), |_| true);
    ds.iter()
        .enumerate()
        .map(|(k, &d)| {
            let rx = r.metrics.receptions_at(1 + k as u32).unwrap();
            assert!((rx.total() as f64 - FRAMES).abs() <= 1.0, "{d} m: {} frames", rx.total());
            (d, rx.decoded as f64 / rx.total() as f64)
        })
        .collect()
}

/// The regularised upper incomplete gamma function Q(a, x) = Γ(a, x)/Γ(a), from the
/// series of the lower one (x < a + 1) or the Lentz continued fraction of the upper one.
fn gamma_q(a: f64, x: f64) -> f64 {
    let ln_pre = a * x.ln() - x - libm::lgamma(a);
    if x < a + 1.0 {
        let (mut sum, mut term, mut n) = (1.0 / a, 1.0 / a, a);
        while term.abs() > sum.abs() * 1e-16 {
            n += 1.0;
            term *= x / n;
            sum += term;
        }
        1.0 - sum * ln_pre.exp()
    } else {
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..10_000 {
            let an = -f64::from(i) * (f64::from(i) - a);
            b += 2.0;
            d = an * d + b;
            d = if d.abs() < tiny { tiny } else { d };
            c = b + an / c;
            c = if c.abs() < tiny { tiny } else { c };
            d = 1.0 / d;
            let delta = d * c;
            h *= delta;
            if (delta - 1.0).abs() < 1e-16 {
                break;
            }
        }
        ln_pre.exp() * h
    }
}

fn check(rows: &[(f64, f64)], model: impl Fn(f64) -> f64, what: &str) {
    let mut spread = (f64::INFINITY, f64::NEG_INFINITY);
    for &(d, prr) in rows {
        let p = model(d);
        spread = (spread.0.min(p), spread.1.max(p));
        let se = (p * (1.0 - p) / FRAMES).sqrt();
        assert!(
            (prr - p).abs() <= 3.0 * se + 0.002,
            "{what}, d = {d} m: PRR {prr:.4} vs closed form {p:.4} (σ {se:.4})"
        );
    }
    // The distances span the waterfall: the test can tell models apart.
    assert!(spread.0 < 0.3 && spread.1 > 0.8, "{what}: closed form only spans {spread:?}");
}

#[test]
fn the_incomplete_gamma_function_is_right() {
    // Q(1, x) = e^−x; Q(1/2, x) = erfc(√x); Q(2, x) = (1 + x)·e^−x.
    for x in [0.01, 0.3, 1.0, 2.5, 7.0, 20.0] {
        assert!((gamma_q(1.0, x) - (-x).exp()).abs() < 1e-12, "Q(1, {x})");
        assert!((gamma_q(0.5, x) - libm::erfc(x.sqrt())).abs() < 1e-12, "Q(0.5, {x})");
        assert!((gamma_q(2.0, x) - (1.0 + x) * (-x).exp()).abs() < 1e-12, "Q(2, {x})");
    }
}

#[test]
fn rayleigh_fading_gives_an_isolated_link_prr_exp_of_minus_threshold_over_mean_snr() {
    let th = 10f64.powf(0.5);
    let rows = isolated_link(11, "fading = \"rayleigh\"");
    check(&rows, |d| (-th / mean_snr(d)).exp(), "rayleigh");
}

#[test]
fn nakagami_fading_follows_the_gamma_tail_with_its_distance_dependent_m() {
    // Steps inside the waterfall: m = 3 below 640 m, 1.5 to 960 m, 0.75 beyond.
    let th = 10f64.powf(0.5);
    let m = |d: f64| {
        if d < 640.0 {
            3.0
        } else if d < 960.0 {
            1.5
        } else {
            0.75
        }
    };
    let extra = "fading = \"nakagami\"\nnakagami_d1_m = 640.0\nnakagami_d2_m = 960.0\nnakagami_m0 = 3.0\n\
                 nakagami_m1 = 1.5\nnakagami_m2 = 0.75";
    let rows = isolated_link(12, extra);
    check(&rows, |d| gamma_q(m(d), m(d) * th / mean_snr(d)), "nakagami");
    // The steps matter here: m = 1 everywhere would be several σ off in each step.
    let off = rows.iter().filter(|&&(d, prr)| {
        let p = (-th / mean_snr(d)).exp();
        (prr - p).abs() > 4.0 * (p * (1.0 - p) / FRAMES).sqrt()
    });
    assert!(off.count() >= 15, "Rayleigh would fit Nakagami with these steps: the test cannot tell them apart");
}

#[test]
fn the_error_curve_decides_an_isolated_link_with_the_nist_probability_at_its_snr() {
    // No fading: PRR(d) = P_frame(γ̄(d)) for a 300-byte frame at 6 Mb/s (QPSK ½) where
    // the receiver locks (γ̄ ≥ 3.3 dB), 0 below. The waterfall (5.5 to 7 dB) is at
    // 900 to 1 030 m.
    let mcs = Mcs::of_rate(6e6).unwrap();
    let lock = 10f64.powf(0.33);
    let model = |d: f64| {
        let g = mean_snr(d);
        if g >= lock {
            mcs.frame_success(g, 300)
        } else {
            0.0
        }
    };
    let rows = isolated_link(13, "[phy]\nerror_model = \"curve\"");
    check(&rows, model, "curve");
    assert!(rows.iter().any(|&(_, p)| p > 0.05 && p < 0.95), "a distance inside the waterfall");
}

#[test]
fn the_error_curve_under_rayleigh_fading_is_the_curve_averaged_over_the_fade() {
    // PRR(d) = ∫ P_frame(γ̄·g)·e^−g dg over the fades that lock (γ̄·g ≥ 3.3 dB), by the
    // trapezoid rule on a fine grid of g.
    let mcs = Mcs::of_rate(6e6).unwrap();
    let lock = 10f64.powf(0.33);
    let model = |d: f64| {
        let gm = mean_snr(d);
        let g0 = lock / gm;
        let (n, top) = (20_000, g0 + 40.0);
        let h = (top - g0) / f64::from(n);
        let f = |g: f64| mcs.frame_success(gm * g, 300) * (-g).exp();
        (0..=n).map(|k| f(g0 + h * f64::from(k)) * if k == 0 || k == n { 0.5 } else { 1.0 }).sum::<f64>() * h
    };
    let rows = isolated_link(14, "fading = \"rayleigh\"\n[phy]\nerror_model = \"curve\"");
    check(&rows, model, "curve under rayleigh");
}
