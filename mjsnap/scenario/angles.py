"""Angles as users write them: over π (the paper's Φ̃, Ψ̃), or with a unit suffix."""

from __future__ import annotations

import math
import numbers
import re

from ..errors import InputError

_ANGLE = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(deg|rad|pi)?\s*$")


def parse_angle_over_pi(text: str | float, parameter: str) -> float:
    """Return an angle as a fraction of π.

    ``0.75`` and ``0.75pi`` mean 0.75π; ``135deg`` and ``2.356rad`` carry their unit.

    >>> parse_angle_over_pi("135deg", "--phi")
    0.75
    """
    if isinstance(text, bool) or not isinstance(text, (str, numbers.Real)):
        raise InputError(parameter, repr(text), "a number (angle over π, numpy scalars too) or a string with a unit, "
                                                "e.g. 0.75, \"135deg\"")
    if isinstance(text, numbers.Real):
        value = float(text)
        if not math.isfinite(value):
            raise InputError(parameter, text, "a finite number")
        return value
    match = _ANGLE.match(text)
    if match is None:
        raise InputError(parameter, repr(text),
                         "a number (angle over π) or a number with unit deg or rad, e.g. 0.75, 135deg, 2.356rad")
    number, unit = float(match.group(1)), match.group(2)
    if unit == "deg":
        return number / 180.0
    if unit == "rad":
        return number / math.pi
    return number
