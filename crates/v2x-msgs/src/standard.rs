//! The standard ROS 2 types the emulator uses (`builtin_interfaces`, `std_msgs`,
//! `geometry_msgs`, `nav_msgs`, `rosgraph_msgs`, `sensor_msgs`, `visualization_msgs`),
//! field for field as Jazzy defines them.

use crate::{ros_msg, Covariance};

ros_msg! {
    /// `builtin_interfaces/Time`: simulated time since the start of the run.
    #[derive(Copy, Default, Eq, PartialOrd, Ord)]
    Time = "builtin_interfaces" / "Time" {
        /// Seconds.
        sec: i32,
        /// Nanoseconds within the second, < 1e9.
        nanosec: u32,
    }
}

ros_msg! {
    /// `geometry_msgs/Point` [m].
    #[derive(Copy, Default)]
    Point = "geometry_msgs" / "Point" {
        /// x [m].
        x: f64,
        /// y [m].
        y: f64,
        /// z [m].
        z: f64,
    }
}

ros_msg! {
    /// `geometry_msgs/Vector3` (here a velocity [m/s]).
    #[derive(Copy, Default)]
    Vector3 = "geometry_msgs" / "Vector3" {
        /// x.
        x: f64,
        /// y.
        y: f64,
        /// z.
        z: f64,
    }
}

ros_msg! {
    /// `rosgraph_msgs/Clock`, published on `/clock`.
    #[derive(Copy)]
    Clock = "rosgraph_msgs" / "Clock" {
        /// Simulated time.
        clock: Time,
    }
}

ros_msg! {
    /// `geometry_msgs/Quaternion`.
    #[derive(Copy, Default)]
    Quaternion = "geometry_msgs" / "Quaternion" {
        /// x.
        x: f64,
        /// y.
        y: f64,
        /// z.
        z: f64,
        /// w.
        w: f64,
    }
}

ros_msg! {
    /// `std_msgs/Header`.
    #[derive(Default)]
    Header = "std_msgs" / "Header" {
        /// Stamp of the data.
        stamp: Time,
        /// Frame of the data.
        frame_id: String,
    }
}

ros_msg! {
    /// `geometry_msgs/Pose` [m].
    #[derive(Copy, Default)]
    Pose = "geometry_msgs" / "Pose" {
        /// Position [m].
        position: Point,
        /// Orientation.
        orientation: Quaternion,
    }
}

ros_msg! {
    /// `geometry_msgs/PoseWithCovariance`.
    #[derive(Copy, Default)]
    PoseWithCovariance = "geometry_msgs" / "PoseWithCovariance" {
        /// The pose.
        pose: Pose,
        /// Its covariance.
        covariance: Covariance,
    }
}

ros_msg! {
    /// `geometry_msgs/Twist` [m/s, rad/s].
    #[derive(Copy, Default)]
    Twist = "geometry_msgs" / "Twist" {
        /// Linear velocity [m/s].
        linear: Vector3,
        /// Angular velocity [rad/s].
        angular: Vector3,
    }
}

ros_msg! {
    /// `geometry_msgs/TwistWithCovariance`.
    #[derive(Copy, Default)]
    TwistWithCovariance = "geometry_msgs" / "TwistWithCovariance" {
        /// The twist.
        twist: Twist,
        /// Its covariance.
        covariance: Covariance,
    }
}

ros_msg! {
    /// `nav_msgs/Odometry`: an external vehicle's pose and twist (Autoware's
    /// `/localization/kinematic_state`, Nav2's `/odom`). The twist is in the child
    /// (body) frame.
    #[derive(Default)]
    Odometry = "nav_msgs" / "Odometry" {
        /// Stamp and frame (the map frame).
        header: Header,
        /// The body frame.
        child_frame_id: String,
        /// Pose in the header's frame.
        pose: PoseWithCovariance,
        /// Twist in the child frame.
        twist: TwistWithCovariance,
    }
}

ros_msg! {
    /// `geometry_msgs/PoseStamped`: an external vehicle's pose alone.
    #[derive(Default)]
    PoseStamped = "geometry_msgs" / "PoseStamped" {
        /// Stamp and frame (the map frame).
        header: Header,
        /// The pose.
        pose: Pose,
    }
}

ros_msg! {
    /// `builtin_interfaces/Duration`.
    #[derive(Copy, Default)]
    RosDuration = "builtin_interfaces" / "Duration" {
        /// Seconds.
        sec: i32,
        /// Nanoseconds within the second, < 1e9.
        nanosec: u32,
    }
}

ros_msg! {
    /// `std_msgs/ColorRGBA`: components in [0, 1].
    #[derive(Copy, Default)]
    ColorRGBA = "std_msgs" / "ColorRGBA" {
        /// Red.
        r: f32,
        /// Green.
        g: f32,
        /// Blue.
        b: f32,
        /// Opacity.
        a: f32,
    }
}

ros_msg! {
    /// `sensor_msgs/CompressedImage` (a marker's texture; we send none).
    #[derive(Default)]
    CompressedImage = "sensor_msgs" / "CompressedImage" {
        /// Header.
        header: Header,
        /// Image format.
        format: String,
        /// The image.
        data: Vec<u8>,
    }
}

ros_msg! {
    /// `visualization_msgs/UVCoordinate`.
    #[derive(Copy, Default)]
    UVCoordinate = "visualization_msgs" / "UVCoordinate" {
        /// u.
        u: f32,
        /// v.
        v: f32,
    }
}

ros_msg! {
    /// `visualization_msgs/MeshFile` (we send none).
    #[derive(Default)]
    MeshFile = "visualization_msgs" / "MeshFile" {
        /// File name.
        filename: String,
        /// File contents.
        data: Vec<u8>,
    }
}

ros_msg! {
    /// `visualization_msgs/Marker` (ROS 2 Jazzy layout), for RViz on `/v2x/markers`.
    #[derive(Default)]
    Marker = "visualization_msgs" / "Marker" {
        /// Frame and stamp.
        header: Header,
        /// Namespace.
        ns: String,
        /// Id within the namespace.
        id: i32,
        /// ARROW 0, CYLINDER 3, LINE_STRIP 4, LINE_LIST 5, TEXT_VIEW_FACING 9.
        r#type: i32,
        /// ADD 0, DELETE 2, DELETEALL 3.
        action: i32,
        /// Pose [m].
        pose: Pose,
        /// Scale [m].
        scale: Vector3,
        /// Colour.
        color: ColorRGBA,
        /// How long the marker lives (0: forever).
        lifetime: RosDuration,
        /// Re-transformed every frame.
        frame_locked: bool,
        /// Points of lines [m].
        points: Vec<Point>,
        /// Per-point colours.
        colors: Vec<ColorRGBA>,
        /// Texture resource (unused).
        texture_resource: String,
        /// Texture (unused).
        texture: CompressedImage,
        /// Texture coordinates (unused).
        uv_coordinates: Vec<UVCoordinate>,
        /// Text of a TEXT_VIEW_FACING marker.
        text: String,
        /// Mesh resource (unused).
        mesh_resource: String,
        /// Mesh file (unused).
        mesh_file: MeshFile,
        /// Mesh materials (unused).
        mesh_use_embedded_materials: bool,
    }
}

ros_msg! {
    /// `visualization_msgs/MarkerArray`, published on `/v2x/markers`.
    #[derive(Default)]
    MarkerArray = "visualization_msgs" / "MarkerArray" {
        /// The markers.
        markers: Vec<Marker>,
    }
}

ros_msg! {
    /// `udp_msgs/UdpPacket` (the `udp_msgs` package of ROS 2, field for field): what
    /// `etsi_its_messages`' conversion node exchanges with a V2X radio, the UPER bytes
    /// of a CAM or DENM with or without their BTP header (`/v2x/<id>/udp/rx` and
    /// `/v2x/<id>/udp/tx`, docs/messages.md).
    UdpPacket = "udp_msgs" / "UdpPacket" {
        /// Stamp (the simulated instant of the reception) and frame.
        header: Header,
        /// The sender's address (its MAC address, `02:00:<node id>`).
        address: String,
        /// The sender's port (the BTP destination port: 2001 CAM, 2002 DENM).
        src_port: u16,
        /// The bytes: BTP header and facilities PDU, or the PDU alone.
        data: Vec<u8>,
    }
}
