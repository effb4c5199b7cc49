#!/usr/bin/env bash
# The interaction pass as the case grows, in one process: DualSPHysics's CaseDambreak geometry at
# a ladder of dp, a whole pass and the fluid targets alone (bench_interaction), REPS repetitions
# interleaved at random (a slow spell of the shared machine falls on every size alike). Writes
# OUT/interaction_scale.csv, one row per size and measurement with the medians: ns per
# particle, ns per pair within the support, pairs per particle (or per fluid target).
#   bench/interaction_scale.sh [BUILD_DIR] [REPS] [OUT] [THREADS] [DP ...]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build/release}
reps=${2:-5}
out=${3:-$here/docs/data}
threads=${4:-1}
shift $(( $# < 4 ? $# : 4 ))
ladder=("$@")
[ ${#ladder[@]} -gt 0 ] || ladder=(0.02 0.0085 0.005 0.003 0.002)
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
dirs=()
for dp in "${ladder[@]}"; do
  mkdir -p "$work/$dp"
  sed "s/dp=\"0.0085\"/dp=\"$dp\"/" "$here/cases/dambreak3d/dambreak3d_Def.xml" > "$work/$dp/case_Def.xml"
  "$build/gencase/gencase" -q "$work/$dp/case_Def.xml" "$work/$dp/run"
  dirs+=("$work/$dp/run")
done
OMP_WAIT_POLICY=PASSIVE "$build/bench/bench_interaction" "${dirs[@]}" --threads "$threads" \
  --benchmark_repetitions="$reps" --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true --benchmark_out="$work/bench.json" --benchmark_out_format=json
/usr/bin/python3 - "$work/bench.json" "$out/interaction_scale.csv" "$work" "$threads" <<'PY'
import json, re, sys
bench, csv_path, work, threads = sys.argv[1], sys.argv[2], sys.argv[3] + "/", sys.argv[4]
rows = []
for b in json.load(open(bench))["benchmarks"]:
    if b.get("aggregate_name") != "median":
        continue
    m = re.match(r"(pass|fluid)/([^/]+)/run", b["run_name"].replace(work, ""))
    if m.group(1) == "fluid":
        rows.append((float(m.group(2)), "fluid targets", b["targets"], "", b["ns/pair"], b["pairs/target"], b["real_time"]))
    else:
        rows.append((float(m.group(2)), "whole pass", b["particles"], "%.1f" % b["ns/particle"], b["ns/pair"],
                     b["pairs/particle"], b["real_time"]))
rows.sort(key=lambda r: (-r[0], r[1]))
with open(csv_path, "w") as f:
    f.write("dp,measured,threads,particles_or_targets,ns_per_particle,ns_per_pair,pairs_per_particle_or_target,median_ms\n")
    for r in rows:
        f.write("%g,%s,%s,%d,%s,%.3f,%.1f,%.1f\n" % (r[0], r[1], threads, r[2], r[3], r[4], r[5], r[6]))
        print("%-7g %-18s %10d  ns/pair %.3f" % (r[0], r[1], r[2], r[4]))
PY
echo "wrote $out/interaction_scale.csv"
