"""Slip events and the sliding mode of one run, with the evidence.

A slip event is a contact going from sticking to sliding, held for at least
``MIN_SLIP_SAMPLES`` records (so one noisy sample on the cone is not an event).
Its direction comes from the sign of the contact's tangential velocity while it
slides: at a tip, positive is outward; at a corner, positive is the shell moving
out of the hole (see ``contacts``).

The mode follows the paper's definitions, applied to the first event:
- a tip slipping inward, or the shell sliding into the hole: folding;
- a tip slipping outward: unfolding;
- nothing slipping: pinning.
A corner slipping outward (the shell sliding out of the hole over a corner) is
the direction the paper's model assumes never happens; when it comes first the
run's mode is ``edge-outward``, not one of the three.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..engines.recording import Curve, RunStatus
from ..scenario import MODE_OF_SLIP, ContactKind, Direction, Mode, Slip

#: Consecutive slipping records that make a slip event.
MIN_SLIP_SAMPLES = 2


@dataclass(frozen=True)
class SlipEvent:
    """A contact going from sticking to sliding at ``eps``; ``contact`` is its role's name.

    ``censored``: the contact was already sliding when slip detection began, so it started at
    some ε ≤ ``eps`` the run cannot tell (``eps`` is then the first record detection could see).
    """

    eps: float
    contact: str
    slip: Slip
    censored: bool = False

    @property
    def direction(self) -> str:
        return self.slip.direction.value

    @property
    def eps_text(self) -> str:
        return f"≤ {self.eps:.2g}" if self.censored else f"= {self.eps:.4g}"

    def to_dict(self) -> dict:
        return {"eps": self.eps, "contact": self.contact, "direction": self.direction, "censored": self.censored}


@dataclass(frozen=True)
class Classification:
    mode: Mode | None       # None when the run diverged: a failure is a status, never a mode
    events: tuple[SlipEvent, ...]
    tip_displacement: tuple[float, float]   # outward x displacement of the left and right tips (units of R)
    reason: str

    @property
    def first_event(self) -> SlipEvent | None:
        return self.events[0] if self.events else None

    @property
    def eps_first_slip(self) -> float | None:
        """ε of the first slip; None if nothing slipped, or if the first slip is censored."""
        first = self.first_event
        return None if first is None or first.censored else first.eps

    @property
    def first_slip_censored(self) -> bool:
        return self.first_event is not None and self.first_event.censored

    @property
    def reverse_corner_slip(self) -> bool:
        return any(e.slip is Slip.EDGE_OUTWARD for e in self.events)


def slip_events(curve: Curve, detected_from: float = 0.0) -> tuple[SlipEvent, ...]:
    """Every stick-to-slide transition of every contact, in order of ε (censored where detection begins)."""
    detectable = curve.eps[curve.eps >= detected_from - 1e-12]
    first_detectable = float(detectable[0]) if len(detectable) else float("inf")
    events = []
    for slot, role in enumerate(curve.roles):
        if role.kind is ContactKind.WALL:   # the shell sliding in the cavity starts no mode: not a slip event
            continue
        sliding = curve.slipping[:, slot]
        k = 0
        while k < len(sliding):
            if not sliding[k]:
                k += 1
                continue
            end = k
            while end < len(sliding) and sliding[end]:
                end += 1
            if end - k >= MIN_SLIP_SAMPLES:
                velocity = float(np.mean(curve.tangential_velocity[k:end, slot]))
                direction = Direction.OUTWARD if velocity > 0 else Direction.INWARD
                eps = float(curve.eps[k])
                events.append(SlipEvent(eps, role.name, Slip.of(role.kind, direction),
                                        censored=detected_from > 0 and eps <= first_detectable + 1e-12))
            k = end
    order = {role.name: slot for slot, role in enumerate(curve.roles)}
    return tuple(sorted(events, key=lambda e: (e.eps, order[e.contact])))


def classify(curve: Curve, status: RunStatus, message: str, detected_from: float = 0.0) -> Classification:
    """The mode of a run from its first slip event (``MODE_OF_SLIP``); a diverged run has none.

    ``detected_from`` is the ε from which the engine detects slip (``EngineRun.slip_detected_from``).
    """
    events = slip_events(curve, detected_from)
    first = events[0] if events else None
    if len(curve.eps):
        left = -(curve.tip_left[-1, 0] - curve.tip_left[0, 0])
        right = curve.tip_right[-1, 0] - curve.tip_right[0, 0]
    else:
        left = right = float("nan")
    if status is RunStatus.DIVERGED:
        mode, reason = None, f"no mode: {message}"
    elif first is not None:
        mode = MODE_OF_SLIP[first.slip]
        reason = f"first slip: {first.contact} {first.direction} at eps {first.eps_text}"
        if first.censored:
            reason += " (already sliding when slip detection began)"
    elif status is RunStatus.SNAPPED_IN:
        mode, reason = Mode.FOLDING, "no slip event recorded, but the shell snapped into the hole"
    else:
        mode, reason = Mode.PINNING, "no contact slipped"
    return Classification(mode, events, (float(left), float(right)), reason)
