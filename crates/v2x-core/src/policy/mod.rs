//! The policies a node adapts by: a vehicle's beacon rate (the paper's game
//! ([`game`]), ETSI DCC, reactive or adaptive ([`dcc`]), or fixed) and an RSU's
//! transmit power (the paper's power game, [`power`]).

pub mod dcc;
pub mod game;
pub mod power;

use crate::config::{RateChange, RatePolicyName};
use crate::scenario::Scenario;
use crate::time::SimDuration;
use dcc::{Limeric, ReactiveDcc};
use game::PaperRateGame;

/// A vehicle's beacon-rate policy as it runs: the paper's game, a fixed rate, or ETSI
/// DCC (reactive or adaptive), chosen by the scenario's `rate_policy`.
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
    /// The policy of the scenario's vehicles.
    pub fn new(sc: &Scenario) -> RatePolicy {
        let d = &sc.dcc;
        match sc.rate_policy {
            RatePolicyName::Game => RatePolicy::Game(sc.rate_game.clone()),
            RatePolicyName::Fixed => RatePolicy::Fixed,
            RatePolicyName::DccReactive => {
                RatePolicy::Reactive(Box::new(ReactiveDcc::new(&d.reactive, d.min_rate_hz, d.max_rate_hz)))
            }
            RatePolicyName::DccAdaptive => {
                RatePolicy::Adaptive(Box::new(Limeric::new(&d.adaptive, sc.phy.airtime, d.min_rate_hz, d.max_rate_hz)))
            }
        }
    }

    /// The rate at the start [Hz].
    pub fn initial_rate_hz(&self, sc: &Scenario) -> f64 {
        match self {
            RatePolicy::Game(_) | RatePolicy::Fixed => sc.initial_rate_hz,
            RatePolicy::Reactive(r) => r.rate_hz(),
            RatePolicy::Adaptive(l) => l.rate_hz(),
        }
    }

    /// The interval between updates and where each update puts the next beacon.
    pub fn clock(&self, sc: &Scenario) -> Option<(SimDuration, RateChange)> {
        match self {
            RatePolicy::Game(_) => Some((sc.rate_interval, sc.on_rate_change)),
            RatePolicy::Fixed => None,
            RatePolicy::Reactive(_) => Some((sc.dcc_cbr_interval, sc.dcc_on_rate_change)),
            RatePolicy::Adaptive(_) => Some((sc.dcc_adaptive_interval, sc.dcc_on_rate_change)),
        }
    }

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
