<?xml version="1.0" encoding="UTF-8"?>

<!-- the shop of docs/netedit.md, written by tools/examples/netedit_pictures.py with netconvert 1.28.0 from its plain nodes and edges -->

<net version="1.20" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-15.00,0.00,50.00,20.00" origBoundary="-15.00,0.00,50.00,20.00" projParameter="!"/>

    <edge id="AB" from="A" to="B" priority="-1">
        <lane id="AB_0" index="0" speed="1.00" length="30.00" width="1.00" shape="0.00,-0.50 29.50,-0.50"/>
    </edge>
    <edge id="BC" from="B" to="C" priority="-1">
        <lane id="BC_0" index="0" speed="1.00" length="20.00" width="1.00" shape="30.50,1.50 30.50,20.00"/>
    </edge>
    <edge id="BE" from="B" to="E" priority="-1" spreadType="center" shape="30.00,-0.50 50.01,-0.50">
        <lane id="BE_0" index="0" speed="1.00" length="20.59" width="1.00" shape="31.50,-0.50 50.01,-0.50"/>
        <param key="agv.bidirectional" value="true"/>
    </edge>
    <edge id="CD" from="C" to="D" priority="-1">
        <lane id="CD_0" index="0" speed="1.00" length="30.00" width="1.00" shape="30.00,20.50 0.50,20.50"/>
    </edge>
    <edge id="DA" from="D" to="A" priority="-1">
        <lane id="DA_0" index="0" speed="1.00" length="20.00" width="1.00" shape="-0.50,18.50 -0.50,0.00"/>
    </edge>
    <edge id="DF" from="D" to="F" priority="-1">
        <lane id="DF_0" index="0" speed="1.00" length="15.00" width="1.00" shape="-1.50,20.50 -15.00,20.50"/>
    </edge>
    <edge id="EB" from="E" to="B" priority="-1" spreadType="center" shape="50.01,0.50 30.00,0.50">
        <lane id="EB_0" index="0" speed="1.00" length="20.59" width="1.00" shape="50.01,0.50 31.50,0.50"/>
        <param key="agv.bidirectional" value="true"/>
    </edge>
    <edge id="FD" from="F" to="D" priority="-1">
        <lane id="FD_0" index="0" speed="1.00" length="15.00" width="1.00" shape="-15.00,19.50 -1.50,19.50"/>
    </edge>

    <junction id="A" type="priority" x="0.00" y="0.00" incLanes="DA_0" intLanes="" shape="-1.00,0.00 0.00,0.00 0.00,-1.00" radius="0.50">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="B" type="right_before_left" x="30.00" y="0.00" incLanes="EB_0 AB_0" intLanes="" shape="30.00,1.50 31.00,1.50 31.50,1.00 31.50,-1.00 29.50,-1.00 29.50,0.00" radius="0.50">
        <request index="0" response="0000" foes="1000"/>
        <request index="1" response="0100" foes="0100"/>
        <request index="2" response="0000" foes="0010"/>
        <request index="3" response="0001" foes="0001"/>
    </junction>
    <junction id="C" type="priority" x="30.00" y="20.00" incLanes="BC_0" intLanes="" shape="31.00,20.00 30.00,20.00 30.00,21.00" radius="0.50">
        <request index="0" response="0" foes="0"/>
        <param key="agv.type" value="pick drop"/>
    </junction>
    <junction id="D" type="right_before_left" x="0.00" y="20.00" incLanes="CD_0 FD_0" intLanes="" shape="0.50,21.00 0.50,20.00 0.00,18.50 -1.00,18.50 -1.50,19.00 -1.50,21.00" radius="0.50">
        <request index="0" response="0000" foes="1000"/>
        <request index="1" response="0100" foes="0100"/>
        <request index="2" response="0000" foes="0010"/>
        <request index="3" response="0001" foes="0001"/>
    </junction>
    <junction id="E" type="priority" x="50.00" y="0.00" incLanes="BE_0" intLanes="" shape="50.00,0.00 50.00,-1.00 50.00,0.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="F" type="priority" x="-15.00" y="20.00" incLanes="DF_0" intLanes="" shape="-15.00,20.00 -15.00,21.00 -15.00,20.00">
        <request index="0" response="0" foes="0"/>
    </junction>

    <connection from="AB" to="BE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="AB" to="BC" fromLane="0" toLane="0" dir="l" state="="/>
    <connection from="BC" to="CD" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="BE" to="EB" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from="CD" to="DF" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="CD" to="DA" fromLane="0" toLane="0" dir="l" state="="/>
    <connection from="DA" to="AB" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="DF" to="FD" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from="EB" to="BC" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="EB" to="BE" fromLane="0" toLane="0" dir="t" state="="/>
    <connection from="FD" to="DA" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="FD" to="DF" fromLane="0" toLane="0" dir="t" state="="/>

</net>
