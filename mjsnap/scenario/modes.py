"""The one vocabulary of outcomes: slips, modes, and the table from the first slip to the mode.

Shared by the theory (linear rule, elastica onset, phase maps), the classifier and
the comparison, so each says the same thing in the same words.
"""

from __future__ import annotations

import enum

import numpy as np

from .roles import ContactKind


class Mode(enum.StrEnum):
    """What the shell does.

    The paper's three modes, plus ``EDGE_OUTWARD``: the shell slides out of the hole
    over a corner first, the slip the paper's model assumes never happens (pitfall 3
    of the physics notes).  The paper's rule never gives it; simulations and the
    elastica can.
    """

    FOLDING = "folding"
    PINNING = "pinning"
    UNFOLDING = "unfolding"
    EDGE_OUTWARD = "edge-outward"


class Direction(enum.StrEnum):
    """Which way a contact slides: at a tip, inward is toward the axis; at a corner, into the hole."""

    INWARD = "inward"
    OUTWARD = "outward"


class Slip(enum.StrEnum):
    """Where a contact starts to slip, and which way the shell moves there.

    ``TIP_INWARD``: a tip slides toward the axis on the indenter (the shell closes).
    ``TIP_OUTWARD``: a tip slides away from the axis (the shell opens).
    ``EDGE_INWARD``: the shell slides over a corner into the hole.
    ``EDGE_OUTWARD``: the shell slides over a corner out of the hole.
    """

    TIP_INWARD = "tip-inward"
    TIP_OUTWARD = "tip-outward"
    EDGE_INWARD = "edge-inward"
    EDGE_OUTWARD = "edge-outward"

    @classmethod
    def of(cls, kind: ContactKind, direction: Direction) -> "Slip":
        return cls(f"{ContactKind(kind).value}-{Direction(direction).value}")

    @property
    def kind(self) -> ContactKind:
        return ContactKind(self.value.split("-")[0])

    @property
    def direction(self) -> Direction:
        return Direction(self.value.split("-")[1])


#: The mode a first slip starts: the only slip→mode table in mjsnap.
MODE_OF_SLIP = {
    Slip.TIP_INWARD: Mode.FOLDING,
    Slip.EDGE_INWARD: Mode.FOLDING,
    Slip.TIP_OUTWARD: Mode.UNFOLDING,
    Slip.EDGE_OUTWARD: Mode.EDGE_OUTWARD,
}

#: Integer codes of the modes in vectorised maps (index = code).
MODE_CODES = (Mode.FOLDING, Mode.PINNING, Mode.UNFOLDING, Mode.EDGE_OUTWARD)


def mode_code(mode: Mode) -> int:
    return MODE_CODES.index(mode)


def paper_mode_code(eta_i, eta_e, mu_i: float, mu_e: float) -> np.ndarray:
    """The paper's rule, vectorised: codes of folding, pinning, unfolding (0, 1, 2).

    Folding where the tip would slip inward (η_i > μ_i) or the shell would slide
    into the hole (η_e > μ_e); otherwise unfolding where the tip would slip outward
    (η_i < −μ_i); otherwise pinning.  Corner slip outward (η_e < −μ_e) plays no part
    in the paper's rule; it is reported separately.
    """
    eta_i = np.asarray(eta_i, dtype=float)
    eta_e = np.asarray(eta_e, dtype=float)
    folding = (eta_i > mu_i) | (eta_e > mu_e)
    unfolding = ~folding & (eta_i < -mu_i)
    return np.where(folding, 0, np.where(unfolding, 2, 1))
