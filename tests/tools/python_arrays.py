"""`build`, `frame` and `export` of the Python module, written for tests/suite/python.rs to
compare with the library bit for bit: every shell of a planet with changed parameters
(NAME.pos, .nrm, .idx in the working folder), frames 5 and 2 at 30 fps, and the export's
files (exp/); prints the names it exported. argv[1]: the library's default fps, which
`DEFAULT_FPS` is and an omitted `fps` means.
"""

import sys

import numpy as np

import little_planet as lp

p = lp.Params(segments=40, sea_level=12.5, cloud_color="#ddccbb", sphere="uv")
planet = lp.build(p)
# Every shell but the rings, which are off by default.
assert list(planet) == [s for s in lp.SHELLS if s != "rings"], list(planet)
for name, m in planet.items():
    assert m["positions"].dtype == np.float32 and m["positions"].shape[1] == 3
    # A read-only view of Rust's buffer, not a copy.
    assert not m["positions"].flags.writeable and not m["positions"].flags.owndata
    for ext, key in (("pos", "positions"), ("nrm", "normals"), ("idx", "indices")):
        open(f"{name}.{ext}", "wb").write(m[key].tobytes())
f = lp.frame(p, 5, 30)
assert list(f) == lp.ANIMATED == [m["name"] for m in f.values()], lp.ANIMATED
w, c = f["water"], f["clouds"]
open("w5.pos", "wb").write(w["positions"].tobytes())
open("c5.pos", "wb").write(c["positions"].tobytes())
open("c5.idx", "wb").write(c["indices"].tobytes())
c = lp.frame(p, 2, 30)["clouds"]
open("c2.pos", "wb").write(c["positions"].tobytes())
assert lp.DEFAULT_FPS == float(sys.argv[1]), lp.DEFAULT_FPS
t = lp.frame_time(p, 6)
assert t == lp.frame_time(p, 6, lp.DEFAULT_FPS) and abs(t - (p.time + 4 * 6 / lp.DEFAULT_FPS)) < 1e-5, t
c = lp.frame(p, 2)["clouds"]
assert (c["positions"] == lp.frame(p, 2, lp.DEFAULT_FPS)["clouds"]["positions"]).all()
written = lp.export(p, "exp", "glb")
assert lp.Params.from_toml("exp/planet.toml") == p
# The bytes of one file, as export writes them; usd's too, for the suite to compare.
assert lp.export_glb(p) == open("exp/planet.glb", "rb").read()
open("planet.usdc", "wb").write(lp.export_usd(p))
# Named shells, in the order named; the same arrays as build() of all.
part = lp.build(p, ["water", "ground"])
assert list(part) == ["water", "ground"] and (part["water"]["positions"] == planet["water"]["positions"]).all()
# The table in the core's shape (min, max, names null where the kind has none).
rows = {s["key"]: s for s in lp.specs()}
assert rows["segments"]["default"] == lp.Params().segments and isinstance(rows["segments"]["default"], int), rows["segments"]
assert rows["sphere"]["names"] == ["uv", "ico"] and rows["sphere"]["min"] is None, rows["sphere"]
# The kernels on arrays (written for the suite to compare with the library's).
pts = np.arange(97, dtype=np.float32) * np.float32(0.0625) - np.float32(3.0)  # exact in float32
open("snoise3.bin", "wb").write(lp.noise("snoise3", [pts, pts * 0.5, -pts]).tobytes())
assert lp.isa(), lp.isa()
# A shell switched off is in no build and no frame.
dry = lp.Params(segments=16, water="off", clouds="off")
assert list(lp.build(dry)) == ["ground", "atmosphere", "sun"] and lp.frame(dry, 1) == {}, list(lp.build(dry))
assert p.replace(sea_level=0) != p and p.sea_level == 12.5
print(sorted(str(w).split("/")[-1] for w in written))
