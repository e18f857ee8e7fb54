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

import datetime as _dt
import sqlite3
import traceback
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable

from ..errors import InputError, OutputError
from ..io.versions import versions
from ..params import RunParams
from .executors import Executor, InProcess, make_executor  # noqa: F401 - InProcess is re-exported for callers
from .grid import SweepGrid, options_id, options_record, point_key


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
    sides = "".join(f", {name} = {value:g}" for name, value in p.friction.to_dict().items() if name.endswith(("left",
                                                                                                          "right")))
    return (f"phi = {p.opening.phi_over_pi:g}, psi = {p.opening.psi_over_pi:g}, "
            f"mu_i = {p.friction.mu_i:g}, mu_e = {p.friction.mu_e:g}{sides}")


def _now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def _lost(task: PointTask, why: str) -> PointFailure:
    """The result of a point whose worker process died under it."""
    return PointFailure(task.key, label(task.params), why)


def run_point(task: PointTask) -> dict | PointFailure:
    """Run one point through the pipeline and return its database row (or a PointFailure if the code raised)."""
    from ..io.sweepdb import row_of
    from ..pipeline import run

    try:
        sinks = []
        if task.mcap_path is not None:
            from ..io.mcap_writer import McapSink

            sinks.append(McapSink(Path(task.mcap_path), frame_interval=task.frame_interval))
        return row_of(run(task.params, sinks=sinks), task.key, task.options_id)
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


def check_engine(engine: str, *, asymmetry: list[str], mcap) -> None:
    """The quasi-static engine follows the symmetric shell and has no frames: refuse what it cannot do, at once."""
    if engine != "quasistatic":
        return
    if asymmetry:
        raise InputError("engine", engine, f"mujoco with {asymmetry[0]} axes (the quasi-static engine follows the "
                                           "symmetric shell)")
    if mcap is not None:
        raise InputError("engine", engine, "mujoco with mcap (the quasi-static engine has no frames to play back)")


#: Wall time of one simulated step with its share of the control loop, and the fixed cost of a run (model,
#: theory, database), on one worker of the project's 2-core VM: an estimate, shown before a sweep starts.  From
#: ``mjsnap paper`` (858 points of 12,500 steps at N = 48, 2 workers, 5 min 21 s on 2026-12-18: 0.75 s of a core a
#: point), of which about 0.2 s is the rest of each point (the theory 0.08 s, the model, the classification, the
#: database).  A step's cost is about proportional to the links (N^1.13 measured, benchmarks/bench_scale.py).
SECONDS_PER_LINK_STEP, SECONDS_PER_RUN = 0.55 / (12500 * 48), 0.2


#: A point of the quasi-static engine (its path, which is also the theory's, the elastica, the database), on one
#: worker: a 25 x 25 map of the paper's range took 36.7 s on 2 workers (2026-12-18, benchmarks/quasistatic_engine.py).
SECONDS_PER_QUASISTATIC_POINT = 0.23
#: A worker's start (its interpreter, numpy, MuJoCo, mjsnap), paid once per worker: the whole of a small sweep's
#: surprise ("about 1 s" took 3.5 s, issue 26).
WORKER_START_SECONDS = 1.5
#: What a run until the snap simulates after its push, in time units: the withdrawal (0.2 R at the speed) and a
#: typical wait for rest (17 at (0.35, 0.6), calm for 10 of it); and for the pull-out, the hook's travel until the
#: shell is clear of the plate, about 1.6 R at the speed (benchmarks/extraction.py: 1.5-1.7 R).  Rough, as the
#: estimate is: the settling runs 10 to 150 time units.
SETTLE_TIME_ESTIMATE, PULL_TRAVEL_ESTIMATE = 17.0, 1.6


def _simulated_time(params: RunParams) -> float:
    load, until = params.loading, params.scenario.until
    time = load.time_to(load.eps_max)
    if until != "eps_max":
        time += 0.2 / load.speed + SETTLE_TIME_ESTIMATE
    if until == "extract":
        time += PULL_TRAVEL_ESTIMATE / load.speed
    return time


def estimated_seconds(tasks: tuple[PointTask, ...], jobs: int) -> float:
    """Roughly how long the tasks take on ``jobs`` workers, from the project's 2-core VM's timings."""
    return estimated_run_seconds([t.params for t in tasks], jobs)


def estimated_run_seconds(runs: list[RunParams], jobs: int) -> float:
    """Roughly how long these runs take on ``jobs`` workers (a sweep's points, a study's)."""
    workers = max(1, min(jobs, len(runs) or 1))
    simulated = [p for p in runs if p.engine == "mujoco"]
    link_steps = sum(_simulated_time(p) / p.numerics.timestep * p.numerics.segments for p in simulated)
    seconds = link_steps * SECONDS_PER_LINK_STEP + len(simulated) * SECONDS_PER_RUN
    seconds += (len(runs) - len(simulated)) * SECONDS_PER_QUASISTATIC_POINT
    return seconds / workers + WORKER_START_SECONDS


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
            try:
                writer.add_point(result)
            except sqlite3.Error as error:   # a full disk, a quota: what is committed stays; say so and stop
                raise OutputError(f"{sweep.finished + ran} points saved in {writer.path}; the next could not be "
                                  f"({error}): free space and run the same command again") from None
            ran += 1
        on_point(result)

    try:
        try:
            for result in executor.results(run_point, sweep.tasks, lost=_lost):
                commit(result)
        except KeyboardInterrupt:
            interrupted = True
            for result in executor.drain():
                commit(result)
            # a Ctrl-C that lands between a row's commit and its count leaves the count one short: count from the
            # database, which is what the user is told holds the points
            ran = len({task.key for task in sweep.tasks} & writer.finished_keys())
    finally:
        executor.close()
    return SweepOutcome(ran, tuple(failures), interrupted)


def _remove_partial_mcaps(tasks: tuple[PointTask, ...]) -> None:
    """A killed run of one of these points may have left ``.NAME.*.part``; they are this sweep's (it holds the
    database's lock, and the names carry the points' keys), so they go."""
    for task in tasks:
        if task.mcap_path is not None:
            target = Path(task.mcap_path)
            for leftover in target.parent.glob(f".{target.name}.*.part"):
                leftover.unlink(missing_ok=True)


@dataclass(frozen=True)
class SweepReport:
    """What one sweep command did: its plan, its outcome, and the modes of the points it ran."""

    plan: SweepPlan
    outcome: SweepOutcome
    modes: dict

    def __iter__(self):
        """Unpacks as ``plan, outcome, modes``."""
        return iter((self.plan, self.outcome, self.modes))

    # the one result pattern (issue 26): status, message, success, to_dict, and a repr that fits on a line
    @property
    def status(self) -> str:
        if self.outcome.interrupted:
            return "interrupted"
        return "failures" if self.outcome.failures else "completed"

    @property
    def success(self) -> bool:
        """False if any point failed or the sweep was interrupted (what finished is in the database either way)."""
        return self.status == "completed"

    @property
    def message(self) -> str:
        outcome = self.outcome
        text = f"{outcome.ran} points ran, {self.plan.finished} were already in the database"
        if outcome.failures:
            first = outcome.failures[0]
            text += f"; {len(outcome.failures)} failed (the first, {first.label}: {first.error})"
        return text + ("; interrupted: the same call again resumes" if outcome.interrupted else "")

    def to_dict(self) -> dict:
        outcome = self.outcome
        return {"status": self.status, "message": self.message, "success": self.success, "ran": outcome.ran,
                "already": self.plan.finished, "skipped": list(self.plan.skipped), "modes": dict(self.modes),
                "failures": [{"label": f.label, "error": f.error} for f in outcome.failures]}

    def __repr__(self) -> str:
        return f"SweepReport({self.status}: {self.message}; modes {dict(self.modes)})"


def execute_sweep(grid: SweepGrid, db: Path, *, jobs: int, executor: str = "local", scheduler: str | None = None,
                  mcap: str | Path | None = None, frame_interval: float = 0.1,
                  on_point: Callable[[dict | PointFailure], None] = lambda _: None,
                  on_plan: Callable[[SweepPlan], None] = lambda _: None) -> SweepReport:
    """Plan, run and commit a sweep of ``grid`` into ``db`` (resumed if it exists).

    ``on_plan`` is told the plan before the first point runs, ``on_point`` each
    finished point (a database row, or a PointFailure).
    """
    from ..io.files import writable_folder
    from ..io.sweepdb import SweepWriter, check_target

    runs, skipped = grid.points()
    if not runs:
        raise InputError("grid", f"phi={list(grid.phi)} psi={list(grid.psi)}",
                         "at least one point with psi < phi and eps_max below its tip height")
    finished = check_target(db)   # every refusal comes before the first file is made
    mcap_folder = writable_folder(mcap, "mcap") if mcap is not None else None
    modes: Counter = Counter()

    def counted(result) -> None:
        if not isinstance(result, PointFailure):
            modes[result["mode"] or "diverged"] += 1
        on_point(result)

    sweep = plan(runs, finished, skipped=skipped, mcap_folder=mcap_folder, frame_interval=frame_interval)
    if not sweep.tasks:   # nothing left to run: the database is not even opened for writing
        on_plan(sweep)
        return SweepReport(sweep, SweepOutcome(0, (), False), {})
    # The executor before the database: a scheduler that does not answer leaves no file behind.
    runner = make_executor(executor, jobs=min(jobs, len(sweep.tasks)), scheduler=scheduler)
    try:
        with SweepWriter(db) as writer:
            sweep = plan(runs, writer.finished_keys(), skipped=skipped, mcap_folder=mcap_folder,
                         frame_interval=frame_interval)
            on_plan(sweep)
            _remove_partial_mcaps(sweep.tasks)
            outcome = run_sweep(writer, sweep, runner, counted)
    finally:
        runner.close()
    return SweepReport(sweep, outcome, dict(modes))
