#pragma once
// Linear wave theory for wavemakers: the dispersion relation, the paddle transfer functions
// (stroke -> wave height), the second-order corrections (Madsen's for the piston, its
// progressive-mode generalisation for the flap), and the checks that warn
// about breaking or under-resolved waves.

#include <string>
#include <vector>

namespace sph::solver {

/// Wave number k [rad/m] of the linear dispersion relation w^2 = g k tanh(k d), by Newton's
/// method from Eckart's approximation k0 = (w^2/g) / sqrt(tanh(w^2 d / g)).
double wave_number(double omega, double depth, double g);
/// The same root by bisection: the plain reference the tests compare against.
double wave_number_bisection(double omega, double depth, double g);

/// Piston transfer function H/S (Biesel 1951): 2 (cosh 2kd - 1) / (sinh 2kd + 2kd), S the full
/// stroke. kd -> 0: kd; kd -> infinity: 2.
double piston_transfer(double kd);

/// Flap transfer function H/S, S the full stroke at the still-water level, for a flap hinged
/// `hinge_below` metres below the bottom (DualSPHysics's variabledraft; < 0: above the bottom,
/// with a fixed wall under the hinge). Linear wavemaker theory (Dean & Dalrymple 1991, ch. 6)
/// for the paddle profile f(z) = (z + d + l) / (d + l):
///   H/S = 4 sinh(kd) I / (sinh 2kd + 2kd),  I = sinh(kd) - (cosh(kd) - cosh(k a)) / (k (d + l)),
/// a = max(0, -l). With the hinge on the bottom: 4 sinh(kd) (kd sinh kd - cosh kd + 1) / (kd (sinh
/// 2kd + 2kd)).
double flap_transfer(double k, double depth, double hinge_below);

/// Madsen (1971, "On the generation of long waves", J. Geophys. Res. 76(36)): the amplitude X2
/// of the second-harmonic piston motion that suppresses the spurious free second harmonic of a
/// first-order piston, X(t) = S/2 sin(th) + X2 sin(2 th):
///   X2 = H^2 / (32 d) (3 cosh(kd) / sinh^3(kd) - 2 / m1),  m1 = H/S = piston_transfer(kd).
/// Deep water (kd -> infinity): X2 -> -H^2/(32 d), negligible against S/2 -> H/4.
double madsen_second_order_amplitude(double height, double k, double depth);

/// The second-harmonic flap stroke (at the still-water level) that suppresses the spurious free
/// second harmonic of a first-order flap, X(t) = S/2 sin(th) + X2 sin(2 th), for a flap hinged
/// `hinge_below` metres below the bottom as flap_transfer(). Second-order wavemaker theory on the
/// progressive modes, the approximation Madsen (1971) makes for the piston: the paddle's
/// boundary condition expanded about its mean position, u2 = dX2/dt + w1 dX1/dz - X1 du1/dx on
/// x = 0, with the first-order progressive wave's u1, w1 (its evanescent modes neglected), minus
/// the velocity of the Stokes bound harmonic, projected on the free wave of frequency 2 omega,
/// cosh(k2 (z + d)) with (2 omega)^2 = g k2 tanh(k2 d); X2 makes that projection zero:
///   X2 = [(3/4) omega k a^2 Q / sinh^4(kd) - (A X1/2) P] / (2 omega F2),
/// a = H/2, A = g a k / omega, X1 = S/2, F2 = int f cosh(k2 s), P = int (f' sinh(ks) + k f
/// cosh(ks)) cosh(k2 s) / cosh(kd), Q = int cosh(2ks) cosh(k2 s), over s = z + d in the water
/// (f, the flap's profile, zero below a hinge above the bottom). For a paddle of profile f = 1 the
/// same expression agrees with Madsen's to O((kd)^4) as kd -> 0; in deep water the bound term
/// vanishes and X2 -> -(ka/5) X1 (the flap then moves like a piston over the wave's depth).
/// Integrals by Gauss-Legendre quadrature on scaled exponentials: no overflow at any kd.
double flap_second_order_amplitude(double height, double k, double depth, double hinge_below,
                                   double g);

/// A second-harmonic stroke X2(t) = amplitude sin(2 theta + phase), theta the first order's.
struct HarmonicStroke {
  double amplitude = 0;
  double phase = 0;
};

/// The complete second-order correction of a flap (Schaffer 1996's approach for one frequency):
/// the same projection as flap_second_order_amplitude(), but with the first-order solution's
/// `modes` evanescent modes cosh(i kappa_m s) e^(-kappa_m x) (omega^2 = -g kappa tan(kappa d))
/// in the paddle condition's w1 dX1/dz - X1 du1/dx, and every pair of modes (p, q) in the
/// free-surface forcing, each pair's bound potential A cosh((k_p + k_q) s) e^(i (k_p + k_q) x)
/// solving the inhomogeneous free-surface condition exactly. The near field is not in phase
/// with the progressive wave, so X2 has a phase. modes = 0 gives flap_second_order_amplitude()
/// (phase 0); the sum converges like the modes' inverse square (200 modes: 1e-3 relative).
/// Closed-form integrals in complex arithmetic, for kd <= 100.
HarmonicStroke flap_second_order_stroke(double height, double k, double depth, double hinge_below,
                                        double g, int modes = 200);

/// Amplitude of the bound second harmonic of a Stokes second-order wave's elevation:
/// (H^2 k / 16) cosh(kd) (2 + cosh 2kd) / sinh^3(kd).
double stokes_second_order_elevation(double height, double k, double depth);

/// What is wrong with generating a wave of height H and period T in depth d at particle spacing
/// dp: breaking by steepness (Miche: H/L > 0.142 tanh kd) or depth (H/d > 0.78), fewer than 20
/// particles per wavelength or 10 per wave height. Each warning starts with `where`.
std::vector<std::string> wave_warnings(double height, double period, double depth, double g,
                                       double dp, const std::string& where);

}  // namespace sph::solver
