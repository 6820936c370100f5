//! The sans-IO model of v2x-emu, the emulator of "Enhanced V2X Communication Using
//! Game-Theory Based Adaptive MAC Protocols".
//!
//! Nothing here touches an async runtime, DDS, a wall clock, OS randomness or a file:
//! the crate's dependencies hold none of them (CI checks its tree). Time comes in as a
//! [`time::SimTime`], randomness from streams derived from the scenario's seed, and
//! every machine says when it next needs to run. The transports (`v2x-ros2`, and the
//! [`direct`] driver here) only move what the machines say.
//!
//! Layers, from the bottom:
//!
//! * [`time`], [`rng`], [`queue`]: simulated time, seeded streams, the event queue;
//! * [`config`] (the TOML scenario file, section by section, each with its defaults and
//!   checks) and [`scenario`] (what the model reads: the validated, derived parameters);
//! * the model: [`phy`], [`propagation`], [`mobility`], the MACs ([`mac`]: CSMA/CA with
//!   the density-aware window, LTE-V2X SPS), the rate and power [`policy`]s (the paper's
//!   games, ETSI DCC, fixed), the [`node`] machines (vehicle, RSU) and the [`channel`]
//!   engine (access, the air and its decisions, the SPS radio, the CBR meters);
//! * [`metrics`]: ground truth from the channel, and [`budget`]: a run's memory estimate;
//! * [`protocol`]: what nodes and the channel exchange, the same on every transport, and
//!   [`step`]: the one step coordinator that decides who answers at each instant;
//! * [`stream`]: the user-facing stream (frames, states, stats) that recordings and live
//!   views consume; [`run`]: what a run produced; [`direct`]: the in-process driver.

#![allow(rustdoc::broken_intra_doc_links)] // Units are written in brackets, `[dBm]`, `[s]`.

pub mod budget;
pub mod channel;
pub mod config;
pub mod direct;
pub mod mac;
pub mod metrics;
pub mod mobility;
pub mod node;
pub mod phy;
pub mod policy;
pub mod propagation;
pub mod protocol;
pub mod queue;
pub mod rng;
pub mod run;
pub mod scenario;
pub mod step;
pub mod stream;
pub mod time;
pub mod trace;
