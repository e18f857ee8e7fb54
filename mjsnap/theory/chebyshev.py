"""Chebyshev–Lobatto collocation on an interval: nodes, differentiation and quadrature.

The elastica's solution is analytic on each side of the corner, so spectral
collocation converges geometrically: 20 nodes per side reach round-off.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np


@lru_cache(maxsize=8)
def _reference(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Nodes x_j = −cos(πj/n) on [−1, 1] (increasing), differentiation matrix, Clenshaw–Curtis weights."""
    j = np.arange(n + 1)
    x = -np.cos(np.pi * j / n)
    c = np.where((j == 0) | (j == n), 2.0, 1.0) * (-1.0) ** j
    dx = x[:, None] - x[None, :] + np.eye(n + 1)
    d = np.outer(c, 1.0 / c) / dx
    d -= np.diag(d.sum(axis=1))  # negative-sum trick: rows of D annihilate constants exactly
    theta = np.pi * j / n
    w = np.zeros(n + 1)
    v = np.ones(n - 1)
    interior = theta[1:-1]
    if n % 2 == 0:
        w[0] = w[n] = 1.0 / (n * n - 1)
        for k in range(1, n // 2):
            v -= 2.0 * np.cos(2 * k * interior) / (4 * k * k - 1)
        v -= np.cos(n * interior) / (n * n - 1)
    else:
        w[0] = w[n] = 1.0 / (n * n)
        for k in range(1, (n - 1) // 2 + 1):
            v -= 2.0 * np.cos(2 * k * interior) / (4 * k * k - 1)
    w[1:-1] = 2.0 * v / n
    for array in (x, d, w):
        array.flags.writeable = False
    return x, d, w


@dataclass(frozen=True)
class Grid:
    """Collocation on [a, b]: ``nodes`` (n+1,), ``d1`` and ``d2`` (n+1, n+1), ``weights`` (n+1,)."""

    a: float
    b: float
    nodes: np.ndarray
    d1: np.ndarray
    d2: np.ndarray
    weights: np.ndarray

    @classmethod
    def on(cls, a: float, b: float, n: int) -> "Grid":
        x, d, w = _reference(n)
        half = 0.5 * (b - a)
        d1 = d / half
        return cls(a=a, b=b, nodes=a + half * (x + 1.0), d1=d1, d2=d1 @ d1, weights=w * half)

    def interpolate(self, values: np.ndarray, points: np.ndarray) -> np.ndarray:
        """Barycentric interpolation of nodal ``values`` at ``points`` inside [a, b]."""
        n = self.nodes.size - 1
        bary = (-1.0) ** np.arange(n + 1)
        bary[0] *= 0.5
        bary[-1] *= 0.5
        diff = points[:, None] - self.nodes[None, :]
        exact = np.isclose(diff, 0.0, atol=1e-14)
        diff[exact] = 1.0
        kernel = bary / diff
        result = (kernel @ values) / kernel.sum(axis=1)
        rows, cols = np.nonzero(exact)
        result[rows] = values[cols]
        return result
