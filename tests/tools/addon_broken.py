"""The add-on with a native module that does not load (built for another platform or
Python), run by tests/suite/blender_addon.rs:

    blender -b --python-exit-code 1 --python addon_broken.py -- ZIP DIR

It makes such a zip from the real one, installs and enables it: the add-on registers,
and adding the planet reports one clear message. Prints `RESULT ` and the message.
"""

import sys
import zipfile

import bpy

zip_path, out = sys.argv[sys.argv.index("--") + 1 :][:2]
broken = f"{out}/broken.zip"
with zipfile.ZipFile(zip_path) as src, zipfile.ZipFile(broken, "w") as dst:
    for item in src.infolist():
        data = src.read(item.filename)
        if item.filename.endswith("_native.abi3.so"):
            data = b"\x7fELF not a library for this machine"
        dst.writestr(item, data)
bpy.ops.preferences.addon_install(filepath=broken)
bpy.ops.preferences.addon_enable(module="little_planet_blender")
try:
    bpy.ops.mesh.little_planet_add()
except RuntimeError as e:
    print("RESULT " + str(e).replace("\n", " "))
else:
    raise SystemExit("the broken add-on added a planet")
