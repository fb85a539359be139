"""`Params(KEYWORDS)` must raise ValueError; prints its message (tests/suite/python.rs
compares it with the CLI's). KEYWORDS as Python writes them, e.g. "sea_level='high'".

    python python_refuse.py KEYWORDS
"""

import sys

import little_planet as lp

try:
    eval(f"lp.Params({sys.argv[1]})", {"lp": lp})
except ValueError as e:
    print(e)
else:
    raise SystemExit(f"accepted: {sys.argv[1]}")
