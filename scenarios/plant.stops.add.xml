<?xml version='1.0' encoding='UTF-8'?>
<additional>
  <containerStop id="containerStop:RA1" lane="B4__RA1_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:RA2" lane="A1__RA2_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:RA3" lane="A2__RA3_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:RA4" lane="A3__RA4_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:RA5" lane="A4__RA5_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:RC1" lane="T4__RC1_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:RC2" lane="C4__RC2_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:RC3" lane="C3__RC3_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:RC4" lane="C2__RC4_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:RC5" lane="C1__RC5_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:GI1" lane="T12__GI1_0" startPos="4.9810" endPos="5.9810">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:GO1" lane="B12__GO1_0" startPos="4.9810" endPos="5.9810">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:GI2" lane="W1__GI2_0" startPos="4.9810" endPos="5.9810">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:GO2" lane="E1__GO2_0" startPos="4.9810" endPos="5.9810">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:GI3" lane="W2__GI3_0" startPos="4.9810" endPos="5.9810">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:GO3" lane="E2__GO3_0" startPos="4.9810" endPos="5.9810">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:GI4" lane="W3__GI4_0" startPos="4.9810" endPos="5.9810">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:GO4" lane="E3__GO4_0" startPos="4.9810" endPos="5.9810">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <containerStop id="containerStop:GI5" lane="W4__GI5_0" startPos="4.9810" endPos="5.9810">
    <param key="agv.type" value="pick"/>
  </containerStop>
  <containerStop id="containerStop:GO5" lane="E4__GO5_0" startPos="4.9810" endPos="5.9810">
    <param key="agv.type" value="drop"/>
  </containerStop>
  <parkingArea id="parkingArea:PK1" lane="T0__PK1_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:PK2" lane="T1__PK2_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:PK3" lane="T2__PK3_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:PK4" lane="T5__PK4_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:PK5" lane="T6__PK5_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:PK6" lane="T9__PK6_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:PK7" lane="T10__PK7_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:PK8" lane="T11__PK8_0" startPos="4.2490" endPos="5.2490">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <parkingArea id="parkingArea:CH1" lane="B2__CH1_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <chargingStation id="chargingStation:CH1" lane="B2__CH1_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="charge"/>
  </chargingStation>
  <parkingArea id="parkingArea:CH2" lane="B6__CH2_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <chargingStation id="chargingStation:CH2" lane="B6__CH2_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="charge"/>
  </chargingStation>
  <parkingArea id="parkingArea:CH3" lane="B10__CH3_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="park"/>
  </parkingArea>
  <chargingStation id="chargingStation:CH3" lane="B10__CH3_0" startPos="5.0000" endPos="6.0000">
    <param key="agv.type" value="charge"/>
  </chargingStation>
</additional>
