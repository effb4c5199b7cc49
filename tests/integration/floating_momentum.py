#!/usr/bin/python3
"""Total momentum of a floating body and the water (tests/integration/floating_momentum2d_Def.xml).

No gravity and a closed tank of still water: the body, started at V0, pushes the water and the
water pushes back, pair by pair with equal and opposite forces, so the total momentum
M V + sum m v stays M V0 until the pressure waves reach the walls. Checked at each part where
the water within 0.1 m of the walls is still at rest (every speed below 1e-6 |V0|):

- |P - M V0| <= steps * 2^-24 |M V0|: velocities are float32, so each step's update may round
  each of them by half an ulp; the bound counts one full ulp per step, all in one direction;
- the body's momentum has changed by at least 30 % of M V0 by the last such part (the exchange
  is real: an added mass about the body's own slows it by half), and there are 4 such parts.

usage: floating_momentum.py GENCASE SOLVER CASE_DEF.xml WORKDIR
"""
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import numpy as np

FLUID = 3


def main(gencase, solver, case, work):
    work = Path(work)
    shutil.rmtree(work, ignore_errors=True)
    run = work / "run"
    subprocess.run([gencase, "-q", case, str(run)], check=True)
    subprocess.run([solver, str(run), "-q", "--threads", "2"], check=True)
    body = ET.parse(run / "case.xml").getroot().find(".//floatings/floating")
    mass = float(body.find("massbody").get("value"))
    series = sorted((run / "floating").glob("mk*.csv"))
    assert len(series) == 1, f"{len(series)} body series"
    rows = {}
    for line in series[0].read_text().splitlines()[1:]:
        f = line.split(";")
        rows[float(f[0])] = np.array([float(f[4]), float(f[5]), float(f[6])])
    v0 = rows[0.0]
    p0 = mass * v0
    checked = []
    for part in sorted((run / "parts").glob("part_*.h5")):
        with h5py.File(part, "r") as h:
            t, step, m = float(h.attrs["time"]), int(h.attrs["step"]), float(h.attrs["mass_fluid"])
            vel, pos, typ = h["vel"][:].astype(np.float64), h["pos"][:], h["type"][:]
        fluid = typ == FLUID
        lo, hi = pos[fluid].min(axis=0), pos[fluid].max(axis=0)
        near = fluid & ((pos[:, 0] < lo[0] + 0.1) | (pos[:, 0] > hi[0] - 0.1) |
                        (pos[:, 2] < lo[2] + 0.1) | (pos[:, 2] > hi[2] - 0.1))
        if np.abs(vel[near]).max(initial=0) >= 1e-6 * np.linalg.norm(v0):
            break
        pb = mass * rows[t]
        p = pb + m * vel[fluid].sum(axis=0)
        err = np.linalg.norm(p - p0) / np.linalg.norm(p0)
        bound = step * 2.0 ** -24
        moved = np.linalg.norm(pb - p0) / np.linalg.norm(p0)
        print(f"t {t:.4f} s, step {step}: body momentum changed {moved:.1%}; total momentum off by "
              f"{err:.2e} of M V0 (bound {bound:.2e})")
        assert err <= bound, f"t {t}: total momentum off by {err:.3e} of M V0, beyond {bound:.3e}"
        checked.append(moved)
    assert len(checked) >= 4, f"only {len(checked)} parts before the waves reach the walls"
    assert checked[-1] >= 0.3, f"the body's momentum changed only {checked[-1]:.1%}: no real exchange"
    print(f"PASS: {len(checked)} parts, total momentum kept while the body lost {checked[-1]:.0%} of its own")


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__.splitlines()[-1])
    main(*sys.argv[1:])
