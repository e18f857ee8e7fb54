"""The chain's partition (issue 27, part 2): the pinned force against the run's own quasi-static path for the number
of links and the corner link's length, and what a run costs.

    python benchmarks/partition.py [--repeats 5]

Pinned (μ 5), the paper's strip, the path with the run's own contact offsets (``ContactOffsets``); signed errors
F/F_path − 1 at ε = 0.05, 0.1, 0.15, 0.2, 0.3 and the worst over them, for equal links (ratio 1, the partition
before issue 27) and a corner link shorter than its neighbours (``Numerics.corner_link_ratio``).  The corner's
force is a kink in the bending moment, at a link's middle: the hinges' trapezoid rule over ∫ M m / B ds then errs
by (b − a)(h_c²/8 − h²/12), zero at h_c = 0.82 h; a second O(h²) term grows with ε (see ``Numerics``).  Then the
median wall time of ``simulate()`` at (0.75, 0.15), A/B interleaved, for the old default (N = 60, equal links) and
the shipped one.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from mjsnap.engines.mujoco.loop import simulate
from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.params import RunParams
from mjsnap.scenario import DisplacementRamp, Friction, Material, Opening
from mjsnap.theory.quasistatic import follow_quasistatic
from mjsnap.theory.quasistatic.system import ContactOffsets

POINTS = ((0.75, 0.15), (0.6, 0.15), (0.7, 0.25))
CHECKS = (0.05, 0.1, 0.15, 0.2, 0.3)
HELD = Friction(5.0, 5.0, None)
#: (N, corner link ratio): the old default, the shipped one, and the neighbours that show the trend.
CONFIGS = ((60, 1.0), (48, 0.9), (40, 1.0), (40, 0.9), (40, 0.816), (48, 1.0), (48, 0.816), (60, 0.9), (96, 0.9))


def params(phi: float, psi: float, segments: int, ratio: float) -> RunParams:
    return RunParams.of(Opening.from_over_pi(phi, psi), material=Material(), friction=HELD,
                        numerics=Numerics(segments=segments, corner_link_ratio=ratio),
                        loading=DisplacementRamp(eps_max=0.3))


def errors(run, path) -> list[float]:
    return [100 * (np.interp(e, run.curve.eps, run.curve.force) / np.interp(e, path.eps, path.force) - 1) for e in CHECKS]


def accuracy() -> None:
    print("pinned (mu 5), paper strip, F/F_path - 1 [%] at eps = " + ", ".join(f"{e:g}" for e in CHECKS)
          + "; worst |.|")
    for phi, psi in POINTS:
        material = Material()
        path = follow_quasistatic(Opening.from_over_pi(phi, psi), HELD, 0.32, points=161,
                                  offsets=ContactOffsets.of(material, 0.005))
        for segments, ratio in CONFIGS:
            e = errors(simulate(params(phi, psi, segments, ratio)), path)
            print(f"  ({phi:g}, {psi:g}) N {segments:3d} corner link {ratio:5.3f}: "
                  + " ".join(f"{x:+.2f}" for x in e) + f"   worst {max(abs(x) for x in e):.2f}", flush=True)


def cost(repeats: int) -> None:
    walls: dict[tuple[int, float], list[float]] = {(60, 1.0): [], (48, 0.9): []}
    for _ in range(repeats):
        for key in walls:
            run = params(0.75, 0.15, *key)
            start = time.perf_counter()
            simulate(run)
            walls[key].append(time.perf_counter() - start)
    old, new = (statistics.median(walls[k]) for k in walls)
    spread = {k: f"{min(v):.3f}-{max(v):.3f}" for k, v in walls.items()}
    print(f"simulate() at (0.75, 0.15), median (min-max) of {repeats}: N 60 equal links {old:.3f} s ({spread[(60, 1.0)]}), "
          f"N 48 corner link 0.9 {new:.3f} s ({spread[(48, 0.9)]}): {new / old:.2f} x")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    accuracy()
    cost(args.repeats)


if __name__ == "__main__":
    main()
