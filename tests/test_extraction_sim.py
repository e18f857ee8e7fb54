"""The simulated pull-out against its quasi-static path, at a point where halving the hook's old speed (0.015) used to
jam the shell (issue 24, part 3).

References: the pull-out's quasi-static path (``theory.extraction``, its force under the same filter as the run's
``smoothed_peak_force``); the run at the default speed against the run at half of it (the speed/2 check); the
closed form of the notch between two circles, for the wall's junction with the corner's pin; and the path as the
limit of a thinner strip and smaller corners, while the tips slide up the wall.

The tips hold the wall while they slide up it (part 1's criterion), against the automatic contacts that lifted them off.
The explanation is tested too: with the slit the wall used to leave between the pin and its first rod (one pin
radius wide, wider than a thin strip), the tip sinks into it at 0.0075 and the shell jams.
"""

import dataclasses
import functools
import math

import numpy as np
import pytest

import mjsnap.engines.mujoco.build as build
from mjsnap.analysis.insertion import hook_rest_height, wall_held_share, wall_phase_over_path
from mjsnap.engines.mujoco.layout import ModelLayout
from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import Friction, HoleCavity, Material, Opening
from mjsnap.theory.quasistatic.extraction import follow_extraction

THIN = Material(thickness=5e-5)       # t/R = 0.0026: the path's limit, and a tip thinner than the old slit
JAMMED = Opening.from_over_pi(0.6, 0.35)


def _pull_out(speed: float | None = None, **numerics) -> RunParams:
    params = RunParams.of(JAMMED, material=THIN, friction=Friction(0.2, 0.1, 0.8), until="extract",
                          cavity_radius=1.0, numerics=Numerics(**numerics)).to_plate()
    return params if speed is None else params.with_changes(loading=dataclasses.replace(params.loading, speed=speed))


def _cavity(params: RunParams) -> HoleCavity:
    return next(o for o in params.scenario.obstacles if isinstance(o, HoleCavity))


def test_the_wall_meets_each_pin_without_a_slit():
    """The first rod overlaps the pin; the notch between the two circles, r − √(r² − (d/2)²) for centres d apart,
    is no deeper than the wall's own sag between rods, and no wider than a thin strip's tip could sink into."""
    params = _pull_out()
    layout = ModelLayout.of(params)
    cavity = _cavity(params)
    r = cavity.radius
    pins = [p for p in layout.primitives if p.role.kind == "edge"]
    rods = [p for p in layout.primitives if p.role.kind == "wall"]
    for pin in pins:
        d = min(math.dist(pin.centre, end) for rod in rods for end in (rod.start, rod.end))
        assert d < 2 * r                                                  # they overlap: no slit
        assert r - math.sqrt(r**2 - (d / 2) ** 2) == pytest.approx(HoleCavity.MAX_SAG, rel=1e-6)
        assert layout.capsule_radius > HoleCavity.MAX_SAG                # the tip cannot sit in the notch


def _sunk(result) -> bool:
    """Whether a tip's centre came closer to the wall's centreline than the pin radius and half its own, below the
    corners: a tip on the wall is the pin radius and its own from it, so only a slit lets it in that far."""
    layout, cavity = ModelLayout.of(result.params), _cavity(result.params)
    (cx, cy), radius = cavity.circle(layout)
    tips = result.insertion.extraction.vertices[:, [0, -1]]                   # (records, the two tips, xy)
    below_corners = tips[..., 1] < cavity.centres(layout)[0][1]
    inside = radius - np.hypot(tips[..., 0] - cx, tips[..., 1] - cy)
    return bool(np.any(below_corners & (inside < cavity.radius + 0.5 * layout.capsule_radius)))


@pytest.fixture(scope="module")
def pulled():
    return {speed: run(_pull_out(speed)) for speed in (None, 0.00375)}


def test_the_pull_out_follows_its_path_at_the_default_speed_and_at_half_of_it(pulled):
    """Within 5 % of the path's filtered peak at the default speed (0.0075) and at half of it, and within 3 % of each
    other (at 0.0075 it used to jam: 3.6 times the path); no tip sinks into the wall."""
    smoothed = {}
    for speed, result in pulled.items():
        record = result.to_dict()
        extraction, path = record["insertion"]["extraction"], record["theory"]["extraction"]
        assert record["status"] == "snapped_in" and extraction["extracted"], speed
        assert path["status"] == "released"
        assert extraction["smoothed_peak_force"] == pytest.approx(path["smoothed_peak_force"], rel=0.05), speed
        assert not _sunk(result)
        smoothed[speed] = extraction["smoothed_peak_force"]
    assert smoothed[0.00375] == pytest.approx(smoothed[None], rel=0.03)


def test_the_old_slit_catches_the_thin_tip_and_the_automatic_contacts_hold_it(monkeypatch):
    """The explanation itself: the wall begun 3 pin radii along from the pin, as it was, at the default speed.  A tip
    sinks into the slit.  With the tips' automatic contacts with the wall, as they were, it holds there and the pull
    goes to over twice the path's (measured 3.6 times); with the tips' pairs it slides out again and the pull stays
    within 5 % of the path's (measured 1.3 %).  With the pins on the facets, as they were then (on the arc meshes the
    automatic contacts let the tip out too: measured 1.01 of the path), and the rest as the snap-in left it, turned
    (``level_rest`` False; levelled, the automatic contacts let the tip out too: measured 1.009)."""
    monkeypatch.setattr(HoleCavity, "pin_gap", property(lambda self: 3.0 * self.radius))
    paired = run(_pull_out(pin_surface="facets").with_changes(level_rest=False))
    monkeypatch.setattr(build, "_wall_rods", lambda layout: [])        # no pairs: the tips' automatic contacts
    automatic = run(_pull_out(pin_surface="facets").with_changes(level_rest=False))
    path = paired.to_dict()["theory"]["extraction"]["smoothed_peak_force"]
    pulls = [result.to_dict()["insertion"]["extraction"]["smoothed_peak_force"] for result in (paired, automatic)]
    assert _sunk(paired) and _sunk(automatic)
    assert pulls[0] == pytest.approx(path, rel=0.05)
    assert pulls[1] > 2.0 * path


def _sliding_up_the_wall(thickness: float = 5e-5, corner_radius: float = 0.005, mu_e: float = 0.2):
    """(0.35, 0.55), where the tips slide up the wall for long: the run and its path."""
    opening, friction = Opening.from_over_pi(0.55, 0.35), Friction(0.2, mu_e, None)
    params = RunParams.of(opening, material=Material(thickness=thickness), friction=friction, until="extract",
                          cavity_radius=1.0, corner_radius=corner_radius).to_plate()
    return run(params), follow_extraction(opening, friction)


@functools.lru_cache(maxsize=None)
def _slide(thickness: float, corner_radius: float, mu_e: float):
    return _sliding_up_the_wall(thickness, corner_radius, mu_e)


def _wall_phase_over_path(result, path) -> tuple[float, float]:
    """The pull while the tips slide up the wall over the path's at equal height, and how far the run's rest is
    above the natural one (the cavity's ``rest_height``)."""
    layout = ModelLayout.of(result.params)
    pulled = result.insertion.extraction
    raised = hook_rest_height(pulled) - _cavity(result.params).rest_height(layout)
    return wall_phase_over_path(pulled, path.travel, path.force, path.vertex_travel, raised), raised


def _tips_on_the_wall(result, path) -> float:
    return wall_held_share(result.insertion.extraction, result.curve.roles, path.vertex_travel)


def test_the_tips_hold_the_wall_while_they_slide_up_it():
    """Part 1's criterion on the wall: where the path's tip carries the load, the simulated wall (or, for a tip that
    arrives early, its corner) carries it in every record but a few (measured: all of them at μ_e 0.2).  The
    explanation is tested too: with the wall's automatic contacts for the tips, whose friction rows share the normal
    rows' time constant (t_f = t_c), a sliding tip is lifted off by about 2 μ v t_c (tests/test_contact_hover.py):
    both tips are then held in 9 % of the records (each tip alone touched the wall in 36–40 % of the control steps)."""
    result, path = _slide(5e-5, 0.005, 0.2)
    assert _tips_on_the_wall(result, path) > 0.99
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(build, "_wall_rods", lambda layout: [])        # no pairs: the tips' automatic contacts
        result, path = _sliding_up_the_wall()
    assert _tips_on_the_wall(result, path) < 0.6


@pytest.mark.parametrize("mu_e", [0.0, 0.2])
def test_the_wall_phase_tends_to_the_thin_path_as_the_corner_and_the_strip_thin(mu_e):
    """The path's corners are points and its shell a line; the simulated pins have a radius r and the strip a half
    thickness t/2, which move where the tip meets the corner by O(r + t/2) of travel.  Compared at equal height (with
    μ_e 0.2 friction leaves the shell at rest wedged about 0.02 R above the natural rest), the pull while the tips slide up
    the wall is above the path by an amount that shrinks with them: 6 % at r = 0.005 R, t/R = 0.0026, 2 % at a
    fifth of both (benchmarks/extraction.py --wall-phase)."""
    (coarse, raised), (fine, _) = (_wall_phase_over_path(*_slide(5e-5, 0.005, mu_e)),
                                   _wall_phase_over_path(*_slide(1e-5, 0.001, mu_e)))
    assert 0.0 < fine - 1.0 < 0.5 * (coarse - 1.0)
    assert fine - 1.0 < 0.03
    if mu_e == 0.0:
        assert abs(raised) < 1e-3      # without friction the shell rests as the unloaded shell would, on the bottom
