<?xml version="1.0" encoding="UTF-8" ?>
<!-- A small 2D dam break for the rank-count tests: a 0.6 m x 1.2 m column in a 2.4 m tank,
     dp 0.02 m (1800 fluid particles), walls three particles thick. -->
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
                <pointmin x="-1" y="0" z="-1" />
                <pointmax x="3" y="0" z="2" />
            </definition>
            <commands>
                <mainlist>
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="0.6" y="2" z="1.2" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <layers vdp="0,1,2" />
                        <point x="0" y="-1" z="0" />
                        <size x="2.4" y="2" z="1.6" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <special>
            <gauges>
                <default>
                    <computedt value="0.01" />
                    <outputdt value="0.01" />
                </default>
                <swl name="level_x0.3">
                    <point0 x="0.3" y="0" z="0.01" />
                    <point2 x="0.3" y="0" z="1.4" />
                    <pointdp coefdp="0.5" />
                </swl>
                <swl name="front">
                    <point0 x="0.02" y="0" z="0.05" />
                    <point2 x="2.3" y="0" z="0.05" />
                </swl>
                <velocity name="vel_x0.5">
                    <point x="0.5" y="0" z="0.1" />
                </velocity>
                <maxz name="top_x0.3">
                    <point0 x="0.3" y="0" z="0" />
                    <height value="1.4" />
                    <distlimit coefdp="1" />
                </maxz>
                <maxz name="top_x0.7">
                    <point0 x="0.7" y="0" z="0" />
                    <height value="1.4" />
                </maxz>
                <flow name="past_x0.65">
                    <point x="0.65" y="0" z="0" />
                    <normal x="1" y="0" z="0" />
                </flow>
                <runup name="tip">
                    <point0 x="0.3" y="0" z="0.05" />
                    <point2 x="2.3" y="0" z="0.05" />
                    <distlimit coefdp="1.5" />
                </runup>
            </gauges>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="Visco" value="0.02" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="TimeMax" value="0.2" />
            <parameter key="TimeOut" value="0.05" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
