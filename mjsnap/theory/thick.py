"""The strip's thickness in the linear theory and the pinned elastica (issue 25, part 3).

The paper's theory puts every contact on the centreline.  A real strip (t/R = 0.026 in the paper) touches the
corners' pins with its outer surface and the indenter with its round end: ``quasistatic.system.ContactOffsets``.
The half shell's quasi-static system carries those offsets; with both contacts held it is the pinned elastica of
the thick strip, and its derivative at ε = 0 the thick linear response.  Thin offsets give back the paper's theory
(the closed-form linear response to round-off, the elastica to the collocation's accuracy:
tests/test_thick_linear.py); the simulation at the paper's strip is the reference for the thick one.
"""

from __future__ import annotations

from ..scenario import Friction, Opening
from .linear import LinearPrediction, prediction_of
from .onset import ElasticaPrediction, find_slip_onset
from .quasistatic.path import QuasiStaticPath, follow_quasistatic, held_solver
from .quasistatic.system import ContactOffsets, HalfShell


def predict_thick(opening: Opening, mu_i: float, mu_e: float, offsets: ContactOffsets) -> LinearPrediction:
    """The linear theory's verdict for a strip with ``offsets``: its response (``HalfShell.linear_response``) and
    the paper's rule on its ratios."""
    return prediction_of(HalfShell(opening, offsets=offsets).linear_response(), mu_i, mu_e)


def follow_pinned(opening: Opening, eps_max: float, offsets: ContactOffsets, *, points: int = 31) -> QuasiStaticPath:
    """The pinned path of a strip with ``offsets``: both contacts held (rolling on the pin and on the round end) at
    ``points`` equally spaced ε in [0, eps_max]."""
    return follow_quasistatic(opening, Friction(0.0, 0.0, None), eps_max, points=points, offsets=offsets, pinned=True)


def thick_elastica(opening: Opening, friction: Friction, eps_max: float, offsets: ContactOffsets, *,
                   points: int = 31) -> ElasticaPrediction:
    """The thick strip's pinned path and its first slip (the first ε where a held contact's ratio reaches its
    cone, by Brent's method on the held equilibrium, as the thin elastica's)."""
    path = follow_pinned(opening, eps_max, offsets, points=points)
    onset = find_slip_onset(path, friction.mu_i, friction.mu_e, solve=held_solver(path))
    return ElasticaPrediction(path, onset, friction.mu_i, friction.mu_e)
