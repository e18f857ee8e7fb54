"""Convergence of the shipped numerics: N, time step, speed, pin radius, loading ramp, armature, contact
impedance and the control interval.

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

    python benchmarks/convergence.py                    # about 1 min on one core
    python benchmarks/convergence.py --timestep 0.004   # the same study around a candidate time step
"""

from __future__ import annotations

import argparse
import dataclasses

import numpy as np

from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.params import RunParams
from mjsnap.pipeline import run as simulate
from mjsnap.scenario import DisplacementRamp, Friction, Material, Opening

POINTS = ((0.6, 0.15), (0.75, 0.15), (0.9, 0.35))
HELD = Friction(5.0, 5.0)
EPS = np.linspace(0.05, 0.3, 26)


def variants(base: RunParams) -> dict[str, RunParams]:
    """Each shipped setting refined once: the engine's numerics, the loading and the corner's radius."""
    n, load, r = base.numerics, base.loading, dataclasses.replace
    corner = base.scenario.corner_radius
    return {
        f"N {n.segments} -> {2 * n.segments}": base.with_changes(numerics=r(n, segments=2 * n.segments)),
        f"dt {n.timestep:g} -> {n.timestep / 2:g}": base.with_changes(numerics=r(n, timestep=n.timestep / 2)),
        f"speed {load.speed:g} -> {load.speed / 2:g}": base.with_changes(loading=r(load, speed=load.speed / 2)),
        f"pin radius {corner:g} -> {corner / 2:g}": base.with_changes(corner_radius=corner / 2),
        f"ramp {load.ramp_time:g} -> {2 * load.ramp_time:g}": base.with_changes(loading=r(load, ramp_time=2 * load.ramp_time)),
        f"armature {n.armature:g} -> {n.armature / 2:g}": base.with_changes(numerics=r(n, armature=n.armature / 2)),
        f"impedance {n.contact_impedance:g} -> 0.95": base.with_changes(numerics=r(n, contact_impedance=0.95)),
        f"control {n.control_interval} -> {n.control_interval // 2} steps":
            base.with_changes(numerics=r(n, control_interval=n.control_interval // 2)),
    }


def curve(params: RunParams) -> tuple[np.ndarray, np.ndarray]:
    rec = simulate(params).curve
    return np.interp(EPS, rec.eps, rec.force), np.interp(EPS, rec.eps, rec.arclength[:, 1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timestep", type=float, default=Numerics().timestep, help="the time step to study around")
    numerics = Numerics(timestep=parser.parse_args().timestep)
    shipped = RunParams.of(Opening.from_over_pi(*POINTS[0]), friction=HELD, numerics=numerics)
    n, load = shipped.numerics, shipped.loading
    print(f"shipped: N = {n.segments}, dt = {n.timestep:g}, speed = {load.speed:g}, ramp = {load.ramp_time:g}, "
          f"pin radius = {shipped.scenario.corner_radius:g}, armature = {n.armature:g}, "
          f"contact impedance = {n.contact_impedance:g}, control interval = {n.control_interval} steps "
          "(past the first slip: benchmarks/post_slip.py)")
    print("max |ΔF/F| over eps in [0.05, 0.3] (in brackets: where both runs touch the indenter at the tips)")
    header = f"{'change':<28}" + "".join(f"{f'({phi}, {psi})':>22}" for phi, psi in POINTS)
    print(header)
    at = {pt: shipped.with_changes(opening=Opening.from_over_pi(*pt)) for pt in POINTS}
    reference = {pt: curve(params) for pt, params in at.items()}
    for label in variants(shipped):
        cells = []
        for pt in POINTS:
            opening = Opening.from_over_pi(*pt)
            force, tip_s = curve(variants(at[pt])[label])
            change = np.abs(force / reference[pt][0] - 1)
            at_tips = (np.abs(tip_s) > opening.phi - 1e-6) & (np.abs(reference[pt][1]) > opening.phi - 1e-6)
            cells.append(f"{100 * change.max():6.2f} % ({100 * change[at_tips].max():5.2f} %)")
        print(f"{label:<28}" + "".join(f"{c:>22}" for c in cells))
    print("\nslip onset at (0.78, 0.20), mu_i = 0.2, mu_e = 5 (elastica, thin limit: 0.0771)")
    onset_point = RunParams.of(Opening.from_over_pi(0.78, 0.20), friction=Friction(0.2, 5.0), numerics=numerics)
    for label, params in {"shipped": onset_point, **variants(onset_point)}.items():
        first = simulate(params).first_event
        print(f"  {label:<28} first slip at eps {first.eps_text if first else 'none'}")
    print("\nslip onset at (0.80, 0.15), mu_i = 0.18, mu_e = 5, t/R = 0.0026 (elastica: 0.0595)")
    near = Opening.from_over_pi(0.80, 0.15)
    for ramp in (load.ramp_time / 2, load.ramp_time, 2 * load.ramp_time):
        params = RunParams.of(near, material=Material(thickness=0.05e-3), friction=Friction(0.18, 5.0),
                              loading=DisplacementRamp(ramp_time=ramp), numerics=numerics)
        first = simulate(params).first_event   # a slip before detection starts is censored: "≤ 0.01"
        print(f"  ramp {ramp:<5g} first slip at eps {first.eps_text if first else 'none'}")


if __name__ == "__main__":
    main()
