"""The column dictionary: name, unit and meaning of every column mjsnap writes to CSV.

Each CSV gets a sidecar ``NAME.columns.json`` (``write_dictionary``) so a pandas or xarray
user knows what a number is without reading the code.  The model's units are R (the
shell's natural radius) for lengths and B/R² for forces (B the bending stiffness); ``1`` is
dimensionless and an empty unit marks text.  Angles are over π, as in the paper.
"""

from __future__ import annotations

import re
from pathlib import Path

from .files import is_stream, write_json

#: Exact column names: (unit, meaning).
COLUMNS: dict[str, tuple[str, str]] = {
    "key": ("", "the point's id: a hash of every run parameter and the software versions"),
    "options_id": ("", "the option set (every run option but the grid coordinates) the point belongs to"),
    "phi": ("π rad", "shell half opening angle Φ/π"),
    "psi": ("π rad", "hole half opening angle Ψ/π"),
    "mu_i": ("1", "static friction coefficient at the indenter"),
    "mu_e": ("1", "static friction coefficient at the hole corners"),
    "mode": ("", "simulated mode: folding, pinning, unfolding or edge-outward (empty: the run diverged)"),
    "status": ("", "completed, diverged, snapped_in, squashed, lodged, unsettled or released (the arch off its plate)"),
    "message": ("", "what ended the run"),
    "eps_first_slip": ("1", "ε = Δy/R at the first slip (empty: no slip, or censored)"),
    "first_slip_censored": ("1", "1 where the first slip began before slip detection did (ε ≤ 0.01)"),
    "first_slip_contact": ("", "the contact that slipped first"),
    "first_slip_direction": ("", "its direction: inward or outward"),
    "reverse_corner_slip": ("1", "1 where a corner slid out of the hole"),
    "peak_force": ("B/R²", "largest indenter force F_y R²/B"),
    "peak_force_N": ("N", "largest indenter force"),
    "eps_reached": ("1", "largest indentation ε = Δy/R reached"),
    "tip_left": ("R", "outward displacement of the left tip at the end"),
    "tip_right": ("R", "outward displacement of the right tip at the end"),
    "linear_mode": ("", "the paper's rule on the linear theory"),
    "linear_slip": ("", "the linear theory's first slip (empty: none)"),
    "eta_i": ("1", "linear theory: friction ratio needed at the tips, η_i = k_x/k_y"),
    "eta_e": ("1", "linear theory: friction ratio needed at the corners, η_e"),
    "force_slope": ("B/R²", "linear theory: dF/dε, F in units of B/R²"),
    "elastica_slip": ("", "the nonlinear elastica's first slip up to eps_max (empty: none)"),
    "elastica_eps_first_slip": ("1", "ε at the elastica's first slip"),
    "elastica_status": ("", "whether the elastica could be followed to eps_max"),
    "wall_s": ("s", "wall time of the run"),
    "engine": ("", "what computed the point: mujoco (the simulation) or quasistatic (the theory's path)"),
    "segments": ("1", "capsules in the chain"),
    "timestep": ("√(ρA R⁴/B)", "MuJoCo time step"),
    "speed": ("R/√(ρA R⁴/B)", "indenter speed"),
    "eps_max": ("1", "indentation at which the run stops"),
    "sample": ("1", "index of the sample along the point's curve"),
    "offset": ("R", "the shell's axis to the right of the hole's (0: aligned)"),
    "mu_i_left": ("1", "static friction at the left tip"),
    "mu_i_right": ("1", "static friction at the right tip"),
    "mu_e_left": ("1", "static friction at the left corner"),
    "mu_e_right": ("1", "static friction at the right corner"),
    "outcome_tip_left": ("", "the left tip: inward, outward (its first slip) or held"),
    "outcome_tip_right": ("", "the right tip: inward, outward or held"),
    "outcome_corner_left": ("", "the left corner: in (into the hole), out or held"),
    "outcome_corner_right": ("", "the right corner: in, out or held"),
    "outcome_rotation_deg": ("deg", "rotation of the chord between the shell's corner points, first to last shape"),
    "outcome_rolling": ("1", "1 where the shell turned as a whole (rotation above 1°)"),
    "outcome_asymmetric": ("1", "1 where one tip slid and the other held"),
    "eps": ("1", "indentation ε = Δy/R"),
    "displacement_mm": ("mm", "indentation Δy"),
    "force": ("B/R²", "indenter force F_y R²/B: the load cell's mean over the record interval"),
    "force_N": ("N", "indenter force F_y"),
    "force_min": ("B/R²", "smallest indenter force over the record interval"),
    "force_max": ("B/R²", "largest indenter force over the record interval"),
    "tip_left_x": ("R", "left tip position, x (the hole's axis is x = 0)"),
    "tip_left_y": ("R", "left tip position, y (the corners are at y = 0)"),
    "tip_right_x": ("R", "right tip position, x"),
    "tip_right_y": ("R", "right tip position, y"),
    "insertion_peak_force": ("B/R²", "the largest indenter force on the way in"),
    "insertion_peak_eps": ("1", "ε = Δy/R where the insertion force peaked"),
    "insertion_work": ("B/R", "the indenter's work on the shell over the whole push (and its withdrawal)"),
    "snap_eps": ("1", "ε = Δy/R at which the shell snapped in (empty: it did not)"),
    "insertion_smoothed_peak_force": ("B/R²", "the insertion force's peak, averaged over 0.02 in ε (its ringing "
                                      "out)"),
    "extraction_peak_force": ("B/R²", "the largest pull on the hook on the way out"),
    "extraction_smoothed_peak_force": ("B/R²", "the pull's peak under a Hann window of 0.1 R of the hook's travel "
                                       "(its ringing out)"),
    "extraction_peak_travel": ("R", "the hook's travel where the smoothed pull peaked"),
    "extraction_settled_tilt": ("R", "the right tip's height less the left's at rest after the snap-in, before any turn"),
    "extraction_rest_tilt": ("R", "the right tip's height less the left's where the hook took hold (0: level, "
                             "as the run turns it unless told otherwise)"),
    "theory_insertion_peak_force": ("B/R²", "the quasi-static path's insertion peak (theory.insertion)"),
    "theory_extraction_peak_force": ("B/R²", "the pull-out's quasi-static path's peak (theory.extraction)"),
    "theory_extraction_ratio": ("1", "the two paths' extraction peak over their insertion peak"),
    "extraction_rest": ("", "where the shell rested when the hook took hold: cavity (on its bottom) or corners (squeezed "
                        "between them, its tips caught on them)"),
    "theory_rest_extraction_peak_force": ("B/R²", "the pull-out path's peak from that rest, under the simulated smoothed "
                                          "peak's filter (theory.extraction or its from_corners): the number the "
                                          "simulated smoothed peak compares with"),
    "theory_lock_peak_force": ("B/R²", "the pull a tip left behind at the path's snap locks at, its peak "
                               "(theory.extraction.lock): what a slow pull-out that jams compares with"),
    "theory_lock_delay": ("R", "the hook's travel from the pull-out path's snap to where a sliding tip left behind can "
                          "stop (theory.extraction.lock): a slow pull may lock where it is 0.1 R or less"),
    "extraction_work": ("B/R", "the hook's work on the shell over the pull-out"),
    "extracted": ("1", "1 where the whole shell came out of the hole, 0 where it did not: held by the hole, or free "
                  "of it but hanging through the mouth at the hook's travel limit (summary.json's extraction.free_since)"),
    "extraction_ratio": ("1", "the extraction's smoothed peak force over the insertion's"),
    "hook_travel": ("R", "how far the hook at the shell's middle has risen since it took hold"),
    "hook_force": ("B/R²", "the hook's pull on the shell, up: the load cell's mean over the record interval"),
}

#: Per-contact columns ``<quantity>_<contact>``: (unit, meaning, with {contact}).
PER_CONTACT: dict[str, tuple[str, str]] = {
    "ratio": ("1", "F_t/(μ F_n) at the {contact}: ±1 is the static friction cone (empty: no contact, or μ = 0)"),
    "normal": ("B/R²", "normal force at the {contact}"),
    "tangential": ("B/R²", "tangential force at the {contact}, by the contact's tangent convention"),
    "velocity": ("R/√(ρA R⁴/B)", "tangential slip velocity at the {contact}"),
    "arclength": ("R", "arclength s of the contact point on the shell, from its middle, at the {contact}"),
    "slip": ("1", "1 while the {contact} slides"),
}
_PER_CONTACT = re.compile(rf"^({'|'.join(PER_CONTACT)})_(\w+)$")


def describe(name: str) -> tuple[str, str]:
    """(unit, meaning) of a column; KeyError for a column nobody described (a test keeps this from shipping)."""
    if name in COLUMNS:
        return COLUMNS[name]
    match = _PER_CONTACT.match(name)
    if match is None:
        raise KeyError(name)
    unit, meaning = PER_CONTACT[match.group(1)]
    return unit, meaning.format(contact=match.group(2).replace("_", " "))


def dictionary(names, *, title: str) -> dict:
    return {"title": title,
            "conventions": "angles over π, as in the paper; lengths in units of R (the shell's natural radius) "
                           "and forces in units of B/R² (B the bending stiffness) unless the unit says N or mm; "
                           "an empty cell is a missing value",
            "columns": [{"name": n, "unit": describe(n)[0], "meaning": describe(n)[1]} for n in names]}


def sidecar_path(csv_path: Path) -> Path:
    csv_path = Path(csv_path)
    return csv_path.with_name(csv_path.stem + ".columns.json")


def write_dictionary(csv_path: Path, names, *, title: str) -> list[Path]:
    """Write ``NAME.columns.json`` beside ``NAME.csv``: the list of what was written (nothing beside a FIFO or
    a device such as /dev/stdout, whose folder is not the user's)."""
    if is_stream(Path(csv_path)):
        return []
    return [write_json(sidecar_path(csv_path), dictionary(names, title=title))]
