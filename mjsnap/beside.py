"""Work done on a spare core while one run steps.

MuJoCo's ``mj_step`` holds the GIL (measured: a Python thread beside it does not overlap it), so the
only way to compute something while a run steps is another process.  ``Beside(fn, *args)`` forks one
that calls ``fn(*args)``; ``result()`` waits for its answer.  Forking copies this process as it is, so
the child imports nothing again and never re-runs the caller's script (which a spawned child would).

The answer never depends on where it was computed: with no spare core, no ``fork`` (Windows), inside a
daemonic worker, or when the child dies, ``result()`` calls ``fn`` here instead.  An exception that
``fn`` raises in the child is raised again by ``result()``.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
from typing import Any, Callable


def spare_cores() -> int:
    """Cores this process may use beyond the one it runs on."""
    try:
        usable = len(os.sched_getaffinity(0))
    except AttributeError:   # not on Linux
        usable = os.cpu_count() or 1
    return usable - 1


def _call(connection, fn: Callable, args: tuple) -> None:
    # Ctrl-C reaches the whole process group: the parent handles it (and stops this child), so a child
    # never prints a traceback of its own.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        answer = (True, fn(*args))
    except Exception as error:   # handed to the parent, which raises it
        answer = (False, error)
    try:
        connection.send(answer)
    except OSError:   # the parent is gone, or stopped listening: nobody wants the answer
        pass
    finally:
        connection.close()


class Beside:
    """``fn(*args)`` computed in a forked child; ``result()`` gives its value (or computes it here)."""

    def __init__(self, fn: Callable, *args: Any) -> None:
        self._fn, self._args = fn, args
        self._process = self._connection = None
        if spare_cores() < 1 or "fork" not in multiprocessing.get_all_start_methods():
            return
        context = multiprocessing.get_context("fork")
        receive, send = context.Pipe(duplex=False)
        process = context.Process(target=_call, args=(send, fn, args), daemon=True)
        try:
            process.start()
        except (AssertionError, OSError):   # a daemonic worker may not have children; out of processes
            receive.close()
            return
        finally:
            send.close()   # the child holds its own end: a dead child is then an EOF here
        self._process, self._connection = process, receive

    @property
    def forked(self) -> bool:
        return self._process is not None

    def result(self) -> Any:
        if self._process is None:
            return self._fn(*self._args)
        try:
            ok, value = self._connection.recv()
        except (EOFError, OSError):   # the child died before answering
            ok, value = True, self._fn(*self._args)
        finally:
            self.close()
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
