<?xml version="1.0" encoding="UTF-8" ?>
<!-- 2D dam break: a water column of width a = 1 m and height 2a against the left wall of a
     5 m x 3 m tank (Martin & Moyce 1952, n^2 = 2; the measured front reaches x = 4.11 a, so the
     tank is longer than GenCase's 4 m example). dp = 0.01 m: 100 particles across the column. -->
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
            <coefh value="1.0" comment="h = coefh * sqrt(2 dp^2) in 2D" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.01" units_comment="metres (m)">
                <pointmin x="-1" y="0" z="-1" />
                <pointmax x="5.5" y="0" z="3.5" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="1" y="2" z="2" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <layers vdp="0,1,2" comment="walls three particles thick: the dynamic boundary condition needs them" />
                        <point x="0" y="-1" z="0" />
                        <size x="5" y="2" z="3" />
                    </drawbox>
                    <shapeout file="Tank" />
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="1 Verlet, 2 Symplectic" />
            <parameter key="Kernel" value="2" comment="1 cubic spline, 2 Wendland" />
            <parameter key="ViscoTreatment" value="1" comment="1 artificial" />
            <parameter key="Visco" value="0.02" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="2" comment="Fourtakas" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="Boundary" value="1" comment="1 DBC, 2 mDBC (bench/runtime_error.py compares them)" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="TimeMax" value="1.5" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" units_comment="seconds" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
