"""Nothing finished is lost, a failure is data, and two sweeps never corrupt a database.

Sweeps here run in subprocesses, as a user runs them, and are killed or interrupted as a user
(or an out-of-memory killer) would: SIGKILL to the whole process group, SIGINT as Ctrl-C sends it.
"""

import json
import os
import random
import signal
import sqlite3
import subprocess
import sys
import time

import numpy as np
import pytest

import mjsnap.theory.elastica as elastica
from mjsnap.batch.grid import SweepGrid
from mjsnap.batch.sweep import execute_sweep
from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.engines.recording import RunStatus
from mjsnap.params import RunParams
from mjsnap.pipeline import run as simulate
from mjsnap.scenario import DisplacementRamp, Opening

#: Sixteen short points (to ε = 0.1, ~0.35 s each, ~3 s on 2 workers): long enough to be stopped mid-sweep
#: even on a loaded machine.
SWEEP = ["sweep", "--phi", "0.6:0.9:8", "--psi", "0.15,0.3", "--eps-max", "0.1", "--quiet"]
POINTS = 16
MACHINE_COLUMNS = ("wall_s", "finished_at")


def start(db, *extra, jobs=2):
    return subprocess.Popen([sys.executable, "-m", "mjsnap.cli", *SWEEP, "--db", str(db), "--jobs", str(jobs), *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)


def stored(db) -> dict:
    connection = sqlite3.connect(db)
    connection.row_factory = sqlite3.Row
    assert connection.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    rows = {r["key"]: {k: r[k] for k in r.keys() if k not in MACHINE_COLUMNS}
            for r in connection.execute("SELECT * FROM points")}
    connection.close()
    return rows


def count(db) -> int:
    try:
        with sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=5) as connection:
            return connection.execute("SELECT count(*) FROM points").fetchone()[0]
    except sqlite3.Error:
        return 0   # not created yet


def wait_for_points(db, at_least: int, process, timeout: float = 120.0) -> None:
    deadline = time.monotonic() + timeout
    while count(db) < at_least:
        assert process.poll() is None, process.stderr.read()
        assert time.monotonic() < deadline
        time.sleep(0.05)


def holders(path) -> list[int]:
    """Processes with ``path`` open (from /proc): none once a sweep has really ended."""
    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            links = [os.readlink(f"/proc/{pid}/fd/{fd}") for fd in os.listdir(f"/proc/{pid}/fd")]
        except OSError:
            continue
        if any(link.startswith(str(path)) for link in links):
            found.append(int(pid))
    return found


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The uninterrupted sweep."""
    db = tmp_path_factory.mktemp("reference") / "reference.db"
    done = subprocess.run([sys.executable, "-m", "mjsnap.cli", *SWEEP, "--db", str(db), "--jobs", "2"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    rows = stored(db)
    assert len(rows) == POINTS
    return rows


def test_a_sweep_killed_three_times_loses_nothing_and_repeats_nothing(reference, tmp_path):
    db = tmp_path / "killed.db"
    chance = random.Random(20261214)
    kills, committed = 0, []
    for _ in range(3):
        before = count(db)
        process = start(db)
        wait_for_points(db, before + 1, process)   # the sweep is under way ...
        time.sleep(chance.uniform(0.0, 0.5))       # ... then a random moment, points ~0.35 s each, two in flight
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
            kills += 1
        process.wait(timeout=60)
        rows = stored(db)                       # integrity_check passes after every kill
        assert len(rows) >= before
        committed.append(len(rows))
        for key, row in rows.items():           # what was committed is already the final answer
            assert row == reference[key]
    assert kills == 3
    print(f"points committed after each kill: {committed}")
    assert all(0 < c < POINTS for c in committed)    # every kill landed mid-sweep, with work in flight
    done = subprocess.run([sys.executable, "-m", "mjsnap.cli", *SWEEP, "--db", str(db), "--jobs", "2", "--json"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert stored(db) == reference              # every point exactly once (the key is the primary key)


def test_ctrl_c_stops_gracefully_commits_and_says_how_to_resume(tmp_path):
    # Full-length runs (~1 s a point, 16 points, ~8 s on 2 workers): the sweep is surely still going
    # when the signal lands, however loaded the machine.
    long_sweep = [a if a != "0.1" else "0.3" for a in SWEEP]
    db = tmp_path / "interrupted.db"
    # A shell starts background jobs with SIGINT ignored, and children inherit that (this suite may run so,
    # e.g. under `nohup ... &`); the sweep then rightly ignores Ctrl-C.  Restore the default, as a terminal has it.
    process = subprocess.Popen([sys.executable, "-m", "mjsnap.cli", *long_sweep, "--db", str(db), "--jobs", "2"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    wait_for_points(db, 1, process)
    at_signal = count(db)
    os.killpg(process.pid, signal.SIGINT)       # what Ctrl-C in a terminal does
    _, stderr = process.communicate(timeout=120)
    assert at_signal < POINTS
    assert process.returncode == 130, (at_signal, stderr)
    message = stderr.strip().splitlines()[-1]
    assert "interrupted" in message and "run the same command again to resume" in message
    rows = stored(db)
    assert f"{len(rows)} of {POINTS} points" in message
    assert at_signal <= len(rows) < POINTS      # the running points finished and were committed; no more
    assert holders(db) == []                    # the workers ended too
    done = subprocess.run([sys.executable, "-m", "mjsnap.cli", *long_sweep, "--db", str(db), "--jobs", "2", "--json"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0 and len(stored(db)) == POINTS
    resumed = json.loads(done.stdout)
    assert resumed["already_done"] == len(rows) and resumed["ran"] == POINTS - len(rows)


def test_a_second_sweep_on_the_same_database_is_refused_and_the_first_finishes(reference, tmp_path):
    db = tmp_path / "shared.db"
    first = start(db, jobs=1)
    wait_for_points(db, 1, first)
    second = subprocess.run([sys.executable, "-m", "mjsnap.cli", *SWEEP, "--db", str(db), "--jobs", "1"],
                            capture_output=True, text=True, timeout=120)
    assert second.returncode == 2
    assert second.stderr.count("\n") == 1 and "another mjsnap sweep" in second.stderr and str(db) in second.stderr
    first.communicate(timeout=300)
    assert first.returncode == 0
    assert stored(db) == reference


def test_readers_work_while_a_sweep_writes(tmp_path):
    db = tmp_path / "busy.db"
    process = start(db, jobs=1)
    wait_for_points(db, 1, process)
    done = subprocess.run([sys.executable, "-m", "mjsnap.cli", "export", str(db), "--csv", str(tmp_path / "p.csv")],
                          capture_output=True, text=True, timeout=120)
    still_writing = process.poll() is None
    assert done.returncode == 0, done.stderr
    exported = (tmp_path / "p.csv").read_text().splitlines()[1:]
    process.communicate(timeout=300)
    assert process.returncode == 0
    assert still_writing, "the sweep had finished before export read it: the test proved nothing"
    assert 1 <= len(exported) < POINTS   # export read a database in the middle of being written


# ----------------------------------------------------------------------------- physical failure is data

def test_penetration_beyond_the_bound_is_divergence():
    """The indenter jumping at 5 R per time unit from rest drives the tips through the contact."""
    run = simulate(RunParams.of(Opening.from_over_pi(0.75, 0.15), loading=DisplacementRamp(speed=5.0, ramp_time=0.0)))
    assert run.status is RunStatus.DIVERGED and "penetrates" in run.message
    assert run.classification.mode is None


def test_a_sweep_records_a_diverged_point_and_goes_on(tmp_path):
    """No armature and no strip damping at the largest allowed time step diverges (tests/test_simulate.py); the sweep
    keeps going."""
    diverging = Numerics(segments=60, timestep=5e-3, armature=0.0, bending_damping=0.0)
    bad = RunParams.of(Opening.from_over_pi(0.75, 0.15), numerics=diverging,
                       loading=DisplacementRamp(eps_max=0.1))
    db = tmp_path / "diverged.db"
    sweep, outcome, modes = execute_sweep(SweepGrid((0.7, 0.75), (0.15,), (0.2,), (0.2,), bad), db, jobs=1)
    assert outcome.ran == 2 and not outcome.failures and modes == {"diverged": 2}
    rows = list(stored(db).values())
    assert all(r["status"] == "diverged" and r["mode"] is None and "diverged at eps" in r["message"] for r in rows)


def test_elastica_non_convergence_is_a_status_with_the_last_residual(monkeypatch):
    """Ask Newton for a residual below round-off: the path stops with a status, a message and the residual."""
    monkeypatch.setattr(elastica, "RESIDUAL_TOLERANCE", 1e-30)
    path = elastica.follow_path(Opening.from_over_pi(0.75, 0.15), 0.3)
    assert path.status is elastica.PathStatus.NOT_CONVERGED
    assert "last residual" in path.message and 0 < path.last_residual < 1e-6
    assert np.all(np.isfinite(path.force))     # the states it did reach are clean


def test_a_point_whose_elastica_fails_still_gets_its_simulation(monkeypatch, tmp_path):
    from mjsnap.analysis.theory import TheoryAtPoint

    monkeypatch.setattr(elastica, "RESIDUAL_TOLERANCE", 1e-30)
    run = simulate(RunParams.of(Opening.from_over_pi(0.75, 0.15), loading=DisplacementRamp(eps_max=0.02)))
    theory = TheoryAtPoint.of(run.params.opening, run.params.friction, run.params.loading.eps_max)
    assert theory.elastica_status == "not_converged" and theory.linear_mode == "pinning"
