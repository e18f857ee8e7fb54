"""Issue 24, part 2, where the insertion's path ends in a snap while the indenter pushes: at (Ψ̃, Φ̃) = (0.3, 0.6),
μ_e 0.1, the quasi-static path stops at ε_s = 0.0385, where a tip reaches its static cone and can neither hold nor
slide (its slide would reverse): it slips dynamically.  The simulated shell follows the path to ε_s, and past it the
slip takes a time of its own (τ, a few time units: the shell's rearrangement) while the indenter goes on, so F goes
on rising along the loaded branch by about (dF/dε) v τ before it drops: an overshoot that falls with the speed, the
rate's part of the largest record (benchmarks/insertion.py --speeds prints it at three speeds).  It falls with N
as well (1.095, 1.048, 1.043 at N 48, 96, 144 at 0.0075 on the arc meshes; 1.058, 1.009, 0.984 at 0.00375:
benchmarks/insertion.py --snap-links), not tested here: the runs at N 144 take minutes; the README says what is known
of that."""

import dataclasses

import numpy as np
import pytest

from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import Friction, Opening
from mjsnap.scenario.loading import default_speed


def _snapping(speed: float) -> RunParams:
    params = RunParams.of(Opening.from_over_pi(0.6, 0.3), friction=Friction(0.2, 0.1, None), until="snap",
                          cavity_radius=1.0).to_plate()
    # only the way in to a little past the snap: the peak and the drop (the path's snap is at 0.0385)
    return params.with_changes(loading=dataclasses.replace(params.loading, speed=speed, eps_max=0.06))


@pytest.fixture(scope="module")
def runs():
    shipped = default_speed("snap")
    return {v: run(_snapping(v)) for v in (shipped, shipped / 2)}


def test_up_to_the_paths_snap_the_insertion_follows_it(runs):
    """Within part 2's 5 % in every record, and 2 % in the median: the records ring about the path by up to 3.2 %
    (at 0.0075, ε 0.010, in the loading ramp) and by 1.4 % and 1.3 % in the median at 0.0075 and 0.00375 (measured)."""
    for result in runs.values():
        path = result.theory.quasistatic
        snap = result.theory.insertion["end_eps"]
        assert result.theory.insertion["end"] == "snap"
        curve = result.curve
        rising = (curve.eps > 0.01) & (curve.eps < snap - 0.004)
        error = curve.force[rising] / np.interp(curve.eps[rising], path["eps"], path["force"]) - 1
        assert np.max(np.abs(error)) < 0.05 and np.median(np.abs(error)) < 0.02


def test_past_the_snap_the_force_overshoots_by_an_amount_proportional_to_the_speed(runs):
    """Measured (PETG, N 48, the pins on the arc meshes): the largest record 1.094 and 1.058 times the path's snap
    force at 0.0075 and 0.00375, at 0.0075 and 0.0055 in ε past the snap (τ = 1.0 and 1.5 time units); 1.032 at
    0.001875 (on the facets 1.117, 1.075, 1.038)."""
    excess, delay = {}, {}
    for speed, result in runs.items():
        theory = result.theory.insertion
        curve = result.curve
        k = int(np.nanargmax(curve.force))
        excess[speed] = curve.force[k] / theory["peak_force"] - 1
        delay[speed] = (curve.eps[k] - theory["end_eps"]) / speed          # time units past the snap
    fast, slow = sorted(runs, reverse=True)
    assert excess[fast] > 0.05 and excess[slow] > 0                         # the peak lies past the path's
    assert 0.4 < excess[slow] / excess[fast] < 0.8                          # proportional to v, within the records' 0.002
    assert all(0.5 < d < 3.0 for d in delay.values())                       # a time of its own, the same at both speeds


def test_with_kinetic_friction_the_tip_on_the_facets_reaches_its_cone_before_the_paths_snap():
    """Kinetic 0.8, at a quarter of the speed (where the overshoot above is small).  With the pins on the facets the
    tip's friction ratio in the records swings about its rise, not only up, and reaches the cone before the path's
    snap, so the run peaks before the path's snap and below its force.  Measured: the peak at ε 0.030 against the
    path's snap at 0.033, 0.937 of its force; the ratio falls by up to 0.054 of its cone from one record to the next
    over the rise: the corners' kicks at the facets' kinks reaching the tip.  On the arc meshes (shipped) the ratio
    rises without that swing (its largest fall 0.013), and the tip reaches its cone at ε 0.030 too, 0.003 before the
    path's snap (0.931 of its force; at an eighth of the speed the same, 0.924: not inertia): over the rise the run's
    tip ratio leads the path's by 1-2 % of the cone (0.96 against 0.94 at ε 0.028), and the path meets the cone
    nearly tangentially, so a small lead moves the snap.  Before the pins were handed on with their couples
    (``engines.mujoco.pins``) the joint the corner crosses at ε 0.029-0.031 kicked the ratio back and the run peaked
    at the path's snap (0.991), by that kick."""
    from mjsnap.engines.mujoco.numerics import Numerics
    from mjsnap.scenario import ContactKind

    for surface in ("facets", "arc"):
        params = _snapping(default_speed("snap") / 4).with_changes(friction=Friction(0.2, 0.1, 0.8),
                                                                   numerics=Numerics(pin_surface=surface))
        result = run(params)
        theory, curve = result.theory.insertion, result.curve
        tip = next(k for k, role in enumerate(curve.roles) if role.kind is ContactKind.TIP)
        k = int(np.nanargmax(curve.force))
        rise = (curve.eps > 0.01) & (curve.eps < theory["end_eps"] - 0.002)
        swings = np.diff(curve.ratio[rise, tip]).min() < -0.02
        early = curve.eps[k] < theory["end_eps"] - 0.001 and curve.force[k] < 0.98 * theory["peak_force"]
        assert early
        assert swings == (surface == "facets")
        # the peak is the tip's slip, within part 2's 0.02 in ε of the path's snap
        slipping = np.flatnonzero(curve.slipping[:, tip] & (curve.eps > 0.01))
        assert 0.0 <= curve.eps[slipping[0]] - curve.eps[k] <= 0.004
        assert theory["end_eps"] - curve.eps[k] < 0.02
