"""Planets as an artist multiplies them (run by tests/suite/blender_addon.rs):

    blender -b --python-exit-code 1 --python addon_planets.py -- ZIP DIR

two planets in one scene, each edited alone; one planet shown in a second scene at another
frame; a linked duplicate (Alt+D, sharing the meshes) and a full one (Shift+D); a planet
appended from another file; and values that the table or the memory check refuses, which
must reach the panel (the planet's `error`) and leave the meshes as they were. Each shell
is compared with the module's own build at that frame. Prints one JSON line, prefixed
`RESULT `.
"""

import json
import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from addon_setup import fresh_planet  # noqa: E402

zip_path, out = sys.argv[sys.argv.index("--") + 1 :][:2]
scene, first = fresh_planet(zip_path, 12)
addon = sys.modules["little_planet_blender"]
lp = addon.lp
first.little_planet.segments = 32
r = {"lock_interface": scene.render.use_lock_interface}


def shell(root, name):
    return next(c for c in root.children if c.get("little_planet_shell") == name)


def coords(root, name):
    me = shell(root, name).data
    co = np.empty(len(me.vertices) * 3, dtype=np.float32)
    me.vertices.foreach_get("co", co)
    return co


def expected(root, scene, name="water"):
    """The module's shell of `root`'s parameters at `scene`'s frame."""
    k, fps = addon.frame_index(scene)
    return lp.frame(addon.params_of(root.little_planet), k, fps)[name]["positions"].reshape(-1)


def right(root, scene):
    return all(np.array_equal(coords(root, n), expected(root, scene, n)) for n in ("water", "clouds"))


def select_only(root):
    for o in bpy.context.view_layer.objects:
        o.select_set(False)
    for o in [root, *root.children]:
        o.select_set(True)
    bpy.context.view_layer.objects.active = root


# Two planets in one scene: an edit of one leaves the other as it was.
assert bpy.ops.mesh.little_planet_add() == {"FINISHED"}
second = bpy.context.view_layer.objects.active
second.little_planet.segments = 32
before = coords(first, "water")
second.little_planet.sea_level = 20.0
r["two_planets_independent"] = bool(np.array_equal(before, coords(first, "water"))) and not np.array_equal(
    before, coords(second, "water")
)
scene.frame_set(5)
r["two_planets_frame"] = right(first, scene) and right(second, scene)


def ring_pixels(root):
    """The pixels of the image the planet's rings material reads."""
    nodes = shell(root, "rings").active_material.node_tree.nodes
    image = next(n.image for n in nodes if n.type == "TEX_IMAGE")
    return np.array(image.pixels[:])


second.little_planet.ring_color = (1.0, 0.0, 0.0)
r["rings_apart"] = not np.array_equal(ring_pixels(first), ring_pixels(second))

# The first planet in a second scene too, at another frame.
other = bpy.data.scenes.new("other")
other.render.fps, other.frame_start = 24, 1
other.collection.children.link(first.users_collection[0])
other.frame_set(9)
r["second_scene"] = right(first, other)
scene.frame_set(5)
r["back_in_first_scene"] = right(first, scene)

# A linked duplicate shares the meshes, and so the parameters; a full one is its own.
select_only(first)
bpy.ops.object.duplicate(linked=True)
linked = bpy.context.view_layer.objects.active
r["linked_shares_meshes"] = shell(linked, "water").data == shell(first, "water").data
linked.little_planet.sea_level = 5.0
r["linked_edit_reaches_original"] = first.little_planet.sea_level == 5.0
scene.frame_set(6)
r["linked_frame"] = right(first, scene) and right(linked, scene)
select_only(second)
bpy.ops.object.duplicate(linked=False)
full = bpy.context.view_layer.objects.active
before = coords(second, "water")
full.little_planet.sea_level = -10.0
r["full_duplicate_independent"] = (
    second.little_planet.sea_level == 20.0 and np.array_equal(before, coords(second, "water")) and right(full, scene)
)

# Refused values: the panel's message, the meshes as they were, until a good value.
ground = coords(first, "ground")
first.little_planet.segments = 65000  # within the table's range, beyond any machine's memory
r["refused_memory"] = first.little_planet.error
r["kept_after_refusal"] = bool(np.array_equal(ground, coords(first, "ground")))
scene.frame_set(7)
r["refused_on_frame"] = first.little_planet.error
first.little_planet.segments = 32
r["error_cleared"] = first.little_planet.error == "" and right(first, scene)

# Saved, then appended into a new file: a planet of its own there.
path = os.path.join(out, "planets.blend")
first.little_planet.seed = 7
bpy.ops.wm.save_as_mainfile(filepath=path)
bpy.ops.wm.read_homefile(use_empty=True)
new = bpy.context.scene
new.render.fps, new.frame_start = 24, 1
bpy.ops.wm.append(directory=path + "/Collection/", filename="Little Planet")
appended = next(o for o in new.objects if o.type == "EMPTY" and o.little_planet.is_planet)
new.frame_set(3)
r["appended_frame"] = appended.little_planet.seed == 7 and right(appended, new)
appended.little_planet.sea_level = 12.0
r["appended_edit"] = right(appended, new)
print("RESULT " + json.dumps(r))
