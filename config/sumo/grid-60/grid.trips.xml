<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22 13:50:41.310282 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="grid.net.xml"/>
    <output-trip-file value="grid.trips.xml"/>
    <route-file value="grid.rou.xml"/>
    <seed value="7"/>
    <end value="40.0"/>
    <period value="0.5"/>
</configuration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <trip id="0" depart="0.00" from="D0C0" to="B4C4"/>
    <trip id="1" depart="0.50" from="F6G6" to="A7A6"/>
    <trip id="2" depart="1.00" from="E7D7" to="D3D2"/>
    <trip id="3" depart="1.50" from="A5B5" to="E5D5"/>
    <trip id="4" depart="2.00" from="A3B3" to="D8C8"/>
    <trip id="5" depart="2.50" from="A7A6" to="B0B1"/>
    <trip id="6" depart="3.00" from="D7D8" to="H2H3"/>
    <trip id="7" depart="3.50" from="B2C2" to="C1C2"/>
    <trip id="8" depart="4.00" from="F5E5" to="I3I2"/>
    <trip id="9" depart="4.50" from="F1F2" to="D5D6"/>
    <trip id="10" depart="5.00" from="I6I5" to="A4B4"/>
    <trip id="11" depart="5.50" from="H4I4" to="C6C5"/>
    <trip id="12" depart="6.00" from="B4B3" to="B2B1"/>
    <trip id="13" depart="6.50" from="C7C8" to="H1I1"/>
    <trip id="14" depart="7.00" from="B7A7" to="F1G1"/>
    <trip id="15" depart="7.50" from="F6E6" to="D3E3"/>
    <trip id="16" depart="8.00" from="E7F7" to="A6A7"/>
    <trip id="17" depart="8.50" from="A6A5" to="C0B0"/>
    <trip id="18" depart="9.00" from="G0F0" to="D7E7"/>
    <trip id="19" depart="9.50" from="C8B8" to="F2E2"/>
    <trip id="20" depart="10.00" from="E1D1" to="C7B7"/>
    <trip id="21" depart="10.50" from="G8H8" to="G1H1"/>
    <trip id="22" depart="11.00" from="C3B3" to="F1F0"/>
    <trip id="23" depart="11.50" from="E6E5" to="H6G6"/>
    <trip id="24" depart="12.00" from="G4F4" to="C6B6"/>
    <trip id="25" depart="12.50" from="I6I7" to="B2B3"/>
    <trip id="26" depart="13.00" from="D7C7" to="G6F6"/>
    <trip id="27" depart="13.50" from="B4C4" to="E3E4"/>
    <trip id="28" depart="14.00" from="A4A3" to="F8E8"/>
    <trip id="29" depart="14.50" from="G6G7" to="F1F0"/>
    <trip id="30" depart="15.00" from="H6G6" to="C8B8"/>
    <trip id="31" depart="15.50" from="G1G2" to="F2G2"/>
    <trip id="32" depart="16.00" from="F1G1" to="E1E0"/>
    <trip id="33" depart="16.50" from="H3H2" to="I3I2"/>
    <trip id="34" depart="17.00" from="E2E3" to="F7G7"/>
    <trip id="35" depart="17.50" from="A6A5" to="G2F2"/>
    <trip id="36" depart="18.00" from="F6F7" to="I8H8"/>
    <trip id="37" depart="18.50" from="H2G2" to="C5D5"/>
    <trip id="38" depart="19.00" from="D4E4" to="F8E8"/>
    <trip id="39" depart="19.50" from="A2A3" to="E1E2"/>
    <trip id="40" depart="20.00" from="B6A6" to="B2B1"/>
    <trip id="41" depart="20.50" from="A5B5" to="G6H6"/>
    <trip id="42" depart="21.00" from="B3B2" to="C3C2"/>
    <trip id="43" depart="21.50" from="D5C5" to="H5H6"/>
    <trip id="44" depart="22.00" from="A8A7" to="E0F0"/>
    <trip id="45" depart="22.50" from="E8D8" to="H6H7"/>
    <trip id="46" depart="23.00" from="H1I1" to="H5G5"/>
    <trip id="47" depart="23.50" from="C5C6" to="D6E6"/>
    <trip id="48" depart="24.00" from="D2E2" to="H6H7"/>
    <trip id="49" depart="24.50" from="I4I3" to="B4C4"/>
    <trip id="50" depart="25.00" from="B6B7" to="C2B2"/>
    <trip id="51" depart="25.50" from="C2C1" to="E3E2"/>
    <trip id="52" depart="26.00" from="F2F1" to="C4C3"/>
    <trip id="53" depart="26.50" from="A0B0" to="D7C7"/>
    <trip id="54" depart="27.00" from="D3D4" to="F0G0"/>
    <trip id="55" depart="27.50" from="I4H4" to="G1F1"/>
    <trip id="56" depart="28.00" from="E5E6" to="F4F3"/>
    <trip id="57" depart="28.50" from="F8G8" to="A5A6"/>
    <trip id="58" depart="29.00" from="H7I7" to="G7G8"/>
    <trip id="59" depart="29.50" from="H5I5" to="H0G0"/>
    <trip id="60" depart="30.00" from="D5D4" to="D5D6"/>
    <trip id="61" depart="30.50" from="B1B0" to="F5F6"/>
    <trip id="62" depart="31.00" from="A6A5" to="A6B6"/>
    <trip id="63" depart="31.50" from="C0C1" to="B5B6"/>
    <trip id="64" depart="32.00" from="D1D0" to="A5A6"/>
    <trip id="65" depart="32.50" from="A0A1" to="B4C4"/>
    <trip id="66" depart="33.00" from="B1B0" to="D3C3"/>
    <trip id="67" depart="33.50" from="A2B2" to="H5I5"/>
    <trip id="68" depart="34.00" from="F4E4" to="B4B5"/>
    <trip id="69" depart="34.50" from="C3C4" to="D2C2"/>
    <trip id="70" depart="35.00" from="D3C3" to="B2C2"/>
    <trip id="71" depart="35.50" from="H4G4" to="I8H8"/>
    <trip id="72" depart="36.00" from="E2D2" to="E3E2"/>
    <trip id="73" depart="36.50" from="A8B8" to="B1B0"/>
    <trip id="74" depart="37.00" from="D1D2" to="C4C5"/>
    <trip id="75" depart="37.50" from="H2H3" to="B5B6"/>
    <trip id="76" depart="38.00" from="A2A3" to="I3I4"/>
    <trip id="77" depart="38.50" from="E6E7" to="B4B5"/>
    <trip id="78" depart="39.00" from="E7E8" to="A2B2"/>
    <trip id="79" depart="39.50" from="E6E7" to="I6I5"/>
</routes>
