#!/usr/bin/env bash
# measuretool on bad input: one "measuretool: error:" line naming the file, line or option and
# what to do, exit code 2 (bad input) or 3 (file error), and no CSV under its final name (an
# earlier CSV is left as it was). A point outside the particles is reported, not an error.
#   measuretool_bad_input.sh GENCASE MEASURETOOL CASE_XML OUTDIR
set -uo pipefail
gencase=$1 measuretool=$2 case_xml=$3 dir=$4
rm -rf "$dir" && mkdir -p "$dir"
"$gencase" -q "$case_xml" "$dir/run" || { echo "FAIL: gencase"; exit 1; }
mkdir -p "$dir/run/parts"
cp "$dir/run/initial.h5" "$dir/run/parts/part_0000.h5"
cp "$dir/run/initial.h5" "$dir/run/parts/part_0001.h5"
fail=0

# expect CODE PATTERN ARGS...: exit code CODE, stderr matching PATTERN, no CSV, no temporary.
expect() {
  local code=$1 pattern=$2
  shift 2
  rm -f "$dir/out.csv" "$dir/out_points.csv"
  "$measuretool" "$@" > "$dir/stdout.txt" 2> "$dir/stderr.txt"
  local rc=$?
  if [[ $rc -ne $code ]]; then
    echo "FAIL: exit code $rc, expected $code: measuretool $*"; cat "$dir/stderr.txt"; fail=1; return
  fi
  if ! grep -qE "$pattern" "$dir/stderr.txt"; then
    echo "FAIL: message does not match '$pattern': measuretool $*"; cat "$dir/stderr.txt"; fail=1; return
  fi
  if [[ $code -ne 0 && ( -e "$dir/out.csv" || -n "$(ls -A "$dir" | grep '\.tmp')" ) ]]; then
    echo "FAIL: a CSV or temporary file was left after the error: measuretool $*"; fail=1; return
  fi
  echo "ok ($rc): $(head -n 1 "$dir/stderr.txt")"
}

csv=(--csv "$dir/out.csv")
expect 3 "error: $dir/nowhere: no such run directory" "$dir/nowhere" --point 0.5,0,0.2 "${csv[@]}"
mkdir -p "$dir/empty"
expect 3 "error: $dir/empty/parts: no parts folder: run the solver" "$dir/empty" --point 0.5,0,0.2 "${csv[@]}"
expect 3 "error: .*part_0007.h5: no such part \(--first 7\); the run has parts 0 to 1" \
  "$dir/run" --first 7 --point 0.5,0,0.2 "${csv[@]}"
mkdir -p "$dir/holes/parts"
cp "$dir/run/initial.h5" "$dir/holes/parts/part_0000.h5"
cp "$dir/run/initial.h5" "$dir/holes/parts/part_0002.h5"
expect 3 "error: .*part_0001.h5: missing: the parts around it are there" "$dir/holes" --point 0.5,0,0.2 "${csv[@]}"
printf 'POINTS\n0.5 0 0.2\n0.5 0 zero\n' > "$dir/points.txt"
expect 2 "error: $dir/points.txt:3: 'zero' is not a \(finite\) number; write one point per line" \
  "$dir/run" --points "$dir/points.txt" "${csv[@]}"
printf '0.5 0 0.2\n' > "$dir/nokeyword.txt"
expect 2 "error: $dir/nokeyword.txt:1: .* comes before any POINTS or POINTSLIST line" \
  "$dir/run" --points "$dir/nokeyword.txt" "${csv[@]}"
expect 3 "error: $dir/missing.txt: cannot open the points file" "$dir/run" --points "$dir/missing.txt" "${csv[@]}"
expect 2 "error: --vars 'vel,velx': unknown variable 'velx'; the variables are vel, rho, press, mass, kcorr" \
  "$dir/run" --point 0.5,0,0.2 --vars vel,velx "${csv[@]}"
expect 2 "error: --point '0.5,0': expected x,y,z" "$dir/run" --point 0.5,0 "${csv[@]}"
expect 2 "error: --swl 'level=0.5,0,0.1': expected 2 or 3 parts" "$dir/run" --swl level=0.5,0,0.1 "${csv[@]}"
expect 2 "error: --maxz 'top=0.5,0,0:-1': the height '-1' is not a positive number" "$dir/run" --maxz top=0.5,0,0:-1 "${csv[@]}"
expect 2 "error: --maxz '=0.5,0,0:1': missing 'NAME='" "$dir/run" --maxz =0.5,0,0:1 "${csv[@]}"
expect 2 "error: --runup 'r=0.5,0,0:0.5,0,0': both ends are the same point" "$dir/run" --runup r=0.5,0,0:0.5,0,0 "${csv[@]}"
expect 2 "error: --flow 'q=0.5,0,0': expected 2 parts" "$dir/run" --flow q=0.5,0,0 "${csv[@]}"
expect 2 "error: --flow 'q=0.5,0,0:0,0,0': the normal is zero" "$dir/run" --flow q=0.5,0,0:0,0,0 "${csv[@]}"
expect 2 "error: --flow q: the normal has no component in the x-z plane" "$dir/run" --flow q=0.5,0,0:0,1,0 "${csv[@]}"
expect 2 "error: --grid: the grid's files need a folder; give --grid-out DIR" "$dir/run" --grid 0,0,0:1,0,1:0.01
expect 2 "error: --isosurface: the kernel sum's level must be in \(0, 1\)" "$dir/run" --grid 0,0,0:1,0,1:0.01 --grid-out "$dir/g" --isosurface 2
expect 2 "error: --grid-out: is for a grid, and no --grid is given" "$dir/run" --grid-out "$dir/g" "${csv[@]}"
expect 2 "error: --grid '0,0,0:1,0,1:x': the spacing 'x' is not a positive number" "$dir/run" --grid 0,0,0:1,0,1:x --grid-out "$dir/g"
expect 2 "error: --grid '0,0,0:1,0,1:1e-6': 1000001 x 1 x 1000001 = .* points need .* GiB while they are written, and this machine has .* GiB available" \
  "$dir/run" --grid 0,0,0:1,0,1:1e-6 --grid-out "$dir/g"
[[ ! -e "$dir/g" ]] || { echo "FAIL: a refused grid left its folder"; fail=1; }
expect 3 "error: .*initial.h5: holds no normals, which --wall places its sensors from: gencase writes them for cases with mDBC" "$dir/run" --wall 0 "${csv[@]}"
expect 2 "error: --wall 'x:0.01': 'x' is not a boundary mk" "$dir/run" --wall x:0.01 "${csv[@]}"
expect 2 "error: --wall '0:-1': the offset '-1' is not a number >= 0" "$dir/run" --wall 0:-1 "${csv[@]}"
expect 2 "error: --peaks: is each point's peak pressure: no point or no press" "$dir/run" --swl a=0.5,0,0:0.5,0,1 --peaks "$dir/peaks.csv" "${csv[@]}"
expect 2 "error: --maxz top: the name is used twice" "$dir/run" --swl top=0.5,0,0:0.5,0,1 --maxz top=0.5,0,0:1 "${csv[@]}"
expect 2 "error: --types 'water': unknown particle type 'water'" "$dir/run" --point 0.5,0,0.2 --types water "${csv[@]}"
expect 2 "error: command line: nothing to write; give --csv FILE" "$dir/run" --point 0.5,0,0.2
expect 2 "error: command line: nothing to measure" "$dir/run" "${csv[@]}"
expect 2 "(Error|error|unknown|not expected|following argument)" "$dir/run" --point 0.5,0,0.2 --no-such-option "${csv[@]}"
expect 3 "error: $dir/no/out.csv: the folder $dir/no for --csv does not exist" "$dir/run" --point 0.5,0,0.2 --csv "$dir/no/out.csv"

# A corrupt part: the file error names it; an earlier CSV is left untouched.
mkdir -p "$dir/corrupt/parts"
cp "$dir/run/initial.h5" "$dir/corrupt/parts/part_0000.h5"
head -c 3000 "$dir/run/initial.h5" > "$dir/corrupt/parts/part_0001.h5"
echo "earlier" > "$dir/keep.csv"
"$measuretool" "$dir/corrupt" --point 0.5,0,0.2 --csv "$dir/keep.csv" 2> "$dir/stderr.txt"
rc=$?
if [[ $rc -ne 3 ]] || ! grep -q "error: $dir/corrupt/parts/part_0001.h5: " "$dir/stderr.txt" \
   || [[ "$(cat "$dir/keep.csv")" != "earlier" ]] || ls -A "$dir" | grep -q '\.tmp'; then
  echo "FAIL: corrupt part (exit $rc):"; cat "$dir/stderr.txt"; fail=1
else
  echo "ok ($rc): $(head -n 1 "$dir/stderr.txt")"
fi

# A point outside the particles: reported, the dummy in the CSV, exit 0.
expect 0 "warning: point p1 \(50, 0, 0.2\) lies outside the particles .* in 2 of 2 parts" \
  "$dir/run" --point 0.5,0,0.2 --point 50,0,0.2 --vars rho --dummy -9999 "${csv[@]}"
if [[ "$(tail -n 1 "$dir/out.csv" | cut -d, -f3)" != "-9999" ]]; then
  echo "FAIL: the point outside is not the dummy:"; cat "$dir/out.csv"; fail=1
fi
[[ $fail -eq 0 ]] && echo "PASS"
exit $fail
