<routes>
    <vType id="car" length="5" minGap="2.5" maxSpeed="19.44" speedFactor="1" speedDev="0.05" lcStrategic="0.1"/>
    <flow id="we0" type="car" begin="0" end="200" from="WE" to="WE" probability="0.4006" departLane="0" departSpeed="max"/>
    <flow id="we1" type="car" begin="0" end="200" from="WE" to="WE" probability="0.4006" departLane="1" departSpeed="max"/>
    <flow id="we2" type="car" begin="0" end="200" from="WE" to="WE" probability="0.4006" departLane="2" departSpeed="max"/>
    <flow id="ew0" type="car" begin="0" end="200" from="EW" to="EW" probability="0.4006" departLane="0" departSpeed="max"/>
    <flow id="ew1" type="car" begin="0" end="200" from="EW" to="EW" probability="0.4006" departLane="1" departSpeed="max"/>
    <flow id="ew2" type="car" begin="0" end="200" from="EW" to="EW" probability="0.4006" departLane="2" departSpeed="max"/>
</routes>
