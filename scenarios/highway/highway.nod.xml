<?xml version="1.0" encoding="UTF-8"?>
<!-- Highway, west to east: on-ramp merge at m1 (acceleration lane to m2), off-ramp diverge at d1. -->
<nodes>
    <node id="start"    x="0.0"    y="0.0"/>
    <node id="m1"       x="1000.0" y="0.0"/>
    <node id="m2"       x="1250.0" y="0.0"/>
    <node id="d0"       x="2200.0" y="0.0"/>
    <node id="d1"       x="2450.0" y="0.0"/>
    <node id="end"      x="4600.0" y="0.0"/>
    <node id="ramp_in"  x="450.0"  y="-160.0"/>
    <node id="ramp_out" x="2950.0" y="-220.0"/>
</nodes>
