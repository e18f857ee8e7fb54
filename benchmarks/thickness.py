"""The strip's thickness in the theory (issue 25, part 3): the simulation at the paper's strip against the thin
theory and the thick one (``ContactOffsets``).

    python benchmarks/thickness.py

Prints, at t/R = 0.026: the pinned force's max / median |F/F_theory − 1| over ε ∈ [0.05, 0.3] at (0.15, 0.75) and
(0.15, 0.6), N = 60 and 120 (target 0.7 %), with the thin strip against the thin theory for the chain's own
discretisation; the tips' slip onsets at (0.2, 0.78) and (0.15, 0.8), μ_i 0.2, corners held (target 0.005); the
post-slip points of benchmarks/post_slip.py at the paper's strip (target 2 %); the whole shell's path at unequal tip
friction, thin and thick (the thin strip's target, 2 %); the run's own linear slope and elastica onset (``theory.thick``).
"""

from __future__ import annotations

import numpy as np

import mjsnap
from mjsnap.scenario import Friction, Opening
from mjsnap.theory.quasistatic import follow_quasistatic
from mjsnap.theory.quasistatic.system import ContactOffsets
from mjsnap.theory.quasistatic.whole import follow_whole

PAPER = mjsnap.Material()
THICK = ContactOffsets(PAPER.half_thickness, 0.005)


def deviation(result, offsets: ContactOffsets, friction: Friction) -> tuple[float, float]:
    path = follow_quasistatic(result.params.opening, friction, 0.32, points=161, offsets=offsets)
    curve = result.curve
    window = (curve.eps >= 0.05) & (curve.eps <= 0.3)
    error = np.abs(curve.force[window] / np.interp(curve.eps[window], path.eps, path.force) - 1.0)
    return 100 * float(error.max()), 100 * float(np.median(error))


def pinned() -> None:
    print("pinned (mu 5), eps in [0.05, 0.3]: max / median |F/F_theory - 1| (target 0.7 %)")
    held = Friction(5.0, 5.0, None)
    for phi, psi in ((0.75, 0.15), (0.6, 0.15)):
        for segments in (48, 96):   # the shipped N and 2N
            result = mjsnap.run(phi=phi, psi=psi, mu_i=5.0, mu_e=5.0, eps_max=0.3, segments=segments)
            thin, thick = deviation(result, ContactOffsets(), held), deviation(result, THICK, held)
            print(f"  ({psi:g}, {phi:g}) N {segments:3d}: thin theory {thin[0]:.2f} / {thin[1]:.2f} %, "
                  f"thick {thick[0]:.2f} / {thick[1]:.2f} %", flush=True)
        strip = mjsnap.run(phi=phi, psi=psi, mu_i=5.0, mu_e=5.0, eps_max=0.3, material=mjsnap.Material(thickness=5e-5))
        offsets = ContactOffsets(strip.params.material.half_thickness, 0.005)
        print(f"  ({psi:g}, {phi:g}) thin strip, N 48, against its theory: {deviation(strip, offsets, held)[0]:.2f} % "
              "(the chain's discretisation)", flush=True)


def onsets() -> None:
    print("the tip's slip onset, mu_i 0.2, corners held, the paper's strip: where the tips reach their cone "
          "(|F_t| >= 0.999 mu F_n; target within 0.003 of the thick theory) and the slip event (the tip sliding at 5 % "
          "of the indenter's speed for two records; target within 0.01 after)")
    for phi, psi in ((0.78, 0.20), (0.80, 0.15)):
        result = mjsnap.run(phi=phi, psi=psi, mu_i=0.2, mu_e=5.0)
        curve, names = result.curve, [role.name for role in result.curve.roles]
        on_cone = (np.abs(curve.ratio[:, [names.index("tip-left"), names.index("tip-right")]]) >= 0.999).all(axis=1)
        reached = float(curve.eps[np.argmax(on_cone & (curve.eps > 0.02))])
        simulated = result.events[0].eps
        theory = [follow_quasistatic(Opening.from_over_pi(phi, psi), Friction(0.2, 5.0, 0.8), 0.3, offsets=o).events[0].eps
                  for o in (ContactOffsets(), THICK)]
        own = result.theory
        print(f"  ({psi:g}, {phi:g}): on the cone at {reached:.4f} ({reached - theory[1]:+.4f}), slip event {simulated:.4f} "
              f"({simulated - theory[1]:+.4f}); thick theory {theory[1]:.4f}, thin theory {theory[0]:.4f}; the run's "
              f"elastica {own.elastica_eps_first_slip:.4f}, its linear slope {own.force_slope:.3f} (thin "
              f"{mjsnap.linear(phi=phi, psi=psi).force_slope:.3f})", flush=True)


def post_slip() -> None:
    print("past the first slip, mu 0.2, the paper's strip: max / median (target 2 %)")
    for phi, psi, kinetic in ((0.6, 0.15, None), (0.75, 0.15, 0.8)):
        friction = Friction(0.2, 0.2, kinetic)
        result = mjsnap.run(phi=phi, psi=psi, mu_i=0.2, mu_e=0.2, kinetic_ratio=kinetic)
        thin, thick = deviation(result, ContactOffsets(), friction), deviation(result, THICK, friction)
        print(f"  ({psi:g}, {phi:g}) kinetic {kinetic}: thin theory {thin[0]:.2f} / {thin[1]:.2f} %, "
              f"thick {thick[0]:.2f} / {thick[1]:.2f} %", flush=True)


def whole_shell() -> None:
    print("the whole shell, (0.15, 0.6), mu_i 0.1 left / 0.3 right, corners held, the paper's strip: max / median "
          "(target 2 %)")
    friction = Friction(0.2, 5.0, 0.8, mu_i_left=0.1, mu_i_right=0.3)
    result = mjsnap.run(phi=0.6, psi=0.15, mu_i=0.2, mu_e=5.0, sides={"mu_i_left": 0.1, "mu_i_right": 0.3})
    curve = result.curve
    window = (curve.eps >= 0.05) & (curve.eps <= 0.3)
    for name, offsets in (("thin", ContactOffsets()), ("thick", THICK)):
        path = follow_whole(result.params.opening, friction, 0.32, points=161, offsets=offsets)
        error = np.abs(curve.force[window] / np.interp(curve.eps[window], path.eps, path.force) - 1.0)
        print(f"  {name} whole path: {100 * error.max():.2f} / {100 * np.median(error):.2f} %", flush=True)


if __name__ == "__main__":
    pinned()
    onsets()
    post_slip()
    whole_shell()
