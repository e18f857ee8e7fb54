"""One run's results as plain data: the summary record and the force-curve table.

Pure functions (no files): the CLI, the MCAP logger and the sweep database all
build on them, so every output says the same thing.  Reproducible fields and the
machine-dependent ones (wall time, timestamps) are kept apart: ``summary`` is
byte-for-byte reproducible, ``timing`` is not.
"""

from __future__ import annotations

import math
import platform
from dataclasses import dataclass

import mujoco
import numpy as np

from . import __version__
from .classify import Classification
from .contacts import CONTACT_NAMES
from .simulate import RunOutput
from .theory.elastica import ElasticaPath, follow_path
from .theory.linear import predict
from .theory.onset import find_slip_onset


def _finite(x: float) -> float | None:
    return float(x) if x is not None and math.isfinite(x) else None


@dataclass(frozen=True)
class TheoryAtPoint:
    """What the linear theory and the elastica say about one run's parameters."""

    linear_mode: str
    linear_slip: str | None
    eta_i: float
    eta_e: float
    force_slope: float            # dF/dε of the linear theory (F_y R²/B)
    elastica_eps_first_slip: float | None
    elastica_slip: str | None
    elastica_status: str

    @classmethod
    def of(cls, run: RunOutput, path: ElasticaPath | None = None) -> "TheoryAtPoint":
        """``path``: the pinned elastica to the run's eps_max, if the caller already has it."""
        p = run.params
        op, fr = p.opening, p.friction
        linear = predict(op.psi, op.phi, fr.mu_i, fr.mu_e)
        path = path or follow_path(op, p.numerics.eps_max)
        onset = find_slip_onset(path, fr.mu_i, fr.mu_e)
        return cls(
            linear.mode.value, linear.slip.value if linear.slip else None,
            float(linear.response.eta_i), float(linear.response.eta_e), float(linear.response.force_slope),
            None if onset is None else _finite(onset.eps), None if onset is None else onset.slip.value,
            path.status.value,
        )

    def to_dict(self) -> dict:
        return dict(self.__dict__)


def versions() -> dict:
    return {"mjsnap": __version__, "mujoco": mujoco.__version__, "python": platform.python_version()}


def summary(run: RunOutput, result: Classification, theory: TheoryAtPoint) -> dict:
    """The reproducible record of one run (no wall times, no timestamps)."""
    rec = run.recording
    m = run.params.material
    peak = float(np.max(rec.force)) if len(rec.force) else float("nan")
    return {
        "mode": result.mode.value if result.mode else None,
        "status": run.status.value,
        "message": run.message,
        "reason": result.reason,
        "slip_events": [e.to_dict() for e in result.events],
        "eps_first_slip": result.eps_first_slip,
        "first_slip": result.first_event.to_dict() if result.first_event else None,
        "reverse_corner_slip": result.reverse_corner_slip,
        "peak_force": _finite(peak),
        "peak_force_N": _finite(peak * m.force_unit),
        "eps_reached": _finite(float(rec.eps[-1])) if len(rec.eps) else None,
        "tip_displacement": {"left": result.tip_displacement[0], "right": result.tip_displacement[1],
                             "left_mm": result.tip_displacement[0] * m.radius * 1e3,
                             "right_mm": result.tip_displacement[1] * m.radius * 1e3,
                             "sign": "outward positive"},
        "theory": theory.to_dict(),
        "params": run.params.to_dict(),
        "steps": run.steps,
        "versions": versions(),
        "units": {"eps": "indenter displacement / R", "force": "F_y R^2/B (both tips)", "force_N": "N",
                  "displacement_mm": "mm"},
    }


def timing(run: RunOutput) -> dict:
    """The machine-dependent part: kept out of ``summary`` so that stays reproducible."""
    return {"wall_s": run.wall_time, "steps": run.steps,
            "steps_per_s": run.steps / run.wall_time if run.wall_time > 0 else None}


def curve_columns(run: RunOutput) -> dict[str, np.ndarray]:
    """The force curve and per-contact records as named columns, in a fixed order."""
    rec = run.recording
    m = run.params.material
    columns = {
        "eps": rec.eps,
        "displacement_mm": rec.eps * m.radius * 1e3,
        "force": rec.force,
        "force_N": rec.force * m.force_unit,
        "tip_left_x": rec.tip_left[:, 0], "tip_left_y": rec.tip_left[:, 1],
        "tip_right_x": rec.tip_right[:, 0], "tip_right_y": rec.tip_right[:, 1],
    }
    for k, name in enumerate(CONTACT_NAMES):
        key = name.replace("-", "_")
        columns[f"ratio_{key}"] = rec.ratio[:, k]
        columns[f"normal_{key}"] = rec.normal_force[:, k]
        columns[f"tangential_{key}"] = rec.tangential_force[:, k]
        columns[f"velocity_{key}"] = rec.tangential_velocity[:, k]
        columns[f"arclength_{key}"] = rec.arclength[:, k]
        columns[f"slip_{key}"] = rec.slipping[:, k].astype(int)
    return columns


def format_value(x) -> str:
    """CSV text of one value: shortest round-trip repr, empty for NaN (so files are reproducible)."""
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    x = float(x)
    return "" if math.isnan(x) else repr(x)
