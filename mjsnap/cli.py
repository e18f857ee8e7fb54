"""The ``mjsnap`` command line.  This is the edge: parsing, printing and file writes live here."""

from __future__ import annotations

import argparse
import json
import math
import sys
import warnings
from pathlib import Path
from typing import Sequence, TextIO

from . import __version__
from .angles import parse_angle_over_pi
from .errors import InputError, Interrupted
from .output import writable_folder


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line error and exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message}\n")


# ----------------------------------------------------------------------------- arguments

def number(text: str) -> float:
    """An argparse type: any float, NaN and inf included (range checks come later and name them)."""
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not allowed: a number, e.g. 0.2") from None


def integer(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not allowed: a whole number, e.g. 60") from None


def _add_opening(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--phi", required=True, metavar="ANGLE",
                        help="shell half opening angle Φ/π (e.g. 0.75), or with a unit: 135deg, 2.356rad")
    parser.add_argument("--psi", required=True, metavar="ANGLE",
                        help="hole half opening angle Ψ/π (e.g. 0.15), or with a unit: 27deg")


def _add_friction(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--mu-i", type=number, default=0.2, metavar="MU",
                        help="static friction coefficient at the indenter (default 0.2)")
    parser.add_argument("--mu-e", type=number, default=0.2, metavar="MU",
                        help="static friction coefficient at the hole corners (default 0.2)")


def _opening(args: argparse.Namespace):
    from .theory.geometry import Opening

    return Opening.from_over_pi(parse_angle_over_pi(args.phi, "phi"), parse_angle_over_pi(args.psi, "psi"))


def _friction(args: argparse.Namespace) -> tuple[float, float]:
    from .theory.geometry import validate_friction

    validate_friction("mu_i", args.mu_i)
    validate_friction("mu_e", args.mu_e)
    return args.mu_i, args.mu_e


def print_json(record: dict, out: TextIO) -> None:
    """One JSON object on one line: what every --json prints."""
    json.dump(record, out)
    out.write("\n")


def _angles_json(opening) -> dict:
    return {"phi": opening.phi_over_pi, "psi": opening.psi_over_pi, "phi_rad": opening.phi, "psi_rad": opening.psi}


def _finite_or_none(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


# ----------------------------------------------------------------------------- theory

def _cmd_theory(args: argparse.Namespace, out: TextIO) -> int:
    from .theory.linear import predict

    opening = _opening(args)
    mu_i, mu_e = _friction(args)
    p = predict(opening.psi, opening.phi, mu_i, mu_e)
    r = p.response
    result = {
        **_angles_json(opening), "mu_i": mu_i, "mu_e": mu_e,
        "kbar_x": float(r.kbar_x), "k_x": float(r.k_x), "k_y": float(r.k_y),
        "eta_i": float(r.eta_i), "eta_e": float(r.eta_e), "force_slope": float(r.force_slope),
        "mode": p.mode.value, "slip": p.slip.value if p.slip else None,
        "violated": [s.value for s in p.violated],
    }
    if args.json:
        print_json(result, out)
        return 0
    rows = [
        ("Φ/π, Ψ/π", f"{result['phi']:.4f}, {result['psi']:.4f}"),
        ("Φ, Ψ [rad]", f"{result['phi_rad']:.4f}, {result['psi_rad']:.4f}"),
        ("μ_i, μ_e", f"{mu_i:g}, {mu_e:g}"),
        ("k̄ₓ  (f₀ₓ/ε)", f"{result['kbar_x']:.6g}"),
        ("kₓ  (f_Lx/ε)", f"{result['k_x']:.6g}"),
        ("k_y  (f_Ly/ε)", f"{result['k_y']:.6g}"),
        ("dF/dε (F_y R²/B)", f"{result['force_slope']:.6g}"),
        ("η_i = kₓ/k_y", f"{result['eta_i']:+.4f}   (slips at ±{mu_i:g})"),
        ("η_e at corner", f"{result['eta_e']:+.4f}   (slips at ±{mu_e:g})"),
        ("mode (paper's rule)", result["mode"]),
        ("slip", result["slip"] or "none"),
    ]
    if p.violated and any(s.value == "edge-outward" for s in p.violated):
        rows.append(("note", "the corner would need more than μ_e against sliding OUT of the hole: "
                             "the paper's pinned-corner assumption fails here"))
    width = max(len(k) for k, _ in rows)
    out.write("linear-response theory\n")
    for key, value in rows:
        out.write(f"  {key:<{width}}  {value}\n")
    return 0


# ----------------------------------------------------------------------------- elastica

def _cmd_elastica(args: argparse.Namespace, out: TextIO) -> int:
    from .theory.elastica import follow_path
    from .theory.geometry import validate_eps_max
    from .theory.linear import linear_response
    from .theory.onset import find_slip_onset

    opening = _opening(args)
    mu_i, mu_e = _friction(args)
    validate_eps_max(args.eps_max, opening)
    if args.points < 2:
        raise InputError("points", args.points, "points >= 2")
    path = follow_path(opening, args.eps_max, points=args.points)
    onset = find_slip_onset(path, mu_i, mu_e)
    lin = linear_response(opening.psi, opening.phi)
    result = {
        **_angles_json(opening), "mu_i": mu_i, "mu_e": mu_e, "eps_max": args.eps_max,
        "eps": path.eps.tolist(), "force": path.force.tolist(),
        "eta_i": path.eta_i.tolist(), "eta_e": path.eta_e.tolist(),
        "f0x": [s.f0x for s in path.states], "f_lx": [s.f_lx for s in path.states],
        "f_ly": [s.f_ly for s in path.states], "residual": [s.residual for s in path.states],
        "slip_onset": None if onset is None else {
            "eps": onset.eps, "where": onset.where, "direction": onset.direction, "slip": onset.slip.value},
        "status": path.status.value, "message": path.message, "last_residual": _finite_or_none(path.last_residual),
        "linear": {"force_slope": float(lin.force_slope), "eta_i": float(lin.eta_i), "eta_e": float(lin.eta_e)},
    }
    if args.json:
        print_json(result, out)
        return 0
    out.write(f"nonlinear elastica, Φ/π = {opening.phi_over_pi:.4f}, Ψ/π = {opening.psi_over_pi:.4f}: "
              f"{path.status.value} ({path.message})\n")
    out.write(f"  {'eps':>7} {'F_y R²/B':>10} {'eta_i':>8} {'eta_e':>8}\n")
    step = max(1, len(path.states) // 10)
    for s in path.states[::step] + ((path.states[-1],) if (len(path.states) - 1) % step else ()):
        out.write(f"  {s.eps:7.4f} {s.force:10.4f} {s.eta_i:+8.4f} {s.eta_e:+8.4f}\n")
    if onset is None:
        out.write(f"  no slip up to eps = {path.eps[-1]:.4g} with μ_i = {mu_i:g}, μ_e = {mu_e:g}\n")
    else:
        out.write(f"  first slip at eps = {onset.eps:.4f}: {onset.where} slips {onset.direction}\n")
    return 0


# ----------------------------------------------------------------------------- canonical points

#: The three canonical points of the paper's Fig. 2 and of the simulator issue, as (Ψ̃, Φ̃).
CANONICAL_POINTS = ((0.15, 0.60), (0.15, 0.75), (0.35, 0.90))


def _cmd_canonical(args: argparse.Namespace, out: TextIO) -> int:
    from .theory.elastica import follow_path
    from .theory.geometry import Opening
    from .theory.linear import predict
    from .theory.onset import find_slip_onset

    mu_i, mu_e = _friction(args)
    out.write(f"canonical points, mu_i = {mu_i:g}, mu_e = {mu_e:g}\n")
    out.write(f"  {'psi':>5} {'phi':>5} | {'dF/deps':>8} {'eta_i':>7} {'eta_e':>7} {'linear mode':>11} {'slip':>12} | "
              f"{'elastica first slip (to eps 0.3)':<34}\n")
    for psi_t, phi_t in CANONICAL_POINTS:
        opening = Opening.from_over_pi(phi_t, psi_t)
        p = predict(opening.psi, opening.phi, mu_i, mu_e)
        onset = find_slip_onset(follow_path(opening, 0.3), mu_i, mu_e)
        nonlinear = "none" if onset is None else f"{onset.where} {onset.direction} at eps = {onset.eps:.4f}"
        out.write(f"  {psi_t:5.2f} {phi_t:5.2f} | {float(p.response.force_slope):8.3f} {float(p.response.eta_i):+7.3f} "
                  f"{float(p.response.eta_e):+7.3f} {p.mode.value:>11} {(p.slip.value if p.slip else '-'):>12} | "
                  f"{nonlinear:<34}\n")
    return 0


# ----------------------------------------------------------------------------- simulation

def _add_run_options(parser: argparse.ArgumentParser) -> None:
    """Geometry (over π, or in SI), material, friction and numerics of one run."""
    geometry = parser.add_argument_group("geometry (give --phi and --psi, or --length-mm and --mouth-mm)")
    geometry.add_argument("--phi", metavar="ANGLE", help="shell half opening angle Φ/π (e.g. 0.75), or 135deg, 2.356rad")
    geometry.add_argument("--psi", metavar="ANGLE", help="hole half opening angle Ψ/π (e.g. 0.15), or 27deg")
    geometry.add_argument("--length-mm", type=number, metavar="MM", help="half arclength L of the strip [mm] (Φ = L/R)")
    geometry.add_argument("--mouth-mm", type=number, metavar="MM", help="half width W of the hole's mouth [mm] (Ψ = asin(W/R))")
    _add_material(parser)
    friction = parser.add_argument_group("friction")
    _add_friction(friction)
    _add_kinetic(friction)
    _add_numerics(parser)


def _add_material(parser: argparse.ArgumentParser) -> None:
    material = parser.add_argument_group("material (defaults: the paper's PETG strip)")
    material.add_argument("--radius-mm", type=number, default=19.0, metavar="MM", help="natural radius R [mm] (default 19)")
    material.add_argument("--thickness-mm", type=number, default=0.5, metavar="MM", help="thickness t [mm] (default 0.5)")
    material.add_argument("--width-mm", type=number, default=9.0, metavar="MM", help="width b [mm] (default 9)")
    material.add_argument("--youngs-gpa", type=number, default=2.2, metavar="GPA", help="Young's modulus E [GPa] (default 2.2)")


def _add_kinetic(group) -> None:
    group.add_argument("--kinetic-ratio", type=number, default=0.8, metavar="R",
                       help="kinetic/static friction while sliding (default 0.8, as in the paper)")
    group.add_argument("--no-kinetic", action="store_true", help="keep the static coefficient while sliding")


def _add_numerics(parser: argparse.ArgumentParser) -> None:
    numerics = parser.add_argument_group("numerics (defaults are converged: benchmarks/convergence.py)")
    defaults = _numerics_defaults()
    numerics.add_argument("--segments", type=integer, default=defaults.segments, metavar="N",
                          help=f"capsules in the chain, even (default {defaults.segments})")
    numerics.add_argument("--eps-max", type=number, default=defaults.eps_max, metavar="EPS",
                          help=f"stop at this indentation Δy/R (default {defaults.eps_max:g})")
    numerics.add_argument("--timestep", type=number, default=defaults.timestep, metavar="DT",
                          help=f"time step (default {defaults.timestep:g}; time unit sqrt(ρA R⁴/B))")
    numerics.add_argument("--speed", type=number, default=defaults.speed, metavar="V",
                          help=f"indenter speed in R per time unit (default {defaults.speed:g})")


def _numerics_defaults():
    from .params import Numerics

    return Numerics()


def _material(args: argparse.Namespace):
    from .params import Material

    return Material(youngs_modulus=args.youngs_gpa * 1e9, thickness=args.thickness_mm * 1e-3,
                    width=args.width_mm * 1e-3, radius=args.radius_mm * 1e-3)


def _kinetic_ratio(args: argparse.Namespace) -> float | None:
    if args.kinetic_ratio is not None and not 0.0 < args.kinetic_ratio <= 1.0:
        raise InputError("kinetic_ratio", args.kinetic_ratio, "0 < kinetic_ratio <= 1")
    return None if args.no_kinetic else args.kinetic_ratio


def _numerics(args: argparse.Namespace):
    from .params import Numerics

    return Numerics(segments=args.segments, timestep=args.timestep, speed=args.speed, eps_max=args.eps_max)


def _run_params(args: argparse.Namespace):
    from .params import Friction, RunParams

    material = _material(args)
    kinetic = _kinetic_ratio(args)
    mu_i, mu_e = _friction(args)
    friction = Friction(mu_i, mu_e, kinetic)
    numerics = _numerics(args)
    angles, si = (args.phi, args.psi), (args.length_mm, args.mouth_mm)
    if all(a is not None for a in angles) and all(v is None for v in si):
        return RunParams(_opening(args), material, friction, numerics)
    if all(v is not None for v in si) and all(a is None for a in angles):
        for name, value in (("length_mm", args.length_mm), ("mouth_mm", args.mouth_mm)):
            if not (math.isfinite(value) and value > 0):
                raise InputError(name, value, f"{name} > 0")
        return RunParams.from_si(length=args.length_mm * 1e-3, mouth_half_width=args.mouth_mm * 1e-3,
                                 material=material, friction=friction, numerics=numerics)
    raise InputError("geometry", f"phi={args.phi} psi={args.psi} length_mm={args.length_mm} mouth_mm={args.mouth_mm}",
                     "either --phi and --psi, or --length-mm and --mouth-mm")


def _cmd_model(args: argparse.Namespace, out: TextIO) -> int:
    from .mjcf import build_mjcf
    from .output import write_text

    params = _run_params(args)
    target = Path(args.output)
    if target.parent != Path(""):
        writable_folder(target.parent, "output")
    write_text(target, build_mjcf(params))
    out.write(f"wrote {target}\n")
    return 0


def _progress_bar(total: float, label: str, quiet: bool):
    from tqdm import tqdm

    bar = tqdm(total=round(total, 6), desc=label, unit="ε", file=sys.stderr, disable=quiet,
               bar_format="{l_bar}{bar}| ε {n:.3f}/{total:.3f} [{elapsed}<{remaining}]")

    def update(eps: float) -> None:
        bar.update(max(0.0, round(eps, 6) - bar.n))

    return bar, update


def _cmd_run(args: argparse.Namespace, out: TextIO) -> int:
    from .runfiles import run_and_write

    params = _run_params(args)
    if not (math.isfinite(args.frame_interval) and args.frame_interval > 0):
        raise InputError("frame_interval", args.frame_interval, "frame_interval > 0")
    folder = writable_folder(args.out)
    bar, update = _progress_bar(params.numerics.eps_max, "mjsnap run", args.quiet)
    with bar:
        record, written = run_and_write(params, folder, progress=update, mcap=not args.no_mcap,
                                        frame_interval=args.frame_interval)
    if args.json:
        print_json(record, out)
        return 0
    events = record["slip_events"]
    first = record["first_slip"]
    out.write(f"mode: {record['mode'] or 'none'}   status: {record['status']} ({record['message']})\n")
    out.write(f"  {record['reason']}\n")
    out.write(f"  slip events: {len(events)}; peak force {record['peak_force']:.4g} B/R² = {record['peak_force_N']:.4g} N\n")
    theory = record["theory"]
    out.write(f"  theory: linear {theory['linear_mode']} (slip {theory['linear_slip'] or 'none'}); "
              f"elastica first slip {theory['elastica_slip'] or 'none'}"
              + (f" at ε = {theory['elastica_eps_first_slip']:.4g}" if theory["elastica_eps_first_slip"] is not None else "")
              + "\n")
    if first is None and record["mode"] == "pinning":
        out.write("  nothing slipped up to ε_max\n")
    for path in written:
        out.write(f"wrote {path}\n")
    return 0


def _cmd_inspect(args: argparse.Namespace, out: TextIO) -> int:
    from .mcapread import read_run
    from .output import csv_text, write_text
    from .results import format_value

    run = read_run(args.file)
    if args.csv:
        target = Path(args.csv)
        writable_folder(target.parent if target.parent != Path("") else Path("."), "csv")
        write_text(target, csv_text({k: run.curve[k] for k in ("eps", "displacement_mm", "force", "force_N")},
                                    format_value))
    record = {"topics": run.topics, "message_count": run.message_count, "duration_s": run.duration_s,
              "mode": run.mode, "status": run.status, "slip_events": run.events, "params": run.params,
              "versions": run.versions}
    if args.json:
        print_json(record, out)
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
    if args.csv:
        out.write(f"wrote {args.csv}\n")
    return 0


# ----------------------------------------------------------------------------- figures

def _grid_over_pi(low: float, high: float, count: int):
    import numpy as np

    return np.linspace(low, high, count)


def _save(fig, directory: Path, stem: str, fmt: str, written: list[Path]) -> None:
    from .output import save_figure

    written.append(save_figure(directory / f"{stem}.{fmt}", fig))


def _cmd_figures(args: argparse.Namespace, out: TextIO) -> int:
    from tqdm import tqdm

    from . import plots
    from .theory.geometry import PAPER_PHI_RANGE, PAPER_PSI_RANGE
    from .theory.phase import elastica_phase_map, linear_phase_map

    if args.resolution < 4:
        raise InputError("resolution", args.resolution, "resolution >= 4")
    if not 0.0 < args.eps_max <= 0.5:
        raise InputError("eps_max", args.eps_max, "0 < eps_max <= 0.5")
    directory = writable_folder(args.out)
    fine_psi, fine_phi = _grid_over_pi(*PAPER_PSI_RANGE, 251), _grid_over_pi(*PAPER_PHI_RANGE, 251)
    written: list[Path] = []
    base = linear_phase_map(fine_psi, fine_phi, 0.2, 0.2)
    _save(plots.linear_phase_figure(base), directory, "fig3a_linear_phase", args.format, written)
    _save(plots.ratio_surfaces_figure(linear_phase_map(_grid_over_pi(*PAPER_PSI_RANGE, 60),
                                                       _grid_over_pi(*PAPER_PHI_RANGE, 60), 0.2, 0.2)),
          directory, "fig4ab_ratio_surfaces", args.format, written)
    panels = [linear_phase_map(fine_psi, fine_phi, mu_i, 0.3) for mu_i in (0.1, 0.3, 0.5)]
    _save(plots.friction_panels_figure(panels), directory, "fig4cde_friction", args.format, written)
    if not args.no_elastica:
        n = args.resolution
        nonlinear = elastica_phase_map(
            _grid_over_pi(*PAPER_PSI_RANGE, n), _grid_over_pi(*PAPER_PHI_RANGE, n), 0.2, 0.2, args.eps_max,
            progress=lambda cells: tqdm(cells, desc="elastica phase map", unit="pt", file=sys.stderr,
                                        disable=args.quiet))
        _save(plots.elastica_phase_figure(nonlinear, base), directory, "phase_elastica_vs_linear", args.format, written)
    for path in written:
        out.write(f"wrote {path}\n")
    return 0


# ----------------------------------------------------------------------------- parser and main

def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="mjsnap", description=(
        "Mechanics of a curved elastic shell pressed into a rigid hole: linear theory, "
        "nonlinear elastica, and MuJoCo simulation. Angles are given over π, as in the paper."))
    parser.add_argument("--version", action="version", version=f"mjsnap {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)

    theory = commands.add_parser("theory", help="linear-response stiffnesses, slip ratios and mode at one point",
                                 description="Linear-response theory at one (Φ, Ψ): stiffnesses, slip ratios, mode.")
    _add_opening(theory)
    _add_friction(theory)
    theory.add_argument("--json", action="store_true", help="print one JSON object")
    theory.set_defaults(handler=_cmd_theory)

    elastica = commands.add_parser("elastica", help="nonlinear elastica path from eps = 0 and its slip onset",
                                   description="Follow the pinned nonlinear elastica from eps = 0 to eps_max.")
    _add_opening(elastica)
    _add_friction(elastica)
    elastica.add_argument("--eps-max", type=number, default=0.3, help="largest indentation Δy/R (default 0.3)")
    elastica.add_argument("--points", type=integer, default=31, help="equally spaced eps values (default 31)")
    elastica.add_argument("--json", action="store_true", help="print one JSON object")
    elastica.set_defaults(handler=_cmd_elastica)

    canonical = commands.add_parser("canonical", help="table of the theory at the three canonical points",
                                    description="Linear theory and elastica slip onset at the paper's three canonical points.")
    _add_friction(canonical)
    canonical.set_defaults(handler=_cmd_canonical)

    figures = commands.add_parser("figures", help="theory figures: Fig. 3a background, Fig. 4a-e, elastica phase map",
                                  description="Write the theory figures into a folder.")
    figures.add_argument("--out", "-o", required=True, help="output folder")
    figures.add_argument("--format", choices=("png", "svg", "pdf"), default="png", help="file format (default png)")
    figures.add_argument("--resolution", type=integer, default=36,
                         help="grid points per axis for the elastica phase map (default 36)")
    figures.add_argument("--eps-max", type=number, default=0.3, help="elastica phase map up to this eps (default 0.3)")
    figures.add_argument("--no-elastica", action="store_true", help="skip the (slower) elastica phase map")
    figures.add_argument("--quiet", action="store_true", help="no progress bar")
    figures.set_defaults(handler=_cmd_figures)

    model = commands.add_parser("model", help="write the MJCF model of one run",
                                description="Write the MuJoCo MJCF of one run (units R = B = 1).")
    _add_run_options(model)
    model.add_argument("--output", "-o", required=True, metavar="FILE.xml", help="where to write the MJCF")
    model.set_defaults(handler=_cmd_model)

    run = commands.add_parser("run", help="simulate one indentation in MuJoCo and classify its mode",
                              description=("Lower the indenter to eps_max, record forces and slip at the four contacts, "
                                           "classify the mode and compare with the theory. Writes summary.json, "
                                           "curve.csv, force.png, shapes.png and run.mcap into --out."))
    _add_run_options(run)
    run.add_argument("--out", "-o", required=True, metavar="DIR", help="output folder")
    run.add_argument("--no-mcap", action="store_true", help="do not write run.mcap")
    run.add_argument("--frame-interval", type=number, default=0.1, metavar="T",
                     help="simulated time between 3D frames in run.mcap (default 0.1)")
    run.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    run.add_argument("--quiet", action="store_true", help="no progress bar")
    run.set_defaults(handler=_cmd_run)

    inspect = commands.add_parser("inspect", help="summarise a run's MCAP file (read with the mcap package)",
                                  description="Check a run.mcap (CRCs, statistics) and print its topics, parameters and mode.")
    inspect.add_argument("file", metavar="RUN.mcap")
    inspect.add_argument("--json", action="store_true", help="print one JSON object")
    inspect.add_argument("--csv", metavar="FILE", help="export the force curve (eps, mm, F) from the MCAP alone")
    inspect.set_defaults(handler=_cmd_inspect)

    from .sweepcli import add_commands

    add_commands(commands)
    return parser


def _one_line_warning(message, category, filename, lineno, file=None, line=None) -> None:
    print(f"mjsnap: warning: {message}", file=sys.stderr)


def main(argv: Sequence[str] | None = None, out: TextIO | None = None) -> int:
    out = out or sys.stdout
    parser = build_parser()
    args = parser.parse_args(argv)
    with warnings.catch_warnings():
        warnings.showwarning = _one_line_warning
        warnings.simplefilter("always")
        try:
            return args.handler(args, out)
        except InputError as error:
            print(f"mjsnap {args.command}: error: {error}", file=sys.stderr)
            return 2
        except KeyboardInterrupt:
            print("mjsnap: interrupted", file=sys.stderr)
            return 130
        except Interrupted as stopped:
            print(f"mjsnap {args.command}: {stopped}", file=sys.stderr)
            return 130


if __name__ == "__main__":
    sys.exit(main())
