"""Tables out of a sweep database, for CSV: one row per point (``export_table``), or per sample (``export_curves``).

Angles over π.  A database whose points have per-side friction gets its per-side columns and each
side's outcome (``analysis.sides``) too; one without keeps the columns it always had.
"""

from __future__ import annotations

import json
import sqlite3

from ..scenario.friction import SIDE_OVERRIDES
from .sweepdb import OptionSet, points

#: The per-side outcome columns, from a point's summary (``RunResult.to_dict()["sides"]``).
SIDE_OUTCOMES = ("tip_left", "tip_right", "corner_left", "corner_right", "rotation_deg", "rolling", "asymmetric")


#: The columns ``export_table`` writes, one row per point.
EXPORT_COLUMNS = (
    "phi", "psi", "mu_i", "mu_e", "mode", "status", "eps_first_slip", "first_slip_contact", "first_slip_direction",
    "reverse_corner_slip", "peak_force", "peak_force_N", "eps_reached", "tip_left", "tip_right",
    "linear_mode", "linear_slip", "eta_i", "eta_e", "force_slope", "elastica_slip", "elastica_eps_first_slip",
    "elastica_status", "message", "wall_s", "options_id", "key",
)
#: Run options added to each exported row, from its option set: (column, section of the options record).
EXPORT_OPTIONS = (("segments", "numerics"), ("timestep", "numerics"), ("speed", "loading"), ("eps_max", "loading"))


def export_table(connection: sqlite3.Connection, sets: list[OptionSet]) -> dict[str, list]:
    """One row per point of the option sets, as columns (angles over π), with each point's run options."""
    rows = [row for s in sets for row in points(connection, s.id)]
    columns = {name: [row[name] for row in rows] for name in EXPORT_COLUMNS}
    # 1 where the first slip began before slip detection did (eps_first_slip is then empty: ≤ 0.01)
    columns["first_slip_censored"] = [int(json.loads(row["summary"]).get("first_slip_censored", False)) for row in rows]
    for name, section in EXPORT_OPTIONS:
        by_set = {s.id: s.options[section][name] for s in sets}
        columns[name] = [by_set[row["options_id"]] for row in rows]
    engine_of = {s.id: s.options.get("engine", "mujoco") for s in sets}   # a mujoco option set predates the key
    columns["engine"] = [engine_of[row["options_id"]] for row in rows]
    summaries = [json.loads(row["summary"]) for row in rows]
    if any("sides" in record for record in summaries):
        columns |= _side_columns(summaries)
    if any("insertion" in record for record in summaries):   # a sweep until the snap
        from ..analysis.insertion import INSERTION_COLUMNS, insertion_columns

        flat = [insertion_columns(record) for record in summaries]
        # each point pushed to its own plate depth: the option set leaves eps_max empty, the point has it
        columns["eps_max"] = [record["params"]["loading"]["eps_max"] for record in summaries]
        columns |= {name: [int(v) if isinstance(v, bool) else v for v in (f[name] for f in flat)]
                    for name in INSERTION_COLUMNS}
    return columns


def _side_columns(summaries: list[dict]) -> dict[str, list]:
    """Each side's μ (the shared one where no override was given), the offset and each side's outcome."""
    columns: dict[str, list] = {}
    for name in SIDE_OVERRIDES:
        shared = "mu_i" if name.startswith("mu_i") else "mu_e"
        columns[name] = [r["params"]["friction"].get(name, r["params"]["friction"][shared]) for r in summaries]
    columns["offset"] = [sum(o.get("offset", 0.0) for o in r["params"]["obstacles"]) for r in summaries]
    from ..analysis.sides import slip_outcomes

    # a symmetric point's summary has no "sides": its outcomes from its slip events (no shapes, so no rotation)
    sides = [r.get("sides") or slip_outcomes((e["contact"], e["direction"]) for e in r["slip_events"])
             for r in summaries]
    for name in SIDE_OUTCOMES:
        values = [record.get(name) for record in sides]
        columns[f"outcome_{name}"] = [int(v) if isinstance(v, bool) else v for v in values]
    return columns


#: The columns ``export_curves`` writes, one row per (point, sample).
EXPORT_CURVE_COLUMNS = ("key", "phi", "psi", "mu_i", "mu_e", "sample", "eps", "force", "force_min", "force_max")


def export_curves(connection: sqlite3.Connection, sets: list[OptionSet]) -> dict[str, list]:
    """Every force curve in long format, straight from the ``curves`` table: one row per (point, sample)."""
    long: dict[str, list] = {name: [] for name in EXPORT_CURVE_COLUMNS}
    for s in sets:
        rows = connection.execute(
            "SELECT p.key, p.phi, p.psi, p.mu_i, p.mu_e, c.sample, c.eps, c.force, c.force_min, c.force_max "
            "FROM points p JOIN curves c ON c.point_key = p.key WHERE p.options_id = ? "
            "ORDER BY p.mu_i, p.mu_e, p.psi, p.phi, c.sample", (s.id,))
        for row in rows:
            for name, value in zip(EXPORT_CURVE_COLUMNS, row):
                long[name].append(value)
    return long
