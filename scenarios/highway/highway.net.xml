<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T16:25:46.708884+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/scenarios/highway/highway.nod.xml"/>
        <edge-files value="/work/main/scenarios/highway/highway.edg.xml"/>
        <connection-files value="/work/main/scenarios/highway/highway.con.xml"/>
    </input>

    <output>
        <output-file value="/work/main/scenarios/highway/highway.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-220.00,4600.00,0.00" origBoundary="0.00,-220.00,4600.00,0.00" projParameter="!"/>

    <edge id=":d0_0" function="internal">
        <lane id=":d0_0_0" index="0" speed="33.33" length="8.00" width="3.50" shape="2196.00,-8.75 2204.00,-8.75"/>
        <lane id=":d0_0_1" index="1" speed="33.33" length="8.00" width="3.50" shape="2196.00,-5.25 2204.00,-5.25"/>
        <lane id=":d0_0_2" index="2" speed="33.33" length="8.00" width="3.50" shape="2196.00,-1.75 2204.00,-1.75"/>
    </edge>
    <edge id=":d1_0" function="internal">
        <lane id=":d1_0_0" index="0" speed="27.77" length="3.28" width="3.50" shape="2448.59,-12.25 2451.33,-14.05"/>
    </edge>
    <edge id=":d1_1" function="internal">
        <lane id=":d1_1_0" index="0" speed="33.33" length="3.05" width="3.50" shape="2448.59,-8.75 2451.52,-8.75"/>
        <lane id=":d1_1_1" index="1" speed="33.33" length="3.05" width="3.50" shape="2448.59,-5.25 2451.64,-5.25"/>
        <lane id=":d1_1_2" index="2" speed="33.33" length="3.05" width="3.50" shape="2448.59,-1.75 2451.76,-1.75"/>
    </edge>
    <edge id=":m1_0" function="internal">
        <lane id=":m1_0_0" index="0" speed="27.77" length="3.49" width="3.50" shape="998.49,-14.04 1001.49,-12.25"/>
    </edge>
    <edge id=":m1_1" function="internal">
        <lane id=":m1_1_0" index="0" speed="33.33" length="3.00" width="3.50" shape="998.49,-8.75 1001.49,-8.75"/>
        <lane id=":m1_1_1" index="1" speed="33.33" length="3.00" width="3.50" shape="998.49,-5.25 1001.49,-5.25"/>
        <lane id=":m1_1_2" index="2" speed="33.33" length="3.00" width="3.50" shape="998.49,-1.75 1001.49,-1.75"/>
    </edge>
    <edge id=":m2_0" function="internal">
        <lane id=":m2_0_0" index="0" speed="33.33" length="8.00" width="3.50" shape="1246.00,-8.75 1254.00,-8.75"/>
        <lane id=":m2_0_1" index="1" speed="33.33" length="8.00" width="3.50" shape="1246.00,-5.25 1254.00,-5.25"/>
        <lane id=":m2_0_2" index="2" speed="33.33" length="8.00" width="3.50" shape="1246.00,-1.75 1254.00,-1.75"/>
    </edge>

    <edge id="diverge" from="d0" to="d1" priority="3">
        <lane id="diverge_0" index="0" speed="33.33" length="244.59" width="3.50" shape="2204.00,-12.25 2448.59,-12.25"/>
        <lane id="diverge_1" index="1" speed="33.33" length="244.59" width="3.50" shape="2204.00,-8.75 2448.59,-8.75"/>
        <lane id="diverge_2" index="2" speed="33.33" length="244.59" width="3.50" shape="2204.00,-5.25 2448.59,-5.25"/>
        <lane id="diverge_3" index="3" speed="33.33" length="244.59" width="3.50" shape="2204.00,-1.75 2448.59,-1.75"/>
    </edge>
    <edge id="main_in" from="start" to="m1" priority="3">
        <lane id="main_in_0" index="0" speed="33.33" length="998.49" width="3.50" shape="0.00,-8.75 998.49,-8.75"/>
        <lane id="main_in_1" index="1" speed="33.33" length="998.49" width="3.50" shape="0.00,-5.25 998.49,-5.25"/>
        <lane id="main_in_2" index="2" speed="33.33" length="998.49" width="3.50" shape="0.00,-1.75 998.49,-1.75"/>
    </edge>
    <edge id="main_mid" from="m2" to="d0" priority="3">
        <lane id="main_mid_0" index="0" speed="33.33" length="942.00" width="3.50" shape="1254.00,-8.75 2196.00,-8.75"/>
        <lane id="main_mid_1" index="1" speed="33.33" length="942.00" width="3.50" shape="1254.00,-5.25 2196.00,-5.25"/>
        <lane id="main_mid_2" index="2" speed="33.33" length="942.00" width="3.50" shape="1254.00,-1.75 2196.00,-1.75"/>
    </edge>
    <edge id="main_out" from="d1" to="end" priority="3">
        <lane id="main_out_0" index="0" speed="33.33" length="2148.36" width="3.50" shape="2451.52,-8.75 4600.00,-8.75"/>
        <lane id="main_out_1" index="1" speed="33.33" length="2148.36" width="3.50" shape="2451.64,-5.25 4600.00,-5.25"/>
        <lane id="main_out_2" index="2" speed="33.33" length="2148.36" width="3.50" shape="2451.76,-1.75 4600.00,-1.75"/>
    </edge>
    <edge id="merge" from="m1" to="m2" priority="3">
        <lane id="merge_0" index="0" speed="33.33" length="244.51" width="3.50" acceleration="1" shape="1001.49,-12.25 1246.00,-12.25"/>
        <lane id="merge_1" index="1" speed="33.33" length="244.51" width="3.50" shape="1001.49,-8.75 1246.00,-8.75"/>
        <lane id="merge_2" index="2" speed="33.33" length="244.51" width="3.50" shape="1001.49,-5.25 1246.00,-5.25"/>
        <lane id="merge_3" index="3" speed="33.33" length="244.51" width="3.50" shape="1001.49,-1.75 1246.00,-1.75"/>
    </edge>
    <edge id="offramp" from="d1" to="ramp_out" priority="1" shape="2450.00,-12.25 2486.06,-13.50 2522.01,-17.17 2557.79,-23.11 2593.33,-31.19 2628.56,-41.24 2663.42,-53.15 2697.86,-66.76 2731.79,-81.94 2765.16,-98.53 2797.91,-116.41 2829.97,-135.42 2861.27,-155.43 2891.75,-176.29 2921.35,-197.86 2950.00,-220.00">
        <lane id="offramp_0" index="0" speed="22.22" length="548.90" width="3.50" shape="2451.33,-14.05 2485.94,-15.25 2521.78,-18.91 2557.45,-24.83 2592.90,-32.89 2628.04,-42.91 2662.82,-54.79 2697.18,-68.37 2731.04,-83.52 2764.35,-100.08 2797.04,-117.93 2829.05,-136.91 2860.30,-156.89 2890.74,-177.72 2920.30,-199.26 2948.93,-221.38"/>
    </edge>
    <edge id="onramp" from="ramp_in" to="m1" priority="1" shape="450.00,-160.00 485.40,-145.88 520.99,-131.72 556.77,-117.66 592.73,-103.87 628.87,-90.48 665.20,-77.65 701.70,-65.53 738.38,-54.27 775.24,-44.03 812.27,-34.95 849.47,-27.18 886.85,-20.87 924.40,-16.18 962.12,-13.26 1000.00,-12.25">
        <lane id="onramp_0" index="0" speed="22.22" length="570.96" width="3.50" shape="450.65,-161.63 486.05,-147.51 521.63,-133.35 557.40,-119.29 593.35,-105.51 629.47,-92.13 665.77,-79.31 702.23,-67.20 738.87,-55.95 775.68,-45.72 812.66,-36.66 849.79,-28.90 887.10,-22.60 924.58,-17.92 962.21,-15.01 998.49,-14.04"/>
    </edge>

    <junction id="d0" type="priority" x="2200.00" y="0.00" incLanes="main_mid_0 main_mid_1 main_mid_2" intLanes=":d0_0_0 :d0_0_1 :d0_0_2" shape="2204.00,0.00 2204.00,-14.00 2200.96,-13.09 2199.04,-11.41 2197.81,-10.76 2196.00,-10.50 2196.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="d1" type="priority" x="2450.00" y="0.00" incLanes="diverge_0 diverge_1 diverge_2 diverge_3" intLanes=":d1_0_0 :d1_1_0 :d1_1_1 :d1_1_2" shape="2451.82,0.00 2451.27,-15.80 2448.59,-14.00 2448.59,0.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="end" type="dead_end" x="4600.00" y="0.00" incLanes="main_out_0 main_out_1 main_out_2" intLanes="" shape="4600.00,-10.50 4600.00,0.00"/>
    <junction id="m1" type="priority" x="1000.00" y="0.00" incLanes="onramp_0 main_in_0 main_in_1 main_in_2" intLanes=":m1_0_0 :m1_1_0 :m1_1_1 :m1_1_2" shape="1001.49,0.00 1001.49,-14.00 1000.33,-14.45 999.99,-14.88 999.66,-15.31 999.20,-15.64 998.49,-15.79 998.49,0.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="m2" type="priority" x="1250.00" y="0.00" incLanes="merge_0 merge_1 merge_2 merge_3" intLanes=":m2_0_0 :m2_0_1 :m2_0_2" shape="1254.00,0.00 1254.00,-10.50 1250.96,-11.41 1249.04,-13.09 1247.81,-13.74 1246.00,-14.00 1246.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="ramp_in" type="dead_end" x="450.00" y="-160.00" incLanes="" intLanes="" shape="450.00,-160.00 451.30,-163.25"/>
    <junction id="ramp_out" type="dead_end" x="2950.00" y="-220.00" incLanes="offramp_0" intLanes="" shape="2947.86,-222.77 2950.00,-220.00"/>
    <junction id="start" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-10.50"/>

    <connection from="diverge" to="offramp" fromLane="0" toLane="0" via=":d1_0_0" dir="s" state="M"/>
    <connection from="diverge" to="main_out" fromLane="1" toLane="0" via=":d1_1_0" dir="s" state="M"/>
    <connection from="diverge" to="main_out" fromLane="2" toLane="1" via=":d1_1_1" dir="s" state="M"/>
    <connection from="diverge" to="main_out" fromLane="3" toLane="2" via=":d1_1_2" dir="s" state="M"/>
    <connection from="main_in" to="merge" fromLane="0" toLane="1" via=":m1_1_0" dir="s" state="M"/>
    <connection from="main_in" to="merge" fromLane="1" toLane="2" via=":m1_1_1" dir="s" state="M"/>
    <connection from="main_in" to="merge" fromLane="2" toLane="3" via=":m1_1_2" dir="s" state="M"/>
    <connection from="main_mid" to="diverge" fromLane="0" toLane="1" via=":d0_0_0" dir="s" state="M"/>
    <connection from="main_mid" to="diverge" fromLane="1" toLane="2" via=":d0_0_1" dir="s" state="M"/>
    <connection from="main_mid" to="diverge" fromLane="2" toLane="3" via=":d0_0_2" dir="s" state="M"/>
    <connection from="merge" to="main_mid" fromLane="1" toLane="0" via=":m2_0_0" dir="s" state="M"/>
    <connection from="merge" to="main_mid" fromLane="2" toLane="1" via=":m2_0_1" dir="s" state="M"/>
    <connection from="merge" to="main_mid" fromLane="3" toLane="2" via=":m2_0_2" dir="s" state="M"/>
    <connection from="onramp" to="merge" fromLane="0" toLane="0" via=":m1_0_0" dir="s" state="M"/>

    <connection from=":d0_0" to="diverge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d0_0" to="diverge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":d0_0" to="diverge" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":d1_0" to="offramp" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_1" to="main_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_1" to="main_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":d1_1" to="main_out" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":m1_0" to="merge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1_1" to="merge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m1_1" to="merge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m1_1" to="merge" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":m2_0" to="main_mid" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2_0" to="main_mid" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m2_0" to="main_mid" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
