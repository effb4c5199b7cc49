// Dispersion relation, paddle transfer functions, Madsen's second order, breaking warnings.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/motion/wave_theory.hpp"

namespace sph::solver {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;

TEST(Dispersion, NewtonAgreesWithBisection) {
  for (const double depth : {0.05, 0.5, 3.0, 40.0, 4000.0}) {
    for (const double period : {0.3, 1.0, 2.5, 9.5, 30.0}) {
      const double w = 2 * kPi / period;
      const double k = wave_number(w, depth, kG);
      EXPECT_NEAR(k, wave_number_bisection(w, depth, kG), 1e-12 * k) << depth << " " << period;
      EXPECT_NEAR(kG * k * std::tanh(k * depth), w * w, 1e-12 * w * w);
    }
  }
}

TEST(Dispersion, TabulatedDepthRatios) {
  // Tables of d/L against d/L0 (L0 = g T^2 / 2 pi), e.g. the Shore Protection Manual's:
  // d/L0 = 0.1 -> d/L = 0.1410; d/L0 = 0.5 -> d/L = 0.5018 (deep water: tanh(kd) = 0.9963).
  const double period = 2.0, l0 = kG * period * period / (2 * kPi);
  for (const auto& [ratio0, ratio] : {std::pair{0.1, 0.1410}, std::pair{0.5, 0.5018}}) {
    const double depth = ratio0 * l0;
    const double k = wave_number(2 * kPi / period, depth, kG);
    EXPECT_NEAR(depth * k / (2 * kPi), ratio, 1e-4);
  }
  // Shallow water: k -> w / sqrt(g d).
  const double w = 0.1, d = 1.0;
  EXPECT_NEAR(wave_number(w, d, kG), w / std::sqrt(kG * d),
              1e-3 * w / std::sqrt(kG * d));  // (kd)^2/6 = 2e-4
}

TEST(Transfer, BieselPistonAgainstHandValues) {
  // 2 (cosh 2kd - 1) / (sinh 2kd + 2kd) by hand.
  EXPECT_NEAR(piston_transfer(0.5), 0.49934, 5e-5);
  EXPECT_NEAR(piston_transfer(1.0), 0.98178, 5e-5);
  EXPECT_NEAR(piston_transfer(2.0), 1.68158, 5e-5);
  EXPECT_NEAR(piston_transfer(1e-4), 1e-4, 1e-10);  // shallow: kd
  EXPECT_DOUBLE_EQ(piston_transfer(500), 2.0);      // deep: 2, no overflow
}

TEST(Transfer, FlapAgainstHandValuesAndLimits) {
  // Hinge on the bottom: 4 sinh(kd) (kd sinh kd - cosh kd + 1) / (kd (sinh 2kd + 2kd)).
  EXPECT_NEAR(flap_transfer(1.0, 1.0, 0), 0.52809, 5e-5);
  EXPECT_NEAR(flap_transfer(0.01, 1.0, 0), 0.005, 1e-6);                // shallow: kd / 2
  EXPECT_NEAR(flap_transfer(50.0, 1.0, 0), 2 * (1 - 1 / 50.0), 1e-12);  // deep: 2 (1 - 1/kd)
  // A hinge far below the bottom moves the whole water column alike: a piston.
  EXPECT_NEAR(flap_transfer(1.3, 1.0, 1e7), piston_transfer(1.3), 1e-6);
  // A hinge halfway up makes less wave than one on the bottom; continuous across zero.
  EXPECT_LT(flap_transfer(1.0, 1.0, -0.5), flap_transfer(1.0, 1.0, 0));
  EXPECT_NEAR(flap_transfer(1.0, 1.0, -1e-9), flap_transfer(1.0, 1.0, 1e-9), 1e-8);
}

TEST(SecondOrder, MadsenLimits) {
  const double h = 0.1, d = 1.0;
  // Deep water: X2 -> -H^2 / (32 d), a vanishing part of the first-order stroke S/2 = H/4.
  const double deep = madsen_second_order_amplitude(h, 10.0, d);
  EXPECT_NEAR(deep, -h * h / (32 * d), 1e-9);
  EXPECT_LT(std::abs(deep) / (h / 2 / piston_transfer(10.0)), 0.013);
  // ... |X2| / (S/2) = H / (8 d): 1.25e-4 in 100 m of water.
  EXPECT_NEAR(std::abs(madsen_second_order_amplitude(h, 100.0, 100.0)) / (h / 4), h / (8 * 100.0),
              1e-12);
  // Shallow water: X2 -> 3 H^2 / (32 d (kd)^3), growing with the Ursell number.
  const double kd = 0.05;
  EXPECT_NEAR(madsen_second_order_amplitude(h, kd / d, d) / (3 * h * h / (32 * d * kd * kd * kd)),
              1.0, 0.01);
  // Stokes's bound harmonic in deep water: H^2 k / 8.
  EXPECT_NEAR(stokes_second_order_elevation(h, 30.0, d), h * h * 30 / 8, 1e-12);
}

/// The flap's second-order stroke for a hinge on the bottom in closed form (f = s/d), the
/// integrals of flap_second_order_amplitude() done by hand: checks its quadrature and scaling.
double flap_second_order_closed_form(double height, double k, double d) {
  const double kd = k * d, w = std::sqrt(kG * k * std::tanh(kd)), k2 = wave_number(2 * w, d, kG);
  const double a = height / 2, amp_u = kG * a * k / w, x1 = a / flap_transfer(k, d, 0);
  const auto j = [&](double g) {
    return d * std::sinh(g * d) / g - (std::cosh(g * d) - 1) / (g * g);
  };
  const double f2 = j(k2) / d;
  const double sinh_cosh =
      0.5 * ((std::cosh((k + k2) * d) - 1) / (k + k2) + (std::cosh((k - k2) * d) - 1) / (k - k2));
  const double s_cosh_cosh = 0.5 * (j(k + k2) + j(k - k2));
  const double p = (sinh_cosh + k * s_cosh_cosh) / (d * std::cosh(kd));
  const double q = 0.5 * (std::sinh((2 * k + k2) * d) / (2 * k + k2) +
                          std::sinh((2 * k - k2) * d) / (2 * k - k2));
  return (0.75 * w * k * a * a * q / std::pow(std::sinh(kd), 4) - 0.5 * amp_u * x1 * p) /
         (2 * w * f2);
}

TEST(SecondOrder, FlapStrokeAgainstItsClosedForm) {
  for (const double kd : {0.3, 0.8, 1.5, 3.0, 5.0, 30.0, 100.0}) {
    const double d = 0.6, k = kd / d;
    const double closed = flap_second_order_closed_form(0.04, k, d);
    EXPECT_NEAR(flap_second_order_amplitude(0.04, k, d, 0, kG), closed, 1e-10 * std::abs(closed))
        << "kd " << kd;
  }
  // Hinge 1 mm either side of the bottom: the same stroke (the profile changes continuously).
  const double k = 1.2 / 0.6;
  EXPECT_NEAR(flap_second_order_amplitude(0.04, k, 0.6, 1e-3, kG),
              flap_second_order_amplitude(0.04, k, 0.6, -1e-3, kG),
              1e-2 * std::abs(flap_second_order_amplitude(0.04, k, 0.6, 0, kG)));
  // Deep water, where the plain formulas overflow (kd > 140): the limit X2 = -(ka/5) X1, the
  // bound term gone and the flap's profile 1 over the wave's depth (the projections reduce to
  // exponentials: F2 = 1/(8k), P = 1/10, scaled), approached with a 1/kd correction.
  for (const double kd : {300.0, 3000.0}) {
    const double d = 0.6, k = kd / d, h = 0.01 * 2 * kPi / k;  // steepness 1 %
    const double x1 = h / 2 / flap_transfer(k, d, 0);
    const double ratio = flap_second_order_amplitude(h, k, d, 0, kG) / (x1 * k * h / 2);
    EXPECT_NEAR(ratio, -0.2, 0.3 / kd) << "kd " << kd;
  }
}

TEST(SecondOrder, FlapTheoryOnAPistonProfileIsMadsensInShallowWater) {
  // A hinge 10^7 depths down makes the flap a piston (f = 1): the progressive-mode theory then
  // agrees with Madsen's long-wave result to fourth order in kd (their difference falls 16-fold
  // per halving of kd: 5.9e-4 at kd 0.2, 3.6e-5 at 0.1, 2.2e-6 at 0.05).
  const double d = 1.0;
  double previous = 0;
  for (const double kd : {0.2, 0.1, 0.05}) {
    const double h = 0.01 * kd;  // the same Ursell number: second order stays a correction
    const double flap = flap_second_order_amplitude(h, kd / d, d, 1e7 * d, kG);
    const double madsen = madsen_second_order_amplitude(h, kd / d, d);
    const double difference = std::abs(flap / madsen - 1);
    EXPECT_LT(difference, 0.01 * std::pow(kd / 0.2, 4) * 2)
        << "kd " << kd;  // 2x the measured ~6e-4 (kd/0.2)^4
    if (previous > 0) {
      EXPECT_NEAR(previous / difference, 16, 2) << "kd " << kd;
    }
    previous = difference;
  }
}

TEST(SecondOrder, CompleteFlapStrokeLimitsAndConvergence) {
  const double d = 0.3, k = wave_number(2 * kPi / 1.8, d, kG);  // kd 0.65
  // No evanescent mode: the progressive-mode stroke, in phase with sin(2 theta).
  const HarmonicStroke none = flap_second_order_stroke(0.05, k, d, 0, kG, 0);
  EXPECT_NEAR(none.amplitude, flap_second_order_amplitude(0.05, k, d, 0, kG), 1e-15);
  EXPECT_NEAR(none.phase, 0, 1e-12);
  // The modes' sum converges: 200 and 400 modes within 1e-3.
  const HarmonicStroke m200 = flap_second_order_stroke(0.05, k, d, 0, kG, 200);
  const HarmonicStroke m400 = flap_second_order_stroke(0.05, k, d, 0, kG, 400);
  EXPECT_NEAR(m200.amplitude, m400.amplitude, 1e-3 * m400.amplitude);
  EXPECT_NEAR(m200.phase, m400.phase, 1e-2);
  // A flap hinged far below is a piston; in shallow water a piston fits the wave's uniform
  // velocity, its evanescent modes are weak, and the complete stroke is Madsen's.
  for (const double kd : {0.05, 0.1}) {
    const double h = 0.01 * kd;
    const HarmonicStroke piston = flap_second_order_stroke(h, kd / d, d, 1e7 * d, kG, 200);
    const double madsen = madsen_second_order_amplitude(h, kd / d, d);
    EXPECT_NEAR(piston.amplitude / madsen, 1, 2e-3) << "kd " << kd;
    EXPECT_NEAR(piston.phase, 0, 1e-3) << "kd " << kd;
  }
}

TEST(SecondOrder, CompleteFlapStrokeAgreesWithAnIndependentSolution) {
  // bench/flap_theory_check.py solves the same second-order problem another way (opposite time
  // convention, the free wave's amplitude from Green's second identity with the forcing
  // integrated by quadrature, no bound potential per pair of modes), 200 modes:
  // d = 0.3 m, H = 0.05 m; {T, hinge below the bottom, amplitude mm, phase deg}.
  struct Case {
    double period, hinge, amplitude_mm, phase_deg;
  };
  const double d = 0.3;
  for (const Case& c : {Case{1.8, 0.0, 0.6671, -69.13}, Case{1.8, 0.015, 0.7495, -42.65},
                        Case{1.4, 0.0, 1.5978, -153.28}}) {
    const double k = wave_number(2 * kPi / c.period, d, kG);
    const HarmonicStroke s = flap_second_order_stroke(0.05, k, d, c.hinge, kG, 200);
    // The two quadratures agree to the 4 digits printed: 1e-3 of the amplitude, 0.05 deg.
    EXPECT_NEAR(1e3 * s.amplitude, c.amplitude_mm, 1e-3 * c.amplitude_mm)
        << "T " << c.period << " l " << c.hinge;
    const double phase = std::remainder(s.phase * 180 / kPi - c.phase_deg, 360.0);
    EXPECT_NEAR(phase, 0, 0.05) << "T " << c.period << " l " << c.hinge;
  }
}

TEST(WaveWarnings, BreakingAndResolution) {
  // T = 1 s in 1 m: L = 1.56 m; H = 0.5 m is far past Miche's limit.
  auto w = wave_warnings(0.5, 1.0, 1.0, kG, 0.01, "case.xml:9 <piston>");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("case.xml:9 <piston>: the waves break: steepness H/L"), std::string::npos)
      << w[0];
  // Depth-limited: H/d = 0.9.
  w = wave_warnings(0.9, 8.0, 1.0, kG, 0.01, "p");
  ASSERT_FALSE(w.empty());
  EXPECT_NE(w.back().find("H/d = 0.9 is above 0.78"), std::string::npos) << w.back();
  // dp = 0.1 m: 15.6 particles per wavelength and 1 per wave height.
  w = wave_warnings(0.1, 1.0, 1.0, kG, 0.1, "p");
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("holds only 15.6 particles (dp = 0.1 m), fewer than 20"), std::string::npos)
      << w[0];
  EXPECT_NE(w[1].find("fewer than 10"), std::string::npos) << w[1];
  EXPECT_TRUE(wave_warnings(0.05, 1.5, 0.6, kG, 0.004, "p").empty());
}

}  // namespace
}  // namespace sph::solver
