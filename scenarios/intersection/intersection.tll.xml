<?xml version="1.0" encoding="UTF-8"?>
<!-- Signal plan of "centre". Link order: north, east, south, west approach; per approach
     right, straight (lane 0), straight (lane 1), left. Left turns are permissive (g). -->
<tlLogics>
    <tlLogic id="centre" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="4"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="31" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="4"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <connection from="north_in" to="west_out" fromLane="0" toLane="0" tl="centre" linkIndex="0"/>
    <connection from="north_in" to="south_out" fromLane="0" toLane="0" tl="centre" linkIndex="1"/>
    <connection from="north_in" to="south_out" fromLane="1" toLane="1" tl="centre" linkIndex="2"/>
    <connection from="north_in" to="east_out" fromLane="1" toLane="1" tl="centre" linkIndex="3"/>
    <connection from="east_in" to="north_out" fromLane="0" toLane="0" tl="centre" linkIndex="4"/>
    <connection from="east_in" to="west_out" fromLane="0" toLane="0" tl="centre" linkIndex="5"/>
    <connection from="east_in" to="west_out" fromLane="1" toLane="1" tl="centre" linkIndex="6"/>
    <connection from="east_in" to="south_out" fromLane="1" toLane="1" tl="centre" linkIndex="7"/>
    <connection from="south_in" to="east_out" fromLane="0" toLane="0" tl="centre" linkIndex="8"/>
    <connection from="south_in" to="north_out" fromLane="0" toLane="0" tl="centre" linkIndex="9"/>
    <connection from="south_in" to="north_out" fromLane="1" toLane="1" tl="centre" linkIndex="10"/>
    <connection from="south_in" to="west_out" fromLane="1" toLane="1" tl="centre" linkIndex="11"/>
    <connection from="west_in" to="south_out" fromLane="0" toLane="0" tl="centre" linkIndex="12"/>
    <connection from="west_in" to="east_out" fromLane="0" toLane="0" tl="centre" linkIndex="13"/>
    <connection from="west_in" to="east_out" fromLane="1" toLane="1" tl="centre" linkIndex="14"/>
    <connection from="west_in" to="north_out" fromLane="1" toLane="1" tl="centre" linkIndex="15"/>
</tlLogics>
