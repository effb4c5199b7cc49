#!/usr/bin/env bash
# On this machine's two cores: 2 ranks x 1 thread against 1 rank x 2 threads on the 3D dam
# break (DualSPHysics's CaseDambreak geometry, 171,496 particles), STEPS steps, REPEAT runs of
# each alternating; prints the median ns per particle-step of each, their throughput ratio
# (goal >= 0.9), each rank's compute, communication and halo-wait seconds, the halo size, the
# fraction of passes whose halo had arrived when the interior work ended, and the cost of a
# rebalance (a run that repartitions after every step, --balance-tolerance 1.0).
#   bench/mpi_throughput.sh [BUILD_DIR] [STEPS] [REPEAT]
# SOLVER_OPTIONS (environment) adds solver options to the 2-rank runs (for example
# "--balance-weight cost --balance-tolerance 1.03").
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build/release}
steps=${2:-100}
repeat=${3:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
"$build/gencase/gencase" -q "$here/cases/dambreak3d/dambreak3d_Def.xml" "$work/run"
figures() {
  /usr/bin/python3 - "$work/run/run.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
r = j["per_rank"]
print(j["ns_per_particle_step"], j["halo_passes_hidden"],
      ";".join("rank %d: %d owned, %.0f halo, compute %.2f s, comm %.2f s, wait %.3f s" % (
          x["rank"], x["particles"], x["halo_particles"], x["compute_seconds"], x["communication_seconds"],
          x["wait_seconds"]) for x in r) or "-", sep="|")
PY
}
one=() two=()
for ((k = 0; k < repeat; k++)); do
  mpiexec -n 1 --bind-to none "$build/solver/solver" "$work/run" -q --threads 2 --steps "$steps" --tout 1000
  one+=("$(figures)")
  # shellcheck disable=SC2086  # SOLVER_OPTIONS is a list of words
  mpiexec -n 2 --bind-to none "$build/solver/solver" "$work/run" -q --threads 1 --steps "$steps" --tout 1000 \
    ${SOLVER_OPTIONS:-}
  two+=("$(figures)")
done
median() { printf '%s\n' "$@" | sort -t'|' -k1,1g | sed -n "$((($# + 1) / 2))p"; }
m1=$(median "${one[@]}") m2=$(median "${two[@]}")
ns1=${m1%%|*} ns2=${m2%%|*}
echo "1 rank x 2 threads: $(printf '%.1f' "$ns1") ns per particle-step (median of $repeat)"
echo "2 ranks x 1 thread: $(printf '%.1f' "$ns2") ns per particle-step (median of $repeat)"
echo "throughput ratio (2x1 over 1x2): $(/usr/bin/python3 -c "print('%.3f' % ($ns1 / $ns2))")"
echo "2 ranks, median run: halo already there after interior work in $(echo "$m2" | cut -d'|' -f2) of passes"
echo "$m2" | cut -d'|' -f3 | tr ';' '\n' | sed 's/^/  /'
mpiexec -n 2 --bind-to none "$build/solver/solver" "$work/run" -q --threads 1 --steps "$steps" --tout 1000 \
  --balance-tolerance 1.0 --balance-interval 1
grep "Rebalance at step" "$work/run/run.log" | /usr/bin/python3 -c "
import re, sys, statistics
t = [float(re.search(r'moved, ([0-9.e+-]+) s', l).group(1)) for l in sys.stdin]
m = [int(re.search(r'([0-9]+) particles moved', l).group(1)) for l in open('$work/run/run.log') if 'Rebalance at step' in l]
print('rebalance after every step: %d rebalances, median %.4f s each, median %d particles moved' % (len(t), statistics.median(t), statistics.median(m)))
"
echo "rebalancing run: $(printf '%.1f' "$(figures | cut -d'|' -f1)") ns per particle-step"
echo "($(nproc) cores; $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs))"
