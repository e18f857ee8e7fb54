"""The energy account of a run: the work the indenter and the hook do on the shell, and where it went,
summed over every physics step (units of B/R).

The balance it lets a test check: work = elastic + kinetic + friction + contact + damping + unaccounted.

Every term is the power of a force on MuJoCo's own discrete trajectory, step by step:
- a constraint row (a contact's normal or friction row, the hook's connect) with force f dissipates
  −f·v_rel dt, v_rel the row's relative velocity at the step's midpoint velocity ½(v_n + v_n+1): the
  velocity at which an impulse f dt changes the kinetic energy, exactly.  MuJoCo solves the contacts as
  impulses, and with v_n+1 alone their stiff impulses book ½ dt f·Δv too much (27 % of the work at
  (0.35, 0.6), μ_e = 0.1);
- a moving obstacle (the indenter, the hook: mocap bodies, without degrees of freedom) does work
  f·(its displacement over the step);
- the joints' damping, integrated implicitly by the Euler integrator (the force is −c v_n+1), dissipates
  c v_n+1·v_mid dt;
- ``friction`` is what the friction rows dissipate, with the hinge forces that carry the pins' friction couples
  across the joints (``pins``: applied forces, booked at the midpoint velocity as the rows are);
- ``contact`` what the normal rows (and the hook's connect) absorb: their softness (solref's damping) where the
  shell hits a wall or a corner, most of the kinetic energy a snap releases (5-28 % of the insertion's work).  While
  the shell is pressed quasi-statically it is near zero, and can be slightly negative (−0.3 % at μ_e = 0.4, where
  nothing snaps): a contact with a mocap body sees the shell's velocity, not the relative one, so its damping holds
  the shell off by about b v / k while the indenter moves and gives that back when it stops
  (tests/test_energy_account.py measures it on a ball pressed into a spring: it goes with the speed);
- ``unaccounted`` is then the integrator's own error (springs integrated explicitly, a mass matrix that
  changes with the shape): below 0.1 % of the work at the insertion benchmark's points, where the account
  sampled at the control steps without the contacts' softness left 3-28 % (benchmarks/insertion.py prints it).

The account costs about 35 µs a step (a step is about 250 µs), a whole run until the snap about 7 % (A/B, the
CHANGELOG); a run to eps_max keeps none.
"""

from __future__ import annotations

import operator

import mujoco
import numpy as np

from .build import INDENTER_FORCE


class EnergyAccount:
    """Step the model through ``advance`` and the account follows every step.

    The moving obstacles move along y only (the indenter down and back, the hook up): ``advance`` is told
    which one moved and by how much before the step.  Their work is the force they exert times that
    displacement: the indenter's from MuJoCo's contact sensor on it (``build.INDENTER_FORCE``, world frame),
    the hook's from its connect's y row.  The hook's connect, once on (``hook_on``), is the model's only
    equality: its three rows come first among the constraint rows (MuJoCo orders them so).  The friction rows'
    relative velocity is the shell's alone: the indenter slides across its flat face, normal to its motion,
    and the hook has no friction rows, so a moving obstacle's work is all on the normal rows.
    """

    def __init__(self, model: mujoco.MjModel, indenter: int, couples: bool = False) -> None:
        self.indenter = indenter                  # the indenter's mocap id; any other mocap body is the hook
        self.couples = couples                    # the pins' couples are applied at the hinges (``pins``)
        sensor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, INDENTER_FORCE)
        self._indenter_force_y = int(model.sensor_adr[sensor]) + 1
        # each joint's damping power is c v_n+1·v_mid (the hinges' c follow their stiffness, build.py)
        self.damping_coefficients = model.dof_damping.copy()
        self._damping_force = np.zeros(model.nv)   # c v_n+1, written in place every step
        self.dt = float(model.opt.timestep)
        self._before = np.zeros(model.nv)
        self._hook_rows = 0
        self.work = [0.0] * model.nmocap          # per mocap body
        self.friction = 0.0
        self.contact = 0.0
        self.damping = 0.0

    def hook_on(self) -> None:
        """The hook's connect is on from the next step: its rows are booked (its softness as ``contact``)."""
        self._hook_rows = 3

    def step_to(self, model: mujoco.MjModel, data: mujoco.MjData, mover: int, y: float) -> None:
        """Put the mocap body ``mover`` at height ``y`` (the loading's next position), then ``advance``."""
        moved = y - float(data.mocap_pos[mover][1])
        data.mocap_pos[mover][1] = y
        self.advance(model, data, mover, moved)

    def advance(self, model: mujoco.MjModel, data: mujoco.MjData, mover: int = -1, moved: float = 0.0) -> None:
        """One physics step (``mj_step``), with its work and dissipation booked; the mocap body ``mover`` was
        moved by ``moved`` along y before it (R).

        Few numpy calls and Python floats for the rest: right after a step each numpy call costs 3-5 µs.
        """
        twice_middle = self._before     # v_n + v_n+1: the powers below are halved at the end, as Python floats
        twice_middle[:] = data.qvel
        mujoco.mj_step(model, data)
        half_dt = 0.5 * self.dt
        twice_middle += data.qvel
        np.multiply(self.damping_coefficients, data.qvel, out=self._damping_force)
        self.damping += half_dt * float(np.dot(self._damping_force, twice_middle))
        # the pins' friction couples carried across the joints (``pins``): the friction's, at the hinges
        if self.couples:
            self.friction -= half_dt * float(np.dot(data.qfrc_applied, twice_middle))
        rows = data.nefc
        if rows == 0:
            return
        velocity = np.empty(rows)
        mujoco.mj_mulJacVec(model, data, velocity, twice_middle)   # the rows' velocity from the shell's motion alone
        f, v = data.efc_force[:rows].tolist(), velocity.tolist()
        shell_power = sum(map(operator.mul, f, v))      # Σ f·Jv: the constraints' power on the shell
        # each contact's normal row (its friction rows follow); a row address < 0 is a contact left out of the solve
        normal_power = sum(f[row] * v[row] for row in data.contact.efc_address[:data.ncon].tolist() if row >= 0)
        hook = self._hook_rows
        hook_power = f[0] * v[0] + f[1] * v[1] + f[2] * v[2] if hook else 0.0
        work = 0.0
        if moved:
            if mover == self.indenter:
                work = float(data.sensordata[self._indenter_force_y]) * moved
            elif hook:
                work = f[1] * moved           # a connect's rows are p_shell − p_hook along x, y, z: f on the shell
            self.work[mover] += work
        self.friction -= half_dt * (shell_power - normal_power - hook_power)
        self.contact += work - half_dt * (normal_power + hook_power)

    def balance(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, float]:
        """The account now: work in, energy held, energy dissipated, and what is left unaccounted (B/R)."""
        mujoco.mj_energyPos(model, data)   # the hinges' springs (no gravity): the bending energy
        mujoco.mj_energyVel(model, data)
        elastic, kinetic = float(data.energy[0]), float(data.energy[1])
        work = float(sum(self.work))
        indenter_work = float(self.work[self.indenter])
        hook_work = work - indenter_work
        return {"work": work, "indenter_work": indenter_work, "hook_work": hook_work,
                "elastic": elastic, "kinetic": kinetic, "friction_dissipated": self.friction,
                "contact_dissipated": self.contact, "damping_dissipated": self.damping,
                "unaccounted": work - elastic - kinetic - self.friction - self.contact - self.damping}
