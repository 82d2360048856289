#!/usr/bin/env bash
# Runs ovoid under valgrind memcheck (not part of CI: slow): the demo, `ovoid classify` on the
# demo pairs, `ovoid check` on a shared clip and `ovoid fit` on a shared mesh (each skipped with a
# message when ../shared/data, or OVOID_SHARED_DATA, lacks it), and `ovoid check` on a bad BVH
# (the error path). Every step runs, whatever the others gave; the script fails (exit 1) when any
# step had a memory error or a definite/indirect leak, naming each such step. Suppressions for
# Debian's own libraries go in scripts/valgrind.supp (each documented there: today one, Mesa 22.3's
# OSMesa). The temporary folder is removed on every exit.
# Usage: scripts/valgrind.sh [BUILD_DIR]   (default build/, built by scripts/build.sh)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
ovoid="$build/app/ovoid"
[ -x "$ovoid" ] || { echo "valgrind.sh: build ovoid first (scripts/build.sh)" >&2; exit 2; }
command -v valgrind > /dev/null || { echo "valgrind.sh: valgrind is missing (scripts/setup.sh)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
vg=(valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect -q
    --suppressions="$here/scripts/valgrind.supp")
failed=()
run() {
  echo "valgrind: ovoid $*" >&2
  # ovoid's own exit codes (0, 1 = collisions found, 2 = input error) are fine here; 99 is
  # valgrind's error exit.
  local status=0
  "${vg[@]}" "$ovoid" "$@" > "$out/stdout" 2> "$out/stderr" || status=$?
  if [ $status -gt 2 ]; then
    cat "$out/stderr" >&2
    if [ $status -eq 99 ]; then
      echo "valgrind: memory errors or leaks in: ovoid $*" >&2
    else
      echo "valgrind: ovoid $* exited $status" >&2
    fi
    failed+=("ovoid $*")
  fi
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
if [ ${#failed[@]} -gt 0 ]; then
  echo "valgrind: ${#failed[@]} step(s) failed:" >&2
  printf '  %s\n' "${failed[@]}" >&2
  exit 1
fi
echo "valgrind: clean" >&2
