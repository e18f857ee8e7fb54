"""The nonlinear elastica of the pinned half shell (paper section IV.A).

On 0 ≤ τ = s/R ≤ Φ, with forces in units of B/R²:

    ϑ'' = −f₀ₓ sin ϑ                     (0 ≤ τ < Ψ)
    ϑ'' =  f_Lx sin ϑ + f_Ly cos ϑ       (Ψ ≤ τ < Φ)

with ϑ(0) = 0, ϑ'(Φ) = 1, ϑ and ϑ' continuous at Ψ, and the three position
constraints ∫₀^Ψ cos ϑ = sin Ψ, ∫_Ψ^Φ cos ϑ = sin Φ − sin Ψ,
∫_Ψ^Φ sin ϑ = cos Ψ − cos Φ − ε.  Both contacts are pinned material points.

Each side is discretised by Chebyshev–Lobatto collocation and the whole system
(2n + 5 unknowns: the nodal angles and the three forces) is solved by Newton's
method with its exact Jacobian.  Non-convergence is reported as a status.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np

from ..scenario.shell import Opening
from .chebyshev import Grid
from .linear import first_order_angle, linear_response, slip_ratios

#: Collocation nodes per side.  tests/test_elastica.py shows 20 is at round-off.
DEFAULT_NODES = 20
NEWTON_TOLERANCE = 1e-11
NEWTON_MAX_ITERATIONS = 25
RESIDUAL_TOLERANCE = 1e-8


class PathStatus(enum.StrEnum):
    COMPLETE = "complete"
    NOT_CONVERGED = "not_converged"
    CONTACT_LOST = "contact_lost"


_PATH_MESSAGES = {
    PathStatus.COMPLETE: "followed to eps_max",
    PathStatus.NOT_CONVERGED: "Newton's method did not converge, even with smaller continuation steps",
    PathStatus.CONTACT_LOST: "a contact force turned tensile: the pinned-contact model no longer applies",
}


@dataclass(frozen=True)
class Discretisation:
    """The two collocation grids of one opening: ``below`` on [0, Ψ], ``above`` on [Ψ, Φ]."""

    opening: Opening
    below: Grid
    above: Grid

    @classmethod
    def of(cls, opening: Opening, nodes: int = DEFAULT_NODES) -> "Discretisation":
        return cls(opening, Grid.on(0.0, opening.psi, nodes), Grid.on(opening.psi, opening.phi, nodes))


@dataclass(frozen=True)
class Shape:
    """A half shell's centreline: arrays of shape (m,) over τ = s/R in [0, Φ].

    ``x`` from the symmetry axis and ``y`` from the height of the corners, in units of R;
    ``theta`` is the tangent angle in radians.
    """

    tau: np.ndarray
    x: np.ndarray
    y: np.ndarray
    theta: np.ndarray


@dataclass(frozen=True)
class ElasticaState:
    """The pinned equilibrium at one ε.

    Forces are in units of B/R² on the right half shell: ``f0x`` from the left half,
    (``f_lx``, −``f_ly``) from the indenter on the tip.  ``theta_below`` and
    ``theta_above`` are the nodal tangent angles of the two collocation grids.
    """

    eps: float
    f0x: float
    f_lx: float
    f_ly: float
    theta_below: np.ndarray
    theta_above: np.ndarray
    eta_i: float
    eta_e: float
    corner_normal: float
    residual: float
    iterations: int
    converged: bool

    @property
    def force(self) -> float:
        """F_y R²/B, both tips together."""
        return 2.0 * self.f_ly

    def shape(self, grid: Discretisation, samples: int = 101) -> Shape:
        """The centreline at ``samples`` points, uniform in τ on each side of the corner (a sample).

        Positions are integrated spectrally from the nodal angles.
        """
        x_below = _cumulative(grid.below, np.cos(self.theta_below))
        y_below = _cumulative(grid.below, np.sin(self.theta_below))
        # x = 0 on the axis (τ = 0); y = 0 at the corner (τ = Ψ)
        sides = (
            (grid.below, self.theta_below, x_below, y_below - y_below[-1]),
            (grid.above, self.theta_above,
             x_below[-1] + _cumulative(grid.above, np.cos(self.theta_above)),
             _cumulative(grid.above, np.sin(self.theta_above))),
        )
        psi, phi = grid.opening.psi, grid.opening.phi
        below_count = max(2, round(samples * psi / phi))  # the corner τ = Ψ is always a sample
        tau = np.concatenate([np.linspace(0.0, psi, below_count)[:-1], np.linspace(psi, phi, samples - below_count + 1)])
        on_side = (tau < grid.opening.psi, tau >= grid.opening.psi)
        theta, x, y = np.empty(samples), np.empty(samples), np.empty(samples)
        for mask, (side, theta_nodes, x_nodes, y_nodes) in zip(on_side, sides):
            theta[mask] = side.interpolate(theta_nodes, tau[mask])
            x[mask] = side.interpolate(x_nodes, tau[mask])
            y[mask] = side.interpolate(y_nodes, tau[mask])
        return Shape(tau=tau, x=x, y=y, theta=theta)


def _cumulative(grid: Grid, values: np.ndarray) -> np.ndarray:
    """∫_a^τ values at the nodes, exact for polynomials of the grid's degree."""
    system = grid.d1.copy()
    system[0] = 0.0
    system[0, 0] = 1.0
    rhs = values.copy()
    rhs[0] = 0.0
    return np.linalg.solve(system, rhs)


def _residual_and_jacobian(z: np.ndarray, grid: Discretisation, eps: float) -> tuple[np.ndarray, np.ndarray]:
    n1 = grid.below.nodes.size
    a, b = z[:n1], z[n1 : 2 * n1]
    f0x, f_lx, f_ly = z[2 * n1 :]
    psi, phi = grid.opening.psi, grid.opening.phi
    size = z.size
    res = np.empty(size)
    jac = np.zeros((size, size))
    ia, ib = slice(0, n1), slice(n1, 2 * n1)
    interior = slice(1, n1 - 1)
    rows_a = np.arange(1, n1 - 1)
    rows_b = rows_a + (n1 - 2)
    sa, ca, sb, cb = np.sin(a), np.cos(a), np.sin(b), np.cos(b)

    # ODE residuals at the interior nodes of each side
    res[rows_a - 1] = grid.below.d2[interior] @ a + f0x * sa[interior]
    jac[rows_a - 1, ia] = grid.below.d2[interior]
    jac[rows_a - 1, rows_a] += f0x * ca[interior]
    jac[rows_a - 1, 2 * n1] = sa[interior]
    res[rows_b - 1] = grid.above.d2[interior] @ b - f_lx * sb[interior] - f_ly * cb[interior]
    jac[rows_b - 1, ib] = grid.above.d2[interior]
    jac[rows_b - 1, n1 + rows_a] -= f_lx * cb[interior] - f_ly * sb[interior]
    jac[rows_b - 1, 2 * n1 + 1] = -sb[interior]
    jac[rows_b - 1, 2 * n1 + 2] = -cb[interior]

    r = 2 * (n1 - 2)
    # ϑ(0) = 0; continuity of ϑ and ϑ' at Ψ; ϑ'(Φ) = 1
    res[r] = a[0]
    jac[r, 0] = 1.0
    res[r + 1] = a[-1] - b[0]
    jac[r + 1, n1 - 1], jac[r + 1, n1] = 1.0, -1.0
    res[r + 2] = grid.below.d1[-1] @ a - grid.above.d1[0] @ b
    jac[r + 2, ia], jac[r + 2, ib] = grid.below.d1[-1], -grid.above.d1[0]
    res[r + 3] = grid.above.d1[-1] @ b - 1.0
    jac[r + 3, ib] = grid.above.d1[-1]
    # the three position constraints
    wa, wb = grid.below.weights, grid.above.weights
    res[r + 4] = wa @ ca - np.sin(psi)
    jac[r + 4, ia] = -wa * sa
    res[r + 5] = wb @ cb - (np.sin(phi) - np.sin(psi))
    jac[r + 5, ib] = -wb * sb
    res[r + 6] = wb @ sb - (np.cos(psi) - np.cos(phi) - eps)
    jac[r + 6, ib] = wb * cb
    return res, jac


def _newton(z: np.ndarray, grid: Discretisation, eps: float) -> tuple[np.ndarray, float, int, bool]:
    """Newton's method; returns (z, max |residual|, iterations, converged)."""
    for iteration in range(1, NEWTON_MAX_ITERATIONS + 1):
        res, jac = _residual_and_jacobian(z, grid, eps)
        try:
            step = np.linalg.solve(jac, -res)
        except np.linalg.LinAlgError:
            return z, float(np.abs(res).max()), iteration, False
        z = z + step
        if not np.all(np.isfinite(z)):
            return z, np.inf, iteration, False
        if np.abs(step).max() < NEWTON_TOLERANCE * (1.0 + np.abs(z).max()):
            residual = float(np.abs(_residual_and_jacobian(z, grid, eps)[0]).max())
            return z, residual, iteration, residual < RESIDUAL_TOLERANCE
    return z, float(np.abs(_residual_and_jacobian(z, grid, eps)[0]).max()), NEWTON_MAX_ITERATIONS, False


def _state(z: np.ndarray, grid: Discretisation, eps: float, residual: float, iterations: int, converged: bool) -> ElasticaState:
    n1 = grid.below.nodes.size
    f0x, f_lx, f_ly = (float(v) for v in z[2 * n1 :])
    corner = float(z[n1])
    if eps == 0.0:  # forces vanish; the ratios take their ε → 0 limits from the linear theory
        lin = linear_response(grid.opening.psi, grid.opening.phi)
        eta_i, eta_e = float(lin.eta_i), float(lin.eta_e)
    else:
        eta_i, eta_e = (float(v) for v in slip_ratios(f0x, f_lx, f_ly, corner_angle=corner))
    corner_normal = (f_lx + f0x) * np.sin(corner) + f_ly * np.cos(corner)
    return ElasticaState(
        eps=eps, f0x=f0x, f_lx=f_lx, f_ly=f_ly,
        theta_below=z[:n1].copy(), theta_above=z[n1 : 2 * n1].copy(),
        eta_i=eta_i, eta_e=eta_e, corner_normal=float(corner_normal),
        residual=residual, iterations=iterations, converged=converged,
    )


def _pack(state: ElasticaState) -> np.ndarray:
    return np.concatenate([state.theta_below, state.theta_above, [state.f0x, state.f_lx, state.f_ly]])


def linear_guess(grid: Discretisation, eps: float) -> np.ndarray:
    """The linear-response solution at ε, as a starting point for Newton's method."""
    op = grid.opening
    lin = linear_response(op.psi, op.phi)
    tau_a, tau_b = grid.below.nodes, grid.above.nodes
    theta_a = tau_a + eps * first_order_angle(op.psi, op.phi, tau_a)
    theta_b = tau_b + eps * first_order_angle(op.psi, op.phi, np.maximum(tau_b, op.psi))
    return np.concatenate([theta_a, theta_b, eps * np.array([float(lin.kbar_x), float(lin.k_x), float(lin.k_y)])])


def solve_pinned(opening: Opening, eps: float, *, guess: ElasticaState | None = None,
                 grid: Discretisation | None = None) -> ElasticaState:
    """The pinned equilibrium at one ε, from ``guess`` or else from the linear solution."""
    grid = grid or Discretisation.of(opening)
    if eps == 0.0:
        z = np.concatenate([grid.below.nodes, grid.above.nodes, np.zeros(3)])
        return _state(z, grid, 0.0, 0.0, 0, True)
    z0 = _pack(guess) if guess is not None else linear_guess(grid, eps)
    z, residual, iterations, converged = _newton(z0, grid, eps)
    return _state(z, grid, eps, residual, iterations, converged)


@dataclass(frozen=True)
class ElasticaPath:
    """Equilibria along a loading path from ε = 0; arrays have one entry per converged state."""

    opening: Opening
    grid: Discretisation
    states: tuple[ElasticaState, ...]
    status: PathStatus
    message: str
    #: max |residual| of the last Newton attempt: the failed one if the path did not converge
    last_residual: float = 0.0

    def __repr__(self) -> str:
        return (f"ElasticaPath(phi={self.opening.phi_over_pi:.4g}π, psi={self.opening.psi_over_pi:.4g}π, "
                f"status={self.status.value!r}, {len(self.states)} states to eps = "
                f"{self.states[-1].eps if self.states else 0.0:.4g})")

    @property
    def eps(self) -> np.ndarray:
        return np.array([s.eps for s in self.states])

    @property
    def force(self) -> np.ndarray:
        """F_y R²/B, both tips together."""
        return np.array([s.force for s in self.states])

    @property
    def eta_i(self) -> np.ndarray:
        return np.array([s.eta_i for s in self.states])

    @property
    def eta_e(self) -> np.ndarray:
        return np.array([s.eta_e for s in self.states])


def _contact_lost(state: ElasticaState) -> bool:
    return state.eps > 0.0 and (state.f_ly <= 0.0 or state.corner_normal <= 0.0)


def _continue(opening: Opening, grid: Discretisation, previous: tuple[ElasticaState, ...], eps: float,
              max_halvings: int = 6) -> ElasticaState:
    """Step from the last state to ε with a secant predictor, halving the step on failure."""
    start = previous[-1]
    for halving in range(max_halvings + 1):
        target = start.eps + (eps - start.eps) / 2**halving
        state = solve_pinned(opening, target, guess=_predict(previous, target, grid), grid=grid)
        if state.converged:
            if halving == 0:
                return state
            return _continue(opening, grid, previous + (state,), eps, max_halvings)
    return state


def _predict(previous: tuple[ElasticaState, ...], eps: float, grid: Discretisation) -> ElasticaState | None:
    if len(previous) < 2:
        return None if previous[-1].eps == 0.0 else previous[-1]
    s0, s1 = previous[-2], previous[-1]
    weight = (eps - s1.eps) / (s1.eps - s0.eps)
    z = _pack(s1) + weight * (_pack(s1) - _pack(s0))
    return _state(z, grid, eps, np.inf, 0, False)


def follow_path(opening: Opening, eps_max: float, *, points: int = 31, nodes: int = DEFAULT_NODES) -> ElasticaPath:
    """Follow the pinned equilibrium by continuation on ``points`` equally spaced ε in [0, eps_max]."""
    grid = Discretisation.of(opening, nodes)
    states: tuple[ElasticaState, ...] = (solve_pinned(opening, 0.0, grid=grid),)
    for eps in np.linspace(0.0, eps_max, points)[1:]:
        state = _continue(opening, grid, states, float(eps))
        if not state.converged:
            return ElasticaPath(opening, grid, states, PathStatus.NOT_CONVERGED,
                                f"{_PATH_MESSAGES[PathStatus.NOT_CONVERGED]} at eps = {eps:.4g} (last residual "
                                f"{state.residual:.3g}, tolerance {RESIDUAL_TOLERANCE:g})", state.residual)
        states = states + (state,)
        if _contact_lost(state):
            return ElasticaPath(opening, grid, states, PathStatus.CONTACT_LOST,
                                f"{_PATH_MESSAGES[PathStatus.CONTACT_LOST]} at eps = {eps:.4g}")
    return ElasticaPath(opening, grid, states, PathStatus.COMPLETE, _PATH_MESSAGES[PathStatus.COMPLETE],
                        states[-1].residual)
