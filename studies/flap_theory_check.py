#!/usr/bin/python3
"""An independent check of the second-order (2 omega) stroke of a flap wavemaker
(flap_second_order_amplitude and flap_second_order_stroke of solver/motion/wave_theory.cpp),
by a different method and the opposite time convention.

Theory: the second-order wavemaker problem as Schaffer (1996, Ocean Eng. 23(1) 47-88) sets it:
the paddle condition expanded about x = 0, the free-surface forcing of all pairs of first-order
modes (progressive and evanescent), and the free 2 omega wave suppressed. Here

  phi1 = Re{Phi e^{+i w t}},  Phi = sum_m A_m cosh(k_m s) e^{-i k_m x},  s = z + d,
  k_0 = k (progressive), k_m = -i kappa_m (evanescent, e^{-kappa x}), w^2 = g k_m tanh(k_m d);
  the paddle x = f(s) X(t), f = (s + l) / (d + l) (hinge l below the bottom), X = X0 sin(w t),
  so eta1 = a cos(w t - k x); X2(t) = |xi2| sin(2 w t + phi2), the solver's convention.

The 2 omega potential Psi: Laplace, Psi_s = 0 on the bottom, g Psi_s - 4 w^2 Psi = R(x) on
s = d (R the 2 omega part of -d/dt |grad phi1|^2 + (1/g) phi1_t d/dz (phi1_tt + g phi1_z),
evaluated from the truncated mode sums), Psi_x(0, s) = 2 i w xi2 f + G(s) on the paddle
(G = (1/2) xi (f' Phi_s - f Phi_xx)). The progressive pair's forcing is Stokes's bound
potential (checked to rounding); the rest decays in x and enters through Green's second
identity with psi = cosh(k2 s) cos(k2 x), which gives the outgoing free wave's amplitude B
without building any bound potential (the solver builds one per pair of modes):

  i k2 N2 B = (cosh k2d / g) int_0^inf cos(k2 x) R'(x) dx - int_0^d cosh(k2 s) [2 i w xi2 f + G - PsiSt_x] ds

and B = 0 fixes xi2. All integrals by Gauss-Legendre quadrature (graded towards the corner in
x), none of the solver's closed forms.

    /usr/bin/python3 studies/flap_theory_check.py        (about a minute)

prints, for the flume of docs/WAVES.md (d = 0.3 m, H = 0.05 m, T = 1.8 and 1.4 s): the stroke
with 0 (progressive modes only) to 400 evanescent modes, the free second harmonic a flap
makes at waveorder 1, the stroke's dependence on the hinge's height, and a piston in shallow
water against Madsen (1971).
"""
import numpy as np
from scipy.optimize import brentq

g = 9.81


def roots(w, d, M):
    k = brentq(lambda k: g * k * np.tanh(k * d) - w * w, 1e-9, 100 / d)
    kap = [brentq(lambda q: w * w + g * q * np.tan(q * d), (m - 0.5) * np.pi / d + 1e-12, m * np.pi / d - 1e-12)
           for m in range(1, M + 1)]
    return k, np.array(kap)


def gl(a, b, n):
    x, wt = np.polynomial.legendre.leggauss(n)
    return 0.5 * (b - a) * x + 0.5 * (b + a), 0.5 * (b - a) * wt


def panels(edges, n=24):
    xs, ws = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        x, w = gl(a, b, n)
        xs.append(x); ws.append(w)
    return np.concatenate(xs), np.concatenate(ws)


def solve(H, T, d, M, l=0.0):
    """Height H, period T, depth d, M evanescent modes, hinge l below the bottom."""
    w = 2 * np.pi / T
    a = H / 2
    k, kap = roots(w, d, M)
    k2 = brentq(lambda q: g * q * np.tanh(q * d) - 4 * w * w, 1e-9, 400 / d)
    km = np.concatenate([[k + 0j], -1j * kap])          # first-order wave numbers
    f = lambda s: (s + l) / (d + l)   # flap hinged l below the bottom (l = 0: on the bottom)
    fp = 1 / (d + l)
    # depth quadrature, fine enough to resolve M oscillations
    s, ws = panels(np.linspace(0, d, max(40, 2 * M) + 1), 16)
    F = np.array([np.sum(ws * f(s) * np.cosh(kk * s)) for kk in km])
    N = np.array([np.sum(ws * np.cosh(kk * s) ** 2) for kk in km])
    # paddle condition: Phi_x = i w xi f ; -i k_m A_m N_m = i w xi F_m
    X0 = 1.0
    xi = -1j * X0
    A = -w * xi * F / (km * N)
    a1 = (-1j * w / g) * A[0] * np.cosh(k * d)           # complex amplitude of eta1 (e^{i(wt-kx)})
    scale = a / a1.real
    assert abs(a1.imag) < 1e-12 * abs(a1)
    X0 *= scale; xi *= scale; A *= scale
    # check of the first-order paddle condition (L2 on depth)
    Phix = (-1j * km[None, :] * A[None, :] * np.cosh(km[None, :] * s[:, None])).sum(1)
    res1 = np.sqrt(np.sum(ws * np.abs(Phix - 1j * w * xi * f(s)) ** 2) / np.sum(ws * np.abs(w * xi * f(s)) ** 2))
    # ---- G(s) on the paddle
    ch = np.cosh(km[None, :] * s[:, None]); sh = np.sinh(km[None, :] * s[:, None])
    Phis = (A * km * sh).sum(1)
    Phixx = (-(km ** 2) * A * ch).sum(1)
    G = 0.5 * xi * (fp * Phis - f(s) * Phixx)
    # Stokes bound potential for eta1 = a cos(wt - kx): (3/8) w a^2 cosh(2ks)/sinh^4 sin(2(kx - wt))
    C = 1j * 3 / 8 * w * a * a / np.sinh(k * d) ** 4
    PsiStx = -2j * k * C * np.cosh(2 * k * s)
    c2 = np.cosh(k2 * s)
    N2 = np.sum(ws * c2 ** 2)
    F2 = np.sum(ws * f(s) * c2)
    ch2 = np.cosh(k2 * d)

    # ---- free-surface forcing R(x) at s = d, from mode sums evaluated numerically
    def fields(x, modes):
        e = np.exp(-1j * km[None, modes] * x[:, None])
        cd, sd = np.cosh(km[modes] * d), np.sinh(km[modes] * d)
        Am, kk = A[modes], km[modes]
        P = (Am * cd * e).sum(1)
        Px = (-1j * kk * Am * cd * e).sum(1)
        Ps = (kk * Am * sd * e).sum(1)
        Pss = (kk ** 2 * Am * cd * e).sum(1)
        return P, Px, Ps, Pss

    def forcing(x, modes):
        P, Px, Ps, Pss = fields(x, modes)
        # 2w parts: Re(P e^{iwt})Re(Q e^{iwt}) -> (1/2) P Q
        t1 = -2j * w * 0.5 * (Px ** 2 + Ps ** 2)             # -d/dt (u^2 + w^2)
        t2 = (1 / g) * 0.5 * (1j * w * P) * (g * Pss - w * w * Ps)
        return t1 + t2

    # check: Stokes potential satisfies g Psi_s - 4 w^2 Psi = R_pp
    xt = np.array([0.0, 0.37, 1.1])
    Rpp = forcing(xt, [0])
    lhs = (g * 2 * k * C * np.sinh(2 * k * d) - 4 * w * w * C * np.cosh(2 * k * d)) * np.exp(-2j * k * xt)
    stokes_err = np.max(np.abs(lhs - Rpp)) / np.max(np.abs(Rpp))

    I_fs = 0
    if M > 0:
        # graded x panels: geometric near the corner, then uniform; R' ~ e^{-kappa_1 x}
        L = 40 / kap[0]
        edges = np.concatenate([[0], np.geomspace(1e-7 * d, 0.5 * d, 60), np.linspace(0.5 * d, L, 200)[1:]])
        x, wx = panels(edges, 24)
        Rp = np.empty(len(x), complex)
        allm = list(range(M + 1))
        for i0 in range(0, len(x), 500):
            sl = slice(i0, i0 + 500)
            Rp[sl] = forcing(x[sl], allm) - forcing(x[sl], [0])
        I_fs = np.sum(wx * np.cos(k2 * x) * Rp)

    Gp = np.sum(ws * c2 * (G - PsiStx))

    def B_of(x2):
        return ((ch2 / g) * I_fs - Gp - 2j * w * x2 * F2) / (1j * k2 * N2)

    x2 = ((ch2 / g) * I_fs - Gp) / (2j * w * F2)         # B = 0
    eta_free0 = (-2j * w / g) * B_of(0) * ch2            # spurious free 2nd harmonic at waveorder 1
    # full Stokes bound elevation amplitude (for reference)
    bstokes = H * H * k / 16 * np.cosh(k * d) * (2 + np.cosh(2 * k * d)) / np.sinh(k * d) ** 3
    G0 = 0.5 * xi * (fp * (A[0] * k * np.sinh(k * s)) - f(s) * (-(k ** 2) * A[0] * np.cosh(k * s)))
    parts = dict(fs=(ch2 / g) * I_fs / (2j * w * F2),
                 stokes=np.sum(ws * c2 * PsiStx) / (2j * w * F2),
                 paddle_prog=-np.sum(ws * c2 * G0) / (2j * w * F2),
                 paddle_evan=-np.sum(ws * c2 * (G - G0)) / (2j * w * F2))
    return dict(parts=parts, k=k, kd=k * d, k2=k2, X0=X0, x2=x2, amp=abs(x2), phase=np.degrees(np.angle(x2)) + 90,
                res1=res1, stokes_err=stokes_err, eta_free0=eta_free0, bstokes=bstokes)


def fmt_phase(p):
    return (p + 180) % 360 - 180


def sin_form(z):
    return f"{abs(z) * 1e3:.4f} mm at {fmt_phase(np.degrees(np.angle(z)) + 90):+7.2f} deg"


def main():
    d, H = 0.3, 0.05
    for T in (1.8, 1.4):
        print(f"T = {T} s, d = {d} m, H = {H} m, flap hinged on the bottom")
        for M in (0, 100, 200, 400):
            r = solve(H, T, d, M)
            ef = r["eta_free0"]
            print(f"  {M:3d} evanescent modes: kd {r['kd']:.4f}, S/2 {1e3 * r['X0']:.2f} mm, X2 {sin_form(r['x2'])};"
                  f" free 2nd harmonic at waveorder 1 {1e3 * abs(ef):.3f} mm = {abs(ef) / r['bstokes']:.3f} of the"
                  f" bound one [first-order paddle residual {r['res1']:.1e}, Stokes forcing {r['stokes_err']:.1e}]")
    print("hinge l below the bottom, T = 1.8 s (200 modes):")
    for l in (0.0, 0.0075, 0.015, 0.03):
        r0, r = solve(H, 1.8, d, 0, l=l), solve(H, 1.8, d, 200, l=l)
        print(f"  l = {l:6.4f} m: progressive modes only {sin_form(r0['x2'])}, complete {sin_form(r['x2'])}")
    dd, hh, tt = 0.3, 0.01, 6.0
    r = solve(hh, tt, dd, 200, l=1e5)
    kd = r["kd"]
    m1 = 2 * (np.cosh(2 * kd) - 1) / (np.sinh(2 * kd) + 2 * kd)
    madsen = hh * hh / (32 * dd) * (3 * np.cosh(kd) / np.sinh(kd) ** 3 - 2 / m1)
    print(f"piston (hinge 1e5 m down), d = {dd} m, H = {hh} m, T = {tt} s, kd {kd:.3f}: complete {sin_form(r['x2'])},"
          f" Madsen {1e3 * madsen:.4f} mm")


if __name__ == "__main__":
    main()
