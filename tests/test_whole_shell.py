"""The whole shell's quasi-static path (issue 25, part 1): on a mirror-symmetric set-up it is the half shell's
path twice, and with per-side friction it is the simulation's reference past the first slip."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from mjsnap.scenario import Friction, Opening
from mjsnap.scenario.loading import default_speed
from mjsnap.theory.quasistatic import EventKind, follow_quasistatic
from mjsnap.theory.quasistatic.system import ContactOffsets, HalfShell
from mjsnap.theory.quasistatic.whole import follow_whole
from mjsnap.theory.quasistatic.whole_system import WholeShell

PAPER_STRIP = ContactOffsets(0.5 / 38, 0.005)

# (Ψ̃, Φ̃, μ, ε_max): unfolding (both contacts slip at once), folding (the corner slips later), and an insertion
# whose tips stick and slip back outward
SYMMETRIC = [(0.15, 0.6, 0.2, 0.3), (0.25, 0.85, 0.3, 0.3), (0.35, 0.6, 0.2, 0.5)]


@pytest.mark.parametrize("strip", [ContactOffsets(), PAPER_STRIP], ids=["thin", "paper's strip"])
@pytest.mark.parametrize("psi, phi, mu, eps_max", SYMMETRIC)
def test_on_a_symmetric_set_up_the_whole_shell_is_the_half_shell_twice(psi, phi, mu, eps_max, strip):
    """Thin, and at the paper's strip (the contacts on its surface, rolling while held: its positions are what a
    held contact keeps, ``HalfShell.rolled``), to 1e-8 through the slips and sticks."""
    opening, friction = Opening.from_over_pi(phi, psi), Friction(mu, mu, 0.8)
    half = follow_quasistatic(opening, friction, eps_max, offsets=strip)
    whole = follow_whole(opening, friction, eps_max, offsets=strip)
    rolled = HalfShell(opening, offsets=strip).rolled
    assert whole.status == half.status
    states = {round(s.eps, 12): s for s in whole.states}
    compared = 0
    for h in half.states:
        w = states.get(round(h.eps, 12))
        if w is None:
            continue
        compared += 1
        tip_x, s_c = rolled(h.z)
        assert w.force == pytest.approx(h.force, abs=1e-8)
        assert w.position("tip-right") == pytest.approx(tip_x, abs=1e-8)
        assert w.position("tip-left") == pytest.approx(-tip_x, abs=1e-8)
        assert w.position("edge-right") == pytest.approx(s_c, abs=1e-8)
        assert w.position("edge-left") == pytest.approx(-s_c, abs=1e-8)
        assert w.normal("tip-left") == pytest.approx(w.normal("tip-right"), abs=1e-8)
    assert compared >= 0.9 * len(half.states)
    # each of the half shell's events happens on both sides, at the same ε
    for event in half.events:
        pair = [e for e in whole.events if e.kind == event.kind and e.contact.startswith(event.contact or "")
                and e.direction == event.direction and abs(e.eps - event.eps) < 1e-6]
        assert {e.contact for e in pair} == {f"{event.contact}-left", f"{event.contact}-right"}
    # what only the whole shell can see: where its symmetric path may turn to one side (bifurcations, below)
    assert len([e for e in whole.events if e.contact is not None]) == 2 * len(half.events)


def test_unequal_tip_friction_against_the_simulation():
    """(0.6, 0.15), μ_i 0.1 left and 0.3 right, the corners held (μ_e 5), thin strip: the path's force within 2 %
    of the simulated over ε ∈ [0.05, 0.3] (measured: median 0.66 %, max 1.17 %), the same slips (the left tip
    outward, nothing else), and the chord between s = ±Ψ turned by less than 0.1° in both."""
    import mjsnap

    result = mjsnap.run(phi=0.6, psi=0.15, mu_i=0.2, mu_e=5.0, sides={"mu_i_left": 0.1, "mu_i_right": 0.3},
                        material=mjsnap.Material(thickness=5e-5))
    path = follow_whole(Opening.from_over_pi(0.6, 0.15), Friction(0.2, 5.0, 0.8, mu_i_left=0.1, mu_i_right=0.3), 0.3,
                        points=121)
    eps, force = result.curve.eps, result.curve.force
    window = (eps >= 0.05) & (eps <= 0.3)
    assert np.abs(force[window] / np.interp(eps[window], path.eps, path.force) - 1.0).max() < 0.02
    assert [(e.contact, e.direction) for e in path.events] == [("tip-left", "outward")]
    assert {(e.contact, e.direction) for e in result.events} == {("tip-left", "outward")}
    record = result.to_dict()
    assert abs(record["sides"]["rotation_deg"]) < 0.1
    assert abs(WholeShell(path.opening).chord_rotation_deg(path.states[-1].z)) < 0.1
    # the run's own theory is the whole shell's path, with the run's strip (t = 0.05 mm on pins of 0.005 R)
    theory = record["theory"]["quasistatic"]
    assert theory["events"][0]["contact"] == "tip-left"
    own = follow_whole(path.opening, path.friction, 0.3, offsets=ContactOffsets.of(result.params.material, 0.005))
    assert theory["force"][-1] == pytest.approx(own.force[-1], rel=1e-9)


def test_quasistatic_takes_the_per_side_friction():
    out = subprocess.run([sys.executable, "-m", "mjsnap", "quasistatic", "--phi", "0.6", "--psi", "0.15", "--mu-e", "5",
                          "--mu-i-left", "0.1", "--mu-i-right", "0.3", "--json"], capture_output=True, text=True,
                         check=True).stdout
    record = json.loads(out)
    assert record["whole_shell"] and record["events"][0]["contact"] == "tip-left"
    assert len(record["normal_tip_left"]) == len(record["eps"])


def test_the_symmetric_path_bifurcates_where_a_small_asymmetry_is_amplified():
    """(0.9, 0.35), μ 0.2: the whole shell's Jacobian turns singular at ε = 0.1518 with an antisymmetric null
    vector (a bifurcation; the same ε at 61 and 241 points).  The independent check: give one corner 1e-4 more
    friction and follow the asymmetric path; the tips' difference in load grows 4× over the 0.05 before the
    bifurcation (the antisymmetric stiffness softens) and about 100× over the 0.05 across it."""
    opening = Opening.from_over_pi(0.9, 0.35)
    symmetric = follow_whole(opening, Friction(0.2, 0.2, 0.8), 0.3)
    (bifurcation,) = [e for e in symmetric.events if e.contact is None]
    assert bifurcation.kind == EventKind.BIFURCATION and bifurcation.direction == "antisymmetric"
    assert bifurcation.eps == pytest.approx(follow_whole(opening, Friction(0.2, 0.2, 0.8), 0.3, points=241)
                                            .events[-1].eps, abs=1e-5)
    nudged = follow_whole(opening, Friction(0.2, 0.2, 0.8, mu_e_left=0.2001), 0.3, points=121)
    difference = np.abs(nudged.normal("tip-left") - nudged.normal("tip-right"))

    def at(eps):
        return float(np.interp(eps, nudged.eps, difference))

    star = bifurcation.eps
    assert at(star - 0.025) / at(star - 0.075) < 5
    assert at(star + 0.025) / at(star - 0.025) > 20


def test_the_whole_shell_at_the_papers_strip():
    """The whole shell's path with the strip's thickness (its contacts on the surface, rolling while held) is a run's
    own reference: at (0.6, 0.15), μ_i 0.1 left and 0.3 right, corners held, the paper's strip (t/R = 0.026), the
    simulated F within 1 % of it over ε ∈ [0.05, 0.3] (measured: median 0.34 %, max 0.77 %), where the thin path is
    4.5 % off (median; max 5.3 %); the left tip slips outward in both."""
    import mjsnap

    result = mjsnap.run(phi=0.6, psi=0.15, mu_i=0.2, mu_e=5.0, sides={"mu_i_left": 0.1, "mu_i_right": 0.3})
    theory = result.to_dict()["theory"]["quasistatic"]
    assert theory["offsets"] == {"half_thickness": pytest.approx(0.5 / 38), "pin_radius": 0.005}
    friction = Friction(0.2, 5.0, 0.8, mu_i_left=0.1, mu_i_right=0.3)
    opening = Opening.from_over_pi(0.6, 0.15)
    eps, force = result.curve.eps, result.curve.force
    window = (eps >= 0.05) & (eps <= 0.3)

    def error(path) -> np.ndarray:
        return np.abs(force[window] / np.interp(eps[window], path.eps, path.force) - 1.0)

    assert error(follow_whole(opening, friction, 0.3, points=121, offsets=PAPER_STRIP)).max() < 0.01
    assert np.median(error(follow_whole(opening, friction, 0.3, points=121))) > 0.03
    assert theory["events"][0]["contact"] == "tip-left" and theory["events"][0]["direction"] == "outward"
    assert {(e.contact, e.slip.value) for e in result.events} == {("tip-left", "tip-outward")}


def test_a_slow_shell_leaves_the_symmetric_path_at_its_bifurcation():
    """(0.35, 0.9), μ 0.2, kinetic off, 1 % more friction on the left corner, thin strip.  The imperfect whole path
    (its left corner sticks at ε = 0.130) sets the tips' loads 5 % of F apart at 0.138, just before the symmetric
    path's bifurcation (0.146).  Pushed slowly (speed 0.001) the simulated tips come 5 % apart no earlier than the
    imperfect path's, past the bifurcation (measured 0.168 with the pins on the arc meshes; on the facets their
    kicks added 0.4-1 % of asymmetry and the tips were 5 % apart from 0.104); at the default speed they never are to
    ε = 0.3 (measured at most 3.7 %, 1.9 % at 0.3): the unstable mode grows over time units, so the lag behind the
    imperfect path, 30 time units at 0.001, puts the default run's departure past 0.3 (benchmarks/whole_shell.py)."""
    import mjsnap

    friction = Friction(0.2, 0.2, None, mu_e_left=0.202)
    path = follow_whole(Opening.from_over_pi(0.9, 0.35), friction, 0.3, points=151)
    apart = np.abs(path.normal("tip-left") - path.normal("tip-right"))[1:] / path.force[1:]
    imperfect = float(np.interp(0.05, apart, path.eps[1:]))
    assert 0.13 < imperfect < 0.152
    assert any(e.kind is EventKind.STICK and e.contact == "edge-left" for e in path.events)
    (bifurcation,) = [e.eps for e in follow_whole(Opening.from_over_pi(0.9, 0.35), Friction(0.2, 0.2, None), 0.3,
                                                  points=151).events if e.contact is None]

    def tips_apart(result) -> np.ndarray:
        curve, names = result.curve, [role.name for role in result.curve.roles]
        tips = np.abs(curve.normal_force[:, names.index("tip-left")] - curve.normal_force[:, names.index("tip-right")])
        return tips / np.maximum(curve.force, 1e-12)

    common = dict(phi=0.9, psi=0.35, mu_i=0.2, mu_e=0.2, sides={"mu_e_left": 0.202}, kinetic_ratio=None,
                  material=mjsnap.Material(thickness=5e-5))
    slow = mjsnap.run(**common, eps_max=0.18, speed=0.001)
    apart_from = slow.curve.eps[(slow.curve.eps > 0.02) & (tips_apart(slow) > 0.05)]
    assert apart_from.size and max(imperfect, bifurcation) <= apart_from[0]
    lag = (apart_from[0] - imperfect) / 0.001                                   # time units behind the path
    assert imperfect + lag * default_speed("eps_max") > 0.3
    assert tips_apart(mjsnap.run(**common, eps_max=0.3))[1:].max() < 0.05
