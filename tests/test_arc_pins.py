"""The pins on the links' arc meshes (``Numerics.pin_surface`` "arc"): what MuJoCo's collision gives a pin that
slides across a joint, against the natural arc it stands for."""

import math

import mujoco
import numpy as np
import pytest

from mjsnap.engines.mujoco.build import build_mjcf
from mjsnap.engines.mujoco.layout import ARC_FACES, ModelLayout
from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.params import RunParams
from mjsnap.scenario import Opening


def sweep(surface: str, depth: float, phi: float = 0.6, psi: float = 0.35, span: float = 0.004, points: int = 161):
    """The right pin carried along the unloaded shell at a constant ``depth`` inside its outer surface (the pin's
    centre on a circle about the arc's centre), across the joint past the corner link: per place, each contact's
    depth and its normal's tilt from the radial direction there.  MuJoCo's own collision, at the reset pose."""
    params = RunParams.of(Opening.from_over_pi(phi, psi), numerics=Numerics(pin_surface=surface))
    layout = ModelLayout.of(params)
    model = mujoco.MjModel.from_xml_string(build_mjcf(params))
    data = mujoco.MjData(model)
    pin = model.geom("pin_right").id
    centre = np.array([0.0, math.cos(params.opening.psi)])
    reach = float(np.linalg.norm(model.geom_pos[pin][:2] - centre)) - depth
    joint = float(np.cumsum(layout.link_angles)[layout.corner_link])
    rows = []
    for s in np.linspace(joint - span, joint + span, points):
        model.geom_pos[pin][:2] = centre + reach * np.array([math.sin(s), -math.cos(s)])
        mujoco.mj_forward(model, data)
        rows.append([(-data.contact.dist[i], abs(math.remainder(
            math.atan2(data.contact.frame[i][0], -data.contact.frame[i][1]) - s + math.pi, 2 * math.pi)))
            for i in range(data.ncon) if data.contact.geom[i][0] == pin])
    return layout, rows


@pytest.mark.parametrize("depth", [1e-6, 1e-7])
def test_a_pin_on_the_arc_keeps_its_depth_and_the_arcs_normal_but_at_a_joint(depth):
    """On the arc meshes the deepest contact stays at the pin's depth within the faces' sag (h/ARC_FACES)²/8, and
    away from the joint every normal is the arc's within half a face's angle (measured 1.4e-4 rad; the facets'
    chords swing the depth by their sag, 3-7e-5 here, and their normals by 0.087 rad).  Within sqrt(2 r d) of the
    joint (r the pin's radius) the pin also touches the next mesh's end, whose contact is tilted back by up to
    sqrt(2 d / r): the hand-over that is left, once a link instead of once a facet (measured 0.015 rad at d = 1e-6)."""
    layout, rows = sweep("arc", depth, points=321)
    h, pin = max(layout.link_angles), next(p.radius for p in layout.primitives if p.name == "pin_right")
    places = np.linspace(-0.004, 0.004, 321)
    assert all(rows)
    deepest = np.array([max(d for d, _ in r) for r in rows])
    assert np.abs(deepest - depth).max() <= (h / ARC_FACES) ** 2 / 8 + 1e-9
    reach = math.sqrt(2 * pin * depth)
    far = [t for x, r in zip(places, rows) if abs(x) > 1.5 * reach for _, t in r]
    assert max(far) <= 0.5 * h / ARC_FACES
    assert max(t for r in rows for _, t in r) <= math.sqrt(2 * depth / pin)
    assert all(len(r) == 1 for x, r in zip(places, rows) if abs(x) > 1.5 * reach)
    _, facets = sweep("facets", depth, points=321)
    assert max(t for r in facets for _, t in r) > 100 * h / ARC_FACES


def test_twice_the_faces_leave_a_sliding_corners_force_where_it_was(monkeypatch):
    """``ARC_FACES`` converged: at the folding point (0.35, 0.9), μ 0.2, thin, where the corners slide inward over
    the whole window, 512 faces a link move F by under 0.5 % in every record of ε ∈ [0.05, 0.3] and 0.01 % in the
    median (measured 0.15 % and 0.003 %; at 128, 256 and 512 faces the insertion's smoothed peak at (0.35, 0.6) and
    the slow folding figures agree to the digits printed, benchmarks/README.md)."""
    import mjsnap.engines.mujoco.layout as layout_module
    from mjsnap.engines.mujoco.loop import simulate
    from mjsnap.scenario import Friction, Material

    params = RunParams.of(Opening.from_over_pi(0.9, 0.35), friction=Friction(0.2, 0.2, None),
                          material=Material(thickness=0.05e-3))
    shipped = simulate(params).curve
    monkeypatch.setattr(layout_module, "ARC_FACES", 2 * ARC_FACES)
    finer = simulate(params).curve
    n = min(len(shipped.eps), len(finer.eps))
    window = (shipped.eps[:n] >= 0.05) & (shipped.eps[:n] <= 0.3)
    moved = np.abs(shipped.force[:n][window] / finer.force[:n][window] - 1)
    assert moved.max() < 0.005 and np.median(moved) < 1e-4


@pytest.mark.parametrize("value", ["mesh", "", None, 3])
def test_a_bad_pin_surface_is_refused_naming_it_and_the_choices(value):
    """Validated at the boundary, from Python too: one InputError naming ``pin_surface``, the value and the two
    surfaces (the command line's ``--pin-surface`` is argparse's choice, tests/test_bad_input.py)."""
    import mjsnap

    with pytest.raises(mjsnap.InputError, match="^pin_surface") as caught:
        Numerics(pin_surface=value)
    assert "'arc' or 'facets'" in str(caught.value)
    with pytest.raises(mjsnap.InputError, match="^pin_surface"):
        mjsnap.run_params(phi=0.75, psi=0.15, pin_surface="mesh")
