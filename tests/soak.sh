#!/usr/bin/env bash
# Soak: a paced run over ROS 2 with a reading observer, the emulator's resident memory
# sampled every 10 s. Not part of `cargo test` (it takes as long as the run):
#
#   ../shared/tools/lo-netns tests/soak.sh [SECONDS] [VEHICLES] [OUT]   (default 600 80 soak-out)
#
# Writes OUT/rss.csv (t_s,rss_kb) and the run's outputs in OUT/run, and fails if the
# RSS after the first minute grows by more than the bound: 20 MB plus what the outputs
# themselves need (the state samples of timeseries.csv and the per-node CBR windows).
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-600}
vehicles=${2:-80}
out=${3:-soak-out}
bin=${V2X_BIN:-target/release/v2x-emu}
[[ -x $bin ]] || { echo "soak: build first: cargo build --release" >&2; exit 1; }
mkdir -p "$out"
export ROS_DOMAIN_ID=${ROS_DOMAIN_ID:-77}
"$bin" run --transport ros2 --vehicles "$vehicles" --duration "$secs" --pace 1 --seed 1 --quiet \
  --out "$out/run" 2>"$out/run.log" &
run=$!
sleep 2
"$bin" echo /v2x/veh_0/rx --timeout "$((secs + 30))" >/dev/null 2>"$out/echo.log" &
echo_pid=$!
echo "t_s,rss_kb" >"$out/rss.csv"
t0=$(date +%s)
while kill -0 "$run" 2>/dev/null; do
  rss=$(awk '/VmRSS/ {print $2}' "/proc/$run/status" 2>/dev/null || true)
  [[ -n $rss ]] && echo "$(($(date +%s) - t0)),$rss" >>"$out/rss.csv"
  sleep 10
done
wait "$run" && rc=0 || rc=$?
kill "$echo_pid" 2>/dev/null || true
wait "$echo_pid" 2>/dev/null || true
((rc == 0)) || { echo "soak: the run failed (exit $rc); see $out/run.log" >&2; exit 1; }
python3 - "$out" "$secs" "$vehicles" <<'PY'
import csv, sys
out, secs, vehicles = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
rows = [(int(r["t_s"]), int(r["rss_kb"])) for r in csv.DictReader(open(f"{out}/rss.csv"))]
after = [kb for t, kb in rows if t >= 60]
first, last, peak = after[0], after[-1], max(after)
# Kept for timeseries.csv: (vehicles + 4 RSUs) state samples every 100 ms (48 B each)
# and a CBR window per node every 100 ms (16 B).
series_kb = (vehicles + 4) * secs * 10 * (48 + 16) / 1024
bound = 20 * 1024 + series_kb
growth = peak - first
print(f"soak: {len(rows)} samples over {rows[-1][0]} s; RSS at 60 s {first / 1024:.1f} MB, peak {peak / 1024:.1f} MB, "
      f"end {last / 1024:.1f} MB; growth {growth / 1024:.1f} MB (bound {bound / 1024:.1f} MB: 20 MB + the time series "
      f"and CBR windows {series_kb / 1024:.1f} MB)")
sys.exit(0 if growth <= bound else 1)
PY
