"""Linear-response theory of the pinned shell (paper section IV.B, appendix A).

With ϑ = τ + ε ϑ₁ and forces f₀ₓ = k̄ₓ ε, f_Lx = kₓ ε, f_Ly = k_y ε, the three
linearised integral constraints give C (k̄ₓ, kₓ, k_y)ᵀ = (0, 0, −1)ᵀ.

The first-order solutions (appendix, eqs. A3 and A6; these are right in the paper)
are, with ϑ̇_e = kₓ(cos Φ − cos Ψ) − k_y(sin Φ − sin Ψ) the curvature change at the corner,

    ϑ₁⁻(τ) = k̄ₓ (sin τ − τ cos Ψ) + ϑ̇_e τ                         (0 ≤ τ < Ψ)
    ϑ₁⁺(τ) = ϑ₁⁻(Ψ) + kₓ[(τ−Ψ) cos Φ − sin τ + sin Ψ]
                     − k_y[(τ−Ψ) sin Φ + cos τ − cos Ψ]             (Ψ ≤ τ < Φ)

Each is a combination of the basis {1, τ, sin τ, cos τ}.  The rows of C are the
integrals ∫₀^Ψ ϑ₁⁻ sin τ, ∫_Ψ^Φ ϑ₁⁺ sin τ and ∫_Ψ^Φ ϑ₁⁺ cos τ, so every element is
a basis coefficient times a closed-form moment ∫ b(τ) sin τ or ∫ b(τ) cos τ.  The
paper's printed elements drop terms (rows 2–3 lose the lower-limit constants) and
give k_y < 0; these do not.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..results import ClosedForm
from ..scenario.modes import MODE_CODES, Mode, Slip, paper_mode_code


def _moments(a, b, weight):
    """∫_a^b β(τ) w(τ) dτ for β in (1, τ, sin τ, cos τ) and w = sin or cos, in closed form."""
    sa, ca, sb, cb = np.sin(a), np.cos(a), np.sin(b), np.cos(b)
    if weight == "sin":
        return (ca - cb, (sb - b * cb) - (sa - a * ca),
                0.5 * ((b - sb * cb) - (a - sa * ca)), 0.5 * (sb * sb - sa * sa))
    return (sb - sa, (cb + b * sb) - (ca + a * sa),
            0.5 * (sb * sb - sa * sa), 0.5 * ((b + sb * cb) - (a + sa * ca)))


def _elements(psi, phi):
    """The nine elements of C as a 3×3 nested tuple of arrays (row, column).

    Row 1 uses the moments of ϑ₁⁻ over [0, Ψ]; rows 2 and 3 those of ϑ₁⁺ over
    [Ψ, Φ] against sin τ and cos τ.  On the basis (1, τ, sin τ, cos τ):
      ϑ₁⁻ = k̄ₓ(sin τ − τ cos Ψ) + [kₓ(cos Φ − cos Ψ) − k_y(sin Φ − sin Ψ)] τ
      ϑ₁⁺ = k̄ₓ(sin Ψ − Ψ cos Ψ) + kₓ(sin Ψ − Ψ cos Ψ + τ cos Φ − sin τ)
            + k_y(Ψ sin Ψ + cos Ψ − τ sin Φ − cos τ)
    """
    cp, sp, cf, sf = np.cos(psi), np.sin(psi), np.cos(phi), np.sin(phi)
    _, low_t, low_s, _ = _moments(np.zeros_like(psi), psi, "sin")
    row1 = (low_s - cp * low_t, (cf - cp) * low_t, -(sf - sp) * low_t)
    lever = sp - psi * cp  # ϑ₁⁻(Ψ) per unit k̄ₓ, and the constant of the kₓ term
    rows = [row1]
    for weight in ("sin", "cos"):
        m1, mt, ms, mc = _moments(psi, phi, weight)
        rows.append((lever * m1, lever * m1 + cf * mt - ms, (psi * sp + cp) * m1 - sf * mt - mc))
    return rows


def constraint_matrix(psi, phi) -> np.ndarray:
    """The matrix C(Ψ, Φ) in closed form, shape (..., 3, 3); angles in radians.

    Columns are (k̄ₓ, kₓ, k_y); rows are the O(ε) parts of the constraints
    ∫₀^Ψ cos ϑ = sin Ψ, ∫_Ψ^Φ cos ϑ = sin Φ − sin Ψ and ∫_Ψ^Φ sin ϑ = cos Ψ − cos Φ − ε.
    """
    psi, phi = np.broadcast_arrays(np.asarray(psi, dtype=float), np.asarray(phi, dtype=float))
    return np.stack([np.stack(row, axis=-1) for row in _elements(psi, phi)], axis=-2)


@dataclass(frozen=True)
class LinearResponse:
    """Linear stiffnesses and slip ratios; every array has the broadcast shape of (Ψ, Φ).

    Forces are in units of B/R² per unit ε, for one half shell:
    f₀ₓ = kbar_x ε (the left half on the right half), f_L = (k_x, −k_y) ε (the
    indenter on the tip).  ``eta_i`` = kₓ/k_y and ``eta_e`` = f_c·t̂ / f_c·n̂ at the
    corner, with t̂ pointing toward the tip and n̂ the inward normal.
    """

    psi: np.ndarray
    phi: np.ndarray
    kbar_x: np.ndarray
    k_x: np.ndarray
    k_y: np.ndarray
    eta_i: np.ndarray
    eta_e: np.ndarray

    @property
    def force_slope(self) -> np.ndarray:
        """d(F_y R²/B)/dε for the whole shell: both tips, 2 k_y."""
        return 2.0 * self.k_y


def linear_response(psi, phi) -> LinearResponse:
    """Solve C k = (0, 0, −1) by Cramer's rule, vectorised over (Ψ, Φ) in radians."""
    psi, phi = np.broadcast_arrays(np.asarray(psi, dtype=float), np.asarray(phi, dtype=float))
    (a, b, c), (d, e, f), (g, h, i) = _elements(psi, phi)
    cof_g, cof_h, cof_i = b * f - c * e, c * d - a * f, a * e - b * d  # third-row cofactors
    det = g * cof_g + h * cof_h + i * cof_i
    # a degenerate opening (Ψ ≈ 1e-9: the system is singular to round-off) gives NaN, said by its value, not a warning
    with np.errstate(divide="ignore", invalid="ignore"):
        kbar_x, k_x, k_y = -cof_g / det, -cof_h / det, -cof_i / det
        eta_i, eta_e = slip_ratios(kbar_x, k_x, k_y, corner_angle=psi)
    return LinearResponse(psi=psi, phi=phi, kbar_x=kbar_x, k_x=k_x, k_y=k_y, eta_i=eta_i, eta_e=eta_e)


def tip_sliding_force_slope(psi: float, phi: float, mu: float, sign: int) -> float:
    """d(F_y R²/B)/dε, both tips, with the tips sliding at μ (``sign`` +1 inward, −1 outward) and the corners held.

    The tip's horizontal constraint (C's second row) gives way to Coulomb's law, kₓ = sign μ k_y: with the corner
    row and the vertical row of C, (k̄ₓ, kₓ, k_y) solve a 3×3 system of their own.
    """
    rows = constraint_matrix(psi, phi)
    system = np.array([rows[0], [0.0, 1.0, -sign * mu], rows[2]])
    kbar_x, k_x, k_y = np.linalg.solve(system, np.array([0.0, 0.0, -1.0]))
    return float(2.0 * k_y)


def slip_ratios(f0x, f_lx, f_ly, *, corner_angle):
    """η_i = f_Lx / f_Ly at the tip and η_e = f_c·t̂ / f_c·n̂ at the corner.

    The corner force is f_c = −(f_L + f₀) = (−f_Lx − f₀ₓ, f_Ly); t̂ = (cos ϑ_c, sin ϑ_c)
    and n̂ = (−sin ϑ_c, cos ϑ_c) at the corner's tangent angle ϑ_c (= Ψ unloaded).
    η_e > 0 resists the shell sliding into the hole; η_e < 0 resists it sliding out.
    """
    fcx, fcy = -(np.asarray(f_lx) + np.asarray(f0x)), np.asarray(f_ly)
    ct, st = np.cos(corner_angle), np.sin(corner_angle)
    eta_i = np.asarray(f_lx) / np.asarray(f_ly)
    eta_e = (fcx * ct + fcy * st) / (-fcx * st + fcy * ct)
    return eta_i, eta_e


@dataclass(frozen=True)
class LinearPrediction(ClosedForm):
    """The linear theory's verdict at one (Ψ, Φ, μ_i, μ_e); the response's numbers as floats."""

    response: LinearResponse = field(repr=False)
    mu_i: float
    mu_e: float
    mode: Mode
    slip: Slip | None
    violated: tuple[Slip, ...]

    @property
    def eta_i(self) -> float:
        """η_i = kₓ/k_y: the tip's force ratio (slips inward above +μ_i, outward below −μ_i)."""
        return float(self.response.eta_i)

    @property
    def eta_e(self) -> float:
        """η_e at the corner (slides into the hole above +μ_e, out of it below −μ_e)."""
        return float(self.response.eta_e)

    @property
    def kbar_x(self) -> float:
        return float(self.response.kbar_x)

    @property
    def k_x(self) -> float:
        return float(self.response.k_x)

    @property
    def k_y(self) -> float:
        return float(self.response.k_y)

    @property
    def force_slope(self) -> float:
        """d(F_y R²/B)/dε, both tips."""
        return float(self.response.force_slope)

    def to_dict(self) -> dict:
        """Angles over π and in radians, the stiffnesses, ratios and the mode."""
        psi, phi = float(self.response.psi), float(self.response.phi)
        return {
            "phi": phi / np.pi, "psi": psi / np.pi, "phi_rad": phi, "psi_rad": psi, "mu_i": self.mu_i, "mu_e": self.mu_e,
            "kbar_x": self.kbar_x, "k_x": self.k_x, "k_y": self.k_y, "eta_i": self.eta_i, "eta_e": self.eta_e,
            "force_slope": self.force_slope, "mode": self.mode.value, "slip": self.slip.value if self.slip else None,
            "violated": [s.value for s in self.violated],
        }


def violated_conditions(eta_i: float, eta_e: float, mu_i: float, mu_e: float) -> tuple[Slip, ...]:
    """Every Coulomb condition the pinned solution breaks, in the paper's precedence."""
    checks = (
        (Slip.EDGE_INWARD, eta_e > mu_e),
        (Slip.TIP_INWARD, eta_i > mu_i),
        (Slip.TIP_OUTWARD, eta_i < -mu_i),
        (Slip.EDGE_OUTWARD, eta_e < -mu_e),
    )
    return tuple(slip for slip, broken in checks if broken)


def predict(psi: float, phi: float, mu_i: float, mu_e: float) -> LinearPrediction:
    """Mode by the paper's rule, and the slip that sets it.

    ``slip`` is the first broken condition in the paper's precedence (edge inward,
    tip inward, tip outward).  Where none of those is broken but the corner needs
    more than μ_e of friction against sliding *out* of the hole, ``slip`` is
    ``edge-outward``: the paper's pinned-corner assumption fails there, though its
    rule still says Pinning.  ``violated`` lists every broken condition.
    """
    return prediction_of(linear_response(psi, phi), mu_i, mu_e)


def prediction_of(response: LinearResponse, mu_i: float, mu_e: float) -> LinearPrediction:
    """The paper's rule (``predict``) on one point's response, the thin strip's or a thick one's
    (``thick.predict_thick``)."""
    eta_i, eta_e = float(response.eta_i), float(response.eta_e)
    mode = MODE_CODES[int(paper_mode_code(eta_i, eta_e, mu_i, mu_e))]
    violated = violated_conditions(eta_i, eta_e, mu_i, mu_e)
    return LinearPrediction(response, mu_i, mu_e, mode, violated[0] if violated else None, violated)


def first_order_angle(psi: float, phi: float, tau: np.ndarray) -> np.ndarray:
    """ϑ₁(τ), the first-order tangent-angle change per unit ε, on 0 ≤ τ ≤ Φ (scalars Ψ, Φ)."""
    k = linear_response(psi, phi)
    kbar_x, k_x, k_y = float(k.kbar_x), float(k.k_x), float(k.k_y)
    tau = np.asarray(tau, dtype=float)
    corner_curvature = k_x * (np.cos(phi) - np.cos(psi)) - k_y * (np.sin(phi) - np.sin(psi))
    below = kbar_x * (np.sin(tau) - tau * np.cos(psi)) + corner_curvature * tau
    at_corner = kbar_x * (np.sin(psi) - psi * np.cos(psi)) + corner_curvature * psi
    above = (
        at_corner
        + k_x * ((tau - psi) * np.cos(phi) - np.sin(tau) + np.sin(psi))
        - k_y * ((tau - psi) * np.sin(phi) + np.cos(tau) - np.cos(psi))
    )
    return np.where(tau < psi, below, above)
