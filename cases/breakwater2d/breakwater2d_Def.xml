<?xml version="1.0" encoding="UTF-8" ?>
<!-- 2D waves onto a sloping seawall: a piston makes regular waves (H 0.06 m, T 1.2 s) in water
     0.3 m deep; they cross 3 m of flat bed and run up an impermeable 1:2 slope whose toe is at
     x = 3 m and whose crest (z = 0.5 m, 0.2 m above still water) is at x = 4 m, with a flat
     crest beyond. Gauges: the water level at x = 1 and 2 m (incident and reflected waves in
     front of the structure), and the run-up along the slope (the free surface found on a line
     0.02 m, one dp, above the slope face, walked from below the still water level up to the
     crest), the overtopping (the water that crossed x = 4 m, per metre) and the highest water
     on the crest. mDBC (Boundary 2) keeps the water against the face and the bed. The end-to-end coastal case: copy it, change the waves and the structure.
     dp = 0.02 m is a coarse resolution (3 particles per wave height). -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.5" comment="h = 1.5 sqrt(2) dp: with fewer neighbours SPH's own spurious vorticity damps the waves (docs/WAVES.md)" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.02">
                <pointmin x="-0.5" y="0" z="-0.5" />
                <pointmax x="5" y="0" z="1" />
            </definition>
            <commands>
                <mainlist>
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.02" y="-1" z="0" />
                        <size x="4.4" y="2" z="0.3" />
                    </drawbox>
                    <setmkbound mk="10" comment="the piston: three layers, moving. Drawn before the bed from z = 0: the bed takes its top row back, so the piston stands on the row above it at any dp (a slot under its foot lets mDBC water through; a foot in the bed's top row leaves a hole in the bed where it retreats)" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.04" y="-1" z="0" />
                        <size x="0.04" y="2" z="0.6" />
                    </drawbox>
                    <setmkbound mk="0" comment="the flume: bed and far wall, three layers" />
                    <drawbox>
                        <boxfill>bottom | right</boxfill>
                        <layers vdp="0,1,2" />
                        <point x="-0.3" y="-1" z="0" />
                        <size x="4.74" y="2" z="0.8" />
                    </drawbox>
                    <setmkbound mk="1" comment="the seawall: a 1:2 slope from the toe at x = 3 m, solid below its face" />
                    <move x="3" y="0" z="0" />
                    <rotate ang="-26.5650512" x="0" y="1" z="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-1" z="-1" />
                        <size x="1.118034" y="2" z="1" />
                    </drawbox>
                    <matrixreset />
                    <drawbox comment="the crest, level at z = 0.5 m, and the fill behind it">
                        <boxfill>solid</boxfill>
                        <point x="4" y="-1" z="0" />
                        <size x="0.44" y="2" z="0.5" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="10">
                <begin mov="1" start="0" />
                <mvnull id="1" />
            </objreal>
        </motion>
    </casedef>
    <execution>
        <special>
            <wavepaddles>
                <piston>
                    <mkbound value="10" />
                    <waveorder value="2" />
                    <depth value="0.3" />
                    <pistondir x="1" y="0" z="0" />
                    <waveheight value="0.06" />
                    <waveperiod value="1.2" />
                    <ramp value="1" />
                    <savemotion periods="8" periodsteps="40" xpos="2.0" zpos="-0.15" />
                </piston>
            </wavepaddles>
            <gauges>
                <default>
                    <computedt value="0.01" />
                    <outputdt value="0.01" />
                </default>
                <swl name="level_x1">
                    <point0 x="1" y="0" z="0.05" />
                    <point2 x="1" y="0" z="0.55" />
                    <pointdp coefdp="0.25" />
                </swl>
                <swl name="level_x2">
                    <point0 x="2" y="0" z="0.05" />
                    <point2 x="2" y="0" z="0.55" />
                    <pointdp coefdp="0.25" />
                </swl>
                <swl name="runup" comment="0.02 m (1 dp) above the face, from the face at z = 0.1 m up to the crest">
                    <point0 x="3.19106" y="0" z="0.11789" />
                    <point2 x="3.99106" y="0" z="0.51789" />
                    <pointdp coefdp="0.25" />
                </swl>
                <flow name="overtopping" comment="the water landward of the crest's seaward edge: what crossed it is the overtopping volume per metre">
                    <point x="4" y="0" z="0.5" />
                    <normal x="1" y="0" z="0" />
                </flow>
                <maxz name="crest" comment="the highest water over the crest, 0.05 m behind its seaward edge (the crest itself, z = 0.5, when dry)">
                    <point0 x="4.05" y="0" z="0.5" />
                    <height value="0.5" />
                    <distlimit coefdp="1" />
                </maxz>
            </gauges>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="2" comment="laminar + SPS: water's own viscosity plus the sub-particle-scale eddy viscosity; artificial viscosity 0.01 takes several % of the height per metre" />
            <parameter key="Visco" value="1e-6" comment="kinematic viscosity, m^2/s" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="TimeMax" value="10" />
            <parameter key="Boundary" value="2" comment="mDBC: the water stays against the piston, the bed and the slope (under DBC the flume's waves lose 7-9 % and the run-up tongue is held a dp off the face)" />
            <parameter key="TimeOut" value="0.05" />
            <simulationdomain>
                <posmin x="default - 0.2" y="default" z="default" />
                <posmax x="default" y="default" z="default + 100%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
