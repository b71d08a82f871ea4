<?xml version='1.0' encoding='UTF-8'?>
<!--
  generate.random_layout(rng_chooser(np.random.default_rng(145)), 'random145')
-->
<layout name="random145" version="1">
  <station id="a0_2" x="0" y="16"/>
  <station id="a1_2" x="8" y="16"/>
  <station id="a2_2" x="16" y="16" type="drop"/>
  <station id="a3_2" x="24" y="16" type="park"/>
  <station id="a4_2" x="32" y="16" type="pick"/>
  <station id="a4_1" x="32" y="8"/>
  <station id="a4_0" x="32" y="0"/>
  <station id="a3_0" x="24" y="0" type="pick"/>
  <station id="a2_0" x="16" y="0" type="pick"/>
  <station id="a1_0" x="8" y="0"/>
  <station id="a0_0" x="0" y="0"/>
  <station id="a0_1" x="0" y="8"/>
  <station id="a1_1" x="8" y="8" type="pick"/>
  <station id="a2_1" x="16" y="8"/>
  <station id="a3_1" x="24" y="8" type="pick"/>
  <segment from="a0_2" to="a1_2"/>
  <segment from="a1_2" to="a2_2"/>
  <segment from="a2_2" to="a3_2" bidirectional="true"/>
  <segment from="a3_2" to="a4_2"/>
  <segment from="a4_2" to="a4_1"/>
  <segment from="a4_1" to="a4_0"/>
  <segment from="a4_0" to="a3_0" bidirectional="true"/>
  <segment from="a3_0" to="a2_0" bidirectional="true"/>
  <segment from="a2_0" to="a1_0"/>
  <segment from="a1_0" to="a0_0"/>
  <segment from="a0_0" to="a0_1"/>
  <segment from="a0_1" to="a0_2"/>
  <segment from="a1_0" to="a1_1" bidirectional="true"/>
  <segment from="a1_1" to="a1_2" bidirectional="true"/>
  <segment from="a2_0" to="a2_1"/>
  <segment from="a2_1" to="a2_2"/>
  <segment from="a3_0" to="a3_1" bidirectional="true"/>
  <segment from="a3_1" to="a3_2" bidirectional="true"/>
  <block id="B1" type="same-direction">
    <member station="a1_2"/>
    <member station="a2_2"/>
    <member station="a3_2"/>
    <member from="a1_2" to="a2_2"/>
    <member from="a2_2" to="a3_2"/>
    <member from="a3_2" to="a2_2"/>
  </block>
  <block id="B2" type="same-direction">
    <member station="a3_2"/>
    <member station="a4_2"/>
    <member station="a4_1"/>
    <member from="a3_2" to="a4_2"/>
    <member from="a4_2" to="a4_1"/>
  </block>
</layout>
