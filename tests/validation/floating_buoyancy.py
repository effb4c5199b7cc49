#!/usr/bin/python3
"""Buoyancy at rest: a floating body in still water settles to its Archimedes draft.

Runs gencase and the solver on the case (one floating body: a box, 2D or 3D, or a sphere), or
reuses a finished run made from the same XML by binaries no newer than it, then compares the
mean draft over the last --window seconds with Archimedes's:

- the body's volume and shape come from its particles at t = 0, each standing for a cube of
  side dp (dp^2 in 2D, per metre of width): a box of nx x ny x nz particles is nx dp x ny dp x
  nz dp; a sphere of n particles has the radius of the ball of volume n dp^3;
- its mass is case.xml's massbody (what the solver moves);
- the draft that carries it: M / (rho0 A) for a box (A its waterplane area: width in 2D), the
  depth d of the spherical cap of volume M / rho0 for a sphere, pi d^2 (3 R - d) / 3;
- the simulated draft: the mean water level z_s minus the body's lowest point (its centre's z
  from floating/mkMK.csv, minus half the box's height, or minus R), both averaged over the
  window. z_s is the mean over the lattice columns of fluid more than 2 dp from the body
  and 3 dp from the walls of their top particle's z + dp / 2 (each particle carries a layer dp
  thick): the columns on both sides of the body, so that the tank's first sloshing mode, odd
  about the body, cancels in the mean;
- the error (simulated - Archimedes) in dp must be within --tol-dp. The SPH free surface is
  known to within dp / 2 (the half layer above the top particle), so dp / 2 is the resolution
  of this comparison; the heave oscillation left in the window (its amplitude is printed) adds
  to it, the tank's sloshing keeping it at about dp / 2 in the 2D case.

Also prints the mean pitch/roll (a symmetric body stays level) and writes OUT/NAME_draft.png
(the centre's z against time with the Archimedes level) and OUT/NAME_draft.csv.
Exits 1 if a check fails, 2 if the run fails.

Runs with /usr/bin/python3 (Debian's python3-h5py, python3-numpy, python3-matplotlib).
"""

import argparse
import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts/pylib"))
from runs import RunError, case_time_max, run_or_reuse  # noqa: E402

FLOATING, FLUID = 2, 3


def read_series(path: Path):
    lines = path.read_text().splitlines()
    names = lines[0].split(";")
    data = np.array([[float(v) for v in line.split(";")] for line in lines[1:] if line])
    return {n: data[:, k] for k, n in enumerate(names)}


def cap_depth(volume: float, radius: float) -> float:
    """The depth d of the cap of a sphere of `radius` with `volume` (bisection)."""
    lo, hi = 0.0, 2 * radius
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if math.pi * mid * mid * (3 * radius - mid) / 3 < volume:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def water_level(path: Path, dp: float, dim: int, centre, half_width: float, lo, hi) -> float:
    """Mean over far lattice columns of the top fluid particle's z + dp / 2."""
    with h5py.File(path, "r") as f:
        pos = f["pos"][:][f["type"][:] == FLUID]
    key_axes = [0] if dim == 2 else [0, 1]
    keep = np.ones(len(pos), bool)
    for a in key_axes:
        keep &= (pos[:, a] > lo[a] + 3 * dp) & (pos[:, a] < hi[a] - 3 * dp)
    dist = np.sqrt(sum((pos[:, a] - centre[a]) ** 2 for a in key_axes))
    keep &= dist > half_width + 2 * dp
    pos = pos[keep]
    if len(pos) == 0:
        raise RunError(f"{path}: no fluid column far enough from the body and the walls")
    keys = np.round(pos[:, key_axes] / dp).astype(np.int64)
    cols = {}
    for k, z in zip(map(tuple, keys), pos[:, 2]):
        cols[k] = max(cols.get(k, -math.inf), z)
    return float(np.mean(list(cols.values()))) + dp / 2


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--case", required=True, help="case XML with one floating body")
    p.add_argument("--shape", choices=("box", "sphere"), default="box")
    p.add_argument("--gencase", required=True)
    p.add_argument("--solver", required=True)
    p.add_argument("--work", required=True, help="folder for the run dir")
    p.add_argument("--out", required=True, help="folder for the plot and the CSV")
    p.add_argument("--tmax", type=float, default=None, help="simulated time (default: TimeMax)")
    p.add_argument("--window", type=float, default=1.0, help="averaging window before the end (s)")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--tol-dp", type=float, default=0.5, help="largest |draft error| in dp")
    p.add_argument("--rerun", action="store_true", help="run even if a current run exists")
    args = p.parse_args()

    name = Path(args.case).name.removesuffix(".xml").removesuffix("_Def")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    try:
        tmax = args.tmax if args.tmax is not None else case_time_max(Path(args.case))
        run_dir = run_or_reuse(Path(args.case), Path(args.work) / name, args.gencase, args.solver,
                               args.threads, tmax, args.rerun)
        series_files = sorted((run_dir / "floating").glob("mk*.csv"))
        if len(series_files) != 1:
            raise RunError(f"{run_dir}/floating holds {len(series_files)} body series, not 1")
        s = read_series(series_files[0])
    except RunError as e:
        print(f"FAIL: {e}", file=sys.stderr)
        return 2

    with h5py.File(run_dir / "initial.h5", "r") as f:
        dp, dim, rho0 = float(f.attrs["dp"]), int(f.attrs["dim"]), float(f.attrs["rho0"])
        pos, typ = f["pos"][:], f["type"][:]
    body = pos[typ == FLOATING]
    fluid_lo, fluid_hi = pos[typ == FLUID].min(axis=0), pos[typ == FLUID].max(axis=0)
    floating = ET.parse(run_dir / "case.xml").getroot().find(".//floatings/floating")
    mass = float(floating.find("massbody").get("value"))
    extent = body.max(axis=0) - body.min(axis=0) + dp
    if args.shape == "box":
        area = extent[0] if dim == 2 else extent[0] * extent[1]
        draft_theory = mass / (rho0 * area)
        below_centre = extent[2] / 2
        half_width = extent[0] / 2
    else:
        radius = (3 * len(body) * dp ** 3 / (4 * math.pi)) ** (1 / 3)
        draft_theory = cap_depth(mass / rho0, radius)
        below_centre = radius
        half_width = radius

    t = s["time"]
    window = t >= t[-1] - args.window - 1e-9
    parts = []
    for part in sorted((run_dir / "parts").glob("part_*.h5")):
        with h5py.File(part, "r") as f:
            if float(f.attrs["time"]) >= t[-1] - args.window - 1e-9:
                parts.append(part)
    centre0 = (s["cx"][0], s["cy"][0])
    levels = [water_level(q, dp, dim, centre0, half_width, fluid_lo, fluid_hi) for q in parts]
    z_s = float(np.mean(levels))
    cz = float(np.mean(s["cz"][window]))
    draft = z_s - (cz - below_centre)
    error_dp = (draft - draft_theory) / dp
    heave_dp = (s["cz"][window].max() - s["cz"][window].min()) / 2 / dp
    tilt = max(abs(float(np.mean(s["roll"][window]))), abs(float(np.mean(s["pitch"][window]))))
    print(f"[{name}] {args.shape}, {dim}D, dp {dp:g}: mass {mass:.6g} kg, Archimedes draft "
          f"{draft_theory:.5f} m; over t {t[-1] - args.window:.3g}-{t[-1]:.3g} s: water level "
          f"{z_s:.5f} m, centre z {cz:.5f} m, draft {draft:.5f} m, error {error_dp:+.3f} dp "
          f"(limit {args.tol_dp:g}); heave amplitude {heave_dp:.2f} dp; mean tilt {tilt:.3f} deg")

    with open(out / f"{name}_draft.csv", "w") as f:
        f.write("time;cz;archimedes_cz\n")
        for ti, ci in zip(t, s["cz"]):
            f.write(f"{ti:.6g};{ci:.9g};{z_s - draft_theory + below_centre:.9g}\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot(t, s["cz"], label="body centre z (solver)")
        ax.axhline(z_s - draft_theory + below_centre, color="k", ls="--",
                   label="Archimedes (water level of the window)")
        ax.axvspan(t[-1] - args.window, t[-1], color="0.9")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("z (m)")
        ax.set_title(f"{name}: draft error {error_dp:+.3f} dp")
        ax.legend()
        fig.tight_layout()
        fig.savefig(out / f"{name}_draft.png", dpi=120)
    except ImportError:
        print("matplotlib missing: no plot")
    if abs(error_dp) > args.tol_dp:
        print(f"FAIL: draft error {error_dp:+.3f} dp beyond {args.tol_dp:g} dp")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
