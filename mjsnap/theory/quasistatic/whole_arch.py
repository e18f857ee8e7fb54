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
        self.size = 2 * self.n1 + 4
        self.h = 0.5 * phi   # each half's half length (fixed: the crown is a material point)

    def split(self, z: np.ndarray):
        n1 = self.n1
        return z[..., :n1], z[..., n1:2 * n1], z[..., 2 * n1], z[..., 2 * n1 + 1], z[..., 2 * n1 + 2], z[..., 2 * n1 + 3]

    def unloaded(self) -> np.ndarray:
        """The stress-free arc: ϑ = s, no loads."""
        a = -self.phi + self.h * (self.xi + 1.0)
        return np.concatenate([a, self.h * (self.xi + 1.0), np.zeros(4)])

    def ends(self, z: np.ndarray):
        """(x, y) of the left end and the right one, from the crown at the origin."""
        a, b, *_ = self.split(z)
        return ((-self.h * (np.cos(a) @ self.w), -self.h * (np.sin(a) @ self.w)),
                (self.h * (np.cos(b) @ self.w), self.h * (np.sin(b) @ self.w)))

    def _ode(self, theta, n_x, n_y):
        inner = slice(1, self.n1 - 1)
        return ((theta @ self.d2.T) / self.h ** 2)[..., inner] - n_x[..., None] * np.sin(theta[..., inner]) \
            + n_y[..., None] * np.cos(theta[..., inner])

    def residual(self, z: np.ndarray, eps: float, states: tuple[ContactState, ContactState],
                 mu: tuple[float, float]) -> np.ndarray:
        """All conditions at ε (``mu``: each end's coefficient); ``z`` may carry leading batch axes and be complex."""
        a, b, pl_x, pl_y, pr_x, pr_y = self.split(z)
        slope = lambda theta, k: (theta @ self.d1.T)[..., k] / self.h   # noqa: E731 - ϑ' at node k
        (x_l, y_l), (x_r, y_r) = self.ends(z)
        face = self.height - eps
        rows = [a[..., -1] - b[..., 0], slope(a, -1) - slope(b, 0), slope(a, 0) - 1.0, slope(b, -1) - 1.0,
                y_l - face, y_r - face]
        for state, side, coefficient, px, py, x in zip(states, SIDES, mu, (pl_x, pr_x), (pl_y, pr_y), (x_l, x_r)):
            rows.append(px - side * state.sign * coefficient * (-py) if state.sliding else x - state.held_at)
        return np.concatenate([self._ode(a, -pl_x, -pl_y), self._ode(b, pr_x, pr_y), np.stack(rows, axis=-1)], axis=-1)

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
    """One equilibrium: the ends' loads (B/R²), positions and states, the crown's turn (rad)."""

    eps: float
    z: np.ndarray
    loads: tuple[tuple[float, float], tuple[float, float]]
    x: tuple[float, float]
    states: tuple[ContactState, ContactState]
    crown_angle: float
    residual: float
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

    def solve(self, eps: float, guess: np.ndarray, states) -> ArchState | None:
        z, residual, ok = self.system.solve(guess, eps, states, self.coefficient(states))
        if not ok:
            return None
        a, b, pl_x, pl_y, pr_x, pr_y = self.system.split(z)
        (x_l, _), (x_r, _) = self.system.ends(z)
        return ArchState(eps, z, ((float(pl_x), float(pl_y)), (float(pr_x), float(pr_y))), (float(x_l), float(x_r)),
                         states, float(b[0]), residual)

    def signed(self, state: ArchState) -> ArchState:
        jac = self.system.jacobian(state.z, state.eps, state.states, self.coefficient(state.states))[1]
        return dataclasses.replace(state, stiffness_sign=int(np.linalg.slogdet(jac)[0]))


def follow_whole_arch(opening: Opening, friction: Friction, eps_max: float, *, points: int = 61,
                      nodes: int = 20) -> ArchPath:
    """Follow the whole arch's path on ``points`` equally spaced ε in [0, eps_max] (``friction.mu_i``: the
    substrate's, at both ends, or ``mu_i_left`` / ``mu_i_right`` on one; kinetic while sliding)."""
    follower = _Follower(opening, friction, nodes)
    z0 = follower.system.unloaded()
    (x_l, _), (x_r, _) = follower.system.ends(z0)
    held = (ContactState(0, float(x_l)), ContactState(0, float(x_r)))
    states = [follower.signed(ArchState(0.0, z0, ((0.0, 0.0), (0.0, 0.0)), (float(x_l), float(x_r)), held, 0.0, 0.0))]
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
            # a singular point: the determinant's sign changes within one contact set (a slip or stick changes the
            # equations, and with them the sign, without one)
            if len(events) == count and after.states == before.states and after.stiffness_sign != before.stiffness_sign:
                events.append(_singular(follower, before, after))
            states.append(after)
            _note_rolls(follower.system, before, after, events)
            if after.force <= 0 or min(after.normal(0), after.normal(1)) <= 0:
                return ArchPath(opening, friction, tuple(states), tuple(events), QuasiStaticStatus.CONTACT_LOST,
                                f"a contact force turned tensile at eps = {after.eps:.4g}")
            if after.x[1] <= after.x[0]:
                return ArchPath(opening, friction, tuple(states), tuple(events), QuasiStaticStatus.ENDS_MEET,
                                f"the ends meet at eps = {after.eps:.4g}: the path has no contact between them")
    return ArchPath(opening, friction, tuple(states), tuple(events), QuasiStaticStatus.COMPLETE,
                    f"followed to eps_max = {eps_max:g}")


def _consistent(follower: _Follower, before: ArchState, eps: float, events: list) -> ArchState | str | None:
    """The state at ε whose ends' states agree with their loads and motion (their slips and sticks recorded)."""
    current = before.states
    tried: list[tuple[int, int]] = []
    for _ in range(6):
        signs = tuple(s.sign for s in current)
        if signs in tried:
            return "ends"
        tried.append(signs)
        after = follower.solve(eps, before.z, current)
        if after is None:
            return None
        changed = False
        for k, name in enumerate(ENDS):
            state = current[k]
            inward = -SIDES[k] * (after.x[k] - before.x[k])
            if state.sliding and state.sign * inward < 0:   # its slide reversed: it sticks where it was
                events.append(QuasiStaticEvent(before.eps, name, EventKind.STICK, _direction(state.sign)))
                current = _replace(current, k, ContactState(0, before.x[k]))
                changed = True
            elif not state.sliding and abs(after.ratio(k)) > follower.mu[k]:
                sign = 1 if after.ratio(k) > 0 else -1
                events.append(QuasiStaticEvent(_slip_eps(follower, before, eps, k), name, EventKind.SLIP,
                                               _direction(sign)))
                current = _replace(current, k, ContactState(sign, 0.0))
                changed = True
        if not changed:
            return after
    return None


def _slip_eps(follower: _Follower, before: ArchState, eps: float, k: int) -> float:
    """Where the held end ``k`` reaches its static cone, by Brent's method on the held state's margin."""
    from scipy.optimize import brentq

    if before.eps == 0.0:
        return 0.0

    def margin(e: float) -> float:
        state = follower.solve(e, before.z, before.states)
        return np.nan if state is None else abs(state.ratio(k)) - follower.mu[k]

    low, high = margin(before.eps), margin(eps)
    if not (np.isfinite(low) and np.isfinite(high)) or low >= 0 or high <= 0:
        return before.eps
    return float(brentq(margin, before.eps, eps, xtol=EVENT_EPS_TOLERANCE))


def _singular(follower: _Follower, before: ArchState, after: ArchState) -> QuasiStaticEvent:
    """The singular point between two states whose Jacobians' determinants differ in sign, by bisection, and its
    null vector's kind: ``bifurcation`` (antisymmetric) or ``limit`` (symmetric)."""
    low, high, nearest = before, after, after
    for _ in range(SINGULAR_BISECTIONS):
        # from between the two states: Newton from one side only steps across the singular point badly
        middle = follower.solve(0.5 * (low.eps + high.eps), 0.5 * (low.z + high.z), before.states)
        if middle is None:
            break
        nearest = middle = follower.signed(middle)
        low, high = (middle, high) if middle.stiffness_sign == before.stiffness_sign else (low, middle)
    mode = follower.system.null_mode(nearest.z, nearest.eps, nearest.states, follower.coefficient(nearest.states))
    kind = EventKind.BIFURCATION if mode == "antisymmetric" else EventKind.LIMIT
    return QuasiStaticEvent(0.5 * (low.eps + high.eps), None, kind, mode)


def _note_rolls(system: WholeArch, before: ArchState, after: ArchState, events: list) -> None:
    """A ``roll`` event for each end, once: its tangent passes the substrate's plane (ϑ(±Φ) past ±π; as the half
    shell's ``_note_roll``), its ε by linear interpolation.  Past it the strip's side would lie on the substrate."""
    for k, name in enumerate(ENDS):
        if any(e.kind is EventKind.ROLL and e.contact == name for e in events):
            continue
        low, high = (SIDES[k] * float(system.split(s.z)[k][-1 if k else 0]) for s in (before, after))
        if high > np.pi >= low:
            eps = before.eps + (np.pi - low) / (high - low) * (after.eps - before.eps)
            events.append(QuasiStaticEvent(float(eps), name, EventKind.ROLL, None))


def _direction(sign: int) -> str:
    return "inward" if sign > 0 else "outward"


def _replace(states: tuple, k: int, new: ContactState) -> tuple:
    return states[:k] + (new,) + states[k + 1:]


__all__ = ["ArchPath", "ArchState", "WholeArch", "follow_whole_arch"]
