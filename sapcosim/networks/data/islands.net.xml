<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T09:38:45.921415+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="plain.nod.xml"/>
        <edge-files value="plain.edg.xml"/>
    </input>

    <output>
        <output-file value="islands.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-12.08,-12.49,199.07,109.03" origBoundary="-12.08,-12.49,199.07,109.03" projParameter="!"/>

    <edge id="-e0" from="v1" to="v0" priority="-1" length="17.77">
        <lane id="-e0_0" index="0" allow="passenger" speed="13.89" length="17.77" shape="-9.30,14.21 -5.09,15.71"/>
        <param key="pbp.p" value="0.0776"/>
    </edge>
    <edge id="-e1" from="v2" to="v1" priority="-1" length="18.04">
        <lane id="-e1_0" index="0" allow="passenger" speed="13.89" length="18.04" shape="-10.39,8.17 -10.36,12.71"/>
        <param key="pbp.p" value="0.0054"/>
    </edge>
    <edge id="-e10" from="v5" to="v9" priority="-1" length="13.33">
        <lane id="-e10_0" index="0" allow="passenger" speed="13.89" length="13.33" shape="102.85,-1.03 102.74,-3.48"/>
        <param key="pbp.p" value="0.1836"/>
    </edge>
    <edge id="-e11" from="v7" to="v5" priority="-1" length="24.16">
        <lane id="-e11_0" index="0" allow="passenger" speed="13.89" length="24.16" shape="90.67,-0.89 93.35,-0.24"/>
        <param key="pbp.p" value="0.1859"/>
    </edge>
    <edge id="-e12" from="v11" to="v10" priority="-1" length="13.82">
        <lane id="-e12_0" index="0" allow="passenger" speed="13.89" length="13.82" shape="170.26,2.51 170.78,3.84"/>
        <param key="pbp.p" value="0.096"/>
    </edge>
    <edge id="-e13" from="v12" to="v11" priority="-1" length="17.84">
        <lane id="-e13_0" index="0" allow="passenger" speed="13.89" length="17.84" shape="173.35,-2.24 171.33,-0.89"/>
        <param key="pbp.p" value="0.1154"/>
    </edge>
    <edge id="-e14" from="v13" to="v12" priority="-1" length="15.73">
        <lane id="-e14_0" index="0" allow="passenger" speed="13.89" length="15.73" shape="189.84,0.95 185.09,-4.51"/>
        <param key="pbp.p" value="0.001"/>
    </edge>
    <edge id="-e15" from="v14" to="v13" priority="-1" length="14.77">
        <lane id="-e15_0" index="0" allow="passenger" speed="13.89" length="14.77" shape="184.92,10.74 189.98,2.86"/>
        <param key="pbp.p" value="0.1939"/>
    </edge>
    <edge id="-e16" from="v10" to="v14" priority="-1" length="12.25">
        <lane id="-e16_0" index="0" allow="passenger" speed="13.89" length="12.25" shape="177.90,11.70 181.49,12.14"/>
        <param key="pbp.p" value="0.1685"/>
    </edge>
    <edge id="-e17" from="v12" to="v10" priority="-1" length="24.82">
        <lane id="-e17_0" index="0" allow="passenger" speed="13.89" length="24.82" shape="179.09,1.35 177.44,5.18"/>
        <param key="pbp.p" value="0.0483"/>
    </edge>
    <edge id="-e18" from="v16" to="v15" priority="-1" length="15.70">
        <lane id="-e18_0" index="0" allow="passenger" speed="13.89" length="15.70" shape="-9.03,96.62 -7.60,99.04"/>
        <param key="pbp.p" value="0.0288"/>
    </edge>
    <edge id="-e19" from="v17" to="v16" priority="-1" length="17.32">
        <lane id="-e19_0" index="0" allow="passenger" speed="13.89" length="17.32" shape="-6.90,92.30 -8.91,94.80"/>
        <param key="pbp.p" value="0.063"/>
    </edge>
    <edge id="-e2" from="v3" to="v2" priority="-1" length="19.97">
        <lane id="-e2_0" index="0" allow="passenger" speed="13.89" length="19.97" shape="4.19,-5.96 -6.33,-3.02"/>
        <param key="pbp.p" value="0.0562"/>
    </edge>
    <edge id="-e20" from="v18" to="v17" priority="-1" length="16.52">
        <lane id="-e20_0" index="0" allow="passenger" speed="13.89" length="16.52" shape="11.23,88.04 3.53,85.24"/>
        <param key="pbp.p" value="0.0958"/>
    </edge>
    <edge id="-e21" from="v19" to="v18" priority="-1" length="16.68">
        <lane id="-e21_0" index="0" allow="passenger" speed="13.89" length="16.68" shape="13.28,99.66 13.23,91.57"/>
        <param key="pbp.p" value="0.0141"/>
    </edge>
    <edge id="-e22" from="v15" to="v19" priority="-1" length="19.03">
        <lane id="-e22_0" index="0" allow="passenger" speed="13.89" length="19.03" shape="1.49,106.10 11.12,103.64"/>
        <param key="pbp.p" value="0.0082"/>
    </edge>
    <edge id="-e23" from="v17" to="v15" priority="-1" length="27.17">
        <lane id="-e23_0" index="0" allow="passenger" speed="13.89" length="27.17" shape="-0.36,94.00 -0.84,98.58"/>
        <param key="pbp.p" value="0.1985"/>
    </edge>
    <edge id="-e24" from="v21" to="v20" priority="-1" length="12.07">
        <lane id="-e24_0" index="0" allow="passenger" speed="13.89" length="12.07" shape="90.24,74.57 90.12,74.72"/>
        <param key="pbp.p" value="0.1241"/>
    </edge>
    <edge id="-e25" from="v22" to="v21" priority="-1" length="15.15">
        <lane id="-e25_0" index="0" allow="passenger" speed="13.89" length="15.15" shape="92.80,74.03 92.61,73.97"/>
        <param key="pbp.p" value="0.0837"/>
    </edge>
    <edge id="-e26" from="v23" to="v22" priority="-1" length="16.29">
        <lane id="-e26_0" index="0" allow="passenger" speed="13.89" length="16.29" shape="101.24,87.61 102.33,81.82"/>
        <param key="pbp.p" value="0.008"/>
    </edge>
    <edge id="-e27" from="v24" to="v23" priority="-1" length="12.38">
        <lane id="-e27_0" index="0" allow="passenger" speed="13.89" length="12.38" shape="92.62,91.79 98.42,91.22"/>
        <param key="pbp.p" value="0.1896"/>
    </edge>
    <edge id="-e28" from="v20" to="v24" priority="-1" length="14.43">
        <lane id="-e28_0" index="0" allow="passenger" speed="13.89" length="14.43" shape="86.80,84.83 88.49,88.05"/>
        <param key="pbp.p" value="0.096"/>
    </edge>
    <edge id="-e29" from="v22" to="v20" priority="-1" length="22.46">
        <lane id="-e29_0" index="0" allow="passenger" speed="13.89" length="22.46" shape="92.96,80.52 92.77,80.56"/>
        <param key="pbp.p" value="0.099"/>
    </edge>
    <edge id="-e3" from="v4" to="v3" priority="-1" length="18.78">
        <lane id="-e3_0" index="0" allow="passenger" speed="13.89" length="18.78" shape="13.29,5.90 8.73,-2.31"/>
        <param key="pbp.p" value="0.0759"/>
    </edge>
    <edge id="-e30" from="v26" to="v25" priority="-1" length="17.52">
        <lane id="-e30_0" index="0" allow="passenger" speed="13.89" length="17.52" shape="196.82,88.68 195.40,82.51"/>
        <param key="pbp.p" value="0.0799"/>
    </edge>
    <edge id="-e31" from="v27" to="v26" priority="-1" length="20.65">
        <lane id="-e31_0" index="0" allow="passenger" speed="13.89" length="20.65" shape="188.29,92.55 195.67,90.58"/>
        <param key="pbp.p" value="0.1071"/>
    </edge>
    <edge id="-e32" from="v28" to="v27" priority="-1" length="18.05">
        <lane id="-e32_0" index="0" allow="passenger" speed="13.89" length="18.05" shape="177.01,82.98 178.61,88.79"/>
        <param key="pbp.p" value="0.1585"/>
    </edge>
    <edge id="-e33" from="v25" to="v28" priority="-1" length="21.41">
        <lane id="-e33_0" index="0" allow="passenger" speed="13.89" length="21.41" shape="186.20,78.05 178.88,79.80"/>
        <param key="pbp.p" value="0.0188"/>
    </edge>
    <edge id="-e34" from="v27" to="v25" priority="-1" length="27.53">
        <lane id="-e34_0" index="0" allow="passenger" speed="13.89" length="27.53" shape="183.59,87.65 188.27,81.11"/>
        <param key="pbp.p" value="0.0829"/>
    </edge>
    <edge id="-e35" from="v7" to="v4" priority="-1" length="65.65">
        <lane id="-e35_0" index="0" allow="passenger" speed="13.89" length="65.65" shape="78.48,0.49 19.68,9.10"/>
        <param key="pbp.p" value="0.2219"/>
    </edge>
    <edge id="-e36" from="v8" to="v3" priority="-1" length="79.85">
        <lane id="-e36_0" index="0" allow="passenger" speed="13.89" length="79.85" shape="80.42,-10.57 13.36,-7.16"/>
        <param key="pbp.p" value="0.201"/>
    </edge>
    <edge id="-e37" from="v17" to="v0" priority="-1" length="61.30">
        <lane id="-e37_0" index="0" allow="passenger" speed="13.89" length="61.30" shape="-2.00,78.41 2.89,24.27"/>
        <param key="pbp.p" value="0.3519"/>
    </edge>
    <edge id="-e38" from="v11" to="v5" priority="-1" length="62.93">
        <lane id="-e38_0" index="0" allow="passenger" speed="13.89" length="62.93" shape="164.24,1.59 109.07,5.46"/>
        <param key="pbp.p" value="0.2782"/>
    </edge>
    <edge id="-e39" from="v10" to="v9" priority="-1" length="71.80">
        <lane id="-e39_0" index="0" allow="passenger" speed="13.89" length="71.80" shape="164.67,11.83 108.92,-5.93"/>
        <param key="pbp.p" value="0.2344"/>
    </edge>
    <edge id="-e4" from="v0" to="v4" priority="-1" length="17.32">
        <lane id="-e4_0" index="0" allow="passenger" speed="13.89" length="17.32" shape="6.95,16.10 12.91,9.36"/>
        <param key="pbp.p" value="0.1792"/>
    </edge>
    <edge id="-e40" from="v21" to="v6" priority="-1" length="62.09">
        <lane id="-e40_0" index="0" allow="passenger" speed="13.89" length="62.09" shape="88.93,68.43 87.28,12.95"/>
        <param key="pbp.p" value="0.46"/>
    </edge>
    <edge id="-e41" from="v25" to="v14" priority="-1" length="61.02">
        <lane id="-e41_0" index="0" allow="passenger" speed="13.89" length="61.02" shape="192.87,70.59 183.64,17.74"/>
        <param key="pbp.p" value="0.3719"/>
    </edge>
    <edge id="-e42" from="v20" to="v18" priority="-1" length="68.46">
        <lane id="-e42_0" index="0" allow="passenger" speed="13.89" length="68.46" shape="79.96,82.81 18.87,88.85"/>
        <param key="pbp.p" value="0.5313"/>
    </edge>
    <edge id="-e43" from="v24" to="v19" priority="-1" length="75.48">
        <lane id="-e43_0" index="0" allow="passenger" speed="13.89" length="75.48" shape="84.39,96.05 19.75,105.25"/>
        <param key="pbp.p" value="0.2792"/>
    </edge>
    <edge id="-e44" from="v28" to="v22" priority="-1" length="69.42">
        <lane id="-e44_0" index="0" allow="passenger" speed="13.89" length="69.42" shape="170.92,80.72 108.66,78.22"/>
        <param key="pbp.p" value="0.5301"/>
    </edge>
    <edge id="-e45" from="v27" to="v23" priority="-1" length="77.27">
        <lane id="-e45_0" index="0" allow="passenger" speed="13.89" length="77.27" shape="173.60,97.95 106.52,94.33"/>
        <param key="pbp.p" value="0.5807"/>
    </edge>
    <edge id="-e5" from="v2" to="v0" priority="-1" length="29.37">
        <lane id="-e5_0" index="0" allow="passenger" speed="13.89" length="29.37" shape="-4.30,5.21 -0.26,10.96"/>
        <param key="pbp.p" value="0.1836"/>
    </edge>
    <edge id="-e6" from="v6" to="v5" priority="-1" length="16.80">
        <lane id="-e6_0" index="0" allow="passenger" speed="13.89" length="16.80" shape="91.51,6.92 92.76,6.50"/>
        <param key="pbp.p" value="0.0509"/>
    </edge>
    <edge id="-e7" from="v7" to="v6" priority="-1" length="13.39">
        <lane id="-e7_0" index="0" allow="passenger" speed="13.89" length="13.39" shape="87.81,5.27 88.17,5.80"/>
        <param key="pbp.p" value="0.1985"/>
    </edge>
    <edge id="-e8" from="v8" to="v7" priority="-1" length="12.35">
        <lane id="-e8_0" index="0" allow="passenger" speed="13.89" length="12.35" shape="85.30,-5.93 84.98,-5.30"/>
        <param key="pbp.p" value="0.0289"/>
    </edge>
    <edge id="-e9" from="v9" to="v8" priority="-1" length="17.50">
        <lane id="-e9_0" index="0" allow="passenger" speed="13.89" length="17.50" shape="100.32,-8.25 89.93,-10.28"/>
        <param key="pbp.p" value="0.1857"/>
    </edge>
    <edge id="e0" from="v0" to="v1" priority="-1" length="17.77">
        <lane id="e0_0" index="0" allow="passenger" speed="13.89" length="17.77" shape="-6.17,18.72 -10.37,17.22"/>
        <param key="pbp.p" value="0.0776"/>
    </edge>
    <edge id="e1" from="v1" to="v2" priority="-1" length="18.04">
        <lane id="e1_0" index="0" allow="passenger" speed="13.89" length="18.04" shape="-13.56,12.74 -13.59,8.19"/>
        <param key="pbp.p" value="0.0054"/>
    </edge>
    <edge id="e10" from="v9" to="v5" priority="-1" length="13.33">
        <lane id="e10_0" index="0" allow="passenger" speed="13.89" length="13.33" shape="105.93,-3.63 106.05,-1.18"/>
        <param key="pbp.p" value="0.1836"/>
    </edge>
    <edge id="e11" from="v5" to="v7" priority="-1" length="24.16">
        <lane id="e11_0" index="0" allow="passenger" speed="13.89" length="24.16" shape="92.60,2.87 89.91,2.22"/>
        <param key="pbp.p" value="0.1859"/>
    </edge>
    <edge id="e12" from="v10" to="v11" priority="-1" length="13.82">
        <lane id="e12_0" index="0" allow="passenger" speed="13.89" length="13.82" shape="167.80,5.00 167.28,3.66"/>
        <param key="pbp.p" value="0.096"/>
    </edge>
    <edge id="e13" from="v11" to="v12" priority="-1" length="17.84">
        <lane id="e13_0" index="0" allow="passenger" speed="13.89" length="17.84" shape="169.55,-3.55 171.58,-4.90"/>
        <param key="pbp.p" value="0.1154"/>
    </edge>
    <edge id="e14" from="v12" to="v13" priority="-1" length="15.73">
        <lane id="e14_0" index="0" allow="passenger" speed="13.89" length="15.73" shape="187.50,-6.61 192.25,-1.15"/>
        <param key="pbp.p" value="0.001"/>
    </edge>
    <edge id="e15" from="v13" to="v14" priority="-1" length="14.77">
        <lane id="e15_0" index="0" allow="passenger" speed="13.89" length="14.77" shape="192.67,4.59 187.61,12.47"/>
        <param key="pbp.p" value="0.1939"/>
    </edge>
    <edge id="e16" from="v14" to="v10" priority="-1" length="12.25">
        <lane id="e16_0" index="0" allow="passenger" speed="13.89" length="12.25" shape="181.10,15.32 177.51,14.87"/>
        <param key="pbp.p" value="0.1685"/>
    </edge>
    <edge id="e17" from="v10" to="v12" priority="-1" length="24.82">
        <lane id="e17_0" index="0" allow="passenger" speed="13.89" length="24.82" shape="174.50,3.91 176.15,0.08"/>
        <param key="pbp.p" value="0.0483"/>
    </edge>
    <edge id="e18" from="v15" to="v16" priority="-1" length="15.70">
        <lane id="e18_0" index="0" allow="passenger" speed="13.89" length="15.70" shape="-10.35,100.67 -11.79,98.25"/>
        <param key="pbp.p" value="0.0288"/>
    </edge>
    <edge id="e19" from="v16" to="v17" priority="-1" length="17.32">
        <lane id="e19_0" index="0" allow="passenger" speed="13.89" length="17.32" shape="-11.41,92.80 -9.40,90.30"/>
        <param key="pbp.p" value="0.063"/>
    </edge>
    <edge id="e2" from="v2" to="v3" priority="-1" length="19.97">
        <lane id="e2_0" index="0" allow="passenger" speed="13.89" length="19.97" shape="-7.19,-6.11 3.33,-9.04"/>
        <param key="pbp.p" value="0.0562"/>
    </edge>
    <edge id="e20" from="v17" to="v18" priority="-1" length="16.52">
        <lane id="e20_0" index="0" allow="passenger" speed="13.89" length="16.52" shape="4.62,82.24 12.32,85.03"/>
        <param key="pbp.p" value="0.0958"/>
    </edge>
    <edge id="e21" from="v18" to="v19" priority="-1" length="16.68">
        <lane id="e21_0" index="0" allow="passenger" speed="13.89" length="16.68" shape="16.43,91.55 16.48,99.65"/>
        <param key="pbp.p" value="0.0141"/>
    </edge>
    <edge id="e22" from="v19" to="v15" priority="-1" length="19.03">
        <lane id="e22_0" index="0" allow="passenger" speed="13.89" length="19.03" shape="11.91,106.74 2.28,109.20"/>
        <param key="pbp.p" value="0.0082"/>
    </edge>
    <edge id="e23" from="v15" to="v17" priority="-1" length="27.17">
        <lane id="e23_0" index="0" allow="passenger" speed="13.89" length="27.17" shape="-4.02,98.25 -3.54,93.67"/>
        <param key="pbp.p" value="0.1985"/>
    </edge>
    <edge id="e24" from="v20" to="v21" priority="-1" length="12.07">
        <lane id="e24_0" index="0" allow="passenger" speed="13.89" length="12.07" shape="87.65,72.69 87.78,72.53"/>
        <param key="pbp.p" value="0.1241"/>
    </edge>
    <edge id="e25" from="v21" to="v22" priority="-1" length="15.15">
        <lane id="e25_0" index="0" allow="passenger" speed="13.89" length="15.15" shape="93.64,70.94 93.83,71.00"/>
        <param key="pbp.p" value="0.0837"/>
    </edge>
    <edge id="e26" from="v22" to="v23" priority="-1" length="16.29">
        <lane id="e26_0" index="0" allow="passenger" speed="13.89" length="16.29" shape="105.47,82.41 104.39,88.20"/>
        <param key="pbp.p" value="0.008"/>
    </edge>
    <edge id="e27" from="v23" to="v24" priority="-1" length="12.38">
        <lane id="e27_0" index="0" allow="passenger" speed="13.89" length="12.38" shape="98.73,94.40 92.94,94.97"/>
        <param key="pbp.p" value="0.1896"/>
    </edge>
    <edge id="e28" from="v24" to="v20" priority="-1" length="14.43">
        <lane id="e28_0" index="0" allow="passenger" speed="13.89" length="14.43" shape="85.65,89.53 83.97,86.32"/>
        <param key="pbp.p" value="0.096"/>
    </edge>
    <edge id="e29" from="v20" to="v22" priority="-1" length="22.46">
        <lane id="e29_0" index="0" allow="passenger" speed="13.89" length="22.46" shape="92.13,77.42 92.33,77.38"/>
        <param key="pbp.p" value="0.099"/>
    </edge>
    <edge id="e3" from="v3" to="v4" priority="-1" length="18.78">
        <lane id="e3_0" index="0" allow="passenger" speed="13.89" length="18.78" shape="11.53,-3.86 16.09,4.35"/>
        <param key="pbp.p" value="0.0759"/>
    </edge>
    <edge id="e30" from="v25" to="v26" priority="-1" length="17.52">
        <lane id="e30_0" index="0" allow="passenger" speed="13.89" length="17.52" shape="198.52,81.79 199.94,87.96"/>
        <param key="pbp.p" value="0.0799"/>
    </edge>
    <edge id="e31" from="v26" to="v27" priority="-1" length="20.65">
        <lane id="e31_0" index="0" allow="passenger" speed="13.89" length="20.65" shape="196.49,93.67 189.11,95.64"/>
        <param key="pbp.p" value="0.1071"/>
    </edge>
    <edge id="e32" from="v27" to="v28" priority="-1" length="18.05">
        <lane id="e32_0" index="0" allow="passenger" speed="13.89" length="18.05" shape="175.53,89.64 173.92,83.83"/>
        <param key="pbp.p" value="0.1585"/>
    </edge>
    <edge id="e33" from="v28" to="v25" priority="-1" length="21.41">
        <lane id="e33_0" index="0" allow="passenger" speed="13.89" length="21.41" shape="178.14,76.69 185.46,74.94"/>
        <param key="pbp.p" value="0.0188"/>
    </edge>
    <edge id="e34" from="v25" to="v27" priority="-1" length="27.53">
        <lane id="e34_0" index="0" allow="passenger" speed="13.89" length="27.53" shape="190.87,82.98 186.19,89.52"/>
        <param key="pbp.p" value="0.0829"/>
    </edge>
    <edge id="e35" from="v4" to="v7" priority="-1" length="65.65">
        <lane id="e35_0" index="0" allow="passenger" speed="13.89" length="65.65" shape="19.22,5.93 78.02,-2.68"/>
        <param key="pbp.p" value="0.2219"/>
    </edge>
    <edge id="e36" from="v3" to="v8" priority="-1" length="79.85">
        <lane id="e36_0" index="0" allow="passenger" speed="13.89" length="79.85" shape="13.20,-10.36 80.25,-13.76"/>
        <param key="pbp.p" value="0.201"/>
    </edge>
    <edge id="e37" from="v0" to="v17" priority="-1" length="61.30">
        <lane id="e37_0" index="0" allow="passenger" speed="13.89" length="61.30" shape="6.08,24.56 1.19,78.69"/>
        <param key="pbp.p" value="0.3519"/>
    </edge>
    <edge id="e38" from="v5" to="v11" priority="-1" length="62.93">
        <lane id="e38_0" index="0" allow="passenger" speed="13.89" length="62.93" shape="108.85,2.27 164.02,-1.60"/>
        <param key="pbp.p" value="0.2782"/>
    </edge>
    <edge id="e39" from="v9" to="v10" priority="-1" length="71.80">
        <lane id="e39_0" index="0" allow="passenger" speed="13.89" length="71.80" shape="109.89,-8.97 165.64,8.78"/>
        <param key="pbp.p" value="0.2344"/>
    </edge>
    <edge id="e4" from="v4" to="v0" priority="-1" length="17.32">
        <lane id="e4_0" index="0" allow="passenger" speed="13.89" length="17.32" shape="15.31,11.48 9.35,18.22"/>
        <param key="pbp.p" value="0.1792"/>
    </edge>
    <edge id="e40" from="v6" to="v21" priority="-1" length="62.09">
        <lane id="e40_0" index="0" allow="passenger" speed="13.89" length="62.09" shape="90.48,12.85 92.12,68.33"/>
        <param key="pbp.p" value="0.46"/>
    </edge>
    <edge id="e41" from="v14" to="v25" priority="-1" length="61.02">
        <lane id="e41_0" index="0" allow="passenger" speed="13.89" length="61.02" shape="186.80,17.18 196.03,70.04"/>
        <param key="pbp.p" value="0.3719"/>
    </edge>
    <edge id="e42" from="v18" to="v20" priority="-1" length="68.46">
        <lane id="e42_0" index="0" allow="passenger" speed="13.89" length="68.46" shape="18.55,85.66 79.64,79.63"/>
        <param key="pbp.p" value="0.5313"/>
    </edge>
    <edge id="e43" from="v19" to="v24" priority="-1" length="75.48">
        <lane id="e43_0" index="0" allow="passenger" speed="13.89" length="75.48" shape="19.30,102.08 83.94,92.89"/>
        <param key="pbp.p" value="0.2792"/>
    </edge>
    <edge id="e44" from="v22" to="v28" priority="-1" length="69.42">
        <lane id="e44_0" index="0" allow="passenger" speed="13.89" length="69.42" shape="108.79,75.02 171.05,77.52"/>
        <param key="pbp.p" value="0.5301"/>
    </edge>
    <edge id="e45" from="v23" to="v27" priority="-1" length="77.27">
        <lane id="e45_0" index="0" allow="passenger" speed="13.89" length="77.27" shape="106.69,91.13 173.77,94.76"/>
        <param key="pbp.p" value="0.5807"/>
    </edge>
    <edge id="e5" from="v0" to="v2" priority="-1" length="29.37">
        <lane id="e5_0" index="0" allow="passenger" speed="13.89" length="29.37" shape="-2.88,12.80 -6.92,7.05"/>
        <param key="pbp.p" value="0.1836"/>
    </edge>
    <edge id="e6" from="v5" to="v6" priority="-1" length="16.80">
        <lane id="e6_0" index="0" allow="passenger" speed="13.89" length="16.80" shape="93.78,9.53 92.54,9.95"/>
        <param key="pbp.p" value="0.0509"/>
    </edge>
    <edge id="e7" from="v6" to="v7" priority="-1" length="13.39">
        <lane id="e7_0" index="0" allow="passenger" speed="13.89" length="13.39" shape="85.53,7.61 85.16,7.08"/>
        <param key="pbp.p" value="0.1985"/>
    </edge>
    <edge id="e8" from="v7" to="v8" priority="-1" length="12.35">
        <lane id="e8_0" index="0" allow="passenger" speed="13.89" length="12.35" shape="82.13,-6.77 82.46,-7.40"/>
        <param key="pbp.p" value="0.0289"/>
    </edge>
    <edge id="e9" from="v8" to="v9" priority="-1" length="17.50">
        <lane id="e9_0" index="0" allow="passenger" speed="13.89" length="17.50" shape="90.54,-13.42 100.93,-11.39"/>
        <param key="pbp.p" value="0.1857"/>
    </edge>

    <junction id="v0" type="priority" x="4.80" y="20.95" incLanes="e4_0 -e5_0 -e0_0 -e37_0" intLanes="" shape="10.55,19.28 5.75,15.04 1.05,10.04 -4.19,13.72 -4.55,14.20 -6.71,20.23 1.30,24.12 7.67,24.70" radius="1.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000"/>
        <request index="1"  response="0111000000000000" foes="0111110001100000"/>
        <request index="2"  response="0110000000000000" foes="0110001111100000"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000"/>
        <request index="4"  response="0100000000000000" foes="0100001000001000"/>
        <request index="5"  response="0100000000000111" foes="1100011000000111"/>
        <request index="6"  response="0011000000000110" foes="0011111000000110"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100"/>
        <request index="8"  response="0010000000000100" foes="0010000010000100"/>
        <request index="9"  response="0110000001110100" foes="0110000001111100"/>
        <request index="10" response="0110000001100011" foes="1110000001100011"/>
        <request index="11" response="0001000001000010" foes="0001000001000010"/>
        <request index="12" response="0000000000000000" foes="0000100001000010"/>
        <request index="13" response="0000000000000000" foes="0000011111000110"/>
        <request index="14" response="0000000000000000" foes="0000011000111110"/>
        <request index="15" response="0000010000100001" foes="0000010000100001"/>
    </junction>
    <junction id="v1" type="priority" x="-11.94" y="14.96" incLanes="e0_0 -e1_0" intLanes="" shape="-10.91,18.73 -8.76,12.70 -15.16,12.75" radius="1.00">
        <request index="0" response="0000" foes="1000"/>
        <request index="1" response="0100" foes="0100"/>
        <request index="2" response="0000" foes="0010"/>
        <request index="3" response="0001" foes="0001"/>
        <param key="sap.starts" value="1"/>
    </junction>
    <junction id="v10" type="priority" x="172.48" y="12.64" incLanes="e16_0 -e17_0 -e12_0 e39_0" intLanes="" shape="177.32,16.46 178.10,10.11 178.91,5.81 173.03,3.28 172.27,3.26 166.31,5.58 166.12,7.26 164.18,13.35" radius="1.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000"/>
        <request index="1"  response="0111000000000000" foes="0111110001100000"/>
        <request index="2"  response="0110000000000000" foes="0110001111100000"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000"/>
        <request index="4"  response="0100000000000000" foes="0100001000001000"/>
        <request index="5"  response="0100000000000111" foes="1100011000000111"/>
        <request index="6"  response="0011000000000110" foes="0011111000000110"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100"/>
        <request index="8"  response="0010000000000100" foes="0010000010000100"/>
        <request index="9"  response="0110000001110100" foes="0110000001111100"/>
        <request index="10" response="0110000001100011" foes="1110000001100011"/>
        <request index="11" response="0001000001000010" foes="0001000001000010"/>
        <request index="12" response="0000000000000000" foes="0000100001000010"/>
        <request index="13" response="0000000000000000" foes="0000011111000110"/>
        <request index="14" response="0000000000000000" foes="0000011000111110"/>
        <request index="15" response="0000010000100001" foes="0000010000100001"/>
    </junction>
    <junction id="v11" type="priority" x="167.48" y="-0.24" incLanes="e12_0 -e13_0 e38_0" intLanes="" shape="165.79,4.24 171.75,1.93 172.22,0.44 168.67,-4.88 163.91,-3.20 164.35,3.19" radius="1.00">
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
    <junction id="v12" type="priority" x="182.30" y="-10.15" incLanes="-e14_0 e13_0 e17_0" intLanes="" shape="183.88,-3.46 188.71,-7.66 170.69,-6.23 174.24,-0.91 174.68,-0.55 180.56,1.98" radius="1.00">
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
    <junction id="v13" type="priority" x="192.62" y="1.71" incLanes="e14_0 -e15_0" intLanes="" shape="193.46,-2.20 188.63,2.00 194.02,5.46" radius="1.00">
        <request index="0" response="0000" foes="1000"/>
        <request index="1" response="0100" foes="0100"/>
        <request index="2" response="0000" foes="0010"/>
        <request index="3" response="0001" foes="0001"/>
        <param key="sap.goals" value="2"/>
    </junction>
    <junction id="v14" type="priority" x="184.64" y="14.14" incLanes="-e41_0 e15_0 -e16_0" intLanes="" shape="182.07,18.01 188.37,16.91 188.96,13.33 183.57,9.88 181.69,10.55 180.90,16.90" radius="1.00">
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
    <junction id="v15" type="priority" x="-3.53" y="109.03" incLanes="e22_0 -e23_0 -e18_0" intLanes="" shape="2.68,110.75 1.10,104.55 0.76,98.75 -5.61,98.09 -6.22,98.22 -11.73,101.49" radius="1.00">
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
    <junction id="v16" type="priority" x="-11.54" y="95.53" incLanes="e18_0 -e19_0" intLanes="" shape="-13.16,99.07 -7.66,95.80 -12.66,91.80" radius="1.00">
        <request index="0" response="0000" foes="1000"/>
        <request index="1" response="0100" foes="0100"/>
        <request index="2" response="0000" foes="0010"/>
        <request index="3" response="0001" foes="0001"/>
        <param key="sap.starts" value="2"/>
    </junction>
    <junction id="v17" type="priority" x="-0.72" y="82.00" incLanes="-e20_0 e37_0 e19_0 e23_0" intLanes="" shape="2.98,86.75 5.16,80.73 2.78,78.84 -3.60,78.26 -10.65,89.30 -5.65,93.29 -5.13,93.51 1.23,94.17" radius="1.00">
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
    <junction id="v18" type="priority" x="14.81" y="87.64" incLanes="-e21_0 -e42_0 e20_0" intLanes="" shape="11.63,91.58 18.03,91.54 19.02,90.44 18.39,84.07 12.87,83.53 10.68,89.55" radius="1.00">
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
    <junction id="v19" type="priority" x="14.91" y="104.32" incLanes="-e43_0 e21_0 -e22_0" intLanes="" shape="19.98,106.83 19.08,100.49 18.08,99.64 11.68,99.67 10.73,102.09 12.31,108.29" radius="1.00">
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
    <junction id="v2" type="priority" x="-12.08" y="-3.08" incLanes="e1_0 e5_0 -e2_0" intLanes="" shape="-15.19,8.21 -8.79,8.16 -8.23,7.97 -2.99,4.30 -5.90,-1.48 -7.62,-7.65" radius="1.00">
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
    <junction id="v20" type="priority" x="82.94" y="80.91" incLanes="e28_0 -e29_0 -e24_0 e42_0" intLanes="" shape="82.55,87.06 88.22,84.09 93.39,82.07 92.13,75.79 91.78,75.22 86.85,71.15 79.48,78.04 80.11,84.40" radius="1.00">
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
    <junction id="v21" type="priority" x="90.62" y="71.60" incLanes="-e25_0 e40_0 e24_0" intLanes="" shape="92.64,75.67 94.70,69.61 93.72,68.28 87.33,68.47 86.11,72.04 91.05,76.11" radius="1.00">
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
    <junction id="v22" type="priority" x="104.96" y="76.47" incLanes="-e44_0 e25_0 e29_0 -e26_0" intLanes="" shape="108.59,79.82 108.85,73.42 93.80,69.30 91.74,75.36 91.70,75.88 92.97,82.15 100.76,81.53 107.05,82.71" radius="1.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000"/>
        <request index="2"  response="0000001000000000" foes="0110001111100000"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100"/>
        <request index="8"  response="0000000000000100" foes="0010000010000100"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100"/>
        <request index="10" response="0000000000000011" foes="1110000001100011"/>
        <request index="11" response="0001000001000010" foes="0001000001000010"/>
        <request index="12" response="0000000000000010" foes="0000100001000010"/>
        <request index="13" response="0000011100000110" foes="0000011111000110"/>
        <request index="14" response="0000011000110110" foes="0000011000111110"/>
        <request index="15" response="0000010000100001" foes="0000010000100001"/>
    </junction>
    <junction id="v23" type="priority" x="101.96" y="92.48" incLanes="-e45_0 e26_0 -e27_0" intLanes="" shape="106.43,95.93 106.78,89.54 105.96,88.50 99.67,87.32 98.26,89.63 98.89,96.00" radius="1.00">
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
    <junction id="v24" type="priority" x="89.64" y="93.69" incLanes="e27_0 -e28_0 e43_0" intLanes="" shape="93.09,96.57 92.47,90.20 89.90,87.30 84.24,90.27 83.71,91.30 84.61,97.64" radius="1.00">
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
    <junction id="v25" type="priority" x="195.14" y="74.26" incLanes="-e30_0 e41_0 e33_0 -e34_0" intLanes="" shape="193.84,82.87 200.07,81.43 197.60,69.76 191.30,70.86 185.08,73.38 186.58,79.60 186.97,80.18 192.17,83.91" radius="1.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000"/>
        <request index="2"  response="0000000000000000" foes="0110001111100000"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000"/>
        <request index="5"  response="0000000000000111" foes="1100011000000111"/>
        <request index="6"  response="0000000000000110" foes="0011111000000110"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100"/>
        <request index="8"  response="0000000000000100" foes="0010000010000100"/>
        <request index="9"  response="0000000001110100" foes="0110000001111100"/>
        <request index="10" response="0000000001100011" foes="1110000001100011"/>
        <request index="11" response="0001000001000010" foes="0001000001000010"/>
        <request index="12" response="0000000001000010" foes="0000100001000010"/>
        <request index="13" response="0000011101000110" foes="0000011111000110"/>
        <request index="14" response="0000011000110110" foes="0000011000111110"/>
        <request index="15" response="0000010000100001" foes="0000010000100001"/>
        <param key="sap.goals" value="1"/>
    </junction>
    <junction id="v26" type="priority" x="199.07" y="91.33" incLanes="e30_0 -e31_0" intLanes="" shape="201.49,87.60 195.26,89.03 196.91,95.22" radius="1.00">
        <request index="0" response="0000" foes="1000"/>
        <request index="1" response="0100" foes="0100"/>
        <request index="2" response="0000" foes="0010"/>
        <request index="3" response="0001" foes="0001"/>
        <param key="sap.goals" value="0"/>
    </junction>
    <junction id="v27" type="priority" x="179.12" y="96.65" incLanes="e31_0 e34_0 -e32_0 e45_0" intLanes="" shape="189.53,97.19 187.88,91.00 187.49,90.45 182.29,86.72 180.15,88.37 173.99,90.07 173.85,93.16 173.51,99.55" radius="1.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000"/>
        <request index="1"  response="0111000000000000" foes="0111110001100000"/>
        <request index="2"  response="0110000000000000" foes="0110001111100000"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000"/>
        <request index="4"  response="0100000000000000" foes="0100001000001000"/>
        <request index="5"  response="0100000000000111" foes="1100011000000111"/>
        <request index="6"  response="0011000000000110" foes="0011111000000110"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100"/>
        <request index="8"  response="0010000000000100" foes="0010000010000100"/>
        <request index="9"  response="0110000001110100" foes="0110000001111100"/>
        <request index="10" response="0110000001100011" foes="1110000001100011"/>
        <request index="11" response="0001000001000010" foes="0001000001000010"/>
        <request index="12" response="0000000000000000" foes="0000100001000010"/>
        <request index="13" response="0000000000000000" foes="0000011111000110"/>
        <request index="14" response="0000000000000000" foes="0000011000111110"/>
        <request index="15" response="0000010000100001" foes="0000010000100001"/>
    </junction>
    <junction id="v28" type="priority" x="174.32" y="79.25" incLanes="e32_0 -e33_0 e44_0" intLanes="" shape="172.38,84.26 178.55,82.55 179.26,81.36 177.77,75.13 171.11,75.92 170.86,82.31" radius="1.00">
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
    <junction id="v3" type="priority" x="7.16" y="-8.45" incLanes="-e3_0 -e36_0 e2_0" intLanes="" shape="7.33,-1.54 12.93,-4.64 13.45,-5.57 13.12,-11.96 2.90,-10.58 4.62,-4.42" radius="1.00">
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
    <junction id="v4" type="priority" x="16.27" y="7.98" incLanes="-e35_0 e3_0 -e4_0" intLanes="" shape="19.91,10.68 18.99,4.35 17.49,3.58 11.89,6.68 11.71,8.30 16.51,12.54" radius="1.00">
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
    <junction id="v5" type="priority" x="104.70" y="4.16" incLanes="-e38_0 e10_0 -e11_0 -e6_0" intLanes="" shape="109.19,7.05 108.74,0.67 107.65,-1.26 101.25,-0.96 93.73,-1.79 92.22,4.43 92.25,4.98 94.29,11.05" radius="1.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000"/>
        <request index="1"  response="0100000000000000" foes="0111110001100000"/>
        <request index="2"  response="0110000000000000" foes="0110001111100000"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000"/>
        <request index="4"  response="0100001000000000" foes="0100001000001000"/>
        <request index="5"  response="0100001000000111" foes="1100011000000111"/>
        <request index="6"  response="0011001000000110" foes="0011111000000110"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100"/>
        <request index="8"  response="0010000000000100" foes="0010000010000100"/>
        <request index="9"  response="0110000000000100" foes="0110000001111100"/>
        <request index="10" response="0110000001100011" foes="1110000001100011"/>
        <request index="11" response="0001000001000010" foes="0001000001000010"/>
        <request index="12" response="0000000000000010" foes="0000100001000010"/>
        <request index="13" response="0000000000000010" foes="0000011111000110"/>
        <request index="14" response="0000000000000000" foes="0000011000111110"/>
        <request index="15" response="0000010000100001" foes="0000010000100001"/>
    </junction>
    <junction id="v6" type="priority" x="88.78" y="9.53" incLanes="-e40_0 e6_0 -e7_0" intLanes="" shape="85.68,12.99 92.08,12.80 93.05,11.47 91.00,5.40 89.49,4.90 84.21,8.51" radius="1.00">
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
    <junction id="v7" type="priority" x="81.22" y="-1.53" incLanes="e7_0 e11_0 -e8_0 e35_0" intLanes="" shape="83.84,7.98 89.13,4.37 89.54,3.78 91.04,-2.44 86.40,-4.57 80.71,-7.51 77.79,-4.26 78.72,2.07" radius="1.00">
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
    <junction id="v8" type="priority" x="86.90" y="-12.50" incLanes="-e9_0 e36_0 e8_0" intLanes="" shape="89.62,-8.71 90.85,-14.99 80.17,-15.36 80.50,-8.97 81.04,-8.13 86.72,-5.19" radius="1.00">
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
    <junction id="v9" type="priority" x="104.07" y="-9.15" incLanes="-e10_0 -e39_0 e9_0" intLanes="" shape="101.14,-3.40 107.53,-3.71 108.44,-4.40 110.38,-10.50 101.24,-12.96 100.01,-6.68" radius="1.00">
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

    <connection from="-e0" to="e5" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e0" to="-e4" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="-e0" to="e37" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e0" to="e0" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e1" to="-e0" fromLane="0" toLane="0" keepClear="0" dir="r" state="M"/>
    <connection from="-e1" to="e1" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e10" to="-e9" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e10" to="e39" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e10" to="e10" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e11" to="-e10" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e11" to="e38" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-e11" to="e6" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e11" to="e11" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e12" to="e17" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e12" to="-e16" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="-e12" to="-e39" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e12" to="e12" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e13" to="-e12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e13" to="-e38" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e13" to="e13" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e14" to="-e17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e14" to="-e13" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="-e14" to="e14" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e15" to="-e14" fromLane="0" toLane="0" keepClear="0" dir="r" state="M"/>
    <connection from="-e15" to="e15" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e16" to="-e15" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e16" to="e41" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e16" to="e16" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e17" to="-e16" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e17" to="-e39" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="-e17" to="e12" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e17" to="e17" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e18" to="e23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e18" to="-e22" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="-e18" to="e18" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e19" to="-e18" fromLane="0" toLane="0" keepClear="0" dir="r" state="M"/>
    <connection from="-e19" to="e19" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e2" to="-e5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e2" to="-e1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="-e2" to="e2" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e20" to="-e23" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e20" to="-e19" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="-e20" to="-e37" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e20" to="e20" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e21" to="-e20" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e21" to="e42" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e21" to="e21" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e22" to="-e21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e22" to="e43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e22" to="e22" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e23" to="-e22" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e23" to="e18" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e23" to="e23" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e24" to="e29" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e24" to="-e28" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="-e24" to="-e42" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e24" to="e24" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e25" to="-e24" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e25" to="-e40" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e25" to="e25" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e26" to="-e29" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e26" to="-e25" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="-e26" to="e44" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e26" to="e26" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e27" to="-e26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e27" to="e45" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e27" to="e27" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e28" to="-e27" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e28" to="-e43" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e28" to="e28" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e29" to="-e28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e29" to="-e42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e29" to="e24" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e29" to="e29" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e3" to="-e2" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e3" to="e36" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e3" to="e3" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e30" to="e34" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e30" to="-e33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e30" to="-e41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e30" to="e30" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e31" to="-e30" fromLane="0" toLane="0" keepClear="0" dir="r" state="M"/>
    <connection from="-e31" to="e31" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e32" to="-e34" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e32" to="-e31" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="-e32" to="-e45" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e32" to="e32" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e33" to="-e32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e33" to="-e44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e33" to="e33" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e34" to="-e33" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e34" to="-e41" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="-e34" to="e30" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e34" to="e34" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e35" to="e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e35" to="-e3" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e35" to="e35" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e36" to="e3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e36" to="-e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e36" to="e36" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e37" to="e0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e37" to="e5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="-e37" to="-e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e37" to="e37" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e38" to="e6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="-e38" to="e11" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-e38" to="-e10" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e38" to="e38" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e39" to="e10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e39" to="-e9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e39" to="e39" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e4" to="-e3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e4" to="e35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e4" to="e4" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e40" to="e7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e40" to="-e6" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e40" to="e40" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e41" to="e16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e41" to="-e15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e41" to="e41" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e42" to="e21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e42" to="-e20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e42" to="e42" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e43" to="e22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e43" to="-e21" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e43" to="e43" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e44" to="e26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e44" to="-e29" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="-e44" to="-e25" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-e44" to="e44" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e45" to="e27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e45" to="-e26" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e45" to="e45" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e5" to="-e4" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e5" to="e37" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-e5" to="e0" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e5" to="e5" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e6" to="e11" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e6" to="-e10" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="-e6" to="e38" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e6" to="e6" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e7" to="-e6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e7" to="e40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e7" to="e7" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e8" to="-e11" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="-e8" to="-e7" fromLane="0" toLane="0" dir="R" state="m"/>
    <connection from="-e8" to="-e35" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="-e8" to="e8" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="-e9" to="-e8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="-e9" to="-e36" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-e9" to="e9" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e0" to="e1" fromLane="0" toLane="0" keepClear="0" dir="l" state="M"/>
    <connection from="e0" to="-e0" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e1" to="e2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from="e1" to="-e5" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e1" to="-e1" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e10" to="e38" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e10" to="e6" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e10" to="e11" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e10" to="-e10" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e11" to="-e7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e11" to="-e35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e11" to="e8" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e11" to="-e11" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e12" to="-e38" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e12" to="e13" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e12" to="-e12" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e13" to="e14" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from="e13" to="-e17" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e13" to="-e13" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e14" to="e15" fromLane="0" toLane="0" keepClear="0" dir="l" state="M"/>
    <connection from="e14" to="-e14" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e15" to="e41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e15" to="e16" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e15" to="-e15" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e16" to="-e39" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e16" to="e12" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e16" to="e17" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e16" to="-e16" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e17" to="-e13" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e17" to="e14" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e17" to="-e17" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e18" to="e19" fromLane="0" toLane="0" keepClear="0" dir="l" state="M"/>
    <connection from="e18" to="-e18" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e19" to="-e37" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="e19" to="e20" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e19" to="-e23" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e19" to="-e19" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e2" to="e36" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e2" to="e3" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e2" to="-e2" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e20" to="e42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e20" to="e21" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e20" to="-e20" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e21" to="e43" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e21" to="e22" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e21" to="-e21" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e22" to="e18" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from="e22" to="e23" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e22" to="-e22" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e23" to="-e19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e23" to="-e37" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e23" to="e20" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e23" to="-e23" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e24" to="-e40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e24" to="e25" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e24" to="-e24" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e25" to="e44" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="e25" to="e26" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e25" to="-e29" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e25" to="-e25" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e26" to="e45" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e26" to="e27" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e26" to="-e26" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e27" to="-e43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e27" to="e28" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e27" to="-e27" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e28" to="-e42" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e28" to="e24" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e28" to="e29" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e28" to="-e28" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e29" to="-e25" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e29" to="e44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e29" to="e26" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e29" to="-e29" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e3" to="e35" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e3" to="e4" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e3" to="-e3" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e30" to="e31" fromLane="0" toLane="0" keepClear="0" dir="l" state="M"/>
    <connection from="e30" to="-e30" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e31" to="-e45" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e31" to="e32" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e31" to="-e34" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e31" to="-e31" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e32" to="-e44" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e32" to="e33" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e32" to="-e32" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e33" to="-e41" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e33" to="e30" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e33" to="e34" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e33" to="-e33" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e34" to="-e31" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e34" to="-e45" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e34" to="e32" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e34" to="-e34" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e35" to="e8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e35" to="-e11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e35" to="-e7" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e35" to="-e35" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e36" to="e9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e36" to="-e8" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e36" to="-e36" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e37" to="e20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e37" to="-e23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e37" to="-e19" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e37" to="-e37" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e38" to="e13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e38" to="-e12" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e38" to="-e38" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e39" to="e12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e39" to="e17" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="e39" to="-e16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e39" to="-e39" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e4" to="e37" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e4" to="e0" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e4" to="e5" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e4" to="-e4" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e40" to="e25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e40" to="-e24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e40" to="-e40" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e41" to="e30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e41" to="e34" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e41" to="-e33" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e41" to="-e41" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e42" to="e24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e42" to="e29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e42" to="-e28" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e42" to="-e42" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e43" to="e28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e43" to="-e27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e43" to="-e43" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e44" to="e33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e44" to="-e32" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e44" to="-e44" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e45" to="e32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="e45" to="-e34" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from="e45" to="-e31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e45" to="-e45" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e5" to="-e1" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e5" to="e2" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e5" to="-e5" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e6" to="e40" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e6" to="e7" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e6" to="-e6" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e7" to="-e35" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e7" to="e8" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from="e7" to="-e11" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e7" to="-e7" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e8" to="-e36" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="e8" to="e9" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e8" to="-e8" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="e9" to="e39" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e9" to="e10" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="e9" to="-e9" fromLane="0" toLane="0" dir="t" state="m"/>

</net>
