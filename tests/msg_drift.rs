//! The Rust message types match `msg/msg/*.msg` field for field, and CMakeLists.txt
//! lists every `.msg` file.

use std::collections::BTreeMap;
use v2x_msgs::all_specs;

fn parse(text: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for line in text.lines() {
        let line = line.split('#').next().unwrap().trim();
        if line.is_empty() || line.contains('=') {
            continue; // comments and constants
        }
        let mut it = line.split_whitespace();
        let (ty, name) = (it.next().unwrap(), it.next().expect("field name"));
        assert!(it.next().is_none(), "unexpected default value in `{line}`");
        let prim = ["bool", "uint8", "uint16", "uint32", "uint64", "int32", "int64", "float32", "float64", "string"];
        let base = ty.trim_end_matches("[]");
        let full = if prim.contains(&base) || base.contains('/') { ty.to_string() } else { format!("v2x_msgs/{ty}") };
        out.push((name.to_string(), full));
    }
    out
}

#[test]
fn rust_types_match_the_msg_files() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/msg/msg");
    let mut files: BTreeMap<String, String> = BTreeMap::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "msg") {
            files.insert(p.file_stem().unwrap().to_string_lossy().to_string(), std::fs::read_to_string(&p).unwrap());
        }
    }
    let specs: Vec<_> = all_specs().into_iter().filter(|s| s.package == "v2x_msgs").collect();
    for s in &specs {
        let text = files.get(s.name).unwrap_or_else(|| panic!("msg/msg/{}.msg is missing", s.name));
        let want: Vec<(String, String)> = s.fields.iter().map(|(n, t)| (n.to_string(), t.clone())).collect();
        assert_eq!(parse(text), want, "drift between src/ros2/msgs.rs and msg/msg/{}.msg", s.name);
    }
    for name in files.keys() {
        assert!(specs.iter().any(|s| s.name == name), "msg/msg/{name}.msg has no Rust type");
    }
    let cmake = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/msg/CMakeLists.txt")).unwrap();
    for name in files.keys() {
        assert!(cmake.contains(&format!("\"msg/{name}.msg\"")), "CMakeLists.txt does not list {name}.msg");
    }
}

#[test]
fn standard_types_have_their_ros_layout() {
    let specs = all_specs();
    let get = |n: &str| specs.iter().find(|s| s.name == n).unwrap().fields.clone();
    fn f(v: &[(&'static str, &str)]) -> Vec<(&'static str, String)> {
        v.iter().map(|(a, b)| (*a, b.to_string())).collect()
    }
    assert_eq!(get("Time"), f(&[("sec", "int32"), ("nanosec", "uint32")]));
    assert_eq!(get("Point"), f(&[("x", "float64"), ("y", "float64"), ("z", "float64")]));
    assert_eq!(get("Clock"), f(&[("clock", "builtin_interfaces/Time")]));
    // The external vehicles' pose types (CDR is positional: order and types matter).
    assert_eq!(get("Header"), f(&[("stamp", "builtin_interfaces/Time"), ("frame_id", "string")]));
    assert_eq!(get("Quaternion"), f(&[("x", "float64"), ("y", "float64"), ("z", "float64"), ("w", "float64")]));
    assert_eq!(get("Pose"), f(&[("position", "geometry_msgs/Point"), ("orientation", "geometry_msgs/Quaternion")]));
    assert_eq!(get("PoseWithCovariance"), f(&[("pose", "geometry_msgs/Pose"), ("covariance", "float64[36]")]));
    assert_eq!(get("Twist"), f(&[("linear", "geometry_msgs/Vector3"), ("angular", "geometry_msgs/Vector3")]));
    assert_eq!(get("TwistWithCovariance"), f(&[("twist", "geometry_msgs/Twist"), ("covariance", "float64[36]")]));
    assert_eq!(
        get("Odometry"),
        f(&[
            ("header", "std_msgs/Header"),
            ("child_frame_id", "string"),
            ("pose", "geometry_msgs/PoseWithCovariance"),
            ("twist", "geometry_msgs/TwistWithCovariance"),
        ])
    );
    assert_eq!(get("PoseStamped"), f(&[("header", "std_msgs/Header"), ("pose", "geometry_msgs/Pose")]));
}
