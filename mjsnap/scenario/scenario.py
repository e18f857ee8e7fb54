"""A scenario: everything that defines the physical experiment, and nothing about how it is computed."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..errors import InputError
from .friction import Friction
from .loading import DisplacementRamp
from .obstacles import FlatIndenter, HoleCorners, Obstacle
from .roles import ContactRole
from .shell import Material, Opening, validate_eps_max


@dataclass(frozen=True)
class Scenario:
    """The shell in the hole: opening, material, friction, the loading, and the hole's corner radius (units of R).

    ``obstacles`` are the indenter and the hole's corners; ``roles`` their contacts,
    in the order of every per-contact array (tips, then corners).
    """

    opening: Opening
    material: Material = field(default_factory=Material)
    friction: Friction = field(default_factory=Friction)
    loading: DisplacementRamp = field(default_factory=DisplacementRamp)
    corner_radius: float = 0.005

    def __post_init__(self) -> None:
        if not (math.isfinite(self.corner_radius) and self.corner_radius > 0):
            raise InputError("corner_radius", self.corner_radius, "corner_radius > 0")
        validate_eps_max(self.loading.eps_max, self.opening)

    @property
    def obstacles(self) -> tuple[Obstacle, ...]:
        return FlatIndenter(), HoleCorners(self.opening.psi, self.corner_radius)

    @property
    def roles(self) -> tuple[ContactRole, ...]:
        return tuple(role for obstacle in self.obstacles for role in obstacle.roles)
