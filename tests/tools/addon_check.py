"""The add-on as a user drives it, in a fresh Blender (run by tests/suite/blender_addon.rs):

    blender -b --python-exit-code 1 --python addon_check.py -- ZIP DIR

installs and enables the add-on, adds the planet at 48 segments, steps frames 1, 2 and 4
and writes the water's and clouds' vertices (DIR/NAME_F.bin, float32) and the exact
normals Blender shades them with (DIR/NAME_F_normals.bin: the custom normals of 4.5, or
before it the shading attribute their materials read), keyframes the sea
level and measures the sea at frames 1 and 10, then saves DIR/planet.blend set up for a
small two-frame render. Prints one JSON line, prefixed `RESULT `.
"""

import json
import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from addon_setup import fresh_planet  # noqa: E402

zip_path, out = sys.argv[sys.argv.index("--") + 1 :][:2]
scene, root = fresh_planet(zip_path, 12)
props = root.little_planet
props.segments = 48


def coords(name):
    me = bpy.data.objects[name].data
    co = np.empty(len(me.vertices) * 3, dtype=np.float32)
    me.vertices.foreach_get("co", co)
    return co


blender_mesh = sys.modules["little_planet_blender"].blender_mesh
# Where Blender keeps the exact normals of a shell rebuilt every frame (blender_mesh.set_mesh).
NORMALS = "custom_normal" if blender_mesh.FREE_NORMALS else blender_mesh.NORMAL_ATTRIBUTE


def normals(name):
    attr = bpy.data.objects[name].data.attributes[NORMALS]
    assert (attr.data_type, attr.domain) == ("FLOAT_VECTOR", "POINT"), attr
    n = np.empty(len(attr.data) * 3, dtype=np.float32)
    attr.data.foreach_get("vector", n)
    return n


def shades_with_attribute(name):
    """Whether every BSDF of the shell's material takes its normal from a node chain that
    reads the normal attribute."""
    nodes = bpy.data.objects[name].data.materials[0].node_tree.nodes
    bsdfs = [n for n in nodes if n.type in ("BSDF_DIFFUSE", "BSDF_GLOSSY")]
    reads = any(n.type == "ATTRIBUTE" and n.attribute_name == blender_mesh.NORMAL_ATTRIBUTE for n in nodes)
    return bool(bsdfs) and reads and all(b.inputs["Normal"].is_linked for b in bsdfs)


for f in (1, 2, 4):
    scene.frame_set(f)
    for name in ("water", "clouds"):
        coords(name).tofile(f"{out}/{name}_{f}.bin")
        normals(name).tofile(f"{out}/{name}_{f}_normals.bin")


def topology_valid(name):
    """Whether the shell's edges are its triangles' edges, each once, and every corner names
    its own (Mesh.validate finds nothing to fix): the edges the add-on writes itself."""
    me = bpy.data.objects[name].data
    v = np.empty(len(me.loops), dtype=np.int32)
    me.loops.foreach_get("vertex_index", v)
    tri = v.reshape(-1, 3)
    sides = np.sort(np.stack([tri, np.roll(tri, -1, axis=1)], axis=-1).reshape(-1, 2), axis=1)
    return len(me.edges) == len(np.unique(sides, axis=0)) and not me.validate(verbose=False)


topology = {name: topology_valid(name) for name in ("water", "clouds")}
attribute_shading = {name: shades_with_attribute(name) for name in ("water", "clouds")}
custom_normals = {name: bpy.data.objects[name].data.has_custom_normals for name in ("water", "clouds")}

radius = lambda: float(np.linalg.norm(coords("water").reshape(-1, 3), axis=1).mean())
props.sea_level = 0.0
root.keyframe_insert("little_planet.sea_level", frame=1)
props.sea_level = 30.0
root.keyframe_insert("little_planet.sea_level", frame=10)
scene.frame_set(1)
r1 = radius()
scene.frame_set(10)
r10 = radius()
ground_vertices = len(bpy.data.objects["ground"].data.vertices)


def colours(name):
    mat = bpy.data.objects[name].data.materials[0]
    return [tuple(i.default_value) for n in mat.node_tree.nodes for i in n.inputs if i.type == "RGBA"]


# A keyframed colour: the material follows it from frame to frame.
props.cloud_color = (1.0, 1.0, 1.0)
root.keyframe_insert("little_planet.cloud_color", frame=1)
props.cloud_color = (1.0, 0.0, 0.0)
root.keyframe_insert("little_planet.cloud_color", frame=10)
scene.frame_set(1)
white = colours("clouds")
scene.frame_set(10)
red = colours("clouds")
# Out of range: the property's limit holds it.
props.segments = 1
held = props.segments
props.segments = 48

# Every number at each bound of the table rebuilds the planet with it: the properties'
# limits are the table's, and a bound is allowed as written (surface_intensity's maximum
# was refused, the planet left as it was).
bounds_built, bounds_refused = 0, []
for s in sys.modules["little_planet_blender"].lp.specs():
    if s["kind"] != "number":
        continue
    for bound in (s["min"], s["max"]):
        setattr(props, s["key"], bound)
        built = json.loads(root["little_planet_built"])
        if built[s["key"]] == float(getattr(props, s["key"])):
            bounds_built += 1
        else:
            bounds_refused.append(f"{s['key']} = {bound}")
    setattr(props, s["key"], s["default"])

# A shell switched off is hidden and emptied; switched on again, it is back as it was.
water = bpy.data.objects["water"]
before = len(water.data.vertices)
props.water = "off"
switched_off = [water.hide_render, water.hide_viewport, len(water.data.vertices)]
props.water = "on"
switched_on = [water.hide_render, water.hide_viewport, len(water.data.vertices) == before > 0]

# The rings, off by default, are an object hidden and empty; switched on, the annulus,
# its material reading the rings' texture as a packed image.
rings = bpy.data.objects["rings"]
rings_off = [rings.hide_render, len(rings.data.vertices)]
props.rings = "on"
image = bpy.data.images.get("rings")
rings_on = [
    rings.hide_render,
    len(rings.data.vertices),
    list(image.size) if image else None,
    image is not None and image.packed_file is not None,
    [n.image.name for n in rings.active_material.node_tree.nodes if n.type == "TEX_IMAGE" and n.image],
]
props.rings = "off"

# The night lights: their map a packed image of the planet's own that the ground's material
# reads (gated by the sun), the light where sun_azimuth puts it; off, no map is read.
ground = bpy.data.objects["ground"]
light = next(o for o in root.children if o.get("little_planet_light"))


def lit_texels(image):
    import numpy as np

    px = np.empty(len(image.pixels), dtype=np.float32)
    image.pixels.foreach_get(px)
    return int((px.reshape(-1, 4)[:, :3].max(axis=1) > 0).sum())


def ground_images():
    return sorted(n.image.name for n in ground.active_material.node_tree.nodes if n.type == "TEX_IMAGE" and n.image)


props.night_lights = 2.0
props.sun_azimuth = 150.0
night = bpy.data.images.get(root.get("little_planet_night", ""))
night_on = [
    list(night.size) if night else None,
    night is not None and night.packed_file is not None,
    ground_images(),
    [round(v, 1) for v in light.location],
    lit_texels(night) > 0 if night else False,
]
props.night_lights = 0.0
props.sun_azimuth = 0.0
night_off = [ground_images(), [round(v, 1) for v in light.location]]


# "Bake maps": every layer a packed image of the planet's, 16-bit heights as floats that decode
# to lp.maps' samples, and the ground's material reading the colour and normal maps; an edit
# of the ground unhooks them (they are of the old ground); a refusal shows in the panel.
addon = sys.modules["little_planet_blender"]
bpy.context.view_layer.objects.active = root
baked = bpy.ops.object.little_planet_bake_maps(width=64)
side = json.loads(root["little_planet_maps"])
height = bpy.data.images[side["images"]["height"]]
arrays, _ = addon.lp.maps(addon.params_of(props), 64)
hp = np.empty(len(height.pixels), dtype=np.float32)
height.pixels.foreach_get(hp)
hp = hp.reshape(32, 64, 4)[::-1, :, 0]
maps_on = [
    list(baked),
    sorted(side["images"]),
    list(height.size),
    all(bpy.data.images[n].packed_file is not None for n in side["images"].values()),
    bool(np.abs(hp * 65535 - arrays["height"]).max() < 0.5),
    ground_images(),
]
props.altitude = 30.0
maps_unhooked = ground_images()
try:
    bpy.ops.object.little_planet_bake_maps(width=1001)
    refused_bake = ["FINISHED"]
except RuntimeError:  # an operator that reports an error raises in a script
    refused_bake = ["CANCELLED"]
refused_bake.append(props.error)
props.altitude = 40.0


# A gas giant: the ground a sphere whose colours the frame handler moves (the bands drift).
def ground_colours():
    import numpy as np

    attr = ground.data.color_attributes[0]
    c = np.empty(len(attr.data) * 4, dtype=np.float32)
    attr.data.foreach_get("color", c)
    return c


props.surface = "gas"
scene.frame_set(1)
gas_first = ground_colours()
radii = {round(v.co.length, 2) for v in ground.data.vertices}
scene.frame_set(40)
gas_moved = ground_colours()
gas = [sorted(radii), bool(bpy.data.objects["water"].hide_render), bool((gas_first != gas_moved).any())]
scene.frame_set(1)
props.surface = "rock"

scene.render.resolution_x = scene.render.resolution_y = 48
scene.cycles.samples = 2
scene.cycles.seed = 7
scene.frame_start, scene.frame_end = 1, 2
scene.render.filepath = f"{out}/render_"
scene.render.image_settings.file_format = "PNG"
scene.frame_set(1)
bpy.ops.wm.save_as_mainfile(filepath=f"{out}/planet.blend")

# Removing the add-on leaves the shells as plain meshes.
counts = {o.name: len(o.data.vertices) for o in bpy.data.objects if o.type == "MESH"}
bpy.ops.preferences.addon_disable(module="little_planet_blender")
plain = {o.name: len(o.data.vertices) for o in bpy.data.objects if o.type == "MESH"}
assert plain == counts and plain["ground"] > 0, (plain, counts)
assert not hasattr(bpy.types.Object, "little_planet")
scene.frame_set(3)  # no handler is left behind
assert {o.name: len(o.data.vertices) for o in bpy.data.objects if o.type == "MESH"} == counts
print("RESULT " + json.dumps({
    "r1": r1, "r10": r10, "ground_vertices": ground_vertices, "held": held,
    "bounds_built": bounds_built, "bounds_refused": bounds_refused,
    "switched_off": switched_off, "switched_on": switched_on,
    "rings_off": rings_off, "rings_on": rings_on, "night_on": night_on, "night_off": night_off, "gas": gas,
    "maps_on": maps_on, "maps_unhooked": maps_unhooked, "refused_bake": refused_bake,
    "colour_moved": white != red and any(c[1] < 0.01 and c[0] > 0.5 for c in red),
    "materials": sorted(m.name for m in bpy.data.materials if m.users),
    "free_normals": blender_mesh.FREE_NORMALS, "attribute_shading": attribute_shading,
    "custom_normals": custom_normals, "topology_valid": topology,
    "legacy_edges": blender_mesh.LEGACY_EDGES, "version": list(bpy.app.version[:2]),
}))
