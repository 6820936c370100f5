//! The `v2x_msgs` ROS 2 interface types, and the standard ones we use, as Rust types.
//!
//! Each type is declared once with [`ros_msg!`], which also records its field names
//! and ROS types, derived from the Rust types themselves; a test compares them with
//! `msg/msg/*.msg` and fails on any drift. The CDR layout follows from the field order.
//!
//! Conversions from wire types to protocol types validate every field: messages from
//! DDS are untrusted.

use serde::{Deserialize, Serialize};

pub mod cdr;
mod convert;
pub mod scene;
mod standard;
pub mod typedesc;
mod v2x;

pub use convert::Malformed;
pub use standard::*;
pub use v2x::*;

/// The ROS 2 type of a Rust field type, as written in a `.msg` file.
pub trait RosType {
    /// E.g. `uint32`, `builtin_interfaces/Time`, `v2x_msgs/Frame[]`.
    fn ros_type() -> String;
}

macro_rules! prim {
    ($($t:ty => $n:literal),*) => { $(impl RosType for $t { fn ros_type() -> String { $n.to_string() } })* };
}
prim!(u8 => "uint8", u16 => "uint16", u32 => "uint32", u64 => "uint64", i32 => "int32", i64 => "int64",
      f32 => "float32", f64 => "float64", bool => "bool", String => "string");

impl<T: RosType> RosType for Vec<T> {
    fn ros_type() -> String {
        format!("{}[]", T::ros_type())
    }
}

/// A fixed-size `float64[36]` (a 6×6 covariance, row major), as ROS lays it out: no
/// length on the wire.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Covariance(pub [f64; 36]);

impl Default for Covariance {
    fn default() -> Self {
        Covariance([0.0; 36])
    }
}

impl RosType for Covariance {
    fn ros_type() -> String {
        "float64[36]".to_string()
    }
}

impl Serialize for Covariance {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeTuple;
        let mut t = s.serialize_tuple(36)?;
        for v in &self.0 {
            t.serialize_element(v)?;
        }
        t.end()
    }
}

impl<'de> Deserialize<'de> for Covariance {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Covariance, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = Covariance;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("36 float64 values")
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Covariance, A::Error> {
                let mut c = [0.0; 36];
                for (i, v) in c.iter_mut().enumerate() {
                    *v = seq.next_element()?.ok_or_else(|| serde::de::Error::invalid_length(i, &self))?;
                }
                Ok(Covariance(c))
            }
        }
        d.deserialize_tuple(36, V)
    }
}

/// Name and fields of a message type.
#[derive(Debug, Clone)]
pub struct MsgSpec {
    /// Package, e.g. `v2x_msgs`.
    pub package: &'static str,
    /// Type name, e.g. `Frame`.
    pub name: &'static str,
    /// (field name, ROS type) in wire order.
    pub fields: Vec<(&'static str, String)>,
}

/// Declare a message struct and its [`MsgSpec`].
#[macro_export]
#[doc(hidden)]
macro_rules! ros_msg {
    ($(#[$m:meta])* $name:ident = $pkg:literal / $msg:literal { $( $(#[$fm:meta])* $field:ident : $ty:ty ),* $(,)? }) => {
        $(#[$m])*
        #[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
        pub struct $name { $( $(#[$fm])* pub $field: $ty ),* }
        impl ros2_client::Message for $name {}
        impl $crate::RosType for $name {
            fn ros_type() -> String { concat!($pkg, "/", $msg).to_string() }
        }
        impl $name {
            /// The ROS package of this type.
            pub const PACKAGE: &'static str = $pkg;
            /// The ROS name of this type.
            pub const NAME: &'static str = $msg;
            /// Its name and fields.
            pub fn spec() -> $crate::MsgSpec {
                $crate::MsgSpec { package: $pkg, name: $msg, fields: vec![ $( (stringify!($field).trim_start_matches("r#"), <$ty as $crate::RosType>::ros_type()) ),* ] }
            }
        }
    };
}

/// Every message type declared here.
pub fn all_specs() -> Vec<MsgSpec> {
    vec![
        Time::spec(),
        Point::spec(),
        Vector3::spec(),
        Clock::spec(),
        Quaternion::spec(),
        Header::spec(),
        Pose::spec(),
        PoseWithCovariance::spec(),
        Twist::spec(),
        TwistWithCovariance::spec(),
        Odometry::spec(),
        PoseStamped::spec(),
        RosDuration::spec(),
        ColorRGBA::spec(),
        CompressedImage::spec(),
        UVCoordinate::spec(),
        MeshFile::spec(),
        Marker::spec(),
        MarkerArray::spec(),
        UdpPacket::spec(),
        Payload::spec(),
        ExternalInput::spec(),
        Frame::spec(),
        RxFrame::spec(),
        RxFrames::spec(),
        TxEvent::spec(),
        CbrSample::spec(),
        SpsGrant::spec(),
        SensedTx::spec(),
        Downlink::spec(),
        Kinematics::spec(),
        TxRequest::spec(),
        Generated::spec(),
        NodeState::spec(),
        Uplink::spec(),
        Scenario::spec(),
        Membership::spec(),
        Heartbeat::spec(),
        ChannelStats::spec(),
    ]
}
