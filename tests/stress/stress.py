#!/usr/bin/python3
"""Stress suite (docs/STABILITY.md): the solver far from the validated cases, each check a figure.

    stress.py COMMAND --gencase G --solver S --work DIR [--threads 1] [--out DIR] [options]

Commands (the case XMLs are in tests/stress/cases/; each run is made afresh in WORK):

- still-water: the 2D tank at dp 0.02 to --tmax: max fluid speed / sqrt(g H) (start-up over the
  whole run, at rest in its second half), pressure at a probe at mid-depth against rho0 g d (mean
  and noise), mean fluid density drift. Writes OUT/still_water.csv and .png.
- cfl-sweep: the small dam break at each --cfl for Symplectic (2), and for Verlet (1) as the case
  has it (VerletSteps 40, Fourtakas density diffusion: the setting the solver warns of), with
  VerletSteps 10 and without density diffusion: a run is unstable when the solver failed,
  excluded a particle, raised dt to DtMin, left a non-finite value or a speed above the garbage
  bound. Checks the first unstable CFL of each setting is at least --margin times the default
  0.2 (--verlet-margin for the warned one), and that run.log warns of that one and only it.
- failure: a violent impact (tall column, short tank) must finish clean or say what happened;
  the dam break with --speedsound (far too low) must report its exclusions with their reason
  and, with PartsOutMax, stop with exit code 5 and its log line.
- lattice: the tank with positions perturbed by up to --perturb dp (fixed seed), and the same
  tank at dp/2 and 4 dp: no exclusions, speed below the start-up bound g H / cs.
- closed-box: a box closed on all sides, gravity 0, a zero-mean vortex as initial velocity:
  fluid count and mass constant, fluid+boundary momentum near zero against the initial momentum
  scale sum m |v|.

Exits 0 when every check passes, 1 when one fails, 2 when a run fails unexpectedly.
Runs with /usr/bin/python3 (Debian's python3-h5py, python3-numpy, python3-matplotlib).
"""

import argparse
import json
import math
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import numpy as np

CASES = Path(__file__).resolve().parent / "cases"
FLUID = 3
G = 9.81


class RunError(Exception):
    pass


class Checks:
    """Collects named figures and their verdicts; prints one line each."""

    def __init__(self):
        self.failed = []
        self.figures = {}

    def check(self, name, value, ok, text):
        self.figures[name] = value
        print(f"{'PASS' if ok else 'FAIL'} {name}: {text}")
        if not ok:
            self.failed.append(name)

    def note(self, name, value, text):
        self.figures[name] = value
        print(f"     {name}: {text}")


# ---- runs

def write_case(base: str, path: Path, dp=None, params=None, consts=None):
    """A copy of tests/stress/cases/BASE_Def.xml with dp, parameters and constants changed."""
    tree = ET.parse(CASES / f"{base}_Def.xml")
    root = tree.getroot()
    if dp is not None:
        root.find("casedef/geometry/definition").set("dp", repr(dp))
    plist = root.find("execution/parameters")
    for key, value in (params or {}).items():
        for p in plist.iter("parameter"):
            if p.get("key") == key:
                p.set("value", str(value))
                break
        else:
            e = ET.Element("parameter", key=key, value=str(value))
            plist.insert(0, e)
    cdef = root.find("casedef/constantsdef")
    for name, attrs in (consts or {}).items():
        e = cdef.find(name)
        if e is None:
            e = ET.SubElement(cdef, name)
        for k, v in attrs.items():
            e.set(k, str(v))
    tree.write(path, encoding="UTF-8", xml_declaration=True)


def run_case(args, name, base, edit=None, expect_rc=(0,), solver_args=(), **changes):
    """gencase + (optional edit of initial.h5) + solver, in WORK/name. Returns the run."""
    rundir = Path(args.work) / name
    if rundir.exists():
        shutil.rmtree(rundir)
    rundir.parent.mkdir(parents=True, exist_ok=True)
    xml = Path(args.work) / f"{name}_Def.xml"
    write_case(base, xml, **changes)
    g = subprocess.run([args.gencase, str(xml), str(rundir), "-q"], capture_output=True, text=True)
    if g.returncode != 0:
        raise RunError(f"gencase {xml} failed ({g.returncode}): {g.stdout}{g.stderr}")
    if edit is not None:
        edit_positions(rundir / "initial.h5", edit)
    s = subprocess.run([args.solver, str(rundir), "--threads", str(args.threads), "-q", *solver_args],
                       capture_output=True, text=True)
    if s.returncode not in expect_rc:
        raise RunError(f"solver {rundir} exited {s.returncode}, expected {expect_rc}: {s.stdout}{s.stderr}")
    info = json.loads((rundir / "run.json").read_text()) if (rundir / "run.json").exists() else {}
    log = (rundir / "run.log").read_text() if (rundir / "run.log").exists() else ""
    return {"dir": rundir, "rc": s.returncode, "info": info, "log": log}


def parts(rundir: Path):
    """(time, dict of arrays and attributes) for each part, in order."""
    for f in sorted((rundir / "parts").glob("part_*.h5")):
        with h5py.File(f, "r") as h:
            d = {k: h[k][:] for k in ("id", "type", "pos", "vel", "rho")}
            d.update({k: h.attrs[k] for k in h.attrs})
            yield float(h.attrs["time"]), d


def scalar(x):
    return float(np.asarray(x).reshape(-1)[0])


def excluded_rows(rundir: Path) -> int:
    f = rundir / "parts" / "excluded.h5"
    if not f.exists():
        return 0
    with h5py.File(f, "r") as h:
        return int(h["id"].shape[0]) if "id" in h else 0


def edit_positions(path: Path, fn):
    with h5py.File(path, "r+") as h:
        pos, vel, typ = h["pos"][:], h["vel"][:], h["type"][:]
        fn(pos, vel, typ, scalar(h.attrs["dp"]))
        h["pos"][...] = pos
        h["vel"][...] = vel


# ---- still water

def still_water_series(rundir: Path, probe_frac=0.5):
    """Per part: time, max fluid speed, probe pressure at probe_frac of the depth, its particle
    scatter, mean fluid density, fluid count."""
    rows = []
    for t, d in parts(rundir):
        dp = scalar(d["dp"])
        f = d["type"] == FLUID
        pos, vel, rho = d["pos"][f], d["vel"][f].astype(float), d["rho"][f].astype(float)
        rho0 = scalar(d["mass_fluid"]) / dp ** 2
        B, gamma = scalar(d["b"]), scalar(d["gamma"])
        if t == 0:
            z_s = pos[:, 2].max() + dp / 2  # free surface: half a spacing above the top layer
            z_b = pos[:, 2].min() - dp / 2
            x_c = 0.5 * (pos[:, 0].min() + pos[:, 0].max())
            z_p = z_s - probe_frac * (z_s - z_b)
            geo = (z_s, z_b, x_c, z_p, rho0)
        z_s, z_b, x_c, z_p, rho0 = geo
        near = np.hypot(pos[:, 0] - x_c, pos[:, 2] - z_p) < 1.5 * dp
        p = B * ((rho[near] / rho0) ** gamma - 1)
        # scatter about the hydrostatic law (the probe spans +-1.5 dp of depth, +-1.5 dp of head)
        p_dev = p - rho0 * G * (z_s - pos[near, 2])
        rows.append((t, float(np.linalg.norm(vel, axis=1).max()), float(p.mean()), float(p_dev.std()),
                     float(rho.mean()), int(f.sum()), bool(np.isfinite(vel).all() and np.isfinite(rho).all())))
    return np.array(rows, dtype=float), geo


def cmd_still_water(args, ck: Checks):
    tout = min(0.1, args.tmax / 20)
    run = run_case(args, "still_water", "still_water", params={"TimeMax": args.tmax, "TimeOut": tout})
    s, (z_s, z_b, x_c, z_p, rho0) = still_water_series(run["dir"])
    H = z_s - z_b
    c0 = math.sqrt(G * H)
    cs = float(run["info"].get("cs", 0)) or scalar(next(parts(run["dir"]))[1]["cs"])
    t, vmax, pmean, pstd, rhom, nfl = s[:, 0], s[:, 1], s[:, 2], s[:, 3], s[:, 4], s[:, 5]
    late = t >= t[-1] / 2
    p_ref = rho0 * G * (z_s - z_p)
    ck.check("excluded", sum(run["info"]["excluded"].values()), sum(run["info"]["excluded"].values()) == 0
             and nfl.min() == nfl[0], f"{sum(run['info']['excluded'].values())} excluded, fluid {int(nfl[0])} -> {int(nfl[-1])}")
    ck.check("speed_startup", vmax.max() / c0, vmax.max() < G * H / cs,
             f"max speed over the run {vmax.max():.4f} m/s = {100 * vmax.max() / c0:.2f} % of sqrt(gH) "
             f"(at t {t[vmax.argmax()]:.2f} s; limit g H / cs = {100 * G * H / cs / c0:.2f} %)")
    ck.check("speed_rest", vmax[late].max() / c0, vmax[late].max() < args.speed_frac * c0,
             f"max speed for t >= {t[-1] / 2:.1f} s {vmax[late].max():.4f} m/s = "
             f"{100 * vmax[late].max() / c0:.2f} % of sqrt(gH) (limit {100 * args.speed_frac:.1f} %)")
    err = (pmean[late].mean() - p_ref) / p_ref
    ck.check("pressure_mean", err, abs(err) < args.pressure_tol,
             f"probe at depth {z_s - z_p:.3f} m: mean P {pmean[late].mean():.1f} Pa vs rho0 g d {p_ref:.1f} Pa "
             f"({100 * err:+.2f} %, limit {100 * args.pressure_tol:.0f} %)")
    # Noise: the probe's mean over time (acoustic ringing) and the scatter of its particles about
    # rho0 g d (particle-scale noise), both against a quarter of one particle spacing of head,
    # rho0 g dp / 4: below it the pressure resolves the hydrostatic gradient at the particle scale.
    dp0 = scalar(next(parts(run["dir"]))[1]["dp"])
    noise_lim = args.noise_head_dp * dp0 / (z_s - z_p)
    noise_t = pmean[late].std() / p_ref
    noise_x = pstd[late].mean() / p_ref
    ck.check("pressure_noise", max(noise_t, noise_x), max(noise_t, noise_x) < noise_lim,
             f"probe pressure std over time {pmean[late].std():.1f} Pa = {100 * noise_t:.2f} %, scatter of its "
             f"particles about rho0 g d {pstd[late].mean():.1f} Pa = {100 * noise_x:.2f} % of rho0 g d "
             f"(limit {args.noise_head_dp} dp of head = {100 * noise_lim:.1f} %)")
    drift = (rhom - rhom[0]) / rho0
    # A mean density change delta means a volume change -delta, the level moving by -delta H:
    # allowed, a tenth of a particle spacing.
    lim = args.level_dp * dp0 / H
    ck.check("density_drift", float(np.abs(drift).max()), np.abs(drift).max() < lim,
             f"mean fluid density change at most {100 * np.abs(drift).max():.3f} % (end {100 * drift[-1]:+.3f} %; "
             f"limit {100 * lim:.2f} % = a level change of {args.level_dp} dp)")
    ck.note("steps", run["info"]["steps"], f"{run['info']['steps']} steps, {run['info']['wall_seconds']:.1f} s wall")
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        np.savetxt(out / "still_water.csv", np.column_stack([t, vmax / c0, (pmean - p_ref) / p_ref, drift]),
                   delimiter=",", header="time_s,max_speed_over_sqrt_gH,probe_p_error,mean_density_drift")
        plot_still_water(out / "still_water.png", t, vmax / c0, (pmean - p_ref) / p_ref, drift, args)


def plot_still_water(path, t, v, perr, drift, args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
    ax[0].plot(t, 100 * v)
    ax[0].axhline(100 * args.speed_frac, color="r", ls="--", lw=0.8)
    ax[0].set_ylabel("max |v| / sqrt(gH) [%]")
    ax[1].plot(t, 100 * perr)
    ax[1].set_ylabel("probe P error [%]")
    ax[2].plot(t, 100 * drift)
    ax[2].set_ylabel("mean rho drift [%]")
    ax[2].set_xlabel("t [s]")
    for a in ax:
        a.grid(alpha=0.3)
    fig.suptitle("Still water 2D, dp 0.02: spurious speed, pressure at mid-depth, density drift")
    fig.tight_layout()
    fig.savefig(path, dpi=90)


# ---- CFL sweep

def health(run, vbound):
    """Why a run is unstable ('' when it is not)."""
    info = run["info"]
    why = []
    if run["rc"] != 0 or info.get("exit_reason") != "finished":
        why.append(f"exit {run['rc']} ({info.get('exit_reason')})")
    ex = sum(info.get("excluded", {}).values())
    if ex:
        why.append(f"{ex} excluded {info['excluded']}")
    if info.get("dt_clamped", 0):
        why.append(f"dt raised to DtMin {info['dt_clamped']} times")
    vmax = 0.0
    for _, d in parts(run["dir"]):
        f = d["type"] == FLUID
        v, r = d["vel"][f].astype(float), d["rho"][f]
        if not (np.isfinite(v).all() and np.isfinite(r).all()):
            why.append("non-finite values")
            break
        if len(v):
            vmax = max(vmax, float(np.linalg.norm(v, axis=1).max()))
    if vmax > vbound:
        why.append(f"speed {vmax:.1f} m/s above {vbound:.1f}")
    return "; ".join(why), vmax


# The swept settings: name, parameters changed from tests/stress/cases/dambreak_Def.xml (Fourtakas
# density diffusion 0.1, artificial viscosity 0.02, VerletSteps 40), and whether the solver warns
# of the setting (solver/integrate/integrators.cpp, integrator_warnings).
CFL_SETTINGS = (
    ("Symplectic", {"StepAlgorithm": 2}, False),
    ("Verlet VerletSteps 40", {"StepAlgorithm": 1}, True),
    ("Verlet VerletSteps 10", {"StepAlgorithm": 1, "VerletSteps": 10}, False),
    ("Verlet no diffusion", {"StepAlgorithm": 1, "DensityDT": 0}, False),
)
VERLET_WARNING = "Warning: Verlet with density diffusion and VerletSteps 40"


def cmd_cfl_sweep(args, ck: Checks):
    # Garbage bound: the column falls at most 1.2 m, sqrt(2 g 1.2) = 4.9 m/s; a jet at impact can
    # reach a few times that, but 3x (14.6 m/s) is no longer water.
    vbound = 3 * math.sqrt(2 * G * 1.2)
    table = []
    default = 0.2
    for name, params, warned in CFL_SETTINGS:
        tag = name.replace(" ", "_")
        # The setting the solver warns of is held to --verlet-margin (it must be stable at the
        # default and say so); the others to --margin.
        if name == "Symplectic":
            cfls, margin = args.cfl, args.margin
        elif name == "Verlet VerletSteps 40":
            cfls, margin = args.verlet_cfl or args.cfl, args.verlet_margin or args.margin
        else:
            cfls, margin = args.variant_cfl or args.cfl, args.margin
        first = None
        for cfl in cfls:
            run = run_case(args, f"cfl_{tag}_{cfl:g}", "dambreak", expect_rc=(0, 5),
                           params={**params, "TimeMax": args.tmax, "TimeOut": 0.05},
                           consts={"cflnumber": {"value": cfl}})
            why, vmax = health(run, vbound)
            table.append((name, cfl, run["info"].get("steps"), vmax, why or "stable"))
            print(f"     {name} CFL {cfl:g}: {run['info'].get('steps')} steps, max speed {vmax:.2f} m/s: {why or 'stable'}")
            if why and first is None:
                first = cfl
            if cfl == cfls[0]:
                said = VERLET_WARNING in run["log"]
                ck.check(f"{tag}_warned", said, said == warned,
                         f"{name}: run.log {'warns' if said else 'does not warn'} of the setting"
                         f" ({'a warning' if warned else 'no warning'} expected)")
        # "Well inside": every swept CFL up to margin x the default is stable, i.e. the first
        # unstable value lies above margin x 0.2 (the sweep must reach that value).
        need = margin * default
        covered = any(abs(c - need) < 1e-9 for c in cfls) or max(cfls) >= need
        ok = covered and (first is None or first > need + 1e-9)
        ck.check(f"{tag}_first_unstable", first, ok,
                 f"{name}: " + (f"first unstable CFL {first:g} = {first / default:.1f}x the default {default:g}"
                                if first is not None else f"stable at every CFL up to {max(cfls):g}")
                 + f" (need stable up to {margin:g}x = CFL {need:g}; gencase allows CFL <= 1)")
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        with open(out / "cfl_sweep.csv", "w") as f:
            f.write("integrator,cfl,steps,max_speed,verdict\n")
            for r in table:
                f.write(f"{r[0]},{r[1]},{r[2]},{r[3]:.3f},\"{r[4]}\"\n")
        plot_cfl(out / "cfl_sweep.csv", out / "cfl_sweep.png")


def plot_cfl(csv_path, png_path):
    """Max fluid speed against CFL per integrator, unstable runs marked (from cfl_sweep.csv)."""
    import csv
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = list(csv.DictReader(open(csv_path)))
    fig, ax = plt.subplots(figsize=(6.5, 3.8))
    for (name, _, _), color in zip(CFL_SETTINGS, ("C0", "C3", "C2", "C1")):
        r = [x for x in rows if x["integrator"] == name]
        if not r:
            continue
        c = [float(x["cfl"]) for x in r]
        v = [float(x["max_speed"]) for x in r]
        ax.plot(c, v, "-", color=color, label=name)
        bad = [(ci, vi) for ci, vi, x in zip(c, v, r) if x["verdict"] != "stable"]
        if bad:
            ax.plot(*zip(*bad), "x", color=color, ms=9, mew=2, label=f"{name}: unstable")
    ax.axvline(0.2, color="k", ls=":", lw=1, label="default CFL 0.2")
    ax.axhline(3 * math.sqrt(2 * G * 1.2), color="gray", ls="--", lw=0.8, label="garbage bound")
    ax.set_xlabel("CFL number")
    ax.set_ylabel("max fluid speed, 0-0.8 s [m/s]")
    ax.set_title("Dam break dp 0.04: CFL sweep")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png_path, dpi=90)


# ---- failure reporting

def check_reported(ck: Checks, tag, run):
    """Every lost particle is in run.json with a reason, in excluded.h5 and in run.log."""
    info, log = run["info"], run["log"]
    n_json = sum(info.get("excluded", {}).values())
    n_rows = excluded_rows(run["dir"])
    last = list(parts(run["dir"]))[-1][1]
    n_left = int((last["type"] == FLUID).sum())
    n0 = int(info["fluid_particles"])
    ok = n_json == n_rows == n0 - n_left
    ck.check(f"{tag}_accounted", n_json, ok,
             f"run.json {n_json} excluded {info.get('excluded')}, excluded.h5 {n_rows} rows, "
             f"fluid {n0} -> {n_left} in the last part")
    summary = f"{info['exit_reason']}: t " in log and f"{n_json} excluded, dt raised to DtMin {info['dt_clamped']} times" in log
    logged = n_json == 0 or "Excluded particle" in log
    ck.check(f"{tag}_logged", bool(summary and logged), summary and logged,
             "run.log has the closing line with the exclusion and DtMin counts"
             + (" and 'Excluded particle' lines with the reason" if n_json else ""))
    f = last["type"] == FLUID
    finite = bool(np.isfinite(last["vel"][f]).all() and np.isfinite(last["rho"][f]).all())
    return n_json, finite


def cmd_failure(args, ck: Checks):
    # 1. Violent impact at the case's own speed of sound: it must finish clean, or report.
    run = run_case(args, "impact", "impact", params={"TimeMax": args.tmax_impact, "TimeOut": 0.05})
    n, finite = check_reported(ck, "impact", run)
    vmax = rmax = 0.0
    for _, d in parts(run["dir"]):
        f = d["type"] == FLUID
        vmax = max(vmax, float(np.linalg.norm(d["vel"][f].astype(float), axis=1).max()))
        rmax = max(rmax, float(d["rho"][f].max()))
    # Bound: the column is 2 m high; free fall from 2 m is 6.3 m/s, a jet at impact a few times
    # more; 3 sqrt(2 g H) = 18.8 m/s would not be water.
    vb = 3 * math.sqrt(2 * G * 2.0)
    ck.check("impact_speed", vmax, finite and vmax < vb,
             f"impact: {run['info']['exit_reason']}, max speed {vmax:.2f} m/s (bound {vb:.1f}), max density "
             f"{rmax:.1f}, {n} excluded, dt raised to DtMin {run['info']['dt_clamped']} times")
    # 2. The same impact with DtMin given above what the CFL condition allows (DtMin 6e-4 s,
    # 4.6 times the 1.3e-4 s of CFL 0.2): every step is clamped, and that must be counted and said.
    run = run_case(args, "impact_dtmin", "impact", params={"TimeMax": args.tmax_impact, "TimeOut": 0.05,
                                                           "DtMin": args.dtmin})
    n, finite = check_reported(ck, "impact_dtmin", run)
    steps, clamped = run["info"]["steps"], run["info"]["dt_clamped"]
    ck.check("impact_dtmin_clamped", clamped, clamped == steps,
             f"DtMin {args.dtmin:g} s: dt raised to DtMin {clamped} times in {steps} steps; {n} excluded "
             f"{run['info']['excluded']}, exit {run['rc']} ({run['info']['exit_reason']})")
    # 3. Speed of sound far too low (given): Mach ~ 1 in the surge, hydrostatic rho far off rho0.
    cs = args.speedsound
    for tag, extra, rc in (("lowcs", {}, (0, 5)), ("lowcs_stop", {"PartsOutMax": args.parts_out_max}, (5,))):
        run = run_case(args, f"{tag}_{cs:g}", "dambreak", expect_rc=rc,
                       params={"TimeMax": args.tmax_lowcs, "TimeOut": 0.05, **extra},
                       consts={"speedsound": {"value": cs, "auto": "false"}})
        n, finite = check_reported(ck, tag, run)
        reasons = run["info"]["excluded"]
        density = sum(v for k, v in reasons.items() if k.startswith("density"))
        ck.check(f"{tag}_density_exclusions", density, density > 0,
                 f"speedsound {cs:g} m/s: {density} density-range exclusions {reasons}, exit {run['rc']} "
                 f"({run['info']['exit_reason']}) at t {run['info']['sim_time']:.3f} s")
        if tag == "lowcs_stop":
            stop_line = "Stopping: " in run["log"] and "(PartsOutMax/MinFluidStop)" in run["log"]
            ck.check("lowcs_stop_exit5", run["rc"], run["rc"] == 5 and run["info"]["exit_reason"] == "parts out limit"
                     and stop_line, f"exit code {run['rc']}, exit_reason '{run['info']['exit_reason']}', "
                     f"'Stopping: ...' line in run.log: {stop_line}")


# ---- perturbed lattice and resolution

def cmd_lattice(args, ck: Checks):
    base_dp = 0.02
    rng = np.random.default_rng(args.seed)

    def perturb(pos, vel, typ, dp):
        f = typ == FLUID
        d = rng.uniform(-args.perturb * dp, args.perturb * dp, size=(int(f.sum()), 3))
        d[:, 1] = 0  # 2D: the plane y = 0
        pos[f] += d

    variants = [("perturbed", base_dp, perturb), ("dp_half", base_dp / 2, None), ("dp_4x", base_dp * 4, None)]
    for tag, dp, edit in variants:
        if tag not in args.variants:
            continue
        run = run_case(args, f"lattice_{tag}", "still_water", edit=edit, dp=dp,
                       params={"TimeMax": args.tmax, "TimeOut": 0.02 if args.tmax <= 0.5 else 0.05})
        s, (z_s, z_b, *_ ) = still_water_series(run["dir"])
        H = z_s - z_b
        c0 = math.sqrt(G * H)
        first = next(parts(run["dir"]))[1]
        cs, h = scalar(first["cs"]), scalar(first["h"])
        ex = sum(run["info"]["excluded"].values())
        t, v = s[:, 0], s[:, 1]
        vmax = v.max()
        if edit is None:
            # Start-up bound g H / cs: the water-hammer speed of the largest pressure jump of the
            # initial state (docs/VALIDATION.md).
            lim, lim_text = G * H / cs, "g H / cs"
        else:
            # A particle displaced by delta from where the pressure field wants it, oscillating at
            # the kernel's acoustic frequency cs / h, reaches at most delta cs / h undamped.
            lim, lim_text = args.perturb * dp * cs / h, f"{args.perturb} dp cs / h"
        ok = ex == 0 and run["info"]["dt_clamped"] == 0 and bool(s[:, 6].all()) and vmax < lim
        ck.check(f"{tag}_stable", vmax / c0, ok,
                 f"dp {dp:g}: {int(s[0, 5])} fluid, {ex} excluded, DtMin {run['info']['dt_clamped']}, max speed "
                 f"{vmax:.4f} m/s = {100 * vmax / c0:.2f} % of sqrt(gH) at t {t[v.argmax()]:.2f} s (limit {lim_text} = "
                 f"{100 * lim / c0:.2f} %), {run['info']['steps']} steps, {run['info']['wall_seconds']:.1f} s wall")
        if args.tmax >= 1.0:
            # long runs: the water must come to rest as the unperturbed tank does (still-water)
            late = t >= t[-1] / 2
            vl = v[late].max()
            ck.check(f"{tag}_at_rest", vl / c0, vl < args.speed_frac * c0,
                     f"dp {dp:g}: max speed for t >= {t[-1] / 2:.1f} s {100 * vl / c0:.2f} % of sqrt(gH) "
                     f"(limit {100 * args.speed_frac:.0f} %)")


# ---- closed box

def cmd_closed_box(args, ck: Checks):
    U = args.u0

    def vortex(pos, vel, typ, dp):
        # A divergence-free cell vortex with no flow through the walls (the box is [0, L]^2):
        # u = U sin(pi x / L) cos(pi z / L), w = -U cos(pi x / L) sin(pi z / L); zero mean.
        f = typ == FLUID
        L = 0.5
        x, z = pos[f, 0] / L, pos[f, 2] / L
        vel[f, 0] = U * np.sin(np.pi * x) * np.cos(np.pi * z)
        vel[f, 2] = -U * np.cos(np.pi * x) * np.sin(np.pi * z)
        vel[f, 1] = 0
        # remove the lattice's small mean so that the initial momentum is zero to rounding
        vel[f, 0] -= vel[f, 0].mean()
        vel[f, 2] -= vel[f, 2].mean()

    run = run_case(args, "closed_box", "closed_box", edit=vortex,
                   params={"TimeMax": args.tmax, "TimeOut": args.tmax / 20})
    rows = []
    for t, d in parts(run["dir"]):
        m_f, m_b = scalar(d["mass_fluid"]), scalar(d["mass_bound"])
        f = d["type"] == FLUID
        v = d["vel"].astype(float)
        p = m_f * v[f].sum(axis=0) + m_b * v[~f].sum(axis=0)
        scale = m_f * np.linalg.norm(v[f], axis=1).sum()
        com = d["pos"][f].mean(axis=0)
        rows.append((t, int(f.sum()), m_f * f.sum(), np.linalg.norm(p), scale, *com))
    r = np.array(rows)
    ex = sum(run["info"]["excluded"].values())
    ck.check("box_mass", r[-1, 2], ex == 0 and r[:, 1].min() == r[:, 1].max() and r[:, 2].min() == r[:, 2].max(),
             f"{ex} excluded; fluid count {int(r[0, 1])} -> {int(r[-1, 1])}, fluid mass {r[0, 2]:.6g} -> {r[-1, 2]:.6g} kg")
    scale0 = r[0, 4]
    pm = r[:, 3].max() / scale0
    ck.check("box_momentum", pm, pm < args.momentum_tol,
             f"|fluid + boundary momentum| at most {r[:, 3].max():.3e} kg m/s = {pm:.2e} of the initial "
             f"sum m|v| {scale0:.4g} (limit {args.momentum_tol:g}); sum m|v| at the end {r[-1, 4] / scale0:.3f} of its start")
    dcom = np.abs(r[:, 5:8] - r[0, 5:8]).max() / 0.02
    ck.check("box_centre_of_mass", dcom, dcom < args.com_dp,
             f"fluid centre of mass moved at most {dcom:.2e} dp (limit {args.com_dp:g} dp)")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("command", choices=["still-water", "cfl-sweep", "failure", "lattice", "closed-box"])
    ap.add_argument("--gencase", required=True)
    ap.add_argument("--solver", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--out")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--tmax", type=float, default=2.0)
    ap.add_argument("--speed-frac", type=float, default=0.02)
    ap.add_argument("--pressure-tol", type=float, default=0.03)
    ap.add_argument("--noise-head-dp", type=float, default=0.25)
    ap.add_argument("--level-dp", type=float, default=0.1)
    ap.add_argument("--cfl", type=float, nargs="+", default=[0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0])
    ap.add_argument("--margin", type=float, default=2.0)
    ap.add_argument("--verlet-cfl", type=float, nargs="+")
    ap.add_argument("--verlet-margin", type=float)
    ap.add_argument("--variant-cfl", type=float, nargs="+")
    ap.add_argument("--tmax-impact", type=float, default=1.2)
    ap.add_argument("--tmax-lowcs", type=float, default=0.8)
    ap.add_argument("--speedsound", type=float, default=5.0)
    ap.add_argument("--dtmin", type=float, default=6e-4)
    ap.add_argument("--parts-out-max", type=float, default=0.02)
    ap.add_argument("--perturb", type=float, default=0.1)
    ap.add_argument("--variants", nargs="+", default=["perturbed", "dp_half", "dp_4x"])
    ap.add_argument("--seed", type=int, default=20261213)
    ap.add_argument("--u0", type=float, default=1.0)
    ap.add_argument("--momentum-tol", type=float, default=0.01)
    ap.add_argument("--com-dp", type=float, default=0.1)
    args = ap.parse_args()
    ck = Checks()
    try:
        {"still-water": cmd_still_water, "cfl-sweep": cmd_cfl_sweep, "failure": cmd_failure,
         "lattice": cmd_lattice, "closed-box": cmd_closed_box}[args.command](args, ck)
    except RunError as e:
        print(f"ERROR {e}", file=sys.stderr)
        return 2
    if args.out:
        Path(args.out).mkdir(parents=True, exist_ok=True)
        (Path(args.out) / f"{args.command}.json").write_text(json.dumps(ck.figures, indent=1, default=str))
    print(f"{args.command}: {'FAIL ' + ', '.join(ck.failed) if ck.failed else 'all checks pass'}")
    return 1 if ck.failed else 0


if __name__ == "__main__":
    sys.exit(main())
