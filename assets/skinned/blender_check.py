# An independent check of the shipped skinned character with Blender (not run in CI; Blender is
# the Debian package `blender`):
#   blender -b --factory-startup --python assets/skinned/blender_check.py -- assets/skinned/demo_reach.glb
# Blender's own glTF importer reads the file, its depsgraph deforms the mesh (armature modifier:
# linear blend skinning) at every frame, and mathutils.bvhtree.BVHTree.overlap intersects the
# triangles of each pair of regions (a region: the faces whose vertices' largest vertex-group
# weight is that bone's, a face across bones in each of them, as anim/skin.h defines them). It
# prints, per region pair on different capsules, the frames whose triangles intersect, and
# compares them with demo_reach_expected.json beside the file. Exit 0 when they are equal.
import bpy
import json
import numpy
import os
import sys
from mathutils.bvhtree import BVHTree

# Debian 12's Blender 3.4 glTF importer still uses numpy.bool, which its numpy 1.24 removed.
if "bool" not in numpy.__dict__:
    numpy.bool = bool

path = os.path.abspath(sys.argv[sys.argv.index("--") + 1])
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = 30
scene.render.fps_base = 1.0
bpy.ops.import_scene.gltf(filepath=path)
body = next(o for o in scene.objects if o.type == "MESH")
names = [g.name for g in body.vertex_groups]

# Regions from the bind mesh's weights.
mesh = body.data
dominant = []
for v in mesh.vertices:
    best = max(v.groups, key=lambda g: (g.weight, -g.group))
    dominant.append(names[best.group])
mesh.calc_loop_triangles()
triangles = [tuple(t.vertices) for t in mesh.loop_triangles]
regions = {}
for i, t in enumerate(triangles):
    for r in {dominant[v] for v in t}:
        regions.setdefault(r, []).append(i)
capsule = {"Hips": "torso", "Chest": "torso", "RightUpperArm": "right", "RightForeArm": "right",
           "LeftUpperArm": "left", "LeftForeArm": "left"}
pairs = [(a, b) for a in sorted(regions) for b in sorted(regions)
         if a < b and capsule[a] != capsule[b]]

frames = {}
for k in range(0, 61):
    scene.frame_set(k)
    evaluated = body.evaluated_get(bpy.context.evaluated_depsgraph_get())
    world = body.matrix_world
    positions = [world @ v.co for v in evaluated.data.vertices]
    trees = {r: BVHTree.FromPolygons(positions, [triangles[i] for i in ts], all_triangles=True)
             for r, ts in regions.items()}
    for a, b in pairs:
        if trees[a].overlap(trees[b]):
            frames.setdefault((a, b), []).append(k)

expected_path = os.path.join(os.path.dirname(path), "demo_reach_expected.json")
expected = {}
for p in json.load(open(expected_path))["clips"]["demo_reach"]:
    expected[(p["a"], p["b"])] = [k for lo, hi in p["intervals"] for k in range(lo, hi + 1)]
for (a, b), ks in sorted(frames.items()):
    print(f"blender: {a} - {b}: frames {ks[0]}-{ks[-1]} ({len(ks)} frames)")
same = frames == expected
print("blender: " + ("as expected" if same else "DIFFERENT from " + expected_path))
sys.exit(0 if same else 1)
