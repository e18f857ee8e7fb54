"""The whole arch on its substrate, pushed at its crown (issue 25, part 2): its quasi-static path with nothing
assumed of the two halves' symmetry, and where that path may turn to one side.

The frame is the simulator's (``arch_scenario``): the arch upside down is the hole's shell with its mouth closed.
The shell is s ∈ [−Φ, Φ]; its crown s = 0 sits on the round indenter at the origin, held there (the indenter's
friction holds it) and free to turn on it (no moment: one contact, at the crown's bead); its ends are pushed by the
substrate, the face y = H − ε (H = 1 − cos Φ, the unloaded ends' height), each end held or sliding on its own with
friction μ.  Unknowns: the tangent angles at the Chebyshev nodes of [−Φ, 0] and [0, Φ], and the substrate's loads
P_L, P_R on the ends (the crown's, −P_L − P_R, closes the force balance).  Conditions:

- ϑ'' = n_x sin ϑ − n_y cos ϑ, n the loads beyond s: −P_L on the left half, P_R on the right (as ``WholeShell``);
- ϑ and ϑ' continuous at the crown (it turns freely), ϑ' = 1 at both ends (moment-free);
- each end on the face; each end's law: held, it keeps its x; sliding, P_x = side σ μ N (N = −P_y the substrate's
  push, side −1 left / +1 right, σ = +1 inward: toward the axis).

Where an end's tangent reaches the substrate's plane (ϑ = ±π there: a ``roll``), the strip's side, not its end,
lies on the substrate from then on: the contact moves onto the strip, at the material point s_R (or −s_L) where
its tangent lies in the plane, and the overhang beyond carries nothing (its natural curvature: ϑ' = 1 at s_R).
The loaded halves' lengths s_L, s_R are unknowns: Φ while the ends touch, set by ϑ(±s) = ±π once the sides do.
A held side rolls without slipping: its contact point on the plane moves by the arc rolled (x_R + s_R and
x_L − s_L keep).

Symmetric, it is the single-point arch of ``arch_path`` (the hole's paths at small Ψ with the corner held,
extrapolated to Ψ = 0: tests/test_whole_arch.py).  What only the whole arch has is the crown's freedom to turn:
the antisymmetric mode the two-pin grip used to suppress.  Where the equilibrium's Jacobian turns singular the
symmetric path loses stability (``bifurcation``: an antisymmetric null vector, the crown turning; ``limit``: a
symmetric one); where no equilibrium follows, it snaps.  Thin strip (no ``ContactOffsets``).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ...scenario import Friction, Opening
from ..chebyshev import _reference
from .branching import bisect_singular, cycling, direction, others, replace_at
from .newton import newton
from .path import EVENT_EPS_TOLERANCE, EventKind, QuasiStaticEvent, QuasiStaticPath, QuasiStaticStatus, snapped, take_step
from .system import ContactState

NEWTON_MAX_ITERATIONS = 30
COMPLEX_STEP = 1e-30
#: The two ends, as the simulator's roles name them, and their sides.
ENDS = ("tip-left", "tip-right")
SIDES = (-1, 1)
#: Bisections of a singular point's ε between two states of the path (a step, 0.01 at 121 points to 1.2, to 6e-7).
SINGULAR_BISECTIONS = 14


class WholeArch:
    """The equations of the arch of opening Φ with ``nodes`` + 1 Chebyshev nodes a half; z packs the unknowns."""

    def __init__(self, phi: float, nodes: int = 20) -> None:
        self.phi = phi
        self.height = 1.0 - np.cos(phi)
        x, d, w = _reference(nodes)
        self.xi, self.d1, self.d2, self.w = x, d, d @ d, w
        self.n1 = nodes + 1
        self.size = 2 * self.n1 + 6

    def split(self, z: np.ndarray):
        """ϑ on the left half's nodes [−s_L, 0] and the right's [0, s_R], P_L, P_R, s_L, s_R."""
        n1 = self.n1
        return (z[..., :n1], z[..., n1:2 * n1], *(z[..., 2 * n1 + k] for k in range(6)))

    def unloaded(self) -> np.ndarray:
        """The stress-free arc: ϑ = s, no loads, both ends on the substrate."""
        half = 0.5 * self.phi
        return np.concatenate([-self.phi + half * (self.xi + 1.0), half * (self.xi + 1.0), np.zeros(4),
                               [self.phi, self.phi]])

    def ends(self, z: np.ndarray):
        """(x, y) of the left contact and the right one (the loaded halves' ends), from the crown at the origin."""
        a, b, *_, s_l, s_r = self.split(z)
        h_a, h_b = 0.5 * s_l, 0.5 * s_r
        return ((-h_a * (np.cos(a) @ self.w), -h_a * (np.sin(a) @ self.w)),
                (h_b * (np.cos(b) @ self.w), h_b * (np.sin(b) @ self.w)))

    def loaded_lengths(self, z: np.ndarray) -> tuple[float, float]:
        """s_L and s_R: how far from the crown each half carries load (Φ while its end touches)."""
        *_, s_l, s_r = self.split(z)
        return float(s_l), float(s_r)

    def tips_x(self, z: np.ndarray) -> tuple[float, float]:
        """The ends' x: the contacts', or past a roll the free overhangs' ends (natural curvature from the contact,
        where the tangent lies in the plane: x_R − sin(Φ − s_R) on the right, x_L + sin(Φ − s_L) on the left)."""
        *_, s_l, s_r = self.split(z)
        (x_l, _), (x_r, _) = self.ends(z)
        return float(x_l + np.sin(self.phi - s_l)), float(x_r - np.sin(self.phi - s_r))

    def rolled(self, z: np.ndarray):
        """What a held contact keeps: its x plus the arc it has rolled (``x_L − s_L``, ``x_R + s_R``; at the ends,
        where s is Φ, their x)."""
        *_, s_l, s_r = self.split(z)
        (x_l, _), (x_r, _) = self.ends(z)
        return x_l - s_l, x_r + s_r

    def _ode(self, theta, h, n_x, n_y):
        inner = slice(1, self.n1 - 1)
        return ((theta @ self.d2.T) / h[..., None] ** 2)[..., inner] - n_x[..., None] * np.sin(theta[..., inner]) \
            + n_y[..., None] * np.cos(theta[..., inner])

    def residual(self, z: np.ndarray, eps: float, states: tuple[ContactState, ContactState],
                 mu: tuple[float, float], on_side: tuple[bool, bool] = (False, False)) -> np.ndarray:
        """All conditions at ε (``mu``: each end's coefficient; ``on_side``: whose side, not end, lies on the
        substrate); ``z`` may carry leading batch axes and be complex (for the Jacobian)."""
        a, b, pl_x, pl_y, pr_x, pr_y, s_l, s_r = self.split(z)
        h_a, h_b = 0.5 * s_l, 0.5 * s_r
        slope = lambda theta, h, k: (theta @ self.d1.T)[..., k] / h   # noqa: E731 - ϑ' at node k
        (_, y_l), (_, y_r) = self.ends(z)
        face = self.height - eps
        rows = [a[..., -1] - b[..., 0], slope(a, h_a, -1) - slope(b, h_b, 0), slope(a, h_a, 0) - 1.0,
                slope(b, h_b, -1) - 1.0, y_l - face, y_r - face]
        for k, (state, side, coefficient, px, py, held, length, angle) in enumerate(zip(
                states, SIDES, mu, (pl_x, pr_x), (pl_y, pr_y), self.rolled(z), (s_l, s_r), (a[..., 0], b[..., -1]))):
            rows.append(angle - side * np.pi if on_side[k] else length - self.phi)
            rows.append(px - side * state.sign * coefficient * (-py) if state.sliding else held - state.held_at)
        return np.concatenate([self._ode(a, h_a, -pl_x, -pl_y), self._ode(b, h_b, pr_x, pr_y), np.stack(rows, axis=-1)],
                              axis=-1)

    def jacobian(self, z: np.ndarray, *args) -> tuple[np.ndarray, np.ndarray]:
        """The residual and its complex-step Jacobian (every operation in it is analytic)."""
        probes = z[None, :] + 1j * COMPLEX_STEP * np.eye(self.size)
        return self.residual(z, *args), (self.residual(probes, *args).imag / COMPLEX_STEP).T

    def solve(self, z0: np.ndarray, *args) -> tuple[np.ndarray, float, bool]:
        return newton(self, z0, args, lambda z: True, NEWTON_MAX_ITERATIONS)

    def null_mode(self, z: np.ndarray, *args) -> str:
        """Whether the Jacobian's null vector (its smallest singular vector) turns the crown (δϑ even in s:
        antisymmetric, the arch leans to one side) or not (δϑ odd: symmetric)."""
        vector = np.linalg.svd(self.jacobian(z, *args)[1])[2][-1]
        a, b = vector[:self.n1], vector[self.n1:2 * self.n1]
        field, mirrored = np.concatenate([a, b]), -np.concatenate([b[::-1], a[::-1]])
        return "antisymmetric" if np.linalg.norm(field + mirrored) < np.linalg.norm(field - mirrored) else "symmetric"


@dataclass(frozen=True)
class ArchState:
    """One equilibrium: the ends' loads (B/R²), contact points and states, the crown's turn (rad)."""

    eps: float
    z: np.ndarray
    loads: tuple[tuple[float, float], tuple[float, float]]
    x: tuple[float, float]          # the contacts' x (the ends', or the sides' past a roll)
    held: tuple[float, float]       # what a held contact keeps (``WholeArch.rolled``)
    states: tuple[ContactState, ContactState]
    crown_angle: float
    residual: float
    on_side: tuple[bool, bool] = (False, False)
    stiffness_sign: int = 0

    @property
    def force(self) -> float:
        """F_y R²/B: the crown's push, the substrate's on both ends."""
        return -(self.loads[0][1] + self.loads[1][1])

    def normal(self, k: int) -> float:
        return -self.loads[k][1]

    def ratio(self, k: int) -> float:
        """The end's tangential over normal load, positive inward (toward the axis)."""
        normal = self.normal(k)
        return SIDES[k] * self.loads[k][0] / normal if normal else 0.0


@dataclass(frozen=True, repr=False)
class ArchPath(QuasiStaticPath):
    """The whole arch's path: ``states`` are ``ArchState``s; events name ``tip-left`` / ``tip-right``."""

    UNITS = {"eps": "indenter displacement / R", "force": "F_y R^2/B (the crown's load)", "normal_tip_left": "B/R^2",
             "normal_tip_right": "B/R^2", "crown_angle": "rad, counter-clockwise"}

    def columns(self) -> dict[str, np.ndarray]:
        s = self.states
        return {"eps": self.eps, "force": self.force, "normal_tip_left": np.array([x.normal(0) for x in s]),
                "normal_tip_right": np.array([x.normal(1) for x in s]), "crown_angle": np.array([x.crown_angle for x in s])}

    def to_dict(self) -> dict:
        return {name: column.tolist() for name, column in self.columns().items()} | {
            "events": [e.to_dict() for e in self.events], "status": self.status.value, "message": self.message}


class _Follower:
    def __init__(self, opening: Opening, friction: Friction, nodes: int) -> None:
        self.system = WholeArch(opening.phi, nodes)
        self.mu = (friction.side("i", "left"), friction.side("i", "right"))
        self.kinetic = tuple((friction.kinetic_ratio or 1.0) * mu for mu in self.mu)

    def coefficient(self, states) -> tuple[float, float]:
        """Each end's coefficient: kinetic while it slides."""
        return tuple(k if s.sliding else m for k, m, s in zip(self.kinetic, self.mu, states))

    def args(self, eps: float, states, on_side) -> tuple:
        return eps, states, self.coefficient(states), on_side

    def solve(self, eps: float, guess: np.ndarray, states, on_side=(False, False)) -> ArchState | None:
        z, residual, ok = self.system.solve(guess, *self.args(eps, states, on_side))
        if not ok:
            return None
        return self.state(eps, z, states, on_side, residual)

    def state(self, eps, z, states, on_side, residual=0.0) -> ArchState:
        a, b, pl_x, pl_y, pr_x, pr_y, *_ = self.system.split(z)
        (x_l, _), (x_r, _) = self.system.ends(z)
        held = tuple(float(h) for h in self.system.rolled(z))
        return ArchState(eps, z, ((float(pl_x), float(pl_y)), (float(pr_x), float(pr_y))), (float(x_l), float(x_r)),
                         held, states, float(b[0]), residual, tuple(on_side))

    def signed(self, state: ArchState) -> ArchState:
        jac = self.system.jacobian(state.z, *self.args(state.eps, state.states, state.on_side))[1]
        return dataclasses.replace(state, stiffness_sign=int(np.linalg.slogdet(jac)[0]))


def follow_whole_arch(opening: Opening, friction: Friction, eps_max: float, *, points: int = 61,
                      nodes: int = 20) -> ArchPath:
    """Follow the whole arch's path on ``points`` equally spaced ε in [0, eps_max] (``friction.mu_i``: the
    substrate's, at both ends, or ``mu_i_left`` / ``mu_i_right`` on one; kinetic while sliding)."""
    follower = _Follower(opening, friction, nodes)
    z0 = follower.system.unloaded()
    held = tuple(ContactState(0, float(h)) for h in follower.system.rolled(z0))
    states = [follower.signed(follower.state(0.0, z0, held, (False, False)))]
    events: list[QuasiStaticEvent] = []
    for eps in np.linspace(0.0, eps_max, points)[1:]:
        while states[-1].eps < eps - 1e-15:
            before, count = states[-1], len(events)
            after, cycling = take_step(lambda e, found: _consistent(follower, before, e, found), before.eps,
                                       float(eps) - before.eps, events)
            if after is None:
                ended = snapped(before.eps, cycling, events)   # its snap event first, then the path that ends on it
                return ArchPath(opening, friction, tuple(states), tuple(events), *ended)
            after = follower.signed(after)
            # a singular point: the determinant's sign changes within one contact set (a slip, a stick or a roll
            # changes the equations, and with them the sign, without one)
            if (len(events) == count and after.states == before.states and after.on_side == before.on_side
                    and after.stiffness_sign != before.stiffness_sign):
                events.append(_singular(follower, before, after))
            states.append(after)
            if after.force <= 0 or min(after.normal(0), after.normal(1)) <= 0:
                return ArchPath(opening, friction, tuple(states), tuple(events), QuasiStaticStatus.CONTACT_LOST,
                                f"a contact force turned tensile at eps = {after.eps:.4g}")
            tip_left, tip_right = follower.system.tips_x(after.z)
            if tip_right <= tip_left:
                return ArchPath(opening, friction, tuple(states), tuple(events), QuasiStaticStatus.ENDS_MEET,
                                f"the ends meet at eps = {after.eps:.4g}: the path has no contact between them")
    return ArchPath(opening, friction, tuple(states), tuple(events), QuasiStaticStatus.COMPLETE,
                    f"followed to eps_max = {eps_max:g}")


def _consistent(follower: _Follower, before: ArchState, eps: float, events: list) -> ArchState | str | None:
    """The state at ε whose ends' states agree with their loads and motion (their slips, sticks and rolls
    recorded)."""
    current, on_side = before.states, before.on_side
    tried: list[tuple] = []
    slipped_in: dict[int, tuple] = {}   # the ends that slipped at this ε, and the other's state then (``cycling``)
    for _ in range(8):
        trial = tuple(zip((s.sign for s in current), on_side))   # each end's slide sign and whether on its side
        if trial in tried:
            return "ends"
        tried.append(trial)
        after = follower.solve(eps, before.z, current, on_side)
        if after is None:
            return None
        reversed_ends = [k for k in range(len(ENDS)) if current[k].sliding
                         and current[k].sign * -SIDES[k] * (after.held[k] - before.held[k]) < 0]
        if cycling(reversed_ends, slipped_in, trial):
            return "ends"
        changed = False
        for k, name in enumerate(ENDS):
            state = current[k]
            if k in reversed_ends:   # its slide reversed: it sticks where it was
                events.append(QuasiStaticEvent(before.eps, name, EventKind.STICK, direction(state.sign)))
                current = replace_at(current, k, ContactState(0, before.held[k]))
                changed = True
            elif not state.sliding and abs(after.ratio(k)) > follower.mu[k]:
                sign = 1 if after.ratio(k) > 0 else -1
                events.append(QuasiStaticEvent(_slip_eps(follower, before, eps, k), name, EventKind.SLIP,
                                               direction(sign)))
                current = replace_at(current, k, ContactState(sign, 0.0))
                slipped_in[k] = others(trial, k)
                changed = True
            turned = _turned(follower.system, before, after, k)
            if turned is not None:   # the end's tangent passed the plane: its side lies on the substrate now
                events.append(QuasiStaticEvent(turned, name, EventKind.ROLL, None))
                on_side = replace_at(on_side, k, True)
                changed = True
            elif on_side[k] and follower.system.loaded_lengths(after.z)[k] > follower.system.phi:
                on_side = replace_at(on_side, k, False)   # the contact rolled back onto the end
                changed = True
        if not changed:
            return after
    return None


def _turned(system: WholeArch, before: ArchState, after: ArchState, k: int) -> float | None:
    """Where the end ``k``'s tangent passes the substrate's plane between two states (ϑ(±Φ) past ±π), by linear
    interpolation; None if it does not, or its side lies on the substrate already."""
    if after.on_side[k]:
        return None
    low, high = (SIDES[k] * float(system.split(s.z)[k][-1 if k else 0]) for s in (before, after))
    if high > np.pi >= low:
        return float(before.eps + (np.pi - low) / (high - low) * (after.eps - before.eps))
    return None


def _slip_eps(follower: _Follower, before: ArchState, eps: float, k: int) -> float:
    """Where the held end ``k`` reaches its static cone, by Brent's method on the held state's margin."""
    from scipy.optimize import brentq

    if before.eps == 0.0:
        return 0.0

    def margin(e: float) -> float:
        state = follower.solve(e, before.z, before.states, before.on_side)
        return np.nan if state is None else abs(state.ratio(k)) - follower.mu[k]

    low, high = margin(before.eps), margin(eps)
    if not (np.isfinite(low) and np.isfinite(high)) or low >= 0 or high <= 0:
        return before.eps
    return float(brentq(margin, before.eps, eps, xtol=EVENT_EPS_TOLERANCE))


def _singular(follower: _Follower, before: ArchState, after: ArchState) -> QuasiStaticEvent:
    """The singular point between two states whose Jacobians' determinants differ in sign, by bisection, and its
    null vector's kind: ``bifurcation`` (antisymmetric) or ``limit`` (symmetric)."""

    def solve_between(eps: float, z):
        return follower.solve(eps, z, before.states, before.on_side)

    eps, nearest = bisect_singular(before, after, solve_between, follower.signed, SINGULAR_BISECTIONS)
    mode = follower.system.null_mode(nearest.z, *follower.args(nearest.eps, nearest.states, nearest.on_side))
    kind = EventKind.BIFURCATION if mode == "antisymmetric" else EventKind.LIMIT
    return QuasiStaticEvent(eps, None, kind, mode)


__all__ = ["ArchPath", "ArchState", "WholeArch", "follow_whole_arch"]
