"""The energy account of a run: the work the indenter and the hook do on the shell, and what friction and
the joints' damping take out of it, integrated over the control steps (units of B/R).

The balance it lets a test check: work done = elastic energy + kinetic energy + dissipated.  The
integrals are sampled at the control steps (every ``CONTROL_INTERVAL`` steps): the indenter's work by the
trapezoid rule over its travel, each dissipation as its rate times the time since the last sample.
What the contacts' softness absorbs (MuJoCo's soft constraints dissipate a little) is what is left over.
"""

from __future__ import annotations

import mujoco
import numpy as np

from .contacts import ContactSnapshot


class EnergyAccount:
    def __init__(self) -> None:
        self.indenter_work = 0.0
        self.hook_work = 0.0
        self.friction = 0.0
        self.damping = 0.0
        self._indenter: tuple[float, float] | None = None    # (travel, force) at the last sample
        self._hook: tuple[float, float] | None = None
        self._time: float | None = None

    def indenter(self, travel: float, force: float) -> None:
        """The indenter at ``travel`` (down, R) pushes with ``force`` (up on it, B/R²): work on the shell."""
        if self._indenter is not None:
            last_travel, last_force = self._indenter
            self.indenter_work += 0.5 * (force + last_force) * (travel - last_travel)
        self._indenter = (travel, force)

    def hook(self, travel: float, force: float) -> None:
        """The hook at ``travel`` (up, R) pulls with ``force`` (up on the shell, B/R²)."""
        if self._hook is not None:
            last_travel, last_force = self._hook
            self.hook_work += 0.5 * (force + last_force) * (travel - last_travel)
        self._hook = (travel, force)

    def dissipation(self, model: mujoco.MjModel, data: mujoco.MjData, snapshot: ContactSnapshot) -> None:
        """Friction's power |F_t v_t| at every contact and the damping's c q̇², over the time since the last sample."""
        if self._time is not None:
            elapsed = data.time - self._time
            self.friction += elapsed * float(np.sum(np.abs(snapshot.tangential_force * snapshot.tangential_velocity)))
            self.damping += elapsed * float(np.dot(model.dof_damping, data.qvel * data.qvel))
        self._time = data.time

    def balance(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, float]:
        """The account now: work in, energy held, energy dissipated, and what is left unaccounted (B/R)."""
        mujoco.mj_energyPos(model, data)   # the hinges' springs (no gravity): the bending energy
        mujoco.mj_energyVel(model, data)
        elastic, kinetic = float(data.energy[0]), float(data.energy[1])
        work = self.indenter_work + self.hook_work
        return {"work": work, "indenter_work": self.indenter_work, "hook_work": self.hook_work,
                "elastic": elastic, "kinetic": kinetic, "friction_dissipated": self.friction,
                "damping_dissipated": self.damping,
                "unaccounted": work - elastic - kinetic - self.friction - self.damping}
