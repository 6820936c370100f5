<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T13:50:41.042585+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="9"/>
        <grid.length value="60"/>
    </grid_network>

    <output>
        <output-file value="grid.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.speed value="13.89"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <random_number>
        <seed value="1"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,480.00,480.00" origBoundary="0.00,0.00,480.00,480.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.08" length="7.74" shape="-1.60,3.20 -1.30,1.10 -0.40,-0.40 1.10,-1.30 3.20,-1.60"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="3.90" length="2.58" shape="3.20,1.60 2.50,1.70 2.00,2.00 1.70,2.50 1.60,3.20"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,67.20 -1.60,52.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,67.20 -1.05,63.35 -0.96,63.20"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="8.00" length="10.13" shape="-0.96,63.20 0.60,60.60 3.35,58.95 7.20,58.40"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="6.51" length="9.03" shape="7.20,61.60 4.75,61.95 3.00,63.00 1.95,64.75 1.60,67.20"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="8.00" length="14.19" shape="7.20,61.60 3.35,61.05 0.60,59.40 -1.05,56.65 -1.60,52.80"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" shape="1.60,52.80 1.95,55.25 3.00,57.00 4.75,58.05 7.20,58.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="13.89" length="14.40" shape="1.60,52.80 1.60,67.20"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,127.20 -1.60,112.80"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,127.20 -1.05,123.35 -0.96,123.20"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="8.00" length="10.13" shape="-0.96,123.20 0.60,120.60 3.35,118.95 7.20,118.40"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="6.51" length="9.03" shape="7.20,121.60 4.75,121.95 3.00,123.00 1.95,124.75 1.60,127.20"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="8.00" length="14.19" shape="7.20,121.60 3.35,121.05 0.60,119.40 -1.05,116.65 -1.60,112.80"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="6.51" length="9.03" shape="1.60,112.80 1.95,115.25 3.00,117.00 4.75,118.05 7.20,118.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="13.89" length="14.40" shape="1.60,112.80 1.60,127.20"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,187.20 -1.60,172.80"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,187.20 -1.05,183.35 -0.96,183.20"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="8.00" length="10.13" shape="-0.96,183.20 0.60,180.60 3.35,178.95 7.20,178.40"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="6.51" length="9.03" shape="7.20,181.60 4.75,181.95 3.00,183.00 1.95,184.75 1.60,187.20"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="8.00" length="14.19" shape="7.20,181.60 3.35,181.05 0.60,179.40 -1.05,176.65 -1.60,172.80"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="6.51" length="9.03" shape="1.60,172.80 1.95,175.25 3.00,177.00 4.75,178.05 7.20,178.40"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="13.89" length="14.40" shape="1.60,172.80 1.60,187.20"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,247.20 -1.60,232.80"/>
    </edge>
    <edge id=":A4_1" function="internal">
        <lane id=":A4_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,247.20 -1.05,243.35 -0.96,243.20"/>
    </edge>
    <edge id=":A4_6" function="internal">
        <lane id=":A4_6_0" index="0" speed="8.00" length="10.13" shape="-0.96,243.20 0.60,240.60 3.35,238.95 7.20,238.40"/>
    </edge>
    <edge id=":A4_2" function="internal">
        <lane id=":A4_2_0" index="0" speed="6.51" length="9.03" shape="7.20,241.60 4.75,241.95 3.00,243.00 1.95,244.75 1.60,247.20"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" speed="8.00" length="14.19" shape="7.20,241.60 3.35,241.05 0.60,239.40 -1.05,236.65 -1.60,232.80"/>
    </edge>
    <edge id=":A4_4" function="internal">
        <lane id=":A4_4_0" index="0" speed="6.51" length="9.03" shape="1.60,232.80 1.95,235.25 3.00,237.00 4.75,238.05 7.20,238.40"/>
    </edge>
    <edge id=":A4_5" function="internal">
        <lane id=":A4_5_0" index="0" speed="13.89" length="14.40" shape="1.60,232.80 1.60,247.20"/>
    </edge>
    <edge id=":A5_0" function="internal">
        <lane id=":A5_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,307.20 -1.60,292.80"/>
    </edge>
    <edge id=":A5_1" function="internal">
        <lane id=":A5_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,307.20 -1.05,303.35 -0.96,303.20"/>
    </edge>
    <edge id=":A5_6" function="internal">
        <lane id=":A5_6_0" index="0" speed="8.00" length="10.13" shape="-0.96,303.20 0.60,300.60 3.35,298.95 7.20,298.40"/>
    </edge>
    <edge id=":A5_2" function="internal">
        <lane id=":A5_2_0" index="0" speed="6.51" length="9.03" shape="7.20,301.60 4.75,301.95 3.00,303.00 1.95,304.75 1.60,307.20"/>
    </edge>
    <edge id=":A5_3" function="internal">
        <lane id=":A5_3_0" index="0" speed="8.00" length="14.19" shape="7.20,301.60 3.35,301.05 0.60,299.40 -1.05,296.65 -1.60,292.80"/>
    </edge>
    <edge id=":A5_4" function="internal">
        <lane id=":A5_4_0" index="0" speed="6.51" length="9.03" shape="1.60,292.80 1.95,295.25 3.00,297.00 4.75,298.05 7.20,298.40"/>
    </edge>
    <edge id=":A5_5" function="internal">
        <lane id=":A5_5_0" index="0" speed="13.89" length="14.40" shape="1.60,292.80 1.60,307.20"/>
    </edge>
    <edge id=":A6_0" function="internal">
        <lane id=":A6_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,367.20 -1.60,352.80"/>
    </edge>
    <edge id=":A6_1" function="internal">
        <lane id=":A6_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,367.20 -1.05,363.35 -0.96,363.20"/>
    </edge>
    <edge id=":A6_6" function="internal">
        <lane id=":A6_6_0" index="0" speed="8.00" length="10.13" shape="-0.96,363.20 0.60,360.60 3.35,358.95 7.20,358.40"/>
    </edge>
    <edge id=":A6_2" function="internal">
        <lane id=":A6_2_0" index="0" speed="6.51" length="9.03" shape="7.20,361.60 4.75,361.95 3.00,363.00 1.95,364.75 1.60,367.20"/>
    </edge>
    <edge id=":A6_3" function="internal">
        <lane id=":A6_3_0" index="0" speed="8.00" length="14.19" shape="7.20,361.60 3.35,361.05 0.60,359.40 -1.05,356.65 -1.60,352.80"/>
    </edge>
    <edge id=":A6_4" function="internal">
        <lane id=":A6_4_0" index="0" speed="6.51" length="9.03" shape="1.60,352.80 1.95,355.25 3.00,357.00 4.75,358.05 7.20,358.40"/>
    </edge>
    <edge id=":A6_5" function="internal">
        <lane id=":A6_5_0" index="0" speed="13.89" length="14.40" shape="1.60,352.80 1.60,367.20"/>
    </edge>
    <edge id=":A7_0" function="internal">
        <lane id=":A7_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,427.20 -1.60,412.80"/>
    </edge>
    <edge id=":A7_1" function="internal">
        <lane id=":A7_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,427.20 -1.05,423.35 -0.96,423.20"/>
    </edge>
    <edge id=":A7_6" function="internal">
        <lane id=":A7_6_0" index="0" speed="8.00" length="10.13" shape="-0.96,423.20 0.60,420.60 3.35,418.95 7.20,418.40"/>
    </edge>
    <edge id=":A7_2" function="internal">
        <lane id=":A7_2_0" index="0" speed="6.51" length="9.03" shape="7.20,421.60 4.75,421.95 3.00,423.00 1.95,424.75 1.60,427.20"/>
    </edge>
    <edge id=":A7_3" function="internal">
        <lane id=":A7_3_0" index="0" speed="8.00" length="14.19" shape="7.20,421.60 3.35,421.05 0.60,419.40 -1.05,416.65 -1.60,412.80"/>
    </edge>
    <edge id=":A7_4" function="internal">
        <lane id=":A7_4_0" index="0" speed="6.51" length="9.03" shape="1.60,412.80 1.95,415.25 3.00,417.00 4.75,418.05 7.20,418.40"/>
    </edge>
    <edge id=":A7_5" function="internal">
        <lane id=":A7_5_0" index="0" speed="13.89" length="14.40" shape="1.60,412.80 1.60,427.20"/>
    </edge>
    <edge id=":A8_0" function="internal">
        <lane id=":A8_0_0" index="0" speed="6.08" length="7.74" shape="3.20,481.60 1.10,481.30 -0.40,480.40 -1.30,478.90 -1.60,476.80"/>
    </edge>
    <edge id=":A8_1" function="internal">
        <lane id=":A8_1_0" index="0" speed="3.90" length="2.58" shape="1.60,476.80 1.70,477.50 2.00,478.00 2.50,478.30 3.20,478.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="58.40,7.20 58.05,4.75 57.00,3.00 55.25,1.95 52.80,1.60"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="8.00" length="14.19" shape="58.40,7.20 58.95,3.35 60.60,0.60 63.35,-1.05 67.20,-1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="6.51" length="9.03" shape="67.20,1.60 64.75,1.95 63.00,3.00 61.95,4.75 61.60,7.20"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="13.89" length="14.40" shape="67.20,1.60 52.80,1.60"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="13.89" length="14.40" shape="52.80,-1.60 67.20,-1.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="8.00" length="4.07" shape="52.80,-1.60 56.65,-1.05 56.80,-0.96"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="8.00" length="10.13" shape="56.80,-0.96 59.40,0.60 61.05,3.35 61.60,7.20"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="58.40,67.20 58.05,64.75 57.00,63.00 55.25,61.95 52.80,61.60"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="14.40" shape="58.40,67.20 58.40,52.80"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="8.00" length="4.07" shape="58.40,67.20 58.95,63.35 59.04,63.20"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="8.00" length="10.13" shape="59.04,63.20 60.60,60.60 63.35,58.95 67.20,58.40"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="6.51" length="9.03" shape="67.20,61.60 64.75,61.95 63.00,63.00 61.95,64.75 61.60,67.20"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="13.89" length="14.40" shape="67.20,61.60 52.80,61.60"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="8.00" length="14.19" shape="67.20,61.60 63.35,61.05 60.60,59.40 58.95,56.65 58.40,52.80"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.51" length="9.03" shape="61.60,52.80 61.95,55.25 63.00,57.00 64.75,58.05 67.20,58.40"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="13.89" length="14.40" shape="61.60,52.80 61.60,67.20"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="8.00" length="4.07" shape="61.60,52.80 61.05,56.65 60.96,56.80"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="8.00" length="10.13" shape="60.96,56.80 59.40,59.40 56.65,61.05 52.80,61.60"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="6.51" length="9.03" shape="52.80,58.40 55.25,58.05 57.00,57.00 58.05,55.25 58.40,52.80"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="13.89" length="14.40" shape="52.80,58.40 67.20,58.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="8.00" length="14.19" shape="52.80,58.40 56.65,58.95 59.40,60.60 61.05,63.35 61.60,67.20"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="58.40,127.20 58.05,124.75 57.00,123.00 55.25,121.95 52.80,121.60"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="14.40" shape="58.40,127.20 58.40,112.80"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="8.00" length="4.07" shape="58.40,127.20 58.95,123.35 59.04,123.20"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="8.00" length="10.13" shape="59.04,123.20 60.60,120.60 63.35,118.95 67.20,118.40"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.51" length="9.03" shape="67.20,121.60 64.75,121.95 63.00,123.00 61.95,124.75 61.60,127.20"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="13.89" length="14.40" shape="67.20,121.60 52.80,121.60"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="8.00" length="14.19" shape="67.20,121.60 63.35,121.05 60.60,119.40 58.95,116.65 58.40,112.80"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="6.51" length="9.03" shape="61.60,112.80 61.95,115.25 63.00,117.00 64.75,118.05 67.20,118.40"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="13.89" length="14.40" shape="61.60,112.80 61.60,127.20"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="8.00" length="4.07" shape="61.60,112.80 61.05,116.65 60.96,116.80"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="8.00" length="10.13" shape="60.96,116.80 59.40,119.40 56.65,121.05 52.80,121.60"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="6.51" length="9.03" shape="52.80,118.40 55.25,118.05 57.00,117.00 58.05,115.25 58.40,112.80"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="13.89" length="14.40" shape="52.80,118.40 67.20,118.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="8.00" length="14.19" shape="52.80,118.40 56.65,118.95 59.40,120.60 61.05,123.35 61.60,127.20"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" shape="58.40,187.20 58.05,184.75 57.00,183.00 55.25,181.95 52.80,181.60"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="14.40" shape="58.40,187.20 58.40,172.80"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="8.00" length="4.07" shape="58.40,187.20 58.95,183.35 59.04,183.20"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="8.00" length="10.13" shape="59.04,183.20 60.60,180.60 63.35,178.95 67.20,178.40"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="6.51" length="9.03" shape="67.20,181.60 64.75,181.95 63.00,183.00 61.95,184.75 61.60,187.20"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="13.89" length="14.40" shape="67.20,181.60 52.80,181.60"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="8.00" length="14.19" shape="67.20,181.60 63.35,181.05 60.60,179.40 58.95,176.65 58.40,172.80"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="6.51" length="9.03" shape="61.60,172.80 61.95,175.25 63.00,177.00 64.75,178.05 67.20,178.40"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="13.89" length="14.40" shape="61.60,172.80 61.60,187.20"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="8.00" length="4.07" shape="61.60,172.80 61.05,176.65 60.96,176.80"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="8.00" length="10.13" shape="60.96,176.80 59.40,179.40 56.65,181.05 52.80,181.60"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="6.51" length="9.03" shape="52.80,178.40 55.25,178.05 57.00,177.00 58.05,175.25 58.40,172.80"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="13.89" length="14.40" shape="52.80,178.40 67.20,178.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="8.00" length="14.19" shape="52.80,178.40 56.65,178.95 59.40,180.60 61.05,183.35 61.60,187.20"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.51" length="9.03" shape="58.40,247.20 58.05,244.75 57.00,243.00 55.25,241.95 52.80,241.60"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.89" length="14.40" shape="58.40,247.20 58.40,232.80"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="8.00" length="4.07" shape="58.40,247.20 58.95,243.35 59.04,243.20"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="8.00" length="10.13" shape="59.04,243.20 60.60,240.60 63.35,238.95 67.20,238.40"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="6.51" length="9.03" shape="67.20,241.60 64.75,241.95 63.00,243.00 61.95,244.75 61.60,247.20"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="13.89" length="14.40" shape="67.20,241.60 52.80,241.60"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="8.00" length="14.19" shape="67.20,241.60 63.35,241.05 60.60,239.40 58.95,236.65 58.40,232.80"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="6.51" length="9.03" shape="61.60,232.80 61.95,235.25 63.00,237.00 64.75,238.05 67.20,238.40"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="13.89" length="14.40" shape="61.60,232.80 61.60,247.20"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="8.00" length="4.07" shape="61.60,232.80 61.05,236.65 60.96,236.80"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="8.00" length="10.13" shape="60.96,236.80 59.40,239.40 56.65,241.05 52.80,241.60"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="6.51" length="9.03" shape="52.80,238.40 55.25,238.05 57.00,237.00 58.05,235.25 58.40,232.80"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="13.89" length="14.40" shape="52.80,238.40 67.20,238.40"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="8.00" length="14.19" shape="52.80,238.40 56.65,238.95 59.40,240.60 61.05,243.35 61.60,247.20"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="6.51" length="9.03" shape="58.40,307.20 58.05,304.75 57.00,303.00 55.25,301.95 52.80,301.60"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="13.89" length="14.40" shape="58.40,307.20 58.40,292.80"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="8.00" length="4.07" shape="58.40,307.20 58.95,303.35 59.04,303.20"/>
    </edge>
    <edge id=":B5_12" function="internal">
        <lane id=":B5_12_0" index="0" speed="8.00" length="10.13" shape="59.04,303.20 60.60,300.60 63.35,298.95 67.20,298.40"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="6.51" length="9.03" shape="67.20,301.60 64.75,301.95 63.00,303.00 61.95,304.75 61.60,307.20"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="13.89" length="14.40" shape="67.20,301.60 52.80,301.60"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="8.00" length="14.19" shape="67.20,301.60 63.35,301.05 60.60,299.40 58.95,296.65 58.40,292.80"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="6.51" length="9.03" shape="61.60,292.80 61.95,295.25 63.00,297.00 64.75,298.05 67.20,298.40"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="13.89" length="14.40" shape="61.60,292.80 61.60,307.20"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="8.00" length="4.07" shape="61.60,292.80 61.05,296.65 60.96,296.80"/>
    </edge>
    <edge id=":B5_13" function="internal">
        <lane id=":B5_13_0" index="0" speed="8.00" length="10.13" shape="60.96,296.80 59.40,299.40 56.65,301.05 52.80,301.60"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="6.51" length="9.03" shape="52.80,298.40 55.25,298.05 57.00,297.00 58.05,295.25 58.40,292.80"/>
    </edge>
    <edge id=":B5_10" function="internal">
        <lane id=":B5_10_0" index="0" speed="13.89" length="14.40" shape="52.80,298.40 67.20,298.40"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" speed="8.00" length="14.19" shape="52.80,298.40 56.65,298.95 59.40,300.60 61.05,303.35 61.60,307.20"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" speed="6.51" length="9.03" shape="58.40,367.20 58.05,364.75 57.00,363.00 55.25,361.95 52.80,361.60"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" speed="13.89" length="14.40" shape="58.40,367.20 58.40,352.80"/>
    </edge>
    <edge id=":B6_2" function="internal">
        <lane id=":B6_2_0" index="0" speed="8.00" length="4.07" shape="58.40,367.20 58.95,363.35 59.04,363.20"/>
    </edge>
    <edge id=":B6_12" function="internal">
        <lane id=":B6_12_0" index="0" speed="8.00" length="10.13" shape="59.04,363.20 60.60,360.60 63.35,358.95 67.20,358.40"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" speed="6.51" length="9.03" shape="67.20,361.60 64.75,361.95 63.00,363.00 61.95,364.75 61.60,367.20"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" speed="13.89" length="14.40" shape="67.20,361.60 52.80,361.60"/>
    </edge>
    <edge id=":B6_5" function="internal">
        <lane id=":B6_5_0" index="0" speed="8.00" length="14.19" shape="67.20,361.60 63.35,361.05 60.60,359.40 58.95,356.65 58.40,352.80"/>
    </edge>
    <edge id=":B6_6" function="internal">
        <lane id=":B6_6_0" index="0" speed="6.51" length="9.03" shape="61.60,352.80 61.95,355.25 63.00,357.00 64.75,358.05 67.20,358.40"/>
    </edge>
    <edge id=":B6_7" function="internal">
        <lane id=":B6_7_0" index="0" speed="13.89" length="14.40" shape="61.60,352.80 61.60,367.20"/>
    </edge>
    <edge id=":B6_8" function="internal">
        <lane id=":B6_8_0" index="0" speed="8.00" length="4.07" shape="61.60,352.80 61.05,356.65 60.96,356.80"/>
    </edge>
    <edge id=":B6_13" function="internal">
        <lane id=":B6_13_0" index="0" speed="8.00" length="10.13" shape="60.96,356.80 59.40,359.40 56.65,361.05 52.80,361.60"/>
    </edge>
    <edge id=":B6_9" function="internal">
        <lane id=":B6_9_0" index="0" speed="6.51" length="9.03" shape="52.80,358.40 55.25,358.05 57.00,357.00 58.05,355.25 58.40,352.80"/>
    </edge>
    <edge id=":B6_10" function="internal">
        <lane id=":B6_10_0" index="0" speed="13.89" length="14.40" shape="52.80,358.40 67.20,358.40"/>
    </edge>
    <edge id=":B6_11" function="internal">
        <lane id=":B6_11_0" index="0" speed="8.00" length="14.19" shape="52.80,358.40 56.65,358.95 59.40,360.60 61.05,363.35 61.60,367.20"/>
    </edge>
    <edge id=":B7_0" function="internal">
        <lane id=":B7_0_0" index="0" speed="6.51" length="9.03" shape="58.40,427.20 58.05,424.75 57.00,423.00 55.25,421.95 52.80,421.60"/>
    </edge>
    <edge id=":B7_1" function="internal">
        <lane id=":B7_1_0" index="0" speed="13.89" length="14.40" shape="58.40,427.20 58.40,412.80"/>
    </edge>
    <edge id=":B7_2" function="internal">
        <lane id=":B7_2_0" index="0" speed="8.00" length="4.07" shape="58.40,427.20 58.95,423.35 59.04,423.20"/>
    </edge>
    <edge id=":B7_12" function="internal">
        <lane id=":B7_12_0" index="0" speed="8.00" length="10.13" shape="59.04,423.20 60.60,420.60 63.35,418.95 67.20,418.40"/>
    </edge>
    <edge id=":B7_3" function="internal">
        <lane id=":B7_3_0" index="0" speed="6.51" length="9.03" shape="67.20,421.60 64.75,421.95 63.00,423.00 61.95,424.75 61.60,427.20"/>
    </edge>
    <edge id=":B7_4" function="internal">
        <lane id=":B7_4_0" index="0" speed="13.89" length="14.40" shape="67.20,421.60 52.80,421.60"/>
    </edge>
    <edge id=":B7_5" function="internal">
        <lane id=":B7_5_0" index="0" speed="8.00" length="14.19" shape="67.20,421.60 63.35,421.05 60.60,419.40 58.95,416.65 58.40,412.80"/>
    </edge>
    <edge id=":B7_6" function="internal">
        <lane id=":B7_6_0" index="0" speed="6.51" length="9.03" shape="61.60,412.80 61.95,415.25 63.00,417.00 64.75,418.05 67.20,418.40"/>
    </edge>
    <edge id=":B7_7" function="internal">
        <lane id=":B7_7_0" index="0" speed="13.89" length="14.40" shape="61.60,412.80 61.60,427.20"/>
    </edge>
    <edge id=":B7_8" function="internal">
        <lane id=":B7_8_0" index="0" speed="8.00" length="4.07" shape="61.60,412.80 61.05,416.65 60.96,416.80"/>
    </edge>
    <edge id=":B7_13" function="internal">
        <lane id=":B7_13_0" index="0" speed="8.00" length="10.13" shape="60.96,416.80 59.40,419.40 56.65,421.05 52.80,421.60"/>
    </edge>
    <edge id=":B7_9" function="internal">
        <lane id=":B7_9_0" index="0" speed="6.51" length="9.03" shape="52.80,418.40 55.25,418.05 57.00,417.00 58.05,415.25 58.40,412.80"/>
    </edge>
    <edge id=":B7_10" function="internal">
        <lane id=":B7_10_0" index="0" speed="13.89" length="14.40" shape="52.80,418.40 67.20,418.40"/>
    </edge>
    <edge id=":B7_11" function="internal">
        <lane id=":B7_11_0" index="0" speed="8.00" length="14.19" shape="52.80,418.40 56.65,418.95 59.40,420.60 61.05,423.35 61.60,427.20"/>
    </edge>
    <edge id=":B8_0" function="internal">
        <lane id=":B8_0_0" index="0" speed="13.89" length="14.40" shape="67.20,481.60 52.80,481.60"/>
    </edge>
    <edge id=":B8_1" function="internal">
        <lane id=":B8_1_0" index="0" speed="8.00" length="4.07" shape="67.20,481.60 63.35,481.05 63.20,480.96"/>
    </edge>
    <edge id=":B8_6" function="internal">
        <lane id=":B8_6_0" index="0" speed="8.00" length="10.13" shape="63.20,480.96 60.60,479.40 58.95,476.65 58.40,472.80"/>
    </edge>
    <edge id=":B8_2" function="internal">
        <lane id=":B8_2_0" index="0" speed="6.51" length="9.03" shape="61.60,472.80 61.95,475.25 63.00,477.00 64.75,478.05 67.20,478.40"/>
    </edge>
    <edge id=":B8_3" function="internal">
        <lane id=":B8_3_0" index="0" speed="8.00" length="14.19" shape="61.60,472.80 61.05,476.65 59.40,479.40 56.65,481.05 52.80,481.60"/>
    </edge>
    <edge id=":B8_4" function="internal">
        <lane id=":B8_4_0" index="0" speed="6.51" length="9.03" shape="52.80,478.40 55.25,478.05 57.00,477.00 58.05,475.25 58.40,472.80"/>
    </edge>
    <edge id=":B8_5" function="internal">
        <lane id=":B8_5_0" index="0" speed="13.89" length="14.40" shape="52.80,478.40 67.20,478.40"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="118.40,7.20 118.05,4.75 117.00,3.00 115.25,1.95 112.80,1.60"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="8.00" length="14.19" shape="118.40,7.20 118.95,3.35 120.60,0.60 123.35,-1.05 127.20,-1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="6.51" length="9.03" shape="127.20,1.60 124.75,1.95 123.00,3.00 121.95,4.75 121.60,7.20"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="13.89" length="14.40" shape="127.20,1.60 112.80,1.60"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="13.89" length="14.40" shape="112.80,-1.60 127.20,-1.60"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="8.00" length="4.07" shape="112.80,-1.60 116.65,-1.05 116.80,-0.96"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="8.00" length="10.13" shape="116.80,-0.96 119.40,0.60 121.05,3.35 121.60,7.20"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="118.40,67.20 118.05,64.75 117.00,63.00 115.25,61.95 112.80,61.60"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="14.40" shape="118.40,67.20 118.40,52.80"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="8.00" length="4.07" shape="118.40,67.20 118.95,63.35 119.04,63.20"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="8.00" length="10.13" shape="119.04,63.20 120.60,60.60 123.35,58.95 127.20,58.40"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="6.51" length="9.03" shape="127.20,61.60 124.75,61.95 123.00,63.00 121.95,64.75 121.60,67.20"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="13.89" length="14.40" shape="127.20,61.60 112.80,61.60"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="8.00" length="14.19" shape="127.20,61.60 123.35,61.05 120.60,59.40 118.95,56.65 118.40,52.80"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="6.51" length="9.03" shape="121.60,52.80 121.95,55.25 123.00,57.00 124.75,58.05 127.20,58.40"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="13.89" length="14.40" shape="121.60,52.80 121.60,67.20"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="8.00" length="4.07" shape="121.60,52.80 121.05,56.65 120.96,56.80"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="8.00" length="10.13" shape="120.96,56.80 119.40,59.40 116.65,61.05 112.80,61.60"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="6.51" length="9.03" shape="112.80,58.40 115.25,58.05 117.00,57.00 118.05,55.25 118.40,52.80"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="13.89" length="14.40" shape="112.80,58.40 127.20,58.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="8.00" length="14.19" shape="112.80,58.40 116.65,58.95 119.40,60.60 121.05,63.35 121.60,67.20"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="118.40,127.20 118.05,124.75 117.00,123.00 115.25,121.95 112.80,121.60"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="14.40" shape="118.40,127.20 118.40,112.80"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="8.00" length="4.07" shape="118.40,127.20 118.95,123.35 119.04,123.20"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="8.00" length="10.13" shape="119.04,123.20 120.60,120.60 123.35,118.95 127.20,118.40"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="6.51" length="9.03" shape="127.20,121.60 124.75,121.95 123.00,123.00 121.95,124.75 121.60,127.20"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="13.89" length="14.40" shape="127.20,121.60 112.80,121.60"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="8.00" length="14.19" shape="127.20,121.60 123.35,121.05 120.60,119.40 118.95,116.65 118.40,112.80"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="6.51" length="9.03" shape="121.60,112.80 121.95,115.25 123.00,117.00 124.75,118.05 127.20,118.40"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="13.89" length="14.40" shape="121.60,112.80 121.60,127.20"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="8.00" length="4.07" shape="121.60,112.80 121.05,116.65 120.96,116.80"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="8.00" length="10.13" shape="120.96,116.80 119.40,119.40 116.65,121.05 112.80,121.60"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="6.51" length="9.03" shape="112.80,118.40 115.25,118.05 117.00,117.00 118.05,115.25 118.40,112.80"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="13.89" length="14.40" shape="112.80,118.40 127.20,118.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="8.00" length="14.19" shape="112.80,118.40 116.65,118.95 119.40,120.60 121.05,123.35 121.60,127.20"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" shape="118.40,187.20 118.05,184.75 117.00,183.00 115.25,181.95 112.80,181.60"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="14.40" shape="118.40,187.20 118.40,172.80"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="8.00" length="4.07" shape="118.40,187.20 118.95,183.35 119.04,183.20"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="8.00" length="10.13" shape="119.04,183.20 120.60,180.60 123.35,178.95 127.20,178.40"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="6.51" length="9.03" shape="127.20,181.60 124.75,181.95 123.00,183.00 121.95,184.75 121.60,187.20"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="13.89" length="14.40" shape="127.20,181.60 112.80,181.60"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="8.00" length="14.19" shape="127.20,181.60 123.35,181.05 120.60,179.40 118.95,176.65 118.40,172.80"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="6.51" length="9.03" shape="121.60,172.80 121.95,175.25 123.00,177.00 124.75,178.05 127.20,178.40"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="13.89" length="14.40" shape="121.60,172.80 121.60,187.20"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="8.00" length="4.07" shape="121.60,172.80 121.05,176.65 120.96,176.80"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="8.00" length="10.13" shape="120.96,176.80 119.40,179.40 116.65,181.05 112.80,181.60"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="6.51" length="9.03" shape="112.80,178.40 115.25,178.05 117.00,177.00 118.05,175.25 118.40,172.80"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="13.89" length="14.40" shape="112.80,178.40 127.20,178.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="8.00" length="14.19" shape="112.80,178.40 116.65,178.95 119.40,180.60 121.05,183.35 121.60,187.20"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="6.51" length="9.03" shape="118.40,247.20 118.05,244.75 117.00,243.00 115.25,241.95 112.80,241.60"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.89" length="14.40" shape="118.40,247.20 118.40,232.80"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="8.00" length="4.07" shape="118.40,247.20 118.95,243.35 119.04,243.20"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="8.00" length="10.13" shape="119.04,243.20 120.60,240.60 123.35,238.95 127.20,238.40"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="6.51" length="9.03" shape="127.20,241.60 124.75,241.95 123.00,243.00 121.95,244.75 121.60,247.20"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="13.89" length="14.40" shape="127.20,241.60 112.80,241.60"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="8.00" length="14.19" shape="127.20,241.60 123.35,241.05 120.60,239.40 118.95,236.65 118.40,232.80"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="6.51" length="9.03" shape="121.60,232.80 121.95,235.25 123.00,237.00 124.75,238.05 127.20,238.40"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="13.89" length="14.40" shape="121.60,232.80 121.60,247.20"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="8.00" length="4.07" shape="121.60,232.80 121.05,236.65 120.96,236.80"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="8.00" length="10.13" shape="120.96,236.80 119.40,239.40 116.65,241.05 112.80,241.60"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="6.51" length="9.03" shape="112.80,238.40 115.25,238.05 117.00,237.00 118.05,235.25 118.40,232.80"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="13.89" length="14.40" shape="112.80,238.40 127.20,238.40"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="8.00" length="14.19" shape="112.80,238.40 116.65,238.95 119.40,240.60 121.05,243.35 121.60,247.20"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="6.51" length="9.03" shape="118.40,307.20 118.05,304.75 117.00,303.00 115.25,301.95 112.80,301.60"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="13.89" length="14.40" shape="118.40,307.20 118.40,292.80"/>
    </edge>
    <edge id=":C5_2" function="internal">
        <lane id=":C5_2_0" index="0" speed="8.00" length="4.07" shape="118.40,307.20 118.95,303.35 119.04,303.20"/>
    </edge>
    <edge id=":C5_12" function="internal">
        <lane id=":C5_12_0" index="0" speed="8.00" length="10.13" shape="119.04,303.20 120.60,300.60 123.35,298.95 127.20,298.40"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="6.51" length="9.03" shape="127.20,301.60 124.75,301.95 123.00,303.00 121.95,304.75 121.60,307.20"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="13.89" length="14.40" shape="127.20,301.60 112.80,301.60"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="8.00" length="14.19" shape="127.20,301.60 123.35,301.05 120.60,299.40 118.95,296.65 118.40,292.80"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" speed="6.51" length="9.03" shape="121.60,292.80 121.95,295.25 123.00,297.00 124.75,298.05 127.20,298.40"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" speed="13.89" length="14.40" shape="121.60,292.80 121.60,307.20"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="8.00" length="4.07" shape="121.60,292.80 121.05,296.65 120.96,296.80"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" speed="8.00" length="10.13" shape="120.96,296.80 119.40,299.40 116.65,301.05 112.80,301.60"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" speed="6.51" length="9.03" shape="112.80,298.40 115.25,298.05 117.00,297.00 118.05,295.25 118.40,292.80"/>
    </edge>
    <edge id=":C5_10" function="internal">
        <lane id=":C5_10_0" index="0" speed="13.89" length="14.40" shape="112.80,298.40 127.20,298.40"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="8.00" length="14.19" shape="112.80,298.40 116.65,298.95 119.40,300.60 121.05,303.35 121.60,307.20"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" speed="6.51" length="9.03" shape="118.40,367.20 118.05,364.75 117.00,363.00 115.25,361.95 112.80,361.60"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" speed="13.89" length="14.40" shape="118.40,367.20 118.40,352.80"/>
    </edge>
    <edge id=":C6_2" function="internal">
        <lane id=":C6_2_0" index="0" speed="8.00" length="4.07" shape="118.40,367.20 118.95,363.35 119.04,363.20"/>
    </edge>
    <edge id=":C6_12" function="internal">
        <lane id=":C6_12_0" index="0" speed="8.00" length="10.13" shape="119.04,363.20 120.60,360.60 123.35,358.95 127.20,358.40"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" speed="6.51" length="9.03" shape="127.20,361.60 124.75,361.95 123.00,363.00 121.95,364.75 121.60,367.20"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" speed="13.89" length="14.40" shape="127.20,361.60 112.80,361.60"/>
    </edge>
    <edge id=":C6_5" function="internal">
        <lane id=":C6_5_0" index="0" speed="8.00" length="14.19" shape="127.20,361.60 123.35,361.05 120.60,359.40 118.95,356.65 118.40,352.80"/>
    </edge>
    <edge id=":C6_6" function="internal">
        <lane id=":C6_6_0" index="0" speed="6.51" length="9.03" shape="121.60,352.80 121.95,355.25 123.00,357.00 124.75,358.05 127.20,358.40"/>
    </edge>
    <edge id=":C6_7" function="internal">
        <lane id=":C6_7_0" index="0" speed="13.89" length="14.40" shape="121.60,352.80 121.60,367.20"/>
    </edge>
    <edge id=":C6_8" function="internal">
        <lane id=":C6_8_0" index="0" speed="8.00" length="4.07" shape="121.60,352.80 121.05,356.65 120.96,356.80"/>
    </edge>
    <edge id=":C6_13" function="internal">
        <lane id=":C6_13_0" index="0" speed="8.00" length="10.13" shape="120.96,356.80 119.40,359.40 116.65,361.05 112.80,361.60"/>
    </edge>
    <edge id=":C6_9" function="internal">
        <lane id=":C6_9_0" index="0" speed="6.51" length="9.03" shape="112.80,358.40 115.25,358.05 117.00,357.00 118.05,355.25 118.40,352.80"/>
    </edge>
    <edge id=":C6_10" function="internal">
        <lane id=":C6_10_0" index="0" speed="13.89" length="14.40" shape="112.80,358.40 127.20,358.40"/>
    </edge>
    <edge id=":C6_11" function="internal">
        <lane id=":C6_11_0" index="0" speed="8.00" length="14.19" shape="112.80,358.40 116.65,358.95 119.40,360.60 121.05,363.35 121.60,367.20"/>
    </edge>
    <edge id=":C7_0" function="internal">
        <lane id=":C7_0_0" index="0" speed="6.51" length="9.03" shape="118.40,427.20 118.05,424.75 117.00,423.00 115.25,421.95 112.80,421.60"/>
    </edge>
    <edge id=":C7_1" function="internal">
        <lane id=":C7_1_0" index="0" speed="13.89" length="14.40" shape="118.40,427.20 118.40,412.80"/>
    </edge>
    <edge id=":C7_2" function="internal">
        <lane id=":C7_2_0" index="0" speed="8.00" length="4.07" shape="118.40,427.20 118.95,423.35 119.04,423.20"/>
    </edge>
    <edge id=":C7_12" function="internal">
        <lane id=":C7_12_0" index="0" speed="8.00" length="10.13" shape="119.04,423.20 120.60,420.60 123.35,418.95 127.20,418.40"/>
    </edge>
    <edge id=":C7_3" function="internal">
        <lane id=":C7_3_0" index="0" speed="6.51" length="9.03" shape="127.20,421.60 124.75,421.95 123.00,423.00 121.95,424.75 121.60,427.20"/>
    </edge>
    <edge id=":C7_4" function="internal">
        <lane id=":C7_4_0" index="0" speed="13.89" length="14.40" shape="127.20,421.60 112.80,421.60"/>
    </edge>
    <edge id=":C7_5" function="internal">
        <lane id=":C7_5_0" index="0" speed="8.00" length="14.19" shape="127.20,421.60 123.35,421.05 120.60,419.40 118.95,416.65 118.40,412.80"/>
    </edge>
    <edge id=":C7_6" function="internal">
        <lane id=":C7_6_0" index="0" speed="6.51" length="9.03" shape="121.60,412.80 121.95,415.25 123.00,417.00 124.75,418.05 127.20,418.40"/>
    </edge>
    <edge id=":C7_7" function="internal">
        <lane id=":C7_7_0" index="0" speed="13.89" length="14.40" shape="121.60,412.80 121.60,427.20"/>
    </edge>
    <edge id=":C7_8" function="internal">
        <lane id=":C7_8_0" index="0" speed="8.00" length="4.07" shape="121.60,412.80 121.05,416.65 120.96,416.80"/>
    </edge>
    <edge id=":C7_13" function="internal">
        <lane id=":C7_13_0" index="0" speed="8.00" length="10.13" shape="120.96,416.80 119.40,419.40 116.65,421.05 112.80,421.60"/>
    </edge>
    <edge id=":C7_9" function="internal">
        <lane id=":C7_9_0" index="0" speed="6.51" length="9.03" shape="112.80,418.40 115.25,418.05 117.00,417.00 118.05,415.25 118.40,412.80"/>
    </edge>
    <edge id=":C7_10" function="internal">
        <lane id=":C7_10_0" index="0" speed="13.89" length="14.40" shape="112.80,418.40 127.20,418.40"/>
    </edge>
    <edge id=":C7_11" function="internal">
        <lane id=":C7_11_0" index="0" speed="8.00" length="14.19" shape="112.80,418.40 116.65,418.95 119.40,420.60 121.05,423.35 121.60,427.20"/>
    </edge>
    <edge id=":C8_0" function="internal">
        <lane id=":C8_0_0" index="0" speed="13.89" length="14.40" shape="127.20,481.60 112.80,481.60"/>
    </edge>
    <edge id=":C8_1" function="internal">
        <lane id=":C8_1_0" index="0" speed="8.00" length="4.07" shape="127.20,481.60 123.35,481.05 123.20,480.96"/>
    </edge>
    <edge id=":C8_6" function="internal">
        <lane id=":C8_6_0" index="0" speed="8.00" length="10.13" shape="123.20,480.96 120.60,479.40 118.95,476.65 118.40,472.80"/>
    </edge>
    <edge id=":C8_2" function="internal">
        <lane id=":C8_2_0" index="0" speed="6.51" length="9.03" shape="121.60,472.80 121.95,475.25 123.00,477.00 124.75,478.05 127.20,478.40"/>
    </edge>
    <edge id=":C8_3" function="internal">
        <lane id=":C8_3_0" index="0" speed="8.00" length="14.19" shape="121.60,472.80 121.05,476.65 119.40,479.40 116.65,481.05 112.80,481.60"/>
    </edge>
    <edge id=":C8_4" function="internal">
        <lane id=":C8_4_0" index="0" speed="6.51" length="9.03" shape="112.80,478.40 115.25,478.05 117.00,477.00 118.05,475.25 118.40,472.80"/>
    </edge>
    <edge id=":C8_5" function="internal">
        <lane id=":C8_5_0" index="0" speed="13.89" length="14.40" shape="112.80,478.40 127.20,478.40"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" shape="178.40,7.20 178.05,4.75 177.00,3.00 175.25,1.95 172.80,1.60"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="8.00" length="14.19" shape="178.40,7.20 178.95,3.35 180.60,0.60 183.35,-1.05 187.20,-1.60"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="6.51" length="9.03" shape="187.20,1.60 184.75,1.95 183.00,3.00 181.95,4.75 181.60,7.20"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="13.89" length="14.40" shape="187.20,1.60 172.80,1.60"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="13.89" length="14.40" shape="172.80,-1.60 187.20,-1.60"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="8.00" length="4.07" shape="172.80,-1.60 176.65,-1.05 176.80,-0.96"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" speed="8.00" length="10.13" shape="176.80,-0.96 179.40,0.60 181.05,3.35 181.60,7.20"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="178.40,67.20 178.05,64.75 177.00,63.00 175.25,61.95 172.80,61.60"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="14.40" shape="178.40,67.20 178.40,52.80"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="8.00" length="4.07" shape="178.40,67.20 178.95,63.35 179.04,63.20"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="8.00" length="10.13" shape="179.04,63.20 180.60,60.60 183.35,58.95 187.20,58.40"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="6.51" length="9.03" shape="187.20,61.60 184.75,61.95 183.00,63.00 181.95,64.75 181.60,67.20"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="13.89" length="14.40" shape="187.20,61.60 172.80,61.60"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="8.00" length="14.19" shape="187.20,61.60 183.35,61.05 180.60,59.40 178.95,56.65 178.40,52.80"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="6.51" length="9.03" shape="181.60,52.80 181.95,55.25 183.00,57.00 184.75,58.05 187.20,58.40"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="13.89" length="14.40" shape="181.60,52.80 181.60,67.20"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="8.00" length="4.07" shape="181.60,52.80 181.05,56.65 180.96,56.80"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="8.00" length="10.13" shape="180.96,56.80 179.40,59.40 176.65,61.05 172.80,61.60"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="6.51" length="9.03" shape="172.80,58.40 175.25,58.05 177.00,57.00 178.05,55.25 178.40,52.80"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="13.89" length="14.40" shape="172.80,58.40 187.20,58.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="8.00" length="14.19" shape="172.80,58.40 176.65,58.95 179.40,60.60 181.05,63.35 181.60,67.20"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="178.40,127.20 178.05,124.75 177.00,123.00 175.25,121.95 172.80,121.60"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="14.40" shape="178.40,127.20 178.40,112.80"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="8.00" length="4.07" shape="178.40,127.20 178.95,123.35 179.04,123.20"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="8.00" length="10.13" shape="179.04,123.20 180.60,120.60 183.35,118.95 187.20,118.40"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="6.51" length="9.03" shape="187.20,121.60 184.75,121.95 183.00,123.00 181.95,124.75 181.60,127.20"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="13.89" length="14.40" shape="187.20,121.60 172.80,121.60"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="8.00" length="14.19" shape="187.20,121.60 183.35,121.05 180.60,119.40 178.95,116.65 178.40,112.80"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="6.51" length="9.03" shape="181.60,112.80 181.95,115.25 183.00,117.00 184.75,118.05 187.20,118.40"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="13.89" length="14.40" shape="181.60,112.80 181.60,127.20"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="8.00" length="4.07" shape="181.60,112.80 181.05,116.65 180.96,116.80"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="8.00" length="10.13" shape="180.96,116.80 179.40,119.40 176.65,121.05 172.80,121.60"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="6.51" length="9.03" shape="172.80,118.40 175.25,118.05 177.00,117.00 178.05,115.25 178.40,112.80"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="13.89" length="14.40" shape="172.80,118.40 187.20,118.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="8.00" length="14.19" shape="172.80,118.40 176.65,118.95 179.40,120.60 181.05,123.35 181.60,127.20"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" shape="178.40,187.20 178.05,184.75 177.00,183.00 175.25,181.95 172.80,181.60"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="14.40" shape="178.40,187.20 178.40,172.80"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="8.00" length="4.07" shape="178.40,187.20 178.95,183.35 179.04,183.20"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="8.00" length="10.13" shape="179.04,183.20 180.60,180.60 183.35,178.95 187.20,178.40"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="6.51" length="9.03" shape="187.20,181.60 184.75,181.95 183.00,183.00 181.95,184.75 181.60,187.20"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="13.89" length="14.40" shape="187.20,181.60 172.80,181.60"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="8.00" length="14.19" shape="187.20,181.60 183.35,181.05 180.60,179.40 178.95,176.65 178.40,172.80"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="6.51" length="9.03" shape="181.60,172.80 181.95,175.25 183.00,177.00 184.75,178.05 187.20,178.40"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="13.89" length="14.40" shape="181.60,172.80 181.60,187.20"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="8.00" length="4.07" shape="181.60,172.80 181.05,176.65 180.96,176.80"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="8.00" length="10.13" shape="180.96,176.80 179.40,179.40 176.65,181.05 172.80,181.60"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="6.51" length="9.03" shape="172.80,178.40 175.25,178.05 177.00,177.00 178.05,175.25 178.40,172.80"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" speed="13.89" length="14.40" shape="172.80,178.40 187.20,178.40"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="8.00" length="14.19" shape="172.80,178.40 176.65,178.95 179.40,180.60 181.05,183.35 181.60,187.20"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="6.51" length="9.03" shape="178.40,247.20 178.05,244.75 177.00,243.00 175.25,241.95 172.80,241.60"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="14.40" shape="178.40,247.20 178.40,232.80"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" speed="8.00" length="4.07" shape="178.40,247.20 178.95,243.35 179.04,243.20"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" speed="8.00" length="10.13" shape="179.04,243.20 180.60,240.60 183.35,238.95 187.20,238.40"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="6.51" length="9.03" shape="187.20,241.60 184.75,241.95 183.00,243.00 181.95,244.75 181.60,247.20"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="13.89" length="14.40" shape="187.20,241.60 172.80,241.60"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="8.00" length="14.19" shape="187.20,241.60 183.35,241.05 180.60,239.40 178.95,236.65 178.40,232.80"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" speed="6.51" length="9.03" shape="181.60,232.80 181.95,235.25 183.00,237.00 184.75,238.05 187.20,238.40"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="13.89" length="14.40" shape="181.60,232.80 181.60,247.20"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="8.00" length="4.07" shape="181.60,232.80 181.05,236.65 180.96,236.80"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" speed="8.00" length="10.13" shape="180.96,236.80 179.40,239.40 176.65,241.05 172.80,241.60"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="6.51" length="9.03" shape="172.80,238.40 175.25,238.05 177.00,237.00 178.05,235.25 178.40,232.80"/>
    </edge>
    <edge id=":D4_10" function="internal">
        <lane id=":D4_10_0" index="0" speed="13.89" length="14.40" shape="172.80,238.40 187.20,238.40"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="8.00" length="14.19" shape="172.80,238.40 176.65,238.95 179.40,240.60 181.05,243.35 181.60,247.20"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="6.51" length="9.03" shape="178.40,307.20 178.05,304.75 177.00,303.00 175.25,301.95 172.80,301.60"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" speed="13.89" length="14.40" shape="178.40,307.20 178.40,292.80"/>
    </edge>
    <edge id=":D5_2" function="internal">
        <lane id=":D5_2_0" index="0" speed="8.00" length="4.07" shape="178.40,307.20 178.95,303.35 179.04,303.20"/>
    </edge>
    <edge id=":D5_12" function="internal">
        <lane id=":D5_12_0" index="0" speed="8.00" length="10.13" shape="179.04,303.20 180.60,300.60 183.35,298.95 187.20,298.40"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="6.51" length="9.03" shape="187.20,301.60 184.75,301.95 183.00,303.00 181.95,304.75 181.60,307.20"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" speed="13.89" length="14.40" shape="187.20,301.60 172.80,301.60"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" speed="8.00" length="14.19" shape="187.20,301.60 183.35,301.05 180.60,299.40 178.95,296.65 178.40,292.80"/>
    </edge>
    <edge id=":D5_6" function="internal">
        <lane id=":D5_6_0" index="0" speed="6.51" length="9.03" shape="181.60,292.80 181.95,295.25 183.00,297.00 184.75,298.05 187.20,298.40"/>
    </edge>
    <edge id=":D5_7" function="internal">
        <lane id=":D5_7_0" index="0" speed="13.89" length="14.40" shape="181.60,292.80 181.60,307.20"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" speed="8.00" length="4.07" shape="181.60,292.80 181.05,296.65 180.96,296.80"/>
    </edge>
    <edge id=":D5_13" function="internal">
        <lane id=":D5_13_0" index="0" speed="8.00" length="10.13" shape="180.96,296.80 179.40,299.40 176.65,301.05 172.80,301.60"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" speed="6.51" length="9.03" shape="172.80,298.40 175.25,298.05 177.00,297.00 178.05,295.25 178.40,292.80"/>
    </edge>
    <edge id=":D5_10" function="internal">
        <lane id=":D5_10_0" index="0" speed="13.89" length="14.40" shape="172.80,298.40 187.20,298.40"/>
    </edge>
    <edge id=":D5_11" function="internal">
        <lane id=":D5_11_0" index="0" speed="8.00" length="14.19" shape="172.80,298.40 176.65,298.95 179.40,300.60 181.05,303.35 181.60,307.20"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" speed="6.51" length="9.03" shape="178.40,367.20 178.05,364.75 177.00,363.00 175.25,361.95 172.80,361.60"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" speed="13.89" length="14.40" shape="178.40,367.20 178.40,352.80"/>
    </edge>
    <edge id=":D6_2" function="internal">
        <lane id=":D6_2_0" index="0" speed="8.00" length="4.07" shape="178.40,367.20 178.95,363.35 179.04,363.20"/>
    </edge>
    <edge id=":D6_12" function="internal">
        <lane id=":D6_12_0" index="0" speed="8.00" length="10.13" shape="179.04,363.20 180.60,360.60 183.35,358.95 187.20,358.40"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" speed="6.51" length="9.03" shape="187.20,361.60 184.75,361.95 183.00,363.00 181.95,364.75 181.60,367.20"/>
    </edge>
    <edge id=":D6_4" function="internal">
        <lane id=":D6_4_0" index="0" speed="13.89" length="14.40" shape="187.20,361.60 172.80,361.60"/>
    </edge>
    <edge id=":D6_5" function="internal">
        <lane id=":D6_5_0" index="0" speed="8.00" length="14.19" shape="187.20,361.60 183.35,361.05 180.60,359.40 178.95,356.65 178.40,352.80"/>
    </edge>
    <edge id=":D6_6" function="internal">
        <lane id=":D6_6_0" index="0" speed="6.51" length="9.03" shape="181.60,352.80 181.95,355.25 183.00,357.00 184.75,358.05 187.20,358.40"/>
    </edge>
    <edge id=":D6_7" function="internal">
        <lane id=":D6_7_0" index="0" speed="13.89" length="14.40" shape="181.60,352.80 181.60,367.20"/>
    </edge>
    <edge id=":D6_8" function="internal">
        <lane id=":D6_8_0" index="0" speed="8.00" length="4.07" shape="181.60,352.80 181.05,356.65 180.96,356.80"/>
    </edge>
    <edge id=":D6_13" function="internal">
        <lane id=":D6_13_0" index="0" speed="8.00" length="10.13" shape="180.96,356.80 179.40,359.40 176.65,361.05 172.80,361.60"/>
    </edge>
    <edge id=":D6_9" function="internal">
        <lane id=":D6_9_0" index="0" speed="6.51" length="9.03" shape="172.80,358.40 175.25,358.05 177.00,357.00 178.05,355.25 178.40,352.80"/>
    </edge>
    <edge id=":D6_10" function="internal">
        <lane id=":D6_10_0" index="0" speed="13.89" length="14.40" shape="172.80,358.40 187.20,358.40"/>
    </edge>
    <edge id=":D6_11" function="internal">
        <lane id=":D6_11_0" index="0" speed="8.00" length="14.19" shape="172.80,358.40 176.65,358.95 179.40,360.60 181.05,363.35 181.60,367.20"/>
    </edge>
    <edge id=":D7_0" function="internal">
        <lane id=":D7_0_0" index="0" speed="6.51" length="9.03" shape="178.40,427.20 178.05,424.75 177.00,423.00 175.25,421.95 172.80,421.60"/>
    </edge>
    <edge id=":D7_1" function="internal">
        <lane id=":D7_1_0" index="0" speed="13.89" length="14.40" shape="178.40,427.20 178.40,412.80"/>
    </edge>
    <edge id=":D7_2" function="internal">
        <lane id=":D7_2_0" index="0" speed="8.00" length="4.07" shape="178.40,427.20 178.95,423.35 179.04,423.20"/>
    </edge>
    <edge id=":D7_12" function="internal">
        <lane id=":D7_12_0" index="0" speed="8.00" length="10.13" shape="179.04,423.20 180.60,420.60 183.35,418.95 187.20,418.40"/>
    </edge>
    <edge id=":D7_3" function="internal">
        <lane id=":D7_3_0" index="0" speed="6.51" length="9.03" shape="187.20,421.60 184.75,421.95 183.00,423.00 181.95,424.75 181.60,427.20"/>
    </edge>
    <edge id=":D7_4" function="internal">
        <lane id=":D7_4_0" index="0" speed="13.89" length="14.40" shape="187.20,421.60 172.80,421.60"/>
    </edge>
    <edge id=":D7_5" function="internal">
        <lane id=":D7_5_0" index="0" speed="8.00" length="14.19" shape="187.20,421.60 183.35,421.05 180.60,419.40 178.95,416.65 178.40,412.80"/>
    </edge>
    <edge id=":D7_6" function="internal">
        <lane id=":D7_6_0" index="0" speed="6.51" length="9.03" shape="181.60,412.80 181.95,415.25 183.00,417.00 184.75,418.05 187.20,418.40"/>
    </edge>
    <edge id=":D7_7" function="internal">
        <lane id=":D7_7_0" index="0" speed="13.89" length="14.40" shape="181.60,412.80 181.60,427.20"/>
    </edge>
    <edge id=":D7_8" function="internal">
        <lane id=":D7_8_0" index="0" speed="8.00" length="4.07" shape="181.60,412.80 181.05,416.65 180.96,416.80"/>
    </edge>
    <edge id=":D7_13" function="internal">
        <lane id=":D7_13_0" index="0" speed="8.00" length="10.13" shape="180.96,416.80 179.40,419.40 176.65,421.05 172.80,421.60"/>
    </edge>
    <edge id=":D7_9" function="internal">
        <lane id=":D7_9_0" index="0" speed="6.51" length="9.03" shape="172.80,418.40 175.25,418.05 177.00,417.00 178.05,415.25 178.40,412.80"/>
    </edge>
    <edge id=":D7_10" function="internal">
        <lane id=":D7_10_0" index="0" speed="13.89" length="14.40" shape="172.80,418.40 187.20,418.40"/>
    </edge>
    <edge id=":D7_11" function="internal">
        <lane id=":D7_11_0" index="0" speed="8.00" length="14.19" shape="172.80,418.40 176.65,418.95 179.40,420.60 181.05,423.35 181.60,427.20"/>
    </edge>
    <edge id=":D8_0" function="internal">
        <lane id=":D8_0_0" index="0" speed="13.89" length="14.40" shape="187.20,481.60 172.80,481.60"/>
    </edge>
    <edge id=":D8_1" function="internal">
        <lane id=":D8_1_0" index="0" speed="8.00" length="4.07" shape="187.20,481.60 183.35,481.05 183.20,480.96"/>
    </edge>
    <edge id=":D8_6" function="internal">
        <lane id=":D8_6_0" index="0" speed="8.00" length="10.13" shape="183.20,480.96 180.60,479.40 178.95,476.65 178.40,472.80"/>
    </edge>
    <edge id=":D8_2" function="internal">
        <lane id=":D8_2_0" index="0" speed="6.51" length="9.03" shape="181.60,472.80 181.95,475.25 183.00,477.00 184.75,478.05 187.20,478.40"/>
    </edge>
    <edge id=":D8_3" function="internal">
        <lane id=":D8_3_0" index="0" speed="8.00" length="14.19" shape="181.60,472.80 181.05,476.65 179.40,479.40 176.65,481.05 172.80,481.60"/>
    </edge>
    <edge id=":D8_4" function="internal">
        <lane id=":D8_4_0" index="0" speed="6.51" length="9.03" shape="172.80,478.40 175.25,478.05 177.00,477.00 178.05,475.25 178.40,472.80"/>
    </edge>
    <edge id=":D8_5" function="internal">
        <lane id=":D8_5_0" index="0" speed="13.89" length="14.40" shape="172.80,478.40 187.20,478.40"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="6.51" length="9.03" shape="238.40,7.20 238.05,4.75 237.00,3.00 235.25,1.95 232.80,1.60"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" speed="8.00" length="14.19" shape="238.40,7.20 238.95,3.35 240.60,0.60 243.35,-1.05 247.20,-1.60"/>
    </edge>
    <edge id=":E0_2" function="internal">
        <lane id=":E0_2_0" index="0" speed="6.51" length="9.03" shape="247.20,1.60 244.75,1.95 243.00,3.00 241.95,4.75 241.60,7.20"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="13.89" length="14.40" shape="247.20,1.60 232.80,1.60"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" speed="13.89" length="14.40" shape="232.80,-1.60 247.20,-1.60"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" speed="8.00" length="4.07" shape="232.80,-1.60 236.65,-1.05 236.80,-0.96"/>
    </edge>
    <edge id=":E0_6" function="internal">
        <lane id=":E0_6_0" index="0" speed="8.00" length="10.13" shape="236.80,-0.96 239.40,0.60 241.05,3.35 241.60,7.20"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.51" length="9.03" shape="238.40,67.20 238.05,64.75 237.00,63.00 235.25,61.95 232.80,61.60"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="14.40" shape="238.40,67.20 238.40,52.80"/>
    </edge>
    <edge id=":E1_2" function="internal">
        <lane id=":E1_2_0" index="0" speed="8.00" length="4.07" shape="238.40,67.20 238.95,63.35 239.04,63.20"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" speed="8.00" length="10.13" shape="239.04,63.20 240.60,60.60 243.35,58.95 247.20,58.40"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="6.51" length="9.03" shape="247.20,61.60 244.75,61.95 243.00,63.00 241.95,64.75 241.60,67.20"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="13.89" length="14.40" shape="247.20,61.60 232.80,61.60"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="8.00" length="14.19" shape="247.20,61.60 243.35,61.05 240.60,59.40 238.95,56.65 238.40,52.80"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" speed="6.51" length="9.03" shape="241.60,52.80 241.95,55.25 243.00,57.00 244.75,58.05 247.20,58.40"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="13.89" length="14.40" shape="241.60,52.80 241.60,67.20"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="8.00" length="4.07" shape="241.60,52.80 241.05,56.65 240.96,56.80"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="8.00" length="10.13" shape="240.96,56.80 239.40,59.40 236.65,61.05 232.80,61.60"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="6.51" length="9.03" shape="232.80,58.40 235.25,58.05 237.00,57.00 238.05,55.25 238.40,52.80"/>
    </edge>
    <edge id=":E1_10" function="internal">
        <lane id=":E1_10_0" index="0" speed="13.89" length="14.40" shape="232.80,58.40 247.20,58.40"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="8.00" length="14.19" shape="232.80,58.40 236.65,58.95 239.40,60.60 241.05,63.35 241.60,67.20"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.51" length="9.03" shape="238.40,127.20 238.05,124.75 237.00,123.00 235.25,121.95 232.80,121.60"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="14.40" shape="238.40,127.20 238.40,112.80"/>
    </edge>
    <edge id=":E2_2" function="internal">
        <lane id=":E2_2_0" index="0" speed="8.00" length="4.07" shape="238.40,127.20 238.95,123.35 239.04,123.20"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" speed="8.00" length="10.13" shape="239.04,123.20 240.60,120.60 243.35,118.95 247.20,118.40"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="6.51" length="9.03" shape="247.20,121.60 244.75,121.95 243.00,123.00 241.95,124.75 241.60,127.20"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="13.89" length="14.40" shape="247.20,121.60 232.80,121.60"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="8.00" length="14.19" shape="247.20,121.60 243.35,121.05 240.60,119.40 238.95,116.65 238.40,112.80"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" speed="6.51" length="9.03" shape="241.60,112.80 241.95,115.25 243.00,117.00 244.75,118.05 247.20,118.40"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" speed="13.89" length="14.40" shape="241.60,112.80 241.60,127.20"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="8.00" length="4.07" shape="241.60,112.80 241.05,116.65 240.96,116.80"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="8.00" length="10.13" shape="240.96,116.80 239.40,119.40 236.65,121.05 232.80,121.60"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="6.51" length="9.03" shape="232.80,118.40 235.25,118.05 237.00,117.00 238.05,115.25 238.40,112.80"/>
    </edge>
    <edge id=":E2_10" function="internal">
        <lane id=":E2_10_0" index="0" speed="13.89" length="14.40" shape="232.80,118.40 247.20,118.40"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="8.00" length="14.19" shape="232.80,118.40 236.65,118.95 239.40,120.60 241.05,123.35 241.60,127.20"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="6.51" length="9.03" shape="238.40,187.20 238.05,184.75 237.00,183.00 235.25,181.95 232.80,181.60"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="13.89" length="14.40" shape="238.40,187.20 238.40,172.80"/>
    </edge>
    <edge id=":E3_2" function="internal">
        <lane id=":E3_2_0" index="0" speed="8.00" length="4.07" shape="238.40,187.20 238.95,183.35 239.04,183.20"/>
    </edge>
    <edge id=":E3_12" function="internal">
        <lane id=":E3_12_0" index="0" speed="8.00" length="10.13" shape="239.04,183.20 240.60,180.60 243.35,178.95 247.20,178.40"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="6.51" length="9.03" shape="247.20,181.60 244.75,181.95 243.00,183.00 241.95,184.75 241.60,187.20"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="13.89" length="14.40" shape="247.20,181.60 232.80,181.60"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="8.00" length="14.19" shape="247.20,181.60 243.35,181.05 240.60,179.40 238.95,176.65 238.40,172.80"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" speed="6.51" length="9.03" shape="241.60,172.80 241.95,175.25 243.00,177.00 244.75,178.05 247.20,178.40"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" speed="13.89" length="14.40" shape="241.60,172.80 241.60,187.20"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="8.00" length="4.07" shape="241.60,172.80 241.05,176.65 240.96,176.80"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" speed="8.00" length="10.13" shape="240.96,176.80 239.40,179.40 236.65,181.05 232.80,181.60"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" speed="6.51" length="9.03" shape="232.80,178.40 235.25,178.05 237.00,177.00 238.05,175.25 238.40,172.80"/>
    </edge>
    <edge id=":E3_10" function="internal">
        <lane id=":E3_10_0" index="0" speed="13.89" length="14.40" shape="232.80,178.40 247.20,178.40"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" speed="8.00" length="14.19" shape="232.80,178.40 236.65,178.95 239.40,180.60 241.05,183.35 241.60,187.20"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="6.51" length="9.03" shape="238.40,247.20 238.05,244.75 237.00,243.00 235.25,241.95 232.80,241.60"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" speed="13.89" length="14.40" shape="238.40,247.20 238.40,232.80"/>
    </edge>
    <edge id=":E4_2" function="internal">
        <lane id=":E4_2_0" index="0" speed="8.00" length="4.07" shape="238.40,247.20 238.95,243.35 239.04,243.20"/>
    </edge>
    <edge id=":E4_12" function="internal">
        <lane id=":E4_12_0" index="0" speed="8.00" length="10.13" shape="239.04,243.20 240.60,240.60 243.35,238.95 247.20,238.40"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="6.51" length="9.03" shape="247.20,241.60 244.75,241.95 243.00,243.00 241.95,244.75 241.60,247.20"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="13.89" length="14.40" shape="247.20,241.60 232.80,241.60"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" speed="8.00" length="14.19" shape="247.20,241.60 243.35,241.05 240.60,239.40 238.95,236.65 238.40,232.80"/>
    </edge>
    <edge id=":E4_6" function="internal">
        <lane id=":E4_6_0" index="0" speed="6.51" length="9.03" shape="241.60,232.80 241.95,235.25 243.00,237.00 244.75,238.05 247.20,238.40"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" speed="13.89" length="14.40" shape="241.60,232.80 241.60,247.20"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" speed="8.00" length="4.07" shape="241.60,232.80 241.05,236.65 240.96,236.80"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" speed="8.00" length="10.13" shape="240.96,236.80 239.40,239.40 236.65,241.05 232.80,241.60"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" speed="6.51" length="9.03" shape="232.80,238.40 235.25,238.05 237.00,237.00 238.05,235.25 238.40,232.80"/>
    </edge>
    <edge id=":E4_10" function="internal">
        <lane id=":E4_10_0" index="0" speed="13.89" length="14.40" shape="232.80,238.40 247.20,238.40"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" speed="8.00" length="14.19" shape="232.80,238.40 236.65,238.95 239.40,240.60 241.05,243.35 241.60,247.20"/>
    </edge>
    <edge id=":E5_0" function="internal">
        <lane id=":E5_0_0" index="0" speed="6.51" length="9.03" shape="238.40,307.20 238.05,304.75 237.00,303.00 235.25,301.95 232.80,301.60"/>
    </edge>
    <edge id=":E5_1" function="internal">
        <lane id=":E5_1_0" index="0" speed="13.89" length="14.40" shape="238.40,307.20 238.40,292.80"/>
    </edge>
    <edge id=":E5_2" function="internal">
        <lane id=":E5_2_0" index="0" speed="8.00" length="4.07" shape="238.40,307.20 238.95,303.35 239.04,303.20"/>
    </edge>
    <edge id=":E5_12" function="internal">
        <lane id=":E5_12_0" index="0" speed="8.00" length="10.13" shape="239.04,303.20 240.60,300.60 243.35,298.95 247.20,298.40"/>
    </edge>
    <edge id=":E5_3" function="internal">
        <lane id=":E5_3_0" index="0" speed="6.51" length="9.03" shape="247.20,301.60 244.75,301.95 243.00,303.00 241.95,304.75 241.60,307.20"/>
    </edge>
    <edge id=":E5_4" function="internal">
        <lane id=":E5_4_0" index="0" speed="13.89" length="14.40" shape="247.20,301.60 232.80,301.60"/>
    </edge>
    <edge id=":E5_5" function="internal">
        <lane id=":E5_5_0" index="0" speed="8.00" length="14.19" shape="247.20,301.60 243.35,301.05 240.60,299.40 238.95,296.65 238.40,292.80"/>
    </edge>
    <edge id=":E5_6" function="internal">
        <lane id=":E5_6_0" index="0" speed="6.51" length="9.03" shape="241.60,292.80 241.95,295.25 243.00,297.00 244.75,298.05 247.20,298.40"/>
    </edge>
    <edge id=":E5_7" function="internal">
        <lane id=":E5_7_0" index="0" speed="13.89" length="14.40" shape="241.60,292.80 241.60,307.20"/>
    </edge>
    <edge id=":E5_8" function="internal">
        <lane id=":E5_8_0" index="0" speed="8.00" length="4.07" shape="241.60,292.80 241.05,296.65 240.96,296.80"/>
    </edge>
    <edge id=":E5_13" function="internal">
        <lane id=":E5_13_0" index="0" speed="8.00" length="10.13" shape="240.96,296.80 239.40,299.40 236.65,301.05 232.80,301.60"/>
    </edge>
    <edge id=":E5_9" function="internal">
        <lane id=":E5_9_0" index="0" speed="6.51" length="9.03" shape="232.80,298.40 235.25,298.05 237.00,297.00 238.05,295.25 238.40,292.80"/>
    </edge>
    <edge id=":E5_10" function="internal">
        <lane id=":E5_10_0" index="0" speed="13.89" length="14.40" shape="232.80,298.40 247.20,298.40"/>
    </edge>
    <edge id=":E5_11" function="internal">
        <lane id=":E5_11_0" index="0" speed="8.00" length="14.19" shape="232.80,298.40 236.65,298.95 239.40,300.60 241.05,303.35 241.60,307.20"/>
    </edge>
    <edge id=":E6_0" function="internal">
        <lane id=":E6_0_0" index="0" speed="6.51" length="9.03" shape="238.40,367.20 238.05,364.75 237.00,363.00 235.25,361.95 232.80,361.60"/>
    </edge>
    <edge id=":E6_1" function="internal">
        <lane id=":E6_1_0" index="0" speed="13.89" length="14.40" shape="238.40,367.20 238.40,352.80"/>
    </edge>
    <edge id=":E6_2" function="internal">
        <lane id=":E6_2_0" index="0" speed="8.00" length="4.07" shape="238.40,367.20 238.95,363.35 239.04,363.20"/>
    </edge>
    <edge id=":E6_12" function="internal">
        <lane id=":E6_12_0" index="0" speed="8.00" length="10.13" shape="239.04,363.20 240.60,360.60 243.35,358.95 247.20,358.40"/>
    </edge>
    <edge id=":E6_3" function="internal">
        <lane id=":E6_3_0" index="0" speed="6.51" length="9.03" shape="247.20,361.60 244.75,361.95 243.00,363.00 241.95,364.75 241.60,367.20"/>
    </edge>
    <edge id=":E6_4" function="internal">
        <lane id=":E6_4_0" index="0" speed="13.89" length="14.40" shape="247.20,361.60 232.80,361.60"/>
    </edge>
    <edge id=":E6_5" function="internal">
        <lane id=":E6_5_0" index="0" speed="8.00" length="14.19" shape="247.20,361.60 243.35,361.05 240.60,359.40 238.95,356.65 238.40,352.80"/>
    </edge>
    <edge id=":E6_6" function="internal">
        <lane id=":E6_6_0" index="0" speed="6.51" length="9.03" shape="241.60,352.80 241.95,355.25 243.00,357.00 244.75,358.05 247.20,358.40"/>
    </edge>
    <edge id=":E6_7" function="internal">
        <lane id=":E6_7_0" index="0" speed="13.89" length="14.40" shape="241.60,352.80 241.60,367.20"/>
    </edge>
    <edge id=":E6_8" function="internal">
        <lane id=":E6_8_0" index="0" speed="8.00" length="4.07" shape="241.60,352.80 241.05,356.65 240.96,356.80"/>
    </edge>
    <edge id=":E6_13" function="internal">
        <lane id=":E6_13_0" index="0" speed="8.00" length="10.13" shape="240.96,356.80 239.40,359.40 236.65,361.05 232.80,361.60"/>
    </edge>
    <edge id=":E6_9" function="internal">
        <lane id=":E6_9_0" index="0" speed="6.51" length="9.03" shape="232.80,358.40 235.25,358.05 237.00,357.00 238.05,355.25 238.40,352.80"/>
    </edge>
    <edge id=":E6_10" function="internal">
        <lane id=":E6_10_0" index="0" speed="13.89" length="14.40" shape="232.80,358.40 247.20,358.40"/>
    </edge>
    <edge id=":E6_11" function="internal">
        <lane id=":E6_11_0" index="0" speed="8.00" length="14.19" shape="232.80,358.40 236.65,358.95 239.40,360.60 241.05,363.35 241.60,367.20"/>
    </edge>
    <edge id=":E7_0" function="internal">
        <lane id=":E7_0_0" index="0" speed="6.51" length="9.03" shape="238.40,427.20 238.05,424.75 237.00,423.00 235.25,421.95 232.80,421.60"/>
    </edge>
    <edge id=":E7_1" function="internal">
        <lane id=":E7_1_0" index="0" speed="13.89" length="14.40" shape="238.40,427.20 238.40,412.80"/>
    </edge>
    <edge id=":E7_2" function="internal">
        <lane id=":E7_2_0" index="0" speed="8.00" length="4.07" shape="238.40,427.20 238.95,423.35 239.04,423.20"/>
    </edge>
    <edge id=":E7_12" function="internal">
        <lane id=":E7_12_0" index="0" speed="8.00" length="10.13" shape="239.04,423.20 240.60,420.60 243.35,418.95 247.20,418.40"/>
    </edge>
    <edge id=":E7_3" function="internal">
        <lane id=":E7_3_0" index="0" speed="6.51" length="9.03" shape="247.20,421.60 244.75,421.95 243.00,423.00 241.95,424.75 241.60,427.20"/>
    </edge>
    <edge id=":E7_4" function="internal">
        <lane id=":E7_4_0" index="0" speed="13.89" length="14.40" shape="247.20,421.60 232.80,421.60"/>
    </edge>
    <edge id=":E7_5" function="internal">
        <lane id=":E7_5_0" index="0" speed="8.00" length="14.19" shape="247.20,421.60 243.35,421.05 240.60,419.40 238.95,416.65 238.40,412.80"/>
    </edge>
    <edge id=":E7_6" function="internal">
        <lane id=":E7_6_0" index="0" speed="6.51" length="9.03" shape="241.60,412.80 241.95,415.25 243.00,417.00 244.75,418.05 247.20,418.40"/>
    </edge>
    <edge id=":E7_7" function="internal">
        <lane id=":E7_7_0" index="0" speed="13.89" length="14.40" shape="241.60,412.80 241.60,427.20"/>
    </edge>
    <edge id=":E7_8" function="internal">
        <lane id=":E7_8_0" index="0" speed="8.00" length="4.07" shape="241.60,412.80 241.05,416.65 240.96,416.80"/>
    </edge>
    <edge id=":E7_13" function="internal">
        <lane id=":E7_13_0" index="0" speed="8.00" length="10.13" shape="240.96,416.80 239.40,419.40 236.65,421.05 232.80,421.60"/>
    </edge>
    <edge id=":E7_9" function="internal">
        <lane id=":E7_9_0" index="0" speed="6.51" length="9.03" shape="232.80,418.40 235.25,418.05 237.00,417.00 238.05,415.25 238.40,412.80"/>
    </edge>
    <edge id=":E7_10" function="internal">
        <lane id=":E7_10_0" index="0" speed="13.89" length="14.40" shape="232.80,418.40 247.20,418.40"/>
    </edge>
    <edge id=":E7_11" function="internal">
        <lane id=":E7_11_0" index="0" speed="8.00" length="14.19" shape="232.80,418.40 236.65,418.95 239.40,420.60 241.05,423.35 241.60,427.20"/>
    </edge>
    <edge id=":E8_0" function="internal">
        <lane id=":E8_0_0" index="0" speed="13.89" length="14.40" shape="247.20,481.60 232.80,481.60"/>
    </edge>
    <edge id=":E8_1" function="internal">
        <lane id=":E8_1_0" index="0" speed="8.00" length="4.07" shape="247.20,481.60 243.35,481.05 243.20,480.96"/>
    </edge>
    <edge id=":E8_6" function="internal">
        <lane id=":E8_6_0" index="0" speed="8.00" length="10.13" shape="243.20,480.96 240.60,479.40 238.95,476.65 238.40,472.80"/>
    </edge>
    <edge id=":E8_2" function="internal">
        <lane id=":E8_2_0" index="0" speed="6.51" length="9.03" shape="241.60,472.80 241.95,475.25 243.00,477.00 244.75,478.05 247.20,478.40"/>
    </edge>
    <edge id=":E8_3" function="internal">
        <lane id=":E8_3_0" index="0" speed="8.00" length="14.19" shape="241.60,472.80 241.05,476.65 239.40,479.40 236.65,481.05 232.80,481.60"/>
    </edge>
    <edge id=":E8_4" function="internal">
        <lane id=":E8_4_0" index="0" speed="6.51" length="9.03" shape="232.80,478.40 235.25,478.05 237.00,477.00 238.05,475.25 238.40,472.80"/>
    </edge>
    <edge id=":E8_5" function="internal">
        <lane id=":E8_5_0" index="0" speed="13.89" length="14.40" shape="232.80,478.40 247.20,478.40"/>
    </edge>
    <edge id=":F0_0" function="internal">
        <lane id=":F0_0_0" index="0" speed="6.51" length="9.03" shape="298.40,7.20 298.05,4.75 297.00,3.00 295.25,1.95 292.80,1.60"/>
    </edge>
    <edge id=":F0_1" function="internal">
        <lane id=":F0_1_0" index="0" speed="8.00" length="14.19" shape="298.40,7.20 298.95,3.35 300.60,0.60 303.35,-1.05 307.20,-1.60"/>
    </edge>
    <edge id=":F0_2" function="internal">
        <lane id=":F0_2_0" index="0" speed="6.51" length="9.03" shape="307.20,1.60 304.75,1.95 303.00,3.00 301.95,4.75 301.60,7.20"/>
    </edge>
    <edge id=":F0_3" function="internal">
        <lane id=":F0_3_0" index="0" speed="13.89" length="14.40" shape="307.20,1.60 292.80,1.60"/>
    </edge>
    <edge id=":F0_4" function="internal">
        <lane id=":F0_4_0" index="0" speed="13.89" length="14.40" shape="292.80,-1.60 307.20,-1.60"/>
    </edge>
    <edge id=":F0_5" function="internal">
        <lane id=":F0_5_0" index="0" speed="8.00" length="4.07" shape="292.80,-1.60 296.65,-1.05 296.80,-0.96"/>
    </edge>
    <edge id=":F0_6" function="internal">
        <lane id=":F0_6_0" index="0" speed="8.00" length="10.13" shape="296.80,-0.96 299.40,0.60 301.05,3.35 301.60,7.20"/>
    </edge>
    <edge id=":F1_0" function="internal">
        <lane id=":F1_0_0" index="0" speed="6.51" length="9.03" shape="298.40,67.20 298.05,64.75 297.00,63.00 295.25,61.95 292.80,61.60"/>
    </edge>
    <edge id=":F1_1" function="internal">
        <lane id=":F1_1_0" index="0" speed="13.89" length="14.40" shape="298.40,67.20 298.40,52.80"/>
    </edge>
    <edge id=":F1_2" function="internal">
        <lane id=":F1_2_0" index="0" speed="8.00" length="4.07" shape="298.40,67.20 298.95,63.35 299.04,63.20"/>
    </edge>
    <edge id=":F1_12" function="internal">
        <lane id=":F1_12_0" index="0" speed="8.00" length="10.13" shape="299.04,63.20 300.60,60.60 303.35,58.95 307.20,58.40"/>
    </edge>
    <edge id=":F1_3" function="internal">
        <lane id=":F1_3_0" index="0" speed="6.51" length="9.03" shape="307.20,61.60 304.75,61.95 303.00,63.00 301.95,64.75 301.60,67.20"/>
    </edge>
    <edge id=":F1_4" function="internal">
        <lane id=":F1_4_0" index="0" speed="13.89" length="14.40" shape="307.20,61.60 292.80,61.60"/>
    </edge>
    <edge id=":F1_5" function="internal">
        <lane id=":F1_5_0" index="0" speed="8.00" length="14.19" shape="307.20,61.60 303.35,61.05 300.60,59.40 298.95,56.65 298.40,52.80"/>
    </edge>
    <edge id=":F1_6" function="internal">
        <lane id=":F1_6_0" index="0" speed="6.51" length="9.03" shape="301.60,52.80 301.95,55.25 303.00,57.00 304.75,58.05 307.20,58.40"/>
    </edge>
    <edge id=":F1_7" function="internal">
        <lane id=":F1_7_0" index="0" speed="13.89" length="14.40" shape="301.60,52.80 301.60,67.20"/>
    </edge>
    <edge id=":F1_8" function="internal">
        <lane id=":F1_8_0" index="0" speed="8.00" length="4.07" shape="301.60,52.80 301.05,56.65 300.96,56.80"/>
    </edge>
    <edge id=":F1_13" function="internal">
        <lane id=":F1_13_0" index="0" speed="8.00" length="10.13" shape="300.96,56.80 299.40,59.40 296.65,61.05 292.80,61.60"/>
    </edge>
    <edge id=":F1_9" function="internal">
        <lane id=":F1_9_0" index="0" speed="6.51" length="9.03" shape="292.80,58.40 295.25,58.05 297.00,57.00 298.05,55.25 298.40,52.80"/>
    </edge>
    <edge id=":F1_10" function="internal">
        <lane id=":F1_10_0" index="0" speed="13.89" length="14.40" shape="292.80,58.40 307.20,58.40"/>
    </edge>
    <edge id=":F1_11" function="internal">
        <lane id=":F1_11_0" index="0" speed="8.00" length="14.19" shape="292.80,58.40 296.65,58.95 299.40,60.60 301.05,63.35 301.60,67.20"/>
    </edge>
    <edge id=":F2_0" function="internal">
        <lane id=":F2_0_0" index="0" speed="6.51" length="9.03" shape="298.40,127.20 298.05,124.75 297.00,123.00 295.25,121.95 292.80,121.60"/>
    </edge>
    <edge id=":F2_1" function="internal">
        <lane id=":F2_1_0" index="0" speed="13.89" length="14.40" shape="298.40,127.20 298.40,112.80"/>
    </edge>
    <edge id=":F2_2" function="internal">
        <lane id=":F2_2_0" index="0" speed="8.00" length="4.07" shape="298.40,127.20 298.95,123.35 299.04,123.20"/>
    </edge>
    <edge id=":F2_12" function="internal">
        <lane id=":F2_12_0" index="0" speed="8.00" length="10.13" shape="299.04,123.20 300.60,120.60 303.35,118.95 307.20,118.40"/>
    </edge>
    <edge id=":F2_3" function="internal">
        <lane id=":F2_3_0" index="0" speed="6.51" length="9.03" shape="307.20,121.60 304.75,121.95 303.00,123.00 301.95,124.75 301.60,127.20"/>
    </edge>
    <edge id=":F2_4" function="internal">
        <lane id=":F2_4_0" index="0" speed="13.89" length="14.40" shape="307.20,121.60 292.80,121.60"/>
    </edge>
    <edge id=":F2_5" function="internal">
        <lane id=":F2_5_0" index="0" speed="8.00" length="14.19" shape="307.20,121.60 303.35,121.05 300.60,119.40 298.95,116.65 298.40,112.80"/>
    </edge>
    <edge id=":F2_6" function="internal">
        <lane id=":F2_6_0" index="0" speed="6.51" length="9.03" shape="301.60,112.80 301.95,115.25 303.00,117.00 304.75,118.05 307.20,118.40"/>
    </edge>
    <edge id=":F2_7" function="internal">
        <lane id=":F2_7_0" index="0" speed="13.89" length="14.40" shape="301.60,112.80 301.60,127.20"/>
    </edge>
    <edge id=":F2_8" function="internal">
        <lane id=":F2_8_0" index="0" speed="8.00" length="4.07" shape="301.60,112.80 301.05,116.65 300.96,116.80"/>
    </edge>
    <edge id=":F2_13" function="internal">
        <lane id=":F2_13_0" index="0" speed="8.00" length="10.13" shape="300.96,116.80 299.40,119.40 296.65,121.05 292.80,121.60"/>
    </edge>
    <edge id=":F2_9" function="internal">
        <lane id=":F2_9_0" index="0" speed="6.51" length="9.03" shape="292.80,118.40 295.25,118.05 297.00,117.00 298.05,115.25 298.40,112.80"/>
    </edge>
    <edge id=":F2_10" function="internal">
        <lane id=":F2_10_0" index="0" speed="13.89" length="14.40" shape="292.80,118.40 307.20,118.40"/>
    </edge>
    <edge id=":F2_11" function="internal">
        <lane id=":F2_11_0" index="0" speed="8.00" length="14.19" shape="292.80,118.40 296.65,118.95 299.40,120.60 301.05,123.35 301.60,127.20"/>
    </edge>
    <edge id=":F3_0" function="internal">
        <lane id=":F3_0_0" index="0" speed="6.51" length="9.03" shape="298.40,187.20 298.05,184.75 297.00,183.00 295.25,181.95 292.80,181.60"/>
    </edge>
    <edge id=":F3_1" function="internal">
        <lane id=":F3_1_0" index="0" speed="13.89" length="14.40" shape="298.40,187.20 298.40,172.80"/>
    </edge>
    <edge id=":F3_2" function="internal">
        <lane id=":F3_2_0" index="0" speed="8.00" length="4.07" shape="298.40,187.20 298.95,183.35 299.04,183.20"/>
    </edge>
    <edge id=":F3_12" function="internal">
        <lane id=":F3_12_0" index="0" speed="8.00" length="10.13" shape="299.04,183.20 300.60,180.60 303.35,178.95 307.20,178.40"/>
    </edge>
    <edge id=":F3_3" function="internal">
        <lane id=":F3_3_0" index="0" speed="6.51" length="9.03" shape="307.20,181.60 304.75,181.95 303.00,183.00 301.95,184.75 301.60,187.20"/>
    </edge>
    <edge id=":F3_4" function="internal">
        <lane id=":F3_4_0" index="0" speed="13.89" length="14.40" shape="307.20,181.60 292.80,181.60"/>
    </edge>
    <edge id=":F3_5" function="internal">
        <lane id=":F3_5_0" index="0" speed="8.00" length="14.19" shape="307.20,181.60 303.35,181.05 300.60,179.40 298.95,176.65 298.40,172.80"/>
    </edge>
    <edge id=":F3_6" function="internal">
        <lane id=":F3_6_0" index="0" speed="6.51" length="9.03" shape="301.60,172.80 301.95,175.25 303.00,177.00 304.75,178.05 307.20,178.40"/>
    </edge>
    <edge id=":F3_7" function="internal">
        <lane id=":F3_7_0" index="0" speed="13.89" length="14.40" shape="301.60,172.80 301.60,187.20"/>
    </edge>
    <edge id=":F3_8" function="internal">
        <lane id=":F3_8_0" index="0" speed="8.00" length="4.07" shape="301.60,172.80 301.05,176.65 300.96,176.80"/>
    </edge>
    <edge id=":F3_13" function="internal">
        <lane id=":F3_13_0" index="0" speed="8.00" length="10.13" shape="300.96,176.80 299.40,179.40 296.65,181.05 292.80,181.60"/>
    </edge>
    <edge id=":F3_9" function="internal">
        <lane id=":F3_9_0" index="0" speed="6.51" length="9.03" shape="292.80,178.40 295.25,178.05 297.00,177.00 298.05,175.25 298.40,172.80"/>
    </edge>
    <edge id=":F3_10" function="internal">
        <lane id=":F3_10_0" index="0" speed="13.89" length="14.40" shape="292.80,178.40 307.20,178.40"/>
    </edge>
    <edge id=":F3_11" function="internal">
        <lane id=":F3_11_0" index="0" speed="8.00" length="14.19" shape="292.80,178.40 296.65,178.95 299.40,180.60 301.05,183.35 301.60,187.20"/>
    </edge>
    <edge id=":F4_0" function="internal">
        <lane id=":F4_0_0" index="0" speed="6.51" length="9.03" shape="298.40,247.20 298.05,244.75 297.00,243.00 295.25,241.95 292.80,241.60"/>
    </edge>
    <edge id=":F4_1" function="internal">
        <lane id=":F4_1_0" index="0" speed="13.89" length="14.40" shape="298.40,247.20 298.40,232.80"/>
    </edge>
    <edge id=":F4_2" function="internal">
        <lane id=":F4_2_0" index="0" speed="8.00" length="4.07" shape="298.40,247.20 298.95,243.35 299.04,243.20"/>
    </edge>
    <edge id=":F4_12" function="internal">
        <lane id=":F4_12_0" index="0" speed="8.00" length="10.13" shape="299.04,243.20 300.60,240.60 303.35,238.95 307.20,238.40"/>
    </edge>
    <edge id=":F4_3" function="internal">
        <lane id=":F4_3_0" index="0" speed="6.51" length="9.03" shape="307.20,241.60 304.75,241.95 303.00,243.00 301.95,244.75 301.60,247.20"/>
    </edge>
    <edge id=":F4_4" function="internal">
        <lane id=":F4_4_0" index="0" speed="13.89" length="14.40" shape="307.20,241.60 292.80,241.60"/>
    </edge>
    <edge id=":F4_5" function="internal">
        <lane id=":F4_5_0" index="0" speed="8.00" length="14.19" shape="307.20,241.60 303.35,241.05 300.60,239.40 298.95,236.65 298.40,232.80"/>
    </edge>
    <edge id=":F4_6" function="internal">
        <lane id=":F4_6_0" index="0" speed="6.51" length="9.03" shape="301.60,232.80 301.95,235.25 303.00,237.00 304.75,238.05 307.20,238.40"/>
    </edge>
    <edge id=":F4_7" function="internal">
        <lane id=":F4_7_0" index="0" speed="13.89" length="14.40" shape="301.60,232.80 301.60,247.20"/>
    </edge>
    <edge id=":F4_8" function="internal">
        <lane id=":F4_8_0" index="0" speed="8.00" length="4.07" shape="301.60,232.80 301.05,236.65 300.96,236.80"/>
    </edge>
    <edge id=":F4_13" function="internal">
        <lane id=":F4_13_0" index="0" speed="8.00" length="10.13" shape="300.96,236.80 299.40,239.40 296.65,241.05 292.80,241.60"/>
    </edge>
    <edge id=":F4_9" function="internal">
        <lane id=":F4_9_0" index="0" speed="6.51" length="9.03" shape="292.80,238.40 295.25,238.05 297.00,237.00 298.05,235.25 298.40,232.80"/>
    </edge>
    <edge id=":F4_10" function="internal">
        <lane id=":F4_10_0" index="0" speed="13.89" length="14.40" shape="292.80,238.40 307.20,238.40"/>
    </edge>
    <edge id=":F4_11" function="internal">
        <lane id=":F4_11_0" index="0" speed="8.00" length="14.19" shape="292.80,238.40 296.65,238.95 299.40,240.60 301.05,243.35 301.60,247.20"/>
    </edge>
    <edge id=":F5_0" function="internal">
        <lane id=":F5_0_0" index="0" speed="6.51" length="9.03" shape="298.40,307.20 298.05,304.75 297.00,303.00 295.25,301.95 292.80,301.60"/>
    </edge>
    <edge id=":F5_1" function="internal">
        <lane id=":F5_1_0" index="0" speed="13.89" length="14.40" shape="298.40,307.20 298.40,292.80"/>
    </edge>
    <edge id=":F5_2" function="internal">
        <lane id=":F5_2_0" index="0" speed="8.00" length="4.07" shape="298.40,307.20 298.95,303.35 299.04,303.20"/>
    </edge>
    <edge id=":F5_12" function="internal">
        <lane id=":F5_12_0" index="0" speed="8.00" length="10.13" shape="299.04,303.20 300.60,300.60 303.35,298.95 307.20,298.40"/>
    </edge>
    <edge id=":F5_3" function="internal">
        <lane id=":F5_3_0" index="0" speed="6.51" length="9.03" shape="307.20,301.60 304.75,301.95 303.00,303.00 301.95,304.75 301.60,307.20"/>
    </edge>
    <edge id=":F5_4" function="internal">
        <lane id=":F5_4_0" index="0" speed="13.89" length="14.40" shape="307.20,301.60 292.80,301.60"/>
    </edge>
    <edge id=":F5_5" function="internal">
        <lane id=":F5_5_0" index="0" speed="8.00" length="14.19" shape="307.20,301.60 303.35,301.05 300.60,299.40 298.95,296.65 298.40,292.80"/>
    </edge>
    <edge id=":F5_6" function="internal">
        <lane id=":F5_6_0" index="0" speed="6.51" length="9.03" shape="301.60,292.80 301.95,295.25 303.00,297.00 304.75,298.05 307.20,298.40"/>
    </edge>
    <edge id=":F5_7" function="internal">
        <lane id=":F5_7_0" index="0" speed="13.89" length="14.40" shape="301.60,292.80 301.60,307.20"/>
    </edge>
    <edge id=":F5_8" function="internal">
        <lane id=":F5_8_0" index="0" speed="8.00" length="4.07" shape="301.60,292.80 301.05,296.65 300.96,296.80"/>
    </edge>
    <edge id=":F5_13" function="internal">
        <lane id=":F5_13_0" index="0" speed="8.00" length="10.13" shape="300.96,296.80 299.40,299.40 296.65,301.05 292.80,301.60"/>
    </edge>
    <edge id=":F5_9" function="internal">
        <lane id=":F5_9_0" index="0" speed="6.51" length="9.03" shape="292.80,298.40 295.25,298.05 297.00,297.00 298.05,295.25 298.40,292.80"/>
    </edge>
    <edge id=":F5_10" function="internal">
        <lane id=":F5_10_0" index="0" speed="13.89" length="14.40" shape="292.80,298.40 307.20,298.40"/>
    </edge>
    <edge id=":F5_11" function="internal">
        <lane id=":F5_11_0" index="0" speed="8.00" length="14.19" shape="292.80,298.40 296.65,298.95 299.40,300.60 301.05,303.35 301.60,307.20"/>
    </edge>
    <edge id=":F6_0" function="internal">
        <lane id=":F6_0_0" index="0" speed="6.51" length="9.03" shape="298.40,367.20 298.05,364.75 297.00,363.00 295.25,361.95 292.80,361.60"/>
    </edge>
    <edge id=":F6_1" function="internal">
        <lane id=":F6_1_0" index="0" speed="13.89" length="14.40" shape="298.40,367.20 298.40,352.80"/>
    </edge>
    <edge id=":F6_2" function="internal">
        <lane id=":F6_2_0" index="0" speed="8.00" length="4.07" shape="298.40,367.20 298.95,363.35 299.04,363.20"/>
    </edge>
    <edge id=":F6_12" function="internal">
        <lane id=":F6_12_0" index="0" speed="8.00" length="10.13" shape="299.04,363.20 300.60,360.60 303.35,358.95 307.20,358.40"/>
    </edge>
    <edge id=":F6_3" function="internal">
        <lane id=":F6_3_0" index="0" speed="6.51" length="9.03" shape="307.20,361.60 304.75,361.95 303.00,363.00 301.95,364.75 301.60,367.20"/>
    </edge>
    <edge id=":F6_4" function="internal">
        <lane id=":F6_4_0" index="0" speed="13.89" length="14.40" shape="307.20,361.60 292.80,361.60"/>
    </edge>
    <edge id=":F6_5" function="internal">
        <lane id=":F6_5_0" index="0" speed="8.00" length="14.19" shape="307.20,361.60 303.35,361.05 300.60,359.40 298.95,356.65 298.40,352.80"/>
    </edge>
    <edge id=":F6_6" function="internal">
        <lane id=":F6_6_0" index="0" speed="6.51" length="9.03" shape="301.60,352.80 301.95,355.25 303.00,357.00 304.75,358.05 307.20,358.40"/>
    </edge>
    <edge id=":F6_7" function="internal">
        <lane id=":F6_7_0" index="0" speed="13.89" length="14.40" shape="301.60,352.80 301.60,367.20"/>
    </edge>
    <edge id=":F6_8" function="internal">
        <lane id=":F6_8_0" index="0" speed="8.00" length="4.07" shape="301.60,352.80 301.05,356.65 300.96,356.80"/>
    </edge>
    <edge id=":F6_13" function="internal">
        <lane id=":F6_13_0" index="0" speed="8.00" length="10.13" shape="300.96,356.80 299.40,359.40 296.65,361.05 292.80,361.60"/>
    </edge>
    <edge id=":F6_9" function="internal">
        <lane id=":F6_9_0" index="0" speed="6.51" length="9.03" shape="292.80,358.40 295.25,358.05 297.00,357.00 298.05,355.25 298.40,352.80"/>
    </edge>
    <edge id=":F6_10" function="internal">
        <lane id=":F6_10_0" index="0" speed="13.89" length="14.40" shape="292.80,358.40 307.20,358.40"/>
    </edge>
    <edge id=":F6_11" function="internal">
        <lane id=":F6_11_0" index="0" speed="8.00" length="14.19" shape="292.80,358.40 296.65,358.95 299.40,360.60 301.05,363.35 301.60,367.20"/>
    </edge>
    <edge id=":F7_0" function="internal">
        <lane id=":F7_0_0" index="0" speed="6.51" length="9.03" shape="298.40,427.20 298.05,424.75 297.00,423.00 295.25,421.95 292.80,421.60"/>
    </edge>
    <edge id=":F7_1" function="internal">
        <lane id=":F7_1_0" index="0" speed="13.89" length="14.40" shape="298.40,427.20 298.40,412.80"/>
    </edge>
    <edge id=":F7_2" function="internal">
        <lane id=":F7_2_0" index="0" speed="8.00" length="4.07" shape="298.40,427.20 298.95,423.35 299.04,423.20"/>
    </edge>
    <edge id=":F7_12" function="internal">
        <lane id=":F7_12_0" index="0" speed="8.00" length="10.13" shape="299.04,423.20 300.60,420.60 303.35,418.95 307.20,418.40"/>
    </edge>
    <edge id=":F7_3" function="internal">
        <lane id=":F7_3_0" index="0" speed="6.51" length="9.03" shape="307.20,421.60 304.75,421.95 303.00,423.00 301.95,424.75 301.60,427.20"/>
    </edge>
    <edge id=":F7_4" function="internal">
        <lane id=":F7_4_0" index="0" speed="13.89" length="14.40" shape="307.20,421.60 292.80,421.60"/>
    </edge>
    <edge id=":F7_5" function="internal">
        <lane id=":F7_5_0" index="0" speed="8.00" length="14.19" shape="307.20,421.60 303.35,421.05 300.60,419.40 298.95,416.65 298.40,412.80"/>
    </edge>
    <edge id=":F7_6" function="internal">
        <lane id=":F7_6_0" index="0" speed="6.51" length="9.03" shape="301.60,412.80 301.95,415.25 303.00,417.00 304.75,418.05 307.20,418.40"/>
    </edge>
    <edge id=":F7_7" function="internal">
        <lane id=":F7_7_0" index="0" speed="13.89" length="14.40" shape="301.60,412.80 301.60,427.20"/>
    </edge>
    <edge id=":F7_8" function="internal">
        <lane id=":F7_8_0" index="0" speed="8.00" length="4.07" shape="301.60,412.80 301.05,416.65 300.96,416.80"/>
    </edge>
    <edge id=":F7_13" function="internal">
        <lane id=":F7_13_0" index="0" speed="8.00" length="10.13" shape="300.96,416.80 299.40,419.40 296.65,421.05 292.80,421.60"/>
    </edge>
    <edge id=":F7_9" function="internal">
        <lane id=":F7_9_0" index="0" speed="6.51" length="9.03" shape="292.80,418.40 295.25,418.05 297.00,417.00 298.05,415.25 298.40,412.80"/>
    </edge>
    <edge id=":F7_10" function="internal">
        <lane id=":F7_10_0" index="0" speed="13.89" length="14.40" shape="292.80,418.40 307.20,418.40"/>
    </edge>
    <edge id=":F7_11" function="internal">
        <lane id=":F7_11_0" index="0" speed="8.00" length="14.19" shape="292.80,418.40 296.65,418.95 299.40,420.60 301.05,423.35 301.60,427.20"/>
    </edge>
    <edge id=":F8_0" function="internal">
        <lane id=":F8_0_0" index="0" speed="13.89" length="14.40" shape="307.20,481.60 292.80,481.60"/>
    </edge>
    <edge id=":F8_1" function="internal">
        <lane id=":F8_1_0" index="0" speed="8.00" length="4.07" shape="307.20,481.60 303.35,481.05 303.20,480.96"/>
    </edge>
    <edge id=":F8_6" function="internal">
        <lane id=":F8_6_0" index="0" speed="8.00" length="10.13" shape="303.20,480.96 300.60,479.40 298.95,476.65 298.40,472.80"/>
    </edge>
    <edge id=":F8_2" function="internal">
        <lane id=":F8_2_0" index="0" speed="6.51" length="9.03" shape="301.60,472.80 301.95,475.25 303.00,477.00 304.75,478.05 307.20,478.40"/>
    </edge>
    <edge id=":F8_3" function="internal">
        <lane id=":F8_3_0" index="0" speed="8.00" length="14.19" shape="301.60,472.80 301.05,476.65 299.40,479.40 296.65,481.05 292.80,481.60"/>
    </edge>
    <edge id=":F8_4" function="internal">
        <lane id=":F8_4_0" index="0" speed="6.51" length="9.03" shape="292.80,478.40 295.25,478.05 297.00,477.00 298.05,475.25 298.40,472.80"/>
    </edge>
    <edge id=":F8_5" function="internal">
        <lane id=":F8_5_0" index="0" speed="13.89" length="14.40" shape="292.80,478.40 307.20,478.40"/>
    </edge>
    <edge id=":G0_0" function="internal">
        <lane id=":G0_0_0" index="0" speed="6.51" length="9.03" shape="358.40,7.20 358.05,4.75 357.00,3.00 355.25,1.95 352.80,1.60"/>
    </edge>
    <edge id=":G0_1" function="internal">
        <lane id=":G0_1_0" index="0" speed="8.00" length="14.19" shape="358.40,7.20 358.95,3.35 360.60,0.60 363.35,-1.05 367.20,-1.60"/>
    </edge>
    <edge id=":G0_2" function="internal">
        <lane id=":G0_2_0" index="0" speed="6.51" length="9.03" shape="367.20,1.60 364.75,1.95 363.00,3.00 361.95,4.75 361.60,7.20"/>
    </edge>
    <edge id=":G0_3" function="internal">
        <lane id=":G0_3_0" index="0" speed="13.89" length="14.40" shape="367.20,1.60 352.80,1.60"/>
    </edge>
    <edge id=":G0_4" function="internal">
        <lane id=":G0_4_0" index="0" speed="13.89" length="14.40" shape="352.80,-1.60 367.20,-1.60"/>
    </edge>
    <edge id=":G0_5" function="internal">
        <lane id=":G0_5_0" index="0" speed="8.00" length="4.07" shape="352.80,-1.60 356.65,-1.05 356.80,-0.96"/>
    </edge>
    <edge id=":G0_6" function="internal">
        <lane id=":G0_6_0" index="0" speed="8.00" length="10.13" shape="356.80,-0.96 359.40,0.60 361.05,3.35 361.60,7.20"/>
    </edge>
    <edge id=":G1_0" function="internal">
        <lane id=":G1_0_0" index="0" speed="6.51" length="9.03" shape="358.40,67.20 358.05,64.75 357.00,63.00 355.25,61.95 352.80,61.60"/>
    </edge>
    <edge id=":G1_1" function="internal">
        <lane id=":G1_1_0" index="0" speed="13.89" length="14.40" shape="358.40,67.20 358.40,52.80"/>
    </edge>
    <edge id=":G1_2" function="internal">
        <lane id=":G1_2_0" index="0" speed="8.00" length="4.07" shape="358.40,67.20 358.95,63.35 359.04,63.20"/>
    </edge>
    <edge id=":G1_12" function="internal">
        <lane id=":G1_12_0" index="0" speed="8.00" length="10.13" shape="359.04,63.20 360.60,60.60 363.35,58.95 367.20,58.40"/>
    </edge>
    <edge id=":G1_3" function="internal">
        <lane id=":G1_3_0" index="0" speed="6.51" length="9.03" shape="367.20,61.60 364.75,61.95 363.00,63.00 361.95,64.75 361.60,67.20"/>
    </edge>
    <edge id=":G1_4" function="internal">
        <lane id=":G1_4_0" index="0" speed="13.89" length="14.40" shape="367.20,61.60 352.80,61.60"/>
    </edge>
    <edge id=":G1_5" function="internal">
        <lane id=":G1_5_0" index="0" speed="8.00" length="14.19" shape="367.20,61.60 363.35,61.05 360.60,59.40 358.95,56.65 358.40,52.80"/>
    </edge>
    <edge id=":G1_6" function="internal">
        <lane id=":G1_6_0" index="0" speed="6.51" length="9.03" shape="361.60,52.80 361.95,55.25 363.00,57.00 364.75,58.05 367.20,58.40"/>
    </edge>
    <edge id=":G1_7" function="internal">
        <lane id=":G1_7_0" index="0" speed="13.89" length="14.40" shape="361.60,52.80 361.60,67.20"/>
    </edge>
    <edge id=":G1_8" function="internal">
        <lane id=":G1_8_0" index="0" speed="8.00" length="4.07" shape="361.60,52.80 361.05,56.65 360.96,56.80"/>
    </edge>
    <edge id=":G1_13" function="internal">
        <lane id=":G1_13_0" index="0" speed="8.00" length="10.13" shape="360.96,56.80 359.40,59.40 356.65,61.05 352.80,61.60"/>
    </edge>
    <edge id=":G1_9" function="internal">
        <lane id=":G1_9_0" index="0" speed="6.51" length="9.03" shape="352.80,58.40 355.25,58.05 357.00,57.00 358.05,55.25 358.40,52.80"/>
    </edge>
    <edge id=":G1_10" function="internal">
        <lane id=":G1_10_0" index="0" speed="13.89" length="14.40" shape="352.80,58.40 367.20,58.40"/>
    </edge>
    <edge id=":G1_11" function="internal">
        <lane id=":G1_11_0" index="0" speed="8.00" length="14.19" shape="352.80,58.40 356.65,58.95 359.40,60.60 361.05,63.35 361.60,67.20"/>
    </edge>
    <edge id=":G2_0" function="internal">
        <lane id=":G2_0_0" index="0" speed="6.51" length="9.03" shape="358.40,127.20 358.05,124.75 357.00,123.00 355.25,121.95 352.80,121.60"/>
    </edge>
    <edge id=":G2_1" function="internal">
        <lane id=":G2_1_0" index="0" speed="13.89" length="14.40" shape="358.40,127.20 358.40,112.80"/>
    </edge>
    <edge id=":G2_2" function="internal">
        <lane id=":G2_2_0" index="0" speed="8.00" length="4.07" shape="358.40,127.20 358.95,123.35 359.04,123.20"/>
    </edge>
    <edge id=":G2_12" function="internal">
        <lane id=":G2_12_0" index="0" speed="8.00" length="10.13" shape="359.04,123.20 360.60,120.60 363.35,118.95 367.20,118.40"/>
    </edge>
    <edge id=":G2_3" function="internal">
        <lane id=":G2_3_0" index="0" speed="6.51" length="9.03" shape="367.20,121.60 364.75,121.95 363.00,123.00 361.95,124.75 361.60,127.20"/>
    </edge>
    <edge id=":G2_4" function="internal">
        <lane id=":G2_4_0" index="0" speed="13.89" length="14.40" shape="367.20,121.60 352.80,121.60"/>
    </edge>
    <edge id=":G2_5" function="internal">
        <lane id=":G2_5_0" index="0" speed="8.00" length="14.19" shape="367.20,121.60 363.35,121.05 360.60,119.40 358.95,116.65 358.40,112.80"/>
    </edge>
    <edge id=":G2_6" function="internal">
        <lane id=":G2_6_0" index="0" speed="6.51" length="9.03" shape="361.60,112.80 361.95,115.25 363.00,117.00 364.75,118.05 367.20,118.40"/>
    </edge>
    <edge id=":G2_7" function="internal">
        <lane id=":G2_7_0" index="0" speed="13.89" length="14.40" shape="361.60,112.80 361.60,127.20"/>
    </edge>
    <edge id=":G2_8" function="internal">
        <lane id=":G2_8_0" index="0" speed="8.00" length="4.07" shape="361.60,112.80 361.05,116.65 360.96,116.80"/>
    </edge>
    <edge id=":G2_13" function="internal">
        <lane id=":G2_13_0" index="0" speed="8.00" length="10.13" shape="360.96,116.80 359.40,119.40 356.65,121.05 352.80,121.60"/>
    </edge>
    <edge id=":G2_9" function="internal">
        <lane id=":G2_9_0" index="0" speed="6.51" length="9.03" shape="352.80,118.40 355.25,118.05 357.00,117.00 358.05,115.25 358.40,112.80"/>
    </edge>
    <edge id=":G2_10" function="internal">
        <lane id=":G2_10_0" index="0" speed="13.89" length="14.40" shape="352.80,118.40 367.20,118.40"/>
    </edge>
    <edge id=":G2_11" function="internal">
        <lane id=":G2_11_0" index="0" speed="8.00" length="14.19" shape="352.80,118.40 356.65,118.95 359.40,120.60 361.05,123.35 361.60,127.20"/>
    </edge>
    <edge id=":G3_0" function="internal">
        <lane id=":G3_0_0" index="0" speed="6.51" length="9.03" shape="358.40,187.20 358.05,184.75 357.00,183.00 355.25,181.95 352.80,181.60"/>
    </edge>
    <edge id=":G3_1" function="internal">
        <lane id=":G3_1_0" index="0" speed="13.89" length="14.40" shape="358.40,187.20 358.40,172.80"/>
    </edge>
    <edge id=":G3_2" function="internal">
        <lane id=":G3_2_0" index="0" speed="8.00" length="4.07" shape="358.40,187.20 358.95,183.35 359.04,183.20"/>
    </edge>
    <edge id=":G3_12" function="internal">
        <lane id=":G3_12_0" index="0" speed="8.00" length="10.13" shape="359.04,183.20 360.60,180.60 363.35,178.95 367.20,178.40"/>
    </edge>
    <edge id=":G3_3" function="internal">
        <lane id=":G3_3_0" index="0" speed="6.51" length="9.03" shape="367.20,181.60 364.75,181.95 363.00,183.00 361.95,184.75 361.60,187.20"/>
    </edge>
    <edge id=":G3_4" function="internal">
        <lane id=":G3_4_0" index="0" speed="13.89" length="14.40" shape="367.20,181.60 352.80,181.60"/>
    </edge>
    <edge id=":G3_5" function="internal">
        <lane id=":G3_5_0" index="0" speed="8.00" length="14.19" shape="367.20,181.60 363.35,181.05 360.60,179.40 358.95,176.65 358.40,172.80"/>
    </edge>
    <edge id=":G3_6" function="internal">
        <lane id=":G3_6_0" index="0" speed="6.51" length="9.03" shape="361.60,172.80 361.95,175.25 363.00,177.00 364.75,178.05 367.20,178.40"/>
    </edge>
    <edge id=":G3_7" function="internal">
        <lane id=":G3_7_0" index="0" speed="13.89" length="14.40" shape="361.60,172.80 361.60,187.20"/>
    </edge>
    <edge id=":G3_8" function="internal">
        <lane id=":G3_8_0" index="0" speed="8.00" length="4.07" shape="361.60,172.80 361.05,176.65 360.96,176.80"/>
    </edge>
    <edge id=":G3_13" function="internal">
        <lane id=":G3_13_0" index="0" speed="8.00" length="10.13" shape="360.96,176.80 359.40,179.40 356.65,181.05 352.80,181.60"/>
    </edge>
    <edge id=":G3_9" function="internal">
        <lane id=":G3_9_0" index="0" speed="6.51" length="9.03" shape="352.80,178.40 355.25,178.05 357.00,177.00 358.05,175.25 358.40,172.80"/>
    </edge>
    <edge id=":G3_10" function="internal">
        <lane id=":G3_10_0" index="0" speed="13.89" length="14.40" shape="352.80,178.40 367.20,178.40"/>
    </edge>
    <edge id=":G3_11" function="internal">
        <lane id=":G3_11_0" index="0" speed="8.00" length="14.19" shape="352.80,178.40 356.65,178.95 359.40,180.60 361.05,183.35 361.60,187.20"/>
    </edge>
    <edge id=":G4_0" function="internal">
        <lane id=":G4_0_0" index="0" speed="6.51" length="9.03" shape="358.40,247.20 358.05,244.75 357.00,243.00 355.25,241.95 352.80,241.60"/>
    </edge>
    <edge id=":G4_1" function="internal">
        <lane id=":G4_1_0" index="0" speed="13.89" length="14.40" shape="358.40,247.20 358.40,232.80"/>
    </edge>
    <edge id=":G4_2" function="internal">
        <lane id=":G4_2_0" index="0" speed="8.00" length="4.07" shape="358.40,247.20 358.95,243.35 359.04,243.20"/>
    </edge>
    <edge id=":G4_12" function="internal">
        <lane id=":G4_12_0" index="0" speed="8.00" length="10.13" shape="359.04,243.20 360.60,240.60 363.35,238.95 367.20,238.40"/>
    </edge>
    <edge id=":G4_3" function="internal">
        <lane id=":G4_3_0" index="0" speed="6.51" length="9.03" shape="367.20,241.60 364.75,241.95 363.00,243.00 361.95,244.75 361.60,247.20"/>
    </edge>
    <edge id=":G4_4" function="internal">
        <lane id=":G4_4_0" index="0" speed="13.89" length="14.40" shape="367.20,241.60 352.80,241.60"/>
    </edge>
    <edge id=":G4_5" function="internal">
        <lane id=":G4_5_0" index="0" speed="8.00" length="14.19" shape="367.20,241.60 363.35,241.05 360.60,239.40 358.95,236.65 358.40,232.80"/>
    </edge>
    <edge id=":G4_6" function="internal">
        <lane id=":G4_6_0" index="0" speed="6.51" length="9.03" shape="361.60,232.80 361.95,235.25 363.00,237.00 364.75,238.05 367.20,238.40"/>
    </edge>
    <edge id=":G4_7" function="internal">
        <lane id=":G4_7_0" index="0" speed="13.89" length="14.40" shape="361.60,232.80 361.60,247.20"/>
    </edge>
    <edge id=":G4_8" function="internal">
        <lane id=":G4_8_0" index="0" speed="8.00" length="4.07" shape="361.60,232.80 361.05,236.65 360.96,236.80"/>
    </edge>
    <edge id=":G4_13" function="internal">
        <lane id=":G4_13_0" index="0" speed="8.00" length="10.13" shape="360.96,236.80 359.40,239.40 356.65,241.05 352.80,241.60"/>
    </edge>
    <edge id=":G4_9" function="internal">
        <lane id=":G4_9_0" index="0" speed="6.51" length="9.03" shape="352.80,238.40 355.25,238.05 357.00,237.00 358.05,235.25 358.40,232.80"/>
    </edge>
    <edge id=":G4_10" function="internal">
        <lane id=":G4_10_0" index="0" speed="13.89" length="14.40" shape="352.80,238.40 367.20,238.40"/>
    </edge>
    <edge id=":G4_11" function="internal">
        <lane id=":G4_11_0" index="0" speed="8.00" length="14.19" shape="352.80,238.40 356.65,238.95 359.40,240.60 361.05,243.35 361.60,247.20"/>
    </edge>
    <edge id=":G5_0" function="internal">
        <lane id=":G5_0_0" index="0" speed="6.51" length="9.03" shape="358.40,307.20 358.05,304.75 357.00,303.00 355.25,301.95 352.80,301.60"/>
    </edge>
    <edge id=":G5_1" function="internal">
        <lane id=":G5_1_0" index="0" speed="13.89" length="14.40" shape="358.40,307.20 358.40,292.80"/>
    </edge>
    <edge id=":G5_2" function="internal">
        <lane id=":G5_2_0" index="0" speed="8.00" length="4.07" shape="358.40,307.20 358.95,303.35 359.04,303.20"/>
    </edge>
    <edge id=":G5_12" function="internal">
        <lane id=":G5_12_0" index="0" speed="8.00" length="10.13" shape="359.04,303.20 360.60,300.60 363.35,298.95 367.20,298.40"/>
    </edge>
    <edge id=":G5_3" function="internal">
        <lane id=":G5_3_0" index="0" speed="6.51" length="9.03" shape="367.20,301.60 364.75,301.95 363.00,303.00 361.95,304.75 361.60,307.20"/>
    </edge>
    <edge id=":G5_4" function="internal">
        <lane id=":G5_4_0" index="0" speed="13.89" length="14.40" shape="367.20,301.60 352.80,301.60"/>
    </edge>
    <edge id=":G5_5" function="internal">
        <lane id=":G5_5_0" index="0" speed="8.00" length="14.19" shape="367.20,301.60 363.35,301.05 360.60,299.40 358.95,296.65 358.40,292.80"/>
    </edge>
    <edge id=":G5_6" function="internal">
        <lane id=":G5_6_0" index="0" speed="6.51" length="9.03" shape="361.60,292.80 361.95,295.25 363.00,297.00 364.75,298.05 367.20,298.40"/>
    </edge>
    <edge id=":G5_7" function="internal">
        <lane id=":G5_7_0" index="0" speed="13.89" length="14.40" shape="361.60,292.80 361.60,307.20"/>
    </edge>
    <edge id=":G5_8" function="internal">
        <lane id=":G5_8_0" index="0" speed="8.00" length="4.07" shape="361.60,292.80 361.05,296.65 360.96,296.80"/>
    </edge>
    <edge id=":G5_13" function="internal">
        <lane id=":G5_13_0" index="0" speed="8.00" length="10.13" shape="360.96,296.80 359.40,299.40 356.65,301.05 352.80,301.60"/>
    </edge>
    <edge id=":G5_9" function="internal">
        <lane id=":G5_9_0" index="0" speed="6.51" length="9.03" shape="352.80,298.40 355.25,298.05 357.00,297.00 358.05,295.25 358.40,292.80"/>
    </edge>
    <edge id=":G5_10" function="internal">
        <lane id=":G5_10_0" index="0" speed="13.89" length="14.40" shape="352.80,298.40 367.20,298.40"/>
    </edge>
    <edge id=":G5_11" function="internal">
        <lane id=":G5_11_0" index="0" speed="8.00" length="14.19" shape="352.80,298.40 356.65,298.95 359.40,300.60 361.05,303.35 361.60,307.20"/>
    </edge>
    <edge id=":G6_0" function="internal">
        <lane id=":G6_0_0" index="0" speed="6.51" length="9.03" shape="358.40,367.20 358.05,364.75 357.00,363.00 355.25,361.95 352.80,361.60"/>
    </edge>
    <edge id=":G6_1" function="internal">
        <lane id=":G6_1_0" index="0" speed="13.89" length="14.40" shape="358.40,367.20 358.40,352.80"/>
    </edge>
    <edge id=":G6_2" function="internal">
        <lane id=":G6_2_0" index="0" speed="8.00" length="4.07" shape="358.40,367.20 358.95,363.35 359.04,363.20"/>
    </edge>
    <edge id=":G6_12" function="internal">
        <lane id=":G6_12_0" index="0" speed="8.00" length="10.13" shape="359.04,363.20 360.60,360.60 363.35,358.95 367.20,358.40"/>
    </edge>
    <edge id=":G6_3" function="internal">
        <lane id=":G6_3_0" index="0" speed="6.51" length="9.03" shape="367.20,361.60 364.75,361.95 363.00,363.00 361.95,364.75 361.60,367.20"/>
    </edge>
    <edge id=":G6_4" function="internal">
        <lane id=":G6_4_0" index="0" speed="13.89" length="14.40" shape="367.20,361.60 352.80,361.60"/>
    </edge>
    <edge id=":G6_5" function="internal">
        <lane id=":G6_5_0" index="0" speed="8.00" length="14.19" shape="367.20,361.60 363.35,361.05 360.60,359.40 358.95,356.65 358.40,352.80"/>
    </edge>
    <edge id=":G6_6" function="internal">
        <lane id=":G6_6_0" index="0" speed="6.51" length="9.03" shape="361.60,352.80 361.95,355.25 363.00,357.00 364.75,358.05 367.20,358.40"/>
    </edge>
    <edge id=":G6_7" function="internal">
        <lane id=":G6_7_0" index="0" speed="13.89" length="14.40" shape="361.60,352.80 361.60,367.20"/>
    </edge>
    <edge id=":G6_8" function="internal">
        <lane id=":G6_8_0" index="0" speed="8.00" length="4.07" shape="361.60,352.80 361.05,356.65 360.96,356.80"/>
    </edge>
    <edge id=":G6_13" function="internal">
        <lane id=":G6_13_0" index="0" speed="8.00" length="10.13" shape="360.96,356.80 359.40,359.40 356.65,361.05 352.80,361.60"/>
    </edge>
    <edge id=":G6_9" function="internal">
        <lane id=":G6_9_0" index="0" speed="6.51" length="9.03" shape="352.80,358.40 355.25,358.05 357.00,357.00 358.05,355.25 358.40,352.80"/>
    </edge>
    <edge id=":G6_10" function="internal">
        <lane id=":G6_10_0" index="0" speed="13.89" length="14.40" shape="352.80,358.40 367.20,358.40"/>
    </edge>
    <edge id=":G6_11" function="internal">
        <lane id=":G6_11_0" index="0" speed="8.00" length="14.19" shape="352.80,358.40 356.65,358.95 359.40,360.60 361.05,363.35 361.60,367.20"/>
    </edge>
    <edge id=":G7_0" function="internal">
        <lane id=":G7_0_0" index="0" speed="6.51" length="9.03" shape="358.40,427.20 358.05,424.75 357.00,423.00 355.25,421.95 352.80,421.60"/>
    </edge>
    <edge id=":G7_1" function="internal">
        <lane id=":G7_1_0" index="0" speed="13.89" length="14.40" shape="358.40,427.20 358.40,412.80"/>
    </edge>
    <edge id=":G7_2" function="internal">
        <lane id=":G7_2_0" index="0" speed="8.00" length="4.07" shape="358.40,427.20 358.95,423.35 359.04,423.20"/>
    </edge>
    <edge id=":G7_12" function="internal">
        <lane id=":G7_12_0" index="0" speed="8.00" length="10.13" shape="359.04,423.20 360.60,420.60 363.35,418.95 367.20,418.40"/>
    </edge>
    <edge id=":G7_3" function="internal">
        <lane id=":G7_3_0" index="0" speed="6.51" length="9.03" shape="367.20,421.60 364.75,421.95 363.00,423.00 361.95,424.75 361.60,427.20"/>
    </edge>
    <edge id=":G7_4" function="internal">
        <lane id=":G7_4_0" index="0" speed="13.89" length="14.40" shape="367.20,421.60 352.80,421.60"/>
    </edge>
    <edge id=":G7_5" function="internal">
        <lane id=":G7_5_0" index="0" speed="8.00" length="14.19" shape="367.20,421.60 363.35,421.05 360.60,419.40 358.95,416.65 358.40,412.80"/>
    </edge>
    <edge id=":G7_6" function="internal">
        <lane id=":G7_6_0" index="0" speed="6.51" length="9.03" shape="361.60,412.80 361.95,415.25 363.00,417.00 364.75,418.05 367.20,418.40"/>
    </edge>
    <edge id=":G7_7" function="internal">
        <lane id=":G7_7_0" index="0" speed="13.89" length="14.40" shape="361.60,412.80 361.60,427.20"/>
    </edge>
    <edge id=":G7_8" function="internal">
        <lane id=":G7_8_0" index="0" speed="8.00" length="4.07" shape="361.60,412.80 361.05,416.65 360.96,416.80"/>
    </edge>
    <edge id=":G7_13" function="internal">
        <lane id=":G7_13_0" index="0" speed="8.00" length="10.13" shape="360.96,416.80 359.40,419.40 356.65,421.05 352.80,421.60"/>
    </edge>
    <edge id=":G7_9" function="internal">
        <lane id=":G7_9_0" index="0" speed="6.51" length="9.03" shape="352.80,418.40 355.25,418.05 357.00,417.00 358.05,415.25 358.40,412.80"/>
    </edge>
    <edge id=":G7_10" function="internal">
        <lane id=":G7_10_0" index="0" speed="13.89" length="14.40" shape="352.80,418.40 367.20,418.40"/>
    </edge>
    <edge id=":G7_11" function="internal">
        <lane id=":G7_11_0" index="0" speed="8.00" length="14.19" shape="352.80,418.40 356.65,418.95 359.40,420.60 361.05,423.35 361.60,427.20"/>
    </edge>
    <edge id=":G8_0" function="internal">
        <lane id=":G8_0_0" index="0" speed="13.89" length="14.40" shape="367.20,481.60 352.80,481.60"/>
    </edge>
    <edge id=":G8_1" function="internal">
        <lane id=":G8_1_0" index="0" speed="8.00" length="4.07" shape="367.20,481.60 363.35,481.05 363.20,480.96"/>
    </edge>
    <edge id=":G8_6" function="internal">
        <lane id=":G8_6_0" index="0" speed="8.00" length="10.13" shape="363.20,480.96 360.60,479.40 358.95,476.65 358.40,472.80"/>
    </edge>
    <edge id=":G8_2" function="internal">
        <lane id=":G8_2_0" index="0" speed="6.51" length="9.03" shape="361.60,472.80 361.95,475.25 363.00,477.00 364.75,478.05 367.20,478.40"/>
    </edge>
    <edge id=":G8_3" function="internal">
        <lane id=":G8_3_0" index="0" speed="8.00" length="14.19" shape="361.60,472.80 361.05,476.65 359.40,479.40 356.65,481.05 352.80,481.60"/>
    </edge>
    <edge id=":G8_4" function="internal">
        <lane id=":G8_4_0" index="0" speed="6.51" length="9.03" shape="352.80,478.40 355.25,478.05 357.00,477.00 358.05,475.25 358.40,472.80"/>
    </edge>
    <edge id=":G8_5" function="internal">
        <lane id=":G8_5_0" index="0" speed="13.89" length="14.40" shape="352.80,478.40 367.20,478.40"/>
    </edge>
    <edge id=":H0_0" function="internal">
        <lane id=":H0_0_0" index="0" speed="6.51" length="9.03" shape="418.40,7.20 418.05,4.75 417.00,3.00 415.25,1.95 412.80,1.60"/>
    </edge>
    <edge id=":H0_1" function="internal">
        <lane id=":H0_1_0" index="0" speed="8.00" length="14.19" shape="418.40,7.20 418.95,3.35 420.60,0.60 423.35,-1.05 427.20,-1.60"/>
    </edge>
    <edge id=":H0_2" function="internal">
        <lane id=":H0_2_0" index="0" speed="6.51" length="9.03" shape="427.20,1.60 424.75,1.95 423.00,3.00 421.95,4.75 421.60,7.20"/>
    </edge>
    <edge id=":H0_3" function="internal">
        <lane id=":H0_3_0" index="0" speed="13.89" length="14.40" shape="427.20,1.60 412.80,1.60"/>
    </edge>
    <edge id=":H0_4" function="internal">
        <lane id=":H0_4_0" index="0" speed="13.89" length="14.40" shape="412.80,-1.60 427.20,-1.60"/>
    </edge>
    <edge id=":H0_5" function="internal">
        <lane id=":H0_5_0" index="0" speed="8.00" length="4.07" shape="412.80,-1.60 416.65,-1.05 416.80,-0.96"/>
    </edge>
    <edge id=":H0_6" function="internal">
        <lane id=":H0_6_0" index="0" speed="8.00" length="10.13" shape="416.80,-0.96 419.40,0.60 421.05,3.35 421.60,7.20"/>
    </edge>
    <edge id=":H1_0" function="internal">
        <lane id=":H1_0_0" index="0" speed="6.51" length="9.03" shape="418.40,67.20 418.05,64.75 417.00,63.00 415.25,61.95 412.80,61.60"/>
    </edge>
    <edge id=":H1_1" function="internal">
        <lane id=":H1_1_0" index="0" speed="13.89" length="14.40" shape="418.40,67.20 418.40,52.80"/>
    </edge>
    <edge id=":H1_2" function="internal">
        <lane id=":H1_2_0" index="0" speed="8.00" length="4.07" shape="418.40,67.20 418.95,63.35 419.04,63.20"/>
    </edge>
    <edge id=":H1_12" function="internal">
        <lane id=":H1_12_0" index="0" speed="8.00" length="10.13" shape="419.04,63.20 420.60,60.60 423.35,58.95 427.20,58.40"/>
    </edge>
    <edge id=":H1_3" function="internal">
        <lane id=":H1_3_0" index="0" speed="6.51" length="9.03" shape="427.20,61.60 424.75,61.95 423.00,63.00 421.95,64.75 421.60,67.20"/>
    </edge>
    <edge id=":H1_4" function="internal">
        <lane id=":H1_4_0" index="0" speed="13.89" length="14.40" shape="427.20,61.60 412.80,61.60"/>
    </edge>
    <edge id=":H1_5" function="internal">
        <lane id=":H1_5_0" index="0" speed="8.00" length="14.19" shape="427.20,61.60 423.35,61.05 420.60,59.40 418.95,56.65 418.40,52.80"/>
    </edge>
    <edge id=":H1_6" function="internal">
        <lane id=":H1_6_0" index="0" speed="6.51" length="9.03" shape="421.60,52.80 421.95,55.25 423.00,57.00 424.75,58.05 427.20,58.40"/>
    </edge>
    <edge id=":H1_7" function="internal">
        <lane id=":H1_7_0" index="0" speed="13.89" length="14.40" shape="421.60,52.80 421.60,67.20"/>
    </edge>
    <edge id=":H1_8" function="internal">
        <lane id=":H1_8_0" index="0" speed="8.00" length="4.07" shape="421.60,52.80 421.05,56.65 420.96,56.80"/>
    </edge>
    <edge id=":H1_13" function="internal">
        <lane id=":H1_13_0" index="0" speed="8.00" length="10.13" shape="420.96,56.80 419.40,59.40 416.65,61.05 412.80,61.60"/>
    </edge>
    <edge id=":H1_9" function="internal">
        <lane id=":H1_9_0" index="0" speed="6.51" length="9.03" shape="412.80,58.40 415.25,58.05 417.00,57.00 418.05,55.25 418.40,52.80"/>
    </edge>
    <edge id=":H1_10" function="internal">
        <lane id=":H1_10_0" index="0" speed="13.89" length="14.40" shape="412.80,58.40 427.20,58.40"/>
    </edge>
    <edge id=":H1_11" function="internal">
        <lane id=":H1_11_0" index="0" speed="8.00" length="14.19" shape="412.80,58.40 416.65,58.95 419.40,60.60 421.05,63.35 421.60,67.20"/>
    </edge>
    <edge id=":H2_0" function="internal">
        <lane id=":H2_0_0" index="0" speed="6.51" length="9.03" shape="418.40,127.20 418.05,124.75 417.00,123.00 415.25,121.95 412.80,121.60"/>
    </edge>
    <edge id=":H2_1" function="internal">
        <lane id=":H2_1_0" index="0" speed="13.89" length="14.40" shape="418.40,127.20 418.40,112.80"/>
    </edge>
    <edge id=":H2_2" function="internal">
        <lane id=":H2_2_0" index="0" speed="8.00" length="4.07" shape="418.40,127.20 418.95,123.35 419.04,123.20"/>
    </edge>
    <edge id=":H2_12" function="internal">
        <lane id=":H2_12_0" index="0" speed="8.00" length="10.13" shape="419.04,123.20 420.60,120.60 423.35,118.95 427.20,118.40"/>
    </edge>
    <edge id=":H2_3" function="internal">
        <lane id=":H2_3_0" index="0" speed="6.51" length="9.03" shape="427.20,121.60 424.75,121.95 423.00,123.00 421.95,124.75 421.60,127.20"/>
    </edge>
    <edge id=":H2_4" function="internal">
        <lane id=":H2_4_0" index="0" speed="13.89" length="14.40" shape="427.20,121.60 412.80,121.60"/>
    </edge>
    <edge id=":H2_5" function="internal">
        <lane id=":H2_5_0" index="0" speed="8.00" length="14.19" shape="427.20,121.60 423.35,121.05 420.60,119.40 418.95,116.65 418.40,112.80"/>
    </edge>
    <edge id=":H2_6" function="internal">
        <lane id=":H2_6_0" index="0" speed="6.51" length="9.03" shape="421.60,112.80 421.95,115.25 423.00,117.00 424.75,118.05 427.20,118.40"/>
    </edge>
    <edge id=":H2_7" function="internal">
        <lane id=":H2_7_0" index="0" speed="13.89" length="14.40" shape="421.60,112.80 421.60,127.20"/>
    </edge>
    <edge id=":H2_8" function="internal">
        <lane id=":H2_8_0" index="0" speed="8.00" length="4.07" shape="421.60,112.80 421.05,116.65 420.96,116.80"/>
    </edge>
    <edge id=":H2_13" function="internal">
        <lane id=":H2_13_0" index="0" speed="8.00" length="10.13" shape="420.96,116.80 419.40,119.40 416.65,121.05 412.80,121.60"/>
    </edge>
    <edge id=":H2_9" function="internal">
        <lane id=":H2_9_0" index="0" speed="6.51" length="9.03" shape="412.80,118.40 415.25,118.05 417.00,117.00 418.05,115.25 418.40,112.80"/>
    </edge>
    <edge id=":H2_10" function="internal">
        <lane id=":H2_10_0" index="0" speed="13.89" length="14.40" shape="412.80,118.40 427.20,118.40"/>
    </edge>
    <edge id=":H2_11" function="internal">
        <lane id=":H2_11_0" index="0" speed="8.00" length="14.19" shape="412.80,118.40 416.65,118.95 419.40,120.60 421.05,123.35 421.60,127.20"/>
    </edge>
    <edge id=":H3_0" function="internal">
        <lane id=":H3_0_0" index="0" speed="6.51" length="9.03" shape="418.40,187.20 418.05,184.75 417.00,183.00 415.25,181.95 412.80,181.60"/>
    </edge>
    <edge id=":H3_1" function="internal">
        <lane id=":H3_1_0" index="0" speed="13.89" length="14.40" shape="418.40,187.20 418.40,172.80"/>
    </edge>
    <edge id=":H3_2" function="internal">
        <lane id=":H3_2_0" index="0" speed="8.00" length="4.07" shape="418.40,187.20 418.95,183.35 419.04,183.20"/>
    </edge>
    <edge id=":H3_12" function="internal">
        <lane id=":H3_12_0" index="0" speed="8.00" length="10.13" shape="419.04,183.20 420.60,180.60 423.35,178.95 427.20,178.40"/>
    </edge>
    <edge id=":H3_3" function="internal">
        <lane id=":H3_3_0" index="0" speed="6.51" length="9.03" shape="427.20,181.60 424.75,181.95 423.00,183.00 421.95,184.75 421.60,187.20"/>
    </edge>
    <edge id=":H3_4" function="internal">
        <lane id=":H3_4_0" index="0" speed="13.89" length="14.40" shape="427.20,181.60 412.80,181.60"/>
    </edge>
    <edge id=":H3_5" function="internal">
        <lane id=":H3_5_0" index="0" speed="8.00" length="14.19" shape="427.20,181.60 423.35,181.05 420.60,179.40 418.95,176.65 418.40,172.80"/>
    </edge>
    <edge id=":H3_6" function="internal">
        <lane id=":H3_6_0" index="0" speed="6.51" length="9.03" shape="421.60,172.80 421.95,175.25 423.00,177.00 424.75,178.05 427.20,178.40"/>
    </edge>
    <edge id=":H3_7" function="internal">
        <lane id=":H3_7_0" index="0" speed="13.89" length="14.40" shape="421.60,172.80 421.60,187.20"/>
    </edge>
    <edge id=":H3_8" function="internal">
        <lane id=":H3_8_0" index="0" speed="8.00" length="4.07" shape="421.60,172.80 421.05,176.65 420.96,176.80"/>
    </edge>
    <edge id=":H3_13" function="internal">
        <lane id=":H3_13_0" index="0" speed="8.00" length="10.13" shape="420.96,176.80 419.40,179.40 416.65,181.05 412.80,181.60"/>
    </edge>
    <edge id=":H3_9" function="internal">
        <lane id=":H3_9_0" index="0" speed="6.51" length="9.03" shape="412.80,178.40 415.25,178.05 417.00,177.00 418.05,175.25 418.40,172.80"/>
    </edge>
    <edge id=":H3_10" function="internal">
        <lane id=":H3_10_0" index="0" speed="13.89" length="14.40" shape="412.80,178.40 427.20,178.40"/>
    </edge>
    <edge id=":H3_11" function="internal">
        <lane id=":H3_11_0" index="0" speed="8.00" length="14.19" shape="412.80,178.40 416.65,178.95 419.40,180.60 421.05,183.35 421.60,187.20"/>
    </edge>
    <edge id=":H4_0" function="internal">
        <lane id=":H4_0_0" index="0" speed="6.51" length="9.03" shape="418.40,247.20 418.05,244.75 417.00,243.00 415.25,241.95 412.80,241.60"/>
    </edge>
    <edge id=":H4_1" function="internal">
        <lane id=":H4_1_0" index="0" speed="13.89" length="14.40" shape="418.40,247.20 418.40,232.80"/>
    </edge>
    <edge id=":H4_2" function="internal">
        <lane id=":H4_2_0" index="0" speed="8.00" length="4.07" shape="418.40,247.20 418.95,243.35 419.04,243.20"/>
    </edge>
    <edge id=":H4_12" function="internal">
        <lane id=":H4_12_0" index="0" speed="8.00" length="10.13" shape="419.04,243.20 420.60,240.60 423.35,238.95 427.20,238.40"/>
    </edge>
    <edge id=":H4_3" function="internal">
        <lane id=":H4_3_0" index="0" speed="6.51" length="9.03" shape="427.20,241.60 424.75,241.95 423.00,243.00 421.95,244.75 421.60,247.20"/>
    </edge>
    <edge id=":H4_4" function="internal">
        <lane id=":H4_4_0" index="0" speed="13.89" length="14.40" shape="427.20,241.60 412.80,241.60"/>
    </edge>
    <edge id=":H4_5" function="internal">
        <lane id=":H4_5_0" index="0" speed="8.00" length="14.19" shape="427.20,241.60 423.35,241.05 420.60,239.40 418.95,236.65 418.40,232.80"/>
    </edge>
    <edge id=":H4_6" function="internal">
        <lane id=":H4_6_0" index="0" speed="6.51" length="9.03" shape="421.60,232.80 421.95,235.25 423.00,237.00 424.75,238.05 427.20,238.40"/>
    </edge>
    <edge id=":H4_7" function="internal">
        <lane id=":H4_7_0" index="0" speed="13.89" length="14.40" shape="421.60,232.80 421.60,247.20"/>
    </edge>
    <edge id=":H4_8" function="internal">
        <lane id=":H4_8_0" index="0" speed="8.00" length="4.07" shape="421.60,232.80 421.05,236.65 420.96,236.80"/>
    </edge>
    <edge id=":H4_13" function="internal">
        <lane id=":H4_13_0" index="0" speed="8.00" length="10.13" shape="420.96,236.80 419.40,239.40 416.65,241.05 412.80,241.60"/>
    </edge>
    <edge id=":H4_9" function="internal">
        <lane id=":H4_9_0" index="0" speed="6.51" length="9.03" shape="412.80,238.40 415.25,238.05 417.00,237.00 418.05,235.25 418.40,232.80"/>
    </edge>
    <edge id=":H4_10" function="internal">
        <lane id=":H4_10_0" index="0" speed="13.89" length="14.40" shape="412.80,238.40 427.20,238.40"/>
    </edge>
    <edge id=":H4_11" function="internal">
        <lane id=":H4_11_0" index="0" speed="8.00" length="14.19" shape="412.80,238.40 416.65,238.95 419.40,240.60 421.05,243.35 421.60,247.20"/>
    </edge>
    <edge id=":H5_0" function="internal">
        <lane id=":H5_0_0" index="0" speed="6.51" length="9.03" shape="418.40,307.20 418.05,304.75 417.00,303.00 415.25,301.95 412.80,301.60"/>
    </edge>
    <edge id=":H5_1" function="internal">
        <lane id=":H5_1_0" index="0" speed="13.89" length="14.40" shape="418.40,307.20 418.40,292.80"/>
    </edge>
    <edge id=":H5_2" function="internal">
        <lane id=":H5_2_0" index="0" speed="8.00" length="4.07" shape="418.40,307.20 418.95,303.35 419.04,303.20"/>
    </edge>
    <edge id=":H5_12" function="internal">
        <lane id=":H5_12_0" index="0" speed="8.00" length="10.13" shape="419.04,303.20 420.60,300.60 423.35,298.95 427.20,298.40"/>
    </edge>
    <edge id=":H5_3" function="internal">
        <lane id=":H5_3_0" index="0" speed="6.51" length="9.03" shape="427.20,301.60 424.75,301.95 423.00,303.00 421.95,304.75 421.60,307.20"/>
    </edge>
    <edge id=":H5_4" function="internal">
        <lane id=":H5_4_0" index="0" speed="13.89" length="14.40" shape="427.20,301.60 412.80,301.60"/>
    </edge>
    <edge id=":H5_5" function="internal">
        <lane id=":H5_5_0" index="0" speed="8.00" length="14.19" shape="427.20,301.60 423.35,301.05 420.60,299.40 418.95,296.65 418.40,292.80"/>
    </edge>
    <edge id=":H5_6" function="internal">
        <lane id=":H5_6_0" index="0" speed="6.51" length="9.03" shape="421.60,292.80 421.95,295.25 423.00,297.00 424.75,298.05 427.20,298.40"/>
    </edge>
    <edge id=":H5_7" function="internal">
        <lane id=":H5_7_0" index="0" speed="13.89" length="14.40" shape="421.60,292.80 421.60,307.20"/>
    </edge>
    <edge id=":H5_8" function="internal">
        <lane id=":H5_8_0" index="0" speed="8.00" length="4.07" shape="421.60,292.80 421.05,296.65 420.96,296.80"/>
    </edge>
    <edge id=":H5_13" function="internal">
        <lane id=":H5_13_0" index="0" speed="8.00" length="10.13" shape="420.96,296.80 419.40,299.40 416.65,301.05 412.80,301.60"/>
    </edge>
    <edge id=":H5_9" function="internal">
        <lane id=":H5_9_0" index="0" speed="6.51" length="9.03" shape="412.80,298.40 415.25,298.05 417.00,297.00 418.05,295.25 418.40,292.80"/>
    </edge>
    <edge id=":H5_10" function="internal">
        <lane id=":H5_10_0" index="0" speed="13.89" length="14.40" shape="412.80,298.40 427.20,298.40"/>
    </edge>
    <edge id=":H5_11" function="internal">
        <lane id=":H5_11_0" index="0" speed="8.00" length="14.19" shape="412.80,298.40 416.65,298.95 419.40,300.60 421.05,303.35 421.60,307.20"/>
    </edge>
    <edge id=":H6_0" function="internal">
        <lane id=":H6_0_0" index="0" speed="6.51" length="9.03" shape="418.40,367.20 418.05,364.75 417.00,363.00 415.25,361.95 412.80,361.60"/>
    </edge>
    <edge id=":H6_1" function="internal">
        <lane id=":H6_1_0" index="0" speed="13.89" length="14.40" shape="418.40,367.20 418.40,352.80"/>
    </edge>
    <edge id=":H6_2" function="internal">
        <lane id=":H6_2_0" index="0" speed="8.00" length="4.07" shape="418.40,367.20 418.95,363.35 419.04,363.20"/>
    </edge>
    <edge id=":H6_12" function="internal">
        <lane id=":H6_12_0" index="0" speed="8.00" length="10.13" shape="419.04,363.20 420.60,360.60 423.35,358.95 427.20,358.40"/>
    </edge>
    <edge id=":H6_3" function="internal">
        <lane id=":H6_3_0" index="0" speed="6.51" length="9.03" shape="427.20,361.60 424.75,361.95 423.00,363.00 421.95,364.75 421.60,367.20"/>
    </edge>
    <edge id=":H6_4" function="internal">
        <lane id=":H6_4_0" index="0" speed="13.89" length="14.40" shape="427.20,361.60 412.80,361.60"/>
    </edge>
    <edge id=":H6_5" function="internal">
        <lane id=":H6_5_0" index="0" speed="8.00" length="14.19" shape="427.20,361.60 423.35,361.05 420.60,359.40 418.95,356.65 418.40,352.80"/>
    </edge>
    <edge id=":H6_6" function="internal">
        <lane id=":H6_6_0" index="0" speed="6.51" length="9.03" shape="421.60,352.80 421.95,355.25 423.00,357.00 424.75,358.05 427.20,358.40"/>
    </edge>
    <edge id=":H6_7" function="internal">
        <lane id=":H6_7_0" index="0" speed="13.89" length="14.40" shape="421.60,352.80 421.60,367.20"/>
    </edge>
    <edge id=":H6_8" function="internal">
        <lane id=":H6_8_0" index="0" speed="8.00" length="4.07" shape="421.60,352.80 421.05,356.65 420.96,356.80"/>
    </edge>
    <edge id=":H6_13" function="internal">
        <lane id=":H6_13_0" index="0" speed="8.00" length="10.13" shape="420.96,356.80 419.40,359.40 416.65,361.05 412.80,361.60"/>
    </edge>
    <edge id=":H6_9" function="internal">
        <lane id=":H6_9_0" index="0" speed="6.51" length="9.03" shape="412.80,358.40 415.25,358.05 417.00,357.00 418.05,355.25 418.40,352.80"/>
    </edge>
    <edge id=":H6_10" function="internal">
        <lane id=":H6_10_0" index="0" speed="13.89" length="14.40" shape="412.80,358.40 427.20,358.40"/>
    </edge>
    <edge id=":H6_11" function="internal">
        <lane id=":H6_11_0" index="0" speed="8.00" length="14.19" shape="412.80,358.40 416.65,358.95 419.40,360.60 421.05,363.35 421.60,367.20"/>
    </edge>
    <edge id=":H7_0" function="internal">
        <lane id=":H7_0_0" index="0" speed="6.51" length="9.03" shape="418.40,427.20 418.05,424.75 417.00,423.00 415.25,421.95 412.80,421.60"/>
    </edge>
    <edge id=":H7_1" function="internal">
        <lane id=":H7_1_0" index="0" speed="13.89" length="14.40" shape="418.40,427.20 418.40,412.80"/>
    </edge>
    <edge id=":H7_2" function="internal">
        <lane id=":H7_2_0" index="0" speed="8.00" length="4.07" shape="418.40,427.20 418.95,423.35 419.04,423.20"/>
    </edge>
    <edge id=":H7_12" function="internal">
        <lane id=":H7_12_0" index="0" speed="8.00" length="10.13" shape="419.04,423.20 420.60,420.60 423.35,418.95 427.20,418.40"/>
    </edge>
    <edge id=":H7_3" function="internal">
        <lane id=":H7_3_0" index="0" speed="6.51" length="9.03" shape="427.20,421.60 424.75,421.95 423.00,423.00 421.95,424.75 421.60,427.20"/>
    </edge>
    <edge id=":H7_4" function="internal">
        <lane id=":H7_4_0" index="0" speed="13.89" length="14.40" shape="427.20,421.60 412.80,421.60"/>
    </edge>
    <edge id=":H7_5" function="internal">
        <lane id=":H7_5_0" index="0" speed="8.00" length="14.19" shape="427.20,421.60 423.35,421.05 420.60,419.40 418.95,416.65 418.40,412.80"/>
    </edge>
    <edge id=":H7_6" function="internal">
        <lane id=":H7_6_0" index="0" speed="6.51" length="9.03" shape="421.60,412.80 421.95,415.25 423.00,417.00 424.75,418.05 427.20,418.40"/>
    </edge>
    <edge id=":H7_7" function="internal">
        <lane id=":H7_7_0" index="0" speed="13.89" length="14.40" shape="421.60,412.80 421.60,427.20"/>
    </edge>
    <edge id=":H7_8" function="internal">
        <lane id=":H7_8_0" index="0" speed="8.00" length="4.07" shape="421.60,412.80 421.05,416.65 420.96,416.80"/>
    </edge>
    <edge id=":H7_13" function="internal">
        <lane id=":H7_13_0" index="0" speed="8.00" length="10.13" shape="420.96,416.80 419.40,419.40 416.65,421.05 412.80,421.60"/>
    </edge>
    <edge id=":H7_9" function="internal">
        <lane id=":H7_9_0" index="0" speed="6.51" length="9.03" shape="412.80,418.40 415.25,418.05 417.00,417.00 418.05,415.25 418.40,412.80"/>
    </edge>
    <edge id=":H7_10" function="internal">
        <lane id=":H7_10_0" index="0" speed="13.89" length="14.40" shape="412.80,418.40 427.20,418.40"/>
    </edge>
    <edge id=":H7_11" function="internal">
        <lane id=":H7_11_0" index="0" speed="8.00" length="14.19" shape="412.80,418.40 416.65,418.95 419.40,420.60 421.05,423.35 421.60,427.20"/>
    </edge>
    <edge id=":H8_0" function="internal">
        <lane id=":H8_0_0" index="0" speed="13.89" length="14.40" shape="427.20,481.60 412.80,481.60"/>
    </edge>
    <edge id=":H8_1" function="internal">
        <lane id=":H8_1_0" index="0" speed="8.00" length="4.07" shape="427.20,481.60 423.35,481.05 423.20,480.96"/>
    </edge>
    <edge id=":H8_6" function="internal">
        <lane id=":H8_6_0" index="0" speed="8.00" length="10.13" shape="423.20,480.96 420.60,479.40 418.95,476.65 418.40,472.80"/>
    </edge>
    <edge id=":H8_2" function="internal">
        <lane id=":H8_2_0" index="0" speed="6.51" length="9.03" shape="421.60,472.80 421.95,475.25 423.00,477.00 424.75,478.05 427.20,478.40"/>
    </edge>
    <edge id=":H8_3" function="internal">
        <lane id=":H8_3_0" index="0" speed="8.00" length="14.19" shape="421.60,472.80 421.05,476.65 419.40,479.40 416.65,481.05 412.80,481.60"/>
    </edge>
    <edge id=":H8_4" function="internal">
        <lane id=":H8_4_0" index="0" speed="6.51" length="9.03" shape="412.80,478.40 415.25,478.05 417.00,477.00 418.05,475.25 418.40,472.80"/>
    </edge>
    <edge id=":H8_5" function="internal">
        <lane id=":H8_5_0" index="0" speed="13.89" length="14.40" shape="412.80,478.40 427.20,478.40"/>
    </edge>
    <edge id=":I0_0" function="internal">
        <lane id=":I0_0_0" index="0" speed="3.90" length="2.58" shape="478.40,3.20 478.30,2.50 478.00,2.00 477.50,1.70 476.80,1.60"/>
    </edge>
    <edge id=":I0_1" function="internal">
        <lane id=":I0_1_0" index="0" speed="6.08" length="7.74" shape="476.80,-1.60 478.90,-1.30 480.40,-0.40 481.30,1.10 481.60,3.20"/>
    </edge>
    <edge id=":I1_0" function="internal">
        <lane id=":I1_0_0" index="0" speed="6.51" length="9.03" shape="478.40,67.20 478.05,64.75 477.00,63.00 475.25,61.95 472.80,61.60"/>
    </edge>
    <edge id=":I1_1" function="internal">
        <lane id=":I1_1_0" index="0" speed="13.89" length="14.40" shape="478.40,67.20 478.40,52.80"/>
    </edge>
    <edge id=":I1_2" function="internal">
        <lane id=":I1_2_0" index="0" speed="13.89" length="14.40" shape="481.60,52.80 481.60,67.20"/>
    </edge>
    <edge id=":I1_3" function="internal">
        <lane id=":I1_3_0" index="0" speed="8.00" length="4.07" shape="481.60,52.80 481.05,56.65 480.96,56.80"/>
    </edge>
    <edge id=":I1_6" function="internal">
        <lane id=":I1_6_0" index="0" speed="8.00" length="10.13" shape="480.96,56.80 479.40,59.40 476.65,61.05 472.80,61.60"/>
    </edge>
    <edge id=":I1_4" function="internal">
        <lane id=":I1_4_0" index="0" speed="6.51" length="9.03" shape="472.80,58.40 475.25,58.05 477.00,57.00 478.05,55.25 478.40,52.80"/>
    </edge>
    <edge id=":I1_5" function="internal">
        <lane id=":I1_5_0" index="0" speed="8.00" length="14.19" shape="472.80,58.40 476.65,58.95 479.40,60.60 481.05,63.35 481.60,67.20"/>
    </edge>
    <edge id=":I2_0" function="internal">
        <lane id=":I2_0_0" index="0" speed="6.51" length="9.03" shape="478.40,127.20 478.05,124.75 477.00,123.00 475.25,121.95 472.80,121.60"/>
    </edge>
    <edge id=":I2_1" function="internal">
        <lane id=":I2_1_0" index="0" speed="13.89" length="14.40" shape="478.40,127.20 478.40,112.80"/>
    </edge>
    <edge id=":I2_2" function="internal">
        <lane id=":I2_2_0" index="0" speed="13.89" length="14.40" shape="481.60,112.80 481.60,127.20"/>
    </edge>
    <edge id=":I2_3" function="internal">
        <lane id=":I2_3_0" index="0" speed="8.00" length="4.07" shape="481.60,112.80 481.05,116.65 480.96,116.80"/>
    </edge>
    <edge id=":I2_6" function="internal">
        <lane id=":I2_6_0" index="0" speed="8.00" length="10.13" shape="480.96,116.80 479.40,119.40 476.65,121.05 472.80,121.60"/>
    </edge>
    <edge id=":I2_4" function="internal">
        <lane id=":I2_4_0" index="0" speed="6.51" length="9.03" shape="472.80,118.40 475.25,118.05 477.00,117.00 478.05,115.25 478.40,112.80"/>
    </edge>
    <edge id=":I2_5" function="internal">
        <lane id=":I2_5_0" index="0" speed="8.00" length="14.19" shape="472.80,118.40 476.65,118.95 479.40,120.60 481.05,123.35 481.60,127.20"/>
    </edge>
    <edge id=":I3_0" function="internal">
        <lane id=":I3_0_0" index="0" speed="6.51" length="9.03" shape="478.40,187.20 478.05,184.75 477.00,183.00 475.25,181.95 472.80,181.60"/>
    </edge>
    <edge id=":I3_1" function="internal">
        <lane id=":I3_1_0" index="0" speed="13.89" length="14.40" shape="478.40,187.20 478.40,172.80"/>
    </edge>
    <edge id=":I3_2" function="internal">
        <lane id=":I3_2_0" index="0" speed="13.89" length="14.40" shape="481.60,172.80 481.60,187.20"/>
    </edge>
    <edge id=":I3_3" function="internal">
        <lane id=":I3_3_0" index="0" speed="8.00" length="4.07" shape="481.60,172.80 481.05,176.65 480.96,176.80"/>
    </edge>
    <edge id=":I3_6" function="internal">
        <lane id=":I3_6_0" index="0" speed="8.00" length="10.13" shape="480.96,176.80 479.40,179.40 476.65,181.05 472.80,181.60"/>
    </edge>
    <edge id=":I3_4" function="internal">
        <lane id=":I3_4_0" index="0" speed="6.51" length="9.03" shape="472.80,178.40 475.25,178.05 477.00,177.00 478.05,175.25 478.40,172.80"/>
    </edge>
    <edge id=":I3_5" function="internal">
        <lane id=":I3_5_0" index="0" speed="8.00" length="14.19" shape="472.80,178.40 476.65,178.95 479.40,180.60 481.05,183.35 481.60,187.20"/>
    </edge>
    <edge id=":I4_0" function="internal">
        <lane id=":I4_0_0" index="0" speed="6.51" length="9.03" shape="478.40,247.20 478.05,244.75 477.00,243.00 475.25,241.95 472.80,241.60"/>
    </edge>
    <edge id=":I4_1" function="internal">
        <lane id=":I4_1_0" index="0" speed="13.89" length="14.40" shape="478.40,247.20 478.40,232.80"/>
    </edge>
    <edge id=":I4_2" function="internal">
        <lane id=":I4_2_0" index="0" speed="13.89" length="14.40" shape="481.60,232.80 481.60,247.20"/>
    </edge>
    <edge id=":I4_3" function="internal">
        <lane id=":I4_3_0" index="0" speed="8.00" length="4.07" shape="481.60,232.80 481.05,236.65 480.96,236.80"/>
    </edge>
    <edge id=":I4_6" function="internal">
        <lane id=":I4_6_0" index="0" speed="8.00" length="10.13" shape="480.96,236.80 479.40,239.40 476.65,241.05 472.80,241.60"/>
    </edge>
    <edge id=":I4_4" function="internal">
        <lane id=":I4_4_0" index="0" speed="6.51" length="9.03" shape="472.80,238.40 475.25,238.05 477.00,237.00 478.05,235.25 478.40,232.80"/>
    </edge>
    <edge id=":I4_5" function="internal">
        <lane id=":I4_5_0" index="0" speed="8.00" length="14.19" shape="472.80,238.40 476.65,238.95 479.40,240.60 481.05,243.35 481.60,247.20"/>
    </edge>
    <edge id=":I5_0" function="internal">
        <lane id=":I5_0_0" index="0" speed="6.51" length="9.03" shape="478.40,307.20 478.05,304.75 477.00,303.00 475.25,301.95 472.80,301.60"/>
    </edge>
    <edge id=":I5_1" function="internal">
        <lane id=":I5_1_0" index="0" speed="13.89" length="14.40" shape="478.40,307.20 478.40,292.80"/>
    </edge>
    <edge id=":I5_2" function="internal">
        <lane id=":I5_2_0" index="0" speed="13.89" length="14.40" shape="481.60,292.80 481.60,307.20"/>
    </edge>
    <edge id=":I5_3" function="internal">
        <lane id=":I5_3_0" index="0" speed="8.00" length="4.07" shape="481.60,292.80 481.05,296.65 480.96,296.80"/>
    </edge>
    <edge id=":I5_6" function="internal">
        <lane id=":I5_6_0" index="0" speed="8.00" length="10.13" shape="480.96,296.80 479.40,299.40 476.65,301.05 472.80,301.60"/>
    </edge>
    <edge id=":I5_4" function="internal">
        <lane id=":I5_4_0" index="0" speed="6.51" length="9.03" shape="472.80,298.40 475.25,298.05 477.00,297.00 478.05,295.25 478.40,292.80"/>
    </edge>
    <edge id=":I5_5" function="internal">
        <lane id=":I5_5_0" index="0" speed="8.00" length="14.19" shape="472.80,298.40 476.65,298.95 479.40,300.60 481.05,303.35 481.60,307.20"/>
    </edge>
    <edge id=":I6_0" function="internal">
        <lane id=":I6_0_0" index="0" speed="6.51" length="9.03" shape="478.40,367.20 478.05,364.75 477.00,363.00 475.25,361.95 472.80,361.60"/>
    </edge>
    <edge id=":I6_1" function="internal">
        <lane id=":I6_1_0" index="0" speed="13.89" length="14.40" shape="478.40,367.20 478.40,352.80"/>
    </edge>
    <edge id=":I6_2" function="internal">
        <lane id=":I6_2_0" index="0" speed="13.89" length="14.40" shape="481.60,352.80 481.60,367.20"/>
    </edge>
    <edge id=":I6_3" function="internal">
        <lane id=":I6_3_0" index="0" speed="8.00" length="4.07" shape="481.60,352.80 481.05,356.65 480.96,356.80"/>
    </edge>
    <edge id=":I6_6" function="internal">
        <lane id=":I6_6_0" index="0" speed="8.00" length="10.13" shape="480.96,356.80 479.40,359.40 476.65,361.05 472.80,361.60"/>
    </edge>
    <edge id=":I6_4" function="internal">
        <lane id=":I6_4_0" index="0" speed="6.51" length="9.03" shape="472.80,358.40 475.25,358.05 477.00,357.00 478.05,355.25 478.40,352.80"/>
    </edge>
    <edge id=":I6_5" function="internal">
        <lane id=":I6_5_0" index="0" speed="8.00" length="14.19" shape="472.80,358.40 476.65,358.95 479.40,360.60 481.05,363.35 481.60,367.20"/>
    </edge>
    <edge id=":I7_0" function="internal">
        <lane id=":I7_0_0" index="0" speed="6.51" length="9.03" shape="478.40,427.20 478.05,424.75 477.00,423.00 475.25,421.95 472.80,421.60"/>
    </edge>
    <edge id=":I7_1" function="internal">
        <lane id=":I7_1_0" index="0" speed="13.89" length="14.40" shape="478.40,427.20 478.40,412.80"/>
    </edge>
    <edge id=":I7_2" function="internal">
        <lane id=":I7_2_0" index="0" speed="13.89" length="14.40" shape="481.60,412.80 481.60,427.20"/>
    </edge>
    <edge id=":I7_3" function="internal">
        <lane id=":I7_3_0" index="0" speed="8.00" length="4.07" shape="481.60,412.80 481.05,416.65 480.96,416.80"/>
    </edge>
    <edge id=":I7_6" function="internal">
        <lane id=":I7_6_0" index="0" speed="8.00" length="10.13" shape="480.96,416.80 479.40,419.40 476.65,421.05 472.80,421.60"/>
    </edge>
    <edge id=":I7_4" function="internal">
        <lane id=":I7_4_0" index="0" speed="6.51" length="9.03" shape="472.80,418.40 475.25,418.05 477.00,417.00 478.05,415.25 478.40,412.80"/>
    </edge>
    <edge id=":I7_5" function="internal">
        <lane id=":I7_5_0" index="0" speed="8.00" length="14.19" shape="472.80,418.40 476.65,418.95 479.40,420.60 481.05,423.35 481.60,427.20"/>
    </edge>
    <edge id=":I8_0" function="internal">
        <lane id=":I8_0_0" index="0" speed="6.08" length="7.74" shape="481.60,476.80 481.30,478.90 480.40,480.40 478.90,481.30 476.80,481.60"/>
    </edge>
    <edge id=":I8_1" function="internal">
        <lane id=":I8_1_0" index="0" speed="3.90" length="2.58" shape="476.80,478.40 477.50,478.30 478.00,478.00 478.30,477.50 478.40,476.80"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="49.60" shape="1.60,3.20 1.60,52.80"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="49.60" shape="3.20,-1.60 52.80,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="49.60" shape="-1.60,52.80 -1.60,3.20"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="45.60" shape="1.60,67.20 1.60,112.80"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="45.60" shape="7.20,58.40 52.80,58.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="45.60" shape="-1.60,112.80 -1.60,67.20"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="45.60" shape="1.60,127.20 1.60,172.80"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="45.60" shape="7.20,118.40 52.80,118.40"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="45.60" shape="-1.60,172.80 -1.60,127.20"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="-1">
        <lane id="A3A4_0" index="0" speed="13.89" length="45.60" shape="1.60,187.20 1.60,232.80"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="45.60" shape="7.20,178.40 52.80,178.40"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="-1">
        <lane id="A4A3_0" index="0" speed="13.89" length="45.60" shape="-1.60,232.80 -1.60,187.20"/>
    </edge>
    <edge id="A4A5" from="A4" to="A5" priority="-1">
        <lane id="A4A5_0" index="0" speed="13.89" length="45.60" shape="1.60,247.20 1.60,292.80"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="-1">
        <lane id="A4B4_0" index="0" speed="13.89" length="45.60" shape="7.20,238.40 52.80,238.40"/>
    </edge>
    <edge id="A5A4" from="A5" to="A4" priority="-1">
        <lane id="A5A4_0" index="0" speed="13.89" length="45.60" shape="-1.60,292.80 -1.60,247.20"/>
    </edge>
    <edge id="A5A6" from="A5" to="A6" priority="-1">
        <lane id="A5A6_0" index="0" speed="13.89" length="45.60" shape="1.60,307.20 1.60,352.80"/>
    </edge>
    <edge id="A5B5" from="A5" to="B5" priority="-1">
        <lane id="A5B5_0" index="0" speed="13.89" length="45.60" shape="7.20,298.40 52.80,298.40"/>
    </edge>
    <edge id="A6A5" from="A6" to="A5" priority="-1">
        <lane id="A6A5_0" index="0" speed="13.89" length="45.60" shape="-1.60,352.80 -1.60,307.20"/>
    </edge>
    <edge id="A6A7" from="A6" to="A7" priority="-1">
        <lane id="A6A7_0" index="0" speed="13.89" length="45.60" shape="1.60,367.20 1.60,412.80"/>
    </edge>
    <edge id="A6B6" from="A6" to="B6" priority="-1">
        <lane id="A6B6_0" index="0" speed="13.89" length="45.60" shape="7.20,358.40 52.80,358.40"/>
    </edge>
    <edge id="A7A6" from="A7" to="A6" priority="-1">
        <lane id="A7A6_0" index="0" speed="13.89" length="45.60" shape="-1.60,412.80 -1.60,367.20"/>
    </edge>
    <edge id="A7A8" from="A7" to="A8" priority="-1">
        <lane id="A7A8_0" index="0" speed="13.89" length="49.60" shape="1.60,427.20 1.60,476.80"/>
    </edge>
    <edge id="A7B7" from="A7" to="B7" priority="-1">
        <lane id="A7B7_0" index="0" speed="13.89" length="45.60" shape="7.20,418.40 52.80,418.40"/>
    </edge>
    <edge id="A8A7" from="A8" to="A7" priority="-1">
        <lane id="A8A7_0" index="0" speed="13.89" length="49.60" shape="-1.60,476.80 -1.60,427.20"/>
    </edge>
    <edge id="A8B8" from="A8" to="B8" priority="-1">
        <lane id="A8B8_0" index="0" speed="13.89" length="49.60" shape="3.20,478.40 52.80,478.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="49.60" shape="52.80,1.60 3.20,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="45.60" shape="61.60,7.20 61.60,52.80"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="45.60" shape="67.20,-1.60 112.80,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="45.60" shape="52.80,61.60 7.20,61.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="45.60" shape="58.40,52.80 58.40,7.20"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="45.60" shape="61.60,67.20 61.60,112.80"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="45.60" shape="67.20,58.40 112.80,58.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="45.60" shape="52.80,121.60 7.20,121.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="45.60" shape="58.40,112.80 58.40,67.20"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="45.60" shape="61.60,127.20 61.60,172.80"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="45.60" shape="67.20,118.40 112.80,118.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="45.60" shape="52.80,181.60 7.20,181.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="45.60" shape="58.40,172.80 58.40,127.20"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="45.60" shape="61.60,187.20 61.60,232.80"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="45.60" shape="67.20,178.40 112.80,178.40"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="-1">
        <lane id="B4A4_0" index="0" speed="13.89" length="45.60" shape="52.80,241.60 7.20,241.60"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="45.60" shape="58.40,232.80 58.40,187.20"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.89" length="45.60" shape="61.60,247.20 61.60,292.80"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="45.60" shape="67.20,238.40 112.80,238.40"/>
    </edge>
    <edge id="B5A5" from="B5" to="A5" priority="-1">
        <lane id="B5A5_0" index="0" speed="13.89" length="45.60" shape="52.80,301.60 7.20,301.60"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="13.89" length="45.60" shape="58.40,292.80 58.40,247.20"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" speed="13.89" length="45.60" shape="61.60,307.20 61.60,352.80"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="13.89" length="45.60" shape="67.20,298.40 112.80,298.40"/>
    </edge>
    <edge id="B6A6" from="B6" to="A6" priority="-1">
        <lane id="B6A6_0" index="0" speed="13.89" length="45.60" shape="52.80,361.60 7.20,361.60"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" speed="13.89" length="45.60" shape="58.40,352.80 58.40,307.20"/>
    </edge>
    <edge id="B6B7" from="B6" to="B7" priority="-1">
        <lane id="B6B7_0" index="0" speed="13.89" length="45.60" shape="61.60,367.20 61.60,412.80"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" speed="13.89" length="45.60" shape="67.20,358.40 112.80,358.40"/>
    </edge>
    <edge id="B7A7" from="B7" to="A7" priority="-1">
        <lane id="B7A7_0" index="0" speed="13.89" length="45.60" shape="52.80,421.60 7.20,421.60"/>
    </edge>
    <edge id="B7B6" from="B7" to="B6" priority="-1">
        <lane id="B7B6_0" index="0" speed="13.89" length="45.60" shape="58.40,412.80 58.40,367.20"/>
    </edge>
    <edge id="B7B8" from="B7" to="B8" priority="-1">
        <lane id="B7B8_0" index="0" speed="13.89" length="45.60" shape="61.60,427.20 61.60,472.80"/>
    </edge>
    <edge id="B7C7" from="B7" to="C7" priority="-1">
        <lane id="B7C7_0" index="0" speed="13.89" length="45.60" shape="67.20,418.40 112.80,418.40"/>
    </edge>
    <edge id="B8A8" from="B8" to="A8" priority="-1">
        <lane id="B8A8_0" index="0" speed="13.89" length="49.60" shape="52.80,481.60 3.20,481.60"/>
    </edge>
    <edge id="B8B7" from="B8" to="B7" priority="-1">
        <lane id="B8B7_0" index="0" speed="13.89" length="45.60" shape="58.40,472.80 58.40,427.20"/>
    </edge>
    <edge id="B8C8" from="B8" to="C8" priority="-1">
        <lane id="B8C8_0" index="0" speed="13.89" length="45.60" shape="67.20,478.40 112.80,478.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="45.60" shape="112.80,1.60 67.20,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="45.60" shape="121.60,7.20 121.60,52.80"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="45.60" shape="127.20,-1.60 172.80,-1.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="45.60" shape="112.80,61.60 67.20,61.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="45.60" shape="118.40,52.80 118.40,7.20"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="45.60" shape="121.60,67.20 121.60,112.80"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="45.60" shape="127.20,58.40 172.80,58.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="45.60" shape="112.80,121.60 67.20,121.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="45.60" shape="118.40,112.80 118.40,67.20"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="45.60" shape="121.60,127.20 121.60,172.80"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="45.60" shape="127.20,118.40 172.80,118.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="45.60" shape="112.80,181.60 67.20,181.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="45.60" shape="118.40,172.80 118.40,127.20"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="45.60" shape="121.60,187.20 121.60,232.80"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="45.60" shape="127.20,178.40 172.80,178.40"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="45.60" shape="112.80,241.60 67.20,241.60"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="45.60" shape="118.40,232.80 118.40,187.20"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="13.89" length="45.60" shape="121.60,247.20 121.60,292.80"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="45.60" shape="127.20,238.40 172.80,238.40"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.89" length="45.60" shape="112.80,301.60 67.20,301.60"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.89" length="45.60" shape="118.40,292.80 118.40,247.20"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="-1">
        <lane id="C5C6_0" index="0" speed="13.89" length="45.60" shape="121.60,307.20 121.60,352.80"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" speed="13.89" length="45.60" shape="127.20,298.40 172.80,298.40"/>
    </edge>
    <edge id="C6B6" from="C6" to="B6" priority="-1">
        <lane id="C6B6_0" index="0" speed="13.89" length="45.60" shape="112.80,361.60 67.20,361.60"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="-1">
        <lane id="C6C5_0" index="0" speed="13.89" length="45.60" shape="118.40,352.80 118.40,307.20"/>
    </edge>
    <edge id="C6C7" from="C6" to="C7" priority="-1">
        <lane id="C6C7_0" index="0" speed="13.89" length="45.60" shape="121.60,367.20 121.60,412.80"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="-1">
        <lane id="C6D6_0" index="0" speed="13.89" length="45.60" shape="127.20,358.40 172.80,358.40"/>
    </edge>
    <edge id="C7B7" from="C7" to="B7" priority="-1">
        <lane id="C7B7_0" index="0" speed="13.89" length="45.60" shape="112.80,421.60 67.20,421.60"/>
    </edge>
    <edge id="C7C6" from="C7" to="C6" priority="-1">
        <lane id="C7C6_0" index="0" speed="13.89" length="45.60" shape="118.40,412.80 118.40,367.20"/>
    </edge>
    <edge id="C7C8" from="C7" to="C8" priority="-1">
        <lane id="C7C8_0" index="0" speed="13.89" length="45.60" shape="121.60,427.20 121.60,472.80"/>
    </edge>
    <edge id="C7D7" from="C7" to="D7" priority="-1">
        <lane id="C7D7_0" index="0" speed="13.89" length="45.60" shape="127.20,418.40 172.80,418.40"/>
    </edge>
    <edge id="C8B8" from="C8" to="B8" priority="-1">
        <lane id="C8B8_0" index="0" speed="13.89" length="45.60" shape="112.80,481.60 67.20,481.60"/>
    </edge>
    <edge id="C8C7" from="C8" to="C7" priority="-1">
        <lane id="C8C7_0" index="0" speed="13.89" length="45.60" shape="118.40,472.80 118.40,427.20"/>
    </edge>
    <edge id="C8D8" from="C8" to="D8" priority="-1">
        <lane id="C8D8_0" index="0" speed="13.89" length="45.60" shape="127.20,478.40 172.80,478.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="45.60" shape="172.80,1.60 127.20,1.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="45.60" shape="181.60,7.20 181.60,52.80"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" speed="13.89" length="45.60" shape="187.20,-1.60 232.80,-1.60"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="45.60" shape="172.80,61.60 127.20,61.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="45.60" shape="178.40,52.80 178.40,7.20"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="45.60" shape="181.60,67.20 181.60,112.80"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="45.60" shape="187.20,58.40 232.80,58.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="45.60" shape="172.80,121.60 127.20,121.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="45.60" shape="178.40,112.80 178.40,67.20"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="45.60" shape="181.60,127.20 181.60,172.80"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="45.60" shape="187.20,118.40 232.80,118.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="45.60" shape="172.80,181.60 127.20,181.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="45.60" shape="178.40,172.80 178.40,127.20"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="45.60" shape="181.60,187.20 181.60,232.80"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" speed="13.89" length="45.60" shape="187.20,178.40 232.80,178.40"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="45.60" shape="172.80,241.60 127.20,241.60"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="45.60" shape="178.40,232.80 178.40,187.20"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" speed="13.89" length="45.60" shape="181.60,247.20 181.60,292.80"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="13.89" length="45.60" shape="187.20,238.40 232.80,238.40"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="13.89" length="45.60" shape="172.80,301.60 127.20,301.60"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" speed="13.89" length="45.60" shape="178.40,292.80 178.40,247.20"/>
    </edge>
    <edge id="D5D6" from="D5" to="D6" priority="-1">
        <lane id="D5D6_0" index="0" speed="13.89" length="45.60" shape="181.60,307.20 181.60,352.80"/>
    </edge>
    <edge id="D5E5" from="D5" to="E5" priority="-1">
        <lane id="D5E5_0" index="0" speed="13.89" length="45.60" shape="187.20,298.40 232.80,298.40"/>
    </edge>
    <edge id="D6C6" from="D6" to="C6" priority="-1">
        <lane id="D6C6_0" index="0" speed="13.89" length="45.60" shape="172.80,361.60 127.20,361.60"/>
    </edge>
    <edge id="D6D5" from="D6" to="D5" priority="-1">
        <lane id="D6D5_0" index="0" speed="13.89" length="45.60" shape="178.40,352.80 178.40,307.20"/>
    </edge>
    <edge id="D6D7" from="D6" to="D7" priority="-1">
        <lane id="D6D7_0" index="0" speed="13.89" length="45.60" shape="181.60,367.20 181.60,412.80"/>
    </edge>
    <edge id="D6E6" from="D6" to="E6" priority="-1">
        <lane id="D6E6_0" index="0" speed="13.89" length="45.60" shape="187.20,358.40 232.80,358.40"/>
    </edge>
    <edge id="D7C7" from="D7" to="C7" priority="-1">
        <lane id="D7C7_0" index="0" speed="13.89" length="45.60" shape="172.80,421.60 127.20,421.60"/>
    </edge>
    <edge id="D7D6" from="D7" to="D6" priority="-1">
        <lane id="D7D6_0" index="0" speed="13.89" length="45.60" shape="178.40,412.80 178.40,367.20"/>
    </edge>
    <edge id="D7D8" from="D7" to="D8" priority="-1">
        <lane id="D7D8_0" index="0" speed="13.89" length="45.60" shape="181.60,427.20 181.60,472.80"/>
    </edge>
    <edge id="D7E7" from="D7" to="E7" priority="-1">
        <lane id="D7E7_0" index="0" speed="13.89" length="45.60" shape="187.20,418.40 232.80,418.40"/>
    </edge>
    <edge id="D8C8" from="D8" to="C8" priority="-1">
        <lane id="D8C8_0" index="0" speed="13.89" length="45.60" shape="172.80,481.60 127.20,481.60"/>
    </edge>
    <edge id="D8D7" from="D8" to="D7" priority="-1">
        <lane id="D8D7_0" index="0" speed="13.89" length="45.60" shape="178.40,472.80 178.40,427.20"/>
    </edge>
    <edge id="D8E8" from="D8" to="E8" priority="-1">
        <lane id="D8E8_0" index="0" speed="13.89" length="45.60" shape="187.20,478.40 232.80,478.40"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="-1">
        <lane id="E0D0_0" index="0" speed="13.89" length="45.60" shape="232.80,1.60 187.20,1.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="-1">
        <lane id="E0E1_0" index="0" speed="13.89" length="45.60" shape="241.60,7.20 241.60,52.80"/>
    </edge>
    <edge id="E0F0" from="E0" to="F0" priority="-1">
        <lane id="E0F0_0" index="0" speed="13.89" length="45.60" shape="247.20,-1.60 292.80,-1.60"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="45.60" shape="232.80,61.60 187.20,61.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="-1">
        <lane id="E1E0_0" index="0" speed="13.89" length="45.60" shape="238.40,52.80 238.40,7.20"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="45.60" shape="241.60,67.20 241.60,112.80"/>
    </edge>
    <edge id="E1F1" from="E1" to="F1" priority="-1">
        <lane id="E1F1_0" index="0" speed="13.89" length="45.60" shape="247.20,58.40 292.80,58.40"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="13.89" length="45.60" shape="232.80,121.60 187.20,121.60"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="45.60" shape="238.40,112.80 238.40,67.20"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="13.89" length="45.60" shape="241.60,127.20 241.60,172.80"/>
    </edge>
    <edge id="E2F2" from="E2" to="F2" priority="-1">
        <lane id="E2F2_0" index="0" speed="13.89" length="45.60" shape="247.20,118.40 292.80,118.40"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="13.89" length="45.60" shape="232.80,181.60 187.20,181.60"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="13.89" length="45.60" shape="238.40,172.80 238.40,127.20"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="13.89" length="45.60" shape="241.60,187.20 241.60,232.80"/>
    </edge>
    <edge id="E3F3" from="E3" to="F3" priority="-1">
        <lane id="E3F3_0" index="0" speed="13.89" length="45.60" shape="247.20,178.40 292.80,178.40"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" speed="13.89" length="45.60" shape="232.80,241.60 187.20,241.60"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" speed="13.89" length="45.60" shape="238.40,232.80 238.40,187.20"/>
    </edge>
    <edge id="E4E5" from="E4" to="E5" priority="-1">
        <lane id="E4E5_0" index="0" speed="13.89" length="45.60" shape="241.60,247.20 241.60,292.80"/>
    </edge>
    <edge id="E4F4" from="E4" to="F4" priority="-1">
        <lane id="E4F4_0" index="0" speed="13.89" length="45.60" shape="247.20,238.40 292.80,238.40"/>
    </edge>
    <edge id="E5D5" from="E5" to="D5" priority="-1">
        <lane id="E5D5_0" index="0" speed="13.89" length="45.60" shape="232.80,301.60 187.20,301.60"/>
    </edge>
    <edge id="E5E4" from="E5" to="E4" priority="-1">
        <lane id="E5E4_0" index="0" speed="13.89" length="45.60" shape="238.40,292.80 238.40,247.20"/>
    </edge>
    <edge id="E5E6" from="E5" to="E6" priority="-1">
        <lane id="E5E6_0" index="0" speed="13.89" length="45.60" shape="241.60,307.20 241.60,352.80"/>
    </edge>
    <edge id="E5F5" from="E5" to="F5" priority="-1">
        <lane id="E5F5_0" index="0" speed="13.89" length="45.60" shape="247.20,298.40 292.80,298.40"/>
    </edge>
    <edge id="E6D6" from="E6" to="D6" priority="-1">
        <lane id="E6D6_0" index="0" speed="13.89" length="45.60" shape="232.80,361.60 187.20,361.60"/>
    </edge>
    <edge id="E6E5" from="E6" to="E5" priority="-1">
        <lane id="E6E5_0" index="0" speed="13.89" length="45.60" shape="238.40,352.80 238.40,307.20"/>
    </edge>
    <edge id="E6E7" from="E6" to="E7" priority="-1">
        <lane id="E6E7_0" index="0" speed="13.89" length="45.60" shape="241.60,367.20 241.60,412.80"/>
    </edge>
    <edge id="E6F6" from="E6" to="F6" priority="-1">
        <lane id="E6F6_0" index="0" speed="13.89" length="45.60" shape="247.20,358.40 292.80,358.40"/>
    </edge>
    <edge id="E7D7" from="E7" to="D7" priority="-1">
        <lane id="E7D7_0" index="0" speed="13.89" length="45.60" shape="232.80,421.60 187.20,421.60"/>
    </edge>
    <edge id="E7E6" from="E7" to="E6" priority="-1">
        <lane id="E7E6_0" index="0" speed="13.89" length="45.60" shape="238.40,412.80 238.40,367.20"/>
    </edge>
    <edge id="E7E8" from="E7" to="E8" priority="-1">
        <lane id="E7E8_0" index="0" speed="13.89" length="45.60" shape="241.60,427.20 241.60,472.80"/>
    </edge>
    <edge id="E7F7" from="E7" to="F7" priority="-1">
        <lane id="E7F7_0" index="0" speed="13.89" length="45.60" shape="247.20,418.40 292.80,418.40"/>
    </edge>
    <edge id="E8D8" from="E8" to="D8" priority="-1">
        <lane id="E8D8_0" index="0" speed="13.89" length="45.60" shape="232.80,481.60 187.20,481.60"/>
    </edge>
    <edge id="E8E7" from="E8" to="E7" priority="-1">
        <lane id="E8E7_0" index="0" speed="13.89" length="45.60" shape="238.40,472.80 238.40,427.20"/>
    </edge>
    <edge id="E8F8" from="E8" to="F8" priority="-1">
        <lane id="E8F8_0" index="0" speed="13.89" length="45.60" shape="247.20,478.40 292.80,478.40"/>
    </edge>
    <edge id="F0E0" from="F0" to="E0" priority="-1">
        <lane id="F0E0_0" index="0" speed="13.89" length="45.60" shape="292.80,1.60 247.20,1.60"/>
    </edge>
    <edge id="F0F1" from="F0" to="F1" priority="-1">
        <lane id="F0F1_0" index="0" speed="13.89" length="45.60" shape="301.60,7.20 301.60,52.80"/>
    </edge>
    <edge id="F0G0" from="F0" to="G0" priority="-1">
        <lane id="F0G0_0" index="0" speed="13.89" length="45.60" shape="307.20,-1.60 352.80,-1.60"/>
    </edge>
    <edge id="F1E1" from="F1" to="E1" priority="-1">
        <lane id="F1E1_0" index="0" speed="13.89" length="45.60" shape="292.80,61.60 247.20,61.60"/>
    </edge>
    <edge id="F1F0" from="F1" to="F0" priority="-1">
        <lane id="F1F0_0" index="0" speed="13.89" length="45.60" shape="298.40,52.80 298.40,7.20"/>
    </edge>
    <edge id="F1F2" from="F1" to="F2" priority="-1">
        <lane id="F1F2_0" index="0" speed="13.89" length="45.60" shape="301.60,67.20 301.60,112.80"/>
    </edge>
    <edge id="F1G1" from="F1" to="G1" priority="-1">
        <lane id="F1G1_0" index="0" speed="13.89" length="45.60" shape="307.20,58.40 352.80,58.40"/>
    </edge>
    <edge id="F2E2" from="F2" to="E2" priority="-1">
        <lane id="F2E2_0" index="0" speed="13.89" length="45.60" shape="292.80,121.60 247.20,121.60"/>
    </edge>
    <edge id="F2F1" from="F2" to="F1" priority="-1">
        <lane id="F2F1_0" index="0" speed="13.89" length="45.60" shape="298.40,112.80 298.40,67.20"/>
    </edge>
    <edge id="F2F3" from="F2" to="F3" priority="-1">
        <lane id="F2F3_0" index="0" speed="13.89" length="45.60" shape="301.60,127.20 301.60,172.80"/>
    </edge>
    <edge id="F2G2" from="F2" to="G2" priority="-1">
        <lane id="F2G2_0" index="0" speed="13.89" length="45.60" shape="307.20,118.40 352.80,118.40"/>
    </edge>
    <edge id="F3E3" from="F3" to="E3" priority="-1">
        <lane id="F3E3_0" index="0" speed="13.89" length="45.60" shape="292.80,181.60 247.20,181.60"/>
    </edge>
    <edge id="F3F2" from="F3" to="F2" priority="-1">
        <lane id="F3F2_0" index="0" speed="13.89" length="45.60" shape="298.40,172.80 298.40,127.20"/>
    </edge>
    <edge id="F3F4" from="F3" to="F4" priority="-1">
        <lane id="F3F4_0" index="0" speed="13.89" length="45.60" shape="301.60,187.20 301.60,232.80"/>
    </edge>
    <edge id="F3G3" from="F3" to="G3" priority="-1">
        <lane id="F3G3_0" index="0" speed="13.89" length="45.60" shape="307.20,178.40 352.80,178.40"/>
    </edge>
    <edge id="F4E4" from="F4" to="E4" priority="-1">
        <lane id="F4E4_0" index="0" speed="13.89" length="45.60" shape="292.80,241.60 247.20,241.60"/>
    </edge>
    <edge id="F4F3" from="F4" to="F3" priority="-1">
        <lane id="F4F3_0" index="0" speed="13.89" length="45.60" shape="298.40,232.80 298.40,187.20"/>
    </edge>
    <edge id="F4F5" from="F4" to="F5" priority="-1">
        <lane id="F4F5_0" index="0" speed="13.89" length="45.60" shape="301.60,247.20 301.60,292.80"/>
    </edge>
    <edge id="F4G4" from="F4" to="G4" priority="-1">
        <lane id="F4G4_0" index="0" speed="13.89" length="45.60" shape="307.20,238.40 352.80,238.40"/>
    </edge>
    <edge id="F5E5" from="F5" to="E5" priority="-1">
        <lane id="F5E5_0" index="0" speed="13.89" length="45.60" shape="292.80,301.60 247.20,301.60"/>
    </edge>
    <edge id="F5F4" from="F5" to="F4" priority="-1">
        <lane id="F5F4_0" index="0" speed="13.89" length="45.60" shape="298.40,292.80 298.40,247.20"/>
    </edge>
    <edge id="F5F6" from="F5" to="F6" priority="-1">
        <lane id="F5F6_0" index="0" speed="13.89" length="45.60" shape="301.60,307.20 301.60,352.80"/>
    </edge>
    <edge id="F5G5" from="F5" to="G5" priority="-1">
        <lane id="F5G5_0" index="0" speed="13.89" length="45.60" shape="307.20,298.40 352.80,298.40"/>
    </edge>
    <edge id="F6E6" from="F6" to="E6" priority="-1">
        <lane id="F6E6_0" index="0" speed="13.89" length="45.60" shape="292.80,361.60 247.20,361.60"/>
    </edge>
    <edge id="F6F5" from="F6" to="F5" priority="-1">
        <lane id="F6F5_0" index="0" speed="13.89" length="45.60" shape="298.40,352.80 298.40,307.20"/>
    </edge>
    <edge id="F6F7" from="F6" to="F7" priority="-1">
        <lane id="F6F7_0" index="0" speed="13.89" length="45.60" shape="301.60,367.20 301.60,412.80"/>
    </edge>
    <edge id="F6G6" from="F6" to="G6" priority="-1">
        <lane id="F6G6_0" index="0" speed="13.89" length="45.60" shape="307.20,358.40 352.80,358.40"/>
    </edge>
    <edge id="F7E7" from="F7" to="E7" priority="-1">
        <lane id="F7E7_0" index="0" speed="13.89" length="45.60" shape="292.80,421.60 247.20,421.60"/>
    </edge>
    <edge id="F7F6" from="F7" to="F6" priority="-1">
        <lane id="F7F6_0" index="0" speed="13.89" length="45.60" shape="298.40,412.80 298.40,367.20"/>
    </edge>
    <edge id="F7F8" from="F7" to="F8" priority="-1">
        <lane id="F7F8_0" index="0" speed="13.89" length="45.60" shape="301.60,427.20 301.60,472.80"/>
    </edge>
    <edge id="F7G7" from="F7" to="G7" priority="-1">
        <lane id="F7G7_0" index="0" speed="13.89" length="45.60" shape="307.20,418.40 352.80,418.40"/>
    </edge>
    <edge id="F8E8" from="F8" to="E8" priority="-1">
        <lane id="F8E8_0" index="0" speed="13.89" length="45.60" shape="292.80,481.60 247.20,481.60"/>
    </edge>
    <edge id="F8F7" from="F8" to="F7" priority="-1">
        <lane id="F8F7_0" index="0" speed="13.89" length="45.60" shape="298.40,472.80 298.40,427.20"/>
    </edge>
    <edge id="F8G8" from="F8" to="G8" priority="-1">
        <lane id="F8G8_0" index="0" speed="13.89" length="45.60" shape="307.20,478.40 352.80,478.40"/>
    </edge>
    <edge id="G0F0" from="G0" to="F0" priority="-1">
        <lane id="G0F0_0" index="0" speed="13.89" length="45.60" shape="352.80,1.60 307.20,1.60"/>
    </edge>
    <edge id="G0G1" from="G0" to="G1" priority="-1">
        <lane id="G0G1_0" index="0" speed="13.89" length="45.60" shape="361.60,7.20 361.60,52.80"/>
    </edge>
    <edge id="G0H0" from="G0" to="H0" priority="-1">
        <lane id="G0H0_0" index="0" speed="13.89" length="45.60" shape="367.20,-1.60 412.80,-1.60"/>
    </edge>
    <edge id="G1F1" from="G1" to="F1" priority="-1">
        <lane id="G1F1_0" index="0" speed="13.89" length="45.60" shape="352.80,61.60 307.20,61.60"/>
    </edge>
    <edge id="G1G0" from="G1" to="G0" priority="-1">
        <lane id="G1G0_0" index="0" speed="13.89" length="45.60" shape="358.40,52.80 358.40,7.20"/>
    </edge>
    <edge id="G1G2" from="G1" to="G2" priority="-1">
        <lane id="G1G2_0" index="0" speed="13.89" length="45.60" shape="361.60,67.20 361.60,112.80"/>
    </edge>
    <edge id="G1H1" from="G1" to="H1" priority="-1">
        <lane id="G1H1_0" index="0" speed="13.89" length="45.60" shape="367.20,58.40 412.80,58.40"/>
    </edge>
    <edge id="G2F2" from="G2" to="F2" priority="-1">
        <lane id="G2F2_0" index="0" speed="13.89" length="45.60" shape="352.80,121.60 307.20,121.60"/>
    </edge>
    <edge id="G2G1" from="G2" to="G1" priority="-1">
        <lane id="G2G1_0" index="0" speed="13.89" length="45.60" shape="358.40,112.80 358.40,67.20"/>
    </edge>
    <edge id="G2G3" from="G2" to="G3" priority="-1">
        <lane id="G2G3_0" index="0" speed="13.89" length="45.60" shape="361.60,127.20 361.60,172.80"/>
    </edge>
    <edge id="G2H2" from="G2" to="H2" priority="-1">
        <lane id="G2H2_0" index="0" speed="13.89" length="45.60" shape="367.20,118.40 412.80,118.40"/>
    </edge>
    <edge id="G3F3" from="G3" to="F3" priority="-1">
        <lane id="G3F3_0" index="0" speed="13.89" length="45.60" shape="352.80,181.60 307.20,181.60"/>
    </edge>
    <edge id="G3G2" from="G3" to="G2" priority="-1">
        <lane id="G3G2_0" index="0" speed="13.89" length="45.60" shape="358.40,172.80 358.40,127.20"/>
    </edge>
    <edge id="G3G4" from="G3" to="G4" priority="-1">
        <lane id="G3G4_0" index="0" speed="13.89" length="45.60" shape="361.60,187.20 361.60,232.80"/>
    </edge>
    <edge id="G3H3" from="G3" to="H3" priority="-1">
        <lane id="G3H3_0" index="0" speed="13.89" length="45.60" shape="367.20,178.40 412.80,178.40"/>
    </edge>
    <edge id="G4F4" from="G4" to="F4" priority="-1">
        <lane id="G4F4_0" index="0" speed="13.89" length="45.60" shape="352.80,241.60 307.20,241.60"/>
    </edge>
    <edge id="G4G3" from="G4" to="G3" priority="-1">
        <lane id="G4G3_0" index="0" speed="13.89" length="45.60" shape="358.40,232.80 358.40,187.20"/>
    </edge>
    <edge id="G4G5" from="G4" to="G5" priority="-1">
        <lane id="G4G5_0" index="0" speed="13.89" length="45.60" shape="361.60,247.20 361.60,292.80"/>
    </edge>
    <edge id="G4H4" from="G4" to="H4" priority="-1">
        <lane id="G4H4_0" index="0" speed="13.89" length="45.60" shape="367.20,238.40 412.80,238.40"/>
    </edge>
    <edge id="G5F5" from="G5" to="F5" priority="-1">
        <lane id="G5F5_0" index="0" speed="13.89" length="45.60" shape="352.80,301.60 307.20,301.60"/>
    </edge>
    <edge id="G5G4" from="G5" to="G4" priority="-1">
        <lane id="G5G4_0" index="0" speed="13.89" length="45.60" shape="358.40,292.80 358.40,247.20"/>
    </edge>
    <edge id="G5G6" from="G5" to="G6" priority="-1">
        <lane id="G5G6_0" index="0" speed="13.89" length="45.60" shape="361.60,307.20 361.60,352.80"/>
    </edge>
    <edge id="G5H5" from="G5" to="H5" priority="-1">
        <lane id="G5H5_0" index="0" speed="13.89" length="45.60" shape="367.20,298.40 412.80,298.40"/>
    </edge>
    <edge id="G6F6" from="G6" to="F6" priority="-1">
        <lane id="G6F6_0" index="0" speed="13.89" length="45.60" shape="352.80,361.60 307.20,361.60"/>
    </edge>
    <edge id="G6G5" from="G6" to="G5" priority="-1">
        <lane id="G6G5_0" index="0" speed="13.89" length="45.60" shape="358.40,352.80 358.40,307.20"/>
    </edge>
    <edge id="G6G7" from="G6" to="G7" priority="-1">
        <lane id="G6G7_0" index="0" speed="13.89" length="45.60" shape="361.60,367.20 361.60,412.80"/>
    </edge>
    <edge id="G6H6" from="G6" to="H6" priority="-1">
        <lane id="G6H6_0" index="0" speed="13.89" length="45.60" shape="367.20,358.40 412.80,358.40"/>
    </edge>
    <edge id="G7F7" from="G7" to="F7" priority="-1">
        <lane id="G7F7_0" index="0" speed="13.89" length="45.60" shape="352.80,421.60 307.20,421.60"/>
    </edge>
    <edge id="G7G6" from="G7" to="G6" priority="-1">
        <lane id="G7G6_0" index="0" speed="13.89" length="45.60" shape="358.40,412.80 358.40,367.20"/>
    </edge>
    <edge id="G7G8" from="G7" to="G8" priority="-1">
        <lane id="G7G8_0" index="0" speed="13.89" length="45.60" shape="361.60,427.20 361.60,472.80"/>
    </edge>
    <edge id="G7H7" from="G7" to="H7" priority="-1">
        <lane id="G7H7_0" index="0" speed="13.89" length="45.60" shape="367.20,418.40 412.80,418.40"/>
    </edge>
    <edge id="G8F8" from="G8" to="F8" priority="-1">
        <lane id="G8F8_0" index="0" speed="13.89" length="45.60" shape="352.80,481.60 307.20,481.60"/>
    </edge>
    <edge id="G8G7" from="G8" to="G7" priority="-1">
        <lane id="G8G7_0" index="0" speed="13.89" length="45.60" shape="358.40,472.80 358.40,427.20"/>
    </edge>
    <edge id="G8H8" from="G8" to="H8" priority="-1">
        <lane id="G8H8_0" index="0" speed="13.89" length="45.60" shape="367.20,478.40 412.80,478.40"/>
    </edge>
    <edge id="H0G0" from="H0" to="G0" priority="-1">
        <lane id="H0G0_0" index="0" speed="13.89" length="45.60" shape="412.80,1.60 367.20,1.60"/>
    </edge>
    <edge id="H0H1" from="H0" to="H1" priority="-1">
        <lane id="H0H1_0" index="0" speed="13.89" length="45.60" shape="421.60,7.20 421.60,52.80"/>
    </edge>
    <edge id="H0I0" from="H0" to="I0" priority="-1">
        <lane id="H0I0_0" index="0" speed="13.89" length="49.60" shape="427.20,-1.60 476.80,-1.60"/>
    </edge>
    <edge id="H1G1" from="H1" to="G1" priority="-1">
        <lane id="H1G1_0" index="0" speed="13.89" length="45.60" shape="412.80,61.60 367.20,61.60"/>
    </edge>
    <edge id="H1H0" from="H1" to="H0" priority="-1">
        <lane id="H1H0_0" index="0" speed="13.89" length="45.60" shape="418.40,52.80 418.40,7.20"/>
    </edge>
    <edge id="H1H2" from="H1" to="H2" priority="-1">
        <lane id="H1H2_0" index="0" speed="13.89" length="45.60" shape="421.60,67.20 421.60,112.80"/>
    </edge>
    <edge id="H1I1" from="H1" to="I1" priority="-1">
        <lane id="H1I1_0" index="0" speed="13.89" length="45.60" shape="427.20,58.40 472.80,58.40"/>
    </edge>
    <edge id="H2G2" from="H2" to="G2" priority="-1">
        <lane id="H2G2_0" index="0" speed="13.89" length="45.60" shape="412.80,121.60 367.20,121.60"/>
    </edge>
    <edge id="H2H1" from="H2" to="H1" priority="-1">
        <lane id="H2H1_0" index="0" speed="13.89" length="45.60" shape="418.40,112.80 418.40,67.20"/>
    </edge>
    <edge id="H2H3" from="H2" to="H3" priority="-1">
        <lane id="H2H3_0" index="0" speed="13.89" length="45.60" shape="421.60,127.20 421.60,172.80"/>
    </edge>
    <edge id="H2I2" from="H2" to="I2" priority="-1">
        <lane id="H2I2_0" index="0" speed="13.89" length="45.60" shape="427.20,118.40 472.80,118.40"/>
    </edge>
    <edge id="H3G3" from="H3" to="G3" priority="-1">
        <lane id="H3G3_0" index="0" speed="13.89" length="45.60" shape="412.80,181.60 367.20,181.60"/>
    </edge>
    <edge id="H3H2" from="H3" to="H2" priority="-1">
        <lane id="H3H2_0" index="0" speed="13.89" length="45.60" shape="418.40,172.80 418.40,127.20"/>
    </edge>
    <edge id="H3H4" from="H3" to="H4" priority="-1">
        <lane id="H3H4_0" index="0" speed="13.89" length="45.60" shape="421.60,187.20 421.60,232.80"/>
    </edge>
    <edge id="H3I3" from="H3" to="I3" priority="-1">
        <lane id="H3I3_0" index="0" speed="13.89" length="45.60" shape="427.20,178.40 472.80,178.40"/>
    </edge>
    <edge id="H4G4" from="H4" to="G4" priority="-1">
        <lane id="H4G4_0" index="0" speed="13.89" length="45.60" shape="412.80,241.60 367.20,241.60"/>
    </edge>
    <edge id="H4H3" from="H4" to="H3" priority="-1">
        <lane id="H4H3_0" index="0" speed="13.89" length="45.60" shape="418.40,232.80 418.40,187.20"/>
    </edge>
    <edge id="H4H5" from="H4" to="H5" priority="-1">
        <lane id="H4H5_0" index="0" speed="13.89" length="45.60" shape="421.60,247.20 421.60,292.80"/>
    </edge>
    <edge id="H4I4" from="H4" to="I4" priority="-1">
        <lane id="H4I4_0" index="0" speed="13.89" length="45.60" shape="427.20,238.40 472.80,238.40"/>
    </edge>
    <edge id="H5G5" from="H5" to="G5" priority="-1">
        <lane id="H5G5_0" index="0" speed="13.89" length="45.60" shape="412.80,301.60 367.20,301.60"/>
    </edge>
    <edge id="H5H4" from="H5" to="H4" priority="-1">
        <lane id="H5H4_0" index="0" speed="13.89" length="45.60" shape="418.40,292.80 418.40,247.20"/>
    </edge>
    <edge id="H5H6" from="H5" to="H6" priority="-1">
        <lane id="H5H6_0" index="0" speed="13.89" length="45.60" shape="421.60,307.20 421.60,352.80"/>
    </edge>
    <edge id="H5I5" from="H5" to="I5" priority="-1">
        <lane id="H5I5_0" index="0" speed="13.89" length="45.60" shape="427.20,298.40 472.80,298.40"/>
    </edge>
    <edge id="H6G6" from="H6" to="G6" priority="-1">
        <lane id="H6G6_0" index="0" speed="13.89" length="45.60" shape="412.80,361.60 367.20,361.60"/>
    </edge>
    <edge id="H6H5" from="H6" to="H5" priority="-1">
        <lane id="H6H5_0" index="0" speed="13.89" length="45.60" shape="418.40,352.80 418.40,307.20"/>
    </edge>
    <edge id="H6H7" from="H6" to="H7" priority="-1">
        <lane id="H6H7_0" index="0" speed="13.89" length="45.60" shape="421.60,367.20 421.60,412.80"/>
    </edge>
    <edge id="H6I6" from="H6" to="I6" priority="-1">
        <lane id="H6I6_0" index="0" speed="13.89" length="45.60" shape="427.20,358.40 472.80,358.40"/>
    </edge>
    <edge id="H7G7" from="H7" to="G7" priority="-1">
        <lane id="H7G7_0" index="0" speed="13.89" length="45.60" shape="412.80,421.60 367.20,421.60"/>
    </edge>
    <edge id="H7H6" from="H7" to="H6" priority="-1">
        <lane id="H7H6_0" index="0" speed="13.89" length="45.60" shape="418.40,412.80 418.40,367.20"/>
    </edge>
    <edge id="H7H8" from="H7" to="H8" priority="-1">
        <lane id="H7H8_0" index="0" speed="13.89" length="45.60" shape="421.60,427.20 421.60,472.80"/>
    </edge>
    <edge id="H7I7" from="H7" to="I7" priority="-1">
        <lane id="H7I7_0" index="0" speed="13.89" length="45.60" shape="427.20,418.40 472.80,418.40"/>
    </edge>
    <edge id="H8G8" from="H8" to="G8" priority="-1">
        <lane id="H8G8_0" index="0" speed="13.89" length="45.60" shape="412.80,481.60 367.20,481.60"/>
    </edge>
    <edge id="H8H7" from="H8" to="H7" priority="-1">
        <lane id="H8H7_0" index="0" speed="13.89" length="45.60" shape="418.40,472.80 418.40,427.20"/>
    </edge>
    <edge id="H8I8" from="H8" to="I8" priority="-1">
        <lane id="H8I8_0" index="0" speed="13.89" length="49.60" shape="427.20,478.40 476.80,478.40"/>
    </edge>
    <edge id="I0H0" from="I0" to="H0" priority="-1">
        <lane id="I0H0_0" index="0" speed="13.89" length="49.60" shape="476.80,1.60 427.20,1.60"/>
    </edge>
    <edge id="I0I1" from="I0" to="I1" priority="-1">
        <lane id="I0I1_0" index="0" speed="13.89" length="49.60" shape="481.60,3.20 481.60,52.80"/>
    </edge>
    <edge id="I1H1" from="I1" to="H1" priority="-1">
        <lane id="I1H1_0" index="0" speed="13.89" length="45.60" shape="472.80,61.60 427.20,61.60"/>
    </edge>
    <edge id="I1I0" from="I1" to="I0" priority="-1">
        <lane id="I1I0_0" index="0" speed="13.89" length="49.60" shape="478.40,52.80 478.40,3.20"/>
    </edge>
    <edge id="I1I2" from="I1" to="I2" priority="-1">
        <lane id="I1I2_0" index="0" speed="13.89" length="45.60" shape="481.60,67.20 481.60,112.80"/>
    </edge>
    <edge id="I2H2" from="I2" to="H2" priority="-1">
        <lane id="I2H2_0" index="0" speed="13.89" length="45.60" shape="472.80,121.60 427.20,121.60"/>
    </edge>
    <edge id="I2I1" from="I2" to="I1" priority="-1">
        <lane id="I2I1_0" index="0" speed="13.89" length="45.60" shape="478.40,112.80 478.40,67.20"/>
    </edge>
    <edge id="I2I3" from="I2" to="I3" priority="-1">
        <lane id="I2I3_0" index="0" speed="13.89" length="45.60" shape="481.60,127.20 481.60,172.80"/>
    </edge>
    <edge id="I3H3" from="I3" to="H3" priority="-1">
        <lane id="I3H3_0" index="0" speed="13.89" length="45.60" shape="472.80,181.60 427.20,181.60"/>
    </edge>
    <edge id="I3I2" from="I3" to="I2" priority="-1">
        <lane id="I3I2_0" index="0" speed="13.89" length="45.60" shape="478.40,172.80 478.40,127.20"/>
    </edge>
    <edge id="I3I4" from="I3" to="I4" priority="-1">
        <lane id="I3I4_0" index="0" speed="13.89" length="45.60" shape="481.60,187.20 481.60,232.80"/>
    </edge>
    <edge id="I4H4" from="I4" to="H4" priority="-1">
        <lane id="I4H4_0" index="0" speed="13.89" length="45.60" shape="472.80,241.60 427.20,241.60"/>
    </edge>
    <edge id="I4I3" from="I4" to="I3" priority="-1">
        <lane id="I4I3_0" index="0" speed="13.89" length="45.60" shape="478.40,232.80 478.40,187.20"/>
    </edge>
    <edge id="I4I5" from="I4" to="I5" priority="-1">
        <lane id="I4I5_0" index="0" speed="13.89" length="45.60" shape="481.60,247.20 481.60,292.80"/>
    </edge>
    <edge id="I5H5" from="I5" to="H5" priority="-1">
        <lane id="I5H5_0" index="0" speed="13.89" length="45.60" shape="472.80,301.60 427.20,301.60"/>
    </edge>
    <edge id="I5I4" from="I5" to="I4" priority="-1">
        <lane id="I5I4_0" index="0" speed="13.89" length="45.60" shape="478.40,292.80 478.40,247.20"/>
    </edge>
    <edge id="I5I6" from="I5" to="I6" priority="-1">
        <lane id="I5I6_0" index="0" speed="13.89" length="45.60" shape="481.60,307.20 481.60,352.80"/>
    </edge>
    <edge id="I6H6" from="I6" to="H6" priority="-1">
        <lane id="I6H6_0" index="0" speed="13.89" length="45.60" shape="472.80,361.60 427.20,361.60"/>
    </edge>
    <edge id="I6I5" from="I6" to="I5" priority="-1">
        <lane id="I6I5_0" index="0" speed="13.89" length="45.60" shape="478.40,352.80 478.40,307.20"/>
    </edge>
    <edge id="I6I7" from="I6" to="I7" priority="-1">
        <lane id="I6I7_0" index="0" speed="13.89" length="45.60" shape="481.60,367.20 481.60,412.80"/>
    </edge>
    <edge id="I7H7" from="I7" to="H7" priority="-1">
        <lane id="I7H7_0" index="0" speed="13.89" length="45.60" shape="472.80,421.60 427.20,421.60"/>
    </edge>
    <edge id="I7I6" from="I7" to="I6" priority="-1">
        <lane id="I7I6_0" index="0" speed="13.89" length="45.60" shape="478.40,412.80 478.40,367.20"/>
    </edge>
    <edge id="I7I8" from="I7" to="I8" priority="-1">
        <lane id="I7I8_0" index="0" speed="13.89" length="49.60" shape="481.60,427.20 481.60,476.80"/>
    </edge>
    <edge id="I8H8" from="I8" to="H8" priority="-1">
        <lane id="I8H8_0" index="0" speed="13.89" length="49.60" shape="476.80,481.60 427.20,481.60"/>
    </edge>
    <edge id="I8I7" from="I8" to="I7" priority="-1">
        <lane id="I8I7_0" index="0" speed="13.89" length="49.60" shape="478.40,476.80 478.40,427.20"/>
    </edge>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 B0A0_0" intLanes=":A0_0_0 :A0_1_0" shape="-3.20,3.20 3.20,3.20 3.20,-3.20 -0.36,-2.49 -1.60,-1.60 -2.49,-0.36 -3.02,1.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="60.00" incLanes="A2A1_0 B1A1_0 A0A1_0" intLanes=":A1_0_0 :A1_6_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0" shape="-3.20,67.20 3.20,67.20 3.64,64.98 4.20,64.20 4.98,63.64 5.98,63.31 7.20,63.20 7.20,56.80 4.98,56.36 4.20,55.80 3.64,55.02 3.31,54.02 3.20,52.80 -3.20,52.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="120.00" incLanes="A3A2_0 B2A2_0 A1A2_0" intLanes=":A2_0_0 :A2_6_0 :A2_2_0 :A2_3_0 :A2_4_0 :A2_5_0" shape="-3.20,127.20 3.20,127.20 3.64,124.98 4.20,124.20 4.98,123.64 5.98,123.31 7.20,123.20 7.20,116.80 4.98,116.36 4.20,115.80 3.64,115.02 3.31,114.02 3.20,112.80 -3.20,112.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A3" type="priority" x="0.00" y="180.00" incLanes="A4A3_0 B3A3_0 A2A3_0" intLanes=":A3_0_0 :A3_6_0 :A3_2_0 :A3_3_0 :A3_4_0 :A3_5_0" shape="-3.20,187.20 3.20,187.20 3.64,184.98 4.20,184.20 4.98,183.64 5.98,183.31 7.20,183.20 7.20,176.80 4.98,176.36 4.20,175.80 3.64,175.02 3.31,174.02 3.20,172.80 -3.20,172.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A4" type="priority" x="0.00" y="240.00" incLanes="A5A4_0 B4A4_0 A3A4_0" intLanes=":A4_0_0 :A4_6_0 :A4_2_0 :A4_3_0 :A4_4_0 :A4_5_0" shape="-3.20,247.20 3.20,247.20 3.64,244.98 4.20,244.20 4.98,243.64 5.98,243.31 7.20,243.20 7.20,236.80 4.98,236.36 4.20,235.80 3.64,235.02 3.31,234.02 3.20,232.80 -3.20,232.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A5" type="priority" x="0.00" y="300.00" incLanes="A6A5_0 B5A5_0 A4A5_0" intLanes=":A5_0_0 :A5_6_0 :A5_2_0 :A5_3_0 :A5_4_0 :A5_5_0" shape="-3.20,307.20 3.20,307.20 3.64,304.98 4.20,304.20 4.98,303.64 5.98,303.31 7.20,303.20 7.20,296.80 4.98,296.36 4.20,295.80 3.64,295.02 3.31,294.02 3.20,292.80 -3.20,292.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A6" type="priority" x="0.00" y="360.00" incLanes="A7A6_0 B6A6_0 A5A6_0" intLanes=":A6_0_0 :A6_6_0 :A6_2_0 :A6_3_0 :A6_4_0 :A6_5_0" shape="-3.20,367.20 3.20,367.20 3.64,364.98 4.20,364.20 4.98,363.64 5.98,363.31 7.20,363.20 7.20,356.80 4.98,356.36 4.20,355.80 3.64,355.02 3.31,354.02 3.20,352.80 -3.20,352.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A7" type="priority" x="0.00" y="420.00" incLanes="A8A7_0 B7A7_0 A6A7_0" intLanes=":A7_0_0 :A7_6_0 :A7_2_0 :A7_3_0 :A7_4_0 :A7_5_0" shape="-3.20,427.20 3.20,427.20 3.64,424.98 4.20,424.20 4.98,423.64 5.98,423.31 7.20,423.20 7.20,416.80 4.98,416.36 4.20,415.80 3.64,415.02 3.31,414.02 3.20,412.80 -3.20,412.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A8" type="priority" x="0.00" y="480.00" incLanes="B8A8_0 A7A8_0" intLanes=":A8_0_0 :A8_1_0" shape="3.20,483.20 3.20,476.80 -3.20,476.80 -2.49,480.36 -1.60,481.60 -0.36,482.49 1.24,483.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="60.00" y="0.00" incLanes="B1B0_0 C0B0_0 A0B0_0" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_6_0" shape="56.80,7.20 63.20,7.20 63.64,4.98 64.20,4.20 64.98,3.64 65.98,3.31 67.20,3.20 67.20,-3.20 52.80,-3.20 52.80,3.20 55.02,3.64 55.80,4.20 56.36,4.98 56.69,5.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="B1" type="priority" x="60.00" y="60.00" incLanes="B2B1_0 C1B1_0 B0B1_0 A1B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_12_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_13_0 :B1_9_0 :B1_10_0 :B1_11_0" shape="56.80,67.20 63.20,67.20 63.64,64.98 64.20,64.20 64.98,63.64 65.98,63.31 67.20,63.20 67.20,56.80 64.98,56.36 64.20,55.80 63.64,55.02 63.31,54.02 63.20,52.80 56.80,52.80 56.36,55.02 55.80,55.80 55.02,56.36 54.02,56.69 52.80,56.80 52.80,63.20 55.02,63.64 55.80,64.20 56.36,64.98 56.69,65.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="60.00" y="120.00" incLanes="B3B2_0 C2B2_0 B1B2_0 A2B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_12_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_13_0 :B2_9_0 :B2_10_0 :B2_11_0" shape="56.80,127.20 63.20,127.20 63.64,124.98 64.20,124.20 64.98,123.64 65.98,123.31 67.20,123.20 67.20,116.80 64.98,116.36 64.20,115.80 63.64,115.02 63.31,114.02 63.20,112.80 56.80,112.80 56.36,115.02 55.80,115.80 55.02,116.36 54.02,116.69 52.80,116.80 52.80,123.20 55.02,123.64 55.80,124.20 56.36,124.98 56.69,125.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="60.00" y="180.00" incLanes="B4B3_0 C3B3_0 B2B3_0 A3B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_12_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_7_0 :B3_13_0 :B3_9_0 :B3_10_0 :B3_11_0" shape="56.80,187.20 63.20,187.20 63.64,184.98 64.20,184.20 64.98,183.64 65.98,183.31 67.20,183.20 67.20,176.80 64.98,176.36 64.20,175.80 63.64,175.02 63.31,174.02 63.20,172.80 56.80,172.80 56.36,175.02 55.80,175.80 55.02,176.36 54.02,176.69 52.80,176.80 52.80,183.20 55.02,183.64 55.80,184.20 56.36,184.98 56.69,185.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="60.00" y="240.00" incLanes="B5B4_0 C4B4_0 B3B4_0 A4B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_12_0 :B4_3_0 :B4_4_0 :B4_5_0 :B4_6_0 :B4_7_0 :B4_13_0 :B4_9_0 :B4_10_0 :B4_11_0" shape="56.80,247.20 63.20,247.20 63.64,244.98 64.20,244.20 64.98,243.64 65.98,243.31 67.20,243.20 67.20,236.80 64.98,236.36 64.20,235.80 63.64,235.02 63.31,234.02 63.20,232.80 56.80,232.80 56.36,235.02 55.80,235.80 55.02,236.36 54.02,236.69 52.80,236.80 52.80,243.20 55.02,243.64 55.80,244.20 56.36,244.98 56.69,245.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="B5" type="priority" x="60.00" y="300.00" incLanes="B6B5_0 C5B5_0 B4B5_0 A5B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_12_0 :B5_3_0 :B5_4_0 :B5_5_0 :B5_6_0 :B5_7_0 :B5_13_0 :B5_9_0 :B5_10_0 :B5_11_0" shape="56.80,307.20 63.20,307.20 63.64,304.98 64.20,304.20 64.98,303.64 65.98,303.31 67.20,303.20 67.20,296.80 64.98,296.36 64.20,295.80 63.64,295.02 63.31,294.02 63.20,292.80 56.80,292.80 56.36,295.02 55.80,295.80 55.02,296.36 54.02,296.69 52.80,296.80 52.80,303.20 55.02,303.64 55.80,304.20 56.36,304.98 56.69,305.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="B6" type="priority" x="60.00" y="360.00" incLanes="B7B6_0 C6B6_0 B5B6_0 A6B6_0" intLanes=":B6_0_0 :B6_1_0 :B6_12_0 :B6_3_0 :B6_4_0 :B6_5_0 :B6_6_0 :B6_7_0 :B6_13_0 :B6_9_0 :B6_10_0 :B6_11_0" shape="56.80,367.20 63.20,367.20 63.64,364.98 64.20,364.20 64.98,363.64 65.98,363.31 67.20,363.20 67.20,356.80 64.98,356.36 64.20,355.80 63.64,355.02 63.31,354.02 63.20,352.80 56.80,352.80 56.36,355.02 55.80,355.80 55.02,356.36 54.02,356.69 52.80,356.80 52.80,363.20 55.02,363.64 55.80,364.20 56.36,364.98 56.69,365.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="B7" type="priority" x="60.00" y="420.00" incLanes="B8B7_0 C7B7_0 B6B7_0 A7B7_0" intLanes=":B7_0_0 :B7_1_0 :B7_12_0 :B7_3_0 :B7_4_0 :B7_5_0 :B7_6_0 :B7_7_0 :B7_13_0 :B7_9_0 :B7_10_0 :B7_11_0" shape="56.80,427.20 63.20,427.20 63.64,424.98 64.20,424.20 64.98,423.64 65.98,423.31 67.20,423.20 67.20,416.80 64.98,416.36 64.20,415.80 63.64,415.02 63.31,414.02 63.20,412.80 56.80,412.80 56.36,415.02 55.80,415.80 55.02,416.36 54.02,416.69 52.80,416.80 52.80,423.20 55.02,423.64 55.80,424.20 56.36,424.98 56.69,425.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="B8" type="priority" x="60.00" y="480.00" incLanes="C8B8_0 B7B8_0 A8B8_0" intLanes=":B8_0_0 :B8_6_0 :B8_2_0 :B8_3_0 :B8_4_0 :B8_5_0" shape="67.20,483.20 67.20,476.80 64.98,476.36 64.20,475.80 63.64,475.02 63.31,474.02 63.20,472.80 56.80,472.80 56.36,475.02 55.80,475.80 55.02,476.36 54.02,476.69 52.80,476.80 52.80,483.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="120.00" y="0.00" incLanes="C1C0_0 D0C0_0 B0C0_0" intLanes=":C0_0_0 :C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_6_0" shape="116.80,7.20 123.20,7.20 123.64,4.98 124.20,4.20 124.98,3.64 125.98,3.31 127.20,3.20 127.20,-3.20 112.80,-3.20 112.80,3.20 115.02,3.64 115.80,4.20 116.36,4.98 116.69,5.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="C1" type="priority" x="120.00" y="60.00" incLanes="C2C1_0 D1C1_0 C0C1_0 B1C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_12_0 :C1_3_0 :C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_13_0 :C1_9_0 :C1_10_0 :C1_11_0" shape="116.80,67.20 123.20,67.20 123.64,64.98 124.20,64.20 124.98,63.64 125.98,63.31 127.20,63.20 127.20,56.80 124.98,56.36 124.20,55.80 123.64,55.02 123.31,54.02 123.20,52.80 116.80,52.80 116.36,55.02 115.80,55.80 115.02,56.36 114.02,56.69 112.80,56.80 112.80,63.20 115.02,63.64 115.80,64.20 116.36,64.98 116.69,65.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="120.00" y="120.00" incLanes="C3C2_0 D2C2_0 C1C2_0 B2C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_12_0 :C2_3_0 :C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_13_0 :C2_9_0 :C2_10_0 :C2_11_0" shape="116.80,127.20 123.20,127.20 123.64,124.98 124.20,124.20 124.98,123.64 125.98,123.31 127.20,123.20 127.20,116.80 124.98,116.36 124.20,115.80 123.64,115.02 123.31,114.02 123.20,112.80 116.80,112.80 116.36,115.02 115.80,115.80 115.02,116.36 114.02,116.69 112.80,116.80 112.80,123.20 115.02,123.64 115.80,124.20 116.36,124.98 116.69,125.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="120.00" y="180.00" incLanes="C4C3_0 D3C3_0 C2C3_0 B3C3_0" intLanes=":C3_0_0 :C3_1_0 :C3_12_0 :C3_3_0 :C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_13_0 :C3_9_0 :C3_10_0 :C3_11_0" shape="116.80,187.20 123.20,187.20 123.64,184.98 124.20,184.20 124.98,183.64 125.98,183.31 127.20,183.20 127.20,176.80 124.98,176.36 124.20,175.80 123.64,175.02 123.31,174.02 123.20,172.80 116.80,172.80 116.36,175.02 115.80,175.80 115.02,176.36 114.02,176.69 112.80,176.80 112.80,183.20 115.02,183.64 115.80,184.20 116.36,184.98 116.69,185.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C4" type="priority" x="120.00" y="240.00" incLanes="C5C4_0 D4C4_0 C3C4_0 B4C4_0" intLanes=":C4_0_0 :C4_1_0 :C4_12_0 :C4_3_0 :C4_4_0 :C4_5_0 :C4_6_0 :C4_7_0 :C4_13_0 :C4_9_0 :C4_10_0 :C4_11_0" shape="116.80,247.20 123.20,247.20 123.64,244.98 124.20,244.20 124.98,243.64 125.98,243.31 127.20,243.20 127.20,236.80 124.98,236.36 124.20,235.80 123.64,235.02 123.31,234.02 123.20,232.80 116.80,232.80 116.36,235.02 115.80,235.80 115.02,236.36 114.02,236.69 112.80,236.80 112.80,243.20 115.02,243.64 115.80,244.20 116.36,244.98 116.69,245.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C5" type="priority" x="120.00" y="300.00" incLanes="C6C5_0 D5C5_0 C4C5_0 B5C5_0" intLanes=":C5_0_0 :C5_1_0 :C5_12_0 :C5_3_0 :C5_4_0 :C5_5_0 :C5_6_0 :C5_7_0 :C5_13_0 :C5_9_0 :C5_10_0 :C5_11_0" shape="116.80,307.20 123.20,307.20 123.64,304.98 124.20,304.20 124.98,303.64 125.98,303.31 127.20,303.20 127.20,296.80 124.98,296.36 124.20,295.80 123.64,295.02 123.31,294.02 123.20,292.80 116.80,292.80 116.36,295.02 115.80,295.80 115.02,296.36 114.02,296.69 112.80,296.80 112.80,303.20 115.02,303.64 115.80,304.20 116.36,304.98 116.69,305.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C6" type="priority" x="120.00" y="360.00" incLanes="C7C6_0 D6C6_0 C5C6_0 B6C6_0" intLanes=":C6_0_0 :C6_1_0 :C6_12_0 :C6_3_0 :C6_4_0 :C6_5_0 :C6_6_0 :C6_7_0 :C6_13_0 :C6_9_0 :C6_10_0 :C6_11_0" shape="116.80,367.20 123.20,367.20 123.64,364.98 124.20,364.20 124.98,363.64 125.98,363.31 127.20,363.20 127.20,356.80 124.98,356.36 124.20,355.80 123.64,355.02 123.31,354.02 123.20,352.80 116.80,352.80 116.36,355.02 115.80,355.80 115.02,356.36 114.02,356.69 112.80,356.80 112.80,363.20 115.02,363.64 115.80,364.20 116.36,364.98 116.69,365.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C7" type="priority" x="120.00" y="420.00" incLanes="C8C7_0 D7C7_0 C6C7_0 B7C7_0" intLanes=":C7_0_0 :C7_1_0 :C7_12_0 :C7_3_0 :C7_4_0 :C7_5_0 :C7_6_0 :C7_7_0 :C7_13_0 :C7_9_0 :C7_10_0 :C7_11_0" shape="116.80,427.20 123.20,427.20 123.64,424.98 124.20,424.20 124.98,423.64 125.98,423.31 127.20,423.20 127.20,416.80 124.98,416.36 124.20,415.80 123.64,415.02 123.31,414.02 123.20,412.80 116.80,412.80 116.36,415.02 115.80,415.80 115.02,416.36 114.02,416.69 112.80,416.80 112.80,423.20 115.02,423.64 115.80,424.20 116.36,424.98 116.69,425.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C8" type="priority" x="120.00" y="480.00" incLanes="D8C8_0 C7C8_0 B8C8_0" intLanes=":C8_0_0 :C8_6_0 :C8_2_0 :C8_3_0 :C8_4_0 :C8_5_0" shape="127.20,483.20 127.20,476.80 124.98,476.36 124.20,475.80 123.64,475.02 123.31,474.02 123.20,472.80 116.80,472.80 116.36,475.02 115.80,475.80 115.02,476.36 114.02,476.69 112.80,476.80 112.80,483.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="D0" type="priority" x="180.00" y="0.00" incLanes="D1D0_0 E0D0_0 C0D0_0" intLanes=":D0_0_0 :D0_1_0 :D0_2_0 :D0_3_0 :D0_4_0 :D0_6_0" shape="176.80,7.20 183.20,7.20 183.64,4.98 184.20,4.20 184.98,3.64 185.98,3.31 187.20,3.20 187.20,-3.20 172.80,-3.20 172.80,3.20 175.02,3.64 175.80,4.20 176.36,4.98 176.69,5.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="D1" type="priority" x="180.00" y="60.00" incLanes="D2D1_0 E1D1_0 D0D1_0 C1D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_12_0 :D1_3_0 :D1_4_0 :D1_5_0 :D1_6_0 :D1_7_0 :D1_13_0 :D1_9_0 :D1_10_0 :D1_11_0" shape="176.80,67.20 183.20,67.20 183.64,64.98 184.20,64.20 184.98,63.64 185.98,63.31 187.20,63.20 187.20,56.80 184.98,56.36 184.20,55.80 183.64,55.02 183.31,54.02 183.20,52.80 176.80,52.80 176.36,55.02 175.80,55.80 175.02,56.36 174.02,56.69 172.80,56.80 172.80,63.20 175.02,63.64 175.80,64.20 176.36,64.98 176.69,65.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="D2" type="priority" x="180.00" y="120.00" incLanes="D3D2_0 E2D2_0 D1D2_0 C2D2_0" intLanes=":D2_0_0 :D2_1_0 :D2_12_0 :D2_3_0 :D2_4_0 :D2_5_0 :D2_6_0 :D2_7_0 :D2_13_0 :D2_9_0 :D2_10_0 :D2_11_0" shape="176.80,127.20 183.20,127.20 183.64,124.98 184.20,124.20 184.98,123.64 185.98,123.31 187.20,123.20 187.20,116.80 184.98,116.36 184.20,115.80 183.64,115.02 183.31,114.02 183.20,112.80 176.80,112.80 176.36,115.02 175.80,115.80 175.02,116.36 174.02,116.69 172.80,116.80 172.80,123.20 175.02,123.64 175.80,124.20 176.36,124.98 176.69,125.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="D3" type="priority" x="180.00" y="180.00" incLanes="D4D3_0 E3D3_0 D2D3_0 C3D3_0" intLanes=":D3_0_0 :D3_1_0 :D3_12_0 :D3_3_0 :D3_4_0 :D3_5_0 :D3_6_0 :D3_7_0 :D3_13_0 :D3_9_0 :D3_10_0 :D3_11_0" shape="176.80,187.20 183.20,187.20 183.64,184.98 184.20,184.20 184.98,183.64 185.98,183.31 187.20,183.20 187.20,176.80 184.98,176.36 184.20,175.80 183.64,175.02 183.31,174.02 183.20,172.80 176.80,172.80 176.36,175.02 175.80,175.80 175.02,176.36 174.02,176.69 172.80,176.80 172.80,183.20 175.02,183.64 175.80,184.20 176.36,184.98 176.69,185.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="D4" type="priority" x="180.00" y="240.00" incLanes="D5D4_0 E4D4_0 D3D4_0 C4D4_0" intLanes=":D4_0_0 :D4_1_0 :D4_12_0 :D4_3_0 :D4_4_0 :D4_5_0 :D4_6_0 :D4_7_0 :D4_13_0 :D4_9_0 :D4_10_0 :D4_11_0" shape="176.80,247.20 183.20,247.20 183.64,244.98 184.20,244.20 184.98,243.64 185.98,243.31 187.20,243.20 187.20,236.80 184.98,236.36 184.20,235.80 183.64,235.02 183.31,234.02 183.20,232.80 176.80,232.80 176.36,235.02 175.80,235.80 175.02,236.36 174.02,236.69 172.80,236.80 172.80,243.20 175.02,243.64 175.80,244.20 176.36,244.98 176.69,245.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="D5" type="priority" x="180.00" y="300.00" incLanes="D6D5_0 E5D5_0 D4D5_0 C5D5_0" intLanes=":D5_0_0 :D5_1_0 :D5_12_0 :D5_3_0 :D5_4_0 :D5_5_0 :D5_6_0 :D5_7_0 :D5_13_0 :D5_9_0 :D5_10_0 :D5_11_0" shape="176.80,307.20 183.20,307.20 183.64,304.98 184.20,304.20 184.98,303.64 185.98,303.31 187.20,303.20 187.20,296.80 184.98,296.36 184.20,295.80 183.64,295.02 183.31,294.02 183.20,292.80 176.80,292.80 176.36,295.02 175.80,295.80 175.02,296.36 174.02,296.69 172.80,296.80 172.80,303.20 175.02,303.64 175.80,304.20 176.36,304.98 176.69,305.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="D6" type="priority" x="180.00" y="360.00" incLanes="D7D6_0 E6D6_0 D5D6_0 C6D6_0" intLanes=":D6_0_0 :D6_1_0 :D6_12_0 :D6_3_0 :D6_4_0 :D6_5_0 :D6_6_0 :D6_7_0 :D6_13_0 :D6_9_0 :D6_10_0 :D6_11_0" shape="176.80,367.20 183.20,367.20 183.64,364.98 184.20,364.20 184.98,363.64 185.98,363.31 187.20,363.20 187.20,356.80 184.98,356.36 184.20,355.80 183.64,355.02 183.31,354.02 183.20,352.80 176.80,352.80 176.36,355.02 175.80,355.80 175.02,356.36 174.02,356.69 172.80,356.80 172.80,363.20 175.02,363.64 175.80,364.20 176.36,364.98 176.69,365.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="D7" type="priority" x="180.00" y="420.00" incLanes="D8D7_0 E7D7_0 D6D7_0 C7D7_0" intLanes=":D7_0_0 :D7_1_0 :D7_12_0 :D7_3_0 :D7_4_0 :D7_5_0 :D7_6_0 :D7_7_0 :D7_13_0 :D7_9_0 :D7_10_0 :D7_11_0" shape="176.80,427.20 183.20,427.20 183.64,424.98 184.20,424.20 184.98,423.64 185.98,423.31 187.20,423.20 187.20,416.80 184.98,416.36 184.20,415.80 183.64,415.02 183.31,414.02 183.20,412.80 176.80,412.80 176.36,415.02 175.80,415.80 175.02,416.36 174.02,416.69 172.80,416.80 172.80,423.20 175.02,423.64 175.80,424.20 176.36,424.98 176.69,425.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="D8" type="priority" x="180.00" y="480.00" incLanes="E8D8_0 D7D8_0 C8D8_0" intLanes=":D8_0_0 :D8_6_0 :D8_2_0 :D8_3_0 :D8_4_0 :D8_5_0" shape="187.20,483.20 187.20,476.80 184.98,476.36 184.20,475.80 183.64,475.02 183.31,474.02 183.20,472.80 176.80,472.80 176.36,475.02 175.80,475.80 175.02,476.36 174.02,476.69 172.80,476.80 172.80,483.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="E0" type="priority" x="240.00" y="0.00" incLanes="E1E0_0 F0E0_0 D0E0_0" intLanes=":E0_0_0 :E0_1_0 :E0_2_0 :E0_3_0 :E0_4_0 :E0_6_0" shape="236.80,7.20 243.20,7.20 243.64,4.98 244.20,4.20 244.98,3.64 245.98,3.31 247.20,3.20 247.20,-3.20 232.80,-3.20 232.80,3.20 235.02,3.64 235.80,4.20 236.36,4.98 236.69,5.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="E1" type="priority" x="240.00" y="60.00" incLanes="E2E1_0 F1E1_0 E0E1_0 D1E1_0" intLanes=":E1_0_0 :E1_1_0 :E1_12_0 :E1_3_0 :E1_4_0 :E1_5_0 :E1_6_0 :E1_7_0 :E1_13_0 :E1_9_0 :E1_10_0 :E1_11_0" shape="236.80,67.20 243.20,67.20 243.64,64.98 244.20,64.20 244.98,63.64 245.98,63.31 247.20,63.20 247.20,56.80 244.98,56.36 244.20,55.80 243.64,55.02 243.31,54.02 243.20,52.80 236.80,52.80 236.36,55.02 235.80,55.80 235.02,56.36 234.02,56.69 232.80,56.80 232.80,63.20 235.02,63.64 235.80,64.20 236.36,64.98 236.69,65.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="E2" type="priority" x="240.00" y="120.00" incLanes="E3E2_0 F2E2_0 E1E2_0 D2E2_0" intLanes=":E2_0_0 :E2_1_0 :E2_12_0 :E2_3_0 :E2_4_0 :E2_5_0 :E2_6_0 :E2_7_0 :E2_13_0 :E2_9_0 :E2_10_0 :E2_11_0" shape="236.80,127.20 243.20,127.20 243.64,124.98 244.20,124.20 244.98,123.64 245.98,123.31 247.20,123.20 247.20,116.80 244.98,116.36 244.20,115.80 243.64,115.02 243.31,114.02 243.20,112.80 236.80,112.80 236.36,115.02 235.80,115.80 235.02,116.36 234.02,116.69 232.80,116.80 232.80,123.20 235.02,123.64 235.80,124.20 236.36,124.98 236.69,125.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="E3" type="priority" x="240.00" y="180.00" incLanes="E4E3_0 F3E3_0 E2E3_0 D3E3_0" intLanes=":E3_0_0 :E3_1_0 :E3_12_0 :E3_3_0 :E3_4_0 :E3_5_0 :E3_6_0 :E3_7_0 :E3_13_0 :E3_9_0 :E3_10_0 :E3_11_0" shape="236.80,187.20 243.20,187.20 243.64,184.98 244.20,184.20 244.98,183.64 245.98,183.31 247.20,183.20 247.20,176.80 244.98,176.36 244.20,175.80 243.64,175.02 243.31,174.02 243.20,172.80 236.80,172.80 236.36,175.02 235.80,175.80 235.02,176.36 234.02,176.69 232.80,176.80 232.80,183.20 235.02,183.64 235.80,184.20 236.36,184.98 236.69,185.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="E4" type="priority" x="240.00" y="240.00" incLanes="E5E4_0 F4E4_0 E3E4_0 D4E4_0" intLanes=":E4_0_0 :E4_1_0 :E4_12_0 :E4_3_0 :E4_4_0 :E4_5_0 :E4_6_0 :E4_7_0 :E4_13_0 :E4_9_0 :E4_10_0 :E4_11_0" shape="236.80,247.20 243.20,247.20 243.64,244.98 244.20,244.20 244.98,243.64 245.98,243.31 247.20,243.20 247.20,236.80 244.98,236.36 244.20,235.80 243.64,235.02 243.31,234.02 243.20,232.80 236.80,232.80 236.36,235.02 235.80,235.80 235.02,236.36 234.02,236.69 232.80,236.80 232.80,243.20 235.02,243.64 235.80,244.20 236.36,244.98 236.69,245.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="E5" type="priority" x="240.00" y="300.00" incLanes="E6E5_0 F5E5_0 E4E5_0 D5E5_0" intLanes=":E5_0_0 :E5_1_0 :E5_12_0 :E5_3_0 :E5_4_0 :E5_5_0 :E5_6_0 :E5_7_0 :E5_13_0 :E5_9_0 :E5_10_0 :E5_11_0" shape="236.80,307.20 243.20,307.20 243.64,304.98 244.20,304.20 244.98,303.64 245.98,303.31 247.20,303.20 247.20,296.80 244.98,296.36 244.20,295.80 243.64,295.02 243.31,294.02 243.20,292.80 236.80,292.80 236.36,295.02 235.80,295.80 235.02,296.36 234.02,296.69 232.80,296.80 232.80,303.20 235.02,303.64 235.80,304.20 236.36,304.98 236.69,305.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="E6" type="priority" x="240.00" y="360.00" incLanes="E7E6_0 F6E6_0 E5E6_0 D6E6_0" intLanes=":E6_0_0 :E6_1_0 :E6_12_0 :E6_3_0 :E6_4_0 :E6_5_0 :E6_6_0 :E6_7_0 :E6_13_0 :E6_9_0 :E6_10_0 :E6_11_0" shape="236.80,367.20 243.20,367.20 243.64,364.98 244.20,364.20 244.98,363.64 245.98,363.31 247.20,363.20 247.20,356.80 244.98,356.36 244.20,355.80 243.64,355.02 243.31,354.02 243.20,352.80 236.80,352.80 236.36,355.02 235.80,355.80 235.02,356.36 234.02,356.69 232.80,356.80 232.80,363.20 235.02,363.64 235.80,364.20 236.36,364.98 236.69,365.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="E7" type="priority" x="240.00" y="420.00" incLanes="E8E7_0 F7E7_0 E6E7_0 D7E7_0" intLanes=":E7_0_0 :E7_1_0 :E7_12_0 :E7_3_0 :E7_4_0 :E7_5_0 :E7_6_0 :E7_7_0 :E7_13_0 :E7_9_0 :E7_10_0 :E7_11_0" shape="236.80,427.20 243.20,427.20 243.64,424.98 244.20,424.20 244.98,423.64 245.98,423.31 247.20,423.20 247.20,416.80 244.98,416.36 244.20,415.80 243.64,415.02 243.31,414.02 243.20,412.80 236.80,412.80 236.36,415.02 235.80,415.80 235.02,416.36 234.02,416.69 232.80,416.80 232.80,423.20 235.02,423.64 235.80,424.20 236.36,424.98 236.69,425.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="E8" type="priority" x="240.00" y="480.00" incLanes="F8E8_0 E7E8_0 D8E8_0" intLanes=":E8_0_0 :E8_6_0 :E8_2_0 :E8_3_0 :E8_4_0 :E8_5_0" shape="247.20,483.20 247.20,476.80 244.98,476.36 244.20,475.80 243.64,475.02 243.31,474.02 243.20,472.80 236.80,472.80 236.36,475.02 235.80,475.80 235.02,476.36 234.02,476.69 232.80,476.80 232.80,483.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="F0" type="priority" x="300.00" y="0.00" incLanes="F1F0_0 G0F0_0 E0F0_0" intLanes=":F0_0_0 :F0_1_0 :F0_2_0 :F0_3_0 :F0_4_0 :F0_6_0" shape="296.80,7.20 303.20,7.20 303.64,4.98 304.20,4.20 304.98,3.64 305.98,3.31 307.20,3.20 307.20,-3.20 292.80,-3.20 292.80,3.20 295.02,3.64 295.80,4.20 296.36,4.98 296.69,5.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="F1" type="priority" x="300.00" y="60.00" incLanes="F2F1_0 G1F1_0 F0F1_0 E1F1_0" intLanes=":F1_0_0 :F1_1_0 :F1_12_0 :F1_3_0 :F1_4_0 :F1_5_0 :F1_6_0 :F1_7_0 :F1_13_0 :F1_9_0 :F1_10_0 :F1_11_0" shape="296.80,67.20 303.20,67.20 303.64,64.98 304.20,64.20 304.98,63.64 305.98,63.31 307.20,63.20 307.20,56.80 304.98,56.36 304.20,55.80 303.64,55.02 303.31,54.02 303.20,52.80 296.80,52.80 296.36,55.02 295.80,55.80 295.02,56.36 294.02,56.69 292.80,56.80 292.80,63.20 295.02,63.64 295.80,64.20 296.36,64.98 296.69,65.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="F2" type="priority" x="300.00" y="120.00" incLanes="F3F2_0 G2F2_0 F1F2_0 E2F2_0" intLanes=":F2_0_0 :F2_1_0 :F2_12_0 :F2_3_0 :F2_4_0 :F2_5_0 :F2_6_0 :F2_7_0 :F2_13_0 :F2_9_0 :F2_10_0 :F2_11_0" shape="296.80,127.20 303.20,127.20 303.64,124.98 304.20,124.20 304.98,123.64 305.98,123.31 307.20,123.20 307.20,116.80 304.98,116.36 304.20,115.80 303.64,115.02 303.31,114.02 303.20,112.80 296.80,112.80 296.36,115.02 295.80,115.80 295.02,116.36 294.02,116.69 292.80,116.80 292.80,123.20 295.02,123.64 295.80,124.20 296.36,124.98 296.69,125.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="F3" type="priority" x="300.00" y="180.00" incLanes="F4F3_0 G3F3_0 F2F3_0 E3F3_0" intLanes=":F3_0_0 :F3_1_0 :F3_12_0 :F3_3_0 :F3_4_0 :F3_5_0 :F3_6_0 :F3_7_0 :F3_13_0 :F3_9_0 :F3_10_0 :F3_11_0" shape="296.80,187.20 303.20,187.20 303.64,184.98 304.20,184.20 304.98,183.64 305.98,183.31 307.20,183.20 307.20,176.80 304.98,176.36 304.20,175.80 303.64,175.02 303.31,174.02 303.20,172.80 296.80,172.80 296.36,175.02 295.80,175.80 295.02,176.36 294.02,176.69 292.80,176.80 292.80,183.20 295.02,183.64 295.80,184.20 296.36,184.98 296.69,185.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="F4" type="priority" x="300.00" y="240.00" incLanes="F5F4_0 G4F4_0 F3F4_0 E4F4_0" intLanes=":F4_0_0 :F4_1_0 :F4_12_0 :F4_3_0 :F4_4_0 :F4_5_0 :F4_6_0 :F4_7_0 :F4_13_0 :F4_9_0 :F4_10_0 :F4_11_0" shape="296.80,247.20 303.20,247.20 303.64,244.98 304.20,244.20 304.98,243.64 305.98,243.31 307.20,243.20 307.20,236.80 304.98,236.36 304.20,235.80 303.64,235.02 303.31,234.02 303.20,232.80 296.80,232.80 296.36,235.02 295.80,235.80 295.02,236.36 294.02,236.69 292.80,236.80 292.80,243.20 295.02,243.64 295.80,244.20 296.36,244.98 296.69,245.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="F5" type="priority" x="300.00" y="300.00" incLanes="F6F5_0 G5F5_0 F4F5_0 E5F5_0" intLanes=":F5_0_0 :F5_1_0 :F5_12_0 :F5_3_0 :F5_4_0 :F5_5_0 :F5_6_0 :F5_7_0 :F5_13_0 :F5_9_0 :F5_10_0 :F5_11_0" shape="296.80,307.20 303.20,307.20 303.64,304.98 304.20,304.20 304.98,303.64 305.98,303.31 307.20,303.20 307.20,296.80 304.98,296.36 304.20,295.80 303.64,295.02 303.31,294.02 303.20,292.80 296.80,292.80 296.36,295.02 295.80,295.80 295.02,296.36 294.02,296.69 292.80,296.80 292.80,303.20 295.02,303.64 295.80,304.20 296.36,304.98 296.69,305.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="F6" type="priority" x="300.00" y="360.00" incLanes="F7F6_0 G6F6_0 F5F6_0 E6F6_0" intLanes=":F6_0_0 :F6_1_0 :F6_12_0 :F6_3_0 :F6_4_0 :F6_5_0 :F6_6_0 :F6_7_0 :F6_13_0 :F6_9_0 :F6_10_0 :F6_11_0" shape="296.80,367.20 303.20,367.20 303.64,364.98 304.20,364.20 304.98,363.64 305.98,363.31 307.20,363.20 307.20,356.80 304.98,356.36 304.20,355.80 303.64,355.02 303.31,354.02 303.20,352.80 296.80,352.80 296.36,355.02 295.80,355.80 295.02,356.36 294.02,356.69 292.80,356.80 292.80,363.20 295.02,363.64 295.80,364.20 296.36,364.98 296.69,365.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="F7" type="priority" x="300.00" y="420.00" incLanes="F8F7_0 G7F7_0 F6F7_0 E7F7_0" intLanes=":F7_0_0 :F7_1_0 :F7_12_0 :F7_3_0 :F7_4_0 :F7_5_0 :F7_6_0 :F7_7_0 :F7_13_0 :F7_9_0 :F7_10_0 :F7_11_0" shape="296.80,427.20 303.20,427.20 303.64,424.98 304.20,424.20 304.98,423.64 305.98,423.31 307.20,423.20 307.20,416.80 304.98,416.36 304.20,415.80 303.64,415.02 303.31,414.02 303.20,412.80 296.80,412.80 296.36,415.02 295.80,415.80 295.02,416.36 294.02,416.69 292.80,416.80 292.80,423.20 295.02,423.64 295.80,424.20 296.36,424.98 296.69,425.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="F8" type="priority" x="300.00" y="480.00" incLanes="G8F8_0 F7F8_0 E8F8_0" intLanes=":F8_0_0 :F8_6_0 :F8_2_0 :F8_3_0 :F8_4_0 :F8_5_0" shape="307.20,483.20 307.20,476.80 304.98,476.36 304.20,475.80 303.64,475.02 303.31,474.02 303.20,472.80 296.80,472.80 296.36,475.02 295.80,475.80 295.02,476.36 294.02,476.69 292.80,476.80 292.80,483.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="G0" type="priority" x="360.00" y="0.00" incLanes="G1G0_0 H0G0_0 F0G0_0" intLanes=":G0_0_0 :G0_1_0 :G0_2_0 :G0_3_0 :G0_4_0 :G0_6_0" shape="356.80,7.20 363.20,7.20 363.64,4.98 364.20,4.20 364.98,3.64 365.98,3.31 367.20,3.20 367.20,-3.20 352.80,-3.20 352.80,3.20 355.02,3.64 355.80,4.20 356.36,4.98 356.69,5.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="G1" type="priority" x="360.00" y="60.00" incLanes="G2G1_0 H1G1_0 G0G1_0 F1G1_0" intLanes=":G1_0_0 :G1_1_0 :G1_12_0 :G1_3_0 :G1_4_0 :G1_5_0 :G1_6_0 :G1_7_0 :G1_13_0 :G1_9_0 :G1_10_0 :G1_11_0" shape="356.80,67.20 363.20,67.20 363.64,64.98 364.20,64.20 364.98,63.64 365.98,63.31 367.20,63.20 367.20,56.80 364.98,56.36 364.20,55.80 363.64,55.02 363.31,54.02 363.20,52.80 356.80,52.80 356.36,55.02 355.80,55.80 355.02,56.36 354.02,56.69 352.80,56.80 352.80,63.20 355.02,63.64 355.80,64.20 356.36,64.98 356.69,65.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="G2" type="priority" x="360.00" y="120.00" incLanes="G3G2_0 H2G2_0 G1G2_0 F2G2_0" intLanes=":G2_0_0 :G2_1_0 :G2_12_0 :G2_3_0 :G2_4_0 :G2_5_0 :G2_6_0 :G2_7_0 :G2_13_0 :G2_9_0 :G2_10_0 :G2_11_0" shape="356.80,127.20 363.20,127.20 363.64,124.98 364.20,124.20 364.98,123.64 365.98,123.31 367.20,123.20 367.20,116.80 364.98,116.36 364.20,115.80 363.64,115.02 363.31,114.02 363.20,112.80 356.80,112.80 356.36,115.02 355.80,115.80 355.02,116.36 354.02,116.69 352.80,116.80 352.80,123.20 355.02,123.64 355.80,124.20 356.36,124.98 356.69,125.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="G3" type="priority" x="360.00" y="180.00" incLanes="G4G3_0 H3G3_0 G2G3_0 F3G3_0" intLanes=":G3_0_0 :G3_1_0 :G3_12_0 :G3_3_0 :G3_4_0 :G3_5_0 :G3_6_0 :G3_7_0 :G3_13_0 :G3_9_0 :G3_10_0 :G3_11_0" shape="356.80,187.20 363.20,187.20 363.64,184.98 364.20,184.20 364.98,183.64 365.98,183.31 367.20,183.20 367.20,176.80 364.98,176.36 364.20,175.80 363.64,175.02 363.31,174.02 363.20,172.80 356.80,172.80 356.36,175.02 355.80,175.80 355.02,176.36 354.02,176.69 352.80,176.80 352.80,183.20 355.02,183.64 355.80,184.20 356.36,184.98 356.69,185.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="G4" type="priority" x="360.00" y="240.00" incLanes="G5G4_0 H4G4_0 G3G4_0 F4G4_0" intLanes=":G4_0_0 :G4_1_0 :G4_12_0 :G4_3_0 :G4_4_0 :G4_5_0 :G4_6_0 :G4_7_0 :G4_13_0 :G4_9_0 :G4_10_0 :G4_11_0" shape="356.80,247.20 363.20,247.20 363.64,244.98 364.20,244.20 364.98,243.64 365.98,243.31 367.20,243.20 367.20,236.80 364.98,236.36 364.20,235.80 363.64,235.02 363.31,234.02 363.20,232.80 356.80,232.80 356.36,235.02 355.80,235.80 355.02,236.36 354.02,236.69 352.80,236.80 352.80,243.20 355.02,243.64 355.80,244.20 356.36,244.98 356.69,245.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="G5" type="priority" x="360.00" y="300.00" incLanes="G6G5_0 H5G5_0 G4G5_0 F5G5_0" intLanes=":G5_0_0 :G5_1_0 :G5_12_0 :G5_3_0 :G5_4_0 :G5_5_0 :G5_6_0 :G5_7_0 :G5_13_0 :G5_9_0 :G5_10_0 :G5_11_0" shape="356.80,307.20 363.20,307.20 363.64,304.98 364.20,304.20 364.98,303.64 365.98,303.31 367.20,303.20 367.20,296.80 364.98,296.36 364.20,295.80 363.64,295.02 363.31,294.02 363.20,292.80 356.80,292.80 356.36,295.02 355.80,295.80 355.02,296.36 354.02,296.69 352.80,296.80 352.80,303.20 355.02,303.64 355.80,304.20 356.36,304.98 356.69,305.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="G6" type="priority" x="360.00" y="360.00" incLanes="G7G6_0 H6G6_0 G5G6_0 F6G6_0" intLanes=":G6_0_0 :G6_1_0 :G6_12_0 :G6_3_0 :G6_4_0 :G6_5_0 :G6_6_0 :G6_7_0 :G6_13_0 :G6_9_0 :G6_10_0 :G6_11_0" shape="356.80,367.20 363.20,367.20 363.64,364.98 364.20,364.20 364.98,363.64 365.98,363.31 367.20,363.20 367.20,356.80 364.98,356.36 364.20,355.80 363.64,355.02 363.31,354.02 363.20,352.80 356.80,352.80 356.36,355.02 355.80,355.80 355.02,356.36 354.02,356.69 352.80,356.80 352.80,363.20 355.02,363.64 355.80,364.20 356.36,364.98 356.69,365.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="G7" type="priority" x="360.00" y="420.00" incLanes="G8G7_0 H7G7_0 G6G7_0 F7G7_0" intLanes=":G7_0_0 :G7_1_0 :G7_12_0 :G7_3_0 :G7_4_0 :G7_5_0 :G7_6_0 :G7_7_0 :G7_13_0 :G7_9_0 :G7_10_0 :G7_11_0" shape="356.80,427.20 363.20,427.20 363.64,424.98 364.20,424.20 364.98,423.64 365.98,423.31 367.20,423.20 367.20,416.80 364.98,416.36 364.20,415.80 363.64,415.02 363.31,414.02 363.20,412.80 356.80,412.80 356.36,415.02 355.80,415.80 355.02,416.36 354.02,416.69 352.80,416.80 352.80,423.20 355.02,423.64 355.80,424.20 356.36,424.98 356.69,425.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="G8" type="priority" x="360.00" y="480.00" incLanes="H8G8_0 G7G8_0 F8G8_0" intLanes=":G8_0_0 :G8_6_0 :G8_2_0 :G8_3_0 :G8_4_0 :G8_5_0" shape="367.20,483.20 367.20,476.80 364.98,476.36 364.20,475.80 363.64,475.02 363.31,474.02 363.20,472.80 356.80,472.80 356.36,475.02 355.80,475.80 355.02,476.36 354.02,476.69 352.80,476.80 352.80,483.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="H0" type="priority" x="420.00" y="0.00" incLanes="H1H0_0 I0H0_0 G0H0_0" intLanes=":H0_0_0 :H0_1_0 :H0_2_0 :H0_3_0 :H0_4_0 :H0_6_0" shape="416.80,7.20 423.20,7.20 423.64,4.98 424.20,4.20 424.98,3.64 425.98,3.31 427.20,3.20 427.20,-3.20 412.80,-3.20 412.80,3.20 415.02,3.64 415.80,4.20 416.36,4.98 416.69,5.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="H1" type="priority" x="420.00" y="60.00" incLanes="H2H1_0 I1H1_0 H0H1_0 G1H1_0" intLanes=":H1_0_0 :H1_1_0 :H1_12_0 :H1_3_0 :H1_4_0 :H1_5_0 :H1_6_0 :H1_7_0 :H1_13_0 :H1_9_0 :H1_10_0 :H1_11_0" shape="416.80,67.20 423.20,67.20 423.64,64.98 424.20,64.20 424.98,63.64 425.98,63.31 427.20,63.20 427.20,56.80 424.98,56.36 424.20,55.80 423.64,55.02 423.31,54.02 423.20,52.80 416.80,52.80 416.36,55.02 415.80,55.80 415.02,56.36 414.02,56.69 412.80,56.80 412.80,63.20 415.02,63.64 415.80,64.20 416.36,64.98 416.69,65.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="H2" type="priority" x="420.00" y="120.00" incLanes="H3H2_0 I2H2_0 H1H2_0 G2H2_0" intLanes=":H2_0_0 :H2_1_0 :H2_12_0 :H2_3_0 :H2_4_0 :H2_5_0 :H2_6_0 :H2_7_0 :H2_13_0 :H2_9_0 :H2_10_0 :H2_11_0" shape="416.80,127.20 423.20,127.20 423.64,124.98 424.20,124.20 424.98,123.64 425.98,123.31 427.20,123.20 427.20,116.80 424.98,116.36 424.20,115.80 423.64,115.02 423.31,114.02 423.20,112.80 416.80,112.80 416.36,115.02 415.80,115.80 415.02,116.36 414.02,116.69 412.80,116.80 412.80,123.20 415.02,123.64 415.80,124.20 416.36,124.98 416.69,125.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="H3" type="priority" x="420.00" y="180.00" incLanes="H4H3_0 I3H3_0 H2H3_0 G3H3_0" intLanes=":H3_0_0 :H3_1_0 :H3_12_0 :H3_3_0 :H3_4_0 :H3_5_0 :H3_6_0 :H3_7_0 :H3_13_0 :H3_9_0 :H3_10_0 :H3_11_0" shape="416.80,187.20 423.20,187.20 423.64,184.98 424.20,184.20 424.98,183.64 425.98,183.31 427.20,183.20 427.20,176.80 424.98,176.36 424.20,175.80 423.64,175.02 423.31,174.02 423.20,172.80 416.80,172.80 416.36,175.02 415.80,175.80 415.02,176.36 414.02,176.69 412.80,176.80 412.80,183.20 415.02,183.64 415.80,184.20 416.36,184.98 416.69,185.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="H4" type="priority" x="420.00" y="240.00" incLanes="H5H4_0 I4H4_0 H3H4_0 G4H4_0" intLanes=":H4_0_0 :H4_1_0 :H4_12_0 :H4_3_0 :H4_4_0 :H4_5_0 :H4_6_0 :H4_7_0 :H4_13_0 :H4_9_0 :H4_10_0 :H4_11_0" shape="416.80,247.20 423.20,247.20 423.64,244.98 424.20,244.20 424.98,243.64 425.98,243.31 427.20,243.20 427.20,236.80 424.98,236.36 424.20,235.80 423.64,235.02 423.31,234.02 423.20,232.80 416.80,232.80 416.36,235.02 415.80,235.80 415.02,236.36 414.02,236.69 412.80,236.80 412.80,243.20 415.02,243.64 415.80,244.20 416.36,244.98 416.69,245.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="H5" type="priority" x="420.00" y="300.00" incLanes="H6H5_0 I5H5_0 H4H5_0 G5H5_0" intLanes=":H5_0_0 :H5_1_0 :H5_12_0 :H5_3_0 :H5_4_0 :H5_5_0 :H5_6_0 :H5_7_0 :H5_13_0 :H5_9_0 :H5_10_0 :H5_11_0" shape="416.80,307.20 423.20,307.20 423.64,304.98 424.20,304.20 424.98,303.64 425.98,303.31 427.20,303.20 427.20,296.80 424.98,296.36 424.20,295.80 423.64,295.02 423.31,294.02 423.20,292.80 416.80,292.80 416.36,295.02 415.80,295.80 415.02,296.36 414.02,296.69 412.80,296.80 412.80,303.20 415.02,303.64 415.80,304.20 416.36,304.98 416.69,305.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="H6" type="priority" x="420.00" y="360.00" incLanes="H7H6_0 I6H6_0 H5H6_0 G6H6_0" intLanes=":H6_0_0 :H6_1_0 :H6_12_0 :H6_3_0 :H6_4_0 :H6_5_0 :H6_6_0 :H6_7_0 :H6_13_0 :H6_9_0 :H6_10_0 :H6_11_0" shape="416.80,367.20 423.20,367.20 423.64,364.98 424.20,364.20 424.98,363.64 425.98,363.31 427.20,363.20 427.20,356.80 424.98,356.36 424.20,355.80 423.64,355.02 423.31,354.02 423.20,352.80 416.80,352.80 416.36,355.02 415.80,355.80 415.02,356.36 414.02,356.69 412.80,356.80 412.80,363.20 415.02,363.64 415.80,364.20 416.36,364.98 416.69,365.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="H7" type="priority" x="420.00" y="420.00" incLanes="H8H7_0 I7H7_0 H6H7_0 G7H7_0" intLanes=":H7_0_0 :H7_1_0 :H7_12_0 :H7_3_0 :H7_4_0 :H7_5_0 :H7_6_0 :H7_7_0 :H7_13_0 :H7_9_0 :H7_10_0 :H7_11_0" shape="416.80,427.20 423.20,427.20 423.64,424.98 424.20,424.20 424.98,423.64 425.98,423.31 427.20,423.20 427.20,416.80 424.98,416.36 424.20,415.80 423.64,415.02 423.31,414.02 423.20,412.80 416.80,412.80 416.36,415.02 415.80,415.80 415.02,416.36 414.02,416.69 412.80,416.80 412.80,423.20 415.02,423.64 415.80,424.20 416.36,424.98 416.69,425.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="H8" type="priority" x="420.00" y="480.00" incLanes="I8H8_0 H7H8_0 G8H8_0" intLanes=":H8_0_0 :H8_6_0 :H8_2_0 :H8_3_0 :H8_4_0 :H8_5_0" shape="427.20,483.20 427.20,476.80 424.98,476.36 424.20,475.80 423.64,475.02 423.31,474.02 423.20,472.80 416.80,472.80 416.36,475.02 415.80,475.80 415.02,476.36 414.02,476.69 412.80,476.80 412.80,483.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="I0" type="priority" x="480.00" y="0.00" incLanes="I1I0_0 H0I0_0" intLanes=":I0_0_0 :I0_1_0" shape="476.80,3.20 483.20,3.20 482.49,-0.36 481.60,-1.60 480.36,-2.49 478.76,-3.02 476.80,-3.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I1" type="priority" x="480.00" y="60.00" incLanes="I2I1_0 I0I1_0 H1I1_0" intLanes=":I1_0_0 :I1_1_0 :I1_2_0 :I1_6_0 :I1_4_0 :I1_5_0" shape="476.80,67.20 483.20,67.20 483.20,52.80 476.80,52.80 476.36,55.02 475.80,55.80 475.02,56.36 474.02,56.69 472.80,56.80 472.80,63.20 475.02,63.64 475.80,64.20 476.36,64.98 476.69,65.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="I2" type="priority" x="480.00" y="120.00" incLanes="I3I2_0 I1I2_0 H2I2_0" intLanes=":I2_0_0 :I2_1_0 :I2_2_0 :I2_6_0 :I2_4_0 :I2_5_0" shape="476.80,127.20 483.20,127.20 483.20,112.80 476.80,112.80 476.36,115.02 475.80,115.80 475.02,116.36 474.02,116.69 472.80,116.80 472.80,123.20 475.02,123.64 475.80,124.20 476.36,124.98 476.69,125.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="I3" type="priority" x="480.00" y="180.00" incLanes="I4I3_0 I2I3_0 H3I3_0" intLanes=":I3_0_0 :I3_1_0 :I3_2_0 :I3_6_0 :I3_4_0 :I3_5_0" shape="476.80,187.20 483.20,187.20 483.20,172.80 476.80,172.80 476.36,175.02 475.80,175.80 475.02,176.36 474.02,176.69 472.80,176.80 472.80,183.20 475.02,183.64 475.80,184.20 476.36,184.98 476.69,185.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="I4" type="priority" x="480.00" y="240.00" incLanes="I5I4_0 I3I4_0 H4I4_0" intLanes=":I4_0_0 :I4_1_0 :I4_2_0 :I4_6_0 :I4_4_0 :I4_5_0" shape="476.80,247.20 483.20,247.20 483.20,232.80 476.80,232.80 476.36,235.02 475.80,235.80 475.02,236.36 474.02,236.69 472.80,236.80 472.80,243.20 475.02,243.64 475.80,244.20 476.36,244.98 476.69,245.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="I5" type="priority" x="480.00" y="300.00" incLanes="I6I5_0 I4I5_0 H5I5_0" intLanes=":I5_0_0 :I5_1_0 :I5_2_0 :I5_6_0 :I5_4_0 :I5_5_0" shape="476.80,307.20 483.20,307.20 483.20,292.80 476.80,292.80 476.36,295.02 475.80,295.80 475.02,296.36 474.02,296.69 472.80,296.80 472.80,303.20 475.02,303.64 475.80,304.20 476.36,304.98 476.69,305.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="I6" type="priority" x="480.00" y="360.00" incLanes="I7I6_0 I5I6_0 H6I6_0" intLanes=":I6_0_0 :I6_1_0 :I6_2_0 :I6_6_0 :I6_4_0 :I6_5_0" shape="476.80,367.20 483.20,367.20 483.20,352.80 476.80,352.80 476.36,355.02 475.80,355.80 475.02,356.36 474.02,356.69 472.80,356.80 472.80,363.20 475.02,363.64 475.80,364.20 476.36,364.98 476.69,365.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="I7" type="priority" x="480.00" y="420.00" incLanes="I8I7_0 I6I7_0 H7I7_0" intLanes=":I7_0_0 :I7_1_0 :I7_2_0 :I7_6_0 :I7_4_0 :I7_5_0" shape="476.80,427.20 483.20,427.20 483.20,412.80 476.80,412.80 476.36,415.02 475.80,415.80 475.02,416.36 474.02,416.69 472.80,416.80 472.80,423.20 475.02,423.64 475.80,424.20 476.36,424.98 476.69,425.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="I8" type="priority" x="480.00" y="480.00" incLanes="I7I8_0 H8I8_0" intLanes=":I8_0_0 :I8_1_0" shape="483.20,476.80 476.80,476.80 476.80,483.20 480.36,482.49 481.60,481.60 482.49,480.36 483.02,478.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":A1_6_0" type="internal" x="-0.96" y="63.20" incLanes=":A1_1_0 A0A1_0" intLanes=":A1_3_0 :A1_4_0 :A1_5_0"/>
    <junction id=":A2_6_0" type="internal" x="-0.96" y="123.20" incLanes=":A2_1_0 A1A2_0" intLanes=":A2_3_0 :A2_4_0 :A2_5_0"/>
    <junction id=":A3_6_0" type="internal" x="-0.96" y="183.20" incLanes=":A3_1_0 A2A3_0" intLanes=":A3_3_0 :A3_4_0 :A3_5_0"/>
    <junction id=":A4_6_0" type="internal" x="-0.96" y="243.20" incLanes=":A4_1_0 A3A4_0" intLanes=":A4_3_0 :A4_4_0 :A4_5_0"/>
    <junction id=":A5_6_0" type="internal" x="-0.96" y="303.20" incLanes=":A5_1_0 A4A5_0" intLanes=":A5_3_0 :A5_4_0 :A5_5_0"/>
    <junction id=":A6_6_0" type="internal" x="-0.96" y="363.20" incLanes=":A6_1_0 A5A6_0" intLanes=":A6_3_0 :A6_4_0 :A6_5_0"/>
    <junction id=":A7_6_0" type="internal" x="-0.96" y="423.20" incLanes=":A7_1_0 A6A7_0" intLanes=":A7_3_0 :A7_4_0 :A7_5_0"/>
    <junction id=":B0_6_0" type="internal" x="56.80" y="-0.96" incLanes=":B0_5_0 C0B0_0" intLanes=":B0_1_0 :B0_2_0 :B0_3_0"/>
    <junction id=":B1_12_0" type="internal" x="59.04" y="63.20" incLanes=":B1_2_0 B0B1_0" intLanes=":B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B1_13_0" type="internal" x="60.96" y="56.80" incLanes=":B1_8_0 B2B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B2_12_0" type="internal" x="59.04" y="123.20" incLanes=":B2_2_0 B1B2_0" intLanes=":B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B2_13_0" type="internal" x="60.96" y="116.80" incLanes=":B2_8_0 B3B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_4_0 :B2_5_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B3_12_0" type="internal" x="59.04" y="183.20" incLanes=":B3_2_0 B2B3_0" intLanes=":B3_4_0 :B3_5_0 :B3_6_0 :B3_7_0 :B3_10_0 :B3_11_0"/>
    <junction id=":B3_13_0" type="internal" x="60.96" y="176.80" incLanes=":B3_8_0 B4B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_4_0 :B3_5_0 :B3_10_0 :B3_11_0"/>
    <junction id=":B4_12_0" type="internal" x="59.04" y="243.20" incLanes=":B4_2_0 B3B4_0" intLanes=":B4_4_0 :B4_5_0 :B4_6_0 :B4_7_0 :B4_10_0 :B4_11_0"/>
    <junction id=":B4_13_0" type="internal" x="60.96" y="236.80" incLanes=":B4_8_0 B5B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_4_0 :B4_5_0 :B4_10_0 :B4_11_0"/>
    <junction id=":B5_12_0" type="internal" x="59.04" y="303.20" incLanes=":B5_2_0 B4B5_0" intLanes=":B5_4_0 :B5_5_0 :B5_6_0 :B5_7_0 :B5_10_0 :B5_11_0"/>
    <junction id=":B5_13_0" type="internal" x="60.96" y="296.80" incLanes=":B5_8_0 B6B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_4_0 :B5_5_0 :B5_10_0 :B5_11_0"/>
    <junction id=":B6_12_0" type="internal" x="59.04" y="363.20" incLanes=":B6_2_0 B5B6_0" intLanes=":B6_4_0 :B6_5_0 :B6_6_0 :B6_7_0 :B6_10_0 :B6_11_0"/>
    <junction id=":B6_13_0" type="internal" x="60.96" y="356.80" incLanes=":B6_8_0 B7B6_0" intLanes=":B6_0_0 :B6_1_0 :B6_4_0 :B6_5_0 :B6_10_0 :B6_11_0"/>
    <junction id=":B7_12_0" type="internal" x="59.04" y="423.20" incLanes=":B7_2_0 B6B7_0" intLanes=":B7_4_0 :B7_5_0 :B7_6_0 :B7_7_0 :B7_10_0 :B7_11_0"/>
    <junction id=":B7_13_0" type="internal" x="60.96" y="416.80" incLanes=":B7_8_0 B8B7_0" intLanes=":B7_0_0 :B7_1_0 :B7_4_0 :B7_5_0 :B7_10_0 :B7_11_0"/>
    <junction id=":B8_6_0" type="internal" x="63.20" y="480.96" incLanes=":B8_1_0 A8B8_0" intLanes=":B8_3_0 :B8_4_0 :B8_5_0"/>
    <junction id=":C0_6_0" type="internal" x="116.80" y="-0.96" incLanes=":C0_5_0 D0C0_0" intLanes=":C0_1_0 :C0_2_0 :C0_3_0"/>
    <junction id=":C1_12_0" type="internal" x="119.04" y="63.20" incLanes=":C1_2_0 C0C1_0" intLanes=":C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_10_0 :C1_11_0"/>
    <junction id=":C1_13_0" type="internal" x="120.96" y="56.80" incLanes=":C1_8_0 C2C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_4_0 :C1_5_0 :C1_10_0 :C1_11_0"/>
    <junction id=":C2_12_0" type="internal" x="119.04" y="123.20" incLanes=":C2_2_0 C1C2_0" intLanes=":C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_10_0 :C2_11_0"/>
    <junction id=":C2_13_0" type="internal" x="120.96" y="116.80" incLanes=":C2_8_0 C3C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_4_0 :C2_5_0 :C2_10_0 :C2_11_0"/>
    <junction id=":C3_12_0" type="internal" x="119.04" y="183.20" incLanes=":C3_2_0 C2C3_0" intLanes=":C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_10_0 :C3_11_0"/>
    <junction id=":C3_13_0" type="internal" x="120.96" y="176.80" incLanes=":C3_8_0 C4C3_0" intLanes=":C3_0_0 :C3_1_0 :C3_4_0 :C3_5_0 :C3_10_0 :C3_11_0"/>
    <junction id=":C4_12_0" type="internal" x="119.04" y="243.20" incLanes=":C4_2_0 C3C4_0" intLanes=":C4_4_0 :C4_5_0 :C4_6_0 :C4_7_0 :C4_10_0 :C4_11_0"/>
    <junction id=":C4_13_0" type="internal" x="120.96" y="236.80" incLanes=":C4_8_0 C5C4_0" intLanes=":C4_0_0 :C4_1_0 :C4_4_0 :C4_5_0 :C4_10_0 :C4_11_0"/>
    <junction id=":C5_12_0" type="internal" x="119.04" y="303.20" incLanes=":C5_2_0 C4C5_0" intLanes=":C5_4_0 :C5_5_0 :C5_6_0 :C5_7_0 :C5_10_0 :C5_11_0"/>
    <junction id=":C5_13_0" type="internal" x="120.96" y="296.80" incLanes=":C5_8_0 C6C5_0" intLanes=":C5_0_0 :C5_1_0 :C5_4_0 :C5_5_0 :C5_10_0 :C5_11_0"/>
    <junction id=":C6_12_0" type="internal" x="119.04" y="363.20" incLanes=":C6_2_0 C5C6_0" intLanes=":C6_4_0 :C6_5_0 :C6_6_0 :C6_7_0 :C6_10_0 :C6_11_0"/>
    <junction id=":C6_13_0" type="internal" x="120.96" y="356.80" incLanes=":C6_8_0 C7C6_0" intLanes=":C6_0_0 :C6_1_0 :C6_4_0 :C6_5_0 :C6_10_0 :C6_11_0"/>
    <junction id=":C7_12_0" type="internal" x="119.04" y="423.20" incLanes=":C7_2_0 C6C7_0" intLanes=":C7_4_0 :C7_5_0 :C7_6_0 :C7_7_0 :C7_10_0 :C7_11_0"/>
    <junction id=":C7_13_0" type="internal" x="120.96" y="416.80" incLanes=":C7_8_0 C8C7_0" intLanes=":C7_0_0 :C7_1_0 :C7_4_0 :C7_5_0 :C7_10_0 :C7_11_0"/>
    <junction id=":C8_6_0" type="internal" x="123.20" y="480.96" incLanes=":C8_1_0 B8C8_0" intLanes=":C8_3_0 :C8_4_0 :C8_5_0"/>
    <junction id=":D0_6_0" type="internal" x="176.80" y="-0.96" incLanes=":D0_5_0 E0D0_0" intLanes=":D0_1_0 :D0_2_0 :D0_3_0"/>
    <junction id=":D1_12_0" type="internal" x="179.04" y="63.20" incLanes=":D1_2_0 D0D1_0" intLanes=":D1_4_0 :D1_5_0 :D1_6_0 :D1_7_0 :D1_10_0 :D1_11_0"/>
    <junction id=":D1_13_0" type="internal" x="180.96" y="56.80" incLanes=":D1_8_0 D2D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_4_0 :D1_5_0 :D1_10_0 :D1_11_0"/>
    <junction id=":D2_12_0" type="internal" x="179.04" y="123.20" incLanes=":D2_2_0 D1D2_0" intLanes=":D2_4_0 :D2_5_0 :D2_6_0 :D2_7_0 :D2_10_0 :D2_11_0"/>
    <junction id=":D2_13_0" type="internal" x="180.96" y="116.80" incLanes=":D2_8_0 D3D2_0" intLanes=":D2_0_0 :D2_1_0 :D2_4_0 :D2_5_0 :D2_10_0 :D2_11_0"/>
    <junction id=":D3_12_0" type="internal" x="179.04" y="183.20" incLanes=":D3_2_0 D2D3_0" intLanes=":D3_4_0 :D3_5_0 :D3_6_0 :D3_7_0 :D3_10_0 :D3_11_0"/>
    <junction id=":D3_13_0" type="internal" x="180.96" y="176.80" incLanes=":D3_8_0 D4D3_0" intLanes=":D3_0_0 :D3_1_0 :D3_4_0 :D3_5_0 :D3_10_0 :D3_11_0"/>
    <junction id=":D4_12_0" type="internal" x="179.04" y="243.20" incLanes=":D4_2_0 D3D4_0" intLanes=":D4_4_0 :D4_5_0 :D4_6_0 :D4_7_0 :D4_10_0 :D4_11_0"/>
    <junction id=":D4_13_0" type="internal" x="180.96" y="236.80" incLanes=":D4_8_0 D5D4_0" intLanes=":D4_0_0 :D4_1_0 :D4_4_0 :D4_5_0 :D4_10_0 :D4_11_0"/>
    <junction id=":D5_12_0" type="internal" x="179.04" y="303.20" incLanes=":D5_2_0 D4D5_0" intLanes=":D5_4_0 :D5_5_0 :D5_6_0 :D5_7_0 :D5_10_0 :D5_11_0"/>
    <junction id=":D5_13_0" type="internal" x="180.96" y="296.80" incLanes=":D5_8_0 D6D5_0" intLanes=":D5_0_0 :D5_1_0 :D5_4_0 :D5_5_0 :D5_10_0 :D5_11_0"/>
    <junction id=":D6_12_0" type="internal" x="179.04" y="363.20" incLanes=":D6_2_0 D5D6_0" intLanes=":D6_4_0 :D6_5_0 :D6_6_0 :D6_7_0 :D6_10_0 :D6_11_0"/>
    <junction id=":D6_13_0" type="internal" x="180.96" y="356.80" incLanes=":D6_8_0 D7D6_0" intLanes=":D6_0_0 :D6_1_0 :D6_4_0 :D6_5_0 :D6_10_0 :D6_11_0"/>
    <junction id=":D7_12_0" type="internal" x="179.04" y="423.20" incLanes=":D7_2_0 D6D7_0" intLanes=":D7_4_0 :D7_5_0 :D7_6_0 :D7_7_0 :D7_10_0 :D7_11_0"/>
    <junction id=":D7_13_0" type="internal" x="180.96" y="416.80" incLanes=":D7_8_0 D8D7_0" intLanes=":D7_0_0 :D7_1_0 :D7_4_0 :D7_5_0 :D7_10_0 :D7_11_0"/>
    <junction id=":D8_6_0" type="internal" x="183.20" y="480.96" incLanes=":D8_1_0 C8D8_0" intLanes=":D8_3_0 :D8_4_0 :D8_5_0"/>
    <junction id=":E0_6_0" type="internal" x="236.80" y="-0.96" incLanes=":E0_5_0 F0E0_0" intLanes=":E0_1_0 :E0_2_0 :E0_3_0"/>
    <junction id=":E1_12_0" type="internal" x="239.04" y="63.20" incLanes=":E1_2_0 E0E1_0" intLanes=":E1_4_0 :E1_5_0 :E1_6_0 :E1_7_0 :E1_10_0 :E1_11_0"/>
    <junction id=":E1_13_0" type="internal" x="240.96" y="56.80" incLanes=":E1_8_0 E2E1_0" intLanes=":E1_0_0 :E1_1_0 :E1_4_0 :E1_5_0 :E1_10_0 :E1_11_0"/>
    <junction id=":E2_12_0" type="internal" x="239.04" y="123.20" incLanes=":E2_2_0 E1E2_0" intLanes=":E2_4_0 :E2_5_0 :E2_6_0 :E2_7_0 :E2_10_0 :E2_11_0"/>
    <junction id=":E2_13_0" type="internal" x="240.96" y="116.80" incLanes=":E2_8_0 E3E2_0" intLanes=":E2_0_0 :E2_1_0 :E2_4_0 :E2_5_0 :E2_10_0 :E2_11_0"/>
    <junction id=":E3_12_0" type="internal" x="239.04" y="183.20" incLanes=":E3_2_0 E2E3_0" intLanes=":E3_4_0 :E3_5_0 :E3_6_0 :E3_7_0 :E3_10_0 :E3_11_0"/>
    <junction id=":E3_13_0" type="internal" x="240.96" y="176.80" incLanes=":E3_8_0 E4E3_0" intLanes=":E3_0_0 :E3_1_0 :E3_4_0 :E3_5_0 :E3_10_0 :E3_11_0"/>
    <junction id=":E4_12_0" type="internal" x="239.04" y="243.20" incLanes=":E4_2_0 E3E4_0" intLanes=":E4_4_0 :E4_5_0 :E4_6_0 :E4_7_0 :E4_10_0 :E4_11_0"/>
    <junction id=":E4_13_0" type="internal" x="240.96" y="236.80" incLanes=":E4_8_0 E5E4_0" intLanes=":E4_0_0 :E4_1_0 :E4_4_0 :E4_5_0 :E4_10_0 :E4_11_0"/>
    <junction id=":E5_12_0" type="internal" x="239.04" y="303.20" incLanes=":E5_2_0 E4E5_0" intLanes=":E5_4_0 :E5_5_0 :E5_6_0 :E5_7_0 :E5_10_0 :E5_11_0"/>
    <junction id=":E5_13_0" type="internal" x="240.96" y="296.80" incLanes=":E5_8_0 E6E5_0" intLanes=":E5_0_0 :E5_1_0 :E5_4_0 :E5_5_0 :E5_10_0 :E5_11_0"/>
    <junction id=":E6_12_0" type="internal" x="239.04" y="363.20" incLanes=":E6_2_0 E5E6_0" intLanes=":E6_4_0 :E6_5_0 :E6_6_0 :E6_7_0 :E6_10_0 :E6_11_0"/>
    <junction id=":E6_13_0" type="internal" x="240.96" y="356.80" incLanes=":E6_8_0 E7E6_0" intLanes=":E6_0_0 :E6_1_0 :E6_4_0 :E6_5_0 :E6_10_0 :E6_11_0"/>
    <junction id=":E7_12_0" type="internal" x="239.04" y="423.20" incLanes=":E7_2_0 E6E7_0" intLanes=":E7_4_0 :E7_5_0 :E7_6_0 :E7_7_0 :E7_10_0 :E7_11_0"/>
    <junction id=":E7_13_0" type="internal" x="240.96" y="416.80" incLanes=":E7_8_0 E8E7_0" intLanes=":E7_0_0 :E7_1_0 :E7_4_0 :E7_5_0 :E7_10_0 :E7_11_0"/>
    <junction id=":E8_6_0" type="internal" x="243.20" y="480.96" incLanes=":E8_1_0 D8E8_0" intLanes=":E8_3_0 :E8_4_0 :E8_5_0"/>
    <junction id=":F0_6_0" type="internal" x="296.80" y="-0.96" incLanes=":F0_5_0 G0F0_0" intLanes=":F0_1_0 :F0_2_0 :F0_3_0"/>
    <junction id=":F1_12_0" type="internal" x="299.04" y="63.20" incLanes=":F1_2_0 F0F1_0" intLanes=":F1_4_0 :F1_5_0 :F1_6_0 :F1_7_0 :F1_10_0 :F1_11_0"/>
    <junction id=":F1_13_0" type="internal" x="300.96" y="56.80" incLanes=":F1_8_0 F2F1_0" intLanes=":F1_0_0 :F1_1_0 :F1_4_0 :F1_5_0 :F1_10_0 :F1_11_0"/>
    <junction id=":F2_12_0" type="internal" x="299.04" y="123.20" incLanes=":F2_2_0 F1F2_0" intLanes=":F2_4_0 :F2_5_0 :F2_6_0 :F2_7_0 :F2_10_0 :F2_11_0"/>
    <junction id=":F2_13_0" type="internal" x="300.96" y="116.80" incLanes=":F2_8_0 F3F2_0" intLanes=":F2_0_0 :F2_1_0 :F2_4_0 :F2_5_0 :F2_10_0 :F2_11_0"/>
    <junction id=":F3_12_0" type="internal" x="299.04" y="183.20" incLanes=":F3_2_0 F2F3_0" intLanes=":F3_4_0 :F3_5_0 :F3_6_0 :F3_7_0 :F3_10_0 :F3_11_0"/>
    <junction id=":F3_13_0" type="internal" x="300.96" y="176.80" incLanes=":F3_8_0 F4F3_0" intLanes=":F3_0_0 :F3_1_0 :F3_4_0 :F3_5_0 :F3_10_0 :F3_11_0"/>
    <junction id=":F4_12_0" type="internal" x="299.04" y="243.20" incLanes=":F4_2_0 F3F4_0" intLanes=":F4_4_0 :F4_5_0 :F4_6_0 :F4_7_0 :F4_10_0 :F4_11_0"/>
    <junction id=":F4_13_0" type="internal" x="300.96" y="236.80" incLanes=":F4_8_0 F5F4_0" intLanes=":F4_0_0 :F4_1_0 :F4_4_0 :F4_5_0 :F4_10_0 :F4_11_0"/>
    <junction id=":F5_12_0" type="internal" x="299.04" y="303.20" incLanes=":F5_2_0 F4F5_0" intLanes=":F5_4_0 :F5_5_0 :F5_6_0 :F5_7_0 :F5_10_0 :F5_11_0"/>
    <junction id=":F5_13_0" type="internal" x="300.96" y="296.80" incLanes=":F5_8_0 F6F5_0" intLanes=":F5_0_0 :F5_1_0 :F5_4_0 :F5_5_0 :F5_10_0 :F5_11_0"/>
    <junction id=":F6_12_0" type="internal" x="299.04" y="363.20" incLanes=":F6_2_0 F5F6_0" intLanes=":F6_4_0 :F6_5_0 :F6_6_0 :F6_7_0 :F6_10_0 :F6_11_0"/>
    <junction id=":F6_13_0" type="internal" x="300.96" y="356.80" incLanes=":F6_8_0 F7F6_0" intLanes=":F6_0_0 :F6_1_0 :F6_4_0 :F6_5_0 :F6_10_0 :F6_11_0"/>
    <junction id=":F7_12_0" type="internal" x="299.04" y="423.20" incLanes=":F7_2_0 F6F7_0" intLanes=":F7_4_0 :F7_5_0 :F7_6_0 :F7_7_0 :F7_10_0 :F7_11_0"/>
    <junction id=":F7_13_0" type="internal" x="300.96" y="416.80" incLanes=":F7_8_0 F8F7_0" intLanes=":F7_0_0 :F7_1_0 :F7_4_0 :F7_5_0 :F7_10_0 :F7_11_0"/>
    <junction id=":F8_6_0" type="internal" x="303.20" y="480.96" incLanes=":F8_1_0 E8F8_0" intLanes=":F8_3_0 :F8_4_0 :F8_5_0"/>
    <junction id=":G0_6_0" type="internal" x="356.80" y="-0.96" incLanes=":G0_5_0 H0G0_0" intLanes=":G0_1_0 :G0_2_0 :G0_3_0"/>
    <junction id=":G1_12_0" type="internal" x="359.04" y="63.20" incLanes=":G1_2_0 G0G1_0" intLanes=":G1_4_0 :G1_5_0 :G1_6_0 :G1_7_0 :G1_10_0 :G1_11_0"/>
    <junction id=":G1_13_0" type="internal" x="360.96" y="56.80" incLanes=":G1_8_0 G2G1_0" intLanes=":G1_0_0 :G1_1_0 :G1_4_0 :G1_5_0 :G1_10_0 :G1_11_0"/>
    <junction id=":G2_12_0" type="internal" x="359.04" y="123.20" incLanes=":G2_2_0 G1G2_0" intLanes=":G2_4_0 :G2_5_0 :G2_6_0 :G2_7_0 :G2_10_0 :G2_11_0"/>
    <junction id=":G2_13_0" type="internal" x="360.96" y="116.80" incLanes=":G2_8_0 G3G2_0" intLanes=":G2_0_0 :G2_1_0 :G2_4_0 :G2_5_0 :G2_10_0 :G2_11_0"/>
    <junction id=":G3_12_0" type="internal" x="359.04" y="183.20" incLanes=":G3_2_0 G2G3_0" intLanes=":G3_4_0 :G3_5_0 :G3_6_0 :G3_7_0 :G3_10_0 :G3_11_0"/>
    <junction id=":G3_13_0" type="internal" x="360.96" y="176.80" incLanes=":G3_8_0 G4G3_0" intLanes=":G3_0_0 :G3_1_0 :G3_4_0 :G3_5_0 :G3_10_0 :G3_11_0"/>
    <junction id=":G4_12_0" type="internal" x="359.04" y="243.20" incLanes=":G4_2_0 G3G4_0" intLanes=":G4_4_0 :G4_5_0 :G4_6_0 :G4_7_0 :G4_10_0 :G4_11_0"/>
    <junction id=":G4_13_0" type="internal" x="360.96" y="236.80" incLanes=":G4_8_0 G5G4_0" intLanes=":G4_0_0 :G4_1_0 :G4_4_0 :G4_5_0 :G4_10_0 :G4_11_0"/>
    <junction id=":G5_12_0" type="internal" x="359.04" y="303.20" incLanes=":G5_2_0 G4G5_0" intLanes=":G5_4_0 :G5_5_0 :G5_6_0 :G5_7_0 :G5_10_0 :G5_11_0"/>
    <junction id=":G5_13_0" type="internal" x="360.96" y="296.80" incLanes=":G5_8_0 G6G5_0" intLanes=":G5_0_0 :G5_1_0 :G5_4_0 :G5_5_0 :G5_10_0 :G5_11_0"/>
    <junction id=":G6_12_0" type="internal" x="359.04" y="363.20" incLanes=":G6_2_0 G5G6_0" intLanes=":G6_4_0 :G6_5_0 :G6_6_0 :G6_7_0 :G6_10_0 :G6_11_0"/>
    <junction id=":G6_13_0" type="internal" x="360.96" y="356.80" incLanes=":G6_8_0 G7G6_0" intLanes=":G6_0_0 :G6_1_0 :G6_4_0 :G6_5_0 :G6_10_0 :G6_11_0"/>
    <junction id=":G7_12_0" type="internal" x="359.04" y="423.20" incLanes=":G7_2_0 G6G7_0" intLanes=":G7_4_0 :G7_5_0 :G7_6_0 :G7_7_0 :G7_10_0 :G7_11_0"/>
    <junction id=":G7_13_0" type="internal" x="360.96" y="416.80" incLanes=":G7_8_0 G8G7_0" intLanes=":G7_0_0 :G7_1_0 :G7_4_0 :G7_5_0 :G7_10_0 :G7_11_0"/>
    <junction id=":G8_6_0" type="internal" x="363.20" y="480.96" incLanes=":G8_1_0 F8G8_0" intLanes=":G8_3_0 :G8_4_0 :G8_5_0"/>
    <junction id=":H0_6_0" type="internal" x="416.80" y="-0.96" incLanes=":H0_5_0 I0H0_0" intLanes=":H0_1_0 :H0_2_0 :H0_3_0"/>
    <junction id=":H1_12_0" type="internal" x="419.04" y="63.20" incLanes=":H1_2_0 H0H1_0" intLanes=":H1_4_0 :H1_5_0 :H1_6_0 :H1_7_0 :H1_10_0 :H1_11_0"/>
    <junction id=":H1_13_0" type="internal" x="420.96" y="56.80" incLanes=":H1_8_0 H2H1_0" intLanes=":H1_0_0 :H1_1_0 :H1_4_0 :H1_5_0 :H1_10_0 :H1_11_0"/>
    <junction id=":H2_12_0" type="internal" x="419.04" y="123.20" incLanes=":H2_2_0 H1H2_0" intLanes=":H2_4_0 :H2_5_0 :H2_6_0 :H2_7_0 :H2_10_0 :H2_11_0"/>
    <junction id=":H2_13_0" type="internal" x="420.96" y="116.80" incLanes=":H2_8_0 H3H2_0" intLanes=":H2_0_0 :H2_1_0 :H2_4_0 :H2_5_0 :H2_10_0 :H2_11_0"/>
    <junction id=":H3_12_0" type="internal" x="419.04" y="183.20" incLanes=":H3_2_0 H2H3_0" intLanes=":H3_4_0 :H3_5_0 :H3_6_0 :H3_7_0 :H3_10_0 :H3_11_0"/>
    <junction id=":H3_13_0" type="internal" x="420.96" y="176.80" incLanes=":H3_8_0 H4H3_0" intLanes=":H3_0_0 :H3_1_0 :H3_4_0 :H3_5_0 :H3_10_0 :H3_11_0"/>
    <junction id=":H4_12_0" type="internal" x="419.04" y="243.20" incLanes=":H4_2_0 H3H4_0" intLanes=":H4_4_0 :H4_5_0 :H4_6_0 :H4_7_0 :H4_10_0 :H4_11_0"/>
    <junction id=":H4_13_0" type="internal" x="420.96" y="236.80" incLanes=":H4_8_0 H5H4_0" intLanes=":H4_0_0 :H4_1_0 :H4_4_0 :H4_5_0 :H4_10_0 :H4_11_0"/>
    <junction id=":H5_12_0" type="internal" x="419.04" y="303.20" incLanes=":H5_2_0 H4H5_0" intLanes=":H5_4_0 :H5_5_0 :H5_6_0 :H5_7_0 :H5_10_0 :H5_11_0"/>
    <junction id=":H5_13_0" type="internal" x="420.96" y="296.80" incLanes=":H5_8_0 H6H5_0" intLanes=":H5_0_0 :H5_1_0 :H5_4_0 :H5_5_0 :H5_10_0 :H5_11_0"/>
    <junction id=":H6_12_0" type="internal" x="419.04" y="363.20" incLanes=":H6_2_0 H5H6_0" intLanes=":H6_4_0 :H6_5_0 :H6_6_0 :H6_7_0 :H6_10_0 :H6_11_0"/>
    <junction id=":H6_13_0" type="internal" x="420.96" y="356.80" incLanes=":H6_8_0 H7H6_0" intLanes=":H6_0_0 :H6_1_0 :H6_4_0 :H6_5_0 :H6_10_0 :H6_11_0"/>
    <junction id=":H7_12_0" type="internal" x="419.04" y="423.20" incLanes=":H7_2_0 H6H7_0" intLanes=":H7_4_0 :H7_5_0 :H7_6_0 :H7_7_0 :H7_10_0 :H7_11_0"/>
    <junction id=":H7_13_0" type="internal" x="420.96" y="416.80" incLanes=":H7_8_0 H8H7_0" intLanes=":H7_0_0 :H7_1_0 :H7_4_0 :H7_5_0 :H7_10_0 :H7_11_0"/>
    <junction id=":H8_6_0" type="internal" x="423.20" y="480.96" incLanes=":H8_1_0 G8H8_0" intLanes=":H8_3_0 :H8_4_0 :H8_5_0"/>
    <junction id=":I1_6_0" type="internal" x="480.96" y="56.80" incLanes=":I1_3_0 I2I1_0" intLanes=":I1_0_0 :I1_1_0 :I1_5_0"/>
    <junction id=":I2_6_0" type="internal" x="480.96" y="116.80" incLanes=":I2_3_0 I3I2_0" intLanes=":I2_0_0 :I2_1_0 :I2_5_0"/>
    <junction id=":I3_6_0" type="internal" x="480.96" y="176.80" incLanes=":I3_3_0 I4I3_0" intLanes=":I3_0_0 :I3_1_0 :I3_5_0"/>
    <junction id=":I4_6_0" type="internal" x="480.96" y="236.80" incLanes=":I4_3_0 I5I4_0" intLanes=":I4_0_0 :I4_1_0 :I4_5_0"/>
    <junction id=":I5_6_0" type="internal" x="480.96" y="296.80" incLanes=":I5_3_0 I6I5_0" intLanes=":I5_0_0 :I5_1_0 :I5_5_0"/>
    <junction id=":I6_6_0" type="internal" x="480.96" y="356.80" incLanes=":I6_3_0 I7I6_0" intLanes=":I6_0_0 :I6_1_0 :I6_5_0"/>
    <junction id=":I7_6_0" type="internal" x="480.96" y="416.80" incLanes=":I7_3_0 I8I7_0" intLanes=":I7_0_0 :I7_1_0 :I7_5_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_4_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_5_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_4_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_5_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_4_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_5_0" dir="s" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_9_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_10_0" dir="s" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_11_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_1_0" dir="l" state="m"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_4_0" dir="r" state="M"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0" via=":A3_5_0" dir="s" state="M"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_9_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_10_0" dir="s" state="m"/>
    <connection from="A2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_11_0" dir="l" state="m"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" dir="s" state="M"/>
    <connection from="A3A2" to="A2B2" fromLane="0" toLane="0" via=":A2_1_0" dir="l" state="m"/>
    <connection from="A3A4" to="A4B4" fromLane="0" toLane="0" via=":A4_4_0" dir="r" state="M"/>
    <connection from="A3A4" to="A4A5" fromLane="0" toLane="0" via=":A4_5_0" dir="s" state="M"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_9_0" dir="r" state="m"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_10_0" dir="s" state="m"/>
    <connection from="A3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_11_0" dir="l" state="m"/>
    <connection from="A4A3" to="A3A2" fromLane="0" toLane="0" via=":A3_0_0" dir="s" state="M"/>
    <connection from="A4A3" to="A3B3" fromLane="0" toLane="0" via=":A3_1_0" dir="l" state="m"/>
    <connection from="A4A5" to="A5B5" fromLane="0" toLane="0" via=":A5_4_0" dir="r" state="M"/>
    <connection from="A4A5" to="A5A6" fromLane="0" toLane="0" via=":A5_5_0" dir="s" state="M"/>
    <connection from="A4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_9_0" dir="r" state="m"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_10_0" dir="s" state="m"/>
    <connection from="A4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_11_0" dir="l" state="m"/>
    <connection from="A5A4" to="A4A3" fromLane="0" toLane="0" via=":A4_0_0" dir="s" state="M"/>
    <connection from="A5A4" to="A4B4" fromLane="0" toLane="0" via=":A4_1_0" dir="l" state="m"/>
    <connection from="A5A6" to="A6B6" fromLane="0" toLane="0" via=":A6_4_0" dir="r" state="M"/>
    <connection from="A5A6" to="A6A7" fromLane="0" toLane="0" via=":A6_5_0" dir="s" state="M"/>
    <connection from="A5B5" to="B5B4" fromLane="0" toLane="0" via=":B5_9_0" dir="r" state="m"/>
    <connection from="A5B5" to="B5C5" fromLane="0" toLane="0" via=":B5_10_0" dir="s" state="m"/>
    <connection from="A5B5" to="B5B6" fromLane="0" toLane="0" via=":B5_11_0" dir="l" state="m"/>
    <connection from="A6A5" to="A5A4" fromLane="0" toLane="0" via=":A5_0_0" dir="s" state="M"/>
    <connection from="A6A5" to="A5B5" fromLane="0" toLane="0" via=":A5_1_0" dir="l" state="m"/>
    <connection from="A6A7" to="A7B7" fromLane="0" toLane="0" via=":A7_4_0" dir="r" state="M"/>
    <connection from="A6A7" to="A7A8" fromLane="0" toLane="0" via=":A7_5_0" dir="s" state="M"/>
    <connection from="A6B6" to="B6B5" fromLane="0" toLane="0" via=":B6_9_0" dir="r" state="m"/>
    <connection from="A6B6" to="B6C6" fromLane="0" toLane="0" via=":B6_10_0" dir="s" state="m"/>
    <connection from="A6B6" to="B6B7" fromLane="0" toLane="0" via=":B6_11_0" dir="l" state="m"/>
    <connection from="A7A6" to="A6A5" fromLane="0" toLane="0" via=":A6_0_0" dir="s" state="M"/>
    <connection from="A7A6" to="A6B6" fromLane="0" toLane="0" via=":A6_1_0" dir="l" state="m"/>
    <connection from="A7A8" to="A8B8" fromLane="0" toLane="0" via=":A8_1_0" dir="r" state="M"/>
    <connection from="A7B7" to="B7B6" fromLane="0" toLane="0" via=":B7_9_0" dir="r" state="m"/>
    <connection from="A7B7" to="B7C7" fromLane="0" toLane="0" via=":B7_10_0" dir="s" state="m"/>
    <connection from="A7B7" to="B7B8" fromLane="0" toLane="0" via=":B7_11_0" dir="l" state="m"/>
    <connection from="A8A7" to="A7A6" fromLane="0" toLane="0" via=":A7_0_0" dir="s" state="M"/>
    <connection from="A8A7" to="A7B7" fromLane="0" toLane="0" via=":A7_1_0" dir="l" state="m"/>
    <connection from="A8B8" to="B8B7" fromLane="0" toLane="0" via=":B8_4_0" dir="r" state="M"/>
    <connection from="A8B8" to="B8C8" fromLane="0" toLane="0" via=":B8_5_0" dir="s" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_1_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_6_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_7_0" dir="s" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="0" toLane="0" via=":B1_8_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_4_0" dir="s" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_5_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_2_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_3_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_6_0" dir="r" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_7_0" dir="s" state="M"/>
    <connection from="B1B2" to="B2A2" fromLane="0" toLane="0" via=":B2_8_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_9_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_10_0" dir="s" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_11_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_2_0" dir="r" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_3_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_2_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_6_0" dir="r" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_7_0" dir="s" state="M"/>
    <connection from="B2B3" to="B3A3" fromLane="0" toLane="0" via=":B3_8_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_9_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_10_0" dir="s" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_11_0" dir="l" state="m"/>
    <connection from="B3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_2_0" dir="r" state="m"/>
    <connection from="B3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_3_0" dir="l" state="m"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" dir="s" state="M"/>
    <connection from="B3B2" to="B2C2" fromLane="0" toLane="0" via=":B2_2_0" dir="l" state="m"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_6_0" dir="r" state="M"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_7_0" dir="s" state="M"/>
    <connection from="B3B4" to="B4A4" fromLane="0" toLane="0" via=":B4_8_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_9_0" dir="r" state="m"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_10_0" dir="s" state="m"/>
    <connection from="B3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_11_0" dir="l" state="m"/>
    <connection from="B4A4" to="A4A5" fromLane="0" toLane="0" via=":A4_2_0" dir="r" state="m"/>
    <connection from="B4A4" to="A4A3" fromLane="0" toLane="0" via=":A4_3_0" dir="l" state="m"/>
    <connection from="B4B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" dir="r" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" dir="s" state="M"/>
    <connection from="B4B3" to="B3C3" fromLane="0" toLane="0" via=":B3_2_0" dir="l" state="m"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_6_0" dir="r" state="M"/>
    <connection from="B4B5" to="B5B6" fromLane="0" toLane="0" via=":B5_7_0" dir="s" state="M"/>
    <connection from="B4B5" to="B5A5" fromLane="0" toLane="0" via=":B5_8_0" dir="l" state="m"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_9_0" dir="r" state="m"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_10_0" dir="s" state="m"/>
    <connection from="B4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_11_0" dir="l" state="m"/>
    <connection from="B5A5" to="A5A6" fromLane="0" toLane="0" via=":A5_2_0" dir="r" state="m"/>
    <connection from="B5A5" to="A5A4" fromLane="0" toLane="0" via=":A5_3_0" dir="l" state="m"/>
    <connection from="B5B4" to="B4A4" fromLane="0" toLane="0" via=":B4_0_0" dir="r" state="M"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_1_0" dir="s" state="M"/>
    <connection from="B5B4" to="B4C4" fromLane="0" toLane="0" via=":B4_2_0" dir="l" state="m"/>
    <connection from="B5B6" to="B6C6" fromLane="0" toLane="0" via=":B6_6_0" dir="r" state="M"/>
    <connection from="B5B6" to="B6B7" fromLane="0" toLane="0" via=":B6_7_0" dir="s" state="M"/>
    <connection from="B5B6" to="B6A6" fromLane="0" toLane="0" via=":B6_8_0" dir="l" state="m"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_9_0" dir="r" state="m"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_10_0" dir="s" state="m"/>
    <connection from="B5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_11_0" dir="l" state="m"/>
    <connection from="B6A6" to="A6A7" fromLane="0" toLane="0" via=":A6_2_0" dir="r" state="m"/>
    <connection from="B6A6" to="A6A5" fromLane="0" toLane="0" via=":A6_3_0" dir="l" state="m"/>
    <connection from="B6B5" to="B5A5" fromLane="0" toLane="0" via=":B5_0_0" dir="r" state="M"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="0" via=":B5_1_0" dir="s" state="M"/>
    <connection from="B6B5" to="B5C5" fromLane="0" toLane="0" via=":B5_2_0" dir="l" state="m"/>
    <connection from="B6B7" to="B7C7" fromLane="0" toLane="0" via=":B7_6_0" dir="r" state="M"/>
    <connection from="B6B7" to="B7B8" fromLane="0" toLane="0" via=":B7_7_0" dir="s" state="M"/>
    <connection from="B6B7" to="B7A7" fromLane="0" toLane="0" via=":B7_8_0" dir="l" state="m"/>
    <connection from="B6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_9_0" dir="r" state="m"/>
    <connection from="B6C6" to="C6D6" fromLane="0" toLane="0" via=":C6_10_0" dir="s" state="m"/>
    <connection from="B6C6" to="C6C7" fromLane="0" toLane="0" via=":C6_11_0" dir="l" state="m"/>
    <connection from="B7A7" to="A7A8" fromLane="0" toLane="0" via=":A7_2_0" dir="r" state="m"/>
    <connection from="B7A7" to="A7A6" fromLane="0" toLane="0" via=":A7_3_0" dir="l" state="m"/>
    <connection from="B7B6" to="B6A6" fromLane="0" toLane="0" via=":B6_0_0" dir="r" state="M"/>
    <connection from="B7B6" to="B6B5" fromLane="0" toLane="0" via=":B6_1_0" dir="s" state="M"/>
    <connection from="B7B6" to="B6C6" fromLane="0" toLane="0" via=":B6_2_0" dir="l" state="m"/>
    <connection from="B7B8" to="B8C8" fromLane="0" toLane="0" via=":B8_2_0" dir="r" state="m"/>
    <connection from="B7B8" to="B8A8" fromLane="0" toLane="0" via=":B8_3_0" dir="l" state="m"/>
    <connection from="B7C7" to="C7C6" fromLane="0" toLane="0" via=":C7_9_0" dir="r" state="m"/>
    <connection from="B7C7" to="C7D7" fromLane="0" toLane="0" via=":C7_10_0" dir="s" state="m"/>
    <connection from="B7C7" to="C7C8" fromLane="0" toLane="0" via=":C7_11_0" dir="l" state="m"/>
    <connection from="B8A8" to="A8A7" fromLane="0" toLane="0" via=":A8_0_0" dir="l" state="M"/>
    <connection from="B8B7" to="B7A7" fromLane="0" toLane="0" via=":B7_0_0" dir="r" state="M"/>
    <connection from="B8B7" to="B7B6" fromLane="0" toLane="0" via=":B7_1_0" dir="s" state="M"/>
    <connection from="B8B7" to="B7C7" fromLane="0" toLane="0" via=":B7_2_0" dir="l" state="m"/>
    <connection from="B8C8" to="C8C7" fromLane="0" toLane="0" via=":C8_4_0" dir="r" state="M"/>
    <connection from="B8C8" to="C8D8" fromLane="0" toLane="0" via=":C8_5_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_2_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_3_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_6_0" dir="r" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_7_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="0" toLane="0" via=":C1_8_0" dir="l" state="m"/>
    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0" via=":D0_4_0" dir="s" state="M"/>
    <connection from="C0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_5_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_4_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_5_0" dir="l" state="m"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="m"/>
    <connection from="C1C0" to="C0D0" fromLane="0" toLane="0" via=":C0_1_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_6_0" dir="r" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_7_0" dir="s" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_8_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_9_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_10_0" dir="s" state="m"/>
    <connection from="C1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_11_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_3_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_4_0" dir="s" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_5_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1D1" fromLane="0" toLane="0" via=":C1_2_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_6_0" dir="r" state="M"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_7_0" dir="s" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_8_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_9_0" dir="r" state="m"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_10_0" dir="s" state="m"/>
    <connection from="C2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_11_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_3_0" dir="r" state="m"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_4_0" dir="s" state="m"/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_5_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="r" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="M"/>
    <connection from="C3C2" to="C2D2" fromLane="0" toLane="0" via=":C2_2_0" dir="l" state="m"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_6_0" dir="r" state="M"/>
    <connection from="C3C4" to="C4C5" fromLane="0" toLane="0" via=":C4_7_0" dir="s" state="M"/>
    <connection from="C3C4" to="C4B4" fromLane="0" toLane="0" via=":C4_8_0" dir="l" state="m"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_9_0" dir="r" state="m"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_10_0" dir="s" state="m"/>
    <connection from="C3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_11_0" dir="l" state="m"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_3_0" dir="r" state="m"/>
    <connection from="C4B4" to="B4A4" fromLane="0" toLane="0" via=":B4_4_0" dir="s" state="m"/>
    <connection from="C4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_5_0" dir="l" state="m"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" dir="r" state="M"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" dir="s" state="M"/>
    <connection from="C4C3" to="C3D3" fromLane="0" toLane="0" via=":C3_2_0" dir="l" state="m"/>
    <connection from="C4C5" to="C5D5" fromLane="0" toLane="0" via=":C5_6_0" dir="r" state="M"/>
    <connection from="C4C5" to="C5C6" fromLane="0" toLane="0" via=":C5_7_0" dir="s" state="M"/>
    <connection from="C4C5" to="C5B5" fromLane="0" toLane="0" via=":C5_8_0" dir="l" state="m"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_9_0" dir="r" state="m"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_10_0" dir="s" state="m"/>
    <connection from="C4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_11_0" dir="l" state="m"/>
    <connection from="C5B5" to="B5B6" fromLane="0" toLane="0" via=":B5_3_0" dir="r" state="m"/>
    <connection from="C5B5" to="B5A5" fromLane="0" toLane="0" via=":B5_4_0" dir="s" state="m"/>
    <connection from="C5B5" to="B5B4" fromLane="0" toLane="0" via=":B5_5_0" dir="l" state="m"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_0_0" dir="r" state="M"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_1_0" dir="s" state="M"/>
    <connection from="C5C4" to="C4D4" fromLane="0" toLane="0" via=":C4_2_0" dir="l" state="m"/>
    <connection from="C5C6" to="C6D6" fromLane="0" toLane="0" via=":C6_6_0" dir="r" state="M"/>
    <connection from="C5C6" to="C6C7" fromLane="0" toLane="0" via=":C6_7_0" dir="s" state="M"/>
    <connection from="C5C6" to="C6B6" fromLane="0" toLane="0" via=":C6_8_0" dir="l" state="m"/>
    <connection from="C5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_9_0" dir="r" state="m"/>
    <connection from="C5D5" to="D5E5" fromLane="0" toLane="0" via=":D5_10_0" dir="s" state="m"/>
    <connection from="C5D5" to="D5D6" fromLane="0" toLane="0" via=":D5_11_0" dir="l" state="m"/>
    <connection from="C6B6" to="B6B7" fromLane="0" toLane="0" via=":B6_3_0" dir="r" state="m"/>
    <connection from="C6B6" to="B6A6" fromLane="0" toLane="0" via=":B6_4_0" dir="s" state="m"/>
    <connection from="C6B6" to="B6B5" fromLane="0" toLane="0" via=":B6_5_0" dir="l" state="m"/>
    <connection from="C6C5" to="C5B5" fromLane="0" toLane="0" via=":C5_0_0" dir="r" state="M"/>
    <connection from="C6C5" to="C5C4" fromLane="0" toLane="0" via=":C5_1_0" dir="s" state="M"/>
    <connection from="C6C5" to="C5D5" fromLane="0" toLane="0" via=":C5_2_0" dir="l" state="m"/>
    <connection from="C6C7" to="C7D7" fromLane="0" toLane="0" via=":C7_6_0" dir="r" state="M"/>
    <connection from="C6C7" to="C7C8" fromLane="0" toLane="0" via=":C7_7_0" dir="s" state="M"/>
    <connection from="C6C7" to="C7B7" fromLane="0" toLane="0" via=":C7_8_0" dir="l" state="m"/>
    <connection from="C6D6" to="D6D5" fromLane="0" toLane="0" via=":D6_9_0" dir="r" state="m"/>
    <connection from="C6D6" to="D6E6" fromLane="0" toLane="0" via=":D6_10_0" dir="s" state="m"/>
    <connection from="C6D6" to="D6D7" fromLane="0" toLane="0" via=":D6_11_0" dir="l" state="m"/>
    <connection from="C7B7" to="B7B8" fromLane="0" toLane="0" via=":B7_3_0" dir="r" state="m"/>
    <connection from="C7B7" to="B7A7" fromLane="0" toLane="0" via=":B7_4_0" dir="s" state="m"/>
    <connection from="C7B7" to="B7B6" fromLane="0" toLane="0" via=":B7_5_0" dir="l" state="m"/>
    <connection from="C7C6" to="C6B6" fromLane="0" toLane="0" via=":C6_0_0" dir="r" state="M"/>
    <connection from="C7C6" to="C6C5" fromLane="0" toLane="0" via=":C6_1_0" dir="s" state="M"/>
    <connection from="C7C6" to="C6D6" fromLane="0" toLane="0" via=":C6_2_0" dir="l" state="m"/>
    <connection from="C7C8" to="C8D8" fromLane="0" toLane="0" via=":C8_2_0" dir="r" state="m"/>
    <connection from="C7C8" to="C8B8" fromLane="0" toLane="0" via=":C8_3_0" dir="l" state="m"/>
    <connection from="C7D7" to="D7D6" fromLane="0" toLane="0" via=":D7_9_0" dir="r" state="m"/>
    <connection from="C7D7" to="D7E7" fromLane="0" toLane="0" via=":D7_10_0" dir="s" state="m"/>
    <connection from="C7D7" to="D7D8" fromLane="0" toLane="0" via=":D7_11_0" dir="l" state="m"/>
    <connection from="C8B8" to="B8A8" fromLane="0" toLane="0" via=":B8_0_0" dir="s" state="M"/>
    <connection from="C8B8" to="B8B7" fromLane="0" toLane="0" via=":B8_1_0" dir="l" state="m"/>
    <connection from="C8C7" to="C7B7" fromLane="0" toLane="0" via=":C7_0_0" dir="r" state="M"/>
    <connection from="C8C7" to="C7C6" fromLane="0" toLane="0" via=":C7_1_0" dir="s" state="M"/>
    <connection from="C8C7" to="C7D7" fromLane="0" toLane="0" via=":C7_2_0" dir="l" state="m"/>
    <connection from="C8D8" to="D8D7" fromLane="0" toLane="0" via=":D8_4_0" dir="r" state="M"/>
    <connection from="C8D8" to="D8E8" fromLane="0" toLane="0" via=":D8_5_0" dir="s" state="M"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_2_0" dir="r" state="M"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_3_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1E1" fromLane="0" toLane="0" via=":D1_6_0" dir="r" state="M"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_7_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1C1" fromLane="0" toLane="0" via=":D1_8_0" dir="l" state="m"/>
    <connection from="D0E0" to="E0F0" fromLane="0" toLane="0" via=":E0_4_0" dir="s" state="M"/>
    <connection from="D0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_5_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_3_0" dir="r" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_4_0" dir="s" state="m"/>
    <connection from="D1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_5_0" dir="l" state="m"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" dir="r" state="m"/>
    <connection from="D1D0" to="D0E0" fromLane="0" toLane="0" via=":D0_1_0" dir="l" state="m"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_6_0" dir="r" state="M"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_7_0" dir="s" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="0" toLane="0" via=":D2_8_0" dir="l" state="m"/>
    <connection from="D1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_9_0" dir="r" state="m"/>
    <connection from="D1E1" to="E1F1" fromLane="0" toLane="0" via=":E1_10_0" dir="s" state="m"/>
    <connection from="D1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_11_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_3_0" dir="r" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_4_0" dir="s" state="m"/>
    <connection from="D2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_5_0" dir="l" state="m"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" dir="r" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" dir="s" state="M"/>
    <connection from="D2D1" to="D1E1" fromLane="0" toLane="0" via=":D1_2_0" dir="l" state="m"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_6_0" dir="r" state="M"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_7_0" dir="s" state="M"/>
    <connection from="D2D3" to="D3C3" fromLane="0" toLane="0" via=":D3_8_0" dir="l" state="m"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_9_0" dir="r" state="m"/>
    <connection from="D2E2" to="E2F2" fromLane="0" toLane="0" via=":E2_10_0" dir="s" state="m"/>
    <connection from="D2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_11_0" dir="l" state="m"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_3_0" dir="r" state="m"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_4_0" dir="s" state="m"/>
    <connection from="D3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_5_0" dir="l" state="m"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" dir="r" state="M"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" dir="s" state="M"/>
    <connection from="D3D2" to="D2E2" fromLane="0" toLane="0" via=":D2_2_0" dir="l" state="m"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_6_0" dir="r" state="M"/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="0" via=":D4_7_0" dir="s" state="M"/>
    <connection from="D3D4" to="D4C4" fromLane="0" toLane="0" via=":D4_8_0" dir="l" state="m"/>
    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_9_0" dir="r" state="m"/>
    <connection from="D3E3" to="E3F3" fromLane="0" toLane="0" via=":E3_10_0" dir="s" state="m"/>
    <connection from="D3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_11_0" dir="l" state="m"/>
    <connection from="D4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_3_0" dir="r" state="m"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_4_0" dir="s" state="m"/>
    <connection from="D4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_5_0" dir="l" state="m"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" dir="r" state="M"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" dir="s" state="M"/>
    <connection from="D4D3" to="D3E3" fromLane="0" toLane="0" via=":D3_2_0" dir="l" state="m"/>
    <connection from="D4D5" to="D5E5" fromLane="0" toLane="0" via=":D5_6_0" dir="r" state="M"/>
    <connection from="D4D5" to="D5D6" fromLane="0" toLane="0" via=":D5_7_0" dir="s" state="M"/>
    <connection from="D4D5" to="D5C5" fromLane="0" toLane="0" via=":D5_8_0" dir="l" state="m"/>
    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_9_0" dir="r" state="m"/>
    <connection from="D4E4" to="E4F4" fromLane="0" toLane="0" via=":E4_10_0" dir="s" state="m"/>
    <connection from="D4E4" to="E4E5" fromLane="0" toLane="0" via=":E4_11_0" dir="l" state="m"/>
    <connection from="D5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_3_0" dir="r" state="m"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_4_0" dir="s" state="m"/>
    <connection from="D5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_5_0" dir="l" state="m"/>
    <connection from="D5D4" to="D4C4" fromLane="0" toLane="0" via=":D4_0_0" dir="r" state="M"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_1_0" dir="s" state="M"/>
    <connection from="D5D4" to="D4E4" fromLane="0" toLane="0" via=":D4_2_0" dir="l" state="m"/>
    <connection from="D5D6" to="D6E6" fromLane="0" toLane="0" via=":D6_6_0" dir="r" state="M"/>
    <connection from="D5D6" to="D6D7" fromLane="0" toLane="0" via=":D6_7_0" dir="s" state="M"/>
    <connection from="D5D6" to="D6C6" fromLane="0" toLane="0" via=":D6_8_0" dir="l" state="m"/>
    <connection from="D5E5" to="E5E4" fromLane="0" toLane="0" via=":E5_9_0" dir="r" state="m"/>
    <connection from="D5E5" to="E5F5" fromLane="0" toLane="0" via=":E5_10_0" dir="s" state="m"/>
    <connection from="D5E5" to="E5E6" fromLane="0" toLane="0" via=":E5_11_0" dir="l" state="m"/>
    <connection from="D6C6" to="C6C7" fromLane="0" toLane="0" via=":C6_3_0" dir="r" state="m"/>
    <connection from="D6C6" to="C6B6" fromLane="0" toLane="0" via=":C6_4_0" dir="s" state="m"/>
    <connection from="D6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_5_0" dir="l" state="m"/>
    <connection from="D6D5" to="D5C5" fromLane="0" toLane="0" via=":D5_0_0" dir="r" state="M"/>
    <connection from="D6D5" to="D5D4" fromLane="0" toLane="0" via=":D5_1_0" dir="s" state="M"/>
    <connection from="D6D5" to="D5E5" fromLane="0" toLane="0" via=":D5_2_0" dir="l" state="m"/>
    <connection from="D6D7" to="D7E7" fromLane="0" toLane="0" via=":D7_6_0" dir="r" state="M"/>
    <connection from="D6D7" to="D7D8" fromLane="0" toLane="0" via=":D7_7_0" dir="s" state="M"/>
    <connection from="D6D7" to="D7C7" fromLane="0" toLane="0" via=":D7_8_0" dir="l" state="m"/>
    <connection from="D6E6" to="E6E5" fromLane="0" toLane="0" via=":E6_9_0" dir="r" state="m"/>
    <connection from="D6E6" to="E6F6" fromLane="0" toLane="0" via=":E6_10_0" dir="s" state="m"/>
    <connection from="D6E6" to="E6E7" fromLane="0" toLane="0" via=":E6_11_0" dir="l" state="m"/>
    <connection from="D7C7" to="C7C8" fromLane="0" toLane="0" via=":C7_3_0" dir="r" state="m"/>
    <connection from="D7C7" to="C7B7" fromLane="0" toLane="0" via=":C7_4_0" dir="s" state="m"/>
    <connection from="D7C7" to="C7C6" fromLane="0" toLane="0" via=":C7_5_0" dir="l" state="m"/>
    <connection from="D7D6" to="D6C6" fromLane="0" toLane="0" via=":D6_0_0" dir="r" state="M"/>
    <connection from="D7D6" to="D6D5" fromLane="0" toLane="0" via=":D6_1_0" dir="s" state="M"/>
    <connection from="D7D6" to="D6E6" fromLane="0" toLane="0" via=":D6_2_0" dir="l" state="m"/>
    <connection from="D7D8" to="D8E8" fromLane="0" toLane="0" via=":D8_2_0" dir="r" state="m"/>
    <connection from="D7D8" to="D8C8" fromLane="0" toLane="0" via=":D8_3_0" dir="l" state="m"/>
    <connection from="D7E7" to="E7E6" fromLane="0" toLane="0" via=":E7_9_0" dir="r" state="m"/>
    <connection from="D7E7" to="E7F7" fromLane="0" toLane="0" via=":E7_10_0" dir="s" state="m"/>
    <connection from="D7E7" to="E7E8" fromLane="0" toLane="0" via=":E7_11_0" dir="l" state="m"/>
    <connection from="D8C8" to="C8B8" fromLane="0" toLane="0" via=":C8_0_0" dir="s" state="M"/>
    <connection from="D8C8" to="C8C7" fromLane="0" toLane="0" via=":C8_1_0" dir="l" state="m"/>
    <connection from="D8D7" to="D7C7" fromLane="0" toLane="0" via=":D7_0_0" dir="r" state="M"/>
    <connection from="D8D7" to="D7D6" fromLane="0" toLane="0" via=":D7_1_0" dir="s" state="M"/>
    <connection from="D8D7" to="D7E7" fromLane="0" toLane="0" via=":D7_2_0" dir="l" state="m"/>
    <connection from="D8E8" to="E8E7" fromLane="0" toLane="0" via=":E8_4_0" dir="r" state="M"/>
    <connection from="D8E8" to="E8F8" fromLane="0" toLane="0" via=":E8_5_0" dir="s" state="M"/>
    <connection from="E0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_2_0" dir="r" state="M"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_3_0" dir="s" state="M"/>
    <connection from="E0E1" to="E1F1" fromLane="0" toLane="0" via=":E1_6_0" dir="r" state="M"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_7_0" dir="s" state="M"/>
    <connection from="E0E1" to="E1D1" fromLane="0" toLane="0" via=":E1_8_0" dir="l" state="m"/>
    <connection from="E0F0" to="F0G0" fromLane="0" toLane="0" via=":F0_4_0" dir="s" state="M"/>
    <connection from="E0F0" to="F0F1" fromLane="0" toLane="0" via=":F0_5_0" dir="l" state="m"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_3_0" dir="r" state="m"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_4_0" dir="s" state="m"/>
    <connection from="E1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_5_0" dir="l" state="m"/>
    <connection from="E1E0" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" dir="r" state="m"/>
    <connection from="E1E0" to="E0F0" fromLane="0" toLane="0" via=":E0_1_0" dir="l" state="m"/>
    <connection from="E1E2" to="E2F2" fromLane="0" toLane="0" via=":E2_6_0" dir="r" state="M"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_7_0" dir="s" state="M"/>
    <connection from="E1E2" to="E2D2" fromLane="0" toLane="0" via=":E2_8_0" dir="l" state="m"/>
    <connection from="E1F1" to="F1F0" fromLane="0" toLane="0" via=":F1_9_0" dir="r" state="m"/>
    <connection from="E1F1" to="F1G1" fromLane="0" toLane="0" via=":F1_10_0" dir="s" state="m"/>
    <connection from="E1F1" to="F1F2" fromLane="0" toLane="0" via=":F1_11_0" dir="l" state="m"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_3_0" dir="r" state="m"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_4_0" dir="s" state="m"/>
    <connection from="E2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_5_0" dir="l" state="m"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" dir="r" state="M"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" dir="s" state="M"/>
    <connection from="E2E1" to="E1F1" fromLane="0" toLane="0" via=":E1_2_0" dir="l" state="m"/>
    <connection from="E2E3" to="E3F3" fromLane="0" toLane="0" via=":E3_6_0" dir="r" state="M"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_7_0" dir="s" state="M"/>
    <connection from="E2E3" to="E3D3" fromLane="0" toLane="0" via=":E3_8_0" dir="l" state="m"/>
    <connection from="E2F2" to="F2F1" fromLane="0" toLane="0" via=":F2_9_0" dir="r" state="m"/>
    <connection from="E2F2" to="F2G2" fromLane="0" toLane="0" via=":F2_10_0" dir="s" state="m"/>
    <connection from="E2F2" to="F2F3" fromLane="0" toLane="0" via=":F2_11_0" dir="l" state="m"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_3_0" dir="r" state="m"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_4_0" dir="s" state="m"/>
    <connection from="E3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_5_0" dir="l" state="m"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" dir="r" state="M"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_1_0" dir="s" state="M"/>
    <connection from="E3E2" to="E2F2" fromLane="0" toLane="0" via=":E2_2_0" dir="l" state="m"/>
    <connection from="E3E4" to="E4F4" fromLane="0" toLane="0" via=":E4_6_0" dir="r" state="M"/>
    <connection from="E3E4" to="E4E5" fromLane="0" toLane="0" via=":E4_7_0" dir="s" state="M"/>
    <connection from="E3E4" to="E4D4" fromLane="0" toLane="0" via=":E4_8_0" dir="l" state="m"/>
    <connection from="E3F3" to="F3F2" fromLane="0" toLane="0" via=":F3_9_0" dir="r" state="m"/>
    <connection from="E3F3" to="F3G3" fromLane="0" toLane="0" via=":F3_10_0" dir="s" state="m"/>
    <connection from="E3F3" to="F3F4" fromLane="0" toLane="0" via=":F3_11_0" dir="l" state="m"/>
    <connection from="E4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_3_0" dir="r" state="m"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_4_0" dir="s" state="m"/>
    <connection from="E4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_5_0" dir="l" state="m"/>
    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0" via=":E3_0_0" dir="r" state="M"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_1_0" dir="s" state="M"/>
    <connection from="E4E3" to="E3F3" fromLane="0" toLane="0" via=":E3_2_0" dir="l" state="m"/>
    <connection from="E4E5" to="E5F5" fromLane="0" toLane="0" via=":E5_6_0" dir="r" state="M"/>
    <connection from="E4E5" to="E5E6" fromLane="0" toLane="0" via=":E5_7_0" dir="s" state="M"/>
    <connection from="E4E5" to="E5D5" fromLane="0" toLane="0" via=":E5_8_0" dir="l" state="m"/>
    <connection from="E4F4" to="F4F3" fromLane="0" toLane="0" via=":F4_9_0" dir="r" state="m"/>
    <connection from="E4F4" to="F4G4" fromLane="0" toLane="0" via=":F4_10_0" dir="s" state="m"/>
    <connection from="E4F4" to="F4F5" fromLane="0" toLane="0" via=":F4_11_0" dir="l" state="m"/>
    <connection from="E5D5" to="D5D6" fromLane="0" toLane="0" via=":D5_3_0" dir="r" state="m"/>
    <connection from="E5D5" to="D5C5" fromLane="0" toLane="0" via=":D5_4_0" dir="s" state="m"/>
    <connection from="E5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_5_0" dir="l" state="m"/>
    <connection from="E5E4" to="E4D4" fromLane="0" toLane="0" via=":E4_0_0" dir="r" state="M"/>
    <connection from="E5E4" to="E4E3" fromLane="0" toLane="0" via=":E4_1_0" dir="s" state="M"/>
    <connection from="E5E4" to="E4F4" fromLane="0" toLane="0" via=":E4_2_0" dir="l" state="m"/>
    <connection from="E5E6" to="E6F6" fromLane="0" toLane="0" via=":E6_6_0" dir="r" state="M"/>
    <connection from="E5E6" to="E6E7" fromLane="0" toLane="0" via=":E6_7_0" dir="s" state="M"/>
    <connection from="E5E6" to="E6D6" fromLane="0" toLane="0" via=":E6_8_0" dir="l" state="m"/>
    <connection from="E5F5" to="F5F4" fromLane="0" toLane="0" via=":F5_9_0" dir="r" state="m"/>
    <connection from="E5F5" to="F5G5" fromLane="0" toLane="0" via=":F5_10_0" dir="s" state="m"/>
    <connection from="E5F5" to="F5F6" fromLane="0" toLane="0" via=":F5_11_0" dir="l" state="m"/>
    <connection from="E6D6" to="D6D7" fromLane="0" toLane="0" via=":D6_3_0" dir="r" state="m"/>
    <connection from="E6D6" to="D6C6" fromLane="0" toLane="0" via=":D6_4_0" dir="s" state="m"/>
    <connection from="E6D6" to="D6D5" fromLane="0" toLane="0" via=":D6_5_0" dir="l" state="m"/>
    <connection from="E6E5" to="E5D5" fromLane="0" toLane="0" via=":E5_0_0" dir="r" state="M"/>
    <connection from="E6E5" to="E5E4" fromLane="0" toLane="0" via=":E5_1_0" dir="s" state="M"/>
    <connection from="E6E5" to="E5F5" fromLane="0" toLane="0" via=":E5_2_0" dir="l" state="m"/>
    <connection from="E6E7" to="E7F7" fromLane="0" toLane="0" via=":E7_6_0" dir="r" state="M"/>
    <connection from="E6E7" to="E7E8" fromLane="0" toLane="0" via=":E7_7_0" dir="s" state="M"/>
    <connection from="E6E7" to="E7D7" fromLane="0" toLane="0" via=":E7_8_0" dir="l" state="m"/>
    <connection from="E6F6" to="F6F5" fromLane="0" toLane="0" via=":F6_9_0" dir="r" state="m"/>
    <connection from="E6F6" to="F6G6" fromLane="0" toLane="0" via=":F6_10_0" dir="s" state="m"/>
    <connection from="E6F6" to="F6F7" fromLane="0" toLane="0" via=":F6_11_0" dir="l" state="m"/>
    <connection from="E7D7" to="D7D8" fromLane="0" toLane="0" via=":D7_3_0" dir="r" state="m"/>
    <connection from="E7D7" to="D7C7" fromLane="0" toLane="0" via=":D7_4_0" dir="s" state="m"/>
    <connection from="E7D7" to="D7D6" fromLane="0" toLane="0" via=":D7_5_0" dir="l" state="m"/>
    <connection from="E7E6" to="E6D6" fromLane="0" toLane="0" via=":E6_0_0" dir="r" state="M"/>
    <connection from="E7E6" to="E6E5" fromLane="0" toLane="0" via=":E6_1_0" dir="s" state="M"/>
    <connection from="E7E6" to="E6F6" fromLane="0" toLane="0" via=":E6_2_0" dir="l" state="m"/>
    <connection from="E7E8" to="E8F8" fromLane="0" toLane="0" via=":E8_2_0" dir="r" state="m"/>
    <connection from="E7E8" to="E8D8" fromLane="0" toLane="0" via=":E8_3_0" dir="l" state="m"/>
    <connection from="E7F7" to="F7F6" fromLane="0" toLane="0" via=":F7_9_0" dir="r" state="m"/>
    <connection from="E7F7" to="F7G7" fromLane="0" toLane="0" via=":F7_10_0" dir="s" state="m"/>
    <connection from="E7F7" to="F7F8" fromLane="0" toLane="0" via=":F7_11_0" dir="l" state="m"/>
    <connection from="E8D8" to="D8C8" fromLane="0" toLane="0" via=":D8_0_0" dir="s" state="M"/>
    <connection from="E8D8" to="D8D7" fromLane="0" toLane="0" via=":D8_1_0" dir="l" state="m"/>
    <connection from="E8E7" to="E7D7" fromLane="0" toLane="0" via=":E7_0_0" dir="r" state="M"/>
    <connection from="E8E7" to="E7E6" fromLane="0" toLane="0" via=":E7_1_0" dir="s" state="M"/>
    <connection from="E8E7" to="E7F7" fromLane="0" toLane="0" via=":E7_2_0" dir="l" state="m"/>
    <connection from="E8F8" to="F8F7" fromLane="0" toLane="0" via=":F8_4_0" dir="r" state="M"/>
    <connection from="E8F8" to="F8G8" fromLane="0" toLane="0" via=":F8_5_0" dir="s" state="M"/>
    <connection from="F0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_2_0" dir="r" state="M"/>
    <connection from="F0E0" to="E0D0" fromLane="0" toLane="0" via=":E0_3_0" dir="s" state="M"/>
    <connection from="F0F1" to="F1G1" fromLane="0" toLane="0" via=":F1_6_0" dir="r" state="M"/>
    <connection from="F0F1" to="F1F2" fromLane="0" toLane="0" via=":F1_7_0" dir="s" state="M"/>
    <connection from="F0F1" to="F1E1" fromLane="0" toLane="0" via=":F1_8_0" dir="l" state="m"/>
    <connection from="F0G0" to="G0H0" fromLane="0" toLane="0" via=":G0_4_0" dir="s" state="M"/>
    <connection from="F0G0" to="G0G1" fromLane="0" toLane="0" via=":G0_5_0" dir="l" state="m"/>
    <connection from="F1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_3_0" dir="r" state="m"/>
    <connection from="F1E1" to="E1D1" fromLane="0" toLane="0" via=":E1_4_0" dir="s" state="m"/>
    <connection from="F1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_5_0" dir="l" state="m"/>
    <connection from="F1F0" to="F0E0" fromLane="0" toLane="0" via=":F0_0_0" dir="r" state="m"/>
    <connection from="F1F0" to="F0G0" fromLane="0" toLane="0" via=":F0_1_0" dir="l" state="m"/>
    <connection from="F1F2" to="F2G2" fromLane="0" toLane="0" via=":F2_6_0" dir="r" state="M"/>
    <connection from="F1F2" to="F2F3" fromLane="0" toLane="0" via=":F2_7_0" dir="s" state="M"/>
    <connection from="F1F2" to="F2E2" fromLane="0" toLane="0" via=":F2_8_0" dir="l" state="m"/>
    <connection from="F1G1" to="G1G0" fromLane="0" toLane="0" via=":G1_9_0" dir="r" state="m"/>
    <connection from="F1G1" to="G1H1" fromLane="0" toLane="0" via=":G1_10_0" dir="s" state="m"/>
    <connection from="F1G1" to="G1G2" fromLane="0" toLane="0" via=":G1_11_0" dir="l" state="m"/>
    <connection from="F2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_3_0" dir="r" state="m"/>
    <connection from="F2E2" to="E2D2" fromLane="0" toLane="0" via=":E2_4_0" dir="s" state="m"/>
    <connection from="F2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_5_0" dir="l" state="m"/>
    <connection from="F2F1" to="F1E1" fromLane="0" toLane="0" via=":F1_0_0" dir="r" state="M"/>
    <connection from="F2F1" to="F1F0" fromLane="0" toLane="0" via=":F1_1_0" dir="s" state="M"/>
    <connection from="F2F1" to="F1G1" fromLane="0" toLane="0" via=":F1_2_0" dir="l" state="m"/>
    <connection from="F2F3" to="F3G3" fromLane="0" toLane="0" via=":F3_6_0" dir="r" state="M"/>
    <connection from="F2F3" to="F3F4" fromLane="0" toLane="0" via=":F3_7_0" dir="s" state="M"/>
    <connection from="F2F3" to="F3E3" fromLane="0" toLane="0" via=":F3_8_0" dir="l" state="m"/>
    <connection from="F2G2" to="G2G1" fromLane="0" toLane="0" via=":G2_9_0" dir="r" state="m"/>
    <connection from="F2G2" to="G2H2" fromLane="0" toLane="0" via=":G2_10_0" dir="s" state="m"/>
    <connection from="F2G2" to="G2G3" fromLane="0" toLane="0" via=":G2_11_0" dir="l" state="m"/>
    <connection from="F3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_3_0" dir="r" state="m"/>
    <connection from="F3E3" to="E3D3" fromLane="0" toLane="0" via=":E3_4_0" dir="s" state="m"/>
    <connection from="F3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_5_0" dir="l" state="m"/>
    <connection from="F3F2" to="F2E2" fromLane="0" toLane="0" via=":F2_0_0" dir="r" state="M"/>
    <connection from="F3F2" to="F2F1" fromLane="0" toLane="0" via=":F2_1_0" dir="s" state="M"/>
    <connection from="F3F2" to="F2G2" fromLane="0" toLane="0" via=":F2_2_0" dir="l" state="m"/>
    <connection from="F3F4" to="F4G4" fromLane="0" toLane="0" via=":F4_6_0" dir="r" state="M"/>
    <connection from="F3F4" to="F4F5" fromLane="0" toLane="0" via=":F4_7_0" dir="s" state="M"/>
    <connection from="F3F4" to="F4E4" fromLane="0" toLane="0" via=":F4_8_0" dir="l" state="m"/>
    <connection from="F3G3" to="G3G2" fromLane="0" toLane="0" via=":G3_9_0" dir="r" state="m"/>
    <connection from="F3G3" to="G3H3" fromLane="0" toLane="0" via=":G3_10_0" dir="s" state="m"/>
    <connection from="F3G3" to="G3G4" fromLane="0" toLane="0" via=":G3_11_0" dir="l" state="m"/>
    <connection from="F4E4" to="E4E5" fromLane="0" toLane="0" via=":E4_3_0" dir="r" state="m"/>
    <connection from="F4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_4_0" dir="s" state="m"/>
    <connection from="F4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_5_0" dir="l" state="m"/>
    <connection from="F4F3" to="F3E3" fromLane="0" toLane="0" via=":F3_0_0" dir="r" state="M"/>
    <connection from="F4F3" to="F3F2" fromLane="0" toLane="0" via=":F3_1_0" dir="s" state="M"/>
    <connection from="F4F3" to="F3G3" fromLane="0" toLane="0" via=":F3_2_0" dir="l" state="m"/>
    <connection from="F4F5" to="F5G5" fromLane="0" toLane="0" via=":F5_6_0" dir="r" state="M"/>
    <connection from="F4F5" to="F5F6" fromLane="0" toLane="0" via=":F5_7_0" dir="s" state="M"/>
    <connection from="F4F5" to="F5E5" fromLane="0" toLane="0" via=":F5_8_0" dir="l" state="m"/>
    <connection from="F4G4" to="G4G3" fromLane="0" toLane="0" via=":G4_9_0" dir="r" state="m"/>
    <connection from="F4G4" to="G4H4" fromLane="0" toLane="0" via=":G4_10_0" dir="s" state="m"/>
    <connection from="F4G4" to="G4G5" fromLane="0" toLane="0" via=":G4_11_0" dir="l" state="m"/>
    <connection from="F5E5" to="E5E6" fromLane="0" toLane="0" via=":E5_3_0" dir="r" state="m"/>
    <connection from="F5E5" to="E5D5" fromLane="0" toLane="0" via=":E5_4_0" dir="s" state="m"/>
    <connection from="F5E5" to="E5E4" fromLane="0" toLane="0" via=":E5_5_0" dir="l" state="m"/>
    <connection from="F5F4" to="F4E4" fromLane="0" toLane="0" via=":F4_0_0" dir="r" state="M"/>
    <connection from="F5F4" to="F4F3" fromLane="0" toLane="0" via=":F4_1_0" dir="s" state="M"/>
    <connection from="F5F4" to="F4G4" fromLane="0" toLane="0" via=":F4_2_0" dir="l" state="m"/>
    <connection from="F5F6" to="F6G6" fromLane="0" toLane="0" via=":F6_6_0" dir="r" state="M"/>
    <connection from="F5F6" to="F6F7" fromLane="0" toLane="0" via=":F6_7_0" dir="s" state="M"/>
    <connection from="F5F6" to="F6E6" fromLane="0" toLane="0" via=":F6_8_0" dir="l" state="m"/>
    <connection from="F5G5" to="G5G4" fromLane="0" toLane="0" via=":G5_9_0" dir="r" state="m"/>
    <connection from="F5G5" to="G5H5" fromLane="0" toLane="0" via=":G5_10_0" dir="s" state="m"/>
    <connection from="F5G5" to="G5G6" fromLane="0" toLane="0" via=":G5_11_0" dir="l" state="m"/>
    <connection from="F6E6" to="E6E7" fromLane="0" toLane="0" via=":E6_3_0" dir="r" state="m"/>
    <connection from="F6E6" to="E6D6" fromLane="0" toLane="0" via=":E6_4_0" dir="s" state="m"/>
    <connection from="F6E6" to="E6E5" fromLane="0" toLane="0" via=":E6_5_0" dir="l" state="m"/>
    <connection from="F6F5" to="F5E5" fromLane="0" toLane="0" via=":F5_0_0" dir="r" state="M"/>
    <connection from="F6F5" to="F5F4" fromLane="0" toLane="0" via=":F5_1_0" dir="s" state="M"/>
    <connection from="F6F5" to="F5G5" fromLane="0" toLane="0" via=":F5_2_0" dir="l" state="m"/>
    <connection from="F6F7" to="F7G7" fromLane="0" toLane="0" via=":F7_6_0" dir="r" state="M"/>
    <connection from="F6F7" to="F7F8" fromLane="0" toLane="0" via=":F7_7_0" dir="s" state="M"/>
    <connection from="F6F7" to="F7E7" fromLane="0" toLane="0" via=":F7_8_0" dir="l" state="m"/>
    <connection from="F6G6" to="G6G5" fromLane="0" toLane="0" via=":G6_9_0" dir="r" state="m"/>
    <connection from="F6G6" to="G6H6" fromLane="0" toLane="0" via=":G6_10_0" dir="s" state="m"/>
    <connection from="F6G6" to="G6G7" fromLane="0" toLane="0" via=":G6_11_0" dir="l" state="m"/>
    <connection from="F7E7" to="E7E8" fromLane="0" toLane="0" via=":E7_3_0" dir="r" state="m"/>
    <connection from="F7E7" to="E7D7" fromLane="0" toLane="0" via=":E7_4_0" dir="s" state="m"/>
    <connection from="F7E7" to="E7E6" fromLane="0" toLane="0" via=":E7_5_0" dir="l" state="m"/>
    <connection from="F7F6" to="F6E6" fromLane="0" toLane="0" via=":F6_0_0" dir="r" state="M"/>
    <connection from="F7F6" to="F6F5" fromLane="0" toLane="0" via=":F6_1_0" dir="s" state="M"/>
    <connection from="F7F6" to="F6G6" fromLane="0" toLane="0" via=":F6_2_0" dir="l" state="m"/>
    <connection from="F7F8" to="F8G8" fromLane="0" toLane="0" via=":F8_2_0" dir="r" state="m"/>
    <connection from="F7F8" to="F8E8" fromLane="0" toLane="0" via=":F8_3_0" dir="l" state="m"/>
    <connection from="F7G7" to="G7G6" fromLane="0" toLane="0" via=":G7_9_0" dir="r" state="m"/>
    <connection from="F7G7" to="G7H7" fromLane="0" toLane="0" via=":G7_10_0" dir="s" state="m"/>
    <connection from="F7G7" to="G7G8" fromLane="0" toLane="0" via=":G7_11_0" dir="l" state="m"/>
    <connection from="F8E8" to="E8D8" fromLane="0" toLane="0" via=":E8_0_0" dir="s" state="M"/>
    <connection from="F8E8" to="E8E7" fromLane="0" toLane="0" via=":E8_1_0" dir="l" state="m"/>
    <connection from="F8F7" to="F7E7" fromLane="0" toLane="0" via=":F7_0_0" dir="r" state="M"/>
    <connection from="F8F7" to="F7F6" fromLane="0" toLane="0" via=":F7_1_0" dir="s" state="M"/>
    <connection from="F8F7" to="F7G7" fromLane="0" toLane="0" via=":F7_2_0" dir="l" state="m"/>
    <connection from="F8G8" to="G8G7" fromLane="0" toLane="0" via=":G8_4_0" dir="r" state="M"/>
    <connection from="F8G8" to="G8H8" fromLane="0" toLane="0" via=":G8_5_0" dir="s" state="M"/>
    <connection from="G0F0" to="F0F1" fromLane="0" toLane="0" via=":F0_2_0" dir="r" state="M"/>
    <connection from="G0F0" to="F0E0" fromLane="0" toLane="0" via=":F0_3_0" dir="s" state="M"/>
    <connection from="G0G1" to="G1H1" fromLane="0" toLane="0" via=":G1_6_0" dir="r" state="M"/>
    <connection from="G0G1" to="G1G2" fromLane="0" toLane="0" via=":G1_7_0" dir="s" state="M"/>
    <connection from="G0G1" to="G1F1" fromLane="0" toLane="0" via=":G1_8_0" dir="l" state="m"/>
    <connection from="G0H0" to="H0I0" fromLane="0" toLane="0" via=":H0_4_0" dir="s" state="M"/>
    <connection from="G0H0" to="H0H1" fromLane="0" toLane="0" via=":H0_5_0" dir="l" state="m"/>
    <connection from="G1F1" to="F1F2" fromLane="0" toLane="0" via=":F1_3_0" dir="r" state="m"/>
    <connection from="G1F1" to="F1E1" fromLane="0" toLane="0" via=":F1_4_0" dir="s" state="m"/>
    <connection from="G1F1" to="F1F0" fromLane="0" toLane="0" via=":F1_5_0" dir="l" state="m"/>
    <connection from="G1G0" to="G0F0" fromLane="0" toLane="0" via=":G0_0_0" dir="r" state="m"/>
    <connection from="G1G0" to="G0H0" fromLane="0" toLane="0" via=":G0_1_0" dir="l" state="m"/>
    <connection from="G1G2" to="G2H2" fromLane="0" toLane="0" via=":G2_6_0" dir="r" state="M"/>
    <connection from="G1G2" to="G2G3" fromLane="0" toLane="0" via=":G2_7_0" dir="s" state="M"/>
    <connection from="G1G2" to="G2F2" fromLane="0" toLane="0" via=":G2_8_0" dir="l" state="m"/>
    <connection from="G1H1" to="H1H0" fromLane="0" toLane="0" via=":H1_9_0" dir="r" state="m"/>
    <connection from="G1H1" to="H1I1" fromLane="0" toLane="0" via=":H1_10_0" dir="s" state="m"/>
    <connection from="G1H1" to="H1H2" fromLane="0" toLane="0" via=":H1_11_0" dir="l" state="m"/>
    <connection from="G2F2" to="F2F3" fromLane="0" toLane="0" via=":F2_3_0" dir="r" state="m"/>
    <connection from="G2F2" to="F2E2" fromLane="0" toLane="0" via=":F2_4_0" dir="s" state="m"/>
    <connection from="G2F2" to="F2F1" fromLane="0" toLane="0" via=":F2_5_0" dir="l" state="m"/>
    <connection from="G2G1" to="G1F1" fromLane="0" toLane="0" via=":G1_0_0" dir="r" state="M"/>
    <connection from="G2G1" to="G1G0" fromLane="0" toLane="0" via=":G1_1_0" dir="s" state="M"/>
    <connection from="G2G1" to="G1H1" fromLane="0" toLane="0" via=":G1_2_0" dir="l" state="m"/>
    <connection from="G2G3" to="G3H3" fromLane="0" toLane="0" via=":G3_6_0" dir="r" state="M"/>
    <connection from="G2G3" to="G3G4" fromLane="0" toLane="0" via=":G3_7_0" dir="s" state="M"/>
    <connection from="G2G3" to="G3F3" fromLane="0" toLane="0" via=":G3_8_0" dir="l" state="m"/>
    <connection from="G2H2" to="H2H1" fromLane="0" toLane="0" via=":H2_9_0" dir="r" state="m"/>
    <connection from="G2H2" to="H2I2" fromLane="0" toLane="0" via=":H2_10_0" dir="s" state="m"/>
    <connection from="G2H2" to="H2H3" fromLane="0" toLane="0" via=":H2_11_0" dir="l" state="m"/>
    <connection from="G3F3" to="F3F4" fromLane="0" toLane="0" via=":F3_3_0" dir="r" state="m"/>
    <connection from="G3F3" to="F3E3" fromLane="0" toLane="0" via=":F3_4_0" dir="s" state="m"/>
    <connection from="G3F3" to="F3F2" fromLane="0" toLane="0" via=":F3_5_0" dir="l" state="m"/>
    <connection from="G3G2" to="G2F2" fromLane="0" toLane="0" via=":G2_0_0" dir="r" state="M"/>
    <connection from="G3G2" to="G2G1" fromLane="0" toLane="0" via=":G2_1_0" dir="s" state="M"/>
    <connection from="G3G2" to="G2H2" fromLane="0" toLane="0" via=":G2_2_0" dir="l" state="m"/>
    <connection from="G3G4" to="G4H4" fromLane="0" toLane="0" via=":G4_6_0" dir="r" state="M"/>
    <connection from="G3G4" to="G4G5" fromLane="0" toLane="0" via=":G4_7_0" dir="s" state="M"/>
    <connection from="G3G4" to="G4F4" fromLane="0" toLane="0" via=":G4_8_0" dir="l" state="m"/>
    <connection from="G3H3" to="H3H2" fromLane="0" toLane="0" via=":H3_9_0" dir="r" state="m"/>
    <connection from="G3H3" to="H3I3" fromLane="0" toLane="0" via=":H3_10_0" dir="s" state="m"/>
    <connection from="G3H3" to="H3H4" fromLane="0" toLane="0" via=":H3_11_0" dir="l" state="m"/>
    <connection from="G4F4" to="F4F5" fromLane="0" toLane="0" via=":F4_3_0" dir="r" state="m"/>
    <connection from="G4F4" to="F4E4" fromLane="0" toLane="0" via=":F4_4_0" dir="s" state="m"/>
    <connection from="G4F4" to="F4F3" fromLane="0" toLane="0" via=":F4_5_0" dir="l" state="m"/>
    <connection from="G4G3" to="G3F3" fromLane="0" toLane="0" via=":G3_0_0" dir="r" state="M"/>
    <connection from="G4G3" to="G3G2" fromLane="0" toLane="0" via=":G3_1_0" dir="s" state="M"/>
    <connection from="G4G3" to="G3H3" fromLane="0" toLane="0" via=":G3_2_0" dir="l" state="m"/>
    <connection from="G4G5" to="G5H5" fromLane="0" toLane="0" via=":G5_6_0" dir="r" state="M"/>
    <connection from="G4G5" to="G5G6" fromLane="0" toLane="0" via=":G5_7_0" dir="s" state="M"/>
    <connection from="G4G5" to="G5F5" fromLane="0" toLane="0" via=":G5_8_0" dir="l" state="m"/>
    <connection from="G4H4" to="H4H3" fromLane="0" toLane="0" via=":H4_9_0" dir="r" state="m"/>
    <connection from="G4H4" to="H4I4" fromLane="0" toLane="0" via=":H4_10_0" dir="s" state="m"/>
    <connection from="G4H4" to="H4H5" fromLane="0" toLane="0" via=":H4_11_0" dir="l" state="m"/>
    <connection from="G5F5" to="F5F6" fromLane="0" toLane="0" via=":F5_3_0" dir="r" state="m"/>
    <connection from="G5F5" to="F5E5" fromLane="0" toLane="0" via=":F5_4_0" dir="s" state="m"/>
    <connection from="G5F5" to="F5F4" fromLane="0" toLane="0" via=":F5_5_0" dir="l" state="m"/>
    <connection from="G5G4" to="G4F4" fromLane="0" toLane="0" via=":G4_0_0" dir="r" state="M"/>
    <connection from="G5G4" to="G4G3" fromLane="0" toLane="0" via=":G4_1_0" dir="s" state="M"/>
    <connection from="G5G4" to="G4H4" fromLane="0" toLane="0" via=":G4_2_0" dir="l" state="m"/>
    <connection from="G5G6" to="G6H6" fromLane="0" toLane="0" via=":G6_6_0" dir="r" state="M"/>
    <connection from="G5G6" to="G6G7" fromLane="0" toLane="0" via=":G6_7_0" dir="s" state="M"/>
    <connection from="G5G6" to="G6F6" fromLane="0" toLane="0" via=":G6_8_0" dir="l" state="m"/>
    <connection from="G5H5" to="H5H4" fromLane="0" toLane="0" via=":H5_9_0" dir="r" state="m"/>
    <connection from="G5H5" to="H5I5" fromLane="0" toLane="0" via=":H5_10_0" dir="s" state="m"/>
    <connection from="G5H5" to="H5H6" fromLane="0" toLane="0" via=":H5_11_0" dir="l" state="m"/>
    <connection from="G6F6" to="F6F7" fromLane="0" toLane="0" via=":F6_3_0" dir="r" state="m"/>
    <connection from="G6F6" to="F6E6" fromLane="0" toLane="0" via=":F6_4_0" dir="s" state="m"/>
    <connection from="G6F6" to="F6F5" fromLane="0" toLane="0" via=":F6_5_0" dir="l" state="m"/>
    <connection from="G6G5" to="G5F5" fromLane="0" toLane="0" via=":G5_0_0" dir="r" state="M"/>
    <connection from="G6G5" to="G5G4" fromLane="0" toLane="0" via=":G5_1_0" dir="s" state="M"/>
    <connection from="G6G5" to="G5H5" fromLane="0" toLane="0" via=":G5_2_0" dir="l" state="m"/>
    <connection from="G6G7" to="G7H7" fromLane="0" toLane="0" via=":G7_6_0" dir="r" state="M"/>
    <connection from="G6G7" to="G7G8" fromLane="0" toLane="0" via=":G7_7_0" dir="s" state="M"/>
    <connection from="G6G7" to="G7F7" fromLane="0" toLane="0" via=":G7_8_0" dir="l" state="m"/>
    <connection from="G6H6" to="H6H5" fromLane="0" toLane="0" via=":H6_9_0" dir="r" state="m"/>
    <connection from="G6H6" to="H6I6" fromLane="0" toLane="0" via=":H6_10_0" dir="s" state="m"/>
    <connection from="G6H6" to="H6H7" fromLane="0" toLane="0" via=":H6_11_0" dir="l" state="m"/>
    <connection from="G7F7" to="F7F8" fromLane="0" toLane="0" via=":F7_3_0" dir="r" state="m"/>
    <connection from="G7F7" to="F7E7" fromLane="0" toLane="0" via=":F7_4_0" dir="s" state="m"/>
    <connection from="G7F7" to="F7F6" fromLane="0" toLane="0" via=":F7_5_0" dir="l" state="m"/>
    <connection from="G7G6" to="G6F6" fromLane="0" toLane="0" via=":G6_0_0" dir="r" state="M"/>
    <connection from="G7G6" to="G6G5" fromLane="0" toLane="0" via=":G6_1_0" dir="s" state="M"/>
    <connection from="G7G6" to="G6H6" fromLane="0" toLane="0" via=":G6_2_0" dir="l" state="m"/>
    <connection from="G7G8" to="G8H8" fromLane="0" toLane="0" via=":G8_2_0" dir="r" state="m"/>
    <connection from="G7G8" to="G8F8" fromLane="0" toLane="0" via=":G8_3_0" dir="l" state="m"/>
    <connection from="G7H7" to="H7H6" fromLane="0" toLane="0" via=":H7_9_0" dir="r" state="m"/>
    <connection from="G7H7" to="H7I7" fromLane="0" toLane="0" via=":H7_10_0" dir="s" state="m"/>
    <connection from="G7H7" to="H7H8" fromLane="0" toLane="0" via=":H7_11_0" dir="l" state="m"/>
    <connection from="G8F8" to="F8E8" fromLane="0" toLane="0" via=":F8_0_0" dir="s" state="M"/>
    <connection from="G8F8" to="F8F7" fromLane="0" toLane="0" via=":F8_1_0" dir="l" state="m"/>
    <connection from="G8G7" to="G7F7" fromLane="0" toLane="0" via=":G7_0_0" dir="r" state="M"/>
    <connection from="G8G7" to="G7G6" fromLane="0" toLane="0" via=":G7_1_0" dir="s" state="M"/>
    <connection from="G8G7" to="G7H7" fromLane="0" toLane="0" via=":G7_2_0" dir="l" state="m"/>
    <connection from="G8H8" to="H8H7" fromLane="0" toLane="0" via=":H8_4_0" dir="r" state="M"/>
    <connection from="G8H8" to="H8I8" fromLane="0" toLane="0" via=":H8_5_0" dir="s" state="M"/>
    <connection from="H0G0" to="G0G1" fromLane="0" toLane="0" via=":G0_2_0" dir="r" state="M"/>
    <connection from="H0G0" to="G0F0" fromLane="0" toLane="0" via=":G0_3_0" dir="s" state="M"/>
    <connection from="H0H1" to="H1I1" fromLane="0" toLane="0" via=":H1_6_0" dir="r" state="M"/>
    <connection from="H0H1" to="H1H2" fromLane="0" toLane="0" via=":H1_7_0" dir="s" state="M"/>
    <connection from="H0H1" to="H1G1" fromLane="0" toLane="0" via=":H1_8_0" dir="l" state="m"/>
    <connection from="H0I0" to="I0I1" fromLane="0" toLane="0" via=":I0_1_0" dir="l" state="M"/>
    <connection from="H1G1" to="G1G2" fromLane="0" toLane="0" via=":G1_3_0" dir="r" state="m"/>
    <connection from="H1G1" to="G1F1" fromLane="0" toLane="0" via=":G1_4_0" dir="s" state="m"/>
    <connection from="H1G1" to="G1G0" fromLane="0" toLane="0" via=":G1_5_0" dir="l" state="m"/>
    <connection from="H1H0" to="H0G0" fromLane="0" toLane="0" via=":H0_0_0" dir="r" state="m"/>
    <connection from="H1H0" to="H0I0" fromLane="0" toLane="0" via=":H0_1_0" dir="l" state="m"/>
    <connection from="H1H2" to="H2I2" fromLane="0" toLane="0" via=":H2_6_0" dir="r" state="M"/>
    <connection from="H1H2" to="H2H3" fromLane="0" toLane="0" via=":H2_7_0" dir="s" state="M"/>
    <connection from="H1H2" to="H2G2" fromLane="0" toLane="0" via=":H2_8_0" dir="l" state="m"/>
    <connection from="H1I1" to="I1I0" fromLane="0" toLane="0" via=":I1_4_0" dir="r" state="m"/>
    <connection from="H1I1" to="I1I2" fromLane="0" toLane="0" via=":I1_5_0" dir="l" state="m"/>
    <connection from="H2G2" to="G2G3" fromLane="0" toLane="0" via=":G2_3_0" dir="r" state="m"/>
    <connection from="H2G2" to="G2F2" fromLane="0" toLane="0" via=":G2_4_0" dir="s" state="m"/>
    <connection from="H2G2" to="G2G1" fromLane="0" toLane="0" via=":G2_5_0" dir="l" state="m"/>
    <connection from="H2H1" to="H1G1" fromLane="0" toLane="0" via=":H1_0_0" dir="r" state="M"/>
    <connection from="H2H1" to="H1H0" fromLane="0" toLane="0" via=":H1_1_0" dir="s" state="M"/>
    <connection from="H2H1" to="H1I1" fromLane="0" toLane="0" via=":H1_2_0" dir="l" state="m"/>
    <connection from="H2H3" to="H3I3" fromLane="0" toLane="0" via=":H3_6_0" dir="r" state="M"/>
    <connection from="H2H3" to="H3H4" fromLane="0" toLane="0" via=":H3_7_0" dir="s" state="M"/>
    <connection from="H2H3" to="H3G3" fromLane="0" toLane="0" via=":H3_8_0" dir="l" state="m"/>
    <connection from="H2I2" to="I2I1" fromLane="0" toLane="0" via=":I2_4_0" dir="r" state="m"/>
    <connection from="H2I2" to="I2I3" fromLane="0" toLane="0" via=":I2_5_0" dir="l" state="m"/>
    <connection from="H3G3" to="G3G4" fromLane="0" toLane="0" via=":G3_3_0" dir="r" state="m"/>
    <connection from="H3G3" to="G3F3" fromLane="0" toLane="0" via=":G3_4_0" dir="s" state="m"/>
    <connection from="H3G3" to="G3G2" fromLane="0" toLane="0" via=":G3_5_0" dir="l" state="m"/>
    <connection from="H3H2" to="H2G2" fromLane="0" toLane="0" via=":H2_0_0" dir="r" state="M"/>
    <connection from="H3H2" to="H2H1" fromLane="0" toLane="0" via=":H2_1_0" dir="s" state="M"/>
    <connection from="H3H2" to="H2I2" fromLane="0" toLane="0" via=":H2_2_0" dir="l" state="m"/>
    <connection from="H3H4" to="H4I4" fromLane="0" toLane="0" via=":H4_6_0" dir="r" state="M"/>
    <connection from="H3H4" to="H4H5" fromLane="0" toLane="0" via=":H4_7_0" dir="s" state="M"/>
    <connection from="H3H4" to="H4G4" fromLane="0" toLane="0" via=":H4_8_0" dir="l" state="m"/>
    <connection from="H3I3" to="I3I2" fromLane="0" toLane="0" via=":I3_4_0" dir="r" state="m"/>
    <connection from="H3I3" to="I3I4" fromLane="0" toLane="0" via=":I3_5_0" dir="l" state="m"/>
    <connection from="H4G4" to="G4G5" fromLane="0" toLane="0" via=":G4_3_0" dir="r" state="m"/>
    <connection from="H4G4" to="G4F4" fromLane="0" toLane="0" via=":G4_4_0" dir="s" state="m"/>
    <connection from="H4G4" to="G4G3" fromLane="0" toLane="0" via=":G4_5_0" dir="l" state="m"/>
    <connection from="H4H3" to="H3G3" fromLane="0" toLane="0" via=":H3_0_0" dir="r" state="M"/>
    <connection from="H4H3" to="H3H2" fromLane="0" toLane="0" via=":H3_1_0" dir="s" state="M"/>
    <connection from="H4H3" to="H3I3" fromLane="0" toLane="0" via=":H3_2_0" dir="l" state="m"/>
    <connection from="H4H5" to="H5I5" fromLane="0" toLane="0" via=":H5_6_0" dir="r" state="M"/>
    <connection from="H4H5" to="H5H6" fromLane="0" toLane="0" via=":H5_7_0" dir="s" state="M"/>
    <connection from="H4H5" to="H5G5" fromLane="0" toLane="0" via=":H5_8_0" dir="l" state="m"/>
    <connection from="H4I4" to="I4I3" fromLane="0" toLane="0" via=":I4_4_0" dir="r" state="m"/>
    <connection from="H4I4" to="I4I5" fromLane="0" toLane="0" via=":I4_5_0" dir="l" state="m"/>
    <connection from="H5G5" to="G5G6" fromLane="0" toLane="0" via=":G5_3_0" dir="r" state="m"/>
    <connection from="H5G5" to="G5F5" fromLane="0" toLane="0" via=":G5_4_0" dir="s" state="m"/>
    <connection from="H5G5" to="G5G4" fromLane="0" toLane="0" via=":G5_5_0" dir="l" state="m"/>
    <connection from="H5H4" to="H4G4" fromLane="0" toLane="0" via=":H4_0_0" dir="r" state="M"/>
    <connection from="H5H4" to="H4H3" fromLane="0" toLane="0" via=":H4_1_0" dir="s" state="M"/>
    <connection from="H5H4" to="H4I4" fromLane="0" toLane="0" via=":H4_2_0" dir="l" state="m"/>
    <connection from="H5H6" to="H6I6" fromLane="0" toLane="0" via=":H6_6_0" dir="r" state="M"/>
    <connection from="H5H6" to="H6H7" fromLane="0" toLane="0" via=":H6_7_0" dir="s" state="M"/>
    <connection from="H5H6" to="H6G6" fromLane="0" toLane="0" via=":H6_8_0" dir="l" state="m"/>
    <connection from="H5I5" to="I5I4" fromLane="0" toLane="0" via=":I5_4_0" dir="r" state="m"/>
    <connection from="H5I5" to="I5I6" fromLane="0" toLane="0" via=":I5_5_0" dir="l" state="m"/>
    <connection from="H6G6" to="G6G7" fromLane="0" toLane="0" via=":G6_3_0" dir="r" state="m"/>
    <connection from="H6G6" to="G6F6" fromLane="0" toLane="0" via=":G6_4_0" dir="s" state="m"/>
    <connection from="H6G6" to="G6G5" fromLane="0" toLane="0" via=":G6_5_0" dir="l" state="m"/>
    <connection from="H6H5" to="H5G5" fromLane="0" toLane="0" via=":H5_0_0" dir="r" state="M"/>
    <connection from="H6H5" to="H5H4" fromLane="0" toLane="0" via=":H5_1_0" dir="s" state="M"/>
    <connection from="H6H5" to="H5I5" fromLane="0" toLane="0" via=":H5_2_0" dir="l" state="m"/>
    <connection from="H6H7" to="H7I7" fromLane="0" toLane="0" via=":H7_6_0" dir="r" state="M"/>
    <connection from="H6H7" to="H7H8" fromLane="0" toLane="0" via=":H7_7_0" dir="s" state="M"/>
    <connection from="H6H7" to="H7G7" fromLane="0" toLane="0" via=":H7_8_0" dir="l" state="m"/>
    <connection from="H6I6" to="I6I5" fromLane="0" toLane="0" via=":I6_4_0" dir="r" state="m"/>
    <connection from="H6I6" to="I6I7" fromLane="0" toLane="0" via=":I6_5_0" dir="l" state="m"/>
    <connection from="H7G7" to="G7G8" fromLane="0" toLane="0" via=":G7_3_0" dir="r" state="m"/>
    <connection from="H7G7" to="G7F7" fromLane="0" toLane="0" via=":G7_4_0" dir="s" state="m"/>
    <connection from="H7G7" to="G7G6" fromLane="0" toLane="0" via=":G7_5_0" dir="l" state="m"/>
    <connection from="H7H6" to="H6G6" fromLane="0" toLane="0" via=":H6_0_0" dir="r" state="M"/>
    <connection from="H7H6" to="H6H5" fromLane="0" toLane="0" via=":H6_1_0" dir="s" state="M"/>
    <connection from="H7H6" to="H6I6" fromLane="0" toLane="0" via=":H6_2_0" dir="l" state="m"/>
    <connection from="H7H8" to="H8I8" fromLane="0" toLane="0" via=":H8_2_0" dir="r" state="m"/>
    <connection from="H7H8" to="H8G8" fromLane="0" toLane="0" via=":H8_3_0" dir="l" state="m"/>
    <connection from="H7I7" to="I7I6" fromLane="0" toLane="0" via=":I7_4_0" dir="r" state="m"/>
    <connection from="H7I7" to="I7I8" fromLane="0" toLane="0" via=":I7_5_0" dir="l" state="m"/>
    <connection from="H8G8" to="G8F8" fromLane="0" toLane="0" via=":G8_0_0" dir="s" state="M"/>
    <connection from="H8G8" to="G8G7" fromLane="0" toLane="0" via=":G8_1_0" dir="l" state="m"/>
    <connection from="H8H7" to="H7G7" fromLane="0" toLane="0" via=":H7_0_0" dir="r" state="M"/>
    <connection from="H8H7" to="H7H6" fromLane="0" toLane="0" via=":H7_1_0" dir="s" state="M"/>
    <connection from="H8H7" to="H7I7" fromLane="0" toLane="0" via=":H7_2_0" dir="l" state="m"/>
    <connection from="H8I8" to="I8I7" fromLane="0" toLane="0" via=":I8_1_0" dir="r" state="M"/>
    <connection from="I0H0" to="H0H1" fromLane="0" toLane="0" via=":H0_2_0" dir="r" state="M"/>
    <connection from="I0H0" to="H0G0" fromLane="0" toLane="0" via=":H0_3_0" dir="s" state="M"/>
    <connection from="I0I1" to="I1I2" fromLane="0" toLane="0" via=":I1_2_0" dir="s" state="M"/>
    <connection from="I0I1" to="I1H1" fromLane="0" toLane="0" via=":I1_3_0" dir="l" state="m"/>
    <connection from="I1H1" to="H1H2" fromLane="0" toLane="0" via=":H1_3_0" dir="r" state="m"/>
    <connection from="I1H1" to="H1G1" fromLane="0" toLane="0" via=":H1_4_0" dir="s" state="m"/>
    <connection from="I1H1" to="H1H0" fromLane="0" toLane="0" via=":H1_5_0" dir="l" state="m"/>
    <connection from="I1I0" to="I0H0" fromLane="0" toLane="0" via=":I0_0_0" dir="r" state="M"/>
    <connection from="I1I2" to="I2I3" fromLane="0" toLane="0" via=":I2_2_0" dir="s" state="M"/>
    <connection from="I1I2" to="I2H2" fromLane="0" toLane="0" via=":I2_3_0" dir="l" state="m"/>
    <connection from="I2H2" to="H2H3" fromLane="0" toLane="0" via=":H2_3_0" dir="r" state="m"/>
    <connection from="I2H2" to="H2G2" fromLane="0" toLane="0" via=":H2_4_0" dir="s" state="m"/>
    <connection from="I2H2" to="H2H1" fromLane="0" toLane="0" via=":H2_5_0" dir="l" state="m"/>
    <connection from="I2I1" to="I1H1" fromLane="0" toLane="0" via=":I1_0_0" dir="r" state="M"/>
    <connection from="I2I1" to="I1I0" fromLane="0" toLane="0" via=":I1_1_0" dir="s" state="M"/>
    <connection from="I2I3" to="I3I4" fromLane="0" toLane="0" via=":I3_2_0" dir="s" state="M"/>
    <connection from="I2I3" to="I3H3" fromLane="0" toLane="0" via=":I3_3_0" dir="l" state="m"/>
    <connection from="I3H3" to="H3H4" fromLane="0" toLane="0" via=":H3_3_0" dir="r" state="m"/>
    <connection from="I3H3" to="H3G3" fromLane="0" toLane="0" via=":H3_4_0" dir="s" state="m"/>
    <connection from="I3H3" to="H3H2" fromLane="0" toLane="0" via=":H3_5_0" dir="l" state="m"/>
    <connection from="I3I2" to="I2H2" fromLane="0" toLane="0" via=":I2_0_0" dir="r" state="M"/>
    <connection from="I3I2" to="I2I1" fromLane="0" toLane="0" via=":I2_1_0" dir="s" state="M"/>
    <connection from="I3I4" to="I4I5" fromLane="0" toLane="0" via=":I4_2_0" dir="s" state="M"/>
    <connection from="I3I4" to="I4H4" fromLane="0" toLane="0" via=":I4_3_0" dir="l" state="m"/>
    <connection from="I4H4" to="H4H5" fromLane="0" toLane="0" via=":H4_3_0" dir="r" state="m"/>
    <connection from="I4H4" to="H4G4" fromLane="0" toLane="0" via=":H4_4_0" dir="s" state="m"/>
    <connection from="I4H4" to="H4H3" fromLane="0" toLane="0" via=":H4_5_0" dir="l" state="m"/>
    <connection from="I4I3" to="I3H3" fromLane="0" toLane="0" via=":I3_0_0" dir="r" state="M"/>
    <connection from="I4I3" to="I3I2" fromLane="0" toLane="0" via=":I3_1_0" dir="s" state="M"/>
    <connection from="I4I5" to="I5I6" fromLane="0" toLane="0" via=":I5_2_0" dir="s" state="M"/>
    <connection from="I4I5" to="I5H5" fromLane="0" toLane="0" via=":I5_3_0" dir="l" state="m"/>
    <connection from="I5H5" to="H5H6" fromLane="0" toLane="0" via=":H5_3_0" dir="r" state="m"/>
    <connection from="I5H5" to="H5G5" fromLane="0" toLane="0" via=":H5_4_0" dir="s" state="m"/>
    <connection from="I5H5" to="H5H4" fromLane="0" toLane="0" via=":H5_5_0" dir="l" state="m"/>
    <connection from="I5I4" to="I4H4" fromLane="0" toLane="0" via=":I4_0_0" dir="r" state="M"/>
    <connection from="I5I4" to="I4I3" fromLane="0" toLane="0" via=":I4_1_0" dir="s" state="M"/>
    <connection from="I5I6" to="I6I7" fromLane="0" toLane="0" via=":I6_2_0" dir="s" state="M"/>
    <connection from="I5I6" to="I6H6" fromLane="0" toLane="0" via=":I6_3_0" dir="l" state="m"/>
    <connection from="I6H6" to="H6H7" fromLane="0" toLane="0" via=":H6_3_0" dir="r" state="m"/>
    <connection from="I6H6" to="H6G6" fromLane="0" toLane="0" via=":H6_4_0" dir="s" state="m"/>
    <connection from="I6H6" to="H6H5" fromLane="0" toLane="0" via=":H6_5_0" dir="l" state="m"/>
    <connection from="I6I5" to="I5H5" fromLane="0" toLane="0" via=":I5_0_0" dir="r" state="M"/>
    <connection from="I6I5" to="I5I4" fromLane="0" toLane="0" via=":I5_1_0" dir="s" state="M"/>
    <connection from="I6I7" to="I7I8" fromLane="0" toLane="0" via=":I7_2_0" dir="s" state="M"/>
    <connection from="I6I7" to="I7H7" fromLane="0" toLane="0" via=":I7_3_0" dir="l" state="m"/>
    <connection from="I7H7" to="H7H8" fromLane="0" toLane="0" via=":H7_3_0" dir="r" state="m"/>
    <connection from="I7H7" to="H7G7" fromLane="0" toLane="0" via=":H7_4_0" dir="s" state="m"/>
    <connection from="I7H7" to="H7H6" fromLane="0" toLane="0" via=":H7_5_0" dir="l" state="m"/>
    <connection from="I7I6" to="I6H6" fromLane="0" toLane="0" via=":I6_0_0" dir="r" state="M"/>
    <connection from="I7I6" to="I6I5" fromLane="0" toLane="0" via=":I6_1_0" dir="s" state="M"/>
    <connection from="I7I8" to="I8H8" fromLane="0" toLane="0" via=":I8_0_0" dir="l" state="M"/>
    <connection from="I8H8" to="H8G8" fromLane="0" toLane="0" via=":H8_0_0" dir="s" state="M"/>
    <connection from="I8H8" to="H8H7" fromLane="0" toLane="0" via=":H8_1_0" dir="l" state="m"/>
    <connection from="I8I7" to="I7H7" fromLane="0" toLane="0" via=":I7_0_0" dir="r" state="M"/>
    <connection from="I8I7" to="I7I6" fromLane="0" toLane="0" via=":I7_1_0" dir="s" state="M"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_1" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1B1" fromLane="0" toLane="0" via=":A1_6_0" dir="l" state="m"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_2" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_3" to="A1A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_1" to="A2B2" fromLane="0" toLane="0" via=":A2_6_0" dir="l" state="m"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_2" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_3" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_4" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_5" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_1" to="A3B3" fromLane="0" toLane="0" via=":A3_6_0" dir="l" state="m"/>
    <connection from=":A3_6" to="A3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_2" to="A3A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_3" to="A3A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_4" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_5" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_1" to="A4B4" fromLane="0" toLane="0" via=":A4_6_0" dir="l" state="m"/>
    <connection from=":A4_6" to="A4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_2" to="A4A5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_3" to="A4A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_4" to="A4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_5" to="A4A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_0" to="A5A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_1" to="A5B5" fromLane="0" toLane="0" via=":A5_6_0" dir="l" state="m"/>
    <connection from=":A5_6" to="A5B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A5_2" to="A5A6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A5_3" to="A5A4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A5_4" to="A5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A5_5" to="A5A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A6_0" to="A6A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A6_1" to="A6B6" fromLane="0" toLane="0" via=":A6_6_0" dir="l" state="m"/>
    <connection from=":A6_6" to="A6B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A6_2" to="A6A7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A6_3" to="A6A5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A6_4" to="A6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A6_5" to="A6A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A7_0" to="A7A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A7_1" to="A7B7" fromLane="0" toLane="0" via=":A7_6_0" dir="l" state="m"/>
    <connection from=":A7_6" to="A7B7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A7_2" to="A7A8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A7_3" to="A7A6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A7_4" to="A7B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A7_5" to="A7A8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A8_0" to="A8A7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A8_1" to="A8B8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_4" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="0" via=":B0_6_0" dir="l" state="m"/>
    <connection from=":B0_6" to="B0B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="0" via=":B1_12_0" dir="l" state="m"/>
    <connection from=":B1_12" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_6" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="0" via=":B1_13_0" dir="l" state="m"/>
    <connection from=":B1_13" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_9" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="0" via=":B2_12_0" dir="l" state="m"/>
    <connection from=":B2_12" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_7" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_8" to="B2A2" fromLane="0" toLane="0" via=":B2_13_0" dir="l" state="m"/>
    <connection from=":B2_13" to="B2A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_2" to="B3C3" fromLane="0" toLane="0" via=":B3_12_0" dir="l" state="m"/>
    <connection from=":B3_12" to="B3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_6" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_7" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_8" to="B3A3" fromLane="0" toLane="0" via=":B3_13_0" dir="l" state="m"/>
    <connection from=":B3_13" to="B3A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_11" to="B3B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_2" to="B4C4" fromLane="0" toLane="0" via=":B4_12_0" dir="l" state="m"/>
    <connection from=":B4_12" to="B4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_3" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_5" to="B4B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_6" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_7" to="B4B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_8" to="B4A4" fromLane="0" toLane="0" via=":B4_13_0" dir="l" state="m"/>
    <connection from=":B4_13" to="B4A4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_9" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_10" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_11" to="B4B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_0" to="B5A5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_2" to="B5C5" fromLane="0" toLane="0" via=":B5_12_0" dir="l" state="m"/>
    <connection from=":B5_12" to="B5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_3" to="B5B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_4" to="B5A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_5" to="B5B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_6" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_7" to="B5B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_8" to="B5A5" fromLane="0" toLane="0" via=":B5_13_0" dir="l" state="m"/>
    <connection from=":B5_13" to="B5A5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_9" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_10" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_11" to="B5B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_0" to="B6A6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_1" to="B6B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_2" to="B6C6" fromLane="0" toLane="0" via=":B6_12_0" dir="l" state="m"/>
    <connection from=":B6_12" to="B6C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_3" to="B6B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_4" to="B6A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_5" to="B6B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_6" to="B6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_7" to="B6B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_8" to="B6A6" fromLane="0" toLane="0" via=":B6_13_0" dir="l" state="m"/>
    <connection from=":B6_13" to="B6A6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_9" to="B6B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_10" to="B6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_11" to="B6B7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B7_0" to="B7A7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_1" to="B7B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_2" to="B7C7" fromLane="0" toLane="0" via=":B7_12_0" dir="l" state="m"/>
    <connection from=":B7_12" to="B7C7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B7_3" to="B7B8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_4" to="B7A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_5" to="B7B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B7_6" to="B7C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_7" to="B7B8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_8" to="B7A7" fromLane="0" toLane="0" via=":B7_13_0" dir="l" state="m"/>
    <connection from=":B7_13" to="B7A7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B7_9" to="B7B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_10" to="B7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_11" to="B7B8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B8_0" to="B8A8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B8_1" to="B8B7" fromLane="0" toLane="0" via=":B8_6_0" dir="l" state="m"/>
    <connection from=":B8_6" to="B8B7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B8_2" to="B8C8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B8_3" to="B8A8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B8_4" to="B8B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B8_5" to="B8C8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_3" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_4" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0C1" fromLane="0" toLane="0" via=":C0_6_0" dir="l" state="m"/>
    <connection from=":C0_6" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_2" to="C1D1" fromLane="0" toLane="0" via=":C1_12_0" dir="l" state="m"/>
    <connection from=":C1_12" to="C1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_4" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_6" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_8" to="C1B1" fromLane="0" toLane="0" via=":C1_13_0" dir="l" state="m"/>
    <connection from=":C1_13" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_9" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_10" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_2" to="C2D2" fromLane="0" toLane="0" via=":C2_12_0" dir="l" state="m"/>
    <connection from=":C2_12" to="C2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_4" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_6" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_7" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_8" to="C2B2" fromLane="0" toLane="0" via=":C2_13_0" dir="l" state="m"/>
    <connection from=":C2_13" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_9" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_10" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_2" to="C3D3" fromLane="0" toLane="0" via=":C3_12_0" dir="l" state="m"/>
    <connection from=":C3_12" to="C3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_3" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_4" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_5" to="C3C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_6" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_7" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_8" to="C3B3" fromLane="0" toLane="0" via=":C3_13_0" dir="l" state="m"/>
    <connection from=":C3_13" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_9" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_10" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_11" to="C3C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_2" to="C4D4" fromLane="0" toLane="0" via=":C4_12_0" dir="l" state="m"/>
    <connection from=":C4_12" to="C4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_3" to="C4C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_4" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_5" to="C4C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_6" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_7" to="C4C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_8" to="C4B4" fromLane="0" toLane="0" via=":C4_13_0" dir="l" state="m"/>
    <connection from=":C4_13" to="C4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_9" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_10" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_11" to="C4C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_0" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_2" to="C5D5" fromLane="0" toLane="0" via=":C5_12_0" dir="l" state="m"/>
    <connection from=":C5_12" to="C5D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_3" to="C5C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_4" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_5" to="C5C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_6" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_7" to="C5C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_8" to="C5B5" fromLane="0" toLane="0" via=":C5_13_0" dir="l" state="m"/>
    <connection from=":C5_13" to="C5B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_9" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_10" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_11" to="C5C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_0" to="C6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_2" to="C6D6" fromLane="0" toLane="0" via=":C6_12_0" dir="l" state="m"/>
    <connection from=":C6_12" to="C6D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_3" to="C6C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_4" to="C6B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_5" to="C6C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_6" to="C6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_7" to="C6C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_8" to="C6B6" fromLane="0" toLane="0" via=":C6_13_0" dir="l" state="m"/>
    <connection from=":C6_13" to="C6B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_9" to="C6C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_10" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_11" to="C6C7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_0" to="C7B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_1" to="C7C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_2" to="C7D7" fromLane="0" toLane="0" via=":C7_12_0" dir="l" state="m"/>
    <connection from=":C7_12" to="C7D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_3" to="C7C8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_4" to="C7B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_5" to="C7C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_6" to="C7D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_7" to="C7C8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_8" to="C7B7" fromLane="0" toLane="0" via=":C7_13_0" dir="l" state="m"/>
    <connection from=":C7_13" to="C7B7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_9" to="C7C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_10" to="C7D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_11" to="C7C8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C8_0" to="C8B8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_1" to="C8C7" fromLane="0" toLane="0" via=":C8_6_0" dir="l" state="m"/>
    <connection from=":C8_6" to="C8C7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C8_2" to="C8D8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C8_3" to="C8B8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C8_4" to="C8C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C8_5" to="C8D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0E0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_2" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_3" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_4" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_5" to="D0D1" fromLane="0" toLane="0" via=":D0_6_0" dir="l" state="m"/>
    <connection from=":D0_6" to="D0D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_2" to="D1E1" fromLane="0" toLane="0" via=":D1_12_0" dir="l" state="m"/>
    <connection from=":D1_12" to="D1E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_6" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_7" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_8" to="D1C1" fromLane="0" toLane="0" via=":D1_13_0" dir="l" state="m"/>
    <connection from=":D1_13" to="D1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_9" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_10" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_11" to="D1D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_2" to="D2E2" fromLane="0" toLane="0" via=":D2_12_0" dir="l" state="m"/>
    <connection from=":D2_12" to="D2E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_4" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_5" to="D2D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_6" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_7" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_8" to="D2C2" fromLane="0" toLane="0" via=":D2_13_0" dir="l" state="m"/>
    <connection from=":D2_13" to="D2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_9" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_10" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_11" to="D2D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_2" to="D3E3" fromLane="0" toLane="0" via=":D3_12_0" dir="l" state="m"/>
    <connection from=":D3_12" to="D3E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_3" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_4" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_5" to="D3D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_6" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_7" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_8" to="D3C3" fromLane="0" toLane="0" via=":D3_13_0" dir="l" state="m"/>
    <connection from=":D3_13" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_9" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_10" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_11" to="D3D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_2" to="D4E4" fromLane="0" toLane="0" via=":D4_12_0" dir="l" state="m"/>
    <connection from=":D4_12" to="D4E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_3" to="D4D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_4" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_5" to="D4D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_6" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_7" to="D4D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_8" to="D4C4" fromLane="0" toLane="0" via=":D4_13_0" dir="l" state="m"/>
    <connection from=":D4_13" to="D4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_9" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_10" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_11" to="D4D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_0" to="D5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_1" to="D5D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_2" to="D5E5" fromLane="0" toLane="0" via=":D5_12_0" dir="l" state="m"/>
    <connection from=":D5_12" to="D5E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_3" to="D5D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_4" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_5" to="D5D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_6" to="D5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_7" to="D5D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_8" to="D5C5" fromLane="0" toLane="0" via=":D5_13_0" dir="l" state="m"/>
    <connection from=":D5_13" to="D5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_9" to="D5D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_10" to="D5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_11" to="D5D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_0" to="D6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_2" to="D6E6" fromLane="0" toLane="0" via=":D6_12_0" dir="l" state="m"/>
    <connection from=":D6_12" to="D6E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_3" to="D6D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_4" to="D6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_5" to="D6D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_6" to="D6E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_7" to="D6D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_8" to="D6C6" fromLane="0" toLane="0" via=":D6_13_0" dir="l" state="m"/>
    <connection from=":D6_13" to="D6C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_9" to="D6D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_10" to="D6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_11" to="D6D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D7_0" to="D7C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_1" to="D7D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_2" to="D7E7" fromLane="0" toLane="0" via=":D7_12_0" dir="l" state="m"/>
    <connection from=":D7_12" to="D7E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D7_3" to="D7D8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_4" to="D7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_5" to="D7D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D7_6" to="D7E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_7" to="D7D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_8" to="D7C7" fromLane="0" toLane="0" via=":D7_13_0" dir="l" state="m"/>
    <connection from=":D7_13" to="D7C7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D7_9" to="D7D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_10" to="D7E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_11" to="D7D8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D8_0" to="D8C8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D8_1" to="D8D7" fromLane="0" toLane="0" via=":D8_6_0" dir="l" state="m"/>
    <connection from=":D8_6" to="D8D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D8_2" to="D8E8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_3" to="D8C8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D8_4" to="D8D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_5" to="D8E8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_1" to="E0F0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_2" to="E0E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_3" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_4" to="E0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_5" to="E0E1" fromLane="0" toLane="0" via=":E0_6_0" dir="l" state="m"/>
    <connection from=":E0_6" to="E0E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_2" to="E1F1" fromLane="0" toLane="0" via=":E1_12_0" dir="l" state="m"/>
    <connection from=":E1_12" to="E1F1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_3" to="E1E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_4" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_5" to="E1E0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_6" to="E1F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_7" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_8" to="E1D1" fromLane="0" toLane="0" via=":E1_13_0" dir="l" state="m"/>
    <connection from=":E1_13" to="E1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_9" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_10" to="E1F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_11" to="E1E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_2" to="E2F2" fromLane="0" toLane="0" via=":E2_12_0" dir="l" state="m"/>
    <connection from=":E2_12" to="E2F2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_3" to="E2E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_4" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_5" to="E2E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_6" to="E2F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_7" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_8" to="E2D2" fromLane="0" toLane="0" via=":E2_13_0" dir="l" state="m"/>
    <connection from=":E2_13" to="E2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_9" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_10" to="E2F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_11" to="E2E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_2" to="E3F3" fromLane="0" toLane="0" via=":E3_12_0" dir="l" state="m"/>
    <connection from=":E3_12" to="E3F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_3" to="E3E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_4" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_5" to="E3E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_6" to="E3F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_7" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_8" to="E3D3" fromLane="0" toLane="0" via=":E3_13_0" dir="l" state="m"/>
    <connection from=":E3_13" to="E3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_9" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_10" to="E3F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_11" to="E3E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_2" to="E4F4" fromLane="0" toLane="0" via=":E4_12_0" dir="l" state="m"/>
    <connection from=":E4_12" to="E4F4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_3" to="E4E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_4" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_5" to="E4E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_6" to="E4F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_7" to="E4E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_8" to="E4D4" fromLane="0" toLane="0" via=":E4_13_0" dir="l" state="m"/>
    <connection from=":E4_13" to="E4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_9" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_10" to="E4F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_11" to="E4E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_0" to="E5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_1" to="E5E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_2" to="E5F5" fromLane="0" toLane="0" via=":E5_12_0" dir="l" state="m"/>
    <connection from=":E5_12" to="E5F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_3" to="E5E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_4" to="E5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_5" to="E5E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_6" to="E5F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_7" to="E5E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_8" to="E5D5" fromLane="0" toLane="0" via=":E5_13_0" dir="l" state="m"/>
    <connection from=":E5_13" to="E5D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_9" to="E5E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_10" to="E5F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_11" to="E5E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_0" to="E6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_1" to="E6E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_2" to="E6F6" fromLane="0" toLane="0" via=":E6_12_0" dir="l" state="m"/>
    <connection from=":E6_12" to="E6F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_3" to="E6E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_4" to="E6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_5" to="E6E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_6" to="E6F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_7" to="E6E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_8" to="E6D6" fromLane="0" toLane="0" via=":E6_13_0" dir="l" state="m"/>
    <connection from=":E6_13" to="E6D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_9" to="E6E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_10" to="E6F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_11" to="E6E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_0" to="E7D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_1" to="E7E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_2" to="E7F7" fromLane="0" toLane="0" via=":E7_12_0" dir="l" state="m"/>
    <connection from=":E7_12" to="E7F7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_3" to="E7E8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_4" to="E7D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_5" to="E7E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_6" to="E7F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_7" to="E7E8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_8" to="E7D7" fromLane="0" toLane="0" via=":E7_13_0" dir="l" state="m"/>
    <connection from=":E7_13" to="E7D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_9" to="E7E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_10" to="E7F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_11" to="E7E8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E8_0" to="E8D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E8_1" to="E8E7" fromLane="0" toLane="0" via=":E8_6_0" dir="l" state="m"/>
    <connection from=":E8_6" to="E8E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E8_2" to="E8F8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_3" to="E8D8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E8_4" to="E8E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_5" to="E8F8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_0" to="F0E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F0_1" to="F0G0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F0_2" to="F0F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F0_3" to="F0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_4" to="F0G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_5" to="F0F1" fromLane="0" toLane="0" via=":F0_6_0" dir="l" state="m"/>
    <connection from=":F0_6" to="F0F1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F1_0" to="F1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_1" to="F1F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_2" to="F1G1" fromLane="0" toLane="0" via=":F1_12_0" dir="l" state="m"/>
    <connection from=":F1_12" to="F1G1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F1_3" to="F1F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_4" to="F1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_5" to="F1F0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F1_6" to="F1G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_7" to="F1F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_8" to="F1E1" fromLane="0" toLane="0" via=":F1_13_0" dir="l" state="m"/>
    <connection from=":F1_13" to="F1E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F1_9" to="F1F0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_10" to="F1G1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_11" to="F1F2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_0" to="F2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_1" to="F2F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_2" to="F2G2" fromLane="0" toLane="0" via=":F2_12_0" dir="l" state="m"/>
    <connection from=":F2_12" to="F2G2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_3" to="F2F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_4" to="F2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_5" to="F2F1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_6" to="F2G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_7" to="F2F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_8" to="F2E2" fromLane="0" toLane="0" via=":F2_13_0" dir="l" state="m"/>
    <connection from=":F2_13" to="F2E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_9" to="F2F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_10" to="F2G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_11" to="F2F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_0" to="F3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_1" to="F3F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_2" to="F3G3" fromLane="0" toLane="0" via=":F3_12_0" dir="l" state="m"/>
    <connection from=":F3_12" to="F3G3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_3" to="F3F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_4" to="F3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_5" to="F3F2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_6" to="F3G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_7" to="F3F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_8" to="F3E3" fromLane="0" toLane="0" via=":F3_13_0" dir="l" state="m"/>
    <connection from=":F3_13" to="F3E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_9" to="F3F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_10" to="F3G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_11" to="F3F4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_0" to="F4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_1" to="F4F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_2" to="F4G4" fromLane="0" toLane="0" via=":F4_12_0" dir="l" state="m"/>
    <connection from=":F4_12" to="F4G4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_3" to="F4F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_4" to="F4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_5" to="F4F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_6" to="F4G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_7" to="F4F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_8" to="F4E4" fromLane="0" toLane="0" via=":F4_13_0" dir="l" state="m"/>
    <connection from=":F4_13" to="F4E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_9" to="F4F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_10" to="F4G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_11" to="F4F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_0" to="F5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_1" to="F5F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_2" to="F5G5" fromLane="0" toLane="0" via=":F5_12_0" dir="l" state="m"/>
    <connection from=":F5_12" to="F5G5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_3" to="F5F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_4" to="F5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_5" to="F5F4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_6" to="F5G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_7" to="F5F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_8" to="F5E5" fromLane="0" toLane="0" via=":F5_13_0" dir="l" state="m"/>
    <connection from=":F5_13" to="F5E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_9" to="F5F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_10" to="F5G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_11" to="F5F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F6_0" to="F6E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_1" to="F6F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_2" to="F6G6" fromLane="0" toLane="0" via=":F6_12_0" dir="l" state="m"/>
    <connection from=":F6_12" to="F6G6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F6_3" to="F6F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_4" to="F6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_5" to="F6F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F6_6" to="F6G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_7" to="F6F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_8" to="F6E6" fromLane="0" toLane="0" via=":F6_13_0" dir="l" state="m"/>
    <connection from=":F6_13" to="F6E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F6_9" to="F6F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_10" to="F6G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_11" to="F6F7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F7_0" to="F7E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_1" to="F7F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_2" to="F7G7" fromLane="0" toLane="0" via=":F7_12_0" dir="l" state="m"/>
    <connection from=":F7_12" to="F7G7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F7_3" to="F7F8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_4" to="F7E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_5" to="F7F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F7_6" to="F7G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_7" to="F7F8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_8" to="F7E7" fromLane="0" toLane="0" via=":F7_13_0" dir="l" state="m"/>
    <connection from=":F7_13" to="F7E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F7_9" to="F7F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_10" to="F7G7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_11" to="F7F8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F8_0" to="F8E8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F8_1" to="F8F7" fromLane="0" toLane="0" via=":F8_6_0" dir="l" state="m"/>
    <connection from=":F8_6" to="F8F7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F8_2" to="F8G8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F8_3" to="F8E8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F8_4" to="F8F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F8_5" to="F8G8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_0" to="G0F0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G0_1" to="G0H0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G0_2" to="G0G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G0_3" to="G0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_4" to="G0H0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_5" to="G0G1" fromLane="0" toLane="0" via=":G0_6_0" dir="l" state="m"/>
    <connection from=":G0_6" to="G0G1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G1_0" to="G1F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_1" to="G1G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_2" to="G1H1" fromLane="0" toLane="0" via=":G1_12_0" dir="l" state="m"/>
    <connection from=":G1_12" to="G1H1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G1_3" to="G1G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_4" to="G1F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_5" to="G1G0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G1_6" to="G1H1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_7" to="G1G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_8" to="G1F1" fromLane="0" toLane="0" via=":G1_13_0" dir="l" state="m"/>
    <connection from=":G1_13" to="G1F1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G1_9" to="G1G0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_10" to="G1H1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_11" to="G1G2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G2_0" to="G2F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_1" to="G2G1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_2" to="G2H2" fromLane="0" toLane="0" via=":G2_12_0" dir="l" state="m"/>
    <connection from=":G2_12" to="G2H2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G2_3" to="G2G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_4" to="G2F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_5" to="G2G1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G2_6" to="G2H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_7" to="G2G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_8" to="G2F2" fromLane="0" toLane="0" via=":G2_13_0" dir="l" state="m"/>
    <connection from=":G2_13" to="G2F2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G2_9" to="G2G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_10" to="G2H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_11" to="G2G3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G3_0" to="G3F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_1" to="G3G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_2" to="G3H3" fromLane="0" toLane="0" via=":G3_12_0" dir="l" state="m"/>
    <connection from=":G3_12" to="G3H3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G3_3" to="G3G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_4" to="G3F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_5" to="G3G2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G3_6" to="G3H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_7" to="G3G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_8" to="G3F3" fromLane="0" toLane="0" via=":G3_13_0" dir="l" state="m"/>
    <connection from=":G3_13" to="G3F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G3_9" to="G3G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_10" to="G3H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_11" to="G3G4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G4_0" to="G4F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_1" to="G4G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_2" to="G4H4" fromLane="0" toLane="0" via=":G4_12_0" dir="l" state="m"/>
    <connection from=":G4_12" to="G4H4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G4_3" to="G4G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_4" to="G4F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_5" to="G4G3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G4_6" to="G4H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_7" to="G4G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_8" to="G4F4" fromLane="0" toLane="0" via=":G4_13_0" dir="l" state="m"/>
    <connection from=":G4_13" to="G4F4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G4_9" to="G4G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_10" to="G4H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_11" to="G4G5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G5_0" to="G5F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_1" to="G5G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_2" to="G5H5" fromLane="0" toLane="0" via=":G5_12_0" dir="l" state="m"/>
    <connection from=":G5_12" to="G5H5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G5_3" to="G5G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_4" to="G5F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_5" to="G5G4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G5_6" to="G5H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_7" to="G5G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_8" to="G5F5" fromLane="0" toLane="0" via=":G5_13_0" dir="l" state="m"/>
    <connection from=":G5_13" to="G5F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G5_9" to="G5G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_10" to="G5H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_11" to="G5G6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G6_0" to="G6F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_1" to="G6G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_2" to="G6H6" fromLane="0" toLane="0" via=":G6_12_0" dir="l" state="m"/>
    <connection from=":G6_12" to="G6H6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G6_3" to="G6G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_4" to="G6F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_5" to="G6G5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G6_6" to="G6H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_7" to="G6G7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_8" to="G6F6" fromLane="0" toLane="0" via=":G6_13_0" dir="l" state="m"/>
    <connection from=":G6_13" to="G6F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G6_9" to="G6G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_10" to="G6H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_11" to="G6G7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G7_0" to="G7F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_1" to="G7G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_2" to="G7H7" fromLane="0" toLane="0" via=":G7_12_0" dir="l" state="m"/>
    <connection from=":G7_12" to="G7H7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G7_3" to="G7G8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_4" to="G7F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_5" to="G7G6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G7_6" to="G7H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_7" to="G7G8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_8" to="G7F7" fromLane="0" toLane="0" via=":G7_13_0" dir="l" state="m"/>
    <connection from=":G7_13" to="G7F7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G7_9" to="G7G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_10" to="G7H7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_11" to="G7G8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G8_0" to="G8F8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G8_1" to="G8G7" fromLane="0" toLane="0" via=":G8_6_0" dir="l" state="m"/>
    <connection from=":G8_6" to="G8G7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G8_2" to="G8H8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G8_3" to="G8F8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G8_4" to="G8G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G8_5" to="G8H8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H0_0" to="H0G0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H0_1" to="H0I0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H0_2" to="H0H1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H0_3" to="H0G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H0_4" to="H0I0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H0_5" to="H0H1" fromLane="0" toLane="0" via=":H0_6_0" dir="l" state="m"/>
    <connection from=":H0_6" to="H0H1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H1_0" to="H1G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_1" to="H1H0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_2" to="H1I1" fromLane="0" toLane="0" via=":H1_12_0" dir="l" state="m"/>
    <connection from=":H1_12" to="H1I1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H1_3" to="H1H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_4" to="H1G1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_5" to="H1H0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H1_6" to="H1I1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_7" to="H1H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_8" to="H1G1" fromLane="0" toLane="0" via=":H1_13_0" dir="l" state="m"/>
    <connection from=":H1_13" to="H1G1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H1_9" to="H1H0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_10" to="H1I1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_11" to="H1H2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H2_0" to="H2G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_1" to="H2H1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_2" to="H2I2" fromLane="0" toLane="0" via=":H2_12_0" dir="l" state="m"/>
    <connection from=":H2_12" to="H2I2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H2_3" to="H2H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_4" to="H2G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_5" to="H2H1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H2_6" to="H2I2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_7" to="H2H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_8" to="H2G2" fromLane="0" toLane="0" via=":H2_13_0" dir="l" state="m"/>
    <connection from=":H2_13" to="H2G2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H2_9" to="H2H1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_10" to="H2I2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_11" to="H2H3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H3_0" to="H3G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_1" to="H3H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_2" to="H3I3" fromLane="0" toLane="0" via=":H3_12_0" dir="l" state="m"/>
    <connection from=":H3_12" to="H3I3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H3_3" to="H3H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_4" to="H3G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_5" to="H3H2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H3_6" to="H3I3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_7" to="H3H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_8" to="H3G3" fromLane="0" toLane="0" via=":H3_13_0" dir="l" state="m"/>
    <connection from=":H3_13" to="H3G3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H3_9" to="H3H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_10" to="H3I3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_11" to="H3H4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H4_0" to="H4G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_1" to="H4H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_2" to="H4I4" fromLane="0" toLane="0" via=":H4_12_0" dir="l" state="m"/>
    <connection from=":H4_12" to="H4I4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H4_3" to="H4H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_4" to="H4G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_5" to="H4H3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H4_6" to="H4I4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_7" to="H4H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_8" to="H4G4" fromLane="0" toLane="0" via=":H4_13_0" dir="l" state="m"/>
    <connection from=":H4_13" to="H4G4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H4_9" to="H4H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_10" to="H4I4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_11" to="H4H5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H5_0" to="H5G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_1" to="H5H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_2" to="H5I5" fromLane="0" toLane="0" via=":H5_12_0" dir="l" state="m"/>
    <connection from=":H5_12" to="H5I5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H5_3" to="H5H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_4" to="H5G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_5" to="H5H4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H5_6" to="H5I5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_7" to="H5H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_8" to="H5G5" fromLane="0" toLane="0" via=":H5_13_0" dir="l" state="m"/>
    <connection from=":H5_13" to="H5G5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H5_9" to="H5H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_10" to="H5I5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_11" to="H5H6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H6_0" to="H6G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_1" to="H6H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_2" to="H6I6" fromLane="0" toLane="0" via=":H6_12_0" dir="l" state="m"/>
    <connection from=":H6_12" to="H6I6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H6_3" to="H6H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_4" to="H6G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_5" to="H6H5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H6_6" to="H6I6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_7" to="H6H7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_8" to="H6G6" fromLane="0" toLane="0" via=":H6_13_0" dir="l" state="m"/>
    <connection from=":H6_13" to="H6G6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H6_9" to="H6H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_10" to="H6I6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_11" to="H6H7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H7_0" to="H7G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_1" to="H7H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_2" to="H7I7" fromLane="0" toLane="0" via=":H7_12_0" dir="l" state="m"/>
    <connection from=":H7_12" to="H7I7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H7_3" to="H7H8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_4" to="H7G7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_5" to="H7H6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H7_6" to="H7I7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_7" to="H7H8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_8" to="H7G7" fromLane="0" toLane="0" via=":H7_13_0" dir="l" state="m"/>
    <connection from=":H7_13" to="H7G7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H7_9" to="H7H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_10" to="H7I7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_11" to="H7H8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H8_0" to="H8G8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H8_1" to="H8H7" fromLane="0" toLane="0" via=":H8_6_0" dir="l" state="m"/>
    <connection from=":H8_6" to="H8H7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H8_2" to="H8I8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H8_3" to="H8G8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H8_4" to="H8H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H8_5" to="H8I8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I0_0" to="I0H0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I0_1" to="I0I1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I1_0" to="I1H1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I1_1" to="I1I0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I1_2" to="I1I2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I1_3" to="I1H1" fromLane="0" toLane="0" via=":I1_6_0" dir="l" state="m"/>
    <connection from=":I1_6" to="I1H1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I1_4" to="I1I0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I1_5" to="I1I2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I2_0" to="I2H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I2_1" to="I2I1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I2_2" to="I2I3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I2_3" to="I2H2" fromLane="0" toLane="0" via=":I2_6_0" dir="l" state="m"/>
    <connection from=":I2_6" to="I2H2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I2_4" to="I2I1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I2_5" to="I2I3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I3_0" to="I3H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I3_1" to="I3I2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I3_2" to="I3I4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I3_3" to="I3H3" fromLane="0" toLane="0" via=":I3_6_0" dir="l" state="m"/>
    <connection from=":I3_6" to="I3H3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I3_4" to="I3I2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I3_5" to="I3I4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I4_0" to="I4H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I4_1" to="I4I3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I4_2" to="I4I5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I4_3" to="I4H4" fromLane="0" toLane="0" via=":I4_6_0" dir="l" state="m"/>
    <connection from=":I4_6" to="I4H4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I4_4" to="I4I3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I4_5" to="I4I5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I5_0" to="I5H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I5_1" to="I5I4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I5_2" to="I5I6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I5_3" to="I5H5" fromLane="0" toLane="0" via=":I5_6_0" dir="l" state="m"/>
    <connection from=":I5_6" to="I5H5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I5_4" to="I5I4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I5_5" to="I5I6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I6_0" to="I6H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I6_1" to="I6I5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I6_2" to="I6I7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I6_3" to="I6H6" fromLane="0" toLane="0" via=":I6_6_0" dir="l" state="m"/>
    <connection from=":I6_6" to="I6H6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I6_4" to="I6I5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I6_5" to="I6I7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I7_0" to="I7H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I7_1" to="I7I6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I7_2" to="I7I8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I7_3" to="I7H7" fromLane="0" toLane="0" via=":I7_6_0" dir="l" state="m"/>
    <connection from=":I7_6" to="I7H7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I7_4" to="I7I6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I7_5" to="I7I8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I8_0" to="I8H8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I8_1" to="I8I7" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
