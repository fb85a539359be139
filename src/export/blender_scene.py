"""Builds a ready Blender scene (`planet.blend`) from little-planet's `planet.glb`.

`planet export --format blend` embeds this file and runs it in the user's Blender (3.4 or
later) in the background:

    blender --background --factory-startup --python-exit-code 1 \
        --python blender_scene.py -- PLANET.glb OUT.blend SCENE.json

SCENE.json (written by `src/export/blend.rs`, `scene_json`) holds everything the script
knows of the planet: the render settings; per shell its objects, whether it casts shadows
and its material (the Phong constants of `src/material.rs` with the roughness and glossy
scale Rust derives from them, the blending, whether colours multiply it); the baked maps'
image names; the parameters. The script names no shell, texture or frame, and derives no
constant: a change on the Rust side reaches it through that file. It imports the glTF as
File > Import would, then turns it into the original's picture:

- Colour: the original lit in display space, `(ambient + dot(n, l)) * colour` on 8-bit
  display values. Blender lights in linear space and its view transforms (Filmic, AgX,
  Standard) re-encode the result, which brightens every mid-tone. So the view transform is
  Raw (the render is the shader's value as it is) and every colour in the node trees is a
  display value: the vertex colours (linear in glTF) go back through the sRGB curve.
- Light: the glTF's sun arrives at strength pi (the file says pi * 683 lux, and Blender
  divides by 683); a white Lambertian surface under a sun of strength pi renders at
  dot(n, l), the original's diffuse term. The materials are lit by Blender's lights: move
  or add a light and the planet follows. Only the ambient terms are emission.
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
- Animation (`--animate`): the frames are flipbook objects (a shell's `objects`) whose
  scale steps between 0 and 1; the scene's rate is the animation's and it plays frames 1
  to N, so Play shows the moving water and clouds (and, with `--loop`, cycles without a
  jump).
- Scene: the imported camera is the scene camera, the background is black, the render size
  and samples are SCENE.json's, the parameters are the scene's custom property
  `little_planet`.
"""

import json
import math
import sys

import bpy

def import_gltf(path):
    # Blender 3.4's importer uses numpy.bool, gone from numpy 1.24 to 1.26
    # (KhronosGroup/glTF-Blender-IO#1844, fixed in Blender 3.5).
    import numpy

    if "bool" not in numpy.__dict__:
        numpy.bool = bool
    bpy.ops.import_scene.gltf(filepath=path)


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
        if hasattr(value, "outputs"):
            self.links.new(value.outputs[0], n.inputs[name])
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


def display_colour(t, mesh, textures):
    """A coloured shell's colour on the display scale: the baked colour map (`--texture`)
    if the file carries one, else the vertex colours. Both are linear in Blender (the map
    is an sRGB image), so both go back through the sRGB curve, 1.055 v^(1/2.4) - 0.055 (its
    linear toe, below 0.0031, differs by under 0.0003)."""
    image = bpy.data.images.get(textures["color"]) if textures else None
    if image is not None:
        source = t.node("ShaderNodeTexImage")
        source.image = image
        source.interpolation = "Linear"
    else:
        source = t.node("ShaderNodeVertexColor")
        source.layer_name = mesh.color_attributes[0].name
    gamma = t.node("ShaderNodeGamma", Gamma=1.0 / 2.4)
    t.links.new(source.outputs["Color"], gamma.inputs["Color"])
    scale = t.node("ShaderNodeVectorMath")
    scale.operation = "MULTIPLY_ADD"
    t.links.new(gamma.outputs[0], scale.inputs[0])
    scale.inputs[1].default_value = (1.055, 1.055, 1.055)
    scale.inputs[2].default_value = (-0.055, -0.055, -0.055)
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


def phong(t, m, k, colour=None, normal=None):
    """Ambient (emission) + diffuse + specular of Phong constants `m`, all times `k`;
    `colour` (a node) multiplies the ambient and diffuse terms (the ground's colours),
    `normal` (a node) is the shading normal."""
    if colour is not None:
        amb = t.node("ShaderNodeEmission", Color=scaled(t, colour, m["ambient"][0] * k))
        dif = t.node("ShaderNodeBsdfDiffuse", Color=scaled(t, colour, k))
    else:
        amb = t.node("ShaderNodeEmission", Color=rgba(m["ambient"], k))
        dif = t.node("ShaderNodeBsdfDiffuse", Color=rgba(m["diffuse"], k))
    if normal is not None:
        t.links.new(normal.outputs["Normal"], dif.inputs["Normal"])
    shader = t.add(amb, dif)
    if m["shininess"] is not None:
        spec = t.node(
            "ShaderNodeBsdfGlossy",
            Color=rgba(m["specular"], k * m["glossy_scale"]),
            Roughness=m["roughness"],
        )
        spec.distribution = "GGX"
        shader = t.add(shader, spec)
    return shader


def front_only(t, shader):
    """`shader` on front faces, nothing on back faces (the original culled them)."""
    geo = t.node("ShaderNodeNewGeometry")
    clear = t.node("ShaderNodeBsdfTransparent")
    mix = t.node("ShaderNodeMixShader")
    t.links.new(geo.outputs["Backfacing"], mix.inputs[0])
    t.links.new(shader.outputs[0], mix.inputs[1])
    t.links.new(clear.outputs[0], mix.inputs[2])
    return mix


def material(name, m, mesh, textures):
    """Shell `name`'s material from its entry `m` of SCENE.json."""
    mat = bpy.data.materials.new(name)
    t = Tree(mat)
    if m["unlit"]:
        shader = t.node("ShaderNodeEmission", Color=rgba(m["diffuse"]))
    elif m["colored"]:
        colour = display_colour(t, mesh, textures)
        shader = phong(t, m, 1.0, colour, normal_map(t, mesh, textures))
    elif m["blending"] == "additive":
        # What is behind, plus the lit shell times its opacity.
        shader = t.add(t.node("ShaderNodeBsdfTransparent"), phong(t, m, m["opacity"]))
    else:
        lit = phong(t, m, 1.0)
        clear = t.node("ShaderNodeBsdfTransparent")
        shader = t.node("ShaderNodeMixShader", Fac=m["opacity"])
        t.links.new(clear.outputs[0], shader.inputs[1])
        t.links.new(lit.outputs[0], shader.inputs[2])
    if m["blending"] != "opaque":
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


def start_at_frame_one(frame_end):
    """The importer puts glTF time 0 at frame 0; Blender's timelines start at 1, and the
    frames are named from 1 (water_0001 is the first). Every key moves one frame later,
    once, and the scene plays frames 1 to `frame_end` (with a loop, the frame after the
    last is the first again)."""
    done = set()
    for obj in bpy.context.scene.objects:
        for curve in fcurves_of(obj):
            if curve.as_pointer() in done:
                continue
            done.add(curve.as_pointer())
            for key in curve.keyframe_points:
                key.co.x += 1.0
                key.handle_left.x += 1.0
                key.handle_right.x += 1.0
    scene = bpy.context.scene
    scene.frame_start = 1
    scene.frame_end = frame_end
    scene.frame_set(1)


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


def main():
    glb, blend, cfg_path = sys.argv[sys.argv.index("--") + 1 :][:3]
    with open(cfg_path, encoding="utf-8") as f:
        cfg = json.load(f)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    animation = cfg.get("animation")
    if animation:
        # The importer reads glTF seconds at the scene's rate.
        scene.render.fps = animation["fps"]
        scene.render.fps_base = 1.0
    import_gltf(glb)
    if animation:
        start_at_frame_one(animation["frame_end"])
    for obj in scene.objects:
        if obj.type == "CAMERA":
            scene.camera = obj
            obj.data.sensor_fit = "VERTICAL"
            obj.data.angle_y = math.radians(cfg["fov_y_deg"])
        elif obj.type == "LIGHT":
            obj.data.energy = math.pi
    made = []  # one material per shell, shared by its frames
    for shell in cfg["shells"]:
        mat = None
        for obj in (bpy.data.objects[name] for name in shell["objects"]):
            if mat is None:
                mat = material(shell["name"], shell["material"], obj.data, cfg["textures"])
                made.append((shell["name"], mat))
            obj.data.materials.clear()
            obj.data.materials.append(mat)
            if not shell["casts_shadow"]:
                if hasattr(obj, "visible_shadow"):
                    obj.visible_shadow = False
                else:
                    obj.cycles_visibility.shadow = False
    # The importer's materials are unused now: drop them, and give ours their names.
    for old in [m for m in bpy.data.materials if m.users == 0]:
        bpy.data.materials.remove(old)
    for name, mat in made:
        mat.name = name
    setup_render(scene, cfg)
    scene["little_planet"] = cfg["params"]
    bpy.ops.wm.save_as_mainfile(filepath=blend, compress=True)


# Run by `planet export --format blend`; imported by the add-on (src/blender), which
# builds its materials and render settings with the same functions.
if __name__ == "__main__":
    main()
