#!/usr/bin/env python3
# A stand-in for the `blender` executable on top of the `bpy` module (Blender 4.5 LTS as a
# Python module: `pip install bpy==4.5.17`, Python 3.11), so that `planet export --format
# blend --blender` and the Blender tests run on 4.5 too. It handles what they pass:
#   [--background] [--factory-startup] [--python-exit-code N] [FILE.blend]
#   [--python SCRIPT | --python-expr EXPR] [-o PATH] [-a] [-- ARGS...]
# Use: python3 -m venv /tmp/bpy && /tmp/bpy/bin/pip install bpy==4.5.17; then a folder
# with `blender` -> a copy of this file whose first line names /tmp/bpy/bin/python, put
# first on PATH (README.md, "In Blender", has the commands).
import sys
import bpy
argv = sys.argv[1:]
rest = []
if "--" in argv:
    i = argv.index("--"); rest = argv[i + 1:]; argv = argv[:i]
script = expr = blend = output = None
animate = False
i = 0
while i < len(argv):
    a = argv[i]
    if a in ("--background", "-b", "--factory-startup"): i += 1
    elif a == "--python-exit-code": i += 2
    elif a == "--python": script = argv[i + 1]; i += 2
    elif a == "--python-expr": expr = argv[i + 1]; i += 2
    elif a == "-o": output = argv[i + 1]; i += 2
    elif a == "-a": animate = True; i += 1
    else: blend = a; i += 1
if "--factory-startup" not in argv:
    # As Blender starts: the user's preferences and the add-ons they enable.
    import addon_utils
    bpy.ops.wm.read_userpref()
    for addon in list(bpy.context.preferences.addons):
        addon_utils.enable(addon.module, default_set=False, persistent=True)
if blend:
    bpy.ops.wm.open_mainfile(filepath=blend)
sys.argv = ["blender"] + (["--"] + rest if rest else [])
try:
    if script:
        exec(compile(open(script).read(), script, "exec"), {"__name__": "__main__", "__file__": script})
    if expr:
        exec(expr, {"__name__": "__main__"})
    if output:
        bpy.context.scene.render.filepath = output
    if animate:
        bpy.ops.render.render(animation=True)
except Exception:
    import traceback; traceback.print_exc(); sys.exit(1)
