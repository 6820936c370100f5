//! `v2x-emu echo`: a user-facing topic printed as JSON lines, as `ros2 topic echo` would.

use super::args::*;
use super::{secs, stop_on_signals};
use anyhow::Result;
use clap::Args;
use v2x_ros2::{self as ros2};

#[derive(Args)]
pub(crate) struct EchoArgs {
    /// The topic, e.g. /v2x/veh_0/rx.
    pub(crate) topic: String,
    /// Stop after this many messages.
    #[arg(long, default_value_t = u64::MAX)]
    pub(crate) count: u64,
    /// Stop after this long [s].
    #[arg(long, default_value_t = 3600.0)]
    pub(crate) timeout: f64,
    /// DDS discovery range; default from ROS_AUTOMATIC_DISCOVERY_RANGE, else localhost.
    #[arg(long, value_enum)]
    pub(crate) discovery: Option<DiscoveryArg>,
    /// DDS Security enclave (with ROS_SECURITY_ENABLE=true); default
    /// ROS_SECURITY_ENCLAVE_OVERRIDE, else /v2x_emu.
    #[arg(long)]
    pub(crate) enclave: Option<String>,
}

pub(crate) fn cmd_echo(a: EchoArgs) -> Result<()> {
    let (domain_id, env_discovery) = v2x_ros2::dds::from_env()?;
    let timeout = secs("--timeout", a.timeout, 1e6)?;
    let stop = stop_on_signals("stopping");
    let n =
        ros2::echo(&a.topic, a.count, timeout, domain_id, discovery_from(a.discovery, env_discovery), stop, |line| {
            println!("{line}");
        })?;
    eprintln!("echo: {n} messages on {}", a.topic);
    Ok(())
}
