#include "solver/motion/wave_theory.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

namespace sph::solver {
namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), f, a, b, c, d);
  return buf;
}

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n from the Chebyshev guesses).
struct GaussRule {
  static constexpr int kPoints = 16;
  double node[kPoints], weight[kPoints];
  GaussRule() {
    const int n = kPoints;
    for (int i = 0; i < n; ++i) {
      double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
      double dp = 0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1, p1 = x;
        for (int j = 2; j <= n; ++j) {
          const double p2 = ((2 * j - 1) * x * p1 - (j - 1) * p0) / j;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1);
        const double step = p1 / dp;
        x -= step;
        if (std::abs(step) < 1e-16) break;
      }
      node[i] = x;
      weight[i] = 2 / ((1 - x * x) * dp * dp);
    }
  }
};

/// Integral of f over [lo, hi] by 16-point Gauss-Legendre on `panels` panels.
template <class F>
double integrate(F&& f, double lo, double hi, int panels) {
  static const GaussRule rule;
  const double width = (hi - lo) / panels;
  double sum = 0;
  for (int p = 0; p < panels; ++p) {
    const double mid = lo + (p + 0.5) * width;
    for (int i = 0; i < GaussRule::kPoints; ++i)
      sum += rule.weight[i] * f(mid + 0.5 * width * rule.node[i]);
  }
  return 0.5 * width * sum;
}

/// cosh(g s) e^(-g d) and sinh(g s) e^(-g d) for 0 <= s <= d: no overflow at large g d.
double ch_scaled(double g, double s, double d) {
  return 0.5 * (std::exp(g * (s - d)) + std::exp(-g * (s + d)));
}
double sh_scaled(double g, double s, double d) {
  return 0.5 * (std::exp(g * (s - d)) - std::exp(-g * (s + d)));
}

}  // namespace

double wave_number(double omega, double depth, double g) {
  const double k_deep = omega * omega / g;
  double k = k_deep / std::sqrt(std::tanh(k_deep * depth));  // Eckart (1952), within 5 %
  for (int i = 0; i < 50; ++i) {
    const double th = std::tanh(k * depth);
    const double f = g * k * th - omega * omega;
    const double df = g * th + g * k * depth * (1 - th * th);
    const double step = f / df;
    k -= step;
    if (std::abs(step) <= 1e-15 * k) break;
  }
  return k;
}

double wave_number_bisection(double omega, double depth, double g) {
  // g k tanh(kd) grows with k; the root lies between the deep-water and shallow-water values.
  double lo = omega * omega / g, hi = std::max(lo, omega / std::sqrt(g * depth)) * 2;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g * mid * std::tanh(mid * depth) < omega * omega ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double piston_transfer(double kd) {
  // 2 (cosh 2x - 1) / (sinh 2x + 2x) times e^{-2x} above and below: no overflow at large kd,
  // no cancellation at small kd (the numerator is expm1(-2x)^2).
  const double x = kd;
  const double num = std::expm1(-2 * x) * std::expm1(-2 * x);
  const double den = -0.5 * std::expm1(-4 * x) + 2 * x * std::exp(-2 * x);
  return num / den;
}

double flap_transfer(double k, double depth, double hinge_below) {
  const double kd = k * depth;
  const double arm = depth + hinge_below;  // hinge to still-water level
  const double a = std::max(0.0, -hinge_below);
  if (kd > 20) {  // sinh ~ cosh ~ e^{kd}/2; the remaining terms are below 1e-17
    const double cosh_ka_over =
        0.5 * (std::exp(k * (a - depth)) + std::exp(-k * (a + depth)));  // cosh(ka) e^{-kd}
    return 2 * (1 - (1 - 2 * cosh_ka_over) / (k * arm));
  }
  const double integral = std::sinh(kd) - (std::cosh(kd) - std::cosh(k * a)) / (k * arm);
  return 4 * std::sinh(kd) * integral / (std::sinh(2 * kd) + 2 * kd);
}

double madsen_second_order_amplitude(double height, double k, double depth) {
  const double kd = k * depth;
  const double m1 = piston_transfer(kd);
  const double s = std::sinh(kd);
  const double bound = kd > 20 ? 12 * std::exp(-2 * kd) : 3 * std::cosh(kd) / (s * s * s);
  return height * height / (32 * depth) * (bound - 2 / m1);
}

double flap_second_order_amplitude(double height, double k, double depth, double hinge_below,
                                   double g) {
  const double d = depth, kd = k * d;
  const double omega = std::sqrt(g * k * std::tanh(kd));
  const double k2 = wave_number(2 * omega, d, g);
  const double a = height / 2;
  const double amp_u = g * a * k / omega;  // A: u1 = A cosh(ks)/cosh(kd) cos(...) at the paddle
  const double x1 = a / flap_transfer(k, d, hinge_below);  // S/2
  const double arm = d + hinge_below;                      // hinge to still water
  const double lo = std::max(0.0, -hinge_below);           // the flap's foot above the bottom
  // f(s) = (s + l) / (d + l) on [lo, d], s = z + d; the integrals scaled by e^(-k2 d) (F2, P)
  // and e^(-(2k + k2) d) (Q). The integrands vary at most like e^((k + k2) s), k2 < 4k: panels
  // over which that exponent changes by under 4 keep the quadrature exact to rounding.
  const int panels = static_cast<int>(std::min(1e6, std::max(32.0, std::ceil(5 * kd / 4))));
  const double f2 = integrate(
      [&](double s) { return (s + hinge_below) / arm * ch_scaled(k2, s, d); }, lo, d, panels);
  const double cosh_kd_scaled = 0.5 * (1 + std::exp(-2 * kd));  // cosh(kd) e^(-kd)
  const double p =
      integrate(
          [&](double s) {
            const double f = (s + hinge_below) / arm;
            return (sh_scaled(k, s, d) / arm + k * f * ch_scaled(k, s, d)) * ch_scaled(k2, s, d);
          },
          lo, d, panels) /
      cosh_kd_scaled;
  const double q = integrate([&](double s) { return ch_scaled(2 * k, s, d) * ch_scaled(k2, s, d); },
                             0, d, panels);
  // e^(2kd) / sinh^4(kd) = 16 e^(-2kd) / (1 - e^(-2kd))^4
  const double growth = 16 * std::exp(-2 * kd) / std::pow(-std::expm1(-2 * kd), 4);
  return (0.75 * omega * k * a * a * q * growth - 0.5 * amp_u * x1 * p) / (2 * omega * f2);
}

namespace {

using Complex = std::complex<double>;

/// The roots kappa_m of omega^2 = -g kappa tan(kappa d) in ((m - 1/2) pi/d, m pi/d), m = 1..count,
/// by bisection (the left side minus the right grows from -infinity to omega^2 there).
std::vector<double> evanescent_wave_numbers(double omega, double depth, double g, int count) {
  std::vector<double> out;
  for (int m = 1; m <= count; ++m) {
    double lo = (m - 0.5) * std::numbers::pi / depth, hi = m * std::numbers::pi / depth;
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      (omega * omega + g * mid * std::tan(mid * depth) < 0 ? lo : hi) = mid;
    }
    out.push_back(0.5 * (lo + hi));
  }
  return out;
}

/// Integrals over [a, b] of cosh(K s), sinh(K s), s cosh(K s), complex K.
Complex int_cosh(Complex k, double a, double b) {
  if (std::abs(k) < 1e-12) return b - a;
  return (std::sinh(k * b) - std::sinh(k * a)) / k;
}
Complex int_sinh(Complex k, double a, double b) {
  if (std::abs(k) < 1e-12) return 0.5 * k * (b * b - a * a);
  return (std::cosh(k * b) - std::cosh(k * a)) / k;
}
Complex int_s_cosh(Complex k, double a, double b) {
  if (std::abs(k) < 1e-12) return 0.5 * (b * b - a * a);
  const auto f = [&](double s) { return s * std::sinh(k * s) / k - std::cosh(k * s) / (k * k); };
  return f(b) - f(a);
}
/// Of cosh(A s) cosh(B s), s cosh(A s) cosh(B s) and sinh(A s) cosh(B s).
Complex int_cc(Complex p, Complex q, double a, double b) {
  return 0.5 * (int_cosh(p + q, a, b) + int_cosh(p - q, a, b));
}
Complex int_scc(Complex p, Complex q, double a, double b) {
  return 0.5 * (int_s_cosh(p + q, a, b) + int_s_cosh(p - q, a, b));
}
Complex int_sc(Complex p, Complex q, double a, double b) {
  return 0.5 * (int_sinh(p + q, a, b) + int_sinh(p - q, a, b));
}

}  // namespace

HarmonicStroke flap_second_order_stroke(double height, double k, double depth, double hinge_below,
                                        double g, int modes) {
  const double d = depth;
  if (k * d > 100) return {flap_second_order_amplitude(height, k, depth, hinge_below, g), 0};
  const double omega = std::sqrt(g * k * std::tanh(k * d));
  const double k2 = wave_number(2 * omega, d, g);
  const double a = height / 2;
  const double l = hinge_below, arm = d + l, lo = std::max(0.0, -l);
  const Complex i(0, 1);
  // The first-order modes: k, then i kappa_m.
  std::vector<Complex> kk{Complex(k, 0)};
  for (const double kappa : evanescent_wave_numbers(omega, d, g, modes)) kk.push_back(i * kappa);
  // f = (s + l) / (d + l) on [lo, d]: its integrals against cosh(K s), cosh(K s) cosh(B s), and
  // of f' sinh(K s) cosh(B s).
  const auto f_cosh = [&](Complex kw) {
    return (int_s_cosh(kw, lo, d) + l * int_cosh(kw, lo, d)) / arm;
  };
  const auto f_cc = [&](Complex kw, Complex b) {
    return (int_scc(kw, b, lo, d) + l * int_cc(kw, b, lo, d)) / arm;
  };
  const auto fp_sc = [&](Complex kw, Complex b) { return int_sc(kw, b, lo, d) / arm; };
  const auto norm = [&](Complex kw) {
    return (std::sinh(2.0 * kw * d) + 2.0 * kw * d) / (4.0 * kw);
  };
  // The first-order stroke X1 = Re(X e^(-i w t)) = X0 sin(w t) (X = i X0) that makes amplitude a,
  // and the modes' potential amplitudes c_m: Phi = sum c_m cosh(k_m s) e^(i k_m x).
  const Complex n0 = norm(kk[0]);
  const double x0 = (g * a * k * n0 / (omega * omega * std::cosh(k * d) * f_cosh(kk[0]))).real();
  const Complex xh = i * x0;
  std::vector<Complex> c;
  for (const Complex kw : kk) c.push_back(-omega * xh * f_cosh(kw) / (kw * norm(kw)));
  // The paddle condition's 2 omega part, 1/2 X (f' Phi_z - f Phi_xx), on the free wave.
  Complex paddle = 0;
  for (std::size_t m = 0; m < kk.size(); ++m)
    paddle += c[m] * kk[m] * (fp_sc(kk[m], k2) + kk[m] * f_cc(kk[m], k2));
  // Each ordered pair's bound potential and its velocity at the paddle, on the free wave.
  Complex bound = 0;
  for (std::size_t p = 0; p < kk.size(); ++p) {
    const Complex kp = kk[p], cp = std::cosh(kp * d), sp = std::sinh(kp * d);
    for (std::size_t q = 0; q < kk.size(); ++q) {
      const Complex kq = kk[q], cq = std::cosh(kq * d), sq = std::sinh(kq * d);
      const Complex forcing =
          i * omega * c[p] * c[q] * (kp * kq * (sp * sq - cp * cq) - 0.5 * kq * kq * cp / cq);
      const Complex kw = kp + kq;
      const Complex amp =
          forcing / (g * kw * std::sinh(kw * d) - 4 * omega * omega * std::cosh(kw * d));
      bound += i * kw * amp * int_cc(kw, k2, 0, d);
    }
  }
  const Complex x2 = (0.5 * xh * paddle - bound) / (2.0 * i * omega * f_cosh(Complex(k2, 0)));
  // Re(X2 e^(-2 i w t)) = |X2| sin(2 w t + pi/2 - arg X2)
  return {std::abs(x2), std::numbers::pi / 2 - std::arg(x2)};
}

double stokes_second_order_elevation(double height, double k, double depth) {
  const double kd = k * depth;
  if (kd > 20) return height * height * k / 8;  // deep water: the factor tends to 2
  const double s = std::sinh(kd);
  return height * height * k / 16 * std::cosh(kd) * (2 + std::cosh(2 * kd)) / (s * s * s);
}

std::vector<std::string> wave_warnings(double height, double period, double depth, double g,
                                       double dp, const std::string& where) {
  std::vector<std::string> out;
  const double omega = 2 * std::numbers::pi / period;
  const double k = wave_number(omega, depth, g);
  const double length = 2 * std::numbers::pi / k;
  const double miche = 0.142 * std::tanh(k * depth);
  if (height / length > miche) {
    out.push_back(
        where +
        fmt(": the waves break: steepness H/L = %.4g is above Miche's limit 0.142 tanh(kd) = %.4g "
            "(H = %g m, L = %.4g m); lower the wave height or lengthen the period",
            height / length, miche, height, length));
  }
  if (height / depth > 0.78) {
    out.push_back(
        where +
        fmt(": the waves break: H/d = %.3g is above 0.78 (H = %g m, depth %g m); lower the wave "
            "height or deepen the water",
            height / depth, height, depth));
  }
  if (dp > 0 && length / dp < 20) {
    out.push_back(
        where +
        fmt(": the wavelength L = %.4g m holds only %.3g particles (dp = %g m), fewer than 20: "
            "the waves will be damped; use dp <= %.3g m",
            length, length / dp, dp, length / 20));
  }
  if (dp > 0 && height / dp < 10) {
    out.push_back(
        where +
        fmt(": the wave height H = %g m holds only %.3g particles (dp = %g m), fewer than 10: "
            "use dp <= %.3g m",
            height, height / dp, dp, height / 10));
  }
  return out;
}

}  // namespace sph::solver
