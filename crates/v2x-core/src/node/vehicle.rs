//! The vehicle: mobility (or an external pose source), beacon generation, its queue,
//! the density-aware contention window, backoff draws, implicit-ACK matching and
//! retransmissions, an external stack's payloads, LTE-V2X SPS, and its beacon-rate
//! policy.

use crate::config::{GameClock, RateChange, RatePolicyName};
use crate::mac::csma::{doubled_cw, DensityEstimator};
use crate::mac::sps::SpsMac;
use crate::mobility::{Kinematics, Manhattan};
use crate::node::cam::{CamGenerator, CamMotion};
use crate::node::denm::{DenmAgent, Here};
use crate::policy::dcc::{Limeric, ReactiveDcc};
use crate::policy::RatePolicy;
use crate::protocol::{
    Downlink, ExternalInput, Frame, FrameKind, NodeId, NodeMachine, NodeState, Payload, Reactivity, Ready, SpsGrant,
    TxEndReaction, TxRequest, Uplink,
};
use crate::rng::{node_rng, Stream};
use crate::scenario::Scenario;
use crate::time::{SimDuration, SimTime};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use std::collections::VecDeque;
use std::sync::Arc;

mod presence;

/// Where a vehicle's motion comes from.
#[derive(Debug, Clone)]
enum Motion {
    Manhattan(Box<Manhattan>),
    Static,
    /// A ROS 2 stack's poses, applied as [`ExternalInput::Pose`] at poll instants.
    External {
        /// The next poll instant (inputs take effect at multiples of the interval).
        next_poll: SimTime,
        /// Whether a pose has been applied yet.
        posed: bool,
    },
    /// A trace's samples (`vehicles.mobility = "sumo-trace"`): dormant before its first
    /// instant, gone after its last.
    Trace(Box<presence::TraceMotion>),
}

/// The payload frame a vehicle has handed to the channel.
#[derive(Debug, Clone)]
struct PayloadTx {
    req_id: u64,
    frame: Frame,
    data: Payload,
    on_air: bool,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    /// Handed to the channel, not on air yet.
    Pending,
    /// On air.
    OnAir,
    /// Sent; waiting for an implicit ACK until the deadline.
    AwaitAck(SimTime),
}

/// The beacon a vehicle is currently trying to deliver.
#[derive(Debug, Clone)]
struct Service {
    frame: Frame,
    /// The CAM's bytes (None for the paper's fixed beacon).
    bytes: Option<Payload>,
    cw: u32,
    req_id: u64,
    phase: Phase,
    acked: bool,
}

/// A vehicle: mobility, beacon generation, queue, adaptive CW, implicit ACKs,
/// retransmissions and the beacon-rate game.
#[derive(Debug)]
pub struct Vehicle {
    id: NodeId,
    sc: Arc<Scenario>,
    motion: Motion,
    kin: Kinematics,
    rng: ChaCha8Rng,
    density: DensityEstimator,
    policy: RatePolicy,
    rate_hz: f64,
    next_gen: SimTime,
    last_gen: Option<SimTime>,
    next_msg: u32,
    next_rate_update: Option<SimTime>,
    next_state: SimTime,
    service: Option<Service>,
    queued: Option<(Frame, Option<Payload>)>,
    next_req: u64,
    dropped: u32,
    out: VecDeque<Uplink>,
    /// Payloads of an external vehicle waiting for the MAC (bounded).
    payloads: VecDeque<(Frame, Payload)>,
    payload_tx: Option<PayloadTx>,
    next_payload: u32,
    /// A retransmission whose timer fired while a payload was on air.
    retx_due: bool,
    /// LTE-V2X SPS (with `mac.kind = "cv2x-sps"`): the UE's scheduling state.
    sps: Option<Box<SpsMac>>,
    /// The SPS request not on air yet, and its grant.
    sps_pending: Option<(u64, SpsGrant)>,
    /// CAM beacons (`beacons.format = "cam"`): the generation rules' state and the
    /// heading last seen in motion (a standing vehicle keeps it).
    cam: Option<Box<(CamGenerator, f64)>>,
    /// DENM origination and forwarding (a scenario with events).
    denm: Option<Box<DenmAgent>>,
    /// DENMs decoded this instant to forward (queued at the step).
    denm_out: Vec<(Frame, Payload)>,
}

/// The rate policy of the scenario's vehicles.
fn rate_policy(sc: &Scenario) -> RatePolicy {
    let d = &sc.dcc;
    match sc.rate_policy {
        RatePolicyName::Game => RatePolicy::Game(sc.rate_game.clone()),
        RatePolicyName::Fixed => RatePolicy::Fixed,
        RatePolicyName::DccReactive => {
            RatePolicy::Reactive(Box::new(ReactiveDcc::new(&d.reactive, d.min_rate_hz, d.max_rate_hz)))
        }
        RatePolicyName::DccAdaptive => {
            RatePolicy::Adaptive(Box::new(Limeric::new(&d.adaptive, sc.phy.airtime, d.min_rate_hz, d.max_rate_hz)))
        }
    }
}

/// The rate a policy starts at [Hz].
fn initial_rate_hz(p: &RatePolicy, sc: &Scenario) -> f64 {
    match p {
        RatePolicy::Game(_) | RatePolicy::Fixed => sc.initial_rate_hz,
        RatePolicy::Reactive(r) => r.rate_hz(),
        RatePolicy::Adaptive(l) => l.rate_hz(),
    }
}

/// The interval between a policy's updates and where each update puts the next beacon.
fn rate_clock(p: &RatePolicy, sc: &Scenario) -> Option<(SimDuration, RateChange)> {
    match p {
        RatePolicy::Game(_) => Some((sc.rate_interval, sc.on_rate_change)),
        RatePolicy::Fixed => None,
        RatePolicy::Reactive(_) => Some((sc.dcc_cbr_interval, sc.dcc_on_rate_change)),
        RatePolicy::Adaptive(_) => Some((sc.dcc_adaptive_interval, sc.dcc_on_rate_change)),
    }
}

fn interval(rate_hz: f64) -> SimDuration {
    SimDuration::from_secs_f64(1.0 / rate_hz)
}

impl Vehicle {
    /// Vehicle `id` of the scenario, placed by its own mobility stream.
    pub fn new(id: NodeId, sc: Arc<Scenario>) -> Vehicle {
        let (motion, kin) = match &sc.static_positions {
            _ if sc.is_external(id) => (
                Motion::External { next_poll: SimTime::ZERO + sc.external.poll, posed: false },
                Kinematics::fixed(0.0, 0.0),
            ),
            _ if sc.is_trace_vehicle(id) => {
                (Motion::Trace(Box::new(presence::TraceMotion::new(&sc, id))), Kinematics::fixed(0.0, 0.0))
            }
            Some(ps) => {
                let (x, y) = ps[id as usize];
                (Motion::Static, Kinematics::fixed(x, y))
            }
            None => {
                let m = Manhattan::place(&sc.manhattan, node_rng(sc.seed, Stream::Mobility, id));
                let k = m.kinematics();
                (Motion::Manhattan(Box::new(m)), k)
            }
        };
        let policy = rate_policy(&sc);
        let rate_hz = initial_rate_hz(&policy, &sc);
        Vehicle {
            id,
            motion,
            kin,
            rng: node_rng(sc.seed, Stream::Mac, id),
            density: DensityEstimator::new(sc.n_est_window, sc.nodes() as usize),
            policy,
            rate_hz,
            next_gen: SimTime::ZERO,
            last_gen: None,
            next_msg: 0,
            next_rate_update: None,
            next_state: SimTime::ZERO,
            service: None,
            queued: None,
            next_req: 0,
            dropped: 0,
            out: VecDeque::new(),
            payloads: VecDeque::new(),
            payload_tx: None,
            next_payload: 0,
            retx_due: false,
            sps: sc.sps.as_ref().map(|c| Box::new(SpsMac::new(c, sc.beacon_bytes, rate_hz))),
            sps_pending: None,
            cam: sc.cam.as_ref().map(|r| Box::new((CamGenerator::new(r), kin.heading_rad()))),
            denm: DenmAgent::new(id, &sc).map(Box::new),
            denm_out: Vec::new(),
            sc,
        }
    }

    /// Apply an input of the vehicle's stack at `now` (an external vehicle's poll
    /// instant, or t = 0 before `start`): a pose becomes its kinematics, a payload is
    /// queued for the MAC (dropped and counted when the queue is full). Ignored by an
    /// emulated vehicle.
    pub fn apply_input(&mut self, now: SimTime, input: ExternalInput) {
        let Motion::External { posed, .. } = &mut self.motion else { return };
        match &input {
            &ExternalInput::Pose { x_m, y_m, vx_mps, vy_mps } => {
                *posed = true;
                self.kin = Kinematics { t: now, x_m, y_m, vx_mps, vy_mps };
                self.out.push_back(Uplink::Input { input, dropped: false });
                self.out.push_back(Uplink::Kinematics(self.kin));
            }
            ExternalInput::Refused { .. } => self.out.push_back(Uplink::Input { input, dropped: false }),
            ExternalInput::Payload { data, air_bytes } => {
                let full = self.payloads.len() >= self.sc.external.max_queued_payloads;
                self.out.push_back(Uplink::Input { input: input.clone(), dropped: full });
                if full {
                    self.dropped += 1;
                    return;
                }
                let (x_m, y_m) = self.kin.position_at(now);
                let frame = Frame {
                    sender: self.id,
                    kind: FrameKind::Payload,
                    origin: self.id,
                    msg_id: self.next_payload,
                    gen_time: now,
                    attempt: 0,
                    air_bytes: *air_bytes,
                    x_m,
                    y_m,
                    speed_mps: self.speed_mps(),
                    heading_rad: self.heading_rad(),
                };
                self.next_payload += 1;
                self.payloads.push_back((frame, data.clone()));
                self.try_send_payload(now);
            }
        }
    }

    /// Whether this vehicle is driven from outside.
    pub fn is_external(&self) -> bool {
        matches!(self.motion, Motion::External { .. })
    }

    /// Whether `t` is a poll instant of an external vehicle: its inputs of that instant
    /// are applied (with [`Vehicle::apply_input`]) before its step.
    pub fn poll_due(&self, t: SimTime) -> bool {
        matches!(self.motion, Motion::External { next_poll, .. } if next_poll <= t)
    }

    /// Hand the next payload to the channel if the radio is free of beacons.
    fn try_send_payload(&mut self, now: SimTime) {
        let beacon_busy = matches!(self.service, Some(Service { phase: Phase::Pending | Phase::OnAir, .. }));
        if self.payload_tx.is_some() || beacon_busy || self.queued.is_some() || self.retx_due {
            return;
        }
        let Some((frame, data)) = self.payloads.pop_front() else { return };
        let cw = self.sc.cw.cw_min(self.density.count(now));
        let req_id = self.next_req;
        self.next_req += 1;
        let backoff_slots = self.rng.random_range(0..=cw);
        self.out.push_back(Uplink::Tx(TxRequest {
            req_id,
            frame,
            tx_power_dbm: self.sc.vehicle_tx_power_dbm,
            aifs: self.sc.aifs,
            backoff_slots,
            cw,
            payload: Some(data.clone()),
            sps: None,
        }));
        self.payload_tx = Some(PayloadTx { req_id, frame, data, on_air: false });
    }

    /// A beacon takes the radio from a payload not on air yet: the payload goes back to
    /// the head of its queue (the beacon's request replaces it at the channel).
    fn yield_payload(&mut self) {
        if let Some(p) = self.payload_tx.take_if(|p| !p.on_air) {
            self.payloads.push_front((p.frame, p.data));
        }
    }

    /// Current kinematics.
    pub fn kinematics(&self) -> Kinematics {
        self.kin
    }

    /// Current beacon rate [Hz].
    pub fn rate_hz(&self) -> f64 {
        self.rate_hz
    }

    /// N_est at `t`.
    pub fn n_est(&self, t: SimTime) -> u32 {
        self.density.count(t)
    }

    fn submit(&mut self, frame: Frame, bytes: Option<Payload>, cw: u32) -> u64 {
        let req_id = self.next_req;
        self.next_req += 1;
        let backoff_slots = self.rng.random_range(0..=cw);
        self.out.push_back(Uplink::Tx(TxRequest {
            req_id,
            frame,
            tx_power_dbm: self.sc.vehicle_tx_power_dbm,
            aifs: self.sc.aifs,
            backoff_slots,
            cw,
            payload: bytes,
            sps: None,
        }));
        req_id
    }

    fn start_service(&mut self, frame: Frame, bytes: Option<Payload>, now: SimTime) {
        let cw = self.sc.cw.cw_min(self.density.count(now));
        let req_id = self.submit(frame, bytes.clone(), cw);
        self.service = Some(Service { frame, bytes, cw, req_id, phase: Phase::Pending, acked: false });
    }

    /// The CAM check at `now` (`beacons.format = "cam"`): generate if the rules say so;
    /// the next check comes T_CheckCamGen later whatever the rate policy does.
    fn cam_check(&mut self, now: SimTime) {
        let sc = Arc::clone(&self.sc);
        let Some(rules) = sc.cam.as_ref() else { return };
        let check = rules.check;
        let motion = self.cam_motion(now);
        let dcc = CamGenerator::dcc_interval(rules, self.rate_hz);
        let fire = self.cam.as_mut().and_then(|c| c.0.check(rules, now, &motion, dcc)).is_some();
        if fire {
            self.generate(now);
        }
        self.next_gen = now + check;
    }

    /// Where the vehicle is and which way it goes, for the CAM rules and its contents.
    fn cam_motion(&mut self, now: SimTime) -> CamMotion {
        let (x_m, y_m) = self.kin.position_at(now);
        let speed_mps = self.speed_mps();
        let moving_heading = self.heading_rad();
        let heading_rad = match self.cam.as_mut() {
            // A standing vehicle keeps the heading it last moved in.
            Some(c) if speed_mps < 1e-3 => c.1,
            Some(c) => {
                c.1 = moving_heading;
                c.1
            }
            None => self.heading_rad(),
        };
        CamMotion { x_m, y_m, speed_mps, heading_rad }
    }

    /// The CAM of a beacon generated at `now`: its GeoNetworking packet (what follows
    /// LLC/SNAP on air).
    fn encode_cam(&mut self, now: SimTime) -> Payload {
        let motion = self.cam_motion(now);
        let sc = Arc::clone(&self.sc);
        let (rules, geo) = (sc.cam.as_ref().expect("CAM rules with CAM beacons"), sc.geo);
        let lf = self.cam.as_mut().and_then(|c| c.0.generated(rules, now, &motion));
        // Straight segments between instantaneous turns: curvature and yaw rate 0; an
        // external stack's are not known.
        let known = (!self.is_external()).then_some(0.0);
        let ms = |t: SimTime| t.as_nanos() / 1_000_000;
        let f = v2x_etsi::cam::CamFields {
            station_id: self.id,
            rsu: false,
            t_ms: ms(now),
            x_m: motion.x_m,
            y_m: motion.y_m,
            speed_mps: motion.speed_mps,
            heading_deg: v2x_etsi::geo::heading_from_north_deg(motion.heading_rad),
            backward: false,
            length_m: rules.vehicle_length_m,
            width_m: rules.vehicle_width_m,
            curvature_per_m: known,
            yaw_rate_dps: known,
            low_frequency: lf.map(|h| {
                h.into_iter().map(|(x_m, y_m, t)| v2x_etsi::cam::PathPoint { x_m, y_m, t_ms: ms(t) }).collect()
            }),
        };
        // Every field is clamped to its ASN.1 range before encoding.
        v2x_etsi::cam::cam_packet(&geo, &f).expect("a CAM within its ranges encodes").into()
    }

    fn generate(&mut self, now: SimTime) {
        let msg_id = self.next_msg;
        self.next_msg += 1;
        let (x_m, y_m) = self.kin.position_at(now);
        let bytes = self.sc.cam.is_some().then(|| self.encode_cam(now));
        let air_bytes = match &bytes {
            Some(b) => b.len() as u32 + v2x_etsi::air::MAC_OVERHEAD_BYTES,
            None => self.sc.beacon_bytes,
        };
        let frame = Frame {
            sender: self.id,
            kind: FrameKind::Beacon,
            origin: self.id,
            msg_id,
            gen_time: now,
            attempt: 0,
            air_bytes,
            x_m,
            y_m,
            speed_mps: self.speed_mps(),
            heading_rad: self.heading_rad(),
        };
        self.out.push_back(Uplink::Generated { msg_id, gen_time: now });
        self.last_gen = Some(now);
        if self.sc.cam.is_none() {
            self.next_gen = now + interval(self.rate_hz);
        }
        if let Some(sps) = self.sps.as_mut() {
            // A beacon not on air yet is superseded in its own subframe; otherwise the
            // next reserved one (after a keep-or-reselect draw, or a new selection).
            let grant = match self.sps_pending {
                Some((_, g)) => {
                    self.dropped += 1;
                    g
                }
                None => sps.grant(now, &mut self.rng),
            };
            let req_id = self.next_req;
            self.next_req += 1;
            self.out.push_back(Uplink::Tx(TxRequest {
                req_id,
                frame,
                tx_power_dbm: self.sc.vehicle_tx_power_dbm,
                aifs: SimDuration::ZERO,
                backoff_slots: 0,
                cw: 0,
                payload: None,
                sps: Some(grant),
            }));
            self.sps_pending = Some((req_id, grant));
            return;
        }
        if self.payload_tx.as_ref().is_some_and(|p| p.on_air) {
            // The radio is sending a payload: the beacon goes right after it.
            if self.queued.replace((frame, bytes)).is_some() {
                self.dropped += 1;
            }
            return;
        }
        self.yield_payload();
        match self.service.as_ref().map(|s| s.phase) {
            None | Some(Phase::AwaitAck(_)) => self.start_service(frame, bytes, now),
            // Supersede: the new request replaces the one still waiting for the medium.
            Some(Phase::Pending) => {
                self.dropped += 1;
                self.start_service(frame, bytes, now);
            }
            Some(Phase::OnAir) => {
                if self.queued.replace((frame, bytes)).is_some() {
                    self.dropped += 1;
                }
            }
        }
    }

    fn on_tx_ended(&mut self, now: SimTime) {
        if let Some((frame, bytes)) = self.queued.take() {
            self.start_service(frame, bytes, now);
            return;
        }
        let Some(s) = self.service.as_mut() else { return };
        if !s.acked && u32::from(s.frame.attempt) < self.sc.max_retransmissions {
            s.phase = Phase::AwaitAck(now + self.sc.ack_timeout);
        } else {
            self.service = None;
        }
        self.try_send_payload(now);
    }

    /// A payload frame ended: a beacon or a retransmission that waited goes next, else
    /// the next payload.
    fn on_payload_ended(&mut self, now: SimTime) {
        self.payload_tx = None;
        if let Some((frame, bytes)) = self.queued.take() {
            self.start_service(frame, bytes, now);
        } else if std::mem::take(&mut self.retx_due) {
            if let Some(s) = self.service.as_mut() {
                s.phase = Phase::AwaitAck(now);
            }
            self.on_ack_timeout(now);
        } else {
            self.try_send_payload(now);
        }
    }

    fn on_ack_timeout(&mut self, _now: SimTime) {
        let Some(s) = self.service.clone() else { return };
        if s.acked {
            self.service = None;
            return;
        }
        if self.payload_tx.as_ref().is_some_and(|p| p.on_air) {
            // Retransmit right after the payload on air (see `on_payload_ended`).
            self.retx_due = true;
            self.service = Some(Service { phase: Phase::AwaitAck(SimTime::MAX), ..s });
            return;
        }
        self.yield_payload();
        let mut frame = s.frame;
        frame.attempt += 1;
        let cw = doubled_cw(s.cw, self.sc.cw.cw_max);
        let req_id = self.submit(frame, s.bytes.clone(), cw);
        self.service = Some(Service { frame, bytes: s.bytes, cw, req_id, phase: Phase::Pending, acked: false });
    }

    fn state(&self, now: SimTime) -> NodeState {
        let n_est = self.density.count(now);
        let pending = u32::from(matches!(self.service, Some(Service { phase: Phase::Pending, .. })))
            + u32::from(self.sps_pending.is_some());
        // The window of the beacon in service (doubled for a retransmission), else the
        // one a new beacon would use.
        let cw = match self.service {
            Some(Service { cw, phase: Phase::Pending | Phase::OnAir, .. }) => cw,
            Some(Service { cw, phase: Phase::AwaitAck(_), .. }) => doubled_cw(cw, self.sc.cw.cw_max),
            None if self.sps.is_some() => 0,
            None => self.sc.cw.cw_min(n_est),
        };
        NodeState {
            t: now,
            n_est,
            cw,
            beacon_rate_hz: self.rate_hz,
            tx_power_dbm: self.sc.vehicle_tx_power_dbm,
            queue_len: pending
                + u32::from(self.queued.is_some())
                + self.payloads.len() as u32
                + u32::from(self.payload_tx.is_some()),
            dropped: self.dropped,
        }
    }

    fn ack_deadline(&self) -> Option<SimTime> {
        match self.service {
            Some(Service { phase: Phase::AwaitAck(d), .. }) => Some(d),
            _ => None,
        }
    }

    fn motion_event(&self) -> Option<SimTime> {
        match &self.motion {
            Motion::Manhattan(m) => Some(m.next_event()),
            Motion::Static => None,
            Motion::External { next_poll, .. } => Some(*next_poll),
            Motion::Trace(m) => m.next_event(),
        }
    }
}

impl NodeMachine for Vehicle {
    fn id(&self) -> NodeId {
        self.id
    }

    fn start(&mut self, now: SimTime) {
        if !self.trace_start(now) {
            self.begin(now);
        }
    }

    fn handle_downlink(&mut self, d: &Downlink) {
        if self.is_gone() || self.trace_dormant_at(d.time()) {
            return;
        }
        self.on_downlink(d);
    }

    fn handle_step(&mut self, now: SimTime) {
        if self.is_gone() {
            return;
        }
        if self.trace_dormant_at(now) {
            self.trace_poll(now);
            return;
        }
        self.step(now);
        if self.trace_leave_due(now) {
            self.trace_leave(now);
        }
    }

    fn poll_uplink(&mut self) -> Option<Uplink> {
        self.out.pop_front()
    }

    fn ready(&self) -> Ready {
        match self.presence_ready() {
            Some(r) => r,
            None => self.active_ready(),
        }
    }
}

impl Vehicle {
    /// Start the vehicle's life at `now`: at time zero, or when a trace vehicle enters.
    fn begin(&mut self, now: SimTime) {
        if !self.is_external() {
            // An external vehicle reported its first pose when it was applied.
            self.out.push_back(Uplink::Kinematics(self.kin));
        }
        // The first beacon (with CAMs: the first check) at a uniform phase.
        let period = self.sc.cam.as_ref().map_or_else(|| interval(self.rate_hz), |r| r.check);
        let offset = self.rng.random::<f64>() * period.as_secs_f64();
        self.next_gen = now + SimDuration::from_secs_f64(offset);
        // State samples on the grid of the state interval (a trace vehicle enters
        // between two samples).
        let every = self.sc.state_interval.as_nanos().max(1);
        self.next_state = SimTime(now.as_nanos().div_ceil(every) * every);
        self.next_rate_update = match (&self.policy, rate_clock(&self.policy, &self.sc)) {
            (RatePolicy::Game(_), Some((interval, _))) => Some(match self.sc.game_clock {
                // Games at phase + k·interval, k >= 1: the first has a full N_est window.
                GameClock::PerVehicle => {
                    let phase = self.rng.random::<f64>() * interval.as_secs_f64();
                    now + interval + SimDuration::from_secs_f64(phase)
                }
                GameClock::Aligned => now + interval,
            }),
            // DCC at the ends of the CBR windows (k·interval, k >= 1), after the
            // measurement of that instant.
            (_, Some((interval, _))) => Some(now + interval),
            (_, None) => None,
        };
    }

    fn on_downlink(&mut self, d: &Downlink) {
        match *d {
            Downlink::TxStarted { req_id, t } => {
                if let Some(s) = self.service.as_mut().filter(|s| s.req_id == req_id) {
                    s.phase = Phase::OnAir;
                }
                if self.sps_pending.is_some_and(|(r, _)| r == req_id) {
                    self.sps_pending = None;
                    if let Some(sps) = self.sps.as_mut() {
                        sps.on_own_tx(t.as_nanos() / crate::mac::sps::SUBFRAME.as_nanos());
                    }
                }
                if let Some(p) = self.payload_tx.as_mut().filter(|p| p.req_id == req_id) {
                    p.on_air = true;
                }
            }
            Downlink::TxEnded { req_id, t } => {
                if self.service.as_ref().is_some_and(|s| s.req_id == req_id) {
                    // Acts on the end's own instant, so a late delivery acts the same.
                    self.on_tx_ended(t);
                } else if self.payload_tx.as_ref().is_some_and(|p| p.req_id == req_id) {
                    self.on_payload_ended(t);
                }
            }
            Downlink::Cbr { cbr, .. } => self.policy.observe_cbr(cbr),
            Downlink::Sensed(ref s) => {
                if let Some(sps) = self.sps.as_mut() {
                    sps.observe(s);
                }
            }
            Downlink::Rx(ref rx) => {
                self.density.observe(rx.frame.sender, rx.t);
                if let Some(a) = self.denm.as_mut() {
                    let (x, y) = self.kin.position_at(rx.t);
                    if let Some(fwd) = a.on_rx(&self.sc, rx, x, y) {
                        self.denm_out.push(fwd);
                    }
                }
                let f = &rx.frame;
                if f.kind == FrameKind::Relay && f.origin == self.id {
                    if let Some(s) = self.service.as_mut().filter(|s| s.frame.msg_id == f.msg_id) {
                        s.acked = true;
                        if matches!(s.phase, Phase::AwaitAck(_)) {
                            self.service = None;
                        }
                    }
                }
            }
        }
    }

    fn step(&mut self, now: SimTime) {
        if !self.denm_out.is_empty() {
            // DENMs decoded this instant go out as soon as the radio is free.
            self.payloads.extend(std::mem::take(&mut self.denm_out));
            self.try_send_payload(now);
        }
        // Timers due now, in a fixed order on ties: motion, rate game, beacon, ACK,
        // DENM, state.
        loop {
            if self.motion_event().is_some_and(|t| t <= now) {
                match &mut self.motion {
                    Motion::Manhattan(m) => {
                        self.kin = m.advance(&self.sc.manhattan);
                        self.out.push_back(Uplink::Kinematics(self.kin));
                    }
                    // Inputs of this instant were applied before the step.
                    Motion::External { next_poll, .. } => *next_poll += self.sc.external.poll,
                    Motion::Static => {}
                    Motion::Trace(_) => self.trace_motion(now),
                }
            } else if self.next_rate_update.is_some_and(|t| t <= now) {
                let n = self.density.count(now);
                let old = self.rate_hz;
                let new = self.policy.update(n, old);
                let Some((every, rule)) = rate_clock(&self.policy, &self.sc) else { break };
                if new != old && self.sc.cam.is_some() {
                    // CAMs: the rate is T_GenCam_DCC, read at the next check.
                    self.rate_hz = new;
                } else if new != old {
                    self.rate_hz = new;
                    if let Some(sps) = self.sps.as_mut() {
                        // A new reservation interval: the next beacon reselects.
                        sps.set_rate(new);
                    }
                    match rule {
                        RateChange::Redraw => {
                            let u = self.rng.random::<f64>();
                            self.next_gen = now + SimDuration::from_secs_f64(u * interval(new).as_secs_f64());
                        }
                        RateChange::KeepPhase => {
                            if let Some(last) = self.last_gen {
                                self.next_gen = (last + interval(new)).max(now);
                            }
                        }
                        RateChange::Rescale => {
                            let left = self.next_gen.saturating_since(now).as_secs_f64();
                            self.next_gen = now + SimDuration::from_secs_f64(left * old / new);
                        }
                    }
                }
                self.next_rate_update = Some(now + every);
            } else if self.next_gen <= now {
                if self.sc.cam.is_some() {
                    self.cam_check(now);
                } else {
                    self.generate(now);
                }
            } else if self.ack_deadline().is_some_and(|t| t <= now) {
                self.on_ack_timeout(now);
            } else if self.denm.as_ref().and_then(|a| a.next_event()).is_some_and(|t| t <= now) {
                let (x_m, y_m) = self.kin.position_at(now);
                let here = Here { x_m, y_m, speed_mps: self.speed_mps(), heading_rad: self.heading_rad() };
                let sc = Arc::clone(&self.sc);
                if let Some(a) = self.denm.as_mut() {
                    self.payloads.extend(a.originate(&sc, now, here));
                }
                self.try_send_payload(now);
            } else if self.next_state <= now {
                let s = self.state(now);
                self.out.push_back(Uplink::State(s));
                self.next_state = now + self.sc.state_interval;
            } else {
                break;
            }
        }
    }

    fn active_ready(&self) -> Ready {
        let mut next = self.next_gen;
        let denm = self.denm.as_ref().and_then(|a| a.next_event());
        for t in [self.motion_event(), self.next_rate_update, self.ack_deadline(), denm].into_iter().flatten() {
            next = next.min(t);
        }
        let waiting =
            !self.payloads.is_empty() || self.retx_due || (self.payload_tx.is_some() && self.queued.is_some());
        let on_tx_end = match self.service {
            // After a payload, or when payloads wait, the node acts at the end itself.
            _ if waiting
                && (self.payload_tx.is_some()
                    || self.service.as_ref().is_some_and(|s| matches!(s.phase, Phase::Pending | Phase::OnAir))) =>
            {
                TxEndReaction::Step
            }
            _ if self.payload_tx.is_some() => TxEndReaction::Nothing,
            Some(Service { phase: Phase::Pending | Phase::OnAir, acked, frame, .. }) => {
                if self.queued.is_some() {
                    TxEndReaction::Step
                } else if !acked && u32::from(frame.attempt) < self.sc.max_retransmissions {
                    TxEndReaction::Timer { after: self.sc.ack_timeout, unless_relay_of: Some(frame.msg_id) }
                } else {
                    TxEndReaction::Nothing
                }
            }
            _ => TxEndReaction::Nothing,
        };
        Ready {
            next_event: Some(next),
            next_passive: Some(self.next_state),
            // With events, a DENM to forward needs an answer at once.
            reactive: if self.denm.is_some() { Reactivity::Denms } else { Reactivity::None },
            on_tx_end,
            reactive_after_tx_end: if self.denm.is_some() { Reactivity::Denms } else { Reactivity::None },
        }
    }
}
