"""The versions that produced a result (read from package metadata: nothing is imported for it)."""

from __future__ import annotations

import platform
from functools import lru_cache
from importlib.metadata import PackageNotFoundError, version

from .._version import __version__


@lru_cache(maxsize=1)
def versions() -> dict:
    try:
        mujoco = version("mujoco")
    except PackageNotFoundError:  # pragma: no cover - mujoco is a dependency
        mujoco = "not installed"
    return {"mjsnap": __version__, "mujoco": mujoco, "python": platform.python_version()}
