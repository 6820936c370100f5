//! What both sides of the ROS 2 transport share: protocol topic names and depths, the
//! codes of the wire messages, node-id specs, and the translation between a node
//! machine's answer and its `Uplink`.

use ros2_client::Gid;
use v2x_core::protocol::{Downlink, NodeId, Reactivity, Ready, TxEndReaction, Uplink};
use v2x_core::scenario::Scenario;
use v2x_core::step::Answer;
use v2x_core::time::SimDuration;
use v2x_core::time::SimTime;
use v2x_msgs as msgs;

/// Node answers: `/v2x/uplink`.
pub const UPLINK: &str = "/v2x/uplink";
/// The scenario of each run: `/v2x/scenario` (reliable, transient local).
pub const SCENARIO: &str = "/v2x/scenario";
/// Refused announcements: `/v2x/membership`.
pub const MEMBERSHIP: &str = "/v2x/membership";
/// Liveness of every process of a run: `/v2x/heartbeat`.
pub const HEARTBEAT: &str = "/v2x/heartbeat";

/// A node's steps: `/v2x/<node>/downlink`.
pub fn downlink_topic(name: &str) -> String {
    format!("/v2x/{name}/downlink")
}

/// History depth of `/v2x/uplink`: at most one answer per node is outstanding, plus
/// room for stray messages from outside.
pub const UPLINK_DEPTH: usize = 256;
/// History depth of `/v2x/<node>/downlink`: at most one step per node is outstanding.
pub const DOWNLINK_DEPTH: usize = 4;
/// Wall time between two heartbeats of a process.
pub const HEARTBEAT_PERIOD: std::time::Duration = std::time::Duration::from_millis(200);

/// Kinds of `Downlink`.
pub mod kind {
    /// The first step, at t = 0.
    pub const START: u8 = 0;
    /// A step.
    pub const STEP: u8 = 1;
    /// The end of the run: run the passive timers up to it and answer.
    pub const END: u8 = 2;
}

/// Heartbeat roles.
pub mod role {
    /// The channel.
    pub const CHANNEL: u8 = 0;
    /// A node process.
    pub const NODES: u8 = 1;
}

/// Log the first few of a kind of dropped message, then every 1000th: a flood must
/// not turn into a flood of log lines.
pub fn noisy(count: u64) -> bool {
    count <= 5 || count % 1000 == 0
}

/// The participant (GUID prefix) a writer belongs to.
pub fn participant(gid: Gid) -> [u8; 12] {
    let mut p = [0u8; 12];
    p.copy_from_slice(&gid.as_bytes()[..12]);
    p
}

/// A writer's GID as hex, to name it in a message.
pub fn gid_hex(gid: &Gid) -> String {
    gid.as_bytes().iter().map(|b| format!("{b:02x}")).collect()
}

/// A fresh run id: 16 hex digits from the wall clock and the process id (a run id only
/// has to tell concurrent runs on one domain apart; it never reaches the results).
pub fn new_run_id() -> String {
    let nanos = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos() as u64);
    format!("{:016x}", v2x_core::rng::mix64(nanos ^ (u64::from(std::process::id()) << 40)))
}

/// Whether a run id is acceptable on the command line: 1 to 64 letters, digits, `-`, `_`.
pub fn valid_run_id(id: &str) -> bool {
    !id.is_empty() && id.len() <= 64 && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
}

/// The topic on which external vehicle `name` receives the ETSI messages it decoded, as
/// `udp_msgs/UdpPacket` (what `etsi_its_messages`' conversion node reads).
pub fn udp_rx_topic(name: &str) -> String {
    format!("/v2x/{name}/udp/rx")
}

/// The topic from which external vehicle `name`'s stack sends ETSI messages, as
/// `udp_msgs/UdpPacket`.
pub fn udp_tx_topic(name: &str) -> String {
    format!("/v2x/{name}/udp/tx")
}

/// A node's reactivity from its wire code.
pub fn reactivity(code: u8) -> Reactivity {
    match code {
        0 => Reactivity::None,
        1 => Reactivity::RelaysOnly,
        3 => Reactivity::BeaconsOnly,
        4 => Reactivity::Denms,
        5 => Reactivity::BeaconsAndDenms,
        6 => Reactivity::RelaysAndDenms,
        _ => Reactivity::Any,
    }
}

/// The wire code of a reactivity.
pub fn reactivity_code(r: Reactivity) -> u8 {
    match r {
        Reactivity::None => 0,
        Reactivity::RelaysOnly => 1,
        Reactivity::Any => 2,
        Reactivity::BeaconsOnly => 3,
        Reactivity::Denms => 4,
        Reactivity::BeaconsAndDenms => 5,
        Reactivity::RelaysAndDenms => 6,
    }
}

/// A node's hello: it is up and listening for its steps.
pub fn hello(run_id: &str, id: NodeId) -> msgs::Uplink {
    msgs::Uplink {
        run_id: run_id.to_string(),
        node: id,
        seq: 0,
        kind: 0,
        stamp: msgs::Time::default(),
        has_next_event: false,
        next_event: msgs::Time::default(),
        reactivity: 0,
        on_tx_end: 0,
        on_tx_end_timer_ns: 0,
        reactivity_after_tx_end: 0,
        timer_unless_relayed: false,
        timer_msg_id: 0,
        forged_downlinks: 0,
        anomalies: 0,
        inputs: vec![],
        kinematics: vec![],
        cancel_tx: vec![],
        tx: vec![],
        generated: vec![],
        states: vec![],
        auth: vec![],
    }
}

/// The answer of node `id` to step `seq` at `t`: its uplinks (already in canonical
/// order) and its `Ready`. State samples also come back, for `/v2x/<node>/state`.
pub fn answer(
    run_id: &str,
    id: NodeId,
    seq: u64,
    t: SimTime,
    ups: Vec<Uplink>,
    ready: Ready,
    kin: &mut Option<v2x_core::mobility::Kinematics>,
) -> (msgs::Uplink, Vec<msgs::NodeState>) {
    let mut a = hello(run_id, id);
    a.seq = seq;
    a.kind = 1;
    a.stamp = t.into();
    a.has_next_event = ready.next_event.is_some();
    a.next_event = ready.next_event.unwrap_or(SimTime::ZERO).into();
    a.reactivity = reactivity_code(ready.reactive);
    a.on_tx_end = match ready.on_tx_end {
        TxEndReaction::Step => 0,
        TxEndReaction::Timer { .. } => 1,
        TxEndReaction::Nothing => 2,
        TxEndReaction::StepIfDeliveries => 3,
    };
    a.reactivity_after_tx_end = reactivity_code(ready.reactive_after_tx_end);
    if let TxEndReaction::Timer { after, unless_relay_of } = ready.on_tx_end {
        a.on_tx_end_timer_ns = after.as_nanos();
        a.timer_unless_relayed = unless_relay_of.is_some();
        a.timer_msg_id = unless_relay_of.unwrap_or(0);
    }
    let mut states = Vec::new();
    // The motion before this answer: a state sample taken before a turn reported in
    // the same answer is placed on the segment it was taken on.
    let before = *kin;
    for u in ups {
        match u {
            Uplink::Input { input, dropped } => a.inputs.push(msgs::ExternalInput::from_proto(&input, dropped)),
            Uplink::Kinematics(k) => {
                *kin = Some(k);
                a.kinematics.push(msgs::Kinematics::from_proto(&k));
            }
            Uplink::CancelTx { req_id } => a.cancel_tx.push(req_id),
            Uplink::Tx(r) => a.tx.push(msgs::TxRequest::from_proto(&r)),
            Uplink::Generated { msg_id, gen_time } => {
                a.generated.push(msgs::Generated { msg_id, gen_time: gen_time.into() });
            }
            Uplink::State(s) => {
                let seg = match (*kin, before) {
                    (Some(cur), Some(prev)) => Some(v2x_core::stream::segment_at(&cur, &prev, s.t)),
                    (cur, _) => cur,
                };
                let m = msgs::NodeState::from_proto(id, &s, seg.as_ref());
                states.push(m.clone());
                a.states.push(m);
            }
        }
    }
    (a, states)
}

/// The step message of node `id`: its `seq`, kind and instant, and the deliveries it is
/// owed, each with its delivery index (`first` for the first, then on without gaps).
pub fn step_message(
    run_id: &str,
    id: NodeId,
    seq: u64,
    kind: u8,
    t: SimTime,
    first: u64,
    deliveries: &[Downlink],
) -> msgs::Downlink {
    let mut m = msgs::Downlink {
        run_id: run_id.to_string(),
        node: id,
        seq,
        kind,
        stamp: t.into(),
        tx_events: Vec::new(),
        rx: Vec::new(),
        cbr: Vec::new(),
        sensed: Vec::new(),
        auth: Vec::new(),
    };
    for (index, d) in (first..).zip(deliveries) {
        match d {
            Downlink::TxStarted { req_id, t } => {
                m.tx_events.push(msgs::TxEvent { index, stamp: (*t).into(), req_id: *req_id, event: 0 });
            }
            Downlink::TxEnded { req_id, t } => {
                m.tx_events.push(msgs::TxEvent { index, stamp: (*t).into(), req_id: *req_id, event: 1 });
            }
            Downlink::Rx(r) => m.rx.push(msgs::RxFrame::from_proto(index, id, r)),
            Downlink::Cbr { t, cbr } => m.cbr.push(msgs::CbrSample { index, stamp: (*t).into(), cbr: *cbr }),
            Downlink::Sensed(x) => m.sensed.push(msgs::SensedTx {
                index,
                stamp: x.t.into(),
                sender: x.sender,
                grant: (&x.grant).into(),
                rx_power_dbm: x.rx_power_dbm,
                sci_decoded: x.sci_decoded,
            }),
        }
    }
    m
}

/// The delivery indices a step message carries, sorted.
pub fn delivery_indices(d: &msgs::Downlink) -> Vec<u64> {
    let mut idx: Vec<u64> = d
        .tx_events
        .iter()
        .map(|e| e.index)
        .chain(d.rx.iter().map(|r| r.index))
        .chain(d.cbr.iter().map(|c| c.index))
        .chain(d.sensed.iter().map(|c| c.index))
        .collect();
    idx.sort_unstable();
    idx
}

/// The deliveries of a step message in delivery order, every item checked: an item
/// that does not make a valid downlink is dropped and reported to `dropped`.
pub fn deliveries(d: &msgs::Downlink, mut dropped: impl FnMut(String)) -> Vec<Downlink> {
    let mut items: std::collections::BTreeMap<u64, Downlink> = std::collections::BTreeMap::new();
    for e in &d.tx_events {
        let Ok(et) = e.stamp.to_sim("v2x_msgs/TxEvent", "stamp") else { continue };
        let dl = if e.event == 0 {
            Downlink::TxStarted { req_id: e.req_id, t: et }
        } else {
            Downlink::TxEnded { req_id: e.req_id, t: et }
        };
        items.insert(e.index, dl);
    }
    for c in &d.cbr {
        match c.stamp.to_sim("v2x_msgs/CbrSample", "stamp") {
            Ok(ct) if c.cbr.is_finite() && (0.0..=1.0).contains(&c.cbr) => {
                items.insert(c.index, Downlink::Cbr { t: ct, cbr: c.cbr });
            }
            _ => dropped(format!("CBR sample dropped: cbr = {} (allowed [0, 1])", c.cbr)),
        }
    }
    for x in &d.sensed {
        match x.to_proto() {
            Ok(s) => {
                items.insert(x.index, Downlink::Sensed(s));
            }
            Err(e) => dropped(format!("sensing report dropped: {e}")),
        }
    }
    for r in &d.rx {
        match r.to_proto() {
            Ok(info) => {
                items.insert(r.index, Downlink::Rx(info));
            }
            Err(e) => dropped(format!("delivery dropped: {e}")),
        }
    }
    items.into_values().collect()
}

/// A node's answer from its `Uplink`: its `Ready` and its uplinks in canonical order.
/// Items that do not make valid uplinks are left out and returned apart (messages from
/// DDS are untrusted).
pub fn answer_of(a: &msgs::Uplink) -> (Answer, Vec<msgs::Malformed>) {
    let next_event = if a.has_next_event { a.next_event.to_sim("v2x_msgs/Uplink", "next_event").ok() } else { None };
    let on_tx_end = match a.on_tx_end {
        1 => TxEndReaction::Timer {
            after: SimDuration(a.on_tx_end_timer_ns),
            unless_relay_of: a.timer_unless_relayed.then_some(a.timer_msg_id),
        },
        2 => TxEndReaction::Nothing,
        3 => TxEndReaction::StepIfDeliveries,
        _ => TxEndReaction::Step,
    };
    let ready = Ready {
        next_event,
        // Passive timers are the node's own: the channel never wakes a node for them.
        next_passive: None,
        reactive: reactivity(a.reactivity),
        on_tx_end,
        reactive_after_tx_end: reactivity(a.reactivity_after_tx_end),
    };
    let mut items: Vec<Result<Uplink, msgs::Malformed>> = Vec::new();
    items.extend(a.inputs.iter().map(|i| i.to_proto().map(|(input, dropped)| Uplink::Input { input, dropped })));
    items.extend(a.kinematics.iter().map(|k| k.to_proto().map(Uplink::Kinematics)));
    items.extend(a.cancel_tx.iter().map(|&r| Ok(Uplink::CancelTx { req_id: r })));
    items.extend(a.tx.iter().map(|r| r.to_proto().map(Uplink::Tx)));
    items.extend(a.generated.iter().map(|g| {
        g.gen_time.to_sim("v2x_msgs/Generated", "gen_time").map(|t| Uplink::Generated { msg_id: g.msg_id, gen_time: t })
    }));
    items.extend(a.states.iter().map(|st| st.to_proto().map(Uplink::State)));
    let mut uplinks = Vec::with_capacity(items.len());
    let mut bad = Vec::new();
    for item in items {
        match item {
            Ok(u) => uplinks.push(u),
            Err(e) => bad.push(e),
        }
    }
    (Answer { uplinks, ready }, bad)
}

/// One part of a node-id spec: `veh_3`, `veh_0-39`, `rsu_1`, `rsu_0-3`, an external
/// vehicle's id, or `all`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum IdPart {
    /// Vehicles `from..=to` (indices among vehicles).
    Vehicles(u32, u32),
    /// RSUs `from..=to` (indices among RSUs).
    Rsus(u32, u32),
    /// An external vehicle, by its id.
    Named(String),
    /// Every node of the scenario.
    All,
}

/// A set of nodes to host, as given on the command line: `veh_0-39,rsu_0-1`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct IdSpec(pub Vec<IdPart>);

/// An `--ids` spec that does not parse, or names nodes the scenario does not have.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct IdSpecError(pub String);

impl std::str::FromStr for IdSpec {
    type Err = IdSpecError;
    fn from_str(s: &str) -> Result<IdSpec, IdSpecError> {
        let mut parts = Vec::new();
        for p in s.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            if p == "all" {
                parts.push(IdPart::All);
                continue;
            }
            let err = || {
                IdSpecError(format!(
                    "--ids: `{p}` is not a node or range (expected veh_<i>, veh_<i>-<j>, rsu_<k>, rsu_<k>-<l>, an external vehicle's id, or all)"
                ))
            };
            let numbered = p.split_once('_').is_some_and(|(k, r)| {
                (k == "veh" || k == "rsu") && r.chars().next().is_some_and(|c| c.is_ascii_digit())
            });
            if !numbered && v2x_core::config::valid_ros_name(p) {
                parts.push(IdPart::Named(p.to_string()));
                continue;
            }
            let (kind, range) = p.split_once('_').ok_or_else(err)?;
            let (a, b) = if let Some((a, b)) = range.split_once('-') {
                (a.parse::<u32>().map_err(|_| err())?, b.parse::<u32>().map_err(|_| err())?)
            } else {
                let a = range.parse::<u32>().map_err(|_| err())?;
                (a, a)
            };
            if b < a {
                return Err(IdSpecError(format!("--ids: `{p}`: the range is empty ({b} < {a})")));
            }
            parts.push(match kind {
                "veh" => IdPart::Vehicles(a, b),
                "rsu" => IdPart::Rsus(a, b),
                _ => return Err(err()),
            });
        }
        if parts.is_empty() {
            return Err(IdSpecError("--ids: no node given (e.g. --ids veh_0-39,rsu_0-1)".into()));
        }
        Ok(IdSpec(parts))
    }
}

impl IdSpec {
    /// The node ids in the scenario, sorted and without repeats, or an error naming the
    /// nodes the scenario does not have.
    pub fn resolve(&self, sc: &Scenario) -> Result<Vec<NodeId>, IdSpecError> {
        let (v, r, e) = (sc.vehicles, sc.rsus, sc.emulated);
        let mut ids = Vec::new();
        let mut outside = Vec::new();
        for p in &self.0 {
            match *p {
                IdPart::All => ids.extend(0..v + r),
                IdPart::Named(ref name) => match sc.node_id(name).filter(|&i| sc.is_external(i)) {
                    Some(i) => ids.push(i),
                    None => outside.push(name.clone()),
                },
                IdPart::Vehicles(a, b) => {
                    for i in a..=b {
                        if i < e {
                            ids.push(i);
                        } else {
                            outside.push(format!("veh_{i}"));
                        }
                    }
                }
                IdPart::Rsus(a, b) => {
                    for k in a..=b {
                        if k < r {
                            ids.push(v + k);
                        } else {
                            outside.push(format!("rsu_{k}"));
                        }
                    }
                }
            }
        }
        if !outside.is_empty() {
            return Err(IdSpecError(format!(
                "--ids: {} not in the scenario ({e} {}vehicles veh_0..veh_{}, {r} RSUs{})",
                compress_names(&outside),
                if v > e { "emulated " } else { "" },
                e.saturating_sub(1),
                match v - e {
                    0 => String::new(),
                    _ => format!(", external vehicles {}", name_list(sc, e..v)),
                }
            )));
        }
        ids.sort_unstable();
        ids.dedup();
        Ok(ids)
    }

    /// The node names the spec gives directly (without the scenario), for `all` none.
    pub fn first_name(&self) -> Option<String> {
        self.0.iter().find_map(|p| match *p {
            IdPart::Vehicles(a, _) => Some(format!("veh_{a}")),
            IdPart::Rsus(a, _) => Some(format!("rsu_{a}")),
            IdPart::Named(ref n) => Some(n.clone()),
            IdPart::All => None,
        })
    }
}

/// Node names as ranges for messages: `veh_3-5, veh_9, rsu_1`.
pub fn compress_names(names: &[String]) -> String {
    let mut out: Vec<String> = Vec::new();
    let mut run: Option<(String, u32, u32)> = None;
    let flush = |run: &mut Option<(String, u32, u32)>, out: &mut Vec<String>| {
        if let Some((k, a, b)) = run.take() {
            out.push(if a == b { format!("{k}_{a}") } else { format!("{k}_{a}-{b}") });
        }
    };
    for n in names {
        if let Some((k, i)) = n.split_once('_').and_then(|(k, i)| i.parse::<u32>().ok().map(|i| (k.to_string(), i))) {
            match &mut run {
                Some((rk, _, b)) if *rk == k && *b + 1 == i => *b = i,
                _ => {
                    flush(&mut run, &mut out);
                    run = Some((k, i, i));
                }
            }
        } else {
            flush(&mut run, &mut out);
            out.push(n.clone());
        }
    }
    flush(&mut run, &mut out);
    out.join(", ")
}

/// The names of node ids, compressed into ranges.
pub fn name_list(sc: &Scenario, ids: impl IntoIterator<Item = NodeId>) -> String {
    let names: Vec<String> = ids.into_iter().map(|i| sc.node_name(i)).collect();
    compress_names(&names)
}

#[cfg(test)]
mod tests {
    #[test]
    fn refusal_logs_are_rate_limited() {
        let logged: Vec<u64> = (1..=5000).filter(|&n| noisy(n)).collect();
        assert_eq!(logged, [1, 2, 3, 4, 5, 1000, 2000, 3000, 4000, 5000]);
    }

    use super::*;

    #[test]
    fn id_specs_parse_and_name_ranges_compress() {
        let s: IdSpec = "veh_0-39, rsu_0-1,veh_45".parse().unwrap();
        assert_eq!(s.0, vec![IdPart::Vehicles(0, 39), IdPart::Rsus(0, 1), IdPart::Vehicles(45, 45)]);
        for bad in ["", "veh_5-2", "veh_1-", "rsu_1-x", "9lives", "a b", "x__y"] {
            assert!(bad.parse::<IdSpec>().is_err(), "{bad}");
        }
        // Anything else that is a ROS name is an external vehicle's id.
        let s: IdSpec = "ego,veh_2,car_1".parse().unwrap();
        assert_eq!(s.0, vec![IdPart::Named("ego".into()), IdPart::Vehicles(2, 2), IdPart::Named("car_1".into())]);
        let names: Vec<String> = ["veh_0", "veh_1", "veh_2", "veh_7", "rsu_0", "rsu_1"].map(String::from).to_vec();
        assert_eq!(compress_names(&names), "veh_0-2, veh_7, rsu_0-1");
        assert!(valid_run_id("a1-b_2") && !valid_run_id("") && !valid_run_id("x y"));
    }
}
