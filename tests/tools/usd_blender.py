"""Blender 4.5 (the bpy module) imports a little-planet .usdc through its USD importer and
plays it: per frame of the scene's range, the evaluated water and clouds (read through
their Mesh Sequence Cache modifiers) are dumped for the Rust test to compare, bit for bit,
with the export's frames.

Usage: python usd_blender.py FILE OUT_DIR [--no-dump]. Writes OUT_DIR/report.json
(import seconds, peak memory, frame range, objects) and OUT_DIR/<shell>_<frame>.bin, the
evaluated vertex positions (f32, little-endian) of water and clouds at each frame.
"""

import array
import json
import pathlib
import resource
import sys
import time

import bpy

path, out = sys.argv[1], pathlib.Path(sys.argv[2])
dump = "--no-dump" not in sys.argv
out.mkdir(parents=True, exist_ok=True)


def peak_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


bpy.ops.wm.read_factory_settings(use_empty=True)
before = peak_mb()
start = time.perf_counter()
assert bpy.ops.wm.usd_import(filepath=path) == {"FINISHED"}
seconds = time.perf_counter() - start
scene = bpy.context.scene
report = {
    "blender": bpy.app.version_string,
    "import_seconds": seconds,
    "peak_mb_before": before,
    "peak_mb_after_import": peak_mb(),
    "frame_start": scene.frame_start,
    "frame_end": scene.frame_end,
    "fps": scene.render.fps,
    "objects": {
        o.name: {
            "type": o.type,
            "parent": o.parent.name if o.parent else None,
            "modifiers": [m.type for m in o.modifiers],
        }
        for o in bpy.data.objects
    },
    "frames": {},
}
light = next(o for o in bpy.data.objects if o.type == "LIGHT")
report["sun_strength"] = light.data.energy
report["sun_type"] = light.data.type

play = time.perf_counter()
for frame in range(scene.frame_start, scene.frame_end + 1):
    scene.frame_set(frame)
    depsgraph = bpy.context.evaluated_depsgraph_get()
    counts = {}
    for name in ("water", "clouds"):
        obj = bpy.data.objects[name].evaluated_get(depsgraph)
        mesh = obj.to_mesh()
        co = array.array("f", [0.0]) * (3 * len(mesh.vertices))
        mesh.vertices.foreach_get("co", co)
        counts[name] = [len(mesh.vertices), len(mesh.polygons)]
        if dump:
            (out / f"{name}_{frame}.bin").write_bytes(co.tobytes())
        obj.to_mesh_clear()
    report["frames"][frame] = counts
report["play_seconds"] = time.perf_counter() - play
report["peak_mb_after_play"] = peak_mb()
(out / "report.json").write_text(json.dumps(report, indent=1))
print(f"usd_blender: imported in {seconds:.3f} s, frames {scene.frame_start}-{scene.frame_end}")
