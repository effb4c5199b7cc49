#!/usr/bin/python3
"""Hydrostatic loads on the walls of a still tank, against rho g H^2 / 2 and its moment.

Runs gencase and the solver on the case (tests/validation/cases/hydrostatic_tank2d_Def.xml or
..._3d, a tank whose bottom and side walls are separate boundary mk, each with a <force>
gauge) at each --dp and Boundary (1 DBC, 2 mDBC), or reuses a finished run made from the same
XML by binaries no newer than it; averages each gauge over the last --window seconds (the
water settled) and compares:

- the side walls' normal force with rho0 g H^2 W / 2 (per metre in 2D, W = 1), H the water's
  depth and W its width across the wall, both from the fluid lattice (rows x dp, columns x dp:
  each particle stands for a cell dp wide). The interior's pressure being hydrostatic, the
  fluid on one side of the tank's mid-plane is pushed by exactly this force, so the wall that
  holds it does whatever the wall condition is; what is measured is the SPH pressure field's
  integral (its hydrostatic part, the free surface's kernel deficit) and the water's residual
  motion;
- the centre of pressure's height above the bottom face (M / F about the wall's foot, the face
  half a particle below the lowest fluid row) with H / 3; how the wall condition spreads the
  load over the kernel's reach shows here;
- the total vertical force on all walls with the water's weight (exactly what they hold when
  the water is at rest: sum m a = 0 over the fluid).

With --measuretool, the mDBC runs also get measuretool's wall sensors on the left wall (--wall,
dp/2 in front of its face) at the last part: their pressure against rho0 g (z_top - z), the
mean and the largest of p / (rho0 g (z_top - z)) - 1 over the sensors between 2 dp above the
bottom and 3 dp below the surface (reported, not checked: docs/VALIDATION.md).

Prints a table per run, writes OUT/hydrostatic_NAME.csv and OUT/hydrostatic_NAME.png (the side
wall's force against time per run). Exits 1 if a figure is outside its tolerance (--tol-force,
--tol-cp in dp, --tol-weight), 2 if a run fails.

Runs with /usr/bin/python3 (Debian's python3-numpy, python3-matplotlib).
"""

import argparse
import csv
import re
import subprocess
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts/pylib"))
from runs import RunError, case_time_max, put_parameter, run_or_reuse, set_dp  # noqa: E402

RHO0, G = 1000.0, 9.81


def gauge(run: Path, name: str):
    with open(run / "gauges" / f"{name}.csv", newline="") as f:
        rows = list(csv.reader(f))
    data = np.array([[float(v) for v in r] for r in rows[1:] if r])
    return {h.split(" ")[0]: data[:, k] for k, h in enumerate(rows[0])}


def fluid_lattice(run: Path, dp: float, dim: int):
    """The fluid lattice's columns (x, y) and rows (z) from the fluid box of the case XML the run
    was made from (run_or_reuse keeps it as source_Def.xml)."""
    text = (run / "source_Def.xml").read_text()
    box = re.search(r'<setmkfluid mk="0" />\s*<drawbox>.*?<size x="([^"]+)" y="([^"]+)" z="([^"]+)"', text, re.S)
    lx, ly, lz = (float(v) for v in box.groups())
    # GenCase's lattice: nodes at multiples of dp from the box's corner, the walls' first layer
    # on its faces: round(L / dp) - 1 fluid columns between two walls, round(H / dp) rows over
    # the bottom (the top face is free).
    nx = round(lx / dp) - 1
    ny = round(ly / dp) - 1 if dim == 3 else 1
    nz = round(lz / dp)
    return nx, ny, nz


def analyse(run: Path, dp: float, dim: int, window: float, t_max: float):
    nx, ny, nz = fluid_lattice(run, dp, dim)
    depth = nz * dp
    width = ny * dp if dim == 3 else 1.0
    length = nx * dp
    info = (run / "run.log").read_text()
    fluid = int(re.search(r"\((\d+) fluid\)", info).group(1))
    if fluid != nx * ny * nz:
        raise RunError(f"{run}: {fluid} fluid particles, not the {nx} x {ny} x {nz} lattice the "
                       "analysis assumes")
    mass = RHO0 * dp ** dim
    weight = fluid * mass * G
    expected = 0.5 * RHO0 * G * depth ** 2 * width
    out = {"dp": dp, "H": depth, "expected": expected, "weight": weight}
    z_face = dp / 2  # the bottom face: half a particle below the first fluid row (z = dp)
    for name, sign in (("left", -1), ("right", 1)):
        g = gauge(run, name)
        keep = g["time"] >= t_max - window
        fx = g["fx"][keep].mean()
        # The gauge's moment point is the wall's foot (x_wall, 0, 0): M_y = sum z f_x - sum
        # (x - x_wall) f_z, the second sum the wall's small vertical load (its three layers
        # within 2 dp of x_wall) times under 2 dp: under 0.05 dp on the centre's height.
        z_cp = g["my"][keep].mean() / fx
        out[name] = sign * fx
        out[name + "_cp"] = z_cp - z_face
        out[name + "_range"] = float(np.ptp(sign * g["fx"][keep]))
    total = gauge(run, "all")
    keep = total["time"] >= t_max - window
    out["hold"] = -total["fz"][keep].mean()
    out["series"] = gauge(run, "left")
    return out


def wall_sensors(measuretool: str, run: Path, dp: float, depth: float, out: Path):
    """The left wall's sensors at the last part: mean and largest p / p_hydrostatic - 1."""
    csv_path = out / f"{run.name}_wall.csv"
    subprocess.run([measuretool, str(run), "-q", "--wall", "1", "--vars", "press", "--csv", str(csv_path)],
                   check=True)
    with open(csv_path, newline="") as f:
        rows = list(csv.reader(f))
    last = rows[-1]
    with open(out / f"{run.name}_wall_points.csv", newline="") as f:
        where = [(float(r[1]), float(r[3])) for r in list(csv.reader(f))[1:]]
    top = depth + dp / 2  # the top row's centre at H (rows from z = dp), the water dp/2 above
    errors = []
    for k, (_, z) in enumerate(where):
        if 2 * dp <= z <= depth - 3 * dp and last[1 + k] != "nan":
            errors.append(float(last[1 + k]) / (RHO0 * G * (top - z)) - 1)
    if not errors:
        return float("nan"), float("nan")
    return float(np.mean(errors)), float(max(errors, key=abs))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", required=True, type=Path)
    ap.add_argument("--dp", type=float, nargs="+", required=True)
    ap.add_argument("--boundary", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--window", type=float, default=0.5, help="seconds averaged at the end")
    # The limits: the water at rest, its walls hold what its pressure field integrates to; what
    # is left is the settling's residual motion (the side force swings by about 0.1 % over the
    # window, the vertical load by less) and the SPH pressure's deficit at the free surface,
    # whose reach is the kernel's (2h = 2.8 dp) over a depth of H: dp / H = 1 / 25 at the
    # coarsest resolution, of which the force feels the square (the pressure there is small),
    # so under 0.5 %. The centre of pressure: a quarter of a particle.
    ap.add_argument("--tol-force", type=float, default=0.005, help="side wall force, relative")
    ap.add_argument("--tol-cp", type=float, default=0.25, help="centre of pressure, in dp")
    ap.add_argument("--tol-weight", type=float, default=0.001, help="walls' vertical load, relative")
    ap.add_argument("--gencase", required=True)
    ap.add_argument("--solver", required=True)
    ap.add_argument("--measuretool", help="also the wall sensors of the mDBC runs")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--work", type=Path, required=True)
    ap.add_argument("--out", type=Path, required=True)
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    a.work.mkdir(parents=True, exist_ok=True)
    name = a.case.name.replace("_Def.xml", "")
    dim = 3 if "3d" in name else 2
    t_max = case_time_max(a.case)
    results, failed = [], []
    for boundary in a.boundary:
        for dp in a.dp:
            label = f"{name}_b{boundary}_dp{dp:g}"
            case = a.work / f"{label}_Def.xml"
            text = put_parameter(set_dp(a.case.read_text(), dp), "Boundary", boundary)
            case.write_text(text)
            try:
                run = run_or_reuse(case, a.work / label, a.gencase, a.solver, a.threads, t_max)
            except RunError as e:
                print(f"{label}: {e}", file=sys.stderr)
                return 2
            r = analyse(run, dp, dim, a.window, t_max)
            r["boundary"] = boundary
            r["sensors"] = (wall_sensors(a.measuretool, run, dp, r["H"], a.out)
                            if a.measuretool and boundary == 2 and dim == 2 else (float("nan"),) * 2)
            results.append(r)
    unit = "N/m" if dim == 2 else "N"
    print(f"\n{name}: side walls against rho0 g H^2 W / 2, centre of pressure above the bottom face "
          f"against H/3, all walls' vertical load against the water's weight (mean of the last {a.window:g} s)")
    print(f"{'bound':>5} {'dp':>7} {'H':>6} {'theory':>9} {'left':>9} {'right':>9} {'err %':>7} "
          f"{'swing %':>7} {'cp-H/3 [dp]':>11} {'hold/weight-1 %':>15} {'sensors mean / max %':>20}")
    rows = []
    for r in results:
        err = max(abs(r["left"] / r["expected"] - 1), abs(r["right"] / r["expected"] - 1))
        cp = max(abs(r["left_cp"] - r["H"] / 3), abs(r["right_cp"] - r["H"] / 3)) / r["dp"]
        cp_signed = (0.5 * (r["left_cp"] + r["right_cp"]) - r["H"] / 3) / r["dp"]
        hold = r["hold"] / r["weight"] - 1
        swing = max(r["left_range"], r["right_range"]) / r["expected"]
        bname = "DBC" if r["boundary"] == 1 else "mDBC"
        print(f"{bname:>5} {r['dp']:7.4f} {r['H']:6.3f} {r['expected']:9.2f} {r['left']:9.2f} {r['right']:9.2f} "
              f"{100 * (0.5 * (r['left'] + r['right']) / r['expected'] - 1):+7.3f} {100 * swing:7.3f} "
              f"{cp_signed:+11.3f} {100 * hold:+15.3f} {100 * r['sensors'][0]:+10.2f} {100 * r['sensors'][1]:+9.2f}")
        rows.append([bname, r["dp"], r["H"], r["expected"], r["left"], r["right"], r["left_cp"], r["right_cp"],
                     r["hold"], r["weight"]])
        if err > a.tol_force:
            failed.append(f"{bname} dp {r['dp']:g}: side wall force off by {100 * err:.2f} % (limit {100 * a.tol_force:g} %)")
        if cp > a.tol_cp:
            failed.append(f"{bname} dp {r['dp']:g}: centre of pressure {cp:.2f} dp from H/3 (limit {a.tol_cp:g} dp)")
        if abs(hold) > a.tol_weight:
            failed.append(f"{bname} dp {r['dp']:g}: walls hold {100 * hold:+.2f} % of the weight (limit {100 * a.tol_weight:g} %)")
    with open(a.out / f"hydrostatic_{name}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["boundary", "dp [m]", "H [m]", f"rho g H^2 W/2 [{unit}]", f"left [{unit}]", f"right [{unit}]",
                    "left cp above bottom [m]", "right cp above bottom [m]", f"walls' vertical load [{unit}]",
                    f"weight [{unit}]"])
        w.writerows(rows)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(8, 4))
        for r in results:
            s = r["series"]
            ax.plot(s["time"], -s["fx"] / r["expected"], lw=0.8,
                    label=f"{'DBC' if r['boundary'] == 1 else 'mDBC'} dp {r['dp']:g}")
        ax.axhline(1, color="k", lw=0.6)
        ax.set_ylim(0.9, 1.1)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("left wall force / (rho g H^2 W / 2)")
        ax.legend(fontsize="small")
        ax.grid(alpha=0.3)
        ax.set_title(name)
        fig.tight_layout()
        fig.savefig(a.out / f"hydrostatic_{name}.png", dpi=110)
    except ImportError:
        print("no matplotlib: no plot")
    for line in failed:
        print("FAIL:", line)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
