// The core for JavaScript under Node, one thread (WebAssembly here has none): the noise
// kernels on planet bench's 65 536 samples, a water-and-clouds frame at 256 segments, and
// the whole planet at 256 and 1024; best of ROUNDS calls each, as one JSON line per row.
//   node tests/bench/web_core.mjs [PACKAGE_DIR=out/web/little-planet] [ROUNDS=10]
// Compare with RAYON_NUM_THREADS=1 LITTLE_PLANET_ISA=sse4.1 planet bench (PERFORMANCE.md).
import { readFile } from "node:fs/promises";
import path from "node:path";
import { pathToFileURL } from "node:url";

const dir = path.resolve(process.argv[2] ?? "out/web/little-planet");
const rounds = Number(process.argv[3] ?? 10);
const lp = await import(pathToFileURL(path.join(dir, "index.js")));
await lp.load(await readFile(path.join(dir, "little_planet_core_bg.wasm")));

const best = (f) => {
  let t = Infinity;
  for (let i = 0; i <= rounds; i++) {
    const s = performance.now();
    f();
    if (i > 0) t = Math.min(t, performance.now() - s);
  }
  return t;
};
const n = 65536;
let seed = 1;
const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648) * 60 - 30;
const coords = (d) => Array.from({ length: d }, () => Float32Array.from({ length: n }, random));
const rows = [];
for (const [kernel, d] of [["snoise3", 3], ["snoise4", 4]]) {
  const c = coords(d);
  rows.push({ row: kernel, ns_per_sample: (best(() => lp.noise(kernel, c)) * 1e6) / n });
}
rows.push({ row: "frame at 256 (water and clouds)", ms: best(() => lp.frame({ segments: 256 }, 1, 24)) });
for (const segments of [256, 1024]) {
  rows.push({ row: `build at ${segments} (every shell)`, ms: best(() => lp.build({ segments })) });
}
for (const r of rows) console.log(JSON.stringify({ isa: lp.isa(), ...r }));
