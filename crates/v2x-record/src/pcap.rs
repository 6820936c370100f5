//! A capture of the air (`--pcap FILE`) and of what each receiver decoded
//! (`--pcap-rx DIR`): pcap files of 802.11 frames with radiotap headers, which
//! Wireshark and tshark open and dissect down to the CAM (docs/messages.md).
//!
//! Every frame the channel put on air goes into the capture of the air, in the order it
//! started, stamped with the simulated instant it started: beacons, retransmissions,
//! relays and payloads. Its radiotap header gives the 5.9 GHz channel, the data rate
//! and the transmit power; then come the 802.11 OCB QoS data header (the wildcard
//! BSSID, the transmitter's address 02:00:<node id>), LLC/SNAP, and:
//!
//! * a CAM (`beacons.format = "cam"`): ethertype 0x8947, GeoNetworking, BTP-B, the CAM;
//! * the paper's fixed beacon: ethertype 0x88B5 (local experimental) and a record of
//!   the beacon (origin, message id, generation instant, attempt, kind, position,
//!   speed, heading; big-endian), zero-padded to its size on air;
//! * an external stack's payload: its bytes, with 0x8947 if they start as a
//!   GeoNetworking basic header of version 1, else 0x88B5.
//!
//! The FCS is counted in the airtime but not captured. Per-receiver captures hold the
//! frames each node decoded, stamped with the instant their reception ended, with the
//! received power as dBm antenna signal, the received power minus the SINR (noise plus
//! interference) as dBm antenna noise, and the SINR as dB antenna signal.
//!
//! Files are written as `NAME.part` and renamed when the run ends.

use std::collections::{BTreeMap, VecDeque};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use v2x_core::protocol::{Frame, FrameKind, NodeId, Payload};
use v2x_core::scenario::Scenario;
use v2x_core::stream::{AirFrame, Sink, SinkError, StreamEvent};
use v2x_core::time::SimTime;
use v2x_etsi::air::{self, RadioInfo};

/// A pcap file being written.
struct PcapFile {
    part: PathBuf,
    path: PathBuf,
    w: Option<BufWriter<File>>,
    frames: u64,
}

impl PcapFile {
    fn create(path: &Path) -> Result<PcapFile, SinkError> {
        let mut part = path.as_os_str().to_owned();
        part.push(".part");
        let part = PathBuf::from(part);
        let f = File::create(&part).map_err(|e| SinkError(format!("cannot create {}: {e}", part.display())))?;
        let mut w = BufWriter::with_capacity(1 << 16, f);
        w.write_all(&air::pcap_file_header())
            .map_err(|e| SinkError(format!("cannot write {}: {e}", part.display())))?;
        Ok(PcapFile { part, path: path.to_path_buf(), w: Some(w), frames: 0 })
    }

    fn write(&mut self, t: SimTime, radiotap: &[u8], mac: &[u8], body: &[u8]) -> Result<(), String> {
        let Some(w) = self.w.as_mut() else { return Ok(()) };
        let len = radiotap.len() + mac.len() + body.len();
        let r = w
            .write_all(&air::pcap_record_header(t.as_nanos(), len))
            .and_then(|()| w.write_all(radiotap))
            .and_then(|()| w.write_all(mac))
            .and_then(|()| w.write_all(body));
        self.frames += 1;
        r.map_err(|e| format!("cannot write {}: {e}", self.part.display()))
    }

    fn finish(&mut self) -> Result<(), String> {
        let Some(mut w) = self.w.take() else { return Ok(()) };
        w.flush()
            .map_err(|e| e.to_string())
            .and_then(|()| {
                w.into_inner().map_err(|e| e.to_string()).and_then(|f| f.sync_all().map_err(|e| e.to_string()))
            })
            .and_then(|()| std::fs::rename(&self.part, &self.path).map_err(|e| e.to_string()))
            .map_err(|why| format!("cannot finish {}: {why}", self.path.display()))
    }

    fn remove(&mut self) {
        self.w = None;
        let _ = std::fs::remove_file(&self.part);
    }
}

/// The 802.11 sequence number and transmit power of a frame on air, for the receivers'
/// captures: keyed by what identifies a transmission among those of the last second.
type TxKey = (NodeId, u8, NodeId, u32, u8, u64);

fn tx_key(sender: NodeId, f: &Frame) -> TxKey {
    (sender, f.kind.code(), f.origin, f.msg_id, f.attempt, f.gen_time.as_nanos())
}

/// The capture sink: the air, and optionally each receiver's decodes.
pub struct PcapWriter {
    sc: Arc<Scenario>,
    air: Option<PcapFile>,
    rx: Vec<PcapFile>,
    /// Recent transmissions: (sequence number, tx power [dBm]) by key, and their keys in
    /// start order with their start (pruned after a second).
    recent: BTreeMap<TxKey, (u16, f64)>,
    order: VecDeque<(SimTime, TxKey)>,
    error: Option<String>,
}

impl std::fmt::Debug for PcapWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PcapWriter").field("rx_files", &self.rx.len()).finish_non_exhaustive()
    }
}

/// Whether `bytes` start as a GeoNetworking basic header of version 1 (then they are
/// captured with GeoNetworking's ethertype).
fn looks_like_gn(bytes: &[u8]) -> bool {
    bytes.len() >= 4 && bytes[0] >> 4 == 1 && matches!(bytes[0] & 0x0f, 1 | 2)
}

/// The body of a fixed beacon: its record, zero-padded (or cut) to its size on air.
fn fixed_record(f: &Frame) -> Vec<u8> {
    let mut b = Vec::with_capacity(50);
    b.extend_from_slice(&f.origin.to_be_bytes());
    b.extend_from_slice(&f.msg_id.to_be_bytes());
    b.extend_from_slice(&f.gen_time.as_nanos().to_be_bytes());
    b.push(f.attempt);
    b.push(f.kind.code());
    for v in [f.x_m, f.y_m, f.speed_mps, f.heading_rad] {
        b.extend_from_slice(&v.to_be_bytes());
    }
    b.resize(f.air_bytes.saturating_sub(air::MAC_OVERHEAD_BYTES) as usize, 0);
    b
}

/// The ethertype, 802.11 user priority and body of a frame.
fn body(f: &Frame, payload: Option<&Payload>) -> (u16, u8, Vec<u8>) {
    match payload {
        // A DENM: traffic class 1, user priority 5 (video).
        Some(p) if f.kind == FrameKind::Denm => (air::ETHERTYPE_GN, 5, p.to_vec()),
        // A CAM (traffic class 2: best effort) or a GeoNetworking payload.
        Some(p) if f.kind != FrameKind::Payload => (air::ETHERTYPE_GN, 0, p.to_vec()),
        Some(p) if looks_like_gn(p) => (air::ETHERTYPE_GN, 0, p.to_vec()),
        Some(p) => (air::ETHERTYPE_LOCAL, 0, p.to_vec()),
        None => (air::ETHERTYPE_LOCAL, 0, fixed_record(f)),
    }
}

impl PcapWriter {
    /// A capture of the air into `air` and, with `rx_dir`, one capture per node of what
    /// it decoded (`DIR/<node name>.pcap`). Fails if a file cannot be created.
    pub fn create(sc: Arc<Scenario>, air: Option<&Path>, rx_dir: Option<&Path>) -> Result<PcapWriter, SinkError> {
        let air = air.map(PcapFile::create).transpose()?;
        let mut rx = Vec::new();
        if let Some(dir) = rx_dir {
            std::fs::create_dir_all(dir).map_err(|e| SinkError(format!("cannot create {}: {e}", dir.display())))?;
            for i in 0..sc.nodes() {
                rx.push(PcapFile::create(&dir.join(format!("{}.pcap", sc.node_name(i))))?);
            }
        }
        Ok(PcapWriter { sc, air, rx, recent: BTreeMap::new(), order: VecDeque::new(), error: None })
    }

    fn on_air(&mut self, a: &AirFrame) {
        let seq = (a.tx_seq % 4096) as u16;
        if !self.rx.is_empty() {
            let key = tx_key(a.sender, &a.frame);
            self.recent.insert(key, (seq, a.tx_power_dbm));
            self.order.push_back((a.t, key));
        }
        let Some(file) = self.air.as_mut() else { return };
        let (ethertype, up, body) = body(&a.frame, a.payload.as_ref());
        let rt =
            air::radiotap(&RadioInfo { rate_bps: self.sc.phy.data_rate_bps, tx_power_dbm: a.tx_power_dbm, rx: None });
        let mac = air::mac_llc(a.sender, seq, up, ethertype);
        if let Err(e) = file.write(a.t, &rt, &mac, &body) {
            self.error.get_or_insert(e);
        }
    }

    fn on_rx(&mut self, node: NodeId, info: &v2x_core::protocol::RxInfo) {
        let Some(file) = self.rx.get_mut(node as usize) else { return };
        let f = &info.frame;
        let (seq, tx_power_dbm) = self.recent.get(&tx_key(f.sender, f)).copied().unwrap_or((0, f64::NAN));
        let (ethertype, up, body) = body(f, info.payload.as_ref());
        let rt = air::radiotap(&RadioInfo {
            rate_bps: self.sc.phy.data_rate_bps,
            tx_power_dbm,
            rx: Some((info.rx_power_dbm, info.sinr_db)),
        });
        let mac = air::mac_llc(f.sender, seq, up, ethertype);
        if let Err(e) = file.write(info.t, &rt, &mac, &body) {
            self.error.get_or_insert(e);
        }
    }

    /// Frames in the capture of the air so far [frames].
    pub fn frames(&self) -> u64 {
        self.air.as_ref().map_or(0, |f| f.frames)
    }
}

impl Sink for PcapWriter {
    fn events(&mut self, now: SimTime, events: &[StreamEvent]) {
        if self.error.is_some() {
            return;
        }
        for e in events {
            match e {
                StreamEvent::OnAir(a) => self.on_air(a),
                StreamEvent::Rx { node, info, .. } if !self.rx.is_empty() => self.on_rx(*node, info),
                _ => {}
            }
        }
        // A frame's receptions end with it, well within a second of its start.
        let horizon = SimTime(now.as_nanos().saturating_sub(1_000_000_000));
        while self.order.front().is_some_and(|(t, _)| *t < horizon) {
            if let Some((_, k)) = self.order.pop_front() {
                self.recent.remove(&k);
            }
        }
    }

    fn finish(&mut self, _end: SimTime) -> Result<String, SinkError> {
        if let Some(e) = self.error.take() {
            self.air.iter_mut().chain(self.rx.iter_mut()).for_each(PcapFile::remove);
            return Err(SinkError(format!("{e} (the incomplete captures were removed)")));
        }
        let frames = self.frames();
        let mut report = Vec::new();
        if let Some(f) = self.air.as_mut() {
            f.finish().map_err(SinkError)?;
            report.push(format!("capture of the air: {} ({frames} frames)", f.path.display()));
        }
        let decoded: u64 = self.rx.iter().map(|f| f.frames).sum();
        for f in &mut self.rx {
            f.finish().map_err(SinkError)?;
        }
        if let Some(f) = self.rx.first() {
            let dir = f.path.parent().map_or_else(String::new, |d| d.display().to_string());
            report
                .push(format!("captures of the receivers: {dir} ({} files, {decoded} frames decoded)", self.rx.len()));
        }
        Ok(report.join("; "))
    }
}
