//! DDS as the emulator uses it: the one participant of a process (host-only discovery
//! by default, DDS Security from the environment), lean ROS 2 nodes, topic names and
//! the QoS of every endpoint.
//!
//! | topic | type | publisher | QoS |
//! |---|---|---|---|
//! | `/clock` | `rosgraph_msgs/msg/Clock` | channel | reliable, volatile, keep last 10 |
//! | `/v2x/<node>/rx` | `v2x_msgs/msg/RxFrames` | channel | reliable, volatile, keep last 100 |
//! | `/v2x/<node>/state` | `v2x_msgs/msg/NodeState` | each node | reliable, volatile, keep last 10 |
//! | `/v2x/channel/stats` | `v2x_msgs/msg/ChannelStats` | channel | reliable, volatile, keep last 10 |
//! | `/v2x/<node>/downlink` | `v2x_msgs/msg/Downlink` | channel | best effort (the protocol resends), volatile, keep last 4 |
//! | `/v2x/uplink` | `v2x_msgs/msg/Uplink` | each node | best effort (the protocol resends), volatile, keep last 256 |
//! | `/v2x/scenario` | `v2x_msgs/msg/Scenario` | channel | reliable, transient local, keep last 1 |
//! | `/v2x/membership` | `v2x_msgs/msg/Membership` | channel | reliable, volatile, keep last 64 |
//! | `/v2x/heartbeat` | `v2x_msgs/msg/Heartbeat` | every process | best effort, volatile, keep last 256 |

use ros2_client::qos::{Durability, History, WhenFull};
use ros2_client::{Context, MessageTypeName, Name, NodeName, NodeOptions, QosProfile};

/// Why DDS could not be set up as asked.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DdsError {
    /// An environment variable has a value ROS 2 does not allow.
    #[error("{var} = {value:?}: {allowed}")]
    Env {
        /// The variable.
        var: &'static str,
        /// Its value.
        value: String,
        /// What is allowed.
        allowed: &'static str,
    },
    /// DDS Security was asked for and cannot be set up.
    #[error("{0}")]
    Security(String),
    /// RustDDS or ros2-client refused to create a participant, node or topic.
    #[error("{0}")]
    Entity(String),
}

impl DdsError {
    fn entity(e: impl std::fmt::Debug) -> DdsError {
        DdsError::Entity(format!("{e:?}"))
    }
}

/// Where DDS discovery may reach.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Discovery {
    /// This host only (loopback): the default.
    Localhost,
    /// Every interface (other hosts on the subnet): an explicit choice.
    Subnet,
}

/// Domain and discovery from the environment: `ROS_DOMAIN_ID` (0..=232, default 0),
/// `ROS_AUTOMATIC_DISCOVERY_RANGE` (`LOCALHOST` default, `SUBNET`, `OFF` = localhost),
/// and the older `ROS_LOCALHOST_ONLY=1`.
pub fn from_env() -> Result<(u16, Discovery), DdsError> {
    let domain = match std::env::var("ROS_DOMAIN_ID") {
        Ok(v) if !v.trim().is_empty() => match v.trim().parse::<u16>() {
            Ok(d) if d <= 232 => d,
            _ => return Err(DdsError::Env { var: "ROS_DOMAIN_ID", value: v, allowed: "allowed range is 0..=232" }),
        },
        _ => 0,
    };
    let discovery = match std::env::var("ROS_AUTOMATIC_DISCOVERY_RANGE").as_deref() {
        Ok("SUBNET") => Discovery::Subnet,
        Ok("LOCALHOST" | "OFF" | "SYSTEM_DEFAULT" | "") | Err(_) => Discovery::Localhost,
        Ok(other) => {
            return Err(DdsError::Env {
                var: "ROS_AUTOMATIC_DISCOVERY_RANGE",
                value: other.to_string(),
                allowed: "allowed values are LOCALHOST, SUBNET, OFF, SYSTEM_DEFAULT",
            })
        }
    };
    Ok((domain, discovery))
}

/// DDS Security for this process, with the SROS2 conventions: the enclave's directory
/// `KEYSTORE/enclaves/<enclave>` holds `cert.pem`, `key.pem`, `identity_ca.cert.pem`,
/// `permissions_ca.cert.pem`, `governance.p7s` and `permissions.p7s`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Security {
    /// `ROS_SECURITY_KEYSTORE`.
    pub keystore: std::path::PathBuf,
    /// The enclave: `--enclave`, else `ROS_SECURITY_ENCLAVE_OVERRIDE`, else `/v2x_emu`.
    pub enclave: String,
}

impl Security {
    /// The enclave's directory.
    pub fn dir(&self) -> std::path::PathBuf {
        self.keystore.join("enclaves").join(self.enclave.trim_start_matches('/'))
    }
}

/// The files an enclave must hold.
pub const ENCLAVE_FILES: [&str; 6] =
    ["cert.pem", "key.pem", "identity_ca.cert.pem", "permissions_ca.cert.pem", "governance.p7s", "permissions.p7s"];

/// Security from the environment, as ROS 2 reads it: `ROS_SECURITY_ENABLE=true` turns it
/// on, with `ROS_SECURITY_KEYSTORE` and the enclave (`enclave` if given, else
/// `ROS_SECURITY_ENCLAVE_OVERRIDE`, else `/v2x_emu`). With `ROS_SECURITY_STRATEGY=Enforce`
/// a missing keystore or enclave file is an error naming it; otherwise (Permissive) the
/// process warns and runs without security, as rcl does.
pub fn security_from_env(enclave: Option<&str>) -> Result<Option<Security>, DdsError> {
    let var = |k: &str| std::env::var(k).ok().filter(|v| !v.trim().is_empty());
    match var("ROS_SECURITY_ENABLE").as_deref() {
        None | Some("false") => return Ok(None),
        Some("true") => {}
        Some(v) => {
            return Err(DdsError::Env {
                var: "ROS_SECURITY_ENABLE",
                value: v.to_string(),
                allowed: "allowed values are true and false",
            })
        }
    }
    let enforce = match var("ROS_SECURITY_STRATEGY").as_deref() {
        Some("Enforce") => true,
        None | Some("Permissive") => false,
        Some(v) => {
            return Err(DdsError::Env {
                var: "ROS_SECURITY_STRATEGY",
                value: v.to_string(),
                allowed: "allowed values are Enforce and Permissive",
            })
        }
    };
    let give_up = |why: String| -> Result<Option<Security>, DdsError> {
        if enforce {
            Err(DdsError::Security(format!("{why} (ROS_SECURITY_STRATEGY=Enforce)")))
        } else {
            tracing::warn!("{why}: running WITHOUT DDS Security (ROS_SECURITY_STRATEGY is Permissive)");
            Ok(None)
        }
    };
    let Some(keystore) = var("ROS_SECURITY_KEYSTORE") else {
        return give_up("ROS_SECURITY_ENABLE=true but ROS_SECURITY_KEYSTORE is not set".into());
    };
    let enclave = enclave
        .map(str::to_string)
        .or_else(|| var("ROS_SECURITY_ENCLAVE_OVERRIDE"))
        .unwrap_or_else(|| "/v2x_emu".into());
    if !enclave.starts_with('/') || enclave.contains("..") {
        return Err(DdsError::Security(format!("enclave {enclave:?}: an absolute enclave path such as /v2x_emu")));
    }
    let sec = Security { keystore: keystore.into(), enclave };
    for f in ENCLAVE_FILES {
        let p = sec.dir().join(f);
        if !p.is_file() {
            return give_up(format!("enclave {} has no {} (looked for {})", sec.enclave, f, p.display()));
        }
    }
    if !cfg!(feature = "security") {
        return Err(DdsError::Security("DDS Security was asked for (ROS_SECURITY_ENABLE=true), but this build of v2x-emu has no `security` feature".into()));
    }
    Ok(Some(sec))
}

static SECURITY: std::sync::OnceLock<Option<Security>> = std::sync::OnceLock::new();

static STARTED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// The channel says every node is here and stepping starts (see [`start_watchdog`]).
pub fn mark_started() {
    STARTED.store(true, std::sync::atomic::Ordering::SeqCst);
}

/// A backstop for a start-up that hangs inside DDS (seen with DDS Security in RustDDS
/// 0.15.1: every thread parked in a lock while endpoints are created, so no timeout of
/// ours can fire): if the run has not started `limit` after this call, say so and exit 2
/// rather than hang.
pub fn start_watchdog(limit: std::time::Duration) {
    std::thread::spawn(move || {
        std::thread::sleep(limit);
        if !STARTED.load(std::sync::atomic::Ordering::SeqCst) {
            let sec =
                if security().is_some() { " with DDS Security on (RustDDS 0.15.1 can deadlock there)" } else { "" };
            eprintln!(
                "error: the ROS 2 set-up did not finish within {:.0} s{sec}: nodes and endpoints were not all created; giving up",
                limit.as_secs_f64()
            );
            std::process::exit(2);
        }
    });
}

/// Set this process's DDS Security once, before any participant is made (the binary does
/// it from the environment); later calls are ignored. Without it, no security.
pub fn set_security(s: Option<Security>) {
    let _ = SECURITY.set(s);
}

/// This process's DDS Security, if any.
pub fn security() -> Option<&'static Security> {
    SECURITY.get().and_then(Option::as_ref)
}

/// The one DDS participant of this process, wrapped as a ROS 2 context: host-only by
/// default, and secured if [`set_security`] said so.
pub fn context(domain_id: u16, discovery: Discovery) -> Result<Context, DdsError> {
    let mut b = rustdds::DomainParticipantBuilder::new(domain_id);
    if discovery == Discovery::Localhost {
        b = b.with_only_networks([std::net::IpAddr::from([127, 0, 0, 1])]);
    }
    #[cfg(feature = "security")]
    if let Some(sec) = security() {
        let files = rustdds::DomainParticipantSecurityConfigFiles::with_ros_default_names(sec.dir(), String::new());
        b = b.builtin_security(files);
    }
    let dp = b.build().map_err(|e| match security() {
        Some(sec) => {
            DdsError::Entity(format!("{e:?} (DDS Security with enclave {} of {})", sec.enclave, sec.keystore.display()))
        }
        None => DdsError::Entity(format!("{e:?}")),
    })?;
    Context::from_domain_participant(dp).map_err(DdsError::entity)
}

/// DDS topic names (`rt/...`) that have at least one reader this participant knows of
/// (its own readers included): lazily published user-facing topics check it.
pub fn topics_with_readers(ctx: &Context) -> std::collections::BTreeSet<String> {
    ctx.domain_participant().discovered_readers().into_iter().map(|r| r.subscription_topic_data.topic_name).collect()
}

/// A lean ROS 2 node `/v2x/<name>`: no rosout, no parameter services.
pub fn lean_node(ctx: &Context, name: &str) -> Result<ros2_client::Node, DdsError> {
    let nn = NodeName::new("/v2x", name).map_err(DdsError::entity)?;
    ctx.new_node(nn, NodeOptions::new().enable_rosout(false).start_parameter_services(false)).map_err(DdsError::entity)
}

/// A `v2x_msgs` topic with an absolute name such as `/v2x/veh_3/rx`.
pub fn topic(
    node: &ros2_client::Node,
    full_name: &str,
    type_name: &str,
    qos: &QosProfile,
) -> Result<rustdds::Topic, DdsError> {
    topic_of(node, full_name, "v2x_msgs", type_name, qos)
}

/// A topic of type `package/type_name` with an absolute name.
pub fn topic_of(
    node: &ros2_client::Node,
    full_name: &str,
    package: &str,
    type_name: &str,
    qos: &QosProfile,
) -> Result<rustdds::Topic, DdsError> {
    let (ns, base) =
        full_name.rsplit_once('/').ok_or_else(|| DdsError::Entity(format!("bad topic name {full_name}")))?;
    let ns = if ns.is_empty() { "/" } else { ns };
    let name = Name::new(ns, base).map_err(DdsError::entity)?;
    node.create_topic(&name, MessageTypeName::new(package, type_name), qos).map_err(DdsError::entity)
}

/// `/v2x/markers` with the standard `visualization_msgs/msg/MarkerArray` type (RViz).
pub fn markers_topic(node: &ros2_client::Node) -> Result<rustdds::Topic, DdsError> {
    let name = Name::new("/v2x", "markers").map_err(DdsError::entity)?;
    node.create_topic(&name, MessageTypeName::new("visualization_msgs", "MarkerArray"), &qos_user(10))
        .map_err(DdsError::entity)
}

/// `/clock` with the standard `rosgraph_msgs/msg/Clock` type.
pub fn clock_topic(node: &ros2_client::Node) -> Result<rustdds::Topic, DdsError> {
    let name = Name::new("/", "clock").map_err(DdsError::entity)?;
    node.create_topic(&name, MessageTypeName::new("rosgraph_msgs", "Clock"), &qos_user(10)).map_err(DdsError::entity)
}

/// Protocol QoS: reliable, volatile, keep last `depth`; a full writer waits.
pub fn qos_reliable(depth: usize) -> QosProfile {
    QosProfile::default()
        .reliability_reliable(WhenFull::Block)
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth })
}

/// Protocol QoS: best effort, volatile, keep last `depth`. The time protocol itself
/// makes delivery reliable: every step is answered, an unanswered step is sent again,
/// and a repeated step is answered again (steps are idempotent). That saves DDS's
/// heartbeat/acknack traffic on every message (about 20 % of the run time here).
pub fn qos_protocol(depth: usize) -> QosProfile {
    QosProfile::default()
        .reliability_best_effort()
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth })
}

/// Latched QoS: reliable, transient local, keep last `depth`: a reader that joins late
/// still gets the last samples (the scenario of a run).
pub fn qos_latched(depth: usize) -> QosProfile {
    QosProfile::default()
        .reliability_reliable(WhenFull::Block)
        .durability(Durability::TransientLocal)
        .history(History::KeepLast { depth })
}

/// User-facing QoS: reliable (so both reliable and best-effort readers match), volatile,
/// keep last `depth`; a full send window drops rather than stalling the run.
pub fn qos_user(depth: usize) -> QosProfile {
    QosProfile::default()
        .reliability_reliable(WhenFull::Fail)
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth })
}
