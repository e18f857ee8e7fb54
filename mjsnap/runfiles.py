"""One run, end to end: simulate, classify, compare with the theory, and write its folder.

Files written (each atomically):
- ``summary.json``: the reproducible record (``results.summary``) plus ``timing``;
- ``curve.csv``: the force curve and the per-contact records;
- ``force.png`` and ``shapes.png``;
- ``run.mcap`` unless turned off.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable

from . import plots
from .classify import Classification, classify
from .mjcf import ModelLayout
from .output import csv_text, save_figure, write_json, write_text
from .params import RunParams
from .results import TheoryAtPoint, curve_columns, format_value, summary, timing
from .simulate import RunOutput, simulate
from .theory.elastica import ElasticaPath, follow_path


def force_figure(run: RunOutput, record: dict, path: ElasticaPath):
    rec = run.recording
    p = run.params
    events = [(e["eps"], e["contact"], e["direction"]) for e in record["slip_events"]]
    title = (f"Φ/π = {p.opening.phi_over_pi:.3g}, Ψ/π = {p.opening.psi_over_pi:.3g}, "
             f"μ_i = {p.friction.mu_i:g}, μ_e = {p.friction.mu_e:g}: {record['mode']}")
    return plots.force_curve_figure(rec.eps, rec.force, events, linear_slope=record["theory"]["force_slope"],
                                    elastica=(path.eps, path.force), force_unit_N=p.material.force_unit, title=title)


def shapes_figure(run: RunOutput, record: dict):
    lay = ModelLayout.of(run.params)
    p = run.params
    title = f"Φ/π = {p.opening.phi_over_pi:.3g}, Ψ/π = {p.opening.psi_over_pi:.3g}: {record['mode']}"
    return plots.shapes_figure(run.recording.vertices, run.recording.eps, pins=(lay.pin_x, lay.pin_y),
                               pin_radius=lay.pin_radius, face_start=lay.indenter_face_start,
                               thickness=lay.capsule_radius, title=title)


def run_and_write(params: RunParams, folder: Path, *, progress: Callable[[float], None] | None = None,
                  mcap: bool = True, frame_interval: float = 0.1) -> tuple[dict, list[Path]]:
    """Simulate ``params`` and write its folder; returns the summary record and the paths written."""
    if not mcap:
        run = simulate(params, progress=progress)
        return _write(run, classify(run), folder)
    from .mcaplog import McapRecorder

    with McapRecorder(params, folder / "run.mcap", frame_interval=frame_interval) as recorder:
        run = simulate(params, progress=progress, on_frame=recorder.frame, frame_interval=frame_interval)
        result = classify(run)
        record, written = _write(run, result, folder)
        written.append(recorder.finish(run, result, record))
    return record, written


def _write(run: RunOutput, result: Classification, folder: Path) -> tuple[dict, list[Path]]:
    path = follow_path(run.params.opening, run.params.numerics.eps_max)  # for the summary and the figure
    record = summary(run, result, TheoryAtPoint.of(run, path))
    written = [
        write_json(folder / "summary.json", {**record, "timing": timing(run)}),
        write_text(folder / "curve.csv", csv_text(curve_columns(run), format_value)),
        save_figure(folder / "force.png", force_figure(run, record, path)),
        save_figure(folder / "shapes.png", shapes_figure(run, record)),
    ]
    return record, written
