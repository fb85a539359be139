"""The planet as a Blender scene: the one scene builder of little-planet's Blender side.

`planet export --format blend` embeds this file and `blender_mesh.py` and runs them in the
user's Blender (3.4 or later) in the background:

    blender --background --factory-startup --python-exit-code 1 \
        --python blender_scene.py -- PLANET.glb OUT.blend SCENE.json

This file and `blender_mesh.py` are modules of the add-on (`src/blender`), which builds its
live planet with the same functions: `new_planet` (the collection, the shells' objects,
light, camera, render settings), `blender_mesh.set_mesh` (the geometry) and `set_materials`. The export reads the
meshes from the `.glb`'s own buffers (`Glb`), the add-on from `little_planet`; what Blender
then holds is the same.

SCENE.json (written by `src/export/blend.rs`, `scene_json`) holds everything the script
knows of the planet: the render settings, the camera and light; per shell its objects (the
shell, or its frames in an animation), where it sits, whether it casts shadows, whether it
is animated (rebuilt every frame by the add-on; before Blender 4.5 its exact normals are
then a shading attribute, `blender_mesh.NORMAL_ATTRIBUTE`) and its
material (the Phong constants of `src/material.rs` with the roughness and glossy scale Rust
derives from them, the blending, whether colours multiply it); the baked maps' image
names; the parameters. The script names no shell, texture or frame, and derives no
constant: a change on the Rust side reaches it through that file. The scene is the
original's picture:

- Frame: the planet's meshes keep Rust's numbers in the original's Y-up frame; the
  collection's root, an empty `little planet`, turns it to Blender's Z up (as the glTF
  importer turns glTF's (x, y, z) to (x, -z, y)).
- Colour: the original lit in display space, `(ambient + dot(n, l)) * colour` on 8-bit
  display values. Blender lights in linear space and its view transforms (Filmic, AgX,
  Standard) re-encode the result, which brightens every mid-tone. So the view transform is
  Raw (the render is the shader's value as it is) and every colour in the node trees is a
  display value: the vertex colours (linear in glTF) go back through the sRGB curve.
- Light: a sun of strength pi (SCENE.json's light); a white Lambertian surface under it
  renders at dot(n, l), the original's diffuse term. The materials are lit by Blender's
  lights: move or add a light and the planet follows. Only the ambient terms are emission.
- Specular: the original's Phong lobe (r.v)^n becomes a Glossy BSDF of the roughness glTF
  uses for the same shininess, its colour scaled by the material's `glossy_scale` so that
  the highlight's energy matches (`Phong::glossy_scale`).
- Transparency: by the material's `blending`: `additive` adds the lit colour times the
  opacity onto what is behind (the water), `alpha` blends at the opacity (clouds and
  atmosphere); transparent shells show front faces only (a Backfacing switch for Cycles,
  backface culling for Eevee). Only shells marked `casts_shadow` cast shadows, and light
  does not bounce: the original had neither.
- Textures (`--texture`): the baked colour map replaces the vertex colours, the normal
  map feeds the ground's Diffuse BSDF through a tangent-space Normal Map node.
- Animation (`--animate`): the frames are flipbook objects (a shell's `objects`, under an
  empty named for the shell) whose scale steps between 0 and 1 as the `.glb`'s animation
  says, glTF time t at frame 1 + t * fps; the scene's rate is the animation's and it plays
  frames 1 to N, so Play shows the moving water and clouds (and, with `--loop`, cycles
  without a jump).
- Scene: the original's camera is the scene camera, the background is black, the render
  size and samples are SCENE.json's, the parameters are the scene's custom property
  `little_planet`.
"""

import json
import math
import os
import struct
import sys

import bpy
import numpy as np

if __package__:  # inside the add-on
    from . import blender_mesh
else:  # run by --python, beside it
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import blender_mesh


class Tree:
    """A material's node tree, built left to right."""

    def __init__(self, material):
        material.use_nodes = True
        self.nodes = material.node_tree.nodes
        self.links = material.node_tree.links
        self.nodes.clear()
        self.x = 0

    def node(self, kind, **inputs):
        n = self.nodes.new(kind)
        n.location = (self.x, 0)
        self.x += 200
        for name, value in inputs.items():
            self.set(n, name, value)
        return n

    def set(self, n, name, value):
        """Input `name` (or index) of node `n` takes `value`: a node's first output, an
        output socket, or a plain value."""
        if hasattr(value, "outputs"):
            self.links.new(value.outputs[0], n.inputs[name])
        elif hasattr(value, "is_linked"):
            self.links.new(value, n.inputs[name])
        else:
            n.inputs[name].default_value = value

    def add(self, a, b):
        n = self.node("ShaderNodeAddShader")
        self.links.new(a.outputs[0], n.inputs[0])
        self.links.new(b.outputs[0], n.inputs[1])
        return n

    def output(self, shader):
        out = self.node("ShaderNodeOutputMaterial")
        self.links.new(shader.outputs[0], out.inputs["Surface"])


def rgba(c, k=1.0):
    return (c[0] * k, c[1] * k, c[2] * k, 1.0)


def display_colour(t, mesh, textures, srgb):
    """A coloured shell's colour on the display scale: the baked colour map (`--texture`)
    if the file carries one, else the vertex colours. Both are linear in Blender (the map
    is an sRGB image), so both go back through SCENE.json's sRGB curve `srgb`, scale
    v^(1/gamma) - offset (its linear toe, below 0.0031, differs by under 0.0003)."""
    image = bpy.data.images.get(textures["color"]) if textures else None
    if image is not None:
        source = t.node("ShaderNodeTexImage")
        source.image = image
        source.interpolation = "Linear"
    else:
        source = t.node("ShaderNodeVertexColor")
        source.layer_name = mesh.color_attributes[0].name
    gamma = t.node("ShaderNodeGamma", Gamma=1.0 / srgb["gamma"])
    t.links.new(source.outputs["Color"], gamma.inputs["Color"])
    scale = t.node("ShaderNodeVectorMath")
    scale.operation = "MULTIPLY_ADD"
    t.links.new(gamma.outputs[0], scale.inputs[0])
    scale.inputs[1].default_value = (srgb["scale"],) * 3
    scale.inputs[2].default_value = (-srgb["offset"],) * 3
    clamp = t.node("ShaderNodeVectorMath")
    clamp.operation = "MAXIMUM"
    t.links.new(scale.outputs[0], clamp.inputs[0])
    clamp.inputs[1].default_value = (0.0, 0.0, 0.0)
    return clamp


def normal_map(t, mesh, textures):
    """The baked tangent-space normal map (`--texture`) as a Normal Map node over the
    mesh's UVs (Blender's MikkTSpace tangents, as the map was baked against), or None."""
    image = bpy.data.images.get(textures["normal"]) if textures else None
    if image is None or not mesh.uv_layers:
        return None
    image.colorspace_settings.name = "Non-Color"
    source = t.node("ShaderNodeTexImage")
    source.image = image
    source.interpolation = "Linear"
    normal = t.node("ShaderNodeNormalMap")
    normal.space = "TANGENT"
    normal.uv_map = mesh.uv_layers[0].name
    t.links.new(source.outputs["Color"], normal.inputs["Color"])
    return normal


def scaled(t, colour_node, k):
    """`colour_node` times `k`, as a colour socket source."""
    m = t.node("ShaderNodeVectorMath")
    m.operation = "SCALE"
    t.links.new(colour_node.outputs[0], m.inputs[0])
    m.inputs["Scale"].default_value = k
    return m


def shading_normal(t):
    """The shading normal of a shell rebuilt every frame, before Blender 4.5: its exact
    normal, the point attribute `blender_mesh.NORMAL_ATTRIBUTE`, turned to world space,
    where the mesh has it; else (with "Exact normals" off, the attribute is gone and reads
    as a zero vector) Blender's own."""

    def math(kind, operation, a, b=None):
        """Node `kind` doing `operation` on `a` and `b` (output sockets or values)."""
        n = t.node(kind)
        n.operation = operation
        for i, v in enumerate((a, b)):
            if v is not None:
                t.set(n, i, v)
        return n.outputs["Value" if operation == "LENGTH" else 0]

    attr = t.node("ShaderNodeAttribute")
    attr.attribute_name = blender_mesh.NORMAL_ATTRIBUTE
    vector = attr.outputs["Vector"]
    has = math("ShaderNodeMath", "GREATER_THAN", math("ShaderNodeVectorMath", "LENGTH", vector), 0.5)
    # Never a zero vector into the transform, which normalises a normal.
    none = math("ShaderNodeMath", "SUBTRACT", 1.0, has)
    safe = math("ShaderNodeVectorMath", "ADD", vector, math("ShaderNodeVectorMath", "MULTIPLY", none, (0.0, 0.0, 1.0)))
    world = t.node("ShaderNodeVectorTransform")
    world.vector_type, world.convert_from, world.convert_to = "NORMAL", "OBJECT", "WORLD"
    t.links.new(safe, world.inputs["Vector"])
    # Blender's normal + has (exact - Blender's)
    geo = t.node("ShaderNodeNewGeometry").outputs["Normal"]
    step = math("ShaderNodeVectorMath", "SUBTRACT", world.outputs["Vector"], geo)
    scaled_step = math("ShaderNodeVectorMath", "MULTIPLY", step, has)
    return math("ShaderNodeVectorMath", "ADD", geo, scaled_step)


def phong(t, m, k, colour=None, normal=None, shading=None):
    """Ambient (emission) + diffuse + specular of Phong constants `m`, all times `k`;
    `colour` (a node) multiplies the ambient and diffuse terms (the ground's colours),
    `normal` (a node) is the diffuse term's normal (the ground's normal map), `shading`
    (an output socket, `shading_normal`'s) both terms'."""
    if colour is not None:
        amb = t.node("ShaderNodeEmission", Color=scaled(t, colour, m["ambient"][0] * k))
        dif = t.node("ShaderNodeBsdfDiffuse", Color=scaled(t, colour, k))
    else:
        amb = t.node("ShaderNodeEmission", Color=rgba(m["ambient"], k))
        dif = t.node("ShaderNodeBsdfDiffuse", Color=rgba(m["diffuse"], k))
    if normal is not None:
        t.links.new(normal.outputs["Normal"], dif.inputs["Normal"])
    if shading is not None:
        t.links.new(shading, dif.inputs["Normal"])
    shader = t.add(amb, dif)
    if m["shininess"] is not None:
        spec = t.node(
            "ShaderNodeBsdfGlossy",
            Color=rgba(m["specular"], k * m["glossy_scale"]),
            Roughness=m["roughness"],
        )
        spec.distribution = "GGX"
        if shading is not None:
            t.links.new(shading, spec.inputs["Normal"])
        shader = t.add(shader, spec)
    return shader


def night_lights(t, night, mesh):
    """The night lights (SCENE.json's `night`): their baked emission map over the mesh's
    UVs at their strength, gated by the sun, smoothstep(0.1, -0.1, N . sun) with the normal
    in the planet's frame (the ground's object space), so Cycles shows them on the night side
    only. None without them, or without their image or the mesh's UVs."""
    image = bpy.data.images.get(night["image"]) if night else None
    if image is None or not mesh.uv_layers:
        return None
    source = t.node("ShaderNodeTexImage")
    source.image = image
    source.interpolation = "Linear"
    normal = t.node("ShaderNodeVectorTransform")
    normal.vector_type, normal.convert_from, normal.convert_to = "NORMAL", "WORLD", "OBJECT"
    t.links.new(t.node("ShaderNodeNewGeometry").outputs["Normal"], normal.inputs["Vector"])
    dot = t.node("ShaderNodeVectorMath")
    dot.operation = "DOT_PRODUCT"
    t.links.new(normal.outputs["Vector"], dot.inputs[0])
    dot.inputs[1].default_value = night["sun"]
    gate = t.node("ShaderNodeMapRange")
    gate.interpolation_type = "SMOOTHSTEP"
    t.links.new(dot.outputs["Value"], gate.inputs["Value"])
    gate.inputs["From Min"].default_value = 0.1
    gate.inputs["From Max"].default_value = -0.1
    strength = t.node("ShaderNodeMath")
    strength.operation = "MULTIPLY"
    t.links.new(gate.outputs["Result"], strength.inputs[0])
    strength.inputs[1].default_value = night["strength"]
    glow = t.node("ShaderNodeEmission")
    t.links.new(source.outputs["Color"], glow.inputs["Color"])
    t.links.new(strength.outputs["Value"], glow.inputs["Strength"])
    return glow


def front_only(t, shader):
    """`shader` on front faces, nothing on back faces (the original culled them)."""
    geo = t.node("ShaderNodeNewGeometry")
    clear = t.node("ShaderNodeBsdfTransparent")
    mix = t.node("ShaderNodeMixShader")
    t.links.new(geo.outputs["Backfacing"], mix.inputs[0])
    t.links.new(shader.outputs[0], mix.inputs[1])
    t.links.new(clear.outputs[0], mix.inputs[2])
    return mix


def material(name, m, mesh, textures, srgb, animated=False):
    """Shell `name`'s material from its entry `m` of SCENE.json (`srgb`: its sRGB curve);
    an `animated` shell's takes its shading normal from `shading_normal` before Blender
    4.5."""
    mat = bpy.data.materials.new(name)
    t = Tree(mat)
    shading = shading_normal(t) if animated and not blender_mesh.FREE_NORMALS else None
    if m["unlit"]:
        shader = t.node("ShaderNodeEmission", Color=rgba(m["diffuse"]))
    elif m["colored"]:
        colour = display_colour(t, mesh, textures, srgb)
        shader = phong(t, m, 1.0, colour, normal_map(t, mesh, textures))
        glow = night_lights(t, m.get("night"), mesh)
        if glow is not None:
            shader = t.add(shader, glow)
    elif m.get("texture") and bpy.data.images.get(m["texture"]) is not None:
        # The rings: their image's colour, lit on either face, at its alpha.
        source = t.node("ShaderNodeTexImage")
        source.image = bpy.data.images.get(m["texture"])
        source.interpolation = "Linear"
        source.extension = "EXTEND"
        lit = phong(t, m, 1.0, colour=source)
        clear = t.node("ShaderNodeBsdfTransparent")
        shader = t.node("ShaderNodeMixShader")
        t.links.new(source.outputs["Alpha"], shader.inputs[0])
        t.links.new(clear.outputs[0], shader.inputs[1])
        t.links.new(lit.outputs[0], shader.inputs[2])
    elif m["blending"] == "additive":
        # What is behind, plus the lit shell times its opacity.
        shader = t.add(t.node("ShaderNodeBsdfTransparent"), phong(t, m, m["opacity"], shading=shading))
    else:
        lit = phong(t, m, 1.0, shading=shading)
        clear = t.node("ShaderNodeBsdfTransparent")
        shader = t.node("ShaderNodeMixShader", Fac=m["opacity"])
        t.links.new(clear.outputs[0], shader.inputs[1])
        t.links.new(lit.outputs[0], shader.inputs[2])
    if m.get("double_sided"):
        # Seen from both faces, and shadowing through its alpha (Cycles does so itself).
        mat.blend_method = "BLEND"
        if hasattr(mat, "shadow_method"):
            mat.shadow_method = "HASHED"
    elif m["blending"] != "opaque":
        shader = front_only(t, shader)
        mat.blend_method = "BLEND"
        mat.use_backface_culling = True
        mat.show_transparent_back = False
        if hasattr(mat, "shadow_method"):
            mat.shadow_method = "NONE"
    t.output(shader)
    return mat


def fcurves_of(obj):
    """The F-curves animating `obj`: Blender 4.4's slotted actions keep them per slot
    (`action.fcurves` is the older API, and reaches other slots' curves there)."""
    ad = obj.animation_data
    if ad is None or ad.action is None:
        return []
    action = ad.action
    slot = getattr(ad, "action_slot", None)
    if slot is not None and len(getattr(action, "layers", [])) > 0:
        curves = []
        for layer in action.layers:
            for strip in layer.strips:
                bag = strip.channelbag(slot)
                if bag is not None:
                    curves.extend(bag.fcurves)
        return curves
    return list(action.fcurves)


def setup_render(scene, cfg):
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = cfg["samples"]
    scene.cycles.use_denoising = False
    # Direct light only, as the original; transparency needs its own bounces.
    scene.cycles.max_bounces = 64
    for kind in ("diffuse", "glossy", "transmission", "volume"):
        setattr(scene.cycles, kind + "_bounces", 0)
    scene.cycles.transparent_max_bounces = 64
    scene.render.resolution_x, scene.render.resolution_y = cfg["size"]
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = False
    scene.view_settings.view_transform = "Raw"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    scene.display_settings.display_device = "sRGB"
    world = bpy.data.worlds.new("space")
    world.use_nodes = False
    world.color = (0.0, 0.0, 0.0)
    scene.world = world


def new_planet(scene, cfg):
    """A collection "Little Planet" in `scene`: the root empty `little planet` (the planet's
    Y up turned to Blender's Z up), under it the shells of SCENE.json `cfg` (each of a
    shell's `objects` an empty mesh object, a flipbook's frames under an empty named for
    the shell), the light and the original's camera, which becomes the scene camera; the
    render settings. Returns the root and, per shell, its mesh objects."""
    coll = bpy.data.collections.new("Little Planet")
    scene.collection.children.link(coll)

    def add(name, data, parent, location=None):
        obj = bpy.data.objects.new(name, data)
        obj.parent = parent
        if location is not None:
            obj.location = location
        coll.objects.link(obj)
        return obj

    root = add("little planet", None, None)
    root.empty_display_size = 100.0
    root.rotation_euler = (math.pi / 2, 0.0, 0.0)
    shells = {}
    for shell in cfg["shells"]:
        names = shell["objects"]
        flipbook = names != [shell["name"]]
        top = add(shell["name"], None, root, shell["location"]) if flipbook else root
        objs = []
        for name in names:
            obj = add(name, bpy.data.meshes.new(name), top, None if flipbook else shell["location"])
            if not shell["casts_shadow"]:
                if hasattr(obj, "visible_shadow"):
                    obj.visible_shadow = False
                else:
                    obj.cycles_visibility.shadow = False
            objs.append(obj)
        shells[shell["name"]] = objs
    sun = bpy.data.lights.new("light", "SUN")
    sun.energy = cfg["light"]["strength"]
    light = add("light", sun, root)
    light["little_planet_light"] = True
    place_light(root, cfg)
    cam_data = bpy.data.cameras.new("camera")
    cam_data.sensor_fit = "VERTICAL"
    cam_data.angle_y = math.radians(cfg["fov_y_deg"])
    cam_data.clip_start = cfg["camera"]["near"]
    cam_data.clip_end = cfg["camera"]["far"]
    scene.camera = add("camera", cam_data, root, cfg["camera"]["position"])
    setup_render(scene, cfg)
    return root, shells


def place_light(root, cfg):
    """The planet's light (a child of `root`) at SCENE.json's position, shining at the
    planet's centre."""
    from mathutils import Vector

    for light in root.children:
        if light.get("little_planet_light"):
            light.location = cfg["light"]["position"]
            light.rotation_mode = "QUATERNION"
            light.rotation_quaternion = (-Vector(cfg["light"]["position"])).to_track_quat("-Z", "Y")


def set_materials(shells, cfg, textures):
    """Each shell's material from SCENE.json `cfg`, one per shell, shared by its frames,
    named for the shell; `shells` maps a shell to its mesh objects (`new_planet`). The
    materials they had are removed when nothing else uses them."""
    for shell in cfg["shells"]:
        objs = shells.get(shell["name"])
        if not objs:
            continue
        old = {m for o in objs for m in o.data.materials if m is not None}
        mat = material(shell["name"], shell["material"], objs[0].data, textures, cfg["srgb"], shell["animated"])
        for obj in objs:
            obj.data.materials.clear()
            obj.data.materials.append(mat)
        for m in old:
            if m.users == 0:
                bpy.data.materials.remove(m)
        mat.name = shell["name"]


class Glb:
    """The arrays of a binary glTF (`.glb`) as little-planet writes it: float positions,
    normals, colours and texture coordinates, integer indices, tightly packed."""

    COMPONENTS = {5121: np.uint8, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
    WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}

    def __init__(self, path):
        data = bytearray(os.path.getsize(path))  # read in place: an animation's file is large
        with open(path, "rb") as f:
            f.readinto(data)
        magic, version, _ = struct.unpack_from("<4sII", data, 0)
        if magic != b"glTF" or version != 2:
            raise ValueError(f"{path} is not a binary glTF 2.0 file")
        n, _ = struct.unpack_from("<I4s", data, 12)
        self.json = json.loads(bytes(data[20 : 20 + n]))
        m, _ = struct.unpack_from("<I4s", data, 20 + n)
        self.bin = memoryview(data)[28 + n : 28 + n + m]
        self.nodes = {node.get("name"): node for node in self.json["nodes"]}

    def view(self, i):
        v = self.json["bufferViews"][i]
        start = v.get("byteOffset", 0)
        return self.bin[start : start + v["byteLength"]]

    def accessor(self, i):
        a = self.json["accessors"][i]
        width = self.WIDTH[a["type"]]
        if "byteStride" in self.json["bufferViews"][a["bufferView"]]:
            raise ValueError("interleaved glTF buffers are not little-planet's")
        out = np.frombuffer(
            self.view(a["bufferView"]),
            self.COMPONENTS[a["componentType"]],
            a["count"] * width,
            a.get("byteOffset", 0),
        )
        return out.reshape(a["count"], width) if width > 1 else out

    def shell(self, node):
        """Node `node`'s mesh as `blender_mesh.set_mesh` takes it."""
        prim = self.json["meshes"][self.nodes[node]["mesh"]]["primitives"][0]
        attrs = prim["attributes"]
        get = lambda key: self.accessor(attrs[key]) if key in attrs else None
        uv = get("TEXCOORD_0")
        if uv is not None:  # glTF's v runs down the image, Blender's up
            uv = np.column_stack([uv[:, 0], 1.0 - uv[:, 1]]).astype(np.float32)
        return {
            "positions": get("POSITION"),
            "normals": get("NORMAL"),
            "colors": get("COLOR_0"),
            "texcoords": uv,
            "indices": self.accessor(prim["indices"]).astype(np.uint32),
        }

    def images(self, folder):
        """The file's images as packed Blender images of their names."""
        for image in self.json.get("images", []):
            path = os.path.join(folder, image["name"] + ".png")
            with open(path, "wb") as f:
                f.write(self.view(image["bufferView"]))
            img = bpy.data.images.load(path)
            img.name = image["name"]
            img.pack()

    def scale_keys(self, fps):
        """The animation's scale keys, glTF time t at frame 1 + t * fps (Blender's
        timelines start at 1, and the frames are named from 1), as constant keyframes."""
        names = [node.get("name") for node in self.json["nodes"]]
        for anim in self.json.get("animations", []):
            for ch in anim["channels"]:
                if ch["target"]["path"] != "scale":
                    continue
                sampler = anim["samplers"][ch["sampler"]]
                obj = bpy.data.objects[names[ch["target"]["node"]]]
                times = self.accessor(sampler["input"])
                values = self.accessor(sampler["output"])
                for t, v in zip(times, values):
                    obj.scale = [float(c) for c in v]
                    obj.keyframe_insert("scale", frame=1 + round(float(t) * fps))
                for curve in fcurves_of(obj):
                    for key in curve.keyframe_points:
                        key.interpolation = "CONSTANT"


def main():
    glb_path, blend, cfg_path = sys.argv[sys.argv.index("--") + 1 :][:3]
    with open(cfg_path, encoding="utf-8") as f:
        cfg = json.load(f)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    glb = Glb(glb_path)
    _, shells = new_planet(scene, cfg)
    for shell in cfg["shells"]:
        for name, obj in zip(shell["objects"], shells[shell["name"]]):
            blender_mesh.set_mesh(obj.data, glb.shell(name), True, True, animated=shell["animated"])
    glb.images(os.path.dirname(os.path.abspath(glb_path)))
    set_materials(shells, cfg, cfg["textures"])
    animation = cfg.get("animation")
    if animation:
        scene.render.fps = animation["fps"]
        scene.render.fps_base = 1.0
        glb.scale_keys(animation["fps"])
        scene.frame_start = animation["frame_start"]
        scene.frame_end = animation["frame_end"]
        scene.frame_set(scene.frame_start)
    scene["little_planet"] = cfg["params"]
    bpy.ops.wm.save_as_mainfile(filepath=blend, compress=True)


# Run by `planet export --format blend`; imported by the add-on (src/blender).
if __name__ == "__main__":
    main()
