#!/usr/bin/env bash
# Builds, from this checkout and with cargo alone (no pip, no maturin):
#   target/python/little_planet/     the Python package (PYTHONPATH=target/python; under
#                                    CARGO_TARGET_DIR where that is set)
#   out/little_planet_blender.zip    the Blender add-on, the package inside it
# README.md, "Live in Blender", installs the zip. `pip install .` builds the same
# package as a wheel with maturin instead.
set -euo pipefail
cd "$(dirname "$0")/../.."
# The library cargo just built, wherever CARGO_TARGET_DIR or .cargo/config puts it: the
# artifact path cargo prints, not a guess at target/.
native=$(cargo rustc --release --lib --no-default-features --features python --crate-type cdylib \
  --quiet --message-format=json-render-diagnostics | python3 -c '
import json, sys
found = []
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m["target"]["name"] == "little_planet":
        found = [f for f in m["filenames"] if f.endswith((".so", ".dylib", ".dll", ".pyd"))]
if not found:
    sys.exit("src/python/build.sh: cargo built no library for the Python module")
print(found[0])
')
read -r target_dir version < <(cargo metadata --format-version 1 --no-deps | python3 -c '
import json, sys
m = json.load(sys.stdin)
print(m["target_directory"], next(p["version"] for p in m["packages"] if p["name"] == "little-planet"))')
pkg="$target_dir/python/little_planet"
rm -rf "$target_dir/python"
mkdir -p "$pkg"
cp src/python/little_planet/__init__.py src/python/little_planet/__init__.pyi \
  src/python/little_planet/py.typed "$pkg/"
cp "$native" "$pkg/_native.abi3.so"
# The add-on: its folder src/blender (the add-on, the scene builder and mesh writer that
# `--format blend` embeds too, the manifest) and the package, in one folder
# `little_planet_blender` (a legacy add-on for Blender 3.4, an extension with
# blender_manifest.toml for 4.2 and later). src/python/dist.sh makes both for every platform.
mkdir -p out
python3 src/python/dist.py zip "$pkg" out/little_planet_blender.zip --version "$version"
echo "built $pkg and out/little_planet_blender.zip"
