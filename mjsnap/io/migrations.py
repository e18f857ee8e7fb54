"""Schema migrations of the sweep database, each one transaction that loses nothing.

- Version 1 (mjsnap 0.2.0) kept each point's force curve as two JSON text columns of
  ``points`` (``curve_eps``, ``curve_force``).
- Version 2 keeps it in the long-format table ``curves`` (one row per sample), which SQL,
  pandas (``read_sql``) and xarray read without parsing JSON.
"""

from __future__ import annotations

import contextlib
import json
import sqlite3
from typing import Callable, Iterator

from ..errors import InputError

CURVES_TABLE = """
CREATE TABLE curves (
    point_key TEXT NOT NULL REFERENCES points(key),
    sample INTEGER NOT NULL,        -- 0, 1, ... in the order recorded (ε increasing)
    eps REAL NOT NULL,              -- indentation Δy/R
    force REAL,                     -- F_y R²/B on the indenter: the load cell's mean over the record interval
    force_min REAL,                 -- its extremes over that interval (NULL in rows from schema version 1)
    force_max REAL,
    PRIMARY KEY (point_key, sample)
) WITHOUT ROWID;
"""


@contextlib.contextmanager
def transaction(connection: sqlite3.Connection) -> Iterator[None]:
    """BEGIN IMMEDIATE ... COMMIT on an autocommit connection, rolled back on any error."""
    connection.execute("BEGIN IMMEDIATE")
    try:
        yield
    except BaseException:
        connection.execute("ROLLBACK")
        raise
    connection.execute("COMMIT")


def _v1_to_v2(connection: sqlite3.Connection) -> None:
    connection.execute(CURVES_TABLE)
    for key, eps, force in connection.execute("SELECT key, curve_eps, curve_force FROM points").fetchall():
        eps, force = json.loads(eps), json.loads(force)
        connection.executemany("INSERT INTO curves VALUES (?, ?, ?, ?, NULL, NULL)",
                               [(key, k, e, f) for k, (e, f) in enumerate(zip(eps, force))])
    connection.execute("ALTER TABLE points DROP COLUMN curve_eps")
    connection.execute("ALTER TABLE points DROP COLUMN curve_force")


#: From version (key) to the next one.
MIGRATIONS: dict[int, Callable[[sqlite3.Connection], None]] = {1: _v1_to_v2}


#: ``ALTER TABLE ... DROP COLUMN`` came with SQLite 3.35.0 (2021): the migration from version 1 needs it.
DROP_COLUMN_SQLITE = (3, 35, 0)


def migrate(connection: sqlite3.Connection, version: int) -> None:
    """Bring the database from ``version`` up to the newest, one step per transaction.  An SQLite too old to
    migrate (``DROP_COLUMN_SQLITE``) is refused before anything is touched."""
    if version in MIGRATIONS and sqlite3.sqlite_version_info < DROP_COLUMN_SQLITE:
        needed = ".".join(map(str, DROP_COLUMN_SQLITE))
        raise InputError("db", f"schema version {version}", f"a database this Python's SQLite "
                         f"{sqlite3.sqlite_version} can migrate: it needs SQLite >= {needed}; open it once with a "
                         f"newer Python (its sqlite3 module) to bring it up to date")
    while version in MIGRATIONS:
        with transaction(connection):
            MIGRATIONS[version](connection)
            version += 1
            connection.execute(f"PRAGMA user_version = {version}")
