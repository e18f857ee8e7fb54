"""The quasi-static path in ε with contacts that hold or slide, and its events.

From the unloaded shell, ε grows in steps.  At each step the contacts' states are
made consistent (an active set): a held contact whose force ratio reaches its
static cone slides (a **slip**: its ε is refined by Brent's method between steps);
a sliding contact whose slide would reverse holds where it is (a **stick**; with
kinetic < static friction it must reach the static cone again to slide on: stick-slip).
Where no equilibrium follows the last one even with much smaller steps, the path
has reached a limit point: the shell **snaps**, and the path stops there (the jump
is dynamic; the quasi-static theory says where it starts, not where it lands).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np

from ...results import Tabular
from ...scenario import Friction, Opening
from ..linear import linear_response
from .branching import cycling, direction, others, rate_zero_eps
from .system import ContactOffsets, ContactState, HalfShell

#: ε accuracy of a refined slip event.
EVENT_EPS_TOLERANCE = 2e-5
#: Step halvings tried before a failure to continue is called a snap.
MAX_HALVINGS = 8
#: Contacts are "tip" (the indenter) and "edge" (the hole's corner), as in the simulator's slip events.
CONTACTS = ("tip", "edge")


class QuasiStaticStatus(enum.StrEnum):
    COMPLETE = "complete"
    SNAPPED = "snapped"
    CONTACT_LOST = "contact_lost"
    NOT_CONVERGED = "not_converged"
    ENDS_MEET = "ends_meet"   # the whole arch's path: its ends meet, and it has no contact between them


class EventKind(enum.StrEnum):
    SLIP = "slip"
    STICK = "stick"
    SNAP = "snap"
    #: the whole shell's and arch's paths: the Jacobian turns singular, its null vector antisymmetric (the shell can
    #: leave the symmetric path to one side) or symmetric
    BIFURCATION = "bifurcation"
    LIMIT = "limit"
    #: the whole shell's path only: an open corner (an offset shell's far one) comes into contact
    TOUCH = "touch"
    #: the end's tangent passes the indenter's plane, past which the strip's side touches it: the half shell's path
    #: keeps the end's contact (``_note_roll``: no reference past it), the whole arch's moves onto the side
    ROLL = "roll"


@dataclass(frozen=True)
class QuasiStaticEvent:
    eps: float
    contact: str | None     # "tip" or "edge" (None for a snap)
    kind: EventKind
    direction: str | None   # the slide's: "inward" (tip toward the axis, shell into the hole) or "outward"

    def to_dict(self) -> dict:
        return {"eps": self.eps, "contact": self.contact, "kind": self.kind.value, "direction": self.direction}


@dataclass(frozen=True)
class QuasiStaticState:
    """One equilibrium: forces per half shell (B/R²), the contacts' states and positions (units of R)."""

    eps: float
    z: np.ndarray
    f0x: float
    f_lx: float
    f_ly: float
    eta_i: float
    eta_e: float
    edge_normal: float
    tip_x: float
    s_c: float
    tip: ContactState
    edge: ContactState
    energy: float            # bending energy of the half shell (B/R)
    residual: float

    @property
    def force(self) -> float:
        """F_y R²/B, both tips."""
        return 2.0 * self.f_ly


class _Follower:
    """Solves the states along the path for one opening and friction."""

    def __init__(self, opening: Opening, friction: Friction, nodes: int, corner_held: bool = False,
                 offsets: ContactOffsets = ContactOffsets(), pinned: bool = False) -> None:
        self.system = HalfShell(opening, nodes, offsets)
        self.friction = friction
        self.corner_held = corner_held
        self.pinned = pinned
        ratio = friction.kinetic_ratio or 1.0
        self.kinetic = (ratio * friction.mu_i, ratio * friction.mu_e)

    def solve(self, eps: float, guess: np.ndarray, tip: ContactState, edge: ContactState) -> QuasiStaticState | None:
        z, residual, ok = self.system.solve(guess, eps, tip, edge, *self.kinetic)
        if not ok:
            return None
        eta_i, eta_e, normal = self.system.ratios(z)
        s = self.system.split(z)
        return QuasiStaticState(eps, z, float(s[2]), float(s[3]), float(s[4]), eta_i, eta_e, normal, float(s[6]),
                                float(s[5]), tip, edge, self.system.bending_energy(z), residual)

    def slips(self, state: QuasiStaticState) -> list[tuple[str, int, float]]:
        """Held contacts past their static cone: (contact, slide sign, margin ≥ 0)."""
        found: list[tuple[str, int, float]] = []
        if self.pinned:
            return found
        contacts = (("tip", state.tip, state.eta_i, self.friction.mu_i),
                    ("edge", state.edge, state.eta_e, self.friction.mu_e))
        for contact, held, ratio, mu in contacts[:1] if self.corner_held else contacts:
            if not held.sliding and abs(ratio) > mu:
                found.append((contact, 1 if ratio > 0 else -1, abs(ratio) - mu))
        return found

    def sticks(self, before: QuasiStaticState, after: QuasiStaticState) -> list[str]:
        """Sliding contacts whose slide reversed between two states (the tip's x; the corner's s_c; each less what
        rolling moves it, ``HalfShell.rolled``: the slide is the contact's, not the rolling's)."""
        found = []
        (tip_before, edge_before), (tip_after, edge_after) = self.system.rolled(before.z), self.system.rolled(after.z)
        # inward: the tip's x decreases, the corner's contact point moves toward the tip (s_c increases)
        if after.tip.sliding and after.tip.sign * (tip_before - tip_after) < 0:
            found.append("tip")
        if after.edge.sliding and after.edge.sign * (edge_after - edge_before) < 0:
            found.append("edge")
        return found

    def held(self, state: QuasiStaticState, contact: str) -> ContactState:
        """The contact held where ``state`` has it (what it keeps as it rolls, ``HalfShell.rolled``)."""
        tip, edge = self.system.rolled(state.z)
        return ContactState(0, tip if contact == "tip" else edge)


def held_solver(path: QuasiStaticPath, nodes: int = 20):
    """``solve(eps, near)``: the state at ε with ``near``'s contacts, from ``near`` (None if Newton fails), for a pinned
    path's onset (``theory.thick``).  At ε = 0 the forces vanish, their ratios the path's linear limits."""
    follower = _Follower(path.opening, path.friction, nodes, offsets=path.offsets)
    return lambda eps, near: path.states[0] if eps == 0.0 else follower.solve(eps, near.z, near.tip, near.edge)


def _with(state_tip: ContactState, state_edge: ContactState, contact: str, new: ContactState):
    return (new, state_edge) if contact == "tip" else (state_tip, new)


@dataclass(frozen=True)
class QuasiStaticPath(Tabular):
    """Equilibria from ε = 0 to ``eps_max`` (or to where the path stopped), and the events on the way."""

    opening: Opening
    friction: Friction
    states: tuple[QuasiStaticState, ...]
    events: tuple[QuasiStaticEvent, ...]
    status: QuasiStaticStatus
    message: str
    #: where the contacts act off the centreline (thin: none, the paper's theory)
    offsets: ContactOffsets = ContactOffsets()

    @property
    def eps(self) -> np.ndarray:
        return np.array([s.eps for s in self.states])

    @property
    def force(self) -> np.ndarray:
        return np.array([s.force for s in self.states])

    @property
    def eta_i(self) -> np.ndarray:
        return np.array([s.eta_i for s in self.states])

    @property
    def eta_e(self) -> np.ndarray:
        return np.array([s.eta_e for s in self.states])

    @property
    def last_residual(self) -> float:
        return self.states[-1].residual

    @property
    def first_event(self) -> QuasiStaticEvent | None:
        return self.events[0] if self.events else None

    UNITS = {"eps": "indenter displacement / R", "force": "F_y R^2/B (both tips)", "eta_i": "f_Lx/f_Ly",
             "eta_e": "f_c,t/f_c,n", "tip_x": "R", "s_c": "arclength of the corner's contact / R",
             "energy": "bending energy of a half shell, B/R"}

    @property
    def success(self) -> bool:
        """False only if Newton's method failed; a lost contact or a snap ends the path, as a result."""
        return self.status is not QuasiStaticStatus.NOT_CONVERGED

    def columns(self) -> dict[str, np.ndarray]:
        s = self.states
        return {"eps": self.eps, "force": self.force, "eta_i": self.eta_i, "eta_e": self.eta_e,
                **{name: np.array([getattr(x, name) for x in s]) for name in ("tip_x", "s_c", "energy")}}

    def __repr__(self) -> str:
        return (f"{type(self).__name__}(phi={self.opening.phi_over_pi:.4g}π, psi={self.opening.psi_over_pi:.4g}π, "
                f"status={self.status.value!r}, {len(self.states)} states to eps = {self.states[-1].eps:.4g}, "
                f"{len(self.events)} events)")

    def to_dict(self) -> dict:
        s = self.states
        return {
            "eps": [x.eps for x in s], "force": [x.force for x in s],
            "eta_i": [x.eta_i for x in s], "eta_e": [x.eta_e for x in s],
            "tip_x": [x.tip_x for x in s], "s_c": [x.s_c for x in s],
            "tip_state": [x.tip.name for x in s], "edge_state": [x.edge.name for x in s],
            "residual": [x.residual for x in s], "energy": [x.energy for x in s],
            "events": [e.to_dict() for e in self.events], "status": self.status.value, "message": self.message,
        } | self.offsets.record()


def follow_quasistatic(opening: Opening, friction: Friction, eps_max: float, *, points: int = 61,
                       nodes: int = 20, corner_held: bool = False,
                       offsets: ContactOffsets = ContactOffsets(), pinned: bool = False) -> QuasiStaticPath:
    """Follow the quasi-static path on ``points`` equally spaced ε in [0, eps_max].

    ``corner_held``: the corner neither slips nor leaves, whatever its force (the arch's crown, ``arch_path``: a
    point pin whose reaction is the two halves' sum, vertical and equal to the load; a half's share at s = Ψ is no
    condition of it).  ``offsets``: where the contacts act off the centreline (the strip's thickness and the pins'
    radius, ``ContactOffsets``); none by default, the paper's thin theory.  ``pinned``: no contact slips, whatever
    its ratio (the pinned elastica of a strip with offsets, ``theory.thick``; ``friction`` is then not used)."""
    follower = _Follower(opening, friction, nodes, corner_held, offsets, pinned)
    z0 = follower.system.unloaded()
    tip, edge = (ContactState(0, held) for held in follower.system.rolled(z0))
    # at ε → 0 the pinned ratios take their linear limits (the thin strip's in closed form)
    linear = follower.system.linear_response() if offsets != ContactOffsets() else linear_response(opening.psi, opening.phi)
    start = QuasiStaticState(0.0, z0, 0.0, 0.0, 0.0, float(linear.eta_i), float(linear.eta_e), 0.0, float(z0[-1]),
                             opening.psi, tip, edge, 0.0, 0.0)
    states, events = [start], []
    targets = np.linspace(0.0, eps_max, points)[1:]
    for eps in targets:
        outcome = _advance(follower, states, float(eps), events)
        if isinstance(outcome, tuple):
            status, message = outcome
            return QuasiStaticPath(opening, friction, tuple(states), tuple(events), status, message, offsets)
    return QuasiStaticPath(opening, friction, tuple(states), tuple(events), QuasiStaticStatus.COMPLETE,
                           f"followed to eps_max = {eps_max:g}", offsets)


def _advance(follower: _Follower, states: list, eps: float, events: list):
    """Append the states up to ``eps`` (sub-stepping where needed); a (status, message) if the path stops."""
    target = eps
    while states[-1].eps < target - 1e-15:
        before = states[-1]
        after, cycling = take_step(lambda e, found: _consistent(follower, states, e, found), before.eps,
                                   target - before.eps, events)
        if after is None:
            return snapped(before.eps, cycling, events)
        states.append(after)
        if after.f_ly <= 0 or (after.edge_normal <= 0 and not follower.corner_held):
            return (QuasiStaticStatus.CONTACT_LOST, f"a contact force turned tensile at eps = {after.eps:.4g}")
        _note_roll(follower, before, after, events)
    return None


def _note_roll(follower: _Follower, before: QuasiStaticState, after: QuasiStaticState, events: list) -> None:
    """The ``roll`` event, once: the end's tangent ϑ(Φ) passes π, the indenter's plane, between two states (its ε
    by linear interpolation of ϑ(Φ)).  Past it the strip near its end rises above the end, through the indenter:
    the simulated contact leaves the end for the strip's side (tests/test_arch_point.py), which this path does not
    model; it keeps the contact at the end, so past the event it is no reference."""
    if any(e.kind is EventKind.ROLL for e in events):
        return
    low, high = follower.system.tip_angle(before.z), follower.system.tip_angle(after.z)
    if high > np.pi >= low:
        eps = before.eps + (np.pi - low) / (high - low) * (after.eps - before.eps)
        events.append(QuasiStaticEvent(float(eps), "tip", EventKind.ROLL, None))


def take_step(consistent, start: float, step: float, events: list):
    """The consistent state one ``step`` past ``start`` (``consistent(eps, found)``: a state, the names of the
    contacts whose states cycle, or None), halving the step up to ``MAX_HALVINGS`` times; (state or None, the
    cycling contacts or None).  A step's events count once it is taken, not for each try."""
    cycling = None
    for _ in range(MAX_HALVINGS + 1):
        found: list[QuasiStaticEvent] = []
        after = consistent(start + step, found)
        if isinstance(after, str):
            cycling, after = after, None
        if after is not None:
            events.extend(found)
            return after, cycling
        step /= 2
    return None, cycling


def snapped(eps: float, cycling: str | None, events: list) -> tuple[QuasiStaticStatus, str]:
    """The end of a path that found no equilibrium beyond ``eps``: a snap event, and why."""
    events.append(QuasiStaticEvent(eps, None, EventKind.SNAP, None))
    if cycling is not None:
        its, it = ("their", "they slip") if " and " in cycling else ("its", "it slips")
        return (QuasiStaticStatus.SNAPPED, f"no consistent contact state beyond eps = {eps:.4g}: the {cycling} can "
                                           f"neither hold (past {its} static cone) nor slide ({its} slide reverses): "
                                           f"{it} dynamically, and the path stops here")
    return (QuasiStaticStatus.SNAPPED, f"no quasi-static equilibrium beyond eps = {eps:.4g} "
                                       "(a limit point: the shell snaps; the path stops here)")


def _guess(states: list, eps: float) -> np.ndarray:
    if len(states) < 2:
        return states[-1].z
    s0, s1 = states[-2], states[-1]
    return s1.z + (eps - s1.eps) / (s1.eps - s0.eps) * (s1.z - s0.z)


def _consistent(follower: _Follower, states: list, eps: float, events: list) -> QuasiStaticState | str | None:
    """The state at ε whose contact states agree with its forces and motion; records the events found.  None if
    none is found; the contact's name if its states cycle (held slips, sliding sticks: with kinetic below static
    friction no quasi-static state may exist)."""
    before = states[-1]
    tip, edge = before.tip, before.edge
    tried: list[tuple[int, int]] = []
    changed: list[set[str]] = []
    slipped_in: dict[int, tuple] = {}   # the contacts (``CONTACTS`` index) that slipped at this ε, and their others then
    for _ in range(6):
        if (tip.sign, edge.sign) in tried:   # back to a contact state already tried at this ε: a cycle
            return _names(set().union(*changed[tried.index((tip.sign, edge.sign)):]))
        tried.append((tip.sign, edge.sign))
        after = _solve_from(follower, states, eps, tip, edge)
        if after is None:
            return None
        slips, sticks = follower.slips(after), follower.sticks(before, after)
        signs = (tip.sign, edge.sign)
        cycled = cycling([CONTACTS.index(c) for c in sticks], slipped_in, signs)
        if cycled:
            return _names({CONTACTS[k] for k in cycled})
        if not slips and not sticks:
            return after
        changed.append(set(sticks) | {contact for contact, _, _ in slips})
        for contact in sticks:
            sign = (tip if contact == "tip" else edge).sign
            events.append(QuasiStaticEvent(_stick_eps(follower, states, after, contact), contact, EventKind.STICK,
                                           direction(sign)))
            tip, edge = _with(tip, edge, contact, follower.held(before, contact))
        for contact, sign, _ in slips:
            events.append(QuasiStaticEvent(_slip_eps(follower, states, eps, contact, tip, edge), contact,
                                           EventKind.SLIP, direction(sign)))
            tip, edge = _with(tip, edge, contact, ContactState(sign, 0.0))
            slipped_in[CONTACTS.index(contact)] = others(signs, CONTACTS.index(contact))
    return None


#: The half shell's contacts, in the order of a trial's signs (tip, edge).
CONTACTS = ("tip", "edge")


def _names(contacts) -> str:
    """The cycling contacts as the snap's message names them."""
    return " and ".join(name for contact, name in (("tip", "tip"), ("edge", "corner")) if contact in contacts)


def _solve_from(follower, states, eps, tip, edge) -> QuasiStaticState | None:
    state = follower.solve(eps, _guess(states, eps), tip, edge)
    if state is None and len(states) > 1:
        state = follower.solve(eps, states[-1].z, tip, edge)
    return state


def _slip_eps(follower: _Follower, states: list, eps: float, contact: str, tip, edge) -> float:
    """Where the held contact reaches its static cone, by Brent's method on the held state's margin."""
    from scipy.optimize import brentq

    before = states[-1]
    if before.eps == 0.0:
        return 0.0

    def margin(e: float) -> float:
        state = follower.solve(e, before.z, tip if contact != "tip" else before.tip, edge if contact != "edge" else before.edge)
        if state is None:
            return np.nan
        ratio, mu = (state.eta_i, follower.friction.mu_i) if contact == "tip" else (state.eta_e, follower.friction.mu_e)
        return abs(ratio) - mu

    low, high = margin(before.eps), margin(eps)
    if not (np.isfinite(low) and np.isfinite(high)) or low >= 0 or high <= 0:
        return before.eps
    return float(brentq(margin, before.eps, eps, xtol=EVENT_EPS_TOLERANCE))


def _stick_eps(follower: _Follower, states: list, after: QuasiStaticState, contact: str) -> float:
    """Where the slide rate crossed zero, from the last rates (linear interpolation), in what a held contact keeps
    (``HalfShell.rolled``: the slide less the rolling, as ``sticks`` measures it)."""
    which = 0 if contact == "tip" else 1
    return rate_zero_eps(states, after, lambda s: follower.system.rolled(s.z)[which])


__all__ = ["QuasiStaticEvent", "QuasiStaticPath", "QuasiStaticState", "QuasiStaticStatus", "follow_quasistatic"]
