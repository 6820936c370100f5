//! The counts a run reports: frames, receptions and their outcomes, (beacon, receiver)
//! pairs and their drop causes, delays, and the external vehicles' inputs.

use super::*;

/// Why (beacon, receiver) pairs were lost: one cause per lost pair, so the causes add
/// up to `pairs.lost` [pairs].
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct DropCauses {
    /// No copy reaching the receiver was strong enough to be decoded even alone.
    pub below_snr: u64,
    /// The best copy found the receiver transmitting.
    pub half_duplex: u64,
    /// The best copy found the receiver locked on another frame.
    pub receiver_busy: u64,
    /// The best copy was received but interference kept its SINR below the threshold.
    pub sinr_collision: u64,
    /// The beacon went on air but no copy reached the receiver by the deadline.
    pub late: u64,
    /// The beacon never went on air (superseded by a newer one).
    pub never_sent: u64,
}

impl DropCauses {
    /// Sum of every cause [pairs].
    pub fn total(&self) -> u64 {
        self.below_snr + self.half_duplex + self.receiver_busy + self.sinr_collision + self.late + self.never_sent
    }
}

/// Outcomes of (frame, receiver) receptions, every frame at every other node.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct ReceptionCounts {
    /// Decoded.
    pub decoded: u64,
    /// Too weak to be decoded even alone.
    pub below_snr: u64,
    /// Receiver transmitting.
    pub half_duplex: u64,
    /// Receiver locked on another frame.
    pub receiver_busy: u64,
    /// SINR below the threshold.
    pub sinr_collision: u64,
}

impl ReceptionCounts {
    pub(super) fn add(&mut self, o: RxOutcome) {
        match o {
            RxOutcome::Decoded => self.decoded += 1,
            RxOutcome::BelowSnr => self.below_snr += 1,
            RxOutcome::HalfDuplex => self.half_duplex += 1,
            RxOutcome::ReceiverBusy => self.receiver_busy += 1,
            RxOutcome::SinrCollision => self.sinr_collision += 1,
            RxOutcome::Own | RxOutcome::Locked => {}
        }
    }
    /// Receptions counted [receptions].
    pub fn total(&self) -> u64 {
        self.decoded + self.below_snr + self.half_duplex + self.receiver_busy + self.sinr_collision
    }
}

/// Frame counts.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct FrameCounts {
    /// Frames put on air (all kinds).
    pub transmitted: u64,
    /// (frame, receiver) pairs decoded.
    pub decoded: u64,
    /// (frame, receiver) pairs lost to overlapping frames: SINR collisions and
    /// receivers busy on another frame.
    pub collisions: u64,
    /// First transmissions of beacons.
    pub beacons: u64,
    /// Retransmissions.
    pub retransmissions: u64,
    /// RSU relays.
    pub relays: u64,
    /// Application payloads of external vehicles (not beacons: outside the BLR).
    pub payloads: u64,
    /// DENMs of scripted events, forwarded copies included (not beacons; left out of
    /// `summary.json` when there are none).
    #[serde(skip_serializing_if = "is_zero")]
    pub denms: u64,
}

#[allow(clippy::trivially_copy_pass_by_ref)] // serde's skip_serializing_if passes a reference
fn is_zero(n: &u64) -> bool {
    *n == 0
}

/// What one external vehicle's stack did in a run, from the inputs applied.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct ExternalCounts {
    /// Poses applied [poses].
    pub poses: u64,
    /// Largest gap between successive poses, the end of the run included [s].
    pub max_pose_gap_s: f64,
    /// Gaps longer than `external.stale_after_s` (the pose went stale) [gaps].
    pub stale_episodes: u64,
    /// Time spent stale: the excess of those gaps over `stale_after_s` [s].
    pub stale_s: f64,
    /// Payloads the stack handed to the vehicle [payloads].
    pub payloads_received: u64,
    /// Payloads dropped because the vehicle's queue was full [payloads].
    pub payloads_dropped: u64,
    /// Payload frames put on air [frames].
    pub payloads_sent: u64,
    /// Decodes of its payload frames, over every receiver [receptions].
    pub payload_receptions: u64,
    /// Samples of its stack the emulator refused, per reason [samples].
    pub refused: RefusedCounts,
    #[serde(skip)]
    pub(super) last_pose: Option<SimTime>,
}

/// Samples of an external vehicle's stack refused, per [`Refusal`] [samples].
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct RefusedCounts {
    /// Poses from a second writer on the pose topic.
    pub pose_writer: u64,
    /// Poses in another frame than the vehicle's.
    pub pose_frame: u64,
    /// Poses stamped before the last pose accepted.
    pub pose_stamp: u64,
    /// Poses outside the area, too fast, or too far from the last one.
    pub pose_implausible: u64,
    /// Pose samples that did not decode or held bad numbers.
    pub pose_malformed: u64,
    /// Payloads from a second writer.
    pub payload_writer: u64,
    /// Payloads empty, too large, undecodable or with a bad size on air.
    pub payload_refused: u64,
    /// Payloads over `external.max_queued_payloads` between two poll instants.
    pub payload_overflow: u64,
}

impl RefusedCounts {
    /// The count of one reason.
    pub fn get_mut(&mut self, reason: Refusal) -> &mut u64 {
        match reason {
            Refusal::PoseWriter => &mut self.pose_writer,
            Refusal::PoseFrame => &mut self.pose_frame,
            Refusal::PoseStamp => &mut self.pose_stamp,
            Refusal::PoseImplausible => &mut self.pose_implausible,
            Refusal::PoseMalformed => &mut self.pose_malformed,
            Refusal::PayloadWriter => &mut self.payload_writer,
            Refusal::PayloadRefused => &mut self.payload_refused,
            Refusal::PayloadOverflow => &mut self.payload_overflow,
        }
    }

    /// The count of one reason.
    pub fn get(&self, reason: Refusal) -> u64 {
        let mut c = *self;
        *c.get_mut(reason)
    }

    /// Every sample refused, over the reasons [samples].
    pub fn total(&self) -> u64 {
        Refusal::ALL.iter().map(|r| self.get(*r)).sum()
    }
}

impl ExternalCounts {
    pub(super) fn gap(&mut self, gap: SimDuration, stale_after: SimDuration) {
        self.max_pose_gap_s = self.max_pose_gap_s.max(gap.as_secs_f64());
        if gap > stale_after {
            self.stale_episodes += 1;
            self.stale_s += SimDuration(gap.0 - stale_after.0).as_secs_f64();
        }
    }
}

/// Mean and percentiles of a delay [s].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DelayStats {
    /// Mean [s].
    pub mean: f64,
    /// Median [s].
    pub p50: f64,
    /// 85th percentile [s].
    pub p85: f64,
    /// 95th percentile [s].
    pub p95: f64,
    /// 99th percentile [s].
    pub p99: f64,
}

impl DelayStats {
    pub(super) fn of(h: &Histogram) -> DelayStats {
        DelayStats {
            mean: h.mean_s(),
            p50: h.quantile_s(0.50),
            p85: h.quantile_s(0.85),
            p95: h.quantile_s(0.95),
            p99: h.quantile_s(0.99),
        }
    }
}

/// Pair counts behind a BLR.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct PairCounts {
    /// Beacons evaluated (generated in [warmup, end − deadline]).
    pub beacons_evaluated: u64,
    /// Intended (beacon, receiver) pairs.
    pub intended: u64,
    /// Delivered by the deadline.
    pub delivered: u64,
    /// Delivered within the latency budget.
    pub delivered_in_budget: u64,
    /// Lost.
    pub lost: u64,
}

impl PairCounts {
    /// lost / intended, `None` when no pair was intended.
    pub fn blr(&self) -> Option<f64> {
        (self.intended > 0).then(|| self.lost as f64 / self.intended as f64)
    }
    /// delivered within the latency budget / intended, `None` when no pair was intended.
    pub fn prr_within_budget(&self) -> Option<f64> {
        (self.intended > 0).then(|| self.delivered_in_budget as f64 / self.intended as f64)
    }
}
