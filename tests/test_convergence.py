"""The shipped numerics are converged (quick variant of benchmarks/convergence.py, one point).

Pinned contacts (μ = 5) give a smooth curve; a setting is converged when refining it
changes F_y by less than the issue's bound over ε in [0.05, 0.3].
"""

import dataclasses

import numpy as np
import pytest

from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.engines.recording import RunStatus
from mjsnap.params import RunParams
from mjsnap.pipeline import run as simulate
from mjsnap.scenario import DisplacementRamp, Friction, Opening

EPS = np.linspace(0.05, 0.3, 26)
POINT = Opening.from_over_pi(0.75, 0.15)


def force(numerics, loading=DisplacementRamp()):
    run = simulate(RunParams.of(POINT, friction=Friction(5.0, 5.0), numerics=numerics, loading=loading))
    assert run.status is RunStatus.COMPLETED
    return np.interp(EPS, run.curve.eps, run.curve.force)


@pytest.fixture(scope="module")
def shipped():
    return force(Numerics())


@pytest.mark.parametrize("change, bound", [
    (dict(timestep=Numerics().timestep / 2), 0.005),
    (dict(speed=DisplacementRamp().speed / 2), 0.005),
    (dict(segments=2 * Numerics().segments), 0.01),
    (dict(control_interval=Numerics().control_interval // 2), 0.005),
])
def test_refining_a_setting_changes_the_force_less_than_the_bound(shipped, change, bound):
    engine = {k: v for k, v in change.items() if k in ("timestep", "segments", "control_interval")}
    loading = {k: v for k, v in change.items() if k == "speed"}
    refined = force(dataclasses.replace(Numerics(), **engine), DisplacementRamp(**loading))
    assert np.abs(refined / shipped - 1).max() < bound


def test_slip_onset_near_a_boundary_is_converged_in_the_loading_ramp():
    """(Φ̃, Ψ̃) = (0.80, 0.15), corners held, μ_i = 0.2, thin strip: η_i = 0.16 at ε → 0, so the tip holds
    until the nonlinear η_i reaches μ_i at ε* = 0.1198 (elastica).  While the contacts form, inertia adds to
    F_t/F_n; too short a ramp (5 time units) pushed the tip onto its cone at ε < 0.01, and kinetic friction
    (0.16 < η_i) then kept it sliding: a slip at ε = 0.01 that the quasi-static problem does not have.
    """
    from mjsnap.scenario import Material
    from mjsnap.theory.elastica import follow_path
    from mjsnap.theory.onset import find_slip_onset

    opening = Opening.from_over_pi(0.80, 0.15)
    expected = find_slip_onset(follow_path(opening, 0.2), 0.2, 5.0).eps

    def onset(ramp_time):
        params = RunParams.of(opening, material=Material(thickness=0.05e-3), friction=Friction(0.2, 5.0),
                              loading=DisplacementRamp(ramp_time=ramp_time, eps_max=0.2))
        return simulate(params).classification.eps_first_slip

    shipped_ramp = DisplacementRamp().ramp_time
    assert onset(shipped_ramp) == pytest.approx(onset(2 * shipped_ramp), abs=0.005)
    assert onset(shipped_ramp) == pytest.approx(expected, abs=0.012)   # the detector lags by a few records


@pytest.mark.parametrize("phi, psi, mu", [(0.6, 0.15, 0.2), (0.9, 0.35, 0.2)])
def test_the_control_interval_is_converged_past_the_first_slip(phi, psi, mu):
    """The control interval (friction switched, slip detected, the load cell sampled) at its shipped 20 steps and
    halved, thin strip, kinetic off: the same slips at the same ε, and the deviation from the quasi-static path
    over ε ∈ [0.05, 0.3] moves by < 0.3 points at the max and 0.1 at the median (measured at 5, 10, 20, 40 steps:
    1.17-1.31 / 0.10-0.11 % at (0.15, 0.6); 16.3-16.5 / 1.79-1.95 % at (0.35, 0.9), the inward-sliding corner)."""
    from mjsnap.scenario import Material
    from mjsnap.theory.quasistatic import follow_quasistatic

    opening, friction = Opening.from_over_pi(phi, psi), Friction(mu, mu, None)
    path = follow_quasistatic(opening, friction, 0.32, points=161)
    figures = []
    for interval in (Numerics().control_interval, Numerics().control_interval // 2):
        run = simulate(RunParams.of(opening, material=Material(thickness=5e-5), friction=friction,
                                    numerics=Numerics(control_interval=interval)))
        window = (run.curve.eps >= 0.05) & (run.curve.eps <= 0.3)
        error = np.abs(run.curve.force[window] / np.interp(run.curve.eps[window], path.eps, path.force) - 1)
        figures.append(([(e.contact, e.slip, e.eps) for e in run.events], error.max(), np.median(error)))
    (events, top, middle), (events_half, top_half, middle_half) = figures
    assert events == events_half
    assert abs(top - top_half) < 0.003 and abs(middle - middle_half) < 0.001


def test_the_shorter_corner_link_brings_the_pinned_force_to_its_path():
    """The corner's force is a kink in the bending moment at a link's middle; the hinges' trapezoid rule errs there
    by (b − a)(h_c²/8 − h²/12) (Numerics).  Pinned, the paper's strip, (0.75, 0.15), at the shipped N: against the
    run's own quasi-static path over ε ∈ [0.05, 0.3], equal links are 0.9 % stiff (measured), the shipped corner link
    within 0.5 % (measured 0.37 %), and shortening it lowers F (the sign the kink term gives)."""
    from mjsnap.theory.quasistatic import follow_quasistatic
    from mjsnap.theory.quasistatic.system import ContactOffsets

    run = simulate(RunParams.of(POINT, friction=Friction(5.0, 5.0)))
    path = follow_quasistatic(POINT, Friction(5.0, 5.0), 0.32, points=161,
                              offsets=ContactOffsets.of(run.params.material, run.params.scenario.corner_radius))
    reference = np.interp(EPS, path.eps, path.force)
    shipped = np.interp(EPS, run.curve.eps, run.curve.force) / reference - 1
    equal = force(dataclasses.replace(Numerics(), corner_link_ratio=1.0)) / reference - 1
    assert np.abs(shipped).max() < 0.005 < np.abs(equal).max()
    assert np.all(equal > shipped)
