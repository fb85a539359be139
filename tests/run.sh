#!/usr/bin/env bash
# The project's test command (README.md): installs what the tests need when it is missing,
# then runs cargo fmt --check, cargo clippy (warnings are errors) with and without the GPU
# stack (--no-default-features: the core must build alone), cargo doc (warnings are
# errors), and every test.
# Everything builds in the release profile, the same one `cargo run --release` uses, so
# one build serves the tests, the exports and the benchmarks.
set -euo pipefail
cd "$(dirname "$0")/.."
source .ci/env.sh

missing=()
command -v blender >/dev/null 2>&1 || missing+=(blender)
/usr/bin/python3 -c "import numpy" >/dev/null 2>&1 || missing+=(python3-numpy)
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)
# The renderer's tests: Mesa's software Vulkan (lavapipe) and the Vulkan loader, and Xvfb
# (with xauth, which xvfb-run needs) for the viewer window.
ls /usr/share/vulkan/icd.d/lvp_icd*.json >/dev/null 2>&1 || missing+=(mesa-vulkan-drivers)
ldconfig -p 2>/dev/null | grep -c libvulkan.so.1 >/dev/null || missing+=(libvulkan1)
command -v xvfb-run >/dev/null 2>&1 || missing+=(xvfb)
command -v xauth >/dev/null 2>&1 || missing+=(xauth)
# The web tests: headless Chromium with software WebGL (three.js and playwright-core, which
# drives it without downloading a browser of its own, come from npm, below).
command -v chromium >/dev/null 2>&1 || missing+=(chromium)
lp_apt tests/run.sh "${missing[@]}"
for component in rustfmt clippy; do
  rustup component list --installed 2>/dev/null | grep -q "^$component" || rustup component add "$component"
done
if [ ! -d tests/tools/node_modules/gltf-validator ] || [ ! -d tests/tools/node_modules/three ] \
  || [ ! -d tests/tools/node_modules/playwright-core ]; then
  echo "tests/run.sh: installing the glTF-Validator, three.js and playwright-core (npm ci --prefix tests/tools)"
  npm ci --prefix tests/tools --no-audit --no-fund --loglevel=error
fi

# The USD tests and the workflows' check: Pixar's library (usd-core, for its validators),
# Blender 4.5 as a Python module (bpy, for its USD importer, which Debian's Blender 3.4 is
# built without) and check-jsonschema, in one Python 3.11 venv under the target directory.
lp_test_venv tests/run.sh

# Mesa's window-system probing wants a runtime folder; give it one when the session has none.
if [ -z "${XDG_RUNTIME_DIR:-}" ] || [ ! -d "${XDG_RUNTIME_DIR}" ]; then
  export XDG_RUNTIME_DIR="${TMPDIR:-/tmp}/little-planet-xdg-$(id -u)"
  mkdir -p -m 700 "$XDG_RUNTIME_DIR"
fi

# Every tool the tests use is installed above: here none may be skipped (tests/suite/tools.rs).
export LITTLE_PLANET_REQUIRE_TOOLS=1

cargo fmt --check
cargo clippy --release --all-targets -- -D warnings
# The core alone, without the GPU stack: every target must compile, and lint clean, on its
# own. Its tests are the same code as in the run below, which runs them (with the GPU stack
# beside them), so a second build and run of everything would test nothing more.
cargo clippy --release --no-default-features --features cli --all-targets -- -D warnings
# The Python module (feature `python`) lints clean too.
cargo clippy --release --no-default-features --features python --lib -- -D warnings
# The library's documentation builds without a warning (broken or private links).
RUSTDOCFLAGS="-D warnings" cargo doc --release --no-deps --quiet
# The Python package and the Blender add-on that tests/suite/python.rs and
# blender_addon.rs use (target/python, out/little_planet_blender.zip).
bash src/python/build.sh
# The site (out/web: the viewer's page, and the core for JavaScript in out/web/little-planet)
# that tests/suite/web_viewer.rs opens in Chromium and web_core.rs runs under Node; its
# crates lint clean for wasm32 too.
bash src/web/build.sh
for crate in little-planet-web little-planet-viewer; do
  CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="-C target-feature=+simd128" \
    cargo clippy --release -p "$crate" --target wasm32-unknown-unknown -- -D warnings
done
cargo test --release
