"""The theory commands' strip options: ``--thickness-mm``, ``--radius-mm`` and ``--corner-radius`` put the strip's
thickness into the theory (``theory.thick``, the quasi-static path's ``ContactOffsets``); without them the commands
give the paper's thin theory."""

from __future__ import annotations

import argparse
import math

from ..errors import InputError
from .args import number

#: The corners' pin radius (R) of the thick theory, the simulator's default (``Scenario.corner_radius``).
DEFAULT_CORNER_RADIUS = 0.005


def strip_title(material, args: argparse.Namespace) -> str:
    """The heading's note of a thick strip's theory (nothing for the paper's thin one)."""
    if material is None:
        return ""
    return f" of a strip t = {args.thickness_mm:g} mm, R = {args.radius_mm:g} mm (corner pins {args.corner_radius:g} R)"


def strip_record(material, args: argparse.Namespace) -> dict:
    """The JSON's note of the strip's offsets (``ContactOffsets.record``; nothing for the thin theory)."""
    from ..theory.quasistatic.system import ContactOffsets

    return {} if material is None else ContactOffsets.of(material, args.corner_radius).record()


def add_strip(parser) -> None:
    """--thickness-mm, --radius-mm and --corner-radius: the strip's thickness in the theory."""
    strip = parser.add_argument_group("the strip's thickness (default: the paper's thin theory)")
    strip.add_argument("--thickness-mm", type=number, default=None, metavar="MM",
                       help="the strip's thickness t [mm]: the contacts on its surface, the tip's end round (as a run's "
                            "own theory)")
    strip.add_argument("--radius-mm", type=number, default=19.0, metavar="MM", help="natural radius R [mm] (default 19)")
    strip.add_argument("--corner-radius", type=number, default=DEFAULT_CORNER_RADIUS, metavar="R",
                       help=f"the corners' pin radius over R, with --thickness-mm (default {DEFAULT_CORNER_RADIUS})")


def strip_of(args: argparse.Namespace):
    """The strip of ``--thickness-mm`` (with ``--radius-mm``) for the thick theory; None: the paper's thin one."""
    if args.thickness_mm is None:
        if args.corner_radius != DEFAULT_CORNER_RADIUS:
            raise InputError("corner_radius", args.corner_radius, "--corner-radius with --thickness-mm (the thin "
                                                                  "theory's contacts are on the centreline)")
        return None
    from ..scenario import Material

    for option in ("thickness_mm", "radius_mm"):
        value = getattr(args, option)
        if not (math.isfinite(value) and value > 0):
            raise InputError(option, value, f"{option} > 0")
    return Material(thickness=args.thickness_mm * 1e-3, radius=args.radius_mm * 1e-3)
