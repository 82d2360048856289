#!/usr/bin/env python3
"""Writes a scene file that frames one frame of a clip from the character's front, for the
pictures of docs/anim.md (`ovoid render` frames the whole clip, so a travelling character is small).

    ovoid check CLIP --frames N:N --dump-joints J.csv
    python3 docs/tools/front_view_scene.py CLIP J.csv LEFT_HIP RIGHT_HIP SCENE.json [--side]

The camera looks at the joints' centre from the front (the hips' left-to-right axis crossed with
up, +y), or from the character's left with --side, at a distance that fits the joints' extent.
"""
import csv
import json
import math
import os
import sys


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if len(args) != 5:
        sys.exit(__doc__)
    clip, joints_csv, left, right, out = args
    rows = list(csv.DictReader(open(joints_csv)))
    p = {r["joint"]: [float(r[k]) for k in "xyz"] for r in rows}
    pts = list(p.values())
    lo = [min(q[i] for q in pts) for i in range(3)]
    hi = [max(q[i] for q in pts) for i in range(3)]
    target = [(a + b) / 2 for a, b in zip(lo, hi)]
    size = max(b - a for a, b in zip(lo, hi))
    lat = [a - b for a, b in zip(p[left], p[right])]
    lat[1] = 0.0
    n = math.hypot(lat[0], lat[2])
    lat = [lat[0] / n, 0.0, lat[2] / n]
    forward = [-lat[2], 0.0, lat[0]]  # left x up (y)
    view = lat if "--side" in sys.argv else forward
    distance = 1.4 * size / (2 * math.tan(math.radians(15)))
    position = [t + distance * v for t, v in zip(target, view)]
    position[1] += 0.15 * size
    scene = {
        "version": 1,
        "characters": [{"clip": os.path.abspath(clip)}],
        "camera": {"position": position, "target": target, "fov": 30},
    }
    json.dump(scene, open(out, "w"), indent=1)


if __name__ == "__main__":
    main()
