<?xml version="1.0" encoding="UTF-8" ?>
<!-- 3D buoyancy: a sphere of radius 0.08 m and relative density 0.5 in a 0.8 x 0.8 m tank of
     still water 0.25 m deep, its centre starting at the water level (Archimedes: half
     submerged, the cap's depth the radius); dp = 0.02 m (docs/VALIDATION.md, "Floating
     bodies"). -->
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
            <coefh value="1.0" comment="h = coefh * sqrt(3 dp^2) in 3D" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.02" units_comment="metres (m)">
                <pointmin x="-0.5" y="-0.5" z="-0.5" />
                <pointmax x="1.5" y="1.5" z="1" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.8" y="0.8" z="0.25" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawsphere radius="0.08" comment="the body, drawn after the water">
                        <point x="0.4" y="0.4" z="0.26" />
                    </drawsphere>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right | front | back</boxfill>
                        <layers vdp="0,1,2" />
                        <point x="0" y="0" z="0" />
                        <size x="0.8" y="0.8" z="0.5" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="1" rhopbody="500" />
        </floatings>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="1 Verlet, 2 Symplectic" />
            <parameter key="Kernel" value="2" comment="1 cubic spline, 2 Wendland" />
            <parameter key="ViscoTreatment" value="1" comment="1 artificial" />
            <parameter key="Visco" value="0.01" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="2" comment="Fourtakas" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="Boundary" value="1" comment="1 DBC" />
            <parameter key="RigidAlgorithm" value="1" />
            <parameter key="FtPause" value="0" />
            <parameter key="TimeMax" value="3" units_comment="seconds" />
            <parameter key="TimeOut" value="0.02" units_comment="seconds" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
