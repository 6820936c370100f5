//! Recording a run as a rosbag2 folder: one MCAP file and `metadata.yaml`, readable by
//! rosbag2, rosbags, mcap-ros2-support, the `mcap` tools and Foxglove.
//!
//! The recording holds the user-facing topics ([`v2x_core::stream`]), built from the
//! channel engine's own stream, so the direct and the ros2 transports record the same
//! messages in the same order (only `ChannelStats.lag_s`, the wall-clock lag of a paced
//! ros2 run, may differ):
//!
//! | topic | type | messages |
//! |---|---|---|
//! | `/clock` | `rosgraph_msgs/msg/Clock` | every 10 ms of simulated time, and at the end |
//! | `/v2x/<node>/rx` | `v2x_msgs/msg/RxFrames` | one per receiver and decode instant: the frames it decoded then |
//! | `/v2x/<node>/state` | `v2x_msgs/msg/NodeState` | every state sample (`metrics.state_interval_ms`) |
//! | `/v2x/channel/stats` | `v2x_msgs/msg/ChannelStats` | every 100 ms of simulated time |
//! | `/v2x/<id>/tx`, the pose topic | `v2x_msgs/msg/Payload`, `nav_msgs/msg/Odometry` or `geometry_msgs/msg/PoseStamped` | each external input, at the instant it took effect |
//!
//! MCAP profile `ros2`, schema encoding `ros2msg` with the full concatenated definition,
//! message encoding `cdr` (little-endian, with its 4-byte encapsulation header), chunks
//! compressed with zstd. Log and publish times are simulated time [ns since the start].
//! Messages are written in log-time order: state samples can reach the channel after
//! their instant (a node runs its passive timers before its next step), so messages
//! wait in a buffer until every node's next sample is known to be later.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use v2x_core::config::PoseType;
use v2x_core::protocol::{ExternalInput, NodeId};
use v2x_core::scenario::Scenario;
use v2x_core::stream::{Sink, SinkError, StreamEvent, CLOCK_PERIOD};
use v2x_core::time::SimTime;
use v2x_msgs as msgs;
use v2x_msgs::cdr::to_bytes as cdr_bytes;
use v2x_msgs::typedesc;

use crate::order::TimeOrder;

/// The MCAP file's name inside the recording folder.
pub const MCAP_FILE: &str = "v2x_0.mcap";
/// The MCAP file while it is written: renamed to [`MCAP_FILE`] once complete, so a
/// recording cut short (a full disk, a kill) never lies under the final name.
pub const PART_FILE: &str = "v2x_0.mcap.part";
/// The rosbag2 metadata file's name.
pub const METADATA_FILE: &str = "metadata.yaml";
/// Messages waiting for time order beyond this many bytes are written at once, out of
/// order if need be (counted in the report): a bound on the buffer's memory.
const MAX_PENDING_BYTES: usize = 256 << 20;

/// The folders of the recordings this process has put under their final name. Held
/// while a recording is put in place, and by [`withdraw_finished`], so that the two
/// never interleave.
static FINISHED: std::sync::Mutex<Vec<PathBuf>> = std::sync::Mutex::new(Vec::new());

/// The run is aborted before its other outputs are written (a second signal): every
/// recording this process finished goes back to [`PART_FILE`], its `metadata.yaml`
/// removed, so that no recording passes for a finished run's. Returns those folders.
/// Call it only right before the process exits: it keeps the lock, so a recording that
/// would be finished after it waits for the exit instead.
pub fn withdraw_finished() -> Vec<PathBuf> {
    let guard = FINISHED.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
    let dirs = guard.clone();
    withdraw(&dirs);
    std::mem::forget(guard);
    dirs
}

fn withdraw(dirs: &[PathBuf]) {
    for d in dirs {
        let _ = std::fs::remove_file(d.join(METADATA_FILE));
        let _ = std::fs::rename(d.join(MCAP_FILE), d.join(PART_FILE));
    }
}

/// Order of messages at the same instant: the clock first, then the statistics (which
/// hold everything before the instant), deliveries, inputs and state samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Class {
    Clock = 0,
    Stats = 1,
    Rx = 2,
    Input = 3,
    State = 4,
}

/// (log time [ns], class, node, arrival): the order messages are written in.
type PendingKey = (u64, Class, NodeId, u64);

struct Topic {
    name: String,
    /// `pkg/msg/Name`.
    type_name: String,
    qos_depth: usize,
    hash: String,
    channel: u16,
    count: u64,
}

/// A rosbag2 recording being written ([`Sink`] of the user-facing stream).
pub struct BagWriter {
    dir: PathBuf,
    w: Option<mcap::Writer<BufWriter<File>>>,
    sc: Arc<Scenario>,
    topics: Vec<Topic>,
    clock: usize,
    stats: usize,
    rx: Vec<usize>,
    state: Vec<usize>,
    /// Per external vehicle (by node id − emulated): its tx and pose topics.
    ext: Vec<(usize, usize)>,
    pending: TimeOrder<PendingKey, (usize, Vec<u8>)>,
    pending_bytes: usize,
    arrivals: u64,
    /// Per node: the earliest instant of a state sample it has not reported yet.
    next_state: Vec<SimTime>,
    down: Vec<bool>,
    /// Everything before this instant has been written.
    written_to: SimTime,
    next_clock: SimTime,
    first_ns: Option<u64>,
    last_ns: u64,
    messages: u64,
    late: u64,
    error: Option<BagError>,
}

/// Why a recording could not be made or finished.
#[derive(Debug, thiserror::Error)]
pub enum BagError {
    /// The folder given is a file.
    #[error("--record {0}: exists and is not a directory")]
    NotADirectory(String),
    /// The folder holds files that are not a recording of ours.
    #[error("--record {dir}: holds files that are not a v2x-emu recording ({files}); record into a new or empty folder, or remove them")]
    Foreign {
        /// The folder.
        dir: String,
        /// The files found.
        files: String,
    },
    /// A file of the recording could not be created or written.
    #[error("{what}: {why}")]
    Write {
        /// What was being done, with the file's path.
        what: String,
        /// The cause.
        why: String,
    },
    /// A type the recording needs has no description (a bug: every type is known).
    #[error("recording: {0}")]
    Type(#[from] v2x_msgs::typedesc::TypeError),
    /// `finish` was called twice, or a topic added after it.
    #[error("the recording was already finished")]
    Finished,
}

fn failed(what: impl Into<String>) -> impl FnOnce(String) -> BagError {
    let what = what.into();
    move |why| BagError::Write { what, why }
}

fn qos_yaml(depth: usize) -> String {
    let inf = "\n    sec: 9223372036\n    nsec: 854775807";
    format!(
        "- history: keep_last\n  depth: {depth}\n  reliability: reliable\n  durability: volatile\n  deadline:{inf}\n  lifespan:{inf}\n  liveliness: automatic\n  liveliness_lease_duration:{inf}\n  avoid_ros_namespace_conventions: false"
    )
}

impl BagWriter {
    /// Start a recording of scenario `sc` in folder `dir` (created; an earlier
    /// recording of ours there is replaced; a folder holding anything else is refused).
    /// The MCAP file is written as [`PART_FILE`] and renamed when complete.
    pub fn create(dir: &Path, sc: Arc<Scenario>) -> Result<BagWriter, BagError> {
        if dir.exists() && !dir.is_dir() {
            return Err(BagError::NotADirectory(dir.display().to_string()));
        }
        if let Ok(entries) = std::fs::read_dir(dir) {
            let mut foreign: Vec<String> = entries
                .filter_map(Result::ok)
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| ![MCAP_FILE, METADATA_FILE, PART_FILE].contains(&n.as_str()))
                .collect();
            if !foreign.is_empty() {
                foreign.sort();
                return Err(BagError::Foreign { dir: dir.display().to_string(), files: foreign.join(", ") });
            }
        }
        std::fs::create_dir_all(dir)
            .map_err(|e| failed(format!("--record {}: cannot create the directory", dir.display()))(e.to_string()))?;
        // An earlier recording here goes first: never half of one beside the other.
        for f in [METADATA_FILE, MCAP_FILE] {
            let _ = std::fs::remove_file(dir.join(f));
        }
        let path = dir.join(PART_FILE);
        let file = File::create(&path)
            .map_err(|e| failed(format!("--record {}: cannot write {PART_FILE}", dir.display()))(e.to_string()))?;
        let w = mcap::WriteOptions::new()
            .profile("ros2")
            .library(format!("v2x-emu {}", env!("CARGO_PKG_VERSION")))
            .compression(Some(mcap::Compression::Zstd))
            .compression_threads(0)
            .compression_level(1)
            .create(BufWriter::with_capacity(1 << 20, file))
            .map_err(|e| failed(format!("writing {}", path.display()))(e.to_string()))?;
        let n = sc.nodes() as usize;
        let mut bag = BagWriter {
            dir: dir.to_path_buf(),
            w: Some(w),
            sc: sc.clone(),
            topics: Vec::new(),
            clock: 0,
            stats: 0,
            rx: Vec::with_capacity(n),
            state: Vec::with_capacity(n),
            ext: Vec::new(),
            pending: TimeOrder::new(),
            pending_bytes: 0,
            arrivals: 0,
            next_state: vec![SimTime::ZERO; n],
            down: vec![false; n],
            written_to: SimTime::ZERO,
            next_clock: SimTime::ZERO,
            first_ns: None,
            last_ns: 0,
            messages: 0,
            late: 0,
            error: None,
        };
        bag.clock = bag.topic("/clock", "rosgraph_msgs/msg/Clock", 1)?;
        bag.stats = bag.topic("/v2x/channel/stats", "v2x_msgs/msg/ChannelStats", 10)?;
        for id in 0..sc.nodes() {
            let name = sc.node_name(id);
            let rx = bag.topic(&format!("/v2x/{name}/rx"), "v2x_msgs/msg/RxFrames", 100)?;
            bag.rx.push(rx);
        }
        for id in 0..sc.nodes() {
            let name = sc.node_name(id);
            let st = bag.topic(&format!("/v2x/{name}/state"), "v2x_msgs/msg/NodeState", 10)?;
            bag.state.push(st);
        }
        for ev in &sc.external.vehicles {
            let tx = bag.topic(&format!("/v2x/{}/tx", ev.id), "v2x_msgs/msg/Payload", 100)?;
            let ty = match ev.pose_type {
                PoseType::Odometry => "nav_msgs/msg/Odometry",
                PoseType::PoseStamped => "geometry_msgs/msg/PoseStamped",
            };
            let pose = bag.topic(&ev.pose_topic(), ty, 10)?;
            bag.ext.push((tx, pose));
        }
        Ok(bag)
    }

    fn topic(&mut self, name: &str, type_name: &str, qos_depth: usize) -> Result<usize, BagError> {
        let path = self.dir.join(MCAP_FILE).display().to_string();
        let w = self.w.as_mut().ok_or(BagError::Finished)?;
        let def = typedesc::definition(type_name)?;
        let hash = typedesc::rihs01(type_name)?;
        let schema = w
            .add_schema(type_name, "ros2msg", def.as_bytes())
            .map_err(|e| failed(format!("writing {path}"))(e.to_string()))?;
        let mut meta = BTreeMap::new();
        meta.insert("offered_qos_profiles".to_string(), qos_yaml(qos_depth));
        meta.insert("topic_type_hash".to_string(), hash.clone());
        let channel =
            w.add_channel(schema, name, "cdr", &meta).map_err(|e| failed(format!("writing {path}"))(e.to_string()))?;
        self.topics.push(Topic {
            name: name.to_string(),
            type_name: type_name.to_string(),
            qos_depth,
            hash,
            channel,
            count: 0,
        });
        Ok(self.topics.len() - 1)
    }

    fn push(&mut self, t: SimTime, class: Class, node: NodeId, topic: usize, bytes: Vec<u8>) {
        if t < self.written_to {
            // Later than promised: written at once, out of time order (counted).
            if self.late == 0 {
                tracing::warn!(t = %t, node, class = ?class, written_to = %self.written_to, "recording: a message arrived after its instant was written");
            }
            self.late += 1;
            self.write(t.as_nanos(), topic, &bytes);
            return;
        }
        self.arrivals += 1;
        self.pending_bytes += bytes.len();
        self.pending.push((t.as_nanos(), class, node, self.arrivals), (topic, bytes));
    }

    fn write(&mut self, t_ns: u64, topic: usize, bytes: &[u8]) {
        if self.error.is_some() {
            return;
        }
        let Some(w) = self.w.as_mut() else { return };
        let tp = &mut self.topics[topic];
        let header = mcap::records::MessageHeader {
            channel_id: tp.channel,
            sequence: tp.count as u32,
            log_time: t_ns,
            publish_time: t_ns,
        };
        if let Err(e) = w.write_to_known_channel(&header, bytes) {
            self.error = Some(failed(format!("writing {}", self.dir.join(PART_FILE).display()))(e.to_string()));
            return;
        }
        tp.count += 1;
        self.messages += 1;
        self.first_ns.get_or_insert(t_ns);
        self.last_ns = self.last_ns.max(t_ns);
    }

    /// Write everything before `limit`, with the clock ticks, in time order.
    fn flush_to(&mut self, limit: SimTime) {
        while self.next_clock < limit && self.next_clock <= self.sc.end {
            let c = self.next_clock;
            let bytes = cdr_bytes(&msgs::Clock { clock: c.into() });
            self.pending_bytes += bytes.len();
            self.pending.push((c.as_nanos(), Class::Clock, 0, 0), (self.clock, bytes));
            self.next_clock = c + CLOCK_PERIOD;
        }
        let limit_ns = limit.as_nanos();
        while let Some(((t_ns, ..), (topic, bytes))) = self.pending.pop_if(|k| k.0 < limit_ns) {
            self.pending_bytes -= bytes.len();
            self.write(t_ns, topic, &bytes);
        }
        self.written_to = self.written_to.max(limit);
    }

    fn input(&mut self, node: NodeId, t: SimTime, input: &ExternalInput) {
        let Some(k) = node.checked_sub(self.sc.emulated) else { return };
        let Some(&(tx, pose)) = self.ext.get(k as usize) else { return };
        match input {
            ExternalInput::Pose { x_m, y_m, vx_mps, vy_mps } => {
                let yaw = vy_mps.atan2(*vx_mps);
                let speed = vx_mps.hypot(*vy_mps);
                let header = msgs::Header { stamp: t.into(), frame_id: "map".into() };
                let pose_msg = msgs::Pose {
                    position: msgs::Point { x: *x_m, y: *y_m, z: 0.0 },
                    orientation: msgs::Quaternion { x: 0.0, y: 0.0, z: (yaw / 2.0).sin(), w: (yaw / 2.0).cos() },
                };
                let bytes = match self.sc.external.vehicles[k as usize].pose_type {
                    PoseType::Odometry => cdr_bytes(&msgs::Odometry {
                        header,
                        child_frame_id: "base_link".into(),
                        pose: msgs::PoseWithCovariance { pose: pose_msg, covariance: msgs::Covariance::default() },
                        twist: msgs::TwistWithCovariance {
                            twist: msgs::Twist {
                                linear: msgs::Vector3 { x: speed, y: 0.0, z: 0.0 },
                                angular: msgs::Vector3::default(),
                            },
                            covariance: msgs::Covariance::default(),
                        },
                    }),
                    PoseType::PoseStamped => cdr_bytes(&msgs::PoseStamped { header, pose: pose_msg }),
                };
                self.push(t, Class::Input, node, pose, bytes);
            }
            ExternalInput::Payload { data, air_bytes } => {
                let m = msgs::Payload { data: data.to_vec(), size_on_air_bytes: *air_bytes };
                self.push(t, Class::Input, node, tx, cdr_bytes(&m));
            }
            // Not a message of the stack: what was refused is in the run's record and summary.
            ExternalInput::Refused { .. } => {}
        }
    }

    fn metadata_yaml(&self) -> String {
        let start = self.first_ns.unwrap_or(0);
        let duration = self.last_ns.saturating_sub(start);
        let mut s = String::new();
        s.push_str("rosbag2_bagfile_information:\n  version: 9\n  storage_identifier: mcap\n");
        s.push_str(&format!("  duration:\n    nanoseconds: {duration}\n"));
        s.push_str(&format!("  starting_time:\n    nanoseconds_since_epoch: {start}\n"));
        s.push_str(&format!("  message_count: {}\n", self.messages));
        s.push_str("  topics_with_message_count:\n");
        for tp in &self.topics {
            let qos: String = qos_yaml(tp.qos_depth).lines().map(|l| format!("\n          {l}")).collect();
            s.push_str(&format!(
                "    - topic_metadata:\n        name: {}\n        type: {}\n        serialization_format: cdr\n        offered_qos_profiles:{qos}\n        type_description_hash: {}\n      message_count: {}\n",
                tp.name,
                tp.type_name,
                tp.hash,
                tp.count
            ));
        }
        s.push_str("  compression_format: \"\"\n  compression_mode: \"\"\n");
        s.push_str(&format!("  relative_file_paths:\n    - {MCAP_FILE}\n"));
        s.push_str(&format!(
            "  files:\n    - path: {MCAP_FILE}\n      starting_time:\n        nanoseconds_since_epoch: {start}\n      duration:\n        nanoseconds: {duration}\n      message_count: {}\n",
            self.messages
        ));
        s.push_str(&format!(
            "  custom_data:\n    v2x_emu.version: \"{}\"\n    v2x_emu.seed: \"{}\"\n    v2x_emu.time: simulated\n  ros_distro: jazzy\n",
            env!("CARGO_PKG_VERSION"),
            self.sc.seed
        ));
        s
    }
}

impl Sink for BagWriter {
    fn events(&mut self, now: SimTime, events: &[StreamEvent]) {
        // Deliveries of one receiver at one instant go into one RxFrames message.
        let mut rx: BTreeMap<(SimTime, NodeId), Vec<msgs::RxFrame>> = BTreeMap::new();
        for e in events {
            match e {
                StreamEvent::Rx { node, index, info } => {
                    rx.entry((info.t, *node)).or_default().push(msgs::RxFrame::from_proto(*index, *node, info));
                }
                StreamEvent::State { node, state, x_m, y_m, vx_mps, vy_mps } => {
                    let m = msgs::NodeState::from_sample(*node, state, (*x_m, *y_m), (*vx_mps, *vy_mps));
                    if let Some(next) = self.next_state.get_mut(*node as usize) {
                        *next = (*next).max(state.t + self.sc.state_interval);
                    }
                    let topic = self.state[*node as usize];
                    self.push(state.t, Class::State, *node, topic, cdr_bytes(&m));
                }
                StreamEvent::Stats(s) => {
                    let m = msgs::ChannelStats::from(s);
                    self.push(s.t, Class::Stats, 0, self.stats, cdr_bytes(&m));
                }
                StreamEvent::Input { node, t, input } => self.input(*node, *t, input),
                // The air goes into a capture (`--pcap`), not the bag.
                StreamEvent::OnAir(_) => {}
                StreamEvent::Down { node, .. } => {
                    if let Some(d) = self.down.get_mut(*node as usize) {
                        *d = true;
                    }
                }
            }
        }
        for ((t, node), frames) in rx {
            let m = msgs::RxFrames { stamp: t.into(), receiver: node, frames };
            let topic = self.rx[node as usize];
            self.push(t, Class::Rx, node, topic, cdr_bytes(&m));
        }
        // Every message before the earliest sample still to come can be written.
        let mut limit = now;
        for (next, down) in self.next_state.iter().zip(&self.down) {
            if !down {
                limit = limit.min(*next);
            }
        }
        if self.pending_bytes > MAX_PENDING_BYTES {
            limit = limit.max(now);
        }
        if limit > self.written_to {
            self.flush_to(limit);
        }
    }

    fn finish(&mut self, end: SimTime) -> Result<String, SinkError> {
        self.finish_bag(end).map_err(|e| SinkError(e.to_string()))
    }
}

impl BagWriter {
    fn finish_bag(&mut self, end: SimTime) -> Result<String, BagError> {
        self.flush_to(end + v2x_core::time::SimDuration(1));
        if let Some(e) = self.error.take() {
            self.w = None;
            let _ = std::fs::remove_file(self.dir.join(PART_FILE));
            return Err(match e {
                BagError::Write { what, why } => {
                    BagError::Write { what: format!("{what} (the incomplete recording was removed)"), why }
                }
                e => e,
            });
        }
        let meta = self.metadata_yaml();
        let Some(mut w) = self.w.take() else { return Err(BagError::Finished) };
        let mut md = BTreeMap::new();
        md.insert("serialized_metadata".to_string(), meta.clone());
        md.insert("ROS_DISTRO".to_string(), "jazzy".to_string());
        let done = w
            .write_metadata(&mcap::records::Metadata { name: "rosbag2".into(), metadata: md })
            .and_then(|()| w.finish().map(|_| ()))
            .map_err(|e| e.to_string());
        drop(w);
        let part = self.dir.join(PART_FILE);
        let mut finished = FINISHED.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        let done = done
            .and_then(|()| std::fs::rename(&part, self.dir.join(MCAP_FILE)).map_err(|e| e.to_string()))
            .and_then(|()| std::fs::write(self.dir.join(METADATA_FILE), &meta).map_err(|e| e.to_string()));
        if let Err(why) = done {
            // Incomplete: removed, so that nothing in the folder passes for a recording.
            for f in [PART_FILE, MCAP_FILE, METADATA_FILE] {
                let _ = std::fs::remove_file(self.dir.join(f));
            }
            return Err(failed(format!(
                "writing the recording in {} (the incomplete recording was removed)",
                self.dir.display()
            ))(why));
        }
        finished.push(self.dir.clone());
        drop(finished);
        let bytes = std::fs::metadata(self.dir.join(MCAP_FILE)).map_or(0, |m| m.len());
        let mut r = format!(
            "recording in {}: {} messages on {} topics, {:.1} MB",
            self.dir.display(),
            self.messages,
            self.topics.iter().filter(|t| t.count > 0).count(),
            bytes as f64 / 1e6
        );
        if self.late > 0 {
            r.push_str(&format!(" ({} written out of time order)", self.late));
        }
        Ok(r)
    }
}

impl BagWriter {
    /// Messages written out of log-time order so far (0 unless the buffer bound was hit
    /// or a node reported a sample later than its interval promised).
    pub fn late(&self) -> u64 {
        self.late
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_finished_recording_is_registered_and_withdrawn_to_its_part_name() {
        let d = tempfile::tempdir().unwrap();
        let dir = d.path().join("bag");
        let c = v2x_core::config::Config::from_toml_str("duration_s = 1.0\n[vehicles]\ncount = 2\n", "test").unwrap();
        let sc = Arc::new(Scenario::new(&c).unwrap());
        let mut w = BagWriter::create(&dir, sc).unwrap();
        assert!(dir.join(PART_FILE).exists() && !dir.join(MCAP_FILE).exists());
        w.finish(SimTime::from_secs_f64(1.0)).unwrap();
        assert!(dir.join(MCAP_FILE).exists() && dir.join(METADATA_FILE).exists());
        let dirs = FINISHED.lock().unwrap().clone();
        assert!(dirs.contains(&dir), "{dirs:?}");
        withdraw(std::slice::from_ref(&dir));
        assert!(dir.join(PART_FILE).exists(), "the recording is kept under its part name");
        assert!(!dir.join(MCAP_FILE).exists() && !dir.join(METADATA_FILE).exists());
    }
}
