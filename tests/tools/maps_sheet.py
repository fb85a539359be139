"""README's picture of the maps: `planet maps --size 512 --out DIR` of the default planet,
eight layers side by side with their names, into OUT.png.

    target/venv/bin/python tests/tools/maps_sheet.py DIR tests/images/maps.png
"""

import json
import sys
from pathlib import Path

from PIL import Image, ImageDraw

folder, out = Path(sys.argv[1]), sys.argv[2]
side = json.loads((folder / "maps.json").read_text())
layers = ["height", "albedo", "normal", "normal_tangent", "roughness", "water", "clouds", "biome"]
tiles = []
for layer in layers:
    f = next(f for f in side["files"] if f["layer"] == layer)
    img = Image.open(folder / f["file"])
    if f["bits"] == 16:
        img = img.point(lambda v: v / 256).convert("L")
    if layer == "biome":  # ids 0..7, spread over the greys
        img = img.point(lambda v: v * 36)
    tiles.append((layer, img.convert("RGB")))
w, h = tiles[0][1].size
sheet = Image.new("RGB", (4 * w, 2 * h), "black")
draw = ImageDraw.Draw(sheet)
for k, (name, img) in enumerate(tiles):
    x, y = (k % 4) * w, (k // 4) * h
    sheet.paste(img, (x, y))
    draw.rectangle([x, y, x + 8 * len(name) + 8, y + 16], fill="black")
    draw.text((x + 4, y + 3), name, fill="white")
sheet.save(out, optimize=True)
