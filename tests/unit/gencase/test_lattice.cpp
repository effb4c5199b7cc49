// Lattice semantics against GenCase's published counts and against exact node counts.

#include <gtest/gtest.h>

#include <cmath>

#include "draw_helpers.hpp"

namespace sph {
namespace {

using test::CaseText;
using test::draw;

TEST(Lattice, TwoDimensionalDamBreakMatchesGenCase) {
  // GenCase: fluid 1 x 2 drawn solid, then the 4 x 3 tank's bottom|left|right: 20000 + 1001.
  CaseText t;
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="0"/><size x="1" y="2" z="2"/></drawbox>
    <setmkbound mk="0"/><drawbox><boxfill>bottom | left | right</boxfill><point x="0" y="-1" z="0"/><size x="4" y="2" z="3"/></drawbox>)";
  const auto d = draw(t);
  EXPECT_EQ(d.fluid(), 20000u);
  EXPECT_EQ(d.bound(), 1001u);
  EXPECT_EQ(d.by_mk.at(1), 20000u);  // fluid mk = mkfluid + 1
  EXPECT_EQ(d.by_mk.at(10), 1001u);  // bound mk = mkbound + fluidcount + 1
}

TEST(Lattice, ThreeDimensionalDamBreakMatchesGenCase) {
  // DualSPHysics's CaseDambreak; GenCase 5.0 writes fluid mk1 128310, fixed mk10 39993,
  // mk11 2383, mk20 810 (171496 particles).
  CaseText t;
  t.dp = "0.0085";
  t.pointmin = R"(x="-0.05" y="-0.05" z="-0.05")";
  t.pointmax = R"(x="2" y="1" z="1")";
  const std::string building =
      R"(<point x="0.9" y="0.24" z="0"/><size x="0.12" y="0.12" z="0.45"/>)";
  t.mainlist = R"(<setshapemode>dp | bound</setshapemode><setdrawmode mode="full"/>
    <setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0"/><size x="0.4" y="0.67" z="0.3"/></drawbox>
    <setmkbound mk="0"/><drawbox><boxfill>bottom | left | right | front | back</boxfill><point x="0" y="0" z="0"/><size x="1.6" y="0.67" z="0.4"/></drawbox>
    <shapeout file="Box"/>
    <setmkvoid/><drawbox><boxfill>solid</boxfill>)" +
               building + R"(</drawbox>
    <setmkbound mk="1"/><drawbox><boxfill>top | left | right | front | back</boxfill>)" +
               building + R"(</drawbox>
    <setmkbound mk="10"/><drawbox><boxfill>left</boxfill>)" +
               building + R"(</drawbox>
    <shapeout file="Building"/>)";
  const auto d = draw(t);
  EXPECT_EQ(d.by_mk.at(1), 128310u);
  EXPECT_EQ(d.by_mk.at(10), 39993u);
  EXPECT_EQ(d.by_mk.at(11), 2383u);
  EXPECT_EQ(d.by_mk.at(20), 810u);
  EXPECT_EQ(d.p.arrays.size(), 171496u);
  // GenCase: fluid z from 0.0095 to 0.2985 (depth 0.289).
  EXPECT_NEAR(d.p.fluid.fluid_bottom, 0.0095, 1e-12);
  EXPECT_NEAR(d.p.fluid.fluid_top, 0.2985, 1e-12);
}

TEST(Lattice, FrontAndBackFacesOfATwoDimensionalBoxAreOffThePlane) {
  // DualSPHysics's own 2D dam break draws bottom|left|right|front|back with the box spanning
  // y = -1 .. 1: the y faces lie off the plane and take no node.
  CaseText t;
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="0"/><size x="1" y="2" z="2"/></drawbox>
    <setmkbound mk="0"/><drawbox><boxfill>bottom | left | right | front | back</boxfill><point x="0" y="-1" z="0"/><size x="4" y="2" z="3"/></drawbox>)";
  const auto d = draw(t);
  EXPECT_EQ(d.fluid(), 20000u);
  EXPECT_EQ(d.bound(), 1001u);
  // A solid box in face mode is its outline in the plane: 2 x 101 + 2 x 199 nodes.
  t.mainlist =
      R"(<setmkfluid mk="0"/><setdrawmode mode="face"/><drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="0"/><size x="1" y="2" z="2"/></drawbox>)";
  EXPECT_EQ(draw(t).fluid(), 2u * 101u + 2u * 199u);
  // With the box's y end on the plane, its front face is the plane itself.
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawbox><boxfill>front</boxfill><point x="0" y="0" z="0"/><size x="1" y="1" z="1"/></drawbox>)";
  EXPECT_EQ(draw(t).fluid(), 101u * 101u);
}

TEST(Lattice, BoxEndsSnapToTheNearestNodeHalvesUp) {
  // dp 0.01: a box from x 0.05 of size 0.205 covers the nodes 0.05 ... 0.26 (22 nodes).
  CaseText t;
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0.05" y="-1" z="0"/><size x="0.205" y="2" z="0"/></drawbox>)";
  const auto d = draw(t);
  EXPECT_EQ(d.fluid(), 22u);
  EXPECT_NEAR(d.p.lower.x, 0.05, 1e-12);
  EXPECT_NEAR(d.p.upper.x, 0.26, 1e-12);
}

TEST(Lattice, NodeAtPointmaxIsOutsideAsInGenCase) {
  // GenCase holds int((pointmax - pointmin) / dp) nodes per axis: a node exactly at pointmax is
  // out.
  CaseText t;
  t.pointmin = R"(x="0" y="0" z="0")";
  t.pointmax = R"(x="1" y="0" z="1")";
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="0"/><size x="2" y="2" z="2"/></drawbox>)";
  const auto d = draw(t);
  EXPECT_EQ(d.fluid(), 100u * 100u);
}

TEST(Lattice, PointrefAnchorsTheLattice) {
  CaseText t;
  t.pointmin = R"(x="0" y="0" z="0")";
  t.pointmax = R"(x="1" y="0" z="1")";
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="0"/><size x="2" y="2" z="2"/></drawbox>)";
  std::string xml = t.str();
  xml.replace(xml.find("<pointmin"), 0, "<pointref x=\"0.005\" y=\"0\" z=\"0.005\"/>\n");
  const XmlDoc doc = XmlDoc::parse(xml, "t.xml");
  const CaseDef c = read_case(doc);
  gencase::NodeGrid grid(c.lattice, "t.xml");
  gencase::run_mainlist(doc, c, grid);
  const auto p = gencase::collect_particles(grid, c);
  // First node 0.005; int((pointmax - first node) / dp) = int(99.5) = 99 nodes, extending GenCase's
  // int((pointmax - pointmin) / dp) to a lattice anchored off pointmin.
  EXPECT_NEAR(p.lower.x, 0.005, 1e-12);
  EXPECT_NEAR(p.upper.x, 0.985, 1e-12);
  EXPECT_EQ(p.counts[3], 99u * 99u);
}

TEST(Lattice, DrawModesOfABox) {
  // A solid box of 11 x 11 x 11 nodes: full all, solid the 9^3 interior, face the rest.
  auto t = test::cube_domain();
  const std::string box =
      R"(<drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0"/><size x="0.1" y="0.1" z="0.1"/></drawbox>)";
  t.mainlist = R"(<setmkfluid mk="0"/><setdrawmode mode="full"/>)" + box;
  EXPECT_EQ(draw(t).fluid(), 1331u);
  t.mainlist = R"(<setmkfluid mk="0"/><setdrawmode mode="solid"/>)" + box;
  EXPECT_EQ(draw(t).fluid(), 729u);
  t.mainlist = R"(<setmkfluid mk="0"/><setdrawmode mode="face"/>)" + box;
  EXPECT_EQ(draw(t).fluid(), 1331u - 729u);
}

TEST(Lattice, LayersRepeatTheFacesOutwards) {
  // Faces of an 11^3-node box, then of the box grown by 1 dp: a shell 13^3 - 9^3 nodes.
  auto t = test::cube_domain();
  t.mainlist =
      R"(<setmkbound mk="0"/><drawbox><boxfill>all</boxfill><layers vdp="0, 1"/><point x="0" y="0" z="0"/><size x="0.1" y="0.1" z="0.1"/></drawbox>)";
  EXPECT_EQ(draw(t).bound(), 13u * 13u * 13u - 9u * 9u * 9u);
  // Negative values go inwards.
  t.mainlist =
      R"(<setmkbound mk="0"/><drawbox><boxfill>all</boxfill><layers vdp="0,-1"/><point x="0" y="0" z="0"/><size x="0.1" y="0.1" z="0.1"/></drawbox>)";
  EXPECT_EQ(draw(t).bound(), 11u * 11u * 11u - 7u * 7u * 7u);
}

TEST(Lattice, LaterCommandsOverwriteAndVoidErases) {
  auto t = test::cube_domain();
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0"/><size x="0.1" y="0.1" z="0.1"/></drawbox>
    <setmkfluid mk="2"/><drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0"/><size x="0.1" y="0.1" z="0.04"/></drawbox>
    <setmkvoid/><drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0.1"/><size x="0.1" y="0.1" z="0"/></drawbox>)";
  const auto d = draw(t);
  EXPECT_EQ(d.by_mk.at(3), 11u * 11u * 5u);          // z 0 .. 0.04
  EXPECT_EQ(d.by_mk.at(1), 11u * 11u * (11u - 6u));  // z 0.05 .. 0.09; z 0.1 erased
}

TEST(Lattice, RotatedBoxTakesTheRotatedNodes) {
  // 0.1 x 0.2 x 0.05 turned 90 degrees about z: the same nodes as a 0.2 x 0.1 x 0.05 box.
  auto t = test::cube_domain();
  t.mainlist = R"(<setmkfluid mk="0"/><rotate ang="90" x="0" y="0" z="1"/>
    <drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0"/><size x="0.1" y="0.2" z="0.05"/></drawbox>)";
  const auto d = draw(t);
  EXPECT_EQ(d.fluid(), 21u * 11u * 6u);
  EXPECT_NEAR(d.p.lower.x, -0.2, 1e-12);
  EXPECT_NEAR(d.p.upper.y, 0.1, 1e-12);
}

TEST(Lattice, MoveAppliesToLaterShapesUntilMatrixReset) {
  auto t = test::cube_domain();
  t.mainlist = R"(<setmkfluid mk="0"/><move x="0.2" y="0" z="0"/>
    <drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0"/><size x="0.01" y="0.01" z="0.01"/></drawbox>
    <matrixreset/><setmkfluid mk="1"/>
    <drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0"/><size x="0.01" y="0.01" z="0.01"/></drawbox>)";
  const auto d = draw(t);
  EXPECT_EQ(d.by_mk.at(1), 8u);
  EXPECT_EQ(d.by_mk.at(2), 8u);
  EXPECT_NEAR(d.p.upper.x, 0.21, 1e-12);
  EXPECT_NEAR(d.p.lower.x, 0.0, 1e-12);
}

TEST(Lattice, FillboxFloodsTheClosedInterior) {
  // A closed boundary box of 11^3 nodes (all faces), filled from inside: the 9^3 interior.
  auto t = test::cube_domain();
  t.mainlist =
      R"(<setmkbound mk="0"/><drawbox><boxfill>all</boxfill><point x="0" y="0" z="0"/><size x="0.1" y="0.1" z="0.1"/></drawbox>
    <setmkfluid mk="0"/><fillbox x="0.05" y="0.05" z="0.05"><modefill>void</modefill><point x="-0.2" y="-0.2" z="-0.2"/><size x="0.5" y="0.5" z="0.5"/></fillbox>)";
  const auto d = draw(t);
  EXPECT_EQ(d.fluid(), 729u);
  EXPECT_EQ(d.bound(), 1331u - 729u);
}

TEST(Lattice, FillboxIsLimitedByItsBox) {
  auto t = test::cube_domain();
  t.mainlist =
      R"(<setmkfluid mk="0"/><fillbox x="0" y="0" z="0"><modefill>void</modefill><point x="0" y="0" z="0"/><size x="0.04" y="0.02" z="0.01"/></fillbox>)";
  EXPECT_EQ(draw(t).fluid(), 5u * 3u * 2u);
}

}  // namespace
}  // namespace sph
