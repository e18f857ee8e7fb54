"""Friction per contact role: static coefficients, and the kinetic ratio while a contact slides."""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, replace

from ..errors import InputError
from .roles import ContactKind, ContactRole, Side

SIDE_OVERRIDES = ("mu_i_left", "mu_i_right", "mu_e_left", "mu_e_right")

#: The largest coefficient accepted.  Nothing changes above it: at μ = 10 a run is already the no-slip run
#: (peak force equal to 1e-7 up to μ = 1e5, measured), while μ ~ 1e300 overflows the friction cone to inf.
MU_MAX = 1e3


def validate_friction(name: str, mu: float) -> None:
    if isinstance(mu, bool) or not isinstance(mu, numbers.Real):   # "0.2", True, None: named, not a TypeError
        raise InputError(name, repr(mu), f"a number, 0 <= {name} <= {MU_MAX:g}")
    if not (math.isfinite(mu) and 0.0 <= mu <= MU_MAX):
        raise InputError(name, mu, f"0 <= {name} <= {MU_MAX:g} (a friction coefficient; above {MU_MAX:g} nothing slips)")


@dataclass(frozen=True)
class Friction:
    """Static coefficients at the indenter (μ_i) and the corners (μ_e).

    ``kinetic_ratio`` is the kinetic/static ratio applied while a contact slides
    (the paper uses 0.8); None keeps the static coefficient throughout.
    ``mu_i_left`` ... ``mu_e_right`` override ``mu_i``/``mu_e`` on one side (None: the same as it):
    the paper names unequal tip friction as the likely cause of asymmetric sliding.
    ``pull_mu_e`` and ``pull_kinetic_ratio`` are the hole's friction while the hook pulls the shell out (``until``
    extract; None: as while it went in): a fit pushed in at one friction and pulled at another, a lubricated
    assembly, say.  Pushed in at a lower μ_e the shell comes to rest level, where its own snap-in may leave it
    turned in the cavity and the pull-out depends on that turn (README, "The pull-out of a turned rest").
    """

    mu_i: float = 0.2
    mu_e: float = 0.2
    kinetic_ratio: float | None = 0.8
    mu_i_left: float | None = None
    mu_i_right: float | None = None
    mu_e_left: float | None = None
    mu_e_right: float | None = None
    pull_mu_e: float | None = None
    pull_kinetic_ratio: float | None = None

    def __post_init__(self) -> None:
        validate_friction("mu_i", self.mu_i)
        validate_friction("mu_e", self.mu_e)
        for name in SIDE_OVERRIDES + ("pull_mu_e",):
            if getattr(self, name) is not None:
                validate_friction(name, getattr(self, name))
        for name in ("kinetic_ratio", "pull_kinetic_ratio"):
            ratio = getattr(self, name)
            if ratio is not None and not (isinstance(ratio, numbers.Real) and math.isfinite(ratio) and 0.0 < ratio <= 1.0):
                raise InputError(name, ratio, f"0 < {name} <= 1")

    def static(self, role: ContactRole) -> float:
        """The static coefficient at a contact of this role (its side's, where one is given)."""
        return self.side("i" if role.kind is ContactKind.TIP else "e", "left" if role.side is Side.LEFT else "right")

    def side(self, kind: str, side: str) -> float:
        """μ of ``kind`` "i" or "e" on ``side`` "left" or "right"."""
        value = getattr(self, f"mu_{kind}_{side}")
        return getattr(self, f"mu_{kind}") if value is None else value

    @property
    def pulls_otherwise(self) -> bool:
        """Whether the pull-out has friction of its own (``pull_mu_e`` or ``pull_kinetic_ratio`` given)."""
        return self.pull_mu_e is not None or self.pull_kinetic_ratio is not None

    @property
    def pulling(self) -> "Friction":
        """The friction while the hook pulls: ``pull_mu_e`` at every hole contact (both sides), where given, and
        ``pull_kinetic_ratio``; the rest as it is.  A pull-out's theory and its run both read this."""
        if not self.pulls_otherwise:
            return self
        hole = {} if self.pull_mu_e is None else {"mu_e": self.pull_mu_e, "mu_e_left": None, "mu_e_right": None}
        ratio = {} if self.pull_kinetic_ratio is None else {"kinetic_ratio": self.pull_kinetic_ratio}
        return replace(self, pull_mu_e=None, pull_kinetic_ratio=None, **hole, **ratio)

    @property
    def symmetric(self) -> bool:
        return all(self.side(k, "left") == self.side(k, "right") for k in ("i", "e"))

    @property
    def weakest(self) -> "Friction":
        """Each kind at its smaller side: before any slip the pinned shell is symmetric whatever the friction,
        so the symmetric theories' first slip is this friction's, on the weaker side (the pull-out's own kept)."""
        return replace(self, mu_i=min(self.side("i", "left"), self.side("i", "right")),
                       mu_e=min(self.side("e", "left"), self.side("e", "right")), **dict.fromkeys(SIDE_OVERRIDES))

    def to_dict(self) -> dict:
        """A record; side overrides only where given (records of symmetric friction are as they always were)."""
        record = {"mu_i": self.mu_i, "mu_e": self.mu_e, "kinetic_ratio": self.kinetic_ratio}
        given = SIDE_OVERRIDES + ("pull_mu_e", "pull_kinetic_ratio")
        return record | {name: getattr(self, name) for name in given if getattr(self, name) is not None}
