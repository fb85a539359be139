"""README.md's picture of the add-on (the lab's `addon-image`): Blender's window under
xvfb-run with the planet added and its panel open, saved as a screenshot. Run it twice
with the same fresh user folders: the first run (background) installs the add-on and
turns the splash off, the second takes the picture.

    blender -b --python addon_panel.py -- ZIP
    xvfb-run -a -s "-screen 0 1600x1000x24" blender --python addon_panel.py -- ZIP PNG
"""

import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1 :]
if bpy.app.background:
    bpy.ops.preferences.addon_install(filepath=args[0])
    bpy.ops.preferences.addon_enable(module="little_planet_blender")
    bpy.context.preferences.view.show_splash = False
    bpy.ops.wm.save_userpref()
    raise SystemExit(0)
png = args[1]
for o in list(bpy.data.objects):
    bpy.data.objects.remove(o)
bpy.ops.mesh.little_planet_add()
bpy.data.objects["little planet"].little_planet.segments = 128


def shoot():
    for area in bpy.context.screen.areas:
        if area.type == "VIEW_3D":
            space = area.spaces[0]
            space.shading.type = "RENDERED"
            space.overlay.show_overlays = False
            space.shading.use_scene_world = True
            space.shading.use_scene_lights = True
            space.region_3d.view_perspective = "CAMERA"
        if area.type == "PROPERTIES":
            area.spaces[0].context = "OBJECT"
            region = [r for r in area.regions if r.type == "WINDOW"][0]
            with bpy.context.temp_override(area=area, region=region):
                for _ in range(12):
                    bpy.ops.view2d.scroll_down(deltay=100)
    bpy.app.timers.register(save, first_interval=25.0)


def save():
    bpy.ops.screen.screenshot(filepath=png)
    bpy.ops.wm.quit_blender()


bpy.app.timers.register(shoot, first_interval=2.0)
