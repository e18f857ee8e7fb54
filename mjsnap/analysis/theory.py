"""The theory at one run's parameters, computed in one place for every output (summary, figures, sweeps)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..scenario import MODE_OF_SLIP, Friction, Mode, Opening, Slip
from ..theory.elastica import ElasticaPath, PathStatus, follow_path
from ..theory.linear import LinearPrediction, predict
from ..theory.onset import find_slip_onset


def _finite(x: float | None) -> float | None:
    return float(x) if x is not None and math.isfinite(x) else None


@dataclass(frozen=True)
class TheoryAtPoint:
    """What the linear theory and the pinned elastica say at one point.

    ``elastica_mode`` is the mode the elastica's first slip up to ``eps_max`` starts
    (``MODE_OF_SLIP``): pinning if nothing slips, None where the path could not be followed.
    """

    linear_mode: str
    linear_slip: str | None
    eta_i: float
    eta_e: float
    force_slope: float            # dF/dε of the linear theory (F_y R²/B)
    elastica_eps_first_slip: float | None
    elastica_slip: str | None
    elastica_status: str
    path: ElasticaPath | None = field(default=None, repr=False, compare=False)

    @classmethod
    def of(cls, opening: Opening, friction: Friction, eps_max: float) -> "TheoryAtPoint":
        linear = predict(opening.psi, opening.phi, friction.mu_i, friction.mu_e)
        path = follow_path(opening, eps_max)
        return cls.from_parts(linear, path, friction)

    @classmethod
    def from_parts(cls, linear: LinearPrediction, path: ElasticaPath, friction: Friction) -> "TheoryAtPoint":
        onset = find_slip_onset(path, friction.mu_i, friction.mu_e)
        return cls(
            linear.mode.value, linear.slip.value if linear.slip else None,
            float(linear.eta_i), float(linear.eta_e), float(linear.force_slope),
            None if onset is None else _finite(onset.eps), None if onset is None else onset.slip.value,
            path.status.value, path,
        )

    @property
    def elastica_mode(self) -> Mode | None:
        if self.elastica_slip is not None:
            return MODE_OF_SLIP[Slip(self.elastica_slip)]
        return Mode.PINNING if self.elastica_status == PathStatus.COMPLETE.value else None

    def to_dict(self) -> dict:
        return {k: v for k, v in self.__dict__.items() if k != "path"}

    @classmethod
    def from_dict(cls, record: dict) -> "TheoryAtPoint":
        return cls(**record)
