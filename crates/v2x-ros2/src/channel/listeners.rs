//! The user-facing `/v2x/<node>/rx` topics, and external vehicles' `/v2x/<id>/udp/rx`
//! (each decoded ETSI message as `udp_msgs/UdpPacket`): frames are only serialised for
//! topics that have readers (refreshed at most every 200 ms of wall time), and each
//! frame is shown once, as soon as the channel knows it was decoded.

use crate::dds;
use ros2_client::{Context, Publisher};
use std::time::{Duration, Instant};
use v2x_msgs as msgs;

/// Which `/v2x/<node>/rx` (and `/udp/rx`) topics have readers, and the frames shown so far.
pub(super) struct RxListeners {
    checked: Option<Instant>,
    listening: Vec<bool>,
    names: Vec<String>,
    /// Whether the node's `/udp/rx` has a reader, and its DDS topic name.
    udp_listening: Vec<bool>,
    udp_names: Vec<String>,
    /// `udp_msgs` packets carry the BTP header.
    btp_header: bool,
    /// Per node: the delivery index from which frames have not been shown.
    shown_from: Vec<u64>,
}

impl RxListeners {
    /// Listeners of the nodes named `names`, by node id.
    pub(super) fn new(names: impl IntoIterator<Item = String>, btp_header: bool) -> RxListeners {
        let names: Vec<String> = names.into_iter().collect();
        let udp_names = names.iter().map(|n| format!("rt{}", crate::wire::udp_rx_topic(n))).collect();
        let names: Vec<String> = names.into_iter().map(|n| format!("rt/v2x/{n}/rx")).collect();
        RxListeners {
            checked: None,
            listening: vec![false; names.len()],
            shown_from: vec![0; names.len()],
            udp_listening: vec![false; names.len()],
            udp_names,
            btp_header,
            names,
        }
    }

    /// Look again which topics have readers, if the last look is old.
    pub(super) fn refresh(&mut self, ctx: &Context) {
        if self.checked.is_none_or(|c| c.elapsed() > Duration::from_millis(200)) {
            let set = dds::topics_with_readers(ctx);
            for (l, n) in self.listening.iter_mut().zip(&self.names) {
                *l = set.contains(n);
            }
            for (l, n) in self.udp_listening.iter_mut().zip(&self.udp_names) {
                *l = set.contains(n);
            }
            self.checked = Some(Instant::now());
        }
    }

    /// Whether node `id`'s `/rx` or `/udp/rx` topic has a reader.
    pub(super) fn listening(&self, id: usize) -> bool {
        self.listening.get(id).copied().unwrap_or(false) || self.udp_listening.get(id).copied().unwrap_or(false)
    }

    /// Publish the frames of node `id` not shown yet (they stay owed to the node): on
    /// `/rx`, and each ETSI message on `/udp/rx`.
    pub(super) async fn show(
        &mut self,
        id: usize,
        frames: &[msgs::RxFrame],
        pubs: &[Publisher<msgs::RxFrames>],
        udp: &[Option<Publisher<msgs::UdpPacket>>],
    ) {
        if !self.listening(id) {
            return;
        }
        let fresh: Vec<msgs::RxFrame> = frames.iter().filter(|r| r.index >= self.shown_from[id]).cloned().collect();
        let Some(last) = fresh.last() else { return };
        self.shown_from[id] = last.index + 1;
        if let Some(p) = udp.get(id).and_then(Option::as_ref).filter(|_| self.udp_listening[id]) {
            for r in &fresh {
                if let Some(m) = udp_packet(r, self.btp_header) {
                    let _ = p.async_publish(m).await;
                }
            }
        }
        if self.listening[id] {
            let stamp = last.stamp;
            let m = msgs::RxFrames { stamp, receiver: id as u32, frames: fresh };
            let _ = pubs[id].async_publish(m).await;
        }
    }
}

/// A decoded frame's ETSI message as `udp_msgs/UdpPacket`: the BTP header (if
/// `btp_header`) and the facilities PDU after its GeoNetworking headers, from the
/// sender's address. None for a frame that carries no GeoNetworking packet.
fn udp_packet(r: &msgs::RxFrame, btp_header: bool) -> Option<msgs::UdpPacket> {
    let (port, btp) = v2x_etsi::gn::btp_of(&r.payload)?;
    let mac = v2x_etsi::gn::mac_address(r.frame.sender);
    Some(msgs::UdpPacket {
        header: msgs::Header { stamp: r.stamp, frame_id: String::new() },
        address: mac.iter().map(|b| format!("{b:02x}")).collect::<Vec<_>>().join(":"),
        src_port: port,
        data: if btp_header { btp.to_vec() } else { btp[4..].to_vec() },
    })
}
