"""The insertion in quasi-static theory (issue 24, part 2): what the quasi-static path says of pushing a shell
through the mouth, read off the path itself.

The path is followed in ε until it ends: at the depth asked (``reached``), at a limit point (``snap``: no
equilibrium follows, the shell jumps), or where a contact force would turn tensile: the indenter's
(``indenter_lost``: the shell needs no push any more and goes in by itself, the snap-in of a snap-fit) or
a corner's (``corner_lost``).  Units: forces F_y R²/B (both tips), ε and travel in R, work and energies in
B/R (both halves of the shell).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np

from .path import QuasiStaticPath, QuasiStaticStatus

#: F below this fraction of its peak is the indenter no longer pushing the shell in: the path's ``release_eps``
#: and the simulation's (``analysis.insertion.release_eps``) are read by this one criterion.
RELEASE_FRACTION = 0.02
#: How far in ε F must stay below RELEASE_FRACTION of its peak for the shell to count as let go.
RELEASE_HOLD = 0.02


class InsertionEnd(enum.StrEnum):
    REACHED = "reached"
    SNAP = "snap"
    INDENTER_LOST = "indenter_lost"
    CORNER_LOST = "corner_lost"
    NOT_CONVERGED = "not_converged"


@dataclass(frozen=True)
class InsertionTheory:
    """The quasi-static insertion: its peak force and where, how and where it ends, and the energy to there.

    ``work`` is ∫ F dε along the path (the indenter's work), ``elastic`` the bending energy at the end and
    ``dissipated`` what friction took: μ f_n times the slide, summed over the sliding contacts (the kinetic
    coefficient while they slide).  The path is an equilibrium path, so work = elastic + dissipated up to
    its discretisation (``unaccounted``).  ``end_eps`` is where the lost contact's force crosses zero (linear
    between the path's last two states), else the path's last ε.

    ``release_eps`` is where the indenter lets the shell go by the criterion the simulation's load cell is read
    with: the first ε past the peak from which F stays below ``RELEASE_FRACTION`` of the peak for
    ``RELEASE_HOLD`` (or to the path's end), linear between states; None where F never falls so far (a snap
    above it, or the plate reached while pushing).  Where the indenter is lost, F approaches zero slowly: at
    (0.35, 0.6), μ_e 0.4, kinetic 0.8 it is below 2 % of its peak for the last 0.04–0.05 in ε before
    ``end_eps``, where a simulated F that rings by ±2 % of the peak cannot mark the zero crossing; the release
    is where the two are compared (benchmarks/insertion.py)."""

    peak_force: float
    peak_eps: float
    end: InsertionEnd
    end_eps: float
    work: float
    elastic: float
    dissipated: float
    release_eps: float | None = None

    @property
    def unaccounted(self) -> float:
        return self.work - self.elastic - self.dissipated

    def to_dict(self) -> dict:
        return {"peak_force": self.peak_force, "peak_eps": self.peak_eps, "end": self.end.value,
                "end_eps": self.end_eps, "release_eps": self.release_eps, "work": self.work, "elastic": self.elastic,
                "dissipated": self.dissipated,
                "unaccounted": self.unaccounted,
                "units": {"force": "F_y R^2/B", "eps": "indenter displacement / R", "work": "B/R"}}


def _end(path: QuasiStaticPath) -> InsertionEnd:
    if path.status is QuasiStaticStatus.COMPLETE:
        return InsertionEnd.REACHED
    if path.status is QuasiStaticStatus.SNAPPED:
        return InsertionEnd.SNAP
    if path.status is QuasiStaticStatus.CONTACT_LOST:
        return InsertionEnd.INDENTER_LOST if path.states[-1].f_ly <= 0 else InsertionEnd.CORNER_LOST
    return InsertionEnd.NOT_CONVERGED


def _end_eps(path: QuasiStaticPath, end: InsertionEnd) -> float:
    states = path.states
    if end not in (InsertionEnd.INDENTER_LOST, InsertionEnd.CORNER_LOST) or len(states) < 2:
        return float(states[-1].eps)
    pick = (lambda s: s.f_ly) if end is InsertionEnd.INDENTER_LOST else (lambda s: s.edge_normal)
    before, after = states[-2], states[-1]
    a, b = pick(before), pick(after)
    return float(before.eps + (after.eps - before.eps) * a / (a - b)) if a > 0 >= b else float(after.eps)


def release_eps(eps: np.ndarray, force: np.ndarray, indenter_lost: bool) -> float | None:
    """The first ε past F's peak from which F stays below RELEASE_FRACTION of it for RELEASE_HOLD, linear between
    samples; ``indenter_lost``: F is zero past the last sample (the path lost the indenter there)."""
    eps, force = np.asarray(eps, float), np.asarray(force, float)
    peak = int(np.argmax(force))
    threshold = RELEASE_FRACTION * force[peak]
    low = force < threshold
    for k in range(peak + 1, len(force)):
        if low[k] and not low[k - 1]:
            reach = eps[k] + RELEASE_HOLD
            # past a lost indenter F is zero: a path that ends there holds the release to any depth
            held_to_end = eps[-1] >= reach or indenter_lost
            if held_to_end and low[k:][eps[k:] <= reach].all():
                a, b = force[k - 1] - threshold, force[k] - threshold
                return float(eps[k - 1] + (eps[k] - eps[k - 1]) * a / (a - b))
    return None


def _dissipated(path: QuasiStaticPath) -> float:
    """Friction's work along the path, both halves: μ f_n |slide| at each contact that slides in a step."""
    friction = path.friction
    kinetic = friction.kinetic_ratio or 1.0
    total = 0.0
    for before, after in zip(path.states[:-1], path.states[1:]):
        if after.tip.sliding:
            total += kinetic * friction.mu_i * 0.5 * (before.f_ly + after.f_ly) * abs(after.tip_x - before.tip_x)
        if after.edge.sliding:
            total += kinetic * friction.mu_e * 0.5 * (before.edge_normal + after.edge_normal) * abs(after.s_c - before.s_c)
    return 2.0 * total


def insertion_theory(path: QuasiStaticPath) -> InsertionTheory:
    """The insertion that ``path`` (followed until it ends, e.g. to the plate) describes."""
    eps, force = path.eps, path.force
    k = int(np.argmax(force))
    work = float(np.sum(0.5 * (force[1:] + force[:-1]) * np.diff(eps)))
    end = _end(path)
    return InsertionTheory(float(force[k]), float(eps[k]), end, _end_eps(path, end), work,
                           2.0 * float(path.states[-1].energy), _dissipated(path),
                           release_eps(eps, force, end is InsertionEnd.INDENTER_LOST))
