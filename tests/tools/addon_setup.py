"""What the add-on's test scripts share: a fresh Blender with the add-on installed from
its zip and enabled (and saved in the user's preferences, so that later processes load
it), an empty scene at 24 fps from frame 1, and the planet added."""

import bpy


def fresh_planet(zip_path, frame_end):
    """The scene and the planet's root empty."""
    bpy.ops.preferences.addon_install(filepath=zip_path)
    bpy.ops.preferences.addon_enable(module="little_planet_blender")
    bpy.ops.wm.save_userpref()
    bpy.ops.wm.read_homefile(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps, scene.render.fps_base = 24, 1.0
    scene.frame_start, scene.frame_end = 1, frame_end
    assert bpy.ops.mesh.little_planet_add() == {"FINISHED"}
    return scene, bpy.data.objects["little planet"]
