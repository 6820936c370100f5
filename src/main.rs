//! The `v2x-emu` binary: the command line over the layer crates.

mod cli;
mod sys;

/// Every allocation is counted and bounded (see [`sys`]): a forged DDS sample that
/// claims gigabytes is refused instead of taking the host's memory.
#[global_allocator]
static GUARD: sys::Guard = sys::Guard;

fn main() {
    // Scenarios on a SUMO trace read it through v2x-sumo.
    v2x_sumo::install();
    cli::main();
}
