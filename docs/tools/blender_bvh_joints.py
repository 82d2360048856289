"""World joint positions of a BVH clip at some frames, read by Blender: an independent BVH reader
and forward kinematics to compare ovoid's with (docs/anim.md, "Where the remaining mocap collisions
come from"; compare_joints.py).

    blender -b --python docs/tools/blender_bvh_joints.py -- CLIP.bvh OUT.txt K [K ...]

writes one "frame name x y z" line per joint (the head of each pose bone: the joint's origin, file
units; Blender's own axes, which differ from the file's by a rotation — compare distances).
Blender frame f + 1 is BVH frame f (the importer's frame_start = 1). Debian 12's Blender 3.4 opens
the file with mode 'rU', which Python 3.11 refuses: the importer's open() is wrapped to drop 'U'.
"""
import builtins
import sys

import addon_utils
import bpy

argv = sys.argv[sys.argv.index("--") + 1:]
path, out_path, frames = argv[0], argv[1], [int(a) for a in argv[2:]]
bpy.ops.wm.read_factory_settings(use_empty=True)
addon_utils.enable("io_anim_bvh")
from io_anim_bvh import import_bvh  # noqa: E402 (after the add-on is enabled)

_open = builtins.open
import_bvh.open = lambda p, m="r", *a, **k: _open(p, m.replace("U", ""), *a, **k)
bpy.ops.import_anim.bvh(filepath=path, global_scale=1.0, frame_start=1, use_fps_scale=False,
                        rotate_mode="NATIVE")
armature = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
with open(out_path, "w") as out:
    for f in frames:
        bpy.context.scene.frame_set(f + 1)
        for bone in armature.pose.bones:
            p = armature.matrix_world @ bone.head
            out.write("%d %s %.9g %.9g %.9g\n" % (f, bone.name, p.x, p.y, p.z))
