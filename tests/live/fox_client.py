#!/usr/bin/env python3
"""A plain WebSocket client of v2x-emu's live view (tests/live.rs runs this).

    fox_client.py URL SECONDS

Connects with the Foxglove SDK subprotocol, reads the server info and the advertised
channels, subscribes to /clock, /v2x/channel/stats, one /rx and one /state topic and
both scene topics, and decodes what arrives for SECONDS: CDR topics with
mcap-ros2-support's decoder built from the advertised ros2msg schema, scenes with
protobuf classes built from the advertised FileDescriptorSet. Prints "ok: ..." or
"FAIL: ..." per check and exits 1 if one failed.
"""
import asyncio
import base64
import json
import struct
import sys
import time

import websockets
from google.protobuf import descriptor_pb2, descriptor_pool, message_factory
from mcap_ros2.decoder import DecoderFactory

failed = 0


def check(cond, what):
    global failed
    print(("ok: " if cond else "FAIL: ") + what, flush=True)
    if not cond:
        failed += 1


class Schema:
    def __init__(self, sid, name, encoding, data):
        self.id, self.name, self.encoding, self.data = sid, name, encoding, data


def proto_class(name, b64):
    fds = descriptor_pb2.FileDescriptorSet.FromString(base64.b64decode(b64))
    pool = descriptor_pool.DescriptorPool()
    for f in fds.file:
        pool.Add(f)
    return message_factory.GetMessageClass(pool.FindMessageTypeByName(name))


async def main(url, seconds):
    deadline = time.time() + 60
    while True:
        try:
            ws = await websockets.connect(url, subprotocols=["foxglove.sdk.v1"], max_size=None)
            break
        except OSError:
            if time.time() > deadline:
                raise
            await asyncio.sleep(0.2)
    async with ws:
        check(ws.subprotocol == "foxglove.sdk.v1", f"subprotocol {ws.subprotocol}")
        channels = {}
        info = None
        end = time.time() + 10
        while time.time() < end and (info is None or len(channels) < 6):
            m = await asyncio.wait_for(ws.recv(), 10)
            if isinstance(m, str):
                j = json.loads(m)
                if j["op"] == "serverInfo":
                    info = j
                elif j["op"] == "advertise":
                    for c in j["channels"]:
                        channels[c["topic"]] = c
        check(info is not None and "time" in info.get("capabilities", []), f"server info with the time capability: {info}")
        want = ["/clock", "/v2x/channel/stats", "/v2x/veh_0/rx", "/v2x/veh_0/state", "/v2x/scene", "/v2x/scene/ranges"]
        check(all(t in channels for t in want), f"advertised {len(channels)} channels, among them {want}")
        decoders = {}
        factory = DecoderFactory()
        subs = []
        for k, t in enumerate(want):
            c = channels[t]
            if c["encoding"] == "cdr":
                check(c["schemaEncoding"] == "ros2msg", f"{t}: cdr with a ros2msg schema ({c['schemaName']})")
                decoders[k + 1] = (t, "cdr", factory.decoder_for("cdr", Schema(k + 1, c["schemaName"], "ros2msg", c["schema"].encode())))
            else:
                check(c["encoding"] == "protobuf", f"{t}: protobuf ({c['schemaName']})")
                decoders[k + 1] = (t, "pb", proto_class(c["schemaName"], c["schema"]))
            subs.append({"id": k + 1, "channelId": c["id"]})
        await ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))
        got = {t: [] for t in want}
        times = []
        end = time.time() + seconds
        while time.time() < end:
            try:
                m = await asyncio.wait_for(ws.recv(), max(0.1, end - time.time()))
            except (asyncio.TimeoutError, websockets.ConnectionClosed):
                break
            if isinstance(m, str):
                continue
            op = m[0]
            if op == 1:
                sub, ts = struct.unpack_from("<IQ", m, 1)
                topic, kind, dec = decoders[sub]
                payload = m[13:]
                got[topic].append((ts, dec(payload) if kind == "cdr" else dec.FromString(payload)))
            elif op == 2:
                times.append(struct.unpack_from("<Q", m, 1)[0])
        for t in want:
            check(len(got[t]) > 0, f"{t}: {len(got[t])} messages decoded")
        check(len(times) > 5 and times == sorted(times), f"{len(times)} time messages, increasing (simulated time)")
        clock = [ts for ts, _ in got["/clock"]]
        check(all(m.clock.sec * 10**9 + m.clock.nanosec == ts for ts, m in got["/clock"]), "clock messages stamped with their log time")
        rx = [f for _, m in got["/v2x/veh_0/rx"] for f in m.frames]
        check(all(f.receiver == 0 for f in rx) and all(f.frame.sender != 0 for f in rx), f"{len(rx)} frames decoded by veh_0 from others")
        st = [m for _, m in got["/v2x/veh_0/state"]]
        check(all(m.node == 0 for m in st) and all(abs(m.position.x) < 2000 for m in st), f"{len(st)} states of veh_0")
        scenes = [m for _, m in got["/v2x/scene"]]
        ids = {e.id for s in scenes for e in s.entities}
        arrows = sum(len(e.arrows) for s in scenes for e in s.entities)
        frames = sum(len(l.points) // 2 for s in scenes for e in s.entities if e.id == "frames" for l in e.lines)
        check("veh_0" in ids and "rsu_0" in ids, f"scene entities for vehicles and RSUs ({len(ids)} ids)")
        check(arrows > 0 and frames > 0, f"{arrows} vehicle arrows and {frames} decoded-frame lines")
        check(all(e.frame_id == "map" for s in scenes for e in s.entities), "every entity in frame map")
        rng = [m for _, m in got["/v2x/scene/ranges"]]
        circles = sum(len(e.lines) for s in rng for e in s.entities)
        check(circles >= 2, f"{circles} range circles")
    print(f"{failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(asyncio.run(main(sys.argv[1], float(sys.argv[2]))))
