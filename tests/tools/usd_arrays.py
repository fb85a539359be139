"""The arrays of .usdc files, read by Pixar's USD library (PyPI usd-core), hashed: for
tests/suite/paper_bytes.rs, which holds the paper's planet's USD arrays to stored hashes
while the parameter record (the layer's customData) may gain entries.

Usage: python usd_arrays.py FILE... Prints a JSON object: file -> the SHA-256 of every
attribute's value (its default and each time sample, in time order) of every prim, in
stage order, as raw little-endian bytes (text for tokens and strings).
"""

import hashlib
import json
import sys

import numpy as np
from pxr import Usd


def value_bytes(v):
    try:
        a = np.asarray(v)
        if a.dtype.kind in "biuf":
            return a.dtype.str.encode() + str(a.shape).encode() + a.tobytes()
    except (TypeError, ValueError):
        pass
    return repr(v).encode()


out = {}
for path in sys.argv[1:]:
    h = hashlib.sha256()
    stage = Usd.Stage.Open(path)
    for prim in stage.Traverse():
        for attr in prim.GetAttributes():
            h.update(f"{attr.GetPath()} {attr.GetTypeName()}\n".encode())
            if attr.HasAuthoredValue():
                h.update(b"default " + value_bytes(attr.Get()))
            for t in attr.GetTimeSamples():
                h.update(f"t{t} ".encode() + value_bytes(attr.Get(t)))
    out[path] = h.hexdigest()[:16]
print(json.dumps(out))
