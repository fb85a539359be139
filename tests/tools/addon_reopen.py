"""The saved planet reopened (run by tests/suite/blender_addon.rs):

    blender -b DIR/planet.blend --python-exit-code 1 --python addon_reopen.py -- DIR

The add-on's load handler rebuilt the planet from the parameters in the file; after frame
4, frame 1's water and clouds go to DIR/NAME_reopened.bin.
"""

import sys

import bpy
import numpy as np

out = sys.argv[sys.argv.index("--") + 1 :][0]
scene = bpy.context.scene
root = bpy.data.objects["little planet"]
assert root.little_planet.is_planet and root.little_planet.segments == 48
scene.frame_set(4)
scene.frame_set(1)
for name in ("water", "clouds"):
    me = bpy.data.objects[name].data
    co = np.empty(len(me.vertices) * 3, dtype=np.float32)
    me.vertices.foreach_get("co", co)
    co.tofile(f"{out}/{name}_reopened.bin")
print("RESULT reopened")
