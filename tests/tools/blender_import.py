# Imports a .glb into an empty Blender scene and prints what Blender made of it as one
# line: LITTLE_PLANET_REPORT {json}. Run by tests/blender.rs:
#   blender -b --factory-startup --python-exit-code 1 --python blender_import.py -- FILE.glb
import json
import sys

import numpy

# Blender 3.4's glTF add-on uses numpy.bool, which numpy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

import bpy  # noqa: E402

path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)

report = {}
for obj in bpy.data.objects:
    entry = {"type": obj.type}
    if obj.type == "MESH":
        mesh = obj.data
        if hasattr(mesh, "calc_normals_split"):  # before 4.1; later, always current
            mesh.calc_normals_split()
        entry["vertices"] = len(mesh.vertices)
        entry["polygons"] = len(mesh.polygons)
        entry["custom_normals"] = bool(mesh.has_custom_normals)
        entry["smooth"] = all(p.use_smooth for p in mesh.polygons)
        colors = getattr(mesh, "color_attributes", None)
        if colors is not None and len(colors) > 0:
            attr = colors[0]
            values = [c.color[:3] for c in attr.data]
            n = max(len(values), 1)
            entry["color_mean"] = [sum(v[k] for v in values) / n for k in range(3)]
            entry["color_domain"] = attr.domain
        mat = mesh.materials[0] if len(mesh.materials) else None
        if mat is not None:
            entry["material"] = mat.name
            entry["blend_method"] = mat.blend_method
            if hasattr(mat, "surface_render_method"):  # 4.2 and later: Eevee's own setting
                transparent = mat.surface_render_method == "BLENDED"
                entry["blend_method"] = "BLEND" if transparent else "OPAQUE"
            bsdf = next((n for n in mat.node_tree.nodes if n.type == "BSDF_PRINCIPLED"), None)
            if bsdf is not None:
                entry["base_color"] = list(bsdf.inputs["Base Color"].default_value)[:3]
                entry["alpha"] = bsdf.inputs["Alpha"].default_value
                entry["roughness"] = bsdf.inputs["Roughness"].default_value
            entry["image_nodes"] = sorted(
                n.image.name for n in mat.node_tree.nodes if n.type == "TEX_IMAGE" and n.image
            )
            entry["normal_map_nodes"] = sum(n.type == "NORMAL_MAP" for n in mat.node_tree.nodes)
    elif obj.type == "LIGHT":
        entry["light_type"] = obj.data.type
    elif obj.type == "CAMERA":
        entry["lens_unit_fov_deg"] = obj.data.angle_y * 180.0 / 3.141592653589793
    report[obj.name] = entry

report["images"] = {im.name: list(im.size) for im in bpy.data.images if im.size[0] > 0}
print("LITTLE_PLANET_REPORT " + json.dumps(report))
