"""The half shell with contacts that hold or slide: the discretised equations of one equilibrium.

Unknowns (forces in B/R², lengths in R): the tangent angles at the Chebyshev nodes
of [0, s_c] and [s_c, Φ], the forces f₀ₓ, f_Lx, f_Ly, the corner's contact point
s_c (a material coordinate) and the tip's x.  The grids follow s_c, so a corner that
slides moves the split of the ODE's right-hand side with it.  Conditions:

- ϑ'' = −f₀ₓ sin ϑ below s_c, ϑ'' = f_Lx sin ϑ + f_Ly cos ϑ above (interior nodes);
- ϑ(0) = 0, ϑ and ϑ' continuous at s_c, ϑ'(Φ) = 1 (the tip is moment-free);
- the contact point is the corner, fixed in space at (sin Ψ, 0):
  ∫₀^{s_c} cos ϑ = sin Ψ; the tip is at x_tip: ∫_{s_c}^Φ cos ϑ = x_tip − sin Ψ;
  the tip is on the indenter: ∫_{s_c}^Φ sin ϑ = cos Ψ − cos Φ − ε;
- a held tip keeps its x (x_tip = x_held), a sliding tip obeys f_Lx = σ μ f_Ly;
- a held corner keeps its material point (s_c = s_held), a sliding one
  f_c·t̂ = σ μ f_c·n̂ at s_c (f_c = −(f_L + f₀), t̂ along the shell toward the tip).

σ = +1 for a slide inward (the tip toward the axis, the shell into the hole),
−1 outward; μ is the kinetic coefficient while sliding.  The Jacobian is exact,
by hand, and tested against the complex-step derivative of the residual (every operation in it is analytic).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ...scenario import Opening
from ..chebyshev import _reference
from ..linear import LinearResponse, slip_ratios
from .newton import newton

NEWTON_MAX_ITERATIONS = 30


@dataclass(frozen=True)
class ContactState:
    """A contact holding (``sign`` 0, at ``held_at``: the tip's x, or the corner's material point s_c)
    or sliding (``sign`` +1 inward, −1 outward); or, the whole shell's corners only, ``open``: not touching yet
    (an offset shell meets its far corner once it moves)."""

    sign: int = 0
    held_at: float = 0.0
    open: bool = False

    @property
    def sliding(self) -> bool:
        return self.sign != 0

    @property
    def name(self) -> str:
        return "open" if self.open else {0: "held", 1: "sliding inward", -1: "sliding outward"}[self.sign]


@dataclass(frozen=True)
class ContactOffsets:
    """Where the contacts act off the centreline (units of R; issue 25, part 3): the strip's half thickness
    τ = t/2R and the corners' pin radius r.  Zero (the default): the paper's thin theory.

    A corner's pin touches the strip's outer surface: the centreline there is τ + r from the pin's centre, the
    corner's friction acts τ off it (a couple τ F_t at s_c), and a held corner rolls on its pin (the contact's
    material point moves by ds_c = −r dϑ_c, to O(τ r κ)).  The tip's end is round (the capsule's cap, radius τ):
    the indenter touches it straight above the end's centre, where its friction acts (a couple −τ f_Lx at the
    end), and a held end rolls (dx_tip = τ dϑ(Φ))."""

    half_thickness: float = 0.0
    pin_radius: float = 0.0

    @classmethod
    def of(cls, material, corner_radius: float) -> "ContactOffsets":
        """The offsets of a strip (``Material``: its half thickness over R) on pins of ``corner_radius`` R."""
        return cls(material.half_thickness, float(corner_radius))

    def record(self) -> dict:
        """What a path's JSON record says of them: ``{"offsets": ...}``, or nothing for the thin theory."""
        return {"offsets": dataclasses.asdict(self)} if self != ContactOffsets() else {}

    @property
    def corner_arm(self) -> float:
        """The centreline's distance from a corner pin's centre."""
        return self.half_thickness + self.pin_radius


class HalfShell:
    """The equations of one opening with ``nodes`` + 1 Chebyshev nodes a side; z packs the unknowns."""

    def __init__(self, opening: Opening, nodes: int = 20, offsets: ContactOffsets = ContactOffsets()) -> None:
        self.opening = opening
        self.offsets = offsets
        x, d, w = _reference(nodes)
        self.xi, self.d1, self.d2, self.w = x, d, d @ d, w
        self.n1 = nodes + 1
        self.size = 2 * self.n1 + 5
        # the ODE's rows: its interior nodes, and D² at them (built once: the Jacobian is made per Newton step)
        self.inner = np.arange(1, nodes)
        self.d2_inner = self.d2[self.inner]

    # ------------------------------------------------------------------ packing

    def split(self, z: np.ndarray):
        n1 = self.n1
        a, b = z[..., :n1], z[..., n1:2 * n1]
        f0x, f_lx, f_ly, s_c, x_tip = (z[..., 2 * n1 + k] for k in range(5))
        return a, b, f0x, f_lx, f_ly, s_c, x_tip

    def nodes(self, s_c: float) -> tuple[np.ndarray, np.ndarray]:
        """τ at the nodes of [0, s_c] and [s_c, Φ]."""
        phi = self.opening.phi
        return 0.5 * s_c * (self.xi + 1.0), s_c + 0.5 * (phi - s_c) * (self.xi + 1.0)

    def rolled(self, z: np.ndarray) -> tuple[float, float]:
        """What a held tip and a held corner keep (``ContactState.held_at``): the end's x less τ ϑ(Φ) (its round end
        rolls on the indenter) and the corner's contact point plus r ϑ_c (the strip rolls on the pin)."""
        a, b, *_, s_c, x_tip = self.split(z)
        return (float(x_tip - self.offsets.half_thickness * b[-1]), float(s_c + self.offsets.pin_radius * b[0]))

    def tip_angle(self, z: np.ndarray) -> float:
        """ϑ(Φ), the shell's tangent at its end: past π the shell near the end rises above it, through the indenter."""
        return float(self.split(z)[1][-1])

    def unloaded(self) -> np.ndarray:
        """The stress-free arc at ε = 0: ϑ = τ, no forces, the corner at s = Ψ, the tip at sin Φ."""
        op = self.opening
        below, above = self.nodes(op.psi)
        return np.concatenate([below, above, [0.0, 0.0, 0.0, op.psi, np.sin(op.phi)]])

    # ------------------------------------------------------------------ the equations

    def residual(self, z: np.ndarray, eps: float, tip: ContactState, edge: ContactState,
                 mu_tip: float, mu_edge: float) -> np.ndarray:
        """All conditions at ε; ``z`` may carry leading batch axes and be complex (for the Jacobian)."""
        op = self.opening
        a, b, f0x, f_lx, f_ly, s_c, x_tip = self.split(z)
        h_below, h_above = 0.5 * s_c, 0.5 * (op.phi - s_c)
        da, db = a @ self.d1.T, b @ self.d1.T
        d2a = (a @ self.d2.T) / h_below[..., None] ** 2
        d2b = (b @ self.d2.T) / h_above[..., None] ** 2
        interior = slice(1, self.n1 - 1)
        ode_below = d2a[..., interior] + f0x[..., None] * np.sin(a[..., interior])
        ode_above = (d2b[..., interior] - f_lx[..., None] * np.sin(b[..., interior])
                     - f_ly[..., None] * np.cos(b[..., interior]))
        corner = b[..., 0]
        tau, pin, arm = self.offsets.half_thickness, self.offsets.pin_radius, self.offsets.corner_arm
        fcx, fcy = -(f_lx + f0x), f_ly
        tangential = fcx * np.cos(corner) + fcy * np.sin(corner)
        # the corner's centreline point: the pin's centre ((1 + arm) sin Ψ, −arm cos Ψ) plus arm along the normal
        corner_x = (1.0 + arm) * np.sin(op.psi) - arm * np.sin(corner)
        corner_y = arm * (np.cos(corner) - np.cos(op.psi))
        boundary = [
            a[..., 0],
            a[..., -1] - corner,
            da[..., -1] / h_below - db[..., 0] / h_above - tau * tangential,   # the corner friction's couple
            db[..., -1] / h_above - 1.0 + tau * f_lx,                           # the tip friction's couple
            h_below * (np.cos(a) @ self.w) - corner_x,
            h_above * (np.cos(b) @ self.w) - (x_tip - corner_x),
            h_above * (np.sin(b) @ self.w) - (op.tip_height - eps - corner_y),
        ]
        if tip.sliding:
            boundary.append(f_lx - tip.sign * mu_tip * f_ly)
        else:
            boundary.append(x_tip - tau * b[..., -1] - tip.held_at)   # the round end rolls
        if edge.sliding:
            normal = -fcx * np.sin(corner) + fcy * np.cos(corner)
            boundary.append(tangential - edge.sign * mu_edge * normal)
        else:
            boundary.append(s_c + pin * corner - edge.held_at)         # the strip rolls on the pin
        return np.concatenate([ode_below, ode_above, np.stack(boundary, axis=-1)], axis=-1)

    def jacobian(self, z: np.ndarray, eps: float, tip: ContactState, edge: ContactState,
                 mu_tip: float, mu_edge: float) -> tuple[np.ndarray, np.ndarray]:
        """The residual and its Jacobian, differentiated by hand term by term from ``residual``.

        The complex-step derivative of ``residual`` is the reference it is tested against
        (tests/test_quasistatic.py).  By hand, residual and Jacobian take 0.26 ms against the complex step's
        0.57 ms (47 complex probes), and the path's Newton solves spend most of a sweep point's theory here.
        """
        op, n1 = self.opening, self.n1
        a, b, f0x, f_lx, f_ly, s_c, x_tip = self.split(z)
        h_below, h_above = 0.5 * s_c, 0.5 * (op.phi - s_c)
        inner, d2 = self.inner, self.d2_inner
        m = inner.size
        diagonal = inner - 1   # row k of the ODE block is node k + 1
        # columns of the unknowns, rows of the conditions (as ``residual`` stacks them)
        col_a, col_b = 0, n1
        col_f0x, col_flx, col_fly, col_sc, col_xtip = range(2 * n1, 2 * n1 + 5)
        below, above, boundary = 0, m, 2 * m
        jac = np.zeros((self.size, self.size))
        d2a, d2b = d2 @ a, d2 @ b
        # ϑ'' = −f₀ₓ sin ϑ below the corner; d(1/h²)/ds_c = −1/h³ (h = s_c/2)
        jac[below:above, col_a:col_a + n1] = d2 / h_below ** 2
        jac[below + diagonal, col_a + inner] += f0x * np.cos(a[inner])
        jac[below:above, col_f0x] = np.sin(a[inner])
        jac[below:above, col_sc] = -d2a / h_below ** 3
        # ϑ'' = f_Lx sin ϑ + f_Ly cos ϑ above it; h = (Φ − s_c)/2, so d(1/h²)/ds_c = +1/h³
        jac[above:boundary, col_b:col_b + n1] = d2 / h_above ** 2
        jac[above + diagonal, col_b + inner] -= f_lx * np.cos(b[inner]) - f_ly * np.sin(b[inner])
        jac[above:boundary, col_flx] = -np.sin(b[inner])
        jac[above:boundary, col_fly] = -np.cos(b[inner])
        jac[above:boundary, col_sc] = d2b / h_above ** 3
        d1 = self.d1
        w = self.w
        row = boundary
        jac[row, col_a] = 1.0                                          # ϑ(0) = 0
        jac[row + 1, col_a + n1 - 1], jac[row + 1, col_b] = 1.0, -1.0  # ϑ continuous at s_c
        # ϑ' continuous at s_c
        jac[row + 2, col_a:col_a + n1] = d1[-1] / h_below
        jac[row + 2, col_b:col_b + n1] = -d1[0] / h_above
        jac[row + 2, col_sc] = -0.5 * (d1[-1] @ a) / h_below ** 2 - 0.5 * (d1[0] @ b) / h_above ** 2
        # ϑ'(Φ) = 1
        jac[row + 3, col_b:col_b + n1] = d1[-1] / h_above
        jac[row + 3, col_sc] = 0.5 * (d1[-1] @ b) / h_above ** 2
        # the corner's x, the tip's x, the tip's height
        jac[row + 4, col_a:col_a + n1] = -h_below * np.sin(a) * w
        jac[row + 4, col_sc] = 0.5 * (np.cos(a) @ w)
        jac[row + 5, col_b:col_b + n1] = -h_above * np.sin(b) * w
        jac[row + 5, col_sc] = -0.5 * (np.cos(b) @ w)
        jac[row + 5, col_xtip] = -1.0
        jac[row + 6, col_b:col_b + n1] = h_above * np.cos(b) * w
        jac[row + 6, col_sc] = -0.5 * (np.sin(b) @ w)
        corner = b[0]
        fcx, fcy = -(f_lx + f0x), f_ly
        cos, sin = np.cos(corner), np.sin(corner)
        tangential, normal = fcx * cos + fcy * sin, -fcx * sin + fcy * cos
        tau, pin, arm = self.offsets.half_thickness, self.offsets.pin_radius, self.offsets.corner_arm
        if tau or pin:   # the contacts off the centreline (ContactOffsets); nothing in the thin theory
            jac[row + 2, col_f0x] += tau * cos
            jac[row + 2, col_flx] += tau * cos
            jac[row + 2, col_fly] -= tau * sin
            jac[row + 2, col_b] -= tau * normal
            jac[row + 3, col_flx] += tau
            jac[row + 4, col_b] += arm * cos
            jac[row + 5, col_b] -= arm * cos
            jac[row + 6, col_b] -= arm * sin
        if tip.sliding:
            jac[row + 7, col_flx], jac[row + 7, col_fly] = 1.0, -tip.sign * mu_tip
        else:
            jac[row + 7, col_xtip] = 1.0
            jac[row + 7, col_b + n1 - 1] = -tau
        if edge.sliding:
            sigma_mu = edge.sign * mu_edge
            by_fcx = cos + sigma_mu * sin
            jac[row + 8, col_f0x] = jac[row + 8, col_flx] = -by_fcx
            jac[row + 8, col_fly] = sin - sigma_mu * cos
            jac[row + 8, col_b] = normal + sigma_mu * tangential
        else:
            jac[row + 8, col_sc] = 1.0
            jac[row + 8, col_b] = pin
        return self.residual(z, eps, tip, edge, mu_tip, mu_edge), jac

    def solve(self, z0: np.ndarray, *args) -> tuple[np.ndarray, float, bool]:
        """Newton's method from ``z0``; returns (z, max |residual|, converged)."""
        return newton(self, z0, args, lambda z: 0.0 < z[2 * self.n1 + 3] < self.opening.phi, NEWTON_MAX_ITERATIONS)

    # ------------------------------------------------------------------ what a solution says

    def ratios(self, z: np.ndarray) -> tuple[float, float, float]:
        """η_i = f_Lx/f_Ly, η_e = f_c·t̂ / f_c·n̂ and the corner's normal force f_c·n̂ (a ratio of a contact that
        carries nothing is NaN, without a warning)."""
        a, b, f0x, f_lx, f_ly, s_c, x_tip = self.split(z)
        corner = b[0]
        fcx, fcy = -(f_lx + f0x), f_ly
        tangential = fcx * np.cos(corner) + fcy * np.sin(corner)
        normal = -fcx * np.sin(corner) + fcy * np.cos(corner)
        with np.errstate(divide="ignore", invalid="ignore"):
            return float(f_lx / f_ly), float(tangential / normal), float(normal)

    def linear_response(self) -> LinearResponse:
        """The pinned shell's response per unit ε at ε → 0: both contacts held at the unloaded state z₀, the
        derivative dz/dε solves J(z₀) dz/dε = −∂R/∂ε (the residual is affine in ε: only the tip's height has it).

        Thin (no offsets) this is the closed-form linear theory (``linear.linear_response``, to round-off of the
        collocation, tests/test_thick_linear.py); with offsets it is the thick strip's: its stiffnesses and its slip
        ratios at the first touch, the corner's at its unloaded tangent Ψ (the forces vanish with ε, the angles do not).
        """
        op = self.opening
        z0 = self.unloaded()
        tip, edge = (ContactState(0, held) for held in self.rolled(z0))
        at_rest, jac = self.jacobian(z0, 0.0, tip, edge, 0.0, 0.0)
        rate = np.linalg.solve(jac, -(self.residual(z0, 1.0, tip, edge, 0.0, 0.0) - at_rest))
        _, _, kbar_x, k_x, k_y, _, _ = (np.asarray(part) for part in self.split(rate))
        eta_i, eta_e = slip_ratios(kbar_x, k_x, k_y, corner_angle=op.psi)
        return LinearResponse(psi=np.asarray(op.psi), phi=np.asarray(op.phi), kbar_x=kbar_x, k_x=k_x, k_y=k_y,
                              eta_i=eta_i, eta_e=eta_e)

    def bending_energy(self, z: np.ndarray) -> float:
        """½ ∫ (ϑ' − 1)² dτ over the half shell (units B/R)."""
        a, b, *_, s_c, _ = self.split(z)
        h_below, h_above = 0.5 * s_c, 0.5 * (self.opening.phi - s_c)
        below = (a @ self.d1.T) / h_below - 1.0
        above = (b @ self.d1.T) / h_above - 1.0
        return float(0.5 * (h_below * (below**2 @ self.w) + h_above * (above**2 @ self.w)))
