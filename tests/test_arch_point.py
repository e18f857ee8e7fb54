"""The arch pushed at its crown by one round indenter (issue 25, part 2), and its theory at Ψ → 0.

References: the linear theory's closed form at Ψ → 0 (pinned, and with the ends sliding), the hole's quasi-static
path (the sliding stiffness), and the simulation (thin strip) against the single-point arch's path."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mjsnap.scenario import Friction, Opening
from mjsnap.theory.arch_path import ARCH_THEORY_PSI, _weights, follow_arch_quasistatic
from mjsnap.theory.linear import predict, tip_sliding_force_slope
from mjsnap.theory.quasistatic import follow_quasistatic

LIMIT = 1e-7   # radians: where the hole's linear theory has converged to its Ψ → 0 limit


@pytest.mark.parametrize("phi, tolerance", [(0.6, 4e-4), (0.75, 4e-4), (0.9, 4e-4), (0.3, 5e-3)])
def test_the_extrapolation_to_a_closed_mouth_recovers_the_linear_limit(phi, tolerance):
    """The quadratic through Ψ̃ = 0.01, 0.015, 0.02 at Ψ = 0, applied to the linear theory's force slope and η_i,
    against the same theory at Ψ → 0 (measured 4e-4 at Φ̃ 0.6, 5e-5 at 0.9, 5e-3 at the shallow 0.3)."""
    weights = _weights()
    slopes = [predict(math.pi * psi, math.pi * phi, 5.0, math.inf).force_slope for psi in ARCH_THEORY_PSI]
    etas = [predict(math.pi * psi, math.pi * phi, 5.0, math.inf).eta_i for psi in ARCH_THEORY_PSI]
    limit = predict(LIMIT, math.pi * phi, 5.0, math.inf)
    assert np.dot(weights, slopes) == pytest.approx(limit.force_slope, rel=tolerance)
    assert np.dot(weights, etas) == pytest.approx(limit.eta_i, rel=tolerance, abs=1e-6)


@pytest.mark.parametrize("phi, psi, mu", [(0.6, 0.15, 0.1), (0.9, 0.15, 0.1), (0.6, 0.01, 0.1)])
def test_the_sliding_stiffness_is_the_paths_first_slope(phi, psi, mu):
    """With the tips sliding from ε = 0 (|η_i| > μ), the linear system with the tip's row replaced by Coulomb's law
    against the nonlinear quasi-static path's F/ε at ε = 1e-5 (kinetic = static)."""
    opening = Opening.from_over_pi(phi, psi, warn=False)
    sign = 1 if predict(opening.psi, opening.phi, mu, 1000.0).eta_i > 0 else -1
    path = follow_quasistatic(opening, Friction(mu, 1000.0, None), 2e-5, points=3)
    assert path.events[0].contact == "tip"
    assert path.states[1].force / path.states[1].eps == pytest.approx(
        tip_sliding_force_slope(opening.psi, opening.phi, mu, sign), rel=1e-3)


@pytest.mark.parametrize("mu", [5.0, 0.1])
def test_the_arch_path_starts_at_the_single_point_stiffness(mu):
    """The extrapolated path's F/ε at ε = 1e-4: the linear theory at Ψ → 0, pinned (μ 5) and with the ends sliding
    outward (μ 0.1 at Φ̃ = 0.6, η_i = −0.385)."""
    opening = Opening.from_over_pi(0.6, 1e-4, warn=False)
    path = follow_arch_quasistatic(opening, Friction(mu, 1000.0, None), 2e-4, points=3)
    pinned = predict(LIMIT, opening.phi, mu, math.inf)
    expected = pinned.force_slope if mu > abs(pinned.eta_i) else tip_sliding_force_slope(LIMIT, opening.phi, mu, -1)
    assert path.states[1].force / path.states[1].eps == pytest.approx(expected, rel=2e-3)


def test_the_crown_pin_meets_the_crown_bead_only():
    """One contact at the crown: the indenter's pin is paired with the crown's bead and nothing else, and a pinned
    run's contact roles are the two tips and the crown."""
    import mjsnap
    from mjsnap.api import run_params
    from mjsnap.engines.mujoco.build import build_mjcf

    xml = build_mjcf(run_params(scenario="arch", phi=0.6, mu_i=0.2))
    pairs = [line for line in xml.splitlines() if "<pair geom1=\"pin_" in line]
    assert pairs and all('geom1="pin_crown" geom2="crown"' in p for p in pairs if "pin_crown" in p)
    assert sum("pin_crown" in p for p in pairs) == 1
    result = mjsnap.run(scenario="arch", phi=0.6, mu_i=5.0, eps_max=0.02)
    assert not result.events                                     # the crown holds and the ends too
    assert sorted(role.name for role in result.curve.roles) == ["crown", "tip-left", "tip-right"]


@pytest.mark.parametrize("segments, within", [(60, 0.02), (120, 0.01)])
def test_the_thin_arch_against_the_single_point_path(segments, within):
    """(0.6, μ 5: pinned), thin strip, over ε ∈ [0.02, 0.1]: the run's own theory is the single-point arch's path;
    the simulated force is within 2 % of it at N = 60 (measured −0.6 … −1.6 %) and within 1 % at 2N
    (measured +0.1 … −0.7 %; the default N = 48 is −1.0 … −2.4 %): the concentrated crown load converges with the links."""
    import mjsnap

    result = mjsnap.run(scenario="arch", phi=0.6, mu_i=5.0, eps_max=0.1, segments=segments,
                        material=mjsnap.Material(thickness=5e-5))
    theory = result.to_dict()["theory"]["quasistatic"]
    assert theory["status"] == "complete" and theory["events"] == []
    eps, force = result.curve.eps, result.curve.force
    window = (eps >= 0.02) & (eps <= 0.1)
    error = force[window] / np.interp(eps[window], theory["eps"], theory["force"]) - 1.0
    assert np.abs(error).max() < within


def test_the_crown_is_held_whatever_its_halves_carry():
    """(0.75, μ 0.3), pinned to ε = 0.5: the arch's path holds its crown (each half's share of the crown's reaction,
    the hole's corner force at s = Ψ, is indeterminate as Ψ → 0: only the halves' sum, the load, is the point pin's),
    and a held corner is the hole's own pinned path: the same forces to 1e-9 where the hole's corner holds."""
    opening = Opening.from_over_pi(0.75, 0.01, warn=False)
    friction = Friction(0.3, 1000.0, 0.8)
    free = follow_quasistatic(opening, friction, 0.5)
    held = follow_quasistatic(opening, friction, 0.5, corner_held=True)
    assert free.status == held.status == "complete" and not held.events
    assert np.allclose(held.force, free.force, rtol=1e-9, atol=0.0)


def test_the_arch_path_stops_where_its_end_turns_onto_the_plate():
    """(0.9, μ 0.5), the paper's strip: the simulated force follows the arch's path over ε ∈ [0.1, 0.3] (the
    post-slip targets: median within 1 %, every sample within 2 %; measured 0.4 % and 1.5 %; below ε ≈ 0.06 the
    start rings, ±3 % about the path) until the path's end tangent passes the plate's plane (event roll,
    measured ε = 0.324 on both ends); past it the simulated contact leaves the tip for the strip's side (measured at
    ε = 0.346: 0.01 R in from the end): the whole arch's path moves its contact onto the strip's side there
    (tests/test_whole_arch.py), where the half shell's path would keep it at the end (27 % low at ε = 0.6)."""
    import mjsnap

    result = mjsnap.run(scenario="arch", phi=0.9, mu_i=0.5, eps_max=0.4)
    theory = result.to_dict()["theory"]["quasistatic"]
    rolls = [e["eps"] for e in theory["events"] if e["kind"] == "roll"]   # the whole arch's: both ends at once
    assert len(rolls) == 2 and rolls[0] == pytest.approx(rolls[1], abs=1e-9) and 0.25 < rolls[0] < 0.35
    turned = rolls[0]
    curve = result.curve
    window = (curve.eps >= 0.1) & (curve.eps <= 0.3)
    error = curve.force[window] / np.interp(curve.eps[window], theory["eps"], theory["force"]) - 1.0
    assert np.median(np.abs(error)) < 0.01 and np.abs(error).max() < 0.02
    off_the_end = curve.eps[curve.arclength[:, 1] < 0.9 * math.pi - 0.01]
    assert off_the_end.size and turned < off_the_end[0] < turned + 0.1


def test_the_hole_path_rolls_where_the_simulated_contact_leaves_the_end():
    """The roll event on the hole's own path, (0.9, 0.35), μ 5 (measured ε = 0.160): the simulated tip contact
    leaves the strip's end for its side (0.01 R in from it) within 0.05 in ε after (it is at the end at 0.15,
    0.03 R in at 0.18)."""
    import mjsnap

    result = mjsnap.run(phi=0.9, psi=0.35, mu_i=5.0, mu_e=5.0, eps_max=0.25)
    rolls = [e["eps"] for e in result.to_dict()["theory"]["quasistatic"]["events"] if e["kind"] == "roll"]
    assert len(rolls) == 1
    curve = result.curve
    off_the_end = curve.eps[curve.arclength[:, 1] < 0.9 * math.pi - 0.01]
    assert off_the_end.size and rolls[0] < off_the_end[0] < rolls[0] + 0.05


def test_the_command_line_follows_the_arch(capsys):
    """``quasistatic --scenario arch``: the single-point arch's path; its first F/ε (the ends sliding outward from
    ε = 0 at Φ̃ 0.6, μ 0.1, kinetic off) is the two-hinged arch's sliding stiffness 2/(J − μ|I1|) in closed form."""
    import json

    from mjsnap.cli import main
    from mjsnap.theory.arch import two_hinged_arch_stiffness

    assert main(["quasistatic", "--scenario", "arch", "--phi", "0.6", "--mu-i", "0.1", "--no-kinetic",
                 "--eps-max", "2e-4", "--points", "3", "--json"]) == 0
    record = json.loads(capsys.readouterr().out)
    assert record["scenario"] == "arch" and record["events"][0]["direction"] == "outward"
    assert record["force"][1] / record["eps"][1] == pytest.approx(two_hinged_arch_stiffness(0.6 * math.pi, 0.1), rel=2e-3)
