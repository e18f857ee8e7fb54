"""Phase maps from the quasi-static path (issue 27, part 3): `sweep --engine quasistatic` against MuJoCo.

    python benchmarks/quasistatic_engine.py [--repeats 3]

Prints the wall time of the paper's Fig. 3a grid (22 x 16 over its (Φ̃, Ψ̃) range, μ 0.2) on the quasi-static
engine with 2 workers (median of the repeats); a 25 x 25 map of that range, and the 100 x 100 map's time from it
(16 times its points; target 15 min); the same for a 4 x 3 sub-grid on both engines (the speed-up per point), and
how often the two engines' modes agree on that sub-grid (the paper's strip, and thin).
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

import mjsnap
from mjsnap.scenario import PAPER_PHI_RANGE, PAPER_PSI_RANGE


def timed_sweep(folder: Path, name: str, **grid) -> tuple[float, list]:
    start = time.perf_counter()
    mjsnap.sweep(db=folder / f"{name}.db", jobs=2, progress=False, **grid)
    wall = time.perf_counter() - start
    return wall, list(mjsnap.load_sweep(folder / f"{name}.db"))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    repeats = parser.parse_args().repeats
    fig3a = {"phi": f"{PAPER_PHI_RANGE[0]}:{PAPER_PHI_RANGE[1]}:22", "psi": f"{PAPER_PSI_RANGE[0]}:{PAPER_PSI_RANGE[1]}:16"}
    with tempfile.TemporaryDirectory() as tmp:
        walls = [timed_sweep(Path(tmp), f"fig3a{k}", engine="quasistatic", **fig3a)[0] for k in range(repeats)]
        print(f"Fig. 3a grid (352 points) on the quasi-static engine, 2 workers: median {statistics.median(walls):.1f} s "
              f"of {repeats} ({', '.join(f'{w:.1f}' for w in walls)})", flush=True)
        # the 100 x 100 map's target (15 min on 2 cores) from a 25 x 25 map of the same range: 16 times its points
        square = {"phi": f"{PAPER_PHI_RANGE[0]}:{PAPER_PHI_RANGE[1]}:25", "psi": f"{PAPER_PSI_RANGE[0]}:{PAPER_PSI_RANGE[1]}:25"}
        wall, points = timed_sweep(Path(tmp), "square", engine="quasistatic", **square)
        print(f"25 x 25 map ({len(points)} points) on the quasi-static engine, 2 workers: {wall:.1f} s; a 100 x 100 map, "
              f"16 times its points: about {16 * wall / 60:.1f} min (target 15 min)", flush=True)
        sub = {"phi": "0.6:0.9:4", "psi": "0.1:0.35:3"}
        for label, material in (("paper's strip", None), ("thin", mjsnap.Material(thickness=5e-5))):
            engine_wall, engine = timed_sweep(Path(tmp), f"q{label[0]}", engine="quasistatic", material=material, **sub)
            sim_wall, simulated = timed_sweep(Path(tmp), f"m{label[0]}", material=material, **sub)
            key = {(round(r.params.opening.phi_over_pi, 6), round(r.params.opening.psi_over_pi, 6)): r for r in engine}
            same = [key[(round(r.params.opening.phi_over_pi, 6), round(r.params.opening.psi_over_pi, 6))].mode == r.mode
                    for r in simulated]
            print(f"4 x 3 sub-grid, {label}: quasi-static {engine_wall:.1f} s, MuJoCo {sim_wall:.1f} s "
                  f"({sim_wall / engine_wall:.0f} x); modes agree at {int(np.sum(same))} of {len(same)}", flush=True)
            for r in simulated:
                e = key[(round(r.params.opening.phi_over_pi, 6), round(r.params.opening.psi_over_pi, 6))]
                if e.mode != r.mode:
                    print(f"  ({r.params.opening.psi_over_pi:.3g}, {r.params.opening.phi_over_pi:.3g}): MuJoCo "
                          f"{r.mode.value if r.mode else None}, quasi-static {e.mode.value if e.mode else None}")


if __name__ == "__main__":
    main()
