// Written from src/calls.rs and the parameter table; a unit test keeps it in step.
// Do not edit by hand.

// The Python module's calls that this one leaves out, and why:
// No `edges`: Blender's mesh layout, for the add-on; three.js takes the triangles as they are.
// No `export`: a page has no folder to write: `exportGlb` and `exportUsd` give the bytes.
// No `scene_json`: the add-on's Blender scene; a page builds its own.

/** Every parameter of the planet, as the CLI's table defines it. */
export interface Params {
  /** Average temperature in degrees C. Raising it raises the sea level by the same amount (sea level used = sea_level + temperature - 18). (Weather; -100 to 100; default 18) */
  temperature: number;
  /** Humidity in percent. Raising it raises the cloud density by the same amount / 100, clamped to 0..1 (density used = cloud_density + (humidity - 80) / 100). (Weather; 0 to 100; default 80) */
  humidity: number;
  /** Mountain altitude A: the elevation is A times the nine-octave noise sum. (Planet; 0 to 1000; default 40) */
  altitude: number;
  /** Pole size P: how far the polar snow caps reach towards the equator (0 = none). (Planet; 0 to 0.5; default 0) */
  pole_size: number;
  /** Sea level O: offsets the water shell and shifts the ground colour bands. (Planet; -50 to 1000; default 0) */
  sea_level: number;
  /** Octave loop of the ground: figures (octave k at frequency s/k: broad, smooth continents, as the paper's figures show; the original's shader when they were made) or listing (s k: rugged, as the paper's Kod 1 and the final shader). (Planet; one of figures, listing; default figures) */
  octaves: "figures" | "listing";
  /** Atmosphere colour: its ambient and specular colour. (Space!; a colour "#rrggbb"; default #dddd00) */
  atmosphere_color: string;
  /** Atmosphere altitude above the radius-300 ground sphere (default radius 400). (Space!; 0 to 500; default 100) */
  atmosphere_altitude: number;
  /** Atmosphere opacity (alpha of the atmosphere shell). (Advanced; 0 to 1; default 0.2) */
  atmosphere_opacity: number;
  /** Cloud animation ca: how fast the clouds change with time. (Advanced; 0 to 50; default 0.5) */
  cloud_animation: number;
  /** Cloud colour (diffuse and ambient colour of the clouds). (Advanced; a colour "#rrggbb"; default #ffffff) */
  cloud_color: string;
  /** Cloud density: the clouds' opacity. (Advanced; 0 to 1; default 0.8) */
  cloud_density: number;
  /** Cloud height ch: how far the cloud noise pushes the cloud shell in and out. (Advanced; 0 to 1000; default 16) */
  cloud_height: number;
  /** Cloud limit: a cloud is wherever the cloud noise f >= this limit (higher = fewer). (Advanced; -1 to 1; default 0.25) */
  cloud_limit: number;
  /** Cloud variation cv: spatial frequency of the cloud noise (higher = smaller clouds). (Advanced; 0 to 0.02; default 0.007) */
  cloud_variation: number;
  /** Ocean roughness rho: height of the waves on the water shell. (Advanced; 0 to 5; default 1.5) */
  ocean_roughness: number;
  /** Ocean intensity k: spatial and temporal frequency of the waves. (Advanced; 0 to 1; default 0.15) */
  ocean_intensity: number;
  /** Surface intensity s: spatial frequency of the ground noise (lower = broader continents and mountains). (Advanced; 0 to 0.1; default 0.01) */
  surface_intensity: number;
  /** Surface noise offset o: added to every ground noise coordinate; moves the continents. (Advanced; 0 to 10000; default 0) */
  noise_offset: number;
  /** The water shell: on (the paper's) or off (a dry world: no sea, though the ground's colour bands still follow the sea level). (Worlds; one of on, off; default on) */
  water: "on" | "off";
  /** The clouds: on (the paper's) or off. (Worlds; one of on, off; default on) */
  clouds: "on" | "off";
  /** The atmosphere shell: on (the paper's) or off (an airless world). (Worlds; one of on, off; default on) */
  atmosphere: "on" | "off";
  /** The surface: rock (the paper's) or gas (a giant: no relief and no sea, its colour in latitude bands and storms that drift with time; the group Giant). (Worlds; one of rock, gas; default rock) */
  surface: "rock" | "gas";
  /** The ground's colours: earth (the paper's bands) or grey (a moon's). (Worlds; one of earth, grey; default earth) */
  palette: "earth" | "grey";
  /** Craters on the ground (0 = none, the paper's), with the shape of Lague's Solar-System; centres and sizes drawn from the seed (MODEL.md, "Craters"). (Worlds; 0 to 10000; default 0) */
  craters: number;
  /** The smallest crater radius, in planet radii. (Worlds; 0.001 to 0.5; default 0.01) */
  crater_radius_min: number;
  /** The largest crater radius, in planet radii. (Worlds; 0.001 to 0.5; default 0.1) */
  crater_radius_max: number;
  /** How far the sizes lean to small craters (0: uniform between the radii). (Worlds; 0 to 0.95; default 0.6) */
  crater_size_bias: number;
  /** Crater depth: the shape's factor (1: a crater as deep as Lague's on a planet of this radius). (Worlds; 0 to 10; default 1) */
  crater_depth: number;
  /** How steeply a crater's rim rises. (Worlds; 0 to 2; default 0.13) */
  crater_rim_steepness: number;
  /** How far a crater's rim reaches beyond its radius, in radii. (Worlds; 0 to 5; default 1.6) */
  crater_rim_width: number;
  /** Axial tilt in degrees: the planet and its rings lean their north pole this far from +Y towards +Z, the original camera (0 = upright, the paper's). (Worlds; -90 to 90; default 0) */
  axial_tilt: number;
  /** The rings: off (the paper's) or on, an annulus in the equatorial plane. (Rings; one of on, off; default off) */
  rings: "on" | "off";
  /** The rings' inner radius, in planet radii (less than ring_outer). (Rings; 1.1 to 5; default 1.4) */
  ring_inner: number;
  /** The rings' outer radius, in planet radii. (Rings; 1.1 to 5; default 2.3) */
  ring_outer: number;
  /** The rings' base colour, which the ringlets lighten and darken. (Rings; a colour "#rrggbb"; default #d8c6a0) */
  ring_color: string;
  /** The rings' opacity where they are densest. (Rings; 0 to 1; default 0.8) */
  ring_opacity: number;
  /** How much the seeded ringlets vary the rings' opacity and colour (0: even). (Rings; 0 to 1; default 0.6) */
  ring_ringlets: number;
  /** Gaps in the rings (as Saturn's Cassini division), placed by the seed. (Rings; 0 to 8; default 2) */
  ring_gaps: number;
  /** The sun's azimuth in degrees: the light turns this far about the planet's axis (+Y) from the original's place (0); 180 puts it behind the planet. (Lights; -180 to 180; default 0) */
  sun_azimuth: number;
  /** Night lights: how bright the warm points of light on the night side of the land are, where people would live (0 = none, the paper's; MODEL.md, "Night lights"). (Lights; 0 to 10; default 0) */
  night_lights: number;
  /** The night lights' colour. (Lights; a colour "#rrggbb"; default #ffc86e) */
  night_light_color: string;
  /** How many places are lit, of those people would live in (0: none, 1: most). (Lights; 0 to 1; default 0.5) */
  night_light_density: number;
  /** A gas giant's light bands (zones) from pole to pole (MODEL.md, "Gas giants"). (Giant; 1 to 40; default 7) */
  gas_bands: number;
  /** The zones' colour. (Giant; a colour "#rrggbb"; default #e8d5b0) */
  gas_zone_color: string;
  /** The belts' colour, between the zones. (Giant; a colour "#rrggbb"; default #a86e48) */
  gas_belt_color: string;
  /** The storms' colour. (Giant; a colour "#rrggbb"; default #c45a3c) */
  gas_storm_color: string;
  /** How far the bands' edges wave (0: straight bands). (Giant; 0 to 3; default 0.6) */
  gas_turbulence: number;
  /** Storms: oval swirls of a few degrees, placed by the seed. (Giant; 0 to 16; default 3) */
  gas_storms: number;
  /** How fast the bands drift with time, each at its own speed and direction (0: still). (Giant; 0 to 10; default 1) */
  gas_drift: number;
  /** Segments of the base sphere: a UV sphere has segments x segments quads, (segments + 1)^2 vertices; an ico sphere about as many vertices. (Mesh; 3 to 65000; default 256) */
  segments: number;
  /** Base sphere: uv (the original's, with poles and a seam) or ico (geodesic, none). (Mesh; one of uv, ico; default uv) */
  sphere: "uv" | "ico";
  /** Vertex normals: analytic (exact, from the noise gradient), average (angle-weighted face normals) or flat (one per triangle, the original's look). (Mesh; one of analytic, average, flat; default analytic) */
  normals: "analytic" | "average" | "flat";
  /** Time tau of the water and cloud noise (the original advanced it by 4 per second). (Mesh; -1000000 to 1000000; default 0) */
  time: number;
  /** Loop period, in tau (4 per second; 0: no loop, the original's motion). Above 0 the water and cloud noise repeat with this period: a cross-fade of two time windows one period apart (variance kept), so time + period looks as time. `planet export --animate S --loop` sets it to 4 S. (Mesh; 0 to 1000000; default 0) */
  loop_period: number;
  /** Seed: 0 is the original planet; any other value shifts the noise offsets of the ground, water and clouds by amounts derived from it, giving another planet. (Mesh; 0 to 4294967295; default 0) */
  seed: number;
}

/** One row of the parameter table. */
export interface ParamSpec {
  key: keyof Params;
  group: string;
  kind: "number" | "integer" | "color" | "keyword";
  default: number | string;
  min: number | null;
  max: number | null;
  names: string[] | null;
  /** The shells a change rebuilds. */
  rebuilds: ShellName[];
  /** The one shell the parameter shapes or colours, where there is one. */
  shell: ShellName | null;
  /** Whether it is that shell's on/off switch. */
  switch: boolean;
  effect: string;
}

export type ShellName = "ground" | "water" | "clouds" | "atmosphere" | "rings" | "sun";

/** A shell's mesh as typed arrays, ready for a THREE.BufferGeometry. */
export interface Shell {
  name: ShellName;
  /** Vertex positions, 3 a vertex. */
  positions: Float32Array;
  /** Unit vertex normals, 3 a vertex. */
  normals: Float32Array;
  /** Linear RGB vertex colours, 3 a vertex, where the shell has them (the ground). */
  colors?: Float32Array;
  /** (u, t), 2 a vertex, on the UV sphere: u around from 0 to 1, t from the north pole (0) to the south (1). */
  texcoords?: Float32Array;
  /** Counter-clockwise triangles seen from outside, 3 a triangle. */
  indices: Uint32Array;
}

/** The shells built, by name. */
export type Planet = { [name in ShellName]?: Shell };

/** The shells in export order: ground, water, clouds, atmosphere, rings, sun. */
export function shells(): ShellName[];

/** The shells that move with time, which `frame` builds: water, clouds. */
export function animated(): ShellName[];

/** The frames a second of `frame` and `frameTime` where `fps` is not given: `planet export --fps`'s default. */
export function defaultFps(): number;

/** Loads the module once: from `source` (the .wasm's bytes, a URL, a Response), or beside this file. Call it before the rest. */
export function load(source?: BufferSource | WebAssembly.Module | URL | string | Response): Promise<void>;

/** The parameter table, one row per parameter in panel order. */
export function specs(): ParamSpec[];

/** Every parameter: `params` over the defaults, checked (an Error with the CLI's message). */
export function params(params?: Partial<Params>): Params;

/** The planet.toml every export writes beside its files. */
export function toml(params?: Partial<Params>): string;

/** The planet's shells (all, or those named), keyed by name, as `planet export` builds them; a shell switched off (`water`, `clouds`, `atmosphere`) is left out. */
export function build(params?: Partial<Params>, shells?: ShellName[]): Planet;

/** The moving shells (water, clouds, those switched on, and a gas giant's ground while its bands drift) of frame `frame` of `planet export --animate` at `fps`, keyed by name, bit for bit. (`fps` omitted: `defaultFps()`) */
export function frame(params: Partial<Params> | undefined, frame: number, fps?: number): { ground?: Shell; water?: Shell; clouds?: Shell; };

/** The time tau of frame `frame` of `planet export --animate` at `fps`: time + 4 frame / fps. (`fps` omitted: `defaultFps()`) */
export function frameTime(params: Partial<Params> | undefined, frame: number, fps?: number): number;

/** `planet export`'s planet.glb, byte for byte (`light` as `--light`: `viewer` for three.js and the web's viewers). (`light` omitted: "blender") */
export function exportGlb(params?: Partial<Params>, light?: "blender" | "viewer"): Uint8Array;

/** `planet export --format usd`'s planet.usdc, byte for byte. */
export function exportUsd(params?: Partial<Params>): Uint8Array;

/** The ground's colour and normal maps, width x width / 2, as PNG bytes: the maps `--texture` writes. (`width` omitted: 1024) */
export function bake(params?: Partial<Params>, width?: number): [Uint8Array, Uint8Array];

/** The night lights' emission map, width x width / 2 RGB8 texels, row 0 north (sRGB display values; black where night_lights is 0): the pixels of the exports' ground_emissive.png. (`width` omitted: 1024) */
export function nightTexture(params?: Partial<Params>, width?: number): Uint8Array;

/** The texture maps `planet maps` writes (`layers`: all the planet has), in memory: each file's samples keyed by its stem (`height`, `albedo_px`), rows from the top (H x W, or H x W x 3; 8- or 16-bit, or float heights and depths with `float32`), and maps.json's contents (sizes, scales, offsets, biome ids, the parameters). (`size` omitted: 1024; `layout` omitted: "equirect"; `float32` omitted: false) */
export function maps(params?: Partial<Params>, size?: number, layout?: "equirect" | "cube", layers?: ("height" | "albedo" | "normal" | "normal_tangent" | "roughness" | "water" | "depth" | "clouds" | "emission" | "biome")[] | undefined, float32?: boolean): [Record<string, Uint8Array | Uint16Array | Float32Array>, Record<string, unknown>];

/** The rings' texture: 1024 RGBA8 texels from the inner edge out (colour as sRGB display values, straight opacity), the pixels of the exports' rings.png. */
export function ringTexture(params?: Partial<Params>): Uint8Array;

/** The paper's noise at points given as arrays of coordinates, one per axis ([x, y, z], or [x, y, z, w] for the 4D kernels), through the shells' kernels. */
export function noise(kernel: "snoise3" | "snoise4" | "cnoise3" | "cnoise4", coords: Float32Array[]): Float32Array;

/** The instruction set the kernels run on here (for example avx2, neon, simd128). */
export function isa(): string;
