#!/usr/bin/python3
"""Regular waves in cases/waveflume2d: wave height, period and reflection from the solver's gauges.

Runs gencase and the solver on the flume (or, with --reuse, reads a run left in WORK), then
analyses the water level gauges (gauges/level_x1.csv, ... from the case's <gauges>) over the
window of steady waves [--t0, --t1]:

- period T: mean time between successive zero up-crossings of eta - mean(eta);
- height H: mean crest-to-trough height of the waves between up-crossings;
- reflection coefficient Kr from two gauges a distance dx apart (Goda & Suzuki 1976, first
  harmonic): with A1, A2 the complex amplitudes of the wave frequency at the two gauges,
  k from the linear dispersion relation, incident a_I and reflected a_R amplitudes solve
  A1 = a_I + a_R, A2 = a_I e^{-i k dx} + a_R e^{i k dx}.

The targets come from the case: H and T of its <piston>. Exits non-zero when H is not within
--h-tol (relative) of the target at every gauge, T not within --t-tol, or Kr above --kr-max.
Writes OUT/waveflume.csv (one row per gauge) and OUT/waveflume.png (the gauge records).
"""
import argparse
import csv
import math
import pathlib
import re
import subprocess
import sys

import numpy as np
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts/pylib"))
from runs import set_dp  # noqa: E402

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]


def dispersion_k(period, depth, g=9.81):
    w = 2 * math.pi / period
    k = w * w / g
    for _ in range(100):  # Newton on f(k) = g k tanh(k d) - w^2
        t = math.tanh(k * depth)
        f = g * k * t - w * w
        df = g * t + g * k * depth * (1 - t * t)
        k -= f / df
    return k


def read_level(path):
    t, z = [], []
    with open(path) as f:
        r = csv.reader(f)
        next(r)
        for row in r:
            if row[3] != "nan":
                t.append(float(row[0]))
                z.append(float(row[3]))
    return np.array(t), np.array(z)


def zero_upcrossing(t, eta):
    up = [i for i in range(1, len(eta)) if eta[i - 1] < 0 <= eta[i]]
    times = [t[i - 1] + (t[i] - t[i - 1]) * (-eta[i - 1]) / (eta[i] - eta[i - 1]) for i in up]
    heights = [eta[a:b].max() - eta[a:b].min() for a, b in zip(up[:-1], up[1:])]
    periods = np.diff(times)
    return periods, np.array(heights)


def first_harmonic(t, eta, period):
    w = 2 * math.pi / period
    span = (t[-1] - t[0])
    n = max(1, int(span / period))  # whole periods only
    keep = t <= t[0] + n * period
    tt, ee = t[keep], eta[keep]
    return 2 * np.trapz(ee * np.exp(-1j * w * tt), tt) / (tt[-1] - tt[0])


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--gencase", default=str(SOURCE_DIR / "build/release/gencase/gencase"))
    p.add_argument("--solver", default=str(SOURCE_DIR / "build/release/solver/solver"))
    p.add_argument("--case", default=str(SOURCE_DIR / "cases/waveflume2d/waveflume2d_Def.xml"))
    p.add_argument("--work", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--dp", type=float, default=None, help="particle spacing (default: the case's)")
    p.add_argument("--tmax", type=float, default=None)
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--reuse", action="store_true")
    p.add_argument("--gauges", default="level_x1,level_x2,level_x3")
    p.add_argument("--t0", type=float, required=True, help="start of the steady window, s")
    p.add_argument("--t1", type=float, required=True, help="end of the steady window, s")
    p.add_argument("--h-tol", type=float, default=0.05)
    p.add_argument("--t-tol", type=float, default=0.01)
    p.add_argument("--kr-max", type=float, default=0.10)
    p.add_argument("--kr-gauges", default="level_x2,level_x3", help="two gauges, or none")
    a = p.parse_args()
    work, out = pathlib.Path(a.work), pathlib.Path(a.out)
    work.mkdir(parents=True, exist_ok=True)
    out.mkdir(parents=True, exist_ok=True)
    text = pathlib.Path(a.case).read_text()
    height = float(re.search(r'<waveheight value="([^"]+)"', text).group(1))
    period = float(re.search(r'<waveperiod value="([^"]+)"', text).group(1))
    depth = float(re.search(r'<depth value="([^"]+)"', text).group(1))
    if a.dp:
        text = set_dp(text, a.dp)
    run = work / "run"
    if not a.reuse:
        (work / "waveflume2d_Def.xml").write_text(text)
        subprocess.run([a.gencase, "-q", str(work / "waveflume2d_Def.xml"), str(run)], check=True)
        cmd = [a.solver, str(run), "-q", "--threads", str(a.threads)]
        if a.tmax:
            cmd += ["--tmax", str(a.tmax)]
        subprocess.run(cmd, check=True)
    k = dispersion_k(period, depth)
    rows, ok = [], True
    records = {}
    for name in a.gauges.split(","):
        t, z = read_level(run / "gauges" / (name + ".csv"))
        w = (t >= a.t0) & (t <= a.t1)
        eta = z[w] - z[w].mean()
        periods, heights = zero_upcrossing(t[w], eta)
        if len(heights) == 0:
            print("FAIL: %s: no whole wave in [%g, %g] s" % (name, a.t0, a.t1))
            return 1
        h_mean, t_mean = float(np.mean(heights)), float(np.mean(periods))
        h_err, t_err = h_mean / height - 1, t_mean / period - 1
        good = abs(h_err) <= a.h_tol and abs(t_err) <= a.t_tol
        ok &= good
        rows.append([name, len(heights), h_mean, h_err, t_mean, t_err])
        records[name] = (t, z, t[w], eta)
        print("%s: %d waves, H %.4f m (%+.1f %% of %.3f), T %.4f s (%+.2f %% of %.3f)%s" % (
            name, len(heights), h_mean, 100 * h_err, height, t_mean, 100 * t_err, period, "" if good else "  FAIL"))
    if a.kr_gauges == "none":
        return 0 if ok else 1
    g1, g2 = a.kr_gauges.split(",")
    x1 = float(re.search(r"_x([0-9.]+)$", g1).group(1))
    x2 = float(re.search(r"_x([0-9.]+)$", g2).group(1))
    A1 = first_harmonic(records[g1][2], records[g1][3], period)
    A2 = first_harmonic(records[g2][2], records[g2][3], period)
    dx = x2 - x1
    # [1 1; e^{-ikdx} e^{ikdx}] [aI; aR] = [A1; A2]
    m = np.array([[1, 1], [np.exp(-1j * k * dx), np.exp(1j * k * dx)]])
    a_i, a_r = np.linalg.solve(m, np.array([A1, A2]))
    kr = abs(a_r) / abs(a_i)
    kr_good = kr <= a.kr_max
    ok &= kr_good
    print("reflection (%s, %s; dx/L = %.2f): Kr = %.3f%s" % (g1, g2, dx * k / (2 * math.pi), kr, "" if kr_good else "  FAIL"))
    with open(out / "waveflume.csv", "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(["gauge", "waves", "H_m", "H_rel_error", "T_s", "T_rel_error"])
        wr.writerows(rows)
        wr.writerow(["Kr " + a.kr_gauges, "", kr, "", "", ""])
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(len(records), 1, figsize=(9, 2.2 * len(records)), sharex=True)
        for axis, (name, (t, z, tw, eta)) in zip(np.atleast_1d(ax), records.items()):
            axis.plot(t, z - depth, lw=0.8)
            axis.axvspan(a.t0, a.t1, color="0.9")
            axis.axhline(height / 2, ls=":", c="k")
            axis.axhline(-height / 2, ls=":", c="k")
            axis.set_ylabel(name + "\neta [m]")
        np.atleast_1d(ax)[-1].set_xlabel("t [s]")
        fig.tight_layout()
        fig.savefig(out / "waveflume.png", dpi=110)
    except ImportError:
        pass
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
