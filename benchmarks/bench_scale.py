"""The cost of scale: one run against N, peak memory, and a phase diagram past one machine.

1. Cost per run against N = 20, 40, 80, 160 segments at (Φ̃, Ψ̃) = (0.75, 0.15), μ = 0.2, to
   ε = 0.3 (the time step is the shipped 0.002 for every N): steps per second, wall time per
   run (median of --repeats), and the exponent of wall ∝ N^p fitted over the four.
2. Peak resident memory (summed over a process and its children, sampled from /proc every
   20 ms): one `mjsnap run`, and an `mjsnap sweep --jobs 2` of 8 points.
3. A 100 x 100 phase diagram with 3 friction values (30,000 runs), estimated from the
   measured time per point and the measured 2-core efficiency: on one 2-core machine, on one
   16-core machine, and on a Dask cluster of 10 x 16 cores.  Then the same model predicts a
   real LocalCluster sweep of a smaller grid, which is run and timed.

    python benchmarks/bench_scale.py              # all three, ~4 min
    python benchmarks/bench_scale.py --part scaling
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

from mjsnap.engines.mujoco.loop import simulate
from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.params import RunParams
from mjsnap.scenario import Opening

SEGMENTS = (20, 40, 80, 160)


def scaling(repeats: int) -> float:
    print(f"cost per run against N, (0.75, 0.15), eps to 0.3, dt 0.002, median of {repeats}:")
    walls = []
    for n in SEGMENTS:
        params = RunParams.of(Opening.from_over_pi(0.75, 0.15), numerics=Numerics(segments=n))
        runs = [simulate(params) for _ in range(repeats)]
        wall = statistics.median(r.wall_time for r in runs)
        walls.append(wall)
        print(f"  N = {n:>3}: {wall:6.3f} s/run, {runs[0].steps / wall:8.0f} steps/s, "
              f"{1e6 * wall / runs[0].steps:6.1f} us/step, status {runs[0].status.value}")
    exponent = float(np.polyfit(np.log(SEGMENTS), np.log(walls), 1)[0])
    print(f"  wall ∝ N^{exponent:.2f} over N = 20-160 (from 80 to 160: N^{math.log(walls[3] / walls[2], 2):.2f})")
    return exponent


def _tree_rss(root: int) -> int:
    """Resident bytes of ``root`` and all its descendants, from /proc."""
    children: dict[int, list[int]] = {}
    rss: dict[int, int] = {}
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/stat") as handle:
                fields = handle.read().rsplit(")", 1)[1].split()
            children.setdefault(int(fields[1]), []).append(int(pid))
            rss[int(pid)] = int(fields[21]) * os.sysconf("SC_PAGE_SIZE")
        except (OSError, IndexError, ValueError):
            continue
    total, stack = 0, [root]
    while stack:
        pid = stack.pop()
        total += rss.get(pid, 0)
        stack.extend(children.get(pid, []))
    return total


def peak_memory(command: list[str]) -> tuple[float, float]:
    """(peak MB of the process tree, wall s) of a command."""
    started = time.perf_counter()
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    peak = 0
    while process.poll() is None:
        peak = max(peak, _tree_rss(process.pid))
        time.sleep(0.02)
    assert process.returncode == 0, command
    return peak / 2**20, time.perf_counter() - started


def memory() -> None:
    mjsnap = [sys.executable, "-m", "mjsnap.cli"]
    with tempfile.TemporaryDirectory() as folder:
        one, _ = peak_memory([*mjsnap, "run", "--phi", "0.75", "--psi", "0.15", "--out", f"{folder}/run", "--quiet"])
        sweep, _ = peak_memory([*mjsnap, "sweep", "--phi", "0.6:0.9:4", "--psi", "0.15,0.3", "--db", f"{folder}/s.db",
                                "--jobs", "2", "--quiet"])
    print(f"peak resident memory: one `mjsnap run` (with MCAP and figures) {one:.0f} MB; "
          f"`mjsnap sweep --jobs 2`, 8 points, coordinator + 2 workers: {sweep:.0f} MB")


def _timed_sweep(folder: str, grid: list[str], *extra: str) -> float:
    started = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "mjsnap.cli", "sweep", *grid, "--db", f"{folder}/{time.monotonic_ns()}.db",
                           "--quiet", *extra], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return time.perf_counter() - started


def cluster() -> None:
    grid = ["--phi", "0.55:0.9:6", "--psi", "0.1:0.35:5"]     # 30 points
    tiny = ["--phi", "0.7,0.75", "--psi", "0.15", "--eps-max", "0.001"]   # 2 points of no work: start-up only
    points = 30
    with tempfile.TemporaryDirectory() as folder:
        serial = _timed_sweep(folder, grid, "--jobs", "1")
        pool = _timed_sweep(folder, grid, "--jobs", "2")
        start_serial = _timed_sweep(folder, tiny, "--jobs", "1")
        start_pool = _timed_sweep(folder, tiny, "--jobs", "2")
        start_dask = _timed_sweep(folder, tiny, "--executor", "dask", "--jobs", "2")
        dask = _timed_sweep(folder, grid, "--executor", "dask", "--jobs", "2")
    per_point = (serial - start_serial) / points                  # one core, everything but start-up
    efficiency = points * per_point / (2 * (pool - start_pool))  # two busy cores against one
    predicted = start_dask + points * per_point / (2 * efficiency)
    print(f"time per point on one core {per_point:.3f} s; 2-core efficiency past start-up {100 * efficiency:.0f} %; "
          f"start-up: in process {start_serial:.1f} s, pool {start_pool:.1f} s, LocalCluster {start_dask:.1f} s")
    total = 100 * 100 * 3
    for label, cores in (("one 2-core machine", 2), ("one 16-core machine", 16), ("Dask, 10 x 16 cores", 160)):
        hours = total * per_point / (cores * efficiency) / 3600
        print(f"  100 x 100 x 3 = {total} runs on {label:<20}: {hours:6.2f} h  ({hours * 60:.0f} min)")
    print(f"  check: LocalCluster (2 workers), 30 points: predicted {predicted:.1f} s, measured {dask:.1f} s "
          f"({100 * (dask / predicted - 1):+.0f} %)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--part", choices=("scaling", "memory", "cluster", "all"), default="all")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    if args.part in ("scaling", "all"):
        scaling(args.repeats)
    if args.part in ("memory", "all"):
        memory()
    if args.part in ("cluster", "all"):
        cluster()


if __name__ == "__main__":
    main()
