"""The theory at one run's parameters, computed in one place for every output (summary, figures, sweeps)."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from ..scenario import MODE_OF_SLIP, ContactKind, Direction, Friction, Mode, Opening, Slip
from ..theory.elastica import ElasticaPath, PathStatus, follow_path
from ..theory.linear import LinearPrediction, predict
from ..theory.onset import SlipOnset, find_slip_onset
from ..theory.quasistatic import QuasiStaticPath, QuasiStaticStatus, follow_quasistatic
from ..theory.quasistatic.extraction import follow_extraction
from ..theory.quasistatic.insertion import insertion_theory
from ..theory.quasistatic.system import ContactOffsets
from ..theory.thick import predict_thick, thick_elastica

#: Points of the quasi-static path stored with every run (Δε = eps_max / 60).
QUASISTATIC_POINTS = 61
#: ... and with a run until the snap, whose path goes to the plate (Δε ≈ 0.006: the insertion's peak to 3e-4,
#: its energy balance to 1e-3 of the work, tests/test_insertion_theory.py).
INSERTION_POINTS = 121


def _finite(x: float | None) -> float | None:
    return float(x) if x is not None and math.isfinite(x) else None


def quasistatic_record(path: QuasiStaticPath) -> dict:
    """What a run keeps of the quasi-static path: its curve, its events and how it ended."""
    offsets = getattr(path, "offsets", ContactOffsets())   # the arch's paths are thin
    return {"eps": path.eps.tolist(), "force": path.force.tolist(), "events": [e.to_dict() for e in path.events],
            "status": path.status.value, "message": path.message} | offsets.record()


#: ``TheoryAtPoint.from_parts``'s default: find the first slip on the elastica path given.
FIND_ON_PATH = object()


def _pinned(opening: Opening, friction: Friction, eps_max: float, offsets: ContactOffsets):
    """The linear theory, the pinned elastica and its first slip for the run's strip: the paper's thin theory, or
    with the contacts on the strip's surface (``theory.thick``)."""
    if offsets == ContactOffsets():
        path = follow_path(opening, eps_max)
        return predict(opening.psi, opening.phi, friction.mu_i, friction.mu_e), path, find_slip_onset(
            path, friction.mu_i, friction.mu_e)
    pinned = thick_elastica(opening, friction, eps_max, offsets)
    return predict_thick(opening, friction.mu_i, friction.mu_e, offsets), pinned.path, pinned.onset


@dataclass(frozen=True)
class TheoryAtPoint:
    """What the linear theory, the pinned elastica and the quasi-static path say at one point.

    ``elastica_mode`` is the mode the elastica's first slip up to ``eps_max`` starts
    (``MODE_OF_SLIP``): pinning if nothing slips, None where the path could not be followed.
    ``quasistatic`` is the quasi-static path with sliding contacts (``quasistatic_record``);
    ``quasistatic_mode`` the mode of its first event.  ``insertion`` (a run until the snap) is what that
    path, followed to the plate, says of the insertion (``InsertionTheory.to_dict``); ``extraction`` (a run
    until extract) the pull-out's quasi-static path (``ExtractionPath.summary``).
    """

    linear_mode: str
    linear_slip: str | None
    eta_i: float
    eta_e: float
    force_slope: float            # dF/dε of the linear theory (F_y R²/B)
    elastica_eps_first_slip: float | None
    elastica_slip: str | None
    elastica_status: str
    quasistatic: dict | None = None
    #: the pinned elastica: the thin strip's, or the pinned quasi-static path of a strip with its thickness
    path: ElasticaPath | QuasiStaticPath | None = field(default=None, repr=False, compare=False)
    insertion: dict | None = None
    extraction: dict | None = None
    #: the strip's offsets in the linear theory and the elastica (``ContactOffsets``); None: the paper's thin theory
    #: (as in every record written before the theory had the strip's thickness)
    offsets: dict | None = None

    @classmethod
    def of(cls, opening: Opening, friction: Friction, eps_max: float, *, sliding: bool = True,
           insertion_eps: float | None = None, cavity_radius: float | None = None,
           whole: Friction | None = None, offset: float = 0.0, arch: bool = False,
           offsets: ContactOffsets = ContactOffsets(), quasistatic: QuasiStaticPath | None = None) -> "TheoryAtPoint":
        """The theories to ``eps_max``; with ``insertion_eps``, the quasi-static path to there instead, and its
        insertion; with ``cavity_radius`` too, the pull-out's path from that cavity; with ``whole`` (per-side
        friction, or an ``offset``), the whole shell's quasi-static path with it; ``arch``: the single-point arch's
        linear theory and elastica (``arch_path``: the hole's at three small Ψ, extrapolated to Ψ = 0) and the whole
        arch's quasi-static path (``whole_arch``); ``offsets``: the strip's thickness
        and the pins' radius in the linear theory, the pinned elastica and the half shell's quasi-static paths
        (``theory.thick``) and the whole shell's path (the arch's and the pull-out's paths are thin); ``quasistatic``: the half
        shell's path to ``eps_max`` where the caller has followed it already (at any spacing), used instead of
        following it again."""
        if arch:
            from ..theory.arch_path import follow_arch_elastica
            from ..theory.quasistatic.whole_arch import follow_whole_arch

            # the crown's pin is a point: its ratio at Ψ → 0 (the hole's corner force over a vanishing segment) is no
            # condition of the arch's; the crown holds
            linear = predict(opening.psi, opening.phi, friction.mu_i, math.inf)

            # past the first slip, the whole arch: its crown free to turn (the antisymmetric mode), its ends each on
            # their own
            sliding_path = (follow_whole_arch(opening, whole or friction, eps_max, points=QUASISTATIC_POINTS)
                            if sliding or whole is not None else None)
            path, onset = follow_arch_elastica(opening, eps_max, mu=friction.mu_i)
            return cls.from_parts(linear, path, friction, sliding_path, onset=onset)
        linear, path, onset = _pinned(opening, friction, eps_max, offsets)
        strip = offsets.record().get("offsets")
        if insertion_eps is not None:
            sliding_path = follow_quasistatic(opening, friction, insertion_eps, points=INSERTION_POINTS, offsets=offsets)
            theory = dataclasses.replace(cls.from_parts(linear, path, friction, sliding_path, insertion=True, onset=onset),
                                         offsets=strip)
            if cavity_radius is None:
                return theory
            return dataclasses.replace(theory, extraction=_extraction_theory(opening, friction.pulling, cavity_radius))
        sliding_path = quasistatic if quasistatic is not None else (
            follow_quasistatic(opening, friction, eps_max, points=QUASISTATIC_POINTS, offsets=offsets) if sliding else None)
        if whole is not None:   # per-side friction: the whole shell's path, each contact on its own
            from ..theory.quasistatic.whole import follow_whole

            sliding_path = follow_whole(opening, whole, eps_max, points=QUASISTATIC_POINTS, offset=offset,
                                        offsets=offsets)
        return dataclasses.replace(cls.from_parts(linear, path, friction, sliding_path, onset=onset), offsets=strip)

    @classmethod
    def from_parts(cls, linear: LinearPrediction, path: ElasticaPath, friction: Friction,
                   sliding: QuasiStaticPath | None = None, *, insertion: bool = False,
                   onset: SlipOnset | None | object = FIND_ON_PATH) -> "TheoryAtPoint":
        """``onset``: the path's first slip where the caller found it (the arch's, extrapolated; None: no slip);
        by default it is found on ``path``."""
        if onset is FIND_ON_PATH:
            onset = find_slip_onset(path, friction.mu_i, friction.mu_e)
        return cls(
            linear.mode.value, linear.slip.value if linear.slip else None,
            float(linear.eta_i), float(linear.eta_e), float(linear.force_slope),
            None if onset is None else _finite(onset.eps), None if onset is None else onset.slip.value,
            path.status.value, None if sliding is None else quasistatic_record(sliding), path,
            insertion_theory(sliding).to_dict() if insertion and sliding is not None else None,
        )

    @property
    def elastica_mode(self) -> Mode | None:
        if self.elastica_slip is not None:
            return MODE_OF_SLIP[Slip(self.elastica_slip)]
        return Mode.PINNING if self.elastica_status == PathStatus.COMPLETE.value else None

    @property
    def quasistatic_mode(self) -> Mode | None:
        """The mode of the quasi-static path's first slip; pinning if nothing slips; None if unresolved (or a snap)."""
        if self.quasistatic is None:
            return None
        # an offset shell's far corner touching, or an end turning onto the indenter, is not a mode: the first slip or
        # snap after it is
        events = [e for e in self.quasistatic["events"] if e["kind"] not in ("touch", "roll")]
        slips = [e for e in events if e["kind"] == "slip"]
        if events and events[0]["kind"] != "slip":
            return None
        if slips:   # the half shell's contacts are "tip", "edge"; the whole shell's "tip-left" ... "edge-right"
            kind = ContactKind(slips[0]["contact"].split("-")[0])
            return MODE_OF_SLIP[Slip.of(kind, Direction(slips[0]["direction"]))]
        return Mode.PINNING if self.quasistatic["status"] == QuasiStaticStatus.COMPLETE.value else None

    def to_dict(self) -> dict:
        return {k: v for k, v in self.__dict__.items() if k != "path"}

    @classmethod
    def from_dict(cls, record: dict) -> "TheoryAtPoint":
        return cls(**record)


#: The spacing (R of the hook's travel) at which the pull-out's path is resampled for its filtered peak: the
#: simulated record's (0.0021 R at the default speed and record spacing).
RESAMPLING = 0.002


def _extraction_theory(opening: Opening, friction: Friction, cavity_radius: float) -> dict:
    """``theory.extraction``: the pull-out's path from the natural rest in the cavity, and under ``from_corners`` the
    path from the rest on the corners (``corner_rest``: where the corners' friction can hold the squeezed shell,
    a snap-in may leave it there), with that rest and the friction it needs; under ``lock`` the lock a tip left
    behind at the path's snap over the corners comes to (``theory.quasistatic.lock``: a slow pull-out's)."""
    pulled = follow_extraction(opening, friction, cavity_radius=cavity_radius)
    corners = follow_extraction(opening, friction, cavity_radius=cavity_radius, from_corners=True)
    rest = corners.corner_rest
    return pulled.summary(curve=True) | _filtered_peak(pulled) | {
        "from_corners": corners.summary(curve=True) | _filtered_peak(corners)
        | {"corner_rest": None if rest is None else rest.to_dict()},
        "lock": pulled.lock().summary(curve=True)}


def _filtered_peak(path) -> dict:
    """The path's force under the filter of the simulated extraction's smoothed peak (``EXTRACTION_SMOOTHING``):
    where the path's peak is a cusp (the tip leaving the wall for the corner, at the vertex), the filter cuts
    it as it cuts the record's, and this is the number the simulated smoothed peak compares with."""
    import numpy as np

    from .insertion import EXTRACTION_SMOOTHING, hann_smoothed

    if len(path.states) < 2:
        return {"smoothed_peak_force": None, "smoothed_peak_travel": None}
    travel = np.arange(0.0, float(path.travel[-1]) + 0.5 * RESAMPLING, RESAMPLING)
    force = hann_smoothed(travel, np.interp(travel, path.travel, path.force), EXTRACTION_SMOOTHING)
    k = int(np.nanargmax(force))
    return {"smoothed_peak_force": float(force[k]), "smoothed_peak_travel": float(travel[k])}

