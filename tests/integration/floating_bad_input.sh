#!/usr/bin/env bash
# Floating bodies' bad input and run-time failures give one message naming the file and line
# and a non-zero exit: a body thrown out of the simulation domain (gravity reversed on the
# bounce case), a run directory whose case.xml lacks the values gencase computes, a restart from
# a checkpoint without the bodies' state.
# usage: floating_bad_input.sh GENCASE SOLVER CONTACT_BOUNCE_DEF.xml WORKDIR
set -uo pipefail
gencase=$1 solver=$2 def=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
status=0
expect() {  # expect NAME RC PATTERN COMMAND...
  local name=$1 rc=$2 pattern=$3
  shift 3
  "$@" > "$work/$name.out" 2>&1
  local got=$?
  if [ "$got" != "$rc" ] || ! grep -q "$pattern" "$work/$name.out"; then
    echo "FAIL: $name: exit $got (expected $rc), output:"; cat "$work/$name.out"; status=1
  else
    echo "$name: exit $got, $(grep -m1 "$pattern" "$work/$name.out" | cut -c1-200)"
  fi
}
sed 's#<gravity x="0" y="0" z="-9.81" />#<gravity x="0" y="0" z="9.81" />#' "$def" > "$work/up_Def.xml"
"$gencase" -q "$work/up_Def.xml" "$work/up" || exit 1
expect out_of_domain 2 "case.xml:[0-9]* <floating>: floating mkbound=1 left the simulation domain" \
  "$solver" "$work/up" -q --threads 1
"$gencase" -q "$def" "$work/bare" || exit 1
sed -i '/<massbody/d;/<masspart/d' "$work/bare/case.xml"
expect unresolved 2 "lacks its mass, centre or inertia" "$solver" "$work/bare" -q --threads 1
"$gencase" -q "$def" "$work/plain" || exit 1
"$solver" "$work/plain" -q --threads 1 --tmax 0.01 || exit 1
/usr/bin/python3 -c "
import h5py
with h5py.File('$work/plain/checkpoint.h5', 'a') as f:
    del f.attrs['module_floating']
"
expect no_body_state 3 "checkpoint holds no state for the case's 1 floating bodies" \
  "$solver" "$work/plain" -q --threads 1 --restart
exit $status
