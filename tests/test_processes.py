"""Processes and resources on a bad day (issue 15): dying workers, a killed coordinator,
Ctrl-C on Dask, a full disk, and a finished sweep in a place it cannot write.

References: the process table (/proc) for what is still alive, and the database read back
with plain sqlite3 (integrity_check, row counts) for what was saved."""

import contextlib
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

from mjsnap.batch.executors import LocalPool


def _default_sigint() -> None:
    """Ctrl-C's default action in the child, as a terminal gives it: a process started with SIGINT ignored (a
    background job, a pytest-xdist worker) passes that on, and the sweep would then rightly ignore Ctrl-C."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)

SWEEP = [sys.executable, "-m", "mjsnap.cli", "sweep", "--phi", "0.55:0.9:6", "--psi", "0.15,0.3", "--eps-max", "0.05"]


def dies_on_bad(task: str) -> str:
    """A point that kills its own worker process (as a crash in C or the OOM killer would)."""
    if task == "bad":
        os._exit(3)
    time.sleep(0.2)
    return task


def test_a_point_that_kills_its_worker_is_lost_and_the_others_complete():
    pool = LocalPool(2)
    try:
        results = list(pool.results(dies_on_bad, ("a", "bad", "b", "c", "d"), lost=lambda task, why: (task, why)))
    finally:
        pool.close()
    done = sorted(r for r in results if isinstance(r, str))
    lost = [r for r in results if isinstance(r, tuple)]
    assert done == ["a", "b", "c", "d"]
    # how it died, from the exit code of the process it ran alone in (os._exit(3))
    assert lost == [("bad", "the worker process exited with status 3 while running this point (twice)")]


def test_a_point_handed_to_a_pool_just_broken_is_run_and_not_lost():
    """A worker that dies while the sweep hands over the next point breaks the pool under ``submit``: that point
    was taken from the queue and dropped (CI met it once: 11 of 12 points after a killed worker).  Here the second
    hand-over raises as a broken pool does; every point still comes back."""
    from concurrent.futures.process import BrokenProcessPool

    pool = LocalPool(2)
    submit, calls = pool.pool.submit, []

    def breaks_on_the_second(*args, **kwargs):
        calls.append(args)
        if len(calls) == 2:
            raise BrokenProcessPool("a worker died")
        return submit(*args, **kwargs)

    pool.pool.submit = breaks_on_the_second
    try:
        results = list(pool.results(dies_on_bad, ("a", "b", "c", "d"), lost=lambda task, why: (task, why)))
    finally:
        pool.close()
    assert sorted(results) == ["a", "b", "c", "d"]


def test_a_point_whose_dask_workers_die_is_lost_and_the_others_complete():
    pytest.importorskip("distributed")
    import dask

    from mjsnap.batch.executors import DaskCluster

    # one task at a time on the one worker, and no retries: the task that kills it is the one lost
    with dask.config.set({"distributed.scheduler.allowed-failures": 0, "distributed.scheduler.worker-saturation": 1.0}):
        cluster = DaskCluster(None, 1)
        try:
            results = list(cluster.results(dies_on_bad, ("a", "bad", "b"), lost=lambda task, why: (task, why)))
        finally:
            cluster.close()
    assert sorted(r for r in results if isinstance(r, str)) == ["a", "b"]
    assert [r[0] for r in results if isinstance(r, tuple)] == ["bad"]


def _children(pid: int) -> set[int]:
    found = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            with contextlib.suppress(OSError):
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
                if int(fields[1]) == pid:
                    found.add(int(entry.name))
    return found


def _command_lines(pid: int) -> dict[int, str]:
    lines = {}
    for child in _children(pid):
        with contextlib.suppress(OSError):
            lines[child] = (Path("/proc") / str(child) / "cmdline").read_bytes().replace(b"\0", b" ").decode()
    return lines


def _pool_workers(pid: int) -> set[int]:
    """The sweep's spawned pool workers: not its resource tracker, nor any other child it may have."""
    return {child for child, line in _command_lines(pid).items() if "spawn_main" in line}


def _alive(pid: int) -> bool:
    with contextlib.suppress(OSError):
        return (Path("/proc") / str(pid) / "stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    return False


def _wait_for(condition, timeout: float) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.1)
    return condition()


def _points(db: Path) -> int:
    """The points finished so far; 0 while the sweep has made the file but not yet its tables (a race a clean
    clone's CI run met once: the file exists a moment before its schema)."""
    with contextlib.closing(sqlite3.connect(db)) as connection:
        try:
            return connection.execute("SELECT count(*) FROM points").fetchone()[0]
        except sqlite3.OperationalError as error:
            if "no such table" in str(error):
                return 0
            raise


@pytest.mark.skipif(not Path("/proc").is_dir(), reason="reads the process table in /proc")
def test_workers_end_when_the_coordinator_is_killed(tmp_path):
    sweep = subprocess.Popen([*SWEEP, "--db", str(tmp_path / "o.db"), "--jobs", "2", "--quiet"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    assert _wait_for(lambda: len(_children(sweep.pid)) >= 3, 60)      # two workers and the resource tracker
    children = _children(sweep.pid)
    sweep.send_signal(signal.SIGKILL)
    sweep.wait()
    assert _wait_for(lambda: not any(_alive(c) for c in children), 10), "workers outlived the coordinator"


@pytest.mark.skipif(not Path("/proc").is_dir(), reason="reads the process table in /proc")
def test_a_killed_pool_worker_loses_no_point(tmp_path):
    db = tmp_path / "k.db"
    sweep = subprocess.Popen([*SWEEP, "--db", str(db), "--jobs", "2"], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    assert _wait_for(lambda: len(_pool_workers(sweep.pid)) >= 2, 60)
    time.sleep(1.0)
    before = _command_lines(sweep.pid)
    victim = max(_pool_workers(sweep.pid))     # a pool worker (by its command line, not by its pid's rank)
    os.kill(victim, signal.SIGKILL)
    out, err = sweep.communicate(timeout=300)
    assert sweep.returncode == 0 and "Traceback" not in err, f"killed {victim} of {before}:\n{err}"
    assert _points(db) == 12


def test_ctrl_c_on_a_dask_sweep_lets_the_running_points_finish(tmp_path):
    pytest.importorskip("distributed")
    db = tmp_path / "d.db"
    sweep = subprocess.Popen([*SWEEP, "--db", str(db), "--jobs", "2", "--executor", "dask"], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, start_new_session=True, preexec_fn=_default_sigint)
    assert _wait_for(lambda: db.exists() and _points(db) >= 2, 120)
    os.killpg(sweep.pid, signal.SIGINT)       # Ctrl-C reaches the whole process group
    out, err = sweep.communicate(timeout=120)
    assert sweep.returncode == 130
    lines = err.strip().splitlines()
    assert len(lines) <= 3 and "Traceback" not in err and "run the same command again" in lines[-1], err
    saved = _points(db)
    assert f"{saved} of 12 points" in lines[-1]
    with contextlib.closing(sqlite3.connect(db)) as connection:
        assert connection.execute("PRAGMA integrity_check").fetchone()[0] == "ok"


def test_ctrl_c_on_a_local_sweep_finishes_only_the_points_running(tmp_path):
    """Issue 28: with two workers, Ctrl-C after the first point went on to run four more (the pool had queued
    them beyond cancelling).  Now at most the two points running then finish."""
    db = tmp_path / "c.db"
    sweep = subprocess.Popen([*SWEEP, "--db", str(db), "--jobs", "2"], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, start_new_session=True, preexec_fn=_default_sigint)
    assert _wait_for(lambda: db.exists() and _points(db) >= 1, 120)
    before = _points(db)
    os.killpg(sweep.pid, signal.SIGINT)
    sweep.communicate(timeout=120)
    assert sweep.returncode == 130
    assert _points(db) <= before + 2


def test_a_full_disk_during_a_sweep_keeps_what_was_saved_and_says_so(tmp_path):
    """A file size limit stands in for a full disk: SQLite reports both as 'database or disk is full'."""
    db = tmp_path / "f.db"

    def limit() -> None:
        import resource

        resource.setrlimit(resource.RLIMIT_FSIZE, (150_000, 150_000))

    done = subprocess.run([*SWEEP, "--db", str(db), "--jobs", "1"], capture_output=True, text=True, timeout=300,
                          preexec_fn=limit)
    assert done.returncode == 1
    last = done.stderr.strip().splitlines()[-1]
    saved = _points(db)
    assert 0 < saved < 12
    assert f"{saved} points saved in {db}" in last and "free space and run the same command again" in last, last
    assert "Traceback" not in done.stderr
    with contextlib.closing(sqlite3.connect(db)) as connection:
        assert connection.execute("PRAGMA integrity_check").fetchone()[0] == "ok"


def test_a_finished_sweep_is_not_even_opened_for_writing(tmp_path, capsys):
    """Nothing left to run needs no write access: the file and its folder are left exactly as they were."""
    from mjsnap.cli import main

    db = tmp_path / "done.db"
    argv = ["sweep", "--phi", "0.6,0.75", "--psi", "0.15", "--eps-max", "0.02", "--db", str(db), "--jobs", "1"]
    assert main(argv + ["--quiet"]) == 0
    before = {p.name: (p.stat().st_size, p.stat().st_mtime_ns) for p in tmp_path.iterdir()}
    assert main(argv) == 0
    assert "2 already in" in capsys.readouterr().out
    assert {p.name: (p.stat().st_size, p.stat().st_mtime_ns) for p in tmp_path.iterdir()} == before
