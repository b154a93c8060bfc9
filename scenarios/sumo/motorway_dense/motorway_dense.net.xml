<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T13:12:35.790969+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/tmp/tmpfam1diml/m.nod.xml"/>
        <edge-files value="/tmp/tmpfam1diml/m.edg.xml"/>
        <connection-files value="/tmp/tmpfam1diml/m.con.xml"/>
    </input>

    <output>
        <output-file value="/work/main/scenarios/sumo/motorway/motorway.net.xml"/>
        <output.original-names value="false"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,150.00" convBoundary="0.00,0.00,3400.00,150.00" origBoundary="0.00,-150.00,3400.00,0.00" projParameter="!"/>

    <edge id=":merge_end_0" function="internal">
        <lane id=":merge_end_0_0" index="0" speed="33.33" length="8.20" shape="1446.00,138.80 1448.46,139.30 1450.00,140.40 1451.54,141.50 1454.00,142.00"/>
        <lane id=":merge_end_0_1" index="1" speed="33.33" length="8.20" shape="1446.00,142.00 1454.00,142.00"/>
        <lane id=":merge_end_0_2" index="2" speed="33.33" length="8.20" shape="1446.00,145.20 1454.00,145.20"/>
        <lane id=":merge_end_0_3" index="3" speed="33.33" length="8.20" shape="1446.00,148.40 1454.00,148.40"/>
    </edge>
    <edge id=":merge_start_0" function="internal">
        <lane id=":merge_start_0_0" index="0" speed="25.40" length="3.46" shape="1166.57,138.30 1167.56,138.59 1168.24,138.74 1168.95,138.79 1169.97,138.80"/>
    </edge>
    <edge id=":merge_start_1" function="internal">
        <lane id=":merge_start_1_0" index="0" speed="33.33" length="3.47" shape="1166.50,142.00 1169.97,142.00"/>
        <lane id=":merge_start_1_1" index="1" speed="33.33" length="3.47" shape="1166.50,145.20 1169.97,145.20"/>
        <lane id=":merge_start_1_2" index="2" speed="33.33" length="3.47" shape="1166.50,148.40 1169.97,148.40"/>
    </edge>

    <edge id="main_in" from="west" to="merge_start" priority="3" type="highway.motorway">
        <lane id="main_in_0" index="0" speed="33.33" length="1166.50" shape="0.00,142.00 1166.50,142.00"/>
        <lane id="main_in_1" index="1" speed="33.33" length="1166.50" shape="0.00,145.20 1166.50,145.20"/>
        <lane id="main_in_2" index="2" speed="33.33" length="1166.50" shape="0.00,148.40 1166.50,148.40"/>
    </edge>
    <edge id="main_out" from="merge_end" to="east" priority="3" type="highway.motorway">
        <lane id="main_out_0" index="0" speed="33.33" length="1946.00" shape="1454.00,142.00 3400.00,142.00"/>
        <lane id="main_out_1" index="1" speed="33.33" length="1946.00" shape="1454.00,145.20 3400.00,145.20"/>
        <lane id="main_out_2" index="2" speed="33.33" length="1946.00" shape="1454.00,148.40 3400.00,148.40"/>
    </edge>
    <edge id="merge" from="merge_start" to="merge_end" priority="3" type="highway.motorway">
        <lane id="merge_0" index="0" speed="33.33" length="276.03" acceleration="1" shape="1169.97,138.80 1446.00,138.80"/>
        <lane id="merge_1" index="1" speed="33.33" length="276.03" shape="1169.97,142.00 1446.00,142.00"/>
        <lane id="merge_2" index="2" speed="33.33" length="276.03" shape="1169.97,145.20 1446.00,145.20"/>
        <lane id="merge_3" index="3" speed="33.33" length="276.03" shape="1169.97,148.40 1446.00,148.40"/>
    </edge>
    <edge id="ramp" from="ramp_start" to="merge_start" priority="1" type="highway.motorway_link">
        <lane id="ramp_0" index="0" speed="22.22" length="486.64" shape="700.46,-1.53 1166.57,138.30"/>
    </edge>

    <junction id="east" type="dead_end" x="3400.00" y="150.00" incLanes="main_out_0 main_out_1 main_out_2" intLanes="" shape="3400.00,140.40 3400.00,150.00"/>
    <junction id="merge_end" type="zipper" x="1450.00" y="150.00" incLanes="merge_0 merge_1 merge_2 merge_3" intLanes=":merge_end_0_0 :merge_end_0_1 :merge_end_0_2 :merge_end_0_3" shape="1454.00,150.00 1454.00,140.40 1450.97,139.57 1449.03,138.03 1447.79,137.44 1446.00,137.20 1446.00,150.00">
        <request index="0" response="0010" foes="0010" cont="0"/>
        <request index="1" response="0001" foes="0001" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="merge_start" type="priority" x="1200.00" y="150.00" incLanes="ramp_0 main_in_0 main_in_1 main_in_2" intLanes=":merge_start_0_0 :merge_start_1_0 :merge_start_1_1 :merge_start_1_2" shape="1169.97,150.00 1169.97,137.20 1168.86,137.18 1168.48,137.14 1168.10,137.07 1167.64,136.95 1167.03,136.77 1166.11,139.83 1166.50,140.40 1166.50,150.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="ramp_start" type="dead_end" x="700.00" y="0.00" incLanes="" intLanes="" shape="700.00,0.00 700.92,-3.07"/>
    <junction id="west" type="dead_end" x="0.00" y="150.00" incLanes="" intLanes="" shape="0.00,150.00 0.00,140.40"/>

    <connection from="main_in" to="merge" fromLane="0" toLane="1" via=":merge_start_1_0" dir="s" state="M"/>
    <connection from="main_in" to="merge" fromLane="1" toLane="2" via=":merge_start_1_1" dir="s" state="M"/>
    <connection from="main_in" to="merge" fromLane="2" toLane="3" via=":merge_start_1_2" dir="s" state="M"/>
    <connection from="merge" to="main_out" fromLane="0" toLane="0" via=":merge_end_0_0" dir="s" state="Z"/>
    <connection from="merge" to="main_out" fromLane="1" toLane="0" via=":merge_end_0_1" dir="s" state="Z"/>
    <connection from="merge" to="main_out" fromLane="2" toLane="1" keepClear="0" via=":merge_end_0_2" dir="s" state="M"/>
    <connection from="merge" to="main_out" fromLane="3" toLane="2" keepClear="0" via=":merge_end_0_3" dir="s" state="M"/>
    <connection from="ramp" to="merge" fromLane="0" toLane="0" via=":merge_start_0_0" dir="s" state="M"/>

    <connection from=":merge_end_0" to="main_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":merge_end_0" to="main_out" fromLane="1" toLane="0" dir="s" state="M"/>
    <connection from=":merge_end_0" to="main_out" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":merge_end_0" to="main_out" fromLane="3" toLane="2" dir="s" state="M"/>
    <connection from=":merge_start_0" to="merge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":merge_start_1" to="merge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":merge_start_1" to="merge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":merge_start_1" to="merge" fromLane="2" toLane="3" dir="s" state="M"/>

</net>
