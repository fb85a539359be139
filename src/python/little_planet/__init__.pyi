# Written from src/calls.rs and the parameter table; a unit test keeps it in step.
# Do not edit by hand.
import os
from collections.abc import Sequence
from typing import Any, Literal, TypedDict

import numpy as np
import numpy.typing as npt

# The JavaScript module's calls that this one leaves out, and why:
# No `load`: Python loads its native module on import.
# No `params`: in Python, `Params(**values)` checks and `.to_dict()` lists.
# No `toml`: in Python, `Params.to_toml()`.

__version__: str
SHELLS: list[str]
"""The shells in export order: ground, water, clouds, atmosphere, rings, sun."""
ANIMATED: list[str]
"""The shells that move with time, which `frame` builds: water, clouds."""
DEFAULT_FPS: float
"""The frames a second of `frame` and `frame_time` where `fps` is not given: `planet export --fps`'s default."""

class Mesh(TypedDict):
    """One shell's mesh; the arrays view Rust's buffers (read-only, no copy)."""

    name: str
    positions: npt.NDArray[np.float32]
    """Vertex positions, 3 a vertex. Shape (N, 3)."""
    normals: npt.NDArray[np.float32]
    """Unit vertex normals, 3 a vertex. Shape (N, 3)."""
    colors: npt.NDArray[np.float32] | None
    """Linear RGB vertex colours, 3 a vertex, where the shell has them (the ground). Shape (N, 3)."""
    texcoords: npt.NDArray[np.float32] | None
    """(u, t), 2 a vertex, on the UV sphere: u around from 0 to 1, t from the north pole (0) to the south (1). Shape (N, 2)."""
    indices: npt.NDArray[np.uint32]
    """Counter-clockwise triangles seen from outside, 3 a triangle. Shape (3 M,)."""

class Spec(TypedDict):
    """One row of the parameter table."""

    key: str
    group: str
    kind: Literal["number", "integer", "color", "keyword"]
    default: float | int | str
    min: float | None
    max: float | None
    names: list[str] | None
    rebuilds: list[str]
    shell: str | None
    """The one shell the parameter shapes or colours, where there is one."""
    switch: bool
    """Whether it is that shell's on/off switch."""
    effect: str

class Params:
    """The planet's parameters, checked by the CLI's table: a bad value raises
    ValueError with the CLI's message (key, value, what is allowed)."""

    def __init__(
        self,
        preset: Literal["default", "poles", "highlands", "moon", "ringed", "night", "twilight"] | None = None,
        *,
        temperature: float = ...,
        humidity: float = ...,
        altitude: float = ...,
        pole_size: float = ...,
        sea_level: float = ...,
        octaves: Literal["figures", "listing"] = ...,
        atmosphere_color: str = ...,
        atmosphere_altitude: float = ...,
        atmosphere_opacity: float = ...,
        cloud_animation: float = ...,
        cloud_color: str = ...,
        cloud_density: float = ...,
        cloud_height: float = ...,
        cloud_limit: float = ...,
        cloud_variation: float = ...,
        ocean_roughness: float = ...,
        ocean_intensity: float = ...,
        surface_intensity: float = ...,
        noise_offset: float = ...,
        water: Literal["on", "off"] = ...,
        clouds: Literal["on", "off"] = ...,
        atmosphere: Literal["on", "off"] = ...,
        surface: Literal["rock", "gas"] = ...,
        palette: Literal["earth", "grey"] = ...,
        craters: int = ...,
        crater_radius_min: float = ...,
        crater_radius_max: float = ...,
        crater_size_bias: float = ...,
        crater_depth: float = ...,
        crater_rim_steepness: float = ...,
        crater_rim_width: float = ...,
        axial_tilt: float = ...,
        rings: Literal["on", "off"] = ...,
        ring_inner: float = ...,
        ring_outer: float = ...,
        ring_color: str = ...,
        ring_opacity: float = ...,
        ring_ringlets: float = ...,
        ring_gaps: int = ...,
        sun_azimuth: float = ...,
        night_lights: float = ...,
        night_light_color: str = ...,
        night_light_density: float = ...,
        gas_bands: int = ...,
        gas_zone_color: str = ...,
        gas_belt_color: str = ...,
        gas_storm_color: str = ...,
        gas_turbulence: float = ...,
        gas_storms: int = ...,
        gas_drift: float = ...,
        segments: int = ...,
        sphere: Literal["uv", "ico"] = ...,
        normals: Literal["analytic", "average", "flat"] = ...,
        time: float = ...,
        loop_period: float = ...,
        seed: int = ...,
    ) -> None: ...
    @staticmethod
    def from_toml(path: str | os.PathLike[str]) -> Params: ...
    def replace(self, **values: float | int | str) -> Params: ...
    def to_dict(self) -> dict[str, float | int | str]: ...
    def to_toml(self) -> str: ...
    temperature: float
    """Average temperature in degrees C. Raising it raises the sea level by the same amount (sea level used = sea_level + temperature - 18). (-100 to 100; default 18; group Weather.)"""
    humidity: float
    """Humidity in percent. Raising it raises the cloud density by the same amount / 100, clamped to 0..1 (density used = cloud_density + (humidity - 80) / 100). (0 to 100; default 80; group Weather.)"""
    altitude: float
    """Mountain altitude A: the elevation is A times the nine-octave noise sum. (0 to 1000; default 40; group Planet.)"""
    pole_size: float
    """Pole size P: how far the polar snow caps reach towards the equator (0 = none). (0 to 0.5; default 0; group Planet.)"""
    sea_level: float
    """Sea level O: offsets the water shell and shifts the ground colour bands. (-50 to 1000; default 0; group Planet.)"""
    octaves: Literal["figures", "listing"]
    """Octave loop of the ground: figures (octave k at frequency s/k: broad, smooth continents, as the paper's figures show; the original's shader when they were made) or listing (s k: rugged, as the paper's Kod 1 and the final shader). (one of figures, listing; default figures; group Planet.)"""
    atmosphere_color: str
    """Atmosphere colour: its ambient and specular colour. (a colour "#rrggbb"; default #dddd00; group Space!.)"""
    atmosphere_altitude: float
    """Atmosphere altitude above the radius-300 ground sphere (default radius 400). (0 to 500; default 100; group Space!.)"""
    atmosphere_opacity: float
    """Atmosphere opacity (alpha of the atmosphere shell). (0 to 1; default 0.2; group Advanced.)"""
    cloud_animation: float
    """Cloud animation ca: how fast the clouds change with time. (0 to 50; default 0.5; group Advanced.)"""
    cloud_color: str
    """Cloud colour (diffuse and ambient colour of the clouds). (a colour "#rrggbb"; default #ffffff; group Advanced.)"""
    cloud_density: float
    """Cloud density: the clouds' opacity. (0 to 1; default 0.8; group Advanced.)"""
    cloud_height: float
    """Cloud height ch: how far the cloud noise pushes the cloud shell in and out. (0 to 1000; default 16; group Advanced.)"""
    cloud_limit: float
    """Cloud limit: a cloud is wherever the cloud noise f >= this limit (higher = fewer). (-1 to 1; default 0.25; group Advanced.)"""
    cloud_variation: float
    """Cloud variation cv: spatial frequency of the cloud noise (higher = smaller clouds). (0 to 0.02; default 0.007; group Advanced.)"""
    ocean_roughness: float
    """Ocean roughness rho: height of the waves on the water shell. (0 to 5; default 1.5; group Advanced.)"""
    ocean_intensity: float
    """Ocean intensity k: spatial and temporal frequency of the waves. (0 to 1; default 0.15; group Advanced.)"""
    surface_intensity: float
    """Surface intensity s: spatial frequency of the ground noise (lower = broader continents and mountains). (0 to 0.1; default 0.01; group Advanced.)"""
    noise_offset: float
    """Surface noise offset o: added to every ground noise coordinate; moves the continents. (0 to 10000; default 0; group Advanced.)"""
    water: Literal["on", "off"]
    """The water shell: on (the paper's) or off (a dry world: no sea, though the ground's colour bands still follow the sea level). (one of on, off; default on; group Worlds.)"""
    clouds: Literal["on", "off"]
    """The clouds: on (the paper's) or off. (one of on, off; default on; group Worlds.)"""
    atmosphere: Literal["on", "off"]
    """The atmosphere shell: on (the paper's) or off (an airless world). (one of on, off; default on; group Worlds.)"""
    surface: Literal["rock", "gas"]
    """The surface: rock (the paper's) or gas (a giant: no relief and no sea, its colour in latitude bands and storms that drift with time; the group Giant). (one of rock, gas; default rock; group Worlds.)"""
    palette: Literal["earth", "grey"]
    """The ground's colours: earth (the paper's bands) or grey (a moon's). (one of earth, grey; default earth; group Worlds.)"""
    craters: int
    """Craters on the ground (0 = none, the paper's), with the shape of Lague's Solar-System; centres and sizes drawn from the seed (MODEL.md, 'Craters'). (0 to 10000; default 0; group Worlds.)"""
    crater_radius_min: float
    """The smallest crater radius, in planet radii. (0.001 to 0.5; default 0.01; group Worlds.)"""
    crater_radius_max: float
    """The largest crater radius, in planet radii. (0.001 to 0.5; default 0.1; group Worlds.)"""
    crater_size_bias: float
    """How far the sizes lean to small craters (0: uniform between the radii). (0 to 0.95; default 0.6; group Worlds.)"""
    crater_depth: float
    """Crater depth: the shape's factor (1: a crater as deep as Lague's on a planet of this radius). (0 to 10; default 1; group Worlds.)"""
    crater_rim_steepness: float
    """How steeply a crater's rim rises. (0 to 2; default 0.13; group Worlds.)"""
    crater_rim_width: float
    """How far a crater's rim reaches beyond its radius, in radii. (0 to 5; default 1.6; group Worlds.)"""
    axial_tilt: float
    """Axial tilt in degrees: the planet and its rings lean their north pole this far from +Y towards +Z, the original camera (0 = upright, the paper's). (-90 to 90; default 0; group Worlds.)"""
    rings: Literal["on", "off"]
    """The rings: off (the paper's) or on, an annulus in the equatorial plane. (one of on, off; default off; group Rings.)"""
    ring_inner: float
    """The rings' inner radius, in planet radii (less than ring_outer). (1.1 to 5; default 1.4; group Rings.)"""
    ring_outer: float
    """The rings' outer radius, in planet radii. (1.1 to 5; default 2.3; group Rings.)"""
    ring_color: str
    """The rings' base colour, which the ringlets lighten and darken. (a colour "#rrggbb"; default #d8c6a0; group Rings.)"""
    ring_opacity: float
    """The rings' opacity where they are densest. (0 to 1; default 0.8; group Rings.)"""
    ring_ringlets: float
    """How much the seeded ringlets vary the rings' opacity and colour (0: even). (0 to 1; default 0.6; group Rings.)"""
    ring_gaps: int
    """Gaps in the rings (as Saturn's Cassini division), placed by the seed. (0 to 8; default 2; group Rings.)"""
    sun_azimuth: float
    """The sun's azimuth in degrees: the light turns this far about the planet's axis (+Y) from the original's place (0); 180 puts it behind the planet. (-180 to 180; default 0; group Lights.)"""
    night_lights: float
    """Night lights: how bright the warm points of light on the night side of the land are, where people would live (0 = none, the paper's; MODEL.md, 'Night lights'). (0 to 10; default 0; group Lights.)"""
    night_light_color: str
    """The night lights' colour. (a colour "#rrggbb"; default #ffc86e; group Lights.)"""
    night_light_density: float
    """How many places are lit, of those people would live in (0: none, 1: most). (0 to 1; default 0.5; group Lights.)"""
    gas_bands: int
    """A gas giant's light bands (zones) from pole to pole (MODEL.md, 'Gas giants'). (1 to 40; default 7; group Giant.)"""
    gas_zone_color: str
    """The zones' colour. (a colour "#rrggbb"; default #e8d5b0; group Giant.)"""
    gas_belt_color: str
    """The belts' colour, between the zones. (a colour "#rrggbb"; default #a86e48; group Giant.)"""
    gas_storm_color: str
    """The storms' colour. (a colour "#rrggbb"; default #c45a3c; group Giant.)"""
    gas_turbulence: float
    """How far the bands' edges wave (0: straight bands). (0 to 3; default 0.6; group Giant.)"""
    gas_storms: int
    """Storms: oval swirls of a few degrees, placed by the seed. (0 to 16; default 3; group Giant.)"""
    gas_drift: float
    """How fast the bands drift with time, each at its own speed and direction (0: still). (0 to 10; default 1; group Giant.)"""
    segments: int
    """Segments of the base sphere: a UV sphere has segments x segments quads, (segments + 1)^2 vertices; an ico sphere about as many vertices. (3 to 65000; default 256; group Mesh.)"""
    sphere: Literal["uv", "ico"]
    """Base sphere: uv (the original's, with poles and a seam) or ico (geodesic, none). (one of uv, ico; default uv; group Mesh.)"""
    normals: Literal["analytic", "average", "flat"]
    """Vertex normals: analytic (exact, from the noise gradient), average (angle-weighted face normals) or flat (one per triangle, the original's look). (one of analytic, average, flat; default analytic; group Mesh.)"""
    time: float
    """Time tau of the water and cloud noise (the original advanced it by 4 per second). (-1000000 to 1000000; default 0; group Mesh.)"""
    loop_period: float
    """Loop period, in tau (4 per second; 0: no loop, the original's motion). Above 0 the water and cloud noise repeat with this period: a cross-fade of two time windows one period apart (variance kept), so time + period looks as time. `planet export --animate S --loop` sets it to 4 S. (0 to 1000000; default 0; group Mesh.)"""
    seed: int
    """Seed: 0 is the original planet; any other value shifts the noise offsets of the ground, water and clouds by amounts derived from it, giving another planet. (0 to 4294967295; default 0; group Mesh.)"""

def specs() -> list[Spec]:
    """The parameter table, one row per parameter in panel order."""

def build(params: Params | dict[str, float | int | str] | None = None, shells: list[str] | None = None) -> dict[str, Mesh]:
    """The planet's shells (all, or those named), keyed by name, as `planet export` builds them; a shell switched off (`water`, `clouds`, `atmosphere`) is left out."""

def frame(params: Params | dict[str, float | int | str] | None, frame: float, fps: float = DEFAULT_FPS) -> dict[str, Mesh]:
    """The moving shells (water, clouds, those switched on, and a gas giant's ground while its bands drift) of frame `frame` of `planet export --animate` at `fps`, keyed by name, bit for bit."""

def frame_time(params: Params | dict[str, float | int | str] | None, frame: float, fps: float = DEFAULT_FPS) -> float:
    """The time tau of frame `frame` of `planet export --animate` at `fps`: time + 4 frame / fps."""

def edges(indices: npt.NDArray[np.uint32]) -> tuple[npt.NDArray[np.int32], npt.NDArray[np.int32]]:
    """The edges of triangles `indices` as Blender keeps them: (E, 2) vertex pairs, each edge once, and each corner's edge (to the next corner)."""

def export(params: Params | dict[str, float | int | str] | None = None, out: str | os.PathLike[str] = "out", format: Literal["glb", "gltf", "obj", "usd", "all"] = "glb", texture: int | None = None, light: Literal["blender", "viewer"] = "blender") -> list[str]:
    """Writes the planet as `planet export` does, all files or none; the paths written."""

def export_glb(params: Params | dict[str, float | int | str] | None = None, light: Literal["blender", "viewer"] = "blender") -> bytes:
    """`planet export`'s planet.glb, byte for byte (`light` as `--light`: `viewer` for three.js and the web's viewers)."""

def export_usd(params: Params | dict[str, float | int | str] | None = None) -> bytes:
    """`planet export --format usd`'s planet.usdc, byte for byte."""

def bake(params: Params | dict[str, float | int | str] | None = None, width: int = 1024) -> tuple[bytes, bytes]:
    """The ground's colour and normal maps, width x width / 2, as PNG bytes: the maps `--texture` writes."""

def night_texture(params: Params | dict[str, float | int | str] | None = None, width: int = 1024) -> bytes:
    """The night lights' emission map, width x width / 2 RGB8 texels, row 0 north (sRGB display values; black where night_lights is 0): the pixels of the exports' ground_emissive.png."""

def maps(params: Params | dict[str, float | int | str] | None = None, size: int = 1024, layout: Literal["equirect", "cube"] = "equirect", layers: list[Literal["height", "albedo", "normal", "normal_tangent", "roughness", "water", "depth", "clouds", "emission", "biome"]] | None = None, float32: bool = False) -> tuple[dict[str, npt.NDArray[Any]], dict[str, Any]]:
    """The texture maps `planet maps` writes (`layers`: all the planet has), in memory: each file's samples keyed by its stem (`height`, `albedo_px`), rows from the top (H x W, or H x W x 3; 8- or 16-bit, or float heights and depths with `float32`), and maps.json's contents (sizes, scales, offsets, biome ids, the parameters)."""

def ring_texture(params: Params | dict[str, float | int | str] | None = None) -> bytes:
    """The rings' texture: 1024 RGBA8 texels from the inner edge out (colour as sRGB display values, straight opacity), the pixels of the exports' rings.png."""

def scene_json(params: Params | dict[str, float | int | str] | None = None, every_shell: bool = False) -> str:
    """The scene description `--format blend` builds from (materials, render, camera, light), as JSON text; with `every_shell`, of the shells switched off too (the add-on's planet hides them)."""

def noise(kernel: Literal["snoise3", "snoise4", "cnoise3", "cnoise4"], coords: Sequence[npt.ArrayLike]) -> npt.NDArray[np.float32]:
    """The paper's noise at points given as arrays of coordinates, one per axis ([x, y, z], or [x, y, z, w] for the 4D kernels), through the shells' kernels."""

def isa() -> str:
    """The instruction set the kernels run on here (for example avx2, neon, simd128)."""
