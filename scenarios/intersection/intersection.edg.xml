<?xml version="1.0" encoding="UTF-8"?>
<!-- Two lanes each way; 13.89 m/s = 50 km/h. -->
<edges>
    <edge id="north_in"  from="north"  to="centre" numLanes="2" speed="13.89" width="3.5"/>
    <edge id="north_out" from="centre" to="north"  numLanes="2" speed="13.89" width="3.5"/>
    <edge id="east_in"   from="east"   to="centre" numLanes="2" speed="13.89" width="3.5"/>
    <edge id="east_out"  from="centre" to="east"   numLanes="2" speed="13.89" width="3.5"/>
    <edge id="south_in"  from="south"  to="centre" numLanes="2" speed="13.89" width="3.5"/>
    <edge id="south_out" from="centre" to="south"  numLanes="2" speed="13.89" width="3.5"/>
    <edge id="west_in"   from="west"   to="centre" numLanes="2" speed="13.89" width="3.5"/>
    <edge id="west_out"  from="centre" to="west"   numLanes="2" speed="13.89" width="3.5"/>
</edges>
