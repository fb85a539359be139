#!/usr/bin/env bash
# The ready-built files for every desktop platform, built on this Linux machine into
# out/dist/ (README.md, "Install", says which file a user takes):
#   little_planet-VERSION-cp311-abi3-PLATFORM.whl       pip install (Python 3.11 and later)
#   little_planet_blender-VERSION-PLATFORM.zip           Blender 4.2+ extension, one per platform
#   little_planet_blender_legacy-VERSION-PLATFORM.zip    the add-on for Blender 3.x to 4.1
# for Linux x86-64 and aarch64 (manylinux2014), Windows x86-64 and macOS x86-64 and arm64.
# maturin builds the wheels (zig links Linux and macOS, MinGW links Windows; pyo3 writes
# Windows' python3.dll import library); Blender's own extension builder
# (`blender_ext.py build --split-platforms`) makes the extensions. Then it checks them:
# each binary's format, architecture, `PyInit__native` export and the libraries it links
# (src/python/dist.py check); the Linux extension installed into Blender 4.5 (the bpy
# wheel) with the planet added; the aarch64 wheel's planet under qemu-user, bit for bit
# against the x86-64 wheel's (tests/cross_aarch64_python.sh).
# Not part of tests/run.sh: five release builds of the core. The same files come from
# .github/workflows/release.yml on each platform's own runner.
#   bash src/python/dist.sh [TARGET...]    (default: all five)
set -euo pipefail
cd "$(dirname "$0")/../.."
source .ci/env.sh

all=(x86_64-unknown-linux-gnu aarch64-unknown-linux-gnu x86_64-pc-windows-gnu x86_64-apple-darwin aarch64-apple-darwin)
targets=("${@:-${all[@]}}")
out=out/dist

# The tools, where missing: rustup's targets and llvm-tools (llvm-readobj reads ELF, PE
# and Mach-O alike), MinGW, qemu-user, and maturin with zig in a venv of their own.
missing=()
command -v x86_64-w64-mingw32-gcc >/dev/null 2>&1 || missing+=(gcc-mingw-w64-x86-64)
command -v qemu-aarch64-static >/dev/null 2>&1 || missing+=(qemu-user-static)
lp_apt src/python/dist.sh "${missing[@]}"
installed=$(rustup target list --installed)
for t in "${targets[@]}"; do
  grep -qx "$t" <<<"$installed" || rustup target add "$t"
done
rustup component list --installed | grep -q '^llvm-tools' || rustup component add llvm-tools
target_dir=$(lp_target_dir)
tools="$target_dir/dist-tools"
if ! "$tools/bin/maturin" --version >/dev/null 2>&1 || ! "$tools/bin/python" -m ziglang version >/dev/null 2>&1; then
  python3 -m venv "$tools"
  "$tools/bin/pip" install -q --disable-pip-version-check "maturin==$LP_MATURIN" "ziglang==$LP_ZIGLANG"
fi
# Blender 4.5 as a module: its extension builder and the install test (the tests' venv).
lp_test_venv src/python/dist.sh

rm -rf "$out"
mkdir -p "$out"
for t in "${targets[@]}"; do
  case "$t" in
    *-linux-gnu) how=(--zig --compatibility manylinux2014) ;;
    *-apple-darwin) how=(--zig) ;;
    *-windows-gnu) how=() ;;
    *) echo "src/python/dist.sh: unknown target $t (known: ${all[*]})" >&2; exit 2 ;;
  esac
  echo "src/python/dist.sh: $t"
  case "$t" in
    x86_64-apple-darwin) export MACOSX_DEPLOYMENT_TARGET=10.12 ;;
    aarch64-apple-darwin) export MACOSX_DEPLOYMENT_TARGET=11.0 ;;
  esac
  PATH="$tools/bin:$PATH" maturin build --release --quiet --target "$t" "${how[@]}" --out "$out"
  unset MACOSX_DEPLOYMENT_TARGET
done

llvm_bin="$(rustc --print sysroot)/lib/rustlib/$(rustc -vV | sed -n 's/^host: //p')/bin"
python3 src/python/dist.py check "$out" --llvm "$llvm_bin"
"$target_dir/venv/bin/python" src/python/dist.py addons "$out" \
  --builder "$("$target_dir/venv/bin/python" -c 'import bpy, os; print(os.path.join(bpy.utils.system_resource("SCRIPTS"), "addons_core/bl_pkg/cli/blender_ext.py"))' | tail -n 1)"
if compgen -G "$out/little_planet_blender-*-linux_x64.zip" >/dev/null; then
  "$target_dir/venv/bin/python" tests/tools/extension_install.py "$out"/little_planet_blender-*-linux_x64.zip "$target_dir/extension-test"
fi
if compgen -G "$out/*manylinux*aarch64.whl" >/dev/null && compgen -G "$out/*manylinux*x86_64.whl" >/dev/null; then
  bash tests/cross_aarch64_python.sh "$out"/*manylinux*x86_64.whl "$out"/*manylinux*aarch64.whl
fi
ls -l "$out"
