//! The research tooling of v2x-emu over its layer crates: sweeps with their figures and
//! tidy CSVs, plots, and the output files of a run ([`lab`]); and the thread pool that
//! evaluates a frame's links side by side when asked ([`links`]).
//!
//! The layers themselves are crates of their own: `v2x-core` (the sans-IO model, the
//! protocol and its step coordinator, the direct driver), `v2x-msgs` (the ROS 2 types),
//! `v2x-ros2` (the DDS transport) and `v2x-record` (recordings, the live view, the input
//! record). The command line is the binary's (`src/cli/`).

pub mod lab;
pub mod links;
