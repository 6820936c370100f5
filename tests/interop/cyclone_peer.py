#!/usr/bin/env python3
"""An independent DDS peer (Eclipse Cyclone DDS for Python) against a v2x-emu run.

It starts `v2x-emu run --transport ros2` itself, then, while the emulation runs:
  * subscribes to /v2x/veh_0/rx and /clock with types written from msg/*.msg,
    decodes them and checks the values make sense;
  * reads ros_discovery_info and checks the /v2x/... nodes are there (what
    `ros2 node list` shows);
  * with --attack, publishes forged uplinks on /v2x/uplink: an unknown node id,
    a real node id from a foreign writer, malformed fields, and a flood, which the
    emulator must count and drop without its results changing.

Run it inside ../shared/tools/lo-netns. Prints "interop: N passed, M failed".
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field

# Unicast discovery goes to 7400 + 250·domain + 10 + 2·index for every index up to
# MaxAutoParticipantIndex: at most 119, or the probes reach the next domain's ports
# (7400 + 250·(domain + 1) onwards) and this peer discovers, and reads, another test's
# run there (seen: a run on domain 17 beside this peer on 16).
CYCLONE_XML = """<CycloneDDS><Domain id="any"><General>
<Interfaces><NetworkInterface name="lo"/></Interfaces><AllowMulticast>false</AllowMulticast>
</General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>100</MaxAutoParticipantIndex>
<Peers><Peer address="127.0.0.1"/></Peers></Discovery></Domain></CycloneDDS>"""
os.environ.setdefault("CYCLONEDDS_URI", CYCLONE_XML)

from cyclonedds.core import Policy, Qos  # noqa: E402
from cyclonedds.domain import DomainParticipant  # noqa: E402
from cyclonedds.idl import IdlStruct  # noqa: E402
from cyclonedds.idl import types as t  # noqa: E402
from cyclonedds.pub import DataWriter  # noqa: E402
from cyclonedds.sub import DataReader  # noqa: E402
from cyclonedds.topic import Topic  # noqa: E402
from cyclonedds.util import duration  # noqa: E402


def ros(pkg, name):
    return f"{pkg}::msg::dds_::{name}_"


# --- types written from the .msg files -------------------------------------------
@dataclass
class Time(IdlStruct, typename=ros("builtin_interfaces", "Time")):
    sec: t.int32 = 0
    nanosec: t.uint32 = 0


@dataclass
class Point(IdlStruct, typename=ros("geometry_msgs", "Point")):
    x: t.float64 = 0.0
    y: t.float64 = 0.0
    z: t.float64 = 0.0


@dataclass
class Vector3(IdlStruct, typename=ros("geometry_msgs", "Vector3")):
    x: t.float64 = 0.0
    y: t.float64 = 0.0
    z: t.float64 = 0.0


@dataclass
class Clock(IdlStruct, typename=ros("rosgraph_msgs", "Clock")):
    clock: Time = field(default_factory=Time)


@dataclass
class Frame(IdlStruct, typename=ros("v2x_msgs", "Frame")):
    sender: t.uint32 = 0
    kind: t.uint8 = 0
    origin: t.uint32 = 0
    msg_id: t.uint32 = 0
    gen_time: Time = field(default_factory=Time)
    attempt: t.uint8 = 0
    air_bytes: t.uint32 = 0
    position: Point = field(default_factory=Point)
    speed_mps: t.float64 = 0.0
    heading_rad: t.float64 = 0.0


@dataclass
class RxFrame(IdlStruct, typename=ros("v2x_msgs", "RxFrame")):
    index: t.uint64 = 0
    stamp: Time = field(default_factory=Time)
    receiver: t.uint32 = 0
    frame: Frame = field(default_factory=Frame)
    rx_power_dbm: t.float64 = 0.0
    sinr_db: t.float64 = 0.0
    distance_m: t.float64 = 0.0
    los: bool = False
    payload: t.sequence[t.uint8] = field(default_factory=list)


@dataclass
class RxFrames(IdlStruct, typename=ros("v2x_msgs", "RxFrames")):
    stamp: Time = field(default_factory=Time)
    receiver: t.uint32 = 0
    frames: t.sequence[RxFrame] = field(default_factory=list)


@dataclass
class Kinematics(IdlStruct, typename=ros("v2x_msgs", "Kinematics")):
    stamp: Time = field(default_factory=Time)
    position: Point = field(default_factory=Point)
    velocity: Vector3 = field(default_factory=Vector3)


@dataclass
class ExternalInput(IdlStruct, typename=ros("v2x_msgs", "ExternalInput")):
    kind: t.uint8 = 0
    position: Point = field(default_factory=Point)
    velocity: Vector3 = field(default_factory=Vector3)
    payload: t.sequence[t.uint8] = field(default_factory=list)
    air_bytes: t.uint32 = 0
    dropped: bool = False
    reason: t.uint8 = 0
    samples: t.uint32 = 0


@dataclass
class TxRequest(IdlStruct, typename=ros("v2x_msgs", "TxRequest")):
    req_id: t.uint64 = 0
    frame: Frame = field(default_factory=Frame)
    tx_power_dbm: t.float64 = 0.0
    aifs_ns: t.uint64 = 0
    backoff_slots: t.uint32 = 0
    cw: t.uint32 = 0
    payload: t.sequence[t.uint8] = field(default_factory=list)


@dataclass
class Generated(IdlStruct, typename=ros("v2x_msgs", "Generated")):
    msg_id: t.uint32 = 0
    gen_time: Time = field(default_factory=Time)


@dataclass
class NodeState(IdlStruct, typename=ros("v2x_msgs", "NodeState")):
    stamp: Time = field(default_factory=Time)
    node: t.uint32 = 0
    position: Point = field(default_factory=Point)
    velocity: Vector3 = field(default_factory=Vector3)
    n_est: t.uint32 = 0
    cw: t.uint32 = 0
    beacon_rate_hz: t.float64 = 0.0
    tx_power_dbm: t.float64 = 0.0
    queue_len: t.uint32 = 0
    dropped: t.uint32 = 0


@dataclass
class Uplink(IdlStruct, typename=ros("v2x_msgs", "Uplink")):
    run_id: str = ""
    node: t.uint32 = 0
    seq: t.uint64 = 0
    kind: t.uint8 = 0
    stamp: Time = field(default_factory=Time)
    has_next_event: bool = False
    next_event: Time = field(default_factory=Time)
    reactivity: t.uint8 = 0
    on_tx_end: t.uint8 = 0
    on_tx_end_timer_ns: t.uint64 = 0
    reactivity_after_tx_end: t.uint8 = 0
    timer_unless_relayed: bool = False
    timer_msg_id: t.uint32 = 0
    forged_downlinks: t.uint32 = 0
    anomalies: t.uint32 = 0
    inputs: t.sequence[ExternalInput] = field(default_factory=list)
    kinematics: t.sequence[Kinematics] = field(default_factory=list)
    cancel_tx: t.sequence[t.uint64] = field(default_factory=list)
    tx: t.sequence[TxRequest] = field(default_factory=list)
    generated: t.sequence[Generated] = field(default_factory=list)
    states: t.sequence[NodeState] = field(default_factory=list)
    auth: t.sequence[t.uint8] = field(default_factory=list)


@dataclass
class Scenario(IdlStruct, typename=ros("v2x_msgs", "Scenario")):
    run_id: str = ""
    version: str = ""
    config_json: str = ""
    vehicles: t.uint32 = 0
    rsus: t.uint32 = 0
    auth: t.sequence[t.uint8] = field(default_factory=list)


@dataclass
class Gid(IdlStruct, typename="rmw_dds_common::msg::dds_::Gid_"):
    data: t.array[t.uint8, 16] = field(default_factory=lambda: [0] * 16)


@dataclass
class NodeEntitiesInfo(IdlStruct, typename="rmw_dds_common::msg::dds_::NodeEntitiesInfo_"):
    node_namespace: str = ""
    node_name: str = ""
    reader_gid_seq: t.sequence[Gid] = field(default_factory=list)
    writer_gid_seq: t.sequence[Gid] = field(default_factory=list)


@dataclass
class ParticipantEntitiesInfo(IdlStruct, typename="rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_"):
    gid: Gid = field(default_factory=Gid)
    node_entities_info_seq: t.sequence[NodeEntitiesInfo] = field(default_factory=list)


def secs(tm):
    return tm.sec + tm.nanosec * 1e-9


class Checks:
    def __init__(self):
        self.passed = 0
        self.failed = 0

    def check(self, ok, what):
        if ok:
            self.passed += 1
            print(f"  ok   {what}")
        else:
            self.failed += 1
            print(f"  FAIL {what}")


def main():
    sys.stdout.reconfigure(line_buffering=True)
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True, help="path to the v2x-emu binary")
    ap.add_argument("--vehicles", type=int, default=20)
    ap.add_argument("--duration", type=float, default=10.0)
    ap.add_argument("--pace", default="2")
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("--attack", action="store_true", help="also publish forged uplinks")
    ap.add_argument("--out", default=None)
    ap.add_argument("--secured-run", metavar="KEYSTORE", default=None,
                    help="run v2x-emu with DDS Security from KEYSTORE (this peer has no credentials): "
                         "check that it reads nothing and its forged uplinks change nothing")
    a = ap.parse_args()
    rsus = 4
    nodes = a.vehicles + rsus
    out = a.out or tempfile.mkdtemp(prefix="v2x-interop-")
    os.makedirs(out, exist_ok=True)

    dp = DomainParticipant(int(os.environ.get("ROS_DOMAIN_ID", "0")))
    rel = Qos(Policy.Reliability.Reliable(duration(seconds=1)), Policy.History.KeepLast(1000))
    rx_reader = DataReader(dp, Topic(dp, "rt/v2x/veh_0/rx", RxFrames), qos=rel)
    clock_reader = DataReader(dp, Topic(dp, "rt/clock", Clock), qos=rel)
    disc_qos = Qos(
        Policy.Reliability.Reliable(duration(seconds=1)),
        Policy.Durability.TransientLocal,
        Policy.History.KeepLast(1),
    )
    disc_reader = DataReader(dp, Topic(dp, "ros_discovery_info", ParticipantEntitiesInfo), qos=disc_qos)
    scenario_reader = DataReader(dp, Topic(dp, "rt/v2x/scenario", Scenario), qos=disc_qos)
    writer = None
    if a.attack:
        writer = DataWriter(dp, Topic(dp, "rt/v2x/uplink", Uplink), qos=rel)

    cmd = [a.bin, "run", "--transport", "ros2", "--vehicles", str(a.vehicles), "--duration", str(a.duration),
           "--seed", str(a.seed), "--pace", a.pace, "--out", out, "--quiet"]
    errlog = open(os.path.join(out, "stderr.log"), "w+")
    env = dict(os.environ)
    if a.secured_run:
        env.update(ROS_SECURITY_KEYSTORE=a.secured_run, ROS_SECURITY_ENABLE="true", ROS_SECURITY_STRATEGY="Enforce")
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=errlog, text=True, env=env)
    frames, clocks, node_names, scenarios = [], [], set(), []
    forged = 0
    t0 = time.time()
    while proc.poll() is None and time.time() - t0 < 300:
        for m in rx_reader.take(N=1000):
            if isinstance(m, RxFrames):
                frames.extend(m.frames)
        for m in clock_reader.take(N=1000):
            if isinstance(m, Clock):
                clocks.append(secs(m.clock))
        for m in scenario_reader.take(N=10):
            if isinstance(m, Scenario):
                scenarios.append(m)
        for m in disc_reader.take(N=100):
            if isinstance(m, ParticipantEntitiesInfo):
                for n in m.node_entities_info_seq:
                    node_names.add(n.node_namespace.rstrip("/") + "/" + n.node_name)
        if writer is not None and (scenarios or a.secured_run) and time.time() - t0 > 1.0 and forged < 3000:
            # With the run's real id (read from /v2x/scenario; a guess when the run is
            # secured and the scenario cannot be read): an unknown node id; a real id
            # from our (foreign) writer; a malformed frame kind and a NaN power; a hello
            # for a node that is already hosted; then a flood of the same.
            rid = scenarios[-1].run_id if scenarios else "0000000000000000"
            bad = [
                Uplink(run_id=rid, node=nodes + 7, seq=1, kind=1),
                Uplink(run_id=rid, node=3, seq=5, kind=1, has_next_event=True, next_event=Time(0, 1)),
                Uplink(run_id=rid, node=2, seq=9, kind=1, tx=[TxRequest(req_id=1, frame=Frame(sender=2, kind=9), tx_power_dbm=float("nan"))]),
                Uplink(run_id=rid, node=0, seq=0, kind=0),
                Uplink(run_id="another-run", node=1, seq=3, kind=1),
            ]
            for _ in range(50):
                for b in bad:
                    writer.write(b)
                    forged += 1
        time.sleep(0.02)
    try:
        proc.wait(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
    errlog.seek(0)
    stderr = errlog.read()
    for m in rx_reader.take(N=10000):
        if isinstance(m, RxFrames):
            frames.extend(m.frames)

    c = Checks()
    if a.secured_run:
        print(f"interop (secured run, no credentials): {len(frames)} frames on /v2x/veh_0/rx, {len(clocks)} /clock, "
              f"{len(scenarios)} scenarios, {len(node_names)} nodes seen, {forged} forged uplinks sent"
              + (f" (scenario {scenarios[-1].run_id}: {scenarios[-1].vehicles} vehicles)" if scenarios else ""))
        c.check(proc.returncode == 0, f"v2x-emu exited 0 (got {proc.returncode}; stderr tail: {stderr[-300:]!r})")
        c.check(not frames and not clocks and not scenarios, "a peer without credentials reads nothing")
        c.check(not any(n.startswith("/v2x/") for n in node_names), "nor learns the node graph")
        c.check(forged > 0, "it did send forged uplinks")
        tr = json.load(open(os.path.join(out, "transport.json")))
        c.check(tr["unknown_node"] == 0 and tr["foreign_writer"] == 0 and tr["other_run"] == 0,
                f"none of them reached the channel ({tr['unknown_node']} unknown id, {tr['foreign_writer']} foreign writer, {tr['other_run']} other run)")
        s = json.load(open(os.path.join(out, "summary.json")))
        ref = os.path.join(out, "direct")
        subprocess.run([a.bin, "run", "--transport", "direct", "--vehicles", str(a.vehicles), "--duration",
                        str(a.duration), "--seed", str(a.seed), "--out", ref, "--quiet"], check=True)
        d = json.load(open(os.path.join(ref, "summary.json")))
        strip = lambda x: {k: v for k, v in x.items() if k not in ("wall_time_s", "transport")}
        c.check(strip(s) == strip(d), "the secured run's results equal the direct transport's")
        print(f"interop: {c.passed} passed, {c.failed} failed")
        return 0 if c.failed == 0 else 1
    print(f"interop: {len(frames)} frames on /v2x/veh_0/rx, {len(clocks)} /clock samples, "
          f"{len(node_names)} nodes in ros_discovery_info, {forged} forged uplinks sent")
    c.check(proc.returncode == 0, f"v2x-emu exited 0 (got {proc.returncode}; stderr tail: {stderr[-300:]!r})")
    c.check(len(frames) > 50, "decoded frames arrive on /v2x/veh_0/rx")
    c.check(all(f.receiver == 0 for f in frames), "every frame is for receiver 0")
    c.check(all(0 <= f.frame.sender < nodes and f.frame.sender != 0 for f in frames), "sender ids exist and are not the receiver")
    c.check(all(f.frame.origin < a.vehicles for f in frames), "origins are vehicles")
    c.check(all(f.frame.kind in (0, 1) for f in frames), "frame kinds are beacon or relay")
    c.check(all(f.frame.air_bytes == 300 and len(f.payload) == 0 for f in frames), "beacons and relays are 300 bytes on air, without payload")
    c.check(all(f.frame.kind == 1 or f.frame.sender == f.frame.origin for f in frames), "beacons come from their origin")
    c.check(all(f.frame.kind == 0 or f.frame.sender >= a.vehicles for f in frames), "relays come from RSUs")
    c.check(all(-120.0 <= f.rx_power_dbm <= 30.0 for f in frames), "rx power within [-120, 30] dBm")
    c.check(all(math.isfinite(f.sinr_db) and f.sinr_db >= 5.0 - 1e-9 for f in frames), "SINR finite and >= the 5 dB threshold")
    c.check(all(0.0 <= f.distance_m <= 2 * 250.0 + 1 for f in frames), "distances within the area")
    c.check(all(abs(f.frame.position.x) <= 251 and abs(f.frame.position.y) <= 251 for f in frames), "beacon positions inside the area")
    idx = [f.index for f in frames]
    c.check(idx == sorted(idx) and len(set(idx)) == len(idx), "delivery indices strictly increase")
    st = [secs(f.stamp) for f in frames]
    c.check(st == sorted(st) and (not st or 0 <= st[0] and st[-1] <= a.duration), "frame stamps increase within the run")
    c.check(len(clocks) > 10, "/clock samples arrive")
    c.check(all(b >= a_ for a_, b in zip(clocks, clocks[1:])), "/clock never goes back")
    c.check(bool(clocks) and clocks[-1] >= a.duration * 0.9, "/clock reaches the end of the run")
    want = {"/v2x/channel", "/v2x/veh_0", f"/v2x/veh_{a.vehicles - 1}", "/v2x/rsu_0", "/v2x/rsu_3"}
    c.check(want <= node_names, f"ros_discovery_info lists the nodes {sorted(want)} (saw {len(node_names)})")
    c.check(sum(1 for n in node_names if n.startswith("/v2x/")) == nodes + 1, "one ROS 2 node per vehicle and RSU, plus the channel")
    c.check(len(scenarios) >= 1, "the run's scenario arrives on /v2x/scenario (transient local)")
    if scenarios:
        sc = scenarios[-1]
        cfg = json.loads(sc.config_json)
        c.check(sc.vehicles == a.vehicles and sc.rsus == rsus and len(sc.run_id) > 0, f"scenario run {sc.run_id}: {sc.vehicles} vehicles, {sc.rsus} RSUs")
        c.check(cfg["vehicles"]["count"] == a.vehicles and cfg["seed"] == a.seed and cfg["duration_s"] == a.duration,
                "its config_json is the run's complete scenario")
    summary_path = os.path.join(out, "summary.json")
    if os.path.exists(summary_path):
        s = json.load(open(summary_path))
        c.check(s.get("transport") == "ros2" and not s.get("partial"), "summary.json complete, transport ros2")
        if a.attack:
            tr = json.load(open(os.path.join(out, "transport.json")))
            dropped = tr["unknown_node"] + tr["foreign_writer"]
            # (In one process the channel knows every node's writer, so a forged hello is
            # a foreign writer, not a refusal.)
            c.check(tr["unauthenticated"] > 0, f"forged hellos (no run tag) counted and dropped ({tr['unauthenticated']})")
            c.check(tr["unknown_node"] > 0 and tr["foreign_writer"] > 0 and tr["other_run"] > 0,
                    f"forged uplinks counted and dropped ({tr['unknown_node']} unknown id, {tr['foreign_writer']} foreign writer, "
                    f"{tr['other_run']} other run, {tr['refused']} hellos refused)")
            ref = os.path.join(out, "direct")
            subprocess.run([a.bin, "run", "--transport", "direct", "--vehicles", str(a.vehicles), "--duration",
                            str(a.duration), "--seed", str(a.seed), "--out", ref, "--quiet"], check=True)
            d = json.load(open(os.path.join(ref, "summary.json")))
            strip = lambda x: {k: v for k, v in x.items() if k not in ("wall_time_s", "transport")}
            c.check(strip(s) == strip(d), "results under attack equal the direct transport's")
    else:
        c.check(False, "summary.json written")
    print(f"interop: {c.passed} passed, {c.failed} failed")
    return 0 if c.failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
