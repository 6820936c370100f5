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
    let config = a.scenario.load()?;
    let sc = Arc::new(Scenario::new(&config)?);
    let vehicles = (0..sc.vehicles)
        .map(|id| {
            let k = Vehicle::new(id, sc.clone()).kinematics();
            ((k.x_m, k.y_m), (k.vx_mps, k.vy_mps))
        })
        .collect();
    let layout = v2x_emu::lab::plot::Layout {
        radius_m: sc.grid.radius_m,
        spacing_m: sc.grid.spacing_m,
        rsus: sc.rsu_positions.clone(),
        vehicles,
        title: format!(
            "{} vehicles, {} RSUs, R = {} m, streets every {} m (seed {})",
            sc.vehicles, sc.rsus, sc.grid.radius_m, sc.grid.spacing_m, sc.seed
        ),
    };
    v2x_emu::lab::plot::render_layout(&layout, &a.out)?;
    println!("layout written to {}", a.out.display());
    Ok(())
}
