//! Every message type the emulator reads from DDS, decoded from CDR (little endian, as
//! RustDDS hands it over) and converted to the protocol: a value or an error, never a
//! panic or an allocation the input does not pay for.
#![no_main]
use libfuzzer_sys::fuzz_target;
use v2x_msgs;

fn decode<T: serde::de::DeserializeOwned>(b: &[u8]) -> Option<T> {
    v2x_msgs::cdr::from_le_bytes::<T>(b).ok()
}

fuzz_target!(|data: &[u8]| {
    let Some((&which, b)) = data.split_first() else { return };
    match which % 8 {
        0 => {
            if let Some(m) = decode::<msgs::Uplink>(b) {
                for i in &m.inputs {
                    let _ = i.to_proto();
                }
                for k in &m.kinematics {
                    let _ = k.to_proto();
                }
                for t in &m.tx {
                    let _ = t.to_proto();
                }
                for s in &m.states {
                    let _ = s.to_proto();
                }
                let _ = m.next_event.to_sim("m", "f");
            }
        }
        1 => {
            if let Some(m) = decode::<msgs::Downlink>(b) {
                for r in &m.rx {
                    let _ = r.to_proto();
                }
                let _ = m.stamp.to_sim("m", "f");
            }
        }
        2 => {
            if let Some(m) = decode::<msgs::Scenario>(b) {
                if let Ok(c) = serde_json::from_str::<v2x_core::config::Config>(&m.config_json) {
                    let _ = v2x_core::scenario::Scenario::new(&c);
                }
            }
        }
        3 => {
            let _ = decode::<msgs::Membership>(b);
            let _ = decode::<msgs::Heartbeat>(b);
        }
        4 => {
            if let Some(m) = decode::<msgs::Payload>(b) {
                let _ = v2x_ros2::external::payload_input(&m, 1500);
            }
        }
        5 => {
            if let Some(m) = decode::<msgs::Odometry>(b) {
                let v = vehicle();
                let _ = v2x_ros2::external::odometry_input(&v, &m);
            }
        }
        6 => {
            if let Some(m) = decode::<msgs::PoseStamped>(b) {
                let v = vehicle();
                let _ = v2x_ros2::external::pose_stamped_input(&v, &m, Some((0.0, 0.0, 0.0)));
            }
        }
        _ => {
            let _ = decode::<msgs::RxFrames>(b);
            let _ = decode::<msgs::Clock>(b);
        }
    }
});

fn vehicle() -> v2x_core::config::ExternalVehicle {
    v2x_core::config::ExternalVehicle {
        id: "ego".into(),
        pose_topic: None,
        pose_type: v2x_core::config::PoseType::Odometry,
        offset_x_m: 10.0,
        offset_y_m: -5.0,
        yaw_rad: 0.3,
    }
}
