<?xml version='1.0' encoding='UTF-8'?>
<!--
  generate.random_layout(rng_chooser(np.random.default_rng(3)), 'random3')
-->
<layout name="random3" version="1">
  <station id="a0_1" x="0" y="8" type="pick"/>
  <station id="a1_1" x="8" y="8" type="drop"/>
  <station id="a2_1" x="16" y="8" type="park"/>
  <station id="a3_1" x="24" y="8" type="drop"/>
  <station id="a4_1" x="32" y="8"/>
  <station id="a5_1" x="40" y="8"/>
  <station id="a5_0" x="40" y="0" type="pick"/>
  <station id="a4_0" x="32" y="0" type="pick"/>
  <station id="a3_0" x="24" y="0" type="pick"/>
  <station id="a2_0" x="16" y="0" type="drop"/>
  <station id="a1_0" x="8" y="0"/>
  <station id="a0_0" x="0" y="0" type="park"/>
  <station id="s1_1" x="32" y="14"/>
  <station id="s1_2" x="32" y="20"/>
  <station id="s1_3" x="32" y="26" type="park"/>
  <segment from="a0_1" to="a1_1"/>
  <segment from="a1_1" to="a2_1"/>
  <segment from="a2_1" to="a3_1"/>
  <segment from="a3_1" to="a4_1" bidirectional="true"/>
  <segment from="a4_1" to="a5_1"/>
  <segment from="a5_1" to="a5_0"/>
  <segment from="a5_0" to="a4_0"/>
  <segment from="a4_0" to="a3_0"/>
  <segment from="a3_0" to="a2_0"/>
  <segment from="a2_0" to="a1_0"/>
  <segment from="a1_0" to="a0_0"/>
  <segment from="a0_0" to="a0_1"/>
  <segment from="a2_1" to="a2_0"/>
  <segment from="a3_1" to="a3_0"/>
  <segment from="a4_1" to="s1_1" bidirectional="true"/>
  <segment from="s1_1" to="s1_2" bidirectional="true"/>
  <segment from="s1_2" to="s1_3" bidirectional="true"/>
  <block id="B1" type="single-vehicle">
    <member station="a3_1"/>
    <member station="a4_1"/>
    <member from="a3_1" to="a4_1"/>
    <member from="a4_1" to="a3_1"/>
  </block>
  <block id="B2" type="same-direction">
    <member station="a0_1"/>
    <member station="a1_1"/>
    <member station="a2_1"/>
    <member from="a0_1" to="a1_1"/>
    <member from="a1_1" to="a2_1"/>
  </block>
</layout>
