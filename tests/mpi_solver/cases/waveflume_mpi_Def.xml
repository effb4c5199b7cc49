<?xml version="1.0" encoding="UTF-8" ?>
<!-- The rank-count test copy of cases/waveflume2d (TimeMax 0.3 s): the piston moves through
     subdomains, the damping zone and gauges act per particle. 2D wave flume: a piston wavemaker at x = 0 makes regular waves (H 0.08 m, T 1 s) in water
     0.3 m deep (kd = 1.37, intermediate depth; L = 1.37 m); they travel over a flat bed and are
     absorbed by a damping zone from x = 4.5 m to the far wall at 6.5 m. Gauges: water level at
     x = 1, 2 and 3 m, and the front of the first wave. dp = 0.02 m is the coarse test resolution
     (4 particles per wave height); dp = 0.008 gives the 10 per wave height of the full study. -->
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
            <coefh value="1.0" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.02">
                <pointmin x="-0.5" y="0" z="-0.5" />
                <pointmax x="7" y="0" z="1" />
            </definition>
            <commands>
                <mainlist>
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.02" y="-1" z="0" />
                        <size x="6.48" y="2" z="0.3" />
                    </drawbox>
                    <setmkbound mk="10" comment="the piston: three layers, moving. Drawn before the bed from z = 0: the bed takes its top row back, so the piston stands on the row above it at any dp (a slot under its foot lets mDBC water through; a foot in the bed's top row leaves a hole in the bed where it retreats)" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.04" y="-1" z="0" />
                        <size x="0.04" y="2" z="0.6" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | right</boxfill>
                        <layers vdp="0,1,2" />
                        <point x="-0.3" y="-1" z="0" />
                        <size x="6.8" y="2" z="0.6" />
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
                    <start value="0" />
                    <duration value="0" />
                    <depth value="0.3" />
                    <pistondir x="1" y="0" z="0" />
                    <waveheight value="0.08" />
                    <waveperiod value="1.0" />
                    <phase value="0" />
                    <ramp value="1" />
                    <savemotion periods="8" periodsteps="40" xpos="2.0" zpos="-0.15" />
                </piston>
            </wavepaddles>
            <damping>
                <dampingzone>
                    <limitmin x="4.5" y="0" z="0" />
                    <limitmax x="6.5" y="0" z="0" />
                    <overlimit value="1" />
                    <redumax value="10" />
                    <factorxyz x="1" y="1" z="1" />
                </dampingzone>
            </damping>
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
                <swl name="level_x3">
                    <point0 x="3" y="0" z="0.05" />
                    <point2 x="3" y="0" z="0.55" />
                    <pointdp coefdp="0.25" />
                </swl>
                <force name="force_paddle">
                    <target mkbound="10" />
                    <momentpoint x="0" y="0" z="0" />
                </force>
                <force name="force_tank">
                    <target mkbound="0" />
                    <momentpoint x="4" y="0" z="0" />
                </force>
            </gauges>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="Visco" value="0.01" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="TimeMax" value="0.3" />
            <parameter key="TimeOut" value="0.075" />
            <simulationdomain>
                <posmin x="default - 0.2" y="default" z="default" />
                <posmax x="default" y="default" z="default + 100%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
