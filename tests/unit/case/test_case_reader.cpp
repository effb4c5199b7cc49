// Reading the case XML subset: constants, lattice, parameters, simulation domain, motion.

#include <gtest/gtest.h>

#include "case/case_reader.hpp"
#include "support/case_text.hpp"

namespace sph {
namespace {

CaseDef read_text(const std::string& xml) {
  return read_case(XmlDoc::parse(xml, "test.xml"));
}

TEST(CaseReader, ReadsConstantsAndLattice) {
  test::CaseText t;
  const CaseDef c = read_text(t.str());
  EXPECT_EQ(c.dim(), 2);
  EXPECT_DOUBLE_EQ(c.lattice.dp, 0.01);
  EXPECT_EQ(c.lattice.pointmin, (Vec3{-1, 0, -1}));
  EXPECT_EQ(c.lattice.pointref, c.lattice.pointmin);  // no <pointref>: anchored at pointmin
  EXPECT_DOUBLE_EQ(c.constants.rhop0, 1000);
  EXPECT_DOUBLE_EQ(c.constants.gamma, 7);
  EXPECT_TRUE(c.constants.hswl.automatic);
  EXPECT_TRUE(c.constants.speedsound.automatic);
  ASSERT_TRUE(c.constants.coefh.has_value());
  EXPECT_DOUBLE_EQ(*c.constants.coefh, 1.0);
  EXPECT_EQ(c.mkbound_count, 240);
  EXPECT_EQ(c.mkfluid_count, 9);
  EXPECT_EQ(c.constants.rhopgradient, 2);
}

TEST(CaseReader, ThreeDimensionalWhenYHasExtent) {
  test::CaseText t;
  t.pointmax = R"(x="1" y="1" z="1")";
  EXPECT_EQ(read_text(t.str()).dim(), 3);
}

TEST(CaseReader, ReadsParametersWithDefaults) {
  test::CaseText t;
  t.parameters =
      R"(<parameter key="StepAlgorithm" value="1"/><parameter key="VerletSteps" value="30"/>
    <parameter key="Kernel" value="1"/><parameter key="Visco" value="0.1"/>
    <parameter key="DensityDT" value="2"/><parameter key="TimeMax" value="1.6"/>
    <parameter key="TimeOut" value="0.01"/><parameter key="MinFluidStop" value="0.25"/>
    <parameter key="#Shifting" value="3" comment="commented out by the format's # convention"/>)";
  const Parameters p = read_text(t.str()).parameters;
  EXPECT_EQ(p.step_algorithm, 1);
  EXPECT_EQ(p.verlet_steps, 30);
  EXPECT_EQ(p.kernel, 1);
  EXPECT_DOUBLE_EQ(p.visco, 0.1);
  EXPECT_EQ(p.density_dt, 2);
  EXPECT_DOUBLE_EQ(p.time_max, 1.6);
  EXPECT_DOUBLE_EQ(p.parts_out_max, 0.75);  // MinFluidStop 0.25: stop when a quarter is left
  EXPECT_EQ(p.shifting, 0);
  EXPECT_DOUBLE_EQ(p.rhop_out_min, 700);  // default
  EXPECT_DOUBLE_EQ(p.rhop_out_max, 1300);
  EXPECT_EQ(p.given.count("#Shifting"), 0u);
}

TEST(CaseReader, SimulationDomainValues) {
  test::CaseText t;
  t.execution_extra = "";
  t.parameters += R"(<simulationdomain><posmin x="default" y="default - 0.5" z="-2"/>
    <posmax x="default + 10%" y="default+0.25" z="default + 50%"/></simulationdomain>)";
  const SimulationDomain d = read_text(t.str()).domain;
  EXPECT_TRUE(d.posmin[0].relative);
  EXPECT_DOUBLE_EQ(d.posmin[0].offset, 0);
  EXPECT_DOUBLE_EQ(d.posmin[1].offset, -0.5);
  EXPECT_FALSE(d.posmin[2].relative);
  EXPECT_DOUBLE_EQ(d.posmin[2].absolute, -2);
  EXPECT_TRUE(d.posmax[0].percent);
  EXPECT_DOUBLE_EQ(d.posmax[0].offset, 0.1);
  EXPECT_DOUBLE_EQ(d.posmax[1].offset, 0.25);
  EXPECT_DOUBLE_EQ(d.posmax[2].resolve(1.0, 2.0), 2.0);  // 1 + 50% of 2
}

TEST(CaseReader, MotionObjectsMarkMovingBoundaries) {
  test::CaseText t;
  t.casedef_extra = R"(<motion><objreal ref="3"><begin mov="1" start="0"/>
    <mvrect id="1" duration="1"><vel x="1" y="0" z="0"/></mvrect></objreal></motion>)";
  const CaseDef c = read_text(t.str());
  ASSERT_EQ(c.motions.size(), 1u);
  EXPECT_TRUE(c.is_moving_bound(3));
  EXPECT_FALSE(c.is_moving_bound(0));
}

TEST(CaseReader, CommentedOutElementsAndTextAreSkipped) {
  test::CaseText t;
  t.constants_extra = R"(<_unknownthing value="1"/>)";
  t.parameters =
      R"(<parameter key="TimeMax" value="1"/> % a note between elements, as in DualSPHysics examples
                    <parameter key="TimeOut" value="0.1"/><_parameter key="Nonsense" value="x"/>)";
  EXPECT_NO_THROW(read_text(t.str()));
}

TEST(CaseReader, HdpGivesTheSmoothingLength) {
  test::CaseText t;
  const std::string from = R"(<coefh value="1.0"/>)";
  std::string c = t.constants;
  c.replace(c.find(from), from.size(), R"(<hdp value="1.5"/>)");
  t.constants = c;
  const CaseDef cd = read_text(t.str());
  ASSERT_TRUE(cd.constants.hdp.has_value());
  const ResolvedConstants r = resolve_constants(cd, {true, 1.0, 0.0});
  EXPECT_DOUBLE_EQ(r.h, 1.5 * 0.01);
}

}  // namespace
}  // namespace sph
