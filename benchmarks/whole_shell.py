"""Issue 25, part 1's targets: the simulation against the whole shell's quasi-static path, thin strip.

    python benchmarks/whole_shell.py

Prints, over ε ∈ [0.05, 0.3]: the median and max |F/F_path − 1|, each side's events, and the chord's turn, for
- unequal tip friction (0.6, 0.15), μ_i 0.1 / 0.3, the corners held (μ_e 5);
- an offset of 0.03 R at (0.75, 0.15), the corners held: also the far corner's touch (simulated and in theory),
  the max away from it, and the overshoot after it at the default speed and at half of it;
- a mirror-symmetric run, (0.15, 0.6) μ 0.2: how far its left and right corners' normal forces differ.
Targets (issue 25): F within 2 %, the same events, the turn within 0.1° (or 10 %); the symmetric run's two sides
within 2 %.  CI's quick variants: tests/test_whole_shell.py and tests/test_whole_shell_offset.py.
"""

from __future__ import annotations

import numpy as np

import mjsnap
from mjsnap.scenario import Friction, Opening
from mjsnap.theory.quasistatic.whole import follow_whole
from mjsnap.theory.quasistatic.whole_system import Corners, WholeShell

THIN = mjsnap.Material(thickness=5e-5)
WINDOW = (0.05, 0.3)


def _errors(curve, path, exclude=None) -> tuple[float, float]:
    eps, force = curve.eps, curve.force
    keep = (eps >= WINDOW[0]) & (eps <= WINDOW[1])
    if exclude is not None:
        keep &= (eps < exclude[0]) | (eps > exclude[1])
    error = np.abs(force[keep] / np.interp(eps[keep], path.eps, path.force) - 1.0)
    return float(np.median(error)), float(error.max())


def _turn(path, offset: float = 0.0) -> float:
    return WholeShell(path.opening, 20, Corners.of(path.opening, offset)).chord_rotation_deg(path.states[-1].z)


def _first_touch(curve, role: str) -> float:
    column = [r.name for r in curve.roles].index(role)
    return float(curve.eps[np.argmax(curve.normal_force[:, column] > 0)])


def unequal_friction() -> None:
    sides = {"mu_i_left": 0.1, "mu_i_right": 0.3}
    run = mjsnap.run(phi=0.6, psi=0.15, mu_i=0.2, mu_e=5.0, sides=sides, material=THIN)
    path = follow_whole(Opening.from_over_pi(0.6, 0.15), Friction(0.2, 5.0, 0.8, **sides), 0.3, points=121)
    median, worst = _errors(run.curve, path)
    print(f"unequal friction (0.6, 0.15), mu_i 0.1/0.3, corners held: F median {100 * median:.2f} %, "
          f"max {100 * worst:.2f} % (target 2 %)")
    print(f"  events: simulated {sorted({(e.contact, e.direction) for e in run.events})}, "
          f"path {[(e.contact, e.direction) for e in path.events]}")
    print(f"  chord's turn: simulated {run.to_dict()['sides']['rotation_deg']:+.3f} deg, path {_turn(path):+.3f} deg")


def offset(speed_half: bool = True) -> None:
    opening, friction, shift = Opening.from_over_pi(0.75, 0.15), Friction(0.2, 5.0, 0.8), 0.03
    path = follow_whole(opening, friction, 0.3, points=121, offset=shift)
    touch = path.events[0].eps
    run = mjsnap.run(phi=0.75, psi=0.15, mu_i=0.2, mu_e=5.0, offset=shift, material=THIN)
    median, worst = _errors(run.curve, path)
    _, away = _errors(run.curve, path, exclude=(touch, touch + 0.03))
    print(f"offset 0.03 R at (0.75, 0.15), corners held: F median {100 * median:.2f} %, max {100 * worst:.2f} % "
          f"(target 2 %); max away from the touch's 0.03 {100 * away:.2f} %")
    print(f"  far corner's touch: simulated {_first_touch(run.curve, 'edge-left'):.4f} (records every 0.002), "
          f"path {touch:.4f}")
    print(f"  chord's turn: simulated {run.to_dict()['sides']['rotation_deg']:+.3f} deg, path {_turn(path, shift):+.3f} deg")
    if speed_half:
        slow = mjsnap.run(phi=0.75, psi=0.15, mu_i=0.2, mu_e=5.0, offset=shift, material=THIN, speed=0.0075)
        for name, curve in (("default speed", run.curve), ("half speed", slow.curve)):
            window = (curve.eps > touch) & (curve.eps < touch + 0.03)
            over = np.abs(curve.force[window] / np.interp(curve.eps[window], path.eps, path.force) - 1).max()
            print(f"  overshoot after the touch, {name}: {100 * over:.2f} %; whole window max "
                  f"{100 * _errors(curve, path)[1]:.2f} %")


#: Mirror-symmetric set-ups: (Φ̃, Ψ̃, μ, material): unfolding at both thicknesses, and folding (corners sliding inward)
SYMMETRIC = ((0.6, 0.15, 0.2, THIN), (0.6, 0.15, 0.2, None), (0.85, 0.25, 0.3, None))


def symmetric_sides() -> None:
    for phi, psi, mu, material in SYMMETRIC:
        run = mjsnap.run(phi=phi, psi=psi, mu_i=mu, mu_e=mu, material=material)
        curve = run.curve
        names = [r.name for r in curve.roles]
        left, right = (curve.normal_force[:, names.index(n)] for n in ("edge-left", "edge-right"))
        keep = (curve.eps >= WINDOW[0]) & (curve.eps <= WINDOW[1])
        difference = np.abs(left[keep] - right[keep]) / (0.5 * (left[keep] + right[keep]))
        path = follow_whole(Opening.from_over_pi(phi, psi), Friction(mu, mu, 0.8), WINDOW[1])
        singular = [f"{e.kind.value} at {e.eps:.3f}" for e in path.events if e.contact is None] or ["none"]
        strip = "thin" if material is THIN else "paper's strip"
        print(f"symmetric ({psi}, {phi}), mu {mu}, {strip}: corners' normal forces differ by median "
              f"{100 * np.median(difference):.2f} %, max {100 * difference.max():.2f} % (target 2 % where the symmetric "
              f"path is stable; its singular points: {', '.join(singular)})")


def bifurcation() -> None:
    """(0.9, 0.35), μ 0.2, thin: the symmetric path bifurcates (antisymmetric) at ε ≈ 0.152.  The tips' load
    difference, aligned and with a 1e-3 R offset, before and after it."""
    opening, friction = Opening.from_over_pi(0.9, 0.35), Friction(0.2, 0.2, 0.8)
    for shift in (0.0, 1e-3):
        path = follow_whole(opening, friction, 0.3, offset=shift)
        star = next(e.eps for e in path.events if e.kind.value == "bifurcation")
        run = mjsnap.run(phi=0.9, psi=0.35, mu_i=0.2, mu_e=0.2, offset=shift, material=THIN)
        curve = run.curve
        names = [r.name for r in curve.roles]
        left, right = (curve.normal_force[:, names.index(n)] for n in ("tip-left", "tip-right"))
        relative = np.abs(left - right) / (0.5 * (left + right) + 1e-12)
        before = relative[(curve.eps >= 0.05) & (curve.eps < star)].max()
        after = relative[(curve.eps >= star) & (curve.eps <= 0.3)].max()
        print(f"(0.35, 0.9), mu 0.2, thin, offset {shift:g}: path's bifurcation at {star:.4f}; the tips' loads differ by "
              f"max {100 * before:.2f} % before it (from 0.05), {100 * after:.2f} % after it")


def leaving_the_symmetric_path(speeds=(0.015, 0.0025, 0.001)) -> None:
    """(0.35, 0.9), μ 0.2, kinetic off, 1 % more friction on the left corner: where the tips' loads first differ by
    5 % of F, on the imperfect whole path and in the simulation as the speed falls (issue 25, part 1's bifurcation
    target; the arch's: benchmarks/arch.py)."""
    opening, friction = Opening.from_over_pi(0.9, 0.35), Friction(0.2, 0.2, None, mu_e_left=0.202)
    path = follow_whole(opening, friction, 0.3, points=151)
    apart = np.abs(path.normal("tip-left") - path.normal("tip-right"))[1:] / path.force[1:]
    print(f"(0.35, 0.9), mu 0.2, kinetic off, mu_e left 0.202: the imperfect path's tips differ by 5 % at "
          f"{np.interp(0.05, apart, path.eps[1:]):.4f} (the symmetric path bifurcates at 0.152)", flush=True)
    for speed in speeds:
        result = mjsnap.run(phi=0.9, psi=0.35, mu_i=0.2, mu_e=0.2, sides={"mu_e_left": 0.202}, kinetic_ratio=None,
                            speed=speed, material=THIN)
        curve, names = result.curve, [role.name for role in result.curve.roles]
        tips = np.abs(curve.normal_force[:, names.index("tip-left")] - curve.normal_force[:, names.index("tip-right")])
        apart = tips / np.maximum(curve.force, 1e-12)
        late = (curve.eps > 0.02) & (apart > 0.05)
        print(f"  speed {speed:g}: the simulated tips differ by 5 % from eps {curve.eps[late][0] if late.any() else None}"
              f", by {100 * apart[-1]:.1f} % at 0.3", flush=True)


if __name__ == "__main__":
    unequal_friction()
    offset()
    symmetric_sides()
    bifurcation()
    leaving_the_symmetric_path()
