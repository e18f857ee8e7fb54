"""Slow pull-outs of a tip left behind against the lock of its theory, shared by tests/test_turned_rest.py and
tests/test_wall_hold.py (not a test module: pytest collects only test_*.py)."""

import dataclasses

import numpy as np

from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.params import RunParams
from mjsnap.scenario import Friction, Material, Opening
from mjsnap.theory.quasistatic import follow_extraction

THIN = Material(thickness=5e-5)


def slow_pull(opening: Opening, numerics: Numerics = Numerics()):
    """Pushed in at μ_e 0.2 (kinetic 1), levelled and pulled at μ_e 0.4 at half the speed, with the wall's friction
    rows probed (``contacts.WallFrictionProbe``).  The params, the result (as ``pipeline.run`` makes it) and the
    probe."""
    from mjsnap.engines.mujoco.contacts import WallFrictionProbe
    from mjsnap.engines.mujoco.layout import ModelLayout
    from mjsnap.engines.mujoco.loop import simulate
    from mjsnap.pipeline import analyse

    base = RunParams.of(opening, material=THIN, friction=Friction(0.2, 0.2, None, pull_mu_e=0.4), until="extract",
                        cavity_radius=1.0, numerics=numerics).to_plate()
    slow = base.with_changes(loading=dataclasses.replace(base.loading, speed=0.5 * base.loading.speed))
    probe = WallFrictionProbe(ModelLayout.of(slow))
    return slow, analyse(slow, simulate(slow, on_pull=probe)), probe


def against_the_lock_held_where_the_run_holds(result, opening: Opening):
    """The run's smoothed pull, the record where it peaks, the lock with its tip held where the run's is there
    (μ_e 0.4), and where the run lets go (its pull below a quarter of the lock's peak)."""
    from mjsnap.analysis.insertion import EXTRACTION_SMOOTHING, hann_smoothed, held_tip_angle
    from mjsnap.theory.quasistatic import follow_lock

    friction = Friction(0.2, 0.4, None)
    pulled, roles = result.insertion.extraction, [role.name for role in result.curve.roles]
    smooth = hann_smoothed(pulled.travel, pulled.force, EXTRACTION_SMOOTHING)
    k = int(np.nanargmax(smooth))
    held = held_tip_angle(pulled, roles, k, opening)
    assert held is not None
    lock = follow_lock(opening, friction, path=follow_extraction(opening, friction), held_angle=held)
    let_go = pulled.travel[k + int(np.argmax(pulled.force[k:] < 0.25 * lock.peak[0]))]
    return smooth, k, lock, let_go
