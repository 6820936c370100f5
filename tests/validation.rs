//! Validation against closed forms (model.md §§ 2–4): the emulator, run as a black box
//! on static scenarios built from the config alone, against analytic models derived
//! here, each with its derivation and a stated tolerance.
//!
//! 1. Hidden terminals: two clusters outside each other's sensing range and a passive
//!    receiver between them lose 1 − exp(−2·T_tx·λ_hidden) of their frames.
//! 2. A fully connected broadcast domain against a Bianchi-type virtual-slot model of
//!    unsaturated periodic broadcast (collision probability and CBR vs N).
//! 3. PRR vs distance of an isolated link: the TR 37.885 LOS mixture of log-normal
//!    shadowing, both for the i.i.d. and the correlated channel.
//! 4. PRR vs distance on a loaded highway against the 802.11p periodic-broadcast model
//!    with separate sensing and receiving ranges, for both carrier-sense rules.
//!
//! Beacon offsets are fixed for a run, so two nodes that overlap once overlap in every
//! period: a run is one sample of the phase configuration. Statistics are therefore
//! taken over many seeds (independent configurations), with standard errors from the
//! seed-to-seed spread, not from the number of beacons.

mod common;

use common::scenario;
use std::collections::BTreeMap;
use v2x_core::direct::{self, DirectNetwork};
use v2x_core::protocol::Downlink;

fn positions(ps: &[(f64, f64)]) -> String {
    ps.iter().map(|(x, y)| format!("[{x}, {y}]")).collect::<Vec<_>>().join(", ")
}

/// Plain periodic broadcast: fixed CW 15, one transmission per beacon, no relays, a
/// fixed rate, RSUs (if any) passive receivers.
const PLAIN: &str = "[mechanisms]\nadaptive_cw = false\nretransmissions = false\nrsu_relaying = false\n\
                     rate_game = false\npower_game = false\n";

/// Mean and standard error of a sample.
fn mean_se(xs: &[f64]) -> (f64, f64) {
    let n = xs.len() as f64;
    let m = xs.iter().sum::<f64>() / n;
    let var = xs.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0);
    (m, (var / n).sqrt())
}

fn mw(dbm: f64) -> f64 {
    10f64.powf(dbm / 10.0)
}

/// The standard normal CDF, through erfc (Numerical Recipes' Chebyshev fit, fractional
/// error below 1.2e-7 everywhere).
fn phi(x: f64) -> f64 {
    let z = x.abs() / std::f64::consts::SQRT_2;
    let t = 1.0 / (1.0 + 0.5 * z);
    let erfc = t
        * (-z * z - 1.26551223
            + t * (1.00002368
                + t * (0.37409196
                    + t * (0.09678418
                        + t * (-0.18628806
                            + t * (0.27886807
                                + t * (-1.13520398 + t * (1.48851587 + t * (-0.82215223 + t * 0.17087277)))))))))
            .exp();
    if x >= 0.0 {
        1.0 - 0.5 * erfc
    } else {
        0.5 * erfc
    }
}

// ------------------------------------------------------------------------------------
// 1. Hidden terminals.
// ------------------------------------------------------------------------------------

/// Two clusters of `n` vehicles, 3 m across, at x = ∓800 m; a passive RSU at the origin.
/// Deterministic NLOS: inside a cluster everyone hears everyone; between clusters,
/// 1600 m, a frame arrives at -108 dBm, below the -105.4 dBm decode sensitivity and far
/// below energy detect, so the clusters are hidden from each other; at the receiver
/// both arrive at -100.4 dBm (SNR 8.2 dB: decodable alone, but at SIR 0 dB an overlap
/// destroys both). Returns the fraction of frames the receiver lost, one value per seed.
fn hidden_clusters(n: usize, beacon_bytes: u32, seeds: u64) -> (Vec<f64>, f64) {
    let mut losses = Vec::new();
    let mut t_tx = 0.0;
    for seed in 0..seeds {
        let mut ps = Vec::new();
        for cx in [-800.0, 800.0] {
            for i in 0..n {
                let a = i as f64 * std::f64::consts::TAU / n as f64;
                ps.push((cx + 1.5 * a.cos(), 1.5 * a.sin()));
            }
        }
        let text = format!(
            "seed = {seed}\nduration_s = 2.0\n[area]\nradius_m = 1000.0\n[vehicles]\ncount = {}\nmobility = \"static\"\n\
             positions = [{}]\n[rsus]\ncount = 1\npositions = [[0.0, 0.0]]\n[phy]\nbeacon_bytes = {beacon_bytes}\n\
             [propagation]\nlos_model = \"always-nlos\"\nnlos_sigma_db = 0.0\n{PLAIN}",
            2 * n,
            positions(&ps)
        );
        let sc = scenario(&text);
        t_tx = sc.phy.airtime.as_secs_f64();
        let r = direct::run(sc, |_| true);
        let rx = r.metrics.receptions_at(2 * n as u32).unwrap();
        losses.push(1.0 - rx.decoded as f64 / r.metrics.frames.transmitted as f64);
    }
    (losses, t_tx)
}

#[test]
fn hidden_terminals_lose_what_the_vulnerable_period_predicts() {
    // Derivation. A frame of cluster A that starts at t0 is lost at the receiver iff a
    // frame of cluster B starts in (t0 − T_tx, t0 + T_tx): if B started first, the
    // receiver is locked on B (no capture) and A is "receiver busy"; if B starts
    // during A, A's SINR drops to ~0 dB. B's vehicles send one beacon per period T at
    // phases that are uniform and independent of A's (they never hear A), so each
    // falls into the 2·T_tx vulnerable window with probability 2·T_tx/T, and
    //   loss = 1 − (1 − 2·T_tx/T)^n ≈ 1 − exp(−2·T_tx·λ_hidden),  λ_hidden = n/T.
    // With n = 5, 1000-byte beacons (T_tx = 1.353 ms) at 10 Hz: 0.1266.
    // Tolerance: 3 standard errors of the mean over 1200 seeds, plus 5 % of the model
    // for what it leaves out: binomial vs exponential (1.3 %), and B's vehicles
    // deferring to each other, which spreads their frames and widens the union of
    // their windows (≈ C(5,2)·(2·T_tx/T)·(0.6·T_tx/T) = +1.7 %); same-slot collisions
    // within a cluster are 6e-4 of the frames.
    let (losses, t_tx) = hidden_clusters(5, 1000, 1200);
    let (m, se) = mean_se(&losses);
    let model = 1.0 - (-2.0 * t_tx * 50.0).exp();
    assert!((t_tx - 1.353e-3).abs() < 1e-6);
    let tol = 3.0 * se + 0.05 * model;
    eprintln!("hidden clusters, n = 5, T_tx = {t_tx:.6} s: loss {m:.4} ± {se:.4}, model {model:.4}");
    assert!((m - model).abs() <= tol, "hidden-terminal loss {m:.4} ± {se:.4} vs 1 − exp(−2·T_tx·λ) = {model:.4}");
    // The small case, 300-byte beacons and 3 vehicles a side: 0.0249.
    let (losses, t_tx) = hidden_clusters(3, 300, 1200);
    let (m, se) = mean_se(&losses);
    let model = 1.0 - (-2.0 * t_tx * 30.0).exp();
    eprintln!("hidden clusters, n = 3, T_tx = {t_tx:.6} s: loss {m:.4} ± {se:.4}, model {model:.4}");
    assert!((m - model).abs() <= 3.0 * se + 0.05 * model, "{m:.4} ± {se:.4} vs {model:.4}");
}

#[test]
fn a_busy_receiver_makes_the_vulnerable_period_one_sided_for_the_stronger_cluster() {
    // The clusters at unequal distances: far F at x = −900 m (−101.7 dBm at the
    // receiver, SNR 7.0 dB) and near N at +420 m (−93.4 dBm); 1320 m apart, hidden
    // from each other (−106.0 dBm). An F frame is lost to any overlapping N frame
    // (SIR −8.3 dB), so its window is 2·T_tx: loss_F = 1 − exp(−2·T_tx·λ_N). An N frame
    // survives an F frame that starts after it (SINR 7.5 dB ≥ 5 dB) and is lost only
    // if the receiver was already locked on an F frame when it began (no capture). The
    // receiver locks on an F frame only if it is not locked on an N frame already (no
    // N frame started within T_tx before), probability exp(−T_tx·λ_N), so
    //   loss_N = 1 − exp(−T_tx·λ_F·exp(−T_tx·λ_N)).
    // Without the receiver-busy rule (a later, stronger frame taking the receiver)
    // loss_N would be ~0. Same tolerance as above.
    let n = 5;
    let (mut loss_far, mut loss_near) = (Vec::new(), Vec::new());
    let mut t_tx = 0.0;
    for seed in 0..1200u64 {
        let mut ps = Vec::new();
        for cx in [-900.0, 420.0] {
            for i in 0..n {
                let a = i as f64 * std::f64::consts::TAU / n as f64;
                ps.push((cx + 1.5 * a.cos(), 1.5 * a.sin()));
            }
        }
        let text = format!(
            "seed = {seed}\nduration_s = 2.0\n[area]\nradius_m = 1000.0\n[vehicles]\ncount = {}\nmobility = \"static\"\n\
             positions = [{}]\n[rsus]\ncount = 1\npositions = [[0.0, 0.0]]\n[phy]\nbeacon_bytes = 1000\n\
             [propagation]\nlos_model = \"always-nlos\"\nnlos_sigma_db = 0.0\n{PLAIN}",
            2 * n,
            positions(&ps)
        );
        let sc = scenario(&text);
        t_tx = sc.phy.airtime.as_secs_f64();
        let mut net = DirectNetwork::new(sc).trace();
        net.run_until_end(|_| true);
        let (mut sent, mut got) = ([0u64; 2], [0u64; 2]);
        for (node, d) in net.log.as_ref().unwrap() {
            match d {
                Downlink::TxStarted { .. } => sent[(*node as usize) / n] += 1,
                Downlink::Rx(i) if *node == 2 * n as u32 => got[i.frame.sender as usize / n] += 1,
                _ => {}
            }
        }
        loss_far.push(1.0 - got[0] as f64 / sent[0] as f64);
        loss_near.push(1.0 - got[1] as f64 / sent[1] as f64);
    }
    let lambda = n as f64 * 10.0;
    for (name, losses, model) in [
        ("far cluster, two-sided window", loss_far, 1.0 - (-2.0 * t_tx * lambda).exp()),
        ("near cluster, one-sided window", loss_near, 1.0 - (-t_tx * lambda * (-t_tx * lambda).exp()).exp()),
    ] {
        let (m, se) = mean_se(&losses);
        eprintln!("{name}: loss {m:.4} ± {se:.4}, model {model:.4}");
        assert!((m - model).abs() <= 3.0 * se + 0.05 * model, "{name}: loss {m:.4} ± {se:.4} vs model {model:.4}");
    }
}

// ------------------------------------------------------------------------------------
// 2. A fully connected broadcast domain.
// ------------------------------------------------------------------------------------

/// The Bianchi-type virtual-slot model of unsaturated periodic broadcast with
/// always-drawn backoff, for N nodes, beacon rate λ, slot σ, airtime T_tx, AIFS a and
/// backoff window W = CW + 1. Returns (collision probability of a frame, CBR).
///
/// Derivation. As in Bianchi's model, time is a sequence of virtual slots: idle
/// (length σ) or busy (length L = T_tx + a: the frame, then AIFS). A node's counter
/// decrements at the end of every idle slot and freezes in busy ones; the node
/// transmits in the slot in which its counter is 0 (this is exactly the channel's
/// countdown: slot boundaries are aligned to the end of the last busy period plus
/// AIFS). Two nodes that fire in the same slot collide; all others are deferred.
///
/// A beacon arrives during a slot with probability λ × (slot length) (uniform phases;
/// at most one per period) and draws B uniform in {0..W−1}; it fires in the first slot
/// after B idle slots have passed. Hence the firing probability of a node in slot u:
/// * after a busy slot: f = λL/W (only beacons that arrived during it, with B = 0);
/// * after an idle slot: f(K) = λσ + (λL/W)·K, where K counts the busy slots between
///   the W most recent idle slots: each busy slot brings a cohort λL of arrivals that
///   fires spread over the next W idle slots. This cohort is what per-slot decoupling
///   with a single τ misses (it underestimates collisions by half at N = 80).
///
/// Given K, nodes fire independently (Bianchi's decoupling): the slot is busy with
/// probability p(K) = 1 − (1 − f(K))^N, a busy run continues with b1 = 1 − (1 − λL/W)^N,
/// and K is a Markov chain at post-idle slots: K' = K − D + m, with m the busy run that
/// started (0 if the slot stayed idle, else geometric with parameter 1 − b1) and D the
/// busy slots of the gap that leaves the window, drawn by thinning, Binomial(K, 1/(W−1)).
/// Its stationary law π gives the firing intensity of every slot, and a tagged frame,
/// which fires in a slot with probability f, collides with probability
///   P_col = E[f · (1 − (1 − f)^(N−1))] / E[f].
/// The CBR is the busy slots' airtime over the total time. Flow balance holds: the
/// expected firings equal λ times the expected slot length (checked below).
fn broadcast_model(n: usize, lambda: f64, sigma: f64, t_tx: f64, aifs: f64, w: usize) -> (f64, f64) {
    let (nf, wf, l) = (n as f64, w as f64, t_tx + aifs);
    let f_busy = lambda * l / wf;
    let b1 = 1.0 - (1.0 - f_busy).powf(nf);
    let kmax = 120;
    let f = |k: usize| lambda * sigma + lambda * l * k as f64 / wf;
    let p = |k: usize| 1.0 - (1.0 - f(k)).powf(nf);
    let run: Vec<f64> = (0..kmax).map(|m| if m == 0 { 0.0 } else { b1.powi(m as i32 - 1) * (1.0 - b1) }).collect();
    let q = 1.0 / (wf - 1.0);
    let binom: Vec<Vec<f64>> = (0..kmax)
        .map(|k| {
            let mut row = vec![0.0; k + 1];
            let mut c = (1.0 - q).powi(k as i32);
            for (j, r) in row.iter_mut().enumerate() {
                *r = c;
                c *= (k - j) as f64 / (j + 1) as f64 * q / (1.0 - q);
            }
            row
        })
        .collect();
    let mut pi = vec![0.0; kmax];
    pi[0] = 1.0;
    for _ in 0..100_000 {
        let mut next = vec![0.0; kmax];
        for k in (0..kmax).filter(|&k| pi[k] > 1e-300) {
            for (d, b) in binom[k].iter().enumerate() {
                let (base, a) = (k - d, pi[k] * b);
                next[base] += a * (1.0 - p(k));
                for (m, r) in run.iter().enumerate().skip(1).take(kmax - 1 - base) {
                    next[base + m] += a * p(k) * r;
                }
            }
        }
        let diff: f64 = next.iter().zip(&pi).map(|(a, b)| (a - b).abs()).sum();
        pi = next;
        if diff < 1e-14 {
            break;
        }
    }
    // Per post-idle slot: p̄ of them start a busy run of mean length 1/(1 − b1), whose
    // slots after the first, and the idle slot ending it, are post-busy slots.
    let pbar: f64 = (0..kmax).map(|k| pi[k] * p(k)).sum();
    let post_busy = pbar / (1.0 - b1);
    let busy = pbar + post_busy * b1;
    let slots = 1.0 + post_busy;
    let duration = busy * l + (slots - busy) * sigma;
    let g = |f: f64| f * (1.0 - (1.0 - f).powf(nf - 1.0));
    let ef = post_busy * f_busy + (0..kmax).map(|k| pi[k] * f(k)).sum::<f64>();
    let efc = post_busy * g(f_busy) + (0..kmax).map(|k| pi[k] * g(f(k))).sum::<f64>();
    assert!((ef / (lambda * duration) - 1.0).abs() < 1e-6, "flow balance");
    (efc / ef, busy * t_tx / duration)
}

#[test]
fn a_broadcast_domain_follows_the_bianchi_type_model() {
    // N vehicles within 10 m × 10 m, deterministic LOS: every node senses every frame
    // from its first instant. Plain broadcast at 10 Hz, CW 15 (W = 16), 300-byte beacons
    // (T_tx = 420 µs), slot 10 µs, AIFS 52 µs. A frame collides iff another starts in
    // the same slot (the channel counts them: same_slot_starts).
    // Tolerance: the CBR within 1 % (the model's only approximation there is the
    // collision overlap, ~1 % of the airtime). P_col within 3 standard errors over 120
    // seeds plus 10 % of the model for its two approximations (decoupling given K, the
    // thinning of the dropped gap), both exact to first order in the load.
    for n in [10usize, 20, 40, 80] {
        let mut p_col = Vec::new();
        let mut cbr = Vec::new();
        for seed in 0..120 {
            let ps: Vec<(f64, f64)> = (0..n).map(|i| ((i % 10) as f64, (i / 10) as f64)).collect();
            let text = format!(
                "seed = {seed}\nduration_s = 4.0\n[area]\nradius_m = 100.0\n[vehicles]\ncount = {n}\nmobility = \"static\"\n\
                 positions = [{}]\n[rsus]\ncount = 0\n[propagation]\nlos_model = \"always-los\"\nlos_sigma_db = 0.0\n{PLAIN}",
                positions(&ps)
            );
            let r = direct::run(scenario(&text), |_| true);
            p_col.push(r.stats.same_slot_starts as f64 / r.metrics.frames.transmitted as f64);
            cbr.push(r.metrics.cbr_mean());
        }
        let (pc, pc_se) = mean_se(&p_col);
        let (cb, cb_se) = mean_se(&cbr);
        let (model_pc, model_cbr) = broadcast_model(n, 10.0, 10e-6, 420e-6, 52e-6, 16);
        eprintln!("broadcast domain, N = {n}: P_col {pc:.5} ± {pc_se:.5} (model {model_pc:.5}), CBR {cb:.4} (model {model_cbr:.4})");
        assert!(
            (cb - model_cbr).abs() <= 0.01 * model_cbr + 3.0 * cb_se,
            "N = {n}: CBR {cb:.4} vs model {model_cbr:.4}"
        );
        assert!(
            (pc - model_pc).abs() <= 3.0 * pc_se + 0.10 * model_pc,
            "N = {n}: collision probability {pc:.5} ± {pc_se:.5} vs model {model_pc:.5}"
        );
    }
}

// ------------------------------------------------------------------------------------
// 3. PRR vs distance, isolated link.
// ------------------------------------------------------------------------------------

/// The closed form of an isolated link at 20 dBm: decoded iff the received power
/// clears both the lock threshold N_f + SNR_th and, with no interference, the SINR
/// threshold, i.e. P_rx ≥ N_f + γ with γ = max(SNR_th, SINR_th) = 5 dB. With the LOS
/// state Bernoulli(P_LOS(d)), P_LOS(d) = min(1, 1.05·e^(−0.0114·d)), and log-normal
/// shadowing of σ_LOS = 2 dB, σ_NLOS = 4 dB around the log-distance mean:
///   PRR(d) = P_LOS·Φ((20 − PL_LOS(d) − N_f − γ)/2) + (1 − P_LOS)·Φ((20 − PL_NLOS(d) − N_f − γ)/4).
fn isolated_prr(d: f64) -> f64 {
    let nf = -174.0 + 10.0 * 1.08e6f64.log10() + 5.0;
    let margin = |n: f64| 20.0 - (47.85 + 10.0 * n * d.max(1.0).log10()) - nf - 5.0;
    let p_los = (1.05 * (-0.0114 * d).exp()).min(1.0);
    p_los * phi(margin(1.9) / 2.0) + (1.0 - p_los) * phi(margin(2.5) / 4.0)
}

/// One vehicle at the origin beaconing at `rate_hz`, and passive RSUs every 20 m from
/// 20 m to 1500 m along a ray (they never transmit: relaying is off). Returns, per
/// RSU, its distance and the fraction of the vehicle's frames it decoded.
fn isolated_link(seed: u64, duration_s: f64, rate_hz: f64, shadowing: &str) -> Vec<(f64, f64)> {
    let ds: Vec<f64> = (1..=75).map(|k| 20.0 * f64::from(k)).collect();
    let rsus: Vec<(f64, f64)> = ds.iter().map(|&d| (d * 0.6, d * 0.8)).collect();
    let text = format!(
        "seed = {seed}\nduration_s = {duration_s}\n[area]\nradius_m = 1600.0\n[vehicles]\ncount = 1\nmobility = \"static\"\n\
         positions = [[0.0, 0.0]]\n[rsus]\ncount = {}\npositions = [{}]\n[rate_game]\ninitial_rate_hz = {rate_hz}\n\
         [propagation]\nshadowing = \"{shadowing}\"\n{PLAIN}",
        rsus.len(),
        positions(&rsus)
    );
    let r = direct::run(scenario(&text), |_| true);
    // Per receiver, the frames whose reception ended (a frame still on air at the end
    // of the run has no outcome yet).
    ds.iter()
        .enumerate()
        .map(|(k, &d)| {
            let rx = r.metrics.receptions_at(1 + k as u32).unwrap();
            (d, rx.decoded as f64 / rx.total() as f64)
        })
        .collect()
}

#[test]
fn prr_of_an_isolated_link_is_the_los_mixture_of_log_normal_shadowing() {
    // i.i.d. channel: every frame is an independent trial, 2000 frames (50 Hz for 40 s).
    // Tolerance per distance: 4.5 binomial standard errors (75 distances: a correct
    // model fails one with probability 5e-4) plus 0.002 for the erfc fit and rounding.
    let rows = isolated_link(7, 40.0, 50.0, "iid");
    for (d, prr) in rows {
        let model = isolated_prr(d);
        let se = (model * (1.0 - model) / 2000.0).sqrt();
        assert!((prr - model).abs() <= 4.5 * se + 0.002, "d = {d} m: PRR {prr:.4} vs closed form {model:.4}");
    }
}

#[test]
fn the_correlated_channel_keeps_the_marginal_and_freezes_a_static_link() {
    // With `correlated` shadowing a link whose ends do not move keeps its LOS state and
    // shadowing: every frame of a run has the same fate at a given receiver (so a
    // retransmission over a bad static link is as bad as the first try). Over seeds,
    // the first draw of each link has the i.i.d. marginal, so the fraction of runs in
    // which a receiver decodes is the same closed form. 1500 runs of 5 frames each;
    // tolerance 4.5 binomial standard errors over seeds plus 0.002.
    let runs = 1500;
    let mut hits: BTreeMap<u64, f64> = BTreeMap::new();
    for seed in 0..runs {
        for (d, prr) in isolated_link(seed, 0.1, 50.0, "correlated") {
            assert!(prr == 0.0 || prr == 1.0, "seed {seed}, d = {d} m: a static link changed its fate ({prr})");
            *hits.entry(d as u64).or_default() += prr;
        }
    }
    for (d, h) in hits {
        let model = isolated_prr(d as f64);
        let se = (model * (1.0 - model) / runs as f64).sqrt();
        let got = h / runs as f64;
        assert!((got - model).abs() <= 4.5 * se + 0.002, "d = {d} m: {got:.4} of runs vs closed form {model:.4}");
    }
}

// ------------------------------------------------------------------------------------
// 4. PRR vs distance on a loaded channel.
// ------------------------------------------------------------------------------------

/// The 802.11p periodic-broadcast model with separate sensing and receiving ranges,
/// evaluated pair by pair on a line of vehicles (deterministic NLOS, 20 dBm, 10 Hz,
/// T_tx = 420 µs). For transmitter i and receiver r at distance d, with P_xy the
/// received power, a frame of i is received iff
/// * d is within the receiving range: P_ir ≥ N_f + 5 dB (else PRR = 0);
/// * no other vehicle h spoils it. Let "h senses i" mean h detects i's frame:
///   P_ih ≥ the sensing threshold (the -105.4 dBm decode sensitivity with receiver-busy
///   carrier sense, -85 dBm with the energy rule); "kill" mean P_ir/(N + P_hr) < 5 dB
///   (a single interferer breaks the SINR); "lock" mean P_hr ≥ -105.4 dBm.
///   - h senses i: h defers, unless it starts in the same slot (probability p_s per
///     pair, from the broadcast-domain model at the local density), which spoils i at
///     r if it kills or if r locks on h instead (h stronger at r);
///   - h hidden from i: its one frame per period starts within T_tx before i's (r is
///     then locked on h, or h kills i) or within T_tx after (h kills i): probability
///     λ·T_tx·[lock or kill] + λ·T_tx·[kill];
///   - receiver-busy sensing only: h senses i but missed i's preamble because it was
///     locked on a frame g of a node hidden from i that started at t0 − u; when g ends
///     h does not sense i and transmits into it if its beacon arrives within
///     T_tx + u − c before i ends (c = AIFS + B·σ its access): probability
///     Σ_g λ²·E_B[(T_tx − c)² + (T_tx² − c²)/2], counted if h kills i at r;
///   - the receiver itself (a vehicle) is half duplex: it spoils the frame if it starts
///     in the same slot (p_s) when it senses i, or within ±T_tx when it does not.
///
/// With k_h the probability that node h spoils the frame, the PRR lies between the
/// union bound 1 − Σ k_h (Boole's inequality: any dependence between the nodes) and
/// the product Π(1 − k_h) (independent starts). Hidden vehicles that sense each other
/// defer to each other, their starts exclude each other, and the truth moves towards
/// the union bound; sensing by summed energy (the energy rule) can add a little above
/// the product.
fn line_model_bounds(xs: &[f64], energy_cs: bool, p_s: f64) -> Vec<(f64, f64, f64)> {
    let pl = |d: f64| 47.85 + 25.0 * d.max(1.0).log10();
    let nf = -174.0 + 10.0 * 1.08e6f64.log10() + 5.0;
    let (sens, th, noise, lam, t) = (nf + 3.3, mw(5.0), mw(nf), 10.0, 420e-6);
    let cs = if energy_cs { -85.0 } else { sens };
    let missed_g: f64 = (0..16)
        .map(|b| 52e-6 + f64::from(b) * 10e-6)
        .filter(|&c| c < t)
        .map(|c| ((t - c).powi(2) + (t * t - c * c) / 2.0) / 16.0)
        .sum::<f64>()
        * lam
        * lam;
    let power = |a: f64, b: f64| 20.0 - pl((a - b).abs());
    let mut out = Vec::new();
    for (i, &xi) in xs.iter().enumerate() {
        for (r, &xr) in xs.iter().enumerate().filter(|&(r, _)| r != i) {
            let d = (xr - xi).abs();
            let p_ir = power(xi, xr);
            if mw(p_ir) < th * noise {
                out.push((d, 0.0, 0.0));
                continue;
            }
            let mut ks = vec![if p_ir >= cs { p_s } else { 2.0 * lam * t }];
            for (h, &xh) in xs.iter().enumerate().filter(|&(h, _)| h != i && h != r) {
                let p_hr = power(xh, xr);
                let kill = mw(p_ir) / (noise + mw(p_hr)) < th;
                let lock = p_hr >= sens;
                let k = if power(xh, xi) >= cs {
                    let mut k = if kill || (lock && p_hr >= p_ir) { p_s } else { 0.0 };
                    if !energy_cs && kill {
                        let n_g = xs
                            .iter()
                            .enumerate()
                            .filter(|&(g, &xg)| g != i && g != h && power(xg, xi) < cs && power(xg, xh) >= sens)
                            .count();
                        k += n_g as f64 * missed_g;
                    }
                    k
                } else {
                    lam * t * (f64::from(u8::from(lock || kill)) + f64::from(u8::from(kill)))
                };
                ks.push(k);
            }
            let union = (1.0 - ks.iter().sum::<f64>()).max(0.0);
            let product = ks.iter().map(|k| 1.0 - k).product::<f64>();
            out.push((d, union, product));
        }
    }
    out
}

#[test]
fn prr_on_a_loaded_highway_follows_the_sensing_and_receiving_range_model() {
    // 81 vehicles every 50 m on a 4 km straight road (deterministic NLOS), all at 10 Hz:
    // a receiving range of 1078 m, a sensing range of 1261 m (receiver-busy) or 193 m
    // (energy rule), CBR about 0.2. PRR of vehicle beacons at vehicle receivers, the
    // emulator's own prr_distance output, in 50 m bins, over 40 seeds; the model
    // averaged over the same pairs. Tolerance: within the bracket of the model's bounds,
    // widened by 3.5 standard errors over seeds.
    let xs: Vec<f64> = (0..81).map(|k| 50.0 * (f64::from(k) - 40.0)).collect();
    for cs in ["receiver-busy", "energy"] {
        let mut per_seed: Vec<BTreeMap<u64, f64>> = Vec::new();
        for seed in 0..40 {
            let ps: Vec<(f64, f64)> = xs.iter().map(|&x| (x, 0.0)).collect();
            let text = format!(
                "seed = {seed}\nduration_s = 6.0\n[area]\nradius_m = 2100.0\n[vehicles]\ncount = {}\nmobility = \"static\"\n\
                 positions = [{}]\n[rsus]\ncount = 0\n[phy]\ncarrier_sense = \"{cs}\"\n\
                 [propagation]\nlos_model = \"always-nlos\"\nnlos_sigma_db = 0.0\n[metrics]\nprr_bin_m = 50.0\n{PLAIN}",
                xs.len(),
                positions(&ps)
            );
            let mut net = DirectNetwork::new(scenario(&text));
            net.run_until_end(|_| true);
            per_seed.push(
                net.channel
                    .metrics
                    .prr_rows()
                    .into_iter()
                    .filter(|r| r.attempts > 0)
                    .map(|r| (r.distance_from_m as u64, r.prr))
                    .collect(),
            );
        }
        let mut model: BTreeMap<u64, (f64, f64, f64)> = BTreeMap::new();
        for (d, lo, hi) in line_model_bounds(&xs, cs == "energy", 2e-4) {
            let e = model.entry(d as u64).or_default();
            *e = (e.0 + lo, e.1 + hi, e.2 + 1.0);
        }
        let mut far_checked = 0;
        for (d, (lo, hi, n)) in model.into_iter().filter(|(d, _)| *d <= 1200) {
            let (lo, hi) = (lo / n, hi / n);
            let xs: Vec<f64> = per_seed.iter().filter_map(|m| m.get(&d).copied()).collect();
            let (prr, se) = mean_se(&xs);
            eprintln!("loaded highway, {cs}, {d} m: PRR {prr:.4} ± {se:.4}, model [{lo:.4}, {hi:.4}]");
            assert!(
                prr >= lo - 3.5 * se && prr <= hi + 3.5 * se,
                "{cs}, d = {d} m: PRR {prr:.4} ± {se:.4} outside the model's [{lo:.4}, {hi:.4}]"
            );
            far_checked += u32::from(d >= 700 && hi > 0.0);
        }
        assert!(far_checked >= 7, "the hidden-terminal range was checked");
    }
}
