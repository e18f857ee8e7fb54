"""Obstacles: the rigid bodies the shell touches, described without any engine.

Lengths are in units of R, in the theory's frame (x from the symmetry axis, y up
from the height of the mouth corners), at ε = 0.  Engines, plots and the MCAP
writer read only what this module describes: the primitives, their contact roles
and the obstacle's snap-through test.  They never look at a concrete subclass.
"""

from __future__ import annotations

import abc
import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from .roles import CROWN, EDGE_LEFT, EDGE_RIGHT, TIP_LEFT, TIP_RIGHT, WALL_LEFT, WALL_RIGHT, ContactRole

#: Colours (r, g, b, a) of the obstacles, shared by the MJCF, the plots and the MCAP scene.
STEEL = (0.3, 0.3, 0.35, 1.0)
GLASS = (0.5, 0.7, 0.9, 0.6)
WALL = (0.85, 0.85, 0.85, 1.0)
#: Out-of-plane half extent of every obstacle: the problem is planar, the bodies are prisms.
DEPTH = 0.3


#: The arch's crown bead: the shell geom the crown's indenter meets (``PointIndenter``).
CROWN_GEOM = "crown"


@dataclass(frozen=True)
class Circle:
    """A round prism (a pin) of ``radius`` at ``centre``; the shell touches its side."""

    name: str
    role: ContactRole
    centre: tuple[float, float]
    radius: float
    moving: bool = False
    colour: tuple[float, float, float, float] = STEEL
    #: the one shell geom it meets (the arch's crown bead, ``CROWN_GEOM``) instead of every link
    touches: str | None = None


@dataclass(frozen=True)
class Slab:
    """A box of half sizes ``half_size`` at ``centre``; ``moving`` slabs travel down with the loading."""

    name: str
    role: ContactRole
    centre: tuple[float, float]
    half_size: tuple[float, float]
    moving: bool = False
    colour: tuple[float, float, float, float] = GLASS

    @property
    def face(self) -> float:
        """y of its lower face at ε = 0."""
        return self.centre[1] - self.half_size[1]


@dataclass(frozen=True)
class Rod:
    """A round rod of ``radius`` in the plane, from ``start`` to ``end`` (a capsule): a piece of a curved wall."""

    name: str
    role: ContactRole
    start: tuple[float, float]
    end: tuple[float, float]
    radius: float
    moving: bool = False
    colour: tuple[float, float, float, float] = STEEL

    @property
    def centre(self) -> tuple[float, float]:
        return 0.5 * (self.start[0] + self.end[0]), 0.5 * (self.start[1] + self.end[1])


@dataclass(frozen=True)
class Wall:
    """Scenery only (never touched in the model): a filled polygon (k, 2), e.g. the plate around the hole."""

    outline: tuple[tuple[float, float], ...]
    colour: tuple[float, float, float, float] = WALL


Primitive = Circle | Slab | Rod


@dataclass(frozen=True)
class Scene:
    """The obstacles as placed against one engine's shell at ε = 0: what plots and MCAP draw.

    ``capsule_radius`` is the shell's half thickness (units of R), to draw it at its thickness.
    """

    primitives: tuple[Primitive, ...]
    scenery: tuple[Wall, ...]
    capsule_radius: float

    @property
    def moving(self) -> tuple[Primitive, ...]:
        return tuple(p for p in self.primitives if p.moving)

    @property
    def fixed(self) -> tuple[Primitive, ...]:
        return tuple(p for p in self.primitives if not p.moving)


class ShellSurface(Protocol):
    """Where an engine's discretised shell is, so an obstacle can be placed to touch it exactly."""

    @property
    def capsule_radius(self) -> float:
        """Half the strip's thickness t/(2R)."""
        ...

    @property
    def tip_x(self) -> float:
        """|x| of the unloaded tips (sin Φ)."""
        ...

    @property
    def tip_top(self) -> float:
        """y of the tips' upper surface at ε = 0."""
        ...

    @property
    def arc_centre(self) -> tuple[float, float]:
        """The unloaded arc's centre of curvature (0, cos Ψ)."""
        ...

    def outer_reach(self, s: float) -> float:
        """Distance from the unloaded arc's centre to the shell's outer surface at material point s = τ."""
        ...

    def touch_height(self, x: float, radius: float) -> float:
        """y of the centre of a pin of ``radius`` at ``x`` that touches the unloaded shell from below."""
        ...


class Obstacle(abc.ABC):
    """A rigid obstacle.  A new obstacle is one subclass that provides, in this order:

    1. ``primitives(surface)``: its geometry, as Circle and Slab primitives at ε = 0,
       each with a unique name and the contact role it makes with the shell.  ``surface`` says where
       the engine's shell is, so the obstacle can touch it exactly.
    2. ``roles``: the contact roles it provides, each with its tangent convention
       (``roles.Tangent``); the order is the order of every per-contact array.
    3. ``scenery(surface, extent)``: what plots and MCAP draw of it beyond its
       primitives (for example the plate the hole is cut in); default nothing.
    4. ``snapped_in(vertices, surface)``: its snap-through test on the shell's
       centreline polygon (k, 2); default never.  ``squashed(vertices, surface)``: whether the
       shell is pressed onto what the model leaves out; default never.

    Obstacles are frozen dataclasses (so they hash and print as parameters) and
    ``to_dict()`` records them in results.
    """

    @property
    @abc.abstractmethod
    def roles(self) -> tuple[ContactRole, ...]: ...

    @abc.abstractmethod
    def primitives(self, surface: ShellSurface) -> tuple[Primitive, ...]: ...

    def scenery(self, surface: ShellSurface, extent: float) -> tuple[Wall, ...]:
        return ()

    def snapped_in(self, vertices: np.ndarray, surface: ShellSurface) -> bool:
        return False

    def squashed(self, vertices: np.ndarray, surface: ShellSurface) -> bool:
        """Whether the shell is pressed onto a surface the model leaves out (so the run cannot go on)."""
        return False

    @abc.abstractmethod
    def to_dict(self) -> dict: ...


@dataclass(frozen=True)
class FlatIndenter(Obstacle):
    """The flat rigid plate that presses both tips, moving with the loading.

    Two slabs (one a side, so each tip is its own contact) spanning |x| ≤ half_width
    with their face on the tips at ε = 0.  ``reach`` is how far past the unloaded tips
    it extends (units of R): at least ``MIN_REACH``, and past the farthest a tip can slide out, the half
    shell's arc Φ laid flat (``reach_for``): with 0.6 R the ends of the arch at (0.7, μ 0.1) slid off the
    plate at ε ≈ 0.3 and the force fell to zero (issue 25).
    """

    reach: float = 0.6
    half_height: float = 0.05

    #: The shortest reach (R), and the margin past the flat arc (the chain stretches a little under load).
    MIN_REACH, MARGIN = 0.6, 0.1

    @classmethod
    def reach_for(cls, opening) -> "FlatIndenter":
        """An indenter no tip can slide off: it reaches past x = Φ, where a tip would be were its half flat."""
        return cls(reach=max(cls.MIN_REACH, opening.phi - math.sin(opening.phi) + cls.MARGIN))

    @property
    def roles(self) -> tuple[ContactRole, ...]:
        return TIP_LEFT, TIP_RIGHT

    def primitives(self, surface: ShellSurface) -> tuple[Primitive, ...]:
        half = surface.tip_x + self.reach
        y = surface.tip_top + self.half_height
        return tuple(Slab(f"indenter_{role.side.name.lower()}", role, (role.side * 0.5 * half, y),
                          (0.5 * half, self.half_height), moving=True) for role in self.roles)

    def to_dict(self) -> dict:
        return {"kind": "flat-indenter", "reach": self.reach, "half_height": self.half_height}


@dataclass(frozen=True)
class HoleCorners(Obstacle):
    """The two corners of the hole's mouth, as pins of ``radius`` (units of R).

    Each pin touches the shell's outer surface at the material points s = ±Ψ of the
    unloaded shell; the centre of the unloaded arc is cos Ψ above the corners.  The
    shell has snapped in when both tips are below the corners.

    ``offset`` (units of R) moves the shell's axis that far to the right of the hole's axis
    (issue 16, part 2): the mouth keeps its width, and sits at the height where the corner
    nearer the shell's axis touches the unloaded shell; the other corner is a gap below it
    and meets the shell once it moves.  With an offset of 0 the placement is the symmetric one.
    """

    psi: float
    radius: float = 0.005
    offset: float = 0.0

    @property
    def roles(self) -> tuple[ContactRole, ...]:
        return EDGE_LEFT, EDGE_RIGHT

    def corner(self, surface: ShellSurface) -> tuple[float, float]:
        """The right pin's centre without offset: one pin radius beyond the shell's outer surface at s = Ψ."""
        reach = surface.outer_reach(self.psi) + self.radius
        return reach * math.sin(self.psi), math.cos(self.psi) - reach * math.cos(self.psi)

    def centres(self, surface: ShellSurface) -> tuple[tuple[float, float], tuple[float, float]]:
        """The left and the right pin's centres, in the shell's frame."""
        half_width, y = self.corner(surface)
        if self.offset == 0.0:
            return (-half_width, y), (half_width, y)
        left, right = -half_width - self.offset, half_width - self.offset
        nearer = right if abs(right) < abs(left) else left
        y = surface.touch_height(nearer, self.radius)
        return (left, y), (right, y)

    def primitives(self, surface: ShellSurface) -> tuple[Primitive, ...]:
        return tuple(Circle(f"pin_{role.side.name.lower()}", role, centre, self.radius)
                     for role, centre in zip(self.roles, self.centres(surface)))

    def scenery(self, surface: ShellSurface, extent: float) -> tuple[Wall, ...]:
        centres = self.centres(surface)
        y = centres[0][1]
        return tuple(Wall(((x, y), (side * extent - self.offset, y), (side * extent - self.offset, y - 0.4), (x, y - 0.4)))
                     for side, (x, _) in zip((-1, 1), centres))

    def snapped_in(self, vertices: np.ndarray, surface: ShellSurface) -> bool:
        y = self.centres(surface)[0][1]
        return bool(vertices[0][1] < y and vertices[-1][1] < y)

    def to_dict(self) -> dict:
        return {"kind": "hole-corners", "radius": self.radius} | ({"offset": self.offset} if self.offset else {})


@dataclass(frozen=True)
class HoleCavity(HoleCorners):
    """The hole as a round cavity below its mouth (issue 16, part 3): the corners' pins, and a wall of
    ``cavity_radius`` (units of R, to its inner surface) that runs from one corner around the bottom to
    the other, made of ``wall_rods`` straight rods of the pins' radius.

    The rods' centreline circle (radius cavity_radius + pin radius) passes through both pin centres, so
    the wall's surface continues the pins'; its centre is on the hole's axis, below the mouth.  The wall
    begins ``pin_gap`` along that circle from each pin centre: the pin and the first rod overlap, with a notch
    ``MAX_SAG`` deep between them (a rod ending at the pin centre would take part of the corner's contact; one 3 r
    along left a slit 0.005 R wide, and a thin strip's tip sank into it while the hook pulled).  A rod is the chord
    of its arc: its inner surface sags (cavity_radius + r)(1 − cos(a/2)) at its middle (a = the rod's arc);
    ``wall_rods`` is chosen for a sag of at most ``MAX_SAG``.

    Snapped in: both tips below the corners and inside the cavity.  Squashed: a point of the shell
    below the corners outside the cavity, that is, in the plate, which the model leaves out.
    """

    cavity_radius: float = 1.0

    #: The wall's largest sag between rods (units of R): below the loaded contacts' penetration (1.6e-4 R).
    MAX_SAG = 1e-4

    @property
    def roles(self) -> tuple[ContactRole, ...]:
        return EDGE_LEFT, EDGE_RIGHT, WALL_LEFT, WALL_RIGHT

    @property
    def pin_gap(self) -> float:
        """How far (R, along the rods' circle) the wall begins from a pin's centre: two circles of radius r that
        far apart leave a notch r − √(r² − (gap/2)²) deep between them, here ``MAX_SAG`` (or they touch, for a pin
        thinner than that)."""
        r, sag = self.radius, min(self.MAX_SAG, self.radius)
        return 2.0 * math.sqrt(r**2 - (r - sag) ** 2)

    def rest_height(self, surface: ShellSurface) -> float:
        """y of the unloaded shell's middle lying on the wall's bottom: its natural rest in the cavity."""
        return self.circle(surface)[0][1] - self.cavity_radius + surface.capsule_radius

    def circle(self, surface: ShellSurface) -> tuple[tuple[float, float], float]:
        """The rods' centreline circle: its centre and radius."""
        (left, y), (right, _) = self.centres(surface)
        radius = self.cavity_radius + self.radius
        half = 0.5 * (right - left)
        if half >= radius:
            raise ValueError(f"the mouth (half width {half:g}) is wider than the cavity ({radius:g})")
        return (0.5 * (left + right), y - math.sqrt(radius**2 - half**2)), radius

    def wall_angles(self, surface: ShellSurface) -> np.ndarray:
        """The rods' end angles about the circle's centre, from the right corner around the bottom to the left one."""
        (cx, cy), radius = self.circle(surface)
        right = self.centres(surface)[1]
        start = math.atan2(right[1] - cy, right[0] - cx) - 2.0 * math.asin(0.5 * self.pin_gap / radius)
        span = math.pi + 2.0 * start
        rods = max(8, math.ceil(span / (2.0 * math.acos(1.0 - self.MAX_SAG / radius))))
        return start - np.linspace(0.0, span, rods + 1)

    def primitives(self, surface: ShellSurface) -> tuple[Primitive, ...]:
        (cx, cy), radius = self.circle(surface)
        angles = self.wall_angles(surface)
        ends = [(cx + radius * math.cos(a), cy + radius * math.sin(a)) for a in angles]
        rods = []
        for k, (start, end) in enumerate(zip(ends[:-1], ends[1:])):
            role = WALL_RIGHT if start[0] + end[0] > 2 * cx else WALL_LEFT
            rods.append(Rod(f"wall_{k}", role, start, end, self.radius))
        return super().primitives(surface) + tuple(rods)

    def scenery(self, surface: ShellSurface, extent: float) -> tuple[Wall, ...]:
        """The plate with the cavity cut out: one polygon a side, down to 0.2 R below the cavity."""
        (cx, cy), radius = self.circle(surface)
        angles = self.wall_angles(surface)
        bottom = cy - radius - 0.2
        y = self.centres(surface)[0][1]
        (left_pin, _), (right_pin, _) = self.centres(surface)
        arc = [(right_pin, y)] + [(cx + radius * math.cos(a), cy + radius * math.sin(a)) for a in angles] + [(left_pin, y)]
        middle = len(arc) // 2
        right = tuple(arc[: middle + 1]) + ((arc[middle][0], bottom), (cx + extent, bottom), (cx + extent, y))
        left = tuple(arc[middle:]) + ((cx - extent, y), (cx - extent, bottom), (arc[middle][0], bottom))
        return Wall(left), Wall(right)

    def _inside(self, points: np.ndarray, surface: ShellSurface) -> np.ndarray:
        (cx, cy), radius = self.circle(surface)
        return np.hypot(points[:, 0] - cx, points[:, 1] - cy) < radius

    def snapped_in(self, vertices: np.ndarray, surface: ShellSurface) -> bool:
        y = self.centres(surface)[0][1]
        tips = np.asarray(vertices)[[0, -1]]
        return bool(np.all(tips[:, 1] < y) and np.all(self._inside(tips, surface)))

    def squashed(self, vertices: np.ndarray, surface: ShellSurface) -> bool:
        points = np.asarray(vertices)
        below = points[:, 1] < self.centres(surface)[0][1] - self.radius
        return bool(np.any(below & ~self._inside(points, surface)))

    def to_dict(self) -> dict:
        return super().to_dict() | {"kind": "hole-cavity", "cavity_radius": self.cavity_radius}


class PointIndenter(HoleCorners):
    """The arch's indenter at the shell's middle (Yoshida & Wada's set-up, upside down): one small round
    indenter at the crown (issue 25, part 2).

    It meets one geom only, a bead of the strip's half thickness at the shell's middle vertex (``CROWN_GEOM``):
    one contact, so the crown turns freely on it and slides by its friction.  Two pins, or one pin meeting the two
    middle links, hold the shell at two contacts whose friction pinches the crown between them (an internal pair
    of tangential forces up to 70× the load, measured).  No walls: nothing is below the shell but the indenter;
    nothing snaps in.
    """

    @property
    def roles(self) -> tuple[ContactRole, ...]:
        return (CROWN,)

    def centres(self, surface: ShellSurface) -> tuple[tuple[float, float], ...]:
        """The pin's centre, one pin radius below the shell's outer surface at its middle."""
        return ((0.0, self.corner(surface)[1]),)

    def primitives(self, surface: ShellSurface) -> tuple[Primitive, ...]:
        return (Circle("pin_crown", CROWN, self.centres(surface)[0], self.radius, touches=CROWN_GEOM),)

    def scenery(self, surface: ShellSurface, extent: float) -> tuple[Wall, ...]:
        return ()

    def snapped_in(self, vertices: np.ndarray, surface: ShellSurface) -> bool:
        return False

    def to_dict(self) -> dict:
        return {"kind": "point-indenter", "radius": self.radius}
