#!/usr/bin/env bash
# Builds the web from this checkout:
#   out/web/index.html       the viewer: `planet view` in the browser (src/web/viewer)
#   out/web/viewer/          its WebAssembly module and JavaScript
#   out/web/little-planet/   the planet's core for JavaScript, an npm package folder: the
#                            WebAssembly module (simd128), its ES module and typed index.d.ts
# Any static server serves the folder: python3 -m http.server -d out/web
# Installs the wasm32 target, and wasm-bindgen-cli pinned to the crate's version into the
# target directory, and binaryen's wasm-opt from npm (src/web/package.json), when they are
# missing.
#   bash src/web/build.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
target=wasm32-unknown-unknown
rustup target list --installed | grep -qx "$target" || rustup target add "$target"
meta=$(cargo metadata --format-version 1 --no-deps)
read -r target_dir version < <(python3 -c '
import json, sys
m = json.load(sys.stdin)
print(m["target_directory"], next(p["version"] for p in m["packages"] if p["name"] == "little-planet"))' <<<"$meta")
# The wasm-bindgen the crate is built with (Cargo.lock), whose cli must be the same version.
bindgen_version=$(python3 -c '
import tomllib
lock = tomllib.load(open("Cargo.lock", "rb"))
print(next(p["version"] for p in lock["package"] if p["name"] == "wasm-bindgen"))')
bindgen_root="$target_dir/wasm-bindgen-cli-$bindgen_version"
if [ ! -x "$bindgen_root/bin/wasm-bindgen" ]; then
  echo "src/web/build.sh: installing wasm-bindgen-cli $bindgen_version into $bindgen_root"
  cargo install wasm-bindgen-cli --version "$bindgen_version" --root "$bindgen_root" --quiet
fi

# The kernels' simd128 tier needs the feature at compile time: WebAssembly has no run-time
# detection. Every browser and Node 16.4+ run it.
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="-C target-feature=+simd128"
# Two builds: in one, cargo would unify the core's features with the viewer's (the GPU stack).
cargo build --release --locked -p little-planet-web --lib --target "$target" --quiet
cargo build --release --locked -p little-planet-viewer --lib --target "$target" --quiet
wasm="$target_dir/$target/release/little_planet_web.wasm"
viewer_wasm="$target_dir/$target/release/little_planet_viewer.wasm"

pkg=out/web/little-planet
rm -rf "$pkg.part"
mkdir -p "$pkg.part"
"$bindgen_root/bin/wasm-bindgen" "$wasm" --target web --out-dir "$pkg.part" --out-name little_planet_core
# binaryen's wasm-opt from npm (Debian's 108 mangles the reference types wasm-bindgen uses).
if [ ! -x src/web/node_modules/.bin/wasm-opt ]; then
  npm ci --prefix src/web --no-audit --no-fund --loglevel=error
fi
wasm_opt() {
  src/web/node_modules/.bin/wasm-opt -O3 --enable-simd --enable-bulk-memory \
    --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals \
    --enable-reference-types --enable-multivalue "$1" -o "$1"
}
bytes_bindgen=$(stat -c %s "$pkg.part/little_planet_core_bg.wasm")
wasm_opt "$pkg.part/little_planet_core_bg.wasm"
cp src/web/index.js "$pkg.part/"  # index.js and index.d.ts: written from src/calls.rs
cat > "$pkg.part/package.json" <<JSON
{
  "name": "little-planet",
  "version": "$version",
  "description": "The planet of \"My Little Planet\" as typed arrays and glTF/USD bytes, from WebAssembly",
  "type": "module",
  "main": "index.js",
  "types": "index.d.ts",
  "exports": { ".": { "types": "./index.d.ts", "default": "./index.js" }, "./little_planet_core_bg.wasm": "./little_planet_core_bg.wasm" },
  "files": ["index.js", "index.d.ts", "little_planet_core.js", "little_planet_core_bg.wasm"],
  "sideEffects": false
}
JSON
cp src/web/index.d.ts "$pkg.part/"
rm -f "$pkg.part/little_planet_core.d.ts" "$pkg.part/little_planet_core_bg.wasm.d.ts" "$pkg.part/.gitignore"
rm -rf "$pkg"
mv "$pkg.part" "$pkg"
size=$(stat -c %s "$pkg/little_planet_core_bg.wasm")
gz=$(gzip -9 -c "$pkg/little_planet_core_bg.wasm" | wc -c)
echo "src/web/build.sh: $pkg: the module $(stat -c %s "$wasm") bytes from cargo, $bytes_bindgen from wasm-bindgen, $size from wasm-opt, $gz gzipped"

# The viewer: the page and its module.
site=out/web
rm -rf "$site/viewer.part"
"$bindgen_root/bin/wasm-bindgen" "$viewer_wasm" --target web --no-typescript \
  --out-dir "$site/viewer.part" --out-name little_planet_viewer
viewer_bindgen=$(stat -c %s "$site/viewer.part/little_planet_viewer_bg.wasm")
wasm_opt "$site/viewer.part/little_planet_viewer_bg.wasm"
rm -f "$site/viewer.part/.gitignore"
rm -rf "$site/viewer"
mv "$site/viewer.part" "$site/viewer"
cp src/web/viewer/index.html "$site/index.html"
size=$(stat -c %s "$site/viewer/little_planet_viewer_bg.wasm")
gz=$(gzip -9 -c "$site/viewer/little_planet_viewer_bg.wasm" | wc -c)
echo "src/web/build.sh: $site/index.html: the viewer $(stat -c %s "$viewer_wasm") bytes from cargo, $viewer_bindgen from wasm-bindgen, $size from wasm-opt, $gz gzipped"
