#!/usr/bin/env python3
"""The README's between-frames table: per shared clip, `ovoid check` continuous against
--discrete (stats.seconds, the frame loop's time, median of 5 runs each, the two modes
alternating so that the machine's load falls on both alike), the pairs each finds, those met only
between frames, the share of pair-intervals decided from the two end poses and the poses between
frames (stats.sweep.evaluations). Run from the repository root after the build:
python3 bench/continuous_table.py [--fps F]."""
import json, statistics, subprocess, sys

extra = sys.argv[1:]  # e.g. --fps 30
clips = ["cmu_01_01_forward_jumps","cmu_131_01_mj_start_walk_stop","cmu_131_02_mj_start_walk_stop","cmu_60_10_salsa_lead_scaled","cmu_61_10_salsa_follow_scaled","boxing_toes"]
for c in clips:
    ts = {"": [], "--discrete": []}
    last = {}
    for r in range(5):
        for mode in ["", "--discrete"]:
            subprocess.run(["build/app/ovoid","check","../shared/data/%s.bvh"%c]+([mode] if mode else [])+extra+["--json","/tmp/ovoid_continuous_table.json"],capture_output=True)
            d = json.load(open("/tmp/ovoid_continuous_table.json")); ts[mode].append(d["stats"]["seconds"]); last[mode] = d
    d = last[""]; e = last["--discrete"]
    tc = statistics.median(ts[""]); td = statistics.median(ts["--discrete"])
    bc = sum(1 for p in d["collisions"] if p["between_frames"]); bt = sum(1 for p in d["contacts"] if p["between_frames"])
    s = d["stats"]["sweep"]
    print("| %s | %d | %d / %d | %d / %d | %d + %d | %.1f %% | %d | %d | %.3f s | %.3f s | %.1f× |" % (c, d["frames"], len(e["collisions"]), len(d["collisions"]), len(e["contacts"]), len(d["contacts"]), bc, bt,
        100.0*s["decided_at_ends"]/max(1,s["pair_intervals"]), len(d["undecided"]), s["evaluations"], td, tc, tc/td))
