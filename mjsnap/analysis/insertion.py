"""The insertion record of a run until the snap (issue 16, part 3): what a snap-fit designer reads.

Units: forces F R²/B, indentation ε and travels in R, work and energies in B/R.
- ``peak_force``, ``peak_eps``: the largest indenter force on the way in, and where.  The way in ends at the first
  record in which the indenter does not touch the shell (``insertion_end``): past a snap the indenter has lost the
  shell, and when it catches up it strikes it (at (0.3, 0.6), μ_e 0.2, kinetic 0.8: F is 0 from ε 0.064 to 0.074,
  then one record's band runs to 9 × the path's peak).  That blow is the rig's, not the fit's;
- ``smoothed_peak_force``, ``smoothed_peak_eps``: the same of F averaged over ``SMOOTHING_EPS`` of travel.  The
  shell rings while it slides in (about ±15 % of F at the default speed), and the largest record rides on
  that ringing; the average over 0.02 in ε is what the quasi-static path's peak compares with
  (benchmarks/insertion.py);
- ``release_eps``: where the indenter lets the shell go, the first record past the peak from which F stays below
  ``RELEASE_FRACTION`` of the peak for ``RELEASE_HOLD``: the simulated counterpart of the quasi-static path's
  ``release_eps``, read by the same criterion (None if F never falls so far).  The path's ``end_eps``, where its F
  reaches zero, lies up to 0.05 further on, in a tail where F is within the load cell's ringing of zero;
- ``drop_eps``: where the load cell sees the shell snap, the first record past the way in's peak with F below
  ``DROP_FRACTION`` of it: the simulated counterpart of a quasi-static path that ends in a ``snap`` (a limit point,
  or a contact that can neither hold nor slide), where F falls at once but the indenter keeps pushing;
- ``work``: what the indenter did on the shell over the whole run (in, and back out of the way);
- ``snap_eps``: where the shell snapped in (None if it did not); ``snapped_in``, ``at_rest``;
- ``energy``: the account of the push and the settling (``engines.mujoco.energy``): work = elastic + kinetic +
  friction + contact (the contacts' softness: impacts) + damping + unaccounted (the integrator's error);
- ``extraction``: the hook's pull-out: its peak force and where, its work, whether the shell came out, its own
  energy account (the hook's work and the changes of the energy held),
  ``smoothed_peak_force`` and ``smoothed_peak_travel`` (F under a Hann window of ``EXTRACTION_SMOOTHING`` of the
  hook's travel), ``rest_height`` and ``rest_tilt`` (where the hook took hold: the middle's height, the right tip's
  height less the left's), ``ratio``, the extraction's smoothed peak over the insertion's, and ``free_since``
  (the hook's travel from which a shell it did not lift out touched nothing, up to its travel limit).
"""

from __future__ import annotations

import math

import numpy as np

from ..engines.recording import Curve, Extraction, Insertion
from ..theory.quasistatic.insertion import RELEASE_FRACTION, RELEASE_HOLD


def _number(value) -> float | None:
    value = float(value)
    return value if math.isfinite(value) else None


#: The travel (ε) over which ``smoothed_peak_force`` averages F: longer than the ringing's period at the default
#: speed (about 1.3 time units), short against the insertion's rise (its peak at ε ≈ 0.07–0.2).
SMOOTHING_EPS = 0.02


def _samples(x: np.ndarray, span: float) -> int:
    """How many samples of x (equally spaced) make ``span``; at least one."""
    return max(1, int(round(span / float(np.median(np.diff(x))))))


def smoothed(x: np.ndarray, force: np.ndarray, window: float = SMOOTHING_EPS) -> np.ndarray:
    """F averaged over ``window`` of x centred on each sample (NaN samples left out; NaN where none is left)."""
    force = np.asarray(force, float)
    if len(force) < 2:
        return force.copy()
    count = _samples(x, window) | 1   # odd, so the window is centred
    finite = np.isfinite(force)
    kernel = np.ones(count)
    total = np.convolve(np.where(finite, force, 0.0), kernel, mode="same")
    weight = np.convolve(finite.astype(float), kernel, mode="same")
    return np.divide(total, weight, out=np.full(force.shape, np.nan), where=weight > 0)


def release_eps(eps: np.ndarray, force: np.ndarray) -> float | None:
    """The first ε past the way in's peak from which F stays below RELEASE_FRACTION of it for RELEASE_HOLD: the
    criterion the quasi-static path's ``release_eps`` is read by (``theory.quasistatic.insertion``)."""
    force = np.asarray(force, float)
    finite = np.isfinite(force)
    if finite.sum() < 2:
        return None
    peak = _way_in_peak(force)
    low = np.where(finite, force, np.inf) < RELEASE_FRACTION * force[peak]
    hold = _samples(eps, RELEASE_HOLD)
    for k in range(peak, len(eps) - hold + 1):
        if low[k:k + hold].all():
            return float(eps[k])
    return None


#: F below this fraction of its peak, past the peak, is the snap seen by the load cell (``drop_eps``): the ringing
#: after the first slip swings F by ±15 % of it at the default speed, a snap by more than half.
DROP_FRACTION = 0.5


def insertion_end(force: np.ndarray) -> int:
    """How many records the way in has: up to the first in which the indenter touches the shell not at all (F = 0)
    after it has pressed it, or all of them.  A stick-slip's drop is no end: F falls there (at (0.35, 0.6), μ_e 0.4,
    kinetic 0.8, from 0.274 to 0.047 at the first slip), but the indenter keeps pressing."""
    force = np.asarray(force, float)
    pressed = np.logical_or.accumulate(force > 0.0)
    lost = np.nonzero((force <= 0.0) & np.r_[False, pressed[:-1]])[0]
    return int(lost[0]) if len(lost) else len(force)


def drop_eps(eps: np.ndarray, force: np.ndarray) -> float | None:
    """The first ε past the way in's peak where F is below DROP_FRACTION of it (None if it never falls so far)."""
    force = np.asarray(force, float)
    if not np.isfinite(force).any():
        return None
    peak = _way_in_peak(force)
    below = np.nonzero(force[peak:] < DROP_FRACTION * force[peak])[0]
    return float(eps[peak + below[0]]) if len(below) else None


def _peak_index(force: np.ndarray) -> int:
    return int(np.argmax(np.where(np.isfinite(force), force, -np.inf)))


def _way_in_peak(force: np.ndarray) -> int:
    """The record of the way in's largest F (``insertion_end``)."""
    return _peak_index(force[:insertion_end(force)])


def _peak(x: np.ndarray, force: np.ndarray) -> tuple[float | None, float | None]:
    if not np.isfinite(force).any():
        return None, None
    k = _peak_index(force)
    return _number(force[k]), _number(x[k])


#: The hook's travel (R) over which ``smoothed_peak_force`` of the extraction averages: the shell rings while
#: the corners slide over it, with periods of 0.025–0.034 R of travel at the default speed (spectrum of the
#: record at (0.35, 0.6), thin strip); a Hann window of 0.1 R spans three of them and leaves the quasi-static
#: path's own peak 0.3–0.4 % lower (benchmarks/extraction.py prints both).
EXTRACTION_SMOOTHING = 0.1


def hann_smoothed(x: np.ndarray, force: np.ndarray, window: float) -> np.ndarray:
    """F under a Hann window of full width ``window`` of x (equally spaced), NaN samples left out.  Its
    side lobes (−31 dB) pass far less of a ringing shorter than the window than a moving mean's (−13 dB)."""
    force = np.asarray(force, float)
    if len(force) < 3:
        return force.copy()
    count = _samples(x, window) | 1
    kernel = np.hanning(count + 2)[1:-1]
    finite = np.isfinite(force)
    total = np.convolve(np.where(finite, force, 0.0), kernel, mode="same")
    weight = np.convolve(finite.astype(float), kernel, mode="same")
    return np.divide(total, weight, out=np.full(force.shape, np.nan), where=weight > 0)


def hook_rest_height(extraction: Extraction) -> float | None:
    """Where the hook took hold, the travel's origin: the middle vertex's height (R; None without records)."""
    vertices = extraction.vertices
    return _number(vertices[0][len(vertices[0]) // 2][1]) if len(vertices) else None


def hook_rest_tilt(extraction: Extraction) -> float | None:
    """Where the hook took hold, the right tip's height less the left's (R; None without records): 0 for the level
    rest of the pull-out's symmetric path, where the run levels the rest (``Scenario.level_rest``)."""
    return tips_tilt(extraction.vertices[0]) if len(extraction.vertices) else None


def tips_tilt(vertices: np.ndarray) -> float | None:
    """The right tip's height less the left's (R; None without vertices)."""
    return None if vertices is None or not len(vertices) else _number(vertices[-1][1] - vertices[0][1])


#: A pull-out that ends held (the hook's travel limit) with the shell touching nothing over this much of the hook's
#: travel (R) before it ended free of the hole: hanging through the mouth, a longer pull would lift it out at no force.
FREE_TRAVEL = 0.5


def free_since(extraction: Extraction) -> float | None:
    """Where a pull-out that did not lift the shell out left it touching nothing for good: the hook's travel (R)
    after the last record in which any contact carried load, if that is ``FREE_TRAVEL`` before the end; else None."""
    normal, travel = extraction.normal_force, extraction.travel
    if extraction.extracted or normal is None or not len(travel):
        return None
    touching = np.flatnonzero(np.any(normal > 0.0, axis=1))
    since = float(travel[0]) if not len(touching) else (
        float(travel[touching[-1] + 1]) if touching[-1] + 1 < len(travel) else None)
    return since if since is not None and float(travel[-1]) - since >= FREE_TRAVEL else None


def held_tip_angle(extraction: Extraction, roles: list[str], record: int, opening, cavity_radius: float = 1.0) -> float | None:
    """In a pull-out that jammed, where its tip is held at ``record``: the angle about the cavity wall's centre
    (rad, from its bottom, as ``theory.quasistatic.lock``'s ``held_angle``) of the tip on the side whose wall contact
    alone carries load (``roles`` the run's contact roles), or None if not exactly one does."""
    from ..theory.quasistatic.extraction_system import Cavity

    walls = [k for k, name in enumerate(("wall-left", "wall-right")) if extraction.normal_force[record, roles.index(name)] > 0.0]
    if len(walls) != 1:
        return None
    x, y = extraction.vertices[record, 0 if walls[0] == 0 else -1]
    cavity = Cavity.of(opening, cavity_radius)
    return float(0.5 * math.pi + math.atan((y - cavity.wall_y) / abs(x)))


def pull_out_end(pulled: dict) -> str:
    """How a record's pull-out (its ``extraction``) ended, in words."""
    if pulled["extracted"]:
        return "pulled out"
    if pulled.get("free_since") is not None:
        return f"free of the hole from {pulled['free_since']:.3g} R (hanging through the mouth)"
    return "held by the hole"


def extraction_summary(extraction: Extraction, insertion_peak: float | None, settled_tilt: float | None = None) -> dict:
    """The record's ``extraction``; ``insertion_peak`` the insertion's smoothed peak force; ``settled_tilt`` the
    rest's tilt as the snap-in left it, before any turn (``tips_tilt`` of ``Insertion.final_vertices``).  A
    friction-held rest may be turned in the cavity (README, "The pull-out of a turned rest"): a state set by the
    snap-in's dynamics, not a figure that converges."""
    peak, where = _peak(extraction.travel, extraction.force)
    smooth_peak, smooth_where = _peak(extraction.travel,
                                      hann_smoothed(extraction.travel, extraction.force, EXTRACTION_SMOOTHING))
    finite = np.isfinite(extraction.force)
    force, travel = extraction.force[finite], extraction.travel[finite]
    work = float(np.sum(0.5 * (force[1:] + force[:-1]) * np.diff(travel)))   # trapezoid (numpy >= 1.26 has no trapezoid)
    ratio = smooth_peak / insertion_peak if smooth_peak is not None and insertion_peak else None
    rest = hook_rest_height(extraction)
    return {"peak_force": peak, "peak_travel": where, "smoothed_peak_force": smooth_peak,
            "smoothed_peak_travel": smooth_where, "rest_height": rest, "rest_tilt": hook_rest_tilt(extraction),
            "settled_tilt": settled_tilt,
            "work": work, "extracted": extraction.extracted, "free_since": free_since(extraction),
            "message": extraction.message, "ratio": ratio,
            "energy": None if extraction.energy is None else {k: float(v) for k, v in extraction.energy.items()}}


def insertion_summary(curve: Curve, insertion: Insertion) -> dict:
    """The record's ``insertion`` section."""
    end = insertion_end(curve.force)   # the peaks are the way in's, not a blow after the snap
    peak, where = _peak(curve.eps[:end], curve.force[:end])
    smooth_peak, smooth_where = _peak(curve.eps[:end], smoothed(curve.eps, curve.force)[:end])
    energy = {k: float(v) for k, v in insertion.energy.items()}
    record = {"peak_force": peak, "peak_eps": where, "smoothed_peak_force": smooth_peak,
              "smoothed_peak_eps": smooth_where, "release_eps": release_eps(curve.eps, curve.force),
              "drop_eps": drop_eps(curve.eps, curve.force),
              "work": energy["indenter_work"], "snap_eps": insertion.snap_eps,
              "snapped_in": insertion.snap_eps is not None, "snap_during_push": insertion.during_push,
              "at_rest": insertion.at_rest, "settle_time": insertion.settle_time, "energy": energy,
              "units": {"force": "F_y R^2/B", "eps": "indenter displacement / R", "work": "B/R",
                        "travel": "hook displacement / R", "time": "sqrt(rho A R^4 / B)"}}
    if insertion.extraction is not None:
        record["extraction"] = extraction_summary(insertion.extraction, smooth_peak, tips_tilt(insertion.final_vertices))
    return record


def pull_reference(record: dict) -> tuple[str | None, dict | None]:
    """The rest a run's pull-out started from, ``"cavity"`` (the natural rest on its bottom) or ``"corners"`` (squeezed
    between them, ``theory.quasistatic.corner_rest``): the one of the theory's two rest heights nearer the run's; and
    the pull-out's path from there (``theory.extraction`` or its ``from_corners``).  (None, None) without a pull-out."""
    pulled = ((record.get("insertion") or {}).get("extraction") or {})
    natural = (record.get("theory") or {}).get("extraction")
    height = pulled.get("rest_height")
    if natural is None or height is None:
        return None, None
    corners = natural.get("from_corners") or {}
    if corners.get("rest_height") is not None and natural["rest_height"] is not None and \
            abs(height - corners["rest_height"]) < abs(height - natural["rest_height"]):
        return "corners", corners
    return "cavity", natural


#: The flat columns of a record's insertion (a table's row; units of R, B/R², B/R), with the quasi-static paths'.
INSERTION_COLUMNS = ("insertion_peak_force", "insertion_smoothed_peak_force", "insertion_peak_eps", "insertion_work",
                     "snap_eps", "extraction_peak_force", "extraction_smoothed_peak_force", "extraction_peak_travel",
                     "extraction_settled_tilt", "extraction_rest_tilt", "extraction_rest", "extraction_work", "extracted",
                     "extraction_ratio", "theory_insertion_peak_force", "theory_extraction_peak_force",
                     "theory_extraction_ratio", "theory_rest_extraction_peak_force", "theory_lock_peak_force",
                     "theory_lock_delay")


def insertion_columns(record: dict) -> dict:
    """``INSERTION_COLUMNS`` from a run's record (``RunResult.to_dict()``): None where it has no such part."""
    inserted = record.get("insertion") or {}
    pulled = inserted.get("extraction") or {}
    theory = record.get("theory") or {}
    theory_in = (theory.get("insertion") or {}).get("peak_force")
    theory_out = (theory.get("extraction") or {}).get("peak_force")
    rest, reference = pull_reference(record)
    lock = (theory.get("extraction") or {}).get("lock") or {}
    return {"insertion_peak_force": inserted.get("peak_force"),
            "insertion_smoothed_peak_force": inserted.get("smoothed_peak_force"),
            "insertion_peak_eps": inserted.get("peak_eps"), "insertion_work": inserted.get("work"),
            "snap_eps": inserted.get("snap_eps"), "extraction_peak_force": pulled.get("peak_force"),
            "extraction_smoothed_peak_force": pulled.get("smoothed_peak_force"),
            "extraction_peak_travel": pulled.get("smoothed_peak_travel"), "extraction_rest_tilt": pulled.get("rest_tilt"),
            "extraction_settled_tilt": pulled.get("settled_tilt"),
            "extraction_work": pulled.get("work"), "extracted": pulled.get("extracted"),
            "extraction_ratio": pulled.get("ratio"), "theory_insertion_peak_force": theory_in,
            "theory_extraction_peak_force": theory_out,
            "theory_extraction_ratio": theory_out / theory_in if theory_in and theory_out is not None else None,
            "extraction_rest": rest, "theory_rest_extraction_peak_force": (reference or {}).get("smoothed_peak_force"),
            "theory_lock_peak_force": lock.get("peak_force"), "theory_lock_delay": lock.get("delay")}


#: Where the tips slide up the wall, as fractions of the path's travel to the vertex: past the start of the pull,
#: before a tip reaches its corner.
WALL_PHASE = (0.3, 0.9)


def _wall_phase(extraction: Extraction, vertex: float) -> np.ndarray:
    low, high = WALL_PHASE
    return (extraction.travel > low * vertex) & (extraction.travel < high * vertex)


def wall_phase_over_path(extraction: Extraction, path_travel: np.ndarray, path_force: np.ndarray, vertex: float,
                         raised: float = 0.0) -> float:
    """The mean pull while the tips slide up the wall (``WALL_PHASE`` of the path's travel ``vertex`` to the
    corner), over the quasi-static path's.  ``raised``: how far the run's rest is above the natural one the path
    starts from (friction may wedge the shell there); with it the two compare at equal height of the middle."""
    travel, force = extraction.travel, extraction.force
    window = _wall_phase(extraction, vertex) & np.isfinite(force)
    return float(force[window].mean() / np.interp(travel[window] + raised, path_travel, path_force).mean())


def wall_held_share(extraction: Extraction, roles, vertex: float) -> float:
    """The share of the pull-out's records over the same stretch as ``wall_phase_over_path`` in which each tip is held,
    by the wall or by its corner (``Extraction.normal_force``, ``roles`` the run's contact roles): the path's tips
    carry the load there, and part 1's criterion asks the simulated contacts to carry it in every record.  The
    corner counts because a tilted rest brings one tip to its corner before the path's (at (0.35, 0.55), dt/2:
    0.226 R, where the window ends at 0.233)."""
    names = [role.name for role in roles]
    force = extraction.normal_force[_wall_phase(extraction, vertex)]
    held = [(force[:, names.index(f"wall-{side}")] > 0.0) | (force[:, names.index(f"edge-{side}")] > 0.0)
            for side in ("left", "right")]
    return float(np.mean(held[0] & held[1]))
