#!/usr/bin/env python3
"""Two ETSI stacks as etsi_its_messages' conversion node sees a V2X radio, with rclpy.

It poses two external vehicles, standing (nav_msgs/Odometry on /v2x/<id>/odom). The
first stack publishes a message on /v2x/<sender>/udp/tx as udp_msgs/UdpPacket. The
second listens on /v2x/<receiver>/udp/rx. The stacks run on the emulator's simulated
time (use_sim_time). The report (JSON) says what was sent, what was received, and
whether the receiver got the sender's bytes.

    udp_stack.py --sender ego_a --receiver ego_b --hex 0002... --report r.json
"""

import argparse
import json
import sys
import time

import rclpy
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy

from nav_msgs.msg import Odometry
from udp_msgs.msg import UdpPacket


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sender", default="ego_a")
    ap.add_argument("--receiver", default="ego_b")
    ap.add_argument("--sender-at", default="0,0", help="x,y [m] of the sender (map frame)")
    ap.add_argument("--receiver-at", default="50,0", help="x,y [m] of the receiver")
    ap.add_argument("--hex", required=True, help="the bytes to send (a UdpPacket's data), hex")
    ap.add_argument("--every", type=float, default=0.2, help="send period [s, wall clock]")
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--report", required=True)
    a = ap.parse_args()
    data = bytes.fromhex(a.hex)

    rclpy.init()
    node = Node("udp_stacks", parameter_overrides=[Parameter("use_sim_time", value=True)])
    rel = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST)
    poses = {v: (node.create_publisher(Odometry, f"/v2x/{v}/odom", rel), tuple(map(float, at.split(","))))
             for v, at in ((a.sender, a.sender_at), (a.receiver, a.receiver_at))}
    tx = node.create_publisher(UdpPacket, f"/v2x/{a.sender}/udp/tx", rel)
    rep = {"sent": 0, "received": [], "addresses": [], "ports": [], "matched": False, "clock_seen": False}

    def on_rx(m):
        rep["received"].append(bytes(m.data).hex())
        rep["addresses"].append(m.address)
        rep["ports"].append(m.src_port)
        if bytes(m.data) == data:
            rep["matched"] = True

    node.create_subscription(UdpPacket, f"/v2x/{a.receiver}/udp/rx", on_rx, rel)
    last = [None, time.monotonic()]

    def now_ns():
        ns = node.get_clock().now().nanoseconds
        if ns != last[0]:
            last[0], last[1] = ns, time.monotonic()
            rep["clock_seen"] = rep["clock_seen"] or ns > 0
        return ns

    def publish_poses():
        ns = now_ns()
        for pub, (x, y) in poses.values():
            m = Odometry()
            m.header.stamp.sec, m.header.stamp.nanosec = ns // 1_000_000_000, ns % 1_000_000_000
            m.header.frame_id = "map"
            m.child_frame_id = "base_link"
            m.pose.pose.position.x, m.pose.pose.position.y = x, y
            m.pose.pose.orientation.w = 1.0
            pub.publish(m)

    def send():
        if not rep["clock_seen"]:
            return
        ns = now_ns()
        m = UdpPacket()
        m.header.stamp.sec, m.header.stamp.nanosec = ns // 1_000_000_000, ns % 1_000_000_000
        m.data = list(data)
        tx.publish(m)
        rep["sent"] += 1

    wall = Clock(clock_type=ClockType.STEADY_TIME)
    node.create_timer(0.05, publish_poses, clock=wall)
    node.create_timer(a.every, send, clock=wall)
    start = time.monotonic()
    while rclpy.ok():
        rclpy.spin_once(node, timeout_sec=0.05)
        if rep["clock_seen"] and time.monotonic() - last[1] > 3.0:
            break  # the run is over: /clock stopped
        if time.monotonic() - start > a.timeout:
            print(f"udp stacks: giving up after {a.timeout} s", file=sys.stderr)
            break
    print(f"udp stacks: {rep['sent']} sent on /v2x/{a.sender}/udp/tx, {len(rep['received'])} received on "
          f"/v2x/{a.receiver}/udp/rx, the sender's bytes {'among them' if rep['matched'] else 'NOT among them'}")
    with open(a.report, "w") as f:
        json.dump(rep, f)
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == "__main__":
    main()
