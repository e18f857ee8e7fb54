"""Theory of the shell in the hole: linear response and the nonlinear elastica.

This subpackage never imports mujoco.  It is also the public function
``mjsnap.theory(phi=..., psi=..., mu_i=..., mu_e=...)`` (``api.theory``): the
package's module is callable, so the layer's folder and the API's name can be
the same without one hiding the other (``import mjsnap.theory.linear`` still works).
"""

import sys
import types

from .elastica import ElasticaPath, ElasticaState, PathStatus, follow_path, solve_pinned
from .linear import LinearPrediction, LinearResponse, constraint_matrix, linear_response, predict
from .onset import SlipOnset, find_slip_onset

__all__ = [
    "ElasticaPath", "ElasticaState", "LinearPrediction", "LinearResponse",
    "PathStatus", "SlipOnset", "constraint_matrix", "find_slip_onset", "follow_path",
    "linear_response", "predict", "solve_pinned",
]


class _CallableTheoryPackage(types.ModuleType):
    def __call__(self, *, phi, psi, mu_i: float = 0.2, mu_e: float = 0.2):
        """The linear theory at one point: ``mjsnap.api.theory``."""
        from ..api import theory

        return theory(phi=phi, psi=psi, mu_i=mu_i, mu_e=mu_e)


sys.modules[__name__].__class__ = _CallableTheoryPackage
