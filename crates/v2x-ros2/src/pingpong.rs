//! The cost of a bare DDS round trip on this host, without the model: the floor under
//! the ros2 transport's wall time (`bench`). Two ROS 2 nodes on one participant, laid
//! out as a run is (the asking side on the runtime's driving thread, the answering one
//! a task on its worker, both pinned like a run), bounce a small message on two
//! best-effort topics; each round trip is one publish and one delivery each way, as a
//! step and its answer are. What remains of a run's wall time above this floor times
//! its round trips, and the direct transport's wall time, is our own cost per message.
//!
//! `idle_pairs` more writer/reader pairs, matched on topics of their own and silent, sit
//! on the same participant, as a run's nodes do (about five endpoints per node): how
//! the cost of one message grows with the endpoints a participant holds is RustDDS's,
//! not ours.

use crate::dds::{self, Discovery};
use crate::process::runtime;
use crate::{setup, Pinned, Ros2Error};
use futures::StreamExt;
use std::time::{Duration, Instant};
use v2x_msgs as msgs;

/// Topics of the measurement (private to it: a bench runs it on a domain of its own).
const PING: &str = "/v2x_bench/ping";
const PONG: &str = "/v2x_bench/pong";

/// Silent writer/reader pairs per node of the idle endpoints.
const IDLE_PAIRS_PER_NODE: usize = 50;

/// The best mean wall time of one round trip over `rounds` round trips, in `repeat`
/// batches [µs], on DDS domain `domain_id`, pinned to `pin_cpu` (None: not pinned),
/// with `idle_pairs` silent matched writer/reader pairs on the same participant.
pub fn round_trip_us(
    domain_id: u16,
    discovery: Discovery,
    pin_cpu: Option<usize>,
    rounds: u32,
    repeat: u32,
    idle_pairs: usize,
) -> Result<f64, Ros2Error> {
    // Each pair holds six descriptors (RustDDS: two per writer, four per reader).
    crate::ensure_fd_limit((idle_pairs as u64 * 6).div_ceil(crate::FDS_PER_NODE))?;
    let _pinned = Pinned::to(pin_cpu)?;
    runtime()?.block_on(async {
        let ctx = dds::context(domain_id, discovery).map_err(setup("DDS participant"))?;
        let qos = dds::qos_protocol(16);
        let topic = |n: &ros2_client::Node, t: &str| {
            dds::topic(n, t, msgs::Heartbeat::NAME, &qos).map_err(|e| Ros2Error::Setup(format!("topic {t}: {e}")))
        };
        let mut asker = dds::lean_node(&ctx, "bench_ping").map_err(setup("node bench_ping"))?;
        let mut answerer = dds::lean_node(&ctx, "bench_pong").map_err(setup("node bench_pong"))?;
        let (ping_a, pong_a) = (topic(&asker, PING)?, topic(&asker, PONG)?);
        let ping_pub = asker.create_publisher::<msgs::Heartbeat>(&ping_a, None).map_err(setup("ping publisher"))?;
        let pong_sub =
            asker.create_subscription::<msgs::Heartbeat>(&pong_a, None).map_err(setup("pong subscription"))?;
        let (ping_b, pong_b) = (topic(&answerer, PING)?, topic(&answerer, PONG)?);
        let ping_sub =
            answerer.create_subscription::<msgs::Heartbeat>(&ping_b, None).map_err(setup("ping subscription"))?;
        let pong_pub = answerer.create_publisher::<msgs::Heartbeat>(&pong_b, None).map_err(setup("pong publisher"))?;
        let mut idle = Vec::new();
        for k in 0..idle_pairs.div_ceil(IDLE_PAIRS_PER_NODE) {
            let mut n = dds::lean_node(&ctx, &format!("bench_idle_{k}")).map_err(setup("idle node"))?;
            let mut ends = Vec::new();
            for p in (k * IDLE_PAIRS_PER_NODE)..((k + 1) * IDLE_PAIRS_PER_NODE).min(idle_pairs) {
                let t = topic(&n, &format!("/v2x_bench/idle_{p}"))?;
                let w = n.create_publisher::<msgs::Heartbeat>(&t, None).map_err(setup("idle publisher"))?;
                let r = n.create_subscription::<msgs::Heartbeat>(&t, None).map_err(setup("idle subscription"))?;
                ends.push((w, r));
            }
            idle.push((n, ends));
        }
        let answering = tokio::spawn(async move {
            let stream = ping_sub.async_stream();
            futures::pin_mut!(stream);
            while let Some(item) = stream.next().await {
                let Ok((m, _)) = item else { continue };
                if m.finished {
                    break;
                }
                let _ = pong_pub.async_publish(m).await;
            }
        });
        let ping =
            |k: u32| msgs::Heartbeat { run_id: String::new(), role: 0, nodes: vec![k], finished: false, auth: vec![] };
        let stream = pong_sub.async_stream();
        futures::pin_mut!(stream);
        // Until both sides have matched (best effort: earlier messages are lost).
        let deadline = Instant::now() + Duration::from_secs(20);
        loop {
            let _ = ping_pub.async_publish(ping(0)).await;
            match tokio::time::timeout(Duration::from_millis(50), stream.next()).await {
                Ok(Some(Ok(_))) => break,
                _ if Instant::now() > deadline => {
                    return Err(Ros2Error::Setup("DDS ping-pong: no answer within 20 s".into()));
                }
                _ => {}
            }
        }
        // Drain late answers of the matching phase.
        while let Ok(Some(_)) = tokio::time::timeout(Duration::from_millis(100), stream.next()).await {}
        let mut best = f64::INFINITY;
        let mut k = 1;
        for _ in 0..repeat.max(1) {
            let t0 = Instant::now();
            for _ in 0..rounds.max(1) {
                let _ = ping_pub.async_publish(ping(k)).await;
                loop {
                    match tokio::time::timeout(Duration::from_secs(2), stream.next()).await {
                        Ok(Some(Ok((m, _)))) if m.nodes == [k] => break,
                        Ok(Some(_)) => {}
                        // A lost sample (best effort): ask again.
                        _ => {
                            let _ = ping_pub.async_publish(ping(k)).await;
                        }
                    }
                }
                k += 1;
            }
            best = best.min(t0.elapsed().as_secs_f64() * 1e6 / f64::from(rounds.max(1)));
        }
        let _ = ping_pub.async_publish(msgs::Heartbeat { finished: true, ..ping(0) }).await;
        let _ = tokio::time::timeout(Duration::from_secs(2), answering).await;
        drop(idle);
        Ok(best)
    })
}
