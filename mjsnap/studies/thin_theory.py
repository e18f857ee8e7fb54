"""What the paper's thin theory misses at a strip's thickness, for the paper's report (issue 25, part 3)."""

from __future__ import annotations

from ..params import RunParams
from ..scenario import Friction, Opening


def thickness_text(template: RunParams) -> str:
    """What the paper's thin theory misses at this strip: the pinned force at (0.15, 0.75), thin against thick."""
    from ..theory.quasistatic import follow_quasistatic
    from ..theory.quasistatic.system import ContactOffsets
    from ..theory.thick import predict_thick

    opening, held = Opening.from_over_pi(0.75, 0.15), Friction(5.0, 5.0, None)
    offsets = ContactOffsets.of(template.material, template.scenario.corner_radius)
    thin, thick = (follow_quasistatic(opening, held, 0.1, points=11, offsets=o).force[-1] for o in (ContactOffsets(), offsets))
    # the tip's onset near a boundary, (0.15, 0.8), μ_i 0.2, corners held: the first event of each path
    near, tip = Opening.from_over_pi(0.8, 0.15), Friction(0.2, 5.0, template.friction.kinetic_ratio)
    onsets = [follow_quasistatic(near, tip, 0.3, offsets=o).events for o in (ContactOffsets(), offsets)]
    early = ("" if not all(onsets) else f", and puts the tip's slip onset at (0.15, 0.8), μ_i 0.2, corners held, at "
             f"ε = {onsets[0][0].eps:.3f} instead of {onsets[1][0].eps:.3f}")
    slopes = [predict_thick(opening, 5.0, 5.0, o).force_slope for o in (ContactOffsets(), offsets)]
    return ("The theory beside each simulation (the linear slope, the elastica's first slip and the quasi-static "
            "path) has the strip's thickness (its contacts on the strip's surface, the pins' radius, the tip's round "
            f"end; issue 25): the paper's thin theory is {100 * (thin / thick - 1):.1f} % stiffer at (Ψ̃, Φ̃) = "
            f"(0.15, 0.75) pinned, ε = 0.1 (its linear slope {100 * (slopes[0] / slopes[1] - 1):.1f} %){early} "
            "(tests/test_thick_theory.py, tests/test_thick_linear.py).")
