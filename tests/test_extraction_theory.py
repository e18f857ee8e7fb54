"""The pull-out's quasi-static path (issue 24, part 3) against independent references: a closed form of where the
corners let go, the energy balance, and scipy's collocation solver (solve_bvp) on the same elastica in the
μ_e → ∞ limit (the tip held on the wall) and while the corner slides over the shell."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest
from scipy.integrate import solve_bvp

from mjsnap.scenario import Friction, Opening
from mjsnap.theory.chebyshev import _reference
from mjsnap.theory.quasistatic.extraction import ExtractionStatus, follow_extraction
from mjsnap.theory.quasistatic.extraction_system import Cavity, EndContact, HangingHalf, Reach

OPENING = Opening(0.6 * math.pi, 0.35 * math.pi)


def _path(mu_e, kinetic=None, points=301, opening=OPENING, **kw):
    return follow_extraction(opening, Friction(0.2, mu_e, kinetic), points=points, **kw)


@pytest.mark.parametrize("mu_e, cavity_radius", [(0.0, 1.0), (0.2, 1.0), (0.4, 1.0), (0.2, 1.2)])
def test_the_corners_let_go_where_the_natural_shell_passes_them(mu_e, cavity_radius):
    """The shell is released where the corners' force is zero: the natural arc with the corner at s = Ψ, its middle
    at −(1 − cos Ψ).  From the rest on the wall's bottom, y₀ = −√(R_h² − sin²Ψ) − R_h, that is a travel of
    cos Ψ + √(R_h² − sin²Ψ) + R_h − 1, whatever the friction on the way (R_h = 1.2: the shell first rises free)."""
    path = _path(mu_e, cavity_radius=cavity_radius)
    psi = OPENING.psi
    expected = math.cos(psi) + math.sqrt(cavity_radius**2 - math.sin(psi) ** 2) + cavity_radius - 1.0
    assert path.status is ExtractionStatus.RELEASED
    assert path.release_travel == pytest.approx(expected, abs=2e-4)
    assert path.states[-2].length == pytest.approx(psi, abs=0.02)
    kinds = [e.kind for e in path.events]
    assert kinds[-1] == "release" and "vertex" in kinds
    if cavity_radius > 1.0:
        assert kinds[0] == "touch"


def test_the_energy_balance_closes_and_converges_with_the_step():
    """The hook's work = the bending energy gained + friction's work (μ_k N × slide on the wall and over the corner):
    the remainder is the path's discretisation, and falls as the steps shrink."""
    shorter = Opening(0.55 * math.pi, OPENING.psi)   # its tip snaps over the corner: the jump's loss is booked
    for mu_e, kinetic, opening in ((0.2, None, OPENING), (0.2, 0.8, OPENING), (0.4, None, OPENING),
                                   (0.2, None, shorter)):
        coarse, fine = _path(mu_e, kinetic, 301, opening), _path(mu_e, kinetic, 1201, opening)
        assert abs(coarse.unaccounted) <= 2e-3 * coarse.work
        assert abs(fine.unaccounted) < abs(coarse.unaccounted)
        assert fine.peak[0] == pytest.approx(coarse.peak[0], rel=1e-3)
    # frictionless, the pull is conservative: the shell comes out as it went in, unbent, and the work returns to 0
    frictionless = _path(0.0, points=1201)
    energy = max(s.energy for s in frictionless.states)
    assert frictionless.states[-2].energy < 1e-3 * energy
    assert abs(frictionless.work) < 2e-3 * energy


def _pinned_bvp(length, y0, tip, guess_force):
    """ϑ'' = P_x sin ϑ − P_y cos ϑ on [0, L], ϑ(0) = 0, ϑ'(L) = 1, the middle at (0, y₀), the end at ``tip``."""
    s = np.linspace(0.0, length, 41)

    def rhs(_, y, p):
        theta, kappa, x, yy = y
        return np.vstack([kappa, p[0] * np.sin(theta) - p[1] * np.cos(theta), np.cos(theta), np.sin(theta)])

    def bc(a, b, p):
        return np.array([a[0], a[2], a[3] - y0, b[1] - 1.0, b[2] - tip[0], b[3] - tip[1]])

    y = np.vstack([s, np.ones_like(s), np.sin(s), y0 + 1.0 - np.cos(s)])
    solution = solve_bvp(rhs, bc, s, y, p=np.array(guess_force), tol=1e-10, max_nodes=20000)
    assert solution.success
    return solution.p


def test_an_infinitely_rough_wall_holds_the_tip_as_a_pin():
    """μ_e → ∞: the tip never slides from where it rested, and the path is the elastica pinned there."""
    path = _path(1e3, points=301, travel_max=0.1)
    rest = path.states[0]
    tip = (math.sin(OPENING.phi), rest.y0 + 1.0 - math.cos(OPENING.phi))
    for state in path.states[5::5]:
        assert state.end.reach is Reach.WALL and state.end.sign == 0
        p_x, p_y = _pinned_bvp(OPENING.phi, state.y0, tip, state.z[-4:-2])
        assert -2.0 * p_y == pytest.approx(state.hook_force, rel=1e-6)


def test_the_corner_sliding_over_the_shell_matches_solve_bvp():
    """While the corner slides toward the middle, the loaded part [0, s_c] ends on the corner with P·t = −μ_k P·n
    (P the corner's push, n the shell's inner normal): solve_bvp on the rescaled interval with s_c unknown."""
    mu = 0.2 * 0.8
    path = _path(0.2, 0.8)
    corner = [s for s in path.states if s.end.reach is Reach.CORNER and s.end.sign == -1]
    for state in corner[5::20]:
        y0 = state.y0

        def rhs(_, y, p):
            p_x, p_y, length = p
            theta, kappa, x, yy = y
            return length * np.vstack([kappa, p_x * np.sin(theta) - p_y * np.cos(theta), np.cos(theta), np.sin(theta)])

        def bc(a, b, p):
            p_x, p_y, length = p
            t, n = (math.cos(b[0]), math.sin(b[0])), (-math.sin(b[0]), math.cos(b[0]))
            tangential, normal = p_x * t[0] + p_y * t[1], p_x * n[0] + p_y * n[1]
            return np.array([a[0], a[2], a[3] - y0, b[1] - 1.0, b[2] - math.sin(OPENING.psi), b[3],
                             tangential + mu * normal])

        u = np.linspace(0.0, 1.0, 41)
        theta = np.interp(u, 0.5 * (_reference(24)[0] + 1.0), state.z[:25])
        length = state.length
        x = np.concatenate([[0.0], np.cumsum(0.5 * (np.cos(theta[1:]) + np.cos(theta[:-1])) * np.diff(u) * length)])
        y = y0 + np.concatenate([[0.0], np.cumsum(0.5 * (np.sin(theta[1:]) + np.sin(theta[:-1])) * np.diff(u) * length)])
        guess = np.vstack([theta, np.gradient(theta, u) / length, x, y])
        solution = solve_bvp(rhs, bc, u, guess, p=np.array([*state.z[-4:-2], length]), tol=1e-10, max_nodes=20000)
        assert solution.success
        assert -2.0 * solution.p[1] == pytest.approx(state.hook_force, rel=1e-6, abs=1e-9)
        assert solution.p[2] == pytest.approx(state.length, abs=1e-7)


def test_the_tip_snaps_over_the_corner_where_the_corner_branch_began_lower():
    """At Φ̃ = 0.55 the tip reaches the corner at a travel of 0.259 R, pulling 0.189; the corner's branch on the
    shell (the corner off the tip) exists from a lower travel, so the shell jumps onto it at that height: the
    same hook height, the corner 3e-3 R off the tip, the pull 0.103, and the jump gives up bending energy."""
    path = _path(0.2, opening=Opening(0.55 * math.pi, OPENING.psi), points=1201)
    snap = next(e for e in path.events if e.kind == "snap")
    k = next(i for i, s in enumerate(path.states) if s.end.reach is Reach.VERTEX)
    vertex, onto = path.states[k], path.states[k + 1]
    assert snap.travel == vertex.travel == onto.travel
    assert onto.end.reach is Reach.CORNER and 1e-3 < vertex.length - onto.length < 1e-2
    assert onto.hook_force < 0.6 * vertex.hook_force and path.snap_loss > 0
    assert path.peak == (vertex.hook_force, vertex.travel)
    # continued back below the vertex's height, the corner's branch is still there, the corner still off the tip
    opening = Opening(0.55 * math.pi, OPENING.psi)
    system = HangingHalf(opening, Cavity.of(opening, 1.0))
    z = onto.z
    for y0 in np.linspace(onto.y0, onto.y0 - 2e-3, 5)[1:]:
        z, _, ok = system.solve(z, float(y0), EndContact(Reach.CORNER, -1), 0.2)
        assert ok and z[-2] < opening.phi


def test_the_holes_friction_raises_the_pull():
    """The extraction's peak grows with the hole's friction: the wall and the corners slide on the shell."""
    peaks = [_path(mu).peak[0] for mu in (0.0, 0.1, 0.2, 0.4)]
    assert all(a < b for a, b in zip(peaks, peaks[1:]))


def test_once_the_corners_are_on_the_shell_its_length_no_longer_matters():
    """The arc beyond the corner is free, so the corner phase is the same elastica on [0, s_c] for every Φ."""
    shorter = _path(0.2, opening=Opening(0.55 * math.pi, OPENING.psi))
    longer = _path(0.2)
    for travel in (0.4, 0.6, 0.8):
        a, b = (next(s for s in p.states if abs(s.travel - travel) < 1e-9) for p in (shorter, longer))
        assert a.end.reach is Reach.CORNER and b.end.reach is Reach.CORNER
        assert a.hook_force == pytest.approx(b.hook_force, rel=1e-8, abs=1e-10)


def test_what_the_model_leaves_out_is_a_status_not_a_number():
    narrow = _path(0.2, cavity_radius=0.9)
    assert narrow.status is ExtractionStatus.NOT_MODELLED and "narrower" in narrow.message
    wide = follow_extraction(Opening(0.7 * math.pi, 0.35 * math.pi), Friction(0.2, 0.2))
    assert wide.status is ExtractionStatus.NOT_MODELLED and "cannot rest" in wide.message
    assert wide.summary()["peak_force"] is None and "no peak" in repr(wide)   # a path with no state says so


def test_quasistatic_until_extract_on_the_command_line():
    out = subprocess.run([sys.executable, "-m", "mjsnap", "quasistatic", "--phi", "0.6", "--psi", "0.35", "--mu-e",
                          "0.2", "--no-kinetic", "--until", "extract", "--json"], capture_output=True, text=True,
                         check=True).stdout
    record = json.loads(out)["extraction"]
    path = _path(0.2)
    assert record["peak_force"] == pytest.approx(path.peak[0], rel=1e-9)
    assert record["status"] == "released" and len(record["travel"]) == len(record["hook_force"])


@pytest.mark.parametrize("phi, mu_e", [(0.6, 1.5), (0.6, 2.0), (0.55, 1.0)])
def test_a_rough_wall_ends_the_path_with_a_status_and_a_closed_energy_account(phi, mu_e):
    """μ_e 1-2 (allowed up to 1e3): the path used to raise (Brent's bracket with one sign; a step of zero length)
    or, past the point where the wall's contact can neither hold nor slide, alternate held and sliding states at the
    cone's edge with the energy account off by up to 47 % of the work.  Now it ends with a status, its events are
    the accepted states' (in order of travel), and the energy balance closes as on the other paths."""
    path = _path(mu_e, opening=Opening(phi * math.pi, OPENING.psi))
    assert path.status in (ExtractionStatus.SNAPPED, ExtractionStatus.RELEASED, ExtractionStatus.HELD)
    assert abs(path.unaccounted) <= 2e-3 * path.work
    assert np.all(np.diff([e.travel for e in path.events]) >= -1e-12)
    assert np.all(np.diff(path.travel) > 0)


def test_a_wall_contact_that_can_neither_hold_nor_slide_ends_where_the_kinetic_path_slips():
    """At μ_e 2 the tip, held on the wall, reaches its cone at a travel of 2.596 R, and the slide that would follow
    reverses at once: it slips dynamically.  The path ends there in a snap; with kinetic friction 0.8 the same slip
    leaves no equilibrium at all (a limit point) at the same travel, and a rougher wall (2.5) holds to its own limit
    point just after it."""
    static, kinetic, rougher = _path(2.0), _path(2.0, 0.8), _path(2.5)
    assert static.status is ExtractionStatus.SNAPPED and "can neither hold" in static.message
    assert [e.kind for e in static.events][-2:] == ["slip", "snap"]
    assert static.travel[-1] == pytest.approx(kinetic.travel[-1], abs=1e-3)
    assert 0.0 <= rougher.travel[-1] - static.travel[-1] < 0.01
