"""The Python module takes every bound of the parameter table as written, and refuses the
nearest value beyond it (the next float32, or the next whole number) with the table's
message; the planet builds at the bounds. Run by tests/suite/python.rs with the package on
PYTHONPATH; prints `RESULT <bounds checked>`.
"""

import numpy as np

import little_planet as lp



def rust(x):
    """A bound as the table's message writes it (Rust's shortest form of an f64)."""
    return str(int(x)) if float(x).is_integer() else repr(float(x))


checked = 0
for s in lp.specs():
    if s["min"] is None:
        continue
    for bound, outward in ((s["min"], -np.inf), (s["max"], np.inf)):
        if s["kind"] == "integer":
            bound = int(bound)
            beyond = bound + (1 if outward > 0 else -1)
            beyond = beyond if 0 <= beyond <= 2**32 - 1 else None
        else:
            beyond = float(np.nextafter(np.float32(bound), np.float32(outward)))
        got = getattr(lp.Params(**{s["key"]: bound}), s["key"])
        assert np.float32(got) == np.float32(bound), (s["key"], got, bound)
        checked += 1
        if beyond is None:
            continue
        try:
            lp.Params(**{s["key"]: beyond})
        except ValueError as e:
            want = f"parameter `{s['key']}` = `"
            allowed = f"is not allowed: expected {rust(s['min'])} to {rust(s['max'])}"
            assert str(e).startswith(want) and str(e).endswith(allowed), str(e)
        else:
            raise AssertionError(f"{s['key']} = {beyond!r} was taken")

# The smallest planet at every lower bound, and one at the upper bounds (a small sphere).
lows = {s["key"]: s["min"] for s in lp.specs() if s["min"] is not None}
highs = {s["key"]: s["max"] for s in lp.specs() if s["min"] is not None}
highs["segments"] = 8
for values in (lows, highs):
    planet = lp.build(lp.Params(**values))
    assert planet["ground"]["positions"].shape[0] > 0
print(f"RESULT {checked}")
