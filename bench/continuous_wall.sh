#!/usr/bin/env bash
# Issue 14's target in wall time: the continuous check against --discrete on each shared BVH clip,
# both in one process (build/bench/check_bench, BM_CheckMode, loading not measured), repetitions
# in random order so that the machine's load falls on both modes alike; prints per clip the
# medians (ms) and their ratio. Usage: bench/continuous_wall.sh [CHECK_BENCH] [REPETITIONS]
set -euo pipefail
bin=${1:-build/bench/check_bench}
reps=${2:-9}
"$bin" --benchmark_filter='BM_CheckMode' --benchmark_repetitions="$reps" \
  --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
  --benchmark_format=csv 2>/dev/null | python3 -c '
import csv, sys
rows = [r for r in csv.reader(line for line in sys.stdin if line.startswith("\"BM_"))]
median = {}
for r in rows:
    name = r[0].strip("\"")
    if name.endswith("_median"):
        base = name[: -len("_median")]
        clip, mode = base.split("/")[1], base.split("/")[2]
        median.setdefault(clip, {})[mode] = float(r[2])  # real_time, ms (Unit)
print("%-14s %14s %14s %7s" % ("clip", "continuous ms", "discrete ms", "ratio"))
for clip, m in median.items():
    if "0" in m and "1" in m:
        print("%-14s %14.2f %14.2f %6.2fx" % (clip, m["0"], m["1"], m["0"] / m["1"]))
'
