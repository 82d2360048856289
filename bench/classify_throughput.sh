#!/bin/bash
# `ovoid classify FILE.csv` end to end (read, validate, classify, print), issue 15: N pairs in a
# pair CSV under /tmp (never in the repository) made by ovoid_make_pairs_csv, for two sets —
# "separated" (trivially separated pairs: the enclosing spheres decide) and "generic" (the generic
# set of bench/core_bench.cpp, cycled: every level of the vector filter) — RUNS runs each; prints
# each run's wall and CPU seconds and the median run's pairs a second (wall, and per CPU second:
# on a shared machine the wall time includes waiting for a core), with its peak resident set
# (/usr/bin/time -f %M).
#   bench/classify_throughput.sh [BUILD] [N] [RUNS]
set -eu
B=${1:-build}
N=${2:-2000000}
RUNS=${3:-3}
O=$B/app/ovoid
MAKE=$B/bench/ovoid_make_pairs_csv
D=$(mktemp -d /tmp/ovoid-classify-throughput.XXXXXX)
trap 'rm -rf "$D"' EXIT
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
for set in separated generic; do
  "$MAKE" "$set" "$N" "$D/$set.csv"
  bytes=$(stat -c %s "$D/$set.csv")
  results=()
  for r in $(seq 1 "$RUNS"); do
    /usr/bin/time -f "%e %M %U %S" -o "$D/time" "$O" classify "$D/$set.csv" >"$D/words" 2>"$D/err"
    read -r wall rss user sys <"$D/time"
    lines=$(wc -l <"$D/words")
    [ "$lines" -eq "$N" ] || { echo "$set: $lines words for $N pairs" >&2; exit 1; }
    cpu=$(echo "$user + $sys" | bc -l)
    printf '%s run %d: %.2f s wall, %.2f s CPU (user + sys), peak RSS %d KB\n' "$set" "$r" "$wall" "$cpu" "$rss"
    results+=("$wall $rss $cpu")
  done
  median=$(printf '%s\n' "${results[@]}" | sort -n | sed -n "$(( (RUNS + 1) / 2 ))p")
  read -r wall rss cpu <<<"$median"
  printf '%s: %d pairs (%.0f MB of CSV), median run %.2f s wall: %.0f pairs/s (%.0f a CPU second), peak RSS %.1f MB; classifying: %s\n' \
    "$set" "$N" "$(echo "$bytes / 1000000" | bc -l)" "$wall" "$(echo "$N / $wall" | bc -l)" \
    "$(echo "$N / $cpu" | bc -l)" "$(echo "$rss / 1024" | bc -l)" "$(sed 's/.*; //' "$D/err")"
done
