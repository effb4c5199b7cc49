// The integrators on one fluid particle in a harmonic force a = -w^2 x (dt = 1, so w is w dt):
// the growth per step of its amplitude sqrt(x^2 + (v / w)^2) against the spectral radius of
// each scheme's step (docs/STABILITY.md, "Why Verlet's margin is narrow").

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "io/particle_arrays.hpp"
#include "solver/integrate/integrators.hpp"
#include "solver/state/particle_state.hpp"

namespace sph::solver {
namespace {

constexpr float kRho0 = 1000.0f;

struct Oscillator {
  ParticleState s;
  Derivatives d;
  double w;

  Oscillator(double w_dt, int step_algorithm) : w(w_dt) {
    s.owned = 1;
    s.pos = {1.0, 0.0, 0.0};
    s.vel = {0.0f, 0.0f, 0.0f};
    s.rho = {kRho0};
    s.type = {static_cast<std::uint8_t>(ParticleType::kFluid)};
    s.id = {0};
    s.mk = {0};
    allocate_history(s, step_algorithm);
    d.resize(1);
  }
  void force() { d.ace[0] = static_cast<float>(-w * w * s.pos[0]); }
  double amplitude() const { return std::hypot(s.pos[0], static_cast<double>(s.vel[0]) / w); }
  void verlet(bool euler) {
    force();
    verlet_step(s, d, 1.0, euler, kRho0);
  }
  void symplectic() {
    force();
    symplectic_predictor(s, d, 1.0, kRho0);
    force();
    symplectic_corrector(s, d, 1.0, kRho0);
  }
};

/// Growth per step of the amplitude between steps `from` and `to` of a run of `to` steps.
template <class Step>
double growth_per_step(Oscillator& o, int from, int to, Step step) {
  double a_from = 0;
  for (int k = 0; k < to; ++k) {
    if (k == from) a_from = o.amplitude();
    step(k);
  }
  return std::pow(o.amplitude() / a_from, 1.0 / (to - from));
}

TEST(Integrators, VerletAmplifiesAnUndampedOscillationAtEveryStep) {
  // Spectral radius of x' = x + v - w^2 x / 2, v' = v_prev - 2 w^2 x: 1.001813 at w dt 0.4 and
  // 1.010887 at 0.6 (about 1 + (w dt)^4 / 16 for small w dt); with an Euler step every 40,
  // 1.002353 and 1.012169 per step over the cycle. The amplitude's own modulation over a
  // period moves the measured rate by under 1e-4 over 2,000 steps.
  const struct {
    double w;
    int verlet_steps;
    double radius;
  } cases[] = {{0.4, 0, 1.001813}, {0.6, 0, 1.010887}, {0.4, 40, 1.002353}, {0.6, 40, 1.012169}};
  for (const auto& c : cases) {
    Oscillator o(c.w, 1);
    const double g = growth_per_step(o, 400, 2400, [&](int k) {
      o.verlet(c.verlet_steps > 0 && (k + 1) % c.verlet_steps == 0);
    });
    EXPECT_NEAR(g, c.radius, 1e-4) << "w dt " << c.w << ", Euler every " << c.verlet_steps;
  }
}

TEST(Integrators, VerletGrowsTheAlternatingSolutionOfADampingForce) {
  // a = -g v, a drag (as artificial viscosity is; density diffusion is the same on rho): the
  // 2 dt step v' = v_prev - 2 g v has the roots -g +- sqrt(1 + g^2), and the second,
  // -(g + sqrt(1 + g^2)), alternates in sign and grows: 1.051249 per step at g dt 0.05
  // (Richardson's scheme for the heat equation, unstable at every dt). The Euler step goes on
  // from v alone and drops it: with one every 40 steps the cycle decays, 0.952030 per step
  // (computed from the product of the step matrices), close to the drag's own exp(-0.05) = 0.951.
  // The instability of the sweep in docs/STABILITY.md is this growth acting on the fluid's
  // acoustic oscillation, which the Euler step amplifies in turn.
  constexpr double g = 0.05;
  for (const auto& [verlet_steps, radius] : {std::pair{0, 1.051249}, std::pair{40, 0.952030}}) {
    Oscillator o(1.0, 1);
    o.s.vel[0] = 1.0f;
    o.s.vel_prev[0] = 1.0f;
    const auto step = [&](int k) {
      o.d.ace[0] = static_cast<float>(-g * o.s.vel[0]);
      verlet_step(o.s, o.d, 1.0, verlet_steps > 0 && (k + 1) % verlet_steps == 0, kRho0);
    };
    // From step 200 to 400: cycle boundaries for the Euler case; for the pure 2 dt step the
    // decaying root (0.951 per step) is 1e-7 of the growing one by step 200.
    double a_from = 0;
    for (int k = 0; k < 400; ++k) {
      if (k == 200) a_from = std::abs(o.s.vel[0]);
      step(k);
    }
    const double measured = std::pow(std::abs(o.s.vel[0]) / a_from, 1.0 / 200);
    EXPECT_NEAR(measured, radius, 1e-5) << "Euler every " << verlet_steps;
  }
}

TEST(Integrators, VerletWithDensityDiffusionAndLongEulerIntervalsIsWarned) {
  Parameters p;
  p.step_algorithm = 1;
  p.density_dt = 2;
  p.verlet_steps = 40;
  const auto w = integrator_warnings(p, 0.2);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("VerletSteps 40 (CFL 0.2)"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("set VerletSteps 10"), std::string::npos) << w[0];
  p.verlet_steps = 10;  // the interval that holds the margin
  EXPECT_TRUE(integrator_warnings(p, 0.2).empty());
  p.verlet_steps = 40;
  p.density_dt = 0;  // no damping term for the 2 dt step to grow: VerletSteps 40 holds CFL 0.6
  EXPECT_TRUE(integrator_warnings(p, 0.2).empty());
  p.density_dt = 2;
  p.step_algorithm = 2;
  EXPECT_TRUE(integrator_warnings(p, 0.2).empty());
}

TEST(Integrators, SymplecticIsNeutralUpToTwiceTheOscillationTimeScale) {
  for (double w : {0.4, 1.0, 1.9}) {
    Oscillator o(w, 2);
    double largest = 0;
    for (int k = 0; k < 5000; ++k) {
      o.symplectic();
      largest = std::max(largest, o.amplitude());
    }
    // Bounded: the invariant of the scheme is an ellipse that departs from the circle as w dt
    // nears 2 (semi-axes in the ratio 1 / sqrt(1 - (w dt / 2)^2), 3.2 at 1.9), nothing grows.
    EXPECT_LT(largest, 1.0 / std::sqrt(1.0 - w * w / 4.0) + 1e-3) << "w dt " << w;
  }
  // Past w dt = 2 it diverges: spectral radius 1.877 at 2.1.
  Oscillator o(2.1, 2);
  const double g = growth_per_step(o, 10, 40, [&](int) { o.symplectic(); });
  EXPECT_NEAR(g, 1.877, 0.01);
}

}  // namespace
}  // namespace sph::solver
