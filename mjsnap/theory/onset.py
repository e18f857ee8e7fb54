"""Slip onset along the nonlinear elastica path.

The pinned solution holds while |η_i| < μ_i and |η_e| < μ_e.  The linear ratios
are constant in ε; the nonlinear ones drift, so a point the linear theory calls
Pinning can slip at a finite ε* (pitfall 4 of the physics notes).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..results import Tabular
from ..scenario.modes import Slip
from .elastica import ElasticaPath, ElasticaState, PathStatus, solve_pinned
from .linear import violated_conditions

if TYPE_CHECKING:
    from .quasistatic import QuasiStaticPath

#: Slip onsets are refined to this ε accuracy (the issue asks for 1e-4).
ONSET_EPS_TOLERANCE = 2e-5


@dataclass(frozen=True)
class SlipOnset:
    """The first ε at which a pinned contact needs more friction than it has."""

    eps: float
    slip: Slip
    state: ElasticaState

    @property
    def where(self) -> str:
        """The contact that slips: "tip" or "edge"."""
        return self.slip.kind.value

    @property
    def direction(self) -> str:
        return self.slip.direction.value


def _margins(eta_i: float, eta_e: float, mu_i: float, mu_e: float) -> dict[Slip, float]:
    """How far each condition is past its threshold; ≥ 0 means it slips."""
    return {
        Slip.EDGE_INWARD: eta_e - mu_e,
        Slip.TIP_INWARD: eta_i - mu_i,
        Slip.TIP_OUTWARD: -mu_i - eta_i,
        Slip.EDGE_OUTWARD: -mu_e - eta_e,
    }


def find_slip_onset(path: ElasticaPath, mu_i: float, mu_e: float, *, solve=None) -> SlipOnset | None:
    """The first slip along ``path``, refined by Brent's method between path points.

    Returns None if every contact holds over the whole path.  At ε → 0 the ratios
    take their linear limits, so a point the linear theory already slips at has
    its onset at ε = 0, named with the linear theory's precedence.  ``solve(eps, near)``: the pinned state at ε
    from the path's state ``near`` (None if it fails); by default the elastica's (``solve_pinned``), and a pinned
    quasi-static path's with the strip's thickness (``theory.thick``).
    """
    states = path.states
    broken = violated_conditions(states[0].eta_i, states[0].eta_e, mu_i, mu_e)
    if broken:  # already at ε → 0: name it as the linear theory does
        return SlipOnset(0.0, broken[0], states[0])
    solve = solve or _pinned_elastica(path)
    for before, after in zip(states, states[1:]):
        margins = _margins(after.eta_i, after.eta_e, mu_i, mu_e)
        crossed = [slip for slip, margin in margins.items() if margin >= 0.0]
        if crossed:
            return min((_refine(solve, before, after, slip, mu_i, mu_e) for slip in crossed), key=lambda o: o.eps)
    return None


def _pinned_elastica(path: ElasticaPath):
    def solve(eps: float, near: ElasticaState) -> ElasticaState | None:
        state = solve_pinned(path.opening, eps, guess=near, grid=path.grid)
        return state if state.converged else None
    return solve


def _refine(solve, before, after, slip: Slip, mu_i: float, mu_e: float) -> SlipOnset:
    def near(eps: float):
        return before if eps - before.eps < after.eps - eps else after

    def margin(eps: float) -> float:
        state = solve(eps, near(eps))
        if state is None:
            return np.nan
        return _margins(state.eta_i, state.eta_e, mu_i, mu_e)[slip]

    from scipy.optimize import brentq  # imported here: importing mjsnap need not load scipy

    low_margin = _margins(before.eta_i, before.eta_e, mu_i, mu_e)[slip]
    if low_margin >= 0.0:
        eps = before.eps
    else:
        eps = brentq(margin, before.eps, after.eps, xtol=ONSET_EPS_TOLERANCE)
    return SlipOnset(float(eps), slip, solve(eps, near(eps)) or near(eps))


@dataclass(frozen=True)
class ElasticaPrediction(Tabular):
    """The pinned elastica followed to ``eps_max`` and its first slip (None: nothing slips on the path).

    ``path``: the thin strip's ``ElasticaPath``, or a strip with its thickness: the pinned quasi-static path
    (``theory.thick``, a ``QuasiStaticPath`` whose ``offsets`` the record names)."""

    path: ElasticaPath | QuasiStaticPath
    onset: SlipOnset | None
    mu_i: float
    mu_e: float

    def __repr__(self) -> str:
        first = "nothing slips" if self.onset is None else f"first slip {self.onset.slip.value} at eps = {self.onset.eps:.4g}"
        return f"ElasticaPrediction(mu_i={self.mu_i:g}, mu_e={self.mu_e:g}, {first}; {self.path!r})"

    UNITS = {"eps": "indenter displacement / R", "force": "F_y R^2/B (both tips)", "eta_i": "f_Lx/f_Ly",
             "eta_e": "f_c,t/f_c,n", "residual": "Newton's residual"}

    @property
    def status(self) -> str:
        return self.path.status.value

    @property
    def message(self) -> str:
        return self.path.message

    @property
    def success(self) -> bool:
        """False only if Newton's method failed; a contact turning tensile ends the path, as a result."""
        return self.path.status.value != PathStatus.NOT_CONVERGED.value

    def columns(self) -> dict[str, np.ndarray]:
        path = self.path
        return {"eps": path.eps, "force": path.force, "eta_i": path.eta_i, "eta_e": path.eta_e,
                "residual": np.array([s.residual for s in path.states])}

    def to_dict(self) -> dict:
        """The path (ε, F_y R²/B both tips, ratios, forces per half shell, residuals) and the onset."""
        path, onset = self.path, self.onset
        last = path.last_residual
        return {
            "mu_i": self.mu_i, "mu_e": self.mu_e,
            "eps": path.eps.tolist(), "force": path.force.tolist(),
            "eta_i": path.eta_i.tolist(), "eta_e": path.eta_e.tolist(),
            "f0x": [s.f0x for s in path.states], "f_lx": [s.f_lx for s in path.states],
            "f_ly": [s.f_ly for s in path.states], "residual": [s.residual for s in path.states],
            "slip_onset": None if onset is None else {
                "eps": onset.eps, "where": onset.where, "direction": onset.direction, "slip": onset.slip.value},
            "status": path.status.value, "message": path.message,
            "last_residual": float(last) if np.isfinite(last) else None,
        } | (path.offsets.record() if hasattr(path, "offsets") else {})
