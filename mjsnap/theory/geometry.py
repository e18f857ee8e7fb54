"""The dimensionless geometry shared by the theory and the simulator.

Angles are half opening angles: Φ = L/R for the shell and Ψ = asin(W/R) for the
hole.  The origin of the theory's frame is on the symmetry axis at the height of
the mouth corners; the unloaded shell's centre of curvature lies R cos Ψ above it.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

from ..errors import InputError, OutsidePaperRangeWarning

#: The ranges of the paper's experiments, as fractions of π.
PAPER_PHI_RANGE = (0.55, 0.90)
PAPER_PSI_RANGE = (0.10, 0.35)


@dataclass(frozen=True)
class Opening:
    """Half opening angles of the shell (Φ) and the hole (Ψ), in radians.

    Build it with :meth:`from_over_pi`, which validates.
    """

    phi: float
    psi: float

    @classmethod
    def from_over_pi(cls, phi_over_pi: float, psi_over_pi: float, *, warn: bool = True) -> "Opening":
        validate_over_pi(phi_over_pi, psi_over_pi, warn=warn)
        return cls(phi=phi_over_pi * math.pi, psi=psi_over_pi * math.pi)

    @property
    def phi_over_pi(self) -> float:
        return self.phi / math.pi

    @property
    def psi_over_pi(self) -> float:
        return self.psi / math.pi

    @property
    def tip_height(self) -> float:
        """Y/R: the unloaded tips' height above the mouth corners."""
        return math.cos(self.psi) - math.cos(self.phi)


def validate_over_pi(phi_over_pi: float, psi_over_pi: float, *, warn: bool = True) -> None:
    """Raise :class:`InputError` unless 0 < Ψ̃ < Φ̃ < 1; warn outside the paper's ranges."""
    if not (math.isfinite(phi_over_pi) and 0.0 < phi_over_pi < 1.0):
        raise InputError("phi", phi_over_pi, "0 < phi < 1 (Φ/π; the shell must be an open arc)")
    if not (math.isfinite(psi_over_pi) and psi_over_pi > 0.0):
        raise InputError("psi", psi_over_pi, "psi > 0 (Ψ/π; the hole must have a mouth)")
    if psi_over_pi >= phi_over_pi:
        raise InputError("psi", psi_over_pi, f"0 < psi < phi = {phi_over_pi:g} (the shell must span the mouth)")
    if not warn:
        return
    for name, value, (low, high) in (("phi", phi_over_pi, PAPER_PHI_RANGE), ("psi", psi_over_pi, PAPER_PSI_RANGE)):
        if not low <= value <= high:
            warnings.warn(
                f"{name} = {value:g} is outside the paper's range [{low:g}, {high:g}]; results are extrapolated",
                OutsidePaperRangeWarning,
                stacklevel=3,
            )


def validate_friction(name: str, mu: float) -> None:
    if not (math.isfinite(mu) and mu >= 0.0):
        raise InputError(name, mu, f"{name} >= 0 (a friction coefficient)")


def validate_eps_max(eps_max: float, opening: Opening) -> None:
    """ε_max must be positive and below the tip height Y/R (the tips would reach the corners)."""
    if not (math.isfinite(eps_max) and 0.0 < eps_max < opening.tip_height):
        raise InputError(
            "eps_max", eps_max, f"0 < eps_max < Y/R = {opening.tip_height:.4g} (the tips' height above the corners)"
        )
