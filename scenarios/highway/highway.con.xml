<?xml version="1.0" encoding="UTF-8"?>
<!-- Merge: the on-ramp becomes lane 0 of "merge", which ends at m2 (mandatory merge).
     Diverge: lane 0 of "diverge" is the deceleration lane and leads only to the off-ramp. -->
<connections>
    <connection from="main_in"  to="merge"    fromLane="0" toLane="1"/>
    <connection from="main_in"  to="merge"    fromLane="1" toLane="2"/>
    <connection from="main_in"  to="merge"    fromLane="2" toLane="3"/>
    <connection from="onramp"   to="merge"    fromLane="0" toLane="0"/>
    <connection from="merge"    to="main_mid" fromLane="1" toLane="0"/>
    <connection from="merge"    to="main_mid" fromLane="2" toLane="1"/>
    <connection from="merge"    to="main_mid" fromLane="3" toLane="2"/>
    <connection from="main_mid" to="diverge"  fromLane="0" toLane="1"/>
    <connection from="main_mid" to="diverge"  fromLane="1" toLane="2"/>
    <connection from="main_mid" to="diverge"  fromLane="2" toLane="3"/>
    <connection from="diverge"  to="main_out" fromLane="1" toLane="0"/>
    <connection from="diverge"  to="main_out" fromLane="2" toLane="1"/>
    <connection from="diverge"  to="main_out" fromLane="3" toLane="2"/>
    <connection from="diverge"  to="offramp"  fromLane="0" toLane="0"/>
</connections>
