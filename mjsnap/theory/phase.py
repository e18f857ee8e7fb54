"""Phase maps over the (Ψ̃, Φ̃) plane, from the linear theory and from the elastica."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Iterable

import contourpy
import numpy as np

from ..scenario.modes import MODE_OF_SLIP, Mode, mode_code, paper_mode_code
from ..scenario.shell import Opening
from .elastica import PathStatus, follow_path
from .linear import linear_response
from .onset import find_slip_onset

#: Code for a point whose first slip is corner slip out of the hole (not one of the paper's modes).
EDGE_OUTWARD_CODE = mode_code(Mode.EDGE_OUTWARD)
#: Code for a point where the elastica could not be followed.
UNRESOLVED_CODE = -1


@dataclass(frozen=True)
class LinearPhaseMap:
    """The linear theory on a grid: arrays of shape (len(phi), len(psi)), angles over π.

    ``mode`` holds 0 folding, 1 pinning, 2 unfolding (the paper's rule);
    ``edge_outward`` marks where the corner would need |η_e| > μ_e against sliding out.
    """

    psi: np.ndarray
    phi: np.ndarray
    eta_i: np.ndarray
    eta_e: np.ndarray
    mode: np.ndarray
    edge_outward: np.ndarray
    mu_i: float
    mu_e: float


def linear_phase_map(psi_over_pi: np.ndarray, phi_over_pi: np.ndarray, mu_i: float, mu_e: float) -> LinearPhaseMap:
    psi_grid, phi_grid = np.meshgrid(psi_over_pi, phi_over_pi)
    valid = psi_grid < phi_grid
    with np.errstate(invalid="ignore", divide="ignore"):
        response = linear_response(np.pi * psi_grid, np.pi * phi_grid)
    eta_i = np.where(valid, response.eta_i, np.nan)
    eta_e = np.where(valid, response.eta_e, np.nan)
    return LinearPhaseMap(
        psi=np.asarray(psi_over_pi, float), phi=np.asarray(phi_over_pi, float), eta_i=eta_i, eta_e=eta_e,
        mode=paper_mode_code(eta_i, eta_e, mu_i, mu_e), edge_outward=eta_e < -mu_e, mu_i=mu_i, mu_e=mu_e,
    )


@dataclass(frozen=True)
class Boundary:
    """One phase boundary: polylines in the (Ψ̃, Φ̃) plane, each of shape (k, 2)."""

    name: str
    lines: tuple[np.ndarray, ...]


def phase_boundaries(phase_map: LinearPhaseMap) -> tuple[Boundary, ...]:
    """η_i = +μ_i (closing slip at the tip), η_i = −μ_i (opening), η_e = +μ_e and η_e = −μ_e."""
    def lines(field: np.ndarray, level: float) -> tuple[np.ndarray, ...]:
        generator = contourpy.contour_generator(phase_map.psi, phase_map.phi, field)
        return tuple(np.asarray(line) for line in generator.lines(level))

    mu_i, mu_e = phase_map.mu_i, phase_map.mu_e
    return (
        Boundary("tip-inward", lines(phase_map.eta_i, mu_i)),
        Boundary("tip-outward", lines(phase_map.eta_i, -mu_i)),
        Boundary("edge-inward", lines(phase_map.eta_e, mu_e)),
        Boundary("edge-outward", lines(phase_map.eta_e, -mu_e)),
    )


@dataclass(frozen=True)
class ElasticaPhaseMap:
    """First slip along the elastica path up to ``eps_max``: arrays of shape (len(phi), len(psi)).

    ``code``: 0 folding, 1 pinning (nothing slips by eps_max), 2 unfolding,
    3 corner slip outward first, −1 unresolved.  ``onset_eps`` is NaN where nothing slips.
    """

    psi: np.ndarray
    phi: np.ndarray
    code: np.ndarray
    onset_eps: np.ndarray
    mu_i: float
    mu_e: float
    eps_max: float


def elastica_phase_map(psi_over_pi: np.ndarray, phi_over_pi: np.ndarray, mu_i: float, mu_e: float,
                       eps_max: float = 0.3, *, points: int = 31,
                       progress: Callable[[Iterable], Iterable] = iter) -> ElasticaPhaseMap:
    """Classify every grid point by the elastica's first slip up to ``eps_max``.

    ``progress`` wraps the iteration over points (pass ``tqdm.tqdm`` for a bar).
    """
    psi_over_pi, phi_over_pi = np.asarray(psi_over_pi, float), np.asarray(phi_over_pi, float)
    code = np.full((phi_over_pi.size, psi_over_pi.size), UNRESOLVED_CODE)
    onset = np.full(code.shape, np.nan)
    cells = [(i, j) for i in range(phi_over_pi.size) for j in range(psi_over_pi.size)
             if psi_over_pi[j] < phi_over_pi[i]]
    for i, j in progress(cells):
        opening = Opening(phi=np.pi * phi_over_pi[i], psi=np.pi * psi_over_pi[j])
        reachable = min(eps_max, 0.999 * opening.tip_height)
        path = follow_path(opening, reachable, points=points)
        first = find_slip_onset(path, mu_i, mu_e)
        if first is not None:
            code[i, j], onset[i, j] = mode_code(MODE_OF_SLIP[first.slip]), first.eps
        elif path.status is PathStatus.COMPLETE:
            code[i, j] = mode_code(Mode.PINNING)
    return ElasticaPhaseMap(psi_over_pi, phi_over_pi, code, onset, mu_i, mu_e, eps_max)
