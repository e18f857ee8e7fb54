"""Work done on a spare core while one run steps.

MuJoCo's ``mj_step`` holds the GIL (measured: a Python thread beside it does not overlap it), so the
only way to compute something while a run steps is another process.  ``Beside(fn, *args)`` forks one
that calls ``fn(*args)``; ``result()`` waits for its answer.  ``Beside.ready(prepare)`` forks one that
prepares (imports matplotlib, say) while the run steps and is handed its work when the run ends.
Forking copies this process as it is, so the child imports nothing again and never re-runs the
caller's script (which a spawned child would).

The answer never depends on where it was computed: with no spare core, no ``fork`` (Windows), another
thread alive (forking it is unsafe), inside a daemonic worker, or when the child dies, ``result()`` calls
``fn`` here instead.  An exception that
``fn`` raises in the child is raised again by ``result()``.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import threading
from typing import Any, Callable

#: Seconds ``result()`` waits for a child's answer before taking it for stuck and doing the work here: the
#: work handed to children takes about a second (the theory at a point, a figure).
WAIT_LIMIT = 60.0


def spare_cores() -> int:
    """Cores this process may use beyond the one it runs on."""
    try:
        usable = len(os.sched_getaffinity(0))
    except AttributeError:   # not on Linux
        usable = os.cpu_count() or 1
    return usable - 1


def _serve(connection, prepare: Callable[[], None] | None, task: tuple | None) -> None:
    """The child: ``prepare()``, then the task (given, or the first message), then its answer back."""
    # Ctrl-C reaches the whole process group: the parent handles it (and stops this child), so a child
    # never prints a traceback of its own.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # The run it works beside is the critical path: on a machine with fewer free cores than processes, the
    # run keeps its core (measured: at equal priority, three children slowed a 2-core run's steps by half).
    os.nice(19)
    try:
        if prepare is not None:
            prepare()
        fn, args = task if task is not None else connection.recv()
        try:
            answer = (True, fn(*args))
        except Exception as error:   # handed to the parent, which raises it
            answer = (False, error)
        connection.send(answer)
    except (EOFError, OSError):   # the parent is gone, or gave up on this child: nobody wants the answer
        pass
    finally:
        connection.close()


class Beside:
    """``fn(*args)`` computed in a forked child; ``result()`` gives its value (or computes it here).

    ``Beside.ready(prepare)`` forks a child that runs ``prepare()`` at once (an import, say) and waits:
    ``submit(fn, *args)`` then hands it the work, once its arguments exist.
    """

    def __init__(self, fn: Callable | None = None, *args: Any, prepare: Callable[[], None] | None = None) -> None:
        self._task = None if fn is None else (fn, args)
        self._process = self._connection = None
        # fork copies one thread only: with another alive (a Jupyter kernel's), the child may deadlock on a lock
        # that thread held, and Python 3.12 warns of it; then the work is done here
        if spare_cores() < 1 or "fork" not in multiprocessing.get_all_start_methods() or threading.active_count() > 1:
            return
        context = multiprocessing.get_context("fork")
        here, there = context.Pipe()
        process = context.Process(target=_serve, args=(there, prepare, self._task), daemon=True)
        try:
            process.start()
        except (AssertionError, OSError):   # a daemonic worker may not have children; out of processes
            here.close()
            return
        finally:
            there.close()   # the child holds its own end: a dead child is then an EOF here
        self._process, self._connection = process, here

    @classmethod
    def ready(cls, prepare: Callable[[], None]) -> "Beside":
        return cls(prepare=prepare)

    @property
    def forked(self) -> bool:
        return self._process is not None

    def submit(self, fn: Callable, *args: Any) -> None:
        if self._task is not None:
            raise RuntimeError("a Beside does one piece of work")
        self._task = (fn, args)
        if self._process is not None:
            try:
                self._connection.send(self._task)
            except OSError:   # the child died while it prepared: result() does the work here
                self.close()

    def result(self) -> Any:
        if self._task is None:
            raise RuntimeError("no work was submitted")
        fn, args = self._task
        if self._process is None:
            return fn(*args)
        try:   # a child that is stuck (a fork can inherit a lock another thread held) or dead gives no answer
            answer = self._connection.recv() if self._connection.poll(WAIT_LIMIT) else None
        except (EOFError, OSError):
            answer = None
        self.close()   # stops a stuck child before its work is done here
        if answer is None:
            return fn(*args)
        ok, value = answer
        if not ok:
            raise value
        return value

    def close(self) -> None:
        """Stop the child if it is still working (the caller gave up on it)."""
        if self._process is None:
            return
        self._connection.close()
        if self._process.is_alive():
            self._process.terminate()
        self._process.join()
        self._process = None

    def __enter__(self) -> "Beside":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
