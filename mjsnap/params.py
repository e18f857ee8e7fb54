"""One run's parameters: the scenario (what is simulated) and the engine's numerics (how).

Frozen and validated once, at construction.  The simulator works in units of R
(length), B/R² (force) and a time unit set by a linear mass density of 1; results
are converted to SI at the edge.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, replace

from .engines.mujoco.numerics import Numerics
from .engines.mujoco.partition import corner_centred_partition
from .errors import InputError
from .scenario import DisplacementRamp, Friction, Material, Opening, Scenario

#: The longest run accepted: 2e7 steps is about half an hour at this machine's 11k steps/s.
MAX_STEPS = 2e7
#: What computes a run: MuJoCo (the simulation), or the theory's quasi-static path (``engines.quasistatic``).
ENGINES = ("mujoco", "quasistatic")


@dataclass(frozen=True)
class RunParams:
    """Everything that defines one run."""

    scenario: Scenario
    numerics: Numerics = field(default_factory=Numerics)
    engine: str = "mujoco"

    def __post_init__(self) -> None:
        corner_centred_partition(self.opening.phi, self.opening.psi, self.numerics.segments // 2,   # raises if N is
                                 self.numerics.corner_link_ratio)                               # too few
        self._check_length()
        self._check_engine()

    def _check_engine(self) -> None:
        if self.engine not in ENGINES:
            raise InputError("engine", self.engine, " or ".join(ENGINES))
        s = self.scenario
        if self.engine == "quasistatic" and not (s.setup == "hole" and s.symmetric and s.until == "eps_max"
                                                 and s.cavity_radius is None):
            raise InputError("engine", self.engine, "mujoco here: the quasi-static engine follows the symmetric "
                                                    "hole to eps_max (no arch, per-side friction, offset or cavity)")

    @property
    def opening(self) -> Opening:
        return self.scenario.opening

    @property
    def material(self) -> Material:
        return self.scenario.material

    @property
    def friction(self) -> Friction:
        return self.scenario.friction

    @property
    def loading(self) -> DisplacementRamp:
        return self.scenario.loading

    def _check_length(self) -> None:
        """Refuse a run that would take more than MAX_STEPS steps (a tiny speed is valid but never ends)."""
        load, dt = self.loading, self.numerics.timestep
        ramp_steps = 0.5 * load.ramp_time / dt
        if ramp_steps > MAX_STEPS:
            if load.ramp_time == DisplacementRamp().ramp_time:   # the default ramp: the time step is what was changed
                raise InputError("timestep", dt, f"timestep >= {0.5 * load.ramp_time / MAX_STEPS:.3g} (the loading's "
                                                 f"ramp of {load.ramp_time:g} time units alone would take "
                                                 f"{ramp_steps:.2g} steps; at most {MAX_STEPS:.0e} a run)")
            raise InputError("ramp_time", load.ramp_time, f"ramp_time <= {2 * MAX_STEPS * dt:.3g} "
                                                          f"(at most {MAX_STEPS:.0e} steps a run)")
        steps = load.eps_max / load.speed / dt + ramp_steps
        if steps > MAX_STEPS:
            slowest = load.eps_max / ((MAX_STEPS - ramp_steps) * dt)
            raise InputError("speed", load.speed, f"speed >= {slowest:.3g} with eps_max = {load.eps_max:g} and timestep = "
                                                  f"{dt:g} (the run would take {steps:.2g} steps; at most {MAX_STEPS:.0e})")

    @classmethod
    def of(cls, opening: Opening, *, numerics: Numerics | None = None, **scenario) -> "RunParams":
        """A run at ``opening``; ``scenario`` holds Scenario's other fields (material, friction, loading, ...)."""
        return cls(Scenario(opening, **scenario), numerics or Numerics())

    @classmethod
    def from_si(cls, *, length: float, mouth_half_width: float, material: Material = Material(),
                numerics: Numerics | None = None, **scenario) -> "RunParams":
        """From the half length L and the mouth's half width W, in metres."""
        if not 0 < mouth_half_width < material.radius:
            raise InputError("W", mouth_half_width, f"0 < W < R = {material.radius:g} m")
        phi_over_pi = length / material.radius / math.pi
        psi_over_pi = math.asin(mouth_half_width / material.radius) / math.pi
        return cls.of(Opening.from_over_pi(phi_over_pi, psi_over_pi), material=material, numerics=numerics, **scenario)

    def to_plate(self) -> "RunParams":
        """The same run with the indenter allowed as deep as the plate (``Scenario.plate_eps``): where a run
        until the snap stops pushing unless told otherwise."""
        return self.with_changes(loading=replace(self.loading, eps_max=self.scenario.plate_eps))

    def with_changes(self, **changes) -> "RunParams":
        """A copy with scenario fields (``opening``, ``friction``, ``loading``, ...) or ``numerics`` replaced."""
        numerics, engine = changes.pop("numerics", self.numerics), changes.pop("engine", self.engine)
        return RunParams(replace(self.scenario, **changes), numerics, engine)

    def to_dict(self) -> dict:
        """A JSON-ready record, angles both over π and in radians, with SI lengths."""
        m, op = self.material, self.opening
        return {
            "phi": op.phi_over_pi, "psi": op.psi_over_pi, "phi_rad": op.phi, "psi_rad": op.psi,
            "material": asdict(m), "bending_modulus": m.bending_modulus,
            "half_length_L": m.radius * op.phi, "mouth_half_width_W": m.radius * math.sin(op.psi),
            "friction": self.friction.to_dict(), "loading": self.loading.to_dict(),
            "obstacles": [o.to_dict() for o in self.scenario.obstacles],
            "numerics": asdict(self.numerics),
        } | ({"setup": self.scenario.setup} if self.scenario.setup != "hole" else {}) \
          | ({"until": self.scenario.until} if self.scenario.until != "eps_max" else {}) \
          | ({"rest_turn": self.scenario.rest_turn} if self.scenario.rest_turn else {}) \
          | ({"level_rest": False} if not self.scenario.level_rest else {}) \
          | ({"engine": self.engine} if self.engine != "mujoco" else {})   # as before, if unused

    @classmethod
    def from_dict(cls, record: dict) -> "RunParams":
        """The inverse of ``to_dict`` (for results read back from files and databases)."""
        loading = {k: v for k, v in record["loading"].items() if k != "protocol"}
        corners = next(o for o in record["obstacles"] if o["kind"] in ("hole-corners", "hole-cavity", "point-indenter"))
        opening = Opening.from_over_pi(record["phi"], record["psi"], warn=False)
        return cls(Scenario(opening, Material(**record["material"]), Friction(**record["friction"]),
                            DisplacementRamp(**loading), corners["radius"], record.get("setup", "hole"),
                            corners.get("offset", 0.0), corners.get("cavity_radius"), record.get("until", "eps_max"),
                            record.get("rest_turn", 0.0), record.get("level_rest", True)),
                   # a record from before the corner link was shortened had equal links, one from before the
                   # strip's damping every hinge at the joints' damping, and one from before the wall's hold the
                   # wall's slow friction reference throughout
                   Numerics(**{"corner_link_ratio": 1.0, "bending_damping": None, "held_friction_steps": None,
                               **record["numerics"]}),
                   record.get("engine", "mujoco"))
