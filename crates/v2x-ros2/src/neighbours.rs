//! Participants of other DDS domains that reached this one.
//!
//! A DDS domain is a port range (DDSI-RTPS § 9.6.1.1: 7400 + 250·domain onwards), and
//! a participant of domain d listens on ports of d's range. A peer that probes unicast
//! discovery ports far enough (Cyclone DDS with a large `MaxAutoParticipantIndex`)
//! reaches the next domain's discovery port, and RustDDS 0.15 answers it: it checks
//! neither the SPDP `PID_DOMAIN_ID` nor the port (docs/upstream-rustdds.md). Such a peer
//! reads the run's user-facing topics as if it were on the run's domain. (Everything it
//! could write into the run's protocol is refused already: it lacks the run secret.)
//!
//! This watch cannot refuse it from our side of RustDDS's API, but it finds it: every
//! second it looks at the endpoints discovery matched, and an endpoint whose locators
//! are ports of another domain's range belongs to a participant of another domain. Each
//! such participant is counted (`transport.json` `foreign_domain_participants`) and
//! named once in the log, with the domain its ports belong to and a topic it uses.

use std::collections::BTreeSet;
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// The first port of domain 0 (DDSI-RTPS PB).
const PORT_BASE: u32 = 7400;
/// Ports per domain (DG).
const DOMAIN_GAIN: u32 = 250;

/// The domain whose range holds UDP `port`, by the standard mapping.
pub(crate) fn domain_of_port(port: u32) -> Option<u32> {
    port.checked_sub(PORT_BASE).map(|p| p / DOMAIN_GAIN)
}

/// What the watch found.
#[derive(Debug, Default)]
struct Found {
    participants: BTreeSet<[u8; 12]>,
}

fn prefix(b: &[u8]) -> [u8; 12] {
    let mut p = [0u8; 12];
    let n = b.len().min(12);
    p[..n].copy_from_slice(&b[..n]);
    p
}

/// The watch: a task until dropped.
pub(crate) struct NeighbourWatch {
    found: Arc<Mutex<Found>>,
    task: tokio::task::JoinHandle<()>,
}

impl NeighbourWatch {
    /// Watch `ctx`'s discoveries for participants of domains other than `domain`.
    pub(crate) fn start(ctx: &ros2_client::Context, domain: u16) -> NeighbourWatch {
        let found: Arc<Mutex<Found>> = Arc::default();
        let dp = ctx.domain_participant();
        let f = found.clone();
        let task = tokio::spawn(async move {
            let mut tick = tokio::time::interval(Duration::from_secs(1));
            loop {
                tick.tick().await;
                let mut seen: Vec<([u8; 12], u32, String)> = Vec::new();
                for r in dp.discovered_readers() {
                    let p = &r.reader_proxy;
                    if let Some(d) = foreign(&p.unicast_locator_list, domain) {
                        seen.push((
                            prefix(p.remote_reader_guid.prefix.as_ref()),
                            d,
                            r.subscription_topic_data.topic_name.clone(),
                        ));
                    }
                }
                for w in dp.discovered_writers() {
                    let p = &w.writer_proxy;
                    if let Some(d) = foreign(&p.unicast_locator_list, domain) {
                        seen.push((
                            prefix(p.remote_writer_guid.prefix.as_ref()),
                            d,
                            w.publication_topic_data.topic_name.clone(),
                        ));
                    }
                }
                let Ok(mut g) = f.lock() else { return };
                for (prefix, d, topic) in seen {
                    if g.participants.insert(prefix) {
                        let hex: String = prefix.iter().map(|b| format!("{b:02x}")).collect();
                        tracing::warn!(
                            "a participant of DDS domain {d} ({hex}) reached this run on domain {domain} and uses {topic}: counted in transport.json foreign_domain_participants (RustDDS cannot refuse it; use DDS Security to keep readers out)"
                        );
                    }
                }
            }
        });
        NeighbourWatch { found, task }
    }

    /// Participants of other domains found so far.
    pub(crate) fn count(&self) -> u64 {
        self.found.lock().map_or(0, |f| f.participants.len() as u64)
    }
}

impl Drop for NeighbourWatch {
    fn drop(&mut self) {
        self.task.abort();
    }
}

/// The other domain the locators' ports belong to, if they name one (RustDDS's
/// `Locator` converts into a socket address; port 0 for a locator that is not UDP).
fn foreign<L: Copy + Into<std::net::SocketAddr>>(locators: &[L], own: u16) -> Option<u32> {
    locators.iter().find_map(|l| {
        let port = u32::from((*l).into().port());
        (port != 0).then_some(())?;
        domain_of_port(port).filter(|d| *d != u32::from(own))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ports_map_to_their_domain() {
        // Discovery unicast of participant 0 on domain 62, and what Cyclone's 120th
        // participant index on domain 61 probes: the same port.
        assert_eq!(domain_of_port(7400 + 250 * 62 + 10), Some(62));
        assert_eq!(domain_of_port(7410 + 250 * 61 + 2 * 120), Some(62));
        assert_eq!(domain_of_port(7410 + 250 * 61 + 2 * 119 + 1), Some(61));
        assert_eq!(domain_of_port(80), None);
    }
}
