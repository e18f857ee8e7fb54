"""The ``snapfit`` command: insertion to snap-in and extraction over the hole's Ψ and μ_e (issue 16, part 3)."""

from __future__ import annotations

import argparse
import dataclasses
import functools
import os
import sys
from typing import TextIO

from ..errors import InputError, Interrupted
from . import args as a


def cmd_snapfit(args: argparse.Namespace, out: TextIO) -> int:
    from ..batch.grid import MAX_POINTS, parse_axis
    from ..io.files import writable_folder
    from ..io.runfolder import lock_folder
    from ..params import RunParams
    from ..scenario import Opening
    from ..scenario.angles import parse_angle_over_pi
    from ..studies.snapfit import SnapFitPlan

    if args.jobs < 1:
        raise InputError("jobs", args.jobs, "jobs >= 1")
    psi, mu_e = parse_axis(args.psi, "psi"), parse_axis(args.mu_e, "mu_e")
    if len(psi) * len(mu_e) > MAX_POINTS:   # counted before anything is built, as a sweep's grid
        raise InputError("psi", args.psi, f"at most {MAX_POINTS} points with --mu-e's {len(mu_e)} values "
                                          f"(this grid has {len(psi) * len(mu_e)})")
    template = RunParams.of(Opening.from_over_pi(parse_angle_over_pi(args.phi, "phi"), psi[0]), material=a.material(args),
                            friction=a.friction(args, mu_e=mu_e[0], sides=False), until="extract",
                            cavity_radius=args.cavity_radius, corner_radius=args.corner_radius,
                            numerics=a.numerics(args))
    if args.speed is not None:
        template = template.with_changes(loading=dataclasses.replace(template.loading, speed=args.speed))
    points = SnapFitPlan(template, psi, mu_e).points()   # every point validated before any runs
    folder = writable_folder(args.out, "out")
    lock = lock_folder(folder)   # one snapfit per folder: a second one into it is refused
    try:
        rows = _points(args, folder, points)
        return _write(args, folder, points, rows, out)
    finally:
        os.close(lock)


def _points(args: argparse.Namespace, folder, points) -> list[dict]:
    """Every point's row: those a stopped run of the same command saved (``io.pointstore``), then the rest, each
    saved the moment it finishes."""
    from ..batch.executors import make_executor
    from ..batch.grid import point_key
    from ..io.pointstore import PointStore
    from ..io.versions import versions
    from ..studies.snapfit import snapfit_keyed

    store, version = PointStore(folder), versions()
    keyed = {point_key(p, version): p for p in points}
    rows = {key: row for key, p in keyed.items() if (row := store.finished(key, p.to_dict())) is not None}
    todo = [(key, p) for key, p in keyed.items() if key not in rows]
    if todo and not args.quiet:
        from ..batch.sweep import estimated_run_seconds
        from .sweep_commands import duration_text

        done = f"{len(rows)} of {len(points)} already finished in {store.folder}; " if rows else ""
        workers = max(1, min(args.jobs, len(todo)))
        print(f"mjsnap snapfit: {done}{len(todo)} point{'s' if len(todo) != 1 else ''} to run, roughly "
              f"{duration_text(estimated_run_seconds([p for _, p in todo], args.jobs))} on {workers} worker"
              f"{'s' if workers > 1 else ''} (from a 2-core VM's timings)", file=sys.stderr)
    bar, update = a.progress_bar(len(points), "mjsnap snapfit", a.show_progress(args), unit="point")
    update(len(rows))
    executor = make_executor("local", jobs=max(1, min(args.jobs, len(todo))))

    def keep(key: str, row: dict) -> None:
        rows[key] = store.save(key, keyed[key].to_dict(), row)   # as a resumed run reads it (NaN as None)
        update(1)

    try:
        try:
            for key, row in executor.results(functools.partial(snapfit_keyed, figures=folder, suffix=args.format), todo):
                keep(key, row)
        except KeyboardInterrupt:   # the points running finish and are kept; the others are not started
            for key, row in executor.drain():
                keep(key, row)
            raise Interrupted(f"interrupted: {len(rows)} of {len(points)} points are saved in {store.folder}; "
                              f"run the same command again to resume") from None
    finally:
        executor.close()
        bar.close()
    return sorted(rows.values(), key=lambda r: (r["psi"], r["mu_e"]))


def _write(args: argparse.Namespace, folder, points, rows: list[dict], out: TextIO) -> int:
    from ..io.columns import write_dictionary
    from ..io.files import cell_text, csv_text, save_figure, write_json, write_text
    from ..plots import extraction_ratio_figure
    from ..studies.snapfit import COLUMNS, figure_name, ratio_points, report_text

    table = {name: [r[name] for r in rows] for name in COLUMNS}
    written = [write_json(folder / "snapfit.json", {"points": rows}),   # first: the plain record of what was computed
               write_text(folder / "snapfit.csv", csv_text(table, cell_text)),
               *write_dictionary(folder / "snapfit.csv", COLUMNS, title="insertion and extraction, point by point"),
               save_figure(folder / f"extraction_ratio.{args.format}", extraction_ratio_figure(ratio_points(rows)))]
    by_point = {(p.opening.psi_over_pi, p.friction.mu_e): figure_name(p, args.format) for p in points}
    figures = [by_point[(r["psi"], r["mu_e"])] for r in rows]
    written += [folder / name for name in figures if (folder / name).exists()]
    written.append(write_text(folder / "report.md", report_text(rows, figures, f"extraction_ratio.{args.format}")))
    if args.json:
        a.print_json({"written": [str(p) for p in written], "points": rows}, out)
        return 0
    for r in rows:
        ratio = "" if r["extraction_ratio"] is None else f", extraction/insertion {r['extraction_ratio']:.3g}"
        out.write(f"psi = {r['psi']:g}, mu_e = {r['mu_e']:g}: {r['status']}{ratio}\n")
    a.print_written(written, out)
    return 0


def add_commands(commands) -> None:
    parser = commands.add_parser(
        "snapfit", help="insertion to snap-in and extraction over the hole's Ψ and μ_e",
        description=("Push the shell until it snaps into the hole's cavity, let it come to rest, pull it out by a "
                     "hook at its middle, at every (Ψ, μ_e); write snapfit.csv, extraction_ratio.png (the "
                     "extraction's peak force over the insertion's, simulated and from the quasi-static paths), "
                     "each point's curves beside its paths, and report.md. About 25 s a point on one core. Each "
                     "point is saved under OUT/points as it finishes: the same command, stopped, resumes there."))
    parser.add_argument("--phi", required=True, metavar="ANGLE", help="shell half opening angle Φ/π, e.g. 0.6")
    parser.add_argument("--psi", default="0.3,0.35", metavar="SPEC", help="hole angles Ψ/π (default 0.3,0.35)")
    parser.add_argument("--mu-i", type=a.number, default=0.2, metavar="MU", help="indenter friction (default 0.2)")
    parser.add_argument("--mu-e", default="0.1,0.2,0.4", metavar="SPEC", help="hole friction values (default 0.1,0.2,0.4)")
    a.add_kinetic(parser.add_argument_group("friction"))
    parser.add_argument("--cavity-radius", type=a.number, default=1.0, metavar="RH",
                        help="the cavity's radius over R (default 1)")
    parser.add_argument("--corner-radius", type=a.number, default=0.005, metavar="RC",
                        help="the corners' radius over R (default 0.005)")
    a.add_material(parser)
    from ..engines.mujoco.numerics import Numerics
    from ..scenario.loading import default_speed

    engine = Numerics()
    parser.add_argument("--segments", type=a.integer, default=engine.segments, metavar="N",
                        help=f"capsules in the chain (default {engine.segments})")
    parser.add_argument("--timestep", type=a.number, default=engine.timestep, metavar="DT",
                        help=f"time step (default {engine.timestep:g})")
    parser.add_argument("--speed", type=a.number, metavar="V",
                        help=f"the indenter's and the hook's speed, R per time unit (default {default_speed('snap'):g}; "
                             "where the insertion's path snaps, its peak overshoots in proportion: README)")
    a.add_surfaces(parser)
    parser.add_argument("--out", "-o", required=True, metavar="DIR", help="output folder")
    parser.add_argument("--format", choices=("png", "pdf", "svg"), default="png", help="figure format (default png)")
    parser.add_argument("--jobs", "-j", type=a.integer, default=os.cpu_count() or 1, metavar="N",
                        help=f"worker processes (default {os.cpu_count()})")
    a.add_output(parser, json_help="print the points and the files written as one JSON object", progress=True)
    parser.set_defaults(handler=cmd_snapfit)
