<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T13:26:09.621280+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="highway.nod.xml"/>
        <edge-files value="highway.edg.xml"/>
    </input>

    <output>
        <output-file value="highway.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,2000.00,0.00" origBoundary="0.00,0.00,2000.00,0.00" projParameter="!"/>

    <edge id="EW" from="E" to="W" priority="-1">
        <lane id="EW_0" index="0" speed="19.44" length="2000.00" shape="2000.00,8.00 0.00,8.00"/>
        <lane id="EW_1" index="1" speed="19.44" length="2000.00" shape="2000.00,4.80 0.00,4.80"/>
        <lane id="EW_2" index="2" speed="19.44" length="2000.00" shape="2000.00,1.60 0.00,1.60"/>
    </edge>
    <edge id="WE" from="W" to="E" priority="-1">
        <lane id="WE_0" index="0" speed="19.44" length="2000.00" shape="0.00,-8.00 2000.00,-8.00"/>
        <lane id="WE_1" index="1" speed="19.44" length="2000.00" shape="0.00,-4.80 2000.00,-4.80"/>
        <lane id="WE_2" index="2" speed="19.44" length="2000.00" shape="0.00,-1.60 2000.00,-1.60"/>
    </edge>

    <junction id="E" type="dead_end" x="2000.00" y="0.00" incLanes="WE_0 WE_1 WE_2" intLanes="" shape="2000.00,0.00 2000.00,-9.60 2000.00,0.00"/>
    <junction id="W" type="dead_end" x="0.00" y="0.00" incLanes="EW_0 EW_1 EW_2" intLanes="" shape="0.00,0.00 0.00,9.60 0.00,0.00"/>

</net>
