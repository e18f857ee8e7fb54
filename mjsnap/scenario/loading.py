"""Loading protocols: how the indenter moves.  A protocol is pure kinematics, no engine.

A ``Loading`` gives the indenter's downward travel (units of R) against time (the
simulator's time unit, √(ρA R⁴/B)), its speed, the time at which a travel is
reached, and the largest indentation ``eps_max``.  ``DisplacementRamp`` is the
paper's protocol: a constant speed, reached smoothly.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Protocol

from ..errors import InputError, require_real


class Loading(Protocol):
    eps_max: float

    @property
    def nominal_speed(self) -> float:
        """The speed that sets slip-speed thresholds (R per time unit)."""
        ...

    def travel(self, time: float) -> float: ...
    def speed_at(self, time: float) -> float: ...
    def time_to(self, travel: float) -> float: ...
    def to_dict(self) -> dict: ...


#: The indenter's speed where a run asks for none (R per time unit): the paper's protocol at 0.015, and a run until
#: the snap or the pull-out at half of it.  Pushed through the mouth, the insertion's peak overshoots by up to 7 % at
#: 0.015 (μ_e 0.4, in the loading's ramp) and moves by up to 5.4 % when the speed is halved; at 0.0075 by at most
#: 1.4 % under speed/2 (benchmarks/insertion.py --speeds).  The hook pulls at the same speed: at 0.0075 halving it
#: moves the pull-out's smoothed peak by ≤ 1.4 % (at 0.015 by up to 2.7 %, and dt/2 by up to 7 %, at (0.35, 0.55);
#: benchmarks/extraction.py --variants).
DEFAULT_SPEED = 0.015
SNAP_SPEED = 0.0075


def default_speed(until: str = "eps_max") -> float:
    """The speed of a run that asks for none: ``SNAP_SPEED`` for a run until the snap or the pull-out."""
    return SNAP_SPEED if until in ("snap", "extract") else DEFAULT_SPEED


@dataclass(frozen=True)
class DisplacementRamp:
    """Lower the indenter to ``eps_max`` at ``speed``, the speed rising as (1 − cos)/2 over ``ramp_time``.

    A sudden start rings the shell's lowest mode for the whole run; the ramp's
    length is justified in benchmarks/convergence.py.
    """

    speed: float = DEFAULT_SPEED
    ramp_time: float = 10.0
    eps_max: float = 0.3    # checked against the shell's tip height by the Scenario

    def __post_init__(self) -> None:
        require_real("speed", self.speed, "speed > 0")
        require_real("ramp_time", self.ramp_time, "ramp_time >= 0")
        require_real("eps_max", self.eps_max, "eps_max > 0")
        if not (math.isfinite(self.speed) and self.speed > 0):
            raise InputError("speed", self.speed, "speed > 0")
        if not (math.isfinite(self.ramp_time) and self.ramp_time >= 0):
            raise InputError("ramp_time", self.ramp_time, "ramp_time >= 0")

    @property
    def nominal_speed(self) -> float:
        return self.speed

    def travel(self, time: float) -> float:
        """Indenter displacement at ``time``."""
        v, ramp = self.speed, self.ramp_time
        if time >= ramp:
            return v * (time - 0.5 * ramp)
        return 0.5 * v * (time - ramp / math.pi * math.sin(math.pi * time / ramp))

    def speed_at(self, time: float) -> float:
        """d(travel)/dt."""
        if time >= self.ramp_time:
            return self.speed
        return 0.5 * self.speed * (1.0 - math.cos(math.pi * time / self.ramp_time))

    def time_to(self, travel: float) -> float:
        """The time at which ``travel`` is reached (by bisection within the ramp)."""
        if travel >= 0.5 * self.speed * self.ramp_time:
            return travel / self.speed + 0.5 * self.ramp_time
        lo, hi = 0.0, self.ramp_time
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if self.travel(mid) < travel else (lo, mid)
        return hi

    def to_dict(self) -> dict:
        return {"protocol": "displacement-ramp", **asdict(self)}
