//! The policies a node adapts by: a vehicle's beacon rate (the paper's game
//! ([`game`]), ETSI DCC, reactive or adaptive ([`dcc`]), or fixed) and an RSU's
//! transmit power (the paper's power game, [`power`]).

pub mod dcc;
pub mod game;
pub mod power;
