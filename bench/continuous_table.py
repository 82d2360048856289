#!/usr/bin/env python3
"""The README's between-frames table: per shared clip, `ovoid check` continuous against
--discrete (stats.seconds, the frame loop's time, least of 3 runs each), the pairs each finds,
those met only between frames, and the share of pair-intervals decided from the two end poses.
Run from the repository root after the build: python3 bench/continuous_table.py [--fps F]."""
import json, subprocess, sys

extra = sys.argv[1:]  # e.g. --fps 30
clips = ["cmu_01_01_forward_jumps","cmu_131_01_mj_start_walk_stop","cmu_131_02_mj_start_walk_stop","cmu_60_10_salsa_lead_scaled","cmu_61_10_salsa_follow_scaled","boxing_toes"]
for c in clips:
    best = {}
    for mode in ["", "--discrete"]:
        ts = []
        for r in range(3):
            subprocess.run(["build/app/ovoid","check","../shared/data/%s.bvh"%c]+([mode] if mode else [])+extra+["--json","/tmp/ovoid_continuous_table.json"],capture_output=True)
            d = json.load(open("/tmp/ovoid_continuous_table.json")); ts.append(d["stats"]["seconds"])
        best[mode] = (min(ts), d)
    d = best[""][1]; e = best["--discrete"][1]
    bc = sum(1 for p in d["collisions"] if p["between_frames"]); bt = sum(1 for p in d["contacts"] if p["between_frames"])
    s = d["stats"]["sweep"]
    print("| %s | %d | %d / %d | %d / %d | %d / %d | %.1f %% | %d | %.3f | %.3f | %.1f× |" % (c, d["frames"], len(e["collisions"]), len(d["collisions"]), len(e["contacts"]), len(d["contacts"]), bc, bt,
        100.0*s["decided_at_ends"]/max(1,s["pair_intervals"]), len(d["undecided"]), best["--discrete"][0], best[""][0], best[""][0]/best["--discrete"][0]))
