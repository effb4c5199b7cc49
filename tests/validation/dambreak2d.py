#!/usr/bin/python3
"""2D dam break against Martin & Moyce (1952): surge front position Z = x/a against T = t sqrt(2g/a).

For each resolution given with --dp, writes a copy of cases/dambreak2d/dambreak2d_Def.xml with
that dp into WORK, runs gencase and the solver to t = 0.76 s (T = 3.37) with parts every 0.01 s
(or reuses a finished run made from the same XML by binaries no newer than it), measures the
front in every part, and compares it with the 15 points of the experiment:

    relative error e_i = (Z_sph(T_i) - Z_exp,i) / Z_exp,i,   RMS = sqrt(mean(e_i^2))

Z_sph(T_i) is interpolated linearly between parts (dT = 0.044 between parts).

Front definition: the largest x among fluid particles that have at least 2 other fluid particles
within 1.5 dp. In the lattice a particle in the bulk has 4 neighbours at dp and 4 at sqrt(2) dp,
and a particle on the tip of the surge keeps 2 to 4; a particle or a pair of particles detached
from the surge (spray) has at most 1, so it cannot set the front. x is the particle centre,
measured from the back wall (the boundary line at x = 0): the initial column gives Z = 1 exactly.
The raw maximum and the 99.9th percentile of x are written beside it for comparison. No floor band
is imposed: with the dynamic boundary the first fluid layer sits ~2.3 dp above the floor line, so
a test such as "within 2 dp of the floor" would miss the front particles; the CSV records the
height of the front particle to show that the front stays on the floor.

Writes into OUT: dambreak2d_dp<DP>.csv (T, Z_sph, ...: every part), dambreak2d_dp<DP>_points.csv
(the 15 experimental points with Z_sph and the error) and dambreak2d_front.png (every resolution
against the experiment). Exits 1 if an RMS exceeds --rms-max, or if the finest resolution's RMS
exceeds the coarsest's by more than --max-rms-increase; 2 on a failed run.

Runs with /usr/bin/python3 (Debian's python3-h5py, python3-numpy, python3-matplotlib).
"""

import argparse
import json
import math
import os
import shutil
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts/pylib"))
from runs import RunError, run_is_current, run_steps, write_case  # noqa: E402

SOURCE_DIR = Path(__file__).resolve().parents[2]
DEFAULT_CASE = SOURCE_DIR / "cases/dambreak2d/dambreak2d_Def.xml"
DEFAULT_REFERENCE = SOURCE_DIR / "cases/dambreak2d/reference/martin_moyce_1952_front.csv"
FLUID = 3
NEIGHBOUR_RADIUS = 1.5  # in dp
MIN_NEIGHBOURS = 2


def run_case(args, dp: float) -> Path:
    """Makes (or reuses) the run directory for dp; returns it."""
    work = Path(args.work)
    work.mkdir(parents=True, exist_ok=True)
    tag = f"dp{dp:g}"
    xml_path = work / f"dambreak2d_{tag}_Def.xml"
    xml_text = write_case(Path(args.case), dp, xml_path)
    run_dir = work / f"dambreak2d_{tag}"
    if not args.rerun and run_is_current(run_dir, xml_text, args.tmax, [args.gencase, args.solver]):
        print(f"[dp {dp:g}] reusing the finished run in {run_dir}")
        return run_dir
    shutil.rmtree(run_dir, ignore_errors=True)
    steps = [
        [args.gencase, "-q", str(xml_path), str(run_dir)],
        [args.solver, str(run_dir), "--tmax", repr(args.tmax), "--tout", repr(args.tout),
         "--threads", str(args.threads), "-q"],
    ]
    run_steps(steps, run_dir)
    shutil.copyfile(xml_path, run_dir / "source_Def.xml")
    return run_dir


def gravity_norm(run_dir: Path) -> float:
    g = ET.parse(run_dir / "case.xml").getroot().find(".//constantsdef/gravity")
    return math.sqrt(sum(float(g.get(c, 0.0)) ** 2 for c in "xyz"))


def front_of(xz: np.ndarray, dp: float):
    """(x_front, z of the front particle): the largest x with >= MIN_NEIGHBOURS within 1.5 dp."""
    order = np.argsort(xz[:, 0])[::-1]
    r2 = (NEIGHBOUR_RADIUS * dp) ** 2
    for i in order:
        d2 = np.sum((xz - xz[i]) ** 2, axis=1)
        if np.count_nonzero(d2 < r2) - 1 >= MIN_NEIGHBOURS:
            return xz[i, 0], xz[i, 1]
    raise RunError("no fluid particle has two neighbours: the fluid has broken up")


def measure(run_dir: Path):
    """Front history of a run: dict of arrays T, Z, Z_max, Z_p999, z_front (in a), and facts."""
    parts = sorted((run_dir / "parts").glob("part_*.h5"))
    if not parts:
        raise RunError(f"{run_dir}/parts holds no part files")
    with h5py.File(run_dir / "initial.h5", "r") as f:
        typ, pos = f["type"][:], f["pos"][:]
        n_fluid0 = int(np.count_nonzero(typ == FLUID))
        # Back wall: its inner boundary line (x = 0), the boundary particle closest to the fluid
        # on its left (walls may be several layers thick).
        bx = pos[typ != FLUID, 0]
        wall_x = bx[bx < pos[typ == FLUID, 0].min()].max()
        a = pos[typ == FLUID, 0].max() - wall_x      # column width
    g = gravity_norm(run_dir)
    scale = math.sqrt(2.0 * g / a)
    rows, lost = [], []
    for path in parts:
        with h5py.File(path, "r") as f:
            t, dp = float(f.attrs["time"]), float(f.attrs["dp"])
            typ, pos = f["type"][:], f["pos"][:]
        xz = pos[typ == FLUID][:, [0, 2]]
        if len(xz) != n_fluid0:
            lost.append((t, n_fluid0 - len(xz)))
        x_front, z_front = front_of(xz, dp)
        rows.append((t * scale, (x_front - wall_x) / a, (xz[:, 0].max() - wall_x) / a,
                     (np.percentile(xz[:, 0], 99.9) - wall_x) / a, z_front / a, t))
    arr = np.array(rows)
    keys = ["T", "Z", "Z_max", "Z_p999", "z_front", "t"]
    return {k: arr[:, i] for i, k in enumerate(keys)}, {"a": a, "g": g, "dp": dp, "lost": lost,
                                                         "fluid": n_fluid0}


def compare(history, ref):
    T_exp, Z_exp = ref[:, 0], ref[:, 1]
    if history["T"][-1] < T_exp[-1]:
        raise RunError(f"the run ends at T = {history['T'][-1]:.3f}, before the last point "
                       f"T = {T_exp[-1]}: raise --tmax")
    Z_sph = np.interp(T_exp, history["T"], history["Z"])
    err = (Z_sph - Z_exp) / Z_exp
    return Z_sph, err


def write_csvs(out: Path, dp: float, history, ref, Z_sph, err):
    tag = f"dp{dp:g}"
    cols = np.column_stack([history[k] for k in ("T", "Z", "Z_max", "Z_p999", "z_front", "t")])
    np.savetxt(out / f"dambreak2d_{tag}.csv", cols, delimiter=",", fmt="%.6f", comments="",
               header="T,Z_sph,Z_max,Z_p999,z_front_over_a,t_s")
    pts = np.column_stack([ref[:, 0], ref[:, 1], Z_sph, err])
    np.savetxt(out / f"dambreak2d_{tag}_points.csv", pts, delimiter=",", fmt="%.6f", comments="",
               header="T,Z_exp,Z_sph,rel_err")


def plot(out: Path, results, ref):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, axe) = plt.subplots(2, 1, figsize=(6.4, 6.4), sharex=True,
                                  gridspec_kw={"height_ratios": [2, 1]})
    ax.plot(ref[:, 0], ref[:, 1], "ko", mfc="none", label="Martin & Moyce 1952")
    for dp, (history, facts, Z_sph, err) in sorted(results.items(), reverse=True):
        label = f"SPH dp = {dp:g} m ({round(facts['a'] / dp)} per width), RMS {rms(err):.1%}"
        line, = ax.plot(history["T"], history["Z"], "-", label=label)
        axe.plot(ref[:, 0], 100 * err, "o-", color=line.get_color(), ms=4)
    ax.set_ylabel("Z = x / a")
    ax.set_title("2D dam break, n² = 2: surge front")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    axe.axhline(0, color="k", lw=0.8)
    axe.set_xlabel("T = t √(2g/a)")
    axe.set_ylabel("(Z_sph − Z_exp) / Z_exp  [%]")
    axe.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "dambreak2d_front.png", dpi=90)
    plt.close(fig)


def read_reference(path: Path) -> np.ndarray:
    """The T,Z columns of the experiment's CSV ('#' comment lines, then a header line)."""
    lines = [l for l in path.read_text().splitlines() if l.strip() and not l.startswith("#")]
    if lines[0].replace(" ", "") != "T,Z":
        raise RunError(f"{path}: expected the header 'T,Z', found '{lines[0]}'")
    return np.array([[float(v) for v in l.split(",")] for l in lines[1:]])


def rms(err):
    return float(np.sqrt(np.mean(err ** 2)))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--dp", type=float, nargs="+", default=[0.02],
                   help="particle spacings, coarsest first (m)")
    p.add_argument("--gencase", required=True)
    p.add_argument("--solver", required=True)
    p.add_argument("--work", required=True, help="folder for the case copies and run dirs")
    p.add_argument("--out", required=True, help="folder for the CSV files and the plot")
    p.add_argument("--case", default=str(DEFAULT_CASE))
    p.add_argument("--reference", default=str(DEFAULT_REFERENCE))
    p.add_argument("--tmax", type=float, default=0.76, help="simulated time, s (T = 3.37)")
    p.add_argument("--tout", type=float, default=0.01, help="time between parts, s")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--rms-max", type=float, default=0.15,
                   help="largest RMS relative error allowed at every dp")
    p.add_argument("--max-rms-increase", type=float, default=None,
                   help="largest allowed RMS(finest dp) - RMS(coarsest dp)")
    p.add_argument("--rerun", action="store_true", help="run even if a current run exists")
    args = p.parse_args()

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    failures, results = [], {}
    try:
        ref = read_reference(Path(args.reference))
        for dp in args.dp:
            run_dir = run_case(args, dp)
            history, facts = measure(run_dir)
            Z_sph, err = compare(history, ref)
            results[dp] = (history, facts, Z_sph, err)
            write_csvs(out, dp, history, ref, Z_sph, err)
            info = json.loads((run_dir / "run.json").read_text())
            print(f"[dp {dp:g}] {info['particles']} particles ({facts['fluid']} fluid), "
                  f"{info['steps']} steps, {info['wall_seconds']:.1f} s wall, "
                  f"{info['threads']} threads, excluded {info.get('excluded', {})}")
            if facts["lost"]:
                failures.append(f"dp {dp:g}: fluid particles missing from parts: {facts['lost'][:5]}")
            print(f"[dp {dp:g}]    T    Z_exp  Z_sph  error")
            for (T, Z), Zs, e in zip(ref, Z_sph, err):
                print(f"[dp {dp:g}] {T:5.2f}  {Z:5.2f}  {Zs:5.3f}  {e:+6.1%}")
            worst = int(np.argmax(np.abs(err)))
            zf = history["z_front"][history["T"] > 0.5]
            print(f"[dp {dp:g}] RMS relative error {rms(err):.2%}, max {err[worst]:+.2%} at "
                  f"T = {ref[worst, 0]} (threshold {args.rms_max:.0%}); "
                  f"front particle height (T > 0.5) {zf.min() * facts['a'] / dp:.1f}-"
                  f"{zf.max() * facts['a'] / dp:.1f} dp; "
                  f"Z_max - Z_sph up to {np.max(history['Z_max'] - history['Z']):.4f}")
            if rms(err) > args.rms_max:
                failures.append(f"dp {dp:g}: RMS {rms(err):.2%} > {args.rms_max:.2%}")
    except RunError as e:
        print(f"FAIL: {e}", file=sys.stderr)
        return 2
    plot(out, results, ref)
    if args.max_rms_increase is not None and len(args.dp) > 1:
        coarse, fine = rms(results[args.dp[0]][3]), rms(results[args.dp[-1]][3])
        print(f"RMS dp {args.dp[-1]:g} - RMS dp {args.dp[0]:g} = {fine - coarse:+.2%} "
              f"(allowed {args.max_rms_increase:+.2%})")
        if fine - coarse > args.max_rms_increase:
            failures.append(f"RMS grows with resolution by {fine - coarse:.2%}")
    print(f"wrote {out}/dambreak2d_front.png and the CSV files")
    for f in failures:
        print(f"FAIL: {f}", file=sys.stderr)
    if not failures:
        print("PASS")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
