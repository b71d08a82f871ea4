<?xml version='1.0' encoding='UTF-8'?>
<!--
  generate.random_layout(rng_chooser(np.random.default_rng(1)), 'random1')
-->
<layout name="random1" version="1">
  <station id="a0_2" x="0" y="16"/>
  <station id="a1_2" x="8" y="16" type="pick"/>
  <station id="a2_2" x="16" y="16"/>
  <station id="a3_2" x="24" y="16"/>
  <station id="a3_1" x="24" y="8" type="park"/>
  <station id="a3_0" x="24" y="0"/>
  <station id="a2_0" x="16" y="0" type="pick"/>
  <station id="a1_0" x="8" y="0"/>
  <station id="a0_0" x="0" y="0"/>
  <station id="a0_1" x="0" y="8" type="park"/>
  <station id="b0_3" x="32" y="40"/>
  <station id="b1_3" x="40" y="40"/>
  <station id="b2_3" x="48" y="40"/>
  <station id="b2_2" x="48" y="32"/>
  <station id="b2_1" x="48" y="24"/>
  <station id="b2_0" x="48" y="16"/>
  <station id="b1_0" x="40" y="16"/>
  <station id="b0_0" x="32" y="16" type="drop"/>
  <station id="b0_1" x="32" y="24"/>
  <station id="b0_2" x="32" y="32"/>
  <station id="a2_1" x="16" y="8" type="drop"/>
  <station id="s1_1" x="20" y="11" type="park"/>
  <station id="b1_1" x="40" y="24"/>
  <station id="b1_2" x="40" y="32"/>
  <station id="s2_1" x="16" y="22" type="drop"/>
  <station id="s3_1" x="-6" y="8" type="drop"/>
  <station id="s4_1" x="54" y="32" type="park"/>
  <station id="s4_2" x="60" y="32" type="pick"/>
  <station id="s4_3" x="66" y="32" type="pick"/>
  <station id="s5_1" x="54" y="36"/>
  <segment from="a3_2" to="b0_0" bidirectional="true"/>
  <segment from="a0_2" to="a1_2"/>
  <segment from="a1_2" to="a2_2" bidirectional="true"/>
  <segment from="a2_2" to="a3_2"/>
  <segment from="a3_2" to="a3_1"/>
  <segment from="a3_1" to="a3_0"/>
  <segment from="a3_0" to="a2_0"/>
  <segment from="a2_0" to="a1_0"/>
  <segment from="a1_0" to="a0_0"/>
  <segment from="a0_0" to="a0_1"/>
  <segment from="a0_1" to="a0_2"/>
  <segment from="a2_0" to="a2_1" bidirectional="true"/>
  <segment from="a2_1" to="a2_2" bidirectional="true"/>
  <segment from="a2_1" to="s1_1" bidirectional="true"/>
  <segment from="b0_3" to="b1_3" bidirectional="true"/>
  <segment from="b1_3" to="b2_3"/>
  <segment from="b2_3" to="b2_2"/>
  <segment from="b2_2" to="b2_1"/>
  <segment from="b2_1" to="b2_0"/>
  <segment from="b2_0" to="b1_0"/>
  <segment from="b1_0" to="b0_0"/>
  <segment from="b0_0" to="b0_1"/>
  <segment from="b0_1" to="b0_2"/>
  <segment from="b0_2" to="b0_3"/>
  <segment from="b1_0" to="b1_1" bidirectional="true"/>
  <segment from="b1_1" to="b1_2" bidirectional="true"/>
  <segment from="b1_2" to="b1_3" bidirectional="true"/>
  <segment from="a2_2" to="s2_1" bidirectional="true"/>
  <segment from="a0_1" to="s3_1" bidirectional="true"/>
  <segment from="b2_2" to="s4_1" bidirectional="true"/>
  <segment from="s4_1" to="s4_2" bidirectional="true"/>
  <segment from="s4_2" to="s4_3" bidirectional="true"/>
  <segment from="s4_1" to="s5_1" bidirectional="true"/>
  <block id="B1" type="single-vehicle">
    <member station="b0_0"/>
    <member station="b0_1"/>
    <member station="b0_2"/>
    <member from="b0_0" to="b0_1"/>
    <member from="b0_1" to="b0_2"/>
  </block>
</layout>
