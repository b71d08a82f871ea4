<?xml version='1.0' encoding='UTF-8'?>
<!--
  generate.random_layout(rng_chooser(np.random.default_rng(7)), 'random7')
-->
<layout name="random7" version="1">
  <station id="a0_2" x="0" y="16" type="drop"/>
  <station id="a1_2" x="8" y="16" type="pick"/>
  <station id="a2_2" x="16" y="16"/>
  <station id="a3_2" x="24" y="16"/>
  <station id="a4_2" x="32" y="16"/>
  <station id="a5_2" x="40" y="16" type="park"/>
  <station id="a5_1" x="40" y="8" type="park"/>
  <station id="a5_0" x="40" y="0"/>
  <station id="a4_0" x="32" y="0"/>
  <station id="a3_0" x="24" y="0" type="park"/>
  <station id="a2_0" x="16" y="0" type="drop"/>
  <station id="a1_0" x="8" y="0" type="pick"/>
  <station id="a0_0" x="0" y="0" type="pick"/>
  <station id="a0_1" x="0" y="8"/>
  <station id="b0_3" x="56" y="16" type="pick"/>
  <station id="b1_3" x="64" y="16"/>
  <station id="b2_3" x="72" y="16"/>
  <station id="b3_3" x="80" y="16"/>
  <station id="b4_3" x="88" y="16"/>
  <station id="b4_2" x="88" y="8" type="pick"/>
  <station id="b4_1" x="88" y="0"/>
  <station id="b4_0" x="88" y="-8"/>
  <station id="b3_0" x="80" y="-8" type="drop"/>
  <station id="b2_0" x="72" y="-8" type="pick"/>
  <station id="b1_0" x="64" y="-8"/>
  <station id="b0_0" x="56" y="-8" type="pick"/>
  <station id="b0_1" x="56" y="0"/>
  <station id="b0_2" x="56" y="8"/>
  <station id="ca5_2_1" x="48" y="16"/>
  <station id="a1_1" x="8" y="8" type="pick"/>
  <station id="a2_1" x="16" y="8"/>
  <station id="s1_1" x="20" y="11" type="drop"/>
  <station id="a3_1" x="24" y="8"/>
  <station id="a4_1" x="32" y="8"/>
  <station id="b1_1" x="64" y="0"/>
  <station id="b1_2" x="64" y="8"/>
  <station id="b2_1" x="72" y="0" type="drop"/>
  <station id="b2_2" x="72" y="8"/>
  <station id="b3_1" x="80" y="0"/>
  <station id="b3_2" x="80" y="8"/>
  <station id="s2_1" x="84" y="11" type="park"/>
  <station id="s3_1" x="8" y="22" type="pick"/>
  <station id="s3_2" x="8" y="28" type="drop"/>
  <station id="s3_3" x="8" y="34" type="pick"/>
  <station id="s3_4" x="8" y="40" type="drop"/>
  <station id="s4_1" x="12" y="22" type="pick"/>
  <station id="s5_1" x="-6" y="8" type="drop"/>
  <station id="s6_1" x="72" y="22" type="drop"/>
  <station id="s6_2" x="72" y="28" type="drop"/>
  <station id="s6_3" x="72" y="34" type="park"/>
  <station id="s7_1" x="76" y="22"/>
  <segment from="a5_2" to="ca5_2_1" bidirectional="true"/>
  <segment from="ca5_2_1" to="b0_3" bidirectional="true"/>
  <segment from="a0_2" to="a1_2"/>
  <segment from="a1_2" to="a2_2"/>
  <segment from="a2_2" to="a3_2" bidirectional="true"/>
  <segment from="a3_2" to="a4_2" bidirectional="true"/>
  <segment from="a4_2" to="a5_2"/>
  <segment from="a5_2" to="a5_1"/>
  <segment from="a5_1" to="a5_0"/>
  <segment from="a5_0" to="a4_0"/>
  <segment from="a4_0" to="a3_0"/>
  <segment from="a3_0" to="a2_0"/>
  <segment from="a2_0" to="a1_0"/>
  <segment from="a1_0" to="a0_0"/>
  <segment from="a0_0" to="a0_1"/>
  <segment from="a0_1" to="a0_2"/>
  <segment from="a1_0" to="a1_1"/>
  <segment from="a1_1" to="a1_2"/>
  <segment from="a2_0" to="a2_1"/>
  <segment from="a2_1" to="a2_2"/>
  <segment from="a2_1" to="s1_1" bidirectional="true"/>
  <segment from="a3_0" to="a3_1"/>
  <segment from="a3_1" to="a3_2"/>
  <segment from="a4_2" to="a4_1"/>
  <segment from="a4_1" to="a4_0"/>
  <segment from="b0_3" to="b1_3"/>
  <segment from="b1_3" to="b2_3"/>
  <segment from="b2_3" to="b3_3" bidirectional="true"/>
  <segment from="b3_3" to="b4_3"/>
  <segment from="b4_3" to="b4_2"/>
  <segment from="b4_2" to="b4_1"/>
  <segment from="b4_1" to="b4_0"/>
  <segment from="b4_0" to="b3_0"/>
  <segment from="b3_0" to="b2_0" bidirectional="true"/>
  <segment from="b2_0" to="b1_0"/>
  <segment from="b1_0" to="b0_0"/>
  <segment from="b0_0" to="b0_1" bidirectional="true"/>
  <segment from="b0_1" to="b0_2"/>
  <segment from="b0_2" to="b0_3" bidirectional="true"/>
  <segment from="b1_3" to="b1_2"/>
  <segment from="b1_2" to="b1_1"/>
  <segment from="b1_1" to="b1_0"/>
  <segment from="b2_0" to="b2_1"/>
  <segment from="b2_1" to="b2_2"/>
  <segment from="b2_2" to="b2_3"/>
  <segment from="b3_3" to="b3_2"/>
  <segment from="b3_2" to="b3_1"/>
  <segment from="b3_1" to="b3_0"/>
  <segment from="b3_2" to="s2_1" bidirectional="true"/>
  <segment from="a1_2" to="s3_1" bidirectional="true"/>
  <segment from="s3_1" to="s3_2" bidirectional="true"/>
  <segment from="s3_2" to="s3_3" bidirectional="true"/>
  <segment from="s3_3" to="s3_4" bidirectional="true"/>
  <segment from="s3_1" to="s4_1" bidirectional="true"/>
  <segment from="a0_1" to="s5_1" bidirectional="true"/>
  <segment from="b2_3" to="s6_1" bidirectional="true"/>
  <segment from="s6_1" to="s6_2" bidirectional="true"/>
  <segment from="s6_2" to="s6_3" bidirectional="true"/>
  <segment from="s6_1" to="s7_1" bidirectional="true"/>
  <block id="B1" type="single-vehicle">
    <member station="a5_2"/>
    <member station="a5_1"/>
    <member from="a5_2" to="a5_1"/>
  </block>
</layout>
