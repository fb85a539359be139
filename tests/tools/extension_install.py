"""The Linux extension zip of src/python/dist.sh in Blender 4.5 (the bpy module), as a user
installs it: Edit > Preferences > Get Extensions > Install from Disk, into a fresh user
folder. The add-on's module must come from the extension's own wheel (Blender installs it
into the extensions' site-packages), and Add > Mesh > Little Planet must build the planet.

    python extension_install.py little_planet_blender-VERSION-linux_x64.zip USER_FOLDER
"""

import os
import pathlib
import shutil
import sys

zip_path, home = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
shutil.rmtree(home, ignore_errors=True)
home.mkdir(parents=True)
os.environ["BLENDER_USER_RESOURCES"] = str(home)

import bpy  # noqa: E402 (after the user folder is chosen)

bpy.ops.wm.read_factory_settings(use_empty=True)
assert bpy.ops.extensions.package_install_files(
    filepath=str(zip_path), repo="user_default", enable_on_install=True
) == {"FINISHED"}, "the extension did not install"
module = sys.modules.get("little_planet")
assert module is not None, "the add-on did not import little_planet"
where = pathlib.Path(module.__file__).resolve()
assert home in where.parents and "site-packages" in where.parts, f"little_planet came from {where}"
assert bpy.ops.mesh.little_planet_add() == {"FINISHED"}
root = bpy.data.objects["little planet"]
ground = next(c for c in root.children if c.get("little_planet_shell") == "ground")
segments = root.little_planet.segments
assert len(ground.data.vertices) == (segments + 1) ** 2 - 2, len(ground.data.vertices)
assert bpy.context.scene.render.use_lock_interface
print(f"ok: {zip_path.name} installed in Blender {bpy.app.version_string}; little_planet from {where.parent}; "
      f"the planet added ({len(ground.data.vertices)} ground vertices)")
