"""The ``paper`` command: the paper's figures and claims, reproduced with simulations."""

from __future__ import annotations

import argparse
import os
import sys
from typing import TextIO

from ..errors import InputError, Interrupted
from . import args as a


def cmd_paper(args: argparse.Namespace, out: TextIO) -> int:
    from ..io.files import writable_folder
    from ..studies.paper import PaperPlan, write_paper
    from .sweep_commands import run_with_bar

    if args.jobs < 1:
        raise InputError("jobs", args.jobs, "jobs >= 1")
    folder = writable_folder(args.out, "out")
    paper_plan = PaperPlan.quick(args.engine) if args.quick else PaperPlan.default(args.engine)

    def run(grid, label: str):
        outcome = run_with_bar(grid, folder / "paper.db", jobs=args.jobs, show=a.show_progress(args), quiet=args.quiet,
                               label=label).outcome
        if outcome.interrupted:
            raise Interrupted(f"interrupted: finished points are in {folder / 'paper.db'}; "
                                   "run the same command again to resume")
        for failure in outcome.failures:
            print(f"mjsnap paper: point failed ({failure.label}): {failure.error}", file=sys.stderr)

    written = write_paper(paper_plan, folder, run)
    a.report_written(args, written, out, out_folder=str(folder), grid="quick" if args.quick else "default")
    return 0



def add_commands(commands) -> None:
    paper = commands.add_parser(
        "paper", help="reproduce the paper's Figs. 2, 3a and 4 with simulations, and a report",
        description=("Run the simulations behind the paper's figures (resumable: DIR/paper.db), draw Fig. 2, "
                     "Fig. 3a and Fig. 4a-e with simulation points, and write report.md. The default grid takes "
                     "about 6 min on 2 cores; --quick a coarse one in about 2 min."))
    paper.add_argument("--out", "-o", required=True, metavar="DIR", help="output folder")
    paper.add_argument("--quick", action="store_true", help="coarse grids (CI runs this)")
    paper.add_argument("--engine", choices=("mujoco", "quasistatic"), default="mujoco",
                       help="what computes each point: MuJoCo (default), or the theory's quasi-static path (the "
                            "figures from theory, the default grid in about a minute)")
    paper.add_argument("--jobs", "-j", type=a.integer, default=os.cpu_count() or 1, metavar="N",
                       help=f"worker processes (default {os.cpu_count()})")
    a.add_output(paper, json_help="print the files written as one JSON object", progress=True)
    paper.set_defaults(handler=cmd_paper)


