"""Past the first slip, the simulation follows the quasi-static path with sliding contacts (the reference).

The CI variant of benchmarks/post_slip.py: the issue's two cases at the shipped numerics.
"""

import dataclasses

import numpy as np
import pytest

from mjsnap.analysis.postslip import post_slip_figures
from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import Friction, Material, Opening

THIN = Material(thickness=0.05e-3)


@pytest.mark.parametrize("phi, psi, kinetic, material, bound", [
    (0.6, 0.15, None, THIN, 0.02),          # tips and corners all slide from the start
    (0.6, 0.15, None, Material(), 0.03),    # the same at the paper's thickness (friction t/2 off the centreline)
    (0.75, 0.15, 0.8, Material(), 0.03),    # the corners slide out of the hole, the tips hold
])
def test_post_slip_force_follows_the_quasistatic_path_smoothly(phi, psi, kinetic, material, bound):
    result = run(RunParams.of(Opening.from_over_pi(phi, psi), material=material, friction=Friction(0.2, 0.2, kinetic)))
    path = result.theory.quasistatic
    assert path["status"] == "complete" and path["events"], "the reference slides"
    figures = post_slip_figures(result.curve.eps, result.curve.force, path["eps"], path["force"])
    assert figures.deviation < bound
    assert figures.worst_roughness < 0.01
    assert len(figures.roughness) == 5


def test_the_load_cell_records_the_mean_and_the_extremes_of_each_interval():
    result = run(RunParams.of(Opening.from_over_pi(0.6, 0.15), friction=Friction(0.2, 0.2, None)))
    c = result.curve
    assert np.all(c.force_min <= c.force + 1e-12) and np.all(c.force <= c.force_max + 1e-12)
    assert np.any(c.force_max > c.force_min)   # several contact checks a record, which differ


def test_a_slip_within_the_settle_window_is_censored_not_measured():
    """(0.75, 0.15): the linear η_e = −1.16 is far past −μ_e, so the corners slide before detection starts."""
    result = run(RunParams.of(Opening.from_over_pi(0.75, 0.15)))
    first = result.first_event
    assert first.contact.startswith("edge") and first.censored
    record = result.to_dict()
    assert record["eps_first_slip"] is None and record["first_slip_censored"] is True
    assert "≤" in result.classification.reason
    held = run(RunParams.of(Opening.from_over_pi(0.80, 0.15), material=THIN, friction=Friction(0.2, 5.0)))
    assert held.first_event is not None and not held.first_event.censored   # a slip at finite ε is measured
    assert held.eps_first_slip > 0.05


def test_stick_slip_swings_by_the_static_kinetic_gap_of_the_quasistatic_path():
    """Kinetic < static: the contacts stick and slip, and F swings about the kinetic path by about ± the gap
    between the quasi-static paths with kinetic and with static friction (a spring-block stick-slip).  Peak to peak,
    a damped spring-block swings by 1 + exp(−πζ/√(1 − ζ²)) times the gap: twice undamped, once overdamped; the
    records' ringing adds to that.  Measured 1.70 (kinetic 0.9) and 1.34 (0.8) with the strip's damping; 1.67 at 0.8
    with the old per-hinge damping (tests/test_strip_damping.py)."""
    from mjsnap.theory.quasistatic import follow_quasistatic

    opening = Opening.from_over_pi(0.6, 0.15)
    static = follow_quasistatic(opening, Friction(0.2, 0.2, None), 0.3)
    swings = {}
    for ratio in (0.9, 0.8):
        friction = Friction(0.2, 0.2, ratio)
        result = run(RunParams.of(opening, material=THIN, friction=friction))
        kinetic = follow_quasistatic(opening, friction, 0.3)
        late = result.curve.eps >= 0.05
        f_k = np.interp(result.curve.eps[late], kinetic.eps, kinetic.force)
        gap = np.median(np.interp(result.curve.eps[late], static.eps, static.force) / f_k - 1)
        low, high = np.percentile(result.curve.force[late] / f_k - 1, [5, 95])
        assert low < -0.5 * gap and high > 0.5 * gap   # it swings both ways about the kinetic path
        swings[ratio] = (high - low) / gap
    assert 1.0 < swings[0.9] < 3.5 and 1.0 < swings[0.8] < 3.5   # peak to peak: between once and twice the gap


def test_where_the_corner_slides_inward_the_force_follows_the_facets_it_crosses():
    """Part of what keeps the folding point (0.35, 0.9) off its path (issue 24, part 4): the corner slides
    inward over the links' facets, and each facet is flat, so the contact normal jumps by the facet's angle at
    every kink (0.032 rad at N = 60, 3 facets: a friction-ratio step of ±0.017, ±2-4 % of F on the path).  The
    explanation, tested: F/F_qs − 1, grouped by where the corner is along its facet, is high at the kinks and low
    in the middle (the speed, 0.0075, is the one where the kinks' period meets the shell's slowest swing).  With the
    pins on the facets (``pin_surface`` "facets"), as before the arc meshes removed the kinks."""
    from mjsnap.engines.mujoco.layout import ModelLayout

    params = RunParams.of(Opening.from_over_pi(0.9, 0.35), friction=Friction(0.2, 0.2, None),
                          material=Material(thickness=0.05e-3), numerics=Numerics(pin_surface="facets"))
    params = params.with_changes(loading=dataclasses.replace(params.loading, speed=0.0075))
    result = run(params)
    path = result.theory.quasistatic
    eps, force = result.curve.eps, result.curve.force
    window = (eps >= 0.08) & (eps <= 0.3)
    deviation = force[window] / np.interp(eps[window], path["eps"], path["force"]) - 1
    layout = ModelLayout.of(params)
    starts, arcs = np.asarray(layout.link_starts), np.asarray(layout.link_angles)
    corner = np.abs(result.curve.arclength[window][:, 3])            # edge-right: where the corner touches the shell
    link = np.searchsorted(starts, corner) - 1
    phase = ((corner - starts[link]) / arcs[link] * params.numerics.facets) % 1.0   # 0 and 1: a kink
    at_kinks = deviation[(phase < 0.2) | (phase > 0.8)]
    mid_facet = deviation[(phase > 0.35) & (phase < 0.65)]
    assert len(at_kinks) > 20 and len(mid_facet) > 20
    assert np.mean(at_kinks) - np.mean(mid_facet) > 0.04
