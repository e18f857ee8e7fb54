"""Contact roles: what a contact between the shell and an obstacle *is*, so nothing parses names.

Every measured quantity at a contact is for the shell's side of it.  The signed
tangent follows the role's convention, chosen so that F_t/F_n is directly the
theory's slip ratio:

- ``AWAY_FROM_AXIS`` (the tips on the indenter): positive points away from the
  symmetry axis.  A positive ratio resists inward slip (η_i), a positive velocity
  is the tip sliding outward.
- ``TOWARD_TIP`` (the shell on a hole corner): positive points along the shell
  toward its own tip.  A positive ratio resists slip into the hole (η_e), a
  positive velocity is the shell sliding out of the hole.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass


class ContactKind(enum.StrEnum):
    """Which of the theory's two contacts a role is: the tip (η_i, μ_i) or the corner (η_e, μ_e); or the
    hole's cavity wall below the mouth (μ_e: the hole's material), which no theory of the slip knows."""

    TIP = "tip"
    EDGE = "edge"
    WALL = "wall"


class Tangent(enum.StrEnum):
    """The positive tangential direction at a contact (see the module docstring)."""

    AWAY_FROM_AXIS = "away-from-axis"
    TOWARD_TIP = "toward-tip"


class Side(enum.IntEnum):
    LEFT = -1
    RIGHT = 1


@dataclass(frozen=True)
class ContactRole:
    """One named contact.  ``name`` is stable across runs (files and plots key on it)."""

    name: str
    kind: ContactKind
    side: Side
    tangent: Tangent

    @property
    def key(self) -> str:
        """The name as an identifier: ``tip_left``."""
        return self.name.replace("-", "_")


TIP_LEFT = ContactRole("tip-left", ContactKind.TIP, Side.LEFT, Tangent.AWAY_FROM_AXIS)
TIP_RIGHT = ContactRole("tip-right", ContactKind.TIP, Side.RIGHT, Tangent.AWAY_FROM_AXIS)
EDGE_LEFT = ContactRole("edge-left", ContactKind.EDGE, Side.LEFT, Tangent.TOWARD_TIP)
EDGE_RIGHT = ContactRole("edge-right", ContactKind.EDGE, Side.RIGHT, Tangent.TOWARD_TIP)
WALL_LEFT = ContactRole("wall-left", ContactKind.WALL, Side.LEFT, Tangent.TOWARD_TIP)
WALL_RIGHT = ContactRole("wall-right", ContactKind.WALL, Side.RIGHT, Tangent.TOWARD_TIP)
#: The arch's crown on its round indenter: one contact at the shell's middle vertex (on the right middle link).
CROWN = ContactRole("crown", ContactKind.EDGE, Side.RIGHT, Tangent.TOWARD_TIP)
