<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T12:56:02.630484+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="8"/>
        <spider.circle-number value="5"/>
        <spider.space-radius value="50"/>
        <spider.omit-center value="true"/>
    </spider_network>

    <output>
        <output-file value="spider.net.xml"/>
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

    <location netOffset="250.00,250.00" convBoundary="0.00,0.00,500.00,500.00" origBoundary="-250.00,-250.00,250.00,250.00" projParameter="!"/>

    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.65" length="6.64" shape="304.81,251.60 303.08,251.82 301.65,252.46 300.50,253.55 299.64,255.06"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="8.18" length="10.43" shape="304.81,251.60 302.10,251.26 299.84,250.24 298.03,248.54 296.68,246.17"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="6.65" length="6.64" shape="299.64,244.94 300.50,246.45 301.65,247.54 303.08,248.18 304.81,248.40"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="10.74" length="10.56" shape="299.64,244.94 300.71,247.82 301.07,250.00 300.71,252.18 299.64,255.06"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="9.41" length="8.01" shape="296.68,253.83 297.51,251.64 297.78,250.00 297.51,248.36 296.68,246.17"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="8.18" length="3.20" shape="296.68,253.83 298.03,251.46 298.37,251.14"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="8.18" length="7.23" shape="298.37,251.14 299.84,249.76 302.10,248.74 304.81,248.40"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.65" length="6.63" shape="287.63,289.89 286.26,288.82 284.78,288.27 283.21,288.22 281.53,288.68"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="8.18" length="10.42" shape="287.63,289.89 285.95,287.73 285.07,285.42 285.00,282.94 285.72,280.30"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="6.65" length="6.63" shape="288.68,281.53 288.22,283.21 288.27,284.78 288.82,286.26 289.89,287.63"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="10.65" length="10.38" shape="288.68,281.53 287.45,283.87 285.84,285.84 283.87,287.45 281.53,288.68"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="9.32" length="7.86" shape="280.30,285.72 282.08,284.79 283.57,283.57 284.79,282.08 285.72,280.30"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="8.18" length="2.73" shape="280.30,285.72 282.94,285.00"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="8.18" length="7.69" shape="282.94,285.00 285.42,285.07 287.73,285.95 289.89,287.63"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.65" length="6.64" shape="248.40,304.81 248.18,303.08 247.54,301.65 246.45,300.50 244.94,299.64"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="8.18" length="10.43" shape="248.40,304.81 248.74,302.10 249.76,299.84 251.46,298.03 253.83,296.68"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="6.65" length="6.64" shape="255.06,299.64 253.55,300.50 252.46,301.65 251.82,303.08 251.60,304.81"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="10.74" length="10.56" shape="255.06,299.64 252.18,300.71 250.00,301.07 247.82,300.71 244.94,299.64"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="9.41" length="8.01" shape="246.17,296.68 248.36,297.51 250.00,297.78 251.64,297.51 253.83,296.68"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="8.18" length="3.20" shape="246.17,296.68 248.54,298.03 248.86,298.37"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="8.18" length="7.23" shape="248.86,298.37 250.24,299.84 251.26,302.10 251.60,304.81"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.65" length="6.63" shape="218.47,288.68 216.79,288.22 215.22,288.27 213.74,288.82 212.37,289.89"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="10.65" length="10.38" shape="218.47,288.68 216.13,287.45 214.16,285.84 212.55,283.87 211.32,281.53"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="9.32" length="7.86" shape="214.28,280.30 215.21,282.08 216.43,283.57 217.92,284.79 219.70,285.72"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="8.18" length="2.73" shape="214.28,280.30 215.00,282.94"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="8.18" length="7.69" shape="215.00,282.94 214.93,285.42 214.05,287.73 212.37,289.89"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="6.65" length="6.63" shape="210.11,287.63 211.18,286.26 211.73,284.78 211.78,283.21 211.32,281.53"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="8.18" length="10.42" shape="210.11,287.63 212.27,285.95 214.58,285.07 217.06,285.00 219.70,285.72"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="6.65" length="6.64" shape="200.36,255.06 199.50,253.55 198.35,252.46 196.92,251.82 195.19,251.60"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="10.74" length="10.56" shape="200.36,255.06 199.29,252.18 198.93,250.00 199.29,247.82 200.36,244.94"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="9.41" length="8.01" shape="203.32,246.17 202.49,248.36 202.22,250.00 202.49,251.64 203.32,253.83"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="8.18" length="3.20" shape="203.32,246.17 201.97,248.54 201.63,248.86"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="8.18" length="7.23" shape="201.63,248.86 200.16,250.24 197.90,251.26 195.19,251.60"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="6.65" length="6.64" shape="195.19,248.40 196.92,248.18 198.35,247.54 199.50,246.45 200.36,244.94"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="8.18" length="10.43" shape="195.19,248.40 197.90,248.74 200.16,249.76 201.97,251.46 203.32,253.83"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" speed="9.32" length="7.86" shape="219.70,214.28 217.92,215.21 216.43,216.43 215.21,217.92 214.28,219.70"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" speed="8.18" length="2.73" shape="219.70,214.28 217.06,215.00"/>
    </edge>
    <edge id=":B6_6" function="internal">
        <lane id=":B6_6_0" index="0" speed="8.18" length="7.69" shape="217.06,215.00 214.58,214.93 212.27,214.05 210.11,212.37"/>
    </edge>
    <edge id=":B6_2" function="internal">
        <lane id=":B6_2_0" index="0" speed="6.65" length="6.63" shape="212.37,210.11 213.74,211.18 215.22,211.73 216.79,211.78 218.47,211.32"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" speed="8.18" length="10.42" shape="212.37,210.11 214.05,212.27 214.93,214.58 215.00,217.06 214.28,219.70"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" speed="6.65" length="6.63" shape="211.32,218.47 211.78,216.79 211.73,215.22 211.18,213.74 210.11,212.37"/>
    </edge>
    <edge id=":B6_5" function="internal">
        <lane id=":B6_5_0" index="0" speed="10.65" length="10.38" shape="211.32,218.47 212.55,216.13 214.16,214.16 216.13,212.55 218.47,211.32"/>
    </edge>
    <edge id=":B7_0" function="internal">
        <lane id=":B7_0_0" index="0" speed="9.41" length="8.01" shape="253.83,203.32 251.64,202.49 250.00,202.22 248.36,202.49 246.17,203.32"/>
    </edge>
    <edge id=":B7_1" function="internal">
        <lane id=":B7_1_0" index="0" speed="8.18" length="3.20" shape="253.83,203.32 251.46,201.97 251.14,201.63"/>
    </edge>
    <edge id=":B7_6" function="internal">
        <lane id=":B7_6_0" index="0" speed="8.18" length="7.23" shape="251.14,201.63 249.76,200.16 248.74,197.90 248.40,195.19"/>
    </edge>
    <edge id=":B7_2" function="internal">
        <lane id=":B7_2_0" index="0" speed="6.65" length="6.64" shape="251.60,195.19 251.82,196.92 252.46,198.35 253.55,199.50 255.06,200.36"/>
    </edge>
    <edge id=":B7_3" function="internal">
        <lane id=":B7_3_0" index="0" speed="8.18" length="10.43" shape="251.60,195.19 251.26,197.90 250.24,200.16 248.54,201.97 246.17,203.32"/>
    </edge>
    <edge id=":B7_4" function="internal">
        <lane id=":B7_4_0" index="0" speed="6.65" length="6.64" shape="244.94,200.36 246.45,199.50 247.54,198.35 248.18,196.92 248.40,195.19"/>
    </edge>
    <edge id=":B7_5" function="internal">
        <lane id=":B7_5_0" index="0" speed="10.74" length="10.56" shape="244.94,200.36 247.82,199.29 250.00,198.93 252.18,199.29 255.06,200.36"/>
    </edge>
    <edge id=":B8_0" function="internal">
        <lane id=":B8_0_0" index="0" speed="9.32" length="7.86" shape="285.72,219.70 284.79,217.92 283.57,216.43 282.08,215.21 280.30,214.28"/>
    </edge>
    <edge id=":B8_1" function="internal">
        <lane id=":B8_1_0" index="0" speed="8.18" length="2.73" shape="285.72,219.70 285.00,217.06"/>
    </edge>
    <edge id=":B8_6" function="internal">
        <lane id=":B8_6_0" index="0" speed="8.18" length="7.69" shape="285.00,217.06 285.07,214.58 285.95,212.27 287.63,210.11"/>
    </edge>
    <edge id=":B8_2" function="internal">
        <lane id=":B8_2_0" index="0" speed="6.65" length="6.63" shape="289.89,212.37 288.82,213.74 288.27,215.22 288.22,216.79 288.68,218.47"/>
    </edge>
    <edge id=":B8_3" function="internal">
        <lane id=":B8_3_0" index="0" speed="8.18" length="10.42" shape="289.89,212.37 287.73,214.05 285.42,214.93 282.94,215.00 280.30,214.28"/>
    </edge>
    <edge id=":B8_4" function="internal">
        <lane id=":B8_4_0" index="0" speed="6.65" length="6.63" shape="281.53,211.32 283.21,211.78 284.78,211.73 286.26,211.18 287.63,210.11"/>
    </edge>
    <edge id=":B8_5" function="internal">
        <lane id=":B8_5_0" index="0" speed="10.65" length="10.38" shape="281.53,211.32 283.87,212.55 285.84,214.16 287.45,216.13 288.68,218.47"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="8.53" length="11.39" shape="356.14,251.60 353.74,252.05 351.60,253.38 349.72,255.61 348.11,258.73"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="14.93" shape="356.14,251.60 341.21,251.60"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="9.77" length="3.61" shape="356.14,251.60 352.75,251.03 352.60,250.94"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="9.77" length="11.55" shape="352.60,250.94 349.79,249.32 347.26,246.48 345.16,242.49"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="8.53" length="11.39" shape="348.11,241.27 349.72,244.39 351.60,246.62 353.74,247.95 356.14,248.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="13.88" length="17.92" shape="348.11,241.27 349.47,245.63 349.92,250.00 349.47,254.37 348.11,258.73"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="7.49" length="15.97" shape="348.11,241.27 349.29,245.79 348.53,249.02 345.84,250.95 341.21,251.60"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="5.82" length="9.13" shape="341.21,248.40 343.86,248.03 345.39,246.92 345.83,245.08 345.16,242.49"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="13.89" length="14.93" shape="341.21,248.40 356.14,248.40"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="7.49" length="4.67" shape="341.21,248.40 345.84,249.05"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="7.49" length="11.30" shape="345.84,249.05 348.53,250.98 349.29,254.21 348.11,258.73"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="5.82" length="9.13" shape="345.16,257.51 345.83,254.92 345.39,253.08 343.86,251.97 341.21,251.60"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="12.89" length="15.41" shape="345.16,257.51 346.32,253.75 346.71,250.00 346.32,246.25 345.16,242.49"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="9.77" length="15.17" shape="345.16,257.51 347.26,253.52 349.79,250.68 352.75,248.97 356.14,248.40"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="8.53" length="11.39" shape="323.92,326.18 321.91,324.80 319.45,324.23 316.55,324.48 313.20,325.55"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="14.93" shape="323.92,326.18 313.36,315.63"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="9.77" length="3.61" shape="323.92,326.18 321.93,323.38 321.88,323.21"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="9.77" length="11.55" shape="321.88,323.21 321.04,320.08 321.26,316.28 322.60,311.98"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="8.53" length="11.39" shape="325.55,313.20 324.48,316.55 324.23,319.45 324.80,321.91 326.18,323.92"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="13.82" length="17.77" shape="325.55,313.20 323.46,316.81 320.39,320.39 316.81,323.46 313.20,325.55"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="7.49" length="15.97" shape="325.55,313.20 323.19,317.23 320.36,318.97 317.09,318.44 313.36,315.63"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="5.82" length="9.13" shape="315.63,313.36 317.76,314.97 319.63,315.28 321.24,314.28 322.60,311.98"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="13.89" length="14.93" shape="315.63,313.36 326.18,323.92"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="7.49" length="4.67" shape="315.63,313.36 318.44,317.09"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="7.49" length="11.30" shape="318.44,317.09 318.97,320.36 317.23,323.19 313.20,325.55"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="5.82" length="9.13" shape="311.98,322.60 314.28,321.24 315.28,319.63 314.97,317.76 313.36,315.63"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="12.87" length="15.36" shape="311.98,322.60 315.32,320.78 318.30,318.30 320.78,315.32 322.60,311.98"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="9.77" length="15.17" shape="311.98,322.60 316.28,321.26 320.08,321.04 323.38,321.93 326.18,323.92"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="8.53" length="11.39" shape="248.40,356.14 247.95,353.74 246.62,351.60 244.39,349.72 241.27,348.11"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="14.93" shape="248.40,356.14 248.40,341.21"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="9.77" length="3.61" shape="248.40,356.14 248.97,352.75 249.06,352.60"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="9.77" length="11.55" shape="249.06,352.60 250.68,349.79 253.52,347.26 257.51,345.16"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="8.53" length="11.39" shape="258.73,348.11 255.61,349.72 253.38,351.60 252.05,353.74 251.60,356.14"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="13.88" length="17.92" shape="258.73,348.11 254.37,349.47 250.00,349.92 245.63,349.47 241.27,348.11"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="7.49" length="15.97" shape="258.73,348.11 254.21,349.29 250.98,348.53 249.05,345.84 248.40,341.21"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="5.82" length="9.13" shape="251.60,341.21 251.97,343.86 253.08,345.39 254.92,345.83 257.51,345.16"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="13.89" length="14.93" shape="251.60,341.21 251.60,356.14"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="7.49" length="4.67" shape="251.60,341.21 250.95,345.84"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="7.49" length="11.30" shape="250.95,345.84 249.02,348.53 245.79,349.29 241.27,348.11"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="5.82" length="9.13" shape="242.49,345.16 245.08,345.83 246.92,345.39 248.03,343.86 248.40,341.21"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="12.89" length="15.41" shape="242.49,345.16 246.25,346.32 250.00,346.71 253.75,346.32 257.51,345.16"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="9.77" length="15.17" shape="242.49,345.16 246.48,347.26 249.32,349.79 251.03,352.75 251.60,356.14"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="8.53" length="11.39" shape="186.80,325.55 183.45,324.48 180.55,324.23 178.09,324.80 176.08,326.18"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.82" length="17.77" shape="186.80,325.55 183.19,323.46 179.61,320.39 176.54,316.81 174.45,313.20"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="7.49" length="15.97" shape="186.80,325.55 182.77,323.19 181.03,320.36 181.56,317.09 184.37,313.36"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="5.82" length="9.13" shape="186.64,315.63 185.03,317.76 184.72,319.63 185.72,321.24 188.02,322.60"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="13.89" length="14.93" shape="186.64,315.63 176.08,326.18"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="7.49" length="4.67" shape="186.64,315.63 182.91,318.44"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="7.49" length="11.30" shape="182.91,318.44 179.64,318.97 176.81,317.23 174.45,313.20"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="5.82" length="9.13" shape="177.40,311.98 178.76,314.28 180.37,315.28 182.24,314.97 184.37,313.36"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="12.87" length="15.36" shape="177.40,311.98 179.22,315.32 181.70,318.30 184.68,320.78 188.02,322.60"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="9.77" length="15.17" shape="177.40,311.98 178.74,316.28 178.96,320.08 178.07,323.38 176.08,326.18"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="8.53" length="11.39" shape="173.82,323.92 175.20,321.91 175.77,319.45 175.52,316.55 174.45,313.20"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="13.89" length="14.93" shape="173.82,323.92 184.37,313.36"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="9.77" length="3.61" shape="173.82,323.92 176.62,321.93 176.79,321.88"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="9.77" length="11.55" shape="176.79,321.88 179.92,321.04 183.72,321.26 188.02,322.60"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="8.53" length="11.39" shape="151.89,258.73 150.28,255.61 148.40,253.38 146.26,252.05 143.86,251.60"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="13.88" length="17.92" shape="151.89,258.73 150.53,254.37 150.08,250.00 150.53,245.63 151.89,241.27"/>
    </edge>
    <edge id=":C5_2" function="internal">
        <lane id=":C5_2_0" index="0" speed="7.49" length="15.97" shape="151.89,258.73 150.71,254.21 151.47,250.98 154.16,249.05 158.79,248.40"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="5.82" length="9.13" shape="158.79,251.60 156.14,251.97 154.61,253.08 154.17,254.92 154.84,257.51"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="13.89" length="14.93" shape="158.79,251.60 143.86,251.60"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="7.49" length="4.67" shape="158.79,251.60 154.16,250.95"/>
    </edge>
    <edge id=":C5_12" function="internal">
        <lane id=":C5_12_0" index="0" speed="7.49" length="11.30" shape="154.16,250.95 151.47,249.02 150.71,245.79 151.89,241.27"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" speed="5.82" length="9.13" shape="154.84,242.49 154.17,245.08 154.61,246.92 156.14,248.03 158.79,248.40"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" speed="12.89" length="15.41" shape="154.84,242.49 153.68,246.25 153.29,250.00 153.68,253.75 154.84,257.51"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="9.77" length="15.17" shape="154.84,242.49 152.74,246.48 150.21,249.32 147.25,251.03 143.86,251.60"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" speed="8.53" length="11.39" shape="143.86,248.40 146.26,247.95 148.40,246.62 150.28,244.39 151.89,241.27"/>
    </edge>
    <edge id=":C5_10" function="internal">
        <lane id=":C5_10_0" index="0" speed="13.89" length="14.93" shape="143.86,248.40 158.79,248.40"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="9.77" length="3.61" shape="143.86,248.40 147.25,248.97 147.40,249.06"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" speed="9.77" length="11.55" shape="147.40,249.06 150.21,250.68 152.74,253.52 154.84,257.51"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" speed="5.82" length="9.13" shape="184.37,186.64 182.24,185.03 180.37,184.72 178.76,185.72 177.40,188.02"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" speed="13.89" length="14.93" shape="184.37,186.64 173.82,176.08"/>
    </edge>
    <edge id=":C6_2" function="internal">
        <lane id=":C6_2_0" index="0" speed="7.49" length="4.67" shape="184.37,186.64 181.56,182.91"/>
    </edge>
    <edge id=":C6_12" function="internal">
        <lane id=":C6_12_0" index="0" speed="7.49" length="11.30" shape="181.56,182.91 181.03,179.64 182.77,176.81 186.80,174.45"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" speed="5.82" length="9.13" shape="188.02,177.40 185.72,178.76 184.72,180.37 185.03,182.24 186.64,184.37"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" speed="12.87" length="15.36" shape="188.02,177.40 184.68,179.22 181.70,181.70 179.22,184.68 177.40,188.02"/>
    </edge>
    <edge id=":C6_5" function="internal">
        <lane id=":C6_5_0" index="0" speed="9.77" length="15.17" shape="188.02,177.40 183.72,178.74 179.92,178.96 176.62,178.07 173.82,176.08"/>
    </edge>
    <edge id=":C6_6" function="internal">
        <lane id=":C6_6_0" index="0" speed="8.53" length="11.39" shape="176.08,173.82 178.09,175.20 180.55,175.77 183.45,175.52 186.80,174.45"/>
    </edge>
    <edge id=":C6_7" function="internal">
        <lane id=":C6_7_0" index="0" speed="13.89" length="14.93" shape="176.08,173.82 186.64,184.37"/>
    </edge>
    <edge id=":C6_8" function="internal">
        <lane id=":C6_8_0" index="0" speed="9.77" length="3.61" shape="176.08,173.82 178.07,176.62 178.12,176.79"/>
    </edge>
    <edge id=":C6_13" function="internal">
        <lane id=":C6_13_0" index="0" speed="9.77" length="11.55" shape="178.12,176.79 178.96,179.92 178.74,183.72 177.40,188.02"/>
    </edge>
    <edge id=":C6_9" function="internal">
        <lane id=":C6_9_0" index="0" speed="8.53" length="11.39" shape="174.45,186.80 175.52,183.45 175.77,180.55 175.20,178.09 173.82,176.08"/>
    </edge>
    <edge id=":C6_10" function="internal">
        <lane id=":C6_10_0" index="0" speed="13.82" length="17.77" shape="174.45,186.80 176.54,183.19 179.61,179.61 183.19,176.54 186.80,174.45"/>
    </edge>
    <edge id=":C6_11" function="internal">
        <lane id=":C6_11_0" index="0" speed="7.49" length="15.97" shape="174.45,186.80 176.81,182.77 179.64,181.03 182.91,181.56 186.64,184.37"/>
    </edge>
    <edge id=":C7_0" function="internal">
        <lane id=":C7_0_0" index="0" speed="5.82" length="9.13" shape="248.40,158.79 248.03,156.14 246.92,154.61 245.08,154.17 242.49,154.84"/>
    </edge>
    <edge id=":C7_1" function="internal">
        <lane id=":C7_1_0" index="0" speed="13.89" length="14.93" shape="248.40,158.79 248.40,143.86"/>
    </edge>
    <edge id=":C7_2" function="internal">
        <lane id=":C7_2_0" index="0" speed="7.49" length="4.67" shape="248.40,158.79 249.05,154.16"/>
    </edge>
    <edge id=":C7_12" function="internal">
        <lane id=":C7_12_0" index="0" speed="7.49" length="11.30" shape="249.05,154.16 250.98,151.47 254.21,150.71 258.73,151.89"/>
    </edge>
    <edge id=":C7_3" function="internal">
        <lane id=":C7_3_0" index="0" speed="5.82" length="9.13" shape="257.51,154.84 254.92,154.17 253.08,154.61 251.97,156.14 251.60,158.79"/>
    </edge>
    <edge id=":C7_4" function="internal">
        <lane id=":C7_4_0" index="0" speed="12.89" length="15.41" shape="257.51,154.84 253.75,153.68 250.00,153.29 246.25,153.68 242.49,154.84"/>
    </edge>
    <edge id=":C7_5" function="internal">
        <lane id=":C7_5_0" index="0" speed="9.77" length="15.17" shape="257.51,154.84 253.52,152.74 250.68,150.21 248.97,147.25 248.40,143.86"/>
    </edge>
    <edge id=":C7_6" function="internal">
        <lane id=":C7_6_0" index="0" speed="8.53" length="11.39" shape="251.60,143.86 252.05,146.26 253.38,148.40 255.61,150.28 258.73,151.89"/>
    </edge>
    <edge id=":C7_7" function="internal">
        <lane id=":C7_7_0" index="0" speed="13.89" length="14.93" shape="251.60,143.86 251.60,158.79"/>
    </edge>
    <edge id=":C7_8" function="internal">
        <lane id=":C7_8_0" index="0" speed="9.77" length="3.61" shape="251.60,143.86 251.03,147.25 250.94,147.40"/>
    </edge>
    <edge id=":C7_13" function="internal">
        <lane id=":C7_13_0" index="0" speed="9.77" length="11.55" shape="250.94,147.40 249.32,150.21 246.48,152.74 242.49,154.84"/>
    </edge>
    <edge id=":C7_9" function="internal">
        <lane id=":C7_9_0" index="0" speed="8.53" length="11.39" shape="241.27,151.89 244.39,150.28 246.62,148.40 247.95,146.26 248.40,143.86"/>
    </edge>
    <edge id=":C7_10" function="internal">
        <lane id=":C7_10_0" index="0" speed="13.88" length="17.92" shape="241.27,151.89 245.63,150.53 250.00,150.08 254.37,150.53 258.73,151.89"/>
    </edge>
    <edge id=":C7_11" function="internal">
        <lane id=":C7_11_0" index="0" speed="7.49" length="15.97" shape="241.27,151.89 245.79,150.71 249.02,151.47 250.95,154.16 251.60,158.79"/>
    </edge>
    <edge id=":C8_0" function="internal">
        <lane id=":C8_0_0" index="0" speed="5.82" length="9.13" shape="322.60,188.02 321.24,185.72 319.63,184.72 317.76,185.03 315.63,186.64"/>
    </edge>
    <edge id=":C8_1" function="internal">
        <lane id=":C8_1_0" index="0" speed="12.87" length="15.36" shape="322.60,188.02 320.78,184.68 318.30,181.70 315.32,179.22 311.98,177.40"/>
    </edge>
    <edge id=":C8_2" function="internal">
        <lane id=":C8_2_0" index="0" speed="9.77" length="15.17" shape="322.60,188.02 321.26,183.72 321.04,179.92 321.93,176.62 323.92,173.82"/>
    </edge>
    <edge id=":C8_3" function="internal">
        <lane id=":C8_3_0" index="0" speed="8.53" length="11.39" shape="326.18,176.08 324.80,178.09 324.23,180.55 324.48,183.45 325.55,186.80"/>
    </edge>
    <edge id=":C8_4" function="internal">
        <lane id=":C8_4_0" index="0" speed="13.89" length="14.93" shape="326.18,176.08 315.63,186.64"/>
    </edge>
    <edge id=":C8_5" function="internal">
        <lane id=":C8_5_0" index="0" speed="9.77" length="3.61" shape="326.18,176.08 323.38,178.07 323.21,178.12"/>
    </edge>
    <edge id=":C8_12" function="internal">
        <lane id=":C8_12_0" index="0" speed="9.77" length="11.55" shape="323.21,178.12 320.08,178.96 316.28,178.74 311.98,177.40"/>
    </edge>
    <edge id=":C8_6" function="internal">
        <lane id=":C8_6_0" index="0" speed="8.53" length="11.39" shape="313.20,174.45 316.55,175.52 319.45,175.77 321.91,175.20 323.92,173.82"/>
    </edge>
    <edge id=":C8_7" function="internal">
        <lane id=":C8_7_0" index="0" speed="13.82" length="17.77" shape="313.20,174.45 316.81,176.54 320.39,179.61 323.46,183.19 325.55,186.80"/>
    </edge>
    <edge id=":C8_8" function="internal">
        <lane id=":C8_8_0" index="0" speed="7.49" length="15.97" shape="313.20,174.45 317.23,176.81 318.97,179.64 318.44,182.91 315.63,186.64"/>
    </edge>
    <edge id=":C8_9" function="internal">
        <lane id=":C8_9_0" index="0" speed="5.82" length="9.13" shape="313.36,184.37 314.97,182.24 315.28,180.37 314.28,178.76 311.98,177.40"/>
    </edge>
    <edge id=":C8_10" function="internal">
        <lane id=":C8_10_0" index="0" speed="13.89" length="14.93" shape="313.36,184.37 323.92,173.82"/>
    </edge>
    <edge id=":C8_11" function="internal">
        <lane id=":C8_11_0" index="0" speed="7.49" length="4.67" shape="313.36,184.37 317.09,181.56"/>
    </edge>
    <edge id=":C8_13" function="internal">
        <lane id=":C8_13_0" index="0" speed="7.49" length="11.30" shape="317.09,181.56 320.36,181.03 323.19,182.77 325.55,186.80"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="8.53" length="11.39" shape="406.14,251.60 403.74,252.05 401.60,253.38 399.72,255.61 398.12,258.73"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="14.93" shape="406.14,251.60 391.21,251.60"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="9.77" length="3.61" shape="406.14,251.60 402.75,251.03 402.60,250.94"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="9.77" length="11.55" shape="402.60,250.94 399.79,249.32 397.26,246.48 395.16,242.49"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="8.53" length="11.39" shape="398.12,241.27 399.72,244.39 401.60,246.62 403.74,247.95 406.14,248.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="13.83" length="17.77" shape="398.12,241.27 399.19,245.30 399.55,250.00 399.19,254.70 398.12,258.73"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="7.49" length="15.97" shape="398.12,241.27 399.29,245.79 398.53,249.02 395.84,250.95 391.21,251.60"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="5.82" length="9.13" shape="391.21,248.40 393.86,248.03 395.40,246.92 395.83,245.08 395.16,242.49"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="13.89" length="14.93" shape="391.21,248.40 406.14,248.40"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="7.49" length="4.67" shape="391.21,248.40 395.84,249.05"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="7.49" length="11.30" shape="395.84,249.05 398.53,250.98 399.29,254.21 398.12,258.73"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="5.82" length="9.13" shape="395.16,257.51 395.83,254.92 395.40,253.08 393.86,251.97 391.21,251.60"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="12.88" length="15.36" shape="395.16,257.51 396.23,253.86 396.59,250.00 396.23,246.14 395.16,242.49"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="9.77" length="15.17" shape="395.16,257.51 397.26,253.52 399.79,250.68 402.75,248.97 406.14,248.40"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="8.53" length="11.39" shape="359.28,361.54 357.26,360.16 354.81,359.59 351.91,359.84 348.56,360.91"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="14.93" shape="359.28,361.54 348.72,350.99"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="9.77" length="3.61" shape="359.28,361.54 357.29,358.74 357.24,358.57"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="9.77" length="11.55" shape="357.24,358.57 356.40,355.44 356.62,351.64 357.95,347.34"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="8.53" length="11.39" shape="360.91,348.56 359.84,351.91 359.59,354.81 360.16,357.26 361.54,359.28"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="13.88" length="17.92" shape="360.91,348.56 358.78,352.61 356.02,356.02 352.61,358.78 348.56,360.91"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="7.49" length="15.97" shape="360.91,348.56 358.54,352.59 355.72,354.33 352.45,353.80 348.72,350.99"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="5.82" length="9.13" shape="350.99,348.72 353.12,350.33 354.99,350.64 356.60,349.64 357.95,347.34"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="13.89" length="14.93" shape="350.99,348.72 361.54,359.28"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="7.49" length="4.67" shape="350.99,348.72 353.80,352.45"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="7.49" length="11.30" shape="353.80,352.45 354.33,355.72 352.59,358.54 348.56,360.91"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="5.82" length="9.13" shape="347.34,357.95 349.64,356.60 350.64,354.99 350.33,353.12 348.72,350.99"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="12.89" length="15.41" shape="347.34,357.95 350.82,356.13 353.75,353.75 356.13,350.82 357.95,347.34"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="9.77" length="15.17" shape="347.34,357.95 351.64,356.62 355.44,356.40 358.74,357.29 361.54,359.28"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="8.53" length="11.39" shape="248.40,406.14 247.95,403.74 246.62,401.60 244.39,399.72 241.27,398.12"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="14.93" shape="248.40,406.14 248.40,391.21"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="9.77" length="3.61" shape="248.40,406.14 248.97,402.75 249.06,402.60"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="9.77" length="11.55" shape="249.06,402.60 250.68,399.79 253.52,397.26 257.51,395.16"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="8.53" length="11.39" shape="258.73,398.12 255.61,399.72 253.38,401.60 252.05,403.74 251.60,406.14"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="13.83" length="17.77" shape="258.73,398.12 254.70,399.19 250.00,399.55 245.30,399.19 241.27,398.12"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="7.49" length="15.97" shape="258.73,398.12 254.21,399.29 250.98,398.53 249.05,395.84 248.40,391.21"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="5.82" length="9.13" shape="251.60,391.21 251.97,393.86 253.08,395.40 254.92,395.83 257.51,395.16"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="13.89" length="14.93" shape="251.60,391.21 251.60,406.14"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="7.49" length="4.67" shape="251.60,391.21 250.95,395.84"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="7.49" length="11.30" shape="250.95,395.84 249.02,398.53 245.79,399.29 241.27,398.12"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="5.82" length="9.13" shape="242.49,395.16 245.08,395.83 246.92,395.40 248.03,393.86 248.40,391.21"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" speed="12.88" length="15.36" shape="242.49,395.16 246.14,396.23 250.00,396.59 253.86,396.23 257.51,395.16"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="9.77" length="15.17" shape="242.49,395.16 246.48,397.26 249.32,399.79 251.03,402.75 251.60,406.14"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="8.53" length="11.39" shape="151.44,360.91 148.09,359.84 145.19,359.59 142.74,360.16 140.72,361.54"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.88" length="17.92" shape="151.44,360.91 147.39,358.78 143.98,356.02 141.22,352.61 139.09,348.56"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" speed="7.49" length="15.97" shape="151.44,360.91 147.41,358.54 145.67,355.72 146.20,352.45 149.01,348.72"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="5.82" length="9.13" shape="151.28,350.99 149.67,353.12 149.36,354.99 150.36,356.60 152.66,357.95"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="13.89" length="14.93" shape="151.28,350.99 140.72,361.54"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="7.49" length="4.67" shape="151.28,350.99 147.55,353.80"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" speed="7.49" length="11.30" shape="147.55,353.80 144.28,354.33 141.46,352.59 139.09,348.56"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" speed="5.82" length="9.13" shape="142.05,347.34 143.40,349.64 145.01,350.64 146.88,350.33 149.01,348.72"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="12.89" length="15.41" shape="142.05,347.34 143.87,350.82 146.25,353.75 149.18,356.13 152.66,357.95"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="9.77" length="15.17" shape="142.05,347.34 143.38,351.64 143.60,355.44 142.71,358.74 140.72,361.54"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="8.53" length="11.39" shape="138.46,359.28 139.84,357.26 140.41,354.81 140.16,351.91 139.09,348.56"/>
    </edge>
    <edge id=":D4_10" function="internal">
        <lane id=":D4_10_0" index="0" speed="13.89" length="14.93" shape="138.46,359.28 149.01,348.72"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="9.77" length="3.61" shape="138.46,359.28 141.26,357.29 141.43,357.24"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" speed="9.77" length="11.55" shape="141.43,357.24 144.56,356.40 148.36,356.62 152.66,357.95"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="8.53" length="11.39" shape="101.88,258.73 100.28,255.61 98.40,253.38 96.26,252.05 93.86,251.60"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" speed="13.83" length="17.77" shape="101.88,258.73 100.81,254.70 100.45,250.00 100.81,245.30 101.88,241.27"/>
    </edge>
    <edge id=":D5_2" function="internal">
        <lane id=":D5_2_0" index="0" speed="7.49" length="15.97" shape="101.88,258.73 100.71,254.21 101.47,250.98 104.16,249.05 108.79,248.40"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="5.82" length="9.13" shape="108.79,251.60 106.14,251.97 104.60,253.08 104.17,254.92 104.84,257.51"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" speed="13.89" length="14.93" shape="108.79,251.60 93.86,251.60"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" speed="7.49" length="4.67" shape="108.79,251.60 104.16,250.95"/>
    </edge>
    <edge id=":D5_12" function="internal">
        <lane id=":D5_12_0" index="0" speed="7.49" length="11.30" shape="104.16,250.95 101.47,249.02 100.71,245.79 101.88,241.27"/>
    </edge>
    <edge id=":D5_6" function="internal">
        <lane id=":D5_6_0" index="0" speed="5.82" length="9.13" shape="104.84,242.49 104.17,245.08 104.60,246.92 106.14,248.03 108.79,248.40"/>
    </edge>
    <edge id=":D5_7" function="internal">
        <lane id=":D5_7_0" index="0" speed="12.88" length="15.36" shape="104.84,242.49 103.77,246.14 103.41,250.00 103.77,253.86 104.84,257.51"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" speed="9.77" length="15.17" shape="104.84,242.49 102.74,246.48 100.21,249.32 97.25,251.03 93.86,251.60"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" speed="8.53" length="11.39" shape="93.86,248.40 96.26,247.95 98.40,246.62 100.28,244.39 101.88,241.27"/>
    </edge>
    <edge id=":D5_10" function="internal">
        <lane id=":D5_10_0" index="0" speed="13.89" length="14.93" shape="93.86,248.40 108.79,248.40"/>
    </edge>
    <edge id=":D5_11" function="internal">
        <lane id=":D5_11_0" index="0" speed="9.77" length="3.61" shape="93.86,248.40 97.25,248.97 97.40,249.06"/>
    </edge>
    <edge id=":D5_13" function="internal">
        <lane id=":D5_13_0" index="0" speed="9.77" length="11.55" shape="97.40,249.06 100.21,250.68 102.74,253.52 104.84,257.51"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" speed="5.82" length="9.13" shape="149.01,151.28 146.88,149.67 145.01,149.36 143.40,150.36 142.05,152.66"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" speed="13.89" length="14.93" shape="149.01,151.28 138.46,140.72"/>
    </edge>
    <edge id=":D6_2" function="internal">
        <lane id=":D6_2_0" index="0" speed="7.49" length="4.67" shape="149.01,151.28 146.20,147.55"/>
    </edge>
    <edge id=":D6_12" function="internal">
        <lane id=":D6_12_0" index="0" speed="7.49" length="11.30" shape="146.20,147.55 145.67,144.28 147.41,141.46 151.44,139.09"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" speed="5.82" length="9.13" shape="152.66,142.05 150.36,143.40 149.36,145.01 149.67,146.88 151.28,149.01"/>
    </edge>
    <edge id=":D6_4" function="internal">
        <lane id=":D6_4_0" index="0" speed="12.89" length="15.41" shape="152.66,142.05 149.18,143.87 146.25,146.25 143.87,149.18 142.05,152.66"/>
    </edge>
    <edge id=":D6_5" function="internal">
        <lane id=":D6_5_0" index="0" speed="9.77" length="15.17" shape="152.66,142.05 148.36,143.38 144.56,143.60 141.26,142.71 138.46,140.72"/>
    </edge>
    <edge id=":D6_6" function="internal">
        <lane id=":D6_6_0" index="0" speed="8.53" length="11.39" shape="140.72,138.46 142.74,139.84 145.19,140.41 148.09,140.16 151.44,139.09"/>
    </edge>
    <edge id=":D6_7" function="internal">
        <lane id=":D6_7_0" index="0" speed="13.89" length="14.93" shape="140.72,138.46 151.28,149.01"/>
    </edge>
    <edge id=":D6_8" function="internal">
        <lane id=":D6_8_0" index="0" speed="9.77" length="3.61" shape="140.72,138.46 142.71,141.26 142.76,141.43"/>
    </edge>
    <edge id=":D6_13" function="internal">
        <lane id=":D6_13_0" index="0" speed="9.77" length="11.55" shape="142.76,141.43 143.60,144.56 143.38,148.36 142.05,152.66"/>
    </edge>
    <edge id=":D6_9" function="internal">
        <lane id=":D6_9_0" index="0" speed="8.53" length="11.39" shape="139.09,151.44 140.16,148.09 140.41,145.19 139.84,142.74 138.46,140.72"/>
    </edge>
    <edge id=":D6_10" function="internal">
        <lane id=":D6_10_0" index="0" speed="13.88" length="17.92" shape="139.09,151.44 141.22,147.39 143.98,143.98 147.39,141.22 151.44,139.09"/>
    </edge>
    <edge id=":D6_11" function="internal">
        <lane id=":D6_11_0" index="0" speed="7.49" length="15.97" shape="139.09,151.44 141.46,147.41 144.28,145.67 147.55,146.20 151.28,149.01"/>
    </edge>
    <edge id=":D7_0" function="internal">
        <lane id=":D7_0_0" index="0" speed="5.82" length="9.13" shape="248.40,108.79 248.03,106.14 246.92,104.60 245.08,104.17 242.49,104.84"/>
    </edge>
    <edge id=":D7_1" function="internal">
        <lane id=":D7_1_0" index="0" speed="13.89" length="14.93" shape="248.40,108.79 248.40,93.86"/>
    </edge>
    <edge id=":D7_2" function="internal">
        <lane id=":D7_2_0" index="0" speed="7.49" length="4.67" shape="248.40,108.79 249.05,104.16"/>
    </edge>
    <edge id=":D7_12" function="internal">
        <lane id=":D7_12_0" index="0" speed="7.49" length="11.30" shape="249.05,104.16 250.98,101.47 254.21,100.71 258.73,101.88"/>
    </edge>
    <edge id=":D7_3" function="internal">
        <lane id=":D7_3_0" index="0" speed="5.82" length="9.13" shape="257.51,104.84 254.92,104.17 253.08,104.60 251.97,106.14 251.60,108.79"/>
    </edge>
    <edge id=":D7_4" function="internal">
        <lane id=":D7_4_0" index="0" speed="12.88" length="15.36" shape="257.51,104.84 253.86,103.77 250.00,103.41 246.14,103.77 242.49,104.84"/>
    </edge>
    <edge id=":D7_5" function="internal">
        <lane id=":D7_5_0" index="0" speed="9.77" length="15.17" shape="257.51,104.84 253.52,102.74 250.68,100.21 248.97,97.25 248.40,93.86"/>
    </edge>
    <edge id=":D7_6" function="internal">
        <lane id=":D7_6_0" index="0" speed="8.53" length="11.39" shape="251.60,93.86 252.05,96.26 253.38,98.40 255.61,100.28 258.73,101.88"/>
    </edge>
    <edge id=":D7_7" function="internal">
        <lane id=":D7_7_0" index="0" speed="13.89" length="14.93" shape="251.60,93.86 251.60,108.79"/>
    </edge>
    <edge id=":D7_8" function="internal">
        <lane id=":D7_8_0" index="0" speed="9.77" length="3.61" shape="251.60,93.86 251.03,97.25 250.94,97.40"/>
    </edge>
    <edge id=":D7_13" function="internal">
        <lane id=":D7_13_0" index="0" speed="9.77" length="11.55" shape="250.94,97.40 249.32,100.21 246.48,102.74 242.49,104.84"/>
    </edge>
    <edge id=":D7_9" function="internal">
        <lane id=":D7_9_0" index="0" speed="8.53" length="11.39" shape="241.27,101.88 244.39,100.28 246.62,98.40 247.95,96.26 248.40,93.86"/>
    </edge>
    <edge id=":D7_10" function="internal">
        <lane id=":D7_10_0" index="0" speed="13.83" length="17.77" shape="241.27,101.88 245.30,100.81 250.00,100.45 254.70,100.81 258.73,101.88"/>
    </edge>
    <edge id=":D7_11" function="internal">
        <lane id=":D7_11_0" index="0" speed="7.49" length="15.97" shape="241.27,101.88 245.79,100.71 249.02,101.47 250.95,104.16 251.60,108.79"/>
    </edge>
    <edge id=":D8_0" function="internal">
        <lane id=":D8_0_0" index="0" speed="5.82" length="9.13" shape="357.95,152.66 356.60,150.36 354.99,149.36 353.12,149.67 350.99,151.28"/>
    </edge>
    <edge id=":D8_1" function="internal">
        <lane id=":D8_1_0" index="0" speed="12.89" length="15.41" shape="357.95,152.66 356.13,149.18 353.75,146.25 350.82,143.87 347.34,142.05"/>
    </edge>
    <edge id=":D8_2" function="internal">
        <lane id=":D8_2_0" index="0" speed="9.77" length="15.17" shape="357.95,152.66 356.62,148.36 356.40,144.56 357.29,141.26 359.28,138.46"/>
    </edge>
    <edge id=":D8_3" function="internal">
        <lane id=":D8_3_0" index="0" speed="8.53" length="11.39" shape="361.54,140.72 360.16,142.74 359.59,145.19 359.84,148.09 360.91,151.44"/>
    </edge>
    <edge id=":D8_4" function="internal">
        <lane id=":D8_4_0" index="0" speed="13.89" length="14.93" shape="361.54,140.72 350.99,151.28"/>
    </edge>
    <edge id=":D8_5" function="internal">
        <lane id=":D8_5_0" index="0" speed="9.77" length="3.61" shape="361.54,140.72 358.74,142.71 358.57,142.76"/>
    </edge>
    <edge id=":D8_12" function="internal">
        <lane id=":D8_12_0" index="0" speed="9.77" length="11.55" shape="358.57,142.76 355.44,143.60 351.64,143.38 347.34,142.05"/>
    </edge>
    <edge id=":D8_6" function="internal">
        <lane id=":D8_6_0" index="0" speed="8.53" length="11.39" shape="348.56,139.09 351.91,140.16 354.81,140.41 357.26,139.84 359.28,138.46"/>
    </edge>
    <edge id=":D8_7" function="internal">
        <lane id=":D8_7_0" index="0" speed="13.88" length="17.92" shape="348.56,139.09 352.61,141.22 356.02,143.98 358.78,147.39 360.91,151.44"/>
    </edge>
    <edge id=":D8_8" function="internal">
        <lane id=":D8_8_0" index="0" speed="7.49" length="15.97" shape="348.56,139.09 352.59,141.46 354.33,144.28 353.80,147.55 350.99,151.28"/>
    </edge>
    <edge id=":D8_9" function="internal">
        <lane id=":D8_9_0" index="0" speed="5.82" length="9.13" shape="348.72,149.01 350.33,146.88 350.64,145.01 349.64,143.40 347.34,142.05"/>
    </edge>
    <edge id=":D8_10" function="internal">
        <lane id=":D8_10_0" index="0" speed="13.89" length="14.93" shape="348.72,149.01 359.28,138.46"/>
    </edge>
    <edge id=":D8_11" function="internal">
        <lane id=":D8_11_0" index="0" speed="7.49" length="4.67" shape="348.72,149.01 352.45,146.20"/>
    </edge>
    <edge id=":D8_13" function="internal">
        <lane id=":D8_13_0" index="0" speed="7.49" length="11.30" shape="352.45,146.20 355.72,145.67 358.54,147.41 360.91,151.44"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="8.53" length="11.39" shape="456.14,251.60 453.74,252.05 451.60,253.38 449.72,255.61 448.11,258.73"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="14.93" shape="456.14,251.60 441.21,251.60"/>
    </edge>
    <edge id=":E1_2" function="internal">
        <lane id=":E1_2_0" index="0" speed="9.77" length="3.61" shape="456.14,251.60 452.75,251.03 452.60,250.94"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" speed="9.77" length="11.55" shape="452.60,250.94 449.79,249.32 447.26,246.48 445.16,242.49"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="8.53" length="11.39" shape="448.11,241.27 449.72,244.39 451.60,246.62 453.74,247.95 456.14,248.40"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="13.88" length="17.92" shape="448.11,241.27 449.47,245.63 449.92,250.00 449.47,254.37 448.11,258.73"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="7.49" length="15.97" shape="448.11,241.27 449.29,245.79 448.53,249.02 445.84,250.95 441.21,251.60"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" speed="5.82" length="9.13" shape="441.21,248.40 443.86,248.03 445.39,246.92 445.83,245.08 445.16,242.49"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="13.89" length="14.93" shape="441.21,248.40 456.14,248.40"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="7.49" length="4.67" shape="441.21,248.40 445.84,249.05"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="7.49" length="11.30" shape="445.84,249.05 448.53,250.98 449.29,254.21 448.11,258.73"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="5.82" length="9.13" shape="445.16,257.51 445.83,254.92 445.39,253.08 443.86,251.97 441.21,251.60"/>
    </edge>
    <edge id=":E1_10" function="internal">
        <lane id=":E1_10_0" index="0" speed="12.89" length="15.41" shape="445.16,257.51 446.32,253.75 446.71,250.00 446.32,246.25 445.16,242.49"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="9.77" length="15.17" shape="445.16,257.51 447.26,253.52 449.79,250.68 452.75,248.97 456.14,248.40"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="8.53" length="11.39" shape="394.63,396.89 392.62,395.51 390.16,394.94 387.26,395.19 383.91,396.26"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="14.93" shape="394.63,396.89 384.07,386.34"/>
    </edge>
    <edge id=":E2_2" function="internal">
        <lane id=":E2_2_0" index="0" speed="9.77" length="3.61" shape="394.63,396.89 392.64,394.09 392.59,393.92"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" speed="9.77" length="11.55" shape="392.59,393.92 391.75,390.79 391.97,386.99 393.31,382.69"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="8.53" length="11.39" shape="396.26,383.91 395.19,387.26 394.94,390.16 395.51,392.62 396.89,394.63"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="13.82" length="17.77" shape="396.26,383.91 394.17,387.52 391.10,391.10 387.52,394.17 383.91,396.26"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="7.49" length="15.97" shape="396.26,383.91 393.90,387.94 391.07,389.68 387.80,389.15 384.07,386.34"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" speed="5.82" length="9.13" shape="386.34,384.07 388.47,385.68 390.34,385.99 391.95,384.99 393.31,382.69"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" speed="13.89" length="14.93" shape="386.34,384.07 396.89,394.63"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="7.49" length="4.67" shape="386.34,384.07 389.15,387.80"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="7.49" length="11.30" shape="389.15,387.80 389.68,391.07 387.94,393.90 383.91,396.26"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="5.82" length="9.13" shape="382.69,393.31 384.99,391.95 385.99,390.34 385.68,388.47 384.07,386.34"/>
    </edge>
    <edge id=":E2_10" function="internal">
        <lane id=":E2_10_0" index="0" speed="12.87" length="15.36" shape="382.69,393.31 386.03,391.49 389.01,389.01 391.49,386.03 393.31,382.69"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="9.77" length="15.17" shape="382.69,393.31 386.99,391.97 390.79,391.75 394.09,392.64 396.89,394.63"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="8.53" length="11.39" shape="248.40,456.14 247.95,453.74 246.62,451.60 244.39,449.72 241.27,448.11"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="13.89" length="14.93" shape="248.40,456.14 248.40,441.21"/>
    </edge>
    <edge id=":E3_2" function="internal">
        <lane id=":E3_2_0" index="0" speed="9.77" length="3.61" shape="248.40,456.14 248.97,452.75 249.06,452.60"/>
    </edge>
    <edge id=":E3_12" function="internal">
        <lane id=":E3_12_0" index="0" speed="9.77" length="11.55" shape="249.06,452.60 250.68,449.79 253.52,447.26 257.51,445.16"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="8.53" length="11.39" shape="258.73,448.11 255.61,449.72 253.38,451.60 252.05,453.74 251.60,456.14"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="13.88" length="17.92" shape="258.73,448.11 254.37,449.47 250.00,449.92 245.63,449.47 241.27,448.11"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="7.49" length="15.97" shape="258.73,448.11 254.21,449.29 250.98,448.53 249.05,445.84 248.40,441.21"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" speed="5.82" length="9.13" shape="251.60,441.21 251.97,443.86 253.08,445.39 254.92,445.83 257.51,445.16"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" speed="13.89" length="14.93" shape="251.60,441.21 251.60,456.14"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="7.49" length="4.67" shape="251.60,441.21 250.95,445.84"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" speed="7.49" length="11.30" shape="250.95,445.84 249.02,448.53 245.79,449.29 241.27,448.11"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" speed="5.82" length="9.13" shape="242.49,445.16 245.08,445.83 246.92,445.39 248.03,443.86 248.40,441.21"/>
    </edge>
    <edge id=":E3_10" function="internal">
        <lane id=":E3_10_0" index="0" speed="12.89" length="15.41" shape="242.49,445.16 246.25,446.32 250.00,446.71 253.75,446.32 257.51,445.16"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" speed="9.77" length="15.17" shape="242.49,445.16 246.48,447.26 249.32,449.79 251.03,452.75 251.60,456.14"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="8.53" length="11.39" shape="116.09,396.26 112.74,395.19 109.84,394.94 107.38,395.51 105.37,396.89"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" speed="13.82" length="17.77" shape="116.09,396.26 112.48,394.17 108.90,391.10 105.83,387.52 103.74,383.91"/>
    </edge>
    <edge id=":E4_2" function="internal">
        <lane id=":E4_2_0" index="0" speed="7.49" length="15.97" shape="116.09,396.26 112.06,393.90 110.32,391.07 110.85,387.80 113.66,384.07"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="5.82" length="9.13" shape="115.93,386.34 114.32,388.47 114.01,390.34 115.01,391.95 117.31,393.31"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="13.89" length="14.93" shape="115.93,386.34 105.37,396.89"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" speed="7.49" length="4.67" shape="115.93,386.34 112.20,389.15"/>
    </edge>
    <edge id=":E4_12" function="internal">
        <lane id=":E4_12_0" index="0" speed="7.49" length="11.30" shape="112.20,389.15 108.93,389.68 106.10,387.94 103.74,383.91"/>
    </edge>
    <edge id=":E4_6" function="internal">
        <lane id=":E4_6_0" index="0" speed="5.82" length="9.13" shape="106.69,382.69 108.05,384.99 109.66,385.99 111.53,385.68 113.66,384.07"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" speed="12.87" length="15.36" shape="106.69,382.69 108.51,386.03 110.99,389.01 113.97,391.49 117.31,393.31"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" speed="9.77" length="15.17" shape="106.69,382.69 108.03,386.99 108.25,390.79 107.36,394.09 105.37,396.89"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" speed="8.53" length="11.39" shape="103.11,394.63 104.49,392.62 105.06,390.16 104.81,387.26 103.74,383.91"/>
    </edge>
    <edge id=":E4_10" function="internal">
        <lane id=":E4_10_0" index="0" speed="13.89" length="14.93" shape="103.11,394.63 113.66,384.07"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" speed="9.77" length="3.61" shape="103.11,394.63 105.91,392.64 106.08,392.59"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" speed="9.77" length="11.55" shape="106.08,392.59 109.21,391.75 113.01,391.97 117.31,393.31"/>
    </edge>
    <edge id=":E5_0" function="internal">
        <lane id=":E5_0_0" index="0" speed="8.53" length="11.39" shape="51.89,258.73 50.28,255.61 48.40,253.38 46.26,252.05 43.86,251.60"/>
    </edge>
    <edge id=":E5_1" function="internal">
        <lane id=":E5_1_0" index="0" speed="13.88" length="17.92" shape="51.89,258.73 50.53,254.37 50.08,250.00 50.53,245.63 51.89,241.27"/>
    </edge>
    <edge id=":E5_2" function="internal">
        <lane id=":E5_2_0" index="0" speed="7.49" length="15.97" shape="51.89,258.73 50.71,254.21 51.47,250.98 54.16,249.05 58.79,248.40"/>
    </edge>
    <edge id=":E5_3" function="internal">
        <lane id=":E5_3_0" index="0" speed="5.82" length="9.13" shape="58.79,251.60 56.14,251.97 54.61,253.08 54.17,254.92 54.84,257.51"/>
    </edge>
    <edge id=":E5_4" function="internal">
        <lane id=":E5_4_0" index="0" speed="13.89" length="14.93" shape="58.79,251.60 43.86,251.60"/>
    </edge>
    <edge id=":E5_5" function="internal">
        <lane id=":E5_5_0" index="0" speed="7.49" length="4.67" shape="58.79,251.60 54.16,250.95"/>
    </edge>
    <edge id=":E5_12" function="internal">
        <lane id=":E5_12_0" index="0" speed="7.49" length="11.30" shape="54.16,250.95 51.47,249.02 50.71,245.79 51.89,241.27"/>
    </edge>
    <edge id=":E5_6" function="internal">
        <lane id=":E5_6_0" index="0" speed="5.82" length="9.13" shape="54.84,242.49 54.17,245.08 54.61,246.92 56.14,248.03 58.79,248.40"/>
    </edge>
    <edge id=":E5_7" function="internal">
        <lane id=":E5_7_0" index="0" speed="12.89" length="15.41" shape="54.84,242.49 53.68,246.25 53.29,250.00 53.68,253.75 54.84,257.51"/>
    </edge>
    <edge id=":E5_8" function="internal">
        <lane id=":E5_8_0" index="0" speed="9.77" length="15.17" shape="54.84,242.49 52.74,246.48 50.21,249.32 47.25,251.03 43.86,251.60"/>
    </edge>
    <edge id=":E5_9" function="internal">
        <lane id=":E5_9_0" index="0" speed="8.53" length="11.39" shape="43.86,248.40 46.26,247.95 48.40,246.62 50.28,244.39 51.89,241.27"/>
    </edge>
    <edge id=":E5_10" function="internal">
        <lane id=":E5_10_0" index="0" speed="13.89" length="14.93" shape="43.86,248.40 58.79,248.40"/>
    </edge>
    <edge id=":E5_11" function="internal">
        <lane id=":E5_11_0" index="0" speed="9.77" length="3.61" shape="43.86,248.40 47.25,248.97 47.40,249.06"/>
    </edge>
    <edge id=":E5_13" function="internal">
        <lane id=":E5_13_0" index="0" speed="9.77" length="11.55" shape="47.40,249.06 50.21,250.68 52.74,253.52 54.84,257.51"/>
    </edge>
    <edge id=":E6_0" function="internal">
        <lane id=":E6_0_0" index="0" speed="5.82" length="9.13" shape="113.66,115.93 111.53,114.32 109.66,114.01 108.05,115.01 106.69,117.31"/>
    </edge>
    <edge id=":E6_1" function="internal">
        <lane id=":E6_1_0" index="0" speed="13.89" length="14.93" shape="113.66,115.93 103.11,105.37"/>
    </edge>
    <edge id=":E6_2" function="internal">
        <lane id=":E6_2_0" index="0" speed="7.49" length="4.67" shape="113.66,115.93 110.85,112.20"/>
    </edge>
    <edge id=":E6_12" function="internal">
        <lane id=":E6_12_0" index="0" speed="7.49" length="11.30" shape="110.85,112.20 110.32,108.93 112.06,106.10 116.09,103.74"/>
    </edge>
    <edge id=":E6_3" function="internal">
        <lane id=":E6_3_0" index="0" speed="5.82" length="9.13" shape="117.31,106.69 115.01,108.05 114.01,109.66 114.32,111.53 115.93,113.66"/>
    </edge>
    <edge id=":E6_4" function="internal">
        <lane id=":E6_4_0" index="0" speed="12.87" length="15.36" shape="117.31,106.69 113.97,108.51 110.99,110.99 108.51,113.97 106.69,117.31"/>
    </edge>
    <edge id=":E6_5" function="internal">
        <lane id=":E6_5_0" index="0" speed="9.77" length="15.17" shape="117.31,106.69 113.01,108.03 109.21,108.25 105.91,107.36 103.11,105.37"/>
    </edge>
    <edge id=":E6_6" function="internal">
        <lane id=":E6_6_0" index="0" speed="8.53" length="11.39" shape="105.37,103.11 107.38,104.49 109.84,105.06 112.74,104.81 116.09,103.74"/>
    </edge>
    <edge id=":E6_7" function="internal">
        <lane id=":E6_7_0" index="0" speed="13.89" length="14.93" shape="105.37,103.11 115.93,113.66"/>
    </edge>
    <edge id=":E6_8" function="internal">
        <lane id=":E6_8_0" index="0" speed="9.77" length="3.61" shape="105.37,103.11 107.36,105.91 107.41,106.08"/>
    </edge>
    <edge id=":E6_13" function="internal">
        <lane id=":E6_13_0" index="0" speed="9.77" length="11.55" shape="107.41,106.08 108.25,109.21 108.03,113.01 106.69,117.31"/>
    </edge>
    <edge id=":E6_9" function="internal">
        <lane id=":E6_9_0" index="0" speed="8.53" length="11.39" shape="103.74,116.09 104.81,112.74 105.06,109.84 104.49,107.38 103.11,105.37"/>
    </edge>
    <edge id=":E6_10" function="internal">
        <lane id=":E6_10_0" index="0" speed="13.82" length="17.77" shape="103.74,116.09 105.83,112.48 108.90,108.90 112.48,105.83 116.09,103.74"/>
    </edge>
    <edge id=":E6_11" function="internal">
        <lane id=":E6_11_0" index="0" speed="7.49" length="15.97" shape="103.74,116.09 106.10,112.06 108.93,110.32 112.20,110.85 115.93,113.66"/>
    </edge>
    <edge id=":E7_0" function="internal">
        <lane id=":E7_0_0" index="0" speed="5.82" length="9.13" shape="248.40,58.79 248.03,56.14 246.92,54.61 245.08,54.17 242.49,54.84"/>
    </edge>
    <edge id=":E7_1" function="internal">
        <lane id=":E7_1_0" index="0" speed="13.89" length="14.93" shape="248.40,58.79 248.40,43.86"/>
    </edge>
    <edge id=":E7_2" function="internal">
        <lane id=":E7_2_0" index="0" speed="7.49" length="4.67" shape="248.40,58.79 249.05,54.16"/>
    </edge>
    <edge id=":E7_12" function="internal">
        <lane id=":E7_12_0" index="0" speed="7.49" length="11.30" shape="249.05,54.16 250.98,51.47 254.21,50.71 258.73,51.89"/>
    </edge>
    <edge id=":E7_3" function="internal">
        <lane id=":E7_3_0" index="0" speed="5.82" length="9.13" shape="257.51,54.84 254.92,54.17 253.08,54.61 251.97,56.14 251.60,58.79"/>
    </edge>
    <edge id=":E7_4" function="internal">
        <lane id=":E7_4_0" index="0" speed="12.89" length="15.41" shape="257.51,54.84 253.75,53.68 250.00,53.29 246.25,53.68 242.49,54.84"/>
    </edge>
    <edge id=":E7_5" function="internal">
        <lane id=":E7_5_0" index="0" speed="9.77" length="15.17" shape="257.51,54.84 253.52,52.74 250.68,50.21 248.97,47.25 248.40,43.86"/>
    </edge>
    <edge id=":E7_6" function="internal">
        <lane id=":E7_6_0" index="0" speed="8.53" length="11.39" shape="251.60,43.86 252.05,46.26 253.38,48.40 255.61,50.28 258.73,51.89"/>
    </edge>
    <edge id=":E7_7" function="internal">
        <lane id=":E7_7_0" index="0" speed="13.89" length="14.93" shape="251.60,43.86 251.60,58.79"/>
    </edge>
    <edge id=":E7_8" function="internal">
        <lane id=":E7_8_0" index="0" speed="9.77" length="3.61" shape="251.60,43.86 251.03,47.25 250.94,47.40"/>
    </edge>
    <edge id=":E7_13" function="internal">
        <lane id=":E7_13_0" index="0" speed="9.77" length="11.55" shape="250.94,47.40 249.32,50.21 246.48,52.74 242.49,54.84"/>
    </edge>
    <edge id=":E7_9" function="internal">
        <lane id=":E7_9_0" index="0" speed="8.53" length="11.39" shape="241.27,51.89 244.39,50.28 246.62,48.40 247.95,46.26 248.40,43.86"/>
    </edge>
    <edge id=":E7_10" function="internal">
        <lane id=":E7_10_0" index="0" speed="13.88" length="17.92" shape="241.27,51.89 245.63,50.53 250.00,50.08 254.37,50.53 258.73,51.89"/>
    </edge>
    <edge id=":E7_11" function="internal">
        <lane id=":E7_11_0" index="0" speed="7.49" length="15.97" shape="241.27,51.89 245.79,50.71 249.02,51.47 250.95,54.16 251.60,58.79"/>
    </edge>
    <edge id=":E8_0" function="internal">
        <lane id=":E8_0_0" index="0" speed="5.82" length="9.13" shape="393.31,117.31 391.95,115.01 390.34,114.01 388.47,114.32 386.34,115.93"/>
    </edge>
    <edge id=":E8_1" function="internal">
        <lane id=":E8_1_0" index="0" speed="12.87" length="15.36" shape="393.31,117.31 391.49,113.97 389.01,110.99 386.03,108.51 382.69,106.69"/>
    </edge>
    <edge id=":E8_2" function="internal">
        <lane id=":E8_2_0" index="0" speed="9.77" length="15.17" shape="393.31,117.31 391.97,113.01 391.75,109.21 392.64,105.91 394.63,103.11"/>
    </edge>
    <edge id=":E8_3" function="internal">
        <lane id=":E8_3_0" index="0" speed="8.53" length="11.39" shape="396.89,105.37 395.51,107.38 394.94,109.84 395.19,112.74 396.26,116.09"/>
    </edge>
    <edge id=":E8_4" function="internal">
        <lane id=":E8_4_0" index="0" speed="13.89" length="14.93" shape="396.89,105.37 386.34,115.93"/>
    </edge>
    <edge id=":E8_5" function="internal">
        <lane id=":E8_5_0" index="0" speed="9.77" length="3.61" shape="396.89,105.37 394.09,107.36 393.92,107.41"/>
    </edge>
    <edge id=":E8_12" function="internal">
        <lane id=":E8_12_0" index="0" speed="9.77" length="11.55" shape="393.92,107.41 390.79,108.25 386.99,108.03 382.69,106.69"/>
    </edge>
    <edge id=":E8_6" function="internal">
        <lane id=":E8_6_0" index="0" speed="8.53" length="11.39" shape="383.91,103.74 387.26,104.81 390.16,105.06 392.62,104.49 394.63,103.11"/>
    </edge>
    <edge id=":E8_7" function="internal">
        <lane id=":E8_7_0" index="0" speed="13.82" length="17.77" shape="383.91,103.74 387.52,105.83 391.10,108.90 394.17,112.48 396.26,116.09"/>
    </edge>
    <edge id=":E8_8" function="internal">
        <lane id=":E8_8_0" index="0" speed="7.49" length="15.97" shape="383.91,103.74 387.94,106.10 389.68,108.93 389.15,112.20 386.34,115.93"/>
    </edge>
    <edge id=":E8_9" function="internal">
        <lane id=":E8_9_0" index="0" speed="5.82" length="9.13" shape="384.07,113.66 385.68,111.53 385.99,109.66 384.99,108.05 382.69,106.69"/>
    </edge>
    <edge id=":E8_10" function="internal">
        <lane id=":E8_10_0" index="0" speed="13.89" length="14.93" shape="384.07,113.66 394.63,103.11"/>
    </edge>
    <edge id=":E8_11" function="internal">
        <lane id=":E8_11_0" index="0" speed="7.49" length="4.67" shape="384.07,113.66 387.80,110.85"/>
    </edge>
    <edge id=":E8_13" function="internal">
        <lane id=":E8_13_0" index="0" speed="7.49" length="11.30" shape="387.80,110.85 391.07,110.32 393.90,112.06 396.26,116.09"/>
    </edge>
    <edge id=":F1_0" function="internal">
        <lane id=":F1_0_0" index="0" speed="13.82" length="17.77" shape="498.11,241.27 499.19,245.30 499.55,250.00 499.19,254.70 498.11,258.73"/>
    </edge>
    <edge id=":F1_1" function="internal">
        <lane id=":F1_1_0" index="0" speed="7.49" length="6.17" shape="498.11,241.27 499.29,245.79 498.94,247.25"/>
    </edge>
    <edge id=":F1_6" function="internal">
        <lane id=":F1_6_0" index="0" speed="7.49" length="9.80" shape="498.94,247.25 498.53,249.02 495.84,250.95 491.21,251.60"/>
    </edge>
    <edge id=":F1_2" function="internal">
        <lane id=":F1_2_0" index="0" speed="5.82" length="9.13" shape="491.21,248.40 493.86,248.03 495.40,246.92 495.83,245.08 495.16,242.49"/>
    </edge>
    <edge id=":F1_3" function="internal">
        <lane id=":F1_3_0" index="0" speed="7.49" length="15.97" shape="491.21,248.40 495.84,249.05 498.53,250.98 499.29,254.21 498.11,258.73"/>
    </edge>
    <edge id=":F1_4" function="internal">
        <lane id=":F1_4_0" index="0" speed="5.82" length="9.13" shape="495.16,257.51 495.83,254.92 495.40,253.08 493.86,251.97 491.21,251.60"/>
    </edge>
    <edge id=":F1_5" function="internal">
        <lane id=":F1_5_0" index="0" speed="12.87" length="15.36" shape="495.16,257.51 496.23,253.86 496.59,250.00 496.23,246.14 495.16,242.49"/>
    </edge>
    <edge id=":F2_0" function="internal">
        <lane id=":F2_0_0" index="0" speed="13.88" length="17.92" shape="431.62,419.27 429.49,423.32 426.73,426.73 423.32,429.49 419.27,431.62"/>
    </edge>
    <edge id=":F2_1" function="internal">
        <lane id=":F2_1_0" index="0" speed="7.49" length="5.89" shape="431.62,419.27 429.25,423.30 428.22,423.94"/>
    </edge>
    <edge id=":F2_6" function="internal">
        <lane id=":F2_6_0" index="0" speed="7.49" length="10.09" shape="428.22,423.94 426.43,425.04 423.16,424.51 419.43,421.70"/>
    </edge>
    <edge id=":F2_2" function="internal">
        <lane id=":F2_2_0" index="0" speed="5.82" length="9.13" shape="421.70,419.43 423.83,421.04 425.70,421.35 427.31,420.35 428.67,418.05"/>
    </edge>
    <edge id=":F2_3" function="internal">
        <lane id=":F2_3_0" index="0" speed="7.49" length="15.97" shape="421.70,419.43 424.51,423.16 425.04,426.43 423.30,429.25 419.27,431.62"/>
    </edge>
    <edge id=":F2_4" function="internal">
        <lane id=":F2_4_0" index="0" speed="5.82" length="9.13" shape="418.05,428.67 420.35,427.31 421.35,425.70 421.04,423.83 419.43,421.70"/>
    </edge>
    <edge id=":F2_5" function="internal">
        <lane id=":F2_5_0" index="0" speed="12.89" length="15.41" shape="418.05,428.67 421.53,426.84 424.46,424.46 426.84,421.53 428.67,418.05"/>
    </edge>
    <edge id=":F3_0" function="internal">
        <lane id=":F3_0_0" index="0" speed="13.82" length="17.77" shape="258.73,498.11 254.70,499.19 250.00,499.55 245.30,499.19 241.27,498.11"/>
    </edge>
    <edge id=":F3_1" function="internal">
        <lane id=":F3_1_0" index="0" speed="7.49" length="6.17" shape="258.73,498.11 254.21,499.29 252.75,498.94"/>
    </edge>
    <edge id=":F3_6" function="internal">
        <lane id=":F3_6_0" index="0" speed="7.49" length="9.80" shape="252.75,498.94 250.98,498.53 249.05,495.84 248.40,491.21"/>
    </edge>
    <edge id=":F3_2" function="internal">
        <lane id=":F3_2_0" index="0" speed="5.82" length="9.13" shape="251.60,491.21 251.97,493.86 253.08,495.40 254.92,495.83 257.51,495.16"/>
    </edge>
    <edge id=":F3_3" function="internal">
        <lane id=":F3_3_0" index="0" speed="7.49" length="15.97" shape="251.60,491.21 250.95,495.84 249.02,498.53 245.79,499.29 241.27,498.11"/>
    </edge>
    <edge id=":F3_4" function="internal">
        <lane id=":F3_4_0" index="0" speed="5.82" length="9.13" shape="242.49,495.16 245.08,495.83 246.92,495.40 248.03,493.86 248.40,491.21"/>
    </edge>
    <edge id=":F3_5" function="internal">
        <lane id=":F3_5_0" index="0" speed="12.87" length="15.36" shape="242.49,495.16 246.14,496.23 250.00,496.59 253.86,496.23 257.51,495.16"/>
    </edge>
    <edge id=":F4_0" function="internal">
        <lane id=":F4_0_0" index="0" speed="13.88" length="17.92" shape="80.73,431.62 76.68,429.49 73.27,426.73 70.51,423.32 68.38,419.27"/>
    </edge>
    <edge id=":F4_1" function="internal">
        <lane id=":F4_1_0" index="0" speed="7.49" length="5.89" shape="80.73,431.62 76.70,429.25 76.06,428.22"/>
    </edge>
    <edge id=":F4_6" function="internal">
        <lane id=":F4_6_0" index="0" speed="7.49" length="10.09" shape="76.06,428.22 74.96,426.43 75.49,423.16 78.30,419.43"/>
    </edge>
    <edge id=":F4_2" function="internal">
        <lane id=":F4_2_0" index="0" speed="5.82" length="9.13" shape="80.57,421.70 78.96,423.83 78.65,425.70 79.65,427.31 81.95,428.67"/>
    </edge>
    <edge id=":F4_3" function="internal">
        <lane id=":F4_3_0" index="0" speed="7.49" length="15.97" shape="80.57,421.70 76.84,424.51 73.57,425.04 70.75,423.30 68.38,419.27"/>
    </edge>
    <edge id=":F4_4" function="internal">
        <lane id=":F4_4_0" index="0" speed="5.82" length="9.13" shape="71.33,418.05 72.69,420.35 74.30,421.35 76.17,421.04 78.30,419.43"/>
    </edge>
    <edge id=":F4_5" function="internal">
        <lane id=":F4_5_0" index="0" speed="12.89" length="15.41" shape="71.33,418.05 73.16,421.53 75.54,424.46 78.47,426.84 81.95,428.67"/>
    </edge>
    <edge id=":F5_0" function="internal">
        <lane id=":F5_0_0" index="0" speed="13.82" length="17.77" shape="1.89,258.73 0.81,254.70 0.45,250.00 0.81,245.30 1.89,241.27"/>
    </edge>
    <edge id=":F5_1" function="internal">
        <lane id=":F5_1_0" index="0" speed="7.49" length="6.17" shape="1.89,258.73 0.71,254.21 1.06,252.75"/>
    </edge>
    <edge id=":F5_6" function="internal">
        <lane id=":F5_6_0" index="0" speed="7.49" length="9.80" shape="1.06,252.75 1.47,250.98 4.16,249.05 8.79,248.40"/>
    </edge>
    <edge id=":F5_2" function="internal">
        <lane id=":F5_2_0" index="0" speed="5.82" length="9.13" shape="8.79,251.60 6.14,251.97 4.60,253.08 4.17,254.92 4.84,257.51"/>
    </edge>
    <edge id=":F5_3" function="internal">
        <lane id=":F5_3_0" index="0" speed="7.49" length="15.97" shape="8.79,251.60 4.16,250.95 1.47,249.02 0.71,245.79 1.89,241.27"/>
    </edge>
    <edge id=":F5_4" function="internal">
        <lane id=":F5_4_0" index="0" speed="5.82" length="9.13" shape="4.84,242.49 4.17,245.08 4.60,246.92 6.14,248.03 8.79,248.40"/>
    </edge>
    <edge id=":F5_5" function="internal">
        <lane id=":F5_5_0" index="0" speed="12.87" length="15.36" shape="4.84,242.49 3.77,246.14 3.41,250.00 3.77,253.86 4.84,257.51"/>
    </edge>
    <edge id=":F6_0" function="internal">
        <lane id=":F6_0_0" index="0" speed="5.82" length="9.13" shape="78.30,80.57 76.17,78.96 74.30,78.65 72.69,79.65 71.33,81.95"/>
    </edge>
    <edge id=":F6_1" function="internal">
        <lane id=":F6_1_0" index="0" speed="7.49" length="15.97" shape="78.30,80.57 75.49,76.84 74.96,73.57 76.70,70.75 80.73,68.38"/>
    </edge>
    <edge id=":F6_2" function="internal">
        <lane id=":F6_2_0" index="0" speed="5.82" length="9.13" shape="81.95,71.33 79.65,72.69 78.65,74.30 78.96,76.17 80.57,78.30"/>
    </edge>
    <edge id=":F6_3" function="internal">
        <lane id=":F6_3_0" index="0" speed="12.89" length="15.41" shape="81.95,71.33 78.47,73.16 75.54,75.54 73.16,78.47 71.33,81.95"/>
    </edge>
    <edge id=":F6_4" function="internal">
        <lane id=":F6_4_0" index="0" speed="13.88" length="17.92" shape="68.38,80.73 70.51,76.68 73.27,73.27 76.68,70.51 80.73,68.38"/>
    </edge>
    <edge id=":F6_5" function="internal">
        <lane id=":F6_5_0" index="0" speed="7.49" length="5.89" shape="68.38,80.73 70.75,76.70 71.78,76.06"/>
    </edge>
    <edge id=":F6_6" function="internal">
        <lane id=":F6_6_0" index="0" speed="7.49" length="10.09" shape="71.78,76.06 73.57,74.96 76.84,75.49 80.57,78.30"/>
    </edge>
    <edge id=":F7_0" function="internal">
        <lane id=":F7_0_0" index="0" speed="5.82" length="9.13" shape="248.40,8.79 248.03,6.14 246.92,4.60 245.08,4.17 242.49,4.84"/>
    </edge>
    <edge id=":F7_1" function="internal">
        <lane id=":F7_1_0" index="0" speed="7.49" length="15.97" shape="248.40,8.79 249.05,4.16 250.98,1.47 254.21,0.71 258.73,1.89"/>
    </edge>
    <edge id=":F7_2" function="internal">
        <lane id=":F7_2_0" index="0" speed="5.82" length="9.13" shape="257.51,4.84 254.92,4.17 253.08,4.60 251.97,6.14 251.60,8.79"/>
    </edge>
    <edge id=":F7_3" function="internal">
        <lane id=":F7_3_0" index="0" speed="12.87" length="15.36" shape="257.51,4.84 253.86,3.77 250.00,3.41 246.14,3.77 242.49,4.84"/>
    </edge>
    <edge id=":F7_4" function="internal">
        <lane id=":F7_4_0" index="0" speed="13.82" length="17.77" shape="241.27,1.89 245.30,0.81 250.00,0.45 254.70,0.81 258.73,1.89"/>
    </edge>
    <edge id=":F7_5" function="internal">
        <lane id=":F7_5_0" index="0" speed="7.49" length="6.17" shape="241.27,1.89 245.79,0.71 247.25,1.06"/>
    </edge>
    <edge id=":F7_6" function="internal">
        <lane id=":F7_6_0" index="0" speed="7.49" length="9.80" shape="247.25,1.06 249.02,1.47 250.95,4.16 251.60,8.79"/>
    </edge>
    <edge id=":F8_0" function="internal">
        <lane id=":F8_0_0" index="0" speed="5.82" length="9.13" shape="428.67,81.95 427.31,79.65 425.70,78.65 423.83,78.96 421.70,80.57"/>
    </edge>
    <edge id=":F8_1" function="internal">
        <lane id=":F8_1_0" index="0" speed="12.89" length="15.41" shape="428.67,81.95 426.84,78.47 424.46,75.54 421.53,73.16 418.05,71.33"/>
    </edge>
    <edge id=":F8_2" function="internal">
        <lane id=":F8_2_0" index="0" speed="13.88" length="17.92" shape="419.27,68.38 423.32,70.51 426.73,73.27 429.49,76.68 431.62,80.73"/>
    </edge>
    <edge id=":F8_3" function="internal">
        <lane id=":F8_3_0" index="0" speed="7.49" length="5.89" shape="419.27,68.38 423.30,70.75 423.94,71.78"/>
    </edge>
    <edge id=":F8_6" function="internal">
        <lane id=":F8_6_0" index="0" speed="7.49" length="10.09" shape="423.94,71.78 425.04,73.57 424.51,76.84 421.70,80.57"/>
    </edge>
    <edge id=":F8_4" function="internal">
        <lane id=":F8_4_0" index="0" speed="5.82" length="9.13" shape="419.43,78.30 421.04,76.17 421.35,74.30 420.35,72.69 418.05,71.33"/>
    </edge>
    <edge id=":F8_5" function="internal">
        <lane id=":F8_5_0" index="0" speed="7.49" length="15.97" shape="419.43,78.30 423.16,75.49 426.43,74.96 429.25,76.70 431.62,80.73"/>
    </edge>

    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="28.65" shape="299.64,255.06 288.68,281.53"/>
    </edge>
    <edge id="B1B8" from="B1" to="B8" priority="-1">
        <lane id="B1B8_0" index="0" speed="13.89" length="28.65" shape="296.68,246.17 285.72,219.70"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="36.40" shape="304.81,248.40 341.21,248.40"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="28.65" shape="285.72,280.30 296.68,253.83"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="28.65" shape="281.53,288.68 255.06,299.64"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="36.39" shape="289.89,287.63 315.63,313.36"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="28.65" shape="253.83,296.68 280.30,285.72"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="28.65" shape="244.94,299.64 218.47,288.68"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="36.40" shape="251.60,304.81 251.60,341.21"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="28.65" shape="219.70,285.72 246.17,296.68"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.89" length="28.65" shape="211.32,281.53 200.36,255.06"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="36.39" shape="212.37,289.89 186.64,315.63"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="13.89" length="28.65" shape="203.32,253.83 214.28,280.30"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" speed="13.89" length="28.65" shape="200.36,244.94 211.32,218.47"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="13.89" length="36.40" shape="195.19,251.60 158.79,251.60"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" speed="13.89" length="28.65" shape="214.28,219.70 203.32,246.17"/>
    </edge>
    <edge id="B6B7" from="B6" to="B7" priority="-1">
        <lane id="B6B7_0" index="0" speed="13.89" length="28.65" shape="218.47,211.32 244.94,200.36"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" speed="13.89" length="36.39" shape="210.11,212.37 184.37,186.64"/>
    </edge>
    <edge id="B7B6" from="B7" to="B6" priority="-1">
        <lane id="B7B6_0" index="0" speed="13.89" length="28.65" shape="246.17,203.32 219.70,214.28"/>
    </edge>
    <edge id="B7B8" from="B7" to="B8" priority="-1">
        <lane id="B7B8_0" index="0" speed="13.89" length="28.65" shape="255.06,200.36 281.53,211.32"/>
    </edge>
    <edge id="B7C7" from="B7" to="C7" priority="-1">
        <lane id="B7C7_0" index="0" speed="13.89" length="36.40" shape="248.40,195.19 248.40,158.79"/>
    </edge>
    <edge id="B8B1" from="B8" to="B1" priority="-1">
        <lane id="B8B1_0" index="0" speed="13.89" length="28.65" shape="288.68,218.47 299.64,244.94"/>
    </edge>
    <edge id="B8B7" from="B8" to="B7" priority="-1">
        <lane id="B8B7_0" index="0" speed="13.89" length="28.65" shape="280.30,214.28 253.83,203.32"/>
    </edge>
    <edge id="B8C8" from="B8" to="C8" priority="-1">
        <lane id="B8C8_0" index="0" speed="13.89" length="36.39" shape="287.63,210.11 313.36,184.37"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="36.40" shape="341.21,251.60 304.81,251.60"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="58.96" shape="348.11,258.73 325.55,313.20"/>
    </edge>
    <edge id="C1C8" from="C1" to="C8" priority="-1">
        <lane id="C1C8_0" index="0" speed="13.89" length="58.96" shape="345.16,242.49 322.60,188.02"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="35.07" shape="356.14,248.40 391.21,248.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="36.39" shape="313.36,315.63 287.63,289.89"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="58.96" shape="322.60,311.98 345.16,257.51"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="58.96" shape="313.20,325.55 258.73,348.11"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="35.08" shape="326.18,323.92 350.99,348.72"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="36.40" shape="248.40,341.21 248.40,304.81"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="58.96" shape="257.51,345.16 311.98,322.60"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="58.96" shape="241.27,348.11 186.80,325.55"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="35.07" shape="251.60,356.14 251.60,391.21"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="36.39" shape="184.37,313.36 210.11,287.63"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="58.96" shape="188.02,322.60 242.49,345.16"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="13.89" length="58.96" shape="174.45,313.20 151.89,258.73"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="35.08" shape="176.08,326.18 151.28,350.99"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.89" length="36.40" shape="158.79,248.40 195.19,248.40"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.89" length="58.96" shape="154.84,257.51 177.40,311.98"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="-1">
        <lane id="C5C6_0" index="0" speed="13.89" length="58.96" shape="151.89,241.27 174.45,186.80"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" speed="13.89" length="35.07" shape="143.86,251.60 108.79,251.60"/>
    </edge>
    <edge id="C6B6" from="C6" to="B6" priority="-1">
        <lane id="C6B6_0" index="0" speed="13.89" length="36.39" shape="186.64,184.37 212.37,210.11"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="-1">
        <lane id="C6C5_0" index="0" speed="13.89" length="58.96" shape="177.40,188.02 154.84,242.49"/>
    </edge>
    <edge id="C6C7" from="C6" to="C7" priority="-1">
        <lane id="C6C7_0" index="0" speed="13.89" length="58.96" shape="186.80,174.45 241.27,151.89"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="-1">
        <lane id="C6D6_0" index="0" speed="13.89" length="35.08" shape="173.82,176.08 149.01,151.28"/>
    </edge>
    <edge id="C7B7" from="C7" to="B7" priority="-1">
        <lane id="C7B7_0" index="0" speed="13.89" length="36.40" shape="251.60,158.79 251.60,195.19"/>
    </edge>
    <edge id="C7C6" from="C7" to="C6" priority="-1">
        <lane id="C7C6_0" index="0" speed="13.89" length="58.96" shape="242.49,154.84 188.02,177.40"/>
    </edge>
    <edge id="C7C8" from="C7" to="C8" priority="-1">
        <lane id="C7C8_0" index="0" speed="13.89" length="58.96" shape="258.73,151.89 313.20,174.45"/>
    </edge>
    <edge id="C7D7" from="C7" to="D7" priority="-1">
        <lane id="C7D7_0" index="0" speed="13.89" length="35.07" shape="248.40,143.86 248.40,108.79"/>
    </edge>
    <edge id="C8B8" from="C8" to="B8" priority="-1">
        <lane id="C8B8_0" index="0" speed="13.89" length="36.39" shape="315.63,186.64 289.89,212.37"/>
    </edge>
    <edge id="C8C1" from="C8" to="C1" priority="-1">
        <lane id="C8C1_0" index="0" speed="13.89" length="58.96" shape="325.55,186.80 348.11,241.27"/>
    </edge>
    <edge id="C8C7" from="C8" to="C7" priority="-1">
        <lane id="C8C7_0" index="0" speed="13.89" length="58.96" shape="311.98,177.40 257.51,154.84"/>
    </edge>
    <edge id="C8D8" from="C8" to="D8" priority="-1">
        <lane id="C8D8_0" index="0" speed="13.89" length="35.08" shape="323.92,173.82 348.72,149.01"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="35.07" shape="391.21,251.60 356.14,251.60"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="97.23" shape="398.12,258.73 360.91,348.56"/>
    </edge>
    <edge id="D1D8" from="D1" to="D8" priority="-1">
        <lane id="D1D8_0" index="0" speed="13.89" length="97.23" shape="395.16,242.49 357.95,152.66"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="35.07" shape="406.14,248.40 441.21,248.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="35.08" shape="348.72,350.99 323.92,326.18"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="97.23" shape="357.95,347.34 395.16,257.51"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="97.23" shape="348.56,360.91 258.73,398.12"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="35.07" shape="361.54,359.28 386.34,384.07"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="35.07" shape="248.40,391.21 248.40,356.14"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="97.23" shape="257.51,395.16 347.34,357.95"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="97.23" shape="241.27,398.12 151.44,360.91"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" speed="13.89" length="35.07" shape="251.60,406.14 251.60,441.21"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="35.08" shape="149.01,348.72 173.82,323.92"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="97.23" shape="152.66,357.95 242.49,395.16"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" speed="13.89" length="97.23" shape="139.09,348.56 101.88,258.73"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="13.89" length="35.07" shape="140.72,361.54 115.93,386.34"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="13.89" length="35.07" shape="108.79,248.40 143.86,248.40"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" speed="13.89" length="97.23" shape="104.84,257.51 142.05,347.34"/>
    </edge>
    <edge id="D5D6" from="D5" to="D6" priority="-1">
        <lane id="D5D6_0" index="0" speed="13.89" length="97.23" shape="101.88,241.27 139.09,151.44"/>
    </edge>
    <edge id="D5E5" from="D5" to="E5" priority="-1">
        <lane id="D5E5_0" index="0" speed="13.89" length="35.07" shape="93.86,251.60 58.79,251.60"/>
    </edge>
    <edge id="D6C6" from="D6" to="C6" priority="-1">
        <lane id="D6C6_0" index="0" speed="13.89" length="35.08" shape="151.28,149.01 176.08,173.82"/>
    </edge>
    <edge id="D6D5" from="D6" to="D5" priority="-1">
        <lane id="D6D5_0" index="0" speed="13.89" length="97.23" shape="142.05,152.66 104.84,242.49"/>
    </edge>
    <edge id="D6D7" from="D6" to="D7" priority="-1">
        <lane id="D6D7_0" index="0" speed="13.89" length="97.23" shape="151.44,139.09 241.27,101.88"/>
    </edge>
    <edge id="D6E6" from="D6" to="E6" priority="-1">
        <lane id="D6E6_0" index="0" speed="13.89" length="35.07" shape="138.46,140.72 113.66,115.93"/>
    </edge>
    <edge id="D7C7" from="D7" to="C7" priority="-1">
        <lane id="D7C7_0" index="0" speed="13.89" length="35.07" shape="251.60,108.79 251.60,143.86"/>
    </edge>
    <edge id="D7D6" from="D7" to="D6" priority="-1">
        <lane id="D7D6_0" index="0" speed="13.89" length="97.23" shape="242.49,104.84 152.66,142.05"/>
    </edge>
    <edge id="D7D8" from="D7" to="D8" priority="-1">
        <lane id="D7D8_0" index="0" speed="13.89" length="97.23" shape="258.73,101.88 348.56,139.09"/>
    </edge>
    <edge id="D7E7" from="D7" to="E7" priority="-1">
        <lane id="D7E7_0" index="0" speed="13.89" length="35.07" shape="248.40,93.86 248.40,58.79"/>
    </edge>
    <edge id="D8C8" from="D8" to="C8" priority="-1">
        <lane id="D8C8_0" index="0" speed="13.89" length="35.08" shape="350.99,151.28 326.18,176.08"/>
    </edge>
    <edge id="D8D1" from="D8" to="D1" priority="-1">
        <lane id="D8D1_0" index="0" speed="13.89" length="97.23" shape="360.91,151.44 398.12,241.27"/>
    </edge>
    <edge id="D8D7" from="D8" to="D7" priority="-1">
        <lane id="D8D7_0" index="0" speed="13.89" length="97.23" shape="347.34,142.05 257.51,104.84"/>
    </edge>
    <edge id="D8E8" from="D8" to="E8" priority="-1">
        <lane id="D8E8_0" index="0" speed="13.89" length="35.07" shape="359.28,138.46 384.07,113.66"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="35.07" shape="441.21,251.60 406.14,251.60"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="135.49" shape="448.11,258.73 396.26,383.91"/>
    </edge>
    <edge id="E1E8" from="E1" to="E8" priority="-1">
        <lane id="E1E8_0" index="0" speed="13.89" length="135.49" shape="445.16,242.49 393.31,117.31"/>
    </edge>
    <edge id="E1F1" from="E1" to="F1" priority="-1">
        <lane id="E1F1_0" index="0" speed="13.89" length="35.07" shape="456.14,248.40 491.21,248.40"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="13.89" length="35.07" shape="384.07,386.34 359.28,361.54"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="135.49" shape="393.31,382.69 445.16,257.51"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="13.89" length="135.49" shape="383.91,396.26 258.73,448.11"/>
    </edge>
    <edge id="E2F2" from="E2" to="F2" priority="-1">
        <lane id="E2F2_0" index="0" speed="13.89" length="35.08" shape="396.89,394.63 421.70,419.43"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="13.89" length="35.07" shape="248.40,441.21 248.40,406.14"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="13.89" length="135.49" shape="257.51,445.16 382.69,393.31"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="13.89" length="135.49" shape="241.27,448.11 116.09,396.26"/>
    </edge>
    <edge id="E3F3" from="E3" to="F3" priority="-1">
        <lane id="E3F3_0" index="0" speed="13.89" length="35.07" shape="251.60,456.14 251.60,491.21"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" speed="13.89" length="35.07" shape="113.66,384.07 138.46,359.28"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" speed="13.89" length="135.49" shape="117.31,393.31 242.49,445.16"/>
    </edge>
    <edge id="E4E5" from="E4" to="E5" priority="-1">
        <lane id="E4E5_0" index="0" speed="13.89" length="135.49" shape="103.74,383.91 51.89,258.73"/>
    </edge>
    <edge id="E4F4" from="E4" to="F4" priority="-1">
        <lane id="E4F4_0" index="0" speed="13.89" length="35.08" shape="105.37,396.89 80.57,421.70"/>
    </edge>
    <edge id="E5D5" from="E5" to="D5" priority="-1">
        <lane id="E5D5_0" index="0" speed="13.89" length="35.07" shape="58.79,248.40 93.86,248.40"/>
    </edge>
    <edge id="E5E4" from="E5" to="E4" priority="-1">
        <lane id="E5E4_0" index="0" speed="13.89" length="135.49" shape="54.84,257.51 106.69,382.69"/>
    </edge>
    <edge id="E5E6" from="E5" to="E6" priority="-1">
        <lane id="E5E6_0" index="0" speed="13.89" length="135.49" shape="51.89,241.27 103.74,116.09"/>
    </edge>
    <edge id="E5F5" from="E5" to="F5" priority="-1">
        <lane id="E5F5_0" index="0" speed="13.89" length="35.07" shape="43.86,251.60 8.79,251.60"/>
    </edge>
    <edge id="E6D6" from="E6" to="D6" priority="-1">
        <lane id="E6D6_0" index="0" speed="13.89" length="35.07" shape="115.93,113.66 140.72,138.46"/>
    </edge>
    <edge id="E6E5" from="E6" to="E5" priority="-1">
        <lane id="E6E5_0" index="0" speed="13.89" length="135.49" shape="106.69,117.31 54.84,242.49"/>
    </edge>
    <edge id="E6E7" from="E6" to="E7" priority="-1">
        <lane id="E6E7_0" index="0" speed="13.89" length="135.49" shape="116.09,103.74 241.27,51.89"/>
    </edge>
    <edge id="E6F6" from="E6" to="F6" priority="-1">
        <lane id="E6F6_0" index="0" speed="13.89" length="35.08" shape="103.11,105.37 78.30,80.57"/>
    </edge>
    <edge id="E7D7" from="E7" to="D7" priority="-1">
        <lane id="E7D7_0" index="0" speed="13.89" length="35.07" shape="251.60,58.79 251.60,93.86"/>
    </edge>
    <edge id="E7E6" from="E7" to="E6" priority="-1">
        <lane id="E7E6_0" index="0" speed="13.89" length="135.49" shape="242.49,54.84 117.31,106.69"/>
    </edge>
    <edge id="E7E8" from="E7" to="E8" priority="-1">
        <lane id="E7E8_0" index="0" speed="13.89" length="135.49" shape="258.73,51.89 383.91,103.74"/>
    </edge>
    <edge id="E7F7" from="E7" to="F7" priority="-1">
        <lane id="E7F7_0" index="0" speed="13.89" length="35.07" shape="248.40,43.86 248.40,8.79"/>
    </edge>
    <edge id="E8D8" from="E8" to="D8" priority="-1">
        <lane id="E8D8_0" index="0" speed="13.89" length="35.07" shape="386.34,115.93 361.54,140.72"/>
    </edge>
    <edge id="E8E1" from="E8" to="E1" priority="-1">
        <lane id="E8E1_0" index="0" speed="13.89" length="135.49" shape="396.26,116.09 448.11,241.27"/>
    </edge>
    <edge id="E8E7" from="E8" to="E7" priority="-1">
        <lane id="E8E7_0" index="0" speed="13.89" length="135.49" shape="382.69,106.69 257.51,54.84"/>
    </edge>
    <edge id="E8F8" from="E8" to="F8" priority="-1">
        <lane id="E8F8_0" index="0" speed="13.89" length="35.08" shape="394.63,103.11 419.43,78.30"/>
    </edge>
    <edge id="F1E1" from="F1" to="E1" priority="-1">
        <lane id="F1E1_0" index="0" speed="13.89" length="35.07" shape="491.21,251.60 456.14,251.60"/>
    </edge>
    <edge id="F1F2" from="F1" to="F2" priority="-1">
        <lane id="F1F2_0" index="0" speed="13.89" length="173.77" shape="498.11,258.73 431.62,419.27"/>
    </edge>
    <edge id="F1F8" from="F1" to="F8" priority="-1">
        <lane id="F1F8_0" index="0" speed="13.89" length="173.77" shape="495.16,242.49 428.67,81.95"/>
    </edge>
    <edge id="F2E2" from="F2" to="E2" priority="-1">
        <lane id="F2E2_0" index="0" speed="13.89" length="35.08" shape="419.43,421.70 394.63,396.89"/>
    </edge>
    <edge id="F2F1" from="F2" to="F1" priority="-1">
        <lane id="F2F1_0" index="0" speed="13.89" length="173.77" shape="428.67,418.05 495.16,257.51"/>
    </edge>
    <edge id="F2F3" from="F2" to="F3" priority="-1">
        <lane id="F2F3_0" index="0" speed="13.89" length="173.77" shape="419.27,431.62 258.73,498.11"/>
    </edge>
    <edge id="F3E3" from="F3" to="E3" priority="-1">
        <lane id="F3E3_0" index="0" speed="13.89" length="35.07" shape="248.40,491.21 248.40,456.14"/>
    </edge>
    <edge id="F3F2" from="F3" to="F2" priority="-1">
        <lane id="F3F2_0" index="0" speed="13.89" length="173.77" shape="257.51,495.16 418.05,428.67"/>
    </edge>
    <edge id="F3F4" from="F3" to="F4" priority="-1">
        <lane id="F3F4_0" index="0" speed="13.89" length="173.77" shape="241.27,498.11 80.73,431.62"/>
    </edge>
    <edge id="F4E4" from="F4" to="E4" priority="-1">
        <lane id="F4E4_0" index="0" speed="13.89" length="35.08" shape="78.30,419.43 103.11,394.63"/>
    </edge>
    <edge id="F4F3" from="F4" to="F3" priority="-1">
        <lane id="F4F3_0" index="0" speed="13.89" length="173.77" shape="81.95,428.67 242.49,495.16"/>
    </edge>
    <edge id="F4F5" from="F4" to="F5" priority="-1">
        <lane id="F4F5_0" index="0" speed="13.89" length="173.77" shape="68.38,419.27 1.89,258.73"/>
    </edge>
    <edge id="F5E5" from="F5" to="E5" priority="-1">
        <lane id="F5E5_0" index="0" speed="13.89" length="35.07" shape="8.79,248.40 43.86,248.40"/>
    </edge>
    <edge id="F5F4" from="F5" to="F4" priority="-1">
        <lane id="F5F4_0" index="0" speed="13.89" length="173.77" shape="4.84,257.51 71.33,418.05"/>
    </edge>
    <edge id="F5F6" from="F5" to="F6" priority="-1">
        <lane id="F5F6_0" index="0" speed="13.89" length="173.77" shape="1.89,241.27 68.38,80.73"/>
    </edge>
    <edge id="F6E6" from="F6" to="E6" priority="-1">
        <lane id="F6E6_0" index="0" speed="13.89" length="35.08" shape="80.57,78.30 105.37,103.11"/>
    </edge>
    <edge id="F6F5" from="F6" to="F5" priority="-1">
        <lane id="F6F5_0" index="0" speed="13.89" length="173.77" shape="71.33,81.95 4.84,242.49"/>
    </edge>
    <edge id="F6F7" from="F6" to="F7" priority="-1">
        <lane id="F6F7_0" index="0" speed="13.89" length="173.77" shape="80.73,68.38 241.27,1.89"/>
    </edge>
    <edge id="F7E7" from="F7" to="E7" priority="-1">
        <lane id="F7E7_0" index="0" speed="13.89" length="35.07" shape="251.60,8.79 251.60,43.86"/>
    </edge>
    <edge id="F7F6" from="F7" to="F6" priority="-1">
        <lane id="F7F6_0" index="0" speed="13.89" length="173.77" shape="242.49,4.84 81.95,71.33"/>
    </edge>
    <edge id="F7F8" from="F7" to="F8" priority="-1">
        <lane id="F7F8_0" index="0" speed="13.89" length="173.77" shape="258.73,1.89 419.27,68.38"/>
    </edge>
    <edge id="F8E8" from="F8" to="E8" priority="-1">
        <lane id="F8E8_0" index="0" speed="13.89" length="35.08" shape="421.70,80.57 396.89,105.37"/>
    </edge>
    <edge id="F8F1" from="F8" to="F1" priority="-1">
        <lane id="F8F1_0" index="0" speed="13.89" length="173.77" shape="431.62,80.73 498.11,241.27"/>
    </edge>
    <edge id="F8F7" from="F8" to="F7" priority="-1">
        <lane id="F8F7_0" index="0" speed="13.89" length="173.77" shape="418.05,71.33 257.51,4.84"/>
    </edge>

    <junction id="B1" type="priority" x="300.00" y="250.00" incLanes="C1B1_0 B8B1_0 B2B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_6_0" shape="304.81,253.20 304.81,246.80 303.21,246.53 302.55,246.18 301.98,245.70 301.50,245.08 301.12,244.33 295.20,246.78 296.02,249.11 296.13,250.00 296.02,250.89 295.72,251.92 295.20,253.22 301.12,255.67 301.98,254.30 302.55,253.82 303.21,253.47 303.97,253.27">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="B2" type="priority" x="285.36" y="285.36" incLanes="C2B2_0 B1B2_0 B3B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_6_0" shape="286.50,291.02 291.02,286.50 290.09,285.17 289.86,284.46 289.80,283.72 289.90,282.95 290.16,282.14 284.24,279.69 283.15,281.63 282.44,282.44 281.63,283.15 280.71,283.75 279.69,284.24 282.14,290.16 283.72,289.80 284.46,289.86 285.17,290.09 285.85,290.47">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="B3" type="priority" x="250.00" y="300.00" incLanes="C3B3_0 B2B3_0 B4B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_6_0" shape="246.80,304.81 253.20,304.81 253.47,303.21 253.82,302.55 254.30,301.98 254.92,301.50 255.67,301.12 253.22,295.20 250.89,296.02 250.00,296.13 249.11,296.02 248.08,295.72 246.78,295.20 244.33,301.12 245.70,301.98 246.18,302.55 246.53,303.21 246.73,303.97">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="B4" type="priority" x="214.64" y="285.36" incLanes="B3B4_0 B5B4_0 C4B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_2_0 :B4_6_0 :B4_4_0 :B4_5_0" shape="217.86,290.16 220.31,284.24 218.37,283.15 217.56,282.44 216.85,281.63 216.25,280.71 215.76,279.69 209.84,282.14 210.20,283.72 210.14,284.46 209.91,285.17 209.53,285.85 208.98,286.50 213.50,291.02 214.83,290.09 215.54,289.86 216.28,289.80 217.05,289.90">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="B5" type="priority" x="200.00" y="250.00" incLanes="B4B5_0 B6B5_0 C5B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_2_0 :B5_6_0 :B5_4_0 :B5_5_0" shape="198.88,255.67 204.80,253.22 203.98,250.89 203.87,250.00 203.98,249.11 204.28,248.08 204.80,246.78 198.88,244.33 198.02,245.70 197.45,246.18 196.79,246.53 196.03,246.73 195.19,246.80 195.19,253.20 196.79,253.47 197.45,253.82 198.02,254.30 198.50,254.92">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="B6" type="priority" x="214.64" y="214.64" incLanes="B7B6_0 C6B6_0 B5B6_0" intLanes=":B6_0_0 :B6_6_0 :B6_2_0 :B6_3_0 :B6_4_0 :B6_5_0" shape="220.31,215.76 217.86,209.84 216.28,210.20 215.54,210.14 214.83,209.91 214.15,209.53 213.50,208.98 208.98,213.50 209.91,214.83 210.14,215.54 210.20,216.28 210.10,217.05 209.84,217.86 215.76,220.31 216.85,218.37 217.56,217.56 218.37,216.85 219.29,216.25">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B7" type="priority" x="250.00" y="200.00" incLanes="B8B7_0 C7B7_0 B6B7_0" intLanes=":B7_0_0 :B7_6_0 :B7_2_0 :B7_3_0 :B7_4_0 :B7_5_0" shape="253.22,204.80 255.67,198.88 254.30,198.02 253.82,197.45 253.47,196.79 253.27,196.03 253.20,195.19 246.80,195.19 246.53,196.79 246.18,197.45 245.70,198.02 245.08,198.50 244.33,198.88 246.78,204.80 249.11,203.98 250.00,203.87 250.89,203.98 251.92,204.28">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B8" type="priority" x="285.36" y="214.64" incLanes="B1B8_0 C8B8_0 B7B8_0" intLanes=":B8_0_0 :B8_6_0 :B8_2_0 :B8_3_0 :B8_4_0 :B8_5_0" shape="284.24,220.31 290.16,217.86 289.80,216.28 289.86,215.54 290.09,214.83 290.47,214.15 291.02,213.50 286.50,208.98 285.17,209.91 284.46,210.14 283.72,210.20 282.95,210.10 282.14,209.84 279.69,215.76 281.63,216.85 282.44,217.56 283.15,218.37 283.75,219.29">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="C1" type="priority" x="350.00" y="250.00" incLanes="D1C1_0 C8C1_0 B1C1_0 C2C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_12_0 :C1_3_0 :C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_13_0 :C1_9_0 :C1_10_0 :C1_11_0" shape="356.14,253.20 356.14,246.80 353.63,246.12 352.50,245.26 351.45,244.07 350.48,242.53 349.59,240.66 343.68,243.10 344.09,245.16 343.83,245.88 343.26,246.39 342.39,246.70 341.21,246.80 341.21,253.20 343.26,253.61 343.83,254.12 344.09,254.84 344.04,255.77 343.68,256.90 349.59,259.34 350.48,257.47 351.45,255.93 352.50,254.74 353.63,253.88 354.85,253.37">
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
    <junction id="C2" type="priority" x="320.71" y="320.71" incLanes="D2C2_0 C1C2_0 B2C2_0 C3C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_12_0 :C2_3_0 :C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_13_0 :C2_9_0 :C2_10_0 :C2_11_0" shape="322.79,327.31 327.31,322.79 326.02,320.53 325.83,319.13 325.93,317.54 326.33,315.77 327.03,313.81 321.12,311.37 319.95,313.10 319.26,313.43 318.50,313.39 317.66,312.99 316.76,312.23 312.23,316.76 313.39,318.50 313.43,319.26 313.10,319.95 312.42,320.57 311.37,321.12 313.81,327.03 315.77,326.33 317.54,325.93 319.13,325.83 320.53,326.02 321.75,326.52">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="250.00" y="350.00" incLanes="D3C3_0 C2C3_0 B3C3_0 C4C3_0" intLanes=":C3_0_0 :C3_1_0 :C3_12_0 :C3_3_0 :C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_13_0 :C3_9_0 :C3_10_0 :C3_11_0" shape="246.80,356.14 253.20,356.14 253.88,353.63 254.74,352.50 255.93,351.45 257.47,350.48 259.34,349.59 256.90,343.68 254.84,344.09 254.12,343.83 253.61,343.26 253.30,342.39 253.20,341.21 246.80,341.21 246.39,343.26 245.88,343.83 245.16,344.09 244.23,344.04 243.10,343.68 240.66,349.59 242.53,350.48 244.07,351.45 245.26,352.50 246.12,353.63 246.63,354.85">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C4" type="priority" x="179.29" y="320.71" incLanes="C3C4_0 B4C4_0 C5C4_0 D4C4_0" intLanes=":C4_0_0 :C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_12_0 :C4_6_0 :C4_7_0 :C4_8_0 :C4_9_0 :C4_10_0 :C4_13_0" shape="186.19,327.03 188.63,321.12 186.90,319.95 186.57,319.26 186.61,318.50 187.01,317.66 187.77,316.76 183.24,312.23 181.50,313.39 180.74,313.43 180.05,313.10 179.43,312.42 178.88,311.37 172.97,313.81 173.67,315.77 174.07,317.54 174.17,319.13 173.98,320.53 173.48,321.75 172.69,322.79 177.21,327.31 179.47,326.02 180.87,325.83 182.46,325.93 184.23,326.33">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C5" type="priority" x="150.00" y="250.00" incLanes="C4C5_0 B5C5_0 C6C5_0 D5C5_0" intLanes=":C5_0_0 :C5_1_0 :C5_2_0 :C5_3_0 :C5_4_0 :C5_12_0 :C5_6_0 :C5_7_0 :C5_8_0 :C5_9_0 :C5_10_0 :C5_13_0" shape="150.41,259.34 156.32,256.90 155.91,254.84 156.17,254.12 156.74,253.61 157.61,253.30 158.79,253.20 158.79,246.80 156.74,246.39 156.17,245.88 155.91,245.16 155.96,244.23 156.32,243.10 150.41,240.66 149.52,242.53 148.55,244.07 147.50,245.26 146.37,246.12 145.15,246.63 143.86,246.80 143.86,253.20 146.37,253.88 147.50,254.74 148.55,255.93 149.52,257.47">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C6" type="priority" x="179.29" y="179.29" incLanes="B6C6_0 C7C6_0 D6C6_0 C5C6_0" intLanes=":C6_0_0 :C6_1_0 :C6_12_0 :C6_3_0 :C6_4_0 :C6_5_0 :C6_6_0 :C6_7_0 :C6_13_0 :C6_9_0 :C6_10_0 :C6_11_0" shape="183.24,187.77 187.77,183.24 186.61,181.50 186.57,180.74 186.90,180.05 187.58,179.43 188.63,178.88 186.19,172.97 184.23,173.67 182.46,174.07 180.87,174.17 179.47,173.98 178.25,173.48 177.21,172.69 172.69,177.21 173.98,179.47 174.17,180.87 174.07,182.46 173.67,184.23 172.97,186.19 178.88,188.63 180.05,186.90 180.74,186.57 181.50,186.61 182.34,187.01">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C7" type="priority" x="250.00" y="150.00" incLanes="B7C7_0 C8C7_0 D7C7_0 C6C7_0" intLanes=":C7_0_0 :C7_1_0 :C7_12_0 :C7_3_0 :C7_4_0 :C7_5_0 :C7_6_0 :C7_7_0 :C7_13_0 :C7_9_0 :C7_10_0 :C7_11_0" shape="246.80,158.79 253.20,158.79 253.61,156.74 254.12,156.17 254.84,155.91 255.77,155.96 256.90,156.32 259.34,150.41 257.47,149.52 255.93,148.55 254.74,147.50 253.88,146.37 253.37,145.15 253.20,143.86 246.80,143.86 246.12,146.37 245.26,147.50 244.07,148.55 242.53,149.52 240.66,150.41 243.10,156.32 245.16,155.91 245.88,156.17 246.39,156.74 246.70,157.61">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C8" type="priority" x="320.71" y="179.29" incLanes="C1C8_0 D8C8_0 C7C8_0 B8C8_0" intLanes=":C8_0_0 :C8_1_0 :C8_2_0 :C8_3_0 :C8_4_0 :C8_12_0 :C8_6_0 :C8_7_0 :C8_8_0 :C8_9_0 :C8_10_0 :C8_13_0" shape="321.12,188.63 327.03,186.19 326.33,184.23 325.93,182.46 325.83,180.87 326.02,179.47 326.52,178.25 327.31,177.21 322.79,172.69 320.53,173.98 319.13,174.17 317.54,174.07 315.77,173.67 313.81,172.97 311.37,178.88 313.10,180.05 313.43,180.74 313.39,181.50 312.99,182.34 312.23,183.24 316.76,187.77 318.50,186.61 319.26,186.57 319.95,186.90 320.57,187.58">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D1" type="priority" x="400.00" y="250.00" incLanes="E1D1_0 D8D1_0 C1D1_0 D2D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_12_0 :D1_3_0 :D1_4_0 :D1_5_0 :D1_6_0 :D1_7_0 :D1_13_0 :D1_9_0 :D1_10_0 :D1_11_0" shape="406.14,253.20 406.14,246.80 403.63,246.12 402.50,245.26 401.45,244.07 400.48,242.53 399.59,240.66 393.68,243.10 394.09,245.16 393.83,245.88 393.26,246.39 392.39,246.70 391.21,246.80 391.21,253.20 393.26,253.61 393.83,254.12 394.09,254.84 394.04,255.77 393.68,256.90 399.59,259.34 400.48,257.47 401.45,255.93 402.50,254.74 403.63,253.88 404.85,253.37">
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
    <junction id="D2" type="priority" x="356.07" y="356.07" incLanes="E2D2_0 D1D2_0 C2D2_0 D3D2_0" intLanes=":D2_0_0 :D2_1_0 :D2_12_0 :D2_3_0 :D2_4_0 :D2_5_0 :D2_6_0 :D2_7_0 :D2_13_0 :D2_9_0 :D2_10_0 :D2_11_0" shape="358.15,362.67 362.67,358.15 361.38,355.89 361.19,354.49 361.29,352.90 361.69,351.13 362.39,349.17 356.48,346.73 355.31,348.46 354.62,348.79 353.86,348.75 353.02,348.35 352.12,347.59 347.59,352.12 348.75,353.86 348.79,354.62 348.46,355.31 347.78,355.93 346.73,356.48 349.17,362.39 351.13,361.69 352.90,361.29 354.49,361.19 355.89,361.38 357.11,361.88">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="D3" type="priority" x="250.00" y="400.00" incLanes="E3D3_0 D2D3_0 C3D3_0 D4D3_0" intLanes=":D3_0_0 :D3_1_0 :D3_12_0 :D3_3_0 :D3_4_0 :D3_5_0 :D3_6_0 :D3_7_0 :D3_13_0 :D3_9_0 :D3_10_0 :D3_11_0" shape="246.80,406.14 253.20,406.14 253.88,403.63 254.74,402.50 255.93,401.45 257.47,400.48 259.34,399.59 256.90,393.68 254.84,394.09 254.12,393.83 253.61,393.26 253.30,392.39 253.20,391.21 246.80,391.21 246.39,393.26 245.88,393.83 245.16,394.09 244.23,394.04 243.10,393.68 240.66,399.59 242.53,400.48 244.07,401.45 245.26,402.50 246.12,403.63 246.63,404.85">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="D4" type="priority" x="143.93" y="356.07" incLanes="D3D4_0 C4D4_0 D5D4_0 E4D4_0" intLanes=":D4_0_0 :D4_1_0 :D4_2_0 :D4_3_0 :D4_4_0 :D4_12_0 :D4_6_0 :D4_7_0 :D4_8_0 :D4_9_0 :D4_10_0 :D4_13_0" shape="150.83,362.39 153.27,356.48 151.54,355.31 151.21,354.62 151.25,353.86 151.65,353.02 152.41,352.12 147.88,347.59 146.14,348.75 145.38,348.79 144.69,348.46 144.07,347.78 143.52,346.73 137.61,349.17 138.31,351.13 138.71,352.90 138.81,354.49 138.62,355.89 138.12,357.11 137.33,358.15 141.85,362.67 144.11,361.38 145.51,361.19 147.10,361.29 148.87,361.69">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D5" type="priority" x="100.00" y="250.00" incLanes="D4D5_0 C5D5_0 D6D5_0 E5D5_0" intLanes=":D5_0_0 :D5_1_0 :D5_2_0 :D5_3_0 :D5_4_0 :D5_12_0 :D5_6_0 :D5_7_0 :D5_8_0 :D5_9_0 :D5_10_0 :D5_13_0" shape="100.41,259.34 106.32,256.90 105.91,254.84 106.17,254.12 106.74,253.61 107.61,253.30 108.79,253.20 108.79,246.80 106.74,246.39 106.17,245.88 105.91,245.16 105.96,244.23 106.32,243.10 100.41,240.66 99.52,242.53 98.55,244.07 97.50,245.26 96.37,246.12 95.15,246.63 93.86,246.80 93.86,253.20 96.37,253.88 97.50,254.74 98.55,255.93 99.52,257.47">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D6" type="priority" x="143.93" y="143.93" incLanes="C6D6_0 D7D6_0 E6D6_0 D5D6_0" intLanes=":D6_0_0 :D6_1_0 :D6_12_0 :D6_3_0 :D6_4_0 :D6_5_0 :D6_6_0 :D6_7_0 :D6_13_0 :D6_9_0 :D6_10_0 :D6_11_0" shape="147.88,152.41 152.41,147.88 151.25,146.14 151.21,145.38 151.54,144.69 152.22,144.07 153.27,143.52 150.83,137.61 148.87,138.31 147.10,138.71 145.51,138.81 144.11,138.62 142.89,138.12 141.85,137.33 137.33,141.85 138.62,144.11 138.81,145.51 138.71,147.10 138.31,148.87 137.61,150.83 143.52,153.27 144.69,151.54 145.38,151.21 146.14,151.25 146.98,151.65">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="D7" type="priority" x="250.00" y="100.00" incLanes="C7D7_0 D8D7_0 E7D7_0 D6D7_0" intLanes=":D7_0_0 :D7_1_0 :D7_12_0 :D7_3_0 :D7_4_0 :D7_5_0 :D7_6_0 :D7_7_0 :D7_13_0 :D7_9_0 :D7_10_0 :D7_11_0" shape="246.80,108.79 253.20,108.79 253.61,106.74 254.12,106.17 254.84,105.91 255.77,105.96 256.90,106.32 259.34,100.41 257.47,99.52 255.93,98.55 254.74,97.50 253.88,96.37 253.37,95.15 253.20,93.86 246.80,93.86 246.12,96.37 245.26,97.50 244.07,98.55 242.53,99.52 240.66,100.41 243.10,106.32 245.16,105.91 245.88,106.17 246.39,106.74 246.70,107.61">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="D8" type="priority" x="356.07" y="143.93" incLanes="D1D8_0 E8D8_0 D7D8_0 C8D8_0" intLanes=":D8_0_0 :D8_1_0 :D8_2_0 :D8_3_0 :D8_4_0 :D8_12_0 :D8_6_0 :D8_7_0 :D8_8_0 :D8_9_0 :D8_10_0 :D8_13_0" shape="356.48,153.27 362.39,150.83 361.69,148.87 361.29,147.10 361.19,145.51 361.38,144.11 361.88,142.89 362.67,141.85 358.15,137.33 355.89,138.62 354.49,138.81 352.90,138.71 351.13,138.31 349.17,137.61 346.73,143.52 348.46,144.69 348.79,145.38 348.75,146.14 348.35,146.98 347.59,147.88 352.12,152.41 353.86,151.25 354.62,151.21 355.31,151.54 355.93,152.22">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E1" type="priority" x="450.00" y="250.00" incLanes="F1E1_0 E8E1_0 D1E1_0 E2E1_0" intLanes=":E1_0_0 :E1_1_0 :E1_12_0 :E1_3_0 :E1_4_0 :E1_5_0 :E1_6_0 :E1_7_0 :E1_13_0 :E1_9_0 :E1_10_0 :E1_11_0" shape="456.14,253.20 456.14,246.80 453.63,246.12 452.50,245.26 451.45,244.07 450.48,242.53 449.59,240.66 443.68,243.10 444.09,245.16 443.83,245.88 443.26,246.39 442.39,246.70 441.21,246.80 441.21,253.20 443.26,253.61 443.83,254.12 444.09,254.84 444.04,255.77 443.68,256.90 449.59,259.34 450.48,257.47 451.45,255.93 452.50,254.74 453.63,253.88 454.85,253.37">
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
    <junction id="E2" type="priority" x="391.42" y="391.42" incLanes="F2E2_0 E1E2_0 D2E2_0 E3E2_0" intLanes=":E2_0_0 :E2_1_0 :E2_12_0 :E2_3_0 :E2_4_0 :E2_5_0 :E2_6_0 :E2_7_0 :E2_13_0 :E2_9_0 :E2_10_0 :E2_11_0" shape="393.50,398.02 398.02,393.50 396.73,391.24 396.54,389.84 396.64,388.25 397.04,386.48 397.74,384.52 391.83,382.08 390.66,383.81 389.97,384.14 389.21,384.10 388.37,383.70 387.47,382.94 382.94,387.47 384.10,389.21 384.14,389.97 383.81,390.66 383.13,391.28 382.08,391.83 384.52,397.74 386.48,397.04 388.25,396.64 389.84,396.54 391.24,396.73 392.46,397.23">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="E3" type="priority" x="250.00" y="450.00" incLanes="F3E3_0 E2E3_0 D3E3_0 E4E3_0" intLanes=":E3_0_0 :E3_1_0 :E3_12_0 :E3_3_0 :E3_4_0 :E3_5_0 :E3_6_0 :E3_7_0 :E3_13_0 :E3_9_0 :E3_10_0 :E3_11_0" shape="246.80,456.14 253.20,456.14 253.88,453.63 254.74,452.50 255.93,451.45 257.47,450.48 259.34,449.59 256.90,443.68 254.84,444.09 254.12,443.83 253.61,443.26 253.30,442.39 253.20,441.21 246.80,441.21 246.39,443.26 245.88,443.83 245.16,444.09 244.23,444.04 243.10,443.68 240.66,449.59 242.53,450.48 244.07,451.45 245.26,452.50 246.12,453.63 246.63,454.85">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="E4" type="priority" x="108.58" y="391.42" incLanes="E3E4_0 D4E4_0 E5E4_0 F4E4_0" intLanes=":E4_0_0 :E4_1_0 :E4_2_0 :E4_3_0 :E4_4_0 :E4_12_0 :E4_6_0 :E4_7_0 :E4_8_0 :E4_9_0 :E4_10_0 :E4_13_0" shape="115.48,397.74 117.92,391.83 116.19,390.66 115.86,389.97 115.90,389.21 116.30,388.37 117.06,387.47 112.53,382.94 110.79,384.10 110.03,384.14 109.34,383.81 108.72,383.13 108.17,382.08 102.26,384.52 102.96,386.48 103.36,388.25 103.46,389.84 103.27,391.24 102.77,392.46 101.98,393.50 106.50,398.02 108.76,396.73 110.16,396.54 111.75,396.64 113.52,397.04">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E5" type="priority" x="50.00" y="250.00" incLanes="E4E5_0 D5E5_0 E6E5_0 F5E5_0" intLanes=":E5_0_0 :E5_1_0 :E5_2_0 :E5_3_0 :E5_4_0 :E5_12_0 :E5_6_0 :E5_7_0 :E5_8_0 :E5_9_0 :E5_10_0 :E5_13_0" shape="50.41,259.34 56.32,256.90 55.91,254.84 56.17,254.12 56.74,253.61 57.61,253.30 58.79,253.20 58.79,246.80 56.74,246.39 56.17,245.88 55.91,245.16 55.96,244.23 56.32,243.10 50.41,240.66 49.52,242.53 48.55,244.07 47.50,245.26 46.37,246.12 45.15,246.63 43.86,246.80 43.86,253.20 46.37,253.88 47.50,254.74 48.55,255.93 49.52,257.47">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E6" type="priority" x="108.58" y="108.58" incLanes="D6E6_0 E7E6_0 F6E6_0 E5E6_0" intLanes=":E6_0_0 :E6_1_0 :E6_12_0 :E6_3_0 :E6_4_0 :E6_5_0 :E6_6_0 :E6_7_0 :E6_13_0 :E6_9_0 :E6_10_0 :E6_11_0" shape="112.53,117.06 117.06,112.53 115.90,110.79 115.86,110.03 116.19,109.34 116.87,108.72 117.92,108.17 115.48,102.26 113.52,102.96 111.75,103.36 110.16,103.46 108.76,103.27 107.54,102.77 106.50,101.98 101.98,106.50 103.27,108.76 103.46,110.16 103.36,111.75 102.96,113.52 102.26,115.48 108.17,117.92 109.34,116.19 110.03,115.86 110.79,115.90 111.63,116.30">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="E7" type="priority" x="250.00" y="50.00" incLanes="D7E7_0 E8E7_0 F7E7_0 E6E7_0" intLanes=":E7_0_0 :E7_1_0 :E7_12_0 :E7_3_0 :E7_4_0 :E7_5_0 :E7_6_0 :E7_7_0 :E7_13_0 :E7_9_0 :E7_10_0 :E7_11_0" shape="246.80,58.79 253.20,58.79 253.61,56.74 254.12,56.17 254.84,55.91 255.77,55.96 256.90,56.32 259.34,50.41 257.47,49.52 255.93,48.55 254.74,47.50 253.88,46.37 253.37,45.15 253.20,43.86 246.80,43.86 246.12,46.37 245.26,47.50 244.07,48.55 242.53,49.52 240.66,50.41 243.10,56.32 245.16,55.91 245.88,56.17 246.39,56.74 246.70,57.61">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="E8" type="priority" x="391.42" y="108.58" incLanes="E1E8_0 F8E8_0 E7E8_0 D8E8_0" intLanes=":E8_0_0 :E8_1_0 :E8_2_0 :E8_3_0 :E8_4_0 :E8_12_0 :E8_6_0 :E8_7_0 :E8_8_0 :E8_9_0 :E8_10_0 :E8_13_0" shape="391.83,117.92 397.74,115.48 397.04,113.52 396.64,111.75 396.54,110.16 396.73,108.76 397.23,107.54 398.02,106.50 393.50,101.98 391.24,103.27 389.84,103.46 388.25,103.36 386.48,102.96 384.52,102.26 382.08,108.17 383.81,109.34 384.14,110.03 384.10,110.79 383.70,111.63 382.94,112.53 387.47,117.06 389.21,115.90 389.97,115.86 390.66,116.19 391.28,116.87">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="F1" type="priority" x="500.00" y="250.00" incLanes="F8F1_0 E1F1_0 F2F1_0" intLanes=":F1_0_0 :F1_6_0 :F1_2_0 :F1_3_0 :F1_4_0 :F1_5_0" shape="499.59,240.66 493.68,243.10 494.09,245.16 493.83,245.88 493.26,246.39 492.39,246.70 491.21,246.80 491.21,253.20 493.26,253.61 493.83,254.12 494.09,254.84 494.04,255.77 493.68,256.90 499.59,259.34 501.08,255.56 501.98,252.58 502.28,250.00 501.98,247.42 501.08,244.44">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="F2" type="priority" x="426.78" y="426.78" incLanes="F1F2_0 E2F2_0 F3F2_0" intLanes=":F2_0_0 :F2_6_0 :F2_2_0 :F2_3_0 :F2_4_0 :F2_5_0" shape="433.10,419.88 427.19,417.44 426.02,419.17 425.33,419.50 424.57,419.46 423.73,419.06 422.83,418.30 418.30,422.83 419.46,424.57 419.50,425.33 419.17,426.02 418.49,426.64 417.44,427.19 419.88,433.10 422.85,431.66 425.51,429.91 427.86,427.86 429.91,425.51 431.66,422.85">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="F3" type="priority" x="250.00" y="500.00" incLanes="F2F3_0 E3F3_0 F4F3_0" intLanes=":F3_0_0 :F3_6_0 :F3_2_0 :F3_3_0 :F3_4_0 :F3_5_0" shape="259.34,499.59 256.90,493.68 254.84,494.09 254.12,493.83 253.61,493.26 253.30,492.39 253.20,491.21 246.80,491.21 246.39,493.26 245.88,493.83 245.16,494.09 244.23,494.04 243.10,493.68 240.66,499.59 244.44,501.08 247.42,501.98 250.00,502.28 252.58,501.98 255.56,501.08">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="F4" type="priority" x="73.22" y="426.78" incLanes="F3F4_0 E4F4_0 F5F4_0" intLanes=":F4_0_0 :F4_6_0 :F4_2_0 :F4_3_0 :F4_4_0 :F4_5_0" shape="80.12,433.10 82.56,427.19 80.83,426.02 80.50,425.33 80.54,424.57 80.94,423.73 81.70,422.83 77.17,418.30 75.43,419.46 74.67,419.50 73.98,419.17 73.36,418.49 72.81,417.44 66.90,419.88 68.34,422.85 70.09,425.51 72.14,427.86 74.49,429.91 77.15,431.66">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="F5" type="priority" x="0.00" y="250.00" incLanes="F4F5_0 E5F5_0 F6F5_0" intLanes=":F5_0_0 :F5_6_0 :F5_2_0 :F5_3_0 :F5_4_0 :F5_5_0" shape="0.41,259.34 6.32,256.90 5.91,254.84 6.17,254.12 6.74,253.61 7.61,253.30 8.79,253.20 8.79,246.80 6.74,246.39 6.17,245.88 5.91,245.16 5.96,244.23 6.32,243.10 0.41,240.66 -1.08,244.44 -1.98,247.42 -2.28,250.00 -1.98,252.58 -1.08,255.56">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="F6" type="priority" x="73.22" y="73.22" incLanes="E6F6_0 F7F6_0 F5F6_0" intLanes=":F6_0_0 :F6_1_0 :F6_2_0 :F6_3_0 :F6_4_0 :F6_6_0" shape="77.17,81.70 81.70,77.17 80.54,75.43 80.50,74.67 80.83,73.98 81.51,73.36 82.56,72.81 80.12,66.90 77.15,68.34 74.49,70.09 72.14,72.14 70.09,74.49 68.34,77.15 66.90,80.12 72.81,82.56 73.98,80.83 74.67,80.50 75.43,80.54 76.27,80.94">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="F7" type="priority" x="250.00" y="0.00" incLanes="E7F7_0 F8F7_0 F6F7_0" intLanes=":F7_0_0 :F7_1_0 :F7_2_0 :F7_3_0 :F7_4_0 :F7_6_0" shape="246.80,8.79 253.20,8.79 253.61,6.74 254.12,6.17 254.84,5.91 255.77,5.96 256.90,6.32 259.34,0.41 255.56,-1.08 252.58,-1.98 250.00,-2.28 247.42,-1.98 244.44,-1.08 240.66,0.41 243.10,6.32 245.16,5.91 245.88,6.17 246.39,6.74 246.70,7.61">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="F8" type="priority" x="426.78" y="73.22" incLanes="F1F8_0 F7F8_0 E8F8_0" intLanes=":F8_0_0 :F8_1_0 :F8_2_0 :F8_6_0 :F8_4_0 :F8_5_0" shape="427.19,82.56 433.10,80.12 431.66,77.15 429.91,74.49 427.86,72.14 425.51,70.09 422.85,68.34 419.88,66.90 417.44,72.81 419.17,73.98 419.50,74.67 419.46,75.43 419.06,76.27 418.30,77.17 422.83,81.70 424.57,80.54 425.33,80.50 426.02,80.83 426.64,81.51">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>

    <junction id=":B1_6_0" type="internal" x="298.37" y="251.14" incLanes=":B1_5_0 B8B1_0" intLanes=":B1_1_0 :B1_2_0 :B1_3_0"/>
    <junction id=":B2_6_0" type="internal" x="282.94" y="285.00" incLanes=":B2_5_0 B1B2_0" intLanes=":B2_1_0 :B2_2_0 :B2_3_0"/>
    <junction id=":B3_6_0" type="internal" x="248.86" y="298.37" incLanes=":B3_5_0 B2B3_0" intLanes=":B3_1_0 :B3_2_0 :B3_3_0"/>
    <junction id=":B4_6_0" type="internal" x="215.00" y="282.94" incLanes=":B4_3_0 B3B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_5_0"/>
    <junction id=":B5_6_0" type="internal" x="201.63" y="248.86" incLanes=":B5_3_0 B4B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_5_0"/>
    <junction id=":B6_6_0" type="internal" x="217.06" y="215.00" incLanes=":B6_1_0 B5B6_0" intLanes=":B6_3_0 :B6_4_0 :B6_5_0"/>
    <junction id=":B7_6_0" type="internal" x="251.14" y="201.63" incLanes=":B7_1_0 B6B7_0" intLanes=":B7_3_0 :B7_4_0 :B7_5_0"/>
    <junction id=":B8_6_0" type="internal" x="285.00" y="217.06" incLanes=":B8_1_0 B7B8_0" intLanes=":B8_3_0 :B8_4_0 :B8_5_0"/>
    <junction id=":C1_12_0" type="internal" x="352.60" y="250.94" incLanes=":C1_2_0 B1C1_0" intLanes=":C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_10_0 :C1_11_0"/>
    <junction id=":C1_13_0" type="internal" x="345.84" y="249.05" incLanes=":C1_8_0 D1C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_4_0 :C1_5_0 :C1_10_0 :C1_11_0"/>
    <junction id=":C2_12_0" type="internal" x="321.88" y="323.21" incLanes=":C2_2_0 B2C2_0" intLanes=":C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_10_0 :C2_11_0"/>
    <junction id=":C2_13_0" type="internal" x="318.44" y="317.09" incLanes=":C2_8_0 D2C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_4_0 :C2_5_0 :C2_10_0 :C2_11_0"/>
    <junction id=":C3_12_0" type="internal" x="249.06" y="352.60" incLanes=":C3_2_0 B3C3_0" intLanes=":C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_10_0 :C3_11_0"/>
    <junction id=":C3_13_0" type="internal" x="250.95" y="345.84" incLanes=":C3_8_0 D3C3_0" intLanes=":C3_0_0 :C3_1_0 :C3_4_0 :C3_5_0 :C3_10_0 :C3_11_0"/>
    <junction id=":C4_12_0" type="internal" x="182.91" y="318.44" incLanes=":C4_5_0 D4C4_0" intLanes=":C4_1_0 :C4_2_0 :C4_7_0 :C4_8_0 :C4_9_0 :C4_10_0"/>
    <junction id=":C4_13_0" type="internal" x="176.79" y="321.88" incLanes=":C4_11_0 B4C4_0" intLanes=":C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_7_0 :C4_8_0"/>
    <junction id=":C5_12_0" type="internal" x="154.16" y="250.95" incLanes=":C5_5_0 D5C5_0" intLanes=":C5_1_0 :C5_2_0 :C5_7_0 :C5_8_0 :C5_9_0 :C5_10_0"/>
    <junction id=":C5_13_0" type="internal" x="147.40" y="249.06" incLanes=":C5_11_0 B5C5_0" intLanes=":C5_1_0 :C5_2_0 :C5_3_0 :C5_4_0 :C5_7_0 :C5_8_0"/>
    <junction id=":C6_12_0" type="internal" x="181.56" y="182.91" incLanes=":C6_2_0 D6C6_0" intLanes=":C6_4_0 :C6_5_0 :C6_6_0 :C6_7_0 :C6_10_0 :C6_11_0"/>
    <junction id=":C6_13_0" type="internal" x="178.12" y="176.79" incLanes=":C6_8_0 B6C6_0" intLanes=":C6_0_0 :C6_1_0 :C6_4_0 :C6_5_0 :C6_10_0 :C6_11_0"/>
    <junction id=":C7_12_0" type="internal" x="249.05" y="154.16" incLanes=":C7_2_0 D7C7_0" intLanes=":C7_4_0 :C7_5_0 :C7_6_0 :C7_7_0 :C7_10_0 :C7_11_0"/>
    <junction id=":C7_13_0" type="internal" x="250.94" y="147.40" incLanes=":C7_8_0 B7C7_0" intLanes=":C7_0_0 :C7_1_0 :C7_4_0 :C7_5_0 :C7_10_0 :C7_11_0"/>
    <junction id=":C8_12_0" type="internal" x="323.21" y="178.12" incLanes=":C8_5_0 B8C8_0" intLanes=":C8_1_0 :C8_2_0 :C8_7_0 :C8_8_0 :C8_9_0 :C8_10_0"/>
    <junction id=":C8_13_0" type="internal" x="317.09" y="181.56" incLanes=":C8_11_0 D8C8_0" intLanes=":C8_1_0 :C8_2_0 :C8_3_0 :C8_4_0 :C8_7_0 :C8_8_0"/>
    <junction id=":D1_12_0" type="internal" x="402.60" y="250.94" incLanes=":D1_2_0 C1D1_0" intLanes=":D1_4_0 :D1_5_0 :D1_6_0 :D1_7_0 :D1_10_0 :D1_11_0"/>
    <junction id=":D1_13_0" type="internal" x="395.84" y="249.05" incLanes=":D1_8_0 E1D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_4_0 :D1_5_0 :D1_10_0 :D1_11_0"/>
    <junction id=":D2_12_0" type="internal" x="357.24" y="358.57" incLanes=":D2_2_0 C2D2_0" intLanes=":D2_4_0 :D2_5_0 :D2_6_0 :D2_7_0 :D2_10_0 :D2_11_0"/>
    <junction id=":D2_13_0" type="internal" x="353.80" y="352.45" incLanes=":D2_8_0 E2D2_0" intLanes=":D2_0_0 :D2_1_0 :D2_4_0 :D2_5_0 :D2_10_0 :D2_11_0"/>
    <junction id=":D3_12_0" type="internal" x="249.06" y="402.60" incLanes=":D3_2_0 C3D3_0" intLanes=":D3_4_0 :D3_5_0 :D3_6_0 :D3_7_0 :D3_10_0 :D3_11_0"/>
    <junction id=":D3_13_0" type="internal" x="250.95" y="395.84" incLanes=":D3_8_0 E3D3_0" intLanes=":D3_0_0 :D3_1_0 :D3_4_0 :D3_5_0 :D3_10_0 :D3_11_0"/>
    <junction id=":D4_12_0" type="internal" x="147.55" y="353.80" incLanes=":D4_5_0 E4D4_0" intLanes=":D4_1_0 :D4_2_0 :D4_7_0 :D4_8_0 :D4_9_0 :D4_10_0"/>
    <junction id=":D4_13_0" type="internal" x="141.43" y="357.24" incLanes=":D4_11_0 C4D4_0" intLanes=":D4_1_0 :D4_2_0 :D4_3_0 :D4_4_0 :D4_7_0 :D4_8_0"/>
    <junction id=":D5_12_0" type="internal" x="104.16" y="250.95" incLanes=":D5_5_0 E5D5_0" intLanes=":D5_1_0 :D5_2_0 :D5_7_0 :D5_8_0 :D5_9_0 :D5_10_0"/>
    <junction id=":D5_13_0" type="internal" x="97.40" y="249.06" incLanes=":D5_11_0 C5D5_0" intLanes=":D5_1_0 :D5_2_0 :D5_3_0 :D5_4_0 :D5_7_0 :D5_8_0"/>
    <junction id=":D6_12_0" type="internal" x="146.20" y="147.55" incLanes=":D6_2_0 E6D6_0" intLanes=":D6_4_0 :D6_5_0 :D6_6_0 :D6_7_0 :D6_10_0 :D6_11_0"/>
    <junction id=":D6_13_0" type="internal" x="142.76" y="141.43" incLanes=":D6_8_0 C6D6_0" intLanes=":D6_0_0 :D6_1_0 :D6_4_0 :D6_5_0 :D6_10_0 :D6_11_0"/>
    <junction id=":D7_12_0" type="internal" x="249.05" y="104.16" incLanes=":D7_2_0 E7D7_0" intLanes=":D7_4_0 :D7_5_0 :D7_6_0 :D7_7_0 :D7_10_0 :D7_11_0"/>
    <junction id=":D7_13_0" type="internal" x="250.94" y="97.40" incLanes=":D7_8_0 C7D7_0" intLanes=":D7_0_0 :D7_1_0 :D7_4_0 :D7_5_0 :D7_10_0 :D7_11_0"/>
    <junction id=":D8_12_0" type="internal" x="358.57" y="142.76" incLanes=":D8_5_0 C8D8_0" intLanes=":D8_1_0 :D8_2_0 :D8_7_0 :D8_8_0 :D8_9_0 :D8_10_0"/>
    <junction id=":D8_13_0" type="internal" x="352.45" y="146.20" incLanes=":D8_11_0 E8D8_0" intLanes=":D8_1_0 :D8_2_0 :D8_3_0 :D8_4_0 :D8_7_0 :D8_8_0"/>
    <junction id=":E1_12_0" type="internal" x="452.60" y="250.94" incLanes=":E1_2_0 D1E1_0" intLanes=":E1_4_0 :E1_5_0 :E1_6_0 :E1_7_0 :E1_10_0 :E1_11_0"/>
    <junction id=":E1_13_0" type="internal" x="445.84" y="249.05" incLanes=":E1_8_0 F1E1_0" intLanes=":E1_0_0 :E1_1_0 :E1_4_0 :E1_5_0 :E1_10_0 :E1_11_0"/>
    <junction id=":E2_12_0" type="internal" x="392.59" y="393.92" incLanes=":E2_2_0 D2E2_0" intLanes=":E2_4_0 :E2_5_0 :E2_6_0 :E2_7_0 :E2_10_0 :E2_11_0"/>
    <junction id=":E2_13_0" type="internal" x="389.15" y="387.80" incLanes=":E2_8_0 F2E2_0" intLanes=":E2_0_0 :E2_1_0 :E2_4_0 :E2_5_0 :E2_10_0 :E2_11_0"/>
    <junction id=":E3_12_0" type="internal" x="249.06" y="452.60" incLanes=":E3_2_0 D3E3_0" intLanes=":E3_4_0 :E3_5_0 :E3_6_0 :E3_7_0 :E3_10_0 :E3_11_0"/>
    <junction id=":E3_13_0" type="internal" x="250.95" y="445.84" incLanes=":E3_8_0 F3E3_0" intLanes=":E3_0_0 :E3_1_0 :E3_4_0 :E3_5_0 :E3_10_0 :E3_11_0"/>
    <junction id=":E4_12_0" type="internal" x="112.20" y="389.15" incLanes=":E4_5_0 F4E4_0" intLanes=":E4_1_0 :E4_2_0 :E4_7_0 :E4_8_0 :E4_9_0 :E4_10_0"/>
    <junction id=":E4_13_0" type="internal" x="106.08" y="392.59" incLanes=":E4_11_0 D4E4_0" intLanes=":E4_1_0 :E4_2_0 :E4_3_0 :E4_4_0 :E4_7_0 :E4_8_0"/>
    <junction id=":E5_12_0" type="internal" x="54.16" y="250.95" incLanes=":E5_5_0 F5E5_0" intLanes=":E5_1_0 :E5_2_0 :E5_7_0 :E5_8_0 :E5_9_0 :E5_10_0"/>
    <junction id=":E5_13_0" type="internal" x="47.40" y="249.06" incLanes=":E5_11_0 D5E5_0" intLanes=":E5_1_0 :E5_2_0 :E5_3_0 :E5_4_0 :E5_7_0 :E5_8_0"/>
    <junction id=":E6_12_0" type="internal" x="110.85" y="112.20" incLanes=":E6_2_0 F6E6_0" intLanes=":E6_4_0 :E6_5_0 :E6_6_0 :E6_7_0 :E6_10_0 :E6_11_0"/>
    <junction id=":E6_13_0" type="internal" x="107.41" y="106.08" incLanes=":E6_8_0 D6E6_0" intLanes=":E6_0_0 :E6_1_0 :E6_4_0 :E6_5_0 :E6_10_0 :E6_11_0"/>
    <junction id=":E7_12_0" type="internal" x="249.05" y="54.16" incLanes=":E7_2_0 F7E7_0" intLanes=":E7_4_0 :E7_5_0 :E7_6_0 :E7_7_0 :E7_10_0 :E7_11_0"/>
    <junction id=":E7_13_0" type="internal" x="250.94" y="47.40" incLanes=":E7_8_0 D7E7_0" intLanes=":E7_0_0 :E7_1_0 :E7_4_0 :E7_5_0 :E7_10_0 :E7_11_0"/>
    <junction id=":E8_12_0" type="internal" x="393.92" y="107.41" incLanes=":E8_5_0 D8E8_0" intLanes=":E8_1_0 :E8_2_0 :E8_7_0 :E8_8_0 :E8_9_0 :E8_10_0"/>
    <junction id=":E8_13_0" type="internal" x="387.80" y="110.85" incLanes=":E8_11_0 F8E8_0" intLanes=":E8_1_0 :E8_2_0 :E8_3_0 :E8_4_0 :E8_7_0 :E8_8_0"/>
    <junction id=":F1_6_0" type="internal" x="498.94" y="247.25" incLanes=":F1_1_0 F2F1_0" intLanes=":F1_3_0 :F1_4_0 :F1_5_0"/>
    <junction id=":F2_6_0" type="internal" x="428.22" y="423.94" incLanes=":F2_1_0 F3F2_0" intLanes=":F2_3_0 :F2_4_0 :F2_5_0"/>
    <junction id=":F3_6_0" type="internal" x="252.75" y="498.94" incLanes=":F3_1_0 F4F3_0" intLanes=":F3_3_0 :F3_4_0 :F3_5_0"/>
    <junction id=":F4_6_0" type="internal" x="76.06" y="428.22" incLanes=":F4_1_0 F5F4_0" intLanes=":F4_3_0 :F4_4_0 :F4_5_0"/>
    <junction id=":F5_6_0" type="internal" x="1.06" y="252.75" incLanes=":F5_1_0 F6F5_0" intLanes=":F5_3_0 :F5_4_0 :F5_5_0"/>
    <junction id=":F6_6_0" type="internal" x="71.78" y="76.06" incLanes=":F6_5_0 F7F6_0" intLanes=":F6_1_0 :F6_2_0 :F6_3_0"/>
    <junction id=":F7_6_0" type="internal" x="247.25" y="1.06" incLanes=":F7_5_0 F8F7_0" intLanes=":F7_1_0 :F7_2_0 :F7_3_0"/>
    <junction id=":F8_6_0" type="internal" x="423.94" y="71.78" incLanes=":F8_3_0 F1F8_0" intLanes=":F8_0_0 :F8_1_0 :F8_5_0"/>

    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_2_0" dir="r" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_3_0" dir="l" state="M"/>
    <connection from="B1B8" to="B8B7" fromLane="0" toLane="0" via=":B8_0_0" dir="r" state="M"/>
    <connection from="B1B8" to="B8C8" fromLane="0" toLane="0" via=":B8_1_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C8" fromLane="0" toLane="0" via=":C1_6_0" dir="r" state="M"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_7_0" dir="s" state="M"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_8_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1B8" fromLane="0" toLane="0" via=":B1_4_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_5_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_2_0" dir="r" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_3_0" dir="l" state="M"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_6_0" dir="r" state="M"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_7_0" dir="s" state="M"/>
    <connection from="B2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_8_0" dir="l" state="m"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_4_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2C2" fromLane="0" toLane="0" via=":B2_5_0" dir="l" state="m"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_0_0" dir="r" state="M"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_1_0" dir="l" state="M"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_6_0" dir="r" state="M"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_7_0" dir="s" state="M"/>
    <connection from="B3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_8_0" dir="l" state="m"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_4_0" dir="r" state="M"/>
    <connection from="B4B3" to="B3C3" fromLane="0" toLane="0" via=":B3_5_0" dir="l" state="m"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_0_0" dir="r" state="M"/>
    <connection from="B4B5" to="B5B6" fromLane="0" toLane="0" via=":B5_1_0" dir="l" state="M"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_3_0" dir="r" state="M"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_4_0" dir="s" state="M"/>
    <connection from="B4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_5_0" dir="l" state="m"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_2_0" dir="r" state="M"/>
    <connection from="B5B4" to="B4C4" fromLane="0" toLane="0" via=":B4_3_0" dir="l" state="m"/>
    <connection from="B5B6" to="B6C6" fromLane="0" toLane="0" via=":B6_4_0" dir="r" state="M"/>
    <connection from="B5B6" to="B6B7" fromLane="0" toLane="0" via=":B6_5_0" dir="l" state="M"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_3_0" dir="r" state="M"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_4_0" dir="s" state="M"/>
    <connection from="B5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_5_0" dir="l" state="m"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="0" via=":B5_2_0" dir="r" state="M"/>
    <connection from="B6B5" to="B5C5" fromLane="0" toLane="0" via=":B5_3_0" dir="l" state="m"/>
    <connection from="B6B7" to="B7C7" fromLane="0" toLane="0" via=":B7_4_0" dir="r" state="M"/>
    <connection from="B6B7" to="B7B8" fromLane="0" toLane="0" via=":B7_5_0" dir="l" state="M"/>
    <connection from="B6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_0_0" dir="r" state="M"/>
    <connection from="B6C6" to="C6D6" fromLane="0" toLane="0" via=":C6_1_0" dir="s" state="M"/>
    <connection from="B6C6" to="C6C7" fromLane="0" toLane="0" via=":C6_2_0" dir="l" state="m"/>
    <connection from="B7B6" to="B6B5" fromLane="0" toLane="0" via=":B6_0_0" dir="r" state="M"/>
    <connection from="B7B6" to="B6C6" fromLane="0" toLane="0" via=":B6_1_0" dir="l" state="m"/>
    <connection from="B7B8" to="B8C8" fromLane="0" toLane="0" via=":B8_4_0" dir="r" state="M"/>
    <connection from="B7B8" to="B8B1" fromLane="0" toLane="0" via=":B8_5_0" dir="l" state="M"/>
    <connection from="B7C7" to="C7C6" fromLane="0" toLane="0" via=":C7_0_0" dir="r" state="M"/>
    <connection from="B7C7" to="C7D7" fromLane="0" toLane="0" via=":C7_1_0" dir="s" state="M"/>
    <connection from="B7C7" to="C7C8" fromLane="0" toLane="0" via=":C7_2_0" dir="l" state="m"/>
    <connection from="B8B1" to="B1C1" fromLane="0" toLane="0" via=":B1_2_0" dir="r" state="M"/>
    <connection from="B8B1" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" dir="l" state="M"/>
    <connection from="B8B7" to="B7B6" fromLane="0" toLane="0" via=":B7_0_0" dir="r" state="M"/>
    <connection from="B8B7" to="B7C7" fromLane="0" toLane="0" via=":B7_1_0" dir="l" state="m"/>
    <connection from="B8C8" to="C8C7" fromLane="0" toLane="0" via=":C8_9_0" dir="r" state="M"/>
    <connection from="B8C8" to="C8D8" fromLane="0" toLane="0" via=":C8_10_0" dir="s" state="M"/>
    <connection from="B8C8" to="C8C1" fromLane="0" toLane="0" via=":C8_11_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1B8" fromLane="0" toLane="0" via=":B1_1_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_3_0" dir="r" state="m"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_4_0" dir="L" state="m"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_5_0" dir="l" state="m"/>
    <connection from="C1C8" to="C8B8" fromLane="0" toLane="0" via=":C8_0_0" dir="r" state="m"/>
    <connection from="C1C8" to="C8C7" fromLane="0" toLane="0" via=":C8_1_0" dir="R" state="m"/>
    <connection from="C1C8" to="C8D8" fromLane="0" toLane="0" via=":C8_2_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1D8" fromLane="0" toLane="0" via=":D1_6_0" dir="r" state="M"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_7_0" dir="s" state="M"/>
    <connection from="C1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_8_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_9_0" dir="r" state="m"/>
    <connection from="C2C1" to="C1C8" fromLane="0" toLane="0" via=":C1_10_0" dir="R" state="m"/>
    <connection from="C2C1" to="C1D1" fromLane="0" toLane="0" via=":C1_11_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_3_0" dir="r" state="m"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_4_0" dir="L" state="m"/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_5_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_6_0" dir="r" state="M"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_7_0" dir="s" state="M"/>
    <connection from="C2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_8_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_0_0" dir="r" state="m"/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_9_0" dir="r" state="m"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_10_0" dir="R" state="m"/>
    <connection from="C3C2" to="C2D2" fromLane="0" toLane="0" via=":C2_11_0" dir="l" state="m"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_0_0" dir="r" state="m"/>
    <connection from="C3C4" to="C4C5" fromLane="0" toLane="0" via=":C4_1_0" dir="L" state="m"/>
    <connection from="C3C4" to="C4B4" fromLane="0" toLane="0" via=":C4_2_0" dir="l" state="m"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_6_0" dir="r" state="M"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_7_0" dir="s" state="M"/>
    <connection from="C3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_8_0" dir="l" state="m"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_4_0" dir="r" state="m"/>
    <connection from="C4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_5_0" dir="l" state="m"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_9_0" dir="r" state="m"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_10_0" dir="R" state="m"/>
    <connection from="C4C3" to="C3D3" fromLane="0" toLane="0" via=":C3_11_0" dir="l" state="m"/>
    <connection from="C4C5" to="C5D5" fromLane="0" toLane="0" via=":C5_0_0" dir="r" state="m"/>
    <connection from="C4C5" to="C5C6" fromLane="0" toLane="0" via=":C5_1_0" dir="L" state="m"/>
    <connection from="C4C5" to="C5B5" fromLane="0" toLane="0" via=":C5_2_0" dir="l" state="m"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_3_0" dir="r" state="M"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_4_0" dir="s" state="M"/>
    <connection from="C4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_5_0" dir="l" state="m"/>
    <connection from="C5B5" to="B5B6" fromLane="0" toLane="0" via=":B5_4_0" dir="r" state="m"/>
    <connection from="C5B5" to="B5B4" fromLane="0" toLane="0" via=":B5_5_0" dir="l" state="m"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_6_0" dir="r" state="m"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_7_0" dir="R" state="m"/>
    <connection from="C5C4" to="C4D4" fromLane="0" toLane="0" via=":C4_8_0" dir="l" state="m"/>
    <connection from="C5C6" to="C6D6" fromLane="0" toLane="0" via=":C6_9_0" dir="r" state="m"/>
    <connection from="C5C6" to="C6C7" fromLane="0" toLane="0" via=":C6_10_0" dir="L" state="m"/>
    <connection from="C5C6" to="C6B6" fromLane="0" toLane="0" via=":C6_11_0" dir="l" state="m"/>
    <connection from="C5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_3_0" dir="r" state="M"/>
    <connection from="C5D5" to="D5E5" fromLane="0" toLane="0" via=":D5_4_0" dir="s" state="M"/>
    <connection from="C5D5" to="D5D6" fromLane="0" toLane="0" via=":D5_5_0" dir="l" state="m"/>
    <connection from="C6B6" to="B6B7" fromLane="0" toLane="0" via=":B6_2_0" dir="r" state="m"/>
    <connection from="C6B6" to="B6B5" fromLane="0" toLane="0" via=":B6_3_0" dir="l" state="m"/>
    <connection from="C6C5" to="C5B5" fromLane="0" toLane="0" via=":C5_6_0" dir="r" state="m"/>
    <connection from="C6C5" to="C5C4" fromLane="0" toLane="0" via=":C5_7_0" dir="R" state="m"/>
    <connection from="C6C5" to="C5D5" fromLane="0" toLane="0" via=":C5_8_0" dir="l" state="m"/>
    <connection from="C6C7" to="C7D7" fromLane="0" toLane="0" via=":C7_9_0" dir="r" state="m"/>
    <connection from="C6C7" to="C7C8" fromLane="0" toLane="0" via=":C7_10_0" dir="L" state="m"/>
    <connection from="C6C7" to="C7B7" fromLane="0" toLane="0" via=":C7_11_0" dir="l" state="m"/>
    <connection from="C6D6" to="D6D5" fromLane="0" toLane="0" via=":D6_0_0" dir="r" state="M"/>
    <connection from="C6D6" to="D6E6" fromLane="0" toLane="0" via=":D6_1_0" dir="s" state="M"/>
    <connection from="C6D6" to="D6D7" fromLane="0" toLane="0" via=":D6_2_0" dir="l" state="m"/>
    <connection from="C7B7" to="B7B8" fromLane="0" toLane="0" via=":B7_2_0" dir="r" state="m"/>
    <connection from="C7B7" to="B7B6" fromLane="0" toLane="0" via=":B7_3_0" dir="l" state="m"/>
    <connection from="C7C6" to="C6B6" fromLane="0" toLane="0" via=":C6_3_0" dir="r" state="m"/>
    <connection from="C7C6" to="C6C5" fromLane="0" toLane="0" via=":C6_4_0" dir="R" state="m"/>
    <connection from="C7C6" to="C6D6" fromLane="0" toLane="0" via=":C6_5_0" dir="l" state="m"/>
    <connection from="C7C8" to="C8D8" fromLane="0" toLane="0" via=":C8_6_0" dir="r" state="m"/>
    <connection from="C7C8" to="C8C1" fromLane="0" toLane="0" via=":C8_7_0" dir="L" state="m"/>
    <connection from="C7C8" to="C8B8" fromLane="0" toLane="0" via=":C8_8_0" dir="l" state="m"/>
    <connection from="C7D7" to="D7D6" fromLane="0" toLane="0" via=":D7_0_0" dir="r" state="M"/>
    <connection from="C7D7" to="D7E7" fromLane="0" toLane="0" via=":D7_1_0" dir="s" state="M"/>
    <connection from="C7D7" to="D7D8" fromLane="0" toLane="0" via=":D7_2_0" dir="l" state="m"/>
    <connection from="C8B8" to="B8B1" fromLane="0" toLane="0" via=":B8_2_0" dir="r" state="m"/>
    <connection from="C8B8" to="B8B7" fromLane="0" toLane="0" via=":B8_3_0" dir="l" state="m"/>
    <connection from="C8C1" to="C1D1" fromLane="0" toLane="0" via=":C1_3_0" dir="r" state="m"/>
    <connection from="C8C1" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" dir="L" state="m"/>
    <connection from="C8C1" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" dir="l" state="m"/>
    <connection from="C8C7" to="C7B7" fromLane="0" toLane="0" via=":C7_3_0" dir="r" state="m"/>
    <connection from="C8C7" to="C7C6" fromLane="0" toLane="0" via=":C7_4_0" dir="R" state="m"/>
    <connection from="C8C7" to="C7D7" fromLane="0" toLane="0" via=":C7_5_0" dir="l" state="m"/>
    <connection from="C8D8" to="D8D7" fromLane="0" toLane="0" via=":D8_9_0" dir="r" state="M"/>
    <connection from="C8D8" to="D8E8" fromLane="0" toLane="0" via=":D8_10_0" dir="s" state="M"/>
    <connection from="C8D8" to="D8D1" fromLane="0" toLane="0" via=":D8_11_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="D1C1" to="C1C8" fromLane="0" toLane="0" via=":C1_2_0" dir="l" state="m"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_3_0" dir="r" state="m"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_4_0" dir="L" state="m"/>
    <connection from="D1D2" to="D2C2" fromLane="0" toLane="0" via=":D2_5_0" dir="l" state="m"/>
    <connection from="D1D8" to="D8C8" fromLane="0" toLane="0" via=":D8_0_0" dir="r" state="m"/>
    <connection from="D1D8" to="D8D7" fromLane="0" toLane="0" via=":D8_1_0" dir="R" state="m"/>
    <connection from="D1D8" to="D8E8" fromLane="0" toLane="0" via=":D8_2_0" dir="l" state="m"/>
    <connection from="D1E1" to="E1E8" fromLane="0" toLane="0" via=":E1_6_0" dir="r" state="M"/>
    <connection from="D1E1" to="E1F1" fromLane="0" toLane="0" via=":E1_7_0" dir="s" state="M"/>
    <connection from="D1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_8_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_0_0" dir="r" state="M"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="M"/>
    <connection from="D2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_2_0" dir="l" state="m"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_9_0" dir="r" state="m"/>
    <connection from="D2D1" to="D1D8" fromLane="0" toLane="0" via=":D1_10_0" dir="R" state="m"/>
    <connection from="D2D1" to="D1E1" fromLane="0" toLane="0" via=":D1_11_0" dir="l" state="m"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_3_0" dir="r" state="m"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_4_0" dir="L" state="m"/>
    <connection from="D2D3" to="D3C3" fromLane="0" toLane="0" via=":D3_5_0" dir="l" state="m"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_6_0" dir="r" state="M"/>
    <connection from="D2E2" to="E2F2" fromLane="0" toLane="0" via=":E2_7_0" dir="s" state="M"/>
    <connection from="D2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_8_0" dir="l" state="m"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_0_0" dir="r" state="M"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_1_0" dir="s" state="M"/>
    <connection from="D3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_2_0" dir="l" state="m"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_9_0" dir="r" state="m"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_10_0" dir="R" state="m"/>
    <connection from="D3D2" to="D2E2" fromLane="0" toLane="0" via=":D2_11_0" dir="l" state="m"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_0_0" dir="r" state="m"/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="0" via=":D4_1_0" dir="L" state="m"/>
    <connection from="D3D4" to="D4C4" fromLane="0" toLane="0" via=":D4_2_0" dir="l" state="m"/>
    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_6_0" dir="r" state="M"/>
    <connection from="D3E3" to="E3F3" fromLane="0" toLane="0" via=":E3_7_0" dir="s" state="M"/>
    <connection from="D3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_8_0" dir="l" state="m"/>
    <connection from="D4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_9_0" dir="r" state="M"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_10_0" dir="s" state="M"/>
    <connection from="D4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_11_0" dir="l" state="m"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_9_0" dir="r" state="m"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_10_0" dir="R" state="m"/>
    <connection from="D4D3" to="D3E3" fromLane="0" toLane="0" via=":D3_11_0" dir="l" state="m"/>
    <connection from="D4D5" to="D5E5" fromLane="0" toLane="0" via=":D5_0_0" dir="r" state="m"/>
    <connection from="D4D5" to="D5D6" fromLane="0" toLane="0" via=":D5_1_0" dir="L" state="m"/>
    <connection from="D4D5" to="D5C5" fromLane="0" toLane="0" via=":D5_2_0" dir="l" state="m"/>
    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_3_0" dir="r" state="M"/>
    <connection from="D4E4" to="E4F4" fromLane="0" toLane="0" via=":E4_4_0" dir="s" state="M"/>
    <connection from="D4E4" to="E4E5" fromLane="0" toLane="0" via=":E4_5_0" dir="l" state="m"/>
    <connection from="D5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_9_0" dir="r" state="M"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_10_0" dir="s" state="M"/>
    <connection from="D5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_11_0" dir="l" state="m"/>
    <connection from="D5D4" to="D4C4" fromLane="0" toLane="0" via=":D4_6_0" dir="r" state="m"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_7_0" dir="R" state="m"/>
    <connection from="D5D4" to="D4E4" fromLane="0" toLane="0" via=":D4_8_0" dir="l" state="m"/>
    <connection from="D5D6" to="D6E6" fromLane="0" toLane="0" via=":D6_9_0" dir="r" state="m"/>
    <connection from="D5D6" to="D6D7" fromLane="0" toLane="0" via=":D6_10_0" dir="L" state="m"/>
    <connection from="D5D6" to="D6C6" fromLane="0" toLane="0" via=":D6_11_0" dir="l" state="m"/>
    <connection from="D5E5" to="E5E4" fromLane="0" toLane="0" via=":E5_3_0" dir="r" state="M"/>
    <connection from="D5E5" to="E5F5" fromLane="0" toLane="0" via=":E5_4_0" dir="s" state="M"/>
    <connection from="D5E5" to="E5E6" fromLane="0" toLane="0" via=":E5_5_0" dir="l" state="m"/>
    <connection from="D6C6" to="C6C7" fromLane="0" toLane="0" via=":C6_6_0" dir="r" state="M"/>
    <connection from="D6C6" to="C6B6" fromLane="0" toLane="0" via=":C6_7_0" dir="s" state="M"/>
    <connection from="D6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_8_0" dir="l" state="m"/>
    <connection from="D6D5" to="D5C5" fromLane="0" toLane="0" via=":D5_6_0" dir="r" state="m"/>
    <connection from="D6D5" to="D5D4" fromLane="0" toLane="0" via=":D5_7_0" dir="R" state="m"/>
    <connection from="D6D5" to="D5E5" fromLane="0" toLane="0" via=":D5_8_0" dir="l" state="m"/>
    <connection from="D6D7" to="D7E7" fromLane="0" toLane="0" via=":D7_9_0" dir="r" state="m"/>
    <connection from="D6D7" to="D7D8" fromLane="0" toLane="0" via=":D7_10_0" dir="L" state="m"/>
    <connection from="D6D7" to="D7C7" fromLane="0" toLane="0" via=":D7_11_0" dir="l" state="m"/>
    <connection from="D6E6" to="E6E5" fromLane="0" toLane="0" via=":E6_0_0" dir="r" state="M"/>
    <connection from="D6E6" to="E6F6" fromLane="0" toLane="0" via=":E6_1_0" dir="s" state="M"/>
    <connection from="D6E6" to="E6E7" fromLane="0" toLane="0" via=":E6_2_0" dir="l" state="m"/>
    <connection from="D7C7" to="C7C8" fromLane="0" toLane="0" via=":C7_6_0" dir="r" state="M"/>
    <connection from="D7C7" to="C7B7" fromLane="0" toLane="0" via=":C7_7_0" dir="s" state="M"/>
    <connection from="D7C7" to="C7C6" fromLane="0" toLane="0" via=":C7_8_0" dir="l" state="m"/>
    <connection from="D7D6" to="D6C6" fromLane="0" toLane="0" via=":D6_3_0" dir="r" state="m"/>
    <connection from="D7D6" to="D6D5" fromLane="0" toLane="0" via=":D6_4_0" dir="R" state="m"/>
    <connection from="D7D6" to="D6E6" fromLane="0" toLane="0" via=":D6_5_0" dir="l" state="m"/>
    <connection from="D7D8" to="D8E8" fromLane="0" toLane="0" via=":D8_6_0" dir="r" state="m"/>
    <connection from="D7D8" to="D8D1" fromLane="0" toLane="0" via=":D8_7_0" dir="L" state="m"/>
    <connection from="D7D8" to="D8C8" fromLane="0" toLane="0" via=":D8_8_0" dir="l" state="m"/>
    <connection from="D7E7" to="E7E6" fromLane="0" toLane="0" via=":E7_0_0" dir="r" state="M"/>
    <connection from="D7E7" to="E7F7" fromLane="0" toLane="0" via=":E7_1_0" dir="s" state="M"/>
    <connection from="D7E7" to="E7E8" fromLane="0" toLane="0" via=":E7_2_0" dir="l" state="m"/>
    <connection from="D8C8" to="C8C1" fromLane="0" toLane="0" via=":C8_3_0" dir="r" state="M"/>
    <connection from="D8C8" to="C8B8" fromLane="0" toLane="0" via=":C8_4_0" dir="s" state="M"/>
    <connection from="D8C8" to="C8C7" fromLane="0" toLane="0" via=":C8_5_0" dir="l" state="m"/>
    <connection from="D8D1" to="D1E1" fromLane="0" toLane="0" via=":D1_3_0" dir="r" state="m"/>
    <connection from="D8D1" to="D1D2" fromLane="0" toLane="0" via=":D1_4_0" dir="L" state="m"/>
    <connection from="D8D1" to="D1C1" fromLane="0" toLane="0" via=":D1_5_0" dir="l" state="m"/>
    <connection from="D8D7" to="D7C7" fromLane="0" toLane="0" via=":D7_3_0" dir="r" state="m"/>
    <connection from="D8D7" to="D7D6" fromLane="0" toLane="0" via=":D7_4_0" dir="R" state="m"/>
    <connection from="D8D7" to="D7E7" fromLane="0" toLane="0" via=":D7_5_0" dir="l" state="m"/>
    <connection from="D8E8" to="E8E7" fromLane="0" toLane="0" via=":E8_9_0" dir="r" state="M"/>
    <connection from="D8E8" to="E8F8" fromLane="0" toLane="0" via=":E8_10_0" dir="s" state="M"/>
    <connection from="D8E8" to="E8E1" fromLane="0" toLane="0" via=":E8_11_0" dir="l" state="m"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_0_0" dir="r" state="M"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_1_0" dir="s" state="M"/>
    <connection from="E1D1" to="D1D8" fromLane="0" toLane="0" via=":D1_2_0" dir="l" state="m"/>
    <connection from="E1E2" to="E2F2" fromLane="0" toLane="0" via=":E2_3_0" dir="r" state="m"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_4_0" dir="L" state="m"/>
    <connection from="E1E2" to="E2D2" fromLane="0" toLane="0" via=":E2_5_0" dir="l" state="m"/>
    <connection from="E1E8" to="E8D8" fromLane="0" toLane="0" via=":E8_0_0" dir="r" state="m"/>
    <connection from="E1E8" to="E8E7" fromLane="0" toLane="0" via=":E8_1_0" dir="R" state="m"/>
    <connection from="E1E8" to="E8F8" fromLane="0" toLane="0" via=":E8_2_0" dir="l" state="m"/>
    <connection from="E1F1" to="F1F8" fromLane="0" toLane="0" via=":F1_2_0" dir="r" state="m"/>
    <connection from="E1F1" to="F1F2" fromLane="0" toLane="0" via=":F1_3_0" dir="l" state="m"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_0_0" dir="r" state="M"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_1_0" dir="s" state="M"/>
    <connection from="E2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_2_0" dir="l" state="m"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_9_0" dir="r" state="m"/>
    <connection from="E2E1" to="E1E8" fromLane="0" toLane="0" via=":E1_10_0" dir="R" state="m"/>
    <connection from="E2E1" to="E1F1" fromLane="0" toLane="0" via=":E1_11_0" dir="l" state="m"/>
    <connection from="E2E3" to="E3F3" fromLane="0" toLane="0" via=":E3_3_0" dir="r" state="m"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_4_0" dir="L" state="m"/>
    <connection from="E2E3" to="E3D3" fromLane="0" toLane="0" via=":E3_5_0" dir="l" state="m"/>
    <connection from="E2F2" to="F2F1" fromLane="0" toLane="0" via=":F2_2_0" dir="r" state="m"/>
    <connection from="E2F2" to="F2F3" fromLane="0" toLane="0" via=":F2_3_0" dir="l" state="m"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_0_0" dir="r" state="M"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_1_0" dir="s" state="M"/>
    <connection from="E3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_2_0" dir="l" state="m"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0" via=":E2_9_0" dir="r" state="m"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_10_0" dir="R" state="m"/>
    <connection from="E3E2" to="E2F2" fromLane="0" toLane="0" via=":E2_11_0" dir="l" state="m"/>
    <connection from="E3E4" to="E4F4" fromLane="0" toLane="0" via=":E4_0_0" dir="r" state="m"/>
    <connection from="E3E4" to="E4E5" fromLane="0" toLane="0" via=":E4_1_0" dir="L" state="m"/>
    <connection from="E3E4" to="E4D4" fromLane="0" toLane="0" via=":E4_2_0" dir="l" state="m"/>
    <connection from="E3F3" to="F3F2" fromLane="0" toLane="0" via=":F3_2_0" dir="r" state="m"/>
    <connection from="E3F3" to="F3F4" fromLane="0" toLane="0" via=":F3_3_0" dir="l" state="m"/>
    <connection from="E4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_9_0" dir="r" state="M"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_10_0" dir="s" state="M"/>
    <connection from="E4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_11_0" dir="l" state="m"/>
    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0" via=":E3_9_0" dir="r" state="m"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_10_0" dir="R" state="m"/>
    <connection from="E4E3" to="E3F3" fromLane="0" toLane="0" via=":E3_11_0" dir="l" state="m"/>
    <connection from="E4E5" to="E5F5" fromLane="0" toLane="0" via=":E5_0_0" dir="r" state="m"/>
    <connection from="E4E5" to="E5E6" fromLane="0" toLane="0" via=":E5_1_0" dir="L" state="m"/>
    <connection from="E4E5" to="E5D5" fromLane="0" toLane="0" via=":E5_2_0" dir="l" state="m"/>
    <connection from="E4F4" to="F4F3" fromLane="0" toLane="0" via=":F4_2_0" dir="r" state="m"/>
    <connection from="E4F4" to="F4F5" fromLane="0" toLane="0" via=":F4_3_0" dir="l" state="m"/>
    <connection from="E5D5" to="D5D6" fromLane="0" toLane="0" via=":D5_9_0" dir="r" state="M"/>
    <connection from="E5D5" to="D5C5" fromLane="0" toLane="0" via=":D5_10_0" dir="s" state="M"/>
    <connection from="E5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_11_0" dir="l" state="m"/>
    <connection from="E5E4" to="E4D4" fromLane="0" toLane="0" via=":E4_6_0" dir="r" state="m"/>
    <connection from="E5E4" to="E4E3" fromLane="0" toLane="0" via=":E4_7_0" dir="R" state="m"/>
    <connection from="E5E4" to="E4F4" fromLane="0" toLane="0" via=":E4_8_0" dir="l" state="m"/>
    <connection from="E5E6" to="E6F6" fromLane="0" toLane="0" via=":E6_9_0" dir="r" state="m"/>
    <connection from="E5E6" to="E6E7" fromLane="0" toLane="0" via=":E6_10_0" dir="L" state="m"/>
    <connection from="E5E6" to="E6D6" fromLane="0" toLane="0" via=":E6_11_0" dir="l" state="m"/>
    <connection from="E5F5" to="F5F4" fromLane="0" toLane="0" via=":F5_2_0" dir="r" state="m"/>
    <connection from="E5F5" to="F5F6" fromLane="0" toLane="0" via=":F5_3_0" dir="l" state="m"/>
    <connection from="E6D6" to="D6D7" fromLane="0" toLane="0" via=":D6_6_0" dir="r" state="M"/>
    <connection from="E6D6" to="D6C6" fromLane="0" toLane="0" via=":D6_7_0" dir="s" state="M"/>
    <connection from="E6D6" to="D6D5" fromLane="0" toLane="0" via=":D6_8_0" dir="l" state="m"/>
    <connection from="E6E5" to="E5D5" fromLane="0" toLane="0" via=":E5_6_0" dir="r" state="m"/>
    <connection from="E6E5" to="E5E4" fromLane="0" toLane="0" via=":E5_7_0" dir="R" state="m"/>
    <connection from="E6E5" to="E5F5" fromLane="0" toLane="0" via=":E5_8_0" dir="l" state="m"/>
    <connection from="E6E7" to="E7F7" fromLane="0" toLane="0" via=":E7_9_0" dir="r" state="m"/>
    <connection from="E6E7" to="E7E8" fromLane="0" toLane="0" via=":E7_10_0" dir="L" state="m"/>
    <connection from="E6E7" to="E7D7" fromLane="0" toLane="0" via=":E7_11_0" dir="l" state="m"/>
    <connection from="E6F6" to="F6F5" fromLane="0" toLane="0" via=":F6_0_0" dir="r" state="m"/>
    <connection from="E6F6" to="F6F7" fromLane="0" toLane="0" via=":F6_1_0" dir="l" state="m"/>
    <connection from="E7D7" to="D7D8" fromLane="0" toLane="0" via=":D7_6_0" dir="r" state="M"/>
    <connection from="E7D7" to="D7C7" fromLane="0" toLane="0" via=":D7_7_0" dir="s" state="M"/>
    <connection from="E7D7" to="D7D6" fromLane="0" toLane="0" via=":D7_8_0" dir="l" state="m"/>
    <connection from="E7E6" to="E6D6" fromLane="0" toLane="0" via=":E6_3_0" dir="r" state="m"/>
    <connection from="E7E6" to="E6E5" fromLane="0" toLane="0" via=":E6_4_0" dir="R" state="m"/>
    <connection from="E7E6" to="E6F6" fromLane="0" toLane="0" via=":E6_5_0" dir="l" state="m"/>
    <connection from="E7E8" to="E8F8" fromLane="0" toLane="0" via=":E8_6_0" dir="r" state="m"/>
    <connection from="E7E8" to="E8E1" fromLane="0" toLane="0" via=":E8_7_0" dir="L" state="m"/>
    <connection from="E7E8" to="E8D8" fromLane="0" toLane="0" via=":E8_8_0" dir="l" state="m"/>
    <connection from="E7F7" to="F7F6" fromLane="0" toLane="0" via=":F7_0_0" dir="r" state="m"/>
    <connection from="E7F7" to="F7F8" fromLane="0" toLane="0" via=":F7_1_0" dir="l" state="m"/>
    <connection from="E8D8" to="D8D1" fromLane="0" toLane="0" via=":D8_3_0" dir="r" state="M"/>
    <connection from="E8D8" to="D8C8" fromLane="0" toLane="0" via=":D8_4_0" dir="s" state="M"/>
    <connection from="E8D8" to="D8D7" fromLane="0" toLane="0" via=":D8_5_0" dir="l" state="m"/>
    <connection from="E8E1" to="E1F1" fromLane="0" toLane="0" via=":E1_3_0" dir="r" state="m"/>
    <connection from="E8E1" to="E1E2" fromLane="0" toLane="0" via=":E1_4_0" dir="L" state="m"/>
    <connection from="E8E1" to="E1D1" fromLane="0" toLane="0" via=":E1_5_0" dir="l" state="m"/>
    <connection from="E8E7" to="E7D7" fromLane="0" toLane="0" via=":E7_3_0" dir="r" state="m"/>
    <connection from="E8E7" to="E7E6" fromLane="0" toLane="0" via=":E7_4_0" dir="R" state="m"/>
    <connection from="E8E7" to="E7F7" fromLane="0" toLane="0" via=":E7_5_0" dir="l" state="m"/>
    <connection from="E8F8" to="F8F7" fromLane="0" toLane="0" via=":F8_4_0" dir="r" state="m"/>
    <connection from="E8F8" to="F8F1" fromLane="0" toLane="0" via=":F8_5_0" dir="l" state="m"/>
    <connection from="F1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_0_0" dir="r" state="M"/>
    <connection from="F1E1" to="E1D1" fromLane="0" toLane="0" via=":E1_1_0" dir="s" state="M"/>
    <connection from="F1E1" to="E1E8" fromLane="0" toLane="0" via=":E1_2_0" dir="l" state="m"/>
    <connection from="F1F2" to="F2F3" fromLane="0" toLane="0" via=":F2_0_0" dir="L" state="M"/>
    <connection from="F1F2" to="F2E2" fromLane="0" toLane="0" via=":F2_1_0" dir="l" state="m"/>
    <connection from="F1F8" to="F8E8" fromLane="0" toLane="0" via=":F8_0_0" dir="r" state="M"/>
    <connection from="F1F8" to="F8F7" fromLane="0" toLane="0" via=":F8_1_0" dir="R" state="M"/>
    <connection from="F2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_0_0" dir="r" state="M"/>
    <connection from="F2E2" to="E2D2" fromLane="0" toLane="0" via=":E2_1_0" dir="s" state="M"/>
    <connection from="F2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_2_0" dir="l" state="m"/>
    <connection from="F2F1" to="F1E1" fromLane="0" toLane="0" via=":F1_4_0" dir="r" state="M"/>
    <connection from="F2F1" to="F1F8" fromLane="0" toLane="0" via=":F1_5_0" dir="R" state="M"/>
    <connection from="F2F3" to="F3F4" fromLane="0" toLane="0" via=":F3_0_0" dir="L" state="M"/>
    <connection from="F2F3" to="F3E3" fromLane="0" toLane="0" via=":F3_1_0" dir="l" state="m"/>
    <connection from="F3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_0_0" dir="r" state="M"/>
    <connection from="F3E3" to="E3D3" fromLane="0" toLane="0" via=":E3_1_0" dir="s" state="M"/>
    <connection from="F3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_2_0" dir="l" state="m"/>
    <connection from="F3F2" to="F2E2" fromLane="0" toLane="0" via=":F2_4_0" dir="r" state="M"/>
    <connection from="F3F2" to="F2F1" fromLane="0" toLane="0" via=":F2_5_0" dir="R" state="M"/>
    <connection from="F3F4" to="F4F5" fromLane="0" toLane="0" via=":F4_0_0" dir="L" state="M"/>
    <connection from="F3F4" to="F4E4" fromLane="0" toLane="0" via=":F4_1_0" dir="l" state="m"/>
    <connection from="F4E4" to="E4E5" fromLane="0" toLane="0" via=":E4_9_0" dir="r" state="M"/>
    <connection from="F4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_10_0" dir="s" state="M"/>
    <connection from="F4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_11_0" dir="l" state="m"/>
    <connection from="F4F3" to="F3E3" fromLane="0" toLane="0" via=":F3_4_0" dir="r" state="M"/>
    <connection from="F4F3" to="F3F2" fromLane="0" toLane="0" via=":F3_5_0" dir="R" state="M"/>
    <connection from="F4F5" to="F5F6" fromLane="0" toLane="0" via=":F5_0_0" dir="L" state="M"/>
    <connection from="F4F5" to="F5E5" fromLane="0" toLane="0" via=":F5_1_0" dir="l" state="m"/>
    <connection from="F5E5" to="E5E6" fromLane="0" toLane="0" via=":E5_9_0" dir="r" state="M"/>
    <connection from="F5E5" to="E5D5" fromLane="0" toLane="0" via=":E5_10_0" dir="s" state="M"/>
    <connection from="F5E5" to="E5E4" fromLane="0" toLane="0" via=":E5_11_0" dir="l" state="m"/>
    <connection from="F5F4" to="F4E4" fromLane="0" toLane="0" via=":F4_4_0" dir="r" state="M"/>
    <connection from="F5F4" to="F4F3" fromLane="0" toLane="0" via=":F4_5_0" dir="R" state="M"/>
    <connection from="F5F6" to="F6F7" fromLane="0" toLane="0" via=":F6_4_0" dir="L" state="M"/>
    <connection from="F5F6" to="F6E6" fromLane="0" toLane="0" via=":F6_5_0" dir="l" state="m"/>
    <connection from="F6E6" to="E6E7" fromLane="0" toLane="0" via=":E6_6_0" dir="r" state="M"/>
    <connection from="F6E6" to="E6D6" fromLane="0" toLane="0" via=":E6_7_0" dir="s" state="M"/>
    <connection from="F6E6" to="E6E5" fromLane="0" toLane="0" via=":E6_8_0" dir="l" state="m"/>
    <connection from="F6F5" to="F5E5" fromLane="0" toLane="0" via=":F5_4_0" dir="r" state="M"/>
    <connection from="F6F5" to="F5F4" fromLane="0" toLane="0" via=":F5_5_0" dir="R" state="M"/>
    <connection from="F6F7" to="F7F8" fromLane="0" toLane="0" via=":F7_4_0" dir="L" state="M"/>
    <connection from="F6F7" to="F7E7" fromLane="0" toLane="0" via=":F7_5_0" dir="l" state="m"/>
    <connection from="F7E7" to="E7E8" fromLane="0" toLane="0" via=":E7_6_0" dir="r" state="M"/>
    <connection from="F7E7" to="E7D7" fromLane="0" toLane="0" via=":E7_7_0" dir="s" state="M"/>
    <connection from="F7E7" to="E7E6" fromLane="0" toLane="0" via=":E7_8_0" dir="l" state="m"/>
    <connection from="F7F6" to="F6E6" fromLane="0" toLane="0" via=":F6_2_0" dir="r" state="M"/>
    <connection from="F7F6" to="F6F5" fromLane="0" toLane="0" via=":F6_3_0" dir="R" state="M"/>
    <connection from="F7F8" to="F8F1" fromLane="0" toLane="0" via=":F8_2_0" dir="L" state="M"/>
    <connection from="F7F8" to="F8E8" fromLane="0" toLane="0" via=":F8_3_0" dir="l" state="m"/>
    <connection from="F8E8" to="E8E1" fromLane="0" toLane="0" via=":E8_3_0" dir="r" state="M"/>
    <connection from="F8E8" to="E8D8" fromLane="0" toLane="0" via=":E8_4_0" dir="s" state="M"/>
    <connection from="F8E8" to="E8E7" fromLane="0" toLane="0" via=":E8_5_0" dir="l" state="m"/>
    <connection from="F8F1" to="F1F2" fromLane="0" toLane="0" via=":F1_0_0" dir="L" state="M"/>
    <connection from="F8F1" to="F1E1" fromLane="0" toLane="0" via=":F1_1_0" dir="l" state="m"/>
    <connection from="F8F7" to="F7E7" fromLane="0" toLane="0" via=":F7_2_0" dir="r" state="M"/>
    <connection from="F8F7" to="F7F6" fromLane="0" toLane="0" via=":F7_3_0" dir="R" state="M"/>

    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1C1" fromLane="0" toLane="0" via=":B1_6_0" dir="l" state="m"/>
    <connection from=":B1_6" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2C2" fromLane="0" toLane="0" via=":B2_6_0" dir="l" state="m"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_0" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_2" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_3" to="B3B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3C3" fromLane="0" toLane="0" via=":B3_6_0" dir="l" state="m"/>
    <connection from=":B3_6" to="B3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_2" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="0" via=":B4_6_0" dir="l" state="m"/>
    <connection from=":B4_6" to="B4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_4" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_5" to="B4B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_0" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_2" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_3" to="B5C5" fromLane="0" toLane="0" via=":B5_6_0" dir="l" state="m"/>
    <connection from=":B5_6" to="B5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_4" to="B5B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_5" to="B5B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_0" to="B6B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_1" to="B6C6" fromLane="0" toLane="0" via=":B6_6_0" dir="l" state="m"/>
    <connection from=":B6_6" to="B6C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_2" to="B6B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_3" to="B6B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_4" to="B6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_5" to="B6B7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B7_0" to="B7B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_1" to="B7C7" fromLane="0" toLane="0" via=":B7_6_0" dir="l" state="m"/>
    <connection from=":B7_6" to="B7C7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B7_2" to="B7B8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_3" to="B7B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B7_4" to="B7C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_5" to="B7B8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B8_0" to="B8B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B8_1" to="B8C8" fromLane="0" toLane="0" via=":B8_6_0" dir="l" state="m"/>
    <connection from=":B8_6" to="B8C8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B8_2" to="B8B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B8_3" to="B8B7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B8_4" to="B8C8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B8_5" to="B8B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_2" to="C1C8" fromLane="0" toLane="0" via=":C1_12_0" dir="l" state="m"/>
    <connection from=":C1_12" to="C1C8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_6" to="C1C8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_8" to="C1C2" fromLane="0" toLane="0" via=":C1_13_0" dir="l" state="m"/>
    <connection from=":C1_13" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_9" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_10" to="C1C8" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C1_11" to="C1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="0" via=":C2_12_0" dir="l" state="m"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_6" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_7" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_8" to="C2C3" fromLane="0" toLane="0" via=":C2_13_0" dir="l" state="m"/>
    <connection from=":C2_13" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_9" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_10" to="C2C1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C2_11" to="C2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_0" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_2" to="C3C2" fromLane="0" toLane="0" via=":C3_12_0" dir="l" state="m"/>
    <connection from=":C3_12" to="C3C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_4" to="C3C4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_6" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_7" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_8" to="C3C4" fromLane="0" toLane="0" via=":C3_13_0" dir="l" state="m"/>
    <connection from=":C3_13" to="C3C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_9" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_10" to="C3C2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C3_11" to="C3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_0" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C4_2" to="C4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_3" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_4" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_5" to="C4C5" fromLane="0" toLane="0" via=":C4_12_0" dir="l" state="m"/>
    <connection from=":C4_12" to="C4C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_6" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_7" to="C4C3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C4_8" to="C4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_9" to="C4C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_10" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_11" to="C4C3" fromLane="0" toLane="0" via=":C4_13_0" dir="l" state="m"/>
    <connection from=":C4_13" to="C4C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_0" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5C6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C5_2" to="C5B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_3" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_4" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_5" to="C5C6" fromLane="0" toLane="0" via=":C5_12_0" dir="l" state="m"/>
    <connection from=":C5_12" to="C5C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_6" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_7" to="C5C4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C5_8" to="C5D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_9" to="C5C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_10" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_11" to="C5C4" fromLane="0" toLane="0" via=":C5_13_0" dir="l" state="m"/>
    <connection from=":C5_13" to="C5C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_0" to="C6C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_1" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_2" to="C6C7" fromLane="0" toLane="0" via=":C6_12_0" dir="l" state="m"/>
    <connection from=":C6_12" to="C6C7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_3" to="C6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_4" to="C6C5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C6_5" to="C6D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_6" to="C6C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_7" to="C6B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_8" to="C6C5" fromLane="0" toLane="0" via=":C6_13_0" dir="l" state="m"/>
    <connection from=":C6_13" to="C6C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_9" to="C6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_10" to="C6C7" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C6_11" to="C6B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_0" to="C7C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_1" to="C7D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_2" to="C7C8" fromLane="0" toLane="0" via=":C7_12_0" dir="l" state="m"/>
    <connection from=":C7_12" to="C7C8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_3" to="C7B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_4" to="C7C6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C7_5" to="C7D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_6" to="C7C8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_7" to="C7B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_8" to="C7C6" fromLane="0" toLane="0" via=":C7_13_0" dir="l" state="m"/>
    <connection from=":C7_13" to="C7C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_9" to="C7D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_10" to="C7C8" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C7_11" to="C7B7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C8_0" to="C8B8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C8_1" to="C8C7" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C8_2" to="C8D8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C8_3" to="C8C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C8_4" to="C8B8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_5" to="C8C7" fromLane="0" toLane="0" via=":C8_12_0" dir="l" state="m"/>
    <connection from=":C8_12" to="C8C7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C8_6" to="C8D8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C8_7" to="C8C1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C8_8" to="C8B8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C8_9" to="C8C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C8_10" to="C8D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_11" to="C8C1" fromLane="0" toLane="0" via=":C8_13_0" dir="l" state="m"/>
    <connection from=":C8_13" to="C8C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_0" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_2" to="D1D8" fromLane="0" toLane="0" via=":D1_12_0" dir="l" state="m"/>
    <connection from=":D1_12" to="D1D8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_3" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_6" to="D1D8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_7" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_8" to="D1D2" fromLane="0" toLane="0" via=":D1_13_0" dir="l" state="m"/>
    <connection from=":D1_13" to="D1D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_9" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_10" to="D1D8" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D1_11" to="D1E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_0" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_2" to="D2D1" fromLane="0" toLane="0" via=":D2_12_0" dir="l" state="m"/>
    <connection from=":D2_12" to="D2D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_6" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_7" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_8" to="D2D3" fromLane="0" toLane="0" via=":D2_13_0" dir="l" state="m"/>
    <connection from=":D2_13" to="D2D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_9" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_10" to="D2D1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D2_11" to="D2E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_0" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_2" to="D3D2" fromLane="0" toLane="0" via=":D3_12_0" dir="l" state="m"/>
    <connection from=":D3_12" to="D3D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_3" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_4" to="D3D4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_6" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_7" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_8" to="D3D4" fromLane="0" toLane="0" via=":D3_13_0" dir="l" state="m"/>
    <connection from=":D3_13" to="D3D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_9" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_10" to="D3D2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D3_11" to="D3E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_0" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D4_2" to="D4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_3" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_4" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_5" to="D4D5" fromLane="0" toLane="0" via=":D4_12_0" dir="l" state="m"/>
    <connection from=":D4_12" to="D4D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_6" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_7" to="D4D3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D4_8" to="D4E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_9" to="D4D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_10" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_11" to="D4D3" fromLane="0" toLane="0" via=":D4_13_0" dir="l" state="m"/>
    <connection from=":D4_13" to="D4D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_0" to="D5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_1" to="D5D6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D5_2" to="D5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_3" to="D5D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_4" to="D5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_5" to="D5D6" fromLane="0" toLane="0" via=":D5_12_0" dir="l" state="m"/>
    <connection from=":D5_12" to="D5D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_6" to="D5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_7" to="D5D4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D5_8" to="D5E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_9" to="D5D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_10" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_11" to="D5D4" fromLane="0" toLane="0" via=":D5_13_0" dir="l" state="m"/>
    <connection from=":D5_13" to="D5D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_0" to="D6D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_1" to="D6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_2" to="D6D7" fromLane="0" toLane="0" via=":D6_12_0" dir="l" state="m"/>
    <connection from=":D6_12" to="D6D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_3" to="D6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_4" to="D6D5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D6_5" to="D6E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_6" to="D6D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_7" to="D6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_8" to="D6D5" fromLane="0" toLane="0" via=":D6_13_0" dir="l" state="m"/>
    <connection from=":D6_13" to="D6D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_9" to="D6E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_10" to="D6D7" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D6_11" to="D6C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D7_0" to="D7D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_1" to="D7E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_2" to="D7D8" fromLane="0" toLane="0" via=":D7_12_0" dir="l" state="m"/>
    <connection from=":D7_12" to="D7D8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D7_3" to="D7C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_4" to="D7D6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D7_5" to="D7E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D7_6" to="D7D8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_7" to="D7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_8" to="D7D6" fromLane="0" toLane="0" via=":D7_13_0" dir="l" state="m"/>
    <connection from=":D7_13" to="D7D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D7_9" to="D7E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_10" to="D7D8" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D7_11" to="D7C7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D8_0" to="D8C8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_1" to="D8D7" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D8_2" to="D8E8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D8_3" to="D8D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_4" to="D8C8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D8_5" to="D8D7" fromLane="0" toLane="0" via=":D8_12_0" dir="l" state="m"/>
    <connection from=":D8_12" to="D8D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D8_6" to="D8E8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_7" to="D8D1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D8_8" to="D8C8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D8_9" to="D8D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_10" to="D8E8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D8_11" to="D8D1" fromLane="0" toLane="0" via=":D8_13_0" dir="l" state="m"/>
    <connection from=":D8_13" to="D8D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_0" to="E1E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_2" to="E1E8" fromLane="0" toLane="0" via=":E1_12_0" dir="l" state="m"/>
    <connection from=":E1_12" to="E1E8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_3" to="E1F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_4" to="E1E2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_6" to="E1E8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_7" to="E1F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_8" to="E1E2" fromLane="0" toLane="0" via=":E1_13_0" dir="l" state="m"/>
    <connection from=":E1_13" to="E1E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_9" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_10" to="E1E8" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E1_11" to="E1F1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_0" to="E2E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_2" to="E2E1" fromLane="0" toLane="0" via=":E2_12_0" dir="l" state="m"/>
    <connection from=":E2_12" to="E2E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_3" to="E2F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_4" to="E2E3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_6" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_7" to="E2F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_8" to="E2E3" fromLane="0" toLane="0" via=":E2_13_0" dir="l" state="m"/>
    <connection from=":E2_13" to="E2E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_9" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_10" to="E2E1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E2_11" to="E2F2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_0" to="E3E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_1" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_2" to="E3E2" fromLane="0" toLane="0" via=":E3_12_0" dir="l" state="m"/>
    <connection from=":E3_12" to="E3E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_3" to="E3F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_4" to="E3E4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_6" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_7" to="E3F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_8" to="E3E4" fromLane="0" toLane="0" via=":E3_13_0" dir="l" state="m"/>
    <connection from=":E3_13" to="E3E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_9" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_10" to="E3E2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E3_11" to="E3F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_0" to="E4F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_1" to="E4E5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E4_2" to="E4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_3" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_4" to="E4F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_5" to="E4E5" fromLane="0" toLane="0" via=":E4_12_0" dir="l" state="m"/>
    <connection from=":E4_12" to="E4E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_6" to="E4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_7" to="E4E3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E4_8" to="E4F4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_9" to="E4E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_10" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_11" to="E4E3" fromLane="0" toLane="0" via=":E4_13_0" dir="l" state="m"/>
    <connection from=":E4_13" to="E4E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_0" to="E5F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_1" to="E5E6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E5_2" to="E5D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_3" to="E5E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_4" to="E5F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_5" to="E5E6" fromLane="0" toLane="0" via=":E5_12_0" dir="l" state="m"/>
    <connection from=":E5_12" to="E5E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_6" to="E5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_7" to="E5E4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E5_8" to="E5F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_9" to="E5E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_10" to="E5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_11" to="E5E4" fromLane="0" toLane="0" via=":E5_13_0" dir="l" state="m"/>
    <connection from=":E5_13" to="E5E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_0" to="E6E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_1" to="E6F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_2" to="E6E7" fromLane="0" toLane="0" via=":E6_12_0" dir="l" state="m"/>
    <connection from=":E6_12" to="E6E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_3" to="E6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_4" to="E6E5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E6_5" to="E6F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_6" to="E6E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_7" to="E6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_8" to="E6E5" fromLane="0" toLane="0" via=":E6_13_0" dir="l" state="m"/>
    <connection from=":E6_13" to="E6E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_9" to="E6F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_10" to="E6E7" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E6_11" to="E6D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_0" to="E7E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_1" to="E7F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_2" to="E7E8" fromLane="0" toLane="0" via=":E7_12_0" dir="l" state="m"/>
    <connection from=":E7_12" to="E7E8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_3" to="E7D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_4" to="E7E6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E7_5" to="E7F7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_6" to="E7E8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_7" to="E7D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_8" to="E7E6" fromLane="0" toLane="0" via=":E7_13_0" dir="l" state="m"/>
    <connection from=":E7_13" to="E7E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_9" to="E7F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_10" to="E7E8" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E7_11" to="E7D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E8_0" to="E8D8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_1" to="E8E7" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E8_2" to="E8F8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E8_3" to="E8E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_4" to="E8D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E8_5" to="E8E7" fromLane="0" toLane="0" via=":E8_12_0" dir="l" state="m"/>
    <connection from=":E8_12" to="E8E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E8_6" to="E8F8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_7" to="E8E1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E8_8" to="E8D8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E8_9" to="E8E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_10" to="E8F8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E8_11" to="E8E1" fromLane="0" toLane="0" via=":E8_13_0" dir="l" state="m"/>
    <connection from=":E8_13" to="E8E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F1_0" to="F1F2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":F1_1" to="F1E1" fromLane="0" toLane="0" via=":F1_6_0" dir="l" state="m"/>
    <connection from=":F1_6" to="F1E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F1_2" to="F1F8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_3" to="F1F2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F1_4" to="F1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_5" to="F1F8" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":F2_0" to="F2F3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":F2_1" to="F2E2" fromLane="0" toLane="0" via=":F2_6_0" dir="l" state="m"/>
    <connection from=":F2_6" to="F2E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_2" to="F2F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_3" to="F2F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_4" to="F2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_5" to="F2F1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":F3_0" to="F3F4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":F3_1" to="F3E3" fromLane="0" toLane="0" via=":F3_6_0" dir="l" state="m"/>
    <connection from=":F3_6" to="F3E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_2" to="F3F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_3" to="F3F4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_4" to="F3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_5" to="F3F2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":F4_0" to="F4F5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":F4_1" to="F4E4" fromLane="0" toLane="0" via=":F4_6_0" dir="l" state="m"/>
    <connection from=":F4_6" to="F4E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_2" to="F4F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_3" to="F4F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_4" to="F4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_5" to="F4F3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":F5_0" to="F5F6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":F5_1" to="F5E5" fromLane="0" toLane="0" via=":F5_6_0" dir="l" state="m"/>
    <connection from=":F5_6" to="F5E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_2" to="F5F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_3" to="F5F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_4" to="F5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_5" to="F5F4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":F6_0" to="F6F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_1" to="F6F7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F6_2" to="F6E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_3" to="F6F5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":F6_4" to="F6F7" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":F6_5" to="F6E6" fromLane="0" toLane="0" via=":F6_6_0" dir="l" state="m"/>
    <connection from=":F6_6" to="F6E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F7_0" to="F7F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_1" to="F7F8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F7_2" to="F7E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_3" to="F7F6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":F7_4" to="F7F8" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":F7_5" to="F7E7" fromLane="0" toLane="0" via=":F7_6_0" dir="l" state="m"/>
    <connection from=":F7_6" to="F7E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F8_0" to="F8E8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F8_1" to="F8F7" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":F8_2" to="F8F1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":F8_3" to="F8E8" fromLane="0" toLane="0" via=":F8_6_0" dir="l" state="m"/>
    <connection from=":F8_6" to="F8E8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F8_4" to="F8F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F8_5" to="F8F1" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
