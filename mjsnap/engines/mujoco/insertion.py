"""After the push of a run until the snap (``Scenario.until``): the indenter withdraws, the shell comes to
rest in the hole's cavity, and (``until`` extract) a hook at the shell's middle pulls it out again.

The protocol, in the simulator's units:
- the indenter goes back up ``RETREAT`` at the loading's speed and stays there;
- the shell is at rest when its kinetic energy has stayed below that of the whole shell moving at
  ``REST_FRACTION`` of the loading speed for ``REST_WINDOW`` (longer than its slowest free oscillation,
  so a turning point of a swing is not taken for rest); it is given ``SETTLE_TIME`` at most;
- the rest is turned level about the cavity's centre (``Scenario.level_rest``: along the wall a turn costs
  nothing, and the snap-in leaves whatever turn rounding gives it), then by ``Scenario.rest_turn``;
- the indenter is lifted out of the way, and the hook is a connect constraint (a pin joint) between the
  shell's middle vertex and a mocap body,
  switched on where the middle vertex is at rest, then raised by the loading's ramp and speed; it stops
  when the whole shell is above the plate (extracted), after ``EXTRACT_LIMIT``, or when the shell is held: it
  no longer follows the hook (the middle vertex falls behind it by half the strip's thickness, the same bound
  as the contacts' penetration), or the pull has pressed it through a corner that far.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from ...scenario import ContactKind
from ...scenario.obstacles import HoleCavity
from ..recording import EngineRun, Extraction, Insertion, LoadCell, RunStatus
from .build import HOOK, HOOK_BODY, ROOT_JOINTS

#: How far the indenter withdraws after the snap (R): clear of a shell that springs back up in the cavity.
RETREAT = 0.2
#: At rest: kinetic energy below ½ M (REST_FRACTION v)², M the shell's mass and v the loading speed; the tips'
#: slip threshold is the same fraction of v (``SLIP_SPEED_FRACTION``): below it nothing is said to move.
REST_FRACTION = 0.05
#: ... for this long (time units): the shell's slowest free swing in the cavity has a period of about 6.
REST_WINDOW = 10.0
#: The longest wait for rest after the snap (time units).
SETTLE_TIME = 150.0
#: The hook gives up after this travel (R): a shell still in the hole by then is held by it.
EXTRACT_LIMIT = 3.0


def after_push(session, status: RunStatus, message: str, started: float) -> EngineRun:
    """Settle (and extract) after a push that ended with ``status``; the run's EngineRun.

    The push ends when both tips have passed the mouth (the snap, during the push) or when the indenter
    reaches the plate; either way the indenter then withdraws, and the shell has snapped in if it comes to
    rest with both tips inside the cavity (on release, if not during the push).
    """
    m = session.m
    if status in (RunStatus.DIVERGED, RunStatus.SQUASHED):
        return session.finish(status, message, started, Insertion(None, False, None, None,
                                                                  session.energy.balance(m.model, m.data)))
    deepest = float(session.recorder.rows["eps"][-1])
    during_push = status is RunStatus.SNAPPED_IN
    reason, settle_time = _settle(session)
    energy = session.energy.balance(m.model, m.data)
    if reason is not None:
        return session.finish(RunStatus.DIVERGED, f"diverged after the push: {reason}", started,
                              Insertion(None, False, None, None, energy))
    final = session.vertices.copy()
    not_pulled = "; not pulled out: it never snapped in" if session.params.scenario.until == "extract" else ""
    if settle_time is None:
        return session.finish(RunStatus.UNSETTLED, f"{message}; the shell was still moving {SETTLE_TIME:g} time "
                              f"units after the indenter withdrew, {_tips_depth(session)}{not_pulled}", started,
                              Insertion(None, False, None, final, energy))
    obstacles, layout = session.params.scenario.obstacles, m.layout
    if not any(o.snapped_in(final, layout) for o in obstacles):
        return session.finish(RunStatus.LODGED, f"{message}; at rest in the mouth, not in the cavity, once the "
                              f"indenter withdrew: {_tips_depth(session)}{not_pulled}", started,
                              Insertion(None, True, settle_time, final, energy))
    when = f"at eps = {deepest:.4g}" if during_push else f"when the indenter withdrew from eps = {deepest:.4g}"
    message = (f"snapped in {when}; at rest in the cavity {settle_time:.3g} time units after the indenter began to "
               f"withdraw (calm for {REST_WINDOW:g} from then)")
    extraction = None
    if session.params.scenario.until == "extract":
        extraction = _extract(session)
        message += f"; {extraction.message}"
        if extraction.message.startswith("diverged"):
            return session.finish(RunStatus.DIVERGED, message, started,
                                  Insertion(deepest, True, settle_time, final, energy, extraction, during_push))
    return session.finish(RunStatus.SNAPPED_IN, message, started,
                          Insertion(deepest, True, settle_time, final, energy, extraction, during_push))


def tips_below_corners(vertices: np.ndarray, corner_height: float) -> tuple[float, float]:
    """How far each tip (left, right) is below the corners' centres (R; negative: above them)."""
    return float(corner_height - vertices[0][1]), float(corner_height - vertices[-1][1])


def _tips_depth(session) -> str:
    corner = max(p.centre[1] for p in session.m.layout.primitives if p.role.kind is ContactKind.EDGE)
    left, right = tips_below_corners(session.vertices, corner)
    return f"its tips {left:+.3g} R and {right:+.3g} R below the corners (left, right; negative: above them)"


def _kinetic(model: mujoco.MjModel, data: mujoco.MjData) -> float:
    mujoco.mj_energyVel(model, data)
    return float(data.energy[1])


def _settle(session) -> tuple[str | None, float | None]:
    """Withdraw the indenter and wait for rest: (divergence reason or None, time to rest or None)."""
    m, load = session.m, session.params.loading
    model, data = m.model, m.data
    mocap = data.mocap_pos[m.mocap]
    dt = session.params.numerics.timestep
    start_travel = m.start_y - float(mocap[1])
    retreat_time = RETREAT / load.speed
    shell_mass = float(np.sum(model.body_mass[m.chain[0] + m.chain[1]]))   # the links only: the mocap bodies weigh too
    rest_energy = 0.5 * shell_mass * (REST_FRACTION * load.speed) ** 2
    began, calm_since = data.time, None
    while data.time - began < retreat_time + SETTLE_TIME:
        elapsed = data.time - began
        travel = start_travel - load.speed * min(elapsed, retreat_time)
        if session.step % session.params.numerics.control_interval == 0:
            reason = session.contacts(travel, -load.speed if elapsed < retreat_time else 0.0)
            if reason is not None:
                return reason, None
            if elapsed >= retreat_time and _kinetic(model, data) < rest_energy:
                calm_since = data.time if calm_since is None else calm_since
                if data.time - calm_since >= REST_WINDOW:
                    # measured from the start of the withdrawal: a shell calm by the time the indenter is clear
                    # would otherwise read one control interval, whatever the run
                    return None, calm_since - began
            else:
                calm_since = None
        session.energy.step_to(model, data, m.mocap, m.start_y - (start_travel - load.speed * min(elapsed + dt, retreat_time)))
        session.step += 1
    return None, None


def hook_force(model: mujoco.MjModel, data: mujoco.MjData, equality: int) -> float:
    """The hook's pull on the shell, up (B/R²): the connect constraint's force along y.

    MuJoCo's connect rows are the three world axes of (point on body1 − point on body2); the row's
    constraint force along y is the force on body1, the shell (a test checks it against the sum of the
    contact forces on the shell while it is pulled slowly).
    """
    rows = np.nonzero((data.efc_type[:data.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY)
                      & (data.efc_id[:data.nefc] == equality))[0]
    return float(data.efc_force[rows[1]]) if len(rows) == 3 else 0.0


def _extract(session) -> Extraction:
    """Pull the resting shell out of the cavity by its middle vertex, with the pull-out's own energy account
    (the whole run's account at its end less the account at rest before it)."""
    model, data = session.m.model, session.m.data
    before = session.energy.balance(model, data)
    extraction = _pull(session)
    after = session.energy.balance(model, data)
    return dataclasses.replace(extraction, energy={name: after[name] - before[name] for name in after})


def turn_rest(session, angle: float) -> None:
    """Turn the resting shell by ``angle`` (rad, counter-clockwise) about the cavity's centre, at rest: its root
    link's slides and hinge carry the whole chain, so every point of it moves on a circle about that centre, and
    a shell lying along the wall stays along it (``Scenario.rest_turn``)."""
    m = session.m
    model, data = m.model, m.data
    cavity = next(o for o in session.params.scenario.obstacles if isinstance(o, HoleCavity))
    (cx, cy), _ = cavity.circle(m.layout)
    joints = [model.joint(name).id for name in ROOT_JOINTS]
    x, y, rz = (int(model.jnt_qposadr[j]) for j in joints)
    root = m.chain[1][0]
    px, py = (float(v) for v in data.xpos[root][:2])
    c, s = math.cos(angle), math.sin(angle)
    shift = np.array([cx + c * (px - cx) - s * (py - cy) - px, cy + s * (px - cx) + c * (py - cy) - py])
    # the slides run along the root link's own axes, which its natural arc turns off the world's (by half a link's
    # angle): a world shift written straight into them moved the shell by that angle times the shift, into the wall
    data.qpos[x] += float(data.xaxis[joints[0]][:2] @ shift)
    data.qpos[y] += float(data.xaxis[joints[1]][:2] @ shift)
    data.qpos[rz] += angle
    data.qvel[:] = 0.0
    mujoco.mj_forward(model, data)
    session.forget_shape()


def levelling_turn(vertices: np.ndarray) -> float:
    """The turn (rad, counter-clockwise) that brings the tips of a shell at ``vertices`` to one height: a rigid turn
    by θ takes the tips' difference d to a height difference d_x sin θ + d_y cos θ, zero at tan θ = −d_y / d_x."""
    dx, dy = (float(v) for v in vertices[-1][:2] - vertices[0][:2])
    return math.atan2(-dy, dx)


def _pull(session) -> Extraction:
    m, params = session.m, session.params
    load, num = params.loading, params.numerics
    model, data = m.model, m.data
    turn = params.scenario.rest_turn + (levelling_turn(session.vertices) if params.scenario.level_rest else 0.0)
    if turn:
        turn_rest(session, turn)
    equality = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_EQUALITY, HOOK)
    hook_mocap = int(model.body(HOOK_BODY).mocapid[0])
    hook = data.mocap_pos[hook_mocap]
    root = m.chain[1][0]
    # the indenter, withdrawn only RETREAT above the snap, is lifted out of the way (it does not touch the shell at
    # rest: the shell is inside the cavity); a shell pulled up would otherwise be jammed against it
    data.mocap_pos[m.mocap][1] = m.start_y + EXTRACT_LIMIT + 1.0
    hook[:] = data.xpos[root]
    start_y = float(hook[1])
    if params.friction.pulls_otherwise:
        session.use_friction(params.friction.pulling)
    data.eq_active[equality] = 1
    session.energy.hook_on()
    plate_top = max(p.centre[1] + getattr(p, "radius", 0.0) for p in m.layout.primitives if not p.moving)
    clear = plate_top + m.layout.capsule_radius
    cell = LoadCell(0.5 * num.record_spacing)
    travels: list[float] = []
    shapes: list[np.ndarray] = []
    normals: list[np.ndarray] = []
    forces: dict[int, float] = {}
    began, next_record = data.time, 0.0
    while True:
        rise = load.travel(data.time - began)
        if session.step % session.params.numerics.control_interval == 0:
            stretch = float(np.hypot(*(data.xpos[root][:2] - hook[:2])))
            if stretch > session.penetration_limit:
                # the shell no longer follows the hook: it is held (the pull then only stretches the hook's constraint)
                forces.update((i, mean) for i, mean, _, _ in cell.flush())
                return _extraction(travels, shapes, normals, forces, False, f"held: still in the hole after {rise:.3g} R of the "
                                   f"hook's travel, where the shell stopped following the hook")
            reason = session.contacts(rise, 0.0)
            if reason is not None and reason.startswith("a contact penetrates"):
                # the shell jams: the pull presses it through a corner before it comes out
                forces.update((i, mean) for i, mean, _, _ in cell.flush())
                return _extraction(travels, shapes, normals, forces, False, f"held: still in the hole after {rise:.3g} R of the "
                                   f"hook's travel, where {reason} (as far as the model goes)")
            if reason is not None:
                return _extraction(travels, shapes, normals, forces, False,
                                   f"diverged while pulling out, at {rise:.3g} R: {reason}")
            force = hook_force(model, data, equality)
            if session.on_pull is not None:
                session.on_pull(model, data, rise)
            if rise >= next_record - 1e-12:
                cell.expect(len(travels), rise)
                travels.append(rise)
                shapes.append(session.vertices)
                normals.append(session.snapshot.normal_force.copy())
                next_record += num.record_spacing
            forces.update((i, mean) for i, mean, _, _ in cell.sample(rise, force))
            if float(np.min(session.vertices[:, 1])) > clear:
                forces.update((i, mean) for i, mean, _, _ in cell.flush())
                return _extraction(travels, shapes, normals, forces, True, f"pulled out after {rise:.3g} R of the hook's travel")
            if rise > EXTRACT_LIMIT:
                forces.update((i, mean) for i, mean, _, _ in cell.flush())
                return _extraction(travels, shapes, normals, forces, False,
                                   f"still in the hole after {EXTRACT_LIMIT:g} R of the hook's travel")
        session.energy.step_to(model, data, hook_mocap, start_y + load.travel(data.time + num.timestep - began))
        session.step += 1


def _extraction(travels: list[float], shapes: list[np.ndarray], normals: list[np.ndarray], forces: dict[int, float],
                extracted: bool, message: str) -> Extraction:
    force = np.array([forces.get(i, math.nan) for i in range(len(travels))])
    return Extraction(np.array(travels), force, np.array(shapes), extracted, message, normal_force=np.array(normals))
