"""Reading a run's MCAP back with the ``mcap`` package (independent of the writer, foxglove-sdk)."""

from __future__ import annotations

import io
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from mcap.exceptions import McapError
from mcap.reader import make_reader

from ..errors import InputError
from .mcap_check import DamagedMcap, verify


@dataclass(frozen=True)
class McapRun:
    topics: dict[str, dict]        # topic -> {"schema", "encoding", "messages"}
    message_count: int
    duration_s: float               # simulated time units, logged as seconds
    params: dict
    versions: dict
    mjcf: str
    mode: str | None
    status: str | None
    events: list[dict]
    curve: dict[str, np.ndarray]    # from /indenter: time, eps, displacement_mm, force, force_N


def _invalid(path: Path, why: str) -> InputError:
    return InputError("mcap", str(path), f"a complete MCAP file written by 'mjsnap run' ({why})")


#: Larger than any run mjsnap writes by far (a default run's MCAP is about 1 MB); a bigger file is not one of ours.
MAX_FILE_BYTES = 1 << 31


def read_run(path: str | Path) -> McapRun:
    """Read and check a run's MCAP: every CRC and index (``mcap_check``), then its content.  InputError if it is
    not a sound mjsnap run file; the message names the check that failed."""
    path = Path(path)
    if not path.is_file():
        raise _invalid(path, "no such file" if not path.exists() else "not a regular file")
    try:
        if path.stat().st_size > MAX_FILE_BYTES:
            raise _invalid(path, f"larger than {MAX_FILE_BYTES >> 20} MiB")
        content = path.read_bytes()
    except OSError as error:
        raise _invalid(path, f"cannot be read: {error.strerror}") from None
    try:
        verify(content)
    except DamagedMcap as damage:
        raise _invalid(path, f"damaged: {damage}") from None
    try:
        return _read(content)
    except _Missing as missing:
        raise _invalid(path, str(missing)) from None
    except (McapError, ValueError, KeyError, TypeError, AttributeError, EOFError) as error:
        raise _invalid(path, f"unreadable content ({type(error).__name__})") from None


class _Missing(Exception):
    pass


def _json(text, what: str):
    try:
        return json.loads(text)
    except (ValueError, TypeError):
        raise _Missing(f"{what} is not valid JSON") from None


def _read(content: bytes) -> McapRun:
    reader = make_reader(io.BytesIO(content), validate_crcs=True)
    summary = reader.get_summary()
    if summary is None or summary.statistics is None:
        raise _Missing("no summary section")
    metadata = {m.name: m.metadata for m in reader.iter_metadata()}
    counts: dict[int, int] = {}
    events, curve_rows = [], []
    for _, channel, message in reader.iter_messages(log_time_order=True):
        counts[channel.id] = counts.get(channel.id, 0) + 1
        if channel.topic == "/indenter":
            curve_rows.append(_json(message.data, "a message on /indenter"))
        elif channel.topic == "/events":
            events.append(_json(message.data, "a message on /events"))
    if "mjsnap" not in metadata:
        raise _Missing("no mjsnap metadata")
    missing = [k for k in ("params", "versions", "mjcf") if k not in metadata["mjsnap"]]
    if missing:
        raise _Missing(f"the mjsnap metadata lacks {', '.join(missing)}")
    stats = summary.statistics
    if dict(stats.channel_message_counts) != counts or stats.message_count != sum(counts.values()):
        raise _Missing("message counts differ from the statistics record")
    if not all(isinstance(e, dict) for e in events + curve_rows):
        raise _Missing("a message is not a JSON object")
    topics = {
        ch.topic: {"schema": summary.schemas[ch.schema_id].name, "encoding": ch.message_encoding,
                   "messages": counts.get(ch.id, 0)}
        for ch in summary.channels.values()
    }
    meta = metadata["mjsnap"]
    end = next((e for e in events if e.get("kind") == "end"), {})
    keys = ("time", "eps", "displacement_mm", "force", "force_N")
    curve = {k: np.array([row.get(k, np.nan) for row in curve_rows], dtype=float) for k in keys}  # absent: no value
    params = _json(meta["params"], "the run's parameters")
    if not (isinstance(params, dict) and {"phi", "psi", "friction", "numerics"} <= set(params)):
        raise _Missing("the run's parameters lack phi, psi, friction or numerics")
    return McapRun(
        topics=topics, message_count=stats.message_count,
        duration_s=(stats.message_end_time - stats.message_start_time) * 1e-9,
        params=params, versions=_json(meta["versions"], "the versions record"), mjcf=meta["mjcf"],
        mode=end.get("mode"), status=end.get("status"), events=[e for e in events if e.get("kind") == "slip"],
        curve=curve,
    )
