//! v2x-emu: a V2X network emulator for the adaptive CSMA/CA beacon MAC of
//! "Enhanced V2X Communication Using Game-Theory Based Adaptive MAC Protocols".
//!
//! Layers, from the bottom:
//!
//! * the sans-IO core, free of async runtimes, DDS, wall clocks and OS randomness:
//!   [`time`], [`rng`], [`phy`], [`propagation`], [`mobility`], [`mac`], [`games`],
//!   [`node`] (vehicle and RSU machines), [`channel`] (the air), [`metrics`], and the
//!   indexed event [`queue`] under the engine and the direct driver;
//! * the [`protocol`] between nodes and the channel, the same on every transport;
//! * [`config`] and [`scenario`]: TOML in, validated parameters out;
//! * [`driver`]s that run the machines (direct and ROS 2), [`output`], the [`record`]
//!   of external inputs and its replay, and the
//!   research tooling: [`sweep`] and [`plot`].

#![warn(missing_docs)]
// Units are written in brackets, `[dBm]`, `[s]`: they are not intra-doc links.
#![allow(rustdoc::broken_intra_doc_links)]

pub mod bag;
pub mod budget;
pub mod channel;
pub mod config;
pub mod dcc;
pub mod driver;
pub mod games;
pub mod live;
pub mod mac;
pub mod metrics;
pub mod mobility;
pub mod node;
pub mod output;
pub mod phy;
pub mod plot;
pub mod propagation;
pub mod protocol;
pub mod queue;
pub mod record;
pub mod rng;
pub mod ros2;
pub mod scenario;
pub mod sps;
pub mod surface;
pub mod sweep;
pub mod time;
