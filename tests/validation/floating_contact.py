#!/usr/bin/python3
"""DEM contact of floating bodies (RigidAlgorithm 2) against closed forms, in air.

Runs gencase and the solver on a contact case (tests/validation/cases/contact_*2d_Def.xml),
with the bodies' rows every --row-dt seconds (--floating-dt), then checks one scenario:

- bounce: a block dropped on the bed. The restitution of the first impact, the rebound speed
  over the impact speed (the last row before the contact force appears and the first after it
  is gone; the rows are 0.5 ms apart, in which gravity changes the speed by 0.3 % of the
  impact's), within --tol of the materials' coefficient (the mean of the two). The model is
  made to give it exactly for one contact; the block's bottom is many particle contacts at
  once, which share the block's mass.
- slide: a block on a slope steeper than its friction angle (gravity tilted by theta). Its
  acceleration along the slope, from a straight-line fit of its velocity over the second half
  of the run, within --tol (relative) of g (sin theta - mu cos theta).
- stick: a block on a slope below its friction angle. Its displacement over the run below
  --tol in dp: the friction's damper lets a held body creep at g sin(theta) dt M / m_t
  (docs/DESIGN.md, "Contact"); the run's figure is printed with that bound.
- rest: every body of a stack: the largest displacement of a centre from where it is at
  --settle s to the end, in dp, below --tol (the bodies settle on the contacts' overlaps first).

Writes OUT/NAME.csv (the bodies' series) and OUT/NAME.png. Exits 1 if the check fails, 2 if the
run fails.
"""

import argparse
import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts/pylib"))
from runs import RunError, case_time_max, run_or_reuse  # noqa: E402


def read_series(path: Path):
    lines = path.read_text().splitlines()
    names = lines[0].split(";")
    data = np.array([[float(v) for v in line.split(";")] for line in lines[1:] if line])
    return {n: data[:, k] for k, n in enumerate(names)}


def case_values(run_dir: Path):
    root = ET.parse(run_dir / "case.xml").getroot()
    g = root.find(".//constantsdef/gravity")
    gravity = np.array([float(g.get(c, 0.0)) for c in "xyz"])
    dp = float(root.find(".//geometry/definition").get("dp"))
    props = {}
    for p in root.iter("property"):
        if p.find("Restitution_Coefficient") is not None:
            props[p.get("name")] = (float(p.find("Restitution_Coefficient").get("value")),
                                    float(p.find("Kfric").get("value")))
    links = [props[link.get("property")] for link in root.iter("link")]
    bodies = [props[f.get("property")] for f in root.iter("floating")]
    return gravity, dp, bodies, links


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--case", required=True)
    p.add_argument("--scenario", choices=("bounce", "slide", "stick", "rest"), required=True)
    p.add_argument("--tol", type=float, required=True)
    p.add_argument("--settle", type=float, default=0.2, help="rest: settling time (s)")
    p.add_argument("--row-dt", type=float, default=0.0005)
    p.add_argument("--gencase", required=True)
    p.add_argument("--solver", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--rerun", action="store_true")
    args = p.parse_args()

    case = Path(args.case)
    name = case.name.removesuffix(".xml").removesuffix("_Def")
    run_dir = Path(args.work) / name
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    try:
        run_or_reuse(case, run_dir, args.gencase, args.solver, args.threads, case_time_max(case),
                     args.rerun, ["--floating-dt", repr(args.row_dt)])
        series = {f.stem: read_series(f) for f in sorted((run_dir / "floating").glob("mk*.csv"))}
        if not series:
            raise RunError(f"{run_dir}/floating holds no body series")
    except RunError as e:
        print(f"FAIL: {e}", file=sys.stderr)
        return 2
    gravity, dp, bodies, links = case_values(run_dir)
    first = next(iter(series.values()))
    ok = True

    if args.scenario == "bounce":
        e_case = 0.5 * (bodies[0][0] + links[0][0])
        t, vz, contact = first["time"], first["vz"], first["cfz"]
        k0 = int(np.argmax(contact != 0))
        k1 = k0 + int(np.argmax(contact[k0:] == 0))
        if contact[k0] == 0 or k1 == k0:
            print("FAIL: no complete impact in the run")
            return 1
        e = -vz[k1] / vz[k0 - 1]
        print(f"[{name}] impact at t {t[k0]:.4f} s, speed {vz[k0 - 1]:.4f} -> {vz[k1]:.4f} m/s: "
              f"restitution {e:.4f} against the materials' {e_case:.4f} (tolerance {args.tol:g})")
        ok = abs(e - e_case) <= args.tol
    elif args.scenario in ("slide", "stick"):
        g = float(np.linalg.norm(gravity))
        theta = math.atan2(gravity[0], -gravity[2])
        mu = 0.5 * (bodies[0][1] + links[0][1])
        t, x, vx = first["time"], first["cx"], first["vx"]
        if args.scenario == "slide":
            half = t >= t[-1] / 2
            a = np.polyfit(t[half], vx[half], 1)[0]
            a_theory = g * (math.sin(theta) - mu * math.cos(theta))
            err = (a - a_theory) / a_theory
            print(f"[{name}] slope {math.degrees(theta):.1f} deg, mu {mu:g}: acceleration "
                  f"{a:.5f} m/s^2 against g (sin - mu cos) = {a_theory:.5f} ({100 * err:+.3f} %, "
                  f"tolerance {100 * args.tol:g} %)")
            ok = abs(err) <= args.tol
        else:
            moved = abs(x[-1] - x[0]) / dp
            print(f"[{name}] slope {math.degrees(theta):.1f} deg below the friction angle "
                  f"{math.degrees(math.atan(mu)):.1f} deg: moved {moved:.4f} dp in {t[-1]:.3g} s "
                  f"(creep {abs(vx[-1]):.3g} m/s; limit {args.tol:g} dp)")
            ok = moved <= args.tol
    else:
        worst = 0.0
        for body, s in series.items():
            settled = s["time"] >= args.settle
            c = np.stack([s["cx"][settled], s["cy"][settled], s["cz"][settled]], axis=1)
            moved = float(np.max(np.linalg.norm(c - c[0], axis=1))) / dp
            print(f"[{name}] {body}: largest displacement after t {args.settle:g} s "
                  f"{moved:.2e} dp")
            worst = max(worst, moved)
        ok = worst <= args.tol
        print(f"[{name}] at rest: worst {worst:.2e} dp (limit {args.tol:g} dp)")

    with open(out / f"{name}.csv", "w") as f:
        f.write("body;time;cx;cz;vx;vz;cfx;cfz\n")
        for body, s in series.items():
            for k in range(len(s["time"])):
                f.write(f"{body};{s['time'][k]:.6g};{s['cx'][k]:.9g};{s['cz'][k]:.9g};"
                        f"{s['vx'][k]:.6g};{s['vz'][k]:.6g};{s['cfx'][k]:.6g};{s['cfz'][k]:.6g}\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4))
        for body, s in series.items():
            ax.plot(s["time"], s["vx"], label=f"{body} vx")
            ax.plot(s["time"], s["vz"], label=f"{body} vz")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("m/s")
        ax.set_title(f"{name} ({args.scenario})")
        ax.legend()
        fig.tight_layout()
        fig.savefig(out / f"{name}.png", dpi=120)
    except ImportError:
        print("matplotlib missing: no plot")
    if not ok:
        print("FAIL")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
