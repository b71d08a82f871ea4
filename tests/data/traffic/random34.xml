<?xml version='1.0' encoding='UTF-8'?>
<!--
  generate.random_layout(rng_chooser(np.random.default_rng(34)), 'random34')
-->
<layout name="random34" version="1">
  <station id="a0_1" x="0" y="8"/>
  <station id="a1_1" x="8" y="8" type="park"/>
  <station id="a2_1" x="16" y="8" type="drop"/>
  <station id="a2_0" x="16" y="0"/>
  <station id="a1_0" x="8" y="0" type="pick"/>
  <station id="a0_0" x="0" y="0" type="park"/>
  <station id="s1_1" x="8" y="-6"/>
  <station id="s2_1" x="4" y="-6" type="park"/>
  <segment from="a0_1" to="a1_1" bidirectional="true"/>
  <segment from="a1_1" to="a2_1"/>
  <segment from="a2_1" to="a2_0"/>
  <segment from="a2_0" to="a1_0"/>
  <segment from="a1_0" to="a0_0"/>
  <segment from="a0_0" to="a0_1"/>
  <segment from="a1_0" to="a1_1"/>
  <segment from="a1_0" to="s1_1" bidirectional="true"/>
  <segment from="s1_1" to="s2_1" bidirectional="true"/>
  <block id="B1" type="same-direction">
    <member station="a1_0"/>
    <member station="a0_0"/>
    <member from="a1_0" to="a0_0"/>
  </block>
  <block id="B2" type="same-direction">
    <member station="a1_1"/>
    <member station="a2_1"/>
    <member from="a1_1" to="a2_1"/>
  </block>
</layout>
