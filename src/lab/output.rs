//! Outputs of a run: `summary.json`, the CSVs, and the human summary.

use serde::Serialize;
use std::path::Path;
use v2x_core::config::{CarrierSense, ErrorModel, Fading, GameClock, RateChange, RatePolicyName, RsuCwMode, Shadowing};
use v2x_core::metrics::{AoiRow, DelayStats, DropCauses, FrameCounts, PairCounts, ReceptionCounts};
use v2x_core::protocol::Refusal;
use v2x_core::run::RunResult;
use v2x_core::time::SimDuration;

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

/// The model decisions a run used (model.md § 2–5), as recorded in the summary.
#[derive(Debug, Clone, Serialize)]
pub struct ModelChoices {
    /// Carrier-sense rule.
    pub carrier_sense: CarrierSense,
    /// Frame capture on.
    pub capture: bool,
    /// Channel memory.
    pub shadowing: Shadowing,
    /// Fast fading.
    pub fading: Fading,
    /// How a locked frame is decided.
    pub error_model: ErrorModel,
    /// RSU relay contention window.
    pub rsu_cw_mode: RsuCwMode,
    /// RSUs relay retransmissions of beacons already relayed.
    pub reack_duplicates: bool,
    /// Rate-game clocks.
    pub game_clock: GameClock,
    /// Beacon phase after a rate change.
    pub on_rate_change: RateChange,
    /// The vehicles' beacon-rate policy.
    pub rate_policy: RatePolicyName,
}

/// The awareness-range BLR and its counts.
#[derive(Debug, Clone, Serialize)]
pub struct Awareness {
    /// Receivers within this distance of the sender at generation count; None: all [m].
    pub range_m: Option<f64>,
    /// lost / intended within the range (None if no pair was intended).
    pub blr: Option<f64>,
    /// Delivered within the latency budget / intended within the range.
    pub prr_within_budget: Option<f64>,
    /// The counts.
    pub pairs: PairCounts,
    /// Vehicle neighbour-time within the range: ordered vehicle pairs within it at each
    /// state instant of the evaluated span, times the state interval [s].
    pub neighbour_s: f64,
    /// Beacons delivered within the range per neighbour per second: `pairs.delivered`
    /// over `neighbour_s` (None without neighbour time) [Hz].
    pub delivered_per_neighbour_hz: Option<f64>,
    /// Gaps between fresh receptions per (receiver, sender), the later one within the
    /// range (packet inter-reception time) [s].
    pub inter_packet_gap_s: DelayStats,
    /// The fraction of those gaps over 1 s (None without any gap).
    pub gaps_over_1s: Option<f64>,
}

/// A node lost during a run (its process stopped).
#[derive(Debug, Clone, Serialize)]
pub struct LostNode {
    /// Node name.
    pub node: String,
    /// Simulated instant it was found lost [s].
    pub t_s: f64,
}

/// What an external vehicle's stack did in a run.
#[derive(Debug, Clone, Serialize)]
pub struct ExternalSummary {
    /// The vehicle (node `/v2x/<id>`).
    pub id: String,
    /// Its pose topic.
    pub pose_topic: String,
    /// The counts.
    #[serde(flatten)]
    pub counts: v2x_core::metrics::ExternalCounts,
}

/// The trace a run's vehicles followed.
#[derive(Debug, Clone, Serialize)]
pub struct TraceSummary {
    /// The FCD file.
    pub file: String,
    /// Its SHA-256.
    pub sha256: String,
    /// The trace instant that is simulated time 0 [s].
    pub begin_s: f64,
    /// Trace vehicles present at some instant of the run.
    pub vehicles: usize,
    /// Trace steps from simulated time 0 on [steps].
    pub steps: u64,
    /// The most vehicles in one step of the run [vehicles].
    pub max_per_step: u32,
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
    /// The trace of a run on one (`vehicles.mobility = "sumo-trace"`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub trace: Option<TraceSummary>,
    /// Master seed.
    pub seed: u64,
    /// `direct` or `ros2`.
    pub transport: &'static str,
    /// The run stopped before its end; metrics cover what was simulated.
    pub partial: bool,
    /// A protocol anomaly (a forged step acted on) may have changed the results: do not
    /// use them (`transport.json` counts what happened).
    pub tainted: bool,
    /// Simulated time reached [s].
    pub simulated_s: f64,
    /// Mechanisms on.
    pub mechanisms: MechanismFlags,
    /// Model decisions in use.
    pub model: ModelChoices,
    /// Area-wide beacon loss rate: lost / intended pairs, every other vehicle an
    /// intended receiver (null if no pair could be evaluated).
    pub blr: Option<f64>,
    /// The BLR within the awareness range, beside the area-wide one.
    pub awareness: Awareness,
    /// Latency budget of `prr_within_budget` [s].
    pub latency_budget_s: f64,
    /// Area-wide pairs delivered within the latency budget / intended pairs.
    pub prr_within_budget: Option<f64>,
    /// Delay of delivered pairs [s].
    pub delay_s: DelayStats,
    /// Frame counts.
    pub frames: FrameCounts,
    /// Pair counts behind the area-wide BLR.
    pub pairs: PairCounts,
    /// The cause of every lost area-wide pair; they add up to `pairs.lost`.
    pub drop_causes: DropCauses,
    /// Every (frame, receiver) reception by outcome.
    pub receptions: ReceptionCounts,
    /// Beacons generated but never put on air (superseded) [beacons].
    pub beacons_never_sent: u64,
    /// Mean channel busy ratio over vehicles (summed power ≥ −85 dBm or transmitting).
    pub cbr_mean: f64,
    /// 95th percentile of the CBR over (vehicle, 100 ms window) samples.
    pub cbr_p95: Option<f64>,
    /// Largest CBR of any vehicle in any window.
    pub cbr_max: Option<f64>,
    /// Beacons generated per vehicle per second [Hz].
    pub mean_beacon_rate_hz: f64,
    /// Mean RSU transmit power over state samples [dBm].
    pub mean_rsu_power_dbm: Option<f64>,
    /// Mean N_est over vehicle state samples [nodes].
    pub mean_n_est: Option<f64>,
    /// Mean contention window of the vehicles' transmissions, the doubled window of
    /// retransmissions included [slots].
    pub mean_cw: Option<f64>,
    /// Inter-packet gap between fresh receptions per (receiver, sender) [s].
    pub inter_packet_gap_s: DelayStats,
    /// Peak age of information per (receiver, sender) [s].
    pub peak_aoi_s: DelayStats,
    /// The peak age of information by the distance of the update (bins of
    /// `metrics.aoi_bin_m`).
    pub peak_aoi_by_distance: Vec<AoiRow>,
    /// Frames that went on air in the same slot as another frame [frames].
    pub same_slot_starts: u64,
    /// LTE-V2X: pairs of transmissions sharing a subframe and a subchannel [pairs].
    pub resource_overlaps: u64,
    /// Uplinks refused by the channel.
    pub rejected_uplinks: u64,
    /// Nodes lost during the run and when (ros2 transport, node processes that stopped).
    pub lost_nodes: Vec<LostNode>,
    /// External vehicles: poses, staleness and payloads (empty without them).
    pub external: Vec<ExternalSummary>,
    /// The reach of each scripted event's DENMs (left out without `[[events]]`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub denm: Vec<v2x_core::metrics::denm::EventSummary>,
    /// Wall-clock time of the run [s].
    pub wall_time_s: f64,
}

impl Summary {
    /// Summarise a run.
    pub fn of(r: &RunResult) -> Summary {
        let sc = &r.scenario;
        let m = &r.metrics;
        let mech = sc.mech;
        let c = sc.config();
        let (cbr_p95, cbr_max) = m.cbr_window_stats().unzip();
        let aw = m.awareness_pairs();
        let neighbour_s = m.neighbour_seconds();
        Summary {
            version: env!("CARGO_PKG_VERSION"),
            vehicles: sc.vehicles,
            rsus: sc.rsus,
            radius_m: sc.grid.radius_m,
            duration_s: sc.config().duration_s,
            trace: sc.trace.as_ref().map(|t| {
                let tally = t.tally();
                TraceSummary {
                    file: c.vehicles.trace.file.clone(),
                    sha256: tally.sha256,
                    begin_s: t.info.begin_s,
                    vehicles: t.roster().entered(),
                    steps: tally.steps,
                    max_per_step: tally.max_per_step,
                }
            }),
            seed: sc.seed,
            transport: r.transport.name(),
            partial: r.partial,
            tainted: r.tainted,
            simulated_s: r.simulated_s,
            mechanisms: MechanismFlags {
                adaptive_cw: mech.adaptive_cw,
                retransmissions: mech.retransmissions,
                rsu_relaying: mech.rsu_relaying,
                rate_game: mech.rate_game,
                power_game: mech.power_game,
            },
            model: ModelChoices {
                carrier_sense: c.phy.carrier_sense,
                capture: c.phy.capture,
                shadowing: c.propagation.shadowing,
                fading: c.propagation.fading,
                error_model: c.phy.error_model,
                rsu_cw_mode: c.rsus.cw_mode,
                reack_duplicates: c.relay.reack_duplicates,
                game_clock: c.rate_game.clock,
                on_rate_change: c.rate_game.on_rate_change,
                rate_policy: c.rate_policy(),
            },
            blr: m.blr(),
            awareness: Awareness {
                range_m: m.awareness_range_m(),
                blr: aw.blr(),
                prr_within_budget: aw.prr_within_budget(),
                pairs: aw,
                neighbour_s,
                delivered_per_neighbour_hz: m.delivered_per_neighbour_hz(neighbour_s),
                inter_packet_gap_s: m.awareness_ipg_stats(),
                gaps_over_1s: m.awareness_gaps_over(SimDuration::from_secs_f64(1.0)),
            },
            latency_budget_s: sc.latency_budget.as_secs_f64(),
            prr_within_budget: m.pairs().prr_within_budget(),
            delay_s: m.delay_stats(),
            frames: m.frames,
            pairs: m.pairs(),
            drop_causes: m.drop_causes(),
            receptions: m.receptions,
            beacons_never_sent: m.never_sent(),
            cbr_mean: m.cbr_mean(),
            cbr_p95,
            cbr_max,
            mean_beacon_rate_hz: m.mean_beacon_rate_hz(),
            mean_rsu_power_dbm: m.mean_rsu_power_dbm(),
            mean_n_est: m.mean_vehicle_n_est(),
            mean_cw: m.mean_cw(),
            inter_packet_gap_s: m.ipg_stats(),
            peak_aoi_s: m.peak_aoi_stats(),
            peak_aoi_by_distance: m.aoi_distance_rows(),
            same_slot_starts: r.stats.same_slot_starts,
            resource_overlaps: r.stats.resource_overlaps,
            rejected_uplinks: r.stats.rejected_uplinks,
            lost_nodes: r
                .lost_nodes
                .iter()
                .map(|&(id, t)| LostNode { node: sc.node_name(id), t_s: t.as_secs_f64() })
                .collect(),
            external: sc
                .external
                .vehicles
                .iter()
                .zip(m.external())
                .map(|(e, c)| ExternalSummary { id: e.id.clone(), pose_topic: e.pose_topic(), counts: *c })
                .collect(),
            denm: m.denm.iter().enumerate().map(|(i, e)| e.summary(i, sc)).collect(),
            wall_time_s: r.wall_time_s,
        }
    }

    /// A few lines for people.
    pub fn human(&self) -> String {
        let mut s = String::new();
        s += &format!(
            "v2x-emu {} | {} vehicles, {} RSUs, {}, {} s, seed {}, transport {}{}\n",
            self.version,
            self.vehicles,
            self.rsus,
            match &self.trace {
                Some(t) => format!(
                    "SUMO trace {} ({} of its vehicles in the run, at most {} at once)",
                    std::path::Path::new(&t.file)
                        .file_name()
                        .map_or(t.file.clone(), |n| n.to_string_lossy().into_owned()),
                    t.vehicles,
                    t.max_per_step
                ),
                None => format!("R = {} m", self.radius_m),
            },
            self.duration_s,
            self.seed,
            self.transport,
            if self.partial { format!(" (PARTIAL: stopped at {:.3} s)", self.simulated_s) } else { String::new() }
        );
        let pct = |x: Option<f64>| x.map_or("n/a (no pair evaluated)".to_string(), |b| format!("{:.2} %", b * 100.0));
        s += &format!(
            "  BLR {} area-wide ({} of {} pairs lost); {} within {}\n",
            pct(self.blr),
            self.pairs.lost,
            self.pairs.intended,
            pct(self.awareness.blr),
            self.awareness.range_m.map_or("the area".to_string(), |r| format!("{r} m"))
        );
        if let Some(rate) = self.awareness.delivered_per_neighbour_hz {
            let a = &self.awareness;
            s += &format!(
                "  awareness: {rate:.2} beacons per neighbour per second within {}; inter-reception p99 {:.0} ms, {:.3} % of gaps over 1 s\n",
                a.range_m.map_or("the area".to_string(), |r| format!("{r} m")),
                a.inter_packet_gap_s.p99 * 1e3,
                a.gaps_over_1s.unwrap_or(0.0) * 100.0
            );
        }
        let c = &self.drop_causes;
        if self.pairs.lost > 0 {
            let share = |x: u64| x as f64 * 100.0 / self.pairs.lost as f64;
            s += &format!(
                "  lost pairs by cause: SINR collision {:.1} %, receiver busy {:.1} %, half duplex {:.1} %, below SNR {:.1} %, late {:.1} %, never sent {:.1} %\n",
                share(c.sinr_collision),
                share(c.receiver_busy),
                share(c.half_duplex),
                share(c.below_snr),
                share(c.late),
                share(c.never_sent)
            );
        }
        s += &format!(
            "  delay  mean {:.2} ms  p50 {:.2} ms  p85 {:.2} ms  p95 {:.2} ms  p99 {:.2} ms\n",
            self.delay_s.mean * 1e3,
            self.delay_s.p50 * 1e3,
            self.delay_s.p85 * 1e3,
            self.delay_s.p95 * 1e3,
            self.delay_s.p99 * 1e3
        );
        s += &format!(
            "  frames {} on air ({} beacons, {} retx, {} relays{}); {} decoded, {} collisions\n",
            self.frames.transmitted,
            self.frames.beacons,
            self.frames.retransmissions,
            self.frames.relays,
            if self.frames.payloads > 0 { format!(", {} payloads", self.frames.payloads) } else { String::new() }
                + &if self.frames.denms > 0 { format!(", {} DENMs", self.frames.denms) } else { String::new() },
            self.frames.decoded,
            self.frames.collisions
        );
        for e in &self.denm {
            let pct = |x: Option<f64>| x.map_or_else(|| "-".to_string(), |x| format!("{:.0} %", 100.0 * x));
            s += &format!(
                "  DENM event {} ({}, t {} s): {} frames ({} forwarded); reached {} of {} vehicles within {} m: {} in 100 ms, {} in 300 ms, {} in 1 s\n",
                e.event,
                e.origin,
                e.t_s,
                e.frames,
                e.forwarded,
                e.reached,
                e.vehicles_in_area,
                e.radius_m,
                pct(e.reached_within_100ms),
                pct(e.reached_within_300ms),
                pct(e.reached_within_1s)
            );
        }
        let opt = |x: Option<f64>, d: usize| x.map_or("-".to_string(), |v| format!("{v:.d$}"));
        s += &format!(
            "  PRR within {:.0} ms {}\n",
            self.latency_budget_s * 1e3,
            self.prr_within_budget.map_or("-".to_string(), |p| format!("{:.2} %", p * 100.0))
        );
        s += &format!(
            "  CBR mean {:.3} p95 {} max {}  beacon rate {:.2} Hz  N_est {}  CW {}  RSU power {}\n",
            self.cbr_mean,
            opt(self.cbr_p95, 3),
            opt(self.cbr_max, 3),
            self.mean_beacon_rate_hz,
            opt(self.mean_n_est, 1),
            opt(self.mean_cw, 1),
            self.mean_rsu_power_dbm.map_or("-".to_string(), |p| format!("{p:.1} dBm"))
        );
        for e in &self.external {
            let c = &e.counts;
            s += &format!(
                "  external {}: {} poses (largest gap {:.3} s, stale {} times, {:.3} s), payloads {} in, {} dropped, {} sent, {} decodes\n",
                e.id,
                c.poses,
                c.max_pose_gap_s,
                c.stale_episodes,
                c.stale_s,
                c.payloads_received,
                c.payloads_dropped,
                c.payloads_sent,
                c.payload_receptions
            );
            if c.refused.total() > 0 {
                let parts: Vec<String> = Refusal::ALL
                    .iter()
                    .filter(|r| c.refused.get(**r) > 0)
                    .map(|r| format!("{} {}", c.refused.get(*r), r.name()))
                    .collect();
                s += &format!("    refused from its stack: {}\n", parts.join(", "));
            }
        }
        if !self.lost_nodes.is_empty() {
            let names: Vec<String> = self.lost_nodes.iter().map(|l| format!("{} at {:.3} s", l.node, l.t_s)).collect();
            s += &format!("  LOST NODES: {}\n", names.join(", "));
        }
        s += &format!("  wall time {:.3} s", self.wall_time_s);
        s
    }
}

#[derive(Serialize)]
struct CdfRow {
    delay_s: f64,
    cdf: f64,
}

/// Every file a run may write into its output directory; one not written by this run
/// is removed, so nothing of an earlier run is left beside the new outputs.
pub const OUTPUT_FILES: [&str; 9] = [
    "summary.json",
    "denm_reach.csv",
    "delay_cdf.csv",
    "prr_distance.csv",
    "nodes.csv",
    "timeseries.csv",
    "transport.json",
    v2x_record::inputs::SCENARIO_FILE,
    v2x_record::inputs::RECORD_FILE,
];

/// Marks an output folder whose run has not finished: written by [`prepare_dir`] before
/// the run, removed by [`commit`] once every output is in place. While it is there, the
/// other files of the folder are an earlier run's or incomplete, and it says which run
/// was writing and, if it was aborted, how.
pub const INCOMPLETE_FILE: &str = "INCOMPLETE";

/// The output folders of this process's run, for [`mark_aborted`].
static PREPARED: std::sync::Mutex<Vec<std::path::PathBuf>> = std::sync::Mutex::new(Vec::new());

/// Check before a run that `dir` can take its outputs (create it, write a probe file),
/// so that a bad `--out` fails at once rather than after the run, and mark it
/// [`INCOMPLETE_FILE`] until the run's outputs are in place.
pub fn prepare_dir(dir: &Path) -> anyhow::Result<()> {
    use anyhow::Context;
    if dir.exists() && !dir.is_dir() {
        anyhow::bail!("--out {}: exists and is not a directory", dir.display());
    }
    std::fs::create_dir_all(dir).with_context(|| format!("--out {}: cannot create the directory", dir.display()))?;
    let probe = dir.join(format!(".v2x-emu-probe-{}", std::process::id()));
    std::fs::write(&probe, b"").with_context(|| format!("--out {}: cannot write there", dir.display()))?;
    let _ = std::fs::remove_file(probe);
    let note = format!(
        "a v2x-emu run (pid {}) is writing into this folder and has not finished: until it does, the other files here are an earlier run's or incomplete\n",
        std::process::id()
    );
    std::fs::write(dir.join(INCOMPLETE_FILE), note)
        .with_context(|| format!("--out {}: cannot write there", dir.display()))?;
    if let Ok(mut p) = PREPARED.lock() {
        p.push(dir.to_path_buf());
    }
    Ok(())
}

/// The run was aborted before its outputs were written (a second signal): say so in the
/// [`INCOMPLETE_FILE`] of every folder it prepared; returns those folders.
pub fn mark_aborted(how: &str) -> Vec<std::path::PathBuf> {
    let dirs = PREPARED.lock().map(|p| p.clone()).unwrap_or_default();
    for d in &dirs {
        let _ = std::fs::write(
            d.join(INCOMPLETE_FILE),
            format!("a v2x-emu run (pid {}) was {how} before it wrote its outputs: the other files here are an earlier run's or incomplete, and none is this run's result\n", std::process::id()),
        );
    }
    dirs
}

/// The step of `delay_cdf.csv`: 1 ms, or coarser for deadlines over 1 s so that the
/// file keeps about 1 001 rows (a 3 600 s deadline gives 3.6 s steps, not 3.6 M rows).
pub fn cdf_step(deadline: SimDuration) -> SimDuration {
    SimDuration::from_millis(1).max(SimDuration(deadline.as_nanos().div_ceil(1000).div_ceil(1_000_000) * 1_000_000))
}

fn csv_bytes<T: Serialize>(rows: impl IntoIterator<Item = T>) -> anyhow::Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for row in rows {
        w.serialize(row)?;
    }
    w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))
}

/// `nodes.csv` of a run on a trace: each trace vehicle's SUMO id and the instants it is
/// present ([first, last], simulated time) in three more columns (empty for RSUs and
/// external vehicles).
fn with_trace_columns(nodes: &[u8], trace: &v2x_core::trace::Trace) -> anyhow::Result<Vec<u8>> {
    let mut r = csv::Reader::from_reader(nodes);
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header = r.headers()?.clone();
    header.extend(["sumo_id", "present_from_s", "present_to_s"]);
    w.write_record(&header)?;
    for (j, row) in r.records().enumerate() {
        let mut row = row?;
        let j = j as v2x_core::protocol::NodeId;
        match (trace.roster().name(j), trace.roster().span(j)) {
            (Some(name), Some((first, last))) => {
                row.extend([name, format!("{}", first.as_secs_f64()), format!("{}", last.as_secs_f64())]);
            }
            // A slot no vehicle took (a live run's), an RSU, an external vehicle.
            _ => row.extend(["", "", ""]),
        }
        w.write_record(&row)?;
    }
    w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))
}

/// An output file: its name in the output directory and its bytes.
pub type OutputFile = (&'static str, Vec<u8>);

/// The outputs of a run but `timeseries.csv` (which [`write_outputs`] streams to its
/// file): `summary.json`, `delay_cdf.csv`, `prr_distance.csv`, `scenario.toml` and
/// `external_inputs.jsonl`, as (name, bytes).
pub fn render(r: &RunResult) -> anyhow::Result<(Summary, Vec<OutputFile>)> {
    let summary = Summary::of(r);
    let json = serde_json::to_string_pretty(&summary)? + "\n";
    let cdf = csv_bytes(
        r.metrics.delay_cdf(cdf_step(r.scenario.deadline)).into_iter().map(|(delay_s, cdf)| CdfRow { delay_s, cdf }),
    )?;
    let prr = csv_bytes(r.metrics.prr_rows())?;
    let sc = r.scenario.clone();
    let nodes = csv_bytes(r.metrics.node_rows(move |j| sc.node_name(j)))?;
    let nodes = match &r.scenario.trace {
        Some(t) => with_trace_columns(&nodes, t)?,
        None => nodes,
    };
    let (scenario, record) = v2x_record::inputs::render_files(&r.scenario, &r.inputs, r.end(), r.partial)?;
    let mut files = Vec::new();
    if !r.scenario.events.is_empty() {
        let rows = r.metrics.denm.iter().enumerate().flat_map(|(i, e)| e.rows(i, &r.scenario));
        files.push(("denm_reach.csv", csv_bytes(rows)?));
    }
    Ok((
        summary,
        files
            .into_iter()
            .chain([
                ("delay_cdf.csv", cdf),
                ("prr_distance.csv", prr),
                ("nodes.csv", nodes),
                (v2x_record::inputs::SCENARIO_FILE, scenario.into_bytes()),
                (v2x_record::inputs::RECORD_FILE, record.into_bytes()),
                ("summary.json", json.into_bytes()),
            ])
            .collect(),
    ))
}

fn tmp_path(dir: &Path, name: &str) -> std::path::PathBuf {
    dir.join(format!(".{name}.tmp-{}", std::process::id()))
}

/// Put `files` into `dir` as whole files: each is written under a temporary name and
/// renamed into place, `summary.json` last (a complete summary means complete
/// outputs), and every other known output of an earlier run is removed. `streamed`
/// names files already written under their temporary name (see [`stream_csv`]).
pub fn commit(dir: &Path, mut files: Vec<(&'static str, Vec<u8>)>, streamed: &[&'static str]) -> anyhow::Result<()> {
    use anyhow::Context;
    std::fs::create_dir_all(dir).with_context(|| format!("creating output directory {}", dir.display()))?;
    files.sort_by_key(|(name, _)| *name == "summary.json");
    let tmp = |name: &str| tmp_path(dir, name);
    for (name, bytes) in &files {
        std::fs::write(tmp(name), bytes).with_context(|| format!("writing {}", dir.join(name).display()))?;
    }
    let mut names: Vec<&'static str> = streamed.to_vec();
    names.extend(files.iter().map(|(n, _)| *n));
    for name in OUTPUT_FILES.iter().filter(|n| !names.contains(n)) {
        match std::fs::remove_file(dir.join(name)) {
            Ok(()) => {}
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => return Err(e).with_context(|| format!("removing the earlier {}", dir.join(name).display())),
        }
    }
    for name in names {
        std::fs::rename(tmp(name), dir.join(name)).with_context(|| format!("writing {}", dir.join(name).display()))?;
    }
    match std::fs::remove_file(dir.join(INCOMPLETE_FILE)) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            Err(e).with_context(|| format!("removing {}", dir.join(INCOMPLETE_FILE).display()))
        }
        _ => Ok(()),
    }
}

/// Write `rows` as CSV to `name`'s temporary file in `dir`, row by row (a long run's
/// time series is never held in memory as text); [`commit`] then renames it.
pub fn stream_csv<T: Serialize>(dir: &Path, name: &str, rows: impl IntoIterator<Item = T>) -> anyhow::Result<()> {
    use anyhow::Context;
    std::fs::create_dir_all(dir).with_context(|| format!("creating output directory {}", dir.display()))?;
    let path = tmp_path(dir, name);
    let file = std::fs::File::create(&path).with_context(|| format!("writing {}", dir.join(name).display()))?;
    let mut w = csv::Writer::from_writer(std::io::BufWriter::with_capacity(1 << 16, file));
    for row in rows {
        w.serialize(row).with_context(|| format!("writing {}", dir.join(name).display()))?;
    }
    let buf = w.into_inner().map_err(|e| anyhow::anyhow!("writing {}: {e}", dir.join(name).display()))?;
    buf.into_inner().map_err(|e| anyhow::anyhow!("writing {}: {e}", dir.join(name).display()))?;
    Ok(())
}

/// Write every output of a run into `dir` (see [`render`] and [`commit`]), with
/// `extra` files (e.g. `transport.json`).
pub fn write_outputs(dir: &Path, r: &RunResult, extra: Vec<(&'static str, Vec<u8>)>) -> anyhow::Result<Summary> {
    let (summary, mut files) = render(r)?;
    files.extend(extra);
    let sc = r.scenario.clone();
    let mut names: Vec<&'static str> = files.iter().map(|(n, _)| *n).collect();
    names.push("timeseries.csv");
    let written = stream_csv(dir, "timeseries.csv", r.metrics.state_rows(move |j| sc.node_name(j)))
        .and_then(|()| commit(dir, files, &["timeseries.csv"]));
    if written.is_err() {
        // A full disk, a file in the way: no temporary file of ours stays behind.
        for name in names {
            let _ = std::fs::remove_file(tmp_path(dir, name));
        }
    }
    written?;
    Ok(summary)
}
