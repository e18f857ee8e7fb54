"""What the quasi-static paths share in their events: a slide's direction, one contact's new state, and the
singular point between two states of a path (the half shell's, the whole shell's, the whole arch's)."""

from __future__ import annotations

import numpy as np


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


def others(signs: tuple, k: int) -> tuple:
    """The states (signs) of every contact but the ``k``-th: what a contact's slip was decided in."""
    return signs[:k] + signs[k + 1:]


def cycling(reversed_slides, slipped_in: dict, signs: tuple) -> list:
    """Of a trial state's reversed slides (contact indices), those that cycle: the contact slipped at this ε, the
    others as they are now, and its slide reverses at once.  It can neither hold (it was past its static cone)
    nor slide: the path snaps, and the trial's other reversals are not taken either, since they are the motion of
    a state that cannot be (``slipped_in``: each contact that slipped at this ε, with ``others`` as they were then).

    A slide that reverses after the others changed may stop: with them sliding it may hold (two contacts past their
    cones at once, one holds once the other slides), or a corner that came down may stop it.  Taking the reversal
    of a cycling contact's trial instead put the path on a held branch that Coulomb's law admits (a contact sliding
    below its static cone may always stop) but that no motion reaches: at (Ψ̃, Φ̃) = (0.3, 0.6), kinetic 0.8, the
    insertion's tip slipped, both contacts were held where they had been and F rose from 2.21 to 2.40 within 2e-4
    of ε, where the simulated force drops (tests/test_insertion_theory.py)."""
    return [k for k in reversed_slides if k in slipped_in and slipped_in[k] == others(signs, k)]


def rate_zero_eps(states: list, after, position) -> float:
    """Where the rate of ``position(state)`` crossed zero between the last states and ``after`` (linear in the
    rates of the last two steps): a stick's ε."""
    if len(states) < 2:
        return states[-1].eps
    s0, s1 = states[-2], states[-1]
    r1 = (position(s1) - position(s0)) / (s1.eps - s0.eps)
    r2 = (position(after) - position(s1)) / (after.eps - s1.eps)
    if r1 == r2:
        return s1.eps
    mid1, mid2 = 0.5 * (s0.eps + s1.eps), 0.5 * (s1.eps + after.eps)
    return float(np.clip(mid1 + (mid2 - mid1) * r1 / (r1 - r2), s0.eps, after.eps))
