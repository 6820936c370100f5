//! Memory: an estimate of what a run needs, from its scenario alone, checked before the
//! run starts; and a guard the binary installs as its allocator, which refuses any
//! allocation over a bound (a forged DDS sample claiming gigabytes, a structure no
//! estimate allowed for) instead of letting it take the host's memory.
//!
//! The estimate is an upper bound of the structures that grow with the scenario
//! (vehicles², time, the deadline); `tests/resources.rs` checks it against measured
//! peak RSS.

use crate::config::Shadowing;
use crate::scenario::Scenario;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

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
    let max_rate = sc.config.rate_game.rates_hz.iter().copied().fold(sc.config.rate_game.initial_rate_hz, f64::max);
    let airtime = sc.phy.airtime_for(crate::config::MAX_AIR_BYTES.min(sc.config.phy.beacon_bytes * 4)).as_secs_f64();
    (sc.nodes() as f64 * max_rate * 4.0 * airtime).ceil() as u64 + 64
}

/// The memory a run of `sc` needs, by part: everything that grows with the number of
/// vehicles, the simulated time and the deadline, plus a fixed base.
pub fn estimate(sc: &Scenario, layout: Hosting) -> MemoryEstimate {
    let v = sc.vehicles as u64;
    let n = sc.nodes() as u64;
    let secs = sc.end.as_secs_f64();
    let max_rate = sc.config.rate_game.rates_hz.iter().copied().fold(sc.config.rate_game.initial_rate_hz, f64::max);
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
            "delay histograms".into(),
            8 * (crate::metrics::Histogram::MAX_BINS.min(per(deadline * 1e6) + 1) + 2 * 600_001),
        ),
        (
            format!("CBR windows ({n} nodes × {} s)", secs),
            2 * 8 * n * (per(secs / sc.cbr_window.as_secs_f64().max(1e-9)) + 1),
        ),
        (
            format!("state samples for timeseries.csv ({n} nodes × {} s)", secs),
            2 * 64 * n * (per(secs / sc.state_interval.as_secs_f64().max(1e-9)) + 1),
        ),
        ("process".into(), 24 * MIB),
    ];
    if sc.config.propagation.shadowing == Shadowing::Correlated {
        parts.push((format!("correlated links ({n}² / 2)"), 16 * n * n / 2));
    }
    let ext = (sc.vehicles - sc.emulated) as u64;
    if ext > 0 {
        let polls = per(secs / sc.external.poll.as_secs_f64().max(1e-9));
        parts.push((format!("input record ({ext} external vehicles)"), ext * polls * 96));
    }
    if let Hosting::Ros2 { hosted } = layout {
        // Measured: about 1.5 MB per ROS 2 node with its endpoints and DDS caches, and
        // the channel's per-node endpoints; plus the DDS participant itself.
        parts.push((
            format!("ROS 2 nodes and DDS ({hosted} hosted, {n} in the scenario)"),
            48 * MIB + 2 * MIB * hosted as u64 + MIB * n,
        ));
    }
    parts.sort_by_key(|p| std::cmp::Reverse(p.1));
    MemoryEstimate { parts }
}

/// Memory this host can give a run [bytes]: `MemAvailable` of /proc/meminfo (None where
/// it cannot be read).
pub fn available() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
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

/// Check the estimate against `max_bytes` (or 80 % of the memory available) and, when
/// it fits, set the allocation guard's bounds for this run.
pub fn check(e: &MemoryEstimate, max_bytes: Option<u64>) -> Result<(), TooBig> {
    let (limit, why) = match (max_bytes, available()) {
        (Some(m), _) => (m, "--max-memory-gb".to_string()),
        (None, Some(a)) => (a / 10 * 8, format!("80 % of the {} this host has available", human(a))),
        (None, None) => (u64::MAX, String::new()),
    };
    if e.total() > limit {
        return Err(TooBig { need: e.describe(), limit: human(limit), why });
    }
    // Generous: twice the estimate plus 1 GiB in all, and no single allocation over four
    // times the largest part or 256 MiB, whichever is more (a forged DDS sample claiming
    // more is refused).
    set_bounds(e.largest().saturating_mul(4).max(256 * MIB), e.total().saturating_mul(2).saturating_add(1 << 30));
    Ok(())
}

static SINGLE: AtomicUsize = AtomicUsize::new(usize::MAX);
static TOTAL: AtomicUsize = AtomicUsize::new(usize::MAX);
static LIVE: AtomicUsize = AtomicUsize::new(0);

/// Allocations of at least this size [bytes] are counted in the live total. Smaller ones
/// are not: counting every allocation made one shared atomic the hottest cache line of
/// the ros2 transport (its threads allocate per DDS message), while the memory a forged
/// sample or an unforeseen structure takes comes in large blocks.
pub const COUNTED_FROM: usize = 64 << 10;

/// Set the guard's bounds: the largest single allocation, and all live allocations of
/// [`COUNTED_FROM`] bytes or more together [bytes].
pub fn set_bounds(single: u64, total: u64) {
    SINGLE.store(single.min(usize::MAX as u64) as usize, Ordering::Relaxed);
    TOTAL.store(total.min(usize::MAX as u64) as usize, Ordering::Relaxed);
}

/// Bytes currently allocated through the guard in blocks of [`COUNTED_FROM`] or more.
pub fn live_bytes() -> usize {
    LIVE.load(Ordering::Relaxed)
}

/// The allocator of the `v2x-emu` binary: the system allocator, with every allocation
/// over the bounds of [`set_bounds`] refused (the process then aborts, saying so, rather
/// than taking the host's memory).
pub struct Guard;

fn refuse(size: usize) {
    // No allocation here: format into a stack buffer and write(2) it.
    let mut buf = [0u8; 200];
    let mut len = 0;
    let mut put = |s: &[u8]| {
        let n = s.len().min(buf.len() - len);
        buf[len..len + n].copy_from_slice(&s[..n]);
        len += n;
    };
    put(b"v2x-emu: refused an allocation of ");
    let mut digits = [0u8; 20];
    let (mut k, mut x) = (digits.len(), size);
    loop {
        k -= 1;
        digits[k] = b'0' + (x % 10) as u8;
        x /= 10;
        if x == 0 {
            break;
        }
    }
    put(&digits[k..]);
    put(b" bytes over this run's memory bound (a forged DDS sample?); aborting\n");
    // SAFETY: writing a valid buffer to stderr.
    unsafe {
        libc::write(2, buf.as_ptr().cast(), len);
    }
}

/// May a block of `size` bytes be allocated, `freed` bytes of a counted block being
/// given back at the same time (a realloc)? Counts it if so.
fn admit(size: usize, freed: usize) -> bool {
    if size > SINGLE.load(Ordering::Relaxed) {
        refuse(size);
        return false;
    }
    if size >= COUNTED_FROM {
        let live = LIVE.fetch_add(size, Ordering::Relaxed);
        if live.saturating_sub(freed).saturating_add(size) > TOTAL.load(Ordering::Relaxed) {
            LIVE.fetch_sub(size, Ordering::Relaxed);
            refuse(size);
            return false;
        }
    }
    true
}

fn uncount(size: usize) {
    if size >= COUNTED_FROM {
        LIVE.fetch_sub(size, Ordering::Relaxed);
    }
}

// SAFETY: every call is forwarded to `System` with the same layout; the counters do not
// change what is allocated.
unsafe impl GlobalAlloc for Guard {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if !admit(layout.size(), 0) {
            return std::ptr::null_mut();
        }
        let p = unsafe { System.alloc(layout) };
        if p.is_null() {
            uncount(layout.size());
        }
        p
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        if !admit(layout.size(), 0) {
            return std::ptr::null_mut();
        }
        let p = unsafe { System.alloc_zeroed(layout) };
        if p.is_null() {
            uncount(layout.size());
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        uncount(layout.size());
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let old = layout.size();
        let freed = if old >= COUNTED_FROM { old } else { 0 };
        if !admit(new_size, freed) {
            return std::ptr::null_mut();
        }
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if p.is_null() {
            uncount(new_size); // the old block stays, still counted
        } else {
            uncount(old);
        }
        p
    }
}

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
                c.duration_s = 4000.0
            }),
            Hosting::Direct,
        );
        let hist = dl.parts.iter().find(|p| p.0 == "delay histograms").unwrap().1;
        assert!(hist < 20 * MIB, "the delay histogram is bounded: {}", human(hist));
        assert!(dl.total() < 8 * (1 << 30), "{}", dl.describe());
        assert!(check(&big, Some(1 << 34)).unwrap_err().to_string().contains("needs about"));
    }
}
