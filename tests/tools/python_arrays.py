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
assert list(planet) == lp.SHELLS, list(planet)
for name, m in planet.items():
    assert m["positions"].dtype == np.float32 and m["positions"].shape[1] == 3
    # A read-only view of Rust's buffer, not a copy.
    assert not m["positions"].flags.writeable and not m["positions"].flags.owndata
    for ext, key in (("pos", "positions"), ("nrm", "normals"), ("idx", "indices")):
        open(f"{name}.{ext}", "wb").write(m[key].tobytes())
w, c = lp.frame(p, 5, 30)
assert [w["name"], c["name"]] == lp.ANIMATED, lp.ANIMATED
open("w5.pos", "wb").write(w["positions"].tobytes())
open("c5.pos", "wb").write(c["positions"].tobytes())
open("c5.idx", "wb").write(c["indices"].tobytes())
w, c = lp.frame(p, 2, 30)
open("c2.pos", "wb").write(c["positions"].tobytes())
assert lp.DEFAULT_FPS == float(sys.argv[1]), lp.DEFAULT_FPS
t = lp.frame_time(p, 6)
assert t == lp.frame_time(p, 6, lp.DEFAULT_FPS) and abs(t - (p.time + 4 * 6 / lp.DEFAULT_FPS)) < 1e-5, t
w, c = lp.frame(p, 2)
assert (c["positions"] == lp.frame(p, 2, lp.DEFAULT_FPS)[1]["positions"]).all()
written = lp.export(p, "exp", "glb")
assert lp.Params.from_toml("exp/planet.toml") == p
assert p.replace(sea_level=0) != p and p.sea_level == 12.5
print(sorted(str(w).split("/")[-1] for w in written))
