// Smoothing kernels and the Tait equation of state against their defining properties:
// unit integral, gradient = derivative, compact support, continuity, EOS linearisation.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <type_traits>

#include "kernels/cubic_spline.hpp"
#include "kernels/tait_eos.hpp"
#include "kernels/wendland.hpp"

namespace sph {
namespace {

constexpr double kPi = std::numbers::pi;

/// Composite Simpson rule of f over [a, b] with `intervals` (even) subintervals.
double simpson(const std::function<double(double)>& f, double a, double b, int intervals) {
  const double step = (b - a) / intervals;
  double sum = f(a) + f(b);
  for (int i = 1; i < intervals; ++i) sum += f(a + i * step) * (i % 2 == 1 ? 4.0 : 2.0);
  return sum * step / 3.0;
}

/// Integral of W over the plane (2D) or space (3D), radially: W is radial, so it is
/// int_0^{2h} W(r) 2 pi r dr or int_0^{2h} W(r) 4 pi r^2 dr. Split at r = h, where the cubic
/// spline changes piece, so Simpson sees smooth integrands.
template <class Kernel>
double integral(const Kernel& k, double h) {
  auto f = [&](double r) {
    const double w = static_cast<double>(k.w(static_cast<typename Kernel::real_type>(r)));
    return Kernel::dim == 2 ? w * 2.0 * kPi * r : w * 4.0 * kPi * r * r;
  };
  return simpson(f, 0.0, h, 20000) + simpson(f, h, 2.0 * h, 20000);
}

template <class Kernel>
class KernelTest : public ::testing::Test {};

using Kernels = ::testing::Types<WendlandKernel<2, double>, WendlandKernel<3, double>,
                                 CubicSplineKernel<2, double>, CubicSplineKernel<3, double>,
                                 WendlandKernel<2, float>, WendlandKernel<3, float>,
                                 CubicSplineKernel<2, float>, CubicSplineKernel<3, float>>;
TYPED_TEST_SUITE(KernelTest, Kernels);

TYPED_TEST(KernelTest, IntegratesToOne) {
  for (double h : {0.01, 0.3, 1.7}) {
    const TypeParam k(h);
    EXPECT_NEAR(integral(k, h), 1.0, 1e-4)
        << TypeParam::name << " dim " << TypeParam::dim << " h " << h;
  }
}

TYPED_TEST(KernelTest, GradFactorIsTheDerivativeOverR) {
  using Real = typename TypeParam::real_type;
  constexpr bool is_double = std::is_same_v<Real, double>;
  const double h = 0.7;
  const TypeParam k(h);
  // Central difference of step e: truncation ~ e^2 |W'''| / 6, rounding ~ eps |W| / e. Both are
  // measured against the scale of dW/dr, aD / h (|W'''| ~ 10 aD / h^3 for these kernels).
  const double e = is_double ? 1e-5 * h : 2e-3 * h;
  const double eps = is_double ? 1e-16 : 6e-8;
  const double scale = static_cast<double>(k.w_at_zero()) / h;
  const double tol = scale * (10.0 * e * e / (h * h) + 4.0 * eps * h / e) * 4.0;
  for (int i = 1; i < 400; ++i) {
    const double r = 2.0 * h * i / 400.0;
    if (r + e >= 2.0 * h) continue;
    const double fd = (static_cast<double>(k.w(static_cast<Real>(r + e))) -
                       static_cast<double>(k.w(static_cast<Real>(r - e)))) /
                      (2.0 * e);
    const double analytic = static_cast<double>(k.grad_factor(static_cast<Real>(r))) * r;
    EXPECT_NEAR(analytic, fd, tol)
        << TypeParam::name << " dim " << TypeParam::dim << " q " << r / h;
  }
  EXPECT_TRUE(std::isfinite(static_cast<double>(k.grad_factor(Real(0)))));
  EXPECT_LT(k.grad_factor(Real(0)), Real(0));  // W decreases from its maximum at r = 0
}

TYPED_TEST(KernelTest, VanishesAtAndBeyondTheSupport) {
  using Real = typename TypeParam::real_type;
  const double h = 0.25;
  const TypeParam k(h);
  EXPECT_EQ(k.support(), static_cast<Real>(2.0 * h));
  for (double q : {2.0, 2.0 + 1e-6, 2.5, 3.0, 10.0, 1e6}) {
    const Real r = static_cast<Real>(q * h);
    EXPECT_EQ(k.w(r), Real(0)) << "q " << q;
    EXPECT_EQ(k.grad_factor(r), Real(0)) << "q " << q;
  }
  EXPECT_EQ(k.w(k.support()), Real(0));
  EXPECT_GT(k.w(static_cast<Real>(1.99 * h)), Real(0));
  EXPECT_EQ(k.w(Real(0)), k.w_at_zero());
  EXPECT_GT(k.w_at_zero(), Real(0));
}

/// The second moment sum_b V (z_b - z_a)^2 F(r_ab) of the kernel over a square (cubic) lattice
/// of spacing dp = 1 around a particle a, V = dp^dim: -1 for an exact gradient of a linear
/// field. At rest the SPH pressure force balances gravity only if grad P times minus this moment
/// equals rho g, so the hydrostatic gradient comes out 1 / |moment| - 1 steeper than rho g
/// (docs/VALIDATION.md, run time against error for the still-water tank).
template <class Kernel>
double lattice_second_moment(double coefh) {
  const double h = coefh * std::sqrt(static_cast<double>(Kernel::dim));
  const Kernel k(h);
  const int n = static_cast<int>(2.0 * h) + 1;
  double sum = 0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int l = (Kernel::dim == 3 ? -n : 0); l <= (Kernel::dim == 3 ? n : 0); ++l) {
        const double r = std::sqrt(double(i * i + j * j + l * l));
        if (r == 0) continue;
        sum += double(j) * double(j) * k.grad_factor(r);  // j: the vertical axis
      }
  return sum;
}

TEST(Kernels, LatticeSecondMomentOfTheWendlandKernel) {
  using Wendland2 = WendlandKernel<2, double>;
  using Wendland3 = WendlandKernel<3, double>;
  // h = coefh sqrt(dim) dp, as the cases: the lattice sum misses -1 by 0.78 % in 2D and 0.25 %
  // in 3D at coefh 1, and by 0.08 % in 2D at coefh 1.5 (the still-water pressure 1.0 % above
  // rho0 g d in 2D at every dp, 0.6-0.7 % in 3D, with 0.1-0.2 % from compression).
  EXPECT_NEAR(lattice_second_moment<Wendland2>(1.0), -0.99224, 2e-5);
  EXPECT_NEAR(lattice_second_moment<Wendland3>(1.0), -0.99746, 2e-5);
  EXPECT_NEAR(lattice_second_moment<Wendland2>(1.5), -0.99916, 2e-5);
}

TEST(CubicSpline, ContinuousWithContinuousGradientAtQ1) {
  const double h = 0.4;
  for (double delta : {1e-6, 1e-9}) {
    const CubicSplineKernel<3, double> k3(h);
    const CubicSplineKernel<2, double> k2(h);
    const double below = h * (1 - delta), above = h * (1 + delta);
    EXPECT_NEAR(k3.w(below), k3.w(above), 10 * delta * k3.w_at_zero());
    EXPECT_NEAR(k2.w(below), k2.w(above), 10 * delta * k2.w_at_zero());
    EXPECT_NEAR(k3.grad_factor(below), k3.grad_factor(above),
                10 * delta * std::abs(k3.grad_factor(0.0)));
    EXPECT_NEAR(k2.grad_factor(below), k2.grad_factor(above),
                10 * delta * std::abs(k2.grad_factor(0.0)));
  }
  // The value at q = 1 is aD / 4 from both pieces.
  const CubicSplineKernel<3, double> k(h);
  EXPECT_NEAR(k.w(h), 0.25 * k.w_at_zero(), 1e-14 * k.w_at_zero());
}

TEST(Kernels, NormalisationConstantsAreTheDualSphysicsOnes) {
  const double h = 0.5;
  using W2 = WendlandKernel<2, double>;
  using W3 = WendlandKernel<3, double>;
  using C2 = CubicSplineKernel<2, double>;
  using C3 = CubicSplineKernel<3, double>;
  EXPECT_DOUBLE_EQ(W2(h).w_at_zero(), 7.0 / (4.0 * kPi * h * h));
  EXPECT_DOUBLE_EQ(W3(h).w_at_zero(), 21.0 / (16.0 * kPi * h * h * h));
  EXPECT_DOUBLE_EQ(C2(h).w_at_zero(), 10.0 / (7.0 * kPi * h * h));
  EXPECT_DOUBLE_EQ(C3(h).w_at_zero(), 1.0 / (kPi * h * h * h));
}

TEST(TaitEos, ZeroPressureAtRestDensity) {
  const TaitEos eos = TaitEos::from_sound_speed(1000.0, 30.0);
  EXPECT_EQ(eos.pressure(1000.0), 0.0);
  EXPECT_EQ(eos.pressure(1000.0f), 0.0f);
  const TaitEos eos_generic{1000.0, eos.b, 1.4};
  EXPECT_EQ(eos_generic.pressure(1000.0), 0.0);
}

TEST(TaitEos, LinearisesToSoundSpeedSquared) {
  for (double gamma : {7.0, 1.4, 3.0}) {
    const TaitEos eos = TaitEos::from_sound_speed(1000.0, 42.0, gamma);
    const double drho = 1e-3 * eos.rho0;
    const double linear = eos.cs0() * eos.cs0() * drho;
    EXPECT_NEAR(eos.pressure(eos.rho0 + drho), linear, 0.01 * linear) << "gamma " << gamma;
  }
}

TEST(TaitEos, SoundSpeedAtRestIsSqrtGammaBOverRho0) {
  const TaitEos eos{1000.0, 1.5e5, 7.0};
  EXPECT_DOUBLE_EQ(eos.sound_speed(eos.rho0), std::sqrt(7.0 * 1.5e5 / 1000.0));
  EXPECT_DOUBLE_EQ(eos.cs0(), std::sqrt(7.0 * 1.5e5 / 1000.0));
  EXPECT_DOUBLE_EQ(TaitEos::from_sound_speed(1000.0, 25.0).cs0(), 25.0);
}

TEST(TaitEos, Gamma7ShortcutAgreesWithPow) {
  const TaitEos eos{1020.0, 2.0e5, 7.0};
  const TaitEvaluator<double, true> fast(eos);
  const TaitEvaluator<double, false> general(eos);
  const TaitEvaluator<float, true> fast_float(eos);
  for (double rho = 900.0; rho <= 1200.0; rho += 7.5) {
    const double x = rho / eos.rho0;
    const double p_ref = eos.b * (std::pow(x, 7.0) - 1.0);
    const double c_ref = eos.cs0() * std::pow(x, 3.0);
    const double p_tol = 1e-12 * eos.b * std::pow(x, 7.0);
    EXPECT_NEAR(eos.pressure(rho), p_ref, p_tol);
    EXPECT_NEAR(fast.pressure(rho), p_ref, p_tol);
    EXPECT_NEAR(general.pressure(rho), p_ref, p_tol);
    EXPECT_NEAR(fast_float.pressure(static_cast<float>(rho)), p_ref,
                1e-6 * eos.b * 8 * x * x * x * x * x * x * x);
    EXPECT_NEAR(eos.sound_speed(rho), c_ref, 1e-12 * c_ref);
    EXPECT_NEAR(fast.sound_speed(rho), c_ref, 1e-12 * c_ref);
    EXPECT_NEAR(general.sound_speed(rho), c_ref, 1e-12 * c_ref);
  }
  EXPECT_THROW((TaitEvaluator<float, true>(TaitEos{1000.0, 1e5, 1.4})), Error);
}

}  // namespace
}  // namespace sph
