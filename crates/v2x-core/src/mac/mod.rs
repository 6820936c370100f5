//! The MACs a vehicle can run: CSMA/CA with the paper's density-aware contention
//! window ([`csma`]), and LTE-V2X sidelink mode 4, sensing-based semi-persistent
//! scheduling ([`sps`]). The node owns the upper MAC (what to send, the window, the
//! backoff draw, the SPS selection); the channel emulates the lower MAC's timing.

pub mod csma;
pub mod sps;
