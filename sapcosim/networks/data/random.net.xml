<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T09:38:46.030055+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="plain.nod.xml"/>
        <edge-files value="plain.edg.xml"/>
    </input>

    <output>
        <output-file value="random.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <building_defaults>
        <default.junctions.radius value="1"/>
    </building_defaults>

    <junctions>
        <no-internal-links value="true"/>
        <no-turnarounds value="false"/>
        <no-turnarounds.geometry value="false"/>
        <junctions.corner-detail value="0"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="1.14,1.94,97.24,98.84" origBoundary="1.14,1.94,97.24,98.84" projParameter="!"/>

    <edge id="-e0" from="v1" to="v0" priority="-1" length="29.61">
        <lane id="-e0_0" index="0" allow="passenger" speed="13.89" length="29.61" shape="74.34,4.27 89.54,9.79"/>
        <param key="pbp.p" value="0.3827"/>
    </edge>
    <edge id="-e1" from="v7" to="v0" priority="-1" length="29.37">
        <lane id="-e1_0" index="0" allow="passenger" speed="13.89" length="29.37" shape="85.57,36.40 91.87,22.35"/>
        <param key="pbp.p" value="0.3652"/>
    </edge>
    <edge id="-e10" from="v6" to="v4" priority="-1" length="34.72">
        <lane id="-e10_0" index="0" allow="passenger" speed="13.89" length="34.72" shape="29.92,28.80 39.25,41.54"/>
        <param key="pbp.p" value="0.6727"/>
    </edge>
    <edge id="-e11" from="v11" to="v4" priority="-1" length="28.72">
        <lane id="-e11_0" index="0" allow="passenger" speed="13.89" length="28.72" shape="61.93,33.88 51.66,44.13"/>
        <param key="pbp.p" value="0.3731"/>
    </edge>
    <edge id="-e12" from="v14" to="v4" priority="-1" length="36.52">
        <lane id="-e12_0" index="0" allow="passenger" speed="13.89" length="36.52" shape="47.96,21.39 46.07,40.29"/>
        <param key="pbp.p" value="0.612"/>
    </edge>
    <edge id="-e13" from="v15" to="v4" priority="-1" length="23.29">
        <lane id="-e13_0" index="0" allow="passenger" speed="13.89" length="23.29" shape="25.14,50.94 31.94,50.01"/>
        <param key="pbp.p" value="0.5946"/>
    </edge>
    <edge id="-e14" from="v6" to="v5" priority="-1" length="25.70">
        <lane id="-e14_0" index="0" allow="passenger" speed="13.89" length="25.70" shape="17.56,27.27 8.59,32.86"/>
        <param key="pbp.p" value="0.6666"/>
    </edge>
    <edge id="-e15" from="v8" to="v5" priority="-1" length="24.76">
        <lane id="-e15_0" index="0" allow="passenger" speed="13.89" length="24.76" shape="5.20,17.06 3.74,28.11"/>
        <param key="pbp.p" value="0.692"/>
    </edge>
    <edge id="-e16" from="v15" to="v5" priority="-1" length="26.10">
        <lane id="-e16_0" index="0" allow="passenger" speed="13.89" length="26.10" shape="13.79,49.32 3.92,40.31"/>
        <param key="pbp.p" value="0.1696"/>
    </edge>
    <edge id="-e17" from="v8" to="v6" priority="-1" length="21.57">
        <lane id="-e17_0" index="0" allow="passenger" speed="13.89" length="21.57" shape="11.63,13.49 18.36,17.45"/>
        <param key="pbp.p" value="0.4935"/>
    </edge>
    <edge id="-e18" from="v13" to="v6" priority="-1" length="20.46">
        <lane id="-e18_0" index="0" allow="passenger" speed="13.89" length="20.46" shape="27.12,9.03 25.78,15.90"/>
        <param key="pbp.p" value="0.6704"/>
    </edge>
    <edge id="-e19" from="v14" to="v6" priority="-1" length="25.56">
        <lane id="-e19_0" index="0" allow="passenger" speed="13.89" length="25.56" shape="40.08,17.80 29.67,21.40"/>
        <param key="pbp.p" value="0.1955"/>
    </edge>
    <edge id="-e2" from="v11" to="v0" priority="-1" length="36.81">
        <lane id="-e2_0" index="0" allow="passenger" speed="13.89" length="36.81" shape="69.91,25.15 87.90,16.84"/>
        <param key="pbp.p" value="0.5752"/>
    </edge>
    <edge id="-e20" from="v15" to="v6" priority="-1" length="31.29">
        <lane id="-e20_0" index="0" allow="passenger" speed="13.89" length="31.29" shape="19.44,45.58 20.59,31.44"/>
        <param key="pbp.p" value="0.297"/>
    </edge>
    <edge id="-e21" from="v10" to="v7" priority="-1" length="28.69">
        <lane id="-e21_0" index="0" allow="passenger" speed="13.89" length="28.69" shape="80.03,68.58 83.22,44.07"/>
        <param key="pbp.p" value="0.6648"/>
    </edge>
    <edge id="-e22" from="v11" to="v7" priority="-1" length="24.22">
        <lane id="-e22_0" index="0" allow="passenger" speed="13.89" length="24.22" shape="71.15,31.81 82.07,37.60"/>
        <param key="pbp.p" value="0.4725"/>
    </edge>
    <edge id="-e23" from="v13" to="v8" priority="-1" length="24.28">
        <lane id="-e23_0" index="0" allow="passenger" speed="13.89" length="24.28" shape="21.07,6.02 11.91,9.74"/>
        <param key="pbp.p" value="0.429"/>
    </edge>
    <edge id="-e24" from="v10" to="v9" priority="-1" length="29.33">
        <lane id="-e24_0" index="0" allow="passenger" speed="13.89" length="29.33" shape="82.42,71.06 67.41,93.31"/>
        <param key="pbp.p" value="0.7528"/>
    </edge>
    <edge id="-e25" from="v12" to="v9" priority="-1" length="25.82">
        <lane id="-e25_0" index="0" allow="passenger" speed="13.89" length="25.82" shape="41.37,91.95 63.41,92.23"/>
        <param key="pbp.p" value="0.2554"/>
    </edge>
    <edge id="-e26" from="v14" to="v11" priority="-1" length="23.16">
        <lane id="-e26_0" index="0" allow="passenger" speed="13.89" length="23.16" shape="53.70,17.78 60.09,23.92"/>
        <param key="pbp.p" value="0.7233"/>
    </edge>
    <edge id="-e27" from="v14" to="v13" priority="-1" length="23.41">
        <lane id="-e27_0" index="0" allow="passenger" speed="13.89" length="23.41" shape="39.40,11.05 30.82,6.08"/>
        <param key="pbp.p" value="0.4967"/>
    </edge>
    <edge id="-e3" from="v11" to="v1" priority="-1" length="26.16">
        <lane id="-e3_0" index="0" allow="passenger" speed="13.89" length="26.16" shape="63.85,22.12 66.31,10.88"/>
        <param key="pbp.p" value="0.2194"/>
    </edge>
    <edge id="-e4" from="v14" to="v1" priority="-1" length="24.24">
        <lane id="-e4_0" index="0" allow="passenger" speed="13.89" length="24.24" shape="51.87,9.92 62.16,5.53"/>
        <param key="pbp.p" value="0.1879"/>
    </edge>
    <edge id="-e5" from="v3" to="v2" priority="-1" length="25.37">
        <lane id="-e5_0" index="0" allow="passenger" speed="13.89" length="25.37" shape="14.76,80.75 9.20,94.18"/>
        <param key="pbp.p" value="0.686"/>
    </edge>
    <edge id="-e6" from="v12" to="v2" priority="-1" length="34.17">
        <lane id="-e6_0" index="0" allow="passenger" speed="13.89" length="34.17" shape="31.11,96.43 11.43,99.53"/>
        <param key="pbp.p" value="0.4309"/>
    </edge>
    <edge id="-e7" from="v4" to="v3" priority="-1" length="37.97">
        <lane id="-e7_0" index="0" allow="passenger" speed="13.89" length="37.97" shape="36.05,58.86 24.62,69.13"/>
        <param key="pbp.p" value="0.6918"/>
    </edge>
    <edge id="-e8" from="v12" to="v3" priority="-1" length="30.11">
        <lane id="-e8_0" index="0" allow="passenger" speed="13.89" length="30.11" shape="31.51,89.65 18.39,79.77"/>
        <param key="pbp.p" value="0.786"/>
    </edge>
    <edge id="-e9" from="v15" to="v3" priority="-1" length="22.78">
        <lane id="-e9_0" index="0" allow="passenger" speed="13.89" length="22.78" shape="21.25,56.69 19.34,64.89"/>
        <param key="pbp.p" value="0.105"/>
    </edge>
    <edge id="e0" from="v0" to="v1" priority="-1" length="29.61">
        <lane id="e0_0" index="0" allow="passenger" speed="13.89" length="29.61" shape="88.45,12.80 73.25,7.27"/>
        <param key="pbp.p" value="0.3827"/>
    </edge>
    <edge id="e1" from="v0" to="v7" priority="-1" length="29.37">
        <lane id="e1_0" index="0" allow="passenger" speed="13.89" length="29.37" shape="94.79,23.66 88.49,37.71"/>
        <param key="pbp.p" value="0.3652"/>
    </edge>
    <edge id="e10" from="v4" to="v6" priority="-1" length="34.72">
        <lane id="e10_0" index="0" allow="passenger" speed="13.89" length="34.72" shape="36.67,43.44 27.33,30.69"/>
        <param key="pbp.p" value="0.6727"/>
    </edge>
    <edge id="e11" from="v4" to="v11" priority="-1" length="28.72">
        <lane id="e11_0" index="0" allow="passenger" speed="13.89" length="28.72" shape="49.40,41.87 59.67,31.61"/>
        <param key="pbp.p" value="0.3731"/>
    </edge>
    <edge id="e12" from="v4" to="v14" priority="-1" length="36.52">
        <lane id="e12_0" index="0" allow="passenger" speed="13.89" length="36.52" shape="42.89,39.97 44.77,21.07"/>
        <param key="pbp.p" value="0.612"/>
    </edge>
    <edge id="e13" from="v4" to="v15" priority="-1" length="23.29">
        <lane id="e13_0" index="0" allow="passenger" speed="13.89" length="23.29" shape="32.38,53.18 25.58,54.11"/>
        <param key="pbp.p" value="0.5946"/>
    </edge>
    <edge id="e14" from="v5" to="v6" priority="-1" length="25.70">
        <lane id="e14_0" index="0" allow="passenger" speed="13.89" length="25.70" shape="6.89,30.14 15.87,24.55"/>
        <param key="pbp.p" value="0.6666"/>
    </edge>
    <edge id="e15" from="v5" to="v8" priority="-1" length="24.76">
        <lane id="e15_0" index="0" allow="passenger" speed="13.89" length="24.76" shape="0.57,27.69 2.03,16.64"/>
        <param key="pbp.p" value="0.692"/>
    </edge>
    <edge id="e16" from="v5" to="v15" priority="-1" length="26.10">
        <lane id="e16_0" index="0" allow="passenger" speed="13.89" length="26.10" shape="6.08,37.95 15.94,46.96"/>
        <param key="pbp.p" value="0.1696"/>
    </edge>
    <edge id="e17" from="v6" to="v8" priority="-1" length="21.57">
        <lane id="e17_0" index="0" allow="passenger" speed="13.89" length="21.57" shape="16.74,20.21 10.01,16.24"/>
        <param key="pbp.p" value="0.4935"/>
    </edge>
    <edge id="e18" from="v6" to="v13" priority="-1" length="20.46">
        <lane id="e18_0" index="0" allow="passenger" speed="13.89" length="20.46" shape="22.64,15.29 23.98,8.41"/>
        <param key="pbp.p" value="0.6704"/>
    </edge>
    <edge id="e19" from="v6" to="v14" priority="-1" length="25.56">
        <lane id="e19_0" index="0" allow="passenger" speed="13.89" length="25.56" shape="28.63,18.37 39.04,14.78"/>
        <param key="pbp.p" value="0.1955"/>
    </edge>
    <edge id="e2" from="v0" to="v11" priority="-1" length="36.81">
        <lane id="e2_0" index="0" allow="passenger" speed="13.89" length="36.81" shape="89.24,19.75 71.26,28.06"/>
        <param key="pbp.p" value="0.5752"/>
    </edge>
    <edge id="e20" from="v6" to="v15" priority="-1" length="31.29">
        <lane id="e20_0" index="0" allow="passenger" speed="13.89" length="31.29" shape="23.78,31.70 22.63,45.84"/>
        <param key="pbp.p" value="0.297"/>
    </edge>
    <edge id="e21" from="v7" to="v10" priority="-1" length="28.69">
        <lane id="e21_0" index="0" allow="passenger" speed="13.89" length="28.69" shape="86.39,44.49 83.20,69.00"/>
        <param key="pbp.p" value="0.6648"/>
    </edge>
    <edge id="e22" from="v7" to="v11" priority="-1" length="24.22">
        <lane id="e22_0" index="0" allow="passenger" speed="13.89" length="24.22" shape="80.57,40.43 69.65,34.64"/>
        <param key="pbp.p" value="0.4725"/>
    </edge>
    <edge id="e23" from="v8" to="v13" priority="-1" length="24.28">
        <lane id="e23_0" index="0" allow="passenger" speed="13.89" length="24.28" shape="10.70,6.78 19.87,3.06"/>
        <param key="pbp.p" value="0.429"/>
    </edge>
    <edge id="e24" from="v9" to="v10" priority="-1" length="29.33">
        <lane id="e24_0" index="0" allow="passenger" speed="13.89" length="29.33" shape="64.76,91.52 79.77,69.27"/>
        <param key="pbp.p" value="0.7528"/>
    </edge>
    <edge id="e25" from="v9" to="v12" priority="-1" length="25.82">
        <lane id="e25_0" index="0" allow="passenger" speed="13.89" length="25.82" shape="63.37,95.43 41.33,95.15"/>
        <param key="pbp.p" value="0.2554"/>
    </edge>
    <edge id="e26" from="v11" to="v14" priority="-1" length="23.16">
        <lane id="e26_0" index="0" allow="passenger" speed="13.89" length="23.16" shape="57.87,26.23 51.48,20.09"/>
        <param key="pbp.p" value="0.7233"/>
    </edge>
    <edge id="e27" from="v13" to="v14" priority="-1" length="23.41">
        <lane id="e27_0" index="0" allow="passenger" speed="13.89" length="23.41" shape="32.42,3.31 41.00,8.28"/>
        <param key="pbp.p" value="0.4967"/>
    </edge>
    <edge id="e3" from="v1" to="v11" priority="-1" length="26.16">
        <lane id="e3_0" index="0" allow="passenger" speed="13.89" length="26.16" shape="69.44,11.56 66.98,22.80"/>
        <param key="pbp.p" value="0.2194"/>
    </edge>
    <edge id="e4" from="v1" to="v14" priority="-1" length="24.24">
        <lane id="e4_0" index="0" allow="passenger" speed="13.89" length="24.24" shape="63.42,8.48 53.12,12.86"/>
        <param key="pbp.p" value="0.1879"/>
    </edge>
    <edge id="e5" from="v2" to="v3" priority="-1" length="25.37">
        <lane id="e5_0" index="0" allow="passenger" speed="13.89" length="25.37" shape="6.25,92.95 11.81,79.53"/>
        <param key="pbp.p" value="0.686"/>
    </edge>
    <edge id="e6" from="v2" to="v12" priority="-1" length="34.17">
        <lane id="e6_0" index="0" allow="passenger" speed="13.89" length="34.17" shape="10.93,96.37 30.61,93.27"/>
        <param key="pbp.p" value="0.4309"/>
    </edge>
    <edge id="e7" from="v3" to="v4" priority="-1" length="37.97">
        <lane id="e7_0" index="0" allow="passenger" speed="13.89" length="37.97" shape="22.49,66.75 33.91,56.48"/>
        <param key="pbp.p" value="0.6918"/>
    </edge>
    <edge id="e8" from="v3" to="v12" priority="-1" length="30.11">
        <lane id="e8_0" index="0" allow="passenger" speed="13.89" length="30.11" shape="20.31,77.21 33.44,87.10"/>
        <param key="pbp.p" value="0.786"/>
    </edge>
    <edge id="e9" from="v3" to="v15" priority="-1" length="22.78">
        <lane id="e9_0" index="0" allow="passenger" speed="13.89" length="22.78" shape="16.23,64.16 18.14,55.96"/>
        <param key="pbp.p" value="0.105"/>
    </edge>

    <junction id="v0" type="priority" x="97.24" y="14.29" incLanes="-e0_0 -e2_0 -e1_0" intLanes="" shape="90.09,8.29 87.90,14.30 87.23,15.39 89.91,21.20 90.41,21.69 96.25,24.31" radius="1.00">
        <request index="0" response="000000000" foes="100010000"/>
        <request index="1" response="011000000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="010000000" foes="010000100"/>
        <request index="4" response="010000011" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000000" foes="000100010"/>
        <request index="7" response="000000000" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
        <param key="sap.goals" value="0"/>
    </junction>
    <junction id="v1" type="priority" x="69.42" y="4.18" incLanes="e0_0 -e4_0 -e3_0" intLanes="" shape="72.70,8.78 74.89,2.76 61.54,4.06 64.05,9.95 64.75,10.53 71.00,11.90" radius="1.00">
        <request index="0" response="000000000" foes="100010000"/>
        <request index="1" response="000000000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="000000000" foes="010000100"/>
        <request index="4" response="000000011" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000010" foes="000100010"/>
        <request index="7" response="000011010" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
        <param key="sap.goals" value="2"/>
    </junction>
    <junction id="v10" type="priority" x="81.52" y="69.54" incLanes="e21_0 e24_0" intLanes="" shape="84.79,69.20 78.44,68.38 83.75,71.96" radius="1.00">
        <request index="0" response="0000" foes="1000"/>
        <request index="1" response="0100" foes="0100"/>
        <request index="2" response="0000" foes="0010"/>
        <request index="3" response="0001" foes="0001"/>
    </junction>
    <junction id="v11" type="priority" x="63.82" y="29.73" incLanes="e22_0 e2_0 e3_0 -e26_0 e11_0" intLanes="" shape="68.90,36.05 71.90,30.40 71.93,29.51 69.24,23.70 68.54,23.15 62.29,21.78 61.20,22.77 56.76,27.38 58.54,30.48 63.06,35.01" radius="1.00">
        <request index="0"  response="0000000000000000000000000" foes="1000001000001000001000000"/>
        <request index="1"  response="0000000000000000000000000" foes="0111111000011000011000000"/>
        <request index="2"  response="0000000111000000000000000" foes="0111000111111000111000000"/>
        <request index="3"  response="0000000110000000000000000" foes="0110000110000111111000000"/>
        <request index="4"  response="0100000100000100000100000" foes="0100000100000100000100000"/>
        <request index="5"  response="0000000100000000000000000" foes="0100000100000100000010000"/>
        <request index="6"  response="0000001100000000000001111" foes="1100001100001100000001111"/>
        <request index="7"  response="0011101100001000000001110" foes="0011111100011100000001110"/>
        <request index="8"  response="0011000011001000000001100" foes="0011000011111100000001100"/>
        <request index="9"  response="0010000010000010000001000" foes="0010000010000010000001000"/>
        <request index="10" response="0010000010000000000001000" foes="0010000010000001000001000"/>
        <request index="11" response="0010000110000000111101000" foes="0110000110000000111111000"/>
        <request index="12" response="0000001110000000001000111" foes="1110001110000000111000111"/>
        <request index="13" response="0001101110000000110000110" foes="0001111110000000110000110"/>
        <request index="14" response="0001000001000000100000100" foes="0001000001000000100000100"/>
        <request index="15" response="0000000000000000000000000" foes="0001000000100000100000100"/>
        <request index="16" response="0000000000000000000000000" foes="0011000000011111100001100"/>
        <request index="17" response="0000000000000000000000000" foes="0111000000011100011111100"/>
        <request index="18" response="0000000000000000000000011" foes="1111000000011000011000011"/>
        <request index="19" response="0000100000010000010000010" foes="0000100000010000010000010"/>
        <request index="20" response="0000000000000000000000010" foes="0000010000010000010000010"/>
        <request index="21" response="0000001111000000000000110" foes="0000001111110000110000110"/>
        <request index="22" response="0000001110001000000001110" foes="0000001110001111110001110"/>
        <request index="23" response="0000001100001100001101110" foes="0000001100001100001111110"/>
        <request index="24" response="0000001000001000001000001" foes="0000001000001000001000001"/>
    </junction>
    <junction id="v12" type="priority" x="39.30" y="93.52" incLanes="e25_0 e8_0 e6_0" intLanes="" shape="41.31,96.75 41.39,90.35 34.40,85.82 30.55,90.93 30.36,91.69 31.35,98.01" radius="1.00">
        <request index="0" response="000000000" foes="100010000"/>
        <request index="1" response="011000000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="010000000" foes="010000100"/>
        <request index="4" response="010000011" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000000" foes="000100010"/>
        <request index="7" response="000000000" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
    </junction>
    <junction id="v13" type="priority" x="26.87" y="1.94" incLanes="-e27_0 e23_0 e18_0" intLanes="" shape="30.02,7.46 33.23,1.93 19.27,1.57 21.67,7.50 22.41,8.11 28.69,9.33" radius="1.00">
        <request index="0" response="000000000" foes="100010000"/>
        <request index="1" response="000000000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="000000000" foes="010000100"/>
        <request index="4" response="000000011" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000010" foes="000100010"/>
        <request index="7" response="000011010" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
    </junction>
    <junction id="v14" type="priority" x="47.12" y="13.68" incLanes="e26_0 e4_0 e27_0 e19_0 e12_0" intLanes="" shape="50.37,21.24 54.81,16.63 53.75,14.33 51.24,8.45 41.81,6.90 38.60,12.44 38.52,13.26 40.60,19.31 43.18,20.91 49.55,21.54" radius="1.00">
        <request index="0"  response="0000001000000000001000000" foes="1000001000001000001000000"/>
        <request index="1"  response="0111101000000000011000000" foes="0111111000011000011000000"/>
        <request index="2"  response="0000000111000000111000000" foes="0111000111111000111000000"/>
        <request index="3"  response="0110000110000110111000000" foes="0110000110000111111000000"/>
        <request index="4"  response="0100000100000100000100000" foes="0100000100000100000100000"/>
        <request index="5"  response="0000000000000000000000000" foes="0100000100000100000010000"/>
        <request index="6"  response="0000000000000000000000000" foes="1100001100001100000001111"/>
        <request index="7"  response="0000000000000000000000000" foes="0011111100011100000001110"/>
        <request index="8"  response="0000000011000000000000000" foes="0011000011111100000001100"/>
        <request index="9"  response="0010000010000010000001000" foes="0010000010000010000001000"/>
        <request index="10" response="0000000010000000000000000" foes="0010000010000001000001000"/>
        <request index="11" response="0000000110000000111100000" foes="0110000110000000111111000"/>
        <request index="12" response="0000001110000000111000111" foes="1110001110000000111000111"/>
        <request index="13" response="0001101110000000110000110" foes="0001111110000000110000110"/>
        <request index="14" response="0001000001000000100000100" foes="0001000001000000100000100"/>
        <request index="15" response="0000000000000000000000000" foes="0001000000100000100000100"/>
        <request index="16" response="0000000000000000000000000" foes="0011000000011111100001100"/>
        <request index="17" response="0000000000000000011100000" foes="0111000000011100011111100"/>
        <request index="18" response="0000000000000000011000000" foes="1111000000011000011000011"/>
        <request index="19" response="0000100000010000010000010" foes="0000100000010000010000010"/>
        <request index="20" response="0000000000000000010000000" foes="0000010000010000010000010"/>
        <request index="21" response="0000001111000000110000100" foes="0000001111110000110000110"/>
        <request index="22" response="0000001110001110110000100" foes="0000001110001111110001110"/>
        <request index="23" response="0000001100001100001100100" foes="0000001100001100001111110"/>
        <request index="24" response="0000001000001000001000001" foes="0000001000001000001000001"/>
    </junction>
    <junction id="v15" type="priority" x="20.42" y="53.21" incLanes="e13_0 e20_0 e16_0 e9_0" intLanes="" shape="25.80,55.70 24.92,49.36 24.22,45.97 17.84,45.45 17.02,45.77 12.71,50.50 16.58,55.60 22.81,57.05" radius="1.00">
        <request index="0"  response="0000000000100000" foes="1000010000100000"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000"/>
        <request index="2"  response="0110001101100000" foes="0110001111100000"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000"/>
        <request index="5"  response="0000000000000000" foes="1100011000000111"/>
        <request index="6"  response="0011000000000000" foes="0011111000000110"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100"/>
        <request index="8"  response="0010000000000000" foes="0010000010000100"/>
        <request index="9"  response="0110000001110000" foes="0110000001111100"/>
        <request index="10" response="0110000001100011" foes="1110000001100011"/>
        <request index="11" response="0001000001000010" foes="0001000001000010"/>
        <request index="12" response="0000000000000000" foes="0000100001000010"/>
        <request index="13" response="0000000000000000" foes="0000011111000110"/>
        <request index="14" response="0000000000110000" foes="0000011000111110"/>
        <request index="15" response="0000010000100001" foes="0000010000100001"/>
    </junction>
    <junction id="v2" type="priority" x="5.54" y="98.84" incLanes="-e6_0 -e5_0" intLanes="" shape="11.68,101.11 10.68,94.79 4.77,92.34" radius="1.00">
        <request index="0" response="0000" foes="1000"/>
        <request index="1" response="0100" foes="0100"/>
        <request index="2" response="0000" foes="0010"/>
        <request index="3" response="0001" foes="0001"/>
        <param key="sap.starts" value="2"/>
    </junction>
    <junction id="v3" type="priority" x="15.25" y="75.40" incLanes="-e8_0 -e7_0 -e9_0 e5_0" intLanes="" shape="17.42,81.04 21.27,75.93 25.69,70.32 21.42,65.56 20.90,65.25 14.67,63.80 10.33,78.92 16.24,81.37" radius="1.00">
        <request index="0"  response="0000010000100000" foes="1000010000100000"/>
        <request index="1"  response="0111010000100000" foes="0111110001100000"/>
        <request index="2"  response="0110001100100000" foes="0110001111100000"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000"/>
        <request index="4"  response="0100001000000000" foes="0100001000001000"/>
        <request index="5"  response="0100011000000000" foes="1100011000000111"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100"/>
        <request index="10" response="0000000000000000" foes="1110000001100011"/>
        <request index="11" response="0001000001000010" foes="0001000001000010"/>
        <request index="12" response="0000000000000000" foes="0000100001000010"/>
        <request index="13" response="0000011100000000" foes="0000011111000110"/>
        <request index="14" response="0000011000000000" foes="0000011000111110"/>
        <request index="15" response="0000010000100001" foes="0000010000100001"/>
    </junction>
    <junction id="v4" type="priority" x="43.49" y="50.03" incLanes="-e11_0 -e12_0 -e10_0 -e13_0 e7_0" intLanes="" shape="52.79,45.26 48.27,40.73 47.66,40.45 41.29,39.81 40.54,40.60 35.38,44.38 31.72,48.42 32.60,54.76 32.84,55.29 37.12,60.05" radius="1.00">
        <request index="0"  response="0000000000000000000000000" foes="1000001000001000001000000"/>
        <request index="1"  response="0111100000000000000000000" foes="0111111000011000011000000"/>
        <request index="2"  response="0111000000000000000000000" foes="0111000111111000111000000"/>
        <request index="3"  response="0110000000000000000000000" foes="0110000110000111111000000"/>
        <request index="4"  response="0100000100000100000100000" foes="0100000100000100000100000"/>
        <request index="5"  response="0100000100000000000000000" foes="0100000100000100000010000"/>
        <request index="6"  response="0100000000000000000001111" foes="1100001100001100000001111"/>
        <request index="7"  response="0011100100000000000001110" foes="0011111100011100000001110"/>
        <request index="8"  response="0011000011000000000001100" foes="0011000011111100000001100"/>
        <request index="9"  response="0010000010000010000001000" foes="0010000010000010000001000"/>
        <request index="10" response="0010000000000000000001000" foes="0010000010000001000001000"/>
        <request index="11" response="0110000100000000111101000" foes="0110000110000000111111000"/>
        <request index="12" response="0110000100000000111000111" foes="1110001110000000111000111"/>
        <request index="13" response="0001100100000000110000110" foes="0001111110000000110000110"/>
        <request index="14" response="0001000001000000100000100" foes="0001000001000000100000100"/>
        <request index="15" response="0001000000000000000000100" foes="0001000000100000100000100"/>
        <request index="16" response="0011000000011110000001100" foes="0011000000011111100001100"/>
        <request index="17" response="0111000000000000001001100" foes="0111000000011100011111100"/>
        <request index="18" response="0111000000011000011000011" foes="1111000000011000011000011"/>
        <request index="19" response="0000100000010000010000010" foes="0000100000010000010000010"/>
        <request index="20" response="0000000000000000000000000" foes="0000010000010000010000010"/>
        <request index="21" response="0000000000000000000000000" foes="0000001111110000110000110"/>
        <request index="22" response="0000000000000000000000000" foes="0000001110001111110001110"/>
        <request index="23" response="0000000000000000000000000" foes="0000001100001100001111110"/>
        <request index="24" response="0000001000001000001000001" foes="0000001000001000001000001"/>
    </junction>
    <junction id="v5" type="priority" x="1.14" y="35.61" incLanes="-e16_0 -e14_0 -e15_0" intLanes="" shape="2.84,41.49 7.15,36.77 9.43,34.22 6.05,28.78 5.33,28.32 -1.01,27.48" radius="1.00">
        <request index="0" response="000000000" foes="100010000"/>
        <request index="1" response="011000000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="010000000" foes="010000100"/>
        <request index="4" response="010000011" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000000" foes="000100010"/>
        <request index="7" response="000000000" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
        <param key="sap.starts" value="0"/>
    </junction>
    <junction id="v6" type="priority" x="22.96" y="22.02" incLanes="e10_0 -e19_0 -e18_0 -e17_0 e14_0 -e20_0" intLanes="" shape="26.04,31.64 31.21,27.86 30.20,22.91 28.11,16.86 27.35,16.20 21.07,14.98 19.17,16.07 15.92,21.59 15.02,23.19 18.41,28.63 18.99,31.31 25.37,31.83" radius="1.00">
        <request index="0"  response="000000000000000000000100000000000000" foes="100000010000001000000100000010000000"/>
        <request index="1"  response="011111000000000000001100000100000000" foes="011111110000011000001100000110000000"/>
        <request index="2"  response="011110000100000000011100000000000000" foes="011110001111111000011100001110000000"/>
        <request index="3"  response="011100001110000111011100000100000000" foes="011100001110000111111100011110000000"/>
        <request index="4"  response="011000001100000110000011000100000000" foes="011000001100000110000011111110000000"/>
        <request index="5"  response="010000001000000100000010000001000000" foes="010000001000000100000010000001000000"/>
        <request index="6"  response="010000000000000100000010000000000000" foes="010000001000000100000010000000100000"/>
        <request index="7"  response="010000000000000100000110000000011111" foes="110000011000001100000110000000011111"/>
        <request index="8"  response="001111000000000000001110000000000100" foes="001111111000011100001110000000011110"/>
        <request index="9"  response="001110000111000100011110000000011100" foes="001110000111111100011110000000011100"/>
        <request index="10" response="001100000110000011011110000000011000" foes="001100000110000011111110000000011000"/>
        <request index="11" response="001000000100000010000001000000010000" foes="001000000100000010000001000000010000"/>
        <request index="12" response="000000000000000000000000000000000000" foes="001000000100000010000000100000010000"/>
        <request index="13" response="000000000000000000000000000000000000" foes="011000001100000110000000011111110000"/>
        <request index="14" response="000000000000000000000000000000000000" foes="111000011100001110000000011110001111"/>
        <request index="15" response="000111000000000000000000000000000000" foes="000111111100011110000000011100001110"/>
        <request index="16" response="000110000000000000000000000000000000" foes="000110000011111110000000011000001100"/>
        <request index="17" response="000100000010000001000000010000001000" foes="000100000010000001000000010000001000"/>
        <request index="18" response="000100000000000000000000000000000000" foes="000100000010000000100000010000001000"/>
        <request index="19" response="001100000100000000011111000000000000" foes="001100000110000000011111110000011000"/>
        <request index="20" response="011100000000000000011110000100000000" foes="011100001110000000011110001111111000"/>
        <request index="21" response="011100000100000000011100001110000111" foes="111100011110000000011100001110000111"/>
        <request index="22" response="000011000100000000011000001100000110" foes="000011111110000000011000001100000110"/>
        <request index="23" response="000010000001000000010000001000000100" foes="000010000001000000010000001000000100"/>
        <request index="24" response="000010000000000000010000000000000100" foes="000010000000100000010000001000000100"/>
        <request index="25" response="000110000000011111010000000000000100" foes="000110000000011111110000011000001100"/>
        <request index="26" response="001110000000000100001111000000000000" foes="001110000000011110001111111000011100"/>
        <request index="27" response="011110000000011100001110000111000100" foes="011110000000011100001110000111111100"/>
        <request index="28" response="011110000000011000001100000110000011" foes="111110000000011000001100000110000011"/>
        <request index="29" response="000001000000010000001000000100000010" foes="000001000000010000001000000100000010"/>
        <request index="30" response="000000000000000000000000000000000000" foes="000000100000010000001000000100000010"/>
        <request index="31" response="000000000000000000000000000000000000" foes="000000011111110000011000001100000110"/>
        <request index="32" response="000000000000000000000000000000000000" foes="000000011110001111111000011100001110"/>
        <request index="33" response="000000000000000000000111000000000000" foes="000000011100001110000111111100011110"/>
        <request index="34" response="000000000000000000000110000000000000" foes="000000011000001100000110000011111110"/>
        <request index="35" response="000000010000001000000100000010000001" foes="000000010000001000000100000010000001"/>
    </junction>
    <junction id="v7" type="priority" x="85.22" y="41.09" incLanes="e1_0 -e22_0 -e21_0" intLanes="" shape="89.95,38.37 84.11,35.75 82.82,36.19 79.82,41.84 81.63,43.87 87.98,44.69" radius="1.00">
        <request index="0" response="000000000" foes="100010000"/>
        <request index="1" response="011000000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="010000000" foes="010000100"/>
        <request index="4" response="010000011" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000000" foes="000100010"/>
        <request index="7" response="000000000" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
    </junction>
    <junction id="v8" type="priority" x="4.38" y="11.07" incLanes="e17_0 -e23_0 e15_0" intLanes="" shape="9.19,17.62 12.44,12.11 12.51,11.22 10.10,5.29 0.44,16.43 6.79,17.27" radius="1.00">
        <request index="0" response="000010000" foes="100010000"/>
        <request index="1" response="011010000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="000000000" foes="010000100"/>
        <request index="4" response="000000000" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000000" foes="000100010"/>
        <request index="7" response="000011000" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
        <param key="sap.starts" value="1"/>
    </junction>
    <junction id="v9" type="priority" x="65.12" y="93.85" incLanes="-e24_0 -e25_0" intLanes="" shape="68.74,94.21 63.43,90.63 63.35,97.03" radius="1.00">
        <request index="0" response="0000" foes="1000"/>
        <request index="1" response="0100" foes="0100"/>
        <request index="2" response="0000" foes="0010"/>
        <request index="3" response="0001" foes="0001"/>
        <param key="sap.goals" value="1"/>
    </junction>

    <connection from="-e0" to="e1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="-e0" to="e2" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e0" to="e0" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e1" to="e2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e1" to="e0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e1" to="e1" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e10" to="e12" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e10" to="e11" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e10" to="-e7" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="-e10" to="e13" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e10" to="e10" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e11" to="-e7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e11" to="e13" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="-e11" to="e10" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e11" to="e12" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e11" to="e11" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e12" to="e11" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e12" to="-e7" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-e12" to="e13" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="-e12" to="e10" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e12" to="e12" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e13" to="e10" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e13" to="e12" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="-e13" to="e11" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-e13" to="-e7" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e13" to="e13" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e14" to="e16" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e14" to="e15" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e14" to="e14" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e15" to="e14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e15" to="e16" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="-e15" to="e15" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e16" to="e15" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from="-e16" to="e14" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e16" to="e16" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e17" to="e18" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e17" to="e19" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="-e17" to="-e10" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-e17" to="e20" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="-e17" to="-e14" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e17" to="e17" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e18" to="e19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e18" to="-e10" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="-e18" to="e20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e18" to="-e14" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="-e18" to="e17" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e18" to="e18" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e19" to="-e10" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e19" to="e20" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="-e19" to="-e14" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-e19" to="e17" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="-e19" to="e18" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e19" to="e19" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e2" to="e0" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e2" to="e1" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e2" to="e2" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e20" to="-e14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e20" to="e17" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="-e20" to="e18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e20" to="e19" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="-e20" to="-e10" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e20" to="e20" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e21" to="e22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e21" to="-e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e21" to="e21" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e22" to="-e1" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e22" to="e21" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e22" to="e22" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e23" to="-e17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e23" to="-e15" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="-e23" to="e23" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e24" to="e25" fromLane="0" toLane="0" keepClear="0" dir="l" state="M"/>
    <connection from="-e24" to="e24" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e25" to="e24" fromLane="0" toLane="0" keepClear="0" dir="r" state="M"/>
    <connection from="-e25" to="e25" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e26" to="-e3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e26" to="-e2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="-e26" to="-e22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e26" to="-e11" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e26" to="e26" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e27" to="-e18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e27" to="-e23" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="-e27" to="e27" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e3" to="e4" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e3" to="-e0" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e3" to="e3" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e4" to="-e0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e4" to="e3" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e4" to="e4" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e5" to="e6" fromLane="0" toLane="0" keepClear="0" dir="r" state="M"/>
    <connection from="-e5" to="e5" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e6" to="e5" fromLane="0" toLane="0" keepClear="0" dir="l" state="M"/>
    <connection from="-e6" to="e6" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e7" to="e8" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e7" to="-e5" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-e7" to="e9" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e7" to="e7" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e8" to="-e5" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e8" to="e9" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="-e8" to="e7" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e8" to="e8" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e9" to="e7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e9" to="e8" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="-e9" to="-e5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e9" to="e9" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e0" to="e3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e0" to="e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e0" to="-e0" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e1" to="e21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e1" to="e22" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e1" to="-e1" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e10" to="e20" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e10" to="-e14" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="e10" to="e17" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="e10" to="e18" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e10" to="e19" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e10" to="-e10" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e11" to="e26" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e11" to="-e3" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="e11" to="-e2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="e11" to="-e22" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e11" to="-e11" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e12" to="-e19" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e12" to="-e27" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="e12" to="-e4" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e12" to="-e26" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e12" to="-e12" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e13" to="-e9" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e13" to="-e16" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e13" to="-e20" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e13" to="-e13" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e14" to="e17" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e14" to="e18" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="e14" to="e19" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="e14" to="-e10" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e14" to="e20" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e14" to="-e14" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e15" to="e23" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from="e15" to="-e17" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e15" to="-e15" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e16" to="-e20" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e16" to="-e13" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="e16" to="-e9" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e16" to="-e16" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e17" to="-e15" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e17" to="e23" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e17" to="-e17" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e18" to="-e23" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e18" to="e27" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e18" to="-e18" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e19" to="-e27" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e19" to="-e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e19" to="-e26" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e19" to="-e12" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e19" to="-e19" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e2" to="-e22" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e2" to="-e11" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="e2" to="e26" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e2" to="-e3" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e2" to="-e2" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e20" to="-e13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e20" to="-e9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e20" to="-e16" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e20" to="-e20" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e21" to="-e24" fromLane="0" toLane="0" keepClear="0" dir="s" state="M"/>
    <connection from="e21" to="-e21" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e22" to="-e11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e22" to="e26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e22" to="-e3" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e22" to="-e2" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e22" to="-e22" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e23" to="e27" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from="e23" to="-e18" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e23" to="-e23" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e24" to="-e21" fromLane="0" toLane="0" keepClear="0" dir="s" state="M"/>
    <connection from="e24" to="-e24" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e25" to="-e6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e25" to="-e8" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e25" to="-e25" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e26" to="-e12" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e26" to="-e19" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="e26" to="-e27" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="e26" to="-e4" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e26" to="-e26" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e27" to="-e4" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e27" to="-e26" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="e27" to="-e12" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e27" to="-e19" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e27" to="-e27" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e3" to="-e2" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e3" to="-e22" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="e3" to="-e11" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="e3" to="e26" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e3" to="-e3" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e4" to="-e26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e4" to="-e12" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="e4" to="-e19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e4" to="-e27" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e4" to="-e4" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e5" to="e9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e5" to="e7" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e5" to="e8" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e5" to="-e5" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e6" to="-e8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e6" to="-e25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e6" to="-e6" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e7" to="e13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e7" to="e10" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="e7" to="e12" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="e7" to="e11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e7" to="-e7" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e8" to="-e25" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="e8" to="-e6" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e8" to="-e8" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e9" to="-e16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e9" to="-e20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e9" to="-e13" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e9" to="-e9" fromLane="0" toLane="0" dir="t" state="m"/>

</net>
