"""mjsnap: the mechanics of snap-fits, a curved elastic shell pressed into a rigid hole.

The public API (keyword-only; angles over π, or strings with a unit)::

    import mjsnap
    r = mjsnap.run(phi=0.75, psi=0.15, eps_max=0.05)     # MuJoCo run -> RunResult
    mjsnap.theory(phi=0.75, psi=0.15).eta_e                # linear theory -> LinearPrediction
    mjsnap.elastica(phi=0.75, psi=0.15)                    # pinned elastica -> ElasticaPrediction
    mjsnap.quasistatic(phi=0.6, psi=0.15)                  # contacts that slide -> QuasiStaticPath
    mjsnap.sweep(phi="0.55:0.9:4", psi=0.15, db="s.db")    # many runs into a database
    mjsnap.compare(mjsnap.load_sweep("s.db"))               # against the theory

The layers behind it: ``scenario`` (what is simulated), ``theory``, ``engines``,
``analysis``, ``io``, ``batch``, ``studies``, ``plots``, ``cli``.
"""

# ``mjsnap.theory`` is both the theory layer's package and, being a callable module, the public
# function ``theory(phi=..., psi=...)`` (see theory/__init__.py).
from . import theory
from ._version import __version__
from .analysis.compare import Comparison
from .analysis.result import RunResult
from .api import SweepResults, compare, elastica, load_sweep, quasistatic, run, run_params, sweep
from .errors import InputError
from .scenario import Material, Mode

__all__ = [
    "Comparison", "InputError", "Material", "Mode", "RunResult", "SweepResults", "__version__", "compare",
    "elastica", "load_sweep", "quasistatic", "run", "run_params", "sweep", "theory",
]
