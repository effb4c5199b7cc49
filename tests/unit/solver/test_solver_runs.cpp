// Whole solver runs on small cases: determinism across thread counts, restart, exclusion,
// still water.

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.hpp"
#include "solver_helpers.hpp"

namespace sph {
namespace {

namespace fs = std::filesystem;

const char* kParams =
    R"(<parameter key="StepAlgorithm" value="2"/><parameter key="Kernel" value="2"/>
       <parameter key="Visco" value="0.05"/><parameter key="DensityDT" value="2"/>
       <parameter key="TimeMax" value="1"/><parameter key="TimeOut" value="0.01"/>)";

void expect_same_particles(const std::string& a, const std::string& b) {
  ParticleFileHeader ha, hb;
  const ParticleArrays pa = read_particle_file(a, &ha);
  const ParticleArrays pb = read_particle_file(b, &hb);
  ASSERT_EQ(pa.size(), pb.size());
  EXPECT_EQ(ha.time, hb.time);
  EXPECT_EQ(ha.step, hb.step);
  EXPECT_EQ(pa.id, pb.id);
  EXPECT_EQ(pa.pos, pb.pos);  // bitwise: operator== on doubles, and no NaN in a valid run
  EXPECT_EQ(pa.vel, pb.vel);
  EXPECT_EQ(pa.rho, pb.rho);
}

/// Runs `t` on one thread, on two, and on two to 0.04 s then one from the checkpoint to 0.06 s,
/// in DIR/one, two and split; expects the same bits at 0.06 s. Returns DIR/one's run directory.
std::string expect_same_bits_for_threads_and_restart(const std::string& dir,
                                                     const test::CaseText& t) {
  const std::string one = test::make_run(dir + "/one", t);
  const std::string two = test::make_run(dir + "/two", t);
  const std::string split = test::make_run(dir + "/split", t);
  test::solve(one, 0.06, 0.02, 1);
  test::solve(two, 0.06, 0.02, 2);
  test::solve(split, 0.04, 0.02, 2);
  test::solve(split, 0.06, 0.02, 1, true);
  expect_same_particles(test::part_path(one, 3), test::part_path(two, 3));
  expect_same_particles(test::part_path(one, 3), test::part_path(split, 3));
  return one;
}

TEST(SolverRuns, SameBitsForOneAndTwoThreads) {
  const std::string dir = test::fresh_dir("solver_threads");
  const auto t = test::column_case(0.02, 0.4, 0.6, kParams);
  const std::string r1 = test::make_run(dir + "/one", t);
  const std::string r2 = test::make_run(dir + "/two", t);
  const auto a = test::solve(r1, 0.05, 0.025, 1);
  const auto b = test::solve(r2, 0.05, 0.025, 2);
  EXPECT_GT(a.steps, 20);
  EXPECT_EQ(a.steps, b.steps);
  expect_same_particles(test::part_path(r1, 2), test::part_path(r2, 2));
}

TEST(SolverRuns, SameBitsForVerletOneAndTwoThreads) {
  const std::string dir = test::fresh_dir("solver_threads_verlet");
  std::string params = kParams;
  params.replace(params.find(R"(value="2"/>)"), 11, R"(value="1"/>)");  // StepAlgorithm 1
  const auto t =
      test::column_case(0.02, 0.4, 0.6, params + R"(<parameter key="VerletSteps" value="7"/>)");
  const std::string r1 = test::make_run(dir + "/one", t);
  const std::string r2 = test::make_run(dir + "/two", t);
  test::solve(r1, 0.04, 0.04, 1);
  test::solve(r2, 0.04, 0.04, 2);
  expect_same_particles(test::part_path(r1, 1), test::part_path(r2, 1));
}

TEST(SolverRuns, RestartGivesTheSameBitsAsAnUninterruptedRun) {
  const std::string dir = test::fresh_dir("solver_restart");
  for (const char* algorithm : {"1", "2"}) {
    std::string params = kParams;
    params.replace(params.find(R"(value="2"/>)"), 11, std::string("value=\"") + algorithm + "\"/>");
    const auto t = test::column_case(0.02, 0.4, 0.6, params);
    const std::string whole = test::make_run(dir + "/whole" + algorithm, t);
    const std::string split = test::make_run(dir + "/split" + algorithm, t);
    test::solve(whole, 0.06, 0.02);
    test::solve(split, 0.04, 0.02);           // stops at t >= 0.04, checkpoint there
    test::solve(split, 0.06, 0.02, 0, true);  // continues to 0.06
    expect_same_particles(test::part_path(whole, 3), test::part_path(split, 3));
  }
}

TEST(SolverRuns, SpsViscositySameBitsForOneAndTwoThreadsAndAcrossARestart) {
  // Laminar + SPS: each pass uses the stress of the one before, so it is state that the
  // threads must agree on and the checkpoint must carry.
  const std::string dir = test::fresh_dir("solver_sps");
  std::string params = kParams;
  params.replace(params.find(R"("Visco" value="0.05")"), 20, R"("Visco" value="1e-6")");
  params += R"(<parameter key="ViscoTreatment" value="2"/>)";
  const std::string one =
      expect_same_bits_for_threads_and_restart(dir, test::column_case(0.02, 0.4, 0.6, params));
  // The stress term is live: without it (laminar alone) the flow differs.
  std::string laminar_params = params;
  laminar_params.replace(laminar_params.find(R"("ViscoTreatment" value="2")"), 26,
                         R"("ViscoTreatment" value="3")");
  const std::string laminar =
      test::make_run(dir + "/laminar", test::column_case(0.02, 0.4, 0.6, laminar_params));
  test::solve(laminar, 0.06, 0.02, 1);
  EXPECT_NE(read_particle_file(test::part_path(one, 3)).vel,
            read_particle_file(test::part_path(laminar, 3)).vel);
  // A laminar checkpoint holds no stress: continuing it as an SPS case is refused, not started
  // from zero stress without a word.
  std::ifstream in(laminar + "/case.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const std::size_t at = xml.find(R"("ViscoTreatment" value="3")");
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, 26, R"("ViscoTreatment" value="2")");
  std::ofstream(laminar + "/case.xml") << xml;
  EXPECT_THROW(test::solve(laminar, 0.08, 0.02, 1, true), IoError);
}

TEST(SolverRuns, ShiftingSameBitsForOneAndTwoThreadsAndAcrossARestart) {
  // Shifting 3 with free-surface detection (Symplectic), and Shifting 1 under Verlet.
  const std::string dir = test::fresh_dir("solver_shifting");
  const std::string shift3 =
      std::string(kParams) +
      R"(<parameter key="Shifting" value="3"/><parameter key="ShiftTFS" value="1.5"/>)";
  const std::string one = expect_same_bits_for_threads_and_restart(
      dir + "/full", test::column_case(0.02, 0.4, 0.6, shift3));
  std::string verlet = kParams;
  verlet.replace(verlet.find(R"(value="2"/>)"), 11, R"(value="1"/>)");  // StepAlgorithm 1
  expect_same_bits_for_threads_and_restart(
      dir + "/verlet",
      test::column_case(0.02, 0.4, 0.6, verlet + R"(<parameter key="Shifting" value="1"/>)"));
  // It acts: without it the particles end elsewhere, some by more than 1e-5 m (5e-4 dp), where
  // the rounding of another instantiation of the loop, grown over some 60 steps, stays orders
  // of magnitude below (a shift is up to A h |v| dt |grad C| ~ 2 x 0.028 x 0.5 x 1e-4 x 20 =
  // 6e-5 m a step here).
  const std::string plain =
      test::make_run(dir + "/plain", test::column_case(0.02, 0.4, 0.6, kParams));
  const auto run = test::solve(plain, 0.06, 0.02, 1);
  const ParticleArrays a = read_particle_file(test::part_path(one, 3));
  const ParticleArrays b = read_particle_file(test::part_path(plain, 3));
  ASSERT_EQ(a.id, b.id);
  double largest = 0;
  for (std::size_t k = 0; k < a.pos.size(); ++k)
    largest = std::max(largest, std::abs(a.pos[k] - b.pos[k]));
  EXPECT_GT(largest, 1e-5);
  EXPECT_LT(
      largest,
      0.02);  // a particle spacing: shifting evens the particles out, it does not move the flow
  EXPECT_GT(run.steps, 10);
}

TEST(SolverRuns, ParticlesLeavingTheDomainAreExcludedWithTheirReason) {
  // Water with no floor under it falls out of the bottom of the domain.
  const std::string dir = test::fresh_dir("solver_exclusion");
  test::CaseText t;
  t.dp = "0.02";
  t.pointmin = R"(x="-0.1" y="0" z="-0.1")";
  t.pointmax = R"(x="1.1" y="0" z="1.1")";
  t.mainlist =
      R"(<setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0.4" y="-1" z="0.2"/><size x="0.2" y="2" z="0.1"/></drawbox>
    <setmkbound mk="0"/><drawbox><boxfill>bottom</boxfill><point x="0" y="-1" z="0"/><size x="0.2" y="2" z="0"/></drawbox>)";
  t.parameters = std::string(kParams);
  // The floor (x 0 .. 0.2, z 0) is beside the fall and sets the domain's bottom: the water
  // drops 0.2 m and leaves the domain after about sqrt(2 0.2 / g) = 0.2 s.
  const std::string run = test::make_run(dir, t);
  const auto r = test::solve(run, 0.35, 0.05);
  ASSERT_TRUE(fs::exists(run + "/parts/excluded.h5"));
  ParticleFileHeader h;
  read_particle_file(test::part_path(run, r.parts_written - 1), &h);
  EXPECT_EQ(h.counts[3], 0u);   // all 11 x 6 fluid particles left
  EXPECT_EQ(h.counts[0], 11u);  // the floor stays
  std::ifstream json(run + "/run.json");
  const std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"out of domain\": 66"), std::string::npos) << text;
}

TEST(SolverRuns, StillWaterStaysAtRest) {
  // 2D tank, water 0.4 m deep at dp 0.02 for 0.5 s: the speed stays a small fraction of
  // sqrt(g H) = 1.98 m/s and the pressure near the bottom is rho0 g depth.
  const std::string dir = test::fresh_dir("solver_still");
  const auto t = test::column_case(0.02, 1.0, 0.4, kParams);
  const std::string run = test::make_run(dir, t);
  const auto r = test::solve(run, 0.5, 0.25);
  ASSERT_EQ(r.exit_reason, "finished");
  ParticleFileHeader h;
  const ParticleArrays p = read_particle_file(test::part_path(run, 2), &h);
  double vmax = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] != 3) continue;
    vmax = std::max(vmax, static_cast<double>(std::hypot(p.vel[3 * i], p.vel[3 * i + 2])));
  }
  EXPECT_LT(vmax, 0.05 * std::sqrt(9.81 * 0.4)) << "max fluid speed " << vmax;
  // Pressure of the fluid particles at z = 0.04: depth 0.37 below the free surface, half a
  // spacing above the top particle at 0.40.
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] == 3 && std::abs(p.pos[3 * i + 2] - 0.04) < 0.011 && p.pos[3 * i] > 0.2 &&
        p.pos[3 * i] < 0.8) {
      sum += h.b * (std::pow(p.rho[i] / h.rho0, 7.0) - 1);
      ++n;
    }
  }
  ASSERT_GT(n, 0);
  const double expected = 1000 * 9.81 * 0.37;
  EXPECT_NEAR(sum / n, expected, 0.05 * expected);
}

TEST(SolverRuns, MdbcSameBitsForOneAndTwoThreadsAndAcrossARestart) {
  // mDBC: the boundary densities come from the fluid around the ghost nodes at each step's
  // first pass; the normals are state the checkpoint must carry.
  const std::string dir = test::fresh_dir("solver_mdbc");
  const std::string one = expect_same_bits_for_threads_and_restart(
      dir, test::column_case(0.02, 0.4, 0.6,
                             std::string(kParams) + R"(<parameter key="Boundary" value="2"/>)",
                             "0,1,2"));
  // The correction is live: the dynamic boundary condition gives other densities.
  const std::string dbc =
      test::make_run(dir + "/dbc", test::column_case(0.02, 0.4, 0.6, kParams, "0,1,2"));
  test::solve(dbc, 0.06, 0.02, 1);
  EXPECT_NE(read_particle_file(test::part_path(one, 3)).rho,
            read_particle_file(test::part_path(dbc, 3)).rho);
}

TEST(SolverRuns, MdbcSlipModesSameBitsForOneAndTwoThreadsAndAcrossARestart) {
  // SlipMode 2 and 3: the boundary velocities are set from the fluid's at each step's first
  // pass and carried by the checkpoint; both modes are live (the boundary particles move in
  // the part files, no-slip against the flow, free slip with it, and the fluid differs from
  // SlipMode 1's).
  const std::string dir = test::fresh_dir("solver_mdbc_slip");
  const std::string mdbc = std::string(kParams) + R"(<parameter key="Boundary" value="2"/>)";
  const std::string mode1 =
      test::make_run(dir + "/mode1", test::column_case(0.02, 0.4, 0.6, mdbc, "0,1,2"));
  test::solve(mode1, 0.06, 0.02, 1);
  const ParticleArrays p1 = read_particle_file(test::part_path(mode1, 3));
  for (const char* mode : {"2", "3"}) {
    const std::string params = mdbc + R"(<parameter key="SlipMode" value=")" + mode + R"("/>)";
    const std::string one = expect_same_bits_for_threads_and_restart(
        dir + "/slip" + mode, test::column_case(0.02, 0.4, 0.6, params, "0,1,2"));
    const ParticleArrays p = read_particle_file(test::part_path(one, 3));
    ASSERT_EQ(p.id, p1.id);
    EXPECT_NE(p.vel, p1.vel) << "mode " << mode;
    // The bed under the spreading column: the mean x velocity of boundary particles under
    // fluid moving in +x (x > 0.2) has the sign the mode gives it.
    double sum = 0;
    int n = 0;
    for (std::size_t r = 0; r < p.size(); ++r)
      if (p.type[r] != 3 && p.pos[3 * r + 2] < 0 && p.pos[3 * r] > 0.2 && p.pos[3 * r] < 0.4) {
        sum += p.vel[3 * r];
        ++n;
      }
    ASSERT_GT(n, 0);
    if (std::string(mode) == "2") {
      EXPECT_LT(sum / n, -1e-3) << "no-slip mirrors the flow";
    } else {
      EXPECT_GT(sum / n, 1e-3) << "free slip follows it";
    }
  }
}

TEST(SolverRuns, NoSlipOnAShakenTankSameBitsForOneAndTwoThreadsAndAcrossARestart) {
  // SlipMode 2 on moving boundaries: the whole tank shakes sideways (5 mm at 4 Hz). Its rows'
  // velocities are the mirrored fluid's, carried through the moves relative to the tank's and
  // by the checkpoint, including those of rows beyond the fluid's reach, which the correction
  // never sets.
  const std::string dir = test::fresh_dir("solver_noslip_shaken");
  const std::string params =
      std::string(kParams) +
      R"(<parameter key="Boundary" value="2"/><parameter key="SlipMode" value="2"/>
         <simulationdomain><posmin x="default - 0.02" y="default" z="default"/>
         <posmax x="default + 0.02" y="default" z="default"/></simulationdomain>)";
  test::CaseText t = test::column_case(0.02, 0.4, 0.6, params, "0,1,2");
  t.casedef_extra = R"(<motion><objreal ref="0"><begin mov="1" start="0"/>
      <mvrectsinu id="1" duration="100"><freq x="4" y="0" z="0"/><ampl x="0.005" y="0" z="0"/>
      <phase x="0" y="0" z="0"/></mvrectsinu></objreal></motion>)";
  const std::string one = expect_same_bits_for_threads_and_restart(dir, t);
  const ParticleArrays p = read_particle_file(test::part_path(one, 3));
  // The tank moves, and the bed under the water does not simply carry the tank's velocity.
  bool moved = false, mirrored = false;
  const ParticleArrays p0 = read_particle_file(one + "/initial.h5");
  for (std::size_t r = 0; r < p.size(); ++r) {
    if (p.type[r] == 3) continue;
    moved |= p.pos[3 * r] != p0.pos[3 * r];
    mirrored |= p.pos[3 * r + 2] < 0 && p.pos[3 * r] > 0.05 && p.pos[3 * r] < 0.35 &&
                std::abs(p.vel[3 * r + 2]) > 1e-3;
  }
  EXPECT_TRUE(moved);
  EXPECT_TRUE(mirrored);
}

TEST(SolverRuns, MdbcNeedsTheNormalsOfGencase) {
  // A run directory made for the dynamic boundary condition has no normals: asking for mDBC
  // in its case.xml is refused with the remedy, not run with zero normals.
  const std::string dir = test::fresh_dir("solver_mdbc_no_normals");
  const std::string run = test::make_run(dir, test::column_case(0.02, 0.4, 0.6, kParams));
  std::ifstream in(run + "/case.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const std::size_t at = xml.find(R"("Boundary" value="1")");
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, 20, R"("Boundary" value="2")");
  std::ofstream(run + "/case.xml") << xml;
  try {
    test::solve(run, 0.02, 0.02);
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("run gencase again"), std::string::npos) << e.what();
  }
}

TEST(SolverRuns, MdbcHoldsStillWaterWhereItStarted) {
  // 2D tank with walls three layers thick (the kernel support), water 0.4 m deep at dp 0.02
  // for 0.5 s with mDBC: the boundary takes the fluid's pressure extrapolated to it, so the
  // bottom layer stays a spacing above the floor's particles (dp/2 from the boundary surface,
  // where gencase put it), and the water stays at rest.
  const std::string dir = test::fresh_dir("solver_mdbc_still");
  const std::string params = std::string(kParams) + R"(<parameter key="Boundary" value="2"/>)";
  const std::string run = test::make_run(dir, test::column_case(0.02, 1.0, 0.4, params, "0,1,2"));
  const std::string dbc =
      test::make_run(dir + "/dbc", test::column_case(0.02, 1.0, 0.4, kParams, "0,1,2"));
  ASSERT_EQ(test::solve(run, 0.5, 0.25).exit_reason, "finished");
  ASSERT_EQ(test::solve(dbc, 0.5, 0.25).exit_reason, "finished");
  // Mean height of the bottom fluid layer (particles below 1.5 dp at the start) over the middle.
  const auto bottom_layer = [](const std::string& rundir, double* vmax) {
    const ParticleArrays p0 = read_particle_file(test::part_path(rundir, 0));
    const ParticleArrays p = read_particle_file(test::part_path(rundir, 2));
    double sum = 0;
    int n = 0;
    *vmax = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.type[i] != 3) continue;
      *vmax = std::max(*vmax, static_cast<double>(std::hypot(p.vel[3 * i], p.vel[3 * i + 2])));
      if (p0.pos[3 * i + 2] < 0.03 && p0.pos[3 * i] > 0.2 && p0.pos[3 * i] < 0.8) {
        sum += p.pos[3 * i + 2];
        ++n;
      }
    }
    return sum / n;
  };
  double vmax = 0, vmax_dbc = 0;
  const double z_mdbc = bottom_layer(run, &vmax);
  const double z_dbc = bottom_layer(dbc, &vmax_dbc);
  EXPECT_NEAR(z_mdbc, 0.02, 0.1 * 0.02) << "dbc: " << z_dbc;  // within a tenth of a spacing
  EXPECT_LT(vmax, 0.05 * std::sqrt(9.81 * 0.4));
}

}  // namespace
}  // namespace sph
