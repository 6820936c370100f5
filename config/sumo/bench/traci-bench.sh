#!/usr/bin/env bash
# The CPU cost of the live coupling (docs/performance.md): SUMO stepped every 100 ms over
# TraCI with every vehicle's position, speed and angle read, at about 80 and 1 000
# vehicles on the roads. Builds a 2 km x 2 km grid (11 x 11 junctions, 200 m apart) and
# two demands in a temporary directory with the pinned SUMO wheel (pip install
# eclipse-sumo==1.28.0; SUMO's programs on the PATH, as .ci/run puts them), then runs
# `v2x-emu bench --sumo` on each. Usage: traci-bench.sh [V2X_EMU] [DURATION_S]
set -euo pipefail
BIN=${1:-target/release/v2x-emu}
DURATION=${2:-60}
SUMO_HOME=${SUMO_HOME:-$(python3 -c "import sumo, os; print(os.path.dirname(sumo.__file__))")}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
netgenerate --grid --grid.number 11 --grid.length 200 --default.lanenumber 1 --default.speed 13.89 \
  --no-turnarounds true -o "$dir/grid.net.xml" --seed 1 >/dev/null
for n in 80 1000; do
  # Every vehicle departs in the first 20 s on a route of at least 2 km, so nearly all of
  # them are on the roads over the measured span.
  period=$(python3 -c "print(20.0 / $n)")
  python3 "$SUMO_HOME/tools/randomTrips.py" -n "$dir/grid.net.xml" -o "$dir/t$n.trips.xml" \
    -r "$dir/t$n.rou.xml" -b 0 -e 20 -p "$period" --min-distance 2000 --seed 7 --validate >/dev/null
  cat > "$dir/t$n.sumocfg" <<CFG
<configuration>
    <input>
        <net-file value="grid.net.xml"/>
        <route-files value="t$n.rou.xml"/>
    </input>
    <time><begin value="0"/></time>
    <random_number><seed value="7"/></random_number>
</configuration>
CFG
  "$BIN" bench --sumo "$dir/t$n.sumocfg" --duration "$DURATION" --repeat 3
done
