"""Prove that a change which adds summary fields changed nothing else: compares the
summary.json of runs made by two builds with the fields added by issue 23 removed, and
the four CSVs byte for byte. Usage: run the golden scenarios with each build into
/tmp/before/NAME and /tmp/after/NAME (run --transport direct --seed 1 --duration 15),
then python3 tests/golden/old_fields_unchanged.py."""
import json, hashlib, sys, os
NEW_AW = ["neighbour_s","delivered_per_neighbour_hz","inter_packet_gap_s","gaps_over_1s"]
def strip(p):
    s=json.load(open(p))
    for k in ("wall_time_s","transport","peak_aoi_by_distance"): s.pop(k,None)
    s["model"].pop("fading",None); s["model"].pop("error_model",None)
    for k in NEW_AW: s["awareness"].pop(k,None)
    return json.dumps(s, sort_keys=True)
def h(b): return hashlib.sha256(b).hexdigest()[:16]
for n in sorted(os.listdir("/tmp/before")):
    if not os.path.isdir(f"/tmp/before/{n}"): continue
    a=strip(f"/tmp/before/{n}/summary.json"); b=strip(f"/tmp/after/{n}/summary.json")
    files=["delay_cdf.csv","prr_distance.csv","nodes.csv","timeseries.csv"]
    same=[f for f in files if open(f"/tmp/before/{n}/{f}","rb").read()==open(f"/tmp/after/{n}/{f}","rb").read()]
    print(f"{n:26s} summary(old fields) {'same' if a==b else 'DIFFERENT'} {h(a.encode())} {h(b.encode())}; csv same {len(same)}/4")
