"""One run's folder, as a sink of the pipeline.

Files written (each atomically):
- ``summary.json``: the reproducible record (``RunResult.to_dict``) plus ``timing``;
- ``curve.csv``: the force curve and the per-contact records, with its column dictionary
  ``curve.columns.json`` (name, unit, meaning);
- ``force.png`` and ``shapes.png``; for a run until the snap ``insertion.png``, and ``extraction.csv``
  (the hook's travel and pull, each contact's normal force; with its dictionary) if the shell was pulled out;
  ``run.gif`` (the run animated) if asked for.
``run.mcap`` is its own sink (``mcap_writer.McapSink``).

``StagedFolder`` is where the command line points both sinks: the files of one run are
written into a hidden staging folder inside the target and moved into place together
once every one of them is complete, so a full disk, a file size limit or a killed run
never leaves a folder holding half of one run (or a mix of two).  The target is locked
(``flock``, released by the kernel if the process dies) for the whole run: a second run
into the same folder is refused at once.  What a killed run left (its staging folder,
``.part`` files) is removed by the next run into that folder.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import shutil
import tempfile
from pathlib import Path

from ..errors import InputError
from .columns import write_dictionary
from .files import csv_text, format_value, save_figure, write_json, write_text


class RunFolder:
    """Writes a finished run's summary, curve and figures into ``folder``."""

    frame_interval = None

    def __init__(self, folder: Path, movie: bool = False) -> None:
        self.folder = Path(folder)
        self.movie = movie          # also write run.gif, the run animated (plots.movie)
        self.written: list[Path] = []
        self.scene = None
        self._drawers: list = []

    def __enter__(self) -> "RunFolder":
        return self

    def __exit__(self, *exc) -> None:
        for drawer in self._drawers:   # a run that failed leaves no drawer waiting
            drawer.close()

    def begin(self, params, scene) -> None:
        from ..beside import Beside

        self.scene = scene
        # The figures cost matplotlib's import (0.5 s) and 0.4 s and 0.3 s to draw: two drawers import it on a
        # spare core while MuJoCo steps, and draw one figure each once the run has ended.
        self._drawers = [Beside.ready(_import_plots), Beside.ready(_import_plots)]

    def frame(self, frame) -> None:  # pragma: no cover - frame_interval is None: never called
        pass

    def finish(self, result) -> None:
        force, shapes = self._drawers
        force.submit(_save_force, self.folder / "force.png", result)
        shapes.submit(_save_shapes, self.folder / "shapes.png", result, self.scene)
        columns = result.curve_columns()
        self.written = [
            write_json(self.folder / "summary.json", {**result.to_dict(), "timing": result.timing()}),
            write_text(self.folder / "curve.csv", csv_text(columns, format_value)),
            *write_dictionary(self.folder / "curve.csv", columns, title="one run's force curve and contact records"),
        ]
        if result.insertion is not None:   # a run until the snap
            from .. import plots

            self.written.append(save_figure(self.folder / "insertion.png", plots.insertion_figure(result)))
            extraction = result.insertion.extraction
            if extraction is not None:
                columns = {"hook_travel": extraction.travel, "hook_force": extraction.force}
                if extraction.normal_force is not None and len(extraction.normal_force):
                    columns |= {f"normal_{role.key}": extraction.normal_force[:, k] for k, role in enumerate(result.curve.roles)}
                self.written += [write_text(self.folder / "extraction.csv", csv_text(columns, format_value)),
                                 *write_dictionary(self.folder / "extraction.csv", columns,
                                                   title="the hook's pull-out of the shell")]
        self.written += [force.result(), shapes.result()]
        if self.movie:
            self.written.append(_save_movie(self.folder / "run.gif", result, self.scene))


def _import_plots() -> None:
    from .. import plots  # noqa: F401  (imported to be ready)


def _save_force(path: Path, result) -> Path:
    from .. import plots

    return save_figure(path, plots.run_force_figure(result))


def _save_movie(path: Path, result, scene) -> Path:
    from ..plots.movie import FPS, movie_frames
    from ..plots.run import run_title
    from .files import save_gif

    return save_gif(path, movie_frames(result, scene, title=run_title(result, friction=True)), FPS)


def _save_shapes(path: Path, result, scene) -> Path:
    from .. import plots

    return save_figure(path, plots.run_shapes_figure(result, scene))


#: The lock file of mjsnap 0.3 and earlier: removed where found (the lock is now on the folder itself).
LOCK_NAME = ".mjsnap-run.lock"
#: Every file a run may write into its folder: a new run removes those it does not write itself, so the folder
#: holds one run's files (never anything else of the folder's).
RUN_FILES = ("summary.json", "curve.csv", "curve.columns.json", "force.png", "shapes.png", "run.mcap",
             "insertion.png", "extraction.csv", "extraction.columns.json", "run.gif")


def lock_folder(folder: Path) -> int:
    """An exclusive ``flock`` on the folder's own descriptor (released by the kernel if the process dies): the
    descriptor, to ``os.close`` when done.  A folder another mjsnap command holds is refused (``--out``)."""
    descriptor = os.open(folder, os.O_RDONLY)
    try:
        fcntl.flock(descriptor, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(descriptor)
        raise InputError("out", str(folder), "a folder no other mjsnap run is writing into (one is running "
                                             "there now: wait for it, or use another --out)") from None
    return descriptor


class StagedFolder:
    """A locked run folder whose files are written into ``path`` (staging) and moved into place by ``commit``.
    The lock is an ``flock`` on the folder's own descriptor: it leaves no file behind."""

    def __init__(self, folder: Path) -> None:
        self.folder = Path(folder)
        self._lock = lock_folder(self.folder)
        self._remove_leftovers()
        self.path = Path(tempfile.mkdtemp(dir=self.folder, prefix=".staging-"))

    def _remove_leftovers(self) -> None:
        """What a killed run left behind; safe, since the lock says no run is writing here."""
        for leftover in self.folder.glob(".staging-*"):
            shutil.rmtree(leftover, ignore_errors=True)
        for leftover in [*self.folder.glob(".*.part"), self.folder / LOCK_NAME]:
            with contextlib.suppress(OSError):
                leftover.unlink()

    def __enter__(self) -> "StagedFolder":
        return self

    def __exit__(self, kind, value, traceback) -> None:
        shutil.rmtree(self.path, ignore_errors=True)   # after commit, an empty folder; after a failure, everything
        os.close(self._lock)

    def commit(self, written) -> list[Path]:
        """Move the staged files into the folder (renames: they cannot run out of space); their final paths."""
        final = []
        for path in written:
            target = self.folder / Path(path).name
            os.replace(path, target)
            final.append(target)
        names = {p.name for p in final}
        for stale in RUN_FILES:   # an earlier run's file this run did not write (its MCAP, its extraction)
            if stale not in names:
                with contextlib.suppress(FileNotFoundError):
                    (self.folder / stale).unlink()
        return final
