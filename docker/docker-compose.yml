# The network as containers: the channel, two vehicle groups and the RSUs, each its
# own container, process and DDS participant.
#
#   docker compose -f docker/docker-compose.yml up --build      (or docker-compose)
#
# The channel publishes the scenario (the paper's 250 m scene, 20 vehicles) and waits
# for every node; the node containers take it from there, so no config is copied
# around. The outputs (summary.json, the CSVs, transport.json) land in the volume
# `outputs`. Variables: V2X_DURATION (s, default 30), V2X_PACE (max, realtime or a
# factor; default realtime), ROS_DOMAIN_ID (default 0), V2X_IMAGE (default
# v2x-emu:local).
#
# Networking: the channel is on `v2x`, an internal network with no route off the host.
# The node containers share the channel container's network namespace (like the
# containers of a pod) and discover each other over loopback. They cannot be on the
# bridge themselves: Docker isolates an internal network with a rule that drops every
# packet whose destination is outside the subnet, DDS multicast discovery
# (239.255.0.1) included, and RustDDS discovers other hosts only by multicast. Runs
# across separate network stacks are tested with network namespaces joined by a veth
# pair instead (tests/multiprocess.rs).
version: "3.8"

x-node: &node
  image: "${V2X_IMAGE:-v2x-emu:local}"
  network_mode: "service:channel"
  depends_on: [channel]
  environment: &env
    ROS_DOMAIN_ID: "${ROS_DOMAIN_ID:-0}"
    ROS_AUTOMATIC_DISCOVERY_RANGE: LOCALHOST
    # Every process of the run holds it; a process without it can neither join nor
    # pass for the channel (docs/security.md). Set your own: V2X_RUN_SECRET=... docker compose up
    V2X_RUN_SECRET: "${V2X_RUN_SECRET:-compose-demo-secret-change-me}"
    RUST_LOG: "info,rustdds=error,rustdds::network::udp_listener=off,ros2_client=error"

services:
  channel:
    image: "${V2X_IMAGE:-v2x-emu:local}"
    build:
      context: ..
      dockerfile: docker/Dockerfile
    networks: [v2x]
    environment:
      <<: *env
    command: ["channel", "--preset", "paper-250m", "--vehicles", "20", "--duration", "${V2X_DURATION:-30}",
              "--pace", "${V2X_PACE:-realtime}", "--run-id", "compose", "--start-timeout", "120",
              "--out", "/out", "--quiet"]
    volumes: ["outputs:/out"]
  vehicles-a:
    <<: *node
    command: ["nodes", "--ids", "veh_0-9", "--run-id", "compose", "--start-timeout", "120"]
  vehicles-b:
    <<: *node
    command: ["nodes", "--ids", "veh_10-19", "--run-id", "compose", "--start-timeout", "120"]
  rsus:
    <<: *node
    command: ["nodes", "--ids", "rsu_0-3", "--run-id", "compose", "--start-timeout", "120"]

  # Optional (`--profile ros2`): the traffic as a ROS 2 user sees it, from the standard
  # ROS 2 image: build the v2x_msgs interface package with colcon, then echo a
  # vehicle's decoded frames. Not tested here: no registry is reachable to pull the
  # ROS image. The same topics are decoded in the test suite by Cyclone DDS.
  ros2-echo:
    <<: *node
    image: ros:jazzy-ros-base
    profiles: ["ros2"]
    volumes: ["../msg:/ws/src/v2x_msgs:ro"]
    command: ["bash", "-c", "source /opt/ros/jazzy/setup.bash && cd /ws && colcon build --packages-select v2x_msgs && source install/setup.bash && ros2 topic echo /v2x/veh_0/rx"]

networks:
  v2x:
    internal: true

volumes:
  outputs:
