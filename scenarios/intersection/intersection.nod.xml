<?xml version="1.0" encoding="UTF-8"?>
<!-- A signalized four-way junction "centre" with 400 m approaches. -->
<nodes>
    <node id="centre" x="0.0"    y="0.0"    type="traffic_light" tl="centre"/>
    <node id="north"  x="0.0"    y="400.0"/>
    <node id="east"   x="400.0"  y="0.0"/>
    <node id="south"  x="0.0"    y="-400.0"/>
    <node id="west"   x="-400.0" y="0.0"/>
</nodes>
