"""The public Python API: keyword-only, validated, angles over π like the command line (or with a unit).

>>> import mjsnap
>>> round(mjsnap.linear(phi=0.75, psi=0.15).eta_e, 4)
-1.1631

Angles are Φ/π and Ψ/π (``phi=0.75``), or strings with a unit (``phi="135deg"``,
``"2.356rad"``).  Forces are in units of B/R², displacements in units of R.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Sequence

from .api_inputs import (
    _axis,
    _contact_offsets,
    _database,
    _extraction_path,
    _friction_axes,
    _integer,
    _loading,
    _material,
    _numerics,
    _opening,
    _params,
    _refuse_for_arch,
    _si_geometry,
    _si_offset,
    _sinks,
    _theory_offset,
    _theory_points,
)
from .errors import InputError
from .scenario import Friction, Material, Opening
from .scenario.angles import parse_angle_over_pi
from .sweep_results import SweepResults

if TYPE_CHECKING:   # imported where used: the linear theory alone needs neither scipy nor the analysis layer
    from .analysis.compare import Comparison
    from .analysis.result import RunResult
    from .theory.linear import LinearPrediction
    from .theory.onset import ElasticaPrediction

Angle = float | str


def linear(*, phi: Angle, psi: Angle, mu_i: float = 0.2, mu_e: float = 0.2, material: Material | None = None,
           corner_radius: float = 0.005) -> LinearPrediction:
    """The linear-response theory at one point: stiffnesses, slip ratios η_i and η_e, and the paper's mode.

    Parameters
    ----------
    phi, psi : float or str
        Half opening angles of the shell and the hole, over π (0 < psi < phi < 1), or with a unit.
    mu_i, mu_e : float
        Static friction at the indenter and at the hole's corners (≥ 0).
    material : Material, optional
        The strip's thickness in the theory (its contacts on the surface, the pins of ``corner_radius`` R, the tip's
        round end: ``theory.thick``), as a run's own theory has it; without it, the paper's thin theory.

    Returns
    -------
    LinearPrediction
        ``eta_i``, ``eta_e``, ``k_x``, ``k_y``, ``kbar_x`` (per unit ε, units B/R²), ``force_slope``
        (dF/dε, both tips), ``mode``, ``slip`` and ``violated``; ``to_dict()`` for JSON.
    """
    from .theory.linear import predict
    from .theory.thick import predict_thick

    opening, friction = _opening(phi, psi), Friction(mu_i, mu_e)
    offsets = _contact_offsets(material, corner_radius)
    if material is not None:
        return predict_thick(opening, friction.mu_i, friction.mu_e, offsets)
    return predict(opening.psi, opening.phi, friction.mu_i, friction.mu_e)


def elastica(*, phi: Angle, psi: Angle, mu_i: float = 0.2, mu_e: float = 0.2, eps_max: float = 0.3,
             points: int = 31, material: Material | None = None, corner_radius: float = 0.005) -> ElasticaPrediction:
    """The pinned nonlinear elastica from ε = 0 to ``eps_max`` and its first slip.

    ``material``: the strip's thickness in the theory, as ``linear``'s: the pinned path of the thick strip (both
    contacts held, rolling on the pin and on the round end: a ``QuasiStaticPath`` as ``path``).

    Returns
    -------
    ElasticaPrediction
        ``path`` (``eps``, ``force``, ``eta_i``, ``eta_e``: arrays of shape (points,) or fewer if the
        path stopped; see ``status``) and ``onset`` (ε, where, direction; None if nothing slips).
    """
    from .scenario.shell import validate_eps_max
    from .theory.elastica import follow_path
    from .theory.onset import ElasticaPrediction, find_slip_onset
    from .theory.thick import thick_elastica

    opening, friction = _opening(phi, psi), Friction(mu_i, mu_e)
    validate_eps_max(eps_max, opening)
    points = _theory_points(points, required=True)
    offsets = _contact_offsets(material, corner_radius)
    if material is not None:
        return thick_elastica(opening, friction, eps_max, offsets, points=points)
    path = follow_path(opening, eps_max, points=points)
    return ElasticaPrediction(path, find_slip_onset(path, friction.mu_i, friction.mu_e), friction.mu_i, friction.mu_e)


def quasistatic(*, phi: Angle, psi: Angle, mu_i: float = 0.2, mu_e: float = 0.2, kinetic_ratio: float | None = 0.8,
                eps_max: float = 0.3, points: int | None = None, until: str = "eps_max", cavity_radius: float = 1.0,
                sides: dict | None = None, offset: float = 0.0, material: Material | None = None,
                corner_radius: float = 0.005, from_corners: bool = False):
    """The quasi-static path with contacts that hold or slide (Coulomb, kinetic while sliding), from ε = 0.

    ``material``: the strip's thickness in the theory (the contacts on its surface, the pins of ``corner_radius`` R,
    the tip's round end; ``ContactOffsets``), as a run's own theory has it; without it, the paper's thin theory.

    ``sides``: per-side friction (``{"mu_i_left": 0.1, "mu_i_right": 0.3}``, as ``run``): the whole shell's path
    then, each of its four contacts on its own (a ``WholePath``: ``normal("tip-left")`` etc.).  ``offset``: the
    shell's axis that far (R) to the right of the hole's, as ``run`` places it; the whole shell's path too, its far
    corner open until the shell comes down on it (a ``touch`` event).

    ``until="extract"``: the pull-out's path instead, the shell lifted out of the hole's round cavity (of
    ``cavity_radius`` R) by a hook at its middle, from its rest in the cavity (``eps_max`` unused); with
    ``from_corners``, from its rest on the corners (``theory.quasistatic.corner_rest``), where their friction holds it.

    Returns
    -------
    QuasiStaticPath
        ``eps``, ``force`` (F_y R²/B, both tips; arrays of shape (points,) or fewer where the path
        stopped, see ``status``), ``states`` (η_i, η_e, the tip's x and the corner's s_c, each
        contact's state) and ``events`` (slip, stick, snap with their ε); ``to_dict()`` for JSON.
    ExtractionPath
        with ``until="extract"``: ``travel`` (the hook's, R), ``force`` (its pull, F_y R²/B, up on the shell),
        ``peak``, ``states``, ``events``, ``status`` (released, snapped, held, not_modelled) and ``summary()``.
    """
    from .scenario.friction import SIDE_OVERRIDES
    from .scenario.shell import validate_eps_max
    from .theory.quasistatic import follow_quasistatic

    unknown = sorted(set(sides or {}) - set(SIDE_OVERRIDES))
    if unknown:
        raise InputError("sides", unknown[0], f"keys among {', '.join(SIDE_OVERRIDES)}")
    opening, friction = _opening(phi, psi), Friction(mu_i, mu_e, kinetic_ratio, **(sides or {}))
    if until not in ("eps_max", "extract"):
        raise InputError("until", until, "'eps_max' or 'extract'")
    points = _theory_points(points, required=False)
    offset = _theory_offset(offset, opening)
    if until == "extract":
        return _extraction_path(opening, friction, offset=offset, material=material, sides=sides, points=points,
                                cavity_radius=cavity_radius, from_corners=from_corners)
    if from_corners is not False:
        raise InputError("from_corners", from_corners, "False unless until='extract'")
    validate_eps_max(eps_max, opening)
    offsets = _contact_offsets(material, corner_radius)
    if offset or not friction.symmetric:
        from .theory.quasistatic.whole import follow_whole

        return follow_whole(opening, friction, eps_max, points=points or 61, offset=offset, offsets=offsets)
    return follow_quasistatic(opening, friction, eps_max, points=points or 61, offsets=offsets)


def run_params(*, phi: Angle | None = None, psi: Angle | None = None, mu_i: float = 0.2, mu_e: float = 0.2,
               kinetic_ratio: float | None = 0.8, eps_max: float | None = None, speed: float | None = None,
               segments: int | None = None, timestep: float | None = None, material: Material | None = None,
               scenario: str = "hole", sides: dict | None = None, offset: float = 0.0, until: str = "eps_max",
               cavity_radius: float | None = None, corner_radius: float = 0.005, length_mm: float | None = None,
               mouth_mm: float | None = None, offset_mm: float | None = None, facets: int | None = None,
               pin_surface: str | None = None, pull: dict | None = None, rest_turn: float = 0.0, level_rest: bool = True):
    """The RunParams of one simulation (what ``run`` uses); every value is validated by its constructor.

    ``scenario="arch"``: the arch on a substrate of friction ``mu_i`` (no ``psi``).  ``sides``: per-side
    friction, e.g. ``{"mu_i_left": 0.1, "mu_i_right": 0.3}``.  ``offset``: the shell's axis that far
    (units of R) to the right of the hole's (or ``offset_mm``).  ``until``: "eps_max" (default), "snap" or
    "extract" (the cavity of ``cavity_radius``, R by default; ``eps_max`` then defaults to the plate's depth).
    ``length_mm`` and ``mouth_mm`` (the shell's half length L and the mouth's half width W, with the
    material's R) instead of ``phi`` and ``psi``, as the command line's ``--length-mm`` and ``--mouth-mm``.
    ``pull``: the hole's friction while the hook pulls (until "extract"), ``{"mu_e": 0.4, "kinetic_ratio": 1.0}``
    (``Friction.pull_mu_e``, ``pull_kinetic_ratio``; either key may be left out: the run's); ``rest_turn``: the
    rest turned that far (rad) about the cavity's centre before the hook pulls, from level (``Scenario.level_rest``).
    """
    from .scenario import SETUPS, arch_scenario

    _material(material)
    phi, psi = _si_geometry(phi, psi, length_mm, mouth_mm, material or Material())
    offset = _si_offset(offset, offset_mm, material or Material())

    if scenario not in SETUPS:
        raise InputError("scenario", scenario, f"one of {', '.join(SETUPS)}")
    if scenario == "arch":
        from .engines.mujoco.numerics import Numerics
        from .params import RunParams

        _refuse_for_arch(psi=psi, offset=offset, until=until, cavity_radius=cavity_radius, sides=sides, mu_e=mu_e,
                         corner_radius=corner_radius, pull=pull, rest_turn=rest_turn, level_rest=level_rest)
        built = arch_scenario(parse_angle_over_pi(phi, "phi"), mu_i, kinetic_ratio=kinetic_ratio, material=material,
                              loading=_loading(eps_max, speed), ends=sides or {})
        return RunParams(built, Numerics(**_numerics(segments, timestep, facets, pin_surface)))
    if psi is None:
        raise InputError("psi", None, "the hole's half opening angle over π, e.g. psi=0.15")
    return _params(_opening(phi, psi), mu_i=mu_i, mu_e=mu_e, kinetic_ratio=kinetic_ratio, eps_max=eps_max,
                   speed=speed, segments=segments, timestep=timestep, material=material, sides=sides or {},
                   offset=offset, until=until, cavity_radius=cavity_radius, corner_radius=corner_radius, facets=facets,
                   pin_surface=pin_surface, pull=pull, rest_turn=rest_turn, level_rest=level_rest)


def arch(*, phi: Angle, mu: float = 0.2):
    """The linear theory of the arch on a substrate of friction ``mu`` (Yoshida & Wada): ``eta_i``, ``mode``
    (inward, outward or held) and the thresholds (``to_dict()``)."""
    from .scenario.friction import validate_friction
    from .theory.arch import predict_arch

    validate_friction("mu", mu)
    from .scenario.scenario import validate_arch_phi

    value = parse_angle_over_pi(phi, "phi")
    validate_arch_phi(value)
    return predict_arch(math.pi * value, mu)


def run(*, phi: Angle | None = None, psi: Angle | None = None, mu_i: float = 0.2, mu_e: float = 0.2,
        kinetic_ratio: float | None = 0.8, eps_max: float | None = None, speed: float | None = None,
        segments: int | None = None, timestep: float | None = None, material: Material | None = None,
        out: str | Path | None = None, mcap: str | Path | bool | None = None, frame_interval: float = 0.1,
        scenario: str = "hole", sides: dict | None = None, offset: float = 0.0, until: str = "eps_max",
        cavity_radius: float | None = None, corner_radius: float = 0.005, length_mm: float | None = None,
        mouth_mm: float | None = None, offset_mm: float | None = None, movie: bool = False,
        facets: int | None = None, pin_surface: str | None = None, pull: dict | None = None,
        rest_turn: float = 0.0, level_rest: bool = True) -> RunResult:
    """Simulate one indentation in MuJoCo, classify its mode and put the theory beside it.

    Parameters
    ----------
    phi, psi : float or str
        Half opening angles over π, or with a unit.
    mu_i, mu_e : float
        Static friction at the indenter and the corners; ``kinetic_ratio`` (0, 1] while sliding, None for none.
    eps_max : float, optional
        Largest indentation Δ_y/R (below the tips' height; default 0.3, or the plate's depth with ``until``).
    speed, segments, timestep, facets, pin_surface : optional
        Numerics, converged at their defaults (benchmarks/convergence.py).  ``facets``: capsules along each link's
        arc, odd (3), which the indenter and the wall meet; ``pin_surface``: what the pins meet, ``"arc"`` (each
        link's arc as a mesh, the default) or ``"facets"`` (``Numerics.pin_surface``).
    material : Material, optional
        The strip in SI (default: the paper's PETG strip).
    out : path, optional
        Also write summary.json, curve.csv, force.png and shapes.png into this folder.
    mcap : path or bool, optional
        Also log the run to this MCAP file for Foxglove; ``True``: ``out``'s run.mcap; None or False: no MCAP.
    movie : bool
        Also write ``out``'s run.gif: the shell over the hole and the force curve beside it.
    scenario : str
        ``"hole"`` (default) or ``"arch"`` (the arch on a substrate of friction ``mu_i``; no ``psi``).
    sides : dict, optional
        Per-side friction: ``{"mu_i_left": 0.1, "mu_i_right": 0.3}`` (also ``mu_e_left``, ``mu_e_right``).
    offset : float
        The shell's axis this far to the right of the hole's, in units of R (a misaligned shell).
    until : str
        ``"eps_max"`` (default); ``"snap"``: push until the shell snaps into the hole's cavity, then let it come
        to rest (``result.to_dict()["insertion"]``); ``"extract"``: that, then pull it out by a hook at its middle.
    cavity_radius, corner_radius : float, optional
        The cavity below the mouth (over R; R by default with ``until``) and the corners' radius (over R).
    pull, rest_turn, level_rest : optional
        The hole's friction while the hook pulls, ``{"mu_e": ..., "kinetic_ratio": ...}``, the rest's turn (rad)
        before it, and whether it is turned from level (``run_params``).

    Returns
    -------
    RunResult
        ``mode``, ``status``, ``message``, ``events``, ``curve`` (``eps``, ``force``, shape (n,); ``curve.to_pandas()``),
        ``theory``; ``to_dict()`` for JSON.  A diverged run is a result with ``success`` False, never an exception.
    """
    from .pipeline import run as run_pipeline

    params = run_params(phi=phi, psi=psi, mu_i=mu_i, mu_e=mu_e, kinetic_ratio=kinetic_ratio, eps_max=eps_max,
                        speed=speed, segments=segments, timestep=timestep, material=material, scenario=scenario,
                        sides=sides, offset=offset, until=until, cavity_radius=cavity_radius,
                        corner_radius=corner_radius, length_mm=length_mm, mouth_mm=mouth_mm, offset_mm=offset_mm,
                        facets=facets, pin_surface=pin_surface, pull=pull, rest_turn=rest_turn, level_rest=level_rest)
    return run_pipeline(params, sinks=_sinks(out, mcap, frame_interval, movie), theory_beside=True)


def sweep(*, phi, psi, mu_i=0.2, mu_e=0.2, db: str | Path, jobs: int = 1, executor: str = "local",
          scheduler: str | None = None, mcap: str | Path | None = None, kinetic_ratio: float | None = 0.8,
          eps_max: float | None = None, speed: float | None = None, segments: int | None = None,
          timestep: float | None = None, material: Material | None = None, sides: dict | None = None,
          offset=None, until: str = "eps_max", cavity_radius: float | None = None, corner_radius: float = 0.005,
          frame_interval: float = 0.1, progress: bool = True, engine: str = "mujoco", facets: int | None = None,
          pin_surface: str | None = None, pull: dict | None = None, rest_turn: float = 0.0, level_rest: bool = True):
    """Run the simulator over a grid into the SQLite database ``db`` (resumed if it exists).

    ``phi``, ``psi``, ``mu_i``, ``mu_e`` are each a number, a sequence, or a spec "START:STOP:COUNT"; so are
    ``sides``' values (per-side friction axes, ``{"mu_i_left": "0.05:0.35:4"}``) and ``offset`` (units of R).
    ``until`` "snap" or "extract": each point pushes to its own plate (no ``eps_max``), into a cavity of
    ``cavity_radius``; ``pull``, ``rest_turn``, ``level_rest``: the pull-out's friction and rest (``run_params``).
    ``mcap``: a folder, one MCAP a point, a frame every ``frame_interval``.  ``progress``: a bar over the points
    (``tqdm.auto``: a widget in a notebook, text on a terminal); False for none.
    ``engine="quasistatic"``: each point is the theory's quasi-static path instead of a simulation (the symmetric
    hole to ``eps_max``; a fraction of a second a point), stored the same way.
    Returns the ``SweepReport`` (plan, outcome, modes); read the points back with ``load_sweep(db)``.
    """
    from .batch.grid import SweepGrid
    from .batch.sweep import execute_sweep

    db = _database(db)
    _material(material)
    axes = {name: _axis(v, name) for name, v in (("phi", phi), ("psi", psi), ("mu_i", mu_i), ("mu_e", mu_e))}
    if executor not in ("local", "dask"):
        raise InputError("executor", executor, "'local' or 'dask'")
    jobs = _integer(jobs)
    if not (isinstance(jobs, int) and jobs >= 1):
        raise InputError("jobs", jobs, "jobs >= 1")
    from .scenario.friction import SIDE_OVERRIDES

    if until != "eps_max" and eps_max is not None:
        raise InputError("eps_max", eps_max, "None with until in a sweep (each point pushes to its own plate)")
    unknown = sorted(set(sides or {}) - set(SIDE_OVERRIDES))
    if unknown:
        raise InputError("sides", unknown[0], f"keys among {', '.join(SIDE_OVERRIDES)}")
    # The template's opening is replaced at every point; it only has to admit eps_max.
    template = _params(Opening.from_over_pi(0.99, 0.01, warn=False), mu_i=axes["mu_i"][0], mu_e=axes["mu_e"][0],
                       kinetic_ratio=kinetic_ratio, eps_max=0.3 if eps_max is None else eps_max, speed=speed,
                       segments=segments, timestep=timestep, material=material, until=until,
                       cavity_radius=cavity_radius, corner_radius=corner_radius, facets=facets, pin_surface=pin_surface,
                       pull=pull, rest_turn=rest_turn, level_rest=level_rest).with_changes(engine=engine)
    asymmetry = _friction_axes(axes, sides)
    if offset is not None:
        asymmetry += (("offset", _axis(offset, "offset")),)
    if not (isinstance(frame_interval, (int, float)) and frame_interval > 0):
        raise InputError("frame_interval", frame_interval, "frame_interval > 0")
    from .batch.sweep import check_engine

    check_engine(engine, asymmetry=[name for name, _ in asymmetry], mcap=mcap)
    grid = SweepGrid(axes["phi"], axes["psi"], axes["mu_i"], axes["mu_e"], template, asymmetry)
    bar: dict = {}

    def on_plan(plan) -> None:
        if progress and plan.tasks:
            from tqdm.auto import tqdm

            tqdm.monitor_interval = 0   # no monitor thread (a thread alive keeps Beside from forking)
            bar["bar"] = tqdm(total=len(plan.tasks), desc="mjsnap.sweep", unit="pt")

    def on_point(_) -> None:
        if "bar" in bar:
            bar["bar"].update(1)

    try:
        return execute_sweep(grid, Path(db), jobs=jobs, executor=executor, scheduler=scheduler,
                             mcap=None if mcap is None else Path(mcap), frame_interval=frame_interval,
                             on_plan=on_plan, on_point=on_point)
    finally:
        if "bar" in bar:
            bar["bar"].close()


def load_sweep(db: str | Path, *, options: str | None = None) -> SweepResults:
    """The finished points of a sweep database (the only option set, or ``options``: an id or its prefix)."""
    from .io.sweepdb import choose_option_set, open_existing, results

    db = _database(db)
    connection = open_existing(db)
    try:
        chosen = choose_option_set(connection, db, options)
        return SweepResults(tuple(results(connection, chosen.id)), chosen.id, chosen.options)
    finally:
        connection.close()


def compare(results: "SweepResults | Sequence[RunResult] | str | Path", *, near: float = 0.02,
            options: str | None = None) -> Comparison:
    """Simulated modes against the paper's rule, the extended rule and the elastica.

    ``results``: RunResults, a SweepResults, or a sweep database's path.  ``near`` is the
    distance (in the (Ψ/π, Φ/π) plane) within which a point counts as near a linear boundary.
    """
    from .analysis.compare import compare as compare_results

    if not (isinstance(near, (int, float)) and math.isfinite(near) and 0 <= near < 0.5):
        raise InputError("near", near, "0 <= near < 0.5 (a distance in the (Ψ/π, Φ/π) plane)")
    from .analysis.result import RunResult

    if isinstance(results, (str, Path)):
        results = load_sweep(results, options=options)
    if isinstance(results, SweepResults):
        results = results.results
    listed = list(results) if hasattr(results, "__iter__") and not isinstance(results, bytes) else None
    if listed is None or not all(isinstance(r, RunResult) for r in listed):
        raise InputError("results", type(results).__name__, "RunResults (a list), a SweepResults, or a sweep "
                                                            "database's path")
    return compare_results(listed, near)
