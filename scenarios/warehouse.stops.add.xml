<?xml version='1.0' encoding='UTF-8'?>
<additional>
  <containerStop id="containerStop:p7" lane="r0a0__p7_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d7" lane="p7__d7_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p8" lane="r0a1__p8_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d8" lane="p8__d8_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p9" lane="r0a2__p9_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d9" lane="p9__d9_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p10" lane="r0a3__p10_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d10" lane="p10__d10_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p11" lane="r0a4__p11_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d11" lane="p11__d11_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p12" lane="r0a5__p12_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d12" lane="p12__d12_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p13" lane="r0a6__p13_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d13" lane="p13__d13_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p14" lane="r0a7__p14_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d14" lane="p14__d14_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p15" lane="r0a8__p15_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d15" lane="p15__d15_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p16" lane="r0a9__p16_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d16" lane="p16__d16_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p17" lane="r1a0__p17_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d17" lane="p17__d17_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p18" lane="r1a1__p18_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d18" lane="p18__d18_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p19" lane="r1a2__p19_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d19" lane="p19__d19_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p20" lane="r1a3__p20_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d20" lane="p20__d20_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p21" lane="r1a4__p21_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d21" lane="p21__d21_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p22" lane="r1a5__p22_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d22" lane="p22__d22_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p23" lane="r1a6__p23_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d23" lane="p23__d23_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p24" lane="r1a7__p24_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d24" lane="p24__d24_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p25" lane="r1a8__p25_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d25" lane="p25__d25_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p26" lane="r1a9__p26_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d26" lane="p26__d26_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p27" lane="r2a0__p27_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d27" lane="p27__d27_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p28" lane="r2a1__p28_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d28" lane="p28__d28_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p29" lane="r2a2__p29_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d29" lane="p29__d29_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p30" lane="r2a3__p30_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d30" lane="p30__d30_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p31" lane="r2a4__p31_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d31" lane="p31__d31_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p32" lane="r2a5__p32_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d32" lane="p32__d32_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p33" lane="r2a6__p33_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d33" lane="p33__d33_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p34" lane="r2a7__p34_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d34" lane="p34__d34_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p35" lane="r2a8__p35_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d35" lane="p35__d35_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p36" lane="r2a9__p36_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d36" lane="p36__d36_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p37" lane="r3a0__p37_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d37" lane="p37__d37_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p38" lane="r3a1__p38_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d38" lane="p38__d38_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p39" lane="r3a2__p39_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d39" lane="p39__d39_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p40" lane="r3a3__p40_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d40" lane="p40__d40_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p41" lane="r3a4__p41_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d41" lane="p41__d41_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p42" lane="r3a5__p42_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d42" lane="p42__d42_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p43" lane="r3a6__p43_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d43" lane="p43__d43_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p44" lane="r3a7__p44_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d44" lane="p44__d44_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p45" lane="r3a8__p45_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d45" lane="p45__d45_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p46" lane="r3a9__p46_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d46" lane="p46__d46_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p47" lane="r4a0__p47_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d47" lane="p47__d47_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p48" lane="r4a1__p48_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d48" lane="p48__d48_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p49" lane="r4a2__p49_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d49" lane="p49__d49_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p50" lane="r4a3__p50_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d50" lane="p50__d50_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p51" lane="r4a4__p51_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d51" lane="p51__d51_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p52" lane="r4a5__p52_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d52" lane="p52__d52_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p53" lane="r4a6__p53_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d53" lane="p53__d53_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p54" lane="r4a7__p54_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d54" lane="p54__d54_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p55" lane="r4a8__p55_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d55" lane="p55__d55_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:p56" lane="r4a9__p56_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:d56" lane="p56__d56_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <parkingArea id="parkingArea:k1" lane="t0__k1_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:k2" lane="t1__k2_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:k3" lane="t2__k3_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:k4" lane="t3__k4_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:k5" lane="t4__k5_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:k6" lane="t5__k6_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:k7" lane="t6__k7_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:k8" lane="t7__k8_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:k9" lane="t8__k9_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:k10" lane="t9__k10_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:k11" lane="t10__k11_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:k12" lane="t11__k12_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <containerStop id="containerStop:p1" lane="s2__p1_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:p2" lane="s3__p2_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:p3" lane="s4__p3_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:p4" lane="s5__p4_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:p5" lane="s6__p5_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:p6" lane="s7__p6_0" startPos="6.2111" endPos="7.2111">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <parkingArea id="parkingArea:c1" lane="w0__c1_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <chargingStation id="chargingStation:c1" lane="w0__c1_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="charge"/>
  </chargingStation>
  <parkingArea id="parkingArea:c2" lane="w1__c2_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <chargingStation id="chargingStation:c2" lane="w1__c2_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="charge"/>
  </chargingStation>
  <parkingArea id="parkingArea:c3" lane="w2__c3_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <chargingStation id="chargingStation:c3" lane="w2__c3_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="charge"/>
  </chargingStation>
  <parkingArea id="parkingArea:c4" lane="w3__c4_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <chargingStation id="chargingStation:c4" lane="w3__c4_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="charge"/>
  </chargingStation>
  <parkingArea id="parkingArea:c5" lane="w4__c5_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <chargingStation id="chargingStation:c5" lane="w4__c5_0" startPos="7.0000" endPos="8.0000">
    <param key="agv.type" value="charge"/>
  </chargingStation>
</additional>
