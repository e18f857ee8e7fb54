"""Newton's method for one equilibrium of a quasi-static path (the insertion's ``HalfShell`` and the pull-out's
``HangingHalf`` both solve with it)."""

from __future__ import annotations

from typing import Callable

import numpy as np

NEWTON_TOLERANCE = 1e-11
RESIDUAL_TOLERANCE = 1e-8


def newton(system, z0: np.ndarray, args: tuple, admissible: Callable[[np.ndarray], bool],
           max_iterations: int) -> tuple[np.ndarray, float, bool]:
    """From ``z0``, with ``system.jacobian(z, *args)`` → (residual, Jacobian) and ``system.residual``; a step to
    an inadmissible z (a contact point off the shell) fails at once.  Returns (z, max |residual|, converged)."""
    z = z0.copy()
    for _ in range(max_iterations):
        res, jac = system.jacobian(z, *args)
        try:
            step = np.linalg.solve(jac, -res)
        except np.linalg.LinAlgError:
            return z, float(np.abs(res).max()), False
        z = z + step
        if not np.all(np.isfinite(z)) or not admissible(z):
            return z, np.inf, False
        if np.abs(step).max() < NEWTON_TOLERANCE * (1.0 + np.abs(z).max()):
            residual = float(np.abs(system.residual(z, *args)).max())
            return z, residual, residual < RESIDUAL_TOLERANCE
    return z, float(np.abs(system.residual(z, *args)).max()), False
