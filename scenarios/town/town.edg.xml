<?xml version="1.0" encoding="UTF-8"?>
<!-- The avenues (row 1 east-west, column 1 north-south): two lanes each way at 50 km/h, three
     lanes from j10 into the centre; side streets one lane each way at 40 km/h. -->
<edges>
    <edge id="j00_j01" from="j00" to="j01" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j01_j00" from="j01" to="j00" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j01_j02" from="j01" to="j02" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j02_j01" from="j02" to="j01" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j10_j11" from="j10" to="j11" numLanes="3" speed="13.89" priority="3" width="3.2"/>
    <edge id="j11_j10" from="j11" to="j10" numLanes="2" speed="13.89" priority="3" width="3.2"/>
    <edge id="j11_j12" from="j11" to="j12" numLanes="2" speed="13.89" priority="3" width="3.2"/>
    <edge id="j12_j11" from="j12" to="j11" numLanes="2" speed="13.89" priority="3" width="3.2"/>
    <edge id="j20_j21" from="j20" to="j21" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j21_j20" from="j21" to="j20" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j21_j22" from="j21" to="j22" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j22_j21" from="j22" to="j21" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j00_j10" from="j00" to="j10" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j10_j00" from="j10" to="j00" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j10_j20" from="j10" to="j20" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j20_j10" from="j20" to="j10" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j01_j11" from="j01" to="j11" numLanes="2" speed="13.89" priority="3" width="3.2"/>
    <edge id="j11_j01" from="j11" to="j01" numLanes="2" speed="13.89" priority="3" width="3.2"/>
    <edge id="j11_j21" from="j11" to="j21" numLanes="2" speed="13.89" priority="3" width="3.2"/>
    <edge id="j21_j11" from="j21" to="j11" numLanes="2" speed="13.89" priority="3" width="3.2"/>
    <edge id="j02_j12" from="j02" to="j12" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j12_j02" from="j12" to="j02" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j12_j22" from="j12" to="j22" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j22_j12" from="j22" to="j12" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="n0_j00" from="n0" to="j00" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j00_n0" from="j00" to="n0" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="s0_j20" from="s0" to="j20" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j20_s0" from="j20" to="s0" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="n1_j01" from="n1" to="j01" numLanes="2" speed="13.89" priority="3" width="3.2"/>
    <edge id="j01_n1" from="j01" to="n1" numLanes="2" speed="13.89" priority="3" width="3.2"/>
    <edge id="s1_j21" from="s1" to="j21" numLanes="2" speed="13.89" priority="3" width="3.2"/>
    <edge id="j21_s1" from="j21" to="s1" numLanes="2" speed="13.89" priority="3" width="3.2"/>
    <edge id="n2_j02" from="n2" to="j02" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j02_n2" from="j02" to="n2" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="s2_j22" from="s2" to="j22" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j22_s2" from="j22" to="s2" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="w0_j00" from="w0" to="j00" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j00_w0" from="j00" to="w0" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="e0_j02" from="e0" to="j02" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j02_e0" from="j02" to="e0" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="w1_j10" from="w1" to="j10" numLanes="2" speed="13.89" priority="3" width="3.2"/>
    <edge id="j10_w1" from="j10" to="w1" numLanes="2" speed="13.89" priority="3" width="3.2"/>
    <edge id="e1_j12" from="e1" to="j12" numLanes="2" speed="13.89" priority="3" width="3.2"/>
    <edge id="j12_e1" from="j12" to="e1" numLanes="2" speed="13.89" priority="3" width="3.2"/>
    <edge id="w2_j20" from="w2" to="j20" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j20_w2" from="j20" to="w2" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="e2_j22" from="e2" to="j22" numLanes="1" speed="11.11" priority="1" width="3.2"/>
    <edge id="j22_e2" from="j22" to="e2" numLanes="1" speed="11.11" priority="1" width="3.2"/>
</edges>
