#!/usr/bin/env python3
"""Check a v2x-emu recording with independent readers (tests/bag.rs runs this).

    check_bag.py OUT_DIR [BAG_DIR]

OUT_DIR is the run's --out directory (summary.json, nodes.csv, timeseries.csv), BAG_DIR
its recording (default OUT_DIR/bag). Checks, each printed as "ok: ..." or "FAIL: ...":

* rosbags (its own MCAP reader and CDR decoder, types from the recording's schemas)
  and mcap-ros2-support (another reader and decoder) decode every message, agree on
  every topic's count, on metadata.yaml's counts, and on the content of every message
  of a few topics;
* the numbers match the CSVs: frames on /v2x/<node>/rx per receiver = nodes.csv's
  decoded; state positions = timeseries.csv's x_m, y_m at the same instants; the last
  /v2x/channel/stats = summary.json's frames; /clock ticks every 10 ms;
* the RIHS01 hash in metadata.yaml for each type is the one rosbags computes from the
  schema;
* `pymcap-cli doctor` finds no warning or error, strict message order included.

Exits 1 if any check failed.
"""
import csv
import json
import math
import subprocess
import sys
from collections import Counter, defaultdict
from pathlib import Path

from mcap_ros2.reader import read_ros2_messages
from rosbags.highlevel import AnyReader
from ruamel.yaml import YAML

failed = 0


def check(cond, what):
    global failed
    print(("ok: " if cond else "FAIL: ") + what, flush=True)
    if not cond:
        failed += 1


def close(a, b, tol=1e-9):
    return abs(a - b) <= tol * max(1.0, abs(a), abs(b))


def main():
    out = Path(sys.argv[1])
    bag = Path(sys.argv[2]) if len(sys.argv) > 2 else out / "bag"
    summary = json.loads((out / "summary.json").read_text())
    meta = YAML(typ="safe").load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    meta_counts = {t["topic_metadata"]["name"]: t["message_count"] for t in meta["topics_with_message_count"]}
    meta_hash = {t["topic_metadata"]["type"]: t["topic_metadata"]["type_description_hash"]
                 for t in meta["topics_with_message_count"]}

    # --- rosbags -------------------------------------------------------------------
    rb_counts = Counter()
    rx_frames = Counter()          # receiver name -> frames decoded
    states = {}                    # (node, t_ns) -> (x, y)
    stats = []
    clock = []
    rb_sample = defaultdict(list)  # topic -> list of comparable tuples
    with AnyReader([bag]) as reader:
        check(reader.message_count == meta["message_count"],
              f"rosbags: {reader.message_count} messages, metadata.yaml says {meta['message_count']}")
        last_t = -1
        in_order = True
        for conn, t, raw in reader.messages():
            msg = reader.deserialize(raw, conn.msgtype)
            rb_counts[conn.topic] += 1
            in_order &= t >= last_t
            last_t = t
            if conn.msgtype == "v2x_msgs/msg/RxFrames":
                node = conn.topic.split("/")[2]
                rx_frames[node] += len(msg.frames)
                for f in msg.frames:
                    rb_sample[conn.topic].append((f.index, f.frame.sender, f.frame.msg_id, round(f.sinr_db, 9)))
            elif conn.msgtype == "v2x_msgs/msg/NodeState":
                node = conn.topic.split("/")[2]
                ts = msg.stamp.sec * 1_000_000_000 + msg.stamp.nanosec
                states[(node, ts)] = (msg.position.x, msg.position.y)
                rb_sample[conn.topic].append((ts, msg.n_est, msg.cw, round(msg.position.x, 9)))
            elif conn.msgtype == "v2x_msgs/msg/ChannelStats":
                stats.append(msg)
                rb_sample[conn.topic].append((msg.frames_transmitted, msg.frames_decoded, msg.collisions))
            elif conn.msgtype == "rosgraph_msgs/msg/Clock":
                clock.append(msg.clock.sec * 1_000_000_000 + msg.clock.nanosec)
        check(in_order, "rosbags: messages come in log-time order")
        for typ, h in sorted(meta_hash.items()):
            computed = reader.typestore.hash_rihs01(typ)
            check(computed == h, f"RIHS01 of {typ}: metadata {h[:20]}..., rosbags computes {computed[:20]}...")
    check(dict(rb_counts) == {k: v for k, v in meta_counts.items() if v > 0},
          f"rosbags: per-topic counts equal metadata.yaml's ({len(rb_counts)} topics with messages)")

    # --- mcap-ros2-support -----------------------------------------------------------
    mc_counts = Counter()
    mc_sample = defaultdict(list)
    mcap_files = sorted(bag.glob("*.mcap"))
    check(len(mcap_files) == 1, f"one MCAP file in {bag}")
    for m in read_ros2_messages(str(mcap_files[0])):
        topic = m.channel.topic
        mc_counts[topic] += 1
        msg = m.ros_msg
        if m.schema.name == "v2x_msgs/msg/RxFrames":
            for f in msg.frames:
                mc_sample[topic].append((f.index, f.frame.sender, f.frame.msg_id, round(f.sinr_db, 9)))
        elif m.schema.name == "v2x_msgs/msg/NodeState":
            ts = msg.stamp.sec * 1_000_000_000 + msg.stamp.nanosec
            mc_sample[topic].append((ts, msg.n_est, msg.cw, round(msg.position.x, 9)))
        elif m.schema.name == "v2x_msgs/msg/ChannelStats":
            mc_sample[topic].append((msg.frames_transmitted, msg.frames_decoded, msg.collisions))
    check(mc_counts == rb_counts, f"mcap-ros2-support decodes the same {sum(mc_counts.values())} messages per topic")
    check(mc_sample == rb_sample,
          f"both readers decode the same content ({sum(len(v) for v in rb_sample.values())} frames/samples compared)")

    # --- the CSVs ----------------------------------------------------------------------
    with open(out / "nodes.csv") as f:
        nodes = {r["node"]: int(r["decoded"]) for r in csv.DictReader(f)}
    check(all(rx_frames.get(n, 0) == d for n, d in nodes.items()) and sum(nodes.values()) > 0,
          f"frames on /v2x/<node>/rx = nodes.csv decoded for all {len(nodes)} nodes ({sum(nodes.values())} frames)")
    check(sum(rx_frames.values()) == summary["frames"]["decoded"],
          f"frames recorded {sum(rx_frames.values())} = summary.json frames.decoded {summary['frames']['decoded']}")
    with open(out / "timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    picked = rows[:: max(1, len(rows) // 25)]
    bad = []
    for r in picked:
        key = (r["node"], round(float(r["t_s"]) * 1e9))
        p = states.get(key)
        if p is None or not (close(p[0], float(r["x_m"]), 1e-6) and close(p[1], float(r["y_m"]), 1e-6)):
            bad.append((key, p, r["x_m"], r["y_m"]))
    check(len(rows) == sum(v for k, v in rb_counts.items() if k.endswith("/state")),
          f"state messages = timeseries.csv rows ({len(rows)})")
    check(not bad, f"positions at {len(picked)} instants equal timeseries.csv's x_m, y_m {bad[:3]}")
    last = stats[-1]
    check(last.frames_transmitted == summary["frames"]["transmitted"] and last.frames_decoded == summary["frames"]["decoded"]
          and last.collisions == summary["frames"]["collisions"],
          f"last /v2x/channel/stats = summary.json frames ({last.frames_transmitted}, {last.frames_decoded}, {last.collisions})")
    end_ns = round(summary["duration_s"] * 1e9)
    check(clock == list(range(0, end_ns + 1, 10_000_000)), f"/clock every 10 ms from 0 to {end_ns} ns ({len(clock)} ticks)")
    check(len(stats) == end_ns // 100_000_000, f"/v2x/channel/stats every 100 ms ({len(stats)})")
    check(all(math.isnan(s.blr) or 0.0 <= s.blr <= 1.0 for s in stats), "stats BLR in [0, 1] or NaN")

    # --- pymcap-cli doctor ------------------------------------------------------------
    d = subprocess.run(["pymcap-cli", "doctor", "--strict-message-order", "--format", "jsonl", str(mcap_files[0])],
                       capture_output=True, text=True)
    findings = []
    for line in d.stdout.splitlines():
        try:
            findings.append(json.loads(line))
        except json.JSONDecodeError:
            pass
    serious = [f for f in findings if str(f.get("severity", "")).lower() in ("warning", "error")]
    check(d.returncode == 0 and not serious,
          f"pymcap-cli doctor: exit {d.returncode}, {len(serious)} warnings/errors {serious[:2]} {d.stderr[-300:]}")

    print(f"{failed} failed")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
