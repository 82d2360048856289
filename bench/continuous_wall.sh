#!/usr/bin/env bash
# Issue 14's target in wall time: the continuous check against --discrete on each shared BVH clip,
# both in one process (build/bench/check_bench, BM_CheckMode, loading not measured), repetitions
# in random order so that the machine's load falls on both modes alike. Prints per clip the
# fastest repetition of each mode (ms; on a shared VM the slow runs are other load, and a median
# moves by ±30 % between runs) and their ratio. The instruction counts of
# bench/continuous_instructions.sh are the steadier measure of the cost.
# Usage: bench/continuous_wall.sh [CHECK_BENCH] [REPETITIONS]
set -euo pipefail
bin=${1:-build/bench/check_bench}
reps=${2:-9}
"$bin" --benchmark_filter='BM_CheckMode' --benchmark_repetitions="$reps" \
  --benchmark_enable_random_interleaving=true --benchmark_format=csv 2>/dev/null | python3 -c '
import csv, sys
fastest = {}
for r in csv.reader(line for line in sys.stdin if line.startswith("\"BM_")):
    parts = r[0].strip("\"").split("/")
    if len(parts) != 3 or not parts[2].isdigit():
        continue  # an aggregate row
    key = (parts[1], parts[2])
    fastest[key] = min(fastest.get(key, float("inf")), float(r[2]))  # real_time, ms (Unit)
print("%-14s %14s %14s %7s" % ("clip", "continuous ms", "discrete ms", "ratio"))
for clip in dict.fromkeys(k[0] for k in fastest):
    c, d = fastest.get((clip, "0")), fastest.get((clip, "1"))
    if c and d:
        print("%-14s %14.2f %14.2f %6.2fx" % (clip, c, d, c / d))
'
