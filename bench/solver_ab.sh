#!/usr/bin/env bash
# Two solver builds side by side in one run: the same cases (the 3D dam break, 171,496
# particles, and the 2D dam break, 21,001), a fixed number of steps, on 1 and 2 threads and on
# 2 ranks of one thread, the two binaries alternating run by run (old first in even repeats,
# new first in odd ones) so that a drift of the machine touches both alike. Prints each one's median ns per particle-step and peak bytes
# per particle, and the ratio new / old of the medians.
#   bench/solver_ab.sh OLD_BUILD NEW_BUILD [STEPS] [REPEAT]
# (a build folder holds gencase/gencase and solver/solver; scripts/same_bits.sh's
# SAME_BITS_KEEP=1 leaves one of an older commit). AB_CASES (default "dambreak3d dambreak2d")
# and AB_CONFIGS (default "1 1,1 2,2 1": ranks and threads) narrow a rerun.
set -euo pipefail
old=$1 new=$2
steps=${3:-100}
repeat=${4:-5}
here=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMP_WAIT_POLICY=PASSIVE

figures() {  # figures RUNDIR: ns per particle-step and peak bytes per particle from run.json
  /usr/bin/python3 - "$1/run.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(j["ns_per_particle_step"], j["peak_memory_bytes"] / j["particles"])
PY
}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

printf '%-11s %-9s %12s %12s %7s %10s %10s\n' case config "old ns" "new ns" new/old "old B/p" "new B/p"
IFS=, read -r -a configs <<< "${AB_CONFIGS:-1 1,1 2,2 1}"
for name in ${AB_CASES:-dambreak3d dambreak2d}; do
  "$new/gencase/gencase" -q "$here/cases/$name/${name}_Def.xml" "$work/$name"
  for config in "${configs[@]}"; do
    read -r ranks threads <<< "$config"
    : > "$work/old.txt"
    : > "$work/new.txt"
    for ((r = 0; r < repeat; r++)); do
      # The order alternates too: on this machine the second of two back-to-back runs is
      # the slower by up to 10 %, whichever binary it is.
      sides="old new"
      ((r % 2)) && sides="new old"
      for side in $sides; do
        build=$old
        [[ $side == new ]] && build=$new
        rm -rf "$work/run"
        cp -r "$work/$name" "$work/run"
        if [[ $ranks == 1 ]]; then
          "$build/solver/solver" -q --threads "$threads" --steps "$steps" --tout 1000 "$work/run" > /dev/null
        else
          mpirun -n "$ranks" "$build/solver/solver" -q --threads "$threads" --steps "$steps" --tout 1000 \
            "$work/run" > /dev/null
        fi
        figures "$work/run" >> "$work/$side.txt"
      done
    done
    o_ns=$(cut -d' ' -f1 "$work/old.txt" | median) n_ns=$(cut -d' ' -f1 "$work/new.txt" | median)
    o_b=$(cut -d' ' -f2 "$work/old.txt" | median) n_b=$(cut -d' ' -f2 "$work/new.txt" | median)
    printf '%-11s %-9s %12.1f %12.1f %7.3f %10.0f %10.0f\n' "$name" "${ranks}r x ${threads}t" "$o_ns" "$n_ns" \
      "$(awk "BEGIN { print $n_ns / $o_ns }")" "$o_b" "$n_b"
  done
done
echo "(medians of $repeat alternating runs of $steps steps; $(nproc) cores; $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs))"
