// The time-step rules, and momentum conservation through whole steps.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>

#include "solver_helpers.hpp"

namespace sph {
namespace {

TEST(TimeStep, CflTimesTheSmallerOfForceAndViscousLimits) {
  solver::DtRule rule;
  rule.cfl = 0.2;
  rule.h = 0.01;
  rule.cs0 = 40;
  solver::Derivatives d;
  d.max_ace = 100;  // dt_f = sqrt(0.01 / 100) = 0.01
  d.max_visc = 0;   // dt_cv = 0.01 / 40 = 2.5e-4
  bool clamped = true;
  EXPECT_DOUBLE_EQ(rule.compute(d, &clamped), 0.2 * 0.01 / 40);
  EXPECT_FALSE(clamped);
  d.max_ace = 1e6;  // dt_f = 1e-4 < dt_cv
  EXPECT_DOUBLE_EQ(rule.compute(d, &clamped), 0.2 * std::sqrt(0.01 / 1e6));
  d.max_ace = 0;
  d.max_visc = 1000;  // dt_cv = h / (cs0 + h 1000) = 0.01 / 50
  EXPECT_DOUBLE_EQ(rule.compute(d, &clamped), 0.2 * 0.01 / 50);
}

TEST(TimeStep, RaisedToDtMinAndCounted) {
  solver::DtRule rule;
  rule.cfl = 0.2;
  rule.h = 0.01;
  rule.cs0 = 40;
  rule.dt_min = 1e-4;
  solver::Derivatives d;
  d.max_ace = 1e9;  // dt_f = 3.2e-6: far below DtMin
  bool clamped = false;
  EXPECT_DOUBLE_EQ(rule.compute(d, &clamped), 1e-4);
  EXPECT_TRUE(clamped);
  d.max_ace = std::nanf("");  // a NaN force is clamped too, never propagated into dt
  EXPECT_DOUBLE_EQ(rule.compute(d, &clamped), 1e-4);
}

TEST(TimeStep, DtFixedWins) {
  solver::DtRule rule;
  rule.cfl = 0.2;
  rule.h = 0.01;
  rule.cs0 = 40;
  rule.dt_fixed = 3e-5;
  solver::Derivatives d;
  d.max_ace = 1;
  bool clamped = true;
  EXPECT_DOUBLE_EQ(rule.compute(d, &clamped), 3e-5);
  EXPECT_FALSE(clamped);
}

TEST(Conservation, FreeFluidKeepsZeroMomentumAndItsMass) {
  // A water column generated with hydrostatic density, then run without gravity and without
  // walls: its pressure pushes it apart, but the pair forces are antisymmetric, so the total
  // momentum stays zero up to float rounding, and no particle is lost.
  const std::string dir = test::fresh_dir("conservation");
  test::CaseText t;
  t.dp = "0.02";
  t.pointmin = R"(x="-1" y="0" z="-1")";
  t.pointmax = R"(x="2" y="0" z="2")";
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="0"/><size x="0.4" y="2" z="0.6"/></drawbox>)";
  t.parameters = R"(<parameter key="Visco" value="0.05"/><parameter key="DensityDT" value="1"/>
    <parameter key="TimeMax" value="1"/><parameter key="TimeOut" value="1"/>
    <simulationdomain><posmin x="-1" y="default" z="-1"/><posmax x="2" y="default" z="2"/></simulationdomain>)";
  const std::string run = test::make_run(dir, t);
  // Switch gravity off in the run directory (the density stays hydrostatic).
  std::ifstream in(run + "/case.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  xml =
      std::regex_replace(xml, std::regex(R"(<gravity [^/]*/>)"), R"(<gravity x="0" y="0" z="0"/>)");
  std::ofstream(run + "/case.xml") << xml;
  solver::RunOptions o;
  o.rundir = run;
  o.tmax = 1;
  o.tout = 1;
  o.quiet = true;
  o.max_steps = 150;
  solver::Simulation(o).run();
  ParticleFileHeader h;
  const ParticleArrays p = read_particle_file(test::part_path(run, 1), &h);
  EXPECT_EQ(h.step, 150);
  EXPECT_EQ(p.size(), 21u * 31u);  // nothing excluded: mass conserved
  double momentum[3] = {0, 0, 0}, scale = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int a = 0; a < 3; ++a) momentum[a] += h.mass_fluid * p.vel[3 * i + a];
    scale += h.mass_fluid * std::hypot(p.vel[3 * i], p.vel[3 * i + 2]);
  }
  ASSERT_GT(scale, 0);  // it did move
  EXPECT_LT(std::abs(momentum[0]), 1e-5 * scale);
  EXPECT_LT(std::abs(momentum[2]), 1e-5 * scale);
}

}  // namespace
}  // namespace sph
