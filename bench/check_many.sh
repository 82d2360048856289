#!/bin/bash
# ovoid check over a library of clips (issue 15): COPIES copies of the shared BVH clips (cycled)
# in a folder under /tmp (never in the repository), checked as one run with --jobs 1 and
# --jobs 2 against one process a clip (a shell loop); RUNS runs each, wall milliseconds a clip.
#   bench/check_many.sh [OVOID] [SHARED_DATA] [COPIES] [RUNS]
set -eu
O=${1:-build/app/ovoid}
DATA=${2:-../shared/data}
COPIES=${3:-50}
RUNS=${4:-3}
D=$(mktemp -d /tmp/ovoid-check-many.XXXXXX)
OUT=$D/out
mkdir -p $D/clips $OUT
trap 'rm -rf "$D"' EXIT
clips=("$DATA"/*.bvh)
for k in $(seq 0 $((COPIES - 1))); do
  f=${clips[$((k % ${#clips[@]}))]}
  cp "$f" "$D/clips/$(printf %03d $k)_$(basename "$f")"
done
now() { date +%s.%N; }
for r in $(seq 1 "$RUNS"); do
  for mode in jobs1 jobs2 loop; do
    t0=$(now)
    case $mode in
      jobs1) "$O" check $D/clips --jobs 1 --json-lines $OUT/j1.jsonl >/dev/null 2>&1 || true ;;
      jobs2) "$O" check $D/clips --jobs 2 --json-lines $OUT/j2.jsonl >/dev/null 2>&1 || true ;;
      loop) for f in $D/clips/*.bvh; do "$O" check "$f" --json $OUT/one.json >/dev/null 2>&1 || true; done ;;
    esac
    t1=$(now)
    printf '%s %s %.1f ms a clip\n' "$r" "$mode" "$(echo "($t1 - $t0) * 1000 / $COPIES" | bc -l)"
  done
done
