"""Little Planet for Blender: the planet of "My Little Planet", built live by little-planet's
Rust core (the `little_planet` module inside this add-on).

Add > Mesh > Little Planet makes a collection: an empty `little planet` that holds every
parameter (the Properties editor's Object tab, grouped as the original's), the
shells ground, water, clouds, atmosphere and sun as its children, the light and the
original's camera. The planet's own frame is the original's (Y up); the empty turns it to
Blender's Z up, so that the meshes hold Rust's numbers as they are.

- Editing a parameter rebuilds the shells it affects (the parameter table's `rebuilds`).
- Every parameter is an animatable property (keyframes, drivers). A persistent
  frame-change handler rebuilds the water and clouds at tau = time + 4 (frame - start) /
  fps from the parameters' values at that frame (and any other shell whose parameters
  changed, and the materials when a colour or opacity did), so frame k is frame k of
  `planet export --animate`, bit for bit.
- Each frame depends only on the file and its frame number: a render farm may split the
  frames over processes.
- The collection, the meshes, materials and render settings come from the scene builder
  `planet export --format blend` runs (`blender_scene.py` and `blender_mesh.py`, shipped
  beside this file): one copy, not two.
"""

bl_info = {
    "name": "Little Planet",
    "author": "little-planet",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Add > Mesh > Little Planet",
    "description": "The planet of 'My Little Planet', built live, every parameter animatable",
    "category": "Add Mesh",
}

import concurrent.futures
import json
import math

import bpy
from bpy.app.handlers import persistent

try:
    from . import little_planet as lp
    from . import blender_mesh, blender_scene

    IMPORT_ERROR = None
except Exception as e:  # a module built for another platform or Python
    lp = None
    blender_mesh = blender_scene = None
    IMPORT_ERROR = (
        "Little Planet's native module does not load in this Blender "
        f"({e}); it needs a 64-bit Linux Blender with Python 3.11 or later. "
        "Rebuild the add-on on this machine: bash src/python/build.sh"
    )


def specs():
    return lp.specs() if lp else []


def hex_to_rgb(text):
    return tuple(int(text[i : i + 2], 16) / 255.0 for i in (1, 3, 5))


def rgb_to_hex(c):
    return "#" + "".join(f"{max(0, min(255, round(v * 255))):02x}" for v in c)


def make_props():
    """The PropertyGroup class, one property per row of the parameter table: its range,
    default and effect (as the tooltip) come from the table."""
    ann = {
        "is_planet": bpy.props.BoolProperty(default=False, options={"HIDDEN"}),
        "exact_normals": bpy.props.BoolProperty(
            name="Exact normals",
            description="The CPU's exact vertex normals, as every export carries them: custom "
            "split normals (before Blender 4.5, the water's and clouds' are an attribute their "
            "materials shade with, as custom normals would cost most of a frame). Off: "
            "Blender's own smooth normals (averaged face normals)",
            default=True,
            update=on_edit,
        ),
    }
    for s in specs():
        kw = dict(name=s["key"].replace("_", " "), description=s["effect"], update=on_edit)
        if s["kind"] == "number":
            prop = bpy.props.FloatProperty(
                default=s["default"], min=s["min"], max=s["max"], precision=4, **kw
            )
        elif s["kind"] == "integer":
            prop = bpy.props.IntProperty(
                default=s["default"], min=int(s["min"]), max=min(int(s["max"]), 2**31 - 1), **kw
            )
        elif s["kind"] == "color":
            prop = bpy.props.FloatVectorProperty(
                default=hex_to_rgb(s["default"]), subtype="COLOR_GAMMA", size=3,
                min=0.0, max=1.0, **kw
            )
        else:
            prop = bpy.props.EnumProperty(
                items=[(n, n, "") for n in s["names"]], default=s["default"], **kw
            )
        ann[s["key"]] = prop
    return type("LittlePlanetProperties", (bpy.types.PropertyGroup,), {"__annotations__": ann})


def params_of(props):
    """The parameters as `little_planet.Params` takes them, from the properties' values
    now (at the current frame, after Blender evaluated keyframes and drivers)."""
    out = {}
    for s in specs():
        v = getattr(props, s["key"])
        if s["kind"] == "color":
            v = rgb_to_hex(v)
        elif s["kind"] == "number":
            v = float(v)
        out[s["key"]] = v
    return out


def frame_index(scene):
    fps = scene.render.fps / scene.render.fps_base
    return scene.frame_current - scene.frame_start, fps


# The clouds' new topology is found here while Blender takes the other shells.
TOPOLOGY = concurrent.futures.ThreadPoolExecutor(max_workers=1)


def shells_of(root):
    return {c["little_planet_shell"]: c for c in root.children if "little_planet_shell" in c}


def rebuild(root, names, scene, params):
    """Rebuilds shells `names` of planet `root` from `params` (`params_of`) at the scene's
    current frame."""
    objs = shells_of(root)
    k, fps = frame_index(scene)
    meshes = {}
    if any(n in lp.ANIMATED for n in names):
        water, clouds = lp.frame(params, k, fps)
        meshes.update(water=water, clouds=clouds)
    rest = [n for n in names if n not in lp.ANIMATED]
    if rest:
        p = dict(params, time=lp.frame_time(params, k, fps))
        meshes.update(lp.build(p, rest))
    exact = root.little_planet.exact_normals
    # The clouds' new topology (edges, corner UVs) is found on another thread while Blender
    # takes the other shells.
    clouds = TOPOLOGY.submit(blender_mesh.topology_of, meshes["clouds"], lp.edges) if "clouds" in meshes else None
    for name in names:
        if name in objs:
            prepared = clouds.result if name == "clouds" else None
            blender_mesh.set_mesh(
                objs[name].data, meshes[name], name == "clouds", exact, lp.edges, prepared, name in lp.ANIMATED
            )
    root["little_planet_built"] = json.dumps(dict(params, exact_normals=exact))


def changes(root, params):
    """What in `params` differs from the parameters the planet was built with (everything
    when nothing was built yet): the shells to rebuild, always with the water and clouds,
    which move every frame; and whether a shading input (a colour, an opacity: a parameter
    that rebuilds no shell) changed, so that the materials must follow."""
    try:
        built = json.loads(root.get("little_planet_built", "{}"))
    except ValueError:
        built = {}
    names = set(lp.ANIMATED)
    if built.get("exact_normals", True) != root.little_planet.exact_normals:
        names.update(lp.SHELLS)
    shading = False
    for s in specs():
        if built.get(s["key"]) != params[s["key"]]:
            names.update(s["rebuilds"])
            shading = shading or not s["rebuilds"]
    return [n for n in lp.SHELLS if n in names], shading


def follow(root, scene):
    """Brings planet `root` up to its parameters' values now. Raises ValueError, with the
    parameter table's message, for values the table refuses."""
    params = params_of(root.little_planet)
    names, shading = changes(root, params)
    rebuild(root, names, scene, params)
    if shading:
        update_materials(root, params)


def planets(scene):
    return [o for o in scene.objects if o.type == "EMPTY" and o.little_planet.is_planet]


def update_materials(root, params):
    """The shells' materials from the shading inputs (colours, opacities) of `params`."""
    shells = {name: [obj] for name, obj in shells_of(root).items()}
    blender_scene.set_materials(shells, json.loads(lp.scene_json(params)), None)


def on_edit(props, context):
    root = props.id_data
    if lp is None or not props.is_planet or getattr(root, "type", None) != "EMPTY":
        return
    try:
        follow(root, context.scene if context and context.scene else bpy.context.scene)
    except ValueError as e:  # held by the properties' limits; this is the table's word
        print(f"Little Planet: {e}")


@persistent
def on_frame(scene, depsgraph=None):
    if lp is None:
        return
    for root in planets(scene):
        try:
            follow(root, scene)
        except ValueError as e:
            print(f"Little Planet: frame {scene.frame_current}: {e}")


@persistent
def on_load(_dummy=None):
    if lp is None:
        return
    for scene in bpy.data.scenes:
        for root in planets(scene):
            root["little_planet_built"] = "{}"
            follow(root, scene)


def add_planet(context):
    """The planet (`blender_scene.new_planet`, as `--format blend` builds it), made live:
    its root holds the parameters, and every shell and material is built now."""
    scene = context.scene
    root, shells = blender_scene.new_planet(scene, json.loads(lp.scene_json(None)))
    root.little_planet.is_planet = True
    for name, objs in shells.items():
        objs[0]["little_planet_shell"] = name
    follow(root, scene)  # nothing built yet: every shell and material
    return root


class LITTLEPLANET_OT_add(bpy.types.Operator):
    """Add the planet of "My Little Planet": its shells, light and camera"""

    bl_idname = "mesh.little_planet_add"
    bl_label = "Little Planet"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        if lp is None:
            self.report({"ERROR"}, IMPORT_ERROR)
            return {"CANCELLED"}
        root = add_planet(context)
        for o in context.view_layer.objects:
            o.select_set(False)
        root.select_set(True)
        context.view_layer.objects.active = root
        return {"FINISHED"}


def planet_of(obj):
    """The planet `obj` belongs to (its root empty, or a shell's parent), or None."""
    while obj is not None:
        if obj.type == "EMPTY" and obj.little_planet.is_planet:
            return obj
        obj = obj.parent
    return None


class LITTLEPLANET_PT_panel(bpy.types.Panel):
    """The parameters of the selected planet, grouped as the original's panel"""

    bl_label = "Little Planet"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "object"

    @classmethod
    def poll(cls, context):
        return lp is None or planet_of(context.object) is not None

    def draw(self, context):
        if lp is None:
            self.layout.label(text=IMPORT_ERROR, icon="ERROR")
            return
        props = planet_of(context.object).little_planet
        self.layout.prop(props, "exact_normals")
        group = None
        col = self.layout
        for s in specs():
            if s["group"] != group:
                group = s["group"]
                box = self.layout.box()
                box.label(text=group)
                col = box.column()
            col.prop(props, s["key"])


def menu(self, context):
    self.layout.operator(LITTLEPLANET_OT_add.bl_idname, icon="WORLD")


CLASSES = []


def register():
    CLASSES.clear()
    if lp is not None:
        CLASSES.append(make_props())
    CLASSES.extend([LITTLEPLANET_OT_add, LITTLEPLANET_PT_panel])
    for c in CLASSES:
        bpy.utils.register_class(c)
    if lp is not None:
        bpy.types.Object.little_planet = bpy.props.PointerProperty(type=CLASSES[0])
        bpy.app.handlers.frame_change_post.append(on_frame)
        bpy.app.handlers.load_post.append(on_load)
    else:
        print(IMPORT_ERROR)
    bpy.types.VIEW3D_MT_mesh_add.append(menu)


def unregister():
    """Leaves every planet's shells as plain meshes (their data stays in the file)."""
    bpy.types.VIEW3D_MT_mesh_add.remove(menu)
    for h, f in ((bpy.app.handlers.frame_change_post, on_frame), (bpy.app.handlers.load_post, on_load)):
        if f in h:
            h.remove(f)
    if hasattr(bpy.types.Object, "little_planet"):
        del bpy.types.Object.little_planet
    for c in reversed(CLASSES):
        bpy.utils.unregister_class(c)
    CLASSES.clear()
