#!/usr/bin/env bash
# Runs ovoid under valgrind memcheck (not part of CI: slow): the demo, `ovoid classify` on the
# demo pairs, `ovoid check` on a shared clip and `ovoid fit` on a shared mesh (each skipped with a
# message when ../shared/data, or OVOID_SHARED_DATA, lacks it), and `ovoid check` on a bad BVH
# (the error path). Fails on any memory error or definite/indirect leak. Suppressions for Debian's own
# libraries, where needed, go in scripts/valgrind.supp (documented there).
# Usage: scripts/valgrind.sh [BUILD_DIR]   (default build/, built by scripts/build.sh)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
ovoid="$build/app/ovoid"
[ -x "$ovoid" ] || { echo "valgrind.sh: build ovoid first (scripts/build.sh)" >&2; exit 2; }
out=$(mktemp -d)
vg=(valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect -q
    --suppressions="$here/scripts/valgrind.supp")
run() {
  echo "valgrind: ovoid $*" >&2
  # ovoid's own exit codes (0, 1 = collisions found, 2 = input error) are fine here; 99 is
  # valgrind's error exit.
  "${vg[@]}" "$ovoid" "$@" > "$out/stdout" 2> "$out/stderr" || {
    status=$?
    [ $status -le 2 ] || cat "$out/stderr" >&2
    [ $status -eq 99 ] && { echo "valgrind: memory errors in: ovoid $*" >&2; exit 1; }
    [ $status -le 2 ] || { echo "valgrind: ovoid $* exited $status" >&2; exit 1; }
  }
}
run demo --out "$out/demo"
run classify "$here/assets/pairs/demo_pairs.csv"
data=${OVOID_SHARED_DATA:-$here/../shared/data}
clip="$data/cmu_131_01_mj_start_walk_stop.bvh"
mesh="$data/spot_cow_lowres.obj"
if [ -f "$clip" ]; then run check "$clip" --json "$out/check.json"; else echo "valgrind: $clip absent, check skipped" >&2; fi
if [ -f "$mesh" ]; then run fit "$mesh"; else echo "valgrind: $mesh absent, fit skipped" >&2; fi
printf 'HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 1 Xposition\n}\nMOTION\nFrames: 1000000000\nFrame Time: 0.1\n0\n' > "$out/bad.bvh"
run check "$out/bad.bvh"
echo "valgrind: clean" >&2
