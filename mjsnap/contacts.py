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
    link_of_geom: dict[int, tuple[int, int, float]]  # shell geom id -> (body id, side sign, arclength of vertex)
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
        for side, sign in (("r", 1.0), ("l", -1.0)):
            for k in range(layout.segments // 2):
                name = layout.link_name(side, k)
                gid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name)
                links[gid] = (int(model.geom_bodyid[gid]), sign, k * layout.dtheta)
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


def measure(model: mujoco.MjModel, data: mujoco.MjData, index: ContactIndex, layout: ModelLayout,
            indenter_velocity: np.ndarray) -> ContactSnapshot:
    normal = np.zeros(4)
    tangential = np.zeros(4)
    velocity = np.zeros(4)
    weighted_pos = np.zeros((4, 2))
    weighted_s = np.zeros(4)
    indenter_force = 0.0
    for i in range(data.ncon):
        contact = data.contact[i]
        g1, g2 = int(contact.geom1), int(contact.geom2)
        if g1 in index.obstacle_slot:
            slot, shell_geom, sign_to_shell = index.obstacle_slot[g1], g2, 1.0
        elif g2 in index.obstacle_slot:
            slot, shell_geom, sign_to_shell = index.obstacle_slot[g2], g1, -1.0
        else:
            continue
        if shell_geom not in index.link_of_geom:
            continue
        mujoco.mj_contactForce(model, data, i, _FORCE)
        frame = contact.frame.reshape(3, 3)
        on_geom2 = frame.T @ _FORCE[:3]
        on_shell = sign_to_shell * on_geom2
        # normal pointing from the obstacle into the shell
        n_hat = sign_to_shell * frame[0]
        n_hat = n_hat[:2] / np.linalg.norm(n_hat[:2])
        body, side_sign, s_vertex = index.link_of_geom[shell_geom]
        link_axis = data.xmat[body].reshape(3, 3)[:2, 0]  # points along the shell toward its tip
        # reference direction: outward (away from the axis) at the tips, toward the tip at the corners
        reference = np.array([side_sign, 0.0]) if slot < 2 else link_axis
        t_hat = np.array([-n_hat[1], n_hat[0]])
        if t_hat @ reference < 0:
            t_hat = -t_hat
        point = contact.pos[:2]
        along = float((point - data.xpos[body][:2]) @ link_axis)
        s = side_sign * (s_vertex + np.clip(along / layout.chord, 0.0, 1.0) * layout.dtheta)
        mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_BODY, body, _VEL, 0)
        lever = np.append(point - data.xpos[body][:2], 0.0)
        material_velocity = _VEL[3:5] + np.cross(_VEL[:3], lever)[:2]
        obstacle_velocity = indenter_velocity if slot < 2 else np.zeros(2)
        fn = float(on_shell[:2] @ n_hat)
        normal[slot] += fn
        tangential[slot] += float(on_shell[:2] @ t_hat)
        velocity[slot] += fn * float((material_velocity - obstacle_velocity) @ t_hat)
        weighted_pos[slot] += fn * point
        weighted_s[slot] += fn * s
        if slot < 2:
            indenter_force -= float(on_shell[1])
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
