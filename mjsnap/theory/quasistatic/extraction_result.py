"""What the pull-out's quasi-static path says (``extraction.follow_extraction``): its states, events, and
the peak, work and energy account read off them.  Units: forces B/R² (the hook's, both halves, up on the
shell), lengths R, energies B/R (both halves)."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from ...results import Tabular
from ...scenario import Friction, Opening
from .corner_rest import CornerRest
from .extraction_system import EndContact, Reach


class ExtractionStatus(enum.StrEnum):
    RELEASED = "released"           # the corners let go: the shell comes out
    SNAPPED = "snapped"             # a limit point: the shell jumps
    HELD = "held"                   # still held at the travel limit
    NOT_MODELLED = "not_modelled"   # a state the model leaves out (see the message)
    FAILED = "failed"               # the solver lost the path (see the message): no result past there


@dataclass(frozen=True)
class ExtractionState:
    """One equilibrium: the hook's ``travel`` above the rest height and its pull ``hook_force`` (both halves), the
    end contact and its normal force and ratio (tangential over normal, the contact's own frame)."""

    travel: float
    y0: float
    z: np.ndarray
    hook_force: float
    end: EndContact
    length: float         # L: the loaded part's length (the corner's material point s_c at the corner)
    wall_angle: float     # the tip's α about the wall's centre (meaningful on the wall)
    normal: float
    ratio: float
    energy: float         # bending energy, both halves (B/R)
    residual: float


@dataclass(frozen=True)
class ExtractionEvent:
    travel: float
    kind: str             # "touch", "slip", "stick", "vertex", "onto the shell", "release", "snap"
    detail: str

    def to_dict(self) -> dict:
        return {"travel": self.travel, "kind": self.kind, "detail": self.detail}


@dataclass(frozen=True)
class ExtractionPath(Tabular):
    """Equilibria from the shell at rest to its release (or where the path stopped), and the events."""

    opening: Opening
    friction: Friction
    cavity_radius: float
    states: tuple[ExtractionState, ...]
    events: tuple[ExtractionEvent, ...]
    status: ExtractionStatus
    message: str
    release_travel: float | None
    #: The rest on the corners a path ``from_corners`` starts from (None where there is none, or not asked for).
    corner_rest: CornerRest | None = None

    UNITS = {"travel": "hook displacement / R", "force": "hook pull R^2/B (both halves)",
             "normal": "the end contact's normal force R^2/B", "ratio": "tangential / normal at the end contact",
             "energy": "bending energy, both halves, B/R"}

    @property
    def success(self) -> bool:
        """False where the model could not start or go on (``not_modelled``, ``failed``); a release, a snap or a
        shell still held at the travel limit is a result."""
        return self.status not in (ExtractionStatus.NOT_MODELLED, ExtractionStatus.FAILED)

    def columns(self) -> dict[str, np.ndarray]:
        s = self.states
        return {"travel": self.travel, "force": self.force, "normal": np.array([x.normal for x in s]),
                "ratio": np.array([x.ratio for x in s]), "energy": np.array([x.energy for x in s])}

    @property
    def travel(self) -> np.ndarray:
        return np.array([s.travel for s in self.states])

    @property
    def force(self) -> np.ndarray:
        return np.array([s.hook_force for s in self.states])

    @property
    def peak(self) -> tuple[float | None, float | None]:
        """The largest pull and the travel where it is (None, None for a path that could not start)."""
        if not self.states:
            return None, None
        k = int(np.argmax(self.force))
        return float(self.force[k]), float(self.travel[k])

    @property
    def vertex_travel(self) -> float | None:
        """The hook's travel where a tip first reaches its corner (the ``vertex`` event; None if none does)."""
        return next((event.travel for event in self.events if event.kind == "vertex"), None)

    @property
    def work(self) -> float:
        """∫ H dy₀ along the path (B/R)."""
        force, travel = self.force, self.travel
        return float(np.sum(0.5 * (force[1:] + force[:-1]) * np.diff(travel)))

    @property
    def dissipated(self) -> float:
        """Friction's work, both halves: μ_k N times the slide (ρ |Δα| on the wall, |Δs_c| at the corner)."""
        mu = self.friction.mu_e * (self.friction.kinetic_ratio or 1.0)
        total = 0.0
        for before, after in zip(self.states[:-1], self.states[1:]):
            if after.y0 == before.y0:
                continue   # a jump (``snap_loss``)
            # a step slides on the wall or over the corner if it begins or ends sliding there (a step that ends on
            # the vertex slid up the wall to it; one that leaves the vertex slid over the corner from it)
            sliding = {s.end.reach for s in (before, after) if s.end.sign != 0}
            slide = 0.0
            if Reach.WALL in sliding:
                slide += self.cavity_radius * abs(after.wall_angle - before.wall_angle)
            if Reach.CORNER in sliding:
                slide += abs(after.length - before.length)
            total += mu * 0.5 * (before.normal + after.normal) * slide
        return 2.0 * total

    @property
    def snap_loss(self) -> float:
        """The bending energy the shell gives up in its jumps (a snap at one hook height: the hook does no work
        there), both halves: what friction and the motion take during the jump, which no equilibrium path
        follows."""
        return float(sum(before.energy - after.energy for before, after in zip(self.states[:-1], self.states[1:])
                         if after.y0 == before.y0))

    @property
    def unaccounted(self) -> float:
        """The hook's work less the bending energy gained, friction's work along the path and the jumps' loss:
        zero on an equilibrium path up to its discretisation."""
        if not self.states:
            return 0.0
        return self.work - (self.states[-1].energy - self.states[0].energy) - self.dissipated - self.snap_loss

    def summary(self, *, curve: bool = False) -> dict:
        """Its peak, how it ended, its energy and events; with ``curve``, the hook's travel and force too."""
        peak_force, peak_travel = self.peak
        arrays = {"travel": self.travel.tolist(), "hook_force": self.force.tolist()} if curve else {}
        rest = self.states[0].y0 if self.states else None
        return arrays | {"peak_force": peak_force, "peak_travel": peak_travel, "rest_height": rest,
                         "status": self.status.value,
                "message": self.message, "release_travel": self.release_travel, "work": self.work,
                "dissipated": self.dissipated, "snap_loss": self.snap_loss, "unaccounted": self.unaccounted,
                "events": [e.to_dict() for e in self.events],
                "units": {"force": "F_y R^2/B, up on the shell", "travel": "R, the hook above the shell's rest",
                          "rest_height": "R, the middle below the corners where the hook takes hold",
                          "work": "B/R"}}

    def lock(self, **options):
        """The lock a tip left behind at this path's snap comes to (``lock.follow_lock``: ``held_angle``,
        ``travel_max``, ``step``)."""
        # here: the lock builds on this module
        from .lock import follow_lock

        return follow_lock(self.opening, self.friction, path=self, cavity_radius=self.cavity_radius, **options)

    def to_dict(self) -> dict:
        s = self.states
        return self.summary() | {
            "travel": [x.travel for x in s], "hook_force": [x.hook_force for x in s],
            "contact": [x.end.name for x in s], "s_end": [x.length for x in s], "normal": [x.normal for x in s],
            "ratio": [x.ratio for x in s], "energy": [x.energy for x in s], "residual": [x.residual for x in s]}

    def __repr__(self) -> str:
        peak_force, peak_travel = self.peak
        peak = "no peak" if peak_force is None else f"peak {peak_force:.4g} B/R² at travel {peak_travel:.4g} R"
        return (f"ExtractionPath(phi={self.opening.phi / math.pi:.4g}π, psi={self.opening.psi / math.pi:.4g}π, "
                f"mu_e={self.friction.mu_e:g}, status={self.status.value!r}, {peak}, {len(self.states)} states, "
                f"{len(self.events)} events)")


__all__ = ["ExtractionEvent", "ExtractionPath", "ExtractionState", "ExtractionStatus"]
