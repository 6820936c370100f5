//! The ROS 2 transport: every vehicle and RSU a tokio task holding its own ROS 2 node,
//! the channel another node, exchanging the protocol over real DDS (ros2-client on
//! RustDDS). Two roles, in one process or many:
//!
//! * the **channel** ([`channel`]): owns the scenario and the run id and publishes both
//!   on `/v2x/scenario`; waits until every node of the scenario has announced itself
//!   for this run; then drives the conservative time protocol and writes the results;
//! * a **node host** ([`host`]): a group of node machines in one process (one DDS
//!   participant), each behind its own ROS 2 node, answering the channel's steps.
//!
//! `v2x-emu run` composes both in one process ([`run`]); `v2x-emu channel`
//! ([`run_channel`]) and `v2x-emu nodes` ([`run_nodes`]) run them apart, on one host or
//! several (discovery `subnet`). Every layout gives the same results: the protocol is
//! per node and does not care which process hosts which node.
//!
//! Time protocol (conservative, owned by the channel):
//! 1. At instant `t` the channel processes its own events, then sends a `Downlink` step
//!    to every node that must act at `t`: its timer is due, one of its transmissions
//!    ended, or it is reactive and decoded a frame. Other deliveries (frames decoded by
//!    a vehicle, `TxStarted`) are batched into the node's next step: exact, because a
//!    vehicle never acts on a reception by itself.
//! 2. A step carries everything since the node's previous step, each item with a
//!    per-node delivery index, so the node checks completeness and order itself.
//! 3. The channel waits for the `Uplink` answer (same `seq`) of every node it stepped,
//!    from that node's own writer only, then applies the answers in node-id order.
//!
//! Membership and liveness: every protocol message carries the run id, and messages of
//! other runs are ignored, so runs on one domain do not mix. A node is bound to the
//! writer of its first hello; a second process announcing the same id, an id outside
//! the scenario, or an announcement after the start is refused on `/v2x/membership`.
//! Every process publishes a heartbeat every 200 ms; a node whose process falls silent
//! is lost (the run ends naming every lost node, or, in paced runs with
//! `OnNodeLoss::Continue`, the node is marked down and the run goes on).

pub mod auth;
mod channel;
pub mod dds;
mod echo;
mod error;
pub mod external;
mod host;
mod neighbours;
mod options;
pub mod pingpong;
mod process;
pub mod wire;

pub use auth::{RunSecret, SecretError};
pub use echo::echo;
pub use error::{Failure, Ros2Error, TransportStats};
pub use options::{NodesOptions, OnNodeLoss, Pace, Ros2Options};
pub use process::{current_cpu, ensure_fd_limit, FDS_BASE, FDS_PER_NODE};
pub use wire::IdSpec;

use process::Pinned;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use v2x_core::protocol::NodeId;
use v2x_core::run::RunResult;
use v2x_core::scenario::Scenario;
use v2x_core::time::SimTime;

fn setup<E: std::fmt::Display>(what: &str) -> impl FnOnce(E) -> Ros2Error + '_ {
    move |e| Ros2Error::Setup(format!("{what}: {e}"))
}

/// The whole network in one process: the channel and every node, one DDS participant.
/// `stop` ends the run early (outputs are marked partial); `progress` gets the
/// simulated time about once per simulated second.
pub fn run(
    sc: Arc<Scenario>,
    opts: Ros2Options,
    sinks: v2x_core::stream::Sinks,
    stop: Arc<AtomicBool>,
    progress: impl FnMut(SimTime) + Send,
) -> Result<(RunResult, TransportStats), Failure> {
    check_paced(&sc, opts.pace)?;
    ensure_fd_limit(u64::from(sc.nodes()))?;
    let _pinned = Pinned::to(opts.pin_cpu)?;
    process::block_on(async {
        let ctx = dds::context(opts.domain_id, opts.discovery).map_err(setup("DDS participant"))?;
        let run_id = opts.run_id.clone().unwrap_or_else(wire::new_run_id);
        // One process: the secret never leaves it.
        let mut opts = opts;
        let secret = match opts.secret.take() {
            Some(s) => s,
            None => RunSecret::generate().map_err(|e| Ros2Error::Setup(e.to_string()))?,
        };
        let key = secret.key(&run_id);
        opts.secret = Some(secret);
        let mut chan = channel::ChannelSide::new(&ctx, sc.clone(), run_id.clone(), &opts)?;
        chan.set_sinks(sinks);
        let ids: Vec<NodeId> = (0..sc.nodes()).collect();
        let faults = host::Faults { stall: opts.stall, drop_every: opts.drop_every };
        // A scenario without nodes runs the channel alone (and measures nothing, as on
        // the direct transport).
        let hosted = if ids.is_empty() {
            None
        } else {
            Some(host::NodeHost::start(
                &ctx,
                sc.clone(),
                run_id,
                &key,
                &ids,
                host::ChannelWriters::Exact(chan.downlink_gids()),
                faults,
            )?)
        };
        // In one process the channel knows each node's writer before its hello.
        if let Some(h) = &hosted {
            chan.expect_writers(h.uplink_gids());
        }
        let mut result = chan.run(&ctx, stop, progress).await;
        let feeds = hosted.as_ref().map(host::NodeHost::feed_stats).unwrap_or_default();
        if v2x_core::budget::refused().is_some() {
            // A DDS thread is held: dropping the participant would wait for it for good.
            // The process ends soon after its outputs are written.
            std::mem::forget(hosted);
            std::mem::forget(ctx);
        } else if let Some(h) = hosted {
            h.shutdown().await;
        }
        match &mut result {
            Ok((_, ts)) => ts.external_feeds = feeds,
            Err(Failure { partial: Some(p), .. }) => p.1.external_feeds = feeds,
            Err(_) => {}
        }
        result
    })?
}

/// External vehicles need a paced run.
fn check_paced(sc: &Scenario, pace: Pace) -> Result<(), Ros2Error> {
    if pace == Pace::Max && sc.vehicles > sc.emulated {
        return Err(Ros2Error::Unpaced { vehicles: wire::name_list(sc, sc.emulated..sc.vehicles) });
    }
    Ok(())
}

/// The channel alone (`v2x-emu channel`): publishes the scenario, waits for the node
/// processes, runs, and returns the results.
pub fn run_channel(
    sc: Arc<Scenario>,
    opts: Ros2Options,
    sinks: v2x_core::stream::Sinks,
    stop: Arc<AtomicBool>,
    progress: impl FnMut(SimTime) + Send,
) -> Result<(RunResult, TransportStats), Failure> {
    check_paced(&sc, opts.pace)?;
    let _pinned = Pinned::to(opts.pin_cpu)?;
    process::block_on(async {
        let ctx = dds::context(opts.domain_id, opts.discovery).map_err(setup("DDS participant"))?;
        let run_id = opts.run_id.clone().unwrap_or_else(wire::new_run_id);
        let mut opts = opts;
        if opts.secret.is_none() {
            let s = RunSecret::generate().map_err(|e| Ros2Error::Setup(e.to_string()))?;
            tracing::warn!(
                run = %run_id,
                "no run secret given (--run-secret, {}): generated one; start the node processes with {}={}",
                auth::SECRET_ENV,
                auth::SECRET_ENV,
                s.to_text()
            );
            opts.secret = Some(s);
        }
        let mut chan = channel::ChannelSide::new(&ctx, sc.clone(), run_id, &opts)?;
        chan.set_sinks(sinks);
        let result = chan.run(&ctx, stop, progress).await;
        if v2x_core::budget::refused().is_some() {
            // A DDS thread is held: dropping the participant would wait for it for good.
            std::mem::forget(ctx);
        }
        result
    })?
}

/// What a node host did.
#[derive(Debug, Clone)]
pub struct NodesReport {
    /// The run joined.
    pub run_id: String,
    /// The nodes hosted, by name.
    pub nodes: String,
    /// The run ended normally (every node answered its END step).
    pub finished: bool,
}

/// A group of nodes in one process (`v2x-emu nodes --ids ...`): takes the scenario from
/// the channel, hosts the nodes until the channel ends the run, and leaves. `stop`
/// (SIGTERM, Ctrl-C) makes it leave at once.
pub fn run_nodes(ids: IdSpec, opts: NodesOptions, stop: Arc<AtomicBool>) -> Result<NodesReport, Ros2Error> {
    process::block_on(host::run_remote(ids, opts, stop))?
}
