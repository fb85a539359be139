"""Motion blur in Cycles (run by tests/suite/blender_addon.rs):

    blender -b --python-exit-code 1 --python addon_blur.py -- ZIP DIR

renders frame 3 of the planet with motion blur (shutter 1 frame, 4 samples, 96 x 96). A
handler after the add-on's records what each step of the render saw: at every subframe
the water must be the module's water at frame + subframe, and the clouds the frame's own
(their topology changes, so they stay sharp). The same frame is then rendered with the
add-on's handler held (the water still over the shutter) and without motion blur; and with
the clouds hidden, to see that they render. Prints one JSON line, prefixed `RESULT `.
"""

import json
import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from addon_setup import fresh_planet  # noqa: E402

zip_path, out = sys.argv[sys.argv.index("--") + 1 :][:2]
scene, root = fresh_planet(zip_path, 4)
addon = sys.modules["little_planet_blender"]
lp = addon.lp
props = root.little_planet
# High, fast waves at 8 fps: the water moves far enough over one frame's shutter to show.
props.segments, props.ocean_roughness, props.ocean_intensity, props.sea_level = 64, 5.0, 1.0, 20.0
scene.render.fps = 8
scene.render.engine = "CYCLES"
scene.cycles.samples = 4
scene.cycles.device = "CPU"
scene.render.resolution_x = scene.render.resolution_y = 96
scene.render.resolution_percentage = 100
scene.render.image_settings.file_format = "PNG"
shells = {c["little_planet_shell"]: c for c in root.children if "little_planet_shell" in c}


def coords(name):
    me = shells[name].data
    co = np.empty(len(me.vertices) * 3, dtype=np.float32)
    me.vertices.foreach_get("co", co)
    return co


steps = []


def spy(scene, depsgraph=None):
    steps.append((scene.frame_current, scene.frame_subframe, coords("water"), coords("clouds")))


def render(name, blur):
    scene.render.use_motion_blur = blur
    scene.render.filepath = os.path.join(out, name)
    scene.frame_set(3)
    bpy.ops.render.render(write_still=True)
    return os.path.join(out, name + ".png")


def pixels(path):
    img = bpy.data.images.load(path)
    px = np.array(img.pixels[:], dtype=np.float32)
    bpy.data.images.remove(img)
    return px


scene.cycles.seed = 0
scene.render.motion_blur_shutter = 1.0
bpy.app.handlers.frame_change_post.append(spy)
scene.frame_set(3)
clouds_at_3 = coords("clouds")
steps.clear()
blurred = render("blurred", True)
bpy.app.handlers.frame_change_post.remove(spy)

params = addon.params_of(root.little_planet)
fps = scene.render.fps / scene.render.fps_base
subframes = [(f, s, w, c) for f, s, w, c in steps if s != 0.0]
water_right = clouds_still = bool(subframes)
for f, s, w, c in subframes:
    k = f - scene.frame_start + s
    want = lp.build(dict(params, time=lp.frame_time(params, k, fps)), ["water"])["water"]["positions"]
    water_right = water_right and np.array_equal(w, want.reshape(-1))
    clouds_still = clouds_still and np.array_equal(c, clouds_at_3)

# The same frame with the water held still over the shutter, and without motion blur.
bpy.app.handlers.frame_change_post.remove(addon.on_frame)
still = render("still_water", True)
bpy.app.handlers.frame_change_post.append(addon.on_frame)
sharp = render("sharp", False)
shells["clouds"].hide_render = True
no_clouds = render("no_clouds", True)

a, b, c, d = (pixels(p) for p in (blurred, still, sharp, no_clouds))
print("RESULT " + json.dumps({
    "subframes": sorted({round(f + s, 3) for f, s, _, _ in subframes}),
    "water_at_subframes": water_right,
    "clouds_sharp": clouds_still,
    "clouds_deform_motion": shells["clouds"].cycles.use_deform_motion,
    "water_deform_motion": shells["water"].cycles.use_deform_motion,
    # The share of pixels that differ by more than one step of 8 bits.
    "moving_vs_still": float((np.abs(a - b) > 1 / 255).mean()),
    "blurred_vs_sharp": float((np.abs(a - c) > 1 / 255).mean()),
    "clouds_vs_none": float((np.abs(a - d) > 1 / 255).mean()),
    "water_after": bool(np.array_equal(coords("water"), lp.frame(params, 2, fps)["water"]["positions"].reshape(-1))),
}))
