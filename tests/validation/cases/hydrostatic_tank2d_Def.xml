<?xml version="1.0" encoding="UTF-8" ?>
<!-- Hydrostatic loads (tests/validation/hydrostatic_force.py): still water in a 2D tank, 1 m
     wide and 0.5 m deep, its bottom and side walls three boundary mk with a force gauge each;
     the script sets dp and Boundary. -->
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
                <pointmin x="-0.1" y="0" z="-0.1" />
                <pointmax x="1.1" y="0" z="1" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="1" y="2" z="0.5" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom</boxfill>
                        <layers vdp="0,1,2" />
                        <point x="0" y="-1" z="0" />
                        <size x="1" y="2" z="0.7" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>left</boxfill>
                        <layers vdp="0,1,2" />
                        <point x="0" y="-1" z="0" />
                        <size x="1" y="2" z="0.7" />
                    </drawbox>
                    <setmkbound mk="2" />
                    <drawbox>
                        <boxfill>right</boxfill>
                        <layers vdp="0,1,2" />
                        <point x="0" y="-1" z="0" />
                        <size x="1" y="2" z="0.7" />
                    </drawbox>
                    <shapeout file="Tank" />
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
            <parameter key="Visco" value="0.01" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="2" comment="Fourtakas" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="Boundary" value="1" comment="1 DBC, 2 mDBC (bench/runtime_error.py compares them)" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtFixed" value="0" />
            <parameter key="DtFixedFile" value="NONE" />
            <parameter key="DtAllParticles" value="0" />
            <parameter key="TimeMax" value="1.5" units_comment="seconds" />
            <parameter key="TimeOut" value="0.5" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 10%" />
            </simulationdomain>
        </parameters>
        <special>
            <gauges>
                <default><computedt value="0.01" /><outputdt value="0.01" /></default>
                <force name="left"><target mkbound="1" /><momentpoint x="0" y="0" z="0" /></force>
                <force name="right"><target mkbound="2" /><momentpoint x="1" y="0" z="0" /></force>
                <force name="bottom"><target mkbound="0" /></force>
                <force name="all"><target mkbound="0-2" /></force>
            </gauges>
        </special>
    </execution>
</case>
