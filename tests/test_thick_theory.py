"""The strip's thickness in the theory (issue 25, part 3): the half shell's quasi-static path with its contacts on
the strip's surface, the pins' radius and the tip's round end (``ContactOffsets``).

References: the simulation at the paper's strip (t/R = 0.026), which the thin theory misses by 2.5-4.7 % pinned
and 0.02-0.04 in its slip onsets; the thin theory as the offsets vanish (first order); the hand Jacobian against
the complex step (tests/test_quasistatic.py)."""

import numpy as np
import pytest

import mjsnap
from mjsnap.cli import main
from mjsnap.scenario import Friction, Opening
from mjsnap.theory.quasistatic import follow_quasistatic
from mjsnap.theory.quasistatic.system import ContactOffsets


def _error(result) -> np.ndarray:
    theory = result.to_dict()["theory"]["quasistatic"]
    curve = result.curve
    window = (curve.eps >= 0.05) & (curve.eps <= 0.3)
    return curve.force[window] / np.interp(curve.eps[window], theory["eps"], theory["force"]) - 1.0


def test_the_thin_theory_is_the_limit():
    """As τ and r vanish together the thick path goes to the thin one at first order: halving them halves the
    difference in F (pinned, (0.75, 0.15), at ε = 0.2)."""
    opening, friction = Opening.from_over_pi(0.75, 0.15), Friction(5.0, 5.0, None)
    thin = follow_quasistatic(opening, friction, 0.2, points=11).force[-1]
    differences = [follow_quasistatic(opening, friction, 0.2, points=11, offsets=ContactOffsets(k * 0.013, k * 0.005))
                   .force[-1] - thin for k in (0.02, 0.01)]
    assert differences[0] / differences[1] == pytest.approx(2.0, rel=0.01)


@pytest.mark.parametrize("phi, psi", [(0.75, 0.15), (0.6, 0.15)])
def test_the_pinned_strip_is_the_thick_theory(phi, psi):
    """μ 5, the paper's strip, ε ∈ [0.05, 0.3]: a run's own theory is now the thick one (its offsets recorded).
    At 2N the simulation is within 0.7 % of it (measured 0.22 % and 0.15-0.18 %; the thin theory: −2.7 % and −5.3 %).
    At the default N = 60 within 1 % (measured 0.78 % and 0.43 %, at ε = 0.05): the chain's own discretisation,
    which the thin strip shows against the thin theory there too (0.70 % and 0.40 %)."""
    default = mjsnap.run(phi=phi, psi=psi, mu_i=5.0, mu_e=5.0, eps_max=0.3)
    assert default.to_dict()["theory"]["quasistatic"]["offsets"] == {"half_thickness": pytest.approx(0.5 / 38),
                                                                      "pin_radius": 0.005}
    assert np.abs(_error(default)).max() < 0.01
    refined = mjsnap.run(phi=phi, psi=psi, mu_i=5.0, mu_e=5.0, eps_max=0.3, segments=120)
    assert np.abs(_error(refined)).max() < 0.007


@pytest.mark.parametrize("phi, psi", [(0.78, 0.20), (0.80, 0.15)])
def test_slip_onsets_at_the_papers_thickness(phi, psi):
    """μ_i 0.2, corners held, the paper's strip: the simulated tips reach their friction cone (|F_t| ≥ 0.999 μ F_n)
    where the thick theory's tip does, within 0.003 in ε (measured 0.002 and 0.001 early); the slip event follows
    once the tip slides at 5 % of the indenter's speed for two records (measured 0.004 and 0.007 later, the same at
    2N); the thin theory's onset is 0.02-0.04 early."""
    result = mjsnap.run(phi=phi, psi=psi, mu_i=0.2, mu_e=5.0)
    simulated = result.events[0]
    assert simulated.slip.value == "tip-inward"
    theory = result.to_dict()["theory"]["quasistatic"]
    onset = theory["events"][0]["eps"]
    # the run's elastica is its strip's too (theory.thick): its first slip is the sliding path's first event
    assert result.theory.elastica_eps_first_slip == pytest.approx(onset, abs=1e-4)
    curve = result.curve
    names = [role.name for role in curve.roles]
    tips = [names.index("tip-left"), names.index("tip-right")]
    on_cone = (np.abs(curve.ratio[:, tips]) >= 0.999).all(axis=1) & (curve.eps > 0.02)
    assert abs(curve.eps[np.argmax(on_cone)] - onset) < 0.003
    assert 0.0 <= simulated.eps - onset < 0.01
    thin = follow_quasistatic(Opening.from_over_pi(phi, psi), Friction(0.2, 5.0, 0.8), 0.3)
    assert simulated.eps - thin.events[0].eps > 0.02


@pytest.mark.parametrize("phi, psi, kinetic", [(0.6, 0.15, None), (0.75, 0.15, 0.8)])
def test_past_the_first_slip_at_the_papers_thickness(phi, psi, kinetic):
    """The post-slip benchmark's points (μ 0.2) at the paper's strip against its thick path, within the thin strip's
    targets: median 1 %, max 2 % (measured 0.12 / 1.22 % and 0.04 / 0.23 %; the thin theory 0.60 / 1.86 % and
    0.28 / 0.46 %)."""
    result = mjsnap.run(phi=phi, psi=psi, mu_i=0.2, mu_e=0.2, kinetic_ratio=kinetic)
    error = np.abs(_error(result))
    assert np.median(error) < 0.01 and error.max() < 0.02


def test_the_command_line_takes_the_strip(capsys):
    import json

    assert main(["quasistatic", "--phi", "0.75", "--psi", "0.15", "--mu-i", "5", "--mu-e", "5", "--thickness-mm", "0.5",
                 "--json"]) == 0
    thick = json.loads(capsys.readouterr().out)
    assert main(["quasistatic", "--phi", "0.75", "--psi", "0.15", "--mu-i", "5", "--mu-e", "5", "--json"]) == 0
    thin = json.loads(capsys.readouterr().out)
    assert thick["offsets"] == {"half_thickness": pytest.approx(0.5 / 38), "pin_radius": 0.005} and "offsets" not in thin
    # the thin theory is stiffer: the contacts on the centreline shorten the lever arms
    assert thin["force"][-1] > 1.02 * thick["force"][-1]
