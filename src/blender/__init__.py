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
- Motion blur: at a subframe the handler moves only the shells whose topology stays (the
  water, at frame + subframe); the clouds, cut anew each frame, stay the frame's and
  render sharp.
- Adding a planet turns on Render > Lock Interface: the handler changes meshes while a
  render reads them, which Blender allows only with the interface locked
  (`bpy.app.handlers`, "Note on Altering Data"). The panel warns where it is off.
- A value the parameter table or the memory check refuses shows in the panel (and in a
  popup where a window is open); the planet keeps its last good state.
- Linked duplicates (Alt+D) share the shells' meshes, so they share the parameters too:
  an edit of one is copied to the others. Full duplicates (Shift+D) and appended planets
  are planets of their own.
- The collection, the meshes, materials and render settings come from the scene builder
  `planet export --format blend` runs (`blender_scene.py` and `blender_mesh.py`, modules
  of this add-on): one copy, not two.
"""

# "version" is the crate's (Cargo.toml), written in by src/python/dist.py (`addon_files`).
bl_info = {
    "name": "Little Planet",
    "author": "little-planet",
    "blender": (3, 4, 0),
    "location": "View3D > Add > Mesh > Little Planet",
    "description": "The planet of 'My Little Planet', built live, every parameter animatable",
    "category": "Add Mesh",
}

import concurrent.futures
import importlib
import importlib.util
import json
import math

import bpy
from bpy.app.handlers import persistent

from . import blender_mesh, blender_scene


def load_module():
    """`little_planet`: inside the legacy add-on's folder (Blender 3.x), or installed by
    Blender from the extension's wheel for this platform (4.2 and later)."""
    inside = __name__ + ".little_planet"
    if importlib.util.find_spec(inside) is not None:
        return importlib.import_module(inside)
    return importlib.import_module("little_planet")


try:
    lp = load_module()
    IMPORT_ERROR = None
except Exception as e:  # a module built for another platform or Python
    lp = None
    IMPORT_ERROR = (
        "Little Planet's native module does not load in this Blender "
        f"({e}); it needs Python 3.11 or later and the add-on's zip for this platform "
        "(README.md, \"Live in Blender\"). Or build the add-on on this machine: bash src/python/build.sh"
    )

# What scene.json says of the shells: whose triangles change with time (the clouds, cut
# anew each frame), and which a motion-blur subframe moves (animated, one topology). A
# planet has an object and a material for every shell, hidden and emptied while its switch
# is off (`rebuild`), so that switching it on shows it.
SCENE_SHELLS = json.loads(lp.scene_json(None, every_shell=True))["shells"] if lp else []
CHANGING = [s["name"] for s in SCENE_SHELLS if s["topology_changes"]]
BLURRED = [s["name"] for s in SCENE_SHELLS if s["animated"] and not s["topology_changes"]]
# The name scene.json gives the rings' image (each planet's is this, or Blender's ".001"...).
RING_IMAGE = next((s["material"]["texture"] for s in SCENE_SHELLS if s["material"]["texture"]), "rings")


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
        # The last refusal (the table's or the memory check's message), shown by the panel.
        "error": bpy.props.StringProperty(default="", options={"HIDDEN"}),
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
    """The animation's frame number (0 at the scene's start; a motion-blur step adds its
    subframe; before the start, the first frame holds, as a cache does) and the frame rate."""
    fps = scene.render.fps / scene.render.fps_base
    return max(0.0, scene.frame_current - scene.frame_start + scene.frame_subframe), fps


# A changing shell's new topology is found here while Blender takes the other shells.
TOPOLOGY = concurrent.futures.ThreadPoolExecutor(max_workers=1)


def shells_of(root):
    return {c["little_planet_shell"]: c for c in root.children if "little_planet_shell" in c}


def meshes_at(params, names, scene):
    """Shells `names` of `params` at the scene's frame, all built before any is written."""
    k, fps = frame_index(scene)
    meshes = {}
    if all(n in names for n in lp.ANIMATED):
        meshes.update(lp.frame(params, k, fps))
    rest = [n for n in names if n not in meshes]
    if rest:
        meshes.update(lp.build(dict(params, time=lp.frame_time(params, k, fps)), rest))
    return meshes


def rebuild(root, names, scene, params, record=True):
    """Rebuilds shells `names` of planet `root` from `params` (`params_of`) at the scene's
    current frame; `record`: remember `params` as what the planet was built with."""
    objs = shells_of(root)
    meshes = meshes_at(params, names, scene)
    exact = root.little_planet.exact_normals
    # A new topology (edges, corner UVs) is found on another thread while Blender takes the
    # other shells.
    pending = {n: TOPOLOGY.submit(blender_mesh.topology_of, meshes[n], lp.edges) for n in CHANGING if n in meshes}
    for name in names:
        if name in objs:
            obj = objs[name]
            # A shell switched off (`water`, `clouds`, `atmosphere`, `rings`) is in no
            # render: hidden from it, its mesh emptied (so the viewport draws nothing, while
            # the object stays selectable and duplicates with the planet), until it is
            # switched on again. Only a change of the switch touches the object's
            # visibility: a user's own hiding stays.
            off = name not in meshes
            if bool(obj.get("little_planet_off", False)) != off:
                obj["little_planet_off"] = off
                obj.hide_render = off
            if off:
                if len(obj.data.vertices):
                    obj.data.clear_geometry()
                continue
            prepared = pending[name].result if name in pending else None
            blender_mesh.set_mesh(
                obj.data, meshes[name], name in CHANGING, exact, lp.edges, prepared, name in lp.ANIMATED
            )
    if record:
        root["little_planet_built"] = json.dumps(dict(params, exact_normals=exact))


def changes(root, params):
    """What in `params` differs from the parameters the planet was built with (everything
    when nothing was built yet): the shells to rebuild, always with the water and clouds,
    which move every frame (and a gas giant's drifting ground); and whether a shading
    input (a colour, an opacity: a parameter that rebuilds no shell) changed, so that the
    materials must follow."""
    try:
        built = json.loads(root.get("little_planet_built", "{}"))
    except ValueError:
        built = {}
    names = set(lp.ANIMATED)
    if params["surface"] == "gas" and params["gas_drift"] > 0:
        names.add("ground")  # a gas giant's bands drift with time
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
    if scene.frame_subframe:
        # A motion-blur step: only the shells that keep their topology move.
        rebuild(root, BLURRED, scene, params, record=False)
        return
    names, shading = changes(root, params)
    rebuild(root, names, scene, params)
    if "ground" in names and root.get("little_planet_maps_hooked"):
        # Baked maps are of the ground they were baked from: a new ground unhooks them.
        del root["little_planet_maps_hooked"]
        shading = True
    # The night lights' map follows the ground (a gas giant, whose ground moves every
    # frame, has none).
    if shading or (has_night_lights(params) and "ground" in names):
        update_materials(root, params)
    root.little_planet.error = ""


def planets(scene):
    """The planets in `scene`, one per set of shell meshes: a linked duplicate shares its
    original's meshes and parameters, and is built once."""
    seen, out = set(), []
    for o in scene.objects:
        if o.type == "EMPTY" and o.little_planet.is_planet:
            data = meshes_key(o)
            if data not in seen:
                seen.add(data)
                out.append(o)
    return out


def meshes_key(root):
    return tuple(sorted(obj.data.as_pointer() for obj in shells_of(root).values()))


def twins(root):
    """The other planets whose shells are `root`'s meshes (linked duplicates)."""
    key = meshes_key(root)
    return [
        o
        for o in bpy.data.objects
        if o != root and o.type == "EMPTY" and o.little_planet.is_planet and meshes_key(o) == key
    ]


def refuse(root, message, popup):
    """Shows a refusal where the user looks: the panel, and a popup where a window is open."""
    root.little_planet.error = message
    print(f"Little Planet: {root.name}: {message}")
    wm = bpy.context.window_manager
    if popup and wm is not None and wm.windows and not bpy.app.background:
        wm.popup_menu(lambda menu, _: menu.layout.label(text=message), title="Little Planet", icon="ERROR")


def ring_image(root, params):
    """The rings' texture of `params` (`lp.ring_texture`) as a packed image of planet
    `root`'s own (two planets' rings may differ; a duplicate gets its own at its first
    edit), whose name the planet keeps. Returns the name."""
    texels = lp.ring_texture(params)
    width = len(texels) // 4
    image = bpy.data.images.get(root.get("little_planet_rings", ""))
    if image is None or image.get("little_planet_root") != root.name or tuple(image.size) != (width, 1):
        image = bpy.data.images.new(RING_IMAGE, width, 1, alpha=True)
        image["little_planet_root"] = root.name
        root["little_planet_rings"] = image.name
    image.pixels.foreach_set([b / 255.0 for b in texels])
    image.pack()
    return image.name


def has_night_lights(params):
    """`Params::has_night_lights`: lights above 0 on a rocky planet."""
    return params["night_lights"] > 0 and params["surface"] == "rock"


# The width of the night lights' map in the add-on (`lp.night_texture`): its towns span a
# few texels.
NIGHT_WIDTH = 2048


def night_image(root, params):
    """The night lights' emission map of `params` (`lp.night_texture`) as a packed image of
    planet `root`'s own, or None where they are off or the ground has no UVs (the ico
    sphere). Returns the name."""
    if not has_night_lights(params) or params["sphere"] != "uv" or params["normals"] == "flat":
        return None
    import numpy as np

    w, h = NIGHT_WIDTH, NIGHT_WIDTH // 2
    rgb = np.frombuffer(lp.night_texture(params, w), dtype=np.uint8).reshape(h, w, 3)
    rgba = np.ones((h, w, 4), dtype=np.float32)
    rgba[:, :, :3] = rgb[::-1] / 255.0  # Blender's rows run from the bottom
    image = bpy.data.images.get(root.get("little_planet_night", ""))
    if image is None or image.get("little_planet_root") != root.name:
        image = bpy.data.images.new("ground_emissive", w, h)
        image["little_planet_root"] = root.name
        root["little_planet_night"] = image.name
    image.pixels.foreach_set(rgba.ravel())
    image.pack()
    return image.name


def update_materials(root, params):
    """The shells' materials from the shading inputs (colours, opacities) of `params`, for
    every shell, those switched off too; the rings' and the night lights' reading the
    planet's own images; the light where `sun_azimuth` puts it."""
    shells = {name: [obj] for name, obj in shells_of(root).items()}
    image = ring_image(root, params)
    night = night_image(root, params)
    cfg = json.loads(lp.scene_json(params, every_shell=True))
    for shell in cfg["shells"]:
        if shell["material"]["texture"]:
            shell["material"]["texture"] = image
        if shell["material"]["night"]:
            shell["material"]["night"]["image"] = night or ""
        if shell["location"] is not None and shell["name"] in shells:
            shells[shell["name"]][0].location = shell["location"]
    blender_scene.set_materials(shells, cfg, baked_textures(root))
    blender_scene.place_light(root, cfg)


def baked_textures(root):
    """The ground's colour and normal maps that "Bake maps" hooked to its material (the
    names `blender_scene.set_materials` takes), or None."""
    if not root.get("little_planet_maps_hooked"):
        return None
    names = json.loads(root["little_planet_maps_hooked"])
    if not all(bpy.data.images.get(n) for n in names.values()):
        return None
    return names


def map_image(root, name, a, colour):
    """Numpy map `a` (H x W or H x W x 3, rows from the top: `lp.maps`') as a packed image
    `name` of planet `root`'s own, float where the samples are wider than a byte."""
    import numpy as np

    h, w = a.shape[:2]
    wide = a.dtype != np.uint8
    image = bpy.data.images.get(name)
    if image is None or tuple(image.size) != (w, h) or bool(image.is_float) != wide:
        if image is not None:
            bpy.data.images.remove(image)
        image = bpy.data.images.new(name, w, h, float_buffer=wide)
    image.colorspace_settings.name = "sRGB" if colour else "Non-Color"
    scale = {np.uint8: 255.0, np.uint16: 65535.0}.get(a.dtype.type, 1.0)
    rgba = np.ones((h, w, 4), dtype=np.float32)
    v = a.astype(np.float32) / scale
    rgba[:, :, :3] = v[:, :, :3] if v.ndim == 3 else v[:, :, None]
    image.pixels.foreach_set(rgba[::-1].ravel())  # Blender's rows run from the bottom
    image["little_planet_root"] = root.name
    image.pack()
    return image


def bake_maps(root, width):
    """"Bake maps": every map of `lp.maps` (equirectangular, `width` wide) as packed images
    named "PLANET STEM", the sidecar kept on the planet (`little_planet_maps`), and the
    ground's material reading the colour map and `lp.bake`'s tangent-space normal map (the
    one baked against this mesh's tangents, as `--texture`'s). Raises ValueError with the
    core's message for what cannot be baked."""
    import os
    import tempfile

    params = params_of(root.little_planet)
    arrays, side = lp.maps(params, width)
    colour_layers = {"albedo", "emission"}
    names = {}
    for f in side["files"]:
        stem = os.path.splitext(f["file"])[0]
        image = map_image(root, f"{root.name} {stem}", arrays[stem], f["layer"] in colour_layers)
        if "scale" in f:
            image["little_planet_scale"], image["little_planet_offset"] = f["scale"], f["offset"]
        names[stem] = image.name
    root["little_planet_maps"] = json.dumps(dict(side, images=names))
    if params["sphere"] != "uv" or params["normals"] == "flat":
        return names  # no texture coordinates to hook the maps to
    _, normal = lp.bake(params, width)
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "ground_normal.png")
        with open(path, "wb") as out:
            out.write(normal)
        name = f"{root.name} ground_normal"
        old = bpy.data.images.get(name)
        if old is not None:
            bpy.data.images.remove(old)
        image = bpy.data.images.load(path)
        image.name = name
        image.pack()
    root["little_planet_maps_hooked"] = json.dumps({"color": names["albedo"], "normal": image.name})
    update_materials(root, params)
    return names


# Set while an edit is copied to a planet's linked duplicates, whose updates then wait.
SYNCING = []


def on_edit(props, context):
    root = props.id_data
    if lp is None or SYNCING or not props.is_planet or getattr(root, "type", None) != "EMPTY":
        return
    scene = context.scene if context and context.scene else bpy.context.scene
    try:
        follow(root, scene)
    except ValueError as e:  # the table's or the memory check's word
        refuse(root, str(e), popup=True)
        return
    SYNCING.append(root)
    try:
        for twin in twins(root):
            for key in ["exact_normals"] + [s["key"] for s in specs()]:
                setattr(twin.little_planet, key, getattr(props, key))
            twin["little_planet_built"] = root["little_planet_built"]
            twin.little_planet.error = ""
    finally:
        SYNCING.clear()


@persistent
def on_frame(scene, depsgraph=None):
    if lp is None:
        return
    for root in planets(scene):
        try:
            follow(root, scene)
        except ValueError as e:
            refuse(root, f"frame {scene.frame_current}: {e}", popup=False)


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
    cfg = json.loads(lp.scene_json(None, every_shell=True))
    root, shells = blender_scene.new_planet(scene, cfg)
    root.little_planet.is_planet = True
    for shell in cfg["shells"]:
        obj = shells[shell["name"]][0]
        obj["little_planet_shell"] = shell["name"]
        if shell["topology_changes"] and hasattr(obj, "cycles"):
            obj.cycles.use_deform_motion = False  # sharp: its topology differs at a subframe
        elif shell["name"] in BLURRED:
            # Cycles blurs the deformation only of a mesh with an enabled deforming modifier;
            # this one moves by (1 - mid level) * strength = 0, so the handler's vertices render.
            blur = obj.modifiers.new("motion blur", "DISPLACE")
            blur.direction, blur.mid_level, blur.strength = "X", 1.0, 1.0
    scene.render.use_lock_interface = True
    follow(root, scene)  # nothing built yet: every shell and material
    return root


LOCK_WHY = (
    "Render > Lock Interface is on: the planet's water and clouds change every frame, "
    "and the viewport must not draw them while a render reads them"
)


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
        self.report({"INFO"}, LOCK_WHY)
        for o in context.view_layer.objects:
            o.select_set(False)
        root.select_set(True)
        context.view_layer.objects.active = root
        return {"FINISHED"}


class LITTLEPLANET_OT_bake_maps(bpy.types.Operator):
    """Bake the planet's texture maps (as `planet maps`) into packed images, and hook the
    colour and normal maps to the ground's material"""

    bl_idname = "object.little_planet_bake_maps"
    bl_label = "Bake maps"
    bl_options = {"REGISTER", "UNDO"}

    width: bpy.props.IntProperty(
        name="Width", description="The maps' width (they are W x W/2)", default=2048, min=16, max=16384
    )

    @classmethod
    def poll(cls, context):
        return lp is not None and planet_of(context.object) is not None

    def execute(self, context):
        root = planet_of(context.object)
        try:
            names = bake_maps(root, self.width)
        except ValueError as e:  # the core's word: what cannot be baked, and what can
            refuse(root, str(e), popup=False)
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        root.little_planet.error = ""
        self.report({"INFO"}, f"baked {len(names)} maps of {self.width} x {self.width // 2}")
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
        if props.error:
            box = self.layout.box()
            box.label(text="Refused; the planet shows its last good values:", icon="ERROR")
            for line in wrap(props.error):
                box.label(text=line)
        render = context.scene.render
        if not render.use_lock_interface:
            box = self.layout.box()
            box.label(text="Lock Interface is off: rendering may crash Blender", icon="ERROR")
            box.label(text="(the planet's meshes change every frame)")
            box.prop(render, "use_lock_interface")
        self.layout.prop(props, "exact_normals")
        self.layout.operator(LITTLEPLANET_OT_bake_maps.bl_idname, icon="TEXTURE")
        group = None
        col = self.layout
        switches = {s["shell"]: s["key"] for s in specs() if s["switch"]}
        for s in specs():
            if s["group"] != group:
                group, said = s["group"], set()
                box = self.layout.box()
                box.label(text=group)
                col = box.column()
            switch = switches.get(s["shell"])
            off = switch is not None and not s["switch"] and getattr(props, switch) == "off"
            if off and s["shell"] not in said:
                said.add(s["shell"])
                col.label(text=f"{s['shell']} is off (Worlds: {switch})", icon="HIDE_ON")
            row = col.row()
            row.enabled = not off
            row.prop(props, s["key"])


def wrap(text, width=60):
    """`text` in lines of the panel's width."""
    import textwrap

    return textwrap.wrap(text, width) or [""]


def menu(self, context):
    self.layout.operator(LITTLEPLANET_OT_add.bl_idname, icon="WORLD")


CLASSES = []


def register():
    CLASSES.clear()
    if lp is not None:
        CLASSES.append(make_props())
    CLASSES.extend([LITTLEPLANET_OT_add, LITTLEPLANET_OT_bake_maps, LITTLEPLANET_PT_panel])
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
