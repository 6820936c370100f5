//! What a run leaves behind and shows, built from the core's user-facing stream:
//!
//! * [`bag`]: the recording (`--record`), a rosbag2 folder of one MCAP file with the
//!   `ros2msg` schemas and CDR bytes a ROS 2 user's tools read, byte-identical on both
//!   transports;
//! * [`live`]: the live view (`--foxglove`), a Foxglove WebSocket server with the same
//!   topics and a 3D scene;
//! * [`inputs`]: the record of an external vehicle's inputs (`external_inputs.jsonl`
//!   beside `scenario.toml`) that replays a hardware-in-the-loop run exactly;
//! * [`files`]: bounded reading of the scenario and record files a user hands in.

pub mod bag;
pub mod door;
pub mod files;
pub mod inputs;
pub mod live;
mod order;
pub mod pcap;
