<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T09:38:45.811209+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="plain.nod.xml"/>
        <edge-files value="plain.edg.xml"/>
    </input>

    <output>
        <output-file value="bridges.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-3.55,-79.29,164.84,80.92" origBoundary="-3.55,-79.29,164.84,80.92" projParameter="!"/>

    <edge id="-e0" from="v1" to="v0" priority="-1" length="38.40">
        <lane id="-e0_0" index="0" allow="passenger" speed="13.89" length="38.40" shape="33.87,31.08 3.60,31.64"/>
        <param key="pbp.p" value="0.5887"/>
    </edge>
    <edge id="-e1" from="v5" to="v0" priority="-1" length="39.94">
        <lane id="-e1_0" index="0" allow="passenger" speed="13.89" length="39.94" shape="-4.69,66.59 -2.58,33.95"/>
        <param key="pbp.p" value="0.4576"/>
    </edge>
    <edge id="-e10" from="v7" to="v6" priority="-1" length="41.05">
        <lane id="-e10_0" index="0" allow="passenger" speed="13.89" length="41.05" shape="80.32,75.24 47.30,73.63"/>
        <param key="pbp.p" value="0.3702"/>
    </edge>
    <edge id="-e11" from="v8" to="v7" priority="-1" length="33.98">
        <lane id="-e11_0" index="0" allow="passenger" speed="13.89" length="33.98" shape="113.27,81.55 87.93,76.16"/>
        <param key="pbp.p" value="0.1518"/>
    </edge>
    <edge id="-e12" from="v9" to="v8" priority="-1" length="47.56">
        <lane id="-e12_0" index="0" allow="passenger" speed="13.89" length="47.56" shape="161.50,74.97 123.51,81.58"/>
        <param key="pbp.p" value="0.3501"/>
    </edge>
    <edge id="-e13" from="v11" to="v10" priority="-1" length="37.65">
        <lane id="-e13_0" index="0" allow="passenger" speed="13.89" length="37.65" shape="33.52,-32.92 4.58,-28.82"/>
        <param key="pbp.p" value="0.6106"/>
    </edge>
    <edge id="-e14" from="v15" to="v10" priority="-1" length="46.87">
        <lane id="-e14_0" index="0" allow="passenger" speed="13.89" length="46.87" shape="-1.70,-73.23 1.24,-34.31"/>
        <param key="pbp.p" value="0.4489"/>
    </edge>
    <edge id="-e15" from="v12" to="v11" priority="-1" length="40.49">
        <lane id="-e15_0" index="0" allow="passenger" speed="13.89" length="40.49" shape="73.38,-34.01 41.29,-33.53"/>
        <param key="pbp.p" value="0.6485"/>
    </edge>
    <edge id="-e16" from="v16" to="v11" priority="-1" length="41.85">
        <lane id="-e16_0" index="0" allow="passenger" speed="13.89" length="41.85" shape="36.07,-72.14 38.54,-39.19"/>
        <param key="pbp.p" value="0.2064"/>
    </edge>
    <edge id="-e17" from="v13" to="v12" priority="-1" length="36.98">
        <lane id="-e17_0" index="0" allow="passenger" speed="13.89" length="36.98" shape="111.38,-36.68 82.13,-34.41"/>
        <param key="pbp.p" value="0.6141"/>
    </edge>
    <edge id="-e18" from="v17" to="v12" priority="-1" length="37.26">
        <lane id="-e18_0" index="0" allow="passenger" speed="13.89" length="37.26" shape="76.96,-68.95 79.02,-40.16"/>
        <param key="pbp.p" value="0.2873"/>
    </edge>
    <edge id="-e19" from="v14" to="v13" priority="-1" length="50.07">
        <lane id="-e19_0" index="0" allow="passenger" speed="13.89" length="50.07" shape="158.36,-30.75 118.82,-36.32"/>
        <param key="pbp.p" value="0.323"/>
    </edge>
    <edge id="-e2" from="v2" to="v1" priority="-1" length="47.36">
        <lane id="-e2_0" index="0" allow="passenger" speed="13.89" length="47.36" shape="79.79,35.01 42.56,31.48"/>
        <param key="pbp.p" value="0.6264"/>
    </edge>
    <edge id="-e20" from="v18" to="v13" priority="-1" length="41.82">
        <lane id="-e20_0" index="0" allow="passenger" speed="13.89" length="41.82" shape="124.28,-73.46 117.17,-42.55"/>
        <param key="pbp.p" value="0.6231"/>
    </edge>
    <edge id="-e21" from="v19" to="v14" priority="-1" length="43.33">
        <lane id="-e21_0" index="0" allow="passenger" speed="13.89" length="43.33" shape="156.45,-72.07 164.47,-37.42"/>
        <param key="pbp.p" value="0.2955"/>
    </edge>
    <edge id="-e22" from="v16" to="v15" priority="-1" length="37.66">
        <lane id="-e22_0" index="0" allow="passenger" speed="13.89" length="37.66" shape="30.13,-75.18 -0.11,-74.95"/>
        <param key="pbp.p" value="0.569"/>
    </edge>
    <edge id="-e23" from="v17" to="v16" priority="-1" length="41.17">
        <lane id="-e23_0" index="0" allow="passenger" speed="13.89" length="41.17" shape="71.24,-71.60 38.74,-74.75"/>
        <param key="pbp.p" value="0.5491"/>
    </edge>
    <edge id="-e24" from="v18" to="v17" priority="-1" length="49.31">
        <lane id="-e24_0" index="0" allow="passenger" speed="13.89" length="49.31" shape="118.63,-76.97 79.27,-71.78"/>
        <param key="pbp.p" value="0.3055"/>
    </edge>
    <edge id="-e25" from="v19" to="v18" priority="-1" length="30.94">
        <lane id="-e25_0" index="0" allow="passenger" speed="13.89" length="30.94" shape="152.06,-72.56 127.68,-76.99"/>
        <param key="pbp.p" value="0.6164"/>
    </edge>
    <edge id="-e26" from="v10" to="v0" priority="-1" length="59.90">
        <lane id="-e26_0" index="0" allow="passenger" speed="13.89" length="59.90" shape="1.54,-26.02 0.92,25.84"/>
        <param key="pbp.p" value="0.5449"/>
    </edge>
    <edge id="-e27" from="v12" to="v2" priority="-1" length="69.91">
        <lane id="-e27_0" index="0" allow="passenger" speed="13.89" length="69.91" shape="79.77,-31.58 85.92,28.85"/>
        <param key="pbp.p" value="0.354"/>
    </edge>
    <edge id="-e28" from="v14" to="v4" priority="-1" length="72.70">
        <lane id="-e28_0" index="0" allow="passenger" speed="13.89" length="72.70" shape="165.22,-27.20 156.74,36.32"/>
        <param key="pbp.p" value="0.21"/>
    </edge>
    <edge id="-e3" from="v6" to="v1" priority="-1" length="42.88">
        <lane id="-e3_0" index="0" allow="passenger" speed="13.89" length="42.88" shape="41.47,67.28 36.80,34.65"/>
        <param key="pbp.p" value="0.4724"/>
    </edge>
    <edge id="-e4" from="v3" to="v2" priority="-1" length="39.10">
        <lane id="-e4_0" index="0" allow="passenger" speed="13.89" length="39.10" shape="119.30,35.74 89.03,35.51"/>
        <param key="pbp.p" value="0.6834"/>
    </edge>
    <edge id="-e5" from="v7" to="v2" priority="-1" length="39.97">
        <lane id="-e5_0" index="0" allow="passenger" speed="13.89" length="39.97" shape="83.16,69.49 83.21,38.10"/>
        <param key="pbp.p" value="0.5105"/>
    </edge>
    <edge id="-e6" from="v4" to="v3" priority="-1" length="31.30">
        <lane id="-e6_0" index="0" allow="passenger" speed="13.89" length="31.30" shape="149.90,41.18 127.96,36.64"/>
        <param key="pbp.p" value="0.1912"/>
    </edge>
    <edge id="-e7" from="v8" to="v3" priority="-1" length="47.13">
        <lane id="-e7_0" index="0" allow="passenger" speed="13.89" length="47.13" shape="117.06,75.43 121.75,38.54"/>
        <param key="pbp.p" value="0.5608"/>
    </edge>
    <edge id="-e8" from="v9" to="v4" priority="-1" length="33.85">
        <lane id="-e8_0" index="0" allow="passenger" speed="13.89" length="33.85" shape="162.20,69.76 153.92,43.73"/>
        <param key="pbp.p" value="0.136"/>
    </edge>
    <edge id="-e9" from="v6" to="v5" priority="-1" length="47.09">
        <lane id="-e9_0" index="0" allow="passenger" speed="13.89" length="47.09" shape="38.84,73.26 -0.10,71.70"/>
        <param key="pbp.p" value="0.5962"/>
    </edge>
    <edge id="e0" from="v0" to="v1" priority="-1" length="38.40">
        <lane id="e0_0" index="0" allow="passenger" speed="13.89" length="38.40" shape="3.54,28.44 33.81,27.88"/>
        <param key="pbp.p" value="0.5887"/>
    </edge>
    <edge id="e1" from="v0" to="v5" priority="-1" length="39.94">
        <lane id="e1_0" index="0" allow="passenger" speed="13.89" length="39.94" shape="0.61,34.16 -1.50,66.80"/>
        <param key="pbp.p" value="0.4576"/>
    </edge>
    <edge id="e10" from="v6" to="v7" priority="-1" length="41.05">
        <lane id="e10_0" index="0" allow="passenger" speed="13.89" length="41.05" shape="47.45,70.43 80.48,72.04"/>
        <param key="pbp.p" value="0.3702"/>
    </edge>
    <edge id="e11" from="v7" to="v8" priority="-1" length="33.98">
        <lane id="e11_0" index="0" allow="passenger" speed="13.89" length="33.98" shape="88.60,73.03 113.93,78.42"/>
        <param key="pbp.p" value="0.1518"/>
    </edge>
    <edge id="e12" from="v8" to="v9" priority="-1" length="47.56">
        <lane id="e12_0" index="0" allow="passenger" speed="13.89" length="47.56" shape="122.96,78.43 160.95,71.82"/>
        <param key="pbp.p" value="0.3501"/>
    </edge>
    <edge id="e13" from="v10" to="v11" priority="-1" length="37.65">
        <lane id="e13_0" index="0" allow="passenger" speed="13.89" length="37.65" shape="4.13,-31.98 33.07,-36.09"/>
        <param key="pbp.p" value="0.6106"/>
    </edge>
    <edge id="e14" from="v10" to="v15" priority="-1" length="46.87">
        <lane id="e14_0" index="0" allow="passenger" speed="13.89" length="46.87" shape="-1.95,-34.06 -4.89,-72.98"/>
        <param key="pbp.p" value="0.4489"/>
    </edge>
    <edge id="e15" from="v11" to="v12" priority="-1" length="40.49">
        <lane id="e15_0" index="0" allow="passenger" speed="13.89" length="40.49" shape="41.24,-36.73 73.33,-37.20"/>
        <param key="pbp.p" value="0.6485"/>
    </edge>
    <edge id="e16" from="v11" to="v16" priority="-1" length="41.85">
        <lane id="e16_0" index="0" allow="passenger" speed="13.89" length="41.85" shape="35.35,-38.95 32.87,-71.90"/>
        <param key="pbp.p" value="0.2064"/>
    </edge>
    <edge id="e17" from="v12" to="v13" priority="-1" length="36.98">
        <lane id="e17_0" index="0" allow="passenger" speed="13.89" length="36.98" shape="81.88,-37.60 111.14,-39.87"/>
        <param key="pbp.p" value="0.6141"/>
    </edge>
    <edge id="e18" from="v12" to="v17" priority="-1" length="37.26">
        <lane id="e18_0" index="0" allow="passenger" speed="13.89" length="37.26" shape="75.83,-39.93 73.77,-68.72"/>
        <param key="pbp.p" value="0.2873"/>
    </edge>
    <edge id="e19" from="v13" to="v14" priority="-1" length="50.07">
        <lane id="e19_0" index="0" allow="passenger" speed="13.89" length="50.07" shape="119.27,-39.49 158.81,-33.92"/>
        <param key="pbp.p" value="0.323"/>
    </edge>
    <edge id="e2" from="v1" to="v2" priority="-1" length="47.36">
        <lane id="e2_0" index="0" allow="passenger" speed="13.89" length="47.36" shape="42.86,28.30 80.10,31.82"/>
        <param key="pbp.p" value="0.6264"/>
    </edge>
    <edge id="e20" from="v13" to="v18" priority="-1" length="41.82">
        <lane id="e20_0" index="0" allow="passenger" speed="13.89" length="41.82" shape="114.05,-43.26 121.16,-74.18"/>
        <param key="pbp.p" value="0.6231"/>
    </edge>
    <edge id="e21" from="v14" to="v19" priority="-1" length="43.33">
        <lane id="e21_0" index="0" allow="passenger" speed="13.89" length="43.33" shape="161.35,-36.70 153.34,-71.35"/>
        <param key="pbp.p" value="0.2955"/>
    </edge>
    <edge id="e22" from="v15" to="v16" priority="-1" length="37.66">
        <lane id="e22_0" index="0" allow="passenger" speed="13.89" length="37.66" shape="-0.14,-78.15 30.11,-78.38"/>
        <param key="pbp.p" value="0.569"/>
    </edge>
    <edge id="e23" from="v16" to="v17" priority="-1" length="41.17">
        <lane id="e23_0" index="0" allow="passenger" speed="13.89" length="41.17" shape="39.04,-77.94 71.55,-74.79"/>
        <param key="pbp.p" value="0.5491"/>
    </edge>
    <edge id="e24" from="v17" to="v18" priority="-1" length="49.31">
        <lane id="e24_0" index="0" allow="passenger" speed="13.89" length="49.31" shape="78.85,-74.95 118.21,-80.14"/>
        <param key="pbp.p" value="0.3055"/>
    </edge>
    <edge id="e25" from="v18" to="v19" priority="-1" length="30.94">
        <lane id="e25_0" index="0" allow="passenger" speed="13.89" length="30.94" shape="128.26,-80.14 152.64,-75.71"/>
        <param key="pbp.p" value="0.6164"/>
    </edge>
    <edge id="e26" from="v0" to="v10" priority="-1" length="59.90">
        <lane id="e26_0" index="0" allow="passenger" speed="13.89" length="59.90" shape="-2.28,25.80 -1.66,-26.05"/>
        <param key="pbp.p" value="0.5449"/>
    </edge>
    <edge id="e27" from="v2" to="v12" priority="-1" length="69.91">
        <lane id="e27_0" index="0" allow="passenger" speed="13.89" length="69.91" shape="82.73,29.17 76.58,-31.25"/>
        <param key="pbp.p" value="0.354"/>
    </edge>
    <edge id="e28" from="v4" to="v14" priority="-1" length="72.70">
        <lane id="e28_0" index="0" allow="passenger" speed="13.89" length="72.70" shape="153.57,35.90 162.05,-27.62"/>
        <param key="pbp.p" value="0.21"/>
    </edge>
    <edge id="e3" from="v1" to="v6" priority="-1" length="42.88">
        <lane id="e3_0" index="0" allow="passenger" speed="13.89" length="42.88" shape="39.97,34.20 44.64,66.83"/>
        <param key="pbp.p" value="0.4724"/>
    </edge>
    <edge id="e4" from="v2" to="v3" priority="-1" length="39.10">
        <lane id="e4_0" index="0" allow="passenger" speed="13.89" length="39.10" shape="89.05,32.31 119.33,32.54"/>
        <param key="pbp.p" value="0.6834"/>
    </edge>
    <edge id="e5" from="v2" to="v7" priority="-1" length="39.97">
        <lane id="e5_0" index="0" allow="passenger" speed="13.89" length="39.97" shape="86.41,38.10 86.36,69.50"/>
        <param key="pbp.p" value="0.5105"/>
    </edge>
    <edge id="e6" from="v3" to="v4" priority="-1" length="31.30">
        <lane id="e6_0" index="0" allow="passenger" speed="13.89" length="31.30" shape="128.61,33.51 150.55,38.04"/>
        <param key="pbp.p" value="0.1912"/>
    </edge>
    <edge id="e7" from="v3" to="v8" priority="-1" length="47.13">
        <lane id="e7_0" index="0" allow="passenger" speed="13.89" length="47.13" shape="124.93,38.94 120.24,75.83"/>
        <param key="pbp.p" value="0.5608"/>
    </edge>
    <edge id="e8" from="v4" to="v9" priority="-1" length="33.85">
        <lane id="e8_0" index="0" allow="passenger" speed="13.89" length="33.85" shape="156.97,42.76 165.25,68.79"/>
        <param key="pbp.p" value="0.136"/>
    </edge>
    <edge id="e9" from="v5" to="v6" priority="-1" length="47.09">
        <lane id="e9_0" index="0" allow="passenger" speed="13.89" length="47.09" shape="0.03,68.50 38.97,70.06"/>
        <param key="pbp.p" value="0.5962"/>
    </edge>

    <junction id="v0" type="priority" x="-0.73" y="30.12" incLanes="-e0_0 -e26_0 -e1_0" intLanes="" shape="3.63,33.24 3.51,26.84 2.52,25.86 -3.88,25.78 -4.18,33.85 2.21,34.26" radius="1.00">
        <request index="0" response="000010000" foes="100010000"/>
        <request index="1" response="011010000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="000000000" foes="010000100"/>
        <request index="4" response="000000000" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000000" foes="000100010"/>
        <request index="7" response="000011000" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
    </junction>
    <junction id="v1" type="priority" x="37.67" y="29.41" incLanes="-e3_0 -e2_0 e0_0" intLanes="" shape="35.22,34.88 41.55,33.97 42.41,33.07 43.01,26.70 33.78,26.28 33.90,32.68" radius="1.00">
        <request index="0" response="000010000" foes="100010000"/>
        <request index="1" response="011010000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="000000000" foes="010000100"/>
        <request index="4" response="000000000" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000000" foes="000100010"/>
        <request index="7" response="000011000" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
    </junction>
    <junction id="v10" type="priority" x="-0.02" y="-29.78" incLanes="-e13_0 -e14_0 e26_0" intLanes="" shape="4.80,-27.23 3.90,-33.57 2.84,-34.43 -3.54,-33.94 -3.26,-26.07 3.14,-26.00" radius="1.00">
        <request index="0" response="000010000" foes="100010000"/>
        <request index="1" response="011010000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="000000000" foes="010000100"/>
        <request index="4" response="000000000" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000000" foes="000100010"/>
        <request index="7" response="000011000" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
    </junction>
    <junction id="v11" type="priority" x="37.25" y="-35.07" incLanes="-e15_0 -e16_0 e13_0" intLanes="" shape="41.31,-31.93 41.21,-38.33 40.14,-39.31 33.76,-38.83 32.84,-37.68 33.74,-31.34" radius="1.00">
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
    <junction id="v12" type="priority" x="77.74" y="-35.67" incLanes="e27_0 -e17_0 -e18_0 e15_0" intLanes="" shape="74.99,-31.09 81.36,-31.74 82.25,-32.81 81.76,-39.19 80.62,-40.27 74.24,-39.82 73.31,-38.80 73.40,-32.41" radius="1.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000"/>
        <request index="2"  response="0000001100000000" foes="0110001111100000"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100"/>
        <request index="10" response="0000000000000011" foes="1110000001100011"/>
        <request index="11" response="0001000001000010" foes="0001000001000010"/>
        <request index="12" response="0000000000000010" foes="0000100001000010"/>
        <request index="13" response="0000011100000110" foes="0000011111000110"/>
        <request index="14" response="0000011000110110" foes="0000011000111110"/>
        <request index="15" response="0000010000100001" foes="0000010000100001"/>
    </junction>
    <junction id="v13" type="priority" x="114.60" y="-38.53" incLanes="-e19_0 -e20_0 e17_0" intLanes="" shape="118.60,-34.74 119.49,-41.07 118.73,-42.19 112.49,-43.62 111.01,-41.46 111.51,-35.08" radius="1.00">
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
    <junction id="v14" type="priority" x="164.19" y="-31.55" incLanes="-e21_0 e19_0 e28_0" intLanes="" shape="166.03,-37.79 159.80,-36.34 159.03,-35.51 158.14,-29.17 160.47,-27.83 166.81,-26.99" radius="1.00">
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
    <junction id="v15" type="priority" x="-3.55" y="-76.52" incLanes="e14_0 -e22_0" intLanes="" shape="-6.48,-72.86 -0.10,-73.35 -0.15,-79.75" radius="1.00">
        <request index="0" response="0000" foes="1000"/>
        <request index="1" response="0100" foes="0100"/>
        <request index="2" response="0000" foes="0010"/>
        <request index="3" response="0001" foes="0001"/>
        <param key="sap.goals" value="1"/>
    </junction>
    <junction id="v16" type="priority" x="34.11" y="-76.81" incLanes="e16_0 -e23_0 e22_0" intLanes="" shape="31.28,-71.78 37.66,-72.26 38.58,-73.16 39.20,-79.53 30.09,-79.98 30.14,-73.58" radius="1.00">
        <request index="0" response="000010000" foes="100010000"/>
        <request index="1" response="011010000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="000000000" foes="010000100"/>
        <request index="4" response="000000000" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000000" foes="000100010"/>
        <request index="7" response="000011000" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
        <param key="sap.goals" value="0"/>
    </junction>
    <junction id="v17" type="priority" x="75.08" y="-72.84" incLanes="e18_0 -e24_0 e23_0" intLanes="" shape="72.17,-68.61 78.56,-69.06 79.48,-70.19 78.64,-76.54 71.70,-76.38 71.09,-70.01" radius="1.00">
        <request index="0" response="000010000" foes="100010000"/>
        <request index="1" response="011010000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="000000000" foes="010000100"/>
        <request index="4" response="000000000" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000000" foes="000100010"/>
        <request index="7" response="000011000" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
    </junction>
    <junction id="v18" type="priority" x="123.98" y="-79.29" incLanes="-e25_0 e24_0 e20_0" intLanes="" shape="127.40,-75.42 128.54,-81.71 118.00,-81.73 118.84,-75.38 119.60,-74.54 125.84,-73.10" radius="1.00">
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
    <junction id="v19" type="priority" x="154.42" y="-73.76" incLanes="e21_0 e25_0" intLanes="" shape="151.78,-70.99 158.01,-72.43 152.92,-77.28" radius="1.00">
        <request index="0" response="0000" foes="1000"/>
        <request index="1" response="0100" foes="0100"/>
        <request index="2" response="0000" foes="0010"/>
        <request index="3" response="0001" foes="0001"/>
    </junction>
    <junction id="v2" type="priority" x="84.82" y="33.88" incLanes="-e4_0 -e27_0 e2_0 -e5_0" intLanes="" shape="89.01,37.11 89.06,30.71 87.51,28.68 81.14,29.33 80.25,30.23 79.64,36.60 81.61,38.09 88.01,38.10" radius="1.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000"/>
        <request index="2"  response="0000001100000000" foes="0110001111100000"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100"/>
        <request index="10" response="0000000000000011" foes="1110000001100011"/>
        <request index="11" response="0001000001000010" foes="0001000001000010"/>
        <request index="12" response="0000000000000010" foes="0000100001000010"/>
        <request index="13" response="0000011100000110" foes="0000011111000110"/>
        <request index="14" response="0000011000110110" foes="0000011000111110"/>
        <request index="15" response="0000010000100001" foes="0000010000100001"/>
    </junction>
    <junction id="v3" type="priority" x="123.92" y="34.17" incLanes="-e6_0 e4_0 -e7_0" intLanes="" shape="127.64,38.21 128.93,31.94 119.34,30.94 119.29,37.34 120.17,38.34 126.51,39.14" radius="1.00">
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
    <junction id="v4" type="priority" x="154.57" y="40.51" incLanes="-e8_0 -e28_0 e6_0" intLanes="" shape="152.39,44.22 158.49,42.28 158.33,36.54 151.99,35.69 150.87,36.48 149.58,42.74" radius="1.00">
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
    <junction id="v5" type="priority" x="-3.31" y="69.97" incLanes="-e9_0 e1_0" intLanes="" shape="-0.16,73.30 0.10,66.90 -6.29,66.49" radius="1.00">
        <request index="0" response="0000" foes="1000"/>
        <request index="1" response="0100" foes="0100"/>
        <request index="2" response="0000" foes="0010"/>
        <request index="3" response="0001" foes="0001"/>
        <param key="sap.starts" value="0"/>
    </junction>
    <junction id="v6" type="priority" x="43.74" y="71.85" incLanes="-e10_0 e3_0 e9_0" intLanes="" shape="47.22,75.22 47.53,68.83 46.22,66.60 39.89,67.51 39.03,68.46 38.77,74.85" radius="1.00">
        <request index="0" response="000000000" foes="100010000"/>
        <request index="1" response="011000000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="010000000" foes="010000100"/>
        <request index="4" response="010000011" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000000" foes="000100010"/>
        <request index="7" response="000000000" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
        <param key="sap.starts" value="1"/>
    </junction>
    <junction id="v7" type="priority" x="84.75" y="73.85" incLanes="-e11_0 e5_0 e10_0" intLanes="" shape="87.60,77.73 88.93,71.47 87.96,69.50 81.56,69.49 80.56,70.44 80.25,76.83" radius="1.00">
        <request index="0" response="000000000" foes="100010000"/>
        <request index="1" response="011000000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="010000000" foes="010000100"/>
        <request index="4" response="010000011" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000000" foes="000100010"/>
        <request index="7" response="000000000" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
        <param key="sap.starts" value="2"/>
    </junction>
    <junction id="v8" type="priority" x="117.98" y="80.92" incLanes="-e12_0 e7_0 e11_0" intLanes="" shape="123.78,83.16 122.69,76.85 121.83,76.03 115.48,75.23 114.27,76.86 112.93,83.12" radius="1.00">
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
    <junction id="v9" type="priority" x="164.84" y="72.77" incLanes="e8_0 e12_0" intLanes="" shape="166.78,68.30 160.68,70.25 161.77,76.55" radius="1.00">
        <request index="0" response="0000" foes="1000"/>
        <request index="1" response="0100" foes="0100"/>
        <request index="2" response="0000" foes="0010"/>
        <request index="3" response="0001" foes="0001"/>
    </junction>

    <connection from="-e0" to="e1" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e0" to="e26" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e0" to="e0" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e1" to="e26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e1" to="e0" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e1" to="e1" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e10" to="-e9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e10" to="-e3" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e10" to="e10" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e11" to="-e10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e11" to="-e5" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e11" to="e11" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e12" to="-e11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e12" to="-e7" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e12" to="e12" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e13" to="-e26" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e13" to="e14" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e13" to="e13" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e14" to="e13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e14" to="-e26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e14" to="e14" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e15" to="-e13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e15" to="e16" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e15" to="e15" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e16" to="e15" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e16" to="-e13" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e16" to="e16" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e17" to="-e27" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e17" to="-e15" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-e17" to="e18" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e17" to="e17" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e18" to="e17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e18" to="-e27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e18" to="-e15" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e18" to="e18" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e19" to="-e17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e19" to="e20" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e19" to="e19" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e2" to="e3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e2" to="-e0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e2" to="e2" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e20" to="e19" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e20" to="-e17" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e20" to="e20" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e21" to="-e28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e21" to="-e19" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e21" to="e21" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e22" to="-e14" fromLane="0" toLane="0" keepClear="0" dir="r" state="M"/>
    <connection from="-e22" to="e22" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e23" to="-e16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e23" to="-e22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e23" to="e23" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e24" to="-e18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e24" to="-e23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e24" to="e24" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e25" to="-e20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e25" to="-e24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e25" to="e25" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e26" to="e0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e26" to="e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e26" to="e26" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e27" to="e4" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e27" to="e5" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-e27" to="-e2" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e27" to="e27" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e28" to="e8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e28" to="-e6" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e28" to="e28" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e3" to="-e0" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e3" to="e2" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e3" to="e3" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e4" to="e5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e4" to="-e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e4" to="e27" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e4" to="e4" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e5" to="-e2" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e5" to="e27" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-e5" to="e4" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e5" to="e5" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e6" to="e7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e6" to="-e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e6" to="e6" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e7" to="-e4" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e7" to="e6" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e7" to="e7" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e8" to="-e6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e8" to="e28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e8" to="e8" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e9" to="-e1" fromLane="0" toLane="0" keepClear="0" dir="l" state="M"/>
    <connection from="-e9" to="e9" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e0" to="e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e0" to="e3" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e0" to="-e0" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e1" to="e9" fromLane="0" toLane="0" keepClear="0" dir="r" state="M"/>
    <connection from="e1" to="-e1" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e10" to="-e5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e10" to="e11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e10" to="-e10" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e11" to="-e7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e11" to="e12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e11" to="-e11" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e12" to="-e8" fromLane="0" toLane="0" keepClear="0" dir="r" state="M"/>
    <connection from="e12" to="-e12" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e13" to="e16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e13" to="e15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e13" to="-e13" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e14" to="e22" fromLane="0" toLane="0" keepClear="0" dir="l" state="M"/>
    <connection from="e14" to="-e14" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e15" to="e18" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e15" to="e17" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="e15" to="-e27" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e15" to="-e15" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e16" to="-e22" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e16" to="e23" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e16" to="-e16" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e17" to="e20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e17" to="e19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e17" to="-e17" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e18" to="-e23" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e18" to="e24" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e18" to="-e18" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e19" to="e21" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e19" to="-e28" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e19" to="-e19" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e2" to="e27" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e2" to="e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e2" to="e5" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e2" to="-e2" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e20" to="-e24" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e20" to="e25" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e20" to="-e20" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e21" to="-e25" fromLane="0" toLane="0" keepClear="0" dir="r" state="M"/>
    <connection from="e21" to="-e21" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e22" to="e23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e22" to="-e16" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e22" to="-e22" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e23" to="e24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e23" to="-e18" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e23" to="-e23" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e24" to="e25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e24" to="-e20" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e24" to="-e24" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e25" to="-e21" fromLane="0" toLane="0" keepClear="0" dir="l" state="M"/>
    <connection from="e25" to="-e25" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e26" to="e14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e26" to="e13" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e26" to="-e26" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e27" to="-e15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e27" to="e18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e27" to="e17" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e27" to="-e27" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e28" to="-e19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e28" to="e21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e28" to="-e28" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e3" to="e10" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e3" to="-e9" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e3" to="-e3" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e4" to="e6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e4" to="e7" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e4" to="-e4" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e5" to="e11" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e5" to="-e10" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e5" to="-e5" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e6" to="e28" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e6" to="e8" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e6" to="-e6" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e7" to="e12" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e7" to="-e11" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e7" to="-e7" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e8" to="-e12" fromLane="0" toLane="0" keepClear="0" dir="l" state="M"/>
    <connection from="e8" to="-e8" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e9" to="-e3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e9" to="e10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e9" to="-e9" fromLane="0" toLane="0" dir="t" state="m"/>

</net>
