"""MuJoCo's own warnings, caught for the run's message instead of printed.

Without a handler, MuJoCo prints ``WARNING: Nan, Inf or huge value in QACC at DOF 0...``
straight onto the process's output, where it interleaves with the command's report and
tells a sweep's user nothing about which point it came from.
"""

from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

import mujoco


@contextmanager
def caught_warnings() -> Iterator[list[str]]:
    """Collect MuJoCo's warnings while the block runs (the handler is process-wide, and restored after)."""
    caught: list[str] = []
    previous = mujoco.get_mju_user_warning()
    mujoco.set_mju_user_warning(lambda text: caught.append(" ".join(str(text).split())))
    try:
        yield caught
    finally:
        mujoco.set_mju_user_warning(previous)
