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
- The materials and render settings come from the script `planet export --format blend`
  runs (`blender_scene.py`, shipped beside this file): one copy, not two.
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

import ctypes
import json
import math

import bpy
from bpy.app.handlers import persistent

try:
    from . import little_planet as lp
    from . import blender_scene

    IMPORT_ERROR = None
except Exception as e:  # a module built for another platform or Python
    lp = None
    blender_scene = None
    IMPORT_ERROR = (
        "Little Planet's native module does not load in this Blender "
        f"({e}); it needs a 64-bit Linux Blender with Python 3.11 or later. "
        "Rebuild the add-on on this machine: bash src/python/build.sh"
    )

ANIMATED = ("water", "clouds")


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
            description="The CPU's exact vertex normals as custom split normals, as every "
            "export carries them. Off: Blender's own smooth normals (averaged face normals), "
            "several times faster per frame for scrubbing",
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


# Blender 4.5 and later keep a mesh's custom normals as its attribute "custom_normal", and
# take a float3 one on the points as the normals themselves: exact, and one copy (0.3 ms
# for a 32 514-vertex sphere in 4.5, where normals_split_custom_set_from_vertices, which
# encodes them per corner, takes 70).
FREE_NORMALS = bpy.app.version >= (4, 5, 0)


def set_free_normals(me, normals):
    attr = me.attributes.get("custom_normal")
    if attr is not None and (attr.data_type, attr.domain) != ("FLOAT_VECTOR", "POINT"):
        me.attributes.remove(attr)
        attr = None
    if attr is None:
        attr = me.attributes.new("custom_normal", "FLOAT_VECTOR", "POINT")
    attr.data.foreach_set("vector", normals.ravel())


def write(me, attribute, field, collection, prop, values):
    """Writes `values` into the mesh's generic `attribute` where Blender has it (one copy;
    "position" from 3.5, ".corner_vert" from 4.0), else through `collection`'s `prop`, which
    goes element by element (11 ms for the clouds' 120 000 corners in 4.5, 0.2 ms as the
    attribute)."""
    attr = me.attributes.get(attribute)
    if attr is not None:
        attr.data.foreach_set(field, values)
    else:
        collection.foreach_set(prop, values)


FACE_OFFSETS = None  # whether set_triangle_offsets may write the offsets in place


def face_offsets_in_place():
    """Whether this Blender keeps a mesh's faces as one int array of offsets (4.0 and
    later), the one `polygons[0].as_pointer()` points at, so that the triangles' offsets
    can be written in one copy: 0.4 ms for the clouds' 39 000 faces at 256 segments and
    4 ms for 533 000 at 1024, where `polygons.foreach_set("loop_start")`, which goes face
    by face in 4.x, takes 7.7 and 163 ms.
    Checked once, on a probe mesh whose faces must then read back as written."""
    global FACE_OFFSETS
    if FACE_OFFSETS is None:
        FACE_OFFSETS = False
        if bpy.app.version >= (4, 0, 0):
            me = bpy.data.meshes.new(".little_planet_probe")
            try:
                me.vertices.add(3)
                me.loops.add(6)
                me.polygons.add(2)
                ptr = me.polygons[0].as_pointer()
                if me.polygons[1].as_pointer() - ptr == ctypes.sizeof(ctypes.c_int):
                    (ctypes.c_int * 3).from_address(ptr)[:] = [0, 3, 6]
                    faces = [(f.loop_start, f.loop_total) for f in me.polygons]
                    FACE_OFFSETS = faces == [(0, 3), (3, 3)]
            finally:
                bpy.data.meshes.remove(me)
    return FACE_OFFSETS


def set_triangle_offsets(me, t):
    """Faces 0..t of mesh `me`, just added, become the triangles of corners 3i..3i+2."""
    import numpy as np

    offsets = np.arange(0, 3 * t + 1, 3, dtype=np.int32)
    if t and face_offsets_in_place():
        # The t + 1 offsets (the last is the corner count) of a mesh whose faces were just
        # added, so that the array is the mesh's own (not shared with an undo step).
        dst = (ctypes.c_int * (t + 1)).from_address(me.polygons[0].as_pointer())
        np.ctypeslib.as_array(dst)[:] = offsets
    else:
        me.polygons.foreach_set("loop_start", offsets[:-1])


LEGACY_STRUCTS = None  # whether set_legacy_triangles may write the structs in place

# Blender 3.x keeps a mesh's corners as MLoop {uint v, e} and its faces as MPoly
# {int loopstart, totloop; short mat_nr; char flag, _pad}, ME_SMOOTH = 1 in the flag
# (DNA_meshdata_types.h), until the 2023 refactors moved both to attributes and offsets.
# Only 3.4 is tested; the range below is a fence, and the probe is the check.
LOOP_STRUCT = [("v", "<u4"), ("e", "<u4")]
POLY_STRUCT = [
    ("loopstart", "<i4"),
    ("totloop", "<i4"),
    ("mat_nr", "<i2"),
    ("flag", "u1"),
    ("pad", "u1"),
]
ME_SMOOTH = 1


def structs_of(me, collection, fields, count):
    """The first `count` elements of `collection` of mesh `me` (its loops or polygons) as a
    numpy array of `fields` over Blender's own memory."""
    import numpy as np

    dtype = np.dtype(fields)
    raw = (ctypes.c_uint8 * (dtype.itemsize * count)).from_address(collection[0].as_pointer())
    return np.ctypeslib.as_array(raw).view(dtype)


def legacy_structs_in_place():
    """Whether this Blender (3.0 to 3.5) keeps corners and faces as the arrays of MLoop and
    MPoly above, so that the triangles go in with one copy each: in 3.4, for the clouds at
    256 segments, MeshLoop.vertex_index and MeshPolygon's loop_start, loop_total and
    use_smooth through foreach_set, element by element, take 22, 7.5, 5.5 and 3 ms.
    Checked once, on a probe mesh whose corners and faces must read back as written."""
    global LEGACY_STRUCTS
    if LEGACY_STRUCTS is None:
        LEGACY_STRUCTS = False
        if (3, 0, 0) <= bpy.app.version < (3, 6, 0):
            me = bpy.data.meshes.new(".little_planet_probe")
            try:
                me.vertices.add(4)
                me.loops.add(6)
                me.polygons.add(2)
                loop, poly = (
                    me.loops[1].as_pointer() - me.loops[0].as_pointer(),
                    me.polygons[1].as_pointer() - me.polygons[0].as_pointer(),
                )
                if (loop, poly) == (8, 12):
                    set_legacy_triangles(me, [0, 1, 2, 2, 1, 3], 2)
                    corners = [c.vertex_index for c in me.loops]
                    faces = [(f.loop_start, f.loop_total, f.use_smooth) for f in me.polygons]
                    LEGACY_STRUCTS = corners == [0, 1, 2, 2, 1, 3] and faces == [
                        (0, 3, True),
                        (3, 3, True),
                    ]
            finally:
                bpy.data.meshes.remove(me)
    return LEGACY_STRUCTS


def set_legacy_triangles(me, idx, t):
    """Faces 0..t of mesh `me` (just added, with their 3t corners) become smooth triangles
    of corners 3i..3i+2, on the vertices `idx`, written into the MLoop and MPoly arrays.
    The corners' edges are left for Mesh.update to find."""
    import numpy as np

    loops = structs_of(me, me.loops, LOOP_STRUCT, 3 * t)
    loops["v"] = idx
    polys = structs_of(me, me.polygons, POLY_STRUCT, t)
    polys["loopstart"] = np.arange(0, 3 * t, 3, dtype=np.int32)
    polys["totloop"] = 3
    polys["flag"] |= ME_SMOOTH


def set_mesh(me, m, topology, exact):
    """Mesh `me` takes the Rust mesh `m` (a dict of numpy arrays): positions, the normals
    (`exact`: the mesh's own as custom split normals; else Blender's smooth ones), the
    colours where there are, and the triangles when `topology` (a new mesh or the clouds'
    cut, which changes every frame)."""
    import numpy as np

    pos = m["positions"]
    idx = m["indices"]
    n, t = len(pos), len(idx) // 3
    stale = not exact and me.has_custom_normals  # only a new topology drops them
    if topology or stale or len(me.vertices) != n or len(me.polygons) != t:
        me.clear_geometry()
        me.vertices.add(n)
        me.loops.add(3 * t)
        me.polygons.add(t)
        if t and legacy_structs_in_place():
            set_legacy_triangles(me, idx, t)
        else:
            # The uint32 indices as Blender's int32, without a copy (vertex numbers < 2^31).
            write(me, ".corner_vert", "value", me.loops, "vertex_index", idx.view(np.int32))
            set_triangle_offsets(me, t)
            if bpy.app.version < (4, 0, 0):
                me.polygons.foreach_set("loop_total", np.full(t, 3, dtype=np.int32))
            if bpy.app.version < (4, 1, 0):
                me.polygons.foreach_set("use_smooth", np.ones(t, dtype=bool))
            # From 4.1 a face is smooth unless its "sharp_face" is set; new faces have none.
        if bpy.app.version >= (4, 0, 0):
            # The edges too, as the attributes 4.0 keeps them in: Mesh.update would find
            # them itself, the larger share of a new topology's cost (172-189 ms for the
            # clouds at 1024 segments in 4.5; little_planet.edges: 21 ms). Before 4.0 the
            # edges go in through MeshEdge and MeshLoop, element by element (37 ms for the
            # clouds at 256 segments in 3.4), and Mesh.update's own search is quicker
            # (13 ms): it finds them when the mesh has faces and no edges.
            edge_verts, corner_edges = lp.edges(idx)
            me.edges.add(len(edge_verts))
            write(me, ".edge_verts", "value", me.edges, "vertices", edge_verts.ravel())
            write(me, ".corner_edge", "value", me.loops, "edge_index", corner_edges)
        if m["colors"] is not None:
            attr = me.color_attributes.new("Col", "FLOAT_COLOR", "POINT")
            rgba = np.ones((n, 4), dtype=np.float32)
            rgba[:, :3] = m["colors"]
            attr.data.foreach_set("color", rgba.ravel())
        if m["texcoords"] is not None:
            corners = np.take(m["texcoords"], idx, axis=0).ravel()
            if bpy.app.version >= (3, 5, 0):  # a UV map is a float2 corner attribute
                uv = me.attributes.new("UVMap", "FLOAT2", "CORNER")
                uv.data.foreach_set("vector", corners)
            else:
                me.uv_layers.new(name="UVMap").data.foreach_set("uv", corners)
    elif m["colors"] is not None and me.color_attributes:
        rgba = np.ones((n, 4), dtype=np.float32)
        rgba[:, :3] = m["colors"]
        me.color_attributes[0].data.foreach_set("color", rgba.ravel())
    write(me, "position", "vector", me.vertices, "co", pos.ravel())
    if n and exact and FREE_NORMALS:
        set_free_normals(me, m["normals"])
    me.update()
    if hasattr(me, "use_auto_smooth"):  # Blender before 4.1
        me.use_auto_smooth = exact
    if n and exact and not FREE_NORMALS:
        me.normals_split_custom_set_from_vertices(m["normals"])


def shells_of(root):
    return {c["little_planet_shell"]: c for c in root.children if "little_planet_shell" in c}


def rebuild(root, names, scene, params):
    """Rebuilds shells `names` of planet `root` from `params` (`params_of`) at the scene's
    current frame."""
    objs = shells_of(root)
    k, fps = frame_index(scene)
    meshes = {}
    if any(n in ANIMATED for n in names):
        water, clouds = lp.frame(params, k, fps)
        meshes.update(water=water, clouds=clouds)
    rest = [n for n in names if n not in ANIMATED]
    if rest:
        p = dict(params, time=lp.frame_time(params, k, fps))
        meshes.update(lp.build(p, rest))
    exact = root.little_planet.exact_normals
    for name in names:
        if name in objs:
            set_mesh(objs[name].data, meshes[name], name == "clouds", exact)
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
    names = set(ANIMATED)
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
    cfg = json.loads(lp.scene_json(params))
    objs = shells_of(root)
    for shell in cfg["shells"]:
        obj = objs.get(shell["name"])
        if obj is None:
            continue
        old = obj.data.materials[0] if obj.data.materials else None
        mat = blender_scene.material(shell["name"], shell["material"], obj.data, None)
        obj.data.materials.clear()
        obj.data.materials.append(mat)
        if old is not None and old.users == 0:
            bpy.data.materials.remove(old)
        mat.name = shell["name"]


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
    scene = context.scene
    cfg = json.loads(lp.scene_json(None))
    coll = bpy.data.collections.new("Little Planet")
    scene.collection.children.link(coll)
    root = bpy.data.objects.new("little planet", None)
    root.empty_display_size = 100.0
    root.rotation_euler = (math.pi / 2, 0.0, 0.0)  # the planet's Y up to Blender's Z up
    root.little_planet.is_planet = True
    coll.objects.link(root)
    for shell in cfg["shells"]:
        me = bpy.data.meshes.new(shell["name"])
        obj = bpy.data.objects.new(shell["name"], me)
        obj["little_planet_shell"] = shell["name"]
        obj.parent = root
        coll.objects.link(obj)
        if not shell["casts_shadow"]:
            if hasattr(obj, "visible_shadow"):
                obj.visible_shadow = False
            else:
                obj.cycles_visibility.shadow = False
    follow(root, scene)  # nothing built yet: every shell and material
    from mathutils import Vector

    sun = bpy.data.lights.new("light", "SUN")
    sun.energy = cfg["light"]["strength"]
    light = bpy.data.objects.new("light", sun)
    light.parent = root
    light.location = cfg["light"]["position"]
    light.rotation_mode = "QUATERNION"
    light.rotation_quaternion = (-Vector(cfg["light"]["position"])).to_track_quat("-Z", "Y")
    coll.objects.link(light)
    cam_data = bpy.data.cameras.new("camera")
    cam_data.sensor_fit = "VERTICAL"
    cam_data.angle_y = math.radians(cfg["fov_y_deg"])
    cam_data.clip_start = cfg["camera"]["near"]
    cam_data.clip_end = cfg["camera"]["far"]
    cam = bpy.data.objects.new("camera", cam_data)
    cam.parent = root
    cam.location = cfg["camera"]["position"]
    coll.objects.link(cam)
    scene.camera = cam
    blender_scene.setup_render(scene, cfg)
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
