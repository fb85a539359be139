"""Render > Render Animation in Blender's window (run under xvfb-run by
tests/suite/blender_addon.rs):

    blender --factory-startup --python-exit-code 1 --python addon_interactive.py -- ZIP DIR

adds the planet, points the 3D viewport through the camera at it, saves DIR/interactive.blend
(frames 1 to 3, Cycles, 4 samples, 48 x 48) and then renders the animation as a user does
(INVOKE_DEFAULT: the render job and its window, the viewport drawing beside it) into
DIR/interactive_####.png. The frame handler changes the meshes in the render's thread,
which only Lock Interface makes safe. When the job ends it prints one JSON line, prefixed
`RESULT `, and quits.
"""

import json
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from addon_setup import fresh_planet  # noqa: E402

zip_path, out = sys.argv[sys.argv.index("--") + 1 :][:2]
scene, root = fresh_planet(zip_path, 3)
root.little_planet.segments = 48
scene.render.engine = "CYCLES"
scene.cycles.samples = 4
scene.cycles.device = "CPU"
scene.cycles.seed = 0
scene.render.resolution_x = scene.render.resolution_y = 48
scene.render.resolution_percentage = 100
scene.render.image_settings.file_format = "PNG"
scene.render.filepath = os.path.join(out, "interactive_")
bpy.ops.wm.save_as_mainfile(filepath=os.path.join(out, "interactive.blend"))
state = {"events": [], "started": False}


def view3d():
    for window in bpy.context.window_manager.windows:
        for area in window.screen.areas:
            if area.type == "VIEW_3D":
                return window, area, next(r for r in area.regions if r.type == "WINDOW")
    raise RuntimeError("no 3D viewport in the window")


def finish(outcome):
    state["events"].append(outcome)
    bpy.app.timers.register(quit_after, first_interval=0.5)


def quit_after():
    frames = sorted(f for f in os.listdir(out) if f.startswith("interactive_") and f.endswith(".png"))
    print("RESULT " + json.dumps({
        "events": state["events"],
        "frames": frames,
        "lock_interface": bpy.context.scene.render.use_lock_interface,
        "viewport_through_camera": view3d()[1].spaces.active.region_3d.view_perspective == "CAMERA",
        "error": root.little_planet.error,
    }), flush=True)
    bpy.ops.wm.quit_blender()


bpy.app.handlers.render_complete.append(lambda *_: finish("complete"))
bpy.app.handlers.render_cancel.append(lambda *_: finish("cancelled"))


def start():
    window, area, region = view3d()
    area.spaces.active.region_3d.view_perspective = "CAMERA"
    area.tag_redraw()
    with bpy.context.temp_override(window=window, area=area, region=region):
        state["started"] = bpy.ops.render.render("INVOKE_DEFAULT", animation=True) == {"RUNNING_MODAL"}
    if not state["started"]:
        finish("not started")


bpy.app.timers.register(start, first_interval=1.0)
