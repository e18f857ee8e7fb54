"""The nonlinear elastica against the linear theory and an independent ODE integration."""

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp

from mjsnap.scenario import Opening, Slip
from mjsnap.theory import elastica as el
from mjsnap.theory.elastica import Discretisation, PathStatus, follow_path, solve_pinned
from mjsnap.theory.linear import linear_response
from mjsnap.theory.onset import find_slip_onset

POINTS = [(0.60, 0.15), (0.75, 0.15), (0.90, 0.35), (0.70, 0.25)]


def opening(phi_t, psi_t):
    return Opening(phi=np.pi * phi_t, psi=np.pi * psi_t)


@pytest.mark.parametrize("phi_t, psi_t", POINTS)
def test_linear_stiffness_is_the_small_eps_limit(phi_t, psi_t):
    op = opening(phi_t, psi_t)
    lin = linear_response(op.psi, op.phi)
    eps = 1e-5
    state = solve_pinned(op, eps)
    assert state.converged
    for nonlinear, linear in ((state.f0x, lin.kbar_x), (state.f_lx, lin.k_x), (state.f_ly, lin.k_y)):
        scale = max(abs(float(linear)), 0.05 * float(lin.k_y))  # k_x can be near zero
        assert abs(nonlinear / eps - float(linear)) < 1e-3 * scale


def shoot(op, state, grid):
    """Integrate the elastica as an IVP from τ = 0 with the solver's forces and initial curvature."""
    kappa0 = float(grid.below.d1[0] @ state.theta_below)

    def below(t, y):
        return [y[1], -state.f0x * np.sin(y[0]), np.cos(y[0]), np.sin(y[0])]

    def above(t, y):
        return [y[1], state.f_lx * np.sin(y[0]) + state.f_ly * np.cos(y[0]), np.cos(y[0]), np.sin(y[0])]

    tol = dict(rtol=1e-12, atol=1e-13, method="DOP853")
    first = solve_ivp(below, (0, op.psi), [0.0, kappa0, 0.0, 0.0], **tol)
    start = first.y[:, -1]
    second = solve_ivp(above, (op.psi, op.phi), [start[0], start[1], 0.0, 0.0], dense_output=True, **tol)
    return first, second


@pytest.mark.parametrize("phi_t, psi_t", POINTS)
@pytest.mark.parametrize("eps", [0.05, 0.2])
def test_solution_satisfies_all_seven_conditions(phi_t, psi_t, eps):
    op = opening(phi_t, psi_t)
    grid = Discretisation.of(op)
    state = follow_path(op, eps, points=11).states[-1]
    assert state.converged and state.residual < 1e-8
    first, second = shoot(op, state, grid)
    end = second.y[:, -1]
    # ϑ(0) = 0 and the continuity of ϑ, ϑ' hold by construction of the shooting; the other four:
    assert abs(end[1] - 1.0) < 1e-7                                   # ϑ'(Φ) = 1, moment-free tip
    assert abs(first.y[2, -1] - np.sin(op.psi)) < 1e-8                # ∫₀^Ψ cos ϑ = sin Ψ
    assert abs(end[2] - (np.sin(op.phi) - np.sin(op.psi))) < 1e-8     # ∫_Ψ^Φ cos ϑ
    assert abs(end[3] - (np.cos(op.psi) - np.cos(op.phi) - eps)) < 1e-8  # ∫_Ψ^Φ sin ϑ
    # and the collocated angles are the IVP's
    assert_allclose(second.sol(grid.above.nodes)[0], state.theta_above, atol=1e-8)
    assert abs(state.theta_below[0]) < 1e-14
    assert abs(state.theta_below[-1] - state.theta_above[0]) < 1e-12


@pytest.mark.parametrize("phi_t, psi_t", POINTS)
def test_shape_integrates_back_to_the_constraint_positions(phi_t, psi_t):
    op = opening(phi_t, psi_t)
    eps = 0.15
    path = follow_path(op, eps, points=16)
    shape = path.states[-1].shape(path.grid, samples=201)
    corner = int(np.flatnonzero(shape.tau == op.psi)[0])
    assert abs(shape.x[0]) < 1e-14 and abs(shape.theta[0]) < 1e-14  # on the axis, horizontal
    assert abs(shape.x[corner] - np.sin(op.psi)) < 1e-10 and abs(shape.y[corner]) < 1e-12
    assert abs(shape.x[-1] - np.sin(op.phi)) < 1e-10
    assert abs(shape.y[-1] - (np.cos(op.psi) - np.cos(op.phi) - eps)) < 1e-10
    # inextensible: sampled polygon length approaches the arclength Φ
    length = np.hypot(np.diff(shape.x), np.diff(shape.y)).sum()
    assert abs(length - op.phi) < 1e-3 * op.phi


def test_collocation_is_converged_at_the_default_nodes():
    op = opening(0.75, 0.15)
    coarse = follow_path(op, 0.3, points=11, nodes=el.DEFAULT_NODES).states[-1]
    fine = follow_path(op, 0.3, points=11, nodes=2 * el.DEFAULT_NODES).states[-1]
    for a, b in ((coarse.f0x, fine.f0x), (coarse.f_lx, fine.f_lx), (coarse.f_ly, fine.f_ly)):
        assert abs(a - b) < 1e-9 * max(1.0, abs(b))


def test_slip_onset_is_refined_to_the_threshold():
    # (0.78, 0.2): the linear theory says the tip holds (η_i = 0.169 < 0.2), the elastica drifts past it
    op = opening(0.78, 0.20)
    path = follow_path(op, 0.3)
    assert float(linear_response(op.psi, op.phi).eta_i) < 0.2
    onset = find_slip_onset(path, 0.2, 5.0)
    assert onset is not None and onset.slip is Slip.TIP_INWARD
    assert onset.where == "tip" and onset.direction == "inward"
    assert 0.0 < onset.eps < 0.3
    before = solve_pinned(op, onset.eps - 1e-4, guess=onset.state, grid=path.grid)
    after = solve_pinned(op, onset.eps + 1e-4, guess=onset.state, grid=path.grid)
    assert before.eta_i < 0.2 < after.eta_i


def test_larger_indenter_friction_needs_larger_eps_to_fold():
    """The paper's Fig. 2a: folding needs a larger ε for a larger μ_i."""
    path = follow_path(opening(0.78, 0.20), 0.3)
    onsets = [find_slip_onset(path, mu, 5.0).eps for mu in (0.18, 0.20, 0.22)]
    assert onsets[0] < onsets[1] < onsets[2]


def test_no_slip_with_large_friction():
    path = follow_path(opening(0.75, 0.15), 0.3)
    assert find_slip_onset(path, 5.0, 5.0) is None


def test_non_convergence_is_a_status(monkeypatch):
    monkeypatch.setattr(el, "NEWTON_MAX_ITERATIONS", 1)
    path = follow_path(opening(0.75, 0.15), 0.3)
    assert path.status is PathStatus.NOT_CONVERGED
    assert "did not converge" in path.message
    assert len(path.states) >= 1 and all(s.converged for s in path.states)
