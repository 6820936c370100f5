#!/usr/bin/env python3
"""An rclpy observer of a v2x-emu run: real rcl on Fast DDS, with the v2x_msgs types
colcon generated from msg/.

It decodes every user-facing topic (/clock, /v2x/<node>/rx, /v2x/<node>/state,
/v2x/channel/stats, and the RViz scene on /v2x/markers) and finds every node and topic type through rclpy's graph API,
which is what `ros2 node list` and `ros2 topic list -t` print. It checks what it saw
and exits 1 naming each failed check.

    observer.py --nodes veh_0,veh_1,ego,rsu_0 --external ego --seconds 6 [--report FILE]
"""

import argparse
import json
import math
import sys
import time

import rclpy
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy

from rosgraph_msgs.msg import Clock
from v2x_msgs.msg import ChannelStats, NodeState, RxFrames
from visualization_msgs.msg import MarkerArray


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nodes", required=True, help="comma-separated node names of the scenario")
    ap.add_argument("--external", default="", help="external vehicles among them")
    ap.add_argument("--pose-topic", default="", help="the external vehicle's pose topic and type, TOPIC=TYPE")
    ap.add_argument("--seconds", type=float, default=6.0, help="how long to watch [s, wall clock]")
    ap.add_argument("--report")
    a = ap.parse_args()
    names = [n for n in a.nodes.split(",") if n]
    externals = [n for n in a.external.split(",") if n]

    rclpy.init()
    node = Node("observer")
    be = QoSProfile(depth=100, reliability=ReliabilityPolicy.BEST_EFFORT, history=HistoryPolicy.KEEP_LAST)
    seen = {"clock": [], "stats": [], "rx": {n: 0 for n in names}, "state": {n: 0 for n in names},
            "bad": [], "graph_nodes": [], "graph_topics": {}, "markers": 0, "marker_ns": [], "marker_frames": []}

    def on_markers(m):
        seen["markers"] += 1
        for mk in m.markers:
            if mk.ns not in seen["marker_ns"]:
                seen["marker_ns"].append(mk.ns)
            if mk.header.frame_id not in seen["marker_frames"]:
                seen["marker_frames"].append(mk.header.frame_id)
            if mk.ns == "frames" and len(mk.points) != len(mk.colors):
                seen["bad"].append(f"markers: {len(mk.points)} points, {len(mk.colors)} colours")

    def on_clock(m):
        seen["clock"].append(m.clock.sec + m.clock.nanosec * 1e-9)

    def on_stats(m):
        seen["stats"].append(m.frames_transmitted)
        if not (0.0 <= m.cbr <= 1.0):
            seen["bad"].append(f"stats: cbr {m.cbr} outside [0, 1]")

    def on_rx(name):
        def f(m):
            seen["rx"][name] += len(m.frames)
            for fr in m.frames:
                if not (math.isfinite(fr.sinr_db) and fr.frame.air_bytes > 0):
                    seen["bad"].append(f"{name}/rx: sinr {fr.sinr_db}, air_bytes {fr.frame.air_bytes}")
                if fr.frame.kind == 2 and len(fr.payload) == 0:
                    seen["bad"].append(f"{name}/rx: a payload frame without its bytes")
        return f

    def on_state(name):
        def f(m):
            seen["state"][name] += 1
            if not (math.isfinite(m.position.x) and m.beacon_rate_hz >= 0.0):
                seen["bad"].append(f"{name}/state: position {m.position.x}, rate {m.beacon_rate_hz}")
        return f

    node.create_subscription(Clock, "/clock", on_clock, be)
    node.create_subscription(ChannelStats, "/v2x/channel/stats", on_stats, 10)
    node.create_subscription(MarkerArray, "/v2x/markers", on_markers, 10)
    for n in names:
        node.create_subscription(RxFrames, f"/v2x/{n}/rx", on_rx(n), 100)
        node.create_subscription(NodeState, f"/v2x/{n}/state", on_state(n), be)

    t0 = time.time()
    while time.time() - t0 < a.seconds:
        rclpy.spin_once(node, timeout_sec=0.05)
        if time.time() - t0 > a.seconds / 2 and not seen["graph_nodes"]:
            # The graph, mid-run: `ros2 node list` and `ros2 topic list -t`.
            seen["graph_nodes"] = sorted(f"{ns.rstrip('/')}/{n}" for n, ns in node.get_node_names_and_namespaces())
            seen["graph_topics"] = {t: ty for t, ty in node.get_topic_names_and_types()}

    fails = []

    def check(ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            fails.append(what)

    check(len(seen["clock"]) > 10, f"/clock decoded ({len(seen['clock'])} samples)")
    check(seen["clock"] == sorted(seen["clock"]), "/clock never goes back")
    check(len(seen["stats"]) > 3, f"/v2x/channel/stats decoded ({len(seen['stats'])} samples)")
    for n in names:
        check(seen["rx"][n] > 0, f"/v2x/{n}/rx decoded ({seen['rx'][n]} frames)")
        check(seen["state"][n] > 0, f"/v2x/{n}/state decoded ({seen['state'][n]} samples)")
    check(seen["markers"] > 3, f"/v2x/markers decoded ({seen['markers']} arrays)")
    check(all(ns in seen["marker_ns"] for ns in ["area", "vehicles", "rsus", "labels", "frames"]),
          f"marker namespaces {seen['marker_ns']}")
    check(seen["marker_frames"] == ["map"], f"markers in frame map {seen['marker_frames']}")
    check(not seen["bad"], f"every decoded field in range {seen['bad'][:3]}")
    gn = seen["graph_nodes"]
    for n in ["channel"] + names:
        check(f"/v2x/{n}" in gn, f"node /v2x/{n} in the graph")
    gt = seen["graph_topics"]
    want = {"/clock": "rosgraph_msgs/msg/Clock", "/v2x/channel/stats": "v2x_msgs/msg/ChannelStats",
            "/v2x/uplink": "v2x_msgs/msg/Uplink", "/v2x/scenario": "v2x_msgs/msg/Scenario",
            "/v2x/markers": "visualization_msgs/msg/MarkerArray"}
    for n in names:
        want[f"/v2x/{n}/rx"] = "v2x_msgs/msg/RxFrames"
        want[f"/v2x/{n}/state"] = "v2x_msgs/msg/NodeState"
        want[f"/v2x/{n}/downlink"] = "v2x_msgs/msg/Downlink"
    for e in externals:
        want[f"/v2x/{e}/tx"] = "v2x_msgs/msg/Payload"
    if a.pose_topic:
        topic, ty = a.pose_topic.split("=")
        want[topic] = ty
    for topic, ty in want.items():
        check(ty in gt.get(topic, []), f"topic {topic} [{ty}] in the graph (found {gt.get(topic)})")
    print(f"observer: {len(gn)} nodes and {len(gt)} topics in the graph; {len(fails)} checks failed")
    if a.report:
        with open(a.report, "w") as f:
            json.dump(seen, f)
    node.destroy_node()
    rclpy.try_shutdown()
    sys.exit(1 if fails else 0)


if __name__ == "__main__":
    main()
