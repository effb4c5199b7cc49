#!/usr/bin/env bash
# A run checkpointed at N ranks and restarted at M ranks gives the same parts as one that never
# stopped: 1 rank to TimeMax; N ranks to TimeMax/2 (a checkpoint is written there), then M
# ranks --restart to TimeMax; every part after the restart is compared exactly (h5diff).
#
# usage: solver_restart_ranks.sh MPIEXEC GENCASE SOLVER CASE_DEF.xml WORKDIR N M THALF
set -euo pipefail
mpiexec=$1 gencase=$2 solver=$3 def=$4 work=$5 n=$6 m=$7 thalf=$8
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export OMP_WAIT_POLICY=PASSIVE
rm -rf "$work"
mkdir -p "$work"
"$gencase" "$def" "$work/base" > "$work/gencase.log"
cp -r "$work/base" "$work/whole"
cp -r "$work/base" "$work/split"
"$mpiexec" -n 1 "$solver" "$work/whole" --threads 1 -q > "$work/whole.out" 2>&1 || { cat "$work/whole.out"; exit 1; }
"$mpiexec" -n "$n" "$solver" "$work/split" --threads 1 -q --tmax "$thalf" > "$work/split1.out" 2>&1 || { cat "$work/split1.out"; exit 1; }
[ -f "$work/split/checkpoint.h5" ] || { echo "FAIL: no checkpoint after the first half"; exit 1; }
first_after=$(ls "$work/split/parts" | grep -c '^part_')
"$mpiexec" -n "$m" "$solver" "$work/split" --threads 1 -q --restart > "$work/split2.out" 2>&1 || { cat "$work/split2.out"; exit 1; }
status=0
compared=0
for p in $(cd "$work/whole/parts" && ls part_*.h5); do
  compared=$((compared + 1))
  if ! h5diff -q "$work/whole/parts/$p" "$work/split/parts/$p"; then
    echo "FAIL: parts/$p differs between the uninterrupted run and the restarted one"
    h5diff -r "$work/whole/parts/$p" "$work/split/parts/$p" | head -20
    status=1
  fi
done
for g in "$work"/whole/gauges/*.csv; do
  [ -f "$g" ] || continue
  cmp -s "$g" "$work/split/gauges/$(basename "$g")" || {
    echo "FAIL: gauges/$(basename "$g") differs between the uninterrupted run and the restarted one"
    diff "$g" "$work/split/gauges/$(basename "$g")" | head -5; status=1; }
done
for g in "$work"/whole/floating/*.csv; do
  [ -f "$g" ] || continue
  cmp -s "$g" "$work/split/floating/$(basename "$g")" || {
    echo "FAIL: floating/$(basename "$g") differs between the uninterrupted run and the restarted one"
    diff "$g" "$work/split/floating/$(basename "$g")" | head -5; status=1; }
done
total=$(ls "$work/whole/parts" | grep -c '^part_')
[ "$total" -gt "$first_after" ] || { echo "FAIL: the restart wrote no part"; exit 1; }
echo "checkpoint at $n ranks (t $thalf), restart at $m ranks: $compared parts identical to the uninterrupted 1-rank run ($((total - first_after)) written after the restart)"
exit $status
