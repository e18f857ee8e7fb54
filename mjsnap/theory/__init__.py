"""Theory of the shell in the hole: linear response, the nonlinear elastica and the quasi-static paths.

This subpackage never imports mujoco.  The linear theory at a point is the plain function
``mjsnap.linear(phi=..., psi=...)``.  Until mjsnap 0.5 the package itself stays callable as it was in 0.3
(``mjsnap.theory(phi=..., psi=...)``), with a DeprecationWarning: a callable module hid the function's
parameters from ``help`` and surprised readers.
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
        """Deprecated: ``mjsnap.linear``."""
        import warnings

        from ..api import linear

        warnings.warn("mjsnap.theory(...) is deprecated and goes in mjsnap 0.5: call mjsnap.linear(...)",
                      DeprecationWarning, stacklevel=2)
        return linear(phi=phi, psi=psi, mu_i=mu_i, mu_e=mu_e)


sys.modules[__name__].__class__ = _CallableTheoryPackage
