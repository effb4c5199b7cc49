#!/usr/bin/python3
"""A floating box in flap-made waves (Hadzic et al. 2005): probes, heave, roll and sway against the experiment.

Runs gencase and the solver on cases/floating_waves2d at each --dp (or reuses a finished run
of the same case in WORK), then compares with cases/floating_waves2d/reference/experiment.tsv:

- wave probes 1 and 2 (x = 1.16 and 2.66 m): the solver's water level at the gauge minus its
  level at t = 0;
- heave and sway: the body centre's z and x displacement since the experiment's record of the
  body begins (6.3 s), in both series: the record starts there near zero (-0.15 mm, 1.95 mm)
  while the water at the box already stands about 4 mm up (probe 2), so its zero is the box's
  position then; ours also starts from the lattice's nearest position to the box (a few mm off
  its draft) and settles within about a second, which a displacement from t = 0 would count;
- roll, counterclockwise positive with x along the flume and z up (the experiment's sign): the
  negative of the solver's pitch (a right-handed turn about +y, clockwise in that picture).

The solver's series are interpolated linearly at the experiment's times (the experiment's own
windows: probe 1 3-10 s, probe 2 5-9.8 s, the body 6.3-8.1 s) and the RMS of the difference is
taken. The body's case is moved with dp so that its particles tile the experiment's box
(README of the case). Exits non-zero when, at any dp, a probe's RMS exceeds --wave-rms-frac of
that probe's measured range (crest to trough), or a body motion's RMS exceeds --body-rms-frac
of its measured range. Writes OUT/floating_waves.csv (one row per dp and signal) and
OUT/floating_waves.png.
"""
import argparse
import shutil
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

SOURCE_DIR = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(SOURCE_DIR / "scripts/pylib"))
from runs import RunError, case_time_max, move_body_box, read_series_csv, run_or_reuse, water_lost  # noqa: E402

CASE = SOURCE_DIR / "cases/floating_waves2d/floating_waves2d_Def.xml"
SIGNALS = ("probe1", "probe2", "heave", "roll", "sway")
UNITS = {"probe1": "m", "probe2": "m", "heave": "m", "roll": "deg", "sway": "m"}
# The experiment's box: lower-left corner and size (m), from the case's README.
BOX_CORNER, BOX_SIZE = (2.06, 0.37), (0.10, 0.05)


def read_experiment(path: Path):
    """The five (time, value) columns of experiment.tsv, each cut where its column ends."""
    lines = path.read_text().splitlines()[2:]
    cols = [[] for _ in range(10)]
    for line in lines:
        fields = line.split("\t")
        for i in range(10):
            if i < len(fields) and fields[i].strip():
                cols[i].append(float(fields[i]))
    out = {}
    for k, name in enumerate(SIGNALS):
        t, v = np.array(cols[2 * k]), np.array(cols[2 * k + 1])
        if len(t) != len(v) or len(t) < 10:
            raise RunError(f"{path}: column pair {k + 1} ({name}) has {len(t)} times and {len(v)} values")
        out[name] = (t, v)
    return out


def case_at(dp: float, dest: Path) -> Path:
    """The case at dp, written to dest/floating_waves2d_Def.xml with the motion file beside it: dp
    set and the body's box moved so that its particles' centres run from the experiment's
    corner + dp (the water's particles tile from dp/2 off the walls' lattice planes)."""
    parser = ET.XMLParser(target=ET.TreeBuilder(insert_comments=True))
    tree = ET.parse(CASE, parser)
    root = tree.getroot()
    root.find("casedef/geometry/definition").set("dp", repr(dp))
    for n_dp in (BOX_SIZE[0] / dp, BOX_SIZE[1] / dp):
        if abs(n_dp - round(n_dp)) > 1e-9:
            raise RunError(f"dp {dp:g} does not divide the box ({BOX_SIZE[0]:g} x {BOX_SIZE[1]:g} m): "
                           "its particles could not tile it")
    move_body_box(root, CASE, (BOX_CORNER[0] + dp, BOX_CORNER[1] + dp), (BOX_SIZE[0] - dp, BOX_SIZE[1] - dp))
    dest.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(CASE.parent / "flap_angle.dat", dest / "flap_angle.dat")
    path = dest / CASE.name
    path.write_bytes(ET.tostring(root, encoding="unicode").encode())
    return path


def solver_series(run_dir: Path):
    """Each signal of the run as (time, value), in the experiment's conventions (heave and sway
    as positions: main() takes their displacements)."""
    out = {}
    for probe in ("probe1", "probe2"):
        g = read_series_csv(run_dir / "gauges" / f"{probe}.csv", ",")
        ok = np.isfinite(g["swlz"])
        out[probe] = (g["time"][ok], g["swlz"][ok] - g["swlz"][0])
    bodies = sorted((run_dir / "floating").glob("mk*.csv"))
    if len(bodies) != 1:
        raise RunError(f"{run_dir}/floating holds {len(bodies)} body series, not 1")
    s = read_series_csv(bodies[0], ";")
    out["heave"] = (s["time"], s["cz"])
    out["sway"] = (s["time"], s["cx"])
    out["roll"] = (s["time"], -s["pitch"])
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--dp", type=float, nargs="+", default=[0.0125, 0.01])
    p.add_argument("--gencase", required=True)
    p.add_argument("--solver", required=True)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--work", required=True, help="folder for the run dirs")
    p.add_argument("--out", required=True, help="folder for the plot and the CSV")
    p.add_argument("--wave-rms-frac", type=float, default=0.2,
                   help="largest probe RMS as a fraction of the measured crest-to-trough range")
    p.add_argument("--body-rms-frac", type=float, default=0.25,
                   help="largest heave, roll or sway RMS as a fraction of the measured range")
    p.add_argument("--max-lost", type=float, default=0.01, help="largest fraction of fluid excluded")
    p.add_argument("--rerun", action="store_true", help="run even if a current run exists")
    args = p.parse_args()

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    try:
        exp = read_experiment(CASE.parent / "reference/experiment.tsv")
        tmax = case_time_max(CASE)
        runs = {}
        for dp in args.dp:
            dest = Path(args.work) / f"dp{dp:g}"
            case = case_at(dp, dest / "case")
            run_dir = run_or_reuse(case, dest / "run", args.gencase, args.solver, args.threads, tmax,
                                   args.rerun, ["--floating-dt", "0.01"])
            lost = water_lost(run_dir, args.max_lost)
            if lost:
                print(lost)
            runs[dp] = solver_series(run_dir)
    except (RunError, OSError, ValueError) as e:
        print(f"FAIL: {e}", file=sys.stderr)
        return 2
    for name in ("heave", "sway"):  # displacements since the record's first time, in both
        te, ve = exp[name]
        exp[name] = (te, ve - ve[0])
        for series in runs.values():
            ts, vs = series[name]
            series[name] = (ts, vs - np.interp(te[0], ts, vs))

    failures = []
    rows = []
    for dp, series in runs.items():
        parts = []
        for name in SIGNALS:
            te, ve = exp[name]
            ts, vs = series[name]
            if ts[-1] < te[-1] - 1e-9:
                failures.append(f"dp {dp:g}: the run ends at {ts[-1]:.3g} s, before the experiment's {name} ({te[-1]:.3g} s)")
                continue
            rms = float(np.sqrt(np.mean((np.interp(te, ts, vs) - ve) ** 2)))
            span = float(ve.max() - ve.min())
            frac = args.wave_rms_frac if name.startswith("probe") else args.body_rms_frac
            rows.append((dp, name, rms, span, rms / span, frac))
            scale = 1000 if UNITS[name] == "m" else 1
            unit = "mm" if UNITS[name] == "m" else "deg"
            parts.append(f"{name} {rms * scale:.2f} {unit} ({rms / span:.1%} of {span * scale:.3g})")
            if rms > frac * span:
                failures.append(f"dp {dp:g}: {name} RMS {rms * scale:.3g} {unit} is {rms / span:.1%} of the measured "
                                f"range, limit {frac:.0%}")
        print(f"[floating_waves2d] dp {dp:g}: RMS " + "; ".join(parts))

    with open(out / "floating_waves.csv", "w") as f:
        f.write("dp;signal;rms;measured_range;rms_over_range;limit_over_range\n")
        for r in rows:
            f.write(";".join(f"{x:.6g}" if isinstance(x, float) else str(x) for x in r) + "\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(len(SIGNALS), 1, figsize=(8, 12))
        for ax, name in zip(axes, SIGNALS):
            te, ve = exp[name]
            lo, hi = te[0] - 0.3, te[-1] + 0.3
            ax.plot(te, ve, "k.", ms=3, label="experiment")
            for dp, series in runs.items():
                ts, vs = series[name]
                m = (ts >= lo) & (ts <= hi)
                ax.plot(ts[m], vs[m], lw=1, label=f"dp {dp:g}")
            ax.set_ylabel(f"{name} ({UNITS[name]})")
            ax.set_xlim(lo, hi)
        axes[0].legend(fontsize=8)
        axes[-1].set_xlabel("t (s)")
        fig.suptitle("Floating box in flap waves (Hadzic et al. 2005)")
        fig.tight_layout()
        fig.savefig(out / "floating_waves.png", dpi=110)
    except ImportError:
        print("matplotlib missing: no plot")
    for line in failures:
        print("FAIL: " + line)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
