<?xml version='1.0' encoding='UTF-8'?>
<!--tools/charger_study.py: the warehouse, k1-k12 also charge stations (after c1-c5)-->
<layout name="warehouse-chargers" version="1">
  <station id="r0a0" x="0" y="0"/>
  <station id="r0a1" x="8" y="0"/>
  <station id="r0a2" x="16" y="0"/>
  <station id="r0a3" x="24" y="0"/>
  <station id="r0a4" x="32" y="0"/>
  <station id="r0a5" x="40" y="0"/>
  <station id="r0a6" x="48" y="0"/>
  <station id="r0a7" x="56" y="0"/>
  <station id="r0a8" x="64" y="0"/>
  <station id="r0a9" x="72" y="0"/>
  <station id="r0a10" x="80" y="0"/>
  <station id="p7" x="0" y="6" type="pick"/>
  <station id="d7" x="8" y="6" type="drop"/>
  <station id="p8" x="8" y="-6" type="pick"/>
  <station id="d8" x="16" y="-6" type="drop"/>
  <station id="p9" x="16" y="6" type="pick"/>
  <station id="d9" x="24" y="6" type="drop"/>
  <station id="p10" x="24" y="-6" type="pick"/>
  <station id="d10" x="32" y="-6" type="drop"/>
  <station id="p11" x="32" y="6" type="pick"/>
  <station id="d11" x="40" y="6" type="drop"/>
  <station id="p12" x="40" y="-6" type="pick"/>
  <station id="d12" x="48" y="-6" type="drop"/>
  <station id="p13" x="48" y="6" type="pick"/>
  <station id="d13" x="56" y="6" type="drop"/>
  <station id="p14" x="56" y="-6" type="pick"/>
  <station id="d14" x="64" y="-6" type="drop"/>
  <station id="p15" x="64" y="6" type="pick"/>
  <station id="d15" x="72" y="6" type="drop"/>
  <station id="p16" x="72" y="-6" type="pick"/>
  <station id="d16" x="80" y="-6" type="drop"/>
  <station id="r1a0" x="0" y="20"/>
  <station id="r1a1" x="8" y="20"/>
  <station id="r1a2" x="16" y="20"/>
  <station id="r1a3" x="24" y="20"/>
  <station id="r1a4" x="32" y="20"/>
  <station id="r1a5" x="40" y="20"/>
  <station id="r1a6" x="48" y="20"/>
  <station id="r1a7" x="56" y="20"/>
  <station id="r1a8" x="64" y="20"/>
  <station id="r1a9" x="72" y="20"/>
  <station id="r1a10" x="80" y="20"/>
  <station id="p17" x="0" y="26" type="pick"/>
  <station id="d17" x="8" y="26" type="drop"/>
  <station id="p18" x="8" y="14" type="pick"/>
  <station id="d18" x="16" y="14" type="drop"/>
  <station id="p19" x="16" y="26" type="pick"/>
  <station id="d19" x="24" y="26" type="drop"/>
  <station id="p20" x="24" y="14" type="pick"/>
  <station id="d20" x="32" y="14" type="drop"/>
  <station id="p21" x="32" y="26" type="pick"/>
  <station id="d21" x="40" y="26" type="drop"/>
  <station id="p22" x="40" y="14" type="pick"/>
  <station id="d22" x="48" y="14" type="drop"/>
  <station id="p23" x="48" y="26" type="pick"/>
  <station id="d23" x="56" y="26" type="drop"/>
  <station id="p24" x="56" y="14" type="pick"/>
  <station id="d24" x="64" y="14" type="drop"/>
  <station id="p25" x="64" y="26" type="pick"/>
  <station id="d25" x="72" y="26" type="drop"/>
  <station id="p26" x="72" y="14" type="pick"/>
  <station id="d26" x="80" y="14" type="drop"/>
  <station id="r2a0" x="0" y="40"/>
  <station id="r2a1" x="8" y="40"/>
  <station id="r2a2" x="16" y="40"/>
  <station id="r2a3" x="24" y="40"/>
  <station id="r2a4" x="32" y="40"/>
  <station id="r2a5" x="40" y="40"/>
  <station id="r2a6" x="48" y="40"/>
  <station id="r2a7" x="56" y="40"/>
  <station id="r2a8" x="64" y="40"/>
  <station id="r2a9" x="72" y="40"/>
  <station id="r2a10" x="80" y="40"/>
  <station id="p27" x="0" y="46" type="pick"/>
  <station id="d27" x="8" y="46" type="drop"/>
  <station id="p28" x="8" y="34" type="pick"/>
  <station id="d28" x="16" y="34" type="drop"/>
  <station id="p29" x="16" y="46" type="pick"/>
  <station id="d29" x="24" y="46" type="drop"/>
  <station id="p30" x="24" y="34" type="pick"/>
  <station id="d30" x="32" y="34" type="drop"/>
  <station id="p31" x="32" y="46" type="pick"/>
  <station id="d31" x="40" y="46" type="drop"/>
  <station id="p32" x="40" y="34" type="pick"/>
  <station id="d32" x="48" y="34" type="drop"/>
  <station id="p33" x="48" y="46" type="pick"/>
  <station id="d33" x="56" y="46" type="drop"/>
  <station id="p34" x="56" y="34" type="pick"/>
  <station id="d34" x="64" y="34" type="drop"/>
  <station id="p35" x="64" y="46" type="pick"/>
  <station id="d35" x="72" y="46" type="drop"/>
  <station id="p36" x="72" y="34" type="pick"/>
  <station id="d36" x="80" y="34" type="drop"/>
  <station id="r3a0" x="0" y="60"/>
  <station id="r3a1" x="8" y="60"/>
  <station id="r3a2" x="16" y="60"/>
  <station id="r3a3" x="24" y="60"/>
  <station id="r3a4" x="32" y="60"/>
  <station id="r3a5" x="40" y="60"/>
  <station id="r3a6" x="48" y="60"/>
  <station id="r3a7" x="56" y="60"/>
  <station id="r3a8" x="64" y="60"/>
  <station id="r3a9" x="72" y="60"/>
  <station id="r3a10" x="80" y="60"/>
  <station id="p37" x="0" y="66" type="pick"/>
  <station id="d37" x="8" y="66" type="drop"/>
  <station id="p38" x="8" y="54" type="pick"/>
  <station id="d38" x="16" y="54" type="drop"/>
  <station id="p39" x="16" y="66" type="pick"/>
  <station id="d39" x="24" y="66" type="drop"/>
  <station id="p40" x="24" y="54" type="pick"/>
  <station id="d40" x="32" y="54" type="drop"/>
  <station id="p41" x="32" y="66" type="pick"/>
  <station id="d41" x="40" y="66" type="drop"/>
  <station id="p42" x="40" y="54" type="pick"/>
  <station id="d42" x="48" y="54" type="drop"/>
  <station id="p43" x="48" y="66" type="pick"/>
  <station id="d43" x="56" y="66" type="drop"/>
  <station id="p44" x="56" y="54" type="pick"/>
  <station id="d44" x="64" y="54" type="drop"/>
  <station id="p45" x="64" y="66" type="pick"/>
  <station id="d45" x="72" y="66" type="drop"/>
  <station id="p46" x="72" y="54" type="pick"/>
  <station id="d46" x="80" y="54" type="drop"/>
  <station id="r4a0" x="0" y="80"/>
  <station id="r4a1" x="8" y="80"/>
  <station id="r4a2" x="16" y="80"/>
  <station id="r4a3" x="24" y="80"/>
  <station id="r4a4" x="32" y="80"/>
  <station id="r4a5" x="40" y="80"/>
  <station id="r4a6" x="48" y="80"/>
  <station id="r4a7" x="56" y="80"/>
  <station id="r4a8" x="64" y="80"/>
  <station id="r4a9" x="72" y="80"/>
  <station id="r4a10" x="80" y="80"/>
  <station id="p47" x="0" y="86" type="pick"/>
  <station id="d47" x="8" y="86" type="drop"/>
  <station id="p48" x="8" y="74" type="pick"/>
  <station id="d48" x="16" y="74" type="drop"/>
  <station id="p49" x="16" y="86" type="pick"/>
  <station id="d49" x="24" y="86" type="drop"/>
  <station id="p50" x="24" y="74" type="pick"/>
  <station id="d50" x="32" y="74" type="drop"/>
  <station id="p51" x="32" y="86" type="pick"/>
  <station id="d51" x="40" y="86" type="drop"/>
  <station id="p52" x="40" y="74" type="pick"/>
  <station id="d52" x="48" y="74" type="drop"/>
  <station id="p53" x="48" y="86" type="pick"/>
  <station id="d53" x="56" y="86" type="drop"/>
  <station id="p54" x="56" y="74" type="pick"/>
  <station id="d54" x="64" y="74" type="drop"/>
  <station id="p55" x="64" y="86" type="pick"/>
  <station id="d55" x="72" y="86" type="drop"/>
  <station id="p56" x="72" y="74" type="pick"/>
  <station id="d56" x="80" y="74" type="drop"/>
  <station id="w0" x="-8" y="0"/>
  <station id="w1" x="-8" y="20"/>
  <station id="w2" x="-8" y="40"/>
  <station id="w3" x="-8" y="60"/>
  <station id="w4" x="-8" y="80"/>
  <station id="e0" x="88" y="0"/>
  <station id="e1" x="88" y="20"/>
  <station id="e2" x="88" y="40"/>
  <station id="e3" x="88" y="60"/>
  <station id="e4" x="88" y="80"/>
  <station id="t0" x="88" y="96"/>
  <station id="t1" x="80" y="96"/>
  <station id="t2" x="72" y="96"/>
  <station id="t3" x="64" y="96"/>
  <station id="t4" x="56" y="96"/>
  <station id="t5" x="48" y="96"/>
  <station id="t6" x="40" y="96"/>
  <station id="t7" x="32" y="96"/>
  <station id="t8" x="24" y="96"/>
  <station id="t9" x="16" y="96"/>
  <station id="t10" x="8" y="96"/>
  <station id="t11" x="0" y="96"/>
  <station id="t12" x="-8" y="96"/>
  <station id="b0" x="-8" y="-16"/>
  <station id="b1" x="0" y="-16"/>
  <station id="b2" x="8" y="-16"/>
  <station id="b3" x="16" y="-16"/>
  <station id="b4" x="24" y="-16"/>
  <station id="b5" x="32" y="-16"/>
  <station id="b6" x="40" y="-16"/>
  <station id="b7" x="48" y="-16"/>
  <station id="b8" x="56" y="-16"/>
  <station id="b9" x="64" y="-16"/>
  <station id="b10" x="72" y="-16"/>
  <station id="b11" x="80" y="-16"/>
  <station id="b12" x="88" y="-16"/>
  <station id="v1" x="8" y="-32"/>
  <station id="v2" x="80" y="-32"/>
  <station id="s0" x="8" y="-48"/>
  <station id="s1" x="16" y="-48"/>
  <station id="s2" x="24" y="-48"/>
  <station id="s3" x="32" y="-48"/>
  <station id="s4" x="40" y="-48"/>
  <station id="s5" x="48" y="-48"/>
  <station id="s6" x="56" y="-48"/>
  <station id="s7" x="64" y="-48"/>
  <station id="s8" x="72" y="-48"/>
  <station id="s9" x="80" y="-48"/>
  <station id="p1" x="28" y="-54" type="pick"/>
  <station id="p2" x="36" y="-54" type="pick"/>
  <station id="p3" x="44" y="-54" type="pick"/>
  <station id="p4" x="52" y="-54" type="pick"/>
  <station id="p5" x="60" y="-54" type="pick"/>
  <station id="p6" x="68" y="-54" type="pick"/>
  <station id="c1" x="-16" y="0" type="park charge"/>
  <station id="c2" x="-16" y="20" type="park charge"/>
  <station id="c3" x="-16" y="40" type="park charge"/>
  <station id="c4" x="-16" y="60" type="park charge"/>
  <station id="c5" x="-16" y="80" type="park charge"/>
  <station id="k1" x="84" y="102" type="park charge"/>
  <station id="k2" x="76" y="102" type="park charge"/>
  <station id="k3" x="68" y="102" type="park charge"/>
  <station id="k4" x="60" y="102" type="park charge"/>
  <station id="k5" x="52" y="102" type="park charge"/>
  <station id="k6" x="44" y="102" type="park charge"/>
  <station id="k7" x="36" y="102" type="park charge"/>
  <station id="k8" x="28" y="102" type="park charge"/>
  <station id="k9" x="20" y="102" type="park charge"/>
  <station id="k10" x="12" y="102" type="park charge"/>
  <station id="k11" x="4" y="102" type="park charge"/>
  <station id="k12" x="-4" y="102" type="park charge"/>
  <segment from="r0a0" to="r0a1"/>
  <segment from="r0a1" to="r0a2"/>
  <segment from="r0a2" to="r0a3"/>
  <segment from="r0a3" to="r0a4"/>
  <segment from="r0a4" to="r0a5"/>
  <segment from="r0a5" to="r0a6"/>
  <segment from="r0a6" to="r0a7"/>
  <segment from="r0a7" to="r0a8"/>
  <segment from="r0a8" to="r0a9"/>
  <segment from="r0a9" to="r0a10"/>
  <segment from="r0a0" to="p7"/>
  <segment from="p7" to="d7"/>
  <segment from="d7" to="r0a1"/>
  <segment from="r0a1" to="p8"/>
  <segment from="p8" to="d8"/>
  <segment from="d8" to="r0a2"/>
  <segment from="r0a2" to="p9"/>
  <segment from="p9" to="d9"/>
  <segment from="d9" to="r0a3"/>
  <segment from="r0a3" to="p10"/>
  <segment from="p10" to="d10"/>
  <segment from="d10" to="r0a4"/>
  <segment from="r0a4" to="p11"/>
  <segment from="p11" to="d11"/>
  <segment from="d11" to="r0a5"/>
  <segment from="r0a5" to="p12"/>
  <segment from="p12" to="d12"/>
  <segment from="d12" to="r0a6"/>
  <segment from="r0a6" to="p13"/>
  <segment from="p13" to="d13"/>
  <segment from="d13" to="r0a7"/>
  <segment from="r0a7" to="p14"/>
  <segment from="p14" to="d14"/>
  <segment from="d14" to="r0a8"/>
  <segment from="r0a8" to="p15"/>
  <segment from="p15" to="d15"/>
  <segment from="d15" to="r0a9"/>
  <segment from="r0a9" to="p16"/>
  <segment from="p16" to="d16"/>
  <segment from="d16" to="r0a10"/>
  <segment from="r1a0" to="r1a1"/>
  <segment from="r1a1" to="r1a2"/>
  <segment from="r1a2" to="r1a3"/>
  <segment from="r1a3" to="r1a4"/>
  <segment from="r1a4" to="r1a5"/>
  <segment from="r1a5" to="r1a6"/>
  <segment from="r1a6" to="r1a7"/>
  <segment from="r1a7" to="r1a8"/>
  <segment from="r1a8" to="r1a9"/>
  <segment from="r1a9" to="r1a10"/>
  <segment from="r1a0" to="p17"/>
  <segment from="p17" to="d17"/>
  <segment from="d17" to="r1a1"/>
  <segment from="r1a1" to="p18"/>
  <segment from="p18" to="d18"/>
  <segment from="d18" to="r1a2"/>
  <segment from="r1a2" to="p19"/>
  <segment from="p19" to="d19"/>
  <segment from="d19" to="r1a3"/>
  <segment from="r1a3" to="p20"/>
  <segment from="p20" to="d20"/>
  <segment from="d20" to="r1a4"/>
  <segment from="r1a4" to="p21"/>
  <segment from="p21" to="d21"/>
  <segment from="d21" to="r1a5"/>
  <segment from="r1a5" to="p22"/>
  <segment from="p22" to="d22"/>
  <segment from="d22" to="r1a6"/>
  <segment from="r1a6" to="p23"/>
  <segment from="p23" to="d23"/>
  <segment from="d23" to="r1a7"/>
  <segment from="r1a7" to="p24"/>
  <segment from="p24" to="d24"/>
  <segment from="d24" to="r1a8"/>
  <segment from="r1a8" to="p25"/>
  <segment from="p25" to="d25"/>
  <segment from="d25" to="r1a9"/>
  <segment from="r1a9" to="p26"/>
  <segment from="p26" to="d26"/>
  <segment from="d26" to="r1a10"/>
  <segment from="r2a0" to="r2a1"/>
  <segment from="r2a1" to="r2a2"/>
  <segment from="r2a2" to="r2a3"/>
  <segment from="r2a3" to="r2a4"/>
  <segment from="r2a4" to="r2a5"/>
  <segment from="r2a5" to="r2a6"/>
  <segment from="r2a6" to="r2a7"/>
  <segment from="r2a7" to="r2a8"/>
  <segment from="r2a8" to="r2a9"/>
  <segment from="r2a9" to="r2a10"/>
  <segment from="r2a0" to="p27"/>
  <segment from="p27" to="d27"/>
  <segment from="d27" to="r2a1"/>
  <segment from="r2a1" to="p28"/>
  <segment from="p28" to="d28"/>
  <segment from="d28" to="r2a2"/>
  <segment from="r2a2" to="p29"/>
  <segment from="p29" to="d29"/>
  <segment from="d29" to="r2a3"/>
  <segment from="r2a3" to="p30"/>
  <segment from="p30" to="d30"/>
  <segment from="d30" to="r2a4"/>
  <segment from="r2a4" to="p31"/>
  <segment from="p31" to="d31"/>
  <segment from="d31" to="r2a5"/>
  <segment from="r2a5" to="p32"/>
  <segment from="p32" to="d32"/>
  <segment from="d32" to="r2a6"/>
  <segment from="r2a6" to="p33"/>
  <segment from="p33" to="d33"/>
  <segment from="d33" to="r2a7"/>
  <segment from="r2a7" to="p34"/>
  <segment from="p34" to="d34"/>
  <segment from="d34" to="r2a8"/>
  <segment from="r2a8" to="p35"/>
  <segment from="p35" to="d35"/>
  <segment from="d35" to="r2a9"/>
  <segment from="r2a9" to="p36"/>
  <segment from="p36" to="d36"/>
  <segment from="d36" to="r2a10"/>
  <segment from="r3a0" to="r3a1"/>
  <segment from="r3a1" to="r3a2"/>
  <segment from="r3a2" to="r3a3"/>
  <segment from="r3a3" to="r3a4"/>
  <segment from="r3a4" to="r3a5"/>
  <segment from="r3a5" to="r3a6"/>
  <segment from="r3a6" to="r3a7"/>
  <segment from="r3a7" to="r3a8"/>
  <segment from="r3a8" to="r3a9"/>
  <segment from="r3a9" to="r3a10"/>
  <segment from="r3a0" to="p37"/>
  <segment from="p37" to="d37"/>
  <segment from="d37" to="r3a1"/>
  <segment from="r3a1" to="p38"/>
  <segment from="p38" to="d38"/>
  <segment from="d38" to="r3a2"/>
  <segment from="r3a2" to="p39"/>
  <segment from="p39" to="d39"/>
  <segment from="d39" to="r3a3"/>
  <segment from="r3a3" to="p40"/>
  <segment from="p40" to="d40"/>
  <segment from="d40" to="r3a4"/>
  <segment from="r3a4" to="p41"/>
  <segment from="p41" to="d41"/>
  <segment from="d41" to="r3a5"/>
  <segment from="r3a5" to="p42"/>
  <segment from="p42" to="d42"/>
  <segment from="d42" to="r3a6"/>
  <segment from="r3a6" to="p43"/>
  <segment from="p43" to="d43"/>
  <segment from="d43" to="r3a7"/>
  <segment from="r3a7" to="p44"/>
  <segment from="p44" to="d44"/>
  <segment from="d44" to="r3a8"/>
  <segment from="r3a8" to="p45"/>
  <segment from="p45" to="d45"/>
  <segment from="d45" to="r3a9"/>
  <segment from="r3a9" to="p46"/>
  <segment from="p46" to="d46"/>
  <segment from="d46" to="r3a10"/>
  <segment from="r4a0" to="r4a1"/>
  <segment from="r4a1" to="r4a2"/>
  <segment from="r4a2" to="r4a3"/>
  <segment from="r4a3" to="r4a4"/>
  <segment from="r4a4" to="r4a5"/>
  <segment from="r4a5" to="r4a6"/>
  <segment from="r4a6" to="r4a7"/>
  <segment from="r4a7" to="r4a8"/>
  <segment from="r4a8" to="r4a9"/>
  <segment from="r4a9" to="r4a10"/>
  <segment from="r4a0" to="p47"/>
  <segment from="p47" to="d47"/>
  <segment from="d47" to="r4a1"/>
  <segment from="r4a1" to="p48"/>
  <segment from="p48" to="d48"/>
  <segment from="d48" to="r4a2"/>
  <segment from="r4a2" to="p49"/>
  <segment from="p49" to="d49"/>
  <segment from="d49" to="r4a3"/>
  <segment from="r4a3" to="p50"/>
  <segment from="p50" to="d50"/>
  <segment from="d50" to="r4a4"/>
  <segment from="r4a4" to="p51"/>
  <segment from="p51" to="d51"/>
  <segment from="d51" to="r4a5"/>
  <segment from="r4a5" to="p52"/>
  <segment from="p52" to="d52"/>
  <segment from="d52" to="r4a6"/>
  <segment from="r4a6" to="p53"/>
  <segment from="p53" to="d53"/>
  <segment from="d53" to="r4a7"/>
  <segment from="r4a7" to="p54"/>
  <segment from="p54" to="d54"/>
  <segment from="d54" to="r4a8"/>
  <segment from="r4a8" to="p55"/>
  <segment from="p55" to="d55"/>
  <segment from="d55" to="r4a9"/>
  <segment from="r4a9" to="p56"/>
  <segment from="p56" to="d56"/>
  <segment from="d56" to="r4a10"/>
  <segment from="w0" to="r0a0"/>
  <segment from="r0a10" to="e0"/>
  <segment from="w1" to="r1a0"/>
  <segment from="r1a10" to="e1"/>
  <segment from="w2" to="r2a0"/>
  <segment from="r2a10" to="e2"/>
  <segment from="w3" to="r3a0"/>
  <segment from="r3a10" to="e3"/>
  <segment from="w4" to="r4a0"/>
  <segment from="r4a10" to="e4"/>
  <segment from="e0" to="e1"/>
  <segment from="e1" to="e2"/>
  <segment from="e2" to="e3"/>
  <segment from="e3" to="e4"/>
  <segment from="w4" to="w3"/>
  <segment from="w3" to="w2"/>
  <segment from="w2" to="w1"/>
  <segment from="w1" to="w0"/>
  <segment from="e4" to="t0"/>
  <segment from="t0" to="t1"/>
  <segment from="t1" to="t2"/>
  <segment from="t2" to="t3"/>
  <segment from="t3" to="t4"/>
  <segment from="t4" to="t5"/>
  <segment from="t5" to="t6"/>
  <segment from="t6" to="t7"/>
  <segment from="t7" to="t8"/>
  <segment from="t8" to="t9"/>
  <segment from="t9" to="t10"/>
  <segment from="t10" to="t11"/>
  <segment from="t11" to="t12"/>
  <segment from="t12" to="w4"/>
  <segment from="t0" to="k1"/>
  <segment from="k1" to="t1"/>
  <segment from="t1" to="k2"/>
  <segment from="k2" to="t2"/>
  <segment from="t2" to="k3"/>
  <segment from="k3" to="t3"/>
  <segment from="t3" to="k4"/>
  <segment from="k4" to="t4"/>
  <segment from="t4" to="k5"/>
  <segment from="k5" to="t5"/>
  <segment from="t5" to="k6"/>
  <segment from="k6" to="t6"/>
  <segment from="t6" to="k7"/>
  <segment from="k7" to="t7"/>
  <segment from="t7" to="k8"/>
  <segment from="k8" to="t8"/>
  <segment from="t8" to="k9"/>
  <segment from="k9" to="t9"/>
  <segment from="t9" to="k10"/>
  <segment from="k10" to="t10"/>
  <segment from="t10" to="k11"/>
  <segment from="k11" to="t11"/>
  <segment from="t11" to="k12"/>
  <segment from="k12" to="t12"/>
  <segment from="w0" to="b0"/>
  <segment from="b0" to="b1"/>
  <segment from="b1" to="b2"/>
  <segment from="b2" to="b3"/>
  <segment from="b3" to="b4"/>
  <segment from="b4" to="b5"/>
  <segment from="b5" to="b6"/>
  <segment from="b6" to="b7"/>
  <segment from="b7" to="b8"/>
  <segment from="b8" to="b9"/>
  <segment from="b9" to="b10"/>
  <segment from="b10" to="b11"/>
  <segment from="b11" to="b12"/>
  <segment from="b12" to="e0"/>
  <segment from="b2" to="v1"/>
  <segment from="v1" to="s0"/>
  <segment from="s0" to="s1"/>
  <segment from="s1" to="s2"/>
  <segment from="s2" to="s3"/>
  <segment from="s3" to="s4"/>
  <segment from="s4" to="s5"/>
  <segment from="s5" to="s6"/>
  <segment from="s6" to="s7"/>
  <segment from="s7" to="s8"/>
  <segment from="s8" to="s9"/>
  <segment from="s9" to="v2"/>
  <segment from="v2" to="b11"/>
  <segment from="s2" to="p1"/>
  <segment from="p1" to="s3"/>
  <segment from="s3" to="p2"/>
  <segment from="p2" to="s4"/>
  <segment from="s4" to="p3"/>
  <segment from="p3" to="s5"/>
  <segment from="s5" to="p4"/>
  <segment from="p4" to="s6"/>
  <segment from="s6" to="p5"/>
  <segment from="p5" to="s7"/>
  <segment from="s7" to="p6"/>
  <segment from="p6" to="s8"/>
  <segment from="w0" to="c1" bidirectional="true"/>
  <segment from="w1" to="c2" bidirectional="true"/>
  <segment from="w2" to="c3" bidirectional="true"/>
  <segment from="w3" to="c4" bidirectional="true"/>
  <segment from="w4" to="c5" bidirectional="true"/>
</layout>
