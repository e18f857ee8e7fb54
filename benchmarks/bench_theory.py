"""Theory speed: linear response on a 1000 × 1000 grid, and a 31-point elastica path to ε = 0.3.

Targets (issue 2): linear ≤ 1 s on one core; elastica path ≤ 100 ms.
Prints the median of several repeats; run as `python benchmarks/bench_theory.py`.
"""

import os
import statistics
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")  # one core
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from mjsnap.scenario import Opening  # noqa: E402
from mjsnap.theory.elastica import follow_path  # noqa: E402
from mjsnap.theory.linear import linear_response  # noqa: E402


def median_seconds(fn, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times), min(times), max(times)


def main():
    psi, phi = np.meshgrid(np.linspace(0.10, 0.35, 1000) * np.pi, np.linspace(0.55, 0.90, 1000) * np.pi)
    med, low, high = median_seconds(lambda: linear_response(psi, phi), 7)
    print(f"linear response, 1000x1000 grid: median {med:.3f} s (min {low:.3f}, max {high:.3f}; 7 runs; target <= 1 s)")
    for phi_t, psi_t in ((0.60, 0.15), (0.75, 0.15), (0.90, 0.35)):
        op = Opening(phi=np.pi * phi_t, psi=np.pi * psi_t)
        med, low, high = median_seconds(lambda: follow_path(op, 0.3, points=31), 15)
        print(f"elastica path, 31 points to eps=0.3 at (phi, psi)=({phi_t}, {psi_t}): median {med * 1e3:.1f} ms "
              f"(min {low * 1e3:.1f}, max {high * 1e3:.1f}; 15 runs; target <= 100 ms)")


if __name__ == "__main__":
    main()
