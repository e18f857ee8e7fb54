"""Post-slip force curves against the quasi-static path with sliding contacts, and what sets their noise.

    python benchmarks/post_slip.py [--repeats 5]
    python benchmarks/post_slip.py --timestep 0.003   # the same figures around a candidate time step

Prints, for the issue's targets (Ψ̃, Φ̃) = (0.15, 0.6) with μ = 0.2 and kinetic friction off (all
four contacts slide from the start) and (0.15, 0.75) with kinetic on (the corners slide out, the
tips hold), in the thin limit (t = 0.05 mm) and at the paper's PETG thickness:
- the largest |F/F_qs − 1| over ε ∈ [0.05, 0.3] against the run's own path (with its strip's thickness, issue 25:
  the thin strip's target, 2 %, at PETG too; it was 3 % against the thin theory);
- the standard deviation of F about a quadratic fit in windows of Δε = 0.05, over F (target < 1 %).
Then the cause of the old ±5-8 % fluctuation (MuJoCo's contact impedance), the stick-slip band
against the quasi-static path's static-kinetic gap, the creep of a corner held deep in its cone (which
the corners' slip threshold must sit well above), and the quasi-static solver's speed.
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import time

import numpy as np

from mjsnap.analysis.postslip import post_slip_figures
from mjsnap.engines.mujoco.loop import SLIP_SPEED_FRACTION
from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import ContactKind, Friction, Material, Opening
from mjsnap.theory.quasistatic import follow_quasistatic

THIN = Material(thickness=0.05e-3)
CASES = (("(0.15, 0.6), kinetic off", 0.6, 0.15, None), ("(0.15, 0.75), kinetic 0.8", 0.75, 0.15, 0.8))


def params_at(numerics: Numerics, phi: float, psi: float, **scenario) -> RunParams:
    return RunParams.of(Opening.from_over_pi(phi, psi), numerics=numerics, **scenario)


def figures(params: RunParams):
    result = run(params)
    path = result.theory.quasistatic
    return result, post_slip_figures(result.curve.eps, result.curve.force, path["eps"], path["force"])


def targets(numerics: Numerics) -> None:
    print(f"post-slip accuracy against the quasi-static path, eps in [0.05, 0.3] (dt = {numerics.timestep:g})")
    print(f"  {'case':<28} {'strip':<6} {'max |F/F_qs - 1|':>17}   roughness per window 0.05-0.10 ... 0.25-0.30")
    for label, phi, psi, kinetic in CASES:
        for name, material, bound in (("thin", THIN, 0.02), ("PETG", Material(), 0.02)):
            params = params_at(numerics, phi, psi, material=material, friction=Friction(0.2, 0.2, kinetic))
            _, f = figures(params)
            verdict = "ok" if f.deviation <= bound and f.worst_roughness < 0.01 else "MISSED"
            print(f"  {label:<28} {name:<6} {100 * f.deviation:15.2f} %   "
                  + " ".join(f"{100 * r:.2f}" for r in f.roughness) + f" %   ({verdict}: {100 * bound:g} %, 1 %)")


def cause(numerics: Numerics) -> None:
    print("\nwhat set the old fluctuation: the obstacles' contact impedance d (solimp dmin = dmax), thin strip, (0.15, 0.6)")
    base = params_at(numerics, 0.6, 0.15, material=THIN, friction=Friction(0.2, 0.2, None))
    for d in (0.99, 0.95, 0.9, 0.8):
        params = base.with_changes(numerics=dataclasses.replace(base.numerics, contact_impedance=d))
        result, f = figures(params)
        band = np.median((result.curve.force_max - result.curve.force_min)[result.curve.eps > 0.05] / result.curve.force[
            result.curve.eps > 0.05])
        print(f"  d = {d:<5g} max |F/F_qs - 1| {100 * f.deviation:5.2f} %, worst window {100 * f.worst_roughness:5.2f} %, "
              f"median min-max band in a record {100 * band:5.2f} % of F")


def speed_convergence(numerics: Numerics) -> None:
    print("\nthe loading speed against the quasi-static limit, thin strip, (0.15, 0.6), kinetic off (shipped: "
          f"{RunParams.of(Opening.from_over_pi(0.6, 0.15)).loading.speed:g})")
    base = params_at(numerics, 0.6, 0.15, material=THIN, friction=Friction(0.2, 0.2, None))
    for speed in (0.03, 0.02, 0.015, 0.01, 0.005):
        params = base.with_changes(loading=dataclasses.replace(base.loading, speed=speed))
        result, f = figures(params)
        print(f"  speed {speed:<6g} max |F/F_qs - 1| {100 * f.deviation:5.2f} %, worst window {100 * f.worst_roughness:5.2f} %, "
              f"{result.steps} steps, {result.wall_time:.2f} s")


def stick_slip(numerics: Numerics) -> None:
    print("\nstick-slip (kinetic < static), thin strip, (0.15, 0.6): F about the quasi-static path with kinetic friction, "
          "against that path's gap to the static one (eps in [0.05, 0.3])")
    opening = Opening.from_over_pi(0.6, 0.15)
    static = follow_quasistatic(opening, Friction(0.2, 0.2, None), 0.3)
    for ratio in (None, 0.95, 0.9, 0.8, 0.7):
        friction = Friction(0.2, 0.2, ratio)
        result = run(RunParams.of(opening, material=THIN, friction=friction, numerics=numerics))
        kinetic = follow_quasistatic(opening, friction, 0.3)
        eps = result.curve.eps
        late = eps >= 0.05
        f_k = np.interp(eps[late], kinetic.eps, kinetic.force)
        gap = float(np.median(np.interp(eps[late], static.eps, static.force) / f_k - 1))
        swing = result.curve.force[late] / f_k - 1
        low, high = np.percentile(swing, [5, 95])
        print(f"  kinetic ratio {ratio or 1:<5g} gap {100 * gap:5.2f} %: F from {100 * low:+6.2f} % to {100 * high:+6.2f} % "
              f"(5th-95th percentile), peak to peak {(high - low) / gap if gap else float('nan'):.2f} x the gap, "
              f"{len(result.events)} slip events")


def creep(numerics: Numerics) -> None:
    """tests/test_simulate.py's held corner: (0.75, 0.10), mu_e = 5, the corner deep inside its cone."""
    held = run(params_at(numerics, 0.75, 0.10, friction=Friction(0.2, 5.0)))
    rec = held.curve
    corners = [k for k, role in enumerate(held.params.scenario.roles) if role.kind is ContactKind.EDGE]
    late = rec.active[:, corners] & (rec.eps[:, None] > 0.02)
    fastest = float(np.max(np.abs(rec.tangential_velocity[:, corners][late]))) / held.params.loading.speed
    threshold = SLIP_SPEED_FRACTION[ContactKind.EDGE]
    print(f"\na held corner's creep, (0.10, 0.75), mu_e = 5: {fastest:.3g} of the indenter speed, against the corners' "
          f"slip threshold {threshold:g} ({'ok' if fastest < threshold / 10 else 'MISSED'}: below a tenth of it)")


def speed(repeats: int) -> None:
    opening = Opening.from_over_pi(0.6, 0.15)
    follow_quasistatic(opening, Friction(), 0.3)  # warm
    walls = []
    for _ in range(repeats):
        start = time.perf_counter()
        follow_quasistatic(opening, Friction(), 0.3, points=61)
        walls.append(time.perf_counter() - start)
    print(f"\nquasi-static path to eps = 0.3, 61 points, (0.15, 0.6): median {statistics.median(walls):.3f} s "
          f"(min {min(walls):.3f}, max {max(walls):.3f}, {repeats} runs; target <= 0.5 s)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--timestep", type=float, default=Numerics().timestep, help="the time step to study around")
    args = parser.parse_args()
    numerics = Numerics(timestep=args.timestep)
    targets(numerics)
    cause(numerics)
    speed_convergence(numerics)
    stick_slip(numerics)
    creep(numerics)
    speed(args.repeats)


if __name__ == "__main__":
    main()
