#!/usr/bin/env python3
"""The solver's <force> gauges and computeforces agree on the same particles.

For each case: gencase, the solver (one rank), then computeforces on the parts with each force
gauge's mkbound and moment point. At every part time the gauge has a row for, the two must be
the same numbers, as text: the same pair loop on the same particles, summed on the same
fixed-point grid. A case computeforces cannot recompute (laminar + SPS, mDBC with moving or
floating walls) must be refused with exit code 2 and a message naming the run-time gauge.

The force gauges change nothing else: the same case without them gives the same parts, byte
for byte (a due gauge switches its walls' accelerations on for one pass; the fluid's terms do
not depend on them).

For the still tank (force_tank2d_Def.xml) the loads must also be the hydrostatic ones: the
water's weight on all walls together (the fluid at rest: its walls hold it, sum m a = 0, to
the settling's residual), rho g H^2 / 2 on each side wall.

The still tank runs twice, with DBC and with mDBC (Boundary 2): the second also places
measuretool's pressure sensors on its left wall (--wall, from the wall particles' normals) and
checks them against rho0 g (z_top - z) within 2 %: the interpolated pressure of still water
reads about 1.2 % above it at every dp (the kernel's discrete gradient at h = 1.41 dp balances
the weight with a slightly steeper particle pressure; the still-water validation's pressure
check finds the same, docs/VALIDATION.md), while the wall's force is within 0.1 %; and --peaks
against the series.

usage: force_gauges.py GENCASE SOLVER COMPUTEFORCES MEASURETOOL WORKDIR CASE_DEF.xml...
"""

import csv
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET


def rows(path):
    with open(path, newline="") as f:
        r = list(csv.reader(f))
    return r[0], {float(x[0]): x for x in r[1:]}


def force_gauges(case_xml):
    root = ET.parse(case_xml).getroot()
    out = []
    for g in root.iter("force"):
        target = g.find("target")
        point = g.find("momentpoint")
        p = "0,0,0"
        if point is not None:
            p = ",".join(point.get(a, "0") for a in "xyz")
        out.append((g.get("name"), target.get("mkbound"), p))
    return out


def check_case(tools, work, def_path):
    gencase, solver, computeforces, measuretool = tools
    name = os.path.basename(def_path).replace("_Def.xml", "")
    run = os.path.join(work, name)
    shutil.rmtree(run, ignore_errors=True)
    subprocess.run([gencase, "-q", def_path, run], check=True)
    # Parts every 0.05 s, a multiple of every gauge's computedt: a gauge row at each part.
    subprocess.run([solver, run, "-q", "--threads", "2", "--tout", "0.05"], check=True)
    gauges = force_gauges(os.path.join(run, "case.xml"))
    assert gauges, "%s: no force gauge in the case" % name
    check_same_parts(solver, run, run + "_without")
    sps = "ViscoTreatment\" value=\"2" in open(os.path.join(run, "case.xml")).read()
    for gauge, mk, point in gauges:
        out = os.path.join(work, "%s_%s.csv" % (name, gauge))
        r = subprocess.run([computeforces, run, "-q", "--mkbound", mk, "--point", point,
                            "--csv", out], capture_output=True, text=True)
        if sps:
            assert r.returncode == 2, "%s: computeforces exited %d on an SPS case" % (name, r.returncode)
            assert "<force> gauge" in r.stderr, "%s: the refusal does not name the gauge: %s" % (name, r.stderr)
            print("%s: computeforces refuses laminar + SPS (exit 2)" % name)
            return
        assert r.returncode == 0, "%s: computeforces failed: %s" % (name, r.stderr)
        head_g, g_rows = rows(os.path.join(run, "gauges", gauge + ".csv"))
        head_c, c_rows = rows(out)
        assert head_g == head_c, "%s: headers differ: %s / %s" % (gauge, head_g, head_c)
        checked = 0
        for t, c in c_rows.items():
            if t not in g_rows:
                continue  # the final part, or one between the gauge's times
            assert c == g_rows[t], "%s %s at t %r: computeforces %s, gauge %s" % (name, gauge, t, c[1:], g_rows[t][1:])
            checked += 1
        assert checked >= 3, "%s %s: only %d part times compared" % (name, gauge, checked)
        print("%s: gauge %s (mkbound %s) and computeforces identical at %d part times" % (name, gauge, mk, checked))
    if name.startswith("force_tank2d"):
        check_hydrostatic(run)
    if name == "force_tank2d_mdbc":
        check_wall_sensors(measuretool, run, work)


def check_same_parts(solver, run, other):
    """The run again from the same initial.h5 with the force gauges taken out of case.xml."""
    shutil.rmtree(other, ignore_errors=True)
    shutil.copytree(run, other, ignore=shutil.ignore_patterns(
        "parts", "parts.xdmf", "gauges", "floating", "checkpoint.h5", "run.json", "run.log"))
    text = open(os.path.join(run, "case.xml")).read()
    stripped = re.sub(r"\s*<force\b.*?</force>", "", text, flags=re.S)
    assert stripped != text
    open(os.path.join(other, "case.xml"), "w").write(stripped)
    subprocess.run([solver, other, "-q", "--threads", "2", "--tout", "0.05"], check=True)
    parts = sorted(os.listdir(os.path.join(run, "parts")))
    assert parts == sorted(os.listdir(os.path.join(other, "parts"))), "%s: other parts" % other
    for p in parts:
        with open(os.path.join(run, "parts", p), "rb") as a, open(os.path.join(other, "parts", p), "rb") as b:
            assert a.read() == b.read(), "%s: parts/%s differs without the force gauges" % (run, p)


def check_hydrostatic(run):
    rho0, g, depth, dp = 1000.0, 9.81, 0.5, 0.02
    # The water's weight per metre: its particles' mass rho0 dp^2 each (49 columns of 25 between
    # the walls' first layers).
    fluid = int(re.search(r"\((\d+) fluid\)", open(os.path.join(run, "run.log")).read()).group(1))
    weight = fluid * rho0 * dp * dp * g
    side = 0.5 * rho0 * g * depth ** 2
    _, total = rows(os.path.join(run, "gauges", "all.csv"))
    _, left = rows(os.path.join(run, "gauges", "left.csv"))
    _, right = rows(os.path.join(run, "gauges", "right.csv"))
    t = max(total)
    fz = -float(total[t][3])
    # Sum m a over the fluid is its momentum's rate of change: the settling water's residual,
    # under 0.5 % of its weight once the start's pressure wave has crossed the tank a few times.
    assert abs(fz - weight) < 0.005 * weight, "walls hold %g N/m at t %g, the water weighs %g" % (fz, t, weight)
    assert abs(float(total[t][1])) < 1e-3 * weight, "net horizontal force %s N/m" % total[t][1]
    # The side walls: rho g H^2 / 2 to within 1 %, the fluid's pressure reaching them through
    # the kernel's support.
    fl, fr = -float(left[t][1]), float(right[t][1])
    for label, f in (("left", fl), ("right", fr)):
        assert abs(f - side) < 0.01 * side, "%s wall %g N/m, hydrostatic %g" % (label, f, side)
    print("force_tank2d at t %.3f: walls hold %.1f N/m (weight %.1f), side walls %.1f and %.1f N/m "
          "(rho g H^2/2 = %.1f)" % (t, fz, weight, fl, fr, side))


def check_wall_sensors(measuretool, run, work):
    rho0, g, dp = 1000.0, 9.81, 0.02
    csv_path, peaks = os.path.join(work, "wall.csv"), os.path.join(work, "wall_peaks.csv")
    subprocess.run([measuretool, run, "-q", "--wall", "1", "--vars", "press", "--csv", csv_path,
                    "--peaks", peaks], check=True)
    head, series = rows(csv_path)
    with open(os.path.splitext(csv_path)[0] + "_points.csv") as f:
        where = [(float(r[1]), float(r[3])) for r in list(csv.reader(f))[1:]]
    assert len(where) >= 20, "only %d sensors on the left wall" % len(where)
    # On the face (x = dp/2) plus dp/2 into the water, below the water's top (the wall's own top,
    # z 0.7, faces up and has sensors of its own; the bottom corner's look along the diagonal).
    face = [(x, z) for x, z in where if 1.5 * dp < z < 0.5]
    assert len(face) >= 20 and all(abs(x - dp) < 1e-6 for x, z in face), "sensors not at x = dp: %s" % face[:3]
    t = max(series)
    top = 0.5 + dp / 2  # the top fluid row at z = 0.5 (25 rows from z = dp), the water half a dp above
    checked = 0
    for k, (x, z) in enumerate(where):
        p = float(series[t][1 + k])
        if z < 2 * dp or z > 0.4:  # the corner's sensor and those whose kernel reaches the surface
            continue
        expected = rho0 * g * (top - z)
        assert abs(p - expected) < 0.02 * expected, "sensor at z %.3f: %.1f Pa, hydrostatic %.1f" % (z, p, expected)
        checked += 1
    with open(peaks) as f:
        peak_rows = list(csv.reader(f))[1:]
    assert len(peak_rows) == len(where)
    for k, r in enumerate(peak_rows):
        values = [float(series[u][1 + k]) for u in series if series[u][1 + k] != "nan"]
        if values:
            # (the series CSV has 9 significant digits, the peaks file the exact value)
            assert abs(float(r[4]) - max(values)) <= 1e-8 * abs(max(values)), \
                "sensor %d: peak %s, series max %r" % (k, r[4], max(values))
    print("force_tank2d_mdbc: %d wall sensors within 2 %% of hydrostatic at t %.3f; peaks match" % (checked, t))


def main():
    gencase, solver, computeforces, measuretool, work = sys.argv[1:6]
    os.makedirs(work, exist_ok=True)
    os.environ["OMP_WAIT_POLICY"] = "PASSIVE"
    for case in sys.argv[6:]:
        check_case((gencase, solver, computeforces, measuretool), work, case)
        if case.endswith("force_tank2d_Def.xml"):
            # The same tank with mDBC.
            text = open(case).read()
            text = re.sub(r'(<parameter key="Boundary" value=")1(")', r"\g<1>2\g<2>", text)
            assert 'key="Boundary" value="2"' in text
            mdbc = os.path.join(work, "force_tank2d_mdbc_Def.xml")
            open(mdbc, "w").write(text)
            check_case((gencase, solver, computeforces, measuretool), work, mdbc)


if __name__ == "__main__":
    main()
