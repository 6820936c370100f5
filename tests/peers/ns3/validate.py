#!/usr/bin/env python3
"""v2x-emu beside ns-3.44 on one shared scenario (docs/validation.md).

The scenario: the 80 vehicles of the `baseline` preset at their initial positions, held
static, no RSUs, plain 802.11p broadcast at 10 Hz (CW 15, no retransmissions, no games),
a 10 MHz noise floor, immediate access on an idle medium as 802.11 does, and the
airtime ns-3 gives a 300-byte PSDU at 6 Mb/s (444 us). Both simulators get the same
positions and the same beacon generation instants: v2x-emu draws them, its recording
gives them, ns-3 is scheduled with them. Each then runs its own MAC, PHY and channel,
with its own random numbers, and the decodes of both are counted by this script, one
way: every beacon generated in the window, at every other vehicle.

Variants: `threshold` (no fast fading), `nakagami` (ns-3's NakagamiPropagationLossModel
against ours, same m steps), `threshold-ns3-sinr` (ns-3's own chunk SINR, which misses
interference after a preamble-detection switch: docs/validation.md) and `curve`
(Nakagami with v2x-emu's NIST curve at the minimum SINR against ns-3's
NistErrorRateModel per chunk). The last two are reported, not judged.

Judged, for `threshold` and `nakagami`: overall PRR within 0.5 percentage points, and
every distance bin holding 10 000 attempts or more within 1.5 points. Exit 1 if not.

Run it with the ns-3 Python of tests/peers/ns3/setup.sh:
  target/ns3/venv/bin/python tests/peers/ns3/validate.py [--duration 120] [--markdown FILE]
"""
import argparse
import json
import math
import os
import pathlib
import resource
import statistics
import subprocess
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent.parent
BIN_M = 25.0
MIN_ATTEMPTS = 10_000
TOL_OVERALL_PP = 0.5
TOL_BIN_PP = 1.5

# The radio both sides share (docs/validation.md restates each value).
NOISE_FIGURE_DB = 5.0
NS3_BANDWIDTH_HZ = 10.0e6  # ns-3's noise is over the 10 MHz channel
SNR_TH_DB = 3.3
SINR_TH_DB = 5.0
ED_DBM = -65.0
PSDU_BYTES = 300
AIRTIME_S = 444e-6
RATE_HZ = 10.0
# ns-3's thermal noise: k·T with T = 290 K and k = 1.3803e-23 J/K, per Hz.
NOISE_DENSITY_DBM_HZ = 10 * math.log10(1.3803e-23 * 290 * 1000)


def noise_dbm(bandwidth_hz):
    return NOISE_DENSITY_DBM_HZ + 10 * math.log10(bandwidth_hz) + NOISE_FIGURE_DB

VARIANTS = {
    "threshold": {"fading": "none", "error_model": "threshold", "judged": True, "stock": False},
    "nakagami": {"fading": "nakagami", "error_model": "threshold", "judged": True, "stock": False},
    # ns-3's own chunk SINR, which leaves a frame out of the interference of a stronger
    # one that arrived within the 4 us preamble-detection window after it.
    "threshold-ns3-sinr": {"fading": "none", "error_model": "threshold", "judged": False, "stock": True},
    # v2x-emu's NIST curve at the minimum SINR against ns-3's NistErrorRateModel per chunk.
    "curve": {"fading": "nakagami", "error_model": "curve", "judged": False, "stock": True},
}


def child_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_timed(cmd, **kw):
    before = child_cpu()
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if p.returncode != 0:
        sys.exit(f"{' '.join(map(str, cmd))} failed ({p.returncode}):\n{p.stderr[-3000:]}")
    return p, child_cpu() - before


def baseline_positions(exe, work):
    """The baseline preset's vehicles at t = 0, from its own time series."""
    out = work / "positions"
    run_timed([exe, "run", "--transport", "direct", "--config", ROOT / "config/baseline.toml", "--duration", "3", "--out", out])
    rows = {}
    with open(out / "timeseries.csv") as f:
        head = f.readline().strip().split(",")
        ix = {k: head.index(k) for k in ("t_s", "node", "x_m", "y_m")}
        for line in f:
            c = line.strip().split(",")
            if c[ix["node"]].startswith("veh_") and c[ix["node"]] not in rows:
                rows[c[ix["node"]]] = (float(c[ix["x_m"]]), float(c[ix["y_m"]]))
    return [rows[f"veh_{i}"] for i in range(len(rows))]


def our_config(positions, variant, duration, seed, bandwidth_hz):
    v = VARIANTS[variant]
    pos = ", ".join(f"[{x:.6f}, {y:.6f}]" for x, y in positions)
    return f"""# The shared validation scenario (tests/peers/ns3/validate.py), variant {variant}.
seed = {seed}
duration_s = {duration}

[area]
radius_m = 250.0

[vehicles]
count = {len(positions)}
mobility = "static"
positions = [{pos}]

[rsus]
count = 0

[phy]
beacon_bytes = {PSDU_BYTES}
phy_overhead_us = {AIRTIME_S * 1e6 - PSDU_BYTES * 8 / 6e6 * 1e6:.6f}
bandwidth_hz = {bandwidth_hz}
noise_density_dbm_hz = {NOISE_DENSITY_DBM_HZ:.9f}
noise_figure_db = {NOISE_FIGURE_DB}
snr_threshold_db = {SNR_TH_DB}
sinr_threshold_db = {SINR_TH_DB}
carrier_sense = "receiver-busy"
ed_threshold_dbm = {ED_DBM}
capture = false
error_model = "{v['error_model']}"

[propagation]
fading = "{v['fading']}"

[mac]
cw_min_base = 15
immediate_access = true

[rate_game]
initial_rate_hz = {RATE_HZ}

[mechanisms]
adaptive_cw = false
retransmissions = false
rsu_relaying = false
rate_game = false
power_game = false
"""


def read_recording(bag):
    """Our decodes of first transmissions of beacons, and every beacon's generation instant."""
    from rosbags.highlevel import AnyReader

    decodes, gen = set(), {}
    with AnyReader([bag]) as r:
        conns = [c for c in r.connections if c.topic.endswith("/rx")]
        for conn, _, raw in r.messages(connections=conns):
            m = r.deserialize(raw, conn.msgtype)
            for f in m.frames:
                fr = f.frame
                if fr.kind != 0:
                    continue
                t = fr.gen_time.sec + fr.gen_time.nanosec * 1e-9
                gen[(fr.origin, fr.msg_id)] = t
                decodes.add((f.receiver, fr.origin, fr.msg_id))
    return decodes, gen


def schedule_from(gen, n, duration):
    """Every beacon of every vehicle: its generation instants are offset + k / rate."""
    period = 1.0 / RATE_HZ
    offsets = {}
    for (o, k), t in gen.items():
        off = t - k * period
        if o in offsets and abs(offsets[o] - off) > 1e-6:
            sys.exit(f"vehicle {o}: beacon {k} at {t} s is not on the grid of {offsets[o]} s + k/{RATE_HZ} Hz")
        offsets.setdefault(o, off)
    if len(offsets) != n:
        sys.exit(f"only {len(offsets)} of {n} vehicles had a beacon decoded")
    sched = []
    for o in range(n):
        k = 0
        while True:
            t = round(offsets[o] + k * period, 9)
            if t >= duration:
                break
            if t >= 0:
                sched.append((o, k, t))
            k += 1
    return sorted(sched, key=lambda b: b[2])


def prr(decodes, sched, positions, window):
    """Overall and per-distance-bin (attempts, received) over the beacons generated in the window."""
    n = len(positions)
    bins = {}
    tot_a = tot_r = 0
    dist = [[math.dist(positions[i], positions[j]) for j in range(n)] for i in range(n)]
    for o, k, t in sched:
        if not window[0] <= t < window[1]:
            continue
        for rx in range(n):
            if rx == o:
                continue
            b = int(dist[o][rx] // BIN_M)
            got = (rx, o, k) in decodes
            a, g = bins.get(b, (0, 0))
            bins[b] = (a + 1, g + got)
            tot_a += 1
            tot_r += got
    return (tot_a, tot_r), bins


def run_variant(exe, positions, variant, args, work):
    d = work / variant
    d.mkdir(parents=True, exist_ok=True)
    cfg = d / "scenario.toml"
    cfg.write_text(our_config(positions, variant, args.duration, args.seed, args.bandwidth_hz))
    out = d / "v2x"
    run_timed([exe, "run", "--transport", "direct", "--config", cfg, "--out", out, "--record"])
    summary = json.load(open(out / "summary.json"))
    decodes, gen = read_recording(out / "bag")
    sched = schedule_from(gen, len(positions), args.duration)
    # Timed without the recording, interleaved with ns-3's run below.
    ours_cpu = []
    for _ in range(args.repeat):
        _, cpu = run_timed([exe, "run", "--transport", "direct", "--config", cfg, "--out", d / "v2x-timed"])
        ours_cpu.append(cpu)
    setup = {
        "positions": positions, "schedule": sched, "duration": args.duration,
        "payloadBytes": PSDU_BYTES - 36, "airtime_s": AIRTIME_S, "txPowerDbm": 20.0,
        # The same noise floor as ours: ns-3 integrates over 10 MHz, so a narrower noise
        # bandwidth is a lower noise figure.
        "noiseFigureDb": NOISE_FIGURE_DB + 10 * math.log10(args.bandwidth_hz / NS3_BANDWIDTH_HZ),
        "lockDbm": noise_dbm(args.bandwidth_hz) + SNR_TH_DB,
        "sinrThresholdDb": SINR_TH_DB, "edThresholdDbm": ED_DBM, "ccaSensitivityDbm": ED_DBM,
        "slotUs": 10.0, "sifsUs": 32.0,
        "nakagami": VARIANTS[variant]["fading"] == "nakagami",
        "nist": VARIANTS[variant]["error_model"] == "curve", "stockSinr": VARIANTS[variant]["stock"],
        "seed": args.seed,
    }
    (d / "ns3-setup.json").write_text(json.dumps(setup))
    p, ns3_cpu = run_timed([sys.executable, HERE / "ns3_run.py", d / "ns3-setup.json", d / "ns3-decodes.txt"])
    ns3_info = json.loads(p.stdout.strip().splitlines()[-1])
    ns3_decodes = set()
    with open(d / "ns3-decodes.txt") as f:
        for line in f:
            rx, o, k = map(int, line.split())
            ns3_decodes.add((rx, o, k))
    window = (args.warmup, args.duration - 1.0)
    ours = prr(decodes, sched, positions, window)
    theirs = prr(ns3_decodes, sched, positions, window)
    return {
        "variant": variant, "ours": ours, "ns3": theirs, "ns3_info": ns3_info,
        "ours_cpu_s": statistics.median(ours_cpu), "ns3_total_cpu_s": ns3_cpu,
        "ours_transmissions": summary["frames"]["transmitted"],
        "ours_blr": summary["blr"], "beacons": len([b for b in sched if window[0] <= b[2] < window[1]]),
    }


def report(results, args):
    lines, ok = [], True
    lines.append(f"Shared scenario: 80 static vehicles (the `baseline` preset's t = 0 positions), "
                 f"{args.duration:g} s, seed {args.seed}, beacons generated in "
                 f"[{args.warmup:g}, {args.duration - 1:g}) s, every other vehicle an attempt; "
                 f"bins of {BIN_M:g} m.\n")
    lines.append("| variant | attempts | PRR v2x-emu | PRR ns-3 | difference (points) | worst bin ≥ 10k (points) | bins judged | transmissions v2x-emu / ns-3 | CPU v2x-emu | CPU ns-3 run (+ JIT) | ratio |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in results:
        (a, g1), b1 = r["ours"]
        (_, g2), b2 = r["ns3"]
        p1, p2 = g1 / a, g2 / a
        diff = 100 * (p1 - p2)
        worst, judged = 0.0, 0
        for b, (ba, bg) in b1.items():
            if ba >= MIN_ATTEMPTS:
                judged += 1
                d = 100 * (bg / ba - b2[b][1] / ba)
                worst = d if abs(d) > abs(worst) else worst
        info = r["ns3_info"]
        ratio = info["cpu_run_s"] / r["ours_cpu_s"]
        verdict = ""
        if VARIANTS[r["variant"]]["judged"]:
            passed = abs(diff) <= TOL_OVERALL_PP and abs(worst) <= TOL_BIN_PP
            ok &= passed
            verdict = " ✓" if passed else " ✗"
        else:
            verdict = " (not judged)"
        lines.append(f"| {r['variant']}{verdict} | {a} | {p1:.5f} | {p2:.5f} | {diff:+.3f} | {worst:+.3f} | {judged} | "
                     f"{r['ours_transmissions']} / {info['transmissions']} | {r['ours_cpu_s']:.2f} s | "
                     f"{info['cpu_run_s']:.1f} s (+ {info['cpu_jit_s']:.0f} s) | {ratio:.0f}× |")
    lines.append("")
    for r in results:
        lines.append(f"PRR by distance, `{r['variant']}`:\n")
        lines.append("| distance (m) | attempts | v2x-emu | ns-3 | difference (points) |")
        lines.append("|---|---|---|---|---|")
        (_, _), b1 = r["ours"]
        (_, _), b2 = r["ns3"]
        for b in sorted(b1):
            ba, bg = b1[b]
            mark = "" if ba >= MIN_ATTEMPTS else " (under 10k, not judged)"
            lines.append(f"| {b * BIN_M:g}–{(b + 1) * BIN_M:g}{mark} | {ba} | {bg / ba:.4f} | {b2[b][1] / ba:.4f} | {100 * (bg - b2[b][1]) / ba:+.2f} |")
        lines.append("")
    return "\n".join(lines), ok


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--exe", default=str(ROOT / "target/release/v2x-emu"))
    ap.add_argument("--duration", type=float, default=120.0,
                    help="simulated seconds; the tolerances need about 120 s of attempts")
    ap.add_argument("--warmup", type=float, default=1.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--bandwidth-hz", type=float, default=1.08e6,
                    help="the noise bandwidth (Table I's 1.08 MHz, or 10e6 for the real channel)")
    ap.add_argument("--repeat", type=int, default=3, help="timed runs of v2x-emu per variant")
    ap.add_argument("--variants", default=",".join(VARIANTS))
    ap.add_argument("--work", default=None, help="keep the runs in this folder")
    ap.add_argument("--markdown", default=None, help="write the tables here")
    ap.add_argument("--json", default=None, help="write the raw counts here")
    args = ap.parse_args()
    work = pathlib.Path(args.work) if args.work else pathlib.Path(tempfile.mkdtemp(prefix="v2x-ns3-"))
    work.mkdir(parents=True, exist_ok=True)
    positions = baseline_positions(args.exe, work)
    results = []
    for variant in args.variants.split(","):
        t0 = time.time()
        results.append(run_variant(args.exe, positions, variant, args, work))
        print(f"{variant}: done in {time.time() - t0:.0f} s", file=sys.stderr, flush=True)
    text, ok = report(results, args)
    print(text)
    if args.markdown:
        pathlib.Path(args.markdown).write_text(text + "\n")
    if args.json:
        json.dump([{**r, "ours": [r["ours"][0], {str(k): v for k, v in r["ours"][1].items()}],
                    "ns3": [r["ns3"][0], {str(k): v for k, v in r["ns3"][1].items()}]} for r in results],
                  open(args.json, "w"), indent=1)
    if not ok:
        print("error: ns-3 and v2x-emu disagree beyond the tolerances", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
