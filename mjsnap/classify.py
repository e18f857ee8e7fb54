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

import enum
from dataclasses import dataclass

import numpy as np

from .contacts import CONTACT_NAMES
from .simulate import Recording, RunOutput, RunStatus
from .theory.modes import Mode, Slip

#: Consecutive slipping records that make a slip event.
MIN_SLIP_SAMPLES = 2


class RunMode(str, enum.Enum):
    FOLDING = Mode.FOLDING.value
    PINNING = Mode.PINNING.value
    UNFOLDING = Mode.UNFOLDING.value
    EDGE_OUTWARD = Slip.EDGE_OUTWARD.value


@dataclass(frozen=True)
class SlipEvent:
    eps: float
    contact: str       # one of CONTACT_NAMES
    direction: str     # "inward" or "outward"

    @property
    def slip(self) -> Slip:
        where = "tip" if self.contact.startswith("tip") else "edge"
        return Slip(f"{where}-{self.direction}")

    def to_dict(self) -> dict:
        return {"eps": self.eps, "contact": self.contact, "direction": self.direction}


@dataclass(frozen=True)
class Classification:
    mode: RunMode | None    # None when the run diverged: a failure is a status, never a mode
    events: tuple[SlipEvent, ...]
    first_event: SlipEvent | None
    tip_displacement: tuple[float, float]   # outward x displacement of the left and right tips (units of R)
    reason: str

    @property
    def eps_first_slip(self) -> float | None:
        return None if self.first_event is None else self.first_event.eps

    @property
    def reverse_corner_slip(self) -> bool:
        return any(e.slip is Slip.EDGE_OUTWARD for e in self.events)


def slip_events(rec: Recording) -> tuple[SlipEvent, ...]:
    """Every stick-to-slide transition of every contact, in order of ε."""
    events = []
    for slot, name in enumerate(CONTACT_NAMES):
        sliding = rec.slipping[:, slot]
        k = 0
        while k < len(sliding):
            if not sliding[k]:
                k += 1
                continue
            end = k
            while end < len(sliding) and sliding[end]:
                end += 1
            if end - k >= MIN_SLIP_SAMPLES:
                velocity = float(np.mean(rec.tangential_velocity[k:end, slot]))
                events.append(SlipEvent(float(rec.eps[k]), name, "outward" if velocity > 0 else "inward"))
            k = end
    return tuple(sorted(events, key=lambda e: (e.eps, CONTACT_NAMES.index(e.contact))))


_MODE_OF_SLIP = {
    Slip.TIP_INWARD: RunMode.FOLDING,
    Slip.EDGE_INWARD: RunMode.FOLDING,
    Slip.TIP_OUTWARD: RunMode.UNFOLDING,
    Slip.EDGE_OUTWARD: RunMode.EDGE_OUTWARD,
}


def classify(run: RunOutput) -> Classification:
    rec = run.recording
    events = slip_events(rec)
    first = events[0] if events else None
    if len(rec.eps):
        left = -(rec.tip_left[-1, 0] - rec.tip_left[0, 0])
        right = rec.tip_right[-1, 0] - rec.tip_right[0, 0]
    else:
        left = right = float("nan")
    if run.status is RunStatus.DIVERGED:
        mode, reason = None, f"no mode: {run.message}"
    elif first is not None:
        mode = _MODE_OF_SLIP[first.slip]
        reason = f"first slip: {first.contact} {first.direction} at eps = {first.eps:.4g}"
    elif run.status is RunStatus.SNAPPED_IN:
        mode, reason = RunMode.FOLDING, "no slip event recorded, but the shell snapped into the hole"
    else:
        mode, reason = RunMode.PINNING, "no contact slipped"
    return Classification(mode, events, first, (float(left), float(right)), reason)
