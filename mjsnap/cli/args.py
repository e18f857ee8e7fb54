"""Shared argument builders of the command line, and the few helpers every command uses."""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import TextIO

from ..errors import InputError


class Parser(argparse.ArgumentParser):
    """argparse with a one-line error and exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message}\n")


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


def print_json(record: dict, out: TextIO) -> None:
    """One JSON object on one line: what every --json prints (NaN as null: JSON has no NaN)."""
    from ..io.files import json_ready

    json.dump(json_ready(record), out, allow_nan=False)
    out.write("\n")


def print_written(paths, out: TextIO) -> None:
    """The files a command wrote, one ``wrote PATH`` line each."""
    for path in paths:
        out.write(f"wrote {path}\n")


def add_scenario(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--scenario", default="hole", metavar="NAME",
                        help="hole: the shell pressed into a hole (default, the paper's); arch: the shell standing on a "
                             "flat substrate of friction --mu-i, pushed at its middle (Yoshida & Wada; needs no --psi)")


def check_scenario(args: argparse.Namespace) -> str:
    """The --scenario, checked; the hole needs --psi, the arch takes none."""
    from ..scenario import SETUPS

    scenario = getattr(args, "scenario", "hole")
    if scenario not in SETUPS:
        raise InputError("scenario", scenario, f"one of {', '.join(SETUPS)}")
    if scenario == "arch" and getattr(args, "psi", None) is not None:
        raise InputError("psi", args.psi, "no --psi with --scenario arch (the arch has no hole)")
    if scenario == "hole" and getattr(args, "psi", None) is None and getattr(args, "mouth_mm", None) is None:
        raise InputError("psi", None, "--psi (the hole's half opening angle over π), e.g. --psi 0.15")
    return scenario


def add_opening(parser: argparse.ArgumentParser, *, required: bool = True) -> None:
    parser.add_argument("--phi", required=required, metavar="ANGLE",
                        help="shell half opening angle Φ/π (e.g. 0.75), or with a unit: 135deg, 2.356rad")
    parser.add_argument("--psi", required=required, metavar="ANGLE",
                        help="hole half opening angle Ψ/π (e.g. 0.15), or with a unit: 27deg")


def add_friction(parser) -> None:
    parser.add_argument("--mu-i", type=number, default=0.2, metavar="MU",
                        help="static friction coefficient at the indenter (default 0.2)")
    parser.add_argument("--mu-e", type=number, default=0.2, metavar="MU",
                        help="static friction coefficient at the hole corners (default 0.2)")


def add_side_friction(parser, *, axes: bool = False) -> None:
    """``--mu-i-left`` ... ``--mu-e-right``: one value each, or (a sweep's) an axis spec each."""
    for kind, where in (("i", "tip on the indenter"), ("e", "hole corner")):
        for side in ("left", "right"):
            if axes:
                parser.add_argument(f"--mu-{kind}-{side}", metavar="SPEC", help=f"the {side} {where}'s friction "
                                    f"values, as an axis of its own (default: --mu-{kind})")
            else:
                parser.add_argument(f"--mu-{kind}-{side}", type=number, metavar="MU",
                                    help=f"the {side} {where} only (default: --mu-{kind})")


def add_material(parser: argparse.ArgumentParser) -> None:
    material = parser.add_argument_group("material (defaults: the paper's PETG strip)")
    material.add_argument("--radius-mm", type=number, default=19.0, metavar="MM", help="natural radius R [mm] (default 19)")
    material.add_argument("--thickness-mm", type=number, default=0.5, metavar="MM", help="thickness t [mm] (default 0.5)")
    material.add_argument("--width-mm", type=number, default=9.0, metavar="MM", help="width b [mm] (default 9)")
    material.add_argument("--youngs-gpa", type=number, default=2.2, metavar="GPA", help="Young's modulus E [GPa] (default 2.2)")


#: The paper's kinetic over static friction.
KINETIC_RATIO = 0.8


def add_kinetic(group) -> None:
    group.add_argument("--kinetic-ratio", type=number, default=None, metavar="R",
                       help=f"kinetic/static friction while sliding (default {KINETIC_RATIO}, as in the paper)")
    group.add_argument("--no-kinetic", action="store_true", help="keep the static coefficient while sliding")


def kinetic(args: argparse.Namespace) -> float | None:
    """The kinetic ratio asked for: None with --no-kinetic (which contradicts an explicit --kinetic-ratio)."""
    ratio = getattr(args, "kinetic_ratio", None)
    if getattr(args, "no_kinetic", False):
        if ratio is not None:
            raise InputError("kinetic_ratio", ratio, "no --kinetic-ratio with --no-kinetic (it keeps the static "
                                                     "coefficient while sliding)")
        return None
    ratio = KINETIC_RATIO if ratio is None else ratio
    if not (math.isfinite(ratio) and 0.0 < ratio <= 1.0):
        raise InputError("kinetic_ratio", ratio, "0 < kinetic_ratio <= 1")
    return ratio


def add_surfaces(group) -> None:
    """``--facets`` and ``--pin-surface``: what the shell's links touch with."""
    from ..engines.mujoco.numerics import PIN_SURFACES, Numerics

    engine = Numerics()
    group.add_argument("--facets", type=integer, default=engine.facets, metavar="K",
                       help=f"collision capsules along each link's arc, odd, which the indenter and the cavity's wall "
                            f"meet (default {engine.facets}), and the pins with --pin-surface facets")
    group.add_argument("--pin-surface", choices=PIN_SURFACES, default=engine.pin_surface,
                       help=f"what the hole's corners meet: each link's arc as one convex mesh, or its facets, as "
                            f"before the arc meshes (default {engine.pin_surface}; on the facets a corner sliding over "
                            "their kinks shakes F, benchmarks/contacts.py)")


def add_numerics(parser: argparse.ArgumentParser) -> None:
    from ..engines.mujoco.numerics import Numerics
    from ..scenario import DisplacementRamp
    from ..scenario.loading import default_speed

    numerics = parser.add_argument_group("numerics (defaults are converged: benchmarks/convergence.py)")
    engine, loading = Numerics(), DisplacementRamp()
    numerics.add_argument("--segments", type=integer, default=engine.segments, metavar="N",
                          help=f"capsules in the chain, even (default {engine.segments})")
    numerics.add_argument("--eps-max", type=number, metavar="EPS",
                          help=f"stop at this indentation Δy/R (default {loading.eps_max:g}; with --until, the "
                               "indenter goes no deeper: by default to one strip thickness above the plate)")
    add_surfaces(numerics)
    numerics.add_argument("--timestep", type=number, default=engine.timestep, metavar="DT",
                          help=f"time step (default {engine.timestep:g}; time unit sqrt(ρA R⁴/B))")
    numerics.add_argument("--speed", type=number, metavar="V",
                          help=f"indenter speed in R per time unit (default {default_speed():g}; "
                               f"{default_speed('snap'):g} with --until snap or extract, where the insertion's peak "
                               "converges)")


def add_run_options(parser: argparse.ArgumentParser) -> None:
    """Geometry (over π, or in SI), material, friction and numerics of one run."""
    add_scenario(parser)
    geometry = parser.add_argument_group("geometry (give --phi and --psi, or --length-mm and --mouth-mm)")
    add_opening(geometry, required=False)
    geometry.add_argument("--length-mm", type=number, metavar="MM", help="half arclength L of the strip [mm] (Φ = L/R)")
    geometry.add_argument("--mouth-mm", type=number, metavar="MM", help="half width W of the hole's mouth [mm] (Ψ = asin(W/R))")
    add_material(parser)
    friction = parser.add_argument_group("friction")
    add_friction(friction)
    add_side_friction(friction)
    add_kinetic(friction)
    add_offset(geometry)
    add_insertion(parser)
    add_numerics(parser)


def add_insertion(parser: argparse.ArgumentParser) -> None:
    from ..scenario.scenario import UNTIL

    group = parser.add_argument_group("insertion into the hole's cavity")
    group.add_argument("--until", choices=UNTIL, default="eps_max",
                       help="eps_max: stop at --eps-max (default, the paper's protocol); snap: push until the shell "
                            "snaps into the cavity (or is squashed, or the indenter reaches the plate), withdraw, "
                            "let it come to rest; extract: that, then pull it out by a hook at its middle")
    group.add_argument("--cavity-radius", type=number, metavar="RH",
                       help="the hole's round cavity below the mouth, radius over R (default: none; 1 with --until)")
    group.add_argument("--corner-radius", type=number, default=0.005, metavar="RC",
                       help="radius of the hole's corners over R (default 0.005)")
    group.add_argument("--pull-mu-e", type=number, metavar="MU",
                       help="the hole's static friction while the hook pulls (--until extract; default: --mu-e's)")
    group.add_argument("--pull-kinetic-ratio", type=number, metavar="R",
                       help="kinetic/static friction while the hook pulls (--until extract; default: the run's)")
    group.add_argument("--rest-turn", type=number, default=0.0, metavar="RAD",
                       help="turn the resting shell this far about the cavity's centre (rad, counter-clockwise) "
                            "before the hook pulls (--until extract; default 0): a seat's imperfection")
    group.add_argument("--level-rest", action=argparse.BooleanOptionalAction, default=True,
                       help="turn the rest level before the hook pulls (--until extract; default; --rest-turn from "
                            "there): the snap-in leaves it turned by rounding, free along the wall; --no-level-rest keeps it")


def insertion(args: argparse.Namespace) -> dict:
    """The scenario's insertion fields from the arguments."""
    defaults = {"until": "eps_max", "cavity_radius": None, "corner_radius": 0.005, "rest_turn": 0.0, "level_rest": True}
    return {name: getattr(args, name, default) for name, default in defaults.items()}


def add_offset(group, *, axes: bool = False) -> None:
    """``--offset`` (units of R) and ``--offset-mm``: the shell's axis to the right of the hole's."""
    if axes:
        group.add_argument("--offset", metavar="SPEC", help="the shell's axis to the right of the hole's, "
                           "over R, as an axis of its own (default 0: aligned)")
        return
    group.add_argument("--offset", type=number, metavar="X", help="the shell's axis this far to the right of the "
                       "hole's, over R (default 0: aligned)")
    group.add_argument("--offset-mm", type=number, metavar="MM", help="the same in mm")


def offset(args: argparse.Namespace, radius_m: float) -> float:
    """The offset over R from ``--offset`` or ``--offset-mm`` (not both)."""
    over_r, mm = getattr(args, "offset", None), getattr(args, "offset_mm", None)
    if over_r is not None and mm is not None:
        raise InputError("offset", f"offset={over_r} offset_mm={mm}", "either --offset or --offset-mm")
    if mm is not None:
        if not math.isfinite(mm):
            raise InputError("offset_mm", mm, "a finite offset in mm")
        return mm * 1e-3 / radius_m
    return 0.0 if over_r is None else over_r


def add_output(parser: argparse.ArgumentParser, *, json_help: str = "print one JSON object",
               progress: bool = False) -> None:
    """``--json`` and ``--quiet`` (every command has both), and ``--progress`` where a bar can show."""
    output = parser.add_argument_group("output")
    output.add_argument("--json", action="store_true", help=json_help)
    output.add_argument("--quiet", "-q", action="store_true",
                        help="print nothing but errors (with --json, only the JSON object)")
    if progress:
        output.add_argument("--progress", action="store_true",
                            help="show the progress bar even when stderr is not a terminal (default: only on one)")


def show_progress(args: argparse.Namespace) -> bool:
    """A bar is for a person watching: on a terminal, or when asked for; never under --quiet."""
    if args.quiet:
        return False
    return bool(getattr(args, "progress", False)) or sys.stderr.isatty()


def note(args: argparse.Namespace, text: str) -> None:
    """A remark on stderr that --quiet silences (errors are not notes)."""
    if not args.quiet:
        print(f"mjsnap {args.command}: note: {text}", file=sys.stderr)


def report_written(args: argparse.Namespace, paths, out: TextIO, **summary) -> None:
    """What a file-writing command prints: ``wrote PATH`` lines, or with --json one object."""
    paths = [str(p) for p in paths]
    if args.json:
        print_json({**summary, "written": paths}, out)
    else:
        print_written(paths, out)


# ----------------------------------------------------------------------------- from arguments to parameters

def opening(args: argparse.Namespace):
    from ..scenario import Opening
    from ..scenario.angles import parse_angle_over_pi

    return Opening.from_over_pi(parse_angle_over_pi(args.phi, "phi"), parse_angle_over_pi(args.psi, "psi"))


def material(args: argparse.Namespace):
    from ..scenario import Material

    si = {}
    for option, name, scale in (("youngs_gpa", "youngs_modulus", 1e9), ("thickness_mm", "thickness", 1e-3),
                                ("width_mm", "width", 1e-3), ("radius_mm", "radius", 1e-3)):
        value = getattr(args, option)
        if not (math.isfinite(value) and value > 0 and math.isfinite(value * scale) and value * scale > 0):
            raise InputError(option, value, f"{option} > 0, finite in SI units")
        si[name] = value * scale
    return Material(**si)


def friction(args: argparse.Namespace, mu_i: float | None = None, mu_e: float | None = None, *, sides: bool = True):
    """The Friction of the arguments (its constructor validates); a sweep passes its first grid values, and
    its per-side axes separately (``sides=False``)."""
    from ..scenario import Friction

    overrides = {name: getattr(args, name, None) for name in ("mu_i_left", "mu_i_right", "mu_e_left", "mu_e_right")}
    pulling = {name: getattr(args, name, None) for name in ("pull_mu_e", "pull_kinetic_ratio")}
    return Friction(args.mu_i if mu_i is None else mu_i, args.mu_e if mu_e is None else mu_e, kinetic(args),
                    **(overrides if sides else {}), **pulling)


def numerics(args: argparse.Namespace):
    from ..engines.mujoco.numerics import Numerics

    chosen = {name: getattr(args, name, None) for name in ("facets", "pin_surface")}
    return Numerics(segments=args.segments, timestep=args.timestep, **{k: v for k, v in chosen.items() if v is not None})


def eps_max(args: argparse.Namespace) -> float:
    """``--eps-max``, or its default (runs until the snap choose their own: ``to_plate``)."""
    from ..scenario import DisplacementRamp

    return DisplacementRamp().eps_max if args.eps_max is None else args.eps_max


def loading(args: argparse.Namespace):
    from ..scenario import DisplacementRamp
    from ..scenario.loading import default_speed

    speed = default_speed(getattr(args, "until", "eps_max")) if args.speed is None else args.speed
    return DisplacementRamp(speed=speed, **({} if args.eps_max is None else {"eps_max": args.eps_max}))


def arch_params(args: argparse.Namespace):
    from ..api import run_params as api_run_params

    if args.phi is None:
        raise InputError("phi", None, "--phi (the arch's half opening angle over π), e.g. --phi 0.9")
    if getattr(args, "offset", None) or getattr(args, "offset_mm", None):
        raise InputError("offset", args.offset or args.offset_mm, "no --offset with --scenario arch (it has no hole to miss)")
    if getattr(args, "until", "eps_max") != "eps_max":
        raise InputError("until", args.until, "--until eps_max with --scenario arch (it has no hole to snap into)")
    if getattr(args, "cavity_radius", None) is not None:
        raise InputError("cavity_radius", args.cavity_radius, "no --cavity-radius with --scenario arch (it has no hole)")
    # what the arch does not use is refused, not ignored (issue 28): one crown indenter
    for name in ("mu_e_left", "mu_e_right"):
        if getattr(args, name, None) is not None:
            raise InputError(name, getattr(args, name), "no --mu-e-left/right with --scenario arch (its crown's "
                                                        "indenter holds the crown; --mu-i-left/right are the ends')")
    if getattr(args, "mu_e", 0.2) != 0.2:
        raise InputError("mu_e", args.mu_e, "no --mu-e with --scenario arch (its crown's indenter holds the crown)")
    if getattr(args, "corner_radius", 0.005) != 0.005:
        raise InputError("corner_radius", args.corner_radius, "no --corner-radius with --scenario arch (it has no "
                                                              "corners)")
    for name, unused in (("pull_mu_e", None), ("pull_kinetic_ratio", None), ("rest_turn", 0.0), ("level_rest", True)):
        if getattr(args, name, unused) != unused:
            raise InputError(name, getattr(args, name), f"no --{name.replace('_', '-')} with --scenario arch (nothing "
                                                        "pulls it out)")
    ends = {name: getattr(args, name) for name in ("mu_i_left", "mu_i_right") if getattr(args, name, None) is not None}
    return api_run_params(phi=args.phi, scenario="arch", mu_i=args.mu_i, sides=ends,
                          kinetic_ratio=friction(args).kinetic_ratio, eps_max=eps_max(args), speed=args.speed,
                          segments=args.segments, timestep=args.timestep, material=material(args))


def run_params(args: argparse.Namespace):
    from ..params import RunParams

    if check_scenario(args) == "arch":
        return arch_params(args)

    strip = material(args)
    scenario = {"material": strip, "friction": friction(args), "loading": loading(args),
                "offset": offset(args, strip.radius), **insertion(args)}
    engine = numerics(args)
    angles, si = (args.phi, args.psi), (args.length_mm, args.mouth_mm)
    if all(a is not None for a in angles) and all(v is None for v in si):
        return to_plate(RunParams.of(opening(args), numerics=engine, **scenario), args.eps_max)
    if all(v is not None for v in si) and all(a is None for a in angles):
        for name, value in (("length_mm", args.length_mm), ("mouth_mm", args.mouth_mm)):
            if not (math.isfinite(value) and value > 0):
                raise InputError(name, value, f"{name} > 0")
        return to_plate(RunParams.from_si(length=args.length_mm * 1e-3, mouth_half_width=args.mouth_mm * 1e-3,
                                          numerics=engine, **scenario), args.eps_max)
    raise InputError("geometry", f"phi={args.phi} psi={args.psi} length_mm={args.length_mm} mouth_mm={args.mouth_mm}",
                     "either --phi and --psi, or --length-mm and --mouth-mm")


def to_plate(params, eps_max: float | None):
    """A run until the snap goes, unless ``eps_max`` was given, as deep as the plate lets the indenter."""
    if params.scenario.until == "eps_max" or eps_max is not None:
        return params
    return params.to_plate()


def progress_bar(total: float, label: str, show: bool, unit: str = "ε"):
    """A tqdm bar on stderr and its update function (ε-valued work, or counted with unit 'pt')."""
    from tqdm import tqdm

    # no monitor thread: with a thread alive, Beside must not fork, and the run would draw its figures serially
    tqdm.monitor_interval = 0

    quiet = not show
    if unit == "ε":
        bar = tqdm(total=round(total, 6), desc=label, unit="ε", file=sys.stderr, disable=quiet,
                   bar_format="{l_bar}{bar}| ε {n:.3f}/{total:.3f} [{elapsed}<{remaining}]")

        def update(eps: float) -> None:
            bar.update(max(0.0, round(eps, 6) - bar.n))

        return bar, update
    bar = tqdm(total=total, desc=label, unit=unit, file=sys.stderr, disable=quiet or total == 0, smoothing=0.1)
    return bar, bar.update
