#!/usr/bin/python3
"""Does the second-order flap leave only the bound second harmonic? A flap flume, run at
waveorder 1 and 2.

Takes cases/waveflume2d/waveflume2d_Def.xml, puts a flap hinged on the bottom in place of its
piston (same particles, from the bed up; the hinge at the foot of its front face), makes
regular waves of height --height and period --period (defaults 0.05 m, 1.4 s in 0.3 m: kd 0.88,
Ursell number 8.6), and replaces the gauges by a row of water-level gauges every --spacing
metres. A run that lost particles (run.json) is not analysed unless --max-lost allows it. Both
orders run at once (one thread each). At each gauge the first and second harmonics of the
level over [--t0, --t1] (a least-squares fit of mean, cos and sin of omega t and 2 omega t over
whole periods) give a1 and a2, and

    r = a2 / (B a1^2),   B = k cosh(kd) (2 + cosh 2kd) / (4 sinh^3 kd)

is the second harmonic against Stokes's bound one for the local first harmonic: 1 everywhere for
a clean second-order wave; with a free second harmonic of amplitude af, r beats between
1 - af/(B a1^2) and 1 + af/(B a1^2) over the length 2 pi / (k2 - 2k); the script fits
c0 + A cos((k2 - 2k) x + phi) to r along the gauges for each order and for their difference
(the wave the second-order stroke itself makes). It also prints the progressive-mode theory's
af for waveorder 1, |X2| (H/S)(k2) with X2 from flap_second_order_amplitude() (the solver's
waveorder 2 uses the complete stroke, flap_second_order_stroke(), evanescent modes included).

A phase-resolved analysis follows (phase_resolved()): the gauges' complex first and second
harmonics fitted along the flume as incident + reflected first harmonic and bound + free second
harmonic, which gives the free wave's complex amplitude in each run; with the paddles' own 2 w
strokes (read back from wavemaker_10.csv) the two runs give the flume's response to a 2 w
stroke and the stroke that would leave no free second harmonic, to compare with the theory's.

    studies/flap_second_order.py --work W --out docs/data/flap_second_order.csv --dp 0.0125
"""
import argparse
import csv
import math
import pathlib
import re
import subprocess
import sys

import numpy as np

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(SOURCE_DIR / "scripts/pylib"))
from runs import RunError, put_parameter, set_dp, set_level_gauges, set_parameter, water_lost  # noqa: E402
from waveflume import read_level  # noqa: E402

G = 9.81


def wave_number(omega, depth):
    k = omega * omega / G / math.sqrt(math.tanh(omega * omega * depth / G))
    for _ in range(50):
        th = math.tanh(k * depth)
        k -= (G * k * th - omega * omega) / (G * th + G * k * depth * (1 - th * th))
    return k


def flap_transfer(k, d):
    """H/S of a flap hinged on the bottom (linear theory)."""
    kd = k * d
    return 4 * math.sinh(kd) * (kd * math.sinh(kd) - math.cosh(kd) + 1) / (kd * (math.sinh(2 * kd) + 2 * kd))


def flap_x2(height, k, d):
    """The progressive-mode second-order stroke (flap_second_order_amplitude() of
    solver/motion/wave_theory.hpp), by the trapezoidal rule (an independent evaluation)."""
    omega = math.sqrt(G * k * math.tanh(k * d))
    k2 = wave_number(2 * omega, d)
    a = height / 2
    amp_u = G * a * k / omega
    x1 = a / flap_transfer(k, d)
    s = np.linspace(0, d, 20001)
    trap = lambda y: float(np.sum((y[1:] + y[:-1]) * np.diff(s)) / 2)  # noqa: E731
    f = s / d
    f2 = trap(f * np.cosh(k2 * s))
    p = trap((np.sinh(k * s) / d + k * f * np.cosh(k * s)) * np.cosh(k2 * s)) / math.cosh(k * d)
    q = trap(np.cosh(2 * k * s) * np.cosh(k2 * s))
    return (0.75 * omega * k * a * a * q / math.sinh(k * d) ** 4 - 0.5 * amp_u * x1 * p) / (2 * omega * f2)


def lengthen(text, extra):
    """The flume `extra` metres longer: the lattice, the water, the tank and the damping zone
    move with the far wall."""
    if extra == 0:
        return text
    subs = [
        (r'(<point x="0.02" y="-1" z="0" />\s*<size x=")([^"]*)(")', "water"),
        (r'(<point x="-0.3" y="-1" z="0" />\s*<size x=")([^"]*)(")', "tank"),
        (r'(<pointmax x=")([^"]*)(")', "lattice end"),
        (r'(<limitmin x=")([^"]*)(")', "damping start"),
        (r'(<limitmax x=")([^"]*)(")', "damping end"),
    ]
    for pattern, what in subs:
        text, n = re.subn(pattern, lambda m: m.group(1) + "%g" % (float(m.group(2)) + extra) + m.group(3), text)
        if n != 1:
            raise SystemExit(f"the case has no single {what} to lengthen")
    return text


def flap_case(text, order, height, period, dp, tmax, xs, extra, paddle="flap", boundary=None, no_penetration=None):
    text = lengthen(text, extra)
    text = set_parameter(text, "TimeMax", "%g" % tmax)
    if dp is not None:
        text = set_dp(text, dp)
    depth = float(re.search(r"<depth value=\"([^\"]*)\"", text).group(1))
    # The paddle's own elements: the piston's direction, or the flap's hinge on the bottom.
    own = ('<pistondir x="1" y="0" z="0" />' if paddle == "piston" else
           '<variabledraft value="0" /><flapaxis0 x="0" y="-1" z="0" /><flapaxis1 x="0" y="1" z="0" />')
    element = (f'<{paddle}><mkbound value="10" /><waveorder value="{order}" /><start value="0" />'
               f'<duration value="0" /><depth value="{depth:g}" />{own}<waveheight value="{height:g}" />'
               f'<waveperiod value="{period:g}" /><phase value="0" /><ramp value="1" /></{paddle}>')
    text, n = re.subn(r"<piston>.*?</piston>", element, text, flags=re.S)
    if n != 1:
        raise SystemExit("the case has no single <piston> to replace")
    if boundary is not None:
        text = set_parameter(text, "Boundary", {"dbc": "1", "mdbc": "2"}[boundary])
    if no_penetration is not None:
        text = put_parameter(text, "NoPenetration", str(no_penetration))
    return set_level_gauges(text, xs), depth


def harmonics(t, eta, period):
    """Amplitudes of the first and second harmonics over whole periods of [t0, t1]."""
    c1, c2 = complex_harmonics(t, eta, period)
    return abs(c1), abs(c2)


def complex_harmonics(t, y, period):
    """Complex amplitudes (A1, A2) of y = mean + Re(A1 e^(-i w t)) + Re(A2 e^(-2 i w t)) over whole
    periods of [t0, t1], by least squares."""
    w = 2 * math.pi / period
    n = max(1, int((t[-1] - t[0]) / period + 1e-9))
    keep = t <= t[0] + n * period + 1e-9
    t, y = t[keep], y[keep]
    m = np.column_stack([np.ones_like(t), np.cos(w * t), np.sin(w * t), np.cos(2 * w * t), np.sin(2 * w * t)])
    c, *_ = np.linalg.lstsq(m, y, rcond=None)
    return complex(c[1], c[2]), complex(c[3], c[4])


def paddle_harmonics(run, period, t0, t1):
    """The paddle's displacement at the still-water level (wavemaker_10.csv) at w and 2 w."""
    with open(run / "wavemaker_10.csv") as f:
        rows = list(csv.DictReader(f))
    column = "swl_displacement_m" if "swl_displacement_m" in rows[0] else "displacement_m"
    t = np.array([float(r["time_s"]) for r in rows])
    x = np.array([float(r[column]) for r in rows])
    keep = (t >= t0) & (t <= t1)
    return complex_harmonics(t[keep], x[keep], period)


def sin_form(z2, z1):
    """A 2 w amplitude as |X| sin(2 theta + phi), theta the phase of the first harmonic z1
    (X1 = |z1| sin theta): (|z2|, phi in degrees)."""
    delta = -np.angle(z1 / 1j)
    phi = -np.angle(z2 / 1j) - 2 * delta
    return abs(z2), (math.degrees(phi) + 180) % 360 - 180


def phase_resolved(runs, xs, a, k, k2, bound):
    """The free second harmonic from the gauges' complex amplitudes, not from their moduli.

    At each gauge A1(x), A2(x) (complex, e^(-i w t)); fitted along the gauges
        A1 = P e^(i k x) + Q e^(-i k x)              (incident and reflected first harmonic)
        A2 = beta e^(2 i k x) + F e^(i k2 x)         (bound and free second harmonic)
    so F is the free wave, beta / (B P^2) the bound one against Stokes's (1 for a clean wave).
    With the paddle's own 2 w stroke X2 (wavemaker_10.csv) in both runs, the flume's response
    to a 2 w stroke is T = (F_2 - F_1) / (X2_2 - X2_1), and the stroke that would leave no free
    wave is X2_1 - F_1 / T."""
    xa = np.array(xs)
    out = {}
    for order, run in runs.items():
        a1s, a2s = [], []
        for i in range(len(xs)):
            t, z = read_level(run / "gauges" / f"g{i + 1:02d}.csv")
            keep = (t >= a.t0) & (t <= a.t1)
            c1, c2 = complex_harmonics(t[keep], z[keep] - z[keep].mean(), a.period)
            a1s.append(c1)
            a2s.append(c2)
        a1s, a2s = np.array(a1s), np.array(a2s)
        m1 = np.column_stack([np.exp(1j * k * xa), np.exp(-1j * k * xa)])
        (pp, qq), *_ = np.linalg.lstsq(m1, a1s, rcond=None)
        m2 = np.column_stack([np.exp(2j * k * xa), np.exp(1j * k2 * xa)])
        (beta, free), *_ = np.linalg.lstsq(m2, a2s, rcond=None)
        rest2 = a2s - m2 @ np.array([beta, free])
        x1, x2 = paddle_harmonics(run, a.period, a.t0, a.t1)
        out[order] = dict(P=pp, Q=qq, beta=beta, F=free, X1=x1, X2=x2)
        stroke = sin_form(x2, x1)
        print(f"waveorder {order}, phase-resolved: incident a1 {abs(pp) * 1e3:.2f} mm, reflection {abs(qq / pp):.3f}; "
              f"bound a2 / Stokes's {abs(beta) / (bound * abs(pp) ** 2):.3f}; free a2 {abs(free) * 1e3:.3f} mm = "
              f"{abs(free) / (bound * abs(pp) ** 2):.3f} of the bound one; residual RMS "
              f"{np.sqrt(np.mean(np.abs(rest2) ** 2)) * 1e3:.3f} mm; paddle 2w stroke {stroke[0] * 1e3:.3f} mm at "
              f"{stroke[1]:.1f} deg")
    if 1 in out and 2 in out and abs(out[2]["X2"] - out[1]["X2"]) > 0:
        # Both runs' strokes referred to the same first harmonic (the runs' X1 agree).
        response = (out[2]["F"] - out[1]["F"]) / (out[2]["X2"] - out[1]["X2"])
        need = out[1]["X2"] - out[1]["F"] / response
        stroke = sin_form(need, out[1]["X1"])
        print(f"the flume's response to a 2w stroke: |F / X2| {abs(response):.3f} (linear theory: H/S at k2 = "
              f"{(flap_transfer(k2, a.depth) if a.paddle == 'flap' else piston_transfer(k2 * a.depth)):.3f}); "
              f"the stroke that leaves no free second harmonic: {stroke[0] * 1e3:.3f} mm at {stroke[1]:.1f} deg")
    return out


def piston_transfer(kd):
    return 2 * (math.cosh(2 * kd) - 1) / (math.sinh(2 * kd) + 2 * kd)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--gencase", default=str(SOURCE_DIR / "build/release/gencase/gencase"))
    p.add_argument("--solver", default=str(SOURCE_DIR / "build/release/solver/solver"))
    p.add_argument("--case", default=str(SOURCE_DIR / "cases/waveflume2d/waveflume2d_Def.xml"))
    p.add_argument("--work", required=True)
    p.add_argument("--out", required=True, help="CSV to write")
    p.add_argument("--dp", type=float, default=None, help="default: the case's (0.02)")
    p.add_argument("--height", type=float, default=0.05)
    p.add_argument("--period", type=float, default=1.4)
    p.add_argument("--spacing", type=float, default=0.25)
    p.add_argument("--xmin", type=float, default=0.5)
    p.add_argument("--xmax", type=float, default=4.0)
    p.add_argument("--tmax", type=float, default=11.2)
    p.add_argument("--t0", type=float, default=7.0)
    p.add_argument("--t1", type=float, default=11.2)
    p.add_argument("--paddle", choices=["flap", "piston"], default="flap",
                   help="piston: the case's own piston at waveorder 1 and 2 (Madsen), for comparison")
    p.add_argument("--boundary", choices=["dbc", "mdbc"], default=None, help="the boundary condition (default: the case's)")
    p.add_argument("--no-penetration", type=int, choices=[0, 1], default=None,
                   help="the NoPenetration parameter (default: the case's; a flap under mDBC needs 1, docs/WAVES.md)")
    p.add_argument("--longer", type=float, default=0.0, help="metres added to the flume (water, tank, damping zone)")
    p.add_argument("--reuse", action="store_true", help="analyse runs left in WORK")
    p.add_argument("--max-lost", type=float, default=0.0,
                   help="fraction of the fluid particles a run may have excluded and still be analysed (default 0)")
    p.add_argument("--order2-run", default=None, help="analyse this run directory as waveorder 2 (with --reuse)")
    a = p.parse_args()
    xs = [a.xmin + a.spacing * k for k in range(int(math.floor((a.xmax - a.xmin) / a.spacing + 1e-9)) + 1)]
    work = pathlib.Path(a.work)
    work.mkdir(parents=True, exist_ok=True)
    source = pathlib.Path(a.case).read_text()
    runs, depth = {}, None
    for order in (1, 2):
        text, depth = flap_case(source, order, a.height, a.period, a.dp, a.tmax, xs, a.longer, a.paddle, a.boundary,
                                a.no_penetration)
        runs[order] = work / f"{a.paddle}_order{order}"
        if not a.reuse:
            case = work / f"{a.paddle}_order{order}_Def.xml"
            case.write_text(text)
            subprocess.run([a.gencase, "-q", str(case), str(runs[order])], check=True)
    if not a.reuse:
        procs = [subprocess.Popen([a.solver, "-q", "--threads", "1", str(runs[o])]) for o in (1, 2)]
        if any(proc.wait() != 0 for proc in procs):
            raise SystemExit("a solver run failed")
    if a.order2_run:
        runs[2] = pathlib.Path(a.order2_run)
    for order, run in runs.items():
        try:
            lost = water_lost(run, a.max_lost)
        except RunError as e:
            raise SystemExit(str(e))
        if lost:
            print(f"{lost}; analysed all the same (--max-lost {a.max_lost:g})")
    omega = 2 * math.pi / a.period
    k = wave_number(omega, depth)
    k2 = wave_number(2 * omega, depth)
    kd = k * depth
    bound = k * math.cosh(kd) * (2 + math.cosh(2 * kd)) / (4 * math.sinh(kd) ** 3)
    theory = "Madsen" if a.paddle == "piston" else "progressive-mode"
    if a.paddle == "piston":  # Madsen (1971), and the piston's H/S at 2 omega
        m1 = 2 * (math.cosh(2 * kd) - 1) / (math.sinh(2 * kd) + 2 * kd)
        x2 = a.height ** 2 / (32 * depth) * (3 * math.cosh(kd) / math.sinh(kd) ** 3 - 2 / m1)
        k2d = k2 * depth
        free = abs(x2) * 2 * (math.cosh(2 * k2d) - 1) / (math.sinh(2 * k2d) + 2 * k2d)
    else:
        x2 = flap_x2(a.height, k, depth)
        free = abs(x2) * flap_transfer(k2, depth)
    print(f"kd {kd:.3f}, beat length {2 * math.pi / (k2 - 2 * k):.3f} m, bound a2 {bound * (a.height / 2) ** 2 * 1e3:.3f} mm "
          f"for the paddle's H; {theory} X2 {x2 * 1e3:.3f} mm, by which waveorder 1 adds a free a2 of "
          f"{free * 1e3:.3f} mm")
    lines = ["x_m,a1_order1_m,a2_order1_m,r_order1,a1_order2_m,a2_order2_m,r_order2"]
    rs = {1: [], 2: []}
    for i, x in enumerate(xs):
        row = [x]
        for order in (1, 2):
            t, z = read_level(runs[order] / "gauges" / f"g{i + 1:02d}.csv")
            keep = (t >= a.t0) & (t <= a.t1)
            a1, a2 = harmonics(t[keep], z[keep] - z[keep].mean(), a.period)
            r = a2 / (bound * a1 * a1)
            rs[order].append(r)
            row += [a1, a2, r]
        lines.append(",".join("%.5g" % v for v in row))
        print(f"x {x:5.2f}  order 1: a1 {row[1] * 1e3:6.2f} mm a2 {row[2] * 1e3:5.2f} mm r {row[3]:5.2f}   "
              f"order 2: a1 {row[4] * 1e3:6.2f} mm a2 {row[5] * 1e3:5.2f} mm r {row[6]:5.2f}", flush=True)
    pathlib.Path(a.out).write_text("\n".join(lines) + "\n")
    a1_mean = float(np.mean([float(l.split(",")[1]) for l in lines[1:]]))
    print(f"{theory} theory's beat of r for waveorder 1: 1 +- {free / (bound * a1_mean ** 2):.2f}")
    # r = c0 + A cos((k2 - 2k) x + phi), the beat of a free second harmonic (least squares).
    xa = np.array(xs)
    beat = np.column_stack([np.ones_like(xa), np.cos((k2 - 2 * k) * xa), np.sin((k2 - 2 * k) * xa)])
    series = {f"waveorder {o}": np.array(rs[o]) for o in (1, 2)}
    series["waveorder 2 - 1"] = series["waveorder 2"] - series["waveorder 1"]
    for name, r in series.items():
        c, *_ = np.linalg.lstsq(beat, r, rcond=None)
        rest = r - beat @ c
        print(f"{name}: r mean {r.mean():.3f}, min {r.min():.3f}, max {r.max():.3f}; beat amplitude "
              f"{math.hypot(c[1], c[2]):.3f}, phase {math.degrees(math.atan2(-c[2], c[1])):.0f} deg, residual RMS "
              f"{rest.std():.3f}")
    a.depth = depth
    phase_resolved(runs, xs, a, k, k2, bound)


if __name__ == "__main__":
    main()
