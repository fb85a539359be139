# On every push and pull request: the README's test command (tests/run.sh) on Debian 12,
# the machine the project is developed and tested on (its apt packages: Blender, Chromium,
# Mesa's lavapipe), and the core's tests without the GPU stack on Windows and macOS.
name: ci

on:
  push:
  pull_request:

permissions:
  contents: read

concurrency:
  group: ci-${{ github.ref }}
  cancel-in-progress: true

jobs:
  linux:
    runs-on: ubuntu-latest
    container: debian:bookworm
    timeout-minutes: 90
    steps:
      - name: What a fresh Debian needs before tests/run.sh (which installs the rest)
        run: |
          apt-get update -qq
          apt-get install -y -qq --no-install-recommends ca-certificates curl git build-essential pkg-config python3 python3-venv
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
        with:
          components: rustfmt, clippy
          targets: wasm32-unknown-unknown
      - uses: Swatinem/rust-cache@v2
      - name: tests/run.sh
        run: bash tests/run.sh
        env:
          CI: "true"

  core:
    strategy:
      fail-fast: false
      matrix:
        os: [windows-latest, macos-15, macos-15-intel]
    runs-on: ${{ matrix.os }}
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
      - uses: Swatinem/rust-cache@v2
      # The kernels, the parameters, the shells and every exporter, without the GPU stack;
      # the tests that need an outside program (Blender, Chromium, node) say so and skip.
      - name: The core's tests
        run: cargo test --release --locked --no-default-features --features cli
