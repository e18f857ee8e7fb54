"""The strip's damping (``Numerics.bending_damping``): a Kelvin–Voigt strip, M = B(κ − κ₀ + β κ̇), so every hinge's
damping is β times its stiffness and the discretised strip is the same strip at every N (issue 24, part 2).

The joints' damping it replaced was one value per hinge, so doubling N halved the strip's damping (β = c ΔS/B).  At
(Ψ̃, Φ̃) = (0.35, 0.6), μ_e 0.1, the insertion's tips then chattered on the indenter, a friction-driven vibration of
period 0.38 time units whose force swings 50-fold at a constant penetration (6e-5 R), while the corners slide in:
records with a tip at zero force (2.5 % at N = 48, 17.5 % at 2N), a load cell's band within a record of 1.4-2.3 × F,
and the smoothed peak 0.933 of the path at 2N against 0.976 at N = 48 (speed 0.0075).  The vibration stops above a
threshold in the damping (at N = 48 a hinge damping of 0.03-0.05 against the old 0.02; twice that at 2N), not in
proportion to it, as a self-excited vibration does.  References: the quasi-static path (the tips carry load all the
way), and the same run at 2N."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import ContactKind, Friction, Opening

WINDOW = (0.03, 0.11)   # around the insertion's peak (the path's at ε 0.073), where the tips chattered


def insertion(numerics: Numerics):
    params = RunParams.of(Opening.from_over_pi(0.6, 0.35), friction=Friction(0.2, 0.1, None), until="snap",
                          numerics=numerics).to_plate()
    return run(params)


def tips_unloaded(result) -> float:
    """The fraction of records in WINDOW with a tip at zero normal force (the path has both loaded there)."""
    curve = result.curve
    inside = (curve.eps >= WINDOW[0]) & (curve.eps < WINDOW[1])
    tips = [k for k, role in enumerate(curve.roles) if role.kind is ContactKind.TIP]
    return float(np.mean(curve.normal_force[inside][:, tips] <= 0))


@pytest.fixture(scope="module")
def shipped_and_fine():
    shipped = Numerics()
    return insertion(shipped), insertion(dataclasses.replace(shipped, segments=2 * shipped.segments))


def test_the_tips_keep_their_contact_and_the_peak_does_not_move_with_n(shipped_and_fine):
    """Measured: no tip record at zero force at N = 48 or 96; smoothed peaks 1.000 and 0.999 of the path's (the largest
    records 1.034 and 1.024: the ringing)."""
    for result in shipped_and_fine:
        assert result.theory.insertion["end"] == "indenter_lost"
        assert tips_unloaded(result) < 0.01
        assert result.to_dict()["insertion"]["smoothed_peak_force"] == pytest.approx(
            result.theory.insertion["peak_force"], rel=0.05)
    coarse, fine = (r.to_dict()["insertion"]["smoothed_peak_force"] for r in shipped_and_fine)
    assert fine == pytest.approx(coarse, rel=0.03)


def test_each_hinges_damping_is_beta_times_its_stiffness_at_every_n(shipped_and_fine):
    """The compiled models (MuJoCo's own reading of the MJCF): β at every hinge, the root joints at ``damping``."""
    import mujoco

    from mjsnap.engines.mujoco.build import build_mjcf

    for result in shipped_and_fine:
        numerics = result.params.numerics
        model = mujoco.MjModel.from_xml_string(build_mjcf(result.params))
        hinges = [j for j in range(model.njnt) if mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j).startswith("hinge")]
        dofs = model.jnt_dofadr[hinges]
        assert np.allclose(model.dof_damping[dofs] / model.jnt_stiffness[hinges], numerics.bending_damping, rtol=1e-9)
        assert len(hinges) == numerics.segments - 1


def test_with_one_damping_per_hinge_the_fine_chain_chatters():
    """The explanation itself: the old per-hinge damping (0.02 at every hinge, ``bending_damping=None``) at 2N, half
    the strip's damping of N = 48's, with the pins on the facets (as when β was chosen), leaves the tips unloaded in
    over 5 % of the records (measured 17 % at speed 0.0075) and the smoothed peak more than 3 % below the path
    (0.933).  On the arc meshes, with the pins handed on smoothly (``engines.mujoco.pins``), the same chain chatters
    too (measured: 5 % of the records, the smoothed peak 0.965 of the path), where β holds it (the test above: none,
    0.995): the friction-driven vibration of the tips that β was chosen to stop (``Numerics.bending_damping``)."""
    fine = dataclasses.replace(Numerics(), segments=96, bending_damping=None, pin_surface="facets")
    result = insertion(fine)
    assert tips_unloaded(result) > 0.05
    assert result.to_dict()["insertion"]["smoothed_peak_force"] < 0.97 * result.theory.insertion["peak_force"]
    assert tips_unloaded(insertion(dataclasses.replace(fine, pin_surface="arc"))) > 0.01


@pytest.mark.parametrize("value", [-0.001, float("nan"), float("inf"), "0.004", True])
def test_a_bad_strip_damping_is_refused_naming_it(value):
    """Validated at the boundary: one InputError naming ``bending_damping`` and its allowed range (None is the
    records' old per-hinge damping, and allowed)."""
    from mjsnap.errors import InputError

    with pytest.raises(InputError, match="^bending_damping") as caught:
        Numerics(bending_damping=value)
    assert ">= 0" in str(caught.value)
    assert Numerics(bending_damping=None).bending_damping is None
