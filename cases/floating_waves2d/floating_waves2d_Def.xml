<?xml version="1.0" encoding="UTF-8" ?>
<!-- 2D floating box in flap-made waves, the experiment of Hadzic, Hennig, Peric & Xing-Kaeding
     (2005) (README.md; reference/experiment.tsv). A flap hinged on the bed at x = 0 follows the
     measured angle signal flap_angle.dat; the waves run over water 0.4 m deep, meet a box 0.10 m
     wide and 0.05 m high of relative density 0.68 at x = 2.06 m, and break on a 1:10 beach that
     starts at x = 4 m. Wave probes at x = 1.16 and 2.66 m.
     The walls' particles lie on the lattice planes x = 0 and z = 0 and the water starts one dp
     from them, so the water's particles tile x, z >= dp/2: the flume is the experiment's moved
     by dp/2 in x and z. The body's particles tile the experiment's box moved likewise (centres
     from (2.06 + dp, 0.37 + dp), 10 x 5 at dp 0.01), so its mass and the water it displaces
     are the box's at any dp that divides 0.05 m; tests/validation/floating_waves.py moves the
     body's box with dp. -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <hswl value="0" auto="true" units_comment="metres (m)" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" units_comment="m/s" />
            <coefsound value="15" comment="cs = 15 sqrt(g hswl) = 29 m/s: Mach 0.05 for the breaking front's 1.5 m/s" />
            <speedsound value="0" auto="true" units_comment="m/s" />
            <coefh value="1.2" comment="h = 1.2 sqrt(2) dp, as DualSPHysics's case" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.01" units_comment="metres (m)">
                <pointmin x="-0.4" y="0" z="-0.1" />
                <pointmax x="9.6" y="0" z="0.8" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="10" comment="the flap: three layers behind its wet face at x = 0, drawn before the bed, which takes its foot row back" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.025" y="-1" z="0" />
                        <size x="0.025" y="2" z="0.6" />
                    </drawbox>
                    <setmkbound mk="0" comment="the flat bed, three layers below z = 0" />
                    <drawbox>
                        <boxfill>bottom</boxfill>
                        <layers vdp="0,1,2" />
                        <point x="-0.3" y="-1" z="0" />
                        <size x="4.3" y="2" z="0.5" />
                    </drawbox>
                    <move x="4" y="0" z="0" comment="the 1:10 beach: a slab 0.04 m thick under the slope through (4, 0), to x = 9.5" />
                    <rotate ang="-5.710593137499643" x="0" y="1" z="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.05" y="-1" z="-0.04" />
                        <size x="5.58" y="2" z="0.04" />
                    </drawbox>
                    <matrixreset />
                    <setmkbound mk="50" />
                    <drawbox comment="the body: particle centres from (2.07, 0.38), 10 x 5 at dp 0.01">
                        <boxfill>solid</boxfill>
                        <point x="2.07" y="-1" z="0.38" />
                        <size x="0.09" y="2" z="0.04" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <fillbox x="1" y="0" z="0.2">
                        <modefill>void</modefill>
                        <point x="0" y="-1" z="0" />
                        <size x="9.5" y="2" z="0.4" />
                    </fillbox>
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="50" relativeweight="0.68" />
        </floatings>
        <motion>
            <objreal ref="10">
                <begin mov="1" start="0" />
                <mvrotfile id="1" duration="100" anglesunits="degrees">
                    <file name="flap_angle.dat" />
                    <axisp1 x="0" y="-1" z="0" />
                    <axisp2 x="0" y="1" z="0" />
                </mvrotfile>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <special>
            <gauges>
                <default>
                    <computedt value="0.01" />
                    <outputdt value="0.01" />
                </default>
                <swl name="probe1">
                    <point0 x="1.16" y="0" z="0.2" />
                    <point2 x="1.16" y="0" z="0.6" />
                    <pointdp coefdp="0.25" />
                </swl>
                <swl name="probe2">
                    <point0 x="2.66" y="0" z="0.2" />
                    <point2 x="2.66" y="0" z="0.6" />
                    <pointdp coefdp="0.25" />
                </swl>
            </gauges>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="1 Verlet, 2 Symplectic" />
            <parameter key="Kernel" value="2" comment="1 cubic spline, 2 Wendland" />
            <parameter key="ViscoTreatment" value="1" comment="1 artificial, as DualSPHysics's case" />
            <parameter key="Visco" value="0.01" />
            <parameter key="ViscoBoundFactor" value="0" comment="no viscosity between walls and water, as DualSPHysics's case" />
            <parameter key="DensityDT" value="2" comment="Fourtakas" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="Boundary" value="1" comment="1 DBC" />
            <parameter key="RigidAlgorithm" value="1" />
            <parameter key="FtPause" value="0" />
            <parameter key="TimeMax" value="10.1" units_comment="seconds" comment="the experiment ends at 10 s (probe 1)" />
            <parameter key="TimeOut" value="0.05" units_comment="seconds" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
