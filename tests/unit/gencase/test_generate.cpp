// gencase end to end: the run directory, initial density, bad input leaving nothing behind,
// and results independent of the thread count.

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <filesystem>

#include "case/case_reader.hpp"
#include "draw_helpers.hpp"
#include "gencase/generate.hpp"
#include "io/particle_file.hpp"

namespace sph {
namespace {

namespace fs = std::filesystem;

test::CaseText dam_break_2d() {
  test::CaseText t;
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="0"/><size x="1" y="2" z="2"/></drawbox>
    <setmkbound mk="0"/><drawbox><boxfill>bottom | left | right</boxfill><point x="0" y="-1" z="0"/><size x="4" y="2" z="3"/></drawbox>
    <shapeout file="Tank"/>)";
  return t;
}

TEST(Generate, WritesTheRunDirectory) {
  const std::string dir = test::fresh_dir("generate_ok");
  const std::string xml = test::write_text(dir + "/dam_Def.xml", dam_break_2d().str());
  const auto r = gencase::generate_case(xml, dir + "/run");
  EXPECT_TRUE(fs::exists(dir + "/run/case.xml"));
  EXPECT_TRUE(fs::exists(dir + "/run/geometry/Tank_Actual.vtp"));
  ParticleFileHeader h;
  const ParticleArrays a = read_particle_file(dir + "/run/initial.h5", &h);
  EXPECT_EQ(h.dim, 2);
  EXPECT_EQ(h.counts[3], 20000u);
  EXPECT_EQ(h.counts[0], 1001u);
  EXPECT_EQ(a.size(), 21001u);
  EXPECT_DOUBLE_EQ(h.b, r.constants.b);
  EXPECT_DOUBLE_EQ(h.mass_fluid, 1000 * 0.01 * 0.01);
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a.id[i], i);
  // Boundary rows first, then fluid.
  EXPECT_EQ(a.type.front(), static_cast<std::uint8_t>(ParticleType::kFixed));
  EXPECT_EQ(a.type.back(), static_cast<std::uint8_t>(ParticleType::kFluid));
  // Only final names remain.
  for (const auto& e : fs::recursive_directory_iterator(dir + "/run")) {
    EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
  }
  // The resolved case regenerates the same particles.
  const auto again = gencase::generate_case(dir + "/run/case.xml", dir + "/run2");
  EXPECT_EQ(again.constants.cs, r.constants.cs);
  EXPECT_EQ(again.constants.h, r.constants.h);
  EXPECT_EQ(read_particle_file(dir + "/run2/initial.h5").pos, a.pos);
}

TEST(Generate, HydrostaticDensityInTheWaterColumn) {
  const std::string dir = test::fresh_dir("generate_rho");
  const std::string xml = test::write_text(dir + "/dam_Def.xml", dam_break_2d().str());
  const auto r = gencase::generate_case(xml, dir + "/run");
  const ParticleArrays a = read_particle_file(dir + "/run/initial.h5");
  // Fluid z runs from 0.01 (the wall took z = 0) to 2.00; rho = rho0 (1 + rho0 g d / B)^(1/7).
  // Boundary particles under or beside the water (within 2h = 0.028 of a fluid column: the
  // floor up to x = 1.02, the left wall) take the same law; the rest of the tank is at rho0.
  const double b = r.constants.b;
  const double two_h = 2 * r.constants.h;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double x = a.pos[3 * i], z = a.pos[3 * i + 2];
    if (a.type[i] != 3) {
      const bool beside_water = x <= 1.0 + two_h + 1e-9 && z < 2.005;
      if (!beside_water) {
        EXPECT_FLOAT_EQ(a.rho[i], 1000.0f) << "x " << x << " z " << z;
        continue;
      }
    }
    const double depth = 2.005 - z;  // the surface half a spacing above the top particle
    const double expected = 1000 * std::pow(1 + 1000 * 9.81 * depth / b, 1.0 / 7);
    ASSERT_NEAR(a.rho[i], expected, 1e-4 * expected) << "particle " << i;
  }
  // At the bottom the pressure B((rho/rho0)^7 - 1) is rho0 g depth within float rounding.
  double bottom_rho = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.type[i] == 3 && std::abs(a.pos[3 * i + 2] - 0.01) < 1e-9) bottom_rho = a.rho[i];
  }
  EXPECT_NEAR(b * (std::pow(bottom_rho / 1000, 7) - 1), 1000 * 9.81 * 1.995,
              0.01 * 1000 * 9.81 * 1.995);
}

TEST(Generate, ConstantDensityWhenAsked) {
  const std::string dir = test::fresh_dir("generate_rho1");
  auto t = dam_break_2d();
  t.constants_extra = R"(<rhopgradient value="1"/>)";
  gencase::generate_case(test::write_text(dir + "/c_Def.xml", t.str()), dir + "/run");
  for (float rho : read_particle_file(dir + "/run/initial.h5").rho) ASSERT_EQ(rho, 1000.0f);
}

TEST(Generate, SameParticlesForOneAndTwoThreads) {
  test::CaseText t;
  t.pointmin = R"(x="-0.05" y="-0.05" z="-0.05")";
  t.pointmax = R"(x="0.6" y="0.4" z="0.5")";
  t.dp = "0.01";
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0"/><size x="0.3" y="0.3" z="0.2"/></drawbox>
    <setmkfluid mk="1"/><drawsphere radius="0.07"><point x="0.4" y="0.2" z="0.3"/></drawsphere>
    <setmkbound mk="0"/><drawbox><boxfill>bottom | left | right | front | back</boxfill><point x="0" y="0" z="0"/><size x="0.55" y="0.35" z="0.45"/></drawbox>)";
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = test::draw(t);
  omp_set_num_threads(2);
  const auto two = test::draw(t);
  omp_set_num_threads(before);
  EXPECT_EQ(one.p.arrays.pos, two.p.arrays.pos);
  EXPECT_EQ(one.p.arrays.mk, two.p.arrays.mk);
  EXPECT_EQ(one.p.arrays.id, two.p.arrays.id);
  EXPECT_GT(one.fluid(), 0u);
}

/// Expects generate_case to fail with an InputError containing `words` and to leave no
/// initial.h5 (nor any temporary file) in the run directory.
void expect_rejected(const test::CaseText& t, const std::string& words) {
  const std::string dir = test::fresh_dir("generate_bad");
  const std::string xml = test::write_text(dir + "/bad_Def.xml", t.str());
  try {
    gencase::generate_case(xml, dir + "/run");
    ADD_FAILURE() << "accepted; expected: " << words;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir + "/run/initial.h5"));
  EXPECT_FALSE(fs::exists(dir + "/run/case.xml"));
}

TEST(Generate, ShapeOutsideTheDomainIsAnError) {
  auto t = dam_break_2d();
  t.mainlist +=
      R"(<setmkbound mk="1"/><drawbox><boxfill>solid</boxfill><point x="10" y="-1" z="0"/><size x="1" y="2" z="1"/></drawbox>)";
  expect_rejected(t, "outside the domain");
}

TEST(Generate, FluidShapeWithoutParticlesIsAnError) {
  auto t = dam_break_2d();
  t.mainlist +=
      R"(<setmkfluid mk="1"/><drawsphere radius="0.001"><point x="2.005" y="0" z="1.005"/></drawsphere>)";
  expect_rejected(t, "takes no lattice node");
}

TEST(Generate, FloatingBodyMassCentreAndInertiaFromItsParticles) {
  // A solid box of 21 x 11 nodes (dp 0.01) in the water, of density 500: mass rhopbody dp^2
  // n, centre the box's, inertia about y that of the solid box the particles stand for,
  // M (W^2 + H^2) / 12 with W = 21 dp and H = 11 dp (each particle a cube of side dp).
  const std::string dir = test::fresh_dir("generate_floating");
  auto t = dam_break_2d();
  t.mainlist +=
      R"(<setmkbound mk="3"/><drawbox><boxfill>solid</boxfill><point x="0.4" y="-1" z="1.2"/><size x="0.2" y="2" z="0.1"/></drawbox>)";
  t.casedef_extra = R"(<floatings><floating mkbound="3" rhopbody="500"/></floatings>)";
  const std::string xml = test::write_text(dir + "/f_Def.xml", t.str());
  const auto r = gencase::generate_case(xml, dir + "/run");
  ASSERT_EQ(r.floatings.size(), 1u);
  const gencase::FloatingBody& b = r.floatings[0];
  EXPECT_EQ(b.count, 231u);
  EXPECT_EQ(r.counts[static_cast<int>(ParticleType::kFloating)], 231u);
  EXPECT_NEAR(b.masspart, 500 * 1e-4, 1e-15);
  EXPECT_NEAR(b.massbody, 231 * 500 * 1e-4, 1e-12);
  EXPECT_NEAR(b.center.x, 0.5, 1e-12);
  EXPECT_NEAR(b.center.z, 1.25, 1e-12);
  const double w = 0.21, h = 0.11;
  EXPECT_NEAR(b.inertia[4], b.massbody * (w * w + h * h) / 12, 1e-12);
  // The run directory's case.xml holds the values, and the solver reads them back exactly.
  const CaseDef c = read_case(XmlDoc::load(dir + "/run/case.xml"));
  ASSERT_EQ(c.floatings.size(), 1u);
  EXPECT_EQ(*c.floatings[0].massbody, b.massbody);
  EXPECT_EQ(*c.floatings[0].masspart, b.masspart);
  EXPECT_EQ(c.floatings[0].center->z, b.center.z);
  EXPECT_EQ((*c.floatings[0].inertia)[4], b.inertia[4]);
  // Given values are kept.
  t.casedef_extra =
      R"(<floatings><floating mkbound="3"><massbody value="7"/><center x="0.45" y="0" z="1.2"/></floating></floatings>)";
  const auto given =
      gencase::generate_case(test::write_text(dir + "/g_Def.xml", t.str()), dir + "/run_given");
  EXPECT_EQ(given.floatings[0].massbody, 7);
  EXPECT_EQ(given.floatings[0].masspart, 7.0 / 231);
  EXPECT_EQ(given.floatings[0].center.x, 0.45);
}

TEST(Generate, FloatingBodyWithoutParticlesIsAnError) {
  auto t = dam_break_2d();
  t.casedef_extra = R"(<floatings><floating mkbound="5" rhopbody="500"/></floatings>)";
  expect_rejected(t, "has no particles");
}

TEST(Generate, FloatingMassesThatDisagreeAreAnError) {
  auto t = dam_break_2d();
  t.mainlist +=
      R"(<setmkbound mk="3"/><drawbox><boxfill>solid</boxfill><point x="0.4" y="-1" z="1.2"/><size x="0.2" y="2" z="0.1"/></drawbox>)";
  t.casedef_extra =
      R"(<floatings><floating mkbound="3"><massbody value="7"/><masspart value="1"/></floating></floatings>)";
  expect_rejected(t, "give one of <massbody> and <masspart>");
}

TEST(Generate, CaseWithoutFluidIsAnError) {
  test::CaseText t;
  t.mainlist =
      R"(<setmkbound mk="0"/><drawbox><boxfill>bottom</boxfill><point x="0" y="-1" z="0"/><size x="1" y="2" z="1"/></drawbox>)";
  expect_rejected(t, "no fluid particles");
}

TEST(Generate, DrawingWithoutMkIsAnError) {
  test::CaseText t;
  t.mainlist =
      R"(<drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="0"/><size x="1" y="2" z="1"/></drawbox>)";
  expect_rejected(t, "nothing selected to draw with");
}

TEST(Generate, UnknownCommandIsNotSupported) {
  test::CaseText t;
  t.mainlist = R"(<setmkfluid mk="0"/><drawcone radius="1"/>)";
  expect_rejected(t, "not a mainlist command");
}

TEST(Generate, KnownButUnbuiltCommandIsNotSupportedYet) {
  test::CaseText t;
  t.mainlist = R"(<setmkfluid mk="0"/><drawpyramid/>)";
  expect_rejected(t, "not supported yet");
}

TEST(Generate, MisspeltCommandAttributeIsReported) {
  test::CaseText t;
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawcylinder radius="0.1" msk="1"><point x="0" y="0" z="0"/><point x="0" y="0" z="1"/></drawcylinder>)";
  expect_rejected(t, "attribute 'msk' of <drawcylinder> is not supported");
}

TEST(Generate, MkOutOfRange) {
  test::CaseText t;
  t.mainlist = R"(<setmkfluid mk="9"/>)";
  expect_rejected(t, "outside 0..8");
}

TEST(Generate, UnreadableStlIsAnError) {
  const std::string dir = test::fresh_dir("generate_badstl");
  test::write_text(dir + "/garbage.stl",
                   "solid x\n facet normal 0 0 1\n outer loop\n vertex 1 2\n");
  test::CaseText t;
  t.mainlist = R"(<setmkfluid mk="0"/><drawfilestl file="garbage.stl" autofill="true"/>)";
  const std::string xml = test::write_text(dir + "/bad_Def.xml", t.str());
  EXPECT_THROW(gencase::generate_case(xml, dir + "/run"), InputError);
  EXPECT_FALSE(fs::exists(dir + "/run/initial.h5"));
}

}  // namespace
}  // namespace sph
