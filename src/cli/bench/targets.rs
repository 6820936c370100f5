//! The targets `bench` holds each case to, with what the run measured and the floor
//! under it.

use super::*;
use anyhow::Result;

/// What one `bench` run measured of the targets of issue 11 (docs/performance.md).
#[derive(Default)]
pub(crate) struct Measured {
    /// 80 vehicles, 250 m: (wall [s], arithmetic floor [s]).
    pub(crate) direct_80: Option<(f64, f64)>,
    /// 1 000 vehicles: (wall [s], floor [s], simulated [s]).
    pub(crate) direct_1000: Option<(f64, f64, f64)>,
    /// 10 000 vehicles: (wall [s], floor [s], simulated [s], peak RSS [MB]).
    pub(crate) direct_10k: Option<(f64, f64, f64, f64)>,
    /// ros2, 500 vehicles: (wall [s], simulated [s], floor [s], bare round trip [µs]).
    pub(crate) ros2_500: Option<(f64, f64, f64, f64)>,
    /// ros2, 1 000 vehicles: (wall [s], simulated [s], floor [s], start-up [s], bare
    /// round trip [µs]).
    pub(crate) ros2_1000: Option<(f64, f64, f64, f64, f64)>,
    /// ros2, 2 000 vehicles: the wall time [s], or why it could not run.
    pub(crate) ros2_2000: Option<Result<f64, String>>,
    /// ros2, 2 000 vehicles as three processes: (wall [s], simulated [s]).
    pub(crate) ros2_2000_split: Option<(f64, f64)>,
}

impl Measured {
    /// The targets side by side with what this run measured and the floor under each.
    pub(crate) fn print(&self, scale: bool, transport: BenchTransport) {
        let not_run = |direct: bool, big: bool| -> String {
            let wanted = if direct { BenchTransport::Ros2 } else { BenchTransport::Direct };
            match (transport == wanted, big && !scale) {
                (true, _) => format!("not run (--transport {})", if direct { "direct" } else { "ros2" }),
                (false, true) => "not run (--scale)".into(),
                (false, false) => "not run".into(),
            }
        };
        let yes = |ok: bool| if ok { "yes" } else { "NO" };
        let mut rows: Vec<[String; 5]> = Vec::new();
        let mut row = |what: &str, target: &str, got: Option<(String, String, bool)>, missing: String| {
            let (measured, floor, met) = got.unwrap_or((missing, String::new(), false));
            let met = if floor.is_empty() && measured.starts_with("not run") { "-" } else { yes(met) };
            rows.push([what.into(), target.into(), measured, floor, met.into()]);
        };
        row(
            "direct, 1 000 vehicles, 1000 m",
            ">= 10x real time (60 s in <= 6 s)",
            self.direct_1000.map(|(w, f, d)| {
                (
                    format!("{:.2}x ({w:.1} s)", d / w),
                    format!("link arithmetic alone: {:.1}x in 1 thread, {:.1}x in 2", d / f, 2.0 * d / f),
                    d / w >= 10.0,
                )
            }),
            not_run(true, false),
        );
        row(
            "direct, 80 vehicles, 250 m",
            "<= 2.5x the arithmetic floor",
            self.direct_80.map(|(w, f)| (format!("{:.1}x ({w:.3} s)", w / f), format!("floor {f:.3} s"), w / f <= 2.5)),
            not_run(true, false),
        );
        row(
            "direct, 10 000 vehicles, 3162 m",
            "peak memory <= 2 GB",
            self.direct_10k.map(|(.., rss)| (format!("{rss:.0} MB"), String::new(), rss <= 2048.0)),
            not_run(true, true),
        );
        row(
            "direct, 10 000 vehicles, 3162 m",
            ">= 0.05x real time",
            self.direct_10k.map(|(w, f, d, _)| {
                (
                    format!("{:.3}x ({w:.0} s per {d} s)", d / w),
                    format!("link arithmetic alone: {:.3}x in 1 thread", d / f),
                    d / w >= 0.05,
                )
            }),
            not_run(true, true),
        );
        let dds = |f: f64, d: f64, rt: f64| {
            format!("model + a bare DDS round trip ({rt:.0} us) per step + start-up: {:.2}x", d / f)
        };
        row(
            "ros2, one process, 500 vehicles",
            ">= 2x real time",
            self.ros2_500.map(|(w, d, f, rt)| (format!("{:.2}x ({w:.1} s)", d / w), dds(f, d, rt), d / w >= 2.0)),
            not_run(false, true),
        );
        row(
            "ros2, one process, 1 000 vehicles",
            ">= 1x real time",
            self.ros2_1000.map(|(w, d, f, _, rt)| (format!("{:.2}x ({w:.1} s)", d / w), dds(f, d, rt), d / w >= 1.0)),
            not_run(false, true),
        );
        row(
            "ros2, one process, 1 000 vehicles",
            "start-up <= 3 s",
            self.ros2_1000.map(|(_, _, _, s, _)| (format!("{s:.2} s"), String::new(), s <= 3.0)),
            not_run(false, true),
        );
        row(
            "ros2, one process, 2 000 vehicles",
            "starts and runs",
            self.ros2_2000.as_ref().map(|r| match r {
                Ok(w) => (format!("ran ({w:.1} s)"), String::new(), true),
                Err(e) => (format!("failed: {e}"), String::new(), false),
            }),
            not_run(false, true),
        );
        row(
            "ros2, 3 processes, 2 000 vehicles",
            "starts and runs (not a target; one process cannot here)",
            self.ros2_2000_split.map(|(w, d)| (format!("ran, identical ({w:.0} s per {d} s)"), String::new(), true)),
            not_run(false, true),
        );
        println!("targets (issue 11), measured in this run, side by side with the floor under each");
        let w: Vec<usize> = (0..4).map(|k| rows.iter().map(|r| r[k].chars().count()).max().unwrap_or(0)).collect();
        for r in &rows {
            println!(
                "  {:<w0$}  {:<w1$}  {:<w2$}  {:<w3$}  met: {}",
                r[0],
                r[1],
                r[2],
                r[3],
                r[4],
                w0 = w[0],
                w1 = w[1],
                w2 = w[2],
                w3 = w[3]
            );
        }
        println!(
            "  the paper sweep (< 10 min, aim < 2 min) is timed by `v2x-emu sweep --config config/sweeps/paper.toml`"
        );
    }
}
