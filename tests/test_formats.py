"""Data a pandas user can load, and the command-line conventions of issue 14.

References: the files are read back by libraries other than the writer (the csv module,
pandas, plain sqlite3), and the version-1 database is a file made by mjsnap 0.2.0.
"""

import contextlib
import csv
import json
import shutil
import sqlite3
from pathlib import Path

import pytest

from mjsnap.cli import main
from mjsnap.io.columns import sidecar_path

V1_DATABASE = Path(__file__).parent / "data" / "sweep_v1.db"


def _rows(db: Path, sql: str) -> list[tuple]:
    with contextlib.closing(sqlite3.connect(db)) as connection:
        return connection.execute(sql).fetchall()


def test_a_version_1_database_is_migrated_losing_nothing(tmp_path, capsys):
    db = tmp_path / "old.db"
    shutil.copy(V1_DATABASE, db)
    assert _rows(db, "PRAGMA user_version") == [(1,)]
    with contextlib.closing(sqlite3.connect(db)) as connection:
        connection.row_factory = sqlite3.Row
        before = {r["key"]: dict(r) for r in connection.execute("SELECT * FROM points")}
    assert main(["export", str(db), "--csv", str(tmp_path / "t.csv"), "--curves", str(tmp_path / "c.csv"),
                 "--quiet"]) == 0
    assert _rows(db, "PRAGMA user_version") == [(2,)]
    assert _rows(db, "PRAGMA integrity_check") == [("ok",)]
    with contextlib.closing(sqlite3.connect(db)) as connection:
        connection.row_factory = sqlite3.Row
        after = {r["key"]: dict(r) for r in connection.execute("SELECT * FROM points")}
        for key, old in before.items():
            curve = connection.execute("SELECT eps, force FROM curves WHERE point_key = ? ORDER BY sample",
                                       (key,)).fetchall()
            # every sample, bit for bit, and every other column unchanged
            assert [c[0] for c in curve] == json.loads(old.pop("curve_eps"))
            assert [c[1] for c in curve] == json.loads(old.pop("curve_force"))
            assert after[key] == old
    with open(tmp_path / "c.csv", newline="") as handle:
        exported = list(csv.DictReader(handle))
    assert len(exported) == sum(len(json.loads(r["curve_eps"])) for r in _v1_points())


def _v1_points() -> list[dict]:
    with contextlib.closing(sqlite3.connect(V1_DATABASE)) as connection:
        connection.row_factory = sqlite3.Row
        return [dict(r) for r in connection.execute("SELECT * FROM points")]


def test_an_old_database_that_cannot_be_written_is_refused_with_a_hint(tmp_path):
    """Read-only (as root, chmod does not stop writes, so the connection itself is read-only)."""
    from mjsnap.errors import InputError
    from mjsnap.io.sweepdb import _check

    db = tmp_path / "old.db"
    shutil.copy(V1_DATABASE, db)
    with contextlib.closing(sqlite3.connect(f"file:{db}?mode=ro", uri=True)) as connection:
        with pytest.raises(InputError) as refused:
            _check(connection, db)
    assert "version 1" in str(refused.value) and "writable" in str(refused.value)
    assert _rows(db, "PRAGMA user_version") == [(1,)]     # untouched


def test_pandas_reads_the_curves_table_and_every_csv_has_its_column_dictionary(tmp_path, capsys):
    pandas = pytest.importorskip("pandas")
    db = tmp_path / "new.db"
    shutil.copy(V1_DATABASE, db)
    assert main(["export", str(db), "--csv", str(tmp_path / "points.csv"), "--curves", str(tmp_path / "curves.csv"),
                 "--json"]) == 0
    written = json.loads(capsys.readouterr().out)["written"]
    assert sorted(Path(p).name for p in written) == ["curves.columns.json", "curves.csv", "points.columns.json",
                                                     "points.csv"]
    with contextlib.closing(sqlite3.connect(db)) as connection:
        curves = pandas.read_sql("SELECT * FROM curves", connection)
    table = pandas.read_csv(tmp_path / "curves.csv")
    assert len(curves) == len(table) and set(curves["point_key"]) == set(table["key"])
    assert (curves.groupby("point_key")["eps"].is_monotonic_increasing).all()
    for name in ("points.csv", "curves.csv"):
        _assert_described(tmp_path / name)


def _assert_described(csv_path: Path) -> None:
    with open(csv_path, newline="") as handle:
        header = next(csv.reader(handle))
    described = json.loads(sidecar_path(csv_path).read_text())
    assert [c["name"] for c in described["columns"]] == header
    assert all(c["meaning"] for c in described["columns"])
    units = {c["name"]: c["unit"] for c in described["columns"]}
    assert "over π" in described["conventions"]
    for name, unit in (("eps", "1"), ("force", "B/R²"), ("force_N", "N"), ("phi", "π rad")):
        if name in units:
            assert units[name] == unit


def test_a_run_folder_and_inspect_describe_their_columns(tmp_path, capsys):
    folder = tmp_path / "run"
    assert main(["run", "--phi", "0.75", "--psi", "0.15", "--eps-max", "0.02", "--mu-i", "0", "--mu-e", "0",
                 "--out", str(folder)]) == 0
    captured = capsys.readouterr()
    # μ = 0: the ratio columns are empty (no cone), never inf, and nothing warned
    assert "warning" not in captured.err.lower()
    with open(folder / "curve.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert not [k for r in rows for k, v in r.items() if "inf" in v.lower() or "nan" in v.lower()]
    assert all(r["ratio_tip_left"] == "" for r in rows)
    _assert_described(folder / "curve.csv")
    assert main(["inspect", str(folder / "run.mcap"), "--csv", str(tmp_path / "from_mcap.csv"), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["written"][-1].endswith("from_mcap.columns.json")
    _assert_described(tmp_path / "from_mcap.csv")


# ----------------------------------------------------------------------------- command-line conventions

#: One cheap invocation of every command (a {tmp} is replaced by a fresh folder).
INVOCATIONS = {
    "theory": ["--phi", "0.75", "--psi", "0.15"],
    "elastica": ["--phi", "0.75", "--psi", "0.15", "--points", "5", "--eps-max", "0.05"],
    "quasistatic": ["--phi", "0.75", "--psi", "0.15", "--points", "5", "--eps-max", "0.05"],
    "canonical": [],
    "figures": ["--out", "{tmp}/f", "--no-elastica"],
    "model": ["--phi", "0.75", "--psi", "0.15", "-o", "{tmp}/m.xml"],
    "run": ["--phi", "0.75", "--psi", "0.15", "--eps-max", "0.02", "--no-mcap", "--out", "{tmp}/r"],
    "layout": ["-o", "{tmp}/layout.json"],
    "inspect": ["{mcap}"],
    "sweep": ["--phi", "0.75", "--psi", "0.15", "--eps-max", "0.02", "--jobs", "1", "--db", "{tmp}/s.db"],
    "export": ["{db}", "--csv", "{tmp}/t.csv"],
    "compare": ["{db}"],
}


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    root = tmp_path_factory.mktemp("made")
    assert main(["run", "--phi", "0.75", "--psi", "0.15", "--eps-max", "0.02", "--out", str(root / "r"),
                 "--quiet"]) == 0
    db = root / "s.db"
    shutil.copy(V1_DATABASE, db)
    return {"mcap": str(root / "r" / "run.mcap"), "db": str(db)}


def _argv(command: str, tmp_path: Path, made: dict) -> list[str]:
    return [command] + [a.format(tmp=tmp_path, **made) for a in INVOCATIONS[command]]


@pytest.mark.parametrize("command", sorted(INVOCATIONS))
def test_every_command_prints_one_json_object_and_nothing_under_quiet(command, tmp_path, made, capsys):
    assert main(_argv(command, tmp_path / "a", made) + ["--json"]) == 0
    out = capsys.readouterr().out
    assert len(out.splitlines()) == 1 and isinstance(json.loads(out), dict)
    assert main(_argv(command, tmp_path / "b", made) + ["--quiet"]) == 0
    assert capsys.readouterr() == ("", "")


def test_a_progress_bar_shows_only_on_a_terminal_or_when_asked(tmp_path, made, capsys):
    argv = _argv("run", tmp_path, made)
    assert main(argv) == 0
    assert "ε" not in capsys.readouterr().err       # pytest's stderr is not a terminal
    assert main(argv + ["--progress"]) == 0
    assert "mjsnap run" in capsys.readouterr().err


def test_an_sqlite_too_old_to_drop_columns_refuses_to_migrate_and_touches_nothing(tmp_path, monkeypatch, capsys):
    """The migration from version 1 drops two columns (SQLite >= 3.35): an older SQLite gets one clear line."""
    db = tmp_path / "old.db"
    shutil.copy(V1_DATABASE, db)
    monkeypatch.setattr(sqlite3, "sqlite_version_info", (3, 34, 1))
    monkeypatch.setattr(sqlite3, "sqlite_version", "3.34.1")
    assert main(["export", str(db), "--csv", str(tmp_path / "t.csv"), "--quiet"]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "db = schema version 1" in error and "SQLite >= 3.35.0" in error
    assert _rows(db, "PRAGMA user_version") == [(1,)]       # untouched
