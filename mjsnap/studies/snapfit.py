"""The snap-fit study (issue 16, part 3): insertion to snap-in and extraction by a hook at the shell's middle,
over the hole's opening Ψ and its friction μ_e at one shell, and how the extraction force compares with the
insertion force.  Each point is one run until extract (``Scenario.until``); they run in parallel."""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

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


def figure_name(params: RunParams, suffix: str = "png") -> str:
    """The point's insertion-and-extraction figure in the study's folder."""
    return f"insertion_psi{params.opening.psi_over_pi:g}_mue{params.friction.mu_e:g}.{suffix}"


def snapfit_row(params: RunParams, figures: Path | None = None, suffix: str = "png") -> dict:
    """Run one point until extract and return its row (top level: it runs in a worker process); with ``figures``
    (a folder), draw its insertion and extraction there, beside the quasi-static paths (``figure_name``)."""
    from ..analysis.insertion import insertion_columns
    from ..pipeline import run

    result = run(params)
    record = result.to_dict()
    op, fr = params.opening, params.friction
    row = {"phi": op.phi_over_pi, "psi": op.psi_over_pi, "mu_i": fr.mu_i, "mu_e": fr.mu_e, "status": record["status"],
           **insertion_columns(record), "message": record["message"]}
    if figures is not None and result.insertion is not None:
        from ..io.files import save_figure
        from ..plots import insertion_figure

        save_figure(Path(figures) / figure_name(params, suffix), insertion_figure(result))
    return row


def snapfit_keyed(task: tuple[str, RunParams], figures: Path | None = None, suffix: str = "png") -> tuple[str, dict]:
    """``snapfit_row`` of a (key, params) task, with its key: the points come back as they finish."""
    key, params = task
    return key, snapfit_row(params, figures, suffix)


def _cell(value, digits: int = 3) -> str:
    return "–" if value is None else f"{value:.{digits}g}"


def report_text(rows: list[dict], figures: list[str], ratio_figure: str) -> str:
    """The study's report (markdown): the table of simulated and quasi-static peaks and ratios, the ratio map
    and each point's curves."""
    lines = ["# Snap-fit: insertion and extraction, simulated and quasi-static", "",
             f"Φ/π = {rows[0]['phi']:g}, μ_i = {rows[0]['mu_i']:g}. Forces in B/R²; the insertion's largest record "
             "and its peak smoothed over 0.02 in ε, the extraction's under a Hann window of 0.1 R of the hook's "
             "travel; the paths are the quasi-static insertion to the plate and the pull-out from the cavity "
             "(`theory.insertion`, `theory.extraction`). Where the path snaps while the indenter pushes (a tip that "
             "can neither hold nor slide), the smoothed peak averages the drop in and the largest record is the "
             "measure, with an overshoot that falls with the speed and with N (README, the insertion); elsewhere the "
             "smoothed peak is. The simulated ratio divides by the smoothed peak. The rest's tilt is the right tip's "
             "height less the left's as the snap-in left the shell (R); the run turns it level before the hook takes "
             "hold, as the pull-out's path starts (README, \"The pull-out of a turned rest\"). A shell that came to "
             "rest on the corners (squeezed between them, its tips caught on them: `theory.extraction.from_corners`) "
             "is compared with the path from there, filtered as the record is. Where a tip left behind at the "
             "pull-out path's snap can stop soon after it, a slow pull may lock (`theory.extraction.lock`; "
             "README, \"The lock in theory\"): its peak is given beside the path's.", "",
             "| Ψ/π | μ_e | status | insertion sim (largest, smoothed) / path | rest's tilt | extraction sim / path | "
             "ratio sim / paths |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['psi']:g} | {r['mu_e']:g} | {r['status']} | {_cell(r['insertion_peak_force'])}, "
                     f"{_cell(r['insertion_smoothed_peak_force'])} / "
                     f"{_cell(r['theory_insertion_peak_force'])} | {_cell(r.get('extraction_settled_tilt'), 2)} | "
                     f"{_cell(r['extraction_smoothed_peak_force'])} / {_pull_path(r)} | {_cell(r['extraction_ratio'])} / "
                     f"{_cell(r['theory_extraction_ratio'])} |")
    lines += ["", f"![the extraction's peak over the insertion's]({ratio_figure})", ""]
    for r, name in zip(rows, figures):
        lines += [f"## Ψ/π = {r['psi']:g}, μ_e = {r['mu_e']:g}", "", r["message"], "", f"![insertion and extraction]({name})", ""]
    return "\n".join(lines)


def _pull_path(row: dict) -> str:
    """The pull-out path's peak beside the simulated one: the natural rest's, the filtered peak of the path from
    the corners where the run rested there, or where the pull jammed the lock of a tip left behind at the path's
    snap (``theory.quasistatic.lock``), if the path has one."""
    if row.get("extracted") in (False, 0) and row.get("theory_lock_peak_force") is not None:
        return f"{_cell(row['theory_lock_peak_force'])} (jammed: the lock of a tip left behind)"
    path = (f"{_cell(row['theory_rest_extraction_peak_force'])} (from the corners)"
            if row.get("extraction_rest") == "corners" else _cell(row["theory_extraction_peak_force"]))
    return path + (f"; a slow pull may lock: {_cell(row['theory_lock_peak_force'])}" if _may_lock(row) else "")


def _may_lock(row: dict) -> bool:
    """Where a slow pull-out may lock (``theory.quasistatic.lock.MAY_LOCK_WITHIN``)."""
    from ..theory.quasistatic.lock import MAY_LOCK_WITHIN

    delay = row.get("theory_lock_delay")
    return delay is not None and row.get("theory_lock_peak_force") is not None and delay <= MAY_LOCK_WITHIN


def ratio_points(rows) -> list[tuple]:
    """(Ψ/π, μ_e, ratio, pulled out, the paths' ratio, the lock's over the insertion path's where a slow pull may
    lock, else None) for the extraction-ratio figure."""
    return [(r["psi"], r["mu_e"], r["extraction_ratio"], bool(r["extracted"]), r.get("theory_extraction_ratio"),
             r["theory_lock_peak_force"] / r["theory_insertion_peak_force"]
             if _may_lock(r) and r.get("theory_insertion_peak_force") else None) for r in rows]
