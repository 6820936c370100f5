//! Outputs of a run: `summary.json`, the CSVs, and the human summary.

use crate::driver::RunResult;
use crate::metrics::{DelayStats, DropCauses, FrameCounts, PairCounts};
use crate::time::SimDuration;
use serde::Serialize;
use std::path::Path;

/// The mechanism switches as recorded in the summary.
#[derive(Debug, Clone, Serialize)]
pub struct MechanismFlags {
    /// Density-aware CW.
    pub adaptive_cw: bool,
    /// Implicit ACK and retransmissions.
    pub retransmissions: bool,
    /// RSU relaying.
    pub rsu_relaying: bool,
    /// Beacon-rate game.
    pub rate_game: bool,
    /// RSU power game.
    pub power_game: bool,
}

/// `summary.json`. Every field but `wall_time_s` and `transport` is identical across
/// transports for the same config and seed.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// Emulator version.
    pub version: &'static str,
    /// Number of vehicles.
    pub vehicles: u32,
    /// Number of RSUs.
    pub rsus: u32,
    /// Area radius [m].
    pub radius_m: f64,
    /// Simulated duration [s].
    pub duration_s: f64,
    /// Master seed.
    pub seed: u64,
    /// `direct` or `ros2`.
    pub transport: &'static str,
    /// The run stopped before its end; metrics cover what was simulated.
    pub partial: bool,
    /// Simulated time reached [s].
    pub simulated_s: f64,
    /// Mechanisms on.
    pub mechanisms: MechanismFlags,
    /// Beacon loss rate (lost / intended pairs).
    pub blr: f64,
    /// Delay of delivered pairs [s].
    pub delay_s: DelayStats,
    /// Frame counts.
    pub frames: FrameCounts,
    /// Pair counts behind the BLR.
    pub pairs: PairCounts,
    /// Failed receptions by cause.
    pub drop_causes: DropCauses,
    /// Mean channel busy ratio over vehicles.
    pub cbr_mean: f64,
    /// Beacons generated per vehicle per second [Hz].
    pub mean_beacon_rate_hz: f64,
    /// Mean RSU transmit power over state samples [dBm].
    pub mean_rsu_power_dbm: Option<f64>,
    /// Mean N_est over vehicle state samples [nodes].
    pub mean_n_est: f64,
    /// Mean CW over vehicle state samples [slots].
    pub mean_cw: f64,
    /// Inter-packet gap between fresh receptions per (receiver, sender) [s].
    pub inter_packet_gap_s: DelayStats,
    /// Peak age of information per (receiver, sender) [s].
    pub peak_aoi_s: DelayStats,
    /// Uplinks refused by the channel.
    pub rejected_uplinks: u64,
    /// Wall-clock time of the run [s].
    pub wall_time_s: f64,
}

impl Summary {
    /// Summarise a run.
    pub fn of(r: &RunResult) -> Summary {
        let sc = &r.scenario;
        let m = &r.metrics;
        let mech = sc.mech;
        let (mean_n_est, mean_cw) = m.mean_vehicle_n_est_cw();
        Summary {
            version: env!("CARGO_PKG_VERSION"),
            vehicles: sc.vehicles,
            rsus: sc.rsus,
            radius_m: sc.grid.radius_m,
            duration_s: sc.config.duration_s,
            seed: sc.seed,
            transport: r.transport.name(),
            partial: r.partial,
            simulated_s: r.simulated_s,
            mechanisms: MechanismFlags {
                adaptive_cw: mech.adaptive_cw,
                retransmissions: mech.retransmissions,
                rsu_relaying: mech.rsu_relaying,
                rate_game: mech.rate_game,
                power_game: mech.power_game,
            },
            blr: m.blr(),
            delay_s: m.delay_stats(),
            frames: m.frames,
            pairs: m.pairs(),
            drop_causes: m.drop_causes(),
            cbr_mean: m.cbr_mean(),
            mean_beacon_rate_hz: m.mean_beacon_rate_hz(),
            mean_rsu_power_dbm: m.mean_rsu_power_dbm(),
            mean_n_est,
            mean_cw,
            inter_packet_gap_s: m.ipg_stats(),
            peak_aoi_s: m.peak_aoi_stats(),
            rejected_uplinks: r.stats.rejected_uplinks,
            wall_time_s: r.wall_time_s,
        }
    }

    /// A few lines for people.
    pub fn human(&self) -> String {
        let mut s = String::new();
        s += &format!(
            "v2x-emu {} | {} vehicles, {} RSUs, R = {} m, {} s, seed {}, transport {}{}\n",
            self.version,
            self.vehicles,
            self.rsus,
            self.radius_m,
            self.duration_s,
            self.seed,
            self.transport,
            if self.partial { format!(" (PARTIAL: stopped at {:.3} s)", self.simulated_s) } else { String::new() }
        );
        s += &format!(
            "  BLR {:.4} ({} of {} pairs lost, {} never sent)\n",
            self.blr, self.pairs.lost, self.pairs.intended, self.pairs.lost_never_sent
        );
        s += &format!(
            "  delay  mean {:.2} ms  p50 {:.2} ms  p85 {:.2} ms  p95 {:.2} ms  p99 {:.2} ms\n",
            self.delay_s.mean * 1e3,
            self.delay_s.p50 * 1e3,
            self.delay_s.p85 * 1e3,
            self.delay_s.p95 * 1e3,
            self.delay_s.p99 * 1e3
        );
        s += &format!(
            "  frames {} on air ({} beacons, {} retx, {} relays); {} decoded, {} collisions\n",
            self.frames.transmitted,
            self.frames.beacons,
            self.frames.retransmissions,
            self.frames.relays,
            self.frames.decoded,
            self.frames.collisions
        );
        s += &format!(
            "  CBR {:.3}  beacon rate {:.2} Hz  N_est {:.1}  CW {:.1}  RSU power {}\n",
            self.cbr_mean,
            self.mean_beacon_rate_hz,
            self.mean_n_est,
            self.mean_cw,
            self.mean_rsu_power_dbm.map_or("-".to_string(), |p| format!("{p:.1} dBm"))
        );
        s += &format!("  wall time {:.3} s", self.wall_time_s);
        s
    }
}

#[derive(Serialize)]
struct CdfRow {
    delay_s: f64,
    cdf: f64,
}

/// Write `summary.json`, `delay_cdf.csv`, `prr_distance.csv` and `timeseries.csv`.
pub fn write_outputs(dir: &Path, r: &RunResult) -> anyhow::Result<Summary> {
    use anyhow::Context;
    std::fs::create_dir_all(dir).with_context(|| format!("creating output directory {}", dir.display()))?;
    let summary = Summary::of(r);
    let json = serde_json::to_string_pretty(&summary)?;
    std::fs::write(dir.join("summary.json"), json + "\n").context("writing summary.json")?;

    let mut w = csv::Writer::from_path(dir.join("delay_cdf.csv")).context("writing delay_cdf.csv")?;
    for (delay_s, cdf) in r.metrics.delay_cdf(SimDuration::from_millis(1)) {
        w.serialize(CdfRow { delay_s, cdf })?;
    }
    w.flush()?;

    let mut w = csv::Writer::from_path(dir.join("prr_distance.csv")).context("writing prr_distance.csv")?;
    for row in r.metrics.prr_rows() {
        w.serialize(row)?;
    }
    w.flush()?;

    let sc = r.scenario.clone();
    let mut w = csv::Writer::from_path(dir.join("timeseries.csv")).context("writing timeseries.csv")?;
    for row in r.metrics.state_rows(|j| sc.node_name(j)) {
        w.serialize(row)?;
    }
    w.flush()?;
    Ok(summary)
}
