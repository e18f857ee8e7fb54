"""Whole-process times of the commands a user types, and simulate() alone, against a baseline checkout (issue 17).

    python benchmarks/bench_startup.py [--repeats 5] [--baseline 193b409]

The baseline is checked out into a temporary git worktree and run from its source with the
same interpreter and libraries (mjsnap is pure Python), so both are measured in the same run.
Prints the median and the spread (min–max) of each, and the ratio of the medians.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
COMMANDS = {
    "--help": ["--help"],
    "theory --json": ["theory", "--phi", "0.75", "--psi", "0.15", "--json"],
    "run --no-mcap --quiet": ["run", "--phi", "0.75", "--psi", "0.15", "--no-mcap", "--quiet", "--out", "{tmp}"],
}


#: simulate() of the default run at (0.75, 0.15), timed inside one process after a warm-up run; it runs in either
#: tree (the baseline predates the layers: its simulate and Opening live elsewhere).
SIMULATE = """
import json, pathlib, sys, time
import mjsnap
from mjsnap.params import RunParams
# by the tree's layout, not by a failed import: an editable install's finder would serve this checkout's
# modules for names the baseline lacks
if (pathlib.Path(mjsnap.__file__).parent / "engines").is_dir():
    from mjsnap.engines.mujoco.loop import simulate
    from mjsnap.scenario import Opening
    params = RunParams.of(Opening.from_over_pi(0.75, 0.15))
else:
    from mjsnap.simulate import simulate
    from mjsnap.theory.geometry import Opening
    params = RunParams(Opening.from_over_pi(0.75, 0.15))
simulate(params)
times = []
for _ in range(int(sys.argv[1])):
    start = time.perf_counter()
    steps = simulate(params).steps
    times.append(time.perf_counter() - start)
print(json.dumps({"times": times, "steps": steps, "package": mjsnap.__file__,
                  "simulate": sys.modules[simulate.__module__].__file__}))
"""


def _simulate_times(source: Path, repeats: int) -> tuple[list[float], int]:
    import json

    env = {**os.environ, "PYTHONPATH": str(source)}
    # cwd=source: ``python -c`` puts the working directory first on sys.path, so run from anywhere else and
    # from this checkout, it would import this checkout's mjsnap whatever PYTHONPATH says
    done = subprocess.run([sys.executable, "-c", SIMULATE, str(repeats)], check=True, env=env, capture_output=True,
                          text=True, cwd=source)
    record = json.loads(done.stdout)
    for ran in (record["package"], record["simulate"]):
        if not Path(ran).resolve().is_relative_to(Path(source).resolve()):
            raise SystemExit(f"simulate() ran {ran}, not the tree at {source}")
    return record["times"], record["steps"]


def _time(source: Path, argv: list[str], repeats: int) -> list[float]:
    env = {**os.environ, "PYTHONPATH": str(source)}
    times = []
    for _ in range(repeats):
        with tempfile.TemporaryDirectory() as tmp:
            args = [a.replace("{tmp}", tmp) for a in argv]
            start = time.perf_counter()
            subprocess.run([sys.executable, "-m", "mjsnap.cli", *args], check=True, env=env, cwd=tmp,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            times.append(time.perf_counter() - start)
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--baseline", default="193b409", help="git revision to compare with (default 193b409)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tree:
        baseline = Path(tree) / "baseline"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(baseline), args.baseline],
                       check=True, capture_output=True)
        try:
            print(f"{'command':<24} {'this tree [s]':>22} {args.baseline + ' [s]':>22} {'ratio':>6}")
            for name, argv in COMMANDS.items():
                now, then = _time(ROOT, argv, args.repeats), _time(baseline, argv, args.repeats)
                a, b = statistics.median(now), statistics.median(then)
                print(f"{name:<24} {a:8.3f} ({min(now):.3f}-{max(now):.3f}) {b:8.3f} ({min(then):.3f}-{max(then):.3f})"
                      f" {a / b:6.2f}")
            (now, steps_now), (then, steps_then) = _simulate_times(ROOT, args.repeats), _simulate_times(baseline, args.repeats)
            a, b = statistics.median(now), statistics.median(then)
            print(f"{'simulate() in process':<24} {a:8.3f} ({min(now):.3f}-{max(now):.3f}) {b:8.3f} "
                  f"({min(then):.3f}-{max(then):.3f}) {a / b:6.2f}   ({steps_now} against {steps_then} steps)")
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(baseline)], capture_output=True)


if __name__ == "__main__":
    main()
