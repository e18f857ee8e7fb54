"""Sweeps: the same answers as single runs, resumable, the same on Dask, and compare's counts by hand."""

import contextlib
import csv
import json
import sqlite3
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest

from mjsnap.analysis.compare import compare
from mjsnap.batch.grid import SweepGrid, parse_axis
from mjsnap.batch.sweep import InProcess, execute_sweep, plan, run_sweep
from mjsnap.errors import InputError
from mjsnap.io.sweepdb import SweepWriter, choose_option_set, open_existing, results
from mjsnap.params import RunParams
from mjsnap.pipeline import run as simulate
from mjsnap.scenario import DisplacementRamp, Opening

#: Short runs (to ε = 0.1) at the canonical points: the first slips all come before ε = 0.03.
SHORT = RunParams.of(Opening.from_over_pi(0.75, 0.15), loading=DisplacementRamp(eps_max=0.1))
#: Columns that may differ between two runs of the same point: when and how long.
MACHINE_COLUMNS = ("wall_s", "finished_at")


def canonical_grid(template=SHORT) -> SweepGrid:
    # (Φ̃, Ψ̃) in {0.6, 0.75} x {0.15}, plus (0.9, 0.35) through a second Ψ̃ (Φ̃ 0.6/0.75 at 0.35 are valid too).
    return SweepGrid((0.6, 0.75), (0.15,), (0.2,), (0.2,), template)


def _stored_force(db, key: str) -> list[float]:
    """A point's force curve, read from the long-format curves table with plain sqlite3."""
    with contextlib.closing(sqlite3.connect(db)) as connection:
        return [f for (f,) in connection.execute("SELECT force FROM curves WHERE point_key = ? ORDER BY sample", (key,))]


def table(db) -> dict[str, dict]:
    connection = sqlite3.connect(db)
    connection.row_factory = sqlite3.Row
    rows = {r["key"]: {k: r[k] for k in r.keys() if k not in MACHINE_COLUMNS} for r in connection.execute("SELECT * FROM points")}
    connection.close()
    return rows


@pytest.fixture(scope="module")
def local_db(tmp_path_factory):
    db = tmp_path_factory.mktemp("sweep") / "local.db"
    sweep, outcome, _ = execute_sweep(canonical_grid(), db, jobs=2)
    assert outcome.ran == 2 and not outcome.failures and not outcome.interrupted
    return db


def test_grid_spec_is_inclusive_and_lists_work():
    assert parse_axis("0.55:0.9:8", "phi") == pytest.approx(np.linspace(0.55, 0.9, 8))
    assert parse_axis("0.55:0.9:8", "phi")[1] == 0.6
    assert parse_axis("0.1, 0.2,0.2", "psi") == (0.1, 0.2)
    assert parse_axis("0.3:0.3:1", "psi") == (0.3,)
    for bad in ("0.5:0.4:x", "0.5:0.4:3", "0.1:0.2:0", "a,b", "", "0.1:0.2", "nan", "0.1,inf"):
        with pytest.raises(InputError) as caught:
            parse_axis(bad, "phi")
        assert caught.value.parameter == "phi"


def test_grid_skips_points_that_are_not_runs():
    grid = SweepGrid((0.2, 0.6), (0.15, 0.3), (0.2,), (0.2,), SHORT)
    runs, skipped = grid.points()
    assert {(r.opening.phi_over_pi, r.opening.psi_over_pi) for r in runs} == {(0.6, 0.15), (0.6, 0.3)}
    # Y/R = cos(0.15 pi) - cos(0.2 pi) = 0.0820 < eps_max = 0.1: the tips would reach the corners.
    assert skipped == ("phi = 0.2, psi = 0.15: eps_max = 0.1 reaches the tip height 0.082",
                       "phi = 0.2, psi = 0.3: needs psi < phi (the shell must span the mouth)")


def test_sweep_gives_the_single_runs_modes_bit_for_bit(local_db):
    rows = {(r["phi"], r["psi"]): r for r in table(local_db).values()}
    for phi in (0.6, 0.75):
        single = simulate(SHORT.with_changes(opening=Opening.from_over_pi(phi, 0.15)))
        row = rows[(phi, 0.15)]
        assert row["mode"] == single.classification.mode.value
        assert _stored_force(local_db, row["key"]) == single.curve.force.tolist()
    assert rows[(0.6, 0.15)]["mode"] == "unfolding" and rows[(0.75, 0.15)]["mode"] == "edge-outward"


class _StopAfter:
    """An executor that is interrupted (as by Ctrl-C) after ``count`` results."""

    def __init__(self, count: int) -> None:
        self.inner, self.count = InProcess(), count

    def results(self, run, tasks, lost=None):
        for k, result in enumerate(self.inner.results(run, tasks, lost)):
            yield result
            if k + 1 == self.count:
                raise KeyboardInterrupt

    def drain(self):
        return iter(())

    def close(self) -> None:
        pass


def test_an_interrupted_sweep_resumes_without_losing_or_repeating_a_point(tmp_path):
    grid = SweepGrid((0.6, 0.7, 0.8), (0.15,), (0.2,), (0.2,), SHORT.with_changes(loading=DisplacementRamp(eps_max=0.03)))
    runs, _ = grid.points()
    db = tmp_path / "resume.db"
    with SweepWriter(db) as writer:
        outcome = run_sweep(writer, plan(runs, writer.finished_keys()), _StopAfter(1))
    assert outcome.interrupted and outcome.ran == 1
    sweep, outcome, _ = execute_sweep(grid, db, jobs=1)
    assert (sweep.finished, outcome.ran) == (1, 2)
    sweep, outcome, _ = execute_sweep(grid, db, jobs=1)
    assert (sweep.finished, outcome.ran) == (3, 0)
    assert len(table(db)) == 3


class _InterruptedAfterCommit:
    """A writer around the real one whose first commit is followed at once by a Ctrl-C: the signal lands after the
    row is in the database, before the sweep has counted it (what CI met once, the message one point short)."""

    def __init__(self, writer: SweepWriter) -> None:
        self.writer, self.commits = writer, 0

    def __getattr__(self, name):
        return getattr(self.writer, name)

    def add_point(self, row: dict) -> None:
        self.writer.add_point(row)
        self.commits += 1
        if self.commits == 1:
            raise KeyboardInterrupt


def test_an_interrupt_just_after_a_commit_is_counted_as_the_database_holds_it(tmp_path):
    grid = SweepGrid((0.6, 0.7), (0.15,), (0.2,), (0.2,), SHORT.with_changes(loading=DisplacementRamp(eps_max=0.03)))
    runs, _ = grid.points()
    db = tmp_path / "race.db"
    with SweepWriter(db) as real:
        outcome = run_sweep(_InterruptedAfterCommit(real), plan(runs, real.finished_keys()), InProcess())
    assert outcome.interrupted and outcome.ran == len(table(db)) == 1


def test_dask_cluster_gives_the_same_table_as_the_process_pool(local_db, tmp_path):
    db = tmp_path / "dask.db"
    _, outcome, _ = execute_sweep(canonical_grid(), db, jobs=2, executor="dask")
    assert outcome.ran == 2 and not outcome.failures
    assert table(db) == table(local_db)


def test_jobs_one_and_two_give_identical_results(local_db, tmp_path):
    db = tmp_path / "serial.db"
    execute_sweep(canonical_grid(), db, jobs=1)
    assert table(db) == table(local_db)


def test_a_changed_run_option_makes_new_points_and_readers_refuse_to_mix_them(local_db, tmp_path):
    db = tmp_path / "mixed.db"
    grid = SweepGrid((0.75,), (0.15,), (5.0,), (5.0,), SHORT.with_changes(loading=DisplacementRamp(eps_max=0.03)))
    execute_sweep(grid, db, jobs=1)
    _, outcome, _ = execute_sweep(replace(grid, template=SHORT.with_changes(loading=DisplacementRamp(eps_max=0.04))), db, jobs=1)
    assert outcome.ran == 1 and len(table(db)) == 2
    connection = open_existing(db)
    with pytest.raises(InputError) as caught:
        choose_option_set(connection, db, None)
    assert caught.value.parameter == "options"


def test_high_friction_pins_and_the_elastica_agrees(tmp_path):
    # Nothing can slip with mu = 5: the run pins, and the elastica finds no onset (a None, not a crash).
    db = tmp_path / "pinned.db"
    execute_sweep(SweepGrid((0.75,), (0.15,), (5.0,), (5.0,), SHORT), db, jobs=1)
    (row,) = table(db).values()
    assert row["mode"] == "pinning" and row["elastica_slip"] is None and row["elastica_status"] == "complete"
    connection = open_existing(db)
    stored = results(connection, choose_option_set(connection, db, None).id)
    assert compare(stored).agreement["elastica"]["all"].fraction == 1.0


def _result(phi, psi, mode, elastica_slip=None, diverged=False):
    """A hand-made RunResult: only what compare reads is meaningful (the linear theory it recomputes)."""
    from mjsnap.analysis.classify import Classification
    from mjsnap.analysis.result import RunResult
    from mjsnap.analysis.theory import TheoryAtPoint
    from mjsnap.engines.recording import Curve, RunStatus
    from mjsnap.scenario import Mode

    params = SHORT.with_changes(opening=Opening.from_over_pi(phi, psi, warn=False))
    status = RunStatus.DIVERGED if diverged else RunStatus.COMPLETED
    classification = Classification(None if diverged else Mode(mode), (), (0.0, 0.0), "by hand")
    theory = TheoryAtPoint("-", None, 0.0, 0.0, 1.0, None, elastica_slip, "complete")
    return RunResult(params, status, "", classification, Curve(np.zeros(0), np.zeros(0)), theory, 1)


def test_compare_counts_hand_built_results():
    # The paper's rule at mu = 0.2 (tests/test_linear.py): (0.6, 0.15) unfolding, (0.75, 0.15) pinning with the
    # corner needing |eta_e| > mu_e outward, (0.9, 0.35) folding.  The simulated modes below are made up.
    results = [
        _result(0.6, 0.15, "unfolding", "tip-outward"),         # agrees with all three
        _result(0.75, 0.15, "edge-outward", "edge-outward"),    # rule: pinning; extended and elastica: edge-outward
        _result(0.75, 0.15001, "pinning", "edge-outward"),      # rule agrees, extended and elastica do not
        _result(0.9, 0.35, "folding", "edge-inward"),           # agrees with all three
        _result(0.9, 0.34999, "unfolding", "tip-inward"),       # disagrees with all three
        _result(0.6, 0.15001, "unfolding", diverged=True),      # diverged: counted, never compared
    ]
    result = compare(results)
    assert result.linear.columns == ("folding", "pinning", "unfolding")
    assert dict(zip(result.linear.rows, result.linear.counts)) == {
        "folding": (1, 0, 0), "pinning": (0, 1, 0), "unfolding": (1, 0, 1), "edge-outward": (0, 1, 0),
        "diverged": (0, 0, 1)}
    assert (result.agreement["linear"]["all"].agree, result.agreement["linear"]["all"].compared) == (3, 5)
    assert (result.agreement["linear_extended"]["all"].agree, result.agreement["linear_extended"]["all"].compared) == (3, 5)
    assert (result.agreement["elastica"]["all"].agree, result.agreement["elastica"]["all"].compared) == (3, 5)
    assert len(result.disagreements) == 3   # edge-outward vs pinning, unfolding vs folding, the diverged point
    # Distances to the linear boundaries at mu = 0.2 (closed-form eta, contoured): (0.6, 0.15) lies 0.016 from
    # eta_i = -mu_i and (0.9, 0.35) 0.003 from eta_e = +mu_e, so only the two (0.75, 0.15) points are "away".
    near = {(p.phi, round(p.psi, 3)): p.boundary_distance < 0.02 for p in result.points}
    assert near == {(0.6, 0.15): True, (0.75, 0.15): False, (0.9, 0.35): True}
    away = result.agreement["linear"]["away_from_boundaries"]
    assert (away.agree, away.compared) == (1, 2)


def _cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "mjsnap.cli", *args], capture_output=True, text=True, timeout=300, cwd=cwd)


def test_sweep_export_and_compare_from_the_command_line(tmp_path):
    db = tmp_path / "cli.db"
    done = _cli("sweep", "--phi", "0.6,0.75", "--psi", "0.15", "--eps-max", "0.05", "--db", str(db), "--jobs", "2",
                "--json", "--quiet", "--mcap", str(tmp_path / "mcap"))
    assert done.returncode == 0, done.stderr
    outcome = json.loads(done.stdout)
    assert (outcome["points"], outcome["ran"]) == (2, 2)
    assert len(list((tmp_path / "mcap").glob("*.mcap"))) == 2
    assert _cli("export", str(db), "--csv", str(tmp_path / "points.csv")).returncode == 0
    with open(tmp_path / "points.csv", newline="") as handle:
        exported = list(csv.DictReader(handle))
    stored = table(db)
    assert len(exported) == 2
    for line in exported:
        row = stored[line["key"]]
        for column in ("phi", "psi", "mu_i", "mu_e", "peak_force"):
            assert float(line[column]) == row[column]
        assert line["mode"] == row["mode"] and line["status"] == row["status"]
    done = _cli("compare", str(db), "--json", "--out", str(tmp_path / "cmp"))
    assert done.returncode == 0, done.stderr
    record = json.loads(done.stdout)
    assert record["point_count"] == 2 and len(record["points"]) == 2
    assert {(p["phi"], p["psi"]) for p in record["points"]} == {(0.6, 0.15), (0.75, 0.15)}
    assert not _keys_with_spaces(record)
    assert (tmp_path / "cmp" / "phase_sim_vs_theory.png").stat().st_size > 10_000
    # without --out, compare writes nothing: it only prints
    before = sorted(tmp_path.rglob("*"))
    done = _cli("compare", str(db), "--json", cwd=tmp_path)
    assert done.returncode == 0 and json.loads(done.stdout)["point_count"] == 2
    assert sorted(tmp_path.rglob("*")) == before


def _keys_with_spaces(value) -> list[str]:
    if isinstance(value, dict):
        return [k for k in value if " " in k] + [k for v in value.values() for k in _keys_with_spaces(v)]
    if isinstance(value, list):
        return [k for v in value for k in _keys_with_spaces(v)]
    return []


def test_the_time_estimate_counts_the_settling_and_the_pull_and_the_workers_start():
    """A run until the snap simulates its settling after the push, a pull-out its hook's travel too: the
    estimate grows with each, and a sweep of one short point still pays for a worker's start."""
    from mjsnap.batch.sweep import WORKER_START_SECONDS, PointTask, estimated_seconds

    def plan(until: str) -> tuple:
        params = RunParams.of(Opening.from_over_pi(0.6, 0.35), until=until, cavity_radius=1.0 if until != "eps_max"
                              else None)
        params = params.to_plate() if until != "eps_max" else params
        return (PointTask(params, "k", "o", None, 0.1),)

    plain, snap, extract = (estimated_seconds(plan(u), jobs=1) for u in ("eps_max", "snap", "extract"))
    assert WORKER_START_SECONDS < plain < snap < extract
