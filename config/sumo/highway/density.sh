#!/usr/bin/env bash
# The highway density sweep: the sumo-highway scenario at the three shipped densities
# (5, 10 and 20.6 vehicles per km per lane) for the systems of the comparison (the
# paper's adaptive MAC, plain 802.11p at 10 Hz, ETSI DCC adaptive setting the rate),
# SEEDS seeds each, 20 s per run on the direct transport. Writes a tidy CSV (one row per
# run) to OUT (default docs/data/runs-sumo-highway-density.csv).
# Usage: config/sumo/highway/density.sh [V2X_EMU] [OUT] [SEEDS]
set -euo pipefail
cd "$(dirname "$0")/../../.."
BIN=${1:-target/release/v2x-emu}
OUT=${2:-docs/data/runs-sumo-highway-density.csv}
SEEDS=${3:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
base=$(sed -n '/^\[phy\]/,$p' config/sumo-highway.toml)
system() {
  case $1 in
    adaptive) ;;
    baseline) printf '[mac]\ncw_min_base = 15\n[rate_game]\ninitial_rate_hz = 10.0\n[mechanisms]\nadaptive_cw = false\nretransmissions = false\nrsu_relaying = false\nrate_game = false\npower_game = false\n' ;;
    dcc-adaptive) printf 'rate_policy = "dcc-adaptive"\n' ;;
  esac
}
echo "density_per_km_lane,system,seed,vehicles,max_at_once,blr,awareness_blr,awareness_prr_within_budget,delay_mean_s,cbr_mean,beacon_rate_hz,delivered_per_neighbour_hz" > "$OUT"
total=$((3 * 3 * SEEDS)); k=0
for d in 5 10 20.6; do
  for sys in adaptive baseline dcc-adaptive; do
    for seed in $(seq 1 "$SEEDS"); do
      k=$((k + 1))
      extra=$(system "$sys")
      top=$(printf '%s\n' "$extra" | grep '^rate_policy' || true)
      rest=$(printf '%s\n' "$extra" | grep -v '^rate_policy' || true)
      cat > "$work/s.toml" <<TOML
seed = $seed
duration_s = 20.0
warmup_s = 1.0
$top
[vehicles]
count = 0
mobility = "sumo-trace"
[vehicles.trace]
file = "$PWD/config/sumo/highway/highway-$d.fcd.xml.gz"
[rsus]
count = 2
positions = [[500.0, 0.0], [1500.0, 0.0]]
$base
$rest
TOML
      echo "[$k/$total] density $d, $sys, seed $seed" >&2
      "$BIN" run --transport direct --quiet --config "$work/s.toml" --out "$work/out" >/dev/null
      python3 - "$work/out/summary.json" "$d" "$sys" "$seed" >> "$OUT" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
g = lambda *k: (lambda v: "" if v is None else v)(__import__("functools").reduce(lambda a, b: a.get(b) if isinstance(a, dict) else None, k, s))
print(",".join(str(x) for x in [sys.argv[2], sys.argv[3], sys.argv[4], s["vehicles"], s["trace"]["max_per_step"], g("blr"), g("awareness", "blr"), g("awareness", "prr_within_budget"), g("delay_s", "mean"), g("cbr_mean"), g("mean_beacon_rate_hz"), g("awareness", "delivered_per_neighbour_hz")]))
PY
    done
  done
done
echo "wrote $OUT" >&2
