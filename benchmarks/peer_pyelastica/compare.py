"""mjsnap against PyElastica on the same pinned-contact indentation, both against the elastica.

(Φ̃, Ψ̃) = (0.75, 0.15), corners held and a sticky indenter (μ = 5), indented to ε = 0.2 with
mjsnap's loading ramp.  mjsnap runs the thin strip (t/R = 0.0026), which is the elastica's
limit; PyElastica's rod radius r is a numerical knob of the same kind (shear and stretch
stiffness ∝ 1/r², stable step ∝ r²).  Errors are F_y/F_elastica − 1 at ε = 0.05, 0.1, 0.2.

    pip install -e '.[peer]'
    python benchmarks/peer_pyelastica/compare.py            # ~5 min on 2 cores
    python benchmarks/peer_pyelastica/compare.py --convergence

Writes results.md and accuracy_cost.png next to this file.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from indentation import PeerSettings, run_peer  # noqa: E402

from mjsnap.engines.mujoco.numerics import Numerics  # noqa: E402
from mjsnap.params import RunParams  # noqa: E402
from mjsnap.scenario import DisplacementRamp, Friction, Material  # noqa: E402
from mjsnap.simulate import simulate  # noqa: E402
from mjsnap.theory.elastica import follow_path  # noqa: E402
from mjsnap.scenario import Opening  # noqa: E402

PHI, PSI, EPS_MAX = 0.75, 0.15, 0.2
CHECKS = (0.05, 0.1, 0.2)
THIN = Material(thickness=0.05e-3)
MJSNAP_SEGMENTS = (20, 40, 60, 120)
HEADLINE_SEGMENTS = 60
#: (elements, rod radius r/R): resolution and slenderness, from coarse to fine.
PEER_CONFIGS = ((20, 0.025), (40, 0.025), (80, 0.025), (40, 0.0125))
HEADLINE_PEER = (80, 0.025)   # the most accurate per second of the four (measured)


def elastica_reference():
    return follow_path(Opening.from_over_pi(PHI, PSI), EPS_MAX, points=81)


def errors(eps, force, path) -> list[float]:
    return [float(np.interp(e, eps, force) / np.interp(e, path.eps, path.force) - 1) for e in CHECKS]


def run_mjsnap(segments: int):
    params = RunParams.of(Opening.from_over_pi(PHI, PSI), material=THIN, friction=Friction(5.0, 5.0),
                          numerics=Numerics(segments=segments), loading=DisplacementRamp(eps_max=EPS_MAX))
    run = simulate(params)
    return run.curve.eps, run.curve.force, run.wall_time, run.steps


def run_pyelastica(elements: int, radius: float, **settings):
    result = run_peer(PHI, PSI, EPS_MAX, PeerSettings(elements=elements, rod_radius=radius, **settings))
    return result.eps, result.force, result.wall_s, result.steps


def measure(runner, repeats: int, path) -> dict:
    walls, last = [], None
    for _ in range(repeats):
        last = runner()
        walls.append(last[2])
    eps, force, _, steps = last
    return {"errors": errors(eps, force, path), "wall": statistics.median(walls), "walls": walls, "steps": steps}


def convergence(path) -> None:
    """PyElastica's own settings, varied one at a time at (40 elements, r = 0.025)."""
    base = run_pyelastica(40, 0.025)
    variants = {"time step halved (courant 0.45)": dict(courant=0.45),
                "damping halved (0.25)": dict(damping=0.25),
                "contact stiffness x10": dict(contact_stiffness=1e5, courant=0.6)}
    print("PyElastica convergence at 40 elements, r = 0.025: max |dF/F| over eps in [0.05, 0.2]")
    grid = np.linspace(0.05, 0.2, 31)
    reference = np.interp(grid, base[0], base[1])
    for name, change in variants.items():
        other = run_pyelastica(40, 0.025, **change)
        print(f"  {name:<34} {np.max(np.abs(np.interp(grid, other[0], other[1]) / reference - 1)):.4f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=5, help="runs of each headline configuration (default 5)")
    parser.add_argument("--convergence", action="store_true", help="only PyElastica's convergence checks")
    args = parser.parse_args()
    path = elastica_reference()
    run_pyelastica(20, 0.05)   # numba compiles on the first run: not timed
    if args.convergence:
        convergence(path)
        return
    rows = []
    for segments in MJSNAP_SEGMENTS:
        repeats = args.repeats if segments == HEADLINE_SEGMENTS else 1
        rows.append(("mjsnap", f"N = {segments}", measure(lambda: run_mjsnap(segments), repeats, path)))
    for elements, radius in PEER_CONFIGS:
        repeats = args.repeats if (elements, radius) == HEADLINE_PEER else 1
        rows.append(("PyElastica", f"n = {elements}, r = {radius:g}",
                     measure(lambda: run_pyelastica(elements, radius), repeats, path)))
    lines = ["| simulator | resolution | steps | wall to ε = 0.2 [s] | error ε=0.05 | error ε=0.1 | error ε=0.2 |",
             "|---|---|---|---|---|---|---|"]
    for name, resolution, m in rows:
        e = m["errors"]
        median = f"{m['wall']:.2f}" + (f" (median of {len(m['walls'])}, {min(m['walls']):.2f}-{max(m['walls']):.2f})"
                                       if len(m["walls"]) > 1 else "")
        lines.append(f"| {name} | {resolution} | {m['steps']} | {median} | {100 * e[0]:+.2f} % | {100 * e[1]:+.2f} % | "
                     f"{100 * e[2]:+.2f} % |")
    head_m = next(m for n, r, m in rows if n == "mjsnap" and r == f"N = {HEADLINE_SEGMENTS}")
    head_p = next(m for n, r, m in rows if n == "PyElastica" and r.startswith(f"n = {HEADLINE_PEER[0]}, r = {HEADLINE_PEER[1]:g}"))
    worst = lambda m: max(abs(x) for x in m["errors"])  # noqa: E731
    summary = (f"Headline: mjsnap N = {HEADLINE_SEGMENTS} takes {head_m['wall']:.2f} s with worst error "
               f"{100 * worst(head_m):.2f} %; PyElastica n = {HEADLINE_PEER[0]}, r = {HEADLINE_PEER[1]:g} takes "
               f"{head_p['wall']:.1f} s with worst error {100 * worst(head_p):.2f} %: mjsnap is "
               f"{head_p['wall'] / head_m['wall']:.0f}x faster at {worst(head_p) / worst(head_m):.1f}x smaller error.")
    text = "\n".join(lines) + "\n\n" + summary + "\n"
    print(text)
    (HERE / "results.md").write_text(text)
    fig = Figure(figsize=(6.4, 4.4), layout="constrained")
    ax = fig.add_subplot()
    for name, marker in (("mjsnap", "o"), ("PyElastica", "s")):
        chosen = [(m["wall"], worst(m), r) for n, r, m in rows if n == name]
        ax.loglog([c[0] for c in chosen], [100 * c[1] for c in chosen], marker=marker, label=name)
        for wall, error, label in chosen:
            ax.annotate(label, (wall, 100 * error), fontsize=6, xytext=(4, 3), textcoords="offset points")
    ax.set_xlabel("wall time to ε = 0.2 [s] (one core)")
    ax.set_ylabel("worst |F/F_elastica − 1| at ε = 0.05, 0.1, 0.2 [%]")
    ax.set_title("(Φ̃, Ψ̃) = (0.75, 0.15), pinned contacts", fontsize=9)
    ax.legend()
    fig.savefig(HERE / "accuracy_cost.png", dpi=150)


if __name__ == "__main__":
    main()
