<?xml version="1.0" encoding="UTF-8"?>
<!-- A 3 x 3 grid town, 200 m blocks: signals along the avenue (row 1), priority
     junctions where the north-south avenue (column 1) meets the side streets and at j20, right before left
     at j00 and j22, an all-way stop at j02. Twelve entries at the edge of town. -->
<nodes>
    <node id="j00" x="0.0" y="400.0" type="right_before_left"/>
    <node id="j01" x="200.0" y="400.0" type="priority"/>
    <node id="j02" x="400.0" y="400.0" type="allway_stop"/>
    <node id="j10" x="0.0" y="200.0" type="traffic_light"/>
    <node id="j11" x="200.0" y="200.0" type="traffic_light"/>
    <node id="j12" x="400.0" y="200.0" type="traffic_light"/>
    <node id="j20" x="0.0" y="0.0" type="priority"/>
    <node id="j21" x="200.0" y="0.0" type="priority"/>
    <node id="j22" x="400.0" y="0.0" type="right_before_left"/>
    <node id="n0" x="0.0" y="550.0"/>
    <node id="s0" x="0.0" y="-150.0"/>
    <node id="n1" x="200.0" y="550.0"/>
    <node id="s1" x="200.0" y="-150.0"/>
    <node id="n2" x="400.0" y="550.0"/>
    <node id="s2" x="400.0" y="-150.0"/>
    <node id="w0" x="-150.0" y="400.0"/>
    <node id="e0" x="550.0" y="400.0"/>
    <node id="w1" x="-150.0" y="200.0"/>
    <node id="e1" x="550.0" y="200.0"/>
    <node id="w2" x="-150.0" y="0.0"/>
    <node id="e2" x="550.0" y="0.0"/>
</nodes>
