#!/usr/bin/env python3
"""A ROS 2 "stack" driving an external v2x-emu vehicle, with rclpy.

It publishes the vehicle's pose as nav_msgs/Odometry (as Autoware does on
/localization/kinematic_state and Nav2 on /odom), sends V2X payloads on
/v2x/<id>/tx, and prints what the vehicle decodes on /v2x/<id>/rx. It runs on the
emulator's simulated time (use_sim_time: /clock): the path is a function of it.

    # terminal 1: the emulator with one external vehicle `ego` (config/external-demo.toml)
    v2x-emu run --config config/external-demo.toml --pace realtime --out out/hil
    # terminal 2: this stack (after `source <ws>/install/setup.sh`, see docs/external.md)
    python3 examples/external_vehicle.py --id ego --topic /localization/kinematic_state

The pose is published on a wall-clock timer (the emulator waits for the first pose
before it starts its clock); its stamp and the path follow /clock. `--report FILE`
writes what was sent and seen as JSON (the project's rclpy tests use it).

To see what the emulator refuses (docs/external.md), a stack can misbehave on purpose:
`--fault KIND@FROM-UNTIL` (simulated seconds; repeatable) publishes, in that window,
poses 10 km away (`teleport`), in another frame (`frame`), stamped 5 s back
(`stamp_back`) or with a twist of 100 m/s (`fast`). `--begin-at T` publishes only from
simulated time T on (a second stack joining a running vehicle's topic).
"""

import argparse
import json
import math
import sys
import time

import rclpy
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy

from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from v2x_msgs.msg import NodeState, Payload, RxFrames

KIND_PAYLOAD = 2


def path(kind, t, speed, radius):
    """Position (map frame), yaw and forward speed at simulated time t [s]."""
    if kind == "circle":
        w = speed / radius
        a = w * t
        return radius * math.cos(a), radius * math.sin(a), a + math.pi / 2, speed
    # A straight line along +x through the origin, starting 100 m before it.
    return -100.0 + speed * t, 0.0, 0.0, speed


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--id", default="ego", help="the external vehicle's id in the scenario")
    ap.add_argument("--topic", help="pose topic (default /v2x/<id>/odom)")
    ap.add_argument("--type", choices=["odometry", "pose_stamped"], default="odometry",
                    help="nav_msgs/Odometry (pose and twist) or geometry_msgs/PoseStamped (pose only)")
    ap.add_argument("--qos", choices=["reliable", "best_effort"], default="reliable")
    ap.add_argument("--path", choices=["circle", "line"], default="circle")
    ap.add_argument("--speed", type=float, default=8.0, help="[m/s]")
    ap.add_argument("--radius", type=float, default=60.0, help="circle radius [m]")
    ap.add_argument("--rate", type=float, default=20.0, help="pose rate [Hz, wall clock]")
    ap.add_argument("--payload-every", type=float, default=0.25, help="payload period [s, wall clock]; 0: none")
    ap.add_argument("--payload-bytes", type=int, default=64)
    ap.add_argument("--size-on-air", type=int, default=0, help="size on air [bytes]; 0: the payload's")
    ap.add_argument("--watch", default="", help="also listen on /v2x/<node>/rx for this node's frames")
    ap.add_argument("--timeout", type=float, default=120.0, help="give up after this long [s, wall clock]")
    ap.add_argument("--report", help="write a JSON report here at the end")
    ap.add_argument("--name", help="this stack's ROS node name (default <id>_stack)")
    ap.add_argument("--begin-at", type=float, default=None, help="publish only from this simulated time on [s]")
    ap.add_argument("--fault", action="append", default=[], metavar="KIND@FROM-UNTIL",
                    help="misbehave in a window of simulated time: teleport, frame, stamp_back, fast")
    a = ap.parse_args()
    faults = []
    for f in a.fault:
        kind, _, window = f.partition("@")
        lo, _, hi = window.partition("-")
        if kind not in ("teleport", "frame", "stamp_back", "fast") or not hi:
            ap.error(f"--fault {f}: KIND@FROM-UNTIL with KIND teleport, frame, stamp_back or fast")
        faults.append((kind, float(lo), float(hi)))
    topic = a.topic or f"/v2x/{a.id}/odom"

    rclpy.init()
    node = Node(a.name or f"{a.id}_stack", parameter_overrides=[Parameter("use_sim_time", value=True)])
    rel = ReliabilityPolicy.RELIABLE if a.qos == "reliable" else ReliabilityPolicy.BEST_EFFORT
    pose_type = Odometry if a.type == "odometry" else PoseStamped
    pose_pub = node.create_publisher(pose_type, topic, QoSProfile(depth=10, reliability=rel, history=HistoryPolicy.KEEP_LAST))
    tx_pub = node.create_publisher(Payload, f"/v2x/{a.id}/tx", 100)
    rep = {"id": a.id, "topic": topic, "qos": a.qos, "poses": 0, "payloads": [], "rx_senders": {},
           "rx_payloads": [], "watch": a.watch, "watch_payloads": [], "watch_beacons_from_us": 0,
           "states": [], "max_state_error_m": 0.0, "clock_seen": False, "faulty_poses": {}}
    own_id = [None]

    def on_rx(m):
        for f in m.frames:
            s = str(f.frame.sender)
            rep["rx_senders"][s] = rep["rx_senders"].get(s, 0) + 1
            if f.frame.kind == KIND_PAYLOAD:
                rep["rx_payloads"].append(bytes(f.payload).hex())

    def on_watch(m):
        for f in m.frames:
            if own_id[0] is not None and f.frame.origin == own_id[0]:
                if f.frame.kind == KIND_PAYLOAD:
                    rep["watch_payloads"].append(bytes(f.payload).hex())
                else:
                    rep["watch_beacons_from_us"] += 1

    def on_state(m):
        own_id[0] = m.node
        t = m.stamp.sec + m.stamp.nanosec * 1e-9
        x, y, _, _ = path(a.path, t, a.speed, a.radius)
        # The scenario's transform for this vehicle is the identity in the shipped demo;
        # a test passes its own and checks the state itself.
        err = math.hypot(m.position.x - x, m.position.y - y)
        rep["states"].append([t, m.position.x, m.position.y])
        if t > 0.5:
            rep["max_state_error_m"] = max(rep["max_state_error_m"], err)

    node.create_subscription(RxFrames, f"/v2x/{a.id}/rx", on_rx, 100)
    node.create_subscription(NodeState, f"/v2x/{a.id}/state", on_state, 100)
    if a.watch:
        node.create_subscription(RxFrames, f"/v2x/{a.watch}/rx", on_watch, 100)

    wall = Clock(clock_type=ClockType.STEADY_TIME)
    last_clock = [None, time.monotonic()]  # last sim time seen, when it last advanced

    def sim_now():
        ns = node.get_clock().now().nanoseconds
        if ns != last_clock[0]:
            last_clock[0], last_clock[1] = ns, time.monotonic()
            rep["clock_seen"] = rep["clock_seen"] or ns > 0
        return ns

    def publish_pose():
        ns = sim_now()
        t = ns * 1e-9
        if a.begin_at is not None and t < a.begin_at:
            return
        x, y, yaw, v = path(a.path, t, a.speed, a.radius)
        frame, stamp_ns = "map", ns
        for kind, lo, hi in faults:
            if lo <= t < hi:
                rep["faulty_poses"][kind] = rep["faulty_poses"].get(kind, 0) + 1
                if kind == "teleport":
                    x += 10_000.0
                elif kind == "frame":
                    frame = "odom"
                elif kind == "stamp_back":
                    stamp_ns = max(ns - 5_000_000_000, 0)
                elif kind == "fast":
                    v = 100.0
        m = pose_type()
        m.header.stamp.sec, m.header.stamp.nanosec = stamp_ns // 1_000_000_000, stamp_ns % 1_000_000_000
        m.header.frame_id = frame
        pose = m.pose.pose if a.type == "odometry" else m.pose
        pose.position.x, pose.position.y = x, y
        pose.orientation.z, pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        if a.type == "odometry":
            m.child_frame_id = "base_link"
            m.twist.twist.linear.x = v  # body frame (REP 105): forward
        pose_pub.publish(m)
        rep["poses"] += 1

    def send_payload():
        if a.begin_at is not None and sim_now() * 1e-9 < a.begin_at:
            return
        n = len(rep["payloads"])
        body = f"{a.id}:{n}:".encode()
        data = (body + bytes((n + i) % 256 for i in range(a.payload_bytes)))[: max(a.payload_bytes, len(body))]
        tx_pub.publish(Payload(data=list(data), size_on_air_bytes=a.size_on_air))
        rep["payloads"].append(data.hex())

    node.create_timer(1.0 / a.rate, publish_pose, clock=wall)
    if a.payload_every > 0:
        node.create_timer(a.payload_every, lambda: rep["clock_seen"] and send_payload(), clock=wall)

    start = time.monotonic()
    try:
        while rclpy.ok():
            rclpy.spin_once(node, timeout_sec=0.05)
            idle = time.monotonic() - last_clock[1]
            if rep["clock_seen"] and idle > 3.0:
                break  # the run is over: /clock stopped
            if time.monotonic() - start > a.timeout:
                print(f"{a.id}: giving up after {a.timeout} s", file=sys.stderr)
                break
    except KeyboardInterrupt:
        pass
    print(f"{a.id}: {rep['poses']} poses on {topic} ({a.qos}), {len(rep['payloads'])} payloads sent, "
          f"frames from {len(rep['rx_senders'])} senders decoded, {len(rep['states'])} states, "
          f"max state error {rep['max_state_error_m']:.3f} m")
    if a.report:
        with open(a.report, "w") as f:
            json.dump(rep, f)
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == "__main__":
    main()
