"""Theory of the shell in the hole: linear response and the nonlinear elastica.

This subpackage never imports mujoco.
"""

from .elastica import ElasticaPath, ElasticaState, PathStatus, follow_path, solve_pinned
from .geometry import Opening
from .linear import LinearPrediction, LinearResponse, constraint_matrix, linear_response, predict
from .modes import Mode, Slip
from .onset import SlipOnset, find_slip_onset

__all__ = [
    "ElasticaPath", "ElasticaState", "LinearPrediction", "LinearResponse", "Mode", "Opening",
    "PathStatus", "Slip", "SlipOnset", "constraint_matrix", "find_slip_onset", "follow_path",
    "linear_response", "predict", "solve_pinned",
]
