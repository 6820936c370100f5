#!/usr/bin/env bash
# The paper's street grid as a SUMO network: streets every 60 m, 9 x 9 junctions (480 m
# square, the circle of radius 250 m fits inside), one lane per direction, 50 km/h,
# with the pinned SUMO wheel (pip install eclipse-sumo==1.28.0). Random trips and a
# 20 s trace after 20 s of warm-up, every 100 ms. Deterministic seeds.
set -euo pipefail
cd "$(dirname "$0")"
SUMO_HOME=$(python3 -c "import sumo; print(sumo.SUMO_HOME)")
netgenerate --grid --grid.number 9 --grid.length 60 --default.lanenumber 1 --default.speed 13.89 \
  --no-turnarounds true -o grid.net.xml --seed 1
python3 "$SUMO_HOME/tools/randomTrips.py" -n grid.net.xml -o grid.trips.xml -r grid.rou.xml \
  -b 0 -e 40 -p 0.5 --seed 7 --validate
cat > grid.sumocfg <<CFG
<configuration>
    <input>
        <net-file value="grid.net.xml"/>
        <route-files value="grid.rou.xml"/>
    </input>
    <time>
        <begin value="0"/>
        <end value="40"/>
        <step-length value="0.1"/>
    </time>
    <random_number>
        <seed value="7"/>
    </random_number>
</configuration>
CFG
sumo -c grid.sumocfg --fcd-output grid.fcd.xml.gz --device.fcd.begin 20 \
  --fcd-output.attributes x,y,angle,speed --no-step-log true
