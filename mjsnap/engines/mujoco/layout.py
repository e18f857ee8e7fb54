"""Where things are in the generated model (units of R): the discretised shell and the placed obstacles."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ...params import RunParams
from ...scenario import Primitive, Scene, Wall
from .partition import corner_centred_partition

#: Faces of a link's arc mesh (``Numerics.pin_surface`` "arc").  A face's normal is off the arc's by up to half its
#: angle, h/512 (2.3e-4 rad at N = 48, Φ̃ = 0.9), and late in an insertion F moves by that over μ − |n_y| of itself:
#: with 64 faces each crossing swung F by 2.5 % (measured at dt/2, (0.35, 0.6), ε 0.34).
ARC_FACES = 256
#: The arc mesh's half depth along z: the pins meet it as balls at z = 0.
ARC_DEPTH = 0.05
#: A left link's arc geom's orientation (a quaternion): the right's mesh turned half a turn about the chord (x),
#: which, the mesh being symmetric in z, is its mirror image; one mesh serves both sides (half the model's text).
ARC_TURN = {"r": None, "l": "0 1 0 0"}
#: How far each arc mesh runs on past its link's joints, as a fraction of its own arc: the natural arc continued
#: (the tip's outer end is not: nothing is there).  A pin meets one link's arc at a time (``engines.mujoco.pins``),
#: handed to the next at the control step after it crosses the joint; until then it slides on this overlap, which
#: is where the next link's surface is (to the joint's kink times the distance past it).  Half a link (0.038 R at
#: N = 48, Φ̃ = 0.6) is some 120 control intervals of a corner sliding into the cavity (0.0075 R per time unit), and
#: 9 times the farthest a pin in contact got past its link before it was handed on (tests/test_pin_owners.py).
ARC_OVERLAP = 0.5


@dataclass(frozen=True)
class ModelLayout:
    """The chain of capsules and the obstacles' primitives placed to touch it.

    ``link_angles`` are the arc angles of one side's links from the middle outward
    (both sides are mirror images); ``corner_link`` is the index of the link whose
    chord midpoint touches the corner in the reset pose.  A ModelLayout is the
    ``ShellSurface`` the obstacles are placed against.
    """

    segments: int
    link_angles: tuple[float, ...]
    corner_link: int
    capsule_radius: float
    tip_height: float           # centreline tip above the corners, Y/R
    tip_x: float                # |x| of the unloaded tips, sin Φ
    psi: float
    primitives: tuple[Primitive, ...] = ()
    scenery: tuple[Wall, ...] = ()
    facets: int = 1             # collision capsules per link, along its natural arc (``Numerics.facets``)
    pin_surface: str = "facets"  # what the pins meet (``Numerics.pin_surface``)

    @classmethod
    def of(cls, params: RunParams) -> "ModelLayout":
        op, n = params.opening, params.numerics.segments
        # the arch's crown pin sits on the middle vertex, each of its halves meeting one side's link (PointIndenter):
        # equal links; the hole's corners sit at a link's middle
        angles = ((op.phi / (n // 2),) * (n // 2) if params.scenario.setup == "arch"
                  else corner_centred_partition(op.phi, op.psi, n // 2, params.numerics.corner_link_ratio))
        shell = cls(segments=n, link_angles=angles, corner_link=int(np.searchsorted(np.cumsum(angles), op.psi)),
                    capsule_radius=params.material.half_thickness, tip_height=op.tip_height,
                    tip_x=math.sin(op.phi), psi=op.psi, facets=params.numerics.facets,
                    pin_surface=params.numerics.pin_surface)
        obstacles = params.scenario.obstacles
        extent = shell.tip_x + 3.0   # scenery reaches past anything a figure shows; figures clip it
        return replace(shell, primitives=tuple(p for o in obstacles for p in o.primitives(shell)),
                       scenery=tuple(w for o in obstacles for w in o.scenery(shell, extent)))

    @property
    def scene(self) -> Scene:
        return Scene(self.primitives, self.scenery, self.capsule_radius)

    # ------------------------------------------------------------------ ShellSurface

    @property
    def tip_top(self) -> float:
        return self.tip_height + self.capsule_radius

    @property
    def arc_centre(self) -> tuple[float, float]:
        return 0.0, math.cos(self.psi)

    @property
    def surface_angles(self) -> tuple[float, ...]:
        """Arc angles of one side's collision facets, middle outward: each link's arc in ``facets`` equal parts."""
        return tuple(a / self.facets for a in self.link_angles for _ in range(self.facets))

    def outer_reach(self, s: float) -> float:
        """The chain's outer surface at material point s (radially from the arc's centre).

        A facet of arc h is a chord of the natural arc: at its middle it lies cos(h/2) from the
        centre (the corner is at the middle of the corner link's middle facet, so the corner is
        exact), at angle δ from its middle cos(h/2)/cos δ; the surface is a capsule radius beyond
        (exact at the facets' ends, which lie on the arc and are capped by round ends).
        """
        s = abs(s)
        if s >= self.tip_angle:
            raise ValueError(f"s = {s:g} is beyond the tip (Φ = {self.tip_angle:g})")
        if self.on_arc:     # the pins meet the arc itself
            return 1.0 + self.capsule_radius
        if math.isclose(s, self.psi):
            return math.cos(0.5 * self.link_angles[self.corner_link] / self.facets) + self.capsule_radius
        angles = self.surface_angles
        ends = np.cumsum(angles)
        k = int(np.searchsorted(ends, s, side="right"))
        half = 0.5 * angles[k]
        offset = s - float(ends[k] - angles[k]) - half
        return math.cos(half) / math.cos(offset) + self.capsule_radius

    def touch_height(self, x: float, radius: float) -> float:
        """y of a pin's centre at ``x`` that touches the unloaded chain from below.

        The pin's centre can come no nearer than ``capsule_radius + radius`` to the facets'
        polygon: each facet's capsule grown by the pin's radius is a stadium (a band along the chord
        and a disc at each end), and the pin rising at ``x`` stops at the lowest of their lower
        boundaries there.
        """
        reach = self.capsule_radius + radius
        if self.on_arc:     # the arc grown by the pin's radius
            if abs(x) >= 1.0 + reach:
                raise ValueError(f"x = {x:g} is not under the shell")
            return math.cos(self.psi) - math.sqrt((1.0 + reach) ** 2 - x * x)
        s = np.cumsum(self.surface_angles)
        s = np.concatenate([-s[::-1], [0.0], s])
        px, py = np.sin(s), math.cos(self.psi) - np.cos(s)     # the unloaded vertices, on the arc
        candidates = []
        dx = x - px
        disc = np.abs(dx) <= reach
        candidates.extend(py[disc] - np.sqrt(reach**2 - dx[disc] ** 2))
        ax, ay, bx, by = px[:-1], py[:-1], px[1:], py[1:]
        length = np.hypot(bx - ax, by - ay)
        nx, ny = (ay - by) / length, (bx - ax) / length
        down = np.where(ny > 0, -1.0, 1.0)                      # each chord's downward normal
        nx, ny = nx * down, ny * down
        ox, oy = ax + reach * nx, ay + reach * ny               # the band's lower edge starts here
        run = bx - ax
        along = np.divide(x - ox, run, out=np.full_like(run, -1.0), where=np.abs(run) > 0)
        band = (along >= 0) & (along <= 1)
        candidates.extend(oy[band] + along[band] * (by - ay)[band])
        if not candidates:
            raise ValueError(f"x = {x:g} is not under the shell")
        return float(min(candidates))

    @property
    def on_arc(self) -> bool:
        """Whether the pins meet each link's arc mesh (else its facets)."""
        return self.pin_surface == "arc"

    @property
    def tip_angle(self) -> float:
        return float(sum(self.link_angles))

    # ------------------------------------------------------------------ the chain

    @property
    def chords(self) -> np.ndarray:
        """Link lengths 2 sin(a/2), middle outward."""
        return 2.0 * np.sin(0.5 * np.asarray(self.link_angles))

    @property
    def link_starts(self) -> np.ndarray:
        """Arc angle (= arclength over R) of each link's inner vertex."""
        return np.concatenate([[0.0], np.cumsum(self.link_angles)[:-1]])

    def hinge_stiffness(self, k: int) -> float:
        """B over the arclength the hinge at link k's inner vertex stands for.

        The discrete bending energy B(Δθ − Δθ₀)²/(2ΔS), with ΔS the mean of the two
        links' arcs; the middle hinge joins the two mirror-image middle links.
        """
        a = self.link_angles
        return 2.0 / (a[k] + a[k - 1]) if k > 0 else 1.0 / a[0]

    def link_name(self, side: str, k: int) -> str:
        """Link k (0 at the middle) on side 'r' or 'l'."""
        return f"link_{side}{k}"

    def facet_names(self, side: str, k: int) -> list[str]:
        """The collision capsules of link k, from its inner vertex out."""
        return [f"{self.link_name(side, k)}_f{j}" for j in range(self.facets)]

    def arc_name(self, side: str, k: int) -> str:
        """Link k's arc mesh (and its geom), which the pins meet with ``pin_surface`` "arc"."""
        return f"{self.link_name(side, k)}_arc"

    def arc_mesh(self, k: int) -> str:
        """The mesh of link k's arc (either side's), one for each distinct arc (a partition has a few); the tip
        link's has one of its own (its overlap is at its inner end only)."""
        tip = "_tip" if k == self.segments // 2 - 1 else ""
        return f"arc_{sorted(set(self.link_angles)).index(self.link_angles[k])}{tip}"

    def link_under(self, x: float, y: float) -> tuple[str, int]:
        """The link (side, k) of the unloaded shell whose arc spans the angle of the point (x, y) about the arc's
        centre (0, cos Ψ); beyond a tip, the tip link."""
        s = math.atan2(x, math.cos(self.psi) - y)
        k = int(np.searchsorted(self.link_starts, abs(s), side="right")) - 1
        return ("r" if s >= 0 else "l"), min(k, self.segments // 2 - 1)

    def pin_partners(self, side: str, k: int) -> list[str]:
        """The geoms of link k that the pins meet: its arc, or its facets."""
        return [self.arc_name(side, k)] if self.on_arc else self.facet_names(side, k)

    def surface_names(self, side: str, k: int) -> list[str]:
        """Every geom of link k that touches something: its facets, and its arc if the pins meet it."""
        return self.facet_names(side, k) + ([self.arc_name(side, k)] if self.on_arc else [])

    def arc_vertices(self, k: int) -> np.ndarray:
        """Link k's arc mesh in a right link's frame: its outer surface, the natural arc a capsule radius out, at
        ARC_FACES + 1 angles a link's arc and on past its joints by ``ARC_OVERLAP``, and its inner surface's two ends,
        at z = -ARC_DEPTH and again at +ARC_DEPTH.  Its convex hull is the thick arc less the inner side's sliver,
        which only the shell itself could reach.  A left link's is the same mesh turned half a turn about its chord
        (``ARC_TURN``): it is symmetric in z, so that is its mirror image, and both sides' contacts come from the same
        vertices."""
        a = self.link_angles[k]
        inner = 1.0
        centre = np.array([math.sin(0.5 * a), inner * math.cos(0.5 * a)])
        low = -(0.5 + ARC_OVERLAP) * a
        high = 0.5 * a if k == self.segments // 2 - 1 else (0.5 + ARC_OVERLAP) * a
        faces = round(ARC_FACES * (high - low) / a)
        phi = np.concatenate([np.linspace(low, high, faces + 1), [low, high]])
        radius = np.concatenate([np.full(faces + 1, 1.0 + self.capsule_radius), [1.0 - self.capsule_radius] * 2])
        ring = centre + radius[:, None] * np.column_stack([np.sin(phi), -inner * np.cos(phi)])
        return np.vstack([np.column_stack([ring, np.full(len(ring), z)]) for z in (-ARC_DEPTH, ARC_DEPTH)])

    def facet_points(self, side: str, k: int) -> np.ndarray:
        """The facets' ends in link k's frame (origin at its inner vertex, x along its chord), (facets + 1, 2).

        They lie on the natural arc (radius 1) through the link's vertices, whose centre is on the inner side:
        left of the chain's direction on the right side (it turns counter-clockwise), right of it on the left.
        """
        a = self.link_angles[k]
        inner = 1.0 if side == "r" else -1.0
        phi = np.linspace(0.0, a, self.facets + 1) - 0.5 * a
        return np.column_stack([math.sin(0.5 * a) + np.sin(phi), inner * (math.cos(0.5 * a) - np.cos(phi))])

    @property
    def indenter_face_start(self) -> float:
        """y of the moving obstacles' lowest face at ε = 0."""
        return min(p.face for p in self.primitives if p.moving)
