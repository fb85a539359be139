"""Undo across the add-on's parameter edits (run by tests/suite/blender_addon.rs in
Blender's window under xvfb-run: background mode has no undo stack):

    xvfb-run -a blender --python addon_undo.py -- ZIP DIR

adds the planet at 32 segments, sets the sea level to 25, undoes, and checks that the
sea level, the water's vertices and the handler agree again (the water is the module's
frame at the restored values, before and after a frame change). Prints `RESULT ` and JSON.
"""

import json
import sys

import bpy
import numpy as np

zip_path, out = sys.argv[sys.argv.index("--") + 1 :][:2]
result = {}


def water():
    me = bpy.data.objects["water"].data
    co = np.empty(len(me.vertices) * 3, dtype=np.float32)
    me.vertices.foreach_get("co", co)
    return co


def expected(scene):
    addon = sys.modules["little_planet_blender"]
    root = bpy.data.objects["little planet"]
    k, fps = addon.frame_index(scene)
    return addon.lp.frame(addon.params_of(root.little_planet), k, fps)["water"]["positions"].ravel()


def in_window(op, **kw):
    window = bpy.context.window_manager.windows[0]
    with bpy.context.temp_override(window=window, screen=window.screen):
        return op(**kw)


def step():
    # Not addon_setup.fresh_planet: Blender 3.4 crashes at quit after a read_homefile
    # from a timer in its window. The factory scene, emptied, serves.
    bpy.ops.preferences.addon_install(filepath=zip_path)
    bpy.ops.preferences.addon_enable(module="little_planet_blender")
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)
    scene = bpy.context.scene
    scene.render.fps, scene.render.fps_base = 24, 1.0
    scene.frame_start = 1
    assert bpy.ops.mesh.little_planet_add() == {"FINISHED"}
    root = bpy.data.objects["little planet"]
    root.little_planet.segments = 32
    in_window(bpy.ops.ed.undo_push, message="segments")
    before = water().copy()
    root.little_planet.sea_level = 25.0
    in_window(bpy.ops.ed.undo_push, message="sea level")
    moved = water().copy()
    in_window(bpy.ops.ed.undo)
    scene = bpy.context.scene
    root = bpy.data.objects["little planet"]
    result["sea_level"] = root.little_planet.sea_level
    result["moved"] = bool((moved != before).any())
    result["restored"] = bool((water() == before).all())
    result["consistent"] = bool((water() == expected(scene)).all())
    scene.frame_set(3)
    result["handler"] = bool((water() == expected(scene)).all()) and not (water() == before).all()
    print("RESULT " + json.dumps(result))
    bpy.ops.wm.quit_blender()


bpy.app.timers.register(step, first_interval=1.0)
