"""The theory commands: ``theory``, ``elastica``, ``canonical`` and ``figures``."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import TextIO

from ..errors import InputError
from . import args as a
from .strip import add_strip, strip_of, strip_record, strip_title


def cmd_arch_theory(args: argparse.Namespace, out: TextIO) -> int:
    from ..scenario.angles import parse_angle_over_pi
    from ..scenario.friction import validate_friction
    from ..scenario.scenario import validate_arch_phi
    from ..theory.arch import predict_arch

    validate_friction("mu_i", args.mu_i)
    phi = parse_angle_over_pi(args.phi, "phi")
    validate_arch_phi(phi)
    record = predict_arch(phi * math.pi, args.mu_i).to_dict()
    if args.json:
        a.print_json(record, out)
        return 0
    out.write(f"arch on a substrate (Ψ → 0 of the linear theory), Φ = {record['phi_deg']:.2f}°, μ = {args.mu_i:g}\n")
    out.write(f"  η_i = {record['eta_i']:+.5f} (two-hinged arch closed form {record['eta_i_closed_form']:+.5f})\n")
    out.write(f"  mode: {record['mode']}   (ends slide inward above Φ_c = {record['phi_c_deg']:.2f}°, "
              f"published ≈ 142°; none slides there for μ > μ_c = {record['mu_c']:.4f}, published ≈ 0.424)\n")
    out.write(f"  stiffness dF/dε = {record['force_slope']:.4f} B/R² ({record['mode']}; closed form "
              f"{record['force_slope_closed_form']:.4f}), k_y = {record['k_y']:.4f} per end\n")
    return 0


def cmd_theory(args: argparse.Namespace, out: TextIO) -> int:
    from ..api import linear

    if a.check_scenario(args) == "arch":
        if args.thickness_mm is not None:
            raise InputError("thickness_mm", args.thickness_mm, "none with --scenario arch (the arch's theory is thin)")
        return cmd_arch_theory(args, out)
    material = strip_of(args)
    prediction = linear(phi=args.phi, psi=args.psi, mu_i=args.mu_i, mu_e=args.mu_e, material=material,
                        corner_radius=args.corner_radius)
    result = prediction.to_dict() | strip_record(material, args)
    if args.json:
        a.print_json(result, out)
        return 0
    rows = [
        ("Φ/π, Ψ/π", f"{result['phi']:.4f}, {result['psi']:.4f}"),
        ("Φ, Ψ [rad]", f"{result['phi_rad']:.4f}, {result['psi_rad']:.4f}"),
        ("μ_i, μ_e", f"{prediction.mu_i:g}, {prediction.mu_e:g}"),
        ("k̄ₓ  (f₀ₓ/ε)", f"{result['kbar_x']:.6g}"),
        ("kₓ  (f_Lx/ε)", f"{result['k_x']:.6g}"),
        ("k_y  (f_Ly/ε)", f"{result['k_y']:.6g}"),
        ("dF/dε (F_y R²/B)", f"{result['force_slope']:.6g}"),
        ("η_i = kₓ/k_y", f"{result['eta_i']:+.4f}   (slips at ±{prediction.mu_i:g})"),
        ("η_e at corner", f"{result['eta_e']:+.4f}   (slips at ±{prediction.mu_e:g})"),
        ("mode (paper's rule)", result["mode"]),
        ("slip", result["slip"] or "none"),
    ]
    if "edge-outward" in result["violated"]:
        rows.append(("note", "the corner would need more than μ_e against sliding OUT of the hole: "
                             "the paper's pinned-corner assumption fails here"))
    width = max(len(k) for k, _ in rows)
    out.write(f"linear-response theory{strip_title(material, args)}\n")
    for key, value in rows:
        out.write(f"  {key:<{width}}  {value}\n")
    return 0


def cmd_elastica(args: argparse.Namespace, out: TextIO) -> int:
    from ..api import elastica, linear

    material = strip_of(args)
    strip = {"material": material, "corner_radius": args.corner_radius}
    prediction = elastica(phi=args.phi, psi=args.psi, mu_i=args.mu_i, mu_e=args.mu_e, eps_max=a.eps_max(args),
                          points=args.points, **strip)
    linear_prediction = linear(phi=args.phi, psi=args.psi, **strip)
    path, onset = prediction.path, prediction.onset
    opening = path.opening
    result = {"phi": opening.phi_over_pi, "psi": opening.psi_over_pi, "phi_rad": opening.phi, "psi_rad": opening.psi,
              **prediction.to_dict(), "eps_max": a.eps_max(args),
              "linear": {"force_slope": linear_prediction.force_slope, "eta_i": linear_prediction.eta_i,
                         "eta_e": linear_prediction.eta_e}}
    if args.json:
        a.print_json(result, out)
        return 0
    out.write(f"nonlinear elastica{strip_title(material, args)}, Φ/π = {opening.phi_over_pi:.4f}, "
              f"Ψ/π = {opening.psi_over_pi:.4f}: {path.status.value} ({path.message})\n")
    out.write(f"  {'eps':>7} {'F_y R²/B':>10} {'eta_i':>8} {'eta_e':>8}\n")
    step = max(1, len(path.states) // 10)
    for s in path.states[::step] + ((path.states[-1],) if (len(path.states) - 1) % step else ()):
        out.write(f"  {s.eps:7.4f} {s.force:10.4f} {s.eta_i:+8.4f} {s.eta_e:+8.4f}\n")
    if onset is None:
        out.write(f"  no slip up to eps = {path.eps[-1]:.4g} with μ_i = {prediction.mu_i:g}, μ_e = {prediction.mu_e:g}\n")
    else:
        out.write(f"  first slip at eps = {onset.eps:.4f}: {onset.where} slips {onset.direction}\n")
    return 0


def cmd_quasistatic(args: argparse.Namespace, out: TextIO) -> int:
    from ..api import quasistatic
    from ..scenario.friction import SIDE_OVERRIDES

    sides = {name: getattr(args, name) for name in SIDE_OVERRIDES if getattr(args, name, None) is not None}
    if args.phi is None:
        raise InputError("phi", None, "--phi (the shell's half opening angle over π), e.g. --phi 0.75")
    if a.check_scenario(args) == "arch":
        return _arch_path(args, sides, out)
    if args.cavity_radius is not None and args.until != "extract":
        raise InputError("cavity_radius", args.cavity_radius, "--cavity-radius with --until extract only")
    if args.from_corners and args.until != "extract":
        raise InputError("from_corners", True, "--from-corners with --until extract only")
    if args.until == "extract":
        if args.offset:
            raise InputError("offset", args.offset, "--offset 0 with --until extract (the aligned shell's pull-out only)")
        return _extraction(args, sides, out)
    path = quasistatic(phi=args.phi, psi=args.psi, mu_i=args.mu_i, mu_e=args.mu_e,
                       kinetic_ratio=a.kinetic(args), eps_max=a.eps_max(args),
                       points=args.points or 61, sides=sides, offset=args.offset, material=strip_of(args),
                       corner_radius=args.corner_radius)
    if sides or args.offset:
        return _whole(path, args, out)
    from ..theory.quasistatic import insertion_theory
    from ..theory.quasistatic.insertion import RELEASE_FRACTION

    op = path.opening
    insertion = insertion_theory(path)
    record = {"phi": op.phi_over_pi, "psi": op.psi_over_pi, "mu_i": path.friction.mu_i, "mu_e": path.friction.mu_e,
              "kinetic_ratio": path.friction.kinetic_ratio, **path.to_dict(), "insertion": insertion.to_dict()}
    if args.json:
        a.print_json(record, out)
        return 0
    out.write(f"quasi-static path, Φ/π = {op.phi_over_pi:.4f}, Ψ/π = {op.psi_over_pi:.4f}, μ_i = {path.friction.mu_i:g}, "
              f"μ_e = {path.friction.mu_e:g}: {path.status.value} ({path.message})\n")
    out.write(f"  {'eps':>7} {'F_y R²/B':>10} {'eta_i':>8} {'eta_e':>8} {'tip x':>8} {'s_c':>8}  tip / corner\n")
    step = max(1, len(path.states) // 10)
    for s in path.states[1::step]:
        out.write(f"  {s.eps:7.4f} {s.force:10.4f} {s.eta_i:+8.4f} {s.eta_e:+8.4f} {s.tip_x:8.4f} {s.s_c:8.4f}  "
                  f"{s.tip.name} / {s.edge.name}\n")
    for e in path.events:
        out.write(f"  {e.kind.value} at eps = {e.eps:.4f}: {e.contact or 'the shell'} {e.direction or ''}\n")
    out.write(f"  insertion: peak F = {insertion.peak_force:.4f} at eps = {insertion.peak_eps:.4f}; ends "
              f"({insertion.end.value}) at eps = {insertion.end_eps:.4f}"
              + ("" if insertion.release_eps is None else
                 f", F below {100 * RELEASE_FRACTION:g} % of its peak from eps = {insertion.release_eps:.4f}")
              + f"; work {insertion.work:.4g} B/R "
              f"= bending {insertion.elastic:.4g} + friction {insertion.dissipated:.4g} "
              f"(unaccounted {insertion.unaccounted:+.2g})\n")
    return 0


def _arch_path(args: argparse.Namespace, sides: dict, out: TextIO) -> int:
    """``quasistatic --scenario arch``: the whole arch's path (``theory.quasistatic.whole_arch``), ends on a
    substrate of friction --mu-i, the crown held by its pin and free to turn on it."""
    from ..scenario import Friction, Opening
    from ..scenario.angles import parse_angle_over_pi
    from ..scenario.scenario import ARCH_INDENTER_MU, ARCH_INDENTER_PSI, validate_arch_phi
    from ..theory.quasistatic.whole_arch import ENDS, follow_whole_arch

    for name, value, allowed in (("mu_e", args.mu_e != 0.2, "no --mu-e (the crown's pin holds the crown)"),
                                 ("sides", set(sides) - {"mu_i_left", "mu_i_right"},
                                  "only --mu-i-left/right (the ends'; the crown's pin holds the crown)"),
                                 ("offset", args.offset, "--offset 0 (the arch has no hole to miss)"),
                                 ("until", args.until != "eps_max", "--until eps_max (the arch has no cavity)"),
                                 ("thickness_mm", args.thickness_mm is not None, "none (the arch's path is thin)")):
        if value:
            raise InputError(name, getattr(args, name, value), allowed + " with --scenario arch")
    phi = parse_angle_over_pi(args.phi, "phi")
    validate_arch_phi(phi)
    opening = Opening.from_over_pi(phi, ARCH_INDENTER_PSI, warn=False)
    eps_max = a.eps_max(args)
    if not 0.0 < eps_max < 2.0 * (1.0 - math.cos(opening.phi)):
        raise InputError("eps_max", eps_max, "0 < eps_max < the arch's height")
    path = follow_whole_arch(opening, Friction(args.mu_i, ARCH_INDENTER_MU, a.kinetic(args), **sides), eps_max,
                             points=args.points or 61)
    record = {"scenario": "arch", "phi": phi, "mu": args.mu_i, "kinetic_ratio": path.friction.kinetic_ratio,
              **path.to_dict()}
    if args.json:
        a.print_json(record, out)
        return 0
    out.write(f"the whole arch's quasi-static path, Φ/π = {phi:.4f}, μ = {args.mu_i:g}: {path.status.value} "
              f"({path.message})\n")
    out.write(f"  {'eps':>7} {'F_y R²/B':>10} {'crown °':>8} " + " ".join(f"{'ratio ' + e:>16}" for e in ENDS)
              + "  ends\n")
    for s in path.states[1::max(1, len(path.states) // 10)]:
        out.write(f"  {s.eps:7.4f} {s.force:10.4f} {math.degrees(s.crown_angle):+8.3f} "
                  + " ".join(f"{s.ratio(k):+16.4f}" for k in range(2)) + "  "
                  + " / ".join(state.name for state in s.states) + "\n")
    for e in path.events:
        out.write(f"  {e.kind.value} at eps = {e.eps:.4f}: {e.contact or 'the arch'} {e.direction or ''}\n")
    return 0


def _whole(path, args: argparse.Namespace, out: TextIO) -> int:
    """``quasistatic`` with per-side friction: the whole shell's path, each contact on its own."""
    from ..theory.quasistatic.whole_system import CONTACTS

    op, fr = path.opening, path.friction
    record = {"phi": op.phi_over_pi, "psi": op.psi_over_pi, "friction": fr.to_dict(), "offset": args.offset,
              "whole_shell": True, **path.to_dict()}
    if args.json:
        a.print_json(record, out)
        return 0
    out.write(f"whole shell's quasi-static path, Φ/π = {op.phi_over_pi:.4f}, Ψ/π = {op.psi_over_pi:.4f}: "
              f"{path.status.value} ({path.message})\n")
    out.write(f"  {'eps':>7} {'F_y R²/B':>10} " + " ".join(f"{'N ' + c:>16}" for c in CONTACTS) + "\n")
    step = max(1, len(path.states) // 10)
    for s in path.states[1::step]:
        out.write(f"  {s.eps:7.4f} {s.force:10.4f} " + " ".join(f"{s.normal(c):16.4f}" for c in CONTACTS) + "\n")
    for e in path.events:
        out.write(f"  {e.kind.value} at eps = {e.eps:.4f}: {e.contact or 'the shell'} {e.direction or ''}\n")
    return 0


def _extraction(args: argparse.Namespace, sides: dict, out: TextIO) -> int:
    """``quasistatic --until extract``: the pull-out's path from the shell at rest in the cavity."""
    from ..api import quasistatic
    from ..theory.quasistatic.corner_rest import rest_on_corners
    from ..theory.quasistatic.lock import lock_text

    path = quasistatic(phi=args.phi, psi=args.psi, mu_i=args.mu_i, mu_e=args.mu_e,
                       kinetic_ratio=a.kinetic(args), points=args.points, sides=sides, from_corners=args.from_corners,
                       until="extract", cavity_radius=1.0 if args.cavity_radius is None else args.cavity_radius)
    op = path.opening
    rest = path.corner_rest if args.from_corners else rest_on_corners(op, path.friction.mu_e, path.cavity_radius)
    lock = path.lock().summary(curve=True)
    record = {"phi": op.phi_over_pi, "psi": op.psi_over_pi, "mu_i": path.friction.mu_i, "mu_e": path.friction.mu_e,
              "kinetic_ratio": path.friction.kinetic_ratio, "cavity_radius": path.cavity_radius,
              "from_corners": args.from_corners, "extraction": path.to_dict(),
              "corner_rest": None if rest is None else rest.to_dict(), "lock": lock}
    if args.json:
        a.print_json(record, out)
        return 0
    peak, where = path.peak
    out.write(f"pull-out's quasi-static path{' from the corners' if args.from_corners else ''}, "
              f"Φ/π = {op.phi_over_pi:.4f}, Ψ/π = {op.psi_over_pi:.4f}, "
              f"μ_e = {path.friction.mu_e:g}, cavity R_h = {path.cavity_radius:g} R: {path.status.value} "
              f"({path.message})\n")
    if rest is not None:
        out.write(f"  at rest on the corners (squeezed between them, its middle {-rest.height:.4g} R below them) the "
                  f"shell needs a friction ratio of {rest.needed_ratio:.3g}: {'held' if rest.held else 'it slides in'} at "
                  f"μ_e = {path.friction.mu_e:g}\n")
    out.write(f"  {'travel':>7} {'F_y R²/B':>10} {'s_end':>8} {'normal':>8} {'ratio':>8}  contact\n")
    step = max(1, len(path.states) // 12)
    for s in path.states[1::step]:
        out.write(f"  {s.travel:7.4f} {s.hook_force:10.4f} {s.length:8.4f} {s.normal:8.4f} {s.ratio:+8.4f}  "
                  f"{s.end.name}\n")
    for e in path.events:
        out.write(f"  {e.kind} at a travel of {e.travel:.4f} R: {e.detail}\n")
    lock_line = lock_text(lock)
    if lock_line is not None:
        out.write(f"  {lock_line}\n")
    if peak is None:
        return 0
    out.write(f"  extraction: peak F = {peak:.4f} B/R² at a travel of {where:.4f} R; work {path.work:.4g} B/R "
              f"(friction {path.dissipated:.4g}, unaccounted {path.unaccounted:+.2g})\n")
    return 0


def cmd_canonical(args: argparse.Namespace, out: TextIO) -> int:
    from ..api import elastica, linear
    from ..scenario import CANONICAL_POINTS

    rows = []
    for psi_t, phi_t in sorted(CANONICAL_POINTS, key=lambda p: (p[0], p[1])):
        p = linear(phi=phi_t, psi=psi_t, mu_i=args.mu_i, mu_e=args.mu_e)
        onset = elastica(phi=phi_t, psi=psi_t, mu_i=args.mu_i, mu_e=args.mu_e).onset
        rows.append((psi_t, phi_t, p, onset))
    if args.json:
        a.print_json({"mu_i": args.mu_i, "mu_e": args.mu_e, "eps_max": 0.3, "points": [
            {**p.to_dict(), "elastica_first_slip": None if onset is None else
             {"eps": onset.eps, "where": onset.where, "direction": onset.direction}}
            for _, _, p, onset in rows]}, out)
        return 0
    out.write(f"canonical points, mu_i = {args.mu_i:g}, mu_e = {args.mu_e:g}\n")
    out.write(f"  {'psi':>5} {'phi':>5} | {'dF/deps':>8} {'eta_i':>7} {'eta_e':>7} {'linear mode':>11} {'slip':>12} | "
              f"{'elastica first slip (to eps 0.3)':<34}\n")
    at_once = False
    for psi_t, phi_t, p, onset in rows:
        at_once |= onset is not None and onset.eps == 0.0
        where = "" if onset is None else ("at once (eps = 0*)" if onset.eps == 0.0 else f"at eps = {onset.eps:.4f}")
        nonlinear = "none" if onset is None else f"{onset.where} {onset.direction} {where}"
        out.write(f"  {psi_t:5.2f} {phi_t:5.2f} | {p.force_slope:8.3f} {p.eta_i:+7.3f} "
                  f"{p.eta_e:+7.3f} {p.mode.value:>11} {(p.slip.value if p.slip else '-'):>12} | "
                  f"{nonlinear:<34}\n")
    if at_once:
        out.write("  * the contact needs more friction than it has from the first touch (|eta| > mu as eps -> 0)\n")
    return 0


def cmd_figures(args: argparse.Namespace, out: TextIO) -> int:
    import numpy as np
    from tqdm import tqdm

    from .. import plots
    from ..io.files import save_figure, writable_folder
    from ..scenario import PAPER_PHI_RANGE, PAPER_PSI_RANGE
    from ..studies.arch import arch_figure
    from ..theory.phase import elastica_phase_map, linear_phase_map

    if args.resolution < 4:
        raise InputError("resolution", args.resolution, "resolution >= 4")
    if not 0.0 < a.eps_max(args) <= 0.5:
        raise InputError("eps_max", a.eps_max(args), "0 < eps_max <= 0.5")
    directory = writable_folder(args.out)
    fine_psi, fine_phi = np.linspace(*PAPER_PSI_RANGE, 251), np.linspace(*PAPER_PHI_RANGE, 251)
    figures = {}
    base = linear_phase_map(fine_psi, fine_phi, 0.2, 0.2)
    figures["fig3a_linear_phase"] = plots.linear_phase_figure(base)
    figures["fig4ab_ratio_surfaces"] = plots.ratio_surfaces_figure(
        linear_phase_map(np.linspace(*PAPER_PSI_RANGE, 60), np.linspace(*PAPER_PHI_RANGE, 60), 0.2, 0.2))
    figures["fig4cde_friction"] = plots.friction_panels_figure(
        [linear_phase_map(fine_psi, fine_phi, mu_i, 0.3) for mu_i in (0.1, 0.3, 0.5)])
    figures["arch_phase"] = arch_figure()
    if not args.no_elastica:
        n = args.resolution
        nonlinear = elastica_phase_map(
            np.linspace(*PAPER_PSI_RANGE, n), np.linspace(*PAPER_PHI_RANGE, n), 0.2, 0.2, a.eps_max(args),
            progress=lambda cells: tqdm(cells, desc="elastica phase map", unit="pt", file=sys.stderr,
                                        disable=not a.show_progress(args)))
        figures["phase_elastica_vs_linear"] = plots.elastica_phase_figure(nonlinear, base)
    written = [save_figure(Path(directory) / f"{stem}.{args.format}", fig) for stem, fig in figures.items()]
    a.report_written(args, written, out)
    return 0


def add_commands(commands) -> None:
    theory = commands.add_parser("theory", help="linear-response stiffnesses, slip ratios and mode at one point",
                                 description="Linear-response theory at one (Φ, Ψ): stiffnesses, slip ratios, mode. "
                                             "With --scenario arch: the arch on a substrate (Ψ → 0).")
    a.add_scenario(theory)
    a.add_opening(theory, required=False)
    a.add_friction(theory)
    add_strip(theory)
    a.add_output(theory)
    theory.set_defaults(handler=cmd_theory)

    elastica = commands.add_parser("elastica", help="nonlinear elastica path from eps = 0 and its slip onset",
                                   description="Follow the pinned nonlinear elastica from eps = 0 to eps_max.")
    a.add_opening(elastica)
    a.add_friction(elastica)
    elastica.add_argument("--eps-max", type=a.number, default=0.3, help="largest indentation Δy/R (default 0.3)")
    elastica.add_argument("--points", type=a.integer, default=31, help="equally spaced eps values (default 31)")
    add_strip(elastica)
    a.add_output(elastica)
    elastica.set_defaults(handler=cmd_elastica)

    quasistatic = commands.add_parser(
        "quasistatic", help="the quasi-static path past the first slip (contacts that hold or slide)",
        description=("Follow the equilibrium of the shell from eps = 0 with each contact held or sliding by "
                     "Coulomb's law (static to slip, kinetic while sliding), with its slip, stick and snap events."))
    a.add_scenario(quasistatic)
    a.add_opening(quasistatic, required=False)
    a.add_friction(quasistatic)
    a.add_kinetic(quasistatic)
    a.add_side_friction(quasistatic)
    quasistatic.add_argument("--offset", type=a.number, default=0.0, metavar="X",
                             help="the shell's axis this far to the right of the hole's, over R (default 0: aligned): "
                                  "the whole shell's path, its far corner open until the shell touches it")
    quasistatic.add_argument("--eps-max", type=a.number, default=0.3, help="largest indentation Δy/R (default 0.3)")
    add_strip(quasistatic)
    quasistatic.add_argument("--points", type=a.integer, default=None,
                             help="equally spaced eps values (default 61; with --until extract, hook travels "
                                  "over 3 R, default 301)")
    quasistatic.add_argument("--until", choices=("eps_max", "extract"), default="eps_max",
                             help="eps_max (default): the insertion to --eps-max; extract: the pull-out from the "
                                  "hole's cavity by a hook at the shell's middle")
    quasistatic.add_argument("--cavity-radius", type=a.number, metavar="RH",
                             help="with --until extract: the cavity's radius over R (default 1)")
    quasistatic.add_argument("--from-corners", action="store_true",
                             help="with --until extract: pull from the shell's rest on the corners (squeezed between "
                                  "them, held by their friction) instead of its rest on the cavity's bottom")
    a.add_output(quasistatic)
    quasistatic.set_defaults(handler=cmd_quasistatic)

    canonical = commands.add_parser("canonical", help="table of the theory at the three canonical points",
                                    description="Linear theory and elastica slip onset at the paper's three canonical points.")
    a.add_friction(canonical)
    a.add_output(canonical, json_help="print the rows as one JSON object")
    canonical.set_defaults(handler=cmd_canonical)

    figures = commands.add_parser("figures", help="theory figures: Fig. 3a background, Fig. 4a-e, elastica phase map",
                                  description="Write the theory figures into a folder.")
    figures.add_argument("--out", "-o", required=True, help="output folder")
    figures.add_argument("--format", choices=("png", "svg", "pdf"), default="png", help="file format (default png)")
    figures.add_argument("--resolution", type=a.integer, default=36,
                         help="grid points per axis for the elastica phase map (default 36)")
    figures.add_argument("--eps-max", type=a.number, default=0.3, help="elastica phase map up to this eps (default 0.3)")
    figures.add_argument("--no-elastica", action="store_true", help="skip the (slower) elastica phase map")
    a.add_output(figures, json_help="print the files written as one JSON object", progress=True)
    figures.set_defaults(handler=cmd_figures)
