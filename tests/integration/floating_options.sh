#!/usr/bin/env bash
# Floating bodies' options through the whole solver, on cases/floating_box2d:
# - FtPause 0.1: the body holds its centre and has no velocity until t = 0.1 s, then moves;
# - an imposed <linearvel x="0.05"/> with <translationDOF z="0"/> and <rotationDOF y="0"/>:
#   the centre runs at exactly 0.05 m/s in x (to the CSV's 9 digits), keeps its z and does not
#   turn, whatever the water does.
# usage: floating_options.sh GENCASE SOLVER CASE_DEF.xml WORKDIR
set -euo pipefail
gencase=$1 solver=$2 def=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
sed 's#<parameter key="FtPause" value="0" />#<parameter key="FtPause" value="0.1" />#' "$def" > "$work/pause_Def.xml"
grep -q 'key="FtPause" value="0.1"' "$work/pause_Def.xml" || { echo "FAIL: the case has no FtPause 0"; exit 1; }
"$gencase" -q "$work/pause_Def.xml" "$work/pause"
"$solver" "$work/pause" -q --threads 1 --tmax 0.2
/usr/bin/python3 - "$work/pause/floating/mk11.csv" <<'PY'
import sys
rows = [l.split(";") for l in open(sys.argv[1]).read().splitlines()[1:] if l]
c0 = rows[0][1:4]
held = [r for r in rows if float(r[0]) < 0.1]
moved = [r for r in rows if float(r[0]) > 0.15]
assert len(held) >= 4 and moved, "too few rows"
for r in held:
    assert r[1:4] == c0 and all(float(v) == 0 for v in r[4:10]), f"moved before FtPause: {r[:10]}"
assert all(r[3] != c0[2] for r in moved), "never moved after FtPause"
print(f"FtPause: held at {c0} for {len(held)} rows to t {held[-1][0]}; z {moved[-1][3]} at t {moved[-1][0]}")
PY
sed 's#<floating mkbound="1" rhopbody="500" />#<floating mkbound="1" rhopbody="500"><linearvel x="0.05" /><translationDOF z="0" /><rotationDOF y="0" /></floating>#' \
  "$def" > "$work/imposed_Def.xml"
grep -q '<linearvel x="0.05"' "$work/imposed_Def.xml" || { echo "FAIL: the case's <floating> was not found"; exit 1; }
"$gencase" -q "$work/imposed_Def.xml" "$work/imposed"
"$solver" "$work/imposed" -q --threads 1 --tmax 0.2
/usr/bin/python3 - "$work/imposed/floating/mk11.csv" <<'PY'
import sys
rows = [[float(v) for v in l.split(";")] for l in open(sys.argv[1]).read().splitlines()[1:] if l]
x0, z0 = rows[0][1], rows[0][3]
for r in rows:
    t = r[0]
    assert abs(r[1] - (x0 + 0.05 * t)) <= 1e-8, f"x {r[1]} at t {t}, not {x0 + 0.05 * t}"
    assert r[3] == z0 and r[4] == 0.05 and r[6] == 0 and r[8] == 0 and r[11] == 0, f"row {r[:12]}"
print(f"imposed: x = {x0} + 0.05 t over {len(rows)} rows to t {rows[-1][0]:.4g}; z and the angle fixed")
PY
