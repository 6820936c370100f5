//! Message definitions as ROS 2 tools want them: the concatenated `ros2msg` text a
//! recording carries as its schema, and the REP-2016 type hash (`RIHS01_…`).
//!
//! Both are derived from the field lists of the crate's types (the `v2x_msgs` text is
//! the `.msg` file itself, comments and constants included; the standard types we use
//! are written out from their fields). The hashes are checked in the tests against the
//! `type_hashes` that rosidl generated for the same types (ROS 2 Jazzy's packages, and
//! `v2x_msgs` built by colcon).

use crate::{all_specs, MsgSpec};
use sha2::{Digest, Sha256};
use std::fmt::Write as _;

/// The `.msg` files of `v2x_msgs`, by type name.
const V2X_MSG_FILES: [(&str, &str); 19] = [
    ("CbrSample", include_str!("../../../msg/msg/CbrSample.msg")),
    ("ChannelStats", include_str!("../../../msg/msg/ChannelStats.msg")),
    ("Downlink", include_str!("../../../msg/msg/Downlink.msg")),
    ("ExternalInput", include_str!("../../../msg/msg/ExternalInput.msg")),
    ("Frame", include_str!("../../../msg/msg/Frame.msg")),
    ("Generated", include_str!("../../../msg/msg/Generated.msg")),
    ("Heartbeat", include_str!("../../../msg/msg/Heartbeat.msg")),
    ("Kinematics", include_str!("../../../msg/msg/Kinematics.msg")),
    ("Membership", include_str!("../../../msg/msg/Membership.msg")),
    ("NodeState", include_str!("../../../msg/msg/NodeState.msg")),
    ("Payload", include_str!("../../../msg/msg/Payload.msg")),
    ("RxFrame", include_str!("../../../msg/msg/RxFrame.msg")),
    ("RxFrames", include_str!("../../../msg/msg/RxFrames.msg")),
    ("Scenario", include_str!("../../../msg/msg/Scenario.msg")),
    ("SensedTx", include_str!("../../../msg/msg/SensedTx.msg")),
    ("SpsGrant", include_str!("../../../msg/msg/SpsGrant.msg")),
    ("TxEvent", include_str!("../../../msg/msg/TxEvent.msg")),
    ("TxRequest", include_str!("../../../msg/msg/TxRequest.msg")),
    ("Uplink", include_str!("../../../msg/msg/Uplink.msg")),
];

/// Why a definition cannot be given.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TypeError {
    /// Not one of the types of the crate's types.
    #[error("unknown message type {0:?} (expected e.g. v2x_msgs/msg/RxFrames)")]
    Unknown(String),
}

/// `pkg/msg/Name` → (`pkg`, `Name`), also accepting `pkg/Name`.
fn split(full: &str) -> Option<(&str, &str)> {
    let mut parts = full.split('/');
    let pkg = parts.next()?;
    let a = parts.next()?;
    match (parts.next(), parts.next()) {
        (None, _) => Some((pkg, a)),
        (Some(name), None) if a == "msg" => Some((pkg, name)),
        _ => None,
    }
}

fn spec_of(full: &str) -> Result<MsgSpec, TypeError> {
    let (pkg, name) = split(full).ok_or_else(|| TypeError::Unknown(full.to_string()))?;
    all_specs()
        .into_iter()
        .find(|s| s.package == pkg && s.name == name)
        .ok_or_else(|| TypeError::Unknown(full.to_string()))
}

/// A field type of a spec, taken apart: base type and array form.
struct FieldType<'a> {
    base: &'a str,
    /// None: a single value; Some(None): unbounded sequence; Some(Some(n)): `[n]`.
    array: Option<Option<u64>>,
}

fn parse_type(t: &str) -> FieldType<'_> {
    match t.find('[') {
        None => FieldType { base: t, array: None },
        Some(i) => {
            let inner = &t[i + 1..t.len() - 1];
            FieldType { base: &t[..i], array: Some(inner.parse().ok()) }
        }
    }
}

/// The nested (non-primitive) types a spec refers to, as `pkg/msg/Name`, in field order.
fn nested(spec: &MsgSpec) -> Vec<String> {
    spec.fields
        .iter()
        .filter_map(|(_, t)| {
            let b = parse_type(t).base;
            b.contains('/').then(|| split(b).map_or_else(|| b.to_string(), |(p, n)| format!("{p}/msg/{n}")))
        })
        .collect()
}

/// Every type a type refers to, transitively, without itself, in order of first use.
fn dependencies(full: &str) -> Result<Vec<MsgSpec>, TypeError> {
    let root = spec_of(full)?;
    let root_name = format!("{}/msg/{}", root.package, root.name);
    let mut seen: Vec<String> = vec![root_name];
    let mut out = Vec::new();
    let mut queue = nested(&root);
    let mut i = 0;
    while i < queue.len() {
        let n = queue[i].clone();
        i += 1;
        if seen.contains(&n) {
            continue;
        }
        seen.push(n.clone());
        let s = spec_of(&n)?;
        queue.extend(nested(&s));
        out.push(s);
    }
    Ok(out)
}

/// The `.msg` text of one type: the file for `v2x_msgs`, the fields otherwise.
fn text_of(spec: &MsgSpec) -> String {
    if spec.package == "v2x_msgs" {
        if let Some((_, t)) = V2X_MSG_FILES.iter().find(|(n, _)| *n == spec.name) {
            return t.to_string();
        }
    }
    let mut s = String::new();
    for (name, t) in &spec.fields {
        let _ = writeln!(s, "{t} {name}");
    }
    s
}

/// The full `ros2msg` definition of a type as rosbag2 writes it into a recording's
/// schema: the type's own text, then every type it uses, each after a line of 80 `=`
/// and `MSG: pkg/Name`.
pub fn definition(full: &str) -> Result<String, TypeError> {
    let root = spec_of(full)?;
    let mut s = text_of(&root);
    for d in dependencies(full)? {
        if !s.ends_with('\n') {
            s.push('\n');
        }
        let _ = write!(s, "{}\nMSG: {}/{}\n{}", "=".repeat(80), d.package, d.name, text_of(&d));
    }
    Ok(s)
}

/// REP-2016 field type id of a base type and array form (type_description_interfaces/FieldType).
fn type_id(ft: &FieldType) -> u8 {
    let base = match ft.base {
        "int8" => 2,
        "uint8" => 3,
        "int16" => 4,
        "uint16" => 5,
        "int32" => 6,
        "uint32" => 7,
        "int64" => 8,
        "uint64" => 9,
        "float32" => 10,
        "float64" => 11,
        "char" => 13,
        "bool" => 15,
        "byte" => 16,
        "string" => 17,
        "wstring" => 18,
        _ => 1, // a nested type
    };
    match ft.array {
        None => base,
        Some(Some(_)) => base + 48,
        Some(None) => base + 144,
    }
}

fn json_fields(s: &mut String, spec: &MsgSpec) {
    s.push_str("\"fields\": [");
    for (k, (name, t)) in spec.fields.iter().enumerate() {
        let ft = parse_type(t);
        let nested = if ft.base.contains('/') {
            split(ft.base).map(|(p, n)| format!("{p}/msg/{n}")).unwrap_or_default()
        } else {
            String::new()
        };
        let capacity = match ft.array {
            Some(Some(n)) => n,
            _ => 0,
        };
        if k > 0 {
            s.push_str(", ");
        }
        let _ = write!(
            s,
            "{{\"name\": \"{name}\", \"type\": {{\"type_id\": {}, \"capacity\": {capacity}, \"string_capacity\": 0, \"nested_type_name\": \"{nested}\"}}}}",
            type_id(&ft)
        );
    }
    s.push(']');
}

/// The REP-2016 type hash of a type, `RIHS01_` and 64 hex digits: SHA-256 of its
/// type description (fields, then every referenced type sorted by name) in rosidl's
/// JSON form.
pub fn rihs01(full: &str) -> Result<String, TypeError> {
    let root = spec_of(full)?;
    let mut deps = dependencies(full)?;
    deps.sort_by(|a, b| (a.package, a.name).cmp(&(b.package, b.name)));
    let mut s = String::new();
    let _ = write!(s, "{{\"type_description\": {{\"type_name\": \"{}/msg/{}\", ", root.package, root.name);
    json_fields(&mut s, &root);
    s.push_str("}, \"referenced_type_descriptions\": [");
    for (k, d) in deps.iter().enumerate() {
        if k > 0 {
            s.push_str(", ");
        }
        let _ = write!(s, "{{\"type_name\": \"{}/msg/{}\", ", d.package, d.name);
        json_fields(&mut s, d);
        s.push('}');
    }
    s.push_str("]}");
    let digest = Sha256::digest(s.as_bytes());
    let mut hex = String::with_capacity(64);
    for b in digest {
        let _ = write!(hex, "{b:02x}");
    }
    Ok(format!("RIHS01_{hex}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_clock_hash_is_the_one_rosidl_gives() {
        // From ROS 2 Jazzy's rosgraph_msgs/msg/Clock.json.
        assert_eq!(
            rihs01("rosgraph_msgs/msg/Clock").unwrap(),
            "RIHS01_692f7a66e93a3c83e71765d033b60349ba68023a8c689a79e48078bcb5c58564"
        );
        assert_eq!(
            rihs01("builtin_interfaces/msg/Time").unwrap(),
            "RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197"
        );
    }

    #[test]
    fn a_definition_lists_every_dependency_once() {
        let d = definition("v2x_msgs/msg/RxFrames").unwrap();
        assert!(d.starts_with("# The frames a node decoded"));
        for dep in ["v2x_msgs/RxFrame", "v2x_msgs/Frame", "builtin_interfaces/Time", "geometry_msgs/Point"] {
            assert_eq!(d.matches(&format!("MSG: {dep}\n")).count(), 1, "{dep} in\n{d}");
        }
        assert!(matches!(definition("v2x_msgs/msg/Nope"), Err(TypeError::Unknown(_))));
        assert!(matches!(rihs01("nonsense"), Err(TypeError::Unknown(_))));
    }
}
