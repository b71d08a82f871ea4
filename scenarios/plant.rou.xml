<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="agv" length="1.0" width="0.8" minGap="0.5" accel="1.0" decel="1.0" emergencyDecel="2.0" maxSpeed="1.0" sigma="0" speedDev="0" guiShape="truck"/>
  <vehicle id="agv0" type="agv" depart="0" departPos="5.2490" departSpeed="0">
    <route edges="T0__PK1"/>
    <stop lane="T0__PK1_0" endPos="5.2490" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv1" type="agv" depart="0" departPos="5.2490" departSpeed="0">
    <route edges="T1__PK2"/>
    <stop lane="T1__PK2_0" endPos="5.2490" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv2" type="agv" depart="0" departPos="5.2490" departSpeed="0">
    <route edges="T2__PK3"/>
    <stop lane="T2__PK3_0" endPos="5.2490" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv3" type="agv" depart="0" departPos="5.2490" departSpeed="0">
    <route edges="T5__PK4"/>
    <stop lane="T5__PK4_0" endPos="5.2490" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv4" type="agv" depart="0" departPos="5.2490" departSpeed="0">
    <route edges="T6__PK5"/>
    <stop lane="T6__PK5_0" endPos="5.2490" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv5" type="agv" depart="0" departPos="5.2490" departSpeed="0">
    <route edges="T9__PK6"/>
    <stop lane="T9__PK6_0" endPos="5.2490" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv6" type="agv" depart="0" departPos="5.2490" departSpeed="0">
    <route edges="T10__PK7"/>
    <stop lane="T10__PK7_0" endPos="5.2490" duration="1e+09"/>
  </vehicle>
  <vehicle id="agv7" type="agv" depart="0" departPos="5.2490" departSpeed="0">
    <route edges="T11__PK8"/>
    <stop lane="T11__PK8_0" endPos="5.2490" duration="1e+09"/>
  </vehicle>
</routes>
