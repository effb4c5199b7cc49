// mDBC normals from the drawn lattice: the mirror of each boundary particle in the boundary
// surface, dp/2 beyond the last boundary layer, on flat walls, in corners and around a closed
// obstacle; only with Boundary 2.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "draw_helpers.hpp"
#include "gencase/generate.hpp"
#include "io/particle_file.hpp"

namespace sph {
namespace {

constexpr const char* kMdbc = R"(<parameter key="Boundary" value="2"/>)";

/// A 2D tank 1 x 1 with walls three layers thick (outwards), water 0.4 deep, at dp 0.02.
test::CaseText tank_2d() {
  test::CaseText t;
  t.dp = "0.02";
  t.pointmin = R"(x="-0.2" y="0" z="-0.2")";
  t.pointmax = R"(x="1.2" y="0" z="1.2")";
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="0"/><size x="1" y="2" z="0.4"/></drawbox>
    <setmkbound mk="0"/><drawbox><boxfill>bottom | left | right</boxfill><layers vdp="0,1,2"/><point x="0" y="-1" z="0"/><size x="1" y="2" z="1"/></drawbox>)";
  t.parameters += kMdbc;
  return t;
}

/// The normal, in units of dp, of the boundary particle at (x, z).
std::array<double, 3> normal_at(const ParticleArrays& a, double dp, double x, double y, double z) {
  for (std::size_t r = 0; r < a.size(); ++r) {
    if (a.type[r] == 3) continue;
    if (std::abs(a.pos[3 * r] - x) < 1e-9 && std::abs(a.pos[3 * r + 1] - y) < 1e-9 &&
        std::abs(a.pos[3 * r + 2] - z) < 1e-9)
      return {a.normal[3 * r] / dp, a.normal[3 * r + 1] / dp, a.normal[3 * r + 2] / dp};
  }
  ADD_FAILURE() << "no boundary particle at " << x << " " << y << " " << z;
  return {};
}

void expect_normal(const std::array<double, 3>& n, double x, double y, double z) {
  EXPECT_NEAR(n[0], x, 1e-5);
  EXPECT_NEAR(n[1], y, 1e-5);
  EXPECT_NEAR(n[2], z, 1e-5);
}

TEST(Normals, FlatWallsGiveTwiceTheDistanceToTheSurfaceAndCornersPointToTheCorner) {
  const std::string dir = test::fresh_dir("normals_2d");
  const auto r =
      gencase::generate_case(test::write_text(dir + "/t_Def.xml", tank_2d().str()), dir + "/run");
  EXPECT_TRUE(r.mdbc);
  EXPECT_TRUE(std::filesystem::exists(dir + "/run/geometry/Normals.vtp"));  // for ParaView
  const ParticleArrays a = read_particle_file(dir + "/run/initial.h5");
  ASSERT_EQ(a.normal.size(), 3 * a.size());
  const double dp = 0.02;
  // Floor, layers 0 1 2 below the face z = 0: 2 (k + 1/2) dp upwards.
  expect_normal(normal_at(a, dp, 0.5, 0, 0), 0, 0, 1);
  expect_normal(normal_at(a, dp, 0.5, 0, -0.02), 0, 0, 3);
  expect_normal(normal_at(a, dp, 0.5, 0, -0.04), 0, 0, 5);
  // Left and right walls, above the water too (the air of the tank is wet: water goes there).
  expect_normal(normal_at(a, dp, -0.04, 0, 0.3), 5, 0, 0);
  expect_normal(normal_at(a, dp, 1.0, 0, 0.8), -1, 0, 0);
  // The corner nodes: to the corner of the wet region (dp/2, dp/2).
  expect_normal(normal_at(a, dp, 0, 0, 0), 1, 0, 1);
  expect_normal(normal_at(a, dp, -0.02, 0, -0.02), 3, 0, 3);
  expect_normal(normal_at(a, dp, 1.02, 0, 0), -3, 0, 1);
  // The top of the inner face is a convex corner (air above, water side beside it): its ghost
  // node is its mirror image through the corner.
  expect_normal(normal_at(a, dp, 0, 0, 1.0), 1, 0, 1);
  // Fluid rows carry zero.
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a.type[k] == 3) {
      ASSERT_EQ(a.normal[3 * k] * a.normal[3 * k] + a.normal[3 * k + 2] * a.normal[3 * k + 2],
                0.0f);
    }
  }
  // Without Boundary 2 there are no normals.
  test::CaseText dbc = tank_2d();
  dbc.parameters.erase(dbc.parameters.find(kMdbc));
  const auto r2 =
      gencase::generate_case(test::write_text(dir + "/d_Def.xml", dbc.str()), dir + "/dbc");
  EXPECT_FALSE(r2.mdbc);
  EXPECT_TRUE(read_particle_file(dir + "/dbc/initial.h5").normal.empty());
}

TEST(Normals, WallsThinnerThanTheKernelSupportAreCounted) {
  // At coefh 1 in 2D, 2h = 2.83 dp: a fluid particle dp/2 off the surface needs two boundary
  // layers behind the wall's face (ceil(2h/dp - 3/2)); the three-layer tank has them on every
  // face the water can reach but the two tips of its outer layers, which stand a spacing above
  // the next layer at the walls' tops with air beside them; a one-layer tank lacks them all
  // along, and gencase warns for it.
  const std::string dir = test::fresh_dir("normals_thin");
  const auto thick =
      gencase::generate_case(test::write_text(dir + "/t_Def.xml", tank_2d().str()), dir + "/thick");
  EXPECT_EQ(thick.normals.layers_needed, 2);
  EXPECT_EQ(thick.normals.thin_wall, 2u);
  test::CaseText one = tank_2d();
  one.mainlist.erase(one.mainlist.find(R"(<layers vdp="0,1,2"/>)"), 21);
  const auto thin =
      gencase::generate_case(test::write_text(dir + "/o_Def.xml", one.str()), dir + "/thin");
  EXPECT_GT(thin.normals.thin_wall, 100u);  // the floor and both walls
  bool warned = false;
  for (const std::string& w : thin.warnings)
    warned = warned || w.find("fewer than 2 boundary layers") != std::string::npos;
  EXPECT_TRUE(warned);
}

/// A 2D flume at dp 0.01 (nodes on multiples of dp): water 0.3 deep from x = 0.02, a bed of three
/// layers from x = -0.3, and a piston (mkbound 10, moving) five nodes thick at x = -0.04 ... 0,
/// drawn after the bed from z = `foot`, or before it from z = 0 (`before_bed`).
test::CaseText flume_2d(const char* foot, bool before_bed) {
  test::CaseText t;
  t.dp = "0.01";
  t.pointmin = R"(x="-0.5" y="0" z="-0.5")";
  t.pointmax = R"(x="1.5" y="0" z="1")";
  const std::string water =
      R"(<setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0.02" y="-1" z="0"/><size x="0.98" y="2" z="0.3"/></drawbox>)";
  const std::string bed =
      R"(<setmkbound mk="0"/><drawbox><boxfill>bottom | right</boxfill><layers vdp="0,1,2"/><point x="-0.3" y="-1" z="0"/><size x="1.3" y="2" z="0.6"/></drawbox>)";
  const std::string piston =
      std::string(
          R"(<setmkbound mk="10"/><drawbox><boxfill>solid</boxfill><point x="-0.04" y="-1" z=")") +
      foot + R"("/><size x="0.04" y="2" z="0.58"/></drawbox>)";
  t.mainlist = before_bed ? water + piston + bed : water + bed + piston;
  t.casedef_extra =
      R"(<motion><objreal ref="10"><begin mov="1" start="0"/><mvrect id="1" duration="1"><vel x="0.1" y="0" z="0"/></mvrect></objreal></motion>)";
  t.parameters += kMdbc;
  return t;
}

TEST(Normals, ASlotBetweenAMovingBodyAndTheBedIsFound) {
  // A piston drawn 0.02 m above the bed (its foot at z = 0.02, the bed's top row at 0) leaves
  // the row z = 0.01 open to the water under it: one node wide, between mkbound 10 (moving) and
  // mkbound 0, the first node at the piston's back x = -0.04: the five nodes under it, nowhere
  // else. The same piston drawn before the bed from z = 0 stands on the bed's top row with no slot.
  const std::string dir = test::fresh_dir("normals_slot");
  const auto slot = gencase::generate_case(
      test::write_text(dir + "/s_Def.xml", flume_2d("0.02", false).str()), dir + "/slot");
  EXPECT_EQ(slot.normals.moving_slot_nodes, 5u);
  EXPECT_EQ(slot.normals.slot_width, 1);
  EXPECT_EQ(slot.normals.slot_mkbound[0], 10);
  EXPECT_EQ(slot.normals.slot_mkbound[1], 0);
  EXPECT_NEAR(slot.normals.slot_at.x, -0.04, 1e-9);
  EXPECT_NEAR(slot.normals.slot_at.z, 0.01, 1e-9);
  bool warned = false;
  for (const std::string& w : slot.warnings)
    warned = warned || (w.find("slots narrower than the kernel support") != std::string::npos &&
                        w.find("moving mkbound 10 and mkbound 0") != std::string::npos &&
                        w.find("(-0.04, 0, 0.01), 1 node wide") != std::string::npos);
  EXPECT_TRUE(warned);
  // Three rows open under a foot at z = 0.04: still narrower than 2h (4.24 dp at coefh 1.5).
  test::CaseText high = flume_2d("0.04", false);
  high.constants.replace(high.constants.find(R"(<coefh value="1.0"/>)"), 20,
                         R"(<coefh value="1.5"/>)");
  const auto wide =
      gencase::generate_case(test::write_text(dir + "/w_Def.xml", high.str()), dir + "/wide");
  EXPECT_EQ(wide.normals.slot_width, 3);
  EXPECT_EQ(wide.normals.moving_slot_nodes, 15u);
  const auto sealed = gencase::generate_case(
      test::write_text(dir + "/b_Def.xml", flume_2d("0", true).str()), dir + "/sealed");
  EXPECT_EQ(sealed.normals.moving_slot_nodes, 0u);
  for (const std::string& w : sealed.warnings)
    EXPECT_EQ(w.find("slots narrower"), std::string::npos) << w;
}

TEST(Normals, TheBedUnderAMovingBodyFacesTheWaterItWillMeet) {
  // The sealed piston stands on the bed's top row over x = -0.04 .. 0. The piston moves off
  // those nodes, so to the bed they are wet: the five bed particles under it face up, as the
  // rest of the bed does (taking the piston as solid, they would face its front, behind it
  // or down through the bed, and their ghost nodes would lie far off in the water or under
  // the bed once the piston has gone). The piston's own particles still see the bed as solid:
  // its front faces +x, its foot row gets no downward part.
  const std::string dir = test::fresh_dir("normals_under_piston");
  gencase::generate_case(test::write_text(dir + "/p_Def.xml", flume_2d("0", true).str()),
                         dir + "/run");
  const ParticleArrays a = read_particle_file(dir + "/run/initial.h5");
  const double dp = 0.01;
  for (double x : {-0.04, -0.03, -0.02, -0.01, 0.0, 0.01})
    expect_normal(normal_at(a, dp, x, 0, 0), 0, 0, 1);
  expect_normal(normal_at(a, dp, -0.02, 0, -0.01), 0, 0, 3);
  expect_normal(normal_at(a, dp, 0.0, 0, 0.01), 1, 0, 0);
  expect_normal(normal_at(a, dp, 0.0, 0, 0.2), 1, 0, 0);
  expect_normal(normal_at(a, dp, -0.01, 0, 0.01), 3, 0, 0);
}

TEST(Normals, AClosedObstacleFacesOutwardsAndItsInsideIsDry) {
  // A 3D tank with a hollow column (faces drawn, inside cut out): its wall particles face the
  // water around it, and the empty nodes inside it, which no water can reach, are not wet
  // (were they, a face particle would be as near the inside as the outside, and the two
  // offsets would cancel).
  test::CaseText t;
  t.dp = "0.05";
  t.pointmin = R"(x="-0.5" y="-0.5" z="-0.5")";
  t.pointmax = R"(x="1.5" y="1.5" z="1.5")";
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0"/><size x="1" y="1" z="0.3"/></drawbox>
    <setmkbound mk="0"/><drawbox><boxfill>bottom | left | right | front | back</boxfill><point x="0" y="0" z="0"/><size x="1" y="1" z="0.6"/></drawbox>
    <setmkvoid/><drawbox><boxfill>solid</boxfill><point x="0.4" y="0.4" z="0"/><size x="0.2" y="0.2" z="0.4"/></drawbox>
    <setmkbound mk="1"/><drawbox><boxfill>top | left | right | front | back</boxfill><point x="0.4" y="0.4" z="0"/><size x="0.2" y="0.2" z="0.4"/></drawbox>)";
  t.parameters += kMdbc;
  const std::string dir = test::fresh_dir("normals_3d");
  const auto r =
      gencase::generate_case(test::write_text(dir + "/t_Def.xml", t.str()), dir + "/run");
  const ParticleArrays a = read_particle_file(dir + "/run/initial.h5");
  const double dp = 0.05;
  expect_normal(normal_at(a, dp, 0.4, 0.5, 0.2), -1, 0, 0);  // column face x = 0.4: towards -x
  expect_normal(normal_at(a, dp, 0.6, 0.5, 0.2), 1, 0, 0);
  expect_normal(normal_at(a, dp, 0.5, 0.6, 0.2), 0, 1, 0);
  expect_normal(normal_at(a, dp, 0.5, 0.5, 0.4), 0, 0, 1);    // its top
  expect_normal(normal_at(a, dp, 0.4, 0.4, 0.4), -1, -1, 1);  // a convex corner: to the corner
  expect_normal(normal_at(a, dp, 0.2, 0.3, 0), 0, 0, 1);      // the tank floor outside it
  expect_normal(normal_at(a, dp, 0.4, 0.5, 0), -1, 0, 1);     // the column's foot: a concave edge
  EXPECT_EQ(r.normals.moving, 0u);
  EXPECT_EQ(r.normals.with_normal, r.counts[0]);
}

}  // namespace
}  // namespace sph
