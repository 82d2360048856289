#!/usr/bin/env bash
# Runs ovoid under valgrind memcheck (not part of CI: slow): the demo, and `ovoid classify` on the
# demo pairs. Fails on any memory error or definite/indirect leak. Suppressions for Debian's own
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
  "${vg[@]}" "$ovoid" "$@" > "$out/stdout" 2> "$out/stderr" || {
    status=$?
    cat "$out/stderr" >&2
    [ $status -eq 99 ] && { echo "valgrind: memory errors in: ovoid $*" >&2; exit 1; }
  }
}
run demo --out "$out/demo"
run classify "$here/assets/pairs/demo_pairs.csv"
echo "valgrind: clean" >&2
