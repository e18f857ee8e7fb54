"""Friction per contact role: static coefficients, and the kinetic ratio while a contact slides."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import InputError
from .roles import ContactKind, ContactRole

#: The largest coefficient accepted.  Nothing changes above it: at μ = 10 a run is already the no-slip run
#: (peak force equal to 1e-7 up to μ = 1e5, measured), while μ ~ 1e300 overflows the friction cone to inf.
MU_MAX = 1e3


def validate_friction(name: str, mu: float) -> None:
    if not (math.isfinite(mu) and 0.0 <= mu <= MU_MAX):
        raise InputError(name, mu, f"0 <= {name} <= {MU_MAX:g} (a friction coefficient; above {MU_MAX:g} nothing slips)")


@dataclass(frozen=True)
class Friction:
    """Static coefficients at the indenter (μ_i) and the corners (μ_e).

    ``kinetic_ratio`` is the kinetic/static ratio applied while a contact slides
    (the paper uses 0.8); None keeps the static coefficient throughout.
    """

    mu_i: float = 0.2
    mu_e: float = 0.2
    kinetic_ratio: float | None = 0.8

    def __post_init__(self) -> None:
        validate_friction("mu_i", self.mu_i)
        validate_friction("mu_e", self.mu_e)
        if self.kinetic_ratio is not None and not (math.isfinite(self.kinetic_ratio) and 0.0 < self.kinetic_ratio <= 1.0):
            raise InputError("kinetic_ratio", self.kinetic_ratio, "0 < kinetic_ratio <= 1")

    def static(self, role: ContactRole) -> float:
        """The static coefficient at a contact of this role."""
        return self.mu_i if role.kind is ContactKind.TIP else self.mu_e
