"""Two threads build at once; prints whether their builds overlapped in time (they cannot
while one of them holds the GIL) and how long each took."""

import threading
import time

import little_planet as lp

p = lp.Params(segments=384)
spans = []


def run():
    t0 = time.perf_counter()
    lp.build(p, ["ground"])
    spans.append((t0, time.perf_counter()))


threads = [threading.Thread(target=run) for _ in range(2)]
for t in threads:
    t.start()
for t in threads:
    t.join()
(a0, a1), (b0, b1) = spans
print(max(a0, b0) < min(a1, b1), a1 - a0, b1 - b0)
