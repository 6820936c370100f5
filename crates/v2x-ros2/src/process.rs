//! What a process of the ros2 transport arranges for itself: its CPU (one CPU is
//! faster than two for the DDS round trips here), enough file descriptors for the nodes
//! it hosts, and its runtime.

use crate::Ros2Error;

/// A thread's CPU affinity, restored when dropped.
pub(crate) struct Pinned(Option<libc::cpu_set_t>);

impl Pinned {
    /// Pin the calling thread (and the threads it starts from now on) to `cpu`.
    pub(crate) fn to(cpu: Option<usize>) -> Result<Pinned, Ros2Error> {
        let Some(cpu) = cpu else { return Ok(Pinned(None)) };
        // SAFETY: cpu_set_t is plain data; sched_{get,set}affinity read or write the
        // set passed, of the size passed, for the calling thread (pid 0).
        unsafe {
            let mut old: libc::cpu_set_t = std::mem::zeroed();
            if libc::sched_getaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), &raw mut old) != 0 {
                return Err(Ros2Error::Setup(format!("pin to CPU {cpu}: {}", std::io::Error::last_os_error())));
            }
            if cpu >= libc::CPU_SETSIZE as usize || !libc::CPU_ISSET(cpu, &old) {
                return Err(Ros2Error::Setup(format!("pin to CPU {cpu}: not a CPU this process may use")));
            }
            let mut one: libc::cpu_set_t = std::mem::zeroed();
            libc::CPU_SET(cpu, &mut one);
            if libc::sched_setaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), &raw const one) != 0 {
                return Err(Ros2Error::Setup(format!("pin to CPU {cpu}: {}", std::io::Error::last_os_error())));
            }
            Ok(Pinned(Some(old)))
        }
    }
}

impl Drop for Pinned {
    fn drop(&mut self) {
        if let Some(old) = &self.0 {
            // SAFETY: as above.
            unsafe {
                libc::sched_setaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), old);
            }
        }
    }
}

/// The CPU the calling thread runs on now (for `pin_cpu`).
pub fn current_cpu() -> Option<usize> {
    // SAFETY: no arguments; returns -1 on failure.
    let c = unsafe { libc::sched_getcpu() };
    (c >= 0).then_some(c as usize)
}

/// File descriptors a process holds before any node (the DDS participant, its sockets
/// and the runtime), measured: 407 with 24 nodes, 1 247 with 84.
pub const FDS_BASE: u64 = 72;

/// File descriptors per hosted ROS 2 node with its endpoints and the channel's
/// endpoints for it, measured (RustDDS opens a socket pair per reader and writer).
pub const FDS_PER_NODE: u64 = 14;

/// Raise the soft open-files limit to the hard limit (and the hard limit too where the
/// process is allowed to), and fail early, naming both
/// limits, if that is still below what `hosted` nodes need.
pub fn ensure_fd_limit(hosted: u64) -> Result<(), Ros2Error> {
    let needed = FDS_BASE + FDS_PER_NODE * hosted;
    let mut lim = libc::rlimit { rlim_cur: 0, rlim_max: 0 };
    // SAFETY: getrlimit/setrlimit only read or write the struct passed.
    if unsafe { libc::getrlimit(libc::RLIMIT_NOFILE, &raw mut lim) } != 0 {
        return Ok(()); // Nothing known: let the OS say it when it happens.
    }
    if lim.rlim_max < needed {
        // A privileged process (CAP_SYS_RESOURCE) may raise the hard limit too.
        let want = needed.saturating_mul(2) as libc::rlim_t;
        let raised = libc::rlimit { rlim_cur: want, rlim_max: want };
        // SAFETY: as above.
        if unsafe { libc::setrlimit(libc::RLIMIT_NOFILE, &raw const raised) } == 0 {
            lim = raised;
        }
    }
    if lim.rlim_cur < lim.rlim_max {
        let raised = libc::rlimit { rlim_cur: lim.rlim_max, rlim_max: lim.rlim_max };
        // SAFETY: as above.
        if unsafe { libc::setrlimit(libc::RLIMIT_NOFILE, &raw const raised) } == 0 {
            lim.rlim_cur = lim.rlim_max;
        }
    }
    if lim.rlim_cur < needed {
        return Err(Ros2Error::FdLimit { hosted, needed, soft: lim.rlim_cur, hard: lim.rlim_max });
    }
    Ok(())
}

/// Run `f` to its end on a fresh [`runtime`]. If the allocation guard holds a DDS
/// thread by then, the runtime is leaked rather than dropped: dropping it would drop
/// the tasks' DDS endpoints, each waiting for the held thread.
pub(crate) fn block_on<F: std::future::Future>(f: F) -> Result<F::Output, Ros2Error> {
    let rt = runtime()?;
    let out = rt.block_on(f);
    if v2x_core::budget::refused().is_some() {
        std::mem::forget(rt);
    }
    Ok(out)
}

pub(crate) fn runtime() -> Result<tokio::runtime::Runtime, Ros2Error> {
    tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .enable_all()
        .build()
        .map_err(|e| Ros2Error::Setup(e.to_string()))
}
