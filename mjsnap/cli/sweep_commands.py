"""The batch commands: ``sweep``, ``export`` and ``compare``."""

from __future__ import annotations

import argparse
import os
import sys
import time
import warnings
from pathlib import Path
from typing import TextIO

from ..errors import InputError, Interrupted, OutsidePaperRangeWarning
from . import args as a

# ----------------------------------------------------------------------------- sweep

def add_sweep_options(parser: argparse.ArgumentParser) -> None:
    grid = parser.add_argument_group("grid (START:STOP:COUNT, inclusive, or a comma list; angles over π)")
    grid.add_argument("--phi", required=True, metavar="SPEC", help="shell angles Φ/π, e.g. 0.55:0.9:8")
    grid.add_argument("--psi", required=True, metavar="SPEC", help="hole angles Ψ/π, e.g. 0.1:0.35:6")
    grid.add_argument("--mu-i", default="0.2", metavar="SPEC", help="indenter friction values (default 0.2)")
    grid.add_argument("--mu-e", default="0.2", metavar="SPEC", help="corner friction values (default 0.2)")
    a.add_side_friction(grid, axes=True)
    a.add_offset(grid, axes=True)
    a.add_insertion(parser)
    a.add_material(parser)
    a.add_kinetic(parser.add_argument_group("friction"))
    a.add_numerics(parser)
    where = parser.add_argument_group("execution")
    where.add_argument("--engine", choices=("mujoco", "quasistatic"), default="mujoco",
                       help="what computes each point: the MuJoCo simulation (default), or the theory's quasi-static "
                            "path (the symmetric hole to eps_max; a point in a fraction of a second)")
    where.add_argument("--db", required=True, metavar="FILE.db", help="results database (SQLite); resumed if it exists")
    where.add_argument("--jobs", "-j", type=a.integer, default=os.cpu_count() or 1, metavar="N",
                       help=f"worker processes (default: the number of cores, {os.cpu_count()})")
    where.add_argument("--executor", choices=("local", "dask"), default="local",
                       help="local process pool (default), or a Dask distributed cluster")
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="Dask scheduler, e.g. tcp://host:8786 "
                            "(default with --executor dask: a LocalCluster of --jobs workers)")
    where.add_argument("--mcap", metavar="DIR", help="also write one MCAP per point into DIR")
    where.add_argument("--frame-interval", type=a.number, default=0.1, metavar="T",
                       help="simulated time between 3D frames in the MCAPs (default 0.1)")
    a.add_output(parser, json_help="print the outcome as one JSON object", progress=True)


def _grid(args: argparse.Namespace):
    from ..batch.grid import SweepGrid, parse_axis
    from ..params import RunParams
    from ..scenario import PAPER_PHI_RANGE, PAPER_PSI_RANGE, Friction, Opening
    from ..scenario.friction import SIDE_OVERRIDES

    axes = {name: parse_axis(getattr(args, name), name) for name in ("phi", "psi", "mu_i", "mu_e")}
    for name in ("mu_i", "mu_e"):
        for value in axes[name]:
            Friction(**{name: value})   # the constructor names the bad value
    loading = a.loading(args)
    if getattr(args, "until", "eps_max") != "eps_max" and args.eps_max is not None:
        raise InputError("eps_max", args.eps_max, "no --eps-max with --until in a sweep (each point pushes to its plate)")
    if not 0.0 < loading.eps_max < 1.0:
        raise InputError("eps_max", loading.eps_max, "0 < eps_max < 1 (points whose tip height is lower are skipped)")
    # The template's opening is replaced at every point; it only has to admit eps_max.
    template = RunParams.of(Opening.from_over_pi(0.99, 0.01, warn=False), material=a.material(args),
                            friction=a.friction(args, axes["mu_i"][0], axes["mu_e"][0], sides=False), loading=loading,
                            numerics=a.numerics(args), **a.insertion(args)).with_changes(engine=args.engine)
    asymmetry = tuple((name, parse_axis(getattr(args, name), name)) for name in (*SIDE_OVERRIDES, "offset")
                      if getattr(args, name) is not None)
    from ..batch.sweep import check_engine

    check_engine(args.engine, asymmetry=[name for name, _ in asymmetry], mcap=args.mcap)
    for name, values in asymmetry:
        for value in values:
            if name != "offset":   # an offset's range depends on the point: the grid checks it there
                Friction(**{name: value})
    grid = SweepGrid(axes["phi"], axes["psi"], axes["mu_i"], axes["mu_e"], template, asymmetry)
    runs, skipped = grid.points()
    if not runs:
        offsets = [note for note in skipped if "offset =" in note]
        if offsets:   # every point skipped, some for the offset: that is the value at fault
            raise InputError("offset", args.offset, f"an offset some point can take ({offsets[0]})")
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
    if args.scheduler is not None:
        from ..batch.executors import check_scheduler

        check_scheduler(args.scheduler)


def duration_text(seconds: float) -> str:
    if seconds < 90:
        return f"{seconds:.0f} s"
    return f"{seconds / 60:.0f} min" if seconds < 5400 else f"{seconds / 3600:.1f} h"


def run_with_bar(grid, db: Path, *, jobs: int, show: bool, quiet: bool = False, label: str = "sweep", **options):
    """``batch.sweep.execute_sweep`` with the plan announced and a progress bar counting points and modes (on stderr)."""
    from collections import Counter

    from ..batch.sweep import PointFailure, estimated_seconds, execute_sweep

    state: dict = {}
    modes: Counter = Counter()

    def on_plan(sweep) -> None:
        if not quiet and sweep.tasks:
            workers = min(jobs, len(sweep.tasks))
            print(f"mjsnap {label}: {len(sweep.tasks)} points to run ({sweep.finished} already in {db}), "
                  f"roughly {duration_text(estimated_seconds(sweep.tasks, jobs))} on {workers} worker"
                  f"{'s' if workers > 1 else ''} (from a 2-core VM's timings; the bar's estimate follows this "
                  f"machine once points finish)", file=sys.stderr)
        state["bar"], _ = a.progress_bar(len(sweep.tasks), label, show, unit="pt")

    def on_point(result) -> None:
        bar = state["bar"]
        if not isinstance(result, PointFailure):
            modes[result["mode"] or "diverged"] += 1
            bar.set_postfix_str(", ".join(f"{k} {v}" for k, v in sorted(modes.items())), refresh=False)
        bar.update(1)

    try:
        return execute_sweep(grid, db, jobs=jobs, on_plan=on_plan, on_point=on_point, **options)
    finally:
        if "bar" in state:
            state["bar"].close()


def cmd_sweep(args: argparse.Namespace, out: TextIO) -> int:
    grid = _grid(args)
    _check_execution(args)
    started = time.perf_counter()
    report = run_with_bar(grid, Path(args.db), jobs=args.jobs, executor=args.executor, scheduler=args.scheduler,
                          mcap=args.mcap, frame_interval=args.frame_interval,
                          show=a.show_progress(args), quiet=args.quiet)
    sweep, outcome, modes = report.plan, report.outcome, report.modes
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
        a.print_json(record, out)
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

def cmd_export(args: argparse.Namespace, out: TextIO) -> int:
    from ..io.columns import write_dictionary
    from ..io.export import export_curves, export_table
    from ..io.files import cell_text, csv_text, output_file, write_text
    from ..io.sweepdb import choose_option_set, open_existing, option_sets

    target = output_file(args.csv, "csv", inputs=(args.db,))
    curve_target = (output_file(args.curves, "curves", inputs=(("the database", args.db), ("--csv's", args.csv)))
                    if args.curves is not None else None)
    connection = open_existing(args.db)
    sets = [choose_option_set(connection, args.db, args.options)] if args.options else \
        [s for s in option_sets(connection) if s.points]
    if not sets:
        raise InputError("db", args.db, "a database with at least one finished point (this one has none)")
    table = export_table(connection, sets)
    write_text(target, csv_text(table, cell_text))
    written = [target, *write_dictionary(target, table, title=f"the points of {Path(args.db).name}, one row each")]
    summary = {"db": args.db, "points": len(table["key"]), "option_sets": [s.id for s in sets]}
    if curve_target is not None:
        curves = export_curves(connection, sets)
        write_text(curve_target, csv_text(curves, cell_text))
        written += [curve_target, *write_dictionary(curve_target, curves,
                                                   title=f"the force curves of {Path(args.db).name}, one row per sample")]
        summary["curve_samples"] = len(curves["key"])
    if len(sets) > 1:
        a.note(args, f"{len(sets)} option sets exported; the options_id column tells them apart")
    if not args.json:
        out.write(f"{args.db}: {summary['points']} points" + (f", {summary['curve_samples']} curve samples"
                                                             if curve_target else "") + "\n")
    a.report_written(args, written, out, **summary)
    return 0


# ----------------------------------------------------------------------------- compare

def asymmetry_figure(results):
    """The asymmetry map of the runs that are not mirror-symmetric (each side's outcome from its slip events):
    over the two tips' μ_i, or over (offset, Δμ_i) when the offset varies."""
    from .. import plots
    from ..plots.asymmetry import FRICTION_AXES, OFFSET_AXES

    by_offset = len({r.params.scenario.offset for r in results}) > 1
    points = []
    for result in results:
        # a database keeps no shapes: its runs' rotation is in the export (outcome_rotation_deg), not here
        friction, outcome = result.params.friction, result.sides
        left, right = friction.side("i", "left"), friction.side("i", "right")
        x, y = (result.params.scenario.offset, right - left) if by_offset else (left, right)
        points.append((x, y, outcome["tip_left"], outcome["tip_right"], outcome["rolling"]))
    op = results[0].params.opening
    return plots.asymmetry_figure(points, title=rf"$\Phi/\pi={op.phi_over_pi:g}$, $\Psi/\pi={op.psi_over_pi:g}$",
                                  axes=OFFSET_AXES if by_offset else FRICTION_AXES)


def comparison_figure(comparison, title: str = ""):
    from .. import plots
    from ..analysis.compare import phase_panels

    return plots.sim_phase_figure(phase_panels(comparison.points), title=title)


#: The comparison's references, as the text output names them.
REFERENCES = (("linear", "paper's rule (linear theory)"),
              ("linear_extended", "linear theory with corner slip out of the hole"),
              ("elastica", "nonlinear elastica, first slip up to eps_max"),
              ("quasistatic", "quasi-static path with sliding contacts, first event"),
              ("observable", "paper's rule, the simulation seen by its tips as the experiments were"))


def cmd_compare(args: argparse.Namespace, out: TextIO) -> int:
    from ..analysis.compare import format_confusion_rows
    from ..api import compare, load_sweep
    from ..io.files import save_figure, writable_folder, write_json

    if args.list < 0:
        raise InputError("list", args.list, "list >= 0")
    stored = load_sweep(args.db, options=args.options)
    comparison = compare(stored, near=args.near)
    record = {"db": args.db, "options_id": stored.option_set, "options": stored.options, **comparison.to_dict()}
    written = []
    if args.out is not None:   # without --out, compare only prints
        folder = writable_folder(args.out, "out")
        written = [write_json(folder / "comparison.json", record),
                   save_figure(folder / f"phase_sim_vs_theory.{args.format}",
                               comparison_figure(comparison, "simulated modes over the linear theory"))]
        if any(not r.params.scenario.symmetric for r in stored.results):   # a map of the asymmetric outcomes
            written.append(save_figure(folder / f"asymmetry.{args.format}", asymmetry_figure(stored.results)))
    if args.json:
        a.print_json(record, out)
        return 0
    out.write(f"{args.db}: {len(comparison.points)} points (option set {stored.option_set}), "
              f"{record['near_boundary_points']} within {args.near:g} of a linear boundary\n")
    for name, heading in REFERENCES:
        agreement = comparison.agreement[name]
        out.write(f"\nsimulation vs {heading}: agree {agreement['all'].text()}; "
                  f"away from boundaries {agreement['away_from_boundaries'].text()}\n")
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
        out.write(f"  ... {len(wrong) - args.list} more" + (f" in {written[0]}" if written else "; --json lists all")
                  + "\n")
    a.print_written(written, out)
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
    a.add_output(export, json_help="print what was written as one JSON object")
    export.set_defaults(handler=cmd_export)

    compare = commands.add_parser(
        "compare", help="simulated modes against the linear theory and the elastica",
        description=("Confusion matrices and agreement of the simulated modes with the paper's rule, the linear "
                     "theory with corner slip out of the hole, and the elastica; the disagreements with their "
                     "evidence; a Fig. 3a-style phase diagram."))
    compare.add_argument("db", metavar="DB")
    compare.add_argument("--options", metavar="ID", help="the option set to compare (needed if the database has several)")
    compare.add_argument("--near", type=a.number, default=0.02, metavar="D",
                         help="points closer than D (in Ψ/π, Φ/π) to a linear boundary are 'near' (default 0.02)")
    compare.add_argument("--out", "-o", metavar="DIR", help="write comparison.json and the phase figure here "
                                                            "(without it, compare only prints)")
    compare.add_argument("--format", choices=("png", "svg", "pdf"), default="png")
    compare.add_argument("--list", type=a.integer, default=20, metavar="N", help="disagreements to print (default 20)")
    a.add_output(compare, json_help="print the comparison, with every point, as one JSON object")
    compare.set_defaults(handler=cmd_compare)
