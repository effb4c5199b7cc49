<?xml version="1.0" encoding="UTF-8" ?>
<!-- 2D wave flume with irregular waves: the flume, water depth (0.3 m), gauges (x = 1, 2, 3 m)
     and damping zone of waveflume2d_Def.xml, with a piston making a JONSWAP sea (Hs 0.06 m,
     Tp 1.2 s, gamma 3.3, 50 components at equidistant frequencies, seed 11; kp d = 1.07,
     Lp = 1.77 m) for 60 s: over any 48 s window the series has Hm0 = Hs exactly. The generator writes the theoretical linear elevation at each gauge
     (wavemaker_10*.csv) beside the gauges' records; tests/validation/irregular_waves.py
     compares their spectra and Hm0. dp = 0.02 m gives 3 particles per Hs (coarse). -->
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
                <piston_spectrum>
                    <mkbound value="10" />
                    <start value="0" />
                    <duration value="0" />
                    <depth value="0.3" />
                    <pistondir x="1" y="0" z="0" />
                    <spectrum value="jonswap" />
                    <discretization value="regular" />
                    <waveheight value="0.06" />
                    <waveperiod value="1.2" />
                    <peakcoef value="3.3" />
                    <waves value="50" />
                    <randomseed value="11" />
                    <serieini value="0" autofit="true" />
                    <ramptime value="2" />
                    <savemotion time="60" timedt="0.01" xpos="1.0" zpos="-0.15" />
                    <savemotion time="60" timedt="0.01" xpos="2.0" zpos="-0.15" />
                    <savemotion time="60" timedt="0.01" xpos="3.0" zpos="-0.15" />
                </piston_spectrum>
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
            </gauges>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="2" comment="laminar + SPS: water's own viscosity plus the sub-particle-scale eddy viscosity; artificial viscosity 0.01 takes several % of the height per metre" />
            <parameter key="Visco" value="1e-6" comment="kinematic viscosity, m^2/s" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="TimeMax" value="60" />
            <parameter key="Boundary" value="2" comment="mDBC: the water stays against the piston and the bed (docs/WAVES.md: at dp 0.02 the regular waves lose 7-9 % under DBC, under 1.5 % with mDBC)" />
            <parameter key="TimeOut" value="0.5" />
            <simulationdomain>
                <posmin x="default - 0.2" y="default" z="default" />
                <posmax x="default" y="default" z="default + 100%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
