#!/usr/bin/python3
"""Run-up on cases/breakwater2d's seawall at a given dp, on lines at several offsets from the face.

Generates the case at --dp with its `runup` gauge replaced by one line per --offsets value
(metres from the 1:2 face along its outward normal, from the face at z = 0.1 m up to the crest
at z = 0.5 m), runs it to --tmax, and reports over whole wave periods of [--t0, --t1]:

- at `level_x1` and `level_x2`: the mean over the periods of crest minus trough;
- on each run-up line: its reading at rest (t = 0: the still surface meeting the line), the
  mean over the periods of the highest rise above it, and the highest rise; a rise that reaches
  the line's crest end means the wave overtopped.

A run that excluded fluid particles (run.json) is not analysed unless --max-lost allows it.

    studies/breakwater_runup.py --work W --dp 0.01 --threads 2 [--offsets 0.01 0.02 0.05]
                              [--out runup.csv]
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
from runs import RunError, set_dp, set_parameter, water_lost  # noqa: E402
from waveflume import read_level  # noqa: E402

TOE_X, SLOPE, CREST_Z, LOW_Z = 3.0, 0.5, 0.5, 0.1  # the face z = SLOPE (x - TOE_X), up to the crest
NORMAL_X, NORMAL_Z = -math.sin(math.atan(SLOPE)), math.cos(math.atan(SLOPE))  # the face's outward normal


def runup_lines(offsets):
    """<swl> gauges parallel to the face, `offset` metres off it along its outward normal."""
    x0, x1 = TOE_X + LOW_Z / SLOPE, TOE_X + CREST_Z / SLOPE
    out = []
    for d in offsets:
        out.append(f'<swl name="runup_{d * 1000:g}mm"><point0 x="{x0 + d * NORMAL_X:.6f}" y="0" '
                   f'z="{LOW_Z + d * NORMAL_Z:.6f}" /><point2 x="{x1 + d * NORMAL_X:.6f}" y="0" '
                   f'z="{CREST_Z + d * NORMAL_Z:.6f}" /><pointdp coefdp="0.25" /></swl>')
    return "\n".join(out)


def per_period(t, z, t0, t1, period):
    """(highest, lowest) of z in each whole period of [t0, t1]."""
    n = int((t1 - t0) / period + 1e-9)
    out = []
    for k in range(n):
        m = (t >= t0 + k * period) & (t < t0 + (k + 1) * period)
        out.append((z[m].max(), z[m].min()))
    return np.array(out)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--gencase", default=str(SOURCE_DIR / "build/release/gencase/gencase"))
    p.add_argument("--solver", default=str(SOURCE_DIR / "build/release/solver/solver"))
    p.add_argument("--case", default=str(SOURCE_DIR / "cases/breakwater2d/breakwater2d_Def.xml"))
    p.add_argument("--work", required=True)
    p.add_argument("--dp", type=float, required=True)
    p.add_argument("--offsets", type=float, nargs="+", default=[0.01, 0.02, 0.05])
    p.add_argument("--tmax", type=float, default=10.0)
    p.add_argument("--t0", type=float, default=5.0)
    p.add_argument("--t1", type=float, default=10.0)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--reuse", action="store_true", help="analyse the run left in WORK")
    p.add_argument("--max-lost", type=float, default=0.0,
                   help="fraction of the fluid particles the run may have excluded and still be analysed (default 0)")
    p.add_argument("--out", default=None, help="CSV of the figures")
    a = p.parse_args()
    text = pathlib.Path(a.case).read_text()
    period = float(re.search(r'<waveperiod value="([^"]*)"', text).group(1))
    height = float(re.search(r'<waveheight value="([^"]*)"', text).group(1))
    text = set_parameter(set_dp(text, a.dp), "TimeMax", "%g" % a.tmax)
    text, n = re.subn(r'<swl name="runup".*?</swl>', lambda m: runup_lines(a.offsets), text, flags=re.S)
    if n != 1:
        raise SystemExit(f"{a.case}: no single <swl name=\"runup\"> gauge to replace")
    work = pathlib.Path(a.work)
    run = work / f"breakwater2d_dp{a.dp:g}"
    if not a.reuse:
        work.mkdir(parents=True, exist_ok=True)
        case = work / f"breakwater2d_dp{a.dp:g}_Def.xml"
        case.write_text(text)
        subprocess.run([a.gencase, "-q", str(case), str(run)], check=True)
        subprocess.run([a.solver, "-q", "--threads", str(a.threads), str(run)], check=True)
    try:
        lost = water_lost(run, a.max_lost)
    except RunError as e:
        raise SystemExit(str(e))
    if lost:
        print(f"{lost}; analysed all the same (--max-lost {a.max_lost:g})")
    rows = [("gauge", "offset_m", "rest_m", "mean_highest_m", "highest_m", "crest_trough_m")]
    print(f"dp {a.dp:g}, H {height:g} m, T {period:g} s, periods of [{a.t0:g}, {a.t1:g}] s")
    for g in ("level_x1", "level_x2"):
        t, z = read_level(run / "gauges" / f"{g}.csv")
        pp = per_period(t, z, a.t0, a.t1, period)
        ct = float(np.mean(pp[:, 0] - pp[:, 1]))
        rows.append((g, "", "", "", "", f"{ct:.4f}"))
        print(f"{g}: crest to trough, mean over the periods {ct:.4f} m")
    for d in a.offsets:
        g = f"runup_{d * 1000:g}mm"
        t, z = read_level(run / "gauges" / f"{g}.csv")
        rest = z[0]
        pp = per_period(t, z, a.t0, a.t1, period)
        window = (t >= a.t0) & (t <= a.t1)
        mean_high, high = float(np.mean(pp[:, 0]) - rest), float(z[window].max() - rest)
        top = CREST_Z + d * NORMAL_Z
        over = " (reaches the crest end: overtopping)" if z[window].max() >= top - 1e-3 else ""
        rows.append((g, f"{d:g}", f"{rest:.4f}", f"{mean_high:.4f}", f"{high:.4f}", ""))
        print(f"{g}: rest {rest:.4f} m; run-up, highest of each period, mean {mean_high:.4f} m = {mean_high / height:.2f} H; "
              f"highest {high:.4f} m = {high / height:.2f} H{over}")
    if a.out:
        with open(a.out, "w", newline="") as f:
            csv.writer(f).writerows(rows)


if __name__ == "__main__":
    main()
