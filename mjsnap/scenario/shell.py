"""The shell: its opening (dimensionless geometry, shared by the theory and the simulator) and its material.

Angles are half opening angles: Φ = L/R for the shell and Ψ = asin(W/R) for the
hole.  The origin of the theory's frame is on the symmetry axis at the height of
the mouth corners; the unloaded shell's centre of curvature lies R cos Ψ above it.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

from ..errors import InputError, OutsidePaperRangeWarning, require_real

#: The ranges of the paper's experiments, as fractions of π.
PAPER_PHI_RANGE = (0.55, 0.90)
PAPER_PSI_RANGE = (0.10, 0.35)
#: The paper's canonical points (Ψ̃, Φ̃): folding, pinning and unfolding in its Fig. 2 (a), (b), (c).
CANONICAL_POINTS = ((0.35, 0.90), (0.15, 0.75), (0.15, 0.60))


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


def validate_eps_max(eps_max: float, opening: Opening) -> None:
    """ε_max must be positive and below the tip height Y/R (the tips would reach the corners)."""
    require_real("eps_max", eps_max, f"0 < eps_max < Y/R = {opening.tip_height:.4g}")
    if not (math.isfinite(eps_max) and 0.0 < eps_max < opening.tip_height):
        raise InputError(
            "eps_max", eps_max, f"0 < eps_max < Y/R = {opening.tip_height:.4g} (the tips' height above the corners)"
        )


#: The thinnest strip, over R: at 5e-8 MuJoCo refuses the capsules' mass and inertia (below mjMINVAL); 5e-7 runs.
MIN_THICKNESS_OVER_R = 1e-6


@dataclass(frozen=True)
class Material:
    """The strip's SI properties; defaults are the paper's PETG strip."""

    youngs_modulus: float = 2.2e9   # E [Pa]
    thickness: float = 0.5e-3       # t [m]
    width: float = 9e-3             # b [m]
    radius: float = 19e-3           # R [m], natural radius of curvature (= hole radius)

    def __post_init__(self) -> None:
        for name in ("youngs_modulus", "thickness", "width", "radius"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise InputError(name, value, f"{name} > 0")
        if self.thickness >= 0.2 * self.radius:
            raise InputError("thickness", self.thickness, f"thickness < 0.2 R = {0.2 * self.radius:g} m (a thin shell)")
        if self.thickness < MIN_THICKNESS_OVER_R * self.radius:
            raise InputError("thickness", self.thickness, f"thickness >= {MIN_THICKNESS_OVER_R:g} R = "
                             f"{MIN_THICKNESS_OVER_R * self.radius:g} m (a thinner strip's capsules weigh less than "
                             "MuJoCo's smallest mass, mjMINVAL)")
        if not (math.isfinite(self.force_unit) and self.force_unit > 0):
            raise InputError("youngs_modulus", self.youngs_modulus, "a value for which B = E t³ b/12 and B/R² are "
                             f"finite and > 0 (here B/R² = {self.force_unit:g} N)")

    @property
    def bending_modulus(self) -> float:
        """B = E t³ b / 12 [N m²]."""
        return self.youngs_modulus * self.thickness**3 * self.width / 12.0

    @property
    def force_unit(self) -> float:
        """B/R² [N]: the rescaled force's unit."""
        return self.bending_modulus / self.radius**2

    @property
    def half_thickness(self) -> float:
        """t/(2R): the strip's half thickness in units of R."""
        return 0.5 * self.thickness / self.radius
