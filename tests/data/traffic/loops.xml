<?xml version='1.0' encoding='UTF-8'?>
<!--
  generate.loops_and_corridor()
-->
<layout name="loops" version="1">
  <station id="L0_2" x="0" y="16" type="park"/>
  <station id="L1_2" x="8" y="16"/>
  <station id="L2_2" x="16" y="16"/>
  <station id="L3_2" x="24" y="16"/>
  <station id="L4_2" x="32" y="16"/>
  <station id="L4_1" x="32" y="8"/>
  <station id="L4_0" x="32" y="0"/>
  <station id="L3_0" x="24" y="0"/>
  <station id="L2_0" x="16" y="0"/>
  <station id="L1_0" x="8" y="0"/>
  <station id="L0_0" x="0" y="0"/>
  <station id="L0_1" x="0" y="8"/>
  <station id="R0_2" x="64" y="16" type="park"/>
  <station id="R1_2" x="72" y="16"/>
  <station id="R2_2" x="80" y="16"/>
  <station id="R3_2" x="88" y="16"/>
  <station id="R4_2" x="96" y="16"/>
  <station id="R4_1" x="96" y="8"/>
  <station id="R4_0" x="96" y="0"/>
  <station id="R3_0" x="88" y="0"/>
  <station id="R2_0" x="80" y="0"/>
  <station id="R1_0" x="72" y="0"/>
  <station id="R0_0" x="64" y="0"/>
  <station id="R0_1" x="64" y="8"/>
  <station id="cL4_1_1" x="42.666666666666664" y="8"/>
  <station id="cL4_1_2" x="53.33333333333333" y="8"/>
  <station id="x1_1" x="8" y="22" type="pick"/>
  <station id="x1_2" x="8" y="28" type="drop"/>
  <station id="x2_1" x="16" y="22" type="pick"/>
  <station id="x2_2" x="16" y="28" type="drop"/>
  <station id="x3_1" x="24" y="22" type="pick"/>
  <station id="x3_2" x="24" y="28" type="drop"/>
  <station id="x4_1" x="8" y="-6" type="pick"/>
  <station id="x4_2" x="8" y="-12" type="drop"/>
  <station id="x5_1" x="16" y="-6" type="pick"/>
  <station id="x5_2" x="16" y="-12" type="drop"/>
  <station id="x6_1" x="24" y="-6" type="pick"/>
  <station id="x6_2" x="24" y="-12" type="drop"/>
  <station id="x7_1" x="-6" y="8" type="pick"/>
  <station id="x7_2" x="-12" y="8" type="drop"/>
  <station id="x8_1" x="72" y="22" type="pick"/>
  <station id="x8_2" x="72" y="28" type="drop"/>
  <station id="x9_1" x="80" y="22" type="pick"/>
  <station id="x9_2" x="80" y="28" type="drop"/>
  <station id="x10_1" x="88" y="22" type="pick"/>
  <station id="x10_2" x="88" y="28" type="drop"/>
  <station id="x11_1" x="72" y="-6" type="pick"/>
  <station id="x11_2" x="72" y="-12" type="drop"/>
  <station id="x12_1" x="80" y="-6" type="pick"/>
  <station id="x12_2" x="80" y="-12" type="drop"/>
  <station id="x13_1" x="88" y="-6" type="pick"/>
  <station id="x13_2" x="88" y="-12" type="drop"/>
  <station id="x14_1" x="102" y="8" type="pick"/>
  <station id="x14_2" x="108" y="8" type="drop"/>
  <segment from="L0_2" to="L1_2"/>
  <segment from="L1_2" to="L2_2"/>
  <segment from="L2_2" to="L3_2"/>
  <segment from="L3_2" to="L4_2"/>
  <segment from="L4_2" to="L4_1"/>
  <segment from="L4_1" to="L4_0"/>
  <segment from="L4_0" to="L3_0"/>
  <segment from="L3_0" to="L2_0"/>
  <segment from="L2_0" to="L1_0"/>
  <segment from="L1_0" to="L0_0"/>
  <segment from="L0_0" to="L0_1"/>
  <segment from="L0_1" to="L0_2"/>
  <segment from="R0_2" to="R1_2"/>
  <segment from="R1_2" to="R2_2"/>
  <segment from="R2_2" to="R3_2"/>
  <segment from="R3_2" to="R4_2"/>
  <segment from="R4_2" to="R4_1"/>
  <segment from="R4_1" to="R4_0"/>
  <segment from="R4_0" to="R3_0"/>
  <segment from="R3_0" to="R2_0"/>
  <segment from="R2_0" to="R1_0"/>
  <segment from="R1_0" to="R0_0"/>
  <segment from="R0_0" to="R0_1"/>
  <segment from="R0_1" to="R0_2"/>
  <segment from="L4_1" to="cL4_1_1" bidirectional="true"/>
  <segment from="cL4_1_1" to="cL4_1_2" bidirectional="true"/>
  <segment from="cL4_1_2" to="R0_1" bidirectional="true"/>
  <segment from="L1_2" to="x1_1" bidirectional="true"/>
  <segment from="x1_1" to="x1_2" bidirectional="true"/>
  <segment from="L2_2" to="x2_1" bidirectional="true"/>
  <segment from="x2_1" to="x2_2" bidirectional="true"/>
  <segment from="L3_2" to="x3_1" bidirectional="true"/>
  <segment from="x3_1" to="x3_2" bidirectional="true"/>
  <segment from="L1_0" to="x4_1" bidirectional="true"/>
  <segment from="x4_1" to="x4_2" bidirectional="true"/>
  <segment from="L2_0" to="x5_1" bidirectional="true"/>
  <segment from="x5_1" to="x5_2" bidirectional="true"/>
  <segment from="L3_0" to="x6_1" bidirectional="true"/>
  <segment from="x6_1" to="x6_2" bidirectional="true"/>
  <segment from="L0_1" to="x7_1" bidirectional="true"/>
  <segment from="x7_1" to="x7_2" bidirectional="true"/>
  <segment from="R1_2" to="x8_1" bidirectional="true"/>
  <segment from="x8_1" to="x8_2" bidirectional="true"/>
  <segment from="R2_2" to="x9_1" bidirectional="true"/>
  <segment from="x9_1" to="x9_2" bidirectional="true"/>
  <segment from="R3_2" to="x10_1" bidirectional="true"/>
  <segment from="x10_1" to="x10_2" bidirectional="true"/>
  <segment from="R1_0" to="x11_1" bidirectional="true"/>
  <segment from="x11_1" to="x11_2" bidirectional="true"/>
  <segment from="R2_0" to="x12_1" bidirectional="true"/>
  <segment from="x12_1" to="x12_2" bidirectional="true"/>
  <segment from="R3_0" to="x13_1" bidirectional="true"/>
  <segment from="x13_1" to="x13_2" bidirectional="true"/>
  <segment from="R4_1" to="x14_1" bidirectional="true"/>
  <segment from="x14_1" to="x14_2" bidirectional="true"/>
</layout>
