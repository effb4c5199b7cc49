<?xml version="1.0" encoding="UTF-8" ?>
<!-- A floating box across ranks in 2D: the small dam break of the rank tests over a pool
     0.2 m deep, in which a box of relative density 0.5 floats until the wave carries it
     (its particles migrate between ranks); Symplectic. -->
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
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.6" y="-1" z="0" />
                        <size x="1.8" y="2" z="0.2" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.1" y="-1" z="0.16" />
                        <size x="0.2" y="2" z="0.1" />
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
        <floatings>
            <floating mkbound="1" rhopbody="500" />
        </floatings>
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
                <force name="force_body">
                    <target mkbound="1" />
                </force>
                <force name="force_tank">
                    <target mkbound="0" />
                    <momentpoint x="0" y="0" z="0" />
                </force>
            </gauges>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="Visco" value="0.02" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="TimeMax" value="0.25" />
            <parameter key="TimeOut" value="0.05" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
