//! `v2x-emu channel`: the channel alone, for node processes to join.

use super::args::*;
use super::run::{announce_externals, finish_run, ros2_outcome};
use super::{progress_bar, stop_on_signals};
use anyhow::Result;
use clap::Args;
use std::path::PathBuf;
use std::sync::Arc;
use v2x_core::scenario::Scenario;
use v2x_ros2::{self as ros2};

#[derive(Args)]
pub(crate) struct ChannelArgs {
    #[command(flatten)]
    pub(crate) scenario: ScenarioArgs,
    #[command(flatten)]
    pub(crate) ros2: Ros2Args,
    #[command(flatten)]
    pub(crate) surface: SurfaceArgs,
    /// Output directory for summary.json and the CSVs.
    #[arg(long)]
    pub(crate) out: Option<PathBuf>,
    /// No progress bar and no human summary.
    #[arg(long, short)]
    pub(crate) quiet: bool,
}

pub(crate) fn cmd_channel(a: ChannelArgs) -> Result<()> {
    let config = a.scenario.load()?;
    let sc = Arc::new(Scenario::new(&config)?);
    check_memory(&sc, v2x_core::budget::Hosting::Ros2 { hosted: 0 }, a.scenario.max_memory_gb)?;
    if let Some(dir) = &a.out {
        v2x_emu::lab::output::prepare_dir(dir)?;
    }
    let mut opts = a.ros2.options(&sc)?;
    let run_id = opts.run_id.clone().unwrap_or_else(ros2::wire::new_run_id);
    opts.run_id = Some(run_id.clone());
    if opts.secret.is_none() {
        let s = ros2::RunSecret::generate()?;
        // Shown once, where the operator starts the node processes from.
        eprintln!(
            "v2x-emu channel: no run secret given: generated one; start the node processes with {}={}",
            ros2::auth::SECRET_ENV,
            s.to_text()
        );
        opts.secret = Some(s);
    }
    let fingerprint = opts.secret.as_ref().map(ros2::RunSecret::fingerprint).unwrap_or_default();
    // Node processes join with this id; print it where a script can read it.
    eprintln!(
        "v2x-emu channel: run {run_id}, {} nodes, run secret {fingerprint}, waiting for `v2x-emu nodes`",
        sc.nodes()
    );
    let stop = stop_on_signals("finishing the run and writing partial outputs");
    let bar = progress_bar(a.quiet, config.duration_s);
    let show = |t: v2x_core::time::SimTime| {
        if let Some(b) = &bar {
            b.set_position((t.as_secs_f64() * 1000.0) as u64);
        }
    };
    announce_externals(&sc, a.quiet);
    let sinks = a.surface.sinks(&sc, a.out.as_ref())?;
    let (result, transport_stats, failure) = ros2_outcome(ros2::run_channel(sc, opts, sinks, stop, show))?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    finish_run(result, transport_stats, failure, a.out.as_ref(), a.quiet)
}
