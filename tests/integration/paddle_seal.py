#!/usr/bin/python3
"""Does water stay in front of the wave flume's paddle under mDBC, for a piston and a flap?

Runs cases/waveflume2d/waveflume2d_Def.xml (mDBC, Boundary 2) at a dp whose lattice puts a
node row between the bed's top row and the paddle's foot unless the paddle is drawn from the
bed up (dp 0.015: bed row z = -0.005, a foot drawn from z = 0.02 stands at 0.025), with its
piston and with a flap hinged at the foot of the same plate, for --tmax seconds, and counts in
every part the fluid particles behind the paddle: with x below the paddle's own front layer
(its largest x among paddle particles within dp in z) by more than dp/2. mDBC lets the water
come to dp/2 of a boundary, so a slot one node high lets it through; the rotating flap pumps it
to behind the plate within 0.3-0.6 s (8 % of the water in 14.4 s at dp 0.015, before the case's
paddle went down to the bed). It also counts the fluid particles more than dp/4 below the bed's
surface (its top row's height + dp/2, read where the flume is flat; a particle in the corner at
the piston's foot dips 0.13 dp below it for a moment at dp 0.015): the flap runs, for
--flap-tmax seconds, with the no-penetration condition (NoPenetration 1, as the solver asks of a
flap under mDBC), without which water gets into the bed at the plate's foot (at dp 0.015 the
first particle is dp/4 below the surface at t = 2.2 s and goes on into the bed).
Exit 1 if any part has a fluid particle behind the paddle or in the bed, or the run excluded any
particle.

    paddle_seal.py --gencase G --solver S --work W [--dp 0.015] [--tmax 1.0] [--flap-tmax 2.5]
"""
import argparse
import json
import pathlib
import re
import subprocess
import sys

import h5py
import numpy as np

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(SOURCE_DIR / "scripts/pylib"))
from runs import put_parameter, set_dp, set_parameter  # noqa: E402

FLAP = ('<flap><mkbound value="10" /><waveorder value="1" /><start value="0" /><duration value="0" />'
        '<depth value="0.3" /><variabledraft value="0" /><flapaxis0 x="0" y="-1" z="0" />'
        '<flapaxis1 x="0" y="1" z="0" /><waveheight value="0.05" /><waveperiod value="1.8" />'
        '<phase value="0" /><ramp value="1" /></flap>')


def read_part(part):
    """Positions, mk, a fluid mask and the time of one part file."""
    with h5py.File(part, "r") as f:
        pos, mk, kind, t = f["pos"][:], f["mk"][:], f["type"][:], float(f.attrs["time"])
        fluid_type = len(f.attrs["counts"]) - 1
    return pos, mk, kind == fluid_type, t


def behind(pos, mk, is_fluid, dp, paddle_mk):
    """Fluid particles behind the paddle in one part."""
    paddle = pos[mk == paddle_mk]
    fluid = pos[is_fluid & (pos[:, 0] < paddle[:, 0].max() + dp)]
    count = 0
    for x, _, z in fluid:
        level = paddle[np.abs(paddle[:, 2] - z) <= 1.01 * dp]
        if len(level) and x < level[:, 0].max() - 0.5 * dp:
            count += 1
    return count


def in_bed(pos, mk, is_fluid, dp, bed_mk):
    """Fluid particles more than dp/4 below the bed's surface (its top row + dp/2, from the bed
    particles at x 0.5 to 1 m) in one part."""
    bed = pos[(mk == bed_mk) & (pos[:, 0] > 0.5) & (pos[:, 0] < 1.0)]
    surface = bed[:, 2].max() + 0.5 * dp
    return int(np.sum(is_fluid & (pos[:, 2] < surface - 0.25 * dp)))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--gencase", required=True)
    p.add_argument("--solver", required=True)
    p.add_argument("--case", default=str(SOURCE_DIR / "cases/waveflume2d/waveflume2d_Def.xml"))
    p.add_argument("--work", required=True)
    p.add_argument("--dp", type=float, default=0.015)
    p.add_argument("--tmax", type=float, default=1.0, help="the piston's run")
    p.add_argument("--flap-tmax", type=float, default=2.5, help="the flap's run")
    p.add_argument("--threads", type=int, default=2)
    a = p.parse_args()
    work = pathlib.Path(a.work)
    work.mkdir(parents=True, exist_ok=True)
    source = pathlib.Path(a.case).read_text()
    if 'key="Boundary" value="2"' not in source:
        raise SystemExit(f"{a.case}: the case is not mDBC (Boundary 2); this test is about mDBC")
    failed = False
    for paddle in ("piston", "flap"):
        tmax = a.tmax if paddle == "piston" else a.flap_tmax
        text = set_parameter(set_parameter(set_dp(source, a.dp), "TimeMax", "%g" % tmax), "TimeOut", "0.05")
        if paddle == "flap":
            text, n = re.subn(r"<piston>.*?</piston>", FLAP, text, flags=re.S)
            if n != 1:
                raise SystemExit(f"{a.case}: no single <piston> to replace by a flap")
            text = put_parameter(text, "NoPenetration", "1")
        case = work / f"{paddle}_Def.xml"
        case.write_text(text)
        run = work / paddle
        subprocess.run([a.gencase, "-q", str(case), str(run)], check=True)
        subprocess.run([a.solver, "-q", "--threads", str(a.threads), str(run)], check=True)
        # The paddle: the one moving body, its mk read from the first part.
        parts = sorted((run / "parts").glob("part_*.h5"))
        with h5py.File(parts[0], "r") as f:
            mk, kind = f["mk"][:], f["type"][:]
        moving = np.unique(mk[kind == 1])
        fixed = np.unique(mk[kind == 0])
        if len(moving) != 1 or len(fixed) != 1:
            raise SystemExit(f"{run}: expected one moving body and one fixed boundary, found mk {moving.tolist()} "
                             f"and {fixed.tolist()}")
        worst, when, bed_worst = 0, 0.0, 0
        for part in parts:
            pos, mk, is_fluid, t = read_part(part)  # each part read once for both counts
            n = behind(pos, mk, is_fluid, a.dp, int(moving[0]))
            if n > worst:
                worst, when = n, t
            bed_worst = max(bed_worst, in_bed(pos, mk, is_fluid, a.dp, int(fixed[0])))
        excluded = json.loads((run / "run.json").read_text()).get("excluded", {})
        print(f"{paddle}: at most {worst} fluid particles behind the paddle (t {when:.2f} s) and {bed_worst} in the "
              f"bed in {len(parts)} parts; excluded {excluded or 'none'}")
        if worst or bed_worst or excluded:
            failed = True
    if failed:
        print("FAIL: water got behind the paddle or into the bed (a slot between the paddle's foot and the bed, "
              "wrong normals under it, or a flap without NoPenetration?)")
        return 1
    print("PASS: the water stayed in front of both paddles and out of the bed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
