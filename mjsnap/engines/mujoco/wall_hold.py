"""The cavity wall's friction reference, fast while a tip is held and slow while it slides (issue 24, part 3).

MuJoCo's friction is regularised: a friction row solves a + R f = −B v with B = 2/(d t_f), t_f the pair's
``solreffriction``, so a contact held inside its cone under a steady tangential force creeps at v = −R f / B
(``contacts.friction_rows``; google-deepmind/mujoco#3328).  The wall's pairs meet the tip links, the lightest
part of the chain (R grows with the inverse inertia), and at the pins' t_f (``Numerics.friction_timeconst``,
0.4) a tip held on the wall by a pull crept back up it at 2–5 % of the pull's speed, and let go of locks that
a real tip, held inside its cone, keeps (benchmarks/README.md, "Why the tip left behind creeps").  The slow t_f
is needed while a tip slides: a sliding contact is lifted off by about 2 μ v t_c²/t_f, and at t_f = 2 dt the
sliding tips touched the wall in only 36–40 % of the control steps.

So each side's wall pairs carry ``Numerics.held_friction_steps`` time steps while that side's wall contact is
held well inside its cone, |F_t| < ``HELD_CONE_FRACTION`` μ F_n with the coefficient in force, and t_f while it is
on its cone, switched at the control steps as the static and kinetic coefficients are.  A contact that starts to
slide is on its cone from that step, so it is held fast for at most one control interval of its slide.
"""

from __future__ import annotations

import mujoco
import numpy as np

from ...scenario import ContactKind
from .contacts import ContactIndex, ContactSnapshot
from .numerics import Numerics

#: A wall contact is held while its |F_t| is below this fraction of μ F_n: a sliding contact sits on its cone
#: (|F_t| = μ F_n, the noslip pass), a held tip at 0.45–0.6 of it in the locks measured.  At 0.8 and 0.95 the
#: (0.25, 0.6) lock is the same to 1e-4 (tests/test_wall_hold.py); at (0.3, 0.55), where the snap leaves the tip
#: only just below its corner, 0.95 let it slide over its corner in the snap (benchmarks/README.md).
HELD_CONE_FRACTION = 0.9


class WallHold:
    """The wall pairs of each wall role (one a side), and whether each side is held now."""

    def __init__(self, index: ContactIndex, numerics: Numerics) -> None:
        self.slots = np.array([s for s, role in enumerate(index.roles) if role.kind is ContactKind.WALL], dtype=int)
        self.pairs = [index.pair_ids[index.pair_slot == slot] for slot in self.slots]
        self.held_timeconst = numerics.held_friction_steps * numerics.timestep
        self.sliding_timeconst = numerics.friction_timeconst
        self.held = np.zeros(len(self.slots), dtype=bool)   # as the model is built: the sliding reference

    @classmethod
    def of(cls, index: ContactIndex, numerics: Numerics) -> "WallHold | None":
        """None where there is nothing to switch: no wall pairs (no cavity), or ``held_friction_steps`` None."""
        if numerics.held_friction_steps is None:
            return None
        hold = cls(index, numerics)
        return hold if any(len(p) for p in hold.pairs) else None

    def follow(self, model: mujoco.MjModel, snapshot: ContactSnapshot, mu_in_force: np.ndarray) -> None:
        """Each side's reference from this control step's contacts (read with ``mu_in_force``'s coefficients)."""
        s = self.slots
        held = snapshot.active[s] & (np.abs(snapshot.tangential_force[s])
                                     < HELD_CONE_FRACTION * mu_in_force[s] * snapshot.normal_force[s])
        for side in np.flatnonzero(held != self.held):
            model.pair_solreffriction[self.pairs[side], 0] = (self.held_timeconst if held[side]
                                                              else self.sliding_timeconst)
        self.held = held
