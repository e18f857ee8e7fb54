"""mjsnap: the mechanics of snap-fits, a curved elastic shell pressed into a rigid hole.

The public API (keyword-only; angles over π, or strings with a unit)::

    import mjsnap
    r = mjsnap.run(phi=0.75, psi=0.15, eps_max=0.05)     # MuJoCo run -> RunResult
    mjsnap.linear(phi=0.75, psi=0.15).eta_e                # linear theory -> LinearPrediction
    mjsnap.elastica(phi=0.75, psi=0.15)                    # pinned elastica -> ElasticaPrediction
    mjsnap.quasistatic(phi=0.6, psi=0.15)                  # contacts that slide -> QuasiStaticPath
    mjsnap.sweep(phi="0.55:0.9:4", psi=0.15, db="s.db")    # many runs into a database
    mjsnap.compare(mjsnap.load_sweep("s.db"))               # against the theory

The layers behind it: ``scenario`` (what is simulated), ``theory``, ``engines``,
``analysis``, ``io``, ``batch``, ``studies``, ``plots``, ``cli``.
"""

# ``mjsnap.theory`` is the theory layer's package (callable until 0.5, deprecated: see theory/__init__.py)
from . import theory
from ._version import __version__
from .errors import InputError

__all__ = [
    "Comparison", "InputError", "Material", "Mode", "RunResult", "SweepResults", "__version__", "arch", "compare",
    "elastica", "linear", "load_sweep", "quasistatic", "run", "run_params", "sweep", "theory",
]

#: Where each public name lives, imported on first use (PEP 562): ``import mjsnap`` and the command line's
#: ``--help`` then load neither scipy nor matplotlib nor MuJoCo.
_LAZY = {"Comparison": "analysis.compare", "RunResult": "analysis.result", "Material": "scenario", "Mode": "scenario",
         **{name: "api" for name in ("SweepResults", "arch", "compare", "elastica", "linear", "load_sweep", "quasistatic",
                                     "run", "run_params", "sweep")}}


def __getattr__(name: str):
    if name not in _LAZY:
        raise AttributeError(f"module 'mjsnap' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
