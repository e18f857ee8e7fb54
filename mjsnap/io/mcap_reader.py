"""Reading a run's MCAP back with the ``mcap`` package (independent of the writer, foxglove-sdk)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from mcap.exceptions import McapError
from mcap.reader import make_reader

from ..errors import InputError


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


def read_run(path: str | Path) -> McapRun:
    """Read and check a run's MCAP: CRCs, summary and statistics.  InputError if it is not one."""
    path = Path(path)
    if not path.is_file():
        raise _invalid(path, "no such file")
    try:
        with path.open("rb") as stream:
            reader = make_reader(stream, validate_crcs=True)
            summary = reader.get_summary()
            if summary is None or summary.statistics is None:
                raise _invalid(path, "no summary section: truncated?")
            metadata = {m.name: m.metadata for m in reader.iter_metadata()}
            counts: dict[int, int] = {}
            events, curve_rows = [], []
            for _, channel, message in reader.iter_messages(log_time_order=True):
                counts[channel.id] = counts.get(channel.id, 0) + 1
                if channel.topic == "/indenter":
                    curve_rows.append(json.loads(message.data))
                elif channel.topic == "/events":
                    events.append(json.loads(message.data))
    except (McapError, ValueError, OSError, EOFError) as error:
        raise _invalid(path, type(error).__name__) from None
    if "mjsnap" not in metadata:
        raise _invalid(path, "no mjsnap metadata")
    stats = summary.statistics
    if dict(stats.channel_message_counts) != counts or stats.message_count != sum(counts.values()):
        raise _invalid(path, "message counts differ from the statistics record")
    topics = {
        ch.topic: {"schema": summary.schemas[ch.schema_id].name, "encoding": ch.message_encoding,
                   "messages": counts.get(ch.id, 0)}
        for ch in summary.channels.values()
    }
    meta = metadata["mjsnap"]
    end = next((e for e in events if e.get("kind") == "end"), {})
    keys = ("time", "eps", "displacement_mm", "force", "force_N")
    curve = {k: np.array([row.get(k, np.nan) for row in curve_rows], dtype=float) for k in keys}  # absent: no value
    return McapRun(
        topics=topics, message_count=stats.message_count,
        duration_s=(stats.message_end_time - stats.message_start_time) * 1e-9,
        params=json.loads(meta["params"]), versions=json.loads(meta["versions"]), mjcf=meta["mjcf"],
        mode=end.get("mode"), status=end.get("status"), events=[e for e in events if e.get("kind") == "slip"],
        curve=curve,
    )
