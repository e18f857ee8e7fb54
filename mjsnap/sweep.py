"""Batch sweeps: many runs over a grid, on local processes or a Dask cluster, into one database.

One point is one independent run (``run_point``): it builds its model, simulates,
classifies, evaluates the theory at its parameters and returns one database row.
Rows are committed by the coordinating process as they arrive (``run_sweep``), so
whatever executes the points, a finished point is never lost and never run twice.

Why one model per process rather than ``mujoco.rollout`` batches: the simulator's
control logic (friction switching, slip detection) runs every 10 steps, and batching
the steps in C gained nothing (benchmarks/bench_batch.py): the step itself dominates.
"""

from __future__ import annotations

import concurrent.futures as cf
import datetime as _dt
import json
import multiprocessing
import signal
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable, Iterator, Protocol

from .grid import options_id, options_record, point_key
from .params import RunParams
from .results import versions


@dataclass(frozen=True)
class PointTask:
    """One run of a sweep, as sent to a worker."""

    params: RunParams
    key: str
    options_id: str
    mcap_path: str | None = None
    frame_interval: float = 0.1


@dataclass(frozen=True)
class PointFailure:
    """A point whose run raised (a bug, not physics: physical failures are rows with a status)."""

    key: str
    label: str
    error: str


def label(params: RunParams) -> str:
    p = params
    return (f"phi = {p.opening.phi_over_pi:g}, psi = {p.opening.psi_over_pi:g}, "
            f"mu_i = {p.friction.mu_i:g}, mu_e = {p.friction.mu_e:g}")


def _now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def row_of(task: PointTask, record: dict, curve: tuple[list, list], wall_s: float) -> dict:
    """The database row of one finished run: its summary record (``results.summary``) and (ε, F) curve."""
    p, theory, first = task.params, record["theory"], record["first_slip"]
    return {
        "key": task.key, "options_id": task.options_id,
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
        "curve_eps": json.dumps(curve[0]), "curve_force": json.dumps(curve[1]),
        "summary": json.dumps(record, sort_keys=True),
        "wall_s": wall_s, "steps": record["steps"], "finished_at": _now(),
    }


def run_point(task: PointTask) -> dict | PointFailure:
    """Run one point and return its database row (or a PointFailure if the code raised)."""
    from .classify import classify
    from .results import TheoryAtPoint, summary
    from .simulate import simulate

    try:
        if task.mcap_path is None:
            run = simulate(task.params)
            result = classify(run)
            record = summary(run, result, TheoryAtPoint.of(run))
        else:
            from .mcaplog import McapRecorder

            with McapRecorder(task.params, Path(task.mcap_path), frame_interval=task.frame_interval) as recorder:
                run = simulate(task.params, on_frame=recorder.frame, frame_interval=task.frame_interval)
                result = classify(run)
                record = summary(run, result, TheoryAtPoint.of(run))
                recorder.finish(run, result, record)
        return row_of(task, record, (run.recording.eps.tolist(), run.recording.force.tolist()), run.wall_time)
    except Exception:  # noqa: BLE001 - reported with its traceback, and the sweep goes on
        return PointFailure(task.key, label(task.params), traceback.format_exc(limit=3).strip().splitlines()[-1])


# ----------------------------------------------------------------------------- planning

@dataclass(frozen=True)
class SweepPlan:
    tasks: tuple[PointTask, ...]        # still to run
    finished: int                        # grid points already in the database
    skipped: tuple[str, ...]             # grid combinations that are not runs, with why
    option_sets: dict                    # option set id -> its record

    @property
    def total(self) -> int:
        return len(self.tasks) + self.finished


def mcap_name(params: RunParams, key: str) -> str:
    p = params
    return (f"phi{p.opening.phi_over_pi:.4f}_psi{p.opening.psi_over_pi:.4f}_"
            f"mui{p.friction.mu_i:g}_mue{p.friction.mu_e:g}_{key[:8]}.mcap")


def plan(runs: Iterable[RunParams], finished_keys: set[str], *, skipped: tuple[str, ...] = (),
         mcap_folder: Path | None = None, frame_interval: float = 0.1) -> SweepPlan:
    """The tasks of a sweep: every run whose key is not in the database yet."""
    stamp = versions()
    tasks, finished, sets = [], 0, {}
    for params in runs:
        key = point_key(params, stamp)
        option = options_id(params, stamp)
        sets.setdefault(option, options_record(params, stamp))
        if key in finished_keys:
            finished += 1
            continue
        mcap = None if mcap_folder is None else str(mcap_folder / mcap_name(params, key))
        tasks.append(PointTask(params, key, option, mcap, frame_interval))
    return SweepPlan(tuple(tasks), finished, skipped, sets)


# ----------------------------------------------------------------------------- executors

class Executor(Protocol):
    """Runs tasks and yields their results as they finish; ``drain`` after a KeyboardInterrupt
    stops what has not started and yields what finishes of what had."""

    def results(self, tasks: tuple[PointTask, ...]) -> Iterator[dict | PointFailure]: ...
    def drain(self) -> Iterator[dict | PointFailure]: ...
    def close(self) -> None: ...


class InProcess:
    """``--jobs 1``: no worker processes at all."""

    def results(self, tasks):
        for task in tasks:
            yield run_point(task)

    def drain(self):
        return iter(())

    def close(self) -> None:
        pass


def _ignore_sigint() -> None:
    # Ctrl-C reaches the whole process group; the coordinator alone handles it, so
    # running points finish and are committed instead of dying mid-run.
    signal.signal(signal.SIGINT, signal.SIG_IGN)


class LocalPool:
    """A pool of ``jobs`` worker processes (started with spawn: no state inherited, on any OS)."""

    def __init__(self, jobs: int) -> None:
        self.pool = cf.ProcessPoolExecutor(max_workers=jobs, mp_context=multiprocessing.get_context("spawn"),
                                           initializer=_ignore_sigint)
        self.futures: list[cf.Future] = []
        self.yielded: set[cf.Future] = set()

    def results(self, tasks):
        self.futures = [self.pool.submit(run_point, task) for task in tasks]
        for future in cf.as_completed(self.futures):
            self.yielded.add(future)
            yield future.result()

    def drain(self):
        for future in self.futures:
            future.cancel()
        for future in self.futures:
            if future not in self.yielded and not future.cancelled():
                self.yielded.add(future)
                yield future.result()

    def close(self) -> None:
        self.pool.shutdown(wait=True, cancel_futures=True)


class DaskCluster:
    """A Dask distributed cluster: ``scheduler`` is its address, or None for a LocalCluster of ``jobs`` workers."""

    def __init__(self, scheduler: str | None, jobs: int) -> None:
        from dask.distributed import Client, LocalCluster

        self.cluster = None
        if scheduler is None:
            self.cluster = LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True, dashboard_address=None)
            scheduler = self.cluster.scheduler_address
        self.client = Client(scheduler, timeout="20s")
        self.futures = []
        self.yielded: set[str] = set()

    def results(self, tasks):
        from dask.distributed import as_completed

        # pure=False: a task's identity is its key in our database, not dask's hash of the arguments.
        self.futures = self.client.map(run_point, tasks, pure=False)
        for future in as_completed(self.futures):
            self.yielded.add(future.key)
            yield future.result()

    def drain(self):
        pending = [f for f in self.futures if f.key not in self.yielded]
        for future in pending:
            if not future.done():
                future.cancel()
        for future in pending:
            if future.status == "finished":
                yield future.result()

    def close(self) -> None:
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()


def make_executor(kind: str, *, jobs: int, scheduler: str | None = None) -> Executor:
    if kind == "dask":
        return DaskCluster(scheduler, jobs)
    return InProcess() if jobs == 1 else LocalPool(jobs)


# ----------------------------------------------------------------------------- the sweep

@dataclass(frozen=True)
class SweepOutcome:
    ran: int
    failures: tuple[PointFailure, ...]
    interrupted: bool


def run_sweep(writer, sweep: SweepPlan, executor: Executor,
              on_point: Callable[[dict | PointFailure], None] = lambda _: None) -> SweepOutcome:
    """Run the plan's tasks on ``executor``, committing each row to ``writer`` as it arrives.

    A KeyboardInterrupt stops the sweep: points not started are dropped, the ones
    running finish and are committed, and the outcome says it was interrupted.
    """
    for option, record in sweep.option_sets.items():
        writer.add_option_set(option, record, _now())
    ran, failures, interrupted = 0, [], False

    def commit(result) -> None:
        nonlocal ran
        if isinstance(result, PointFailure):
            failures.append(result)
        else:
            writer.add_point(result)
            ran += 1
        on_point(result)

    try:
        try:
            for result in executor.results(sweep.tasks):
                commit(result)
        except KeyboardInterrupt:
            interrupted = True
            for result in executor.drain():
                commit(result)
    finally:
        executor.close()
    return SweepOutcome(ran, tuple(failures), interrupted)
