"""The add-on as a user drives it, in a fresh Blender (run by tests/suite/blender_addon.rs):

    blender -b --python-exit-code 1 --python addon_check.py -- ZIP DIR

installs and enables the add-on, adds the planet at 48 segments, steps frames 1, 2 and 4
and writes the water's and clouds' vertices (DIR/NAME_F.bin, float32), keyframes the sea
level and measures the sea at frames 1 and 10, then saves DIR/planet.blend set up for a
small two-frame render. Prints one JSON line, prefixed `RESULT `.
"""

import json
import sys

import bpy
import numpy as np

zip_path, out = sys.argv[sys.argv.index("--") + 1 :][:2]
bpy.ops.preferences.addon_install(filepath=zip_path)
bpy.ops.preferences.addon_enable(module="little_planet_blender")
bpy.ops.wm.save_userpref()
bpy.ops.wm.read_homefile(use_empty=True)
scene = bpy.context.scene
scene.render.fps, scene.render.fps_base = 24, 1.0
scene.frame_start, scene.frame_end = 1, 12
assert bpy.ops.mesh.little_planet_add() == {"FINISHED"}
root = bpy.data.objects["little planet"]
props = root.little_planet
props.segments = 48


def coords(name):
    me = bpy.data.objects[name].data
    co = np.empty(len(me.vertices) * 3, dtype=np.float32)
    me.vertices.foreach_get("co", co)
    return co


for f in (1, 2, 4):
    scene.frame_set(f)
    for name in ("water", "clouds"):
        coords(name).tofile(f"{out}/{name}_{f}.bin")

radius = lambda: float(np.linalg.norm(coords("water").reshape(-1, 3), axis=1).mean())
props.sea_level = 0.0
root.keyframe_insert("little_planet.sea_level", frame=1)
props.sea_level = 30.0
root.keyframe_insert("little_planet.sea_level", frame=10)
scene.frame_set(1)
r1 = radius()
scene.frame_set(10)
r10 = radius()
ground_vertices = len(bpy.data.objects["ground"].data.vertices)
# Out of range: the property's limit holds it.
props.segments = 1
held = props.segments
props.segments = 48

scene.render.resolution_x = scene.render.resolution_y = 48
scene.cycles.samples = 2
scene.cycles.seed = 7
scene.frame_start, scene.frame_end = 1, 2
scene.render.filepath = f"{out}/render_"
scene.render.image_settings.file_format = "PNG"
scene.frame_set(1)
bpy.ops.wm.save_as_mainfile(filepath=f"{out}/planet.blend")

# Removing the add-on leaves the shells as plain meshes.
counts = {o.name: len(o.data.vertices) for o in bpy.data.objects if o.type == "MESH"}
bpy.ops.preferences.addon_disable(module="little_planet_blender")
plain = {o.name: len(o.data.vertices) for o in bpy.data.objects if o.type == "MESH"}
assert plain == counts and plain["ground"] > 0, (plain, counts)
assert not hasattr(bpy.types.Object, "little_planet")
scene.frame_set(3)  # no handler is left behind
assert {o.name: len(o.data.vertices) for o in bpy.data.objects if o.type == "MESH"} == counts
print("RESULT " + json.dumps({
    "r1": r1, "r10": r10, "ground_vertices": ground_vertices, "held": held,
    "materials": sorted(m.name for m in bpy.data.materials if m.users),
}))
