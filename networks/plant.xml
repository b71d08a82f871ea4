<?xml version='1.0' encoding='UTF-8'?>
<!--
  Imported by agvsumo from plant.opentcs.xml (openTCS plant model 7.0.0).
  Notice: plant.opentcs.xml:879: 8 vehicles give the default fleet size; their speeds and sizes are not used (agvsumo's AGV type applies)
  Notice: plant.opentcs.xml:879: energyLevelSufficientlyRecharged not used (a charging AGV may leave for work above energyLevelGood)
  Notice: plant.opentcs.xml:1040: block names written as valid ids (3): 'Block charger 1' -> 'Block_charger_1', 'Block charger 2' -> 'Block_charger_2', 'Block charger 3' -> 'Block_charger_3'
-->
<layout name="plant" version="1">
  <station id="B0" x="0" y="0"/>
  <station id="B1" x="6" y="0"/>
  <station id="B2" x="12" y="0"/>
  <station id="B3" x="18" y="0"/>
  <station id="B4" x="24" y="0"/>
  <station id="B5" x="30" y="0"/>
  <station id="B6" x="36" y="0"/>
  <station id="B7" x="42" y="0"/>
  <station id="B8" x="48" y="0"/>
  <station id="B9" x="54" y="0"/>
  <station id="B10" x="60" y="0"/>
  <station id="B11" x="66" y="0"/>
  <station id="B12" x="72" y="0"/>
  <station id="E1" x="72" y="8"/>
  <station id="E2" x="72" y="16"/>
  <station id="E3" x="72" y="24"/>
  <station id="E4" x="72" y="32"/>
  <station id="T0" x="72" y="40"/>
  <station id="T1" x="66" y="40"/>
  <station id="T2" x="60" y="40"/>
  <station id="T3" x="54" y="40"/>
  <station id="T4" x="48" y="40"/>
  <station id="T5" x="42" y="40"/>
  <station id="T6" x="36" y="40"/>
  <station id="T7" x="30" y="40"/>
  <station id="T8" x="24" y="40"/>
  <station id="T9" x="18" y="40"/>
  <station id="T10" x="12" y="40"/>
  <station id="T11" x="6" y="40"/>
  <station id="T12" x="0" y="40"/>
  <station id="W1" x="0" y="32"/>
  <station id="W2" x="0" y="24"/>
  <station id="W3" x="0" y="16"/>
  <station id="W4" x="0" y="8"/>
  <station id="A1" x="24" y="8"/>
  <station id="A2" x="24" y="16"/>
  <station id="A3" x="24" y="24"/>
  <station id="A4" x="24" y="32"/>
  <station id="C4" x="48" y="32"/>
  <station id="C3" x="48" y="24"/>
  <station id="C2" x="48" y="16"/>
  <station id="C1" x="48" y="8"/>
  <station id="RA1" x="27" y="4" type="drop"/>
  <station id="RA2" x="21" y="12" type="pick"/>
  <station id="RA3" x="27" y="20" type="drop"/>
  <station id="RA4" x="21" y="28" type="pick"/>
  <station id="RA5" x="27" y="36" type="drop"/>
  <station id="RC1" x="51" y="36" type="drop"/>
  <station id="RC2" x="45" y="28" type="pick"/>
  <station id="RC3" x="51" y="20" type="drop"/>
  <station id="RC4" x="45" y="12" type="pick"/>
  <station id="RC5" x="51" y="4" type="drop"/>
  <station id="GI1" x="-4" y="36" type="pick"/>
  <station id="GO1" x="76" y="4" type="drop"/>
  <station id="GI2" x="-4" y="28" type="pick"/>
  <station id="GO2" x="76" y="12" type="drop"/>
  <station id="GI3" x="-4" y="20" type="pick"/>
  <station id="GO3" x="76" y="20" type="drop"/>
  <station id="GI4" x="-4" y="12" type="pick"/>
  <station id="GO4" x="76" y="28" type="drop"/>
  <station id="GI5" x="-4" y="4" type="pick"/>
  <station id="GO5" x="76" y="36" type="drop"/>
  <station id="PK1" x="69" y="44" type="park"/>
  <station id="PK2" x="63" y="44" type="park"/>
  <station id="PK3" x="57" y="44" type="park"/>
  <station id="PK4" x="39" y="44" type="park"/>
  <station id="PK5" x="33" y="44" type="park"/>
  <station id="PK6" x="15" y="44" type="park"/>
  <station id="PK7" x="9" y="44" type="park"/>
  <station id="PK8" x="3" y="44" type="park"/>
  <station id="CH1" x="12" y="-6" type="park charge"/>
  <station id="CH2" x="36" y="-6" type="park charge"/>
  <station id="CH3" x="60" y="-6" type="park charge"/>
  <segment from="B0" to="B1" speed="1"/>
  <segment from="B1" to="B2" speed="1"/>
  <segment from="B2" to="B3" speed="1"/>
  <segment from="B3" to="B4" speed="1"/>
  <segment from="B4" to="B5" speed="1"/>
  <segment from="B5" to="B6" speed="1"/>
  <segment from="B6" to="B7" speed="1"/>
  <segment from="B7" to="B8" speed="1"/>
  <segment from="B8" to="B9" speed="1"/>
  <segment from="B9" to="B10" speed="1"/>
  <segment from="B10" to="B11" speed="1"/>
  <segment from="B11" to="B12" speed="1"/>
  <segment from="B12" to="E1" speed="1"/>
  <segment from="E1" to="E2" speed="1"/>
  <segment from="E2" to="E3" speed="1"/>
  <segment from="E3" to="E4" speed="1"/>
  <segment from="E4" to="T0" speed="1"/>
  <segment from="T0" to="T1" speed="1"/>
  <segment from="T1" to="T2" speed="1"/>
  <segment from="T2" to="T3" speed="1"/>
  <segment from="T3" to="T4" speed="1"/>
  <segment from="T4" to="T5" speed="1"/>
  <segment from="T5" to="T6" speed="1"/>
  <segment from="T6" to="T7" speed="1"/>
  <segment from="T7" to="T8" speed="1"/>
  <segment from="T8" to="T9" speed="1"/>
  <segment from="T9" to="T10" speed="1"/>
  <segment from="T10" to="T11" speed="1"/>
  <segment from="T11" to="T12" speed="1"/>
  <segment from="T12" to="W1" speed="1"/>
  <segment from="W1" to="W2" speed="1"/>
  <segment from="W2" to="W3" speed="1"/>
  <segment from="W3" to="W4" speed="1"/>
  <segment from="W4" to="B0" speed="1"/>
  <segment from="B4" to="A1" speed="1"/>
  <segment from="A1" to="A2" speed="1"/>
  <segment from="A2" to="A3" speed="1"/>
  <segment from="A3" to="A4" speed="1"/>
  <segment from="A4" to="T8" speed="1"/>
  <segment from="T4" to="C4" speed="1"/>
  <segment from="C4" to="C3" speed="1"/>
  <segment from="C3" to="C2" speed="1"/>
  <segment from="C2" to="C1" speed="1"/>
  <segment from="C1" to="B8" speed="1"/>
  <segment from="B4" to="RA1" length="5.249" speed="0.5"/>
  <segment from="RA1" to="A1" length="5.249" speed="0.5"/>
  <segment from="A1" to="RA2" length="5.249" speed="0.5"/>
  <segment from="RA2" to="A2" length="5.249" speed="0.5"/>
  <segment from="A2" to="RA3" length="5.249" speed="0.5"/>
  <segment from="RA3" to="A3" length="5.249" speed="0.5"/>
  <segment from="A3" to="RA4" length="5.249" speed="0.5"/>
  <segment from="RA4" to="A4" length="5.249" speed="0.5"/>
  <segment from="A4" to="RA5" length="5.249" speed="0.5"/>
  <segment from="RA5" to="T8" length="5.249" speed="0.5"/>
  <segment from="T4" to="RC1" length="5.249" speed="0.5"/>
  <segment from="RC1" to="C4" length="5.249" speed="0.5"/>
  <segment from="C4" to="RC2" length="5.249" speed="0.5"/>
  <segment from="RC2" to="C3" length="5.249" speed="0.5"/>
  <segment from="C3" to="RC3" length="5.249" speed="0.5"/>
  <segment from="RC3" to="C2" length="5.249" speed="0.5"/>
  <segment from="C2" to="RC4" length="5.249" speed="0.5"/>
  <segment from="RC4" to="C1" length="5.249" speed="0.5"/>
  <segment from="C1" to="RC5" length="5.249" speed="0.5"/>
  <segment from="RC5" to="B8" length="5.249" speed="0.5"/>
  <segment from="T12" to="GI1" length="5.981" speed="0.5"/>
  <segment from="GI1" to="W1" length="5.981" speed="0.5"/>
  <segment from="B12" to="GO1" length="5.981" speed="0.5"/>
  <segment from="GO1" to="E1" length="5.981" speed="0.5"/>
  <segment from="W1" to="GI2" length="5.981" speed="0.5"/>
  <segment from="GI2" to="W2" length="5.981" speed="0.5"/>
  <segment from="E1" to="GO2" length="5.981" speed="0.5"/>
  <segment from="GO2" to="E2" length="5.981" speed="0.5"/>
  <segment from="W2" to="GI3" length="5.981" speed="0.5"/>
  <segment from="GI3" to="W3" length="5.981" speed="0.5"/>
  <segment from="E2" to="GO3" length="5.981" speed="0.5"/>
  <segment from="GO3" to="E3" length="5.981" speed="0.5"/>
  <segment from="W3" to="GI4" length="5.981" speed="0.5"/>
  <segment from="GI4" to="W4" length="5.981" speed="0.5"/>
  <segment from="E3" to="GO4" length="5.981" speed="0.5"/>
  <segment from="GO4" to="E4" length="5.981" speed="0.5"/>
  <segment from="W4" to="GI5" length="5.981" speed="0.5"/>
  <segment from="GI5" to="B0" length="5.981" speed="0.5"/>
  <segment from="E4" to="GO5" length="5.981" speed="0.5"/>
  <segment from="GO5" to="T0" length="5.981" speed="0.5"/>
  <segment from="T0" to="PK1" length="5.249" speed="0.5"/>
  <segment from="PK1" to="T1" length="5.249" speed="0.5"/>
  <segment from="T1" to="PK2" length="5.249" speed="0.5"/>
  <segment from="PK2" to="T2" length="5.249" speed="0.5"/>
  <segment from="T2" to="PK3" length="5.249" speed="0.5"/>
  <segment from="PK3" to="T3" length="5.249" speed="0.5"/>
  <segment from="T5" to="PK4" length="5.249" speed="0.5"/>
  <segment from="PK4" to="T6" length="5.249" speed="0.5"/>
  <segment from="T6" to="PK5" length="5.249" speed="0.5"/>
  <segment from="PK5" to="T7" length="5.249" speed="0.5"/>
  <segment from="T9" to="PK6" length="5.249" speed="0.5"/>
  <segment from="PK6" to="T10" length="5.249" speed="0.5"/>
  <segment from="T10" to="PK7" length="5.249" speed="0.5"/>
  <segment from="PK7" to="T11" length="5.249" speed="0.5"/>
  <segment from="T11" to="PK8" length="5.249" speed="0.5"/>
  <segment from="PK8" to="T12" length="5.249" speed="0.5"/>
  <segment from="B2" to="CH1" speed="0.4" bidirectional="true"/>
  <segment from="B6" to="CH2" speed="0.4" bidirectional="true"/>
  <segment from="B10" to="CH3" speed="0.4" bidirectional="true"/>
  <block id="Block_charger_1" type="single-vehicle">
    <member station="CH1"/>
    <member from="B2" to="CH1"/>
    <member from="CH1" to="B2"/>
  </block>
  <block id="Block_charger_2" type="single-vehicle">
    <member station="CH2"/>
    <member from="B6" to="CH2"/>
    <member from="CH2" to="B6"/>
  </block>
  <block id="Block_charger_3" type="single-vehicle">
    <member station="CH3"/>
    <member from="B10" to="CH3"/>
    <member from="CH3" to="B10"/>
  </block>
</layout>
