#!/usr/bin/env bash
# Builds everything and runs the whole test suite, from a fresh Debian 12 machine (installs the
# dependencies first). Usage:
#   scripts/test.sh              Release build in build/
#   scripts/test.sh --sanitize   address + undefined sanitizer build in build-asan/ (asserts on)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh"
if [ "${1:-}" = "--sanitize" ]; then
  build="$here/build-asan"
  mkdir -p "$build"
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" \
        -DOVOID_SANITIZE=ON -DOVOID_BUILD_BENCH=OFF > "$build/configure.log" 2>&1 ||
    { cat "$build/configure.log"; exit 1; }
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
else
  build="$here/build"
  mkdir -p "$build"
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release > "$build/configure.log" 2>&1 ||
    { cat "$build/configure.log"; exit 1; }
fi
cmake --build "$build" -j "$(nproc)"
ctest --test-dir "$build" --output-on-failure -j "$(nproc)"
