#!/usr/bin/env bash
# A 3GPP TR 37.885 style highway (§ 6.1.2): 3 lanes per direction, 2 km, 70 km/h, with
# the pinned SUMO wheel (pip install eclipse-sumo==1.28.0). Usage: make.sh [DENSITY]
# DENSITY is vehicles per km per lane; the default 20.6 is TR 37.885's spacing of
# 2.5 s x the speed (48.6 m at 70 km/h). Writes highway-<DENSITY>.{rou.xml,sumocfg,fcd.xml.gz}:
# 150 s of warm-up fill the road, then the trace holds 20 s every 100 ms.
set -euo pipefail
cd "$(dirname "$0")"
DENSITY=${1:-20.6}
netconvert -n highway.nod.xml -e highway.edg.xml -o highway.net.xml --no-turnarounds true
# Flow per lane = density x speed, as an insertion probability per second on each lane.
P=$(python3 -c "print(round($DENSITY * 70.0 / 3600.0, 4))")
cat > "highway-$DENSITY.rou.xml" <<ROUTES
<routes>
    <vType id="car" length="5" minGap="2.5" maxSpeed="19.44" speedFactor="1" speedDev="0.05" lcStrategic="0.1"/>
    <flow id="we0" type="car" begin="0" end="200" from="WE" to="WE" probability="$P" departLane="0" departSpeed="max"/>
    <flow id="we1" type="car" begin="0" end="200" from="WE" to="WE" probability="$P" departLane="1" departSpeed="max"/>
    <flow id="we2" type="car" begin="0" end="200" from="WE" to="WE" probability="$P" departLane="2" departSpeed="max"/>
    <flow id="ew0" type="car" begin="0" end="200" from="EW" to="EW" probability="$P" departLane="0" departSpeed="max"/>
    <flow id="ew1" type="car" begin="0" end="200" from="EW" to="EW" probability="$P" departLane="1" departSpeed="max"/>
    <flow id="ew2" type="car" begin="0" end="200" from="EW" to="EW" probability="$P" departLane="2" departSpeed="max"/>
</routes>
ROUTES
cat > "highway-$DENSITY.sumocfg" <<CFG
<configuration>
    <input>
        <net-file value="highway.net.xml"/>
        <route-files value="highway-$DENSITY.rou.xml"/>
    </input>
    <time>
        <begin value="0"/>
        <end value="170"/>
        <step-length value="0.1"/>
    </time>
    <random_number>
        <seed value="7"/>
    </random_number>
</configuration>
CFG
# The warm-up runs from 0: the trace starts at 150 s. `v2x-emu run --sumo
# highway-$DENSITY.sumocfg --sumo-begin 150` records the same span over TraCI.
sumo -n highway.net.xml -r "highway-$DENSITY.rou.xml" --begin 0 --end 170 --step-length 0.1 --seed 7 \
  --fcd-output "highway-$DENSITY.fcd.xml.gz" --device.fcd.begin 150 \
  --fcd-output.attributes x,y,angle,speed --no-step-log true
