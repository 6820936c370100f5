//! `[mechanisms]`: a switch for each mechanism of the paper's adaptive MAC.

use serde::{Deserialize, Serialize};

/// Switches for each mechanism; all on is the paper's adaptive MAC.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Mechanisms {
    /// Density-aware CW (off: CW = `mac.cw_min_base`).
    pub adaptive_cw: bool,
    /// Implicit ACK and retransmission (off: each beacon is sent once).
    pub retransmissions: bool,
    /// RSUs relay vehicle beacons.
    pub rsu_relaying: bool,
    /// Beacon-rate game (off: fixed `rate_game.initial_rate_hz`).
    pub rate_game: bool,
    /// RSU power game (off: fixed `power_game.default_power_dbm`).
    pub power_game: bool,
}

impl Default for Mechanisms {
    fn default() -> Self {
        Mechanisms { adaptive_cw: true, retransmissions: true, rsu_relaying: true, rate_game: true, power_game: true }
    }
}

impl Mechanisms {
    /// Every mechanism off: plain 802.11p broadcast.
    pub const NONE: Mechanisms = Mechanisms {
        adaptive_cw: false,
        retransmissions: false,
        rsu_relaying: false,
        rate_game: false,
        power_game: false,
    };
}
