"""One run's result as a typed record, with its JSON summary and its curve as a table.

Pure (no files, no engine import): the CLI, the MCAP writer and the sweep database
all build on ``RunResult``, so every output says the same thing.  Reproducible
fields and the machine-dependent ones (wall time) are kept apart: ``to_dict()`` is
byte-for-byte reproducible, ``timing()`` is not.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..engines.recording import Curve, Insertion, RunStatus
from ..io.versions import versions
from ..params import RunParams
from ..results import Tabular
from ..scenario import Direction, Mode, Slip
from .classify import Classification, SlipEvent
from .insertion import insertion_summary
from .sides import side_outcomes
from .theory import TheoryAtPoint, _finite

_UNITS = {"eps": "indenter displacement / R", "force": "F_y R^2/B (both tips)", "force_N": "N",
          "displacement_mm": "mm"}


#: The arch names its modes by what its ends do on the substrate (Yoshida & Wada): the same slips as the hole's.
ARCH_MODE_NAMES = {Mode.FOLDING: "inward", Mode.UNFOLDING: "outward", Mode.PINNING: "held"}


def mode_name(mode: Mode | None, setup: str = "hole") -> str | None:
    """The mode as a set-up's records name it."""
    if mode is None:
        return None
    return ARCH_MODE_NAMES.get(mode, mode.value) if setup == "arch" else mode.value


def mode_of_name(name: str, setup: str = "hole") -> Mode:
    if setup == "arch":
        by_name = {v: k for k, v in ARCH_MODE_NAMES.items()}
        if name in by_name:
            return by_name[name]
    return Mode(name)


@dataclass(frozen=True, repr=False)
class RunResult(Tabular):
    """The outcome of one run.

    ``curve`` holds the recorded samples (``Curve``; from a sweep database only ε and
    F); ``theory`` the linear theory and pinned elastica at the same parameters.
    ``mode`` is None when the run failed (``status`` diverged), and ``message`` says why.
    """

    params: RunParams
    status: RunStatus
    message: str
    classification: Classification
    curve: Curve
    theory: TheoryAtPoint
    steps: int
    wall_time: float = field(default=0.0, compare=False)
    model_text: str = field(default="", compare=False)
    #: What came after the push of a run until the snap (``Scenario.until``): settling and extraction.
    insertion: Insertion | None = field(default=None, compare=False)

    # ------------------------------------------------------------------ the outcome

    @property
    def success(self) -> bool:
        """True unless the run failed (diverged); a run that snapped in succeeded."""
        return self.status is not RunStatus.DIVERGED

    @property
    def mode(self) -> Mode | None:
        return self.classification.mode

    @property
    def events(self) -> tuple[SlipEvent, ...]:
        return self.classification.events

    @property
    def first_event(self) -> SlipEvent | None:
        return self.classification.first_event

    @property
    def eps_first_slip(self) -> float | None:
        return self.classification.eps_first_slip

    @property
    def peak_force(self) -> float | None:
        """The largest F_y R²/B recorded (None if nothing was)."""
        return _finite(float(np.max(self.curve.force))) if len(self.curve.force) else None

    def __repr__(self) -> str:
        op, fr = self.params.opening, self.params.friction
        first = self.first_event
        slip = f", first slip {first.contact} {first.direction} at eps {first.eps_text}" if first else ""
        return (f"RunResult(phi={op.phi_over_pi:g}, psi={op.psi_over_pi:g}, mu_i={fr.mu_i:g}, mu_e={fr.mu_e:g}: "
                f"{self.status.value}, mode={self.mode.value if self.mode else None}{slip}, "
                f"{len(self.events)} slip events, {len(self.curve)} samples)")

    # ------------------------------------------------------------------ records

    def to_dict(self) -> dict:
        """The reproducible record of the run (no wall times): what summary.json holds."""
        c = self.classification
        m = self.params.material
        peak = self.peak_force
        left, right = c.tip_displacement
        return {
            "mode": mode_name(self.mode, self.params.scenario.setup),
            "status": self.status.value,
            "message": self.message,
            "reason": c.reason,
            "slip_events": [e.to_dict() for e in c.events],
            "eps_first_slip": c.eps_first_slip,
            "first_slip_censored": c.first_slip_censored,
            "first_slip": c.first_event.to_dict() if c.first_event else None,
            "reverse_corner_slip": c.reverse_corner_slip,
            "peak_force": peak,
            "peak_force_N": None if peak is None else _finite(peak * m.force_unit),
            "eps_reached": _finite(float(self.curve.eps[-1])) if len(self.curve.eps) else None,
            "tip_displacement": {"left": left, "right": right, "left_mm": left * m.radius * 1e3,
                                 "right_mm": right * m.radius * 1e3, "sign": "outward positive"},
            "theory": self.theory.to_dict(),
            "params": self.params.to_dict(),
            "steps": self.steps,
            "versions": versions(),
            "units": _UNITS,
        } | ({"sides": self.sides} if not self.params.scenario.symmetric else {}) \
          | ({"insertion": insertion_summary(self.curve, self.insertion)} if self.insertion is not None else {})

    @property
    def sides(self) -> dict:
        """Each tip's and corner's outcome, rolling and asymmetry (``analysis.sides``); the arch has no corners (its
        chord between s = ±Ψ, Ψ → 0, is the crown's turn)."""
        outcomes = side_outcomes(self.events, self.curve.vertices, self.params.opening.psi)
        if self.params.scenario.setup == "arch":
            return {k: v for k, v in outcomes.items() if not k.startswith("corner_")}
        return outcomes

    def timing(self) -> dict:
        """The machine-dependent part, kept out of ``to_dict`` so that stays reproducible."""
        return {"wall_s": self.wall_time, "steps": self.steps,
                "steps_per_s": self.steps / self.wall_time if self.wall_time > 0 else None}

    @classmethod
    def from_dict(cls, record: dict, curve: Curve, wall_time: float = 0.0) -> "RunResult":
        """A result from its ``to_dict`` record (as a sweep database stores it) and its curve."""
        params = RunParams.from_dict(record["params"])
        roles = {role.name: role for role in params.scenario.roles}
        events = tuple(SlipEvent(e["eps"], e["contact"], Slip.of(roles[e["contact"]].kind, Direction(e["direction"])),
                                 e.get("censored", False)) for e in record["slip_events"])
        tips = record["tip_displacement"]
        mode = None if record["mode"] is None else mode_of_name(record["mode"], params.scenario.setup)
        classification = Classification(mode, events,
                                        (tips["left"], tips["right"]), record["reason"])
        return cls(params, RunStatus(record["status"]), record["message"], classification,
                   Curve(np.asarray(curve.eps, float), np.asarray(curve.force, float), params.scenario.roles),
                   TheoryAtPoint.from_dict(record["theory"]), record["steps"], wall_time)

    UNITS = {"eps": "indenter displacement / R", "displacement_mm": "mm", "force": "F_y R^2/B (mean over the record)",
             "force_N": "N", "force_min": "F_y R^2/B", "force_max": "F_y R^2/B", "tip_left_x": "R", "tip_left_y": "R",
             "tip_right_x": "R", "tip_right_y": "R"}

    def columns(self) -> dict[str, np.ndarray]:
        """curve.csv's table (``curve_columns``): the result pattern's name for it."""
        return self.curve_columns()

    def curve_columns(self) -> dict[str, np.ndarray]:
        """The force curve with SI columns and the per-contact records, in curve.csv's fixed order."""
        m = self.params.material
        columns = self.curve.columns()
        si = {"displacement_mm": self.curve.eps * m.radius * 1e3, "force_N": self.curve.force * m.force_unit}
        ordered = {"eps": columns.pop("eps"), "displacement_mm": si["displacement_mm"],
                   "force": columns.pop("force"), "force_N": si["force_N"]}
        if "force_min" in columns:
            ordered |= {"force_min": columns.pop("force_min"), "force_max": columns.pop("force_max")}
        return ordered | columns
