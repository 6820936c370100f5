#!/usr/bin/env python3
"""One 72-byte RTPS packet: a DATA_FRAG submessage claiming a huge sample, sent from no
participant at all to a DDS discovery port (issue 10, item 3).

    datafrag_bomb.py [--domain D] [--host 127.0.0.1] [--port P] [--sample-bytes N] [--count K]

RustDDS 0.15.1 allocates and zero-fills the claimed sample size before any check
(rtps/fragment_assembler.rs, AssemblyBuffer::new), for unknown senders too. v2x-emu's
allocation guard refuses any single allocation over the run's bound, so the process ends
at once, saying so, instead of taking gigabytes.
"""
import argparse
import os
import socket
import struct


def packet(sample_bytes: int) -> bytes:
    prefix = os.urandom(12)
    header = b"RTPS" + bytes([2, 4]) + bytes([0x01, 0x0F]) + prefix
    frag = b"\x00\x01\x00\x00" + bytes(12)  # CDR_LE header + 12 bytes: one fragment
    body = struct.pack(
        "<HH4s4siIIHHI",
        0,  # extraFlags
        28,  # octetsToInlineQos
        bytes([0x00, 0x01, 0x00, 0xC7]),  # readerId: SPDP builtin participant reader
        bytes([0x00, 0x01, 0x00, 0xC2]),  # writerId: SPDP builtin participant writer
        0, 1,  # writerSN
        1,  # fragmentStartingNum
        1,  # fragmentsInSubmessage
        len(frag),  # fragmentSize
        sample_bytes,  # sampleSize: what the receiver allocates
    ) + frag
    sub = struct.pack("<BBH", 0x16, 0x01, len(body)) + body  # DATA_FRAG, little endian
    return header + sub


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--domain", type=int, default=int(os.environ.get("ROS_DOMAIN_ID", "0")))
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--port", type=int, default=None, help="default 7400 + 250 * domain (SPDP multicast port)")
    ap.add_argument("--sample-bytes", type=int, default=3_750_000_000)
    ap.add_argument("--count", type=int, default=1)
    a = ap.parse_args()
    port = a.port if a.port is not None else 7400 + 250 * a.domain
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    for _ in range(a.count):
        p = packet(a.sample_bytes)
        s.sendto(p, (a.host, port))
    print(f"sent {a.count} packet(s) of {len(p)} bytes claiming {a.sample_bytes} bytes to {a.host}:{port}")


if __name__ == "__main__":
    main()
