"""The whole arch's quasi-static path (issue 25, part 2; ``theory.quasistatic.whole_arch``): its crown free to turn
on the indenter, its ends each held or sliding on the substrate.

References: the two-hinged arch's stiffness in closed form; the single-point arch's path (the hole's half-shell
paths at small Ψ, the corner held, extrapolated to Ψ = 0: another discretisation and another set of equations);
Newton's method finding the asymmetric equilibria a bifurcation leads to; the thin strip's simulation."""

import math

import numpy as np
import pytest

import mjsnap
from mjsnap.scenario import Friction, Opening
from mjsnap.scenario.scenario import ARCH_INDENTER_MU, ARCH_INDENTER_PSI
from mjsnap.theory.arch import two_hinged_arch_stiffness
from mjsnap.theory.arch_path import follow_arch_quasistatic
from mjsnap.theory.quasistatic.whole_arch import WholeArch, follow_whole_arch

THIN = mjsnap.Material(thickness=5e-5)


def _opening(phi: float) -> Opening:
    return Opening.from_over_pi(phi, ARCH_INDENTER_PSI, warn=False)


@pytest.mark.parametrize("phi, mu", [(0.6, 5.0), (0.6, 0.1), (0.9, 0.1)])
def test_the_first_slope_is_the_two_hinged_arch(phi, mu):
    """F/ε at ε = 1e-4, kinetic off: held (μ 5) 2/(J − I1²/I2), sliding (outward at Φ̃ 0.6, inward at 0.9, μ 0.1)
    2/(J − μ|I1|), in closed form, to 1e-3 (the path's first step)."""
    path = follow_whole_arch(_opening(phi), Friction(mu, ARCH_INDENTER_MU, None), 1e-4, points=2)
    sliding = bool(path.events)
    expected = two_hinged_arch_stiffness(math.pi * phi, mu if sliding else None)
    assert path.states[1].force / path.states[1].eps == pytest.approx(expected, rel=1e-3)
    assert sliding == (mu < 1.0)


@pytest.mark.parametrize("phi, mu", [(0.6, 0.1), (0.6, 1.0), (0.9, 0.5)])
def test_the_symmetric_path_is_the_single_point_arch(phi, mu):
    """To ε = 0.3: the whole arch's force is the extrapolated half-shell path's within 1e-3 (measured 6e-4, 4e-4,
    5e-5: the extrapolation's own error, 4e-4 on the linear limit), its crown does not turn, and its events are the
    half path's on both ends."""
    friction = Friction(mu, ARCH_INDENTER_MU, 0.8)
    whole = follow_whole_arch(_opening(phi), friction, 0.4, points=81)
    half = follow_arch_quasistatic(_opening(phi), friction, 0.3, points=31)
    assert np.abs(np.interp(half.eps[1:], whole.eps, whole.force) / half.force[1:] - 1.0).max() < 1e-3
    assert max(abs(s.crown_angle) for s in whole.states) < 1e-9
    for event in half.events:
        pair = [e for e in whole.events if e.kind is event.kind and abs(e.eps - event.eps) < 1e-3]
        assert {e.contact for e in pair} == {"tip-left", "tip-right"}


def _crown_deg(result) -> np.ndarray:
    """The simulated crown's turn: the chord over the two links beside the middle vertex, counter-clockwise."""
    vertices = result.curve.vertices
    middle = vertices.shape[1] // 2
    return np.degrees(np.arctan2(vertices[:, middle + 2, 1] - vertices[:, middle - 2, 1],
                                 vertices[:, middle + 2, 0] - vertices[:, middle - 2, 0]))


def test_the_arch_leans_at_its_bifurcation():
    """(0.9, μ 0.1): both ends slide inward from ε = 0; at ε ≈ 0.032 the whole arch's Jacobian turns singular with an
    antisymmetric null vector (the crown turning).  Past it Newton's method, pushed along the null vector, finds the
    asymmetric equilibria of the same equations (crown ±11.6° at ε = 0.1): the bifurcation is real.  Along the null
    vector both ends move the same way, one against its slide, so the arch leaves the symmetric path by one end
    sticking: the imperfect path (1e-3 more friction on the left end, 1 %) sticks that end at ε ≈ 0.028 and leans,
    0.5° by ε = 0.040 and 3° by 0.1 (1e-4 more: 0.5° by 0.044; the lean is the bifurcation's, not the imperfection's)."""
    path = follow_whole_arch(_opening(0.9), Friction(0.1, ARCH_INDENTER_MU, None), 0.2, points=41)
    [bifurcation] = [e for e in path.events if e.kind.value == "bifurcation"]
    assert 0.025 < bifurcation.eps < 0.04 and bifurcation.direction == "antisymmetric"
    system = WholeArch(math.pi * 0.9)
    state = min(path.states, key=lambda s: abs(s.eps - 0.1))
    vector = np.linalg.svd(system.jacobian(state.z, state.eps, state.states, (0.1, 0.1))[1])[2][-1]
    z, _, converged = system.solve(state.z + 0.2 * vector / np.abs(vector[:2 * system.n1]).max(), state.eps,
                                   state.states, (0.1, 0.1))
    (x_left, _), (x_right, _) = system.ends(z)
    assert converged and abs(math.degrees(system.split(z)[1][0])) > 5.0     # an asymmetric equilibrium
    assert (x_left - state.x[0]) * (x_right - state.x[1]) > 0              # both ends moved the same way
    for extra, lean_by in ((1e-3, 0.045), (1e-4, 0.05)):
        imperfect = follow_whole_arch(_opening(0.9), Friction(0.1, ARCH_INDENTER_MU, 0.8, mu_i_left=0.1 + extra), 0.1,
                                      points=101)
        stick = next(e for e in imperfect.events if e.kind.value == "stick")
        assert stick.contact == "tip-left" and abs(stick.eps - bifurcation.eps) < 0.01
        crown = np.degrees([s.crown_angle for s in imperfect.states])
        assert np.interp(0.5, crown, imperfect.eps) < lean_by and crown[-1] > 2.5


def test_the_simulated_arch_leans_where_its_path_does_as_the_speed_falls():
    """The same arch with 1 % more friction on its left end (``--mu-i-left 0.101``), thin strip.  Slowly pushed
    (speed 0.001, a fifteenth of the default) the simulated crown turns past 0.5° within 0.02 in ε of where the whole
    arch's imperfect path does (the issue's target; measured 0.054 against 0.040) and by 1° by ε = 0.08.  At the
    default speed it has not yet leaned by ε = 0.1 (0.03°; at a quarter of the speed it passes 0.5° at 0.098): the
    unstable mode grows over time units while the indenter moves on.  At 0.0005 the ends stick and slip (kinetic
    0.8) and the crossing comes at 0.068 (benchmarks/arch.py).  The run's own theory is the imperfect whole arch's
    path."""
    path = follow_whole_arch(_opening(0.9), Friction(0.1, ARCH_INDENTER_MU, 0.8, mu_i_left=0.101), 0.1, points=101)
    crown = np.degrees([s.crown_angle for s in path.states])
    leaned = float(np.interp(0.5, crown, path.eps))
    slow = mjsnap.run(scenario="arch", phi=0.9, mu_i=0.1, sides={"mu_i_left": 0.101}, eps_max=0.08, speed=0.001,
                      material=THIN)
    theory = slow.to_dict()["theory"]["quasistatic"]
    assert any(e["kind"] == "stick" and e["contact"] == "tip-left" for e in theory["events"])
    sides = slow.to_dict()["sides"]   # the arch's per-side record: its ends and its crown's turn, no corners
    assert "corner_left" not in sides and sides["rotation_deg"] > 0.5
    simulated = _crown_deg(slow)
    assert abs(slow.curve.eps[np.argmax(simulated > 0.5)] - leaned) < 0.02 and simulated[-1] > 1.0
    default = mjsnap.run(scenario="arch", phi=0.9, mu_i=0.1, sides={"mu_i_left": 0.101}, eps_max=0.1, material=THIN)
    assert np.abs(_crown_deg(default)).max() < 0.1


def test_the_arch_held_by_its_ends_slips_where_its_path_snaps(tmp_path):
    """(0.6, μ 1), thin strip, to the plate (ε < H = 1 − cos Φ = 1.309).  The simulated force follows the whole arch's
    path within 1.5 % over ε ∈ [0.05, 1.29] (measured −1.3 % at 0.05 to −0.03 %, median −0.5 %: the chain's crown
    load on a vertex at N = 48, which 2N halves, tests/test_arch_point.py) through its smooth maximum (9.43 at ε
    1.144; the path's 9.455 at 1.126: within 0.5 % and 0.03).  The ends hold until their ratio reaches μ at ε =
    1.2956, where the path snaps (with kinetic 0.8 they can neither hold nor slide: they slip dynamically); the
    simulated ends slip outward within 0.01 of it (measured 1.302) and the force falls by more than half within 0.03
    (the issue's target; measured 9.76 to 0 by 1.306, just before the crown reaches the plate at H)."""
    result = mjsnap.run(scenario="arch", phi=0.6, mu_i=1.0, eps_max=1.3085, material=THIN, mcap=tmp_path / "arch.mcap",
                        frame_interval=50.0)
    theory = result.to_dict()["theory"]["quasistatic"]
    assert theory["status"] == "snapped" and theory["events"][-1]["kind"] == "snap"
    snap = theory["events"][-1]["eps"]
    path = follow_whole_arch(_opening(0.6), Friction(1.0, ARCH_INDENTER_MU, 0.8), 1.3085, points=262)
    assert path.events[-1].eps == pytest.approx(snap, abs=1e-3)
    eps, force = result.curve.eps, result.curve.force
    window = (eps >= 0.05) & (eps <= 1.29)
    assert np.abs(force[window] / np.interp(eps[window], path.eps, path.force) - 1.0).max() < 0.015
    peak, theory_peak = int(np.argmax(force[window])), int(np.argmax(path.force))
    assert force[window][peak] == pytest.approx(path.force[theory_peak], rel=0.005)
    assert abs(eps[window][peak] - path.eps[theory_peak]) < 0.03
    slips = [e for e in result.events if e.slip.value == "tip-outward"]
    assert {e.contact for e in slips} == {"tip-left", "tip-right"}
    assert all(abs(e.eps - snap) < 0.01 for e in slips)
    dropped = eps[force < 0.5 * np.maximum.accumulate(force)]
    assert dropped.size and 0.0 < dropped[0] - snap < 0.03
    # the force figure marks where the path snaps, beside the simulated drop
    from mjsnap import plots

    marks = [line for line in plots.run_force_figure(result).axes[0].get_lines()
             if line.get_label() == "quasi-static snap"]
    assert len(marks) == 1 and float(marks[0].get_xdata()[0]) == pytest.approx(snap)
    # ... and the MCAP's /events carry it beside the simulated slips, read back by the mcap library
    import json

    from mcap.reader import make_reader

    with open(tmp_path / "arch.mcap", "rb") as stream:
        events = [json.loads(message.data) for _, channel, message in make_reader(stream).iter_messages(topics=["/events"])]
    [snapped] = [e for e in events if e["kind"] == "path_snap"]
    assert snapped["eps"] == pytest.approx(snap) and "neither hold" in snapped["message"]
    assert {e["contact"] for e in events if e["kind"] == "slip" and abs(e["eps"] - snap) < 0.01} == {"tip-left", "tip-right"}


def test_past_the_roll_the_side_lies_on_the_substrate():
    """(0.9, μ 0.5), the paper's strip: the ends' tangents pass the substrate's plane at ε = 0.324 (both ends, one
    event each); from there the whole arch's contact is on the strip's side, its overhang free.  The simulated force
    follows it over ε ∈ [0.35, 0.8]: median within 1.5 %, max within 5 % (measured 1.0 % and 4.2 %, the largest right
    after the roll, where the simulated contact leaves the capsule's end; the thin strip 1.1 % and 4.7 %), where the
    half shell's path, which keeps the end's contact, is 27 % below at ε = 0.6."""
    path = follow_whole_arch(_opening(0.9), Friction(0.5, ARCH_INDENTER_MU, 0.8), 0.8, points=201)
    rolls = [e for e in path.events if e.kind.value == "roll"]
    assert {e.contact for e in rolls} == {"tip-left", "tip-right"} and all(abs(e.eps - 0.324) < 0.002 for e in rolls)
    assert path.status.value == "complete" and path.states[-1].on_side == (True, True)
    result = mjsnap.run(scenario="arch", phi=0.9, mu_i=0.5, eps_max=0.8)
    eps, force = result.curve.eps, result.curve.force
    window = (eps >= 0.35) & (eps <= 0.8)
    error = np.abs(force[window] / np.interp(eps[window], path.eps, path.force) - 1.0)
    assert np.median(error) < 0.015 and error.max() < 0.05
    half = follow_arch_quasistatic(_opening(0.9), Friction(0.5, ARCH_INDENTER_MU, 0.8), 0.6, points=61)
    assert half.force[-1] < 0.8 * float(np.interp(0.6, eps, force))


def test_the_arch_on_its_sides_snaps_where_its_path_does():
    """(0.75, μ 0.3), thin strip, at 2N (96 links): past the roll (ε = 0.85) the sides' ratio reaches μ and the path
    snaps at ε = 1.568 (kinetic 0.8: they can neither hold nor slide).  The simulated ends slip outward within 0.01
    of it (measured 1.570) and the force falls by more than half within 0.03 (measured 1.596), and the shell leaves
    the plate (status released, 1.604).  At the default N = 48 the slip comes at 1.580 and the drop at 1.606 (0.038
    after: the chain's discretisation; 1.604 at half the speed, so not inertia)."""
    path = follow_whole_arch(_opening(0.75), Friction(0.3, ARCH_INDENTER_MU, 0.8), 1.64, points=411)
    assert path.status.value == "snapped" and abs(path.events[-1].eps - 1.568) < 0.002
    snap = path.events[-1].eps
    result = mjsnap.run(scenario="arch", phi=0.75, mu_i=0.3, eps_max=1.64, segments=96, material=THIN)
    assert result.status.value == "released"
    slips = [e for e in result.events if e.eps > 1.0]
    assert slips and all(e.slip.value == "tip-outward" and abs(e.eps - snap) < 0.01 for e in slips)
    eps, force = result.curve.eps, result.curve.force
    dropped = eps[force < 0.5 * np.maximum.accumulate(force)]
    assert dropped.size and 0.0 < dropped[0] - snap < 0.03
