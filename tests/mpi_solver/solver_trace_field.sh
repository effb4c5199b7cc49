#!/usr/bin/env bash
# A field declared in one line of the schema (Field::trace, BREAKWATER_TRACE_FIELD=1) travels
# through the sort, migration and repartitions at 1-4 ranks, the halo exchange and its refresh
# (the solver checks every halo row against its id at each step), a checkpoint at one rank
# count and a restart at another, and the part files, and comes back intact: every part and
# checkpoint holds trace = splitmix64(id) for every row (computed here independently), and the
# particle columns are the same bytes as those of a run without the field.
#
# usage: solver_trace_field.sh MPIEXEC GENCASE SOLVER CASE_DEF.xml WORKDIR TMAX
set -euo pipefail
mpiexec=$1 gencase=$2 solver=$3 def=$4 work=$5 tmax=$6
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export OMP_WAIT_POLICY=PASSIVE
rm -rf "$work"
mkdir -p "$work"
"$gencase" "$def" "$work/base" > "$work/gencase.log"
tout=$(awk "BEGIN { print $tmax / 4 }")
thalf=$(awk "BEGIN { print $tmax / 2 }")

run() {  # run N DIR TRACE [options]
  local n=$1 dir=$2 trace=$3
  shift 3
  BREAKWATER_TRACE_FIELD=$trace "$mpiexec" -n "$n" "$solver" "$dir" --threads 1 -q --tmax "$tmax" --tout "$tout" \
    --balance-tolerance 1.0 --balance-interval 3 "$@" > "$dir.out" 2>&1
}

status=0
check_trace() {  # check_trace DIR LABEL: trace = splitmix64(id) in every part and the checkpoint
  /usr/bin/python3 - "$1" "$2" <<'PY' || status=1
import glob, sys
import h5py, numpy as np
run, label = sys.argv[1], sys.argv[2]
def splitmix(ids):
    with np.errstate(over="ignore"):
        z = ids.astype(np.uint64) + np.uint64(0x9E3779B97F4A7C15)
        z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
        z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
        return z ^ (z >> np.uint64(31))
files = sorted(glob.glob(run + "/parts/part_*.h5")) + [run + "/checkpoint.h5"]
bad = 0
for path in files:
    with h5py.File(path, "r") as f:
        if "trace" not in f:
            print(f"FAIL {label}: {path} has no trace dataset"); bad += 1; continue
        ids, trace = f["id"][:], f["trace"][:]
        if trace.shape != ids.shape or not np.array_equal(trace, splitmix(ids)):
            print(f"FAIL {label}: {path}: {np.count_nonzero(trace != splitmix(ids))} rows with a wrong trace"); bad += 1
print(f"{label}: trace intact in {len(files) - bad} of {len(files)} files")
sys.exit(1 if bad else 0)
PY
}
same_columns() {  # same_columns DIR LABEL: the particle columns as in the run without the field
  local p d
  for p in $(cd "$work/plain/parts" && ls part_*.h5); do
    for d in pos vel rho id type mk; do
      h5diff -q "$work/plain/parts/$p" "$1/parts/$p" "/$d" "/$d" ||
        { echo "FAIL $2: parts/$p /$d differs from the run without the trace field"; status=1; }
    done
  done
}

cp -r "$work/base" "$work/plain"
run 1 "$work/plain" 0 || { echo "FAIL: the run without the field"; cat "$work/plain.out"; exit 1; }
for n in 1 2 3 4; do
  cp -r "$work/base" "$work/np$n"
  run "$n" "$work/np$n" 1 || { echo "FAIL: $n ranks with the trace field exited $?"; cat "$work/np$n.out"; exit 1; }
  if [ "$n" -gt 1 ] && ! grep -q "Rebalance at step" "$work/np$n/run.log"; then
    echo "FAIL: $n ranks: no repartition, so no migration after one was checked"; status=1
  fi
  check_trace "$work/np$n" "$n ranks"
  same_columns "$work/np$n" "$n ranks"
done
# Checkpoint at 3 ranks half-way, restart at 2.
cp -r "$work/base" "$work/restart"
BREAKWATER_TRACE_FIELD=1 "$mpiexec" -n 3 "$solver" "$work/restart" --threads 1 -q --tmax "$thalf" --tout "$tout" \
  > "$work/restart1.out" 2>&1 || { echo "FAIL: first half at 3 ranks"; cat "$work/restart1.out"; exit 1; }
run 2 "$work/restart" 1 --restart || { echo "FAIL: restart at 2 ranks"; cat "$work/restart.out"; exit 1; }
check_trace "$work/restart" "checkpoint at 3 ranks, restart at 2"
same_columns "$work/restart" "restart"
# A checkpoint without the field cannot be continued with it: a clear refusal, not a guess.
if run 2 "$work/plain" 1 --restart; then
  echo "FAIL: a restart with the trace field from a checkpoint without it ran"; status=1
elif ! grep -q "holds no trace dataset" "$work/plain.out"; then
  echo "FAIL: the refusal does not say what is missing:"; cat "$work/plain.out"; status=1
fi
[ $status = 0 ] && echo "trace field intact at 1-4 ranks and across a restart 3 -> 2; particle columns unchanged"
exit $status
