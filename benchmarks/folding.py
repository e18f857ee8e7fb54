"""Issue 24, part 4: post-slip accuracy where the corners slide inward, and what sets it.

    python benchmarks/folding.py [--jobs N]

At the folding points (Ψ̃, Φ̃) = (0.25, 0.85) and (0.35, 0.9), μ = 0.2 and 0.3, kinetic off, thin and PETG, prints
max / median |F/F_qs − 1| over ε ∈ [0.05, 0.3] against the run's own quasi-static path (targets: thin 5 / 2 %,
PETG 6 / 3 %):
- at the shipped numerics (speed 0.015, the pins on the links' arc meshes) and at the slow setting ``SLOW``
  (``--speed 0.00375``), and the slow setting under dt/2, speed/2, 2N; and, as before the arc meshes, the pins on
  15 facets a link at 0.00375 (``--pin-surface facets --facets 15``);
- the two things that keep the shipped run off its path.  The inertial part: the slide's start and the ringing of
  the shell's slowest swing after a slip, whose amplitude falls with the speed (halved with each halving, at
  (0.25, 0.85)).  The facets' part: the corner slides inward over the links' flat facets and each kink kicks the
  shell; the kicks drive its slowest swing (a period of 5-7 time units) and the swing is largest where the kicks
  come at that period, (h/K)/(|ds_c/dε| v) for K facets of a link of arc h and the path's sliding rate ds_c/dε.
  That is why slowing the run alone did not bring (0.35, 0.9) to its path on the facets, and why 7 facets are worse
  at 0.00375 than at 0.0075 (the resonance table: the pins on the facets).  On the arc meshes the kinks are gone.

About 60 runs, 10 minutes on two cores.
"""

from __future__ import annotations

import argparse
import dataclasses
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from mjsnap.analysis.postslip import swing as post_slip_swing
from mjsnap.engines.mujoco.layout import ModelLayout
from mjsnap.engines.mujoco.loop import simulate
from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.params import RunParams
from mjsnap.scenario import Friction, Material, Opening
from mjsnap.theory.quasistatic import follow_quasistatic
from mjsnap.theory.quasistatic.system import ContactOffsets

THIN = Material(thickness=0.05e-3)
POINTS = ((0.85, 0.25, 0.3), (0.85, 0.25, 0.2), (0.9, 0.35, 0.3), (0.9, 0.35, 0.2))   # (Φ̃, Ψ̃, μ)
SLOW = {"speed": 0.00375}
#: The slow setting as it was before the arc meshes: the pins on 15 facets a link.
SLOW_FACETS = {"speed": 0.00375, "facets": 15, "pin_surface": "facets"}
WINDOW = (0.05, 0.3)


def bounds(material: Material) -> tuple[float, float]:
    """Part 4's (max, median) targets: the thin limit's, or the paper's thickness's."""
    return (0.05, 0.02) if material.thickness < 0.1e-3 else (0.06, 0.03)


def folding(phi: float, psi: float, mu: float, material: Material = THIN, speed: float | None = None,
            **numerics) -> RunParams:
    params = RunParams.of(Opening.from_over_pi(phi, psi), friction=Friction(mu, mu, None), material=material,
                          numerics=Numerics(**numerics))
    return params if speed is None else params.with_changes(loading=dataclasses.replace(params.loading, speed=speed))


def own_path(params: RunParams):
    material = params.scenario.material
    return follow_quasistatic(params.scenario.opening, params.scenario.friction, 0.32, points=161,
                              offsets=ContactOffsets.of(material, 0.005))


def deviation(params: RunParams) -> tuple[np.ndarray, np.ndarray]:
    """ε and F/F_qs − 1 over ``WINDOW``, against the run's own path (its strip's offsets)."""
    path, curve = own_path(params), simulate(params).curve
    inside = (curve.eps >= WINDOW[0]) & (curve.eps <= WINDOW[1])
    return curve.eps[inside], curve.force[inside] / np.interp(curve.eps[inside], path.eps, path.force) - 1


def figures(phi: float, psi: float, mu: float, material: Material = THIN, **setting) -> tuple[float, float]:
    """(max, median) |F/F_qs − 1| of one run."""
    _, error = deviation(folding(phi, psi, mu, material, **setting))
    return float(np.abs(error).max()), float(np.median(np.abs(error)))


def met(material: Material, worst: float, median: float) -> bool:
    bound = bounds(material)
    return worst <= bound[0] and median <= bound[1]


def swing(params: RunParams) -> tuple[float, float, float]:
    """(facet crossing period, the residual's dominant period, its rms about a quadratic) at ε ∈ [0.1, 0.3], time
    units: the crossing period from the layout's link arc and the path's sliding rate ds_c/dε, v the speed."""
    path = own_path(params)
    sliding = (path.eps > 0.1) & (path.eps < 0.3)
    rate = abs(np.median(np.gradient([s.s_c for s in path.states], path.eps)[sliding]))
    speed = params.loading.speed
    crossing = np.median(ModelLayout.of(params).link_angles) / params.numerics.facets / rate / speed
    return (float(crossing), *post_slip_swing(*deviation(params), speed))


def _label(point, material) -> str:
    return f"({point[1]:g}, {point[0]:g}) mu {point[2]:g} {'thin' if material is THIN else 'PETG'}"


def targets(pool) -> None:
    print("part 4: max / median |F/F_qs - 1| over eps 0.05-0.3, kinetic off (targets thin 5 / 2 %, PETG 6 / 3 %)")
    settings = {"shipped (0.015, arc)": {}, "slow (--speed 0.00375)": SLOW,
                "slow, dt/2": {**SLOW, "timestep": Numerics().timestep / 2},
                "slow, speed/2": {**SLOW, "speed": SLOW["speed"] / 2},
                "slow, 2N": {**SLOW, "segments": 2 * Numerics().segments},
                "slow on 15 facets (before)": SLOW_FACETS}
    jobs = {(name, p, m): pool.submit(figures, *p, m, **s) for name, s in settings.items() for p in POINTS
            for m in (THIN, Material())}
    for name in settings:
        count = 0
        for p in POINTS:
            for m in (THIN, Material()):
                worst, median = jobs[(name, p, m)].result()
                count += met(m, worst, median)
                print(f"  {name:<36} {_label(p, m):<26} max {100 * worst:5.1f} %  median {100 * median:4.1f} %  "
                      f"{'met' if met(m, worst, median) else 'MISSED'}", flush=True)
        print(f"  {name}: {count} of {2 * len(POINTS)} met")


def inertia(pool) -> None:
    print("\nthe inertial part: (0.25, 0.85), mu 0.3, thin, the arc, max |F/F_qs - 1| against the speed")
    speeds = (0.015, 0.0075, 0.00375, 0.001875)
    jobs = [pool.submit(figures, 0.85, 0.25, 0.3, THIN, speed=v) for v in speeds]
    for v, job in zip(speeds, jobs):
        worst, median = job.result()
        print(f"  speed {v:<9g} max {100 * worst:5.1f} %  median {100 * median:4.1f} %", flush=True)


def resonance(pool) -> None:
    print("\nthe facets' part: (0.35, 0.9), mu 0.2, thin, the pins on the facets; the kinks' crossing period against "
          "the shell's swing")
    cases = [(k, v) for k in (3, 7, 15) for v in (0.0075, 0.00375, 0.001875)]
    jobs = [pool.submit(swing, folding(0.9, 0.35, 0.2, speed=v, facets=k, pin_surface="facets")) for k, v in cases]
    for (k, v), job in zip(cases, jobs):
        crossing, period, rms = job.result()
        print(f"  facets {k:<3} speed {v:<9g} a kink every {crossing:5.1f} time units; the swing's period "
              f"{period:4.1f}, rms {100 * rms:4.2f} %", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2, help="worker processes (default 2)")
    args = parser.parse_args()
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        targets(pool)
        inertia(pool)
        resonance(pool)


if __name__ == "__main__":
    main()
