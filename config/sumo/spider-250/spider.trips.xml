<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22 12:56:38.721973 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="spider.net.xml"/>
    <output-trip-file value="spider.trips.xml"/>
    <route-file value="spider.rou.xml"/>
    <seed value="7"/>
    <end value="40.0"/>
    <period value="0.5"/>
</configuration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <trip id="0" depart="0.00" from="C6C7" to="B8B1"/>
    <trip id="1" depart="0.50" from="E2E1" to="B4B5"/>
    <trip id="2" depart="1.00" from="D6D5" to="C8B8"/>
    <trip id="3" depart="1.50" from="B3C3" to="D5D4"/>
    <trip id="4" depart="2.00" from="B2C2" to="D2D3"/>
    <trip id="5" depart="2.50" from="B4B5" to="B5B6"/>
    <trip id="6" depart="3.00" from="D2D1" to="E8F8"/>
    <trip id="7" depart="3.50" from="B6C6" to="C3B3"/>
    <trip id="8" depart="4.00" from="E1E8" to="F6F5"/>
    <trip id="9" depart="4.50" from="D7E7" to="D1D2"/>
    <trip id="10" depart="5.00" from="F7F8" to="B3B2"/>
    <trip id="11" depart="5.50" from="F2E2" to="C5C4"/>
    <trip id="12" depart="6.00" from="B7C7" to="B6B7"/>
    <trip id="13" depart="6.50" from="C6B6" to="E8E1"/>
    <trip id="14" depart="7.00" from="C1C8" to="D7E7"/>
    <trip id="15" depart="7.50" from="E2D2" to="C8C1"/>
    <trip id="16" depart="8.00" from="D6D7" to="B4B3"/>
    <trip id="17" depart="8.50" from="B3C3" to="C2C1"/>
    <trip id="18" depart="9.00" from="E3E2" to="D2D1"/>
    <trip id="19" depart="9.50" from="C6C5" to="D8C8"/>
    <trip id="20" depart="10.00" from="D3D2" to="C5D5"/>
    <trip id="21" depart="10.50" from="E7E8" to="E4D4"/>
    <trip id="22" depart="11.00" from="C3D3" to="D7D8"/>
    <trip id="23" depart="11.50" from="D5E5" to="F3E3"/>
    <trip id="24" depart="12.00" from="E5E4" to="C5C4"/>
    <trip id="25" depart="12.50" from="F8E8" to="B6C6"/>
    <trip id="26" depart="13.00" from="D2C2" to="E6E5"/>
    <trip id="27" depart="13.50" from="B8B1" to="D4D5"/>
    <trip id="28" depart="14.00" from="B2C2" to="E3D3"/>
    <trip id="29" depart="14.50" from="E6E7" to="D7D8"/>
    <trip id="30" depart="15.00" from="F3E3" to="C6C5"/>
    <trip id="31" depart="15.50" from="E4D4" to="D8D1"/>
    <trip id="32" depart="16.00" from="D7E7" to="D3D2"/>
    <trip id="33" depart="16.50" from="F1E1" to="F6F5"/>
    <trip id="34" depart="17.00" from="D4C4" to="E2F2"/>
    <trip id="35" depart="17.50" from="B3C3" to="E4E3"/>
    <trip id="36" depart="18.00" from="E2E1" to="F8F7"/>
    <trip id="37" depart="18.50" from="E8E7" to="C5B5"/>
    <trip id="38" depart="19.00" from="C8D8" to="E3D3"/>
    <trip id="39" depart="19.50" from="B2B1" to="D3D4"/>
    <trip id="40" depart="20.00" from="C1B1" to="B6B7"/>
    <trip id="41" depart="20.50" from="B3C3" to="E6E7"/>
    <trip id="42" depart="21.00" from="B7B6" to="C3D3"/>
    <trip id="43" depart="21.50" from="D1C1" to="F2F3"/>
    <trip id="44" depart="22.00" from="B4C4" to="D3C3"/>
    <trip id="45" depart="22.50" from="D6E6" to="F3F2"/>
    <trip id="46" depart="23.00" from="E8E1" to="F2F1"/>
    <trip id="47" depart="23.50" from="C5B5" to="D1E1"/>
    <trip id="48" depart="24.00" from="C7D7" to="F3F2"/>
    <trip id="49" depart="24.50" from="F6F7" to="B8B1"/>
    <trip id="50" depart="25.00" from="C1C2" to="C3C2"/>
    <trip id="51" depart="25.50" from="C3C2" to="D4D3"/>
    <trip id="52" depart="26.00" from="D8C8" to="C4C3"/>
    <trip id="53" depart="26.50" from="B1B2" to="D2C2"/>
    <trip id="54" depart="27.00" from="C8C1" to="D7D6"/>
    <trip id="55" depart="27.50" from="F6F7" to="E3F3"/>
    <trip id="56" depart="28.00" from="D5D6" to="E1D1"/>
    <trip id="57" depart="28.50" from="E3E2" to="B3B4"/>
    <trip id="58" depart="29.00" from="F4E4" to="E7D7"/>
    <trip id="59" depart="29.50" from="F2F3" to="E7E8"/>
    <trip id="60" depart="30.00" from="D1C1" to="D1D2"/>
    <trip id="61" depart="30.50" from="B5C5" to="E1F1"/>
    <trip id="62" depart="31.00" from="B3C3" to="B4B3"/>
    <trip id="63" depart="31.50" from="C2C3" to="B8C8"/>
    <trip id="64" depart="32.00" from="C7B7" to="B3B4"/>
    <trip id="65" depart="32.50" from="B1B2" to="B8B1"/>
    <trip id="66" depart="33.00" from="B5C5" to="C8B8"/>
    <trip id="67" depart="33.50" from="B2B1" to="F2F3"/>
    <trip id="68" depart="34.00" from="E1D1" to="B8B1"/>
    <trip id="69" depart="34.50" from="C4B4" to="C7C8"/>
    <trip id="70" depart="35.00" from="C8B8" to="B6C6"/>
    <trip id="71" depart="35.50" from="F1F8" to="F8F7"/>
    <trip id="72" depart="36.00" from="D3E3" to="D4D3"/>
    <trip id="73" depart="36.50" from="B5B4" to="B5C5"/>
    <trip id="74" depart="37.00" from="C7C6" to="C4C5"/>
    <trip id="75" depart="37.50" from="E8F8" to="B8C8"/>
    <trip id="76" depart="38.00" from="B2B1" to="F6F5"/>
    <trip id="77" depart="38.50" from="D6C6" to="B8B1"/>
    <trip id="78" depart="39.00" from="D6D7" to="B2B1"/>
    <trip id="79" depart="39.50" from="D6C6" to="F7F8"/>
</routes>
