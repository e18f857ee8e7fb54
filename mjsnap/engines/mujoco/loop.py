"""The quasi-static indentation loop in MuJoCo.

The moving obstacles (a mocap body) follow the scenario's loading; every
``Numerics.control_interval`` steps the contacts are measured, the friction of each
obstacle is switched between static and kinetic by whether its contact slides,
and at every ``record_spacing`` in ε a sample is recorded.
"""

from __future__ import annotations

import dataclasses
import math
import time
from typing import Callable

import mujoco
import numpy as np

from ...params import RunParams
from ...scenario import ContactKind, Friction
from ..recording import CurveRecorder, EngineRun, Frame, Insertion, LoadCell, RunStatus
from .build import MOVING_BODY, build_mjcf
from .contacts import ContactIndex, ContactSnapshot, measure
from .energy import EnergyAccount
from .layout import ModelLayout
from .messages import caught_warnings
from .numerics import CONTROL_INTERVAL  # noqa: F401 - the default cadence, also read from here
from .pins import PinOwners
from .wall_hold import WallHold

#: A contact slides when its tangential speed exceeds a fraction of the indenter speed, by contact kind.
#: Each sits above MuJoCo's creep well inside the cone (measured with mu = 5: tips 3-4 % of the indenter
#: speed, p95 6.5 %; corners exactly 0) and below the slowest real slide: a corner on its cone at small Psi
#: slides out of the hole at only 0.6-1 % of the indenter speed, which a 5 % threshold missed
#: (tests/test_simulate.py::test_slow_corner_slide_is_slip).
#: The cavity's wall is the corner's kind of contact (a fixed capsule on the shell's): the corner's threshold.
SLIP_SPEED_FRACTION = {ContactKind.TIP: 0.05, ContactKind.EDGE: 0.002, ContactKind.WALL: 0.002}
#: ... and its |F_t| is at least this fraction of μ F_n with the coefficient in force.
CONE_FRACTION = 0.99
#: No slip is detected before this ε: while the contacts form, the shell's inertia
#: (the indenter accelerates through its ramp) is several per cent of the elastic
#: force, and a tip can skid for an instant (tests/test_simulate.py measures it).
SETTLE_EPS = 0.01
#: Divergence: a contact deeper than this fraction of the capsule radius (t/2).
PENETRATION_FRACTION = 0.5
#: The arch's shell has left its plate when no end touches it at this many records in a row (0.01 in ε at the
#: default spacing: longer than a contact's momentary drop-out) past ``RELEASE_AFTER`` (the contacts have formed).
RELEASE_RECORDS, RELEASE_AFTER = 5, SETTLE_EPS


def _vertices(data: mujoco.MjData, chain: "_ChainIndex") -> np.ndarray:
    """Centreline vertices from the left tip to the right tip, (N+1, 2).

    Each link's body origin is its inner vertex; both middle links start at s = 0,
    so the left middle link's origin is skipped.  The tips are the outer ends of the last links
    (along each last link's x axis: its rotation matrix's first column, elements 0 and 3).
    Index arrays built once, not a loop over bodies: this runs at every control step.
    """
    out = np.empty((chain.inner.size + 2, 2))
    out[1:-1] = data.xpos[chain.inner, :2]
    out[[0, -1]] = data.xpos[chain.ends, :2] + chain.tip_chord * data.xmat[chain.ends][:, [0, 3]]
    return out


class _ChainIndex:
    """The link bodies in the order of the centreline's inner vertices, and the two last links."""

    def __init__(self, chain_bodies: list[list[int]], tip_chord: float) -> None:
        left, right = chain_bodies
        self.inner = np.array(left[:0:-1] + right)
        self.ends = np.array([left[-1], right[-1]])
        self.tip_chord = tip_chord


#: MuJoCo's warnings that make a run wrong: a bad state, or constraints dropped for want of arena memory.
_STATE_WARNINGS = (mujoco.mjtWarning.mjWARN_BADQACC, mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADQVEL,
                   mujoco.mjtWarning.mjWARN_CONTACTFULL, mujoco.mjtWarning.mjWARN_CNSTRFULL)


_STATE_WARNING_IDS = np.array([int(w) for w in _STATE_WARNINGS])


def _diverged(data: mujoco.MjData, penetration_limit: float) -> str | None:
    if not (math.isfinite(data.qpos.sum()) and math.isfinite(data.qvel.sum())):   # a NaN or an inf carries to the sum
        return "non-finite state"
    if data.ncon and (deepest := -float(data.contact.dist[:data.ncon].min())) > penetration_limit:
        return f"a contact penetrates {deepest:.3g} R, beyond {penetration_limit:.3g} R (half the strip's thickness)"
    if data.warning.number[_STATE_WARNING_IDS].any():   # one array read; a struct per warning cost 7 µs a control step
        for warning in _STATE_WARNINGS:
            if data.warning[warning].number > 0:
                return f"MuJoCo warning {warning.name}"
    return None


def _sliding(snapshot: ContactSnapshot, current_mu: np.ndarray, slip_speed: np.ndarray) -> np.ndarray:
    """A contact slides when it is on its current friction cone and moves tangentially.

    MuJoCo's soft contacts creep slightly inside the cone, so velocity alone is not
    enough; and a contact can touch the cone for an instant without moving, so the
    ratio alone is not either.
    """
    on_cone = np.abs(snapshot.tangential_force) >= CONE_FRACTION * current_mu * snapshot.normal_force
    return snapshot.active & on_cone & (np.abs(snapshot.tangential_velocity) > slip_speed)


class _Model:
    """The compiled model and the handles the loop keeps (looked up once, never by name in the loop)."""

    def __init__(self, params: RunParams) -> None:
        self.xml = build_mjcf(params)
        self.model = mujoco.MjModel.from_xml_string(self.xml)
        self.data = mujoco.MjData(self.model)
        self.layout = ModelLayout.of(params)
        self.roles = params.scenario.roles
        self.index = ContactIndex.of(self.model, self.layout, self.roles)
        half = self.layout.segments // 2
        self.chain = [[self.model.body(self.layout.link_name(side, k)).id for k in range(half)] for side in ("l", "r")]
        self.mocap = int(self.model.body(MOVING_BODY).mocapid[0])
        self.start_y = float(self.data.mocap_pos[self.mocap][1])
        self.vertex_bodies = _ChainIndex(self.chain, float(self.layout.chords[-1]))
        self.pins = PinOwners.of(self.model, self.layout, self.index)
        self.wall_hold = WallHold.of(self.index, params.numerics)


def simulate(params: RunParams, *, progress: Callable[[float], None] | None = None,
             on_frame: Callable[[Frame], None] | None = None, frame_interval: float = 0.1,
             on_pull: Callable[[mujoco.MjModel, mujoco.MjData, float], None] | None = None) -> EngineRun:
    """Follow the scenario's loading from ε = 0 to eps_max and record the response.

    ``progress`` is called with the current ε at each record; ``on_frame`` with a
    Frame every ``frame_interval`` of simulated time (at the first control step
    after it).  ``on_pull`` is called with the model, the data and the hook's travel (R) at each control step of a
    pull-out, before the step: a probe that reads the solver's state there (``contacts.WallFrictionProbe``).
    Divergence and snapping in end the run early with a status; they never raise.
    MuJoCo's own warnings end up in the run's message, not on the terminal.
    """
    with caught_warnings() as caught:
        run = _simulate(params, progress, on_frame, frame_interval, on_pull)
    if caught:
        run = dataclasses.replace(run, message=f"{run.message}; MuJoCo: {caught[0]}"
                                  + (f" (and {len(caught) - 1} more)" if len(caught) > 1 else ""))
    return run


class _Session:
    """One run's model and what its control steps keep between them: the friction state, the recorder,
    the load cell and the energy account.  The phases (push, settle, extract) drive it."""

    def __init__(self, params: RunParams, progress, on_frame, frame_interval: float, on_pull=None) -> None:
        self.params = params
        self.m = _Model(params)
        num, load = params.numerics, params.loading
        self.kinetic = params.friction.kinetic_ratio or 1.0
        self.slip_speed = np.array([SLIP_SPEED_FRACTION[r.kind] for r in self.m.roles]) * load.nominal_speed
        self.recorder = CurveRecorder(self.m.roles)
        self.load_cell = LoadCell(0.5 * num.record_spacing)
        # A sound run's deepest contact is 1.6e-4 R at every point and thickness tried (README); a contact
        # halfway through the strip means the contact solver has lost the shell.
        self.penetration_limit = PENETRATION_FRACTION * self.m.layout.capsule_radius
        # the scenario's μ per slot: MuJoCo stores μ = 0 as its floor 1e-5, which is no cone to measure against
        self.declared_mu = np.array([params.friction.static(role) for role in self.m.index.roles])
        self.progress, self.on_frame, self.frame_interval, self.on_pull = progress, on_frame, frame_interval, on_pull
        self.snapshot: ContactSnapshot | None = None
        self.slipping = np.zeros(len(self.m.roles), dtype=bool)
        self.mu_in_force = self.m.index.slot_mu.copy()   # per slot, as the model holds it: static until a slide
        self._vertices: np.ndarray | None = None   # the shape at the last control step, made when first asked for
        self.next_record = 0.0
        # the arch's shell off its plate: records in a row without a contact on a moving obstacle (``released``)
        self.unloaded_records = 0
        self.moving_slots = np.asarray(self.m.index.moving, dtype=bool)
        self.next_frame = 0.0
        self.step = 0
        # only a run until the snap reports its energy: the default push does not pay for the account
        self.energy = (EnergyAccount(self.m.model, self.m.mocap, couples=self.m.pins is not None)
                       if params.scenario.until != "eps_max" else None)

    def control(self, eps: float, speed: float, due: bool) -> str | None:
        """A control step of the push: contacts, friction and frame, and the load cell's sample at ``eps``;
        the divergence reason if the run has diverged."""
        m, data = self.m, self.m.data
        reason = _diverged(data, self.penetration_limit)  # NaN and MuJoCo's warnings persist: a check per interval suffices
        if reason is not None:
            return reason
        snapshot = self.snapshot = measure(m.model, data, m.index, speed)
        self.follow_contacts()
        if due:
            self.load_cell.expect(len(self.recorder), eps)
        self.recorder.set_force(self.load_cell.sample(eps, snapshot.indenter_force))
        self.switch_friction(eps, SETTLE_EPS)
        return None

    def contacts(self, eps: float, speed: float) -> str | None:
        """A control step after the push (no load cell); the divergence reason if the run has diverged."""
        reason = _diverged(self.m.data, self.penetration_limit)
        if reason is not None:
            return reason
        self.snapshot = measure(self.m.model, self.m.data, self.m.index, speed)
        self.follow_contacts()
        self.switch_friction(eps, -math.inf)
        # the settling and the pull-out read the shape after later steps: it is this control step's
        self._vertices = _vertices(self.m.data, self.m.vertex_bodies)
        return None

    def follow_contacts(self) -> None:
        """Each pin to the link it is over, its couple across the nearer joint (``pins``), and the wall's friction
        reference by whether each tip is held (``wall_hold``), from this control step's contacts: the next step's
        collision meets the link, and its hinge forces and the wall's reference match it."""
        if self.m.pins is not None:
            self.m.pins.follow(self.m.model, self.m.data, self.snapshot)
        if self.m.wall_hold is not None:   # read with the coefficients the snapshot was taken under
            self.m.wall_hold.follow(self.m.model, self.snapshot, self.mu_in_force)

    def use_friction(self, friction: Friction) -> None:
        """From the next control step on, every contact has ``friction``'s coefficients (the pull-out's,
        ``Friction.pulling``): the model's (MuJoCo keeps μ = 0 as mjMINMU), the cones slips are read against,
        and the kinetic ratio.  Each contact starts held; a slide is found again at the next control step."""
        index = self.m.index
        declared = np.array([friction.static(role) for role in index.roles])
        self.m.index = dataclasses.replace(index, slot_mu=np.maximum(declared, mujoco.mjMINMU))
        self.declared_mu, self.kinetic = declared, friction.kinetic_ratio or 1.0
        self.m.index.set_friction(self.m.model, self.m.index.slot_mu)
        self.mu_in_force = self.m.index.slot_mu.copy()

    def switch_friction(self, eps: float, detect_from: float) -> None:
        """Static or kinetic friction at each contact by whether it slides; the shape; a frame if one is due."""
        m, data, snapshot = self.m, self.m.data, self.snapshot
        index = m.index
        self.slipping = _sliding(snapshot, self.mu_in_force, self.slip_speed) & (eps >= detect_from)
        mu = np.where(self.slipping, self.kinetic, 1.0) * index.slot_mu
        if not np.array_equal(mu, self.mu_in_force):   # a write touches every pair (hundreds): only on a change
            index.set_friction(m.model, mu)
            self.mu_in_force = mu
        self._vertices = None
        if self.on_frame is not None and data.time >= self.next_frame - 1e-12:
            self.next_frame += self.frame_interval
            self.on_frame(Frame(data.time, eps, snapshot.indenter_force, self.vertices, m.start_y - data.mocap_pos[m.mocap][1],
                                snapshot.active, snapshot.position, snapshot.normal_force, snapshot.tangential_force,
                                snapshot.normal, snapshot.tangent, self.slipping.copy()))

    def forget_shape(self) -> None:
        """The shape is to be read again: the shell was moved between control steps (``insertion.turn_rest``)."""
        self._vertices = None

    @property
    def vertices(self) -> np.ndarray:
        """The shell's centreline at the last control step.  The push makes it only where it is read, before the
        next step (a record, a frame): most of its control steps only switch friction, and the shape cost 8 µs."""
        if self._vertices is None:
            self._vertices = _vertices(self.m.data, self.m.vertex_bodies)
        return self._vertices

    def record(self, eps: float) -> None:
        """A sample of the curve at ``eps``, from the last control step."""
        snapshot, data = self.snapshot, self.m.data
        self.next_record += self.params.numerics.record_spacing
        # F_t/(μ F_n) where it means something: a contact that touches, with a cone (μ > 0); else NaN.
        cone = self.declared_mu * snapshot.normal_force
        defined = snapshot.active & (cone > 0)
        ratio = np.divide(snapshot.tangential_force, cone, out=np.full(cone.shape, np.nan), where=defined)
        vertices = self.vertices
        self.recorder.add(
            eps=eps, time=data.time, force=np.nan, force_min=np.nan, force_max=np.nan,   # the load cell fills these
            tip_left=vertices[0], tip_right=vertices[-1], vertices=vertices,
            active=snapshot.active, position=snapshot.position, arclength=snapshot.arclength,
            normal_force=snapshot.normal_force, tangential_force=snapshot.tangential_force,
            ratio=ratio,
            tangential_velocity=snapshot.tangential_velocity, slipping=self.slipping,
        )
        touching = bool(snapshot.active[self.moving_slots].any())
        self.unloaded_records = 0 if touching or eps < RELEASE_AFTER else self.unloaded_records + 1
        if self.progress is not None:
            self.progress(eps)

    def released(self) -> bool:
        """Whether the arch's shell has left its plate: no end has touched it for ``RELEASE_RECORDS`` records.
        Only the arch: a hole's shell that leaves the indenter has folded in, which is a mode, not an end."""
        return self.params.scenario.setup == "arch" and self.unloaded_records >= RELEASE_RECORDS

    def finish(self, status: RunStatus, message: str, started: float, insertion=None) -> EngineRun:
        self.recorder.set_force(self.load_cell.flush())
        return EngineRun(self.recorder.freeze(), status, message, self.step, time.perf_counter() - started, self.m.xml,
                         SETTLE_EPS, insertion)


def _push(session: _Session) -> tuple[RunStatus, str]:
    """Lower the indenter by the loading to eps_max, until the run diverges, the shell snaps in or is squashed."""
    params, m = session.params, session.m
    num, load = params.numerics, params.loading
    model, data, layout = m.model, m.data, m.layout
    obstacles = params.scenario.obstacles
    total_steps = int(math.ceil(load.time_to(load.eps_max) / num.timestep))
    status, message = RunStatus.COMPLETED, f"reached eps_max = {load.eps_max:g}"
    # Hot path: the indenter's travel is computed once per step (the next step's is this step's target:
    # MuJoCo advances time by the same addition), and the mocap row is a view written in place.  Between control
    # steps an inner loop only moves the indenter and steps, until the next control step or a record falls due.
    dt, eps_max, interval = num.timestep, load.eps_max, num.control_interval
    mocap, start_y, travel_at, step_once = data.mocap_pos[m.mocap], m.start_y, load.travel, mujoco.mj_step
    travel = travel_at(data.time)
    account = session.energy
    step = session.step
    while True:
        eps = min(travel, eps_max)
        due = eps >= session.next_record - 1e-12 or step >= total_steps
        if step % interval == 0 or due:
            reason = session.control(eps, load.speed_at(data.time), due)
            if reason is not None:
                return RunStatus.DIVERGED, f"diverged at eps = {eps:.4g}: {reason}"
        if due:
            session.record(eps)
            if any(o.snapped_in(session.vertices, layout) for o in obstacles):
                return RunStatus.SNAPPED_IN, f"both tips passed the mouth at eps = {eps:.4g}"
            if any(o.squashed(session.vertices, layout) for o in obstacles):
                return RunStatus.SQUASHED, f"squashed onto the plate at eps = {eps:.4g}"
            if session.released():
                return RunStatus.RELEASED, (f"the shell left the plate at eps = {eps:.4g}: no end has touched it for "
                                            f"{RELEASE_RECORDS} records, and nothing pushes on the shell")
        if step >= total_steps:
            break
        last = min(step - step % interval + interval, total_steps)
        # the travel at which the next record falls due (never, past eps_max: then only the last step's)
        due_at = session.next_record - 1e-12 if eps_max >= session.next_record - 1e-12 else math.inf
        while True:
            travel = travel_at(data.time + dt)
            if account is None:
                mocap[1] = start_y - travel
                step_once(model, data)
            else:
                account.step_to(model, data, m.mocap, start_y - travel)
            step += 1
            session.step = step
            if step >= last or travel >= due_at:
                break
    if params.scenario.until != "eps_max":
        at_plate = abs(eps_max - params.scenario.plate_eps) < 1e-9
        where = "one strip thickness above the plate" if at_plate else "the eps_max asked for, above the plate"
        message = f"the indenter reached eps = {eps_max:g} ({where}) before the shell snapped in"
    return status, message


def _simulate(params: RunParams, progress, on_frame, frame_interval: float, on_pull) -> EngineRun:
    started = time.perf_counter()
    session = _Session(params, progress, on_frame, frame_interval, on_pull)
    try:
        mujoco.mj_forward(session.m.model, session.m.data)   # inside: MuJoCo can give up on the first pass too
        status, message = _push(session)
        if params.scenario.until == "eps_max":
            return session.finish(status, message, started)
        from .insertion import after_push

        return after_push(session, status, message, started)
    except mujoco.FatalError as error:   # MuJoCo gave up on a step (e.g. its arena): the run failed, with what it had
        eps = float(session.recorder.rows["eps"][-1]) if len(session.recorder) else 0.0
        energy = session.energy.balance(session.m.model, session.m.data) if session.energy is not None else None
        return session.finish(RunStatus.DIVERGED, f"diverged after eps = {eps:.4g}: MuJoCo stopped: "
                              f"{str(error).splitlines()[0]}", started,
                              None if energy is None else Insertion(None, False, None, None, energy))
