#!/usr/bin/env python3
"""Injects a retargeting-style error into a BVH clip: adds DEGREES to one rotation channel of one
joint over frames A:B (0-based, inclusive), ramped in and out over RAMP frames, and writes the
result. Used for the README's injected-error picture (docs/body.md); the test suite's own
injections use two-bone IK (tests/support/arm_ik.h).

    python3 docs/tools/inject_bvh.py IN.bvh OUT.bvh JOINT CHANNEL DEGREES A:B [--ramp N]
"""
import argparse
import sys


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("src")
    p.add_argument("dst")
    p.add_argument("joint")
    p.add_argument("channel", help="e.g. Zrotation")
    p.add_argument("degrees", type=float)
    p.add_argument("frames", help="A:B, 0-based, inclusive")
    p.add_argument("--ramp", type=int, default=10)
    a = p.parse_args()
    first, last = (int(x) for x in a.frames.split(":"))
    lines = open(a.src, encoding="utf-8").read().splitlines()
    column, index, current = None, 0, None
    for n, line in enumerate(lines):
        words = line.split()
        if words[:1] in (["ROOT"], ["JOINT"]):
            current = words[1]
        elif words[:1] == ["CHANNELS"]:
            names = words[2:]
            if current == a.joint and a.channel in names:
                column = index + names.index(a.channel)
            index += len(names)
        elif words[:1] == ["MOTION"]:
            motion = n + 3  # MOTION, Frames:, Frame Time:
            break
    else:
        sys.exit(f"{a.src}: no MOTION section")
    if column is None:
        sys.exit(f"{a.src}: joint '{a.joint}' has no channel '{a.channel}'")
    for k in range(first, last + 1):
        if motion + k >= len(lines):
            break
        ramp = min(1.0, (k - first + 1) / a.ramp, (last - k + 1) / a.ramp)
        values = lines[motion + k].split()
        values[column] = f"{float(values[column]) + ramp * a.degrees:.6f}"
        lines[motion + k] = " ".join(values)
    open(a.dst, "w", encoding="utf-8").write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
