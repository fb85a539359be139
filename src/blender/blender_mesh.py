"""Writes a planet's shell into a Blender mesh, as fast as each Blender version allows: the
one mesh writer of little-planet's Blender side, used by the add-on (`src/blender`, per
frame, from `little_planet`'s arrays) and by `planet export --format blend`
(`blender_scene.py`, once, from the `.glb`'s buffers).

A shell arrives as a dict of numpy arrays (`positions` (N, 3), `normals` (N, 3), `colors`
(N, 3, linear) or None, `texcoords` (N, 2, Blender's v up) or None, `indices` (3T,) uint32)
and becomes T smooth triangles. Where a Blender keeps an array in one block (generic
attributes, face offsets, 3.x's MLoop / MPoly / MEdge structs), it is written in one copy: the
per-element RNA paths (`foreach_set` on MeshLoop, MeshPolygon) cost more than the rest of a
frame. Each in-place path is checked once on a probe mesh before it is used. The figures
behind each choice: PERFORMANCE.md, "Live in Blender, 2026-12-17" and "2026-12-18".
"""

import ctypes

import bpy
import numpy as np

# Blender 4.5 and later keep a mesh's custom normals as its attribute "custom_normal", and
# take a float3 one on the points as the normals themselves: exact, and one copy, where
# normals_split_custom_set_from_vertices encodes them per corner.
FREE_NORMALS = bpy.app.version >= (4, 5, 0)


# Before 4.5 a mesh's exact normals are custom split normals, which Blender 3.4 encodes per
# corner and decodes again whenever it evaluates the mesh: most of a frame, in every frame
# of a shell rebuilt every frame. Such a shell (`animated`: the water, the clouds) carries
# them instead as this float3 point attribute, one copy, which its material takes as the
# shading normal (`blender_scene.shading_normal`); the mesh keeps Blender's own smooth
# normals.
NORMAL_ATTRIBUTE = "little_planet_normal"


def set_point_vectors(me, name, values):
    """The float3 point attribute `name` of `me` (made, or remade where it is of another
    type or domain) takes the (N, 3) `values`, in one copy."""
    attr = me.attributes.get(name)
    if attr is not None and (attr.data_type, attr.domain) != ("FLOAT_VECTOR", "POINT"):
        me.attributes.remove(attr)
        attr = None
    if attr is None:
        attr = me.attributes.new(name, "FLOAT_VECTOR", "POINT")
    attr.data.foreach_set("vector", values.ravel())


def write(me, attribute, field, collection, prop, values):
    """Writes `values` into the mesh's generic `attribute` where Blender has it (one copy;
    "position" from 3.5, ".corner_vert" from 4.0), else through `collection`'s `prop`, which
    goes element by element, dozens of times slower."""
    attr = me.attributes.get(attribute)
    if attr is not None:
        attr.data.foreach_set(field, values)
    else:
        collection.foreach_set(prop, values)


FACE_OFFSETS = None  # whether set_triangle_offsets may write the offsets in place


def face_offsets_in_place():
    """Whether this Blender keeps a mesh's faces as one int array of offsets (4.0 and
    later), the one `polygons[0].as_pointer()` points at, so that the triangles' offsets
    can be written in one copy, where `polygons.foreach_set("loop_start")` goes face by face
    in 4.x, about 20 times slower. Checked once, on a probe mesh whose faces must then read back as written."""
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
# Only 3.4 is tested; this range is a fence, and the probes are the check.
LEGACY_MESH = (3, 0, 0) <= bpy.app.version < (3, 6, 0)
# From 4.0 a mesh's edges are the attributes ".edge_verts" and ".corner_edge".
ATTRIBUTE_EDGES = bpy.app.version >= (4, 0, 0)
LOOP_STRUCT = [("v", "<u4"), ("e", "<u4")]
POLY_STRUCT = [
    ("loopstart", "<i4"),
    ("totloop", "<i4"),
    ("mat_nr", "<i2"),
    ("flag", "u1"),
    ("pad", "u1"),
]
ME_SMOOTH = 1
# ... and its edges as MEdge {uint v1, v2; char crease, bweight; short flag}, the flag set by
# `edges.add` (ME_EDGEDRAW | ME_EDGERENDER | SELECT).
EDGE_STRUCT = [("v1", "<u4"), ("v2", "<u4"), ("crease", "u1"), ("bweight", "u1"), ("flag", "<i2")]


def structs_of(me, collection, fields, count):
    """The first `count` elements of `collection` of mesh `me` (its loops or polygons) as a
    numpy array of `fields` over Blender's own memory."""
    dtype = np.dtype(fields)
    raw = (ctypes.c_uint8 * (dtype.itemsize * count)).from_address(collection[0].as_pointer())
    return np.ctypeslib.as_array(raw).view(dtype)


def legacy_structs_in_place():
    """Whether this Blender (3.0 to 3.5) keeps corners and faces as the arrays of MLoop and
    MPoly above, so that the triangles go in with one copy each, not element by element
    through MeshLoop and MeshPolygon, which took most of 3.4's frame. Checked once, on a probe mesh whose corners and faces must read back as written."""
    global LEGACY_STRUCTS
    if LEGACY_STRUCTS is None:
        LEGACY_STRUCTS = False
        if LEGACY_MESH:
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


LEGACY_EDGES = None  # whether set_legacy_edges may write the edges in place


def legacy_edges_in_place():
    """Whether this Blender (3.0 to 3.5, with the structs above) keeps edges as the array of
    MEdge, so that a new topology's edges, found by `little_planet.edges` on another thread,
    go in with one copy: 3.4's own search in Mesh.update, which it replaces, took most of
    the clouds' update. Checked once, on a probe mesh whose
    edges and corners must read back as written and pass `Mesh.validate`."""
    global LEGACY_EDGES
    if LEGACY_EDGES is None:
        LEGACY_EDGES = False
        if legacy_structs_in_place():
            me = bpy.data.meshes.new(".little_planet_probe")
            try:
                me.vertices.add(4)
                me.vertices.foreach_set("co", [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0])
                me.loops.add(6)
                me.polygons.add(2)
                me.edges.add(5)
                if me.edges[1].as_pointer() - me.edges[0].as_pointer() == 12:
                    set_legacy_triangles(me, [0, 1, 2, 2, 1, 3], 2)
                    verts = np.array([[0, 1], [1, 2], [0, 2], [1, 3], [2, 3]], dtype=np.int32)
                    corner_edges = np.array([0, 1, 2, 1, 3, 4], dtype=np.int32)
                    set_legacy_edges(me, verts, corner_edges)
                    me.update()
                    edges = [tuple(e.vertices) for e in me.edges]
                    corners = [c.edge_index for c in me.loops]
                    LEGACY_EDGES = (
                        edges == [tuple(v) for v in verts.tolist()]
                        and corners == corner_edges.tolist()
                        and not me.validate(verbose=False)
                    )
            finally:
                bpy.data.meshes.remove(me)
    return LEGACY_EDGES


def set_legacy_edges(me, edge_verts, corner_edges):
    """Edges 0..E of mesh `me` (just added) take the (E, 2) vertex pairs `edge_verts`, and
    its corners their edges `corner_edges`, written into the MEdge and MLoop arrays."""
    if len(edge_verts):
        edges = structs_of(me, me.edges, EDGE_STRUCT, len(edge_verts))
        edges["v1"] = edge_verts[:, 0]
        edges["v2"] = edge_verts[:, 1]
        structs_of(me, me.loops, LOOP_STRUCT, len(corner_edges))["e"] = corner_edges


def set_legacy_triangles(me, idx, t):
    """Faces 0..t of mesh `me` (just added, with their 3t corners) become smooth triangles
    of corners 3i..3i+2, on the vertices `idx`, written into the MLoop and MPoly arrays.
    The corners' edges are left for Mesh.update to find."""
    loops = structs_of(me, me.loops, LOOP_STRUCT, 3 * t)
    loops["v"] = idx
    polys = structs_of(me, me.polygons, POLY_STRUCT, t)
    polys["loopstart"] = np.arange(0, 3 * t, 3, dtype=np.int32)
    polys["totloop"] = 3
    polys["flag"] |= ME_SMOOTH


def topology_of(m, edges=None):
    """What a new topology of shell `m` needs beside its arrays, from them alone: its edges
    (`edges(indices)`, for the Blenders that take them: see `set_mesh`) and its corners' texture
    coordinates. It touches no Blender data, and numpy and `little_planet` release the GIL,
    so it may run on another thread while Blender takes the other shells."""
    out = {"edges": None, "corner_texcoords": None}
    if edges is not None and (ATTRIBUTE_EDGES or LEGACY_MESH):
        out["edges"] = edges(m["indices"])
    if m["texcoords"] is not None:
        out["corner_texcoords"] = corner_pairs(m["texcoords"], m["indices"])
    return out


def corner_pairs(values, indices):
    """`values[indices]` flattened, for (N, 2) float `values`: a corner's texture coordinates
    from its vertex's. Gathered as one 8-byte element a pair, which takes half the time of
    `np.take(values, indices, axis=0)`."""
    pairs = np.ascontiguousarray(values, dtype=np.float32).view(np.uint64).ravel()
    return pairs[indices].view(np.float32)


def set_mesh(me, m, topology, exact, edges=None, prepared=None, animated=False):
    """Mesh `me` takes the shell `m` (the dict of numpy arrays above): positions, the
    normals (`exact`: the shell's own as custom normals, or before Blender 4.5 for an
    `animated` shell, rebuilt every frame, as the attribute NORMAL_ATTRIBUTE; else
    Blender's smooth ones), the colours where there are, and the triangles when `topology`
    (a new mesh or the clouds' cut, which changes every frame). `edges(indices)` -> (edge
    vertices (E, 2), each corner's edge (3T,)) is `little_planet.edges` in the add-on; without it, or in a
    Blender before 4.0 that cannot take them in place (`legacy_edges_in_place`),
    Mesh.update finds the edges itself. `prepared()`, if given, returns
    `topology_of(m, edges)` (computed on another thread, say); it is called last, after
    everything that does not need it is written."""
    pos = m["positions"]
    idx = m["indices"]
    n, t = len(pos), len(idx) // 3
    custom = exact and (FREE_NORMALS or not animated)  # the normals as custom normals
    stale = not custom and me.has_custom_normals  # only a new topology drops them
    new = topology or stale or len(me.vertices) != n or len(me.polygons) != t
    if new:
        set_triangles(me, idx, n, t)
    if m["colors"] is not None and (new or me.color_attributes):
        set_colors(me, m["colors"], new)
    write(me, "position", "vector", me.vertices, "co", pos.ravel())
    set_normal_attributes(me, m["normals"], custom, exact)
    if new:
        set_edges_and_uvs(me, prepared() if prepared is not None else topology_of(m, edges))
    me.update()
    if hasattr(me, "use_auto_smooth"):  # Blender before 4.1
        me.use_auto_smooth = custom
    if n and custom and not FREE_NORMALS:
        me.normals_split_custom_set_from_vertices(m["normals"])


def set_triangles(me, idx, n, t):
    """A new topology: `n` vertices and the `t` smooth triangles `idx`, nothing else yet."""
    me.clear_geometry()
    me.vertices.add(n)
    me.loops.add(3 * t)
    me.polygons.add(t)
    if t and legacy_structs_in_place():
        set_legacy_triangles(me, idx, t)
        return
    # The uint32 indices as Blender's int32, without a copy (vertex numbers < 2^31).
    write(me, ".corner_vert", "value", me.loops, "vertex_index", idx.view(np.int32))
    set_triangle_offsets(me, t)
    if bpy.app.version < (4, 0, 0):
        me.polygons.foreach_set("loop_total", np.full(t, 3, dtype=np.int32))
    if bpy.app.version < (4, 1, 0):
        me.polygons.foreach_set("use_smooth", np.ones(t, dtype=bool))
    # From 4.1 a face is smooth unless its "sharp_face" is set; new faces have none.


def set_colors(me, colors, new):
    """The (N, 3) linear `colors` as the mesh's point colour attribute (made when `new`)."""
    if new:
        me.color_attributes.new("Col", "FLOAT_COLOR", "POINT")
    rgba = np.ones((len(colors), 4), dtype=np.float32)
    rgba[:, :3] = colors
    me.color_attributes[0].data.foreach_set("color", rgba.ravel())


def set_normal_attributes(me, normals, custom, exact):
    """The exact `normals` where an attribute holds them: 4.5's custom normals (`custom`),
    or NORMAL_ATTRIBUTE (`exact` but not `custom`), which goes when not wanted."""
    if len(normals) and custom and FREE_NORMALS:
        set_point_vectors(me, "custom_normal", normals)
    if len(normals) and exact and not custom:
        set_point_vectors(me, NORMAL_ATTRIBUTE, normals)
    elif NORMAL_ATTRIBUTE in me.attributes:  # not exact, or a 3.4 file in a later Blender
        me.attributes.remove(me.attributes[NORMAL_ATTRIBUTE])


def set_edges_and_uvs(me, prep):
    """A new topology's edges and corner texture coordinates (`topology_of`'s `prep`)."""
    if prep["edges"] is not None and (ATTRIBUTE_EDGES or legacy_edges_in_place()):
        # The edges too: Mesh.update would find them itself, the larger share of a new
        # topology's cost, where little_planet.edges takes a tenth of it. From 4.0 they go
        # in as the attributes 4.0 keeps them in, in 3.x as its MEdge structs. Through
        # MeshEdge and MeshLoop, element by element, they would cost more than
        # Mesh.update's own search, which finds them when the mesh has faces and no edges.
        edge_verts, corner_edges = prep["edges"]
        me.edges.add(len(edge_verts))
        if ATTRIBUTE_EDGES:
            write(me, ".edge_verts", "value", me.edges, "vertices", edge_verts.ravel())
            write(me, ".corner_edge", "value", me.loops, "edge_index", corner_edges)
        else:
            set_legacy_edges(me, edge_verts, corner_edges)
    corners = prep["corner_texcoords"]
    if corners is not None:
        if bpy.app.version >= (3, 5, 0):  # a UV map is a float2 corner attribute
            uv = me.attributes.new("UVMap", "FLOAT2", "CORNER")
            uv.data.foreach_set("vector", corners)
        else:
            me.uv_layers.new(name="UVMap").data.foreach_set("uv", corners)

