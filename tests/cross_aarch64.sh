#!/usr/bin/env bash
# The NEON path on this x86-64 machine: builds the noise and shell tests and the planet
# binary for aarch64, runs them under qemu-user, and checks that the default export is
# byte-identical to the native one. It builds the core only (--no-default-features --features cli: no
# wgpu, winit or egui). Not part of tests/run.sh (a second build of the core's
# dependencies for aarch64); run it after changing the noise kernels:
#   bash tests/cross_aarch64.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source .ci/env.sh
target=aarch64-unknown-linux-gnu
missing=()
command -v qemu-aarch64-static >/dev/null 2>&1 || missing+=(qemu-user-static)
command -v aarch64-linux-gnu-gcc >/dev/null 2>&1 || missing+=(gcc-aarch64-linux-gnu libc6-dev-arm64-cross)
lp_apt tests/cross_aarch64.sh "${missing[@]}"
rustup target list --installed | grep -qx "$target" || rustup target add "$target"

export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc
export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_RUNNER="qemu-aarch64-static -L /usr/aarch64-linux-gnu"
cargo test --release --no-default-features --features cli --target "$target" --test suite -- noise_batch:: noise_reference:: shells::
cargo build --release --no-default-features --features cli --target "$target" --bin planet
cargo build --release --bin planet

target_dir=$(lp_target_dir)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$target_dir/release/planet" export --quiet --out "$out/x86_64"
$CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_RUNNER "$target_dir/$target/release/planet" export --quiet --out "$out/aarch64"
if cmp "$out/x86_64/planet.glb" "$out/aarch64/planet.glb"; then
  echo "tests/cross_aarch64.sh: ok: the aarch64 (NEON) export is byte-identical to the x86-64 one"
else
  echo "tests/cross_aarch64.sh: the aarch64 export differs from the x86-64 one" >&2
  exit 1
fi
