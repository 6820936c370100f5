<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22 13:50:41.445361 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="grid.net.xml"/>
    <output-trip-file value="grid.trips.xml"/>
    <route-file value="grid.rou.xml"/>
    <seed value="7"/>
    <end value="40.0"/>
    <period value="0.5"/>
</configuration>
-->

<!-- generated on 2026-12-22T13:50:41.430507+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="grid.net.xml"/>
        <route-files value="grid.trips.xml"/>
    </input>

    <output>
        <output-file value="grid.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</duarouterConfiguration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="0" depart="0.00">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="1" depart="0.50">
        <route edges="F6G6 G6G7 G7G8 G8F8 F8E8 E8D8 D8C8 C8B8 B8A8 A8A7 A7A6"/>
    </vehicle>
    <vehicle id="2" depart="1.00">
        <route edges="E7D7 D7D6 D6D5 D5D4 D4D3 D3D2"/>
    </vehicle>
    <vehicle id="3" depart="1.50">
        <route edges="A5B5 B5B6 B6C6 C6D6 D6E6 E6E5 E5D5"/>
    </vehicle>
    <vehicle id="4" depart="2.00">
        <route edges="A3B3 B3C3 C3D3 D3D4 D4D5 D5D6 D6D7 D7D8 D8C8"/>
    </vehicle>
    <vehicle id="5" depart="2.50">
        <route edges="A7A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="6" depart="3.00">
        <route edges="D7D8 D8E8 E8F8 F8G8 G8G7 G7G6 G6G5 G5G4 G4G3 G3G2 G2H2 H2H3"/>
    </vehicle>
    <vehicle id="7" depart="3.50">
        <route edges="B2C2 C2D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="8" depart="4.00">
        <route edges="F5E5 E5E4 E4E3 E3F3 F3G3 G3H3 H3I3 I3I2"/>
    </vehicle>
    <vehicle id="9" depart="4.50">
        <route edges="F1F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5D6"/>
    </vehicle>
    <vehicle id="10" depart="5.00">
        <route edges="I6I5 I5H5 H5G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4B4"/>
    </vehicle>
    <vehicle id="11" depart="5.50">
        <route edges="H4I4 I4I5 I5I6 I6H6 H6G6 G6F6 F6E6 E6D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="12" depart="6.00">
        <route edges="B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="13" depart="6.50">
        <route edges="C7C8 C8D8 D8E8 E8F8 F8G8 G8H8 H8H7 H7H6 H6H5 H5H4 H4H3 H3H2 H2H1 H1I1"/>
    </vehicle>
    <vehicle id="14" depart="7.00">
        <route edges="B7A7 A7A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="15" depart="7.50">
        <route edges="F6E6 E6D6 D6D5 D5D4 D4D3 D3E3"/>
    </vehicle>
    <vehicle id="16" depart="8.00">
        <route edges="E7F7 F7F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A7"/>
    </vehicle>
    <vehicle id="17" depart="8.50">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="18" depart="9.00">
        <route edges="G0F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6D7 D7E7"/>
    </vehicle>
    <vehicle id="19" depart="9.50">
        <route edges="C8B8 B8B7 B7B6 B6B5 B5B4 B4B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="20" depart="10.00">
        <route edges="E1D1 D1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6C7 C7B7"/>
    </vehicle>
    <vehicle id="21" depart="10.50">
        <route edges="G8H8 H8H7 H7H6 H6H5 H5H4 H4H3 H3H2 H2G2 G2G1 G1H1"/>
    </vehicle>
    <vehicle id="22" depart="11.00">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="23" depart="11.50">
        <route edges="E6E5 E5F5 F5G5 G5H5 H5H6 H6G6"/>
    </vehicle>
    <vehicle id="24" depart="12.00">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="25" depart="12.50">
        <route edges="I6I7 I7I8 I8H8 H8G8 G8F8 F8E8 E8D8 D8C8 C8C7 C7C6 C6C5 C5C4 C4C3 C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="26" depart="13.00">
        <route edges="D7C7 C7C8 C8D8 D8E8 E8F8 F8G8 G8G7 G7G6 G6F6"/>
    </vehicle>
    <vehicle id="27" depart="13.50">
        <route edges="B4C4 C4D4 D4D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="28" depart="14.00">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4F5 F5F6 F6F7 F7F8 F8E8"/>
    </vehicle>
    <vehicle id="29" depart="14.50">
        <route edges="G6G7 G7F7 F7F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="30" depart="15.00">
        <route edges="H6G6 G6G7 G7G8 G8F8 F8E8 E8D8 D8C8 C8B8"/>
    </vehicle>
    <vehicle id="31" depart="15.50">
        <route edges="G1G2 G2G3 G3F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="32" depart="16.00">
        <route edges="F1G1 G1G2 G2F2 F2E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="33" depart="16.50">
        <route edges="H3H2 H2G2 G2G3 G3H3 H3I3 I3I2"/>
    </vehicle>
    <vehicle id="34" depart="17.00">
        <route edges="E2E3 E3E4 E4E5 E5E6 E6E7 E7F7 F7G7"/>
    </vehicle>
    <vehicle id="35" depart="17.50">
        <route edges="A6A5 A5A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="36" depart="18.00">
        <route edges="F6F7 F7G7 G7H7 H7I7 I7I8 I8H8"/>
    </vehicle>
    <vehicle id="37" depart="18.50">
        <route edges="H2G2 G2F2 F2E2 E2D2 D2C2 C2C3 C3C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="38" depart="19.00">
        <route edges="D4E4 E4F4 F4F5 F5F6 F6F7 F7F8 F8E8"/>
    </vehicle>
    <vehicle id="39" depart="19.50">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="40" depart="20.00">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="41" depart="20.50">
        <route edges="A5B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6H6"/>
    </vehicle>
    <vehicle id="42" depart="21.00">
        <route edges="B3B2 B2A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="43" depart="21.50">
        <route edges="D5C5 C5C4 C4D4 D4E4 E4F4 F4G4 G4H4 H4H5 H5H6"/>
    </vehicle>
    <vehicle id="44" depart="22.00">
        <route edges="A8A7 A7A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0"/>
    </vehicle>
    <vehicle id="45" depart="22.50">
        <route edges="E8D8 D8D7 D7D6 D6E6 E6F6 F6G6 G6H6 H6H7"/>
    </vehicle>
    <vehicle id="46" depart="23.00">
        <route edges="H1I1 I1I2 I2I3 I3I4 I4I5 I5H5 H5G5"/>
    </vehicle>
    <vehicle id="47" depart="23.50">
        <route edges="C5C6 C6D6 D6E6"/>
    </vehicle>
    <vehicle id="48" depart="24.00">
        <route edges="D2E2 E2F2 F2G2 G2H2 H2H3 H3H4 H4H5 H5H6 H6H7"/>
    </vehicle>
    <vehicle id="49" depart="24.50">
        <route edges="I4I3 I3H3 H3G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="50" depart="25.00">
        <route edges="B6B7 B7C7 C7C6 C6C5 C5C4 C4C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="51" depart="25.50">
        <route edges="C2C1 C1D1 D1D2 D2D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="52" depart="26.00">
        <route edges="F2F1 F1E1 E1D1 D1D2 D2D3 D3D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="53" depart="26.50">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6D7 D7C7"/>
    </vehicle>
    <vehicle id="54" depart="27.00">
        <route edges="D3D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0F0 F0G0"/>
    </vehicle>
    <vehicle id="55" depart="27.50">
        <route edges="I4H4 H4H3 H3H2 H2H1 H1G1 G1F1"/>
    </vehicle>
    <vehicle id="56" depart="28.00">
        <route edges="E5E6 E6F6 F6F5 F5F4 F4F3"/>
    </vehicle>
    <vehicle id="57" depart="28.50">
        <route edges="F8G8 G8G7 G7G6 G6G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="58" depart="29.00">
        <route edges="H7I7 I7I6 I6H6 H6G6 G6G7 G7G8"/>
    </vehicle>
    <vehicle id="59" depart="29.50">
        <route edges="H5I5 I5I4 I4I3 I3I2 I2I1 I1I0 I0H0 H0G0"/>
    </vehicle>
    <vehicle id="60" depart="30.00">
        <route edges="D5D4 D4C4 C4C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="61" depart="30.50">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="62" depart="31.00">
        <route edges="A6A5 A5B5 B5B4 B4A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="63" depart="31.50">
        <route edges="C0C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="64" depart="32.00">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="65" depart="32.50">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4B4 B4C4"/>
    </vehicle>
    <vehicle id="66" depart="33.00">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="67" depart="33.50">
        <route edges="A2B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5H5 H5I5"/>
    </vehicle>
    <vehicle id="68" depart="34.00">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4B5"/>
    </vehicle>
    <vehicle id="69" depart="34.50">
        <route edges="C3C4 C4D4 D4D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="70" depart="35.00">
        <route edges="D3C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="71" depart="35.50">
        <route edges="H4G4 G4G5 G5G6 G6G7 G7H7 H7I7 I7I8 I8H8"/>
    </vehicle>
    <vehicle id="72" depart="36.00">
        <route edges="E2D2 D2D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="73" depart="36.50">
        <route edges="A8B8 B8B7 B7B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="74" depart="37.00">
        <route edges="D1D2 D2C2 C2C3 C3C4 C4C5"/>
    </vehicle>
    <vehicle id="75" depart="37.50">
        <route edges="H2H3 H3H4 H4H5 H5G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="76" depart="38.00">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3H3 H3I3 I3I4"/>
    </vehicle>
    <vehicle id="77" depart="38.50">
        <route edges="E6E7 E7D7 D7D6 D6D5 D5D4 D4C4 C4B4 B4B5"/>
    </vehicle>
    <vehicle id="78" depart="39.00">
        <route edges="E7E8 E8D8 D8C8 C8B8 B8A8 A8A7 A7A6 A6A5 A5A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="79" depart="39.50">
        <route edges="E6E7 E7F7 F7G7 G7H7 H7I7 I7I6 I6I5"/>
    </vehicle>
</routes>
