#!/usr/bin/env bash
# Rebuild the spider network, its demand and its FCD trace with the pinned SUMO wheel
# (pip install eclipse-sumo==1.28.0). Deterministic: the same files on every run.
set -euo pipefail
cd "$(dirname "$0")"
SUMO_HOME=$(python3 -c "import sumo; print(sumo.SUMO_HOME)")
# 8 arms, 5 rings 50 m apart: a 250 m radius like the paper's circle, one lane, 50 km/h.
netgenerate --spider --spider.arm-number 8 --spider.circle-number 5 --spider.space-radius 50 \
  --spider.omit-center true --no-turnarounds true --default.lanenumber 1 --default.speed 13.89 \
  -o spider.net.xml --seed 1
# Random trips, one departure every 0.5 s over 40 s.
python3 "$SUMO_HOME/tools/randomTrips.py" -n spider.net.xml -o spider.trips.xml -r spider.rou.xml \
  -b 0 -e 40 -p 0.5 --seed 7 --validate
# The trace: 20 s to 40 s (traffic already on the roads at its start), every 100 ms,
# the front bumper's position (SUMO's default).
sumo -c spider.sumocfg --fcd-output spider.fcd.xml --device.fcd.begin 20 \
  --fcd-output.attributes x,y,angle,speed --no-step-log true
