"""Theory of the shell in the hole: linear response and the nonlinear elastica.

This subpackage never imports mujoco.  It is also the public function
``mjsnap.theory(phi=..., psi=..., mu_i=..., mu_e=...)`` (``api.theory``): the
package's module is callable, so the layer's folder and the API's name can be
the same without one hiding the other (``import mjsnap.theory.linear`` still works).
"""

import importlib
import sys
import types

__all__ = [
    "ElasticaPath", "ElasticaState", "LinearPrediction", "LinearResponse",
    "PathStatus", "SlipOnset", "constraint_matrix", "find_slip_onset", "follow_path",
    "linear_response", "predict", "solve_pinned",
]


#: Each name's module, imported on first use: the linear theory needs numpy only, the elastica scipy.
_LAZY = {**{n: "elastica" for n in ("ElasticaPath", "ElasticaState", "PathStatus", "follow_path", "solve_pinned")},
         **{n: "linear" for n in ("LinearPrediction", "LinearResponse", "constraint_matrix", "linear_response",
                                  "predict")},
         **{n: "onset" for n in ("SlipOnset", "find_slip_onset")}}


class _CallableTheoryPackage(types.ModuleType):
    def __getattr__(self, name: str):
        if name not in _LAZY:
            raise AttributeError(f"module {self.__name__!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(f".{_LAZY[name]}", self.__name__), name)
        setattr(self, name, value)
        return value

    def __call__(self, *, phi, psi, mu_i: float = 0.2, mu_e: float = 0.2):
        """The linear theory at one point: ``mjsnap.api.theory``."""
        from ..api import theory

        return theory(phi=phi, psi=psi, mu_i=mu_i, mu_e=mu_e)


sys.modules[__name__].__class__ = _CallableTheoryPackage
