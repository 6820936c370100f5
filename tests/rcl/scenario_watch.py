#!/usr/bin/env python3
"""Watch /v2x/scenario (v2x_msgs/Scenario, reliable, transient local) with rclpy for
--seconds and write, per announcement, how many SUMO ids it lists and how many of them
have a known leave (present_to_s finite) as JSON to --report (tests/rcl.rs)."""

import argparse
import json
import math
import time

import rclpy
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from v2x_msgs.msg import Scenario


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seconds", type=float, default=30.0)
    ap.add_argument("--report", required=True)
    a = ap.parse_args()
    rclpy.init()
    node = rclpy.create_node("scenario_watch")
    seen = []
    qos = QoSProfile(depth=100, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)

    def on(m):
        seen.append({"ids": list(m.sumo_ids), "left": sum(1 for x in m.present_to_s if math.isfinite(x))})

    node.create_subscription(Scenario, "/v2x/scenario", on, qos)
    t0 = time.time()
    while time.time() - t0 < a.seconds:
        rclpy.spin_once(node, timeout_sec=0.1)
    with open(a.report, "w") as f:
        json.dump(seen, f)
    node.destroy_node()
    rclpy.shutdown()


if __name__ == "__main__":
    main()
