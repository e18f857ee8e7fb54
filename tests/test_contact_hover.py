"""Why a sliding corner dropped its contact, and that it no longer does (issue 24, part 1).

MuJoCo's convex contact model lifts a sliding contact off its surface: in the cone's middle zone the
normal row's residual follows μ times the friction rows' residual, which is b_f v for a contact sliding at v
(b_f = 2/(d t_f), the friction rows' reference damping).  The steady penetration of a sliding contact is
then smaller than a stuck one's by about 2 μ v t_c²/t_f (t_c, t_f the normal and friction rows' time
constants).  The reference here is that closed form, measured on a small inline model (a ball pushed
along a plane, the contact an explicit pair with the shell's settings); then the shell itself: where the
quasi-static path says the corners carry load, the simulated corners carry it in every record.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import Friction, Material, Opening

SHIPPED = Numerics()
LOAD = 100.0          # the ball's weight: a stuck penetration of 1.6e-4, far above the lifts measured
PUSH_GAIN = 200.0     # the velocity servo that pushes the ball (stable at dt = 0.002 for a unit mass)


def _ball(mu: float, friction_timeconst: float, impratio: float) -> str:
    num = SHIPPED
    d = num.contact_impedance
    return f"""<mujoco><option timestep="{num.timestep}" gravity="0 0 -{LOAD}" cone="elliptic" impratio="{impratio}"
      noslip_iterations="{num.noslip_iterations}" solver="Newton" tolerance="1e-12"/>
    <worldbody><geom name="plane" type="box" size="100 10 0.1" pos="0 0 -0.1" contype="0" conaffinity="0"/>
      <body name="ball" pos="0 0 0.1"><joint name="x" type="slide" axis="1 0 0"/><joint name="z" type="slide" axis="0 0 1"/>
        <geom name="ball" type="sphere" size="0.1" mass="1" contype="0" conaffinity="0"/></body></worldbody>
    <actuator><velocity joint="x" kv="{PUSH_GAIN}"/></actuator>
    <contact><pair geom1="plane" geom2="ball" condim="3" friction="{mu} {mu} 0 0 0" solref="{2 * num.timestep} 1"
      solimp="{d} {d} 0.0001" solreffriction="{friction_timeconst} 1"/></contact></mujoco>"""


def _slide(mu: float, speed: float, friction_timeconst: float, impratio: float) -> tuple[float, float, float]:
    """(mean penetration, mean speed, friction force / μ N) of the ball pushed to slide at about ``speed``."""
    model = mujoco.MjModel.from_xml_string(_ball(mu, friction_timeconst, impratio))
    data = mujoco.MjData(model)
    target = speed + mu * LOAD / PUSH_GAIN if speed else 0.0  # the servo's lag at Coulomb friction
    data.ctrl[0] = target
    depth, velocity = [], []
    for step in range(4000):
        mujoco.mj_step(model, data)
        if step >= 2000:
            depth.append(-data.contact.dist[0] if data.ncon else 0.0)
            velocity.append(data.qvel[0])
    v = float(np.mean(velocity))
    friction = PUSH_GAIN * (target - v) if speed else 0.0
    return float(np.mean(depth)), v, friction / (mu * LOAD)


@pytest.mark.parametrize("friction_timeconst, speed", [(2 * SHIPPED.timestep, 0.01), (0.04, 0.03),
                                                       (SHIPPED.friction_timeconst, 0.03)])
def test_a_sliding_contact_lifts_by_the_closed_form_and_friction_stays_coulomb(friction_timeconst, speed):
    mu = 0.3
    stuck, _, _ = _slide(mu, 0.0, friction_timeconst, SHIPPED.impratio)
    sliding, v, coulomb = _slide(mu, speed, friction_timeconst, SHIPPED.impratio)
    lift = stuck - sliding
    closed_form = 2.0 * mu * v * (2 * SHIPPED.timestep) ** 2 / friction_timeconst
    assert lift == pytest.approx(closed_form, rel=0.2)
    assert coulomb == pytest.approx(1.0, abs=1e-3)        # F_t = μ F_n while sliding


def test_a_slow_friction_reference_without_impratio_is_viscous_not_coulomb():
    """Why ``impratio`` is raised with the friction time constant: at impratio 1 the sliding ball carries
    well under μ N (friction acts like a damper inside the cone)."""
    _, _, coulomb = _slide(0.3, 0.03, SHIPPED.friction_timeconst, 1.0)
    assert coulomb < 0.8


def test_the_shipped_lift_is_well_below_a_loaded_corners_penetration():
    """The drop-out's condition: a corner sliding inward at (0.25, 0.85) moves at about 0.0035 R per time unit
    (a quarter of the indenter's speed) with 2-4e-6 R of penetration; the lift must stay an order below."""
    mu, v = 0.3, 0.25 * RunParams.of(Opening.from_over_pi(0.85, 0.25)).loading.speed
    lift = 2.0 * mu * v * (2 * SHIPPED.timestep) ** 2 / SHIPPED.friction_timeconst
    assert lift < 0.1 * 2e-6


def _creep(push: float, friction_timeconst: float, noslip_iterations: int) -> tuple[float, float]:
    """(mean velocity, friction force) of the ball held by friction against ``push`` inside its cone."""
    xml = _ball(0.4, friction_timeconst, SHIPPED.impratio).replace(
        f'noslip_iterations="{SHIPPED.noslip_iterations}"', f'noslip_iterations="{noslip_iterations}"')
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    data.ctrl[0] = push / PUSH_GAIN      # the servo pushes with PUSH_GAIN (ctrl - v): push, less its creep's share
    velocity = []
    for step in range(4000):
        mujoco.mj_step(model, data)
        if step >= 2000:
            velocity.append(data.qvel[0])
    v = float(np.mean(velocity))
    return v, PUSH_GAIN * (data.ctrl[0] - v)


@pytest.mark.parametrize("friction_timeconst", [SHIPPED.friction_timeconst, 0.1 * SHIPPED.friction_timeconst])
@pytest.mark.parametrize("noslip_iterations", [0, SHIPPED.noslip_iterations])
def test_a_contact_held_inside_its_cone_creeps_at_the_regularised_frictions_rate(friction_timeconst, noslip_iterations):
    """Why a tip held on the wall creeps (README, "Why a held tip creeps"): a friction row solves
    a + R f = −B v, so under a steady tangential force f inside the cone the contact moves at v = R f / B, with
    R = (1 − d)/d Â / impratio (Â = 1/m for the ball) and B = 2/(d t_f): v = (1 − d) t_f f / (2 m impratio).
    The noslip pass does not remove it with elliptic cones (measured: the same to 4 digits with 0, 10 or 100
    iterations, and with the PGS and CG solvers; with pyramidal cones 10 iterations cut it 86-fold)."""
    push = 0.5 * 0.4 * LOAD                  # half the cone
    v, f = _creep(push, friction_timeconst, noslip_iterations)
    d = SHIPPED.contact_impedance
    closed_form = (1.0 - d) * friction_timeconst * f / (2.0 * SHIPPED.impratio)
    assert v == pytest.approx(closed_form, rel=0.01)
    assert 0.0 < f < 0.4 * LOAD              # inside the cone: held by friction, not sliding


@pytest.fixture(scope="module")
def folding_run():
    """(0.25, 0.85), μ = 0.3, kinetic friction off, thin strip: the corners slide inward from ε ≈ 0.107 on
    (the quasi-static path) and carry load to the end."""
    params = RunParams.of(Opening.from_over_pi(0.85, 0.25), friction=Friction(0.3, 0.3, None),
                          material=Material(thickness=0.05e-3))
    return run(params)


def test_corners_sliding_inward_keep_their_contact_in_every_record(folding_run):
    curve = folding_run.curve
    path = folding_run.theory.quasistatic
    slides = [e["eps"] for e in path["events"] if e["contact"] == "edge" and e["direction"] == "inward"]
    assert slides, "the quasi-static path has the corners slide inward here"
    inside = (curve.eps >= 0.05) & (curve.eps <= 0.3)
    corners = [k for k, role in enumerate(curve.roles) if role.kind.value == "edge"]
    dropped = (curve.normal_force[inside][:, corners] <= 0).mean()
    assert dropped < 0.01
    band = (curve.force_max - curve.force_min)[inside] / curve.force[inside]
    assert np.max(band) < 0.05
    tips = [k for k, role in enumerate(curve.roles) if role.kind.value == "tip"]
    assert (curve.normal_force[inside][:, tips] <= 0).mean() < 0.01      # the indenter's tips hold too (measured 0)


def test_a_symmetric_folding_run_stays_symmetric(folding_run):
    """The drop-outs alternated left and right with a doubled force on the other side; with them gone the
    mirror-symmetric set-up gives mirror-equal corner forces (issue 25 asks for 2 %)."""
    curve = folding_run.curve
    inside = (curve.eps >= 0.05) & (curve.eps <= 0.3)
    left, right = (curve.normal_force[inside][:, k] for k, role in enumerate(curve.roles) if role.kind.value == "edge")
    assert np.max(np.abs(left - right) / (0.5 * (left + right))) < 0.02


def _insertion(pin_surface: str, segments: int = Numerics().segments, result: list | None = None):
    params = RunParams.of(Opening.from_over_pi(0.6, 0.35), friction=Friction(0.2, 0.2, None), until="snap",
                          cavity_radius=1.0, numerics=Numerics(pin_surface=pin_surface, segments=segments)).to_plate()
    ran = run(params)
    if result is not None:
        result.append(ran)
    curve = ran.curve
    tips = [k for k, role in enumerate(curve.roles) if role.kind.value == "tip"]
    pushed = (curve.eps > 0.02) & (curve.normal_force[:, tips].min(axis=1) > 0)   # the indenter presses the shell
    loaded = pushed & (curve.eps >= 0.05) & (curve.force >= 0.25 * np.nanmax(curve.force[pushed]))
    band = np.divide(curve.force_max - curve.force_min, curve.force, out=np.full(len(curve.eps), np.nan),
                     where=curve.force > 0)
    return params, curve, pushed, loaded, band


def _crossings(params: RunParams, curve, parts: int) -> np.ndarray:
    """The records in which a corner moved onto another of its links' ``parts`` (1: another link)."""
    from mjsnap.engines.mujoco.layout import ModelLayout

    layout = ModelLayout.of(params)
    crossing = np.zeros(len(curve.eps), dtype=bool)
    for corner in (k for k, role in enumerate(curve.roles) if role.kind.value == "edge"):
        s = np.abs(curve.arclength[:, corner])
        link = np.clip(np.searchsorted(layout.link_starts, s, side="right") - 1, 0, len(layout.link_angles) - 1)
        along = (s - layout.link_starts[link]) / np.asarray(layout.link_angles)[link]
        part = np.where(np.isfinite(s), link * parts + np.floor(along * parts), -1)
        crossing |= np.r_[False, np.diff(part) != 0]
    return crossing


def _near_crossings(params: RunParams, curve) -> np.ndarray:
    crossing = _crossings(params, curve, 1)
    return crossing | np.r_[crossing[1:], False] | np.r_[False, crossing[:-1]]     # a record either side


def test_corners_keep_their_contact_while_the_shell_slides_into_the_cavity():
    """The insertion at (0.35, 0.6), kinetic friction off, dropped 73-75 % of its corner records before issue 24;
    on the arc meshes it drops none, nor do the indenter's tips.  F's band within a record (where F is a quarter of
    its peak or more) is below part 1's 5 % of F everywhere, where a corner crosses a link's joint too
    (``engines.mujoco.pins``; measured 2.6 % at most, 9.3 % at a joint before the pins were handed on with their
    couples)."""
    params, curve, pushed, loaded, band = _insertion("arc")
    corners = [k for k, role in enumerate(curve.roles) if role.kind.value == "edge"]
    assert pushed.sum() > 100
    assert (curve.normal_force[pushed][:, corners] <= 0).mean() < 0.01
    near = _near_crossings(params, curve)
    assert (loaded & near).sum() >= 5 and (loaded & ~near).sum() > 50
    assert np.max(band[loaded]) < 0.05
    # the indenter's tips, where F is a quarter of its peak or more (``pushed`` takes only records where both press):
    # measured 0 at the shipped numerics, dt/2, speed/2 and 2N (snapfit_targets.py --part 1)
    heavy = (curve.eps >= 0.05) & (np.nan_to_num(curve.force) >= 0.25 * np.nanmax(curve.force))
    tips = [k for k, role in enumerate(curve.roles) if role.kind.value == "tip"]
    assert heavy.sum() > 100 and (curve.normal_force[heavy][:, tips] <= 0).mean() < 0.01


def test_what_band_is_left_comes_where_the_paths_tips_stop_sliding():
    """With the joints' kicks gone, a record whose band passes 5 % of F can still come where the tips stop sliding
    inward (the path's stick at ε 0.342), the two tips sticking apart: seen at 2N (6.1 % at ε 0.334, the tips' forces
    4 % apart) and speed/2 (5.9 % at 0.342, 8 %) with the arc meshes' overlap at a quarter of a link, not with the
    shipped half, whose runs differ by rounding.  At 2N the run's tips slow down to a stop (below 1 % of the
    indenter's speed) within 0.01 of the path's stick, and no record but there has a band above 5 %: a tip's stick,
    not a joint."""
    ran = []
    params, curve, pushed, loaded, band = _insertion("arc", segments=2 * Numerics().segments, result=ran)
    stick = [e["eps"] for e in ran[0].theory.quasistatic["events"] if e["contact"] == "tip" and e["kind"] == "stick"]
    assert len(stick) == 1
    tips = [k for k, role in enumerate(curve.roles) if role.kind.value == "tip"]
    slow = np.abs(curve.tangential_velocity[:, tips]).max(axis=1) < 0.01 * params.loading.speed
    held = np.flatnonzero((curve.eps > 0.2) & slow)
    assert abs(curve.eps[held[0]] - stick[0]) < 0.01
    wide = loaded & (band > 0.05)
    assert np.all(np.abs(curve.eps[wide] - stick[0]) < 0.01)


def test_a_couple_that_steps_at_each_joint_is_what_kicked_the_shell(monkeypatch):
    """The explanation of the band at the joints (``engines.mujoco.pins``): with each pin still handed from link to
    link but its friction couple τ F_t left where MuJoCo's contact puts it, all on the owner, it steps the joint's
    hinge moment by τ F_t when the pin crosses, and the records about a crossing get the band back (measured 9.9 %
    at most, a mean over twice the rest's)."""
    from mjsnap.engines.mujoco.pins import PinOwners

    monkeypatch.setattr(PinOwners, "_share", lambda self, data, pin, angle, snapshot: None)
    params, curve, pushed, loaded, band = _insertion("arc")
    near = _near_crossings(params, curve)
    assert np.max(band[loaded & near]) > 0.05
    assert np.mean(band[loaded & near]) > 2.0 * np.mean(band[loaded & ~near])


def test_on_the_facets_the_corners_band_comes_at_the_kinks_they_cross():
    """Why the facets' band was above 5 % of F (19–32 % at its largest): the corners slide inward over the shell's
    facets, each flat, and at every kink between two the contact's normal turns by the kink's angle within a few
    1e-4 R of sliding, and the next facet's contact takes most of the load in one step (the test below).  The
    records in which a corner passes a kink have over twice the band of the others (measured 16.6 % against 4.8 %,
    a mean over the loaded records)."""
    params, curve, pushed, loaded, band = _insertion("facets")
    corners = [k for k, role in enumerate(curve.roles) if role.kind.value == "edge"]
    assert (curve.normal_force[pushed][:, corners] <= 0).mean() < 0.01
    crossing = _crossings(params, curve, params.numerics.facets)
    assert (loaded & crossing).sum() >= 5 and (loaded & ~crossing).sum() > 50
    assert np.mean(band[loaded & crossing]) > 2.0 * np.mean(band[loaded & ~crossing])


def _across_links(facets: int):
    """(0.35, 0.6), kinetic off, thin, a slow push to ε = 0.3: the corners slide inward from ε = 0 along the links.
    Returns the correlation of F/F_qs − 1 with where the right corner is along its link, the mean of F/F_qs − 1
    in the link's inner and outer quarters, the records' ε, and the link's arc."""
    import dataclasses

    from mjsnap.engines.mujoco.layout import ModelLayout

    params = RunParams.of(Opening.from_over_pi(0.6, 0.35), friction=Friction(0.2, 0.2, None),
                          material=Material(thickness=0.05e-3), numerics=Numerics(facets=facets, pin_surface="facets"))
    params = params.with_changes(loading=dataclasses.replace(params.loading, speed=0.0075, eps_max=0.3))
    result = run(params)
    curve, path = result.curve, result.theory.quasistatic
    layout = ModelLayout.of(params)
    corner = [k for k, role in enumerate(curve.roles) if role.kind.value == "edge"][1]
    chosen = (curve.eps > 0.02) & curve.active[:, corner]
    s = np.abs(curve.arclength[chosen, corner])
    link = np.searchsorted(layout.link_starts, s, side="right") - 1
    phase = (s - layout.link_starts[link]) / np.asarray(layout.link_angles)[link]
    error = curve.force[chosen] / np.interp(curve.eps[chosen], path["eps"], path["force"]) - 1
    inner, outer = (float(np.mean(error[(phase >= lo) & (phase < lo + 0.25)])) for lo in (0.0, 0.75))
    return float(np.corrcoef(phase, error)[0, 1]), inner, outer, curve.eps[chosen], layout.link_angles[-1]


def test_a_chord_swings_the_corners_friction_by_half_its_arc_and_facets_remove_it():
    """A corner sliding along one chord sees the chord's normal, off the smooth shell's by (phase − ½) h: its
    friction ratio is μ_e + (phase − ½) h (1 + μ_e²).  The reference is the quasi-static path at that μ_e: in the
    link's inner and outer quarters (mean offset ∓ 3h/8) F follows it; three facets a link take the swing away."""
    from mjsnap.theory.quasistatic import follow_quasistatic

    correlation, inner, outer, eps, arc = _across_links(1)
    assert correlation > 0.7
    opening, mu = Opening.from_over_pi(0.6, 0.35), 0.2
    base = follow_quasistatic(opening, Friction(mu, mu, None), 0.3, points=121)
    shift = 0.375 * arc * (1 + mu**2)
    predicted = [float(np.mean(np.interp(eps, p.eps, p.force) / np.interp(eps, base.eps, base.force) - 1)) for p in
                 (follow_quasistatic(opening, Friction(mu, m, None), 0.3, points=121) for m in (mu - shift, mu + shift))]
    assert outer - inner == pytest.approx(predicted[1] - predicted[0], rel=0.3)
    faceted, inner3, outer3, _, _ = _across_links(3)
    assert abs(faceted) < 0.4 and (outer3 - inner3) < (outer - inner) / 3


def _hand_overs(params: RunParams) -> list[dict]:
    """Every step of ``params``'s run: each time a corner's pin, touching one facet, touches a second, the new
    contact's share of the pin's load in its first step, its normal's tilt from the old one's, the old one's depth
    before; and once the old contact has gone, how far the normal has turned (signed angles, rad)."""
    from mjsnap.engines.mujoco import loop

    def angle(a, b):
        return math.atan2(a[0] * b[1] - a[1] * b[0], float(a @ b))

    done, pending, last, force = [], {}, {}, np.zeros(6)
    step = mujoco.mj_step

    def observed_step(model, data):
        step(model, data)
        for pin in ("pin_left", "pin_right"):
            gid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, pin)
            now = {}
            for i in range(data.ncon):
                if data.contact[i].geom1 == gid:
                    mujoco.mj_contactForce(model, data, i, force)
                    now[int(data.contact[i].geom2)] = (force[0], data.contact[i].dist, np.array(data.contact[i].frame[:2]))
            before, hand = last.get(pin, {}), pending.get(pin)
            if len(now) == 2 and len(before) == 1:
                (old, (load, dist, normal)), = before.items()
                new = next(g for g in now if g != old)
                pending[pin] = {"new": new, "depth": -dist, "load": load, "normal": normal,
                                "share": now[new][0] / (now[new][0] + now[old][0]), "tilt": angle(normal, now[new][2])}
            elif hand and list(now) == [hand["new"]]:
                done.append({**pending.pop(pin), "turn": angle(hand["normal"], now[hand["new"]][2])})
            last[pin] = now

    mujoco.mj_step = observed_step
    try:
        loop.simulate(params)
    finally:
        mujoco.mj_step = step
    return done


def test_a_sliding_corner_hands_its_load_to_the_next_facet_in_one_step_with_a_normal_tilted_back():
    """Why a corner's crossing of a kink shakes F (the band above).  Facets meet at a shared end, rounded by the
    capsules' radius.  A pin pressed d into facet A comes within reach of B's end once its centre is within
    sqrt(2 R' d) of the joint (R' = pin radius + t/2); there the direction from the joint to the pin's centre is
    tilted from A's normal by up to sqrt(2 d / R'), back towards A: against the kink.  MuJoCo makes that a contact of
    its own, which takes most of the pin's load in its first step (one dt), and the normal then turns by the
    kink's angle (the link's arc over its facets) as the pin crosses.  Measured: shares 0.64-0.81, tilts 0.86-0.96
    of the bound, turns 0.024-0.026 rad against the kink's 0.026."""
    import dataclasses

    from mjsnap.engines.mujoco.layout import ModelLayout

    params = RunParams.of(Opening.from_over_pi(0.6, 0.35), friction=Friction(0.2, 0.2, None), cavity_radius=1.0,
                          numerics=Numerics(pin_surface="facets"))
    params = params.with_changes(loading=dataclasses.replace(params.loading, eps_max=0.12))
    layout = ModelLayout.of(params)
    reach = layout.capsule_radius + params.scenario.corner_radius
    kink = max(layout.link_angles) / params.numerics.facets
    loaded = [h for h in _hand_overs(params) if h["load"] > 0.05]
    assert len(loaded) >= 6                                    # three crossings, by each corner
    for hand in loaded:
        bound = math.sqrt(2.0 * hand["depth"] / reach)
        assert hand["share"] > 0.5
        assert 0.7 * bound < abs(hand["tilt"]) < 1.05 * bound
        assert np.sign(hand["tilt"]) == -np.sign(hand["turn"])
        assert 0.85 * kink < abs(hand["turn"]) < 1.05 * kink
