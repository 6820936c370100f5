# An external vehicle driven by a ROS 2 stack, as containers: the channel with the
# `external-demo` preset (12 emulated vehicles, 4 RSUs and `ego`), the emulated nodes,
# `ego` itself in a node process of its own, and an rclpy stack (docker/Dockerfile.stack,
# examples/external_vehicle.py) publishing ego's nav_msgs/Odometry on
# /localization/kinematic_state, sending payloads on /v2x/ego/tx and listening on
# /v2x/ego/rx, on the run's /clock.
#
#   docker compose -f docker/docker-compose.external.yml up --build
#
# The run is paced (real time); the outputs, with scenario.toml and
# external_inputs.jsonl, land in the volume `outputs`, and replay exactly:
#   docker run --rm -v <project>_outputs:/out v2x-emu:local run --transport direct --replay /out
# Variables: V2X_DURATION (s, default 60), ROS_DOMAIN_ID (default 0), V2X_IMAGE
# (default v2x-emu:local), V2X_STACK_IMAGE (default v2x-emu-stack:local).
#
# Networking as in docker-compose.yml: the channel on an internal network, every other
# container in its network namespace, discovery over loopback.
version: "3.8"

x-env: &env
  ROS_DOMAIN_ID: "${ROS_DOMAIN_ID:-0}"
  ROS_AUTOMATIC_DISCOVERY_RANGE: LOCALHOST
  # Every process of the run holds it (docs/security.md); set your own with
  # V2X_RUN_SECRET=... docker compose up.
  V2X_RUN_SECRET: "${V2X_RUN_SECRET:-compose-demo-secret-change-me}"
  RUST_LOG: "info,rustdds=error,rustdds::network::udp_listener=off,ros2_client=error"

services:
  channel:
    image: "${V2X_IMAGE:-v2x-emu:local}"
    build:
      context: ..
      dockerfile: docker/Dockerfile
    networks: [v2x]
    environment: *env
    command: ["channel", "--preset", "external-demo", "--duration", "${V2X_DURATION:-60}", "--pace", "realtime",
              "--run-id", "hil", "--start-timeout", "300", "--out", "/out", "--quiet"]
    volumes: ["outputs:/out"]
  nodes:
    image: "${V2X_IMAGE:-v2x-emu:local}"
    network_mode: "service:channel"
    depends_on: [channel]
    environment: *env
    command: ["nodes", "--ids", "veh_0-11,rsu_0-3", "--run-id", "hil", "--start-timeout", "300"]
  ego:
    image: "${V2X_IMAGE:-v2x-emu:local}"
    network_mode: "service:channel"
    depends_on: [channel]
    environment: *env
    command: ["nodes", "--ids", "ego", "--run-id", "hil", "--start-timeout", "300"]
  ego-stack:
    image: "${V2X_STACK_IMAGE:-v2x-emu-stack:local}"
    build:
      context: ..
      dockerfile: docker/Dockerfile.stack
    network_mode: "service:channel"
    depends_on: [channel]
    environment:
      ROS_DOMAIN_ID: "${ROS_DOMAIN_ID:-0}"
      ROS_AUTOMATIC_DISCOVERY_RANGE: LOCALHOST
    command: ["examples/external_vehicle.py", "--id", "ego", "--topic", "/localization/kinematic_state",
              "--watch", "veh_0", "--timeout", "900"]

networks:
  v2x:
    internal: true

volumes:
  outputs:
