"""The MuJoCo indentation against the theory (work in progress: see issue 3)."""

import numpy as np
import pytest

from mjsnap.params import Friction, RunParams
from mjsnap.simulate import RunStatus, simulate
from mjsnap.theory.elastica import follow_path
from mjsnap.theory.geometry import Opening
from mjsnap.theory.linear import predict

EDGE = slice(2, 4)


@pytest.fixture(scope="module")
def reverse_corner_point():
    """(Φ̃, Ψ̃) = (0.75, 0.15), μ = 0.2: the linear theory needs η_e ≈ −1.16 at the corners."""
    opening = Opening.from_over_pi(0.75, 0.15)
    return opening, simulate(RunParams(opening, friction=Friction(0.2, 0.2)))


def test_corners_slide_out_of_the_hole_where_the_theory_says_they_must(reverse_corner_point):
    opening, run = reverse_corner_point
    theory = predict(opening.psi, opening.phi, 0.2, 0.2)
    assert float(theory.response.eta_e) < -0.2  # the pinned corner would need more than μ_e outward
    assert run.status is RunStatus.COMPLETED
    rec = run.recording
    held = rec.active[:, EDGE].all(axis=1) & (rec.eps > 0.1)
    # the corners slide on the kinetic friction cone (0.8 μ_e), on the outward side ...
    kinetic = run.params.friction.kinetic_ratio
    assert np.nanmedian(rec.ratio[held][:, EDGE]) < -0.95 * kinetic
    assert rec.slipping[held][:, EDGE].mean() > 0.5
    # ... and the contact moves toward the shell's middle: the material slides out over the corner
    start = np.abs(rec.arclength[held][0, EDGE])
    end = np.abs(rec.arclength[held][-1, EDGE])
    assert np.all(end < start - 1e-3)


@pytest.mark.xfail(reason="issue 3 open: with pinned contacts F_y runs 2-10 % below the elastica "
                          "for eps in 0.05-0.2 (thickness offsets at the contacts and N are not yet separated)",
                   strict=False)
def test_pinned_contacts_follow_the_elastica():
    opening = Opening.from_over_pi(0.75, 0.15)
    run = simulate(RunParams(opening, friction=Friction(5.0, 5.0)))
    path = follow_path(opening, 0.3)
    rec = run.recording
    window = (rec.eps > 0.02) & (rec.eps <= 0.2)
    force = np.interp(rec.eps[window], path.eps, path.force)
    eta_i = np.interp(rec.eps[window], path.eps, path.eta_i)
    assert np.abs(rec.force[window] / force - 1).max() < 0.03
    assert np.abs(rec.ratio[window][:, 1] * 5.0 - eta_i).max() < 0.02
