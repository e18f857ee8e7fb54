"""Checks of a sweep database before it is believed: its structure, and every row's content.

A database is a file a user can damage: with sqlite3 by hand, a disk fault, a copy cut
short.  Each check returns what is wrong in words (or None); ``sweepdb`` turns that into
one line, "damaged database: ...", with how many points are still readable.
"""

from __future__ import annotations

import json
import sqlite3

import numpy as np

from ..engines.recording import Curve
from ..scenario import Mode

#: The columns each table must have (schema version 2).
OPTION_SET_COLUMNS = ("id", "options", "created_at")
#: Sections of an option set's record that readers use (export adds its numerics and loading).
OPTION_SECTIONS = {"numerics": ("segments", "timestep"), "loading": ("speed", "eps_max")}
_MODES = {m.value for m in Mode}


def structure_problem(connection: sqlite3.Connection, tables: dict[str, tuple[str, ...]]) -> str | None:
    """SQLite's own quick check, then every expected table and column."""
    try:
        found = [row[0] for row in connection.execute("PRAGMA quick_check(3)")]
        if found != ["ok"]:
            return "; ".join(found)
        for table, columns in tables.items():
            present = {row[1] for row in connection.execute(f"PRAGMA table_info({table})")}
            if not present:
                return f"no table {table}"
            missing = [c for c in columns if c not in present]
            if missing:
                return f"table {table} lacks column {', '.join(missing)}"
    except sqlite3.DatabaseError as error:
        return str(error)
    return None


def _option_set_problem(options_text) -> str | None:
    try:
        options = json.loads(options_text)
    except (TypeError, ValueError):
        return "its options are not valid JSON"
    if not isinstance(options, dict):
        return "its options are not a JSON object"
    for section, names in OPTION_SECTIONS.items():
        if not isinstance(options.get(section), dict) or any(n not in options[section] for n in names):
            return f"its options lack {section} ({', '.join(names)})"
    return None


def _point_problem(row: sqlite3.Row, option_ids: set[str]) -> str | None:
    from ..analysis.result import RunResult

    for name in ("phi", "psi", "mu_i", "mu_e"):
        if not isinstance(row[name], float):
            return f"{name} is {type(row[name]).__name__}, not a number"
    if row["mode"] is not None and row["mode"] not in _MODES:
        return f"unknown mode {row['mode']!r}"
    if row["options_id"] not in option_ids:
        return f"its option set {row['options_id']!r} is missing"
    try:
        if not isinstance(json.loads(row["slip_events"]), list):
            return "slip_events is not a JSON list"
    except (TypeError, ValueError):
        return "slip_events is not valid JSON"
    try:
        RunResult.from_dict(json.loads(row["summary"]), Curve(np.zeros(0), np.zeros(0)))
    except (TypeError, ValueError, KeyError, AttributeError) as error:
        return f"its summary cannot be read ({type(error).__name__}: {error})"
    return None


def row_problems(connection: sqlite3.Connection) -> tuple[int, list[str]]:
    """(points, problems): one problem per unreadable point or option set, naming it."""
    problems, option_ids = [], set()
    try:
        for row in connection.execute("SELECT id, options FROM option_sets"):
            problem = _option_set_problem(row["options"])
            if problem:
                problems.append(f"option set {row['id']}: {problem}")
            else:
                option_ids.add(row["id"])
        count = 0
        for row in connection.execute("SELECT key, options_id, phi, psi, mu_i, mu_e, mode, slip_events, summary "
                                      "FROM points"):
            count += 1
            problem = _point_problem(row, option_ids)
            if problem:
                problems.append(f"point {str(row['key'])[:8]}: {problem}")
    except sqlite3.DatabaseError as error:
        return 0, [str(error)]
    return count, problems
