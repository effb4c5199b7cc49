#!/usr/bin/env bash
# Floating bodies' options through the whole solver, on cases/floating_box2d:
# - FtPause 0.1: the body holds its centre and has no velocity until t = 0.1 s, then moves;
# - an imposed <linearvel x="0.05"/> with <translationDOF z="0"/> and <rotationDOF y="0"/>:
#   the centre runs at exactly 0.05 m/s in x (to the CSV's 9 digits), keeps its z and does not
#   turn, whatever the water does;
# - an imposed velocity from a CSV file (<linearvel file="ramp.csv"/>, vx from 0 to 0.2 m/s over
#   0.4 s, vz 0): gencase copies the file, the centre follows x0 + t^2 / 4 and keeps its z;
# - partvtk --bodies on the FtPause run, whose series has rows between the outputs
#   (--floating-dt): one body box per part, each found at its part's exact time;
# - measuretool --bodies-plot draws the series as a PNG; with --csv but no points it refuses.
# usage: floating_options.sh GENCASE SOLVER PARTVTK MEASURETOOL CASE_DEF.xml WORKDIR
set -euo pipefail
gencase=$1 solver=$2 partvtk=$3 measuretool=$4 def=$5 work=$6
rm -rf "$work"
mkdir -p "$work"
sed 's#<parameter key="FtPause" value="0" />#<parameter key="FtPause" value="0.1" />#' "$def" > "$work/pause_Def.xml"
grep -q 'key="FtPause" value="0.1"' "$work/pause_Def.xml" || { echo "FAIL: the case has no FtPause 0"; exit 1; }
"$gencase" -q "$work/pause_Def.xml" "$work/pause"
"$solver" "$work/pause" -q --threads 1 --tmax 0.2 --floating-dt 0.005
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
"$partvtk" "$work/pause" -q --bodies --types floating
parts=$(ls "$work/pause/parts" | grep -c '^part_.*\.h5$')
boxes=$(ls "$work/pause/vtk" | grep -c '^bodies_.*\.vtp$')
listed=$(grep -c '<DataSet ' "$work/pause/vtk/bodies.pvd")
[ "$parts" -ge 10 ] && [ "$boxes" = "$parts" ] && [ "$listed" = "$parts" ] ||
  { echo "FAIL: $parts parts, $boxes body files, $listed in bodies.pvd"; exit 1; }
echo "partvtk --bodies: $boxes body boxes for $parts parts"
"$measuretool" "$work/pause" -q --bodies-plot "$work/bodies.png"
[ "$(head -c 4 "$work/bodies.png" | od -An -c | tr -d ' ')" = "211PNG" ] ||
  { echo "FAIL: --bodies-plot wrote no PNG"; exit 1; }
set +e
msg=$("$measuretool" "$work/pause" -q --bodies-plot "$work/b2.png" --csv "$work/b2.csv" 2>&1)
code=$?
set -e
[ "$code" = 2 ] && [[ "$msg" == *"--csv, --vtk and --plot write what points and lines measure"* ]] &&
  [ ! -e "$work/b2.png" ] && [ ! -e "$work/b2.csv" ] ||
  { echo "FAIL: --bodies-plot with --csv and no points: exit $code: $msg"; exit 1; }
echo "measuretool --bodies-plot: $(stat -c %s "$work/bodies.png") bytes"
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
printf 'time;vx;vy;vz\n0;0;0;0\n0.4;0.2;0;0\n' > "$work/ramp.csv"
sed 's#<floating mkbound="1" rhopbody="500" />#<floating mkbound="1" rhopbody="500"><linearvel file="ramp.csv" /><rotationDOF y="0" /></floating>#' \
  "$def" > "$work/series_Def.xml"
grep -q '<linearvel file="ramp.csv"' "$work/series_Def.xml" || { echo "FAIL: the case's <floating> was not found"; exit 1; }
"$gencase" -q "$work/series_Def.xml" "$work/series"
cmp -s "$work/ramp.csv" "$work/series/ramp.csv" || { echo "FAIL: gencase did not copy ramp.csv"; exit 1; }
"$solver" "$work/series" -q --threads 1 --tmax 0.2
/usr/bin/python3 - "$work/series/floating/mk11.csv" <<'PY'
import sys
rows = [[float(v) for v in l.split(";")] for l in open(sys.argv[1]).read().splitlines()[1:] if l]
x0, z0 = rows[0][1], rows[0][3]
for r in rows:
    t = r[0]
    want = x0 + 0.25 * t * t  # vx = t / 2, integrated (the trapezoid rule is exact for it)
    assert abs(r[1] - want) <= 1e-8, f"x {r[1]} at t {t}, not {want}"
    assert abs(r[4] - 0.5 * t) <= 1e-8 and r[3] == z0 and r[6] == 0, f"row {r[:7]}"
print(f"series: x = {x0} + t^2/4 over {len(rows)} rows to t {rows[-1][0]:.4g}; z fixed by the file's vz 0")
PY
