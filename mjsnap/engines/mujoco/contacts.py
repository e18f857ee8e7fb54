"""Contact measurement: forces, ratios and slip velocities at the scenario's contact roles.

Every quantity is for the *shell's* side of the contact, in units of R and B/R².
The tangent at each contact is the in-plane direction perpendicular to the normal
that the role's ``Tangent`` convention picks (``scenario.roles``), so the signed
ratio F_t/F_n is directly the theory's η, and a positive tangential velocity means
the shell's material moves along that tangent relative to the obstacle.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import mujoco
import numpy as np

from ...scenario import ContactRole, Rod, Tangent
from ...scenario.obstacles import CROWN_GEOM
from .layout import ModelLayout


@dataclass(frozen=True)
class ContactIndex:
    """Lookups from geom ids to contact roles and links, built once per model.

    Slots index the roles in order.  A role is made by one primitive or by several (the cavity's
    wall is many rods): its contacts are summed into its slot.  Friction lives in two places: the
    explicit pairs' (pins, indenter: ``model.pair_friction``) and the automatic contacts' geoms (the
    cavity's wall: ``model.geom_friction``); ``set_friction`` writes both.
    """

    roles: tuple[ContactRole, ...]
    obstacle_slot: dict[int, int]      # obstacle geom id -> slot (index into roles)
    # shell geom id -> (body id, side sign, s of inner vertex, arc, chord)
    link_of_geom: dict[int, tuple[int, float, float, float, float]]
    slot_mu: np.ndarray                # per slot: the static coefficient as the model holds it (μ = 0 is 1e-5)
    pair_ids: np.ndarray               # the shell-obstacle pairs
    pair_slot: np.ndarray              # the slot of each of pair_ids
    geom_ids: np.ndarray               # obstacle geoms with automatic contacts (not paired)
    geom_slot: np.ndarray              # the slot of each of geom_ids
    toward_tip: tuple[bool, ...]       # per slot: the tangent runs along the shell (else away from the axis)
    moving: tuple[bool, ...]           # per slot: the obstacle moves with the loading

    @classmethod
    def of(cls, model: mujoco.MjModel, layout: ModelLayout, roles: tuple[ContactRole, ...]) -> "ContactIndex":
        slots = {}
        for slot, role in enumerate(roles):
            made_by = [p for p in layout.primitives if p.role == role]
            slots.update((mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, p.name), slot) for p in made_by)
        moving = tuple(next(p for p in layout.primitives if p.role == role).moving for role in roles)
        links = {}
        starts, chords = layout.link_starts, layout.chords
        for side, sign in (("r", 1.0), ("l", -1.0)):
            for k, arc in enumerate(layout.link_angles):
                # the arch's crown bead sits at link r0's inner vertex: it is that link's surface there
                names = layout.surface_names(side, k) + ([CROWN_GEOM] if (side, k) == ("r", 0) else [])
                for name in names:
                    gid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name)
                    if gid >= 0:
                        links[gid] = (int(model.geom_bodyid[gid]), sign, float(starts[k]), arc, float(chords[k]))
        pair_ids = np.array([i for i in range(model.npair) if int(model.pair_geom1[i]) in slots], dtype=int)
        pair_slot = np.array([slots[int(model.pair_geom1[i])] for i in pair_ids], dtype=int)
        auto = [g for g in slots if model.geom_conaffinity[g] or model.geom_contype[g]]
        geom_ids, geom_slot = np.array(auto, dtype=int), np.array([slots[g] for g in auto], dtype=int)
        slot_mu = np.zeros(len(roles))
        slot_mu[geom_slot] = model.geom_friction[geom_ids, 0]
        slot_mu[pair_slot] = model.pair_friction[pair_ids, 0]
        return cls(roles, slots, links, slot_mu, pair_ids, pair_slot, geom_ids, geom_slot,
                   tuple(r.tangent is Tangent.TOWARD_TIP for r in roles), moving)

    def set_friction(self, model: mujoco.MjModel, mu: np.ndarray) -> None:
        """Give every contact of each slot the coefficient ``mu[slot]`` (both in-plane tangent directions)."""
        model.pair_friction[self.pair_ids, :2] = mu[self.pair_slot, None]
        model.geom_friction[self.geom_ids, 0] = mu[self.geom_slot]


@dataclass(frozen=True)
class ContactSnapshot:
    """The contacts at one instant: arrays of shape (k,) or (k, 2), one row per contact role.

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
    normal: np.ndarray      # (k, 2) unit in-plane normal, from the obstacle into the shell
    tangent: np.ndarray     # (k, 2) unit in-plane tangent of the role's convention
    indenter_force: float   # F_y on the moving obstacles (the indenter): the rescaled measurement


_FORCE = np.zeros(6)
_BODY = mujoco.mjtObj.mjOBJ_BODY
_VEL = np.zeros(6)


class _ContactReading(NamedTuple):
    """One shell-obstacle contact in the shell's terms (a tuple: one is built per contact per control step)."""

    slot: int
    fn: float          # normal force on the shell
    ft: float          # in-plane tangential force on the shell along the signed tangent
    nx: float
    ny: float
    tx: float
    ty: float
    vt: float          # material tangential velocity relative to the obstacle
    fy: float          # y force on the shell (for the indenter's reaction)
    x: float
    y: float
    s: float           # signed arclength of the contact point


def _read(model: mujoco.MjModel, data: mujoco.MjData, index: ContactIndex, i: int, geoms: list[int],
          frame: list[float], pos: list[float], indenter_speed: float) -> _ContactReading | None:
    """MuJoCo's contact ``i`` (its geoms, frame and point, read for every contact at once), in the shell's terms;
    None if it is not a shell-obstacle contact.

    Plain float arithmetic: this runs for every contact at every control step.
    """
    g1, g2 = geoms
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
    # Python floats (tolist) from here: the same IEEE arithmetic as numpy's scalars, at a fraction of the cost
    f0, f1, f2 = _FORCE[:3].tolist()
    # force on geom2 in world = frame.T @ f; the shell gets ``sign`` times it
    fx = sign * (frame[0] * f0 + frame[3] * f1 + frame[6] * f2)
    fy = sign * (frame[1] * f0 + frame[4] * f1 + frame[7] * f2)
    # in-plane normal, from the obstacle into the shell
    nx, ny = sign * frame[0], sign * frame[1]
    norm = math.hypot(nx, ny)
    nx, ny = nx / norm, ny / norm
    xmat = data.xmat[body].tolist()
    ax, ay = xmat[0], xmat[3]  # the link's axis, pointing along the shell toward its tip
    tx, ty = -ny, nx
    if (tx * ax + ty * ay if index.toward_tip[slot] else tx * side_sign) < 0:
        tx, ty = -tx, -ty
    px, py, _ = pos
    ox, oy, _ = data.xpos[body].tolist()
    lx, ly = px - ox, py - oy
    along = min(max((lx * ax + ly * ay) / chord, 0.0), 1.0)
    # The material's velocity at the contact point.  mj_objectVelocity gives a body's linear velocity at its
    # centre of mass (xipos), not at its frame's origin (the link's inner vertex, xpos): the lever arm is from there.
    mujoco.mj_objectVelocity(model, data, _BODY, body, _VEL, 0)
    _, _, wz, vx, vy, _ = _VEL.tolist()
    cx, cy, _ = data.xipos[body].tolist()
    vx, vy = vx - wz * (py - cy), vy + wz * (px - cx)
    if index.moving[slot]:
        vy += indenter_speed  # relative to the moving obstacle, which goes down at indenter_speed
    return _ContactReading(slot, fx * nx + fy * ny, fx * tx + fy * ty, nx, ny, tx, ty, vx * tx + vy * ty, fy, px, py,
                           side_sign * (s_vertex + along * arc))


def measure(model: mujoco.MjModel, data: mujoco.MjData, index: ContactIndex, indenter_speed: float) -> ContactSnapshot:
    """Every contact role now.  ``indenter_speed`` is the moving obstacles' downward speed.

    The sums are Python floats, one row per slot, turned into arrays once: indexing numpy arrays
    per contact cost more than the rest of the control step.
    """
    k = len(index.roles)
    # per slot: Σ fn, Σ ft, Σ fn vt, Σ fn x, Σ fn y, Σ fn s, Σ fn nx, Σ fn ny, Σ fn tx, Σ fn ty
    sums = [[0.0] * 10 for _ in range(k)]
    indenter_force = 0.0
    ncon = data.ncon
    contacts = data.contact   # every contact's geoms, frame and point in three reads, not a struct per contact
    geoms, frames, points = (contacts.geom[:ncon].tolist(), contacts.frame[:ncon].tolist(),
                             contacts.pos[:ncon].tolist()) if ncon else ([], [], [])
    for i in range(ncon):
        c = _read(model, data, index, i, geoms[i], frames[i], points[i], indenter_speed)
        if c is None:
            continue
        row, fn = sums[c.slot], c.fn
        row[0] += fn
        row[1] += c.ft
        row[2] += fn * c.vt
        row[3] += fn * c.x
        row[4] += fn * c.y
        row[5] += fn * c.s
        row[6] += fn * c.nx
        row[7] += fn * c.ny
        row[8] += fn * c.tx
        row[9] += fn * c.ty
        if index.moving[c.slot]:
            indenter_force -= c.fy
    nan = math.nan
    rows = []   # per slot: fn, ft, vt, x, y, s, nx, ny, tx, ty, made one array (one conversion, not eight)
    for fn, ft, fvt, fx, fy, fs, fnx, fny, ftx, fty in sums:
        if fn > 0:   # force-weighted means; the directions made unit
            rows.append((fn, ft, fvt / fn, fx / fn, fy / fn, fs / fn, *_unit(fnx, fny), *_unit(ftx, fty)))
        else:        # geometry is NaN where a role does not touch, its velocity 0
            rows.append((fn, ft, 0.0, nan, nan, nan, nan, nan, nan, nan))
    table = np.array(rows)
    return ContactSnapshot(
        active=table[:, 0] > 0,
        position=table[:, 3:5],
        arclength=table[:, 5],
        normal_force=table[:, 0],
        tangential_force=table[:, 1],
        tangential_velocity=table[:, 2],
        normal=table[:, 6:8],
        tangent=table[:, 8:10],
        indenter_force=indenter_force,
    )


class FrictionRows(NamedTuple):
    """One contact's friction rows (elliptic cone, condim 3), as MuJoCo's solver left them at this step."""

    point: np.ndarray            # the contact's point (R)
    normal_force: float          # B/R²
    force: np.ndarray            # the two friction rows' forces (B/R²)
    velocity: np.ndarray         # their velocities, J q̇ (R per time unit)
    steady_creep: np.ndarray     # −R f / B: the velocity at which a contact held inside its cone creeps
    geoms: tuple[int, int]       # the contact's two geoms, as MuJoCo orders them


def friction_rows(data: mujoco.MjData, geoms: frozenset[int]) -> list[FrictionRows]:
    """The friction rows of every contact that touches one of ``geoms``.

    MuJoCo's friction is regularised. A friction row's constraint solves a + R f = a_ref = −B v (the reference
    has no stiffness: B = 2/(d_max t_f), t_f the pair's ``solreffriction``), so a contact held inside its cone
    under a steady tangential force does not stop. It creeps at v = −R f / B. The noslip pass does not remove
    this for elliptic cones (MuJoCo 4.2; tests/test_contact_hover.py measures both). This is a diagnostic for
    benchmarks and tests; the loop does not use it."""
    rows = []
    for c in data.contact[:data.ncon]:
        if c.efc_address < 0 or not (c.geom1 in geoms or c.geom2 in geoms):
            continue
        friction = slice(c.efc_address + 1, c.efc_address + c.dim)
        force = data.efc_force[friction].copy()
        creep = -data.efc_R[friction] * force / data.efc_KBIP[friction, 1]
        rows.append(FrictionRows(c.pos[:2].copy(), float(data.efc_force[c.efc_address]), force,
                                 data.efc_vel[friction].copy(), creep, (int(c.geom1), int(c.geom2))))
    return rows


class WallFrictionProbe:
    """The cavity wall's contacts' friction rows (``friction_rows``) every ``every`` control steps of a pull-out:
    pass it as ``simulate(on_pull=...)``.  ``samples`` holds (the hook's travel, the rows) in order."""

    def __init__(self, layout: ModelLayout, every: int = 10) -> None:
        self.rods = [p.name for p in layout.primitives if isinstance(p, Rod)]
        self.every, self.samples, self._calls = every, [], 0
        self._geoms: frozenset[int] | None = None      # the rods' geom ids, looked up in the first model it sees

    def __call__(self, model: mujoco.MjModel, data: mujoco.MjData, travel: float) -> None:
        self._calls += 1
        if self._calls % self.every == 0:
            self.samples.append((travel, friction_rows(data, self._wall(model))))

    def _wall(self, model: mujoco.MjModel) -> frozenset[int]:
        if self._geoms is None:
            self._geoms = frozenset(model.geom(name).id for name in self.rods)
        return self._geoms

    def held_alone(self, after: float, before: float, below: float = -0.3) -> np.ndarray:
        """Where one contact alone touches the wall below the height ``below`` (R; the cavity's bottom is
        further down) between the travels ``after`` and ``before``: per sample the travel, that contact's
        friction ratio |f_t|/f_n, and its in-plane row's velocity and steady creep (−R f / B), as columns."""
        rows = []
        for travel, contacts in self.samples:
            near = [c for c in contacts if c.point[1] > below]
            if after < travel < before and len(near) == 1:
                c = near[0]
                k = int(np.argmax(np.abs(c.force)))        # the row in the plane (the other carries nothing)
                rows.append((travel, abs(c.force[k]) / c.normal_force, c.velocity[k], c.steady_creep[k]))
        return np.array(rows).reshape(-1, 4)


def _unit(x: float, y: float) -> tuple[float, float]:
    norm = math.sqrt(x * x + y * y)   # as numpy's norm sums it
    if norm > 0:
        return x / norm, y / norm
    return x, y
