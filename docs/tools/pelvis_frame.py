"""Where a CMU skeleton's hand joints are in the pelvis's own frame, from world joint positions
("frame name x y z" lines of ovoid_body_measure --joints): origin the hip joints' midpoint, x
towards the left hip joint, y forwards (towards the toes), z up (towards Chest). Prints, per frame,
centimetres for `unit` metres per file unit (CMU: 1.756 m / 25.55 units, the body model's
stature estimate of cmu_131_01 against ANSUR II's mean stature, BODY.md).

    python3 docs/tools/pelvis_frame.py JOINTS.txt [UNIT]
"""
import sys

import numpy as np

frames = {}
with open(sys.argv[1]) as f:
    for line in f:
        k, name, x, y, z = line.split()
        frames.setdefault(int(k), {})[name] = np.array([float(x), float(y), float(z)])
unit = float(sys.argv[2]) if len(sys.argv) > 2 else 1.756 / 25.55
for k, j in sorted(frames.items()):
    origin = 0.5 * (j["LeftHip"] + j["RightHip"])
    lateral = j["LeftHip"] - j["RightHip"]
    half = 0.5 * np.linalg.norm(lateral)
    lateral /= np.linalg.norm(lateral)
    up = j["Chest"] - origin
    up -= lateral * (up @ lateral)
    up /= np.linalg.norm(up)
    forward = np.cross(up, lateral)
    toes = 0.5 * (j["LeftToe"] + j["RightToe"]) - 0.5 * (j["LeftAnkle"] + j["RightAnkle"])
    if toes @ forward < 0:
        forward = -forward
    print(f"frame {k}: hip joints {100 * unit * half:.1f} cm either side of the origin")
    for name in ("LeftWrist", "LFingers", "RightWrist", "RFingers"):
        r = j[name] - origin
        print(f"  {name:10s} left {100 * unit * (r @ lateral):6.1f}  forward "
              f"{100 * unit * (r @ forward):6.1f}  up {100 * unit * (r @ up):6.1f} cm")
