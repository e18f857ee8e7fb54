"""The single-point arch's nonlinear paths (issue 25, part 2): the hole's paths extrapolated to a closed mouth.

The arch is the hole problem at Ψ → 0 (``arch``), but the half shell's collocation cannot follow Ψ itself to 0: its
corner segment [0, Ψ] shrinks and Newton's method fails now and then below Ψ̃ ≈ 0.01.  The paths are smooth in Ψ,
so they are followed at three small Ψ̃ (``ARCH_THEORY_PSI``) on one ε grid and every number of every state is
extrapolated to Ψ = 0 by the quadratic through them (Lagrange's weights at 0).  Checked on the linear theory,
whose Ψ → 0 limit is known: the same extrapolation of its force slope is within 4e-4 of it at Φ̃ 0.6–0.9 and 5e-3
at the shallow Φ̃ = 0.3 (tests/test_arch_point.py).

Near a slip the three paths slip at ε a little apart (O(Ψ)): states there mix a slipped and a held shell, and the
events' ε are extrapolated instead.  Paths whose events differ in kind or order are not extrapolated: the result
says so (status ``not_converged``).
"""

from __future__ import annotations

import dataclasses
import math
from typing import TypeVar

import numpy as np

from ..scenario import Friction, Opening

#: The three mouths (Ψ/π) the extrapolation uses: as small as the half shell's solvers follow reliably.
ARCH_THEORY_PSI = (0.01, 0.015, 0.02)

Path = TypeVar("Path")


def _weights(nodes=ARCH_THEORY_PSI) -> np.ndarray:
    """Lagrange's weights of the quadratic through ``nodes`` at 0."""
    x = np.asarray(nodes, dtype=float)
    return np.array([np.prod([-x[j] / (x[k] - x[j]) for j in range(len(x)) if j != k]) for k in range(len(x))])


def _extrapolated_state(states: list, weights: np.ndarray):
    """A state whose every float is the weighted sum of the states' (the rest, e.g. contact states, the first's)."""
    first = states[0]
    changes = {}
    for f in dataclasses.fields(first):
        values = [getattr(s, f.name) for s in states]
        if all(isinstance(v, float) for v in values):
            changes[f.name] = float(np.dot(weights, values))
    return dataclasses.replace(first, **changes)


def extrapolate(paths: list[Path], opening: Opening, grid: np.ndarray) -> Path:
    """The paths (at ``ARCH_THEORY_PSI``) at Ψ = 0 on ``grid`` (the ε they were followed on; the states a path added
    between them, refining a step, are left out), as one path of the same kind at ``opening``.  It ends where the
    first of them ended, with that one's status and message."""
    weights = _weights()
    by_eps = [{round(float(state.eps), 12): state for state in p.states} for p in paths]
    states = []
    for eps in grid:
        found = [index.get(round(float(eps), 12)) for index in by_eps]
        if any(state is None for state in found):
            break
        states.append(_extrapolated_state(found, weights))
    first_end = min(paths, key=lambda p: p.states[-1].eps)
    changes: dict = {"opening": opening, "states": tuple(states), "status": first_end.status, "message": first_end.message}
    events = [getattr(p, "events", None) for p in paths]
    if events[0] is not None:
        kept = [[e for e in found if e.contact is not None] for found in events]   # slips and sticks, not the end
        if len({tuple((e.contact, e.kind, e.direction) for e in found) for found in kept}) > 1:
            return dataclasses.replace(paths[0], **changes | {"status": type(paths[0].status)("not_converged"), "message": (
                "the hole's paths at Ψ/π = " + ", ".join(f"{x:g}" for x in ARCH_THEORY_PSI)
                + " have different events: not extrapolated to the arch")})
        changes["events"] = _extrapolated_events(kept, weights) + _end_events(paths, first_end, weights, changes)
    return dataclasses.replace(paths[0], **changes)


def _extrapolated_events(trios: list[list], weights: np.ndarray) -> tuple:
    return tuple(dataclasses.replace(trio[0], eps=float(np.dot(weights, [e.eps for e in trio]))) for trio in zip(*trios))


def _end_events(paths: list, first_end, weights: np.ndarray, changes: dict) -> tuple:
    """The paths' end (a snap, a lost contact): where all three end alike, its ε at a closed mouth, extrapolated as
    the slips' are (the states stop at the first path's end, which comes O(Ψ) early); else the first's end."""
    ends = [[e for e in p.events if e.contact is None] for p in paths]
    alike = len({p.status for p in paths}) == 1 and len({tuple(e.kind for e in found) for found in ends}) == 1
    if not alike:   # e.g. one path passes where the others stop: the arch's end is not known
        changes["status"] = type(first_end.status)("not_converged")
        changes["message"] = ("the hole's paths at Ψ/π = " + ", ".join(f"{x:g}" for x in ARCH_THEORY_PSI) + " end "
                              "differently (" + "; ".join(p.message for p in paths) + "): the arch's path is known to "
                              f"eps = {changes['states'][-1].eps:.4g}")
        return ()
    if not ends[0]:
        return ()
    extrapolated = _extrapolated_events(ends, weights)
    at = ", ".join(f"{e.eps:.4g}" for e in (found[-1] for found in ends))
    changes["message"] = (f"{first_end.message}; the hole's paths at Ψ/π = "
                          + ", ".join(f"{x:g}" for x in ARCH_THEORY_PSI)
                          + f" end so at eps = {at}: at a closed mouth at eps = {extrapolated[-1].eps:.4g} (extrapolated)")
    return extrapolated


def _openings(phi_over_pi: float) -> list[Opening]:
    return [Opening.from_over_pi(phi_over_pi, psi, warn=False) for psi in ARCH_THEORY_PSI]


def follow_arch_quasistatic(opening: Opening, friction: Friction, eps_max: float, *, points: int = 61):
    """The single-point arch's quasi-static path (ends held or sliding on the substrate with ``friction.mu_i``)."""
    from .quasistatic import follow_quasistatic

    paths = [follow_quasistatic(o, friction, eps_max, points=points, corner_held=True)
             for o in _openings(opening.phi_over_pi)]
    return extrapolate(paths, opening, np.linspace(0.0, eps_max, points))


def follow_arch_elastica(opening: Opening, eps_max: float, *, points: int = 31, mu: float | None = None):
    """The single-point arch's pinned elastica (its ends held); with ``mu`` (the ends' friction), also its first
    slip: ``(path, onset)``, the onset None where nothing slips or the three paths' first slips differ in kind."""
    from .elastica import follow_path

    paths = [follow_path(o, eps_max, points=points) for o in _openings(opening.phi_over_pi)]
    path = extrapolate(paths, opening, np.linspace(0.0, eps_max, points))
    return path if mu is None else (path, _extrapolated_onset(paths, mu))


def _extrapolated_onset(paths: list, mu: float):
    """The first slip of each path, refined on that path (Brent), and its ε extrapolated to Ψ = 0.  The crown's pin
    is a point: its ratio at Ψ → 0 is no condition of the arch's (μ_e = ∞), only the ends slip."""
    from .onset import SlipOnset, find_slip_onset

    onsets = [find_slip_onset(p, mu, math.inf) for p in paths]
    if any(o is None for o in onsets) or len({o.slip for o in onsets}) > 1:
        return None
    weights = _weights()
    return SlipOnset(float(np.dot(weights, [o.eps for o in onsets])), onsets[0].slip,
                     _extrapolated_state([o.state for o in onsets], weights))


__all__ = ["ARCH_THEORY_PSI", "extrapolate", "follow_arch_elastica", "follow_arch_quasistatic"]
