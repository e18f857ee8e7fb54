"""The half shell held by the hook: the discretised equations of one equilibrium of the pull-out
(``extraction`` follows them along the hook's travel; its docstring has the model).

Unknowns z = (ϑ at the Chebyshev nodes of [0, L], P_x, P_y, L, y₀): ϑ'' = P_x sin ϑ − P_y cos ϑ on [0, L],
ϑ(0) = 0, ϑ'(L) = 1, the middle at height y₀ (the hook's, the control), and rows for what meets the end
(``EndContact``).  The Jacobian is the residual's complex step: it is exact to round-off (every operation in
the residual is analytic) and, at 29 unknowns, costs about a millisecond.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from ...scenario import Opening
from ..chebyshev import _reference
from .newton import newton

NEWTON_MAX_ITERATIONS = 40
#: Complex step of the Jacobian.
COMPLEX_STEP = 1e-30


class Reach(enum.StrEnum):
    FREE = "free"
    WALL = "wall"
    VERTEX = "vertex"
    CORNER = "corner"


@dataclass(frozen=True)
class EndContact:
    """What meets the loaded part's end: ``sign`` 0 held at ``held_at`` (the wall: the tip's angle α about the
    wall's centre; the corner: its material point s_c), or sliding.  On the wall +1 is up (toward the corner);
    at the corner +1 is the insertion's "inward" (s_c grows, toward the tip), −1 "outward" (toward the middle)."""

    reach: Reach
    sign: int = 0
    held_at: float = 0.0

    @property
    def name(self) -> str:
        if self.reach in (Reach.FREE, Reach.VERTEX):
            return self.reach.value
        if self.sign == 0:
            return f"{self.reach.value} held"
        words = {Reach.WALL: {1: "up", -1: "down"}, Reach.CORNER: {1: "inward", -1: "outward"}}
        return f"{self.reach.value} sliding {words[self.reach][self.sign]}"


@dataclass(frozen=True)
class Cavity:
    """The thin-limit geometry: the corner at (x_c, 0), the wall's centre (0, y_w) and radius ρ."""

    corner_x: float
    wall_y: float
    radius: float

    @classmethod
    def of(cls, opening: Opening, cavity_radius: float) -> "Cavity":
        half = math.sin(opening.psi)
        if not cavity_radius > half:
            raise ValueError(f"cavity_radius = {cavity_radius:g} must be wider than the mouth's half width {half:g}")
        return cls(half, -math.sqrt(cavity_radius**2 - half**2), cavity_radius)

    @property
    def corner_angle(self) -> float:
        """The corner's angle α on the wall, from its bottom (α = 0) toward the corner."""
        return 0.5 * math.pi + math.atan(-self.wall_y / self.corner_x)


class HangingHalf:
    """The equations of the half shell held by the hook; z = (ϑ at ``nodes`` + 1 Chebyshev nodes of [0, L],
    P_x, P_y, L, y₀)."""

    def __init__(self, opening: Opening, cavity: Cavity, nodes: int = 24) -> None:
        self.opening, self.cavity = opening, cavity
        x, d, w = _reference(nodes)
        self.xi, self.d1, self.d2, self.w = x, d, d @ d, w
        self.n1 = nodes + 1
        self.size = self.n1 + 4

    def split(self, z: np.ndarray):
        n1 = self.n1
        return z[..., :n1], z[..., n1], z[..., n1 + 1], z[..., n1 + 2], z[..., n1 + 3]

    def natural(self, y0: float) -> np.ndarray:
        """The unloaded shell with its middle at y₀."""
        phi = self.opening.phi
        return np.concatenate([0.5 * phi * (self.xi + 1.0), [0.0, 0.0, phi, y0]])

    def end_point(self, z: np.ndarray):
        """The loaded part's end (x, y) and its tangent angle."""
        theta, _, _, length, y0 = self.split(z)
        h = 0.5 * length
        return h * (np.cos(theta) @ self.w), y0 + h * (np.sin(theta) @ self.w), theta[..., -1]

    def wall_frame(self, x, y):
        """The tip's angle α about the wall's centre, the wall's inward normal and its tangent toward the corner."""
        cav = self.cavity
        dx, dy = x, y - cav.wall_y
        r = np.sqrt(dx * dx + dy * dy)
        alpha = 0.5 * np.pi + np.arctan(dy / dx)   # = atan2(dx, −dy) on the right half (x > 0), complex-safe
        return alpha, r, (-dx / r, -dy / r), (-dy / r, dx / r)

    def residual(self, z: np.ndarray, y0_target: float, end: EndContact, mu: float) -> np.ndarray:
        theta, p_x, p_y, length, y0 = self.split(z)
        h = 0.5 * length
        d2 = (theta @ self.d2.T) / h[..., None] ** 2
        interior = slice(1, self.n1 - 1)
        ode = d2[..., interior] - p_x[..., None] * np.sin(theta[..., interior]) \
            + p_y[..., None] * np.cos(theta[..., interior])
        slope = (theta @ self.d1.T)[..., -1] / h
        x, y, angle = self.end_point(z)
        rows = [theta[..., 0], slope - 1.0, y0 - y0_target]
        phi, cav = self.opening.phi, self.cavity
        if end.reach is Reach.FREE:
            rows += [p_x, p_y, length - phi]
        elif end.reach is Reach.WALL:
            alpha, r, (nx, ny), (tx, ty) = self.wall_frame(x, y)
            rows += [length - phi, r - cav.radius]
            if end.sign:
                rows.append(p_x * tx + p_y * ty + end.sign * mu * (p_x * nx + p_y * ny))
            else:
                rows.append(alpha - end.held_at)
        elif end.reach is Reach.VERTEX:
            rows += [length - phi, x - cav.corner_x, y]
        else:
            tangential = p_x * np.cos(angle) + p_y * np.sin(angle)
            normal = -p_x * np.sin(angle) + p_y * np.cos(angle)
            rows += [x - cav.corner_x, y]
            rows.append(tangential - end.sign * mu * normal if end.sign else length - end.held_at)
        return np.concatenate([ode, np.stack(rows, axis=-1)], axis=-1)

    def jacobian(self, z: np.ndarray, *args) -> tuple[np.ndarray, np.ndarray]:
        """The residual and its complex-step Jacobian (exact to round-off: the residual is analytic)."""
        probes = z[None, :] + 1j * COMPLEX_STEP * np.eye(self.size)
        return self.residual(z, *args), (self.residual(probes, *args).imag / COMPLEX_STEP).T

    def solve(self, z0: np.ndarray, *args) -> tuple[np.ndarray, float, bool]:
        """Newton's method from ``z0``; returns (z, max |residual|, converged)."""
        return newton(self, z0, args, lambda z: 0.0 < z[self.n1 + 2] <= self.opening.phi + 1e-12, NEWTON_MAX_ITERATIONS)

    def bending_energy(self, z: np.ndarray) -> float:
        """½ ∫₀ᴸ (ϑ' − 1)² ds of the half shell (the free part carries none)."""
        theta, *_, length, _ = self.split(z)
        h = 0.5 * length
        return float(0.5 * h * (((theta @ self.d1.T) / h - 1.0) ** 2 @ self.w))


__all__ = ["Cavity", "EndContact", "HangingHalf", "Reach"]
