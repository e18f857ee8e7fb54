"""The pull-out of a turned rest (issue 24, part 3): at (Ψ̃, Φ̃) = (0.3, 0.6), μ_e 0.4, thin, the shell's own snap-in
leaves it resting turned in the cavity (its tips 0.017 R apart in height), and its pull-out jams at 2.4 times the
symmetric path's peak.  The explanation, tested here with runs: the turn, not the pull-out's mechanics, takes it off
the path.  Pushed in at μ_e 0.2 the shell rests level and, pulled at μ_e 0.4 (``Friction.pull_mu_e``), follows the
μ_e 0.4 path; the turned rest itself, pulled at μ_e 0.3, follows the μ_e 0.3 path, and leaves it at 0.4 (a lock that
friction sets).  README, "The pull-out of a turned rest"."""

import math

import pytest

import mjsnap
from mjsnap.analysis.insertion import levelling_turn
from mjsnap.engines.mujoco.layout import ModelLayout
from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import Friction, Material, Opening
from mjsnap.scenario.obstacles import HoleCavity
from mjsnap.theory.quasistatic import follow_extraction

OPENING = Opening.from_over_pi(0.6, 0.3)
THIN = Material(thickness=5e-5)
#: Part 3's target: the smoothed pull-out peak within 5 % of the filtered path's.
PEAK = 0.05


def pulled_out(friction: Friction, rest_turn: float = 0.0) -> tuple[dict, dict]:
    """The run's extraction record and its theory's (the path at the pull-out's friction)."""
    params = RunParams.of(OPENING, material=THIN, friction=friction, until="extract", cavity_radius=1.0,
                          rest_turn=rest_turn).to_plate()
    record = run(params).to_dict()
    return record["insertion"]["extraction"], record["theory"]["extraction"]


def over_path(pulled: dict, path: dict) -> float:
    return pulled["smoothed_peak_force"] / path["smoothed_peak_force"]


def test_a_level_rest_pulled_at_mu_e_0_4_follows_the_mu_e_0_4_path():
    """Pushed in at μ_e 0.2 (kinetic 1) the shell rests level (the four variants' tilts 0.0004–0.0028 R, benchmarks/
    README) and pulled at μ_e 0.4 it follows that path (measured 1.011; dt/2, speed/2, 2N within 0.1 %); the
    summary's theory is the path at the pull-out's friction, which the theory computes on its own."""
    pulled, path = pulled_out(Friction(0.2, 0.2, None, pull_mu_e=0.4))
    assert abs(pulled["rest_tilt"]) < 0.003
    assert pulled["extracted"]
    alone = follow_extraction(OPENING, Friction(0.2, 0.4, None))
    assert path["peak_force"] == pytest.approx(alone.peak[0], rel=1e-9)
    assert alone.peak[0] > 1.5 * follow_extraction(OPENING, Friction(0.2, 0.2, None)).peak[0]
    assert abs(over_path(pulled, path) - 1.0) < PEAK


#: A turn of the level rest (rad) that jams the pull at μ_e 0.4: measured, 0.002 pulls 1.035 of the path, 0.005 jams
#: (2.40; benchmarks/README, "The pull-out of a turned rest").
TURN = 0.005


def test_the_level_rest_turned_jams_at_mu_e_0_4_and_follows_the_path_at_0_3():
    """The level rest turned by 0.005 rad about the cavity's centre (``Scenario.rest_turn``): its tips move as a rigid
    turn moves them (the closed form, from the rest before the turn), and pulled at μ_e 0.4 it jams where the level
    rest followed the path, while pulled at 0.3 it follows the 0.3 path: the turn, at a friction high enough,
    is what takes the pull-out off the symmetric path."""
    params = RunParams.of(OPENING, material=THIN, friction=Friction(0.2, 0.2, None, pull_mu_e=0.4), until="extract",
                          cavity_radius=1.0, rest_turn=TURN).to_plate()
    result = run(params)
    record = result.to_dict()
    turned, path = record["insertion"]["extraction"], record["theory"]["extraction"]
    (cx, cy), _ = next(o for o in params.scenario.obstacles if isinstance(o, HoleCavity)).circle(ModelLayout.of(params))
    rest = result.insertion.final_vertices     # at rest, before the turn
    (xl, yl), (xr, yr) = rest[0] - (cx, cy), rest[-1] - (cx, cy)
    rigid = (yr - yl) + (xr - xl) * math.sin(TURN) + (yr - yl) * (math.cos(TURN) - 1.0)
    assert turned["rest_tilt"] == pytest.approx(rigid, abs=1e-6)
    assert turned["rest_tilt"] - (yr - yl) > 0.9 * (xr - xl) * math.sin(TURN)   # counter-clockwise: the right tip up
    assert not turned["extracted"] and over_path(turned, path) > 1.5
    lower, lower_path = pulled_out(Friction(0.2, 0.2, None, pull_mu_e=0.3), rest_turn=TURN)
    assert lower["rest_tilt"] == pytest.approx(turned["rest_tilt"], abs=1e-9)    # the same rest, pulled two ways
    assert lower["extracted"] and abs(over_path(lower, lower_path) - 1.0) < PEAK


@pytest.mark.parametrize(("pull", "name"), [({"mu": 0.4}, "pull"), ({"mu_e": -0.1}, "pull_mu_e"),
                                            ({"kinetic_ratio": 2.0}, "pull_kinetic_ratio")])
def test_a_bad_pull_friction_is_refused_naming_it(pull, name):
    """From Python: one InputError naming the key (the command line's are in tests/test_bad_input.py)."""
    with pytest.raises(mjsnap.InputError, match=f"^{name} "):
        mjsnap.run_params(phi=0.6, psi=0.3, until="extract", pull=pull)


def test_a_pull_friction_or_a_turn_needs_a_pull_out():
    with pytest.raises(mjsnap.InputError, match="^pull_mu_e .*until = extract"):
        mjsnap.run_params(phi=0.6, psi=0.3, until="snap", pull={"mu_e": 0.4})
    with pytest.raises(mjsnap.InputError, match="^pull"):
        mjsnap.run_params(phi=0.6, scenario="arch", pull={"mu_e": 0.4})
    with pytest.raises(mjsnap.InputError, match="^rest_turn .*until = extract"):
        mjsnap.run_params(phi=0.6, psi=0.3, rest_turn=0.01)
    with pytest.raises(mjsnap.InputError, match="^rest_turn .*0.1"):
        mjsnap.run_params(phi=0.6, psi=0.3, until="extract", rest_turn=0.2)
    with pytest.raises(mjsnap.InputError, match="^rest_turn"):
        mjsnap.run_params(phi=0.6, scenario="arch", rest_turn=0.01)


def test_a_sweeps_points_keep_the_pull_out_friction_and_turn():
    """A sweep's grid builds each point's friction afresh: the template's pull-out friction and the rest's turn go
    with every point, and into its record."""
    from mjsnap.batch.grid import SweepGrid

    template = mjsnap.run_params(phi=0.6, psi=0.3, until="extract", pull={"mu_e": 0.4, "kinetic_ratio": 1.0},
                                 rest_turn=0.002)
    runs, _ = SweepGrid((0.6,), (0.3, 0.35), (0.2,), (0.1, 0.2), template, ()).points()
    assert len(runs) == 4
    assert {(r.friction.pulling.mu_e, r.friction.pulling.kinetic_ratio) for r in runs} == {(0.4, 1.0)}
    assert {r.scenario.rest_turn for r in runs} == {0.002}
    assert {RunParams.from_dict(r.to_dict()) for r in runs} == set(runs)
    assert {r.friction.mu_e for r in runs} == {0.1, 0.2}


def test_at_0_35_0_55_the_rest_turned_back_to_level_follows_the_path_with_kinetic_0_8():
    """(0.35, 0.55), μ_e 0.4, kinetic 0.8, pushed in at μ_e 0.2: the rest comes out turned (0.0075 R) and pulls 1.09
    times the path; turned back to level by the tilt it read (``rest_turn``), it pulls within part 3's 5 % (measured
    1.005; dt/2, speed/2, 2N 0.989–1.003): there too the miss is the rest's turn."""
    opening = Opening.from_over_pi(0.55, 0.35)
    friction = Friction(0.2, 0.2, None, pull_mu_e=0.4, pull_kinetic_ratio=0.8)
    params = RunParams.of(opening, material=THIN, friction=friction, until="extract", cavity_radius=1.0).to_plate()
    tilt = run(params).to_dict()["insertion"]["extraction"]["rest_tilt"]
    record = run(params.with_changes(rest_turn=levelling_turn(tilt, opening.phi))).to_dict()
    levelled, path = record["insertion"]["extraction"], record["theory"]["extraction"]
    assert abs(levelled["rest_tilt"]) < 0.1 * abs(tilt) + 1e-4
    assert levelled["extracted"] and abs(over_path(levelled, path) - 1.0) < PEAK
