#!/usr/bin/python3
"""SPHERIC Test 2 (3D dam break on a box obstacle, MARIN): water heights H1..H4 and pressure P1.

Writes a copy of cases/spheric_test2/spheric_test2_Def.xml with the chosen dp into WORK, runs
gencase and the solver to t = 1.5 s with parts every 0.005 s (or, with --reuse, reads the run
that an earlier call left in WORK), measures the gauges in every part and compares them with
the experiment of Kleefsman et al. (2005) in cases/spheric_test2/reference/.

Water height H at a gauge (xg, yg). The fluid fraction (kernel sum, Shepard denominator)

    phi(z) = sum_j (m_j / rho_j) W(|(xg, yg, z) - x_j|, h)        over the fluid particles j

is evaluated on the vertical line through the gauge at z = 0, dp/10, 2 dp/10, ... (W: the
run's kernel, from the part file's `kernel` attribute -- Wendland W = aD (1 - q/2)^4 (2q + 1),
aD = 21 / (16 pi h^3), or the cubic spline; h, m_j = mass_fluid from the part attributes). phi
is ~1 inside the water and falls through 0.5 at the free surface. With the dynamic boundary
(DBC) the first fluid layer sits 1 to 1.5 dp above the floor particles and the floor has no
fluid below it, so phi < 0.5 right on the floor even under deep water: the wet column is taken to
start at the first z <= 4 dp where phi >= 0.5 (none: the gauge is dry, H = 0), and H is the
height (linear interpolation between samples) where phi next drops below 0.5, measured from the
floor line z = 0 (the floor particles' centres, which gencase places on the tank floor). Drops
and jets above an air gap do not count, as for a resistance wave probe. For the lattice at rest
this gives the top particle layer + dp/2: at dp = 0.02 the column (snapped to 28 layers, z = 0.02
to 0.56) reads 0.57 m, against 0.547 m in the experiment at t = 0. On a lattice phi peaks at
0.43 in a single layer of particles and at 0.75 in two, so a film one particle thick reads as
dry and the first non-zero H is about 0.05 m (two layers at the DBC stand-off): the method
cannot resolve films thinner than ~1.5 dp. The CSV also has H_vol = integral of phi dz over the
whole line (water volume per unit area, spray included; 0.557 m for the column at rest).

Pressure P1 at (0.8245, 0.471, 0.021), on the obstacle face that meets the water (normal +x).
SPH pressure p_j = B ((rho_j / rho0)^gamma - 1) (the solver's Tait EOS; B, rho0, gamma from the
part file), Shepard-corrected interpolation

    p(x) = sum_j p_j V_j W(x - x_j) / sum_j V_j W(x - x_j),  V_j = m_j / rho_j,  fluid j only,

at the sensor point moved into the water by --p-offset smoothing lengths (default 0.5: x =
0.8245 + h/2) -- the wall particles sit on the face and the fluid is held about one dp off it by
the DBC, so the sensor itself is at the edge of the fluid's support. Where the kernel sum is below
0.01 (about one particle at a distance h: the point is dry) p = 0. At dp = 0.02 the DBC holds
the fluid 1.5 to 2.5 dp off both the face and the floor, so the point (0.021 m above the floor)
is at the edge of the fluid: its kernel sum stays ~0.1 while the water is there, and the value is
an extrapolation by the Shepard correction from a few particles. The same interpolation at the
point moved 1 h into the water, and moved 1 h into the water and 1 h up, is written beside it.

Comparison with the experiment, over 0 <= t <= --tmax:
  - arrival times of H3, H2, H1: first time H exceeds --arrival-level (0.02 m, one dp at the
    default resolution), linear interpolation between samples, SPH and experiment alike (for
    the sensitivity, the arrivals at H > 0.05 m and at H_vol > 0.02 m are printed too);
  - H4 minimum (value and time), SPH and experiment, over the window (up to t = 1.5 s the level
    is still falling: the experiment's minimum, 0.102 m, is at 2.57 s, so at the default tmax
    this compares the level at the end of the window, and the script says so);
  - RMS of H_sph(t_i) - H_exp(t_i) at the part times t_i (experiment linearly interpolated);
  - P1 peak value and time after the same low-pass filter on both: a centred moving average
    over --p-filter seconds (default 0.025 s: 5 parts of the SPH series at tout = 0.005 s, 25
    samples of the experiment at ~1 ms; a 5 ms window would leave the 5 ms SPH series
    unfiltered). The unfiltered peaks are printed too;
  - the fluid particles lost (excluded by the solver, parts/excluded.h5): at most --max-lost of
    them, and which side of the tank they left through.

Fluid inside the walls (mDBC runs only, printed, not a check): in every part, the fluid
particles inside a wall's volume, the lattice cells of its particles, whose face is the surface
where mDBC holds the fluid (class WallSide): the first time, the most at once, how many distinct
particles ever were, and how many of these got past the centres of the wall's first layer.

Writes into OUT: spheric_test2_dp<DP>.csv (every part: t, H1..H4 SPH and experiment, P1 raw and
filtered, SPH and experiment), spheric_heights.png and spheric_pressure.png. Exits 1 if a check
fails (thresholds from the arguments), 2 on a failed or missing run.

Runs with /usr/bin/python3 (Debian's python3-h5py, python3-numpy, python3-matplotlib).
"""

import argparse
import json
import math
import shutil
import subprocess
import sys
import time
from pathlib import Path

import h5py
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts/pylib"))
from runs import RunError, write_case  # noqa: E402

SOURCE_DIR = Path(__file__).resolve().parents[2]
DEFAULT_CASE = SOURCE_DIR / "cases/spheric_test2/spheric_test2_Def.xml"
DEFAULT_REFERENCE = SOURCE_DIR / "cases/spheric_test2/reference"
FLUID = 3
GAUGES = {"H1": (0.496, 0.5), "H2": (0.992, 0.5), "H3": (1.488, 0.5), "H4": (2.638, 0.5)}
P1_POINT = (0.8245, 0.471, 0.021)
P1_NORMAL = (1.0, 0.0, 0.0)   # out of the obstacle face, into the water
PHI_SURFACE = 0.5             # fluid fraction at the free surface
PHI_DRY = 0.01                # kernel sum below which the pressure point is dry (~ one
                              # particle at a distance h: aD V W(q = 1) / aD = 0.015)
# Other placements of the P1 point, written to the CSV and printed for the sensitivity:
# (name, offset along the face normal in h, offset up from the floor in h).
P1_VARIANTS = (("P1_x1h", 1.0, 0.0), ("P1_x1h_z1h", 1.0, 1.0))
WET_START_DP = 4.0            # the wet column must start within this many dp of the floor
TANK_HEIGHT = 1.0
ARRIVAL_LEVEL_ALT = 0.05      # second arrival level, printed for the sensitivity only


# ----------------------------------------------------------------------------------- running

def check_finished(run_dir: Path, xml_text: bytes, tmax: float):
    """Raises RunError unless run_dir holds a finished run of xml_text that reached tmax."""
    info_path, src_copy = run_dir / "run.json", run_dir / "source_Def.xml"
    if not info_path.exists():
        raise RunError(f"{info_path} missing: no finished run to reuse (run without --reuse)")
    if not src_copy.exists() or src_copy.read_bytes() != xml_text:
        raise RunError(f"{run_dir} was made from another case XML than {src_copy.name} of this "
                       "dp (run without --reuse)")
    info = json.loads(info_path.read_text())
    if info.get("exit_reason") != "finished" or (info.get("sim_time") or 0) < tmax - 1e-9:
        raise RunError(f"{run_dir}: exit_reason {info.get('exit_reason')!r}, sim_time "
                       f"{info.get('sim_time')} < {tmax}")
    return info


def run_case(args, dp: float) -> Path:
    work = Path(args.work)
    work.mkdir(parents=True, exist_ok=True)
    tag = f"dp{dp:g}"
    xml_path = work / f"spheric_test2_{tag}_Def.xml"
    xml_text = write_case(Path(args.case), dp, xml_path)
    run_dir = work / f"spheric_test2_{tag}"
    if args.reuse:
        check_finished(run_dir, xml_text, args.tmax)
        print(f"[dp {dp:g}] reading the finished run in {run_dir}")
        return run_dir
    shutil.rmtree(run_dir, ignore_errors=True)
    steps = [
        [args.gencase, "-q", str(xml_path), str(run_dir)],
        [args.solver, str(run_dir), "--tmax", repr(args.tmax), "--tout", repr(args.tout),
         "--threads", str(args.threads), "-q"],
    ]
    for i, cmd in enumerate(steps):
        print("+", " ".join(cmd), flush=True)
        t0 = time.time()
        result = subprocess.run(cmd)
        if result.returncode != 0:
            log = run_dir / "run.log"
            tail = log.read_text().splitlines()[-20:] if log.exists() else []
            raise RunError(f"{cmd[0]} exited {result.returncode}\n" + "\n".join(tail))
        if i == 0:
            shutil.copyfile(xml_path, run_dir / "source_Def.xml")
        print(f"  ({time.time() - t0:.0f} s)", flush=True)
    check_finished(run_dir, xml_text, args.tmax)
    return run_dir


# ----------------------------------------------------------------------------------- kernels

def kernel_function(name: str, h: float):
    """W(r) of the run's kernel in 3D (the formulas of libsph/kernels/*.hpp)."""
    if name == "wendland":
        a_d = 21.0 / (16.0 * math.pi * h ** 3)

        def w(r):
            q = np.minimum(r / h, 2.0)
            return a_d * (1.0 - 0.5 * q) ** 4 * (2.0 * q + 1.0)
    elif name == "cubic":
        a_d = 1.0 / (math.pi * h ** 3)

        def w(r):
            q = r / h
            return a_d * np.where(q < 1.0, 1.0 - 1.5 * q ** 2 + 0.75 * q ** 3,
                                  np.where(q < 2.0, 0.25 * (2.0 - np.minimum(q, 2.0)) ** 3, 0.0))
    else:
        raise RunError(f"unknown kernel {name!r}")
    return w


def attr_str(value) -> str:
    return value.decode() if isinstance(value, bytes) else str(value)


# ----------------------------------------------------------------------------------- measuring

def water_height(pos, vol, w, h, dp, xg, yg):
    """(H, H_vol) at (xg, yg) by the fluid fraction phi along the vertical (module docstring).

    H_vol = integral of phi dz over the whole line: the water volume per unit area there
    (spray included), for comparison."""
    d2 = (pos[:, 0] - xg) ** 2 + (pos[:, 1] - yg) ** 2
    near = d2 < (2.0 * h) ** 2
    if not np.any(near):
        return 0.0, 0.0
    p, v, d2 = pos[near], vol[near], d2[near]
    dz = dp / 10.0
    ztop = min(TANK_HEIGHT * 1.5, p[:, 2].max() + 2.0 * h)
    z = np.arange(0.0, ztop + dz, dz)
    r = np.sqrt(d2[None, :] + (z[:, None] - p[None, :, 2]) ** 2)
    phi = (w(r) * v[None, :]).sum(axis=1)
    h_vol = float(phi.sum() * dz)
    wet = phi >= PHI_SURFACE
    start = np.flatnonzero(wet & (z <= WET_START_DP * dp + 1e-12))
    if len(start) == 0:
        return 0.0, h_vol
    i0 = start[0]
    dry_after = np.flatnonzero(~wet[i0:])
    if len(dry_after) == 0:
        return float(z[-1]), h_vol
    i = i0 + dry_after[0]
    # phi[i-1] >= 0.5 > phi[i]
    f = (phi[i - 1] - PHI_SURFACE) / (phi[i - 1] - phi[i])
    return float(z[i - 1] + f * dz), h_vol


def point_pressure(pos, vol, press, w, h, point):
    """(Shepard-interpolated pressure, kernel sum) at point from the fluid particles."""
    d = pos - np.asarray(point)[None, :]
    r2 = np.einsum("ij,ij->i", d, d)
    near = r2 < (2.0 * h) ** 2
    if not np.any(near):
        return 0.0, 0.0
    wv = w(np.sqrt(r2[near])) * vol[near]
    s = float(wv.sum())
    if s < PHI_DRY:
        return 0.0, s
    return float((wv * press[near]).sum() / s), s


def excluded_summary(run_dir: Path):
    """Excluded fluid particles by the side of the tank they left through (or the reason)."""
    path = run_dir / "parts/excluded.h5"
    if not path.exists():
        return {}
    with h5py.File(run_dir / "initial.h5", "r") as f:
        bpos = f["pos"][:][f["type"][:] != FLUID]
    lo, hi = bpos.min(axis=0), bpos.max(axis=0)
    with h5py.File(path, "r") as f:
        pos, reason, typ, t = f["pos"][:], f["reason"][:], f["type"][:], f["time"][:]
    out = {}
    for q, rr, ty, tt in zip(pos, reason, typ, t):
        if ty != FLUID:
            side = "non-fluid particle"
        elif rr != 1:
            side = {2: "density below RhopOutMin", 3: "density above RhopOutMax",
                    4: "not finite"}.get(int(rr), f"reason {rr}")
        elif q[2] < lo[2]:
            side = "through the floor"
        elif q[1] < lo[1] or q[1] > hi[1]:
            side = "through a side wall (y)"
        elif q[0] < lo[0] or q[0] > hi[0]:
            side = "through an end wall (x)"
        else:
            side = "out of the domain elsewhere"
        n, t0 = out.get(side, (0, tt))
        out[side] = (n + 1, min(t0, tt))
    return out


class WallSide:
    """Which fluid particles are inside a wall (mDBC runs, whose initial.h5 has the normals;
    the walls here do not move).

    The boundary particles lie on gencase's lattice, and the wall's volume is the union of their
    lattice cells (cubes of side dp around them): its face is dp/2 in front of the first layer,
    the surface where mDBC holds the fluid. A fluid particle is inside when the lattice node
    nearest to it holds a boundary particle b. It is deep inside when, besides, it is behind b's
    centre along each axis that b's normal has a component on (one for a face, two or three for
    b on an edge or a corner), or b is not in the first layer (its normal, twice the distance to
    the surface, is longer than 2 dp, against dp, 1.41 dp and 1.73 dp on the first layer's
    faces, edges and corners; or zero: beyond the fluid's reach)."""

    def __init__(self, initial: h5py.File):
        """initial: the run's open initial.h5."""
        self.ok = "normal" in initial
        if not self.ok:
            return
        dp = float(initial.attrs["dp"])
        bound = initial["type"][:] != FLUID
        self.bpos = initial["pos"][:][bound].astype(np.float64)
        self.normal = initial["normal"][:][bound].astype(np.float64)
        self.dp, self.origin = dp, self.bpos.min(axis=0) - dp
        idx = np.rint((self.bpos - self.origin) / dp).astype(np.int64)
        self.node = np.full(tuple(idx.max(axis=0) + 2), -1, dtype=np.int64)
        self.node[idx[:, 0], idx[:, 1], idx[:, 2]] = np.arange(len(idx))

    def inside(self, pos):
        """(inside, deep): boolean masks over pos, the fluid positions."""
        pos = pos.astype(np.float64)
        inside = np.zeros(len(pos), dtype=bool)
        deep = np.zeros(len(pos), dtype=bool)
        idx = np.rint((pos - self.origin) / self.dp).astype(np.int64)
        on_grid = np.all((idx >= 0) & (idx < np.array(self.node.shape)), axis=1)
        rows = np.flatnonzero(on_grid)
        j = self.node[idx[rows, 0], idx[rows, 1], idx[rows, 2]]
        rows, j = rows[j >= 0], j[j >= 0]
        inside[rows] = True
        n = self.normal[j]
        length = np.sqrt((n * n).sum(axis=1))
        dn = (pos[rows] - self.bpos[j]) * n
        behind = np.all((dn < 0.0) | (n == 0.0), axis=1)   # true for a zero normal too
        deep[rows] = behind | (length > 2.0 * self.dp)
        return inside, deep

def measure(run_dir: Path, p_offset: float):
    parts = sorted((run_dir / "parts").glob("part_*.h5"), key=lambda p: int(p.stem[5:]))
    if not parts:
        raise RunError(f"{run_dir}/parts holds no part files")
    with h5py.File(run_dir / "initial.h5", "r") as f:
        n_fluid0 = int(f.attrs["counts"][FLUID])
        walls = WallSide(f)
    rows, facts = [], {"lost": [], "nonfinite": [], "rho_min": np.inf, "rho_max": -np.inf,
                       "inside_max": (0, 0.0), "inside_ids": set(), "inside_first": None,
                       "deep_ids": set()}
    for path in parts:
        with h5py.File(path, "r") as f:
            a = f.attrs
            t, h, dp = float(a["time"]), float(a["h"]), float(a["dp"])
            kernel = attr_str(a["kernel"])
            rho0, b, gamma, mass = (float(a[k]) for k in ("rho0", "b", "gamma", "mass_fluid"))
            typ = f["type"][:]
            fl = typ == FLUID
            pos = f["pos"][:][fl]
            rho = f["rho"][:][fl].astype(np.float64)
            ids = f["id"][:][fl]
        if walls.ok:
            ins, deep = walls.inside(pos)
            n_in = int(ins.sum())
            if n_in and facts["inside_first"] is None:
                facts["inside_first"] = t
            if n_in > facts["inside_max"][0]:
                facts["inside_max"] = (n_in, t)
            facts["inside_ids"].update(ids[ins].tolist())
            facts["deep_ids"].update(ids[deep].tolist())
        if len(rho) != n_fluid0:
            facts["lost"].append((t, n_fluid0 - len(rho)))
        bad = ~(np.isfinite(rho) & np.all(np.isfinite(pos), axis=1))
        if np.any(bad):
            facts["nonfinite"].append((t, int(bad.sum())))
            pos, rho = pos[~bad], rho[~bad]
        facts["rho_min"] = min(facts["rho_min"], float(rho.min()))
        facts["rho_max"] = max(facts["rho_max"], float(rho.max()))
        w = kernel_function(kernel, h)
        vol = mass / rho
        press = b * ((rho / rho0) ** gamma - 1.0)
        hh = [water_height(pos, vol, w, h, dp, *GAUGES[g]) for g in GAUGES]
        heights = [x[0] for x in hh] + [x[1] for x in hh]
        offsets = [(p_offset, 0.0)] + [(ox, oz) for _, ox, oz in P1_VARIANTS]
        pts = [np.asarray(P1_POINT) + ox * h * np.asarray(P1_NORMAL) + np.array([0, 0, oz * h])
               for ox, oz in offsets]
        pv = [point_pressure(pos, vol, press, w, h, q) for q in pts]
        rows.append([t] + heights + [x[0] for x in pv] + [x[1] for x in pv] + [len(rho)])
    facts.update(h=h, dp=dp, kernel=kernel, fluid=n_fluid0, b=b, parts=len(parts),
                 walls_known=walls.ok,
                 p1_point=tuple(float(c) for c in pts[0]))
    arr = np.array(rows)
    names = ["P1"] + [v[0] for v in P1_VARIANTS]
    keys = (["t"] + list(GAUGES) + [g + "vol" for g in GAUGES] + names
            + ["phi_" + n for n in names] + ["fluid"])
    return {k: arr[:, i] for i, k in enumerate(keys)}, facts


# ----------------------------------------------------------------------------------- comparing

def read_tsv(path: Path) -> np.ndarray:
    data = np.loadtxt(path, comments="#", delimiter="\t")
    if data.ndim != 2 or data.shape[1] < 2:
        raise RunError(f"{path}: expected a time column and data columns")
    return data


def moving_average(t, y, window):
    """Centred moving average: mean of the samples with |t_k - t_i| <= window / 2."""
    if window <= 0:
        return y.copy()
    half = 0.5 * window * (1 + 1e-9)
    c = np.concatenate([[0.0], np.cumsum(y)])
    lo = np.searchsorted(t, t - half, side="left")
    hi = np.searchsorted(t, t + half, side="right")
    return (c[hi] - c[lo]) / (hi - lo)


def first_crossing(t, y, level):
    """First time y exceeds level (linear interpolation), or None."""
    idx = np.flatnonzero(y > level)
    if len(idx) == 0:
        return None
    i = idx[0]
    if i == 0:
        return float(t[0])
    return float(t[i - 1] + (level - y[i - 1]) / (y[i] - y[i - 1]) * (t[i] - t[i - 1]))


def median_after(t, y, t0):
    """Median of y over t > t0 (NaN when the window ends before t0)."""
    sel = t > t0
    return float(np.median(y[sel])) if np.any(sel) else float("nan")


def compare(sph, wl, pr, args):
    tmax = args.tmax
    t = sph["t"]
    in_exp = wl[:, 0] <= tmax + 1e-9
    r = {"arrival": {}, "rms": {}, "exp_at_t": {}}
    for k, g in enumerate(GAUGES, start=1):
        r["exp_at_t"][g] = np.interp(t, wl[:, 0], wl[:, k])
    r["arrival_alt"] = {}
    for g in ("H3", "H2", "H1"):
        k = int(g[1])
        r["arrival"][g] = (first_crossing(t, sph[g], args.arrival_level),
                           first_crossing(wl[in_exp, 0], wl[in_exp, k], args.arrival_level))
        r["arrival_alt"][g] = (first_crossing(t, sph[g], ARRIVAL_LEVEL_ALT),
                               first_crossing(t, sph[g + "vol"], args.arrival_level),
                               first_crossing(wl[in_exp, 0], wl[in_exp, k], ARRIVAL_LEVEL_ALT))
    sel = t <= tmax + 1e-9
    for g in GAUGES:
        d = sph[g][sel] - r["exp_at_t"][g][sel]
        r["rms"][g] = float(np.sqrt(np.mean(d ** 2)))
    i_s = int(np.argmin(np.where(sel, sph["H4"], np.inf)))
    i_e = int(np.argmin(wl[in_exp, 4]))
    r["rms_vol"] = {g: float(np.sqrt(np.mean((sph[g + "vol"][sel] - r["exp_at_t"][g][sel]) ** 2)))
                    for g in GAUGES}
    r["h4min"] = ((float(sph["H4"][i_s]), float(t[i_s])),
                  (float(wl[in_exp, 4][i_e]), float(wl[in_exp, 0][i_e])))
    r["h4_0"] = (float(sph["H4"][0]), float(wl[0, 4]))
    # P1, the same centred moving average on both
    p_sph_f = moving_average(t, sph["P1"], args.p_filter)
    in_p = pr[:, 0] <= tmax + 1e-9
    tp, p_exp = pr[in_p, 0], pr[in_p, 1]
    p_exp_f = moving_average(tp, p_exp, args.p_filter)
    r["P1_sph_filtered"], r["P1_exp_filtered_at_t"] = p_sph_f, np.interp(t, tp, p_exp_f)
    r["P1_exp_at_t"] = np.interp(t, tp, p_exp)
    r["tp"], r["p_exp_f"] = tp, p_exp_f
    i, j = int(np.argmax(p_sph_f)), int(np.argmax(p_exp_f))
    r["p1_peak"] = ((float(p_sph_f[i]), float(t[i])), (float(p_exp_f[j]), float(tp[j])))
    i, j = int(np.argmax(sph["P1"])), int(np.argmax(p_exp))
    r["p1_peak_raw"] = ((float(sph["P1"][i]), float(t[i])), (float(p_exp[j]), float(tp[j])))
    r["p1_variants"] = {}
    for name, _, _ in P1_VARIANTS:
        f = moving_average(t, sph[name], args.p_filter)
        i, j = int(np.argmax(f)), int(np.argmax(sph[name]))
        r["p1_variants"][name] = ((float(f[i]), float(t[i])), (float(sph[name][j]), float(t[j])),
                                  median_after(t, sph["phi_" + name], 0.45))
    return r


# ----------------------------------------------------------------------------------- output

def write_csv(out: Path, dp: float, sph, r):
    cols = [sph["t"]]
    names = ["t_s"]
    for g in GAUGES:
        cols += [sph[g], r["exp_at_t"][g], sph[g + "vol"]]
        names += [f"{g}_sph_m", f"{g}_exp_m", f"{g}_sph_volume_m"]
    cols += [sph["P1"], r["P1_sph_filtered"], r["P1_exp_at_t"], r["P1_exp_filtered_at_t"],
             sph["phi_P1"]] + [sph[n] for n, _, _ in P1_VARIANTS] + [sph["fluid"]]
    names += ["P1_sph_Pa", "P1_sph_filtered_Pa", "P1_exp_Pa", "P1_exp_filtered_Pa",
              "kernel_sum_at_P1"] + [f"{n}_sph_Pa" for n, _, _ in P1_VARIANTS] + [
              "fluid_particles"]
    path = out / f"spheric_test2_dp{dp:g}.csv"
    np.savetxt(path, np.column_stack(cols), delimiter=",", fmt="%.6g", comments="",
               header=",".join(names))
    return path


def plot(out: Path, dp: float, sph, wl, pr, r, args, facts):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    tmax = args.tmax
    sel = wl[:, 0] <= tmax + 1e-9
    fig, axes = plt.subplots(2, 2, figsize=(8.0, 5.6), sharex=True)
    for ax, (k, g) in zip(axes.flat, enumerate(GAUGES, start=1)):
        ax.plot(wl[sel, 0], wl[sel, k], "k-", lw=1.0, label="experiment (MARIN)")
        ax.plot(sph["t"], sph[g], "-", color="tab:blue", lw=1.2,
                label=f"SPH dp = {dp:g} m (RMS {r['rms'][g]:.3f} m)")
        x, y = GAUGES[g]
        ax.set_title(f"{g} (x = {x} m)", fontsize=9)
        ax.set_ylabel("water height [m]", fontsize=8)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper left" if g != "H4" else "upper right")
        ax.tick_params(labelsize=8)
    for ax in axes[1]:
        ax.set_xlabel("t [s]", fontsize=8)
    fig.suptitle("SPHERIC Test 2: water heights (fluid fraction 0.5 on the gauge line)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "spheric_heights.png", dpi=80)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8.0, 3.8))
    in_p = pr[:, 0] <= tmax + 1e-9
    ax.plot(pr[in_p, 0], pr[in_p, 1], "-", color="0.75", lw=0.6, label="experiment, raw")
    ax.plot(r["tp"], r["p_exp_f"], "k-", lw=1.2,
            label=f"experiment, {1000 * args.p_filter:g} ms moving average")
    ax.plot(sph["t"], sph["P1"], "-", color="tab:blue", lw=0.6, alpha=0.5,
            label=f"SPH dp = {dp:g} m, raw (parts every {1000 * args.tout:g} ms)")
    ax.plot(sph["t"], r["P1_sph_filtered"], "-", color="tab:blue", lw=1.5,
            label=f"SPH, {1000 * args.p_filter:g} ms moving average")
    name, ox, oz = P1_VARIANTS[-1]
    ax.plot(sph["t"], moving_average(sph["t"], sph[name], args.p_filter), "--",
            color="tab:orange", lw=1.0,
            label=f"SPH at the point moved {ox:g} h in and {oz:g} h up, moving average")
    top = 1.6 * max(float(pr[in_p, 1].max()), float(r["P1_sph_filtered"].max()))
    bottom = -0.5 * float(pr[in_p, 1].max())
    ax.set_ylim(bottom, top)
    clipped = (sph["P1"] < bottom) | (sph["P1"] > top)
    if np.any(clipped):
        k = np.flatnonzero(clipped)
        ax.text(0.01, 0.03, "raw SPH off the scale: " + ", ".join(
            f"{sph['P1'][i] / 1000:.0f} kPa at {sph['t'][i]:.3f} s" for i in k[:4]),
            transform=ax.transAxes, fontsize=7, color="tab:blue")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("P1 [Pa]")
    ax.set_title(f"SPHERIC Test 2: pressure P1 (SPH at x = 0.8245 + {args.p_offset:g} h, "
                 f"Shepard)", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(out / "spheric_pressure.png", dpi=80)
    plt.close(fig)


def fmt_t(v):
    return "never" if v is None else f"{v:.3f} s"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--dp", type=float, default=0.02, help="particle spacing (m)")
    p.add_argument("--gencase", default=str(SOURCE_DIR / "build/release/gencase/gencase"))
    p.add_argument("--solver", default=str(SOURCE_DIR / "build/release/solver/solver"))
    p.add_argument("--work", required=True, help="folder for the case copy and the run dir")
    p.add_argument("--out", required=True, help="folder for the CSV file and the plots")
    p.add_argument("--case", default=str(DEFAULT_CASE))
    p.add_argument("--reference", default=str(DEFAULT_REFERENCE),
                   help="folder with water_level.tsv and pressure.tsv")
    p.add_argument("--tmax", type=float, default=1.5, help="simulated time, s")
    p.add_argument("--tout", type=float, default=0.005, help="time between parts, s")
    p.add_argument("--threads", type=int, default=1, help="solver threads (0 = all cores)")
    p.add_argument("--reuse", action="store_true",
                   help="read the finished run already in WORK instead of running")
    p.add_argument("--p-offset", type=float, default=0.5,
                   help="P1 point moved this many h into the water (+x)")
    p.add_argument("--p-filter", type=float, default=0.025,
                   help="width of the centred moving average applied to P1, s")
    p.add_argument("--arrival-level", type=float, default=0.02,
                   help="water height that marks the arrival of the front, m")
    p.add_argument("--arrival-tol", type=float, default=0.1,
                   help="largest |t_sph - t_exp| of the H3, H2, H1 arrivals, s")
    p.add_argument("--h-rms-max", type=float, default=0.05,
                   help="largest RMS of H_sph - H_exp at each gauge, m")
    p.add_argument("--h4min-tol", type=float, default=0.05,
                   help="largest |H4min_sph - H4min_exp|, m")
    p.add_argument("--p-peak-ratio", type=float, nargs=2, default=[0.5, 2.0],
                   metavar=("LO", "HI"),
                   help="allowed range of filtered P1 peak SPH / experiment")
    p.add_argument("--p-peak-time-tol", type=float, default=0.1,
                   help="largest |t_peak_sph - t_peak_exp| of the filtered P1, s")
    p.add_argument("--max-lost", type=float, default=0.01,
                   help="largest fraction of the fluid particles that may leave the run")
    args = p.parse_args()

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    dp = args.dp
    failures = []
    try:
        ref = Path(args.reference)
        wl, pr = read_tsv(ref / "water_level.tsv"), read_tsv(ref / "pressure.tsv")
        run_dir = run_case(args, dp)
        info = json.loads((run_dir / "run.json").read_text())
        t0 = time.time()
        sph, facts = measure(run_dir, args.p_offset)
        print(f"[dp {dp:g}] measured {facts['parts']} parts in {time.time() - t0:.0f} s")
        r = compare(sph, wl, pr, args)
    except RunError as e:
        print(f"FAIL: {e}", file=sys.stderr)
        return 2
    csv_path = write_csv(out, dp, sph, r)
    plot(out, dp, sph, wl, pr, r, args, facts)

    tag = f"[dp {dp:g}]"
    print(f"{tag} {info['particles']} particles ({facts['fluid']} fluid), {info['steps']} steps "
          f"to t = {info['sim_time']:.4f} s, {info['wall_seconds']:.0f} s wall, "
          f"{info['threads']} threads, kernel {info['kernel']}, {info['viscosity']} viscosity, "
          f"{info['density_diffusion']} diffusion, {info['integrator']}; "
          f"excluded {info.get('excluded', {})}")
    print(f"{tag} h = {facts['h']:.6g} m, B = {facts['b']:.6g} Pa; fluid density range over "
          f"the parts {facts['rho_min']:.1f} to {facts['rho_max']:.1f} kg/m^3; P1 point "
          f"({facts['p1_point'][0]:.4f}, {facts['p1_point'][1]}, {facts['p1_point'][2]})")
    if facts["lost"]:
        t_lost, n_lost = facts["lost"][-1]
        print(f"{tag} fluid particles missing from the parts: first at t = "
              f"{facts['lost'][0][0]:.3f} s, {n_lost} ({n_lost / facts['fluid']:.2%} of the "
              f"fluid) at t = {t_lost:.3f} s (allowed {args.max_lost:.1%})")
        for side, (n, t0) in excluded_summary(run_dir).items():
            print(f"{tag}   excluded {side}: {n} (first at t = {t0:.3f} s)")
        if n_lost > args.max_lost * facts["fluid"]:
            failures.append(f"{n_lost / facts['fluid']:.2%} of the fluid particles lost "
                            f"(allowed {args.max_lost:.1%})")
    if facts["walls_known"]:
        n_ids, (n_max, t_max) = len(facts["inside_ids"]), facts["inside_max"]
        n_deep = len(facts["deep_ids"])
        print(f"{tag} fluid particles inside the walls (in a boundary particle's lattice cell): "
              + ("none in any part" if not n_ids else
                 f"first at t = {facts['inside_first']:.3f} s, at most {n_max} at once (t = "
                 f"{t_max:.3f} s), {n_ids} distinct ({n_ids / facts['fluid']:.2%} of the fluid), "
                 f"{n_deep} of them past the centres of the first layer"))
    if facts["nonfinite"]:
        failures.append(f"non-finite fluid positions/densities in parts: {facts['nonfinite'][:5]}")
    print(f"{tag} H4 at t = 0: SPH {r['h4_0'][0]:.3f} m (water volume per area "
          f"{sph['H4vol'][0]:.3f} m), experiment {r['h4_0'][1]:.3f} m")
    print(f"{tag} arrival (first H > {args.arrival_level:g} m):   SPH      experiment  diff")
    for g, (ts, te) in r["arrival"].items():
        diff = None if ts is None or te is None else ts - te
        print(f"{tag}   {g}                              {fmt_t(ts):>8}  {fmt_t(te):>8}  "
              + ("-" if diff is None else f"{diff:+.3f} s"))
        if diff is None:
            failures.append(f"{g}: no arrival (SPH {fmt_t(ts)}, experiment {fmt_t(te)})")
        elif abs(diff) > args.arrival_tol:
            failures.append(f"{g} arrival off by {diff:+.3f} s (allowed {args.arrival_tol} s)")
    for g, (ts, tv, te) in r["arrival_alt"].items():
        print(f"{tag}   (sensitivity) {g}: first H > {ARRIVAL_LEVEL_ALT:g} m SPH {fmt_t(ts)}, "
              f"experiment {fmt_t(te)}; first volume per area > {args.arrival_level:g} m SPH "
              f"{fmt_t(tv)}")
    (hs, ths), (he, the) = r["h4min"]
    print(f"{tag} H4 minimum: SPH {hs:.3f} m at {ths:.3f} s, experiment {he:.3f} m at "
          f"{the:.3f} s (diff {hs - he:+.3f} m)")
    if ths > args.tmax - 2.5 * args.tout and the > args.tmax - 2.5 * args.tout:
        i_all = int(np.argmin(wl[:, 4]))
        print(f"{tag}   both minima are at the end of the window, so this compares the level at "
              f"t = {args.tmax:g} s: the experiment's minimum is {wl[i_all, 4]:.3f} m at "
              f"{wl[i_all, 0]:.2f} s (raise --tmax to reach it)")
    if abs(hs - he) > args.h4min_tol:
        failures.append(f"H4 minimum off by {hs - he:+.3f} m (allowed {args.h4min_tol} m)")
    print(f"{tag} RMS(H_sph - H_exp), 0 to {args.tmax:g} s: " +
          ", ".join(f"{g} {v:.4f} m" for g, v in r["rms"].items()) +
          f" (threshold {args.h_rms_max} m)")
    print(f"{tag}   (for comparison) RMS(H_vol - H_exp): " +
          ", ".join(f"{g} {v:.4f} m" for g, v in r["rms_vol"].items()))
    for g, v in r["rms"].items():
        if v > args.h_rms_max:
            failures.append(f"{g} RMS {v:.4f} m > {args.h_rms_max} m")
    (ps, tps), (pe, tpe) = r["p1_peak"]
    (psr, tpsr), (per, tper) = r["p1_peak_raw"]
    print(f"{tag} P1 peak, {1000 * args.p_filter:g} ms centred moving average: SPH {ps:.0f} Pa "
          f"at {tps:.3f} s, experiment {pe:.0f} Pa at {tpe:.3f} s (ratio {ps / pe:.2f}, "
          f"dt {tps - tpe:+.3f} s)")
    print(f"{tag} P1 peak, unfiltered: SPH {psr:.0f} Pa at {tpsr:.3f} s (parts every "
          f"{1000 * args.tout:g} ms), experiment {per:.0f} Pa at {tper:.3f} s")
    print(f"{tag} P1 kernel sum at the point, median over t > 0.45 s: "
          f"{median_after(sph['t'], sph['phi_P1'], 0.45):.2f}; minimum SPH P1 {sph['P1'].min():.0f} Pa "
          f"at {sph['t'][np.argmin(sph['P1'])]:.3f} s")
    for (name, ox, oz), ((pf, tf), (praw, traw), phi) in zip(P1_VARIANTS,
                                                             r["p1_variants"].values()):
        print(f"{tag}   (sensitivity) P1 point moved {ox:g} h into the water and {oz:g} h up: "
              f"filtered peak {pf:.0f} Pa at {tf:.3f} s, unfiltered {praw:.0f} Pa at "
              f"{traw:.3f} s, median kernel sum {phi:.2f}")
    lo, hi = args.p_peak_ratio
    if not lo <= ps / pe <= hi:
        failures.append(f"filtered P1 peak ratio {ps / pe:.2f} outside [{lo}, {hi}]")
    if abs(tps - tpe) > args.p_peak_time_tol:
        failures.append(f"filtered P1 peak time off by {tps - tpe:+.3f} s "
                        f"(allowed {args.p_peak_time_tol} s)")
    print(f"wrote {csv_path}, {out}/spheric_heights.png, {out}/spheric_pressure.png")
    for f in failures:
        print(f"FAIL: {f}", file=sys.stderr)
    if not failures:
        print("PASS")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
