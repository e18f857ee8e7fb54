"""The snap-fit study (issue 16, part 3): insertion to snap-in and extraction by a hook at the shell's middle,
over the hole's opening Ψ and its friction μ_e at one shell, and how the extraction force compares with the
insertion force.  Each point is one run until extract (``Scenario.until``); they run in parallel."""

from __future__ import annotations

from dataclasses import dataclass, replace

from ..analysis.insertion import INSERTION_COLUMNS
from ..params import RunParams

#: The table's columns, one row per point (units of R, B/R², B/R; angles over π).
COLUMNS = ("phi", "psi", "mu_i", "mu_e", "status", *INSERTION_COLUMNS, "message")


@dataclass(frozen=True)
class SnapFitPlan:
    """The grid: one shell (``template``'s), the hole's angles ``psi`` (over π) and its friction ``mu_e``."""

    template: RunParams
    psi: tuple[float, ...]
    mu_e: tuple[float, ...]

    def points(self) -> tuple[RunParams, ...]:
        from ..scenario import Opening

        runs = []
        for psi in self.psi:
            opening = Opening.from_over_pi(self.template.opening.phi_over_pi, psi, warn=False)
            for mu_e in self.mu_e:
                friction = replace(self.template.friction, mu_e=mu_e)
                runs.append(self.template.with_changes(opening=opening, friction=friction).to_plate())
        return tuple(runs)


def snapfit_row(params: RunParams) -> dict:
    """Run one point until extract and return its row (top level: it runs in a worker process)."""
    from ..analysis.insertion import insertion_columns
    from ..pipeline import run

    record = run(params).to_dict()
    op, fr = params.opening, params.friction
    return {"phi": op.phi_over_pi, "psi": op.psi_over_pi, "mu_i": fr.mu_i, "mu_e": fr.mu_e, "status": record["status"],
            **insertion_columns(record), "message": record["message"]}


def ratio_points(rows) -> list[tuple]:
    """(Ψ/π, μ_e, ratio, pulled out, the paths' ratio) for the extraction-ratio figure."""
    return [(r["psi"], r["mu_e"], r["extraction_ratio"], bool(r["extracted"]), r.get("theory_extraction_ratio"))
            for r in rows]
