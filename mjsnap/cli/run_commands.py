"""The simulation commands: ``model``, ``run`` and ``inspect``."""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import TextIO

from ..errors import InputError
from . import args as a


def cmd_model(args: argparse.Namespace, out: TextIO) -> int:
    from ..engines.mujoco.build import build_mjcf
    from ..io.files import output_file, write_text

    params = a.run_params(args)
    target = output_file(args.output, "output")
    xml = build_mjcf(params)
    write_text(target, xml)
    a.report_written(args, [target], out, segments=params.numerics.segments, bytes=len(xml.encode()))
    return 0


def cmd_run(args: argparse.Namespace, out: TextIO) -> int:
    from ..io.files import writable_folder
    from ..io.runfolder import RunFolder, StagedFolder
    from ..pipeline import run

    params = a.run_params(args)
    if not (math.isfinite(args.frame_interval) and args.frame_interval > 0):
        raise InputError("frame_interval", args.frame_interval, "frame_interval > 0")
    folder = writable_folder(args.out)
    with StagedFolder(folder) as staged:
        sinks = [RunFolder(staged.path, movie=args.movie)]
        if not args.no_mcap:
            from ..io.mcap_writer import McapSink

            sinks.append(McapSink(staged.path / "run.mcap", frame_interval=args.frame_interval))
        bar, update = a.progress_bar(params.loading.eps_max, "mjsnap run", a.show_progress(args))
        with bar:
            result = run(params, sinks=sinks, progress=update, theory_beside=True)
        written = staged.commit([path for sink in sinks for path in sink.written])
    record = result.to_dict()
    if args.json:
        a.print_json(record | {"written": [str(p) for p in written]}, out)   # as every command that writes
        return 0
    _print_run(record, out)
    a.print_written(written, out)
    return 0


def _print_run(record: dict, out: TextIO) -> None:
    events = record["slip_events"]
    out.write(f"mode: {record['mode'] or 'none'}   status: {record['status']} ({record['message']})\n")
    out.write(f"  {record['reason']}\n")
    peak = record["peak_force"]
    if peak is not None:
        out.write(f"  slip events: {len(events)}; peak force {peak:.4g} B/R² = {record['peak_force_N']:.4g} N\n")
    sides = record.get("sides")
    if sides is not None:   # a set-up that is not mirror-symmetric
        corners = (f"corners: left {sides['corner_left']}, right {sides['corner_right']}; chord"
                   if "corner_left" in sides else "crown")   # the arch has no corners: its chord is the crown's
        out.write(f"  tips: left {sides['tip_left']}, right {sides['tip_right']}; {corners} turned "
                  f"{sides['rotation_deg']:.3g}°" + (" (rolling)" if sides["rolling"] else "")
                  + ("; asymmetric" if sides["asymmetric"] else "") + "\n")
    inserted = record.get("insertion")
    if inserted is not None:   # a run until the snap
        out.write(f"  insertion: peak {inserted['peak_force']:.4g} B/R² at ε = {inserted['peak_eps']:.4g}, "
                  f"work {inserted['work']:.4g} B/R"
                  + (f", snapped in at ε = {inserted['snap_eps']:.4g}" if inserted["snap_eps"] is not None else "")
                  + "\n")
        pulled = inserted.get("extraction")
        if pulled is not None and pulled["peak_force"] is not None:
            from ..analysis.insertion import pull_out_end, pull_reference

            ratio = f" ({pulled['ratio']:.3g}× the insertion's)" if pulled["ratio"] is not None else ""
            out.write(f"  extraction: peak {pulled['smoothed_peak_force']:.4g} B/R² (smoothed; largest record "
                      f"{pulled['peak_force']:.4g}){ratio} at {pulled['smoothed_peak_travel']:.3g} R of "
                      f"the hook's travel; {pull_out_end(pulled)}"
                      + (" (from a rest on the corners)" if pull_reference(record)[0] == "corners" else "") + "\n")
        theory_out = record["theory"].get("extraction")
        if theory_out is not None:
            peak = ("" if theory_out["peak_force"] is None else
                    f"peak {theory_out['peak_force']:.4g} B/R² at {theory_out['peak_travel']:.3g} R; ")
            out.write(f"  pull-out's quasi-static path: {peak}{theory_out['status']} ({theory_out['message']})\n")
            corners = theory_out.get("from_corners") or {}
            rest = corners.get("corner_rest")
            if rest is not None:
                out.write(f"  at rest on the corners (squeezed between them) the shell needs a friction ratio of "
                          f"{rest['needed_ratio']:.3g} there: {'held' if rest['held'] else 'it slides in'}"
                          + (f"; pulled from there: peak {corners['peak_force']:.4g} B/R²" if corners["peak_force"] is not None
                             else "") + "\n")
            from ..theory.quasistatic.lock import lock_text

            line = lock_text(theory_out.get("lock") or {})
            if line is not None:
                out.write(f"  {line}\n")
    theory = record["theory"]
    out.write(f"  theory: linear {theory['linear_mode']} (slip {theory['linear_slip'] or 'none'}); "
              f"elastica first slip {theory['elastica_slip'] or 'none'}"
              + (f" at ε = {theory['elastica_eps_first_slip']:.4g}" if theory["elastica_eps_first_slip"] is not None else "")
              + "\n")
    sliding = theory.get("quasistatic")
    if sliding is not None:
        first = sliding["events"][0] if sliding["events"] else None
        out.write("  quasi-static path with sliding contacts: "
                  + (f"first {first['kind']} of the {first['contact']} {first['direction'] or ''} at ε = {first['eps']:.4g}"
                     if first else "nothing slips") + f"; F at ε_max {sliding['force'][-1]:.4g} B/R²\n")
    if record["first_slip"] is None and record["mode"] == "pinning":
        out.write("  nothing slipped up to ε_max\n")


def cmd_inspect(args: argparse.Namespace, out: TextIO) -> int:
    from ..io.columns import write_dictionary
    from ..io.files import csv_text, format_value, output_file, write_text
    from ..io.mcap_reader import read_run

    target = output_file(args.csv, "csv", inputs=(args.file,)) if args.csv is not None else None
    run = read_run(args.file)
    written = []
    if target is not None:
        columns = {k: run.curve[k] for k in ("eps", "displacement_mm", "force", "force_N")}
        written = [write_text(target, csv_text(columns, format_value)),
                   *write_dictionary(target, columns, title=f"the force curve logged in {Path(args.file).name}")]
    record = {"topics": run.topics, "message_count": run.message_count, "duration_s": run.duration_s,
              "mode": run.mode, "status": run.status, "slip_events": run.events, "params": run.params,
              "versions": run.versions, "written": [str(p) for p in written]}
    if args.json:
        a.print_json(record, out)
        return 0
    p = run.params
    out.write(f"{args.file}: {run.message_count} messages over {run.duration_s:.3f} s of simulated time\n")
    for topic, info in sorted(run.topics.items()):
        out.write(f"  {topic:<10} {info['messages']:>6}  {info['schema']} ({info['encoding']})\n")
    out.write(f"  phi = {p['phi']:.4g}, psi = {p['psi']:.4g}, mu_i = {p['friction']['mu_i']:g}, "
              f"mu_e = {p['friction']['mu_e']:g}, N = {p['numerics']['segments']}\n")
    out.write(f"  mode: {run.mode}   status: {run.status}   slip events: {len(run.events)}\n")
    out.write(f"  mjsnap {run.versions.get('mjsnap')}, MuJoCo {run.versions.get('mujoco')}, "
              f"Python {run.versions.get('python')}\n")
    a.print_written(written, out)
    return 0


def cmd_layout(args: argparse.Namespace, out: TextIO) -> int:
    from importlib.resources import files

    from ..io.files import output_file, write_text

    target = output_file(args.output, "output")
    write_text(target, (files("mjsnap.io") / "foxglove_layout.json").read_text(encoding="utf-8"))
    a.report_written(args, [target], out)
    return 0


def add_commands(commands) -> None:
    model = commands.add_parser("model", help="write the MJCF model of one run",
                                description="Write the MuJoCo MJCF of one run (units R = B = 1).")
    a.add_run_options(model)
    model.add_argument("--output", "-o", required=True, metavar="FILE.xml", help="where to write the MJCF")
    a.add_output(model, json_help="print the file written as one JSON object")
    model.set_defaults(handler=cmd_model)

    run = commands.add_parser("run", help="simulate one indentation in MuJoCo and classify its mode",
                              description=("Lower the indenter to eps_max, record forces and slip at the four contacts, "
                                           "classify the mode and compare with the theory. Writes summary.json, "
                                           "curve.csv, force.png, shapes.png and run.mcap into --out."))
    a.add_run_options(run)
    run.add_argument("--out", "-o", required=True, metavar="DIR", help="output folder")
    run.add_argument("--no-mcap", action="store_true", help="do not write run.mcap")
    run.add_argument("--movie", action="store_true",
                     help="also write run.gif: the shell over the hole and the force curve beside it, over ε")
    run.add_argument("--frame-interval", type=a.number, default=0.1, metavar="T",
                     help="simulated time between 3D frames in run.mcap (default 0.1)")
    a.add_output(run, json_help="print the summary as one JSON object", progress=True)
    run.set_defaults(handler=cmd_run)

    layout = commands.add_parser("layout", help="write the Foxglove layout for a run's MCAP",
                                 description="Write the Foxglove layout (3D scene, force curve, contact ratios, events) "
                                             "that ships with mjsnap; import it in Foxglove beside a run.mcap.")
    layout.add_argument("--output", "-o", required=True, metavar="FILE.json", help="where to write the layout")
    a.add_output(layout, json_help="print the file written as one JSON object")
    layout.set_defaults(handler=cmd_layout)

    inspect = commands.add_parser("inspect", help="summarise a run's MCAP file (read with the mcap package)",
                                  description="Check a run.mcap (CRCs, statistics) and print its topics, parameters and mode.")
    inspect.add_argument("file", metavar="RUN.mcap")
    a.add_output(inspect)
    inspect.add_argument("--csv", metavar="FILE", help="export the force curve (eps, mm, F) from the MCAP alone")
    inspect.set_defaults(handler=cmd_inspect)
