"""What the quasi-static paths share in their events: a slide's direction, one contact's new state, and the
singular point between two states of a path (the half shell's, the whole shell's, the whole arch's)."""

from __future__ import annotations


def direction(sign: int) -> str:
    """The slide's word: +1 inward (toward the axis, the shell into the hole), −1 outward."""
    return "inward" if sign > 0 else "outward"


def replace_at(items: tuple, k: int, new) -> tuple:
    """``items`` with its ``k``-th entry ``new`` (one contact's state, of a tuple of them)."""
    return items[:k] + (new,) + items[k + 1:]


def bisect_singular(before, after, solve_between, signed, bisections: int):
    """Where the Jacobian's determinant changes sign between two states of one contact set: (ε, the solved state
    nearest it).  ``solve_between(eps, z)`` solves at ε from ``z`` (None if it fails), ``signed(state)`` gives a
    state its determinant's sign; the guess is the two states' mean, since Newton from one side steps across the
    singular point badly."""
    low, high, nearest = before, after, after
    for _ in range(bisections):
        middle = solve_between(0.5 * (low.eps + high.eps), 0.5 * (low.z + high.z))
        if middle is None:
            break
        nearest = middle = signed(middle)
        low, high = (middle, high) if middle.stiffness_sign == before.stiffness_sign else (low, middle)
    return 0.5 * (low.eps + high.eps), nearest
