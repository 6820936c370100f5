//! Parallel link evaluation on rayon, the [`LinkPool`] the core's channel engine asks
//! for (`run --link-threads N`): each frame's links cut into one piece per thread. The
//! results are the same bytes for any thread count.

use rayon::prelude::*;
use v2x_core::channel::{LinkPiece, LinkPool};

/// The rayon pool the caller runs in (install the run in a pool of `threads` threads
/// so that the pieces are handed out from one of its workers, without a hop per frame).
#[derive(Debug, Clone, Copy)]
pub struct RayonLinks {
    /// Threads of the pool the run is installed in.
    pub threads: usize,
}

impl LinkPool for RayonLinks {
    fn workers(&self) -> usize {
        self.threads.min(rayon::current_num_threads())
    }

    fn for_each(&self, pieces: &mut [LinkPiece<'_>], f: &(dyn Fn(&mut LinkPiece<'_>) + Sync)) {
        pieces.par_iter_mut().for_each(f);
    }
}
