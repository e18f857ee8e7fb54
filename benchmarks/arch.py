"""The arch as the experiment loads it (issue 25, part 2): the simulation against the whole arch's quasi-static path.

    python benchmarks/arch.py

Prints, thin strip (t = 0.05 mm):
- the whole arch against the single-point arch's path (extrapolated from three small mouths), symmetric, ε ≤ 0.3;
- (0.6, μ 1) to the plate: the force against the path (max / median), its maximum, and where the path snaps
  (the ends' ratio reaching μ, kinetic 0.8) against where the simulated ends slip (target: within 0.03);
- (0.9, μ 0.3), and (0.75, μ 0.3) past its roll, at N and 2N: the same; and where the simulated force falls below
  half its maximum (target: within 0.03 of the path's snap);
- (0.9, μ 0.1) with 1 % more friction on the left end: where the crown has turned 0.5°, the path's against the
  simulation's at four speeds (the lean of the antisymmetric bifurcation; target within 0.02-0.03 as the speed falls).
- the slips, drops and the past-the-roll deviation under dt/2, speed/2 and 2N.
CI's quick variants: tests/test_whole_arch.py.
"""

from __future__ import annotations

import numpy as np

import mjsnap
from mjsnap.scenario import Friction, Opening
from mjsnap.scenario.scenario import ARCH_INDENTER_MU, ARCH_INDENTER_PSI
from mjsnap.theory.arch_path import follow_arch_quasistatic
from mjsnap.theory.quasistatic.whole_arch import follow_whole_arch

THIN = mjsnap.Material(thickness=5e-5)


def opening(phi: float) -> Opening:
    return Opening.from_over_pi(phi, ARCH_INDENTER_PSI, warn=False)


def crown_deg(result) -> np.ndarray:
    vertices = result.curve.vertices
    middle = vertices.shape[1] // 2
    return np.degrees(np.arctan2(vertices[:, middle + 2, 1] - vertices[:, middle - 2, 1],
                                 vertices[:, middle + 2, 0] - vertices[:, middle - 2, 0]))


def symmetric() -> None:
    print("the whole arch against the single-point arch's path, eps <= 0.3: max |F/F - 1|")
    for phi, mu in ((0.6, 0.1), (0.6, 1.0), (0.75, 0.3), (0.9, 0.5)):
        friction = Friction(mu, ARCH_INDENTER_MU, 0.8)
        whole = follow_whole_arch(opening(phi), friction, 0.3, points=61)
        half = follow_arch_quasistatic(opening(phi), friction, 0.3, points=31)
        error = np.abs(np.interp(half.eps[1:], whole.eps, whole.force) / half.force[1:] - 1.0).max()
        print(f"  ({phi:g}, mu {mu:g}): {error:.1e}", flush=True)


def snaps() -> None:
    print("the ends' dynamic slip: the path's snap against the simulated slip (target 0.03)")
    for phi, mu, eps_max, segments in ((0.6, 1.0, 1.3085, None), (0.9, 0.3, 0.36, None), (0.75, 0.3, 1.64, None),
                                       (0.75, 0.3, 1.64, 96)):
        path = follow_whole_arch(opening(phi), Friction(mu, ARCH_INDENTER_MU, 0.8), eps_max, points=411)
        result = mjsnap.run(scenario="arch", phi=phi, mu_i=mu, eps_max=eps_max, material=THIN, segments=segments)
        eps, force = result.curve.eps, result.curve.force
        window = (eps >= 0.05) & (eps <= min(eps_max, path.eps[-1]) - 0.01)
        error = force[window] / np.interp(eps[window], path.eps, path.force) - 1.0
        slip = next((e.eps for e in result.events if e.eps > 0.5 * path.eps[-1]), None)
        dropped = eps[force < 0.5 * np.maximum.accumulate(force)]
        peak, theory_peak = int(np.argmax(force[window])), int(np.argmax(path.force))
        print(f"  ({phi:g}, mu {mu:g}), N {segments or 48}: F against the path {100 * error.min():+.2f} .. "
              f"{100 * error.max():+.2f} % (median {100 * np.median(error):+.2f} %); peak {force[window][peak]:.3f} at "
              f"{eps[window][peak]:.3f} (path {path.force[theory_peak]:.3f} at {path.eps[theory_peak]:.3f}); path "
              f"{path.status.value} at {path.eps[-1]:.4f}, simulated ends slip at {slip}, F below half its maximum "
              f"from {dropped[0] if dropped.size else None} ({result.status.value})", flush=True)


def lean(speeds=(0.015, 0.00375, 0.001, 0.0005)) -> None:
    print("(0.9, mu 0.1), the left end mu 0.101: where the crown has turned 0.5 deg")
    friction = Friction(0.1, ARCH_INDENTER_MU, 0.8, mu_i_left=0.101)
    path = follow_whole_arch(opening(0.9), friction, 0.15, points=151)
    crown = np.degrees([s.crown_angle for s in path.states])
    bifurcation = [e.eps for e in follow_whole_arch(opening(0.9), Friction(0.1, ARCH_INDENTER_MU, 0.8), 0.1).events
                   if e.kind.value == "bifurcation"]
    print(f"  path: the symmetric one bifurcates at {bifurcation}; the imperfect one leans 0.5 deg at "
          f"{np.interp(0.5, crown, path.eps):.4f}", flush=True)
    for speed in speeds:
        result = mjsnap.run(scenario="arch", phi=0.9, mu_i=0.1, sides={"mu_i_left": 0.101}, eps_max=0.15,
                            speed=speed, material=THIN)
        simulated = crown_deg(result)
        turned = result.curve.eps[np.argmax(simulated > 0.5)] if (simulated > 0.5).any() else None
        print(f"  speed {speed:g}: the simulated crown 0.5 deg at {turned}, {simulated[-1]:.2f} deg at "
              f"eps {result.curve.eps[-1]:.3f} ({result.wall_time:.1f} s)", flush=True)


def convergence() -> None:
    """The reported arch figures under dt/2, speed/2 and 2N (thin strip): the ends' slip and the drop below half
    the maximum at (0.6, μ 1) and (0.75, μ 0.3), and the median / max deviation past the roll at (0.9, μ 0.5)."""
    print("convergence: the slip and the drop (eps), and past the roll F against the path (median / max)")
    variants = {"default": {}, "dt/2": {"timestep": 0.001}, "speed/2": {"speed": 0.0075}, "2N": {"segments": 96}}
    rolled = follow_whole_arch(opening(0.9), Friction(0.5, ARCH_INDENTER_MU, 0.8), 0.8, points=201)
    for name, change in variants.items():
        cells = []
        for phi, mu, eps_max in ((0.6, 1.0, 1.3085), (0.75, 0.3, 1.64)):
            result = mjsnap.run(scenario="arch", phi=phi, mu_i=mu, eps_max=eps_max, material=THIN, **change)
            eps, force = result.curve.eps, result.curve.force
            slip = next((e.eps for e in result.events if e.eps > 0.5 * eps_max), None)
            dropped = eps[force < 0.5 * np.maximum.accumulate(force)]
            drop = float(dropped[0]) if dropped.size else None
            cells.append(f"({phi:g}, mu {mu:g}) slip {slip}, drop {drop} ({result.status.value})")
        result = mjsnap.run(scenario="arch", phi=0.9, mu_i=0.5, eps_max=0.8, material=THIN, **change)
        window = (result.curve.eps >= 0.35) & (result.curve.eps <= 0.8)
        error = np.abs(result.curve.force[window] / np.interp(result.curve.eps[window], rolled.eps, rolled.force) - 1.0)
        cells.append(f"(0.9, mu 0.5) past the roll {100 * np.median(error):.2f} / {100 * error.max():.2f} %")
        print(f"  {name:8s} " + "; ".join(cells), flush=True)


if __name__ == "__main__":
    symmetric()
    snaps()
    lean()
    convergence()
