"""Files: every write goes to a temporary name in the same folder and is renamed
when complete, so a killed process never leaves a truncated result behind.

A FIFO or a character device given as an output (``--csv /dev/stdout``, a named pipe)
is written straight into: renaming over it would replace the node with a plain file.
Outputs are checked before any work (``output_file``): not empty, not a folder, and not
one of the command's own inputs.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
import os
import stat
import tempfile
from pathlib import Path
from typing import Iterator

import numpy as np

from ..errors import InputError


def _not_empty(path: str | Path, parameter: str, what: str) -> None:
    if not str(path).strip():
        raise InputError(parameter, repr(str(path)), f"{what} (an empty name would write into the current folder)")


def writable_folder(path: str | Path, parameter: str = "out") -> Path:
    """Create ``path`` if needed and check it can be written; InputError otherwise."""
    _not_empty(path, parameter, "a folder name")
    folder = Path(path)
    if folder.exists() and not folder.is_dir():
        raise InputError(parameter, str(path), "a folder (this is a file)")
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=folder, prefix=".mjsnap-probe-"):
            pass
    except OSError as error:
        raise InputError(parameter, str(path), f"a folder that can be created and written ({error.strerror})") from None
    return folder


#: Folders whose entries are the process's streams (/dev/stdout is one, a file when the shell redirects it).
STREAM_FOLDERS = (Path("/dev"), Path("/dev/fd"), Path("/proc/self/fd"))


def is_stream(path: Path) -> bool:
    """A FIFO, a character device, or a name in /dev (``/dev/stdout`` redirected to a file is a regular file):
    written straight into, never renamed over, and nothing written beside it."""
    if Path(path).absolute().parent in STREAM_FOLDERS:
        return True
    try:
        mode = os.stat(path).st_mode
    except OSError:
        return False
    return stat.S_ISFIFO(mode) or stat.S_ISCHR(mode)


def _same_file(a: Path, b: Path) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return a.resolve() == b.resolve()


def output_file(path: str | Path, parameter: str, *, inputs: tuple = ()) -> Path:
    """Check an output file before any work: a name, not a folder, not one of ``inputs``, in a writable folder.
    ``inputs`` are paths (the command's input) or (what it is, path) pairs, named in the message."""
    _not_empty(path, parameter, "a file name")
    target = Path(path)
    if target.is_dir():
        raise InputError(parameter, str(path), "a file name (this is a folder)")
    for source in inputs:
        what, source = source if isinstance(source, tuple) else ("the input", source)
        if _same_file(target, Path(source)):
            raise InputError(parameter, str(path), f"a file other than {what} {source} (it would be overwritten)")
    if is_stream(target):
        return target
    if target.exists() and not target.is_file():
        raise InputError(parameter, str(path), "a regular file, a FIFO or a character device")
    writable_folder(target.parent if str(target.parent) else Path("."), parameter)
    return target


@contextlib.contextmanager
def atomic_path(target: Path) -> Iterator[Path]:
    """Yield a temporary path next to ``target``; rename it onto ``target`` if the block succeeds.

    A FIFO or character device is yielded as itself (written in place)."""
    target = Path(target)
    if is_stream(target):
        yield target
        return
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


def write_bytes(target: Path, content: bytes) -> Path:
    with atomic_path(target) as temporary:
        temporary.write_bytes(content)
    return target


def json_ready(value):
    """``value`` with every NaN or infinity as None (JSON's null): JSON has no NaN, and a reader that meets one
    (``NaN`` is Python's own extension) refuses the file."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: json_ready(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_ready(v) for v in value]
    return value


def write_json(target: Path, record: dict) -> Path:
    return write_text(target, json.dumps(json_ready(record), indent=2, sort_keys=False, allow_nan=False) + "\n")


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


def save_gif(target: Path, frames: list, fps: int) -> Path:
    """Write RGB frames ((h, w, 3) uint8 arrays) as a looping GIF with Pillow, atomically."""
    from PIL import Image

    if not frames:
        raise ValueError("a movie needs at least one frame")
    # one palette for the whole movie, from its last frame (it shows every colour the others do): mapping each
    # frame onto it is a tenth of the cost of quantising each frame on its own, and the file is smaller
    palette = Image.fromarray(frames[-1]).quantize(colors=256, method=Image.Quantize.MEDIANCUT)
    images = [Image.fromarray(frame).quantize(palette=palette, dither=Image.Dither.NONE) for frame in frames]
    with atomic_path(target) as temporary:
        images[0].save(temporary, format="GIF", save_all=True, append_images=images[1:], duration=round(1000 / fps),
                       loop=0, optimize=False)
    return target


def cell_text(value) -> str:
    """A table cell: empty for None, text as it is, numbers by ``format_value``."""
    if value is None:
        return ""
    return value if isinstance(value, str) else format_value(value)


def format_value(x) -> str:
    """CSV text of one value: shortest round-trip repr, empty for NaN (so files are reproducible)."""
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    x = float(x)
    return "" if math.isnan(x) else repr(x)
