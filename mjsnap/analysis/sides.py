"""Each side's outcome, for set-ups that need not be symmetric (issue 16, part 2).

- each tip: ``inward``, ``outward`` (the direction of its first slip) or ``held``;
- each corner: ``in`` (into the hole), ``out`` or ``held``;
- ``rolling``: the shell turns as a whole.  Measured by the chord between the shell's material
  points that touched the corners at the start (s = ±Ψ): its rotation from the first record
  to the last, rolling above ``ROLLING_DEG``;
- ``asymmetric``: one tip slid and the other held.

A symmetric set-up gives the same outcome on both sides (a test mirrors the set-up).
"""

from __future__ import annotations

import math

import numpy as np

#: Rotation of the corner chord above which the shell is said to roll: well above the symmetric runs'
#: (below 0.01°, measured), and a turn one sees in the shapes figure.
ROLLING_DEG = 1.0
_CORNER = {"inward": "in", "outward": "out"}


def _point_at(vertices: np.ndarray, s: float) -> np.ndarray:
    """The centreline point at arclength ``s`` from the middle (the polygon's own length)."""
    steps = np.hypot(*np.diff(vertices, axis=0).T)
    along = np.concatenate(([0.0], np.cumsum(steps)))
    middle = along[-1] / 2
    x = np.interp(middle + s, along, vertices[:, 0])
    y = np.interp(middle + s, along, vertices[:, 1])
    return np.array([x, y])


def chord_rotation_deg(vertices: np.ndarray, psi: float) -> float:
    """How far the chord between s = −Ψ and s = +Ψ has turned from the first shape to the last (degrees)."""
    if vertices is None or len(vertices) < 2:
        return 0.0

    def angle(shape: np.ndarray) -> float:
        a, b = _point_at(shape, -psi), _point_at(shape, psi)
        return math.atan2(b[1] - a[1], b[0] - a[0])

    turn = angle(vertices[-1]) - angle(vertices[0])
    return math.degrees((turn + math.pi) % (2 * math.pi) - math.pi)


def slip_outcomes(slips) -> dict:
    """Each tip's and corner's outcome from (contact, direction) pairs in the order they slipped."""
    first: dict[str, str] = {}
    for contact, direction in slips:
        first.setdefault(contact, direction)
    tips = {side: first.get(f"tip-{side}", "held") for side in ("left", "right")}
    corners = {side: _CORNER.get(first.get(f"edge-{side}", ""), "held") for side in ("left", "right")}
    return {"tip_left": tips["left"], "tip_right": tips["right"], "corner_left": corners["left"],
            "corner_right": corners["right"], "asymmetric": (tips["left"] == "held") != (tips["right"] == "held")}


def side_outcomes(events, vertices: np.ndarray | None, psi: float) -> dict:
    """The per-side record of a run: ``events`` its slip events, ``vertices`` its shapes (n, N+1, 2)."""
    rotation = chord_rotation_deg(vertices, psi)
    return {**slip_outcomes((e.contact, e.direction) for e in events), "rotation_deg": rotation,
            "rolling": abs(rotation) > ROLLING_DEG}
