#!/usr/bin/env python3
"""Viewers that misbehave, against v2x-emu's live view (tests/live.rs runs this).

    stalled_clients.py HOST PORT CLIENTS SECONDS

One viewer connects and sends 2000 messages on a channel it never advertised, while
CLIENTS viewers connect one after the other. Each that gets in reads the
advertised channels, subscribes to every one, and then reads nothing more. After SECONDS, each
stalled viewer tries to read again. Prints one JSON line: how many viewers were
refused at the handshake, how many got in, how many of those found their
connection closed, and how many messages the spammer sent.
"""
import asyncio
import json
import struct
import sys
import time

import websockets

SUBPROTOCOL = "foxglove.sdk.v1"


async def stalled(url, channels_seen):
    try:
        ws = await websockets.connect(url, subprotocols=[SUBPROTOCOL], max_size=None, max_queue=1)
    except Exception as e:
        print(f"refused: {e!r}", file=sys.stderr)
        return "refused", None
    ids = []
    try:
        while len(ids) == 0:
            m = await asyncio.wait_for(ws.recv(), 5)
            if isinstance(m, str):
                j = json.loads(m)
                if j.get("op") == "advertise":
                    ids = [c["id"] for c in j["channels"]]
        subs = [{"id": k, "channelId": c} for k, c in enumerate(ids)]
        await ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))
        channels_seen.append(len(ids))
    except Exception as e:
        print(f"no channels: {e!r}", file=sys.stderr)
        return "refused", None
    return "in", ws


async def spam(url, ready, leave):
    try:
        ws = await websockets.connect(url, subprotocols=[SUBPROTOCOL], max_size=None)
    except Exception as e:
        print(f"spammer refused: {e!r}", file=sys.stderr)
        ready.set()
        return 0
    ready.set()

    async def drain():
        # It reads what it is sent (the errors its messages cause): it floods, it does not stall.
        try:
            async for _ in ws:
                pass
        except Exception:
            pass

    reader = asyncio.create_task(drain())
    sent = 0
    try:
        for _ in range(2000):
            # clientMessageData (opcode 1) on channel 4242, which no one advertised.
            await ws.send(struct.pack("<BI", 1, 4242) + b"x" * 16)
            sent += 1
    except Exception as e:
        print(f"flood ended after {sent}: {e!r}", file=sys.stderr)
    # Keep its place until the others have tried theirs.
    await leave.wait()
    await ws.close()
    reader.cancel()
    return sent


async def main():
    host, port, n, seconds = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
    url = f"ws://{host}:{port}"
    for _ in range(100):
        try:
            r, w = await asyncio.open_connection(host, port)
            w.close()
            break
        except OSError:
            await asyncio.sleep(0.1)
    ready, leave = asyncio.Event(), asyncio.Event()
    spammer = asyncio.create_task(spam(url, ready, leave))
    await ready.wait()
    seen = []
    results = []
    for _ in range(n):
        results.append(await stalled(url, seen))
    leave.set()
    await asyncio.sleep(seconds)
    closed = 0
    for kind, ws in results:
        if kind != "in":
            continue
        try:
            # Drain what was queued; a disconnected viewer ends in ConnectionClosed.
            while True:
                await asyncio.wait_for(ws.recv(), 2)
        except websockets.ConnectionClosed:
            closed += 1
        except asyncio.TimeoutError:
            pass
    sent = await spammer
    print(json.dumps({
        "refused": sum(1 for k, _ in results if k == "refused"),
        "in": sum(1 for k, _ in results if k == "in"),
        "closed": closed,
        "spam_sent": sent,
        "channels": max(seen) if seen else 0,
    }), flush=True)


asyncio.run(main())
