"""The shell at rest on the corners (issue 24, part 3): squeezed between them, each tip caught on its corner.

A shell that snaps in slowly, or lodges in the mouth, can come to rest with its tips on the corners instead of
on the cavity's bottom: the strip squeezed shut between them, each corner pressing on its outer surface at the
tip.  With no hook, nothing else holds it, so the corners' forces on the two halves cancel: each is horizontal,
P = (P_x, 0).  In the half shell's equations (``HangingHalf``) that is the corner held at the tip (s_c = Φ), the
middle at the height y₀ where P_y = 0: one state, since the shape with its tip at the corner is fixed by y₀.  The
corner is the simulator's round pin, so it can press along the shell's normal there; the shell's normal at the
tip is not horizontal, so the corner's friction must carry the rest: it holds where the ratio it needs,
|P·t| / (P·n) at the tip, is within the hole's static μ_e.

Above the corners (the tips a little higher, the corners on the outer surface just below them) the same
equations give the shell lodged in the mouth; at the tip the two are one state.  ``follow_extraction(...,
from_corners=True)`` pulls the shell out from this rest.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ...scenario import Opening
from .extraction_system import Cavity, EndContact, HangingHalf, Reach

#: The march's step in the middle's height (R) from the natural shell's tips at the mouth down to its rest.
MARCH_STEP = 0.005
#: Accuracy of the rest's height (R).
HEIGHT_TOLERANCE = 1e-12


@dataclass(frozen=True)
class CornerRest:
    """The middle's ``height`` (R, below the corners, the pull-out path's frame); ``squeeze``: the horizontal force
    each corner presses its half with (B/R²); ``needed_ratio``: the friction it needs, tangential over normal at the
    tip (positive: the corner's friction stops the shell sliding in); ``held``: within the static μ_e; ``tip_height``:
    the tips above the corners (R; 0 on them, above 0 lodged in the mouth)."""

    height: float
    squeeze: float
    needed_ratio: float
    held: bool
    tip_height: float
    z: np.ndarray = field(repr=False, compare=False)

    def to_dict(self) -> dict:
        return {"height": self.height, "squeeze": self.squeeze, "needed_ratio": self.needed_ratio, "held": self.held,
                "units": {"height": "R, the middle below the corners", "squeeze": "B/R², each corner, horizontal"}}


def corner_rest(system: HangingHalf, mu_static: float, lowest: float, below_tip: float = 0.0) -> CornerRest | None:
    """The rest on the corners, or None where no height between the natural shell's tips at the mouth and
    ``lowest`` (the natural rest) lets the corners hold the half shell with a horizontal force.  ``below_tip``
    (R of arc): the corners that far below the tips on the outer surface, the shell lodged in the mouth."""
    from scipy.optimize import brentq  # here: the theory commands that never pull start without scipy

    contact = system.opening.phi - below_tip
    end = EndContact(Reach.CORNER, 0, contact)
    top = -(1.0 - math.cos(contact))     # the unsqueezed shell's contact point at the corners' height
    z, before = None, None
    for y0 in np.arange(top, lowest, -MARCH_STEP):
        z_new, _, ok = system.solve(system.natural(y0) if z is None else z, y0, end, mu_static)
        if not ok:
            z, before = None, None
            continue
        p_y = float(system.split(z_new)[2])
        # the hook holds the shell up (P_y < 0 on it) above the rest and pushes it down below
        if before is not None and before[1] < 0.0 <= p_y:
            height = brentq(lambda y: float(system.split(system.solve(z_new, y, end, mu_static)[0])[2]),
                            before[0], y0, xtol=HEIGHT_TOLERANCE)
            return _rest(system, system.solve(z_new, height, end, mu_static)[0], height, mu_static)
        z, before = z_new, (y0, p_y)
    return None


def rest_on_corners(opening: Opening, mu_static: float, cavity_radius: float = 1.0, nodes: int = 24,
                    below_tip: float = 0.0) -> CornerRest | None:
    """``corner_rest`` of the half shell at ``opening`` in a cavity of ``cavity_radius`` (R); None in a cavity narrower
    than the shell, which the pull-out's model leaves out (``follow_extraction``)."""
    if cavity_radius < 1.0 - 1e-9:
        return None
    cavity = Cavity.of(opening, cavity_radius)
    return corner_rest(HangingHalf(opening, cavity, nodes), mu_static, cavity.wall_y - cavity.radius, below_tip)


def _rest(system: HangingHalf, z: np.ndarray, height: float, mu_static: float) -> CornerRest:
    _, p_x, p_y, length, _ = (float(v) if np.ndim(v) == 0 else v for v in system.split(z))
    _, y, angle = (float(v) for v in system.end_point(z))
    normal = -p_x * math.sin(angle) + p_y * math.cos(angle)      # along the shell's inner normal at the contact
    tangential = p_x * math.cos(angle) + p_y * math.sin(angle)
    ratio = tangential / normal
    free = system.opening.phi - length          # beyond the contact the shell keeps its natural curvature
    tip = y + math.cos(angle) - math.cos(angle + free)
    return CornerRest(float(height), abs(p_x), ratio, normal > 0.0 and abs(ratio) <= mu_static, tip, z)


__all__ = ["CornerRest", "corner_rest", "rest_on_corners"]
