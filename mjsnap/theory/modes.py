"""Sliding modes and slip directions, shared by the theory and the classifier."""

from __future__ import annotations

import enum

import numpy as np


class Mode(str, enum.Enum):
    """The paper's three sliding modes."""

    FOLDING = "folding"
    PINNING = "pinning"
    UNFOLDING = "unfolding"


class Slip(str, enum.Enum):
    """Where a contact starts to slip, and which way the shell moves there.

    ``TIP_INWARD``: a tip slides toward the axis on the indenter (the shell closes).
    ``TIP_OUTWARD``: a tip slides away from the axis (the shell opens).
    ``EDGE_INWARD``: the shell slides over a corner into the hole.
    ``EDGE_OUTWARD``: the shell slides over a corner out of the hole, the direction
    the paper assumes never happens (pitfall 3 of the physics notes).
    """

    TIP_INWARD = "tip-inward"
    TIP_OUTWARD = "tip-outward"
    EDGE_INWARD = "edge-inward"
    EDGE_OUTWARD = "edge-outward"


#: Integer codes for vectorised classification, in a fixed order.
MODE_CODES = (Mode.FOLDING, Mode.PINNING, Mode.UNFOLDING)


def paper_mode_code(eta_i, eta_e, mu_i: float, mu_e: float) -> np.ndarray:
    """The paper's rule, vectorised: 0 folding, 1 pinning, 2 unfolding.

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
