"""Contact measurement: forces, ratios and slip velocities at the four named contacts.

Every quantity is for the *shell's* side of the contact, in units of R and B/R².
The tangent at each contact is the in-plane direction perpendicular to the
normal that points away from the axis at the tips, and along the shell toward
its own tip at the corners, so the signed ratio
F_t/F_n is directly the theory's η: η_i at the tips (positive: friction pushes the
tip outward, resisting inward slip) and η_e at the corners (positive: resisting
slip into the hole).  A positive tangential velocity means the shell's material
moves along that tangent relative to the obstacle: a tip sliding outward, or the
shell sliding out of the hole over a corner.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from .mjcf import INDENTER_LEFT, INDENTER_RIGHT, PIN_LEFT, PIN_RIGHT, ModelLayout

#: Public names of the four contacts, in the order of the measurement arrays.
CONTACT_NAMES = ("tip-left", "tip-right", "edge-left", "edge-right")
_OBSTACLE_OF = dict(zip(CONTACT_NAMES, (INDENTER_LEFT, INDENTER_RIGHT, PIN_LEFT, PIN_RIGHT)))


@dataclass(frozen=True)
class ContactIndex:
    """Lookups from geom ids to contacts and links, built once per model."""

    obstacle_slot: dict[int, int]      # obstacle geom id -> index into CONTACT_NAMES
    link_of_geom: dict[int, tuple[int, float, float, float, float]]  # shell geom id -> (body id, side sign, s of inner vertex, arc, chord)
    obstacle_geoms: np.ndarray         # geom ids in CONTACT_NAMES order
    static_mu: np.ndarray              # (4,) static friction of each obstacle

    @classmethod
    def of(cls, model: mujoco.MjModel, layout: ModelLayout) -> "ContactIndex":
        slots = {}
        geoms = []
        for slot, name in enumerate(CONTACT_NAMES):
            gid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, _OBSTACLE_OF[name])
            slots[gid] = slot
            geoms.append(gid)
        links = {}
        starts, chords = layout.link_starts, layout.chords
        for side, sign in (("r", 1.0), ("l", -1.0)):
            for k, arc in enumerate(layout.link_angles):
                name = layout.link_name(side, k)
                gid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name)
                links[gid] = (int(model.geom_bodyid[gid]), sign, float(starts[k]), arc, float(chords[k]))
        geoms = np.array(geoms)
        return cls(slots, links, geoms, model.geom_friction[geoms, 0].copy())


@dataclass(frozen=True)
class ContactSnapshot:
    """The four contacts at one instant: arrays of shape (4,) or (4, 2), in CONTACT_NAMES order.

    Where a contact is not active its entries are 0 (forces) or NaN (geometry).
    Several MuJoCo contacts with the same obstacle are summed (forces) and
    force-weighted (positions).
    """

    active: np.ndarray
    position: np.ndarray
    arclength: np.ndarray
    normal_force: np.ndarray
    tangential_force: np.ndarray
    tangential_velocity: np.ndarray
    indenter_force: float  # F_y on the indenter, both tips: the rescaled measurement


_FORCE = np.zeros(6)
_VEL = np.zeros(6)


@dataclass(frozen=True)
class _ContactReading:
    slot: int
    fn: float          # normal force on the shell
    ft: float          # in-plane tangential force on the shell along the signed tangent
    vt: float          # material tangential velocity relative to the obstacle
    fy: float          # y force on the shell (for the indenter's reaction)
    x: float
    y: float
    s: float           # signed arclength of the contact point


def _read(model: mujoco.MjModel, data: mujoco.MjData, index: ContactIndex, i: int,
          indenter_speed: float) -> _ContactReading | None:
    """One MuJoCo contact, in the shell's terms; None if it is not a shell-obstacle contact.

    Plain float arithmetic: this runs for every contact at every control step.
    """
    contact = data.contact[i]
    g1, g2 = int(contact.geom1), int(contact.geom2)
    if g1 in index.obstacle_slot:
        slot, shell_geom, sign = index.obstacle_slot[g1], g2, 1.0
    elif g2 in index.obstacle_slot:
        slot, shell_geom, sign = index.obstacle_slot[g2], g1, -1.0
    else:
        return None
    link = index.link_of_geom.get(shell_geom)
    if link is None:
        return None
    body, side_sign, s_vertex, arc, chord = link
    mujoco.mj_contactForce(model, data, i, _FORCE)
    frame = contact.frame
    # force on geom2 in world = frame.T @ f; the shell gets ``sign`` times it
    fx = sign * (frame[0] * _FORCE[0] + frame[3] * _FORCE[1] + frame[6] * _FORCE[2])
    fy = sign * (frame[1] * _FORCE[0] + frame[4] * _FORCE[1] + frame[7] * _FORCE[2])
    # in-plane normal, from the obstacle into the shell
    nx, ny = sign * frame[0], sign * frame[1]
    norm = math.hypot(nx, ny)
    nx, ny = nx / norm, ny / norm
    xmat = data.xmat[body]
    ax, ay = xmat[0], xmat[3]  # the link's axis, pointing along the shell toward its tip
    # tangent sign: outward (away from the axis) at the tips, toward the tip at the corners
    tx, ty = -ny, nx
    if (tx * side_sign if slot < 2 else tx * ax + ty * ay) < 0:
        tx, ty = -tx, -ty
    px, py = contact.pos[0], contact.pos[1]
    ox, oy = data.xpos[body][0], data.xpos[body][1]
    lx, ly = px - ox, py - oy
    along = min(max((lx * ax + ly * ay) / chord, 0.0), 1.0)
    mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_BODY, body, _VEL, 0)
    wz = _VEL[2]
    vx, vy = _VEL[3] - wz * ly, _VEL[4] + wz * lx
    if slot < 2:
        vy += indenter_speed  # relative to the indenter, which moves down at indenter_speed
    return _ContactReading(slot, fx * nx + fy * ny, fx * tx + fy * ty, vx * tx + vy * ty, fy, px, py,
                           side_sign * (s_vertex + along * arc))


def measure(model: mujoco.MjModel, data: mujoco.MjData, index: ContactIndex, indenter_speed: float) -> ContactSnapshot:
    """The four named contacts now.  ``indenter_speed`` is the indenter's downward speed."""
    normal = np.zeros(4)
    tangential = np.zeros(4)
    velocity = np.zeros(4)
    weighted_pos = np.zeros((4, 2))
    weighted_s = np.zeros(4)
    indenter_force = 0.0
    for i in range(data.ncon):
        c = _read(model, data, index, i, indenter_speed)
        if c is None:
            continue
        normal[c.slot] += c.fn
        tangential[c.slot] += c.ft
        velocity[c.slot] += c.fn * c.vt
        weighted_pos[c.slot, 0] += c.fn * c.x
        weighted_pos[c.slot, 1] += c.fn * c.y
        weighted_s[c.slot] += c.fn * c.s
        if c.slot < 2:
            indenter_force -= c.fy
    active = normal > 0
    safe = np.where(active, normal, 1.0)
    nan = np.where(active, 1.0, np.nan)
    return ContactSnapshot(
        active=active,
        position=weighted_pos / safe[:, None] * nan[:, None],
        arclength=weighted_s / safe * nan,
        normal_force=normal,
        tangential_force=tangential,
        tangential_velocity=np.where(active, velocity / safe, 0.0),
        indenter_force=indenter_force,
    )
