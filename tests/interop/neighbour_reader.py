#!/usr/bin/env python3
"""A Cyclone DDS reader of /clock on one domain, for the domain-isolation tests
(tests/ros2_transport.rs).

    neighbour_reader.py DOMAIN MAX_AUTO_PARTICIPANT_INDEX SECONDS

Unicast discovery to 127.0.0.1 only, probing participant indexes up to
MAX_AUTO_PARTICIPANT_INDEX: with 100 (the tests' peers) the probes stay inside the
domain's own port range; with 120 they reach the next domain's discovery port
(7410 + 250·d + 2·120 = 7400 + 250·(d + 1)), as a user's Cyclone with a long peer list
would. Prints one JSON line: the /clock samples read and how often /clock went back.
"""
import json
import os
import sys
import time
from dataclasses import dataclass, field

domain, max_index, seconds = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3])
os.environ["CYCLONEDDS_URI"] = f"""<CycloneDDS><Domain id="any"><General>
<Interfaces><NetworkInterface name="lo"/></Interfaces><AllowMulticast>false</AllowMulticast>
</General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>{max_index}</MaxAutoParticipantIndex>
<Peers><Peer address="127.0.0.1"/></Peers></Discovery></Domain></CycloneDDS>"""

from cyclonedds.core import Policy, Qos  # noqa: E402
from cyclonedds.domain import DomainParticipant  # noqa: E402
from cyclonedds.idl import IdlStruct  # noqa: E402
from cyclonedds.idl import types as t  # noqa: E402
from cyclonedds.sub import DataReader  # noqa: E402
from cyclonedds.topic import Topic  # noqa: E402


@dataclass
class Time(IdlStruct, typename="builtin_interfaces::msg::dds_::Time_"):
    sec: t.int32 = 0
    nanosec: t.uint32 = 0


@dataclass
class Clock(IdlStruct, typename="rosgraph_msgs::msg::dds_::Clock_"):
    clock: Time = field(default_factory=Time)


dp = DomainParticipant(domain)
reader = DataReader(dp, Topic(dp, "rt/clock", Clock), qos=Qos(Policy.Reliability.BestEffort))
samples, back, last = 0, 0, None
end = time.monotonic() + seconds
while time.monotonic() < end:
    for m in reader.take(N=1000):
        if not hasattr(m, "clock"):
            continue  # an invalid sample (a writer gone)
        ns = m.clock.sec * 1_000_000_000 + m.clock.nanosec
        if last is not None and ns < last:
            back += 1
        last = ns
        samples += 1
    time.sleep(0.02)
print(json.dumps({"domain": domain, "samples": samples, "clock_went_back": back}), flush=True)
