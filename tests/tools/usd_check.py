"""Pixar's USD library (PyPI usd-core) reads a little-planet .usdc: every validator of
pxr.UsdValidation runs on the stage, and the meshes' arrays are dumped for the Rust test
to compare, bit for bit, with the planet and its frames.

Usage: python usd_check.py FILE OUT_DIR. Writes OUT_DIR/report.json and, per mesh and
time code (`default` for an attribute without samples), OUT_DIR/<mesh>_<time>_<attr>.bin:
the raw little-endian arrays of points, normals, faceVertexIndices, faceVertexCounts.
"""

import json
import pathlib
import sys

from pxr import Usd, UsdGeom, UsdLux, UsdShade, UsdValidation

path, out = sys.argv[1], pathlib.Path(sys.argv[2])
out.mkdir(parents=True, exist_ok=True)
stage = Usd.Stage.Open(path)

registry = UsdValidation.ValidationRegistry()
validators = registry.GetOrLoadAllValidators()
context = UsdValidation.ValidationContext(validators)
errors = [f"{e.GetName()}: {e.GetMessage()}" for e in context.Validate(stage)]

layer = stage.GetRootLayer()
report = {
    "validators": len(validators),
    "errors": errors,
    "up_axis": str(UsdGeom.GetStageUpAxis(stage)),
    "meters_per_unit": UsdGeom.GetStageMetersPerUnit(stage),
    "default_prim": str(stage.GetDefaultPrim().GetPath()),
    "time_codes_per_second": stage.GetTimeCodesPerSecond(),
    "start": stage.GetStartTimeCode() if layer.HasStartTimeCode() else None,
    "end": stage.GetEndTimeCode() if layer.HasEndTimeCode() else None,
    "params": dict(layer.customLayerData.get("little_planet", {})),
    "prims": {},
}

ATTRS = ["points", "normals", "faceVertexIndices", "faceVertexCounts"]
for prim in stage.Traverse():
    entry = {"type": str(prim.GetTypeName())}
    if prim.IsA(UsdGeom.Mesh):
        mesh = UsdGeom.Mesh(prim)
        binding = UsdShade.MaterialBindingAPI(prim).ComputeBoundMaterial()[0]
        entry["material"] = str(binding.GetPath()) if binding else None
        entry["subdivision"] = str(mesh.GetSubdivisionSchemeAttr().Get())
        entry["times"] = {}
        for name in ATTRS:
            attr = prim.GetAttribute(name)
            times = attr.GetTimeSamples()
            entry["times"][name] = times
            for t in times or [None]:
                value = attr.Get(t) if t is not None else attr.Get()
                tag = "default" if t is None else f"{t:g}"
                (out / f"{prim.GetName()}_{tag}_{name}.bin").write_bytes(
                    memoryview(value).tobytes() if value is not None else b""
                )
    if prim.IsA(UsdLux.DistantLight):
        light = UsdLux.DistantLight(prim)
        entry["intensity"] = light.GetIntensityAttr().Get()
        direction = UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(0).TransformDir((0, 0, -1))
        entry["direction"] = list(direction)
    if prim.IsA(UsdGeom.Camera):
        camera = UsdGeom.Camera(prim).GetCamera(0)
        entry["fov_y"] = camera.GetFieldOfView(camera.FOVVertical)
        entry["position"] = list(camera.transform.ExtractTranslation())
    if prim.IsA(UsdShade.Shader):
        shader = UsdShade.Shader(prim)
        entry["id"] = str(shader.GetIdAttr().Get())
        entry["inputs"] = {
            i.GetBaseName(): (str(i.Get()) if not i.HasConnectedSource() else "connected")
            for i in shader.GetInputs()
        }
    report["prims"][str(prim.GetPath())] = entry

(out / "report.json").write_text(json.dumps(report, indent=1, default=str))
print(f"usd_check: {len(validators)} validators, {len(errors)} errors, {len(report['prims'])} prims")
