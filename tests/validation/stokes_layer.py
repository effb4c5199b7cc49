#!/usr/bin/python3
"""Stokes's first problem on a layer: mDBC's slip modes against the exact velocity profile.

Runs cases/stokes_layer2d (water 0.05 m deep at rest on a bed that starts to slide at U; no
gravity) at each --dp with each SlipMode of --modes, and compares the x velocity of the water
far from the layer's ends with the exact solution of the diffusion equation

    u(z, t) = U [1 - sum_n 4 / ((2n+1) pi) sin(k_n z) exp(-nu k_n^2 t)],  k_n = (2n+1) pi / (2 H),

z from the bed's surface, u(0) = U on the bed and du/dz = 0 at the free surface z = H. The bed's
surface is dp/2 above its top layer, the free surface dp/2 above the water's top layer (the
volume each particle holds); U comes from the case's <mvrect>, nu from its Visco (laminar).

At each part, the fluid particles within H of the layer's centre (x mean of the water; the
layer is carried 0.03 m in 1.5 s) are binned by lattice layer; the error of a part is the RMS
over the layers of (u_sph - u) / U, u at the layer's mean height. A run's figure is that RMS at
its last part (t = 1.5 s = 0.6 H^2 / nu, where the profile is smooth over the whole depth); the
largest over the parts is printed too. It comes in the first parts: the bed starts at once, so
the exact profile has a jump at the wall at t = 0 and a boundary layer sqrt(nu t) thinner than
2h until t = 0.05 s (dp 0.0025) or 0.2 s (dp 0.005), which no fixed resolution resolves.

Checks:
  - SlipMode 2 (no-slip): at each dp the figure is at most --c-h2 (h/H)^2, the size of the
    error of the SPH viscous term and of the mirrored boundary velocity, both second order in
    h on a lattice (h = coefh sqrt(2) dp in 2D); with two or more dp the finer run's figure is
    smaller.
  - SlipMode 3 (free slip), when run: the bed exerts no shear, so the water stays at rest: the
    largest fluid speed over the run is below --free-slip-frac U.
  - SlipMode 1 (the boundary particles move with the bed): reported, not checked.

Writes into OUT: stokes_layer.csv (dp, mode, t, RMS, max), stokes_layer_profiles.csv (the
profiles at the last part) and stokes_layer.png. Exits 1 if a check fails, 2 on a failed run.

Runs with /usr/bin/python3 (Debian's python3-h5py, python3-numpy, python3-matplotlib).
"""

import argparse
import math
import shutil
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts/pylib"))
from runs import RunError, run_is_current, run_steps, set_parameter, write_case  # noqa: E402

SOURCE_DIR = Path(__file__).resolve().parents[2]
DEFAULT_CASE = SOURCE_DIR / "cases/stokes_layer2d/stokes_layer2d_Def.xml"
FLUID = 3
TERMS = 400


def exact(z, t, u_bed, nu, depth):
    """The exact profile at heights z (array) and time t."""
    s = np.zeros_like(z)
    for n in range(TERMS):
        k = (2 * n + 1) * math.pi / (2 * depth)
        s += 4.0 / ((2 * n + 1) * math.pi) * np.sin(k * z) * math.exp(-nu * k * k * t)
    return u_bed * (1.0 - s)


def run_case(args, dp: float, mode: int) -> Path:
    name = f"stokes_layer_dp{dp:g}_slip{mode}"
    run_dir = Path(args.work) / name
    xml_path = Path(args.work) / f"{name}_Def.xml"
    Path(args.work).mkdir(parents=True, exist_ok=True)
    write_case(Path(args.case), dp, xml_path)
    xml_text = set_parameter(xml_path.read_text(), "SlipMode", mode).encode()
    xml_path.write_bytes(xml_text)
    if not args.rerun and run_is_current(run_dir, xml_text, 0.0, [args.gencase, args.solver]):
        print(f"[{name}] reusing the finished run in {run_dir}")
        return run_dir
    shutil.rmtree(run_dir, ignore_errors=True)
    run_steps(([args.gencase, "-q", str(xml_path), str(run_dir)],
               [args.solver, str(run_dir), "--threads", str(args.threads), "-q"]), run_dir)
    (run_dir / "source_Def.xml").write_bytes(xml_text)
    return run_dir


def case_figures(run_dir: Path):
    """U (the bed's x velocity), nu and h from the run's resolved case.xml."""
    root = ET.parse(run_dir / "case.xml").getroot()
    vel = root.find(".//motion//mvrect/vel")
    if vel is None:
        raise RunError(f"{run_dir}/case.xml: no <mvrect><vel> for the bed")
    params = {p.get("key"): p.get("value") for p in root.iter("parameter")}
    if params.get("ViscoTreatment") != "2":
        raise RunError(f"{run_dir}: the exact solution is for laminar viscosity (ViscoTreatment 2)")
    return float(vel.get("x")), float(params["Visco"])


def measure(run_dir: Path, dp: float):
    """Per part: (t, RMS / U, max / U, largest fluid speed / U); and the last part's profile."""
    u_bed, nu = case_figures(run_dir)
    with h5py.File(run_dir / "initial.h5", "r") as f:
        typ, pos = f["type"][:], f["pos"][:]
    fluid = typ == FLUID
    centre = pos[fluid, 0].mean()
    near = np.abs(pos[:, 0] - centre) < 0.05
    bed = pos[~fluid & near, 2].max() + 0.5 * dp
    depth = pos[fluid & near, 2].max() + 0.5 * dp - bed
    parts = sorted((run_dir / "parts").glob("part_*.h5"))
    if not parts:
        raise RunError(f"{run_dir}/parts: no part files")
    rows, profile, h = [], [], None
    for path in parts:
        with h5py.File(path, "r") as f:
            t = float(f.attrs["time"])
            h = float(f.attrs["h"])
            typ, pos, vel = f["type"][:], f["pos"][:], f["vel"][:]
        fl = typ == FLUID
        speed = float(np.abs(vel[fl]).max()) / u_bed
        if t <= 0:
            continue
        core = fl & (np.abs(pos[:, 0] - pos[fl, 0].mean()) < depth)
        layer = np.round(pos[core, 2] / dp)
        z, u = [], []
        for k in np.unique(layer):
            s = layer == k
            if s.sum() < 5:
                continue
            z.append(pos[core][s, 2].mean() - bed)
            u.append(vel[core][s, 0].mean())
        z, u = np.array(z), np.array(u)
        ue = exact(z, t, u_bed, nu, depth)
        err = (u - ue) / u_bed
        rows.append((t, float(np.sqrt(np.mean(err ** 2))), float(np.abs(err).max()), speed))
        profile = list(zip(z / depth, u / u_bed, ue / u_bed))
    return rows, profile, h, depth


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--case", default=str(DEFAULT_CASE))
    p.add_argument("--dp", type=float, nargs="+", default=[0.005, 0.0025])
    p.add_argument("--modes", type=int, nargs="+", default=[2, 1, 3], help="SlipModes to run")
    p.add_argument("--c-h2", type=float, default=1.0,
                   help="no-slip limit on the RMS error at the last part: this times (h/H)^2, of U")
    p.add_argument("--free-slip-frac", type=float, default=1e-3,
                   help="free slip: largest fluid speed allowed over the run, of U")
    p.add_argument("--gencase", required=True)
    p.add_argument("--solver", required=True)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--work", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--rerun", action="store_true", help="run again even where a finished run exists")
    args = p.parse_args()

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    failures, results = [], {}
    try:
        for dp in args.dp:
            for mode in args.modes:
                rows, profile, h, depth = measure(run_case(args, dp, mode), dp)
                results[(dp, mode)] = (rows, profile, h, depth)
    except RunError as e:
        print(f"stokes_layer: {e}", file=sys.stderr)
        return 2

    with open(out / "stokes_layer.csv", "w") as f:
        f.write("dp_m,slip_mode,t_s,rms_of_U,max_of_U,fluid_speed_max_of_U\n")
        for (dp, mode), (rows, _, _, _) in results.items():
            for t, rms, mx, sp in rows:
                f.write(f"{dp:g},{mode},{t:.4f},{rms:.6f},{mx:.6f},{sp:.6f}\n")
    with open(out / "stokes_layer_profiles.csv", "w") as f:
        f.write("dp_m,slip_mode,z_of_H,u_sph_of_U,u_exact_of_U\n")
        for (dp, mode), (_, profile, _, _) in results.items():
            for z, u, ue in profile:
                f.write(f"{dp:g},{mode},{z:.5f},{u:.6f},{ue:.6f}\n")

    end_no_slip = {}
    for (dp, mode), (rows, _, h, depth) in sorted(results.items()):
        worst = max(rows, key=lambda r: r[1])
        late = rows[-1]
        line = (f"dp {dp:g} SlipMode {mode}: RMS {100 * late[1]:.2f} % of U at t = {late[0]:.2f} s "
                f"(max {100 * late[2]:.2f} %); largest RMS over the run {100 * worst[1]:.2f} % at t = "
                f"{worst[0]:.2f} s; fluid speed at most {max(r[3] for r in rows):.4f} U")
        if mode == 2:
            limit = args.c_h2 * (h / depth) ** 2
            line += f"; limit {100 * limit:.2f} % = {args.c_h2:g} (h/H)^2, h/H = {h / depth:.4f}"
            end_no_slip[dp] = late[1]
            if late[1] > limit:
                failures.append(f"no-slip at dp {dp:g}: RMS {100 * late[1]:.2f} % > {100 * limit:.2f} %")
        if mode == 3:
            speed = max(r[3] for r in rows)
            if speed > args.free_slip_frac:
                failures.append(f"free slip at dp {dp:g}: the water moved at {speed:.2e} U > {args.free_slip_frac:g} U")
        print(line)
    dps = sorted(end_no_slip, reverse=True)
    for coarse, fine in zip(dps, dps[1:]):
        ratio = end_no_slip[coarse] / end_no_slip[fine]
        print(f"no-slip: dp {coarse:g} -> {fine:g}: RMS down by {ratio:.2f} (order {math.log2(ratio) / math.log2(coarse / fine):.2f})")
        if not end_no_slip[fine] < end_no_slip[coarse]:
            failures.append(f"no-slip: the error does not shrink from dp {coarse:g} to {fine:g}")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        for (dp, mode), (rows, profile, _, _) in sorted(results.items()):
            t = [r[0] for r in rows]
            ax[0].plot(t, [100 * r[1] for r in rows], label=f"dp {dp:g}, SlipMode {mode}")
            if profile:
                z = [q[0] for q in profile]
                ax[1].plot([q[1] for q in profile], z, "o", ms=3, label=f"dp {dp:g}, SlipMode {mode}")
        if results:
            _, profile, _, _ = next(iter(results.values()))
            ax[1].plot([q[2] for q in profile], [q[0] for q in profile], "k-", label="exact")
        ax[0].set_yscale("log")
        ax[0].set_xlabel("t (s)")
        ax[0].set_ylabel("RMS of (u_sph - u) / U (%)")
        ax[1].set_xlabel("u / U at the last part")
        ax[1].set_ylabel("z / H")
        for a in ax:
            a.legend(fontsize=7)
            a.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(out / "stokes_layer.png", dpi=110)
    except ImportError:
        print("stokes_layer: matplotlib missing, no plot")

    for f in failures:
        print(f"FAIL: {f}")
    print("stokes_layer: " + ("FAILED" if failures else "passed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
