# The ready-built files, as src/python/dist.sh builds and checks them (on Debian 12, as on
# the developers' machines: a wheel per platform, abi3 for Python 3.11 and later, linked by
# zig and MinGW; the Blender extensions by Blender's own builder, --split-platforms; the
# legacy add-ons), then each tested on its own platform: the wheel in that runner's
# Python, the extension in a real Blender 4.5 (PyPI's bpy) with the planet added. On a tag,
# everything is attached to the release.
name: release

on:
  push:
    tags: ["v*"]
  workflow_dispatch:

permissions:
  contents: read

jobs:
  dist:
    runs-on: ubuntu-latest
    container: debian:bookworm
    steps:
      - name: What a fresh Debian needs before dist.sh (which installs the rest)
        run: |
          apt-get update -qq
          apt-get install -y -qq --no-install-recommends ca-certificates curl git build-essential pkg-config python3 python3-venv
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
      - name: src/python/dist.sh (every platform's wheel, extension and legacy add-on, checked)
        run: bash src/python/dist.sh
      - uses: actions/upload-artifact@v4
        with:
          name: dist
          path: |
            out/dist/*.whl
            out/dist/*.zip

  wheels:
    needs: dist
    strategy:
      fail-fast: false
      matrix:
        # The cross-built aarch64 Linux wheel runs under qemu in dist.sh.
        os: [ubuntu-latest, windows-latest, macos-15-intel, macos-15]
    runs-on: ${{ matrix.os }}
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - uses: actions/download-artifact@v4
        with:
          name: dist
          path: out/dist
      - name: Python tests
        shell: bash
        run: |
          python -m pip install numpy
          python -m pip install --no-index --find-links out/dist little-planet
          cd tests/tools
          python python_bounds.py
          python wheel_planet.py "$RUNNER_TEMP/planet.bin"

  blender:
    needs: dist
    strategy:
      fail-fast: false
      matrix:
        include:
          - { os: ubuntu-latest, platform: linux_x64 }
          - { os: windows-latest, platform: windows_x64 }
          - { os: macos-15-intel, platform: macos_x64 }
          - { os: macos-15, platform: macos_arm64 }
    runs-on: ${{ matrix.os }}
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - uses: actions/download-artifact@v4
        with:
          name: dist
          path: out/dist
      - name: The extension in Blender 4.5
        shell: bash
        run: |
          source .ci/env.sh
          python -m pip install "bpy==$LP_BPY"
          python tests/tools/extension_install.py out/dist/little_planet_blender-*-${{ matrix.platform }}.zip "$RUNNER_TEMP/blender-user"

  # The crates as crates.io would take them: their files only (Cargo.toml's `include`),
  # each built from its packaged copy (the kernels' crate first: little-planet depends on it).
  crate:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - run: cargo package --locked -p little-planet-core -p little-planet
      - uses: actions/upload-artifact@v4
        with:
          name: crate
          path: target/package/*.crate

  release:
    if: startsWith(github.ref, 'refs/tags/')
    needs: [dist, wheels, blender, crate]
    runs-on: ubuntu-latest
    permissions:
      contents: write
    steps:
      - uses: actions/download-artifact@v4
        with:
          path: out/dist
          merge-multiple: true
      - uses: softprops/action-gh-release@v2
        with:
          files: |
            out/dist/*.whl
            out/dist/*.zip
            out/dist/*.crate
