"""How the shell's arc is cut into links: pure geometry, shared by the parameters and the MJCF generator."""

from __future__ import annotations

import math

from ...errors import InputError


def _partition(phi: float, psi: float, links_per_side: int, corner_ratio: float) -> tuple[float, ...] | None:
    nominal = phi / (links_per_side - 1 + corner_ratio)   # the links' arc, were they all the same but the corner's
    corner = corner_ratio * nominal
    inner_arc = psi - 0.5 * corner
    if inner_arc < 0.5 * nominal:
        inner_links, corner = 0, 2.0 * psi
    else:
        inner_links = max(1, int(round(inner_arc / nominal)))
    outer_links = links_per_side - 1 - inner_links
    outer_arc = phi - psi - 0.5 * corner
    if outer_links < 1 or outer_arc <= 0:
        return None
    inner = [(psi - 0.5 * corner) / inner_links] * inner_links if inner_links else []
    return tuple(inner + [corner] + [outer_arc / outer_links] * outer_links)


def corner_centred_partition(phi: float, psi: float, links_per_side: int, corner_ratio: float) -> tuple[float, ...]:
    """Arc angles of one side's links, middle outward, with the corner at a link's middle.

    A pin on a polygon vertex touches two capsules at one point, and MuJoCo then
    splits the corner force between two contacts arbitrarily; at a link's middle
    there is one contact on a straight chord.  The corner link is ``corner_ratio`` times the nominal angle
    h = Φ/(n − 1 + corner_ratio) (or spans the middle when Ψ < h); the links inside and outside it share their
    arcs equally (``Numerics.corner_link_ratio`` says why it is shorter).  InputError if there are too few links
    for a link outside the corner one.
    """
    from .numerics import MAX_SEGMENTS

    angles = _partition(phi, psi, links_per_side, corner_ratio)
    if angles is None:
        where = f"phi = {phi / math.pi:.4g}, psi = {psi / math.pi:.4g}"
        fewest = next((n for n in range(links_per_side + 1, MAX_SEGMENTS // 2 + 1)
                       if _partition(phi, psi, n, corner_ratio)), None)
        if fewest is None:
            raise InputError("psi", f"{psi / math.pi:.4g}", f"a mouth the shell spans with links on both sides of "
                             f"the corner in at most {MAX_SEGMENTS} segments: at {where} the corner is too close "
                             "to the shell's ends (choose psi farther below phi)")
        raise InputError("segments", 2 * links_per_side, f"an even number >= {2 * fewest} at {where} "
                         "(links on both sides of the corner)")
    return angles
