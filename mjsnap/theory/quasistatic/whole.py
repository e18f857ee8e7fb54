"""The whole shell's quasi-static path in ε (issue 25, part 1): each of the four contacts holds or slides on its
own, with its own friction, so set-ups that are not mirror-symmetric (per-side μ) have a reference past the
first slip.  The active-set logic is the half shell's (``path``): a held contact whose ratio leaves its static
cone slips (its ε refined by Brent's method), a sliding one whose slide reverses sticks, and a contact that can
neither hold nor slide, or a step with no equilibrium after ``MAX_HALVINGS``, ends the path (a snap).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ...scenario import Friction, Opening
from .branching import bisect_singular, cycling, direction, others, rate_zero_eps, replace_at
from .newton import RESIDUAL_TOLERANCE
from .path import (
    EVENT_EPS_TOLERANCE,
    EventKind,
    QuasiStaticEvent,
    QuasiStaticPath,
    QuasiStaticStatus,
    _guess,
    snapped,
    take_step,
)
from .system import ContactOffsets, ContactState
from .whole_system import CONTACTS, SIDES, Corners, WholeShell

#: An unloaded corner farther than this (R) from the centreline is open (the offset shell's far corner).
GAP_TOLERANCE = 1e-12
#: Contact loads (B/R²) below which a state with every contact sliding is a rigid-body slide, not an equilibrium:
#: the solve's round-off, eight orders below the pushes of a loaded path.
RIGID_SLIDE_FORCE = 1e-9


@dataclass(frozen=True)
class WholeState:
    """One equilibrium: each contact's (ratio, normal force, position) and state; forces in B/R²."""

    eps: float
    z: np.ndarray
    contacts: dict
    states: tuple[ContactState, ...]
    energy: float            # bending energy of the whole shell (B/R)
    residual: float
    stiffness_sign: int = 0  # the sign of the equilibrium Jacobian's determinant: a change is a singular point

    @property
    def force(self) -> float:
        """F_y R²/B: the indenter's push on both tips."""
        return self.contacts["tip-left"][1] + self.contacts["tip-right"][1]

    def normal(self, contact: str) -> float:
        return self.contacts[contact][1]

    def ratio(self, contact: str) -> float:
        return self.contacts[contact][0]

    def position(self, contact: str) -> float:
        return self.contacts[contact][2]


@dataclass(frozen=True, repr=False)   # the half shell's short repr
class WholePath(QuasiStaticPath):
    """Equilibria from ε = 0 to ``eps_max`` (or to where the path stopped), and the events on the way; its
    ``states`` are ``WholeState``s, each contact on its own."""

    def normal(self, contact: str) -> np.ndarray:
        return np.array([s.normal(contact) for s in self.states])

    def to_dict(self) -> dict:
        s = self.states
        per_contact = {f"{field}_{name.replace('-', '_')}": [getattr(x, field)(name) for x in s]
                       for name in CONTACTS for field in ("ratio", "normal", "position")}
        return {"eps": [x.eps for x in s], "force": [x.force for x in s], **per_contact,
                "events": [e.to_dict() for e in self.events], "status": self.status.value, "message": self.message,
                } | self.offsets.record()



def _static(friction: Friction) -> tuple[float, ...]:
    return (friction.side("i", "left"), friction.side("e", "left"), friction.side("e", "right"),
            friction.side("i", "right"))


class _Follower:
    def __init__(self, opening: Opening, friction: Friction, nodes: int, offset: float = 0.0,
                 offsets: ContactOffsets = ContactOffsets()) -> None:
        self.system = WholeShell(opening, nodes, Corners.of(opening, offset, offsets.corner_arm), offsets)
        self.static = _static(friction)
        ratio = friction.kinetic_ratio or 1.0
        self.kinetic = tuple(ratio * mu for mu in self.static)

    def solve(self, eps: float, guess: np.ndarray, states: tuple[ContactState, ...], *,
              near_singular: bool = False) -> WholeState | None:
        """The equilibrium at ε; ``near_singular``: also one whose residual is below tolerance although Newton's
        steps did not settle (next to a singular point its steps along the null vector are round-off, amplified)."""
        mu = tuple(k if s.sliding else m for k, m, s in zip(self.kinetic, self.static, states))
        z, residual, ok = self.system.solve(guess, eps, states, mu)
        if not (ok or near_singular and residual < RESIDUAL_TOLERANCE):
            return None
        return WholeState(eps, z, self.system.contacts(z), states, self.system.bending_energy(z), residual)

    def signed(self, state: WholeState) -> WholeState:
        """``state`` with its Jacobian's determinant sign: only the states kept on the path and the bisection's need
        it, not every trial solve (a Brent iterate, a rejected contact set)."""
        mu = tuple(k if s.sliding else m for k, m, s in zip(self.kinetic, self.static, state.states))
        sign = int(np.linalg.slogdet(self.system.jacobian(state.z, state.eps, state.states, mu)[1])[0])
        return dataclasses.replace(state, stiffness_sign=sign)

    def null_mode(self, state: WholeState) -> str:
        """Whether the Jacobian's null vector at ``state`` (its smallest singular vector) is antisymmetric
        (δϑ(−s) = δϑ(s): the shell turns to one side) or symmetric (δϑ(−s) = −δϑ(s))."""
        mu = tuple(k if s.sliding else m for k, m, s in zip(self.kinetic, self.static, state.states))
        vector = np.linalg.svd(self.system.jacobian(state.z, state.eps, state.states, mu)[1])[2][-1]
        n1 = self.system.n1
        a, b, c = vector[:n1], vector[n1:2 * n1], vector[2 * n1:3 * n1]
        mirrored = -np.concatenate([c[::-1], b[::-1], a[::-1]])   # the mirror image of a change of ϑ
        field = vector[:3 * n1]
        return "antisymmetric" if np.linalg.norm(field + mirrored) < np.linalg.norm(field - mirrored) else "symmetric"

    def slips(self, state: WholeState) -> list[tuple[int, int]]:
        """Held contacts past their static cone: (index, slide sign)."""
        return [(k, 1 if state.ratio(name) > 0 else -1) for k, name in enumerate(CONTACTS)
                if not (state.states[k].sliding or state.states[k].open) and abs(state.ratio(name)) > self.static[k]]

    def touches(self, state: WholeState) -> list[int]:
        """Open corners that the shell has passed through (a negative gap)."""
        return [k for k, name in enumerate(CONTACTS) if state.states[k].open and self.system.gap(state.z, name) < 0]

    @staticmethod
    def sticks(before: WholeState, after: WholeState) -> list[int]:
        """Sliding contacts whose slide reversed (inward: a tip toward the axis, a corner's point toward the tip)."""
        found = []
        for k, name in enumerate(CONTACTS):
            state = after.states[k]
            moved = after.position(name) - before.position(name)
            inward = -SIDES[name] * moved if name.startswith("tip") else SIDES[name] * moved
            if state.sliding and state.sign * inward < 0:
                found.append(k)
        return found


def follow_whole(opening: Opening, friction: Friction, eps_max: float, *, points: int = 61,
                 nodes: int = 20, offset: float = 0.0, offsets: ContactOffsets = ContactOffsets()) -> WholePath:
    """Follow the whole shell's quasi-static path on ``points`` equally spaced ε in [0, eps_max]; ``offset``: the
    shell's axis that far (R) to the right of the hole's, its far corner open until the shell comes down on it;
    ``offsets``: the strip's thickness and the pins' radius, as the half shell's (``ContactOffsets``)."""
    follower = _Follower(opening, friction, nodes, offset, offsets)
    z0 = follower.system.unloaded()
    at_rest = follower.system.contacts(z0)
    held = tuple(ContactState(0, at_rest[name][2]) for name in CONTACTS)
    held = tuple(dataclasses.replace(state, open=True) if name.startswith("edge")
                 and follower.system.gap(z0, name) > GAP_TOLERANCE else state for name, state in zip(CONTACTS, held))
    start = WholeState(0.0, z0, follower.system.contacts(z0), held, 0.0, 0.0)
    states, events = [start], []
    for eps in np.linspace(0.0, eps_max, points)[1:]:
        stop = _advance(follower, states, float(eps), events)
        if stop is not None:
            return WholePath(opening, friction, tuple(states), tuple(events), *stop, offsets)
    return WholePath(opening, friction, tuple(states), tuple(events), QuasiStaticStatus.COMPLETE,
                     f"followed to eps_max = {eps_max:g}", offsets)


def _advance(follower: _Follower, states: list, eps: float, events: list):
    while states[-1].eps < eps - 1e-15:
        before = states[-1]
        count = len(events)
        after, cycling = take_step(lambda e, found: _consistent(follower, states, e, found), before.eps,
                                   eps - before.eps, events)
        if after is None:
            return snapped(before.eps, cycling, events)
        found = events[count:]
        after = follower.signed(after)
        if not found and after.states == before.states and after.stiffness_sign * before.stiffness_sign < 0:
            events.append(_singular(follower, before, after))
        touching = [(name, state) for name, state in zip(CONTACTS, after.states) if not state.open]
        if all(state.sliding and abs(after.normal(name)) <= RIGID_SLIDE_FORCE for name, state in touching):
            # every contact slides and nothing is loaded: the shell moves on its contacts as a rigid body (an offset
            # shell on one corner whose friction cannot hold it); no equilibrium follows the indenter
            return (QuasiStaticStatus.SNAPPED, f"the shell slides on its contacts as a rigid body at eps = {before.eps:.4g}: "
                    "every contact slides and none is loaded (in a simulation it moves dynamically)")
        states.append(after)
        if any(after.normal(name) <= 0 for name, state in zip(CONTACTS, after.states) if not state.open):
            return (QuasiStaticStatus.CONTACT_LOST, f"a contact force turned tensile at eps = {after.eps:.4g}")
    return None


#: Bisections of a singular point's ε (from one step, 2.5e-3 at the default points, to about 1e-6).
SINGULAR_BISECTIONS = 12


def _singular(follower: _Follower, before: WholeState, after: WholeState) -> QuasiStaticEvent:
    """The singular point between two states of one contact set, by bisection on the determinant's sign, as a
    bifurcation (an antisymmetric null vector) or a limit (a symmetric one)."""

    def solve_between(eps: float, z):
        return follower.solve(eps, z, before.states, near_singular=True)

    eps, nearest = bisect_singular(before, after, solve_between, follower.signed, SINGULAR_BISECTIONS)
    mode = follower.null_mode(nearest)
    kind = EventKind.BIFURCATION if mode == "antisymmetric" else EventKind.LIMIT
    return QuasiStaticEvent(eps, None, kind, mode)


def _solve_from(follower, states, eps, contact_states) -> WholeState | None:
    state = follower.solve(eps, _guess(states, eps), contact_states)
    if state is None and len(states) > 1:
        state = follower.solve(eps, states[-1].z, contact_states)
    return state


def _consistent(follower: _Follower, states: list, eps: float, events: list) -> WholeState | str | None:
    """The state at ε whose contacts agree with its forces and motion (recording the events found); None if none
    is found; the contacts' names if their states cycle."""
    before = states[-1]
    current = before.states
    tried: list[tuple[int, ...]] = []
    changed: list[set[int]] = []
    slipped_in: dict[int, tuple] = {}   # the contacts that slipped at this ε, and their others then (``cycling``)
    for _ in range(8):
        signs = tuple(2 if s.open else s.sign for s in current)
        if signs in tried:
            cycled = set().union(*changed[tried.index(signs):])
            return " and ".join(CONTACTS[k] for k in sorted(cycled))
        tried.append(signs)
        after = _solve_from(follower, states, eps, current)
        if after is None:
            return None
        slips, sticks, touches = follower.slips(after), follower.sticks(before, after), follower.touches(after)
        cycled = cycling(sticks, slipped_in, signs)
        if cycled:
            return " and ".join(CONTACTS[k] for k in sorted(cycled))
        if not slips and not sticks and not touches:
            return after
        changed.append(set(sticks) | {k for k, _ in slips} | set(touches))
        for k in touches:
            where, s = _touch(follower, states, eps, k, current)
            events.append(QuasiStaticEvent(where, CONTACTS[k], EventKind.TOUCH, "inward"))
            current = replace_at(current, k, ContactState(0, s))
        for k in sticks:
            name = CONTACTS[k]
            events.append(QuasiStaticEvent(_stick_eps(states, after, name), name, EventKind.STICK,
                                           direction(current[k].sign)))
            current = replace_at(current, k, ContactState(0, before.position(name)))
        # tips before corners, as the half shell takes them; both sides of one kind in the same context, so a
        # symmetric set-up's left and right slip at the same ε
        for kind in ("tip", "edge"):
            found = [(k, sign, _slip_eps(follower, states, eps, k, current))
                     for k, sign in slips if CONTACTS[k].startswith(kind)]
            for k, sign, where in found:
                events.append(QuasiStaticEvent(where, CONTACTS[k], EventKind.SLIP, direction(sign)))
                current = replace_at(current, k, ContactState(sign, 0.0))
                slipped_in[k] = others(signs, k)
    return None


def _slip_eps(follower: _Follower, states: list, eps: float, k: int, current: tuple) -> float:
    """Where the held contact ``k`` reaches its static cone, by Brent's method on the held state's margin."""
    from scipy.optimize import brentq

    before = states[-1]
    if before.eps == 0.0:
        return 0.0
    held = replace_at(current, k, before.states[k])
    name = CONTACTS[k]

    def margin(e: float) -> float:
        state = follower.solve(e, before.z, held)
        return np.nan if state is None else abs(state.ratio(name)) - follower.static[k]

    low, high = margin(before.eps), margin(eps)
    if not (np.isfinite(low) and np.isfinite(high)) or low >= 0 or high <= 0:
        return before.eps
    return float(brentq(margin, before.eps, eps, xtol=EVENT_EPS_TOLERANCE))


def _touch(follower: _Follower, states: list, eps: float, k: int, current: tuple) -> tuple[float, float]:
    """Where the open corner ``k`` closes (Brent's method on its gap) and the material point it meets there."""
    from scipy.optimize import brentq

    before, name = states[-1], CONTACTS[k]

    def solved(e: float) -> WholeState | None:
        return follower.solve(e, before.z, current)

    def gap(e: float) -> float:
        state = solved(e)
        return np.nan if state is None else follower.system.gap(state.z, name)

    low, high = gap(before.eps), gap(eps)
    where = eps
    if np.isfinite(low) and np.isfinite(high) and low > 0 > high:
        where = float(brentq(gap, before.eps, eps, xtol=EVENT_EPS_TOLERANCE))
    at = solved(where)
    return where, (at or before).position(name)


def _stick_eps(states: list, after: WholeState, name: str) -> float:
    return rate_zero_eps(states, after, lambda s: s.position(name))


__all__ = ["WholePath", "WholeState", "follow_whole"]
