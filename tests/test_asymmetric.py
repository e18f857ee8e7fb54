"""Unequal friction on the two sides (issue 16, part 2).

References: the symmetric run (equal overrides must change nothing), the mirror image of the
set-up (it must mirror every result), and the linear theory: before any slip the pinned shell is
symmetric whatever the friction, so the side whose μ is below |η_i| slips first."""

import math

import numpy as np
import pytest

from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import DisplacementRamp, Friction, Opening
from mjsnap.theory.linear import predict

SHORT = DisplacementRamp(eps_max=0.08)
OPENING = Opening.from_over_pi(0.6, 0.15)     # the paper's unfolding point: η_i = −0.24


def _run(**friction):
    return run(RunParams.of(OPENING, loading=SHORT, friction=Friction(**friction)))


def test_equal_sides_reproduce_the_symmetric_run_exactly():
    plain = _run(mu_i=0.2, mu_e=0.2)
    sided = _run(mu_i=0.2, mu_e=0.2, mu_i_left=0.2, mu_i_right=0.2, mu_e_left=0.2, mu_e_right=0.2)
    assert np.array_equal(plain.curve.force, sided.curve.force)
    assert np.array_equal(plain.curve.vertices, sided.curve.vertices)
    assert plain.events == sided.events and plain.mode == sided.mode


@pytest.fixture(scope="module")
def unequal():
    """μ_i 0.1 on the left and 0.3 on the right, corners held; and its mirror image."""
    return (_run(mu_i=0.2, mu_e=10.0, mu_i_left=0.1, mu_i_right=0.3),
            _run(mu_i=0.2, mu_e=10.0, mu_i_left=0.3, mu_i_right=0.1))


def test_the_low_friction_tip_slips_first_as_the_linear_theory_says(unequal):
    result, _ = unequal
    eta_i = predict(OPENING.psi, OPENING.phi, 0.2, 0.2).eta_i
    assert 0.1 < abs(eta_i) < 0.3     # the theory: the left tip's cone is exceeded, the right one's is not
    assert result.first_event.contact == "tip-left" and result.first_event.direction == "outward"
    sides = result.sides
    assert sides["tip_left"] == "outward" and sides["asymmetric"] is (sides["tip_right"] == "held")
    assert result.to_dict()["sides"] == sides


def _mirrored(name: str) -> str:
    return name.replace("left", "@").replace("right", "left").replace("@", "right")


def test_the_mirror_image_mirrors_every_result(unequal):
    result, mirror = unequal
    assert [(_mirrored(e.contact), e.direction) for e in result.events][:4] == \
        [(e.contact, e.direction) for e in mirror.events][:4]
    first, mirrored = result.sides, mirror.sides
    for key in ("tip", "corner"):
        assert first[f"{key}_left"] == mirrored[f"{key}_right"] and first[f"{key}_right"] == mirrored[f"{key}_left"]
    assert first["rotation_deg"] == pytest.approx(-mirrored["rotation_deg"], abs=0.01)
    # the shapes mirror in x, and the force is the same
    assert np.allclose(result.curve.vertices[-1][::-1, 0], -mirror.curve.vertices[-1][:, 0], atol=2e-3)
    assert np.allclose(result.curve.force, mirror.curve.force, rtol=0.02, atol=0.02)


def test_a_symmetric_run_does_not_roll():
    result = _run(mu_i=0.2, mu_e=0.2)
    assert "sides" not in result.to_dict()     # symmetric records are as they always were
    assert abs(result.sides["rotation_deg"]) < 0.05 and not result.sides["rolling"]
    assert math.isfinite(result.sides["rotation_deg"])


def test_a_sweep_maps_each_sides_outcome_over_the_tips_friction(tmp_path, capsys):
    """Per-side μ as sweep axes: the exported outcomes follow the linear theory side by side (η_i = −0.24:
    a tip whose μ is below 0.24 slides out, one above holds), and mirror about the diagonal."""
    import csv

    from mjsnap.cli import main

    db = tmp_path / "asym.db"
    assert main(["sweep", "--phi", "0.6", "--psi", "0.15", "--mu-e", "10", "--mu-i-left", "0.1,0.3", "--mu-i-right",
                 "0.1,0.3", "--eps-max", "0.05", "--db", str(db), "--jobs", "1", "--quiet"]) == 0
    assert main(["export", str(db), "--csv", str(tmp_path / "a.csv"), "--quiet"]) == 0
    with open(tmp_path / "a.csv", newline="") as handle:
        rows = {(float(r["mu_i_left"]), float(r["mu_i_right"])): r for r in csv.DictReader(handle)}
    eta_i = predict(OPENING.psi, OPENING.phi, 0.2, 0.2).eta_i
    for (left, right), row in rows.items():
        for side, mu in (("left", left), ("right", right)):
            if mu > abs(eta_i):
                assert row[f"outcome_tip_{side}"] == "held", row
        first = "left" if left < right else "right" if right < left else None
        if first is not None:    # the weaker tip slips first, and alone
            assert row["first_slip_contact"] == f"tip-{first}" and row["outcome_asymmetric"] == "1"
        mirror = rows[(right, left)]
        assert row["outcome_tip_left"] == mirror["outcome_tip_right"]
    assert main(["compare", str(db), "--out", str(tmp_path / "cmp"), "--quiet"]) == 0
    assert (tmp_path / "cmp" / "asymmetry.png").stat().st_size > 10_000


# ----------------------------------------------------------------------------- misalignment (--offset)

def _offset_run(offset: float, eps_max: float = 0.1):
    return run(RunParams.of(OPENING, loading=DisplacementRamp(eps_max=eps_max), offset=offset))


def test_the_pin_placement_by_stadia_meets_the_closed_form_at_the_aligned_corner():
    """The offset's placement (the pin rising until it meets the first capsule grown by its radius) against the
    aligned closed form (one pin radius beyond the link's middle, radially from the arc's centre)."""
    from mjsnap.engines.mujoco.layout import ModelLayout
    from mjsnap.scenario.obstacles import HoleCorners

    for phi, psi in ((0.6, 0.15), (0.75, 0.3), (0.9, 0.1)):
        params = RunParams.of(Opening.from_over_pi(phi, psi))
        layout = ModelLayout.of(params)
        x, y = HoleCorners(params.opening.psi, 0.005).corner(layout)
        assert layout.touch_height(x, 0.005) == pytest.approx(y, abs=1e-12)


def test_offset_zero_is_todays_model_and_key():
    from mjsnap.batch.grid import point_key
    from mjsnap.engines.mujoco.build import build_mjcf
    from mjsnap.io.versions import versions

    aligned, plain = RunParams.of(OPENING, offset=0.0), RunParams.of(OPENING)
    assert build_mjcf(aligned) == build_mjcf(plain)
    assert point_key(aligned, versions()) == point_key(plain, versions())   # old databases stay valid


@pytest.fixture(scope="module")
def misaligned():
    """The shell's axis 0.03 R right of the hole's, and its mirror image."""
    return _offset_run(0.03), _offset_run(-0.03)


def test_only_the_nearer_corner_touches_at_the_start_and_without_penetrating(misaligned):
    result, mirror = misaligned
    slots = {role.name: i for i, role in enumerate(result.params.scenario.roles)}
    # At ε = 0 the nearer pin is at distance 0 from the shell (to 1e-12 R: whether MuJoCo counts it in the first
    # record is round-off), so it touches from the first step of the loading; the far one stays clear.
    early = slice(0, 10)
    assert result.curve.active[1][slots["edge-right"]] and not result.curve.active[early, slots["edge-left"]].any()
    assert mirror.curve.active[1][slots["edge-left"]] and not mirror.curve.active[early, slots["edge-right"]].any()
    # placed exactly: the early contact force on the touching corner is from the loading, not from overlap
    assert result.curve.normal_force[1][slots["edge-right"]] < 0.05 * np.max(result.curve.force)
    assert "sides" in result.to_dict() and result.to_dict()["params"]["obstacles"][1]["offset"] == 0.03


def test_the_mirrored_offset_mirrors_every_result(misaligned):
    result, mirror = misaligned
    first, mirrored = result.sides, mirror.sides
    for key in ("tip", "corner"):
        assert first[f"{key}_left"] == mirrored[f"{key}_right"] and first[f"{key}_right"] == mirrored[f"{key}_left"]
    assert first["rotation_deg"] == pytest.approx(-mirrored["rotation_deg"], abs=0.01)
    assert np.allclose(result.curve.vertices[-1][::-1, 0], -mirror.curve.vertices[-1][:, 0], atol=2e-3)
    assert np.allclose(result.curve.vertices[-1][::-1, 1], mirror.curve.vertices[-1][:, 1], atol=2e-3)
    assert np.allclose(result.curve.force, mirror.curve.force, rtol=0.02, atol=0.02)


def test_an_offset_sweep_is_one_option_set_with_the_offset_per_point(tmp_path):
    from mjsnap.batch.grid import SweepGrid, options_id
    from mjsnap.io.versions import versions

    grid = SweepGrid((0.6,), (0.15,), (0.2,), (0.2,), RunParams.of(OPENING), (("offset", (-0.05, 0.0, 0.05)),))
    runs, _ = grid.points()
    assert [r.scenario.offset for r in runs] == [-0.05, 0.0, 0.05]
    assert len({options_id(r, versions()) for r in runs}) == 1


@pytest.mark.parametrize("offset", [0.05, 0.1])
def test_offsets_of_either_sign_mirror_at_the_size_that_did_not(offset):
    """Issue 28, 18: at (0.75, 0.15), ε_max 0.05, offset −0.1 gave pinning and +0.1 folding, and ±0.05 did not mirror
    either (mjsnap 0.3).  With 0.4's contacts they mirror: the same mode, F within 1 % of its peak at every record
    (measured 0.25 % and 0.02 %), and each contact's first slip in each direction on the mirrored contact, at ε within
    0.01 (measured: equal).  Not the whole list of slips: at +0.05 the far corner, which the moving shell meets at
    ε 0.036, bounces off its pin (its normal force 0.26, 0.07, then 0 in one record and 0.016 in the mirrored run's,
    then 0.30), and a corner that loses its contact for a record slips anew when it is met again."""
    point = Opening.from_over_pi(0.75, 0.15)

    def at(x: float):
        return run(RunParams.of(point, loading=DisplacementRamp(eps_max=0.05), offset=x))

    def first_slips(result, mirror: bool = False) -> dict:
        slips = {}
        for e in result.events:
            slips.setdefault((_mirrored(e.contact) if mirror else e.contact, e.direction), e.eps)
        return slips

    right, left = at(offset), at(-offset)
    assert right.mode == left.mode
    n = min(len(right.curve.force), len(left.curve.force))
    assert np.nanmax(np.abs(right.curve.force[:n] - left.curve.force[:n])) < 0.01 * np.nanmax(right.curve.force)
    ours, mirrored = first_slips(right), first_slips(left, mirror=True)
    assert ours.keys() == mirrored.keys()
    assert all(abs(ours[k] - mirrored[k]) < 0.01 for k in ours)
