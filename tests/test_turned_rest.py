"""The pull-out of a turned rest (issue 24, part 3).  Along a wall of its own radius a turn of the rest costs nothing,
so the shell's snap-in leaves it turned in the cavity by as much as its dynamics, seeded by rounding, happen to (a
state dt, the speed or N re-deal); the run turns it level before the hook pulls (``Scenario.level_rest``), as the
symmetric path starts.  Tested here: the levelling itself (a rigid turn's closed form), that a levelled pull-out
converges where the kept turn did not, that a turn kept or given jams at μ_e 0.4, and, at (0.3, 0.6), μ_e 0.4, that a
level rest too goes asymmetric and jams when pulled slowly enough: the path's snap there, the tips slipping over the
corners together, is unstable (README, "The pull-out of a turned rest"), and the jam is the lock of the tip left
behind (``theory.quasistatic.lock``)."""

import dataclasses
import math

import numpy as np
import pytest
from pullouts import THIN, against_the_lock_held_where_the_run_holds, slow_pull

import mjsnap
from mjsnap.engines.mujoco.insertion import levelling_turn
from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import Friction, Opening
from mjsnap.theory.quasistatic import follow_extraction

OPENING = Opening.from_over_pi(0.6, 0.3)
#: Part 3's targets: the smoothed pull-out peak within 5 % of the filtered path's, moved by dt/2 no more than 3 %.
PEAK, MOVED = 0.05, 0.03


def pulled_out(friction: Friction, rest_turn: float = 0.0) -> tuple[dict, dict]:
    """The run's extraction record and its theory's (the path at the pull-out's friction)."""
    params = RunParams.of(OPENING, material=THIN, friction=friction, until="extract", cavity_radius=1.0,
                          rest_turn=rest_turn).to_plate()
    return _records(run(params))


def _records(result) -> tuple[dict, dict]:
    """A run's extraction record and its theory's."""
    record = result.to_dict()
    return record["insertion"]["extraction"], record["theory"]["extraction"]


def over_path(pulled: dict, path: dict) -> float:
    return pulled["smoothed_peak_force"] / path["smoothed_peak_force"]


def test_the_levelling_turn_brings_the_tips_to_one_height():
    """A rigid turn by ``levelling_turn`` about any centre takes a shell's tips to one height, their distance
    unchanged, for shells turned either way and off-centre (the closed form of a rotation)."""
    for tilt, shift in ((0.02, 0.0), (-0.05, 0.3), (0.3, -0.1)):
        vertices = [(-0.95 + shift, -0.28), (shift, -1.6), (0.95 + shift, -0.28 + tilt)]
        turn = levelling_turn(np.array(vertices))
        c, s = math.cos(turn), math.sin(turn)
        turned = [(c * x - s * y, s * x + c * y) for x, y in vertices]
        assert turned[-1][1] == pytest.approx(turned[0][1], abs=1e-12)
        assert math.dist(turned[0], turned[-1]) == pytest.approx(math.dist(vertices[0], vertices[-1]), rel=1e-12)
        assert turned[-1][0] > turned[0][0]   # the right tip stays on the right


@pytest.mark.parametrize("phi", [0.6, 0.85])
def test_the_turn_of_the_rest_is_a_rigid_turn_about_the_cavitys_centre(phi):
    """``turn_rest`` moves every link on a circle about the cavity's centre and turns it by the angle (the closed form
    of a rotation, to 1e-12 R).  The root link's slides run along its own axes, which its natural arc turns off the
    world's by half a link's angle (0.036 rad at Φ̃ 0.6, N 48); written into them as world shifts, the turn moved the
    shell by that angle times the shift: 1.2e-3 R into the wall for a levelling turn of 0.034 rad, which ended a
    pull-out at its start (a contact deeper than half the strip's thickness)."""
    import mujoco

    from mjsnap.engines.mujoco.insertion import turn_rest
    from mjsnap.engines.mujoco.loop import _Session
    from mjsnap.scenario import HoleCavity

    params = RunParams.of(Opening.from_over_pi(phi, 0.3), material=THIN, friction=Friction(0.2, 0.2, None),
                          until="extract", cavity_radius=1.0).to_plate()
    session = _Session(params, None, None, 0.1)
    model, data = session.m.model, session.m.data
    mujoco.mj_forward(model, data)
    bodies = [b for side in session.m.chain for b in side]
    before, heading = data.xpos[bodies, :2].copy(), np.arctan2(data.xmat[bodies, 3], data.xmat[bodies, 0])
    (cx, cy), _ = next(o for o in params.scenario.obstacles if isinstance(o, HoleCavity)).circle(session.m.layout)
    angle = -0.034
    turn_rest(session, angle)
    c, s = math.cos(angle), math.sin(angle)
    expected = np.column_stack([cx + c * (before[:, 0] - cx) - s * (before[:, 1] - cy),
                                cy + s * (before[:, 0] - cx) + c * (before[:, 1] - cy)])
    assert np.max(np.abs(data.xpos[bodies, :2] - expected)) < 1e-12
    turned = np.arctan2(data.xmat[bodies, 3], data.xmat[bodies, 0])
    assert np.max(np.abs(np.angle(np.exp(1j * (turned - heading - angle))))) < 1e-12


def test_the_snap_ins_turn_is_levelled_and_the_pull_out_then_converges():
    """(0.35, 0.55), μ_e 0.2, kinetic 1, thin: the snap-in leaves the rest turned by +0.020 R, and by −0.036 R at dt/2
    (measured); levelled, both pull within part 3's 5 % of the path and dt/2 moves the peak by ≤ 3 % (measured
    −0.6 %; with the turns kept, −4.0 %: benchmarks/extraction.py --kept).  ``level_rest`` False keeps the turn."""
    opening = Opening.from_over_pi(0.55, 0.35)
    params = RunParams.of(opening, material=THIN, friction=Friction(0.2, 0.2, None), until="extract",
                          cavity_radius=1.0).to_plate()
    halved = params.with_changes(numerics=dataclasses.replace(params.numerics, timestep=0.5 * params.numerics.timestep))
    records = [run(p).to_dict() for p in (params, halved)]
    pulled = [r["insertion"]["extraction"] for r in records]
    for record, extraction in zip(records, pulled):
        assert abs(extraction["rest_tilt"]) < 1e-6
        assert extraction["extracted"] and abs(over_path(extraction, record["theory"]["extraction"]) - 1.0) < PEAK
    assert abs(pulled[1]["smoothed_peak_force"] / pulled[0]["smoothed_peak_force"] - 1.0) <= MOVED
    kept = run(params.with_changes(level_rest=False)).to_dict()["insertion"]["extraction"]
    assert kept["rest_tilt"] == pytest.approx(pulled[0]["settled_tilt"], abs=1e-9)   # the same snap-in, not turned


def test_a_level_rest_pulled_at_mu_e_0_4_follows_the_mu_e_0_4_path():
    """Pushed in at μ_e 0.2 (kinetic 1) the shell rests nearly level (the four variants' tilts 0.0004–0.0028 R,
    benchmarks/README) and, levelled and pulled at μ_e 0.4, it follows that path (measured 1.011; dt/2, speed/2, 2N
    within 0.1 %); the summary's theory is the path at the pull-out's friction, which the theory computes on its own."""
    pulled, path = pulled_out(Friction(0.2, 0.2, None, pull_mu_e=0.4))
    assert abs(pulled["settled_tilt"]) < 0.003 and abs(pulled["rest_tilt"]) < 1e-6
    assert pulled["extracted"]
    alone = follow_extraction(OPENING, Friction(0.2, 0.4, None))
    assert path["peak_force"] == pytest.approx(alone.peak[0], rel=1e-9)
    assert alone.peak[0] > 1.5 * follow_extraction(OPENING, Friction(0.2, 0.2, None)).peak[0]
    assert abs(over_path(pulled, path) - 1.0) < PEAK


#: A turn of the level rest (rad) that jams the pull at μ_e 0.4: measured, 0.002 pulls 1.035 of the path, 0.005 jams
#: (2.40; benchmarks/README, "The pull-out of a turned rest").
TURN = 0.005


def test_the_level_rest_turned_jams_at_mu_e_0_4_and_follows_the_path_at_0_3():
    """The rest turned by 0.005 rad from level about the cavity's centre (``Scenario.rest_turn``): its tips move as a
    rigid turn from level moves them (the right tip |d| sin 0.005 above the left, d the tips' distance at rest), and
    pulled at μ_e 0.4 it jams where the level rest followed the path, while pulled at 0.3 it follows the 0.3 path: the
    turn, at a friction high enough, is what takes the pull-out off the symmetric path."""
    params = RunParams.of(OPENING, material=THIN, friction=Friction(0.2, 0.2, None, pull_mu_e=0.4), until="extract",
                          cavity_radius=1.0, rest_turn=TURN).to_plate()
    result = run(params)
    turned, path = _records(result)
    rest = result.insertion.final_vertices     # at rest, before the turns
    assert turned["rest_tilt"] == pytest.approx(math.dist(rest[0], rest[-1]) * math.sin(TURN), abs=1e-6)
    assert not turned["extracted"] and over_path(turned, path) > 1.5
    lower, lower_path = pulled_out(Friction(0.2, 0.2, None, pull_mu_e=0.3), rest_turn=TURN)
    assert lower["rest_tilt"] == pytest.approx(turned["rest_tilt"], abs=1e-9)    # the same rest, pulled two ways
    assert lower["extracted"] and abs(over_path(lower, lower_path) - 1.0) < PEAK


def test_at_0_3_0_6_mu_e_0_4_a_level_rest_pulled_slowly_goes_asymmetric_at_the_paths_snap_and_jams():
    """(0.3, 0.6), μ_e 0.4, kinetic 1: the point's own snap-in, levelled, follows the path at the shipped speed
    (measured 1.011; dt/2 1.011, 2N 1.010), but pulled at half the speed it jams (2.43 times the path): the tips stay
    level (|tilt| < 1e-3 R) while they slide up the wall, and the tilt grows past 0.01 R where the path's tips slip
    over the corners (a snap at 0.252 R of travel, the pull dropping from 0.48 to 0.29), one tip locked below its
    corner.  The slower the pull the surer the jam (at a quarter of the speed a rest made mirror-symmetric to
    1e-15 R jammed too): the symmetric snap is unstable, and a slow pull-out here is not the symmetric path's."""
    base = RunParams.of(OPENING, material=THIN, friction=Friction(0.2, 0.4, None), until="extract",
                        cavity_radius=1.0).to_plate()
    slow = base.with_changes(loading=dataclasses.replace(base.loading, speed=0.5 * base.loading.speed))
    path = follow_extraction(OPENING, Friction(0.2, 0.4, None))
    snap = next(e.travel for e in path.events if e.kind == "snap")
    shipped, halved = (run(p) for p in (base, slow))
    assert shipped.insertion.extraction.extracted
    assert shipped.to_dict()["insertion"]["extraction"]["free_since"] is None
    assert abs(over_path(*_records(shipped)) - 1.0) < PEAK
    pulled = halved.insertion.extraction
    tilt = pulled.vertices[:, -1, 1] - pulled.vertices[:, 0, 1]
    assert np.all(np.abs(tilt[pulled.travel < 0.5 * snap]) < 1e-3)
    assert np.max(np.abs(tilt[pulled.travel < snap + 0.05])) > 0.01
    assert not pulled.extracted and over_path(*_records(halved)) > 1.5
    _the_lock_is_a_self_locking_wedge(halved, path, snap)
    _the_jam_follows_the_locks_theory(halved, path)


def _the_jam_follows_the_locks_theory(result, path) -> None:
    """The jam against ``theory.quasistatic.lock`` (the held half pinned at the hook, its tip held on the wall, its
    end along the wall where the tip alone would cross it).  Measured: the run's smoothed peak 1.0841 at 0.742 R
    against the lock's 1.0917 at 0.752 (the tip held at the corner, where the path's tips were at its snap): 0.993.
    The run's tip is held 0.0130 rad below the corner (knocked down by the other half's snap); with the tip held there
    the lock peaks at 1.004 of the run's and its pull is the run's smoothed one to within 1 % over 0.55–1.15 R of
    travel.  The lock's window closes at 1.382 R (the tip slips down the wall); the run's pull falls below a quarter
    of the lock's peak at 1.400 R, the slip's own time later.  The shell then hangs free through the mouth.  (Before
    the wall's hold and the rigid turn: 0.998, 0.0073 rad, +0.27 … +0.64 %, 1.396 R.)"""
    from mjsnap.analysis.insertion import EXTRACTION_SMOOTHING, hann_smoothed, held_tip_angle, pull_out_end
    from mjsnap.theory.quasistatic import follow_lock
    from mjsnap.theory.quasistatic.extraction_system import Cavity

    friction = Friction(0.2, 0.4, None)
    lock = follow_lock(OPENING, friction, path=path)
    pulled = result.insertion.extraction
    smooth = hann_smoothed(pulled.travel, pulled.force, EXTRACTION_SMOOTHING)
    k = int(np.nanargmax(smooth))
    assert smooth[k] / lock.peak[0] == pytest.approx(1.0, abs=0.01)
    held_angle = held_tip_angle(pulled, [role.name for role in result.curve.roles], k, OPENING)
    assert -0.02 < held_angle - Cavity.of(OPENING, 1.0).corner_angle < 0.0
    at_the_runs_tip = follow_lock(OPENING, friction, path=path, held_angle=held_angle)
    window = (pulled.travel > 0.55) & (pulled.travel < 1.15)
    along = smooth[window] / np.interp(pulled.travel[window], at_the_runs_tip.travel, at_the_runs_tip.pull)
    assert np.all(np.abs(along - 1.0) < 0.01)
    let_go = pulled.travel[k + int(np.argmax(pulled.force[k:] < 0.25 * lock.peak[0]))]
    assert lock.closes < let_go < lock.closes + 0.03
    # past the let-go the shell swings free and hangs through the mouth, touching nothing from about 1.7 R to the
    # hook's limit: not lifted out, but not held either
    record = result.to_dict()["insertion"]["extraction"]
    assert not record["extracted"] and lock.closes < record["free_since"] < 2.0
    assert pull_out_end(record).startswith("free of the hole")


def test_with_kinetic_0_8_a_slow_pull_out_of_the_level_rest_follows_the_path():
    """(0.3, 0.6), μ_e 0.4, kinetic 0.8, half the speed, the point's own snap-in levelled: the pull comes out along the
    symmetric path (measured 1.005 of it; one record with a tip alone on the wall and the other's edge on its
    corner).  Before the rest's turn was rigid (``turn_rest``) the levelling turn of this rest (tilted −0.066 R, a
    turn of 0.037 rad) moved the shell 1.3e-3 R into the wall, and the pull went asymmetric at the snap (1.17 of the
    path): the tip left behind slid up the wall and over its corner at 0.340 R, inside the static window but before a
    sliding tip can stop, which the lock's theory puts at 0.551 R (``LockPath.stops``; the static window opens at
    0.303), and the shell came out.  The theory's part is checked here too."""
    from mjsnap.theory.quasistatic import follow_lock

    friction = Friction(0.2, 0.4, 0.8)
    base = RunParams.of(OPENING, material=THIN, friction=friction, until="extract", cavity_radius=1.0).to_plate()
    result = run(base.with_changes(loading=dataclasses.replace(base.loading, speed=0.5 * base.loading.speed)))
    lock = follow_lock(OPENING, friction, path=follow_extraction(OPENING, friction))
    assert lock.opens + 0.2 < lock.stops
    pulled, roles = result.insertion.extraction, [role.name for role in result.curve.roles]
    column = {name: pulled.normal_force[:, roles.index(name)] > 0.0 for name in roles}
    left_behind = (column["wall-right"] & column["edge-left"] & ~column["wall-left"] & ~column["edge-right"]) | \
                  (column["wall-left"] & column["edge-right"] & ~column["wall-right"] & ~column["edge-left"])
    assert left_behind.sum() < 5
    assert pulled.extracted and abs(over_path(*_records(result)) - 1.0) < PEAK


#: The wall's friction reference as it was before ``engines.mujoco.wall_hold``: t_f = 0.4 held or sliding.
CREEPING = dataclasses.replace(Numerics(), held_friction_steps=None)


def test_at_0_25_0_6_a_slow_pull_out_jams_as_the_lock_says():
    """A second point: (0.25, 0.6), pushed in at μ_e 0.2 (kinetic 1), levelled and pulled at μ_e 0.4 at half the speed,
    with the wall's friction reference at t_f = 0.4 whether a tip is held or slides (``CREEPING``, as before
    ``wall_hold``).  The lock's window opens at the path's snap (0.381 R), and the run jams, one tip held 0.016 rad
    below its corner (measured); the lock with its tip held there peaks at 1.2545 against the run's smoothed 1.2608
    (1.005), follows it to within 1 % over 0.6–1.25 R, and its window closes at 1.401 R where the run lets go at
    1.424 (benchmarks/extraction.py --lock has five more points: where the window opens
    0.05–0.46 R past the snap, these runs pull out).  While the tip itself is held it creeps, as MuJoCo's regularised
    friction lets it (below); as shipped it creeps a hundredth as fast, and jams alike (benchmarks/extraction.py
    --creep: 1.005 of the lock held there)."""
    opening = Opening.from_over_pi(0.6, 0.25)
    slow, result, probe = slow_pull(opening, CREEPING)
    pulled = result.insertion.extraction
    assert not pulled.extracted
    smooth, k, lock, let_go = against_the_lock_held_where_the_run_holds(result, opening)
    assert lock.opens - lock.snap_travel < 0.01
    assert smooth[k] / lock.peak[0] == pytest.approx(1.0, abs=0.01)
    window = (pulled.travel > 0.6) & (pulled.travel < 1.25)
    assert np.all(np.abs(smooth[window] / np.interp(pulled.travel[window], lock.travel, lock.pull) - 1.0) < 0.01)
    assert lock.closes < let_go < lock.closes + 0.03
    _, _, velocity, _ = _the_held_tip_creeps_as_the_regularised_friction_says(probe, lock)
    assert np.median(np.abs(velocity)) > 0.01 * slow.loading.speed      # a creep that moves the tip, not noise


def test_held_fast_the_slow_pull_at_0_25_0_6_jams_as_the_lock_says_and_its_tip_barely_creeps():
    """The pull above as shipped: the wall's pairs hold a tip with a friction time constant of 2 dt
    (``engines.mujoco.wall_hold``).  It jams as the lock says (measured: its smoothed peak 1.0054 of the lock held
    where its tip is, −0.041 rad from the corner; let go at 1.422 R, the window closing at 1.397), and the held tip
    creeps at −R f / B still, now at a hundredth of the speed it did (measured 4.5e-4 of the pull's against 4.1e-2).
    At (0.3, 0.55), where the snap knocks the tip left behind only 0.013 rad below its corner, the half-speed pull
    came out at t_f 0.4 (the tip crept back over its corner by 0.52 R) and locks as shipped (1.005 of the lock held
    there), but the outcome is marginal there: with a tip counted held below 0.95 of its cone instead of 0.9 it slid
    over its corner during the snap and the shell came out (benchmarks/extraction.py --creep; README)."""
    opening = Opening.from_over_pi(0.6, 0.25)
    slow, result, probe = slow_pull(opening)
    assert not result.insertion.extraction.extracted
    smooth, k, lock, let_go = against_the_lock_held_where_the_run_holds(result, opening)
    assert lock.opens < result.insertion.extraction.travel[k] < lock.closes
    assert smooth[k] / lock.peak[0] == pytest.approx(1.0, abs=0.01)
    assert lock.closes < let_go < lock.closes + 0.03
    _, _, velocity, _ = _the_held_tip_creeps_as_the_regularised_friction_says(probe, lock)
    assert np.median(np.abs(velocity)) < 1e-3 * slow.loading.speed


def _the_held_tip_creeps_as_the_regularised_friction_says(probe, lock) -> np.ndarray:
    """Why a tip left behind creeps up the wall although its friction ratio is well inside the cone: MuJoCo's
    regularised friction (``engines.mujoco.contacts.friction_rows``).  While the lock holds the tip itself on the
    wall (its ``tip`` states past the window's opening), the tip's single wall contact needs 0.17-0.25 of its normal
    force against μ_e 0.4, and moves at the rows' steady creep −R f / B.  Measured at t_f = 0.4, (0.25, 0.6): the
    median sample within 1.6 %, at 4.1 % of the pull's speed (median); held at 2 dt: within 0.8 %, at 4.5e-4 of it
    (benchmarks/extraction.py --creep).  The columns (travel, ratio,
    velocity, creep) of the samples inside the cone."""
    along_from = min((s.travel for s in lock.states if s.contact.value != "tip"), default=lock.closes)
    window = probe.held_alone(lock.opens + 0.02, along_from)
    _, ratio, velocity, creep = window.T
    # held by Coulomb's law, and with a friction force to creep under (the lock's ratio goes through 0 and on to
    # the cone as the pull turns the chord across the wall's normal: (0.3, 0.55) holds its tip alone all along)
    inside = (ratio > 0.25 * 0.4) & (ratio < 0.8 * 0.4)
    assert inside.sum() > 50 and inside.mean() > 0.5
    assert np.percentile(np.abs(velocity[inside] / creep[inside] - 1.0), 90) < 0.1
    return window[inside].T


def _the_lock_is_a_self_locking_wedge(result, path, snap: float) -> None:
    """Why the tip locks: the hook is a pin (a connect constraint) and the half that came out touches nothing, so the
    held half is loaded at its two ends only, and the wall's force on its tip lies along the chord to the middle,
    pressing the tip into the overhanging wall.  Friction holds it whatever the pull while that chord is within
    atan μ_e of the wall's normal at the tip: a self-locking wedge.  Measured in the half-speed run: in the 536
    records past the path's snap where one tip is held by the wall, the other half free and the hook pulls, the
    chord is within the cone (21.8°) in all but the lock's first and last few (up to 22.6° and 23.3°, the tip sliding
    in and out, at 0.30–0.34 R and 1.38–1.40 R of travel); the wall's normal force is the pull's along that chord to
    0.6 % at 0.4 and 1.2–1.35 R (at 0.6–1.0 R the held half touches the wall 2–3 links from its tip, traced, and the
    chord from there is a few degrees off the tip's, inside the cone too).  At the symmetric path's snap, a tip on
    its corner, the chord is 22.8° off the normal: 1.0° outside the cone, so the lock's window opens just past the
    snap and a tip that lags there locks."""
    from mjsnap.theory.quasistatic.extraction_system import Cavity

    cone = math.degrees(math.atan(0.4))
    cavity = Cavity.of(OPENING, 1.0)

    def off_normal(tip: np.ndarray, middle: np.ndarray) -> float:
        chord, normal = middle - tip, np.array([0.0, cavity.wall_y]) - tip
        return math.degrees(math.acos(chord @ normal / np.linalg.norm(chord) / np.linalg.norm(normal)))

    state = min(path.states, key=lambda s: abs(s.travel - snap))
    at_snap = off_normal(np.array([cavity.corner_x, 0.0]), np.array([0.0, state.y0]))
    assert cone < at_snap < cone + 2.0
    pulled, roles = result.insertion.extraction, [role.name for role in result.curve.roles]
    force = pulled.normal_force
    angles = []
    for k in np.flatnonzero((pulled.travel > snap) & (pulled.force > 0.1)):
        for held, free, tip in (("left", "right", 0), ("right", "left", -1)):
            others = [roles.index(f"{kind}-{free}") for kind in ("tip", "edge", "wall")]
            if force[k, roles.index(f"wall-{held}")] > 0.0 and not force[k, others].any():
                vertices = pulled.vertices[k]
                angles.append(off_normal(vertices[tip], vertices[len(vertices) // 2]))
    angles = np.array(angles)
    assert len(angles) > 300
    assert np.mean(angles < cone) > 0.95 and angles.max() < cone + 2.0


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


def test_at_0_35_0_55_the_levelled_rest_follows_the_path_with_kinetic_0_8():
    """(0.35, 0.55), μ_e 0.4, kinetic 0.8, pushed in at μ_e 0.2: the rest comes out turned (0.0075 R) and with the turn
    kept pulled 1.09 times the path; levelled it pulls within part 3's 5 % (measured 1.005; dt/2, speed/2, 2N
    0.989–1.003): there too the miss was the rest's turn."""
    opening = Opening.from_over_pi(0.55, 0.35)
    friction = Friction(0.2, 0.2, None, pull_mu_e=0.4, pull_kinetic_ratio=0.8)
    params = RunParams.of(opening, material=THIN, friction=friction, until="extract", cavity_radius=1.0).to_plate()
    levelled, path = _records(run(params))
    assert abs(levelled["rest_tilt"]) < 1e-6
    assert levelled["extracted"] and abs(over_path(levelled, path) - 1.0) < PEAK


def test_level_rest_is_refused_where_it_means_nothing_or_is_not_a_bool():
    """From Python: one InputError naming ``level_rest`` (the command line's are in tests/test_bad_input.py)."""
    with pytest.raises(mjsnap.InputError, match="^level_rest .*until = extract"):
        mjsnap.run_params(phi=0.6, psi=0.3, until="snap", level_rest=False)
    with pytest.raises(mjsnap.InputError, match="^level_rest .*True or False"):
        mjsnap.run_params(phi=0.6, psi=0.3, until="extract", level_rest="no")
    with pytest.raises(mjsnap.InputError, match="^level_rest"):
        mjsnap.run_params(phi=0.6, scenario="arch", level_rest=False)
    assert mjsnap.run_params(phi=0.6, psi=0.3, until="extract", level_rest=False).scenario.level_rest is False
