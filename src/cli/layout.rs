//! `v2x-emu layout`: the scenario drawn at t = 0.

use super::args::*;
use anyhow::Result;
use clap::Args;
use std::path::PathBuf;
use std::sync::Arc;
use v2x_core::scenario::Scenario;

#[derive(Args)]
pub(crate) struct LayoutArgs {
    #[command(flatten)]
    pub(crate) scenario: ScenarioArgs,
    /// Output file, .svg or .png.
    #[arg(long)]
    pub(crate) out: PathBuf,
}

pub(crate) fn cmd_layout(a: LayoutArgs) -> Result<()> {
    use v2x_core::node::Vehicle;
    use v2x_core::protocol::NodeMachine;
    let config = a.scenario.load()?;
    let sc = Arc::new(Scenario::new(&config)?);
    // On a trace, the vehicles present at t = 0, where the trace puts them.
    let vehicles = (0..sc.vehicles)
        .filter(|&id| sc.present(id, v2x_core::time::SimTime::ZERO))
        .map(|id| {
            let mut v = Vehicle::new(id, sc.clone());
            v.start(v2x_core::time::SimTime::ZERO);
            let k = v.kinematics();
            ((k.x_m, k.y_m), (k.vx_mps, k.vy_mps))
        })
        .collect();
    let extent_m = sc.trace.as_ref().map(|t| t.info.extent_m);
    let title = match &sc.trace {
        Some(t) => format!(
            "{} vehicles in a SUMO trace ({} at t = 0), {} RSUs (seed {})",
            t.roster().entered(),
            (0..sc.emulated).filter(|&j| sc.present(j, v2x_core::time::SimTime::ZERO)).count(),
            sc.rsus,
            sc.seed
        ),
        None => format!(
            "{} vehicles, {} RSUs, R = {} m, streets every {} m (seed {})",
            sc.vehicles, sc.rsus, sc.grid.radius_m, sc.grid.spacing_m, sc.seed
        ),
    };
    let layout = v2x_emu::lab::plot::Layout {
        radius_m: sc.grid.radius_m,
        spacing_m: sc.grid.spacing_m,
        rsus: sc.rsu_positions.clone(),
        vehicles,
        title,
        extent_m,
    };
    v2x_emu::lab::plot::render_layout(&layout, &a.out)?;
    println!("layout written to {}", a.out.display());
    Ok(())
}
