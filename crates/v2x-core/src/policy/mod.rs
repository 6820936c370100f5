//! The policies a node adapts by: a vehicle's beacon rate (the paper's game
//! ([`game`]), ETSI DCC, reactive or adaptive ([`dcc`]), or fixed) and an RSU's
//! transmit power (the paper's power game, [`power`]).

pub mod dcc;
pub mod game;
pub mod power;

use dcc::{Limeric, ReactiveDcc};
use game::PaperRateGame;

/// A vehicle's beacon-rate policy as it runs: the paper's game, a fixed rate, or ETSI
/// DCC (reactive or adaptive), chosen by the scenario's `rate_policy` (the vehicle
/// builds it, and runs it on the clock the scenario gives each policy).
#[derive(Debug, Clone)]
pub enum RatePolicy {
    /// The paper's game (Algorithm 1).
    Game(PaperRateGame),
    /// The initial rate, always.
    Fixed,
    /// Reactive DCC: the state machine of TS 102 687.
    Reactive(Box<ReactiveDcc>),
    /// Adaptive DCC: LIMERIC.
    Adaptive(Box<Limeric>),
}

impl RatePolicy {
    /// A CBR measurement of the vehicle's radio (DCC policies only use it).
    pub fn observe_cbr(&mut self, cbr: f64) {
        match self {
            RatePolicy::Reactive(r) => r.observe(cbr),
            RatePolicy::Adaptive(l) => l.observe(cbr),
            RatePolicy::Game(_) | RatePolicy::Fixed => {}
        }
    }

    /// One update: the rate from now on [Hz].
    pub fn update(&mut self, n_est: u32, current_hz: f64) -> f64 {
        match self {
            RatePolicy::Game(g) => g.choose(n_est, current_hz),
            RatePolicy::Fixed => current_hz,
            RatePolicy::Reactive(r) => {
                r.update();
                r.rate_hz()
            }
            RatePolicy::Adaptive(l) => {
                l.update();
                l.rate_hz()
            }
        }
    }
}
