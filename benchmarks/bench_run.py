"""Wall time of one run at the shipped defaults, where the time goes, and the cost of MCAP logging.

    python benchmarks/bench_run.py [--repeats 7]

Prints medians over the repeats (these machines are noisy).  Targets (issue 3, 4):
one run to eps = 0.3 <= 1 s on one core (0.5 s goal); MCAP logging adds <= 25 %.
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import statistics
import tempfile
import time
from pathlib import Path

from mjsnap.engines.mujoco.loop import simulate
from mjsnap.io.mcap_writer import McapSink
from mjsnap.io.runfolder import RunFolder
from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import Opening

POINT = Opening.from_over_pi(0.75, 0.15)


def timed(fn, repeats: int) -> list[float]:
    out = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        out.append(time.perf_counter() - start)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7)
    args = parser.parse_args()
    params = RunParams.of(POINT)
    simulate(params)  # warm caches and imports
    walls = timed(lambda: simulate(params), args.repeats)
    steps = simulate(params).steps
    print(f"one run, (0.75, 0.15), defaults (N = {params.numerics.segments}, dt = {params.numerics.timestep:g}, "
          f"speed = {params.loading.speed:g}): {steps} steps")
    print(f"  simulate(): median {statistics.median(walls):.3f} s (min {min(walls):.3f}, max {max(walls):.3f}, "
          f"{args.repeats} runs); {steps / statistics.median(walls):,.0f} steps/s")

    profile = cProfile.Profile()
    profile.enable()
    simulate(params)
    profile.disable()
    stats = pstats.Stats(profile).stats
    def cost(name: str) -> float:
        return sum(v[3] for k, v in stats.items() if name in k[2])  # cumulative time of matching functions
    step, measure = cost("mj_step"), cost("measure")
    wall = max(v[3] for v in stats.values())
    print(f"  where the time goes (profiled run, {wall:.3f} s): mj_step {100 * step / wall:.0f} %, "
          f"contact measurement {100 * measure / wall:.0f} %, the rest (loop, records, model build) "
          f"{100 * (wall - step - measure) / wall:.0f} %")

    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        plain = timed(lambda: simulate(params), args.repeats)
        files = timed(lambda: run(params, sinks=[RunFolder(folder)]), args.repeats)
        logged = timed(lambda: run(params, sinks=[RunFolder(folder), McapSink(folder / "run.mcap")]), args.repeats)
        size = (folder / "run.mcap").stat().st_size
    p, f, m = (statistics.median(x) for x in (plain, files, logged))
    print(f"  run + summary/csv/png: median {f:.3f} s;  + MCAP: median {m:.3f} s")
    print(f"  MCAP logging adds {m - f:.3f} s = {100 * (m - f) / p:.0f} % of a run's simulate() wall time "
          f"({size / 1e6:.2f} MB file)")


if __name__ == "__main__":
    main()
