"""The quasi-static indentation loop in MuJoCo.

The indenter (a mocap body) moves down at constant speed; every
``CONTROL_INTERVAL`` steps the contacts are measured, the friction of each
obstacle is switched between static and kinetic by whether its contact slides,
and at every ``record_spacing`` in ε a sample is recorded.
"""

from __future__ import annotations

import enum
import math
import time
from dataclasses import dataclass
from typing import Callable

import mujoco
import numpy as np

from .contacts import CONTACT_NAMES, ContactIndex, ContactSnapshot, measure
from .mjcf import ModelLayout, build_mjcf
from .params import RunParams

#: Steps between contact checks (friction switching and slip detection).
CONTROL_INTERVAL = 10
#: A contact slides when its tangential speed exceeds a fraction of the indenter speed, per
#: contact in CONTACT_NAMES order (tips, then corners).  Each sits above MuJoCo's creep well
#: inside the cone (measured with mu = 5: tips 3-4 % of the indenter speed, p95 6.5 %; corners
#: exactly 0) and below the slowest real slide: a corner on its cone at small Psi slides out of
#: the hole at only 0.6-1 % of the indenter speed, which a 5 % threshold missed
#: (tests/test_simulate.py::test_slow_corner_slide_is_slip).
SLIP_SPEED_FRACTION = np.array([0.05, 0.05, 0.002, 0.002])
#: ... and its |F_t| is at least this fraction of μ F_n with the coefficient in force.
CONE_FRACTION = 0.99
#: No slip is detected before this ε: while the contacts form, the shell's inertia
#: (the indenter accelerates through its ramp) is several per cent of the elastic
#: force, and a tip can skid for an instant (tests/test_simulate.py measures it).
SETTLE_EPS = 0.01
#: Divergence: a contact deeper than this fraction of the capsule radius (t/2).
PENETRATION_FRACTION = 0.5


class RunStatus(str, enum.Enum):
    COMPLETED = "completed"
    SNAPPED_IN = "snapped_in"
    DIVERGED = "diverged"


@dataclass(frozen=True)
class Recording:
    """Samples at a fixed ε spacing.  n samples; contact arrays are (n, 4) in CONTACT_NAMES order.

    Lengths are in units of R, forces in B/R².  ``force`` is F_y R²/B on the
    indenter (both tips); ``ratio`` is the signed F_t / (μ_static F_n) (so ±1 is the
    static cone); ``vertices`` (n, N+1, 2) is the shell's centreline polygon.
    """

    eps: np.ndarray
    time: np.ndarray
    force: np.ndarray
    tip_left: np.ndarray
    tip_right: np.ndarray
    vertices: np.ndarray
    active: np.ndarray
    position: np.ndarray
    arclength: np.ndarray
    normal_force: np.ndarray
    tangential_force: np.ndarray
    ratio: np.ndarray
    tangential_velocity: np.ndarray
    slipping: np.ndarray


@dataclass(frozen=True)
class Frame:
    """The state at one instant, for playback (see ``mcaplog``); units of R and B/R²."""

    time: float
    eps: float
    force: float
    vertices: np.ndarray      # (N+1, 2) centreline, left tip to right tip
    indenter_face: float      # y of the indenter's face
    contacts: ContactSnapshot
    slipping: np.ndarray      # (4,) bool


@dataclass(frozen=True)
class RunOutput:
    params: RunParams
    recording: Recording
    status: RunStatus
    message: str
    steps: int
    wall_time: float
    mjcf: str


class _Recorder:
    def __init__(self) -> None:
        self.rows: dict[str, list] = {name: [] for name in Recording.__dataclass_fields__}

    def add(self, **values) -> None:
        for key, value in values.items():
            self.rows[key].append(value)

    def freeze(self) -> Recording:
        return Recording(**{k: np.array(v, dtype=bool if k in ("active", "slipping") else float)
                            for k, v in self.rows.items()})


def _vertices(data: mujoco.MjData, chain_bodies: list[list[int]], tip_chord: float) -> np.ndarray:
    """Centreline vertices from the left tip to the right tip, (N+1, 2).

    Each link's body origin is its inner vertex; both middle links start at s = 0,
    so the left middle link's origin is skipped.  The tips are the outer ends of the last links.
    """
    left, right = chain_bodies
    inner = [data.xpos[b][:2] for b in reversed(left[1:])] + [data.xpos[b][:2] for b in right]
    tips = [data.xpos[b][:2] + tip_chord * data.xmat[b].reshape(3, 3)[:2, 0] for b in (left[-1], right[-1])]
    return np.array([tips[0], *inner, tips[1]])


def indenter_travel(time_: float, speed: float, ramp_time: float) -> float:
    """Indenter displacement: speed rising as (1 − cos)/2 over ramp_time, then constant."""
    if time_ >= ramp_time:
        return speed * (time_ - 0.5 * ramp_time)
    return 0.5 * speed * (time_ - ramp_time / math.pi * math.sin(math.pi * time_ / ramp_time))


def indenter_speed(time_: float, speed: float, ramp_time: float) -> float:
    """d(indenter_travel)/dt."""
    if time_ >= ramp_time:
        return speed
    return 0.5 * speed * (1.0 - math.cos(math.pi * time_ / ramp_time))


def _travel_time(travel: float, speed: float, ramp_time: float) -> float:
    """The time at which indenter_travel reaches ``travel`` (by bisection within the ramp)."""
    if travel >= 0.5 * speed * ramp_time:
        return travel / speed + 0.5 * ramp_time
    lo, hi = 0.0, ramp_time
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if indenter_travel(mid, speed, ramp_time) < travel else (lo, mid)
    return hi


def _diverged(data: mujoco.MjData, penetration_limit: float) -> str | None:
    if not (np.all(np.isfinite(data.qpos)) and np.all(np.isfinite(data.qvel))):
        return "non-finite state"
    if data.ncon and (deepest := -float(np.min(data.contact.dist[:data.ncon]))) > penetration_limit:
        return f"a contact penetrates {deepest:.3g} R, beyond {penetration_limit:.3g} R (half the strip's thickness)"
    for warning in (mujoco.mjtWarning.mjWARN_BADQACC, mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADQVEL):
        if data.warning[warning].number > 0:
            return f"MuJoCo warning {warning.name}"
    return None


def _sliding(snapshot: ContactSnapshot, current_mu: np.ndarray, slip_speed: float) -> np.ndarray:
    """A contact slides when it is on its current friction cone and moves tangentially.

    MuJoCo's soft contacts creep slightly inside the cone, so velocity alone is not
    enough; and a contact can touch the cone for an instant without moving, so the
    ratio alone is not either.
    """
    on_cone = np.abs(snapshot.tangential_force) >= CONE_FRACTION * current_mu * snapshot.normal_force
    return snapshot.active & on_cone & (np.abs(snapshot.tangential_velocity) > slip_speed)


def simulate(params: RunParams, *, progress: Callable[[float], None] | None = None,
             on_frame: Callable[[Frame], None] | None = None, frame_interval: float = 0.1) -> RunOutput:
    """Lower the indenter from ε = 0 to eps_max and record the response.

    ``progress`` is called with the current ε at each record; ``on_frame`` with a
    Frame every ``frame_interval`` of simulated time (at the first control step
    after it).  Divergence and snapping in end the run early with a status; they never raise.
    """
    started = time.perf_counter()
    num = params.numerics
    xml = build_mjcf(params)
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    layout = ModelLayout.of(params)
    index = ContactIndex.of(model, layout)
    half = layout.segments // 2
    chain = [[model.body(layout.link_name(side, k)).id for k in range(half)] for side in ("l", "r")]
    mocap = int(model.body("indenter").mocapid[0])
    start_y = float(data.mocap_pos[mocap][1])
    kinetic = params.friction.kinetic_ratio or 1.0
    slip_speed = SLIP_SPEED_FRACTION * num.speed
    total_steps = int(math.ceil(_travel_time(num.eps_max, num.speed, num.ramp_time) / num.timestep))
    recorder = _Recorder()
    status, message = RunStatus.COMPLETED, f"reached eps_max = {num.eps_max:g}"
    mujoco.mj_forward(model, data)
    snapshot: ContactSnapshot | None = None
    slipping = np.zeros(4, dtype=bool)
    next_record = 0.0
    next_frame = 0.0
    tip_chord = float(layout.chords[-1])
    # A sound run's deepest contact is 1.6e-4 R at every point and thickness tried (README); a contact
    # halfway through the strip means the contact solver has lost the shell.
    penetration_limit = PENETRATION_FRACTION * layout.capsule_radius

    step = 0
    while True:
        eps = min(indenter_travel(data.time, num.speed, num.ramp_time), num.eps_max)
        due = eps >= next_record - 1e-12 or step >= total_steps
        if step % CONTROL_INTERVAL == 0 or due:
            reason = _diverged(data, penetration_limit)  # NaN and MuJoCo's warnings persist: a check per interval suffices
            if reason is not None:
                status, message = RunStatus.DIVERGED, f"diverged at eps = {eps:.4g}: {reason}"
                break
            snapshot = measure(model, data, index, indenter_speed(data.time, num.speed, num.ramp_time))
            slipping = _sliding(snapshot, model.geom_friction[index.obstacle_geoms, 0], slip_speed) & (eps >= SETTLE_EPS)
            model.geom_friction[index.obstacle_geoms, 0] = np.where(slipping, kinetic, 1.0) * index.static_mu
            vertices = _vertices(data, chain, tip_chord)
            if on_frame is not None and data.time >= next_frame - 1e-12:
                next_frame += frame_interval
                on_frame(Frame(data.time, eps, snapshot.indenter_force, vertices,
                               layout.indenter_face_start - eps, snapshot, slipping.copy()))
        if due:
            next_record += num.record_spacing
            safe_normal = np.where(snapshot.active, snapshot.normal_force, np.nan)
            recorder.add(
                eps=eps, time=data.time, force=snapshot.indenter_force,
                tip_left=vertices[0], tip_right=vertices[-1], vertices=vertices,
                active=snapshot.active, position=snapshot.position, arclength=snapshot.arclength,
                normal_force=snapshot.normal_force, tangential_force=snapshot.tangential_force,
                ratio=snapshot.tangential_force / (index.static_mu * safe_normal),
                tangential_velocity=snapshot.tangential_velocity, slipping=slipping,
            )
            if progress is not None:
                progress(eps)
            if vertices[0][1] < layout.pin_y and vertices[-1][1] < layout.pin_y:
                status, message = RunStatus.SNAPPED_IN, f"both tips passed the mouth at eps = {eps:.4g}"
                break
        if step >= total_steps:
            break
        data.mocap_pos[mocap][1] = start_y - indenter_travel(data.time + num.timestep, num.speed, num.ramp_time)
        mujoco.mj_step(model, data)
        step += 1
    return RunOutput(params, recorder.freeze(), status, message, step, time.perf_counter() - started, xml)


__all__ = ["CONTACT_NAMES", "Frame", "Recording", "RunOutput", "RunStatus", "simulate"]
