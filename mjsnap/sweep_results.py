"""A sweep database's runs as the API returns them (``mjsnap.load_sweep``): one row per run, as columns and
as a pandas DataFrame."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .results import Tabular

if TYPE_CHECKING:
    from .analysis.result import RunResult


@dataclass(frozen=True)
class SweepResults(Tabular):
    """The runs of one option set of a sweep database, each a RunResult (curves: ε and F only)."""

    UNITS = {"phi": "Φ/π", "psi": "Ψ/π", "eps_first_slip": "indenter displacement / R", "peak_force": "F_y R^2/B"}

    results: tuple[RunResult, ...]
    option_set: str
    options: dict

    def __len__(self) -> int:
        return len(self.results)

    def __iter__(self):
        return iter(self.results)

    def __repr__(self) -> str:
        return f"SweepResults({len(self.results)} runs, option set {self.option_set})"

    def rows(self) -> list[dict]:
        """One flat record per run: angles over π, friction, mode, status, first slip, theory."""
        rows = []
        for r in self.results:
            op, fr, t, first = r.params.opening, r.params.friction, r.theory, r.first_event
            rows.append({"phi": op.phi_over_pi, "psi": op.psi_over_pi, "mu_i": fr.mu_i, "mu_e": fr.mu_e,
                         "mode": r.mode.value if r.mode else None, "status": r.status.value,
                         "eps_first_slip": r.eps_first_slip,
                         # True: the slip began before detection did (ε ≤ 0.01): eps_first_slip is None then,
                         # and not because nothing slipped
                         "first_slip_censored": r.classification.first_slip_censored,
                         "first_slip_contact": first.contact if first else None,
                         "first_slip_direction": first.direction if first else None, "peak_force": r.peak_force,
                         "linear_mode": t.linear_mode, "eta_i": t.eta_i, "eta_e": t.eta_e,
                         "elastica_slip": t.elastica_slip, "elastica_eps_first_slip": t.elastica_eps_first_slip})
        return rows

    def columns(self) -> dict[str, np.ndarray]:
        """``rows()`` as columns, one array per field (``to_pandas()`` gives the same table)."""
        rows = self.rows()
        return {k: np.array([row[k] for row in rows]) for k in (rows[0] if rows else {})}
