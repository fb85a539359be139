// Runs tests/data/bad_calls.json's bad calls through the JavaScript module and prints, as a
// JSON list, each call's error message (tests/suite/bindings.rs compares them with
// Python's). A call that does not throw prints null in its place.
//   node bad_calls.mjs PACKAGE_DIR TABLE.json
import { readFile } from "node:fs/promises";
import path from "node:path";
import { pathToFileURL } from "node:url";

const [dir, table] = process.argv.slice(2).map((p) => path.resolve(p));
const lp = await import(pathToFileURL(path.join(dir, "index.js")));
await lp.load(await readFile(path.join(dir, "little_planet_core_bg.wasm")));

const num = (x) => (typeof x === "string" ? Number({ nan: NaN, inf: Infinity, "-inf": -Infinity }[x] ?? x) : x);
const calls = {
  frame: (c, p) => lp.frame(p, num(c.frame), num(c.fps)),
  frame_time: (c, p) => lp.frameTime(p, num(c.frame), num(c.fps)),
  build: (c, p) => lp.build(p, c.shells),
  noise: (c) => lp.noise(c.kernel, c.coords.map((a) => Float32Array.from(a))),
  bake: (c, p) => lp.bake(p, c.width),
  night_texture: (c, p) => lp.nightTexture(p, c.width),
  maps: (c, p) => lp.maps(p, c.size ?? 64, c.layout, c.layers),
  params: (c, p) => lp.params(p),
  light: (c, p) => lp.exportGlb(p, c.light),
};
const messages = [];
for (const c of JSON.parse(await readFile(table, "utf8")).calls) {
  const p = Object.fromEntries(
    Object.entries(c.params).map(([k, v]) => [k, k === "cloud_color" || k === "sphere" ? v : num(v)]),
  );
  try {
    calls[c.call](c, p);
    messages.push(null);
  } catch (e) {
    messages.push(e.message);
  }
}
console.log(JSON.stringify(messages));
