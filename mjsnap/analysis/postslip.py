"""Post-slip accuracy and smoothness of a simulated force curve, against the quasi-static path.

Measures used by the benchmark (benchmarks/post_slip.py) and its CI variant:
- ``deviation``: the largest |F_sim / F_qs − 1| over an ε range (F_qs interpolated);
- ``roughness``: in windows of Δε, the standard deviation of F about a quadratic fit,
  over the window's mean F (so a smooth curve of any shape scores 0);
- ``swing``: the dominant period (time units) and the rms of F/F_qs − 1 about a quadratic over an ε range (the
  folding points' swing, benchmarks/folding.py).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PostSlipFigures:
    deviation: float                 # max |F/F_qs − 1| over the range
    window_starts: tuple[float, ...]
    roughness: tuple[float, ...]     # per window, std about a quadratic fit / mean F

    @property
    def worst_roughness(self) -> float:
        return max(self.roughness) if self.roughness else float("nan")


def post_slip_figures(eps: np.ndarray, force: np.ndarray, reference_eps: np.ndarray, reference_force: np.ndarray,
                      *, low: float = 0.05, high: float = 0.3, window: float = 0.05) -> PostSlipFigures:
    eps, force = np.asarray(eps, float), np.asarray(force, float)
    inside = (eps >= low - 1e-12) & (eps <= high + 1e-12)
    reference = np.interp(eps[inside], reference_eps, reference_force)
    deviation = float(np.max(np.abs(force[inside] / reference - 1.0)))
    starts, rough = [], []
    for start in np.arange(low, high - 1e-9, window):
        chosen = (eps >= start - 1e-12) & (eps <= start + window + 1e-12)
        if chosen.sum() < 5:
            continue
        fit = np.polyval(np.polyfit(eps[chosen], force[chosen], 2), eps[chosen])
        starts.append(float(start))
        rough.append(float(np.std(force[chosen] - fit) / np.mean(force[chosen])))
    return PostSlipFigures(deviation, tuple(starts), tuple(rough))


def swing(eps: np.ndarray, deviation: np.ndarray, speed: float, *, low: float = 0.1,
          high: float = 0.3) -> tuple[float, float]:
    """(the dominant period in time units, the rms) of ``deviation`` (F/F_qs − 1 at ``eps``) about a quadratic over
    [low, high], the indenter at ``speed``: the peak of its Hann-windowed spectrum, zero-padded 16-fold (the range
    holds only a few periods, and the unpadded bins near the peak are a period apart)."""
    grid = np.linspace(low, high, 1024)
    residual = np.interp(grid, eps, deviation)
    residual -= np.polyval(np.polyfit(grid, residual, 2), grid)
    padded = 16 * grid.size
    spectrum = np.abs(np.fft.rfft(residual * np.hanning(grid.size), padded))[48:]   # past the fit's slow remainder
    frequency = np.fft.rfftfreq(padded, grid[1] - grid[0])[48:]
    return float(1.0 / frequency[np.argmax(spectrum)] / speed), float(residual.std())
