//! The user-facing `/v2x/<node>/rx` topics: frames are only serialised for topics that
//! have readers (refreshed at most every 200 ms of wall time), and each frame is shown
//! once, as soon as the channel knows it was decoded.

use crate::dds;
use ros2_client::{Context, Publisher};
use std::time::{Duration, Instant};
use v2x_msgs as msgs;

/// Which `/v2x/<node>/rx` topics have readers, and the frames shown so far.
pub(super) struct RxListeners {
    checked: Option<Instant>,
    listening: Vec<bool>,
    names: Vec<String>,
    /// Per node: the delivery index from which frames have not been shown.
    shown_from: Vec<u64>,
}

impl RxListeners {
    /// Listeners of the nodes named `names`, by node id.
    pub(super) fn new(names: impl IntoIterator<Item = String>) -> RxListeners {
        let names: Vec<String> = names.into_iter().map(|n| format!("rt/v2x/{n}/rx")).collect();
        RxListeners { checked: None, listening: vec![false; names.len()], shown_from: vec![0; names.len()], names }
    }

    /// Look again which topics have readers, if the last look is old.
    pub(super) fn refresh(&mut self, ctx: &Context) {
        if self.checked.is_none_or(|c| c.elapsed() > Duration::from_millis(200)) {
            let set = dds::topics_with_readers(ctx);
            for (l, n) in self.listening.iter_mut().zip(&self.names) {
                *l = set.contains(n);
            }
            self.checked = Some(Instant::now());
        }
    }

    /// Whether node `id`'s topic has a reader.
    pub(super) fn listening(&self, id: usize) -> bool {
        self.listening.get(id).copied().unwrap_or(false)
    }

    /// Publish the frames of node `id` not shown yet (they stay owed to the node).
    pub(super) async fn show(&mut self, id: usize, frames: &[msgs::RxFrame], pubs: &[Publisher<msgs::RxFrames>]) {
        if !self.listening(id) {
            return;
        }
        let fresh: Vec<msgs::RxFrame> = frames.iter().filter(|r| r.index >= self.shown_from[id]).cloned().collect();
        if let Some(last) = fresh.last() {
            self.shown_from[id] = last.index + 1;
            let m = msgs::RxFrames { stamp: last.stamp, receiver: id as u32, frames: fresh };
            let _ = pubs[id].async_publish(m).await;
        }
    }
}
