"""`mjsnap paper` on the default grid, timed as a user runs it (issue 27, part 4: at most 9 min on 2 cores).

    python benchmarks/bench_paper.py [--jobs 2]

Runs the command once into a temporary folder (a second run would only resume it) and prints its wall time and
the target.  About 6 minutes on the project's 2-core VM.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time

TARGET_SECONDS = 9 * 60


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2)
    jobs = parser.parse_args().jobs
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        subprocess.run([sys.executable, "-m", "mjsnap", "paper", "--out", out, "--jobs", str(jobs), "--quiet"], check=True)
        wall = time.perf_counter() - start
    verdict = "met" if wall <= TARGET_SECONDS else "missed"
    print(f"mjsnap paper, default grid, {jobs} workers: {wall / 60:.1f} min ({wall:.0f} s); target 9 min: {verdict}")


if __name__ == "__main__":
    main()
