#!/usr/bin/python3
"""Wave height along the regular-wave flume for a set of numerical options.

Takes cases/waveflume2d/waveflume2d_Def.xml, replaces its gauges by a row of water-level gauges
every --spacing metres from the paddle (to --xmax), and runs it once per variant with that
variant's parameters overriding the case's (viscosity treatment and value, density diffusion,
coefh). Each gauge's wave height is the mean zero-up-crossing height over [--t0, --t1]; the CSV
has one row per variant with its relative error against the paddle's H at every gauge:
where the height goes (at the paddle or along the way) and what each option costs.

    studies/wave_decay.py --work W --out docs/data/wave_decay_dp0.02.csv --threads 1 \\
        --variants base alpha001 noddt laminar laminar_ddt005 laminar_molteni laminar_h12 laminar_h15
"""
import argparse
import math
import pathlib
import re
import subprocess
import sys

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(SOURCE_DIR / "scripts/pylib"))
from runs import set_dp, set_level_gauges, set_parameter  # noqa: E402
from waveflume import read_level, zero_upcrossing  # noqa: E402

# name: (ViscoTreatment, Visco, DensityDT, DensityDTvalue, coefh[, wall layers]); the case has
# three layers of bed, far wall and piston (2.5 dp), short of the kernel's support 2h = 4.24 dp
# at coefh 1.5 in 2D: the "_5layers" variant draws five (4.5 dp).
VARIANTS = {
    "base": (1, 0.01, 2, 0.1, 1.0),  # the flume as it was: artificial viscosity 0.01
    "alpha001": (1, 0.001, 2, 0.1, 1.0),
    "noddt": (1, 0.01, 0, 0.0, 1.0),
    "laminar": (2, 1e-6, 2, 0.1, 1.0),
    "laminar_ddt005": (2, 1e-6, 2, 0.05, 1.0),
    "laminar_molteni": (2, 1e-6, 1, 0.1, 1.0),
    "laminar_h12": (2, 1e-6, 2, 0.1, 1.2),
    "laminar_h15": (2, 1e-6, 2, 0.1, 1.5),
    "laminar_h15_5layers": (2, 1e-6, 2, 0.1, 1.5, 5),
}


def with_wall_layers(text, layers, dp):
    """Bed and far wall `layers` particles thick, and the piston too (its solid box ends at x = 0)."""
    if dp is None:
        dp = float(re.search(r'<definition dp="([^"]*)"', text).group(1))
    text, n = re.subn(r'<layers vdp="[^"]*" />', '<layers vdp="%s" />' % ",".join(str(k) for k in range(layers)), text)
    if n != 1:
        raise SystemExit("the case has no single <layers> element")
    thickness = (layers - 1) * dp
    text, n = re.subn(r'(<setmkbound mk="10"[^>]*/>\s*<drawbox>\s*<boxfill>solid</boxfill>\s*<point x=")[^"]*(" y="-1" z="[^"]*" />\s*<size x=")[^"]*(")',
                      lambda m: m.group(1) + "%g" % -thickness + m.group(2) + "%g" % thickness + m.group(3), text)
    if n != 1:
        raise SystemExit("the case has no single piston box (mkbound 10) to thicken")
    return text


def variant_case(text, options, dp, tmax, xs):
    visco_t, visco, ddt, ddt_value, coefh = options[:5]
    text = set_parameter(text, "ViscoTreatment", visco_t)
    text = set_parameter(text, "Visco", "%g" % visco)
    text = set_parameter(text, "DensityDT", ddt)
    text = set_parameter(text, "DensityDTvalue", "%g" % ddt_value)
    text = set_parameter(text, "TimeMax", "%g" % tmax)
    text, n = re.subn(r'<coefh value="[^"]*"', '<coefh value="%g"' % coefh, text)
    if n != 1:
        raise SystemExit("the case has no single <coefh>")
    if dp is not None:
        text = set_dp(text, dp)
    if len(options) > 5:
        text = with_wall_layers(text, options[5], dp)
    text = set_level_gauges(text, xs)
    return text


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--gencase", default=str(SOURCE_DIR / "build/release/gencase/gencase"))
    p.add_argument("--solver", default=str(SOURCE_DIR / "build/release/solver/solver"))
    p.add_argument("--case", default=str(SOURCE_DIR / "cases/waveflume2d/waveflume2d_Def.xml"))
    p.add_argument("--work", required=True)
    p.add_argument("--out", required=True, help="CSV to write")
    p.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=list(VARIANTS))
    p.add_argument("--dp", type=float, default=None, help="default: the case's (0.02)")
    p.add_argument("--spacing", type=float, default=0.25)
    p.add_argument("--xmax", type=float, default=3.0)
    p.add_argument("--tmax", type=float, default=7.0)
    p.add_argument("--t0", type=float, default=4.5)
    p.add_argument("--t1", type=float, default=7.0)
    p.add_argument("--height", type=float, default=0.08, help="the paddle's H, m")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--reuse", action="store_true", help="analyse runs left in WORK")
    a = p.parse_args()
    xs = [a.spacing * k for k in range(1, int(math.floor(a.xmax / a.spacing + 1e-9)) + 1)]
    work = pathlib.Path(a.work)
    work.mkdir(parents=True, exist_ok=True)
    source = pathlib.Path(a.case).read_text()
    lines = ["variant,ViscoTreatment,Visco,DensityDT,DensityDTvalue,coefh,wall_layers," +
             ",".join("H_err_x%.2f" % x for x in xs)]
    for name in a.variants:
        run = work / name
        if not a.reuse:
            case = work / f"{name}_Def.xml"
            case.write_text(variant_case(source, VARIANTS[name], a.dp, a.tmax, xs))
            subprocess.run([a.gencase, "-q", str(case), str(run)], check=True)
            subprocess.run([a.solver, "-q", "--threads", str(a.threads), str(run)], check=True)
        errors = []
        for k in range(len(xs)):
            t, z = read_level(run / "gauges" / f"g{k + 1:02d}.csv")
            keep = (t >= a.t0) & (t <= a.t1)
            _, heights = zero_upcrossing(t[keep], z[keep] - z[keep].mean())
            errors.append(heights.mean() / a.height - 1 if len(heights) else float("nan"))
        lines.append(name + "," + ",".join("%g" % v for v in (VARIANTS[name] + (3,))[:6]) + "," +
                     ",".join("%.4f" % e for e in errors))
        print(f"{name:16s}", " ".join("%+6.1f" % (100 * e) for e in errors), flush=True)
    pathlib.Path(a.out).write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
