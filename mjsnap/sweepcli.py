"""The ``sweep``, ``export``, ``compare`` and ``paper`` subcommands (the edge: parsing, printing, files)."""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
import warnings
from pathlib import Path
from typing import TextIO

from . import cli
from .cli import integer, number
from .errors import InputError, Interrupted, OutsidePaperRangeWarning


# ----------------------------------------------------------------------------- sweep

def add_sweep_options(parser: argparse.ArgumentParser) -> None:
    grid = parser.add_argument_group("grid (START:STOP:COUNT, inclusive, or a comma list; angles over π)")
    grid.add_argument("--phi", required=True, metavar="SPEC", help="shell angles Φ/π, e.g. 0.55:0.9:8")
    grid.add_argument("--psi", required=True, metavar="SPEC", help="hole angles Ψ/π, e.g. 0.1:0.35:6")
    grid.add_argument("--mu-i", default="0.2", metavar="SPEC", help="indenter friction values (default 0.2)")
    grid.add_argument("--mu-e", default="0.2", metavar="SPEC", help="corner friction values (default 0.2)")
    cli._add_material(parser)
    cli._add_kinetic(parser.add_argument_group("friction"))
    cli._add_numerics(parser)
    where = parser.add_argument_group("execution")
    where.add_argument("--db", required=True, metavar="FILE.db", help="results database (SQLite); resumed if it exists")
    where.add_argument("--jobs", "-j", type=integer, default=os.cpu_count() or 1, metavar="N",
                       help=f"worker processes (default: the number of cores, {os.cpu_count()})")
    where.add_argument("--executor", choices=("local", "dask"), default="local",
                       help="local process pool (default), or a Dask distributed cluster")
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="Dask scheduler, e.g. tcp://host:8786 (default with --executor dask: a LocalCluster of --jobs workers)")
    where.add_argument("--mcap", metavar="DIR", help="also write one MCAP per point into DIR")
    where.add_argument("--frame-interval", type=number, default=0.1, metavar="T",
                       help="simulated time between 3D frames in the MCAPs (default 0.1)")
    where.add_argument("--json", action="store_true", help="print the outcome as one JSON object")
    where.add_argument("--quiet", action="store_true", help="no progress bar")


def _grid(args: argparse.Namespace):
    from .grid import SweepGrid, parse_axis
    from .params import Friction, RunParams
    from .theory.geometry import PAPER_PHI_RANGE, PAPER_PSI_RANGE, Opening

    axes = {name: parse_axis(getattr(args, name), name) for name in ("phi", "psi", "mu_i", "mu_e")}
    for name in ("mu_i", "mu_e"):
        for value in axes[name]:
            if value < 0:
                raise InputError(name, value, f"{name} >= 0 (a friction coefficient)")
    numerics = cli._numerics(args)
    if not 0.0 < numerics.eps_max < 1.0:
        raise InputError("eps_max", numerics.eps_max, "0 < eps_max < 1 (points whose tip height is lower are skipped)")
    # The template's opening is replaced at every point; it only has to admit eps_max.
    template = RunParams(Opening.from_over_pi(0.99, 0.01, warn=False), cli._material(args),
                         Friction(axes["mu_i"][0], axes["mu_e"][0], cli._kinetic_ratio(args)), numerics)
    grid = SweepGrid(axes["phi"], axes["psi"], axes["mu_i"], axes["mu_e"], template)
    if not grid.points()[0]:
        raise InputError("grid", f"phi={list(grid.phi)} psi={list(grid.psi)}",
                         "at least one point with psi < phi and eps_max below its tip height")
    for name, (low, high) in (("phi", PAPER_PHI_RANGE), ("psi", PAPER_PSI_RANGE)):   # warn once all is valid
        outside = [v for v in axes[name] if not low <= v <= high]
        if outside:
            warnings.warn(f"{name} values {', '.join(f'{v:g}' for v in outside)} are outside the paper's range "
                          f"[{low:g}, {high:g}]; results are extrapolated", OutsidePaperRangeWarning)
    return grid


def _check_execution(args: argparse.Namespace) -> None:
    import math

    if args.jobs < 1:
        raise InputError("jobs", args.jobs, "jobs >= 1")
    if args.scheduler is not None and args.executor != "dask":
        raise InputError("scheduler", args.scheduler, "only with --executor dask")
    if not (math.isfinite(args.frame_interval) and args.frame_interval > 0):
        raise InputError("frame_interval", args.frame_interval, "frame_interval > 0")


def _bar(total: int, label: str, quiet: bool):
    from tqdm import tqdm

    return tqdm(total=total, desc=label, unit="pt", file=sys.stderr, disable=quiet or total == 0, smoothing=0.1)


def execute_sweep(grid, db: Path, *, jobs: int, executor: str = "local", scheduler: str | None = None,
                  mcap: Path | None = None, frame_interval: float = 0.1, quiet: bool = True, label: str = "sweep"):
    """Plan, run and commit a sweep; returns (plan, outcome, counts of modes this run).  The CLI's core."""
    from collections import Counter

    from .output import writable_folder
    from .sweep import InProcess, PointFailure, make_executor, plan, run_sweep
    from .sweepdb import SweepWriter, check_target

    runs, skipped = grid.points()
    if not runs:
        raise InputError("grid", f"phi={list(grid.phi)} psi={list(grid.psi)}",
                         "at least one point with psi < phi and eps_max below its tip height")
    check_target(db)   # every refusal comes before the first file is made
    mcap_folder = writable_folder(mcap, "mcap") if mcap is not None else None
    modes: Counter = Counter()
    with SweepWriter(db) as writer:
        sweep = plan(runs, writer.finished_keys(), skipped=skipped, mcap_folder=mcap_folder,
                     frame_interval=frame_interval)
        with _bar(len(sweep.tasks), label, quiet) as bar:
            def on_point(result) -> None:
                if not isinstance(result, PointFailure):
                    modes[result["mode"] or "diverged"] += 1
                    bar.set_postfix_str(", ".join(f"{k} {v}" for k, v in sorted(modes.items())), refresh=False)
                bar.update(1)

            # No more workers than points; nothing left to run needs no workers at all.
            runner = (make_executor(executor, jobs=min(jobs, len(sweep.tasks)), scheduler=scheduler)
                      if sweep.tasks else InProcess())
            outcome = run_sweep(writer, sweep, runner, on_point)
    return sweep, outcome, dict(modes)


def cmd_sweep(args: argparse.Namespace, out: TextIO) -> int:
    grid = _grid(args)
    _check_execution(args)
    started = time.perf_counter()
    sweep, outcome, modes = execute_sweep(grid, Path(args.db), jobs=args.jobs, executor=args.executor,
                                          scheduler=args.scheduler, mcap=Path(args.mcap) if args.mcap else None,
                                          frame_interval=args.frame_interval, quiet=args.quiet)
    elapsed = time.perf_counter() - started
    stored = sweep.finished + outcome.ran
    for failure in outcome.failures:
        print(f"mjsnap sweep: point failed ({failure.label}): {failure.error}", file=sys.stderr)
    if outcome.interrupted:
        raise Interrupted(f"interrupted: {stored} of {sweep.total} points are in {args.db}; "
                               "run the same command again to resume")
    record = {"db": args.db, "points": sweep.total, "ran": outcome.ran, "already_done": sweep.finished,
              "failed": len(outcome.failures), "skipped": list(sweep.skipped), "modes_this_run": modes,
              "wall_s": elapsed, "option_sets": list(sweep.option_sets)}
    if args.json:
        cli.print_json(record, out)
    else:
        rate = f", {60 * outcome.ran / elapsed:.0f} runs/min" if outcome.ran else ""
        out.write(f"sweep: {sweep.total} points: {outcome.ran} ran, {sweep.finished} already in {args.db}"
                  f"{rate} ({elapsed:.1f} s)\n")
        if modes:
            out.write("  modes: " + ", ".join(f"{k} {v}" for k, v in sorted(modes.items())) + "\n")
        if sweep.skipped:
            out.write(f"  skipped {len(sweep.skipped)} grid combinations: {sweep.skipped[0]}"
                      + (" ..." if len(sweep.skipped) > 1 else "") + "\n")
        out.write(f"next: mjsnap compare {args.db}\n")
    return 1 if outcome.failures else 0


# ----------------------------------------------------------------------------- export

EXPORT_COLUMNS = (
    "phi", "psi", "mu_i", "mu_e", "mode", "status", "eps_first_slip", "first_slip_contact", "first_slip_direction",
    "reverse_corner_slip", "peak_force", "peak_force_N", "eps_reached", "tip_left", "tip_right",
    "linear_mode", "linear_slip", "eta_i", "eta_e", "force_slope", "elastica_slip", "elastica_eps_first_slip",
    "elastica_status", "message", "wall_s", "options_id", "key",
)


def cmd_export(args: argparse.Namespace, out: TextIO) -> int:
    from .output import csv_text, write_text
    from .sweepdb import choose_option_set, open_existing, option_sets, points

    connection = open_existing(args.db)
    sets = [choose_option_set(connection, args.db, args.options)] if args.options else \
        [s for s in option_sets(connection) if s.points]
    if not sets:
        raise InputError("db", args.db, "a database with at least one finished point (this one has none)")
    rows = [row for s in sets for row in points(connection, s.id)]
    target = Path(args.csv)
    _check_parent(target, "csv")
    columns = {name: [row[name] for row in rows] for name in EXPORT_COLUMNS}
    for name in ("segments", "timestep", "speed", "eps_max"):
        by_set = {s.id: s.options["numerics"][name] for s in sets}
        columns[name] = [by_set[row["options_id"]] for row in rows]
    write_text(target, csv_text(columns, _cell))
    if args.curves:
        curve_target = Path(args.curves)
        _check_parent(curve_target, "curves")
        long = {"key": [], "phi": [], "psi": [], "mu_i": [], "mu_e": [], "eps": [], "force": []}
        for row in rows:
            eps, force = json.loads(row["curve_eps"]), json.loads(row["curve_force"])
            for name in ("key", "phi", "psi", "mu_i", "mu_e"):
                long[name].extend([row[name]] * len(eps))
            long["eps"].extend(eps)
            long["force"].extend(force)
        write_text(curve_target, csv_text(long, _cell))
        out.write(f"wrote {curve_target}\n")
    if len(sets) > 1:
        print(f"mjsnap export: note: {len(sets)} option sets exported; the options_id column tells them apart",
              file=sys.stderr)
    out.write(f"wrote {target} ({len(rows)} points)\n")
    return 0


def _cell(value) -> str:
    from .results import format_value

    if value is None:
        return ""
    return value if isinstance(value, str) else format_value(value)


def _check_parent(target: Path, parameter: str) -> None:
    from .output import writable_folder

    writable_folder(target.parent if target.parent != Path("") else Path("."), parameter)


# ----------------------------------------------------------------------------- compare

def _comparison(db: str, wanted: str | None, near: float):
    from .compare import compare
    from .sweepdb import choose_option_set, open_existing, points

    import math

    if not (math.isfinite(near) and 0 <= near < 0.5):
        raise InputError("near", near, "0 <= near < 0.5 (a distance in the (Ψ/π, Φ/π) plane)")
    connection = open_existing(db)
    chosen = choose_option_set(connection, db, wanted)
    return chosen, compare(list(points(connection, chosen.id)), near)


def comparison_figure(comparison, title: str = ""):
    from . import plots
    from .compare import phase_panels

    return plots.sim_phase_figure(phase_panels(comparison.points), title=title)


def cmd_compare(args: argparse.Namespace, out: TextIO) -> int:
    from .compare import format_confusion_rows
    from .output import save_figure, write_json, writable_folder

    if args.list < 0:
        raise InputError("list", args.list, "list >= 0")
    chosen, comparison = _comparison(args.db, args.options, args.near)
    folder = writable_folder(args.out or Path(args.db).with_suffix("").as_posix() + "_compare", "out")
    record = {"db": args.db, "options_id": chosen.id, "options": chosen.options, **comparison.to_dict()}
    written = [write_json(folder / "comparison.json", record),
               save_figure(folder / f"phase_sim_vs_theory.{args.format}",
                           comparison_figure(comparison, f"{args.db}: simulation over the linear theory"))]
    if args.json:
        cli.print_json(record, out)
        return 0
    out.write(f"{args.db}: {len(comparison.points)} points (option set {chosen.id}), "
              f"{record['near_boundary_points']} within {args.near:g} of a linear boundary\n")
    for name, heading in (("linear", "paper's rule (linear theory)"),
                          ("linear_extended", "linear theory with corner slip out of the hole"),
                          ("elastica", "nonlinear elastica, first slip up to eps_max")):
        a = comparison.agreement[name]
        out.write(f"\nsimulation vs {heading}: agree {a['all'].text()}; "
                  f"away from boundaries {a['away from boundaries'].text()}\n")
        for line in format_confusion_rows(getattr(comparison, name)):
            out.write("  " + line + "\n")
    wrong = comparison.disagreements
    out.write(f"\n{len(wrong)} points differ from the paper's rule:\n")
    for p in wrong[: args.list]:
        e = p.evidence
        out.write(f"  phi {p.phi:.4g} psi {p.psi:.4g} mu {p.mu_i:g}/{p.mu_e:g}: sim {p.sim}, rule {p.linear}, "
                  f"elastica {p.elastica}; {e['first_slip'] or e['reason']}"
                  f"{'; corner slid out of the hole' if e['reverse_corner_slip'] else ''}; "
                  f"{p.boundary_distance:.3f} from {p.nearest_boundary}\n")
    if len(wrong) > args.list:
        out.write(f"  ... {len(wrong) - args.list} more in {written[0]}\n")
    for path in written:
        out.write(f"wrote {path}\n")
    return 0


# ----------------------------------------------------------------------------- paper

def cmd_paper(args: argparse.Namespace, out: TextIO) -> int:
    from .output import writable_folder
    from .paper import PaperPlan, write_paper

    if args.jobs < 1:
        raise InputError("jobs", args.jobs, "jobs >= 1")
    folder = writable_folder(args.out, "out")
    paper_plan = PaperPlan.quick() if args.quick else PaperPlan.default()

    def run(grid, label: str):
        sweep, outcome, _ = execute_sweep(grid, folder / "paper.db", jobs=args.jobs, quiet=args.quiet, label=label)
        if outcome.interrupted:
            raise Interrupted(f"interrupted: finished points are in {folder / 'paper.db'}; "
                                   "run the same command again to resume")
        for failure in outcome.failures:
            print(f"mjsnap paper: point failed ({failure.label}): {failure.error}", file=sys.stderr)

    written = write_paper(paper_plan, folder, run)
    for path in written:
        out.write(f"wrote {path}\n")
    return 0


def add_commands(commands) -> None:
    sweep = commands.add_parser(
        "sweep", help="many runs over a (Φ, Ψ, μ_i, μ_e) grid into a resumable SQLite database",
        description=("Run the simulator over a grid on local processes or a Dask cluster. Each point is committed "
                     "to --db as it finishes; the same command again skips finished points. Changing a run "
                     "option makes new points (an option set of their own), never a mix."))
    add_sweep_options(sweep)
    sweep.set_defaults(handler=cmd_sweep)

    export = commands.add_parser("export", help="write a sweep database out as CSV, one row per point",
                                 description="Export the points of a sweep database as CSV (angles over π).")
    export.add_argument("db", metavar="DB")
    export.add_argument("--csv", required=True, metavar="FILE", help="the table, one row per point")
    export.add_argument("--curves", metavar="FILE", help="also the force curves, one row per sample")
    export.add_argument("--options", metavar="ID", help="only this option set (default: all, with an options_id column)")
    export.set_defaults(handler=cmd_export)

    compare = commands.add_parser(
        "compare", help="simulated modes against the linear theory and the elastica",
        description=("Confusion matrices and agreement of the simulated modes with the paper's rule, the linear "
                     "theory with corner slip out of the hole, and the elastica; the disagreements with their "
                     "evidence; a Fig. 3a-style phase diagram."))
    compare.add_argument("db", metavar="DB")
    compare.add_argument("--options", metavar="ID", help="the option set to compare (needed if the database has several)")
    compare.add_argument("--near", type=number, default=0.02, metavar="D",
                         help="points closer than D (in Ψ/π, Φ/π) to a linear boundary are 'near' (default 0.02)")
    compare.add_argument("--out", "-o", metavar="DIR", help="where to write comparison.json and the figure "
                                                            "(default: DB's name + _compare)")
    compare.add_argument("--format", choices=("png", "svg", "pdf"), default="png")
    compare.add_argument("--list", type=integer, default=20, metavar="N", help="disagreements to print (default 20)")
    compare.add_argument("--json", action="store_true", help="print the comparison as one JSON object")
    compare.set_defaults(handler=cmd_compare)

    paper = commands.add_parser(
        "paper", help="reproduce the paper's Figs. 2, 3a and 4 with simulations, and a report",
        description=("Run the simulations behind the paper's figures (resumable: DIR/paper.db), draw Fig. 2, "
                     "Fig. 3a and Fig. 4a-e with simulation points, and write report.md. The default grid takes "
                     "about 7 min on 2 cores; --quick a coarse one in well under 2 min."))
    paper.add_argument("--out", "-o", required=True, metavar="DIR", help="output folder")
    paper.add_argument("--quick", action="store_true", help="coarse grids (CI runs this)")
    paper.add_argument("--jobs", "-j", type=integer, default=os.cpu_count() or 1, metavar="N",
                       help=f"worker processes (default {os.cpu_count()})")
    paper.add_argument("--quiet", action="store_true", help="no progress bars")
    paper.set_defaults(handler=cmd_paper)


__all__ = ["add_commands", "execute_sweep"]
