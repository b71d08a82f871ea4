<?xml version='1.0' encoding='UTF-8'?>
<!--
  generate.random_layout(rng_chooser(np.random.default_rng(35)), 'random35')
-->
<layout name="random35" version="1">
  <station id="a0_2" x="0" y="16"/>
  <station id="a1_2" x="8" y="16"/>
  <station id="a2_2" x="16" y="16"/>
  <station id="a2_1" x="16" y="8"/>
  <station id="a2_0" x="16" y="0"/>
  <station id="a1_0" x="8" y="0"/>
  <station id="a0_0" x="0" y="0" type="drop"/>
  <station id="a0_1" x="0" y="8" type="pick"/>
  <station id="b0_1" x="40" y="16"/>
  <station id="b1_1" x="48" y="16" type="pick"/>
  <station id="b2_1" x="56" y="16" type="park"/>
  <station id="b3_1" x="64" y="16"/>
  <station id="b4_1" x="72" y="16" type="park"/>
  <station id="b4_0" x="72" y="8" type="pick"/>
  <station id="b3_0" x="64" y="8"/>
  <station id="b2_0" x="56" y="8"/>
  <station id="b1_0" x="48" y="8"/>
  <station id="b0_0" x="40" y="8"/>
  <station id="ca2_1_1" x="24" y="8" type="pick"/>
  <station id="ca2_1_2" x="32" y="8" type="drop"/>
  <station id="a1_1" x="8" y="8"/>
  <station id="s1_1" x="-6" y="8" type="drop"/>
  <station id="s1_2" x="-12" y="8" type="park"/>
  <station id="s1_3" x="-18" y="8" type="park"/>
  <segment from="a2_1" to="ca2_1_1" bidirectional="true"/>
  <segment from="ca2_1_1" to="ca2_1_2" bidirectional="true"/>
  <segment from="ca2_1_2" to="b0_0" bidirectional="true"/>
  <segment from="a0_2" to="a1_2"/>
  <segment from="a1_2" to="a2_2"/>
  <segment from="a2_2" to="a2_1"/>
  <segment from="a2_1" to="a2_0"/>
  <segment from="a2_0" to="a1_0"/>
  <segment from="a1_0" to="a0_0"/>
  <segment from="a0_0" to="a0_1" bidirectional="true"/>
  <segment from="a0_1" to="a0_2"/>
  <segment from="a1_0" to="a1_1" bidirectional="true"/>
  <segment from="a1_1" to="a1_2" bidirectional="true"/>
  <segment from="b0_1" to="b1_1" bidirectional="true"/>
  <segment from="b1_1" to="b2_1"/>
  <segment from="b2_1" to="b3_1"/>
  <segment from="b3_1" to="b4_1" bidirectional="true"/>
  <segment from="b4_1" to="b4_0"/>
  <segment from="b4_0" to="b3_0"/>
  <segment from="b3_0" to="b2_0" bidirectional="true"/>
  <segment from="b2_0" to="b1_0"/>
  <segment from="b1_0" to="b0_0"/>
  <segment from="b0_0" to="b0_1"/>
  <segment from="b2_0" to="b2_1" bidirectional="true"/>
  <segment from="a0_1" to="s1_1" bidirectional="true"/>
  <segment from="s1_1" to="s1_2" bidirectional="true"/>
  <segment from="s1_2" to="s1_3" bidirectional="true"/>
  <block id="B1" type="same-direction">
    <member station="b1_1"/>
    <member station="b2_1"/>
    <member from="b1_1" to="b2_1"/>
  </block>
</layout>
