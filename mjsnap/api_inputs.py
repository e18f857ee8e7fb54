"""The Python API's inputs, checked where they come in: angles, SI lengths, integers (numpy's too), the run's
parameters, its output sinks and a sweep's axes.  Each bad value is an ``InputError`` naming its parameter."""

from __future__ import annotations

import math
from pathlib import Path

from .errors import InputError, require_real
from .scenario import DisplacementRamp, Friction, Material, Opening
from .scenario.angles import parse_angle_over_pi
from .scenario.loading import default_speed

Angle = float | str


def _opening(phi: Angle, psi: Angle) -> Opening:
    return Opening.from_over_pi(parse_angle_over_pi(phi, "phi"), parse_angle_over_pi(psi, "psi"))


def _integer(value):
    """A numpy integer as an int (a bool stays a bool, refused by the check that follows)."""
    import numbers

    return int(value) if isinstance(value, numbers.Integral) and not isinstance(value, bool) else value


def _si_geometry(phi, psi, length_mm, mouth_mm, material: Material):
    """(Φ/π, Ψ/π) from the angles, or from L and W in mm on the strip's radius R (not both)."""
    if length_mm is None and mouth_mm is None:
        if phi is None:
            raise InputError("phi", None, "the shell's half opening angle over π (e.g. phi=0.75), or length_mm")
        return phi, psi
    if phi is not None or psi is not None or length_mm is None or mouth_mm is None:
        raise InputError("geometry", f"phi={phi} psi={psi} length_mm={length_mm} mouth_mm={mouth_mm}",
                         "either phi and psi, or length_mm and mouth_mm")
    radius_mm = 1e3 * material.radius
    for name, value in (("length_mm", length_mm), ("mouth_mm", mouth_mm)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not (math.isfinite(value) and value > 0):
            raise InputError(name, value, f"{name} > 0 (mm)")
    if not mouth_mm < radius_mm:
        raise InputError("mouth_mm", mouth_mm, f"0 < mouth_mm < R = {radius_mm:g} mm")
    return length_mm / radius_mm / math.pi, math.asin(mouth_mm / radius_mm) / math.pi


def _si_offset(offset, offset_mm, material: Material) -> float:
    if offset_mm is None:
        return offset
    if offset:
        raise InputError("offset", f"offset={offset} offset_mm={offset_mm}", "either offset or offset_mm")
    if isinstance(offset_mm, bool) or not isinstance(offset_mm, (int, float)) or not math.isfinite(offset_mm):
        raise InputError("offset_mm", offset_mm, "a finite offset in mm")
    return offset_mm * 1e-3 / material.radius


def _theory_offset(offset, opening) -> float:
    """The thin theory's offset (R): finite, and small enough that both corners are under the unloaded shell."""
    from .scenario.scenario import max_offset

    require_real("offset", offset, "the shell's axis off the hole's (R)")
    bound = max_offset(opening, 0.0)
    if not (math.isfinite(offset) and abs(offset) < bound):
        raise InputError("offset", offset, f"|offset| < {bound:.4g} (R): both corners under the unloaded shell")
    return float(offset)


def _material(material) -> None:
    if material is not None and not isinstance(material, Material):
        raise InputError("material", repr(material), "a mjsnap.Material(thickness=..., radius=..., ...) or None")


def _numerics(segments, timestep, facets=None, pin_surface=None) -> dict:
    chosen = (("segments", segments), ("timestep", timestep), ("facets", facets), ("pin_surface", pin_surface))
    return {k: v for k, v in chosen if v is not None}


def _loading(eps_max, speed, until: str = "eps_max") -> DisplacementRamp:
    return DisplacementRamp(**({} if eps_max is None else {"eps_max": eps_max}),
                            speed=default_speed(until) if speed is None else speed)


#: The ``pull`` keyword's keys, and the Friction fields they set (``Friction.pulling``).
PULL_KEYS = {"mu_e": "pull_mu_e", "kinetic_ratio": "pull_kinetic_ratio"}


def _pull(pull) -> dict:
    """Friction's pull-out fields from the API's ``pull`` (``{"mu_e": 0.4}``; None: the run's friction)."""
    if pull is None:
        return {}
    if not isinstance(pull, dict) or set(pull) - set(PULL_KEYS):
        raise InputError("pull", repr(pull), f"a dict with keys among {', '.join(PULL_KEYS)}, or None")
    return {PULL_KEYS[key]: value for key, value in pull.items()}


def _refuse_for_arch(**given) -> None:
    """An InputError for the first of ``given`` (run_params' keywords) that the arch set-up has no use for."""
    sides = given["sides"]
    for name, refused, allowed in (
            ("psi", given["psi"] is not None, "no psi (the arch has no hole)"),
            ("offset", bool(given["offset"]), "offset = 0 (the arch has no hole to miss)"),
            ("until", given["until"] != "eps_max", "until='eps_max' (it has no hole to snap into)"),
            ("cavity_radius", given["cavity_radius"] is not None, "None (it has no hole)"),
            ("sides", bool(set(sides or {}) - {"mu_i_left", "mu_i_right"}),
             "only mu_i_left / mu_i_right (the ends'; the crown's indenter holds the crown)"),
            ("mu_e", given["mu_e"] != 0.2, "the default (its crown's indenter holds the crown)"),
            ("corner_radius", given["corner_radius"] != 0.005, "the default (it has no corners)"),
            ("pull", given["pull"] is not None, "None (nothing pulls it out)"),
            ("rest_turn", given["rest_turn"] != 0.0, "0 (nothing pulls it out)"),
            ("level_rest", given["level_rest"] is not True, "True (nothing pulls it out)")):
        if refused:
            raise InputError(name, given[name], f"{allowed}, with scenario='arch'")


def _params(opening: Opening, *, mu_i, mu_e, kinetic_ratio, eps_max, speed, segments, timestep, material, sides=None,
            offset: float = 0.0, until: str = "eps_max", cavity_radius: float | None = None, corner_radius: float = 0.005,
            facets: int | None = None, pin_surface: str | None = None, pull: dict | None = None, rest_turn: float = 0.0,
            level_rest: bool = True):
    from .engines.mujoco.numerics import Numerics
    from .params import RunParams
    from .scenario.friction import SIDE_OVERRIDES

    unknown = sorted(set(sides or {}) - set(SIDE_OVERRIDES))
    if unknown:
        raise InputError("sides", unknown[0], f"keys among {', '.join(SIDE_OVERRIDES)}")
    _material(material)
    numerics = Numerics(**_numerics(segments, timestep, facets, pin_surface))
    params = RunParams.of(opening, material=material or Material(),
                          friction=Friction(mu_i, mu_e, kinetic_ratio, **(sides or {}), **_pull(pull)),
                          loading=_loading(eps_max, speed, until), numerics=numerics,
                          offset=offset, until=until, cavity_radius=cavity_radius, corner_radius=corner_radius,
                          rest_turn=rest_turn, level_rest=level_rest)
    if until != "eps_max" and eps_max is None:   # as deep as the plate lets the indenter
        params = params.to_plate()
    return params


def _sinks(out, mcap, frame_interval: float, movie: bool = False) -> list:
    from .io.files import writable_folder

    if not (isinstance(frame_interval, (int, float)) and frame_interval > 0):
        raise InputError("frame_interval", frame_interval, "frame_interval > 0")
    if not isinstance(movie, bool) or (movie and out is None):
        raise InputError("movie", movie, "True (run.gif into out=, which it needs) or False")
    sinks = []
    if out is not None:
        from .io.runfolder import RunFolder

        if not isinstance(out, (str, Path)):
            raise InputError("out", out, "a folder's path (str or Path), or None")
        sinks.append(RunFolder(writable_folder(out), movie=movie))
    if mcap is True:   # the run folder's run.mcap, as the command line writes it
        if out is None:
            raise InputError("mcap", mcap, "a file's path, or True with out= (the run folder's run.mcap), or None")
        mcap = Path(out) / "run.mcap"
    if mcap is not None and mcap is not False:
        from .io.mcap_writer import McapSink

        if not isinstance(mcap, (str, Path)):
            raise InputError("mcap", mcap, "a file's path (str or Path), True (into out=) or None/False (none)")
        target = Path(mcap)
        if target.is_dir():   # checked before the run, not after it
            raise InputError("mcap", mcap, "a file's path, not a folder's")
        writable_folder(target.parent if target.parent != Path("") else Path("."), "mcap")
        sinks.append(McapSink(target, frame_interval=frame_interval))
    return sinks


def _axis(values, name: str) -> tuple[float, ...]:
    from .batch.grid import parse_axis

    if isinstance(values, str):
        return parse_axis(values, name)
    if isinstance(values, (int, float)) and not isinstance(values, bool):
        return (float(values),)
    try:
        listed = list(values)
    except TypeError:
        raise InputError(name, repr(values), "a number, a list of numbers, or a SPEC string such as '0.55:0.9:8'") from None
    # each entry an angle over π or with a unit, as one point's is ("135deg"); the axis then checks the whole list
    angles = [parse_angle_over_pi(v, name) for v in listed] if name in ("phi", "psi") else listed
    for value in angles:
        require_real(name, value, "a list of numbers")
    return parse_axis(",".join(repr(float(v)) for v in angles), name)


def _database(db, name: str = "db") -> Path:
    """A sweep database's path (str or Path)."""
    if not isinstance(db, (str, Path)):
        raise InputError(name, repr(db), "a sweep database's path (str or Path)")
    return Path(db)


def _contact_offsets(material: Material | None, corner_radius: float):
    """The thick theory's ContactOffsets of ``material`` and the pins (none: thin)."""
    from .scenario.scenario import MAX_CORNER_RADIUS
    from .theory.quasistatic.system import ContactOffsets

    if material is None:
        return ContactOffsets()
    _material(material)
    if not (isinstance(corner_radius, (int, float)) and 0 < corner_radius <= MAX_CORNER_RADIUS):
        raise InputError("corner_radius", corner_radius, f"0 < corner_radius <= {MAX_CORNER_RADIUS:g} (R)")
    return ContactOffsets.of(material, corner_radius)




#: The most points a theory path takes (10,000: about 10–20 s; more resolves nothing the events do not).
THEORY_MAX_POINTS = 10_000


def _theory_points(points, *, required: bool):
    """A theory path's count of ε values (None allowed where not ``required``: the path's default)."""
    points = _integer(points)
    if (required or points is not None) and not (isinstance(points, int) and 2 <= points <= THEORY_MAX_POINTS):
        raise InputError("points", points, f"2 <= points <= {THEORY_MAX_POINTS}")
    return points


def _friction_axes(axes: dict, sides: dict | None) -> tuple:
    """A sweep's friction values each a valid coefficient (``Friction``): its μ axes and its per-side axes, returned
    as (name, values) pairs."""
    per_side = tuple((name, _axis(values, name)) for name, values in (sides or {}).items())
    for name, values in (("mu_i", axes["mu_i"]), ("mu_e", axes["mu_e"])) + per_side:
        for value in values:
            Friction(**{name: value})
    return per_side


def _extraction_path(opening: Opening, friction: Friction, *, offset: float, material, sides, points: int | None,
                     cavity_radius, from_corners):
    """``quasistatic(until="extract")``: its inputs checked, the pull-out's path."""
    from .theory.quasistatic.extraction import DEFAULT_POINTS, follow_extraction

    if offset:
        raise InputError("offset", offset, "offset = 0 with until='extract' (the pull-out's path is the aligned shell's)")
    if material is not None:
        raise InputError("material", material, "None with until='extract' (the pull-out's path is thin)")
    if not friction.symmetric:
        raise InputError("sides", sides, "no per-side friction with until='extract' (the pull-out's path is the "
                                         "mirror-symmetric shell's)")
    half = math.sin(opening.psi)
    if not (isinstance(cavity_radius, (int, float)) and math.isfinite(cavity_radius) and half < cavity_radius <= 10.0):
        raise InputError("cavity_radius", cavity_radius, f"{half:.4g} < cavity_radius <= 10 (R): wider than the mouth")
    if not isinstance(from_corners, bool):
        raise InputError("from_corners", from_corners, "True or False")
    return follow_extraction(opening, friction, cavity_radius=float(cavity_radius), points=points or DEFAULT_POINTS,
                             from_corners=from_corners)
