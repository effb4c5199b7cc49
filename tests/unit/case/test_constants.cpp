// Constant resolution against hand computations (and GenCase's published figures), and the
// resolved case.xml round trip.

#include <gtest/gtest.h>

#include <cmath>

#include "case/case_reader.hpp"
#include "case/case_writer.hpp"
#include "case/parameter_table.hpp"
#include "support/case_text.hpp"

namespace sph {
namespace {

TEST(Constants, TwoDimensionalDamBreakAsGenCase) {
  // dp 0.01, coefh 1, fluid z from 0 to 1.99 above... GenCase reports for its 2D dam break
  // (fluid z 0.01..2.00): depth 1.99, speedsystem 4.41836, cs 88.3672, B 1115537.1429, h
  // 0.014142135624.
  const CaseDef c = read_case(XmlDoc::parse(test::CaseText{}.str(), "t.xml"));
  const ResolvedConstants r = resolve_constants(c, {true, 2.00, 0.01});
  EXPECT_NEAR(r.hswl, 1.99, 1e-12);
  EXPECT_NEAR(r.h, 0.014142135624, 1e-12);
  EXPECT_NEAR(r.speedsystem, 4.41836, 1e-5);
  EXPECT_NEAR(r.cs, 88.3672, 1e-4);
  EXPECT_NEAR(r.b, 1115537.1429, 1e-3);
  EXPECT_DOUBLE_EQ(r.massfluid, 1000 * 0.01 * 0.01);
  EXPECT_DOUBLE_EQ(r.massbound, r.massfluid);
}

TEST(Constants, ThreeDimensionalDamBreakAsGenCase) {
  // GenCase's CaseDambreak: dp 0.0085, fluid z 0.0095..0.2985: depth 0.289, cs 33.6755,
  // B 162005.14286, h 0.014722431864, mass 0.000614125.
  test::CaseText t;
  t.dp = "0.0085";
  t.pointmin = R"(x="-0.05" y="-0.05" z="-0.05")";
  t.pointmax = R"(x="2" y="1" z="1")";
  const CaseDef c = read_case(XmlDoc::parse(t.str(), "t.xml"));
  const ResolvedConstants r = resolve_constants(c, {true, 0.2985, 0.0095});
  EXPECT_NEAR(r.hswl, 0.289, 1e-12);
  EXPECT_NEAR(r.h, 0.014722431864, 1e-12);
  EXPECT_NEAR(r.cs, 33.6755, 1e-4);
  EXPECT_NEAR(r.b, 162005.14286, 1e-3);
  EXPECT_NEAR(r.massfluid, 0.000614125, 1e-15);
}

TEST(Constants, SpeedOfSoundHasAFloorOfTenShallowWaterSpeeds) {
  test::CaseText t;
  std::string c = t.constants;
  c.replace(c.find(R"(<coefsound value="20"/>)"), 23, R"(<coefsound value="5"/>)");
  t.constants = c;
  const ResolvedConstants r =
      resolve_constants(read_case(XmlDoc::parse(t.str(), "t.xml")), {true, 1.0, 0.0});
  EXPECT_NEAR(r.cs, 10 * std::sqrt(9.81), 1e-12);  // max(5 sqrt(g), 10 sqrt(g))
}

TEST(Constants, GivenValuesAreKept) {
  test::CaseText t;
  t.constants =
      R"(<gravity x="0" y="0" z="-9.81"/><rhop0 value="1025"/><hswl value="0.5" auto="false"/>)"
      R"(<gamma value="7"/><coefsound value="10"/><speedsound value="40" auto="false"/>)"
      R"(<coefh value="1.2"/><cflnumber value="0.2"/>)";
  const ResolvedConstants r =
      resolve_constants(read_case(XmlDoc::parse(t.str(), "t.xml")), {true, 3.0, 0.0});
  EXPECT_DOUBLE_EQ(r.hswl, 0.5);
  EXPECT_DOUBLE_EQ(r.cs, 40);
  EXPECT_DOUBLE_EQ(r.b, 40.0 * 40.0 * 1025 / 7);
  EXPECT_DOUBLE_EQ(r.h, 1.2 * std::sqrt(2.0) * 0.01);
}

TEST(Constants, DomainDefaultIsPaddedParticleBounds) {
  SimulationDomain d;  // all "default"
  d.posmax[2].offset = 0.5;
  d.posmax[2].percent = true;
  const double h = 0.014722431864;
  // GenCase's CaseDambreak: particles z 0.001..0.4515 give z max 0.678222 with "default + 50%".
  const auto dom = resolve_domain(d, {0, 0, 0.001}, {1, 1, 0.4515}, h, 3);
  EXPECT_NEAR(dom[1].z, 0.678222, 1e-6);
  EXPECT_NEAR(dom[0].z, 0.001 - 0.05 * h, 1e-15);
}

TEST(Constants, ResolvedCaseReadsBackToTheSameConstants) {
  XmlDoc doc = XmlDoc::parse(test::CaseText{}.str(), "t.xml");
  const CaseDef c = read_case(doc);
  const ResolvedConstants r = resolve_constants(c, {true, 2.0, 0.01});
  const auto dom = resolve_domain(c.domain, {0, 0, 0}, {4, 0, 3}, r.h, 2);
  resolve_into_document(doc, c, r, dom);
  const std::string dir = test::fresh_dir("resolved_case");
  doc.save(dir + "/case.xml");
  const CaseDef back = read_case_file(dir + "/case.xml");
  // The resolved file no longer depends on the particles: any extent gives the same numbers.
  const ResolvedConstants r2 = resolve_constants(back, {true, 123.0, 0.0});
  EXPECT_EQ(r2.h, r.h);
  EXPECT_EQ(r2.hswl, r.hswl);
  EXPECT_EQ(r2.cs, r.cs);
  EXPECT_EQ(r2.b, r.b);
  EXPECT_EQ(r2.massfluid, r.massfluid);
  const auto dom2 = resolve_domain(back.domain, {9, 9, 9}, {10, 10, 10}, r.h, 2);
  EXPECT_EQ(dom2[0].x, dom[0].x);
  EXPECT_EQ(dom2[1].z, dom[1].z);
  // Every parameter is now written: the defaults read back as the same values.
  EXPECT_EQ(back.parameters.given.size(), parameter_values(c.parameters).size());
  EXPECT_EQ(back.parameters.verlet_steps, c.parameters.verlet_steps);
  EXPECT_EQ(back.parameters.rhop_out_max, c.parameters.rhop_out_max);
}

}  // namespace
}  // namespace sph
