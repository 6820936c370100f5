//! `[relay]`: how RSUs relay vehicle beacons.

use super::error::{within, within_u, ConfigError};
use serde::{Deserialize, Serialize};

/// RSU relaying.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RelayConfig {
    /// Capacity of the forwarding queue (oldest dropped first) [frames].
    pub queue_capacity: u32,
    /// A queued relay older than this is dropped [ms].
    pub max_age_ms: f64,
    /// Cancel a queued relay when another RSU is overheard relaying the same beacon.
    pub suppress_duplicates: bool,
    /// Relay a retransmission of a beacon already relayed again (once per
    /// retransmission), as 802.11 receivers re-acknowledge duplicates (revised decision).
    pub reack_duplicates: bool,
}

impl Default for RelayConfig {
    fn default() -> Self {
        RelayConfig { queue_capacity: 100, max_age_ms: 500.0, suppress_duplicates: true, reack_duplicates: true }
    }
}

impl RelayConfig {
    pub(super) fn validate(&self) -> Result<(), ConfigError> {
        let rl = self;
        within_u("relay.queue_capacity", rl.queue_capacity, 1, 1_000_000)?;
        within("relay.max_age_ms", rl.max_age_ms, 0.01, 3_600_000.0)?;

        Ok(())
    }
}
