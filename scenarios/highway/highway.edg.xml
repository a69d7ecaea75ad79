<?xml version="1.0" encoding="UTF-8"?>
<!-- Lane 0 is the rightmost lane. Speeds in m/s: 33.33 = 120 km/h, 22.22 = 80 km/h. -->
<edges>
    <edge id="main_in"    from="start" to="m1"  numLanes="3" speed="33.33" width="3.5" priority="3"/>
    <edge id="merge"      from="m1"    to="m2"  numLanes="4" speed="33.33" width="3.5" priority="3"/>
    <edge id="main_mid"   from="m2"    to="d0"  numLanes="3" speed="33.33" width="3.5" priority="3"/>
    <edge id="diverge"    from="d0"    to="d1"  numLanes="4" speed="33.33" width="3.5" priority="3"/>
    <edge id="main_out"   from="d1"    to="end" numLanes="3" speed="33.33" width="3.5" priority="3"/>
    <edge id="onramp"     from="ramp_in" to="m1" numLanes="1" speed="22.22" width="3.5" priority="1"
          shape="450.00,-160.00 485.40,-145.88 520.99,-131.72 556.77,-117.66 592.73,-103.87 628.87,-90.48 665.20,-77.65 701.70,-65.53 738.38,-54.27 775.24,-44.03 812.27,-34.95 849.47,-27.18 886.85,-20.87 924.40,-16.18 962.12,-13.26 1000.00,-12.25"/>
    <edge id="offramp"    from="d1" to="ramp_out" numLanes="1" speed="22.22" width="3.5" priority="1"
          shape="2450.00,-12.25 2486.06,-13.50 2522.01,-17.17 2557.79,-23.11 2593.33,-31.19 2628.56,-41.24 2663.42,-53.15 2697.86,-66.76 2731.79,-81.94 2765.16,-98.53 2797.91,-116.41 2829.97,-135.42 2861.27,-155.43 2891.75,-176.29 2921.35,-197.86 2950.00,-220.00"/>
</edges>
