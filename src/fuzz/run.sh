#!/usr/bin/env bash
# Fuzzes the parameter parsers with cargo fuzz (libFuzzer, nightly), each target for
# SECONDS (default 300), growing the corpus in tests/data/fuzz/TARGET, which CI replays
# (tests/suite/params_parse.rs). A crash's input lands in src/fuzz/artifacts/TARGET.
#   bash src/fuzz/run.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-300}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(toml_config set_assignment link_fragment)
rustup toolchain list | grep -q '^nightly' || rustup toolchain install nightly --profile minimal
command -v cargo-fuzz >/dev/null 2>&1 || cargo install cargo-fuzz --locked
for t in "${targets[@]}"; do
  mkdir -p "tests/data/fuzz/$t"
  echo "src/fuzz/run.sh: $t for ${seconds} s"
  cargo +nightly fuzz run --fuzz-dir src/fuzz "$t" "tests/data/fuzz/$t" -- \
    -max_total_time="$seconds" -max_len=4096
  # Keep the corpus small: the inputs that reach new coverage, nothing else.
  merged=$(mktemp -d)
  cargo +nightly fuzz run --fuzz-dir src/fuzz "$t" "$merged" "tests/data/fuzz/$t" -- -merge=1 2>/dev/null
  rm -rf "tests/data/fuzz/$t"
  mv "$merged" "tests/data/fuzz/$t"
done
