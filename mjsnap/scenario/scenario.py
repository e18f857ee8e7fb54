"""A scenario: everything that defines the physical experiment, and nothing about how it is computed."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..errors import InputError, require_real
from .friction import Friction
from .loading import DisplacementRamp, default_speed
from .obstacles import FlatIndenter, HoleCavity, HoleCorners, Obstacle, PointIndenter
from .roles import ContactRole
from .shell import Material, Opening, validate_eps_max

SETUPS = ("hole", "arch")
#: How far a run goes: to the loading's eps_max (the paper's protocol); until the shell has snapped into the
#: hole's cavity and come to rest (or is squashed); or that, and then pulled out again by a hook.
UNTIL = ("eps_max", "snap", "extract")
#: The largest turn of the rest accepted (rad): an imperfection, small; at 0.1 the tips move 0.19 R.
MAX_REST_TURN = 0.1
#: The arch's indenter: one round pin at the crown (``PointIndenter``), placed as a hole's corner at
#: Ψ_a = 1e-4 π: the theory's Ψ → 0, where the hole's linear theory is the single-point arch's to O(Ψ_a).
#: It holds (μ = 1000): the crown rolls on it but does not slide.
ARCH_INDENTER_PSI, ARCH_INDENTER_MU = 1e-4, 1000.0


#: The largest corner radius (units of R): a rounded edge, not a second cylinder.
MAX_CORNER_RADIUS = 0.1


#: The shallowest arch (Φ/π): below it the closed form's terms cancel to round-off (at 1e-5 it is off by 1e7, at
#: 1e-6 it divides by zero), and an arch that shallow is a flat strip.
ARCH_MIN_PHI = 0.05


def validate_arch_phi(phi_over_pi: float) -> None:
    if not (isinstance(phi_over_pi, (int, float)) and ARCH_MIN_PHI <= phi_over_pi < 1.0):
        raise InputError("phi", phi_over_pi, f"{ARCH_MIN_PHI:g} <= phi < 1 (Φ/π) for the arch: an open arc, not flat")


def arch_scenario(phi_over_pi: float, mu: float, *, kinetic_ratio: float | None = 0.8,
                  material: Material | None = None, loading: DisplacementRamp | None = None,
                  ends: dict | None = None) -> "Scenario":
    """Yoshida & Wada's arch on a substrate of friction ``mu``, pushed at its middle (arXiv:2311.11504).

    Upside down, it is the hole problem with the mouth closed: the flat indenter is the substrate
    (relative motion is all that matters without gravity), and the corners merge into the indenter.
    ``ends``: ``mu_i_left`` / ``mu_i_right``, one end's friction other than ``mu`` (a rougher patch of substrate:
    the imperfection that makes the arch lean at its bifurcation).
    """
    validate_arch_phi(phi_over_pi)
    opening = Opening.from_over_pi(phi_over_pi, ARCH_INDENTER_PSI, warn=False)
    return Scenario(opening, material or Material(), Friction(mu, ARCH_INDENTER_MU, kinetic_ratio, **(ends or {})),
                    loading or DisplacementRamp(), setup="arch")


def max_offset(opening: Opening, reach: float) -> float:
    """The largest |offset| (units of R) that leaves both corners under the unloaded shell.

    On the unloaded arc (its outer surface grown by the pin, ``reach`` = t/2R + pin radius beyond
    the centreline): the mouth keeps its half width (1 + reach) sin Ψ, the nearer corner touches,
    and the farther one must lie at an angle below Φ from the arc's centre, and no farther out than
    the arc reaches sideways.  Bisection: the far corner's angle grows with the offset.
    """
    radius = 1.0 + reach
    half_width = radius * math.sin(opening.psi)

    def far_angle(offset: float) -> float:
        nearer = half_width - offset
        return math.atan2(half_width + offset, math.sqrt(max(radius**2 - nearer**2, 0.0)))

    if far_angle(0.0) >= opening.phi:
        return 0.0
    low, high = 0.0, radius * math.sin(min(opening.phi, 0.5 * math.pi)) - half_width
    for _ in range(60):
        middle = 0.5 * (low + high)
        low, high = (middle, high) if far_angle(middle) < opening.phi else (low, middle)
    return low


@dataclass(frozen=True)
class Scenario:
    """The shell in the hole: opening, material, friction, the loading, and the hole's corner radius (units of R).

    ``obstacles`` are the indenter and the hole's corners; ``roles`` their contacts,
    in the order of every per-contact array (tips, then corners).
    """

    opening: Opening
    material: Material = field(default_factory=Material)
    friction: Friction = field(default_factory=Friction)
    #: None: the ramp at the speed for ``until`` (``default_speed``: half the paper's until the snap or the pull-out)
    loading: DisplacementRamp | None = None
    corner_radius: float = 0.005
    #: ``hole`` (the paper's set-up) or ``arch`` (the shell on a flat frictional substrate, pushed at its middle:
    #: ``arch_scenario``).
    setup: str = "hole"
    #: How far the shell's axis is to the right of the hole's (units of R): a misaligned shell.
    offset: float = 0.0
    #: The hole's round cavity below the mouth, its radius in units of R (None: the corners only; R with
    #: ``until`` snap or extract).
    cavity_radius: float | None = None
    #: One of ``UNTIL``.  Past eps_max, the loading's eps_max is the deepest the indenter may go.
    until: str = "eps_max"
    #: With ``until`` extract: the resting shell turned by this angle (rad, counter-clockwise) about the cavity's
    #: centre before the hook takes hold, a seat's imperfection; the right tip rises by about R sin Φ of it and the
    #: left one falls as much (README, "The pull-out of a turned rest").  From level, with ``level_rest``.
    rest_turn: float = 0.0
    #: With ``until`` extract: turn the rest level (its tips at one height) before the hook takes hold.  Along a
    #: wall of its own radius a turn of the rest costs nothing, so the snap-in leaves it turned by as much as its
    #: dynamics, seeded by rounding, happen to: a state that dt, the speed or N re-deal, which the symmetric pull-out
    #: path does not have and which can lock the pull-out (README).  False keeps the turn the snap-in left.
    level_rest: bool = True

    def __post_init__(self) -> None:
        # pins wider than this overlap under the mouth (their centres are (1 + t/2R + r) sin Ψ off the axis)
        sin_psi = math.sin(self.opening.psi)
        apart = (1.0 + self.material.half_thickness) * sin_psi / (1.0 - sin_psi) if sin_psi < 1.0 else math.inf
        # the arch's indenter is one pin (PointIndenter): no two pins to keep apart
        widest = min(apart, MAX_CORNER_RADIUS) if self.setup == "hole" else MAX_CORNER_RADIUS
        require_real("corner_radius", self.corner_radius, f"0 < corner_radius <= {widest:.4g} (R)")
        require_real("offset", self.offset, "the shell's axis off the hole's (R)")
        if self.cavity_radius is not None:
            require_real("cavity_radius", self.cavity_radius, "the cavity's radius over R, or None")
        if not (math.isfinite(self.corner_radius) and 0 < self.corner_radius <= widest):
            raise InputError("corner_radius", self.corner_radius, f"0 < corner_radius <= {widest:.4g} (R): pins no wider "
                             "than a tenth of R, and apart under the mouth")
        if self.setup not in SETUPS:
            raise InputError("scenario", self.setup, f"one of {', '.join(SETUPS)}")
        if self.offset != 0.0 and self.setup != "hole":
            raise InputError("offset", self.offset, f"offset = 0 with scenario {self.setup} (it has no hole to miss)")
        bound = max_offset(self.opening, self.material.half_thickness + self.corner_radius)
        if not (math.isfinite(self.offset) and abs(self.offset) < bound):
            raise InputError("offset", self.offset, f"|offset| < {bound:.4g} (R) at phi = {self.opening.phi_over_pi:.4g}, "
                             f"psi = {self.opening.psi_over_pi:.4g}: both corners under the shell")
        if self.until not in UNTIL:
            raise InputError("until", self.until, f"one of {', '.join(UNTIL)}")
        require_real("rest_turn", self.rest_turn, "the rest's turn before the pull-out (rad)")
        if not (math.isfinite(self.rest_turn) and abs(self.rest_turn) <= MAX_REST_TURN):
            raise InputError("rest_turn", self.rest_turn, f"|rest_turn| <= {MAX_REST_TURN:g} (rad; a seat's imperfection)")
        if self.rest_turn and self.until != "extract":
            raise InputError("rest_turn", self.rest_turn, f"0, or until = extract (nothing pulls with until = {self.until})")
        if not isinstance(self.level_rest, bool):
            raise InputError("level_rest", self.level_rest, "True or False")
        if not self.level_rest and self.until != "extract":
            raise InputError("level_rest", self.level_rest, f"True, or until = extract (nothing pulls with until = "
                             f"{self.until})")
        if self.friction.pulls_otherwise and self.until != "extract":
            name = "pull_mu_e" if self.friction.pull_mu_e is not None else "pull_kinetic_ratio"
            raise InputError(name, getattr(self.friction, name),
                             f"none, or until = extract (nothing pulls with until = {self.until})")
        if self.loading is None:
            object.__setattr__(self, "loading", DisplacementRamp(speed=default_speed(self.until)))
        if self.until != "eps_max" and self.cavity_radius is None:
            object.__setattr__(self, "cavity_radius", 1.0)   # the snap needs the cavity to catch the shell
        if self.cavity_radius is not None:
            self._check_cavity()
        validate_eps_max(self.loading.eps_max, self.opening)
        if self.until != "eps_max" and self.loading.eps_max > self.plate_eps + 1e-12:
            raise InputError("eps_max", self.loading.eps_max, f"eps_max <= {self.plate_eps:.4g} with until = "
                             f"{self.until}: the indenter one strip thickness above the plate (the default)")

    def _check_cavity(self) -> None:
        if self.setup != "hole":
            raise InputError("cavity_radius", self.cavity_radius, f"no cavity with scenario {self.setup}")
        # the mouth's half width, to the pins' centres, on the unloaded arc (the engine's chain is within 1e-3)
        mouth = (1.0 + self.material.half_thickness + self.corner_radius) * math.sin(self.opening.psi)
        if not (math.isfinite(self.cavity_radius) and mouth < self.cavity_radius <= 10.0):
            raise InputError("cavity_radius", self.cavity_radius, f"{mouth:.4g} < cavity_radius <= 10 (R): wider than "
                             f"the mouth at psi = {self.opening.psi_over_pi:.4g}")

    @property
    def plate_eps(self) -> float:
        """The indentation at which the indenter's face is one strip thickness above the plate (the corners'
        height): the shell is then squashed between them, and a run until the snap goes no deeper."""
        return self.opening.tip_height - self.material.thickness / self.material.radius - self.corner_radius

    @property
    def symmetric(self) -> bool:
        """Mirror-symmetric: aligned, and the same friction on both sides."""
        return self.offset == 0.0 and self.friction.symmetric

    @property
    def obstacles(self) -> tuple[Obstacle, ...]:
        indenter = FlatIndenter.reach_for(self.opening)
        if self.setup == "arch":
            return indenter, PointIndenter(self.opening.psi, self.corner_radius)
        if self.cavity_radius is not None:
            return indenter, HoleCavity(self.opening.psi, self.corner_radius, self.offset, self.cavity_radius)
        return indenter, HoleCorners(self.opening.psi, self.corner_radius, self.offset)

    @property
    def roles(self) -> tuple[ContactRole, ...]:
        return tuple(role for obstacle in self.obstacles for role in obstacle.roles)
