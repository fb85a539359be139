"""Reads the maps of `planet maps` (in the folder argv[1], made with `--size argv[2]
--layout argv[3]`, and `--float32` where argv[4] is "float32") with Pillow, at the bit
depth maps.json declares, and checks that `little_planet.maps` gives the same samples as
numpy arrays. Prints one line per file."""

import json
import sys
from pathlib import Path

import numpy as np
from PIL import Image

import little_planet as lp

folder, size, layout = Path(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
float32 = len(sys.argv) > 4 and sys.argv[4] == "float32"
side = json.loads((folder / "maps.json").read_text())
params = lp.Params.from_toml(folder / "planet.toml")
layers = sorted({f["layer"] for f in side["files"]})
arrays, side_py = lp.maps(params, size, layout, layers, float32)
assert side_py["files"] == side["files"], "the binding's sidecar is the file's"
assert sorted(arrays) == sorted(Path(f["file"]).stem for f in side["files"]), sorted(arrays)

# The mode Pillow gives each declared (bits, channels).
modes = {(8, 1): "L", (8, 3): "RGB", (16, 1): "I;16", (32, 1): "F"}
for f in side["files"]:
    with Image.open(folder / f["file"]) as img:
        want = modes[(f["bits"], f["channels"])]
        assert img.mode == want, (f["file"], img.mode, want)
        assert img.size == (f["width"], f["height"]), (f["file"], img.size)
        pixels = np.array(img)
    a = arrays[Path(f["file"]).stem]
    assert a.shape == pixels.shape, (f["file"], a.shape, pixels.shape)
    assert a.dtype == {8: np.uint8, 16: np.uint16, 32: np.float32}[f["bits"]], a.dtype
    assert np.array_equal(a, pixels.astype(a.dtype)), f["file"]
    if f["bits"] == 16:
        # The declared decoding spans the samples' range.
        values = f["offset"] + f["scale"] * a.astype(np.float64) / 65535
        print(f["file"], img.mode, a.shape, "decodes to", round(values.min(), 3), "..", round(values.max(), 3))
    else:
        print(f["file"], img.mode, a.shape)
print("ok", len(side["files"]))
