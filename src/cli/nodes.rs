//! `v2x-emu nodes`: a group of vehicles and RSUs in one process, for a channel's run.

use super::args::*;
use super::{secs, stop_on_signals};
use anyhow::{bail, Result};
use clap::Args;
use v2x_ros2::{self as ros2, IdSpec, NodesOptions};

#[derive(Args)]
pub(crate) struct NodesArgs {
    /// The nodes to host: veh_<i>, veh_<i>-<j>, rsu_<k>, rsu_<k>-<l>, or all,
    /// comma-separated, e.g. veh_0-39,rsu_0-1.
    #[arg(long)]
    pub(crate) ids: String,
    /// Join this run (as printed by the channel); default: the only run on the domain.
    #[arg(long)]
    pub(crate) run_id: Option<String>,
    /// The run's secret, as the channel was given or printed it (at least 16 printable
    /// characters); default V2X_RUN_SECRET. Prefer the environment variable: a command
    /// line is visible to every local user.
    #[arg(long)]
    pub(crate) run_secret: Option<String>,
    /// How long to wait for the channel's scenario [s].
    #[arg(long, default_value_t = 60.0)]
    pub(crate) start_timeout: f64,
    /// Leave when the channel sent no heartbeat for this long [s].
    #[arg(long, default_value_t = 10.0)]
    pub(crate) channel_timeout: f64,
    /// DDS discovery range; default from ROS_AUTOMATIC_DISCOVERY_RANGE, else localhost.
    #[arg(long, value_enum)]
    pub(crate) discovery: Option<DiscoveryArg>,
    /// DDS Security enclave (with ROS_SECURITY_ENABLE=true and ROS_SECURITY_KEYSTORE);
    /// default ROS_SECURITY_ENCLAVE_OVERRIDE, else /v2x_emu.
    #[arg(long)]
    pub(crate) enclave: Option<String>,
    /// Only errors.
    #[arg(long, short)]
    pub(crate) quiet: bool,
    /// Fault injection (tests): join without the run's secret, as an impostor that
    /// read the run id would (its messages carry its own secret's tags).
    #[arg(long, hide = true)]
    pub(crate) fault_impostor: bool,
}

pub(crate) fn cmd_nodes(a: NodesArgs) -> Result<()> {
    let ids: IdSpec = a.ids.parse()?;
    let (domain_id, env_discovery) = v2x_ros2::dds::from_env()?;
    if let Some(id) = &a.run_id {
        if !ros2::wire::valid_run_id(id) {
            bail!("--run-id {id:?}: 1 to 64 letters, digits, '-' or '_'");
        }
    }
    let Some(secret) = run_secret(a.run_secret.as_deref())? else {
        bail!(
            "v2x-emu nodes needs its run's secret: --run-secret SECRET or {}=SECRET (the channel prints the one it generated, or give every process of the run the same one)",
            ros2::auth::SECRET_ENV
        );
    };
    let opts = NodesOptions {
        domain_id,
        discovery: discovery_from(a.discovery, env_discovery),
        run_id: a.run_id,
        secret,
        start_timeout: secs("--start-timeout", a.start_timeout, 3600.0)?,
        channel_timeout: secs("--channel-timeout", a.channel_timeout, 3600.0)?,
        admit: Some(crate::sys::admit_default()),
        impostor: a.fault_impostor,
    };
    let stop = stop_on_signals("leaving the run");
    let report = ros2::run_nodes(ids, opts, stop)?;
    if !a.quiet {
        if report.finished {
            eprintln!("v2x-emu nodes: run {} over; {} done", report.run_id, report.nodes);
        } else {
            eprintln!("v2x-emu nodes: left run {} before its end ({})", report.run_id, report.nodes);
        }
    }
    if !report.finished {
        std::process::exit(130);
    }
    Ok(())
}
