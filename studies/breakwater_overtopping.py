#!/usr/bin/python3
"""Overtopping of cases/breakwater2d's seawall with its crest lowered, against EurOtop.

Generates the case at each --dp with the 1:2 slope ending at a crest --crest metres high (the
case's is 0.5 m: 0.2 m of freeboard, over which nothing overtops), its `overtopping` flow gauge
and `crest` maxz gauge moved to the crest's seaward edge, runs it to --tmax (or reuses a
finished run), and reports the mean overtopping discharge per metre over [--t0, --tmax]: the
gauge's `crossed` volume at the two times, their difference over the interval.

EurOtop (2018), smooth impermeable slope, mean discharge q / sqrt(g Hm0^3):
  eq. 5.10  0.023 / sqrt(tan a) gamma_b xi exp(-(2.7 Rc / (xi Hm0 gamma_b gamma_f gamma_beta gamma_v))^1.3)
  eq. 5.11  at most 0.09 exp(-(1.5 Rc / (Hm0 gamma_f gamma_beta gamma*))^1.3)
with all gammas 1, xi = tan a / sqrt(Hm0 / L0), L0 = g T^2 / (2 pi); the formulas are for
irregular waves of spectral height Hm0 and period Tm-1,0, here fed the regular waves' H and T.
They are EurOtop's mean-value formulas; the manual gives their coefficients' scatter, which at
these freeboards spreads q over a large factor: compare orders of magnitude, not digits.

    studies/breakwater_overtopping.py --work W --dp 0.02 0.01 --crest 0.36 --threads 2
"""
import argparse
import csv
import math
import pathlib
import re
import sys

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(SOURCE_DIR / "scripts/pylib"))
from runs import RunError, run_or_reuse, set_dp, water_lost  # noqa: E402

TOE_X, SLOPE, SWL, H, T, G = 3.0, 0.5, 0.3, 0.06, 1.2, 9.81


def eurotop(crest):
    rc = crest - SWL
    l0 = G * T * T / (2 * math.pi)
    xi = SLOPE / math.sqrt(H / l0)
    q510 = 0.023 / math.sqrt(SLOPE) * xi * math.exp(-((2.7 * rc / (xi * H)) ** 1.3))
    q511 = 0.09 * math.exp(-((1.5 * rc / H) ** 1.3))
    return min(q510, q511) * math.sqrt(G * H ** 3), q510 * math.sqrt(G * H ** 3), q511 * math.sqrt(G * H ** 3), xi


def lowered(text, crest):
    """The case with the slope ending at z = crest and the crest's box and gauges moved."""
    edge = TOE_X + crest / SLOPE
    length = crest * math.sqrt(1 + 1 / SLOPE ** 2)
    new, n = re.subn(r'<size x="1.118034" y="2" z="1" />', f'<size x="{length:.6f}" y="2" z="1" />', text)
    if n != 1:
        raise RunError("the case's slope box is not where this study expects it")
    new, n = re.subn(r'<point x="4" y="-1" z="0" />\s*<size x="0.44" y="2" z="0.5" />',
                     f'<point x="{edge:g}" y="-1" z="0" /><size x="{4.44 - edge:g}" y="2" z="{crest:g}" />', new)
    if n != 1:
        raise RunError("the case's crest box is not where this study expects it")
    new = re.sub(r'(<flow name="overtopping"[^>]*>\s*<point) x="4" y="0" z="0.5"', rf'\1 x="{edge:g}" y="0" z="{crest:g}"', new)
    new = re.sub(r'(<maxz name="crest"[^>]*>\s*<point0) x="4.05" y="0" z="0.5"',
                 rf'\1 x="{edge + 0.05:g}" y="0" z="{crest:g}"', new)
    if f'x="{edge:g}" y="0" z="{crest:g}"' not in new:
        raise RunError("the case's overtopping gauge is not where this study expects it")
    return new


def crossed_at(run, t):
    with open(run / "gauges" / "overtopping.csv") as f:
        rows = [r for r in csv.reader(f)][1:]
    best = min(rows, key=lambda r: abs(float(r[0]) - t))
    return float(best[0]), float(best[2])


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--gencase", default=str(SOURCE_DIR / "build/release/gencase/gencase"))
    p.add_argument("--solver", default=str(SOURCE_DIR / "build/release/solver/solver"))
    p.add_argument("--work", required=True, type=pathlib.Path)
    p.add_argument("--dp", type=float, nargs="+", default=[0.02])
    p.add_argument("--crest", type=float, default=0.36)
    p.add_argument("--t0", type=float, default=4.0)
    p.add_argument("--tmax", type=float, default=10.0)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--max-lost", type=float, default=0.001)
    a = p.parse_args()
    source = (SOURCE_DIR / "cases/breakwater2d/breakwater2d_Def.xml").read_text()
    q, q510, q511, xi = eurotop(a.crest)
    print(f"crest z = {a.crest:g} m, Rc = {a.crest - SWL:.3f} m = {(a.crest - SWL) / H:.2f} H, xi = {xi:.2f}: "
          f"EurOtop q = {q:.3g} m^3/s per m (eq. 5.10 {q510:.3g}, 5.11 {q511:.3g})")
    for dp in a.dp:
        name = f"overtopping_crest{a.crest:g}_dp{dp:g}"
        case = a.work / f"{name}_Def.xml"
        a.work.mkdir(parents=True, exist_ok=True)
        case.write_text(set_dp(lowered(source, a.crest), dp))
        try:
            run = run_or_reuse(case, a.work / name, a.gencase, a.solver, a.threads, a.tmax)
            lost = water_lost(run, a.max_lost)
        except RunError as e:
            print(f"{name}: {e}", file=sys.stderr)
            return 2
        t0, v0 = crossed_at(run, a.t0)
        t1, v1 = crossed_at(run, a.tmax)
        rate = (v1 - v0) / (t1 - t0)
        print(f"dp {dp:g}: {v1:.4g} m^3/m crossed by t = {t1:.2f} s; mean discharge over t = {t0:.2f} to {t1:.2f} s "
              f"{rate:.3g} m^3/s per m, {rate / q:.2f} x EurOtop's" + (f"; {lost}" if lost else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
