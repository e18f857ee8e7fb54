"""The run loop against MuJoCo's own cost (issue 27, part 1): ``simulate()`` against a bare ``mj_step`` loop over the
same model and the same steps, the indenter moved each step as the run moves it.

    python benchmarks/bench_loop.py [--repeats 7]

Prints medians of wall time over the repeats, A/B interleaved (these machines are noisy): the bare loop,
``simulate()`` at the shipped control interval and at the one before (10 steps), and their ratios to the bare loop
(target: within 1.15).
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import statistics
import time

import mujoco

from mjsnap.engines.mujoco.loop import _Model, simulate
from mjsnap.params import RunParams
from mjsnap.scenario import Opening


def bare(params: RunParams) -> float:
    """The same steps with nothing but the indenter's move between them."""
    model = _Model(params)
    load, dt = params.loading, params.numerics.timestep
    mocap = model.data.mocap_pos[model.mocap]
    start = time.perf_counter()
    for _ in range(int(math.ceil(load.time_to(load.eps_max) / dt))):
        mocap[1] = model.start_y - load.travel(model.data.time + dt)
        mujoco.mj_step(model.model, model.data)
    return time.perf_counter() - start


def timed(params: RunParams) -> float:
    start = time.perf_counter()
    simulate(params)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7)
    repeats = parser.parse_args().repeats
    shipped = RunParams.of(Opening.from_over_pi(0.75, 0.15))
    before = shipped.with_changes(numerics=dataclasses.replace(shipped.numerics, control_interval=10))
    walls: dict[str, list[float]] = {"bare mj_step loop": [], "simulate(), shipped": [], "simulate(), control 10": []}
    for _ in range(repeats):
        walls["bare mj_step loop"].append(bare(shipped))
        walls["simulate(), shipped"].append(timed(shipped))
        walls["simulate(), control 10"].append(timed(before))
    reference = statistics.median(walls["bare mj_step loop"])
    print(f"(0.15, 0.75), defaults (N = {shipped.numerics.segments}, control interval "
          f"{shipped.numerics.control_interval} steps), eps to {shipped.loading.eps_max:g}, median (min-max) of {repeats}:")
    for name, values in walls.items():
        median = statistics.median(values)
        print(f"  {name:<24} {median:6.3f} s ({min(values):.3f}-{max(values):.3f})  ({median / reference:.3f} x the bare loop)")
    ratio = statistics.median(walls["simulate(), shipped"]) / reference
    print(f"target: simulate() within 1.15 x the bare loop: {ratio:.3f} ({'met' if ratio <= 1.15 else 'missed'})")


if __name__ == "__main__":
    main()
