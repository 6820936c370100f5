#!/usr/bin/env python3
"""Runs the shared validation scenario in ns-3.44 (PyPI ns3==3.44.post0, through cppyy).

Input: a JSON setup written by tests/peers/ns3/validate.py (positions, the beacon
schedule v2x-emu generated, the radio's thresholds, the variant). Output: the decodes,
one "receiver origin msg" line each, and a JSON line with the counts and the CPU time.
"""
import json
import os
import resource
import sys
import time


def main():
    setup_path, decodes_path = sys.argv[1], sys.argv[2]
    setup = json.load(open(setup_path))
    t0 = time.process_time()
    from ns import ns  # noqa: E402  (the import JIT-compiles ns-3's headers)
    import cppyy

    here = os.path.dirname(os.path.abspath(__file__))
    cppyy.cppdef(open(os.path.join(here, "scenario.cc")).read())
    v = cppyy.gbl.v2xval
    t_jit = time.process_time() - t0

    s = v.Setup()
    vec_d, vec_u = cppyy.gbl.std.vector["double"], cppyy.gbl.std.vector["unsigned int"]
    s.x = vec_d([p[0] for p in setup["positions"]])
    s.y = vec_d([p[1] for p in setup["positions"]])
    s.sOrigin = vec_u([b[0] for b in setup["schedule"]])
    s.sMsg = vec_u([b[1] for b in setup["schedule"]])
    s.sTime = vec_d([b[2] for b in setup["schedule"]])
    for key in ("duration", "payloadBytes", "txPowerDbm", "noiseFigureDb", "lockDbm",
                "sinrThresholdDb", "edThresholdDbm", "ccaSensitivityDbm", "slotUs", "sifsUs", "nakagami", "nist", "stockSinr", "seed"):
        setattr(s, key, setup[key])
    airtime = v.Airtime(setup["payloadBytes"] + 36)
    if abs(airtime - setup["airtime_s"]) > 1e-9:
        sys.exit(f"ns-3's airtime {airtime * 1e6:.1f} us differs from the setup's {setup['airtime_s'] * 1e6:.1f} us")
    t1 = time.process_time()
    tx = v.Run(s)
    t_run = time.process_time() - t1
    v.WriteDecodes(decodes_path)
    v.WriteTransmissions(decodes_path + ".tx")
    print(json.dumps({"transmissions": int(tx), "decodes": int(v.g_rx.size()),
                      "starts_within_1us": int(v.StartsWithin(1e-6)), "starts_within_10us": int(v.StartsWithin(10e-6)),
                      "starts_within_50us": int(v.StartsWithin(50e-6)), "airtime_us": airtime * 1e6,
                      "cpu_jit_s": round(t_jit, 2), "cpu_run_s": round(t_run, 2),
                      "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss // 1024}))


if __name__ == "__main__":
    main()
