"""Builds planets with whichever `little_planet` is on the path and writes every array's
bytes, in one fixed order, to OUT: the same file on every platform when the wheels agree
bit for bit (tests/cross_aarch64_python.sh compares the aarch64 wheel's with x86-64's).

    python wheel_planet.py OUT
"""

import platform
import sys

import little_planet as lp

planets = [
    lp.Params(segments=64),
    lp.Params(seed=7, sea_level=10, normals="average", segments=48),
    lp.Params(sphere="ico", segments=40, surface_intensity=0.1),
]
with open(sys.argv[1], "wb") as out:
    for p in planets:
        for name, mesh in sorted(lp.build(p).items()):
            for key in ("positions", "normals", "colors", "indices"):
                if mesh.get(key) is not None:
                    out.write(mesh[key].tobytes())
        for mesh in lp.frame(p, 3, 24.0).values():
            out.write(mesh["positions"].tobytes() + mesh["normals"].tobytes() + mesh["indices"].tobytes())
print(f"{platform.machine()}: {len(planets)} planets, little_planet {lp.__version__} from {lp.__file__}")
