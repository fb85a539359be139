# The ready-built files of src/python/dist.sh, each built and tested on its own platform:
# a wheel per platform (abi3: Python 3.11 and later), installed into that runner's Python
# and tested; the Blender extensions (Blender's builder, --split-platforms) and legacy
# add-ons made from them; each platform's extension installed into a real Blender 4.5
# (PyPI's bpy) with the planet added; on a tag, everything attached to the release.
name: release

on:
  push:
    tags: ["v*"]
  workflow_dispatch:

permissions:
  contents: read

jobs:
  wheels:
    strategy:
      fail-fast: false
      matrix:
        include:
          - { os: ubuntu-latest, target: x86_64-unknown-linux-gnu, manylinux: "2014" }
          - { os: ubuntu-latest, target: aarch64-unknown-linux-gnu, manylinux: "2014" }
          - { os: windows-latest, target: x86_64-pc-windows-msvc }
          - { os: macos-13, target: x86_64-apple-darwin }
          - { os: macos-14, target: aarch64-apple-darwin }
    runs-on: ${{ matrix.os }}
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - uses: PyO3/maturin-action@v1
        with:
          target: ${{ matrix.target }}
          manylinux: ${{ matrix.manylinux || 'auto' }}
          args: --release --out out/dist
      - uses: actions/upload-artifact@v4
        with:
          name: wheel-${{ matrix.target }}
          path: out/dist/*.whl
      # The wheel in this runner's Python (not for the cross-built aarch64 one: the
      # addons job checks its binary, and src/python/dist.sh runs it under qemu).
      - name: Python tests
        if: matrix.target != 'aarch64-unknown-linux-gnu'
        shell: bash
        run: |
          python -m pip install numpy
          python -m pip install --no-index --find-links out/dist little-planet
          cd tests/tools
          python python_bounds.py
          python wheel_planet.py "$RUNNER_TEMP/planet.bin"

  addons:
    needs: wheels
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - uses: actions/download-artifact@v4
        with:
          pattern: wheel-*
          path: out/dist
          merge-multiple: true
      - name: Check every binary (format, architecture, exports, libraries)
        run: |
          rustup component add llvm-tools
          python src/python/dist.py check out/dist --llvm "$(rustc --print sysroot)/lib/rustlib/x86_64-unknown-linux-gnu/bin"
      - name: Blender extensions and legacy add-ons
        run: |
          python -m pip install bpy==4.5.17
          python src/python/dist.py addons out/dist --builder "$(python -c 'import bpy, os; print(os.path.join(bpy.utils.system_resource("SCRIPTS"), "addons_core/bl_pkg/cli/blender_ext.py"))')"
      - uses: actions/upload-artifact@v4
        with:
          name: addons
          path: out/dist/*.zip

  blender:
    needs: addons
    strategy:
      fail-fast: false
      matrix:
        include:
          - { os: ubuntu-latest, platform: linux_x64 }
          - { os: windows-latest, platform: windows_x64 }
          - { os: macos-13, platform: macos_x64 }
          - { os: macos-14, platform: macos_arm64 }
    runs-on: ${{ matrix.os }}
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - uses: actions/download-artifact@v4
        with:
          name: addons
          path: out/dist
      - name: The extension in Blender 4.5
        shell: bash
        run: |
          python -m pip install bpy==4.5.17
          python tests/tools/extension_install.py out/dist/little_planet_blender-*-${{ matrix.platform }}.zip "$RUNNER_TEMP/blender-user"

  # The crate as crates.io would take it: its files only (Cargo.toml's `include`), built
  # from the packaged copy.
  crate:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - run: cargo package --locked
      - uses: actions/upload-artifact@v4
        with:
          name: crate
          path: target/package/*.crate

  release:
    if: startsWith(github.ref, 'refs/tags/')
    needs: [wheels, addons, blender, crate]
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
