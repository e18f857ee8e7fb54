"""The arch on a frictional substrate (Yoshida & Wada, arXiv:2311.11504) as the Ψ → 0 limit of the hole.

Upside down, the arch is the hole problem with the mouth closed: the two corners merge into a
point indenter at the shell's middle and the flat indenter is the substrate.  The linear
theory's η_i at Ψ → 0 (``limit_eta_i``) is then the arch's: the friction its ends need not to
slide (η_i > 0: inward, < 0: outward).

An independent closed form: with its ends held and no moment there (a point contact), the
inextensible arch is the classical two-hinged circular arch under a crown load.  Castigliano's
theorem (the ends do not move apart) gives the thrust over the vertical reaction,
H/V = N(α)/D(α), for half-angle α = Φ:

    N = sin²α/2 − α sin α cos α + cos α − cos²α
    D = α/2 + sin 2α/4 − 2 sin α cos α + α cos²α

H > 0 pushes the ends outward, so η_i = −N/D.  It gives η_i(π/2) = −2/π (Timoshenko's
semicircular two-hinged arch, H = P/π) and η_i → 4/(3π) as Φ → π.  The threshold angle
Φ_c (η_i = 0) and the friction above which no end slides for Φ > Φ_c, μ_c = max η_i =
4/(3π), are the two "universal thresholds" the paper reports (≈ 142° and ≈ 0.424).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from scipy.optimize import brentq

from ..results import ClosedForm
from .linear import predict

#: Thresholds as Yoshida & Wada report them (their linear theory and simulations).
PUBLISHED_PHI_C_DEG, PUBLISHED_MU_C = 142.0, 0.424
#: The hole's linear theory at this Ψ (radians) stands for the limit Ψ → 0 (it has converged to 1e-9 there).
LIMIT_PSI = 1e-7


def _arch_integrals(phi: float) -> tuple[float, float, float]:
    """(J, I1, I2) = ∫₀^α of (sin α − sin θ)², (sin α − sin θ)(cos θ − cos α) and (cos θ − cos α)² dθ: the moments
    of the crown load's and the thrust's bending over the half arch (I1 = N, I2 = D above)."""
    s, c = math.sin(phi), math.cos(phi)
    i1 = s * s / 2 - phi * s * c + c - c * c
    i2 = phi / 2 + math.sin(2 * phi) / 4 - 2 * s * c + phi * c * c
    j = s * s * phi - 2 * s * (1 - c) + phi / 2 - math.sin(2 * phi) / 4
    return j, i1, i2


def two_hinged_arch_eta(phi: float) -> float:
    """η_i = −H/V of the two-hinged circular arch of half-angle ``phi`` (radians) under a crown load."""
    _, i1, i2 = _arch_integrals(phi)
    return -i1 / i2


def two_hinged_arch_stiffness(phi: float, mu: float | None = None) -> float:
    """The two-hinged arch's crown stiffness, total load over crown deflection (F R²/B per ε), in closed form: by
    the unit-load method on the arch released at one end, δ = (P/2)(J − (H/V) I1), so 2/(J − I1²/I2) with the
    ends held (H/V = I1/I2, Castigliano) and 2/(J − μ|I1|) with them sliding (friction μV resists the slide).
    (J, I1, I2 of ``_arch_integrals``)."""
    j, i1, i2 = _arch_integrals(phi)
    return 2.0 / (j - i1 * i1 / i2) if mu is None else 2.0 / (j - mu * abs(i1))


def limit_eta_i(phi: float) -> float:
    """The hole's linear η_i at Ψ → 0 (``phi`` in radians): the arch's, from the general theory."""
    return predict(LIMIT_PSI, phi, 0.0, 0.0).eta_i


def threshold_phi() -> float:
    """Φ_c in radians: where the arch's ends change from sliding outward to inward (η_i = 0)."""
    return brentq(two_hinged_arch_eta, 0.6 * math.pi, 0.95 * math.pi, xtol=1e-12)


#: μ_c: the largest η_i above Φ_c, reached as Φ → π.
THRESHOLD_MU = 4.0 / (3.0 * math.pi)


@dataclass(frozen=True)
class ArchPrediction(ClosedForm):
    """The linear theory of the arch at one Φ and substrate friction μ."""

    phi: float          # radians
    mu: float
    eta_i: float        # from the hole's theory at Ψ → 0
    eta_closed_form: float
    force_slope_pinned: float    # dF/dε, F R²/B the crown's load, the ends held: the hole's theory at Ψ → 0
    force_slope_sliding: float | None   # ... the ends sliding the way η_i says, at μ (None: they hold, |η_i| ≤ μ)

    @property
    def mode(self) -> str:
        if self.eta_i > self.mu:
            return "inward"
        if self.eta_i < -self.mu:
            return "outward"
        return "held"

    @property
    def force_slope(self) -> float:
        """The stiffness in its mode: pinned if the ends hold, sliding if they slide."""
        return self.force_slope_pinned if self.mode == "held" else self.force_slope_sliding

    def to_dict(self) -> dict:
        closed = two_hinged_arch_stiffness(self.phi, None if self.mode == "held" else self.mu)
        return {"scenario": "arch", "phi": self.phi / math.pi, "phi_rad": self.phi, "phi_deg": math.degrees(self.phi),
                "mu": self.mu, "eta_i": self.eta_i, "eta_i_closed_form": self.eta_closed_form, "mode": self.mode,
                "force_slope": self.force_slope, "force_slope_closed_form": closed, "k_y": 0.5 * self.force_slope,
                "force_slope_pinned": self.force_slope_pinned, "force_slope_sliding": self.force_slope_sliding,
                "phi_c_deg": math.degrees(threshold_phi()), "mu_c": THRESHOLD_MU,
                "published": {"phi_c_deg": PUBLISHED_PHI_C_DEG, "mu_c": PUBLISHED_MU_C}}


def predict_arch(phi: float, mu: float) -> ArchPrediction:
    """The arch at half-angle ``phi`` (radians) on a substrate of friction ``mu``."""
    from .linear import tip_sliding_force_slope

    eta = limit_eta_i(phi)
    pinned = predict(LIMIT_PSI, phi, mu, math.inf).force_slope
    sliding = float(tip_sliding_force_slope(LIMIT_PSI, phi, mu, 1 if eta > 0 else -1)) if abs(eta) > mu else None
    return ArchPrediction(phi, mu, eta, two_hinged_arch_eta(phi), float(pinned), sliding)
