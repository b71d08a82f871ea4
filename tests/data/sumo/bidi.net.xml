<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by hand for the tests: a one-track line a - b - c of SUMO bidi edges (each
     edge and its bidi partner are one track driven both ways), a pick at a and a drop at
     c given as junction params, and a one-way loop b -> d -> b of two plain edges. -->
<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50">
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,40.00,10.00" origBoundary="0.00,0.00,40.00,10.00" projParameter="!"/>
    <edge id="ab" from="a" to="b" priority="-1" bidi="ba">
        <lane id="ab_0" index="0" speed="1.00" length="20.00" shape="0.00,0.00 20.00,0.00"/>
    </edge>
    <edge id="ba" from="b" to="a" priority="-1" bidi="ab">
        <lane id="ba_0" index="0" speed="1.00" length="20.00" shape="20.00,0.00 0.00,0.00"/>
    </edge>
    <edge id="bc" from="b" to="c" priority="-1" bidi="cb">
        <lane id="bc_0" index="0" speed="1.00" length="20.00" shape="20.00,0.00 40.00,0.00"/>
    </edge>
    <edge id="cb" from="c" to="b" priority="-1" bidi="bc">
        <lane id="cb_0" index="0" speed="1.00" length="20.00" shape="40.00,0.00 20.00,0.00"/>
    </edge>
    <edge id="bd" from="b" to="d" priority="-1">
        <lane id="bd_0" index="0" speed="1.00" length="12.00" shape="20.00,0.00 20.00,10.00"/>
    </edge>
    <edge id="db" from="d" to="b" priority="-1">
        <lane id="db_0" index="0" speed="1.00" length="12.00" shape="20.00,10.00 20.00,0.00"/>
    </edge>
    <junction id="a" type="dead_end" x="0.00" y="0.00" incLanes="ba_0" intLanes="" shape="0.00,0.00">
        <param key="agv.type" value="pick"/>
    </junction>
    <junction id="b" type="priority" x="20.00" y="0.00" incLanes="ab_0 cb_0 db_0" intLanes="" shape="20.00,0.00"/>
    <junction id="c" type="dead_end" x="40.00" y="0.00" incLanes="bc_0" intLanes="" shape="40.00,0.00">
        <param key="agv.type" value="drop"/>
    </junction>
    <junction id="d" type="dead_end" x="20.00" y="10.00" incLanes="bd_0" intLanes="" shape="20.00,10.00">
        <param key="agv.type" value="park"/>
    </junction>
</net>
