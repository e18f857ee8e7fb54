"""The hole's corners on the links' arc meshes: each pin meets one link at a time, and its friction's couple
crosses the joints smoothly (issue 24, part 1).

A pin sliding across a joint used to meet both links' meshes within sqrt(2 r d) of it (r the pin's radius, d its
depth), the newcomer tilted back and coming in with a normal speed, and the pin's force was then carried by the
other link all at once.  What kicked the shell was not the normal force, whose line passes through the joint, but
the friction's: it acts on the outer surface, τ off the centreline (τ the strip's half thickness), a couple τ F_t
about the contact's material point.  A contact carried by link k puts that couple into the hinges from k to the
middle and none into k's outer hinge; handed to link k + 1 it steps that hinge's moment by τ F_t within a step,
and the light links ring: F's band within a record 9.3 % at the insertion benchmark, 2.6 % in the thin strip,
3.0 % with the couple taken off (the contact on the centreline); with the handing below, 2.6 %.

So each pin has one ``<pair>``, re-aimed at every control step at the link whose arc spans the pin's angle (the
meshes run on past their joints, ``layout.ARC_OVERLAP``, so the surface is there until it is), and the couple's
share a hat would put across the nearer joint, centred on the joint and a link wide, goes there as a generalized
force on that hinge: w τ F_t with w = λ − ½ (outer joint) or ½ − λ (inner), λ where along its link the pin is.
At the joint both links' accounts give the joint half the couple, so it no longer steps.  The couple is the one
at the last control step, as the friction switching's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from .contacts import ContactIndex, ContactSnapshot
from .layout import ModelLayout


@dataclass
class _Pin:
    geom: int
    pair: int
    slot: int
    owner: int   # index into the chain's sequence


class PinOwners:
    """The pins' owners along the chain, left tip to right tip, and the hinge forces of their couples."""

    def __init__(self, model: mujoco.MjModel, layout: ModelLayout, index: ContactIndex) -> None:
        half = layout.segments // 2
        self.sequence = [("l", k) for k in range(half - 1, -1, -1)] + [("r", k) for k in range(half)]
        self.middle = half   # r0's place: the root
        self.body = [model.body(layout.link_name(s, k)).id for s, k in self.sequence]
        self.arc = [model.geom(layout.arc_name(s, k)).id for s, k in self.sequence]
        self.half_angle = [0.5 * layout.link_angles[k] for _, k in self.sequence]
        self.mirror = [1.0 if s == "r" else -1.0 for s, _ in self.sequence]
        # each link's hinge to its parent (r0, the root, has none): r_k's parent is r_k-1, l_k's is l_k-1, l0's r0
        self.hinge = [-1 if (s, k) == ("r", 0) else int(model.jnt_dofadr[model.joint(f"hinge_{s}{k}").id])
                      for s, k in self.sequence]
        self.depth = [k if s == "r" else k + 1 for s, k in self.sequence]   # bodies from the root
        self.half_thickness = layout.capsule_radius
        place = {g: j for j, g in enumerate(self.arc)}
        self.pins = []
        for pair in range(model.npair):
            geom, partner = int(model.pair_geom1[pair]), int(model.pair_geom2[pair])
            if partner in place and geom in index.obstacle_slot:
                self.pins.append(_Pin(geom, pair, index.obstacle_slot[geom], place[partner]))
        self._loaded: list[int] = []

    @classmethod
    def of(cls, model: mujoco.MjModel, layout: ModelLayout, index: ContactIndex) -> "PinOwners | None":
        """The model's pins on the arc meshes, or None where they meet the facets (each pin then has a pair with
        every facet) or there are none."""
        if not layout.on_arc:
            return None
        owners = cls(model, layout, index)
        return owners if owners.pins else None

    def _angle(self, data: mujoco.MjData, j: int, point: np.ndarray) -> float:
        """The point's angle about link j's natural arc's centre, from the middle of its arc, toward its tip."""
        body, h = self.body[j], self.half_angle[j]
        ox, oy, _ = data.xpos[body].tolist()
        r = data.xmat[body].tolist()
        dx, dy = float(point[0]) - ox, float(point[1]) - oy
        lx, ly = dx * r[0] + dy * r[3], (dx * r[1] + dy * r[4]) * self.mirror[j]
        return math.atan2(lx - math.sin(h), math.cos(h) - ly)

    def _neighbour(self, j: int, outward: bool) -> int | None:
        step = 1 if (j >= self.middle) == outward else -1
        k = j + step
        return k if 0 <= k < len(self.sequence) else None

    def follow(self, model: mujoco.MjModel, data: mujoco.MjData, snapshot: ContactSnapshot) -> None:
        """Hand each pin to the link it is over, and put its couple's share across the nearer joint."""
        for dof in self._loaded:
            data.qfrc_applied[dof] = 0.0
        self._loaded = []
        for pin in self.pins:
            point = data.geom_xpos[pin.geom]
            j = pin.owner
            for _ in range(len(self.sequence)):
                angle, h = self._angle(data, j, point), self.half_angle[j]
                beyond = self._neighbour(j, angle > 0) if abs(angle) > h else None
                if beyond is None:
                    break
                j = beyond
            else:   # walked the whole chain (not reached in practice): the angle on the link it stopped at
                angle = self._angle(data, j, point)
            if j != pin.owner:
                pin.owner = j
                model.pair_geom2[pin.pair] = self.arc[j]
            self._share(data, pin, angle, snapshot)

    def _share(self, data: mujoco.MjData, pin: _Pin, angle: float, snapshot: ContactSnapshot) -> None:
        """Put the share of the pin's couple across the nearer joint; ``angle`` the pin's on its owner's arc."""
        if not snapshot.active[pin.slot]:
            return
        (nx, ny), (tx, ty) = snapshot.normal[pin.slot].tolist(), snapshot.tangent[pin.slot].tolist()
        # the friction on the outer surface, −τ n off the centreline (n into the shell): a couple −τ F_t (n × t)
        couple = -self.half_thickness * float(snapshot.tangential_force[pin.slot]) * (nx * ty - ny * tx)
        j = pin.owner
        h = self.half_angle[j]
        along = min(max(0.5 + 0.5 * angle / h, 0.0), 1.0)
        outward = along >= 0.5
        other = self._neighbour(j, outward)
        if other is None:
            return
        share = (along - 0.5 if outward else 0.5 - along) * couple
        # moving ``share`` from link j to the other across their hinge: +share on the child's side of it
        child = other if self.depth[other] > self.depth[j] else j
        data.qfrc_applied[self.hinge[child]] += share if child == other else -share
        self._loaded.append(self.hinge[child])
