"""The shipped numerics are converged (quick variant of benchmarks/convergence.py, one point).

Pinned contacts (μ = 5) give a smooth curve; a setting is converged when refining it
changes F_y by less than the issue's bound over ε in [0.05, 0.3].
"""

import dataclasses

import numpy as np
import pytest

from mjsnap.params import Friction, Numerics, RunParams
from mjsnap.simulate import RunStatus, simulate
from mjsnap.theory.geometry import Opening

EPS = np.linspace(0.05, 0.3, 26)
POINT = Opening.from_over_pi(0.75, 0.15)


def force(numerics):
    run = simulate(RunParams(POINT, friction=Friction(5.0, 5.0), numerics=numerics))
    assert run.status is RunStatus.COMPLETED
    return np.interp(EPS, run.recording.eps, run.recording.force)


@pytest.fixture(scope="module")
def shipped():
    return force(Numerics())


@pytest.mark.parametrize("change, bound", [
    (dict(timestep=Numerics().timestep / 2), 0.005),
    (dict(speed=Numerics().speed / 2), 0.005),
    (dict(segments=2 * Numerics().segments), 0.01),
])
def test_refining_a_setting_changes_the_force_less_than_the_bound(shipped, change, bound):
    refined = force(dataclasses.replace(Numerics(), **change))
    assert np.abs(refined / shipped - 1).max() < bound
