<?xml version="1.0" encoding="UTF-8" ?>
<!-- Free heave decay (tests/validation/floating_heave.py): a box 0.2 m wide and 0.1 m high of
     relative density 0.5 in water 0.4 m deep, in the middle of a 4 m tank whose outer 1.2 m
     each side are damping zones (the waves the box radiates are absorbed, not sent back).
     Released 0.02 m above its Archimedes position at rest, it heaves with a decaying
     oscillation. The body's particles tile the box at any dp that divides 0.1 m (the script
     moves the body with dp; here dp 0.01: 20 x 10 particles, centres from (1.91, 0.38); the walls' particles lie one dp outside the water's, which tile from -dp/2). -->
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
            <coefh value="1.2" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.01">
                <pointmin x="-0.5" y="0" z="-0.5" />
                <pointmax x="4.5" y="0" z="1" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="4" y="2" z="0.4" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawbox comment="the body, drawn after the water: it takes the water's nodes">
                        <boxfill>solid</boxfill>
                        <point x="1.91" y="-1" z="0.38" />
                        <size x="0.19" y="2" z="0.09" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <layers vdp="0,1,2" />
                        <point x="-0.01" y="-1" z="-0.01" />
                        <size x="4.02" y="2" z="0.8" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="1" relativeweight="0.5" />
        </floatings>
    </casedef>
    <execution>
        <special>
            <damping>
                <dampingzone>
                    <limitmin x="1.2" y="0" z="0" />
                    <limitmax x="0" y="0" z="0" />
                    <overlimit value="1" />
                    <redumax value="10" />
                    <factorxyz x="1" y="1" z="1" />
                </dampingzone>
                <dampingzone>
                    <limitmin x="2.8" y="0" z="0" />
                    <limitmax x="4" y="0" z="0" />
                    <overlimit value="1" />
                    <redumax value="10" />
                    <factorxyz x="1" y="1" z="1" />
                </dampingzone>
            </damping>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="Visco" value="0.01" />
            <parameter key="ViscoBoundFactor" value="0" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Boundary" value="1" />
            <parameter key="RigidAlgorithm" value="1" />
            <parameter key="TimeMax" value="3" />
            <parameter key="TimeOut" value="0.05" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
