// The core for JavaScript (out/web/little-planet, built by src/web/build.sh) as a web
// developer calls it under Node: run by tests/suite/web_core.rs, which compares what this
// writes with the native build.
//   node web_core.mjs PACKAGE_DIR OUT_DIR
// Writes into OUT_DIR: noise_<kernel>.bin (the kernel on the rows of tests/data/noise_<kernel>.csv),
// <case>_<shell>_<attr>.bin for build(), frame_<shell>_positions.bin for frame(3, 8),
// <case>.glb, <case>.usdc and <case>.toml, and report.json (the isa, the default fps, the errors thrown).
import assert from "node:assert/strict";
import { readFile, writeFile, mkdir } from "node:fs/promises";
import path from "node:path";
import { pathToFileURL } from "node:url";

const [pkg, out] = process.argv.slice(2).map((p) => path.resolve(p));
await mkdir(out, { recursive: true });
const lp = await import(pathToFileURL(path.join(pkg, "index.js")));
await lp.load(await readFile(path.join(pkg, "little_planet_core_bg.wasm")));
const data = path.join(path.dirname(new URL(import.meta.url).pathname), "../data");
const bin = (name, array) => writeFile(path.join(out, name), new Uint8Array(array.buffer, array.byteOffset, array.byteLength));

// The noise kernels on the reference rows (coordinates as float32, as the files say).
for (const kernel of ["snoise3", "snoise4", "cnoise3", "cnoise4"]) {
  const rows = (await readFile(path.join(data, `noise_${kernel}.csv`), "utf8")).trim().split("\n").slice(1);
  const dims = kernel.endsWith("3") ? 3 : 4;
  const coords = Array.from({ length: dims }, (_, d) => Float32Array.from(rows, (r) => Number(r.split(",")[d])));
  await bin(`noise_${kernel}.bin`, lp.noise(kernel, coords));
}

// The cases tests/suite/web_core.rs builds natively too.
const cases = {
  default48: { segments: 48 },
  other: { segments: 40, seed: 7, sea_level: 10, normals: "average", cloud_color: "#ddccbb", surface_intensity: 0.1 },
  ico: { segments: 20, sphere: "ico", octaves: "listing", altitude: 80 },
  // A drifting gas giant with storms, rings, a tilt and a turned sun: no water.
  worlds: { segments: 24, surface: "gas", gas_storms: 5, time: 3, rings: "on", axial_tilt: 25, sun_azimuth: 40 },
};
for (const [name, values] of Object.entries(cases)) {
  const planet = lp.build(values);
  const shells = name === "worlds" ? ["ground", "clouds", "atmosphere", "rings", "sun"] : ["ground", "water", "clouds", "atmosphere", "sun"];
  assert.deepEqual(Object.keys(planet), shells);
  for (const [shell, m] of Object.entries(planet)) {
    assert.ok(m.positions instanceof Float32Array && m.indices instanceof Uint32Array);
    assert.equal(m.positions.length, m.normals.length);
    for (const attr of ["positions", "normals", "indices"]) await bin(`${name}_${shell}_${attr}.bin`, m[attr]);
  }
  await writeFile(path.join(out, `${name}.glb`), lp.exportGlb(values, name === "other" ? "viewer" : undefined));
  await writeFile(path.join(out, `${name}.usdc`), lp.exportUsd(values));
  await writeFile(path.join(out, `${name}.toml`), lp.toml(values));
}
const f = lp.frame({ segments: 24, time: 1.5 }, 3, 8);
assert.deepEqual(Object.keys(f), lp.animated());
for (const shell of lp.animated()) await bin(`frame_${shell}_positions.bin`, f[shell].positions);
// The model's shapes: each mesh named, texture coordinates where the sphere has them,
// shells by name in the order named, the maps `--texture` writes.
const named = lp.build({ segments: 16 }, ["water", "ground"]);
assert.deepEqual(Object.keys(named), ["water", "ground"]);
assert.equal(named.ground.name, "ground");
assert.equal(named.ground.texcoords.length, (named.ground.positions.length / 3) * 2);
assert.equal(lp.build({ segments: 16, sphere: "ico" }, ["ground"]).ground.texcoords, undefined);
assert.deepEqual(lp.shells(), ["ground", "water", "clouds", "atmosphere", "rings", "sun"]);
assert.throws(() => lp.build({}, ["moon"]), /`shells`/);
assert.deepEqual(Object.keys(lp.build({ segments: 8, water: "off", clouds: "off" })), ["ground", "atmosphere", "sun"]);
assert.deepEqual(Object.keys(lp.build({ segments: 8, rings: "on" })), ["ground", "water", "clouds", "atmosphere", "rings", "sun"]);
assert.deepEqual(Object.keys(lp.frame({ segments: 8, clouds: "off" }, 1)), ["water"]);
const [color, normal] = lp.bake({ segments: 24 }, 64);
await writeFile(path.join(out, "bake_color.png"), color);
await writeFile(path.join(out, "bake_normal.png"), normal);
// The night lights' map, as the exports' ground_emissive.png holds it.
const night = lp.nightTexture({ segments: 24, night_lights: 2, night_light_density: 1, sea_level: -10 }, 64);
assert.equal(night.length, 64 * 32 * 3);
await writeFile(path.join(out, "night.bin"), night);
// The texture maps, each file's samples as a typed array (their bytes little-endian), and
// maps.json's contents.
for (const [name, args] of [
  ["equirect", [{ segments: 24, night_lights: 2 }, 64, "equirect", undefined, true]],
  ["cube", [{ segments: 24 }, 16, "cube"]],
]) {
  const [arrays, side] = lp.maps(...args);
  assert.deepEqual(Object.keys(arrays).sort(), side.files.map((f) => f.file.replace(/\.[a-z]+$/, "")).sort());
  for (const [stem, a] of Object.entries(arrays)) {
    await writeFile(path.join(out, `maps_${name}_${stem}.bin`), new Uint8Array(a.buffer, a.byteOffset, a.byteLength));
  }
  await writeFile(path.join(out, `maps_${name}.json`), JSON.stringify(side));
}
assert.throws(() => lp.maps({}, 64, "cube", ["normal_tangent"]), /use --layout equirect/);

// The table's refusals, as Errors with the CLI's message; the module keeps working after them.
const refused = {};
for (const [key, value] of [
  ["surface_intensity", 0.10000001],
  ["altitude", "high"],
  ["altitude", true],
  ["altitud", 3],
  ["segments", 2],
  ["cloud_color", "#fff"],
  ["sphere", "cube"],
]) {
  assert.throws(() => lp.params({ [key]: value }), (err) => {
    assert.ok(err instanceof Error, `${key}: an Error`);
    refused[`${key}=${value}`] = err.message;
    return true;
  });
}
assert.throws(() => lp.frame({}, 1, 0), Error);
// An omitted fps is defaultFps(), the CLI's default (report.json, checked against Rust).
assert.deepStrictEqual(lp.frame({ segments: 12 }, 2).clouds.positions, lp.frame({ segments: 12 }, 2, lp.defaultFps()).clouds.positions);
assert.throws(() => lp.build([1, 2]), /an object of parameters/);
// At the bounds, as written.
for (const s of lp.specs().filter((s) => s.min !== null && s.key !== "segments")) {
  assert.equal(Math.fround(lp.params({ [s.key]: s.max })[s.key]), Math.fround(s.max), s.key);
  assert.equal(Math.fround(lp.params({ [s.key]: s.min })[s.key]), Math.fround(s.min), s.key);
}
const p = lp.params({ seed: 7 });
assert.equal(p.seed, 7);
assert.equal(p.sphere, "uv");
await writeFile(path.join(out, "report.json"), JSON.stringify({ isa: lp.isa(), default_fps: lp.defaultFps(), refused, specs: lp.specs().length }));
console.log(`web_core.mjs: ${lp.isa()}, ${Object.keys(cases).length} planets, ${Object.keys(refused).length} refusals`);
