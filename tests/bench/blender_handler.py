"""The add-on's frame handler, timed inside Blender (PERFORMANCE.md, "Live in Blender"):

    bash src/python/build.sh
    BLENDER_USER_CONFIG=$(mktemp -d) BLENDER_USER_SCRIPTS=$(mktemp -d) \
        blender -b --python tests/bench/blender_handler.py -- out/little_planet_blender.zip

For 256 and 1024 segments, with exact normals and with Blender's own: the median per frame of the whole handler (`scene.frame_set`,
which runs it), of the Rust build alone (`little_planet.frame`), and their difference,
Blender's mesh update (positions, custom normals, the clouds' new topology); then that
update piece by piece: each shell's `blender_mesh.set_mesh`, and Blender's evaluation of
the rewritten meshes (a depsgraph update).
"""

import resource
import statistics
import sys
import time

import bpy

zip_path = sys.argv[sys.argv.index("--") + 1 :][0]
bpy.ops.preferences.addon_install(filepath=zip_path)
bpy.ops.preferences.addon_enable(module="little_planet_blender")
addon = sys.modules["little_planet_blender"]
lp = addon.lp
bm = addon.blender_mesh
bpy.ops.wm.read_homefile(use_empty=True)
scene = bpy.context.scene
scene.render.fps, scene.render.fps_base = 24, 1.0
scene.frame_start, scene.frame_end = 1, 100
t0 = time.perf_counter()
bpy.ops.mesh.little_planet_add()
added = time.perf_counter() - t0
root = bpy.data.objects["little planet"]
print(f"Blender {bpy.app.version_string}, little_planet {lp.__version__}")
print(f"Add > Mesh > Little Planet (256 segments, every shell): {added * 1e3:.0f} ms")
for segments, frames, exact in ((256, 24, True), (256, 24, False), (1024, 8, True), (1024, 8, False)):
    root.little_planet.segments = segments
    root.little_planet.exact_normals = exact
    scene.frame_set(1)
    params = addon.params_of(root.little_planet)
    whole, rust, pieces = [], [], {"water": [], "clouds": [], "evaluation": []}
    shells = addon.shells_of(root)
    for f in range(2, 2 + frames):
        t0 = time.perf_counter()
        scene.frame_set(f)
        whole.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        water, clouds = lp.frame(params, f - 1, 24.0)
        rust.append(time.perf_counter() - t0)
        for name, m in (("water", water), ("clouds", clouds)):
            t0 = time.perf_counter()
            bm.set_mesh(shells[name].data, m, name == "clouds", exact, lp.edges, None, True)
            pieces[name].append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        bpy.context.evaluated_depsgraph_get().update()
        pieces["evaluation"].append(time.perf_counter() - t0)
    w, r = statistics.median(whole) * 1e3, statistics.median(rust) * 1e3
    water = len(bpy.data.objects["water"].data.vertices)
    clouds = len(bpy.data.objects["clouds"].data.vertices)
    print(
        f"segments {segments}, {'exact' if exact else 'Blender'} normals: handler {w:.1f} ms a frame = Rust {r:.1f} ms + Blender's "
        f"mesh update {w - r:.1f} ms (water {water} vertices, clouds {clouds}; "
        f"median of {frames} frames)"
    )
    print(
        "    of the update: "
        + ", ".join(f"{k} {statistics.median(v) * 1e3:.1f} ms" for k, v in pieces.items())
        + " (set_mesh of each shell, then Blender's evaluation of both)"
    )
print(f"peak memory: {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB")
