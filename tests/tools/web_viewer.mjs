// The viewer in the browser as a user opens it: serves the site (out/web) on localhost and
// drives Debian's Chromium (playwright-core, software WebGL) through the cases that
// tests/suite/web_viewer.rs checks. Each case opens a link, waits for the planet, and
// writes into OUT: the 3D view's pixels (CASE.png, the view made square first), the files
// the page downloaded (CASE/...), and one JSON line on stdout with the page's status line,
// its console's errors and its timings.
//   node tests/tools/web_viewer.mjs SITE OUT '[{"name": "default", "link": "play=off",
//     "formats": ["glb", "glb:viewer", "usd", "obj"]}, ...]'
// formats: the exports to download (format:light for a glTF light; maps:LAYOUT for the
// texture maps' zip at 64). A case with "page"
// opens that page of this folder instead (three_module.html) and screenshots it.
import { chromium } from "playwright-core";
import { createServer } from "node:http";
import { readFile, mkdir } from "node:fs/promises";
import { join, extname, normalize } from "node:path";

const [site, out, json] = process.argv.slice(2);
const cases = JSON.parse(json);
const tools = new URL(".", import.meta.url).pathname;
const types = { ".html": "text/html", ".js": "text/javascript", ".wasm": "application/wasm" };
// The site at /, and this folder's three.js page and node_modules for the module's case.
const server = createServer(async (req, res) => {
  const path = normalize(decodeURIComponent(new URL(req.url, "http://x").pathname));
  const file = path === "/" ? join(site, "index.html")
    : path === "/three_module.html" || path.startsWith("/node_modules/") ? join(tools, path)
    : join(site, path);
  try {
    const body = await readFile(file);
    res.writeHead(200, { "Content-Type": types[extname(file)] ?? "application/octet-stream" });
    res.end(body);
  } catch {
    res.writeHead(404).end();
  }
});
await new Promise((ok) => server.listen(0, "127.0.0.1", ok));
const base = `http://127.0.0.1:${server.address().port}/`;

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  args: [
    "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--no-first-run", "--disable-quic",
  ],
});
const side = 320;


/// Waits until the page has drawn `n` more frames than `after`; the frame count.
async function frames(page, after, n) {
  await page.waitForFunction(([a, k]) => +(document.body.dataset.frames ?? 0) >= a + k, [after, n], { timeout: 60000 });
  return +(await page.evaluate(() => document.body.dataset.frames));
}
const view = async (page) => (await page.evaluate(() => document.body.dataset.view)).split(",").map(Number);

for (const { name, link, formats = [], page: other } of cases) {
  if (other) {
    // A page of its own (the three.js page): drawn once, its title says when.
    const context = await browser.newContext({ viewport: { width: side, height: side } });
    const page = await context.newPage();
    const errors = [];
    page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
    page.on("pageerror", (e) => errors.push(String(e)));
    await page.goto(base + other);
    await page.waitForFunction(() => document.title !== "", null, { timeout: 60000 });
    await page.screenshot({ path: join(out, `${name}.png`) });
    const title = await page.title();
    const buildMs = +(await page.evaluate(() => document.body.dataset.buildMs));
    console.log(JSON.stringify({ name, title, buildMs, errors }));
    await context.close();
    continue;
  }
  const context = await browser.newContext({ acceptDownloads: true, viewport: { width: 400 + side, height: side + 40 } });
  const page = await context.newPage();
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(base + (link ? `#${link}` : ""));
  let drawn = await frames(page, 0, 1);
  // From the page's start (navigation) to the module loaded, and to the first planet drawn.
  const firstMs = +(await page.evaluate(() => document.body.dataset.firstMs));
  const loadedMs = await page.evaluate(() => window.littlePlanet?.loadedMs);
  // The 3D view made square: the viewport's width follows the view's height.
  for (let i = 0; i < 4; i++) {
    const [, , w, h] = await view(page);
    if (Math.abs(w - h) < 0.5) break;
    const vp = page.viewportSize();
    await page.setViewportSize({ width: Math.round(vp.width + h - w), height: vp.height });
    drawn = await frames(page, drawn, 3);
  }
  drawn = await frames(page, drawn, 3);
  const [x, y, w, h] = await view(page);
  const box = await page.locator("canvas").boundingBox();
  await page.screenshot({ path: join(out, `${name}.png`), clip: { x: box.x + x, y: box.y + y, width: w, height: h } });
  await page.screenshot({ path: join(out, `${name}-page.png`) });
  if (!link.includes("play=off")) {
    // Playing: the water and clouds of later frames, built in the page.
    drawn = await frames(page, drawn, 4);
    await page.screenshot({ path: join(out, `${name}-later.png`), clip: { x: box.x + x, y: box.y + y, width: w, height: h } });
  }
  const result = { name, firstMs, loadedMs, view: [x, y, w, h], frames: drawn };
  result.status = await page.locator("#status").textContent();
  result.hash = await page.evaluate(() => location.hash);
  result.updateMs = +(await page.evaluate(() => document.body.dataset.updateMs));
  result.groundMs = +(await page.evaluate(() => document.body.dataset.groundMs));

  // Exports, as the panel's button makes them: each file the command line writes, downloaded.
  const dir = join(out, name);
  await mkdir(dir, { recursive: true });
  result.downloads = {};
  for (const f of formats) {
    const [format, light] = f.split(":");
    const sub = join(dir, f.replace(":", "-"));
    await mkdir(sub, { recursive: true });
    const names = [];
    const want = { glb: 2, usd: 2, obj: 9, maps: 1 }[format];
    const got = new Promise((ok) => {
      const on = async (d) => {
        await d.saveAs(join(sub, d.suggestedFilename()));
        names.push(d.suggestedFilename());
        if (names.length === want) { page.off("download", on); ok(); }
      };
      page.on("download", on);
    });
    if (format === "maps") {
      await page.evaluate((layout) => window.littlePlanet.downloadMaps(layout, 64), light);
    } else {
      await page.evaluate(([fm, l]) => window.littlePlanet.download(fm, l), [format, light ?? null]);
    }
    await Promise.race([got, page.waitForTimeout(60000)]);
    result.downloads[f] = names.sort();
  }

  // A panel's edit, as the viewer takes it (the W key: the wireframe), changes the picture.
  if (name === "default") {
    await page.mouse.click(box.x + x + w / 2, box.y + y + h / 2);
    await page.keyboard.press("w");
    drawn = await frames(page, drawn, 3);
    await page.screenshot({ path: join(out, `${name}-wire.png`), clip: { x: box.x + x, y: box.y + y, width: w, height: h } });
    await page.keyboard.press("w");
    drawn = await frames(page, +(await page.evaluate(() => document.body.dataset.frames)), 2);
    // An edit through the link (a new seed): rebuilt and drawn, timed by the viewer from
    // the frame that took it to the end of the frame that drew the new ground.
    await page.evaluate(() => window.littlePlanet.openLink("#seed=8&play=off"));
    await page.waitForFunction(() => document.body.dataset.seed === "8", null, { timeout: 60000 });
    drawn = await frames(page, +(await page.evaluate(() => document.body.dataset.frames)), 2);
    result.editMs = +(await page.evaluate(() => document.body.dataset.editMs));
    result.editHash = await page.evaluate(() => location.hash);
    result.groundMs = +(await page.evaluate(() => document.body.dataset.groundMs));
  }
  // A planet.toml picked in the page's file input sets the panel (seed 11).
  if (name === "other") {
    await page.setInputFiles("#toml-input", { name: "planet.toml", mimeType: "text/plain", buffer: Buffer.from("seed = 11\nsea_level = 5\n") });
    await page.waitForFunction(() => document.body.dataset.seed === "11", null, { timeout: 60000 });
    drawn = await frames(page, +(await page.evaluate(() => document.body.dataset.frames)), 1);
    result.loaded = { hash: await page.evaluate(() => location.hash), status: await page.locator("#status").textContent() };
  }
  // The page still draws after whatever the case did.
  result.alive = (await frames(page, drawn, 2)) > drawn;
  result.errors = [...errors];
  // A lost GPU context says so on the page (WebGL2's; null where the page runs on WebGPU).
  if (name === "refused") {
    result.lost = await page.evaluate(async () => {
      const gl = document.querySelector("canvas").getContext("webgl2");
      const ext = gl && gl.getExtension("WEBGL_lose_context");
      if (!ext) return null;
      ext.loseContext();
      await new Promise((ok) => setTimeout(ok, 500));
      return document.getElementById("status").textContent;
    });
  }
  console.log(JSON.stringify(result));
  await context.close();
}
await browser.close();
server.close();
