# The facts every script shares, sourced by tests/run.sh, src/python/build.sh and dist.sh,
# src/web/build.sh, src/fuzz/run.sh and tests/cross_aarch64*.sh (and read by
# .github/workflows): the pins of the tools they install, cargo's target directory, and
# how a missing Debian package or the test venv is installed. wasm-bindgen's pin is the
# crates' (src/web/Cargo.toml, Cargo.lock), which src/web/build.sh reads.
#   source "$(dirname "$0")/../.ci/env.sh"   (from a script one folder below the root)

# PyPI's tools, one pin each.
LP_BPY=4.5.17              # Blender 4.5 as a module: USD import, the extension builder
LP_USD_CORE=26.11          # Pixar's USD library and its validators
LP_CHECK_JSONSCHEMA=0.39.0 # the workflows' schema check (its GitHub schemas vendored)
LP_PILLOW=12.3.0           # a real reader of the texture maps' PNG and TIFF files
LP_MATURIN=1.16.0          # the wheels
LP_ZIGLANG=0.17.1          # the wheels' linker for Linux and macOS

# Cargo's target directory, wherever CARGO_TARGET_DIR or .cargo/config puts it.
lp_target_dir() {
  cargo metadata --format-version 1 --no-deps \
    | python3 -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])'
}

# lp_apt WHO PACKAGE...: installs the Debian packages given (apt-get update first), saying
# so as WHO; nothing when none is given.
lp_apt() {
  local who=$1
  shift
  [ $# -gt 0 ] || return 0
  echo "$who: installing $*"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "$@" >/dev/null
}

# lp_test_venv WHO: the tests' Python 3.11 venv, $target_dir/venv, with usd-core, bpy,
# check-jsonschema and Pillow at their pins (about 1 GB; pip's cache makes a second install
# quick).
lp_test_venv() {
  local venv
  venv="$(lp_target_dir)/venv"
  if "$venv/bin/python" -c "import pxr.UsdValidation, bpy, check_jsonschema" >/dev/null 2>&1; then
    "$venv/bin/python" -c "import PIL" >/dev/null 2>&1 \
      || "$venv/bin/pip" install -q --disable-pip-version-check "pillow==$LP_PILLOW"
    return 0
  fi
  local python311
  python311=$(command -v python3.11 || true)
  if [ -z "$python311" ]; then
    lp_apt "$1" python3.11 python3.11-venv
    python311=/usr/bin/python3.11
  fi
  echo "$1: installing usd-core, bpy and check-jsonschema into $venv"
  rm -rf "$venv"
  "$python311" -m venv "$venv"
  "$venv/bin/pip" install -q --disable-pip-version-check "usd-core==$LP_USD_CORE" \
    "bpy==$LP_BPY" "check-jsonschema==$LP_CHECK_JSONSCHEMA" "pillow==$LP_PILLOW"
}
