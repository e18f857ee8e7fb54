"""Issue 24, part 4: where the corners slide inward (the folding points, kinetic off), what keeps the recorded F off
the quasi-static path, each cause tested by its own signature, and the setting that meets the part's targets.

The CI variant of benchmarks/folding.py (which prints all eight points, the setting's dt/2, speed/2 and 2N, and the
tables these tests sample)."""

import dataclasses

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


def _folding(phi, psi, mu, speed, facets=3, pin_surface="arc"):
    params = RunParams.of(Opening.from_over_pi(phi, psi), friction=Friction(mu, mu, None), material=THIN,
                          numerics=Numerics(facets=facets, pin_surface=pin_surface))
    return params.with_changes(loading=dataclasses.replace(params.loading, speed=speed))


def _path(params):
    return follow_quasistatic(params.scenario.opening, params.scenario.friction, 0.32, points=161,
                              offsets=ContactOffsets.of(params.scenario.material, 0.005))


def _deviation(params, window=(0.05, 0.3)):
    """ε and F/F_qs − 1 of one run over ``window``, against its own path."""
    path, curve = _path(params), simulate(params).curve
    inside = (curve.eps >= window[0]) & (curve.eps <= window[1])
    return curve.eps[inside], curve.force[inside] / np.interp(curve.eps[inside], path.eps, path.force) - 1


def test_after_the_slip_the_shell_rings_by_an_amplitude_proportional_to_the_speed():
    """(0.25, 0.85), μ 0.3: the path slips at ε 0.107 (its slope turns), and the simulated shell, which was moving
    with the indenter, overshoots and rings at its slowest swing.  The velocity the slip has to change is the
    indenter's, so the overshoot is proportional to the speed: inertia, not a bias of the contact model.  Measured
    max |F/F_qs − 1| 14.9, 8.2, 4.1 % at 0.015, 0.0075, 0.00375 (ratios 0.55, 0.50; on the facets 15.2, 7.9, 3.9 %);
    the last meets the part's thin-strip targets (5 / 2 %)."""
    worst = {v: np.abs(_deviation(_folding(0.85, 0.25, 0.3, v))[1]) for v in (0.015, 0.0075, 0.00375)}
    assert 0.35 < worst[0.0075].max() / worst[0.015].max() < 0.65
    assert 0.35 < worst[0.00375].max() / worst[0.0075].max() < 0.65
    assert worst[0.00375].max() <= 0.05 and np.median(worst[0.00375]) <= 0.02


def _swing(params):
    """(the facets' kink crossing period, the residual's dominant period, its rms about a quadratic) over
    ε ∈ [0.1, 0.3], in time units.  A kink is crossed each time the corner slides one facet, (h/K)/(|ds_c/dε| v):
    h the link's arc, K its facets, ds_c/dε the path's sliding rate of the corner along the shell, v the speed."""
    path = _path(params)
    sliding = (path.eps > 0.1) & (path.eps < 0.3)
    rate = abs(np.median(np.gradient([s.s_c for s in path.states], path.eps)[sliding]))
    speed = params.loading.speed
    crossing = np.median(ModelLayout.of(params).link_angles) / params.numerics.facets / rate / speed
    return (float(crossing), *post_slip_swing(*_deviation(params, (0.1, 0.3)), speed))


def test_the_facets_kinks_drive_the_shells_slowest_swing_hardest_when_they_come_at_its_period():
    """(0.35, 0.9), μ 0.2, the pins on 7 facets a link (``pin_surface`` "facets", before the arc meshes): the swing
    that slowing the run did not remove.  Its period is about the same
    in time at 0.0075 and 0.00375 (a mode of the shell, 5.9 and 6.7 time units; in ε it would halve), and it is
    driven by the corner crossing the facets' kinks: at 0.00375 a kink comes every 6.4 time units, at the mode's
    period, and the swing is 3.8 times what it is at 0.0075, where the kinks come twice as often (every 3.2, 0.54 of
    the swing's period; rms 4.39 % against 1.16 %).  So slowing a run alone can make it worse; more facets shorten
    the crossing period and shrink the kink."""
    fast, slow = (_swing(_folding(0.9, 0.35, 0.2, v, facets=7, pin_surface="facets")) for v in (0.0075, 0.00375))
    assert abs(fast[1] / slow[1] - 1) < 0.25                      # one period in time: the shell's mode
    assert abs(slow[0] / slow[1] - 1) < 0.25                      # the kinks come at that period when slowed
    assert fast[0] / fast[1] < 0.7                                # and well off it at twice the speed
    assert slow[2] > 2.0 * fast[2]                                # resonance: the swing grows as the run slows


def test_at_a_slow_push_the_arc_brings_the_folding_point_to_its_path():
    """(0.35, 0.9), μ 0.3, thin strip, at 0.00375: with the pins on 3 facets a link F strays from the run's own path
    by over 10 % (measured 34.6 %, late, median 3.1 %); on the arc meshes (shipped; `--speed 0.00375`, the setting
    the README gives for post-slip curves at folding points) it is within the part's targets, 5 % and 2 %
    (measured 2.1 / 0.5 %; 15 facets a link did as well, 2.4 / 0.4 %, at 1.6 times a run's cost)."""
    errors = {surface: np.abs(_deviation(_folding(0.9, 0.35, 0.3, 0.00375, pin_surface=surface))[1])
              for surface in ("facets", "arc")}
    assert errors["facets"].max() > 0.10
    assert errors["arc"].max() <= 0.05 and np.median(errors["arc"]) <= 0.02
