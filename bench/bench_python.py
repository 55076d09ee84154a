#!/usr/bin/python3
"""Python-side benchmarks of the package (issue 15), reported, not asserted:

1. per-call overhead: η of Lucy 2D at 1000 temperatures (0.01 … 10, one shared table, threads=1)
   through ktc.transport, against the same C++ call (build/bench/ktc-bench-viscosity
   --benchmark_filter=BM_eta_lucy_1000T), best of 3 each;
2. the GIL released: two Python threads each computing η at 200 temperatures (threads=1) at the
   same time, against the two calls one after the other;
3. a tabulated potential: η at the 7 Table 4 temperatures from a 401-point table of Lucy's φ
   (ktc.tabulated_potential, built once) against the built-in Lucy (goal: within 2×).

    bench/bench_python.py [build-dir]
"""
import os
import re
import subprocess
import sys
import threading
import time

build = sys.argv[1] if len(sys.argv) > 1 else "build"
sys.path.insert(0, os.path.join(build, "python"))
import numpy as np  # noqa: E402

import ktc  # noqa: E402

ktc.set_cache_capacity(0)  # cold tables in every repetition (the cache is measured by bench_cache.cpp)
lucy = ktc.potential("lucy")
T = 0.01 * 1000.0 ** (np.arange(1000) / 999.0)


def best(f, n=3):
    out = []
    for _ in range(n):
        t0 = time.perf_counter()
        f()
        out.append(time.perf_counter() - t0)
    return min(out)


# This machine is shared and noisy: rounds alternate the Python call (mean of 4) and the C++
# benchmark (one repetition: the mean over the iterations Google Benchmark runs, about 4) and the
# median of the rounds' ratios is reported.
def mean(f, n=4):
    t0 = time.perf_counter()
    for _ in range(n):
        f()
    return (time.perf_counter() - t0) / n


def cpp_1000T():
    out = subprocess.run([os.path.join(build, "bench", "ktc-bench-viscosity"), "--benchmark_filter=BM_eta_lucy_1000T"],
                         capture_output=True, text=True, check=True).stdout
    m = re.search(r"BM_eta_lucy_1000T\S*\s+([0-9.]+) ms", out)
    return float(m.group(1)) / 1000 if m else float("nan")


rounds = []
for _ in range(5):
    py_t = mean(lambda: ktc.transport(lucy, T, threads=1))
    rounds.append((py_t / cpp_1000T(), py_t))
rounds.sort()
ratio, py = rounds[len(rounds) // 2]
cpp = py / ratio
print(f"eta at 1000 T: Python {py * 1000:.1f} ms, C++ {cpp * 1000:.1f} ms, Python/C++ = {ratio:.3f} "
      f"(median of 5 rounds; all: {', '.join(f'{r:.3f}' for r, _ in rounds)})")

T2 = T[::5]
one = best(lambda: (ktc.transport(lucy, T2, threads=1), ktc.transport(lucy, T2 * 1.01, threads=1)))


def two_threads():
    ts = [threading.Thread(target=ktc.transport, args=(lucy, T2 * f), kwargs={"threads": 1}) for f in (1.0, 1.01)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()


both = best(two_threads)
print(f"two eta calls: one after the other {one * 1000:.0f} ms, in two Python threads {both * 1000:.0f} ms, "
      f"ratio {both / one:.2f} (0.5 = the GIL fully released, on {os.cpu_count()} cores)")

r = np.linspace(0.0, 1.0, 401)
table = ktc.tabulated_potential(r, lucy.phi(r), dim=2)
T4 = [0.01, 0.03, 0.1, 0.3, 1, 3, 10]
tab = best(lambda: ktc.transport(table, T4, threads=1))
builtin = best(lambda: ktc.transport(lucy, T4, threads=1))
print(f"eta at Table 4's 7 T: tabulated Lucy (degree {table.info['chebyshev_degree']}) {tab * 1000:.1f} ms, "
      f"built-in {builtin * 1000:.1f} ms, ratio {tab / builtin:.2f} (goal <= 2)")
