"""Compares two lists of world joint positions ("frame name x y z" lines: ovoid_body_measure
--joints, blender_bvh_joints.py) up to a rigid motion: per frame, every pairwise distance between
the joints both lists name. Prints the joints compared and the largest difference (file units).

    python3 docs/tools/compare_joints.py A.txt B.txt
"""
import itertools
import math
import sys


def load(path):
    frames = {}
    with open(path) as f:
        for line in f:
            k, name, x, y, z = line.split()
            frames.setdefault(int(k), {})[name] = (float(x), float(y), float(z))
    return frames


a, b = load(sys.argv[1]), load(sys.argv[2])
worst, where = 0.0, None
for k in sorted(set(a) & set(b)):
    names = sorted(set(a[k]) & set(b[k]))
    for i, j in itertools.combinations(names, 2):
        d = abs(math.dist(a[k][i], a[k][j]) - math.dist(b[k][i], b[k][j]))
        if d > worst:
            worst, where = d, (k, i, j)
    print(f"frame {k}: {len(names)} joints in both")
print(f"largest pairwise-distance difference: {worst:.3g} file units", where or "")
