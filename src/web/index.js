// Written from src/calls.rs; a unit test keeps it in step. Do not edit by hand.
// little-planet for JavaScript: the planet of "My Little Planet" as typed arrays and
// the CLI's export bytes, from the same Rust core, compiled to WebAssembly. Call
// `await load()` once (in Node, `await load(bytes)` with the .wasm file's bytes), then
// the rest.
import init from "./little_planet_core.js";

export {
  shells,
  animated,
  defaultFps,
  specs,
  params,
  toml,
  build,
  frame,
  frameTime,
  exportGlb,
  exportUsd,
  bake,
  nightTexture,
  maps,
  ringTexture,
  noise,
  isa,
} from "./little_planet_core.js";

let ready;

/** Loads the module once: from `source` (bytes, a URL, a Response), or beside this file. */
export function load(source) {
  ready ??= init(source === undefined ? undefined : { module_or_path: source });
  return ready.then(() => undefined);
}
