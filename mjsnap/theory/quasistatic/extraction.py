"""The pull-out in quasi-static theory (issue 24, part 3): a hook at the shell's middle lifts the shell out of
the hole's round cavity, and the corners and the cavity's wall hold it back by Coulomb's law.

The set-up is the simulator's (``scenario.obstacles.HoleCavity``) in the thin limit: the corners are the points
(±sin Ψ, 0), the wall is the circle of radius R_h through them, centred on the axis below the mouth, and the
wall's material is the hole's (μ_e).  Symmetry halves the shell.  The half shell s ∈ [0, Φ] has ϑ(0) = 0 at
the middle, which the hook holds at height y₀ (the control), and one point load P at s = L, where the wall
or a corner meets it; beyond L the shell carries nothing, so on [0, L] the internal force is P and

    ϑ'' = P_x sin ϑ − P_y cos ϑ,   ϑ'(L) = 1 (the end of the loaded part is moment-free),

while an unloaded part (L, Φ] keeps its natural curvature.  The hook pulls with H = −2 P_y (both halves, up on
the shell).  What meets the end, in the order the pull meets them:

- ``free``: nothing (P = 0): the shell rises with its natural shape, until its tip reaches the wall
  (a cavity wider than the shell; with R_h = R the tip starts on the wall);
- ``wall``: the tip on the wall (L = Φ), held where it is or sliding along it (up: toward the corner);
- ``vertex``: the tip held on the corner itself (L = Φ), where the wall ends;
- ``corner``: the corner on the shell's outer surface at the material point L = s_c < Φ, held or sliding,
  the tip free.  The corner slides toward the middle as the shell comes out, until its normal force is
  zero (the shell is **released**: the rest of the pull-out is free) or no equilibrium follows (a
  **snap**: the shell jumps).

A held contact slips where its force ratio leaves the static cone; a sliding one sticks where its slide
would reverse; while sliding it carries the kinetic coefficient (``Friction.kinetic_ratio``).  The vertex
holds while P is inside both the wall's and the shell's cones on the side it would slide to.  Units:
forces B/R² (``hook_force`` both halves), lengths R, energies B/R (``energy`` both halves).

Outside the model: the shell's contact with the wall anywhere but its tip (at rest it lies along the
wall; the pull lifts it off at once), a cavity narrower than the shell (R_h < R: the shell rests
squeezed), and the corners' and the strip's thickness.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ...scenario import Friction, Opening
from .corner_rest import CornerRest, corner_rest
from .extraction_result import ExtractionEvent, ExtractionPath, ExtractionState, ExtractionStatus
from .extraction_system import Cavity, EndContact, HangingHalf, Reach

#: Hook-travel accuracy of a refined event (R).
EVENT_TRAVEL_TOLERANCE = 2e-5
#: Step halvings tried before a failure to continue is called a snap.
MAX_HALVINGS = 8
#: The largest change of a tangent angle (rad) from one state to the next that is still the same branch.
MAX_TURN = 0.5
#: A corner that passes onto the shell farther than this (R of arc) from the tip at the hook height where the tip
#: reached it has jumped there (``_Path.leave_vertex``).
JUMP_LENGTH = 1e-4
#: The hook's longest travel (R), as the simulator's ``EXTRACT_LIMIT``.
TRAVEL_LIMIT = 3.0
#: Equal steps of the hook's travel over ``TRAVEL_LIMIT`` (Δ = 0.01 R: the peak to 1e-4 and the energy balance
#: to 2e-3 of the work, both converging with the step: tests/test_extraction_theory.py).
DEFAULT_POINTS = 301


class _Follower:
    def __init__(self, opening: Opening, friction: Friction, cavity_radius: float, nodes: int) -> None:
        self.cavity = Cavity.of(opening, cavity_radius)
        self.system = HangingHalf(opening, self.cavity, nodes)
        self.mu_static = friction.mu_e
        self.mu_kinetic = friction.mu_e * (friction.kinetic_ratio or 1.0)
        # the natural shell with its middle on the wall's bottom: the rest height the travel counts from
        self.rest_y0 = self.cavity.wall_y - self.cavity.radius

    def solve(self, y0: float, guess: np.ndarray, end: EndContact) -> ExtractionState | None:
        mu = self.mu_kinetic if end.sign else self.mu_static
        z, residual, ok = self.system.solve(guess, y0, end, mu)
        if not ok:
            return None
        return self.state(z, end, residual)

    def state(self, z: np.ndarray, end: EndContact, residual: float = 0.0) -> ExtractionState:
        system = self.system
        _, p_x, p_y, length, y0 = (float(v) if np.ndim(v) == 0 else v for v in system.split(z))
        x, y, angle = (float(v) for v in system.end_point(z))
        alpha, _, (nx, ny), (tx, ty) = system.wall_frame(x, y)
        if end.reach is Reach.WALL:
            normal, tangential = p_x * nx + p_y * ny, p_x * tx + p_y * ty
        else:   # the shell's inner normal and its tangent toward the tip
            normal = -p_x * math.sin(angle) + p_y * math.cos(angle)
            tangential = p_x * math.cos(angle) + p_y * math.sin(angle)
        ratio = tangential / normal if normal != 0.0 else 0.0
        return ExtractionState(y0 - self.rest_y0, y0, z, -2.0 * p_y, end, length, float(alpha), normal, ratio,
                               2.0 * system.bending_energy(z), residual)

    def vertex_ratios(self, state: ExtractionState) -> tuple[float, float]:
        """At the vertex: P's ratio in the shell's frame and in the wall's."""
        x, y, angle = (float(v) for v in self.system.end_point(state.z))
        _, p_x, p_y, _, _ = self.system.split(state.z)
        _, _, (nx, ny), (tx, ty) = self.system.wall_frame(x, y)
        shell_n = -p_x * math.sin(angle) + p_y * math.cos(angle)
        shell_t = p_x * math.cos(angle) + p_y * math.sin(angle)
        wall_n, wall_t = p_x * nx + p_y * ny, p_x * tx + p_y * ty
        return shell_t / shell_n, wall_t / wall_n

    def changes(self, before: ExtractionState, after: ExtractionState) -> tuple[EndContact | None, str, str]:
        """The end contact that ``after``'s forces and motion call for (None if ``after`` is consistent)."""
        end, mu = after.end, self.mu_static
        if end.reach is Reach.FREE:
            return None, "", ""
        if end.reach is Reach.VERTEX:
            shell, wall = self.vertex_ratios(after)
            if shell < -mu:
                return EndContact(Reach.CORNER, -1), "onto the shell", "the corner slides onto the shell's outer surface"
            if wall > mu:
                return None, "back down", "the tip would slide back down the wall"
            return None, "", ""
        if end.sign == 0:
            if abs(after.ratio) > mu:
                sign = (-1 if after.ratio > 0 else 1) if end.reach is Reach.WALL else (1 if after.ratio > 0 else -1)
                new = EndContact(end.reach, sign)
                return new, "slip", f"{new.name}"
            return None, "", ""
        moved = (after.wall_angle - before.wall_angle) if end.reach is Reach.WALL else (after.length - before.length)
        if before.end == end and end.sign * moved < 0:
            held = after.wall_angle if end.reach is Reach.WALL else after.length
            return EndContact(end.reach, 0, held), "stick", f"{end.reach.value} held"
        return None, "", ""


def _guess(states: list, y0: float) -> np.ndarray:
    if len(states) < 2 or states[-2].end.reach != states[-1].end.reach:
        return states[-1].z.copy()
    s0, s1 = states[-2], states[-1]
    if s1.y0 == s0.y0:   # two states at one height (a slip's threshold at the step's start): no slope to follow
        return s1.z.copy()
    return s1.z + (y0 - s1.y0) / (s1.y0 - s0.y0) * (s1.z - s0.z)


def follow_extraction(opening: Opening, friction: Friction, *, cavity_radius: float = 1.0, points: int = DEFAULT_POINTS,
                      travel_max: float = TRAVEL_LIMIT, nodes: int = 24, from_corners: bool = False) -> ExtractionPath:
    """Follow the pull-out from the shell at rest in the cavity, on ``points`` equal steps of the hook's travel
    up to ``travel_max`` (sub-stepping where needed), until the corners release the shell or it snaps.
    ``from_corners``: from the shell at rest on the corners instead (``corner_rest``), the travel counted from there."""
    follower = _Follower(opening, friction, cavity_radius, nodes)
    out = _Path(opening, friction, cavity_radius, follower)
    if cavity_radius < 1.0 - 1e-9:
        return out.stop(ExtractionStatus.NOT_MODELLED, f"cavity_radius = {cavity_radius:g} R is narrower than the "
                        "shell's natural radius: the shell rests squeezed along the wall, which the model leaves out")
    if from_corners:
        out.corner_rest = corner_rest(follower.system, follower.mu_static, follower.rest_y0)
    if opening.phi + opening.psi >= math.pi:
        return out.stop(ExtractionStatus.NOT_MODELLED, "Φ + Ψ ≥ π: the shell cannot rest below the corners")
    if from_corners:
        return _from_corners(out, follower, points, travel_max)
    follower_start = follower.system.natural(follower.rest_y0)
    on_wall = abs(cavity_radius - 1.0) <= 1e-9
    end = (EndContact(Reach.WALL, 0, float(follower.system.wall_frame(*follower.system.end_point(follower_start)[:2])[0]))
           if on_wall else EndContact(Reach.FREE))
    out.states.append(follower.state(follower_start, end))
    return _pulled(out, follower, points, travel_max)


def _from_corners(out: "_Path", follower: _Follower, points: int, travel_max: float) -> ExtractionPath:
    rest = out.corner_rest
    if rest is None or not rest.held:
        why = ("the corners press it horizontally at no height above its natural rest" if rest is None else
               f"it needs a friction ratio of {rest.needed_ratio:.3g} there, more than mu_e = {follower.mu_static:g}")
        return out.stop(ExtractionStatus.NOT_MODELLED, f"the shell cannot rest on the corners: {why}")
    follower.rest_y0 = rest.height
    out.states.append(follower.state(rest.z, EndContact(Reach.CORNER, 0, out.opening.phi)))
    return _pulled(out, follower, points, travel_max)


def _pulled(out: "_Path", follower: _Follower, points: int, travel_max: float) -> ExtractionPath:
    for travel in np.linspace(0.0, travel_max, points)[1:]:
        stop = out.advance(follower.rest_y0 + float(travel))
        if stop is not None:
            return out.stop(*stop)
    return out.stop(ExtractionStatus.HELD, f"still held after {travel_max:g} R of the hook's travel")


class _Path:
    """The growing path: states, events, and the stepping between targets."""

    def __init__(self, opening, friction, cavity_radius, follower: _Follower) -> None:
        self.opening, self.friction, self.cavity_radius, self.follower = opening, friction, cavity_radius, follower
        self.corner_rest: CornerRest | None = None
        self.states: list[ExtractionState] = []
        self.events: list[ExtractionEvent] = []
        self.release_travel: float | None = None
        self.stopped: tuple[ExtractionStatus, str] | None = None

    def stop(self, status: ExtractionStatus, message: str) -> ExtractionPath:
        return ExtractionPath(self.opening, self.friction, self.cavity_radius, tuple(self.states), tuple(self.events),
                              status, message, self.release_travel, self.corner_rest)

    def advance(self, target: float):
        """States up to hook height ``target``; (status, message) where the path ends."""
        while self.states[-1].y0 < target - 1e-15:
            before = self.states[-1]
            step = target - before.y0
            for _ in range(MAX_HALVINGS + 1):
                after = self.consistent(before.y0 + step)
                if self.stopped is not None:
                    return self.stopped
                if after is not None:
                    break
                step /= 2
            else:
                self.events.append(ExtractionEvent(before.travel, "snap", "no equilibrium follows"))
                return (ExtractionStatus.SNAPPED, f"no quasi-static equilibrium beyond a travel of {before.travel:.4g} R "
                                                  "(a limit point: the shell snaps; the path stops here)")
            self.states.append(after)
            if self.neither_holds_nor_slides():
                self.states.pop()
                return self.stopped
            if after.end.reach is Reach.VERTEX:
                self.leave_vertex(after)
                after = self.states[-1]
            # a contact just made carries nothing yet; one that carried load and no longer pushes has let go
            let_go = after.normal < 0.0 or (after.normal == 0.0 and before.normal > 0.0)
            if after.end.reach is not Reach.FREE and let_go:
                self.release_travel = _zero_crossing(before, after)
                if after.end.reach is Reach.CORNER:
                    self.events.append(ExtractionEvent(self.release_travel, "release", "the corners let go"))
                    return (ExtractionStatus.RELEASED, f"the corners let the shell go at a travel of "
                                                       f"{self.release_travel:.4g} R")
                return (ExtractionStatus.NOT_MODELLED, f"the tip leaves the {after.end.reach.value} at a travel of "
                                                       f"{self.release_travel:.4g} R, which the model does not follow")
        return None

    def neither_holds_nor_slides(self) -> bool:
        """A contact that stuck (its slide reversed) and, held at the same travel, is past its cone again can neither
        hold nor slide: it slips dynamically and the path ends in a snap there, as the insertion's path does
        (theory/quasistatic/path.py).  Followed on, it alternates held and sliding states at the cone's edge with
        its slide against its friction, and the energy account loses what friction is booked to dissipate."""
        if len(self.events) < 2 or len(self.states) < 2:
            return False
        first, second = self.events[-2:]
        held_past_cone = first.kind == "stick" and second.kind == "slip" and abs(second.travel - first.travel) < 1e-12
        # or it slipped and its slide reversed in the first step: the state before this one is the slip's threshold
        reversed_at_once = (first.kind == "slip" and second.kind == "stick"
                            and abs(self.states[-2].travel - first.travel) < 1e-12)
        if not (held_past_cone or reversed_at_once):
            return False
        reach = self.states[-1].end.reach.value
        del self.events[-1]
        self.events.append(ExtractionEvent(first.travel, "snap", f"the {reach} contact can neither hold nor slide"))
        self.stopped = (ExtractionStatus.SNAPPED, f"no consistent contact state beyond a travel of {first.travel:.4g} "
                        f"R: the {reach} contact can neither hold (past its static cone) nor slide (its slide "
                        "reverses): it slips dynamically, and the path stops here")
        return True

    def leave_vertex(self, vertex: ExtractionState) -> None:
        """A tip that reaches the corner with its force already past the shell's cone leaves it at once: the
        corner's state on the shell at the same hook height follows.  Where that state's contact point is
        off the tip, the corner branch began below this height, and the shell jumps to it (a snap: the tip
        slips over the corner, the shape barely moves and the pull drops)."""
        new, kind, detail = self.follower.changes(vertex, vertex)
        if new is None or new.reach is not Reach.CORNER:
            return
        onto = self.follower.solve(vertex.y0, vertex.z.copy(), new)
        if onto is None:
            return
        jump = vertex.length - onto.length > JUMP_LENGTH
        self.events.append(ExtractionEvent(vertex.travel, "snap" if jump else kind,
                                           f"the tip slips over the corner: the pull drops from "
                                           f"{vertex.hook_force:.4g} to {onto.hook_force:.4g}" if jump else detail))
        self.states.append(onto)

    def consistent(self, y0: float) -> ExtractionState | None:
        """The state at hook height ``y0`` whose end contact is consistent with its forces and motion, or None
        (the step is halved).  Its events are kept only with the state: a rejected step leaves none."""
        before, end = self.states[-1], self.states[-1].end
        pending: list[ExtractionEvent] = []
        for _ in range(6):
            after = self.solve(y0, end)
            if after is None:
                return None
            crossing = self.reach_change(before, after)
            if crossing is not None:
                return self.keep(pending, crossing)
            new, kind, detail = self.follower.changes(before, after)
            if kind == "back down":
                self.stopped = (ExtractionStatus.NOT_MODELLED, f"at a travel of {after.travel:.4g} R {detail} "
                                "from the corner, which the model does not follow")
                return None
            if new is None:
                return self.keep(pending, after)
            threshold = None if kind == "stick" or end != before.end else self.threshold(before, after)
            if self.stopped is not None:
                return None
            if threshold is None:
                # a stick is where the slide's rate crosses zero: within this step; a held contact already at its
                # cone at the last state (the rest, with no force yet, or the vertex just reached) slips from there
                pending.append(ExtractionEvent(after.travel if kind == "stick" else before.travel, kind, detail))
                end = new
                continue
            # a slip within the step: the held state at the threshold, where held and sliding are one state
            pending.append(ExtractionEvent(threshold.travel, kind, detail))
            return self.keep(pending, dataclasses.replace(threshold, end=new))
        return None

    def keep(self, pending: list[ExtractionEvent], state: ExtractionState) -> ExtractionState:
        self.events.extend(pending)
        return state

    def threshold(self, before: ExtractionState, after: ExtractionState) -> ExtractionState | None:
        """The state of ``after``'s (held) contact where its force reaches the cone it slips out of, by Brent's
        method between ``before`` and ``after``; None if it is at the cone's edge already at ``before``.  Where the
        held branch solved across the step does not cross the cone, the path is lost: ``stopped`` says so."""
        from scipy.optimize import brentq

        follower, mu = self.follower, self.follower.mu_static

        def margin(state: ExtractionState) -> float:
            if state.end.reach is Reach.VERTEX:
                return -follower.vertex_ratios(state)[0] - mu
            return abs(state.ratio) - mu

        def at(y0: float) -> ExtractionState | None:
            # the guess between the step's two states: from ``before``'s alone Newton could land on another
            # branch near ``after`` (at μ_e 1.5-2 it did, and the bracket had one sign)
            share = (y0 - before.y0) / (after.y0 - before.y0) if after.y0 != before.y0 else 0.0
            return follower.solve(y0, before.z + share * (after.z - before.z), after.end)

        def value(y0: float) -> float:
            state = at(y0)
            return math.nan if state is None else margin(state)

        low = margin(before) if before.normal != 0.0 else 0.0
        if low >= 0.0 or not value(before.y0) < 0.0:   # NaN: not solved there on the held branch
            return None
        if not value(after.y0) > 0.0:
            self.stopped = (ExtractionStatus.FAILED, f"lost the path at a travel of {before.travel:.4g} R: the held "
                            f"{after.end.reach.value} contact could not be followed to the edge of its cone")
            return None
        state = at(brentq(value, before.y0, after.y0, xtol=EVENT_TRAVEL_TOLERANCE))
        return after if state is None else state

    def solve(self, y0: float, end: EndContact) -> ExtractionState | None:
        guess = _guess(self.states, y0) if self.states[-1].end.reach == end.reach else self.states[-1].z.copy()
        state = self.follower.solve(y0, guess, end)
        if state is None and len(self.states) > 1:
            state = self.follower.solve(y0, self.states[-1].z.copy(), end)
        # Newton may land on another branch far from the last state: that is no continuation of the path
        if state is not None and np.abs(state.z[:-4] - self.states[-1].z[:-4]).max() > MAX_TURN:
            return None
        return state

    def reach_change(self, before: ExtractionState, after: ExtractionState) -> ExtractionState | None:
        """Where the end meets the next obstacle between ``before`` and ``after``: the state there, with the new
        contact (free → the wall; the wall → the corner, its vertex), and the event; None if it does not."""
        follower, cav = self.follower, self.follower.cavity
        if after.end.reach is Reach.FREE:
            system = follower.system

            def gap(y0: float) -> float:
                x, y, _ = system.end_point(system.natural(y0))
                return float(system.wall_frame(x, y)[1] - cav.radius)

            if gap(after.y0) < 0.0:
                return None
            from scipy.optimize import brentq
            y0 = brentq(gap, before.y0, after.y0, xtol=EVENT_TRAVEL_TOLERANCE)
            z = system.natural(y0)
            alpha = float(system.wall_frame(*system.end_point(z)[:2])[0])
            state = follower.state(z, EndContact(Reach.WALL, 0, alpha))
            self.events.append(ExtractionEvent(state.travel, "touch", "the tip reaches the wall"))
            return state
        if after.end.reach is Reach.WALL and after.wall_angle >= cav.corner_angle:
            y0 = self._refine(before, after, lambda s: s.wall_angle - cav.corner_angle)
            state = follower.solve(y0, before.z.copy(), EndContact(Reach.VERTEX))
            if state is None:
                return None
            self.events.append(ExtractionEvent(state.travel, "vertex", "the tip reaches the corner"))
            return state
        return None

    def _refine(self, before: ExtractionState, after: ExtractionState, measure) -> float:
        """The hook height between ``before`` (measure < 0) and ``after`` (≥ 0) where ``measure`` of the state in
        ``after``'s contact crosses zero, by Brent's method."""
        from scipy.optimize import brentq

        def value(y0: float) -> float:
            state = self.follower.solve(y0, before.z.copy(), after.end)
            return math.nan if state is None else measure(state)

        low = value(before.y0)
        if not math.isfinite(low) or low >= 0.0:
            return before.y0
        return float(brentq(value, before.y0, after.y0, xtol=EVENT_TRAVEL_TOLERANCE))


def _zero_crossing(before: ExtractionState, after: ExtractionState) -> float:
    a, b = before.normal, after.normal
    if a > 0 >= b:
        return float(before.travel + (after.travel - before.travel) * a / (a - b))
    return float(after.travel)


__all__ = ["Cavity", "EndContact", "ExtractionEvent", "ExtractionPath", "ExtractionState", "ExtractionStatus",
           "HangingHalf", "Reach", "follow_extraction"]
