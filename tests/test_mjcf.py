"""The MJCF generator: deterministic text, and a reset state that is exactly the stress-free arc."""

import math

import mujoco
import numpy as np
import pytest

from mjsnap.engines.mujoco.build import build_mjcf
from mjsnap.engines.mujoco.layout import ModelLayout
from mjsnap.engines.mujoco.loop import _ChainIndex, _vertices
from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.errors import InputError
from mjsnap.params import RunParams
from mjsnap.scenario import DisplacementRamp, Friction, Material, Opening


def params(phi=0.75, psi=0.15, **numerics):
    # warn=False: some cases here go outside the paper's range on purpose (Ψ/π = 0.02)
    return RunParams.of(Opening.from_over_pi(phi, psi, warn=False), numerics=Numerics(**numerics))


def compiled(p):
    model = mujoco.MjModel.from_xml_string(build_mjcf(p))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def vertices(model, data, layout):
    chain = [[model.body(layout.link_name(s, k)).id for k in range(layout.segments // 2)] for s in ("l", "r")]
    return _vertices(data, _ChainIndex(chain, float(layout.chords[-1])))


def test_same_parameters_give_the_same_text():
    assert build_mjcf(params()) == build_mjcf(params())
    assert build_mjcf(params()) != build_mjcf(params(phi=0.8))


@pytest.mark.parametrize("phi, psi, segments", [(0.75, 0.15, 40), (0.6, 0.15, 24), (0.9, 0.35, 60)])
def test_reset_pose_is_the_natural_arc(phi, psi, segments):
    p = params(phi, psi, segments=segments)
    layout = ModelLayout.of(p)
    model, data = compiled(p)
    points = vertices(model, data, layout)
    assert points.shape == (segments + 1, 2)
    centre = np.array([0.0, math.cos(p.opening.psi)])
    # every vertex on the unit circle about the arc's centre, in order, about 2Φ/N apart
    assert np.abs(np.linalg.norm(points - centre, axis=1) - 1.0).max() < 1e-9
    angles = np.arctan2(points[:, 0] - centre[0], -(points[:, 1] - centre[1]))
    steps = np.diff(angles)
    nominal = 2 * p.opening.phi / segments
    assert np.all(steps > 0.5 * nominal) and np.all(steps < 2.0 * nominal)
    assert np.allclose(angles, -angles[::-1], atol=1e-12)  # mirror-symmetric
    # tips at (±sin Φ, Y) in the theory's frame
    assert np.allclose(points[-1], [math.sin(p.opening.phi), p.opening.tip_height], atol=1e-9)
    assert np.allclose(points[0], [-math.sin(p.opening.phi), p.opening.tip_height], atol=1e-9)
    # the springs are at rest in the reset pose: zero passive torque
    assert np.abs(data.qfrc_spring).max() < 1e-12


def vertex_angles(p):
    layout = ModelLayout.of(p)
    model, data = compiled(p)
    points = vertices(model, data, layout)
    centre = np.array([0.0, math.cos(p.opening.psi)])
    return model, data, points, np.arctan2(points[:, 0] - centre[0], -(points[:, 1] - centre[1]))


@pytest.mark.parametrize("phi, psi", [(0.75, 0.15), (0.6, 0.12), (0.9, 0.35)])
def test_hinge_stiffness_is_bending_modulus_over_the_arc_it_stands_for(phi, psi):
    """Discrete bending energy B(Δθ)²/(2ΔS): k = B/ΔS, ΔS the mean arc of the two links at a hinge."""
    model, _, _, angles = vertex_angles(params(phi, psi, segments=40))
    arcs = np.diff(angles)                      # link arcs from the left tip to the right tip
    spans = 0.5 * (arcs[1:] + arcs[:-1])        # arc each interior vertex stands for
    names = [f"hinge_l{k}" for k in range(19, 0, -1)] + ["hinge_l0"] + [f"hinge_r{k}" for k in range(1, 20)]
    stiffness = np.array([model.jnt_stiffness[model.joint(n).id] for n in names])
    assert len(names) == 39  # N links, N − 1 bends
    assert np.allclose(stiffness, 1.0 / spans, rtol=1e-9)  # B = R = 1


@pytest.mark.parametrize("phi, psi", [(0.75, 0.15), (0.6, 0.15), (0.9, 0.35), (0.6, 0.02)])
def test_pins_touch_the_outer_surface_at_the_middle_of_a_link_at_the_corner(phi, psi):
    p = params(phi, psi, pin_surface="facets")
    layout = ModelLayout.of(p)
    _, _, points, angles = vertex_angles(p)
    pin = np.array(next(p.centre for p in layout.primitives if p.name == "pin_right"))
    centre = np.array([0.0, math.cos(p.opening.psi)])
    direction = (pin - centre) / np.linalg.norm(pin - centre)
    assert math.atan2(direction[0], -direction[1]) == pytest.approx(p.opening.psi, abs=1e-12)
    # (positions in the XML carry 12 significant digits, so compiled geometry agrees to ~1e-11)
    # the link whose arc holds Ψ has Ψ at its middle; its middle facet, the chord of the natural arc over
    # Ψ ± h/(2 facets), is r + r_pin from the pin centre at the facet's middle
    k = int(np.searchsorted(angles, p.opening.psi)) - 1
    assert 0.5 * (angles[k] + angles[k + 1]) == pytest.approx(p.opening.psi, abs=1e-10)
    half = 0.5 * (angles[k + 1] - angles[k]) / p.numerics.facets
    a, b = (centre + np.array([math.sin(t), -math.cos(t)]) for t in (p.opening.psi - half, p.opening.psi + half))
    foot = a + np.dot(pin - a, b - a) / np.dot(b - a, b - a) * (b - a)
    assert np.linalg.norm(foot - 0.5 * (a + b)) < 1e-10
    assert np.linalg.norm(pin - foot) == pytest.approx(layout.capsule_radius + p.scenario.corner_radius, abs=1e-10)


@pytest.mark.parametrize("phi, psi", [(0.75, 0.15), (0.6, 0.15), (0.9, 0.35), (0.6, 0.02)])
def test_pins_on_the_arc_touch_it_at_the_corner_as_mujoco_finds_it(phi, psi):
    """With ``pin_surface`` "arc" the pin sits r + r_pin beyond the natural arc at s = Ψ, and MuJoCo's own collision
    of the ball with the compiled mesh finds it touching, within the faces' sag (h/256)²/8 (< 3e-8 here)."""
    p = params(phi, psi)
    layout = ModelLayout.of(p)
    pin = np.array(next(q.centre for q in layout.primitives if q.name == "pin_right"))
    centre = np.array([0.0, math.cos(p.opening.psi)])
    assert np.linalg.norm(pin - centre) == pytest.approx(1.0 + layout.capsule_radius + p.scenario.corner_radius, abs=1e-12)
    model, data = compiled(p)
    fromto = np.zeros(6)
    distance = mujoco.mj_geomDistance(model, data, model.geom("pin_right").id,
                                      model.geom(layout.arc_name("r", layout.corner_link)).id, 0.1, fromto)
    assert abs(distance) <= (max(layout.link_angles) / 256) ** 2 / 8 + 1e-9


def test_no_self_contact_and_per_pair_friction():
    p = RunParams.of(Opening.from_over_pi(0.75, 0.15), friction=Friction(mu_i=0.3, mu_e=0.1))
    model, _ = compiled(p)
    names = [model.geom(g).name for g in range(model.ngeom)]
    shell = [g for g, n in enumerate(names) if n.startswith("link_")]
    facets = [g for g in shell if "_f" in names[g]]
    arcs = [g for g in shell if names[g].endswith("_arc")]
    assert all(model.geom_conaffinity[g] == 0 for g in shell)  # shell never collides with itself
    assert all(model.geom_friction[g, 0] == 0 for g in shell)
    # the pins and the indenter meet the shell through explicit pairs, one per link, with the role's friction
    paired = {n for n in names if n.startswith(("pin_", "indenter_"))}
    assert all(model.geom_contype[names.index(n)] == model.geom_conaffinity[names.index(n)] == 0 for n in paired)
    friction: dict[str, list[float]] = {}
    for i in range(model.npair):
        friction.setdefault(names[model.pair_geom1[i]], []).extend(model.pair_friction[i, :2].tolist())
    # each pin meets one link's arc, the one under it (re-aimed as it slides: engines.mujoco.pins); each face of
    # the indenter its own side's facets (an infinite plane would meet both)
    assert len(arcs) == p.numerics.segments
    assert set(friction) == paired and model.npair == 2 + len(facets)
    assert friction["indenter_left"] == friction["indenter_right"] == pytest.approx([0.3] * len(facets))
    assert friction["pin_left"] == friction["pin_right"] == pytest.approx([0.1] * 2)
    for i in range(model.npair):
        face = names[model.pair_geom1[i]]
        if face.startswith("indenter_"):
            assert names[model.pair_geom2[i]].startswith(f"link_{face[len('indenter_')]}")
    assert model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
    assert model.opt.noslip_iterations > 0 and np.all(model.opt.gravity == 0)


def test_the_tips_meet_the_cavity_wall_through_pairs_with_the_friction_reference_and_the_rest_automatically():
    """A tip's link meets the wall's rods on its side through pairs, which carry the friction rows' own time
    constant (the pins'), with the wall's μ; MuJoCo's automatic collision filter (contype & conaffinity) keeps it off
    the rods, so no contact is counted twice; every other facet meets the rods automatically, and the shell still
    touches itself."""
    p = RunParams.of(Opening.from_over_pi(0.6, 0.35), friction=Friction(mu_i=0.3, mu_e=0.15), until="snap",
                     cavity_radius=1.0)
    model, _ = compiled(p)
    names = [model.geom(g).name for g in range(model.ngeom)]
    tip = p.numerics.segments // 2 - 1
    rods = [g for g, n in enumerate(names) if n.startswith("wall_")]
    facets = [g for g, n in enumerate(names) if n.startswith("link_") and "_f" in n]

    def automatic(a, b):   # MuJoCo's filter for a geom pair without <pair>
        return bool(model.geom_contype[a] & model.geom_conaffinity[b] or model.geom_contype[b] & model.geom_conaffinity[a])

    wall_pairs = [i for i in range(model.npair) if names[model.pair_geom1[i]].startswith("wall_")]
    for g in facets:
        at_tip = names[g].startswith((f"link_r{tip}_", f"link_l{tip}_"))
        assert all(automatic(g, r) != at_tip for r in rods), names[g]
        assert all(automatic(g, h) for h in facets if h != g)     # the shell touches itself
    paired = {(names[model.pair_geom1[i]], names[model.pair_geom2[i]]) for i in wall_pairs}
    assert len(paired) == len(wall_pairs) == len(rods) * p.numerics.facets
    for i in wall_pairs:   # each rod with the tip on its own side of the axis (the one across it, either)
        x = model.geom_pos[model.pair_geom1[i]][0]
        if abs(x) > 1e-9:
            assert names[model.pair_geom2[i]].startswith(f"link_{'r' if x > 0 else 'l'}{tip}_")
    assert np.all(model.pair_friction[wall_pairs, :2] == pytest.approx(0.15))
    pin_pair = next(i for i in range(model.npair) if names[model.pair_geom1[i]] == "pin_left")
    for i in wall_pairs:
        assert np.all(model.pair_solreffriction[i] == model.pair_solreffriction[pin_pair])
        assert np.all(model.pair_solref[i] == model.pair_solref[pin_pair])
        assert model.pair_solreffriction[i][0] > model.pair_solref[i][0]


@pytest.mark.parametrize("phi, psi", [(0.75, 0.15), (0.6, 0.35)])
def test_the_indenter_faces_touch_the_tips_and_only_their_own_side(phi, psi):
    """Each face is a plane facing down onto its side's tip: MuJoCo's own distance from it to the end facet's
    surface is 0 at ε = 0."""
    p = params(phi, psi)
    layout = ModelLayout.of(p)
    model, data = compiled(p)
    for side, face in (("r", "indenter_right"), ("l", "indenter_left")):
        plane = model.geom(face).id
        assert model.geom_type[plane] == mujoco.mjtGeom.mjGEOM_PLANE
        assert data.geom_xmat[plane].reshape(3, 3)[:, 2] == pytest.approx([0, -1, 0], abs=1e-12)
        tip = model.geom(layout.facet_names(side, layout.segments // 2 - 1)[-1]).id
        assert mujoco.mj_geomDistance(model, data, plane, tip, 1.0, None) == pytest.approx(0.0, abs=1e-9)


def test_stress_free_start_nothing_moves():
    """With the indenter away, one simulated second moves no vertex by more than 1e-6 R."""
    p = params()
    layout = ModelLayout.of(p)
    model, data = compiled(p)
    data.mocap_pos[model.body("indenter").mocapid[0]][1] += 1.0
    before = vertices(model, data, layout)
    steps = int(round(1.0 / model.opt.timestep))
    for _ in range(steps):
        mujoco.mj_step(model, data)
    after = vertices(model, data, layout)
    assert np.abs(after - before).max() < 1e-6


@pytest.mark.parametrize("kwargs, parameter", [
    (dict(segments=7), "segments"), (dict(segments=41), "segments"), (dict(timestep=0), "timestep"),
    (dict(timestep=0.01), "timestep"), (dict(armature=-1e-4), "armature"),
    (dict(friction_timeconst=0.001), "friction_timeconst"), (dict(friction_timeconst=float("nan")), "friction_timeconst"),
    (dict(impratio=0.5), "impratio"), (dict(noslip_iterations=-1), "noslip_iterations"),
    (dict(noslip_iterations=2.5), "noslip_iterations"), (dict(facets=2), "facets"), (dict(facets=0), "facets"),
    (dict(timestep=0.01, friction_timeconst=0.004), "timestep"),     # the step is at fault, not the friction's
    (dict(corner_link_ratio=0.1), "corner_link_ratio"), (dict(corner_link_ratio=float("nan")), "corner_link_ratio"),
    (dict(held_friction_steps=1.0), "held_friction_steps"), (dict(held_friction_steps=float("nan")), "held_friction_steps"),
    (dict(held_friction_steps=True), "held_friction_steps"),
])
def test_bad_numerics_name_the_parameter(kwargs, parameter):
    with pytest.raises(InputError, match=parameter):
        Numerics(**kwargs)


@pytest.mark.parametrize("kwargs, parameter", [(dict(speed=-1.0), "speed"), (dict(ramp_time=float("nan")), "ramp_time")])
def test_bad_loading_names_the_parameter(kwargs, parameter):
    with pytest.raises(InputError, match=parameter):
        DisplacementRamp(**kwargs)


def test_bad_material_and_friction_name_the_parameter():
    with pytest.raises(InputError, match="thickness"):
        Material(thickness=-1e-3)
    with pytest.raises(InputError, match="mu_e"):
        Friction(mu_e=-0.1)
    with pytest.raises(InputError, match="eps_max"):
        RunParams.of(Opening.from_over_pi(0.6, 0.35), loading=DisplacementRamp(eps_max=0.9))


def test_si_geometry_maps_to_the_opening_angles():
    m = Material()
    p = RunParams.from_si(length=0.75 * math.pi * m.radius, mouth_half_width=m.radius * math.sin(0.15 * math.pi))
    assert p.opening.phi_over_pi == pytest.approx(0.75) and p.opening.psi_over_pi == pytest.approx(0.15)
    # B = E t³ b / 12 for the paper's PETG strip
    assert m.bending_modulus == pytest.approx(2.2e9 * 0.5e-3**3 * 9e-3 / 12)


@pytest.mark.parametrize("phi, psi, facets", [(0.75, 0.15, 3), (0.6, 0.35, 5), (0.9, 0.1, 1)])
def test_the_collision_facets_lie_on_the_natural_arc_and_the_links_keep_their_mass(phi, psi, facets):
    """Every facet's ends lie on the unloaded arc (radius R about (0, cos Ψ)); the facets weigh nothing and touch
    through their pairs; each link's mass and centre of mass are its chord's, as without facets."""
    p = params(phi, psi, facets=facets)
    model, data = compiled(p)
    names = [model.geom(g).name for g in range(model.ngeom)]
    facet_ids = [g for g, n in enumerate(names) if n.startswith("link_") and "_f" in n]
    assert len(facet_ids) == facets * p.numerics.segments
    centre = np.array([0.0, math.cos(p.opening.psi)])
    for g in facet_ids:
        axis, half = data.geom_xmat[g].reshape(3, 3)[:, 2], model.geom_size[g, 1]
        for end in (data.geom_xpos[g] + half * axis, data.geom_xpos[g] - half * axis):
            assert np.hypot(*(end[:2] - centre)) == pytest.approx(1.0, abs=1e-10)
    chords = ModelLayout.of(p).chords
    for side in ("l", "r"):
        for k, chord in enumerate(chords):
            body = model.body(f"link_{side}{k}")
            assert body.mass[0] == pytest.approx(chord, rel=1e-12)
            assert body.ipos[:2] == pytest.approx([0.5 * chord, 0.0], abs=1e-12)


def test_the_corner_link_is_its_ratio_of_its_neighbours_and_an_old_record_had_equal_links():
    """The shipped partition: the corner's link (Ψ at its middle) is ``corner_link_ratio`` of its neighbours' arc, the
    arcs add up to Φ; a record written before the ratio existed reads back with equal links (ratio 1)."""
    p = params(0.75, 0.15)
    layout = ModelLayout.of(p)
    angles = np.array(layout.link_angles)
    k = layout.corner_link
    assert angles.sum() == pytest.approx(p.opening.phi, abs=1e-12)
    assert angles[:k].sum() + 0.5 * angles[k] == pytest.approx(p.opening.psi, abs=1e-12)
    assert angles[k] / np.sqrt(angles[k - 1] * angles[k + 1]) == pytest.approx(p.numerics.corner_link_ratio, rel=0.05)
    record = p.to_dict()
    del record["numerics"]["corner_link_ratio"]
    old = RunParams.from_dict(record)
    assert old.numerics.corner_link_ratio == 1.0
    equal = np.array(ModelLayout.of(old).link_angles)
    assert equal[k] == pytest.approx(p.opening.phi / (p.numerics.segments // 2), rel=1e-12)
