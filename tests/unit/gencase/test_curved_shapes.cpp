// Cylinders, spheres and STL meshes against exact lattice node counts.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "draw_helpers.hpp"
#include "gencase/shapes.hpp"
#include "gencase/stl_mesh.hpp"

namespace sph {
namespace {

using test::CaseText;
using test::draw;

/// Integer lattice points with i^2 + j^2 + k^2 <= r2 (k only in 3D): the exact node count of
/// a ball of radius sqrt(r2) dp centred on a node.
std::uint64_t ball_nodes(long r2, bool three_d) {
  std::uint64_t n = 0;
  const long r = static_cast<long>(std::sqrt(static_cast<double>(r2))) + 1;
  for (long i = -r; i <= r; ++i)
    for (long j = -r; j <= r; ++j)
      for (long k = three_d ? -r : 0; k <= (three_d ? r : 0); ++k)
        if (i * i + j * j + k * k <= r2) ++n;
  return n;
}

TEST(CurvedShapes, SolidSphereTakesTheNodesInside) {
  auto t = test::cube_domain();
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawsphere radius="0.1"><point x="0" y="0" z="0"/></drawsphere>)";
  EXPECT_EQ(draw(t).fluid(), ball_nodes(100, true));
}

TEST(CurvedShapes, SphereInATwoDimensionalCaseIsADisc) {
  CaseText t;
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawsphere radius="0.2"><point x="1" y="0" z="1"/></drawsphere>)";
  EXPECT_EQ(draw(t).fluid(), ball_nodes(400, false));  // Gauss's circle count for r = 20
}

TEST(CurvedShapes, SolidCylinderIsDiscTimesLength) {
  auto t = test::cube_domain();
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawcylinder radius="0.08"><point x="0" y="0" z="0"/><point x="0" y="0" z="0.2"/></drawcylinder>)";
  EXPECT_EQ(draw(t).fluid(), ball_nodes(64, false) * 21u);
}

TEST(CurvedShapes, CylinderAlongXMatchesCylinderAlongZ) {
  auto t = test::cube_domain();
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawcylinder radius="0.08"><point x="-0.1" y="0" z="0"/><point x="0.1" y="0" z="0"/></drawcylinder>)";
  EXPECT_EQ(draw(t).fluid(), ball_nodes(64, false) * 21u);
}

TEST(CurvedShapes, SphereFaceIsAShellOfOneDp) {
  // The nodes within dp/2 of the surface: about the shell volume 4 pi (R^2 + 1/12) in dp units.
  auto t = test::cube_domain();
  t.mainlist =
      R"(<setmkbound mk="0"/><setdrawmode mode="face"/><drawsphere radius="0.2"><point x="0" y="0" z="0"/></drawsphere>)";
  const double expected = 4 * std::numbers::pi * (400 + 1.0 / 12);
  EXPECT_NEAR(static_cast<double>(draw(t).bound()), expected, 0.02 * expected);
}

TEST(CurvedShapes, CylinderMaskDropsTheCovers) {
  auto t = test::cube_domain();
  const std::string body =
      R"(<point x="0" y="0" z="0"/><point x="0" y="0" z="0.2"/></drawcylinder>)";
  t.mainlist =
      R"(<setmkbound mk="0"/><setdrawmode mode="face"/><drawcylinder radius="0.1">)" + body;
  const auto all = draw(t).bound();
  t.mainlist =
      R"(<setmkbound mk="0"/><setdrawmode mode="face"/><drawcylinder radius="0.1" mask="1 | 2">)" +
      body;
  const auto tube = draw(t).bound();
  // Each cover is a disc of about pi r^2 / dp^2 = 314 nodes.
  EXPECT_NEAR(static_cast<double>(all - tube), 2 * std::numbers::pi * 100,
              0.1 * 2 * std::numbers::pi * 100);
}

class StlFill : public ::testing::Test {
 protected:
  std::string dir_ = test::fresh_dir("stl_fill");
  std::string write_mesh(const std::string& name, const gencase::TriangleMesh& m) {
    const std::string path = dir_ + "/" + name;
    gencase::write_stl_binary(path, m);
    return path;
  }
  test::Drawn draw_stl(const std::string& file, bool autofill) {
    auto t = test::cube_domain();
    t.mainlist = "<setmkfluid mk=\"0\"/><drawfilestl file=\"" + file + "\" autofill=\"" +
                 (autofill ? "true" : "false") + "\"/>";
    return draw(t, dir_ + "/case.xml");
  }
};

TEST_F(StlFill, CubeMeshFillsItsNodes) {
  // A cube from -0.045 to 0.055 (faces between nodes) holds 10^3 nodes.
  gencase::Pen pen;
  gencase::BoxShape box{{-0.045, -0.045, -0.045}, {0.1, 0.1, 0.1}, true, 0};
  write_mesh("cube.stl", gencase::box_surface(pen, box, 0));
  EXPECT_EQ(draw_stl("cube.stl", true).fluid(), 1000u);
}

TEST_F(StlFill, TransformedCubeMesh) {
  gencase::Pen pen;
  gencase::BoxShape box{{-0.045, -0.045, -0.045}, {0.1, 0.1, 0.1}, true, 0};
  write_mesh("cube.stl", gencase::box_surface(pen, box, 0));
  auto t = test::cube_domain();
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawfilestl file="cube.stl" autofill="true"><drawscale x="3" y="3" z="3"/><drawmove x="0.2" y="0" z="0"/></drawfilestl>)";
  const auto d = draw(t, dir_ + "/case.xml");
  // Scaled by 3 about the origin (-0.135 .. 0.165), then moved: 30 nodes each way.
  EXPECT_EQ(d.fluid(), 27000u);
  EXPECT_NEAR(d.p.lower.x, 0.07, 1e-12);
  EXPECT_NEAR(d.p.upper.x, 0.36, 1e-12);
}

TEST_F(StlFill, SphereMeshFillsBetweenInscribedAndTrueBall) {
  gencase::Pen pen;
  write_mesh("sphere.stl", gencase::sphere_surface(pen, {{0, 0, 0}, 0.1}, 0));
  const auto n = draw_stl("sphere.stl", true).fluid();
  // The mesh (24 rings, 48 segments) is inscribed: its inner radius is above R cos(7.5 deg).
  const double inner = 10 * std::cos(std::numbers::pi / 24);
  EXPECT_LE(n, ball_nodes(100, true));
  EXPECT_GE(n, ball_nodes(static_cast<long>(inner * inner), true));
}

TEST_F(StlFill, OpenMeshCannotBeFilled) {
  gencase::Pen pen;
  auto m = gencase::box_surface(pen, {{-0.045, -0.045, -0.045}, {0.1, 0.1, 0.1}, true, 0}, 0);
  m.triangles.pop_back();
  write_mesh("open.stl", m);
  try {
    draw_stl("open.stl", true);
    FAIL() << "an open mesh was filled";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("open.stl"), std::string::npos) << e.what();
  }
  // Without autofill the open surface is drawn as a face.
  EXPECT_GT(draw_stl("open.stl", false).fluid(), 0u);
}

TEST_F(StlFill, MissingStlNamesTheLine) {
  try {
    draw_stl("nowhere.stl", true);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
    EXPECT_GT(e.where().line, 0);
  }
}

}  // namespace
}  // namespace sph
