//! What the binary owns of its process: the allocator, bounded by the run's memory
//! estimate, and what the host has available.
//!
//! Every allocation goes through [`Guard`]: any single allocation over the bound, or
//! any that takes the live total of large allocations over it, is refused (the
//! process then aborts, saying so) instead of letting a forged DDS sample claiming
//! gigabytes, or a structure no estimate allowed for, take the host's memory.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use v2x_core::budget::{self, MemoryEstimate, MemoryLimit, TooBig};

/// Memory this host can give a run [bytes]: `MemAvailable` of /proc/meminfo (None where
/// it cannot be read).
pub(crate) fn available() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// The bound a run is checked against: `max_bytes` (`--max-memory-gb`), else 80 % of
/// what the host has available, else none.
pub(crate) fn limit(max_bytes: Option<u64>) -> Option<MemoryLimit> {
    match (max_bytes, available()) {
        (Some(m), _) => Some(MemoryLimit { bytes: m, why: "--max-memory-gb".to_string() }),
        (None, Some(a)) => Some(MemoryLimit {
            bytes: a / 10 * 8,
            why: format!("80 % of the {} this host has available", budget::human(a)),
        }),
        (None, None) => None,
    }
}

/// Admit a run: its estimate against [`limit`], then the guard bounded for it.
pub(crate) fn admit_run(e: &MemoryEstimate, max_bytes: Option<u64>) -> Result<(), TooBig> {
    let b = budget::check(e, limit(max_bytes).as_ref())?;
    set_bounds(b.single, b.total);
    Ok(())
}

/// [`admit_run`] with no `--max-memory-gb`, as the node processes of the ros2 transport
/// call it once they know their scenario.
pub(crate) fn admit_default() -> budget::Admit {
    std::sync::Arc::new(|e: &MemoryEstimate| admit_run(e, None))
}

static SINGLE: AtomicUsize = AtomicUsize::new(usize::MAX);
static TOTAL: AtomicUsize = AtomicUsize::new(usize::MAX);
static LIVE: AtomicUsize = AtomicUsize::new(0);

/// Allocations of at least this size [bytes] are counted in the live total. Smaller ones
/// are not: counting every allocation made one shared atomic the hottest cache line of
/// the ros2 transport (its threads allocate per DDS message), while the memory a forged
/// sample or an unforeseen structure takes comes in large blocks.
pub(crate) const COUNTED_FROM: usize = 64 << 10;

/// Set the guard's bounds: the largest single allocation, and all live allocations of
/// [`COUNTED_FROM`] bytes or more together [bytes].
pub(crate) fn set_bounds(single: u64, total: u64) {
    SINGLE.store(single.min(usize::MAX as u64) as usize, Ordering::Relaxed);
    TOTAL.store(total.min(usize::MAX as u64) as usize, Ordering::Relaxed);
}

/// The allocator of the `v2x-emu` binary: the system allocator, with every allocation
/// over the bounds of [`set_bounds`] refused (the process then aborts, saying so, rather
/// than taking the host's memory).
pub(crate) struct Guard;

fn refuse(size: usize, tail: &[u8]) {
    // No allocation here: format into a stack buffer and write(2) it.
    let mut buf = [0u8; 256];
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
    put(tail);
    // SAFETY: writing a valid buffer to stderr.
    unsafe {
        libc::write(2, buf.as_ptr().cast(), len);
    }
}

/// The largest block a DDS thread gets [bytes]: RustDDS allocates a fragmented
/// sample's whole claimed size when its first fragment arrives, so this is the largest
/// sample this process accepts. The largest the protocol sends is a scenario of 100 000
/// vehicles with their positions, a few MB.
pub(crate) const DDS_SAMPLE_MAX: usize = 64 << 20;

/// Whether the calling thread is one of RustDDS's (its participant event loop, which
/// assembles fragments, or its discovery thread): by the OS thread name, read into a
/// stack buffer (no allocation).
fn dds_thread() -> bool {
    let mut name = [0u8; 16];
    // SAFETY: the buffer is valid for its length; pthread_self is the calling thread.
    let ok = unsafe { libc::pthread_getname_np(libc::pthread_self(), name.as_mut_ptr().cast(), name.len()) } == 0;
    ok && name.starts_with(b"RustDDS")
}

/// Refuse an allocation of `size` bytes. On a DDS thread (what a forged sample reaches),
/// the thread is held for good, and the run told ([`budget::note_refused`]): it stops
/// at once with its outputs so far, naming the cause, and the process exits without
/// waiting for that thread. Elsewhere the refusal stands, and the process aborts.
fn refuse_or_hold(size: usize) {
    if dds_thread() {
        refuse(size, b" bytes over this run's memory bound to a DDS thread (a forged DATA_FRAG?): that thread is held, the run stops with its outputs so far\n");
        budget::note_refused(size as u64);
        loop {
            // SAFETY: sleep(3) has no preconditions.
            unsafe {
                libc::sleep(3600);
            }
        }
    }
    refuse(size, b" bytes over this run's memory bound (a forged DDS sample?); aborting\n");
}

/// May a block of `size` bytes be allocated, `freed` bytes of a counted block being
/// given back at the same time (a realloc)? Counts it if so.
fn admit(size: usize, freed: usize) -> bool {
    if size > SINGLE.load(Ordering::Relaxed) || (size > DDS_SAMPLE_MAX && dds_thread()) {
        refuse_or_hold(size);
        return false;
    }
    if size >= COUNTED_FROM {
        let live = LIVE.fetch_add(size, Ordering::Relaxed);
        if live.saturating_sub(freed).saturating_add(size) > TOTAL.load(Ordering::Relaxed) {
            LIVE.fetch_sub(size, Ordering::Relaxed);
            refuse_or_hold(size);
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
