// Wave paddles read from case.xml: stroke signals, rigid motion, second order, ramps, the CSV of
// the paddle motion and theoretical elevation, and bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "solver/motion/motion.hpp"
#include "solver/motion/wave_theory.hpp"
#include "unit/motion/motion_case.hpp"

namespace sph::solver {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;
const std::string kNull =
    R"(<objreal ref="1"><begin mov="1" start="0"/><mvnull id="1"/></objreal>)";

std::string piston(const std::string& extra = "", const std::string& order = "1") {
  return R"(<wavepaddles><piston>
<mkbound value="1"/><start value="0.5"/><duration value="0"/><depth value="0.6"/>
<pistondir x="1" y="0" z="0"/><waveorder value=")" +
         order + R"("/><waveheight value="0.05"/>
<waveperiod value="1.5"/><gainstroke value="1"/><phase value="0"/>)" +
         extra + "\n</piston></wavepaddles>";
}

MotionSet read_motion(const std::string& motion, const std::string& special,
                      MotionOptions opt = {}) {
  const std::string xml = test::motion_case(motion, special);
  const XmlDoc doc = XmlDoc::parse(xml, "case.xml");
  return MotionSet::read(doc, read_case(doc), opt);
}

const WavePaddle& only_paddle(const MotionSet& m) {
  EXPECT_EQ(m.paddles().size(), 1u);
  return *m.paddles().at(0);
}

TEST(Wavemaker, PistonFollowsBieselsStroke) {
  const MotionSet m = read_motion(kNull, piston());
  const WavePaddle& p = only_paddle(m);
  EXPECT_EQ(m.body(1), &p);  // the paddle drives mkbound 1 instead of its <mvnull>
  const double w = 2 * kPi / 1.5, k = wave_number(w, 0.6, kG);
  const double half_stroke = 0.05 / 2 / piston_transfer(k * 0.6);
  for (const double t : {0.2, 0.5, 0.9, 1.7, 3.3}) {
    const double expected = t <= 0.5 ? 0 : half_stroke * std::sin(w * (t - 0.5));
    EXPECT_NEAR(p.stroke(t), expected, 1e-15);
    const RigidTransform tr = m.transform(1, t);
    EXPECT_TRUE(tr.is_translation());
    EXPECT_NEAR(tr.t.x, expected, 1e-15);
    EXPECT_EQ(tr.t.z, 0);
    const double h = 1e-6;
    EXPECT_NEAR(m.velocity(1, t + 0.01, {}).x,
                (p.stroke(t + 0.01 + h) - p.stroke(t + 0.01 - h)) / (2 * h), 1e-7);
  }
  // The elevation in front of the paddle: H/2 cos(w tau - k x), in phase with the paddle's
  // velocity.
  EXPECT_NEAR(p.elevation(2.0, 1.1), 0.025 * std::cos(w * 0.6 - k * 2.0), 1e-15);
}

TEST(Wavemaker, SecondOrderAddsMadsensHarmonic) {
  const MotionSet m = read_motion(kNull, piston("", "2"));
  const WavePaddle& p = only_paddle(m);
  const double w = 2 * kPi / 1.5, k = wave_number(w, 0.6, kG);
  const double s1 = 0.05 / 2 / piston_transfer(k * 0.6),
               s2 = madsen_second_order_amplitude(0.05, k, 0.6);
  const double tau = 0.37;
  EXPECT_NEAR(p.stroke(0.5 + tau), s1 * std::sin(w * tau) + s2 * std::sin(2 * w * tau), 1e-15);
  EXPECT_NE(s2, 0.0);
}

TEST(Wavemaker, SecondOrderFlapAddsItsHarmonic) {
  const MotionSet m =
      read_motion(kNull, R"(<wavepaddles><flap><mkbound value="1"/><start value="0"/>
<depth value="0.6"/><variabledraft value="0.1"/><flapaxis0 x="0" y="0" z="-0.1"/><flapaxis1 x="0" y="1" z="-0.1"/>
<waveorder value="2"/><waveheight value="0.04"/><waveperiod value="1.2"/><phase value="0.25"/></flap></wavepaddles>)");
  const WavePaddle& p = only_paddle(m);
  const double w = 2 * kPi / 1.2, k = wave_number(w, 0.6, kG);
  const double s1 = 0.02 / flap_transfer(k, 0.6, 0.1);
  const HarmonicStroke s2 = flap_second_order_stroke(0.04, k, 0.6, 0.1, kG);
  const double t = 0.37, th = w * t + kPi / 4;
  const double x2 = s2.amplitude * (std::sin(2 * th + s2.phase) - std::sin(kPi / 2 + s2.phase));
  EXPECT_NEAR(p.stroke(t), s1 * (std::sin(th) - std::sin(kPi / 4)) + x2, 1e-15);
  EXPECT_NE(s2.amplitude, 0.0);
  // The theoretical elevation carries Stokes's bound harmonic, as for the piston.
  const double eta2 = stokes_second_order_elevation(0.04, k, 0.6);
  EXPECT_NEAR(p.elevation(1.0, t), 0.02 * std::cos(th - k) + eta2 * std::cos(2 * (th - k)), 1e-15);
  // The run is told what the correction leaves out and how it measured.
  bool warned = false;
  for (const std::string& w : m.warnings())
    warned |= w.find("waveorder 2 on a flap") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(Wavemaker, AFlapUnderMdbcAsksForTheNoPenetrationCondition) {
  // Water gets into the bed at a flap's foot under mDBC unless NoPenetration is on: the run
  // says so; not under DBC, not with the condition, not for a piston.
  const std::string flap = R"(<wavepaddles><flap><mkbound value="1"/><start value="0"/>
<depth value="0.6"/><flapaxis0 x="0" y="0" z="-0.6"/><flapaxis1 x="0" y="1" z="-0.6"/>
<waveheight value="0.04"/><waveperiod value="1.2"/></flap></wavepaddles>)";
  auto warned = [](const std::string& special, const std::string& parameters) {
    const std::string xml = test::motion_case(kNull, special, parameters);
    const XmlDoc doc = XmlDoc::parse(xml, "case.xml");
    const MotionSet m = MotionSet::read(doc, read_case(doc), {});
    int n = 0;
    for (const std::string& w : m.warnings())
      n += w.find("NoPenetration") != std::string::npos ? 1 : 0;
    return n;
  };
  const std::string mdbc = R"(<parameter key="Boundary" value="2"/>)";
  EXPECT_EQ(warned(flap, mdbc), 1);
  EXPECT_EQ(warned(flap, mdbc + R"(<parameter key="NoPenetration" value="1"/>)"), 0);
  EXPECT_EQ(warned(flap, ""), 0);
  EXPECT_EQ(warned(piston(), mdbc), 0);
}

TEST(Wavemaker, RampPhaseGainAndDuration) {
  const MotionSet m =
      read_motion(kNull, R"(<wavepaddles><piston><mkbound value="1"/><start value="1"/>
<duration value="6"/><depth value="0.6"/><waveheight value="0.05"/><waveperiod value="1.5"/>
<gainstroke value="2"/><phase value="0.5"/><ramp value="2"/></piston></wavepaddles>)");
  const WavePaddle& p = only_paddle(m);
  const double w = 2 * kPi / 1.5, k = wave_number(w, 0.6, kG);
  const double x = 2 * 0.05 / 2 / piston_transfer(k * 0.6);  // gain 2
  const double tau = 0.4;                                    // ramp over 2 periods = 3 s
  EXPECT_NEAR(p.stroke(1 + tau), tau / 3 * x * std::sin(w * tau + kPi / 2), 1e-15);
  EXPECT_NEAR(p.stroke(5), x * std::sin(w * 4 + kPi / 2), 1e-15);
  EXPECT_EQ(p.stroke(20), p.stroke(7));  // holds after start + duration
  EXPECT_EQ(m.velocity(1, 8, {}).x, 0.0);
}

TEST(Wavemaker, FlapTurnsAboutItsHinge) {
  const MotionSet m =
      read_motion(kNull, R"(<wavepaddles><flap><mkbound value="1"/><start value="0"/>
<depth value="0.6"/><variabledraft value="0.1"/><flapaxis0 x="0" y="0" z="-0.1"/><flapaxis1 x="0" y="1" z="-0.1"/>
<waveheight value="0.04"/><waveperiod value="1.2"/><phase value="0"/></flap></wavepaddles>)");
  const WavePaddle& p = only_paddle(m);
  const double w = 2 * kPi / 1.2, k = wave_number(w, 0.6, kG);
  const double x = 0.02 / flap_transfer(k, 0.6, 0.1);
  const double t = 0.27;
  EXPECT_NEAR(p.stroke(t), x * std::sin(w * t), 1e-15);
  // The flap point at the still-water level (0.7 m above the hinge) moves by the stroke in x.
  const Vec3 top = m.transform(1, t).apply({0, 0, 0.6});
  EXPECT_NEAR(std::tan(std::atan2(top.x, top.z + 0.1)) * 0.7, p.stroke(t), 1e-12);
  EXPECT_GT(top.x * p.stroke(t), 0);  // a positive stroke moves it along +x (axis +y: y x up)
  EXPECT_NEAR(std::hypot(top.x, top.z + 0.1), 0.7, 1e-12);
  const double h = 1e-6;
  const Vec3 fd =
      (m.transform(1, t + h).apply({0, 0, 0.6}) - m.transform(1, t - h).apply({0, 0, 0.6})) /
      (2 * h);
  const Vec3 v = m.velocity(1, t, top);
  EXPECT_NEAR(v.x, fd.x, 1e-7);
  EXPECT_NEAR(v.z, fd.z, 1e-7);
}

TEST(Wavemaker, SpectrumPaddleIsReproducible) {
  const std::string special =
      R"(<wavepaddles><piston_spectrum><mkbound value="1"/><depth value="0.6"/>
<spectrum value="jonswap"/><discretization value="stretched"/><waveheight value="0.04"/><waveperiod value="1.4"/>
<peakcoef value="3.3"/><waves value="40"/><randomseed value="11"/><serieini value="0" autofit="true"/>
<ramptime value="2"/></piston_spectrum></wavepaddles>)";
  const MotionSet a = read_motion(kNull, special), b = read_motion(kNull, special);
  const WavePaddle &pa = only_paddle(a), &pb = only_paddle(b);
  EXPECT_EQ(pa.spec().components.size(), 40u);
  for (const double t : {0.3, 2.5, 7.1}) EXPECT_EQ(pa.stroke(t), pb.stroke(t));
  double m0 = 0;
  for (const auto& c : pa.spec().components) m0 += 0.5 * c.amplitude * c.amplitude;
  EXPECT_NEAR(4 * std::sqrt(m0), 0.04, 4e-4);
}

TEST(Wavemaker, WritesTheMotionCsv) {
  const MotionSet m =
      read_motion(kNull, piston(R"(<savemotion periods="4" periodsteps="20" xpos="2" zpos="-0.3"/>
<savemotion xpos="0"/>)"));
  const std::string dir = test::fresh_dir("wavemaker_csv");
  const auto paths = m.write_wavemaker_files(dir);
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(paths[0], dir + "/wavemaker_1.csv");
  EXPECT_EQ(paths[1], dir + "/wavemaker_1_2.csv");
  std::ifstream in(paths[0]);
  std::string line, header;
  std::getline(in, header);
  EXPECT_EQ(header, "time_s,displacement_m,velocity_ms,elevation_m,u_ms,w_ms");
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 87);  // t = 0 ... 0.5 + 4 periods of 1.5 s, every 1.5 / 20 s
  std::ifstream second(paths[1]);
  std::getline(second, header);
  EXPECT_EQ(header, "time_s,displacement_m,velocity_ms,elevation_m");
  rows = 0;
  while (std::getline(second, line)) ++rows;
  EXPECT_EQ(rows, 11);  // the case's TimeMax 1 s at its TimeOut 0.1 s
  std::filesystem::remove_all(dir);
}

TEST(Wavemaker, WarnsAboutBreakingWaves) {
  const MotionSet m =
      read_motion(kNull, R"(<wavepaddles><piston><mkbound value="1"/><depth value="0.6"/>
<waveheight value="0.3"/><waveperiod value="0.8"/></piston></wavepaddles>)");
  ASSERT_FALSE(m.warnings().empty());
  EXPECT_NE(m.warnings()[0].find("the waves break"), std::string::npos) << m.warnings()[0];
  EXPECT_NE(m.warnings()[0].find("case.xml:"), std::string::npos) << m.warnings()[0];
}

void expect_paddle_error(const std::string& motion, const std::string& special,
                         const std::string& needle, const std::string& words,
                         std::optional<std::vector<int>> present = std::nullopt) {
  const std::string xml = test::motion_case(motion, special);
  test::expect_input_error(xml, needle.empty() ? 0 : test::line_of(xml, needle), words,
                           [&](const XmlDoc& doc, const CaseDef& c) {
                             MotionOptions opt;
                             opt.present_mkbounds = present;
                             MotionSet::read(doc, c, opt);
                           });
}

TEST(WavemakerErrors, PaddleWithoutObjreal) {
  expect_paddle_error(R"(<objreal ref="2"><begin mov="1" start="0"/><mvnull id="1"/></objreal>)",
                      piston(), "<mkbound", "has no <objreal> in <motion>");
}

TEST(WavemakerErrors, PaddleWithoutParticles) {
  expect_paddle_error(kNull, piston(), "<piston>", "has no particles", std::vector<int>{0, 2});
}

TEST(WavemakerErrors, PaddleOnAMovingObjreal) {
  expect_paddle_error(
      R"(<objreal ref="1"><begin mov="1" start="0"/><mvrect id="1" duration="1"><vel x="1" y="0" z="0"/></mvrect></objreal>)",
      piston(), "<piston>", "not supported yet");
}

TEST(WavemakerErrors, BadValues) {
  expect_paddle_error(kNull, R"(<wavepaddles><piston><mkbound value="1"/>
<depth value="0"/><waveheight value="0.05"/><waveperiod value="1.5"/></piston></wavepaddles>)",
                      "<depth", "depth = 0 must be positive");
  expect_paddle_error(kNull, R"(<wavepaddles><flap><mkbound value="1"/><depth value="0.6"/>
<flapaxis0 x="0" y="0" z="0"/><flapaxis1 x="0" y="1" z="0"/><waveorder value="3"/><waveheight value="0.05"/><waveperiod value="1.5"/></flap></wavepaddles>)",
                      "<waveorder", "waveorder must be 1 or 2");
  expect_paddle_error(kNull, R"(<wavepaddles><flap><mkbound value="1"/><depth value="0.6"/>
<flapaxis0 x="0" y="0" z="0"/><flapaxis1 x="0" y="1" z="0.5"/><waveheight value="0.05"/><waveperiod value="1.5"/></flap></wavepaddles>)",
                      "<flapaxis1", "not horizontal");
  expect_paddle_error(kNull,
                      R"(<wavepaddles><piston_spectrum><mkbound value="1"/><depth value="0.6"/>
<discretization value="cosstretched"/><waveheight value="0.05"/><waveperiod value="1.5"/></piston_spectrum></wavepaddles>)",
                      "<discretization", "cosstretched is not supported yet");
  expect_paddle_error(
      kNull, R"(<wavepaddles><piston_focused><mkbound value="1"/></piston_focused></wavepaddles>)",
      "<piston_focused", "not supported yet");
  expect_paddle_error(kNull, piston("<pistondirection x=\"1\" y=\"0\" z=\"0\"/>"),
                      "<pistondirection", "<pistondirection> inside <piston> is not supported");
}

}  // namespace
}  // namespace sph::solver
