#!/usr/bin/env bash
# Same bits as before: builds an earlier commit into a temporary folder (the release preset,
# gencase and solver only), runs every case of cases/ for a few steps with the old and the
# current binaries (1 and 2 threads on one rank, 2 to 4 ranks with one thread each, and a
# restart at another rank count), and compares every file the runs write (initial.h5, the
# parts, parts/excluded.h5, the checkpoint and the gauges' CSV) byte for byte.
#
#   scripts/same_bits.sh [OLD_COMMIT [NEW_BUILD_DIR]]
#     OLD_COMMIT     the commit to compare against (default: HEAD~1)
#     NEW_BUILD_DIR  a build of the current tree (default: build/release, built if needed)
#
# Environment: SAME_BITS_OLD_BUILD (a build folder of OLD_COMMIT to use instead of building
# one), SAME_BITS_STEPS (default 40), SAME_BITS_TOUT (default 0.0005 s: several parts
# within the steps), SAME_BITS_CASES (default: every *_Def.xml under cases/), SAME_BITS_WORK
# (default: a new temporary folder, removed at the end unless SAME_BITS_KEEP=1).
# A case the old gencase refuses (a scene of a feature the old commit lacks) is reported and
# skipped. Exits 0 when every file is identical, 1 when one differs (listed), 2 on usage errors.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
old=${1:-HEAD~1}
new_build=${2:-$root/build/release}
steps=${SAME_BITS_STEPS:-40}
tout=${SAME_BITS_TOUT:-0.0005}
old_sha=$(git rev-parse --verify "$old^{commit}") || { echo "same_bits: '$old' is not a commit" >&2; exit 2; }

work=${SAME_BITS_WORK:-$(mktemp -d /tmp/same_bits.XXXXXX)}
mkdir -p "$work"
cleanup() {
  git -C "$root" worktree remove --force "$work/old_src" > /dev/null 2>&1 || true
  [[ ${SAME_BITS_KEEP:-0} == 1 ]] || rm -rf "$work"
}
trap cleanup EXIT

export OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMP_WAIT_POLICY=PASSIVE

old_build=${SAME_BITS_OLD_BUILD:-$work/old_build}
if [[ -z ${SAME_BITS_OLD_BUILD:-} ]]; then
  echo "same_bits: building ${old_sha:0:12} in $old_build"
  git worktree add --detach "$work/old_src" "$old_sha" > /dev/null 2>&1
  cmake -S "$work/old_src" -B "$old_build" -DCMAKE_BUILD_TYPE=Release -DBREAKWATER_NATIVE=ON \
    > "$work/old_cmake.log"
  cmake --build "$old_build" -j 2 --target gencase solver > "$work/old_build.log"
fi
if [[ ! -x $new_build/solver/solver ]]; then
  cmake --preset release > /dev/null
  cmake --build --preset release --target gencase solver > "$work/new_build.log"
fi

old_gencase=$old_build/gencase/gencase old_solver=$old_build/solver/solver
new_gencase=$new_build/gencase/gencase new_solver=$new_build/solver/solver

mapfile -t defs < <(if [[ -n ${SAME_BITS_CASES:-} ]]; then printf '%s\n' $SAME_BITS_CASES; else ls cases/*/*_Def.xml; fi)

status=0
compared=0
new_scenes=0
# compare LABEL DIR_OLD DIR_NEW: every file the runs wrote, byte for byte.
compare() {
  local label=$1 a=$2 b=$3 f
  local files
  files=$(cd "$a" && find . -type f \( -name '*.h5' -o -name '*.csv' -o -name '*.xdmf' \) | sort)
  if [[ $files != "$(cd "$b" && find . -type f \( -name '*.h5' -o -name '*.csv' -o -name '*.xdmf' \) | sort)" ]]; then
    echo "DIFFER $label: the runs wrote different files"; diff <(cd "$a" && find . -type f | sort) \
      <(cd "$b" && find . -type f | sort) | head; status=1; return
  fi
  for f in $files; do
    compared=$((compared + 1))
    if ! cmp -s "$a/$f" "$b/$f"; then
      echo "DIFFER $label: $f"; status=1
      [[ $f == *.h5 ]] && h5diff -r "$a/$f" "$b/$f" 2>&1 | head -8
    fi
  done
}

# run BIN_SOLVER DIR RANKS THREADS [extra options]
run() {
  local solver=$1 dir=$2 ranks=$3 threads=$4
  shift 4
  local log="$dir.out"
  if [[ $ranks == 1 ]]; then
    "$solver" "$dir" --threads "$threads" -q --steps "$steps" --tout "$tout" "$@" > "$log" 2>&1
  else
    mpirun -n "$ranks" "$solver" "$dir" --threads "$threads" -q --steps "$steps" --tout "$tout" \
      --balance-interval 5 --balance-tolerance 1.0 "$@" > "$log" 2>&1
  fi || { local rc=$?; [[ $rc == 5 ]] || { echo "FAIL: $solver $dir ($ranks ranks) exited $rc"; tail -5 "$log"; status=1; }; }
}

for def in "${defs[@]}"; do
  name=$(basename "$def" _Def.xml)
  c=$work/$name
  mkdir -p "$c"
  "$new_gencase" "$def" "$c/new_base" -q > "$c/new_gencase.log" 2>&1
  if ! "$old_gencase" "$def" "$c/old_base" -q > "$c/old_gencase.log" 2>&1; then
    # A scene the old commit cannot run (a feature it lacks) has no old bits to keep.
    echo "same_bits: $name is new (the old gencase refuses it: $(tail -1 "$c/old_gencase.log" | cut -c1-160)); not compared"
    new_scenes=$((new_scenes + 1))
    continue
  fi
  compare "$name gencase" "$c/old_base" "$c/new_base"
  for config in "1 1" "1 2" "2 1" "3 1" "4 1"; do
    read -r ranks threads <<< "$config"
    for side in old new; do
      rm -rf "$c/${side}_r${ranks}t${threads}"
      cp -r "$c/old_base" "$c/${side}_r${ranks}t${threads}"
    done
    run "$old_solver" "$c/old_r${ranks}t${threads}" "$ranks" "$threads"
    run "$new_solver" "$c/new_r${ranks}t${threads}" "$ranks" "$threads"
    compare "$name ${ranks} rank(s) ${threads} thread(s)" "$c/old_r${ranks}t${threads}" "$c/new_r${ranks}t${threads}"
  done
  # A restart at another rank count: the 2-rank runs continue on 3 ranks for as many steps.
  run "$old_solver" "$c/old_r2t1" 3 1 --restart
  run "$new_solver" "$c/new_r2t1" 3 1 --restart
  compare "$name restart 2 -> 3 ranks" "$c/old_r2t1" "$c/new_r2t1"
  echo "same_bits: $name done"
done
echo "same_bits: $compared files compared against ${old_sha:0:12}: $([[ $status == 0 ]] && echo 'all identical' || echo 'some differ')$([[ $new_scenes == 0 ]] || echo "; $new_scenes new scene(s) not compared")"
exit $status
