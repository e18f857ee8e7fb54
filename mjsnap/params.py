"""Run parameters: frozen dataclasses, validated once at construction.

The simulator works in units of R (length), B/R² (force) and a time unit set by a
linear mass density of 1; results are converted to SI at the edge.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

from .errors import InputError
from .partition import corner_centred_partition
from .theory.geometry import Opening, validate_eps_max, validate_friction


@dataclass(frozen=True)
class Material:
    """The strip's SI properties; defaults are the paper's PETG strip."""

    youngs_modulus: float = 2.2e9   # E [Pa]
    thickness: float = 0.5e-3       # t [m]
    width: float = 9e-3             # b [m]
    radius: float = 19e-3           # R [m], natural radius of curvature (= hole radius)

    def __post_init__(self) -> None:
        for name in ("youngs_modulus", "thickness", "width", "radius"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise InputError(name, value, f"{name} > 0")
        if self.thickness >= 0.2 * self.radius:
            raise InputError("thickness", self.thickness, f"thickness < 0.2 R = {0.2 * self.radius:g} m (a thin shell)")

    @property
    def bending_modulus(self) -> float:
        """B = E t³ b / 12 [N m²]."""
        return self.youngs_modulus * self.thickness**3 * self.width / 12.0

    @property
    def force_unit(self) -> float:
        """B/R² [N]: the rescaled force's unit."""
        return self.bending_modulus / self.radius**2

    @property
    def half_thickness(self) -> float:
        """t/(2R): the capsules' radius in units of R."""
        return 0.5 * self.thickness / self.radius


@dataclass(frozen=True)
class Friction:
    """Static coefficients at the indenter (μ_i) and the corners (μ_e).

    ``kinetic_ratio`` is the kinetic/static ratio applied while a contact slides
    (the paper uses 0.8); None keeps the static coefficient throughout.
    """

    mu_i: float = 0.2
    mu_e: float = 0.2
    kinetic_ratio: float | None = 0.8

    def __post_init__(self) -> None:
        validate_friction("mu_i", self.mu_i)
        validate_friction("mu_e", self.mu_e)
        if self.kinetic_ratio is not None and not 0.0 < self.kinetic_ratio <= 1.0:
            raise InputError("kinetic_ratio", self.kinetic_ratio, "0 < kinetic_ratio <= 1")


@dataclass(frozen=True)
class Numerics:
    """Discretisation and loading.  Defaults are justified by benchmarks/convergence.py.

    ``speed`` is the indenter speed in R per time unit, reached smoothly over
    ``ramp_time`` (so the start does not ring the shell's lowest mode);
    ``record_spacing`` is the ε interval between recorded samples.
    """

    segments: int = 60
    timestep: float = 2e-3
    speed: float = 0.02
    ramp_time: float = 10.0
    eps_max: float = 0.3
    armature: float = 1e-4
    damping: float = 0.02
    record_spacing: float = 0.002
    pin_radius: float = 0.005

    def __post_init__(self) -> None:
        if not (isinstance(self.segments, int) and self.segments >= 8 and self.segments % 2 == 0):
            raise InputError("segments", self.segments, "an even integer >= 8")
        for name in ("timestep", "speed", "record_spacing", "pin_radius"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise InputError(name, value, f"{name} > 0")
        for name in ("armature", "damping", "ramp_time"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise InputError(name, value, f"{name} >= 0")
        if self.timestep > 5e-3:
            raise InputError("timestep", self.timestep, "timestep <= 5e-3 (explicit joint springs go unstable)")


#: The longest run accepted: 2e7 steps is about half an hour at this machine's 11k steps/s.
MAX_STEPS = 2e7


@dataclass(frozen=True)
class RunParams:
    """Everything that defines one run."""

    opening: Opening
    material: Material = field(default_factory=Material)
    friction: Friction = field(default_factory=Friction)
    numerics: Numerics = field(default_factory=Numerics)

    def __post_init__(self) -> None:
        validate_eps_max(self.numerics.eps_max, self.opening)
        corner_centred_partition(self.opening.phi, self.opening.psi, self.numerics.segments // 2)  # raises if N is too few
        self._check_length()

    def _check_length(self) -> None:
        """Refuse a run that would take more than MAX_STEPS steps (a tiny speed is valid but never ends)."""
        n = self.numerics
        ramp_steps = 0.5 * n.ramp_time / n.timestep
        if ramp_steps > MAX_STEPS:
            raise InputError("ramp_time", n.ramp_time, f"ramp_time <= {2 * MAX_STEPS * n.timestep:.3g} "
                                                       f"(at most {MAX_STEPS:.0e} steps a run)")
        steps = n.eps_max / n.speed / n.timestep + ramp_steps
        if steps > MAX_STEPS:
            slowest = n.eps_max / ((MAX_STEPS - ramp_steps) * n.timestep)
            raise InputError("speed", n.speed, f"speed >= {slowest:.3g} with eps_max = {n.eps_max:g} and timestep = "
                                               f"{n.timestep:g} (the run would take {steps:.2g} steps; at most "
                                               f"{MAX_STEPS:.0e})")

    @classmethod
    def from_si(cls, *, length: float, mouth_half_width: float, material: Material = Material(),
                friction: Friction = Friction(), numerics: Numerics = Numerics()) -> "RunParams":
        """From the half length L and the mouth's half width W, in metres."""
        if not 0 < mouth_half_width < material.radius:
            raise InputError("W", mouth_half_width, f"0 < W < R = {material.radius:g} m")
        phi_over_pi = length / material.radius / math.pi
        psi_over_pi = math.asin(mouth_half_width / material.radius) / math.pi
        return cls(Opening.from_over_pi(phi_over_pi, psi_over_pi), material, friction, numerics)

    def to_dict(self) -> dict:
        """A JSON-ready record, angles both over π and in radians, with SI lengths."""
        m = self.material
        return {
            "phi": self.opening.phi_over_pi, "psi": self.opening.psi_over_pi,
            "phi_rad": self.opening.phi, "psi_rad": self.opening.psi,
            "material": asdict(m), "bending_modulus": m.bending_modulus,
            "half_length_L": m.radius * self.opening.phi, "mouth_half_width_W": m.radius * math.sin(self.opening.psi),
            "friction": asdict(self.friction), "numerics": asdict(self.numerics),
        }
