"""The quasi-static path with sliding contacts, against the pinned elastica, itself solved directly, and energy."""

import numpy as np
import pytest

from mjsnap.scenario import Friction, Opening
from mjsnap.theory.elastica import follow_path
from mjsnap.theory.onset import find_slip_onset
from mjsnap.theory.quasistatic import ContactState, EventKind, HalfShell, QuasiStaticStatus, follow_quasistatic
from mjsnap.theory.quasistatic.system import ContactOffsets


def test_until_the_first_slip_it_is_the_pinned_elastica():
    """(0.80, 0.15), μ_i = 0.18, corners held: the tip holds until the elastica's onset, then slides inward."""
    opening, friction = Opening.from_over_pi(0.80, 0.15), Friction(0.18, 5.0)
    path = follow_quasistatic(opening, friction, 0.2, points=41)
    pinned = follow_path(opening, 0.2, points=41)
    onset = find_slip_onset(pinned, friction.mu_i, friction.mu_e)
    first = path.first_event
    assert (first.contact, first.kind, first.direction) == ("tip", "slip", "inward")
    assert first.eps == pytest.approx(onset.eps, abs=1e-4)
    before = path.eps <= first.eps
    assert before.sum() > 5
    assert np.allclose(path.force[before], pinned.force[: before.sum()], rtol=1e-9, atol=1e-12)
    after = path.eps > first.eps + 0.02
    assert np.all(path.force[after] < np.interp(path.eps[after], pinned.eps, pinned.force))  # sliding is softer


def test_with_every_contact_sliding_the_state_has_no_history():
    """(0.6, 0.15), μ = 0.2, kinetic off: both contacts slide from ε = 0; a direct solve at ε equals the path."""
    opening, friction = Opening.from_over_pi(0.6, 0.15), Friction(0.2, 0.2, None)
    path = follow_quasistatic(opening, friction, 0.3, points=61)
    assert {(e.contact, e.eps) for e in path.events} == {("tip", 0.0), ("edge", 0.0)}
    last = path.states[-1]
    assert last.tip.sliding and last.edge.sliding
    # another history: the corners held (s_c = Ψ) while the tips slide to ε = 0.15, then let go
    system = HalfShell(opening)
    z, edge = system.unloaded(), ContactState(0, opening.psi)
    for eps in np.linspace(0.005, 0.3, 60):
        if eps > 0.15:
            edge = last.edge
        z, _, ok = system.solve(z, eps, last.tip, edge, 0.2, 0.2)
        assert ok
    assert system.split(z)[5] != opening.psi   # the corner slid after all
    assert np.allclose(z, last.z, atol=1e-8)
    coarse = follow_quasistatic(opening, friction, 0.3, points=7)
    assert coarse.force[-1] == pytest.approx(path.force[-1], rel=1e-9)


@pytest.mark.parametrize("phi, psi", [(0.6, 0.15), (0.75, 0.15), (0.9, 0.35)])
def test_as_friction_grows_it_becomes_the_pinned_elastica(phi, psi):
    opening = Opening.from_over_pi(phi, psi)
    path = follow_quasistatic(opening, Friction(1e3, 1e3), 0.3, points=31)
    pinned = follow_path(opening, 0.3, points=31)
    # an end turning onto the indenter (at (0.9, 0.35), ε = 0.160) is no slip: the path goes on held
    assert all(e.kind is EventKind.ROLL for e in path.events) and path.status is QuasiStaticStatus.COMPLETE
    assert np.allclose(path.force, pinned.force, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("phi, psi, friction", [
    (0.6, 0.15, Friction(0.2, 0.2, None)),   # tips and corners slide outward
    (0.75, 0.15, Friction(0.2, 0.2)),        # the corners slide out of the hole, the tips hold (kinetic 0.16)
    (0.9, 0.35, Friction(0.2, 0.2)),         # everything slides inward: the shell folds into the hole
])
def test_the_indenter_work_is_the_bending_energy_plus_what_friction_dissipates(phi, psi, friction):
    """f_Ly dε = dE + μ_i f_Ly |dx_tip| + μ_e f_n |ds_c| (half shell), by central differences at fixed contact states."""
    opening = Opening.from_over_pi(phi, psi)
    path = follow_quasistatic(opening, friction, 0.3, points=31)
    system = HalfShell(opening)
    kinetic = friction.kinetic_ratio or 1.0
    mu_i, mu_e = kinetic * friction.mu_i, kinetic * friction.mu_e
    for state in path.states[5::8]:
        d = 1e-5
        ends = [system.solve(state.z, state.eps + k * d, state.tip, state.edge, mu_i, mu_e)[0] for k in (-1, 1)]
        energy = [system.bending_energy(z) for z in ends]
        tip_x = [system.split(z)[6] for z in ends]
        s_c = [system.split(z)[5] for z in ends]
        rate = lambda values: (values[1] - values[0]) / (2 * d)  # noqa: E731
        dissipated = (mu_i * state.f_ly * abs(rate(tip_x)) * state.tip.sliding
                      + mu_e * state.edge_normal * abs(rate(s_c)) * state.edge.sliding)
        assert state.f_ly == pytest.approx(rate(energy) + dissipated, rel=1e-6)


def test_a_held_contact_stays_held_and_a_sliding_one_moves_its_way():
    opening, friction = Opening.from_over_pi(0.75, 0.15), Friction(0.2, 0.2)
    path = follow_quasistatic(opening, friction, 0.3, points=31)
    x = np.array([s.tip_x for s in path.states])
    s_c = np.array([s.s_c for s in path.states])
    assert np.ptp(x) < 1e-12                  # the tips hold (η_i inside the cone all the way)
    assert np.all(np.diff(s_c[1:]) < 0)       # the corners slide out of the hole: s_c falls
    assert all(abs(s.eta_e) == pytest.approx(0.16) for s in path.states[1:])  # on the kinetic cone


def test_contact_states_are_named():
    assert ContactState().name == "held" and ContactState(1).name == "sliding inward"


@pytest.mark.parametrize("offsets", [ContactOffsets(), ContactOffsets(0.0132, 0.005)], ids=("thin", "thick"))
@pytest.mark.parametrize("tip", [ContactState(0, 0.7), ContactState(1), ContactState(-1)], ids=lambda c: c.name)
@pytest.mark.parametrize("edge", [ContactState(0, 0.5), ContactState(1), ContactState(-1)], ids=lambda c: c.name)
def test_the_jacobian_is_the_complex_step_derivative_of_the_residual(tip, edge, offsets):
    """The Newton solves use a Jacobian written by hand; the reference is the complex-step derivative of the
    residual (exact to round-off: no difference is taken), at states away from any solution; thin, and with the
    contacts off the centreline (the paper's strip and pins)."""
    shell = HalfShell(Opening.from_over_pi(0.75, 0.15), offsets=offsets)
    rng = np.random.default_rng(7)
    step = 1e-30
    for _ in range(3):
        z = shell.unloaded() + 0.1 * rng.standard_normal(shell.size)
        args = (0.05, tip, edge, 0.3, 0.4)
        residual, jacobian = shell.jacobian(z, *args)
        probes = z[None, :] + 1j * step * np.eye(z.size)
        reference = shell.residual(probes, *args).imag.T / step
        np.testing.assert_array_equal(residual, shell.residual(z, *args))
        assert np.abs(jacobian - reference).max() <= 1e-13 * np.abs(reference).max()


def test_a_contact_that_can_neither_hold_nor_slide_ends_the_path_once():
    """The arch at (0.9, μ 0.5), kinetic 0.8 (issue 25): near ε = 0.872 the held tip is past its static cone, and
    sliding inward at the kinetic coefficient its slide reverses.  No quasi-static state follows: the path stops
    with one snap event and says why, instead of 216 slip and stick events recorded once per try."""
    from mjsnap.scenario.scenario import ARCH_INDENTER_MU

    opening = Opening.from_over_pi(0.9, 0.01, warn=False)   # the mouth of the arch's two-pin grip (issue 25)
    friction = Friction(0.5, ARCH_INDENTER_MU, 0.8)
    path = follow_quasistatic(opening, friction, 1.2, points=121)
    # (the end turned onto the plate at ε ≈ 0.31 before it, a roll event: the snap is the event loop's test, not a
    # reference for the arch, whose strip lies on its side by then, tests/test_arch_point.py)
    assert [e.kind for e in path.events] == [EventKind.ROLL, EventKind.SNAP]
    assert path.status is QuasiStaticStatus.SNAPPED and "the tip can neither hold" in path.message
    last = path.states[-1]
    # the explanation, checked on the equations: a little deeper, held is past the cone and the slide reverses
    system, eps = HalfShell(opening), last.eps + 2e-3
    held, _, ok_held = system.solve(last.z, eps, last.tip, last.edge, 0.4, ARCH_INDENTER_MU)
    sliding, _, ok_sliding = system.solve(last.z, eps, ContactState(1, 0.0), last.edge, 0.4, ARCH_INDENTER_MU)
    assert ok_held and ok_sliding
    assert abs(system.ratios(held)[0]) > friction.mu_i
    assert system.split(sliding)[6] > last.tip_x   # sliding "inward", the tip moves out: the slide reverses
