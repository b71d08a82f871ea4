<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="agv" length="1.0" width="0.8" minGap="0.5" accel="1.0" decel="1.0" emergencyDecel="2.0" maxSpeed="1.0" sigma="0" speedDev="0" guiShape="truck"/>
  <vehicle id="agv0" type="agv" depart="0" departPos="7.2111" departSpeed="0">
    <route edges="t0__k1"/>
    <stop lane="t0__k1_0" endPos="7.2111" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv1" type="agv" depart="0" departPos="7.2111" departSpeed="0">
    <route edges="t1__k2"/>
    <stop lane="t1__k2_0" endPos="7.2111" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv2" type="agv" depart="0" departPos="7.2111" departSpeed="0">
    <route edges="t2__k3"/>
    <stop lane="t2__k3_0" endPos="7.2111" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv3" type="agv" depart="0" departPos="7.2111" departSpeed="0">
    <route edges="t3__k4"/>
    <stop lane="t3__k4_0" endPos="7.2111" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv4" type="agv" depart="0" departPos="7.2111" departSpeed="0">
    <route edges="t4__k5"/>
    <stop lane="t4__k5_0" endPos="7.2111" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv5" type="agv" depart="0" departPos="7.2111" departSpeed="0">
    <route edges="t5__k6"/>
    <stop lane="t5__k6_0" endPos="7.2111" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv6" type="agv" depart="0" departPos="7.2111" departSpeed="0">
    <route edges="t6__k7"/>
    <stop lane="t6__k7_0" endPos="7.2111" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv7" type="agv" depart="0" departPos="7.2111" departSpeed="0">
    <route edges="t7__k8"/>
    <stop lane="t7__k8_0" endPos="7.2111" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv8" type="agv" depart="0" departPos="7.2111" departSpeed="0">
    <route edges="t8__k9"/>
    <stop lane="t8__k9_0" endPos="7.2111" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv9" type="agv" depart="0" departPos="7.2111" departSpeed="0">
    <route edges="t9__k10"/>
    <stop lane="t9__k10_0" endPos="7.2111" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv10" type="agv" depart="0" departPos="7.2111" departSpeed="0">
    <route edges="t10__k11"/>
    <stop lane="t10__k11_0" endPos="7.2111" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv11" type="agv" depart="0" departPos="7.2111" departSpeed="0">
    <route edges="t11__k12"/>
    <stop lane="t11__k12_0" endPos="7.2111" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv12" type="agv" depart="0" departPos="8.0000" departSpeed="0">
    <route edges="w0__c1"/>
    <stop lane="w0__c1_0" endPos="8.0000" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv13" type="agv" depart="0" departPos="8.0000" departSpeed="0">
    <route edges="w1__c2"/>
    <stop lane="w1__c2_0" endPos="8.0000" duration="1e+09"/>
  </vehicle>
</routes>
