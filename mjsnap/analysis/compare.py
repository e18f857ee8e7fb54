"""Simulation modes beside the theory, point by point: confusion matrices, agreement, disagreements.

Three references for each simulated point:
- ``linear``: the paper's rule on the linear theory (folding, pinning, unfolding), recomputed
  here from (Φ̃, Ψ̃, μ_i, μ_e);
- ``linear_extended``: the same, but a point the rule calls pinning whose corner would need
  |η_e| > μ_e against sliding *out* of the hole is ``edge-outward`` (the paper's model
  assumes that slip away; the simulator has it);
- ``elastica``: the first slip along the nonlinear elastica up to the run's ε_max, from the
  run's theory, of the run's own strip (``theory.thick``: thin for records written before it;
  ``unresolved`` where the elastica could not be followed);
- ``quasistatic``: the first event of the quasi-static path with sliding contacts.

Beside them, ``observable``: the simulated mode as the paper's experiments could see it, by
the tips (a corner sliding out of the hole while the tips hold looks like pinning), against
the paper's rule; the corner's slide is reported beside it (``evidence``).

``compare`` takes RunResults: fresh ones, or the ones ``io.sweepdb.results`` reads back.

A point is *near a boundary* when its distance in the (Ψ̃, Φ̃) plane to a line of the linear
theory (η_i = ±μ_i, η_e = ±μ_e) is below ``near``; agreement is given with and without them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Iterable

import numpy as np

from ..scenario import MODE_OF_SLIP, PAPER_PHI_RANGE, PAPER_PSI_RANGE, Mode, Slip
from ..theory.linear import predict
from ..theory.phase import LinearPhaseMap, linear_phase_map, phase_boundaries
from .result import RunResult

#: Columns of the confusion matrices: the modes, plus what a run or a theory can give instead of one.
DIVERGED, UNRESOLVED = "diverged", "unresolved"
LINEAR_MODES = tuple(m.value for m in (Mode.FOLDING, Mode.PINNING, Mode.UNFOLDING))
EXTENDED_MODES = tuple(m.value for m in Mode)
SIM_MODES = EXTENDED_MODES + (DIVERGED,)
ELASTICA_MODES = EXTENDED_MODES + (UNRESOLVED,)
#: Resolution of the linear map whose contours give the boundaries (over the unit square of angles/π).
_BOUNDARY_GRID = 401


@dataclass(frozen=True)
class PointComparison:
    phi: float
    psi: float
    mu_i: float
    mu_e: float
    sim: str
    linear: str
    linear_extended: str
    elastica: str
    quasistatic: str
    observable: str
    boundary_distance: float
    nearest_boundary: str
    evidence: dict = field(compare=False)

    def to_dict(self) -> dict:
        return dict(self.__dict__)


@dataclass(frozen=True)
class Confusion:
    """Counts of (simulated mode, theory mode) over the points."""

    rows: tuple[str, ...]
    columns: tuple[str, ...]
    counts: tuple[tuple[int, ...], ...]

    @classmethod
    def of(cls, pairs: list[tuple[str, str]], rows: tuple[str, ...], columns: tuple[str, ...]) -> "Confusion":
        table = np.zeros((len(rows), len(columns)), dtype=int)
        for sim, theory in pairs:
            table[rows.index(sim), columns.index(theory)] += 1
        return cls(rows, columns, tuple(tuple(int(v) for v in r) for r in table))

    def to_dict(self) -> dict:
        return {"simulation_modes": list(self.rows), "theory_modes": list(self.columns),
                "counts": [list(r) for r in self.counts]}


@dataclass(frozen=True)
class Agreement:
    agree: int
    compared: int       # points with a mode on both sides

    @property
    def fraction(self) -> float | None:
        return self.agree / self.compared if self.compared else None

    def to_dict(self) -> dict:
        return {"agree": self.agree, "compared": self.compared, "fraction": self.fraction}

    def text(self) -> str:
        return "n/a" if self.fraction is None else f"{100 * self.fraction:.0f} % ({self.agree}/{self.compared})"


def _agreement(points: list[PointComparison], theory: str, exclude: tuple[str, ...], sim: str = "sim") -> Agreement:
    usable = [p for p in points if p.sim != DIVERGED and getattr(p, theory) not in exclude]
    return Agreement(sum(getattr(p, sim) == getattr(p, theory) for p in usable), len(usable))


@dataclass(frozen=True)
class Comparison:
    points: tuple[PointComparison, ...]
    near: float
    linear: Confusion
    linear_extended: Confusion
    elastica: Confusion
    quasistatic: Confusion
    observable: Confusion
    agreement: dict          # theory name -> {"all": Agreement, "away_from_boundaries": Agreement}

    @property
    def disagreements(self) -> tuple[PointComparison, ...]:
        """Points whose simulated mode differs from the paper's rule (diverged points included)."""
        return tuple(p for p in self.points if p.sim != p.linear)

    def __repr__(self) -> str:
        agreement = ", ".join(f"{name} {v['all'].text()}" for name, v in self.agreement.items())
        return f"Comparison({len(self.points)} points; agreement with the simulation: {agreement})"

    def to_dict(self) -> dict:
        return {
            "point_count": len(self.points), "near_boundary_distance": self.near,
            "near_boundary_points": sum(p.boundary_distance < self.near for p in self.points),
            "diverged": sum(p.sim == DIVERGED for p in self.points),
            "confusion": {"linear": self.linear.to_dict(), "linear_extended": self.linear_extended.to_dict(),
                          "elastica": self.elastica.to_dict(), "quasistatic": self.quasistatic.to_dict(),
                          "observable": self.observable.to_dict()},
            "agreement": {name: {k: a.to_dict() for k, a in v.items()} for name, v in self.agreement.items()},
            "disagreements": [p.to_dict() for p in self.disagreements],
            "points": [p.to_dict() for p in self.points],
        }


def sim_mode(result: RunResult) -> str:
    return result.mode.value if result.mode is not None else DIVERGED


def elastica_mode(result: RunResult) -> str:
    mode = result.theory.elastica_mode
    return UNRESOLVED if mode is None else mode.value


def quasistatic_mode(result: RunResult) -> str:
    mode = result.theory.quasistatic_mode
    return UNRESOLVED if mode is None else mode.value


def observable_mode(result: RunResult) -> str:
    """The mode by the tips, as the paper's experiments classified: corner slides out of the hole are set aside."""
    if result.mode is None:
        return DIVERGED
    seen = [e for e in result.events if e.slip is not Slip.EDGE_OUTWARD]
    return MODE_OF_SLIP[seen[0].slip].value if seen else Mode.PINNING.value


def linear_modes(phi: float, psi: float, mu_i: float, mu_e: float) -> tuple[str, str]:
    """The paper's rule, and the rule with corner slip out of the hole as its own outcome."""
    prediction = predict(math.pi * psi, math.pi * phi, mu_i, mu_e)
    mode = prediction.mode.value
    extended = Mode.EDGE_OUTWARD.value if mode == Mode.PINNING.value and prediction.slip is Slip.EDGE_OUTWARD else mode
    return mode, extended


def boundary_map(mu_i: float, mu_e: float) -> LinearPhaseMap:
    axis = np.linspace(0.005, 0.995, _BOUNDARY_GRID)
    return linear_phase_map(axis, axis, mu_i, mu_e)


def _distance_to_lines(point: np.ndarray, lines: tuple[np.ndarray, ...]) -> float:
    best = math.inf
    for line in lines:
        if len(line) < 2:
            continue
        a, b = line[:-1], line[1:]
        ab = b - a
        t = np.clip(np.einsum("ij,ij->i", point - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-30), 0, 1)
        best = min(best, float(np.min(np.hypot(*(a + t[:, None] * ab - point).T))))
    return best


def nearest_boundary(psi: float, phi: float, phase_map: LinearPhaseMap) -> tuple[float, str]:
    """Distance in the (Ψ̃, Φ̃) plane to the nearest linear boundary line, and its name."""
    point = np.array([psi, phi])
    distances = [(_distance_to_lines(point, b.lines), b.name) for b in phase_boundaries(phase_map)]
    return min(distances)


def _evidence(result: RunResult) -> dict:
    first = result.first_event
    return {"reason": result.classification.reason, "status": result.status.value, "message": result.message,
            "first_slip": None if first is None else f"{first.contact} {first.direction} at eps {first.eps_text}",
            "slip_events": [e.to_dict() for e in result.events],
            "reverse_corner_slip": result.classification.reverse_corner_slip,
            "eta_i": result.theory.eta_i, "eta_e": result.theory.eta_e}


def compare(results: Iterable[RunResult], near: float = 0.02) -> Comparison:
    """Compare every run's simulated mode with the three theory references."""
    maps: dict[tuple[float, float], LinearPhaseMap] = {}
    points = []
    for result in results:
        # before any slip the pinned shell is symmetric whatever the friction: the weaker side slips first
        op, fr = result.params.opening, result.params.friction.weakest
        friction = (fr.mu_i, fr.mu_e)
        if friction not in maps:
            maps[friction] = boundary_map(*friction)
        phi, psi = op.phi_over_pi, op.psi_over_pi
        linear, extended = linear_modes(phi, psi, *friction)
        distance, name = nearest_boundary(psi, phi, maps[friction])
        points.append(PointComparison(phi, psi, *friction, sim_mode(result), linear, extended,
                                      elastica_mode(result), quasistatic_mode(result), observable_mode(result),
                                      distance, name, _evidence(result)))
    far = [p for p in points if p.boundary_distance >= near]
    agreement = {}
    for theory, exclude in (("linear", ()), ("linear_extended", ()), ("elastica", (UNRESOLVED,)),
                            ("quasistatic", (UNRESOLVED,))):
        agreement[theory] = {"all": _agreement(points, theory, exclude),
                             "away_from_boundaries": _agreement(far, theory, exclude)}
    agreement["observable"] = {"all": _agreement(points, "linear", (), sim="observable"),
                               "away_from_boundaries": _agreement(far, "linear", (), sim="observable")}
    return Comparison(
        tuple(points), near,
        Confusion.of([(p.sim, p.linear) for p in points], SIM_MODES, LINEAR_MODES),
        Confusion.of([(p.sim, p.linear_extended) for p in points], SIM_MODES, EXTENDED_MODES),
        Confusion.of([(p.sim, p.elastica) for p in points], SIM_MODES, ELASTICA_MODES),
        Confusion.of([(p.sim, p.quasistatic) for p in points], SIM_MODES, ELASTICA_MODES),
        Confusion.of([(p.observable, p.linear) for p in points], SIM_MODES, LINEAR_MODES),
        agreement,
    )


def phase_panels(points) -> list[tuple[LinearPhaseMap, list[PointComparison]]]:
    """One (linear phase map, points) panel per friction pair, over the paper's range widened to hold the points."""
    points = list(points)
    psi = np.linspace(min([PAPER_PSI_RANGE[0]] + [p.psi for p in points]) - 0.01,
                      max([PAPER_PSI_RANGE[1]] + [p.psi for p in points]) + 0.01, 201)
    phi = np.linspace(min([PAPER_PHI_RANGE[0]] + [p.phi for p in points]) - 0.01,
                      max([PAPER_PHI_RANGE[1]] + [p.phi for p in points]) + 0.01, 201)
    frictions = sorted({(p.mu_i, p.mu_e) for p in points})
    return [(linear_phase_map(psi, phi, *f), [p for p in points if (p.mu_i, p.mu_e) == f]) for f in frictions]


def format_confusion_rows(confusion: Confusion) -> list[str]:
    """A plain-text table of a confusion matrix; simulated modes that never occur are left out."""
    width = max(len(r) for r in confusion.rows) + 2
    lines = [" " * width + "".join(f"{c:>14}" for c in confusion.columns)]
    for name, counts in zip(confusion.rows, confusion.counts):
        if any(counts):
            lines.append(f"{name:<{width}}" + "".join(f"{v:>14}" for v in counts))
    return lines
