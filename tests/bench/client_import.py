"""Blender's import of a little-planet animation, as a client sees it: the import's time and
peak memory, then the peak memory and time while playing every frame. Run with the bpy
module's Python (Blender 4.5) or inside Blender (`blender -b --python ... -- FILE`).

Usage: python client_import.py FILE   (FILE: a .usdc, or a .glb flipbook)
Prints one JSON line.
"""

import json
import resource
import sys
import time

import bpy

path = sys.argv[-1]


def peak_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


bpy.ops.wm.read_factory_settings(use_empty=True)
base = peak_mb()
start = time.perf_counter()
if path.endswith(".glb"):
    bpy.ops.import_scene.gltf(filepath=path)
else:
    bpy.ops.wm.usd_import(filepath=path)
seconds = time.perf_counter() - start
after_import = peak_mb()
scene = bpy.context.scene
if path.endswith(".glb") and bpy.data.actions:
    first, last = bpy.data.actions[0].frame_range
    scene.frame_start, scene.frame_end = int(first), int(last)
play = time.perf_counter()
for frame in range(scene.frame_start, scene.frame_end + 1):
    scene.frame_set(frame)
    bpy.context.evaluated_depsgraph_get()
played = time.perf_counter() - play
frames = scene.frame_end - scene.frame_start + 1
print(json.dumps({
    "file": path,
    "blender": bpy.app.version_string,
    "import_s": round(seconds, 3),
    "peak_mb_empty": round(base),
    "peak_mb_import": round(after_import),
    "frames": frames,
    "play_ms_per_frame": round(1000 * played / frames, 1),
    "peak_mb_play": round(peak_mb()),
}))
