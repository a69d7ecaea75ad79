<?xml version="1.0" encoding="UTF-8"?>
<!-- Lane 0 is the rightmost lane. Speeds in m/s: 33.33 = 120 km/h, 22.22 = 80 km/h. -->
<edges>
    <edge id="main_in"    from="start" to="m1"  numLanes="3" speed="33.33" width="3.5" priority="3"/>
    <edge id="merge"      from="m1"    to="m2"  numLanes="4" speed="33.33" width="3.5" priority="3"/>
    <edge id="main_mid"   from="m2"    to="d0"  numLanes="3" speed="33.33" width="3.5" priority="3"/>
    <edge id="diverge"    from="d0"    to="d1"  numLanes="4" speed="33.33" width="3.5" priority="3"/>
    <edge id="main_out"   from="d1"    to="end" numLanes="3" speed="33.33" width="3.5" priority="3"/>
    <edge id="onramp"     from="ramp_in" to="m1" numLanes="1" speed="22.22" width="3.5" priority="1"
          shape="450.0,-160.0 700.0,-60.0 880.0,-14.0 1000.0,-12.25"/>
    <edge id="offramp"    from="d1" to="ramp_out" numLanes="1" speed="22.22" width="3.5" priority="1"
          shape="2450.0,-12.25 2570.0,-14.0 2800.0,-100.0 2950.0,-220.0"/>
</edges>
