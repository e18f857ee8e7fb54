"""Linear-response theory against independent references: quadrature, the paper's own ϑ₁±."""

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.integrate import quad

from mjsnap.scenario.modes import Mode, Slip, paper_mode_code
from mjsnap.theory.linear import constraint_matrix, linear_response, predict

POINTS = [(0.15, 0.60), (0.15, 0.75), (0.35, 0.90), (0.10, 0.55), (0.25, 0.80), (0.05, 0.95), (0.45, 0.50)]


def theta1_paper(tau, psi, phi, kbar, kx, ky):
    """The paper's appendix eqs. (A3) and (A6), typed in as printed."""
    edge_curvature = kx * (np.cos(phi) - np.cos(psi)) - ky * (np.sin(phi) - np.sin(psi))
    if tau < psi:
        return -kbar * (tau * np.cos(psi) - np.sin(tau)) + edge_curvature * tau
    return (kx * (tau * np.cos(phi) - np.sin(tau) - (psi * np.cos(psi) - np.sin(psi)))
            - ky * (tau * np.sin(phi) + np.cos(tau) - (psi * np.sin(psi) + np.cos(psi)))
            - kbar * (psi * np.cos(psi) - np.sin(psi)))


def c_by_quadrature(psi, phi):
    c = np.zeros((3, 3))
    for col, unit in enumerate(np.eye(3)):
        c[0, col] = quad(lambda t: theta1_paper(t, psi, phi, *unit) * np.sin(t), 0, psi, epsabs=1e-13, epsrel=1e-13)[0]
        c[1, col] = quad(lambda t: theta1_paper(t, psi, phi, *unit) * np.sin(t), psi, phi, epsabs=1e-13, epsrel=1e-13)[0]
        c[2, col] = quad(lambda t: theta1_paper(t, psi, phi, *unit) * np.cos(t), psi, phi, epsabs=1e-13, epsrel=1e-13)[0]
    return c


@pytest.mark.filterwarnings("ignore::scipy.integrate.IntegrationWarning")
@pytest.mark.parametrize("psi_t, phi_t", POINTS)
def test_closed_form_matrix_matches_quadrature_of_first_order_solutions(psi_t, phi_t):
    psi, phi = np.pi * psi_t, np.pi * phi_t
    assert_allclose(constraint_matrix(psi, phi), c_by_quadrature(psi, phi), rtol=0, atol=1e-10)


def test_theta1_paper_is_continuous_at_the_corner_with_its_stated_constant():
    # (A6) contains −k̄ₓ(Ψ cos Ψ − sin Ψ) + ... which must equal ϑ₁⁻(Ψ): check the paper's pair is consistent
    psi, phi = 0.2 * np.pi, 0.7 * np.pi
    for unit in np.eye(3):
        below = theta1_paper(psi - 1e-12, psi, phi, *unit)
        above = theta1_paper(psi, psi, phi, *unit)
        assert abs(below - above) < 1e-10


def test_paper_printed_matrix_gives_negative_ky():
    """Pitfall 1: the appendix's printed elements are not the integrals of its own ϑ₁±."""
    psi, phi = 0.15 * np.pi, 0.75 * np.pi
    cp, sp, cf, sf = np.cos(psi), np.sin(psi), np.cos(phi), np.sin(phi)
    def q(f, a, b):
        return quad(f, a, b)[0]

    printed = np.array([
        [q(lambda t: (t * cp - np.sin(t)) * np.sin(t), 0, psi), q(lambda t: t * (cf - cp) * np.sin(t), 0, psi),
         q(lambda t: t * (sf - sp) * np.sin(t), 0, psi)],
        [q(lambda t: (psi * cp - sp) * np.sin(t), psi, phi),
         q(lambda t: (psi * (cf - cp) + t * cf - np.sin(t)) * np.sin(t), psi, phi),
         q(lambda t: (psi * (sf - sp) + t * sf + np.cos(t)) * np.sin(t), psi, phi)],
        [q(lambda t: (psi * cp - sp) * np.cos(t), psi, phi),
         q(lambda t: (psi * (cf - cp) + t * cf - np.sin(t)) * np.cos(t), psi, phi),
         q(lambda t: (psi * (sf - sp) + t * sf + np.cos(t)) * np.cos(t), psi, phi)],
    ])
    k_printed = np.linalg.solve(printed, [0, 0, -1])
    assert k_printed[2] < 0
    assert float(linear_response(psi, phi).k_y) > 0
    assert not np.allclose(printed, constraint_matrix(psi, phi), atol=1e-3)


def test_ky_positive_over_the_paper_range():
    psi, phi = np.meshgrid(np.linspace(0.10, 0.35, 60) * np.pi, np.linspace(0.55, 0.90, 60) * np.pi)
    response = linear_response(psi, phi)
    assert np.all(response.k_y > 0)
    # the corner pushes the shell up and toward the axis: positive normal force everywhere
    normal = (response.k_x + response.kbar_x) * np.sin(psi) + response.k_y * np.cos(psi)
    assert np.all(normal > 0)


def test_continuous_in_psi_down_to_small_psi():
    psi = np.linspace(0.002, 0.12, 400) * np.pi
    response = linear_response(psi, 0.75 * np.pi)
    for field in (response.k_y, response.k_x, response.eta_i):
        assert np.all(np.isfinite(field))
        # no jumps: successive differences stay on the scale of a smooth curve's
        step = np.abs(np.diff(field))
        assert step.max() < 10 * np.median(step) + 1e-12
    # as Ψ → 0 the hole closes to a point contact: k_y stays finite and positive
    assert 0 < response.k_y[0] < 10 * response.k_y[-1]


def test_vectorised_matches_pointwise():
    psi = np.array([0.1, 0.2, 0.3]) * np.pi
    phi = np.array([[0.6], [0.8]]) * np.pi
    grid = linear_response(psi, phi)
    assert grid.k_y.shape == (2, 3)
    for i in range(2):
        for j in range(3):
            single = linear_response(psi[j], phi[i, 0])
            assert_allclose(grid.eta_e[i, j], single.eta_e, rtol=1e-14)


def test_paper_rule_on_constructed_ratios():
    eta_i = np.array([0.3, 0.0, -0.3, 0.0, -0.3, 0.1])
    eta_e = np.array([0.0, 0.0, 0.0, 0.3, 0.3, -0.9])
    assert paper_mode_code(eta_i, eta_e, 0.2, 0.2).tolist() == [0, 1, 2, 0, 0, 1]


def test_predict_reports_reverse_corner_slip_separately():
    # at (0.15, 0.75) the tip holds (|η_i| < 0.2) while the corner needs η_e ≈ −1.16 < −μ_e
    p = predict(0.15 * np.pi, 0.75 * np.pi, 0.2, 0.2)
    assert abs(float(p.response.eta_i)) < 0.2 and float(p.response.eta_e) < -0.2
    assert p.mode is Mode.PINNING and p.slip is Slip.EDGE_OUTWARD
    # with enough corner friction the same point is plain pinning
    held = predict(0.15 * np.pi, 0.75 * np.pi, 0.2, 5.0)
    assert held.mode is Mode.PINNING and held.slip is None


def test_theory_never_imports_mujoco():
    import subprocess
    import sys

    code = "import sys, mjsnap.theory, mjsnap.theory.phase; sys.exit('mujoco' in sys.modules)"
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0
