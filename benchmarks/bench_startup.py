"""Whole-process times of the commands a user types, against a baseline checkout (issue 17).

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
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(baseline)], capture_output=True)


if __name__ == "__main__":
    main()
