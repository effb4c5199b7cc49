<?xml version="1.0" encoding="UTF-8" ?>
<!-- SPHERIC benchmark Test 2 (Kleefsman et al. 2005, MARIN): a 3D dam break hitting a box
     obstacle. Tank 3.22 x 1 x 1 m (open top), water column x in [1.992, 3.22], 0.55 m high,
     obstacle 0.161 x 0.403 x 0.161 m. dp = 0.02 m runs on a workstation; halve it for accuracy. -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <hswl value="0" auto="true" units_comment="metres (m)" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" units_comment="m/s" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" units_comment="m/s" />
            <coefh value="1.0" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.02" units_comment="metres (m)">
                <pointmin x="-0.1" y="-0.1" z="-0.1" />
                <pointmax x="3.4" y="1.2" z="1.5" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.992" y="0" z="0" />
                        <size x="1.228" y="1" z="0.55" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right | front | back</boxfill>
                        <layers vdp="0,1,2" comment="walls three particles thick: the dynamic boundary condition needs them under a still water load" />
                        <point x="0" y="0" z="0" />
                        <size x="3.22" y="1" z="1" />
                    </drawbox>
                    <shapeout file="Tank" />
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.6635" y="0.2955" z="0" />
                        <size x="0.161" y="0.403" z="0.161" />
                    </drawbox>
                    <shapeout file="Obstacle" />
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="1 Verlet, 2 Symplectic" />
            <parameter key="VerletSteps" value="40" />
            <parameter key="Kernel" value="2" comment="1 cubic spline, 2 Wendland" />
            <parameter key="ViscoTreatment" value="1" comment="1 artificial" />
            <parameter key="Visco" value="0.02" comment="closest at H1 of the three models tried at dp 0.02; 0.1 holds the front back, laminar + SPS throws more water into the air (docs/VALIDATION.md)" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="2" comment="Fourtakas" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="Boundary" value="2" comment="mDBC: the boundary takes the fluid's pressure at the walls, so the water stays against them (docs/VALIDATION.md: P1 3.5 times too high under DBC, 1.7 under mDBC at dp 0.02)" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtFixed" value="0" />
            <parameter key="DtFixedFile" value="NONE" />
            <parameter key="DtAllParticles" value="0" />
            <parameter key="TimeMax" value="6" units_comment="seconds" />
            <parameter key="TimeOut" value="0.02" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
