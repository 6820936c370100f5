//! The lab: what turns runs into results people read.
//!
//! * [`output`]: a run's `summary.json` and CSVs, written atomically;
//! * [`sweep`]: grids of radius × vehicles × variant × seed on the direct transport, in
//!   parallel and resumable, with tidy CSVs and the figures of the paper;
//! * [`plot`]: the charts and the layout drawing.

pub mod output;
pub mod plot;
pub mod sweep;
