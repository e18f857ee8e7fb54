"""Executors: where a sweep's points run (in process, a local process pool, a Dask cluster).

Each takes picklable tasks and a function, and yields results as they finish; the
coordinating process alone writes the database (``batch.sweep``).
"""

from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
import signal
from typing import Iterator, Protocol


class Executor(Protocol):
    """Runs ``run(task)`` for each task and yields the results as they finish; ``drain`` after a KeyboardInterrupt
    stops what has not started and yields what finishes of what had."""

    def results(self, run, tasks: tuple) -> Iterator: ...
    def drain(self) -> Iterator: ...
    def close(self) -> None: ...


class InProcess:
    """``--jobs 1``: no worker processes at all."""

    def results(self, run, tasks):
        for task in tasks:
            yield run(task)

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

    def results(self, run, tasks):
        self.futures = [self.pool.submit(run, task) for task in tasks]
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

    def results(self, run, tasks):
        from dask.distributed import as_completed

        # pure=False: a task's identity is its key in our database, not dask's hash of the arguments.
        self.futures = self.client.map(run, tasks, pure=False)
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
