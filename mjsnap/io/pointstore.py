"""The finished points of a study that is not a sweep (``mjsnap snapfit``): one JSON file per point under the
study's folder, written the moment the point finishes, so that a study stopped by Ctrl-C, SIGTERM or a crash
keeps them, and the same command resumes where it stopped.

A point's file is named by its key (``batch.grid.point_key``: its full parameters and the versions of mjsnap
and MuJoCo), and holds the parameters beside the row: a point is reused only if both match.  Files are
written whole or not at all (``files.write_json``); one that cannot be read is run again.
"""

from __future__ import annotations

import json
from pathlib import Path

from .files import json_ready, write_json

#: The folder of point files inside the study's folder.
POINTS_FOLDER = "points"


def _plain(record: dict) -> dict:
    """The record as JSON gives it back (lists for tuples, None for NaN): what a saved file is compared with."""
    return json.loads(json.dumps(json_ready(record)))


class PointStore:
    def __init__(self, folder: Path) -> None:
        self.folder = Path(folder) / POINTS_FOLDER
        self.folder.mkdir(exist_ok=True)

    def _path(self, key: str) -> Path:
        return self.folder / f"{key}.json"

    def finished(self, key: str, params: dict) -> dict | None:
        """The row saved for ``key`` if its parameters are ``params``; None if there is none or it is unreadable."""
        try:
            record = json.loads(self._path(key).read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None
        if not isinstance(record, dict) or record.get("params") != _plain(params) or not isinstance(record.get("row"), dict):
            return None
        return record["row"]

    def save(self, key: str, params: dict, row: dict) -> dict:
        """Write the point's file; the row as a resumed run will read it back (NaN as None, lists for tuples)."""
        record = _plain({"params": params, "row": row})
        write_json(self._path(key), record)
        return record["row"]
