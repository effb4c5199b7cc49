#!/usr/bin/python3
"""Run time against error: the 2D dam break (Martin & Moyce geometry, cases/dambreak2d) or the 2D
still-water tank (cases/still_water_2d) at a ladder of dp for the main option sets, one CSV row
per run and the Pareto picture.

Each option set changes one thing from the case's own options (Symplectic, Wendland,
Fourtakas density diffusion 0.1, artificial viscosity, DBC): Verlet (VerletSteps 40, the
default); Verlet with an Euler step every 10 steps (VerletSteps 10); cubic spline; no density
diffusion; Molteni-Colagrossi; mDBC.

- dambreak2d: tests/validation/dambreak2d.py runs gencase and the solver and measures the surge
  front against the experiment; the error is the RMS of the relative error of x/a over the data
  points (column front_rms_error).
- still_water_2d: tests/validation/still_water.py runs the tank for 2 s and averages the
  pressure around probes at 25, 50 and 75 % depth on the centre line in the last part; the
  error is the RMS over the three probes of (P_sph - rho0 g d) / (rho0 g d) (column
  pressure_rms_error), and the largest fluid speed at 2 s over sqrt(g H) goes in a last column.

The CSV (OUT/runtime_error.csv, or OUT/runtime_error_still_water_2d.csv): case, options, dp,
particles, steps, wall seconds, ns per particle-step, error. The plot (the same name, .png):
error against wall time, log-log, one line per option set.

    /usr/bin/python3 studies/runtime_error.py --gencase G --solver S --out OUT --dp 0.04 0.02 0.01 0.005
    /usr/bin/python3 studies/runtime_error.py --case still_water_2d --gencase G --solver S --out OUT
"""
import argparse
import csv
import json
import math
import pathlib
import re
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "scripts/pylib"))
from runs import put_parameter, write_case  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
SOURCE = HERE.parent
CASES = {
    "dambreak2d": ("front_rms_error", "surge front RMS relative error", "2D dam break"),
    "still_water_2d": ("pressure_rms_error", "probe pressure RMS relative error", "2D still water"),
}
OPTION_SETS = {
    "symplectic-wendland-fourtakas": {},
    "verlet": {"StepAlgorithm": "1"},
    "verlet-10": {"StepAlgorithm": "1", "VerletSteps": "10"},
    "cubic": {"Kernel": "1"},
    "no-diffusion": {"DensityDT": "0"},
    "molteni": {"DensityDT": "1"},
    "mdbc": {"Boundary": "2"},
}


def with_options(text, overrides):
    for key, value in overrides.items():
        text = put_parameter(text, key, value)
    return text


def run_json_row(case_name, dp, run_json, error):
    j = json.loads(run_json.read_text())
    return [case_name, "", dp, j["particles"], j["steps"], round(j["wall_seconds"], 2),
            round(j["ns_per_particle_step"], 1), error]


def run_dambreak(a, work, case, dp):
    cmd = ["/usr/bin/python3", str(SOURCE / "tests/validation/dambreak2d.py"), "--case", str(case),
           "--gencase", a.gencase, "--solver", a.solver, "--dp", str(dp), "--threads", str(a.threads),
           "--work", str(work), "--out", str(work / "out"), "--rms-max", "10"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    m = re.search(r"\[dp [^\]]+\] RMS relative error ([0-9.]+)%", r.stdout)
    run_json = work / ("dambreak2d_dp%g" % dp) / "run.json"
    if r.returncode != 0 or not m or not run_json.exists():
        print(r.stdout[-2000:], r.stderr[-2000:])
        return ["dambreak2d", "", dp, "", "", "", "", "failed"]
    return run_json_row("dambreak2d", dp, run_json, float(m.group(1)) / 100)


def run_still_water(a, work, case, dp):
    """still_water.py on a copy of the case at dp, with limits it cannot fail on: the figures are
    recorded, not judged, here."""
    name = "still_water_2d_dp%g" % dp
    case_dp = work / (name + "_Def.xml")
    write_case(case, dp, case_dp)
    out = work / "out" / name
    cmd = ["/usr/bin/python3", str(SOURCE / "tests/validation/still_water.py"), "--case", str(case_dp),
           "--gencase", a.gencase, "--solver", a.solver, "--threads", str(a.threads),
           "--work", str(work), "--out", str(out), "--speed-frac", "10", "--pressure-tol", "10"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    m = re.search(r"max fluid speed in the last part \(t = [0-9.]+ s\): [0-9.]+ m/s = ([0-9.]+)% sqrt", r.stdout)
    probes = out / (name + "_probes.csv")
    run_json = work / name / "run.json"
    if r.returncode != 0 or not m or not probes.exists() or not run_json.exists():
        print(r.stdout[-2000:], r.stderr[-2000:])
        return ["still_water_2d", "", dp, "", "", "", "", "failed", ""]
    with open(probes) as f:
        errors = [float(rec["rel_err"]) for rec in csv.DictReader(f)]
    if len(errors) != 3:
        print(r.stdout[-2000:])
        return ["still_water_2d", "", dp, "", "", "", "", "failed", ""]
    return run_json_row("still_water_2d", dp, run_json, round(math.sqrt(sum(e * e for e in errors) / 3), 5)) + \
        [float(m.group(1)) / 100]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--gencase", default=str(SOURCE / "build/release/gencase/gencase"))
    p.add_argument("--solver", default=str(SOURCE / "build/release/solver/solver"))
    p.add_argument("--case", choices=list(CASES), default="dambreak2d")
    p.add_argument("--out", required=True)
    p.add_argument("--work", default=None, help="run folders (default OUT/work)")
    p.add_argument("--dp", type=float, nargs="+", default=[0.04, 0.02, 0.01, 0.005])
    p.add_argument("--sets", nargs="+", default=list(OPTION_SETS), choices=list(OPTION_SETS))
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--plot-only", default=None, metavar="CSV",
                   help="draw OUT/runtime_error.png from an existing CSV (e.g. runs of several calls joined)")
    a = p.parse_args()
    out = pathlib.Path(a.out)
    work = pathlib.Path(a.work) if a.work else out / "work"
    out.mkdir(parents=True, exist_ok=True)
    base = (SOURCE / "cases" / a.case / (a.case + "_Def.xml")).read_text()
    stem = "runtime_error" if a.case == "dambreak2d" else "runtime_error_" + a.case
    rows = []
    if a.plot_only:
        with open(a.plot_only) as f:
            for r in list(csv.reader(f))[1:]:
                rows.append(r[:2] + [float(r[2])] + ([int(r[3]), int(r[4]), float(r[5]), float(r[6]), float(r[7])]
                                                     if r[7] != "failed" else r[3:7] + ["failed"]) + r[8:])
        a.sets = [s for s in OPTION_SETS if any(r[1] == s for r in rows)]
    for name in ([] if a.plot_only else a.sets):
        case = work / name / (a.case + "_Def.xml")
        case.parent.mkdir(parents=True, exist_ok=True)
        case.write_text(with_options(base, OPTION_SETS[name]))
        for dp in a.dp:
            row = run_dambreak(a, work / name, case, dp) if a.case == "dambreak2d" else \
                run_still_water(a, work / name, case, dp)
            row[1] = name
            rows.append(row)
            print(",".join(str(x) for x in row), flush=True)
    column, label, title = CASES[a.case]
    table = out / (stem + (".csv" if not a.plot_only else "_plotted.csv"))
    with open(table, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["case", "options", "dp", "particles", "steps", "wall_s", "ns_per_particle_step", column]
                   + (["speed_end_over_sqrt_gH"] if a.case == "still_water_2d" else []))
        w.writerows(rows)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for name in a.sets:
        pts = [(r[5], r[7]) for r in rows if r[1] == name and r[7] != "failed"]
        if pts:
            ax.plot([x for x, _ in pts], [y for _, y in pts], "o-", label=name)
            for (x, y), r in zip(pts, [r for r in rows if r[1] == name and r[7] != "failed"]):
                ax.annotate("%g" % r[2], (x, y), fontsize=7, xytext=(3, 3), textcoords="offset points")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time [s] (%d threads)" % a.threads)
    ax.set_ylabel(label)
    ax.set_title(title + ": error against run time (labels: dp)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / (stem + ".png"), dpi=110)
    print("wrote %s and %s" % (table, out / (stem + ".png")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
