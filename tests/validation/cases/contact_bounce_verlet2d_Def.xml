<?xml version="1.0" encoding="UTF-8" ?>
<!-- DEM contact (RigidAlgorithm 2) under Verlet (VerletSteps 10): a block 0.1 m square dropped
     from 0.1 m onto a fixed bed in air; it bounces with the materials' coefficient of
     restitution (0.5). A puddle of water
     at the far end of the bed is the case's fluid (gencase needs one); it never reaches the
     block. dp = 0.01 m. -->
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
            <definition dp="0.01">
                <pointmin x="-0.5" y="0" z="-0.5" />
                <pointmax x="2" y="0" z="1" />
            </definition>
            <commands>
                <mainlist>
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.2" y="-1" z="0" />
                        <size x="0.2" y="2" z="0.05" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.2" y="-1" z="0.11" />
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
            <parameter key="StepAlgorithm" value="1" />
            <parameter key="VerletSteps" value="10" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="Visco" value="0.01" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="RigidAlgorithm" value="2" />
            <parameter key="TimeMax" value="0.6" />
            <parameter key="TimeOut" value="0.05" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 100%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
