"""Files: every write goes to a temporary name in the same folder and is renamed
when complete, so a killed process never leaves a truncated result behind."""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
import os
import tempfile
from pathlib import Path
from typing import Iterator

import numpy as np

from ..errors import InputError


def writable_folder(path: str | Path, parameter: str = "out") -> Path:
    """Create ``path`` if needed and check it can be written; InputError otherwise."""
    folder = Path(path)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=folder, prefix=".mjsnap-probe-"):
            pass
    except OSError as error:
        raise InputError(parameter, str(path), f"a folder that can be created and written ({error.strerror})") from None
    return folder


@contextlib.contextmanager
def atomic_path(target: Path) -> Iterator[Path]:
    """Yield a temporary path next to ``target``; rename it onto ``target`` if the block succeeds."""
    target = Path(target)
    handle, temporary = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".part")
    os.close(handle)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(temporary, 0o666 & ~umask)  # mkstemp makes 0600; a result file gets the usual permissions
    try:
        yield Path(temporary)
        os.replace(temporary, target)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(temporary)
        raise


def write_text(target: Path, text: str) -> Path:
    with atomic_path(target) as temporary:
        temporary.write_text(text, encoding="utf-8")
    return target


def write_json(target: Path, record: dict) -> Path:
    return write_text(target, json.dumps(record, indent=2, sort_keys=False, allow_nan=False) + "\n")


def csv_text(columns: dict, format_value) -> str:
    """A header row and one row per sample; ``format_value`` turns each value into text."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    names = list(columns)
    writer.writerow(names)
    for row in zip(*(columns[n] for n in names)):
        writer.writerow([format_value(v) for v in row])
    return buffer.getvalue()


def save_figure(target: Path, fig, dpi: int = 150) -> Path:
    with atomic_path(target) as temporary:
        fig.savefig(temporary, dpi=dpi, format=target.suffix.lstrip("."))
    return target


def format_value(x) -> str:
    """CSV text of one value: shortest round-trip repr, empty for NaN (so files are reproducible)."""
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    x = float(x)
    return "" if math.isnan(x) else repr(x)
