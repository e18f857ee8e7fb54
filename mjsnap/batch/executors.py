"""Executors: where a sweep's points run (in process, a local process pool, a Dask cluster).

Each takes picklable tasks and a function, and yields results as they finish; the
coordinating process alone writes the database (``batch.sweep``).
"""

from __future__ import annotations

import concurrent.futures as cf
import itertools
import multiprocessing
import signal
from concurrent.futures.process import BrokenProcessPool
from typing import Iterator, Protocol


class Executor(Protocol):
    """Runs ``run(task)`` for each task and yields the results as they finish; ``drain`` after a KeyboardInterrupt
    stops what has not started and yields what finishes of what had.

    ``lost(task, why)`` makes the result of a task whose worker process died under it (killed, out of
    memory, a crash in C): the sweep records it as failed and goes on."""

    def results(self, run, tasks: tuple, lost) -> Iterator: ...
    def drain(self) -> Iterator: ...
    def close(self) -> None: ...


class InProcess:
    """``--jobs 1``: no worker processes at all."""

    def results(self, run, tasks, lost=None):
        for task in tasks:
            yield run(task)

    def drain(self):
        return iter(())

    def close(self) -> None:
        pass


#: How often a worker checks that the process that started it is still there.
PARENT_CHECK_S = 0.5


def _init_worker(parent: int) -> None:
    """A pool worker ignores Ctrl-C and ends when the coordinator does.

    Ctrl-C reaches the whole process group; the coordinator alone handles it, so running points
    finish and are committed instead of dying mid-run.  If the coordinator is killed (even with
    SIGKILL), its workers must not live on holding the caller's terminal or pipe open: on Linux
    the kernel sends them SIGTERM (PR_SET_PDEATHSIG), and everywhere a watchdog thread sees the
    parent change and exits.
    """
    import os
    import sys
    import threading
    import time

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if sys.platform.startswith("linux"):
        import ctypes

        PR_SET_PDEATHSIG = 1
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, int(signal.SIGTERM))

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(PARENT_CHECK_S)
        os._exit(1)

    if os.getppid() != parent:   # already gone before the watchdog could start
        os._exit(1)
    threading.Thread(target=watch, name="mjsnap-parent-watchdog", daemon=True).start()


def _exit_text(code: int | None) -> str:
    if code is None:
        return "the worker process died"
    if code < 0:
        try:
            return f"the worker process was killed by {signal.Signals(-code).name}"
        except ValueError:
            return f"the worker process was killed by signal {-code}"
    return f"the worker process exited with status {code}"


_NO_TASK = object()


def require_main_guard() -> None:
    """Refuse at once a pool started from a script's top level outside ``if __name__ == "__main__":``.

    Spawned workers import the caller's script again (as ``__mp_main__``); unguarded, each would start the same
    sweep, die, and leave the parent with every point lost and no exception (issue 26).  A notebook, the REPL,
    ``python -c`` and ``python -m package`` (whose ``__main__`` multiprocessing does not import again) pass.
    """
    import ast
    import sys
    from pathlib import Path

    main = sys.modules.get("__main__")
    path = getattr(main, "__file__", None)
    spec = getattr(main, "__spec__", None)
    if path is None or not str(path).endswith(".py") or (spec is not None and spec.name.endswith("__main__")):
        return
    frame, outer = sys._getframe(), None
    while frame is not None:   # the script's own module-level frame, the outermost of the calls
        if frame.f_code.co_name == "<module>" and frame.f_globals.get("__name__") == "__main__":
            outer = frame
        frame = frame.f_back
    if outer is None:
        return
    try:
        tree = ast.parse(Path(path).read_text())
    except (OSError, SyntaxError, ValueError):
        return
    line = outer.f_lineno
    for node in tree.body:
        if isinstance(node, ast.If) and node.lineno <= line <= (node.end_lineno or node.lineno) and _is_main_test(node.test):
            return
    raise RuntimeError(f"{Path(path).name}, line {line}: worker processes import this script again; put the call "
                       "under `if __name__ == \"__main__\":` (or use jobs=1)")


def _is_main_test(test) -> bool:
    """``__name__ == "__main__"`` (either way round)."""
    import ast

    if not (isinstance(test, ast.Compare) and len(test.ops) == 1 and isinstance(test.ops[0], ast.Eq)):
        return False
    sides = [test.left, test.comparators[0]]
    names = [isinstance(x, ast.Name) and x.id == "__name__" for x in sides]
    mains = [isinstance(x, ast.Constant) and x.value == "__main__" for x in sides]
    return (names[0] and mains[1]) or (names[1] and mains[0])


def _run_alone(run, task, connection, parent: int) -> None:
    """A lone task's process: a pool worker's set-up, the task, and its result (or its exception) sent back."""
    _init_worker(parent)
    try:
        reply = (True, run(task))
    except BaseException as error:   # sent back to be raised in the coordinator, as a pool's future would
        reply = (False, error)
    connection.send(reply)
    connection.close()


class _Outcome:
    """What a lone task came to: its result, the exception it raised, or the exit code of the process it killed."""

    def __init__(self, ok: bool, result=None, error: BaseException | None = None, exitcode: int | None = None):
        self.ok, self.result, self.error, self.exitcode = ok, result, error, exitcode

    def value(self, task, lost):
        if self.ok:
            return self.result
        if self.error is not None:
            raise self.error
        why = _exit_text(self.exitcode) + " while running this point (twice)"
        if lost is None:
            raise BrokenProcessPool(why)
        return lost(task, why)


class _LoneTask:
    """One task in a spawned process of its own, its reply on a pipe."""

    def __init__(self, run, task) -> None:
        import os

        context = multiprocessing.get_context("spawn")
        self.receiver, sender = context.Pipe(duplex=False)
        # not a daemon: a point may start processes of its own (the theory beside the run); it ends with the
        # coordinator as a pool worker does (_init_worker)
        self.process = context.Process(target=_run_alone, args=(run, task, sender, os.getpid()))
        self.process.start()
        sender.close()   # the child holds the only sending end: its death ends the pipe (EOFError)
        self.done: _Outcome | None = None

    def outcome(self) -> _Outcome:
        if self.done is None:
            try:
                ok, payload = self.receiver.recv()
                self.done = _Outcome(True, payload) if ok else _Outcome(False, error=payload)
            except EOFError:
                self.done = None
            self.process.join()
            if self.done is None:
                self.done = _Outcome(False, exitcode=self.process.exitcode)
            self.receiver.close()
        return self.done


class LocalPool:
    """A pool of ``jobs`` worker processes (started with spawn: no state inherited, on any OS).

    A worker that dies breaks a ``ProcessPoolExecutor`` and every point in flight with it.  The
    pool is then started again and those points are run again one at a time, each in a process of its
    own (whose exit code is public, unlike a pool worker's): one whose process dies again is the cause,
    and comes back as ``lost`` (with how it died); the others complete.  A one-off kill loses nothing; a
    point that kills its worker is recorded as failed.
    """

    def __init__(self, jobs: int) -> None:
        require_main_guard()
        self.jobs = jobs
        self.pool = self._start(jobs)
        self.futures: list[cf.Future] = []
        self.yielded: set[cf.Future] = set()
        self.lone: _LoneTask | None = None   # the point run alone after a worker died (``_alone``)

    @staticmethod
    def _start(workers: int) -> cf.ProcessPoolExecutor:
        import os

        return cf.ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"),
                                      initializer=_init_worker, initargs=(os.getpid(),))

    def _restart(self, workers: int) -> None:
        self.pool.shutdown(wait=True, cancel_futures=True)
        self.pool = self._start(workers)

    def results(self, run, tasks, lost=None):
        """Each task's result as it completes.  At most ``jobs`` tasks are handed to the pool at a time: the pool
        queues what it is given where it can no longer be cancelled, so an interrupted sweep went on to run
        four more points with two workers (issue 28); now only the points running then finish."""
        pending = iter(tasks)
        in_flight: dict[cf.Future, object] = {}
        self.futures = []

        def fill() -> None:
            nonlocal pending
            while len(in_flight) < self.jobs:
                task = next(pending, _NO_TASK)
                if task is _NO_TASK:
                    return
                try:
                    future = self.pool.submit(run, task)
                except BrokenProcessPool:   # a worker died before this one was handed over: it stays to run
                    pending = itertools.chain((task,), pending)
                    raise
                in_flight[future] = task
                self.futures.append(future)

        broken = False
        try:
            fill()
            while in_flight:
                done, _ = cf.wait(in_flight, return_when=cf.FIRST_COMPLETED)
                for future in done:
                    result = future.result()   # raises for every point in flight once a worker has died
                    del in_flight[future]
                    self.yielded.add(future)
                    yield result
                fill()
        except BrokenProcessPool:
            broken = True
        if broken:
            # the points in flight when a worker died, one at a time (one of them killed it), then the rest
            stranded = [task for future, task in in_flight.items() if future not in self.yielded]
            self._restart(self.jobs)   # a broken pool runs nothing more: a fresh one for the points after these
            for task in stranded:
                yield self._alone(run, task, lost)
            rest = list(pending)
            if rest:
                yield from self.results(run, rest, lost)

    def _alone(self, run, task, lost):
        """Run one task in a process of its own: one that dies now died of this task, and its exit code (public
        on a ``multiprocessing.Process``, unlike a pool's workers) says how."""
        self.futures, self.yielded = [], set()
        self.lone = _LoneTask(run, task)
        outcome = self.lone.outcome()   # a Ctrl-C here leaves it running: drain() waits for it
        self.lone = None
        return outcome.value(task, lost)

    def drain(self):
        if self.lone is not None:   # interrupted while a point ran alone: it finishes, as the pool's points do
            lone, self.lone = self.lone, None
            outcome = lone.outcome()
            if outcome.ok:
                yield outcome.result
        for future in self.futures:
            future.cancel()
        for future in self.futures:
            if future not in self.yielded and not future.cancelled():
                self.yielded.add(future)
                try:
                    yield future.result()
                except BrokenProcessPool:   # a worker died during the drain: its point stays to run next time
                    return

    def close(self) -> None:
        self.pool.shutdown(wait=True, cancel_futures=True)


#: How long a sweep waits for a Dask scheduler to answer before it gives up (exit 2, nothing written).
SCHEDULER_TIMEOUT_S = 10.0
_SCHEMES = ("tcp", "tls")


def check_scheduler(address: str, timeout: float = SCHEDULER_TIMEOUT_S) -> None:
    """Refuse, before any file is made, an address that is malformed or where no scheduler answers."""
    import socket
    from urllib.parse import urlsplit

    from ..errors import InputError

    allowed = "a Dask scheduler address such as tcp://host:8786"
    text = address if "://" in address else f"tcp://{address}"
    try:
        parts = urlsplit(text)
        host, port = parts.hostname, parts.port
    except ValueError:
        raise InputError("scheduler", address, allowed) from None
    if parts.scheme not in _SCHEMES or not host or port is None or parts.path not in ("", "/"):
        raise InputError("scheduler", address, allowed + f" ({'/'.join(_SCHEMES)}, a host and a port)")
    try:
        socket.create_connection((host, port), timeout=timeout).close()
    except OSError as error:
        reason = "no answer" if isinstance(error, TimeoutError) else (error.strerror or str(error))
        raise InputError("scheduler", address, f"{allowed} where a scheduler answers (tried for {timeout:g} s: "
                                               f"{reason})") from None


class DaskCluster:
    """A Dask distributed cluster: ``scheduler`` is its address, or None for a LocalCluster of ``jobs`` workers."""

    def __init__(self, scheduler: str | None, jobs: int) -> None:
        from dask.distributed import Client, LocalCluster

        self.cluster = None
        if scheduler is None:
            # The workers start with Ctrl-C ignored (inherited): the coordinator alone handles it, so running
            # points finish, and no worker prints its own traceback.
            previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
            try:
                self.cluster = LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True,
                                            dashboard_address=None)
            finally:
                signal.signal(signal.SIGINT, previous)
            scheduler = self.cluster.scheduler_address
        try:
            self.client = Client(scheduler, timeout=f"{SCHEDULER_TIMEOUT_S:g}s")
        except Exception as error:  # noqa: BLE001 - whatever answered there, it is not a scheduler we can use
            if self.cluster is not None:
                self.cluster.close()
            from ..errors import InputError

            raise InputError("scheduler", scheduler, f"a Dask scheduler that answers its protocol within "
                                                     f"{SCHEDULER_TIMEOUT_S:g} s (here: {type(error).__name__})") from None
        self.futures = []
        self.yielded: set[str] = set()

    def results(self, run, tasks, lost=None):
        from dask.distributed import as_completed
        from distributed.scheduler import KilledWorker

        # pure=False: a task's identity is its key in our database, not dask's hash of the arguments.
        self.futures = self.client.map(run, tasks, pure=False)
        task_of = {future.key: task for future, task in zip(self.futures, tasks)}
        for future in as_completed(self.futures):
            self.yielded.add(future.key)
            try:
                yield future.result()
            except KilledWorker as killed:   # the scheduler gave up on it after its workers died
                if lost is None:
                    raise
                yield lost(task_of[future.key], f"its Dask workers died while running it ({killed})")

    def drain(self):
        """Cancel what no worker has started; let what is running finish (as the local pool does)."""
        pending = [f for f in self.futures if f.key not in self.yielded]
        running = {key for keys in self.client.processing().values() for key in keys}
        for future in pending:
            if not future.done() and future.key not in running:
                future.cancel()
        for future in pending:
            if future.key in running or future.done():
                try:
                    yield future.result()
                except Exception:  # noqa: BLE001 - cancelled or lost meanwhile: it stays to run next time
                    continue

    def close(self) -> None:
        if getattr(self, "closed", False):
            return
        self.closed = True
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()


def make_executor(kind: str, *, jobs: int, scheduler: str | None = None) -> Executor:
    if kind == "dask":
        return DaskCluster(scheduler, jobs)
    return InProcess() if jobs == 1 else LocalPool(jobs)
