"""One run's folder, as a sink of the pipeline.

Files written (each atomically):
- ``summary.json``: the reproducible record (``RunResult.to_dict``) plus ``timing``;
- ``curve.csv``: the force curve and the per-contact records, with its column dictionary
  ``curve.columns.json`` (name, unit, meaning);
- ``force.png`` and ``shapes.png``.
``run.mcap`` is its own sink (``mcap_writer.McapSink``).
"""

from __future__ import annotations

from pathlib import Path

from .columns import write_dictionary
from .files import csv_text, format_value, save_figure, write_json, write_text


class RunFolder:
    """Writes a finished run's summary, curve and figures into ``folder``."""

    frame_interval = None

    def __init__(self, folder: Path) -> None:
        self.folder = Path(folder)
        self.written: list[Path] = []
        self.scene = None

    def __enter__(self) -> "RunFolder":
        return self

    def __exit__(self, *exc) -> None:
        return None

    def begin(self, params, scene) -> None:
        self.scene = scene

    def frame(self, frame) -> None:  # pragma: no cover - frame_interval is None: never called
        pass

    def finish(self, result) -> None:
        from .. import plots

        columns = result.curve_columns()
        self.written = [
            write_json(self.folder / "summary.json", {**result.to_dict(), "timing": result.timing()}),
            write_text(self.folder / "curve.csv", csv_text(columns, format_value)),
            write_dictionary(self.folder / "curve.csv", columns, title="one run's force curve and contact records"),
            save_figure(self.folder / "force.png", plots.run_force_figure(result)),
            save_figure(self.folder / "shapes.png", plots.run_shapes_figure(result, self.scene)),
        ]
