"""The energy account (``engines.mujoco.energy``) against closed forms, on small models it is the only thing in:

- a ball sliding to rest between two plates: friction takes its kinetic energy, ½ m v₀², and nothing else;
- a moving plate pressing a ball into a spring, slowly: its work is the spring's ½ k y², and the contact
  sensor that measures it agrees with MuJoCo's own per-contact force (``mj_contactForce``);
- in the shell's model, the indenter's contact sensor against the contact measurement the load cell uses.
"""

import mujoco
import numpy as np
import pytest

from mjsnap.engines.mujoco.build import INDENTER_FORCE, MOVING_BODY, build_mjcf
from mjsnap.engines.mujoco.contacts import ContactIndex, measure
from mjsnap.engines.mujoco.energy import EnergyAccount
from mjsnap.engines.mujoco.layout import ModelLayout
from mjsnap.params import RunParams
from mjsnap.scenario import Opening


def _ball(gap: float, friction: float, stiffness: float = 0.0, damping: float = 0.0, floor: bool = True) -> mujoco.MjModel:
    """A ball (radius 0.1, mass 1) on x and y slides between a fixed floor (if ``floor``) and a mocap plate,
    ``gap`` apart."""
    floor_geom = f'<geom name="floor" type="box" size="5 0.1 1" pos="0 -0.2 0" friction="{friction} 0 0"/>' if floor else ""
    return mujoco.MjModel.from_xml_string(f"""<mujoco><option timestep="0.001" gravity="0 0 0" integrator="Euler"
      cone="elliptic"/><worldbody>{floor_geom}
      <body name="{MOVING_BODY}" mocap="true" pos="0 {gap - 0.1:.12g} 0">
        <geom name="plate" type="box" size="5 0.1 1" pos="0 0.1 0" friction="{friction} 0 0"/></body>
      <body name="ball"><joint name="x" type="slide" axis="1 0 0" damping="{damping}"/>
        <joint name="y" type="slide" axis="0 1 0" stiffness="{stiffness}" damping="{damping}"/>
        <geom type="sphere" size="0.1" mass="1" friction="{friction} 0 0"/></body>
      </worldbody><sensor><contact name="{INDENTER_FORCE}" body1="{MOVING_BODY}" data="force" reduce="netforce"/>
      </sensor></mujoco>""")


def test_friction_takes_the_kinetic_energy_of_a_ball_sliding_to_rest():
    model = _ball(gap=0.199, friction=0.5)     # squeezed by 1e-3 between the plates: a normal force to rub with
    data = mujoco.MjData(model)
    for _ in range(2000):                      # the squeeze settles first, before the ball is set moving
        mujoco.mj_step(model, data)
    data.qvel[:] = (1.0, 0.0)
    account = EnergyAccount(model, indenter=0)
    for _ in range(20000):
        account.advance(model, data)
    balance = account.balance(model, data)
    assert abs(data.qvel[0]) < 1e-3                                       # at rest
    assert balance["friction_dissipated"] == pytest.approx(0.5, rel=1e-3)  # ½ m v₀²
    assert abs(balance["contact_dissipated"]) < 1e-3 * 0.5 and balance["work"] == 0
    # the account books what went in since it started: the ½ m v₀² the ball began with is not work
    assert balance["unaccounted"] == pytest.approx(-0.5, abs=1e-3 * 0.5)


def _press(speed: float, check_sensor: bool = False) -> tuple[dict[str, float], float]:
    """The plate comes down 0.05 at ``speed`` onto a ball on a spring k = 10 (damping 0.01) and stays there 5
    time units: the account, and how far the spring is compressed."""
    travel = 0.05
    model = _ball(gap=0.2, friction=0.0, stiffness=10.0, damping=0.01, floor=False)
    data = mujoco.MjData(model)
    account = EnergyAccount(model, indenter=0)
    steps = int(round(travel / speed / model.opt.timestep))
    for step in range(steps + 5000):
        moved = -speed * model.opt.timestep if step < steps else 0.0
        data.mocap_pos[0][1] += moved
        account.advance(model, data, 0, moved)
        if check_sensor and data.ncon and step % 500 == 0:   # the sensor against MuJoCo's per-contact force
            on_plate = np.zeros(6)
            mujoco.mj_contactForce(model, data, 0, on_plate)
            world = data.contact[0].frame.reshape(3, 3).T @ on_plate[:3]   # on geom2, in the world
            by_plate = world if data.contact[0].geom1 == model.geom("plate").id else -world   # MuJoCo orders by type
            assert data.sensordata[1] == pytest.approx(by_plate[1], rel=1e-9, abs=1e-12)
    return account.balance(model, data), -float(data.qpos[1])


def test_the_indenters_work_on_a_spring_is_half_k_y_squared():
    """Slowly against the spring's period (2), the plate's work is the spring's ½ k y² and what damping took.

    The account closes to rounding.  The contact's share is small and not a dissipation: a contact with a mocap
    body sees the ball's velocity, not the relative one, so its damping (solref) holds the ball off by about
    b v / k while the plate moves and gives that back when it stops; it goes with the speed."""
    shares = []
    for speed in (0.005, 0.0025):
        balance, compressed = _press(speed, check_sensor=speed == 0.005)
        assert compressed == pytest.approx(0.05, rel=1e-3)
        assert balance["elastic"] == pytest.approx(0.5 * 10.0 * compressed ** 2, rel=1e-6)
        held = balance["elastic"] + balance["kinetic"] + balance["damping_dissipated"]
        assert balance["work"] == pytest.approx(held, rel=0.01)
        assert abs(balance["unaccounted"]) < 1e-9 * balance["work"]
        shares.append(abs(balance["contact_dissipated"]) / balance["work"])
    assert shares[0] < 0.01 and shares[1] < 0.7 * shares[0]


def test_the_shells_indenter_sensor_reads_the_load_cells_force():
    """In the shell's model, pushed until it slides: the sensor's y force on the shell, every step, is the
    contact measurement's indenter force (summed from ``mj_contactForce`` per contact) with its sign."""
    params = RunParams.of(Opening.from_over_pi(0.6, 0.35), until="snap", cavity_radius=1.0)
    model = mujoco.MjModel.from_xml_string(build_mjcf(params))
    data = mujoco.MjData(model)
    index = ContactIndex.of(model, ModelLayout.of(params), params.scenario.roles)
    mocap = int(model.body(MOVING_BODY).mocapid[0])
    readings = 0
    for step in range(6000):
        data.mocap_pos[mocap][1] -= 1e-5
        mujoco.mj_step(model, data)
        if step % 250 == 0:
            snapshot = measure(model, data, index, 0.0)
            assert -data.sensordata[1] == pytest.approx(snapshot.indenter_force, rel=1e-9, abs=1e-12)
            readings += snapshot.indenter_force > 0
    assert readings > 10
