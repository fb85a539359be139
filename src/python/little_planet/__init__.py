"""little_planet: the planet of "My Little Planet" (Klas Eskilson, TNM084), built by Rust.

    import little_planet as lp
    planet = lp.build(lp.Params(sea_level=10, segments=128))
    planet["water"]["positions"].shape  # (N, 3) float32, a view of Rust's buffer

The parameters are the CLI's (`planet params`), checked by the same table; `frame` gives
the animated shells of any animation frame exactly as `planet export --animate` does.
"""

from ._native import (
    ANIMATED,
    DEFAULT_FPS,
    SHELLS,
    Params,
    __version__,
    bake,
    build,
    edges,
    export,
    export_glb,
    export_usd,
    frame,
    frame_time,
    isa,
    maps,
    noise,
    night_texture,
    ring_texture,
    scene_json,
    specs,
)

__all__ = [
    "ANIMATED",
    "DEFAULT_FPS",
    "SHELLS",
    "Params",
    "__version__",
    "bake",
    "build",
    "edges",
    "export",
    "export_glb",
    "export_usd",
    "frame",
    "frame_time",
    "isa",
    "maps",
    "noise",
    "night_texture",
    "ring_texture",
    "scene_json",
    "specs",
]
