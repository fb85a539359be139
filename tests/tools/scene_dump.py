"""What a Blender scene holds of the planet, for comparing `planet export --format blend`
with the add-on (run by tests/suite/blender_addon.rs):

    blender -b FILE.blend --python-exit-code 1 --python scene_dump.py -- DIR
    blender -b --python-exit-code 1 --python scene_dump.py -- DIR ZIP SEGMENTS

The first form reads the open file; the second adds the planet with the add-on from ZIP
(a fresh Blender, frame 1) at SEGMENTS. Writes each mesh's vertices as DIR/NAME.bin
(float32, the mesh's own frame) and prints one JSON line, prefixed `RESULT `: per object
its type, parent, world matrix and, for a mesh, its counts, whether it has custom normals,
its colour and UV layers, its material and the material's node types.
"""

import json
import os
import sys

import bpy
import numpy as np

args = sys.argv[sys.argv.index("--") + 1 :]
out = args[0]
if len(args) > 1:
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from addon_setup import fresh_planet

    _, root = fresh_planet(args[1], 4)
    root.little_planet.segments = int(args[2])

report = {}
for obj in bpy.context.scene.objects:
    if obj.get("little_planet_off"):
        continue  # the add-on's shell switched off (hidden, empty), which an export leaves out
    entry = {
        "type": obj.type,
        "parent": obj.parent.name if obj.parent else None,
        "matrix": [round(v, 3) for row in obj.matrix_world for v in row],
    }
    if obj.type == "MESH":
        me = obj.data
        co = np.empty(len(me.vertices) * 3, dtype=np.float32)
        me.vertices.foreach_get("co", co)
        co.tofile(os.path.join(out, obj.name + ".bin"))
        mat = me.materials[0] if len(me.materials) else None
        entry.update(
            counts=[len(me.vertices), len(me.edges), len(me.loops), len(me.polygons)],
            custom_normals=bool(me.has_custom_normals),
            colors=[(a.name, a.domain, a.data_type) for a in me.color_attributes],
            uv_layers=[u.name for u in me.uv_layers],
            material=mat.name if mat else None,
            nodes=sorted(n.bl_idname for n in mat.node_tree.nodes) if mat else [],
            blend=mat.blend_method if mat else None,
        )
    report[obj.name] = entry
print("RESULT " + json.dumps(report))
