"""The lock of a lagging tip (issue 24, part 3): the pull-out past the symmetric path's snap, one tip left behind.

Where the symmetric pull-out snaps with both tips slipping over the corners together, that snap is unstable: pulled
slowly, one tip slips first and the other stays on the wall below its corner (tests/test_turned_rest.py).  The half
that came out then touches nothing and carries nothing, and the hook is a pin: it holds the middle at (0, y₀) but
puts no moment into it.  So the held half is moment-free at both its ends, ϑ'(0) = 1 at the hook and ϑ'(L) = 1
where the wall meets it, with one internal force P between them: a two-force member, P along the chord.  What
meets the wall (the cavity's radius the shell's, R_h = R, the simulator's default):

- ``tip``: the tip on the wall (L = Φ) at the angle α_h where the path's tips were at its snap (the corner), while
  the half meets the wall there from inside (its tangent at the tip pointing out of the wall's circle);
- ``along the wall``: where the tip alone would put the half through the wall, its end lies along the wall (the
  natural shape fits a wall of its own radius, unloaded), the loaded part ending where it leaves the wall, tangent
  to it, at α_h − (Φ − L).  Only the loaded part counts then, and with α_h = π − Ψ (the corner) its length less
  the angle where it leaves the wall is Φ + Ψ − π: at a given hook height above the wall's centre the state depends
  on Φ + Ψ alone (tests/test_lock.py).

The wall's force on the half is −P at L, and friction holds it while |P·t| ≤ μ_e P·n (the static μ_e): the lock's
**window**.  P presses the tip into the overhanging wall, so inside the window it holds whatever the pull: a
self-locking wedge.  ``follow_lock`` marches the hook up from the path's snap with the tip held at α_h and reads
the window, where it closes (the tip slips down the wall, past which the model stops), and the pull's peak inside
it.  Units: the hook's pull (one half: the other carries nothing) B/R², lengths R, energies B/R.

Which tip is left behind, and whether it stays until the window opens, the model does not say: that is the
snap's dynamics.  At the snap the tip on its corner is outside the window on the side that slides it up and over
the corner (the symmetric path's own snap), so a lock needs the window to open soon after it.  At (0.3, 0.6),
μ_e 0.4 it opens 0.051 R of travel past the snap, and the slow run's tip, knocked 0.027 rad down the wall by the
other half's snap, slid back up to 0.0074 rad below the corner and held there (tests/test_turned_rest.py).  With
μ_e 0.2 the window opens 0.5 R past the snap.  A tip that is sliding stops only where the ratio it needs is within
the kinetic cone (``stops``): with kinetic 0.8 at that point from 0.551 R, and the slow run's tip left behind went
over its corner at 0.340 R, inside the static window but still sliding, and the shell came out.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from ...results import Tabular
from ...scenario import Friction, Opening
from .extraction import TRAVEL_LIMIT
from .extraction_result import ExtractionPath
from .extraction_system import Cavity, EndContact, HangingHalf, Reach
from .newton import newton

#: The hook's travel between states (R): the pull's peak to 1e-4 of itself, the window's ends to 1e-4 R (linear
#: interpolation of the friction ratio, which is smooth in the travel; tests/test_lock.py halves it).
TRAVEL_STEP = 0.01
NEWTON_MAX_ITERATIONS = 60
#: A slow pull-out may lock where a sliding tip left behind can stop (``LockPath.stops``) within this much of the hook's
#: travel (R) past the path's snap.  Observed, not derived (benchmarks/extraction.py --lock, at half and a quarter
#: of the speed, README): slow pulls jammed where that was 0–0.051 R (eight of nine runs; six of nine before the
#: wall held a held tip), none where it was 0.17 R or more (seven runs, one with kinetic 0.8).  Whether a tip is
#: left behind at all is the snap's dynamics.
MAY_LOCK_WITHIN = 0.1


class LockContact(enum.StrEnum):
    TIP = "tip"
    ALONG = "along the wall"


class LockStatus(enum.StrEnum):
    SLIPS = "slips"                   # the window closes: the tip slips down the wall (the model stops there)
    HELD = "held"                     # still held at the travel limit
    NO_WINDOW = "no_window"           # the friction never holds the tip left behind
    NO_LOCK = "no_lock"               # the symmetric path does not snap over the corners: no tip is left behind
    NOT_MODELLED = "not_modelled"     # see the message
    FAILED = "failed"                 # the solver lost the held half (see the message)


class PinnedHalf(HangingHalf):
    """``HangingHalf`` with the middle moment-free (ϑ'(0) = 1) instead of level: the half held by a pin."""

    def __init__(self, opening: Opening, cavity: Cavity, nodes: int = 24, along: bool = False) -> None:
        super().__init__(opening, cavity, nodes)
        self.along = along

    def residual(self, z: np.ndarray, y0_target: float, end: EndContact, mu: float) -> np.ndarray:
        rows = super().residual(z, y0_target, end, mu).copy()
        theta, *_, length, _ = self.split(z)
        rows[..., self.n1 - 2] = (theta @ self.d1.T)[..., 0] / (0.5 * length) - 1.0   # was ϑ(0) = 0
        if self.along:   # the loaded part leaves the wall tangent to it, the rest along the wall to the tip at α_h
            x, y, angle = self.end_point(z)
            alpha, r, _, (tx, ty) = self.wall_frame(x, y)
            rows[..., -3:] = np.stack([r - self.cavity.radius, np.cos(angle) * ty - np.sin(angle) * tx,
                                       alpha + (self.opening.phi - length) / self.cavity.radius - end.held_at], axis=-1)
        return rows

    def solve(self, z0: np.ndarray, *args) -> tuple[np.ndarray, float, bool]:
        return newton(self, z0, args, lambda z: 0.0 < z[self.n1 + 2] <= self.opening.phi + 1e-12, NEWTON_MAX_ITERATIONS)


@dataclass(frozen=True)
class LockState:
    """One equilibrium of the held half: the hook's ``travel`` (the pull-out path's frame), its ``pull`` (up on the
    shell) and the horizontal force it holds the middle with, the wall's ``normal`` force and the friction ``ratio``
    it needs (tangential over normal, + toward the corner), the ``contact`` and the arc ``along`` the wall (R)."""

    travel: float
    pull: float
    horizontal: float
    normal: float
    ratio: float
    contact: LockContact
    along: float
    energy: float
    z: np.ndarray


@dataclass(frozen=True)
class LockPath(Tabular):
    """The held half's states from the path's snap (or none, with a status that says why) and its window."""

    status: LockStatus
    message: str
    held_angle: float | None = None
    snap_travel: float | None = None
    states: tuple[LockState, ...] = ()
    opens: float | None = None
    closes: float | None = None
    mu_static: float = 0.0
    stops: float | None = None

    UNITS = {"travel": "hook displacement / R", "force": "hook pull R^2/B (the held half: the other carries none)",
             "horizontal": "the hook's horizontal force R^2/B", "normal": "the wall's normal force R^2/B",
             "ratio": "tangential / normal at the wall, + toward the corner", "along": "R of the end along the wall",
             "energy": "bending energy of the held half, B/R"}

    @property
    def success(self) -> bool:
        """False where the model does not apply or the solver lost the held half; no lock, no window, a slip or a
        lock still held at the travel limit are results."""
        return self.status not in (LockStatus.NOT_MODELLED, LockStatus.FAILED)

    def columns(self) -> dict[str, np.ndarray]:
        s = self.states
        return {"travel": self.travel, "force": self.pull, "horizontal": np.array([x.horizontal for x in s]),
                "normal": np.array([x.normal for x in s]), "ratio": np.array([x.ratio for x in s]),
                "along": np.array([x.along for x in s]), "energy": np.array([x.energy for x in s])}

    def to_dict(self) -> dict:
        return self.summary(curve=True) | {"contact": [s.contact.value for s in self.states],
                                           "ratio": [s.ratio for s in self.states]}

    def __repr__(self) -> str:
        peak, where = self.peak
        text = "no peak" if peak is None else f"peak {peak:.4g} B/R² at travel {where:.4g} R"
        window = "no window" if self.opens is None else (
            f"window from {self.opens:.4g} R" + ("" if self.closes is None else f" to {self.closes:.4g} R"))
        return f"LockPath(status={self.status.value!r}, {text}, {window}, {len(self.states)} states)"

    @property
    def travel(self) -> np.ndarray:
        return np.array([s.travel for s in self.states])

    @property
    def delay(self) -> float | None:
        """How far past the path's snap (R of the hook's travel) a sliding tip left behind can first stop."""
        return None if self.stops is None else self.stops - self.snap_travel

    @property
    def may_lock(self) -> bool:
        """A slow pull-out may lock here (``MAY_LOCK_WITHIN``)."""
        return self.delay is not None and self.delay <= MAY_LOCK_WITHIN

    @property
    def pull(self) -> np.ndarray:
        return np.array([s.pull for s in self.states])

    # ``opens``: where the ratio the tip needs enters the static cone; ``stops``: the kinetic one, from where a tip
    # that slides can stop (None past ``closes``); ``closes``: where it leaves the static cone again

    def held(self) -> np.ndarray:
        """Which states the wall's friction holds."""
        return np.array([_margin(s, self.mu_static) <= 0.0 for s in self.states], bool)

    @property
    def peak(self) -> tuple[float | None, float | None]:
        """The largest pull inside the window, and its travel."""
        held = self.held() if self.states else np.zeros(0, bool)
        if not held.any():
            return None, None
        k = int(np.argmax(np.where(held, self.pull, -np.inf)))
        return float(self.states[k].pull), float(self.states[k].travel)

    def summary(self, *, curve: bool = False) -> dict:
        """Its window, peak and how it ended; with ``curve``, the hook's travel and pull over the states too."""
        peak, where = self.peak
        arrays = {"travel": self.travel.tolist(), "hook_force": self.pull.tolist()} if curve else {}
        return arrays | {"status": self.status.value, "message": self.message, "held_angle": self.held_angle,
                "snap_travel": self.snap_travel, "opens": self.opens, "stops": self.stops, "closes": self.closes,
                "peak_force": peak, "peak_travel": where, "delay": self.delay, "may_lock": self.may_lock,
                "units": {"force": "F_y R^2/B, the hook's pull", "travel": "hook displacement / R",
                          "held_angle": "rad about the wall's centre, from its bottom"}}


def follow_lock(opening: Opening, friction: Friction, *, path: ExtractionPath, cavity_radius: float = 1.0,
                travel_max: float = TRAVEL_LIMIT, held_angle: float | None = None, step: float = TRAVEL_STEP) -> LockPath:
    """The lock a tip left behind at the symmetric pull-out ``path``'s snap comes to (the module's model), from
    the snap up to ``travel_max`` (R, the path's own limit by default) or where the window closes; the tip held at
    ``held_angle`` (rad about the wall's centre from its bottom; by default the corner's, where it was at the snap),
    on steps of ``step`` (R) of the hook's travel, with the path's Chebyshev nodes."""
    if abs(cavity_radius - 1.0) > 1e-9:
        return LockPath(LockStatus.NOT_MODELLED, f"cavity_radius = {cavity_radius:g} R: the lock's model needs a wall "
                        "of the shell's own radius, along which its end lies unloaded")
    snap = _snap_state(path)
    if snap is None:
        return LockPath(LockStatus.NO_LOCK, "the symmetric path does not snap with the tips over the corners: "
                        "no tip is left behind")
    cavity = Cavity.of(opening, cavity_radius)
    nodes = len(snap.z) - 5      # the path's: z = (ϑ at nodes + 1 points, P_x, P_y, L, y₀)
    systems = {contact: PinnedHalf(opening, cavity, nodes, along=contact is LockContact.ALONG) for contact in LockContact}
    end = EndContact(Reach.WALL, 0, cavity.corner_angle if held_angle is None else held_angle)
    states, guesses = [], {LockContact.TIP: snap.z.copy(), LockContact.ALONG: None}
    for travel in np.arange(snap.travel, travel_max, step):
        state = _held_half(systems, guesses, snap.y0 - snap.travel + float(travel), float(travel), end, friction.mu_e)
        if state is None:
            return _finish(states, friction, end, snap, LockStatus.FAILED, f"no held half at a travel of {travel:.3f} R")
        states.append(state)
        if _closed(states, friction.mu_e):
            return _finish(states, friction, end, snap, LockStatus.SLIPS, "the tip slips down the wall")
    return _finish(states, friction, end, snap, LockStatus.HELD, f"still held at a travel of {travel_max:g} R")


def lock_text(summary: dict) -> str | None:
    """One line on a lock's ``summary()`` for the command line (None where it has no peak)."""
    if summary.get("peak_force") is None:
        return None
    sliding = ("" if summary["stops"] is None or summary["stops"] == summary["opens"]
               else f" ({summary['stops']:.3g} R if it is sliding)")
    verdict = "a slow pull may lock here" if summary["may_lock"] else "it would have to stay long after the snap"
    return (f"a tip left behind at the path's snap ({summary['snap_travel']:.3g} R) locks from {summary['opens']:.3g} R"
            f"{sliding}: its pull peaks at {summary['peak_force']:.4g} B/R² at {summary['peak_travel']:.3g} R "
            f"({verdict}); {summary['message']}")


def _snap_state(path: ExtractionPath):
    """The path's state where it snaps with the tips on the corners, slipping over them (the vertex's state at its
    first ``snap`` event), or None where it does not."""
    snaps = [e.travel for e in path.events if e.kind == "snap"]
    if not snaps:
        return None
    at = [s for s in path.states if s.travel == snaps[0] and s.end.reach is Reach.VERTEX]
    return at[0] if at else None


def _held_half(systems, guesses, y0: float, travel: float, end: EndContact, mu: float) -> LockState | None:
    """The held half at the hook's height y₀: the tip on the wall where the half meets it from inside, its end
    along the wall otherwise."""
    tip = systems[LockContact.TIP]
    z, _, ok = tip.solve(guesses[LockContact.TIP], y0, end, mu)
    if ok and _meets_from_inside(tip, z):
        guesses[LockContact.TIP] = z
        return _state(tip, z, travel, LockContact.TIP)
    along = systems[LockContact.ALONG]
    guess = guesses[LockContact.ALONG]
    if guess is None:
        guess = guesses[LockContact.TIP].copy()
        guess[along.n1 + 2] = along.opening.phi - 1e-3
    z, _, ok = along.solve(guess, y0, end, mu)
    if not ok or not float(along.split(z)[3]) < along.opening.phi:
        return None
    guesses[LockContact.ALONG] = z
    return _state(along, z, travel, LockContact.ALONG)


def _meets_from_inside(system: PinnedHalf, z: np.ndarray) -> bool:
    """The half's tangent at the tip points out of the wall's circle: it reaches the wall there from inside."""
    x, y, angle = (float(v) for v in system.end_point(z))
    _, _, _, (tx, ty) = system.wall_frame(x, y)
    return math.cos(angle) * ty - math.sin(angle) * tx >= 0.0


def _state(system: PinnedHalf, z: np.ndarray, travel: float, contact: LockContact) -> LockState:
    _, p_x, p_y, length, _ = (float(v) if np.ndim(v) == 0 else v for v in system.split(z))
    x, y, _ = (float(v) for v in system.end_point(z))
    _, _, (nx, ny), (tx, ty) = system.wall_frame(x, y)
    normal, tangential = p_x * nx + p_y * ny, p_x * tx + p_y * ty
    return LockState(travel, -p_y, -p_x, normal, tangential / normal, contact, system.opening.phi - length,
                     system.bending_energy(z), z)


def _margin(state: LockState, mu: float) -> float:
    """How far the ratio the tip needs is outside the cone ``mu`` (≤ 0: held); a wall that would have to pull the
    tip does not hold it (no tested point comes near: the normal force stays at 0.093 B/R² or more)."""
    return abs(state.ratio) - mu if state.normal > 0.0 else math.inf


def _closed(states: list[LockState], mu: float) -> bool:
    """The window has opened and the last state is outside it again."""
    inside = [_margin(s, mu) <= 0.0 for s in states]
    return any(inside[:-1]) and not inside[-1]


def _crossing(before: LockState, after: LockState, mu: float) -> float:
    a, b = _margin(before, mu), _margin(after, mu)
    if math.isinf(a) or math.isinf(b):     # the wall lets go of the tip on one side: no ratio to interpolate
        return float(after.travel if math.isinf(a) else before.travel)
    return float(before.travel + (after.travel - before.travel) * a / (a - b))


def _finish(states: list[LockState], friction: Friction, end: EndContact, snap, status: LockStatus,
            message: str) -> LockPath:
    mu = friction.mu_e
    opens = _entry(states, mu)
    if opens is None and status is not LockStatus.FAILED:
        status, message = LockStatus.NO_WINDOW, f"the tip left behind needs more friction than mu_e = {mu:g}"
    closes = _crossing(states[-2], states[-1], mu) if status is LockStatus.SLIPS else None
    if closes is not None:
        message = f"{message} at a travel of {closes:.4f} R"
    stops = _entry(states, mu * (friction.kinetic_ratio or 1.0))
    return LockPath(status, message, end.held_at, snap.travel, tuple(states), opens, closes, mu,
                    None if stops is None or closes is not None and stops > closes else stops)


def _entry(states: list[LockState], mu: float) -> float | None:
    """The first travel at which the ratio the tip needs is within ``mu`` (None if it never is)."""
    inside = [_margin(s, mu) <= 0.0 for s in states]
    if not any(inside):
        return None
    first = inside.index(True)
    return states[0].travel if first == 0 else _crossing(states[first - 1], states[first], mu)


__all__ = ["LockContact", "LockPath", "LockState", "LockStatus", "PinnedHalf", "follow_lock", "lock_text"]
