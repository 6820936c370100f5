//! `v2x-emu nodes`: a node host in a process of its own. It finds its run on
//! `/v2x/scenario`, hosts its nodes, and leaves when the channel says the run is over,
//! stops, or refuses one of its nodes.

use super::{ChannelWriters, Faults, NodeHost};
use crate::auth::RunKey;
use crate::dds;
use crate::wire::{self, role};
use crate::{setup, IdSpec, NodesOptions, NodesReport, Ros2Error};
use futures::StreamExt;
use ros2_client::{Gid, Subscription};
use std::collections::{BTreeMap, BTreeSet};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};
use v2x_core::config::Config;
use v2x_core::scenario::Scenario;
use v2x_msgs as msgs;

/// A scenario seen on `/v2x/scenario`, with its writer.
struct Seen {
    msg: msgs::Scenario,
    writer: Gid,
}

/// `v2x-emu nodes`: find the run, host the nodes, leave when the channel says the run
/// is over (or stops, or refuses one of ours).
pub(crate) async fn run_remote(
    spec: IdSpec,
    opts: NodesOptions,
    stop: Arc<AtomicBool>,
) -> Result<NodesReport, Ros2Error> {
    let ctx = dds::context(opts.domain_id, opts.discovery).map_err(setup("DDS participant"))?;
    // The host's own endpoints live on a node of its own, /v2x/nodes_<pid>.
    let mut hn = dds::lean_node(&ctx, &format!("nodes_{}", std::process::id())).map_err(setup("host node"))?;
    let t = |node: &ros2_client::Node, topic: &str, ty: &str, qos: &ros2_client::QosProfile| {
        dds::topic(node, topic, ty, qos).map_err(|e| Ros2Error::Setup(format!("topic {topic}: {e}")))
    };
    let sc_topic = t(&hn, wire::SCENARIO, msgs::Scenario::NAME, &dds::qos_latched(16))?;
    let sc_sub = hn.create_subscription::<msgs::Scenario>(&sc_topic, None).map_err(setup("scenario subscription"))?;
    let mb_topic = t(&hn, wire::MEMBERSHIP, msgs::Membership::NAME, &dds::qos_latched(64))?;
    let mb_sub =
        hn.create_subscription::<msgs::Membership>(&mb_topic, None).map_err(setup("membership subscription"))?;
    let hb_topic = t(&hn, wire::HEARTBEAT, msgs::Heartbeat::NAME, &dds::qos_protocol(256))?;
    let hb_sub = hn.create_subscription::<msgs::Heartbeat>(&hb_topic, None).map_err(setup("heartbeat subscription"))?;

    let Some(seen) = find_run(&sc_sub, &opts, &stop).await? else {
        return Ok(NodesReport { run_id: String::new(), nodes: String::new(), finished: false });
    };
    let run_id = seen.msg.run_id.clone();
    let bad = |why: String| Ros2Error::BadScenario { run_id: run_id.clone(), why };
    if seen.msg.version != env!("CARGO_PKG_VERSION") {
        return Err(bad(format!(
            "the channel is v2x-emu {}, this node process is {}",
            seen.msg.version,
            env!("CARGO_PKG_VERSION")
        )));
    }
    let config: Config =
        serde_json::from_str(&seen.msg.config_json).map_err(|e| bad(format!("not a scenario: {e}")))?;
    let sc = Arc::new(Scenario::new(&config).map_err(|e| bad(e.to_string()))?);
    let ids = spec.resolve(&sc).map_err(|e| bad(e.to_string()))?;
    if let Some(admit) = &opts.admit {
        admit(&v2x_core::budget::estimate(&sc, v2x_core::budget::Hosting::Ros2 { hosted: ids.len() as u32 }))
            .map_err(|e| bad(e.to_string()))?;
    }
    let names = wire::name_list(&sc, ids.iter().copied());
    tracing::info!(run = %run_id, "joining with {names}");
    let chan = ChannelWriters::Participant(wire::participant(seen.writer));
    let key = opts.secret.key(&run_id);
    let mut host = NodeHost::start(&ctx, sc.clone(), run_id.clone(), &key, &ids, chan.clone(), Faults::default())?;

    let ctx_run = RunCtx { run_id: &run_id, key: &key, sc: &sc, names: &names, chan: &chan };
    let outcome = serve(&mut host, &mb_sub, &hb_sub, &ctx_run, &opts, &stop).await;
    if v2x_core::budget::refused().is_some() {
        // A DDS thread is held: dropping the participant would wait for it for good.
        std::mem::forget((host, sc_sub, mb_sub, hb_sub, hn, ctx));
        return outcome.map(|finished| NodesReport { run_id, nodes: names, finished });
    }
    host.shutdown().await;
    // The streams, then the subscriptions, then the host node drop, in that order.
    outcome.map(|finished| NodesReport { run_id, nodes: names, finished })
}

/// What `serve` knows of the run it joined.
struct RunCtx<'a> {
    run_id: &'a str,
    key: &'a RunKey,
    sc: &'a Scenario,
    names: &'a str,
    chan: &'a ChannelWriters,
}

/// The scenario to join: the one of `--run-id`, or the only run on the domain, among
/// the scenarios tagged with this process's run secret; a scenario without the tag
/// (a forger that copied the run id, or a run with another secret) is dropped and
/// counted (None: stopped by a signal first).
async fn find_run(
    sc_sub: &Subscription<msgs::Scenario>,
    opts: &NodesOptions,
    stop: &AtomicBool,
) -> Result<Option<Seen>, Ros2Error> {
    let stream = sc_sub.async_stream();
    futures::pin_mut!(stream);
    let deadline = Instant::now() + opts.start_timeout;
    let mut runs: BTreeMap<String, Seen> = BTreeMap::new();
    let mut settle: Option<Instant> = None;
    let mut refused: BTreeMap<String, u64> = BTreeMap::new();
    loop {
        if stop.load(Ordering::Relaxed) {
            return Ok(None);
        }
        if let Some(s) = settle.filter(|s| Instant::now() >= *s) {
            let _ = s;
            break;
        }
        let until = settle.unwrap_or(deadline).min(Instant::now() + Duration::from_millis(100));
        if Instant::now() >= deadline && settle.is_none() {
            if !refused.is_empty() {
                return Err(unauthenticated(&refused, opts));
            }
            return Err(Ros2Error::NoScenario {
                run_id: opts.run_id.clone(),
                domain: opts.domain_id,
                timeout_s: opts.start_timeout.as_secs_f64(),
            });
        }
        match tokio::time::timeout(until.saturating_duration_since(Instant::now()), stream.next()).await {
            Ok(Some(Ok((mut m, info)))) => {
                if opts.run_id.as_ref().is_some_and(|r| *r != m.run_id) {
                    continue;
                }
                if !opts.impostor && !opts.secret.key(&m.run_id).verify(&mut m, &info.publisher_gid()) {
                    let n = refused.entry(m.run_id.clone()).or_default();
                    *n += 1;
                    tracing::warn!(
                        "scenario of run {} from writer {} dropped: not tagged with this process's run secret (fingerprint {})",
                        m.run_id,
                        wire::gid_hex(&info.publisher_gid()),
                        opts.secret.fingerprint()
                    );
                    continue;
                }
                let found = m.run_id.clone();
                runs.insert(found, Seen { msg: m, writer: info.publisher_gid() });
                if opts.run_id.is_some() {
                    break;
                }
                // Let the scenarios of other runs on this domain arrive too.
                settle.get_or_insert(Instant::now() + Duration::from_millis(500));
            }
            Ok(Some(Err(e))) => tracing::warn!("undecodable scenario dropped: {e:?}"),
            Ok(None) => break,
            Err(_) => {}
        }
    }
    if runs.len() > 1 {
        return Err(Ros2Error::ManyRuns { runs: runs.keys().cloned().collect::<Vec<_>>().join(", ") });
    }
    match runs.into_values().next() {
        Some(s) => Ok(Some(s)),
        None if !refused.is_empty() => Err(unauthenticated(&refused, opts)),
        None => Err(Ros2Error::NoScenario {
            run_id: opts.run_id.clone(),
            domain: opts.domain_id,
            timeout_s: opts.start_timeout.as_secs_f64(),
        }),
    }
}

/// Only scenarios without this secret's tag were seen.
fn unauthenticated(refused: &BTreeMap<String, u64>, opts: &NodesOptions) -> Ros2Error {
    Ros2Error::Unauthenticated {
        count: refused.values().sum(),
        runs: refused.keys().cloned().collect::<Vec<_>>().join(", "),
        domain: opts.domain_id,
        fingerprint: opts.secret.fingerprint(),
    }
}

/// Serve until the run is over (Ok(true) when every node answered its end), the
/// channel stops, refuses one of ours, or we are told to go (Ok(false)).
async fn serve(
    host: &mut NodeHost,
    mb_sub: &Subscription<msgs::Membership>,
    hb_sub: &Subscription<msgs::Heartbeat>,
    run: &RunCtx<'_>,
    opts: &NodesOptions,
    stop: &AtomicBool,
) -> Result<bool, Ros2Error> {
    let RunCtx { run_id, key, sc, names, chan } = *run;
    let writers: BTreeSet<Vec<u8>> = host.uplink_gids().iter().map(|g| g.as_bytes()[..16].to_vec()).collect();
    let mb_stream = mb_sub.async_stream();
    futures::pin_mut!(mb_stream);
    let hb_stream = hb_sub.async_stream();
    futures::pin_mut!(hb_stream);
    let mut last_beat = Instant::now();
    let mut ended = 0usize;
    let mut tick = tokio::time::interval(Duration::from_millis(100));
    loop {
        tokio::select! {
            _ = tick.tick() => {
                if let Some(bytes) = v2x_core::budget::refused() {
                    break Err(Ros2Error::MemoryRefused { bytes, t: None });
                }
                if stop.load(Ordering::Relaxed) {
                    tracing::warn!(run = %run_id, "leaving on a signal");
                    break Ok(false);
                }
                let silent = last_beat.elapsed();
                if silent > opts.channel_timeout {
                    break Err(Ros2Error::ChannelLost { run_id: run_id.to_string(), after_s: opts.channel_timeout.as_secs_f64() });
                }
            }
            Some(id) = host.ended.recv() => {
                ended += 1;
                let _ = id;
                if ended == host.count {
                    tracing::info!(run = %run_id, "every node answered the end of the run");
                }
            }
            Some(item) = mb_stream.next() => {
                if let Ok((mut m, info)) = item {
                    if m.run_id == run_id && writers.contains(&m.writer) && chan.accepts(0, info.publisher_gid()) && key.verify(&mut m, &info.publisher_gid()) {
                        break Err(Ros2Error::Refused { run_id: run_id.to_string(), node: sc.node_name(m.node), reason: m.reason });
                    }
                }
            }
            Some(item) = hb_stream.next() => {
                if let Ok((mut hb, info)) = item {
                    if hb.run_id == run_id && hb.role == role::CHANNEL && chan.accepts(0, info.publisher_gid()) && key.verify(&mut hb, &info.publisher_gid()) {
                        last_beat = Instant::now();
                        if hb.finished {
                            if !host.started() {
                                break Err(Ros2Error::Refused {
                                    run_id: run_id.to_string(),
                                    node: names.to_string(),
                                    reason: "the run was over before this process joined".into(),
                                });
                            }
                            // END answers already given but not yet counted here.
                            while host.ended.try_recv().is_ok() {
                                ended += 1;
                            }
                            break Ok(ended == host.count);
                        }
                    }
                }
            }
        }
    }
}
