//! The ROS 2 surface: message types and the DDS plumbing (names, QoS, participant).

pub mod msgs;
