<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T16:00:41.232401+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/tmp/tmpqynbaj4q/m.nod.xml"/>
        <edge-files value="/tmp/tmpqynbaj4q/m.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/wt-sumo/scenarios/sumo/motorway2/motorway2.net.xml"/>
        <output.original-names value="false"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,2500.00,0.00" origBoundary="0.00,0.00,2500.00,0.00" projParameter="!"/>

    <edge id="main" from="west" to="east" priority="3" type="highway.motorway">
        <lane id="main_0" index="0" speed="33.33" length="2500.00" shape="0.00,-4.80 2500.00,-4.80"/>
        <lane id="main_1" index="1" speed="33.33" length="2500.00" shape="0.00,-1.60 2500.00,-1.60"/>
    </edge>

    <junction id="east" type="dead_end" x="2500.00" y="0.00" incLanes="main_0 main_1" intLanes="" shape="2500.00,-6.40 2500.00,0.00"/>
    <junction id="west" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-6.40"/>

</net>
