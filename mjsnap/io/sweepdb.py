"""The sweep results database: one SQLite file (stdlib sqlite3, WAL), one row per finished point.

- The file is marked as mjsnap's with ``PRAGMA application_id`` and carries its schema
  version in ``PRAGMA user_version``; anything else is refused with an InputError.
- Each point is committed as it finishes, so a killed sweep loses only the points in flight.
- A point's row is keyed by ``grid.point_key`` (every parameter and the versions), and
  belongs to an *option set* (every run option but the grid coordinates).  Rows from
  different option sets are never mixed silently: readers pick one (``option_sets``).
- WAL while a sweep writes (readers never block it), a single plain file when it is done.
- One sweep writes a database at a time: ``writer`` takes an exclusive ``flock`` on the
  file (released by the kernel even if the process is killed); a second sweep is refused.
  Readers (export, compare) need no lock: WAL lets them read while a sweep writes.
"""

from __future__ import annotations

import contextlib
import datetime as _dt
import fcntl
import json
import math
import os
import sqlite3
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator

import numpy as np

from ..engines.recording import Curve
from ..errors import InputError
from .migrations import CURVES_TABLE, MIGRATIONS, migrate, transaction
from .sweepdb_check import OPTION_SET_COLUMNS, row_problems, structure_problem

#: "mjsn" as a 32-bit integer, in the file header (sqlite.org/fileformat.html#application_id).
APPLICATION_ID = 0x6D6A736E
SCHEMA_VERSION = 2

_SCHEMA = """
CREATE TABLE option_sets (
    id TEXT PRIMARY KEY,
    options TEXT NOT NULL,          -- JSON: material, numerics, kinetic ratio, versions
    created_at TEXT NOT NULL
);
CREATE TABLE points (
    key TEXT PRIMARY KEY,
    options_id TEXT NOT NULL REFERENCES option_sets(id),
    phi REAL NOT NULL, psi REAL NOT NULL, mu_i REAL NOT NULL, mu_e REAL NOT NULL,   -- angles over π
    mode TEXT,                      -- NULL when the run diverged
    status TEXT NOT NULL, message TEXT NOT NULL, reason TEXT NOT NULL,
    eps_first_slip REAL, first_slip_contact TEXT, first_slip_direction TEXT,
    reverse_corner_slip INTEGER NOT NULL,
    peak_force REAL, peak_force_N REAL, eps_reached REAL,
    tip_left REAL, tip_right REAL,  -- outward tip displacement at the end, units of R
    linear_mode TEXT NOT NULL, linear_slip TEXT, eta_i REAL, eta_e REAL, force_slope REAL,
    elastica_slip TEXT, elastica_eps_first_slip REAL, elastica_status TEXT NOT NULL,
    slip_events TEXT NOT NULL,      -- JSON list of {eps, contact, direction}
    summary TEXT NOT NULL,          -- JSON: the run's full reproducible summary
    wall_s REAL NOT NULL, steps INTEGER NOT NULL, finished_at TEXT NOT NULL
);
CREATE INDEX points_by_options ON points (options_id, mu_i, mu_e, psi, phi);
""" + CURVES_TABLE

#: The columns a caller provides for one point, in table order (its curve goes to ``curves``).
POINT_COLUMNS = (
    "key", "options_id", "phi", "psi", "mu_i", "mu_e", "mode", "status", "message", "reason",
    "eps_first_slip", "first_slip_contact", "first_slip_direction", "reverse_corner_slip",
    "peak_force", "peak_force_N", "eps_reached", "tip_left", "tip_right",
    "linear_mode", "linear_slip", "eta_i", "eta_e", "force_slope",
    "elastica_slip", "elastica_eps_first_slip", "elastica_status",
    "slip_events", "summary", "wall_s", "steps", "finished_at",
)
#: The columns of ``curves``, one row per recorded sample of a point.
CURVE_COLUMNS = ("point_key", "sample", "eps", "force", "force_min", "force_max")


@dataclass(frozen=True)
class OptionSet:
    id: str
    options: dict
    created_at: str
    points: int


def _connect(path: Path) -> sqlite3.Connection:
    connection = sqlite3.connect(path, timeout=30.0, isolation_level=None)  # autocommit; transactions explicit
    connection.row_factory = sqlite3.Row
    return connection


def _refuse(path: Path, allowed: str) -> InputError:
    return InputError("db", str(path), allowed)


def _version(connection: sqlite3.Connection, path: Path) -> int:
    try:
        application_id = connection.execute("PRAGMA application_id").fetchone()[0]
        version = connection.execute("PRAGMA user_version").fetchone()[0]
    except sqlite3.DatabaseError:
        raise _refuse(path, "an mjsnap sweep database (this file is not an SQLite database)") from None
    if application_id != APPLICATION_ID:
        raise _refuse(path, "an mjsnap sweep database (this SQLite file was not made by mjsnap sweep)")
    if version not in MIGRATIONS and version != SCHEMA_VERSION:
        raise _refuse(path, f"an mjsnap database of schema version {SCHEMA_VERSION} or older (this file has version "
                            f"{version}); use another --db, or the mjsnap version that made it")
    return version


def _check(connection: sqlite3.Connection, path: Path) -> None:
    """Refuse what is not an mjsnap database; bring an older schema up to date (nothing is lost: tests)."""
    version = _version(connection, path)
    _check_structure(connection, path, version)
    if version != SCHEMA_VERSION:
        try:
            migrate(connection, version)
        except sqlite3.OperationalError as error:
            raise _refuse(path, f"a database of schema version {SCHEMA_VERSION}; this one has version {version} and "
                                f"could not be brought up to date here ({error}): make it writable, or use "
                                "the mjsnap version that made it") from None
        _check_structure(connection, path)


def open_existing(path: str | Path) -> sqlite3.Connection:
    """A connection to an existing mjsnap database, for reading; InputError if it is not one."""
    path = Path(path)
    if not path.is_file():
        raise _refuse(path, "an existing mjsnap sweep database file")
    connection = _connect(path)
    _check(connection, path)
    _check_contents(connection, path)
    return connection


def _tables(version: int) -> dict[str, tuple[str, ...]]:
    tables = {"option_sets": OPTION_SET_COLUMNS, "points": POINT_COLUMNS}
    return tables | {"curves": CURVE_COLUMNS} if version >= 2 else tables


def _check_structure(connection: sqlite3.Connection, path: Path, version: int = SCHEMA_VERSION) -> None:
    problem = structure_problem(connection, _tables(version))
    if problem:
        raise damaged(path, problem)


def _check_contents(connection: sqlite3.Connection, path: Path) -> None:
    """Every row a reader will read, read once; the first problem and how many points are readable."""
    count, problems = row_problems(connection)
    if problems:
        bad = sum(p.startswith("point ") for p in problems)
        raise damaged(path, f"{problems[0]}{f' (and {len(problems) - 1} more problems)' if len(problems) > 1 else ''}; "
                            f"{count - bad} of {count} points are readable")


def _create_or_open(path: Path) -> sqlite3.Connection:
    try:
        connection = _connect(path)
        empty = connection.execute("SELECT count(*) FROM sqlite_schema").fetchone()[0] == 0
    except sqlite3.DatabaseError:
        raise _refuse(path, "an mjsnap sweep database (this file is not an SQLite database)") from None
    except OSError as error:
        raise _refuse(path, f"a file that can be created and written ({error.strerror})") from None
    if empty and path.stat().st_size == 0:
        # One transaction: a file killed while being created is empty, not half an mjsnap database.
        connection.executescript(f"BEGIN IMMEDIATE; {_SCHEMA} PRAGMA application_id = {APPLICATION_ID}; "
                                 f"PRAGMA user_version = {SCHEMA_VERSION}; COMMIT;")
    _check(connection, path)
    try:
        connection.execute("PRAGMA journal_mode = WAL")
    except sqlite3.OperationalError as error:
        connection.close()
        raise _refuse(path, f"a database in a folder mjsnap can write: SQLite keeps its journal beside the file "
                            f"({error})") from None
    connection.execute("PRAGMA synchronous = NORMAL")  # with WAL: durable at each checkpoint, never corrupt
    return connection


def _not_a_regular_file(path: Path) -> InputError:
    what = "a folder" if path.is_dir() else "not a regular file (a device, a FIFO or a socket)"
    return _refuse(path, f"a database file (this is {what})")


def check_target(path: str | Path) -> set[str]:
    """Refuse, before anything is written anywhere, a --db that exists and is not a usable mjsnap database;
    the keys of the points it already holds (read only: a finished sweep needs no write access at all)."""
    path = Path(path)
    if path.exists() and not path.is_file():
        raise _not_a_regular_file(path)
    if not (path.is_file() and path.stat().st_size > 0):
        return set()
    connection = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        version = _version(connection, path)
        _check_structure(connection, path, version)
        connection.row_factory = sqlite3.Row
        _check_contents(connection, path)
        return {row[0] for row in connection.execute("SELECT key FROM points")}
    except sqlite3.DatabaseError as error:
        raise damaged(path, error) from None
    finally:
        connection.close()


def damaged(path: Path, error: Exception | str) -> InputError:
    text = " ".join(str(error).split())   # SQLite's reports span lines; the refusal is one
    return _refuse(path, f"an undamaged mjsnap database (damaged database: {text}; check it with "
                         f"sqlite3 {path.name} 'PRAGMA integrity_check')")


class SweepWriter:
    """The one writer of a database during a sweep.  Use as a context manager."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        if self.path.exists() and not self.path.is_file():
            raise _not_a_regular_file(self.path)
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._lock = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o666)
        except OSError as error:
            raise _refuse(self.path, f"a file that can be created and written ({error.strerror})") from None
        try:
            fcntl.flock(self._lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(self._lock)
            raise _refuse(self.path, "a database no other process is writing (another mjsnap sweep or paper "
                                     "is writing it now: wait for it, or write elsewhere)") from None
        try:
            self.connection = _create_or_open(self.path)
        except BaseException:
            os.close(self._lock)
            raise

    def __enter__(self) -> "SweepWriter":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        with contextlib.suppress(sqlite3.Error):
            # At rest the database is one plain file: readers then make no -wal/-shm files beside it.
            # (If a reader has it open this fails harmlessly and the file stays in WAL mode.)
            self.connection.execute("PRAGMA journal_mode = DELETE")
        with contextlib.suppress(sqlite3.Error):
            self.connection.close()
        os.close(self._lock)  # releases the flock

    def finished_keys(self) -> set[str]:
        return {row[0] for row in self.connection.execute("SELECT key FROM points")}

    def add_option_set(self, option_id: str, options: dict, created_at: str) -> None:
        self.connection.execute("INSERT OR IGNORE INTO option_sets VALUES (?, ?, ?)",
                                (option_id, json.dumps(options, sort_keys=True), created_at))

    def add_point(self, row: dict) -> None:
        """Commit one point and its curve together; a key already present is left as it is (never run twice)."""
        placeholders = ", ".join("?" for _ in POINT_COLUMNS)
        with transaction(self.connection):
            added = self.connection.execute(
                f"INSERT OR IGNORE INTO points ({', '.join(POINT_COLUMNS)}) VALUES ({placeholders})",
                tuple(row[c] for c in POINT_COLUMNS)).rowcount
            if added:
                self.connection.executemany(f"INSERT INTO curves VALUES ({', '.join('?' for _ in CURVE_COLUMNS)})",
                                            row["curve"])


def option_sets(connection: sqlite3.Connection) -> tuple[OptionSet, ...]:
    rows = connection.execute(
        "SELECT o.id, o.options, o.created_at, count(p.key) FROM option_sets o "
        "LEFT JOIN points p ON p.options_id = o.id GROUP BY o.id ORDER BY o.created_at, o.id").fetchall()
    return tuple(OptionSet(r[0], json.loads(r[1]), r[2], r[3]) for r in rows)


def choose_option_set(connection: sqlite3.Connection, path: str | Path, wanted: str | None) -> OptionSet:
    """The option set a reader works on: ``wanted`` (an id or its prefix), or the only one there is."""
    sets = [s for s in option_sets(connection) if s.points > 0]
    if not sets:
        raise _refuse(Path(path), "a database with at least one finished point (this one has none)")
    if wanted is None:
        if len(sets) > 1:
            listing = ", ".join(f"{s.id} ({s.points} points)" for s in sets)
            raise InputError("options", "not given", f"one of the option sets in this database, which holds "
                                                      f"{len(sets)}: {listing}")
        return sets[0]
    matches = [s for s in sets if s.id.startswith(wanted)]
    if len(matches) != 1:
        raise InputError("options", wanted, "an option set id (or unique prefix) of this database: "
                                            + ", ".join(s.id for s in sets))
    return matches[0]


def points(connection: sqlite3.Connection, option_id: str) -> Iterator[sqlite3.Row]:
    """The rows of one option set, ordered by friction, then Ψ̃, then Φ̃."""
    yield from connection.execute("SELECT * FROM points WHERE options_id = ? ORDER BY mu_i, mu_e, psi, phi",
                                  (option_id,))


def results(connection: sqlite3.Connection, option_id: str) -> list:
    """The runs of one option set as RunResults (their curves hold ε and F only), in ``points`` order."""
    from ..analysis.result import RunResult

    return [RunResult.from_dict(json.loads(row["summary"]), curve_of(connection, row["key"]), row["wall_s"])
            for row in points(connection, option_id)]


def curve_of(connection: sqlite3.Connection, key: str) -> Curve:
    """The stored force curve of one point (ε, F and the load cell's extremes)."""
    samples = connection.execute("SELECT eps, force, force_min, force_max FROM curves WHERE point_key = ? "
                                 "ORDER BY sample", (key,)).fetchall()
    eps, force, low, high = (np.array([s[k] for s in samples], dtype=float).reshape(-1) for k in range(4))
    return Curve(eps, force, force_min=low, force_max=high)


def _now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def row_of(result, key: str, options_id: str) -> dict:
    """The database row of one finished run: its ``to_dict`` record, the flat columns, and its (ε, F) curve."""
    record = result.to_dict()
    p, theory, first = result.params, record["theory"], record["first_slip"]
    return {
        "key": key, "options_id": options_id,
        "phi": p.opening.phi_over_pi, "psi": p.opening.psi_over_pi, "mu_i": p.friction.mu_i, "mu_e": p.friction.mu_e,
        "mode": record["mode"], "status": record["status"], "message": record["message"], "reason": record["reason"],
        "eps_first_slip": record["eps_first_slip"],
        "first_slip_contact": first["contact"] if first else None,
        "first_slip_direction": first["direction"] if first else None,
        "reverse_corner_slip": int(record["reverse_corner_slip"]),
        "peak_force": record["peak_force"], "peak_force_N": record["peak_force_N"],
        "eps_reached": record["eps_reached"],
        "tip_left": record["tip_displacement"]["left"], "tip_right": record["tip_displacement"]["right"],
        "linear_mode": theory["linear_mode"], "linear_slip": theory["linear_slip"],
        "eta_i": theory["eta_i"], "eta_e": theory["eta_e"], "force_slope": theory["force_slope"],
        "elastica_slip": theory["elastica_slip"], "elastica_eps_first_slip": theory["elastica_eps_first_slip"],
        "elastica_status": theory["elastica_status"],
        "slip_events": json.dumps(record["slip_events"]),
        "curve": _curve_rows(result.curve, key),
        "summary": json.dumps(record, sort_keys=True),
        "wall_s": result.wall_time, "steps": record["steps"], "finished_at": _now(),
    }


def _curve_rows(curve: Curve, key: str) -> list[tuple]:
    def column(values) -> list:
        return [None] * len(curve.eps) if values is None else [_finite_or_none(v) for v in np.asarray(values).tolist()]

    return list(zip([key] * len(curve.eps), range(len(curve.eps)), np.asarray(curve.eps).tolist(),
                    column(curve.force), column(curve.force_min), column(curve.force_max)))


def _finite_or_none(value: float):
    return value if math.isfinite(value) else None
