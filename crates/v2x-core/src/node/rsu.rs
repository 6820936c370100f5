//! The roadside unit: its relay queue with aging and duplicate suppression,
//! re-acknowledgement of retransmissions, its own density-aware contention, and the
//! power game.

use crate::mac::csma::DensityEstimator;
use crate::mobility::Kinematics;
use crate::node::denm::{DenmAgent, Here};
use crate::protocol::{
    Downlink, Frame, FrameKind, NodeId, NodeMachine, NodeState, Payload, Reactivity, Ready, TxEndReaction, TxRequest,
    Uplink,
};
use crate::rng::{node_rng, Stream};
use crate::scenario::Scenario;
use crate::time::{SimDuration, SimTime};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use std::collections::{BTreeMap, VecDeque};
use std::sync::Arc;

#[derive(Debug, Clone)]
struct QueuedRelay {
    frame: Frame,
    /// The beacon's bytes as received (a CAM relayed is the same bytes).
    bytes: Option<Payload>,
    enqueued: SimTime,
}

/// An RSU: relay queue with aging and duplicate suppression, and the power game.
#[derive(Debug)]
pub struct Rsu {
    id: NodeId,
    sc: Arc<Scenario>,
    kin: Kinematics,
    rng: ChaCha8Rng,
    density: DensityEstimator,
    power_dbm: f64,
    queue: VecDeque<QueuedRelay>,
    pending: Option<(u64, (NodeId, u32))>,
    on_air: Option<u64>,
    cancel_pending: bool,
    /// Beacons seen (decoded, or relayed by another RSU): generation time and the
    /// highest attempt (0 = first transmission) already covered by a relay.
    seen: BTreeMap<(NodeId, u32), (SimTime, u8)>,
    next_power_update: Option<SimTime>,
    next_state: SimTime,
    next_prune: SimTime,
    next_req: u64,
    dropped: u32,
    out: VecDeque<Uplink>,
    /// DENM origination and forwarding (a scenario with events).
    denm: Option<Box<DenmAgent>>,
    /// DENMs decoded this instant to forward (queued at the step).
    denm_out: Vec<(Frame, Payload)>,
}

impl Rsu {
    /// RSU `id` (a node id, i.e. vehicles + k) of the scenario.
    pub fn new(id: NodeId, sc: Arc<Scenario>) -> Rsu {
        let (x, y) = sc.rsu_positions[(id - sc.vehicles) as usize];
        Rsu {
            id,
            kin: Kinematics::fixed(x, y),
            rng: node_rng(sc.seed, Stream::Mac, id),
            density: DensityEstimator::new(sc.n_est_window, sc.nodes() as usize),
            power_dbm: sc.rsu_initial_power_dbm,
            queue: VecDeque::new(),
            pending: None,
            on_air: None,
            cancel_pending: false,
            seen: BTreeMap::new(),
            next_power_update: None,
            next_state: SimTime::ZERO,
            next_prune: SimTime::ZERO,
            next_req: 0,
            dropped: 0,
            out: VecDeque::new(),
            denm: DenmAgent::new(id, &sc).map(Box::new),
            denm_out: Vec::new(),
            sc,
        }
    }

    /// Current transmit power [dBm].
    pub fn power_dbm(&self) -> f64 {
        self.power_dbm
    }

    /// Forwarding queue length, the request handed to the channel included.
    pub fn queue_len(&self) -> usize {
        self.queue.len() + usize::from(self.pending.is_some())
    }

    /// Whether a relay of this beacon is queued or handed to the channel.
    fn relay_waiting(&self, key: (NodeId, u32)) -> bool {
        self.pending.is_some_and(|(_, k)| k == key)
            || self.queue.iter().any(|q| q.frame.kind == FrameKind::Relay && (q.frame.origin, q.frame.msg_id) == key)
    }

    /// DENMs due at `now`, and those to forward, go into the queue.
    fn queue_denms(&mut self, now: SimTime) {
        let Some(a) = self.denm.as_mut() else { return };
        if a.next_event().is_some_and(|t| t <= now) {
            let here = Here { x_m: self.kin.x_m, y_m: self.kin.y_m, speed_mps: 0.0, heading_rad: 0.0 };
            for (frame, bytes) in a.originate(&self.sc, now, here) {
                self.queue.push_back(QueuedRelay { frame, bytes: Some(bytes), enqueued: now });
            }
        }
        for (frame, bytes) in self.denm_out.drain(..) {
            self.queue.push_back(QueuedRelay { frame, bytes: Some(bytes), enqueued: now });
        }
    }

    fn try_submit(&mut self, now: SimTime) {
        if self.pending.is_some() || self.on_air.is_some() {
            return;
        }
        while let Some(q) = self.queue.pop_front() {
            if now.saturating_since(q.enqueued) > self.sc.relay_max_age {
                self.dropped += 1;
                continue;
            }
            let req_id = self.next_req;
            self.next_req += 1;
            let cw = self.sc.rsu_cw_for(self.density.count(now));
            let backoff_slots = self.rng.random_range(0..=cw);
            self.out.push_back(Uplink::Tx(TxRequest {
                req_id,
                frame: q.frame,
                tx_power_dbm: self.power_dbm,
                aifs: self.sc.aifs,
                backoff_slots,
                cw,
                payload: q.bytes,
                sps: None,
            }));
            // A DENM is never a duplicate of a relay: its key matches none.
            let key = if q.frame.kind == FrameKind::Denm {
                (NodeId::MAX, q.frame.msg_id)
            } else {
                (q.frame.origin, q.frame.msg_id)
            };
            self.pending = Some((req_id, key));
            return;
        }
    }
}

impl NodeMachine for Rsu {
    fn id(&self) -> NodeId {
        self.id
    }

    fn start(&mut self, now: SimTime) {
        self.out.push_back(Uplink::Kinematics(self.kin));
        self.next_state = now;
        self.next_prune = now + SimDuration::from_millis(1000);
        if self.sc.mech.power_game {
            self.next_power_update = Some(now + self.sc.power_interval);
        }
    }

    fn handle_downlink(&mut self, d: &Downlink) {
        match *d {
            Downlink::TxStarted { req_id, .. } => {
                if self.pending.is_some_and(|(r, _)| r == req_id) {
                    self.pending = None;
                    self.cancel_pending = false;
                    self.on_air = Some(req_id);
                }
            }
            Downlink::TxEnded { req_id, .. } => {
                if self.on_air == Some(req_id) {
                    self.on_air = None;
                }
            }
            // RSUs run no DCC policy and no SPS (the channel sends them neither).
            Downlink::Cbr { .. } | Downlink::Sensed(_) => {}
            Downlink::Rx(ref rx) => {
                self.density.observe(rx.frame.sender, rx.t);
                if let Some(fwd) = self.denm.as_mut().and_then(|a| a.on_rx(&self.sc, rx, self.kin.x_m, self.kin.y_m)) {
                    self.denm_out.push(fwd);
                }
                if !self.sc.mech.rsu_relaying {
                    return;
                }
                let f = rx.frame;
                let key = (f.origin, f.msg_id);
                match f.kind {
                    FrameKind::Beacon => {
                        let relay = match self.seen.get_mut(&key) {
                            None => {
                                self.seen.insert(key, (f.gen_time, f.attempt));
                                true
                            }
                            Some((_, covered)) => {
                                // A retransmission means the origin missed every relay so
                                // far: relay it again, unless a relay is still to come.
                                let again = self.sc.reack_duplicates && f.attempt > *covered;
                                *covered = (*covered).max(f.attempt);
                                again && !self.relay_waiting(key)
                            }
                        };
                        if relay {
                            if self.queue.len() >= self.sc.relay_capacity {
                                self.queue.pop_front();
                                self.dropped += 1;
                            }
                            let frame = Frame { sender: self.id, kind: FrameKind::Relay, ..f };
                            self.queue.push_back(QueuedRelay { frame, bytes: rx.payload.clone(), enqueued: rx.t });
                        }
                    }
                    FrameKind::Payload | FrameKind::Denm => {}
                    FrameKind::Relay => {
                        let e = self.seen.entry(key).or_insert((f.gen_time, f.attempt));
                        e.1 = e.1.max(f.attempt);
                        if self.sc.suppress_duplicates {
                            let before = self.queue.len();
                            self.queue.retain(|q| {
                                q.frame.kind != FrameKind::Relay || (q.frame.origin, q.frame.msg_id) != key
                            });
                            self.dropped += (before - self.queue.len()) as u32;
                            if self.pending.is_some_and(|(_, k)| k == key) {
                                self.cancel_pending = true;
                            }
                        }
                    }
                }
            }
        }
    }

    fn handle_step(&mut self, now: SimTime) {
        if std::mem::take(&mut self.cancel_pending) {
            if let Some((req_id, _)) = self.pending.take() {
                self.out.push_back(Uplink::CancelTx { req_id });
                self.dropped += 1;
            }
        }
        self.queue_denms(now);
        loop {
            if self.next_power_update.is_some_and(|t| t <= now) {
                self.power_dbm = self.sc.power_game.choose(self.queue_len(), self.power_dbm);
                self.next_power_update = Some(now + self.sc.power_interval);
            } else if self.next_state <= now {
                let n_est = self.density.count(now);
                self.out.push_back(Uplink::State(NodeState {
                    t: now,
                    n_est,
                    cw: self.sc.rsu_cw_for(n_est),
                    beacon_rate_hz: 0.0,
                    tx_power_dbm: self.power_dbm,
                    queue_len: self.queue_len() as u32,
                    dropped: self.dropped,
                }));
                self.next_state = now + self.sc.state_interval;
            } else if self.next_prune <= now {
                // Forget beacons too old to be relayed or matter for suppression.
                let horizon = self.sc.relay_max_age + self.sc.deadline + SimDuration::from_millis(1000);
                self.seen.retain(|_, (g, _)| now.saturating_since(*g) <= horizon);
                self.next_prune = now + SimDuration::from_millis(1000);
            } else {
                break;
            }
        }
        self.try_submit(now);
    }

    fn poll_uplink(&mut self) -> Option<Uplink> {
        self.out.pop_front()
    }

    fn ready(&self) -> Ready {
        let mut passive = self.next_state.min(self.next_prune);
        if let Some(t) = self.next_power_update {
            passive = passive.min(t);
        }
        let reactive = if !self.sc.mech.rsu_relaying {
            Reactivity::None
        } else if self.pending.is_some() || self.on_air.is_some() {
            // Receptions only queue; another RSU's relay may cancel the pending one.
            if self.sc.suppress_duplicates {
                Reactivity::RelaysOnly
            } else {
                Reactivity::None
            }
        } else {
            // Idle: a new beacon makes it relay; another RSU's relay only marks it seen.
            Reactivity::BeaconsOnly
        };
        // With an empty queue the end of a relay changes nothing, unless beacons arrived
        // meanwhile (they were batched while it was busy): then it must relay them.
        let on_tx_end = if self.queue.is_empty() { TxEndReaction::StepIfDeliveries } else { TxEndReaction::Step };
        let reactive_after_tx_end = if self.sc.mech.rsu_relaying { Reactivity::BeaconsOnly } else { Reactivity::None };
        // With events: DENMs to forward need an answer at once, and an origination is
        // an active timer.
        let (reactive, reactive_after_tx_end, next_event) = match &self.denm {
            Some(a) => (reactive.with_denms(), reactive_after_tx_end.with_denms(), a.next_event()),
            None => (reactive, reactive_after_tx_end, None),
        };
        Ready { next_event, next_passive: Some(passive), reactive, on_tx_end, reactive_after_tx_end }
    }
}
