"""Slip onset along the nonlinear elastica path.

The pinned solution holds while |η_i| < μ_i and |η_e| < μ_e.  The linear ratios
are constant in ε; the nonlinear ones drift, so a point the linear theory calls
Pinning can slip at a finite ε* (pitfall 4 of the physics notes).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from .elastica import ElasticaPath, ElasticaState, solve_pinned
from .linear import violated_conditions
from .modes import Mode, Slip

#: Slip onsets are refined to this ε accuracy (the issue asks for 1e-4).
ONSET_EPS_TOLERANCE = 2e-5

_WHERE_DIRECTION = {
    Slip.TIP_INWARD: ("tip", "inward"),
    Slip.TIP_OUTWARD: ("tip", "outward"),
    Slip.EDGE_INWARD: ("edge", "inward"),
    Slip.EDGE_OUTWARD: ("edge", "outward"),
}


@dataclass(frozen=True)
class SlipOnset:
    """The first ε at which a pinned contact needs more friction than it has."""

    eps: float
    slip: Slip
    state: ElasticaState

    @property
    def where(self) -> str:
        return _WHERE_DIRECTION[self.slip][0]

    @property
    def direction(self) -> str:
        return _WHERE_DIRECTION[self.slip][1]

    @property
    def mode(self) -> Mode | None:
        """The mode this slip starts; None for corner slip outward, which the paper's modes do not cover."""
        return {Slip.TIP_INWARD: Mode.FOLDING, Slip.EDGE_INWARD: Mode.FOLDING,
                Slip.TIP_OUTWARD: Mode.UNFOLDING, Slip.EDGE_OUTWARD: None}[self.slip]


def _margins(eta_i: float, eta_e: float, mu_i: float, mu_e: float) -> dict[Slip, float]:
    """How far each condition is past its threshold; ≥ 0 means it slips."""
    return {
        Slip.EDGE_INWARD: eta_e - mu_e,
        Slip.TIP_INWARD: eta_i - mu_i,
        Slip.TIP_OUTWARD: -mu_i - eta_i,
        Slip.EDGE_OUTWARD: -mu_e - eta_e,
    }


def find_slip_onset(path: ElasticaPath, mu_i: float, mu_e: float) -> SlipOnset | None:
    """The first slip along ``path``, refined by Brent's method between path points.

    Returns None if every contact holds over the whole path.  At ε → 0 the ratios
    take their linear limits, so a point the linear theory already slips at has
    its onset at ε = 0, named with the linear theory's precedence.
    """
    states = path.states
    broken = violated_conditions(states[0].eta_i, states[0].eta_e, mu_i, mu_e)
    if broken:  # already at ε → 0: name it as the linear theory does
        return SlipOnset(0.0, broken[0], states[0])
    for before, after in zip(states, states[1:]):
        margins = _margins(after.eta_i, after.eta_e, mu_i, mu_e)
        crossed = [slip for slip, margin in margins.items() if margin >= 0.0]
        if crossed:
            return min((_refine(path, before, after, slip, mu_i, mu_e) for slip in crossed), key=lambda o: o.eps)
    return None


def _refine(path: ElasticaPath, before: ElasticaState, after: ElasticaState, slip: Slip,
            mu_i: float, mu_e: float) -> SlipOnset:
    def solve(eps: float) -> ElasticaState:
        guess = before if eps - before.eps < after.eps - eps else after
        return solve_pinned(path.opening, eps, guess=guess, grid=path.grid)

    def margin(eps: float) -> float:
        state = solve(eps)
        if not state.converged:
            return np.nan
        return _margins(state.eta_i, state.eta_e, mu_i, mu_e)[slip]

    low_margin = _margins(before.eta_i, before.eta_e, mu_i, mu_e)[slip]
    if low_margin >= 0.0:
        eps = before.eps
    else:
        eps = brentq(margin, before.eps, after.eps, xtol=ONSET_EPS_TOLERANCE)
    return SlipOnset(float(eps), slip, solve(eps))
