"""The strip's thickness in the linear theory and the pinned elastica (issue 25, part 3; ``theory.thick``).

References: the closed-form linear theory and the thin elastica (an independent solver: a fixed grid split at Ψ)
as the offsets vanish; the thick strip's own nonlinear pinned path as ε → 0; the simulated strip's onsets
(tests/test_thick_theory.py holds the thick path against the simulation past them)."""

import json
import math

import numpy as np
import pytest

import mjsnap
from mjsnap.cli import main
from mjsnap.scenario import Friction, Material, Opening
from mjsnap.theory.elastica import follow_path
from mjsnap.theory.linear import linear_response
from mjsnap.theory.onset import find_slip_onset
from mjsnap.theory.quasistatic import follow_quasistatic
from mjsnap.theory.quasistatic.system import ContactOffsets, HalfShell
from mjsnap.theory.thick import follow_pinned, thick_elastica

PAPER_STRIP = ContactOffsets(0.5 / 38, 0.005)
POINTS = [(0.75, 0.15), (0.6, 0.15), (0.9, 0.35), (0.8, 0.15)]


@pytest.mark.parametrize("phi, psi", POINTS)
def test_the_thin_response_is_the_closed_form(phi, psi):
    """No offsets: the linearised collocation is the appendix's closed form (corrected), to round-off."""
    opening = Opening.from_over_pi(phi, psi)
    collocated, closed = HalfShell(opening).linear_response(), linear_response(opening.psi, opening.phi)
    for name in ("kbar_x", "k_x", "k_y", "eta_i", "eta_e"):
        assert float(getattr(collocated, name)) == pytest.approx(float(getattr(closed, name)), rel=1e-9, abs=1e-11)


@pytest.mark.parametrize("phi, psi", POINTS)
def test_the_thick_response_is_the_thick_paths_first_slope(phi, psi):
    """The thick strip's response is the limit ε → 0 of its own nonlinear pinned path (F/ε and the ratios at ε = 1e-5
    within 1e-3 relative), and is converged in the collocation (20 nodes a side against 40: 1e-9)."""
    opening = Opening.from_over_pi(phi, psi)
    response = HalfShell(opening, offsets=PAPER_STRIP).linear_response()
    state = follow_pinned(opening, 1e-5, PAPER_STRIP, points=2).states[-1]
    assert state.force / 1e-5 == pytest.approx(float(response.force_slope), rel=1e-3)
    assert state.eta_i == pytest.approx(float(response.eta_i), rel=1e-3, abs=1e-4)
    assert state.eta_e == pytest.approx(float(response.eta_e), rel=1e-3, abs=1e-4)
    finer = HalfShell(opening, 40, PAPER_STRIP).linear_response()
    assert float(finer.force_slope) == pytest.approx(float(response.force_slope), rel=1e-9)


def test_the_thick_strip_is_softer_at_first_order():
    """The paper's strip (t/R = 0.026) is 3.3 % softer than the thin theory at (0.75, 0.15); halving the offsets
    halves the difference (first order in τ and r, as the thick path's test_the_thin_theory_is_the_limit)."""
    opening = Opening.from_over_pi(0.75, 0.15)
    thin = float(linear_response(opening.psi, opening.phi).force_slope)
    slopes = [float(HalfShell(opening, offsets=ContactOffsets(k * 0.5 / 38, k * 0.005)).linear_response().force_slope)
              for k in (1.0, 0.02, 0.01)]
    assert 0.02 < 1.0 - slopes[0] / thin < 0.05
    assert (slopes[1] - thin) / (slopes[2] - thin) == pytest.approx(2.0, rel=0.01)


@pytest.mark.parametrize("phi, psi, mu_i, mu_e", [(0.78, 0.20, 0.2, 5.0), (0.8, 0.15, 0.2, 5.0), (0.6, 0.15, 0.2, 0.2),
                                                  (0.633333, 0.2, 0.2, 0.2)])
def test_the_thin_limit_of_the_thick_elastica_is_the_elastica(phi, psi, mu_i, mu_e):
    """No offsets: the held quasi-static path (its grid following the contact point) is the elastica's pinned path
    (its grid split at Ψ) to 1e-9, and its onset is the elastica's to 1e-6: at ε = 0 (the linear ratios past the
    cone), later, and at (0.2, 0.633333) before the path's first step (at 6e-4: the search starts from ε = 0)."""
    opening, friction = Opening.from_over_pi(phi, psi), Friction(mu_i, mu_e)
    thick = thick_elastica(opening, friction, 0.3, ContactOffsets())
    thin_path = follow_path(opening, 0.3)
    thin = find_slip_onset(thin_path, mu_i, mu_e)
    assert np.abs(thick.path.force - thin_path.force).max() < 1e-9
    assert thick.onset.slip is thin.slip and thick.onset.eps == pytest.approx(thin.eps, abs=1e-6)


@pytest.mark.parametrize("phi, psi", [(0.78, 0.20), (0.80, 0.15)])
def test_the_thick_onset_is_the_sliding_paths_first_slip(phi, psi):
    """The pinned thick path's first slip (Brent on the held margin) is where the thick quasi-static path, with
    sliding contacts, has its first event (its own refinement), to 1e-4: there the tip can neither hold nor slide
    (the path's snap, its message names the tip); both late of the thin theory's."""
    opening, friction = Opening.from_over_pi(phi, psi), Friction(0.2, 5.0, None)
    onset = thick_elastica(opening, friction, 0.3, PAPER_STRIP).onset
    path = follow_quasistatic(opening, friction, 0.3, offsets=PAPER_STRIP)
    assert (onset.where, onset.direction) == ("tip", "inward") and "the tip can neither hold" in path.message
    assert onset.eps == pytest.approx(path.events[0].eps, abs=1e-4)
    assert onset.eps - find_slip_onset(follow_path(opening, 0.3), 0.2, 5.0).eps > 0.015


def test_a_runs_theory_is_its_own_strips():
    """A run's summary: the linear theory and the elastica of the run's strip, its offsets named; a thin strip's
    run (t = 0.001 mm) gets the paper's theory back to 1e-4."""
    thick = mjsnap.run(phi=0.8, psi=0.15, mu_i=0.2, mu_e=5.0, eps_max=0.01).to_dict()["theory"]
    assert thick["offsets"] == {"half_thickness": pytest.approx(0.5 / 38), "pin_radius": 0.005}
    expected = mjsnap.linear(phi=0.8, psi=0.15, mu_i=0.2, mu_e=5.0, material=Material())
    assert thick["force_slope"] == pytest.approx(expected.force_slope, rel=1e-12)
    thin_strip = mjsnap.run(phi=0.8, psi=0.15, mu_i=0.2, mu_e=5.0, eps_max=0.01,
                            material=Material(thickness=1e-6), corner_radius=1e-5).to_dict()["theory"]
    paper = mjsnap.linear(phi=0.8, psi=0.15, mu_i=0.2, mu_e=5.0)
    assert thin_strip["force_slope"] == pytest.approx(paper.force_slope, rel=1e-4)
    assert thin_strip["eta_i"] == pytest.approx(paper.eta_i, rel=1e-4)


def test_the_theory_commands_take_the_strip(capsys):
    """``theory`` and ``elastica`` with --thickness-mm: the thick strip's numbers and its offsets in the JSON;
    without it the paper's thin theory, as before."""
    def record(*argv) -> dict:
        assert main([*argv, "--phi", "0.8", "--psi", "0.15", "--mu-e", "5", "--json"]) == 0
        return json.loads(capsys.readouterr().out)

    thin, thick = record("theory"), record("theory", "--thickness-mm", "0.5")
    assert "offsets" not in thin and thick["offsets"]["half_thickness"] == pytest.approx(0.5 / 38)
    assert thick["force_slope"] < 0.99 * thin["force_slope"]
    elastica = record("elastica", "--thickness-mm", "0.5", "--radius-mm", "19")
    sliding = record("quasistatic", "--thickness-mm", "0.5", "--mu-i", "0.2")   # its tip slips, then sticks: a snap
    assert elastica["slip_onset"]["eps"] == pytest.approx(sliding["events"][0]["eps"], abs=1e-4)
    assert elastica["linear"]["force_slope"] == pytest.approx(thick["force_slope"], rel=1e-12)
    assert math.isclose(record("elastica")["slip_onset"]["eps"], 0.1198, abs_tol=1e-3)   # the thin elastica's
