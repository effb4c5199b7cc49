<?xml version="1.0" encoding="UTF-8" ?>
<!-- Momentum between a floating body and the water (tests/integration/floating_momentum.py): no
     gravity, a closed tank 1.6 m square full of water at rest, and in its middle a body of the
     water's density (0.2 x 0.1 m) started at 0.1 m/s in x and -0.05 m/s in z. Until the pressure
     waves it sends reach the walls (0.75 m at cs 10 m/s: 0.075 s) nothing outside pushes the
     water or the body, so their total momentum must stay the body's start momentum. -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="0" />
            <rhop0 value="1000" />
            <hswl value="1.6" auto="false" />
            <gamma value="7" />
            <speedsystem value="0.5" auto="false" />
            <coefsound value="20" />
            <speedsound value="10" auto="false" comment="Mach 0.01 for the body's 0.1 m/s" />
            <coefh value="1.0" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.02">
                <pointmin x="-0.1" y="0" z="-0.1" />
                <pointmax x="1.7" y="0" z="1.7" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.02" y="-1" z="0.02" />
                        <size x="1.56" y="2" z="1.56" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawbox comment="the body: 11 x 6 particles, centre (0.8, 0.81)">
                        <boxfill>solid</boxfill>
                        <point x="0.7" y="-1" z="0.75" />
                        <size x="0.2" y="2" z="0.1" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | top | left | right</boxfill>
                        <layers vdp="0,1,2" />
                        <point x="0" y="-1" z="0" />
                        <size x="1.6" y="2" z="1.6" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="1" rhopbody="1000">
                <linearvelini x="0.1" z="-0.05" />
            </floating>
        </floatings>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="Visco" value="0.01" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Boundary" value="1" />
            <parameter key="RigidAlgorithm" value="1" />
            <parameter key="TimeMax" value="0.04" />
            <parameter key="TimeOut" value="0.005" />
        </parameters>
    </execution>
</case>
