<?xml version="1.0" encoding="UTF-8" ?>
<!-- Floating bodies across ranks in 3D: the small mDBC dam break of the rank tests with two
     floating boxes floating on a pool in its path, one spinning from the start about an axis that is not a
     principal one (the gyroscopic term, the quaternion, the normals turning with the body),
     one with its rotation about x masked and a constant external force; Verlet. -->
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
                <pointmin x="-0.1" y="-0.1" z="-0.1" />
                <pointmax x="1" y="0.5" z="0.6" />
            </definition>
            <commands>
                <mainlist>
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.2" y="0.3" z="0.3" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.2" y="0" z="0" />
                        <size x="0.6" y="0.3" z="0.12" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right | front | back</boxfill>
                        <layers vdp="0,1,2" />
                        <point x="0" y="0" z="0" />
                        <size x="0.8" y="0.3" z="0.4" />
                    </drawbox>
                    <setmkbound mk="2" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.3" y="0.08" z="0.09" />
                        <size x="0.12" y="0.14" z="0.06" />
                    </drawbox>
                    <setmkbound mk="3" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.56" y="0.1" z="0.06" />
                        <size x="0.08" y="0.08" z="0.08" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="2" rhopbody="600">
                <angularvelini x="1.5" y="-2" z="3" />
                <linearvelini x="0.2" y="0" z="0.1" />
            </floating>
            <floating mkbound="3" rhopbody="800">
                <rotationDOF x="0" y="1" z="1" />
                <linearforce x="0" y="0.5" z="0" />
            </floating>
        </floatings>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="1" />
            <parameter key="VerletSteps" value="40" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="Visco" value="0.1" />
            <parameter key="DensityDT" value="1" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="TimeMax" value="0.1" />
            <parameter key="Boundary" value="2" comment="mDBC" />
            <parameter key="TimeOut" value="0.025" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
