#!/usr/bin/python3
"""Free heave decay of a floating box: its damped period and damping against linear theory.

Runs gencase and the solver on tests/validation/cases/floating_heave2d_Def.xml at each --dp
(or reuses a finished run of the same case in WORK): a 2D box 0.2 x 0.1 m of relative density
0.5 in water 0.4 m deep, released 0.02-0.03 m above its Archimedes position in a tank whose ends
absorb the waves it radiates. From the body centre's z (rows every 5 ms):

- the equilibrium z_eq: the mean over the last --rest seconds, when the body is at rest;
- the extrema: the release (at rest, so an extremum) and the local extrema after it, as long as
  their distance a_k from z_eq is above --min-amp of the release's (below it the heave is the
  water's sloshing and noise, not the decay);
- the damped period T_d: twice the mean time between successive extrema;
- the logarithmic decrement d = 2 mean ln(a_k / a_(k+1)) (half periods, doubled), and the
  damping ratio zeta = d / sqrt(4 pi^2 + d^2);
- linear theory for a body of mass M and waterplane width B: C = rho g B (the heave stiffness
  per metre), T_n = T_d sqrt(1 - zeta^2) = 2 pi sqrt((M + A33) / C), so the added mass
  A33 = C (T_n / 2 pi)^2 - M.

The added mass is taken from the finest run (the literature's coefficients for a rectangle
come from potential flow at one frequency each; the finest run is the same body at its own
frequency): linear theory with that A33 and each run's zeta predicts each run's T_d, and the
test passes when every run's T_d is within --period-tol of it and zeta is in (0, 0.5). The box
moves with dp so that its particles tile 0.2 x 0.1 m (mass 10 kg per metre). Writes
OUT/floating_heave.csv and OUT/floating_heave.png.
"""
import argparse
import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

SOURCE_DIR = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(SOURCE_DIR / "scripts/pylib"))
from runs import RunError, case_time_max, move_body_box, read_series_csv, run_or_reuse  # noqa: E402

CASE = SOURCE_DIR / "tests/validation/cases/floating_heave2d_Def.xml"
RHO, G = 1000.0, 9.81
BOX_X0, BOX_W, BOX_H = 1.9, 0.2, 0.1  # the box's left edge and size (m)
BOTTOM_START = 0.37  # the box's bottom at release with the water's top at 0.4 (m): see case_at


def case_at(dp: float, dest: Path) -> Path:
    """The case at dp with the body's box moved so that its particles tile the box: the water's
    particles tile from -dp/2, so its top is 0.4 - dp/2 + dp = 0.4 + dp/2 and the box's bottom
    0.05 below that (its draft) plus 0.02 (the release height), its first centre dp/2 above."""
    for n in (BOX_W / dp, BOX_H / dp):
        if abs(n - round(n)) > 1e-9:
            raise RunError(f"dp {dp:g} does not divide the box ({BOX_W:g} x {BOX_H:g} m)")
    parser = ET.XMLParser(target=ET.TreeBuilder(insert_comments=True))
    root = ET.parse(CASE, parser).getroot()
    root.find("casedef/geometry/definition").set("dp", repr(dp))
    walls = [b for b in root.iter("drawbox") if b.find("layers") is not None]
    move_body_box(root, CASE, (BOX_X0 + dp / 2 + dp / 2, BOTTOM_START + dp), (BOX_W - dp, BOX_H - dp))
    for w in walls:  # one dp outside the water's particles
        w.find("point").set("x", repr(-dp))
        w.find("point").set("z", repr(-dp))
        w.find("size").set("x", repr(4 + 2 * dp))
    dest.mkdir(parents=True, exist_ok=True)
    path = dest / CASE.name
    path.write_bytes(ET.tostring(root, encoding="unicode").encode())
    return path


def extrema(t, z, z_eq, min_amp):
    """The release and the local extrema of z after it (each refined by the parabola through it
    and its neighbours) while |z - z_eq| stays above min_amp of the release's."""
    out = [(float(t[0]), float(z[0]))]
    limit = min_amp * abs(z[0] - z_eq)
    dz = np.diff(z)
    for i in range(1, len(z) - 1):
        if dz[i - 1] * dz[i] < 0:
            a, b, c = z[i - 1], z[i], z[i + 1]
            den = a - 2 * b + c
            shift = 0.5 * (a - c) / den if den != 0 else 0.0
            value = b - 0.25 * (a - c) * shift
            if abs(value - z_eq) < limit:
                break
            out.append((float(t[i] + shift * (t[i + 1] - t[i])), float(value)))
    return out


def decay(t, z, rest, min_amp):
    z_eq = float(np.mean(z[t >= t[-1] - rest]))
    ext = extrema(t, z, z_eq, min_amp)
    if len(ext) < 3:
        raise RunError(f"only {len(ext)} extrema above {min_amp:.0%} of the release: no decaying oscillation")
    te = np.array([e[0] for e in ext])
    amp = np.abs(np.array([e[1] for e in ext]) - z_eq)
    period = 2 * float(np.mean(np.diff(te)))
    delta = 2 * float(np.mean(np.log(amp[:-1] / amp[1:])))
    zeta = delta / math.sqrt(4 * math.pi ** 2 + delta ** 2)
    return {"period": period, "zeta": zeta, "z_eq": z_eq, "extrema": ext, "amp0": float(amp[0])}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--dp", type=float, nargs="+", default=[0.02, 0.01])
    p.add_argument("--gencase", required=True)
    p.add_argument("--solver", required=True)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--work", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--rest", type=float, default=1.0, help="seconds at the end for the equilibrium")
    p.add_argument("--min-amp", type=float, default=0.1,
                   help="extrema count while their amplitude is above this fraction of the release's")
    p.add_argument("--period-tol", type=float, default=0.05,
                   help="largest |T_d - linear theory's| / linear theory's")
    p.add_argument("--rerun", action="store_true")
    args = p.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    results = {}
    try:
        tmax = case_time_max(CASE)
        for dp in sorted(args.dp, reverse=True):
            dest = Path(args.work) / f"dp{dp:g}"
            case = case_at(dp, dest / "case")
            run_dir = run_or_reuse(case, dest / "run", args.gencase, args.solver, args.threads, tmax,
                                   args.rerun, ["--floating-dt", "0.005"])
            s = read_series_csv(next((run_dir / "floating").glob("mk*.csv")), ";")
            floating = ET.parse(run_dir / "case.xml").getroot().find(".//floatings/floating")
            mass = float(floating.find("massbody").get("value"))
            d = decay(s["time"], s["cz"], args.rest, args.min_amp)
            d.update(mass=mass, t=s["time"], z=s["cz"])
            results[dp] = d
    except (RunError, OSError, ValueError, StopIteration) as e:
        print(f"FAIL: {e}", file=sys.stderr)
        return 2

    stiffness = RHO * G * BOX_W
    finest = min(results)
    for dp, d in results.items():
        tn = d["period"] * math.sqrt(1 - d["zeta"] ** 2)
        d["added_mass"] = stiffness * (tn / (2 * math.pi)) ** 2 - d["mass"]
    a33 = results[finest]["added_mass"]
    failures = []
    with open(out / "floating_heave.csv", "w") as f:
        f.write("dp;mass;release_amplitude;period;zeta;added_mass;added_mass_over_mass;theory_period;error\n")
        for dp, d in sorted(results.items(), reverse=True):
            theory = 2 * math.pi * math.sqrt((d["mass"] + a33) / stiffness) / math.sqrt(1 - d["zeta"] ** 2)
            err = (d["period"] - theory) / theory
            d["theory"], d["error"] = theory, err
            f.write(f"{dp:g};{d['mass']:.6g};{d['amp0']:.6g};{d['period']:.6g};{d['zeta']:.6g};"
                    f"{d['added_mass']:.6g};{d['added_mass'] / d['mass']:.6g};{theory:.6g};{err:.6g}\n")
            print(f"[floating_heave2d] dp {dp:g}: first amplitude {d['amp0'] * 1000:.2f} mm, damped period "
                  f"{d['period']:.4f} s, zeta {d['zeta']:.4f}, added mass {d['added_mass']:.3f} kg/m "
                  f"({d['added_mass'] / d['mass']:.3f} M); linear theory with the dp {finest:g} added mass "
                  f"{theory:.4f} s ({err:+.2%}, limit {args.period_tol:.0%})")
            if abs(err) > args.period_tol:
                failures.append(f"dp {dp:g}: period {d['period']:.4f} s is {err:+.2%} off linear theory's {theory:.4f} s")
            if not 0 < d["zeta"] < 0.5:
                failures.append(f"dp {dp:g}: damping ratio {d['zeta']:.4f} is not a decaying oscillation's")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(8, 4))
        for dp, d in sorted(results.items(), reverse=True):
            line, = ax.plot(d["t"], (d["z"] - d["z_eq"]) * 1000, lw=1, label=f"dp {dp:g}: T_d {d['period']:.3f} s, zeta {d['zeta']:.3f}")
            w = 2 * math.pi / d["period"]
            tt = np.linspace(0, d["t"][-1], 400)
            env = d["amp0"] * np.exp(-d["zeta"] / math.sqrt(1 - d["zeta"] ** 2) * w * (tt - tt[0])) * 1000
            ax.plot(tt, env, ls=":", color=line.get_color())
        ax.set_xlabel("t (s)")
        ax.set_ylabel("centre z - equilibrium (mm)")
        ax.set_title("Free heave decay (dotted: the fitted decay's envelope)")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(out / "floating_heave.png", dpi=110)
    except ImportError:
        print("matplotlib missing: no plot")
    for line in failures:
        print("FAIL: " + line)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
