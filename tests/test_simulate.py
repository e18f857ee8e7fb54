"""The MuJoCo indentation against the theory: the elastica, its slip onset and the linear modes.

The elastica is a centreline model (zero thickness), so the comparisons with it
are made in the thin limit, t/R = 0.0026; at the paper's t/R = 0.026 the
contact offsets of half a thickness are a physical first-order effect, measured
in test_gap_to_the_elastica_is_first_order_in_thickness.
"""

import numpy as np
import pytest

from mjsnap.engines.mujoco.loop import SLIP_SPEED_FRACTION
from mjsnap.engines.recording import RunStatus
from mjsnap.params import RunParams
from mjsnap.pipeline import run as simulate
from mjsnap.scenario import ContactKind, Friction, Material, Opening, Slip
from mjsnap.scenario import Mode as RunMode
from mjsnap.theory.elastica import follow_path
from mjsnap.theory.linear import predict
from mjsnap.theory.onset import find_slip_onset

EDGE = slice(2, 4)
THIN = Material(thickness=0.05e-3)
HELD = Friction(5.0, 5.0)


def force_gap(run, path, eps):
    rec = run.curve
    return np.interp(eps, rec.eps, rec.force) / np.interp(eps, path.eps, path.force) - 1


@pytest.mark.parametrize("phi, psi", [(0.75, 0.15), (0.6, 0.15)])
def test_pinned_contacts_follow_the_elastica_in_the_thin_limit(phi, psi):
    opening = Opening.from_over_pi(phi, psi)
    run = simulate(RunParams.of(opening, material=THIN, friction=HELD))
    assert run.status is RunStatus.COMPLETED
    assert run.classification.mode is RunMode.PINNING
    path = follow_path(opening, 0.3)
    rec = run.curve
    window = (rec.eps >= 0.02) & (rec.eps <= 0.2)
    gap = rec.force[window] / np.interp(rec.eps[window], path.eps, path.force) - 1
    eta_i = rec.ratio[window, 1] * HELD.mu_i
    assert np.abs(gap).max() < 0.03
    assert np.abs(eta_i - np.interp(rec.eps[window], path.eps, path.eta_i)).max() < 0.02


def test_gap_to_the_elastica_is_first_order_in_thickness():
    """Friction acts on the outer surface, t/2 off the centreline: the force gap scales with t."""
    opening = Opening.from_over_pi(0.6, 0.15)
    path = follow_path(opening, 0.3)
    eps = np.array([0.05, 0.1, 0.2])
    gaps = {t: force_gap(simulate(RunParams.of(opening, material=Material(thickness=t), friction=HELD)), path, eps)
            for t in (0.5e-3, 0.25e-3)}
    ratio = gaps[0.5e-3] / gaps[0.25e-3]
    assert np.all(gaps[0.5e-3] < 0)          # thicker is softer here
    assert np.all((ratio > 1.6) & (ratio < 2.6))  # halving t halves the gap (first order)


def test_tip_slip_onset_matches_the_elastica_where_the_linear_theory_says_pinning():
    """Pitfall 4: at (0.78, 0.20) with the corners held, the tip slips inward at a finite ε*."""
    opening = Opening.from_over_pi(0.78, 0.20)
    friction = Friction(0.2, 5.0)
    assert predict(opening.psi, opening.phi, 0.2, 5.0).slip is None  # linear: pinned
    onset = find_slip_onset(follow_path(opening, 0.3), 0.2, 5.0)
    assert onset.slip is Slip.TIP_INWARD and 0.05 < onset.eps < 0.1
    result = simulate(RunParams.of(opening, material=THIN, friction=friction)).classification
    assert result.first_event.slip is Slip.TIP_INWARD
    # the detector needs |F_t| >= 0.99 mu F_n and a sliding speed, so it may only lag, by < 0.01
    assert 0.0 <= result.eps_first_slip - onset.eps < 0.01


CANONICAL = {  # (Phi, Psi): what the linear theory's slip category implies for the run
    (0.6, 0.15): RunMode.UNFOLDING,
    (0.9, 0.35): RunMode.FOLDING,
    (0.75, 0.15): RunMode.EDGE_OUTWARD,
}


@pytest.mark.parametrize("phi, psi", list(CANONICAL))
def test_modes_at_the_canonical_points_follow_the_linear_slip_category(phi, psi):
    opening = Opening.from_over_pi(phi, psi)
    theory = predict(opening.psi, opening.phi, 0.2, 0.2)
    expected = {Slip.TIP_OUTWARD: RunMode.UNFOLDING, Slip.TIP_INWARD: RunMode.FOLDING,
                Slip.EDGE_INWARD: RunMode.FOLDING, Slip.EDGE_OUTWARD: RunMode.EDGE_OUTWARD}[theory.slip]
    assert expected is CANONICAL[(phi, psi)]
    result = simulate(RunParams.of(opening)).classification
    assert result.mode is expected
    left, right = result.tip_displacement
    if expected is RunMode.UNFOLDING:
        assert left > 0.05 and right > 0.05    # tips went outward
    if expected is RunMode.FOLDING:
        assert left < -0.05 and right < -0.05  # tips went inward


def test_corners_slide_out_of_the_hole_where_the_theory_says_they_must():
    """(Φ̃, Ψ̃) = (0.75, 0.15), μ = 0.2: the linear theory needs η_e ≈ −1.16 at the corners."""
    opening = Opening.from_over_pi(0.75, 0.15)
    run = simulate(RunParams.of(opening, friction=Friction(0.2, 0.2)))
    theory = predict(opening.psi, opening.phi, 0.2, 0.2)
    assert float(theory.response.eta_e) < -0.2  # the pinned corner would need more than μ_e outward
    assert run.status is RunStatus.COMPLETED
    rec = run.curve
    held = rec.active[:, EDGE].all(axis=1) & (rec.eps > 0.1)
    # the corners slide on the kinetic friction cone (0.8 μ_e), on the outward side ...
    kinetic = run.params.friction.kinetic_ratio
    assert np.nanmedian(rec.ratio[held][:, EDGE]) < -0.95 * kinetic
    outward = {e.contact for e in run.classification.events if e.slip is Slip.EDGE_OUTWARD}
    assert outward == {"edge-left", "edge-right"}
    # ... and the contact moves toward the shell's middle: the material slides out over the corner
    start = np.abs(rec.arclength[held][0, EDGE])
    end = np.abs(rec.arclength[held][-1, EDGE])
    assert np.all(end < start - 1e-3)


def test_a_diverging_run_is_a_status_with_a_message_and_no_mode(capfd):
    """No armature and no strip damping at the largest allowed time step: the chain's explicit springs blow up."""
    from mjsnap.engines.mujoco.numerics import Numerics

    # the short links of N = 60; the strip's damping, which the Euler integrator takes implicitly, holds the springs
    # at the shipped 0.004 (and N = 48's did not diverge here with the old per-hinge damping either)
    run = simulate(RunParams.of(Opening.from_over_pi(0.75, 0.15), numerics=Numerics(segments=60, timestep=5e-3,
                                                                                     armature=0.0, bending_damping=0.0)))
    assert run.status is RunStatus.DIVERGED and "diverged" in run.message
    # MuJoCo's own warnings are in the message (the bad acceleration that ended the run, and what MuJoCo said
    # first: "Nan, Inf or huge value", or the arena the flailing shell's contacts filled), not on the output
    printed = capfd.readouterr()
    assert "mjWARN_BADQACC" in run.message and "; MuJoCo: " in run.message
    assert "WARNING" not in printed.out + printed.err
    assert np.all(np.isfinite(run.curve.force))  # what was recorded before the failure is clean
    assert run.classification.mode is None


def test_constraints_dropped_for_want_of_memory_fail_the_run(monkeypatch):
    """MuJoCo drops the constraints it has no arena for and carries on with a warning: the run would be wrong, so
    it is diverged, not completed; and where a step gives up (MuJoCo's FatalError, here in the cavity, whose
    self-contacts need more rows) the run is diverged too, with what it recorded before."""
    import json

    import mjsnap.engines.mujoco.build as build
    from mjsnap.engines.mujoco.numerics import Numerics

    # at N = 60 in 100 kB the rows overflow the arena (MuJoCo drops them and warns); in 60 kB the collision's stack
    # (the arc meshes' convex search) overflows on the very first pass, which is a diverged result too, never an
    # exception
    monkeypatch.setattr(build, "_memory", lambda params: "100K")
    dropped = simulate(RunParams.of(Opening.from_over_pi(0.6, 0.35), numerics=Numerics(segments=60)))
    assert dropped.status is RunStatus.DIVERGED and "mjWARN_CNSTRFULL" in dropped.message
    monkeypatch.setattr(build, "_memory", lambda params: "60K")
    first_pass = simulate(RunParams.of(Opening.from_over_pi(0.6, 0.35), numerics=Numerics(segments=48)))
    assert first_pass.status is RunStatus.DIVERGED and "MuJoCo stopped" in first_pass.message
    assert not dropped.success and dropped.classification.mode is None
    json.dumps(dropped.to_dict())                               # the record of a run with no sample is still valid
    monkeypatch.undo()
    import mujoco

    step, calls = mujoco.mj_step, []

    def gives_up(model, data):   # as MuJoCo does when a step overflows its arena's stack
        calls.append(1)
        if len(calls) > 9000:   # past ε = 0.1 at the snap-fit speed
            raise mujoco.FatalError("mj_stackAlloc: out of memory, stack overflow at mj_narrowphase")
        step(model, data)

    monkeypatch.setattr(mujoco, "mj_step", gives_up)
    stopped = simulate(RunParams.of(Opening.from_over_pi(0.6, 0.35), until="snap", cavity_radius=1.0).to_plate())
    assert stopped.status is RunStatus.DIVERGED and not stopped.success
    assert "MuJoCo stopped: mj_stackAlloc" in stopped.message and len(stopped.curve) > 10
    assert np.all(np.isfinite(stopped.curve.force))


def test_slow_corner_slide_is_slip_and_a_held_corner_does_not_creep():
    """(Φ̃, Ψ̃) = (0.75, 0.10): the linear theory needs η_e = −2.33 at the corner, far past μ_e = 0.2.

    The corner then sits on its cone and slides out of the hole slowly (about 1 % of the indenter
    speed); it must be called slip, so the mode is edge-outward, as the elastica says (its onset is
    at ε = 0).  With μ_e = 5 the same corner is well inside its cone and does not move at all: that
    creep floor is what the corners' speed threshold must sit above.
    """
    opening = Opening.from_over_pi(0.75, 0.10)
    onset = find_slip_onset(follow_path(opening, 0.3), 0.2, 0.2)
    assert onset.slip is Slip.EDGE_OUTWARD and onset.eps == 0.0
    sliding = simulate(RunParams.of(opening, friction=Friction(0.2, 0.2)))
    assert sliding.classification.mode is RunMode.EDGE_OUTWARD
    held = simulate(RunParams.of(opening, friction=Friction(0.2, 5.0)))
    rec = held.curve
    late = rec.active[:, EDGE] & (rec.eps[:, None] > 0.02)
    speed = np.abs(rec.tangential_velocity[:, EDGE][late]) / held.params.loading.speed
    assert np.max(speed) < SLIP_SPEED_FRACTION[ContactKind.EDGE] / 10
    assert held.classification.mode is RunMode.PINNING


@pytest.mark.parametrize("flag", ["midphase", "island"])
def test_the_collision_and_island_filters_change_no_contact(monkeypatch, flag):
    """The shipped model has MuJoCo's midphase off (it costs more than it filters for four obstacle geoms) and its
    island discovery off (the shell and whatever touches it are one island: finding it costs 5 µs a step).
    The one only prunes candidate pairs and the other only partitions the constraint problem, so with either on
    a sliding, stick-slip run, the most sensitive to any change in the contacts, is bit-identical."""
    import mjsnap.engines.mujoco.loop as loop

    params = RunParams.of(Opening.from_over_pi(0.6, 0.15))
    shipped = loop.build_mjcf(params)
    assert f'{flag}="disable"' in shipped
    without = loop.simulate(params)
    monkeypatch.setattr(loop, "build_mjcf", lambda _: shipped.replace(f'{flag}="disable"', f'{flag}="enable"'))
    with_filter = loop.simulate(params)
    assert len(without.curve.eps) == len(with_filter.curve.eps) > 100
    assert np.array_equal(without.curve.force, with_filter.curve.force)
    assert np.array_equal(without.curve.vertices, with_filter.curve.vertices)
    assert np.array_equal(without.curve.slipping, with_filter.curve.slipping)


def test_the_slip_speed_is_the_material_velocity_at_the_contact_point():
    """The tangential velocity that slip detection reads, against MuJoCo's own point Jacobian (mj_jac) at each
    contact.  The link's spin times the distance from its frame's origin to its centre of mass (half a chord)
    is ~1e-3 here, 7 % of the indenter's speed: a lever arm taken from the wrong point shows at once."""
    import mujoco

    from mjsnap.engines.mujoco.build import build_mjcf
    from mjsnap.engines.mujoco.contacts import ContactIndex, measure
    from mjsnap.engines.mujoco.layout import ModelLayout

    params = RunParams.of(Opening.from_over_pi(0.75, 0.15))
    model = mujoco.MjModel.from_xml_string(build_mjcf(params))
    data = mujoco.MjData(model)
    layout = ModelLayout.of(params)
    index = ContactIndex.of(model, layout, params.scenario.roles)
    speed = params.loading.speed
    for step in range(4000):   # lower the indenter at the loading's speed; the shell bends and its links turn
        data.mocap_pos[0, 1] -= speed * model.opt.timestep
        mujoco.mj_step(model, data)
    mujoco.mj_forward(model, data)
    snapshot = measure(model, data, index, speed)
    lever = 0.0
    seen = set()
    for i in range(data.ncon):
        contact = data.contact[i]
        g1, g2 = int(contact.geom1), int(contact.geom2)
        obstacle, shell_geom = (g1, g2) if g1 in index.obstacle_slot else (g2, g1)
        slot = index.obstacle_slot[obstacle]
        body = int(model.geom_bodyid[shell_geom])
        jacobian = np.zeros((3, model.nv))
        mujoco.mj_jac(model, data, jacobian, None, contact.pos, body)
        velocity = jacobian @ data.qvel + (np.array([0.0, speed, 0.0]) if index.moving[slot] else 0.0)
        assert slot not in seen   # one contact per role here, so the role's velocity is this contact's
        seen.add(slot)
        assert snapshot.tangential_velocity[slot] == pytest.approx(velocity[:2] @ snapshot.tangent[slot], abs=1e-12)
        spin = data.cvel[body][2]
        lever = max(lever, abs(spin) * np.linalg.norm(data.xipos[body] - data.xpos[body]))
    assert len(seen) == 4 and lever > 0.05 * speed
