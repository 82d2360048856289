#!/usr/bin/env bash
# The between-frames cost in instructions, not seconds: on a shared, noisy machine the clips'
# frame loops take tens of milliseconds and wall times move by ±30 % between runs, while
# instruction counts do not. Runs `ovoid check` continuous and --discrete under valgrind's
# callgrind on each shared BVH clip and prints, per clip, the instructions of check_scene (the
# frame loop and the report's merge, not the file's parsing) in each mode, of the sweep
# (SweepStage::interval) and the ratio continuous / discrete.
# Usage: bench/continuous_instructions.sh [OVOID] [DATA]   (defaults build/app/ovoid, ../shared/data)
set -euo pipefail
bin=${1:-build/app/ovoid}
data=${2:-../shared/data}
command -v valgrind >/dev/null || { echo "continuous_instructions: valgrind is not installed (scripts/setup.sh)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
inclusive() {  # inclusive instructions of the first function matching $2 in profile $1
  callgrind_annotate --inclusive=yes "$1" 2>/dev/null | grep -F "$2" | head -1 | awk '{gsub(",", "", $1); print $1}'
}
printf '%-32s %12s %12s %12s %6s\n' clip continuous discrete sweep ratio
for clip in cmu_01_01_forward_jumps cmu_131_01_mj_start_walk_stop cmu_131_02_mj_start_walk_stop \
            cmu_60_10_salsa_lead_scaled cmu_61_10_salsa_follow_scaled boxing_toes; do
  file="$data/$clip.bvh"
  [ -f "$file" ] || { echo "continuous_instructions: $file not found" >&2; exit 1; }
  for mode in continuous discrete; do
    extra=()
    [ "$mode" = discrete ] && extra=(--discrete)
    valgrind --tool=callgrind --callgrind-out-file="$tmp/$mode.out" "$bin" check "$file" \
      "${extra[@]}" --json "$tmp/$mode.json" > /dev/null 2>&1 || true
  done
  c=$(inclusive "$tmp/continuous.out" "anim::check_scene(")
  d=$(inclusive "$tmp/discrete.out" "anim::check_scene(")
  s=$(inclusive "$tmp/continuous.out" "SweepStage::interval(")
  awk -v n="$clip" -v c="$c" -v d="$d" -v s="$s" \
    'BEGIN { printf "%-32s %11.0fM %11.0fM %11.0fM %5.2fx\n", n, c / 1e6, d / 1e6, s / 1e6, c / d }'
done
