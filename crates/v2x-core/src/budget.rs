//! Memory: an estimate of what a run needs, from its scenario alone, checked before the
//! run starts against the bound the caller gives, and the bounds an allocation guard
//! may then enforce (the binary installs one as its allocator: it refuses any
//! allocation over them, a forged DDS sample claiming gigabytes or a structure no
//! estimate allowed for, instead of letting it take the host's memory).
//!
//! The estimate is an upper bound of the structures that grow with the scenario
//! (vehicles², time, the deadline); `tests/resources.rs` checks it against measured
//! peak RSS.

use crate::config::Shadowing;
use crate::scenario::Scenario;

const MIB: u64 = 1 << 20;

/// What a run needs, by part [bytes].
#[derive(Debug, Clone)]
pub struct MemoryEstimate {
    /// (what, bytes), largest first.
    pub parts: Vec<(String, u64)>,
}

impl MemoryEstimate {
    /// The whole estimate [bytes].
    pub fn total(&self) -> u64 {
        self.parts.iter().map(|(_, b)| b).sum()
    }

    /// The largest part [bytes] (the largest single allocation is no larger).
    pub fn largest(&self) -> u64 {
        self.parts.first().map_or(0, |p| p.1)
    }

    /// "240.0 GB (pair memory 240.0 GB, …)": the total and its three largest parts.
    pub fn describe(&self) -> String {
        let parts: Vec<String> = self.parts.iter().take(3).map(|(w, b)| format!("{w} {}", human(*b))).collect();
        format!("{} ({})", human(self.total()), parts.join(", "))
    }
}

/// The size of an allocation the process's guard refused to a DDS thread, which it then
/// held [bytes]; 0 while none was.
static REFUSED: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

/// Note that the allocation guard refused `bytes` to a DDS thread and holds that thread
/// (the binary's guard calls this, allocation-free): the run must stop, with its outputs
/// so far, without waiting on DDS.
pub fn note_refused(bytes: u64) {
    REFUSED.store(bytes.max(1), std::sync::atomic::Ordering::SeqCst);
}

/// The allocation refused to a DDS thread, if one was [bytes].
pub fn refused() -> Option<u64> {
    match REFUSED.load(std::sync::atomic::Ordering::SeqCst) {
        0 => None,
        b => Some(b),
    }
}

/// Bytes for people: "12.3 MB", "4.1 GB".
pub fn human(b: u64) -> String {
    match b {
        b if b >= 1 << 30 => format!("{:.1} GB", b as f64 / (1u64 << 30) as f64),
        b if b >= MIB => format!("{:.1} MB", b as f64 / MIB as f64),
        b => format!("{:.0} kB", b as f64 / 1024.0),
    }
}

/// What the process hosts, for the estimate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Hosting {
    /// Every machine in one thread.
    Direct,
    /// The ROS 2 channel hosting `nodes` of the scenario's nodes in its process.
    Ros2 {
        /// Nodes hosted in this process (each a ROS 2 node with its DDS endpoints).
        hosted: u32,
    },
}

/// A bound on the frames on air at once: every node's beacons at the highest rate,
/// with retransmissions and relays (×4), times the longest airtime, plus slack.
fn frames_on_air_bound(sc: &Scenario) -> u64 {
    let max_rate = sc.max_rate_hz;
    let airtime = sc.phy.airtime_for(crate::config::MAX_AIR_BYTES.min(sc.beacon_bytes * 4)).as_secs_f64();
    (f64::from(sc.nodes()) * max_rate * 4.0 * airtime).ceil() as u64 + 64
}

/// The memory a run of `sc` needs, by part: everything that grows with the number of
/// vehicles, the simulated time and the deadline, plus a fixed base.
pub fn estimate(sc: &Scenario, layout: Hosting) -> MemoryEstimate {
    let v = u64::from(sc.vehicles);
    let n = u64::from(sc.nodes());
    let secs = sc.end.as_secs_f64();
    let max_rate = sc.max_rate_hz;
    let deadline = sc.deadline.as_secs_f64();
    let per = |x: f64| x.max(0.0).ceil() as u64;
    let mut parts: Vec<(String, u64)> = vec![
        if v <= 2048 {
            (format!("fresh-information pairs ({v}² vehicles)"), 16 * v * v)
        } else {
            // Sparse: the pairs that decode, bounded by the frames decoded (at most one
            // entry of ~40 B per pair, and each vehicle hears at most its decode range).
            (format!("fresh-information pairs (sparse, {v} vehicles)"), 40 * v * v.min(4096))
        },
        (
            // Per open beacon: a pair state per receiver (1 B) and the delays of the
            // pairs it reached (16 B each, at most every receiver; above 4 096
            // vehicles, at most 4 096: no beacon is decoded farther than its range).
            format!("open beacons ({v} vehicles × {v} receivers × the deadline)"),
            v * (per(max_rate * deadline) + 2) * (v + 16 * v.min(4096)),
        ),
        // Rolling: the senders heard within the window, at most every node (~32 B each).
        (format!("density estimators ({n} nodes × their neighbours)"), 32 * n * n.min(4096)),
        // At most one frame per node on air, each with 18 B of links per node.
        (format!("frames on air ({n} × {n} links)"), 18 * n * n.min(1 + frames_on_air_bound(sc))),
        (
            "histograms (delay, gaps, peak AoI)".into(),
            // The delay, the two inter-packet-gap and the peak-AoI histograms, and the
            // peak AoI by distance (at most AOI_BINS of 5 001 bins).
            8 * (crate::metrics::Histogram::MAX_BINS.min(per(deadline * 1e6) + 1)
                + 3 * 600_001
                + crate::metrics::AOI_BINS as u64 * 5_001),
        ),
        (
            format!("CBR windows ({n} nodes × {secs} s)"),
            2 * 8 * n * (per(secs / sc.cbr_window.as_secs_f64().max(1e-9)) + 1),
        ),
        (
            format!("state samples for timeseries.csv ({n} nodes × {secs} s)"),
            2 * 64 * n * (per(secs / sc.state_interval.as_secs_f64().max(1e-9)) + 1),
        ),
        ("process".into(), 24 * MIB),
    ];
    if sc.propagation.shadowing() == Shadowing::Correlated {
        parts.push((format!("correlated links ({n}² / 2)"), 16 * n * n / 2));
    }
    if let Some(t) = &sc.trace {
        // The index (a name and an interval per vehicle, and the reader's id map), and
        // the window of steps held (a present vehicle needs its step and the next; a few
        // steps at most, of the largest step's samples), plus the reader's buffers.
        // (A live trace is not known yet: its slots, each with a 32-byte name, all present.)
        let tv = t.slots() as u64;
        let (names, per_step): (u64, u64) = if t.roster().is_complete() {
            (t.roster().names().iter().map(|n| n.len() as u64).sum(), u64::from(t.tally().max_per_step))
        } else {
            (32 * tv, tv)
        };
        let sample = std::mem::size_of::<crate::trace::TraceSample>() as u64;
        parts.push((
            format!("trace ({tv} vehicles, {per_step} at most per step)"),
            tv * 160 + 2 * names + 8 * per_step * sample + 4 * (64 << 10),
        ));
    }
    let ext = u64::from(sc.vehicles - sc.emulated);
    if ext > 0 {
        let polls = per(secs / sc.external.poll.as_secs_f64().max(1e-9));
        parts.push((format!("input record ({ext} external vehicles)"), ext * polls * 96));
    }
    if let Hosting::Ros2 { hosted } = layout {
        // Measured: about 1.5 MB per ROS 2 node with its endpoints and DDS caches, and
        // the channel's per-node endpoints; plus the DDS participant itself.
        parts.push((
            format!("ROS 2 nodes and DDS ({hosted} hosted, {n} in the scenario)"),
            48 * MIB + 2 * MIB * u64::from(hosted) + MIB * n,
        ));
    }
    parts.sort_by_key(|p| std::cmp::Reverse(p.1));
    MemoryEstimate { parts }
}

/// Why a run is refused before it starts.
#[derive(Debug, thiserror::Error)]
#[error("this run needs about {need}, more than the {limit} it may use ({why}); make the scenario smaller (vehicles, duration_s, metrics.deadline_s; a longer metrics.state_interval_ms for timeseries.csv) or raise the bound with --max-memory-gb")]
pub struct TooBig {
    /// The estimate, described.
    pub need: String,
    /// The bound, for people.
    pub limit: String,
    /// Where the bound comes from.
    pub why: String,
}

/// The memory a process may use [bytes], and where that bound comes from (for the
/// message when a run does not fit).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MemoryLimit {
    /// The bound [bytes].
    pub bytes: u64,
    /// Where it comes from: "--max-memory-gb", "80 % of the 12.0 GB this host has available".
    pub why: String,
}

/// Bounds for an allocation guard while a run that fits is under way [bytes].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AllocBounds {
    /// The largest single allocation.
    pub single: u64,
    /// All live large allocations together.
    pub total: u64,
}

/// Check the estimate against `limit` (None: no bound known). When it fits, the bounds
/// an allocation guard may enforce for this run: twice the estimate plus 1 GiB in all,
/// and no single allocation over four times the largest part or 256 MiB, whichever is
/// more (a forged DDS sample claiming more is refused).
pub fn check(e: &MemoryEstimate, limit: Option<&MemoryLimit>) -> Result<AllocBounds, TooBig> {
    if let Some(l) = limit {
        if e.total() > l.bytes {
            return Err(TooBig { need: e.describe(), limit: human(l.bytes), why: l.why.clone() });
        }
    }
    Ok(AllocBounds {
        single: e.largest().saturating_mul(4).max(256 * MIB),
        total: e.total().saturating_mul(2).saturating_add(1 << 30),
    })
}

/// How a process admits a run before it starts: the estimate checked against the
/// process's memory, and the allocation guard (if any) bounded. The binary provides
/// it (it owns the allocator and reads what the host has available); a node process of
/// the ros2 transport calls it once it knows its scenario.
pub type Admit = std::sync::Arc<dyn Fn(&MemoryEstimate) -> Result<(), TooBig> + Send + Sync>;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;

    #[test]
    fn estimate_grows_with_vehicles_squared_time_and_deadline() {
        let sc = |f: &dyn Fn(&mut Config)| {
            let mut c = Config::default();
            f(&mut c);
            Scenario::new(&c).unwrap()
        };
        let base = estimate(&sc(&|_| {}), Hosting::Direct).total();
        assert!(base < 100 * MIB, "80 vehicles, 60 s: {}", human(base));
        let big = estimate(&sc(&|c| c.vehicles.count = 100_000), Hosting::Direct);
        assert!(big.total() > 200 * (1 << 30), "{}", big.describe());
        assert!(big.describe().contains("fresh-information pairs"), "{}", big.describe());
        let long = estimate(&sc(&|c| c.duration_s = 1e6), Hosting::Direct).total();
        assert!(long > 5 * (1 << 30), "{}", human(long));
        let dl = estimate(
            &sc(&|c| {
                c.metrics.deadline_s = 3600.0;
                c.duration_s = 4000.0;
            }),
            Hosting::Direct,
        );
        let hist = dl.parts.iter().find(|p| p.0.starts_with("histograms")).unwrap().1;
        // 8 MiB of delay bins at most, 3 × 4.6 MiB of gap and AoI bins, 3.8 MiB by distance.
        assert!(hist < 28 * MIB, "the histograms are bounded: {}", human(hist));
        assert!(dl.total() < 8 * (1 << 30), "{}", dl.describe());
        let limit = MemoryLimit { bytes: 1 << 34, why: "a test".into() };
        assert!(check(&big, Some(&limit)).unwrap_err().to_string().contains("needs about"));
        assert!(check(&big, None).is_ok(), "no bound known: admitted");
    }
}
