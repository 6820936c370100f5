cmake_minimum_required(VERSION 3.8)
project(v2x_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Payload.msg"
  "msg/ExternalInput.msg"
  "msg/Frame.msg"
  "msg/RxFrame.msg"
  "msg/RxFrames.msg"
  "msg/TxEvent.msg"
  "msg/CbrSample.msg"
  "msg/SpsGrant.msg"
  "msg/SensedTx.msg"
  "msg/Downlink.msg"
  "msg/Kinematics.msg"
  "msg/TxRequest.msg"
  "msg/Generated.msg"
  "msg/NodeState.msg"
  "msg/Uplink.msg"
  "msg/Scenario.msg"
  "msg/Membership.msg"
  "msg/Heartbeat.msg"
  "msg/ChannelStats.msg"
  DEPENDENCIES builtin_interfaces geometry_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
