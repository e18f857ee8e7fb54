"""Sweep grids: axis specs parsed at the boundary, and the points of a sweep.

An axis is ``START:STOP:COUNT`` (COUNT values from START to STOP inclusive) or a
comma list.  Angles are over π, as everywhere in mjsnap.  A point's key hashes
every parameter of its run and the versions that produced it, so changing any run
option, or the simulator, makes new points instead of mixing old results in.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
from dataclasses import dataclass, replace

import numpy as np

from ..errors import InputError
from ..params import RunParams
from ..scenario import Friction, Opening
from ..scenario.scenario import max_offset

#: The most points a sweep takes.  At about 1.5 s a run on 2 cores that is a day of computing; a bigger grid
#: is almost surely a typo (planning 1e7 points took 90 s and 2.9 GB before any run), and it can be split.
MAX_POINTS = 100_000
_SPEC_HELP = "START:STOP:COUNT with START < STOP and an integer COUNT >= 1, or a comma list of numbers"


def parse_axis(text: str, parameter: str) -> tuple[float, ...]:
    """The values of one axis; InputError naming ``parameter`` if ``text`` is not a valid spec."""
    text = str(text).strip()
    try:
        if ":" in text:
            start, stop, count = text.split(":")
            start, stop, count = float(start), float(stop), int(count)
        else:
            values = tuple(float(item) for item in text.split(","))
    except ValueError:
        raise InputError(parameter, text, _SPEC_HELP) from None
    if ":" in text:
        if count > MAX_POINTS:   # counted before anything is built
            raise InputError(parameter, text, f"COUNT <= {MAX_POINTS} (a sweep takes at most {MAX_POINTS} points)")
        try:
            values = _linspace(start, stop, count)
        except ValueError:
            raise InputError(parameter, text, _SPEC_HELP) from None
    if not values or not all(math.isfinite(v) for v in values):
        raise InputError(parameter, text, _SPEC_HELP + ", all finite")
    return tuple(dict.fromkeys(values))  # a repeated value is one point


def _linspace(start: float, stop: float, count: int) -> tuple[float, ...]:
    if count < 1 or (count > 1 and not start < stop):
        raise ValueError
    # Rounded to 12 digits so that 0.55:0.9:8 gives 0.6 rather than 0.6000000000000001.  Ends near the
    # float limit overflow to inf, which parse_axis then refuses: no warning needed on the way.
    with np.errstate(over="ignore", invalid="ignore"):
        return tuple(float(round(v, 12)) if np.isfinite(v) else float(v) for v in np.linspace(start, stop, count))


@dataclass(frozen=True)
class SweepGrid:
    """The axes of a sweep over (Φ̃, Ψ̃, μ_i, μ_e); every other run option comes from ``template``.

    ``asymmetry``: optional axes that break the mirror symmetry, ((name, values), ...) with names among
    ``mu_i_left``, ``mu_i_right``, ``mu_e_left``, ``mu_e_right`` (per-side friction) and ``offset`` (the
    shell's axis off the hole's, units of R), to map asymmetric outcomes over (offset, Δμ).
    """

    phi: tuple[float, ...]
    psi: tuple[float, ...]
    mu_i: tuple[float, ...]
    mu_e: tuple[float, ...]
    template: RunParams
    asymmetry: tuple[tuple[str, tuple[float, ...]], ...] = ()

    def __post_init__(self) -> None:
        lengths = [len(self.phi), len(self.psi), len(self.mu_i), len(self.mu_e)] + [len(v) for _, v in self.asymmetry]
        count = math.prod(lengths)
        if count > MAX_POINTS:
            raise InputError("grid", f"{' x '.join(map(str, lengths))} = {count} points",
                             f"at most {MAX_POINTS} points in one sweep (split it into several databases, "
                             "or use fewer values per axis)")
        for value in self.phi:
            if not 0.0 < value < 1.0:
                raise InputError("phi", value, "0 < phi < 1 (Φ/π; the shell must be an open arc)")
        for value in self.psi:
            if not 0.0 < value < 1.0:
                raise InputError("psi", value, "0 < psi < 1 (Ψ/π)")

    def points(self) -> tuple[tuple[RunParams, ...], tuple[str, ...]]:
        """The runs of the grid, and a note for each combination skipped (Φ̃ ≤ Ψ̃, or ε_max ≥ the tip height).

        Raises InputError for a friction value out of range: that is the user's, not the grid's.
        """
        base = self.template
        runs, skipped = [], []
        names = [name for name, _ in self.asymmetry]
        for mu_i, mu_e, *extra in itertools.product(self.mu_i, self.mu_e, *(v for _, v in self.asymmetry)):
            extra = dict(zip(names, extra))
            offset = extra.pop("offset", 0.0)
            friction = replace(base.friction, mu_i=mu_i, mu_e=mu_e, **extra)   # the template's kinetic and pull-out kept
            for psi, phi in itertools.product(self.psi, self.phi):   # friction outermost, then Ψ̃, then Φ̃
                until_snap = base.scenario.until != "eps_max"
                reason = _skip_reason(phi, psi, None if until_snap else base.loading.eps_max)
                if reason:
                    skipped.append(f"phi = {phi:g}, psi = {psi:g}: {reason}")
                    continue
                opening = Opening.from_over_pi(phi, psi, warn=False)  # the CLI warns once per axis
                if offset:   # its bound depends on the geometry: a point beyond it is skipped and listed
                    bound = max_offset(opening, base.material.half_thickness + base.scenario.corner_radius)
                    if not abs(offset) < bound:
                        skipped.append(f"phi = {phi:g}, psi = {psi:g}, offset = {offset:g}: needs |offset| < "
                                       f"{bound:.4g} (both corners under the shell)")
                        continue
                if until_snap:   # each point pushes as deep as its plate lets the indenter
                    runs.append(_to_plate(base, opening, friction, offset))
                else:
                    runs.append(base.with_changes(opening=opening, friction=friction, offset=offset))
        return tuple(runs), tuple(dict.fromkeys(skipped))


def _to_plate(base: RunParams, opening: Opening, friction: Friction, offset: float) -> RunParams:
    """A run until the snap at ``opening``: its eps_max is its own plate depth (``Scenario.plate_eps``)."""
    # the template's eps_max may lie above this point's tips: any valid depth will do until to_plate sets it
    shallow = replace(base.loading, eps_max=1e-9)
    return base.with_changes(opening=opening, friction=friction, offset=offset, loading=shallow).to_plate()


def _skip_reason(phi: float, psi: float, eps_max: float | None) -> str | None:
    if not psi < phi:
        return "needs psi < phi (the shell must span the mouth)"
    height = Opening.from_over_pi(phi, psi, warn=False).tip_height
    if eps_max is not None and eps_max >= height:
        return f"eps_max = {eps_max:g} reaches the tip height {height:.3g}"
    return None


def options_record(params: RunParams, versions: dict) -> dict:
    """Everything about a run except its grid coordinates: what must match for results to be comparable."""
    record = params.to_dict()
    for key in ("phi", "psi", "phi_rad", "psi_rad", "half_length_L", "mouth_half_width_W"):
        record.pop(key)
    record["friction"] = {"kinetic_ratio": record["friction"]["kinetic_ratio"]}
    # the offset is a coordinate of the point (an asymmetry axis), as the per-side friction is; the indenter's
    # reach follows the shell's Φ (FlatIndenter.reach_for), a coordinate too
    record["obstacles"] = [{k: v for k, v in o.items() if k not in ("offset", "reach")} for o in record["obstacles"]]
    if params.scenario.until != "eps_max":   # a run until the snap goes to its own plate depth: per point
        record["loading"] = {**record["loading"], "eps_max": None}
    record["versions"] = {k: versions[k] for k in ("mjsnap", "mujoco")}
    return record


def _digest(record: dict) -> str:
    return hashlib.sha256(json.dumps(record, sort_keys=True).encode()).hexdigest()[:16]


def options_id(params: RunParams, versions: dict) -> str:
    return _digest(options_record(params, versions))


def point_key(params: RunParams, versions: dict) -> str:
    """A stable id of one run: its full parameters and the versions of mjsnap and MuJoCo."""
    return _digest({"params": params.to_dict(), "versions": {k: versions[k] for k in ("mjsnap", "mujoco")}})
