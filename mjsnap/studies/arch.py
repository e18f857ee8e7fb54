"""The arch on a frictional substrate (Yoshida & Wada, arXiv:2311.11504): its figure from the theory."""

from __future__ import annotations

import math

import numpy as np

from .. import plots
from ..theory.arch import PUBLISHED_MU_C, PUBLISHED_PHI_C_DEG, THRESHOLD_MU, threshold_phi, two_hinged_arch_eta


def arch_figure(points=()):
    """The (Φ, μ) map of the ends' first slip with Φ_c, μ_c and the published thresholds; ``points`` are
    simulated (Φ/π, μ, mode) to overlay."""
    phi = np.linspace(0.5, 0.999, 400)
    eta = np.array([two_hinged_arch_eta(math.pi * p) for p in phi])
    return plots.arch_phase_figure(phi, np.linspace(0.0, 0.8, 300), eta, phi_c=threshold_phi() / math.pi,
                                   mu_c=THRESHOLD_MU, published=(PUBLISHED_PHI_C_DEG / 180, PUBLISHED_MU_C),
                                   points=points)
