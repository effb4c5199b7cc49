#!/usr/bin/env bash
# computeforces, and the force, maxz, runup and flow gauges, on bad input: one "error:" line naming the
# file, line or option and what to do, exit code 2 (bad input) or 3 (file error), and no CSV
# under its final name.
#   computeforces_bad_input.sh GENCASE SOLVER COMPUTEFORCES CASE_DEF.xml OUTDIR
set -uo pipefail
gencase=$1 solver=$2 computeforces=$3 def=$4 dir=$5
rm -rf "$dir" && mkdir -p "$dir"
"$gencase" -q "$def" "$dir/run" || { echo "FAIL: gencase"; exit 1; }
mkdir -p "$dir/run/parts"
cp "$dir/run/initial.h5" "$dir/run/parts/part_0000.h5"
fail=0

# expect CODE PATTERN COMMAND ARGS...: exit code CODE, stderr matching PATTERN, no CSV left.
expect() {
  local code=$1 pattern=$2
  shift 2
  rm -f "$dir/out.csv"
  "$@" > "$dir/stdout.txt" 2> "$dir/stderr.txt"
  local rc=$?
  if [[ $rc -ne $code ]]; then
    echo "FAIL: exit code $rc, expected $code: $*"; cat "$dir/stderr.txt"; fail=1; return
  fi
  if [[ -n "$pattern" ]] && ! grep -qE -e "$pattern" "$dir/stderr.txt"; then
    echo "FAIL: message does not match '$pattern': $*"; cat "$dir/stderr.txt"; fail=1; return
  fi
  if [[ $code -ne 0 && ( -e "$dir/out.csv" || -n "$(ls -A "$dir" | grep '\.tmp')" ) ]]; then
    echo "FAIL: a CSV or temporary file was left after the error: $*"; fail=1; return
  fi
  echo "ok ($rc): $(head -n 1 "$dir/stderr.txt")"
}

csv=(--csv "$dir/out.csv")
cf=("$computeforces")
expect 2 "error: --mkbound '7': no particle of .*part_0000.h5 has mkbound 7; name the mkbound of a wall" \
  "${cf[@]}" "$dir/run" --mkbound 7 "${csv[@]}"
expect 2 "error: --mkbound '1,x': 'x' is not a boundary mk" "${cf[@]}" "$dir/run" --mkbound 1,x "${csv[@]}"
expect 2 "error: --mkbound '3-1': the range '3-1' runs backwards" "${cf[@]}" "$dir/run" --mkbound 3-1 "${csv[@]}"
expect 2 "error: --csv, --plot: no output asked for; give --csv" "${cf[@]}" "$dir/run" --mkbound 1
expect 2 "error: --point '1,2': " "${cf[@]}" "$dir/run" --mkbound 1 --point 1,2 "${csv[@]}"
expect 3 "error: $dir/nowhere/case.xml: no case.xml in the run directory" "${cf[@]}" "$dir/nowhere" --mkbound 1 "${csv[@]}"
expect 2 "--mkbound is required" "${cf[@]}" "$dir/run" "${csv[@]}"
expect 0 "" "${cf[@]}" "$dir/run" --mkbound 0-2 -q "${csv[@]}" --vtk "$dir/vtk"
[[ -s "$dir/out.csv" ]] || { echo "FAIL: the good run wrote no CSV"; fail=1; }
# The per-particle forces: one file per part, listed in the series, the wall's 381 particles in it.
[[ -s "$dir/vtk/forces_0000.vtp" && $(grep -c "<DataSet" "$dir/vtk/forces.pvd") == 1 ]] ||
  { echo "FAIL: --vtk wrote no forces_0000.vtp or forces.pvd"; fail=1; }
grep -q 'NumberOfPoints="381"' "$dir/vtk/forces_0000.vtp" ||
  { echo "FAIL: forces_0000.vtp does not hold the walls' 381 particles"; fail=1; }

# The gauge: a mkbound no particle has, a list that does not parse, a force gauge without its
# target, and a stray element; each names case.xml's line.
gauge() {  # gauge NAME XML: a run directory whose case.xml has this force gauge
  local d="$dir/g_$1"
  rm -rf "$d" && cp -r "$dir/run" "$d" && rm -rf "$d/parts"
  /usr/bin/python3 - "$d/case.xml" "$2" <<'PY'
import re, sys
path, gauge = sys.argv[1], sys.argv[2]
s = open(path).read()
s = re.sub(r"<gauges>.*</gauges>", "<gauges>" + gauge + "</gauges>", s, flags=re.S)
open(path, "w").write(s)
PY
  echo "$d"
}
d=$(gauge nomk '<force name="f"><target mkbound="7"/></force>')
expect 2 "case.xml:[0-9]+ <force>: force gauge 'f': no particle has mkbound 7" "$solver" "$d" -q --tmax 0.01
d=$(gauge badlist '<force name="f"><target mkbound="1;2"/></force>')
expect 2 "case.xml:[0-9]+ <target>: mkbound=\"1;2\": '1;2' is not a boundary mk" "$solver" "$d" -q --tmax 0.01
d=$(gauge notarget '<force name="f"><computedt value="0.01"/></force>')
expect 2 "case.xml:[0-9]+ <force>: .*target" "$solver" "$d" -q --tmax 0.01
d=$(gauge stray '<force name="f"><target mkbound="1"/><point x="0" y="0" z="0"/></force>')
expect 2 "case.xml:[0-9]+ <point>: <point> is not part of a force gauge" "$solver" "$d" -q --tmax 0.01
d=$(gauge maxzheight '<maxz name="m"><point0 x="0.5" y="0" z="0"/><height value="0"/></maxz>')
expect 2 "case.xml:[0-9]+ <height>: the column's height must be positive" "$solver" "$d" -q --tmax 0.01
d=$(gauge maxzdist '<maxz name="m"><point0 x="0.5" y="0" z="0"/><height value="1"/><distlimit value="0.02" coefdp="1"/></maxz>')
expect 2 "case.xml:[0-9]+ <distlimit>: <distlimit> needs exactly one of value" "$solver" "$d" -q --tmax 0.01
d=$(gauge flownormal '<flow name="q"><point x="0.5" y="0" z="0"/><normal x="0" y="1" z="0"/></flow>')
expect 2 "case.xml:[0-9]+ <normal>: the section's normal is zero in the x-z plane" "$solver" "$d" -q --tmax 0.01
d=$(gauge flownopoint '<flow name="q"><normal x="1" y="0" z="0"/></flow>')
expect 2 "case.xml:[0-9]+ <flow>: missing <point>" "$solver" "$d" -q --tmax 0.01
d=$(gauge runupsame '<runup name="r"><point0 x="0.5" y="0" z="0"/><point2 x="0.5" y="0" z="0"/></runup>')
expect 2 "case.xml:[0-9]+ <runup>: point0 and point2 are the same point" "$solver" "$d" -q --tmax 0.01
d=$(gauge mesh '<mesh name="g"/>')
expect 2 "case.xml:[0-9]+ <mesh>: the gauge type <mesh> is not supported yet" "$solver" "$d" -q --tmax 0.01
exit $fail
