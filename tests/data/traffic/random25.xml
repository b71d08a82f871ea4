<?xml version='1.0' encoding='UTF-8'?>
<!--
  generate.random_layout(rng_chooser(np.random.default_rng(25)), 'random25')
-->
<layout name="random25" version="1">
  <station id="a0_1" x="0" y="8" type="pick"/>
  <station id="a1_1" x="8" y="8" type="park"/>
  <station id="a2_1" x="16" y="8"/>
  <station id="a3_1" x="24" y="8"/>
  <station id="a4_1" x="32" y="8"/>
  <station id="a4_0" x="32" y="0"/>
  <station id="a3_0" x="24" y="0" type="pick"/>
  <station id="a2_0" x="16" y="0" type="pick"/>
  <station id="a1_0" x="8" y="0"/>
  <station id="a0_0" x="0" y="0"/>
  <station id="b0_2" x="40" y="8"/>
  <station id="b1_2" x="48" y="8"/>
  <station id="b2_2" x="56" y="8"/>
  <station id="b2_1" x="56" y="0"/>
  <station id="b2_0" x="56" y="-8"/>
  <station id="b1_0" x="48" y="-8" type="drop"/>
  <station id="b0_0" x="40" y="-8"/>
  <station id="b0_1" x="40" y="0"/>
  <station id="b1_1" x="48" y="0" type="pick"/>
  <station id="s1_1" x="8" y="-6" type="pick"/>
  <station id="s1_2" x="8" y="-12" type="drop"/>
  <station id="s2_1" x="16" y="-6" type="drop"/>
  <station id="s2_2" x="16" y="-12" type="park"/>
  <segment from="a4_0" to="b0_1" bidirectional="true"/>
  <segment from="a0_1" to="a1_1"/>
  <segment from="a1_1" to="a2_1"/>
  <segment from="a2_1" to="a3_1"/>
  <segment from="a3_1" to="a4_1"/>
  <segment from="a4_1" to="a4_0" bidirectional="true"/>
  <segment from="a4_0" to="a3_0"/>
  <segment from="a3_0" to="a2_0"/>
  <segment from="a2_0" to="a1_0"/>
  <segment from="a1_0" to="a0_0"/>
  <segment from="a0_0" to="a0_1"/>
  <segment from="a3_0" to="a3_1" bidirectional="true"/>
  <segment from="b0_2" to="b1_2"/>
  <segment from="b1_2" to="b2_2" bidirectional="true"/>
  <segment from="b2_2" to="b2_1"/>
  <segment from="b2_1" to="b2_0"/>
  <segment from="b2_0" to="b1_0"/>
  <segment from="b1_0" to="b0_0"/>
  <segment from="b0_0" to="b0_1"/>
  <segment from="b0_1" to="b0_2"/>
  <segment from="b1_2" to="b1_1"/>
  <segment from="b1_1" to="b1_0"/>
  <segment from="a1_0" to="s1_1" bidirectional="true"/>
  <segment from="s1_1" to="s1_2" bidirectional="true"/>
  <segment from="a2_0" to="s2_1" bidirectional="true"/>
  <segment from="s2_1" to="s2_2" bidirectional="true"/>
  <block id="B1" type="same-direction">
    <member station="a0_1"/>
    <member station="a1_1"/>
    <member from="a0_1" to="a1_1"/>
  </block>
  <block id="B2" type="single-vehicle">
    <member station="a4_0"/>
    <member station="a3_0"/>
    <member station="a2_0"/>
    <member from="a4_0" to="a3_0"/>
    <member from="a3_0" to="a2_0"/>
  </block>
</layout>
