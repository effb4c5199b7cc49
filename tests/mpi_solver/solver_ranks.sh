#!/usr/bin/env bash
# The solver gives the same parts for any number of ranks: runs one case at 1 rank and at each
# of the given rank counts (oversubscribed, one thread each, repartitioning whenever the load
# drifts past the tolerance, so that steps after rebalances are compared too) and compares
# every part file's datasets and attributes exactly (h5diff without tolerance) with the
# 1-rank run, and the files' bytes.
#
# usage: solver_ranks.sh MPIEXEC GENCASE SOLVER CASE_DEF.xml WORKDIR "N1 N2 ..." TOL INTERVAL [MPI options...]
# With INTERVAL 1 the first rebalance must come right after the first step. SOLVER_OPTIONS
# (environment) adds solver options to every run; EXPECT_POSITIVE names a run.json count that
# must be above zero in the 1-rank run (the feature under test acted).
set -euo pipefail
mpiexec=$1 gencase=$2 solver=$3 def=$4 work=$5 counts=$6 tolerance=$7 interval=$8
shift 8
mpi_options=("$@")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export OMP_WAIT_POLICY=PASSIVE
rm -rf "$work"
mkdir -p "$work"
"$gencase" "$def" "$work/base" > "$work/gencase.log"

run() {  # run N DIR
  local n=$1 dir=$2
  rm -rf "$dir"
  cp -r "$work/base" "$dir"
  # shellcheck disable=SC2086
  "$mpiexec" -n "$n" "${mpi_options[@]}" "$solver" "$dir" --threads 1 -q ${SOLVER_OPTIONS:-} \
    --balance-tolerance "$tolerance" --balance-interval "$interval" > "$dir.out" 2>&1 || {
    echo "FAIL: $n ranks exited with $?"; cat "$dir.out"; exit 1; }
}

run 1 "$work/np1"
parts=$(cd "$work/np1/parts" && ls part_*.h5)
if [ -n "${EXPECT_POSITIVE:-}" ]; then
  value=$(grep -o "\"$EXPECT_POSITIVE\": [0-9]*" "$work/np1/run.json" | grep -o '[0-9]*$' || true)
  [ -n "$value" ] && [ "$value" -gt 0 ] || { echo "FAIL: run.json's $EXPECT_POSITIVE is '${value}' in the 1-rank run, not above 0"; exit 1; }
  echo "1 rank: $EXPECT_POSITIVE $value"
fi
[ "$(echo "$parts" | wc -l)" -ge 3 ] || { echo "FAIL: the 1-rank run wrote fewer than 3 parts"; exit 1; }
status=0
for n in $counts; do
  run "$n" "$work/np$n"
  if [ "$n" -gt 1 ] && ! grep -q "Rebalance at step" "$work/np$n/run.log"; then
    echo "FAIL: $n ranks: no rebalance happened, so no step after one was compared"; status=1
  fi
  if [ "$n" -gt 1 ] && [ "$interval" = 1 ] && ! grep -q "Rebalance at step 1:" "$work/np$n/run.log"; then
    echo "FAIL: $n ranks: no rebalance right after the first step"; status=1
  fi
  for p in $parts; do
    if ! h5diff -q "$work/np1/parts/$p" "$work/np$n/parts/$p"; then
      echo "FAIL: $n ranks: parts/$p differs from the 1-rank run:"
      h5diff -r "$work/np1/parts/$p" "$work/np$n/parts/$p" | head -20
      status=1
    fi
  done
  if [ -f "$work/np1/parts/excluded.h5" ] && ! cmp -s "$work/np1/parts/excluded.h5" "$work/np$n/parts/excluded.h5"; then
    echo "FAIL: $n ranks: parts/excluded.h5 differs from the 1-rank run"; status=1
  fi
  if [ -d "$work/np1/gauges" ]; then
    for g in "$work"/np1/gauges/*.csv; do
      cmp -s "$g" "$work/np$n/gauges/$(basename "$g")" || { echo "FAIL: $n ranks: gauges/$(basename "$g") differs from the 1-rank run"; status=1; }
    done
  fi
  if [ -d "$work/np1/floating" ]; then
    for g in "$work"/np1/floating/*.csv; do
      cmp -s "$g" "$work/np$n/floating/$(basename "$g")" || { echo "FAIL: $n ranks: floating/$(basename "$g") differs from the 1-rank run"; status=1; }
    done
  fi
  if ! h5diff -q "$work/np1/checkpoint.h5" "$work/np$n/checkpoint.h5"; then
    echo "FAIL: $n ranks: checkpoint.h5 differs from the 1-rank run"; status=1
  fi
  for p in $parts checkpoint.h5; do
    [ "$p" = checkpoint.h5 ] && a="$work/np1/$p" b="$work/np$n/$p" || { a="$work/np1/parts/$p"; b="$work/np$n/parts/$p"; }
    cmp -s "$a" "$b" || { echo "FAIL: $n ranks: $p holds the same data but not the same bytes"; status=1; }
  done
  echo "$n ranks: $(echo "$parts" | wc -l) parts and the checkpoint identical to 1 rank, byte for byte; $(grep -c 'Rebalance at step' "$work/np$n/run.log" || true) rebalances"
done
exit $status
