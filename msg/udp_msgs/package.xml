<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>udp_msgs</name>
  <version>0.1.0</version>
  <description>udp_msgs/UdpPacket, field for field as the ROS 2 udp_msgs package defines it: the type v2x-emu offers to etsi_its_messages' conversion node (/v2x/&lt;id&gt;/udp/rx, /v2x/&lt;id&gt;/udp/tx). Build it only where the upstream package is not installed.</description>
  <maintainer email="v2x-emu@example.invalid">v2x-emu developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>std_msgs</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
