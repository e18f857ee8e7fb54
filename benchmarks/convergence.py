"""Convergence of the shipped numerics: N, time step, speed, pin radius and loading ramp.

For each canonical point, with pinned contacts (μ = 5) so that the force curve is
smooth, the script changes one setting from the shipped default and prints the
largest relative change of F_y over ε in [0.05, 0.3], and over the part of it
where the indenter touches the shell at its tips in both runs.  (At large Φ the
shell's side reaches the indenter and the contact then jumps from vertex to
vertex of the polygon; the ε of each jump moves with N, a discretisation event
rather than a smooth error.)  Also the slip onset at (0.78, 0.20), μ_i = 0.2,
μ_e = 5 (pitfall 4) for every change, and at (0.80, 0.15), μ_i = 0.18, thin strip, where the
margin η_i − μ_i is smallest, for the loading ramp: a ramp of 5 time units let the forming
contacts' inertia push the tip onto its cone at ε = 0.01 there; 10 is converged.

    python benchmarks/convergence.py            # about 1 min on one core
"""

from __future__ import annotations

import dataclasses

import numpy as np

from mjsnap.classify import classify
from mjsnap.params import Friction, Material, Numerics, RunParams
from mjsnap.simulate import simulate
from mjsnap.theory.geometry import Opening

POINTS = ((0.6, 0.15), (0.75, 0.15), (0.9, 0.35))
HELD = Friction(5.0, 5.0)
EPS = np.linspace(0.05, 0.3, 26)


def variants(base: Numerics) -> dict[str, Numerics]:
    r = dataclasses.replace
    return {
        f"N {base.segments} -> {2 * base.segments}": r(base, segments=2 * base.segments),
        f"dt {base.timestep:g} -> {base.timestep / 2:g}": r(base, timestep=base.timestep / 2),
        f"speed {base.speed:g} -> {base.speed / 2:g}": r(base, speed=base.speed / 2),
        f"pin radius {base.pin_radius:g} -> {base.pin_radius / 2:g}": r(base, pin_radius=base.pin_radius / 2),
        f"ramp {base.ramp_time:g} -> {2 * base.ramp_time:g}": r(base, ramp_time=2 * base.ramp_time),
        f"armature {base.armature:g} -> {base.armature / 2:g}": r(base, armature=base.armature / 2),
    }


def curve(opening: Opening, numerics: Numerics) -> tuple[np.ndarray, np.ndarray]:
    rec = simulate(RunParams(opening, friction=HELD, numerics=numerics)).recording
    return np.interp(EPS, rec.eps, rec.force), np.interp(EPS, rec.eps, rec.arclength[:, 1])


def main() -> None:
    base = Numerics()
    print(f"shipped: N = {base.segments}, dt = {base.timestep:g}, speed = {base.speed:g}, "
          f"ramp = {base.ramp_time:g}, pin radius = {base.pin_radius:g}, armature = {base.armature:g}")
    print("max |ΔF/F| over eps in [0.05, 0.3] (in brackets: where both runs touch the indenter at the tips)")
    header = f"{'change':<28}" + "".join(f"{f'({phi}, {psi})':>22}" for phi, psi in POINTS)
    print(header)
    reference = {pt: curve(Opening.from_over_pi(*pt), base) for pt in POINTS}
    for label, numerics in variants(base).items():
        cells = []
        for pt in POINTS:
            opening = Opening.from_over_pi(*pt)
            force, tip_s = curve(opening, numerics)
            change = np.abs(force / reference[pt][0] - 1)
            at_tips = (np.abs(tip_s) > opening.phi - 1e-6) & (np.abs(reference[pt][1]) > opening.phi - 1e-6)
            cells.append(f"{100 * change.max():6.2f} % ({100 * change[at_tips].max():5.2f} %)")
        print(f"{label:<28}" + "".join(f"{c:>22}" for c in cells))
    print("\nslip onset at (0.78, 0.20), mu_i = 0.2, mu_e = 5 (elastica, thin limit: 0.0771)")
    onset_point = Opening.from_over_pi(0.78, 0.20)
    for label, numerics in {"shipped": base, **variants(base)}.items():
        result = classify(simulate(RunParams(onset_point, friction=Friction(0.2, 5.0), numerics=numerics)))
        print(f"  {label:<28} eps_first_slip = {result.eps_first_slip:.4f}")
    print("\nslip onset at (0.80, 0.15), mu_i = 0.18, mu_e = 5, t/R = 0.0026 (elastica: 0.0595)")
    near = Opening.from_over_pi(0.80, 0.15)
    for ramp in (base.ramp_time / 2, base.ramp_time, 2 * base.ramp_time):
        params = RunParams(near, Material(thickness=0.05e-3), Friction(0.18, 5.0),
                           dataclasses.replace(base, ramp_time=ramp))
        print(f"  ramp {ramp:<5g} eps_first_slip = {classify(simulate(params)).eps_first_slip:.4f}")


if __name__ == "__main__":
    main()
