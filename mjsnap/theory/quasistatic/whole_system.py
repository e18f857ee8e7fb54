"""The whole shell with four contacts that hold or slide each on its own (issue 25, part 1): the discretised
equations of one equilibrium, with nothing assumed of the two halves' symmetry.

The shell is s ∈ [−Φ, Φ], the tips at ±Φ on the indenter's face, the corners at the material points
s_L < s_R.  Unknowns: the tangent angles at the Chebyshev nodes of [−Φ, s_L], [s_L, s_R], [s_R, Φ]; the
loads P_A (left tip), P_B (left corner), P_C (right corner) on the shell (the right tip's P_D closes the
force balance); s_L, s_R; the left tip's position (x_A, y_A).  The shell is free to translate and turn:
it rests on its contacts only.  With n(s) the sum of the loads beyond s (−P_A on the first segment,
−P_A − P_B on the second, P_D on the third), the moment balance is ϑ'' = n_x sin ϑ − n_y cos ϑ, and both
tips are moment-free (ϑ' = 1 there).  Conditions: continuity of ϑ and ϑ' at both corners; the tips on the
face (y = h(ε)); the corners at their points; each contact's law:

- a tip held keeps its x; sliding, P_x = side σ μ N (N = −P_y the indenter's push, side −1 left / +1 right,
  σ = +1 inward: toward the axis);
- a corner held keeps its material point; sliding, P·(side t) = σ μ P·n (t the shell's tangent along s, n
  its inner normal; side t points toward the tip; σ = +1 inward: the contact point moves toward the tip).

On a mirror-symmetric set-up this is today's half shell twice (tests/test_whole_shell.py, to 1e-8).  The
Jacobian is the residual's complex step (every operation is analytic).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...scenario import Opening
from ..chebyshev import _reference
from .newton import newton
from .system import ContactOffsets, ContactState

NEWTON_MAX_ITERATIONS = 30
COMPLEX_STEP = 1e-30
#: The four contacts, as the simulator's roles name them, and their sides.
CONTACTS = ("tip-left", "edge-left", "edge-right", "tip-right")
SIDES = {"tip-left": -1, "edge-left": -1, "edge-right": 1, "tip-right": 1}


@dataclass(frozen=True)
class Corners:
    """Where the corners are (units of R; the unloaded tips' height is ``tip_height`` above them)."""

    left: tuple[float, float]
    right: tuple[float, float]
    tip_height: float

    @classmethod
    def of(cls, opening: Opening, offset: float = 0.0, arm: float = 0.0) -> "Corners":
        """The corners of the hole; ``offset`` moves the shell's axis that far to the right of the hole's, as the
        simulator places it (``HoleCorners``): the mouth keeps its width and sits where its corner nearer the
        shell's axis touches the unloaded centreline; the other corner is a gap below the shell.  The frame is
        the shell's (its axis at x = 0), the corners at y = 0.

        ``arm`` (``ContactOffsets.corner_arm``: the strip's half thickness and the pins' radius): the corners are
        the pins' centres, ``arm`` beyond the unloaded centreline, as the simulator places them: at
        ±(1 + arm) sin Ψ less the offset, the nearer one touching; the unloaded arc's centre is then cos Ψ above
        the frame's y = 0, as the half shell's."""
        half = float(np.sin(opening.psi))
        if arm:
            left, right = -(1.0 + arm) * half - offset, (1.0 + arm) * half - offset
            nearer = right if abs(right) < abs(left) else left
            y = float(np.cos(opening.psi)) - float(np.sqrt((1.0 + arm) ** 2 - nearer**2))
            return cls((left, y), (right, y), float(opening.tip_height))
        if offset == 0.0:
            return cls((-half, 0.0), (half, 0.0), float(opening.tip_height))
        left, right = -half - offset, half - offset
        nearer = right if abs(right) < abs(left) else left
        centre = float(np.cos(opening.psi))   # the unloaded arc's centre above the symmetric corners
        height = centre - float(np.sqrt(1.0 - nearer**2))   # the arc's height at the nearer corner
        return cls((left, 0.0), (right, 0.0), float(opening.tip_height) - height)

    def material_points(self, opening: Opening) -> tuple[float, float]:
        """The unloaded centreline's material points nearest each corner (s = ±Ψ without offset)."""
        above = float(np.cos(opening.psi)) - (float(opening.tip_height) - self.tip_height)   # the centre over y = 0
        return tuple(float(np.arctan2(x, above - y)) for x, y in (self.left, self.right))


class WholeShell:
    """The equations of one opening with ``nodes`` + 1 Chebyshev nodes a segment; z packs the unknowns."""

    def __init__(self, opening: Opening, nodes: int = 20, corners: Corners | None = None,
                 offsets: ContactOffsets = ContactOffsets()) -> None:
        self.opening = opening
        self.offsets = offsets
        self.corners = corners or Corners.of(opening, arm=offsets.corner_arm)
        x, d, w = _reference(nodes)
        self.xi, self.d1, self.d2, self.w = x, d, d @ d, w
        self.n1 = nodes + 1
        self.size = 3 * self.n1 + 10

    # ------------------------------------------------------------------ packing

    def split(self, z: np.ndarray) -> dict:
        n1 = self.n1
        tail = 3 * n1
        names = ("pa_x", "pa_y", "pb_x", "pb_y", "pc_x", "pc_y", "s_l", "s_r", "x_a", "y_a")
        parts = {name: z[..., tail + k] for k, name in enumerate(names)}
        parts["a"], parts["b"], parts["c"] = z[..., :n1], z[..., n1:2 * n1], z[..., 2 * n1:3 * n1]
        parts["pd_x"] = -(parts["pa_x"] + parts["pb_x"] + parts["pc_x"])
        parts["pd_y"] = -(parts["pa_y"] + parts["pb_y"] + parts["pc_y"])
        return parts

    def unloaded(self) -> np.ndarray:
        """The stress-free arc at ε = 0: ϑ = s, no loads, the corners at their material points (s = ±Ψ without
        offset), the left tip at (−sin Φ, h)."""
        phi = self.opening.phi
        s_l, s_r = self.corners.material_points(self.opening)
        a = -phi + 0.5 * (phi + s_l) * (self.xi + 1.0)
        b = s_l + 0.5 * (s_r - s_l) * (self.xi + 1.0)
        c = s_r + 0.5 * (phi - s_r) * (self.xi + 1.0)
        return np.concatenate([a, b, c, np.zeros(6), [s_l, s_r, -np.sin(phi), self.corners.tip_height]])

    def halves(self, p: dict):
        """Each segment's half length."""
        phi = self.opening.phi
        return 0.5 * (p["s_l"] + phi), 0.5 * (p["s_r"] - p["s_l"]), 0.5 * (phi - p["s_r"])

    def points(self, p: dict):
        """(x, y) of the left corner's contact point, the right one's and the right tip."""
        h_a, h_b, h_c = self.halves(p)
        w = self.w
        x_l = p["x_a"] + h_a * (np.cos(p["a"]) @ w)
        y_l = p["y_a"] + h_a * (np.sin(p["a"]) @ w)
        x_r = x_l + h_b * (np.cos(p["b"]) @ w)
        y_r = y_l + h_b * (np.sin(p["b"]) @ w)
        return (x_l, y_l), (x_r, y_r), (x_r + h_c * (np.cos(p["c"]) @ w), y_r + h_c * (np.sin(p["c"]) @ w))

    # ------------------------------------------------------------------ the equations

    def _ode(self, theta, h, n_x, n_y):
        d2 = (theta @ self.d2.T) / h[..., None] ** 2
        inner = slice(1, self.n1 - 1)
        return d2[..., inner] - n_x[..., None] * np.sin(theta[..., inner]) + n_y[..., None] * np.cos(theta[..., inner])

    def residual(self, z: np.ndarray, eps: float, states: tuple[ContactState, ...], mu: tuple[float, ...]) -> np.ndarray:
        """All conditions at ε; ``states`` and ``mu`` (the coefficient each contact slides with) in CONTACTS' order."""
        p = self.split(z)
        h_a, h_b, h_c = self.halves(p)
        a, b, c = p["a"], p["b"], p["c"]
        ode = [self._ode(a, h_a, -p["pa_x"], -p["pa_y"]),
               self._ode(b, h_b, -(p["pa_x"] + p["pb_x"]), -(p["pa_y"] + p["pb_y"])),
               self._ode(c, h_c, p["pd_x"], p["pd_y"])]
        slope = lambda theta, h, k: (theta @ self.d1.T)[..., k] / h   # noqa: E731 - ϑ' at node k
        (x_l, y_l), (x_r, y_r), (x_d, y_d) = self.points(p)
        face = self.corners.tip_height - eps
        tau = self.offsets.half_thickness
        along = lambda px, py, angle: px * np.cos(angle) + py * np.sin(angle)   # noqa: E731 - a load along +s
        # the corners' friction acts τ off the centreline (a couple τ P·t), the tips' τ above the round end's centre
        rows = [a[..., -1] - b[..., 0], b[..., -1] - c[..., 0],
                slope(a, h_a, -1) - slope(b, h_b, 0) - tau * along(p["pb_x"], p["pb_y"], b[..., 0]),
                slope(b, h_b, -1) - slope(c, h_c, 0) - tau * along(p["pc_x"], p["pc_y"], c[..., 0]),
                slope(a, h_a, 0) - 1.0 - tau * p["pa_x"], slope(c, h_c, -1) - 1.0 + tau * p["pd_x"],
                p["y_a"] - face, y_d - face,
                *self._corner_rows(states[1], (x_l, y_l), a[..., -1], self.corners.left, p["pb_x"], p["pb_y"]),
                *self._corner_rows(states[2], (x_r, y_r), c[..., 0], self.corners.right, p["pc_x"], p["pc_y"])]
        rolled = self._rolled(p, x_d)
        for name, state, coefficient in zip(CONTACTS, states, mu):
            side = SIDES[name]
            px, py, angle = {"tip-left": (p["pa_x"], p["pa_y"], None), "tip-right": (p["pd_x"], p["pd_y"], None),
                             "edge-left": (p["pb_x"], p["pb_y"], b[..., 0]),
                             "edge-right": (p["pc_x"], p["pc_y"], c[..., 0])}[name]
            if state.open:
                continue   # a corner's two rows above: no load, and the nearest material point
            if not state.sliding:
                rows.append(rolled[name] - state.held_at)   # what a held contact keeps, rolling
            elif angle is None:
                rows.append(px - side * state.sign * coefficient * (-py))
            else:
                normal = -px * np.sin(angle) + py * np.cos(angle)
                rows.append(side * along(px, py, angle) - state.sign * coefficient * normal)
        return np.concatenate([*ode, np.stack(rows, axis=-1)], axis=-1)

    def _rolled(self, p: dict, x_d) -> dict:
        """What each contact keeps while held (the half shell's ``rolled``): a tip's x less τ ϑ at its end (the
        round end rolls on the indenter), a corner's material point plus r ϑ there (the strip rolls on the pin)."""
        tau, pin = self.offsets.half_thickness, self.offsets.pin_radius
        a, c = p["a"], p["c"]
        return {"tip-left": p["x_a"] - tau * a[..., 0], "edge-left": p["s_l"] + pin * a[..., -1],
                "edge-right": p["s_r"] + pin * c[..., 0], "tip-right": x_d - tau * c[..., -1]}

    def _corner_rows(self, state: ContactState, point, angle, corner, px, py) -> list:
        """A touching corner: the shell's point at it (two rows), ``arm`` from the pin's centre along the shell's
        inner normal.  An open one: no load, and its point the material point nearest the corner (the tangent
        there normal to the way to it): three rows, the law's place among them."""
        if not state.open:
            arm = self.offsets.corner_arm
            return [point[0] - corner[0] + arm * np.sin(angle), point[1] - corner[1] - arm * np.cos(angle)]
        return [px, py, (corner[0] - point[0]) * np.cos(angle) + (corner[1] - point[1]) * np.sin(angle)]

    def gap(self, z: np.ndarray, name: str) -> float:
        """How far the shell's outer surface is from the corner ``name``'s pin along its inner normal (0 touching,
        positive with the corner clear below the shell; the centreline and a point corner when thin)."""
        p = self.split(z)
        (x_l, y_l), (x_r, y_r), _ = self.points(p)
        point, angle, corner = (((x_l, y_l), p["b"][0], self.corners.left) if name == "edge-left"
                                else ((x_r, y_r), p["c"][0], self.corners.right))
        return float(-(point[0] - corner[0]) * np.sin(angle) + (point[1] - corner[1]) * np.cos(angle)
                     - self.offsets.corner_arm)

    def jacobian(self, z: np.ndarray, *args) -> tuple[np.ndarray, np.ndarray]:
        probes = z[None, :] + 1j * COMPLEX_STEP * np.eye(self.size)
        return self.residual(z, *args), (self.residual(probes, *args).imag / COMPLEX_STEP).T

    def solve(self, z0: np.ndarray, *args) -> tuple[np.ndarray, float, bool]:
        """Newton's method from ``z0``; returns (z, max |residual|, converged)."""
        phi = self.opening.phi

        def admissible(z: np.ndarray) -> bool:
            s_l, s_r = z[3 * self.n1 + 6], z[3 * self.n1 + 7]
            return bool(-phi < s_l < s_r < phi)

        return newton(self, z0, args, admissible, NEWTON_MAX_ITERATIONS)

    # ------------------------------------------------------------------ what a solution says

    def contacts(self, z: np.ndarray) -> dict[str, tuple[float, float, float]]:
        """Each contact's (ratio, normal force, position): the ratio as the half shell's (η_i: tangential over
        normal, positive inward), the position what a held contact keeps (``_rolled``): the tip's x or the
        corner's material point s_c when thin."""
        p = self.split(z)
        (_, _), (_, _), (x_d, _) = self.points(p)
        rolled = self._rolled(p, x_d)
        out = {}
        for name, px, py in (("tip-left", p["pa_x"], p["pa_y"]), ("tip-right", p["pd_x"], p["pd_y"])):
            normal = -float(py)
            out[name] = (SIDES[name] * float(px) / normal if normal != 0 else 0.0, normal, float(rolled[name]))
        for name, px, py, angle in (("edge-left", p["pb_x"], p["pb_y"], p["b"][0]),
                                    ("edge-right", p["pc_x"], p["pc_y"], p["c"][0])):
            tangential = SIDES[name] * float(px * np.cos(angle) + py * np.sin(angle))
            normal = float(-px * np.sin(angle) + py * np.cos(angle))
            out[name] = (tangential / normal if normal != 0 else 0.0, normal, float(rolled[name]))
        return out

    def material_point(self, z: np.ndarray, s: float, samples: int = 400) -> tuple[float, float]:
        """Where the material point ``s`` is: ϑ interpolated on its segment and integrated (trapezoid, to ~1e-7)."""
        from ..chebyshev import Grid

        p = self.split(z)
        phi = self.opening.phi
        start = np.array([p["x_a"], p["y_a"]], dtype=float)
        for theta, (low, high) in zip((p["a"], p["b"], p["c"]),
                                      ((-phi, p["s_l"]), (p["s_l"], p["s_r"]), (p["s_r"], phi))):
            low, high = float(low), float(high)
            grid = Grid.on(low, high, self.n1 - 1)
            end = min(max(s, low), high)
            u = np.linspace(low, end, samples)
            angle = grid.interpolate(np.asarray(theta, float), u)
            du = np.diff(u)   # the trapezoid rule by hand: numpy 1.26 has no np.trapezoid
            start = start + np.array([0.5 * np.sum((np.cos(angle[1:]) + np.cos(angle[:-1])) * du),
                                      0.5 * np.sum((np.sin(angle[1:]) + np.sin(angle[:-1])) * du)])
            if s <= high:
                break
        return float(start[0]), float(start[1])

    def chord_rotation_deg(self, z: np.ndarray) -> float:
        """The turn of the chord between the material points s = ±Ψ (the corners' at ε = 0), as the simulator's
        ``analysis.sides.chord_rotation_deg``: counter-clockwise positive."""
        psi = self.opening.psi
        (x0, y0), (x1, y1) = self.material_point(z, -psi), self.material_point(z, psi)
        return float(np.degrees(np.arctan2(y1 - y0, x1 - x0)))

    def bending_energy(self, z: np.ndarray) -> float:
        """½ ∫ (ϑ' − 1)² ds over the whole shell (B/R)."""
        p = self.split(z)
        total = 0.0
        for theta, h in zip((p["a"], p["b"], p["c"]), self.halves(p)):
            total += 0.5 * h * ((((theta @ self.d1.T) / h) - 1.0) ** 2 @ self.w)
        return float(total)


__all__ = ["CONTACTS", "Corners", "SIDES", "WholeShell"]
