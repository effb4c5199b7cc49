#!/usr/bin/python3
"""Field-wise self-convergence of a 2D run at a ladder of dp (halving): how fast the SPH fields
approach each other as dp shrinks, with no experiment in the measure.

Takes the run directories of one case at dp, dp/2, dp/4, ... (for example the ones
studies/runtime_error.py leaves in its work folder) and, at each of --times, puts every run's fluid
on one grid of spacing --grid (default: the finest run's dp) by the run's own kernel and h:

    c(x) = sum_j (m_j / rho_j) W(x - x_j, h)            (the kernel sum: about 1 in the water)
    f(x) = sum_j (m_j / rho_j) f_j W(x - x_j, h) / c(x)  (Shepard: velocity, pressure)

A node is wet where c >= 0.5. Between two successive rungs (coarse, fine) the differences are

    area: |wet(coarse) xor wet(fine)| / |wet(fine)|        (where the free surface lies)
    u:    RMS over nodes wet in both of |u_c - u_f| / sqrt(g H)
    p:    RMS over nodes wet in both of (p_c - p_f) / (rho0 g H)

with H the column's initial height. With three rungs dp, dp/2, dp/4 the observed order of each
measure is log2(D(dp, dp/2) / D(dp/2, dp/4)) (the usual self-convergence estimate: no exact
solution needed). One CSV row per time and pair of rungs, the orders on stdout and in a second
CSV, and a log-log plot of the differences against the coarse dp.

    /usr/bin/python3 studies/self_convergence.py --runs W/dambreak2d_dp0.04 W/dambreak2d_dp0.02 \
        W/dambreak2d_dp0.01 --times 0.25 0.5 0.75 --out O
"""
import argparse
import csv
import math
import pathlib
import sys

import h5py
import numpy as np
from scipy.spatial import cKDTree

FLUID = 3
MEASURES = ("area", "u", "p")


def kernel(q, h, name):
    """2D Wendland C2 or cubic spline, as solver/physics/kernels.hpp (support 2h)."""
    w = np.zeros_like(q)
    if name == "wendland":
        inside = q < 2.0
        qq = q[inside]
        w[inside] = 7.0 / (4.0 * math.pi * h * h) * (1.0 - 0.5 * qq) ** 4 * (2.0 * qq + 1.0)
    elif name == "cubic":
        a = 10.0 / (7.0 * math.pi * h * h)
        near = q < 1.0
        far = (q >= 1.0) & (q < 2.0)
        w[near] = a * (1.0 - 1.5 * q[near] ** 2 + 0.75 * q[near] ** 3)
        w[far] = a * 0.25 * (2.0 - q[far]) ** 3
    else:
        raise SystemExit(f"error: kernel '{name}' is not one this script knows (wendland, cubic)")
    return w


def read_part(run_dir: pathlib.Path, time: float):
    """The part of run_dir written nearest `time` (a part is written at the first step at or past
    its output time, so runs of different dp differ by under a step): attrs and fluid arrays."""
    best = None
    for path in sorted((run_dir / "parts").glob("part_*.h5")):
        with h5py.File(path, "r") as f:
            t = float(f.attrs["time"])
        if best is None or abs(t - time) < abs(best[1] - time):
            best = (path, t)
    if best is None or abs(best[1] - time) > 1e-3:
        raise SystemExit(f"error: {run_dir}/parts has no part within 1 ms of t = {time} s: "
                         "choose --times among the runs' output times")
    with h5py.File(best[0], "r") as f:
        if int(f.attrs["dim"]) != 2:
            raise SystemExit(f"error: {best[0]}: a 3D run; this measure is for 2D runs")
        attrs = {k: f.attrs[k] for k in ("dp", "h", "kernel", "rho0", "b", "gamma", "mass_fluid",
                                         "time")}
        fluid = f["type"][:] == FLUID
        pos = f["pos"][:][fluid][:, [0, 2]]
        vel = f["vel"][:][fluid][:, [0, 2]].astype(np.float64)
        rho = f["rho"][:][fluid].astype(np.float64)
    kernel_name = attrs["kernel"]
    attrs["kernel"] = kernel_name.decode() if isinstance(kernel_name, bytes) else str(kernel_name)
    return attrs, pos, vel, rho


def fields_on_grid(attrs, pos, vel, rho, nodes):
    """Kernel sum, Shepard velocity and pressure at the grid nodes."""
    h = float(attrs["h"])
    tree_nodes, tree_parts = cKDTree(nodes), cKDTree(pos)
    pairs = tree_nodes.sparse_distance_matrix(tree_parts, 2.0 * h, output_type="ndarray")
    i, j, r = pairs["i"], pairs["j"], pairs["v"]
    vol = float(attrs["mass_fluid"]) / rho
    wv = kernel(r / h, h, attrs["kernel"]) * vol[j]
    pressure = float(attrs["b"]) * ((rho / float(attrs["rho0"])) ** float(attrs["gamma"]) - 1.0)
    n = len(nodes)
    c = np.bincount(i, weights=wv, minlength=n)
    safe = np.where(c > 0.0, c, 1.0)
    u = np.stack([np.bincount(i, weights=wv * vel[j, k], minlength=n) for k in range(2)], axis=1)
    u /= safe[:, None]
    p = np.bincount(i, weights=wv * pressure[j], minlength=n) / safe
    return c, u, p


def differences(coarse, fine, u_scale, p_scale):
    c_c, u_c, p_c = coarse
    c_f, u_f, p_f = fine
    wet_c, wet_f = c_c >= 0.5, c_f >= 0.5
    both = wet_c & wet_f
    if not both.any():
        raise SystemExit("error: the two runs share no wet node at this time")
    area = np.count_nonzero(wet_c ^ wet_f) / np.count_nonzero(wet_f)
    du = np.sqrt(np.mean(np.sum((u_c[both] - u_f[both]) ** 2, axis=1))) / u_scale
    dpress = np.sqrt(np.mean((p_c[both] - p_f[both]) ** 2)) / p_scale
    return {"area": area, "u": du, "p": dpress}


def column_height(run_dir: pathlib.Path) -> float:
    with h5py.File(run_dir / "initial.h5", "r") as f:
        fluid = f["type"][:] == FLUID
        z = f["pos"][:][fluid][:, 2]
        dp = float(f.attrs["dp"])
    return z.max() - z.min() + dp


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--runs", nargs="+", required=True, help="run directories, coarsest first, dp halving")
    p.add_argument("--times", nargs="+", type=float, required=True, help="output times to compare, s")
    p.add_argument("--grid", type=float, default=None, help="grid spacing, m (default: finest dp)")
    p.add_argument("--gravity", type=float, default=9.81)
    p.add_argument("--out", required=True, help="folder for the CSV files and the plot")
    a = p.parse_args()
    runs = [pathlib.Path(r) for r in a.runs]
    if len(runs) < 2:
        raise SystemExit("error: --runs needs at least two run directories")
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)

    height = column_height(runs[0])
    rows, diffs = [], {}
    for time in a.times:
        parts = [read_part(r, time) for r in runs]
        dps = [float(pt[0]["dp"]) for pt in parts]
        for d0, d1 in zip(dps, dps[1:]):
            if abs(d0 / d1 - 2.0) > 1e-6:
                raise SystemExit(f"error: dp {d0} then {d1}: the runs must halve dp, coarsest first")
        rho0 = float(parts[0][0]["rho0"])
        u_scale, p_scale = math.sqrt(a.gravity * height), rho0 * a.gravity * height
        spacing = a.grid or dps[-1]
        lo = np.min([pt[1].min(axis=0) for pt in parts], axis=0) - 2.0 * dps[0]
        hi = np.max([pt[1].max(axis=0) for pt in parts], axis=0) + 2.0 * dps[0]
        xs = np.arange(lo[0], hi[0] + spacing, spacing)
        zs = np.arange(lo[1], hi[1] + spacing, spacing)
        nodes = np.stack(np.meshgrid(xs, zs, indexing="ij"), axis=-1).reshape(-1, 2)
        fields = [fields_on_grid(*pt, nodes) for pt in parts]
        for k in range(len(runs) - 1):
            d = differences(fields[k], fields[k + 1], u_scale, p_scale)
            diffs[(time, k)] = d
            rows.append({"time_s": time, "dp_coarse": dps[k], "dp_fine": dps[k + 1],
                         "t_coarse_s": f"{float(parts[k][0]['time']):.5f}",
                         "t_fine_s": f"{float(parts[k + 1][0]['time']):.5f}",
                         **{f"diff_{m}": f"{d[m]:.5g}" for m in MEASURES}})
            print(f"t = {time:g} s, dp {dps[k]:g} vs {dps[k + 1]:g}: area {100 * d['area']:.2f} %, "
                  f"u {100 * d['u']:.2f} % of sqrt(gH), p {100 * d['p']:.2f} % of rho0 g H")

    with open(out / "self_convergence.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    orders = []
    for time in a.times:
        for k in range(len(runs) - 2):
            d0, d1 = diffs[(time, k)], diffs[(time, k + 1)]
            row = {"time_s": time, "dp_coarse": rows[0]["dp_coarse"] / 2 ** k}
            for m in MEASURES:
                row[f"order_{m}"] = f"{math.log2(d0[m] / d1[m]):.3f}" if d1[m] > 0 else "inf"
            orders.append(row)
            print(f"t = {time:g} s, from dp {row['dp_coarse']:g}: observed order area "
                  f"{row['order_area']}, u {row['order_u']}, p {row['order_p']}")
    if orders:
        with open(out / "self_convergence_orders.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(orders[0]))
            w.writeheader()
            w.writerows(orders)
    plot(out / "self_convergence.png", rows, a.times)


def plot(path, rows, times):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not found: no plot", file=sys.stderr)
        return
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8))
    labels = {"area": "wet area differing (fraction)", "u": "velocity RMS / sqrt(gH)",
              "p": "pressure RMS / (rho0 g H)"}
    for ax, m in zip(axes, MEASURES):
        for time in times:
            sel = [r for r in rows if r["time_s"] == time]
            ax.loglog([r["dp_coarse"] for r in sel], [float(r[f"diff_{m}"]) for r in sel], "o-",
                      label=f"t = {time:g} s")
        ax.set_xlabel("coarse dp of the pair (m)")
        ax.set_title(labels[m], fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
