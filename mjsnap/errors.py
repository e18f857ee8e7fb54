"""Errors and warnings raised at mjsnap's input boundary.

Physical failures (divergence, non-convergence) are *not* exceptions: they are
results with a status.  Exceptions here are kept for misuse: values the model
cannot take.
"""

from __future__ import annotations


class InputError(ValueError):
    """A parameter value outside what the model can take.

    The message is one line naming the parameter, the value and the allowed range,
    so the command-line interface can print it as is.
    """

    def __init__(self, parameter: str, value: object, allowed: str) -> None:
        self.parameter = parameter
        self.value = value
        self.allowed = allowed
        super().__init__(f"{parameter} = {value} is not allowed: {allowed}")


def require_real(parameter: str, value: object, allowed: str) -> None:
    """A number (numpy's too), not a bool, a string or None: else an ``InputError`` naming ``parameter`` (the
    checks of its range that follow would raise a TypeError from deep inside)."""
    import numbers

    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise InputError(parameter, repr(value), f"a number: {allowed}")


class OutsidePaperRangeWarning(UserWarning):
    """A physically valid value outside the range the paper's experiments cover."""


class Interrupted(Exception):
    """Long work stopped gracefully (Ctrl-C); finished results are saved and the message says how to resume."""


class OutputError(Exception):
    """A result could not be written (full disk, file size limit, ...): one line saying what and why.

    Nothing already computed and saved elsewhere is lost; the message says what was kept."""
