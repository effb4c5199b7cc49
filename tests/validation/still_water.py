#!/usr/bin/python3
"""Still water (cases/still_water_2d, cases/still_water_3d): the water must stay at rest and keep
the hydrostatic pressure.

Runs gencase and the solver on the case to its TimeMax (2 s), or reuses a finished run made from
the same XML by binaries no newer than it, then checks on the fluid particles:

- speed at rest: max |v| in the last part below --speed-frac * sqrt(g H). A linear gravity wave
  of amplitude eta moves the water at (eta / H) sqrt(g H); 2 % is the motion of a wave one
  particle spacing high in the 2D case (dp / H = 0.01 / 0.5) and a third of one in the 3D case:
  anything faster is a disturbance the resolution can see.
- start-up: max |v| over all parts below g H / cs (5 % of sqrt(g H) with coefsound 20), the
  water-hammer speed delta_p / (rho0 cs) of the largest pressure jump in the initial state: the
  boundary particles start at rho0 (P = 0) beside fluid at up to rho0 g H. Faster is not a
  start-up transient but an instability.
- no fluid particle lost (the fluid count of every part is that of t = 0).
- drift: the largest displacement of a fluid particle from its initial position, in dp, and that
  of the fluid layer next to the side walls (printed, not checked).
- pressure: P = B ((rho / rho0)^gamma - 1), averaged over the fluid particles within 1.5 dp of
  probes on the tank's vertical centre line at depths 25, 50 and 75 % of H, in the last part,
  within --pressure-tol of the mean of rho0 g d_i over the same particles (d_i each one's own
  depth). The particles of a probe sit on lattice layers, not around the probe's centre: at
  25 % depth in the 3D case the 12 particles within 1.5 dp are four on each of three layers
  whose mean is dp / 4 above the centre, and rho0 g d at the centre would count that offset,
  6.7 % of the pressure there, as an error of the solver.

Depth d is measured from the free surface z_s = z_top + dp / 2, z_top being the centre of the top
fluid particle on the tank's centre line (in the last part, so that z_s follows the water level
if particles were lost; at t = 0 it is the top layer of the lattice): each particle carries the
volume dp^dim, so the water above a level z weighs rho0 g (z_s - z) per unit area, which is what
the pressure must carry at rest. (gencase
starts the density from depth z_top - z, as GenCase does; the difference, rho0 g dp / 2, is 4 %
of the pressure at 25 % depth in the 2D case and 13 % in the 3D one, so the choice matters and is
printed.) H = z_s - (z_bottom - dp / 2) is the depth of water in the tank.

Writes OUT/<name>_pressure.png (pressure against depth: every fluid particle, the probes and
rho0 g d) and OUT/<name>_probes.csv. Exits 1 if a check fails, 2 if the run fails.

Runs with /usr/bin/python3 (Debian's python3-h5py, python3-numpy, python3-matplotlib).
"""

import argparse
import json
import math
import shutil
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts/pylib"))
from runs import RunError, run_is_current, run_steps  # noqa: E402

FLUID = 3
PROBE_FRACTIONS = (0.25, 0.50, 0.75)
PROBE_RADIUS = 1.5  # in dp


def time_max(case: Path) -> float:
    for p in ET.parse(case).getroot().iter("parameter"):
        if p.get("key") == "TimeMax":
            return float(p.get("value"))
    raise RunError(f"{case}: no <parameter key=\"TimeMax\">")


def run_case(args, name: str, tmax: float) -> Path:
    case = Path(args.case)
    run_dir = Path(args.work) / name
    xml_text = case.read_bytes()
    if not args.rerun and run_is_current(run_dir, xml_text, tmax, [args.gencase, args.solver]):
        print(f"[{name}] reusing the finished run in {run_dir}")
        return run_dir
    shutil.rmtree(run_dir, ignore_errors=True)
    run_dir.parent.mkdir(parents=True, exist_ok=True)
    solver = [args.solver, str(run_dir), "--threads", str(args.threads), "-q"]
    if args.tmax is not None:
        solver += ["--tmax", repr(args.tmax)]
    run_steps(([args.gencase, "-q", str(case), str(run_dir)], solver), run_dir)
    (run_dir / "source_Def.xml").write_bytes(xml_text)
    return run_dir


def gravity_norm(run_dir: Path) -> float:
    g = ET.parse(run_dir / "case.xml").getroot().find(".//constantsdef/gravity")
    return math.sqrt(sum(float(g.get(c, 0.0)) ** 2 for c in "xyz"))


def read_part(path: Path):
    with h5py.File(path, "r") as f:
        attrs = {k: f.attrs[k] for k in ("time", "dim", "dp", "rho0", "b", "gamma")}
        typ = f["type"][:]
        fluid = typ == FLUID
        return attrs, f["pos"][:][fluid], f["vel"][:][fluid].astype(float), \
            f["rho"][:][fluid].astype(float)


def pressure(attrs, rho):
    return attrs["b"] * ((rho / attrs["rho0"]) ** attrs["gamma"] - 1.0)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--case", required=True, help="still water case XML")
    p.add_argument("--gencase", required=True)
    p.add_argument("--solver", required=True)
    p.add_argument("--work", required=True, help="folder for the run dir")
    p.add_argument("--out", required=True, help="folder for the plot and the CSV")
    p.add_argument("--tmax", type=float, default=None, help="simulated time (default: TimeMax)")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--speed-frac", type=float, default=0.02,
                   help="largest fluid speed allowed, as a fraction of sqrt(g H)")
    p.add_argument("--pressure-tol", type=float, default=0.03,
                   help="largest relative pressure error allowed at the probes")
    p.add_argument("--rerun", action="store_true", help="run even if a current run exists")
    args = p.parse_args()

    name = Path(args.case).name.removesuffix(".xml").removesuffix("_Def")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    failures = []
    try:
        tmax = args.tmax if args.tmax is not None else time_max(Path(args.case))
        run_dir = run_case(args, name, tmax)
        parts = sorted((run_dir / "parts").glob("part_*.h5"))
        if not parts:
            raise RunError(f"{run_dir}/parts holds no part files")
    except RunError as e:
        print(f"FAIL: {e}", file=sys.stderr)
        return 2
    info = json.loads((run_dir / "run.json").read_text())
    g = gravity_norm(run_dir)

    attrs0, pos0, _, _ = read_part(run_dir / "initial.h5")
    dp, dim = float(attrs0["dp"]), int(attrs0["dim"])
    z_top, z_bottom = pos0[:, 2].max(), pos0[:, 2].min()
    z_surface = z_top + dp / 2
    depth_h = z_surface - (z_bottom - dp / 2)
    centre = 0.5 * (pos0.min(axis=0) + pos0.max(axis=0))
    speed_scale = math.sqrt(g * depth_h)

    print(f"[{name}] {dim}D, dp {dp:g} m, {info['particles']} particles ({len(pos0)} fluid), "
          f"{info['steps']} steps to t = {info['sim_time']:.3f} s, {info['wall_seconds']:.1f} s "
          f"wall, {info['threads']} threads, excluded {info.get('excluded', {})}")
    print(f"[{name}] H = {depth_h:.4f} m (surface z_s = {z_surface:.4f} m), "
          f"sqrt(g H) = {speed_scale:.3f} m/s")

    # Speed over every part.
    history, lost = [], []
    for path in parts:
        attrs, pos, vel, rho = read_part(path)
        if len(pos) != len(pos0):
            lost.append((float(attrs["time"]), len(pos0) - len(pos)))
        speed = np.linalg.norm(vel, axis=1)
        pos_last = pos
        history.append((float(attrs["time"]), speed.max(), float(np.mean(pos[:, 2] - pos0[:, 2]))
                        if len(pos) == len(pos0) else float("nan")))
    times, vmax, dz_mean = (np.array(c) for c in zip(*history))
    limit = args.speed_frac * speed_scale
    cs = float(h5py.File(run_dir / "initial.h5", "r").attrs["cs"])
    startup_limit = max(limit, g * depth_h / cs)
    i_peak = int(np.argmax(vmax))
    print(f"[{name}] max fluid speed in the last part (t = {times[-1]:.2f} s): {vmax[-1]:.4f} m/s "
          f"= {vmax[-1] / speed_scale:.2%} sqrt(gH) (limit {args.speed_frac:.0%} = {limit:.4f} m/s)")
    print(f"[{name}] max fluid speed over all parts: {vmax[i_peak]:.4f} m/s = "
          f"{vmax[i_peak] / speed_scale:.2%} sqrt(gH) at t = {times[i_peak]:.2f} s (limit g H / cs "
          f"= {startup_limit:.4f} m/s = {startup_limit / speed_scale:.1%}); speeds above "
          f"{args.speed_frac:.0%} from t = {times[vmax > limit].min() if np.any(vmax > limit) else 0:.2f} "
          f"to {times[vmax > limit].max() if np.any(vmax > limit) else 0:.2f} s")
    if lost:
        failures.append(f"fluid particles lost: {lost[0][1]} at t = {lost[0][0]:.2f} s, "
                        f"{lost[-1][1]} ({lost[-1][1] / len(pos0):.1%}) at t = {lost[-1][0]:.2f} s "
                        f"(see {run_dir}/run.log and parts/excluded.h5)")
        print(f"[{name}] {failures[-1]}")
    else:
        print(f"[{name}] mean vertical displacement of the fluid at the end: "
              f"{dz_mean[-1] * 1000:+.2f} mm ({dz_mean[-1] / dp:+.2f} dp)")
    drift = np.linalg.norm(pos_last - pos0, axis=1) / dp if len(pos_last) == len(pos0) else None
    if drift is not None:
        lo, hi = pos0.min(axis=0), pos0.max(axis=0)
        axes = [0] if dim == 2 else [0, 1]
        wall = np.zeros(len(pos0), bool)
        for k in axes:
            wall |= (pos0[:, k] < lo[k] + dp / 2) | (pos0[:, k] > hi[k] - dp / 2)
        dz_wall = (pos_last[wall, 2] - pos0[wall, 2]) / dp
        print(f"[{name}] drift at the end: largest displacement {drift.max():.2f} dp; fluid layer "
              f"next to the side walls ({wall.sum()} particles): mean vertical displacement "
              f"{dz_wall.mean():+.2f} dp, largest {dz_wall.max():+.2f} dp; interior (not that layer) "
              f"largest {drift[~wall].max():.2f} dp")
    if vmax[-1] > limit:
        failures.append(f"speed at the end {vmax[-1]:.4f} m/s > {limit:.4f} m/s")
    if vmax[i_peak] > startup_limit:
        failures.append(f"speed at t = {times[i_peak]:.2f} s {vmax[i_peak]:.4f} m/s > "
                        f"{startup_limit:.4f} m/s")

    # Pressure at the probes, last part.
    attrs, pos, vel, rho = read_part(parts[-1])
    p_all = pressure(attrs, rho)
    rho0 = float(attrs["rho0"])
    # The free surface above the probes now: the top particle near the centre line + dp / 2
    # (the same rule as at t = 0; it follows the water level if particles were lost).
    horizontal = [0] if dim == 2 else [0, 1]
    on_line = np.linalg.norm(pos[:, horizontal] - centre[horizontal], axis=1) < 2 * dp
    z_top_now = pos[on_line, 2].max() if np.any(on_line) else z_top
    z_surface_now = z_top_now + dp / 2
    depth_now = z_surface_now - (z_bottom - dp / 2)
    rows = []
    print(f"[{name}] free surface on the centre line at the end: z_s = {z_surface_now:.4f} m "
          f"({(z_surface_now - z_surface) / dp:+.2f} dp from t = 0)")
    print(f"[{name}] pressure at t = {float(attrs['time']):.2f} s (mean over particles within "
          f"{PROBE_RADIUS} dp):")
    print(f"[{name}]   depth/H  depth m   sample m  n   P_sph Pa   rho0 g d Pa  error   "
          f"error vs z_top - z")
    for frac in PROBE_FRACTIONS:
        probe = centre.copy()
        probe[2] = z_surface_now - frac * depth_now
        near = np.linalg.norm(pos - probe, axis=1) < PROBE_RADIUS * dp
        if not np.any(near):
            failures.append(f"no fluid particle within {PROBE_RADIUS} dp of the probe at {probe}")
            continue
        p_sph = float(p_all[near].mean())
        depth = z_surface_now - probe[2]
        z_mean = float(pos[near, 2].mean())  # the depth the sample is at
        p_ref = rho0 * g * (z_surface_now - z_mean)
        p_ref_top = rho0 * g * (z_top_now - z_mean)
        err = (p_sph - p_ref) / p_ref
        rows.append((frac, z_surface_now - z_mean, int(near.sum()), p_sph, p_ref, err, depth))
        print(f"[{name}]   {frac:5.2f}  {depth:8.4f}  {z_surface_now - z_mean:8.4f}  {int(near.sum()):3d}  "
              f"{p_sph:9.1f}  {p_ref:11.1f}  {err:+6.2%}   {(p_sph - p_ref_top) / p_ref_top:+6.2%}")
        if abs(err) > args.pressure_tol:
            failures.append(f"pressure at depth {z_surface_now - z_mean:.4f} m (the probe at "
                            f"{depth:.3f} m): {p_sph:.1f} Pa, {err:+.2%} from rho0 g d = {p_ref:.1f} Pa")
    np.savetxt(out / f"{name}_probes.csv", np.array(rows), delimiter=",", fmt="%.6g",
               comments="", header="depth_over_H,depth_m,particles,P_sph_Pa,P_hydrostatic_Pa,rel_err,probe_depth_m")

    plot(out / f"{name}_pressure.png", name, z_surface_now - pos[:, 2], p_all, rows, rho0 * g,
         depth_now, times, vmax, limit, startup_limit)
    print(f"wrote {out}/{name}_pressure.png and {out}/{name}_probes.csv")
    for f in failures:
        print(f"FAIL: {f}", file=sys.stderr)
    if not failures:
        print("PASS")
    return 1 if failures else 0


def plot(path, name, depth, p_all, rows, rho0_g, depth_h, times, vmax, limit, startup_limit):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, axv) = plt.subplots(1, 2, figsize=(8.4, 4.2), gridspec_kw={"width_ratios": [3, 2]})
    ax.plot(p_all / 1000, depth, ".", ms=1, color="0.6", label="fluid particles")
    d = np.array([0.0, depth_h])
    ax.plot(rho0_g * d / 1000, d, "k-", lw=1, label="ρ0 g d")
    if rows:
        r = np.array(rows)
        ax.plot(r[:, 3] / 1000, r[:, 1], "ro", label="probes (mean within 1.5 dp)")
    ax.invert_yaxis()
    ax.set_xlabel("pressure [kPa]")
    ax.set_ylabel("depth below the free surface [m]")
    ax.set_title(f"{name}: pressure at t = {times[-1]:.1f} s", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    axv.semilogy(times[1:], vmax[1:], "-", label="max over fluid particles")
    axv.axhline(limit, color="r", lw=0.8, ls="--", label="limit at the end (at rest)")
    axv.axhline(startup_limit, color="m", lw=0.8, ls=":", label="start-up limit g H / cs")
    axv.set_xlabel("t [s]")
    axv.set_ylabel("max fluid speed [m/s]")
    axv.grid(alpha=0.3, which="both")
    axv.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
