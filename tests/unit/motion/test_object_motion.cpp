// <objreal> kinematics in closed form: each segment type, chains, waits, loops, instantaneous
// segments, event finish; stepping T(t1) T(t0)^-1 against T(t); velocities against differences.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "solver/motion/motion.hpp"
#include "unit/motion/motion_case.hpp"

namespace sph::solver {
namespace {

constexpr double kPi = std::numbers::pi;

MotionSet motion_of(const std::string& objreal, double time_max = 20) {
  const std::string xml = test::motion_case(objreal);
  const XmlDoc doc = XmlDoc::parse(xml, "case.xml");
  MotionOptions opt;
  opt.time_max = time_max;
  return MotionSet::read(doc, read_case(doc), opt);
}

/// Where the point p0 (at time 0) of mkbound 1 is at time t.
Vec3 at(const MotionSet& m, double t, const Vec3& p0) {
  return m.transform(1, t).apply(p0);
}

void expect_near(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol) << "x";
  EXPECT_NEAR(a.y, b.y, tol) << "y";
  EXPECT_NEAR(a.z, b.z, tol) << "z";
}

/// The velocity field at t against the central difference of T, at a few points.
void expect_velocity_matches(const MotionSet& m, double t) {
  const double h = 1e-6;
  for (const Vec3 p0 : {Vec3{0, 0, 0}, Vec3{1, 0, 0.5}, Vec3{-0.3, 0, 2}}) {
    const Vec3 fd = (at(m, t + h, p0) - at(m, t - h, p0)) / (2 * h);
    expect_near(m.velocity(1, t, at(m, t, p0)), fd, 1e-6);
  }
}

TEST(ObjectMotion, RectilinearStartsAndStops) {
  const MotionSet m = motion_of(R"(<objreal ref="1"><begin mov="1" start="0.5"/>
      <mvrect id="1" duration="2"><vel x="1" y="0" z="-0.5"/></mvrect></objreal>)");
  EXPECT_EQ(m.moving_mkbounds(), std::vector<int>{1});
  expect_near(at(m, 0.3, {0, 0, 0}), {0, 0, 0});
  expect_near(at(m, 1.5, {1, 0, 1}), {2, 0, 0.5});
  expect_near(at(m, 9, {0, 0, 0}), {2, 0, -1});
  expect_near(m.velocity(1, 1.0, {}), {1, 0, -0.5});
  expect_near(m.velocity(1, 3.0, {}), {0, 0, 0});
  expect_near(m.velocity(1, 0.2, {}), {0, 0, 0});
}

TEST(ObjectMotion, AcceleratedChainContinuesThePreviousVelocity) {
  // 1: v0 = 1, a = 2 for 1 s (x = 2, v = 3); 2: no <velini>, a = -1 for 2 s: x = 2 + 3 tau - tau^2
  // / 2.
  const MotionSet m = motion_of(R"(<objreal ref="1"><begin mov="1" start="0"/>
      <mvrectace id="1" duration="1" next="2"><velini x="1" y="0" z="0"/><ace x="2" y="0" z="0"/></mvrectace>
      <mvrectace id="2" duration="2"><ace x="-1" y="0" z="0"/></mvrectace></objreal>)");
  expect_near(at(m, 0.5, {}), {0.5 + 0.25, 0, 0});
  expect_near(at(m, 1.0, {}), {2, 0, 0});
  expect_near(at(m, 2.0, {}), {2 + 3 - 0.5, 0, 0});
  expect_near(at(m, 5.0, {}), {6, 0, 0});
  expect_near(m.velocity(1, 2.0, {}), {2, 0, 0});
  expect_velocity_matches(m, 0.7);
  expect_velocity_matches(m, 1.6);
}

TEST(ObjectMotion, VelocityCarriesOverFromMvrect) {
  const MotionSet m = motion_of(R"(<objreal ref="1"><begin mov="1" start="0"/>
      <mvrect id="1" duration="1" next="2"><vel x="0" y="0" z="2"/></mvrect>
      <mvrectace id="2" duration="1"><ace x="0" y="0" z="-2"/></mvrectace></objreal>)");
  expect_near(at(m, 2.0, {}), {0, 0, 2 + 2 - 1});
}

TEST(ObjectMotion, RotationTurnsLikeDualSPHysics) {
  // 90 deg/s about axisp1 -> axisp2 = +z for 1 s: JMatrix4's MatrixRot turns (1,0,0) to (0,-1,0).
  const MotionSet m = motion_of(R"(<objreal ref="1"><begin mov="1" start="0"/>
      <mvrot id="1" duration="1" anglesunits="degrees"><vel ang="90"/><axisp1 x="0" y="0" z="0"/><axisp2 x="0" y="0" z="1"/></mvrot></objreal>)");
  expect_near(at(m, 1.0, {1, 0, 0}), {0, -1, 0});
  expect_near(at(m, 0.5, {1, 0, 3}), {std::cos(kPi / 4), -std::sin(kPi / 4), 3});
  expect_near(m.velocity(1, 0.5, {0, 2, 0}), {kPi / 2 * 2, 0, 0});
  expect_velocity_matches(m, 0.3);
}

TEST(ObjectMotion, AcceleratedRotationInRadians) {
  // theta = 0.5 (w0 t + a t^2 / 2) ... with w0 = 1 rad/s, a = 2 rad/s^2: theta(1) = 2 rad.
  const MotionSet m = motion_of(R"(<objreal ref="1"><begin mov="1" start="0"/>
      <mvrotace id="1" duration="1" anglesunits="radians"><ace ang="2"/><velini ang="1"/>
      <axisp1 x="0" y="1" z="0"/><axisp2 x="0" y="0" z="0"/></mvrotace></objreal>)");
  // Axis +y reversed (p1 -> p2 = -y): right-hand about +y by theta.
  const double th = 2;
  expect_near(at(m, 1.0, {1, 0, 0}), {std::cos(th), 0, -std::sin(th)});
  expect_velocity_matches(m, 0.4);
}

TEST(ObjectMotion, SinusoidsStartWhereTheBodyIs) {
  // x = 0.2 (sin(90 deg + 2 pi 0.5 tau) - 1); the zero-amplitude axes stay.
  const MotionSet m = motion_of(R"(<objreal ref="1"><begin mov="1" start="1"/>
      <mvrectsinu id="1" duration="10"><freq x="0.5" y="3" z="0"/><ampl x="0.2" y="0" z="0"/><phase x="90" y="0" z="0"/></mvrectsinu></objreal>)");
  expect_near(at(m, 1.0, {}), {0, 0, 0});
  expect_near(at(m, 2.0, {}), {-0.4, 0, 0});
  expect_near(at(m, 1.5, {}), {0.2 * (std::cos(kPi / 2) - 1), 0, 0});
  expect_velocity_matches(m, 1.3);
}

TEST(ObjectMotion, RotationalSinusoidAndPhaseCarryOver) {
  // 1: angle = 30 deg sin(2 pi 0.25 tau) for 1 s (ends at phase pi/2); 2 continues that phase.
  const MotionSet m = motion_of(R"(<objreal ref="1"><begin mov="1" start="0"/>
      <mvrotsinu id="1" duration="1" next="2"><freq v="0.25"/><ampl v="30"/><phase v="0"/><axisp1 x="0" y="0" z="1"/><axisp2 x="0" y="0" z="0"/></mvrotsinu>
      <mvrotsinu id="2" duration="1"><freq v="0.25"/><ampl v="30"/><axisp1 x="0" y="0" z="1"/><axisp2 x="0" y="0" z="0"/></mvrotsinu></objreal>)");
  // Right-hand about +z by the angle; after 2 s the phase is pi: angle back to 30 (sin pi - sin
  // pi/2) + 30 = 0.
  const double a1 = 30 * kPi / 180;
  expect_near(at(m, 1.0, {1, 0, 0}), {std::cos(a1), std::sin(a1), 0});
  expect_near(at(m, 2.0, {1, 0, 0}), {1, 0, 0});
  expect_velocity_matches(m, 1.5);
}

TEST(ObjectMotion, WaitNullAndFinish) {
  const MotionSet m = motion_of(R"(<objreal ref="1"><begin mov="1" start="0" finish="3.5"/>
      <wait id="1" duration="1" next="2"/><mvrect id="2" duration="10"><vel x="1" y="0" z="0"/></mvrect></objreal>
      <objreal ref="2"><begin mov="1" start="0"/><mvnull id="1"/></objreal>)");
  expect_near(at(m, 1.0, {}), {0, 0, 0});
  expect_near(at(m, 2.0, {}), {1, 0, 0});
  expect_near(at(m, 8.0, {}), {2.5, 0, 0});
  expect_near(m.velocity(1, 4.0, {}), {0, 0, 0});
  EXPECT_TRUE(m.transform(2, 5.0).is_translation());
  expect_near(m.transform(2, 5.0).apply({1, 2, 3}), {1, 2, 3});
}

TEST(ObjectMotion, LoopRunsForeverBeyondThePrecomputedHorizon) {
  for (const double horizon : {0.0, 2.0, 50.0}) {
    const MotionSet m = motion_of(R"(<objreal ref="1"><begin mov="1" start="0"/>
        <mvrect id="1" duration="1" next="2"><vel x="1" y="0" z="0"/></mvrect>
        <mvrect id="2" duration="1" next="1"><vel x="-1" y="0" z="0"/></mvrect></objreal>)",
                                  horizon);
    expect_near(at(m, 0.5, {}), {0.5, 0, 0});
    expect_near(at(m, 1.5, {}), {0.5, 0, 0});
    expect_near(at(m, 10.25, {}), {0.25, 0, 0}, 1e-9);
    expect_near(m.velocity(1, 11.5, {}), {-1, 0, 0});
  }
}

TEST(ObjectMotion, NegativeDurationIsInstantaneous) {
  // DualSPHysics: duration -2 applies 2 s of the movement at once, then `next` starts.
  const MotionSet m = motion_of(R"(<objreal ref="1"><begin mov="1" start="1"/>
      <mvrect id="1" duration="-2" next="2"><vel x="1" y="0" z="0"/></mvrect>
      <mvrect id="2" duration="1"><vel x="0" y="0" z="1"/></mvrect></objreal>)");
  expect_near(at(m, 1.0, {}), {0, 0, 0});
  expect_near(at(m, 1.0 + 1e-9, {}), {2, 0, 1e-9}, 1e-12);
  expect_near(at(m, 1.5, {}), {2, 0, 0.5});
  expect_near(m.velocity(1, 1.5, {}), {0, 0, 1});
}

TEST(ObjectMotion, RotationAfterTranslationTurnsTheMovedBody) {
  const MotionSet m = motion_of(R"(<objreal ref="1"><begin mov="1" start="0"/>
      <mvrect id="1" duration="1" next="2"><vel x="1" y="0" z="0"/></mvrect>
      <mvrot id="2" duration="1" anglesunits="degrees"><vel ang="-90"/><axisp1 x="0" y="0" z="0"/><axisp2 x="0" y="0" z="1"/></mvrot></objreal>)");
  // (0,0,0) -> (1,0,0) -> turned +90 deg (right-hand) about z through the origin: (0,1,0).
  expect_near(at(m, 2.0, {0, 0, 0}), {0, 1, 0});
}

TEST(ObjectMotion, OverlappingTranslationsAdd) {
  const MotionSet m =
      motion_of(R"(<objreal ref="1"><begin mov="1" start="0"/><begin mov="2" start="0.5"/>
      <mvrect id="1" duration="2"><vel x="1" y="0" z="0"/></mvrect>
      <mvrectsinu id="2" duration="1"><freq x="0" y="0" z="1"/><ampl x="0" y="0" z="0.1"/><phase x="0" y="0" z="0"/></mvrectsinu></objreal>)");
  expect_near(at(m, 0.75, {}), {0.75, 0, 0.1});
  expect_near(m.velocity(1, 0.75, {}), {1, 0, 0.1 * 2 * kPi * std::cos(kPi / 2)});
}

TEST(ObjectMotion, SteppingEqualsTheClosedForm) {
  const MotionSet m = motion_of(R"(<objreal ref="1"><begin mov="1" start="0.1"/>
      <mvrotsinu id="1" duration="0.7" next="2"><freq v="1.3"/><ampl v="20"/><phase v="10"/><axisp1 x="0.5" y="0" z="0"/><axisp2 x="0.5" y="1" z="0.2"/></mvrotsinu>
      <mvrectace id="2" duration="0.6" next="3"><ace x="0.3" y="0" z="-1"/></mvrectace>
      <mvrot id="3" duration="0.5" next="1"><vel ang="45"/><axisp1 x="0" y="0" z="1"/><axisp2 x="0" y="1" z="1"/></mvrot></objreal>)");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> dt(1e-4, 3e-3);
  Vec3 p{0.3, 0.0, 0.8};
  const Vec3 p0 = p;
  double t = 0;
  while (t < 4) {
    const double t1 = t + dt(rng);
    p = m.displacement(1, t, t1).apply(p);
    t = t1;
  }
  expect_near(p, at(m, t, p0), 1e-11);
}

TEST(ObjectMotion, MoveUpdatesOnlyMovingRowsOfMovingMks) {
  const MotionSet m = motion_of(R"(<objreal ref="1"><begin mov="1" start="0"/>
      <mvrect id="1" duration="5"><vel x="2" y="0" z="0"/></mvrect></objreal>)");
  std::vector<double> pos = {0, 0, 0, 1, 0, 1, 2, 0, 2};
  std::vector<float> vel(9, 0.5f);
  const std::vector<std::uint8_t> type = {1, 0, 3};
  const std::vector<std::uint16_t> mk = {11, 11, 1};  // mkbound 1 is stored as mk 11 (fluidcount 9)
  m.move({pos, vel, type, mk}, 0.0, 0.25);
  EXPECT_EQ(pos[0], 0.5);
  EXPECT_EQ(vel[0], 2.0f);
  EXPECT_EQ(pos[3], 1.0);  // fixed row
  EXPECT_EQ(pos[6], 2.0);  // fluid row
  EXPECT_EQ(vel[6], 0.5f);
}

TEST(ObjectMotion, MoveTurnsTheNormalsOfMovingRowsWithTheBody) {
  // mDBC: a rotating body's normals turn with it (a flap's normal stays perpendicular to its
  // face); a translating body's stay as they are; other rows' are not touched.
  const MotionSet m = motion_of(R"(<objreal ref="1"><begin mov="1" start="0"/>
      <mvrot id="1" duration="5"><vel ang="90"/><axisp1 x="0" y="-1" z="0"/><axisp2 x="0" y="1" z="0"/></mvrot></objreal>
      <objreal ref="2"><begin mov="1" start="0"/><mvrect id="1" duration="5"><vel x="2" y="0" z="0"/></mvrect></objreal>)");
  std::vector<double> pos = {0, 0, 1, 1, 0, 0, 0, 0, 1};
  std::vector<float> vel(9, 0.0f);
  std::vector<float> normal = {0.02f, 0.0f, 0.0f, 0.0f, 0.0f, 0.03f, 0.02f, 0.0f, 0.0f};
  const std::vector<std::uint8_t> type = {1, 1, 0};
  const std::vector<std::uint16_t> mk = {11, 12, 11};
  m.move({pos, vel, type, mk, normal}, 0.0, 1.0);  // 90 degrees about +y (y from -1 to 1)
  // The body's displacement turns (x, z) = (0, 1) into (1, 0); the normal (0.02, 0) the same way.
  const RigidTransform d = m.displacement(1, 0.0, 1.0);
  const Vec3 expected = d.rotate({0.02, 0, 0});
  EXPECT_NEAR(normal[0], expected.x, 1e-8);
  EXPECT_NEAR(normal[2], expected.z, 1e-8);
  EXPECT_NEAR(std::hypot(normal[0], normal[2]), 0.02, 1e-8);
  EXPECT_GT(std::abs(normal[2]), 0.019);  // it did turn by about 90 degrees
  EXPECT_EQ(normal[5], 0.03f);            // translation only
  EXPECT_EQ(normal[6], 0.02f);            // a fixed row
}

TEST(ObjectMotion, RelativeMoveKeepsTheVelocitysDifferenceFromTheBodys) {
  // mDBC's SlipMode 2 and 3: a moving row's velocity is not the body's; a relative move adds
  // the change of the body's velocity at the row (here an accelerating translation, 3 m/s^2 in
  // x from 1 m/s, and a rotation whose velocity at a point turns with it) and moves the row as
  // a plain move does.
  const MotionSet m = motion_of(R"(<objreal ref="1"><begin mov="1" start="0"/>
      <mvrectace id="1" duration="5"><velini x="1" y="0" z="0"/><ace x="3" y="0" z="0"/></mvrectace></objreal>
      <objreal ref="2"><begin mov="1" start="0"/>
      <mvrot id="1" duration="5"><vel ang="90"/><axisp1 x="0" y="-1" z="0"/><axisp2 x="0" y="1" z="0"/></mvrot></objreal>)");
  std::vector<double> pos = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  const std::vector<float> start = {0.25f, 0.0f, -0.5f, 0.25f, 0.0f, -0.5f, 0.25f, 0.0f, -0.5f};
  std::vector<float> vel = start;
  const std::vector<std::uint8_t> type = {1, 1, 0};
  const std::vector<std::uint16_t> mk = {11, 12, 11};
  std::vector<double> plain_pos = pos;
  std::vector<float> plain_vel = vel;
  const double t0 = 0.5, t1 = 0.75;
  m.move({pos, vel, type, mk}, t0, t1, true);
  m.move({plain_pos, plain_vel, type, mk}, t0, t1);
  EXPECT_EQ(pos, plain_pos);  // the same displacement
  for (int row : {0, 1}) {
    const int mkbound = row + 1;
    const Vec3 p0{0, 0, 1}, p1{pos[3 * row], pos[3 * row + 1], pos[3 * row + 2]};
    const Vec3 dv = m.velocity(mkbound, t1, p1) - m.velocity(mkbound, t0, p0);
    EXPECT_NEAR(vel[3 * row], start[3 * row] + dv.x, 1e-6) << "row " << row;
    EXPECT_NEAR(vel[3 * row + 2], start[3 * row + 2] + dv.z, 1e-6) << "row " << row;
    EXPECT_GT(std::abs(dv.x) + std::abs(dv.z), 0.5)
        << "row " << row;  // the body's velocity changed
  }
  EXPECT_NEAR(vel[0] - plain_vel[0], start[0] - m.velocity(1, t0, {0, 0, 1}).x, 1e-6);
  EXPECT_EQ(vel[6], start[6]);  // a fixed row
  EXPECT_EQ(vel[8], start[8]);
}

}  // namespace
}  // namespace sph::solver

namespace sph::solver {
namespace {

/// A motion read from a case written to a folder of its own with the file `name` = `table`.
MotionSet motion_with_file(const std::string& folder, const std::string& name,
                           const std::string& table, const std::string& objreal) {
  const std::string dir = std::string(BREAKWATER_BINARY_DIR) + "/test_motion_files/" + folder;
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/" + name) << table;
  std::ofstream(dir + "/case.xml") << test::motion_case(objreal);
  const XmlDoc doc = XmlDoc::load(dir + "/case.xml");
  MotionOptions opt;
  opt.time_max = 20;
  return MotionSet::read(doc, read_case(doc), opt);
}

TEST(ObjectMotion, RectilinearFromAFileIsInterpolatedFromItsFirstRow) {
  // Positions relative to the first row, linear between rows, held after the last; a header
  // line and semicolons are read; the segment's time is the file's.
  const MotionSet m = motion_with_file(
      "rect", "paddle.csv", "time;x;y;z\n0;5;0;1\n1;5.5;0;1\n3;4.5;0;2\n",
      R"(<objreal ref="1"><begin mov="1" start="1"/><mvrectfile id="1" duration="10">
         <file name="paddle.csv" fields="4" fieldtime="0" fieldx="1" fieldy="2" fieldz="3"/>
         </mvrectfile></objreal>)");
  expect_near(at(m, 0.5, {0, 0, 0}), {0, 0, 0});
  expect_near(at(m, 1.5, {0, 0, 0}), {0.25, 0, 0});
  expect_near(at(m, 3.0, {0, 0, 0}), {0, 0, 0.5});
  expect_near(at(m, 9.0, {0, 0, 0}), {-0.5, 0, 1});
  expect_near(m.velocity(1, 1.5, {}), {0.5, 0, 0});
  expect_near(m.velocity(1, 2.5, {}), {-0.5, 0, 0.5});
  expect_near(m.velocity(1, 9.0, {}), {0, 0, 0});
  expect_velocity_matches(m, 2.7);
}

TEST(ObjectMotion, MvfileIsMvrectfile) {
  // DualSPHysics 4's name, which DesignSPHysics still writes: the same table, the same motion.
  const std::string table = "time;x;y;z\n0;5;0;1\n1;5.5;0;1\n3;4.5;0;2\n";
  const MotionSet rect = motion_with_file(
      "mvrectfile", "p.csv", table,
      R"(<objreal ref="1"><begin mov="1" start="0"/><mvrectfile id="1" duration="10">
         <file name="p.csv" fields="4" fieldtime="0" fieldx="1" fieldy="2" fieldz="3"/>
         </mvrectfile></objreal>)");
  const MotionSet file =
      motion_with_file("mvfile", "p.csv", table,
                       R"(<objreal ref="1"><begin mov="1" start="0"/><mvfile id="1" duration="10">
         <file name="p.csv" fields="4" fieldtime="0" fieldx="1" fieldy="2" fieldz="3"/>
         </mvfile></objreal>)");
  for (const double t : {0.5, 1.5, 2.5, 4.0}) {
    expect_near(at(file, t, {0, 0, 0}), at(rect, t, {0, 0, 0}));
    expect_near(file.velocity(1, t, {}), rect.velocity(1, t, {}));
  }
  expect_near(at(file, 1.5, {0, 0, 0}), {0.25, 0, 0.25});  // 5.5 - 0.25, 1 + 0.25
}

TEST(ObjectMotion, RotationFromAFileTurnsAsMvrotDoes) {
  // Angles in degrees against time, relative to the first; the same convention as <mvrot>:
  // axisp1 (0, -1, 0) to axisp2 (0, 1, 0) turns x towards z for a positive angle.
  const MotionSet m = motion_with_file(
      "rot", "flap.dat", "0\t2\n1\t92\n2\t92\n",
      R"(<objreal ref="1"><begin mov="1" start="0"/><mvrotfile id="1" duration="10" anglesunits="degrees">
         <file name="flap.dat"/><axisp1 x="0" y="-1" z="0"/><axisp2 x="0" y="1" z="0"/>
         </mvrotfile></objreal>)");
  const MotionSet ref = motion_of(R"(<objreal ref="1"><begin mov="1" start="0"/>
      <mvrot id="1" duration="1" anglesunits="degrees"><vel ang="90"/>
      <axisp1 x="0" y="-1" z="0"/><axisp2 x="0" y="1" z="0"/></mvrot></objreal>)");
  expect_near(at(m, 1.0, {1, 0, 0}), at(ref, 1.0, {1, 0, 0}));
  expect_near(at(m, 0.5, {1, 0, 0.2}), at(ref, 0.5, {1, 0, 0.2}));
  expect_near(m.velocity(1, 0.5, {1, 0, 0}), ref.velocity(1, 0.5, {1, 0, 0}));
  expect_near(m.velocity(1, 1.5, {1, 0, 0}), {0, 0, 0});
}

TEST(ObjectMotion, MotionFilesThatCannotBeUsedAreRefused) {
  const auto refused = [](const std::string& folder, const std::string& table,
                          const std::string& words) {
    try {
      motion_with_file(
          folder, "m.csv", table,
          R"(<objreal ref="1"><begin mov="1" start="0"/><mvrectfile id="1" duration="1">
                          <file name="m.csv"/></mvrectfile></objreal>)");
      ADD_FAILURE() << "accepted; expected " << words;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused("decreasing", "0 0 0 0\n1 1 0 0\n1 2 0 0\n", "does not increase");
  refused("short", "0 0 0 0\n1 1 0\n", "has 3 fields, not 4");
  refused("one_row", "0 0 0 0\n", "fewer than two times");
  refused("bad_line", "0 0 0 0\n1 x 0 0\n", "is not a line of numbers");
  try {
    const std::string dir = std::string(BREAKWATER_BINARY_DIR) + "/test_motion_files/missing";
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/case.xml") << test::motion_case(
        R"(<objreal ref="1"><begin mov="1" start="0"/><mvrectfile id="1" duration="1">
           <file name="none.csv"/></mvrectfile></objreal>)");
    const XmlDoc doc = XmlDoc::load(dir + "/case.xml");
    MotionOptions opt;
    MotionSet::read(doc, read_case(doc), opt);
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be read"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sph::solver
