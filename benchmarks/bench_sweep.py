"""Sweep throughput with --jobs 1 and 2, the parallel efficiency, and the fixed cost per point.

Each repeat runs the same grid (default 4 x 3 points over the paper's range, to ε = 0.3) into a
fresh database, once with one job (in process) and once with two (a spawn process pool),
interleaved so that machine noise hits both alike.  Reports medians.

Fixed cost per point = what a point costs beyond its simulation loop (``simulate``'s own
wall time, stored per row): model build, classification, elastica and linear theory, the
database commit, and for the pool its share of the worker start-up and of the idle tail.

The hardware ceiling: the same simulate() in two plain processes at once, against one alone.
Two busy cores of this VM run each simulation slower than one busy core does (shared caches
and clocks); no executor can beat that, so the efficiency is also given against it.

    python benchmarks/bench_sweep.py --repeats 3
"""

from __future__ import annotations

import argparse
import multiprocessing
import sqlite3
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from mjsnap.batch.grid import SweepGrid
from mjsnap.batch.sweep import execute_sweep
from mjsnap.params import RunParams
from mjsnap.scenario import PAPER_PHI_RANGE, PAPER_PSI_RANGE, Opening


def one_sweep(grid: SweepGrid, jobs: int, folder: Path) -> tuple[float, float, int]:
    """(wall time, summed simulate() time, points) of a sweep into a new database."""
    db = folder / f"jobs{jobs}-{time.monotonic_ns()}.db"
    started = time.perf_counter()
    _, outcome, _ = execute_sweep(grid, db, jobs=jobs)
    wall = time.perf_counter() - started
    with sqlite3.connect(db) as connection:
        simulated = connection.execute("SELECT sum(wall_s) FROM points").fetchone()[0]
    return wall, simulated, outcome.ran


def _simulate_wall(_: int) -> float:
    from mjsnap.engines.mujoco.loop import simulate

    return simulate(RunParams.of(Opening.from_over_pi(0.75, 0.15))).wall_time


def hardware_ceiling(repeats: int) -> tuple[float, float]:
    """Median simulate() wall time with one process busy, and with two at once."""
    context = multiprocessing.get_context("spawn")
    with context.Pool(1) as pool:
        alone = pool.map(_simulate_wall, range(repeats + 1))[1:]
    with context.Pool(2) as pool:
        together = pool.map(_simulate_wall, range(2 * repeats + 2), chunksize=1)[2:]
    return statistics.median(alone), statistics.median(together)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--phi", type=int, default=8, help="Φ̃ values (default 8)")
    parser.add_argument("--psi", type=int, default=5, help="Ψ̃ values (default 5)")
    args = parser.parse_args()
    grid = SweepGrid(tuple(np.linspace(*PAPER_PHI_RANGE, args.phi)), tuple(np.linspace(*PAPER_PSI_RANGE, args.psi)),
                     (0.2,), (0.2,), RunParams.of(Opening.from_over_pi(0.75, 0.15)))
    samples = {1: [], 2: []}
    with tempfile.TemporaryDirectory() as folder:
        for _ in range(args.repeats):
            for jobs in (1, 2):
                samples[jobs].append(one_sweep(grid, jobs, Path(folder)))
    points = samples[1][0][2]
    rate = {j: statistics.median(60 * n / wall for wall, _, n in s) for j, s in samples.items()}
    print(f"sweep of {points} points to eps = 0.3, median of {args.repeats} repeats:")
    for jobs in (1, 2):
        walls = [w for w, _, _ in samples[jobs]]
        overhead = statistics.median((jobs * w - sim) / n for w, sim, n in samples[jobs])
        per_run = statistics.median(sim / n for _, sim, n in samples[jobs])
        print(f"  --jobs {jobs}: {rate[jobs]:6.1f} runs/min  (wall {statistics.median(walls):.1f} s, "
              f"{min(walls):.1f}-{max(walls):.1f}); simulate() {per_run:.3f} s/run, fixed cost "
              f"{overhead:.3f} s/point = {100 * overhead / per_run:.1f} % of a run")
    efficiency = rate[2] / (2 * rate[1])
    alone, together = hardware_ceiling(args.repeats)
    ceiling = alone / together
    print(f"  parallel efficiency on 2 cores: {100 * efficiency:.0f} %")
    print(f"  hardware ceiling: one simulate() {alone:.3f} s alone, {together:.3f} s with both cores busy "
          f"(x{together / alone:.2f}); so at most {100 * ceiling:.0f} % efficiency; the sweep reaches "
          f"{100 * efficiency / ceiling:.0f} % of that")


if __name__ == "__main__":
    main()
