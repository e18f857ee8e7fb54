"""MuJoCo's numerical settings for one run.  Defaults are justified by benchmarks/convergence.py."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ...errors import InputError

#: The largest time step accepted: above it the explicit joint springs go unstable.
MAX_TIMESTEP = 5e-3


@dataclass(frozen=True)
class Numerics:
    """Discretisation and integration (the loading is the scenario's, not the engine's).

    ``segments`` capsules in the chain (even); ``timestep`` in the time unit
    √(ρA R⁴/B); rotational ``armature`` and joint ``damping`` in units of R = B = 1;
    ``record_spacing`` is the ε interval between recorded samples.
    """

    segments: int = 60
    timestep: float = 2e-3
    armature: float = 1e-4
    damping: float = 0.02
    record_spacing: float = 0.002

    def __post_init__(self) -> None:
        if not (isinstance(self.segments, int) and self.segments >= 8 and self.segments % 2 == 0):
            raise InputError("segments", self.segments, "an even integer >= 8")
        for name in ("timestep", "record_spacing"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise InputError(name, value, f"{name} > 0")
        for name in ("armature", "damping"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise InputError(name, value, f"{name} >= 0")
        if self.timestep > MAX_TIMESTEP:
            raise InputError("timestep", self.timestep, f"timestep <= {MAX_TIMESTEP:g} (explicit joint springs go unstable)")
