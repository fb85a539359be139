"""The add-on's planet for the renders (run by tests/suite/blender_addon.rs):

    blender -b --python-exit-code 1 --python addon_render.py -- ZIP DIR SIDE SAMPLES

installs and enables the add-on in a fresh Blender, adds the planet at 128 segments,
renders frames 1 and 25 in Cycles (DIR/cycles_1.png, DIR/cycles_25.png), then saves
DIR/farm.blend: frames 1 to 4 at SIDE / 4, a fixed seed, and the output settings a render
farm uses on a shared folder (Placeholders on, Overwrite off) into DIR/farm/.
"""

import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from addon_setup import fresh_planet  # noqa: E402

zip_path, out, side, samples = sys.argv[sys.argv.index("--") + 1 :][:4]
scene, root = fresh_planet(zip_path, 25)
root.little_planet.segments = 128
scene.render.resolution_x = scene.render.resolution_y = int(side)
scene.cycles.samples = int(samples)
scene.cycles.seed = 7
scene.render.image_settings.file_format = "PNG"
for f in (1, 25):
    scene.frame_set(f)
    scene.render.filepath = f"{out}/cycles_{f}.png"
    bpy.ops.render.render(write_still=True)

scene.render.resolution_x = scene.render.resolution_y = int(side) // 4
scene.cycles.samples = 4
scene.frame_start, scene.frame_end = 1, 4
scene.render.use_placeholder = True
scene.render.use_overwrite = False
scene.render.filepath = f"{out}/farm/frame_"
scene.frame_set(1)
bpy.ops.wm.save_as_mainfile(filepath=f"{out}/farm.blend")
print("RESULT saved")
