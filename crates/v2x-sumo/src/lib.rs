//! SUMO for v2x-emu: floating-car-data traces as the vehicles' mobility ([`fcd`]), read
//! as a stream behind the core's [`v2x_core::trace::TraceOpener`].
//!
//! The binary calls [`install`] once; from then on a scenario with
//! `vehicles.mobility = "sumo-trace"` opens its trace through this crate.

pub mod fcd;
pub mod launch;
pub mod live;
pub mod traci;

use v2x_core::trace::{StepSource, TraceIndex, TraceOpener, TraceRequest};

/// The trace reader of SUMO FCD files.
#[derive(Debug, Default)]
pub struct FcdOpener;

impl TraceOpener for FcdOpener {
    fn open(&self, req: &TraceRequest) -> Result<(TraceIndex, Box<dyn StepSource>), String> {
        let (index, names) = fcd::index(req).map_err(|e| e.what)?;
        let steps = fcd::Steps::open(req, &index, names).map_err(|e| e.what)?;
        Ok((index, Box::new(steps)))
    }
}

/// Make this process read traces with [`FcdOpener`].
pub fn install() {
    v2x_core::trace::install_opener(Box::new(FcdOpener));
}
