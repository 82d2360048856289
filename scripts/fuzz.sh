#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (address + undefined sanitizers) and runs each for
# SECONDS (default 60), starting from the committed seed corpora in tests/fuzz/corpus/<target>/;
# new inputs accumulate in build-fuzz/corpus/<target>/. Prints the executions each target survived.
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
build="$here/build-fuzz"
mkdir -p "$build"
CXX=clang++-14 cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOVOID_BUILD_FUZZ=ON \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" \
  -DOVOID_BUILD_TESTS=OFF -DOVOID_BUILD_BENCH=OFF > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
# Leaks inside assimp's importers on malformed files are assimp's (tests/fuzz/lsan_thirdparty.supp).
export LSAN_OPTIONS="suppressions=$here/tests/fuzz/lsan_thirdparty.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
targets=(fuzz_pairs_csv fuzz_classify fuzz_scene fuzz_bvh fuzz_bvh_noext fuzz_gltf fuzz_mesh)
cmake --build "$build" --target "${targets[@]}" -j "$(nproc)"
for t in "${targets[@]}"; do
  name=${t#fuzz_}
  mkdir -p "$build/corpus/$name"
  log="$build/$t.log"
  seeds=()
  [ -d "$here/tests/fuzz/corpus/$name" ] && seeds=("$here/tests/fuzz/corpus/$name")
  "$build/tests/fuzz/$t" -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$build/$t-" "$build/corpus/$name" \
    "${seeds[@]}" > "$log" 2>&1 || { tail -40 "$log"; echo "fuzz: $t FAILED" >&2; exit 1; }
  runs=$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}')
  echo "fuzz: $t survived ${runs:-?} executions in ${seconds} s"
done
