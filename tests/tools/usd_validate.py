"""Pixar's validators (PyPI usd-core, pxr.UsdValidation) on many .usdc files in one
process: prints one JSON line per file, {"file", "validators", "errors", "meshes"}, where
"meshes" gives each Mesh prim's point and face counts and the sum of its face-vertex
indices at every time sample (or "default").

Usage: python usd_validate.py FILE.usdc ... (run by tests/suite/random_planets.rs)
"""

import json
import sys

from pxr import Usd, UsdGeom, UsdValidation

validators = UsdValidation.ValidationRegistry().GetOrLoadAllValidators()
for path in sys.argv[1:]:
    stage = Usd.Stage.Open(path)
    context = UsdValidation.ValidationContext(validators)
    errors = [f"{e.GetName()}: {e.GetMessage()}" for e in context.Validate(stage)]
    meshes = {}
    for prim in stage.Traverse():
        if not prim.IsA(UsdGeom.Mesh):
            continue
        mesh = UsdGeom.Mesh(prim)
        points, counts = mesh.GetPointsAttr(), mesh.GetFaceVertexCountsAttr()
        indices = mesh.GetFaceVertexIndicesAttr()
        attrs = (points, counts, indices)
        times = sorted(set().union(*(a.GetTimeSamples() for a in attrs)))
        entry = {}
        for t in times or [None]:
            code = Usd.TimeCode(t) if t is not None else Usd.TimeCode.Default()
            p, c, i = (a.Get(code) for a in attrs)
            entry["default" if t is None else f"{t:g}"] = [len(p or []), len(c or []), sum(i or [])]
        meshes[str(prim.GetPath())] = entry
    print(json.dumps({"file": path, "validators": len(validators), "errors": errors, "meshes": meshes}))
