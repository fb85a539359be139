// Writes the package's index.d.ts from the parameter table, as the Python stub is written:
// every parameter a typed, documented field of `Params`, read from the built module's
// specs(). Run by src/web/build.sh: node src/web/types.mjs PACKAGE_DIR
import { readFile, writeFile } from "node:fs/promises";
import path from "node:path";
import { pathToFileURL } from "node:url";

const dir = path.resolve(process.argv[2]);
const lp = await import(pathToFileURL(path.join(dir, "index.js")));
await lp.load(await readFile(path.join(dir, "little_planet_core_bg.wasm")));

const type = (s) =>
  s.kind === "keyword"
    ? s.names.map((n) => JSON.stringify(n)).join(" | ")
    : s.kind === "color"
      ? "string"
      : "number";
const range = (s) =>
  s.kind === "keyword"
    ? `one of ${s.names.join(", ")}`
    : s.kind === "color"
      ? 'a colour "#rrggbb"'
      : `${s.min} to ${s.max}`;
const fields = lp
  .specs()
  .map(
    (s) =>
      `  /** ${s.effect.replace(/\s+/g, " ")} (${s.group}; ${range(s)}; default ${JSON.stringify(s.default)}) */\n` +
      `  ${s.key}: ${type(s)};\n`,
  )
  .join("");
const shells = Object.keys(lp.build({ segments: 3 }));
// The animated shells, as frame() keys them.
const animated = Object.keys(lp.frame({ segments: 3 }, 0));
const d = `// Written by src/web/types.mjs from the parameter table: do not edit.

/** Every parameter of the planet, as the CLI's table defines it. */
export interface Params {
${fields}}

/** One row of the parameter table. */
export interface ParamSpec {
  key: keyof Params;
  group: string;
  kind: "number" | "integer" | "color" | "keyword";
  default: number | string;
  min?: number;
  max?: number;
  names?: string[];
  /** The shells a change rebuilds. */
  rebuilds: ShellName[];
  effect: string;
}

export type ShellName = ${shells.map((s) => JSON.stringify(s)).join(" | ")};

/** A shell as typed arrays, ready for a THREE.BufferGeometry. */
export interface Shell {
  /** 3 a vertex. */
  positions: Float32Array;
  /** Unit vertex normals, 3 a vertex. */
  normals: Float32Array;
  /** Linear RGB vertex colours, 3 a vertex (the ground). */
  colors?: Float32Array;
  /** Texture coordinates, 2 a vertex (the UV sphere). */
  uvs?: Float32Array;
  /** Counter-clockwise triangles, 3 a triangle. */
  indices: Uint32Array;
}

export type Planet = { [name in ShellName]: Shell };

/** Loads the module once: from \`source\` (the .wasm's bytes, a URL, a Response), or beside this file. */
export function load(source?: BufferSource | WebAssembly.Module | URL | string | Response): Promise<void>;
/** Every parameter's row of the table, in panel order. */
export function specs(): ParamSpec[];
/** Every parameter: \`values\` over the defaults, checked (an Error with the CLI's message). */
export function params(values?: Partial<Params>): Params;
/** Every shell of the planet, as \`planet export\` builds them. */
export function build(values?: Partial<Params>): Planet;
/** The animated shells (${animated.join(", ")}) of frame \`k\` of \`planet export --animate\` at \`fps\` (omitted: ${lp.defaultFps()}, \`defaultFps()\`). */
export function frame(values: Partial<Params> | undefined, k: number, fps?: number): { ${animated.map((s) => `${s}: Shell`).join("; ")} };
/** The time tau of frame \`k\` of \`planet export --animate\` at \`fps\`: time + 4 k / fps (Python's \`frame_time\`). */
export function frameTime(values: Partial<Params> | undefined, k: number, fps?: number): number;
/** The frames a second of \`frame\` where \`fps\` is omitted: \`planet export --fps\`'s default. */
export function defaultFps(): number;
/** \`planet export\`'s planet.glb, byte for byte (\`light\` as --light). */
export function exportGlb(values?: Partial<Params>, light?: "blender" | "viewer"): Uint8Array;
/** \`planet export --format usd\`'s planet.usdc, byte for byte. */
export function exportUsd(values?: Partial<Params>): Uint8Array;
/** The planet.toml every export writes beside its files. */
export function toml(values?: Partial<Params>): string;
/** The paper's noise on arrays of coordinates ([x, y, z] or [x, y, z, w]). */
export function noise(kernel: "snoise3" | "snoise4" | "cnoise3" | "cnoise4", coords: Float32Array[]): Float32Array;
/** The instruction set the kernels run on: "simd128". */
export function isa(): string;
`;
await writeFile(path.join(dir, "index.d.ts"), d);
console.log(`types.mjs: ${lp.specs().length} parameters into ${path.join(dir, "index.d.ts")}`);
