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
#: A contact slides when its tangential speed exceeds this fraction of the indenter speed.
SLIP_SPEED_FRACTION = 0.002
#: ... and its |F_t| is at least this fraction of μ F_n with the coefficient in force.
CONE_FRACTION = 0.95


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


def _vertices(data: mujoco.MjData, chain_bodies: list[list[int]], chord: float) -> np.ndarray:
    """Centreline vertices from the left tip to the right tip, (N+1, 2).

    Each link's body origin is its inner vertex; both middle links start at s = 0,
    so the left middle link's origin is skipped.  The tips are the outer ends of the last links.
    """
    left, right = chain_bodies
    inner = [data.xpos[b][:2] for b in reversed(left[1:])] + [data.xpos[b][:2] for b in right]
    tips = [data.xpos[b][:2] + chord * data.xmat[b].reshape(3, 3)[:2, 0] for b in (left[-1], right[-1])]
    return np.array([tips[0], *inner, tips[1]])


def _diverged(data: mujoco.MjData) -> str | None:
    if not (np.all(np.isfinite(data.qpos)) and np.all(np.isfinite(data.qvel))):
        return "non-finite state"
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


def simulate(params: RunParams, *, progress: Callable[[float], None] | None = None) -> RunOutput:
    """Lower the indenter from ε = 0 to eps_max and record the response.

    ``progress`` is called with the current ε at each record.  Divergence and
    snapping in end the run early with a status; they never raise.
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
    indenter_velocity = np.array([0.0, -num.speed])
    slip_speed = SLIP_SPEED_FRACTION * num.speed
    total_steps = int(math.ceil(num.eps_max / (num.speed * num.timestep)))
    record_every = max(1, int(round(num.record_spacing / (num.speed * num.timestep))))
    recorder = _Recorder()
    status, message = RunStatus.COMPLETED, f"reached eps_max = {num.eps_max:g}"
    mujoco.mj_forward(model, data)
    snapshot: ContactSnapshot | None = None
    slipping = np.zeros(4, dtype=bool)

    step = 0
    while True:
        eps = min(num.speed * data.time, num.eps_max)
        if step % CONTROL_INTERVAL == 0 or step % record_every == 0:
            snapshot = measure(model, data, index, layout, indenter_velocity)
            slipping = _sliding(snapshot, model.geom_friction[index.obstacle_geoms, 0], slip_speed)
            model.geom_friction[index.obstacle_geoms, 0] = np.where(slipping, kinetic, 1.0) * index.static_mu
        if step % record_every == 0 or step >= total_steps:
            vertices = _vertices(data, chain, layout.chord)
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
        data.mocap_pos[mocap][1] = start_y - num.speed * (data.time + num.timestep)
        mujoco.mj_step(model, data)
        step += 1
        reason = _diverged(data)
        if reason is not None:
            status, message = RunStatus.DIVERGED, f"diverged at eps = {eps:.4g}: {reason}"
            break
    return RunOutput(params, recorder.freeze(), status, message, step, time.perf_counter() - started, xml)


__all__ = ["CONTACT_NAMES", "Recording", "RunOutput", "RunStatus", "simulate"]
