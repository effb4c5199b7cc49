<?xml version="1.0" encoding="UTF-8" ?>
<!-- DEM contact (RigidAlgorithm 2): a block 0.1 m square resting on a bed in air, gravity tilted
     by 30 degrees to stand for a slope of that angle (x along the slope); the block slides: tan 30 deg above the friction coefficient 0.3, x(t) = g (sin theta - mu cos theta) t^2 / 2.
     The puddle at the far end is the case's fluid (gencase needs one). dp = 0.01 m. -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="4.905" y="0" z="-8.49570921112534" />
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
            <definition dp="0.01">
                <pointmin x="-0.5" y="0" z="-0.5" />
                <pointmax x="2" y="0" z="1" />
            </definition>
            <commands>
                <mainlist>
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.25" y="-1" z="0.01" />
                        <size x="0.2" y="2" z="0.05" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.1" y="-1" z="0.01" />
                        <size x="0.1" y="2" z="0.1" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <layers vdp="0,1,2" />
                        <point x="0" y="-1" z="0" />
                        <size x="1.4" y="2" z="0.3" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="1" rhopbody="1000" property="block" />
        </floatings>
        <properties>
            <property name="block">
                <Young_Modulus value="1e8" />
                <PoissonRatio value="0.3" />
                <Restitution_Coefficient value="0.5" />
                <Kfric value="0.3" />
            </property>
            <property name="bed">
                <Young_Modulus value="1e8" />
                <PoissonRatio value="0.3" />
                <Restitution_Coefficient value="0.5" />
                <Kfric value="0.3" />
            </property>
            <links>
                <link mkbound="0" property="bed" />
            </links>
        </properties>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="Visco" value="0.01" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="RigidAlgorithm" value="2" />
            <parameter key="TimeMax" value="0.6" />
            <parameter key="TimeOut" value="0.005" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 100%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
