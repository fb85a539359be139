"""Runs tests/data/bad_calls.json's bad calls through the Python module and prints, as a
JSON list, each call's error message (tests/suite/bindings.rs compares them with
JavaScript's). A call that does not raise ValueError prints null in its place.
    python3 bad_calls.py TABLE.json OUT_DIR"""
import json
import sys

import numpy as np

import little_planet as lp


def num(x):
    return float(x) if isinstance(x, str) else x


def call(c, out):
    p = {k: num(v) if k != "cloud_color" and k != "sphere" else v for k, v in c["params"].items()}
    name = c["call"]
    if name == "frame":
        return lp.frame(p, num(c["frame"]), num(c["fps"]))
    if name == "frame_time":
        return lp.frame_time(p, num(c["frame"]), num(c["fps"]))
    if name == "build":
        return lp.build(p, c.get("shells"))
    if name == "noise":
        return lp.noise(c["kernel"], [np.array(a, dtype=np.float32) for a in c["coords"]])
    if name == "bake":
        return lp.bake(p, c["width"])
    if name == "night_texture":
        return lp.night_texture(p, c["width"])
    if name == "maps":
        return lp.maps(p, c.get("size", 64), c.get("layout", "equirect"), c.get("layers"))
    if name == "params":
        return lp.Params(**p)
    if name == "light":
        return lp.export(p, out=out, light=c["light"])
    raise SystemExit(f"unknown call {name}")


table, out = sys.argv[1], sys.argv[2]
messages = []
for c in json.load(open(table))["calls"]:
    try:
        call(c, out)
        messages.append(None)
    except ValueError as e:
        messages.append(str(e))
print(json.dumps(messages))
