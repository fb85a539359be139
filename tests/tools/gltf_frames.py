"""Blender imports an animated `planet.glb` and steps frames 0 to 4 at 8 fps; for each it
prints `LP_FRAME f`, the water and cloud frames that show (their nodes are scaled to 0
when hidden), and the shown water's vertex 100 (tests/suite/animation.rs).

    blender -b --python gltf_frames.py -- PLANET.glb
"""

import sys

import bpy
import numpy

# Blender 3.4's glTF importer still uses numpy.bool, which numpy 1.24 removed.
if "bool" not in numpy.__dict__:
    numpy.bool = bool
glb = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
s = bpy.context.scene
s.render.fps = 8
bpy.ops.import_scene.gltf(filepath=glb)


def shown(o):
    return "_" in o.name and o.matrix_world.to_scale().x > 0.5


for f in range(0, 5):
    s.frame_set(f)
    dg = bpy.context.evaluated_depsgraph_get()
    vis = sorted(o.name for o in s.objects if o.name.split("_")[0] in ("water", "clouds") and shown(o))
    w = next(o for o in s.objects if o.name.startswith("water_") and shown(o))
    v = w.evaluated_get(dg).data.vertices[100].co
    print("LP_FRAME", f, " ".join(vis), round(v.x, 4), round(v.y, 4), round(v.z, 4))
