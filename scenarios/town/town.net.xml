<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T21:42:10.883119+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/scenarios/town/town.nod.xml"/>
        <edge-files value="/work/main/scenarios/town/town.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/scenarios/town/town.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-150.00,-150.00,550.00,550.00" origBoundary="-150.00,-150.00,550.00,550.00" projParameter="!"/>

    <edge id=":j00_0" function="internal">
        <lane id=":j00_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-1.60,407.20 -1.95,404.75 -3.00,403.00 -4.75,401.95 -7.20,401.60"/>
    </edge>
    <edge id=":j00_1" function="internal">
        <lane id=":j00_1_0" index="0" speed="11.11" length="14.40" width="3.20" shape="-1.60,407.20 -1.60,392.80"/>
    </edge>
    <edge id=":j00_2" function="internal">
        <lane id=":j00_2_0" index="0" speed="8.00" length="14.19" width="3.20" shape="-1.60,407.20 -1.05,403.35 0.60,400.60 3.35,398.95 7.20,398.40"/>
    </edge>
    <edge id=":j00_3" function="internal">
        <lane id=":j00_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="7.20,401.60 4.75,401.95 3.00,403.00 1.95,404.75 1.60,407.20"/>
    </edge>
    <edge id=":j00_4" function="internal">
        <lane id=":j00_4_0" index="0" speed="11.11" length="14.40" width="3.20" shape="7.20,401.60 -7.20,401.60"/>
    </edge>
    <edge id=":j00_5" function="internal">
        <lane id=":j00_5_0" index="0" speed="8.00" length="14.19" width="3.20" shape="7.20,401.60 3.35,401.05 0.60,399.40 -1.05,396.65 -1.60,392.80"/>
    </edge>
    <edge id=":j00_6" function="internal">
        <lane id=":j00_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1.60,392.80 1.95,395.25 3.00,397.00 4.75,398.05 7.20,398.40"/>
    </edge>
    <edge id=":j00_7" function="internal">
        <lane id=":j00_7_0" index="0" speed="11.11" length="14.40" width="3.20" shape="1.60,392.80 1.60,407.20"/>
    </edge>
    <edge id=":j00_8" function="internal">
        <lane id=":j00_8_0" index="0" speed="8.00" length="14.19" width="3.20" shape="1.60,392.80 1.05,396.65 -0.60,399.40 -3.35,401.05 -7.20,401.60"/>
    </edge>
    <edge id=":j00_9" function="internal">
        <lane id=":j00_9_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-7.20,398.40 -4.75,398.05 -3.00,397.00 -1.95,395.25 -1.60,392.80"/>
    </edge>
    <edge id=":j00_10" function="internal">
        <lane id=":j00_10_0" index="0" speed="11.11" length="14.40" width="3.20" shape="-7.20,398.40 7.20,398.40"/>
    </edge>
    <edge id=":j00_11" function="internal">
        <lane id=":j00_11_0" index="0" speed="8.00" length="14.19" width="3.20" shape="-7.20,398.40 -3.35,398.95 -0.60,400.60 1.05,403.35 1.60,407.20"/>
    </edge>
    <edge id=":j01_0" function="internal">
        <lane id=":j01_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,407.20 194.85,404.75 193.80,403.00 192.05,401.95 189.60,401.60"/>
    </edge>
    <edge id=":j01_1" function="internal">
        <lane id=":j01_1_0" index="0" speed="13.89" length="14.40" width="3.20" shape="195.20,407.20 195.20,392.80"/>
        <lane id=":j01_1_1" index="1" speed="13.89" length="14.40" width="3.20" shape="198.40,407.20 198.40,392.80"/>
    </edge>
    <edge id=":j01_3" function="internal">
        <lane id=":j01_3_0" index="0" speed="8.67" length="3.71" width="3.20" shape="198.40,407.20 199.11,403.56"/>
    </edge>
    <edge id=":j01_14" function="internal">
        <lane id=":j01_14_0" index="0" speed="8.67" length="13.14" width="3.20" shape="199.11,403.56 199.15,403.35 201.40,400.60 205.15,398.95 210.40,398.40"/>
    </edge>
    <edge id=":j01_4" function="internal">
        <lane id=":j01_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,401.60 207.95,401.95 206.20,403.00 205.15,404.75 204.80,407.20"/>
    </edge>
    <edge id=":j01_5" function="internal">
        <lane id=":j01_5_0" index="0" speed="11.11" length="20.80" width="3.20" shape="210.40,401.60 189.60,401.60"/>
    </edge>
    <edge id=":j01_6" function="internal">
        <lane id=":j01_6_0" index="0" speed="8.67" length="16.85" width="3.20" shape="210.40,401.60 205.15,401.05 201.40,399.40 199.15,396.65 198.40,392.80"/>
    </edge>
    <edge id=":j01_7" function="internal">
        <lane id=":j01_7_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,392.80 205.15,395.25 206.20,397.00 207.95,398.05 210.40,398.40"/>
    </edge>
    <edge id=":j01_8" function="internal">
        <lane id=":j01_8_0" index="0" speed="13.89" length="14.40" width="3.20" shape="204.80,392.80 204.80,407.20"/>
        <lane id=":j01_8_1" index="1" speed="13.89" length="14.40" width="3.20" shape="201.60,392.80 201.60,407.20"/>
    </edge>
    <edge id=":j01_10" function="internal">
        <lane id=":j01_10_0" index="0" speed="8.67" length="3.71" width="3.20" shape="201.60,392.80 200.89,396.44"/>
    </edge>
    <edge id=":j01_15" function="internal">
        <lane id=":j01_15_0" index="0" speed="8.67" length="13.14" width="3.20" shape="200.89,396.44 200.85,396.65 198.60,399.40 194.85,401.05 189.60,401.60"/>
    </edge>
    <edge id=":j01_11" function="internal">
        <lane id=":j01_11_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,398.40 192.05,398.05 193.80,397.00 194.85,395.25 195.20,392.80"/>
    </edge>
    <edge id=":j01_12" function="internal">
        <lane id=":j01_12_0" index="0" speed="11.11" length="20.80" width="3.20" shape="189.60,398.40 210.40,398.40"/>
    </edge>
    <edge id=":j01_13" function="internal">
        <lane id=":j01_13_0" index="0" speed="8.67" length="16.85" width="3.20" shape="189.60,398.40 194.85,398.95 198.60,400.60 200.85,403.35 201.60,407.20"/>
    </edge>
    <edge id=":j02_0" function="internal">
        <lane id=":j02_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="398.40,407.20 398.05,404.75 397.00,403.00 395.25,401.95 392.80,401.60"/>
    </edge>
    <edge id=":j02_1" function="internal">
        <lane id=":j02_1_0" index="0" speed="11.11" length="14.40" width="3.20" shape="398.40,407.20 398.40,392.80"/>
    </edge>
    <edge id=":j02_2" function="internal">
        <lane id=":j02_2_0" index="0" speed="8.00" length="14.19" width="3.20" shape="398.40,407.20 398.95,403.35 400.60,400.60 403.35,398.95 407.20,398.40"/>
    </edge>
    <edge id=":j02_3" function="internal">
        <lane id=":j02_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="407.20,401.60 404.75,401.95 403.00,403.00 401.95,404.75 401.60,407.20"/>
    </edge>
    <edge id=":j02_4" function="internal">
        <lane id=":j02_4_0" index="0" speed="11.11" length="14.40" width="3.20" shape="407.20,401.60 392.80,401.60"/>
    </edge>
    <edge id=":j02_5" function="internal">
        <lane id=":j02_5_0" index="0" speed="8.00" length="14.19" width="3.20" shape="407.20,401.60 403.35,401.05 400.60,399.40 398.95,396.65 398.40,392.80"/>
    </edge>
    <edge id=":j02_6" function="internal">
        <lane id=":j02_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="401.60,392.80 401.95,395.25 403.00,397.00 404.75,398.05 407.20,398.40"/>
    </edge>
    <edge id=":j02_7" function="internal">
        <lane id=":j02_7_0" index="0" speed="11.11" length="14.40" width="3.20" shape="401.60,392.80 401.60,407.20"/>
    </edge>
    <edge id=":j02_8" function="internal">
        <lane id=":j02_8_0" index="0" speed="8.00" length="14.19" width="3.20" shape="401.60,392.80 401.05,396.65 399.40,399.40 396.65,401.05 392.80,401.60"/>
    </edge>
    <edge id=":j02_9" function="internal">
        <lane id=":j02_9_0" index="0" speed="6.51" length="9.03" width="3.20" shape="392.80,398.40 395.25,398.05 397.00,397.00 398.05,395.25 398.40,392.80"/>
    </edge>
    <edge id=":j02_10" function="internal">
        <lane id=":j02_10_0" index="0" speed="11.11" length="14.40" width="3.20" shape="392.80,398.40 407.20,398.40"/>
    </edge>
    <edge id=":j02_11" function="internal">
        <lane id=":j02_11_0" index="0" speed="8.00" length="14.19" width="3.20" shape="392.80,398.40 396.65,398.95 399.40,400.60 401.05,403.35 401.60,407.20"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-1.60,210.40 -1.95,207.95 -3.00,206.20 -4.75,205.15 -7.20,204.80"/>
    </edge>
    <edge id=":j10_1" function="internal">
        <lane id=":j10_1_0" index="0" speed="11.11" length="24.00" width="3.20" shape="-1.60,210.40 -1.60,186.40"/>
    </edge>
    <edge id=":j10_2" function="internal">
        <lane id=":j10_2_0" index="0" speed="8.67" length="5.56" width="3.20" shape="-1.60,210.40 -1.05,205.15 -0.94,204.89"/>
    </edge>
    <edge id=":j10_15" function="internal">
        <lane id=":j10_15_0" index="0" speed="8.67" length="11.29" width="3.20" shape="-0.94,204.89 0.60,201.40 3.35,199.15 7.20,198.40"/>
    </edge>
    <edge id=":j10_3" function="internal">
        <lane id=":j10_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="7.20,204.80 4.75,205.15 3.00,206.20 1.95,207.95 1.60,210.40"/>
    </edge>
    <edge id=":j10_4" function="internal">
        <lane id=":j10_4_0" index="0" speed="13.89" length="14.40" width="3.20" shape="7.20,204.80 -7.20,204.80"/>
        <lane id=":j10_4_1" index="1" speed="13.89" length="14.40" width="3.20" shape="7.20,201.60 -7.20,201.60"/>
    </edge>
    <edge id=":j10_6" function="internal">
        <lane id=":j10_6_0" index="0" speed="9.32" length="3.03" width="3.20" shape="7.20,201.60 4.26,200.87"/>
    </edge>
    <edge id=":j10_16" function="internal">
        <lane id=":j10_16_0" index="0" speed="9.32" length="16.60" width="3.20" shape="4.26,200.87 3.35,200.65 0.60,197.80 -1.05,193.05 -1.60,186.40"/>
    </edge>
    <edge id=":j10_7" function="internal">
        <lane id=":j10_7_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1.60,186.40 1.95,188.85 3.00,190.60 4.75,191.65 7.20,192.00"/>
    </edge>
    <edge id=":j10_8" function="internal">
        <lane id=":j10_8_0" index="0" speed="11.11" length="24.00" width="3.20" shape="1.60,186.40 1.60,210.40"/>
    </edge>
    <edge id=":j10_9" function="internal">
        <lane id=":j10_9_0" index="0" speed="9.32" length="7.05" width="3.20" shape="1.60,186.40 1.05,193.05 0.92,193.41"/>
    </edge>
    <edge id=":j10_17" function="internal">
        <lane id=":j10_17_0" index="0" speed="9.32" length="12.57" width="3.20" shape="0.92,193.41 -0.60,197.80 -3.35,200.65 -7.20,201.60"/>
    </edge>
    <edge id=":j10_10" function="internal">
        <lane id=":j10_10_0" index="0" speed="7.33" length="11.73" width="3.20" shape="-7.20,195.20 -4.75,194.65 -3.00,193.00 -1.95,190.25 -1.60,186.40"/>
    </edge>
    <edge id=":j10_11" function="internal">
        <lane id=":j10_11_0" index="0" speed="13.89" length="14.71" width="3.20" shape="-7.20,195.20 -2.88,194.70 0.00,193.60 2.88,192.50 7.20,192.00"/>
        <lane id=":j10_11_1" index="1" speed="13.89" length="14.71" width="3.20" shape="-7.20,198.40 -2.88,197.90 0.00,196.80 2.88,195.70 7.20,195.20"/>
        <lane id=":j10_11_2" index="2" speed="13.89" length="14.71" width="3.20" shape="-7.20,198.40 7.20,198.40"/>
    </edge>
    <edge id=":j10_14" function="internal">
        <lane id=":j10_14_0" index="0" speed="8.67" length="3.71" width="3.20" shape="-7.20,198.40 -3.56,199.11"/>
    </edge>
    <edge id=":j10_18" function="internal">
        <lane id=":j10_18_0" index="0" speed="8.67" length="13.14" width="3.20" shape="-3.56,199.11 -3.35,199.15 -0.60,201.40 1.05,205.15 1.60,210.40"/>
    </edge>
    <edge id=":j11_0" function="internal">
        <lane id=":j11_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,210.40 194.85,207.95 193.80,206.20 192.05,205.15 189.60,204.80"/>
    </edge>
    <edge id=":j11_1" function="internal">
        <lane id=":j11_1_0" index="0" speed="13.89" length="24.00" width="3.20" shape="195.20,210.40 195.20,186.40"/>
        <lane id=":j11_1_1" index="1" speed="13.89" length="24.00" width="3.20" shape="198.40,210.40 198.40,186.40"/>
    </edge>
    <edge id=":j11_3" function="internal">
        <lane id=":j11_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,210.40 199.11,205.44"/>
    </edge>
    <edge id=":j11_16" function="internal">
        <lane id=":j11_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,205.44 199.15,205.15 201.40,201.40 205.15,199.15 210.40,198.40"/>
    </edge>
    <edge id=":j11_4" function="internal">
        <lane id=":j11_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,204.80 207.95,205.15 206.20,206.20 205.15,207.95 204.80,210.40"/>
    </edge>
    <edge id=":j11_5" function="internal">
        <lane id=":j11_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,204.80 189.60,204.80"/>
        <lane id=":j11_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,201.60 189.60,201.60"/>
    </edge>
    <edge id=":j11_7" function="internal">
        <lane id=":j11_7_0" index="0" speed="9.84" length="5.50" width="3.20" shape="210.40,201.60 205.15,200.65 205.02,200.55"/>
    </edge>
    <edge id=":j11_17" function="internal">
        <lane id=":j11_17_0" index="0" speed="9.84" length="16.49" width="3.20" shape="205.02,200.55 201.40,197.80 199.15,193.05 198.40,186.40"/>
    </edge>
    <edge id=":j11_8" function="internal">
        <lane id=":j11_8_0" index="0" speed="7.33" length="11.73" width="3.20" shape="204.80,186.40 205.15,190.25 206.20,193.00 207.95,194.65 210.40,195.20"/>
    </edge>
    <edge id=":j11_9" function="internal">
        <lane id=":j11_9_0" index="0" speed="13.89" length="24.00" width="3.20" shape="204.80,186.40 204.80,210.40"/>
        <lane id=":j11_9_1" index="1" speed="13.89" length="24.00" width="3.20" shape="201.60,186.40 201.60,210.40"/>
    </edge>
    <edge id=":j11_11" function="internal">
        <lane id=":j11_11_0" index="0" speed="9.84" length="6.30" width="3.20" shape="201.60,186.40 200.89,192.66"/>
    </edge>
    <edge id=":j11_18" function="internal">
        <lane id=":j11_18_0" index="0" speed="9.84" length="15.70" width="3.20" shape="200.89,192.66 200.85,193.05 198.60,197.80 194.85,200.65 189.60,201.60"/>
    </edge>
    <edge id=":j11_12" function="internal">
        <lane id=":j11_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,192.00 192.05,191.65 193.80,190.60 194.85,188.85 195.20,186.40"/>
    </edge>
    <edge id=":j11_13" function="internal">
        <lane id=":j11_13_0" index="0" speed="13.89" length="21.12" width="3.20" shape="189.60,192.00 195.88,192.50 200.20,193.60 204.41,194.70 210.40,195.20"/>
        <lane id=":j11_13_1" index="1" speed="13.89" length="21.12" width="3.20" shape="189.60,195.20 195.88,195.70 200.20,196.80 204.41,197.90 210.40,198.40"/>
    </edge>
    <edge id=":j11_15" function="internal">
        <lane id=":j11_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,198.40 194.56,199.11"/>
    </edge>
    <edge id=":j11_19" function="internal">
        <lane id=":j11_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,199.11 194.85,199.15 198.60,201.40 200.85,205.15 201.60,210.40"/>
    </edge>
    <edge id=":j12_0" function="internal">
        <lane id=":j12_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="398.40,210.40 398.05,207.95 397.00,206.20 395.25,205.15 392.80,204.80"/>
    </edge>
    <edge id=":j12_1" function="internal">
        <lane id=":j12_1_0" index="0" speed="11.11" length="20.80" width="3.20" shape="398.40,210.40 398.40,189.60"/>
    </edge>
    <edge id=":j12_2" function="internal">
        <lane id=":j12_2_0" index="0" speed="8.67" length="5.56" width="3.20" shape="398.40,210.40 398.95,205.15 399.06,204.89"/>
    </edge>
    <edge id=":j12_14" function="internal">
        <lane id=":j12_14_0" index="0" speed="8.67" length="11.29" width="3.20" shape="399.06,204.89 400.60,201.40 403.35,199.15 407.20,198.40"/>
    </edge>
    <edge id=":j12_3" function="internal">
        <lane id=":j12_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="407.20,204.80 404.75,205.15 403.00,206.20 401.95,207.95 401.60,210.40"/>
    </edge>
    <edge id=":j12_4" function="internal">
        <lane id=":j12_4_0" index="0" speed="13.89" length="14.40" width="3.20" shape="407.20,204.80 392.80,204.80"/>
        <lane id=":j12_4_1" index="1" speed="13.89" length="14.40" width="3.20" shape="407.20,201.60 392.80,201.60"/>
    </edge>
    <edge id=":j12_6" function="internal">
        <lane id=":j12_6_0" index="0" speed="8.67" length="3.71" width="3.20" shape="407.20,201.60 403.56,200.89"/>
    </edge>
    <edge id=":j12_15" function="internal">
        <lane id=":j12_15_0" index="0" speed="8.67" length="13.14" width="3.20" shape="403.56,200.89 403.35,200.85 400.60,198.60 398.95,194.85 398.40,189.60"/>
    </edge>
    <edge id=":j12_7" function="internal">
        <lane id=":j12_7_0" index="0" speed="6.51" length="9.03" width="3.20" shape="401.60,189.60 401.95,192.05 403.00,193.80 404.75,194.85 407.20,195.20"/>
    </edge>
    <edge id=":j12_8" function="internal">
        <lane id=":j12_8_0" index="0" speed="11.11" length="20.80" width="3.20" shape="401.60,189.60 401.60,210.40"/>
    </edge>
    <edge id=":j12_9" function="internal">
        <lane id=":j12_9_0" index="0" speed="8.67" length="5.56" width="3.20" shape="401.60,189.60 401.05,194.85 400.94,195.11"/>
    </edge>
    <edge id=":j12_16" function="internal">
        <lane id=":j12_16_0" index="0" speed="8.67" length="11.29" width="3.20" shape="400.94,195.11 399.40,198.60 396.65,200.85 392.80,201.60"/>
    </edge>
    <edge id=":j12_10" function="internal">
        <lane id=":j12_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="392.80,195.20 395.25,194.85 397.00,193.80 398.05,192.05 398.40,189.60"/>
    </edge>
    <edge id=":j12_11" function="internal">
        <lane id=":j12_11_0" index="0" speed="13.89" length="14.40" width="3.20" shape="392.80,195.20 407.20,195.20"/>
        <lane id=":j12_11_1" index="1" speed="13.89" length="14.40" width="3.20" shape="392.80,198.40 407.20,198.40"/>
    </edge>
    <edge id=":j12_13" function="internal">
        <lane id=":j12_13_0" index="0" speed="8.67" length="3.71" width="3.20" shape="392.80,198.40 396.44,199.11"/>
    </edge>
    <edge id=":j12_17" function="internal">
        <lane id=":j12_17_0" index="0" speed="8.67" length="13.14" width="3.20" shape="396.44,199.11 396.65,199.15 399.40,201.40 401.05,205.15 401.60,210.40"/>
    </edge>
    <edge id=":j20_0" function="internal">
        <lane id=":j20_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-1.60,7.20 -1.95,4.75 -3.00,3.00 -4.75,1.95 -7.20,1.60"/>
    </edge>
    <edge id=":j20_1" function="internal">
        <lane id=":j20_1_0" index="0" speed="11.11" length="14.40" width="3.20" shape="-1.60,7.20 -1.60,-7.20"/>
    </edge>
    <edge id=":j20_2" function="internal">
        <lane id=":j20_2_0" index="0" speed="8.00" length="4.07" width="3.20" shape="-1.60,7.20 -1.05,3.35 -0.96,3.20"/>
    </edge>
    <edge id=":j20_12" function="internal">
        <lane id=":j20_12_0" index="0" speed="8.00" length="10.13" width="3.20" shape="-0.96,3.20 0.60,0.60 3.35,-1.05 7.20,-1.60"/>
    </edge>
    <edge id=":j20_3" function="internal">
        <lane id=":j20_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="7.20,1.60 4.75,1.95 3.00,3.00 1.95,4.75 1.60,7.20"/>
    </edge>
    <edge id=":j20_4" function="internal">
        <lane id=":j20_4_0" index="0" speed="11.11" length="14.40" width="3.20" shape="7.20,1.60 -7.20,1.60"/>
    </edge>
    <edge id=":j20_5" function="internal">
        <lane id=":j20_5_0" index="0" speed="8.00" length="14.19" width="3.20" shape="7.20,1.60 3.35,1.05 0.60,-0.60 -1.05,-3.35 -1.60,-7.20"/>
    </edge>
    <edge id=":j20_6" function="internal">
        <lane id=":j20_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1.60,-7.20 1.95,-4.75 3.00,-3.00 4.75,-1.95 7.20,-1.60"/>
    </edge>
    <edge id=":j20_7" function="internal">
        <lane id=":j20_7_0" index="0" speed="11.11" length="14.40" width="3.20" shape="1.60,-7.20 1.60,7.20"/>
    </edge>
    <edge id=":j20_8" function="internal">
        <lane id=":j20_8_0" index="0" speed="8.00" length="4.07" width="3.20" shape="1.60,-7.20 1.05,-3.35 0.96,-3.20"/>
    </edge>
    <edge id=":j20_13" function="internal">
        <lane id=":j20_13_0" index="0" speed="8.00" length="10.13" width="3.20" shape="0.96,-3.20 -0.60,-0.60 -3.35,1.05 -7.20,1.60"/>
    </edge>
    <edge id=":j20_9" function="internal">
        <lane id=":j20_9_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-7.20,-1.60 -4.75,-1.95 -3.00,-3.00 -1.95,-4.75 -1.60,-7.20"/>
    </edge>
    <edge id=":j20_10" function="internal">
        <lane id=":j20_10_0" index="0" speed="11.11" length="14.40" width="3.20" shape="-7.20,-1.60 7.20,-1.60"/>
    </edge>
    <edge id=":j20_11" function="internal">
        <lane id=":j20_11_0" index="0" speed="8.00" length="14.19" width="3.20" shape="-7.20,-1.60 -3.35,-1.05 -0.60,0.60 1.05,3.35 1.60,7.20"/>
    </edge>
    <edge id=":j21_0" function="internal">
        <lane id=":j21_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,7.20 194.85,4.75 193.80,3.00 192.05,1.95 189.60,1.60"/>
    </edge>
    <edge id=":j21_1" function="internal">
        <lane id=":j21_1_0" index="0" speed="13.89" length="14.40" width="3.20" shape="195.20,7.20 195.20,-7.20"/>
        <lane id=":j21_1_1" index="1" speed="13.89" length="14.40" width="3.20" shape="198.40,7.20 198.40,-7.20"/>
    </edge>
    <edge id=":j21_3" function="internal">
        <lane id=":j21_3_0" index="0" speed="8.67" length="3.71" width="3.20" shape="198.40,7.20 199.11,3.56"/>
    </edge>
    <edge id=":j21_14" function="internal">
        <lane id=":j21_14_0" index="0" speed="8.67" length="13.14" width="3.20" shape="199.11,3.56 199.15,3.35 201.40,0.60 205.15,-1.05 210.40,-1.60"/>
    </edge>
    <edge id=":j21_4" function="internal">
        <lane id=":j21_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,1.60 207.95,1.95 206.20,3.00 205.15,4.75 204.80,7.20"/>
    </edge>
    <edge id=":j21_5" function="internal">
        <lane id=":j21_5_0" index="0" speed="11.11" length="20.80" width="3.20" shape="210.40,1.60 189.60,1.60"/>
    </edge>
    <edge id=":j21_6" function="internal">
        <lane id=":j21_6_0" index="0" speed="8.67" length="16.85" width="3.20" shape="210.40,1.60 205.15,1.05 201.40,-0.60 199.15,-3.35 198.40,-7.20"/>
    </edge>
    <edge id=":j21_7" function="internal">
        <lane id=":j21_7_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,-7.20 205.15,-4.75 206.20,-3.00 207.95,-1.95 210.40,-1.60"/>
    </edge>
    <edge id=":j21_8" function="internal">
        <lane id=":j21_8_0" index="0" speed="13.89" length="14.40" width="3.20" shape="204.80,-7.20 204.80,7.20"/>
        <lane id=":j21_8_1" index="1" speed="13.89" length="14.40" width="3.20" shape="201.60,-7.20 201.60,7.20"/>
    </edge>
    <edge id=":j21_10" function="internal">
        <lane id=":j21_10_0" index="0" speed="8.67" length="3.71" width="3.20" shape="201.60,-7.20 200.89,-3.56"/>
    </edge>
    <edge id=":j21_15" function="internal">
        <lane id=":j21_15_0" index="0" speed="8.67" length="13.14" width="3.20" shape="200.89,-3.56 200.85,-3.35 198.60,-0.60 194.85,1.05 189.60,1.60"/>
    </edge>
    <edge id=":j21_11" function="internal">
        <lane id=":j21_11_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,-1.60 192.05,-1.95 193.80,-3.00 194.85,-4.75 195.20,-7.20"/>
    </edge>
    <edge id=":j21_12" function="internal">
        <lane id=":j21_12_0" index="0" speed="11.11" length="20.80" width="3.20" shape="189.60,-1.60 210.40,-1.60"/>
    </edge>
    <edge id=":j21_13" function="internal">
        <lane id=":j21_13_0" index="0" speed="8.67" length="16.85" width="3.20" shape="189.60,-1.60 194.85,-1.05 198.60,0.60 200.85,3.35 201.60,7.20"/>
    </edge>
    <edge id=":j22_0" function="internal">
        <lane id=":j22_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="398.40,7.20 398.05,4.75 397.00,3.00 395.25,1.95 392.80,1.60"/>
    </edge>
    <edge id=":j22_1" function="internal">
        <lane id=":j22_1_0" index="0" speed="11.11" length="14.40" width="3.20" shape="398.40,7.20 398.40,-7.20"/>
    </edge>
    <edge id=":j22_2" function="internal">
        <lane id=":j22_2_0" index="0" speed="8.00" length="14.19" width="3.20" shape="398.40,7.20 398.95,3.35 400.60,0.60 403.35,-1.05 407.20,-1.60"/>
    </edge>
    <edge id=":j22_3" function="internal">
        <lane id=":j22_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="407.20,1.60 404.75,1.95 403.00,3.00 401.95,4.75 401.60,7.20"/>
    </edge>
    <edge id=":j22_4" function="internal">
        <lane id=":j22_4_0" index="0" speed="11.11" length="14.40" width="3.20" shape="407.20,1.60 392.80,1.60"/>
    </edge>
    <edge id=":j22_5" function="internal">
        <lane id=":j22_5_0" index="0" speed="8.00" length="14.19" width="3.20" shape="407.20,1.60 403.35,1.05 400.60,-0.60 398.95,-3.35 398.40,-7.20"/>
    </edge>
    <edge id=":j22_6" function="internal">
        <lane id=":j22_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="401.60,-7.20 401.95,-4.75 403.00,-3.00 404.75,-1.95 407.20,-1.60"/>
    </edge>
    <edge id=":j22_7" function="internal">
        <lane id=":j22_7_0" index="0" speed="11.11" length="14.40" width="3.20" shape="401.60,-7.20 401.60,7.20"/>
    </edge>
    <edge id=":j22_8" function="internal">
        <lane id=":j22_8_0" index="0" speed="8.00" length="14.19" width="3.20" shape="401.60,-7.20 401.05,-3.35 399.40,-0.60 396.65,1.05 392.80,1.60"/>
    </edge>
    <edge id=":j22_9" function="internal">
        <lane id=":j22_9_0" index="0" speed="6.51" length="9.03" width="3.20" shape="392.80,-1.60 395.25,-1.95 397.00,-3.00 398.05,-4.75 398.40,-7.20"/>
    </edge>
    <edge id=":j22_10" function="internal">
        <lane id=":j22_10_0" index="0" speed="11.11" length="14.40" width="3.20" shape="392.80,-1.60 407.20,-1.60"/>
    </edge>
    <edge id=":j22_11" function="internal">
        <lane id=":j22_11_0" index="0" speed="8.00" length="14.19" width="3.20" shape="392.80,-1.60 396.65,-1.05 399.40,0.60 401.05,3.35 401.60,7.20"/>
    </edge>

    <edge id="e0_j02" from="e0" to="j02" priority="1">
        <lane id="e0_j02_0" index="0" speed="11.11" length="142.80" width="3.20" shape="550.00,401.60 407.20,401.60"/>
    </edge>
    <edge id="e1_j12" from="e1" to="j12" priority="3">
        <lane id="e1_j12_0" index="0" speed="13.89" length="142.80" width="3.20" shape="550.00,204.80 407.20,204.80"/>
        <lane id="e1_j12_1" index="1" speed="13.89" length="142.80" width="3.20" shape="550.00,201.60 407.20,201.60"/>
    </edge>
    <edge id="e2_j22" from="e2" to="j22" priority="1">
        <lane id="e2_j22_0" index="0" speed="11.11" length="142.80" width="3.20" shape="550.00,1.60 407.20,1.60"/>
    </edge>
    <edge id="j00_j01" from="j00" to="j01" priority="1">
        <lane id="j00_j01_0" index="0" speed="11.11" length="182.40" width="3.20" shape="7.20,398.40 189.60,398.40"/>
    </edge>
    <edge id="j00_j10" from="j00" to="j10" priority="1">
        <lane id="j00_j10_0" index="0" speed="11.11" length="182.40" width="3.20" shape="-1.60,392.80 -1.60,210.40"/>
    </edge>
    <edge id="j00_n0" from="j00" to="n0" priority="1">
        <lane id="j00_n0_0" index="0" speed="11.11" length="142.80" width="3.20" shape="1.60,407.20 1.60,550.00"/>
    </edge>
    <edge id="j00_w0" from="j00" to="w0" priority="1">
        <lane id="j00_w0_0" index="0" speed="11.11" length="142.80" width="3.20" shape="-7.20,401.60 -150.00,401.60"/>
    </edge>
    <edge id="j01_j00" from="j01" to="j00" priority="1">
        <lane id="j01_j00_0" index="0" speed="11.11" length="182.40" width="3.20" shape="189.60,401.60 7.20,401.60"/>
    </edge>
    <edge id="j01_j02" from="j01" to="j02" priority="1">
        <lane id="j01_j02_0" index="0" speed="11.11" length="182.40" width="3.20" shape="210.40,398.40 392.80,398.40"/>
    </edge>
    <edge id="j01_j11" from="j01" to="j11" priority="3">
        <lane id="j01_j11_0" index="0" speed="13.89" length="182.40" width="3.20" shape="195.20,392.80 195.20,210.40"/>
        <lane id="j01_j11_1" index="1" speed="13.89" length="182.40" width="3.20" shape="198.40,392.80 198.40,210.40"/>
    </edge>
    <edge id="j01_n1" from="j01" to="n1" priority="3">
        <lane id="j01_n1_0" index="0" speed="13.89" length="142.80" width="3.20" shape="204.80,407.20 204.80,550.00"/>
        <lane id="j01_n1_1" index="1" speed="13.89" length="142.80" width="3.20" shape="201.60,407.20 201.60,550.00"/>
    </edge>
    <edge id="j02_e0" from="j02" to="e0" priority="1">
        <lane id="j02_e0_0" index="0" speed="11.11" length="142.80" width="3.20" shape="407.20,398.40 550.00,398.40"/>
    </edge>
    <edge id="j02_j01" from="j02" to="j01" priority="1">
        <lane id="j02_j01_0" index="0" speed="11.11" length="182.40" width="3.20" shape="392.80,401.60 210.40,401.60"/>
    </edge>
    <edge id="j02_j12" from="j02" to="j12" priority="1">
        <lane id="j02_j12_0" index="0" speed="11.11" length="182.40" width="3.20" shape="398.40,392.80 398.40,210.40"/>
    </edge>
    <edge id="j02_n2" from="j02" to="n2" priority="1">
        <lane id="j02_n2_0" index="0" speed="11.11" length="142.80" width="3.20" shape="401.60,407.20 401.60,550.00"/>
    </edge>
    <edge id="j10_j00" from="j10" to="j00" priority="1">
        <lane id="j10_j00_0" index="0" speed="11.11" length="182.40" width="3.20" shape="1.60,210.40 1.60,392.80"/>
    </edge>
    <edge id="j10_j11" from="j10" to="j11" priority="3">
        <lane id="j10_j11_0" index="0" speed="13.89" length="182.40" width="3.20" shape="7.20,192.00 189.60,192.00"/>
        <lane id="j10_j11_1" index="1" speed="13.89" length="182.40" width="3.20" shape="7.20,195.20 189.60,195.20"/>
        <lane id="j10_j11_2" index="2" speed="13.89" length="182.40" width="3.20" shape="7.20,198.40 189.60,198.40"/>
    </edge>
    <edge id="j10_j20" from="j10" to="j20" priority="1">
        <lane id="j10_j20_0" index="0" speed="11.11" length="179.20" width="3.20" shape="-1.60,186.40 -1.60,7.20"/>
    </edge>
    <edge id="j10_w1" from="j10" to="w1" priority="3">
        <lane id="j10_w1_0" index="0" speed="13.89" length="142.80" width="3.20" shape="-7.20,204.80 -150.00,204.80"/>
        <lane id="j10_w1_1" index="1" speed="13.89" length="142.80" width="3.20" shape="-7.20,201.60 -150.00,201.60"/>
    </edge>
    <edge id="j11_j01" from="j11" to="j01" priority="3">
        <lane id="j11_j01_0" index="0" speed="13.89" length="182.40" width="3.20" shape="204.80,210.40 204.80,392.80"/>
        <lane id="j11_j01_1" index="1" speed="13.89" length="182.40" width="3.20" shape="201.60,210.40 201.60,392.80"/>
    </edge>
    <edge id="j11_j10" from="j11" to="j10" priority="3">
        <lane id="j11_j10_0" index="0" speed="13.89" length="182.40" width="3.20" shape="189.60,204.80 7.20,204.80"/>
        <lane id="j11_j10_1" index="1" speed="13.89" length="182.40" width="3.20" shape="189.60,201.60 7.20,201.60"/>
    </edge>
    <edge id="j11_j12" from="j11" to="j12" priority="3">
        <lane id="j11_j12_0" index="0" speed="13.89" length="182.40" width="3.20" shape="210.40,195.20 392.80,195.20"/>
        <lane id="j11_j12_1" index="1" speed="13.89" length="182.40" width="3.20" shape="210.40,198.40 392.80,198.40"/>
    </edge>
    <edge id="j11_j21" from="j11" to="j21" priority="3">
        <lane id="j11_j21_0" index="0" speed="13.89" length="179.20" width="3.20" shape="195.20,186.40 195.20,7.20"/>
        <lane id="j11_j21_1" index="1" speed="13.89" length="179.20" width="3.20" shape="198.40,186.40 198.40,7.20"/>
    </edge>
    <edge id="j12_e1" from="j12" to="e1" priority="3">
        <lane id="j12_e1_0" index="0" speed="13.89" length="142.80" width="3.20" shape="407.20,195.20 550.00,195.20"/>
        <lane id="j12_e1_1" index="1" speed="13.89" length="142.80" width="3.20" shape="407.20,198.40 550.00,198.40"/>
    </edge>
    <edge id="j12_j02" from="j12" to="j02" priority="1">
        <lane id="j12_j02_0" index="0" speed="11.11" length="182.40" width="3.20" shape="401.60,210.40 401.60,392.80"/>
    </edge>
    <edge id="j12_j11" from="j12" to="j11" priority="3">
        <lane id="j12_j11_0" index="0" speed="13.89" length="182.40" width="3.20" shape="392.80,204.80 210.40,204.80"/>
        <lane id="j12_j11_1" index="1" speed="13.89" length="182.40" width="3.20" shape="392.80,201.60 210.40,201.60"/>
    </edge>
    <edge id="j12_j22" from="j12" to="j22" priority="1">
        <lane id="j12_j22_0" index="0" speed="11.11" length="182.40" width="3.20" shape="398.40,189.60 398.40,7.20"/>
    </edge>
    <edge id="j20_j10" from="j20" to="j10" priority="1">
        <lane id="j20_j10_0" index="0" speed="11.11" length="179.20" width="3.20" shape="1.60,7.20 1.60,186.40"/>
    </edge>
    <edge id="j20_j21" from="j20" to="j21" priority="1">
        <lane id="j20_j21_0" index="0" speed="11.11" length="182.40" width="3.20" shape="7.20,-1.60 189.60,-1.60"/>
    </edge>
    <edge id="j20_s0" from="j20" to="s0" priority="1">
        <lane id="j20_s0_0" index="0" speed="11.11" length="142.80" width="3.20" shape="-1.60,-7.20 -1.60,-150.00"/>
    </edge>
    <edge id="j20_w2" from="j20" to="w2" priority="1">
        <lane id="j20_w2_0" index="0" speed="11.11" length="142.80" width="3.20" shape="-7.20,1.60 -150.00,1.60"/>
    </edge>
    <edge id="j21_j11" from="j21" to="j11" priority="3">
        <lane id="j21_j11_0" index="0" speed="13.89" length="179.20" width="3.20" shape="204.80,7.20 204.80,186.40"/>
        <lane id="j21_j11_1" index="1" speed="13.89" length="179.20" width="3.20" shape="201.60,7.20 201.60,186.40"/>
    </edge>
    <edge id="j21_j20" from="j21" to="j20" priority="1">
        <lane id="j21_j20_0" index="0" speed="11.11" length="182.40" width="3.20" shape="189.60,1.60 7.20,1.60"/>
    </edge>
    <edge id="j21_j22" from="j21" to="j22" priority="1">
        <lane id="j21_j22_0" index="0" speed="11.11" length="182.40" width="3.20" shape="210.40,-1.60 392.80,-1.60"/>
    </edge>
    <edge id="j21_s1" from="j21" to="s1" priority="3">
        <lane id="j21_s1_0" index="0" speed="13.89" length="142.80" width="3.20" shape="195.20,-7.20 195.20,-150.00"/>
        <lane id="j21_s1_1" index="1" speed="13.89" length="142.80" width="3.20" shape="198.40,-7.20 198.40,-150.00"/>
    </edge>
    <edge id="j22_e2" from="j22" to="e2" priority="1">
        <lane id="j22_e2_0" index="0" speed="11.11" length="142.80" width="3.20" shape="407.20,-1.60 550.00,-1.60"/>
    </edge>
    <edge id="j22_j12" from="j22" to="j12" priority="1">
        <lane id="j22_j12_0" index="0" speed="11.11" length="182.40" width="3.20" shape="401.60,7.20 401.60,189.60"/>
    </edge>
    <edge id="j22_j21" from="j22" to="j21" priority="1">
        <lane id="j22_j21_0" index="0" speed="11.11" length="182.40" width="3.20" shape="392.80,1.60 210.40,1.60"/>
    </edge>
    <edge id="j22_s2" from="j22" to="s2" priority="1">
        <lane id="j22_s2_0" index="0" speed="11.11" length="142.80" width="3.20" shape="398.40,-7.20 398.40,-150.00"/>
    </edge>
    <edge id="n0_j00" from="n0" to="j00" priority="1">
        <lane id="n0_j00_0" index="0" speed="11.11" length="142.80" width="3.20" shape="-1.60,550.00 -1.60,407.20"/>
    </edge>
    <edge id="n1_j01" from="n1" to="j01" priority="3">
        <lane id="n1_j01_0" index="0" speed="13.89" length="142.80" width="3.20" shape="195.20,550.00 195.20,407.20"/>
        <lane id="n1_j01_1" index="1" speed="13.89" length="142.80" width="3.20" shape="198.40,550.00 198.40,407.20"/>
    </edge>
    <edge id="n2_j02" from="n2" to="j02" priority="1">
        <lane id="n2_j02_0" index="0" speed="11.11" length="142.80" width="3.20" shape="398.40,550.00 398.40,407.20"/>
    </edge>
    <edge id="s0_j20" from="s0" to="j20" priority="1">
        <lane id="s0_j20_0" index="0" speed="11.11" length="142.80" width="3.20" shape="1.60,-150.00 1.60,-7.20"/>
    </edge>
    <edge id="s1_j21" from="s1" to="j21" priority="3">
        <lane id="s1_j21_0" index="0" speed="13.89" length="142.80" width="3.20" shape="204.80,-150.00 204.80,-7.20"/>
        <lane id="s1_j21_1" index="1" speed="13.89" length="142.80" width="3.20" shape="201.60,-150.00 201.60,-7.20"/>
    </edge>
    <edge id="s2_j22" from="s2" to="j22" priority="1">
        <lane id="s2_j22_0" index="0" speed="11.11" length="142.80" width="3.20" shape="401.60,-150.00 401.60,-7.20"/>
    </edge>
    <edge id="w0_j00" from="w0" to="j00" priority="1">
        <lane id="w0_j00_0" index="0" speed="11.11" length="142.80" width="3.20" shape="-150.00,398.40 -7.20,398.40"/>
    </edge>
    <edge id="w1_j10" from="w1" to="j10" priority="3">
        <lane id="w1_j10_0" index="0" speed="13.89" length="142.80" width="3.20" shape="-150.00,195.20 -7.20,195.20"/>
        <lane id="w1_j10_1" index="1" speed="13.89" length="142.80" width="3.20" shape="-150.00,198.40 -7.20,198.40"/>
    </edge>
    <edge id="w2_j20" from="w2" to="j20" priority="1">
        <lane id="w2_j20_0" index="0" speed="11.11" length="142.80" width="3.20" shape="-150.00,-1.60 -7.20,-1.60"/>
    </edge>

    <tlLogic id="j10" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrGGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyyy"/>
        <phase duration="42" state="GGgrrrrGGgrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrr"/>
    </tlLogic>
    <tlLogic id="j11" type="static" programID="0" offset="0">
        <phase duration="38" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
        <phase duration="37" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="j12" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>

    <junction id="e0" type="dead_end" x="550.00" y="400.00" incLanes="j02_e0_0" intLanes="" shape="550.00,400.00 550.00,396.80 550.00,400.00"/>
    <junction id="e1" type="dead_end" x="550.00" y="200.00" incLanes="j12_e1_0 j12_e1_1" intLanes="" shape="550.00,200.00 550.00,193.60 550.00,200.00"/>
    <junction id="e2" type="dead_end" x="550.00" y="0.00" incLanes="j22_e2_0" intLanes="" shape="550.00,0.00 550.00,-3.20 550.00,0.00"/>
    <junction id="j00" type="right_before_left" x="0.00" y="400.00" incLanes="n0_j00_0 j01_j00_0 j10_j00_0 w0_j00_0" intLanes=":j00_0_0 :j00_1_0 :j00_2_0 :j00_3_0 :j00_4_0 :j00_5_0 :j00_6_0 :j00_7_0 :j00_8_0 :j00_9_0 :j00_10_0 :j00_11_0" shape="-3.20,407.20 3.20,407.20 3.64,404.98 4.20,404.20 4.98,403.64 5.98,403.31 7.20,403.20 7.20,396.80 4.98,396.36 4.20,395.80 3.64,395.02 3.31,394.02 3.20,392.80 -3.20,392.80 -3.64,395.02 -4.20,395.80 -4.98,396.36 -5.98,396.69 -7.20,396.80 -7.20,403.20 -4.98,403.64 -4.20,404.20 -3.64,404.98 -3.31,405.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="j01" type="priority" x="200.00" y="400.00" incLanes="n1_j01_0 n1_j01_1 j02_j01_0 j11_j01_0 j11_j01_1 j00_j01_0" intLanes=":j01_0_0 :j01_1_0 :j01_1_1 :j01_14_0 :j01_4_0 :j01_5_0 :j01_6_0 :j01_7_0 :j01_8_0 :j01_8_1 :j01_15_0 :j01_11_0 :j01_12_0 :j01_13_0" shape="193.60,407.20 206.40,407.20 206.84,404.98 207.40,404.20 208.18,403.64 209.18,403.31 210.40,403.20 210.40,396.80 208.18,396.36 207.40,395.80 206.84,395.02 206.51,394.02 206.40,392.80 193.60,392.80 193.16,395.02 192.60,395.80 191.82,396.36 190.82,396.69 189.60,396.80 189.60,403.20 191.82,403.64 192.60,404.20 193.16,404.98 193.49,405.98">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="00000000000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="00001110000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="0"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000000000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="00000000000000" foes="11000001111000" cont="0"/>
        <request index="10" response="00000000000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="0"/>
    </junction>
    <junction id="j02" type="allway_stop" x="400.00" y="400.00" incLanes="n2_j02_0 e0_j02_0 j12_j02_0 j01_j02_0" intLanes=":j02_0_0 :j02_1_0 :j02_2_0 :j02_3_0 :j02_4_0 :j02_5_0 :j02_6_0 :j02_7_0 :j02_8_0 :j02_9_0 :j02_10_0 :j02_11_0" shape="396.80,407.20 403.20,407.20 403.64,404.98 404.20,404.20 404.98,403.64 405.98,403.31 407.20,403.20 407.20,396.80 404.98,396.36 404.20,395.80 403.64,395.02 403.31,394.02 403.20,392.80 396.80,392.80 396.36,395.02 395.80,395.80 395.02,396.36 394.02,396.69 392.80,396.80 392.80,403.20 395.02,403.64 395.80,404.20 396.36,404.98 396.69,405.98">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="j10" type="traffic_light" x="0.00" y="200.00" incLanes="j00_j10_0 j11_j10_0 j11_j10_1 j20_j10_0 w1_j10_0 w1_j10_1" intLanes=":j10_0_0 :j10_1_0 :j10_15_0 :j10_3_0 :j10_4_0 :j10_4_1 :j10_16_0 :j10_7_0 :j10_8_0 :j10_17_0 :j10_10_0 :j10_11_0 :j10_11_1 :j10_11_2 :j10_18_0" shape="-3.20,210.40 3.20,210.40 3.64,208.18 4.20,207.40 4.98,206.84 5.98,206.51 7.20,206.40 7.20,190.40 4.98,189.96 4.20,189.40 3.64,188.62 3.31,187.62 3.20,186.40 -3.20,186.40 -3.31,188.60 -3.64,190.40 -4.20,191.80 -4.98,192.80 -5.98,193.40 -7.20,193.60 -7.20,206.40 -4.98,206.84 -4.20,207.40 -3.64,208.18 -3.31,209.18">
        <request index="0"  response="000000000110000" foes="000000000110000" cont="0"/>
        <request index="1"  response="111110001110000" foes="111111001110000" cont="0"/>
        <request index="2"  response="111100101110000" foes="111100101110000" cont="1"/>
        <request index="3"  response="000000000000000" foes="100000100000000" cont="0"/>
        <request index="4"  response="000000000000100" foes="100001100000111" cont="0"/>
        <request index="5"  response="000001000000100" foes="100001100000111" cont="0"/>
        <request index="6"  response="011111000000100" foes="011111100000110" cont="1"/>
        <request index="7"  response="011100000000000" foes="011100000000000" cont="0"/>
        <request index="8"  response="111100001111000" foes="111100001111100" cont="0"/>
        <request index="9"  response="111100001110010" foes="111100001110010" cont="1"/>
        <request index="10" response="000000000000000" foes="000000001000010" cont="0"/>
        <request index="11" response="000001000000000" foes="000001111000110" cont="0"/>
        <request index="12" response="000001000000000" foes="000001111000110" cont="0"/>
        <request index="13" response="000001000000100" foes="000001111000110" cont="0"/>
        <request index="14" response="000001000111100" foes="000001100111110" cont="1"/>
    </junction>
    <junction id="j11" type="traffic_light" x="200.00" y="200.00" incLanes="j01_j11_0 j01_j11_1 j12_j11_0 j12_j11_1 j21_j11_0 j21_j11_1 j10_j11_0 j10_j11_1 j10_j11_2" intLanes=":j11_0_0 :j11_1_0 :j11_1_1 :j11_16_0 :j11_4_0 :j11_5_0 :j11_5_1 :j11_17_0 :j11_8_0 :j11_9_0 :j11_9_1 :j11_18_0 :j11_12_0 :j11_13_0 :j11_13_1 :j11_19_0" shape="193.60,210.40 206.40,210.40 206.84,208.18 207.40,207.40 208.18,206.84 209.18,206.51 210.40,206.40 210.40,193.60 208.18,192.80 207.40,191.80 206.84,190.40 206.51,188.60 206.40,186.40 193.60,186.40 193.16,188.62 192.60,189.40 191.82,189.96 190.82,190.29 189.60,190.40 189.60,206.40 191.82,206.84 192.60,207.40 193.16,208.18 193.49,209.18">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000100000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="j12" type="traffic_light" x="400.00" y="200.00" incLanes="j02_j12_0 e1_j12_0 e1_j12_1 j22_j12_0 j11_j12_0 j11_j12_1" intLanes=":j12_0_0 :j12_1_0 :j12_14_0 :j12_3_0 :j12_4_0 :j12_4_1 :j12_15_0 :j12_7_0 :j12_8_0 :j12_16_0 :j12_10_0 :j12_11_0 :j12_11_1 :j12_17_0" shape="396.80,210.40 403.20,210.40 403.64,208.18 404.20,207.40 404.98,206.84 405.98,206.51 407.20,206.40 407.20,193.60 404.98,193.16 404.20,192.60 403.64,191.82 403.31,190.82 403.20,189.60 396.80,189.60 396.36,191.82 395.80,192.60 395.02,193.16 394.02,193.49 392.80,193.60 392.80,206.40 395.02,206.84 395.80,207.40 396.36,208.18 396.69,209.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="j20" type="priority" x="0.00" y="0.00" incLanes="j10_j20_0 j21_j20_0 s0_j20_0 w2_j20_0" intLanes=":j20_0_0 :j20_1_0 :j20_12_0 :j20_3_0 :j20_4_0 :j20_5_0 :j20_6_0 :j20_7_0 :j20_13_0 :j20_9_0 :j20_10_0 :j20_11_0" shape="-3.20,7.20 3.20,7.20 3.64,4.98 4.20,4.20 4.98,3.64 5.98,3.31 7.20,3.20 7.20,-3.20 4.98,-3.64 4.20,-4.20 3.64,-4.98 3.31,-5.98 3.20,-7.20 -3.20,-7.20 -3.64,-4.98 -4.20,-4.20 -4.98,-3.64 -5.98,-3.31 -7.20,-3.20 -7.20,3.20 -4.98,3.64 -4.20,4.20 -3.64,4.98 -3.31,5.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="j21" type="priority" x="200.00" y="0.00" incLanes="j11_j21_0 j11_j21_1 j22_j21_0 s1_j21_0 s1_j21_1 j20_j21_0" intLanes=":j21_0_0 :j21_1_0 :j21_1_1 :j21_14_0 :j21_4_0 :j21_5_0 :j21_6_0 :j21_7_0 :j21_8_0 :j21_8_1 :j21_15_0 :j21_11_0 :j21_12_0 :j21_13_0" shape="193.60,7.20 206.40,7.20 206.84,4.98 207.40,4.20 208.18,3.64 209.18,3.31 210.40,3.20 210.40,-3.20 208.18,-3.64 207.40,-4.20 206.84,-4.98 206.51,-5.98 206.40,-7.20 193.60,-7.20 193.16,-4.98 192.60,-4.20 191.82,-3.64 190.82,-3.31 189.60,-3.20 189.60,3.20 191.82,3.64 192.60,4.20 193.16,4.98 193.49,5.98">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="00000000000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="00001110000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="0"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000000000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="00000000000000" foes="11000001111000" cont="0"/>
        <request index="10" response="00000000000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="0"/>
    </junction>
    <junction id="j22" type="right_before_left" x="400.00" y="0.00" incLanes="j12_j22_0 e2_j22_0 s2_j22_0 j21_j22_0" intLanes=":j22_0_0 :j22_1_0 :j22_2_0 :j22_3_0 :j22_4_0 :j22_5_0 :j22_6_0 :j22_7_0 :j22_8_0 :j22_9_0 :j22_10_0 :j22_11_0" shape="396.80,7.20 403.20,7.20 403.64,4.98 404.20,4.20 404.98,3.64 405.98,3.31 407.20,3.20 407.20,-3.20 404.98,-3.64 404.20,-4.20 403.64,-4.98 403.31,-5.98 403.20,-7.20 396.80,-7.20 396.36,-4.98 395.80,-4.20 395.02,-3.64 394.02,-3.31 392.80,-3.20 392.80,3.20 395.02,3.64 395.80,4.20 396.36,4.98 396.69,5.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="n0" type="dead_end" x="0.00" y="550.00" incLanes="j00_n0_0" intLanes="" shape="0.00,550.00 3.20,550.00 0.00,550.00"/>
    <junction id="n1" type="dead_end" x="200.00" y="550.00" incLanes="j01_n1_0 j01_n1_1" intLanes="" shape="200.00,550.00 206.40,550.00 200.00,550.00"/>
    <junction id="n2" type="dead_end" x="400.00" y="550.00" incLanes="j02_n2_0" intLanes="" shape="400.00,550.00 403.20,550.00 400.00,550.00"/>
    <junction id="s0" type="dead_end" x="0.00" y="-150.00" incLanes="j20_s0_0" intLanes="" shape="0.00,-150.00 -3.20,-150.00 0.00,-150.00"/>
    <junction id="s1" type="dead_end" x="200.00" y="-150.00" incLanes="j21_s1_0 j21_s1_1" intLanes="" shape="200.00,-150.00 193.60,-150.00 200.00,-150.00"/>
    <junction id="s2" type="dead_end" x="400.00" y="-150.00" incLanes="j22_s2_0" intLanes="" shape="400.00,-150.00 396.80,-150.00 400.00,-150.00"/>
    <junction id="w0" type="dead_end" x="-150.00" y="400.00" incLanes="j00_w0_0" intLanes="" shape="-150.00,400.00 -150.00,403.20 -150.00,400.00"/>
    <junction id="w1" type="dead_end" x="-150.00" y="200.00" incLanes="j10_w1_0 j10_w1_1" intLanes="" shape="-150.00,200.00 -150.00,206.40 -150.00,200.00"/>
    <junction id="w2" type="dead_end" x="-150.00" y="0.00" incLanes="j20_w2_0" intLanes="" shape="-150.00,0.00 -150.00,3.20 -150.00,0.00"/>

    <junction id=":j01_14_0" type="internal" x="199.11" y="403.56" incLanes=":j01_3_0 j11_j01_0 j11_j01_1" intLanes=":j01_5_0 :j01_6_0 :j01_7_0 :j01_8_0 :j01_8_1 :j01_12_0 :j01_13_0"/>
    <junction id=":j01_15_0" type="internal" x="200.89" y="396.44" incLanes=":j01_10_0 n1_j01_0 n1_j01_1" intLanes=":j01_0_0 :j01_1_0 :j01_1_1 :j01_5_0 :j01_6_0 :j01_12_0 :j01_13_0"/>
    <junction id=":j10_15_0" type="internal" x="-0.94" y="204.89" incLanes=":j10_2_0 j20_j10_0" intLanes=":j10_4_0 :j10_4_1 :j10_6_0 :j10_7_0 :j10_8_0 :j10_11_0 :j10_11_1 :j10_11_2 :j10_14_0"/>
    <junction id=":j10_16_0" type="internal" x="4.26" y="200.87" incLanes=":j10_6_0 w1_j10_0 w1_j10_1" intLanes=":j10_1_0 :j10_2_0 :j10_8_0 :j10_9_0 :j10_10_0 :j10_11_0 :j10_11_1 :j10_11_2"/>
    <junction id=":j10_17_0" type="internal" x="0.92" y="193.41" incLanes=":j10_9_0 j00_j10_0" intLanes=":j10_0_0 :j10_1_0 :j10_4_0 :j10_4_1 :j10_6_0 :j10_11_0 :j10_11_1 :j10_11_2 :j10_14_0"/>
    <junction id=":j10_18_0" type="internal" x="-3.56" y="199.11" incLanes=":j10_14_0 j11_j10_0 j11_j10_1" intLanes=":j10_1_0 :j10_2_0 :j10_3_0 :j10_4_0 :j10_4_1 :j10_8_0 :j10_9_0"/>
    <junction id=":j11_16_0" type="internal" x="199.11" y="205.44" incLanes=":j11_3_0 j21_j11_0 j21_j11_1" intLanes=":j11_5_0 :j11_5_1 :j11_7_0 :j11_8_0 :j11_9_0 :j11_9_1 :j11_13_0 :j11_13_1 :j11_15_0"/>
    <junction id=":j11_17_0" type="internal" x="205.02" y="200.55" incLanes=":j11_7_0 j10_j11_0 j10_j11_1" intLanes=":j11_1_0 :j11_1_1 :j11_3_0 :j11_9_0 :j11_9_1 :j11_11_0 :j11_12_0 :j11_13_0 :j11_13_1"/>
    <junction id=":j11_18_0" type="internal" x="200.89" y="192.66" incLanes=":j11_11_0 j01_j11_0 j01_j11_1" intLanes=":j11_0_0 :j11_1_0 :j11_1_1 :j11_5_0 :j11_5_1 :j11_7_0 :j11_13_0 :j11_13_1 :j11_15_0"/>
    <junction id=":j11_19_0" type="internal" x="194.56" y="199.11" incLanes=":j11_15_0 j12_j11_0 j12_j11_1" intLanes=":j11_1_0 :j11_1_1 :j11_3_0 :j11_4_0 :j11_5_0 :j11_5_1 :j11_9_0 :j11_9_1 :j11_11_0"/>
    <junction id=":j12_14_0" type="internal" x="399.06" y="204.89" incLanes=":j12_2_0 j22_j12_0" intLanes=":j12_4_0 :j12_4_1 :j12_6_0 :j12_7_0 :j12_8_0 :j12_11_0 :j12_11_1 :j12_13_0"/>
    <junction id=":j12_15_0" type="internal" x="403.56" y="200.89" incLanes=":j12_6_0 j11_j12_0 j11_j12_1" intLanes=":j12_1_0 :j12_2_0 :j12_8_0 :j12_9_0 :j12_10_0 :j12_11_0 :j12_11_1"/>
    <junction id=":j12_16_0" type="internal" x="400.94" y="195.11" incLanes=":j12_9_0 j02_j12_0" intLanes=":j12_0_0 :j12_1_0 :j12_4_0 :j12_4_1 :j12_6_0 :j12_11_0 :j12_11_1 :j12_13_0"/>
    <junction id=":j12_17_0" type="internal" x="396.44" y="199.11" incLanes=":j12_13_0 e1_j12_0 e1_j12_1" intLanes=":j12_1_0 :j12_2_0 :j12_3_0 :j12_4_0 :j12_4_1 :j12_8_0 :j12_9_0"/>
    <junction id=":j20_12_0" type="internal" x="-0.96" y="3.20" incLanes=":j20_2_0 s0_j20_0" intLanes=":j20_4_0 :j20_5_0 :j20_6_0 :j20_7_0 :j20_10_0 :j20_11_0"/>
    <junction id=":j20_13_0" type="internal" x="0.96" y="-3.20" incLanes=":j20_8_0 j10_j20_0" intLanes=":j20_0_0 :j20_1_0 :j20_4_0 :j20_5_0 :j20_10_0 :j20_11_0"/>
    <junction id=":j21_14_0" type="internal" x="199.11" y="3.56" incLanes=":j21_3_0 s1_j21_0 s1_j21_1" intLanes=":j21_5_0 :j21_6_0 :j21_7_0 :j21_8_0 :j21_8_1 :j21_12_0 :j21_13_0"/>
    <junction id=":j21_15_0" type="internal" x="200.89" y="-3.56" incLanes=":j21_10_0 j11_j21_0 j11_j21_1" intLanes=":j21_0_0 :j21_1_0 :j21_1_1 :j21_5_0 :j21_6_0 :j21_12_0 :j21_13_0"/>

    <connection from="e0_j02" to="j02_n2" fromLane="0" toLane="0" via=":j02_3_0" dir="r" state="w"/>
    <connection from="e0_j02" to="j02_j01" fromLane="0" toLane="0" via=":j02_4_0" dir="s" state="w"/>
    <connection from="e0_j02" to="j02_j12" fromLane="0" toLane="0" via=":j02_5_0" dir="l" state="w"/>
    <connection from="e1_j12" to="j12_j02" fromLane="0" toLane="0" via=":j12_3_0" tl="j12" linkIndex="3" dir="r" state="O"/>
    <connection from="e1_j12" to="j12_j11" fromLane="0" toLane="0" via=":j12_4_0" tl="j12" linkIndex="4" dir="s" state="O"/>
    <connection from="e1_j12" to="j12_j11" fromLane="1" toLane="1" via=":j12_4_1" tl="j12" linkIndex="5" dir="s" state="O"/>
    <connection from="e1_j12" to="j12_j22" fromLane="1" toLane="0" via=":j12_6_0" tl="j12" linkIndex="6" dir="l" state="o"/>
    <connection from="e2_j22" to="j22_j12" fromLane="0" toLane="0" via=":j22_3_0" dir="r" state="M"/>
    <connection from="e2_j22" to="j22_j21" fromLane="0" toLane="0" via=":j22_4_0" dir="s" state="="/>
    <connection from="e2_j22" to="j22_s2" fromLane="0" toLane="0" via=":j22_5_0" dir="l" state="="/>
    <connection from="j00_j01" to="j01_j11" fromLane="0" toLane="0" via=":j01_11_0" dir="r" state="m"/>
    <connection from="j00_j01" to="j01_j02" fromLane="0" toLane="0" via=":j01_12_0" dir="s" state="m"/>
    <connection from="j00_j01" to="j01_n1" fromLane="0" toLane="1" via=":j01_13_0" dir="l" state="m"/>
    <connection from="j00_j10" to="j10_w1" fromLane="0" toLane="0" via=":j10_0_0" tl="j10" linkIndex="0" dir="r" state="o"/>
    <connection from="j00_j10" to="j10_j20" fromLane="0" toLane="0" via=":j10_1_0" tl="j10" linkIndex="1" dir="s" state="o"/>
    <connection from="j00_j10" to="j10_j11" fromLane="0" toLane="2" via=":j10_2_0" tl="j10" linkIndex="2" dir="l" state="o"/>
    <connection from="j01_j00" to="j00_n0" fromLane="0" toLane="0" via=":j00_3_0" dir="r" state="M"/>
    <connection from="j01_j00" to="j00_w0" fromLane="0" toLane="0" via=":j00_4_0" dir="s" state="="/>
    <connection from="j01_j00" to="j00_j10" fromLane="0" toLane="0" via=":j00_5_0" dir="l" state="="/>
    <connection from="j01_j02" to="j02_j12" fromLane="0" toLane="0" via=":j02_9_0" dir="r" state="w"/>
    <connection from="j01_j02" to="j02_e0" fromLane="0" toLane="0" via=":j02_10_0" dir="s" state="w"/>
    <connection from="j01_j02" to="j02_n2" fromLane="0" toLane="0" via=":j02_11_0" dir="l" state="w"/>
    <connection from="j01_j11" to="j11_j10" fromLane="0" toLane="0" via=":j11_0_0" tl="j11" linkIndex="0" dir="r" state="o"/>
    <connection from="j01_j11" to="j11_j21" fromLane="0" toLane="0" via=":j11_1_0" tl="j11" linkIndex="1" dir="s" state="o"/>
    <connection from="j01_j11" to="j11_j21" fromLane="1" toLane="1" via=":j11_1_1" tl="j11" linkIndex="2" dir="s" state="o"/>
    <connection from="j01_j11" to="j11_j12" fromLane="1" toLane="1" via=":j11_3_0" tl="j11" linkIndex="3" dir="l" state="o"/>
    <connection from="j02_j01" to="j01_n1" fromLane="0" toLane="0" via=":j01_4_0" dir="r" state="m"/>
    <connection from="j02_j01" to="j01_j00" fromLane="0" toLane="0" via=":j01_5_0" dir="s" state="m"/>
    <connection from="j02_j01" to="j01_j11" fromLane="0" toLane="1" via=":j01_6_0" dir="l" state="m"/>
    <connection from="j02_j12" to="j12_j11" fromLane="0" toLane="0" via=":j12_0_0" tl="j12" linkIndex="0" dir="r" state="o"/>
    <connection from="j02_j12" to="j12_j22" fromLane="0" toLane="0" via=":j12_1_0" tl="j12" linkIndex="1" dir="s" state="o"/>
    <connection from="j02_j12" to="j12_e1" fromLane="0" toLane="1" via=":j12_2_0" tl="j12" linkIndex="2" dir="l" state="o"/>
    <connection from="j10_j00" to="j00_j01" fromLane="0" toLane="0" via=":j00_6_0" dir="r" state="M"/>
    <connection from="j10_j00" to="j00_n0" fromLane="0" toLane="0" via=":j00_7_0" dir="s" state="="/>
    <connection from="j10_j00" to="j00_w0" fromLane="0" toLane="0" via=":j00_8_0" dir="l" state="="/>
    <connection from="j10_j11" to="j11_j21" fromLane="0" toLane="0" via=":j11_12_0" tl="j11" linkIndex="12" dir="r" state="O"/>
    <connection from="j10_j11" to="j11_j12" fromLane="0" toLane="0" via=":j11_13_0" tl="j11" linkIndex="13" dir="s" state="O"/>
    <connection from="j10_j11" to="j11_j12" fromLane="1" toLane="1" via=":j11_13_1" tl="j11" linkIndex="14" dir="s" state="O"/>
    <connection from="j10_j11" to="j11_j01" fromLane="2" toLane="1" via=":j11_15_0" tl="j11" linkIndex="15" dir="l" state="o"/>
    <connection from="j10_j20" to="j20_w2" fromLane="0" toLane="0" via=":j20_0_0" dir="r" state="M"/>
    <connection from="j10_j20" to="j20_s0" fromLane="0" toLane="0" via=":j20_1_0" dir="s" state="M"/>
    <connection from="j10_j20" to="j20_j21" fromLane="0" toLane="0" via=":j20_2_0" dir="l" state="m"/>
    <connection from="j11_j01" to="j01_j02" fromLane="0" toLane="0" via=":j01_7_0" dir="r" state="M"/>
    <connection from="j11_j01" to="j01_n1" fromLane="0" toLane="0" via=":j01_8_0" dir="s" state="M"/>
    <connection from="j11_j01" to="j01_n1" fromLane="1" toLane="1" via=":j01_8_1" dir="s" state="M"/>
    <connection from="j11_j01" to="j01_j00" fromLane="1" toLane="0" via=":j01_10_0" dir="l" state="m"/>
    <connection from="j11_j10" to="j10_j00" fromLane="0" toLane="0" via=":j10_3_0" tl="j10" linkIndex="3" dir="r" state="O"/>
    <connection from="j11_j10" to="j10_w1" fromLane="0" toLane="0" via=":j10_4_0" tl="j10" linkIndex="4" dir="s" state="O"/>
    <connection from="j11_j10" to="j10_w1" fromLane="1" toLane="1" via=":j10_4_1" tl="j10" linkIndex="5" dir="s" state="O"/>
    <connection from="j11_j10" to="j10_j20" fromLane="1" toLane="0" via=":j10_6_0" tl="j10" linkIndex="6" dir="l" state="o"/>
    <connection from="j11_j12" to="j12_j22" fromLane="0" toLane="0" via=":j12_10_0" tl="j12" linkIndex="10" dir="r" state="O"/>
    <connection from="j11_j12" to="j12_e1" fromLane="0" toLane="0" via=":j12_11_0" tl="j12" linkIndex="11" dir="s" state="O"/>
    <connection from="j11_j12" to="j12_e1" fromLane="1" toLane="1" via=":j12_11_1" tl="j12" linkIndex="12" dir="s" state="O"/>
    <connection from="j11_j12" to="j12_j02" fromLane="1" toLane="0" via=":j12_13_0" tl="j12" linkIndex="13" dir="l" state="o"/>
    <connection from="j11_j21" to="j21_j20" fromLane="0" toLane="0" via=":j21_0_0" dir="r" state="M"/>
    <connection from="j11_j21" to="j21_s1" fromLane="0" toLane="0" via=":j21_1_0" dir="s" state="M"/>
    <connection from="j11_j21" to="j21_s1" fromLane="1" toLane="1" via=":j21_1_1" dir="s" state="M"/>
    <connection from="j11_j21" to="j21_j22" fromLane="1" toLane="0" via=":j21_3_0" dir="l" state="m"/>
    <connection from="j12_j02" to="j02_e0" fromLane="0" toLane="0" via=":j02_6_0" dir="r" state="w"/>
    <connection from="j12_j02" to="j02_n2" fromLane="0" toLane="0" via=":j02_7_0" dir="s" state="w"/>
    <connection from="j12_j02" to="j02_j01" fromLane="0" toLane="0" via=":j02_8_0" dir="l" state="w"/>
    <connection from="j12_j11" to="j11_j01" fromLane="0" toLane="0" via=":j11_4_0" tl="j11" linkIndex="4" dir="r" state="O"/>
    <connection from="j12_j11" to="j11_j10" fromLane="0" toLane="0" via=":j11_5_0" tl="j11" linkIndex="5" dir="s" state="O"/>
    <connection from="j12_j11" to="j11_j10" fromLane="1" toLane="1" via=":j11_5_1" tl="j11" linkIndex="6" dir="s" state="O"/>
    <connection from="j12_j11" to="j11_j21" fromLane="1" toLane="1" via=":j11_7_0" tl="j11" linkIndex="7" dir="l" state="o"/>
    <connection from="j12_j22" to="j22_j21" fromLane="0" toLane="0" via=":j22_0_0" dir="r" state="M"/>
    <connection from="j12_j22" to="j22_s2" fromLane="0" toLane="0" via=":j22_1_0" dir="s" state="="/>
    <connection from="j12_j22" to="j22_e2" fromLane="0" toLane="0" via=":j22_2_0" dir="l" state="="/>
    <connection from="j20_j10" to="j10_j11" fromLane="0" toLane="0" via=":j10_7_0" tl="j10" linkIndex="7" dir="r" state="o"/>
    <connection from="j20_j10" to="j10_j00" fromLane="0" toLane="0" via=":j10_8_0" tl="j10" linkIndex="8" dir="s" state="o"/>
    <connection from="j20_j10" to="j10_w1" fromLane="0" toLane="1" via=":j10_9_0" tl="j10" linkIndex="9" dir="l" state="o"/>
    <connection from="j20_j21" to="j21_s1" fromLane="0" toLane="0" via=":j21_11_0" dir="r" state="m"/>
    <connection from="j20_j21" to="j21_j22" fromLane="0" toLane="0" via=":j21_12_0" dir="s" state="m"/>
    <connection from="j20_j21" to="j21_j11" fromLane="0" toLane="1" via=":j21_13_0" dir="l" state="m"/>
    <connection from="j21_j11" to="j11_j12" fromLane="0" toLane="0" via=":j11_8_0" tl="j11" linkIndex="8" dir="r" state="o"/>
    <connection from="j21_j11" to="j11_j01" fromLane="0" toLane="0" via=":j11_9_0" tl="j11" linkIndex="9" dir="s" state="o"/>
    <connection from="j21_j11" to="j11_j01" fromLane="1" toLane="1" via=":j11_9_1" tl="j11" linkIndex="10" dir="s" state="o"/>
    <connection from="j21_j11" to="j11_j10" fromLane="1" toLane="1" via=":j11_11_0" tl="j11" linkIndex="11" dir="l" state="o"/>
    <connection from="j21_j20" to="j20_j10" fromLane="0" toLane="0" via=":j20_3_0" dir="r" state="m"/>
    <connection from="j21_j20" to="j20_w2" fromLane="0" toLane="0" via=":j20_4_0" dir="s" state="m"/>
    <connection from="j21_j20" to="j20_s0" fromLane="0" toLane="0" via=":j20_5_0" dir="l" state="m"/>
    <connection from="j21_j22" to="j22_s2" fromLane="0" toLane="0" via=":j22_9_0" dir="r" state="M"/>
    <connection from="j21_j22" to="j22_e2" fromLane="0" toLane="0" via=":j22_10_0" dir="s" state="="/>
    <connection from="j21_j22" to="j22_j12" fromLane="0" toLane="0" via=":j22_11_0" dir="l" state="="/>
    <connection from="j22_j12" to="j12_e1" fromLane="0" toLane="0" via=":j12_7_0" tl="j12" linkIndex="7" dir="r" state="o"/>
    <connection from="j22_j12" to="j12_j02" fromLane="0" toLane="0" via=":j12_8_0" tl="j12" linkIndex="8" dir="s" state="o"/>
    <connection from="j22_j12" to="j12_j11" fromLane="0" toLane="1" via=":j12_9_0" tl="j12" linkIndex="9" dir="l" state="o"/>
    <connection from="j22_j21" to="j21_j11" fromLane="0" toLane="0" via=":j21_4_0" dir="r" state="m"/>
    <connection from="j22_j21" to="j21_j20" fromLane="0" toLane="0" via=":j21_5_0" dir="s" state="m"/>
    <connection from="j22_j21" to="j21_s1" fromLane="0" toLane="1" via=":j21_6_0" dir="l" state="m"/>
    <connection from="n0_j00" to="j00_w0" fromLane="0" toLane="0" via=":j00_0_0" dir="r" state="M"/>
    <connection from="n0_j00" to="j00_j10" fromLane="0" toLane="0" via=":j00_1_0" dir="s" state="="/>
    <connection from="n0_j00" to="j00_j01" fromLane="0" toLane="0" via=":j00_2_0" dir="l" state="="/>
    <connection from="n1_j01" to="j01_j00" fromLane="0" toLane="0" via=":j01_0_0" dir="r" state="M"/>
    <connection from="n1_j01" to="j01_j11" fromLane="0" toLane="0" via=":j01_1_0" dir="s" state="M"/>
    <connection from="n1_j01" to="j01_j11" fromLane="1" toLane="1" via=":j01_1_1" dir="s" state="M"/>
    <connection from="n1_j01" to="j01_j02" fromLane="1" toLane="0" via=":j01_3_0" dir="l" state="m"/>
    <connection from="n2_j02" to="j02_j01" fromLane="0" toLane="0" via=":j02_0_0" dir="r" state="w"/>
    <connection from="n2_j02" to="j02_j12" fromLane="0" toLane="0" via=":j02_1_0" dir="s" state="w"/>
    <connection from="n2_j02" to="j02_e0" fromLane="0" toLane="0" via=":j02_2_0" dir="l" state="w"/>
    <connection from="s0_j20" to="j20_j21" fromLane="0" toLane="0" via=":j20_6_0" dir="r" state="M"/>
    <connection from="s0_j20" to="j20_j10" fromLane="0" toLane="0" via=":j20_7_0" dir="s" state="M"/>
    <connection from="s0_j20" to="j20_w2" fromLane="0" toLane="0" via=":j20_8_0" dir="l" state="m"/>
    <connection from="s1_j21" to="j21_j22" fromLane="0" toLane="0" via=":j21_7_0" dir="r" state="M"/>
    <connection from="s1_j21" to="j21_j11" fromLane="0" toLane="0" via=":j21_8_0" dir="s" state="M"/>
    <connection from="s1_j21" to="j21_j11" fromLane="1" toLane="1" via=":j21_8_1" dir="s" state="M"/>
    <connection from="s1_j21" to="j21_j20" fromLane="1" toLane="0" via=":j21_10_0" dir="l" state="m"/>
    <connection from="s2_j22" to="j22_e2" fromLane="0" toLane="0" via=":j22_6_0" dir="r" state="M"/>
    <connection from="s2_j22" to="j22_j12" fromLane="0" toLane="0" via=":j22_7_0" dir="s" state="="/>
    <connection from="s2_j22" to="j22_j21" fromLane="0" toLane="0" via=":j22_8_0" dir="l" state="="/>
    <connection from="w0_j00" to="j00_j10" fromLane="0" toLane="0" via=":j00_9_0" dir="r" state="M"/>
    <connection from="w0_j00" to="j00_j01" fromLane="0" toLane="0" via=":j00_10_0" dir="s" state="="/>
    <connection from="w0_j00" to="j00_n0" fromLane="0" toLane="0" via=":j00_11_0" dir="l" state="="/>
    <connection from="w1_j10" to="j10_j20" fromLane="0" toLane="0" via=":j10_10_0" tl="j10" linkIndex="10" dir="r" state="O"/>
    <connection from="w1_j10" to="j10_j11" fromLane="0" toLane="0" via=":j10_11_0" tl="j10" linkIndex="11" dir="s" state="O"/>
    <connection from="w1_j10" to="j10_j11" fromLane="1" toLane="1" via=":j10_11_1" tl="j10" linkIndex="12" dir="s" state="O"/>
    <connection from="w1_j10" to="j10_j11" fromLane="1" toLane="2" via=":j10_11_2" tl="j10" linkIndex="13" dir="s" state="O"/>
    <connection from="w1_j10" to="j10_j00" fromLane="1" toLane="0" via=":j10_14_0" tl="j10" linkIndex="14" dir="l" state="o"/>
    <connection from="w2_j20" to="j20_s0" fromLane="0" toLane="0" via=":j20_9_0" dir="r" state="m"/>
    <connection from="w2_j20" to="j20_j21" fromLane="0" toLane="0" via=":j20_10_0" dir="s" state="m"/>
    <connection from="w2_j20" to="j20_j10" fromLane="0" toLane="0" via=":j20_11_0" dir="l" state="m"/>

    <connection from=":j00_0" to="j00_w0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j00_1" to="j00_j10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j00_2" to="j00_j01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j00_3" to="j00_n0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j00_4" to="j00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j00_5" to="j00_j10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j00_6" to="j00_j01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j00_7" to="j00_n0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j00_8" to="j00_w0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j00_9" to="j00_j10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j00_10" to="j00_j01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j00_11" to="j00_n0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j01_0" to="j01_j00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j01_1" to="j01_j11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_1" to="j01_j11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j01_3" to="j01_j02" fromLane="0" toLane="0" via=":j01_14_0" dir="l" state="m"/>
    <connection from=":j01_14" to="j01_j02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j01_4" to="j01_n1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j01_5" to="j01_j00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_6" to="j01_j11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j01_7" to="j01_j02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j01_8" to="j01_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_8" to="j01_n1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j01_10" to="j01_j00" fromLane="0" toLane="0" via=":j01_15_0" dir="l" state="m"/>
    <connection from=":j01_15" to="j01_j00" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j01_11" to="j01_j11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j01_12" to="j01_j02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_13" to="j01_n1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j02_0" to="j02_j01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j02_1" to="j02_j12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j02_2" to="j02_e0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j02_3" to="j02_n2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j02_4" to="j02_j01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j02_5" to="j02_j12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j02_6" to="j02_e0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j02_7" to="j02_n2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j02_8" to="j02_j01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j02_9" to="j02_j12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j02_10" to="j02_e0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j02_11" to="j02_n2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j10_0" to="j10_w1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j10_1" to="j10_j20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_2" to="j10_j11" fromLane="0" toLane="2" via=":j10_15_0" dir="l" state="m"/>
    <connection from=":j10_15" to="j10_j11" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":j10_3" to="j10_j00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j10_4" to="j10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_4" to="j10_w1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j10_6" to="j10_j20" fromLane="0" toLane="0" via=":j10_16_0" dir="l" state="m"/>
    <connection from=":j10_16" to="j10_j20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j10_7" to="j10_j11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j10_8" to="j10_j00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_9" to="j10_w1" fromLane="0" toLane="1" via=":j10_17_0" dir="l" state="m"/>
    <connection from=":j10_17" to="j10_w1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j10_10" to="j10_j20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j10_11" to="j10_j11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_11" to="j10_j11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j10_11" to="j10_j11" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":j10_14" to="j10_j00" fromLane="0" toLane="0" via=":j10_18_0" dir="l" state="m"/>
    <connection from=":j10_18" to="j10_j00" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j11_0" to="j11_j10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j11_1" to="j11_j21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_1" to="j11_j21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j11_3" to="j11_j12" fromLane="0" toLane="1" via=":j11_16_0" dir="l" state="m"/>
    <connection from=":j11_16" to="j11_j12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j11_4" to="j11_j01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j11_5" to="j11_j10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_5" to="j11_j10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j11_7" to="j11_j21" fromLane="0" toLane="1" via=":j11_17_0" dir="l" state="m"/>
    <connection from=":j11_17" to="j11_j21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j11_8" to="j11_j12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j11_9" to="j11_j01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_9" to="j11_j01" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j11_11" to="j11_j10" fromLane="0" toLane="1" via=":j11_18_0" dir="l" state="m"/>
    <connection from=":j11_18" to="j11_j10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j11_12" to="j11_j21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j11_13" to="j11_j12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_13" to="j11_j12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j11_15" to="j11_j01" fromLane="0" toLane="1" via=":j11_19_0" dir="l" state="m"/>
    <connection from=":j11_19" to="j11_j01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j12_0" to="j12_j11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j12_1" to="j12_j22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_2" to="j12_e1" fromLane="0" toLane="1" via=":j12_14_0" dir="l" state="m"/>
    <connection from=":j12_14" to="j12_e1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j12_3" to="j12_j02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j12_4" to="j12_j11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_4" to="j12_j11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j12_6" to="j12_j22" fromLane="0" toLane="0" via=":j12_15_0" dir="l" state="m"/>
    <connection from=":j12_15" to="j12_j22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j12_7" to="j12_e1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j12_8" to="j12_j02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_9" to="j12_j11" fromLane="0" toLane="1" via=":j12_16_0" dir="l" state="m"/>
    <connection from=":j12_16" to="j12_j11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j12_10" to="j12_j22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j12_11" to="j12_e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_11" to="j12_e1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j12_13" to="j12_j02" fromLane="0" toLane="0" via=":j12_17_0" dir="l" state="m"/>
    <connection from=":j12_17" to="j12_j02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j20_0" to="j20_w2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j20_1" to="j20_s0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_2" to="j20_j21" fromLane="0" toLane="0" via=":j20_12_0" dir="l" state="m"/>
    <connection from=":j20_12" to="j20_j21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j20_3" to="j20_j10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j20_4" to="j20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_5" to="j20_s0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j20_6" to="j20_j21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j20_7" to="j20_j10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_8" to="j20_w2" fromLane="0" toLane="0" via=":j20_13_0" dir="l" state="m"/>
    <connection from=":j20_13" to="j20_w2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j20_9" to="j20_s0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j20_10" to="j20_j21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_11" to="j20_j10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j21_0" to="j21_j20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j21_1" to="j21_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_1" to="j21_s1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j21_3" to="j21_j22" fromLane="0" toLane="0" via=":j21_14_0" dir="l" state="m"/>
    <connection from=":j21_14" to="j21_j22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j21_4" to="j21_j11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j21_5" to="j21_j20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_6" to="j21_s1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j21_7" to="j21_j22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j21_8" to="j21_j11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_8" to="j21_j11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j21_10" to="j21_j20" fromLane="0" toLane="0" via=":j21_15_0" dir="l" state="m"/>
    <connection from=":j21_15" to="j21_j20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j21_11" to="j21_s1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j21_12" to="j21_j22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_13" to="j21_j11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j22_0" to="j22_j21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j22_1" to="j22_s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_2" to="j22_e2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j22_3" to="j22_j12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j22_4" to="j22_j21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_5" to="j22_s2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j22_6" to="j22_e2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j22_7" to="j22_j12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_8" to="j22_j21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j22_9" to="j22_s2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j22_10" to="j22_e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_11" to="j22_j12" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
